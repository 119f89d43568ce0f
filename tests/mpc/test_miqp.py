"""DAQP_BNB (issue #6): exact MIQP branch & bound through CVXPY, checked against SCIP.

The end-to-end solver (``miqp.cvxpy_solver``, ``miqp.bnb``, ``compiled``); the steps have their
own files: test_miqp_reduce.py, test_miqp_perspective.py, test_miqp_softform.py.
Never trust a status: every returned plan is checked against the constraints here.
"""

import gc
import warnings

import cvxpy as cp
import numpy as np
import pytest

from sumo_eacc.mpc import solvers
from sumo_eacc.mpc.compiled import CompiledProblem
from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.miqp import DAQP_BNB, Reducer, solve_miqp
from sumo_eacc.mpc.miqp.subqp import fixed_solve
from sumo_eacc.mpc.settings import MPCSettings

from instances import observation
from synthetic_miqp import EaccFamily, Scenario, closed_loop_instances

SCIP_OPTS = {"scip_params": {"limits/gap": 1e-9, "display/verblevel": 0}}
KINDS = ("follow", "red", "green-wave", "bus-stop", "free")


def scip_value(problem):
    """SCIP's optimum. Note: SCIP accepts binaries within 1e-6 of 0/1, which with the big
    coefficients of the power cuts can give values slightly *below* the exact optimum with
    constraint violations ~1e-3 (seen on closed-loop instances); these instances agree."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        problem.solve(solver=cp.SCIP, **SCIP_OPTS)
    assert problem.status == cp.OPTIMAL
    return problem.value


def rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


@pytest.fixture(scope="module")
def family():
    """Synthetic structure-alike family (N=6) with closed-loop parameter sets."""
    fam = EaccFamily(6)
    sets = []
    for seed in range(3):
        gen = closed_loop_instances(fam, Scenario(seed), None, 12)
        kw, warm = next(gen)
        try:
            while True:
                sets.append((kw, warm))
                fam.problem.solve(solver=DAQP_BNB())
                kw, warm = gen.send(fam.values() if fam.problem.status == cp.OPTIMAL else None)
        except StopIteration:
            pass
    return fam, sets[::3]


@pytest.fixture(scope="module")
def hmpc8():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB"))


VARIANTS = [dict(bnb="python"), dict(bnb="native"), dict(bnb="python", relaxation=True)]


@pytest.mark.parametrize("opts", VARIANTS, ids=["python", "native", "perspective"])
def test_equals_scip_on_synthetic_closed_loop_instances(family, opts):
    fam, sets = family
    for kw, warm in sets:
        fam.set(**kw)
        ref = scip_value(fam.problem)
        fam.problem.solve(solver=DAQP_BNB(), **opts)
        assert fam.problem.status == cp.OPTIMAL
        x = fam.values()
        assert fam.violation(x) < 1e-5
        assert rel(fam.true_cost(x), fam.problem.value) < 1e-9  # reported value = plan's cost
        assert rel(fam.problem.value, ref) < 1e-6, (kw, fam.problem.value, ref)


@pytest.mark.parametrize("kind", KINDS)
def test_equals_scip_on_builder_instances(hmpc8, kind):
    """The builder's exact MIQP (power_form='qp'): same optimum as SCIP, feasible plan."""
    prob = hmpc8.problem
    for seed in range(2):
        inst, *_ = hmpc8.build_instance(observation(kind, seed=seed))
        prob.set(inst)
        ref = scip_value(prob.problem)
        scip_violation = prob.max_violation()
        for opts in VARIANTS:
            prob.problem.solve(solver=DAQP_BNB(), **opts)
            assert prob.problem.status == cp.OPTIMAL
            assert prob.max_violation() < 1e-5
            if scip_violation < 1e-6:  # SCIP's plan is feasible: a valid reference optimum
                assert rel(prob.problem.value, ref) < 1e-6, (kind, seed, opts, prob.problem.value, ref)
            else:  # SCIP's plan violates the cut rows (see scip_value): it may sit slightly below
                assert -1e-9 <= prob.problem.value - ref and rel(prob.problem.value, ref) < 1e-3, \
                    (kind, seed, opts, prob.problem.value, ref, scip_violation)
            st = prob.problem.solver_stats.extra_stats
            assert st["nodes"] >= 1 and st["gap"] <= 1e-6


def test_warm_start_does_not_change_the_optimum(hmpc8):
    prob = hmpc8.problem
    inst, *_ = hmpc8.build_instance(observation("follow", seed=1))
    prob.set(inst)
    prob.problem.solve(solver=DAQP_BNB())
    best = prob.problem.value
    n_opt = np.round(prob.n.value)
    rng = np.random.default_rng(0)
    starts = [n_opt, np.r_[n_opt[1:], n_opt[-1]], np.zeros(8), np.ones(8)] + \
        [rng.integers(0, 2, 8) for _ in range(3)]
    for start in starts:
        for opts in VARIANTS:
            prob.problem.solve(solver=DAQP_BNB(), binary_start=start, **opts)
            assert prob.problem.status == cp.OPTIMAL
            assert rel(prob.problem.value, best) < 1e-6
    # the warm start is used as first incumbent when it is feasible
    prob.problem.solve(solver=DAQP_BNB(), binary_start=n_opt)
    assert prob.problem.solver_stats.extra_stats["incumbent_source"] == "warm_start"


def test_infeasible_instance_is_reported_not_raised(hmpc8):
    prob = hmpc8.problem
    inst, *_ = hmpc8.build_instance(observation("follow", seed=1))
    inst.d0_m = 0.5  # far inside the hard safe gap, lead standing: infeasible
    inst.vp_mps = np.zeros_like(inst.vp_mps)
    prob.set(inst)
    for opts in VARIANTS:
        prob.problem.solve(solver=DAQP_BNB(), **opts)
        assert prob.problem.status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE)
    r = solvers.solve(prob, "DAQP_BNB")
    assert not r.usable and r.group == solvers.INFEASIBLE


def test_time_limit_returns_a_feasible_incumbent_with_a_gap():
    c = MPCController(MPCSettings(formulation="hmpc", horizon=25, solver="DAQP_BNB"))
    inst, *_ = c.build_instance(observation("follow", seed=0))
    c.problem.set(inst)
    c.problem.problem.solve(solver=DAQP_BNB())  # compile; full solve for reference
    full = c.problem.problem.value
    nodes_full = c.problem.problem.solver_stats.extra_stats["nodes"]
    limit = 0.004
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # CVXPY warns on user_limit ("may be inaccurate")
        c.problem.problem.solve(solver=DAQP_BNB(), time_limit=limit, binary_start=np.ones(25))
    st = c.problem.problem.solver_stats.extra_stats
    assert c.problem.problem.status in (cp.USER_LIMIT, cp.OPTIMAL)
    assert c.problem.max_violation() < 1e-5
    assert c.problem.problem.value >= full - 1e-6 * abs(full)
    if c.problem.problem.status == cp.USER_LIMIT:
        assert st["nodes"] < nodes_full
        assert np.isfinite(st["gap"]) and st["gap"] >= 0.0  # proven against the root relaxation
        assert c.problem.problem.value - st["bound"] >= -1e-6
    # how closely the limit is kept is a benchmark (tools/bench_timing.py), not a unit test


def test_time_limited_step_is_never_worse_than_engine_on():
    """A stale warm start (engine off throughout) and no time to search: the returned plan is
    at least as good as the all-on sequence's exact value."""
    c = MPCController(MPCSettings(formulation="hmpc", horizon=25, solver="DAQP_BNB"))
    inst, *_ = c.build_instance(observation("follow", seed=0))
    c.problem.set(inst)
    qp, _ = c.problem.compiled().qp_data()
    nb = qp.bin_idx.size
    on = solve_miqp(qp, binary_start=np.ones(nb), reducer=Reducer(), node_limit=None, method="native",
                    time_limit=None)
    red = Reducer().reduce(qp, relax=False)
    z_on = fixed_solve(red, np.ones(nb))
    all_on_value = qp.objective(red.to_x(z_on))
    res = solve_miqp(qp, binary_start=np.zeros(nb), reducer=Reducer(), method="native", time_limit=1e-5)
    assert res.status in ("user_limit", "optimal") and res.x is not None
    assert res.obj <= all_on_value + 1e-6 * abs(all_on_value)
    assert res.obj >= on.obj - 1e-6 * abs(on.obj)
    if res.status == "user_limit":
        assert res.incumbent_source in ("all_on", "bnb")


def test_compiled_problem_equals_prob_solve(family):
    fam, sets = family
    comp = CompiledProblem(fam.problem)
    for kw, warm in sets[:4]:
        fam.set(**kw)
        fam.problem.solve(solver=DAQP_BNB())
        v1, x1, st1 = fam.problem.value, fam.values(), fam.problem.status
        comp.solve(binary_start=warm)
        assert comp.status == st1
        assert rel(comp.value, v1) < 1e-9
        x2 = fam.values()
        for k in x1:
            assert np.allclose(x1[k], x2[k], atol=1e-6), k
    # warm start as {variable: values}
    comp.solve(binary_start={fam.x["n"]: np.ones(6)})
    assert comp.status == cp.OPTIMAL


def test_solver_instances_share_the_compiled_chain(hmpc8):
    """A fresh DAQP_BNB() per solve (as mpc.solvers does) must not recompile."""
    prob = hmpc8.problem
    inst, *_ = hmpc8.build_instance(observation("free", seed=0))
    prob.set(inst)
    prob.problem.solve(solver=DAQP_BNB())
    key = id(prob.problem._cache.param_prog)
    prob.problem.solve(solver=DAQP_BNB())
    assert id(prob.problem._cache.param_prog) == key
    assert DAQP_BNB() == DAQP_BNB() and hash(DAQP_BNB()) == hash(DAQP_BNB())


def test_compiled_parameter_map_equals_cvxpys(hmpc8):
    """The compiled path's own tensor products give exactly CVXPY's standard-form data."""
    import scipy.sparse as sp

    comp = hmpc8.problem.compiled()
    assert comp is not None and comp._slices is not None
    for kind in KINDS:
        inst, *_ = hmpc8.build_instance(observation(kind, seed=4))
        hmpc8.problem.set(inst)
        qp, offset = comp.qp_data()
        P, q, d, AF, bg = comp.param_prog.apply_parameters(quad_obj=True)
        AF = sp.csr_matrix(AF)
        ne = comp.n_eq
        assert abs(qp.P - sp.csc_matrix(P)).max() < 1e-12
        assert np.allclose(qp.q, q, atol=1e-12) and abs(offset - d) < 1e-12
        assert abs(qp.Aeq - AF[:ne]).max() < 1e-12 and np.allclose(qp.beq, -bg[:ne], atol=1e-12)
        assert abs(qp.G + AF[ne:]).max() < 1e-12 and np.allclose(qp.h, bg[ne:], atol=1e-12)
        lb = comp.param_prog.lower_bounds
        if lb is not None:
            fin = np.isfinite(lb)
            assert np.allclose(qp.lb[fin], lb[fin]) and np.all(~np.isfinite(qp.lb[~fin]))


def test_compiled_path_checks_its_answer_against_the_standard_form(hmpc8):
    """solvers.solve on DAQP_BNB takes the compiled path; its violation is that of the returned x
    in CVXPY's data, and agrees with the CVXPY-level check of the unpacked variables."""
    inst, *_ = hmpc8.build_instance(observation("red", seed=2))
    hmpc8.problem.set(inst)
    r = solvers.solve(hmpc8.problem, "DAQP_BNB")
    assert r.usable and r.group == solvers.OPTIMAL
    comp = hmpc8.problem.compiled()
    assert r.violation == comp.violation < 1e-6
    assert hmpc8.problem.max_violation() < 1e-5
    assert hmpc8.problem.problem.value == pytest.approx(r.objective)
    ref = scip_value(hmpc8.problem.problem)
    assert rel(r.objective, ref) < 1e-5


def test_a_problems_reducer_goes_with_the_problem():
    """The solver keeps one Reducer (caches, cost estimates, step-to-step memory) per compiled
    problem, keyed by the problem's own data object, not by its id(): when the problem is
    gone its entry is gone (a later problem at the same address cannot inherit it)."""
    solver = DAQP_BNB()
    x = cp.Variable(2)
    n = cp.Variable(1, boolean=True)
    a = cp.Parameter(value=1.0)
    for k in range(3):
        prob = cp.Problem(cp.Minimize(cp.sum_squares(x - a) + n), [x <= 3 * n, x >= -1])
        prob.solve(solver=solver)
        assert prob.status == cp.OPTIMAL
        assert len(solver._reducers) == 1
        del prob
        gc.collect()
        assert len(solver._reducers) == 0, k


def test_the_reducer_cache_is_bounded(monkeypatch):
    """Past REDUCER_CACHE_SIZE live problems the oldest entry is dropped (rebuilt on its next
    solve, with the same optimum)."""
    from sumo_eacc.mpc.miqp import cvxpy_solver

    monkeypatch.setattr(cvxpy_solver, "REDUCER_CACHE_SIZE", 2)
    solver = DAQP_BNB()
    x = cp.Variable(2)
    n = cp.Variable(1, boolean=True)
    probs = [cp.Problem(cp.Minimize(cp.sum_squares(x - k) + n), [x <= 3 * n, x >= -1]) for k in range(3)]
    values = []
    for prob in probs:
        prob.solve(solver=solver)
        values.append(prob.value)
        assert len(solver._reducers) <= 2
    probs[0].solve(solver=solver)
    assert probs[0].value == pytest.approx(values[0], abs=1e-9) and len(solver._reducers) == 2
