"""Monitors must be known to work: a deliberately bad controller trips them (in SUMO, in a
subprocess: libsumo is one simulation per process), and unit checks on synthetic states."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_eacc.cosim.monitors import BusMonitor, SimEvents
from sumo_eacc.cosim.observe import Sensed

HERE = Path(__file__).resolve().parent


def _run_bad(supervisor: bool, until: float = 300.0) -> dict:
    code = f"""
import json, sys
sys.path.insert(0, {str(HERE)!r})
from bad_controllers import always_fast
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
sc = load_scenario("paper_corridor")
r = run_simulation(sc, lambda vid: always_fast(), RunOptions(until_s={until}, safety_supervisor={supervisor}))
print(json.dumps(r.summary, default=str))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.mark.sumo
def test_bad_controller_trips_monitors():
    s = _run_bad(supervisor=False)
    assert s["collisions"] >= 1
    assert s["red_light_violations"] >= 1
    assert s["bus_stops_missed"] >= 1 and "BS2" in s["missed_stops"]
    assert s["min_gap_margin_m"] < 0


@pytest.mark.sumo
def test_supervisor_prevents_collisions_and_red_runs():
    s = _run_bad(supervisor=True)
    assert s["collisions"] == 0
    assert s["red_light_violations"] == 0
    assert s["emergency_brakes"] >= 1


# ---------------------------------------------------------------- synthetic, no SUMO
def _st(t, pos, v, **kw) -> Sensed:
    base = dict(vehicle_id="bus", time_s=t, edge="e1", lane="e1_0", lane_pos_m=pos, route_index=0,
                route_pos_m=pos, distance_m=pos, speed_mps=v, accel_mps2=0.0, grade_rad=0.0,
                speed_limit_mps=13.9, stop_state=0)
    base.update(kw)
    return Sensed(**base)


def _ev(t, ids=("bus",), collisions=()):
    return SimEvents(t, tuple(collisions), frozenset(), frozenset(), frozenset(ids))


def test_red_light_crossing_counts_only_if_it_could_stop():
    m = BusMonitor("bus")
    # far from a red light: could stop -> crossing later is a violation
    m.update(_st(0, 0, 10, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=80), _ev(0))
    m.update(_st(0.2, 78, 10, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=1.0), _ev(0.2))
    ev = m.update(_st(0.4, 80, 10), _ev(0.4))
    assert ev["ev_red_light"] == 1
    # dilemma zone: amber appears 5 m ahead at 12 m/s, cannot stop at 2 m/s² -> no violation
    m = BusMonitor("bus")
    m.update(_st(0, 0, 12, next_tls="T", next_tls_link=0, next_tls_state="G", next_tls_distance_m=7), _ev(0))
    m.update(_st(0.2, 2, 12, next_tls="T", next_tls_link=0, next_tls_state="y", next_tls_distance_m=5), _ev(0.2))
    ev = m.update(_st(0.4, 8, 12), _ev(0.4))
    assert ev["ev_red_light"] == 0


def test_collision_counted_once_per_contact_and_stop_missed():
    m = BusMonitor("bus")
    a = m.update(_st(0, 0, 5), _ev(0, collisions=[("bus", "car")]))
    b = m.update(_st(0.2, 1, 5), _ev(0.2, collisions=[("bus", "car")]))
    assert (a["ev_collision"], b["ev_collision"]) == (1, 0)
    stop = dict(stop_id="S", stop_lane="e1_0", stop_start_m=50.0, stop_end_m=75.0)
    assert m.update(_st(0.4, 60, 5, **stop), _ev(0.4))["ev_stop_missed"] == ""
    assert m.update(_st(0.6, 76, 5, **stop), _ev(0.6))["ev_stop_missed"] == "S"
    # served only with the whole bus inside
    m = BusMonitor("bus")
    ev = m.update(_st(0, 70, 0, stop_state=1, stop_reached=True, **stop), _ev(0))
    assert ev["ev_stop_served"] == "S"


def test_gap_margin_speeding_override():
    m = BusMonitor("bus")
    m.applied(5.0)
    ev = m.update(_st(0, 0, 15, leader_id="car", leader_gap_m=10.0, leader_speed_mps=15), _ev(0, ("bus", "car")),
                  safe_gap_m=19.0)
    assert ev["gap_margin_m"] == pytest.approx(-9.0)
    assert ev["speeding"] is True
    assert ev["ev_sumo_override"] == 1


def test_crossing_judged_by_the_state_that_governed_the_step():
    """Issue 19, finding 3: a light turned green in the very step in which the standing bus
    (0.00008 m from the line) pulled off; the state read a step earlier said red. The state
    reported after the step governs that step."""
    m = BusMonitor("bus")
    m.update(_st(0, 0, 0, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=30), _ev(0))
    m.update(_st(0.2, 29.99992, 0, next_tls="T", next_tls_link=0, next_tls_state="r",
                 next_tls_distance_m=0.00008), _ev(0.2))
    ev = SimEvents(0.4, (), frozenset(), frozenset(), frozenset(("bus",)), light_states={"T": "G"})
    assert m.update(_st(0.4, 30.05, 0.5), ev)["ev_red_light"] == 0
    # the same crossing with the light still red is a violation
    m = BusMonitor("bus")
    m.update(_st(0, 0, 0, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=30), _ev(0))
    m.update(_st(0.2, 29.99992, 0, next_tls="T", next_tls_link=0, next_tls_state="r",
                 next_tls_distance_m=0.00008), _ev(0.2))
    ev = SimEvents(0.4, (), frozenset(), frozenset(), frozenset(("bus",)), light_states={"T": "r"})
    assert m.update(_st(0.4, 30.05, 0.5), ev)["ev_red_light"] == 1


def test_a_teleport_past_a_red_light_is_one_teleport():
    m = BusMonitor("bus")
    m.update(_st(0, 0, 5, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=50), _ev(0))
    m.update(_st(0.2, 1, 0, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=0.3), _ev(0.2))
    ev = m.update(_st(0.4, 200, 0), SimEvents(0.4, (), frozenset(("bus",)), frozenset(), frozenset(("bus",)),
                                            light_states={"T": "r"}))
    assert ev["ev_teleport"] == 1 and ev["ev_red_light"] == 0


def test_back_from_a_teleport_off_the_network_nothing_is_judged_across_it():
    """Issue 22 item 4: the driver counts a teleport off the network when it begins; when SUMO puts
    the bus back (300 m on, past the red light, another leader, faster than it was set), the
    monitor counts no second teleport, no red-light run, no cut-in, no override."""
    m = BusMonitor("bus")
    m.update(_st(0, 0, 3, next_tls="T", next_tls_link=0, next_tls_state="r", next_tls_distance_m=20,
                 leader_id="car", leader_gap_m=30.0, leader_speed_mps=0.0), _ev(0, ("bus", "car")))
    m.applied(0.0)
    m.after_teleport()
    ev = m.update(_st(2.0, 300, 13.9, leader_id="van", leader_gap_m=5.0, leader_speed_mps=10.0),
                  SimEvents(2.0, (), frozenset(), frozenset(), frozenset(("bus", "van")), light_states={"T": "r"}))
    assert (ev["ev_teleport"], ev["ev_red_light"], ev["ev_cut_in"], ev["ev_sumo_override"]) == (0, 0, 0, 0)
    # without after_teleport the same jump is a teleport (odometer), a cut-in and an override
    m = BusMonitor("bus")
    m.update(_st(0, 0, 3, leader_id="car", leader_gap_m=30.0, leader_speed_mps=0.0), _ev(0, ("bus", "car")))
    m.applied(0.0)
    ev = m.update(_st(2.0, 300, 13.9, leader_id="van", leader_gap_m=5.0, leader_speed_mps=10.0),
                  _ev(2.0, ("bus", "van")))
    assert (ev["ev_teleport"], ev["ev_cut_in"], ev["ev_sumo_override"]) == (1, 1, 1)


def test_a_leader_in_a_teleport_has_not_vanished():
    def run(teleporting):
        m = BusMonitor("bus")
        m.update(_st(0, 0, 5, leader_id="car", leader_gap_m=20.0, leader_speed_mps=0.0), _ev(0, ("bus", "car")))
        ev = SimEvents(0.2, (), frozenset(("car",)), frozenset(), frozenset(("bus",)), teleporting=teleporting)
        return m.update(_st(0.2, 1, 5), ev)["ev_leader_vanished"]

    assert run(frozenset(("car",))) == 0
    assert run(frozenset()) == 1


def test_a_vehicle_merging_in_front_where_there_was_no_leader_is_a_cut_in():
    """Issue 19 finding 4: a vehicle merging (or crossing) in front inside a junction appears as
    the leader at ~2.6 m where there was none; that is a cut-in. One entering the sensor range far
    ahead is not, and neither is the same leader seen again."""
    m = BusMonitor("bus")
    m.update(_st(0, 0, 0.0), _ev(0, ("bus",)))
    ev = m.update(_st(0.2, 0, 0.0, leader_id="busW", leader_gap_m=2.6, leader_speed_mps=4.4),
                  _ev(0.2, ("bus", "busW")), safe_gap_m=4.0)
    assert ev["ev_cut_in"] == 1
    ev = m.update(_st(0.4, 0, 0.0, leader_id="busW", leader_gap_m=2.7, leader_speed_mps=4.5),
                  _ev(0.4, ("bus", "busW")), safe_gap_m=4.0)
    assert ev["ev_cut_in"] == 0
    m = BusMonitor("bus")
    m.update(_st(0, 0, 10.0), _ev(0, ("bus",)))
    ev = m.update(_st(0.2, 2, 10.0, leader_id="car", leader_gap_m=95.0, leader_speed_mps=10.0),
                  _ev(0.2, ("bus", "car")), safe_gap_m=14.0)
    assert ev["ev_cut_in"] == 0
    assert m.counts.get("ev_cut_in", 0) == 0
