"""`sumo-eacc bench`: closed-loop solver benchmark on recorded paper-corridor steps (N = 8, 15, 25).

The benchmark is ``sumo_eacc.studies.bench`` (recording, replay, exactness); this command parses
the options, runs it, prints a line per solver and horizon and writes the JSON.
"""

from __future__ import annotations

import json
from pathlib import Path

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("--steps", default="300", help="closed-loop steps K recorded per horizon (default 300)")
    parser.add_argument("--start", default="140", help="simulated time (s) at which recording starts")
    parser.add_argument("--horizons", default="8,15,25", help="comma-separated horizons")
    parser.add_argument("--formulations", default="hmpc,baseline",
                        help="comma-separated controllers to benchmark: hmpc, baseline (default both)")
    parser.add_argument("--solvers", default=None, help="comma-separated; default: every installed solver")
    parser.add_argument("--reference", default=None, help="reference solver for exactness (default SCIP)")
    parser.add_argument("--time-limit-ms", default=None,
                        help="per-step time limit of the fast path (default: the real-time mode's budget, "
                             "0.85 x 200 ms; 'none' = unlimited, as runs are by default); reference solvers are "
                             "never limited")
    parser.add_argument("--reference-time-limit-ms", default="60000",
                        help="cap on each reference / other-solver solve in ms, or 'none' (an instance without a usable "
                             "reference is left out of the exactness check and counted)")
    parser.add_argument("--json", action="store_true", help="print the JSON result")
    parser.add_argument("--out", default=None, help="write the JSON here (atomically)")


def _config(args):
    from ..studies.bench import BenchConfig

    try:
        steps = int(args.steps)
        start = float(args.start)
        horizons = tuple(int(h) for h in str(args.horizons).split(",") if h)
        if args.time_limit_ms is None:
            tl = "auto"
        elif str(args.time_limit_ms).lower() == "none":
            tl = None
        else:
            tl = float(args.time_limit_ms)
    except ValueError:
        raise InputError("--steps, --start and --horizons must be numbers, --time-limit-ms a number or 'none'") from None
    try:
        ref_tl = None if str(args.reference_time_limit_ms).lower() == "none" else float(args.reference_time_limit_ms)
    except ValueError:
        raise InputError("--reference-time-limit-ms must be a number of ms or 'none'") from None
    return BenchConfig(steps=steps, start_s=start, horizons=horizons,
                       formulations=tuple(f for f in str(args.formulations).split(",") if f),
                       solvers=_solvers("--solvers", args.solvers), reference=_solvers("--reference", args.reference),
                       time_limit_ms=tl,
                       reference_time_limit_ms=ref_tl)


def _solvers(option: str, text: str | None) -> str | None:
    """Comma-separated solver names checked against the one registry (``studies.registry``), in
    their canonical spelling; an unknown one (or ``default``, which is no solver) is an InputError."""
    from ..studies.registry import check_solver

    if text is None:
        return None
    names = [n.strip() for n in str(text).split(",") if n.strip()]
    if not names:
        raise InputError(f"{option} needs at least one solver name")
    out = []
    for n in names:
        try:
            canonical = check_solver(n)
        except InputError as exc:
            raise InputError(f"{option}: {exc}") from None
        if canonical is None:
            raise InputError(f"{option}: name a solver ('default' is the controller's choice, not a solver)")
        out.append(canonical)
    return ",".join(dict.fromkeys(out))


def main(args) -> int:
    from ..studies.bench import run_bench

    def row(r: dict) -> None:
        print(f"{r['formulation']:8s} N={r['horizon']:2d} {r['solver']:9s} median {r['median_ms']:8.2f} ms  "
              f"p95 {r['p95_ms']:8.2f}  p99 {r['p99_ms']:8.2f}  max {r['max_ms']:8.2f}  "
              f"optimal {r['optimal_fraction']:.2f}", flush=True)

    doc = run_bench(_config(args), out=Path(args.out) if args.out else None, on_row=row)
    if args.json:
        print(json.dumps(doc, indent=2))
    return 0
