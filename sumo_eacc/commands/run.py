"""`sumo-eacc run SCENARIO --controller {hmpc,baseline,sumo,glosa}`: one co-simulation.

SCENARIO is a scenario folder (with scenario.toml), a network name under ``networks/``, or any
``.sumocfg``. Results go to ``--out`` (default ``out/<scenario>-<controller>-N<h>``):
``trace.parquet`` (or ``.csv``), ``summary.json`` (computed from the trace) and ``notes.txt``.
"""

from __future__ import annotations

import sys

from ..errors import InputError
from ..studies.attention import attention  # noqa: F401 - the one rule, shared with compare
from ..studies.registry import CONTROLLERS, PEERS, PREDICTIONS, is_peer  # noqa: F401 - the one registry


def add_arguments(parser):
    parser.add_argument("scenario", metavar="SCENARIO", help="scenario folder, network name or .sumocfg")
    parser.add_argument("--controller", default="hmpc",
                        help=f"one of {', '.join(CONTROLLERS)} (default hmpc; {', '.join(PEERS)} are SUMO's own "
                             "drivers, see the README)")
    parser.add_argument("--horizon", default=None, help="MPC horizon N in steps (default 8)")
    parser.add_argument("--prediction", default=None, help=f"lead prediction: {', '.join(PREDICTIONS)} (default pmpc)")
    parser.add_argument("--solver", default=None, help="solver name (default: fastest exact installed)")
    parser.add_argument("--solver-time-limit-ms", default=None, metavar="X",
                        help="real-time mode with this solver time limit per step (with or without --realtime; "
                             "default: deterministic, no limit)")
    parser.add_argument("--realtime", action="store_true",
                        help="real-time mode: each step's solve gets 0.85 x the control step (results then depend "
                             "on the machine and its load, which the run says on the console and in notes.txt; --solver-time-limit-ms X "
                             "sets another budget; default: deterministic)")
    parser.add_argument("--workers", default="0", metavar="K",
                        help="solve the controllers in K worker processes while SUMO steps in this one (each bus "
                             "pinned to one worker; same numbers for any K, only faster on several cores; "
                             "default 0: in this process)")
    parser.add_argument("--start-stop", default=None, metavar="off|on",
                        help="engine-stop policy for every vehicle's fuel (and the HMPC's model): 'off' = an engine "
                             "that is on idles while standing, restarts are free (paper-literal, default); 'on' = every "
                             "engine stops after standing 3 s and each restart costs 10 s of idle fuel")
    parser.add_argument("--fuel-cutoff", default=None, metavar="none|RPM",
                        help="overrun fuel cut-off for every vehicle: no fuel while coasting in gear above RPM "
                             "engine speed (default none, as the paper's QSS model)")
    parser.add_argument("--restart-fuel-g", default=None, metavar="G",
                        help="fuel of one engine restart in g, for every vehicle (default: 0 with --start-stop off "
                             "as the paper; 10 s of idle fuel with on, the US DOE / Argonne break-even)")
    parser.add_argument("--spat", default=None, metavar="full|current",
                        help="the HMPC's traffic-light information: 'full' future phases and green wave (default) "
                             "or 'current' phase of the next light only (the SPaT ablation)")
    parser.add_argument("--drive", default=None, metavar="eco|punctual",
                        help="driving style of the MPCs: 'eco' (default, the paper's HMPC) or 'punctual': planned stops "
                             "at 2.5 m/s², 10x the speed-tracking weight, kickdown launches, green-wave arrivals down to "
                             "0.5 s before the amber; SUMO's driver's trip time for more fuel (docs/studies.md)")
    parser.add_argument("--until", default=None, metavar="S", help="simulation end time in s (default: scenario)")
    grp = parser.add_mutually_exclusive_group()
    grp.add_argument("--bus", default=None, metavar="ID",
                     help="control this vehicle, or this flow's first bus (default: the scenario's [bus] ids; for a bare "
                          ".sumocfg, the first vehicle of vClass bus to depart)")
    grp.add_argument("--buses", default=None, metavar="all|line:ID[,ID]",
                     help="'all': control every vehicle of vClass bus; 'line:ID,..': every bus of these lines")
    parser.add_argument("--out", default=None, metavar="DIR", help="output folder")
    parser.add_argument("--seed", default="42", metavar="S", help="SUMO random seed (default 42)")
    parser.add_argument("--mass-kg", default=None, metavar="M",
                        help="bus test mass in kg for the controller and the fuel model (default 13500)")
    parser.add_argument("--trace-format", default="parquet", help="parquet (default) or csv")
    parser.add_argument("--gui", action="store_true", help="run sumo-gui through TraCI (needs a display)")
    parser.add_argument("--plot", action="store_true",
                        help="after the run, draw the figures of 'sumo-eacc plot' into OUT/plots/")
    parser.add_argument("--begin", default=None, metavar="S",
                        help="SUMO's begin time in s (vehicles departing earlier are not inserted; "
                             "default: the configuration's)")
    parser.add_argument("--sumo-args", default=None, metavar='"OPTIONS"',
                        help='extra SUMO options, e.g. "--collision.action teleport" (one option alone: '
                             '--sumo-args=--no-warnings); everything after -- too. '
                             "Your choice wins over sumo-eacc's settings (printed at start); step length, seed, "
                             "begin and end are refused (use --seed, --begin, --until)")
    parser.add_argument("--sumo-output", default=None, metavar="fcd,emission,tripinfo",
                        help="also write SUMO's own outputs of all vehicles into the run folder "
                             "(fcd.parquet, emission.parquet, tripinfo.parquet; 'all' = the three)")
    parser.add_argument("--sumo-output-format", default=None, metavar="parquet|csv|xml",
                        help="file format of --sumo-output (default parquet; refused without --sumo-output)")
    parser.add_argument("--network", default="on", metavar="on|off",
                        help="network totals of all vehicles in summary.json (network.*: HBEFA4 fuel and CO2, "
                             "non-bus trips, travel time, time loss) from SUMO's tripinfo with the emissions "
                             "device on every vehicle (default on; see docs/outputs.md)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar, no table")


def request(args):
    """The ``RunRequest`` of the command line (validated there: one-line InputError)."""
    from ..cosim.sumo_command import split_sumo_args
    from ..studies.runner import RunRequest

    command = "sumo-eacc run " + " ".join(sys.argv[2:]) if len(sys.argv) > 2 else "sumo-eacc run"
    return RunRequest(
        scenario=args.scenario, controller=args.controller, horizon=args.horizon, prediction=args.prediction,
        solver=args.solver, solver_time_limit_ms=args.solver_time_limit_ms, realtime=bool(args.realtime),
        until_s=args.until, seed=args.seed, trace_format=args.trace_format, bus=args.bus, buses=args.buses,
        begin_s=args.begin, sumo_args=tuple(split_sumo_args(args.sumo_args, getattr(args, "sumo_trailing", ()))),
        sumo_outputs=args.sumo_output, sumo_output_format=args.sumo_output_format, gui=args.gui,
        start_stop=args.start_stop, fuel_cutoff=args.fuel_cutoff, restart_fuel_g=args.restart_fuel_g,
        spat=args.spat, drive=args.drive, mass_kg=args.mass_kg, out_dir=args.out, progress=not args.quiet, workers=args.workers,
        sumo_warnings=getattr(args, "verbose", 0) > 0, network=args.network, command=command)


def _fmt(v, unit="", nd=2):
    if v is None:
        return "n/a"
    if isinstance(v, float):
        text = f"{v:.{nd}f}"
        if text.startswith("-") and not text.strip("-0."):   # -0.001 -> "0.00", not "-0.00"
            text = text[1:]
        return f"{text}{unit}"
    return f"{v}{unit}"


def _route_text(s: dict) -> str:
    done, frac = s.get("route_completed"), s.get("route_fraction")
    n = s.get("n_buses") or 0
    if done is None:
        return "n/a"
    if done:
        return f"completed (arrival {_fmt(s.get('arrival_s'), ' s', 1)})"
    from ..cosim.liveness import coverage_pct

    cov = f"{coverage_pct(frac)} covered" if frac is not None else "coverage unknown"
    return f"NOT completed ({cov}" + (f"; {s.get('buses_completed')}/{n} buses completed)" if n > 1 else ")")


def _budget_text(s: dict) -> str:
    """The parts of the trip time (``trip_time_budget_s``, cosim.trip_time), nonzero ones only."""
    from ..cosim.trip_time import PART_LABELS

    b = s.get("trip_time_budget_s") or {}
    return ", ".join(f"{label} {b[k]:.1f}" for k, label in PART_LABELS.items() if b.get(k)) + " s" if b else "n/a"


def summary_table(s: dict) -> str:
    flags = attention(s)
    fleet = (s.get("n_buses") or 0) > 1
    drive = (s.get("config") or {}).get("drive")
    rows = [
        ("buses", s.get("n_buses")),
        ("distance" + (" (all buses)" if fleet else ""), _fmt(s.get("distance_km"), " km", 3)),
        ("trip time" + (" (longest bus)" if fleet else ""), _fmt(s.get("trip_time_s"), " s", 1)),
        ("time" + (" (all buses)" if fleet else ""), _budget_text(s)),
        ("fuel (engine model)", _fmt(s.get("fuel_g"), " g", 1) + f"  ({_fmt(s.get('fuel_l_per_100km'), ' L/100km', 1)})"),
        ("fuel (SUMO HBEFA4)", _fmt(s.get("fuel_hbefa_g"), " g", 1)),
        ("engine off", _fmt(s.get("engine_off_time_s"), " s", 1)),
        ("collisions", s.get("collisions")),
        ("red-light violations", s.get("red_light_violations")),
        ("route", _route_text(s)),
        ("stalled (nothing to wait for)", _fmt(s.get("stalled_s"), " s", 1)),
        ("bus stops served/missed", f"{s.get('bus_stops_served')}/{s.get('bus_stops_missed')}"
                                    + (f" of {s['bus_stops_planned']} planned" if s.get("bus_stops_planned") is not None else "")),
        ("stops at red", s.get("stops_at_red")),
        ("min gap margin", _fmt(s.get("min_gap_margin_m"), " m")),
        ("emergency brakes", s.get("emergency_brakes")),
        ("SUMO overrides", s.get("sumo_overrides")),
        ("fallbacks", (s.get("fallbacks") or {}).get("total")),
        ("solve ms median/p95/max", "/".join(_fmt((s.get("solve_ms") or {}).get(k), "", 1) for k in ("median", "p95", "max"))),
    ]
    if drive:   # MPC runs: eco (default) or punctual
        rows.insert(1, ("driving style", drive))
    if s.get("lead"):
        rows.append(("lead fuel (bus model)", _fmt(s["lead"].get("fuel_g"), " g", 1)
                     + f" over {_fmt(s['lead'].get('distance_km'), ' km', 3)}"))
    rows += network_rows(s.get("network"))
    from ..studies.plots import data_note

    if data_note(s):   # without the data folder: say what the numbers were made with
        rows.insert(0, ("reference data", data_note(s)[len("no reference data: "):] + " (no data folder)"))
    if s.get("solver_inaccurate_warnings"):
        rows.append(("solver warnings", f"{s['solver_inaccurate_warnings']} 'Solution may be inaccurate'"))
    width = max(len(k) for k, _ in rows)
    lines = [f"{k:<{width}}  {v}" + (f"   <-- {flags[k]}" if k in flags else "") for k, v in rows]
    lines.append(f"needs attention: {len(flags)} row(s) marked <-- (see docs/outputs.md)" if flags
                 else "nothing needs attention: no collision, red-light violation, missed stop, negative gap "
                      "margin, override or fallback")
    return "\n".join(lines)


def network_rows(net: dict | None) -> list[tuple[str, str]]:
    """The network totals of all vehicles (``summary["network"]``, SUMO's tripinfo), as table rows."""
    if not net:
        return []
    return [("network vehicles", f"{net.get('vehicles')} ({net.get('unfinished')} still driving at the end)"),
            ("network fuel / CO2 (HBEFA4)", f"{_fmt(net.get('fuel_hbefa_g'), ' g', 1)} / {_fmt(net.get('co2_g'), ' g', 1)}"),
            ("non-bus trips finished", f"{net.get('nonbus_trips')} (+{net.get('nonbus_unfinished')} unfinished)"),
            ("non-bus travel time / time loss", f"{_fmt(net.get('nonbus_travel_time_s_mean'), ' s', 1)} / "
                                                f"{_fmt(net.get('nonbus_time_loss_s_mean'), ' s', 1)} (mean, finished trips)")]


def main(args) -> int:
    from ..studies.runner import run_one

    result = run_one(request(args), before_start=_say_before_start)
    out, sim = result.out_dir, result.sim
    if not args.quiet:
        for n in sim.notes:
            print(f"note: {n.splitlines()[0]}", file=sys.stderr)
        print(summary_table(sim.summary))
        from ..cosim.liveness import warnings

        for w in warnings(sim.summary):
            print(w)
        print(f"results: {out}/ ({', '.join(sorted(sim.files))}); {sim.steps} steps, "
              f"{sim.wall_s:.1f} s wall, loop {sim.loop_steps_per_s:.0f} steps/s")
    if args.plot:
        from ..studies.plots import plot_folder

        figs = plot_folder(out)
        print(f"figures: {figs.out_dir}/ ({', '.join(str(p.relative_to(figs.out_dir)) for p in figs.files)})")
    failure = sim.summary.get("failure")
    if failure:   # a collision is a hard failure of the run (its result files are complete)
        print(f"sumo-eacc run: error: the run failed: {failure}; results in {out}/", file=sys.stderr)
        return 1
    return 0


def _say_before_start(prep) -> None:
    """What the user should know before the run (``runner.run_one``'s ``before_start``): a non-bus
    --bus, an earlier run being replaced, the SUMO settings sumo-eacc chooses."""
    from .. import console
    from ..cosim import sumo_command

    r, scenario, out = prep.request, prep.scenario, prep.out_dir
    if prep.settings is not None and prep.settings.solver_mode == "realtime":
        from ..studies.runner import realtime_note

        console.say(f"note: {realtime_note(prep.settings)}")
    d = (scenario.vehicles or {}).get(r.bus) if r.bus else None
    if d is not None:
        vclasses = tuple(d.get("vclasses") or (d.get("vclass"),))
        if "bus" not in vclasses:
            from ..bus.params import BusParams

            mass = (r.bus_params or BusParams()).mass_kg
            console.warn(f"--bus {r.bus} is of vClass {'/'.join(str(c) for c in vclasses)}, not a bus: it is driven "
                         f"and its fuel counted as the {mass:.0f} kg city bus (--mass-kg to change) with the bus's "
                         "HBEFA4 emission class")
    if r.begin_s is not None:   # SUMO does not insert vehicles that depart before --begin
        def depart(vid):
            return float(((scenario.vehicles or {}).get(vid) or {}).get("depart", float("nan")))
        early = [b for b in scenario.bus_ids if depart(b) < r.begin_s]
        if early:
            raise InputError(f"--begin {r.begin_s:g}: bus {early[0]} departs at {depart(early[0]):g} s, before the "
                             "begin, and SUMO would not insert it")
        if scenario.lead_id and depart(scenario.lead_id) < r.begin_s:
            console.warn(f"--begin {r.begin_s:g}: the lead {scenario.lead_id} departs at "
                         f"{depart(scenario.lead_id):g} s and is not inserted by SUMO: the bus drives without it")
    if (out / "summary.json").is_file():
        console.say(f"note: {out}/ holds an earlier run; this run replaces it when it completes (until then, "
                     "and if it is interrupted, the earlier results stay complete)")
    peer = None
    if is_peer(r.controller):
        from ..cosim.peers import make_peer

        peer = make_peer(r.controller, bus_params=r.bus_params)
    until = r.until_s if r.until_s is not None else scenario.until_s
    cmd = sumo_command.build(scenario, until_s=until, seed=r.seed, begin_s=r.begin_s, gui=r.gui,
                             user_args=r.sumo_args, peer=peer, bus_ids=scenario.sumo_bus_ids(until),
                             outputs=r.sumo_outputs, output_format=r.sumo_output_format, out_dir=out,
                             show_warnings=r.sumo_warnings, network=r.network)
    cmd.cleanup()
    console.say(sumo_command.describe(cmd))
