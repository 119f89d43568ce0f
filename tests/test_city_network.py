"""The real-city example networks/berlin/ (issue 19, item 1): built from OpenStreetMap by
tools/build_city.py with netconvert, ptlines2flows.py and randomTrips.py.

Static checks on the shipped files, a 60 s run in plain libsumo (in a subprocess: libsumo holds
one simulation per process), and (slow) the byte-for-byte rebuild from the raw OSM extract.
"""

from __future__ import annotations

import gzip
import json
import subprocess
import sys
import textwrap
import tomllib
import xml.etree.ElementTree as ET
from functools import lru_cache
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
FOLDER = REPO / "networks" / "berlin"


@lru_cache(maxsize=None)
def scenario() -> dict:
    with open(FOLDER / "scenario.toml", "rb") as fh:
        return tomllib.load(fh)


@lru_cache(maxsize=None)
def cfg() -> dict[str, list[Path]]:
    root = ET.parse(FOLDER / scenario()["scenario"]["sumocfg"]).getroot()
    out = {}
    for key in ("net-file", "route-files", "additional-files"):
        el = root.find(f"input/{key}")
        out[key] = [FOLDER / v.strip() for v in el.get("value").split(",") if v.strip()]
    return out


def parse(path: Path) -> ET.Element:
    with open(path, "rb") as fh:
        data = fh.read()
    return ET.fromstring(gzip.decompress(data) if data[:2] == b"\x1f\x8b" else data)


@lru_cache(maxsize=None)
def net():
    import sumolib

    return sumolib.net.readNet(str(cfg()["net-file"][0]), withPrograms=True)


@lru_cache(maxsize=None)
def lines() -> dict[str, dict]:
    """flow id -> dict(line, type, begin, edges, stops)."""
    root = parse(FOLDER / "berlin_pt.rou.xml")
    routes = {r.get("id"): r for r in root.iter("route")}
    out = {}
    for f in root.iter("flow"):
        r = routes[f.get("route")]
        out[f.get("id")] = dict(line=f.get("line"), type=f.get("type"), begin=float(f.get("begin")),
                                edges=r.get("edges").split(),
                                stops=[s.get("busStop") for s in r.iter("stop")])
    return out


@lru_cache(maxsize=None)
def stops() -> dict[str, dict]:
    return {s.get("id"): dict(lane=s.get("lane"), start=float(s.get("startPos")), end=float(s.get("endPos")))
            for f in cfg()["additional-files"] for s in parse(f).iter("busStop")}


def route_lights(edges: list[str]) -> list[str]:
    n, out = net(), []
    for a, b in zip(edges, edges[1:]):
        conns = n.getEdge(a).getOutgoing().get(n.getEdge(b), [])
        assert conns, f"route edges {a} -> {b} are not connected"
        for tl in sorted({c.getTLSID() for c in conns if c.getTLSID()}):
            if not out or out[-1] != tl:
                out.append(tl)
    return out


def test_files_small_gzipped_and_attributed():
    files = [p for p in FOLDER.iterdir() if p.is_file()]
    assert sum(p.stat().st_size for p in files) < 3_000_000
    assert cfg()["net-file"][0].name.endswith(".net.xml.gz")
    with open(cfg()["net-file"][0], "rb") as fh:
        assert fh.read(2) == b"\x1f\x8b"
    for group in cfg().values():
        for f in group:
            assert f.is_file(), f
    readme = (FOLDER / "README.md").read_text(encoding="utf-8")
    assert "OpenStreetMap contributors" in readme and "Open Database License" in readme


def test_lanes_wide_enough_for_a_bus():
    """No lane that buses or cars use is narrower than tools/build_city.py MIN_LANE_WIDTH_M: OSM's
    width=3.2 on two-way Friedrichstraße made two 1.6 m lanes 1.6 m apart, where a 2.55 m bus and
    the cars of the other direction overlapped (junction collisions with SUMO's own driver too)."""
    sys.path.insert(0, str(REPO / "tools"))
    import build_city

    narrow = [(e.getID(), lane.getWidth()) for e in net().getEdges() for lane in e.getLanes()
              if lane.getWidth() < build_city.MIN_LANE_WIDTH_M - 1e-9
              and (lane.allows("bus") or lane.allows("passenger"))]
    assert narrow == []
    assert build_city.MIN_LANE_WIDTH_M >= 2.55 + 2 * 0.2


def test_scenario_and_sumocfg_conventions():
    sc = scenario()
    s = sc["scenario"]
    assert s["name"] == "berlin" and s["description"]
    assert isinstance(s["until_s"], int) and s["until_s"] >= 1800
    root = ET.parse(FOLDER / s["sumocfg"]).getroot()
    assert root.find("time/step-length").get("value") == "0.2"
    assert root.find("processing/step-method.ballistic").get("value") == "true"
    assert root.find("processing/collision.action").get("value") == "warn"
    assert root.find("random_number/seed").get("value") == "42"
    assert root.find("report/no-step-log").get("value") == "true"
    assert float(root.find("time/end").get("value")) >= s["until_s"]
    assert root.find("output") is None
    # the default bus: a flow of the shipped lines, [expect] = its lights and stops
    (fid,) = sc["bus"]["ids"]
    assert fid in lines()
    assert sc["expect"]["bus_stops"] == lines()[fid]["stops"]
    assert sc["expect"]["lights"] == route_lights(lines()[fid]["edges"])
    # sumo-eacc checks [expect] on the first controlled bus to depart (also with --buses all)
    assert lines()[fid]["begin"] == min(x["begin"] for x in lines().values())


def test_lights_actuated_as_netconvert_makes_them():
    tls = net().getTrafficLights()
    assert len(tls) >= 20
    for t in tls:
        progs = list(t.getPrograms().values())
        assert progs and all(p.getType() == "actuated" for p in progs), t.getID()
    # flat: the extract has no usable elevation (tools/build_city.py ELEVATION)
    assert {nd.getCoord3D()[2] for nd in net().getNodes()} == {0.0}


def test_bus_lines_flows_with_their_stops():
    ls = lines()
    assert len(ls) >= 8 and len({x["line"].split(":")[0] for x in ls.values()}) >= 5
    root = parse(FOLDER / "berlin_pt.rou.xml")
    bus = [vt for vt in root.iter("vType") if vt.get("id") == "bus"]
    assert len(bus) == 1 and bus[0].get("vClass") == "bus" and float(bus[0].get("length")) == 12
    assert bus[0].get("emissionClass") == "HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"
    n, st = net(), stops()
    flows = {f.get("id"): f for f in root.iter("flow")}
    for fid, x in ls.items():
        assert x["type"] == "bus" and x["line"], fid
        assert flows[fid].get("departSpeed") == "0", fid   # from standstill at the first stop
        assert len(x["stops"]) >= 2, fid
        idx = []
        for sid in x["stops"]:
            assert sid in st, (fid, sid)
            lane = n.getLane(st[sid]["lane"])
            assert 0 <= st[sid]["start"] < st[sid]["end"] <= lane.getLength() + 1e-6
            assert lane.allows("bus")
            idx.append(x["edges"].index(lane.getEdge().getID()))
        assert idx == sorted(idx), f"{fid}: stops not in route order"
        route_lights(x["edges"])   # connected
    assert not [s for s in root.iter("stop") if s.get("jump")], "no teleporting jump stops"
    # a real line with >= 5 stops through >= 3 signalized junctions (issue 19): line 147
    best = max(ls.values(), key=lambda x: (len(x["stops"]), len(route_lights(x["edges"]))))
    assert len(best["stops"]) >= 8 and len(route_lights(best["edges"])) >= 5, best["line"]
    rich = [f for f, x in ls.items() if len(x["stops"]) >= 5 and len(route_lights(x["edges"])) >= 3]
    assert len(rich) >= 4, rich


def test_background_traffic():
    trips = list(parse(FOLDER / "background.trips.xml.gz").iter("trip"))
    assert len(trips) > 500
    assert len({t.get("id") for t in trips}) == len(trips)


RUNNER = textwrap.dedent(
    """
    import json, sys, libsumo as ts
    ts.start(["sumo", "-c", sys.argv[1], "--no-warnings", "true", "--end", "61"])
    tc = ts.constants
    res = dict(departed=[], collisions=0, teleports=0, stops={}, lines={}, tls_types=set(), running_buses=0)
    for tl in ts.trafficlight.getIDList():
        for logic in ts.trafficlight.getAllProgramLogics(tl):
            res["tls_types"].add(logic.type)
    while ts.simulation.getTime() < 60:
        ts.simulationStep()
        res["collisions"] += ts.simulation.getCollidingVehiclesNumber()
        res["teleports"] += ts.simulation.getStartingTeleportNumber()
        for v in ts.simulation.getDepartedIDList():
            if ts.vehicle.getVehicleClass(v) == "bus":
                res["departed"].append(v)
                res["lines"][v] = ts.vehicle.getLine(v)
                res["stops"][v] = [s.stoppingPlaceID for s in ts.vehicle.getStops(v, 100)]
    res["running_buses"] = sum(ts.vehicle.getVehicleClass(v) == "bus" for v in ts.vehicle.getIDList())
    res["n_tls"] = len(ts.trafficlight.getIDList())
    res["n_stops"] = len(ts.busstop.getIDList())
    res["tls_types"] = sorted(res["tls_types"]) == [tc.TRAFFICLIGHT_TYPE_ACTUATED]
    ts.close()
    print("RESULT " + json.dumps(res))
    """
)


@pytest.mark.sumo
def test_loads_and_runs_60s_in_libsumo():
    pytest.importorskip("libsumo")
    proc = subprocess.run([sys.executable, "-c", RUNNER, str(FOLDER / scenario()["scenario"]["sumocfg"])],
                          cwd=FOLDER, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    res = json.loads([ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")][-1][7:])
    fid = scenario()["bus"]["ids"][0]
    assert f"{fid}.0" in res["departed"], res["departed"]
    first = f"{fid}.0"
    assert res["lines"][first] == lines()[fid]["line"]
    assert res["stops"][first] == scenario()["expect"]["bus_stops"]
    assert res["running_buses"] >= 2
    assert res["tls_types"] is True and res["n_tls"] == len(net().getTrafficLights())
    assert res["n_stops"] == len(stops())
    assert res["collisions"] == 0 and res["teleports"] == 0, res


@pytest.mark.slow
def test_build_script_reproduces_shipped_files(tmp_path):
    sys.path.insert(0, str(REPO / "tools"))
    import build_city

    try:
        osm = build_city.find_osm(None)
    except SystemExit as exc:
        pytest.skip(f"raw OSM extract not available: {exc}")
    if build_city.sha256(osm) != build_city.OSM_SHA256:
        pytest.skip(f"{osm} is not the documented extract")
    proc = subprocess.run([sys.executable, str(REPO / "tools" / "build_city.py"), "--osm", str(osm),
                           "--out", str(tmp_path / "berlin")], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    built = sorted(p.name for p in (tmp_path / "berlin").iterdir())
    assert built == sorted(p.name for p in FOLDER.iterdir() if p.is_file())
    for f in built:
        assert (tmp_path / "berlin" / f).read_bytes() == (FOLDER / f).read_bytes(), f
