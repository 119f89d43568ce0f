"""The trace's fuel columns: the bus engine model under one fuel accounting for every vehicle.

Every row of every vehicle (controlled bus, SUMO peer, lead) goes through
``bus.fuel.account_rows`` with the run's ``FuelAccounting`` (engine-stop policy, restart fuel,
overrun cut-off), so two runs compare under the same rules whatever drove them. Columns written:

- ``engine_cmd_on`` -- the engine state the driver commanded (peers and the lead: always on);
- ``engine_on`` -- the engine state after the policy (what the fuel is counted with);
- ``fuel_g_s`` (restart fuel on the restart row), ``fuel_allon_g_s`` (the same rows with the engine
  on throughout: the speed profile's own fuel), ``engine_restart``, ``engine_off_traction``,
  ``beyond_engine`` (the row asks more traction than the engine can give at full load: a driver
  stronger than the bus; charged at the full-load limit);
- ``fuel_hbefa_g_s`` -- SUMO's HBEFA4 rate, zero while the accounted engine is off, plus the same
  restart fuel, so HBEFA4 is an independent engine map under the same accounting; SUMO's own
  value is kept as ``fuel_hbefa_raw_g_s``;
- ``standstill``, ``gear``, ``traction_N``, ``brake_N``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..bus.fuel import FuelAccounting, account_rows


def step_mean_grade(grade_rad: np.ndarray) -> np.ndarray:
    """The grade over the step that ends at each row of ONE vehicle: the mean of the row's and
    the previous row's ``vehicle.getSlope`` (the first row: its own). A row's acceleration is
    that of the step ending there, and the grade changes along the step (SUMO's slope is the
    front-back chord, linear in distance between shape points), so charging the step with its
    end grade put ~200 N of traction into engine-off glides the MPC (which uses the same step
    mean, at the step's midpoint) had planned correctly."""
    g = np.asarray(grade_rad, float).copy()
    if g.size > 1:
        g[1:] = 0.5 * (g[1:] + g[:-1])
    return g


def fuel_columns(df: pd.DataFrame, notes: list[str], bus_params=None, accounting: FuelAccounting | None = None,
                 dt_s: float = 0.2) -> tuple[pd.DataFrame, float | None, str | None]:
    """The trace with its fuel columns (see module doc); (trace, fuel density g/L, map source)."""
    from ..bus.model import load_bus_model

    acc = accounting or FuelAccounting()
    try:
        model = load_bus_model(bus_params)
    except Exception as exc:  # noqa: BLE001 - a missing model must not lose the run
        notes.append(f"bus engine model unavailable ({exc}); fuel_g_s is NaN")
        return df, None, None
    if len(df) == 0:
        return df, model.engine.fuel_density_g_per_L, model.engine.source
    df = df.copy()
    cmd = df["engine_on"].to_numpy(bool)
    df["engine_cmd_on"] = cmd
    cols = {k: np.zeros(len(df)) for k in ("fuel_g_s", "fuel_allon_g_s", "traction_N", "brake_N")}
    on = np.ones(len(df), bool)
    restart = np.zeros(len(df), bool)
    off_tr = np.zeros(len(df), bool)
    beyond = np.zeros(len(df), bool)
    standstill = np.zeros(len(df), bool)
    gear = np.full(len(df), -1, "int64")
    order = df.sort_values(["vehicle_id", "time_s"], kind="stable").index if "vehicle_id" in df else df.index
    pos = df.index.get_indexer(order)
    vids = df["vehicle_id"].to_numpy()[pos] if "vehicle_id" in df else np.zeros(len(df))
    starts = np.flatnonzero(np.r_[True, vids[1:] != vids[:-1]])
    ends = np.r_[starts[1:], len(pos)]
    v = df["speed_mps"].to_numpy(float)
    a = df["accel_mps2"].to_numpy(float)
    g = np.nan_to_num(df["grade_rad"].to_numpy(float))
    for s, e in zip(starts, ends):
        rows = pos[s:e]
        r = account_rows(model, dt_s, v[rows], a[rows], step_mean_grade(g[rows]), cmd[rows], acc)
        cols["fuel_g_s"][rows] = r["fuel_g_s"]
        cols["fuel_allon_g_s"][rows] = r["fuel_allon_g_s"]
        cols["traction_N"][rows] = r["traction"]
        cols["brake_N"][rows] = r["brake"]
        on[rows], restart[rows], off_tr[rows], gear[rows] = r["engine_on"], r["restart"], r["engine_off_traction"], r["gear"]
        standstill[rows] = r["standstill"]
        beyond[rows] = r["beyond_engine"]
    for k, col in cols.items():
        df[k] = col
    df["engine_on"] = on
    df["engine_restart"] = restart
    df["engine_off_traction"] = off_tr
    df["standstill"] = standstill
    df["beyond_engine"] = beyond
    df["gear"] = gear
    if "fuel_hbefa_g_s" in df:
        raw = df["fuel_hbefa_g_s"].to_numpy(float)
        df["fuel_hbefa_raw_g_s"] = raw
        df["fuel_hbefa_g_s"] = np.where(on, raw, 0.0) + restart * (acc.restart_g(model) / dt_s)
    return df, model.engine.fuel_density_g_per_L, model.engine.source
