"""Re-solving a DPP CVXPY MIQP without CVXPY's per-solve overhead (issue #6).

``CompiledProblem(problem)`` compiles once with ``problem.get_problem_data(solver=DAQP_BNB)``
and then, per solve, only applies the current parameter values through CVXPY's own compiled
parameter map (``ParamConeProg.apply_parameters``: sparse tensor times parameter vector, no
re-canonicalization), runs the branch & bound of :mod:`sumo_eacc.mpc.miqp` and hands the
result back through the solving chain's inverse (``problem.unpack_results``), so variable
values, ``problem.status``, ``problem.value`` and ``problem.solver_stats`` are set exactly as
``problem.solve(solver=DAQP_BNB())`` would set them (this is the route cvxpygen takes).

Example::

    comp = CompiledProblem(prob)              # once
    n_par.value = ...                         # per step: set parameters
    comp.solve(binary_start=np.r_[n_prev_plan[1:], n_prev_plan[-1]], time_limit=0.05)
    comp.status, comp.value, comp.stats       # or prob.status, prob.value, var.value
"""

from __future__ import annotations

import time
import warnings

import numpy as np
import scipy.sparse as sp

import cvxpy as cp
import cvxpy.settings as s
from cvxpy.error import SolverError

from .miqp import DAQP_BNB, QPData, Reducer, solve_miqp


class CompiledProblem:
    """A DPP problem compiled once for :class:`DAQP_BNB`, re-solved from parameter values."""

    def __init__(self, problem: cp.Problem, solver: DAQP_BNB | None = None, **defaults):
        if not problem.is_dpp():
            raise ValueError("CompiledProblem needs a DPP problem")
        self.problem = problem
        self.solver = solver or DAQP_BNB()
        self.defaults = dict(self.solver.defaults)
        self.defaults.update(defaults)
        data, chain, inverse_data = problem.get_problem_data(solver=self.solver)
        self.chain = chain
        self.inverse_data = inverse_data
        self.param_prog = data[s.PARAM_PROB]
        self.n_var = int(data["n_var"])
        self.n_eq = int(data["n_eq"])
        self.bin_idx = np.asarray(sorted(data[s.BOOL_IDX]), dtype=int)
        if data[s.INT_IDX]:
            raise ValueError("DAQP_BNB handles boolean variables only")
        self.reducer = Reducer()
        self._bin_map = self._binary_map(inverse_data)
        self.status = None
        self.value = None
        self.result = None
        self.stats = {}

    def _binary_map(self, inverse_data):
        """For each boolean variable of the problem: positions of its entries among the bits."""
        offsets = None
        for inv in inverse_data:
            if hasattr(inv, "var_offsets") and hasattr(inv, "x_length") and inv.x_length == self.n_var:
                offsets = inv.var_offsets
        pos = {int(j): i for i, j in enumerate(self.bin_idx)}
        out = {}
        if offsets is None:
            return out
        for var in self.problem.variables():
            if var.attributes.get("boolean") and var.id in offsets:
                idx = offsets[var.id] + np.arange(var.size)
                if all(int(i) in pos for i in idx):
                    out[var.id] = np.array([pos[int(i)] for i in idx])
        return out

    def binary_vector(self, start):
        """``start`` as an array over all bits: an array already, or {variable: values}."""
        if start is None:
            return None
        if isinstance(start, dict):
            bits = np.full(self.bin_idx.size, np.nan)
            for var, val in start.items():
                bits[self._bin_map[var.id]] = np.asarray(val, float).ravel(order="F")
            if np.isnan(bits).any():
                return None
            return bits
        return np.asarray(start, float).ravel()

    def qp_data(self) -> tuple[QPData, float]:
        """CVXPY's QP standard form for the current parameter values."""
        P, q, d, AF, bg = self.param_prog.apply_parameters(quad_obj=True)
        ne = self.n_eq
        AF = sp.csr_matrix(AF)
        lb = self.param_prog.lower_bounds
        ub = self.param_prog.upper_bounds
        n = self.n_var
        qp = QPData(
            P=sp.csc_matrix(P), q=np.asarray(q, float), offset=0.0,
            Aeq=AF[:ne], beq=-np.asarray(bg[:ne], float),
            G=-AF[ne:], h=np.asarray(bg[ne:], float),
            lb=np.full(n, -np.inf) if lb is None else np.asarray(lb, float).copy(),
            ub=np.full(n, np.inf) if ub is None else np.asarray(ub, float).copy(),
            bin_idx=self.bin_idx)
        return qp, float(d)

    def solve(self, binary_start=None, time_limit=None, **opts):
        """Solve for the current parameter values; returns the objective value (or None).

        ``binary_start``: array over the problem's boolean entries (problem.variables() order),
        or {boolean variable: values}. Other options as for :class:`DAQP_BNB`.
        """
        t0 = time.perf_counter()
        o = dict(self.defaults)
        o.update(opts)
        qp, offset = self.qp_data()
        t1 = time.perf_counter()
        res = solve_miqp(qp, binary_start=self.binary_vector(binary_start), time_limit=time_limit,
                         rel_gap=o.get("rel_gap", 1e-6), abs_gap=o.get("abs_gap", 1e-9),
                         method=o.get("bnb", "python"), node_limit=o.get("node_limit"),
                         reducer=self.reducer, branching=o.get("branching", "first"),
                         settings=o.get("daqp"), relaxation=o.get("relaxation", "auto"))
        t2 = time.perf_counter()
        inv = self.inverse_data[-1]
        (inv.inverse_data if hasattr(inv, "inverse_data") else inv)[s.OFFSET] = offset
        try:
            with warnings.catch_warnings():  # CVXPY warns "may be inaccurate" on user_limit
                warnings.filterwarnings("ignore", message="Solution may be inaccurate")
                self.problem.unpack_results(res, self.chain, self.inverse_data)
        except SolverError:
            self.problem._status = s.SOLVER_ERROR
        self.result = res
        self.status = self.problem.status
        self.value = self.problem.value
        self.stats = res.stats()
        self.stats.update(apply_time=t1 - t0, bnb_time=t2 - t1, total_time=time.perf_counter() - t0)
        return self.value
