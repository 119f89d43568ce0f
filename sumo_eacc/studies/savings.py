"""Fuel savings: ONE definition, used by ``compare``, ``paper``, ``sweep`` and ``report``.

    savings % = (1 − (fuel / distance) / (fuel_ref / distance_ref)) · 100

on the engine-model fuel in g/km (``fuel_g`` / ``distance_km``; HBEFA4 with
``fuel_key="fuel_hbefa_g"``), fleet totals of a run's buses. Savings exist only between two
*complete* runs: every bus of both runs completed its route (``route_completed`` in the summary,
``cosim.liveness``). Otherwise the result is ``Savings(None, reason)``, e.g. ``"hmpc: bus0 did
not complete its route (62 % covered)"``, and tables show ``n/a (<reason>)``.

Per distance, not per run: a bus that stalled after 0.37 km burns far less fuel than one that
drove the whole 1.8 km, and comparing grams would call that a saving. Per distance alone is not
enough either (a bus that skipped the stops and lights of the second half has a different
route), hence the completeness rule.

Inputs are run summaries (``summary.json``) or table rows that carry the same keys
(``fuel_g``, ``distance_km``, ``route_completed``; optional ``route_fraction``, ``route_note``
with the reason, ``buses``).
"""

from __future__ import annotations

import math
from typing import Callable, NamedTuple

DEFINITION = ("savings % = (1 - (fuel/distance) / (fuel_ref/distance_ref)) * 100 on the engine-model fuel "
              "in g/km; only between runs whose every bus completed its route")


class Savings(NamedTuple):
    pct: float | None
    reason: str | None     # why pct is None (None when pct is a number)

    def text(self, nd: int = 2) -> str:
        """``+12.34 %`` or ``n/a (reason)``."""
        if self.pct is None:
            return f"n/a ({self.reason})" if self.reason else "n/a"
        return f"{self.pct:+.{nd}f} %"


def _num(x) -> float | None:
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def savings_per_km_pct(ref_fuel_g, ref_distance_km, fuel_g, distance_km) -> float | None:
    """The formula alone (no completeness check): None when an input is missing or a distance
    or the reference fuel is not positive."""
    rf, rd, f, d = (_num(x) for x in (ref_fuel_g, ref_distance_km, fuel_g, distance_km))
    if None in (rf, rd, f, d) or rd <= 0 or d <= 0 or rf <= 0:
        return None
    return (1.0 - (f / d) / (rf / rd)) * 100.0


def _cov(frac) -> str:
    from ..cosim.liveness import coverage_pct   # floored: a route not completed never reads 100 %

    frac = _num(frac)
    return f"{coverage_pct(frac)} covered" if frac is not None else "coverage unknown"


def incomplete_reason(summary: dict | None) -> str | None:
    """Why a run may not be compared (None: every bus completed its route)."""
    if not summary:
        return "no summary"
    if summary.get("route_note"):
        return str(summary["route_note"])
    buses = summary.get("buses")
    if isinstance(buses, list) and buses:
        for b in buses:
            done = b.get("route_completed")
            vid = b.get("vehicle_id", "bus")
            if done is None:
                return f"{vid}: route completion unknown (summary made before route_completed existed; rerun)"
            if done is not True:
                how = {"removed": "removed", "running": "cut by the run's end", "arrived": "teleported"}.get(
                    b.get("route_end"))
                return f"{vid} did not complete its route ({_cov(b.get('route_fraction'))}" + (f", {how})" if how else ")")
        return None
    done = summary.get("route_completed")
    if done is None:
        return "route completion unknown (summary made before route_completed existed; rerun)"
    if done is not True:
        return f"did not complete its route ({_cov(summary.get('route_fraction'))})"
    return None


def fuel_savings_pct(base: dict | None, other: dict | None, *, fuel_key: str = "fuel_g",
                     base_name: str | None = None, other_name: str | None = None,
                     completeness: Callable[[dict | None], str | None] = incomplete_reason) -> Savings:
    """Savings of ``other`` against ``base`` in % per distance; ``Savings(None, reason)`` when
    either run is incomplete (``completeness`` returns the reason; default: every bus completed
    its route) or a number is missing."""
    for s, name in ((base, base_name or "reference"), (other, other_name)):
        why = completeness(s)
        if why:
            return Savings(None, f"{name}: {why}" if name else why)
    pct = savings_per_km_pct(base.get(fuel_key), base.get("distance_km"), other.get(fuel_key), other.get("distance_km"))
    if pct is None:
        missing = [k for k in (fuel_key, "distance_km")
                   if _num(base.get(k)) is None or _num(other.get(k)) is None]
        return Savings(None, f"no {' / '.join(missing) or 'positive fuel and distance'}")
    return Savings(pct, None)


def relative_diff_pct(ref, x) -> float | None:
    """(ref − x) / ref · 100 of two plain numbers (e.g. trip times); not a fuel saving."""
    ref, x = _num(ref), _num(x)
    if ref is None or x is None or not ref:
        return None
    return (ref - x) / ref * 100.0


#: The parts of a saving, in the order reports list them (see ``decompose``).
DECOMPOSITION_KEYS = ("standstill_engine_off_g", "moving_engine_off_g", "glide_g", "coast_to_stop_g",
                      "speed_profile_g", "restart_g", "total_g")


def decompose(base: dict | None, other: dict | None, *, base_name: str | None = None,
              other_name: str | None = None,
              completeness: Callable[[dict | None], str | None] = incomplete_reason) -> dict:
    """Where the saving of ``other`` against ``base`` comes from, in g on the base's distance.

    From each run's ``fuel_parts_g`` (``bus.fuel.fuel_parts``, under the one fuel accounting of
    both runs), with the other run scaled to the base's distance (per-distance savings):

    - ``speed_profile_g``: the two speed profiles with their engines on throughout;
    - ``standstill_engine_off_g`` / ``moving_engine_off_g`` (= ``glide_g`` + ``coast_to_stop_g``):
      the fuel each run's engine-off rows would have burnt, other minus base;
    - ``restart_g``: the restart fuel, base minus other (more restarts: negative);
    - ``total_g`` = base fuel − other fuel · d_base/d_other = the sum of the four parts above
      (exact up to rounding); ``savings_pct`` = total / base fuel · 100 (the per-distance saving).

    Savings exist only between complete runs (``completeness`` as in ``fuel_savings_pct``):
    otherwise ``{"savings_pct": None, "reason": ...}``.
    """
    why = fuel_savings_pct(base, other, base_name=base_name, other_name=other_name, completeness=completeness)
    if why.pct is None:
        return {"savings_pct": None, "reason": why.reason}
    pb, po = (s.get("fuel_parts_g") if s else None for s in (base, other))
    if not pb or not po:
        return {"savings_pct": why.pct, "reason": "no fuel parts in the summary (made before the fuel accounting; rerun)"}
    scale = float(base["distance_km"]) / float(other["distance_km"])
    g = {k: float(pb.get(k) or 0.0) for k in pb}
    h = {k: float(po.get(k) or 0.0) * scale for k in po}
    out = {
        "standstill_engine_off_g": h["standstill_engine_off_g"] - g["standstill_engine_off_g"],
        "moving_engine_off_g": h["moving_engine_off_g"] - g["moving_engine_off_g"],
        "glide_g": h["glide_g"] - g["glide_g"],
        "coast_to_stop_g": h["coast_to_stop_g"] - g["coast_to_stop_g"],
        "speed_profile_g": g["allon_g"] - h["allon_g"],
        "restart_g": g["restart_g"] - h["restart_g"],
        "total_g": g["fuel_g"] - h["fuel_g"],
    }
    fuel_b = g["fuel_g"]
    out = {k: round(v, 6) for k, v in out.items()}
    out["pp"] = {k: round(v / fuel_b * 100.0, 4) for k, v in out.items() if k.endswith("_g")} if fuel_b > 0 else None
    out["savings_pct"] = why.pct
    out["reason"] = None
    return out
