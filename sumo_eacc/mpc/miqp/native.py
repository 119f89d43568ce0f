"""DAQP's own branch & bound (C, depth first, hot-started node QPs) on the reduced MIQP: the
default search (``bnb="native"``), with the real-time reserve and running cost estimates.

Measured on the recorded corridor steps (issue #6) it beats the Python B&B (``python_bnb.py``)
at N = 8, 15 and 25, with or without the perspective relaxation: the Python loop re-factors
DAQP's working set at every node, DAQP's own B&B only adds or removes the branched bound.
DAQP's B&B has no node or total-iteration limit (its ``iter_limit`` is per node QP): without a
time limit it runs to its proven optimum.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from .perspective import PERSPECTIVE_THETA, perspective_reference, perspective_shift
from .qpdata import (EXIT_BNB_LIMIT_INCUMBENT, EXIT_CYCLE, EXIT_INFEASIBLE, EXIT_OPTIMAL, EXIT_TIMELIMIT,
                     SENSE_BINARY, daqp_module)
from .softform import SOFT_SLACKS, daqp_soft, soft_form
from .subqp import fixed_solve, root_bound

#: DAQP measures its relative gap on its own objective (ours minus a constant), and the
#: fixed-bits QP and a B&B leaf agree only to ~1e-8 relative (0bf48c3): DAQP is asked for this
#: share of ``rel_gap`` (``rel_subopt``), and a plan must beat the warm start by as much
DAQP_GAP_SHARE = 0.1
#: DAQP's B&B checks its time limit every this many nodes (``nodecount & 31`` in DAQP's bnb.c)
DAQP_CLOCK_NODES = 32
#: Real-time mode: at most this share of the time limit is held back from DAQP's B&B for what a
#: time-out still needs (setup, root bound, all-on sequence, polish, DAQP's clock granularity).
#: The running estimates jump up after one slow step; uncapped, one preempted solve left DAQP
#: ~0.1 ms for many later steps (issue 17).
RESERVE_MAX_FRACTION = 0.25
#: cold QP solves reserved after a B&B time-out: the root bound, the all-on sequence and the
#: polish (one each), plus 0.3 of one as a margin for the estimate (2.3 = root bound + polish +
#: 0.3 in 82fe2b2; the all-on sequence added one in 8c1f690)
RESERVE_COLD_QPS = 3.3
RESERVE_MARGIN_S = 1e-3  # Python work between DAQP's stop and the return (finish, unpacking)
MIN_DAQP_TIME_LIMIT_S = 1e-4  # DAQP always gets at least this (a limit <= 0 would mean none)
#: running cost estimates (``_remember``): a new maximum is taken at once, a lower value only
#: with this weight per step (a reserve, not a mean)
COST_NEW_WEIGHT = 0.1
COST_OLD_WEIGHT = 0.9


def solve_native(red, binary_start, time_limit, rel_gap, settings, finish, deadline=None, costs=None,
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
    multipliers (``fixed_solve``) and the perspective reference (``perspective_reference``).
    Without binaries (the baseline's QP) the one DAQP solve is the whole search: nothing is
    reserved for nodes, and a time-out has no incumbent (``limit_no_incumbent``).
    ``finish(status, z, bound, nodes, solves, source)`` makes the result (``bnb.py``).
    """
    costs = {} if costs is None else costs
    nb = red.bin_pos.size
    label = "warm_start"
    if binary_start is None and nb:
        # no previous plan: all bits on is the least restrictive sequence (it allows every force
        # an off bit allows), so its exact value is an incumbent whenever the MIQP is feasible
        binary_start, label = np.ones(nb), "all_on"
    z_ws, ub, src, solves = _warm_start(red, binary_start, label, costs)
    if z_ws is not None and red.squares is not None and perspective_theta > 0:
        # exact reformulation around the warm start: same MIQP, tighter node relaxations
        t_ref = perspective_reference(red.squares, z_ws, costs)
        H2, f2 = perspective_shift(red.H, red.f, red.squares, t_ref, perspective_theta)
        red = replace(red, H=H2, f=f2)
        ub = red.value(z_ws)
    st = _daqp_settings(red, ub, rel_gap, settings, time_limit, deadline, costs)
    z, fv, flag, info = _search(red, st, soft_slacks, costs)
    nodes = int(info.get("nodes", 0))
    solves += nodes
    if flag == EXIT_OPTIMAL:
        z = np.array(z)
        return finish("optimal", z, red.value(z), nodes, solves, "bnb")
    if flag == EXIT_INFEASIBLE:
        if z_ws is not None:  # nothing better than the warm start
            return finish("optimal", z_ws, ub, nodes, solves, src)
        return finish("infeasible", None, np.inf, nodes, solves, "")
    if flag in (EXIT_BNB_LIMIT_INCUMBENT, EXIT_TIMELIMIT) or (time_limit and flag < 0):
        return _time_out(red, z if flag == EXIT_BNB_LIMIT_INCUMBENT else None, (z_ws, src, ub),
                         binary_start, nodes, solves, costs, finish)
    if z_ws is not None:
        return finish("user_limit", z_ws, -np.inf, nodes, solves, src)
    return finish("solver_error", None, -np.inf, nodes, solves, "")


def _warm_start(red, binary_start, label, costs):
    """The exact value of the starting bits (QP with the bits fixed): (z, value, label, solves);
    (None, inf, "", solves) without a start or if its QP is infeasible."""
    nb = red.bin_pos.size
    ub, src, z_ws, solves = np.inf, "", None, 0
    if binary_start is None:
        return z_ws, ub, src, solves
    bits = np.clip(np.round(np.asarray(binary_start, float).ravel()), 0, 1)
    if bits.size != nb:
        return z_ws, ub, src, solves
    cold = getattr(costs.get("fixed_lam"), "size", -1) != red.bu.size - nb  # see fixed_solve
    t_cold = time.perf_counter()
    z_ws = fixed_solve(red, bits, memory=costs)
    if cold:  # the reserve for the root bound and the polish needs a cold QP's cost
        _remember(costs, "cold_qp", time.perf_counter() - t_cold)
    solves += 1
    if z_ws is not None:
        ub, src = red.value(z_ws), label
    return z_ws, ub, src, solves


def _daqp_settings(red, ub, rel_gap, settings, time_limit, deadline, costs):
    """DAQP's settings for the search: its gap, the incumbent bound and, in real-time mode only
    (the one place where the clock decides), its time limit less the reserve."""
    # DAQP measures its relative gap on its own objective (ours minus a constant): a share of
    # rel_gap keeps the result within rel_gap of the optimum in our units
    st = dict(eps_prox=0.0, rel_subopt=DAQP_GAP_SHARE * rel_gap)
    st.update(settings or {})
    if np.isfinite(ub):  # the B&B's fval_bound is in objective units (it adds vv itself)
        # only plans better than the warm start by more than a share of rel_gap (the fixed-bits
        # QP and a B&B leaf agree only to ~1e-8 relative): a tie keeps the warm start
        st["fval_bound"] = ub - red.c - DAQP_GAP_SHARE * rel_gap * max(1.0, abs(ub))
    if time_limit:
        left = (deadline - time.perf_counter()) if deadline is not None else time_limit
        st["time_limit"] = max(left - time_reserve(costs, red.bin_pos.size, time_limit), MIN_DAQP_TIME_LIMIT_S)
    return st


def _search(red, st, soft_slacks, costs):
    """DAQP's B&B on the (soft form of the) reduced problem: (z, fval, flag, info); the setup
    and node costs are remembered in ``costs``."""
    nb = red.bin_pos.size
    sense = np.zeros(red.bu.size, dtype=np.int32)
    sense[red.bin_pos] = SENSE_BINARY
    form = (soft_form(red.H, red.f, red.A, red.bu, red.bl, red.bin_pos, red.squares, memory=costs)
            if soft_slacks else None)
    if form is not None:
        z, fv, flag, info = daqp_soft(form, sense, st)
        if flag == EXIT_CYCLE:
            # the same problem with its slacks as variables (soft_form's doc): DAQP cycled on
            # the soft rows of a degenerate node, with the bus at 0.1-0.4 m/s just before a stop
            # (Berlin, N = 15: 52 "fallback1:error" steps), and solves the explicit form
            soft_info = info
            z, fv, flag, info = daqp_module().solve(red.H, red.f, red.A, red.bu, red.bl, sense, **st)
            info = dict(info)
            info["soft_cycled"] = True
            info["setup_time"] = float(info.get("setup_time", 0.0)) + float(soft_info.get("setup_time", 0.0))
    else:
        z, fv, flag, info = daqp_module().solve(red.H, red.f, red.A, red.bu, red.bl, sense, **st)
    _remember(costs, "daqp_setup", float(info.get("setup_time", 0.0)))
    nodes = int(info.get("nodes", 0))
    if nodes > 0 and nb:  # without binaries the "node" is the whole QP: not a node cost
        _remember(costs, "node", float(info.get("solve_time", 0.0)) / nodes)
    return z, fv, flag, info


def _time_out(red, z, warm, binary_start, nodes, solves, costs, finish):
    """A time limit: the best of DAQP's incumbent ``z``, the warm start and the all-on sequence,
    with the root relaxation as proven bound. ``warm``: (z, source, value) of the warm start."""
    nb = red.bin_pos.size
    if not nb:  # the QP itself timed out: no plan, and its bound would be the same QP again
        return finish("limit_no_incumbent", None, -np.inf, nodes, solves, "")
    z_bb = np.array(z) if z is not None else None
    best, best_src, best_val = warm
    if z_bb is not None and np.all(np.isfinite(z_bb)):
        v = red.value(z_bb)
        if v < best_val:
            best, best_src, best_val = z_bb, "bnb", v
    if not (binary_start is not None and np.all(np.round(binary_start) == 1)):
        # the all-on sequence allows everything an off bit allows: a time-limited step is
        # never worse than driving with the engine on (a stale warm start can be far worse);
        # not re-solved when it was the warm start
        z_on = fixed_solve(red, np.ones(nb))
        solves += 1
        v_on = red.value(z_on) if z_on is not None else np.inf
        if v_on < best_val:
            best, best_src, best_val = z_on, "all_on", v_on
    t_cold = time.perf_counter()
    bound = root_bound(red)
    _remember(costs, "cold_qp", time.perf_counter() - t_cold)
    solves += 1
    if best is None:
        return finish("limit_no_incumbent", None, bound, nodes, solves, "")
    return finish("user_limit", best, bound, nodes, solves, best_src)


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
    need = (costs["daqp_setup"] + RESERVE_COLD_QPS * costs.get("cold_qp", 0.0)
            + DAQP_CLOCK_NODES * costs.get("node", 0.0) + RESERVE_MARGIN_S)
    return min(need, cap)


def _remember(costs, key, seconds):
    """Running estimate of a cost: jumps up at once, decays slowly (a reserve, not a mean)."""
    old = costs.get(key, 0.0)
    costs[key] = seconds if seconds > old else COST_OLD_WEIGHT * old + COST_NEW_WEIGHT * seconds
