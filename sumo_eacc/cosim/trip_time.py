"""Where a bus's trip time goes, from the trace alone: moving, and standing by reason.

``trip_time_budget(df, dt, config)`` (ONE bus's rows, time order) -> ``{"trip_time_budget_s":
{...}, "red_light_s_by_light": {...}}``. Every row of the trip falls in exactly one part, so the
parts sum to ``trip_time_s`` (rows · step length):

==============  ==================================================================================
part            rows
==============  ==================================================================================
``moving``      ``speed_mps`` >= ``liveness.HALT_MPS`` (0.1 m/s)
``bus_stop``    standing, dwelling at a stop or at its serving point (``liveness`` reasons
                ``dwell`` / ``stop``)
``red_light``   standing, the next light is not green and at most ``liveness.LIGHT_ZONE_M`` ahead
                (reason ``light``; also in the queue before it)
``junction``    standing, yielding at a green without priority, inside a junction, held by SUMO's
                junction model or at a junction stop (reasons ``yield`` / ``sumo`` / ``junction``)
``queue``       standing behind a leader within the desired gap (reason ``leader``)
``stalled``     standing with nothing to wait for beyond the reaction allowance (``stalled_s``)
``start_up``    the rest: standing with nothing to wait for within the 2 s reaction allowance
                (the departure, a light just turned green, a leader just pulled away)
==============  ==================================================================================

The first part that applies wins, in the order above. ``red_light_s_by_light`` is the
``red_light`` time per light id (the light the bus stood for).

``studies.network.trip_time_against(peer, other)`` compares two runs bus by bus with these
parts: how much of a trip-time difference is slower driving and how much is waiting at a red
the other run's same bus passed in green.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import liveness

PARTS = ("moving", "bus_stop", "red_light", "junction", "queue", "stalled", "start_up")
#: the parts as tables and the console name them
PART_LABELS = {"moving": "moving", "bus_stop": "at stops", "red_light": "at red lights", "junction": "junction",
               "queue": "queue", "stalled": "stalled", "start_up": "start-up"}
_round = liveness._f   # the summary's 9 significant digits


def trip_time_budget(df: pd.DataFrame, dt: float, config: dict | None = None) -> dict:
    """The trip-time parts of ONE bus (module doc)."""
    n = len(df)
    if n == 0:
        return {"trip_time_budget_s": {p: 0.0 for p in PARTS}, "red_light_s_by_light": {}}
    if not df["time_s"].is_monotonic_increasing:
        df = df.sort_values("time_s", kind="stable")
    d_max, h_c = liveness.gap_settings(config)
    speed = np.asarray(df["speed_mps"], dtype=float) if "speed_mps" in df else np.full(n, np.nan)
    standing = np.isfinite(speed) & (speed < liveness.HALT_MPS)
    why = liveness.standing_reasons(df, d_max, h_c)
    stalled = liveness.stalled_mask(df, dt, d_max, h_c, why)
    masks = {
        "bus_stop": why["dwell"] | why["stop"],
        "red_light": why["light"],
        "junction": why["yield"] | why["sumo"] | why["junction"],
        "queue": why["leader"],
        "stalled": stalled,
    }
    left = standing.copy()
    rows = {"moving": int((~standing).sum())}
    part_of = np.full(n, "", dtype=object)
    for name, m in masks.items():
        take = left & m
        rows[name] = int(take.sum())
        part_of[take] = name
        left &= ~take
    rows["start_up"] = int(left.sum())
    budget = {p: _round(rows[p] * dt) for p in PARTS}
    by_light: dict[str, float] = {}
    if rows["red_light"]:
        tls = df["next_tls"].fillna("").astype(str).to_numpy() if "next_tls" in df else np.full(n, "")
        ids, counts = np.unique(tls[part_of == "red_light"], return_counts=True)
        by_light = {str(i): _round(c * dt) for i, c in zip(ids, counts)}
    return {"trip_time_budget_s": budget, "red_light_s_by_light": by_light}


def fleet_budget(per_bus: list[dict]) -> dict:
    """The parts summed over the buses (``trip_time_budget_s`` of the fleet)."""
    have = [b["trip_time_budget_s"] for b in per_bus if b.get("trip_time_budget_s")]
    return {"trip_time_budget_s": {p: _round(sum(b.get(p) or 0.0 for b in have)) for p in PARTS}} if have else {}
