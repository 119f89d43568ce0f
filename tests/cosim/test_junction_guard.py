"""cosim.junction: which junction foes block the bus, where it halts, blocked exits, the
junction-standing measure (pure functions), and the guard against libsumo on a netconvert
priority junction (a car standing across the bus's internal lane; a full exit lane)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sumo_eacc import spat
from sumo_eacc.cosim import junction as J


def foe(**kw) -> J.JunctionFoe:
    base = dict(foe_id="car", ego_dist_m=40.0, foe_dist_m=5.0, ego_exit_m=43.0, foe_exit_m=8.0,
                ego_lane=":A_3_0", foe_lane=":A_0_0", ego_yields=False, foe_yields=True,
                foe_speed_mps=0.0, foe_length_m=5.0, foe_decel_mps2=4.5, foe_on_internal=True)
    base.update(kw)
    return J.JunctionFoe(**base)


def test_a_foe_standing_in_the_conflict_area_blocks():
    # measured on the netconvert junction below: front 1.8 m into the conflict area, standing
    assert J.foe_blocks(foe(foe_dist_m=-1.8, foe_exit_m=1.4), 0.2)
    # its back is still in it when its front has left it
    assert J.foe_blocks(foe(foe_dist_m=-4.0, foe_exit_m=-0.8, foe_length_m=5.0), 0.2)
    # ... but not once its back has left
    assert not J.foe_blocks(foe(foe_dist_m=-9.0, foe_exit_m=-5.8, foe_length_m=5.0), 0.2)


def test_waiting_and_approaching_foes_do_not_block():
    # standing before the conflict area (a left turn waiting at its internal stop): it yields
    assert not J.foe_blocks(foe(foe_dist_m=0.2, foe_speed_mps=0.0), 0.2)
    # still approaching on a normal lane: SUMO's junction model (yield speed mode) handles it
    assert not J.foe_blocks(foe(foe_dist_m=1.0, foe_speed_mps=10.0, foe_on_internal=False), 0.2)


def test_a_moving_foe_inside_the_junction_blocks_unless_it_yields_and_can_stop():
    # the bus has no priority over it: wait
    assert J.foe_blocks(foe(foe_dist_m=6.0, foe_speed_mps=3.0, ego_yields=True, foe_yields=False), 0.2)
    # it must yield to the bus and can still stop (3 m/s: 1 m + 0.6 m < 6 m): go on
    assert not J.foe_blocks(foe(foe_dist_m=6.0, foe_speed_mps=3.0), 0.2)
    # it must yield but cannot stop any more (8 m/s at 4.5 m/s²: 7.1 + 1.6 m > 6 m): committed
    assert J.foe_blocks(foe(foe_dist_m=6.0, foe_speed_mps=8.0), 0.2)


def test_the_bus_already_in_the_conflict_area_is_not_stopped_there():
    assert not J.foe_blocks(foe(ego_dist_m=-0.5, foe_dist_m=-1.0), 0.2)
    assert J.foe_stop([foe(ego_dist_m=-0.5, foe_dist_m=-1.0)], 0.2, 5.0, None) is None


def test_halt_point_before_the_conflict_or_at_the_junction_entry():
    f = foe(ego_dist_m=40.0, foe_dist_m=-1.0)
    st = J.foe_stop([f], 0.2, 10.0, None)
    assert st.distance_m == pytest.approx(40.0 - J.FOE_GAP_M) and st.reason == "foe" and st.vehicle_id == "car"
    # the junction of the conflict is the next one and the bus can still stop at its entry: wait outside
    entry = J.JunctionAhead("A", 34.0, ":A_3_0", "AE_0", 11.2)
    assert J.foe_stop([f], 0.2, 10.0, entry).distance_m == pytest.approx(34.0)
    # too fast to stop comfortably at the entry (10 m/s needs 25 m at 2 m/s²): before the conflict
    entry = J.JunctionAhead("A", 20.0, ":A_3_0", "AE_0", 11.2)
    f = foe(ego_dist_m=25.0, foe_dist_m=-1.0)
    assert J.foe_stop([f], 0.2, 10.0, entry).distance_m == pytest.approx(25.0 - J.FOE_GAP_M)
    # the nearest of several; a conflict closer than the gap: halt now (0, never behind the front)
    both = [foe(foe_id="a", ego_dist_m=30.0, foe_dist_m=-1.0), foe(foe_id="b", ego_dist_m=1.0, foe_dist_m=-1.0)]
    st = J.foe_stop(both, 0.2, 1.0, None)
    assert st.vehicle_id == "b" and st.distance_m == 0.0


def test_exit_blocked_needs_a_slow_vehicle_and_too_little_room():
    assert J.exit_blocked(free_m=8.0, blocker_speed_mps=0.0, need_m=14.5)
    assert not J.exit_blocked(free_m=20.0, blocker_speed_mps=0.0, need_m=14.5)
    assert not J.exit_blocked(free_m=8.0, blocker_speed_mps=5.0, need_m=14.5)   # it drives away
    assert not J.exit_blocked(free_m=math.inf, blocker_speed_mps=math.inf, need_m=14.5)


def test_queue_tail_counts_standing_vehicles_those_driving_to_a_stop_and_their_queue():
    EV = J.ExitVehicle
    # nothing will stand: every vehicle drives on
    assert J.queue_tail([EV("a", 30.0, 5.0, 8.0), EV("b", 10.0, 5.0, 3.0)], 2.5) == (math.inf, math.inf, "")
    # a standing one at 20 m (back 8 m) and a moving car behind it: that car queues 2.5 m behind it
    assert J.queue_tail([EV("bus", 20.0, 12.0, 0.0), EV("car", 4.0, 5.0, 3.0)], 2.5) == (0.5, 0.0, "bus")
    # a bus rolling at 1.5 m/s to its stop ending at 30 m stands there (back 18 m), the car queues
    tail = J.queue_tail([EV("bus", 15.0, 12.0, 1.5, stop_front_m=30.0), EV("car", 2.0, 5.0, 2.0)], 2.5)
    assert tail == (10.5, 0.0, "bus")
    # ... but behind a bus already dwelling there (back 18 m) it halts 2.5 m behind that one
    tail = J.queue_tail([EV("busA", 30.0, 12.0, 0.0), EV("busB", 10.0, 12.0, 1.5, stop_front_m=30.0)], 2.5)
    assert tail == (3.5, 0.0, "busA")
    # a stop it has already passed is not where it stands; one far down the lane leaves room
    assert J.queue_tail([EV("bus", 15.0, 12.0, 4.0, stop_front_m=5.0)], 2.5)[0] == math.inf
    assert J.queue_tail([EV("bus", 15.0, 12.0, 4.0, stop_front_m=250.0)], 2.5)[0] == 238.0


class _Stop:
    def __init__(self, lane, end):
        self.lane, self.endPos = lane, end


class _FakeSim:
    """The libsumo calls ``JunctionGuard.exit_space`` makes, on one exit lane AE_0 (300 m)."""

    def __init__(self, cars):   # cars: id -> (lane, pos, speed, length, next stop or None)
        cars = dict(cars)
        me = self

        class vehicle:
            getSpeed = staticmethod(lambda v: cars[v][2])
            getLanePosition = staticmethod(lambda v: cars[v][1])
            getLength = staticmethod(lambda v: cars[v][3])
            getDecel = staticmethod(lambda v: 4.5)
            getWidth = staticmethod(lambda v: 2.5)
            getStops = staticmethod(lambda v, n=0: [cars[v][4]] if cars[v][4] else [])

        class lane:
            getLastStepVehicleIDs = staticmethod(lambda ln: [v for v, c in cars.items() if c[0] == ln])
            getLength = staticmethod(lambda ln: 300.0)
            getLinks = staticmethod(lambda ln: [])

        me.vehicle, me.lane = vehicle, lane


def test_exit_space_sees_a_bus_rolling_up_to_its_stop_just_after_the_junction():
    """Shared corridor (test_junction_scenarios): busN.2 leaves a queue at 1.5 m/s to dwell at the
    stop s1 that ends 30 m into the exit lane; two cars follow it. Before queue_tail the exit
    looked free (every vehicle on it moving) and a bus entered the junction behind those cars
    and stood in it 17.8 s."""
    cars = {"ego": ("WA_0", 190.0, 13.3, 12.0, None),
            "busN.2": ("AE_0", 14.6, 1.5, 12.0, _Stop("AE_0", 30.0)),
            "busN.1": ("AE_0", 39.9, 4.6, 12.0, _Stop("EF_0", 180.0)),
            "car.14": (":A_1_0", 3.0, 3.7, 5.0, None)}
    g = J.JunctionGuard(_FakeSim(cars), "ego", 12.0, 2.5, 0.2)
    ahead = J.JunctionAhead("A", 100.0, ":A_1_0", "AE_0", 11.2)
    free, v_block, blocker, need = g.exit_space(ahead)
    assert (free, v_block, blocker) == (18.0, 0.0, "busN.2")
    assert need == 12.0 + 2.5 + 5.0 + 2.5          # car.14 on the via lane ahead takes its share
    assert J.exit_blocked(free, v_block, need)
    # once it has left for a stop on another lane, the exit is free
    cars["busN.2"] = ("AE_0", 60.0, 6.0, 12.0, _Stop("EF_0", 180.0))
    g = J.JunctionGuard(_FakeSim(cars), "ego", 12.0, 2.5, 0.2)
    assert g.exit_space(ahead)[0] == math.inf


def test_the_stop_reaches_the_controller_as_a_red_light_outside_the_green_wave():
    light = J.JunctionStop(12.0, "exit", "car", "A").as_light()
    assert light.kind == "junction" and light.distance_m == 12.0 and light.current_state == "R"
    assert light.state_at(1e6) == "R"
    assert spat.must_stop_for(light, 8.0)           # a red light is always stopped for
    gw = spat.green_wave_speed([light], 3.0, 13.9, 13.9)
    assert gw.stop_at is None and gw.v_ref_mps == pytest.approx(13.9)   # not a light of the wave


def test_junction_of_internal_lanes():
    assert J.junction_of(":A_3_0") == "A"
    assert J.junction_of(":cluster_1_2_13_0") == "cluster_1_2"
    assert J.junction_of("WA_0") == ""


def test_junction_standing_counts_standing_rows_on_internal_lanes():
    edge = ["WA", ":A_3", ":A_3", ":A_3", "AE"]
    speed = [0.0, 0.05, 3.0, 0.0, 0.0]
    assert J.junction_standing_mask(edge, speed).tolist() == [False, True, False, True, False]
    assert J.junction_standing_s(edge, speed, 0.2) == pytest.approx(0.4)
    assert J.junction_standing_s(np.array([], dtype=object), np.array([]), 0.2) == 0.0


# ----------------------------------------------------------------------------- against libsumo
NOD = ('<nodes><node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/>'
       '<node id="E" x="330" y="0"/><node id="F" x="600" y="0"/>'
       '<node id="N" x="300" y="300"/><node id="S" x="300" y="-300"/></nodes>')
EDG = ('<edges><edge id="WA" from="W" to="A" numLanes="1" speed="13.89" priority="2"/>'
       '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>'
       '<edge id="EF" from="E" to="F" numLanes="1" speed="13.89" priority="2"/>'
       '<edge id="NA" from="N" to="A" numLanes="1" speed="13.89" priority="1"/>'
       '<edge id="AS" from="A" to="S" numLanes="1" speed="13.89" priority="1"/></edges>')
ROU = ('<routes><vType id="bus" vClass="bus" length="12" minGap="2.5" sigma="0"/>'
       '<vType id="car" vClass="passenger" sigma="0"/>'
       '<vehicle id="car" type="car" depart="0" departSpeed="max"><route edges="NA AS"/></vehicle>'
       '<vehicle id="bus" type="bus" depart="8" departSpeed="10"><route edges="WA AE EF"/></vehicle>'
       '</routes>')

CODE = textwrap.dedent("""
    import json, sys
    import libsumo as s
    from sumo_eacc.cosim.junction import JunctionGuard
    s.start(["sumo", "-c", sys.argv[1], "--step-length", "0.2", "--no-warnings", "true",
             "--collision.check-junctions", "true"])
    V = s.vehicle
    out = {"foe": [], "exit": [], "collisions": 0}
    guard = None
    while s.simulation.getTime() < 80:
        s.simulationStep()
        t = s.simulation.getTime()
        ids = V.getIDList()
        # the car stands across the major road from 5.5 m into its internal lane
        if t < 60 and "car" in ids and V.getLaneID("car") == ":A_0_0" and V.getLanePosition("car") > 5.5:
            V.setSpeedMode("car", 0); V.setSpeed("car", 0.0)
        if "bus" in ids:
            if guard is None:
                guard = JunctionGuard(s, "bus", V.getLength("bus"), V.getMinGap("bus"), 0.2)
                V.setSpeedMode("bus", 0)
            lane, pos, v = V.getLaneID("bus"), V.getLanePosition("bus"), V.getSpeed("bus")
            js = guard.stop(lane, pos, v)
            if js is not None and js.reason == "foe":
                out["foe"].append([t, lane, pos, js.distance_m, js.vehicle_id])
            if t > 60.1 and js is not None and js.reason == "exit":
                out["exit"].append([t, lane, pos, js.distance_m, js.vehicle_id])
            if abs(t - 60.0) < 1e-6:     # the car goes; a blocker stands 4 m into the 30 m exit lane AE
                V.setSpeed("car", -1); V.setSpeedMode("car", 31)
                V.add("blk", "", typeID="car", depart="now")
                V.setRoute("blk", ["AE", "EF"]); V.moveTo("blk", "AE_0", 9.0)
                V.setSpeedMode("blk", 0); V.setSpeed("blk", 0.0)
            # the bus drives 6 m/s unless the guard says halt (what the supervisor does)
            cap = 6.0 if js is None else max(0.0, min(6.0, (2 * 3.0 * max(js.distance_m - 0.1, 0)) ** 0.5))
            V.setSpeed("bus", cap)
        out["collisions"] += len(s.simulation.getCollisions())
    g = JunctionGuard(s, "bus", V.getLength("bus"), V.getMinGap("bus"), 0.2)
    a = g.next_junction(V.getLaneID("bus"), V.getLanePosition("bus"))
    for key, state in (("tls_red", "r"), ("tls_green", "G")):
        V.remove("blk") if "blk" in V.getIDList() else None
        js = g.stop(V.getLaneID("bus"), V.getLanePosition("bus"), 0.0,
                    a.entry_m + a.length_m + 3.0, state, "L") if a is not None else None
        out[key] = [js.vehicle_id, round(js.distance_m - a.entry_m, 6)] if js is not None else None
    s.close()
    print(json.dumps(out))
""")


@pytest.mark.sumo
def test_guard_against_libsumo(tmp_path):
    import sumo

    for name, text in (("t.nod.xml", NOD), ("t.edg.xml", EDG), ("t.rou.xml", ROU)):
        (tmp_path / name).write_text(text)
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
                    "-o", "t.net.xml", "--no-turnarounds"], cwd=tmp_path, check=True, capture_output=True)
    (tmp_path / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                        '<route-files value="t.rou.xml"/></input></configuration>')
    p = subprocess.run([sys.executable, "-c", CODE, str(tmp_path / "t.sumocfg")], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    out = json.loads(p.stdout.strip().splitlines()[-1])
    assert out["collisions"] == 0
    # the standing car is a foe; the bus halts at the junction entry (on WA, not inside)
    foes = out["foe"]
    assert foes and all(f[4] == "car" for f in foes)
    halted = [f for f in foes if f[3] < 0.5]
    assert halted and all(f[1] == "WA_0" for f in halted)
    # then the exit lane AE has 9 m - 5 m = 4 m behind the blocker: the bus waits at the entry
    ex = out["exit"]
    assert ex and all(e[4] == "blk" and e[1] == "WA_0" for e in ex)
    assert min(e[3] for e in ex) < 0.5
    # a red line 3 m behind the exit blocks it like a standing vehicle; a green one does not
    assert out["tls_red"] == ["tls:L", 0.0] and out["tls_green"] is None


def test_link_leaders_are_vehicles_crossing_or_merging_in_the_junction_ahead():
    ahead = J.JunctionAhead("A", 0.1, ":A_3_0", "AE_0", 11.2)
    assert J.is_link_leader(":A_1_0", "WA_0", ahead)        # merging from the minor road
    assert not J.is_link_leader(":A_3_0", "WA_0", ahead)    # on the bus's own via lane: a leader
    assert not J.is_link_leader("AE_0", "WA_0", ahead)      # after the junction: a leader
    assert not J.is_link_leader(":B_1_0", "WA_0", ahead)    # another junction
    assert not J.is_link_leader(":A_1_0", ":A_3_0", None)   # the bus is inside already


def test_sibling_overlap_of_diverging_paths():
    own = np.array([[0.0, 0.0], [20.0, 0.0]])
    # parts at 6.6 degrees (Berlin 26748910): 2.2 m apart after about 19 m
    ang = math.radians(6.6)
    sib = np.array([[0.0, 0.0], [30.0 * math.cos(ang), 30.0 * math.sin(ang)]])
    assert J.sibling_overlap(own, sib, 2.2) == pytest.approx(2.2 / math.sin(ang), abs=0.3)
    # a right angle: apart after ~2.2 m
    sib = np.array([[0.0, 0.0], [0.0, 10.0]])
    assert J.sibling_overlap(own, sib, 2.2) == pytest.approx(2.2, abs=0.3)
    # never apart: the whole sibling
    assert J.sibling_overlap(own, np.array([[0.0, 0.5], [10.0, 0.5]]), 2.2) == pytest.approx(10.0)


def test_waiting_at_a_junction_stop_is_no_stall():
    import pandas as pd

    from sumo_eacc.cosim import liveness

    n = 50   # 10 s standing still before a junction, nothing else to wait for
    df = pd.DataFrame({"time_s": 0.2 * np.arange(1, n + 1), "speed_mps": np.zeros(n), "edge": ["WA"] * n,
                       "leader_id": [""] * n, "next_tls": [""] * n, "mode": ["stop-red"] * n})
    assert liveness.stalled_mask(df, 0.2).sum() == n - 10          # stalled after the 2 s allowance
    df["junction_stop_m"] = 0.3                                     # halted at a junction stop
    assert liveness.stalled_mask(df, 0.2).sum() == 0
    df["junction_stop_m"] = 40.0                                    # a junction stop far ahead: stalled
    assert liveness.stalled_mask(df, 0.2).sum() == n - 10
