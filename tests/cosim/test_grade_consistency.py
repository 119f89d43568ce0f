"""The grade the MPC plans with is the grade the fuel accounting counts with (issue 16, item 3).

SUMO reports a vehicle's slope as the chord from its back to its front (``vehicle.getSlope``), a
bus-length moving average of the road; the controller used the grade of the 5 m segment under the
front, one step earlier than the accounting's row. At a crest the two differed by up to 2 % grade,
so a glide the MPC planned with the engine off needed ~2 kN of traction in the trace
(``engine_off_traction_steps`` 20-31 on paper_corridor_spat at 026b753). Here: a hill made in the
test, checked open loop (observer vs getSlope) and closed loop (engine-off steps that need
traction under 0.5 %).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from sumo_eacc.cosim.accounting import step_mean_grade
from sumo_eacc.cosim.observe import RouteProfile

NOD = """<nodes>
  <node id="W" x="0" y="0" z="0"/>
  <node id="H1" x="300" y="0" z="9"/>
  <node id="H2" x="420" y="0" z="9"/>
  <node id="E" x="800" y="0" z="-2"/>
</nodes>"""
EDG = """<edges>
  <edge id="up" from="W" to="H1" numLanes="1" speed="13.89"/>
  <edge id="top" from="H1" to="H2" numLanes="1" speed="13.89"/>
  <edge id="down" from="H2" to="E" numLanes="1" speed="13.89"/>
</edges>"""
ROU = """<routes>
  <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" maxSpeed="20" sigma="0"
         emissionClass="HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"/>
  <vehicle id="bus0" type="bus" depart="0" line="L1"><route edges="up top down"/></vehicle>
</routes>"""
CFG = """<configuration><input><net-file value="hill.net.xml"/><route-files value="hill.rou.xml"/></input>
  <time><step-length value="0.2"/><end value="300"/></time></configuration>"""


@pytest.fixture(scope="module")
def hill(tmp_path_factory):
    d = tmp_path_factory.mktemp("hill")
    (d / "hill.nod.xml").write_text(NOD)
    (d / "hill.edg.xml").write_text(EDG)
    (d / "hill.rou.xml").write_text(ROU)
    (d / "hill.sumocfg").write_text(CFG)
    import sumo
    netconvert = str(Path(sumo.SUMO_HOME) / "bin" / "netconvert")
    subprocess.run([netconvert, "-n", str(d / "hill.nod.xml"), "-e", str(d / "hill.edg.xml"),
                    "-o", str(d / "hill.net.xml"), "--no-turnarounds"], check=True, capture_output=True)
    return d


def test_chord_grade_of_a_profile():
    s = np.array([0.0, 10.0, 20.0, 30.0])
    z = np.array([0.0, 0.0, 1.0, 1.0])  # 10 % up between 10 m and 20 m
    prof = RouteProfile(("e",), np.zeros(1), np.array([30.0]), s, np.array([0.0, 0.1, 0.0, 0.0]),
                        np.full(4, 10.0), z)
    g = prof.chord_grade_rad(np.array([10.0, 15.0, 20.0, 22.0, 32.0]), 12.0)
    # front at 15, back at 3: rise 0.5 m over 12 m; front 22, back 10: 1 m over 12 m; at 32 the
    # back (20) is past the ramp
    assert g[0] == pytest.approx(0.0, abs=1e-12)
    assert g[1] == pytest.approx(math.atan(0.5 / 12.0))
    assert g[3] == pytest.approx(math.atan(1.0 / 12.0))
    assert g[4] == pytest.approx(0.0, abs=1e-12)


def test_step_mean_grade():
    assert step_mean_grade(np.array([0.0, 0.02, 0.04])).tolist() == pytest.approx([0.0, 0.01, 0.03])
    assert step_mean_grade(np.array([0.05])).tolist() == [0.05]


PROBE = textwrap.dedent("""
    import json, sys
    import libsumo as t
    import numpy as np
    from sumo_eacc.cosim.observe import Observer, NetworkCache, ObserverConfig
    t.start(["sumo", "-c", sys.argv[1], "--no-step-log", "true"])
    t.simulationStep()
    t.vehicle.setSpeedMode("bus0", 0)
    cache = NetworkCache(t)
    ob = Observer(t, "bus0", cache, ObserverConfig())
    worst, n = 0.0, 0
    for k in range(600):
        t.vehicle.setSpeed("bus0", 8.0)
        t.simulationStep()
        if "bus0" not in t.vehicle.getIDList():
            break
        obs, st = ob.observe(t.simulation.getTime())
        if t.vehicle.getLanePosition("bus0") < 12.5 and t.vehicle.getRoadID("bus0") == "up":
            continue  # the back still behind the route start
        planned = float(obs.grade_at(np.array([0.0]))[0])
        worst = max(worst, abs(planned - np.radians(t.vehicle.getSlope("bus0"))))
        n += 1
    t.close()
    print(json.dumps({"worst_rad": worst, "n": n}))
""")


@pytest.mark.sumo
def test_planned_grade_is_sumos_slope(hill):
    """Open loop, constant speed over the crest: the grade the observer hands the MPC at the bus
    is SUMO's getSlope (the 5 m elevation samples leave < 0.1 % grade; the old code: 2 %)."""
    p = subprocess.run([sys.executable, "-c", PROBE, str(hill / "hill.sumocfg")], capture_output=True,
                       text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["n"] > 300
    assert r["worst_rad"] < 1e-3, r


@pytest.mark.sumo
def test_engine_off_glides_over_a_crest_need_no_traction(hill, tmp_path):
    out = tmp_path / "run"
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", str(hill / "hill.sumocfg"), "--controller", "hmpc",
                        "--quiet", "--out", str(out)], capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    assert s["buses"][0]["route_completed"] is True
    assert s["engine_off_steps"] > 50  # it does glide down the hill
    assert s["engine_off_traction_steps"] <= 0.005 * s["engine_off_steps"], (
        s["engine_off_traction_steps"], s["engine_off_steps"])
