"""SUMO's own options and outputs (issue 18 item 3): --sumo-args / everything after --, --begin,
the settings sumo-eacc forces printed at start, the user's choice winning or refused with the
reason, and SUMO's native FCD / emission / tripinfo outputs of all vehicles in the run folder."""

from __future__ import annotations

import json
import subprocess
import sys
from types import SimpleNamespace

import pandas as pd
import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.cosim import sumo_command as sc
from sumo_eacc.cosim.peers import make_peer
from sumo_eacc.errors import InputError

CORRIDOR = NETWORKS_DIR / "paper_corridor"


def cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "sumo_eacc", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def _one_line(r) -> str:
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert lines[0].startswith("sumo-eacc run: error:"), lines[0]
    return lines[0]


SCEN = SimpleNamespace(sumocfg=CORRIDOR / "paper_corridor.sumocfg", additional_files=(CORRIDOR / "x.add.xml",),
                       route_files=(CORRIDOR / "paper_corridor.rou.xml",))


def test_parse_user_args_forms_and_errors():
    opts = sc.parse_user_args(["--collision.action", "teleport", "-W", "--fcd-output=f.xml",
                               "--no-step-log", "false", "--time-to-teleport", "-1"])
    assert [(o.name, o.value) for o in opts] == [("collision.action", "teleport"), ("no-warnings", None),
                                                 ("fcd-output", "f.xml"), ("no-step-log", "false"),
                                                 ("time-to-teleport", "-1")]
    with pytest.raises(InputError, match="no option '--colision.action'"):
        sc.parse_user_args(["--colision.action", "warn"])
    with pytest.raises(InputError, match="needs a value"):
        sc.parse_user_args(["--collision.action"])
    with pytest.raises(InputError, match="SUMO option expected"):
        sc.parse_user_args(["teleport"])


@pytest.mark.parametrize("args, needle", [
    (["--step-length", "0.1"], "0.2 s steps"),
    (["--seed", "3"], "--seed S"),
    (["-e", "100"], "--until"),
    (["--begin", "5"], "--begin"),
    (["--net-file", "x.net.xml"], "network"),
    (["--collision.action", "none"], "unseen"),
    (["--device.glosa.use-queue"], "segmentation fault"),
    (["--save-configuration", "x.cfg"], "exit without simulating"),
    (["--collision.action", "warn", "--collision.action", "remove"], "given twice"),
])
def test_refused_with_the_reason(args, needle):
    with pytest.raises(InputError, match=needle):
        sc.check_user_args(args)


def test_build_precedence_user_wins_peer_merged():
    cmd = sc.build(SCEN, until_s=100, seed=7, user_args=["--collision.action", "teleport",
                                                         "--device.glosa.explicit", "car1"],
                   peer=make_peer("glosa"), bus_ids=["bus"])
    a = cmd.argv
    assert a[a.index("--step-length") + 1] == "0.2" and a[a.index("--seed") + 1] == "7"
    assert a[a.index("--end") + 1] == "102"
    assert a.count("--collision.action") == 1 and a[a.index("--collision.action") + 1] == "teleport"
    assert a.count("--device.glosa.explicit") == 1 and a[a.index("--device.glosa.explicit") + 1] == "bus,car1"
    assert a[a.index("--device.glosa.range") + 1] == "300"
    assert cmd.settings["collision.action"] == ("teleport", "user")
    assert cmd.settings["device.glosa.range"] == ("300", "peer")
    line = sc.describe(cmd)
    assert "step length 0.2 s (fixed)" in line and "seed 7" in line and "--collision.action teleport" in line
    assert "yours (they win)" in line and "--device.glosa.range 300" in line
    # a user's range wins over the peer's
    cmd = sc.build(SCEN, until_s=100, seed=7, user_args=["--device.glosa.range", "500"], peer=make_peer("glosa"),
                   bus_ids=["bus"])
    assert cmd.argv.count("--device.glosa.range") == 1 and cmd.settings["device.glosa.range"] == ("500", "user")
    # -v / --gui show SUMO's warnings
    assert "--no-warnings" not in sc.build(SCEN, until_s=10, seed=1, show_warnings=True).argv
    assert "--no-warnings" in sc.build(SCEN, until_s=10, seed=1).argv


def test_peer_vtype_file_is_appended_to_the_additional_files():
    cmd = sc.build(SCEN, until_s=10, seed=1, peer=make_peer("acc"), bus_ids=["bus"])
    try:
        adds = cmd.argv[cmd.argv.index("--additional-files") + 1].split(",")
        assert adds[0] == str(CORRIDOR / "x.add.xml") and adds[1].endswith("peer_vtypes.add.xml")
        xml = open(adds[1]).read()
        assert 'id="bus@ACC"' in xml and 'carFollowModel="ACC"' in xml and 'emissionClass="HBEFA4/' in xml
    finally:
        cmd.cleanup()
    assert cmd.tmp_dir is None


def test_outputs_parse():
    assert sc.parse_outputs("fcd,tripinfo") == ("fcd", "tripinfo")
    assert sc.parse_outputs("all") == ("fcd", "emission", "tripinfo")
    with pytest.raises(InputError, match="unknown output 'lanes'"):
        sc.parse_outputs("fcd,lanes")
    with pytest.raises(InputError, match="needs an output folder"):
        sc.build(SCEN, until_s=10, seed=1, outputs=("fcd",))
    with pytest.raises(InputError, match="give one of them"):
        sc.build(SCEN, until_s=10, seed=1, outputs=("fcd",), out_dir="x", user_args=["--fcd-output", "a.xml"])


@pytest.mark.parametrize("args, needle", [
    (["--sumo-args", "--step-length 0.1"], "cannot be changed"),
    (["--sumo-args", "--colision.action warn"], "no option"),
    (["--sumo-args", "'unclosed"], "--sumo-args"),
    (["--sumo-output", "lanes"], "unknown output"),
    (["--sumo-output-format", "xlsx"], "--sumo-output-format"),
    (["--sumo-output-format", "xml"], "--sumo-output-format xml needs --sumo-output"),   # no silent no-op
    (["--begin", "50", "--until", "40"], "before --until"),
    (["--begin", "x"], "--begin must be a number"),
    (["--begin", "5", "--until", "40"], "bus bus departs at 3 s, before the begin"),
    (["--", "--seed", "3"], "--seed S"),
    (["--sumo-args", "--no-warnings"], "write --sumo-args=--OPTION"),
])
def test_cli_refusals_one_line(args, needle):
    assert needle in _one_line(cli("run", CORRIDOR, "--controller", "sumo", *args))


def test_options_after_dashdash_only_for_run():
    r = cli("fuel", "--", "--seed", "3")
    assert r.returncode == 2 and "only run" in r.stderr


@pytest.mark.sumo
def test_run_with_user_args_begin_and_sumo_outputs(tmp_path):
    out = tmp_path / "o"
    r = cli("run", CORRIDOR, "--controller", "sumo", "--begin", "2", "--until", "40", "--out", out,
            "--sumo-output", "all", "--", "--collision.action", "teleport")
    assert r.returncode == 0, r.stderr[-3000:]
    first = r.stdout.splitlines()[0]
    assert first.startswith("SUMO settings by sumo-eacc: step length 0.2 s (fixed), seed 42")
    assert "--collision.action teleport" in first and "begin 2 s" in first
    s = json.loads((out / "summary.json").read_text())
    assert s["config"]["sumo_settings"]["collision.action"] == {"value": "teleport", "set_by": "user"}
    assert s["config"]["begin_s"] == 2 and s["config"]["sumo_outputs"] == {
        "fcd": "fcd.parquet", "emission": "emission.parquet", "tripinfo": "tripinfo.parquet"}
    fcd = pd.read_parquet(out / "fcd.parquet")
    ids = set(fcd["vehicle_id"].dropna())       # (a step without vehicles is a row without an id)
    assert "bus" in ids and any(v.startswith("x") or v.startswith("oncoming") for v in ids)  # all vehicles
    assert "lead" not in ids       # it departs at t = 0, before --begin: SUMO does not insert it, and we say so
    assert "warning: --begin 2: the lead lead departs at 0 s and is not inserted" in r.stderr
    assert fcd["timestep_time"].min() >= 2.0
    assert len(pd.read_parquet(out / "emission.parquet")) > 0
    trips = pd.read_parquet(out / "tripinfo.parquet")
    assert "bus" in set(trips["tripinfo_id"])             # unfinished trips included
    assert not list(out.glob(".partial-*"))
    # a rerun into the folder replaces it: SUMO outputs it does not write again are gone
    r = cli("run", CORRIDOR, "--controller", "sumo", "--until", "20", "--out", out)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "holds an earlier run; this run replaces it" in r.stdout
    assert not (out / "fcd.parquet").exists() and not (out / "tripinfo.parquet").exists()
    assert json.loads((out / "summary.json").read_text())["config"]["until_s"] == 20
