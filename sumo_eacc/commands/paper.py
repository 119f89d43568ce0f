"""`sumo-eacc paper --out DIR [--quick] [--workers K] [--solver NAME] [--report-only]`: the
paper's tables and figures reproduced in SUMO.

Writes ``DIR/report.md`` (our numbers beside the paper's), ``DIR/results.json`` and the PNG
figures; every simulation runs in its own process in ``DIR/runs/<name>/`` and a rerun into the
same DIR reuses every finished run. See ``sumo_eacc.studies.paper``.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (runs reused on rerun)")
    parser.add_argument("--quick", action="store_true",
                        help="short smoke version: runs capped at 150 s, N=25 at 8 s (about two dozen steps)")
    parser.add_argument("--workers", default="2", metavar="K", help="simulations in parallel (default 2)")
    parser.add_argument("--solver", default=None, metavar="NAME",
                        help="HMPC-EACC solver (default: fastest exact installed); the baseline keeps its default")
    parser.add_argument("--report-only", action="store_true",
                        help="run nothing: rebuild results.json, report.md and the figures from the finished runs in "
                             "DIR/runs (also runs made by other code; report.md names each run's commit)")
    parser.add_argument("--until", default=None, metavar="S",
                        help="cap every run at S seconds of simulated time (a shorter, not comparable, check; "
                             "the console and report.md say so)")


def caveats(res: dict, quick: bool, until) -> list[str]:
    """What makes the percentages below not comparable with the paper, said beside them."""
    out = []
    if quick or until is not None:
        out.append("CAVEAT: " + ("--quick smoke version" if quick else f"runs capped at --until {until:g} s")
                   + ": runs truncated, the numbers below are NOT comparable with the paper "
                     "(run 'sumo-eacc paper --out DIR' without it for the reproduction)")
    notes = sorted({r.get("data_note") for r in (res.get("runs") or {}).values() if r.get("data_note")})
    if notes:
        out.append("CAVEAT: " + "; ".join(notes) + " (no data folder): NOT comparable with the paper")
    return out


def main(args) -> int:
    from ..studies.paper import reproduce, summary_lines
    from ..studies.registry import check_solver
    from ..studies.runner import number

    workers = number("--workers", args.workers, int, lo=1, hi=64)
    until = number("--until", args.until, float, lo=0, hi=1e6, lo_open=True)
    solver = check_solver(args.solver)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} exists and is not a folder")
    from .. import console

    if args.report_only and not (out / "runs").is_dir():
        raise InputError(f"--report-only: {out / 'runs'} does not exist (nothing to rebuild from)")
    command = "sumo-eacc " + " ".join(sys.argv[1:]) if len(sys.argv) > 1 else "sumo-eacc paper"
    res = reproduce(out, quick=args.quick, workers=workers, solver=solver, until_cap=until, log=console.info,
                    report_only=args.report_only, command=command)
    for line in caveats(res, args.quick, until):
        print(line)
    print("\n".join(summary_lines(res)))
    print(f"\nreport: {out / 'report.md'}; results: {out / 'results.json'}; figures: {', '.join(res['figures'])}")
    if res["failed"]:
        for f in res["failed"]:
            print(f"FAILED {f['name']}: {f['error']}", file=sys.stderr)
        return 1
    return 0
