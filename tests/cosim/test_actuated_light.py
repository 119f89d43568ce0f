"""An actuated light (netconvert --tls.default-type actuated, gap actuation with detectors): the
bus passes a green it can clear without stopping and stops at a red it cannot (issue 22 item 2).

Before, the SPaT reader guaranteed an actuated green only until getNextSwitch (often 0-1 s ahead
during extension), so must_stop_for planned a stop at a green line; now the green may last to
maxDur and the stop comes with the amber.
"""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

pytestmark = pytest.mark.sumo

NOD = """<nodes><node id="W" x="0" y="0"/><node id="A" x="400" y="0" type="traffic_light"/><node id="E" x="700" y="0"/>
<node id="N" x="400" y="300"/><node id="S" x="400" y="-300"/></nodes>"""
EDG = """<edges><edge id="WA" from="W" to="A" numLanes="1" speed="13.89"/><edge id="AE" from="A" to="E" numLanes="1" speed="13.89"/>
<edge id="NA" from="N" to="A" numLanes="1" speed="13.89"/><edge id="AS" from="A" to="S" numLanes="1" speed="13.89"/></edges>"""
ROU = """<routes>
  <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" maxSpeed="20" sigma="0"/>
  <vType id="car" vClass="passenger" sigma="0.5"/>
  <flow id="cross" type="car" begin="0" end="600" period="12" from="NA" to="AS"/>
  <flow id="bus" type="bus" begin="5" end="400" period="37" from="WA" to="AE" line="L"/>
</routes>"""


@pytest.mark.parametrize("controller", ["hmpc", "baseline"])
def test_actuated_light_passed_at_green_stopped_at_red(tmp_path, controller):
    import sumo

    for name, text in (("t.nod.xml", NOD), ("t.edg.xml", EDG), ("t.rou.xml", ROU)):
        (tmp_path / name).write_text(text)
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
                    "-o", "t.net.xml", "--tls.default-type", "actuated", "--no-turnarounds"],
                   cwd=tmp_path, check=True, capture_output=True)
    assert 'type="actuated"' in (tmp_path / "t.net.xml").read_text()
    (tmp_path / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                        '<route-files value="t.rou.xml"/></input></configuration>')
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", str(tmp_path / "t.sumocfg"), "--controller",
                        controller, "--buses", "all", "--until", "470", "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=1200)
    assert p.returncode == 0, p.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    assert s["n_buses"] >= 10 and s["route_completed"] is True
    assert s["red_light_violations"] == 0 and s["collisions"] == 0 and s["stalled_s"] == 0.0
    b = pd.read_parquet(out / "trace.parquet")
    b = b[b["role"] == "bus"]
    at_green = (b["speed_mps"] < 0.1) & b["next_tls_state"].astype(str).isin(["G", "g"]) & (b["next_tls_distance_m"] < 5)
    assert at_green.sum() == 0, "a bus stood at a green line"
    by_bus = b.groupby("vehicle_id")["ev_stop_at_red"].sum()
    assert (by_bus == 0).sum() >= 2, "some buses pass the green without stopping"
    # and some meet the red: they halt, or (the HMPC's green wave, since the amber after an
    # extendable green is no longer read as red, issue 20) come down to a crawl and cross when it
    # is green again; none crosses on red (red_light_violations above)
    met_red = b[b["next_tls_state"].astype(str).str[:1].isin(["r", "y"]) & (b["next_tls_distance_m"] < 30)
                & (b["speed_mps"] < 3.0)]["vehicle_id"].nunique()
    assert met_red >= 1, "and some meet the red"


def test_reader_bound_covers_the_green_a_bus_can_clear():
    """The share of green bus-time (within 300 m of the line) in which the planner may rely on the
    green lasting until the bus is through (tests/cosim/green_share.py). The guaranteed windows
    cover 11.2 % of it (unchanged: a gap-actuated green may end at its next decision); with the
    latest green end (cc52c63) 97.7 % -- before (e0cd368) the planner had only the guaranteed
    windows and planned no stop at 35.7 % of the green (where it could not stop comfortably)."""
    here = Path(__file__).resolve().parent
    p = subprocess.run([sys.executable, str(here / "green_share.py")], capture_output=True, text=True,
                       timeout=300, cwd=here.parents[1])
    assert p.returncode == 0, p.stderr[-2000:]
    r = json.loads(p.stdout.strip().splitlines()[-1])
    assert r["green_bus_steps"] > 200
    assert r["guaranteed_share"] <= r["bound_share"]
    assert r["bound_share"] >= 0.95 and r["no_stop_share"] >= 0.95, r
