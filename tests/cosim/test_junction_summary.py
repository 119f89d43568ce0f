"""The junction columns and summary keys the recorder adds for cosim.junction (no SUMO)."""

from __future__ import annotations

import pandas as pd
import pytest

from sumo_eacc.cosim import record
from sumo_eacc.cosim.monitors import empty_events
from sumo_eacc.cosim.observe import Sensed

CONFIG = {"step_length_s": 0.2, "fuel_density_g_per_L": 832.0, "solver": None}


def _rows(vid: str, standing_inside: int, moving_inside: int, standing_outside: int,
          held_inside: int = 0, foe_inside: int = 0, queued_inside: int = 0) -> list[dict]:
    spec = ([(":J_0_0", 0.0, "")] * standing_inside + [(":J_0_0", 5.0, "")] * moving_inside
            + [("e", 0.0, "")] * standing_outside + [(":J_0_0", 0.0, "held")] * held_inside
            + [(":J_0_0", 0.0, "foe")] * foe_inside + [(":J_0_0", 0.0, "queue")] * queued_inside)
    rows = []
    for k, (edge, v, why) in enumerate(spec):
        row = {c: float("nan") for c in record.TRACE_COLUMNS}
        row.update(empty_events())
        row.update(time_s=0.2 * (k + 1), vehicle_id=vid, role="bus", edge=edge, distance_m=float(k), speed_mps=v,
                   accel_mps2=0.0, engine_on=True, gear=1, fuel_g_s=1.0, fuel_hbefa_g_s=1.0, mode="x", leader_id="",
                   next_tls="", next_tls_state="", stop_id="", supervisor="", solver_status="optimal",
                   fallback_level=0, solve_ms=1.0, safe_gap_m=5.0, junction_reason="")
        if why == "held":       # SUMO's junction model held the bus against the command
            row.update(cmd_speed_mps=1.0, ev_sumo_override=1)
        elif why == "foe":      # the junction guard halts it for a foe in the conflict area
            row.update(junction_stop_m=0.3, junction_reason="foe")
        elif why == "queue":    # a standing vehicle 4 m ahead
            row.update(leader_id="car", leader_gap_m=4.0, leader_speed_mps=0.0)
        rows.append(row)
    return rows


def test_junction_standing_per_bus_and_fleet():
    df = record.normalize_trace(pd.DataFrame(_rows("a", 10, 4, 7) + _rows("b", 3, 0, 0),
                                             columns=list(record.TRACE_COLUMNS)))
    s = record.summarize(df, CONFIG, {"test": "1"})
    by = {b["vehicle_id"]: b for b in s["buses"]}
    assert by["a"]["junction_standing_s"] == pytest.approx(10 * 0.2)   # moving inside / standing outside: no
    assert by["b"]["junction_standing_s"] == pytest.approx(3 * 0.2)
    assert s["junction_standing_s"] == pytest.approx(13 * 0.2)
    assert s["junction_standing_unforced_s"] == pytest.approx(13 * 0.2) and s["junction_yield_s"] == 0.0


def test_junction_standing_forced_by_a_foe_is_yield():
    """Standing inside a junction because SUMO's junction model holds the bus, because a foe
    holds the conflict area ahead, or in the queue behind a standing vehicle is forced (SUMO's own
    driver stands there too): ``junction_yield_s``; the rest is ``junction_standing_unforced_s``."""
    df = record.normalize_trace(pd.DataFrame(_rows("a", 2, 3, 4, held_inside=5, foe_inside=6, queued_inside=7),
                                             columns=list(record.TRACE_COLUMNS)))
    s = record.summarize(df, CONFIG, {"test": "1"})
    assert s["junction_standing_s"] == pytest.approx(20 * 0.2)
    assert s["junction_yield_s"] == pytest.approx(18 * 0.2)
    assert s["junction_standing_unforced_s"] == pytest.approx(2 * 0.2)


def test_trace_row_junction_columns():
    st = Sensed(vehicle_id="bus", time_s=1.0, edge="e", lane="e_0", lane_pos_m=3.0, route_index=0, route_pos_m=3.0,
                distance_m=3.0, speed_mps=4.0, accel_mps2=0.0, grade_rad=0.0, speed_limit_mps=13.9, stop_state=0)
    row = record.trace_row(st, "bus", True, None, "x", 4.0, "", 8.0)
    assert set(record.TRACE_COLUMNS) - set(empty_events()) == set(row)
    assert row["junction_reason"] == "" and row["junction_stop_m"] != row["junction_stop_m"]   # NaN: nothing
    st.junction_stop_m, st.junction_reason = 6.5, "foe"
    row = record.trace_row(st, "bus", True, None, "x", 4.0, "junction", 8.0)
    assert (row["junction_stop_m"], row["junction_reason"]) == (6.5, "foe")
