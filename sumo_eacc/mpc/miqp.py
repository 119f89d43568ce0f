"""Exact mixed-integer QP solves for the HMPC-EACC by branch & bound over DAQP (issue #6).

The builder's DPP problem is a convex MIQP: quadratic objective, linear constraints, binary
engine bits. ``DAQP_BNB`` is a CVXPY custom solver for that class::

    prob.solve(solver=DAQP_BNB(), time_limit=0.1, binary_start=n_shifted)

It works on CVXPY's QP standard form (min 1/2 x'Px + q'x, Ax = b, Fx <= g, lb <= x <= ub,
boolean indices) and

1. eliminates the equality constraints (dynamics) by a basic/non-basic split over continuous
   variables, preferring variables without curvature (states, CVXPY's auxiliaries), so the
   reduced Hessian is positive definite in the directions that matter;
2. makes the reduced Hessian strictly positive definite without changing the MIQP: each binary
   n gets ``rho (n^2 - n)``, which is zero at n in {0, 1} and <= 0 in between (so relaxations
   remain valid lower bounds); continuous directions still without curvature (linear slacks)
   get a tiny proximal weight ``delta`` (objective error <= delta/2 |x|^2, ~1e-9 relative);
3. solves by branch & bound with DAQP, either our own depth-first search over QP relaxations
   (``method="python"``, default: incumbents from the warm start and from rounding, pruning
   with DAQP's dual bound ``fval_bound``, branching on the earliest fractional bit, proven gap
   and time limit) or DAQP's native B&B (``method="native"``, binary sense flags).

Statuses (``problem.status``): ``optimal`` (relative gap <= ``rel_gap``, default 1e-6),
``user_limit`` (time/node limit hit with an incumbent: the best plan is returned, the proven
gap is in ``problem.solver_stats.extra_stats["gap"]``), ``infeasible`` (proven, or the limit
was hit before any incumbent -> ``infeasible_inaccurate``), ``solver_error``.
Statistics (nodes, QP solves, bound, gap, times) are in ``solver_stats.extra_stats``.

``solve_miqp(QPData, ...)`` is the same solver without CVXPY; ``CompiledProblem`` (in
``compiled.py``) skips CVXPY's per-solve overhead.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import cvxpy.settings as s
from cvxpy.reductions.solution import Solution, failure_solution
from cvxpy.reductions.solvers.qp_solvers.qp_solver import QpSolver

INF = 1e30  # DAQP's infinity
_INT_TOL = 1e-6  # a relaxation value within this of 0/1 counts as integral


def limit_blas_threads(n=1):
    """Set the OpenBLAS threads of numpy and scipy (the solver's dense algebra is small).

    On a shared machine a multi-threaded OpenBLAS makes 100x200 products and LU solves up to
    100x slower (threads spin against the other processes). Returns the libraries changed.
    """
    import ctypes
    import glob
    import os

    done = []
    try:
        import threadpoolctl

        threadpoolctl.threadpool_limits(n, user_api="blas")
        return ["threadpoolctl"]
    except Exception:
        pass
    import numpy
    import scipy

    dirs = [os.path.join(os.path.dirname(m.__file__), "..", f"{m.__name__}.libs") for m in (numpy, scipy)]
    for d in dirs:
        for lib in glob.glob(os.path.join(d, "*openblas*")):
            try:
                h = ctypes.CDLL(lib)
            except OSError:
                continue
            for sym in ("scipy_openblas_set_num_threads64_", "scipy_openblas_set_num_threads",
                        "openblas_set_num_threads64_", "openblas_set_num_threads"):
                fn = getattr(h, sym, None)
                if fn is not None:
                    fn(ctypes.c_int(n))
                    done.append(os.path.basename(lib))
                    break
    return done


# ----------------------------------------------------------------------------- data
@dataclass
class QPData:
    """min 1/2 x'Px + q'x + offset  s.t.  Aeq x = beq, G x <= h, lb <= x <= ub, x[bin_idx] in {0,1}."""

    P: sp.spmatrix
    q: np.ndarray
    offset: float
    Aeq: sp.spmatrix
    beq: np.ndarray
    G: sp.spmatrix
    h: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    bin_idx: np.ndarray

    @property
    def n(self):
        return self.q.size

    @classmethod
    def from_cvxpy(cls, data, offset=0.0):
        n = int(data["n_var"])
        lb = data.get(s.LOWER_BOUNDS)
        ub = data.get(s.UPPER_BOUNDS)
        lb = np.full(n, -np.inf) if lb is None else np.asarray(lb, float).copy()
        ub = np.full(n, np.inf) if ub is None else np.asarray(ub, float).copy()
        if data.get(s.INT_IDX):
            raise ValueError("DAQP_BNB handles boolean variables only (no general integers)")
        bidx = np.asarray(sorted(data[s.BOOL_IDX]), dtype=int)
        return cls(P=sp.csc_matrix(data[s.P]), q=np.asarray(data[s.Q], float), offset=float(offset),
                   Aeq=sp.csr_matrix(data[s.A]), beq=np.asarray(data[s.B], float),
                   G=sp.csr_matrix(data[s.F]), h=np.asarray(data[s.G], float),
                   lb=lb, ub=ub, bin_idx=bidx)

    def objective(self, x):
        return float(0.5 * x @ (self.P @ x) + self.q @ x + self.offset)

    def violation(self, x):
        """Max violation of the constraints (incl. bounds and integrality) at x."""
        v = [0.0]
        if self.beq.size:
            v.append(np.abs(self.Aeq @ x - self.beq).max())
        if self.h.size:
            v.append((self.G @ x - self.h).max())
        v.append((self.lb - x).max())
        v.append((x - self.ub).max())
        if self.bin_idx.size:
            xb = x[self.bin_idx]
            v.append(np.abs(xb - np.round(xb)).max())
        return float(max(v))


@dataclass
class Reduced:
    """The DAQP problem in the kept non-basic variables z (y[keep] = z; x = T y + t0)."""

    H: np.ndarray
    f: np.ndarray
    c: float  # objective constant (incl. offset)
    vv: float  # 1/2 f'H^-1 f: DAQP's fval_bound is in units of (objective + vv)
    A: np.ndarray  # general rows (normalized)
    bu: np.ndarray  # simple bounds (nz) then general rows
    bl: np.ndarray
    bin_pos: np.ndarray  # positions of the binaries in z
    T: np.ndarray
    t0: np.ndarray
    keep: np.ndarray  # positions in y of z
    slack_fill: list  # (pos in y, coefficients row over y, lower, upper, lb) for dropped slacks
    infeasible: bool = False
    reg: dict = field(default_factory=dict)

    def to_x(self, z):
        y = np.zeros(self.T.shape[1])
        y[self.keep] = z
        for j, rows, lo, hi, lbj in self.slack_fill:
            aj = rows[:, j]
            y[j] = 0.0
            y[j] = _fill_value(rows @ y, aj, lo, hi, lbj)
        return self.T @ y + self.t0

    def value(self, z):
        """Regularized reduced objective (used for bounds inside the B&B)."""
        return float(0.5 * z @ (self.H @ z) + self.f @ z + self.c)


def _fill_value(rest, aj, lo, hi, lbj):
    """Smallest (or, for a slack unbounded below, largest) y_j with lo <= rest + aj y_j <= hi."""
    cands = []
    up = aj > 0
    # rows relaxed by increasing y_j (sign +): aj>0 rows need lo bound, aj<0 rows need hi bound
    for r, a, l, h in zip(rest, aj, lo, hi):
        if a > 0 and l > -INF:
            cands.append((l - r) / a)
        elif a < 0 and h < INF:
            cands.append((h - r) / a)
    v = max(cands) if cands else -np.inf
    return max(v, lbj) if np.isfinite(lbj) else (v if np.isfinite(v) else 0.0)


class Reducer:
    """Eliminates the equalities and presolves free slacks for DAQP.

    The basic variables (eliminated by the equalities) are chosen once per sparsity pattern:
    singleton columns first (CVXPY's auxiliaries of sum_squares), then variables occurring in
    many equalities (states), with threshold pivoting; binaries are never basic.
    Per solve only numeric work is done (sparse LU of the basis).
    """

    def __init__(self, rho_rel=1e-3, delta_rel=1e-8):
        self.rho_rel = rho_rel
        self.delta_rel = delta_rel
        self._key = None

    # pivots ----------------------------------------------------------------
    def _choose_pivots(self, qp: QPData):
        n = qp.n
        A = qp.Aeq.toarray()
        m = A.shape[0]
        is_bin = np.zeros(n, bool)
        is_bin[qp.bin_idx] = True
        count = (np.abs(A) > 0).sum(axis=0)
        W = A.copy()
        avail = ~is_bin
        rows, cols = [], []
        todo = list(range(m))
        # rows that define a singleton (auxiliary) column first
        single = [i for i in todo if np.any((np.abs(A[i]) > 0) & (count == 1) & avail)]
        order = single + [i for i in todo if i not in set(single)]
        done = np.zeros(m, bool)
        for i in order:
            r = W[i]
            cand = np.flatnonzero(avail & (np.abs(r) > 1e-12))
            done[i] = True
            if cand.size == 0:
                continue
            mag = np.abs(r[cand])
            good = cand[mag >= 0.1 * mag.max()]
            bounded = np.isfinite(qp.lb[good]) | np.isfinite(qp.ub[good])
            # singleton first, then unbounded, then many occurrences, then magnitude
            keyo = np.lexsort((-np.abs(r[good]), -count[good], bounded, count[good] != 1))
            j = good[keyo[0]]
            rows.append(i)
            cols.append(j)
            avail[j] = False
            others = np.flatnonzero((~done) & (np.abs(W[:, j]) > 0))
            if others.size:
                W[others] -= np.outer(W[others, j] / r[j], r)
        self.rows = np.array(rows, int)
        self.basic = np.array(cols, int)
        mask = np.ones(n, bool)
        mask[self.basic] = False
        self.nonbasic = np.flatnonzero(mask)
        self.other_rows = np.setdiff1d(np.arange(m), self.rows)
        pos = -np.ones(n, int)
        pos[self.nonbasic] = np.arange(self.nonbasic.size)
        self.bin_pos_y = pos[qp.bin_idx]

    def _pattern_key(self, qp):
        # the basis is kept while it stays numerically sound (checked at every reduce)
        return (qp.n, qp.Aeq.shape, tuple(qp.bin_idx.tolist()))

    def reduce(self, qp: QPData, _retry=True) -> Reduced:
        _tm = [time.perf_counter()]
        key = self._pattern_key(qp)
        if key != self._key:
            self._choose_pivots(qp)
            self._key = key
        n = qp.n
        B, Nn = self.basic, self.nonbasic
        ny = Nn.size
        A = qp.Aeq.tocsr()
        T = np.zeros((n, ny))
        T[Nn, np.arange(ny)] = 1.0
        t0 = np.zeros(n)
        if B.size:
            Ar = A[self.rows]
            AB = Ar[:, B].tocsc()
            AN = Ar[:, Nn].toarray()
            try:
                lu = spla.splu(AB)
                rhs = np.column_stack([qp.beq[self.rows], AN])
                sol = lu.solve(rhs)
                ok = np.all(np.isfinite(sol)) and np.abs(sol).max() < 1e10
            except RuntimeError:
                ok = False
            if not ok:
                if _retry:
                    self._key = None
                    self._choose_pivots(qp)
                    self._key = key
                    return self.reduce(qp, _retry=False)
                raise np.linalg.LinAlgError("singular equality basis")
            t0[B] = sol[:, 0]
            T[B] = -sol[:, 1:]
        _tm.append(time.perf_counter())
        # objective over y
        P = qp.P.tocsr()
        Q = np.flatnonzero(np.diff(P.indptr) > 0)
        TQ = T[Q]
        PQ = P[Q][:, Q]
        PTQ = PQ @ TQ
        H = TQ.T @ PTQ
        H = 0.5 * (H + H.T)
        Pt0 = P @ t0
        f = T.T @ (Pt0 + qp.q)
        c = float(0.5 * t0 @ Pt0 + qp.q @ t0 + qp.offset)
        _tm.append(time.perf_counter())
        # constraints over y: G x <= h, dependent equalities, bounds of the basic variables
        rows_A, rows_u, rows_l = [], [], []
        if qp.h.size:
            rows_A.append(np.asarray(qp.G @ T))
            rows_u.append(qp.h - qp.G @ t0)
            rows_l.append(np.full(qp.h.size, -INF))
        if self.other_rows.size:
            Ao = A[self.other_rows]
            rows_A.append(np.asarray(Ao @ T))
            r = qp.beq[self.other_rows] - Ao @ t0
            rows_u.append(r)
            rows_l.append(r.copy())
        if B.size:
            lbB, ubB = qp.lb[B], qp.ub[B]
            fin = np.isfinite(lbB) | np.isfinite(ubB)
            if fin.any():
                rows_A.append(T[B[fin]])
                rows_u.append(np.where(np.isfinite(ubB[fin]), ubB[fin] - t0[B[fin]], INF))
                rows_l.append(np.where(np.isfinite(lbB[fin]), lbB[fin] - t0[B[fin]], -INF))
        if rows_A:
            GA = np.vstack(rows_A)
            gu = np.minimum(np.concatenate(rows_u), INF)
            gl = np.maximum(np.concatenate(rows_l), -INF)
        else:
            GA = np.zeros((0, ny))
            gu = gl = np.zeros(0)
        lbY = np.where(np.isfinite(qp.lb[Nn]), qp.lb[Nn], -INF)
        ubY = np.where(np.isfinite(qp.ub[Nn]), qp.ub[Nn], INF)
        bp = self.bin_pos_y
        lbY[bp] = np.maximum(lbY[bp], 0.0)
        ubY[bp] = np.minimum(ubY[bp], 1.0)
        d = np.diag(H).copy()
        pos_d = d[d > 1e-12]
        scale = float(np.median(pos_d)) if pos_d.size else 1.0
        isb = np.zeros(ny, bool)
        isb[bp] = True
        flat = (~isb) & (d <= 1e-10 * scale)
        _tm.append(time.perf_counter())
        # presolve: a flat variable without cost whose rows all relax in one direction is a
        # free slack: drop it with its rows, fill it in afterwards
        fill = []
        drop_rows = np.zeros(GA.shape[0], bool)
        keep = np.ones(ny, bool)
        nz = np.abs(GA) > 1e-14
        for j in np.flatnonzero(flat & (np.abs(f) <= 1e-14 * max(1.0, scale)) & (ubY >= INF)):
            rj = nz[:, j] & ~drop_rows
            aj = GA[rj, j]
            relaxable = np.all(np.where(aj > 0, gu[rj] >= INF, gl[rj] <= -INF))
            if not relaxable:
                continue
            if np.any(nz[rj][:, ~keep]):
                continue  # shares a row with an already dropped slack
            idx = np.flatnonzero(rj)
            fill.append((j, GA[idx].copy(), gl[idx].copy(), gu[idx].copy(), lbY[j]))
            drop_rows[idx] = True
            keep[j] = False
        _tm.append(time.perf_counter())
        # empty rows
        nrm = np.abs(GA).max(axis=1) if GA.size else np.zeros(GA.shape[0])
        infeasible = False
        empty = (nrm < 1e-12) & ~drop_rows
        if empty.any() and (np.any(gu[empty] < -1e-7) or np.any(gl[empty] > 1e-7)):
            infeasible = True
        rk = ~(empty | drop_rows)
        kp = np.flatnonzero(keep)
        GA = GA[np.ix_(rk, kp)]
        nrm = nrm[rk]
        gu, gl = gu[rk], gl[rk]
        lbK, ubK = lbY[kp].copy(), ubY[kp].copy()
        _tm.append(time.perf_counter())
        # rows on a single variable become simple bounds (cheap in DAQP)
        nzk = np.abs(GA) > 1e-14 * nrm[:, None]
        single = np.flatnonzero(nzk.sum(axis=1) == 1)
        if single.size:
            col = np.argmax(nzk[single], axis=1)
            a = GA[single, col]
            u = np.where(gu[single] >= INF, np.inf, gu[single]) / a
            l = np.where(gl[single] <= -INF, -np.inf, gl[single]) / a
            hi_b = np.where(a > 0, u, l)
            lo_b = np.where(a > 0, l, u)
            np.minimum.at(ubK, col, np.minimum(hi_b, INF))
            np.maximum.at(lbK, col, np.maximum(lo_b, -INF))
            rest = np.ones(GA.shape[0], bool)
            rest[single] = False
            GA, nrm, gu, gl = GA[rest], nrm[rest], gu[rest], gl[rest]
        gu = np.where(gu >= INF, INF, gu / nrm)
        gl = np.where(gl <= -INF, -INF, gl / nrm)
        GA = GA / nrm[:, None]
        if np.any(lbK > ubK + 1e-9) or np.any(gl > gu + 1e-9):
            infeasible = True
        H = H[np.ix_(kp, kp)]
        f = f[kp].copy()
        posz = -np.ones(ny, int)
        posz[kp] = np.arange(kp.size)
        bpz = posz[bp]
        flatz = flat[kp]
        _tm.append(time.perf_counter())
        # exact regularization of the binaries, tiny proximal weight on flat directions
        rho = self.rho_rel * scale
        delta = self.delta_rel * scale
        H[bpz, bpz] += 2 * rho
        f[bpz] -= rho
        H[flatz, flatz] += delta
        try:
            L = np.linalg.cholesky(H)
            ok = np.min(np.diag(L)) ** 2 > 1e-12 * scale
        except np.linalg.LinAlgError:
            ok = False
        if not ok:
            cz = np.flatnonzero(~np.isin(np.arange(kp.size), bpz))
            H[cz, cz] += delta
            L = np.linalg.cholesky(H)
        w = sla.solve_triangular(L, f, lower=True, check_finite=False)
        vv = 0.5 * float(w @ w)
        _tm.append(time.perf_counter())
        self.last_timing = np.diff(_tm)
        return Reduced(H=np.ascontiguousarray(H), f=f, c=c, vv=vv, A=np.ascontiguousarray(GA),
                       bu=np.concatenate([ubK, gu]), bl=np.concatenate([lbK, gl]),
                       bin_pos=bpz, T=T, t0=t0, keep=kp, slack_fill=fill,
                       infeasible=infeasible,
                       reg=dict(rho=rho, delta=delta, n_flat=int(flatz.sum()), n_dropped=len(fill)))


# ----------------------------------------------------------------------------- B&B
@dataclass
class MIQPResult:
    status: str  # optimal | user_limit | infeasible | infeasible_inaccurate | solver_error
    x: np.ndarray | None
    obj: float  # objective of x (original data), nan if none
    bound: float  # proven lower bound
    gap: float  # (obj - bound) / max(1, |obj|)
    nodes: int = 0
    qp_solves: int = 0
    solve_time: float = 0.0
    setup_time: float = 0.0
    incumbent_source: str = ""
    method: str = "python"

    def stats(self):
        return dict(nodes=self.nodes, qp_solves=self.qp_solves, bound=self.bound, gap=self.gap,
                    solve_time=self.solve_time, setup_time=self.setup_time,
                    incumbent_source=self.incumbent_source, method=self.method, status=self.status)


def _daqp():
    import daqp

    return daqp


class _QP:
    """A DAQP model over the reduced problem whose binary bounds change from node to node."""

    def __init__(self, red: Reduced, settings):
        daqp = _daqp()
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
            fb = bound - red.c + red.vv + 1e-9 * max(1.0, abs(red.vv))
        if fb != self._bound_on:
            self.m.settings = {"fval_bound": fb}
            self._bound_on = fb
        z, fval, flag, info = self.m.solve()
        self.solves += 1
        self.iters += int(info.get("iterations", 0))
        if flag == 1 or flag == 2:
            z = np.array(z)
            return 1, z, red.value(z)
        if flag == -1 or flag == -6:
            return -1, None, np.inf
        return flag, None, np.nan


def _fixed_solve(red, bits, z_start=None):
    """The QP with all bits fixed (cold DAQP solve, warm from ``z_start``); None if it fails."""
    daqp = _daqp()
    bu = red.bu.copy()
    bl = red.bl.copy()
    bu[red.bin_pos] = bits
    bl[red.bin_pos] = bits
    kw = dict(eps_prox=0.0)
    if z_start is not None:
        zs = np.array(z_start, float)
        zs[red.bin_pos] = bits
        kw["primal_start"] = zs
    z, fv, flag, _ = daqp.solve(red.H, red.f, red.A, bu, bl, np.zeros(bu.size, dtype=np.int32), **kw)
    return np.array(z) if flag in (1, 2) else None


def _gap(ub, lb):
    if not np.isfinite(ub):
        return np.inf
    return max(0.0, ub - lb) / max(1.0, abs(ub))


def solve_miqp(qp: QPData, binary_start=None, time_limit=None, rel_gap=1e-6, abs_gap=1e-9,
               method="python", node_limit=None, reducer: Reducer | None = None,
               branching="first", settings=None) -> MIQPResult:
    """Solve the MIQP exactly (to ``rel_gap``) by branch & bound over DAQP relaxations.

    ``binary_start``: values of the binaries (in ``qp.bin_idx`` order), e.g. the shifted
    previous plan; evaluated first (QP with the bits fixed) as incumbent.
    ``time_limit`` (s): on expiry, the best incumbent is returned with status ``user_limit``.
    ``branching``: ``"first"`` (earliest fractional bit = earliest horizon step) or ``"most"``.
    """
    t_start = time.perf_counter()
    reducer = reducer or Reducer()
    red = reducer.reduce(qp)
    nb = red.bin_pos.size
    t_setup = time.perf_counter() - t_start
    deadline = t_start + time_limit if time_limit else np.inf

    def finish(status, z, bound, nodes, solves, src):
        if z is None:
            return MIQPResult(status, None, np.nan, bound, np.inf, nodes, solves,
                              time.perf_counter() - t_start, t_setup, src, method)
        z = z.copy()
        bits = np.round(z[red.bin_pos])
        if np.any(np.abs(z[red.bin_pos] - bits) > 1e-12):
            # polish: the continuous part for exactly integral bits (consistent plan)
            zp = _fixed_solve(red, bits, z)
            if zp is not None:
                z = zp
                solves += 1
        z[red.bin_pos] = bits
        x = red.to_x(z)
        obj = qp.objective(x)
        # bound is in regularized units; the difference to the true objective is O(delta)
        return MIQPResult(status, x, obj, min(bound, obj), _gap(obj, bound), nodes, solves,
                          time.perf_counter() - t_start, t_setup, src, method)

    if red.infeasible:
        return finish("infeasible", None, np.inf, 0, 0, "")
    if method == "native":
        return _solve_native(red, binary_start, time_limit, rel_gap, settings, finish)

    Q = _QP(red, settings)
    ub, z_inc, src = np.inf, None, ""

    def tol(u):
        return max(abs_gap, rel_gap * max(1.0, abs(u)))

    def try_incumbent(bits, label):
        nonlocal ub, z_inc, src
        st, z, fv = Q.solve(bits, bits, None)
        if st == 1 and fv < ub:
            ub, z_inc, src = fv, z, label

    if binary_start is not None:
        bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
        if bits.size == nb:
            try_incumbent(bits, "warm_start")

    stack = [(np.zeros(nb), np.ones(nb), -np.inf)]  # depth first: (lo, hi, parent bound)
    nodes = 0
    root_bound = -np.inf
    limit_hit = False
    while stack:
        if time.perf_counter() > deadline or (node_limit and nodes >= node_limit):
            limit_hit = True
            break
        lo, hi, pb = stack.pop()
        if pb >= ub - tol(ub):
            continue
        nodes += 1
        st, z, fv = Q.solve(lo, hi, ub - tol(ub) if np.isfinite(ub) else None)
        if st == -1:
            continue  # infeasible, or its bound is >= the incumbent (DAQP's dual bound)
        if st != 1:
            if np.all(lo == hi):
                continue
            z, fv = None, pb  # numerical failure: branch without a bound (safe)
        if nodes == 1:
            root_bound = fv
        if fv >= ub - tol(ub):
            continue
        free = np.flatnonzero(lo < hi)
        if z is not None:
            zb = z[red.bin_pos]
            frac = np.minimum(zb - lo, hi - zb)
            fr = free[frac[free] > _INT_TOL]
        else:
            zb = 0.5 * (lo + hi)
            frac = np.full(nb, 0.5)
            fr = free
        if fr.size == 0:
            if free.size and np.any(np.abs(zb[free] - np.round(zb[free])) > 1e-9):
                try_incumbent(np.round(zb), "leaf")  # nearly integral: fix exactly
            elif fv < ub:
                ub, z_inc, src = fv, z, "relaxation"
            continue
        if nodes == 1:
            try_incumbent(np.round(zb), "rounding")
            if fv >= ub - tol(ub):
                continue
        j = fr[0] if branching == "first" else fr[np.argmax(frac[fr])]
        lo_up = lo.copy()
        lo_up[j] = 1.0
        hi_dn = hi.copy()
        hi_dn[j] = 0.0
        up, dn = (lo_up, hi, fv), (lo, hi_dn, fv)
        stack += [dn, up] if zb[j] >= 0.5 else [up, dn]
    stats = (nodes, Q.solves)
    if limit_hit:
        bound = min([b for _, _, b in stack] + [ub]) if nodes > 1 else root_bound
        if z_inc is None:
            return finish("infeasible_inaccurate", None, bound, *stats, "")
        return finish("user_limit", z_inc, bound, *stats, src)
    if z_inc is None:
        return finish("infeasible", None, np.inf, *stats, "")
    return finish("optimal", z_inc, ub, *stats, src)


def _solve_native(red, binary_start, time_limit, rel_gap, settings, finish):
    """DAQP's own depth-first B&B (binary sense flags on the bits' simple bounds)."""
    daqp = _daqp()
    nb = red.bin_pos.size
    sense = np.zeros(red.bu.size, dtype=np.int32)
    sense[red.bin_pos] = 16
    st = dict(eps_prox=0.0, rel_subopt=rel_gap)
    if time_limit:
        st["time_limit"] = time_limit
    st.update(settings or {})
    ub, src, z_ws, solves = np.inf, "", None, 0
    if binary_start is not None:
        bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
        if bits.size == nb:
            bu = red.bu.copy()
            bl = red.bl.copy()
            bu[red.bin_pos] = bits
            bl[red.bin_pos] = bits
            z, fv, flag, _ = daqp.solve(red.H, red.f, red.A, bu, bl, np.zeros_like(sense),
                                        eps_prox=0.0)
            solves += 1
            if flag == 1:
                z_ws = np.array(z)
                ub, src = red.value(z_ws), "warm_start"
    if np.isfinite(ub):  # the B&B's fval_bound is in objective units (it adds vv itself)
        st["fval_bound"] = ub - red.c + 1e-9 * max(1.0, abs(ub))
    z, fv, flag, info = daqp.solve(red.H, red.f, red.A, red.bu, red.bl, sense, **st)
    nodes = int(info.get("nodes", 0))
    if flag == 1:
        z = np.array(z)
        return finish("optimal", z, red.value(z), nodes, solves + nodes, "bnb")
    if flag == -1:
        if z_ws is not None:  # nothing better than the warm start
            return finish("optimal", z_ws, ub, nodes, solves + nodes, src)
        return finish("infeasible", None, np.inf, nodes, solves + nodes, "")
    if z_ws is not None:
        return finish("user_limit", z_ws, -np.inf, nodes, solves + nodes, src)
    return finish("infeasible_inaccurate", None, -np.inf, nodes, solves + nodes, "")


# ----------------------------------------------------------------------------- CVXPY
class DAQP_BNB(QpSolver):
    """CVXPY custom solver: exact MIQP by branch & bound over DAQP.

    Solver options (``prob.solve(solver=DAQP_BNB(), **opts)``):
      time_limit (s), rel_gap (1e-6), abs_gap (1e-9), binary_start (bits in the problem's
      boolean-entry order, e.g. the shifted previous plan), bnb ("python" | "native"),
      branching ("first" | "most"), node_limit, daqp (dict of DAQP settings).
    With ``warm_start=True`` and no ``binary_start``, the boolean variables' current values
    are used as the starting incumbent.
    """

    MIP_CAPABLE = True
    BOUNDED_VARIABLES = True
    REQUIRES_CONSTR = False
    STATUS = {"optimal": s.OPTIMAL, "user_limit": s.USER_LIMIT, "infeasible": s.INFEASIBLE,
              "infeasible_inaccurate": s.INFEASIBLE_INACCURATE, "solver_error": s.SOLVER_ERROR}

    _blas_done = False

    def __init__(self, blas_threads=1, **defaults):
        """``blas_threads``: OpenBLAS threads to set for the process once (None = leave alone).

        Instances with the same defaults compare equal, so CVXPY's compiled-chain cache
        (keyed by the solver) survives ``solve(solver=DAQP_BNB())`` with a new instance.
        """
        self.defaults = defaults
        self._reducers = {}
        if blas_threads and not DAQP_BNB._blas_done:
            limit_blas_threads(blas_threads)
            DAQP_BNB._blas_done = True

    def __eq__(self, other):
        return isinstance(other, DAQP_BNB) and other.defaults == self.defaults

    def __hash__(self):
        return hash(("DAQP_BNB", tuple(sorted((k, repr(v)) for k, v in self.defaults.items()))))

    def name(self):
        return "DAQP_BNB"

    def import_solver(self) -> None:
        import daqp  # noqa: F401

    def cite(self, data):
        return "DAQP (Arnstrom, Bemporad, Axehill 2022) with a branch & bound of sumo-eacc"

    def apply(self, problem):
        data, inv = super().apply(problem)
        vals = []
        have = True
        for var in problem.variables:
            if var.value is None:
                have = False
                break
            vals.append(np.asarray(var.value, float).ravel(order="F"))
        if have and vals and data[s.BOOL_IDX]:
            data["init_value"] = np.concatenate(vals)
        return data, inv

    def solve_via_data(self, data, warm_start: bool, verbose: bool, solver_opts, solver_cache=None):
        opts = dict(self.defaults)
        opts.update(solver_opts or {})
        qp = QPData.from_cvxpy(data)
        start = opts.get("binary_start")
        if start is None and warm_start and "init_value" in data:
            start = np.asarray(data["init_value"])[qp.bin_idx]
        key = data.get(s.PARAM_PROB, None)
        key = id(key) if key is not None else None
        red = self._reducers.get(key)
        if red is None:
            red = self._reducers[key] = Reducer()
        return solve_miqp(qp, binary_start=start, time_limit=opts.get("time_limit"),
                          rel_gap=opts.get("rel_gap", 1e-6), abs_gap=opts.get("abs_gap", 1e-9),
                          method=opts.get("bnb", "python"), node_limit=opts.get("node_limit"),
                          reducer=red, branching=opts.get("branching", "first"),
                          settings=opts.get("daqp"))

    def invert(self, res: MIQPResult, inverse_data):
        status = self.STATUS.get(res.status, s.SOLVER_ERROR)
        attr = {s.SOLVE_TIME: res.solve_time, s.SETUP_TIME: res.setup_time,
                s.NUM_ITERS: res.nodes, s.EXTRA_STATS: res.stats()}
        if res.x is not None:
            primal = {inverse_data[self.VAR_ID]: res.x}
            # res.obj includes the offset already? no: QPData.offset is 0 here
            return Solution(status, res.obj + inverse_data[s.OFFSET], primal, {}, attr)
        return failure_solution(status, attr)
