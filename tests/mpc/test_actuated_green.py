"""An actuated light that is green now, seen from its stop line (Berlin GS_cluster_1673527224,
issue 20 liveness): SUMO extends the green phase step by step, so the SPaT reader's guaranteed
green always ends at the next possible switch, 0-2 s ahead -- under the green wave's 2 s margin.
The HMPC found no green-wave speed and planned a stop at the green line: a bus stood 0.3 m
before it for 40 s (stalled_s). By the amber rule (``spat.must_stop_for``: it can cross before
the green's latest end) it must go, and stop only when the amber comes."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.observation import LeaderObs, Observation
from sumo_eacc.mpc.settings import MPCSettings
from sumo_eacc.spat import LightAhead, SignalWindow

DT = 0.2


def _obs(t, v, d_line, next_in, latest):
    light = LightAhead("GS", d_line, (SignalWindow(0.0, next_in, "G"), SignalWindow(next_in, next_in + 300.0, "R")),
                       exact=False, green_latest_end_s=latest)
    return Observation(time_s=t, speed_mps=v, accel_mps2=0.0, profile_distance_m=np.array([0.0, 5000.0]),
                       profile_grade_rad=np.zeros(2), profile_speed_limit_mps=np.full(2, 13.89), lights=(light,),
                       leader=None, bus_stop=None)


@pytest.mark.parametrize("horizon", [8])
def test_the_bus_crosses_an_extended_actuated_green_from_its_line(horizon):
    c = MPCController(MPCSettings(formulation="hmpc", horizon=horizon))
    v, x = 0.0, 0.0
    for k in range(25):                                   # 5 s
        next_in = 2.0 - (0.2 * k) % 2.0                   # SUMO's next switch, extended every 2 s
        cmd = c.step(_obs(0.2 * k, v, 0.3 - x, next_in, latest=39.0))
        x += DT / 2 * (v + cmd.speed_mps)
        v = cmd.speed_mps
        if x > 0.3:
            break
    assert x > 0.3, f"the bus stood at the green line ({x:.2f} m in 5 s; last mode {cmd.mode})"


def test_an_actuated_green_that_cannot_last_is_still_stopped_for():
    """The same light whose green cannot last until the bus arrives (latest end 1.5 s, 60 m at
    8 m/s): the stop is planned as before."""
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8))
    cmd = c.step(_obs(0.0, 8.0, 60.0, 1.5, latest=1.5))
    assert cmd.mode.startswith("stop-red") or cmd.mode == "plan-stop", cmd.mode


def _amber_obs(v, d_line, amber_left_s=3.0, actuated=False, latest=float("nan"), first="Y"):
    wins = (SignalWindow(0.0, amber_left_s, first), SignalWindow(amber_left_s, 300.0, "R"))
    light = LightAhead("TL", d_line, wins, exact=not actuated, green_latest_end_s=latest)
    return Observation(time_s=0.0, speed_mps=v, accel_mps2=0.0, profile_distance_m=np.array([0.0, 5000.0]),
                       profile_grade_rad=np.zeros(2), profile_speed_limit_mps=np.full(2, 13.89), lights=(light,),
                       leader=None, bus_stop=None)


@pytest.mark.parametrize("formulation", ["hmpc", "baseline"])
def test_amber_the_bus_cannot_stop_for_by_the_amber_rule_is_passed(formulation):
    """Amber 31.6 m ahead at 13.33 m/s (Berlin bus_100:1.0, t = 580.2 s): a stop needs 2.8 m/s²,
    within the brake limit (3 m/s²) but beyond the amber rule's 2 m/s² (spat.COMFORT_DECEL_MPS2,
    the red-light monitor's rule): the bus is in the dilemma zone and drives on. It planned a
    stop by the brake limit, which no plan could keep (the terminal "can still stop" rows are at
    the comfortable 1.5 m/s²): 16 level-3 safe-stop steps braking at 4.5 m/s²."""
    c = MPCController(MPCSettings(formulation=formulation, horizon=8))
    cmd = c.step(_amber_obs(13.33, 31.6))
    assert cmd.fallback_level == 0 and not cmd.mode.startswith("stop-red"), (cmd.mode, cmd.status)
    assert cmd.speed_mps > 13.33 - 1.5 * DT
    # 60 m ahead it can stop by the amber rule (44 m at 2 m/s²): it stops, without a fallback
    c = MPCController(MPCSettings(formulation=formulation, horizon=8))
    cmd = c.step(_amber_obs(13.33, 70.0))
    assert cmd.mode.startswith("stop-red") and cmd.fallback_level == 0, (cmd.mode, cmd.status)


def test_actuated_green_whose_next_decision_is_now_is_not_a_red_stop():
    """An actuated green whose next decision is now reads "Y" from now (green or amber: the SPaT
    reader's windows); 26.8 m ahead at 12.9 m/s (Berlin bus_147:0.0, t = 825 s) the bus cannot
    stop by the amber rule and the latest green lasts: it drives on, no stop target, no
    fallback. Read "R" it was a red the bus could not stop for: a level-3 safe stop that ended
    with the bus standing inside the junction before the line."""
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8))
    cmd = c.step(_amber_obs(12.93, 26.8, amber_left_s=3.0, actuated=True, latest=20.0))
    assert cmd.fallback_level == 0 and not cmd.mode.startswith("stop-red"), (cmd.mode, cmd.status)


@pytest.mark.parametrize("formulation", ["baseline", "hmpc"])
def test_the_amber_decision_is_kept_once_made(formulation):
    """Amber 48.9 m ahead at 13.43 m/s, 3 s of it left (Berlin baseline bus_200:1.0, t = 381.4 s):
    the bus can stop by the amber rule (45.1 m at 2 m/s²) and decides to. Braking comfortably, it
    saw ``could_stop`` at 2 m/s² turn false 29 m before the line, drove on, met the red 16 m
    before the line at 11 m/s and stopped with a level-3 safe stop. The decision is made once:
    it keeps braking, never accelerates again, and stands before the line."""
    c = MPCController(MPCSettings(formulation=formulation, horizon=8, prediction="ftmpc"))
    wins = (SignalWindow(0.0, 3.0, "Y"), SignalWindow(3.0, 60.0, "R"), SignalWindow(60.0, 300.0, "G"))
    v, x, t, speeds = 13.43, 0.0, 0.0, []
    x_lead, v_lead = 72.65, 10.18          # the car ahead drives on through the amber
    while t < 12.0:
        light = LightAhead("TL", 48.9 - x, tuple(SignalWindow(max(0.0, w.start_s - t), w.end_s - t, w.state)
                                               for w in wins if w.end_s > t))
        lead = LeaderObs("car", x_lead - x, v_lead) if x_lead - x < 100.0 else None
        obs = Observation(time_s=t, speed_mps=v, accel_mps2=0.0, profile_distance_m=np.array([0.0, 5000.0]),
                          profile_grade_rad=np.zeros(2), profile_speed_limit_mps=np.full(2, 13.89), lights=(light,),
                          leader=lead, bus_stop=None)
        cmd = c.step(obs)
        assert "stop-red" in cmd.mode and cmd.fallback_level == 0, (t, cmd.mode, cmd.status)
        x += DT / 2 * (v + cmd.speed_mps)
        x_lead += DT * v_lead
        speeds.append(cmd.speed_mps)
        v, t = cmd.speed_mps, t + DT
    assert x <= 48.9 and v < 0.1, f"front {x:.2f} m (line at 48.9 m), speed {v:.2f} m/s"
    assert all(b <= a + 1e-6 for a, b in zip(speeds, speeds[1:])), "accelerated again after deciding to stop"


def test_amber_no_braking_can_stop_for_is_driven_through():
    """Amber 8.6 m ahead at 8.22 m/s with 0.6 s of it left (Berlin bus_300:1.0, t = 701 s): the bus
    is not over the line before red, but no braking stops it before the line either (12.1 m at the
    brake limit): it drives on. It planned a stop at the line, a level-3 safe stop braked it for
    11 steps to a halt on the line, and it crawled over it in the red."""
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8))
    cmd = c.step(_amber_obs(8.22, 8.6, amber_left_s=0.6))
    assert cmd.fallback_level == 0 and not cmd.mode.startswith("stop-red"), (cmd.mode, cmd.status)
