"""Parser fuzzing: any input gives a valid result or an InputError (one line), never another exception.

Parsers: the scenario.toml loader (+ the MPC settings its [controller] table feeds), the lead
speed profile loader, the sweep study loader, and the cycle CSV reader on raw bytes (the text
parser itself is fuzzed in tests/bus/test_bus_fuel.py).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_eacc.bus.fuel import read_cycle_csv
from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.errors import InputError
from sumo_eacc.mpc.settings import MPCSettings
from sumo_eacc.scenario import load_profile, load_scenario
from sumo_eacc.studies.sweep import load_study

FUZZ = settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))

_scalar = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12),
                    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=12),
                    st.sampled_from(["bus", "lead", "BS2", "TS1", "paper_corridor.sumocfg", "hmpc", "",
                                     "cycles/advisor_denver_16th_street_mall_bus.csv"]))
_value = st.one_of(_scalar, st.lists(_scalar, max_size=3), st.dictionaries(st.text(max_size=6), _scalar, max_size=2))


def _toml_value(v) -> str:
    if v is None:
        return '""'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if v != v else ("inf" if v == float("inf") else "-inf" if v == float("-inf") else repr(v))
    if isinstance(v, str):
        return '"' + v.encode("unicode_escape").decode("ascii").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f'"{k}" = {_toml_value(x)}' for k, x in v.items()) + "}"


_KEYS = {"scenario": ["name", "description", "sumocfg", "until_s", "x"],
         "bus": ["ids", "line"], "lead": ["id", "profile"], "expect": ["lights", "bus_stops"],
         "controller": ["horizon", "dt_s", "weights", "solver", "prediction", "d_min_m", "dwell_s",
                        "max_speed_mps", "formulation", "set_speed_mps", "solver_time_limit_ms"],
         "other": ["a"]}

_doc = st.dictionaries(st.sampled_from(sorted(_KEYS)), st.data(), max_size=5)


def _render(draw_data, sections) -> str:
    out = []
    for sec in sections:
        keys = draw_data.draw(st.lists(st.sampled_from(_KEYS[sec]), unique=True, max_size=4))
        if sec == "scenario" and draw_data.draw(st.booleans()):
            keys = ["sumocfg"] + [k for k in keys if k != "sumocfg"]
        lines = [f"[{sec}]"]
        for k in keys:
            v = ("paper_corridor.sumocfg" if (sec, k) == ("scenario", "sumocfg") and draw_data.draw(st.booleans())
                 else draw_data.draw(_value))
            lines.append(f"{k} = {_toml_value(v)}")
        out.append("\n".join(lines))
    return "\n".join(out) + "\n"


_corridor = None


def _corridor_copy() -> Path:
    global _corridor
    if _corridor is None:
        _corridor = Path(tempfile.mkdtemp(prefix="rel_fuzz_")) / "corr"
        shutil.copytree(NETWORKS_DIR / "paper_corridor", _corridor)
    return _corridor


@FUZZ
@given(data=st.data(), sections=st.lists(st.sampled_from(sorted(_KEYS)), unique=True, max_size=5),
       junk=st.one_of(st.just(""), st.text(max_size=20)))
def test_scenario_toml_fuzz(data, sections, junk):
    d = _corridor_copy()
    (d / "scenario.toml").write_text(_render(data, sections) + junk)
    try:
        sc = load_scenario(d)
        MPCSettings().replace(**sc.controller_overrides)   # what `run` does with the [controller] table
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    assert sc.bus_ids and 0 < sc.until_s <= 1e6


@FUZZ
@given(text=st.text(max_size=200))
def test_scenario_toml_raw_text_fuzz(text):
    d = _corridor_copy()
    (d / "scenario.toml").write_text(text)
    try:
        load_scenario(d)
    except InputError as exc:
        assert "\n" not in str(exc)


_cell = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-5, 100).map(str),
                  st.text(alphabet="0123456789.-e,#\" nNaIx", max_size=6))


@FUZZ
@given(header=st.sampled_from(["time_s,speed_mps", "speed_mps,time_s", "time_s", "a,b", "", "time_s,speed_mps,x"]),
       rows=st.lists(st.lists(_cell, max_size=4), max_size=10), junk=st.binary(max_size=10))
def test_lead_profile_fuzz(tmp_path_factory, header, rows, junk):
    p = tmp_path_factory.mktemp("prof") / "lead.csv"
    p.write_bytes((header + "\n" + "\n".join(",".join(r) for r in rows) + "\n").encode() + junk)
    try:
        t, v = load_profile(p)
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    assert len(t) >= 2 and np.all(np.diff(t) > 0) and np.all(np.isfinite(v)) and np.all(v >= 0)
    assert np.all(np.isfinite(t))


@FUZZ
@given(data=st.data(), study_keys=st.lists(st.sampled_from(["name", "description", "until_s", "timeout_s",
                                                           "reference", "bogus"]), unique=True, max_size=3),
       grid_keys=st.lists(st.sampled_from(["scenario", "controller", "horizon", "seed", "prediction", "solver",
                                           "until_s", "mass_kg", "dwell_s", "demand_scale", "offset_shift_s",
                                           "solver_time_limit_ms", "nope"]), unique=True, max_size=5),
       no_grid=st.booleans())
def test_study_loader_fuzz(tmp_path_factory, data, study_keys, grid_keys, no_grid):
    vals = st.one_of(_value, st.sampled_from(["paper_corridor", "hmpc", "sumo", "baseline", 8, 25, [8, 15],
                                              ["hmpc", "sumo"], "SCIP", "pmpc"]))
    text = "[study]\n" + "".join(f"{k} = {_toml_value(data.draw(vals))}\n" for k in study_keys)
    if not no_grid:
        text += "[grid]\n" + "".join(f"{k} = {_toml_value(data.draw(vals))}\n" for k in grid_keys)
    p = tmp_path_factory.mktemp("study") / "s.toml"
    p.write_text(text)
    try:
        study = load_study(p)
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    assert study.runs and len(study.runs) <= study.grid_points


@FUZZ
@given(blob=st.binary(max_size=120), prefix=st.sampled_from([b"", b"time_s,speed_mps\n0,0\n", b"\xef\xbb\xbf"]))
def test_cycle_csv_bytes_fuzz(tmp_path_factory, blob, prefix):
    p = tmp_path_factory.mktemp("cyc") / "c.csv"
    p.write_bytes(prefix + blob)
    try:
        c = read_cycle_csv(p)
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    assert c.time_s.size >= 2 and np.all(np.diff(c.time_s) > 0)
