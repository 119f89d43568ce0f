"""Bad input is refused with one clear line on stderr, exit 2, no traceback, nothing half written.

Cases already covered elsewhere are not repeated here (tests/test_cli_run.py: option errors,
malformed TOML/sumocfg, missing light; tests/test_scenario.py; tests/test_cli_engine_fuel.py:
cycle columns/NaN/negative/acceleration; tests/studies/*: bad studies, report, compare, paper).

Errors that must be found *before* SUMO starts run in-process with ``libsumo.start`` replaced by a
tripwire (a case that reached SUMO fails instead of running a simulation inside pytest); errors
only SUMO can reveal, and one case per command family, run as real subprocesses.
"""

from __future__ import annotations

import json
import shutil

import pytest

from conftest import cli_proc, one_line_error
from sumo_eacc.config import NETWORKS_DIR

CORRIDOR = NETWORKS_DIR / "paper_corridor"
NET = "paper_corridor.net.xml"
CFG = "paper_corridor.sumocfg"
ROU = "paper_corridor.rou.xml"
ADD = "paper_corridor.add.xml"


@pytest.fixture
def no_sumo(monkeypatch):
    """Any attempt to start SUMO in this process fails the test."""
    import libsumo

    def tripwire(*a, **k):
        raise AssertionError("SUMO was started: the bad input was not caught before the simulation")
    monkeypatch.setattr(libsumo, "start", tripwire)


@pytest.fixture
def corridor(tmp_path):
    d = tmp_path / "corr"
    shutil.copytree(CORRIDOR, d)
    return d


def _replace(path, old, new):
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new))


def _as_dir(p):
    p.unlink()
    p.mkdir()


def _as_broken_link(p):
    p.unlink()
    p.symlink_to(p.parent / "does-not-exist")


# ------------------------------------------------------------------------ scenario files
FILE_CASES = {
    # name: (mutation(folder), needle)
    "toml_is_folder": (lambda d: _as_dir(d / "scenario.toml"), "not a readable file"),
    "toml_broken_link": (lambda d: _as_broken_link(d / "scenario.toml"), "not a readable file"),
    "toml_not_utf8": (lambda d: (d / "scenario.toml").write_bytes(b"\xff\xfe[scenario]"), "UTF-8"),
    "sumocfg_missing": (lambda d: (d / CFG).unlink(), "sumocfg not found"),
    "sumocfg_is_folder": (lambda d: _as_dir(d / CFG), "sumocfg not found"),
    "sumocfg_broken_link": (lambda d: _as_broken_link(d / CFG), "sumocfg not found"),
    "sumocfg_wrong_root": (lambda d: (d / CFG).write_text("<routes/>"), "not a SUMO configuration"),
    "sumocfg_end_not_number": (lambda d: _replace(d / CFG, '<end value="4000"/>', '<end value="soon"/>'),
                               "not a number"),
    "net_missing": (lambda d: (d / NET).unlink(), "net-file not found"),
    "net_is_folder": (lambda d: _as_dir(d / NET), "net-file not found"),
    "net_broken_link": (lambda d: _as_broken_link(d / NET), "net-file not found"),
    "net_truncated": (lambda d: (d / NET).write_text((d / NET).read_text()[:5000]), "malformed network XML"),
    "net_wrong_root": (lambda d: (d / NET).write_text("<routes/>"), "not a SUMO network"),
    "net_zero_bytes": (lambda d: (d / NET).write_text(""), "malformed network XML"),
    "route_is_folder": (lambda d: _as_dir(d / ROU), "route file not found"),
    "additional_broken_link": (lambda d: _as_broken_link(d / ADD), "additional file not found"),
    "additional_malformed": (lambda d: (d / ADD).write_text("<additional><busStop"), "malformed route file XML"),
}


@pytest.mark.parametrize("name", sorted(FILE_CASES))
def test_scenario_file_errors(name, corridor, inproc_error, no_sumo):
    mutate, needle = FILE_CASES[name]
    mutate(corridor)
    out = corridor.parent / "out"
    line = inproc_error("run", corridor, "--controller", "sumo", "--until", "5", "--out", out)
    assert needle in line
    assert not out.exists()


TOML_CASES = {
    "until_text": ('until_s = 3000', 'until_s = "long"', "must be a number"),
    "until_nan": ('until_s = 3000', 'until_s = nan', "until_s must be in"),
    "until_negative": ('until_s = 3000', 'until_s = -1', "until_s must be in"),
    "until_absurd": ('until_s = 3000', 'until_s = 1e9', "until_s must be in"),
    "bus_ids_not_list": ('ids = ["bus"]', 'ids = "bus"', "must be a list"),
    "bus_not_in_routes": ('ids = ["bus"]', 'ids = ["ghost"]', "bus 'ghost' is not defined"),
    "lead_not_in_routes": ('id = "lead"', 'id = "ghost"', "lead 'ghost' is not defined"),
    "lead_is_the_bus": ('id = "lead"', 'id = "bus"', "cannot also be a controlled bus"),
    "lead_profile_is_folder": ("cycles/advisor_denver_16th_street_mall_bus.csv", "cycles", "lead profile not found"),
    # [controller] overrides are validated by MPCSettings: wrong types are input errors too
    "ctrl_unknown_key": ("dwell_s = 10", "dwell_s = 10\ncolour = 3", "unknown controller setting"),
    "ctrl_text_number": ("dwell_s = 10", 'dwell_s = "ten"', "must be a number"),
    "ctrl_float_horizon": ("dwell_s = 10", "dwell_s = 10\nhorizon = 8.5", "must be an integer"),
    "ctrl_absurd_horizon": ("dwell_s = 10", "dwell_s = 10\nhorizon = 500", "horizon must be"),
    "ctrl_weights_unknown": ("dwell_s = 10", "dwell_s = 10\nweights = {fuel = 1}", "unknown weight"),
    "ctrl_weights_not_table": ("dwell_s = 10", "dwell_s = 10\nweights = 3", "table of weights"),
    "ctrl_weight_text": ("dwell_s = 10", 'dwell_s = 10\nweights = {switch = "a"}', "must be a number"),
    "ctrl_negative_speed": ("dwell_s = 10", "dwell_s = 10\nmax_speed_mps = -3", "max_speed_mps"),
    "ctrl_solver_number": ("dwell_s = 10", "dwell_s = 10\nsolver = 3", "must be a string"),
    "ctrl_time_limit_zero": ("dwell_s = 10", "dwell_s = 10\nsolver_time_limit_ms = 0", "time limit"),
}


@pytest.mark.parametrize("name", sorted(TOML_CASES))
def test_scenario_toml_values(name, corridor, inproc_error, no_sumo):
    if name == "lead_profile_is_folder":
        from sumo_eacc.config import data_dir

        if data_dir(required=False) is None:  # the lead is then driven by SUMO: its profile is not read
            pytest.skip("needs the data directory (without it the lead profile is not used)")
    old, new, needle = TOML_CASES[name]
    _replace(corridor / "scenario.toml", old, new)
    out = corridor.parent / "out"
    line = inproc_error("run", corridor, "--until", "5", "--out", out)
    assert needle in line
    assert not out.exists()


def test_bad_lead_profile_in_the_data_dir(corridor, tmp_path, monkeypatch, inproc_error, no_sumo):
    data = tmp_path / "data"
    (data / "cycles").mkdir(parents=True)
    (data / "cycles" / "lead.csv").write_text("time_s,speed_mps\n0,1\n1,nan\n")
    monkeypatch.setenv("SUMO_EACC_DATA", str(data))
    _replace(corridor / "scenario.toml", "cycles/advisor_denver_16th_street_mall_bus.csv", "cycles/lead.csv")
    assert "speed profile" in inproc_error("run", corridor, "--controller", "sumo", "--until", "5")


# ------------------------------------------------------------------------------ options
@pytest.mark.parametrize("args, needle", [
    (["--until", "inf"], "--until must be finite"),
    (["--until", "nan"], "--until must be finite"),
    (["--until", "2e6"], "--until must be <="),
    (["--horizon", "-3"], "--horizon"),
    (["--horizon", "8.5"], "integer"),
    (["--solver-time-limit-ms", "nan"], "finite"),
    (["--solver-time-limit-ms", "1e9"], "<= 600000"),
    (["--solver-time-limit-ms", "0.01"], "time limit"),
    (["--seed", "-1"], "--seed"),
    (["--solver", "OSQP"], "cannot solve the mixed-integer"),
    (["--solver", "CLARABEL"], "cannot solve the hmpc problem"),
    (["--controller", "baseline", "--solver", "HIGHS"], "cannot solve the baseline problem"),
    (["--bus", "ghost"], "bus 'ghost' is not defined"),
])
def test_run_option_errors(args, needle, inproc_error, no_sumo, tmp_path):
    out = tmp_path / "out"
    assert needle in inproc_error("run", CORRIDOR, *args, "--out", out)
    assert not out.exists()


def test_solver_not_installed_is_refused_before_sumo(inproc_error, no_sumo, tmp_path):
    """A solver that is not installed used to fail every step: the run drove on fallbacks, rc 0."""
    from sumo_eacc.mpc import solvers

    missing = next((s for s in ("ECOS", "GUROBI", "HIGHS") if s not in solvers.cp.installed_solvers()
                    or (s == "GUROBI" and not solvers._gurobi_usable())), None)
    if missing is None:
        pytest.skip("every known solver is installed")
    line = inproc_error("run", CORRIDOR, "--solver", missing, "--out", tmp_path / "o")
    assert "not installed" in line or "cannot solve" in line


def test_out_is_a_file_refused_before_the_simulation(tmp_path, inproc_error, no_sumo):
    f = tmp_path / "file"
    f.write_text("keep me")
    assert "not a folder" in inproc_error("run", CORRIDOR, "--controller", "sumo", "--out", f / "sub")
    assert f.read_text() == "keep me"


# --------------------------------------------------- errors SUMO reveals (real subprocesses)
@pytest.mark.sumo
def test_empty_network_is_refused_not_a_segfault(corridor):
    """SUMO 1.28 segfaults on a well-formed net without lanes; the loader must catch it first."""
    (corridor / NET).write_text('<net version="1.20"><location netOffset="0,0"/></net>')
    r = cli_proc("run", corridor, "--controller", "sumo", "--until", "5", "--out", corridor / "o", timeout=120)
    assert "network has no lanes" in one_line_error("run", r.returncode, r.stderr)


@pytest.mark.sumo
def test_expected_bus_stop_missing_in_sim(corridor):
    _replace(corridor / "scenario.toml", 'bus_stops = ["BS2", "BS4", "BS6"]', 'bus_stops = ["BS2", "BS9"]')
    r = cli_proc("run", corridor, "--controller", "sumo", "--until", "30", "--out", corridor / "o", timeout=120)
    assert "no bus stop BS9" in one_line_error("run", r.returncode, r.stderr)
    assert not (corridor / "o").exists()


@pytest.mark.sumo
def test_expected_stop_not_planned_by_the_bus(corridor):
    _replace(corridor / ROU, '<stop busStop="BS4" duration="10"/>', "")
    r = cli_proc("run", corridor, "--controller", "sumo", "--until", "30", "--out", corridor / "o", timeout=120)
    assert "has no <stop> there" in one_line_error("run", r.returncode, r.stderr)


@pytest.mark.sumo
def test_late_bus_is_waited_for_and_never_departed_is_one_line(corridor):
    _replace(corridor / ROU, 'id="bus" type="bus" route="bus_route" depart="3"',
             'id="bus" type="bus" route="bus_route" depart="40"')
    r = cli_proc("run", corridor, "--controller", "sumo", "--until", "30", "--out", corridor / "a", timeout=120)
    assert "never departed" in one_line_error("run", r.returncode, r.stderr)
    assert not (corridor / "a").exists()
    r = cli_proc("run", corridor, "--controller", "sumo", "--until", "60", "--out", corridor / "b",
                 "--quiet", timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    s = json.loads((corridor / "b" / "summary.json").read_text())
    assert s["n_buses"] == 1 and 15.0 <= s["trip_time_s"] <= 21.0   # controlled from t = 40 s on


# ------------------------------------------------------------------ fuel / engine / data dir
@pytest.mark.parametrize("make, needle", [
    (lambda p: p.mkdir(), "cycle file not found"),
    (lambda p: p.symlink_to(p.parent / "nowhere.csv"), "cycle file not found"),
    (lambda p: p.write_text(""), "no header"),
    (lambda p: p.write_text("time_s,speed_mps\n0,0\n1,inf\n"), "non-finite"),
    (lambda p: p.write_text("time_s,speed_mps\n0,0\n10,80\n"), "km/h"),
    (lambda p: p.write_text("speed_mps\n0\n1\n"), "no column 'time_s'"),
])
def test_fuel_cycle_errors(tmp_path, make, needle, inproc_error):
    p = tmp_path / "cycle.csv"
    make(p)
    assert needle in inproc_error("fuel", p)


def test_data_dir_without_engine_map_uses_builtin_and_says_so(tmp_path):
    """Documented (README, Reference data): a data dir lacking engines/ means the built-in map."""
    (tmp_path / "cycles").mkdir()
    r = cli_proc("engine", "--json", env={"SUMO_EACC_DATA": str(tmp_path)}, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    assert json.loads(r.stdout)["reference_map"] == "built-in parametric"
    r = cli_proc("fuel", env={"SUMO_EACC_DATA": str(tmp_path)}, timeout=120)
    assert r.returncode == 0 and "built-in parametric" in r.stdout, r.stdout + r.stderr


def test_data_dir_errors_are_one_line(tmp_path):
    r = cli_proc("engine", env={"SUMO_EACC_DATA": str(tmp_path / "missing")}, timeout=120)
    assert "is not a directory" in one_line_error("engine", r.returncode, r.stderr)
    bad = tmp_path / "data"
    (bad / "engines").mkdir(parents=True)
    from sumo_eacc.bus.engine import ADVISOR_LIMITS, ADVISOR_LONG

    (bad / ADVISOR_LONG).write_text("speed_rad_s,torque_Nm,fuel_g_s\n1,2,x\n")
    (bad / ADVISOR_LIMITS).write_text("nonsense\n")
    r = cli_proc("fuel", env={"SUMO_EACC_DATA": str(bad)}, timeout=120)
    assert "engine map" in one_line_error("fuel", r.returncode, r.stderr)


# ------------------------------------------------------ the other command families (subprocess)
def test_sweep_bad_study_subprocess(tmp_path):
    link = tmp_path / "study.toml"
    link.symlink_to(tmp_path / "gone.toml")
    r = cli_proc("sweep", link, "--out", tmp_path / "out", timeout=120)
    assert "not found" in one_line_error("sweep", r.returncode, r.stderr)
    study = tmp_path / "s.toml"
    study.write_text("[study]\nuntil_s = 'x'\n[grid]\nscenario = 'paper_corridor'\n")
    r = cli_proc("sweep", study, "--out", tmp_path / "out", timeout=120)
    assert "until_s" in one_line_error("sweep", r.returncode, r.stderr)
    assert not (tmp_path / "out").exists()


def test_report_on_folders_that_are_not_a_sweep(tmp_path):
    run_dir = tmp_path / "run"          # a single run's folder: summary + trace, no results table
    run_dir.mkdir()
    (run_dir / "summary.json").write_text("{}")
    r = cli_proc("report", run_dir, timeout=120)
    one_line_error("report", r.returncode, r.stderr)
    f = tmp_path / "file.txt"
    f.write_text("x")
    r = cli_proc("report", f, timeout=120)
    assert "not a sweep folder" in one_line_error("report", r.returncode, r.stderr)
    assert sorted(p.name for p in run_dir.iterdir()) == ["summary.json"]


@pytest.mark.parametrize("argv, needle", [
    (["compare", "paper_corridor", "--controllers", "", "--out", "X"], "controller"),
    (["compare", "paper_corridor", "--controllers", "sumo", "--workers", "0", "--out", "X"], "--workers"),
    (["compare", "paper_corridor", "--controllers", "hmpc", "--horizon", "1", "--out", "X"], "--horizon"),
    (["compare", "paper_corridor", "--controllers", "sumo", "--out", "FILE"], "not a folder"),
    (["paper", "--out", "FILE"], "not a folder"),
    (["paper", "--out", "X", "--until", "nan"], "--until"),
    (["bench", "--steps", "0"], "--steps"),
    (["bench", "--horizons", "1,8"], "horizons"),
    (["bench", "--start", "1e9"], "--start"),
    (["bench", "--time-limit-ms", "-1"], "--time-limit-ms"),
    (["bench", "--formulations", "pid"], "unknown formulation"),
])
def test_compare_paper_bench_bad_args(argv, needle, tmp_path, inproc_error, no_sumo, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("x")
    assert needle in inproc_error(*argv)
    assert not (tmp_path / "X").exists()


def test_compare_and_paper_subprocess_no_traceback(tmp_path):
    r = cli_proc("compare", "nowhere_xyz", "--controllers", "sumo", "--out", tmp_path / "c", timeout=120)
    assert "scenario not found" in one_line_error("compare", r.returncode, r.stderr)
    r = cli_proc("paper", "--out", tmp_path / "p", "--workers", "many", timeout=120)
    assert "--workers" in one_line_error("paper", r.returncode, r.stderr)
    r = cli_proc("bench", "--horizons", "8,x", timeout=120)
    one_line_error("bench", r.returncode, r.stderr)
    assert not (tmp_path / "c").exists() and not (tmp_path / "p").exists()
