"""Issue 17: deterministic by default, real-time mode on request; every numerical option of the
fast path recorded (``SolverOptions``); a time-out without a plan is its own status; the
real-time reserve; importing or constructing the solver changes no process state.

No assertion here depends on how fast anything runs.
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc.errors import InputError
from sumo_eacc.mpc import miqp, solvers
from sumo_eacc.mpc.miqp import blas, bnb, native
from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.settings import MPCSettings
from sumo_eacc.mpc.solver_options import SolverOptions

from instances import observation


# ------------------------------------------------------------------------------ the options
@pytest.mark.parametrize("changes, message", [
    ({"perspective_theta": 1.5}, "perspective_theta must be a number in [0, 1]"),
    ({"perspective_theta": "1"}, "perspective_theta must be a number in [0, 1]"),
    ({"perspective_theta": True}, "perspective_theta must be a number in [0, 1]"),
    ({"soft_slacks": 0}, "soft_slacks must be true or false"),
    ({"blas_threads": 0}, "blas_threads must be an integer in [1, 256] or None"),
    ({"blas_threads": 2.0}, "blas_threads must be an integer in [1, 256] or None"),
])
def test_solver_options_are_validated_in_one_line(changes, message):
    with pytest.raises(InputError, match=message.replace("[", r"\[").replace("]", r"\]")) as exc:
        SolverOptions(**changes)
    assert "\n" not in str(exc.value)
    with pytest.raises(InputError):  # the same through the settings (a scenario's [controller] table)
        MPCSettings().replace(solver_options=changes)


def test_settings_carry_and_record_the_mode_and_the_options():
    s = MPCSettings()
    d = s.to_dict()
    assert d["realtime"] is False and d["solver_time_limit_ms"] is None and d["solver_mode"] == "deterministic"
    assert d["solver_options"] == {"perspective_theta": 1.0, "soft_slacks": True, "blas_threads": 1}
    t = s.replace(solver_options={"perspective_theta": 0, "soft_slacks": False}, realtime=True)
    assert t.solver_options == SolverOptions(perspective_theta=0.0, soft_slacks=False)
    assert t.to_dict()["solver_options"]["perspective_theta"] == 0.0 and t.solver_mode == "realtime"
    assert s.replace(solver_time_limit_ms=50.0).solver_mode == "realtime"
    with pytest.raises(InputError, match="unknown solver option"):
        s.replace(solver_options={"theta": 0})
    with pytest.raises(InputError, match="realtime must be true or false"):
        MPCSettings(realtime=1)
    with pytest.raises(InputError, match="solver_options must be a table"):
        MPCSettings(solver_options={"soft_slacks": False})


def test_the_old_environment_variables_change_nothing():
    """SUMO_EACC_PERSPECTIVE_THETA / SUMO_EACC_SOFT_SLACKS were read at import and changed the
    numerics without being recorded; they are gone (use ``SolverOptions``)."""
    import os
    import subprocess
    import sys

    code = ("from sumo_eacc.mpc import miqp; from sumo_eacc.mpc.settings import MPCSettings; "
            "print(miqp.PERSPECTIVE_THETA, miqp.SOFT_SLACKS, MPCSettings().solver_options)")
    env = dict(os.environ, SUMO_EACC_PERSPECTIVE_THETA="0", SUMO_EACC_SOFT_SLACKS="0")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
    assert out.split()[:2] == ["1.0", "True"] and "perspective_theta=1.0, soft_slacks=True" in out


def test_the_options_reach_the_solver_and_keep_it_exact(monkeypatch):
    calls = {"shift": 0, "soft": 0}
    shift, soft = native.perspective_shift, native.soft_form

    def counting_shift(*a, **kw):
        calls["shift"] += 1
        return shift(*a, **kw)

    def counting_soft(*a, **kw):
        calls["soft"] += 1
        return soft(*a, **kw)

    monkeypatch.setattr(native, "perspective_shift", counting_shift)
    monkeypatch.setattr(native, "soft_form", counting_soft)
    values = {}
    for theta, soft_rows in ((1.0, True), (0.0, False)):
        c = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB",
                                      solver_options=SolverOptions(perspective_theta=theta, soft_slacks=soft_rows)))
        calls.update(shift=0, soft=0)
        inst, *_ = c.build_instance(observation("follow", seed=3))
        c.prev_plan = None
        plan, res = c.solve_instance(inst)
        assert res.group == solvers.OPTIMAL and plan is not None
        values[theta] = res.objective
        assert (calls["shift"] > 0) == (theta > 0) and (calls["soft"] > 0) == soft_rows, (theta, calls)
    assert abs(values[1.0] - values[0.0]) <= 1e-6 * max(1.0, abs(values[0.0]))


def test_default_mode_gives_the_solver_no_clock(monkeypatch):
    """Without real-time mode DAQP never gets a time limit, so nothing depends on the clock."""
    seen = []
    real = native.daqp_soft

    def recording(form, sense_cols, settings):
        seen.append(dict(settings))
        return real(form, sense_cols, settings)

    monkeypatch.setattr(native, "daqp_soft", recording)
    for formulation in ("hmpc", "baseline"):
        c = MPCController(MPCSettings(formulation=formulation, horizon=8))
        assert c.time_limit_ms() is None
        for seed in range(3):
            c.step(observation("follow", seed=seed))
    assert seen and all("time_limit" not in st for st in seen)


# ------------------------------------------------------------------------------ OpenBLAS
def _threads():
    return [get() for get, _ in blas._openblas()]


def test_importing_and_constructing_leave_openblas_alone(monkeypatch):
    if not blas._openblas():
        pytest.skip("no OpenBLAS shipped with numpy/scipy here")
    before = _threads()
    miqp.limit_blas_threads(2)
    try:
        assert _threads() == [2] * len(before)
        solvers.installed("miqp")
        miqp.DAQP_BNB()
        c = MPCController(MPCSettings(formulation="hmpc", horizon=8))
        assert _threads() == [2] * len(before)
        inside = []
        real = bnb._solve_miqp

        def spying(*a, **kw):
            inside.append(_threads())
            return real(*a, **kw)

        monkeypatch.setattr(bnb, "_solve_miqp", spying)
        c.step(observation("follow", seed=0))
        assert inside and all(t == [1] * len(before) for t in inside)  # single-threaded inside the solve
        assert _threads() == [2] * len(before)                           # and restored after it
    finally:
        for (_, put), n in zip(blas._openblas(), before):
            put(n)


# ------------------------------------------------------------------------------ real-time mode
def test_the_reserve_is_for_nodes_only_with_binaries_and_capped():
    huge = {"daqp_setup": 2e-4, "cold_qp": 5.0, "node": 10.0}  # after one preempted slow solve
    limit = 0.17
    assert miqp.time_reserve(huge, 0, limit) == pytest.approx(2e-4)  # a QP: its setup only
    assert miqp.time_reserve(huge, 8, limit) == pytest.approx(miqp.RESERVE_MAX_FRACTION * limit)
    small = {"daqp_setup": 2e-4, "cold_qp": 1e-4, "node": 1e-5}
    assert miqp.time_reserve(small, 8, limit) == pytest.approx(2e-4 + 3.3e-4 + miqp.DAQP_CLOCK_NODES * 1e-5 + 1e-3)
    assert miqp.time_reserve({}, 8, limit) == pytest.approx(miqp.RESERVE_MAX_FRACTION * limit)
    assert miqp.time_reserve({}, 0, limit) == 0.0


def _fake_timeout(monkeypatch, times: int):
    """DAQP stops by its time limit (flag -7, no plan) on the next ``times`` B&B / QP calls."""
    real = native.daqp_soft
    left = [times]

    def fake(form, sense_cols, settings):
        if left[0] > 0:
            left[0] -= 1
            return None, np.nan, -7, {"nodes": 1, "solve_time": 10.0, "setup_time": 1e-4, "iterations": 5}
        return real(form, sense_cols, settings)

    monkeypatch.setattr(native, "daqp_soft", fake)


def test_baseline_time_out_is_its_own_status_leads_to_the_fallback_and_costs_no_node_reserve(monkeypatch):
    c = MPCController(MPCSettings(formulation="baseline", horizon=8, solver="DAQP_BNB", realtime=True))
    c.step(observation("follow", seed=0))      # a plan to fall back on
    _fake_timeout(monkeypatch, 1)
    cmd = c.step(observation("follow", seed=1))
    r = c.last_result
    assert r.group == solvers.LIMIT_NO_INCUMBENT and r.raw_status == solvers.USER_LIMIT_NO_INCUMBENT
    assert not r.usable and cmd.fallback_level >= 1
    assert cmd.status == f"fallback{cmd.fallback_level}:limit_no_incumbent"
    costs = c.problem.compiled().reducer.costs
    assert "node" not in costs  # the timed-out QP is not a node: the next step's budget is intact
    assert miqp.time_reserve(costs, 0, 0.17) <= 1e-3
    cmd = c.step(observation("follow", seed=2))
    assert c.last_result.group == solvers.OPTIMAL and cmd.fallback_level == 0


def test_hmpc_time_out_without_any_plan_is_its_own_status(monkeypatch):
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB", realtime=True))
    inst, *_ = c.build_instance(observation("follow", seed=0))
    _fake_timeout(monkeypatch, 1)
    monkeypatch.setattr(native, "fixed_solve", lambda *a, **kw: None)  # no warm start, no all-on plan
    c.problem.set(inst)
    r = solvers.solve(c.problem, "DAQP_BNB", 170.0)
    assert r.group == solvers.LIMIT_NO_INCUMBENT and not r.usable
    assert c.problem.problem.solver_stats.extra_stats["status"] == "limit_no_incumbent"
    assert solvers.group_of(solvers.USER_LIMIT_NO_INCUMBENT) in solvers.GROUPS


def test_same_steps_same_numbers_in_the_default_mode():
    """Two controllers on the same observations: identical commands (except the step time)."""
    runs = []
    for _ in range(2):
        c = MPCController(MPCSettings(formulation="hmpc", horizon=15))
        cmds = [c.step(observation(kind, seed=seed)) for seed in range(2)
                for kind in ("follow", "red", "green-wave", "bus-stop", "free")]
        runs.append([repr({k: v for k, v in vars(cmd).items() if k != "solve_ms"}) for cmd in cmds])  # NaN-safe
    assert runs[0] == runs[1]
