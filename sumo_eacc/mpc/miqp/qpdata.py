"""The MIQP in CVXPY's QP standard form, its objective and violation check, and DAQP's
conventions (infinity, exit flags, constraint-sense bits) shared by the other modules."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

import cvxpy.settings as s

INF = 1e30  # DAQP's infinity (DAQP_INF in DAQP's include/constants.h)

# DAQP's exit flags (include/constants.h of DAQP 0.11) and the one of its B&B
EXIT_SOFT_OPTIMAL = 2  # optimal, some soft rows violated (their slacks > 0)
EXIT_OPTIMAL = 1
EXIT_INFEASIBLE = -1  # with fval_bound: also "nothing better than the bound"
EXIT_CYCLE = -2  # DAQP detected cycling of its active set
EXIT_OVERDETERMINED_INITIAL = -6
EXIT_TIMELIMIT = -7
EXIT_BNB_LIMIT_INCUMBENT = 5  # DAQP's B&B stopped by a limit with an incumbent (handled since e1df7fc)

# DAQP's constraint-sense bits (include/constants.h)
SENSE_SOFT = 8  # the row may be violated, its slack penalized by 1/2 s^2 / rho
SENSE_BINARY = 16  # the row (a simple bound) is active at its lower or upper bound: a binary


def daqp_module():
    """DAQP, imported on first use (CVXPY's solver registry imports this package)."""
    import daqp

    return daqp


@dataclass
class QPData:
    """min 1/2 x'Px + q'x + offset  s.t.  Aeq x = beq, G x <= h, lb <= x <= ub, x[bin_idx] in {0,1}."""

    P: sp.spmatrix
    q: np.ndarray
    offset: float
    Aeq: sp.spmatrix
    beq: np.ndarray
    G: sp.spmatrix
    h: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    bin_idx: np.ndarray

    @property
    def n(self):
        return self.q.size

    @classmethod
    def from_cvxpy(cls, data, offset=0.0):
        n = int(data["n_var"])
        lb = data.get(s.LOWER_BOUNDS)
        ub = data.get(s.UPPER_BOUNDS)
        lb = np.full(n, -np.inf) if lb is None else np.asarray(lb, float).copy()
        ub = np.full(n, np.inf) if ub is None else np.asarray(ub, float).copy()
        if data.get(s.INT_IDX):
            raise ValueError("DAQP_BNB handles boolean variables only (no general integers)")
        bidx = np.asarray(sorted(data[s.BOOL_IDX]), dtype=int)
        return cls(P=sp.csc_matrix(data[s.P]), q=np.asarray(data[s.Q], float), offset=float(offset),
                   Aeq=sp.csr_matrix(data[s.A]), beq=np.asarray(data[s.B], float),
                   G=sp.csr_matrix(data[s.F]), h=np.asarray(data[s.G], float),
                   lb=lb, ub=ub, bin_idx=bidx)

    def objective(self, x):
        return float(0.5 * x @ (self.P @ x) + self.q @ x + self.offset)

    def violation(self, x):
        """Max violation of the constraints (incl. bounds and integrality) at x."""
        v = [0.0]
        if self.beq.size:
            v.append(np.abs(self.Aeq @ x - self.beq).max())
        if self.h.size:
            v.append((self.G @ x - self.h).max())
        v.append((self.lb - x).max())
        v.append((x - self.ub).max())
        if self.bin_idx.size:
            xb = x[self.bin_idx]
            v.append(np.abs(xb - np.round(xb)).max())
        return float(max(v))
