"""The results table of a study: one row per run (``RESULT_COLUMNS``) from its run folder,
savings per km against the reference controller's run with the same other settings
(``studies.savings``) and their decomposition, the network totals of all vehicles
(``network.<key>``) with their paired differences against that reference run
(``delta.network.<key>``, same seed and other settings), and the schedule delays against the
``sumo`` peer's run with the same settings (``studies.network``); written as results.parquet +
results.csv."""

from __future__ import annotations

from pathlib import Path

from ...errors import InputError, one_line
from ...provenance import atomic_write
from ..network import DELTA_KEYS, SCHEDULE_COLUMNS, network_columns, schedule_columns
from ..savings import decompose, fuel_savings_pct, incomplete_reason
from ...cosim.network import TABLE_KEYS
from ...cosim.trip_time import PARTS as TRIP_TIME_PARTS
from .state import read_json, run_state
from .schema import RUN_KEYS, Study, StudyRun, reference_config, run_id

#: where a run's saving comes from (``studies.savings.decompose``), percentage points of the reference's fuel
DECOMPOSITION_COLUMNS = {"savings_standstill_pp": "standstill_engine_off_g", "savings_glide_pp": "glide_g",
                         "savings_coast_pp": "coast_to_stop_g", "savings_profile_pp": "speed_profile_g",
                         "savings_restart_pp": "restart_g"}
METRIC_COLUMNS = ("fuel_g", "fuel_l_per_100km", "distance_km", "trip_time_s", "savings_pct",
                  "collisions", "red_light_violations", "bus_stops_missed", "min_gap_margin_m",
                  "emergency_brakes", "fallbacks", "solve_ms_median", "solve_ms_p95", "n_buses",
                  "sim_s", "wall_s", "route_fraction", "arrival_s", "stalled_s") + tuple(DECOMPOSITION_COLUMNS)
#: network totals of all vehicles, their paired differences against the reference run, schedule delays
NETWORK_COLUMNS = tuple(f"network.{k}" for k in TABLE_KEYS)
DELTA_COLUMNS = tuple(f"delta.network.{k}" for k, _ in DELTA_KEYS)
METRIC_COLUMNS += NETWORK_COLUMNS + DELTA_COLUMNS + SCHEDULE_COLUMNS
#: the trip time in parts, summed over the run's buses (``trip_time_budget_s``, cosim.trip_time)
TIME_COLUMNS = tuple(f"time_{p}_s" for p in TRIP_TIME_PARTS)
METRIC_COLUMNS += TIME_COLUMNS
#: liveness of a run (summary keys, docs/outputs.md) and why its savings are n/a
LIVENESS_COLUMNS = ("route_completed", "route_note", "savings_note")
RESULT_COLUMNS = ("run_id", "status") + RUN_KEYS + METRIC_COLUMNS + LIVENESS_COLUMNS + ("error",)
INT_COLUMNS = ("horizon", "seed", "collisions", "red_light_violations", "bus_stops_missed",
               "emergency_brakes", "fallbacks", "n_buses", "network.vehicles", "network.nonbus_trips",
               "network.unfinished", "network.nonbus_unfinished", "schedule_stops_matched")



def _row(spec: StudyRun, run_dir: Path) -> dict:
    row = {"run_id": spec.run_id, "status": "pending", **{k: spec.config.get(k) for k in RUN_KEYS}}
    for k in METRIC_COLUMNS + LIVENESS_COLUMNS:
        row[k] = None
    row["error"] = None
    state = run_state(run_dir)
    meta = read_json(run_dir / "run.json") or {}
    if state == "ok":
        s = read_json(run_dir / "summary.json")
        row["status"] = "ok"
        for k in ("fuel_g", "fuel_l_per_100km", "distance_km", "trip_time_s", "collisions",
                  "red_light_violations", "bus_stops_missed", "min_gap_margin_m", "emergency_brakes",
                  "n_buses"):
            row[k] = s.get(k)
        row["fallbacks"] = (s.get("fallbacks") or {}).get("total")
        for k in ("route_completed", "route_fraction", "arrival_s", "stalled_s"):
            row[k] = s.get(k)
        row["route_note"] = incomplete_reason(s)
        row["_fuel_parts_g"] = s.get("fuel_parts_g")   # for the decomposition (not a results column)
        from ..plots import data_note

        row["data_note"] = data_note(s) or None   # without the data folder: what the run really used
        row["solve_ms_median"] = (s.get("solve_ms") or {}).get("median")
        row["solve_ms_p95"] = (s.get("solve_ms") or {}).get("p95")
        row.update(network_columns(s))
        budget = s.get("trip_time_budget_s") or {}
        row.update({f"time_{p}_s": budget.get(p) for p in TRIP_TIME_PARTS})
        row["_stops"] = {"buses": [{"vehicle_id": b.get("vehicle_id"), "stop_times": b.get("stop_times")}
                                   for b in s.get("buses") or []]}   # for the schedule delays (not a column)
        row["sim_s"] = meta.get("sim_s")
        row["wall_s"] = meta.get("wall_s")
    elif state == "failed":
        f = read_json(run_dir / "failed.json") or {}
        row["status"] = "failed"
        row["error"] = f.get("error") or "unknown error"
        row["wall_s"] = f.get("wall_s")
    return row


def paired(by_id: dict, row: dict, controller: str) -> dict | None:
    """The run of ``controller`` with the same other settings (seed included) as ``row``."""
    return by_id.get(run_id(reference_config({k: row[k] for k in RUN_KEYS}, controller)))


def add_network(rows: list[dict], reference: str | None, peer: str = "sumo") -> None:
    """``delta.network.<key>`` = this run − the reference controller's run with the same settings
    (both ok), and the schedule delays against the ``peer``'s run with the same settings."""
    by_id = {r["run_id"]: r for r in rows}
    for r in rows:
        if r["status"] != "ok":
            continue
        ref = paired(by_id, r, reference) if reference else None
        if ref is not None and ref["status"] == "ok":
            for (k, _), col in zip(DELTA_KEYS, DELTA_COLUMNS):
                a, b = r.get(f"network.{k}"), ref.get(f"network.{k}")
                r[col] = a - b if a is not None and b is not None else None
        sumo = paired(by_id, r, peer)
        if sumo is not None and sumo["status"] == "ok":
            r.update(schedule_columns(sumo.get("_stops"), r.get("_stops")))


def add_savings(rows: list[dict], reference: str | None) -> None:
    """``savings_pct`` per km vs the reference controller's run with the same other settings
    (``studies.savings.fuel_savings_pct``): None, with the reason in ``savings_note``, unless both
    runs completed their routes."""
    if not reference:
        return
    by_id = {r["run_id"]: r for r in rows}
    for r in rows:
        if r["status"] != "ok":
            continue
        ref = paired(by_id, r, reference)
        if ref is None or ref["status"] != "ok":
            r["savings_pct"] = None
            r["savings_note"] = f"the {reference} run with the same settings " + (
                "is not in the study" if ref is None else f"is {ref['status']}")
            continue
        sv = fuel_savings_pct(ref, r, base_name=f"{reference} run {ref['run_id']}",
                              other_name=None if ref is r else "this run")
        r["savings_pct"], r["savings_note"] = sv
        if sv.pct is not None and ref is not r:
            d = decompose({**ref, "fuel_parts_g": ref.get("_fuel_parts_g")}, {**r, "fuel_parts_g": r.get("_fuel_parts_g")})
            for col, key in DECOMPOSITION_COLUMNS.items():
                r[col] = (d.get("pp") or {}).get(key)


def collect_results(study: Study, out_dir: Path):
    import pandas as pd

    runs = Path(out_dir) / "runs"
    rows = [_row(spec, runs / spec.run_id) for spec in study.runs]
    add_savings(rows, study.reference)
    add_network(rows, study.reference)
    df = pd.DataFrame.from_records(rows, columns=list(RESULT_COLUMNS))
    for k in METRIC_COLUMNS + ("horizon", "solver_time_limit_ms", "until_s", "seed", "mass_kg",
                               "dwell_s", "offset_shift_s", "demand_scale"):
        df[k] = pd.to_numeric(df[k], errors="coerce").astype("Int64" if k in INT_COLUMNS else "float64")
    for k in ("run_id", "status", "scenario", "controller", "prediction", "solver", "buses", "error",
              "route_completed", "route_note", "savings_note"):
        df[k] = df[k].astype("object").where(df[k].notna(), None)
    return df


def write_results(df, out_dir: Path) -> dict[str, Path]:
    """results.parquet and .csv; the parquet carries the study's provenance (study.json's
    ``versions``: sumo-eacc, SUMO, solvers, git commit) as ``df.attrs["provenance"]`` (pandas keeps
    attrs in the parquet metadata; ``read_results`` gives them back). The csv has no header block."""
    out_dir = Path(out_dir)
    info = read_json(out_dir / "study.json") or {}
    if info.get("versions"):
        df.attrs["provenance"] = {"versions": info["versions"], "from": "study.json"}
    paths = {}
    for name, writer in (("results.parquet", lambda d, p: d.to_parquet(p, index=False)),
                         ("results.csv", lambda d, p: d.to_csv(p, index=False))):
        paths[name] = atomic_write(out_dir / name, lambda tmp, w=writer: w(df, tmp))
    return paths


def read_results(out_dir: Path):
    import pandas as pd

    out_dir = Path(out_dir)
    for name, reader in (("results.parquet", pd.read_parquet), ("results.csv", pd.read_csv)):
        p = out_dir / name
        if p.is_file():
            try:
                return reader(p)
            except Exception as exc:  # noqa: BLE001 - any parse problem is bad input
                raise InputError(f"{p}: cannot read the results table: {one_line(exc)[:200]}") from None
    raise InputError(f"{out_dir}: no results.parquet or results.csv (run 'sumo-eacc sweep' first)")
