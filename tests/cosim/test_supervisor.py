"""The safety supervisor on its own (no SUMO): the caps of cosim.supervisor."""

import math
from types import SimpleNamespace

import pytest

from sumo_eacc.cosim.supervisor import (BRAKE_SHARE, LINE_MARGIN_M, MAX_SPEED_MPS, Supervisor, leader_decel_fn,
                                        v_stop)

DT = 0.2


def sensed(v=10.0, leader="", gap=math.nan, v_l=0.0, tls="", state="", d_tls=math.nan, **kw):
    return SimpleNamespace(speed_mps=v, leader_id=leader, leader_gap_m=gap, leader_speed_mps=v_l, next_tls=tls,
                           next_tls_state=state, next_tls_distance_m=d_tls, **kw)


def stops_within(v1, v0, b, dt):
    """Distance covered by braking at b from v0 -> v1 in this step (ballistic) and then to a stop."""
    d, v = (v0 + v1) * dt / 2.0, v1
    while v > 0:
        nv = max(0.0, v - b * dt)
        d += (v + nv) * dt / 2.0
        v = nv
    return d


@pytest.mark.parametrize("C", [0.5, 3.0, 20.0, 80.0])
@pytest.mark.parametrize("v_now", [0.0, 5.0, 15.0])
def test_v_stop_leaves_room_to_stop_in_whole_steps(C, v_now):
    b = BRAKE_SHARE * 7.0
    cap = v_stop(C, b, DT, v_now)
    assert cap >= 0.0
    if cap > 0:
        assert stops_within(cap, v_now, b, DT) <= C + 1e-9
        assert cap * DT + cap * cap / (2 * b) <= C + 1e-9        # Euler
    assert v_stop(C + 5.0, b, DT, v_now) >= cap                   # monotone in the room


def test_free_road_green_light_no_clamp():
    s = Supervisor(7.0, lambda vid: 9.0)
    v, why = s.clamp(sensed(v=10.0, tls="A", state="G", d_tls=30.0), 11.0, DT)
    assert (v, why) == (11.0, "")
    v, why = s.clamp(sensed(v=10.0), 1e9, DT)
    assert v == MAX_SPEED_MPS and why == ""


def test_physics_never_below_emergency_decel_and_nan_is_named():
    s = Supervisor(7.0, lambda vid: 9.0)
    v, why = s.clamp(sensed(v=10.0), 0.0, DT)
    assert v == pytest.approx(10.0 - 7.0 * DT) and why == ""
    v, why = s.clamp(sensed(v=10.0), float("nan"), DT)
    assert v == pytest.approx(10.0 - 7.0 * DT) and why == "nan"


def test_gap_cap_behind_a_standing_leader():
    s = Supervisor(7.0, lambda vid: 9.0)
    st = sensed(v=10.0, leader="car", gap=12.0, v_l=0.0)
    v, why = s.clamp(st, 12.0, DT)
    assert why == "gap" and v == pytest.approx(max(v_stop(12.0 - 1.0, BRAKE_SHARE * 7.0, DT, 10.0), 10.0 - 1.4))


def test_red_cap_only_after_the_bus_could_stop():
    s = Supervisor(7.0, lambda vid: 9.0)
    # amber 10 m ahead at 14 m/s: cannot stop comfortably (49 m needed), dilemma zone: no clamp
    v, why = s.clamp(sensed(v=14.0, tls="A", state="y", d_tls=10.0), 14.0, DT)
    assert why == ""
    # a new approach to a red light 26 m ahead at 10 m/s: could stop (25 m) -> capped
    s = Supervisor(7.0, lambda vid: 9.0)
    v, why = s.clamp(sensed(v=10.0, tls="B", state="r", d_tls=26.0), 20.0, DT)
    assert why == "red" and v == pytest.approx(v_stop(26.0 - LINE_MARGIN_M, BRAKE_SHARE * 7.0, DT, 10.0))


def test_junction_rule_caps_before_the_point_and_further_rules_plug_in():
    s = Supervisor(7.0, lambda vid: 9.0)
    v, why = s.clamp(sensed(v=8.0, junction_stop_m=6.0), 9.0, DT)
    assert why == "junction" and v == pytest.approx(v_stop(6.0 - LINE_MARGIN_M, BRAKE_SHARE * 7.0, DT, 8.0))
    v, why = s.clamp(sensed(v=8.0, junction_stop_m=math.nan), 9.0, DT)
    assert (v, why) == (9.0, "")
    s.rules.append(lambda st, v_now, dt: (3.0, "test"))
    v, why = s.clamp(sensed(v=8.0), 9.0, DT)
    assert why == "test" and v == pytest.approx(8.0 - 1.4)        # never below the physics floor


def test_leader_decel_defaults_and_floor():
    class V:
        @staticmethod
        def getEmergencyDecel(vid):
            if vid == "unknown":
                raise RuntimeError("no such vehicle")
            return 0.0

    f = leader_decel_fn(SimpleNamespace(vehicle=V))
    assert f("unknown") == 9.0 and f("zero") == 1.0
