"""observe() against raw libsumo on the paper corridor (in a subprocess)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

CODE = r"""
import json, math, time
import libsumo as t
import numpy as np
from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.cosim.observe import Observer, NetworkCache, ObserverConfig, make_spat
cfg = str(NETWORKS_DIR / "paper_corridor" / "paper_corridor.sumocfg")
t.start(["sumo", "-c", cfg, "--no-warnings", "true", "--step-length", "0.2"])
while "bus" not in t.vehicle.getIDList():
    t.simulationStep()
cache = NetworkCache(t)
ob = Observer(t, "bus", cache, ObserverConfig(sensor_range_m=100.0), spat=make_spat(t))
out = {"leader": [], "stop": [], "grade_nonzero": False, "limit_min": 99.0, "tls": [], "junction": []}
spent, n = 0.0, 0
while t.simulation.getTime() < 500:
    t.simulationStep()
    if "bus" not in t.vehicle.getIDList():
        break
    now = t.simulation.getTime()
    t0 = time.perf_counter()
    obs, st = ob.observe(now)
    spent += time.perf_counter() - t0
    n += 1
    raw = t.vehicle.getLeader("bus", 100.0)
    if obs.leader is not None:
        out["leader"].append([obs.leader.gap_m, raw[1] + t.vehicle.getMinGap("bus"), obs.leader.speed_mps,
                              t.vehicle.getSpeed(raw[0])])
    stops = t.vehicle.getStops("bus", 1)
    if obs.bus_stop is not None and not st.stop_reached:
        s = stops[0]
        d_end = t.vehicle.getDrivingDistance("bus", s.lane.rsplit("_", 1)[0], s.endPos)
        out["stop"].append([obs.bus_stop.stop_id, s.stoppingPlaceID, obs.bus_stop.distance_to_end_m, d_end,
                            obs.bus_stop.distance_to_end_m - obs.bus_stop.distance_to_start_m])
    if np.any(np.abs(obs.profile_grade_rad) > 0.005):
        out["grade_nonzero"] = True
    out["limit_min"] = min(out["limit_min"], float(obs.profile_speed_limit_mps.min()))
    nt = t.vehicle.getNextTLS("bus")
    tls = [light for light in obs.lights if light.kind == "tls"]
    if tls and nt:
        out["tls"].append([tls[0].tls_id, nt[0][0], tls[0].distance_m, nt[0][2]])
    # a junction stop (cosim.junction) is one red light of kind "junction" at Sensed's distance
    js = [light for light in obs.lights if light.kind == "junction"]
    if math.isfinite(st.junction_stop_m):
        out["junction"].append([len(js), js[0].distance_m if js else None, st.junction_stop_m,
                                js[0].current_state if js else "", st.junction_reason])
    else:
        assert not js
    assert obs.profile_distance_m[0] == 0 and np.all(np.diff(obs.profile_distance_m) > 0)
out["us_per_observe"] = spent / n * 1e6
t.close()
print(json.dumps(out))
"""


@pytest.mark.sumo
def test_observe_matches_libsumo():
    r = subprocess.run([sys.executable, "-c", CODE], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["leader"], "the bus should see the lead within 100 m"
    for gap, raw_gap, v, raw_v in out["leader"]:
        assert gap == pytest.approx(raw_gap, abs=1e-9) and gap <= 100.0 + 1e-9
        assert v == pytest.approx(raw_v)
    assert out["stop"]
    for sid, raw_id, d_end, raw_d_end, window in out["stop"]:
        assert sid == raw_id
        assert d_end == pytest.approx(raw_d_end, abs=1e-6)
        assert window == pytest.approx(25.0 - 12.0)   # 25 m stop, 12 m bus: front window 13 m
    assert out["grade_nonzero"], "the corridor has grades up to 2 %"
    assert out["limit_min"] == pytest.approx(30 / 3.6, abs=0.05), "30 km/h zone ahead of BS4"
    for tid, raw_tid, d, raw_d in out["tls"]:
        assert tid == raw_tid and d == pytest.approx(raw_d)
    # the corridor's cross traffic is in the conflict areas of its signalized junctions at times
    assert out["junction"], "cross traffic seen in a conflict area ahead"
    for n, d, raw_d, state, reason in out["junction"]:
        assert n == 1 and d == pytest.approx(raw_d) and state == "R" and reason in ("foe", "exit", "link")
    # its cost per call is reported, never asserted (a loaded machine is no fault of the code; the
    # whole loop's speed is the benchmark tools/corridor_realtime.py)
    print(f"observe: {out['us_per_observe']:.0f} us")


def test_a_line_just_behind_a_junction_is_planned_at_the_junction_entry():
    """Berlin 1769589022 -> GS_1769589042: 6.25 m of junction, 0.2 m of lane, then the stop line;
    stopping at that line leaves a 12 m bus inside the junction."""
    from types import SimpleNamespace

    from sumo_eacc.cosim.junction import JunctionAhead
    from sumo_eacc.cosim.observe import Observer
    from sumo_eacc.spat import LightAhead, SignalWindow

    ob = object.__new__(Observer)
    ob.length, ob.min_gap = 12.0, 2.5
    ob.junction = SimpleNamespace(ahead=JunctionAhead("J", 8.0, ":J_2_0", "x_0", 6.25))
    red = (SignalWindow(0.0, 30.0, "R"),)
    near = LightAhead("GS", 8.0 + 6.25 + 0.2, red)
    far = LightAhead("T2", 8.0 + 6.25 + 20.0, red)
    stop = LightAhead("S", 8.0 + 6.25 + 0.2, red, kind="bus_stop")
    out = ob._lines_before_junctions((near, far, stop))
    assert out[0].distance_m == 8.0 and out[0].tls_id == "GS" and out[0].windows == red
    assert out[1] is far and out[2] is stop
    ob.junction = SimpleNamespace(ahead=None)          # inside the junction: the real line
    assert ob._lines_before_junctions((near,))[0] is near


def test_a_leader_crossing_in_front_in_the_junction_ahead_is_a_junction_stop_not_a_leader():
    """SUMO reports a vehicle crossing the bus's path inside the junction ahead as its leader at
    the conflict point (0.1 m + minGap for a bus waiting at the line): given to the MPC as a leader
    below the safe gap d_min = 4 m, every plan was infeasible (level-3 fallbacks while standing).
    It is a junction stop at the conflict point instead. One merging into the bus's exit lane is
    followed (its gap is behind its back: a stop there was infeasible for a bus braking for the
    red line behind the merge)."""
    import math
    from types import SimpleNamespace

    from sumo_eacc.cosim.junction import JunctionAhead
    from sumo_eacc.cosim.observe import Observer, Sensed

    links = {":A_1_0": [("AS_0",)], ":A_2_0": [("AE_0",)]}      # crossing to AS / merging into AE
    ob = object.__new__(Observer)
    ob.length, ob.min_gap = 12.0, 2.5
    ob.sim = SimpleNamespace(lane=SimpleNamespace(getLinks=lambda lane: links.get(lane, [])))
    ob.junction = SimpleNamespace(ahead=JunctionAhead("A", 0.1, ":A_0_0", "AE_0", 9.0))
    st = Sensed(vehicle_id="busN.3", time_s=291.8, edge="NA", lane="NA_0", lane_pos_m=295.9, route_index=0,
                route_pos_m=295.9, distance_m=295.9, speed_mps=0.0, accel_mps2=0.0, grade_rad=0.0,
                speed_limit_mps=13.89, stop_state=0, leader_id="car", leader_gap_m=2.6, leader_speed_mps=4.4)
    ob._link_leader_stop(st, ":A_1_0", "NA_0")
    assert st.leader_is_link and st.junction_reason == "link" and st.junction_vehicle == "car"
    assert st.junction_stop_m == pytest.approx(0.1) and st.junction_id == "A"
    # a nearer junction stop (a foe) is kept
    st2 = dataclasses_replace(st, junction_stop_m=0.0, junction_reason="foe", junction_vehicle="car2", leader_is_link=False)
    ob._link_leader_stop(st2, ":A_1_0", "NA_0")
    assert (st2.junction_stop_m, st2.junction_reason, st2.junction_vehicle) == (0.0, "foe", "car2")
    # merging into the exit lane, on the bus's own via lane, or after the junction: followed, no stop
    for lane in (":A_2_0", ":A_0_0", "AE_0"):
        st3 = dataclasses_replace(st, junction_stop_m=math.nan, junction_reason="", leader_is_link=False)
        ob._link_leader_stop(st3, lane, "NA_0")
        assert not st3.leader_is_link and math.isnan(st3.junction_stop_m), lane


def dataclasses_replace(obj, **kw):
    import dataclasses

    return dataclasses.replace(obj, **kw)
