"""Exact mixed-integer QP solves for the HMPC-EACC by branch & bound over DAQP (issue #6).

The builder's DPP problem is a convex MIQP: quadratic objective, linear constraints, binary
engine bits. ``DAQP_BNB`` is a CVXPY custom solver for that class::

    prob.solve(solver=DAQP_BNB(), time_limit=0.1, binary_start=n_shifted)

Options (keyword arguments of ``solve``): ``time_limit`` (s), ``binary_start`` (bits in the
order of the problem's boolean entries, e.g. the shifted previous plan; evaluated first as
incumbent), ``rel_gap`` (1e-6), ``abs_gap`` (1e-9), ``bnb`` ("native" = DAQP's own
depth-first B&B in C, default; "python" = ours, with the options below), ``branching``
("first" = earliest fractional bit, i.e. earliest horizon step; "most"), ``relaxation``
("auto" = on from 10 binaries; True/False: perspective-cut + binary envelope node
relaxation, python B&B only, see below), ``node_limit`` (python), ``daqp`` (dict of DAQP
settings).
``warm_start=True`` with the boolean variable's ``value`` set works as ``binary_start`` too.

How: on CVXPY's QP standard form (min 1/2 x'Px + q'x, Ax = b, Fx <= g, lb <= x <= ub,
boolean indices) it

1. eliminates the equalities (dynamics, CVXPY's auxiliaries) by a basic/non-basic split over
   continuous variables (basis chosen once, sparse LU per solve) and presolves: free slacks
   without cost (e.g. a gap slack whose weight is switched off) are dropped and filled in
   afterwards, single-variable rows become bounds;
2. makes the reduced Hessian positive definite without changing the MIQP: each binary gets
   ``rho (n^2 - n)`` (zero at n in {0, 1}, <= 0 between: relaxations stay lower bounds);
   continuous directions still without curvature get a tiny ``delta`` (objective error
   <= delta/2 |x|^2, ~1e-9 relative; the returned objective is recomputed from CVXPY's data);
3. branch & bound with DAQP. Default (``bnb="native"``): DAQP's own B&B on the reduced MIQP,
   pruned from the start by the exact value of ``binary_start`` (``fval_bound``); on a time
   limit the best incumbent is returned with its gap to the root relaxation. Measured on the
   recorded corridor steps it is 1.2-2x faster than the Python B&B below at N = 8 / 15 / 25
   (median and tail), because DAQP keeps its factorization from node to node.
   ``bnb="python"``: incumbents from ``binary_start`` and root rounding (QP with the
   bits fixed), pruning by DAQP's dual bound (``fval_bound``: a node stops as soon as its dual
   objective exceeds the incumbent), depth first, nearer child first; the result is polished
   by a QP with exactly integral bits, so the plan satisfies the constraints to ~1e-9.
   ``relaxation=True``: nodes solve a tighter relaxation, exact at 0/1 points: squares of
   semicontinuous expressions (detected: x = 0 when n = 0 via rows x <= u n, x >= l n) are
   replaced by tangent cuts of their perspective x^2/n, and squares among binaries (the
   switching cost zeta (n_k - n_{k-1})^2) by their convex envelope zeta |n_k - n_{k-1}|;
   leaves are evaluated with the exact QP. Far fewer nodes (N=25 closed loop: median 19
   instead of 700+), each a bigger QP: off by default below 10 binaries (N=8), where the
   plain relaxation is slightly faster at the median.

Statuses (``problem.status``): ``optimal`` (relative gap <= ``rel_gap``), ``user_limit``
(time/node limit with an incumbent: the best plan is returned, the proven gap is in
``problem.solver_stats.extra_stats["gap"]``, ``bound`` the proven lower bound),
``infeasible`` (proven), ``infeasible_inaccurate`` (a limit hit before any incumbent: CVXPY's
own convention for it, as for Gurobi; ``extra_stats["status"]`` then says
``limit_no_incumbent``, which ``solvers.solve`` reports as its own status), ``solver_error``.
``extra_stats``: nodes, qp_solves, bound, gap, solve/setup time, status, incumbent_source
(warm_start | all_on | rounding | relaxation | leaf | bnb), method.

``solve_miqp(QPData, ...)`` is the same solver without CVXPY; ``CompiledProblem`` (in
``compiled.py``) skips CVXPY's per-solve overhead. Each solve runs OpenBLAS single-threaded
(option ``blas_threads``, default 1; ``openblas_threads`` sets it for the call and restores the
previous count): on the shared 2-core machine multi-threaded BLAS made the small dense
products up to 100x slower. Importing or constructing the solver changes no process state.

Without ``time_limit`` (the project's default, deterministic mode) nothing here looks at the
clock: the result depends only on the data and the options. DAQP's own B&B has no node or
total-iteration limit (its ``iter_limit`` is per node QP), so the native path then runs to its
proven optimum; ``node_limit`` bounds the Python B&B only.
"""

from __future__ import annotations

import contextlib
import os
import time
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import cvxpy.settings as s
from cvxpy.reductions.solution import Solution, failure_solution
from cvxpy.reductions.solvers.qp_solvers.qp_solver import QpSolver

INF = 1e30  # DAQP's infinity
#: Default branch & bound: DAQP's own (C, depth first, hot-started node QPs). Measured on the
#: recorded corridor steps (issue #6) it beats the Python B&B at N = 8, 15 and 25, with or
#: without the perspective relaxation: the Python loop re-factors DAQP's working set at every
#: node, DAQP's own B&B only adds or removes the branched bound.
DEFAULT_BNB = "native"
AUTO_RELAXATION_BITS = 10  # relaxation="auto": perspective relaxation from this many binaries on
_INT_TOL = 1e-6  # a relaxation value within this of 0/1 counts as integral
_POLISH_TOL = 1e-12  # bits further than this from 0/1 get a polishing QP (rounding alone: ~1e-7 errors)
#: theta of ``perspective_shift`` in the native B&B (0 = off); option ``perspective_theta``
#: (``SolverOptions.perspective_theta`` in the project)
PERSPECTIVE_THETA = 1.0
#: ``perspective_reference``: a square family that is off over the whole warm start is shifted
#: around this fraction of its last on values. At x = 0 the shift's relaxation is loose by
#: 1/2 p t^2 n (1 - n) (quadratic in t), on the ray x = n t it is tight; measured on the
#: recorded N = 15 corridor (6216 steps): B&B nodes mean 35.0 / 19.7 / 20.8 / 24.1 and DAQP
#: iterations 239 / 213 / 218 / 254 for 1.0 / 0.6 / 0.5 / 0.4 (a standing bus behind a stopped
#: leader: 25 -> 1.2 nodes); N = 8: nodes 10.7 -> 4.7. Any value is exact.
OFF_FAMILY_KAPPA = 0.6
#: quadratic slacks as DAQP soft rows in the native B&B (``soft_form``); option ``soft_slacks``
SOFT_SLACKS = True
#: OpenBLAS threads during a solve (option ``blas_threads``; None = leave OpenBLAS alone)
BLAS_THREADS = 1
DAQP_CLOCK_NODES = 32  # DAQP's B&B checks its time limit every this many nodes (measured)
#: Real-time mode: at most this share of the time limit is held back from DAQP's B&B for what a
#: time-out still needs (setup, root bound, all-on sequence, polish, DAQP's clock granularity).
#: The running estimates jump up after one slow step; uncapped, one preempted solve left DAQP
#: ~0.1 ms for many later steps.
RESERVE_MAX_FRACTION = 0.25

_OPENBLAS = None


def _openblas():
    """(get, set) thread-count functions of the OpenBLAS copies shipped with numpy and scipy."""
    global _OPENBLAS
    if _OPENBLAS is None:
        import ctypes
        import glob

        import numpy
        import scipy

        found = []
        for m in (numpy, scipy):
            d = os.path.join(os.path.dirname(m.__file__), "..", f"{m.__name__}.libs")
            for lib in sorted(glob.glob(os.path.join(d, "*openblas*"))):
                try:
                    h = ctypes.CDLL(lib)  # the copy numpy / scipy loaded (same file)
                except OSError:
                    continue
                for prefix in ("scipy_openblas", "openblas"):
                    for suffix in ("64_", ""):
                        get = getattr(h, f"{prefix}_get_num_threads{suffix}", None)
                        put = getattr(h, f"{prefix}_set_num_threads{suffix}", None)
                        if get is not None and put is not None:
                            get.restype, put.argtypes = ctypes.c_int, [ctypes.c_int]
                            found.append((get, put))
                            break
                    else:
                        continue
                    break
        _OPENBLAS = found
    return _OPENBLAS


@contextlib.contextmanager
def openblas_threads(n=1):
    """OpenBLAS (numpy's and scipy's) with ``n`` threads inside the block, the previous counts
    restored after it (n = None: no change). The solver's dense algebra is small: on a shared
    machine a multi-threaded OpenBLAS made 100x200 products and LU solves up to 100x slower
    (threads spin against the other processes). A few µs per use."""
    libs = _openblas() if n else []
    saved = [get() for get, _ in libs]
    for (_, put), old in zip(libs, saved):
        if old != n:
            put(n)
    try:
        yield
    finally:
        for (_, put), old in zip(libs, saved):
            if old != n:
                put(old)


def limit_blas_threads(n=1):
    """Set the OpenBLAS threads of numpy and scipy for the whole process (for tools that want it
    once; the solver itself scopes it per solve, see ``openblas_threads``). Returns how many
    libraries were set."""
    libs = _openblas()
    for _, put in libs:
        put(n)
    return len(libs)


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
    T: sp.csr_matrix  # x = T y + t0
    t0: np.ndarray
    keep: np.ndarray  # positions in y of z
    slack_fill: list  # (pos in y, coefficients row over y, lower, upper, lb) for dropped slacks
    infeasible: bool = False
    rel: "Relaxation | None" = None  # tighter node relaxation (None: nodes use this problem)
    squares: tuple | None = None  # semicontinuous squares (``perspective_shift``), native B&B only
    reg: dict = field(default_factory=dict)

    def to_x(self, z):
        y = np.zeros(self.T.shape[1])
        y[self.keep] = z[: self.keep.size]
        for j, rows, lo, hi, lbj in self.slack_fill:
            aj = rows[:, j]
            y[j] = 0.0
            y[j] = _fill_value(rows @ y, aj, lo, hi, lbj)
        return np.asarray(self.T @ y).ravel() + self.t0

    def value(self, z):
        """Regularized reduced objective (used for bounds inside the B&B)."""
        return float(0.5 * z @ (self.H @ z) + self.f @ z + self.c)


def _fill_value(rest, aj, lo, hi, lbj):
    """Smallest y_j >= lbj with lo <= rest + aj y_j <= hi on the rows it relaxes (zero cost)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        c1 = np.where((aj > 0) & (lo > -INF), (lo - rest) / aj, -np.inf)
        c2 = np.where((aj < 0) & (hi < INF), (hi - rest) / aj, -np.inf)
    v = max(c1.max(initial=-np.inf), c2.max(initial=-np.inf))
    if np.isfinite(lbj):
        return max(v, lbj)
    return v if np.isfinite(v) else 0.0


@dataclass
class Relaxation:
    """Node relaxation over [z, extra variables]: a lower bound, exact at 0/1 points."""

    H: np.ndarray
    f: np.ndarray
    c: float
    vv: float
    A: np.ndarray
    bu: np.ndarray
    bl: np.ndarray
    bin_pos: np.ndarray
    bias: float = 0.0  # value() may exceed the true relaxation bound by at most this

    def value(self, z):
        return float(0.5 * z @ (self.H @ z) + self.f @ z + self.c - self.bias)


def _regularize(H, f, bpz, flat, rho, delta, scale):
    """rho (n^2 - n) on binaries (exact at 0/1), delta on flat directions; returns H, f, vv."""
    H[bpz, bpz] += 2 * rho
    f[bpz] -= rho
    H[flat, flat] += delta
    try:
        L = np.linalg.cholesky(H)
        ok = np.min(np.diag(L)) ** 2 > 1e-12 * scale
    except np.linalg.LinAlgError:
        ok = False
    if not ok:
        cz = np.setdiff1d(np.arange(H.shape[0]), bpz)
        H[cz, cz] += delta
        L = np.linalg.cholesky(H)
    w = sla.solve_triangular(L, f, lower=True, check_finite=False)
    return H, f, 0.5 * float(w @ w)


def _median(a):
    """np.median of a 1-D array (same value, a tenth of its overhead on ~100 entries)."""
    b = np.sort(a)
    k = b.size // 2
    return float(b[k]) if b.size % 2 else float(0.5 * (b[k - 1] + b[k]))


def _pattern_hash(*mats):
    mats = [m if hasattr(m, "indptr") else sp.csr_matrix(m) for m in mats]
    return tuple((m.shape, hash(m.indptr.tobytes()), hash(m.indices.tobytes())) for m in mats)


class _PerspectiveStructure:
    """Which squares 1/2 P_ii x_i^2 are of a semicontinuous x_i (x_i = 0 when n_b = 0).

    x_j is "on/off with n_b" when rows g_j x_j + g_b n_b <= 0 bound it from above (g_j > 0)
    and from below (g_j < 0, or the bound x_j >= 0); an auxiliary x_i = sum a_j x_j
    (equality with zero right-hand side) of such x_j with the same n_b is too. The structure
    is found once per sparsity pattern; the ranges of x_i (when on) are recomputed per solve.
    """

    def __init__(self, qp: QPData, tol=1e-12):
        self.ok = False
        n = qp.n
        isbin = np.zeros(n, bool)
        isbin[qp.bin_idx] = True
        P = qp.P.tocsr()
        rn = np.diff(P.indptr)
        one = np.flatnonzero(rn == 1)
        D = one[P.indices[P.indptr[one]] == one]
        G = qp.G.tocsr()
        gn = np.diff(G.indptr)
        rows2 = np.flatnonzero(gn == 2)
        if D.size == 0 or rows2.size == 0:
            return
        st = G.indptr[rows2]
        c1, c2 = G.indices[st], G.indices[st + 1]
        b1, b2 = isbin[c1], isbin[c2]
        okr = b1 ^ b2
        self.rows = rows2[okr]
        self.pj = np.where(b2, st, st + 1)[okr]  # data positions of the continuous entry
        self.pb = np.where(b2, st + 1, st)[okr]
        self.j = G.indices[self.pj]
        self.b = G.indices[self.pb]
        # candidate auxiliaries: diag-only squares defined by an equality
        A = qp.Aeq.tocsr()
        AC = A.tocsc()
        aux = []
        for i in D:
            for r in AC.indices[AC.indptr[i]:AC.indptr[i + 1]]:
                cols = A.indices[A.indptr[r]:A.indptr[r + 1]]
                if cols.size >= 2:
                    aux.append((i, r))
                    break
        self.D = D
        self.aux = aux
        self.aux_rows = np.array([r for _, r in aux], int)
        self.ok = True

    def signature(self, qp: QPData, tol=1e-12) -> bytes:
        """Everything ``terms`` uses to decide which squares are on/off (signs, zeros, finite
        bounds), not the ranges: equal signatures give the same (squares, bits)."""
        G = qp.G.tocsr()
        h = qp.h[self.rows]
        gj, gb = G.data[self.pj], G.data[self.pb]
        aux_r = self.aux_rows
        masks = [np.abs(h) <= tol, gj > 0, gj < 0, gb * gj <= 0, qp.lb >= 0, np.isfinite(qp.lb),
                 np.isfinite(qp.ub), np.abs(qp.beq[aux_r]) <= tol, qp.P.diagonal()[self.D] > 0]
        return np.packbits(np.concatenate(masks)).tobytes()

    def onoff_squares(self, qp: QPData):
        """(indices, bits, P_ii) of the squares 1/2 P_ii x_i^2 with x_i = 0 whenever its bit is
        0 (as ``terms``, cached per ``signature``; ranges are not needed here), or None."""
        sig = self.signature(qp)
        seen = self.__dict__.setdefault("_onoff_by_sig", {})
        if sig not in seen:  # closed loop revisits a few dozen signatures: keep them all
            if len(seen) >= 512:
                seen.clear()
            t = self.terms(qp)
            seen[sig] = None if t is None else (t[0], t[1])
        onoff = seen[sig]
        if onoff is None:
            return None
        idx, bidx = onoff
        return idx, bidx, qp.P.diagonal()[idx]

    def terms(self, qp: QPData, tol=1e-12):
        n = qp.n
        G = qp.G.tocsr()
        h = qp.h[self.rows]
        gj, gb = G.data[self.pj], G.data[self.pb]
        valid = (np.abs(h) <= tol) & (gj != 0)
        ratio = np.where(valid, -gb / np.where(gj != 0, gj, 1.0), 0.0)
        up = valid & (gj > 0) & (ratio >= 0)
        lo_r = valid & (gj < 0)
        upper = np.full(n, np.inf)
        lower = np.full(n, -np.inf)
        np.minimum.at(upper, self.j[up], ratio[up])
        np.maximum.at(lower, self.j[lo_r], ratio[lo_r])
        ub_of = -np.ones(n, int)
        lb_of = -np.ones(n, int)
        ub_of[self.j[up]] = self.b[up]
        lb_of[self.j[lo_r]] = self.b[lo_r]
        # a variable bounded by two different binaries is left alone
        cnt_u = np.bincount(self.j[up], minlength=n)
        same_u = np.zeros(n, bool)
        if up.any():
            bmin = np.full(n, n + 1)
            bmax = np.full(n, -1)
            np.minimum.at(bmin, self.j[up], self.b[up])
            np.maximum.at(bmax, self.j[up], self.b[up])
            same_u = (cnt_u > 0) & (bmin == bmax)
        has_lo = (lb_of >= 0) & (lb_of == ub_of)
        onoff = np.where(same_u & (has_lo | ((lb_of < 0) & (qp.lb >= 0))), ub_of, -1)
        lo = np.where(has_lo, np.maximum(lower, qp.lb), qp.lb)
        hi = np.minimum(upper, qp.ub)
        A = qp.Aeq.tocsr()
        for i, r in self.aux:
            if onoff[i] >= 0 or abs(qp.beq[r]) > tol:
                continue
            cols = A.indices[A.indptr[r]:A.indptr[r + 1]]
            vals = A.data[A.indptr[r]:A.indptr[r + 1]]
            sel = cols == i
            if not sel.any():
                continue
            ai = vals[sel][0]
            oc, ov = cols[~sel], -vals[~sel] / ai
            ob = onoff[oc]
            if ob.size == 0 or np.any(ob < 0) or np.any(ob != ob[0]):
                continue
            onoff[i] = ob[0]
            lo[i] = np.sum(np.where(ov > 0, ov * lo[oc], ov * hi[oc]))
            hi[i] = np.sum(np.where(ov > 0, ov * hi[oc], ov * lo[oc]))
        D = self.D
        diag = qp.P.diagonal()
        sel = D[(onoff[D] >= 0) & (diag[D] > 0)]
        sel = sel[np.isfinite(lo[sel]) & np.isfinite(hi[sel])]
        if sel.size == 0:
            return None
        return sel, onoff[sel], lo[sel], hi[sel], diag[sel]


def _squares_over_z(idx, bidx, qp, T, t0, kp, posz, bin_pos_y, t0_tol, keep):
    """Rows a_i over z of the squares' x_i = a_i'z and their bits' positions in z: (A, bz, sel)
    for the squares in ``keep`` whose x_i has no constant (|t0| <= ``t0_tol``) and no dropped
    slack in its expression; None if none qualifies."""
    ybin = -np.ones(qp.n, int)
    ybin[qp.bin_idx] = bin_pos_y
    Ti = T[idx]
    rowof = np.repeat(np.arange(idx.size), np.diff(Ti.indptr))
    dropped = np.bincount(rowof, weights=(posz[Ti.indices] < 0).astype(float), minlength=idx.size)
    sel = np.flatnonzero(keep & (np.abs(t0[idx]) <= t0_tol) & (dropped == 0))
    if sel.size == 0:
        return None
    return T[idx[sel]][:, kp].toarray(), posz[ybin[bidx[sel]]], sel


def _semicontinuous_squares(terms, qp, T, t0, kp, posz, bin_pos_y):
    """The squares 1/2 p_i x_i^2 with x_i = a_i'z (no constant, no dropped slack) and x_i = 0
    whenever its bit is 0: (rows a_i over z, the bits' positions in z, p_i, lo_i, hi_i), or None.
    Negligible squares (< 1e-3 of the largest over their range) are left out."""
    idx, bidx, lo, hi, pii = terms
    mag = 0.5 * pii * np.maximum(lo ** 2, hi ** 2)
    rows = _squares_over_z(idx, bidx, qp, T, t0, kp, posz, bin_pos_y, 1e-12 * (1 + np.abs(hi)),
                           mag > 1e-3 * max(1e-300, mag.max()))
    if rows is None:
        return None
    A, bz, sel = rows
    return A, bz, pii[sel], lo[sel], hi[sel]


def perspective_reference(squares, z, memory=None, tol=1e-9):
    """Reference values t for ``perspective_shift``: each square's value at z (the warm start),
    and where its bit is off there (value 0, which would leave the square unshifted) the value
    of the nearest step with the engine on, of the same square family (squares sharing one bit
    are told apart by their order). A family that is off throughout takes ``OFF_FAMILY_KAPPA``
    times the values of the last call (``memory``, kept unscaled), if any. Measured at N = 15
    (closed loop): B&B nodes median 37 -> 16 against the warm start's values alone."""
    A, bz = squares[0], squares[1]
    t = A @ z
    key = bz.tobytes()
    fam = memory.get("persp_fam") if memory is not None else None
    if fam is None or fam[0] != key:
        occ = np.zeros(bz.size, int)
        seen: dict = {}
        for i, b in enumerate(bz.tolist()):
            occ[i] = seen.get(b, 0)
            seen[b] = occ[i] + 1
        groups = [np.flatnonzero(occ == k)[np.argsort(bz[occ == k], kind="stable")] for k in range(occ.max() + 1)]
        fam = (key, groups)
        if memory is not None:
            memory["persp_fam"] = fam
    last = memory.get("persp_t") if memory is not None else None
    if last is not None and (last[0] != key):
        last = None
    out = t.copy()
    memg = []
    for g in fam[1]:
        tv = t[g]
        on = np.flatnonzero(np.abs(tv) > tol)
        if on.size == 0:
            if last is not None:
                out[g] = last[1][g]
                memg.append(g)
            continue
        j = np.arange(g.size)
        k = np.clip(np.searchsorted(on, j), 0, on.size - 1)
        km = np.clip(k - 1, 0, on.size - 1)
        near = np.where(np.abs(on[km] - j) <= np.abs(on[k] - j), on[km], on[k])
        out[g] = np.where(np.abs(tv) > tol, tv, tv[near])
    if memory is not None:
        memory["persp_t"] = (key, out)
    if memg and OFF_FAMILY_KAPPA != 1.0:  # kept unscaled in memory, scaled for this step only
        out = out.copy()
        for g in memg:
            out[g] *= OFF_FAMILY_KAPPA
    return out


def perspective_shift(H, f, squares, t, theta=1.0):
    """Exact reformulation of the semicontinuous squares that tightens the relaxation.

    For a square 1/2 p x^2 with x = a'z, x = 0 when its bit n = 0, and any reference value t:
    1/2 p x^2 = 1/2 p x^2 + theta p t (1/2 t (n^2 - n) + x (1 - n)) at every point with n in
    {0, 1} that satisfies the constraints (the added term vanishes there), so the MIQP is
    unchanged; the Hessian block p[(a - theta t e)(a - theta t e)' + theta (1 - theta) t^2 e e']
    stays PSD for theta in [0, 1]. With theta = 1 the term equals its perspective p x^2 / (2n)
    on the ray x = n t, so relaxations near the reference (``perspective_reference``) are
    nearly as tight as the perspective relaxation, in a plain QP: DAQP's own B&B can use it.
    ``t``: one value per square. Returns new (H, f).
    """
    A, bz, p = squares[:3]
    c = theta * p * t
    H = H.copy()
    f = f.copy()
    np.add.at(H, (bz, bz), theta * p * t * t)
    np.add.at(f, bz, -0.5 * theta * p * t * t)
    f += A.T @ c
    M = np.zeros_like(H)
    np.add.at(M, bz, c[:, None] * A)  # rows bz: sum of c_i a_i'
    H -= M + M.T
    return 0.5 * (H + H.T), f


def _perspective_relaxation(terms, qp, T, t0, kp, posz, bin_pos_y, H, f, A, gu, gl, lb, ub, flat,
                            n_cuts, theta):
    """Replace 1/2 P_ii x_i^2 by 1/2 P_ii (theta x_i^2 + (1 - theta) s_i tau_i) with
    s_i tau_i >= 2 r x_i - r^2 n_b for cut ratios r: tangents of the perspective x_i^2 / n_b,
    a lower bound of the term for fractional n_b, equal to it at n_b in {0, 1} up to the
    tangent gap (leaves are solved with the exact objective).
    """
    sc = _semicontinuous_squares(terms, qp, T, t0, kp, posz, bin_pos_y)
    if sc is None:
        return H, f, A, gu, gl, lb, ub, flat, 0
    Tz, bz, p, los, his = sc
    nz = H.shape[0]
    k = bz.size
    sig = np.maximum(np.maximum(los ** 2, his ** 2), 1e-12)
    H = H - (1 - theta) * (Tz.T * p) @ Tz
    H = 0.5 * (H + H.T)
    Hn = np.zeros((nz + k, nz + k))
    Hn[:nz, :nz] = H
    fn = np.concatenate([f, 0.5 * (1 - theta) * p * sig])
    # cut ratios: n_cuts points of [lo, hi] without 0 (tau >= 0 is the tangent at 0)
    frac = np.linspace(0.0, 1.0, n_cuts)
    rs = los[:, None] + (his - los)[:, None] * frac[None, :]  # k x n_cuts
    keepr = np.abs(rs) > 1e-12 * (1 + np.abs(his[:, None]))
    tt, cc = np.nonzero(keepr)
    r = rs[tt, cc]
    R = np.zeros((tt.size, nz + k))
    R[:, :nz] = 2 * r[:, None] * Tz[tt]
    R[np.arange(tt.size), bz[tt]] -= r * r
    R[np.arange(tt.size), nz + tt] = -sig[tt]
    R /= np.maximum(1.0, np.abs(R).max(axis=1))[:, None]
    An = np.vstack([np.hstack([A, np.zeros((A.shape[0], k))]), R])
    gu = np.concatenate([gu, np.zeros(R.shape[0])])
    gl = np.concatenate([gl, np.full(R.shape[0], -INF)])
    lb = np.concatenate([lb, np.zeros(k)])
    ub = np.concatenate([ub, np.ones(k)])  # tau = s*tau' with tau' <= 1 at any optimum
    dn = np.diag(Hn)[:nz]
    pos = dn[dn > 1e-12]
    sc = float(np.median(pos)) if pos.size else 1.0
    flat = np.concatenate([flat | (dn <= 1e-10 * sc), np.ones(k, bool)])
    return Hn, fn, An, gu, gl, lb, ub, flat, k


def _binary_envelope(H, f, A, gu, gl, lb, ub, flat, bp, scale):
    """Replace the quadratic terms among binaries by their convex envelope (exact at 0/1).

    Applies when the binaries have no Hessian coupling to continuous variables. Diagonal
    terms h n^2 -> h n (n^2 = n); each pair term c n_i n_j gets a variable u in [0, 1] with
    cost c u and rows u <= n_i, u <= n_j (c < 0: u = min) or u >= n_i + n_j - 1 (c > 0:
    u = max(0, n_i + n_j - 1)). For the switching cost zeta (n_k - n_{k-1})^2 this gives
    zeta |n_k - n_{k-1}|, its convex envelope, instead of the much weaker square.
    """
    nz = H.shape[0]
    cont = np.setdiff1d(np.arange(nz), bp)
    tol = 1e-12 * max(1.0, scale)
    if cont.size and np.abs(H[np.ix_(bp, cont)]).max(initial=0.0) > tol:
        return H, f, A, gu, gl, lb, ub, flat, 0
    Hbb = H[np.ix_(bp, bp)].copy()
    if np.abs(Hbb).max(initial=0.0) <= tol:
        return H, f, A, gu, gl, lb, ub, flat, 0
    f = f.copy()
    f[bp] += 0.5 * np.diag(Hbb)
    iu, ju = np.triu_indices(bp.size, 1)
    cval = Hbb[iu, ju]
    sel = np.abs(cval) > tol
    iu, ju, cval = bp[iu[sel]], bp[ju[sel]], cval[sel]
    k = cval.size
    Hn = np.zeros((nz + k, nz + k))
    Hn[:nz, :nz] = H
    Hn[np.ix_(bp, bp)] = 0.0
    fn = np.concatenate([f, cval])
    neg = np.flatnonzero(cval < 0)
    posi = np.flatnonzero(cval >= 0)
    m_new = 2 * neg.size + posi.size
    R = np.zeros((m_new, nz + k))
    ru = np.zeros(m_new)
    r0 = np.arange(neg.size)
    R[2 * r0, nz + neg] = 1.0  # u - n_i <= 0
    R[2 * r0, iu[neg]] = -1.0
    R[2 * r0 + 1, nz + neg] = 1.0  # u - n_j <= 0
    R[2 * r0 + 1, ju[neg]] = -1.0
    r1 = 2 * neg.size + np.arange(posi.size)
    R[r1, iu[posi]] = 1.0  # n_i + n_j - u <= 1
    R[r1, ju[posi]] = 1.0
    R[r1, nz + posi] = -1.0
    ru[r1] = 1.0
    An = np.vstack([np.hstack([A, np.zeros((A.shape[0], k))]), R])
    gu = np.concatenate([gu, ru])
    gl = np.concatenate([gl, np.full(m_new, -INF)])
    lb = np.concatenate([lb, np.zeros(k)])
    ub = np.concatenate([ub, np.ones(k)])
    flat = np.concatenate([flat, np.ones(k, bool)])
    return Hn, fn, An, gu, gl, lb, ub, flat, k


class Reducer:
    """Eliminates the equalities and presolves free slacks for DAQP.

    The basic variables (eliminated by the equalities) are chosen once per sparsity pattern:
    singleton columns first (CVXPY's auxiliaries of sum_squares), then variables occurring in
    many equalities (states), with threshold pivoting; binaries are never basic.
    Per solve only numeric work is done (sparse LU of the basis).
    """

    def __init__(self, rho_rel=1e-3, delta_rel=1e-8, binary_envelope=True, perspective=True,
                 persp_cuts=3, persp_theta=0.5, extra_weight=1e-4):
        self.extra_weight = extra_weight
        self.binary_envelope = binary_envelope
        self.perspective = perspective
        self.persp_cuts = persp_cuts
        self.persp_theta = persp_theta
        self.rho_rel = rho_rel
        self.delta_rel = delta_rel
        self._key = None
        self._T_cache = None  # (Aeq values, LU of the basis, T, P values, H over y)
        self._presolve_cache = {}
        self.costs = {}  # running cost estimates of the native B&B's fixed parts (s)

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

    def reduce(self, qp: QPData, _retry=True, relax=True) -> Reduced:
        tm = [time.perf_counter()]
        key = self._pattern_key(qp)
        if key != self._key:
            self._choose_pivots(qp)
            self._key = key
            self._T_cache = None
        n = qp.n
        B, Nn = self.basic, self.nonbasic
        ny = Nn.size
        A = qp.Aeq.tocsr()
        t0 = np.zeros(n)
        # T depends on the equality matrix only, H also on P: in closed loop both repeat for
        # many steps (they change with the predicted gears), so they are kept while unchanged
        a_key = (A.indptr.tobytes(), A.indices.tobytes(), A.data.tobytes())
        cache = self._T_cache if self._T_cache is not None and self._T_cache[0] == a_key else None
        if B.size:
            if cache is not None:
                _, lu, T = cache[:3]
                sol0 = lu.solve(qp.beq[self.rows])
                ok = bool(np.all(np.isfinite(sol0)))
            else:
                Ar = A[self.rows]
                AB = Ar[:, B].tocsc()
                rhs = np.column_stack([qp.beq[self.rows], Ar[:, Nn].toarray()])
                try:
                    lu = spla.splu(AB)
                    sol = lu.solve(rhs)
                    ok = bool(np.all(np.isfinite(sol)) and np.abs(sol).max() < 1e10)
                except RuntimeError:
                    ok = False
                if ok:
                    sol0 = sol[:, 0]
                    TB = sol[:, 1:]
                    TB[np.abs(TB) < 1e-14 * max(1.0, np.abs(TB).max())] = 0.0
                    stack = sp.vstack([sp.identity(ny, format="csr"), sp.csr_matrix(-TB)], format="csr")
                    T = stack[self._inv_order(n)]
            if not ok:
                self._T_cache = None
                if _retry:
                    self._choose_pivots(qp)
                    return self.reduce(qp, _retry=False, relax=relax)
                raise np.linalg.LinAlgError("singular equality basis")
            t0[B] = sol0
        else:
            lu, T = None, sp.identity(n, format="csr")
        tm.append(time.perf_counter())
        # objective over y
        P = qp.P if sp.issparse(qp.P) and qp.P.format in ("csr", "csc") else sp.csr_matrix(qp.P)
        p_key = (P.format, P.indptr.tobytes(), P.indices.tobytes(), P.data.tobytes())
        if cache is not None and cache[3] == p_key:
            H = cache[4]
        else:
            H = (T.T @ (P @ T)).toarray()
            H = 0.5 * (H + H.T)
        if cache is None:
            self._T_version = getattr(self, "_T_version", 0) + 1
        self._T_cache = (a_key, lu, T, p_key, H)  # H is only read below (H[ix_] copies)
        Pt0 = P @ t0
        f = np.asarray(T.T @ (Pt0 + qp.q)).ravel()
        c = float(0.5 * t0 @ Pt0 + qp.q @ t0 + qp.offset)
        tm.append(time.perf_counter())
        # constraints over y: G x <= h, dependent equalities, bounds of the basic variables
        blocks, rows_u, rows_l = [], [], []
        if qp.h.size:
            blocks.append(qp.G @ T)
            rows_u.append(qp.h - qp.G @ t0)
            rows_l.append(np.full(qp.h.size, -INF))
        if self.other_rows.size:
            Ao = A[self.other_rows]
            blocks.append(Ao @ T)
            r = qp.beq[self.other_rows] - Ao @ t0
            rows_u.append(r)
            rows_l.append(r.copy())
        if B.size:
            lbB, ubB = qp.lb[B], qp.ub[B]
            fin = np.flatnonzero(np.isfinite(lbB) | np.isfinite(ubB))
            if fin.size:
                blocks.append(T[B[fin]])
                bf = B[fin]
                rows_u.append(np.where(np.isfinite(ubB[fin]), qp.ub[bf] - t0[bf], INF))
                rows_l.append(np.where(np.isfinite(lbB[fin]), qp.lb[bf] - t0[bf], -INF))
        if blocks:
            GA = sp.vstack(blocks, format="csr")
            gu = np.minimum(np.concatenate(rows_u), INF)
            gl = np.maximum(np.concatenate(rows_l), -INF)
        else:
            GA = sp.csr_matrix((0, ny))
            gu = gl = np.zeros(0)
        # drop numerical noise (cancellations) relative to each row
        if GA.nnz:
            # reduceat over the non-empty rows only (an empty last row would index past the data)
            full = np.diff(GA.indptr) > 0
            rmax = np.zeros(GA.shape[0])
            rmax[full] = np.maximum.reduceat(np.abs(GA.data), GA.indptr[:-1][full])
            rowof = np.repeat(np.arange(GA.shape[0]), np.diff(GA.indptr))
            GA.data[np.abs(GA.data) <= 1e-13 * rmax[rowof]] = 0.0
            GA.eliminate_zeros()
        tm.append(time.perf_counter())
        lbY = np.where(np.isfinite(qp.lb[Nn]), qp.lb[Nn], -INF)
        ubY = np.where(np.isfinite(qp.ub[Nn]), qp.ub[Nn], INF)
        bp = self.bin_pos_y
        lbY[bp] = np.maximum(lbY[bp], 0.0)
        ubY[bp] = np.minimum(ubY[bp], 1.0)
        d = np.diag(H).copy()
        pos_d = d[d > 1e-12]
        scale = _median(pos_d) if pos_d.size else 1.0
        isb = np.zeros(ny, bool)
        isb[bp] = True
        flat = (~isb) & (d <= 1e-10 * scale)
        # presolve: a flat variable without cost whose rows all relax in one direction is a
        # free slack: drop it with its rows, fill it in afterwards (plan cached per pattern)
        m = GA.shape[0]
        cand = flat & (np.abs(f) <= 1e-14 * max(1.0, scale)) & (ubY >= INF)
        pkey = (cand.tobytes(), (gu >= INF).tobytes(), (gl <= -INF).tobytes(), m,
                hash(GA.indices.tobytes()), hash(GA.indptr.tobytes()))
        plan = self._presolve_cache.get(pkey)
        if plan is None:
            plan = self._presolve_plan(GA, gu, gl, cand)
            if len(self._presolve_cache) > 64:
                self._presolve_cache.clear()
            self._presolve_cache[pkey] = plan
        drop_cols, drop_rows_idx, col_rows = plan
        drop_rows = np.zeros(m, bool)
        drop_rows[drop_rows_idx] = True
        keep = np.ones(ny, bool)
        keep[drop_cols] = False
        fill = []
        GAd = GA.toarray()
        if drop_cols.size:
            R = GAd[drop_rows_idx]
            for j, (lo_i, hi_i) in zip(drop_cols, col_rows):
                ridx = drop_rows_idx[lo_i:hi_i]
                fill.append((j, R[lo_i:hi_i], gl[ridx].copy(), gu[ridx].copy(), lbY[j]))
        tm.append(time.perf_counter())
        # empty rows and rows on a single variable (-> simple bounds, cheap in DAQP)
        rnnz = np.diff(GA.indptr)
        infeasible = False
        empty = (rnnz == 0) & ~drop_rows
        if empty.any() and (np.any(gu[empty] < -1e-7) or np.any(gl[empty] > 1e-7)):
            infeasible = True
        lbK, ubK = lbY.copy(), ubY.copy()
        single = np.flatnonzero((rnnz == 1) & ~drop_rows)
        if single.size:
            col = GA.indices[GA.indptr[single]]
            a = GA.data[GA.indptr[single]]
            u = np.where(gu[single] >= INF, np.inf, gu[single]) / a
            lo_ = np.where(gl[single] <= -INF, -np.inf, gl[single]) / a
            np.minimum.at(ubK, col, np.minimum(np.where(a > 0, u, lo_), INF))
            np.maximum.at(lbK, col, np.maximum(np.where(a > 0, lo_, u), -INF))
        rk = (rnnz >= 2) & ~drop_rows
        kp = np.flatnonzero(keep)
        GAk = GAd[np.ix_(np.flatnonzero(rk), kp)]
        gu, gl = gu[rk], gl[rk]
        lbK, ubK = lbK[kp], ubK[kp]
        nrm = np.abs(GAk).max(axis=1) if GAk.size else np.ones(GAk.shape[0])
        nrm = np.where(nrm > 0, nrm, 1.0)
        gu = np.where(gu >= INF, INF, gu / nrm)
        gl = np.where(gl <= -INF, -INF, gl / nrm)
        GAk = GAk / nrm[:, None]
        if np.any(lbK > ubK + 1e-9) or np.any(gl > gu + 1e-9):
            infeasible = True
        tm.append(time.perf_counter())
        H = H[np.ix_(kp, kp)]
        f = f[kp].copy()
        posz = -np.ones(ny, int)
        posz[kp] = np.arange(kp.size)
        bpz = posz[bp]
        flatz = flat[kp]
        rho = self.rho_rel * scale
        delta = self.delta_rel * scale
        # exact problem E (leaves, incumbents)
        HE, fE, vvE = _regularize(H.copy(), f.copy(), bpz, flatz, rho, delta, scale)
        # relaxation R (nodes): perspective cuts and the binary envelope, exact at 0/1 points
        rel = None
        HR, fR, AR, guR, glR, lbR, ubR, flatR = H.copy(), f.copy(), GAk, gu, gl, lbK, ubK, flatz
        n_persp = n_pairs = 0
        terms = squares = None
        if self.perspective and bpz.size:
            pkey2 = (_pattern_hash(qp.P, qp.G, qp.Aeq), qp.bin_idx.tobytes(),
                     *(getattr(m, "format", None) for m in (qp.P, qp.G, qp.Aeq)))
            if getattr(self, "_persp_key", None) != pkey2:
                self._persp = _PerspectiveStructure(qp)
                self._persp_key = pkey2
            if self._persp.ok and not relax:
                squares = self._onoff_rows_cached(qp, T, t0, kp, posz, scale)
            terms = self._persp.terms(qp) if (self._persp.ok and relax) else None
            if terms is not None:
                HR, fR, AR, guR, glR, lbR, ubR, flatR, n_persp = _perspective_relaxation(
                    terms, qp, T, t0, kp, posz, self.bin_pos_y_of(qp), HR, fR, AR, guR, glR, lbR, ubR,
                    flatR, self.persp_cuts, self.persp_theta)
        if relax and self.binary_envelope and bpz.size >= 2:
            HR, fR, AR, guR, glR, lbR, ubR, flatR, n_pairs = _binary_envelope(
                HR, fR, AR, guR, glR, lbR, ubR, flatR, bpz, scale)
        if n_persp or n_pairs:
            # the added variables live in [0, 1]: a real weight on them keeps DAQP's LDP well
            # conditioned; the bound is corrected by its largest possible effect
            extra = np.arange(H.shape[0], HR.shape[0])
            d_extra = self.extra_weight * scale
            flatR = flatR.copy()
            flatR[extra] = False
            HR[extra, extra] += d_extra
            HR, fR, vvR = _regularize(HR, fR, bpz, flatR, rho, delta, scale)
            rel = Relaxation(H=np.ascontiguousarray(HR), f=fR, c=c, vv=vvR, A=np.ascontiguousarray(AR),
                             bu=np.concatenate([ubR, guR]), bl=np.concatenate([lbR, glR]), bin_pos=bpz,
                             bias=0.5 * d_extra * extra.size)
        tm.append(time.perf_counter())
        self.last_timing = np.diff(tm)
        return Reduced(H=np.ascontiguousarray(HE), f=fE, c=c, vv=vvE, A=np.ascontiguousarray(GAk),
                       bu=np.concatenate([ubK, gu]), bl=np.concatenate([lbK, gl]),
                       bin_pos=bpz, T=T, t0=t0, keep=kp, slack_fill=fill,
                       infeasible=infeasible, rel=rel, squares=squares,
                       reg=dict(rho=rho, delta=delta, n_flat=int(flatz.sum()), n_dropped=len(fill),
                                n_pairs=n_pairs, n_persp=n_persp))

    def _onoff_rows_cached(self, qp, T, t0, kp, posz, scale):
        """The on/off squares over z for ``perspective_shift``: (rows a_i, bit positions, P_ii);
        squares whose x_i has a constant or a dropped slack in its expression are left out. The
        rows are kept while T (same basis values), the kept variables, the on/off squares and
        the zero pattern of their constants repeat (only P_ii is read anew): most closed-loop steps."""
        sq = self._persp.onoff_squares(qp)
        if sq is None:
            return None
        idx, bidx, pii = sq
        key = (self._T_version, kp.tobytes(), idx.tobytes(), bidx.tobytes(),
               (np.abs(t0[idx]) <= 1e-12 * max(1.0, scale)).tobytes(), (pii > 0).tobytes())
        hit = getattr(self, "_sq_cache", None)
        if hit is None or hit[0] != key:
            rows = _squares_over_z(idx, bidx, qp, T, t0, kp, posz, self.bin_pos_y_of(qp),
                                   1e-12 * max(1.0, scale), pii > 0)
            hit = self._sq_cache = (key, rows)
        rows = hit[1]
        if rows is None:
            return None
        A, bz, sel = rows
        return A, bz, pii[sel]

    def bin_pos_y_of(self, qp):
        return self.bin_pos_y

    @staticmethod
    def _presolve_plan(GA, gu, gl, cand):
        """Free slacks to drop: (columns, their rows concatenated, (start, end) per column)."""
        GC = GA.tocsc()
        cols, rows, spans = [], [], []
        used = np.zeros(GA.shape[0], bool)
        dropped = np.zeros(GA.shape[1], bool)
        for j in np.flatnonzero(cand):
            rj = GC.indices[GC.indptr[j]:GC.indptr[j + 1]]
            aj = GC.data[GC.indptr[j]:GC.indptr[j + 1]]
            if rj.size == 0 or used[rj].any():
                continue
            if not np.all(np.where(aj > 0, gu[rj] >= INF, gl[rj] <= -INF)):
                continue
            members = np.concatenate([GA.indices[GA.indptr[r]:GA.indptr[r + 1]] for r in rj])
            if dropped[members].any():
                continue
            spans.append((len(rows), len(rows) + rj.size))
            rows.extend(rj.tolist())
            cols.append(j)
            used[rj] = True
            dropped[j] = True
        return np.array(cols, int), np.array(rows, int), spans

    def _inv_order(self, n):
        if getattr(self, "_inv_cache", None) is None or self._inv_cache[0] is not self.basic:
            order = np.concatenate([self.nonbasic, self.basic])
            inv = np.empty(n, int)
            inv[order] = np.arange(n)
            self._inv_cache = (self.basic, inv)
        return self._inv_cache[1]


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
            fb = bound - red.c + getattr(red, "bias", 0.0) + red.vv + 1e-9 * max(1.0, abs(red.vv))
        if fb != self._bound_on:
            self.m.settings = {"fval_bound": fb}
            self._bound_on = fb
        z, fval, flag, info = self.m.solve()
        self.solves += 1
        self.iters += int(info.get("iterations", 0))
        self.flags[flag] = self.flags.get(flag, 0) + 1
        if flag == 1 or flag == 2:
            z = np.array(z)
            return 1, z, red.value(z)
        if flag == -1 or flag == -6:
            return -1, None, np.inf
        return flag, None, np.nan


def _fixed_solve(red, bits, z_start=None, memory=None):
    """The QP with all bits fixed (cold DAQP solve, warm from ``z_start``); None if it fails.

    The bits are substituted, not bounded: DAQP sees only the continuous variables, whose
    Hessian is diagonal (the bits carry the switching couplings), and DAQP sets up a diagonal-H
    problem ~10x faster. With the bits pinned by bounds lo = hi the same solve cost 5x more
    (N = 15: 0.82 -> 0.16 ms per step).
    ``memory`` (a dict kept per problem): the multipliers of the last solve are kept there and
    start the next one (``dual_start``: DAQP's initial working set). In closed loop the active
    set changes little from step to step: about half the time of a cold solve at N = 15. DAQP
    still solves the QP to optimality from that start; a stale or mismatched start only costs
    iterations.
    """
    daqp = _daqp()
    bp = red.bin_pos
    nz = red.H.shape[0]
    bits = np.asarray(bits, float)
    if bp.size:
        if np.any(red.bl[bp] > bits + 1e-9) or np.any(red.bu[bp] < bits - 1e-9):
            return None  # the bits violate their own bounds
        c = np.ones(nz, bool)
        c[bp] = False
        c = np.flatnonzero(c)
        H = red.H[np.ix_(c, c)]
        f = red.f[c] + red.H[np.ix_(c, bp)] @ bits
        A = red.A[:, c]
        shift = red.A[:, bp] @ bits
        gu, gl = red.bu[nz:], red.bl[nz:]
        bu = np.concatenate([red.bu[c], np.where(gu >= INF, INF, gu - shift)])
        bl = np.concatenate([red.bl[c], np.where(gl <= -INF, -INF, gl - shift)])
    else:
        c, H, f, A, bu, bl = np.arange(nz), red.H, red.f, red.A, red.bu.copy(), red.bl.copy()
    kw = dict(eps_prox=0.0)
    if z_start is not None:
        kw["primal_start"] = np.array(z_start, float)[c]
    elif memory is not None and getattr(memory.get("fixed_lam"), "size", -1) == bu.size:
        kw["dual_start"] = memory["fixed_lam"]
    zc, fv, flag, info = daqp.solve(np.ascontiguousarray(H), f, np.ascontiguousarray(A), bu, bl,
                                    np.zeros(bu.size, dtype=np.int32), **kw)
    if memory is not None:
        memory["fixed_lam"] = np.array(info["lam"]) if flag in (1, 2) and "lam" in info else None
    if flag not in (1, 2):
        return None
    z = np.empty(nz)
    z[c] = zc
    z[bp] = bits
    return z


def _gap(ub, lb):
    if not np.isfinite(ub):
        return np.inf
    return max(0.0, ub - lb) / max(1.0, abs(ub))


def solve_miqp(qp: QPData, binary_start=None, time_limit=None, rel_gap=1e-6, abs_gap=1e-9,
               method=DEFAULT_BNB, node_limit=None, reducer: Reducer | None = None,
               branching="first", settings=None, relaxation="auto", perspective_theta=PERSPECTIVE_THETA,
               soft_slacks=SOFT_SLACKS, blas_threads=BLAS_THREADS) -> MIQPResult:
    """Solve the MIQP exactly (to ``rel_gap``) by branch & bound over DAQP relaxations.

    ``binary_start``: values of the binaries (in ``qp.bin_idx`` order), e.g. the shifted
    previous plan; evaluated first (QP with the bits fixed) as incumbent.
    ``time_limit`` (s): on expiry, the best incumbent is returned with status ``user_limit``
    (none: ``limit_no_incumbent``); None = no clock at all (deterministic).
    ``branching``: ``"first"`` (earliest fractional bit = earliest horizon step) or ``"most"``.
    ``perspective_theta`` (native B&B: θ of the exact perspective shift, 0 = off),
    ``soft_slacks`` (native B&B: quadratic slacks as DAQP soft rows), ``blas_threads``
    (OpenBLAS threads during this call, restored afterwards; None = unchanged).
    """
    with openblas_threads(blas_threads):
        return _solve_miqp(qp, binary_start, time_limit, rel_gap, abs_gap, method, node_limit, reducer,
                           branching, settings, relaxation, perspective_theta, soft_slacks)


def _solve_miqp(qp, binary_start, time_limit, rel_gap, abs_gap, method, node_limit, reducer, branching,
                settings, relaxation, perspective_theta, soft_slacks) -> MIQPResult:
    t_start = time.perf_counter()
    reducer = reducer or Reducer()
    if relaxation == "auto":  # measured: pays off from ~10 bits on (N = 15, 25), not at N = 8
        relaxation = qp.bin_idx.size >= AUTO_RELAXATION_BITS
    red = reducer.reduce(qp, relax=bool(relaxation) and method == "python")
    nb = red.bin_pos.size
    t_setup = time.perf_counter() - t_start
    deadline = t_start + time_limit if time_limit else np.inf

    def finish(status, z, bound, nodes, solves, src):
        if z is None:
            return MIQPResult(status, None, np.nan, bound, np.inf, nodes, solves,
                              time.perf_counter() - t_start, t_setup, src, method)
        z = z.copy()
        bits = np.round(z[red.bin_pos])
        if np.any(np.abs(z[red.bin_pos] - bits) > _POLISH_TOL):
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
        return _solve_native(red, binary_start, time_limit, rel_gap, settings, finish, deadline,
                             costs=reducer.costs, perspective_theta=perspective_theta, soft_slacks=soft_slacks)

    QE = _QP(red, settings)
    QR = _QP(red.rel, settings) if (red.rel is not None and relaxation) else QE
    ub, z_inc, src = np.inf, None, ""

    def tol(u):
        return max(abs_gap, rel_gap * max(1.0, abs(u)))

    def exact(bits, label):
        """Exact value of a bit assignment (QP with the bits fixed); updates the incumbent."""
        nonlocal ub, z_inc, src
        st, z, fv = QE.solve(bits, bits, None)
        if st == 1 and fv < ub:
            ub, z_inc, src = fv, z, label
        return fv if st == 1 else np.inf

    if binary_start is not None:
        bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
        if bits.size == nb:
            exact(bits, "warm_start")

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
        free = np.flatnonzero(lo < hi)
        if free.size == 0:  # leaf: the exact QP
            exact(lo, "leaf")
            continue
        st, z, fv = QR.solve(lo, hi, ub - tol(ub) if np.isfinite(ub) else None)
        if st == -1:
            continue  # infeasible, or its bound is >= the incumbent (DAQP's dual bound)
        if st != 1:
            z, fv = None, pb  # numerical failure: branch without a bound (safe)
        fv = max(fv, pb)
        if nodes == 1:
            root_bound = fv
        if fv >= ub - tol(ub):
            continue
        if z is not None:
            zb = z[red.bin_pos]
            frac = np.minimum(zb - lo, hi - zb)
            fr = free[frac[free] > _INT_TOL]
        else:
            zb = 0.5 * (lo + hi)
            frac = np.full(nb, 0.5)
            fr = free
        if fr.size == 0 or nodes == 1:
            # integral relaxation (or root rounding): the exact value of these bits
            ev = exact(np.round(zb), "relaxation" if fr.size == 0 else "rounding")
            if fr.size == 0:
                if QR is QE or ev <= fv + tol(ev):
                    continue  # the relaxation is exact here: node closed
                fr = free  # relaxation below the exact value: keep branching on free bits
            if fv >= ub - tol(ub):
                continue
        j = fr[0] if branching == "first" else fr[np.argmax(frac[fr])]
        lo_up = lo.copy()
        lo_up[j] = 1.0
        hi_dn = hi.copy()
        hi_dn[j] = 0.0
        up, dn = (lo_up, hi, fv), (lo, hi_dn, fv)
        stack += [dn, up] if zb[j] >= 0.5 else [up, dn]
    stats = (nodes, QE.solves + (QR.solves if QR is not QE else 0))
    if limit_hit:
        bound = min([b for _, _, b in stack] + [ub]) if nodes > 1 else root_bound
        if z_inc is None:
            return finish("limit_no_incumbent", None, bound, *stats, "")
        return finish("user_limit", z_inc, bound, *stats, src)
    if z_inc is None:
        return finish("infeasible", None, np.inf, *stats, "")
    return finish("optimal", z_inc, ub, *stats, src)


@dataclass
class SoftForm:
    """The reduced problem with its quadratic slacks written as DAQP soft constraints.

    A continuous z_j with cost 1/2 h_j z_j^2 only (no coupling, no linear term), bound z_j >= 0
    and occurring in one row a'z - c z_j <= g (or in the two rows of a range,
    |a'z - r| <= g + c z_j) is the slack of a quadratically penalized row: eliminated,
    its row becomes DAQP's soft row a'z/c <= g/c (+ the lower side of a range) with weight
    rho = 1/h_j (DAQP penalizes 1/2 s^2 / rho). The same problem with ``H``/``A`` smaller by
    the slacks (N = 15: 105 -> 60 variables, 218 -> 203 rows); ``expand`` puts the slacks back
    (their optimal value, the row's violation). Tested equal to the explicit form.
    """

    H: np.ndarray
    f: np.ndarray
    A: np.ndarray
    bu: np.ndarray
    bl: np.ndarray
    sense: np.ndarray
    rho: np.ndarray  # per constraint (simple bounds first), 0 where hard
    cols: np.ndarray  # kept columns of z
    slack_cols: np.ndarray  # eliminated columns of z
    slack_rows: np.ndarray  # their soft row, in rows of ``A``
    nz: int

    def expand(self, zs):
        z = np.zeros(self.nz)
        z[self.cols] = zs
        ns = self.cols.size
        ax = self.A[self.slack_rows] @ zs
        up = self.bu[ns + self.slack_rows]
        lo = self.bl[ns + self.slack_rows]
        z[self.slack_cols] = np.maximum(0.0, np.maximum(ax - up, np.where(lo <= -INF, 0.0, lo - ax)))
        return z


def _soft_structure(H, A, bin_pos, squares):
    """Candidate slacks of ``soft_form`` by sparsity alone: (columns, first row, second row or
    -1, two rows?). Values are checked per solve."""
    nz = H.shape[0]
    isb = np.zeros(nz, bool)
    isb[bin_pos] = True
    nzA = A != 0
    cnt = nzA.sum(axis=0)
    coupled = np.count_nonzero(H, axis=1) - (np.diag(H) != 0)
    cand = ~isb & (coupled == 0) & ((cnt == 1) | (cnt == 2))
    if squares is not None:
        cand &= ~(squares[0] != 0).any(axis=0)
    cols = np.flatnonzero(cand)
    ci, rows = np.nonzero(nzA[:, cols].T)  # per candidate column its rows, in order
    first = np.searchsorted(ci, np.arange(cols.size))
    two = cnt[cols] == 2
    r0 = rows[first] if cols.size else np.zeros(0, int)
    r1 = np.where(two, rows[np.minimum(first + 1, rows.size - 1)], -1) if cols.size else np.zeros(0, int)
    per_row = np.zeros(A.shape[0], int)
    np.add.at(per_row, rows, 1)
    alone = (per_row[r0] == 1) & (~two | (per_row[np.maximum(r1, 0)] == 1))  # one slack per row
    return cols[alone], r0[alone], r1[alone], two[alone]


def soft_form(H, f, A, bu, bl, bin_pos, squares=None, tol=1e-12, memory=None) -> SoftForm | None:
    """``SoftForm`` of the reduced problem (H, f, A, bu, bl), or None if it has no such slack.

    ``squares`` (rows over z, of ``perspective_shift``): a slack occurring there is kept.
    ``memory`` (a dict per problem): the candidates by sparsity are kept while the sparsity
    of H, A and the squares repeats (closed loop: nearly always); their values are checked
    at every call.
    """
    nz = H.shape[0]
    gu, gl = bu[nz:], bl[nz:]
    key = (nz, A.shape[0], bin_pos.tobytes(), np.packbits(A != 0).tobytes(), np.packbits(H != 0).tobytes(),
           None if squares is None else np.packbits(squares[0] != 0).tobytes())
    hit = memory.get("soft_structure") if memory is not None else None
    if hit is None or hit[0] != key:
        hit = (key, _soft_structure(H, A, bin_pos, squares))
        if memory is not None:
            memory["soft_structure"] = hit
    cols, r0, r1, two = hit[1]
    if cols.size == 0:
        return None
    d = H[cols, cols]
    r1c = np.maximum(r1, 0)
    c0 = -A[r0, cols]
    c1 = np.where(two, -A[r1c, cols], 1.0)
    scale = max(1.0, float(np.abs(f).max(initial=0.0)))
    ok = ((d > 0) & (np.abs(f[cols]) <= tol * scale) & (bl[cols] == 0.0) & (bu[cols] >= INF)
          & (c0 > 0) & (c1 > 0) & (gl[r0] <= -INF) & (gu[r0] < INF)
          & (~two | ((gl[r1c] <= -INF) & (gu[r1c] < INF))))
    if two.any():  # a range: the second row is the negated first (besides the slack)
        k = np.flatnonzero(two & ok)
        a0 = A[r0[k]] / c0[k, None]
        S = a0 + A[r1[k]] / c1[k, None]
        S[np.arange(k.size), cols[k]] = 0.0
        ok[k[np.abs(S).max(axis=1) > tol * np.abs(a0).max(axis=1)]] = False
    if not ok.any():
        return None
    cols, r0, r1, c0, c1, two, d = cols[ok], r0[ok], r1[ok], c0[ok], c1[ok], two[ok], d[ok]
    keep_c = np.ones(nz, bool)
    keep_c[cols] = False
    keep_r = np.ones(A.shape[0], bool)
    keep_r[r1[two]] = False
    kc, kr = np.flatnonzero(keep_c), np.flatnonzero(keep_r)
    A2 = A.take(kr, axis=0)
    pos_r = -np.ones(A.shape[0], int)
    pos_r[kr] = np.arange(kr.size)
    p0 = pos_r[r0]
    A2[p0] /= c0[:, None]
    gu2, gl2 = gu.copy(), gl.copy()
    gu2[r0] = gu[r0] / c0
    gl2[r0[two]] = -gu[r1[two]] / c1[two]
    ns = kc.size
    rho = np.zeros(ns + kr.size)
    rho[ns + p0] = 1.0 / d
    sense = np.zeros(ns + kr.size, dtype=np.int32)
    sense[ns + p0] = 8  # DAQP: soft
    return SoftForm(H=np.ascontiguousarray(H.take(kc, axis=0).take(kc, axis=1)), f=f[kc],
                    A=np.ascontiguousarray(A2.take(kc, axis=1)),
                    bu=np.concatenate([bu[kc], gu2[kr]]), bl=np.concatenate([bl[kc], gl2[kr]]),
                    sense=sense, rho=rho, cols=kc, slack_cols=cols, slack_rows=p0, nz=nz)


def _daqp_soft(form: SoftForm, sense_cols, settings):
    """DAQP (B&B if ``sense_cols`` marks binaries) on a ``SoftForm``: (z, fval, flag, info)
    with z over the full reduced variables; info["setup_time"] is the model's setup."""
    daqp = _daqp()
    m = daqp.Model()
    sense = form.sense.copy()
    sense[: form.cols.size] |= sense_cols[form.cols]
    _, setup_s = m.setup(form.H, form.f, form.A, form.bu, form.bl, sense)
    m.soft_weights(rho_u=form.rho, rho_l=form.rho)
    m.settings = settings
    zs, fv, flag, info = m.solve()
    if flag == 2:  # optimal with some soft rows violated (their slacks > 0): optimal here
        flag = 1
    info = dict(info)
    info["setup_time"] = setup_s
    z = form.expand(np.asarray(zs, float)) if zs is not None else None
    return z, fv, flag, info


def _solve_native(red, binary_start, time_limit, rel_gap, settings, finish, deadline=None, costs=None,
                  perspective_theta=PERSPECTIVE_THETA, soft_slacks=SOFT_SLACKS):
    """DAQP's own depth-first B&B (binary sense flags on the bits' simple bounds).

    The exact value of ``binary_start`` (if given) is the first incumbent; DAQP then only
    searches for plans better than it (``fval_bound``): "nothing better" (flag -1) proves the
    warm start optimal. On a time limit the better of DAQP's incumbent (flag 5) and the warm
    start is returned with a proven gap against the root relaxation's bound.

    ``costs`` (a dict kept per problem by the ``Reducer``): running costs of a cold QP solve,
    of DAQP's setup and of a node, in s (DAQP's time limit excludes its setup, and a time-out
    needs the root bound, the all-on sequence and a polish QP: all reserved, at most
    ``RESERVE_MAX_FRACTION`` of the limit, so that the whole call ends by ``deadline``; only
    used with a time limit); also what carries over from step to step: the fixed-bits QP's
    multipliers (``_fixed_solve``) and the perspective reference (``perspective_reference``).
    Without binaries (the baseline's QP) the one DAQP solve is the whole search: nothing is
    reserved for nodes, and a time-out has no incumbent (``limit_no_incumbent``).
    """
    daqp = _daqp()
    costs = {} if costs is None else costs
    nb = red.bin_pos.size
    sense = np.zeros(red.bu.size, dtype=np.int32)
    sense[red.bin_pos] = 16
    # DAQP measures its relative gap on its own objective (ours minus a constant): a tenth of
    # rel_gap keeps the result within rel_gap of the optimum in our units
    st = dict(eps_prox=0.0, rel_subopt=0.1 * rel_gap)
    st.update(settings or {})
    ub, src, z_ws, solves = np.inf, "", None, 0
    label = "warm_start"
    if binary_start is None and nb:
        # no previous plan: all bits on is the least restrictive sequence (it allows every force
        # an off bit allows), so its exact value is an incumbent whenever the MIQP is feasible
        binary_start, label = np.ones(nb), "all_on"
    if binary_start is not None:
        bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
        if bits.size == nb:
            cold = getattr(costs.get("fixed_lam"), "size", -1) != red.bu.size - nb  # see _fixed_solve
            t_cold = time.perf_counter()
            z_ws = _fixed_solve(red, bits, memory=costs)
            if cold:  # the reserve for the root bound and the polish needs a cold QP's cost
                _remember(costs, "cold_qp", time.perf_counter() - t_cold)
            solves += 1
            if z_ws is not None:
                ub, src = red.value(z_ws), label
    if z_ws is not None and red.squares is not None and perspective_theta > 0:
        # exact reformulation around the warm start: same MIQP, tighter node relaxations
        t_ref = perspective_reference(red.squares, z_ws, costs)
        H2, f2 = perspective_shift(red.H, red.f, red.squares, t_ref, perspective_theta)
        red = replace(red, H=H2, f=f2)
        ub = red.value(z_ws)
    if np.isfinite(ub):  # the B&B's fval_bound is in objective units (it adds vv itself)
        # only plans better than the warm start by more than a tenth of rel_gap (the fixed-bits
        # QP and a B&B leaf agree only to ~1e-8 relative): a tie keeps the warm start
        st["fval_bound"] = ub - red.c - 0.1 * rel_gap * max(1.0, abs(ub))
    if time_limit:  # real-time mode only: the one place where the clock decides
        left = (deadline - time.perf_counter()) if deadline is not None else time_limit
        st["time_limit"] = max(left - time_reserve(costs, nb, time_limit), 1e-4)
    form = (soft_form(red.H, red.f, red.A, red.bu, red.bl, red.bin_pos, red.squares, memory=costs)
            if soft_slacks else None)
    if form is not None:
        z, fv, flag, info = _daqp_soft(form, sense, st)
    else:
        z, fv, flag, info = daqp.solve(red.H, red.f, red.A, red.bu, red.bl, sense, **st)
    _remember(costs, "daqp_setup", float(info.get("setup_time", 0.0)))
    nodes = int(info.get("nodes", 0))
    if nodes > 0 and nb:  # without binaries the "node" is the whole QP: not a node cost
        _remember(costs, "node", float(info.get("solve_time", 0.0)) / nodes)
    solves += nodes
    if flag == 1:
        z = np.array(z)
        return finish("optimal", z, red.value(z), nodes, solves, "bnb")
    if flag == -1:
        if z_ws is not None:  # nothing better than the warm start
            return finish("optimal", z_ws, ub, nodes, solves, src)
        return finish("infeasible", None, np.inf, nodes, solves, "")
    if flag in (5, -7) or (time_limit and flag < 0):  # time limit: best incumbent, proven gap
        if not nb:  # the QP itself timed out: no plan, and its bound would be the same QP again
            return finish("limit_no_incumbent", None, -np.inf, nodes, solves, "")
        z_bb = np.array(z) if flag == 5 and z is not None else None
        best, best_src, best_val = z_ws, src, ub
        if z_bb is not None and np.all(np.isfinite(z_bb)):
            v = red.value(z_bb)
            if v < best_val:
                best, best_src, best_val = z_bb, "bnb", v
        if nb and not (binary_start is not None and np.all(np.round(binary_start) == 1)):
            # the all-on sequence allows everything an off bit allows: a time-limited step is
            # never worse than driving with the engine on (a stale warm start can be far worse);
            # not re-solved when it was the warm start
            z_on = _fixed_solve(red, np.ones(nb))
            solves += 1
            v_on = red.value(z_on) if z_on is not None else np.inf
            if v_on < best_val:
                best, best_src, best_val = z_on, "all_on", v_on
        t_cold = time.perf_counter()
        bound = _root_bound(red)
        _remember(costs, "cold_qp", time.perf_counter() - t_cold)
        solves += 1
        if best is None:
            return finish("limit_no_incumbent", None, bound, nodes, solves, "")
        return finish("user_limit", best, bound, nodes, solves, best_src)
    if z_ws is not None:
        return finish("user_limit", z_ws, -np.inf, nodes, solves, src)
    return finish("solver_error", None, -np.inf, nodes, solves, "")


def time_reserve(costs, n_binaries, time_limit):
    """Seconds of a time limit held back from DAQP's B&B (real-time mode): what a time-out still
    needs after DAQP stops (its setup, which its limit excludes; with binaries also the root
    bound, the all-on sequence and a polish QP, and up to ``DAQP_CLOCK_NODES`` nodes, since DAQP
    looks at the clock only that often), from the running estimates in ``costs``; at most
    ``RESERVE_MAX_FRACTION`` of the limit. Without binaries DAQP solves one QP and checks its
    clock every 32 iterations: only the setup is reserved, never a "node" (the whole QP)."""
    cap = RESERVE_MAX_FRACTION * time_limit
    if not n_binaries:
        return min(costs.get("daqp_setup", 0.0), cap)
    if "daqp_setup" not in costs:  # first solve of this problem: no estimate yet
        return cap
    need = (costs["daqp_setup"] + 3.3 * costs.get("cold_qp", 0.0)  # root bound, all-on, polish
            + DAQP_CLOCK_NODES * costs.get("node", 0.0) + 1e-3)
    return min(need, cap)


def _remember(costs, key, seconds):
    """Running estimate of a cost: jumps up at once, decays slowly (a reserve, not a mean)."""
    old = costs.get(key, 0.0)
    costs[key] = seconds if seconds > old else 0.9 * old + 0.1 * seconds


def _root_bound(red):
    """Lower bound of the MIQP: its continuous relaxation (-inf if that solve fails)."""
    daqp = _daqp()
    z, fv, flag, _ = daqp.solve(red.H, red.f, red.A, red.bu, red.bl,
                                np.zeros(red.bu.size, dtype=np.int32), eps_prox=0.0)
    return red.value(np.array(z)) if flag in (1, 2) else -np.inf


# ----------------------------------------------------------------------------- CVXPY
class DAQP_BNB(QpSolver):
    """CVXPY custom solver: exact MIQP by branch & bound over DAQP.

    Solver options (``prob.solve(solver=DAQP_BNB(), **opts)``):
      time_limit (s), rel_gap (1e-6), abs_gap (1e-9), binary_start (bits in the problem's
      boolean-entry order, e.g. the shifted previous plan), bnb ("native" = default | "python"),
      branching ("first" | "most"), node_limit (python B&B), daqp (dict of DAQP settings),
      perspective_theta (1.0), soft_slacks (True), blas_threads (1: OpenBLAS threads during the
      solve, restored afterwards; None = unchanged).
    With ``warm_start=True`` and no ``binary_start``, the boolean variables' current values
    are used as the starting incumbent.
    """

    MIP_CAPABLE = True
    BOUNDED_VARIABLES = True
    REQUIRES_CONSTR = False
    # a limit without an incumbent: CVXPY's convention (as for Gurobi) is infeasible_inaccurate;
    # extra_stats["status"] keeps "limit_no_incumbent" (solvers.solve reports it by that name)
    STATUS = {"optimal": s.OPTIMAL, "user_limit": s.USER_LIMIT, "infeasible": s.INFEASIBLE,
              "infeasible_inaccurate": s.INFEASIBLE_INACCURATE, "limit_no_incumbent": s.INFEASIBLE_INACCURATE,
              "solver_error": s.SOLVER_ERROR}

    def __init__(self, **defaults):
        """``defaults``: solver options used unless a solve passes its own.

        Instances with the same defaults compare equal, so CVXPY's compiled-chain cache
        (keyed by the solver) survives ``solve(solver=DAQP_BNB())`` with a new instance.
        Constructing one changes no process state (OpenBLAS threads are set per solve).
        """
        self.defaults = defaults
        self._reducers = {}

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
                          method=opts.get("bnb", DEFAULT_BNB), node_limit=opts.get("node_limit"),
                          reducer=red, branching=opts.get("branching", "first"),
                          settings=opts.get("daqp"), relaxation=opts.get("relaxation", "auto"),
                          perspective_theta=opts.get("perspective_theta", PERSPECTIVE_THETA),
                          soft_slacks=opts.get("soft_slacks", SOFT_SLACKS),
                          blas_threads=opts.get("blas_threads", BLAS_THREADS))

    def invert(self, res: MIQPResult, inverse_data):
        status = self.STATUS.get(res.status, s.SOLVER_ERROR)
        attr = {s.SOLVE_TIME: res.solve_time, s.SETUP_TIME: res.setup_time,
                s.NUM_ITERS: res.nodes, s.EXTRA_STATS: res.stats()}
        if res.x is not None:
            primal = {inverse_data[self.VAR_ID]: res.x}
            # res.obj includes the offset already? no: QPData.offset is 0 here
            return Solution(status, res.obj + inverse_data[s.OFFSET], primal, {}, attr)
        return failure_solution(status, attr)
