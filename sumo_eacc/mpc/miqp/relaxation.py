"""The Python B&B's tighter node relaxation (``relaxation=True``): a lower bound of the MIQP,
exact at 0/1 points.

Squares of semicontinuous expressions (x = 0 when n = 0) are replaced by tangent cuts of their
perspective x^2/n, and squares among binaries (the switching cost zeta (n_k - n_{k-1})^2) by
their convex envelope zeta |n_k - n_{k-1}|; leaves are evaluated with the exact QP. Far fewer
nodes (N = 25 closed loop: median 19 instead of 700+), each a bigger QP. The native B&B uses
the exact perspective shift instead (``perspective.py``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .perspective import squares_over_z
from .qpdata import INF

#: squares smaller than this share of the largest over their range are left to the plain
#: relaxation (cuts on them tighten nothing measurable and cost rows)
NEGLIGIBLE_SQUARE = 1e-3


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


def semicontinuous_squares(terms, qp, T, t0, kp, posz, bin_pos_y):
    """The squares 1/2 p_i x_i^2 with x_i = a_i'z (no constant, no dropped slack) and x_i = 0
    whenever its bit is 0: (rows a_i over z, the bits' positions in z, p_i, lo_i, hi_i), or None.
    Negligible squares (< ``NEGLIGIBLE_SQUARE`` of the largest over their range) are left out."""
    idx, bidx, lo, hi, pii = terms
    mag = 0.5 * pii * np.maximum(lo ** 2, hi ** 2)
    rows = squares_over_z(idx, bidx, qp, T, t0, kp, posz, bin_pos_y, 1e-12 * (1 + np.abs(hi)),
                          mag > NEGLIGIBLE_SQUARE * max(1e-300, mag.max()))
    if rows is None:
        return None
    A, bz, sel = rows
    return A, bz, pii[sel], lo[sel], hi[sel]


def perspective_relaxation(terms, qp, T, t0, kp, posz, bin_pos_y, H, f, A, gu, gl, lb, ub, flat,
                           n_cuts, theta):
    """Replace 1/2 P_ii x_i^2 by 1/2 P_ii (theta x_i^2 + (1 - theta) s_i tau_i) with
    s_i tau_i >= 2 r x_i - r^2 n_b for cut ratios r: tangents of the perspective x_i^2 / n_b,
    a lower bound of the term for fractional n_b, equal to it at n_b in {0, 1} up to the
    tangent gap (leaves are solved with the exact objective).
    """
    sc = semicontinuous_squares(terms, qp, T, t0, kp, posz, bin_pos_y)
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


def binary_envelope(H, f, A, gu, gl, lb, ub, flat, bp, scale):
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
