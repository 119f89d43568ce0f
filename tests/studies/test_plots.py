"""Plotting functions on synthetic traces: exact fixed-time phases, positions, files, labels."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from sumo_eacc.cosim.record import TRACE_COLUMNS, normalize_trace
from sumo_eacc.studies import plots

NET = """<net>
  <edge id="e0" from="A" to="J"><lane id="e0_0" index="0" length="300"/></edge>
  <edge id="e1" from="J" to="B"><lane id="e1_0" index="0" length="300"/></edge>
  <edge id="x0" from="C" to="J"><lane id="x0_0" index="0" length="100"/></edge>
  <tlLogic id="TL1" type="static" programID="0" offset="10">
    <phase duration="20" state="Gr"/>
    <phase duration="3" state="yr"/>
    <phase duration="17" state="rG"/>
  </tlLogic>
  <connection from="x0" to="e1" fromLane="0" toLane="0" tl="TL1" linkIndex="1"/>
  <connection from="e0" to="e1" fromLane="0" toLane="0" tl="TL1" linkIndex="0"/>
</net>
"""
ADD = """<additional>
  <busStop id="S1" lane="e1_0" startPos="100" endPos="125"/>
  <busStop id="ELSEWHERE" lane="zz_0" startPos="1" endPos="20"/>
</additional>
"""
DT = 0.2
DEPART_POS = 12.0
LIGHT_AT = 300.0  # stop line at the end of e0


def _state_at(t: float) -> str:
    """Link 0 of TL1 during [t, t+dt): program position (t − offset) mod 40."""
    x = (t - 10.0) % 40.0
    return "G" if x < 20 else ("y" if x < 23 else "r")


def synthetic_trace(speed: float = 8.0, t_end: float = 120.0, role: str = "bus", vid: str = "bus",
                    depart_pos: float = DEPART_POS, seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    t = np.round(np.arange(1, int(round(t_end / DT)) + 1) * DT, 6)
    v = np.clip(speed + np.sin(t / 7.0) * 2 + rng.normal(0, 0.05, len(t)), 0, None)
    d = np.concatenate([[0.0], np.cumsum(v[1:] * DT)])
    pos = d + depart_pos
    rows = []
    for i, ti in enumerate(t):
        on_e0 = pos[i] < LIGHT_AT
        edge = "e0" if on_e0 else "e1"
        lane_pos = pos[i] if on_e0 else pos[i] - LIGHT_AT
        rows.append({
            "time_s": ti, "vehicle_id": vid, "role": role, "edge": edge, "lane_pos_m": lane_pos,
            "distance_m": d[i], "speed_mps": v[i], "accel_mps2": (v[i] - v[i - 1]) / DT if i else 0.0,
            "grade_rad": 0.0, "speed_limit_mps": 13.89, "traction_N": 2000.0 + 100 * np.sin(ti),
            "brake_N": 0.0, "engine_on": bool(int(ti) % 30 > 5), "gear": 2, "fuel_g_s": 1.0 + 0.5 * np.sin(ti / 5),
            "fuel_hbefa_g_s": 1.2, "leader_id": "lead" if role == "bus" else "",
            "leader_gap_m": 20.0 + 5 * np.sin(ti / 9) if role == "bus" else np.nan,
            "leader_speed_mps": v[i], "v_ref_mps": np.nan, "mode": "follow",
            "next_tls": "TL1" if on_e0 else "", "next_tls_state": _state_at(round(ti - DT, 6)) if on_e0 else "",
            "next_tls_distance_m": LIGHT_AT - pos[i] if on_e0 else np.nan,
            "stop_id": "S1", "dwell_remaining_s": 0.0, "cmd_speed_mps": v[i], "applied_speed_mps": v[i],
            "supervisor": "", "solve_ms": 20.0, "solver_status": "optimal", "fallback_level": 0,
            "safe_gap_m": 4.0 + v[i],
        })
    df = pd.DataFrame.from_records(rows)
    for c in TRACE_COLUMNS:
        if c not in df:
            df[c] = 0
    return normalize_trace(df[list(TRACE_COLUMNS)])


@pytest.fixture()
def files(tmp_path):
    net = tmp_path / "t.net.xml"
    net.write_text(NET)
    add = tmp_path / "t.add.xml"
    add.write_text(ADD)
    return net, add


def test_program_intervals_offset_is_the_start_of_phase_0():
    prog = {"type": "static", "offset": 10.0, "phases": [(20.0, "Gr"), (3.0, "yr"), (17.0, "rG")]}
    iv = plots.program_intervals(prog, 0, 0.0, 80.0)
    assert iv[0] == (0.0, 10.0, "R")
    assert iv[1] == (10.0, 30.0, "G")
    assert iv[2] == (30.0, 33.0, "Y")
    assert iv[3] == (33.0, 50.0, "R")   # merged with nothing: next is green at 50
    assert iv[4][0] == 50.0 and iv[4][2] == "G"
    other = plots.program_intervals(prog, 1, 0.0, 80.0)
    assert other[1] == (10.0, 33.0, "R")
    # contiguous cover of the window
    assert all(abs(a[1] - b[0]) < 1e-9 for a, b in zip(iv, iv[1:]))


def test_route_position_light_position_link_and_agreement(files):
    net, add = files
    bus = plots.vehicle_trace(synthetic_trace())
    assert bus["route_pos_m"].iloc[0] == pytest.approx(DEPART_POS)
    (ls,) = plots.light_schedules(bus, net, [add])
    assert ls.tls_id == "TL1" and ls.source == "program" and ls.link_index == 0
    assert ls.position_m == pytest.approx(LIGHT_AT, abs=1e-6)
    assert ls.agreement == pytest.approx(1.0)
    (st,) = plots.bus_stop_marks(bus, [add])
    assert st.stop_id == "S1"
    assert (st.start_m, st.end_m) == (pytest.approx(LIGHT_AT + 100), pytest.approx(LIGHT_AT + 125))


def test_non_static_program_falls_back_to_observed_states(files, tmp_path):
    net, add = files
    net.write_text(NET.replace('type="static"', 'type="actuated"'))
    bus = plots.vehicle_trace(synthetic_trace())
    (ls,) = plots.light_schedules(bus, net, [add])
    assert ls.source == "trace"
    assert {c for _, _, c in ls.intervals} <= {"G", "Y", "R"}
    assert ls.intervals[-1][1] <= float(bus["time_s"].max()) + 1e-9


def test_rms_jerk_of_a_known_signal():
    t = np.arange(0, 100, 0.2)
    df = pd.DataFrame({"time_s": t, "accel_mps2": 0.5 * t})   # jerk 0.5 everywhere
    assert plots.rms_jerk(df) == pytest.approx(0.5)
    assert plots.rms_jerk(df.iloc[:2]) is None


def _check(res, n_axes):
    assert res.path.is_file() and res.path.stat().st_size > 10_000
    assert res.path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert len(res.axes) >= n_axes
    for ax in res.axes:
        assert ax["xlabel"] or ax["ylabel"], ax
        assert ax["ylabel"], ax
        assert ax["title"], ax


def test_space_time_fuel_speed_following_plots(files, tmp_path):
    net, add = files
    bus = plots.vehicle_trace(synthetic_trace())
    base = plots.vehicle_trace(synthetic_trace(speed=6.0, seed=1, vid="bus2"))
    lead = plots.vehicle_trace(synthetic_trace(speed=9.0, role="lead", vid="lead", depart_pos=30.0, seed=2))
    lights = plots.light_schedules(bus, net, [add])
    stops = plots.bus_stop_marks(bus, [add])
    series = {"HMPC-EACC": bus, "baseline": base, "lead": lead}
    r = plots.plot_space_time(series, lights, stops, tmp_path / "st.png", zoom=["TL1", "NOPE"])
    _check(r, 2)
    assert any("zoom at TL1" in a["title"] for a in r.axes)
    assert all(a["xlabel"] == "time [s]" for a in r.axes)
    _check(plots.plot_fuel_rate({"HMPC-EACC": bus, "baseline": base}, tmp_path / "f.png"), 2)
    _check(plots.plot_speed(series, tmp_path / "v.png"), 1)
    r = plots.plot_following({"FTMPC": bus, "PMPC": base}, lead, tmp_path / "fol.png")
    _check(r, 4)
    labels = " ".join(a["ylabel"] for a in r.axes)
    for word in ("speed", "gap", "traction", "engine"):
        assert word in labels
    # no temp files left behind
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_engine_map_plot(tmp_path):
    r = plots.plot_engine_map(tmp_path / "eng.png")
    assert r.path.is_file() and r.path.stat().st_size > 10_000
    assert len(r.axes) == 2
