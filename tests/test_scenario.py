"""Scenario loading: every bad input is one InputError line (no SUMO needed)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.errors import InputError
from sumo_eacc.scenario import load_scenario

CORRIDOR = NETWORKS_DIR / "paper_corridor"


@pytest.fixture()
def corridor_copy(tmp_path) -> Path:
    dst = tmp_path / "corr"
    shutil.copytree(CORRIDOR, dst)
    return dst


def _err(path, **kw) -> str:
    with pytest.raises(InputError) as exc:
        load_scenario(path, **kw)
    msg = str(exc.value)
    assert "\n" not in msg
    return msg


def test_paper_corridor_loads():
    sc = load_scenario(CORRIDOR)
    assert sc.name == "paper_corridor"
    assert sc.bus_ids == ("bus",)
    assert sc.lead_id == "lead"
    assert sc.expect_lights == ("TS1", "TS3", "TS5")
    assert sc.net_file.is_file() and all(p.is_file() for p in sc.route_files)
    assert sc.controller_overrides == {"dwell_s": 10}
    # by network name, too
    assert load_scenario("paper_corridor").sumocfg == sc.sumocfg


def test_bare_sumocfg_takes_first_bus_and_says_so():
    sc = load_scenario(CORRIDOR / "paper_corridor.sumocfg")
    assert sc.bus_ids == ("bus",)
    assert any("first vehicle of vClass bus" in n for n in sc.notes)
    assert load_scenario(CORRIDOR / "paper_corridor.sumocfg", bus="bus").bus_ids == ("bus",)


def test_missing(tmp_path):
    assert "not found" in _err(tmp_path / "nope")
    (tmp_path / "empty").mkdir()
    assert "no scenario.toml" in _err(tmp_path / "empty")


def test_malformed_toml(corridor_copy):
    (corridor_copy / "scenario.toml").write_text("[scenario\nname = 1\n")
    assert "malformed TOML" in _err(corridor_copy)


def test_unknown_key_and_section(corridor_copy):
    toml = corridor_copy / "scenario.toml"
    text = toml.read_text()
    toml.write_text(text.replace("until_s = 3000", "until_s = 3000\nuntill = 4"))
    assert "unknown key 'untill'" in _err(corridor_copy)
    toml.write_text(text + "\n[extra]\nx = 1\n")
    assert "unknown section [extra]" in _err(corridor_copy)
    toml.write_text(text.replace("until_s = 3000", 'until_s = "soon"'))
    assert "until_s must be a number" in _err(corridor_copy)


def test_missing_sumocfg_and_files(corridor_copy):
    cfg = corridor_copy / "paper_corridor.sumocfg"
    text = cfg.read_text()
    cfg.write_text(text.replace("paper_corridor.rou.xml", "missing.rou.xml"))
    assert "route file not found" in _err(corridor_copy)
    cfg.write_text(text.replace("paper_corridor.net.xml", "missing.net.xml"))
    assert "net-file not found" in _err(corridor_copy)
    cfg.write_text("<configuration><input>")
    assert "malformed sumocfg XML" in _err(corridor_copy)
    cfg.unlink()
    assert "sumocfg not found" in _err(corridor_copy)


def test_malformed_route_file(corridor_copy):
    (corridor_copy / "paper_corridor.rou.xml").write_text("<routes><vehicle id='bus'>")
    assert "malformed route file XML" in _err(corridor_copy)


def test_unknown_bus_and_conflicts(corridor_copy):
    assert "bus 'nobus' is not defined" in _err(corridor_copy, bus="nobus")
    assert "not both" in _err(corridor_copy, bus="bus", buses_all=True)
    toml = corridor_copy / "scenario.toml"
    toml.write_text(toml.read_text().replace('ids = ["bus"]', 'ids = ["ghost"]'))
    assert "bus 'ghost' is not defined" in _err(corridor_copy)


def test_lead_profile_missing(corridor_copy, tmp_path, monkeypatch):
    data = tmp_path / "data"
    data.mkdir()
    monkeypatch.setenv("SUMO_EACC_DATA", str(data))
    assert "lead profile not found" in _err(corridor_copy)


def test_buses_all_fleet():
    sc = load_scenario(NETWORKS_DIR / "city_grid", buses_all=True)
    assert sc.buses_all and set(sc.bus_ids) >= {"bus0", "bus1", "bus2"}
