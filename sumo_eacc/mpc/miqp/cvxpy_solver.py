"""``DAQP_BNB``: the exact MIQP branch & bound as a CVXPY custom solver::

    prob.solve(solver=DAQP_BNB(), time_limit=0.1, binary_start=n_shifted)
"""

from __future__ import annotations

import weakref

import numpy as np

import cvxpy.settings as s
from cvxpy.reductions.solution import Solution, failure_solution
from cvxpy.reductions.solvers.qp_solvers.qp_solver import QpSolver

from .blas import BLAS_THREADS
from .bnb import DEFAULT_BNB, MIQPResult, solve_miqp
from .perspective import PERSPECTIVE_THETA
from .qpdata import QPData
from .reduce import Reducer
from .softform import SOFT_SLACKS

#: problems whose ``Reducer`` (caches, cost estimates, step-to-step memory) one solver instance
#: keeps; each entry is dropped with its problem's compiled data (weak keys), and past this many
#: live problems the oldest is dropped (it is rebuilt on its next solve)
REDUCER_CACHE_SIZE = 64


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
        self._reducers = weakref.WeakKeyDictionary()  # compiled problem data -> its Reducer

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
        red = self._reducer_for(data.get(s.PARAM_PROB))
        return solve_miqp(qp, binary_start=start, time_limit=opts.get("time_limit"),
                          rel_gap=opts.get("rel_gap", 1e-6), abs_gap=opts.get("abs_gap", 1e-9),
                          method=opts.get("bnb", DEFAULT_BNB), node_limit=opts.get("node_limit"),
                          reducer=red, branching=opts.get("branching", "first"),
                          settings=opts.get("daqp"), relaxation=opts.get("relaxation", "auto"),
                          perspective_theta=opts.get("perspective_theta", PERSPECTIVE_THETA),
                          soft_slacks=opts.get("soft_slacks", SOFT_SLACKS),
                          blas_threads=opts.get("blas_threads", BLAS_THREADS))

    def _reducer_for(self, param_prog):
        """The ``Reducer`` of one compiled problem (CVXPY's parameterized program, the same
        object for every solve of a problem). Keyed by the object itself, weakly: an entry
        goes with its problem, and a new problem can never inherit a dead one's caches (as
        with a key by ``id()``, which CPython reuses). Without such data: a fresh one."""
        if param_prog is None:
            return Reducer()
        red = self._reducers.get(param_prog)
        if red is None:
            if len(self._reducers) >= REDUCER_CACHE_SIZE:
                del self._reducers[next(iter(self._reducers.keys()))]  # the oldest live one
            red = self._reducers[param_prog] = Reducer()
        return red

    def invert(self, res: MIQPResult, inverse_data):
        status = self.STATUS.get(res.status, s.SOLVER_ERROR)
        attr = {s.SOLVE_TIME: res.solve_time, s.SETUP_TIME: res.setup_time,
                s.NUM_ITERS: res.nodes, s.EXTRA_STATS: res.stats()}
        if res.x is not None:
            primal = {inverse_data[self.VAR_ID]: res.x}
            # res.obj is without the constant (QPData.offset is 0 here): CVXPY's offset added
            return Solution(status, res.obj + inverse_data[s.OFFSET], primal, {}, attr)
        return failure_solution(status, attr)
