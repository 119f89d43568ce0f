"""What in a run's summary needs a look: the one rule of ``sumo-eacc run``'s summary table (rows
marked ``<--``) and of ``compare``'s ``needs attention`` column (docs/outputs.md)."""

from __future__ import annotations


def attention(s: dict) -> dict[str, str]:
    """Rows of the summary table that need a look, with the reason (docs/outputs.md)."""
    flags: dict[str, str] = {}
    n = lambda k: s.get(k) or 0  # noqa: E731
    if n("collisions"):
        flags["collisions"] = "vehicles collided"
    if n("red_light_violations"):
        flags["red-light violations"] = "the bus crossed a red light"
    if s.get("route_completed") is False:
        flags["route"] = "the run ended before the route did: no savings from this run"
    if n("stalled_s") > 0:
        flags["stalled (nothing to wait for)"] = "the bus stood still without a reason"
    if n("bus_stops_missed"):
        flags["bus stops served/missed"] = "bus stops were missed"
    margin = s.get("min_gap_margin_m")
    if margin is not None and margin < -0.005:   # the MPC may touch d_s exactly (-1e-9 is no violation)
        flags["min gap margin"] = "closer to the leader than the safe gap d_s"
    if n("emergency_brakes"):
        flags["emergency brakes"] = "the safety supervisor had to cut the command"
    if n("sumo_overrides"):
        flags["SUMO overrides"] = "SUMO drove differently from the command"
    fb = (s.get("fallbacks") or {})
    if fb.get("total"):
        lv = fb.get("by_level") or {}
        flags["fallbacks"] = ("the MPC had no usable solution (level 1/2/3: "
                              f"{lv.get('1', 0)}/{lv.get('2', 0)}/{lv.get('3', 0)} steps)")
    if n("solver_inaccurate_warnings"):
        flags["solver warnings"] = "CVXPY reported inaccurate solutions (still checked)"
    return flags
