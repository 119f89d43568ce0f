"""``solve_miqp``: the MIQP solved exactly (to ``rel_gap``) without CVXPY: reduce, search
(native or Python B&B), polish and map the plan back to CVXPY's variables (``MIQPResult``)."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .blas import BLAS_THREADS, openblas_threads
from .native import solve_native
from .perspective import PERSPECTIVE_THETA
from .python_bnb import solve_python
from .qpdata import QPData
from .reduce import Reducer
from .softform import SOFT_SLACKS
from .subqp import fixed_solve

#: Default branch & bound: DAQP's own (``native.py``); "python" = ours (``python_bnb.py``)
DEFAULT_BNB = "native"
#: relaxation="auto": the Python B&B's perspective relaxation from this many binaries on
#: (measured: pays off from ~10 bits on, N = 15 and 25, not at N = 8; 23f3244)
AUTO_RELAXATION_BITS = 10
POLISH_TOL = 1e-12  # bits further than this from 0/1 get a polishing QP (rounding alone: ~1e-7 errors)


@dataclass
class MIQPResult:
    status: str  # optimal | user_limit | infeasible | limit_no_incumbent | solver_error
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
    ``method``: "native" (DAQP's B&B) or "python"; ``node_limit``, ``branching`` (``"first"``:
    earliest fractional bit = earliest horizon step, or ``"most"``) and ``relaxation`` ("auto",
    True, False) apply to the Python B&B. ``reducer``: the problem's ``Reducer`` (its caches
    and cost estimates carry over from solve to solve). ``settings``: DAQP settings.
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
    if relaxation == "auto":
        relaxation = qp.bin_idx.size >= AUTO_RELAXATION_BITS
    red = reducer.reduce(qp, relax=bool(relaxation) and method == "python")
    t_setup = time.perf_counter() - t_start
    deadline = t_start + time_limit if time_limit else np.inf
    finish = _finisher(qp, red, method, t_start, t_setup)
    if red.infeasible:
        return finish("infeasible", None, np.inf, 0, 0, "")
    if method == "native":
        return solve_native(red, binary_start, time_limit, rel_gap, settings, finish, deadline,
                            costs=reducer.costs, perspective_theta=perspective_theta, soft_slacks=soft_slacks)
    return solve_python(red, binary_start, deadline, node_limit, rel_gap, abs_gap, branching, settings,
                        relaxation, finish)


def _finisher(qp, red, method, t_start, t_setup):
    """``finish(status, z, bound, nodes, solves, source) -> MIQPResult``: the plan z over the
    reduced variables polished (exactly integral bits), mapped back to x and scored on
    ``qp``'s own data."""

    def finish(status, z, bound, nodes, solves, src):
        if z is None:
            return MIQPResult(status, None, np.nan, bound, np.inf, nodes, solves,
                              time.perf_counter() - t_start, t_setup, src, method)
        z = z.copy()
        bits = np.round(z[red.bin_pos])
        if np.any(np.abs(z[red.bin_pos] - bits) > POLISH_TOL):
            # polish: the continuous part for exactly integral bits (consistent plan)
            zp = fixed_solve(red, bits, z)
            if zp is not None:
                z = zp
                solves += 1
        z[red.bin_pos] = bits
        x = red.to_x(z)
        obj = qp.objective(x)
        # bound is in regularized units; the difference to the true objective is O(delta)
        return MIQPResult(status, x, obj, min(bound, obj), _gap(obj, bound), nodes, solves,
                          time.perf_counter() - t_start, t_setup, src, method)

    return finish
