"""Network effects and schedule adherence between runs: ONE definition, used by ``compare``,
``sweep`` (its results table) and ``report``.

* ``network_columns(summary)`` — the run's network totals (``summary["network"]``,
  ``cosim.network``: SUMO's tripinfo of all vehicles) as table columns ``network.<key>``.
* ``schedule_delays(peer, other)`` — per controlled bus and stop served by both runs, the arrival
  (and departure) of ``other`` minus the ``peer``'s (the ``sumo`` peer's same bus on the same
  seed): ``delay_s_mean`` / ``delay_s_max`` over all matched stops, and per bus. Buses are matched
  by vehicle id, stops by id and occurrence (the k-th time a bus serves that stop); a stop served
  in one run only is counted in ``stops_unmatched``, never given a delay.
* ``trip_time_against(peer, other)`` — per controlled bus that completed its route in both runs,
  its trip time against the ``peer``'s same bus, and the difference in the parts of
  ``cosim.trip_time`` (moving, at bus stops, at red lights, junction, queue, stalled, start-up):
  how much of it is slower driving and how much waiting. ``red_passed_by_peer`` lists the lights
  where this bus stood at red (seconds) and the peer's bus never stood at red;
  ``red_passed_by_me`` the lights where the peer's bus stood at red (its seconds) and this one
  never did.
* ``t_interval(deltas)`` — mean and two-sided 95 % Student-t confidence interval of paired
  differences (one per seed), ``mean ± t(0.975, n−1) · sd / √n``; no interval below two pairs.
"""

from __future__ import annotations

import math

from ..cosim.network import TABLE_KEYS
from .savings import _num

#: the paired differences the sweep report shows (network keys), with their labels
DELTA_KEYS = (("nonbus_travel_time_s_mean", "non-bus travel time [s]"),
              ("nonbus_time_loss_s_mean", "non-bus time loss [s]"),
              ("nonbus_time_loss_s_total", "non-bus time loss, all vehicles [veh·s]"),
              ("nonbus_fuel_hbefa_g", "non-bus fuel HBEFA4 [g]"),
              ("fuel_hbefa_g", "network fuel HBEFA4 [g]"))
SCHEDULE_COLUMNS = ("schedule_delay_s_mean", "schedule_delay_s_max", "schedule_stops_matched")
CONFIDENCE = 0.95


def network_columns(summary: dict | None) -> dict:
    """``network.<key>`` for the table keys of ``cosim.network`` (None where the run has none)."""
    net = (summary or {}).get("network") or {}
    return {f"network.{k}": net.get(k) for k in TABLE_KEYS}


def _keyed(stops: list[dict]) -> dict:
    """(stop_id, occurrence) -> stop entry."""
    seen: dict[str, int] = {}
    out = {}
    for s in stops or []:
        k = seen.get(s["stop_id"], 0)
        seen[s["stop_id"]] = k + 1
        out[(s["stop_id"], k)] = s
    return out


def _stats(vals: list[float]) -> dict:
    return {"delay_s_mean": sum(vals) / len(vals) if vals else None, "delay_s_max": max(vals) if vals else None}


def schedule_delays(peer: dict, other: dict) -> dict:
    """Arrival delays of ``other``'s buses at each stop against the ``peer`` run's same bus (module
    doc); summaries (``summary.json``) with ``buses[i].stop_times``."""
    peer_buses = {b["vehicle_id"]: b for b in peer.get("buses") or []}
    per_bus, all_arr, all_dep, unmatched = [], [], [], 0
    for b in other.get("buses") or []:
        pb = peer_buses.get(b["vehicle_id"])
        mine = _keyed(b.get("stop_times"))
        theirs = _keyed(pb.get("stop_times")) if pb else {}
        unmatched += len(set(mine) ^ set(theirs))
        stops = []
        for key in (k for k in mine if k in theirs):
            a, p = mine[key], theirs[key]
            d = _num(a.get("arrival_s")) - _num(p.get("arrival_s"))
            dd = (_num(a.get("departure_s")) - _num(p.get("departure_s"))
                  if _num(a.get("departure_s")) is not None and _num(p.get("departure_s")) is not None else None)
            stops.append({"stop_id": key[0], "arrival_s": a["arrival_s"], "peer_arrival_s": p["arrival_s"],
                          "delay_s": d, "departure_delay_s": dd})
            all_arr.append(d)
            if dd is not None:
                all_dep.append(dd)
        arr = [s["delay_s"] for s in stops]
        per_bus.append({"vehicle_id": b["vehicle_id"], "stops_matched": len(stops), **_stats(arr), "stops": stops})
    out = {"stops_matched": len(all_arr), "stops_unmatched": unmatched, **_stats(all_arr),
           "departure_delay_s_mean": sum(all_dep) / len(all_dep) if all_dep else None, "buses": per_bus}
    return out


def schedule_columns(peer: dict | None, other: dict | None) -> dict:
    """The schedule columns of a table row (None without a peer run)."""
    if not peer or not other:
        return {k: None for k in SCHEDULE_COLUMNS}
    d = schedule_delays(peer, other)
    return {"schedule_delay_s_mean": d["delay_s_mean"], "schedule_delay_s_max": d["delay_s_max"],
            "schedule_stops_matched": d["stops_matched"]}


def reds_stood_only_by(mine: dict, theirs: dict) -> dict:
    """The lights of ``mine`` (``red_light_s_by_light``: light -> s standing at its red) at which
    ``theirs`` never stood at red: the reds one driver met and the other passed."""
    return {k: v for k, v in (mine or {}).items() if k and v and not (theirs or {}).get(k)}


def trip_time_against(peer: dict, other: dict) -> dict:
    """Trip time and its parts of ``other``'s buses against the ``peer`` run's same bus (module
    doc); summaries (``summary.json``) with ``buses[i].trip_time_budget_s``. Buses that did not
    complete their route in either run are listed with ``complete`` False and no difference."""
    from ..cosim.liveness import _f as _round   # the precision of summary.json: no float noise
    from ..cosim.trip_time import PARTS

    peer_buses = {b["vehicle_id"]: b for b in peer.get("buses") or []}
    out = []
    for b in other.get("buses") or []:
        pb = peer_buses.get(b["vehicle_id"])
        if pb is None:
            continue
        complete = b.get("route_completed") is True and pb.get("route_completed") is True
        row = {"vehicle_id": b["vehicle_id"], "complete": complete, "trip_time_s": b.get("trip_time_s"),
               "peer_trip_time_s": pb.get("trip_time_s"), "delta_s": None, "delta_pct": None, "parts_delta_s": None,
               "red_passed_by_peer": None, "red_passed_by_me": None}
        mine, theirs = b.get("trip_time_budget_s"), pb.get("trip_time_budget_s")
        if complete and mine and theirs and _num(pb.get("trip_time_s")):
            row["delta_s"] = _round(_num(b["trip_time_s"]) - _num(pb["trip_time_s"]))
            row["delta_pct"] = _round(100.0 * row["delta_s"] / _num(pb["trip_time_s"]))
            row["parts_delta_s"] = {p: _round((mine.get(p) or 0.0) - (theirs.get(p) or 0.0)) for p in PARTS}
            peer_red, my_red = pb.get("red_light_s_by_light"), b.get("red_light_s_by_light")
            row["red_passed_by_peer"] = reds_stood_only_by(my_red, peer_red)
            row["red_passed_by_me"] = reds_stood_only_by(peer_red, my_red)
        out.append(row)
    return {"buses": out}


def t_interval(deltas, confidence: float = CONFIDENCE) -> dict:
    """Mean and Student-t interval of paired differences (NaN/None dropped): ``{n, mean, sd, lo, hi}``;
    ``lo``/``hi`` are None for fewer than two pairs."""
    v = [x for x in (_num(d) for d in deltas) if x is not None]
    n = len(v)
    if not n:
        return {"n": 0, "mean": None, "sd": None, "lo": None, "hi": None}
    mean = sum(v) / n
    if n < 2:
        return {"n": 1, "mean": mean, "sd": None, "lo": None, "hi": None}
    from scipy.stats import t as student_t   # scipy comes with cvxpy

    sd = math.sqrt(sum((x - mean) ** 2 for x in v) / (n - 1))
    half = float(student_t.ppf(0.5 + confidence / 2, n - 1)) * sd / math.sqrt(n)
    return {"n": n, "mean": mean, "sd": sd, "lo": mean - half, "hi": mean + half}


def verdict(ci: dict, unit: str = "") -> str:
    """What an interval of a cost difference says: higher / lower / no difference detected."""
    if ci.get("lo") is None:
        return "too few pairs for an interval" if ci.get("n", 0) < 2 else "n/a"
    if ci["lo"] > 0:
        return "higher (interval above 0)"
    if ci["hi"] < 0:
        return "lower (interval below 0)"
    return "no difference detected (interval contains 0)"
