"""A peer run through the plugin reproduces plain SUMO (issue 22): for ``--controller sumo`` the
stops served, the dwell at each stop and the arrival time of every bus equal those of the same
scenario run with plain libsumo (no plugin), on networks/city_grid (``--buses all``) and on the
actuated-light scenario of test_actuated_light.py (as it is, and with a ``parking="1"`` stop after
the light, 20 s dwell, for every bus of the flow).

The plugin only reads SUMO (and sets the emission class the HBEFA4 fuel column uses) and puts the
bus in a copy of its vType limited to the engine's full-load acceleration (``cosim.peers``; the
reference run below loads the same copy and switches each bus to it when it departs): nothing
else it does may change how SUMO drives a passive peer. Before the parking-stop fix (e0cd368) the monitor
declared a parked bus's stop missed and the driver deleted it, cutting the dwell to ~0.2 s.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

import test_actuated_light as actuated

pytestmark = pytest.mark.sumo

ROOT = Path(__file__).resolve().parents[2]
DT = 0.2

#: plain libsumo: SUMO's own run of the configuration (step length and seed as the plugin's);
#: per bus: the stops it stood at (getStopState bit 0) in order, the time it stood at each, arrival
REFERENCE = r"""
import json, sys, libsumo as ls
cfg, until, adds = sys.argv[1], float(sys.argv[2]), sys.argv[3]
ls.start(["sumo", "-c", cfg, "--step-length", "0.2", "--seed", "42", "--no-step-log", "true",
          "--no-warnings", "true", "--additional-files", adds])
buses, stood, arrival, served = set(), {}, {}, {}
t = 0.0
while ls.simulation.getMinExpectedNumber() > 0 and t < until - 1e-9:
    ls.simulationStep(); t = round(ls.simulation.getTime(), 3)
    for v in ls.simulation.getDepartedIDList():
        if ls.vehicle.getVehicleClass(v) == "bus":
            buses.add(v)
            ls.vehicle.setType(v, ls.vehicle.getTypeID(v) + "@engine")
    for v in ls.simulation.getArrivedIDList():
        if v in buses:
            arrival[v] = t
    ids = set(ls.vehicle.getIDList())
    for v in sorted(buses - set(arrival)):
        if v in ids and ls.vehicle.getStopState(v) & 1:
            sid = ls.vehicle.getStops(v, 1)[0].stoppingPlaceID
            stood.setdefault(v, {})
            stood[v][sid] = round(stood[v].get(sid, 0.0) + 0.2, 3)
            served.setdefault(v, [])
            if sid not in served[v]:
                served[v].append(sid)
ls.close()
print(json.dumps({"buses": sorted(buses), "stood": stood, "arrival": arrival, "served": served}))
"""

STOP_ADD = """<additional><busStop id="S" lane="AE_0" startPos="150" endPos="180" lines="L"/></additional>"""


def _actuated(d: Path, with_stop: bool) -> Path:
    import sumo

    rou = actuated.ROU
    if with_stop:
        rou = rou.replace('line="L"/>', 'line="L"><stop busStop="S" duration="20" parking="1"/></flow>')
        assert "<stop " in rou
        (d / "t.add.xml").write_text(STOP_ADD)
    for name, text in (("t.nod.xml", actuated.NOD), ("t.edg.xml", actuated.EDG), ("t.rou.xml", rou)):
        (d / name).write_text(text)
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
                    "-o", "t.net.xml", "--tls.default-type", "actuated", "--no-turnarounds"],
                   cwd=d, check=True, capture_output=True)
    add = '<additional-files value="t.add.xml"/>' if with_stop else ""
    (d / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                 f'<route-files value="t.rou.xml"/>{add}</input></configuration>')
    return d / "t.sumocfg"


def _plain(cfg: Path, until: float, tmp: Path) -> dict:
    """The reference run, with the configuration's additional files plus the sumo peer's vTypes."""
    import xml.etree.ElementTree as ET

    from sumo_eacc.cosim.peers import make_peer
    from sumo_eacc.scenario import load_scenario

    el = ET.parse(cfg).getroot().find("input/additional-files")
    adds = [str((cfg.parent / a).resolve()) for a in (el.get("value", "") if el is not None else "").split(",") if a]
    vtypes = tmp / "peer_vtypes.add.xml"
    vtypes.write_text(make_peer("sumo").sumo_additional(load_scenario(str(cfg))))
    p = subprocess.run([sys.executable, "-c", REFERENCE, str(cfg), str(until), ",".join(adds + [str(vtypes)])],
                       capture_output=True, text=True, timeout=300, check=True)
    return json.loads(p.stdout.strip().splitlines()[-1])


def _plugin(cfg: str, until: float, out: Path) -> dict:
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", cfg, "--controller", "sumo", "--buses", "all",
                        "--until", str(until), "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=900, cwd=ROOT)
    assert p.returncode == 0, p.stderr[-2000:]
    s = json.loads((out / "summary.json").read_text())
    tr = pd.read_parquet(out / "trace.parquet")
    bus = tr[tr["role"] == "bus"]
    # SUMO holds the bus at its stop while dwell_remaining_s > 0 (observe.py)
    at_stop = bus[bus["dwell_remaining_s"] > 0]
    stood: dict = {}
    for (vid, sid), n in at_stop.groupby(["vehicle_id", "stop_id"]).size().items():
        stood.setdefault(vid, {})[sid] = round(n * DT, 3)
    return {"buses": sorted(b["vehicle_id"] for b in s["buses"]), "stood": stood,
            "arrival": {b["vehicle_id"]: b["arrival_s"] for b in s["buses"] if b["arrival_s"] is not None},
            "served": {b["vehicle_id"]: b["served_stops"] for b in s["buses"] if b["served_stops"]},
            "summary": s}


def _same(ref: dict, got: dict) -> None:
    assert got["buses"] == ref["buses"]
    assert got["served"] == ref["served"]
    assert got["arrival"].keys() == ref["arrival"].keys()
    for vid, t in ref["arrival"].items():
        assert got["arrival"][vid] == pytest.approx(t, abs=1e-6), vid
    assert got["stood"].keys() == ref["stood"].keys()
    for vid, stops in ref["stood"].items():
        assert got["stood"][vid].keys() == stops.keys(), vid
        for sid, t in stops.items():
            assert got["stood"][vid][sid] == pytest.approx(t, abs=DT + 1e-6), (vid, sid)
    s = got["summary"]
    assert s["bus_stops_missed"] == 0 and s["vanished"] == 0 and s["teleports"] == 0


def test_sumo_peer_equals_plain_sumo_on_city_grid(tmp_path):
    until = 600.0   # every bus of line L1 has arrived by ~391 s
    ref = _plain(ROOT / "networks" / "city_grid" / "city_grid.sumocfg", until, tmp_path)
    assert len(ref["arrival"]) == 3 and all(len(v) == 5 for v in ref["served"].values())
    _same(ref, _plugin("city_grid", until, tmp_path / "grid"))


@pytest.mark.parametrize("with_stop", [False, True], ids=["as-is", "parking-stop"])
def test_sumo_peer_equals_plain_sumo_at_the_actuated_light(tmp_path, with_stop):
    until = 470.0
    cfg = _actuated(tmp_path, with_stop)
    ref = _plain(cfg, until, tmp_path)
    assert len(ref["arrival"]) >= 10
    if with_stop:
        assert len(ref["served"]) == len(ref["buses"]) and all(v["S"] >= 19.8 for v in ref["stood"].values())
    got = _plugin(str(cfg), until, tmp_path / "out")
    _same(ref, got)
