"""`sumo-eacc run` end to end, through the CLI in subprocesses."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.cosim.record import read_trace, summarize

CORRIDOR = NETWORKS_DIR / "paper_corridor"


def cli(*args, timeout=150):
    return subprocess.run([sys.executable, "-m", "sumo_eacc", "run", *map(str, args)],
                          capture_output=True, text=True, timeout=timeout)


def _one_line_error(r):
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("sumo-eacc run: error:")
    return lines[0]


@pytest.mark.parametrize("args, needle", [
    (["nowhere"], "scenario not found"),
    ([CORRIDOR, "--controller", "pid"], "unknown controller"),
    ([CORRIDOR, "--horizon", "0"], "--horizon"),
    ([CORRIDOR, "--horizon", "100"], "absurd"),
    ([CORRIDOR, "--horizon", "ten"], "integer"),
    ([CORRIDOR, "--prediction", "psychic"], "unknown prediction"),
    ([CORRIDOR, "--solver", "magic"], "unknown solver"),
    ([CORRIDOR, "--solver-time-limit-ms", "-5"], "time-limit"),
    ([CORRIDOR, "--until", "0"], "--until"),
    ([CORRIDOR, "--trace-format", "xlsx"], "trace format"),
    ([CORRIDOR, "--buses", "some"], "--buses"),
    ([CORRIDOR, "--controller", "sumo", "--horizon", "8"], "no meaning"),
    ([CORRIDOR, "--controller", "sumo", "--bus", "ghost"], "bus 'ghost'"),
])
def test_option_errors(args, needle):
    assert needle in _one_line_error(cli(*args))


def test_scenario_file_errors(tmp_path):
    d = tmp_path / "bad"
    shutil.copytree(CORRIDOR, d)
    (d / "scenario.toml").write_text("[scenario]\nsumocfg = 'paper_corridor.sumocfg'\ncolour = 'red'\n")
    assert "unknown key 'colour'" in _one_line_error(cli(d, "--controller", "sumo"))
    (d / "scenario.toml").write_text("[scenario\n")
    assert "malformed TOML" in _one_line_error(cli(d, "--controller", "sumo"))
    (d / "paper_corridor.sumocfg").write_text("<configuration>")
    assert "malformed sumocfg" in _one_line_error(cli(d / "paper_corridor.sumocfg", "--controller", "sumo"))


def test_expected_light_missing_in_sim(tmp_path):
    d = tmp_path / "corr"
    shutil.copytree(CORRIDOR, d)
    toml = d / "scenario.toml"
    toml.write_text(toml.read_text().replace('lights = ["TS1", "TS3", "TS5"]', 'lights = ["TS1", "TS9"]'))
    assert "no traffic light TS9" in _one_line_error(cli(d, "--controller", "sumo", "--until", "30"))


@pytest.mark.sumo
@pytest.mark.parametrize("peer", ["sumo", "glosa"])
def test_corridor_peer_run_and_resummarize(tmp_path, peer):
    out = tmp_path / peer
    r = cli(CORRIDOR, "--controller", peer, "--until", "600", "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0 and s["red_light_violations"] == 0
    assert "BS2" in s["served_stops"] and s["bus_stops_missed"] == 0
    assert s["fuel_g"] > 0 and s["fuel_hbefa_g"] > 0 and s["lead"]["distance_km"] > 0
    assert s["config"]["controller"]["name"] == peer and s["config"]["seed"] == 42
    assert s["versions"]["sumo"] and s["versions"]["libsumo"]
    # the trace alone re-summarizes to the same numbers
    again = summarize(read_trace(out / "trace.parquet"), s["config"], s["versions"])
    # the network totals of all vehicles come from SUMO's tripinfo, not from the trace
    assert "network" not in again and s["network"]["vehicles"] > 0
    assert again == {k: v for k, v in s.items() if k != "network"}
    if peer == "glosa":
        assert "--device.glosa.explicit" in s["config"]["sumo_command"]


@pytest.mark.sumo
def test_same_seed_same_numbers_and_csv(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    ra = cli(CORRIDOR, "--controller", "sumo", "--until", "200", "--out", a, "--seed", "7")
    rb = cli(CORRIDOR, "--controller", "sumo", "--until", "200", "--out", b, "--seed", "7",
             "--trace-format", "csv")
    assert ra.returncode == 0 and rb.returncode == 0, ra.stderr + rb.stderr
    assert "collisions" in ra.stdout          # the summary table
    sa = json.loads((a / "summary.json").read_text())
    sb = json.loads((b / "summary.json").read_text())
    strip = lambda s: {k: v for k, v in s.items() if k not in ("config", "versions")}  # noqa: E731
    assert strip(sa) == strip(sb)
    assert (b / "trace.csv").is_file() and not (b / "trace.parquet").exists()
    again = summarize(read_trace(b / "trace.csv"), sb["config"], sb["versions"])
    assert strip(again) == {k: v for k, v in strip(sb).items() if k != "network"}   # network: SUMO's tripinfo
