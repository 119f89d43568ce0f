"""What ``sumo-eacc paper`` runs: the paper's figures, the accountings, the run plan.

Runs (each a ``sumo-eacc run`` in its own process, ``DIR/runs/<name>/``; finished runs reused).
Every Table I / II and SPaT-corridor run exists once per fuel accounting (``ACCOUNTINGS``): the
paper-literal name below, and the same name with ``_startstop`` for ``--start-stop on``.

==========================  =====================  ==================================================
name                        scenario               what
==========================  =====================  ==================================================
``t1_ftmpc_n8``             following_straight     Table I / Fig. 6: HMPC-EACC, FTMPC, N = 8
``t1_pmpc_n8``              following_straight     Table I / Fig. 6: HMPC-EACC, PMPC, N = 8
``t2_baseline_n8``          paper_corridor         Table II / Fig. 7: baseline MPC (PMPC), N = 8
``t2_hmpc_n8``              paper_corridor         Table II / Fig. 7 / Table III: HMPC-EACC, N = 8
``t2_baseline_n15``         paper_corridor         Table II: baseline, N = 15
``t2_hmpc_n15``             paper_corridor         Table II / Table III: HMPC-EACC, N = 15
``spat_baseline_n8``        paper_corridor_spat    SPaT corridor: baseline, N = 8
``spat_hmpc_n8``            paper_corridor_spat    SPaT corridor: HMPC-EACC with the full SPaT
``spat_hmpc_n8_nospat``     paper_corridor_spat    SPaT ablation: HMPC-EACC, current phase only
``t3_hmpc_n25``             paper_corridor         Table III: HMPC-EACC, N = 25 (first seconds only)
==========================  =====================  ==================================================

Table I runs end when the lead's replayed profile ends (the preceding vehicle's trace then covers
the whole cycle); Table II and SPaT-corridor runs end when the bus arrives. Every controller uses
the ``MPCSettings`` defaults (one set of weights for every scenario; the scenario files set only
the dwell time).

``--quick``: every run capped at ``QUICK_UNTIL_S`` s, N = 25 at ``QUICK_N25_UNTIL_S`` s: a smoke
version of the whole pipeline, not the paper's numbers. ``--solver`` selects the HMPC-EACC solver;
the baseline (a continuous QCQP) always uses its default convex solver.
"""

from __future__ import annotations

from ..runs import RunSpec

QUICK_UNTIL_S = 150.0
QUICK_N25_UNTIL_S = 8.0
#: N = 25 runs only the first seconds of the corridor: with the exact B&B and no time limit
#: (deterministic mode) one N = 25 step takes from ~0.04 s to several seconds on this machine,
#: the whole corridor (≈ 6200 steps) far longer than the rest of the reproduction together
FULL_N25_UNTIL_S = 12.0
#: Table III also compares N = 8/15/25 over the same first seconds of the corridor run
WINDOW_S = 12.0
#: Table I: the host kept up with its preceding vehicle if it covered at least this share of the
#: lead's distance (the paper: 2.578 of 2.582 km)
FOLLOW_KEEP_UP = 0.98
#: execution order, longest first (so the pool stays busy); the report keeps the table order
EXEC_ORDER = ("t2_hmpc_n15", "t2_hmpc_n15_startstop", "t3_hmpc_n25", "t2_hmpc_n8", "t1_pmpc_n8", "t1_ftmpc_n8",
              "t2_hmpc_n8_startstop", "t1_pmpc_n8_startstop", "t1_ftmpc_n8_startstop", "t2_baseline_n15",
              "t2_baseline_n8")

FOLLOWING = "following_straight"
CORRIDOR = "paper_corridor"
SPAT_CORRIDOR = "paper_corridor_spat"

#: the two fuel accountings of every Table I / II comparison: name -> (``--start-stop``, run-name
#: suffix). The restart fuel is each policy's default (``bus.fuel.FuelAccounting``: 0 with "off",
#: the paper's QSS model; 10 s of idle fuel with "on").
ACCOUNTINGS = {"paper_literal": ("off", ""), "start_stop": ("on", "_startstop")}
ACCOUNTING_TEXT = {"paper_literal": "paper-literal (start-stop off, restart fuel 0)",
                   "start_stop": "start-stop on (every vehicle's engine stops after standing 3 s; restart fuel "
                                 "= 10 s of idle)"}

PAPER = {
    "table1": {"preceding_distance_km": 2.582, "ftmpc_distance_km": 2.578, "pmpc_distance_km": 2.578,
               "ftmpc_savings_pct": 7.11, "pmpc_savings_pct": 12.11},
    "table2": {"n8": {"distance_km": 2.48, "trip_time_baseline_s": 2739, "trip_time_hmpc_s": 2737, "savings_pct": 10.21},
               "n15": {"distance_km": 2.48, "trip_time_baseline_s": 2740, "trip_time_hmpc_s": 2735, "savings_pct": 12.0}},
    "table3": {"n8_ms": 23, "n15_ms": 71, "n25_ms": 224,
               "machine": "MATLAB R2020a + Gurobi, Windows 10, Intel Core i7-7500U 2.70 GHz, 12 GB RAM",
               "statistic": "mean"},
}


def run_name(base: str, accounting: str = "paper_literal") -> str:
    """``t2_hmpc_n8`` + the accounting's suffix."""
    return base + ACCOUNTINGS[accounting][1]


def profile_end_s(scenario_name: str) -> float | None:
    """Duration of the scenario's lead profile (None without a data dir / profile)."""
    from ...scenario import load_profile, load_scenario

    sc = load_scenario(scenario_name)
    if sc.lead_profile is None:
        return None
    t, _ = load_profile(sc.lead_profile)
    return float(t[-1])


def plan_runs(quick: bool = False, solver: str | None = None, until_cap: float | None = None,
              n25_until_s: float | None = FULL_N25_UNTIL_S) -> list[RunSpec]:
    """Every run of the reproduction, in table order (see the module doc)."""
    from ...config import NETWORKS_DIR

    fol, cor, spc = (str(NETWORKS_DIR / x) for x in (FOLLOWING, CORRIDOR, SPAT_CORRIDOR))
    t1_until = profile_end_s(FOLLOWING)   # whole Denver cycle, lead never released to SUMO
    t2_until = None                       # scenario default; the run ends when the bus arrives
    t3_until = n25_until_s
    if quick:
        t1_until = QUICK_UNTIL_S if t1_until is None else min(t1_until, QUICK_UNTIL_S)
        t2_until = QUICK_UNTIL_S
        t3_until = QUICK_N25_UNTIL_S

    def cap(u):
        if until_cap is None:
            return u
        return until_cap if u is None else min(u, until_cap)

    specs = []
    for acc, (ss, _) in ACCOUNTINGS.items():
        label = ACCOUNTING_TEXT[acc].split(" (")[0]
        for pred in ("ftmpc", "pmpc"):
            specs.append(RunSpec(run_name(f"t1_{pred}_n8", acc), fol, "hmpc", 8, pred, solver, cap(t1_until),
                                 start_stop=ss, purpose=f"Table I ({label}): HMPC-EACC {pred.upper()} N=8 "
                                                        "following the Denver bus cycle"))
    for acc, (ss, _) in ACCOUNTINGS.items():
        label = ACCOUNTING_TEXT[acc].split(" (")[0]
        for n in (8, 15):
            specs += [RunSpec(run_name(f"t2_baseline_n{n}", acc), cor, "baseline", n, "pmpc", None, cap(t2_until),
                              start_stop=ss, purpose=f"Table II ({label}): baseline MPC N={n} on the corridor"),
                      RunSpec(run_name(f"t2_hmpc_n{n}", acc), cor, "hmpc", n, "pmpc", solver, cap(t2_until),
                              start_stop=ss, purpose=f"Table II ({label}): HMPC-EACC N={n} on the corridor")]
    for acc, (ss, _) in ACCOUNTINGS.items():
        label = ACCOUNTING_TEXT[acc].split(" (")[0]
        specs += [RunSpec(run_name("spat_baseline_n8", acc), spc, "baseline", 8, "pmpc", None, cap(t2_until),
                          start_stop=ss, purpose=f"SPaT corridor ({label}): baseline MPC N=8, lead obeys the lights"),
                  RunSpec(run_name("spat_hmpc_n8", acc), spc, "hmpc", 8, "pmpc", solver, cap(t2_until),
                          start_stop=ss, purpose=f"SPaT corridor ({label}): HMPC-EACC N=8 with the full SPaT"),
                  RunSpec(run_name("spat_hmpc_n8_nospat", acc), spc, "hmpc", 8, "pmpc", solver, cap(t2_until),
                          start_stop=ss, spat="current",
                          purpose=f"SPaT ablation ({label}): HMPC-EACC N=8 with only the current phase")]
    specs.append(RunSpec("t3_hmpc_n25", cor, "hmpc", 25, "pmpc", solver, cap(t3_until), start_stop="off",
                         purpose="Table III: HMPC-EACC N=25 computation time"))
    return specs


def execution_order(specs: list[RunSpec]) -> list[RunSpec]:
    """Longest runs first (``EXEC_ORDER``), the rest in plan order."""
    return sorted(specs, key=lambda s: EXEC_ORDER.index(s.name) if s.name in EXEC_ORDER else len(EXEC_ORDER))
