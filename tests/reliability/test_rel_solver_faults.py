"""Solver faults survived without SUMO: infeasible instances, crashing solvers, statuses that lie,
time limits. The real ``MPCController`` runs in the point-mass loop of tests/mpc/closed_loop.py;
every fault must end in a counted fallback (``Command.fallback_level``), never an exception,
and never at the expense of the safe gap."""

from __future__ import annotations

import cvxpy as cp
import numpy as np
import pytest

from closed_loop import run_closed_loop
from sumo_eacc.mpc import solvers
from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.observation import LeaderObs, Observation
from sumo_eacc.mpc.settings import MPCSettings

GAP_TOL_M = 0.05


@pytest.fixture(scope="module")
def hmpc():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8))


@pytest.fixture
def ctrl(hmpc):
    hmpc.reset()
    return hmpc


def _obs(t=0.0, v=10.0, leader=None, limit=16.0):
    return Observation(t, v, 0.0, np.array([0.0, 5000.0]), np.zeros(2), np.full(2, limit), leader=leader)


class Faults:
    """Wraps ``cvxpy.Problem.solve`` and the compiled fast path (``CompiledProblem.solve``, which
    does not go through it): make the main and/or the fallback problem fail on demand."""

    def __init__(self, ctrl, monkeypatch):
        self.ctrl = ctrl
        self.main = lambda k: None        # call index -> None (solve normally) or an exception / "garbage"
        self.fallback = lambda k: None
        self.calls = {"main": 0, "fallback": 0}
        from sumo_eacc.mpc.compiled import CompiledProblem

        def wrap(real, problem_of):
            def solve(obj, *a, **kw):
                return self._solve(real, obj, problem_of(obj), *a, **kw)
            return solve
        monkeypatch.setattr(CompiledProblem, "solve", wrap(CompiledProblem.solve, lambda comp: comp.problem))
        monkeypatch.setattr(cp.Problem, "solve", wrap(cp.Problem.solve, lambda prob: prob))

    def _solve(self, real, obj, prob, *a, **kw):
        ctrl = self.ctrl
        which = "main" if prob is ctrl.problem.problem else "fallback" if prob is ctrl.fallback_problem.problem else None
        if which is None:
            return real(obj, *a, **kw)
        k = self.calls[which]
        self.calls[which] += 1
        fault = (self.main if which == "main" else self.fallback)(k)
        if isinstance(fault, BaseException):
            raise fault
        out = real(obj, *a, **kw)
        if fault in ("garbage", "nan"):      # the status says optimal, the values are wrong
            for var in prob.variables():
                if var.name() in ("v", "F") and var.value is not None:
                    # save_value: how CVXPY stores a solver's answer (no validation, like a real solver)
                    var.save_value(np.full(var.shape, np.nan if fault == "nan" else 1e3))
        return out


def _safe(tr, settings, tol=GAP_TOL_M):
    A = tr.arrays()
    need = settings.d_min_m + settings.h_s_s * A["v"]
    return float(np.nanmin(A["gap"] - need))


def test_unkeepable_gap_is_relieved_and_braked_for(ctrl):
    """Leader 2 m ahead at standstill, bus at 10 m/s: d ≥ d_min + h_s·v cannot hold from the
    measured state. Since the gap relief (1b61433, issue 20) the MPC plans with the gap relaxed by
    what no plan can keep, and brakes at least as hard as the level-3 safe stop would."""
    cmd = ctrl.step(_obs(leader=LeaderObs("lead", 2.0, 0.0)))
    assert ctrl.last_result.usable and cmd.fallback_level == 0
    s = ctrl.settings
    assert cmd.speed_mps <= 10.0 - s.comfort_decel_mps2 * s.dt_s + 1e-9 and cmd.brake_N > 0


def test_forced_infeasible_instance_ends_in_the_safe_stop(ctrl, monkeypatch):
    """The same situation without the gap relief (the hard gap as before 1b61433): infeasible, and
    the controller ends in the counted level-3 safe stop."""
    monkeypatch.setattr(ctrl, "_gap_relief", lambda *a, **kw: None)
    cmd = ctrl.step(_obs(leader=LeaderObs("lead", 2.0, 0.0)))
    assert ctrl.last_result.group == solvers.INFEASIBLE and not ctrl.last_result.usable
    assert cmd.fallback_level == 3 and cmd.status == "fallback3:infeasible"
    s = ctrl.settings
    assert 10.0 - 1.5 * s.max_brake_decel_mps2 * s.dt_s - 1e-9 <= cmd.speed_mps < 10.0 - s.comfort_decel_mps2 * s.dt_s + 1e-9
    assert np.isfinite([cmd.speed_mps, cmd.accel_mps2, cmd.brake_N]).all()


def test_infeasible_main_with_a_plan_shifts_it_then_falls_to_the_qp(ctrl, monkeypatch):
    f = Faults(ctrl, monkeypatch)
    f.main = lambda k: None if k == 0 else ValueError("forced main failure")
    levels = []
    v = 10.0
    for i in range(12):   # free road, constant speed: the shifted plan stays consistent for a while
        cmd = ctrl.step(_obs(t=0.2 * i, v=v))
        levels.append(cmd.fallback_level)
        v = cmd.speed_mps
    assert levels[0] == 0
    assert 1 in levels and 2 in levels and 3 not in levels, levels
    assert levels.index(2) > levels.index(1)       # the plan is used up, then the engine-on QP


@pytest.mark.parametrize("exc", [ZeroDivisionError("solver bug"), MemoryError(), cp.error.SolverError("boom"),
                                 KeyError("x"), RuntimeError("numerical trouble")])
def test_crashing_solver_is_a_counted_fallback(ctrl, monkeypatch, exc):
    f = Faults(ctrl, monkeypatch)
    f.main = lambda k: exc
    cmd = ctrl.step(_obs(leader=LeaderObs("lead", 30.0, 10.0)))
    assert cmd.fallback_level == 2 and ctrl.last_result.group == solvers.ERROR
    assert type(exc).__name__ in ctrl.last_result.message
    f.fallback = lambda k: exc                      # the fallback solver crashes too
    cmd = ctrl.step(_obs(t=0.2, leader=LeaderObs("lead", 30.0, 10.0)))
    assert cmd.fallback_level in (1, 3)


@pytest.mark.parametrize("garbage", ["garbage", "nan"])
def test_optimal_status_with_wrong_values_is_not_trusted(ctrl, monkeypatch, garbage):
    f = Faults(ctrl, monkeypatch)
    f.main = lambda k: garbage
    cmd = ctrl.step(_obs(leader=LeaderObs("lead", 30.0, 10.0)))
    r = ctrl.last_result
    assert r.group in (solvers.OPTIMAL, solvers.LIMIT, solvers.INACCURATE) and not r.usable, r
    assert cmd.fallback_level == 2 and np.isfinite(cmd.speed_mps) and 0.0 <= cmd.speed_mps < 12.0
    if garbage == "nan":   # NaN values must not pass as "no violation" (max(0, nan) == 0)
        assert ctrl.problem.max_violation() == float("inf")


def _lead(t):
    return 8.0 + 3.0 * np.sin(t / 6.0) if t < 30 else max(0.0, 11.0 - 2.0 * (t - 30))


def test_closed_loop_with_a_flaky_solver_stays_safe(ctrl, monkeypatch):
    """Every 4th main solve crashes, and for 3 s every solver does: fallbacks of all levels, no crash."""
    f = Faults(ctrl, monkeypatch)
    f.main = lambda k: RuntimeError("flaky") if k % 4 == 3 or 60 <= k < 75 else None
    f.fallback = lambda k: ZeroDivisionError("fallback down") if 60 <= f.calls["main"] < 76 else None
    tr = run_closed_loop(ctrl, 45.0, lead_speed=_lead, lead_start_m=25.0, bus_v0=8.0)
    levels = np.asarray(tr.fallback)
    assert (levels == 1).sum() + (levels == 2).sum() >= 10 and (levels == 3).sum() >= 1, np.bincount(levels)
    assert _safe(tr, ctrl.settings) >= -GAP_TOL_M
    assert np.all(np.asarray(tr.v) >= 0) and np.all(np.asarray(tr.v) <= 16.0 + 0.1)


def test_tiny_time_limit_in_the_loop(monkeypatch):
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver_time_limit_ms=0.1))
    tr = run_closed_loop(c, 30.0, lead_speed=_lead, lead_start_m=25.0, bus_v0=8.0)
    assert _safe(tr, c.settings) >= -GAP_TOL_M
    statuses = {c.last_result.group}
    assert statuses <= set(solvers.GROUPS)
