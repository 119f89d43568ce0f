"""Figures from run traces: vehicle following (paper Fig. 6), space-time diagram with signal
phases and bus stops (Fig. 7a), fuel rate (Fig. 7b), speed, and the engine map (Fig. 3); and the
figures of ``sumo-eacc plot`` for any run (``commands.plot``): speed with the leader and v_ref,
space-time, engine state and gear, traction/brake force, fuel rate and cumulative fuel (engine
model and HBEFA4), gap with d_s/d_c, and a fleet overview. Each takes ``series`` (label -> one
vehicle's trace), so the same figure shows one run or several controllers overlaid.

Everything here reads plain traces (``cosim.record`` columns) and files (net / additional XML);
nothing starts SUMO. Every ``plot_*`` writes one PNG atomically and returns a ``PlotResult``
with the axes' titles and labels (so tests can check that each axis is labelled).

Common route coordinate
-----------------------
``distance_m`` in a trace counts from each vehicle's own departure. The space-time diagram
needs one coordinate for the bus, the baseline and the lead: ``route_pos_m`` = distance from the
start of the vehicle's first edge (``lane_pos_m − distance_m`` on that edge is the departure
position). Vehicles whose routes start on the same edge (every scenario in ``networks/``) then
share the axis.

Signal phases
-------------
Fixed-time programs are re-read from the net file and the additional files (the last program
loaded for a light is the one SUMO runs) and evaluated exactly: the state at time t is the
program at ``(t − offset) mod cycle`` (SUMO ≥ 1.x; checked against the trace, see
``LightSchedule.agreement``). The bus's link index comes from the net's ``<connection tl=..>``
for the edge the bus approached on and the edge it left on. A light whose program is not static
(actuated, ...) is drawn only where the trace observed it (``next_tls_state`` while the bus
approached it): ``source = "trace"``.
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

STATE_COLORS = {"G": "#2ca02c", "Y": "#ffbf00", "R": "#d62728"}
SERIES_COLORS = {"lead": "0.45", "hmpc": "#1f77b4", "baseline": "#ff7f0e", "sumo": "#9467bd",
                 "glosa": "#8c564b", "acc": "#e377c2", "idm": "#17becf"}
_FALLBACK = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]


def signal_class(ch: str) -> str:
    """G / Y / R of one link-state letter (the letters of ``spat.py``: o/O off = green)."""
    if ch in ("G", "g", "o", "O"):
        return "G"
    if ch in ("y", "Y"):
        return "Y"
    return "R"


@dataclass
class PlotResult:
    path: Path
    axes: list[dict] = field(default_factory=list)   # title, xlabel, ylabel per axis
    notes: list[str] = field(default_factory=list)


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


# ---------------------------------------------------------------------------------- helpers
def _open_xml(path: Path):
    path = Path(path)
    if path.suffix == ".gz":
        with gzip.open(path, "rb") as fh:
            return ET.parse(fh).getroot()
    return ET.parse(path).getroot()


def _save(fig, path: Path) -> PlotResult:
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    axes = [{"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel()}
            for ax in fig.axes if ax.get_visible() and ax.axison]
    from ..provenance import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=110))
    finally:
        plt.close(fig)
    return PlotResult(path=path, axes=axes)


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def color_for(label: str, i: int = 0) -> str:
    low = label.lower()
    for key, col in SERIES_COLORS.items():
        if low.startswith(key):
            return col
    return _FALLBACK[i % len(_FALLBACK)]


def vehicle_trace(trace: pd.DataFrame, role: str = "bus", vehicle_id: str | None = None) -> pd.DataFrame:
    """Rows of one vehicle (first of ``role`` when no id is given), sorted by time, with
    ``route_pos_m`` added (see module doc)."""
    df = trace[trace["role"] == role] if vehicle_id is None else trace[trace["vehicle_id"] == vehicle_id]
    if vehicle_id is None and len(df):
        df = df[df["vehicle_id"] == df["vehicle_id"].iloc[0]]
    df = df.sort_values("time_s").reset_index(drop=True)
    return with_route_pos(df)


def with_route_pos(df: pd.DataFrame) -> pd.DataFrame:
    df = df.copy()
    if not len(df):
        df["route_pos_m"] = pd.Series(dtype=float)
        return df
    first_edge = str(df["edge"].iloc[0])
    on_first = df[(df["edge"] == first_edge)]
    off = (on_first["lane_pos_m"] - on_first["distance_m"]).to_numpy(float)
    off = off[np.isfinite(off)]
    offset = float(np.median(off)) if len(off) else 0.0
    df["route_pos_m"] = df["distance_m"].to_numpy(float) + offset
    df.attrs["first_edge"] = first_edge
    return df


def rms_jerk(df: pd.DataFrame) -> float | None:
    """RMS of d(accel)/dt of one vehicle's trace (m/s³)."""
    if len(df) < 3:
        return None
    t = df["time_s"].to_numpy(float)
    a = df["accel_mps2"].to_numpy(float)
    dt = np.diff(t)
    ok = dt > 0
    j = np.diff(a)[ok] / dt[ok]
    j = j[np.isfinite(j)]
    return float(np.sqrt(np.mean(j ** 2))) if len(j) else None


# ------------------------------------------------------------------------- signals and stops
def _programs(files: list[Path]) -> dict[str, dict]:
    """tls id -> the last loaded program {type, offset, phases [(dur, state)]}."""
    progs: dict[str, dict] = {}
    for f in files:
        try:
            root = _open_xml(f)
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
        root = _open_xml(net_file)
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
            root = _open_xml(Path(f))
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


# ---------------------------------------------------------------------------------- figures
def plot_following(hosts: dict[str, pd.DataFrame], lead: pd.DataFrame | None, path: Path,
                   d_max_m: float = 10.0, h_c_s: float = 2.0, title: str = "") -> PlotResult:
    """Paper Fig. 6: speeds (lead, hosts, speed limit), gap with the d_s / d_c band, traction
    force and engine state. ``hosts``: label -> one bus's trace."""
    plt = _plt()
    fig, axs = plt.subplots(4, 1, figsize=(12, 11), sharex=True, constrained_layout=True,
                            gridspec_kw={"height_ratios": [3, 2.2, 2, 1.2]})
    ax_v, ax_g, ax_f, ax_e = axs
    first = next(iter(hosts.values())) if hosts else None
    if lead is not None and len(lead):
        ax_v.plot(lead["time_s"], lead["speed_mps"] * 3.6, color="0.35", lw=1.0, label="preceding vehicle $v_p$")
    if first is not None and len(first):
        ax_v.plot(first["time_s"], first["speed_limit_mps"] * 3.6, "k--", lw=1.0, label="speed limit $v_{max}$")
    for i, (label, df) in enumerate(hosts.items()):
        c = _FALLBACK[i % len(_FALLBACK)]
        ax_v.plot(df["time_s"], df["speed_mps"] * 3.6, color=c, lw=1.1, label=f"host {label}")
        gap = df["leader_gap_m"].to_numpy(float)
        v = df["speed_mps"].to_numpy(float)
        ax_g.plot(df["time_s"], gap, color=c, lw=1.1, label=f"gap $d_{{rel}}$ {label}")
        if i == 0:
            ds = df["safe_gap_m"].to_numpy(float)
            dc = d_max_m + h_c_s * v
            ax_g.fill_between(df["time_s"], ds, dc, color="#2ca02c", alpha=0.18, lw=0,
                              label="desired region $d_s \\leq d_{rel} \\leq d_c$")
            ax_g.plot(df["time_s"], ds, color="#d62728", lw=0.9, label="safe gap $d_s$ (hard)")
            ax_g.plot(df["time_s"], dc, color="#2ca02c", lw=0.9, ls="--", label="desired gap $d_c$ (soft)")
        ax_f.plot(df["time_s"], df["traction_N"] / 1e3, color=c, lw=0.9, label=f"$F_t$ {label}")
        ax_e.step(df["time_s"], df["engine_on"].astype(int) + (0.04 * i), where="post", color=c, lw=1.0,
                  label=f"engine {label}")
    ax_v.set_ylabel("speed [km/h]")
    ax_v.set_title(title or "Vehicle following: preceding vehicle and HMPC-EACC host")
    lo, hi = ax_v.get_ylim()
    ax_v.set_ylim(min(lo, 0.0), hi * 1.3)   # room for the legend above the speed limit
    ax_v.legend(loc="upper right", ncol=4, fontsize=8)
    ax_g.set_ylabel("gap to leader [m]")
    ax_g.set_title("inter-vehicle distance (NaN = no leader within sensor range)")
    if first is not None and len(first):
        finite = first["leader_gap_m"].to_numpy(float)
        finite = finite[np.isfinite(finite)]
        if len(finite):
            ax_g.set_ylim(0, min(150.0, float(np.percentile(finite, 99)) * 1.3 + 5))
    ax_g.legend(loc="upper right", ncol=2, fontsize=8)
    ax_f.set_ylabel("traction force $F_t$ [kN]")
    ax_f.set_title("traction force at the wheels (bus model)")
    ax_f.legend(loc="upper right", fontsize=8)
    ax_e.set_ylabel("engine")
    ax_e.set_yticks([0, 1], ["OFF", "ON"])
    ax_e.set_ylim(-0.2, 1.3)
    ax_e.set_title("engine state (pulse and glide)")
    ax_e.set_xlabel("time [s]")
    ax_e.legend(loc="lower right", fontsize=8)
    for ax in axs:
        ax.grid(alpha=0.3)
    return _save(fig, path)


def _draw_lights(ax, lights: list[LightSchedule], stops: list[StopMark], t0: float, t1: float, width: float):
    for ls in lights:
        for a, b, cls in ls.intervals:
            if b < t0 or a > t1:
                continue
            ax.plot([max(a, t0), min(b, t1)], [ls.position_m, ls.position_m], color=STATE_COLORS[cls],
                    lw=width, solid_capstyle="butt", zorder=2)
    for st in stops:
        ax.axhspan(st.start_m, st.end_m, color="#17becf", alpha=0.25, lw=0, zorder=1)


def plot_space_time(series: dict[str, pd.DataFrame], lights: list[LightSchedule], stops: list[StopMark],
                    path: Path, zoom: list[str] | None = None, title: str = "") -> PlotResult:
    """Paper Fig. 7a: distance vs time of every series (label -> one vehicle's trace with
    ``route_pos_m``), each light's phases as coloured bars at its stop line, bus stops as bands,
    and (optionally) zoomed panels at up to two lights."""
    plt = _plt()
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    zoom = [z for z in (zoom or []) if any(ls.tls_id == z for ls in lights)][:2]
    if zoom:
        fig = plt.figure(figsize=(13, 10), constrained_layout=True)
        gs = fig.add_gridspec(2, 2, height_ratios=[2.2, 1])
        ax = fig.add_subplot(gs[0, :])
        zaxes = [fig.add_subplot(gs[1, i]) for i in range(len(zoom))]
    else:
        fig, ax = plt.subplots(figsize=(13, 7), constrained_layout=True)
        zaxes = []
    t_all = [df["time_s"] for df in series.values() if len(df)]
    t0 = float(min(t.min() for t in t_all)) if t_all else 0.0
    t1 = float(max(t.max() for t in t_all)) if t_all else 1.0
    _draw_lights(ax, lights, stops, t0, t1, 4.0)
    handles = []
    styles = _styles(series)
    for i, (label, df) in enumerate(series.items()):
        c, ls_ = color_for(label, i), styles[label]
        ax.plot(df["time_s"], df["route_pos_m"], color=c, lw=1.3, ls=ls_, zorder=3)
        handles.append(Line2D([], [], color=c, ls=ls_, lw=1.5, label=label))
    for ls in lights:
        ax.annotate(ls.tls_id, (t1, ls.position_m), xytext=(4, 0), textcoords="offset points", va="center",
                    fontsize=9, annotation_clip=False)
    for st in stops:
        ax.annotate(st.stop_id, (t1, 0.5 * (st.start_m + st.end_m)), xytext=(4, 0), textcoords="offset points",
                    va="center", ha="left", fontsize=8, color="#0f7f8c", annotation_clip=False)
    handles += [Patch(color=STATE_COLORS["G"], label="green"), Patch(color=STATE_COLORS["Y"], label="amber"),
                Patch(color=STATE_COLORS["R"], label="red"),
                Patch(color="#17becf", alpha=0.35, label="bus stop")]
    ax.legend(handles=handles, loc="upper left", fontsize=8, ncol=2)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("distance along route [m]")
    ax.set_title(title or "Space-time diagram with signal phases")
    ax.set_xlim(t0, t1)
    ax.grid(alpha=0.3)
    for zax, tls in zip(zaxes, zoom):
        lsch = next(ls for ls in lights if ls.tls_id == tls)
        y0, y1 = lsch.position_m - 160.0, lsch.position_m + 60.0
        ts = []
        for pass_lead in (False, True):   # time window from the buses; the lead only if no bus passes
            for label, df in series.items():
                if label.lower().startswith("lead") != pass_lead:
                    continue
                m = (df["route_pos_m"] >= y0) & (df["route_pos_m"] <= y1)
                if m.any():
                    ts += [float(df["time_s"][m].min()), float(df["time_s"][m].max())]
            if ts:
                break
        za, zb = (min(ts) - 10.0, max(ts) + 10.0) if ts else (t0, t1)
        _draw_lights(zax, lights, stops, za, zb, 6.0)
        for i, (label, df) in enumerate(series.items()):
            zax.plot(df["time_s"], df["route_pos_m"], color=color_for(label, i), lw=1.5, ls=styles[label], zorder=3)
        zax.set_xlim(za, zb)
        zax.set_ylim(y0, y1)
        zax.set_xlabel("time [s]")
        zax.set_ylabel("distance along route [m]")
        zax.set_title(f"zoom at {tls} (stop line {lsch.position_m:.0f} m)")
        zax.grid(alpha=0.3)
        ax.add_patch(plt.Rectangle((za, y0), zb - za, y1 - y0, fill=False, ec="k", lw=0.8, ls="--", zorder=4))
    res = _save(fig, path)
    for ls in lights:
        if ls.source == "trace":
            res.notes.append(f"{ls.tls_id}: program not static; phases drawn only where the bus observed them")
        elif ls.agreement is not None and ls.agreement < 0.99:
            res.notes.append(f"{ls.tls_id}: program matches only {ls.agreement:.1%} of the observed states")
    return res


def plot_fuel_rate(series: dict[str, pd.DataFrame], path: Path, title: str = "", hbefa: bool = False) -> PlotResult:
    """Paper Fig. 7b: fuel mass flow over time (engine model) and cumulative fuel; with
    ``hbefa`` also SUMO's HBEFA4 fuel of the same trace (dashed)."""
    plt = _plt()
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(12, 7.5), sharex=True, constrained_layout=True,
                                  gridspec_kw={"height_ratios": [2, 1.3]})
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        f = df["fuel_g_s"].to_numpy(float)
        t = df["time_s"].to_numpy(float)
        model = " engine model" if hbefa else ""
        ax.plot(t, f, color=c, lw=0.8, alpha=0.85, label=f"{label}{model}")
        dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.2
        total = np.nancumsum(f) * dt
        ax2.plot(t, total, color=c, lw=1.4, label=f"{label}{model}: {total[-1] if len(total) else 0:.0f} g")
        if hbefa:
            h = df["fuel_hbefa_g_s"].to_numpy(float)
            ax.plot(t, h, color=c, lw=0.8, alpha=0.55, ls="--", label=f"{label} HBEFA4")
            ch = np.nancumsum(h) * dt
            ax2.plot(t, ch, color=c, lw=1.2, ls="--", label=f"{label} HBEFA4: {ch[-1] if len(ch) else 0:.0f} g")
    ax.set_ylabel("fuel rate [g/s]")
    ax.set_title(title or ("Fuel mass flow rate: bus engine model (solid) and SUMO HBEFA4 (dashed)" if hbefa
                           else "Fuel mass flow rate (bus engine model)"))
    ax.legend(loc="upper right", fontsize=8, ncol=2 if hbefa else 1)
    ax.grid(alpha=0.3)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("cumulative fuel [g]")
    ax2.set_title("cumulative fuel")
    ax2.legend(loc="upper left", fontsize=8, ncol=2 if hbefa else 1)
    ax2.grid(alpha=0.3)
    return _save(fig, path)


_LINESTYLES = ["-", "--", "-.", (0, (5, 1.5, 1, 1.5, 1, 1.5))]


def _styles(series: dict) -> dict:
    """Line style per label: the lead dotted, each controller group (first word) its own style."""
    groups: dict[str, object] = {}
    out = {}
    for label in series:
        if label.lower().startswith("lead"):
            out[label] = ":"
            continue
        g = label.split()[0]
        if g not in groups:
            groups[g] = _LINESTYLES[len(groups) % len(_LINESTYLES)]
        out[label] = groups[g]
    return out


def plot_speed(series: dict[str, pd.DataFrame], path: Path, title: str = "", v_ref: bool = False,
               leader: bool = False) -> PlotResult:
    """Speed over time of every series with the first series' speed limit. ``v_ref``: also each
    series' reference speed (the green-wave / set speed the MPC tracks while driving free);
    ``leader``: without a ``lead`` series, the speed of what a single bus followed
    (``leader_speed_mps``, within the sensor range)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(12, 5.5 if v_ref else 5), constrained_layout=True)
    styles = _styles(series)
    first = True
    buses = [df for label, df in series.items() if not label.lower().startswith("lead")]
    if leader and len(buses) == 1 and "lead" not in series and buses[0]["leader_speed_mps"].notna().any():
        ax.plot(buses[0]["time_s"], buses[0]["leader_speed_mps"] * 3.6, color="0.45", lw=1.0, ls=":",
                label="leader (within sensor range)")
    for i, (label, df) in enumerate(series.items()):
        if first and len(df) and not label.lower().startswith("lead"):
            ax.plot(df["time_s"], df["speed_limit_mps"] * 3.6, "k--", lw=0.9, label="speed limit")
            first = False
        c = color_for(label, i)
        ax.plot(df["time_s"], df["speed_mps"] * 3.6, color=c, lw=1.1, ls=styles[label], label=label)
        if v_ref and not label.lower().startswith("lead") and df["v_ref_mps"].notna().any():
            ax.plot(df["time_s"], df["v_ref_mps"] * 3.6, color=c, lw=0.8, alpha=0.55, ls=(0, (2, 2)),
                    label=f"$v_{{ref}}$ {label}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [km/h]")
    ax.set_title(title or "Speed")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.0), hi * (1.3 if v_ref else 1.2))   # room for the legend above the speed limit
    ax.legend(loc="upper right", fontsize=8, ncol=3 if v_ref else 1)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_engine_map(path: Path, model=None) -> PlotResult:
    """Paper Fig. 3: BSFC map with the four gear regions (the ``sumo-eacc engine --plot`` figure)."""
    from ..bus.model import load_bus_model
    from ..commands.engine import plot as engine_plot

    model = model or load_bus_model()
    path = Path(path)
    engine_plot(model, path)
    return PlotResult(path=path, axes=[
        {"title": "BSFC [g/kWh]", "xlabel": "engine speed [rpm]", "ylabel": "engine torque [N·m]"},
        {"title": "gear regions", "xlabel": "vehicle speed v [m/s]", "ylabel": "traction force F_t [kN]"}])


# ------------------------------------------------------------------ figures of `sumo-eacc plot`
def data_note(summary: dict | None) -> str:
    """What a run really used when the reference data was missing ('' when everything was there):
    the built-in engine map instead of the ADVISOR one, a SUMO car instead of the replayed lead
    profile. Used in figure titles and in the compare / paper reports."""
    if not summary:
        return ""
    cfg = summary.get("config") or {}
    sc = cfg.get("scenario") or {}
    parts = []
    ref = str(cfg.get("engine_reference_map") or "")
    if ref.startswith("built-in"):
        parts.append("built-in engine map")
    if sc.get("lead_id") and sc.get("lead_profile") and not sc.get("lead_profile_used"):
        parts.append("lead: a SUMO car, not the recorded cycle")
    return ("no reference data: " + ", ".join(parts)) if parts else ""


def _title(base: str, note: str = "") -> str:
    return f"{base}\n({note})" if note else base


def sumocfg_files(sumocfg) -> tuple[Path | None, list[Path]]:
    """(net file, additional files) named by a SUMO configuration (relative to its folder)."""
    try:
        root = _open_xml(Path(sumocfg))
    except (OSError, ET.ParseError, TypeError):
        return None, []
    base = Path(sumocfg).parent
    net, adds = None, []
    for el in root.iter():
        tag = el.tag
        val = el.get("value", "")
        items = [x for x in val.replace(" ", ",").split(",") if x]
        paths = [Path(x) if Path(x).is_absolute() else base / x for x in items]
        if tag in ("net-file", "n", "net") and paths:
            net = paths[0]
        elif tag in ("additional-files", "a", "additional"):
            adds += paths
    return net, adds


def plot_engine_gear(series: dict[str, pd.DataFrame], path: Path, title: str = "") -> PlotResult:
    """Engine state (on/off: pulse and glide) and gear (the bus model's gear rule; 0 = standing or
    none feasible) over time."""
    plt = _plt()
    fig, (ax_e, ax_g) = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True, constrained_layout=True,
                                     gridspec_kw={"height_ratios": [1, 1.6]})
    n = len(series)
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        off = 0.06 * i - 0.03 * (n - 1)
        on = df["engine_on"].astype(int).to_numpy() + off
        ax_e.step(df["time_s"], on, where="post", color=c, lw=1.1, label=label)
        gear = np.maximum(df["gear"].to_numpy(float), 0) + off
        ax_g.step(df["time_s"], gear, where="post", color=c, lw=1.1, label=label)
    ax_e.set_yticks([0, 1], ["OFF", "ON"])
    ax_e.set_ylim(-0.4, 1.4)
    ax_e.set_ylabel("engine")
    ax_e.set_title(title or "Engine state and gear")
    ax_e.legend(loc="center right", fontsize=8)
    ax_g.set_ylabel("gear (0 = none)")
    ax_g.set_xlabel("time [s]")
    ax_g.set_title("gear of the bus model (rule-based gear choice)")
    ax_g.yaxis.get_major_locator().set_params(integer=True)
    ax_g.legend(loc="upper right", fontsize=8)
    for ax in (ax_e, ax_g):
        ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_forces(series: dict[str, pd.DataFrame], path: Path, title: str = "") -> PlotResult:
    """Traction force F_t and brake force F_b at the wheels (bus model, from the driven speed)."""
    plt = _plt()
    fig, (ax_t, ax_b) = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True, constrained_layout=True)
    styles = _styles(series)
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        ax_t.plot(df["time_s"], df["traction_N"] / 1e3, color=c, lw=0.9, ls=styles[label], label=label)
        ax_b.plot(df["time_s"], df["brake_N"] / 1e3, color=c, lw=0.9, ls=styles[label], label=label)
    ax_t.set_ylabel("traction $F_t$ [kN]")
    ax_t.set_title(title or "Traction and brake force at the wheels (bus model)")
    ax_t.legend(loc="upper right", fontsize=8)
    ax_b.set_ylabel("brake $F_b$ [kN]")
    ax_b.set_xlabel("time [s]")
    ax_b.set_title("brake force (service brakes; engine braking is not modelled)")
    ax_b.legend(loc="upper right", fontsize=8)
    for ax in (ax_t, ax_b):
        ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_gap(series: dict[str, pd.DataFrame], path: Path, d_max_m: float = 10.0, h_c_s: float = 2.0,
             title: str = "", sensor_range_m: float = 100.0) -> PlotResult | None:
    """Gap to the leader while following (leader within the sensor range) with the safe gap d_s
    (hard: ``safe_gap_m`` = d_min + h_s v) and the desired gap d_c = d_max + h_c v (soft).
    None when no series ever had a leader within range."""
    if not any(((df["leader_gap_m"] <= sensor_range_m) & df["leader_gap_m"].notna()).any() for df in series.values()):
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(12, 5.5), constrained_layout=True)
    styles = _styles(series)
    top = 0.0
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        gap = df["leader_gap_m"].to_numpy(float)
        gap = np.where(gap <= sensor_range_m, gap, np.nan)
        v = df["speed_mps"].to_numpy(float)
        following = np.isfinite(gap)
        ds = np.where(following, df["safe_gap_m"].to_numpy(float), np.nan)
        dc = np.where(following, d_max_m + h_c_s * v, np.nan)
        ax.plot(df["time_s"], gap, color=c, lw=1.2, ls=styles[label], label=f"gap $d_{{rel}}$ {label}")
        if i == 0 or len(series) <= 2:
            ax.fill_between(df["time_s"], ds, dc, where=following, color=c, alpha=0.10, lw=0)
            ax.plot(df["time_s"], ds, color="#d62728", lw=0.9, alpha=0.9 if i == 0 else 0.5,
                    label=f"safe gap $d_s$ (hard) {label}")
            ax.plot(df["time_s"], dc, color="#2ca02c", lw=0.9, ls="--", alpha=0.9 if i == 0 else 0.5,
                    label=f"desired gap $d_c$ (soft) {label}")
        if np.isfinite(gap).any():
            top = max(top, float(np.nanpercentile(gap, 99)))
    ax.set_ylim(0, min(sensor_range_m * 1.05, top * 1.3 + 5))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("gap to leader [m]")
    ax.set_title(title or "Gap to the leader while following (gaps: NaN = no leader within sensor range)")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def space_time_figure(series: dict[str, pd.DataFrame], lead: pd.DataFrame | None, net_file, additional_files,
                      path: Path, title: str = "", zoom: bool = True) -> PlotResult:
    """The space-time diagram (``plot_space_time``) with the phases of the lights the first series
    passed (re-read from the network's programs) and the bus stops on its route."""
    first = next((df for df in series.values() if len(df)), None)
    lights: list[LightSchedule] = []
    stops: list[StopMark] = []
    if first is not None:
        t0 = min(float(df["time_s"].min()) for df in series.values() if len(df))
        t1 = max(float(df["time_s"].max()) for df in series.values() if len(df))
        lights = light_schedules(first, net_file, list(additional_files or ()), t0, t1)
        stops = bus_stop_marks(first, list(additional_files or ()))
    st = dict(series)
    if lead is not None and len(lead):
        st["lead"] = lead
    return plot_space_time(st, lights, stops, path, zoom=[ls.tls_id for ls in lights[-2:]] if zoom else None,
                           title=title)


def plot_fleet_overview(buses: list[dict], series: dict[str, pd.DataFrame], path: Path, title: str = "") -> PlotResult:
    """Every bus of a fleet run: speeds over time, and per bus the fuel (engine model, HBEFA4),
    the trip and engine-off times, and the stops (served, missed, at red). ``buses``: the
    summary's per-bus entries."""
    plt = _plt()
    fig = plt.figure(figsize=(13, 9), constrained_layout=True)
    gs = fig.add_gridspec(2, 3, height_ratios=[1.3, 1])
    ax_v = fig.add_subplot(gs[0, :])
    for i, (label, df) in enumerate(series.items()):
        ax_v.plot(df["time_s"], df["speed_mps"] * 3.6, color=color_for(label, i), lw=1.0, label=label)
    ax_v.set_xlabel("time [s]")
    ax_v.set_ylabel("speed [km/h]")
    ax_v.set_title(title or "Fleet overview")
    ax_v.legend(loc="upper right", fontsize=8, ncol=min(6, max(1, len(series))))
    ax_v.grid(alpha=0.3)
    ids = [str(b.get("vehicle_id")) for b in buses]
    x = np.arange(len(ids))
    w = 0.38

    def vals(key):
        return np.array([np.nan if b.get(key) is None else float(b[key]) for b in buses])

    ax_f = fig.add_subplot(gs[1, 0])
    ax_f.bar(x - w / 2, vals("fuel_g"), w, label="engine model", color="#1f77b4")
    ax_f.bar(x + w / 2, vals("fuel_hbefa_g"), w, label="HBEFA4", color="#aec7e8")
    ax_f.set_ylabel("fuel [g]")
    ax_f.set_title("fuel per bus")
    ax_t = fig.add_subplot(gs[1, 1])
    ax_t.bar(x - w / 2, vals("trip_time_s"), w, label="trip time", color="#ff7f0e")
    ax_t.bar(x + w / 2, vals("engine_off_time_s"), w, label="engine off", color="#ffbb78")
    ax_t.set_ylabel("time [s]")
    ax_t.set_title("trip and engine-off time per bus")
    ax_s = fig.add_subplot(gs[1, 2])
    w3 = 0.27
    ax_s.bar(x - w3, vals("bus_stops_served"), w3, label="stops served", color="#2ca02c")
    ax_s.bar(x, vals("bus_stops_missed"), w3, label="stops missed", color="#d62728")
    ax_s.bar(x + w3, vals("stops_at_red"), w3, label="stops at red", color="#ffbf00")
    ax_s.set_ylabel("count")
    ax_s.set_title("stops per bus")
    for ax in (ax_f, ax_t, ax_s):
        ax.set_xticks(x, ids, rotation=30 if len(ids) > 4 else 0, fontsize=8)
        ax.set_xlabel("bus")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3, axis="y")
    return _save(fig, path)
