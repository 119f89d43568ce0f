"""CLI conventions and honest messages (issue 18 items 2, 4, 5): --version, -v/--quiet on every
command, help texts, progress lines in logs, --gui without a display, CVXPY warnings counted,
the summary table's flags, a --bus that is no bus, fuel with an unused grade column, the paper
caveat and the missing-data note."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import warnings

import pytest

from sumo_eacc.cli import build_parser, main
from sumo_eacc.config import NETWORKS_DIR

CORRIDOR = NETWORKS_DIR / "paper_corridor"


def cli(*args, env=None, timeout=300):
    e = dict(os.environ)
    e.update(env or {})
    return subprocess.run([sys.executable, "-m", "sumo_eacc", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, env=e)


def _subparsers():
    p = build_parser()
    sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices


def test_version_lists_package_sumo_cvxpy_solvers(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("sumo-eacc ")
    assert any(ln.startswith("SUMO 1.") for ln in out)
    assert any(ln.startswith("CVXPY ") for ln in out)
    assert any(ln.startswith("solvers: ") and "DAQP" in ln for ln in out)


def test_every_command_takes_verbose_and_quiet_and_every_option_has_help():
    for name, sp in _subparsers().items():
        opts = sp._option_string_actions
        assert "-v" in opts and "--verbose" in opts and "--quiet" in opts, name
        assert sp.description, name
        for a in sp._actions:
            if isinstance(a, argparse._HelpAction):
                continue
            h = (a.help or "").lower()
            assert h, (name, a.option_strings or a.dest)
            for dev in ("issue", "todo", "command line:", "(development", "tests)"):
                assert dev not in h, (name, a.option_strings, a.help)
    top = build_parser()
    assert "Command line: parse" not in (top.description or "")


def test_bad_option_is_one_line_exit_2():
    r = cli("plot", "--bogus")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "error:" in r.stderr


@pytest.mark.sumo
def test_progress_lines_in_a_log_and_quiet(tmp_path):
    """stderr is a pipe here (not a terminal): plain progress lines, no bar; none with --quiet."""
    r = cli("run", CORRIDOR, "--controller", "sumo", "--until", "20", "--out", tmp_path / "a",
            env={"SUMO_EACC_PROGRESS_S": "0"})
    assert r.returncode == 0, r.stderr[-2000:]
    lines = [ln for ln in r.stderr.splitlines() if "sim s" in ln]
    assert lines and lines[0].startswith("paper_corridor: ") and "elapsed" in lines[0] and "\r" not in r.stderr
    assert r.stdout.startswith("SUMO settings by sumo-eacc:")
    r = cli("run", CORRIDOR, "--controller", "sumo", "--until", "20", "--out", tmp_path / "b",
            "--quiet", env={"SUMO_EACC_PROGRESS_S": "0"})
    assert r.returncode == 0 and "sim s" not in r.stderr and r.stdout == ""


def test_gui_without_display_fails_fast(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if not sys.platform.startswith("linux"):
        pytest.skip("the display check is for Linux")
    assert main(["run", str(CORRIDOR), "--controller", "sumo", "--gui"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--gui needs a display" in err[0]


def test_counted_warnings():
    from sumo_eacc.console import CountedWarnings

    shown = []
    with warnings.catch_warnings():
        warnings.simplefilter("always")
        old = warnings.showwarning
        warnings.showwarning = lambda *a, **k: shown.append(str(a[0]))
        try:
            with CountedWarnings() as cw:
                for _ in range(5):
                    warnings.warn("Solution may be inaccurate. Try another solver, ...", UserWarning)
                for _ in range(3):
                    warnings.warn("something else", RuntimeWarning)
        finally:
            warnings.showwarning = old
    assert cw.count == 5
    assert shown == ["something else"]          # the others once, the inaccurate ones never


@pytest.mark.sumo
def test_driver_counts_cvxpy_warnings_in_the_summary(tmp_path):
    code = f"""
import warnings, json
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import RunOptions, run_simulation
from sumo_eacc.cosim.peers import SumoPeer
class Warn(SumoPeer):
    def step(self, obs):
        warnings.warn("Solution may be inaccurate. Try another solver.", UserWarning)
        return super().step(obs)
r = run_simulation(load_scenario("paper_corridor"), lambda vid: Warn(), RunOptions(until_s=10))
print(json.dumps([r.summary["solver_inaccurate_warnings"], [n for n in r.notes if "inaccurate" in n],
                  int((r.trace["role"] == "bus").sum())]))
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=200)
    assert p.returncode == 0, p.stderr[-2000:]
    import json

    count, notes, steps = json.loads(p.stdout.strip().splitlines()[-1])
    assert count == steps > 0 and len(notes) == 1          # one warning per controller step, counted
    assert "Solution may be inaccurate" not in p.stderr


def test_summary_table_flags_what_needs_attention():
    from sumo_eacc.commands.run import attention, summary_table

    ok = {"n_buses": 1, "collisions": 0, "red_light_violations": 0, "min_gap_margin_m": -1e-9, "route_completed": True,
          "sumo_overrides": 0, "fallbacks": {"total": 0, "by_level": {}}, "bus_stops_missed": 0}
    assert attention(ok) == {}
    assert "nothing needs attention" in summary_table(ok)
    bad = dict(ok, min_gap_margin_m=-0.8, route_completed=False, route_fraction=0.4, sumo_overrides=3,
               fallbacks={"total": 4, "by_level": {"1": 3, "2": 1, "3": 0}}, solver_inaccurate_warnings=2)
    flags = attention(bad)
    assert set(flags) == {"min gap margin", "route", "SUMO overrides", "fallbacks", "solver warnings"}
    table = summary_table(bad)
    assert "<-- closer to the leader than the safe gap d_s" in table
    assert "level 1/2/3: 3/1/0" in table and "needs attention: 5 row(s)" in table


def test_summary_table_has_no_negative_zero():
    from sumo_eacc.commands.run import summary_table

    table = summary_table({"n_buses": 1, "min_gap_margin_m": -0.001, "engine_off_time_s": -0.01, "route_completed": True})
    assert "-0.00" not in table and "-0.0 " not in table
    assert [ln for ln in table.splitlines() if ln.startswith("min gap margin")][0].endswith(" 0.00 m")
    assert "-1.40 m" in summary_table({"min_gap_margin_m": -1.4})


@pytest.mark.sumo
def test_bus_that_is_not_a_bus_is_warned_with_the_mass(tmp_path):
    r = cli("run", CORRIDOR / "paper_corridor.sumocfg", "--controller", "sumo", "--bus", "oncoming", "--until", "15",
            "--mass-kg", "12000",
            "--out", tmp_path / "o")
    assert r.returncode == 0, r.stderr[-2000:]
    w = [ln for ln in r.stderr.splitlines() if ln.startswith("warning: --bus oncoming")]
    assert w and "vClass passenger, not a bus" in w[0] and "12000 kg city bus" in w[0]


def test_fuel_warns_about_an_unused_grade_column(tmp_path, capsys):
    f = tmp_path / "c.csv"
    f.write_text("time_s,speed_mps,slope_deg\n0,0,1\n1,2,1\n2,4,1\n")
    assert main(["fuel", str(f)]) == 0
    err = capsys.readouterr().err
    assert "warning: column 'slope_deg' looks like a road grade but is not used" in err
    assert "--grade-column slope_deg" in err
    assert main(["fuel", str(f), "--grade-column", "slope_deg"]) == 0
    assert "warning" not in capsys.readouterr().err
    f.write_text("time_s,speed_mps,altitude_m\n0,0,1\n1,2,1\n2,4,1\n")
    assert main(["fuel", str(f)]) == 0
    assert "looks like an elevation" in capsys.readouterr().err


def test_paper_caveat_and_data_note():
    from sumo_eacc.commands.paper import caveats
    from sumo_eacc.studies.plots import data_note

    assert caveats({"runs": {}}, quick=False, until=None) == []
    assert "NOT comparable with the paper" in caveats({"runs": {}}, quick=True, until=None)[0]
    no_data = {"config": {"engine_reference_map": "built-in parametric",
                          "scenario": {"lead_id": "lead", "lead_profile": "cycles/x.csv", "lead_profile_used": None}}}
    note = data_note(no_data)
    assert note == "no reference data: built-in engine map, lead: a SUMO car, not the recorded cycle"
    assert data_note({"config": {"engine_reference_map": "ADVISOR FC_CI60 scaled",
                                 "scenario": {"lead_id": "lead", "lead_profile": "c.csv",
                                              "lead_profile_used": "/d/c.csv"}}}) == ""
    from sumo_eacc.commands.run import summary_table

    assert summary_table(no_data).splitlines()[0].split()[:2] == ["reference", "data"]
    assert "lead: a SUMO car" in summary_table(no_data).splitlines()[0]
    lines = caveats({"runs": {"a": {"data_note": note}}}, quick=False, until=None)
    assert lines == [f"CAVEAT: {note} (no data folder): NOT comparable with the paper"]


def test_run_help_says_the_default_buses_as_they_are():
    from sumo_eacc.cli import build_parser
    from sumo_eacc.scenario import load_scenario

    run = build_parser()._subparsers._group_actions[0].choices["run"]
    text = " ".join(run.format_help().split())
    assert "default: the scenario's [bus] ids; for a bare .sumocfg, the first vehicle of vClass bus to depart" in text
    assert load_scenario("city_grid").bus_ids == ("bus0", "bus1", "bus2")   # all of [bus] ids, not the first
    cfg = load_scenario("networks/city_grid/city_grid.sumocfg")
    assert cfg.bus_ids == ("bus0",) and any("first vehicle of vClass bus to depart" in n for n in cfg.notes)


def test_an_unwritable_out_names_the_option(capsys):
    from sumo_eacc.cli import _option_of_path, build_parser, main

    assert main(["compare", "paper_corridor", "--controllers", "sumo", "--until", "5", "--out", "/proc/forbidden"]) == 2
    err = capsys.readouterr().err
    assert err == "sumo-eacc compare: error: --out /proc/forbidden: No such file or directory\n"
    parser = build_parser()
    args = parser.parse_args(["sweep", "s.toml", "--out", "/proc/forbidden/x"])
    assert _option_of_path(parser, args, "/proc/forbidden") == "--out /proc/forbidden/x"
    assert _option_of_path(parser, args, "/proc/forbidden/x/runs/r1/run.json") == "--out /proc/forbidden/x"
    assert _option_of_path(parser, args, "/somewhere/else") is None and _option_of_path(parser, args, None) is None


@pytest.mark.sumo
def test_compare_has_a_default_out_folder_as_run_has(tmp_path, monkeypatch):
    """`compare` without --out writes to out/<scenario>-compare (run: out/<scenario>-<controller>-N<h>);
    it required --out, which a new user met as 'the following arguments are required'."""
    monkeypatch.chdir(tmp_path)
    assert main(["compare", str(NETWORKS_DIR / "paper_corridor"), "--controllers", "sumo", "--until", "5",
                 "--quiet", "--workers", "1"]) == 0
    assert (tmp_path / "out" / "paper_corridor-compare" / "compare.json").is_file()
