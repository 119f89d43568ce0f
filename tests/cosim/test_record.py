"""Trace -> summary, and atomic result files (no SUMO needed)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from sumo_eacc.cosim import record
from sumo_eacc.cosim.monitors import empty_events

CONFIG = {"step_length_s": 0.2, "fuel_density_g_per_L": 832.0, "solver": None}
VERSIONS = {"test": "1"}


def _trace(n=50) -> pd.DataFrame:
    rows = []
    for vid, role in (("bus", "bus"), ("lead", "lead")):
        for k in range(n):
            row = {c: float("nan") for c in record.TRACE_COLUMNS}
            row.update(empty_events())
            row.update(time_s=0.2 * (k + 1), vehicle_id=vid, role=role, edge="e", distance_m=2.0 * k,
                       speed_mps=10.0, accel_mps2=0.0, engine_on=k % 5 != 0, gear=2, fuel_g_s=2.0,
                       fuel_hbefa_g_s=3.0, mode="x", leader_id="", next_tls="", next_tls_state="",
                       stop_id="", supervisor="", solver_status="optimal", fallback_level=k % 4 if k < 8 else 0,
                       solve_ms=float(k), safe_gap_m=5.0)
            if vid == "bus":
                row["leader_id"] = "lead"
                row["leader_gap_m"] = 20.0 - 0.1 * k
                row["gap_margin_m"] = row["leader_gap_m"] - 5.0
                if k == 10:
                    row["ev_stop_served"] = "BS2"
                if k == 20:
                    row["ev_collision"] = 1
            rows.append(row)
    return record.normalize_trace(pd.DataFrame(rows, columns=list(record.TRACE_COLUMNS)))


def test_summarize_values():
    s = record.summarize(_trace(), CONFIG, VERSIONS)
    assert s["distance_km"] == pytest.approx(0.098)
    assert s["fuel_g"] == pytest.approx(50 * 2.0 * 0.2)
    assert s["fuel_hbefa_g"] == pytest.approx(50 * 3.0 * 0.2)
    assert s["engine_off_time_s"] == pytest.approx(10 * 0.2)
    assert s["fuel_l_per_100km"] == pytest.approx(20.0 / 832.0 / 0.098 * 100, rel=1e-6)
    assert s["bus_stops_served"] == 1 and s["served_stops"] == ["BS2"]
    assert s["collisions"] == 1
    assert s["min_gap_margin_m"] == pytest.approx(20.0 - 4.9 - 5.0)
    assert s["fallbacks"]["total"] == 6 and s["fallbacks"]["by_level"] == {"1": 2, "2": 2, "3": 2}
    assert s["solve_ms"]["max"] == 49.0 and s["solve_ms"]["median"] == pytest.approx(24.5)
    assert s["lead"]["fuel_g"] == pytest.approx(20.0) and s["lead"]["distance_km"] == pytest.approx(0.098)
    assert s["n_buses"] == 1 and s["buses"][0]["vehicle_id"] == "bus"
    assert s["versions"] == VERSIONS and s["config"] == CONFIG
    json.dumps(s, allow_nan=False)


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_write_and_resummarize(tmp_path, fmt):
    tr = _trace()
    s = record.summarize(tr, CONFIG, VERSIONS)
    files = record.write_results(tmp_path, tr, s, fmt)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(files)
    assert all(p.stat().st_mode & 0o044 == 0o044 for p in files.values())  # readable like any output
    back = record.read_trace(files[f"trace.{fmt}"])
    s2 = record.summarize(back, json.loads(files["summary.json"].read_text())["config"], VERSIONS)
    assert s2 == json.loads(files["summary.json"].read_text())


def test_write_failure_leaves_nothing_and_keeps_previous(tmp_path, monkeypatch):
    tr = _trace()
    s = record.summarize(tr, CONFIG, VERSIONS)
    record.write_results(tmp_path, tr, s)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}

    def boom(self, *a, **k):
        raise OSError("disk full")

    monkeypatch.setattr(pd.DataFrame, "to_parquet", boom)
    with pytest.raises(OSError):
        record.write_results(tmp_path, tr.iloc[:10], record.summarize(tr.iloc[:10], CONFIG, VERSIONS))
    after = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert after == before   # no temp leftovers, previous complete results untouched
    fresh = tmp_path / "fresh"
    with pytest.raises(OSError):
        record.write_results(fresh, tr, s)
    assert list(fresh.iterdir()) == []


def test_nan_becomes_null():
    tr = _trace()
    tr["fuel_g_s"] = np.nan
    s = record.summarize(tr, CONFIG, VERSIONS)
    assert s["fuel_g"] is None and s["fuel_l_per_100km"] is None
