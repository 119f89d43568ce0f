#!/usr/bin/env python
"""How the per-step cost grows with the number of controlled buses (city_grid, line L1).

    python tools/fleet_scaling.py [--controller baseline] [--sizes 1,3,10] [--until 150]
                                  [--headway 12] [--out out/fleet_scaling]

For every fleet size n a variant of ``networks/city_grid`` is generated into ``OUT/scenarios/n<n>``
(networks/ is not touched): the same network, lights, stops and background traffic, and n buses
``bus0 … bus<n-1>`` of line L1 departing every ``--headway`` seconds, all controlled
(``--buses all``). Each variant is run twice, each run in a fresh process through the sweep
machinery (``sumo_eacc.studies.sweep.execute_run``), one run at a time so runs do not compete:

* with ``--controller`` (baseline or hmpc), and
* with ``sumo`` (SUMO drives, the driver still observes and logs every bus) — the cost of SUMO,
  observation and recording without any controller.

Reported per size: loop wall time per simulation step, per bus-step (a bus-step = one
controlled bus in one 0.2 s step; bus-steps / steps = mean active buses), the marginal
controller cost per bus-step (controller run minus sumo run), and the median solve time.
"""

from __future__ import annotations

import argparse
import copy
import json
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from sumo_eacc.studies import sweep  # noqa: E402

SOURCE = REPO / "networks" / "city_grid"


def make_variant(n: int, headway_s: float, folder: Path) -> Path:
    """networks/city_grid with n buses of line L1 (bus0 at t=0, then every headway_s)."""
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(SOURCE, folder)
    rou = folder / "city_grid.rou.xml"
    tree = ET.parse(rou)
    root = tree.getroot()
    buses = [v for v in root.iter("vehicle") if v.get("line") == "L1"]
    template = copy.deepcopy(buses[0])
    pos = list(root).index(buses[0])
    for v in buses:
        root.remove(v)
    for i in range(n):
        v = copy.deepcopy(template)
        v.set("id", f"bus{i}")
        v.set("depart", f"{i * headway_s:g}")
        root.insert(pos + i, v)
    ET.indent(tree)
    tree.write(rou, encoding="UTF-8", xml_declaration=True)
    toml = folder / "scenario.toml"
    lines = []
    for line in toml.read_text().splitlines():
        if line.startswith("ids = "):
            line = "ids = [" + ", ".join(f'"bus{i}"' for i in range(n)) + "]"
        elif line.startswith("name = "):
            line = f'name = "city_grid_{n}buses"'
        lines.append(line)
    toml.write_text("\n".join(lines) + "\n")
    return folder


def measure(out: Path, scenario: Path, controller: str, until: float, horizon: int | None) -> dict:
    cfg = sweep.canonical({"scenario": str(scenario), "controller": controller, "until_s": float(until),
                           "buses": "all", "horizon": horizon})
    rid = sweep.run_id(cfg)
    res = sweep.execute_run({"run_id": rid, "config": cfg, "scenario_path": str(scenario),
                             "out_dir": str(out), "study": "fleet_scaling", "timeout_s": None})
    if res["status"] != "ok":
        raise SystemExit(f"{controller} on {scenario.name} failed: {res.get('error')}")
    run_dir = out / "runs" / rid
    meta = json.loads((run_dir / "run.json").read_text())
    import pandas as pd

    tr = pd.read_parquet(run_dir / "trace.parquet", columns=["role", "vehicle_id", "solve_ms"])
    bus = tr[tr["role"] == "bus"]
    steps = int(meta["steps"])
    loop_s = steps / meta["loop_steps_per_s"]
    solve = bus["solve_ms"].dropna()
    return {"controller": controller, "run_id": rid, "steps": steps, "bus_steps": len(bus),
            "buses": int(bus["vehicle_id"].nunique()), "mean_active": len(bus) / steps,
            "loop_s": loop_s, "loop_ms_per_step": 1000 * loop_s / steps,
            "loop_ms_per_bus_step": 1000 * loop_s / max(len(bus), 1),
            "solve_ms_median": float(solve.median()) if len(solve) else None,
            "solve_ms_p95": float(solve.quantile(0.95)) if len(solve) else None,
            "process_wall_s": meta["wall_s"]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controller", default="baseline", choices=("baseline", "hmpc"))
    ap.add_argument("--horizon", type=int, default=None, help="MPC horizon (default: the controller's)")
    ap.add_argument("--sizes", default="1,3,10", help="fleet sizes (default 1,3,10)")
    ap.add_argument("--until", type=float, default=150.0, help="simulated seconds per run (default 150)")
    ap.add_argument("--headway", type=float, default=12.0, help="departure headway of the buses in s (default 12)")
    ap.add_argument("--out", default="out/fleet_scaling", help="output folder")
    args = ap.parse_args(argv)
    sizes = [int(x) for x in args.sizes.split(",") if x.strip()]
    if not sizes or min(sizes) < 1 or max(sizes) > 50:
        ap.error("--sizes must be integers in [1, 50]")
    if (max(sizes) - 1) * args.headway >= args.until:
        print(f"note: the last bus departs at {(max(sizes) - 1) * args.headway:g} s >= --until; "
              "not every bus will be active", file=sys.stderr)
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for n in sizes:
        scen = make_variant(n, args.headway, out / "scenarios" / f"n{n}")
        ref = measure(out, scen, "sumo", args.until, None)
        ctl = measure(out, scen, args.controller, args.until, args.horizon)
        marginal = (ctl["loop_s"] - ref["loop_s"]) * 1000 / max(ctl["bus_steps"], 1)
        rows.append({"n_buses": n, **{f"{k}": v for k, v in ctl.items()},
                     "sumo_loop_ms_per_step": ref["loop_ms_per_step"],
                     "controller_ms_per_bus_step": marginal})
        print(f"n={n}: {ctl['buses']} buses, mean active {ctl['mean_active']:.2f}; "
              f"{args.controller} {ctl['loop_ms_per_step']:.1f} ms/step = {ctl['loop_ms_per_bus_step']:.1f} ms per "
              f"bus-step; sumo-only {ref['loop_ms_per_step']:.1f} ms/step; controller {marginal:.1f} ms per bus-step; "
              f"solve median {ctl['solve_ms_median']:.1f} ms", file=sys.stderr)
    hdr = (f"{'buses':>5} {'active':>6} {'ms/step':>8} {'ms/bus-step':>11} {'sumo ms/step':>12} "
           f"{'ctrl ms/bus-step':>16} {'solve med':>9} {'solve p95':>9}")
    print(f"fleet scaling, city_grid line L1, {args.controller}, {args.until:g} s simulated, headway {args.headway:g} s")
    print(hdr)
    for r in rows:
        print(f"{r['n_buses']:>5} {r['mean_active']:>6.2f} {r['loop_ms_per_step']:>8.1f} {r['loop_ms_per_bus_step']:>11.1f} "
              f"{r['sumo_loop_ms_per_step']:>12.1f} {r['controller_ms_per_bus_step']:>16.1f} "
              f"{r['solve_ms_median']:>9.1f} {r['solve_ms_p95']:>9.1f}")
    (out / "fleet_scaling.json").write_text(json.dumps({"args": vars(args), "rows": rows}, indent=2) + "\n")
    print(f"results: {out / 'fleet_scaling.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
