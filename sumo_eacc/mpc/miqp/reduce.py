"""The reduction of the MIQP to what DAQP solves: equalities eliminated, free slacks presolved,
single-variable rows made bounds, the Hessian made positive definite without changing the MIQP.

1. The equalities (dynamics, CVXPY's auxiliaries) are eliminated by a basic/non-basic split over
   continuous variables (basis chosen once per pattern, sparse LU per solve, both kept while the
   equality values repeat): x = T y + t0.
2. Presolve: free slacks without cost (e.g. a gap slack whose weight is switched off) are
   dropped with their rows and filled in afterwards; rows on one variable become bounds.
3. Regularization: each binary gets ``rho (n^2 - n)`` (zero at n in {0, 1}, <= 0 between:
   relaxations stay lower bounds); continuous directions still without curvature get a tiny
   ``delta`` (objective error <= delta/2 |x|^2, ~1e-9 relative; the returned objective is
   recomputed from CVXPY's data).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .perspective import PerspectiveStructure, squares_over_z
from .qpdata import INF, QPData
from .relaxation import Relaxation, binary_envelope, perspective_relaxation

#: threshold pivoting of the basis choice: a pivot at least this share of its row's largest
#: entry (the classic threshold u = 0.1 of sparse LU codes such as MA48/UMFPACK)
PIVOT_THRESHOLD = 0.1
#: a basis solve with entries beyond this is treated as singular (new pivots are chosen)
BASIS_SOLUTION_MAX = 1e10
ROW_NOISE = 1e-13  # entries below this share of their row's largest are cancellation noise
#: presolve plans kept (per pattern of candidates, infinite sides, rows and signs); the closed
#: loop revisits a few; past this many the cache starts over (bounded memory)
PRESOLVE_CACHE_SIZE = 64
FLAT_CURVATURE = 1e-10  # a diagonal below this share of the median curvature is flat
NO_COST = 1e-14  # a linear cost below this share of the median curvature is no cost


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
    rel: Relaxation | None = None  # tighter node relaxation (None: nodes use this problem)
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


def _pattern_key(*mats):
    """The sparsity patterns of ``mats`` as an exact key (the bytes, not their hash)."""
    mats = [m if hasattr(m, "indptr") else sp.csr_matrix(m) for m in mats]
    return tuple((m.shape, m.indptr.tobytes(), m.indices.tobytes()) for m in mats)


class Reducer:
    """Eliminates the equalities and presolves free slacks for DAQP.

    The basic variables (eliminated by the equalities) are chosen once per sparsity pattern:
    singleton columns first (CVXPY's auxiliaries of sum_squares), then variables occurring in
    many equalities (states), with threshold pivoting; binaries are never basic.
    Per solve only numeric work is done (sparse LU of the basis).

    ``rho_rel`` / ``delta_rel``: the binary and flat-direction regularization relative to the
    median curvature (see the module docstring); ``binary_envelope``, ``perspective``,
    ``persp_cuts``, ``persp_theta``, ``extra_weight``: the Python B&B's node relaxation
    (``relaxation.py``). One ``Reducer`` serves one problem (its caches and ``costs``: the
    running cost estimates and step-to-step memory of the native B&B).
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
        self._T_version = 0  # counts new T (for caches derived from it)
        self._presolve_cache = {}
        self._persp_key = None
        self._persp = None
        self._sq_cache = None
        self._inv_cache = None
        self.last_timing = None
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
            good = cand[mag >= PIVOT_THRESHOLD * mag.max()]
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

    # the reduction, step by step ---------------------------------------------
    def reduce(self, qp: QPData, _retry=True, relax=True) -> Reduced:
        """The reduced problem of ``qp``; ``relax``: also the Python B&B's node relaxation
        (otherwise the semicontinuous squares of the native B&B's perspective shift)."""
        tm = [time.perf_counter()]
        key = self._pattern_key(qp)
        if key != self._key:
            self._choose_pivots(qp)
            self._key = key
            self._T_cache = None
        A = qp.Aeq.tocsr()
        elim = self._eliminate(qp, A)
        if elim is None:
            self._T_cache = None
            if _retry:
                self._choose_pivots(qp)
                return self.reduce(qp, _retry=False, relax=relax)
            raise np.linalg.LinAlgError("singular equality basis")
        T, t0 = elim[:2]
        tm.append(time.perf_counter())
        H, f, c = self._objective(qp, *elim)
        tm.append(time.perf_counter())
        GA, gu, gl = self._rows_over_y(qp, A, T, t0)
        tm.append(time.perf_counter())
        lbY, ubY = self._bounds_over_y(qp)
        scale, flat = self._curvature(H)
        drop_rows, keep, fill, GAd = self._presolve(GA, gu, gl, f, flat, lbY, ubY, scale)
        tm.append(time.perf_counter())
        GAk, gu, gl, lbK, ubK, kp, infeasible = self._rows_to_bounds(GA, GAd, gu, gl, drop_rows, keep,
                                                                     lbY, ubY)
        tm.append(time.perf_counter())
        H = H[np.ix_(kp, kp)]
        f = f[kp].copy()
        posz = -np.ones(self.nonbasic.size, int)
        posz[kp] = np.arange(kp.size)
        bpz = posz[self.bin_pos_y]
        flatz = flat[kp]
        rho = self.rho_rel * scale
        delta = self.delta_rel * scale
        # exact problem E (leaves, incumbents)
        HE, fE, vvE = _regularize(H.copy(), f.copy(), bpz, flatz, rho, delta, scale)
        # relaxation R (nodes): perspective cuts and the binary envelope, exact at 0/1 points
        ctx = (qp, T, t0, kp, posz, bpz, scale)
        squares = self._squares(ctx) if not relax else None
        rel, n_persp, n_pairs = (self._node_relaxation(ctx, H, f, c, GAk, gu, gl, lbK, ubK, flatz, rho, delta)
                                 if relax else (None, 0, 0))
        tm.append(time.perf_counter())
        self.last_timing = np.diff(tm)
        return Reduced(H=np.ascontiguousarray(HE), f=fE, c=c, vv=vvE, A=np.ascontiguousarray(GAk),
                       bu=np.concatenate([ubK, gu]), bl=np.concatenate([lbK, gl]),
                       bin_pos=bpz, T=T, t0=t0, keep=kp, slack_fill=fill,
                       infeasible=infeasible, rel=rel, squares=squares,
                       reg=dict(rho=rho, delta=delta, n_flat=int(flatz.sum()), n_dropped=len(fill),
                                n_pairs=n_pairs, n_persp=n_persp))

    def _eliminate(self, qp, A):
        """x = T y + t0 from the equalities: (T, t0, key of A, LU of the basis, the cache entry
        it came from or None), or None if the basis is singular.

        T depends on the equality matrix only, H also on P: in closed loop both repeat for many
        steps (they change with the predicted gears), so they are kept while unchanged
        (``self._T_cache``, completed by ``_objective``)."""
        n = qp.n
        B, Nn = self.basic, self.nonbasic
        ny = Nn.size
        t0 = np.zeros(n)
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
                    ok = bool(np.all(np.isfinite(sol)) and np.abs(sol).max() < BASIS_SOLUTION_MAX)
                except RuntimeError:
                    ok = False
                if ok:
                    sol0 = sol[:, 0]
                    TB = sol[:, 1:]
                    TB[np.abs(TB) < 1e-14 * max(1.0, np.abs(TB).max())] = 0.0
                    stack = sp.vstack([sp.identity(ny, format="csr"), sp.csr_matrix(-TB)], format="csr")
                    T = stack[self._inv_order(n)]
            if not ok:
                return None
            t0[B] = sol0
        else:
            lu, T = None, sp.identity(n, format="csr")
        return T, t0, a_key, lu, cache

    def _objective(self, qp, T, t0, a_key, lu, cache):
        """The objective over y: (H, f, c); H kept with T while P's values repeat."""
        P = qp.P if sp.issparse(qp.P) and qp.P.format in ("csr", "csc") else sp.csr_matrix(qp.P)
        p_key = (P.format, P.indptr.tobytes(), P.indices.tobytes(), P.data.tobytes())
        if cache is not None and cache[3] == p_key:
            H = cache[4]
        else:
            H = (T.T @ (P @ T)).toarray()
            H = 0.5 * (H + H.T)
        if cache is None:
            self._T_version += 1
        self._T_cache = (a_key, lu, T, p_key, H)  # H is only read later (H[ix_] copies)
        Pt0 = P @ t0
        f = np.asarray(T.T @ (Pt0 + qp.q)).ravel()
        c = float(0.5 * t0 @ Pt0 + qp.q @ t0 + qp.offset)
        return H, f, c

    def _rows_over_y(self, qp, A, T, t0):
        """The rows over y, gl <= GA y <= gu: G x <= h, the dependent equalities and the bounds
        of the basic variables, without cancellation noise."""
        B = self.basic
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
            GA = sp.csr_matrix((0, self.nonbasic.size))
            gu = gl = np.zeros(0)
        # drop numerical noise (cancellations) relative to each row
        if GA.nnz:
            # reduceat over the non-empty rows only (an empty last row would index past the data)
            full = np.diff(GA.indptr) > 0
            rmax = np.zeros(GA.shape[0])
            rmax[full] = np.maximum.reduceat(np.abs(GA.data), GA.indptr[:-1][full])
            rowof = np.repeat(np.arange(GA.shape[0]), np.diff(GA.indptr))
            GA.data[np.abs(GA.data) <= ROW_NOISE * rmax[rowof]] = 0.0
            GA.eliminate_zeros()
        return GA, gu, gl

    def _bounds_over_y(self, qp):
        """Bounds of the non-basic variables (binaries within [0, 1]), in DAQP's infinity."""
        Nn = self.nonbasic
        lbY = np.where(np.isfinite(qp.lb[Nn]), qp.lb[Nn], -INF)
        ubY = np.where(np.isfinite(qp.ub[Nn]), qp.ub[Nn], INF)
        bp = self.bin_pos_y
        lbY[bp] = np.maximum(lbY[bp], 0.0)
        ubY[bp] = np.minimum(ubY[bp], 1.0)
        return lbY, ubY

    def _curvature(self, H):
        """(scale: median positive curvature, flat: continuous directions without curvature)."""
        d = np.diag(H).copy()
        pos_d = d[d > 1e-12]
        scale = _median(pos_d) if pos_d.size else 1.0
        isb = np.zeros(H.shape[0], bool)
        isb[self.bin_pos_y] = True
        flat = (~isb) & (d <= FLAT_CURVATURE * scale)
        return scale, flat

    def _presolve(self, GA, gu, gl, f, flat, lbY, ubY, scale):
        """A flat variable without cost whose rows all relax in one direction is a free slack:
        dropped with its rows, filled in afterwards. Returns (rows dropped, variables kept,
        fill list of ``Reduced.slack_fill``, dense GA). The plan depends on the candidates, the
        infinite sides, the row pattern and the coefficient signs (which direction relaxes):
        it is cached on all of them."""
        m = GA.shape[0]
        cand = flat & (np.abs(f) <= NO_COST * max(1.0, scale)) & (ubY >= INF)
        pkey = (cand.tobytes(), (gu >= INF).tobytes(), (gl <= -INF).tobytes(), m,
                GA.indices.tobytes(), GA.indptr.tobytes(), np.packbits(GA.data > 0).tobytes())
        plan = self._presolve_cache.get(pkey)
        if plan is None:
            plan = self._presolve_plan(GA, gu, gl, cand)
            if len(self._presolve_cache) > PRESOLVE_CACHE_SIZE:
                self._presolve_cache.clear()
            self._presolve_cache[pkey] = plan
        drop_cols, drop_rows_idx, col_rows = plan
        drop_rows = np.zeros(m, bool)
        drop_rows[drop_rows_idx] = True
        keep = np.ones(GA.shape[1], bool)
        keep[drop_cols] = False
        fill = []
        GAd = GA.toarray()
        if drop_cols.size:
            R = GAd[drop_rows_idx]
            for j, (lo_i, hi_i) in zip(drop_cols, col_rows):
                ridx = drop_rows_idx[lo_i:hi_i]
                fill.append((j, R[lo_i:hi_i], gl[ridx].copy(), gu[ridx].copy(), lbY[j]))
        return drop_rows, keep, fill, GAd

    @staticmethod
    def _rows_to_bounds(GA, GAd, gu, gl, drop_rows, keep, lbY, ubY):
        """Empty rows checked, rows on a single variable made simple bounds (cheap in DAQP), the
        other rows normalized: (A over z, gu, gl, lb, ub over z, kept positions, infeasible)."""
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
        return GAk, gu, gl, lbK, ubK, kp, infeasible

    # semicontinuous squares ----------------------------------------------------
    def _perspective_structure(self, qp):
        """The on/off structure of ``qp``'s squares (found once per pattern), or None."""
        if not self.perspective:
            return None
        key = (_pattern_key(qp.P, qp.G, qp.Aeq), qp.bin_idx.tobytes(),
               *(getattr(m, "format", None) for m in (qp.P, qp.G, qp.Aeq)))
        if self._persp_key != key:
            self._persp = PerspectiveStructure(qp)
            self._persp_key = key
        return self._persp if self._persp.ok else None

    def _squares(self, ctx):
        """The native B&B's semicontinuous squares over z (``perspective_shift``), or None."""
        qp, T, t0, kp, posz, bpz, scale = ctx
        if not bpz.size or self._perspective_structure(qp) is None:
            return None
        return self._onoff_rows_cached(qp, T, t0, kp, posz, scale)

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
        hit = self._sq_cache
        if hit is None or hit[0] != key:
            rows = squares_over_z(idx, bidx, qp, T, t0, kp, posz, self.bin_pos_y,
                                  1e-12 * max(1.0, scale), pii > 0)
            hit = self._sq_cache = (key, rows)
        rows = hit[1]
        if rows is None:
            return None
        A, bz, sel = rows
        return A, bz, pii[sel]

    def _node_relaxation(self, ctx, H, f, c, A, gu, gl, lb, ub, flat, rho, delta):
        """The Python B&B's node relaxation (perspective cuts, binary envelope), regularized:
        (Relaxation or None, cut squares, envelope pairs)."""
        qp, T, t0, kp, posz, bpz, scale = ctx
        HR, fR, AR, guR, glR, lbR, ubR, flatR = H.copy(), f.copy(), A, gu, gl, lb, ub, flat
        n_persp = n_pairs = 0
        if bpz.size and self._perspective_structure(qp) is not None:
            terms = self._persp.terms(qp)
            if terms is not None:
                HR, fR, AR, guR, glR, lbR, ubR, flatR, n_persp = perspective_relaxation(
                    terms, qp, T, t0, kp, posz, self.bin_pos_y, HR, fR, AR, guR, glR, lbR, ubR,
                    flatR, self.persp_cuts, self.persp_theta)
        if self.binary_envelope and bpz.size >= 2:
            HR, fR, AR, guR, glR, lbR, ubR, flatR, n_pairs = binary_envelope(
                HR, fR, AR, guR, glR, lbR, ubR, flatR, bpz, scale)
        if not (n_persp or n_pairs):
            return None, n_persp, n_pairs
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
        return rel, n_persp, n_pairs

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
        if self._inv_cache is None or self._inv_cache[0] is not self.basic:
            order = np.concatenate([self.nonbasic, self.basic])
            inv = np.empty(n, int)
            inv[order] = np.arange(n)
            self._inv_cache = (self.basic, inv)
        return self._inv_cache[1]
