"""One run's numbers for the paper's tables: its summary plus what only the trace shows (solve-time
statistics over the solved steps, the green-wave share after BS2, the fuel split, the RMS jerk)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict
from pathlib import Path

import numpy as np

from ..runs import RunOutcome
from ..savings import incomplete_reason
from .plan import FOLLOW_KEEP_UP, WINDOW_S

#: the sample time: a step that takes longer is not real-time capable
STEP_MS = 200.0
#: the bus stop after which the paper's bus has lost its leader (Fig. 7)
LOST_LEADER_STOP = "BS2"
#: summary keys copied into a run's detail as they are
SUMMARY_KEYS = ("fuel_g", "fuel_hbefa_g", "fuel_l_per_100km", "distance_km", "trip_time_s", "engine_off_time_s",
                "stops_at_red", "bus_stops_served", "bus_stops_missed", "collisions", "red_light_violations",
                "emergency_brakes", "sumo_overrides", "teleports", "min_gap_margin_m", "fallbacks", "lead",
                "route_completed", "route_fraction", "arrival_s", "stalled_s", "bus_stops_planned",
                "fuel_parts_g", "engine_off_steps", "engine_off_traction_steps", "engine_restarts", "start_stop",
                "fuel_cutoff", "solver_inaccurate_warnings")


def read_run_trace(run_dir: Path):
    """The run's trace (parquet or csv), None when it has none."""
    from ...cosim.record import read_trace

    for name in ("trace.parquet", "trace.csv"):
        if (run_dir / name).is_file():
            return read_trace(run_dir / name)
    return None


def fuel_split(df, dt: float) -> dict:
    """Where one vehicle's engine-model fuel goes: standstill, coasting/braking with the engine on
    (F_t <= 0 while moving: the zero-torque fuel unless a cut-off is set), the rest."""
    v = df["speed_mps"].to_numpy(float)
    on = df["engine_on"].to_numpy(bool)
    f = np.nan_to_num(df["fuel_g_s"].to_numpy(float)) * dt
    tr = np.nan_to_num(df["traction_N"].to_numpy(float))
    still = v < 0.05
    coast = ~still & on & (tr <= 1e-6)
    return {"standstill_s": float(still.sum() * dt), "fuel_standstill_g": float(f[still].sum()),
            "engine_off_standstill_s": float((still & ~on).sum() * dt),
            "engine_off_moving_s": float((~still & ~on).sum() * dt),
            "coast_engine_on_s": float(coast.sum() * dt), "fuel_coast_engine_on_g": float(f[coast].sum()),
            "fuel_moving_g": float(f[~still].sum())}


def wheel_work(df, dt: float) -> dict:
    """Positive traction work and service-brake work at the wheel [MJ]: how much the speed profile
    itself asks of the engine and throws away (a smoother profile needs less of both)."""
    v = np.nan_to_num(df["speed_mps"].to_numpy(float))
    tr = np.nan_to_num(df["traction_N"].to_numpy(float))
    br = np.nan_to_num(df["brake_N"].to_numpy(float))
    return {"traction_MJ": float((np.clip(tr, 0, None) * v).sum() * dt / 1e6),
            "brake_MJ": float((np.abs(br) * v).sum() * dt / 1e6)}


def solve_stats(ms: np.ndarray) -> dict:
    """Median, mean, p95, p99, max of per-step controller times and the steps over the sample time."""
    ms = ms[np.isfinite(ms)]
    if not len(ms):
        return {"median": None, "mean": None, "p95": None, "p99": None, "max": None, "steps": 0, "over_200ms": 0}
    return {"median": float(np.median(ms)), "mean": float(ms.mean()), "p95": float(np.percentile(ms, 95)),
            "p99": float(np.percentile(ms, 99)), "max": float(ms.max()), "steps": int(len(ms)),
            "over_200ms": int((ms > STEP_MS).sum())}


def green_wave_after(bus, stop_id: str = LOST_LEADER_STOP) -> dict:
    """The bus's steps after it served ``stop_id``, dwell excluded: how many, by ``mode``, and the
    share with the green-wave reference active (``mode == "green-wave"``); share None when the bus
    never served that stop (e.g. a truncated run)."""
    bus = bus.sort_values("time_s", kind="stable")
    served = np.flatnonzero(bus["ev_stop_served"].astype(str).to_numpy() == stop_id)
    if not len(served):
        return {"share": None, "steps": 0, "modes": {}, "note": f"{stop_id} never served"}
    after = bus.iloc[served[0] + 1:]
    modes = after["mode"].astype(str)
    modes = modes[modes != "dwell"]
    counts = {str(k): int(v) for k, v in modes.value_counts().sort_index().items()}
    n = int(len(modes))
    return {"share": float((modes == "green-wave").sum() / n) if n else None, "steps": n, "modes": counts,
            "note": None}


def _spec_file(d: dict, run_dir: Path) -> None:
    try:
        sj = json.loads((run_dir / "spec.json").read_text())
    except (OSError, ValueError):
        return
    d["wall_s"] = d["wall_s"] or sj.get("wall_s")
    d["cpu_s"] = sj.get("cpu_s")
    d["finished_unix"] = sj.get("finished_unix")
    if d["cpu_s"] and d["wall_s"]:
        d["cpu_share"] = d["cpu_s"] / d["wall_s"]


def _trace_detail(d: dict, trace, cfg: dict, summary: dict) -> None:
    """What only the trace shows (see the module doc), into ``d``."""
    from ..plots import rms_jerk

    bus = trace[trace["role"] == "bus"]
    status = bus["solver_status"].astype(str)
    # steps where the controller really solved: not the dwell steps it skips (solve_ms 0)
    solved = bus[bus["solve_ms"].notna() & (status != "skipped")]
    d["solve_ms_summary"] = dict(d["solve_ms"])   # the driver's summary
    d["solve_ms"] = solve_stats(solved["solve_ms"].to_numpy(float))
    d["solve_ms"]["skipped_steps"] = int((status == "skipped").sum())
    stat = bus.loc[bus["solve_ms"].notna(), "solver_status"].astype(str).value_counts().sort_index()
    d["solver_status_counts"] = {str(k): int(v) for k, v in stat.items()}
    d["solve_ms"]["limit_hits"] = int(sum(v for k, v in stat.items() if "limit" in str(k).lower()))
    w = solve_stats(solved[solved["time_s"] <= WINDOW_S]["solve_ms"].to_numpy(float))
    d["solve_ms_window"] = {"until_s": WINDOW_S, **w}
    d["arrived"] = (bool(summary["route_completed"]) if summary.get("route_completed") is not None else
                    bool(len(bus)) and float(bus["time_s"].max()) < float(cfg.get("until_s") or math.inf) - 0.3)
    d["rms_jerk_mps3"] = rms_jerk(bus.sort_values("time_s"))
    dt = float(cfg.get("step_length_s", 0.2))
    d["idle_time_s"] = float(((bus["speed_mps"] < 0.05) & bus["engine_on"]).sum()) * dt
    modes = bus["mode"].astype(str)
    d["follow_share"] = float(modes.str.startswith("follow").mean()) if len(bus) else None
    d["green_wave_after_bs2"] = green_wave_after(bus)
    d["fuel_split"] = fuel_split(bus, dt)
    d["work_MJ"] = wheel_work(bus, dt)
    lead = trace[trace["role"] == "lead"]
    if len(lead):
        d["lead_fuel_split"] = fuel_split(lead, dt)
        d["lead_work_MJ"] = wheel_work(lead, dt)


def run_detail(o: RunOutcome, trace=None) -> dict:
    """A run's entry of ``results.json["runs"]``."""
    d = {"spec": asdict(o.spec), "status": o.status, "dir": str(o.out_dir), "wall_s": o.wall_s, "error": o.error}
    s = o.summary
    if s is None:
        return d
    from ..plots import data_note

    d["summary_path"] = str(o.out_dir / "summary.json")
    d["data_note"] = data_note(s)   # '' unless reference data was missing (built-in map, SUMO car as lead)
    _spec_file(d, o.out_dir)
    sm = s.get("solve_ms") or {}
    cfg = s.get("config") or {}
    d.update({k: s.get(k) for k in SUMMARY_KEYS})
    d.update({"solve_ms": {"median": sm.get("median"), "p95": sm.get("p95"), "max": sm.get("max")},
              "solver": cfg.get("solver"), "until_s": cfg.get("until_s"),
              "solver_mode": (((cfg.get("controller") or {}).get("settings") or {}).get("solver_mode")
                              or (cfg.get("settings") or {}).get("solver_mode")),
              "restart_fuel_g": ((cfg.get("fuel_accounting") or {}).get("restart_fuel_g_resolved")),
              "git": (s.get("versions") or {}).get("git"), "route_note": incomplete_reason(s)})
    if trace is not None:
        _trace_detail(d, trace, cfg, s)
    return d


def following_incomplete(r: dict, lead: dict, profile_end_s: float | None) -> str | None:
    """Table I: why a following run may not be compared with its preceding vehicle; None when it
    may. following_straight (4 km) is longer than the lead's cycle (2.6 km) by design, so a run is
    complete when it lasted to the end of the cycle and the host covered at least
    ``FOLLOW_KEEP_UP`` of the preceding vehicle's distance; without a lead profile (no data dir)
    the lead is a SUMO car and the host must complete its route."""
    if profile_end_s is None:
        return incomplete_reason(r)
    until = r.get("until_s")
    if until is None or float(until) < profile_end_s - 0.5:
        return (f"run cut at {'n/a' if until is None else f'{float(until):.0f}'} s, before the end of the "
                f"preceding vehicle's cycle ({profile_end_s:.0f} s)")
    d, dl = r.get("distance_km"), lead.get("distance_km")
    if d is None or not dl:
        return "no distance of the host or the preceding vehicle"
    if d < FOLLOW_KEEP_UP * dl:
        return (f"the host covered only {d / dl * 100:.0f} % of the preceding vehicle's distance "
                f"({d:.3f} of {dl:.3f} km)")
    return None
