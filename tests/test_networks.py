"""The committed networks and scenarios of issue #4 (networks/*/): schema, files, lights, stops,
geometry, and a short SUMO run of each in a subprocess (libsumo holds one simulation per
process, so none is ever started inside the pytest process)."""

from __future__ import annotations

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
NETWORKS = REPO / "networks"
FOLDERS = sorted(p.parent.name for p in NETWORKS.glob("*/scenario.toml"))
EXPECTED = {"paper_corridor", "following_straight", "city_grid"}


def test_all_networks_present():
    assert EXPECTED <= set(FOLDERS)


# ---------------------------------------------------------------------------------------------
# helpers (pure XML / sumolib, no simulation)
# ---------------------------------------------------------------------------------------------
@lru_cache(maxsize=None)
def scenario(name: str) -> dict:
    with open(NETWORKS / name / "scenario.toml", "rb") as fh:
        return tomllib.load(fh)


def cfg_files(name: str) -> dict[str, list[Path]]:
    folder = NETWORKS / name
    root = ET.parse(folder / scenario(name)["scenario"]["sumocfg"]).getroot()
    out: dict[str, list[Path]] = {}
    for key in ("net-file", "route-files", "additional-files"):
        el = root.find(f"input/{key}")
        out[key] = [] if el is None else [folder / v.strip() for v in el.get("value").split(",") if v.strip()]
    return out


@lru_cache(maxsize=None)
def net(name: str):
    import sumolib

    return sumolib.net.readNet(str(cfg_files(name)["net-file"][0]), withPrograms=True)


@lru_cache(maxsize=None)
def demand(name: str) -> tuple[dict, dict]:
    """(route id -> edges, vehicle id -> dict(route edges, stops, line, type, depart))."""
    routes, vehicles = {}, {}
    for f in cfg_files(name)["route-files"]:
        root = ET.parse(f).getroot()
        for r in root.iter("route"):
            if r.get("id"):
                routes[r.get("id")] = r.get("edges").split()
        for v in root.iter("vehicle"):
            inner = v.find("route")
            edges = inner.get("edges").split() if inner is not None else routes[v.get("route")]
            vehicles[v.get("id")] = dict(
                edges=edges,
                stops=[s.get("busStop") for s in v.findall("stop")],
                durations=[float(s.get("duration", "0")) for s in v.findall("stop")],
                line=v.get("line", ""),
                type=v.get("type"),
                depart=float(v.get("depart")),
            )
    return routes, vehicles


@lru_cache(maxsize=None)
def bus_stops(name: str) -> dict[str, dict]:
    out = {}
    for f in cfg_files(name)["additional-files"]:
        for bs in ET.parse(f).getroot().iter("busStop"):
            out[bs.get("id")] = dict(lane=bs.get("lane"), start=float(bs.get("startPos")), end=float(bs.get("endPos")))
    return out


def route_tls(name: str, edges: list[str]) -> list[str]:
    """TLS ids controlling the connections between consecutive route edges, in route order."""
    n = net(name)
    out = []
    for a, b in zip(edges, edges[1:]):
        conns = n.getEdge(a).getOutgoing().get(n.getEdge(b), [])
        assert conns, f"{name}: route edges {a} -> {b} are not connected"
        tls = {c.getTLSID() for c in conns if c.getTLSID()}
        out.extend(sorted(tls))
    return out


def route_length(name: str, edges: list[str]) -> float:
    return sum(net(name).getEdge(e).getLength() for e in edges)


# ---------------------------------------------------------------------------------------------
# static checks
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", FOLDERS)
def test_scenario_schema(name):
    sc = scenario(name)
    s = sc["scenario"]
    assert s["name"] == name
    assert isinstance(s["description"], str) and s["description"]
    assert (NETWORKS / name / s["sumocfg"]).is_file()
    assert isinstance(s["until_s"], int) and s["until_s"] > 0
    assert isinstance(sc["bus"]["ids"], list) and sc["bus"]["ids"]
    assert isinstance(sc["bus"]["line"], str)
    if "lead" in sc:
        assert isinstance(sc["lead"]["id"], str) and sc["lead"]["id"]
        assert sc["lead"]["profile"].endswith(".csv") and not Path(sc["lead"]["profile"]).is_absolute()
    assert isinstance(sc["expect"]["lights"], list)
    assert isinstance(sc["expect"]["bus_stops"], list)
    if "controller" in sc:
        assert isinstance(sc["controller"], dict)


@pytest.mark.parametrize("name", FOLDERS)
def test_sumocfg_and_referenced_files(name):
    files = cfg_files(name)
    assert len(files["net-file"]) == 1
    assert files["route-files"]
    for group in files.values():
        for f in group:
            assert f.is_file(), f
    root = ET.parse(NETWORKS / name / scenario(name)["scenario"]["sumocfg"]).getroot()
    assert root.find("time/step-length").get("value") == "0.2"
    assert root.find("processing/step-method.ballistic").get("value") == "true"
    assert root.find("processing/collision.action").get("value") == "warn"
    assert root.find("random_number/seed") is not None
    assert root.find("report/no-step-log").get("value") == "true"
    assert float(root.find("time/end").get("value")) >= scenario(name)["scenario"]["until_s"]
    assert root.find("output") is None, "no outputs by default"


@pytest.mark.parametrize("name", FOLDERS)
def test_vehicles(name):
    sc = scenario(name)
    _, veh = demand(name)
    for bid in sc["bus"]["ids"]:
        assert bid in veh, bid
        assert veh[bid]["type"] == "bus"
        if sc["bus"]["line"]:
            assert veh[bid]["line"] == sc["bus"]["line"]
    if "lead" in sc:
        lead = veh[sc["lead"]["id"]]
        assert lead["type"] == "lead_car"
        bus = veh[sc["bus"]["ids"][0]]
        assert lead["depart"] == 0 and 2 <= bus["depart"] - lead["depart"] <= 5
        # the lead drives the whole bus route (and beyond)
        assert lead["edges"][: len(bus["edges"])] == bus["edges"]
    # the bus vType as the controller expects it
    for f in cfg_files(name)["route-files"]:
        for vt in ET.parse(f).getroot().iter("vType"):
            if vt.get("id") == "bus":
                assert vt.get("vClass") == "bus"
                assert float(vt.get("length")) == 12 and float(vt.get("minGap")) == 2.5
                assert float(vt.get("emergencyDecel")) == 7 and float(vt.get("maxSpeed")) == 20
                assert vt.get("emissionClass") == "HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"


@pytest.mark.parametrize("name", FOLDERS)
def test_lights_on_route_fixed_time_distinct_offsets(name):
    sc = scenario(name)
    _, veh = demand(name)
    n = net(name)
    expect = sc["expect"]["lights"]
    offsets = []
    for tid in expect:
        tls = n.getTLS(tid)
        progs = list(tls.getPrograms().values())
        assert progs, tid
        assert all(p.getType() == "static" for p in progs), tid
        offsets.append(float(progs[0].getOffset()))
    assert len(set(offsets)) == len(offsets), f"offsets not distinct: {dict(zip(expect, offsets))}"
    for bid in sc["bus"]["ids"]:
        on_route = route_tls(name, veh[bid]["edges"])
        assert set(expect) <= set(on_route), (bid, on_route)
    if not expect:
        assert not route_tls(name, veh[sc["bus"]["ids"][0]]["edges"])


@pytest.mark.parametrize("name", FOLDERS)
def test_bus_stops_on_route(name):
    sc = scenario(name)
    _, veh = demand(name)
    stops = bus_stops(name)
    n = net(name)
    for sid in sc["expect"]["bus_stops"]:
        assert sid in stops, sid
        lane = n.getLane(stops[sid]["lane"])
        assert 0 <= stops[sid]["start"] < stops[sid]["end"] <= lane.getLength()
        assert 20 <= stops[sid]["end"] - stops[sid]["start"] <= 30
    for bid in sc["bus"]["ids"]:
        v = veh[bid]
        assert v["stops"] == sc["expect"]["bus_stops"], bid
        stop_edges = [stops[s]["lane"].rsplit("_", 1)[0] for s in v["stops"]]
        idx = [v["edges"].index(e) for e in stop_edges]
        assert idx == sorted(idx), "stops in route order"
        if "controller" in sc and "dwell_s" in sc["controller"]:
            assert all(d == sc["controller"]["dwell_s"] for d in v["durations"])


def test_corridor_layout():
    name = "paper_corridor"
    _, veh = demand(name)
    edges = veh["bus"]["edges"]
    length = route_length(name, edges)
    assert 2400 <= length <= 2700, length
    # order along the route: TS1, BS2, TS3, BS4, TS5, BS6, then >= 100 m to the end
    n = net(name)
    pos, cum = {}, 0.0
    stops = bus_stops(name)
    by_edge = {v["lane"].rsplit("_", 1)[0]: (k, v) for k, v in stops.items()}
    for a, b in zip(edges, edges[1:] + [None]):
        e = n.getEdge(a)
        if a in by_edge:
            pos[by_edge[a][0]] = cum + by_edge[a][1]["end"]
        cum += e.getLength()
        if b is not None:
            for t in route_tls(name, [a, b]):
                pos[t] = cum
    order = sorted(pos, key=pos.get)
    assert order == ["TS1", "BS2", "TS3", "BS4", "TS5", "BS6"], pos
    gaps = [pos[b] - pos[a] for a, b in zip(order, order[1:])]
    assert all(250 <= g <= 550 for g in gaps), gaps
    assert length - pos["BS6"] >= 100
    # real junctions: each light has side streets
    for t in ("TS1", "TS3", "TS5"):
        assert len(n.getNode(t).getIncoming()) >= 4
    # grade somewhere, within +-3 %
    zs = [nd.getCoord3D()[2] for nd in n.getNodes()]
    assert max(zs) - min(zs) > 1
    for e in edges:
        shape = n.getEdge(e).getLane(0).getShape3D()
        dz = shape[-1][2] - shape[0][2]
        assert abs(dz) / n.getEdge(e).getLength() <= 0.031, e
    # lead route extends beyond the bus route far enough for the 2.60 km Denver profile
    assert route_length(name, veh["lead"]["edges"]) >= 2700


def test_following_straight_layout():
    name = "following_straight"
    _, veh = demand(name)
    assert route_length(name, veh["bus"]["edges"]) >= 3500
    assert route_tls(name, veh["bus"]["edges"]) == []
    assert not bus_stops(name)


def test_city_grid_layout():
    name = "city_grid"
    sc = scenario(name)
    _, veh = demand(name)
    line = [v for v in veh.values() if v["line"] == "L1"]
    assert len(line) >= 3 and sc["bus"]["line"] == "L1"
    departs = sorted(v["depart"] for v in line)
    assert all(b - a >= 30 for a, b in zip(departs, departs[1:]))
    assert len(sc["expect"]["bus_stops"]) >= 4
    assert len(sc["expect"]["lights"]) >= 5
    assert len(net(name).getTrafficLights()) >= 9
    background = [k for k in veh if k.startswith("bg")]
    assert len(background) > 100


# ---------------------------------------------------------------------------------------------
# short SUMO runs (subprocess: libsumo holds one simulation per process)
# ---------------------------------------------------------------------------------------------
RUNNER = textwrap.dedent(
    """
    import json, sys, libsumo as ts
    cfg, bus, first_stop, until = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    ts.start(["sumo", "-c", cfg, "--no-warnings", "true"])
    res = dict(depart=None, stop_time=None, stop_id=None, collisions=0, dist=0.0, slope_max=0.0,
               next_tls=None, teleports=0)
    while ts.simulation.getTime() < until:
        ts.simulationStep()
        res["collisions"] += ts.simulation.getCollidingVehiclesNumber()
        res["teleports"] += ts.simulation.getStartingTeleportNumber()
        if bus in ts.simulation.getDepartedIDList():
            res["depart"] = ts.simulation.getTime()
            res["next_tls"] = [t[0] for t in ts.vehicle.getNextTLS(bus)]
        if bus in ts.vehicle.getIDList():
            res["dist"] = ts.vehicle.getDistance(bus)
            res["slope_max"] = max(res["slope_max"], abs(ts.vehicle.getSlope(bus)))
            if res["stop_time"] is None and ts.vehicle.isAtBusStop(bus):
                st = ts.vehicle.getStops(bus, 1)
                if st and st[0].stoppingPlaceID and st[0].stoppingPlaceID == first_stop \\
                        and ts.busstop.getVehicleCount(first_stop) >= 1:
                    res["stop_time"] = ts.simulation.getTime()
                    res["stop_id"] = st[0].stoppingPlaceID
        if first_stop == "-" and res["dist"] > 500:
            break
        if res["stop_time"] is not None and ts.simulation.getTime() > res["stop_time"] + 1:
            break
    ts.close()
    print("RESULT " + json.dumps(res))
    """
)


def run_short(name: str, bus: str, first_stop: str, until: float) -> dict:
    folder = NETWORKS / name
    cfg = folder / scenario(name)["scenario"]["sumocfg"]
    proc = subprocess.run(
        [sys.executable, "-c", RUNNER, str(cfg), bus, first_stop, str(until)],
        cwd=folder, capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    line = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    assert line, proc.stdout + proc.stderr
    return json.loads(line[-1][len("RESULT "):])


@pytest.mark.sumo
@pytest.mark.parametrize("name", FOLDERS)
def test_short_sumo_run(name):
    pytest.importorskip("libsumo")
    sc = scenario(name)
    bus = sc["bus"]["ids"][0]
    stops = sc["expect"]["bus_stops"]
    res = run_short(name, bus, stops[0] if stops else "-", 300.0)
    assert res["depart"] is not None and res["depart"] <= 10, res
    assert res["collisions"] == 0, res
    assert res["teleports"] == 0, res
    if stops:
        assert res["stop_id"] == stops[0], res
    else:
        assert res["dist"] > 500, res
    lights = sc["expect"]["lights"]
    assert res["next_tls"][: len(lights)] == lights or set(lights) <= set(res["next_tls"]), res
    if name == "paper_corridor":
        assert res["slope_max"] > 0.3, res  # degrees; getSlope is non-zero somewhere


def test_build_is_deterministic(tmp_path):
    """tools/build_networks.py regenerates the committed files byte for byte."""
    proc = subprocess.run(
        [sys.executable, str(REPO / "tools" / "build_networks.py"), "--out", str(tmp_path)],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for name in EXPECTED:
        built = sorted(p.name for p in (tmp_path / name).iterdir())
        committed = sorted(p.name for p in (NETWORKS / name).iterdir() if p.is_file())
        assert built == committed, name
        for f in built:
            assert (tmp_path / name / f).read_bytes() == (NETWORKS / name / f).read_bytes(), f"{name}/{f}"


@pytest.mark.sumo
@pytest.mark.parametrize("name", FOLDERS)
def test_default_driver_completes_within_until(name, tmp_path):
    """With SUMO's own driver every default bus finishes its route (and serves its stops) well
    before until_s, without collisions or teleports."""
    import sumolib

    sc = scenario(name)
    folder = NETWORKS / name
    trip, stops, stat = tmp_path / "trip.xml", tmp_path / "stops.xml", tmp_path / "stat.xml"
    proc = subprocess.run(
        [sumolib.checkBinary("sumo"), "-c", sc["scenario"]["sumocfg"], "--end", str(sc["scenario"]["until_s"]),
         "--tripinfo-output", str(trip), "--stop-output", str(stops), "--no-warnings", "true",
         "--statistic-output", str(stat)],
        cwd=folder, capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    st = ET.parse(stat).getroot()
    assert st.find("safety").get("collisions") == "0"
    assert st.find("teleports").get("total") == "0"
    infos = {t.get("id"): t for t in ET.parse(trip).getroot().iter("tripinfo")}
    served: dict[str, list[str]] = {}
    for s in ET.parse(stops).getroot().iter("stopinfo"):
        served.setdefault(s.get("id"), []).append(s.get("busStop"))
    for bid in sc["bus"]["ids"]:
        assert bid in infos, f"{bid} did not finish within until_s={sc['scenario']['until_s']}"
        assert float(infos[bid].get("arrival")) < 0.5 * sc["scenario"]["until_s"]
        assert served.get(bid, []) == sc["expect"]["bus_stops"], (bid, served.get(bid))
