"""Scenario loading and validation: a ``scenario.toml`` folder or a bare ``.sumocfg``.

``load_scenario`` checks everything that can be checked without starting SUMO (the TOML, its
keys and types, the sumocfg XML, the net/route/additional files it names, the bus ids, the lead
profile) and raises :class:`~sumo_eacc.errors.InputError` with one line otherwise.
``validate_in_sim`` checks, once SUMO runs and the bus has departed, that the expected lights and
bus stops are really on the bus's route.

SUMO's inputs are read the way SUMO reads them (:mod:`sumo_eacc.sumo_inputs`: configuration
roots and option synonyms, file lists, gzip by content, ``<include>``, flows and vType
distributions). What cannot be known before SUMO runs (which instance of a flow gets a bus vType
from a distribution) is decided at departure from libsumo (``Scenario.request_for``).

Which buses are controlled: ``--bus ID`` (a vehicle, or a flow: its first instance of vClass
bus, normally ``ID.0``); ``--buses all`` (every vehicle of vClass bus; ``[bus] line`` narrows it)
or ``--buses line:ID[,ID]`` (every bus of those ``line`` attributes); without either, the TOML's
``[bus] ids`` or, for a bare ``.sumocfg``, the first vehicle of vClass bus to depart
(``Scenario.notes`` says which one was taken). A scenario without any bus is an InputError.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .config import NETWORKS_DIR, data_dir
from .errors import InputError, one_line
from .sumo_inputs import flow_instances, read_sumocfg, static_vehicles

TOML_NAME = "scenario.toml"

_SCHEMA: dict[str, dict[str, type | tuple[type, ...]]] = {
    "scenario": {"name": str, "description": str, "sumocfg": str, "until_s": (int, float)},
    "bus": {"ids": list, "line": str},
    "lead": {"id": str, "profile": str, "obey_lights": bool},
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
    bus_ids: tuple[str, ...]         # requested vehicle or flow ids; fleets add buses at departure
    buses_all: bool = False          # control every vehicle of vClass bus (on ``bus_lines`` if given)
    bus_lines: tuple[str, ...] = ()  # ``line`` attributes that select the fleet (empty: every line)
    lead_id: str | None = None
    lead_profile: Path | None = None  # resolved in the data dir; None = ordinary SUMO car
    lead_profile_rel: str = ""
    #: the replayed lead obeys red lights and its leaders (SUMO's checks on, the replay's clock
    #: pauses while SUMO holds it back); False: the profile is replayed exactly (speedMode 0)
    lead_obey_lights: bool = False
    expect_lights: tuple[str, ...] = ()
    expect_bus_stops: tuple[str, ...] = ()
    controller_overrides: dict = field(default_factory=dict)
    vehicles: dict = field(default_factory=dict)   # the static demand: sumo_inputs.static_vehicles
    notes: tuple[str, ...] = ()

    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "source": str(self.source),
            "sumocfg": str(self.sumocfg),
            "until_s": self.until_s,
            "bus_ids": list(self.bus_ids),
            "buses_all": self.buses_all,
            "bus_lines": list(self.bus_lines),
            "lead_id": self.lead_id,
            "lead_profile": self.lead_profile_rel or None,
            "lead_profile_used": str(self.lead_profile) if self.lead_profile else None,
            "lead_obey_lights": self.lead_obey_lights,
            "expect_lights": list(self.expect_lights),
            "expect_bus_stops": list(self.expect_bus_stops),
            "controller_overrides": dict(self.controller_overrides),
            "notes": list(self.notes),
        }

    def request_for(self, vid: str, vclass: str, line: str) -> str | None:
        """At a departure (vClass and line from libsumo): the selection ``vid`` answers, or None.

        With ``buses_all``: ``vid`` itself if it is of vClass bus on one of ``bus_lines`` (any line
        if none). Otherwise: ``vid`` if it was requested; ``F`` if ``vid`` is an instance ``F.<n>``
        of a requested flow F and of vClass bus (any instance if F can never be a bus). The
        driver takes the first departing instance per requested flow.
        """
        if self.buses_all:
            return vid if vclass == "bus" and (not self.bus_lines or line in self.bus_lines) else None
        if vid in self.bus_ids:
            return vid
        base, _, n = vid.rpartition(".")
        d = self.vehicles.get(base) if base in self.bus_ids and n.isdigit() else None
        if d is not None and d["kind"] == "flow" and (vclass == "bus" or "bus" not in d["vclasses"]):
            return base
        return None

    def sumo_bus_ids(self, until_s: float, step_s: float = 0.2) -> list[str]:
        """Every vehicle id SUMO may give a controlled bus departing before ``until_s``: what must
        be named before SUMO starts (``--device.glosa.explicit``).

        A requested vehicle; a requested flow's first instance ``F.0`` (every instance of F if a
        vTypeDistribution makes only some of them buses); with ``buses_all`` every vehicle and
        every flow instance that can be a bus of the selected lines (``sumo_inputs.flow_instances``).
        """
        ids: list[str] = []

        def instances(f: str) -> list[str]:
            return [f"{f}.{i}" for i in range(flow_instances(self.vehicles[f], until_s, step_s))]

        for b in self.bus_ids:
            d = self.vehicles.get(b)
            if d is None or d["kind"] != "flow":
                ids.append(b)
            elif d["vclasses"] == ("bus",) or "bus" not in d["vclasses"]:
                ids.append(f"{b}.0")
            else:
                ids += instances(b)
        if self.buses_all:
            for vid, d in self.vehicles.items():
                if "bus" not in d["vclasses"] or (self.bus_lines and d["line"] not in self.bus_lines):
                    continue
                ids += instances(vid) if d["kind"] == "flow" else [vid]
        return list(dict.fromkeys(ids))


def _resolve_source(path_or_sumocfg) -> Path:
    p = Path(path_or_sumocfg).expanduser()
    if not p.exists() and not p.is_absolute() and len(p.parts) == 1:
        candidate = NETWORKS_DIR / p
        if candidate.exists():
            p = candidate
    if not p.exists():
        names = sorted(d.name for d in NETWORKS_DIR.iterdir() if (d / TOML_NAME).is_file()) if NETWORKS_DIR.is_dir() else []
        raise InputError(f"scenario not found: {p} (give a scenario folder, a scenario.toml, a .sumocfg"
                         + (f" or a network name: {', '.join(names)})" if names else ")"))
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
        raise InputError(f"{path}: malformed TOML: {one_line(exc)}") from None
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
            if not isinstance(val, typ) or (isinstance(val, bool) and typ is not bool):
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

def parse_buses(value: str | None) -> tuple[bool, tuple[str, ...]]:
    """``--buses VALUE`` -> (buses_all, lines): ``all``, or ``line:ID[,ID...]`` (the ``line``
    attribute of the vehicles/flows)."""
    if value is None:
        return False, ()
    text = str(value).strip()
    if text == "all":
        return True, ()
    if text.startswith("line:"):
        lines = tuple(x.strip() for x in text[len("line:"):].split(",") if x.strip())
        if lines:
            return True, lines
        raise InputError("--buses line: needs at least one line id, e.g. --buses line:L1,L2")
    raise InputError(f"--buses takes 'all' or 'line:ID[,ID...]', got {value!r}")


def _some_ids(vehicles: dict, k: int = 5) -> str:
    """'; buses there: a, b (flow), ... and N more' -- a few ids that exist, buses first."""
    if not vehicles:
        return " (they define no vehicle, trip or flow)"
    buses = [v for v, d in vehicles.items() if "bus" in d["vclasses"]]
    pool, what = (buses, "buses") if buses else (list(vehicles), "vehicles")
    shown = ", ".join(f"{v} (flow)" if vehicles[v]["kind"] == "flow" else v for v in pool[:k])
    return f"; {what} there: {shown}" + (f" and {len(pool) - k} more" if len(pool) > k else "")


def _source_settings(src: Path) -> dict:
    """What a scenario.toml (checked against ``_SCHEMA``) or a bare configuration says before its
    SUMO files are read: the sumocfg, name, until_s (None: the configuration's end), the bus and
    lead selections, the expectations and the controller overrides."""
    if src.suffix == ".toml":
        doc = _read_toml(src)
        _check_schema(src, doc)
        sc = doc.get("scenario", {})
        cfg = (src.parent / sc["sumocfg"]).resolve()
        if not cfg.is_file():
            raise InputError(f"{src}: sumocfg not found: {cfg}")
        bus, lead, expect = doc.get("bus", {}), doc.get("lead", {}), doc.get("expect", {})
        return {"sumocfg": cfg, "name": sc.get("name") or src.parent.name,
                "description": sc.get("description", ""), "until_s": sc.get("until_s"),
                "bus_ids": list(bus.get("ids", [])), "line": bus.get("line", ""),
                "lead_id": lead.get("id"), "lead_profile_rel": lead.get("profile", ""),
                "lead_obey_lights": bool(lead.get("obey_lights", False)),
                "expect_lights": tuple(expect.get("lights", ())),
                "expect_bus_stops": tuple(expect.get("bus_stops", ())),
                "controller_overrides": dict(doc.get("controller", {}))}
    if src.suffix == ".sumocfg" or src.name.endswith(".sumo.cfg"):
        return {"sumocfg": src, "name": src.name.split(".")[0],
                "description": f"bare SUMO configuration {src.name}", "until_s": None,
                "bus_ids": [], "line": "", "lead_id": None, "lead_profile_rel": "", "lead_obey_lights": False,
                "expect_lights": (), "expect_bus_stops": (), "controller_overrides": {}}
    raise InputError(f"{src}: not a scenario.toml or .sumocfg")


def load_scenario(path_or_sumocfg, bus: str | None = None, buses_all: bool = False,
                  bus_lines: tuple[str, ...] = ()) -> Scenario:
    """Load and validate a scenario folder / scenario.toml / .sumocfg (see module doc).

    ``bus``: ``--bus ID``; ``buses_all``: ``--buses all``; ``bus_lines``: ``--buses line:ID,..``
    (implies ``buses_all``; see :func:`parse_buses`).
    """
    bus_lines = tuple(bus_lines)
    buses_all = buses_all or bool(bus_lines)
    if bus is not None and buses_all:
        raise InputError("give either --bus ID or --buses, not both")
    src = _resolve_source(path_or_sumocfg)
    notes: list[str] = []
    s = _source_settings(src)
    cfg, until, bus_ids, line = s["sumocfg"], s["until_s"], s["bus_ids"], s["line"]
    lead_id, lead_rel = s["lead_id"], s["lead_profile_rel"]

    net, routes, adds, cfg_end = read_sumocfg(cfg)
    vehicles = static_vehicles(routes + adds)
    lines = bus_lines or ((line,) if line else ())

    def known(vid: str) -> bool:
        if vid in vehicles:
            return True
        # flow-generated ids: "<flow>.<n>"
        base, _, n = vid.rpartition(".")
        return bool(base) and n.isdigit() and vehicles.get(base, {}).get("kind") == "flow"

    def first_to_depart(ids) -> str:
        order = {v: i for i, v in enumerate(vehicles)}
        return min(ids, key=lambda v: (vehicles[v]["depart"], order[v]))

    if bus is not None:
        if not known(bus):
            raise InputError(f"bus '{bus}' is not defined in the route files of {cfg.name}{_some_ids(vehicles)}")
        bus_ids = [bus]
    elif buses_all:
        buses = [v for v, d in vehicles.items() if "bus" in d["vclasses"]]
        matching = [v for v in buses if not lines or vehicles[v]["line"] in lines]
        if not matching and buses and lines:
            there = sorted({vehicles[v]["line"] for v in buses} - {""})
            raise InputError(f"--buses: no vehicle of vClass bus on line {', '.join(lines)} in {cfg.name}; "
                             + (f"bus lines there: {', '.join(there[:8])}" + (" ..." if len(there) > 8 else "")
                                if there else "its buses have no line attribute"))
        if not matching:
            raise InputError(f"--buses: no vehicle, trip or flow of vClass bus in the route files of {cfg.name}")
        bus_ids = [v for v in matching if vehicles[v]["kind"] != "flow"]
        on = f" of line {', '.join(lines)}" if lines else ""
        notes.append(f"--buses: every vehicle of vClass bus{on} is controlled when it departs")
    elif not bus_ids:
        buses = [v for v, d in vehicles.items() if "bus" in d["vclasses"]]
        if not buses:
            raise InputError(f"{cfg.name}: no bus to control (no vehicle, trip or flow of vClass bus in its route "
                             f"files); name another vehicle with --bus ID{_some_ids(vehicles)}")
        first = first_to_depart(buses)
        bus_ids = [first]
        d = vehicles[first]
        t = f"t={d['depart']:g} s" if math.isfinite(d["depart"]) else "triggered"
        what = (f"flow '{first}' (its first instance of vClass bus)" if d["kind"] == "flow" else f"'{first}'")
        notes.append(f"no bus given: controlling {what}, the first vehicle of vClass bus to depart ({t})")
    for b in bus_ids:
        if not known(b):
            raise InputError(f"{src.name}: bus '{b}' is not defined in the route files{_some_ids(vehicles)}")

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
        name=s["name"], description=s["description"], source=src, folder=src.parent, sumocfg=cfg,
        net_file=net, route_files=tuple(routes), additional_files=tuple(adds), until_s=until,
        bus_ids=tuple(bus_ids), buses_all=buses_all, bus_lines=tuple(lines), lead_id=lead_id,
        lead_profile=lead_profile, lead_profile_rel=lead_rel, lead_obey_lights=s["lead_obey_lights"],
        expect_lights=s["expect_lights"], expect_bus_stops=s["expect_bus_stops"],
        controller_overrides=s["controller_overrides"], vehicles=vehicles, notes=tuple(notes),
    )


def load_profile(path: Path):
    """A lead speed profile CSV (``time_s, speed_mps``; ``#`` comments) -> (time_s, speed_mps)."""
    import numpy as np
    import pandas as pd

    try:
        df = pd.read_csv(path, comment="#")
    except Exception as exc:  # noqa: BLE001 - any parse problem is bad input
        raise InputError(f"{path}: cannot read speed profile: {one_line(exc)}") from None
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
