"""Single QPs on the reduced problem: the bits fixed (incumbents, the polish of a plan) and the
continuous relaxation (the root bound of a time-limited search)."""

from __future__ import annotations

import numpy as np

from .qpdata import EXIT_OPTIMAL, EXIT_SOFT_OPTIMAL, INF, daqp_module

SOLVED = (EXIT_OPTIMAL, EXIT_SOFT_OPTIMAL)


def fixed_solve(red, bits, z_start=None, memory=None):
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
    daqp = daqp_module()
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
        memory["fixed_lam"] = np.array(info["lam"]) if flag in SOLVED and "lam" in info else None
    if flag not in SOLVED:
        return None
    z = np.empty(nz)
    z[c] = zc
    z[bp] = bits
    return z


def root_bound(red):
    """Lower bound of the MIQP: its continuous relaxation (-inf if that solve fails)."""
    daqp = daqp_module()
    z, fv, flag, _ = daqp.solve(red.H, red.f, red.A, red.bu, red.bl,
                                np.zeros(red.bu.size, dtype=np.int32), eps_prox=0.0)
    return red.value(np.array(z)) if flag in SOLVED else -np.inf
