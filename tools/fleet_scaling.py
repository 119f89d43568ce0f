#!/usr/bin/env python
"""Fleets in real time: wall time per controlled bus-step at 1, 10, 30 concurrently controlled
buses, on the real city (networks/berlin) and on city_grid, in process and with controller workers.

    python tools/fleet_scaling.py [--networks berlin,city_grid] [--sizes 1,10,30] [--workers 0,2]
                                  [--controller hmpc] [--horizon 8] [--until 240] [--out out/fleet_scaling]

For every network and fleet size n a SUMO input variant is generated into ``OUT/scenarios/``
(networks/ is never touched): the same network, lights, stops and background traffic, with n
buses that all depart in the first minute or two, every one controlled (``--buses all``):

* city_grid: bus0 of line L1 (its 5 stops) at t=0 and bus1 … bus<n-1> each on a ring of blocks
  (the outer ring or the centre block's, either direction) from its own start edge, one a second,
  without stops (so they solve every step): the grid's one line cannot hold 30 buses at once;
* berlin: the line-directions' flows with at least 3 stops (9 of the 12; 24 buses over 1200 s in
  the shipped network) made to emit n buses in all, bus i from flow i mod 9 (bus_100:0 first,
  then the longest routes), flow j from ``2 j`` s on, one every ``--berlin-period`` s (default 15).

Each (network, n, workers) is one run as ``sumo-eacc run`` makes it (``studies.runner``, the
deterministic default: no solver time limit), in its own process, one at a time, driven through
``CoSimulation.start/step/close/finish``; every ``step()`` (everything: SUMO's step, observe,
solve, supervise, apply, record) is timed by the wall clock and by the CPU time of the main
process and of each worker, and the trace says how many buses were controlled in it. Reported
per run, over the steps in which exactly n buses were controlled (all departed, none arrived):
the median wall time per step, per bus-step (= median step / n), the real-time factor (0.2 s /
median step; >= 1 keeps up with real time) and the ratio to the in-process run; the median CPU
time per step of the main process and of the busiest worker, and their sum per bus-step, what a
step would take on two cores of its own (the serial part, then the workers side by side); the
load average (``os.getloadavg``) before and after each run and the core count. On a shared
machine the wall times depend on the others' load: Linux's autogroup scheduler shares the cores
between sessions, so a run's workers share its session's part. The traces of runs that differ
only in ``--workers`` are compared (every column but the wall time ``solve_ms``): they must be
identical. Results: ``OUT/fleet_scaling.json``.
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import re
import shutil
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

NETWORKS = ("berlin", "city_grid")
#: berlin: the line-directions whose route has fewer stops end within about 3 minutes (245:0,
#: 142:0, 248:0: 75-170 s in a 30-bus run), too soon for a window with every bus on the road
BERLIN_MIN_STOPS = 3
STEP_S = 0.2


# ---- variants ---------------------------------------------------------------------------------
def _rewrite_toml(folder: Path, name: str, ids: list[str], drop_expect: bool, bus_line: str | None = None) -> None:
    out, skip = [], False
    for line in (folder / "scenario.toml").read_text().splitlines():
        if line.startswith("["):
            skip = drop_expect and line.strip() == "[expect]"
        if skip:
            continue
        if line.startswith("ids = "):
            line = "ids = [" + ", ".join(f'"{i}"' for i in ids) + "]"
        elif line.startswith("name = "):
            line = f'name = "{name}"'
        elif line.startswith("line = ") and bus_line is not None:
            line = f'line = "{bus_line}"'
        out.append(line)
    (folder / "scenario.toml").write_text("\n".join(out) + "\n")


#: city_grid's rings of blocks (edge ids), both directions: the outer ring through A0, D0, D3, A3 and
#: the inner ring around the centre block; every one of these edges is a bus's start edge
_RING_NODES = (["A0", "B0", "C0", "D0", "D1", "D2", "D3", "C3", "B3", "A3", "A2", "A1"], ["B1", "C1", "C2", "B2"])
#: a ring bus drives its ring until at least this far (m; 200 m blocks): it outlasts any run here
RING_ROUTE_M = 9600.0


def _rings() -> list[list[str]]:
    rings = []
    for nodes in _RING_NODES:
        for seq in (nodes, nodes[::-1]):
            rings.append([a + b for a, b in zip(seq, seq[1:] + seq[:1])])
    return rings


def ring_starts() -> list[list[str]]:
    """The ring routes of city_grid, one per start edge (32), interleaved over the four rings."""
    rings = _rings()
    out = []
    for k in range(max(len(r) for r in rings)):
        for r in rings:
            if k < len(r):
                rot = r[k:] + r[:k]
                out.append(rot * int(RING_ROUTE_M // (200.0 * len(r))))
    return out


def city_grid_variant(n: int, folder: Path) -> Path:
    """networks/city_grid with n controlled buses: bus0 of line L1 (its 5 stops, t=0), and
    bus1 … bus<n-1> each driving a ring of blocks from its own start edge (no stops), one
    departing every second: the one line of the 4x4 grid cannot hold 30 buses at once."""
    starts = ring_starts()
    if n - 1 > len(starts):
        raise SystemExit(f"city_grid: at most {len(starts) + 1} buses (one per ring start edge and bus0)")
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(REPO / "networks" / "city_grid", folder)
    rou = folder / "city_grid.rou.xml"
    tree = ET.parse(rou)
    root = tree.getroot()
    buses = [v for v in root.iter("vehicle") if v.get("line") == "L1"]
    template = copy.deepcopy(buses[0])
    pos = list(root).index(buses[0])
    for v in buses:
        root.remove(v)
    bus0 = copy.deepcopy(template)
    bus0.set("id", "bus0")
    bus0.set("depart", "0")
    new = [bus0]
    for i in range(1, n):
        v = ET.Element("vehicle", {"id": f"bus{i}", "type": template.get("type"), "line": f"ring{i}",
                                   "depart": f"{i:g}", "departPos": "base", "departSpeed": "0"})
        ET.SubElement(v, "route", {"edges": " ".join(starts[i - 1])})
        new.append(v)
    for k, v in enumerate(new):
        root.insert(pos + k, v)
    ET.indent(tree)
    tree.write(rou, encoding="UTF-8", xml_declaration=True)
    _rewrite_toml(folder, f"city_grid_{n}buses", [f"bus{i}" for i in range(n)], drop_expect=False, bus_line="")
    return folder


def berlin_variant(n: int, period_s: float, folder: Path) -> Path:
    """networks/berlin with its bus flows emitting n buses in all from t=0 (module doc)."""
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(REPO / "networks" / "berlin", folder)
    rou = folder / "berlin_pt.rou.xml"
    text = rou.read_text()
    tree = ET.ElementTree(ET.fromstring(text))
    root = tree.getroot()
    routes = {r.get("id"): (len(r.findall("stop")), len(r.get("edges", "").split())) for r in root.iter("route")}
    flows = [f for f in root.iter("flow") if routes.get(f.get("route"), (0, 0))[0] >= BERLIN_MIN_STOPS]
    flows.sort(key=lambda f: (f.get("id") != "bus_100:0", -routes[f.get("route")][1], f.get("id")))
    counts = [len(range(j, n, len(flows))) for j in range(len(flows))]
    for f in list(root.iter("flow")):
        if f not in flows:
            root.remove(f)
    for j, (f, c) in enumerate(zip(flows, counts)):
        if c == 0:
            root.remove(f)
            continue
        for k in ("end", "period", "number", "probability", "vehsPerHour"):
            f.attrib.pop(k, None)
        f.set("begin", f"{2 * j:g}")
        f.set("number", str(c))
        f.set("period", f"{period_s:g}")
    head = ('<?xml version="1.0" encoding="UTF-8"?>\n<!-- generated by tools/fleet_scaling.py from networks/berlin '
            f'(its bus flows made to emit {n} buses from t=0); networks/berlin/README.md says where the data '
            'come from -->\n')
    rou.write_text(head + ET.tostring(root, encoding="unicode") + "\n")
    _rewrite_toml(folder, f"berlin_{n}buses", [flows[0].get("id")], drop_expect=True)
    return folder


# ---- one measured run (in its own process) -------------------------------------------------------
def measure_one(cfg: dict) -> dict:
    """Run one variant through ``CoSimulation`` (start, step, close, finish: what ``run_simulation``
    does), timing every ``step()``: wall clock, this process's CPU, each worker's CPU."""
    import numpy as np

    from sumo_eacc import provenance
    from sumo_eacc.cosim.driver import CoSimulation
    from sumo_eacc.studies import runner

    req = runner.RunRequest(scenario=cfg["scenario"], controller=cfg["controller"], horizon=cfg["horizon"],
                            until_s=cfg["until_s"], buses="all", workers=cfg["workers"], out_dir=Path(cfg["out_dir"]),
                            command="tools/fleet_scaling.py")
    prep = runner.prepare(req)
    cs = CoSimulation(prep.scenario, prep.factory, runner.run_options(prep))
    steps: list[tuple] = []   # (time_s, wall_s, main_cpu_s, max worker cpu_s, sum worker cpu_s)
    load_before = os.getloadavg()
    t_run = time.perf_counter()
    try:
        cs.start()
        going = True
        while going:
            w0, c0 = time.perf_counter(), time.process_time()
            k0 = list(cs.pool.cpu_s) if cs.pool is not None else []
            going = cs.step()
            w1, c1 = time.perf_counter(), time.process_time()
            dk = [b - a for a, b in zip(k0, cs.pool.cpu_s)] if cs.pool is not None else [0.0]
            steps.append((round(float(cs.sim.simulation.getTime()), 3), w1 - w0, c1 - c0, max(dk), sum(dk)))
        cs._check_departed()
    finally:
        cs.close()
    res = cs.finish()
    wall = time.perf_counter() - t_run
    load_after = os.getloadavg()
    tr = res.trace
    bus = tr[tr["role"] == "bus"]
    active = bus.groupby(bus["time_s"].round(3)).size().to_dict()
    n = int(cfg["n"])
    full = np.array([x[1:] for x in steps if active.get(x[0]) == n]).reshape(-1, 4)
    med = lambda col: float(np.median(full[:, col])) * 1000.0 if len(full) else None  # noqa: E731
    solve = bus["solve_ms"].dropna()
    s = res.summary
    step_ms = med(0)
    # on two cores of its own the step would take its serial part (this process: SUMO, observe,
    # supervise, record, messages) plus the busiest worker (the workers solve side by side)
    dedicated = (float(np.median(full[:, 1] + full[:, 2])) * 1000.0) if len(full) else None
    return {**{k: cfg[k] for k in ("network", "n", "workers", "controller", "horizon", "until_s")},
            "steps": res.steps, "bus_steps": int(len(bus)), "max_active": int(max(active.values(), default=0)),
            "full_steps": int(len(full)),
            "median_step_ms": step_ms,
            "median_ms_per_bus_step": step_ms / n if step_ms is not None else None,
            "realtime_factor": 1000.0 * STEP_S / step_ms if step_ms else None,
            "median_main_cpu_ms": med(1), "median_worker_cpu_max_ms": med(2), "median_worker_cpu_sum_ms": med(3),
            "dedicated_2core_step_ms": dedicated,
            "dedicated_2core_ms_per_bus_step": dedicated / n if dedicated is not None else None,
            "solve_ms_median": float(solve.median()) if len(solve) else None,
            "run_wall_s": wall, "load_avg_before": [round(x, 2) for x in load_before],
            "load_avg_after": [round(x, 2) for x in load_after],
            "fallbacks": (s.get("fallbacks") or {}).get("total"), "collisions": s.get("collisions"),
            "run_dir": cfg["out_dir"], "machine": provenance.machine_info()}


def traces_identical(a: Path, b: Path) -> bool:
    import pandas as pd

    ta, tb = pd.read_parquet(a / "trace.parquet"), pd.read_parquet(b / "trace.parquet")
    cols = [c for c in ta.columns if c != "solve_ms"]
    return list(ta.columns) == list(tb.columns) and ta[cols].equals(tb[cols])


# ---- the table ----------------------------------------------------------------------------------
def _fmt(v, nd=1):
    return "n/a" if v is None else f"{v:.{nd}f}"


def table(rows: list[dict]) -> str:
    base = {(r["network"], r["n"]): r for r in rows if r["workers"] in (0, 1)}
    lines = [f"{'network':<10} {'buses':>5} {'workers':>7} {'steps':>6} {'ms/step':>8} {'ms/bus-step':>11} "
             f"{'RT factor':>9} {'vs w0':>6} {'CPU main':>8} {'CPU wkr max':>11} {'2-core est':>10} "
             f"{'solve med':>9} {'load 1min before/after':>23}"]
    for r in rows:
        b = base.get((r["network"], r["n"]))
        ratio = (b["median_step_ms"] / r["median_step_ms"]
                 if b is not None and b.get("median_step_ms") and r.get("median_step_ms") else None)
        lines.append(f"{r['network']:<10} {r['n']:>5} {r['workers']:>7} {r['full_steps']:>6} "
                     f"{_fmt(r['median_step_ms']):>8} {_fmt(r['median_ms_per_bus_step'], 2):>11} "
                     f"{_fmt(r['realtime_factor'], 2):>9} {_fmt(ratio, 2):>6} {_fmt(r['median_main_cpu_ms']):>8} "
                     f"{_fmt(r['median_worker_cpu_max_ms']):>11} {_fmt(r['dedicated_2core_ms_per_bus_step'], 2):>10} "
                     f"{_fmt(r['solve_ms_median']):>9} "
                     f"{r['load_avg_before'][0]:>11.2f}/{r['load_avg_after'][0]:<11.2f}")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--networks", default=",".join(NETWORKS), help="berlin and/or city_grid (default both)")
    ap.add_argument("--sizes", default="1,10,30", help="concurrently controlled buses (default 1,10,30)")
    ap.add_argument("--workers", default="0,2", help="worker counts to compare (default 0,2; 0 = in process)")
    ap.add_argument("--controller", default="hmpc", choices=("hmpc", "baseline"))
    ap.add_argument("--horizon", type=int, default=8, help="MPC horizon N (default 8)")
    ap.add_argument("--until", type=float, default=240.0, help="simulated seconds per run (default 240)")
    ap.add_argument("--berlin-period", type=float, default=15.0, help="berlin: period of each flow in s (default 15)")
    ap.add_argument("--out", default="out/fleet_scaling", help="output folder")
    ap.add_argument("--one", default=None, help=argparse.SUPPRESS)   # a measured run (child process)
    args = ap.parse_args(argv)
    if args.one is not None:
        print(json.dumps(measure_one(json.loads(args.one))))
        return 0
    try:
        nets = [x for x in args.networks.split(",") if x]
        sizes = [int(x) for x in args.sizes.split(",") if x.strip()]
        workers = [int(x) for x in args.workers.split(",") if x.strip()]
    except ValueError:
        ap.error("--sizes and --workers are comma-separated integers")
    if any(x not in NETWORKS for x in nets) or not sizes or min(sizes) < 1 or max(sizes) > 60 \
            or not workers or min(workers) < 0:
        ap.error(f"--networks from {', '.join(NETWORKS)}; --sizes in [1, 60]; --workers >= 0")
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    rows, identical = [], []
    for net in nets:
        for n in sizes:
            folder = out / "scenarios" / f"{net}_n{n}"
            scen = (berlin_variant(n, args.berlin_period, folder) if net == "berlin"
                    else city_grid_variant(n, folder))
            dirs = {}
            for k in workers:
                run_dir = out / "runs" / f"{net}_n{n}_w{k}"
                cfg = {"network": net, "n": n, "workers": k, "controller": args.controller, "horizon": args.horizon,
                       "until_s": args.until, "scenario": str(scen), "out_dir": str(run_dir)}
                proc = subprocess.run([sys.executable, __file__, "--one", json.dumps(cfg)], cwd=REPO,
                                      capture_output=True, text=True)
                if proc.returncode != 0:
                    err = (proc.stderr.strip().splitlines() or ["?"])[-1]
                    raise SystemExit(f"{net} n={n} workers={k} failed: {err}")
                row = json.loads(proc.stdout.strip().splitlines()[-1])
                rows.append(row)
                dirs[k] = run_dir
                print(f"{net} n={n} workers={k}: {row['full_steps']} steps with {n} buses, median "
                      f"{_fmt(row['median_step_ms'])} ms/step = {_fmt(row['median_ms_per_bus_step'], 2)} ms per "
                      f"bus-step, RT factor {_fmt(row['realtime_factor'], 2)} (max active {row['max_active']}; "
                      f"load {row['load_avg_before'][0]:.2f} -> {row['load_avg_after'][0]:.2f})",
                      file=sys.stderr, flush=True)
            ks = sorted(dirs)
            for k in ks[1:]:
                same = traces_identical(dirs[ks[0]], dirs[k])
                identical.append({"network": net, "n": n, "workers": [ks[0], k], "trace_identical": same})
                if not same:
                    print(f"WARNING: {net} n={n}: the trace with --workers {k} differs from --workers {ks[0]}",
                          file=sys.stderr)
    from sumo_eacc import provenance

    doc = {"args": {k: v for k, v in vars(args).items() if k != "one"}, "rows": rows, "identical": identical,
           "machine": provenance.machine_info(), "versions": provenance.versions(with_solvers=False),
           "definition": "median wall time of the steps with exactly n controlled buses (observe, solve, "
                         "supervise, apply, record, SUMO step); per bus-step = / n; RT factor = 200 ms / median step; "
                         "CPU main / CPU wkr max = median CPU time per step of the main process / of the busiest "
                         "worker; 2-core est = median of (main CPU + busiest worker CPU) per step / n: the wall "
                         "time per bus-step on two cores of its own (the serial part plus the workers side by side)"}
    provenance.write_json(out / "fleet_scaling.json", doc)
    print(f"fleet scaling: {args.controller} N={args.horizon}, {args.until:g} s simulated per run, "
          f"{os.cpu_count()} logical CPUs, load average now {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    print(table(rows))
    for d in identical:
        print(f"{d['network']} n={d['n']}: trace workers {d['workers'][0]} vs {d['workers'][1]} "
              f"{'identical' if d['trace_identical'] else 'DIFFERENT'} (all columns but solve_ms)")
    print(f"results: {out / 'fleet_scaling.json'}")
    return 0 if all(d["trace_identical"] for d in identical) else 1


if __name__ == "__main__":
    sys.exit(main())
