"""The figures of ``sumo-eacc plot``: a run folder (one set per bus, a fleet overview with several)
or a compare folder (the controllers overlaid), from the folders' summary.json and traces."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import InputError
from .common import _title, data_note, vehicle_trace
from .lights import sumocfg_files
from .series import plot_engine_gear, plot_forces, plot_fuel_rate, plot_gap, plot_speed
from .space_time import plot_fleet_overview, space_time_figure

#: figure kind -> file name (per bus / per compare folder)
KINDS = {"speed": "speed.png", "space_time": "space_time.png", "engine": "engine_gear.png",
         "forces": "forces.png", "fuel": "fuel.png", "gap": "gap.png"}


@dataclass
class Figures:
    out_dir: Path
    files: list[Path] = field(default_factory=list)
    axes: dict[str, list[dict]] = field(default_factory=dict)   # file name (relative) -> axes labels
    notes: list[str] = field(default_factory=list)


def _read_json(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: unreadable ({' '.join(str(exc).split())})") from None


def _trace_file(run_dir: Path) -> Path | None:
    return next((run_dir / n for n in ("trace.parquet", "trace.csv") if (run_dir / n).is_file()), None)


def _load_run(run_dir: Path):
    from ...cosim.record import read_trace

    summary = _read_json(run_dir / "summary.json")
    tf = _trace_file(run_dir)
    if tf is None:
        raise InputError(f"{run_dir}: summary.json without trace.parquet or trace.csv")
    try:
        trace = read_trace(tf)
    except Exception as exc:  # noqa: BLE001 - a damaged file is bad input
        raise InputError(f"{tf}: cannot read the trace ({' '.join(str(exc).split())})") from None
    return summary, trace


def _network(summary: dict):
    """(net file, additional files, scenario name) of the run, from its configuration."""

    sc = (summary.get("config") or {}).get("scenario") or {}
    cfg = sc.get("sumocfg")
    net, adds = sumocfg_files(cfg) if cfg else (None, [])
    return net, adds, sc.get("name") or "run"


def _gap_params(summary: dict) -> tuple[float, float, float]:
    from ...mpc.settings import MPCSettings

    d = MPCSettings()
    cfg = summary.get("config") or {}
    st = cfg.get("settings") or (cfg.get("controller") or {}).get("settings") or {}
    return (float(st.get("d_max_m", d.d_max_m)), float(st.get("h_c_s", d.h_c_s)),
            float(cfg.get("sensor_range_m") or d.sensor_range_m))


def _draw_set(figs: Figures, folder: Path, series: dict, lead, net, adds, title: str, note: str,
              gap_params) -> None:
    """The six kinds of figure for one set of overlaid series into ``folder``."""
    def add(res, name):
        if res is None:
            return
        rel = str(res.path.relative_to(figs.out_dir))
        figs.files.append(res.path)
        figs.axes[rel] = res.axes
        figs.notes += [f"{rel}: {n}" for n in res.notes]

    t = _title
    speed_series = dict(series)
    if lead is not None and len(lead):
        speed_series["lead"] = lead
    add(plot_speed(speed_series, folder / KINDS["speed"], title=t(f"{title}: speed, reference speed "
                                                                         "v_ref and leader", note),
                         v_ref=True, leader=True), KINDS["speed"])
    if net is None:
        figs.notes.append(f"{folder.name}: the network file is unknown; space-time diagram without signal phases")
    add(space_time_figure(series, lead, net, adds, folder / KINDS["space_time"],
                                title=t(f"{title}: space-time diagram with signal phases and bus stops", note)),
        KINDS["space_time"])
    add(plot_engine_gear(series, folder / KINDS["engine"], title=t(f"{title}: engine state (pulse and "
                                                                         "glide) and gear", note)), KINDS["engine"])
    add(plot_forces(series, folder / KINDS["forces"], title=t(f"{title}: traction and brake force at the "
                                                                    "wheels (bus model)", note)), KINDS["forces"])
    add(plot_fuel_rate(series, folder / KINDS["fuel"], hbefa=True,
                             title=t(f"{title}: fuel rate, engine model (solid) and SUMO HBEFA4 (dashed)", note)),
        KINDS["fuel"])
    d_max, h_c, rng = gap_params
    res = plot_gap(series, folder / KINDS["gap"], d_max_m=d_max, h_c_s=h_c, sensor_range_m=rng,
                         title=t(f"{title}: gap to the leader with the safe gap d_s and desired gap d_c", note))
    if res is None:
        stale = folder / KINDS["gap"]
        if stale.exists():
            stale.unlink()
        figs.notes.append(f"{folder.relative_to(figs.out_dir) if folder != figs.out_dir else '.'}: no leader "
                          f"within the {rng:g} m sensor range: no gap figure")
    add(res, KINDS["gap"])


def plot_run(run_dir: Path, out_dir: Path | None = None) -> Figures:
    """Figures of one run folder (see module doc)."""
    run_dir = Path(run_dir)
    summary, trace = _load_run(run_dir)
    out = Path(out_dir) if out_dir else run_dir / "plots"
    figs = Figures(out)
    net, adds, name = _network(summary)
    ctrl = (summary.get("config") or {}).get("controller_name") or \
        ((summary.get("config") or {}).get("controller") or {}).get("name") or "bus"
    note = data_note(summary)
    buses = trace[trace["role"] == "bus"]
    ids = list(dict.fromkeys(buses["vehicle_id"]))
    if not ids:
        raise InputError(f"{run_dir}: the trace has no bus rows (the bus never departed?)")
    lead = vehicle_trace(trace, "lead") if (trace["role"] == "lead").any() else None
    gp = _gap_params(summary)
    per_bus = {vid: vehicle_trace(trace, vehicle_id=vid) for vid in ids}
    if len(ids) == 1:
        _draw_set(figs, out, {ctrl: per_bus[ids[0]]}, lead, net, adds, f"{name} / {ctrl}", note, gp)
        return figs
    for vid in ids:
        _draw_set(figs, out / _safe(vid), {f"{ctrl} {vid}": per_bus[vid]}, lead, net, adds,
                  f"{name} / {ctrl} / bus {vid}", note, gp)
    res = plot_fleet_overview(summary.get("buses") or [], per_bus, out / "fleet_overview.png",
                                    title=_title(f"{name} / {ctrl}: fleet of {len(ids)} buses", note))
    figs.files.append(res.path)
    figs.axes["fleet_overview.png"] = res.axes
    res = space_time_figure(per_bus, None, net, adds, out / "fleet_space_time.png", zoom=False,
                                  title=_title(f"{name} / {ctrl}: every bus, signal phases of the first "
                                                     f"bus's lights", note))
    figs.files.append(res.path)
    figs.axes["fleet_space_time.png"] = res.axes
    firsts = {str(df["edge"].iloc[0]) for df in per_bus.values() if len(df)}
    if len(firsts) > 1:
        figs.notes.append("fleet_space_time.png: the buses start on different edges; their distances are each "
                          "measured from their own first edge")
    return figs


def plot_compare(cmp_dir: Path, out_dir: Path | None = None) -> Figures:
    """Figures of a compare folder: the controllers overlaid (first bus of each run; per bus when
    the runs have several)."""
    cmp_dir = Path(cmp_dir)
    info = _read_json(cmp_dir / "compare.json")
    out = Path(out_dir) if out_dir else cmp_dir / "plots"
    figs = Figures(out)
    runs = {}
    for c in info.get("controllers") or []:
        d = Path((info.get("runs") or {}).get(c) or cmp_dir / "runs" / c)
        if not d.is_absolute() and not d.exists():
            d = cmp_dir / d
        if not (d / "summary.json").is_file() or _trace_file(d) is None:
            figs.notes.append(f"{c}: no finished run in {d}; left out")
            continue
        runs[c] = _load_run(d)
    if not runs:
        raise InputError(f"{cmp_dir}: no finished run of {', '.join(info.get('controllers') or []) or 'any controller'}")
    first_summary = next(iter(runs.values()))[0]
    net, adds, name = _network(first_summary)
    note = data_note(first_summary)
    lead = None
    ids: list[str] = []
    for _, tr in runs.values():
        if lead is None and (tr["role"] == "lead").any():
            lead = vehicle_trace(tr, "lead")
        ids += [v for v in dict.fromkeys(tr[tr["role"] == "bus"]["vehicle_id"]) if v not in ids]
    gp = _gap_params(first_summary)
    title = f"{name}: {', '.join(runs)}"
    if len(ids) <= 1:
        series = {c: vehicle_trace(tr) for c, (_, tr) in runs.items() if (tr["role"] == "bus").any()}
        _draw_set(figs, out, series, lead, net, adds, title, note, gp)
        return figs
    for vid in ids:
        series = {c: vehicle_trace(tr, vehicle_id=vid) for c, (_, tr) in runs.items()
                  if (tr["vehicle_id"] == vid).any()}
        _draw_set(figs, out / _safe(vid), series, lead, net, adds, f"{title} / bus {vid}", note, gp)
    return figs


def _safe(vid: str) -> str:
    return "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in str(vid)) or "bus"


def plot_folder(folder, out_dir=None) -> Figures:
    """A run folder or a compare folder (see module doc)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise InputError(f"{folder}: not a folder (give a run folder or a compare folder)")
    if (folder / "compare.json").is_file():
        return plot_compare(folder, out_dir)
    if (folder / "summary.json").is_file():
        return plot_run(folder, out_dir)
    if (folder / "results.parquet").is_file() or (folder / "study.json").is_file():
        raise InputError(f"{folder} is a sweep folder: 'sumo-eacc report {folder}' draws its figures; "
                         f"'sumo-eacc plot {folder}/runs/<run_id>' those of one run")
    raise InputError(f"{folder}: neither a run folder (summary.json + trace) nor a compare folder (compare.json)")
