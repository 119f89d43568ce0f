"""The trip time in parts (cosim.trip_time): synthetic traces with known parts, the summary keys
and the comparison against a peer (studies.network.trip_time_against). The closed-loop runs of
tests/cosim/test_closed_loop_liveness.py check the parts of real SUMO runs."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from sumo_eacc.cosim import record, trip_time
from sumo_eacc.studies.compare import trip_time_markdown
from sumo_eacc.studies.network import trip_time_against

from test_cosim_liveness import CONFIG, DT, _bus


def _segments(*parts: tuple[int, dict]) -> pd.DataFrame:
    """One bus's trace made of segments (rows, column overrides), in time order."""
    frames = [_bus(n, **cols) for n, cols in parts]
    df = pd.concat(frames, ignore_index=True)
    df["time_s"] = DT * (np.arange(len(df)) + 1)
    return df


MOVING = {"speed_mps": 8.0}
RED = {"next_tls": "TS1", "next_tls_state": "r", "next_tls_distance_m": 0.3}
DWELL = {"dwell_remaining_s": 5.0, "stop_id": "BS2", "stop_distance_m": -3.0}
QUEUE = {"leader_id": "car7", "leader_gap_m": 10.5, "leader_speed_mps": 0.0}
GREEN_NOTHING = {"next_tls": "TS3", "next_tls_state": "G", "next_tls_distance_m": 0.3}


def test_every_row_falls_in_one_part_and_the_parts_sum_to_the_trip_time():
    df = _segments((5, {}),                        # departure: 1 s standing, within the reaction allowance
                   (100, MOVING),                  # 20 s moving
                   (50, RED),                      # 10 s at a red line
                   (30, {**RED, **QUEUE}),         # 6 s in the queue before a red: the red counts
                   (50, DWELL),                    # 10 s dwelling
                   (25, QUEUE),                    # 5 s behind a standing leader, no light
                   (40, GREEN_NOTHING),            # 8 s at a green with nothing ahead: 2 s start-up + 6 s stalled
                   (10, {"edge": ":C1_5"}),        # 2 s standing inside a junction
                   (20, MOVING))
    out = trip_time.trip_time_budget(df, DT, CONFIG)
    b = out["trip_time_budget_s"]
    assert b == pytest.approx({"moving": 24.0, "bus_stop": 10.0, "red_light": 16.0, "junction": 2.0,
                               "queue": 5.0, "stalled": 6.0, "start_up": 3.0})
    assert sum(b.values()) == pytest.approx(len(df) * DT)
    assert out["red_light_s_by_light"] == pytest.approx({"TS1": 16.0})
    assert set(b) == set(trip_time.PARTS)


def test_red_time_is_kept_per_light():
    df = _segments((20, RED), (10, MOVING), (15, {**RED, "next_tls": "TS5"}), (5, MOVING))
    out = trip_time.trip_time_budget(df, DT)
    assert out["red_light_s_by_light"] == pytest.approx({"TS1": 4.0, "TS5": 3.0})
    assert out["trip_time_budget_s"]["red_light"] == pytest.approx(7.0)


def test_summary_has_the_parts_per_bus_and_summed_over_the_fleet():
    a = _segments((50, MOVING), (20, RED))
    b = _segments((30, MOVING), (10, DWELL))
    b["vehicle_id"] = "bus1"
    s = record.summarize(pd.concat([a, b], ignore_index=True), CONFIG, versions={})
    by = {x["vehicle_id"]: x for x in s["buses"]}
    for x in by.values():
        assert sum(x["trip_time_budget_s"].values()) == pytest.approx(x["trip_time_s"])
    assert by["bus0"]["red_light_s_by_light"] == pytest.approx({"TS1": 4.0})
    assert s["trip_time_budget_s"]["moving"] == pytest.approx(16.0)
    assert s["trip_time_budget_s"]["red_light"] == pytest.approx(4.0)
    assert s["trip_time_budget_s"]["bus_stop"] == pytest.approx(2.0)
    json.dumps(s, allow_nan=False)


def _summary(vid, trip, parts, red=None, completed=True):
    full = {p: 0.0 for p in trip_time.PARTS}
    full.update(parts)
    return {"vehicle_id": vid, "trip_time_s": trip, "route_completed": completed,
            "trip_time_budget_s": full, "red_light_s_by_light": red or {}}


def test_against_a_peer_splits_the_difference_and_names_the_reds_the_peer_passed():
    peer = {"buses": [_summary("bus0", 260.0, {"moving": 170.0, "bus_stop": 50.0, "red_light": 40.0}, {"C2": 14.0}),
                      _summary("bus1", 250.0, {"moving": 180.0, "bus_stop": 50.0, "red_light": 20.0}, {"D3": 20.0}),
                      _summary("bus2", 250.0, {"moving": 200.0, "bus_stop": 50.0})]}
    mine = {"buses": [_summary("bus0", 330.0, {"moving": 200.0, "bus_stop": 52.0, "red_light": 78.0},
                               {"C1": 26.0, "C2": 52.0}),
                      _summary("bus1", 240.0, {"moving": 190.0, "bus_stop": 50.0}),
                      _summary("bus2", 100.0, {"moving": 100.0}, completed=False)]}
    t = {b["vehicle_id"]: b for b in trip_time_against(peer, mine)["buses"]}
    b0 = t["bus0"]
    assert b0["delta_s"] == pytest.approx(70.0) and b0["delta_pct"] == pytest.approx(100 * 70 / 260)
    assert sum(b0["parts_delta_s"].values()) == pytest.approx(b0["delta_s"])
    assert b0["parts_delta_s"]["moving"] == pytest.approx(30.0)
    assert b0["parts_delta_s"]["red_light"] == pytest.approx(38.0)
    assert b0["red_passed_by_peer"] == {"C1": 26.0}          # C2: the peer stood there too
    assert b0["red_passed_by_me"] == {}
    assert t["bus1"]["red_passed_by_me"] == {"D3": 20.0}       # the peer stood there, this bus did not
    assert t["bus1"]["parts_delta_s"]["red_light"] == pytest.approx(-20.0)
    assert t["bus1"]["delta_s"] == pytest.approx(-10.0) and t["bus1"]["red_passed_by_peer"] == {}
    # an incomplete route is listed, never compared
    assert t["bus2"]["complete"] is False and t["bus2"]["delta_s"] is None
    md = "\n".join(trip_time_markdown([{"controller": "hmpc", "trip_time_vs_peer": trip_time_against(peer, mine)},
                                       {"controller": "sumo", "trip_time_vs_peer": trip_time_against(peer, peer)}]))
    assert "| hmpc | bus0 | 330.0 | 260.0 | +70.0 s (+26.9 %) | +30.0 | +2.0 | +38.0 |" in md
    assert "C1 26.0 s" in md and "n/a (route not completed)" in md
    assert "| none | D3 20.0 s |" in md
    assert "| sumo |" not in md   # the peer against itself is not a row
