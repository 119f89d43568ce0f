"""Network effects and schedule adherence between runs (issue 19 item 3, ``studies.network``):
the schedule delays against the sumo peer, the paired t-interval, and how compare and the
sweep report show them (synthetic summaries and a synthetic sweep folder, no simulation)."""

from __future__ import annotations

import json
import math

import pandas as pd
import pytest

from sumo_eacc.studies import compare, sweep
from sumo_eacc.studies.network import schedule_delays, t_interval, verdict
from sumo_eacc.studies.report import build_report
from sumo_eacc.studies.sweep.results import add_network


def _bus(vid, *stops):
    return {"vehicle_id": vid, "stop_times": [{"stop_id": s, "arrival_s": a, "departure_s": d} for s, a, d in stops]}


PEER = {"buses": [_bus("bus0", ("S1", 20.0, 30.0), ("S2", 60.0, 70.0)), _bus("bus1", ("S1", 80.0, 90.0))]}
HMPC = {"buses": [_bus("bus0", ("S1", 22.0, 32.0), ("S2", 71.0, 81.0), ("S3", 100.0, None)),
                  _bus("bus1", ("S1", 79.0, 89.0))]}


def test_schedule_delays_match_bus_and_stop():
    d = schedule_delays(PEER, HMPC)
    assert d["stops_matched"] == 3 and d["stops_unmatched"] == 1     # S3: served by hmpc's bus0 only
    assert d["delay_s_mean"] == pytest.approx((2.0 + 11.0 - 1.0) / 3) and d["delay_s_max"] == pytest.approx(11.0)
    b0 = d["buses"][0]
    assert b0["vehicle_id"] == "bus0" and [s["delay_s"] for s in b0["stops"]] == [2.0, 11.0]
    assert d["departure_delay_s_mean"] == pytest.approx((2.0 + 11.0 - 1.0) / 3)
    # against itself: no delay
    assert schedule_delays(PEER, PEER)["delay_s_max"] == 0.0


def test_t_interval_by_hand():
    ci = t_interval([1.0, 2.0, 3.0, 4.0, 5.0, None, float("nan")])
    half = 2.7764451051977987 * math.sqrt(2.5) / math.sqrt(5)      # t(0.975, 4) · sd / √n
    assert ci["n"] == 5 and ci["mean"] == pytest.approx(3.0)
    assert ci["lo"] == pytest.approx(3.0 - half) and ci["hi"] == pytest.approx(3.0 + half)
    assert verdict(ci) == "higher (interval above 0)"
    assert verdict(t_interval([-1.0, 1.0, 0.5])) == "no difference detected (interval contains 0)"
    assert verdict(t_interval([-2.0, -2.5, -1.5])) == "lower (interval below 0)"
    one = t_interval([4.0])
    assert one["n"] == 1 and one["lo"] is None and verdict(one) == "too few pairs for an interval"


def _summary(tt, fuel):
    return {"network": {"vehicles": 50, "unfinished": 30, "fuel_hbefa_g": fuel, "co2_g": 3.1 * fuel,
                        "nonbus_trips": 20, "nonbus_travel_time_s_mean": tt, "nonbus_time_loss_s_mean": tt - 40,
                        "nonbus_unfinished": 28, "nonbus_time_loss_s_total": 1000.0, "buses_fuel_hbefa_g": 900.0,
                        "nonbus_fuel_hbefa_g": fuel - 900.0}}


def test_compare_shows_the_network_and_the_schedule_beside_the_bus_figures():
    sums = {"sumo": {**_summary(70.0, 3000.0), **PEER}, "hmpc": {**_summary(72.0, 2900.0), **HMPC}}
    rows = [compare.controller_row(c, s) for c, s in sums.items()]
    compare.add_schedule(rows, sums)
    h = rows[1]
    assert h["network.nonbus_travel_time_s_mean"] == 72.0 and h["network.fuel_hbefa_g"] == 2900.0
    assert h["schedule_stops_matched"] == 3 and h["schedule_delay_s_max"] == pytest.approx(11.0)
    md = "\n".join(compare.network_markdown(rows) + compare.schedule_markdown(rows))
    assert "| hmpc | 50 | 30 | 2900.0 |" in md and "| hmpc | bus0 | 2 | 6.5 | 11.0 | 6.5 |" in md
    assert "| sumo | bus0" not in md                       # the peer is not compared with itself
    assert "schedule_delay_s_mean" in compare.csv_text(rows, compare.CSV_COLUMNS).splitlines()[0]
    # without the sumo peer there are no delays (never against another controller silently)
    rows2 = [compare.controller_row("hmpc", sums["hmpc"])]
    compare.add_schedule(rows2, {"hmpc": sums["hmpc"]})
    assert rows2[0]["schedule_delay_s_mean"] is None and compare.schedule_markdown(rows2) == []


def _sweep_rows(shift_s):
    """sumo and hmpc on five seeds; hmpc's non-bus travel time = sumo's + shift_s(seed)."""
    rows = []
    for seed in range(1, 6):
        for ctrl in ("sumo", "hmpc"):
            cfg = sweep.canonical({"scenario": "city_grid", "controller": ctrl, "seed": seed})
            tt = 60.0 + seed + (shift_s(seed) if ctrl == "hmpc" else 0.0)
            fuel = 3000.0 + 10 * seed - (80.0 if ctrl == "hmpc" else 0.0)
            net = {f"network.{k}": v for k, v in _summary(tt, fuel)["network"].items()}
            rows.append({"run_id": sweep.run_id(cfg), "status": "ok", **cfg, **net, "fuel_g": 1000.0,
                         "distance_km": 1.0, "trip_time_s": 300.0, "route_completed": True, "route_fraction": 1.0,
                         "_stops": PEER if ctrl == "sumo" else HMPC})
    return rows


def _report(tmp_path, rows):
    for r in rows:
        for c in sweep.RESULT_COLUMNS:
            r.setdefault(c, None)
    add_network(rows, "sumo")
    df = pd.DataFrame.from_records(rows, columns=list(sweep.RESULT_COLUMNS))
    tmp_path.mkdir(parents=True, exist_ok=True)
    df.to_parquet(tmp_path / "results.parquet", index=False)
    (tmp_path / "study.json").write_text(json.dumps({"study": {"name": "net", "reference": "sumo"}}))
    build_report(tmp_path)
    return df, (tmp_path / "report.md").read_text()


def test_sweep_pairs_by_seed_and_reports_a_t_interval(tmp_path):
    shifts = {1: 1.0, 2: 2.0, 3: 3.0, 4: 4.0, 5: 5.0}
    df, md = _report(tmp_path / "a", _sweep_rows(shifts.get))
    h = df[df["controller"] == "hmpc"].sort_values("seed")
    # paired by seed: the difference is the seed's own shift, not a difference of group means
    assert h["delta.network.nonbus_travel_time_s_mean"].tolist() == pytest.approx([1, 2, 3, 4, 5])
    assert h["delta.network.fuel_hbefa_g"].tolist() == pytest.approx([-80.0] * 5)
    assert h["schedule_delay_s_max"].tolist() == pytest.approx([11.0] * 5)
    assert df.loc[df["controller"] == "sumo", "delta.network.fuel_hbefa_g"].tolist() == [0.0] * 5   # itself
    half = 2.7764451051977987 * math.sqrt(2.5) / math.sqrt(5)
    assert "Does eco-driving the buses cost other traffic anything? (against sumo, paired)" in md
    assert f"+3.0 [{3 - half:+.1f}, {3 + half:+.1f}] (n=5)" in md and "higher (interval above 0)" in md
    assert "-80.0 [-80.0, -80.0] (n=5)" in md
    assert "## Schedule adherence (against the sumo peer's same bus)" in md
    # the same shifts around zero: no difference detected
    _, md0 = _report(tmp_path / "b", _sweep_rows(lambda s: (-1.0) ** s * s))
    assert "no difference detected (interval contains 0)" in md0.split("Does eco-driving")[1]
