"""paper: results.json schema, report content, figures and reuse, from synthetic runs (a fake
runner writes trace + summary through the real ``record`` code); the savings decomposition sums;
CLI errors; the real --quick run (twice: the same results.json apart from timings) is ``slow``."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from sumo_eacc.cli import main as cli_main
from sumo_eacc.cosim import record
from sumo_eacc.studies import paper
from sumo_eacc.studies.savings import DECOMPOSITION_KEYS

DT = 0.2
#: mean fuel rate [g/s] of each run's bus (the lead: "lead"), by run name without "_startstop"
FUEL = {"lead": 2.0, "t1_ftmpc_n8": 1.8, "t1_pmpc_n8": 1.7, "t2_baseline_n8": 2.0, "t2_hmpc_n8": 1.8,
        "t2_baseline_n15": 2.0, "t2_hmpc_n15": 1.76, "t3_hmpc_n25": 1.9,
        "spat_baseline_n8": 2.0, "spat_hmpc_n8": 1.7, "spat_hmpc_n8_nospat": 1.85}
SOLVE = {"t1_ftmpc_n8": 18.0, "t1_pmpc_n8": 19.0, "t2_hmpc_n8": 20.0, "t2_hmpc_n15": 60.0, "t3_hmpc_n25": 200.0,
         "t2_baseline_n8": 10.0, "t2_baseline_n15": 12.0, "spat_baseline_n8": 10.0, "spat_hmpc_n8": 20.0,
         "spat_hmpc_n8_nospat": 20.0}
#: synthetic stops at red (rows with ev_stop_at_red) and green-wave rows after BS2, by run
RED_STOPS = {"spat_baseline_n8": 2, "spat_hmpc_n8_nospat": 1, "t2_baseline_n8": 3, "t2_hmpc_n8": 3}
BS2_ROW, DWELL_ROWS, GREEN_FROM = 100, 10, 150
GREEN_SHARE = (300 - GREEN_FROM) / (300 - BS2_ROW - 1 - DWELL_ROWS)


def _base(name: str) -> str:
    return name.replace("_startstop", "")


def _rows(vid, role, fuel, solve, n, v, depart_pos, corridor, collide_at=None):
    t = np.round(np.arange(1, n + 1) * DT, 6)
    d = np.concatenate([[0.0], np.cumsum(np.full(n - 1, v * DT))])
    pos = d + depart_pos
    # the bus glides (engine off while moving) on 4 s of every 20 s; the lead's engine is always on.
    # Consistent fuel columns: fuel_g_s = fuel_allon_g_s where the engine is on, 0 where it is off,
    # with the mean fuel rate ``fuel``
    on = (t % 20) > 4 if role == "bus" else np.ones(n, bool)
    allon = fuel * n / on.sum()
    df = pd.DataFrame({
        "time_s": t, "vehicle_id": vid, "role": role, "edge": "m0" if corridor else "f0", "lane_pos_m": pos,
        "distance_m": d, "speed_mps": v, "accel_mps2": 0.1 * np.sin(t), "grade_rad": 0.0, "speed_limit_mps": 13.89,
        "traction_N": 1500.0, "brake_N": 0.0, "engine_on": on, "gear": 3, "fuel_g_s": np.where(on, allon, 0.0),
        "fuel_allon_g_s": allon, "fuel_hbefa_g_s": np.where(on, allon, 0.0) * 1.1,
        "leader_id": "lead" if role == "bus" else "", "leader_gap_m": 25.0,
        "leader_speed_mps": v, "v_ref_mps": np.nan, "mode": "follow",
        "next_tls": "TS1" if corridor else "", "next_tls_state": "G" if corridor else "",
        "next_tls_distance_m": (382.94 - pos) if corridor else np.nan, "stop_id": "", "dwell_remaining_s": 0.0,
        "cmd_speed_mps": v, "applied_speed_mps": v, "supervisor": "", "solve_ms": solve if role == "bus" else np.nan,
        "solver_status": "optimal", "fallback_level": 0, "safe_gap_m": 4.0 + v,
    })
    for c in record.TRACE_COLUMNS:
        if c not in df:
            df[c] = 0
    df["ev_stop_served"] = ""
    df["ev_stop_missed"] = ""
    df["engine_restart"] = np.r_[False, on[1:] & ~on[:-1]]
    df["standstill"] = False
    df["engine_off_traction"] = False
    df["gap_margin_m"] = 25.0 - df["safe_gap_m"]
    if collide_at is not None:
        df.loc[collide_at, "ev_collision"] = 1
    return df[list(record.TRACE_COLUMNS) + ["fuel_allon_g_s", "engine_restart", "standstill", "engine_off_traction"]]


class FakeRunner:
    """Writes a synthetic run through the real ``record`` code; ``arrive``: every run completes its
    route (also a capped one: the quick plan with complete runs)."""

    def __init__(self, arrive: bool = False):
        self.calls: list[str] = []
        self.arrive = arrive

    def __call__(self, spec, run_dir):
        self.calls.append(spec.name)
        name = _base(spec.name)
        corridor = "corridor" in spec.scenario
        n = 300
        bus = _rows("bus", "bus", FUEL[name], SOLVE[name], n, 5.0, 12.1, corridor,
                    collide_at=10 if spec.name == "t2_hmpc_n15" else None)
        lead = _rows("lead", "lead", FUEL["lead"], np.nan, n, 5.0, 30.0, corridor)
        if corridor:
            bus.loc[BS2_ROW, "ev_stop_served"] = "BS2"
            bus.loc[BS2_ROW + 1:BS2_ROW + DWELL_ROWS, "mode"] = "dwell"
            if spec.controller == "hmpc" and spec.spat is None:
                bus.loc[GREEN_FROM:, "mode"] = "green-wave"
            for k in range(RED_STOPS.get(name, 0)):
                bus.loc[200 + 20 * k, "ev_stop_at_red"] = 1
        if spec.until_s is None or self.arrive:   # a full corridor run ends when the bus arrives
            bus["route_length_m"] = float(bus["distance_m"].iloc[-1]) + 1.0
            bus.loc[bus.index[-1], "ev_arrived"] = 1
        trace = record.normalize_trace(pd.concat([lead, bus], ignore_index=True))
        cfg = {"step_length_s": DT, "until_s": spec.until_s or 3000.0, "solver": "FAKE",
               "scenario": {"name": "x"}, "controller": {"name": spec.controller},
               "fuel_accounting": {"start_stop": spec.start_stop or "off", "restart_fuel_g_resolved": 0.0}}
        summary = record.summarize(trace, cfg, versions={"fake": True})
        record.write_results(run_dir, trace, summary)
        return 0, ""


@pytest.fixture(scope="module")
def quick_synthetic(tmp_path_factory):
    out = tmp_path_factory.mktemp("paper")
    runner = FakeRunner()
    res = paper.reproduce(out, quick=True, workers=2, runner=runner, log=lambda s: None)
    return out, runner, res


@pytest.fixture(scope="module")
def full_collected(tmp_path_factory):
    """The full plan's tables (no figures): Table I runs last the lead's whole cycle, Table II runs
    end with the arrival."""
    from sumo_eacc.studies.runs import execute_runs

    out = tmp_path_factory.mktemp("paper_full")
    specs = paper.plan_runs()
    outcomes = execute_runs(specs, out / "runs", workers=2, runner=FakeRunner(), log=lambda s: None)
    traces = {s.name: paper.read_run_trace(outcomes[s.name].out_dir) for s in specs}
    return paper.collect(specs, outcomes, traces, profile_end_s=paper.profile_end_s(paper.FOLLOWING))


def test_full_savings_per_km_between_complete_runs(full_collected):
    res = full_collected
    assert res["table1"]["ftmpc_savings_pct"] == pytest.approx(10.0)
    assert res["table1"]["pmpc_savings_pct"] == pytest.approx(15.0)
    assert res["table1"]["pmpc"]["savings_per_km_pct"] == pytest.approx(15.0)
    for n, pct in (("n8", 10.0), ("n15", 12.0)):
        row = res["table2"][n]
        assert row["savings_pct"] == pytest.approx(pct) and row["savings_note"] is None
        assert row["completed_baseline"] is True and row["completed_hmpc"] is True
        assert row["savings_hbefa_pct"] == pytest.approx(pct)
    assert res["runs"]["t2_hmpc_n8"]["route_completed"] is True
    assert res["runs"]["t1_pmpc_n8"]["route_completed"] is False   # 4 km road, 2.6 km cycle: by design


def _assert_sums(c: dict, base_fuel_g: float | None = None):
    """A comparison's decomposition: the parts sum to the total within 1 g, the total is the saving."""
    d = c["decomposition"]
    parts = d["standstill_engine_off_g"] + d["moving_engine_off_g"] + d["speed_profile_g"] + d["restart_g"]
    assert parts == pytest.approx(d["total_g"], abs=1.0)
    assert d["glide_g"] + d["coast_to_stop_g"] == pytest.approx(d["moving_engine_off_g"], abs=1e-3)
    assert d["total_g"] / d["base_fuel_g"] * 100 == pytest.approx(c["savings_pct"], abs=1e-3)
    assert d["pp"]["total_g"] == pytest.approx(c["savings_pct"], abs=1e-3)
    if base_fuel_g is not None:
        assert d["base_fuel_g"] == pytest.approx(base_fuel_g)


def test_full_decomposition_sums_for_both_accountings(full_collected):
    res = full_collected
    t1, t2 = res["table1"], res["table2"]
    for pred, pct in (("ftmpc", 10.0), ("pmpc", 15.0)):
        by = t1[pred]["by_accounting"]
        assert set(by) == {"paper_literal", "start_stop"}
        for acc, c in by.items():
            assert c["savings_pct"] == pytest.approx(pct), acc
            # SUMO's HBEFA4 fuel of the lead is its own vehicle type's (a passenger car), not the bus's
            assert c["hbefa_savings_pct"] is None and "not the bus's" in c["hbefa_note"]
            _assert_sums(c, base_fuel_g=res["runs"][paper.run_name(f"t1_{pred}_n8", acc)]["lead"]["fuel_g"])
        # the bus glides 4 s of every 20 s, the preceding vehicle never switches off
        assert by["paper_literal"]["decomposition"]["moving_engine_off_g"] > 0
        assert by["paper_literal"]["decomposition"]["standstill_engine_off_g"] == 0
        assert t1[pred]["decomposition"] == by["paper_literal"]["decomposition"]
    for n, pct in (("n8", 10.0), ("n15", 12.0)):
        row = t2[n]
        assert set(row["by_accounting"]) == {"paper_literal", "start_stop"}
        for acc, c in row["by_accounting"].items():
            assert set(c) >= {"savings_pct", "hbefa_savings_pct", "decomposition", "red_stops",
                              "green_wave_share_after_bs2"}
            assert set(c["decomposition"]) >= {"standstill_engine_off_g", "moving_engine_off_g", "speed_profile_g",
                                               "restart_g", "total_g"}
            assert c["savings_pct"] == pytest.approx(pct)
            _assert_sums(c, base_fuel_g=res["runs"][paper.run_name(f"t2_baseline_{n}", acc)]["fuel_g"])
        assert row["savings_pct"] == row["by_accounting"]["paper_literal"]["savings_pct"]
        assert row["green_wave_share_after_bs2"] == pytest.approx(GREEN_SHARE)
        assert row["modes_after_bs2"] == {"follow": GREEN_FROM - BS2_ROW - 1 - DWELL_ROWS,
                                          "green-wave": 300 - GREEN_FROM}
    assert t2["n8"]["red_stops"] == {"baseline": 3, "hmpc": 3}
    assert t2["n15"]["red_stops"] == {"baseline": 0, "hmpc": 0}


def test_full_spat_corridor_and_ablation(full_collected):
    res = full_collected
    row = res["spat_corridor"]["n8"]
    assert row["savings_pct"] == pytest.approx(15.0) and row["runs"] == {"baseline": "spat_baseline_n8",
                                                                         "hmpc": "spat_hmpc_n8"}
    _assert_sums(row)
    _assert_sums(row["by_accounting"]["paper_literal"])
    _assert_sums(row["by_accounting"]["start_stop"])
    _assert_sums(row["no_spat_by_accounting"]["start_stop"])
    assert row["red_stops"] == {"baseline": 2, "hmpc": 0}
    assert row["green_wave_share_after_bs2"] == pytest.approx(GREEN_SHARE)
    ab = res["spat_ablation"]["n8"]
    assert ab["hmpc_savings_pct"] == pytest.approx(15.0)
    assert ab["hmpc_no_spat_savings_pct"] == pytest.approx(7.5)
    assert ab["spat_adds_pp"] == pytest.approx(7.5)
    assert ab["red_stops"] == {"baseline": 2, "hmpc": 0, "hmpc_no_spat": 1}
    assert ab["by_accounting"]["start_stop"]["spat_adds_pp"] == pytest.approx(7.5)
    assert {k: v for k, v in ab["by_accounting"]["paper_literal"].items()} == {k: v for k, v in ab.items()
                                                                               if k != "by_accounting"}
    assert ab["green_wave_share_after_bs2"] == {"hmpc": pytest.approx(GREEN_SHARE), "hmpc_no_spat": 0.0}
    _assert_sums({**row["no_spat"]})


def test_green_wave_share_needs_bs2():
    bus = pd.DataFrame({"time_s": [1.0, 2.0, 3.0], "mode": ["follow", "green-wave", "cruise"],
                        "ev_stop_served": ["", "", ""]})
    g = paper.green_wave_after(bus)
    assert g["share"] is None and "BS2 never served" in g["note"]
    bus["ev_stop_served"] = ["BS2", "", ""]
    assert paper.green_wave_after(bus)["share"] == pytest.approx(0.5)


def test_quick_mode_decomposition_sums_in_results(tmp_path):
    """The quick plan with runs that complete their routes (synthetic): every Table II and SPaT
    comparison in results.json carries a decomposition that sums; Table I stays n/a (cut before
    the end of the cycle)."""
    res = paper.reproduce(tmp_path, quick=True, workers=2, runner=FakeRunner(arrive=True), log=lambda s: None)
    disk = json.loads((tmp_path / "results.json").read_text())
    assert disk["table2"]["n8"]["by_accounting"] == json.loads(json.dumps(res["table2"]["n8"]["by_accounting"]))
    for n in ("n8", "n15"):
        for acc in ("paper_literal", "start_stop"):
            _assert_sums(disk["table2"][n]["by_accounting"][acc])
    _assert_sums(disk["spat_corridor"]["n8"])
    assert disk["spat_ablation"]["n8"]["hmpc_no_spat_savings_pct"] is not None
    for pred in ("ftmpc", "pmpc"):
        d = disk["table1"][pred]["by_accounting"]["start_stop"]
        assert d["savings_pct"] is None and "run cut at 150 s" in d["savings_note"]
        assert d["decomposition"]["total_g"] is None and d["decomposition"]["reason"]
    md = (tmp_path / "report.md").read_text()
    for needle in ("Where the savings come from", "standstill engine off", "speed profile (engines on)",
                   "paper-literal", "start-stop", "current phase only", "Ablation, paper-literal:",
                   "ratio to paper", "Reading the savings"):
        assert needle in md, needle


def test_new_keys_exist_even_when_nothing_is_comparable(quick_synthetic):
    out, _, _ = quick_synthetic
    res = json.loads((out / "results.json").read_text())
    for n in ("n8", "n15"):
        row = res["table2"][n]
        assert set(row) >= {"by_accounting", "red_stops", "green_wave_share_after_bs2"}
        for acc in ("paper_literal", "start_stop"):
            c = row["by_accounting"][acc]
            assert c["savings_pct"] is None and c["savings_note"]
            assert set(c["decomposition"]) >= set(DECOMPOSITION_KEYS)
            assert set(c["red_stops"]) == {"baseline", "hmpc"}
    assert set(res["spat_corridor"]["n8"]) >= {"by_accounting", "red_stops", "green_wave_share_after_bs2"}
    assert set(res["spat_ablation"]["n8"]) >= {"hmpc_savings_pct", "hmpc_no_spat_savings_pct", "red_stops"}
    t3 = res["table3"]["n8"]
    assert set(t3) >= {"median", "p95", "p99", "max", "over_200ms", "steps", "solver_mode"}


def test_timing_free_drops_only_timings(quick_synthetic):
    out, _, _ = quick_synthetic
    res = json.loads((out / "results.json").read_text())
    tf = paper.timing_free(res)
    text = json.dumps(tf)
    for k in ("wall_s", "started_utc", "finished_utc", "load_avg_1_5_15", "cpu_share", "finished_unix"):
        assert f'"{k}"' not in text, k
    assert "n8_ms" not in tf["table3"] and "median" not in tf["table3"]["n8"]
    assert tf["table3"]["n8"]["steps"] == res["table3"]["n8"]["steps"]
    assert tf["table2"] == res["table2"] and tf["table1"] == res["table1"]
    assert tf["spat_ablation"] == res["spat_ablation"]
    assert "solve_ms" not in tf["runs"]["t2_hmpc_n8"] and tf["runs"]["t2_hmpc_n8"]["fuel_g"] is not None


def test_machine_info_is_one_reader():
    from sumo_eacc.provenance import machine_info
    from sumo_eacc.studies import bench

    m = machine_info()
    assert set(m) >= {"cpu_model", "logical_cpus", "usable_cpus", "mem_gb", "load_avg_1_5_15", "platform", "python"}
    b = bench.machine()
    assert b["cpu"] == m["cpu_model"] and b["cores"] == m["logical_cpus"]


def test_table1_refuses_a_host_that_did_not_keep_up(full_collected):
    lead = {"distance_km": 2.6}
    r = {"until_s": 1289.0, "distance_km": 1.0}
    assert "covered only 38 %" in paper.following_incomplete(r, lead, 1289.0)
    assert paper.following_incomplete({**r, "distance_km": 2.59}, lead, 1289.0) is None
    assert "run cut at 150 s" in paper.following_incomplete({**r, "until_s": 150.0}, lead, 1289.0)
    # no lead profile (no data dir): the lead is a SUMO car and the host must complete its route
    assert "did not complete" in paper.following_incomplete({**r, "route_completed": False,
                                                              "route_fraction": 0.5}, lead, None)


def test_results_json_schema_and_numbers(quick_synthetic):
    out, _, _ = quick_synthetic
    res = json.loads((out / "results.json").read_text())
    assert set(res["table1"]) >= {"ftmpc_savings_pct", "pmpc_savings_pct"}
    # quick runs are cut by design: no savings, and the reason is said
    for pred in ("ftmpc", "pmpc"):
        assert res["table1"][f"{pred}_savings_pct"] is None
        assert "before the end of the preceding vehicle's cycle" in res["table1"][f"{pred}_savings_note"]
    for n in ("n8", "n15"):
        row = res["table2"][n]
        assert set(row) >= {"savings_pct", "trip_time_baseline_s", "trip_time_hmpc_s", "distance_km"}
        assert row["savings_pct"] is None and "bus did not complete its route" in row["savings_note"]
        assert row["trip_time_baseline_s"] == pytest.approx(300 * DT)
        assert row["distance_km"] == pytest.approx(299 * 5.0 * DT / 1000)
    assert res["table3"]["n8_ms"] == pytest.approx(20.0)
    assert res["table3"]["n15_ms"] == pytest.approx(60.0)
    assert res["table3"]["n25_ms"] == pytest.approx(200.0)
    assert res["safety"] == {**res["safety"], "collisions": 1, "red_light_violations": 0, "bus_stops_missed": 0}
    assert "versions" in res and res["versions"]["sumo-eacc"]
    cfg = res["config"]
    assert cfg["quick"] is True and cfg["workers"] == 2 and cfg["machine"]["cpu_model"]
    assert cfg["mpc_settings"]["weights"]["switch"] > 0
    assert res["complete"] is True and res["failed"] == []
    run = res["runs"]["t2_hmpc_n8"]
    assert run["summary_path"].endswith("runs/t2_hmpc_n8/summary.json")
    assert set(run["solve_ms"]) >= {"median", "p95", "max"} and run["fallbacks"]["total"] == 0
    assert res["paper"]["table1"]["pmpc_savings_pct"] == 12.11
    # quick mode caps every run
    assert all(r["spec"]["until_s"] <= paper.QUICK_UNTIL_S for r in res["runs"].values())
    assert res["runs"]["t3_hmpc_n25"]["spec"]["until_s"] == paper.QUICK_N25_UNTIL_S


def test_report_content_and_figures(quick_synthetic):
    out, _, res = quick_synthetic
    md = (out / "report.md").read_text()
    for needle in ("Table I", "Table II", "Table III", "+7.11 %", "+12.11 %", "+10.21 %", "+12.00 %",
                   "| 23 |", "i7-7500U", res["config"]["machine"]["cpu_model"], "QUICK", "following_straight",
                   "paper_corridor", "MPCSettings", "Why our numbers", "collisions 1",
                   "n/a (t1_pmpc_n8: run cut at 150 s", "n/a (t2_baseline_n8: bus did not complete its route"):
        assert needle in md, needle
    for f in ("fig3_engine_map.png", "fig6_following.png", "fig7a_space_time_n8.png", "fig7b_fuel_rate_n8.png",
              "fig7a_space_time_n15.png", "fig7b_fuel_rate_n15.png", "fig7a_space_time_spat_n8.png"):
        assert f in res["figures"], f
        assert (out / f).stat().st_size > 10_000
        assert f"]({f})" in md


def test_rerun_reuses_every_finished_run(quick_synthetic):
    out, runner, _ = quick_synthetic
    assert sorted(runner.calls) == sorted(s.name for s in paper.plan_runs(quick=True))
    mtime = (out / "runs" / "t1_pmpc_n8" / "summary.json").stat().st_mtime_ns
    logs = []
    res = paper.reproduce(out, quick=True, workers=2, runner=runner, log=logs.append)
    n = len(paper.plan_runs(quick=True))
    assert len(runner.calls) == n                      # no second simulation
    assert any(f"reusing {n} finished run(s)" in s for s in logs)
    assert (out / "runs" / "t1_pmpc_n8" / "summary.json").stat().st_mtime_ns == mtime
    assert all(r["status"] == "reused" for r in res["runs"].values())


def test_report_only_rebuilds_from_the_runs_without_running(quick_synthetic, tmp_path):
    out, _, _ = quick_synthetic
    before = json.loads((out / "results.json").read_text())

    def no_runs(spec, run_dir):
        raise AssertionError("report-only must not run anything")

    res = paper.reproduce(out, quick=True, workers=2, runner=no_runs, log=lambda s: None, report_only=True)
    assert res["config"]["report_only"] is True and res["complete"]
    a, b = paper.timing_free(before), paper.timing_free(json.loads((out / "results.json").read_text()))
    a["config"].pop("report_only", None), b["config"].pop("report_only")
    assert a == b
    assert "rebuilt from the finished runs" in (out / "report.md").read_text()
    # a run made with other settings is not used: it is missing, and the report says so
    shutil.copytree(out / "runs", tmp_path / "runs")
    spec = json.loads((tmp_path / "runs" / "t2_hmpc_n8" / "spec.json").read_text())
    spec["key"]["horizon"] = 9
    (tmp_path / "runs" / "t2_hmpc_n8" / "spec.json").write_text(json.dumps(spec))
    logs = []
    res = paper.reproduce(tmp_path, quick=True, runner=no_runs, log=logs.append, report_only=True)
    assert not res["complete"] and [f["name"] for f in res["failed"]] == ["t2_hmpc_n8"]
    assert any("made with other settings" in x for x in logs)


def test_failed_run_is_reported_not_fatal(tmp_path):
    class Failing(FakeRunner):
        def __call__(self, spec, run_dir):
            if spec.name == "t3_hmpc_n25":
                return 1, "solver exploded"
            return super().__call__(spec, run_dir)

    res = paper.reproduce(tmp_path, quick=True, workers=1, runner=Failing(), log=lambda s: None)
    assert res["complete"] is False and res["failed"][0]["name"] == "t3_hmpc_n25"
    assert res["table3"]["n25_ms"] is None and res["table3"]["n8_ms"] == pytest.approx(20.0)
    assert "solver exploded" in (tmp_path / "report.md").read_text()


def test_plan_full_and_quick():
    full = {s.name: s for s in paper.plan_runs()}
    lit = {"t1_ftmpc_n8", "t1_pmpc_n8", "t2_baseline_n8", "t2_hmpc_n8", "t2_baseline_n15", "t2_hmpc_n15",
           "spat_baseline_n8", "spat_hmpc_n8", "spat_hmpc_n8_nospat"}
    assert set(full) == lit | {f"{x}_startstop" for x in lit} | {"t3_hmpc_n25"}
    assert all(full[x].start_stop == "off" and full[f"{x}_startstop"].start_stop == "on" for x in lit)
    assert {s.scenario.rsplit("/", 1)[-1] for n, s in full.items() if n.startswith("spat")} == {"paper_corridor_spat"}
    assert full["spat_hmpc_n8_nospat"].spat == "current" and full["spat_hmpc_n8"].spat is None
    assert all(s.horizon == 8 for n, s in full.items() if n.startswith("spat"))
    assert full["t1_ftmpc_n8"].prediction == "ftmpc" and full["t1_pmpc_n8"].prediction == "pmpc"
    assert full["t2_hmpc_n15"].horizon == 15 and full["t2_hmpc_n15"].until_s is None
    assert all(s.prediction == "pmpc" for n, s in full.items() if n.startswith("t2"))
    assert full["t2_baseline_n8"].solver is None
    capped = paper.plan_runs(until_cap=30.0, solver="SCIP")
    assert all(s.until_s <= 30.0 for s in capped)
    assert {s.solver for s in capped if s.controller == "hmpc"} == {"SCIP"}


@pytest.mark.parametrize("argv, needle", [
    (["paper", "--out", "X", "--workers", "0"], "--workers"),
    (["paper", "--out", "X", "--solver", "NOPE"], "unknown solver"),
    (["paper", "--out", "X", "--until", "abc"], "--until"),
])
def test_bad_input_is_one_line_exit_2(argv, needle, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli_main(argv) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1
    assert not (tmp_path / "X").exists()


def _quick(out):
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "paper", "--quick", "--out", str(out)],
                       capture_output=True, text=True, timeout=3600)
    assert p.returncode == 0, p.stderr[-2000:]
    return p, json.loads((out / "results.json").read_text())


@pytest.mark.slow
def test_real_quick_reproduction_twice_gives_the_same_results(tmp_path):
    """The real thing, short: ``sumo-eacc paper --quick`` (minutes on 2 cores), twice from scratch
    with the same command: results.json identical apart from timings and timestamps."""
    out = tmp_path / "q"
    p, res = _quick(out)
    assert res["complete"]
    # the caveat is on the console next to the percentages
    lines = p.stdout.splitlines()
    cav = [i for i, ln in enumerate(lines) if "NOT comparable with the paper" in ln]
    tab = [i for i, ln in enumerate(lines) if ln.startswith("Table I ")]
    assert cav and tab and cav[0] < tab[0]
    # quick runs are cut by design: savings n/a with the reason (never a number from a partial run)
    assert res["table1"]["pmpc_savings_pct"] is None and res["table1"]["pmpc_savings_note"]
    assert res["table2"]["n8"]["by_accounting"]["start_stop"]["savings_pct"] is None
    assert res["spat_ablation"]["n8"]["hmpc_savings_pct"] is None
    assert res["table3"]["n25_ms"] is not None
    assert res["safety"]["collisions"] == 0 and res["safety"]["red_light_violations"] == 0
    assert "Table I" in (out / "report.md").read_text()
    first = json.dumps(paper.timing_free(res), indent=1, sort_keys=True)
    shutil.rmtree(out)
    _, res2 = _quick(out)
    second = json.dumps(paper.timing_free(res2), indent=1, sort_keys=True)
    assert first == second
