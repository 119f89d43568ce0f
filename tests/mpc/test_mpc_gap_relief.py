"""A leader already closer than the safe gap (issue 20 item 3): a car cutting in or merging in front
inside a junction at ~3 m, a bus inserted close behind a car. No plan keeps the hard safe gap
d_k >= d_min + h_s v_k from the first step then; the problem was infeasible and the bus got the
level-3 safe stop (up to -4 m/s² here). The gap is relaxed by what a bus braking comfortably
would still lack at each step (``MPCController._gap_relief``), so the MPC recovers the gap with
its own plan; where the gap holds nothing changes."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc.bus import model as model_mod
from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.observation import LeaderObs, Observation
from sumo_eacc.mpc.settings import MPCSettings

DT = 0.2


@pytest.fixture(scope="module")
def bus_model():
    return model_mod.load_bus_model()


def follow(c, v0, gap0, v_lead, steps=50, lead_decel=0.0):
    """Closed loop behind a leader at constant speed (or braking at ``lead_decel`` to a stop);
    (fallback levels, accelerations, gaps, speeds)."""
    v, gap = v0, gap0
    levels, acc, gaps, speeds = [], [], [], []
    for k in range(steps):
        obs = Observation(time_s=k * DT, speed_mps=v, accel_mps2=0.0, profile_distance_m=np.array([0.0, 5000.0]),
                          profile_grade_rad=np.zeros(2), profile_speed_limit_mps=np.full(2, 13.89), lights=(),
                          leader=LeaderObs("car", gap, v_lead, -lead_decel if v_lead > 0 else 0.0), bus_stop=None)
        cmd = c.step(obs)
        levels.append(cmd.fallback_level)
        acc.append((cmd.speed_mps - v) / DT)
        v_next = max(0.0, v_lead - lead_decel * DT)
        gap += DT * (0.5 * (v_lead + v_next) - 0.5 * (v + cmd.speed_mps))
        v_lead = v_next
        v = cmd.speed_mps
        gaps.append(gap)
        speeds.append(v)
    return np.array(levels), np.array(acc), np.array(gaps), np.array(speeds)


# (bus speed, gap, leader speed): a car cutting in at 3 m at the bus's speed, a bus merging in
# front of one waiting at a line (2.6 m), a slower car cutting in at 6 m, one at 3.5 m
CASES = [(8.0, 3.0, 8.0), (0.0, 2.6, 4.4), (10.0, 6.0, 6.0), (5.0, 3.5, 5.0)]


@pytest.mark.parametrize("formulation,v0,gap0,v_lead", [("hmpc", *c) for c in CASES] + [("baseline", *CASES[2])])
def test_a_leader_inside_the_safe_gap_is_recovered_from_without_a_fallback(bus_model, formulation, v0, gap0, v_lead):
    s = MPCSettings(formulation=formulation, horizon=8)
    c = MPCController(s, bus_model)
    levels, acc, gaps, speeds = follow(c, v0, gap0, v_lead)
    assert np.all(levels == 0), f"fallback levels {sorted(set(levels.tolist()))} on {int((levels > 0).sum())} steps"
    # no emergency braking: at most the MPC's own brake limit (+ the drag at the bus's speed); the
    # level-3 safe stop braked at 4 m/s² in the (10, 6, 6) case
    assert acc.min() >= -s.max_brake_decel_mps2 - 0.15
    safe = s.d_min_m + s.h_s_s * speeds
    assert np.any(gaps >= safe - 1e-6), "the safe gap was never recovered"
    k = int(np.argmax(gaps >= safe - 1e-6))
    assert np.all(gaps[k:] >= safe[k:] - 1e-3), "the safe gap was lost again after it was recovered"


def test_no_relief_while_the_gap_holds(bus_model):
    s = MPCSettings(formulation="hmpc", horizon=8)
    c = MPCController(s, bus_model)
    vp = np.full(9, 8.0)
    assert c._gap_relief(8.0, s.d_min_m + s.h_s_s * 8.0, vp, np.zeros(8)) is None
    assert c._gap_relief(8.0, 30.0, vp, np.zeros(8)) is None
    relief = c._gap_relief(8.0, 3.0, vp, np.zeros(8))
    # braking from 8 m/s behind a car at 8 m/s (not braking: assumed to stop at comfort_decel, 21.3
    # m on) as much as stopping 4 m behind it needs, 1.57 m/s²: the gap grows, d_s shrinks
    k = np.arange(1, 9)
    decel = 64.0 / (2 * (3.0 + 64.0 / (2 * s.comfort_decel_mps2) - s.d_min_m))
    assert decel == pytest.approx(1.574, abs=1e-3)
    v = 8.0 - decel * DT * k
    d = 3.0 + np.cumsum(DT * (8.0 - (v + np.r_[8.0, v[:-1]]) / 2))
    want = np.maximum(s.d_min_m + s.h_s_s * v - d, 0.0)
    assert relief == pytest.approx(np.where(want > 0, want + 0.05, 0.0))
    # a plan that follows at the safe gap is unchanged: the instance carries no relief
    obs = Observation(time_s=0.0, speed_mps=8.0, accel_mps2=0.0, profile_distance_m=np.array([0.0, 5000.0]),
                      profile_grade_rad=np.zeros(2), profile_speed_limit_mps=np.full(2, 13.89), lights=(),
                      leader=LeaderObs("car", 20.0, 8.0, 0.0), bus_stop=None)
    inst, *_ = c.build_instance(obs)
    assert inst.gap_relief_m is None


@pytest.mark.parametrize("formulation", ["hmpc", "baseline"])
def test_a_leader_stopping_harder_than_the_bus_can_brake_is_followed_without_a_fallback(bus_model, formulation):
    """The measured gap holds, but the leader brakes to a stop harder than the bus's 3 m/s² (a car
    stopping to yield: test_junction_scenarios, busNS.1 at 11 m/s 23.5 m behind a car at 0.1 m/s
    needed 3.1 m/s²): before the relief the main solve was infeasible at every step of the stop
    (levels 1 and 3); now the plan brakes at the limit and lets the gap shrink below d_s."""
    s = MPCSettings(formulation=formulation, horizon=8)
    c = MPCController(s, bus_model)
    levels, acc, gaps, speeds = follow(c, 11.0, 15.5, 11.0, steps=40, lead_decel=4.5)
    assert np.all(levels == 0), f"fallback levels {sorted(set(levels.tolist()))} on {int((levels > 0).sum())} steps"
    assert gaps.min() > 0.0 and speeds[-1] < 0.1
