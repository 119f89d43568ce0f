"""Driving styles (``--drive``, ``mpc.settings.DRIVE_STYLES``): the kickdown gear prediction,
the green-wave margin and the merging of a style into the scenario's [controller] block."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc import spat
from sumo_eacc.errors import InputError
from sumo_eacc.mpc.controller import make_controller
from sumo_eacc.mpc.observation import Observation
from sumo_eacc.mpc.settings import DRIVE_STYLES, MPCSettings, with_drive_style
from sumo_eacc.mpc.targets import stop_target

from closed_loop import run_closed_loop


def _launch(**kw):
    c = make_controller("hmpc", horizon=8, **kw)
    A = run_closed_loop(c, 25.0, bus_v0=0.0, speed_limit_mps=13.9).arrays()
    return c, A


def test_kickdown_launches_faster_above_the_last_upshift_and_within_the_accel_limit():
    """The light-load rule plans 4th gear from 6.4 m/s on (10.8 kN: ~0.66 m/s²); kickdown
    plans the gear that has the traction, up to the bus's 1 m/s². Both stay within it."""
    c0, A0 = _launch()
    c1, A1 = _launch(gear_prediction="kickdown")
    for c, A in ((c0, A0), (c1, A1)):
        assert A["a"].max() <= c.settings.max_accel_mps2 + 1e-6
    band = lambda A: (A["v"] > 7.0) & (A["v"] < 9.0)  # noqa: E731
    assert A0["a"][band(A0)].max() < 0.75
    assert A1["a"][band(A1)].max() > 0.9
    t10 = lambda A: A["t"][np.argmax(A["v"] >= 10.0)]  # noqa: E731
    assert A1["v"].max() >= 10.0 and t10(A1) < t10(A0) - 1.0


def test_light_load_prediction_is_the_rule_and_its_fit_limit():
    c = make_controller("hmpc", horizon=8)
    obs = Observation(0.0, 8.0, 0.0, np.array([0.0, 2000.0]), np.zeros(2), np.full(2, 13.9))
    inst = c.build_instance(obs)[0]
    rule = c.model.gears_for_speeds(np.full(8, 8.0))
    assert np.array_equal(inst.gear_index, rule)
    assert np.allclose(inst.ft_max_kN, [c.model.gears[int(g)].ft_max_N / 1000.0 for g in rule])


def _light(distance_m, green_left_s):
    return spat.LightAhead("L", distance_m, (spat.SignalWindow(0.0, green_left_s, "G"),
                                              spat.SignalWindow(green_left_s, green_left_s + 3.0, "Y"),
                                              spat.SignalWindow(green_left_s + 3.0, 1e9, "R")))


@pytest.mark.parametrize("margin_s, feasible", [(2.0, False), (0.5, True)])
def test_green_wave_margin_setting(margin_s, feasible):
    """At 13.9 m/s a line 139 m ahead is reached in 10 s; a green that ends in 11 s keeps a
    1 s margin: enough for a 0.5 s margin, not for the default 2 s."""
    s = MPCSettings(formulation="hmpc", green_wave_margin_s=margin_s)
    obs = Observation(0.0, 13.9, 0.0, np.array([0.0, 2000.0]), np.zeros(2), np.full(2, 13.9),
                      lights=(_light(139.0, 11.0),))
    _, v_ref, tag, _ = stop_target(s, True, obs, 13.9)
    assert (tag == "green-wave") is feasible
    if not feasible:
        assert tag in ("plan-stop", "stop-red")


def test_drive_styles_merge_into_the_scenario_settings():
    assert with_drive_style({"dwell_s": 5}, None) == {"dwell_s": 5}
    assert with_drive_style({"dwell_s": 5}, "eco") == {"dwell_s": 5}
    out = with_drive_style({"dwell_s": 5, "weights": {"gap_m2": 2.0}}, "punctual")
    assert out["weights"] == {"gap_m2": 2.0, "speed_ref_mps2": 30.0}
    assert out["gear_prediction"] == "kickdown" and out["green_wave_margin_s"] == 0.5
    s = MPCSettings().replace(**out)
    assert s.weights.gap_m2 == 2.0 and s.weights.speed_ref_mps2 == 30.0 and s.comfort_decel_mps2 == 2.5
    assert set(DRIVE_STYLES) == {"eco", "punctual"}
    with pytest.raises(InputError, match="--drive must be"):
        with_drive_style({}, "fast")
    assert with_drive_style({}, " Punctual ") == with_drive_style({}, "punctual")   # as controller names


@pytest.mark.parametrize("kw, msg", [({"gear_prediction": "auto"}, "gear_prediction"),
                                     ({"green_wave_margin_s": -1.0}, "green_wave_margin_s"),
                                     ({"green_wave_margin_s": 11.0}, "green_wave_margin_s")])
def test_bad_settings_are_input_errors(kw, msg):
    with pytest.raises(InputError, match=msg):
        MPCSettings(**kw)


@pytest.mark.parametrize("comfort, kept", [(1.5, False), (2.5, True)])
def test_an_amber_stop_is_kept_when_planned_stops_brake_as_hard_as_the_amber_rule(comfort, kept):
    """25 m before an amber at 8 m/s (1.28 m/s² stops it): with planned stops at 1.5 m/s² the
    stop cannot get tighter than the amber rule's 2 m/s², so the decision is re-made each step;
    with stops at 2.5 m/s² the MPC may brake late enough to turn the rule false on the way, so
    the decision is kept (``targets._tight``), as the supervisor and the red-light monitor keep it."""
    s = MPCSettings(formulation="hmpc", comfort_decel_mps2=comfort)
    amber = spat.LightAhead("L", 25.0, (spat.SignalWindow(0.0, 3.0, "Y"), spat.SignalWindow(3.0, 1e9, "R")))
    obs = Observation(0.0, 8.0, 0.0, np.array([0.0, 2000.0]), np.zeros(2), np.full(2, 13.9), lights=(amber,))
    target, _, tag, decided = stop_target(s, True, obs, 13.9)
    assert target is not None and target.kind == "red" and tag == "stop-red"
    assert (decided == "L") is kept
