"""Sweep: grid expansion and run ids, validation, kill + resume, failed runs, Dask = local.

Simulations use the cheap ``sumo`` and ``baseline`` controllers on city_grid for 30 s (bus0
departs at t = 0); every run is its own process, so these tests start real sweeps.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sumo_eacc.cli import main
from sumo_eacc.errors import InputError
from sumo_eacc.studies import sweep

UNTIL = 30


def _write(tmp_path: Path, text: str, name: str = "study.toml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def _complete(out: Path) -> set[str]:
    runs = out / "runs"
    if not runs.is_dir():
        return set()
    return {d.name for d in runs.iterdir() if not d.name.startswith(".") and sweep.run_state(d) == "ok"}


def _processes_mentioning(text: str) -> list[int]:
    pids = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit() or int(d.name) == os.getpid():
            continue
        try:
            cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        if text in cmd:
            pids.append(int(d.name))
    return pids


# --------------------------------------------------------------------------- grid and run ids
def test_grid_expansion_and_peer_collapse(tmp_path):
    p = _write(tmp_path, """
[study]
name = "g"
until_s = 100
[grid]
scenario = ["city_grid", "paper_corridor"]
controller = ["hmpc", "sumo"]
horizon = [8, 15]
seed = [1, 2]
""")
    st = sweep.load_study(p)
    assert st.grid_points == 16
    # hmpc: 2 scenarios x 2 horizons x 2 seeds; sumo ignores the horizon: 2 x 2
    assert len(st.runs) == 12
    ids = [r.run_id for r in st.runs]
    assert len(set(ids)) == len(ids)
    assert all(len(i) == sweep.ID_LEN and int(i, 16) >= 0 for i in ids)
    sumo = [r.config for r in st.runs if r.config["controller"] == "sumo"]
    assert len(sumo) == 4 and all(c["horizon"] is None for c in sumo)
    assert all(r.config["until_s"] == 100.0 for r in st.runs)
    assert st.reference == "sumo"
    # order: the grid's own order, scenario outermost
    assert [r.config["scenario"] for r in st.runs[:6]] == ["city_grid"] * 6
    # the same file gives the same ids
    assert [r.run_id for r in sweep.load_study(p).runs] == ids


def test_until_cap_and_grid_until(tmp_path):
    # [study] until_s caps the grid's until_s values (and is the default when the grid has none)
    p = _write(tmp_path, '[study]\nuntil_s = 100\n[grid]\nscenario = "x"\ncontroller = "sumo"\nuntil_s = [50, 300]\n')
    assert sorted(r.config["until_s"] for r in sweep.load_study(p).runs) == [50.0, 100.0]
    p2 = _write(tmp_path, '[grid]\nscenario = "x"\n', "b.toml")
    assert sweep.load_study(p2).runs[0].config["until_s"] is None


def test_run_id_stability():
    a = {"scenario": "city_grid", "controller": "hmpc", "horizon": 8, "seed": 1, "until_s": 100.0}
    b = dict(reversed(list(a.items())))
    assert sweep.run_id(a) == sweep.run_id(b) == sweep.run_id({**a, "prediction": None, "mass_kg": None})
    assert sweep.run_id(a) != sweep.run_id({**a, "seed": 2})
    assert sweep.run_id(a) != sweep.run_id({**a, "horizon": 15})
    # defaults are part of the canonical form: controller hmpc, seed 42
    assert sweep.run_id({"scenario": "x"}) == sweep.run_id({"scenario": "x", "controller": "hmpc", "seed": 42})
    # SUMO's own driver ignores the MPC options
    assert sweep.run_id({"scenario": "x", "controller": "sumo", "horizon": 8, "solver": "SCIP"}) == \
        sweep.run_id({"scenario": "x", "controller": "sumo"})
    # golden value: run ids name the folders of existing studies; the canonical form must not drift
    assert sweep.canonical_json(a) == (
        '{"buses":null,"controller":"hmpc","demand_scale":null,"dwell_s":null,"horizon":8,'
        '"mass_kg":null,"offset_shift_s":null,"prediction":null,"scenario":"city_grid","seed":1,'
        '"solver":null,"solver_time_limit_ms":null,"until_s":100.0}')
    assert sweep.run_id(a) == "bc37c411b165"


def test_drive_column_keeps_the_ids_of_studies_without_it():
    """``drive`` (run --drive) joined the grid later: unset, it is not in the canonical form
    (the golden id above holds); set, it names another run; the peers ignore it."""
    a = {"scenario": "city_grid", "controller": "hmpc", "horizon": 8, "seed": 1, "until_s": 100.0}
    assert sweep.run_id({**a, "drive": None}) == sweep.run_id(a) == "bc37c411b165"
    assert sweep.run_id({**a, "drive": "eco"}) == sweep.run_id(a)   # eco is the default style
    assert sweep.run_id({**a, "drive": "punctual"}) != sweep.run_id(a)
    peer = {"scenario": "x", "controller": "sumo"}
    assert sweep.run_id({**peer, "drive": "punctual"}) == sweep.run_id(peer)
    assert sweep.reference_config({**a, "drive": "punctual"}, "sumo")["drive"] is None
    with pytest.raises(InputError, match="drive"):
        sweep.VALIDATORS["drive"]("drive", "fast")


def test_int_and_float_spellings_give_one_id(tmp_path):
    p1 = _write(tmp_path, '[grid]\nscenario = "x"\nmass_kg = 15000\nuntil_s = 60\n', "a.toml")
    p2 = _write(tmp_path, '[grid]\nscenario = "x"\nmass_kg = 15000.0\nuntil_s = 60.0\n', "b.toml")
    assert sweep.load_study(p1).runs[0].run_id == sweep.load_study(p2).runs[0].run_id


def test_reference_config():
    cfg = sweep.canonical({"scenario": "x", "controller": "hmpc", "horizon": 15, "seed": 3, "dwell_s": 20.0})
    ref = sweep.reference_config(cfg, "sumo")
    assert ref["controller"] == "sumo" and ref["horizon"] is None and ref["seed"] == 3 and ref["dwell_s"] == 20.0
    ref2 = sweep.reference_config(cfg, "baseline")
    assert ref2["horizon"] == 15


# ------------------------------------------------------------------------------- bad studies
BAD = {
    "malformed": "[grid\nscenario = 'x'",
    "unknown_section": "[grids]\nscenario = 'x'",
    "unknown_grid_key": "[grid]\nscenario = 'x'\nhorizn = [8]",
    "unknown_study_key": "[study]\nname = 'x'\nworkers = 3\n[grid]\nscenario = 'x'",
    "no_grid": "[study]\nname = 'x'",
    "empty_list": "[grid]\nscenario = []",
    "no_scenario": "[grid]\ncontroller = ['hmpc']",
    "bad_controller": "[grid]\nscenario = 'x'\ncontroller = ['mpc']",
    "horizon_1": "[grid]\nscenario = 'x'\nhorizon = [1]",
    "horizon_text": "[grid]\nscenario = 'x'\nhorizon = ['8']",
    "seed_negative": "[grid]\nscenario = 'x'\nseed = [-1]",
    "seed_bool": "[grid]\nscenario = 'x'\nseed = true",
    "mass_absurd": "[grid]\nscenario = 'x'\nmass_kg = [1e9]",
    "demand_zero": "[grid]\nscenario = 'x'\ndemand_scale = [0]",
    "dwell_negative": "[grid]\nscenario = 'x'\ndwell_s = [-3]",
    "bad_solver": "[grid]\nscenario = 'x'\nsolver = ['FOO']",
    "bad_prediction": "[grid]\nscenario = 'x'\nprediction = ['oracle']",
    "duplicate": "[grid]\nscenario = 'x'\nseed = [1, 1]",
    "until_negative": "[study]\nuntil_s = -5\n[grid]\nscenario = 'x'",
    "reference_absent": "[study]\nreference = 'glosa'\n[grid]\nscenario = 'x'\ncontroller = ['hmpc', 'sumo']",
    "grid_not_table": "grid = 3",
    "nan": "[grid]\nscenario = 'x'\noffset_shift_s = [nan]",
}


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_study_one_line_exit_2(tmp_path, capsys, name):
    p = _write(tmp_path, BAD[name])
    rc = main(["sweep", str(p), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert rc == 2
    assert len(err.splitlines()) == 1 and err.startswith("sumo-eacc sweep: error:"), err
    assert not (tmp_path / "out" / "runs").exists()


@pytest.mark.parametrize("argv", [["--workers", "0"], ["--workers", "two"], ["--dask", "local:x"],
                                  ["--dask", "local:0"]])
def test_bad_options_one_line_exit_2(tmp_path, capsys, argv):
    p = _write(tmp_path, "[grid]\nscenario = 'x'\n")
    rc = main(["sweep", str(p), "--out", str(tmp_path / "out"), "--quiet", *argv])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and len([ln for ln in err if "error" in ln]) == 1 and err[-1].startswith("sumo-eacc sweep: error:")


def test_missing_study_file(tmp_path, capsys):
    assert main(["sweep", str(tmp_path / "nope.toml"), "--out", str(tmp_path / "o")]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_dry_run_lists_runs(tmp_path, capsys):
    p = _write(tmp_path, "[grid]\nscenario = 'city_grid'\ncontroller = ['sumo', 'baseline']\nseed = [1, 2]\n")
    assert main(["sweep", str(p), "--out", str(tmp_path / "o"), "--dry-run"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 4 and all("todo" in ln for ln in out)
    assert not (tmp_path / "o" / "runs").exists()


# ---------------------------------------------------------------------------- real sweeps
def _cmd(study: Path, out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "sumo_eacc", "sweep", str(study), "--out", str(out), "--quiet", *extra]


@pytest.mark.sumo
def test_killed_sweep_resumes_without_loss_or_duplicates(tmp_path):
    study = _write(tmp_path, f"""
[study]
name = "kill"
until_s = {UNTIL}
[grid]
scenario = "city_grid"
controller = "sumo"
buses = "bus0"
seed = [1, 2, 3]
""")
    out = tmp_path / "out"
    ids = {r.run_id for r in sweep.load_study(study).runs}
    proc = subprocess.Popen(_cmd(study, out, "--workers", "2"), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.time() + 900  # a hang guard, not a speed claim: a loaded machine may be slow
    while not _complete(out) and time.time() < deadline and proc.poll() is None:
        time.sleep(0.1)
    proc.kill()
    proc.wait()
    first = _complete(out)
    assert first and first < ids, "kill must come after the first run and before the last"
    stamps = {r: (out / "runs" / r / "summary.json").stat().st_mtime_ns for r in first}
    # the run processes die with the sweep (no orphans finishing behind our back)
    deadline = time.time() + 120  # hang guard (killed processes can take a while on a loaded machine)
    while _processes_mentioning(str(out)) and time.time() < deadline:
        time.sleep(0.2)
    assert not _processes_mentioning(str(out))
    res = subprocess.run(_cmd(study, out, "--workers", "2"), capture_output=True, text=True, timeout=180)
    assert res.returncode == 0, res.stderr
    assert f"{len(first)} already complete" in res.stderr
    folders = [d.name for d in (out / "runs").iterdir()]
    assert sorted(folders) == sorted(ids)   # exactly once each, no leftover .tmp-* folders
    for r in first:   # complete runs were not redone
        assert (out / "runs" / r / "summary.json").stat().st_mtime_ns == stamps[r]
    for name in ("results.parquet", "results.csv"):
        df = pd.read_parquet(out / name) if name.endswith("parquet") else pd.read_csv(out / name)
        assert len(df) == 3 and df["run_id"].is_unique and set(df["run_id"]) == ids
        assert (df["status"] == "ok").all() and df["fuel_g"].notna().all()
    info = json.loads((out / "study.json").read_text())
    assert info["versions"]["sumo"] and info["study"]["name"] == "kill" and len(info["run_ids"]) == 3
    for r in ids:
        meta = json.loads((out / "runs" / r / "run.json").read_text())
        assert meta["run_id"] == r and sweep.run_id(meta["config"]) == r and meta["sim_s"] > 0


@pytest.mark.sumo
def test_failed_runs_are_recorded_and_retried(tmp_path):
    study = _write(tmp_path, f"""
[study]
name = "fail"
until_s = {UNTIL}
[grid]
scenario = ["city_grid", "following_straight", "{tmp_path / 'no_such_scenario'}"]
controller = "sumo"
dwell_s = 15
""")
    out = tmp_path / "out"
    res = subprocess.run(_cmd(study, out, "--workers", "2"), capture_output=True, text=True, timeout=180)
    assert res.returncode == 1, res.stderr
    df = pd.read_parquet(out / "results.parquet")
    assert len(df) == 3
    by = {Path(s).name: r for s, r in zip(df["scenario"], df.to_dict("records"))}
    assert by["city_grid"]["status"] == "ok" and by["city_grid"]["fuel_g"] > 0
    assert by["following_straight"]["status"] == "failed"
    assert "no bus <stop>" in by["following_straight"]["error"]      # impossible parameter
    assert by["no_such_scenario"]["status"] == "failed"
    assert "scenario not found" in by["no_such_scenario"]["error"]
    for r in df[df["status"] == "failed"]["run_id"]:
        f = json.loads((out / "runs" / r / "failed.json").read_text())
        assert f["status"] == "failed" and f["error"] and "\n" not in f["error"]
    # the variant of the ok run really carries the new dwell
    ok_id = by["city_grid"]["run_id"]
    rou = next((out / "variants" / ok_id).glob("*city_grid.rou.xml")).read_text()
    assert 'duration="15"' in rou and 'duration="10"' not in rou
    # rerun: the failed ones are retried (new failed.json), the complete one is skipped
    ok_stamp = (out / "runs" / ok_id / "summary.json").stat().st_mtime_ns
    fail_id = by["no_such_scenario"]["run_id"]
    t_fail = json.loads((out / "runs" / fail_id / "failed.json").read_text())["finished_unix"]
    res = subprocess.run(_cmd(study, out, "--workers", "2"), capture_output=True, text=True, timeout=180)
    assert res.returncode == 1 and "1 already complete" in res.stderr
    assert (out / "runs" / ok_id / "summary.json").stat().st_mtime_ns == ok_stamp
    assert json.loads((out / "runs" / fail_id / "failed.json").read_text())["finished_unix"] > t_fail
    assert sorted(d.name for d in (out / "runs").iterdir()) == sorted(df["run_id"])


@pytest.fixture(scope="module")
def local_and_dask(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("dask")
    study = _write(tmp, f"""
[study]
name = "backends"
until_s = {UNTIL}
reference = "sumo"
[grid]
scenario = "city_grid"
controller = ["sumo", "baseline"]
buses = "bus0"
seed = 1
""")
    out = {}
    for name, extra in (("local", ("--workers", "2")), ("dask", ("--dask", "local:2"))):
        out[name] = tmp / name
        res = subprocess.run(_cmd(study, out[name], *extra), capture_output=True, text=True, timeout=240)
        assert res.returncode == 0, res.stderr
    return out


@pytest.mark.sumo
def test_dask_backend_gives_the_same_table(local_and_dask):
    a = pd.read_parquet(local_and_dask["local"] / "results.parquet").set_index("run_id").sort_index()
    b = pd.read_parquet(local_and_dask["dask"] / "results.parquet").set_index("run_id").sort_index()
    assert list(a.index) == list(b.index) and len(a) == 2
    same = ["status", "scenario", "controller", "horizon", "seed", "buses", "fuel_g", "fuel_l_per_100km",
            "distance_km", "trip_time_s", "savings_pct", "collisions", "red_light_violations",
            "bus_stops_missed", "min_gap_margin_m", "emergency_brakes", "fallbacks", "n_buses", "sim_s"]
    pd.testing.assert_frame_equal(a[same], b[same], check_exact=False, rtol=1e-9)
    assert (a["status"] == "ok").all()
    # savings: 30 s of city_grid complete no route, so there are none, and the table says why
    assert a["savings_pct"].isna().all()
    assert a["savings_note"].str.contains("bus0 did not complete its route").all()
    assert (a["route_completed"] == False).all() and a["route_fraction"].between(0, 0.5).all()  # noqa: E712
    assert json.loads((local_and_dask["dask"] / "study.json").read_text())["sessions"][-1]["backend"] == "dask local:2"


@pytest.mark.sumo
def test_report_on_a_real_sweep(local_and_dask, capsys):
    d = local_and_dask["local"]
    assert main(["report", str(d)]) == 0
    md = (d / "report.md").read_text()
    assert "## Safety" in md and "## Solve time" in md and "baseline N=default" in md
    assert (d / "report_fuel_time.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # 30 s runs complete no route: no savings (no savings plot), and the report says why
    assert not (d / "report_savings.png").exists()
    assert "## Runs without savings" in md and "bus0 did not complete its route" in md
    assert "## Route completion and stalls" in md


def test_sweep_rows_carry_the_savings_decomposition():
    """Each compared run gets the parts of its saving (pp of the reference's fuel) that sum to it."""
    from sumo_eacc.studies.sweep import RUN_KEYS, add_savings, reference_config, run_id

    def parts(allon, stand, glide, coast, restart):
        return {"fuel_g": allon - stand - glide - coast + restart, "allon_g": allon, "standstill_engine_off_g": stand,
                "moving_engine_off_g": glide + coast, "glide_g": glide, "coast_to_stop_g": coast, "restart_g": restart}

    cfg = {k: None for k in RUN_KEYS}
    cfg.update(scenario="city_grid", controller="hmpc", horizon=8, seed=42)
    base_cfg = reference_config(cfg, "baseline")
    common = {"status": "ok", "route_completed": True, "route_note": None, "distance_km": 2.0}
    base = {**{k: base_cfg.get(k) for k in RUN_KEYS}, **common, "run_id": run_id(base_cfg), "fuel_g": 1000.0,
            "_fuel_parts_g": parts(1000.0, 0.0, 0.0, 0.0, 0.0)}
    hm = {**{k: cfg.get(k) for k in RUN_KEYS}, **common, "run_id": run_id(cfg), "fuel_g": 900.0,
          "_fuel_parts_g": parts(950.0, 10.0, 30.0, 20.0, 10.0)}
    rows = [base, hm]
    add_savings(rows, "baseline")
    assert hm["savings_pct"] == pytest.approx(10.0)
    got = [hm[c] for c in ("savings_standstill_pp", "savings_glide_pp", "savings_coast_pp", "savings_profile_pp",
                           "savings_restart_pp")]
    assert got == pytest.approx([1.0, 3.0, 2.0, 5.0, -1.0])
    assert sum(got) == pytest.approx(hm["savings_pct"])


def test_results_parquet_carries_the_studys_versions(tmp_path):
    info = {"versions": {"sumo-eacc": "9.9", "sumo": "1.28.0", "git": {"commit": "abc123", "dirty": False}}}
    (tmp_path / "study.json").write_text(json.dumps(info))
    sweep.write_results(pd.DataFrame({"run_id": ["r1"], "fuel_g": [1.0]}), tmp_path)
    back = sweep.read_results(tmp_path)
    assert back.attrs["provenance"]["versions"] == info["versions"]
    assert list(back["run_id"]) == ["r1"] and list(pd.read_csv(tmp_path / "results.csv").columns) == ["run_id", "fuel_g"]
