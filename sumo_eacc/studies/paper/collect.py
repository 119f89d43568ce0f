"""The paper's tables from the runs' details (``runs.run_detail``): one function per table.

Every saving is ``studies.savings.fuel_savings_pct`` (per km, only between complete runs) and every
decomposition ``studies.savings.decompose`` (its parts sum to the total); both sides of a
comparison are under the same fuel accounting. Table I compares the host with its own preceding
vehicle (``summary["lead"]``: the lead's trace through the same bus model and accounting), Table II
and the SPaT corridor the HMPC-EACC with the baseline.
"""

from __future__ import annotations

from dataclasses import asdict

from ..runs import RunOutcome, RunSpec
from ..savings import DECOMPOSITION_KEYS, decompose, fuel_savings_pct, relative_diff_pct, savings_per_km_pct
from .plan import ACCOUNTINGS, run_name
from .runs import following_incomplete, run_detail

#: summed over every finished run (``safety``)
SAFETY_KEYS = ("collisions", "red_light_violations", "bus_stops_missed", "emergency_brakes", "teleports",
               "sumo_overrides")


def ok(r: dict | None) -> bool:
    return (r or {}).get("status") in ("done", "reused")


def comparison(base: dict, other: dict, base_name: str, other_name: str, why: str | None = None,
               completeness=None) -> dict:
    """Savings (engine model and HBEFA4) and the decomposition of ``other`` against ``base``;
    ``why``: a reason known beforehand that they may not be compared (everything n/a)."""
    names = dict(base_name=base_name, other_name=other_name)
    if completeness is not None:
        names["completeness"] = completeness
    empty = {k: None for k in DECOMPOSITION_KEYS}
    if why:
        return {"savings_pct": None, "savings_note": why, "hbefa_savings_pct": None,
                "decomposition": {**empty, "pp": None, "reason": why}}
    sv = fuel_savings_pct(base, other, **names)
    hb = fuel_savings_pct(base, other, fuel_key="fuel_hbefa_g", **names)
    dec = decompose(base, other, **names)
    if dec.get("pp") is None:   # n/a: the reason, every part None
        dec = {**empty, "pp": None, "reason": dec.get("reason")}
    else:
        dec = {**{k: dec[k] for k in DECOMPOSITION_KEYS}, "pp": dec["pp"], "reason": None,
               "base_fuel_g": base.get("fuel_g"), "base_distance_km": base.get("distance_km")}
    return {"savings_pct": sv.pct, "savings_note": sv.reason, "hbefa_savings_pct": hb.pct, "decomposition": dec}


def cutoff_savings_pct(ref: dict, ref_split, host: dict, host_split, pct) -> float | None:
    """Hypothetical, kept for results.json readers: savings per km if both runs' coasting fuel with
    the engine on were 0 (the standstill idle kept). ``--fuel-cutoff RPM`` is the real option."""
    if pct is None or None in (ref.get("fuel_g"), host.get("fuel_g")) or not ref_split or not host_split:
        return None
    r = ref["fuel_g"] - ref_split["fuel_coast_engine_on_g"]
    h = host["fuel_g"] - host_split["fuel_coast_engine_on_g"]
    return savings_per_km_pct(r, ref.get("distance_km"), h, host.get("distance_km"))


def _gw_share(r: dict) -> float | None:
    return (r.get("green_wave_after_bs2") or {}).get("share")


# ---------------------------------------------------------------------------------- Table I
def _table1_entry(runs: dict, pred: str, acc: str, profile_end_s: float | None) -> dict:
    name = run_name(f"t1_{pred}_n8", acc)
    r = runs.get(name, {})
    if not ok(r):
        return {"run": name, **comparison({}, {}, "", "", why=f"{name}: {r.get('status', 'not run')}")}
    lead = r.get("lead") or {}
    why = following_incomplete(r, lead, profile_end_s)
    cmp = comparison(lead, r, "preceding vehicle", name, why=f"{name}: {why}" if why else None,
                     completeness=lambda _: None)
    from ...cosim.driver import HBEFA4_BUS as BUS_HBEFA_CLASS   # the controlled buses' class

    if lead.get("emission_class") != BUS_HBEFA_CLASS:   # SUMO's HBEFA4 fuel of the lead is another vehicle's
        cmp["hbefa_savings_pct"] = None
        cmp["hbefa_note"] = (f"the preceding vehicle's HBEFA4 fuel is that of its SUMO vehicle type's emission class "
                             f"({lead.get('emission_class') or 'not recorded; the shipped scenarios make the lead a passenger car'}), "
                             f"not the bus's {BUS_HBEFA_CLASS}")
    return {"run": name, **cmp, "start_stop": r.get("start_stop"), "restart_fuel_g": r.get("restart_fuel_g"),
            "fuel_g": r.get("fuel_g"), "distance_km": r.get("distance_km"),
            "preceding_fuel_g": lead.get("fuel_g"), "preceding_distance_km": lead.get("distance_km"),
            "engine_off_time_s": r.get("engine_off_time_s"), "engine_restarts": r.get("engine_restarts"),
            "preceding_engine_restarts": lead.get("engine_restarts"),
            "engine_off_traction_steps": r.get("engine_off_traction_steps"),
            "work_MJ": {"host": r.get("work_MJ"), "preceding": r.get("lead_work_MJ")}}


def table1(runs: dict, profile_end_s: float | None) -> dict:
    """Table I: FTMPC and PMPC (N = 8) against the preceding vehicle, under both accountings; the
    top-level numbers are the paper-literal ones."""
    t1: dict = {"ftmpc_savings_pct": None, "pmpc_savings_pct": None}
    for pred in ("ftmpc", "pmpc"):
        by = {acc: _table1_entry(runs, pred, acc, profile_end_s) for acc in ACCOUNTINGS}
        lit = by["paper_literal"]
        t1[f"{pred}_savings_pct"], t1[f"{pred}_savings_note"] = lit["savings_pct"], lit["savings_note"]
        r = runs.get(lit["run"], {})
        if not ok(r):
            t1[pred] = {"by_accounting": by}
            continue
        lead = r.get("lead") or {}
        t1["preceding_fuel_g"] = t1.get("preceding_fuel_g") or lead.get("fuel_g")
        t1["preceding_distance_km"] = t1.get("preceding_distance_km") or lead.get("distance_km")
        t1[pred] = {"fuel_g": r.get("fuel_g"), "distance_km": r.get("distance_km"),
                    "fuel_l_per_100km": r.get("fuel_l_per_100km"), "engine_off_time_s": r.get("engine_off_time_s"),
                    "preceding_fuel_g": lead.get("fuel_g"), "preceding_distance_km": lead.get("distance_km"),
                    "preceding_fuel_l_per_100km": lead.get("fuel_l_per_100km"),
                    "savings_per_km_pct": lit["savings_pct"], "savings_note": lit["savings_note"],
                    "hbefa_savings_pct": lit["hbefa_savings_pct"], "hbefa_note": lit.get("hbefa_note"),
                    "decomposition": lit["decomposition"], "rms_jerk_mps3": r.get("rms_jerk_mps3"), "min_gap_margin_m": r.get("min_gap_margin_m"),
                    "fuel_split": r.get("fuel_split"), "preceding_fuel_split": r.get("lead_fuel_split"),
                    "savings_if_fuel_cutoff_pct": cutoff_savings_pct(lead, r.get("lead_fuel_split"), r,
                                                                     r.get("fuel_split"), lit["savings_pct"]),
                    "by_accounting": by}
    return t1


# --------------------------------------------------------------------- Table II, SPaT corridor
def corridor_comparison(runs: dict, base_name: str, hmpc_name: str) -> dict:
    """Baseline vs HMPC-EACC on a corridor: savings, HBEFA4, decomposition, stops at red, the
    green-wave share after BS2 (fraction of the HMPC's non-dwell steps after it served BS2 with
    ``mode == "green-wave"``), trip times, fuel."""
    b, h = runs.get(base_name, {}), runs.get(hmpc_name, {})
    missing = "; ".join(f"{k}: {runs.get(k, {}).get('status', 'not run')}" for k in (base_name, hmpc_name)
                        if not ok(runs.get(k)))
    cmp = comparison(b, h, base_name, hmpc_name, why=missing or None)
    gw = h.get("green_wave_after_bs2") or {}
    return {"runs": {"baseline": base_name, "hmpc": hmpc_name}, **cmp,
            "start_stop": h.get("start_stop"), "restart_fuel_g": h.get("restart_fuel_g"),
            "fuel_baseline_g": b.get("fuel_g"), "fuel_hmpc_g": h.get("fuel_g"),
            "trip_time_baseline_s": b.get("trip_time_s"), "trip_time_hmpc_s": h.get("trip_time_s"),
            "red_stops": {"baseline": b.get("stops_at_red"), "hmpc": h.get("stops_at_red")},
            "green_wave_share_after_bs2": gw.get("share"), "modes_after_bs2": gw.get("modes"),
            "green_wave_note": gw.get("note"),
            "engine_restarts": {"baseline": b.get("engine_restarts"), "hmpc": h.get("engine_restarts")},
            "engine_off_traction_steps_hmpc": h.get("engine_off_traction_steps"),
            "work_MJ": {"baseline": b.get("work_MJ"), "hmpc": h.get("work_MJ")}}


def _table2_row(runs: dict, n: int) -> dict:
    by = {acc: corridor_comparison(runs, run_name(f"t2_baseline_n{n}", acc), run_name(f"t2_hmpc_n{n}", acc))
          for acc in ACCOUNTINGS}
    lit = by["paper_literal"]
    bn, hn = lit["runs"]["baseline"], lit["runs"]["hmpc"]
    b, h = runs.get(bn, {}), runs.get(hn, {})
    row = {"savings_pct": None, "trip_time_baseline_s": b.get("trip_time_s"), "trip_time_hmpc_s": h.get("trip_time_s"),
           "distance_km": h.get("distance_km"), "savings_note": lit["savings_note"]}
    if ok(b) and ok(h):
        row.update({
            "savings_pct": lit["savings_pct"], "savings_hbefa_pct": lit["hbefa_savings_pct"],
            "savings_per_km_pct": lit["savings_pct"],
            "trip_time_diff_pct": relative_diff_pct(b.get("trip_time_s"), h.get("trip_time_s")),
            "completed_baseline": b.get("route_completed"), "completed_hmpc": h.get("route_completed"),
            "route_fraction_baseline": b.get("route_fraction"), "route_fraction_hmpc": h.get("route_fraction"),
            "stalled_baseline_s": b.get("stalled_s"), "stalled_hmpc_s": h.get("stalled_s"),
            "distance_km_baseline": b.get("distance_km"),
            "fuel_baseline_g": b.get("fuel_g"), "fuel_hmpc_g": h.get("fuel_g"),
            "stops_at_red_baseline": b.get("stops_at_red"), "stops_at_red_hmpc": h.get("stops_at_red"),
            "engine_off_hmpc_s": h.get("engine_off_time_s"), "idle_baseline_s": b.get("idle_time_s"),
            "idle_hmpc_s": h.get("idle_time_s"), "arrived_baseline": b.get("arrived"), "arrived_hmpc": h.get("arrived"),
            "fuel_split_baseline": b.get("fuel_split"), "fuel_split_hmpc": h.get("fuel_split"),
            "savings_if_fuel_cutoff_pct": cutoff_savings_pct(b, b.get("fuel_split"), h, h.get("fuel_split"),
                                                             lit["savings_pct"]),
        })
    row.update({"hbefa_savings_pct": lit["hbefa_savings_pct"], "decomposition": lit["decomposition"],
                "red_stops": lit["red_stops"], "green_wave_share_after_bs2": lit["green_wave_share_after_bs2"],
                "modes_after_bs2": lit["modes_after_bs2"], "by_accounting": by})
    return row


def table2(runs: dict) -> dict:
    """Table II: baseline vs HMPC-EACC on paper_corridor at N = 8 and 15, both accountings; the
    top-level numbers are the paper-literal ones."""
    return {f"n{n}": _table2_row(runs, n) for n in (8, 15)}


def _ablation(full: dict, cur: dict) -> dict:
    sp, sc = full["savings_pct"], cur["savings_pct"]
    return {"scenario": "paper_corridor_spat", "hmpc_savings_pct": sp, "hmpc_no_spat_savings_pct": sc,
            "hmpc_savings_note": full["savings_note"], "hmpc_no_spat_savings_note": cur["savings_note"],
            "hmpc_hbefa_savings_pct": full["hbefa_savings_pct"], "hmpc_no_spat_hbefa_savings_pct": cur["hbefa_savings_pct"],
            "spat_adds_pp": sp - sc if None not in (sp, sc) else None,
            "red_stops": {**full["red_stops"], "hmpc_no_spat": cur["red_stops"]["hmpc"]},
            "green_wave_share_after_bs2": {"hmpc": full["green_wave_share_after_bs2"],
                                           "hmpc_no_spat": cur["green_wave_share_after_bs2"]},
            "decomposition": {"hmpc": full["decomposition"], "hmpc_no_spat": cur["decomposition"]},
            "trip_time_s": {"baseline": full["trip_time_baseline_s"], "hmpc": full["trip_time_hmpc_s"],
                            "hmpc_no_spat": cur["trip_time_hmpc_s"]}}


def spat_corridor(runs: dict) -> dict:
    """paper_corridor_spat (lead obeys the lights, lost at BS2), N = 8, both accountings: the same
    keys as a Table II row (headline paper-literal), and the SPaT ablation (HMPC-EACC with only the
    current phase)."""
    by, no_spat, abl = {}, {}, {}
    for acc in ACCOUNTINGS:
        base = run_name("spat_baseline_n8", acc)
        by[acc] = corridor_comparison(runs, base, run_name("spat_hmpc_n8", acc))
        no_spat[acc] = corridor_comparison(runs, base, run_name("spat_hmpc_n8_nospat", acc))
        abl[acc] = _ablation(by[acc], no_spat[acc])
    row = {**by["paper_literal"], "by_accounting": by, "no_spat": no_spat["paper_literal"],
           "no_spat_by_accounting": no_spat}
    return {"spat_corridor": {"n8": row}, "spat_ablation": {"n8": {**abl["paper_literal"], "by_accounting": abl}}}


# -------------------------------------------------------------------------------- Table III
TABLE3_RUNS = ((8, "t2_hmpc_n8"), (15, "t2_hmpc_n15"), (25, "t3_hmpc_n25"))


def table3(runs: dict) -> dict:
    """Table III: per-step controller time of the paper-literal HMPC-EACC corridor runs."""
    t3: dict = {}
    for n, name in TABLE3_RUNS:
        r = runs.get(name, {})
        sm = r.get("solve_ms") or {}
        t3[f"n{n}_ms"] = sm.get("median") if ok(r) else None
        t3[f"n{n}"] = {"run": name, **sm, "solver": r.get("solver"), "solver_mode": r.get("solver_mode"),
                       "until_s": r.get("until_s"), "fallbacks": (r.get("fallbacks") or {}).get("total"),
                       "fallback_statuses": {k: v for k, v in (r.get("solver_status_counts") or {}).items()
                                             if k.startswith("fallback")}}
    t3["statistic"] = ("median of the per-step solve_ms (controller wall time per 0.2 s step) over the steps "
                       "the controller solved (dwell steps, which it skips with 0 ms, excluded)")
    t3["window"] = {f"n{n}": runs.get(name, {}).get("solve_ms_window") for n, name in TABLE3_RUNS}
    t3["following_n8"] = {k: (runs.get(k, {}).get("solve_ms") or {}) for k in ("t1_ftmpc_n8", "t1_pmpc_n8")}
    return t3


def safety(runs: dict) -> dict:
    """Safety counts summed over every finished run, and the engine-off-with-traction share."""
    done = [r for r in runs.values() if ok(r)]
    s = {k: sum(int(r.get(k) or 0) for r in done) for k in SAFETY_KEYS}
    s["fallbacks"] = sum(int((r.get("fallbacks") or {}).get("total") or 0) for r in runs.values())
    s["runs_counted"] = len(done)
    shares = {n: r["engine_off_traction_steps"] / r["engine_off_steps"] for n, r in runs.items()
              if ok(r) and r.get("engine_off_steps") and r.get("engine_off_traction_steps") is not None}
    s["engine_off_traction_steps"] = sum(int(r.get("engine_off_traction_steps") or 0) for r in done)
    s["engine_off_traction_max_share"] = max(shares.values()) if shares else None
    s["engine_off_traction_max_share_run"] = max(shares, key=shares.get) if shares else None
    return s


def accountings(runs: dict) -> dict:
    """The two accountings as the runs used them (start-stop policy, restart fuel per restart)."""
    out = {}
    for acc, (ss, suffix) in ACCOUNTINGS.items():
        used = [r for n, r in runs.items() if ok(r) and r.get("start_stop") == ss and r.get("restart_fuel_g") is not None]
        out[acc] = {"start_stop": ss, "run_suffix": suffix,
                    "restart_fuel_g": used[0]["restart_fuel_g"] if used else None}
    return out


def collect(specs: list[RunSpec], outcomes: dict[str, RunOutcome], traces: dict,
            profile_end_s: float | None = None) -> dict:
    """Every table from the runs. ``profile_end_s``: duration of following_straight's lead
    profile (Table I's designed end; None without a profile)."""
    runs = {s.name: run_detail(outcomes[s.name], traces.get(s.name)) if s.name in outcomes
            else {"spec": asdict(s), "status": "not run"} for s in specs}
    return {"table1": table1(runs, profile_end_s), "table2": table2(runs), **spat_corridor(runs),
            "table3": table3(runs), "safety": safety(runs), "accountings": accountings(runs), "runs": runs}
