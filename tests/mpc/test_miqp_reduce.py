"""``miqp.reduce`` (issue #6): the reduction to DAQP's problem changes no optimum, and its
caches give exactly what a fresh reduction gives."""

import cvxpy as cp
import numpy as np
import pytest
import scipy.sparse as sp

from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.miqp import DAQP_BNB, QPData, Reducer, solve_miqp
from sumo_eacc.mpc.settings import MPCSettings

from instances import standard_form


@pytest.fixture(scope="module")
def hmpc8():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB"))


def rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


def test_regularization_is_exact_at_binary_points():
    """rho (n^2 - n) vanishes at n in {0, 1}: a 2-variable MIQP with a known answer."""
    # min (x - 0.7)^2 + 0.3 n  s.t.  x <= 2 n,  x >= 0,  n binary  ->  n = 1, x = 0.7, value 0.3
    P = sp.csc_matrix(np.diag([2.0, 0.0]))
    qp = QPData(P=P, q=np.array([-1.4, 0.3]), offset=0.49, Aeq=sp.csr_matrix((0, 2)), beq=np.zeros(0),
                G=sp.csr_matrix(np.array([[1.0, -2.0], [-1.0, 0.0]])), h=np.zeros(2),
                lb=np.array([-np.inf, 0.0]), ub=np.array([np.inf, 1.0]), bin_idx=np.array([1]))
    for method in ("python", "native"):
        res = solve_miqp(qp, method=method, reducer=Reducer())
        assert res.status == "optimal"
        assert res.obj == pytest.approx(0.3, abs=1e-9)
        assert res.x[1] == 1.0 and res.x[0] == pytest.approx(0.7, abs=1e-7)


def test_reducer_cache_equals_a_fresh_reduction(hmpc8):
    """The kept basis factorization / Hessian (equality values unchanged) give exactly what a
    fresh reducer computes for the next instance."""
    qa, qb = standard_form(hmpc8, "follow", 0), standard_form(hmpc8, "follow", 1)
    assert np.array_equal(qa.Aeq.data, qb.Aeq.data) and not np.array_equal(qa.beq, qb.beq)
    kept = Reducer()
    kept.reduce(qa, relax=False)
    assert kept._T_cache is not None
    r1, r2 = kept.reduce(qb, relax=False), Reducer().reduce(qb, relax=False)
    for name in ("H", "f", "A", "bu", "bl", "t0"):
        np.testing.assert_allclose(getattr(r1, name), getattr(r2, name), rtol=1e-12, atol=1e-12)
    assert r1.c == pytest.approx(r2.c, rel=1e-12)


def test_constant_rows_are_reduced_away():
    """A constraint row without coefficients (e.g. a null cut −1 ≤ 0 of the engine-on baseline,
    last in the standard form) is a constant: it neither breaks the reduction nor changes the
    optimum (regression: the row-noise filter indexed past the data on an empty last row)."""
    x = cp.Variable(3)
    n = cp.Variable(2, boolean=True)
    a = cp.Parameter(nonneg=True, value=0.0)
    cons = [x >= -5, x <= 5, x[:2] <= 4 * n, a * x[2] <= 1]  # last row: 0 ≤ 1
    prob = cp.Problem(cp.Minimize(cp.sum_squares(x - np.array([2.0, -1.0, 0.5])) + 3 * cp.sum(n)), cons)
    prob.solve(solver=DAQP_BNB())
    assert prob.status == cp.OPTIMAL
    ref = cp.Problem(prob.objective, cons[:-1])
    ref.solve(solver=cp.SCIP)
    assert abs(prob.value - ref.value) <= 1e-6 * max(1.0, abs(ref.value))


def _slack_qp(sign):
    """min (x - 5)^2  s.t.  x + sign * s <= 1,  s >= 0 a free slack without cost."""
    return QPData(P=sp.csc_matrix(np.diag([2.0, 0.0])), q=np.array([-10.0, 0.0]), offset=25.0,
                  Aeq=sp.csr_matrix((0, 2)), beq=np.zeros(0), G=sp.csr_matrix(np.array([[1.0, sign]])),
                  h=np.ones(1), lb=np.array([-np.inf, 0.0]), ub=np.full(2, np.inf), bin_idx=np.zeros(0, int))


def test_presolve_plan_depends_on_the_coefficient_signs():
    """x - s <= 1 with a free slack s >= 0 relaxes the row (dropped, s filled in: x = 5, value 0);
    x + s <= 1 does not (x = 1, value 16). Same pattern, same infinite sides: only the sign of
    s's coefficient tells them apart, so a plan cached for one must not be used for the other
    (regression: the presolve key missed the signs and the second solve dropped its row)."""
    kept = Reducer()
    for sign, value, x0 in ((-1.0, 0.0, 5.0), (1.0, 16.0, 1.0), (-1.0, 0.0, 5.0)):
        qp = _slack_qp(sign)
        res = solve_miqp(qp, reducer=kept)
        fresh = solve_miqp(qp, reducer=Reducer())
        assert res.status == fresh.status == "optimal"
        assert qp.violation(res.x) < 1e-9, sign
        assert res.obj == pytest.approx(value, abs=1e-7) and res.x[0] == pytest.approx(x0, abs=1e-7)
        assert res.obj == pytest.approx(fresh.obj, abs=1e-12)
