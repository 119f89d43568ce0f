"""The native B&B's quadratic slacks as DAQP soft rows (``soft_form``, option ``soft_slacks``).

A slack z_j >= 0 whose only cost is 1/2 h_j z_j^2 and which relaxes one row (or a range) is
eliminated and its row becomes a DAQP soft row with weight 1/h_j: the same problem, smaller
(N = 15: 105 -> 60 variables, 218 -> 203 rows; B&B setup 0.68 -> 0.27 ms, a82bde1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .qpdata import EXIT_OPTIMAL, EXIT_SOFT_OPTIMAL, INF, SENSE_SOFT, daqp_module

#: quadratic slacks as DAQP soft rows in the native B&B (``soft_form``); option ``soft_slacks``
SOFT_SLACKS = True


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
    sense[ns + p0] = SENSE_SOFT
    return SoftForm(H=np.ascontiguousarray(H.take(kc, axis=0).take(kc, axis=1)), f=f[kc],
                    A=np.ascontiguousarray(A2.take(kc, axis=1)),
                    bu=np.concatenate([bu[kc], gu2[kr]]), bl=np.concatenate([bl[kc], gl2[kr]]),
                    sense=sense, rho=rho, cols=kc, slack_cols=cols, slack_rows=p0, nz=nz)


def daqp_soft(form: SoftForm, sense_cols, settings):
    """DAQP (B&B if ``sense_cols`` marks binaries) on a ``SoftForm``: (z, fval, flag, info)
    with z over the full reduced variables; info["setup_time"] is the model's setup."""
    daqp = daqp_module()
    m = daqp.Model()
    sense = form.sense.copy()
    sense[: form.cols.size] |= sense_cols[form.cols]
    _, setup_s = m.setup(form.H, form.f, form.A, form.bu, form.bl, sense)
    m.soft_weights(rho_u=form.rho, rho_l=form.rho)
    m.settings = settings
    zs, fv, flag, info = m.solve()
    if flag == EXIT_SOFT_OPTIMAL:  # some soft rows violated (their slacks > 0): optimal here
        flag = EXIT_OPTIMAL
    info = dict(info)
    info["setup_time"] = setup_s
    z = form.expand(np.asarray(zs, float)) if zs is not None else None
    return z, fv, flag, info
