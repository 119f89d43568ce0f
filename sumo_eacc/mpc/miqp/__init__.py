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
relaxation, python B&B only), ``node_limit`` (python), ``daqp`` (dict of DAQP settings),
``perspective_theta``, ``soft_slacks``, ``blas_threads``.
``warm_start=True`` with the boolean variable's ``value`` set works as ``binary_start`` too.

On CVXPY's QP standard form (min 1/2 x'Px + q'x, Ax = b, Fx <= g, lb <= x <= ub, boolean
indices), one module per step:

- ``qpdata``: that form (``QPData``: objective, violation check) and DAQP's conventions;
- ``reduce``: the equalities eliminated, free slacks presolved, single-variable rows made
  bounds, the Hessian made positive definite without changing the MIQP (``Reducer``);
- ``perspective``: semicontinuous squares and the exact perspective shift around the warm
  start (tighter node relaxations for the native B&B, same MIQP);
- ``softform``: quadratic slacks as DAQP soft rows (a smaller, equal problem);
- ``native``: DAQP's own B&B (default), pruned from the start by the exact value of
  ``binary_start``; the real-time reserve and cost estimates (``time_reserve``);
- ``python_bnb`` and ``relaxation``: our B&B (node limit, branching rules) and its tighter
  perspective-cut + binary-envelope node relaxation;
- ``subqp``: single QPs (bits fixed, root relaxation); ``bnb``: ``solve_miqp`` (reduce,
  search, polish, map back); ``cvxpy_solver``: ``DAQP_BNB``; ``blas``: OpenBLAS threads.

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
(``blas``). Importing or constructing the solver changes no process state.

Without ``time_limit`` (the project's default, deterministic mode) nothing here looks at the
clock: the result depends only on the data and the options. DAQP's own B&B has no node or
total-iteration limit (its ``iter_limit`` is per node QP), so the native path then runs to its
proven optimum; ``node_limit`` bounds the Python B&B only.
"""

from __future__ import annotations

from .blas import BLAS_THREADS, limit_blas_threads, openblas_threads
from .bnb import AUTO_RELAXATION_BITS, DEFAULT_BNB, MIQPResult, solve_miqp
from .cvxpy_solver import DAQP_BNB
from .native import DAQP_CLOCK_NODES, RESERVE_MAX_FRACTION, time_reserve
from .perspective import OFF_FAMILY_KAPPA, PERSPECTIVE_THETA, perspective_reference, perspective_shift
from .qpdata import INF, QPData
from .reduce import Reduced, Reducer
from .softform import SOFT_SLACKS, SoftForm, soft_form

__all__ = ["AUTO_RELAXATION_BITS", "BLAS_THREADS", "DAQP_BNB", "DAQP_CLOCK_NODES", "DEFAULT_BNB", "INF",
           "MIQPResult", "OFF_FAMILY_KAPPA", "PERSPECTIVE_THETA", "QPData", "RESERVE_MAX_FRACTION",
           "Reduced", "Reducer", "SOFT_SLACKS", "SoftForm", "limit_blas_threads", "openblas_threads",
           "perspective_reference", "perspective_shift", "soft_form", "solve_miqp", "time_reserve"]
