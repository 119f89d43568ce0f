"""Scenario loading and validation: a ``scenario.toml`` folder or a bare ``.sumocfg``.

``load_scenario`` checks everything that can be checked without starting SUMO (the TOML, its
keys and types, the sumocfg XML, the net/route/additional files it names, the bus ids, the lead
profile) and raises :class:`~sumo_eacc.errors.InputError` with one line otherwise.
``validate_in_sim`` checks, once SUMO runs and the bus has departed, that the expected lights and
bus stops are really on the bus's route.

A bare ``.sumocfg`` works too: the controlled bus is ``--bus ID`` or, without it, the first
vehicle of vClass ``bus`` in the route files (``Scenario.notes`` says which one was taken).
"""

from __future__ import annotations

import tomllib
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from .config import NETWORKS_DIR, data_dir
from .errors import InputError

TOML_NAME = "scenario.toml"

_SCHEMA: dict[str, dict[str, type | tuple[type, ...]]] = {
    "scenario": {"name": str, "description": str, "sumocfg": str, "until_s": (int, float)},
    "bus": {"ids": list, "line": str},
    "lead": {"id": str, "profile": str},
    "expect": {"lights": list, "bus_stops": list},
    "controller": {},  # free-form MPC overrides; validated by MPCSettings.replace
}
_REQUIRED = {"scenario": ("sumocfg",)}


@dataclass(frozen=True)
class Scenario:
    """A validated scenario. Paths are absolute."""

    name: str
    description: str
    source: Path                     # scenario.toml or the .sumocfg itself
    folder: Path
    sumocfg: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    until_s: float
    bus_ids: tuple[str, ...]         # controlled buses (explicit); fleets add buses at departure
    buses_all: bool = False          # control every bus of ``bus_line`` (vClass bus if line empty)
    bus_line: str = ""
    lead_id: str | None = None
    lead_profile: Path | None = None  # resolved in the data dir; None = ordinary SUMO car
    lead_profile_rel: str = ""
    expect_lights: tuple[str, ...] = ()
    expect_bus_stops: tuple[str, ...] = ()
    controller_overrides: dict = field(default_factory=dict)
    vehicles: dict = field(default_factory=dict)   # static id -> {"vclass", "line", "type"}
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "source": str(self.source),
            "sumocfg": str(self.sumocfg),
            "until_s": self.until_s,
            "bus_ids": list(self.bus_ids),
            "buses_all": self.buses_all,
            "bus_line": self.bus_line,
            "lead_id": self.lead_id,
            "lead_profile": self.lead_profile_rel or None,
            "lead_profile_used": str(self.lead_profile) if self.lead_profile else None,
            "expect_lights": list(self.expect_lights),
            "expect_bus_stops": list(self.expect_bus_stops),
            "controller_overrides": dict(self.controller_overrides),
            "notes": list(self.notes),
        }


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _resolve_source(path_or_sumocfg) -> Path:
    p = Path(path_or_sumocfg).expanduser()
    if not p.exists() and not p.is_absolute() and len(p.parts) == 1:
        candidate = NETWORKS_DIR / p
        if candidate.exists():
            p = candidate
    if not p.exists():
        raise InputError(f"scenario not found: {p} (give a scenario folder, a scenario.toml or a .sumocfg)")
    if p.is_dir():
        toml = p / TOML_NAME
        if toml.is_file():
            return toml.resolve()
        if toml.exists() or toml.is_symlink():  # a folder or a dangling link: never silently bypass it
            raise InputError(f"{toml}: not a readable file (a folder or a broken link)")
        cfgs = sorted(p.glob("*.sumocfg"))
        if len(cfgs) == 1:
            return cfgs[0].resolve()
        raise InputError(f"{p}: no {TOML_NAME} and {'no' if not cfgs else 'several'} .sumocfg files")
    return p.resolve()


def _read_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except PermissionError:
        raise InputError(f"{path}: cannot read (permission denied)") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: malformed TOML: {_one_line(exc)}") from None
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None


def _check_schema(path: Path, doc: dict) -> None:
    for section, value in doc.items():
        if section not in _SCHEMA:
            raise InputError(f"{path}: unknown section [{section}] (allowed: {', '.join(_SCHEMA)})")
        if not isinstance(value, dict):
            raise InputError(f"{path}: '{section}' must be a table [{section}]")
        if section == "controller":
            continue
        for key, val in value.items():
            if key not in _SCHEMA[section]:
                raise InputError(f"{path}: unknown key '{key}' in [{section}] (allowed: {', '.join(_SCHEMA[section])})")
            typ = _SCHEMA[section][key]
            if not isinstance(val, typ) or isinstance(val, bool):
                tname = typ.__name__ if isinstance(typ, type) else "number"
                raise InputError(f"{path}: [{section}] {key} must be a {tname}, got {val!r}")
            if typ is list and not all(isinstance(x, str) and x for x in val):
                raise InputError(f"{path}: [{section}] {key} must be a list of non-empty strings")
    for section, keys in _REQUIRED.items():
        for key in keys:
            if key not in doc.get(section, {}):
                raise InputError(f"{path}: missing [{section}] {key}")
    if "lead" in doc and "id" not in doc["lead"]:
        raise InputError(f"{path}: [lead] needs an id")


def _parse_xml(path: Path, what: str) -> ET.Element:
    if not path.is_file():
        raise InputError(f"{what} not found: {path}")
    try:
        return ET.parse(path).getroot()
    except PermissionError:
        raise InputError(f"{path}: cannot read {what} (permission denied)") from None
    except ET.ParseError as exc:
        raise InputError(f"{path}: malformed {what} XML: {_one_line(exc)}") from None


def _cfg_files(cfg: Path, root: ET.Element, option: str) -> list[Path]:
    files: list[Path] = []
    for el in root.iter(option):
        value = el.get("value", "")
        for item in value.replace(" ", ",").split(","):
            if item.strip():
                f = Path(item.strip())
                files.append(f if f.is_absolute() else (cfg.parent / f).resolve())
    return files


def _read_sumocfg(cfg: Path) -> tuple[Path, list[Path], list[Path], float | None]:
    root = _parse_xml(cfg, "sumocfg")
    if root.tag != "configuration":
        raise InputError(f"{cfg}: not a SUMO configuration (root element <{root.tag}>)")
    nets = _cfg_files(cfg, root, "net-file")
    if len(nets) != 1:
        raise InputError(f"{cfg}: needs exactly one net-file, found {len(nets)}")
    routes = _cfg_files(cfg, root, "route-files")
    adds = _cfg_files(cfg, root, "additional-files")
    for f, what in [(nets[0], "net-file")] + [(r, "route file") for r in routes] + [(a, "additional file") for a in adds]:
        if not f.is_file():
            raise InputError(f"{cfg}: {what} not found: {f}")
    end = None
    for el in root.iter("end"):
        try:
            end = float(el.get("value"))
        except (TypeError, ValueError):
            raise InputError(f"{cfg}: <end value=...> is not a number") from None
    _check_net(nets[0])
    return nets[0], routes, adds, end


def _check_net(net: Path) -> None:
    """The net must be well-formed XML with root <net> and at least one lane.

    Checked in full (streaming, also gzipped nets) before SUMO starts: SUMO 1.28 (libsumo and
    the binary alike) segfaults on a well-formed net without edges/lanes, which would kill the
    Python process with no message.
    """
    import gzip

    lanes = 0
    try:
        with (gzip.open(net, "rb") if net.name.endswith(".gz") else open(net, "rb")) as fh:
            root = None
            for event, el in ET.iterparse(fh, events=("start", "end")):
                if root is None:
                    root = el
                    if el.tag != "net":
                        raise InputError(f"{net}: not a SUMO network (root element <{el.tag}>)")
                elif event == "end":
                    lanes += el.tag == "lane"
                    if el.tag in ("edge", "junction", "tlLogic", "connection"):
                        root.clear()   # streaming: big OSM nets stay small in memory
    except ET.ParseError as exc:
        raise InputError(f"{net}: malformed network XML: {_one_line(exc)}") from None
    except (OSError, EOFError) as exc:  # unreadable, bad gzip
        raise InputError(f"{net}: cannot read network: {_one_line(exc)}") from None
    if lanes == 0:
        raise InputError(f"{net}: network has no lanes (empty or not a SUMO network)")


def _static_vehicles(files: list[Path]) -> dict:
    """id -> {"vclass", "line", "type", "kind"} for vehicles/trips/flows in route/additional files."""
    vtypes: dict[str, str] = {}
    vehicles: dict[str, dict] = {}
    for f in files:
        root = _parse_xml(f, "route file")
        for el in root.iter("vType"):
            vtypes[el.get("id", "")] = el.get("vClass", "passenger")
    for f in files:
        root = ET.parse(f).getroot()
        for kind in ("vehicle", "trip", "flow"):
            for el in root.iter(kind):
                vid = el.get("id")
                if not vid:
                    continue
                t = el.get("type", "DEFAULT_VEHTYPE")
                vclass = vtypes.get(t, "bus" if t == "DEFAULT_BUSTYPE" else "passenger")
                vehicles[vid] = {"vclass": vclass, "line": el.get("line", ""), "type": t, "kind": kind,
                                 "number": el.get("number")}
    return vehicles


def load_scenario(path_or_sumocfg, bus: str | None = None, buses_all: bool = False) -> Scenario:
    """Load and validate a scenario folder / scenario.toml / .sumocfg (see module doc)."""
    if bus is not None and buses_all:
        raise InputError("give either --bus ID or --buses all, not both")
    src = _resolve_source(path_or_sumocfg)
    notes: list[str] = []
    if src.suffix == ".toml":
        doc = _read_toml(src)
        _check_schema(src, doc)
        sc = doc.get("scenario", {})
        cfg = (src.parent / sc["sumocfg"]).resolve()
        if not cfg.is_file():
            raise InputError(f"{src}: sumocfg not found: {cfg}")
        name = sc.get("name") or src.parent.name
        description = sc.get("description", "")
        until = sc.get("until_s")
        bus_sec = doc.get("bus", {})
        bus_ids = list(bus_sec.get("ids", []))
        line = bus_sec.get("line", "")
        lead = doc.get("lead", {})
        lead_id = lead.get("id")
        lead_rel = lead.get("profile", "")
        expect = doc.get("expect", {})
        lights = tuple(expect.get("lights", ()))
        stops = tuple(expect.get("bus_stops", ()))
        overrides = dict(doc.get("controller", {}))
    elif src.suffix == ".sumocfg" or src.name.endswith(".sumo.cfg"):
        cfg = src
        name = src.name.split(".")[0]
        description = f"bare SUMO configuration {src.name}"
        until = None
        bus_ids, line, lead_id, lead_rel = [], "", None, ""
        lights, stops, overrides = (), (), {}
    else:
        raise InputError(f"{src}: not a scenario.toml or .sumocfg")

    net, routes, adds, cfg_end = _read_sumocfg(cfg)
    vehicles = _static_vehicles(routes + adds)

    def known(vid: str) -> bool:
        if vid in vehicles:
            return True
        # flow-generated ids: "<flow>.<n>"
        base, _, n = vid.rpartition(".")
        return bool(base) and n.isdigit() and vehicles.get(base, {}).get("kind") == "flow"

    if bus is not None:
        if not known(bus):
            raise InputError(f"bus '{bus}' is not defined in the route files of {cfg.name}")
        bus_ids = [bus]
    elif buses_all:
        matching = [v for v, d in vehicles.items() if d["vclass"] == "bus" and (not line or d["line"] == line)]
        if not matching:
            raise InputError(f"--buses all: no vehicle of vClass bus{f' on line {line}' if line else ''} in {cfg.name}")
        bus_ids = [v for v in matching if vehicles[v]["kind"] != "flow"]
        notes.append(f"--buses all: every bus{f' of line {line}' if line else ''} is controlled when it departs")
    elif not bus_ids:
        first = next((v for v, d in vehicles.items() if d["vclass"] == "bus" and d["kind"] != "flow"), None)
        if first is None:
            raise InputError(f"{cfg.name}: no vehicle of vClass bus found; give --bus ID")
        bus_ids = [first]
        notes.append(f"no bus given: controlling '{first}', the first vehicle of vClass bus in the route files")
    for b in bus_ids:
        if not known(b):
            raise InputError(f"{src.name}: bus '{b}' is not defined in the route files")

    if lead_id is not None and not known(lead_id):
        raise InputError(f"{src.name}: lead '{lead_id}' is not defined in the route files")
    if lead_id is not None and lead_id in bus_ids:
        raise InputError(f"{src.name}: the lead '{lead_id}' cannot also be a controlled bus")

    lead_profile = None
    if lead_id and lead_rel:
        base = data_dir(required=False)
        if base is None:
            notes.append(f"no data directory: lead '{lead_id}' is driven by SUMO, not replaying {lead_rel}")
        else:
            lead_profile = (base / lead_rel).resolve()
            if not lead_profile.is_file():
                raise InputError(f"{src.name}: lead profile not found: {lead_profile}")

    if until is None:
        until = cfg_end if cfg_end is not None else 3600.0
    until = float(until)
    if not 0 < until <= 1e6:
        raise InputError(f"{src.name}: until_s must be in (0, 1e6], got {until}")

    return Scenario(
        name=name, description=description, source=src, folder=src.parent, sumocfg=cfg,
        net_file=net, route_files=tuple(routes), additional_files=tuple(adds), until_s=until,
        bus_ids=tuple(bus_ids), buses_all=buses_all, bus_line=line, lead_id=lead_id,
        lead_profile=lead_profile, lead_profile_rel=lead_rel, expect_lights=tuple(lights),
        expect_bus_stops=tuple(stops), controller_overrides=overrides, vehicles=vehicles,
        notes=tuple(notes),
    )


def load_profile(path: Path):
    """A lead speed profile CSV (``time_s, speed_mps``; ``#`` comments) -> (time_s, speed_mps)."""
    import numpy as np
    import pandas as pd

    try:
        df = pd.read_csv(path, comment="#")
    except Exception as exc:  # noqa: BLE001 - any parse problem is bad input
        raise InputError(f"{path}: cannot read speed profile: {_one_line(exc)}") from None
    for col in ("time_s", "speed_mps"):
        if col not in df.columns:
            raise InputError(f"{path}: speed profile needs a '{col}' column")
    # non-numeric cells become NaN and are refused below (to_numpy(float) would raise ValueError)
    t = pd.to_numeric(df["time_s"], errors="coerce").to_numpy(float)
    v = pd.to_numeric(df["speed_mps"], errors="coerce").to_numpy(float)
    if (len(t) < 2 or not np.all(np.isfinite(t)) or not np.all(np.diff(t) > 0) or not np.all(np.isfinite(v))
            or (v < 0).any()):
        raise InputError(f"{path}: speed profile must have increasing time_s and finite speeds >= 0")
    return t, v


def validate_in_sim(scenario: Scenario, sim, veh_id: str) -> None:
    """Check that the expected lights and bus stops are on the route (and plan) of ``veh_id``.

    ``sim`` is libsumo or traci. Raises InputError with one line otherwise.
    """
    route = list(sim.vehicle.getRoute(veh_id))
    route_set = set(route)
    tls_ids = set(sim.trafficlight.getIDList())
    for tls in scenario.expect_lights:
        if tls not in tls_ids:
            raise InputError(f"network has no traffic light {tls}")
        lanes = {ln for link in sim.trafficlight.getControlledLinks(tls) for (ln, _, _) in link[:1]}
        if not {ln.rsplit("_", 1)[0] for ln in lanes} & route_set:
            raise InputError(f"network has no traffic light {tls} on the route of {veh_id}")
    stop_ids = set(sim.busstop.getIDList())
    planned = {s.stoppingPlaceID for s in sim.vehicle.getStops(veh_id)}
    for bs in scenario.expect_bus_stops:
        if bs not in stop_ids:
            raise InputError(f"network has no bus stop {bs}")
        edge = sim.busstop.getLaneID(bs).rsplit("_", 1)[0]
        if edge not in route_set:
            raise InputError(f"bus stop {bs} is not on the route of {veh_id}")
        if bs not in planned:
            raise InputError(f"bus stop {bs} is on the route of {veh_id} but {veh_id} has no <stop> there")
