"""Signal phases and bus stops along a vehicle's route, from the net and additional files
(package doc: fixed-time programs evaluated exactly, other programs as the trace observed
them). Files are read as the scenario reader reads them (``sumo_inputs``: gzip by content)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ...sumo_inputs import cfg_files, cfg_options, open_xml
from .common import with_route_pos


def signal_class(ch: str) -> str:
    """G / Y / R of one link-state letter (the letters of ``spat.py``: o/O off = green)."""
    if ch in ("G", "g", "o", "O"):
        return "G"
    if ch in ("y", "Y"):
        return "Y"
    return "R"



@dataclass
class LightSchedule:
    tls_id: str
    position_m: float                     # stop line, route coordinate
    intervals: list[tuple[float, float, str]]   # (t0, t1, "G"|"Y"|"R")
    source: str                           # "program" | "trace"
    link_index: int | None = None
    agreement: float | None = None        # fraction of trace samples matching the program


@dataclass
class StopMark:
    stop_id: str
    start_m: float
    end_m: float



def _xml_root(path: Path):
    """The root element of an XML file (gzip recognized by its content)."""
    with open_xml(Path(path)) as fh:
        return ET.parse(fh).getroot()


# ------------------------------------------------------------------------- signals and stops
def _programs(files: list[Path]) -> dict[str, dict]:
    """tls id -> the last loaded program {type, offset, phases [(dur, state)]}."""
    progs: dict[str, dict] = {}
    for f in files:
        try:
            root = _xml_root(f)
        except (OSError, ET.ParseError):
            continue
        for tl in root.iter("tlLogic"):
            phases = [(float(p.get("duration")), p.get("state", "")) for p in tl.findall("phase")]
            progs[tl.get("id")] = {"type": tl.get("type", "static"), "offset": float(tl.get("offset", "0") or 0),
                                   "phases": phases, "program": tl.get("programID", "")}
    return progs


def _tls_links(net_file: Path) -> dict[tuple[str, str, str], int]:
    """(tls, from edge, to edge) -> link index, from the net's connections."""
    out: dict[tuple[str, str, str], int] = {}
    try:
        root = _xml_root(net_file)
    except (OSError, ET.ParseError):
        return out
    for c in root.iter("connection"):
        tl = c.get("tl")
        if tl and c.get("linkIndex") is not None:
            out.setdefault((tl, c.get("from"), c.get("to")), int(c.get("linkIndex")))
    return out


def program_intervals(prog: dict, link: int, t0: float, t1: float) -> list[tuple[float, float, str]]:
    """(start, end, class) of link ``link`` over [t0, t1] for a static program."""
    phases = [(d, s) for d, s in prog["phases"] if d > 0]
    cycle = sum(d for d, _ in phases)
    if cycle <= 0 or not phases:
        return []
    off = prog["offset"]
    out: list[tuple[float, float, str]] = []
    k0 = math.floor((t0 - off) / cycle) - 1
    t = off + k0 * cycle
    while t < t1:
        for d, s in phases:
            a, b = t, t + d
            cls = signal_class(s[link]) if link < len(s) else "R"
            if b > t0 and a < t1:
                a, b = max(a, t0), min(b, t1)
                if out and out[-1][2] == cls and abs(out[-1][1] - a) < 1e-9:
                    out[-1] = (out[-1][0], b, cls)
                else:
                    out.append((a, b, cls))
            t += d
    return out


def _class_at(intervals, times: np.ndarray) -> np.ndarray:
    res = np.full(len(times), "", dtype=object)
    for a, b, cls in intervals:
        res[(times >= a) & (times < b)] = cls
    return res


def _trace_intervals(rows: pd.DataFrame, dt: float) -> list[tuple[float, float, str]]:
    out: list[tuple[float, float, str]] = []
    for t, st in zip(rows["time_s"].to_numpy(float), rows["next_tls_state"].astype(str)):
        cls = signal_class(st[:1]) if st else "R"
        a, b = t - dt, t
        if out and out[-1][2] == cls and abs(out[-1][1] - a) < 1e-6:
            out[-1] = (out[-1][0], b, cls)
        else:
            out.append((a, b, cls))
    return out


def light_schedules(bus: pd.DataFrame, net_file: Path | None, additional_files=(), t0: float | None = None,
                    t1: float | None = None, dt: float = 0.2) -> list[LightSchedule]:
    """Every light the bus approached (``next_tls``), at its stop-line position, with its phases
    over [t0, t1] (default: the trace's time span)."""
    if "route_pos_m" not in bus:
        bus = with_route_pos(bus)
    if not len(bus):
        return []
    t0 = float(bus["time_s"].min()) if t0 is None else t0
    t1 = float(bus["time_s"].max()) if t1 is None else t1
    files = ([Path(net_file)] if net_file else []) + [Path(a) for a in additional_files]
    progs = _programs(files)
    links = _tls_links(Path(net_file)) if net_file else {}
    edges = bus["edge"].astype(str).to_numpy()
    out = []
    ids = [x for x in dict.fromkeys(bus["next_tls"].astype(str)) if x]
    for tls in ids:
        rows = bus[bus["next_tls"] == tls]
        pos = float(np.nanmedian((rows["route_pos_m"] + rows["next_tls_distance_m"]).to_numpy(float)))
        # approach edge = last normal edge with this light next; exit edge = next normal edge after it
        idx = rows.index.to_numpy()
        last = int(idx[-1])
        approach = next((edges[i] for i in idx[::-1] if not edges[i].startswith(":")), None)
        exit_edge = next((edges[i] for i in range(last + 1, len(edges)) if not edges[i].startswith(":")
                          and edges[i] != approach), None)
        prog = progs.get(tls)
        link = links.get((tls, approach, exit_edge)) if approach else None
        if link is None and approach:
            cands = [v for (t, f, _), v in links.items() if t == tls and f == approach]
            link = cands[0] if len(cands) == 1 else None
        if prog is not None and prog["type"] == "static" and link is None:
            # no connection found: take the link whose states match the observations best
            best, best_score = None, -1.0
            n_links = len(prog["phases"][0][1]) if prog["phases"] else 0
            for k in range(n_links):
                iv = program_intervals(prog, k, t0 - dt, t1)
                score = float(np.mean(_class_at(iv, rows["time_s"].to_numpy(float) - dt / 2)
                                      == np.array([signal_class(s[:1]) for s in rows["next_tls_state"].astype(str)])))
                if score > best_score:
                    best, best_score = k, score
            link = best
        if prog is not None and prog["type"] == "static" and link is not None:
            iv = program_intervals(prog, link, t0, t1)
            obs_t = rows["time_s"].to_numpy(float) - dt / 2   # state reported at t is the one of [t-dt, t)
            obs = np.array([signal_class(s[:1]) for s in rows["next_tls_state"].astype(str)])
            iv_chk = program_intervals(prog, link, t0 - 2 * dt, t1)
            agree = float(np.mean(_class_at(iv_chk, obs_t) == obs)) if len(obs) else None
            out.append(LightSchedule(tls, pos, iv, "program", link, agree))
        else:
            out.append(LightSchedule(tls, pos, _trace_intervals(rows, dt), "trace", link, None))
    return sorted(out, key=lambda s: s.position_m)


def bus_stop_marks(bus: pd.DataFrame, additional_files=()) -> list[StopMark]:
    """Bus stops on the edges the bus drove, in the route coordinate."""
    if "route_pos_m" not in bus:
        bus = with_route_pos(bus)
    stops = []
    for f in additional_files:
        try:
            root = _xml_root(Path(f))
        except (OSError, ET.ParseError):
            continue
        for bs in root.iter("busStop"):
            lane = bs.get("lane", "")
            edge = lane.rsplit("_", 1)[0]
            rows = bus[bus["edge"] == edge]
            if not len(rows):
                continue
            edge_start = float(np.median((rows["route_pos_m"] - rows["lane_pos_m"]).to_numpy(float)))
            stops.append(StopMark(bs.get("id"), edge_start + float(bs.get("startPos", 0)),
                                  edge_start + float(bs.get("endPos", 0))))
    return sorted(stops, key=lambda s: s.start_m)



def sumocfg_files(sumocfg) -> tuple[Path | None, list[Path]]:
    """(net file, additional files) named by a SUMO configuration, read as the scenario reader
    reads them (``sumo_inputs.cfg_options``, ``cfg_files``), or (None, []) when it cannot be read."""
    try:
        root = _xml_root(Path(sumocfg))
    except (OSError, EOFError, ET.ParseError, TypeError):
        return None, []
    cfg, opts = Path(sumocfg), cfg_options(root)
    nets = cfg_files(cfg, opts.get("net-file", ""))
    return (nets[0] if nets else None), cfg_files(cfg, opts.get("additional-files", ""))
