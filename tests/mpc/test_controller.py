"""Closed-loop properties of HMPC-EACC and the baseline, without SUMO (point-mass loop)."""

import numpy as np
import pytest

from sumo_eacc.bus.fuel import evaluate_trace
from sumo_eacc.bus.model import load_bus_model
from sumo_eacc.mpc import solvers
from sumo_eacc.mpc.controller import make_controller
from sumo_eacc.mpc.observation import Observation

from closed_loop import FixedLight, run_closed_loop


def fuel_g(t, v, engine_on=None):
    return evaluate_trace(load_bus_model(), np.asarray(t), np.asarray(v), engine_on=engine_on).fuel_g


@pytest.fixture(scope="module")
def follow_run():
    c = make_controller("hmpc", horizon=8)
    return run_closed_loop(c, 120.0, lead_speed=lambda t: 10.0, bus_v0=10.0, lead_start_m=30).arrays()


def test_following_constant_lead_glides_and_stays_safe(follow_run):
    A = follow_run
    assert 0.05 < (~A["engine_on"].astype(bool)).mean() < 0.95  # pulse and glide: engine off part of the time
    safe_gap = 4.0 + 1.0 * A["v"]
    assert np.all(A["gap"] >= safe_gap - 0.05)
    assert np.all(A["fallback"] <= 1)


def test_following_burns_less_than_the_lead(follow_run):
    A = follow_run
    host = fuel_g(A["t"], A["v"], A["engine_on"].astype(bool))
    lead = fuel_g(A["t"], A["lead_v"])
    assert host < lead


def test_stops_at_red_light_close_to_the_line():
    light = FixedLight("TS1", 120.0, cycle_s=200.0, green_s=0.0, amber_s=0.0, offset_s=0.0)  # red throughout
    c = make_controller("hmpc", horizon=8)
    A = run_closed_loop(c, 40.0, bus_v0=10.0, lights=[light]).arrays()
    assert A["x"].max() <= 120.0 + 1e-6          # never past the stop line on red
    assert A["v"][-1] < 0.05                     # standing
    assert 120.0 - A["x"][-1] <= 1.0             # within 1 m of the line


def test_serves_bus_stop_inside_and_waits_the_dwell():
    c = make_controller("hmpc", horizon=8)
    A = run_closed_loop(c, 45.0, bus_v0=8.0, bus_stops=[("BS2", (80.0, 105.0))], dwell_s=10.0).arrays()
    assert "BS2" in list(A["dwell_served"])
    standing = A["v"] < 0.05
    assert standing.sum() * 0.2 >= 10.0 - 1e-6
    x_stand = A["x"][standing & (A["t"] > 2)]
    assert np.all((x_stand >= 80.0) & (x_stand <= 105.0))


def test_baseline_never_turns_the_engine_off():
    c = make_controller("baseline", horizon=8)
    A = run_closed_loop(c, 30.0, lead_speed=lambda t: 8.0 + 2.0 * np.sin(t / 5.0), bus_v0=9.0, lead_start_m=30).arrays()
    assert A["engine_on"].all()
    assert np.all(A["gap"] >= 4.0 + A["v"] - 0.05)


def test_dwell_holds_the_bus():
    c = make_controller("hmpc", horizon=8)
    obs = Observation(0.0, 0.0, 0.0, np.array([0.0, 100.0]), np.zeros(2), np.full(2, 13.9), dwell_remaining_s=5.0)
    cmd = c.step(obs)
    assert cmd.speed_mps == 0.0 and cmd.mode == "dwell"


@pytest.mark.parametrize("grade", [0.0, 0.03])
def test_standing_behind_a_stopped_lead_with_start_stop_switches_the_engine_off(grade):
    """start_stop "on": rolling/uphill resistance must not push a standing bus backwards (else it
    needs traction), so the engine may stop while it stands."""
    from sumo_eacc.mpc.observation import LeaderObs

    c = make_controller("hmpc", horizon=8, start_stop="on", restart_fuel_g=0.0)  # a free restart: off pays
    obs = Observation(0.0, 0.0, 0.0, np.array([0.0, 5000.0]), np.full(2, grade), np.full(2, 13.9),
                      leader=LeaderObs("lead", 4.2, 0.0, 0.0, np.zeros(12)))
    cmds = [c.step(obs) for _ in range(3)]
    assert not any(cmd.engine_on for cmd in cmds)
    assert all(cmd.speed_mps <= 1e-6 and cmd.fallback_level == 0 for cmd in cmds)


@pytest.mark.parametrize("grade", [0.0, 0.03])
def test_paper_literal_hmpc_never_plans_engine_off_standing(grade):
    """start_stop "off" (paper-literal, eq. 7b): resistance acts at v = 0, v >= 0 needs
    F_t > 0 and F_t <= F_t,max n forces n = 1: the HMPC idles while it stands, as the
    accounting counts it, and a bus-stop dwell idles too."""
    from sumo_eacc.mpc.observation import LeaderObs

    c = make_controller("hmpc", horizon=8)
    assert c.settings.start_stop == "off"
    obs = Observation(0.0, 0.0, 0.0, np.array([0.0, 5000.0]), np.full(2, grade), np.full(2, 13.9),
                      leader=LeaderObs("lead", 4.0, 0.0, 0.0, np.zeros(12)))  # at the safe gap: must stand
    for _ in range(5):
        cmd = c.step(obs)
        assert cmd.engine_on and cmd.fallback_level == 0
        plan = c.prev_plan
        standing = (plan.v_mps[:-1] < 1e-3) & (plan.v_mps[1:] < 1e-3)
        assert standing.sum() >= 4
        assert np.all(plan.engine_on[standing] == 1.0), "no engine-off standing anywhere in the plan"
        assert np.all(c.prev_plan.gap_m >= 4.0 + c.prev_plan.v_mps - 1e-6)  # creeps at most to the safe gap
    dwell = Observation(1.0, 0.0, 0.0, np.array([0.0, 100.0]), np.full(2, grade), np.full(2, 13.9),
                        dwell_remaining_s=5.0)
    assert c.step(dwell).engine_on


def test_acceleration_is_limited_to_the_bus_accel():
    c = make_controller("hmpc", horizon=8)
    A = run_closed_loop(c, 10.0, bus_v0=0.0, speed_limit_mps=13.9).arrays()
    assert A["a"].max() <= c.settings.max_accel_mps2 + 1e-6


def test_no_time_limit_by_default_real_time_budget_on_request():
    """Deterministic by default (no solver looks at the clock); real-time mode on request."""
    from sumo_eacc.mpc.controller import REALTIME_BUDGET_FRACTION, MPCController
    from sumo_eacc.mpc.settings import MPCSettings

    for solver in ("DAQP_BNB", "SCIP"):
        default = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver=solver))
        assert default.time_limit_ms() is None and default.settings.solver_mode == "deterministic"
    fast = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB", realtime=True))
    assert fast.time_limit_ms() == pytest.approx(REALTIME_BUDGET_FRACTION * 200.0)
    assert fast.time_limit_ms() < 200.0 and fast.settings.solver_mode == "realtime"
    set_ = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB", solver_time_limit_ms=50))
    assert set_.time_limit_ms() == 50 and set_.settings.solver_mode == "realtime"


def test_time_limited_step_returns_a_usable_plan_with_its_gap():
    """N = 25 with a 30 ms budget: the search stops, the plan is usable, and the proven gap
    (against the root relaxation) is reported; a second step keeps working."""
    from sumo_eacc.mpc import solvers
    from sumo_eacc.mpc.controller import MPCController
    from sumo_eacc.mpc.settings import MPCSettings

    from instances import observation

    c = MPCController(MPCSettings(formulation="hmpc", horizon=25, solver="DAQP_BNB", solver_time_limit_ms=30))
    for _ in range(2):
        cmd = c.step(observation("follow", seed=0))
        r = c.last_result
        assert r.usable and r.group in (solvers.OPTIMAL, solvers.LIMIT), r
        assert cmd.fallback_level == 0
        if r.group == solvers.LIMIT:
            gap = c.problem.problem.solver_stats.extra_stats["gap"]
            assert np.isfinite(gap) and gap >= 0


@pytest.mark.parametrize("kind", ["follow", "red", "green-wave", "bus-stop", "free"])
def test_baseline_default_equals_clarabel_on_the_paper_qcqp(kind):
    """The baseline's default (the engine-on "qp" form through DAQP_BNB's compiled path, P_max
    by tangent cuts) reaches the optimum of the paper's QCQP solved by CLARABEL."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from instances import observation

    fast = make_controller("baseline", horizon=15)
    ref = make_controller("baseline", horizon=15, solver="CLARABEL")
    assert fast.solver == "DAQP_BNB" and fast.problem.shape.power_form == "qp"
    for seed in range(2):
        obs = observation(kind, seed=seed)
        inst, *_ = fast.build_instance(obs)
        plan, res = fast.solve_instance(inst.copy(), None)
        # the reference at tight tolerances (at CLARABEL's defaults its plan of the "red"
        # instance broke a constraint by 0.0066 once the kinetic cost-to-go joined the objective)
        ref.problem.set(inst.copy())
        r_ref = solvers.solve(ref.problem, "CLARABEL", None, tol_feas=1e-10, tol_gap_abs=1e-10, tol_gap_rel=1e-10)
        assert res.usable and r_ref.usable, (res, r_ref)
        assert np.all(plan.engine_on == 1.0)
        assert abs(res.objective - r_ref.objective) <= 1e-6 * max(1.0, abs(r_ref.objective)), \
            (kind, seed, res.objective, r_ref.objective)


def test_power_limit_binds_through_cut_rounds_when_not_seeded():
    """Cuts of f_app ≤ P_max are seeded only near the limit; a plan that crosses it anyway gets
    the tangent at its point in the cut rounds: the result respects P_max (within the rounds'
    0.5 kW) and is not worse than the paper's QCQP optimum (the cuts are an outer approximation)."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent))
    from instances import observation

    from sumo_eacc.mpc.builder import CUTS_PER_STEP

    fast = make_controller("baseline", horizon=8)
    ref = make_controller("baseline", horizon=8, solver="CLARABEL")
    inst, *_ = fast.build_instance(observation("follow", seed=0))  # accelerates: power peaks
    plan, res = fast.solve_instance(inst.copy(), None)
    assert res.usable
    def power(i, p):  # f_app at the plan's points, written out independently of the builder
        v, f = p.v_mps[:-1], p.traction_kN
        return i.x00 + i.x10 * v + i.x01 * f + (i.alpha * v + i.beta * f) ** 2 + (i.gamma * f) ** 2

    peak = power(inst, plan).max()
    assert peak > 0
    tight = inst.copy()
    tight.p_max_kW = np.full_like(inst.p_max_kW, 0.8 * peak)  # the limit now binds
    g = {k: getattr(tight, k) for k in ("x00", "x10", "x01", "alpha", "beta", "gamma", "ft_max_kN", "p_max_kW")}
    fast._seed_cuts(tight, np.r_[plan.v_mps[:1], plan.v_mps[:-1]], g)
    assert tight.cut_c0.shape == (8, CUTS_PER_STEP)
    # far below the limit every slot is the null cut -n <= 0; near it, real tangents are seeded
    assert np.all(inst.cut_c0 == -1.0) and not inst.cut_cv.any() and not inst.cut_cf.any()
    assert (tight.cut_cf > 0).any()
    plan2, res2 = fast.solve_instance(tight.copy(), None)
    _, r_ref = ref.solve_instance(tight.copy(), None)
    assert res2.usable and r_ref.usable
    assert np.all(power(tight, plan2) <= tight.p_max_kW + 0.5 + 1e-6)
    assert res2.objective <= r_ref.objective + 1e-6 * max(1.0, abs(r_ref.objective))
    assert res2.objective >= res.objective - 1e-9  # a tighter limit never helps
