"""A SUMO teleport that takes the bus out of getIDList is a teleport, not a vanished bus (issue 22
item 4).

The scenario, made here: a car stands 60 s at a stop on the bus's first edge (time-to-teleport 5 s),
a 20 m car stands on the short second edge, so SUMO teleports the waiting bus off the network
(t = 24.2 s) and puts it back on the third edge 30 s later (getStartingTeleportIDList /
getEndingTeleportIDList). Before, the driver saw the bus leave getIDList without arriving, called
it "vanished (removed)", stopped recording it and counted no teleport.
"""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

pytestmark = pytest.mark.sumo

NOD = """<nodes><node id="W" x="0" y="0"/><node id="M" x="300" y="0"/><node id="E" x="330" y="0"/>
<node id="X" x="630" y="0"/></nodes>"""
EDG = """<edges><edge id="WM" from="W" to="M" numLanes="1" speed="13.89"/>
<edge id="ME" from="M" to="E" numLanes="1" speed="13.89"/><edge id="EX" from="E" to="X" numLanes="1" speed="13.89"/></edges>"""
ROU = """<routes>
  <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" maxSpeed="20" sigma="0"/>
  <vType id="car" vClass="passenger" sigma="0"/>
  <vType id="long" vClass="passenger" sigma="0" length="20"/>
  <vehicle id="blocker" type="car" depart="0" departPos="150"><route edges="WM ME EX"/>
    <stop lane="WM_0" endPos="160" duration="60"/></vehicle>
  <vehicle id="blocker2" type="long" depart="0" departPos="22"><route edges="ME EX"/>
    <stop lane="ME_0" endPos="24" duration="60"/></vehicle>
  <vehicle id="bus0" type="bus" depart="1" line="L1"><route edges="WM ME EX"/></vehicle>
</routes>"""


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    import sumo

    d = tmp_path_factory.mktemp("teleport")
    for name, text in (("t.nod.xml", NOD), ("t.edg.xml", EDG), ("t.rou.xml", ROU)):
        (d / name).write_text(text)
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
                    "-o", "t.net.xml"], cwd=d, check=True, capture_output=True)
    (d / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/><route-files value="t.rou.xml"/>'
                                 '</input><processing><time-to-teleport value="5"/></processing></configuration>')
    return d


@pytest.mark.parametrize("controller", ["sumo", "baseline"])
def test_teleport_off_the_network_is_counted_once_and_not_vanished(scenario, controller, tmp_path):
    out = tmp_path / controller
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", str(scenario / "t.sumocfg"), "--controller",
                        controller, "--bus", "bus0", "--until", "200", "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    assert s["teleports"] == 1 and s["events"]["teleports"] == 1
    assert s["vanished"] == 0 and s["events"]["bus_removed"] == 0
    (bus,) = s["buses"]
    assert bus["route_end"] == "arrived"          # it arrived at the end of its route ...
    assert s["route_completed"] is False          # ... but a teleported trip is not a completed one
    tr = pd.read_parquet(out / "trace.parquet")
    b = tr[tr["vehicle_id"] == "bus0"].sort_values("time_s")
    t = b["time_s"].to_numpy()
    gap = t[1:] - t[:-1]
    assert gap.max() > 20.0                        # off the network (in SUMO's teleport) ...
    after = b[b["time_s"] > t[1:][gap.argmax()] - 1e-9]
    assert (after["edge"] == "EX").all() and len(after) > 50   # ... and recorded again when back
    assert int(b["ev_teleport"].sum()) == 1 and int(b["ev_arrived"].iloc[-1]) == 1
    assert int(b["ev_red_light"].sum()) == 0
    notes = (out / "notes.txt").read_text()
    assert "vanished" not in notes and "teleport" in notes
