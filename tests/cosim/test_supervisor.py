"""The safety supervisor on its own (no SUMO): the caps of cosim.supervisor."""

import math
from types import SimpleNamespace

import pytest

from sumo_eacc.cosim.supervisor import (BRAKE_SHARE, LINE_MARGIN_M, MAX_SPEED_MPS, Supervisor, leader_decel_fn,
                                        v_before_green, v_stop)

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


def _approach(green_in, v=6.54, d=4.26, cmd=6.64):
    s = Supervisor(7.0, lambda vid: 9.0)
    s.clamp(sensed(v=7.0, tls="TS1", state="r", d_tls=40.0, next_tls_green_in_s=30.0), 7.0, DT)   # could stop
    return s.clamp(sensed(v=v, tls="TS1", state="r", d_tls=d, next_tls_green_in_s=green_in), cmd, DT)


def test_a_red_whose_fixed_time_program_turns_green_now_is_not_clamped():
    """SUMO reports the state that governed the step just ended: at the switch the line still
    reads 'r' while the program (exact, fixed-time) is green for the coming step. The green
    wave meets it 0.5 s after the switch; it was clamped 4.3 m before the line (paper_corridor_spat,
    TS1, t = 70.0 s), an emergency brake at every such arrival."""
    assert _approach(0.0) == (6.64, "")
    # city_grid bus2 at A1, t = 133.8 s: 7.4 m before the line at 8.6 m/s, green in 0.2 s: it
    # cannot be at the line before the switch
    assert _approach(0.2, v=8.57, d=7.43, cmd=8.66) == (8.66, "")
    # green only in 5 s: it would be at the line in 0.7 s, so it must still be able to stop
    v, why = _approach(5.0)
    assert why == "red" and v == pytest.approx(max(v_stop(4.26 - LINE_MARGIN_M, BRAKE_SHARE * 7.0, DT, 6.54),
                                                   v_before_green(4.26 - LINE_MARGIN_M, 6.54, DT, 5.0)))
    assert v < 6.2
    # no fixed-time program (NaN: actuated or unknown) or no green in sight: capped as before
    for g in (math.nan, math.inf):
        v, why = _approach(g)
        assert why == "red" and v == pytest.approx(v_stop(4.26 - LINE_MARGIN_M, BRAKE_SHARE * 7.0, DT, 6.54))


@pytest.mark.parametrize("ballistic", [False, True])
@pytest.mark.parametrize("green_in", [0.4, 1.0, 2.0, 4.0])
@pytest.mark.parametrize("d0,v0", [(8.0, 8.0), (20.0, 12.0), (30.0, 6.0), (3.0, 4.0)])
def test_a_bus_admitted_before_a_fixed_time_green_never_reaches_the_line_in_the_red(ballistic, green_in, d0, v0):
    """A controller that always asks for 3 m/s more, supervised step by step while the program's
    red lasts: the bus is never at or past the line before the switch (Euler and ballistic
    updates), and once admitted it is never braked harder than its physics rule allows."""
    s = Supervisor(7.0, lambda vid: 9.0)
    s.clamp(sensed(v=v0, tls="A", state="r", d_tls=200.0, next_tls_green_in_s=60.0), v0, DT)   # could stop
    d, v, g = d0, v0, green_in
    while g > 1e-9:
        v_new, _ = s.clamp(sensed(v=v, tls="A", state="r", d_tls=d, next_tls_green_in_s=g), v + 3.0, DT)
        d -= (v + v_new) * DT / 2.0 if ballistic else v_new * DT
        v, g = v_new, round(g - DT, 9)
        assert d >= LINE_MARGIN_M - 1e-9 or g <= 1e-9   # at the line only once the program is green
        assert d > 0.0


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
