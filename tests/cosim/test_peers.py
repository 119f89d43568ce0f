"""SUMO's own drivers as peers (issue 18 item 6): the one registry, the GLOSA device configured so
that it acts (its trace differs from plain SUMO's on a shipped network), ACC and IDM as a copy of
the bus vType with another carFollowModel."""

from __future__ import annotations

import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import pandas as pd
import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.cosim import peers
from sumo_eacc.errors import InputError


def cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "sumo_eacc", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout)


def test_one_registry_for_every_command():
    from sumo_eacc.commands import run
    from sumo_eacc.studies import compare, report, sweep

    assert peers.CONTROLLERS == ("hmpc", "baseline", "sumo", "glosa", "acc", "idm")
    assert run.CONTROLLERS is peers.CONTROLLERS and compare.CONTROLLERS is peers.CONTROLLERS
    assert sweep.CONTROLLERS is peers.CONTROLLERS and report.PEERS is peers.PEERS
    assert compare.parse_controllers("hmpc,acc,idm") == ["hmpc", "acc", "idm"]
    for name in peers.PEERS:
        p = peers.make_peer(name)
        assert p.passive and p.name == name
    with pytest.raises(InputError, match="unknown peer"):
        peers.make_peer("krauss")


def test_glosa_settings_on_the_command_line():
    args = peers.make_peer("glosa").sumo_args(["bus", "bus2"])
    assert args[:2] == ["--device.glosa.explicit", "bus,bus2"]
    opts = dict(zip(args[2::2], args[3::2]))
    assert opts == {"--device.glosa.range": "300", "--device.glosa.min-speed": "4",
                    "--device.glosa.max-speedfactor": "1.0"}
    from sumo_eacc.mpc.settings import MPCSettings

    s = MPCSettings()   # the same information and limits as the HMPC
    assert float(peers.GLOSA["device.glosa.range"]) == s.stop_lookahead_m >= s.sensor_range_m
    assert float(peers.GLOSA["device.glosa.min-speed"]) == s.green_wave_min_speed_mps


def test_car_follow_peer_copies_the_bus_vtype(tmp_path):
    rou = tmp_path / "r.rou.xml"
    rou.write_text('<routes><vType id="bus" vClass="bus" length="12" decel="3.5" sigma="0" tau="1.0">'
                   '<param key="k" value="v"/></vType><vType id="car" vClass="passenger"/>'
                   '<vTypeDistribution id="d"><vType id="minibus" vClass="bus" probability="0.3"/></vTypeDistribution>'
                   '</routes>')
    scen = SimpleNamespace(route_files=(rou,), additional_files=())
    root = ET.fromstring(peers.make_peer("idm").sumo_additional(scen))
    types = {vt.get("id"): vt for vt in root.iter("vType")}
    assert set(types) == {"bus@IDM", "minibus@IDM", "DEFAULT_BUSTYPE@IDM"}
    bus = types["bus@IDM"]
    assert bus.get("carFollowModel") == "IDM" and bus.get("length") == "12" and bus.get("tau") == "1.0"
    assert bus.find("param").get("key") == "k"
    assert "probability" not in types["minibus@IDM"].attrib


def test_peers_refuse_mpc_options():
    r = cli("run", NETWORKS_DIR / "paper_corridor", "--controller", "acc", "--horizon", "8")
    assert r.returncode == 2 and "no meaning for the 'acc' peer" in r.stderr


@pytest.mark.sumo
def test_glosa_acts_and_acc_idm_change_the_bus(tmp_path):
    """On city_grid GLOSA slows the first bus to reach the next light on green (t ~ 73 s with the
    settings above; SUMO's defaults, range 100 m, hardly act there: +0.04 % fuel over the whole run)."""
    traces, summaries = {}, {}
    for name in ("sumo", "glosa", "idm"):
        out = tmp_path / name
        r = cli("run", "city_grid", "--controller", name, "--until", "100", "--out", out, "--quiet")
        assert r.returncode == 0, r.stderr[-3000:]
        t = pd.read_parquet(out / "trace.parquet")
        traces[name] = t[t["role"] == "bus"]
        summaries[name] = json.loads((out / "summary.json").read_text())
    base = traces["sumo"]
    for name in ("glosa", "idm"):
        m = base.merge(traces[name], on=["time_s", "vehicle_id"], suffixes=("", "_p"))
        assert (m["speed_mps"] - m["speed_mps_p"]).abs().max() > 1.0, name
        assert summaries[name]["collisions"] == 0
    cmd = summaries["glosa"]["config"]["sumo_command"]
    assert cmd[cmd.index("--device.glosa.range") + 1] == "300"
    assert summaries["idm"]["config"]["controller"]["name"] == "idm"
    assert any(a.endswith("peer_vtypes.add.xml") for a in ",".join(summaries["idm"]["config"]["sumo_command"]).split(","))


def _profile(vt):
    import numpy as np

    v = np.array(vt.get("speedTable").split(), float)
    a = np.array(vt.get("maxAccelProfile").split(), float)
    return v, a


def test_every_peer_drives_the_bus_within_its_engine(tmp_path):
    """The vType copy of every peer limits SUMO's acceleration to what the engine can do: at any
    speed, the profile SUMO interpolates there stays at or below the full-load acceleration over
    the whole 0.2 s step it governs (SUMO applies it at the step's start speed, the accounting
    charges the step at its end speed), and at or below the vType's accel; a vType's own profile
    is kept."""
    import numpy as np

    from sumo_eacc.bus.model import load_bus_model

    rou = tmp_path / "r.rou.xml"
    rou.write_text('<routes><vType id="bus" vClass="bus" accel="1.0" length="12"/>'
                   '<vType id="own" vClass="bus" speedTable="0 20" maxAccelProfile="0.5 0.5"/></routes>')
    scen = SimpleNamespace(route_files=(rou,), additional_files=())
    model = load_bus_model()
    for name in ("sumo", "glosa", "acc", "idm"):
        peer = peers.make_peer(name)
        types = {vt.get("id"): vt for vt in ET.fromstring(peer.sumo_additional(scen)).iter("vType")}
        bus = types[peer.type_id("bus")]
        assert bus.get("length") == "12"
        assert (bus.get("carFollowModel") is None) == (name in ("sumo", "glosa"))
        knots, acc = _profile(bus)
        v = np.arange(0.0, 20.0, 0.01)
        a = np.interp(v, knots, acc)
        assert a.max() <= 1.0 + 1e-12
        end = v + a * 0.2
        assert np.all(a <= np.minimum(model.full_load_accel_mps2(v), model.full_load_accel_mps2(end)) + 1e-9), name
        assert a[v < 9.0].min() == 1.0            # the engine is stronger than accel="1.0" there
        assert _profile(types[peer.type_id("own")])[1].tolist() == [0.5, 0.5]
        dflt = types[peer.type_id("DEFAULT_BUSTYPE")]
        assert _profile(dflt)[1].max() == pytest.approx(peers.SUMO_BUS_DEFAULT_ACCEL_MPS2)


@pytest.mark.sumo
def test_sumo_peer_asks_no_more_than_the_engine_has_on_a_flat_road(tmp_path):
    """paper_corridor_spat, SUMO's driver: before its vType copy carried the engine's limit, 83 of
    its 350 accelerating steps asked more traction than the engine has (1.0 m/s² at 11-13.9 m/s)
    and were charged at the full-load limit. Now only uphill steps may (the profile is for a flat
    road; SUMO's Krauss model ignores grades)."""
    out = tmp_path / "peer"
    r = cli("run", "paper_corridor_spat", "--controller", "sumo", "--until", "150", "--network", "off",
            "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr[-2000:]
    t = pd.read_parquet(out / "trace.parquet")
    bus = t[t["role"] == "bus"]
    assert bus["speed_mps"].max() > 13.5 and bus["accel_mps2"].max() > 0.9   # it still drives briskly
    flat = bus[bus["grade_rad"].abs() < 1e-6]
    assert int(flat["beyond_engine"].sum()) == 0
    s = json.loads((out / "summary.json").read_text())
    assert s["beyond_engine_steps"] == int(bus["beyond_engine"].sum())
    assert s["buses"][0]["beyond_engine_steps"] == s["beyond_engine_steps"]
