"""The Python branch & bound (``bnb="python"``): ours, over DAQP node QPs, with the options the
native one lacks (``node_limit``, ``branching``, the tighter node relaxation of
``relaxation.py``).

Incumbents from ``binary_start`` and root rounding (QP with the bits fixed), pruning by DAQP's
dual bound (``fval_bound``: a node stops as soon as its dual objective exceeds the incumbent),
depth first, nearer child first; the result is polished by a QP with exactly integral bits
(``bnb.py``), so the plan satisfies the constraints to ~1e-9. ``relaxation=True``: nodes solve
the relaxation of ``Reduced.rel``, leaves the exact QP.
"""

from __future__ import annotations

import time

import numpy as np

from .qpdata import EXIT_INFEASIBLE, EXIT_OPTIMAL, EXIT_OVERDETERMINED_INITIAL, EXIT_SOFT_OPTIMAL, INF, daqp_module

INT_TOL = 1e-6  # a relaxation value within this of 0/1 counts as integral
#: DAQP compares its dual objective with ``fval_bound`` in units of (QP objective + vv): the
#: bound passed is loosened by this (relative to vv) so that round-off never prunes the optimum
DUAL_BOUND_MARGIN = 1e-9


class NodeQP:
    """A DAQP model over the reduced problem whose binary bounds change from node to node."""

    def __init__(self, red, settings):
        daqp = daqp_module()
        self.red = red
        self.m = daqp.Model()
        self.bu0 = red.bu.copy()
        self.bl0 = red.bl.copy()
        sense = np.zeros(red.bu.size, dtype=np.int32)
        self.m.setup(red.H, red.f, red.A, red.bu, red.bl, sense)
        st = dict(eps_prox=0.0)
        st.update(settings or {})
        self.m.settings = st
        self.solves = 0
        self.iters = 0
        self.flags = {}
        self._bound_on = None

    def solve(self, lo, hi, bound=None):
        """Relaxation with binaries in [lo, hi]; returns (status, z, value).

        status 1 = solved, -1 = infeasible or (with ``bound``) proven >= bound, else DAQP's flag.
        """
        red = self.red
        bp = red.bin_pos
        bu = self.bu0.copy()
        bl = self.bl0.copy()
        bu[bp] = hi
        bl[bp] = lo
        self.m.update(bupper=bu, blower=bl)
        fb = INF
        if bound is not None and np.isfinite(bound):
            # DAQP compares its dual objective in units of (QP objective + vv); keep a margin
            fb = bound - red.c + getattr(red, "bias", 0.0) + red.vv + DUAL_BOUND_MARGIN * max(1.0, abs(red.vv))
        if fb != self._bound_on:
            self.m.settings = {"fval_bound": fb}
            self._bound_on = fb
        z, fval, flag, info = self.m.solve()
        self.solves += 1
        self.iters += int(info.get("iterations", 0))
        self.flags[flag] = self.flags.get(flag, 0) + 1
        if flag == EXIT_OPTIMAL or flag == EXIT_SOFT_OPTIMAL:
            z = np.array(z)
            return 1, z, red.value(z)
        if flag == EXIT_INFEASIBLE or flag == EXIT_OVERDETERMINED_INITIAL:
            return -1, None, np.inf
        return flag, None, np.nan


def solve_python(red, binary_start, deadline, node_limit, rel_gap, abs_gap, branching, settings, relaxation,
                 finish):
    """Depth-first B&B until ``deadline`` (perf_counter s; inf = no clock) or ``node_limit``;
    ``finish(status, z, bound, nodes, solves, source)`` makes the result (``bnb.py``)."""
    search = _Search(red, settings, relaxation, rel_gap, abs_gap)
    if binary_start is not None:
        bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
        if bits.size == red.bin_pos.size:
            search.exact(bits, "warm_start")
    stack, limit_hit = search.run(deadline, node_limit, branching)
    nodes = search.nodes
    stats = (nodes, search.QE.solves + (search.QR.solves if search.QR is not search.QE else 0))
    ub, z_inc, src = search.ub, search.z_inc, search.src
    if limit_hit:
        bound = min([b for _, _, b in stack] + [ub]) if nodes > 1 else search.root_bound
        if z_inc is None:
            return finish("limit_no_incumbent", None, bound, *stats, "")
        return finish("user_limit", z_inc, bound, *stats, src)
    if z_inc is None:
        return finish("infeasible", None, np.inf, *stats, "")
    return finish("optimal", z_inc, ub, *stats, src)


class _Search:
    """The state of one search: node QPs (exact ``QE``, relaxation ``QR``), incumbent, nodes."""

    def __init__(self, red, settings, relaxation, rel_gap, abs_gap):
        self.red = red
        self.QE = NodeQP(red, settings)
        self.QR = NodeQP(red.rel, settings) if (red.rel is not None and relaxation) else self.QE
        self.rel_gap, self.abs_gap = rel_gap, abs_gap
        self.ub, self.z_inc, self.src = np.inf, None, ""
        self.nodes = 0
        self.root_bound = -np.inf

    def tol(self, u):
        return max(self.abs_gap, self.rel_gap * max(1.0, abs(u)))

    def exact(self, bits, label):
        """Exact value of a bit assignment (QP with the bits fixed); updates the incumbent."""
        st, z, fv = self.QE.solve(bits, bits, None)
        if st == 1 and fv < self.ub:
            self.ub, self.z_inc, self.src = fv, z, label
        return fv if st == 1 else np.inf

    def run(self, deadline, node_limit, branching):
        """(open nodes, whether a limit stopped the search)."""
        nb = self.red.bin_pos.size
        stack = [(np.zeros(nb), np.ones(nb), -np.inf)]  # depth first: (lo, hi, parent bound)
        while stack:
            if time.perf_counter() > deadline or (node_limit and self.nodes >= node_limit):
                return stack, True
            lo, hi, pb = stack.pop()
            if pb >= self.ub - self.tol(self.ub):
                continue
            self.nodes += 1
            stack += self._node(lo, hi, pb, branching)
        return stack, False

    def _node(self, lo, hi, pb, branching):
        """Solve one node: its children to push (the nearer child last), [] if it is closed."""
        red = self.red
        nb = red.bin_pos.size
        free = np.flatnonzero(lo < hi)
        if free.size == 0:  # leaf: the exact QP
            self.exact(lo, "leaf")
            return []
        st, z, fv = self.QR.solve(lo, hi, self.ub - self.tol(self.ub) if np.isfinite(self.ub) else None)
        if st == -1:
            return []  # infeasible, or its bound is >= the incumbent (DAQP's dual bound)
        if st != 1:
            z, fv = None, pb  # numerical failure: branch without a bound (safe)
        fv = max(fv, pb)
        if self.nodes == 1:
            self.root_bound = fv
        if fv >= self.ub - self.tol(self.ub):
            return []
        if z is not None:
            zb = z[red.bin_pos]
            frac = np.minimum(zb - lo, hi - zb)
            fr = free[frac[free] > INT_TOL]
        else:
            zb = 0.5 * (lo + hi)
            frac = np.full(nb, 0.5)
            fr = free
        if fr.size == 0 or self.nodes == 1:
            # integral relaxation (or root rounding): the exact value of these bits
            ev = self.exact(np.round(zb), "relaxation" if fr.size == 0 else "rounding")
            if fr.size == 0:
                if self.QR is self.QE or ev <= fv + self.tol(ev):
                    return []  # the relaxation is exact here: node closed
                fr = free  # relaxation below the exact value: keep branching on free bits
            if fv >= self.ub - self.tol(self.ub):
                return []
        j = fr[0] if branching == "first" else fr[np.argmax(frac[fr])]
        lo_up = lo.copy()
        lo_up[j] = 1.0
        hi_dn = hi.copy()
        hi_dn[j] = 0.0
        up, dn = (lo_up, hi, fv), (lo, hi_dn, fv)
        return [dn, up] if zb[j] >= 0.5 else [up, dn]
