"""`sumo-eacc compare SCENARIO --controllers hmpc,baseline,sumo,glosa [--out DIR]`.

Runs each controller in its own process (``DIR/runs/<controller>/``, finished runs reused) and
writes ``DIR/compare.md``, ``compare.csv``, ``compare.json`` and the plots ``space_time.png``,
``speed.png``, ``fuel_rate.png``. See ``sumo_eacc.studies.compare``.
"""

from __future__ import annotations

from pathlib import Path

from ..studies.registry import CONTROLLERS, DEFAULT_COMPARE, HORIZON_RANGE, PEERS
from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("scenario", metavar="SCENARIO", help="scenario folder, network name or .sumocfg")
    parser.add_argument("--controllers", default=",".join(DEFAULT_COMPARE),
                        help=f"comma-separated list of {', '.join(CONTROLLERS)} (default: {','.join(DEFAULT_COMPARE)})")
    parser.add_argument("--horizon", default=None, help="MPC horizon N (default 8)")
    parser.add_argument("--prediction", default=None, help="lead prediction for the MPCs: pmpc, ftmpc, constant-accel")
    parser.add_argument("--solver", default=None, help="solver for the MPCs (default: fastest exact installed)")
    parser.add_argument("--reference", default=None, help="controller the savings are relative to (default: sumo when it is among --controllers, "
                             "else baseline, else the first)")
    parser.add_argument("--start-stop", default=None, metavar="off|on",
                        help="engine-stop policy of the fuel accounting, the same for every controller "
                             "(default off: an engine that is on idles while standing; see sumo-eacc run --help)")
    parser.add_argument("--drive", default=None, metavar="eco|punctual",
                        help="driving style of the MPCs: 'eco' (default, the paper's HMPC) or 'punctual': planned stops "
                             "at 2.5 m/s², 10x the speed-tracking weight, kickdown launches, green-wave arrivals down to "
                             "0.5 s before the amber; SUMO's driver's trip time for more fuel (docs/studies.md)")
    parser.add_argument("--until", default=None, metavar="S", help="simulation end time in s (default: scenario)")
    parser.add_argument("--buses", default=None, metavar="all|line:ID[,ID]",
                        help="the buses every controller drives (as sumo-eacc run --buses; default: the scenario's)")
    parser.add_argument("--seed", default="42", metavar="S", help="SUMO random seed of every run (default 42)")
    parser.add_argument("--workers", default="2", metavar="K", help="runs in parallel (default 2)")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="output folder (default out/<scenario>-compare, as run's out/<scenario>-<controller>-N<h>)")


def main(args) -> int:
    from ..studies.compare import markdown_table, parse_controllers, run_compare
    from ..studies.registry import PREDICTIONS, check_solver
    from ..studies.runner import fuel_accounting, number

    controllers = parse_controllers(args.controllers)
    horizon = number("--horizon", args.horizon, int, lo=HORIZON_RANGE[0], hi=HORIZON_RANGE[1])
    until = number("--until", args.until, float, lo=0, hi=1e6, lo_open=True)
    workers = number("--workers", args.workers, int, lo=1, hi=64)
    seed = number("--seed", args.seed, int, lo=0, hi=2**31 - 1)
    if args.buses is not None:
        from ..scenario import parse_buses

        parse_buses(args.buses)   # the rule of run --buses
    if args.prediction is not None and args.prediction not in PREDICTIONS:
        raise InputError(f"unknown prediction {args.prediction!r}; choose from {', '.join(PREDICTIONS)}")
    check_solver(args.solver)
    ref = args.reference.lower() if args.reference else None
    if ref is not None and ref not in controllers:
        raise InputError(f"--reference {args.reference!r} is not among --controllers {','.join(controllers)}")
    fuel_accounting(args.start_stop)   # the policy names of bus.fuel (one rule with run)
    drive = None
    if args.drive is not None:
        from ..mpc.settings import drive_style_name

        drive = drive_style_name(args.drive)   # the style names of mpc.settings (one rule with run)
        if all(c in PEERS for c in controllers):
            raise InputError(f"--drive has no meaning for {','.join(controllers)} (SUMO drives the bus)")
    if args.out is None:
        from ..scenario import load_scenario

        out = Path("out") / f"{load_scenario(args.scenario).name}-compare"
    else:
        out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out} exists and is not a folder")
    from .. import console

    res = run_compare(args.scenario, controllers, out, horizon=horizon, reference=ref, until_s=until,
                      solver=args.solver, prediction=args.prediction, workers=workers, log=console.info,
                      start_stop=args.start_stop, buses=args.buses, seed=seed, drive=drive)
    from ..studies.compare import network_markdown, schedule_markdown, trip_time_markdown

    if any(c not in PEERS for c in controllers):
        print(f"driving style of the MPCs: {drive or 'eco (default)'}")
    print(markdown_table(res["rows"]))
    for line in network_markdown(res["rows"]) + schedule_markdown(res["rows"]) + trip_time_markdown(res["rows"]):
        print(line)
    for r in res["rows"]:
        if r.get("needs_attention"):   # the rows sumo-eacc run's summary marks <--
            print(f"NEEDS ATTENTION {r['controller']}: {r['needs_attention']} (see docs/outputs.md)")
        if r.get("route_note"):
            print(f"WARNING {r['controller']}: {r['route_note']}: no savings computed from this run")
        if (r.get("stalled_s") or 0) > 0:
            print(f"WARNING {r['controller']}: buses stood still {r['stalled_s']:.1f} s with nothing to wait for")
    for f in res["failed"]:
        print(f"FAILED {f['controller']}: {f['error']}")
    print(f"\nresults: {out}/ (compare.md, compare.csv, compare.json, {', '.join(res['figures'])})")
    return 1 if res["failed"] else 0
