"""Liveness of a run, from the trace alone: did each bus complete its route, how much of it did
it cover, and how long did it stand still with nothing to wait for.

Route (per bus; trace columns written by ``cosim.driver``)
----------------------------------------------------------
* ``route_completed`` — the bus left the simulation by arriving at the end of its route (its last
  row is marked ``ev_arrived``) and was never teleported; False when it was removed, teleported or
  still driving when the run ended (``--until``); None for a trace made before these columns
  existed.
* ``route_fraction`` — odometer (``distance_m``) / ``route_length_m`` (the driving distance from
  the departure to the end of the route's last edge, read once at departure), clipped to [0, 1];
  1.0 for a completed route.
* ``arrival_s`` — simulation time of the step in which the bus arrived (its last row + one step);
  None when not completed.
* ``route_end`` — ``arrived``, ``removed`` (vanished without arriving) or ``running`` (still in
  the simulation at the end of the run).

Stall (per bus)
---------------
A row *stands* when ``speed_mps < HALT_MPS`` (0.1 m/s). Standing is *required* when any of:

* ``dwell``  — the bus dwells at a stop (``dwell_remaining_s > 0`` or mode ``dwell``);
* ``stop``   — its next stop's serving point is within ``STOP_TOL_M + STOP_MARGIN_M`` (0.5 + 1 m)
  ahead (``stop_distance_m``; <= 0 inside the window): standing there before SUMO registers the
  stop is waiting for the dwell to begin;
* ``light``  — the next light is not green (amber, red, red-amber, ...) and at most
  ``LIGHT_ZONE_M`` (60 m, the monitors' stop-at-red zone) ahead;
* ``yield``  — the next light is a green without priority (``g``) or off-blinking (``o``) and at
  most ``YIELD_STAND_M`` ahead, or the bus is inside a junction (internal lane ``:...``): it gives
  way to foes under SUMO's junction model;
* ``leader`` — a leader stands (or moves) within the desired gap d_c = d_max + h_c·v_leader plus
  ``LEADER_SLACK_M`` (1 m), or stands within d_max + ``QUEUE_SLACK_M`` (5 m: the queue behind a
  standing vehicle, where the soft desired gap lets the bus halt a few metres short): the MPC keeps d_c (eq. 6; its settings from the run config, the
  MPCSettings defaults 10 m / 2 s for SUMO's peers, whose own standstill gap, minGap, is smaller);
* ``sumo``   — SUMO changed the speed the driver set (``ev_sumo_override``): its junction model or
  a forced halt held the bus.
* ``junction`` — the bus halted at a junction stop (``junction_stop_m`` within ``STOP_TOL_M +
  STOP_MARGIN_M``; ``cosim.junction``): a foe holds the conflict area ahead or the exit of the
  junction is blocked.

Every other standing row is a *stall candidate*; it counts as stalled once the candidate spell
has lasted longer than ``REACTION_S`` (2 s, the usual start-up lost time at a signal: a light
turning green or a leader pulling away is answered within it; the baseline MPC, ramping its
traction at the rate limit, needs up to 1.4 s to pass 0.1 m/s after a green in city_grid).
``stalled_s`` = number of stalled rows · step length, so a spell of T seconds contributes
T − 2 s. The same rule holds for controlled buses and SUMO's peers.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .junction import junction_standing_mask

HALT_MPS = 0.1
STOP_TOL_M = 0.5          # MPCSettings.stop_tolerance_m / monitors.STOP_TOL_M
STOP_MARGIN_M = 1.0
LIGHT_ZONE_M = 60.0
YIELD_STAND_M = 15.0
LEADER_SLACK_M = 1.0
QUEUE_SLACK_M = 5.0
REACTION_S = 2.0
DEFAULT_D_MAX_M = 10.0    # MPCSettings defaults (desired gap d_c = d_max + h_c v)
DEFAULT_H_C_S = 2.0

GREEN = frozenset("GgoO")
YIELD_GREEN = frozenset("go")


def gap_settings(config: dict | None) -> tuple[float, float]:
    """(d_max_m, h_c_s) of the run's controller, else the MPCSettings defaults."""
    config = config or {}
    for s in ((config.get("controller") or {}).get("settings"), config.get("settings")):
        if isinstance(s, dict) and s.get("d_max_m") is not None:
            try:
                return float(s["d_max_m"]), float(s.get("h_c_s", DEFAULT_H_C_S))
            except (TypeError, ValueError):
                pass
    return DEFAULT_D_MAX_M, DEFAULT_H_C_S


def _col(df: pd.DataFrame, name: str, default) -> np.ndarray:
    if name in df:
        return df[name].to_numpy()
    return np.full(len(df), default)


def standing_reasons(df: pd.DataFrame, d_max_m: float = DEFAULT_D_MAX_M,
                     h_c_s: float = DEFAULT_H_C_S) -> dict[str, np.ndarray]:
    """Per-row masks of every reason that requires the bus to stand (see module doc)."""
    n = len(df)
    f = lambda name: np.asarray(_col(df, name, np.nan), dtype=float)  # noqa: E731
    s = lambda name: np.asarray(_col(df, name, ""), dtype=object).astype(str)  # noqa: E731
    dwell = (np.nan_to_num(f("dwell_remaining_s")) > 0.0) | (s("mode") == "dwell")
    stop_d = f("stop_distance_m")
    stop = np.isfinite(stop_d) & (stop_d <= STOP_TOL_M + STOP_MARGIN_M)
    tls = s("next_tls")
    state = s("next_tls_state")
    tls_d = f("next_tls_distance_m")
    has_tls = (tls != "") & np.isfinite(tls_d)
    first = np.array([x[:1] for x in state], dtype=object) if n else np.array([], dtype=object)
    green = np.array([c in GREEN and c != "" for c in first], dtype=bool)
    yield_green = np.array([c in YIELD_GREEN and c != "" for c in first], dtype=bool)
    light = has_tls & ~green & (tls_d <= LIGHT_ZONE_M)
    edge = s("edge")
    inside = np.array([e.startswith(":") for e in edge], dtype=bool)
    yielding = (has_tls & yield_green & (tls_d <= YIELD_STAND_M)) | inside
    lid = s("leader_id")
    gap = f("leader_gap_m")
    v_l = np.nan_to_num(f("leader_speed_mps"))
    leader = (lid != "") & np.isfinite(gap) & (gap < d_max_m + h_c_s * np.maximum(v_l, 0.0) + LEADER_SLACK_M)
    # a queue: the leader stands too, a little beyond d_c (the soft gap lets the bus halt short of
    # it; moving up a few metres to a standing vehicle gains nothing)
    leader |= (lid != "") & np.isfinite(gap) & (v_l < HALT_MPS) & (gap < d_max_m + QUEUE_SLACK_M)
    sumo = np.nan_to_num(np.asarray(_col(df, "ev_sumo_override", 0), dtype=float)) > 0
    # cosim.junction: halted for a foe in a conflict area or before a junction whose exit is blocked
    j_d = f("junction_stop_m")
    junction = np.isfinite(j_d) & (j_d <= STOP_TOL_M + STOP_MARGIN_M)
    return {"dwell": dwell, "stop": stop, "light": light, "yield": yielding, "leader": leader, "sumo": sumo,
            "junction": junction}


def stalled_mask(df: pd.DataFrame, dt: float, d_max_m: float = DEFAULT_D_MAX_M,
                 h_c_s: float = DEFAULT_H_C_S, why: dict[str, np.ndarray] | None = None) -> np.ndarray:
    """Rows (of ONE vehicle, in time order) where the bus stands with nothing to wait for, after
    the reaction allowance; ``why``: its ``standing_reasons`` if the caller has them already."""
    n = len(df)
    if n == 0:
        return np.zeros(0, dtype=bool)
    speed = np.asarray(_col(df, "speed_mps", np.nan), dtype=float)
    standing = np.isfinite(speed) & (speed < HALT_MPS)
    required = np.zeros(n, dtype=bool)
    for m in (why if why is not None else standing_reasons(df, d_max_m, h_c_s)).values():
        required |= m
    candidate = standing & ~required
    t = np.asarray(_col(df, "time_s", np.nan), dtype=float)
    out = np.zeros(n, dtype=bool)
    t_ok = t[0] - dt            # last moment with no stall candidate (the departure)
    for i in range(n):
        if candidate[i]:
            out[i] = t[i] - t_ok > REACTION_S + 1e-9
        else:
            t_ok = t[i]
    return out


def stall_summary(df: pd.DataFrame, dt: float, config: dict | None = None) -> dict:
    """``stalled_s``, ``stalled_episodes`` and where the longest one began (``stalled_longest``)."""
    if len(df) == 0:
        return {"stalled_s": 0.0, "stalled_episodes": 0, "stalled_longest": None}
    df = df.sort_values("time_s", kind="stable") if not df["time_s"].is_monotonic_increasing else df
    d_max, h_c = gap_settings(config)
    m = stalled_mask(df, dt, d_max, h_c)
    episodes = []
    i, n = 0, len(m)
    while i < n:
        if m[i]:
            j = i
            while j + 1 < n and m[j + 1]:
                j += 1
            episodes.append((i, j))
            i = j + 1
        else:
            i += 1
    longest = None
    if episodes:
        i, j = max(episodes, key=lambda e: e[1] - e[0])
        row = df.iloc[i]
        tls = str(row.get("next_tls", "") or "")
        longest = {"start_s": _f(row["time_s"]), "duration_s": _f((j - i + 1) * dt),
                   "next_tls": tls or None,
                   "next_tls_state": (str(row.get("next_tls_state", "")) or None) if tls else None,
                   "next_tls_distance_m": _f(row.get("next_tls_distance_m")) if tls else None,
                   "leader_id": str(row.get("leader_id", "") or "") or None,
                   "leader_gap_m": _f(row.get("leader_gap_m")) if row.get("leader_id") else None}
    return {"stalled_s": _f(float(m.sum()) * dt), "stalled_episodes": len(episodes), "stalled_longest": longest}


def junction_standing(df: pd.DataFrame, dt: float, config: dict | None = None) -> dict:
    """Seconds the bus stood (< ``HALT_MPS``) with its front inside a junction (internal lane
    ``:...``), split by cause (issue 20: never stand inside a junction unless SUMO's own driver
    would be forced to, a foe blocking):

    * ``junction_yield_s`` — forced: SUMO's junction model held the bus against the command
      (``sumo``: e.g. a left turn at an internal junction point while oncoming traffic passes),
      the junction guard halted it for a foe in the conflict area ahead (``junction``), or a
      vehicle ahead stands within the queue gap (``leader``);
    * ``junction_standing_unforced_s`` — the rest: the bus itself chose to stand there (a stop
      target, a glide or a safe stop that ended inside); issue 20 asks for 0;
    * ``junction_standing_s`` — both.
    """
    n = len(df)
    if n == 0:
        return {"junction_standing_s": 0.0, "junction_yield_s": 0.0, "junction_standing_unforced_s": 0.0}
    standing = junction_standing_mask(_col(df, "edge", ""), _col(df, "speed_mps", np.nan))
    why = standing_reasons(df, *gap_settings(config))
    forced = standing & (why["sumo"] | why["junction"] | why["leader"])
    return {"junction_standing_s": _f(float(standing.sum()) * dt),
            "junction_yield_s": _f(float(forced.sum()) * dt),
            "junction_standing_unforced_s": _f(float((standing & ~forced).sum()) * dt)}


def route_summary(df: pd.DataFrame, dt: float) -> dict:
    """``route_completed``, ``route_fraction``, ``arrival_s``, ``route_length_m``, ``route_end``,
    ``bus_stops_planned`` of ONE bus (see module doc)."""
    known = "ev_arrived" in df and "route_length_m" in df
    arrived_rows = df.index[df["ev_arrived"].to_numpy(dtype=float) > 0] if "ev_arrived" in df else []
    arrived = len(arrived_rows) > 0
    teleported = bool(df["ev_teleport"].sum() > 0) if "ev_teleport" in df else False
    removed = bool(df["ev_vanished"].sum() > 0) if "ev_vanished" in df else False
    length = None
    if "route_length_m" in df:
        vals = df["route_length_m"].to_numpy(dtype=float)
        vals = vals[np.isfinite(vals) & (vals > 0)]
        if len(vals):
            length = float(vals[-1])
    dist = float(np.nanmax(df["distance_m"].to_numpy(dtype=float))) if len(df) and df["distance_m"].notna().any() else 0.0
    completed = (arrived and not teleported) if known else None
    if completed:
        fraction = 1.0
    elif length:
        fraction = min(1.0, max(0.0, dist / length))
    else:
        fraction = None
    arrival = None
    if completed:
        arrival = float(df.loc[arrived_rows[-1], "time_s"]) + dt
    planned = None
    if "stops_planned" in df and len(df):
        p = pd.to_numeric(df["stops_planned"], errors="coerce").max()
        planned = int(p) if pd.notna(p) else None
    end = "arrived" if arrived else "removed" if removed else "running"
    return {"route_completed": completed, "route_fraction": _f(fraction), "arrival_s": _f(arrival),
            "route_length_m": _f(length), "route_end": end if known or removed else None,
            "bus_stops_planned": planned}


def fleet_route(per_bus: list[dict]) -> dict:
    """Totals: completed iff every bus completed; fraction = covered / total route length."""
    flags = [b.get("route_completed") for b in per_bus]
    if any(f is False for f in flags):
        completed = False
    elif flags and all(f is True for f in flags):
        completed = True
    else:
        completed = None
    lengths = [b.get("route_length_m") for b in per_bus]
    fracs = [b.get("route_fraction") for b in per_bus]
    if per_bus and all(x is not None for x in lengths + fracs) and sum(lengths) > 0:
        fraction = sum(f * L for f, L in zip(fracs, lengths)) / sum(lengths)
    else:
        fraction = None
    arrivals = [b.get("arrival_s") for b in per_bus]
    planned = [b.get("bus_stops_planned") for b in per_bus]
    return {"route_completed": completed, "buses_completed": sum(1 for f in flags if f is True),
            "route_fraction": _f(fraction),
            "arrival_s": _f(max(arrivals)) if completed and all(a is not None for a in arrivals) else None,
            "route_length_m": _f(sum(lengths)) if per_bus and all(x is not None for x in lengths) else None,
            "bus_stops_planned": sum(planned) if per_bus and all(p is not None for p in planned) else None,
            "stalled_s": _f(sum(b.get("stalled_s") or 0.0 for b in per_bus)),
            "stalled_episodes": sum(int(b.get("stalled_episodes") or 0) for b in per_bus)}


def coverage_pct(frac: float) -> str:
    """A route fraction as a percentage for people, floored to 0.1 % ("99.9 %" for 0.9994, "62 %"
    for 0.62): a route not completed never reads as 100 %."""
    pct = math.floor(float(frac) * 1000.0 + 1e-6) / 10.0   # the 1e-6: 0.29 * 1000 = 289.99999999999994
    return f"{pct:g} %"


def warnings(summary: dict) -> list[str]:
    """One line per bus that did not complete its route or stalled (the run command prints them)."""
    out = []
    for b in summary.get("buses") or []:
        vid = b.get("vehicle_id", "?")
        if b.get("route_completed") is False:
            frac = b.get("route_fraction")
            cov = f"{coverage_pct(frac)} of its route covered" if frac is not None else "route coverage unknown"
            how = {"removed": "removed from the simulation", "running": "still driving when the run ended",
                   "arrived": "teleported on the way"}.get(b.get("route_end"), "did not arrive")
            out.append(f"WARNING {vid} did not complete its route: {cov} ({how})")
        st = b.get("stalled_s") or 0.0
        if st > 0:
            lg = b.get("stalled_longest") or {}
            where = ""
            if lg:
                where = f"; longest {lg.get('duration_s'):g} s from t={lg.get('start_s'):g} s"
                if lg.get("next_tls"):
                    where += (f", light {lg['next_tls']} '{lg.get('next_tls_state')}' "
                              f"{lg.get('next_tls_distance_m'):.1f} m ahead")
                else:
                    where += ", no light ahead"
                where += f", leader {lg['leader_id']} at {lg['leader_gap_m']:.1f} m" if lg.get("leader_id") else ", no leader"
            out.append(f"WARNING {vid} stood still {st:g} s with nothing to wait for "
                       f"({b.get('stalled_episodes')} episode(s){where})")
    return out


def _f(x):
    if x is None:
        return None
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    if not math.isfinite(x):
        return None
    return float(f"{x:.9g}")
