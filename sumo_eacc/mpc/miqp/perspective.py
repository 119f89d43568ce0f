"""Semicontinuous squares and the exact perspective shift of the native B&B.

A square 1/2 P_ii x_i^2 of the objective is *semicontinuous* when x_i = 0 whenever its engine
bit n_b = 0 (rows g_j x_j + g_b n_b <= 0 with x_j >= 0, or an auxiliary x_i = sum a_j x_j of such
x_j). ``PerspectiveStructure`` finds them (once per sparsity pattern, per sign signature);
``perspective_reference`` and ``perspective_shift`` rewrite them around the warm start so that
node relaxations are nearly as tight as the perspective relaxation, in a plain QP (the MIQP is
unchanged at every 0/1 point). The Python B&B's cut relaxation is in ``relaxation.py``.
"""

from __future__ import annotations

import numpy as np

from .qpdata import QPData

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
#: on/off structures kept per sign signature: the closed loop revisits ~100 of them (a09696f);
#: past this many the cache starts over (bounded memory)
SIGNATURE_CACHE_SIZE = 512
ZERO_TOL = 1e-12  # a right-hand side or constant within this (relative) of 0 counts as 0


class PerspectiveStructure:
    """Which squares 1/2 P_ii x_i^2 are of a semicontinuous x_i (x_i = 0 when n_b = 0).

    x_j is "on/off with n_b" when rows g_j x_j + g_b n_b <= 0 bound it from above (g_j > 0)
    and from below (g_j < 0, or the bound x_j >= 0); an auxiliary x_i = sum a_j x_j
    (equality with zero right-hand side) of such x_j with the same n_b is too. The structure
    is found once per sparsity pattern; the ranges of x_i (when on) are recomputed per solve.
    """

    def __init__(self, qp: QPData):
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

    def signature(self, qp: QPData, tol=ZERO_TOL) -> bytes:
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
            if len(seen) >= SIGNATURE_CACHE_SIZE:
                seen.clear()
            t = self.terms(qp)
            seen[sig] = None if t is None else (t[0], t[1])
        onoff = seen[sig]
        if onoff is None:
            return None
        idx, bidx = onoff
        return idx, bidx, qp.P.diagonal()[idx]

    def terms(self, qp: QPData, tol=ZERO_TOL):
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


def squares_over_z(idx, bidx, qp, T, t0, kp, posz, bin_pos_y, t0_tol, keep):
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
