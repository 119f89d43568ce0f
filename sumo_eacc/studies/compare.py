"""Several controllers on one scenario: each run in its own ``sumo-eacc run`` process, a table
per controller (Markdown + CSV) and the plots (space-time with lights, speed, fuel rate).

The runs are ``studies.runs`` (``RunSpec``, ``execute_runs``: one ``sumo-eacc run`` process per
run, finished runs reused when their spec and code digest match).

Table columns (per controller, fleet totals of its buses)
---------------------------------------------------------
fuel (engine model) g, fuel HBEFA4 g, L/100 km, distance, trip time, stops at red, engine-off
time, RMS jerk (from the trace: d(accel)/dt of each bus, RMS over all its steps), collisions,
red-light violations, bus stops missed, emergency brakes, min gap margin (m, the smallest gap minus
the safe gap d_s), SUMO overrides, fallbacks, solve ms (median/p95/max), route covered (%), stalled
time (s), needs attention (the rows ``sumo-eacc run``'s summary marks ``<--``, ``studies.attention``), savings % of the engine-model fuel per km against
``--reference`` (``studies.savings.fuel_savings_pct``: only between runs whose every bus completed
its route; otherwise the cell says ``n/a (<reason>)`` and ``savings_note`` has the reason).

Beside it (``studies.network``): the network totals of all vehicles per controller
(``network.*``, SUMO's tripinfo: HBEFA4 fuel and CO2, non-bus trips, travel time, time loss) and,
when the ``sumo`` peer is among the controllers, each bus's arrival delay at its stops against the
``sumo`` peer's same bus (``schedule_delay_s_mean`` / ``_max``; per bus and stop in compare.json).
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

from ..errors import InputError
from ..provenance import atomic_write, versions, versions_line, write_json
from .attention import attention
from .registry import CONTROLLERS, PEERS  # the one registry of controller names (peers: SUMO drives)
from .runs import Runner, RunSpec, execute_runs
from ..cosim.trip_time import PART_LABELS
from .network import network_columns, schedule_columns, schedule_delays, trip_time_against
from .savings import decompose, fuel_savings_pct, incomplete_reason


def parse_controllers(text: str) -> list[str]:
    items = [c.strip().lower() for c in str(text).split(",") if c.strip()]
    if not items:
        raise InputError("--controllers needs at least one controller")
    for c in items:
        if c not in CONTROLLERS:
            raise InputError(f"unknown controller {c!r}; choose from {', '.join(CONTROLLERS)}")
    if len(set(items)) != len(items):
        raise InputError("--controllers lists a controller twice")
    return items


def default_reference(controllers: list[str]) -> str:
    """The controller savings are relative to when none is named: SUMO's own driver ``sumo`` when it
    is compared (savings then read as what the MPCs save over a human-like driver), else the
    ``baseline`` MPC, else the first controller."""
    return next((c for c in ("sumo", "baseline") if c in controllers), controllers[0])


def _num(x, nd=1):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    if isinstance(x, float):
        text = f"{x:.{nd}f}"
        return text[1:] if text.startswith("-") and not text.strip("-0.") else text   # no "-0.00"
    return str(x)


def controller_row(name: str, summary: dict, trace=None) -> dict:
    """One table row from a run's summary (and its trace for the RMS jerk)."""
    from .plots import rms_jerk

    jerk = None
    if trace is not None and len(trace):
        buses = trace[trace["role"] == "bus"]
        vals = []
        for _, df in buses.groupby("vehicle_id", sort=False):
            j = rms_jerk(df.sort_values("time_s"))
            if j is not None:
                vals.append((j, len(df)))
        if vals:
            jerk = math.sqrt(sum(j * j * n for j, n in vals) / sum(n for _, n in vals))
    sm = summary.get("solve_ms") or {}
    return {
        "controller": name,
        "fuel_g": summary.get("fuel_g"),
        "fuel_hbefa_g": summary.get("fuel_hbefa_g"),
        "fuel_l_per_100km": summary.get("fuel_l_per_100km"),
        "distance_km": summary.get("distance_km"),
        "trip_time_s": summary.get("trip_time_s"),
        "stops_at_red": summary.get("stops_at_red"),
        "engine_off_time_s": summary.get("engine_off_time_s"),
        "rms_jerk_mps3": jerk,
        "collisions": summary.get("collisions"),
        "red_light_violations": summary.get("red_light_violations"),
        "bus_stops_missed": summary.get("bus_stops_missed"),
        "emergency_brakes": summary.get("emergency_brakes"),
        "min_gap_margin_m": summary.get("min_gap_margin_m"),
        "sumo_overrides": summary.get("sumo_overrides"),
        "needs_attention": "; ".join(attention(summary)),   # "" = nothing; the run summary's <-- rows
        "fallbacks": (summary.get("fallbacks") or {}).get("total"),
        "solve_ms_median": sm.get("median"),
        "solve_ms_p95": sm.get("p95"),
        "solve_ms_max": sm.get("max"),
        "n_buses": summary.get("n_buses"),
        "route_completed": summary.get("route_completed"),
        "route_fraction": summary.get("route_fraction"),
        "route_pct": summary["route_fraction"] * 100.0 if summary.get("route_fraction") is not None else None,
        "arrival_s": summary.get("arrival_s"),
        "stalled_s": summary.get("stalled_s"),
        "bus_stops_served": summary.get("bus_stops_served"),
        "bus_stops_planned": summary.get("bus_stops_planned"),
        "route_note": incomplete_reason(summary),
        "start_stop": summary.get("start_stop"),
        "fuel_cutoff": summary.get("fuel_cutoff"),
        "engine_restarts": summary.get("engine_restarts"),
        "engine_off_traction_steps": summary.get("engine_off_traction_steps"),
        "engine_off_steps": summary.get("engine_off_steps"),
        "fuel_parts_g": summary.get("fuel_parts_g"),
        **network_columns(summary),
    }


TABLE_COLUMNS = [
    ("controller", "controller", None),
    ("fuel_g", "fuel [g]", 1),
    ("fuel_hbefa_g", "fuel HBEFA4 [g]", 1),
    ("fuel_l_per_100km", "L/100 km", 1),
    ("savings_pct", "savings [%]", 2),
    ("savings_hbefa_pct", "savings HBEFA4 [%]", 2),
    ("distance_km", "distance [km]", 3),
    ("route_pct", "route [%]", 1),
    ("stalled_s", "stalled [s]", 1),
    ("trip_time_s", "trip time [s] (longest bus)", 1),
    ("stops_at_red", "stops at red", None),
    ("engine_off_time_s", "engine off [s]", 1),
    ("rms_jerk_mps3", "RMS jerk [m/s³]", 3),
    ("collisions", "collisions", None),
    ("red_light_violations", "red-light viol.", None),
    ("bus_stops_missed", "stops missed", None),
    ("emergency_brakes", "emerg. brakes", None),
    ("min_gap_margin_m", "min gap margin [m]", 2),
    ("sumo_overrides", "SUMO overrides", None),
    ("fallbacks", "fallbacks", None),
    ("solve_ms_median", "solve median [ms]", 1),
    ("solve_ms_p95", "solve p95 [ms]", 1),
    ("solve_ms_max", "solve max [ms]", 1),
    ("needs_attention", "needs attention", None),
]


NETWORK_TABLE_COLUMNS = [
    ("controller", "controller", None),
    ("network.vehicles", "vehicles", None),
    ("network.unfinished", "still driving at the end", None),
    ("network.fuel_hbefa_g", "network fuel HBEFA4 [g]", 1),
    ("network.co2_g", "network CO2 [g]", 1),
    ("network.buses_fuel_hbefa_g", "of it buses [g]", 1),
    ("network.nonbus_trips", "non-bus trips finished", None),
    ("network.nonbus_unfinished", "non-bus unfinished", None),
    ("network.nonbus_travel_time_s_mean", "non-bus travel time [s]", 1),
    ("network.nonbus_time_loss_s_mean", "non-bus time loss [s]", 1),
    ("network.nonbus_time_loss_s_total", "non-bus time loss, all [veh·s]", 1),
]
SCHEDULE_TABLE_COLUMNS = [("controller", "controller", None), ("schedule_stops_matched", "stops matched", None),
                          ("schedule_delay_s_mean", "arrival delay mean [s]", 1),
                          ("schedule_delay_s_max", "arrival delay max [s]", 1)]
#: the peer the schedule delays are measured against
SCHEDULE_PEER = "sumo"


#: compare.csv: the bus table, the network totals and the schedule delays
CSV_COLUMNS = TABLE_COLUMNS + NETWORK_TABLE_COLUMNS[1:] + SCHEDULE_TABLE_COLUMNS[1:]


def add_schedule(rows: list[dict], summaries: dict[str, dict]) -> None:
    """Each row's arrival delays at the stops against the ``sumo`` peer's same buses (None when
    the peer is not among the controllers); the per-bus, per-stop detail in ``schedule``."""
    peer = summaries.get(SCHEDULE_PEER)
    for r in rows:
        mine = summaries.get(r["controller"])
        r.update(schedule_columns(peer, mine))
        r["schedule"] = schedule_delays(peer, mine) if peer and mine else None
        r["trip_time_vs_peer"] = trip_time_against(peer, mine) if peer and mine else None


def schedule_markdown(rows: list[dict]) -> list[str]:
    """The schedule adherence section: per controller and per bus against the ``sumo`` peer."""
    have = [r for r in rows if r.get("schedule") and r["controller"] != SCHEDULE_PEER]
    if not have:
        return []
    L = [f"Schedule adherence: arrival at each stop served minus the `{SCHEDULE_PEER}` peer's same bus at the same "
         "stop (s; positive = later; stops served in one run only are not compared):", "",
         markdown_table(have, SCHEDULE_TABLE_COLUMNS), "",
         "| controller | bus | stops matched | arrival delay mean [s] | max [s] | departure delay mean [s] |",
         "|---|---|---:|---:|---:|---:|"]
    for r in have:
        for b in r["schedule"]["buses"]:
            dep = [s["departure_delay_s"] for s in b["stops"] if s["departure_delay_s"] is not None]
            L.append(f"| {r['controller']} | {b['vehicle_id']} | {b['stops_matched']} | {_num(b['delay_s_mean'])} | "
                     f"{_num(b['delay_s_max'])} | {_num(sum(dep) / len(dep)) if dep else 'n/a'} |")
    return L + [""]


TRIP_TIME_PARTS = tuple(PART_LABELS.items())   # (part, column heading), cosim.trip_time


def trip_time_markdown(rows: list[dict]) -> list[str]:
    """Each bus's trip time against the ``sumo`` peer's same bus, and where the difference goes
    (``studies.network.trip_time_against``, the parts of ``cosim.trip_time``)."""
    have = [r for r in rows if r.get("trip_time_vs_peer") and r["controller"] != SCHEDULE_PEER]
    if not have:
        return []
    L = [f"Trip time against the `{SCHEDULE_PEER}` peer's same bus, and where the difference goes (s; positive = "
         "longer than the peer; the parts sum to the difference; docs/outputs.md, `trip_time_budget_s`):", "",
         "| controller | bus | trip [s] | peer [s] | difference | " + " | ".join(h for _, h in TRIP_TIME_PARTS)
         + " | red lights the peer passed without standing | red lights this bus passed, the peer stood at |",
         "|---|---|---:|---:|---:|" + "---:|" * len(TRIP_TIME_PARTS) + "---|---|"]
    for r in have:
        for b in r["trip_time_vs_peer"]["buses"]:
            if b["delta_s"] is None:
                L.append(f"| {r['controller']} | {b['vehicle_id']} | {_num(b['trip_time_s'])} | "
                         f"{_num(b['peer_trip_time_s'])} | n/a (route not completed) |" + " |" * (len(TRIP_TIME_PARTS) + 2))
                continue
            red = ", ".join(f"{k} {v:.1f} s" for k, v in b["red_passed_by_peer"].items()) or "none"
            mine = ", ".join(f"{k} {v:.1f} s" for k, v in (b.get("red_passed_by_me") or {}).items()) or "none"
            L.append(f"| {r['controller']} | {b['vehicle_id']} | {_num(b['trip_time_s'])} | {_num(b['peer_trip_time_s'])} | "
                     f"{b['delta_s']:+.1f} s ({b['delta_pct']:+.1f} %) | "
                     + " | ".join(f"{b['parts_delta_s'][k]:+.1f}" for k, _ in TRIP_TIME_PARTS) + f" | {red} | {mine} |")
    return L + [""]


def network_markdown(rows: list[dict]) -> list[str]:
    """The network totals of all vehicles per controller (SUMO's tripinfo, ``cosim.network``)."""
    if not any(r.get("network.vehicles") is not None for r in rows):
        return []
    return ["Network, all vehicles (SUMO's tripinfo and HBEFA4 emissions device, the same for every controller; "
            "travel time and time loss are means over the non-bus trips that finished before the end, the "
            "unfinished ones are counted apart; see docs/outputs.md):", "",
            markdown_table(rows, NETWORK_TABLE_COLUMNS), ""]


def add_savings(rows: list[dict], reference: str) -> None:
    """``savings_pct`` / ``savings_hbefa_pct`` per km against the reference row, None (with the
    reason in ``savings_note``) unless both runs completed their routes."""
    ref = next((r for r in rows if r["controller"] == reference), None)
    for r in rows:
        if ref is None:
            r["savings_pct"] = r["savings_hbefa_pct"] = None
            r["savings_note"] = f"reference {reference} has no result"
            continue
        sv = fuel_savings_pct(ref, r, base_name=reference, other_name=r["controller"])
        hb = fuel_savings_pct(ref, r, fuel_key="fuel_hbefa_g", base_name=reference, other_name=r["controller"])
        r["savings_pct"], r["savings_hbefa_pct"], r["savings_note"] = sv.pct, hb.pct, sv.reason
        r["decomposition"] = decompose(ref, r, base_name=reference, other_name=r["controller"]) if r is not ref else None


DECOMPOSITION_COLUMNS = [("standstill_engine_off_g", "standstill engine off"), ("glide_g", "glide (engine off)"),
                         ("coast_to_stop_g", "coast to stop (engine off)"), ("speed_profile_g", "speed profile (engines on)"),
                         ("restart_g", "restarts"), ("total_g", "total")]


def decomposition_markdown(rows: list[dict], reference: str) -> list[str]:
    """The savings decomposition table (g on the reference's distance, and percentage points)."""
    have = [r for r in rows if r.get("decomposition") and r["decomposition"].get("pp")]
    if not have:
        return []
    L = [f"Where the savings against **{reference}** come from (g on {reference}'s distance, percentage points; "
         "the parts sum to the total; one fuel accounting for every run: "
         f"start-stop {have[0].get('start_stop') or 'off'}, fuel cut-off {have[0].get('fuel_cutoff') or 'none'}):", "",
         "| controller | " + " | ".join(h for _, h in DECOMPOSITION_COLUMNS) + " | savings HBEFA4 |",
         "|---|" + "---:|" * (len(DECOMPOSITION_COLUMNS) + 1)]
    for r in have:
        d = r["decomposition"]
        cells = [f"{d[k]:+.1f} g ({d['pp'][k]:+.2f} pp)" for k, _ in DECOMPOSITION_COLUMNS]
        hb = r.get("savings_hbefa_pct")
        L.append(f"| {r['controller']} | " + " | ".join(cells) + f" | {'n/a' if hb is None else f'{hb:+.2f} %'} |")
    return L + [""]


def _cell(r: dict, key: str, nd) -> str:
    v = r.get(key)
    if key == "savings_pct" and v is None and r.get("savings_note"):
        return f"n/a ({r['savings_note']})"
    if key == "needs_attention" and v is not None:
        return f"<-- {v}" if v else "no"
    if v is None:
        return "n/a"
    return str(v) if nd is None else _num(v, nd)


def markdown_table(rows: list[dict], columns=TABLE_COLUMNS) -> str:
    head = "| " + " | ".join(c[1] for c in columns) + " |"
    sep = "|" + "|".join("---" if i == 0 else "---:" for i in range(len(columns))) + "|"
    lines = [head, sep]
    for r in rows:
        lines.append("| " + " | ".join(_cell(r, k, nd).replace("|", "/") for k, _, nd in columns) + " |")
    return "\n".join(lines)


def csv_text(rows: list[dict], columns=TABLE_COLUMNS) -> str:
    buf = io.StringIO()
    w = csv.writer(buf)
    keys = [c[0] for c in columns] + (["savings_note"] if any("savings_note" in r for r in rows) else [])
    w.writerow(keys)
    for r in rows:
        w.writerow(["" if r.get(k) is None else r.get(k) for k in keys])
    return buf.getvalue()


def compare_plots(traces: dict[str, object], scenario, out_dir: Path, title: str) -> tuple[list[Path], list[str]]:
    """Space-time diagram with lights, speed, fuel rate for traces {label: trace DataFrame}."""
    from . import plots

    series: dict = {}
    lead = None
    for label, tr in traces.items():
        buses = tr[tr["role"] == "bus"]
        for vid in dict.fromkeys(buses["vehicle_id"]):
            lab = label if buses["vehicle_id"].nunique() == 1 else f"{label} {vid}"
            series[lab] = plots.vehicle_trace(tr, vehicle_id=vid)
        if lead is None and (tr["role"] == "lead").any():
            lead = plots.vehicle_trace(tr, "lead")
    files, notes = [], []
    if not series:
        return files, ["no bus rows in any trace: no plots"]
    first = next(iter(series.values()))
    t1 = max(float(s["time_s"].max()) for s in series.values())
    t0 = min(float(s["time_s"].min()) for s in series.values())
    lights = plots.light_schedules(first, scenario.net_file, scenario.additional_files, t0, t1)
    stops = plots.bus_stop_marks(first, scenario.additional_files)
    st_series = dict(series)
    if lead is not None:
        st_series["lead"] = lead
    zoom = [ls.tls_id for ls in lights[-2:]]
    r = plots.plot_space_time(st_series, lights, stops, out_dir / "space_time.png", zoom=zoom,
                              title=f"{title}: space-time diagram with signal phases and bus stops")
    files.append(r.path)
    notes += r.notes
    files.append(plots.plot_speed(st_series, out_dir / "speed.png", title=f"{title}: speed").path)
    files.append(plots.plot_fuel_rate(series, out_dir / "fuel_rate.png",
                                      title=f"{title}: fuel rate (bus engine model)").path)
    return files, notes


def run_compare(scenario_arg: str, controllers: list[str], out_dir: Path, horizon: int | None = None,
                reference: str | None = None, until_s: float | None = None, solver: str | None = None,
                prediction: str | None = None, workers: int = 2, runner: Runner | None = None,
                log=None, start_stop: str | None = None, buses: str | None = None, seed: int = 42,
                drive: str | None = None) -> dict:
    """Run (or reuse) every controller, write ``compare.md``, ``compare.csv``, ``compare.json``
    and the plots into ``out_dir``; returns the compare.json content."""
    from ..cosim.record import read_trace
    from ..scenario import load_scenario

    scenario = load_scenario(scenario_arg)
    reference = reference or default_reference(controllers)
    if reference not in controllers:
        raise InputError(f"--reference {reference!r} is not among --controllers {','.join(controllers)}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)   # the input is valid: an unwritable folder fails now, not in a run
    specs = []
    for c in controllers:
        mpc = c not in PEERS
        specs.append(RunSpec(name=c, scenario=str(scenario.source), controller=c, horizon=horizon if mpc else None,
                             prediction=prediction if mpc else None, solver=solver if mpc else None,
                             until_s=until_s, start_stop=start_stop, buses=buses, seed=seed,
                             drive=drive if mpc else None, purpose=f"{scenario.name} / {c}"))
    outcomes = execute_runs(specs, out_dir / "runs", workers=workers, runner=runner, log=log)
    rows, traces, failed, summaries = [], {}, [], {}
    for s in specs:
        o = outcomes.get(s.name)
        if o is None or o.status == "failed":
            failed.append({"controller": s.name, "error": o.error if o else "not run"})
            continue
        tr = None
        for name in ("trace.parquet", "trace.csv"):
            if (o.out_dir / name).is_file():
                tr = read_trace(o.out_dir / name)
                break
        if tr is not None:
            traces[s.name] = tr
        rows.append(controller_row(s.name, o.summary, tr))
        summaries[s.name] = o.summary
    add_savings(rows, reference)
    add_schedule(rows, summaries)
    from .plots import data_note

    dnotes = sorted({n for o in outcomes.values() if o.summary for n in [data_note(o.summary)] if n})
    title = scenario.name + (f" ({'; '.join(dnotes)})" if dnotes else "")   # what the runs really used
    files, notes = compare_plots(traces, scenario, out_dir, title) if traces else ([], [])
    prov = versions(with_solvers=True)   # of this process: reused runs have the same code digest
    md = [f"# {scenario.name}: {', '.join(controllers)}", "",
          f"Scenario `{scenario.source}`; until {until_s if until_s is not None else scenario.until_s:g} s; "
          f"horizon {horizon or 'default (8)'}; driving style of the MPCs {drive or 'eco (default)'}; "
          f"seed {seed}; buses {buses or 'of the scenario'}; "
          f"savings relative to **{reference}** "
          "(engine-model fuel per km; HBEFA4 = SUMO's own fuel model on the same trace), computed only "
          "between runs whose every bus completed its route.", "",
          f"Versions: {versions_line(prov)} (each run's own in its summary.json).", "",
          markdown_table(rows), ""]
    md += decomposition_markdown(rows, reference)
    md += network_markdown(rows) + schedule_markdown(rows) + trip_time_markdown(rows)
    if dnotes:   # said where the numbers are, not only in notes.txt
        md[2:2] = [f"**Reference data missing — {'; '.join(dnotes)}.** Fuel and the lead's driving are not the "
                   "data folder's (set SUMO_EACC_DATA or provide ../shared/data).", ""]
    incomplete = [r for r in rows if r.get("route_note")]
    if incomplete:
        md += ["Runs that did not complete their route (no savings against or from them):", ""]
        md += [f"- {r['controller']}: {r['route_note']}" for r in incomplete] + [""]
    stalled = [r for r in rows if (r.get("stalled_s") or 0) > 0]
    if stalled:
        md += ["Runs with buses standing still with nothing to wait for (`stalled_s`, see docs/outputs.md): "
               + ", ".join(f"{r['controller']} {r['stalled_s']:.1f} s" for r in stalled), ""]
    if failed:
        md += ["Failed runs:", ""] + [f"- {f['controller']}: {f['error']}" for f in failed] + [""]
    md += ["RMS jerk from the trace (d accel / dt per 0.2 s step). Fuel and distance are fleet totals of "
           "the scenario's buses; trip time is the longest bus trip (truncated at --until).", ""]
    md += [f"![{p.stem}]({p.name})" for p in files] + [""]
    md += [f"- note: {n}" for n in notes]
    atomic_write(out_dir / "compare.md", "\n".join(md) + "\n")
    atomic_write(out_dir / "compare.csv", csv_text(rows, CSV_COLUMNS))
    result = {"scenario": scenario.name, "controllers": controllers, "reference": reference,
              "horizon": horizon, "drive": drive, "until_s": until_s, "seed": seed, "buses": buses, "rows": rows,
              "failed": failed,
              "runs": {s.name: str(outcomes[s.name].out_dir) for s in specs if s.name in outcomes},
              "figures": [p.name for p in files], "notes": notes, "versions": prov}
    write_json(out_dir / "compare.json", result, default=str)
    return result
