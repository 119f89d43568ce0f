"""Scenario loading: every bad input is one InputError line (no SUMO needed)."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.errors import InputError
from sumo_eacc.scenario import load_scenario, parse_buses
from sumo_eacc.sumo_inputs import flow_instances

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


# ------------------------------------------------ SUMO's inputs as SUMO reads them (issue 21)
STRAIGHT = NETWORKS_DIR / "following_straight" / "following_straight.net.xml"
TYPES = """<routes>
    <vType id="bus" vClass="bus"/>
    <vTypeDistribution id="mixed">
        <vType id="mixcar" vClass="passenger" probability="0.5"/>
        <vType id="mixbus" vClass="bus" probability="0.5"/>
    </vTypeDistribution>
    <vTypeDistribution id="cars_only" vTypes="mixcar DEFAULT_VEHTYPE"/>
</routes>"""
DEMAND = """<routes>
    <include href="types/types.xml"/>
    <route id="r" edges="f0 f1 f2 f3">
        <stop lane="f2_0" endPos="50" duration="5"/>
    </route>
    <flow id="line_a" type="bus" route="r" begin="10" end="100" period="30" line="A"/>
    <flow id="line_b" type="bus" route="r" begin="0" vehsPerHour="60" end="600" line="B">
        <stop lane="f1_0" endPos="50" duration="5"/>
    </flow>
    <flow id="mix" type="mixed" route="r" begin="0" end="50" probability="0.2" line="M"/>
    <flow id="cars" type="cars_only" route="r" begin="0" number="4" end="40"/>
    <trip id="late_bus" type="bus" depart="0:05:00" from="f0" to="f3" line="A"/>
    <vehicle id="car" depart="1" route="r"/>
    <calibrator id="cal" lane="f0_0" pos="10">
        <flow begin="0" end="60" vehsPerHour="100" type="bus" route="r"/>
    </calibrator>
</routes>"""


def _sumo_style(tmp_path) -> Path:
    """A bare SUMO scenario the way published ones look: <sumoConfiguration> root, a gzipped net and
    route file (one without .gz), several files per option, relative paths, <include>."""
    d = tmp_path / "scen"
    (d / "data" / "types").mkdir(parents=True)
    (d / "data" / "net.net.xml.gz").write_bytes(gzip.compress(STRAIGHT.read_bytes()))
    (d / "data" / "types" / "types.xml").write_text(TYPES)
    (d / "data" / "demand.rou.xml.gz").write_bytes(gzip.compress(DEMAND.encode()))
    (d / "data" / "extra.xml").write_bytes(gzip.compress(b'<routes><vehicle id="x" depart="2" route="r"/></routes>'))
    (d / "s.sumocfg").write_text("""<?xml version="1.0" encoding="UTF-8"?>
<sumoConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <input>
        <net-file value="data/net.net.xml.gz"/>
        <route-files value="data/demand.rou.xml.gz, data/extra.xml"/>
    </input>
    <time><begin value="0"/><end value="0:02:00"/></time>
</sumoConfiguration>""")
    return d / "s.sumocfg"


def test_sumo_configuration_gzip_include_distributions(tmp_path):
    sc = load_scenario(_sumo_style(tmp_path))
    assert sc.net_file.name == "net.net.xml.gz" and [p.name for p in sc.route_files] == ["demand.rou.xml.gz", "extra.xml"]
    assert sc.until_s == 120.0                       # <end value="0:02:00">
    v = sc.vehicles
    assert set(v) == {"line_a", "line_b", "mix", "cars", "late_bus", "car", "x"}   # not the calibrator's flow
    assert v["mix"]["vclasses"] == ("bus", "passenger") and v["cars"]["vclasses"] == ("passenger",)
    assert v["line_a"]["vclasses"] == ("bus",) and v["late_bus"]["depart"] == 300.0
    # no --bus: the first bus to depart (line_b at 0 s, before line_a at 10 s and late_bus at 5 min)
    assert sc.bus_ids == ("line_b",)
    assert any("flow 'line_b'" in n and "first vehicle of vClass bus" in n for n in sc.notes)


def test_sumocfg_synonyms_any_root_and_value_v(tmp_path):
    cfg = _sumo_style(tmp_path)
    cfg.write_text('<c><net v="data/net.net.xml.gz"/><r value="data/demand.rou.xml.gz"/><e value="50"/></c>')
    sc = load_scenario(cfg)
    assert sc.until_s == 50.0 and len(sc.route_files) == 1 and "line_a" in sc.vehicles
    cfg.write_text("<routes/>")
    assert "not a SUMO configuration (root element <routes>, no net-file)" in _err(cfg)
    cfg.write_text("<configuration/>")
    assert "needs exactly one net-file, found 0" in _err(cfg)


def test_include_errors_are_one_line(tmp_path):
    cfg = _sumo_style(tmp_path)
    (cfg.parent / "data" / "types" / "types.xml").unlink()
    assert "included file not found" in _err(cfg)
    (cfg.parent / "data" / "types" / "types.xml").write_text('<routes><include href="types.xml"/></routes>')
    assert "<include> loop" in _err(cfg)
    (cfg.parent / "data" / "demand.rou.xml.gz").write_bytes(b"\x1f\x8b\x08\x00garbage")
    assert "cannot read route file" in _err(cfg)


def test_bus_flow_id_runtime_id_and_unknown_lists_some(tmp_path):
    cfg = _sumo_style(tmp_path)
    assert load_scenario(cfg, bus="line_a").bus_ids == ("line_a",)
    assert load_scenario(cfg, bus="line_a.0").bus_ids == ("line_a.0",)   # the run-time id, as before
    msg = _err(cfg, bus="line_c")
    assert msg.startswith("bus 'line_c' is not defined in the route files of s.sumocfg; buses there: ")
    assert "line_a (flow)" in msg and "late_bus" in msg and "car," not in msg


def test_buses_all_and_by_line(tmp_path):
    cfg = _sumo_style(tmp_path)
    sc = load_scenario(cfg, buses_all=True)
    assert sc.buses_all and sc.bus_lines == () and sc.bus_ids == ("late_bus",)   # static vehicles; flows at run time
    sc = load_scenario(cfg, bus_lines=("A", "M"))
    assert sc.buses_all and sc.bus_lines == ("A", "M")
    assert "--buses: no vehicle of vClass bus on line Z in s.sumocfg; bus lines there: A, B, M" in _err(
        cfg, bus_lines=("Z",))
    assert parse_buses("all") == (True, ()) and parse_buses("line:A, B") == (True, ("A", "B"))
    assert parse_buses("line:L1:0") == (True, ("L1:0",)) and parse_buses(None) == (False, ())
    for bad in ("every", "line:", "line: ,"):
        with pytest.raises(InputError):
            parse_buses(bad)


def test_run_time_selection(tmp_path):
    """Which departing vehicle answers which selection (the driver asks this with libsumo's vClass)."""
    cfg = _sumo_style(tmp_path)
    sc = load_scenario(cfg, bus="mix")
    assert sc.request_for("mix.0", "passenger", "M") is None     # a car drawn from the distribution
    assert sc.request_for("mix.1", "bus", "M") == "mix"
    assert sc.request_for("car", "passenger", "") is None
    sc = load_scenario(cfg, bus="cars")                           # a flow that is never a bus: its first instance
    assert sc.request_for("cars.0", "passenger", "") == "cars"
    sc = load_scenario(cfg, bus_lines=("A",))
    assert sc.request_for("line_a.3", "bus", "A") == "line_a.3"
    assert sc.request_for("line_b.0", "bus", "B") is None and sc.request_for("mix.1", "bus", "M") is None
    sc = load_scenario(cfg, buses_all=True)
    assert sc.request_for("mix.1", "bus", "M") == "mix.1" and sc.request_for("mix.0", "passenger", "M") is None


def test_ids_named_before_sumo_starts(tmp_path):
    """GLOSA equips by id: flows expand to the instances that can depart before --until."""
    cfg = _sumo_style(tmp_path)
    sc = load_scenario(cfg, bus_lines=("A",))
    assert set(sc.sumo_bus_ids(100.0)) == {"late_bus", "line_a.0", "line_a.1", "line_a.2", "line_a.3", "line_a.4"}
    assert load_scenario(cfg, bus="line_b").sumo_bus_ids(100.0) == ["line_b.0"]
    mix = load_scenario(cfg, bus="mix").sumo_bus_ids(100.0)      # only some instances are buses: all of them
    assert mix[0] == "mix.0" and len(mix) >= 50 / 0.2
    assert load_scenario(cfg, bus="x").sumo_bus_ids(100.0) == ["x"]


def test_flow_instance_bounds():
    assert flow_instances({"number": "7", "end": "10"}, 5.0, 0.2) == 7
    assert flow_instances({"begin": "0", "end": "100", "period": "30"}, 1e6, 0.2) >= 4   # 0, 30, 60, 90
    assert flow_instances({"begin": "0", "period": "30"}, 60.0, 0.2) >= 3
    assert flow_instances({"begin": "0", "end": "3600", "vehsPerHour": "120"}, 60.0, 0.2) >= 3
    assert flow_instances({"begin": "0", "end": "10", "probability": "0.5"}, 60.0, 0.2) >= 51
    assert flow_instances({"begin": "0", "end": "100", "period": "exp(0.1)"}, 1e6, 0.2) > 10
    assert flow_instances({"period": "soon"}, 60.0, 0.2) == 1


def test_no_bus_is_one_line(tmp_path):
    cfg = _sumo_style(tmp_path)
    (cfg.parent / "data" / "types" / "types.xml").write_text(TYPES.replace('vClass="bus"', 'vClass="taxi"'))
    msg = _err(cfg)
    assert msg.startswith("s.sumocfg: no bus to control (no vehicle, trip or flow of vClass bus")
    assert "--bus ID" in msg and "vehicles there:" in msg
    assert "no vehicle, trip or flow of vClass bus" in _err(cfg, buses_all=True)
    assert load_scenario(cfg, bus="car").bus_ids == ("car",)     # any vehicle can still be named


def test_shipped_sumo_configs_load_or_say_no_bus():
    """Every configuration in the installed eclipse-sumo package loads, or says in one line that it
    has no bus (or names the file SUMO would not find either). The full check through SUMO and the
    CLI: tools/shipped_configs.py (tests/cosim/test_sumo_inputs.py)."""
    import sumo

    home = Path(sumo.SUMO_HOME)
    cfgs = sorted(home.rglob("*.sumocfg")) + sorted(home.rglob("*.sumo.cfg"))
    assert len(cfgs) >= 15
    loaded = []
    for cfg in cfgs:
        try:
            loaded.append(load_scenario(cfg).bus_ids)
        except InputError as exc:
            msg = str(exc)
            assert "\n" not in msg
            assert "no bus to control" in msg or "route file not found" in msg, (cfg, msg)
    assert len(loaded) >= 3       # the DRT scenarios have buses


def test_plots_read_the_configuration_as_the_scenario_loader_does(corridor_copy):
    """The plots' ``sumocfg_files`` and ``load_scenario`` share ``sumo_inputs.cfg_options``: any
    root, synonyms, ``v=``, and a repeated option is the last one given (the old plot reader added
    the additional files of every repetition)."""
    from sumo_eacc.studies.plots.lights import sumocfg_files

    cfg = corridor_copy / "synonyms.sumocfg"
    cfg.write_text('<sumoConfiguration><n v="paper_corridor.net.xml"/><r value="paper_corridor.rou.xml"/>'
                   '<additional-files value="elsewhere.add.xml"/><a value="paper_corridor.add.xml"/>'
                   '</sumoConfiguration>')
    sc = load_scenario(cfg)
    assert sc.additional_files == ((corridor_copy / "paper_corridor.add.xml").resolve(),)
    assert sumocfg_files(cfg) == (sc.net_file, list(sc.additional_files))
