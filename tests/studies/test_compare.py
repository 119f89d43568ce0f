"""compare: run execution (reuse, spec changes, failures), table, CLI errors, a short real run."""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import pytest

from sumo_eacc.cli import main as cli_main
from sumo_eacc.errors import InputError
from sumo_eacc.studies import compare
from sumo_eacc.studies.runs import RunSpec, execute_runs


class FakeRunner:
    """Writes a minimal summary.json instead of simulating; counts calls."""

    def __init__(self, fail: dict | None = None):
        self.calls: list[str] = []
        self.fail = fail or {}

    def __call__(self, spec: RunSpec, run_dir):
        self.calls.append(spec.name)
        if spec.name in self.fail:
            return self.fail[spec.name], f"error: {spec.name} broke"
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "summary.json").write_text(json.dumps({"fuel_g": 100.0 + len(spec.name), "trip_time_s": 10.0}))
        return 0, ""


def _specs(until=10.0):
    return [RunSpec("a", "x", "sumo", until_s=until), RunSpec("b", "x", "baseline", horizon=8, until_s=until)]


def test_execute_reuses_finished_runs_and_reruns_changed_specs(tmp_path):
    r = FakeRunner()
    out = execute_runs(_specs(), tmp_path, workers=2, runner=r, log=lambda s: None)
    assert sorted(r.calls) == ["a", "b"] and {o.status for o in out.values()} == {"done"}
    assert (tmp_path / "a" / "spec.json").is_file()
    mtime = (tmp_path / "a" / "summary.json").stat().st_mtime_ns
    out = execute_runs(_specs(), tmp_path, workers=2, runner=r, log=lambda s: None)
    assert sorted(r.calls) == ["a", "b"]                     # no second simulation
    assert {o.status for o in out.values()} == {"reused"}
    assert (tmp_path / "a" / "summary.json").stat().st_mtime_ns == mtime
    execute_runs(_specs(until=20.0), tmp_path, workers=1, runner=r, log=lambda s: None)
    assert sorted(r.calls) == ["a", "a", "b", "b"]            # other settings: run again


def test_execute_records_failures_and_stops_on_input_errors(tmp_path):
    r = FakeRunner(fail={"a": 1})
    out = execute_runs(_specs(), tmp_path, workers=1, runner=r, log=lambda s: None)
    assert out["a"].status == "failed" and "broke" in out["a"].error
    assert out["b"].status == "done"
    r2 = FakeRunner(fail={"a": 2})
    with pytest.raises(InputError, match="broke"):
        execute_runs(_specs(), tmp_path / "2", workers=1, runner=r2, log=lambda s: None)
    with pytest.raises(InputError, match="duplicate"):
        execute_runs([RunSpec("a", "x", "sumo")] * 2, tmp_path / "3", runner=r, log=lambda s: None)


def test_runspec_argv_drops_mpc_options_for_peers(tmp_path):
    a = RunSpec("s", "paper_corridor", "sumo", horizon=8, prediction="pmpc", solver="SCIP", until_s=20).argv(tmp_path)
    assert "--horizon" not in a and "--solver" not in a and a[a.index("--until") + 1] == "20"
    b = RunSpec("h", "paper_corridor", "hmpc", horizon=15, prediction="ftmpc").argv(tmp_path)
    assert b[b.index("--horizon") + 1] == "15" and b[b.index("--prediction") + 1] == "ftmpc"
    assert b[:3] == [sys.executable, "-m", "sumo_eacc"]
    c = RunSpec("h", "paper_corridor", "hmpc", drive="punctual").argv(tmp_path)
    assert c[c.index("--drive") + 1] == "punctual"
    assert "--drive" not in RunSpec("s", "paper_corridor", "sumo", drive="punctual").argv(tmp_path)
    # a spec without a style keeps the key of runs made before --drive (they are reused)
    assert "drive" not in RunSpec("h", "paper_corridor", "hmpc").key()


def _done(**kw):
    """A complete run's summary (every bus arrived at the end of its route)."""
    return {"distance_km": 1.8, "trip_time_s": 100.0, "route_completed": True, "route_fraction": 1.0, **kw}


def test_table_savings_and_csv():
    rows = [compare.controller_row("baseline", _done(fuel_g=200.0, fuel_hbefa_g=250.0)),
            compare.controller_row("hmpc", _done(fuel_g=180.0, fuel_hbefa_g=240.0, trip_time_s=101.0))]
    compare.add_savings(rows, "baseline")
    assert rows[0]["savings_pct"] == 0.0
    assert rows[1]["savings_pct"] == pytest.approx(10.0)
    assert rows[1]["savings_hbefa_pct"] == pytest.approx(4.0)
    md = compare.markdown_table(rows)
    assert md.count("\n") == 3 and "| hmpc | 180.0 |" in md and "10.00" in md
    parsed = list(csv.DictReader(compare.csv_text(rows).splitlines()))
    assert parsed[1]["controller"] == "hmpc" and float(parsed[1]["savings_pct"]) == pytest.approx(10.0)


def test_savings_are_per_km_and_only_between_complete_runs():
    # the old gram-based number: a bus that stalled after 0.37 km "saved" against one that drove 1.8 km
    full = _done(fuel_g=900.0, fuel_hbefa_g=950.0)
    stalled = {"fuel_g": 240.0, "fuel_hbefa_g": 250.0, "distance_km": 0.37, "trip_time_s": 100.0,
               "route_completed": False, "route_fraction": 0.2,
               "buses": [{"vehicle_id": "bus0", "route_completed": False, "route_fraction": 0.2, "route_end": "running"}]}
    rows = [compare.controller_row("sumo", full), compare.controller_row("hmpc", stalled),
            compare.controller_row("baseline", _done(fuel_g=1000.0, fuel_hbefa_g=950.0, distance_km=2.0))]
    compare.add_savings(rows, "sumo")
    r = {x["controller"]: x for x in rows}
    assert r["hmpc"]["savings_pct"] is None and r["hmpc"]["savings_hbefa_pct"] is None
    assert "bus0 did not complete its route (20 % covered" in r["hmpc"]["savings_note"]
    assert r["hmpc"]["savings_note"].startswith("hmpc: ")
    # per km: 1000 g / 2 km = 500 g/km against 900 g / 1.8 km = 500 g/km -> 0 %, not +(-11) % in grams
    assert r["baseline"]["savings_pct"] == pytest.approx(0.0, abs=1e-9)
    assert r["baseline"]["savings_hbefa_pct"] == pytest.approx(10.0)
    md = compare.markdown_table(rows)
    assert "n/a (hmpc: bus0 did not complete its route (20 % covered" in md
    parsed = {x["controller"]: x for x in csv.DictReader(compare.csv_text(rows).splitlines())}
    assert parsed["hmpc"]["savings_pct"] == "" and "did not complete" in parsed["hmpc"]["savings_note"]
    # an incomplete reference: nothing is compared against it
    compare.add_savings(rows, "hmpc")
    assert all(x["savings_pct"] is None and x["savings_note"].startswith("hmpc: ") for x in rows)


def test_table_has_safety_columns_and_the_run_summarys_attention_rule():
    from sumo_eacc.commands.run import attention

    ok = _done(fuel_g=200.0, fuel_hbefa_g=250.0, min_gap_margin_m=-0.001, sumo_overrides=0)
    bad = _done(fuel_g=180.0, fuel_hbefa_g=240.0, min_gap_margin_m=-1.4, sumo_overrides=3)
    rows = [compare.controller_row("sumo", ok), compare.controller_row("hmpc", bad)]
    assert rows[0]["needs_attention"] == "" and attention(ok) == {}
    assert rows[1]["needs_attention"] == "; ".join(attention(bad)) == "min gap margin; SUMO overrides"
    assert rows[1]["min_gap_margin_m"] == -1.4 and rows[1]["sumo_overrides"] == 3
    md = compare.markdown_table(rows)
    assert "min gap margin [m]" in md and "SUMO overrides" in md and "needs attention" in md
    assert "| sumo |" in md and " 0.00 |" in md and "-0.00" not in md   # no negative zero
    assert "| -1.40 | 3 |" in md and "<-- min gap margin; SUMO overrides |" in md and "| no |" in md
    parsed = {x["controller"]: x for x in csv.DictReader(compare.csv_text(rows, compare.CSV_COLUMNS).splitlines())}
    assert parsed["hmpc"]["min_gap_margin_m"] == "-1.4" and parsed["hmpc"]["sumo_overrides"] == "3"
    assert parsed["hmpc"]["needs_attention"] == "min gap margin; SUMO overrides" and parsed["sumo"]["needs_attention"] == ""


def test_default_reference_is_sumo_then_baseline_then_the_first():
    assert compare.default_reference(["hmpc", "baseline", "sumo", "glosa"]) == "sumo"
    assert compare.default_reference(["hmpc", "glosa", "baseline"]) == "baseline"
    assert compare.default_reference(["glosa", "hmpc"]) == "glosa"


def test_default_reference_of_a_compare_without_reference(tmp_path):
    calls = []

    def runner(spec, run_dir):
        calls.append(spec.name)
        run_dir.mkdir(parents=True, exist_ok=True)
        fuel = {"hmpc": 800.0, "baseline": 900.0, "sumo": 1000.0}[spec.name]
        (run_dir / "summary.json").write_text(json.dumps(_done(fuel_g=fuel, fuel_hbefa_g=fuel)))
        return 0, ""

    res = compare.run_compare("paper_corridor", ["hmpc", "baseline", "sumo"], tmp_path / "c", runner=runner, workers=1)
    assert res["reference"] == "sumo" and sorted(calls) == ["baseline", "hmpc", "sumo"]
    r = {x["controller"]: x for x in res["rows"]}
    assert r["sumo"]["savings_pct"] == 0.0 and r["hmpc"]["savings_pct"] == pytest.approx(20.0)
    assert "savings relative to **sumo**" in (tmp_path / "c" / "compare.md").read_text()


def test_compare_json_and_md_carry_the_versions(tmp_path):
    from sumo_eacc.provenance import git_commit

    def runner(spec, run_dir):
        run_dir.mkdir(parents=True, exist_ok=True)
        (run_dir / "summary.json").write_text(json.dumps(_done(fuel_g=900.0, fuel_hbefa_g=900.0)))
        return 0, ""

    compare.run_compare("paper_corridor", ["sumo", "baseline"], tmp_path / "c", runner=runner, workers=1)
    doc = json.loads((tmp_path / "c" / "compare.json").read_text())
    v = doc["versions"]
    assert v["sumo-eacc"] and v["sumo"] and "cvxpy" in v and v["git"] == git_commit()
    md = (tmp_path / "c" / "compare.md").read_text()
    assert f"Versions: sumo-eacc {v['sumo-eacc']}, SUMO {v['sumo']}" in md
    if v["git"]:
        assert v["git"]["commit"][:10] in md


def test_progress_line_is_rounded_and_says_na():
    from sumo_eacc.studies.runs import done_text

    assert done_text({"fuel_g": 2112.9849, "trip_time_s": 331.6, "solve_ms": {"median": 14.447743}}) == \
        "fuel 2113.0 g, trip 331.6 s, solve median 14.4 ms"
    assert done_text({"fuel_g": 1048.9, "trip_time_s": 286.8, "solve_ms": {"median": None}}).endswith("solve median n/a")


@pytest.mark.parametrize("argv, needle", [
    (["compare", "paper_corridor", "--controllers", "hmpc,foo", "--out", "X"], "unknown controller 'foo'"),
    (["compare", "no_such_scenario_xyz", "--controllers", "sumo", "--out", "X"], "scenario not found"),
    (["compare", "paper_corridor", "--controllers", "sumo", "--reference", "hmpc", "--out", "X"], "--reference"),
    (["compare", "paper_corridor", "--controllers", "sumo", "--until", "-5", "--out", "X"], "--until"),
    (["compare", "paper_corridor", "--controllers", "sumo,sumo", "--out", "X"], "twice"),
    (["compare", "paper_corridor", "--controllers", "hmpc", "--solver", "NOPE", "--out", "X"], "unknown solver"),
    (["compare", "paper_corridor", "--controllers", "hmpc,sumo", "--drive", "fast", "--out", "X"], "--drive must be"),
    (["run", "paper_corridor", "--controller", "sumo", "--drive", "punctual", "--out", "X"], "--drive has no meaning"),
    (["compare", "paper_corridor", "--controllers", "sumo,glosa", "--drive", "punctual", "--out", "X"],
     "--drive has no meaning"),
])
def test_bad_input_is_one_line_exit_2(argv, needle, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert cli_main(argv) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1 and "Traceback" not in err
    assert not (tmp_path / "X" / "runs").exists()


@pytest.mark.sumo
def test_compare_short_run_sumo_and_baseline_then_reuse(tmp_path):
    out = tmp_path / "cmp"
    cmd = [sys.executable, "-m", "sumo_eacc", "compare", "paper_corridor", "--controllers", "sumo,baseline",
           "--reference", "sumo", "--until", "25", "--out", str(out)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert "| sumo |" in p.stdout and "| baseline |" in p.stdout
    for name in ("compare.md", "compare.csv", "compare.json", "space_time.png", "speed.png", "fuel_rate.png"):
        assert (out / name).is_file() and (out / name).stat().st_size > 0, name
    res = json.loads((out / "compare.json").read_text())
    rows = {r["controller"]: r for r in res["rows"]}
    # 25 s of a 2.5 km corridor: neither run completed its route, so there are no savings
    for r in rows.values():
        assert r["savings_pct"] is None and "bus did not complete its route" in r["savings_note"]
        assert r["route_completed"] is False and 0 < r["route_fraction"] < 0.1
    assert rows["baseline"]["solve_ms_median"] is not None and rows["sumo"]["solve_ms_median"] is None
    assert rows["baseline"]["rms_jerk_mps3"] is not None
    # beside the bus figures: the network totals of all vehicles (SUMO's tripinfo), per controller
    for r in rows.values():
        assert r["network.vehicles"] > 0 and r["network.fuel_hbefa_g"] > r["network.buses_fuel_hbefa_g"] > 0
    for r in rows.values():
        assert r["collisions"] == 0 and r["fuel_g"] > 0 and r["fuel_hbefa_g"] > 0
    md = (out / "compare.md").read_text()
    assert "savings relative to **sumo**" in md and "![space_time](space_time.png)" in md
    assert "Network, all vehicles" in md and "network.fuel_hbefa_g" in (out / "compare.csv").read_text()
    assert "n/a (sumo: bus did not complete its route" in md and "Runs that did not complete" in md
    assert "WARNING baseline: bus did not complete its route" in p.stdout
    # each bus's trip time against the sumo peer's, printed and in compare.md; an incomplete
    # route is listed, never compared (cosim.trip_time, studies.network.trip_time_against)
    for text in (p.stdout, md):
        assert "Trip time against the `sumo` peer's same bus" in text and "| baseline | bus |" in text
        assert "n/a (route not completed)" in text
    assert rows["baseline"]["trip_time_vs_peer"]["buses"][0]["delta_s"] is None
    mtimes = {c: (out / "runs" / c / "summary.json").stat().st_mtime_ns for c in ("sumo", "baseline")}
    p2 = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert p2.returncode == 0, p2.stderr
    assert "reusing 2 finished run(s)" in p2.stderr
    assert mtimes == {c: (out / "runs" / c / "summary.json").stat().st_mtime_ns for c in ("sumo", "baseline")}
