"""`sumo-eacc plot` and `run --plot` (issue 18 item 1): every figure of a run, on the shipped
networks, on a netgenerate scenario made here, on a fleet and on a compare folder; the files exist
and every axis is labelled. Runs are short (--until) and in their own processes."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_eacc.studies.plots import KINDS, plot_folder

pytestmark = pytest.mark.sumo


def cli(*args, timeout=400):
    return subprocess.run([sys.executable, "-m", "sumo_eacc", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def _run(tmp: Path, name: str, *args) -> Path:
    out = tmp / name
    r = cli("run", *args, "--out", out, "--quiet")
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-3000:]
    return out


def _labelled(axes: list[dict]) -> None:
    """Every axis has a title and a y label; the figure an x label (panels sharing the time axis
    label it once, at the bottom)."""
    assert axes
    for ax in axes:
        assert ax["ylabel"] and ax["title"], ax
    assert axes[-1]["xlabel"] or all(ax["xlabel"] for ax in axes), axes


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Short runs on the shipped networks: the HMPC on the corridor (v_ref, engine off, a leader),
    the SUMO peer on following_straight, and the fleet of city_grid."""
    tmp = tmp_path_factory.mktemp("plot")
    return {
        "corridor": _run(tmp, "corridor", "paper_corridor", "--until", "40"),
        "straight": _run(tmp, "straight", "following_straight", "--controller", "sumo", "--until", "60"),
        "fleet": _run(tmp, "fleet", "city_grid", "--controller", "sumo", "--buses", "all", "--until", "80"),
        "tmp": tmp,
    }


def test_plot_a_run_every_kind(runs):
    figs = plot_folder(runs["corridor"])
    assert figs.out_dir == runs["corridor"] / "plots"
    names = {p.name for p in figs.files}
    assert names == set(KINDS.values())          # the bus follows the lead: the gap figure is there
    for p in figs.files:
        assert p.is_file() and p.stat().st_size > 10_000
    for rel, axes in figs.axes.items():
        _labelled(axes)
    assert len(figs.axes["engine_gear.png"]) == 2 and len(figs.axes["forces.png"]) == 2
    assert len(figs.axes["fuel.png"]) == 2
    assert any("space-time" in a["title"] for a in figs.axes["space_time.png"])


def test_plot_cli_out_and_following_straight(runs, tmp_path):
    out = tmp_path / "figs"
    r = cli("plot", runs["straight"], "--out", out)
    assert r.returncode == 0, r.stderr
    assert f"figures: {out}/" in r.stdout
    for name in ("speed.png", "space_time.png", "engine_gear.png", "forces.png", "fuel.png", "gap.png"):
        assert (out / name).is_file(), name


def test_fleet_one_folder_per_bus_and_an_overview(runs):
    s = json.loads((runs["fleet"] / "summary.json").read_text())
    ids = [b["vehicle_id"] for b in s["buses"]]
    assert len(ids) >= 2
    figs = plot_folder(runs["fleet"])
    for vid in ids:
        for name in ("speed.png", "space_time.png", "engine_gear.png", "forces.png", "fuel.png"):
            assert (figs.out_dir / vid / name).is_file(), (vid, name)
    assert (figs.out_dir / "fleet_overview.png").is_file() and (figs.out_dir / "fleet_space_time.png").is_file()
    _labelled(figs.axes["fleet_overview.png"])
    assert len(figs.axes["fleet_overview.png"]) == 4


def test_compare_folder_controllers_overlaid(runs, tmp_path):
    """A compare folder (compare.json + runs/<controller>/): each figure overlays the controllers."""
    cmp = tmp_path / "cmp"
    (cmp / "runs").mkdir(parents=True)
    shutil.copytree(runs["corridor"], cmp / "runs" / "hmpc", ignore=shutil.ignore_patterns("plots"))
    (cmp / "compare.json").write_text(json.dumps({"controllers": ["hmpc", "sumo"], "runs": {}}))
    figs = plot_folder(cmp)
    assert any("sumo: no finished run" in n for n in figs.notes)
    shutil.copytree(runs["corridor"], cmp / "runs" / "sumo", ignore=shutil.ignore_patterns("plots"))
    figs = plot_folder(cmp)
    assert {p.name for p in figs.files} >= {"speed.png", "space_time.png", "fuel.png"}
    assert "hmpc, sumo" in figs.axes["speed.png"][0]["title"]


def test_run_plot_on_a_netgenerate_scenario(tmp_path):
    """A user's own .sumocfg: netgenerate grid with lights, a bus with a stop, run --plot."""
    from sumolib import checkBinary

    net = tmp_path / "grid.net.xml"
    subprocess.run([checkBinary("netgenerate"), "--grid", "--grid.number", "3", "--grid.length", "150",
                    "--default-junction-type", "traffic_light", "--default.lanenumber", "1", "-o", str(net)],
                   check=True, capture_output=True, timeout=120)
    (tmp_path / "stops.add.xml").write_text(
        '<additional><busStop id="st" lane="A1B1_0" startPos="60" endPos="90"/></additional>')
    (tmp_path / "bus.rou.xml").write_text(
        '<routes><vType id="b" vClass="bus" length="12" decel="3.5" emergencyDecel="7" sigma="0"/>'
        '<vehicle id="b0" type="b" depart="0"><route edges="A0A1 A1B1 B1C1"/>'
        '<stop busStop="st" duration="5"/></vehicle></routes>')
    (tmp_path / "my.sumocfg").write_text(
        '<configuration><input><net-file value="grid.net.xml"/><route-files value="bus.rou.xml"/>'
        '<additional-files value="stops.add.xml"/></input></configuration>')
    out = tmp_path / "out"
    r = cli("run", tmp_path / "my.sumocfg", "--controller", "sumo", "--until", "60", "--plot", "--out", out)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-3000:]
    assert "figures:" in r.stdout
    for name in ("speed.png", "space_time.png", "engine_gear.png", "forces.png", "fuel.png"):
        assert (out / "plots" / name).is_file(), name
    assert not (out / "plots" / "gap.png").exists()     # alone on the road: no gap figure
    figs = plot_folder(out)
    assert any("no gap figure" in n for n in figs.notes)
    for axes in figs.axes.values():
        _labelled(axes)


def test_plot_bad_folders_one_line_exit_2(tmp_path):
    from sumo_eacc.cli import main

    def err(path) -> str:
        r = cli("plot", path)
        lines = r.stderr.strip().splitlines()
        assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
        assert lines[0].startswith("sumo-eacc plot: error:")
        return lines[0]

    assert "not a folder" in err(tmp_path / "nowhere")
    assert "neither a run folder" in err(tmp_path)
    (tmp_path / "study.json").write_text("{}")
    assert "sweep folder" in err(tmp_path)
    bad = tmp_path / "run"
    bad.mkdir()
    (bad / "summary.json").write_text("{}")
    assert "without trace" in err(bad)
    assert main(["plot", str(bad)]) == 2
