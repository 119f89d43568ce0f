"""Closed loop in SUMO: every controlled bus completes its route, serves every stop and never
stands at a green light for nothing (``stalled_s == 0``), with and without the data directory.

These are the runs that showed the N = 8 stall (issue 15): the quick start stood 0.3 m before TS1
from t = 120 s on, the three city_grid buses covered 0.25 / 0.08 / 0.06 km in 400 s, and a bus on
a fresh netgenerate grid waited through a whole green.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.sumo


def run(tmp_path, *args, data=True, name="run"):
    out = tmp_path / name
    env = dict(os.environ)
    if not data:
        env["SUMO_EACC_DATA"] = "none"
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", *args, "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=1200, env=env)
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads((out / "summary.json").read_text())


def assert_live_and_complete(s, stops_per_bus):
    for b in s["buses"]:
        assert b["route_completed"] is True, (b["vehicle_id"], b["route_fraction"], b["route_end"])
        assert b["stalled_s"] == 0.0, (b["vehicle_id"], b.get("stalled_longest"))
        assert b["bus_stops_missed"] == 0 and b["bus_stops_served"] == stops_per_bus
        parts = b["trip_time_budget_s"]   # cosim.trip_time: every step in one part
        assert sum(parts.values()) == pytest.approx(b["trip_time_s"], abs=1e-6), parts
        assert parts["stalled"] == 0.0 and parts["moving"] > 0.0 and parts["bus_stop"] >= 10.0 * stops_per_bus
    assert s["collisions"] == 0 and s["red_light_violations"] == 0


@pytest.mark.parametrize("data", [True, pytest.param(False, marks=pytest.mark.slow)], ids=["data", "no-data"])
def test_corridor_hmpc_n8_completes_without_stalling(tmp_path, data):
    """With the data directory the lead replays the Denver cycle and holds at red lights; without
    it SUMO drives the lead and the bus loses it at BS2 (free driving on the green wave; marked
    slow: the fresh network below runs without the data directory in the default run)."""
    s = run(tmp_path, "paper_corridor", "--controller", "hmpc", "--horizon", "8", "--until", "1400", data=data)
    assert_live_and_complete(s, 3)
    assert s["fallbacks"]["total"] <= 0.001 * sum(b["trip_time_s"] for b in s["buses"]) / 0.2


def test_city_grid_all_buses_hmpc_complete_the_line(tmp_path):
    s = run(tmp_path, "city_grid", "--controller", "hmpc", "--buses", "all")
    assert s["n_buses"] == 3 and s["config"]["drive"] == "eco"   # the default driving style, recorded
    assert_live_and_complete(s, 5)


NOD = """<nodes>
  <node id="W" x="0" y="0" type="priority"/>
  <node id="A" x="250" y="0" type="traffic_light"/>
  <node id="B" x="500" y="0" type="traffic_light"/>
  <node id="E" x="750" y="0" type="priority"/>
  <node id="An" x="250" y="200" type="priority"/><node id="As" x="250" y="-200" type="priority"/>
  <node id="Bn" x="500" y="200" type="priority"/><node id="Bs" x="500" y="-200" type="priority"/>
</nodes>"""
EDG = """<edges>
  <edge id="WA" from="W" to="A" numLanes="1" speed="13.89"/><edge id="AB" from="A" to="B" numLanes="1" speed="13.89"/>
  <edge id="BE" from="B" to="E" numLanes="1" speed="13.89"/>
  <edge id="AnA" from="An" to="A" numLanes="1" speed="13.89"/><edge id="AAs" from="A" to="As" numLanes="1" speed="13.89"/>
  <edge id="BnB" from="Bn" to="B" numLanes="1" speed="13.89"/><edge id="BBs" from="B" to="Bs" numLanes="1" speed="13.89"/>
</edges>"""
ROU = """<routes>
  <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" maxSpeed="20" sigma="0"
         emissionClass="HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"/>
  <vType id="car" vClass="passenger" sigma="0.5"/>
  <vehicle id="bus0" type="bus" depart="{depart}" line="L1">
    <route edges="WA AB BE"/>
    <stop busStop="S1" duration="10"/><stop busStop="S2" duration="10"/>
  </vehicle>
  <flow id="cross" type="car" begin="0" end="300" period="20" from="AnA" to="AAs"/>
  <flow id="cross2" type="car" begin="5" end="300" period="25" from="BnB" to="BBs"/>
</routes>"""
ADD = """<additional>
  <busStop id="S1" lane="WA_0" startPos="120" endPos="145" lines="L1"/>
  <busStop id="S2" lane="AB_0" startPos="120" endPos="145" lines="L1"/>
</additional>"""


@pytest.mark.parametrize("depart", [0, 41])
def test_fresh_grid_made_in_the_test(tmp_path, depart):
    """Two fixed-time lights made by netconvert (its default program), two stops; different
    departures meet the lights in different phases."""
    import sumo

    d = tmp_path / "net"
    d.mkdir()
    (d / "t.nod.xml").write_text(NOD)
    (d / "t.edg.xml").write_text(EDG)
    (d / "t.rou.xml").write_text(ROU.format(depart=depart))
    (d / "t.add.xml").write_text(ADD)
    netconvert = Path(sumo.SUMO_HOME) / "bin" / "netconvert"
    subprocess.run([str(netconvert), "-n", "t.nod.xml", "-e", "t.edg.xml", "-o", "t.net.xml", "--no-turnarounds"],
                   cwd=d, check=True, capture_output=True)
    (d / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                 '<route-files value="t.rou.xml"/><additional-files value="t.add.xml"/>'
                                 '</input></configuration>')
    for data in (True, False):
        s = run(tmp_path, str(d / "t.sumocfg"), "--controller", "hmpc", "--bus", "bus0", "--until", "400",
                data=data, name=f"run-{data}")
        assert_live_and_complete(s, 2)


def test_green_wave_arrivals_need_no_emergency_brake(tmp_path):
    """The HMPC meets TS1 and TS3 of the SPaT corridor 0.5 s after their switch to green; the
    supervisor read SUMO's state of the step just ended (still red) and clamped the bus 4.3 m and
    6.3 m before the lines: two emergency brakes in a run with nothing else to attend to."""
    s = run(tmp_path, "paper_corridor_spat", "--controller", "hmpc", "--until", "200")
    assert s["emergency_brakes"] == 0 and s["red_light_violations"] == 0 and s["collisions"] == 0
