"""Space-time figures: the diagram with signal phases and bus stops (paper Fig. 7a), the same
from a trace and the scenario's files, and the fleet overview."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .common import STATE_COLORS, PlotResult, _plt, _save, _styles, color_for
from .lights import LightSchedule, StopMark, bus_stop_marks, light_schedules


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
