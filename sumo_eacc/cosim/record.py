"""Per-step trace, the summary computed from it, and atomic result files.

Row semantics (one row per vehicle per 0.2 s step, at ``time_s`` = SUMO time after the step):
kinematics (``speed_mps``, ``accel_mps2`` = SUMO's acceleration over the step that just ended),
``engine_on`` (the engine state in effect over that step, i.e. commanded one step earlier),
and the fuel columns describe the step that *ended* at ``time_s``; the command columns
(``cmd_speed_mps``, ``applied_speed_mps``, ``v_ref_mps``, ``mode``, ``solve_ms``,
``solver_status``, ``fallback_level``) are the decision taken *at* ``time_s``. Fuel of a run is
therefore ``sum(fuel_g_s) * step_length``. ``role`` is ``bus`` (controlled or peer) or ``lead``.
Liveness columns (``cosim.liveness``): ``route_length_m`` and ``stops_planned`` (constant per bus,
read at departure), ``stop_distance_m`` (front to the next stop's serving point, <= 0 inside it),
``ev_arrived`` (1 on a bus's last row when it left by arriving at the end of its route).
Junctions (``cosim.junction``): ``junction_stop_m`` (front to where the bus must halt for a foe
in a conflict area or a blocked exit; NaN: none) and ``junction_reason`` (``foe``/``exit``/``link``; docs/outputs.md).

``summarize(trace, config)`` needs only the trace and the run config, so a trace alone can be
re-summarized. ``write_results`` writes ``trace.parquet`` (or ``.csv``) and ``summary.json``
into temp files in the output folder and moves them into place with ``os.replace`` while
SIGINT is deferred: an interrupted run leaves the previous complete results or the new ones.
"""

from __future__ import annotations

import json
import math
import os
import signal
import tempfile
import threading
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd

from . import liveness, schedule, trip_time
from .monitors import EVENT_COLUMNS

TRACE_COLUMNS = (
    "time_s", "vehicle_id", "role", "edge", "lane_pos_m", "distance_m", "speed_mps", "accel_mps2",
    "grade_rad", "speed_limit_mps", "traction_N", "brake_N", "engine_on", "gear", "fuel_g_s",
    "fuel_hbefa_g_s", "leader_id", "leader_gap_m", "leader_speed_mps", "v_ref_mps", "mode",
    "next_tls", "next_tls_state", "next_tls_distance_m", "stop_id", "dwell_remaining_s",
    "cmd_speed_mps", "applied_speed_mps", "supervisor", "solve_ms", "solver_status",
    "fallback_level", "safe_gap_m", "route_length_m", "stops_planned", "stop_distance_m", "ev_arrived",
    "junction_stop_m", "junction_reason",
) + EVENT_COLUMNS

DIESEL_DENSITY_G_PER_L = 832.0


class Recorder:
    """Collects trace rows (column lists; cheap appends)."""

    def __init__(self):
        self.rows: list[dict] = []

    def add(self, row: dict) -> None:
        self.rows.append(row)

    def mark_last(self, vehicle_id: str, column: str, value) -> bool:
        for row in reversed(self.rows):
            if row["vehicle_id"] == vehicle_id:
                row[column] = value
                return True
        return False

    def frame(self) -> pd.DataFrame:
        df = pd.DataFrame.from_records(self.rows, columns=list(TRACE_COLUMNS))
        return normalize_trace(df)


def trace_row(st, role: str, engine_on: bool, cmd, mode: str, applied: float, reason: str,
              safe_gap: float) -> dict:
    """One trace row from the sensed values ``st`` (``observe.Sensed``) and the command ``cmd``
    (``mpc.observation.Command`` or None) of a step; the event columns are added by the caller."""
    nan = float("nan")
    return {
        "time_s": st.time_s, "vehicle_id": st.vehicle_id, "role": role, "edge": st.edge,
        "lane_pos_m": st.lane_pos_m, "distance_m": st.distance_m, "speed_mps": st.speed_mps,
        "accel_mps2": st.accel_mps2, "grade_rad": st.grade_rad, "speed_limit_mps": st.speed_limit_mps,
        "traction_N": nan, "brake_N": nan, "engine_on": engine_on, "gear": -1, "fuel_g_s": nan,
        "fuel_hbefa_g_s": st.fuel_hbefa_g_s,
        "leader_id": st.leader_id, "leader_gap_m": st.leader_gap_m, "leader_speed_mps": st.leader_speed_mps,
        "v_ref_mps": cmd.v_ref_mps if cmd else nan, "mode": mode,
        "next_tls": st.next_tls, "next_tls_state": st.next_tls_state,
        "next_tls_distance_m": st.next_tls_distance_m, "stop_id": st.stop_id,
        "dwell_remaining_s": st.dwell_remaining_s,
        "cmd_speed_mps": cmd.speed_mps if cmd else nan, "applied_speed_mps": applied,
        "supervisor": reason, "solve_ms": cmd.solve_ms if cmd else nan,
        "solver_status": cmd.status if cmd else "", "fallback_level": cmd.fallback_level if cmd else 0,
        "safe_gap_m": safe_gap,
        "route_length_m": nan, "stops_planned": 0, "stop_distance_m": nan, "ev_arrived": 0,
        # cosim.junction (via observe): where the bus must halt for a junction, and why
        "junction_stop_m": getattr(st, "junction_stop_m", nan), "junction_reason": getattr(st, "junction_reason", ""),
    }


_STR_COLS = ("vehicle_id", "role", "edge", "leader_id", "mode", "next_tls", "next_tls_state",
             "stop_id", "supervisor", "solver_status", "ev_stop_served", "ev_stop_missed", "junction_reason")
_INT_COLS = ("gear", "fallback_level", "ev_collision", "ev_red_light", "ev_stop_at_red",
             "ev_emergency_brake", "ev_sumo_override", "ev_teleport", "ev_vanished", "ev_cut_in",
             "ev_leader_vanished", "ev_program_change", "stops_planned", "ev_arrived")
_BOOL_COLS = ("engine_on", "speeding")


def normalize_trace(df: pd.DataFrame) -> pd.DataFrame:
    """Fixed dtypes (also after a CSV round trip: empty strings come back as NaN)."""
    df = df.copy()
    for c in _STR_COLS:
        if c in df:
            col = df[c].astype(object)
            df[c] = col.where(col.notna(), "").astype(str)
    for c in _INT_COLS:
        if c in df:
            df[c] = pd.to_numeric(df[c], errors="coerce").fillna(0).astype("int64")
    for c in _BOOL_COLS:
        if c in df:
            col = df[c]
            if col.dtype == object:
                col = col.map(lambda x: str(x).lower() in ("true", "1", "1.0"))
            df[c] = col.fillna(False).astype(bool)
    for c in df.columns:
        if c not in _STR_COLS and c not in _INT_COLS and c not in _BOOL_COLS:
            df[c] = pd.to_numeric(df[c], errors="coerce").astype("float64")
    return df


def read_trace(path: Path) -> pd.DataFrame:
    path = Path(path)
    if path.suffix == ".csv":
        return normalize_trace(pd.read_csv(path, dtype={c: str for c in _STR_COLS}))
    return normalize_trace(pd.read_parquet(path))


# ------------------------------------------------------------------------------------ summary
def _f(x):
    """JSON-safe float (NaN/inf -> None), rounded to stable 9 significant digits."""
    if x is None:
        return None
    x = float(x)
    if not math.isfinite(x):
        return None
    return float(f"{x:.9g}")


def _vehicle_summary(df: pd.DataFrame, dt: float, density: float, config: dict | None = None) -> dict:
    dist_km = float(df["distance_m"].max() - df["distance_m"].min()) / 1000.0 if len(df) else 0.0
    fuel = float(np.nansum(df["fuel_g_s"].to_numpy())) * dt
    fuel_known = bool(df["fuel_g_s"].notna().any())
    hbefa = float(np.nansum(df["fuel_hbefa_g_s"].to_numpy())) * dt
    margin = df["gap_margin_m"].to_numpy()
    margin = margin[np.isfinite(margin)]
    solve = _solved_ms(df)
    levels = df["fallback_level"].to_numpy()
    by_level = {str(k): int((levels == k).sum()) for k in (1, 2, 3)}
    served = [s for s in df["ev_stop_served"] if s]
    missed = [s for s in df["ev_stop_missed"] if s]
    out = {
        "distance_km": _f(dist_km),
        "trip_time_s": _f(len(df) * dt),
        "fuel_g": _f(fuel) if fuel_known else None,
        "fuel_l_per_100km": _f(fuel / density / dist_km * 100.0) if fuel_known and dist_km > 0 else None,
        "fuel_hbefa_g": _f(hbefa),
        "engine_off_time_s": _f(float((~df["engine_on"]).sum()) * dt),
        "collisions": int(df["ev_collision"].sum()),
        "red_light_violations": int(df["ev_red_light"].sum()),
        "bus_stops_served": len(served),
        "bus_stops_missed": len(missed),
        "served_stops": served,
        "missed_stops": missed,
        "stops_at_red": int(df["ev_stop_at_red"].sum()),
        "min_gap_margin_m": _f(margin.min()) if len(margin) else None,
        "emergency_brakes": int(df["ev_emergency_brake"].sum()),
        "sumo_overrides": int(df["ev_sumo_override"].sum()),
        "speeding_time_s": _f(float(df["speeding"].sum()) * dt),
        "teleports": int(df["ev_teleport"].sum()),
        "vanished": int(df["ev_vanished"].sum()),
        "cut_ins": int(df["ev_cut_in"].sum()),
        "leader_vanished": int(df["ev_leader_vanished"].sum()),
        "program_changes": int(df["ev_program_change"].sum()) if "ev_program_change" in df else 0,
        "fallbacks": {"total": int((levels > 0).sum()), "by_level": by_level},
        "solve_ms": {
            "median": _f(np.median(solve)) if len(solve) else None,
            "p95": _f(np.percentile(solve, 95)) if len(solve) else None,
            "max": _f(solve.max()) if len(solve) else None,
        },
    }
    out.update(_engine_summary(df, dt, config))
    out.update(liveness.route_summary(df, dt))
    out.update(liveness.stall_summary(df, dt, config))
    # seconds the bus stood (< 0.1 m/s) with its front on an internal junction lane, and how much
    # of it a foe, SUMO's junction model or a standing vehicle ahead forced (cosim.liveness)
    out.update(liveness.junction_standing(df, dt, config))
    # the trip time in parts: moving, and standing at stops, at red lights, ... (cosim.trip_time)
    out.update(trip_time.trip_time_budget(df, dt, config))
    # arrival and departure at each stop served (cosim.schedule; schedule adherence against a peer)
    out["stop_times"] = schedule.stop_times(df)
    return out


def _engine_summary(df: pd.DataFrame, dt: float, config: dict | None) -> dict:
    """Engine-state counts and the fuel parts of ``bus.fuel.fuel_parts`` (traces made before the
    fuel accounting existed have no such columns: nothing is added)."""
    if "fuel_allon_g_s" not in df or "engine_restart" not in df:
        return {}
    from ..bus.fuel import fuel_parts

    acc = (config or {}).get("fuel_accounting") or {}
    restart_g = float(acc.get("restart_fuel_g_resolved") or acc.get("restart_fuel_g") or 0.0)
    on = df["engine_on"].to_numpy(bool)
    parts = fuel_parts(dt, df["fuel_g_s"].to_numpy(float), df["fuel_allon_g_s"].to_numpy(float), on,
                       df["standstill"].to_numpy(bool), df["engine_restart"].to_numpy(bool), restart_g)
    return {"engine_off_steps": int((~on).sum()),
            "engine_off_traction_steps": int(df["engine_off_traction"].to_numpy(bool).sum()),
            "beyond_engine_steps": int(df["beyond_engine"].to_numpy(bool).sum()) if "beyond_engine" in df else 0,
            "engine_restarts": parts["restarts"],
            "fuel_parts_g": {k: _f(v) for k, v in parts.items() if k != "restarts"}}


def _events(s: dict) -> dict:
    """Simulator events survived by the run, in one place (the same numbers as the flat keys)."""
    return {"bus_removed": s["vanished"], "teleports": s["teleports"], "leader_lost": s["leader_vanished"],
            "cut_ins": s["cut_ins"], "program_changes": s["program_changes"]}


_SUM_KEYS = ("distance_km", "fuel_g", "fuel_hbefa_g", "engine_off_time_s", "engine_off_steps",
             "engine_off_traction_steps", "beyond_engine_steps", "engine_restarts", "collisions",
             "red_light_violations", "bus_stops_served", "bus_stops_missed", "stops_at_red",
             "emergency_brakes", "sumo_overrides", "speeding_time_s", "junction_standing_s", "junction_yield_s",
             "junction_standing_unforced_s", "teleports", "vanished",
             "cut_ins", "leader_vanished", "program_changes")


def _solved_ms(df: pd.DataFrame) -> np.ndarray:
    """Controller step times of the steps it actually solved (dwell steps are "skipped", 0 ms)."""
    solve = df["solve_ms"].to_numpy(dtype=float)
    keep = np.isfinite(solve)
    if "solver_status" in df:
        keep &= (df["solver_status"].astype(str) != "skipped").to_numpy()
    return solve[keep]


def safety_failure(buses_df: pd.DataFrame) -> str | None:
    """A collision of a controlled bus, anywhere (inside a junction or not), fails the run
    (issue 20): one line saying so (``summary["failure"]``; ``sumo-eacc run`` then exits 1),
    else None."""
    hits = buses_df[buses_df["ev_collision"].fillna(0).astype(int) > 0]
    if not len(hits):
        return None
    n = int(hits["ev_collision"].astype(int).sum())
    first = hits.iloc[0]
    return (f"{n} collision{'s' if n > 1 else ''} of controlled buses (first: {first['vehicle_id']} at "
            f"t={float(first['time_s']):.1f} s on {first['edge']})")


def summarize(trace: pd.DataFrame, config: dict, versions: dict | None = None) -> dict:
    """The run summary, from the trace and the run config only (see module doc).

    Top-level metrics are fleet totals (sums; min for the gap margin; trip time = the longest);
    ``buses`` lists each bus. ``lead`` is the lead's own trace through the same bus model.
    """
    trace = normalize_trace(trace)
    dt = float(config.get("step_length_s", 0.2))
    density = float(config.get("fuel_density_g_per_L") or DIESEL_DENSITY_G_PER_L)
    buses_df = trace[trace["role"] == "bus"]
    per_bus = []
    for vid, df in buses_df.groupby("vehicle_id", sort=False):
        s = _vehicle_summary(df, dt, density, config)
        per_bus.append({"vehicle_id": vid, **s})
    out: dict = {}
    if per_bus:
        for k in _SUM_KEYS:
            if k not in per_bus[0]:  # engine counts of a trace made before the fuel accounting
                continue
            vals = [b[k] for b in per_bus]
            out[k] = None if any(v is None for v in vals) else _f(sum(vals)) if isinstance(vals[0], float) else sum(vals)
        out["trip_time_s"] = _f(max(b["trip_time_s"] for b in per_bus))
        fuel, dist = out["fuel_g"], out["distance_km"]
        out["fuel_l_per_100km"] = _f(fuel / density / dist * 100.0) if fuel is not None and dist else None
        margins = [b["min_gap_margin_m"] for b in per_bus if b["min_gap_margin_m"] is not None]
        out["min_gap_margin_m"] = _f(min(margins)) if margins else None
        levels = buses_df["fallback_level"].to_numpy()
        out["fallbacks"] = {"total": int((levels > 0).sum()),
                            "by_level": {str(k): int((levels == k).sum()) for k in (1, 2, 3)}}
        solve = _solved_ms(buses_df)
        out["solve_ms"] = {"median": _f(np.median(solve)) if len(solve) else None,
                           "p95": _f(np.percentile(solve, 95)) if len(solve) else None,
                           "max": _f(solve.max()) if len(solve) else None}
        out["served_stops"] = [s for b in per_bus for s in b["served_stops"]]
        out["missed_stops"] = [s for b in per_bus for s in b["missed_stops"]]
        out["events"] = _events(out)
        out["failure"] = safety_failure(buses_df)
        if "fuel_parts_g" in per_bus[0]:
            out["fuel_parts_g"] = {k: _f(sum(b["fuel_parts_g"][k] or 0.0 for b in per_bus))
                                   for k in per_bus[0]["fuel_parts_g"]}
        out.update(liveness.fleet_route(per_bus))
        out.update(trip_time.fleet_budget(per_bus))
    for b in per_bus:
        b["events"] = _events(b)
    lead_df = trace[trace["role"] == "lead"]
    if len(lead_df):
        ls = _vehicle_summary(lead_df, dt, density, config)
        out["lead"] = {"vehicle_id": str(lead_df["vehicle_id"].iloc[0]), "fuel_g": ls["fuel_g"],
                       "distance_km": ls["distance_km"], "fuel_l_per_100km": ls["fuel_l_per_100km"],
                       "fuel_hbefa_g": ls["fuel_hbefa_g"], "collisions": ls["collisions"],
                       **({"fuel_parts_g": ls["fuel_parts_g"], "engine_restarts": ls["engine_restarts"]}
                          if "fuel_parts_g" in ls else {})}
    else:
        out["lead"] = None
    out["buses"] = per_bus
    out["n_buses"] = len(per_bus)
    # CVXPY "Solution may be inaccurate" warnings of the run, counted by the driver (not printed)
    out["solver_inaccurate_warnings"] = int(config.get("solver_inaccurate_warnings") or 0)
    acc = config.get("fuel_accounting") or {}
    out["start_stop"] = acc.get("start_stop")
    out["fuel_cutoff"] = acc.get("fuel_cutoff")
    if versions is None:
        from ..provenance import versions as _versions

        versions = _versions(config.get("solver"))
    out["versions"] = versions
    out["config"] = config
    return out


# ------------------------------------------------------------------------------ atomic write
@contextmanager
def deferred_sigint():
    """Hold Ctrl-C until the block is done (only possible in the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    got = []
    old = signal.signal(signal.SIGINT, lambda *a: got.append(a))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)
        if got:
            raise KeyboardInterrupt


def _tmp(out_dir: Path, name: str) -> Path:
    fd, path = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=out_dir)
    os.close(fd)
    os.chmod(path, 0o644)  # mkstemp makes 0600: results are meant to be shared like any output
    return Path(path)


def write_results(out_dir: Path, trace: pd.DataFrame, summary: dict, trace_format: str = "parquet",
                  extra: dict[str, str] | None = None) -> dict[str, Path]:
    """Write trace + summary (+ extra text files) atomically; returns the final paths."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    trace_name = "trace.parquet" if trace_format == "parquet" else "trace.csv"
    other = "trace.csv" if trace_format == "parquet" else "trace.parquet"
    temps: dict[str, Path] = {}
    try:
        t = temps[trace_name] = _tmp(out_dir, trace_name)
        if trace_format == "parquet":
            trace.to_parquet(t, index=False)
        else:
            trace.to_csv(t, index=False)
        for name, text in (extra or {}).items():
            p = temps[name] = _tmp(out_dir, name)
            p.write_text(text)
        s = temps["summary.json"] = _tmp(out_dir, "summary.json")
        s.write_text(json.dumps(summary, indent=2, sort_keys=False, allow_nan=False) + "\n")
        with deferred_sigint():
            # summary.json last: its presence marks a complete result set
            stale = out_dir / "summary.json"
            if stale.exists():
                stale.unlink()
            if (out_dir / other).exists():
                (out_dir / other).unlink()
            for name in [n for n in temps if n != "summary.json"] + ["summary.json"]:
                os.replace(temps[name], out_dir / name)
    finally:
        for p in temps.values():
            if p.exists():
                p.unlink()
    return {name: out_dir / name for name in temps}
