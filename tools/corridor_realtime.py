#!/usr/bin/env python
"""Real-time factor of a whole SUMO co-simulation run (issue 6: the paper corridor at N = 15).

    python tools/corridor_realtime.py [--runs 3] [--horizon 15] [--controller hmpc]
                                      [--scenario networks/paper_corridor] [--until S]
                                      [--out out/corridor_realtime]

Each repetition is one run in a fresh process (libsumo: one simulation per process), one at a
time so runs do not compete, through the sweep machinery (``sumo_eacc.studies.sweep.execute_run``;
repetition i lives in ``OUT/rep<i>/``; an earlier run there is removed, a timing is never reused). The wall time is the run's own (``run_simulation``: SUMO
start to results, as ``sumo-eacc run`` prints it), the factor is simulated time / wall time.
Reported: every repetition, the median, min and max factor, the controller's step time (the run
summary's ``solve_ms``: median / p95 / max over the solved steps), fuel, the safety counts and
the fallbacks; ``OUT/corridor_realtime.json`` carries
the versions and the full configuration of the runs. On a shared machine the spread between
repetitions is ±15 %: compare medians.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from sumo_eacc.studies import sweep  # noqa: E402

SAFETY = ("collisions", "red_light_violations", "bus_stops_missed", "emergency_brakes", "sumo_overrides",
          "teleports")


def measure(out: Path, cfg: dict, scenario: str) -> dict:
    """One repetition: run it, then read its run.json (steps, times) and summary.json."""
    rid = sweep.run_id(cfg)
    shutil.rmtree(out / "runs" / rid, ignore_errors=True)  # a timing is never reused
    res = sweep.execute_run({"run_id": rid, "config": cfg, "scenario_path": scenario, "out_dir": str(out),
                             "study": "corridor_realtime", "timeout_s": None})
    if res["status"] != "ok":
        raise SystemExit(f"run failed: {res.get('error')}")
    run_dir = out / "runs" / rid
    meta = json.loads((run_dir / "run.json").read_text())
    summary = json.loads((run_dir / "summary.json").read_text())
    solve = summary.get("solve_ms") or {}  # over the solved steps (dwell steps are skipped)
    return {
        "run_dir": str(run_dir), "steps": int(meta["steps"]), "simulated_s": float(meta["sim_s"]),
        "wall_s": float(meta["sim_wall_s"]), "real_time_factor": float(meta["sim_s"]) / float(meta["sim_wall_s"]),
        "loop_steps_per_s": meta.get("loop_steps_per_s"),
        "solve_ms_median": solve.get("median"), "solve_ms_p95": solve.get("p95"), "solve_ms_max": solve.get("max"),
        "fuel_g": summary.get("fuel_g"), "trip_time_s": summary.get("trip_time_s"),
        **{k: summary.get(k) for k in SAFETY}, "fallbacks": (summary.get("fallbacks") or {}).get("total"),
        "versions": summary.get("versions"), "config": summary.get("config"),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="repetitions (default 3)")
    ap.add_argument("--horizon", type=int, default=15, help="MPC horizon (default 15)")
    ap.add_argument("--controller", default="hmpc", choices=("hmpc", "baseline"))
    ap.add_argument("--scenario", default=str(ROOT / "networks" / "paper_corridor"))
    ap.add_argument("--until", type=float, default=None, help="simulated seconds (default: the scenario's)")
    ap.add_argument("--out", default="out/corridor_realtime", help="output folder")
    args = ap.parse_args(argv)
    if not 1 <= args.runs <= 50:
        ap.error("--runs must be in [1, 50]")
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    cfg = {"scenario": args.scenario, "controller": args.controller, "horizon": args.horizon}
    if args.until is not None:
        cfg["until_s"] = float(args.until)
    try:
        cfg = sweep.canonical(cfg)
    except Exception as exc:  # noqa: BLE001 - a bad option is one line, not a traceback
        raise SystemExit(f"error: {exc}") from None
    reps = []
    for i in range(args.runs):
        r = measure(out / f"rep{i}", cfg, args.scenario)
        reps.append(r)
        print(f"run {i + 1}/{args.runs}: {r['simulated_s']:.1f} s simulated in {r['wall_s']:.1f} s wall = "
              f"{r['real_time_factor']:.1f}x real time; solve median {r['solve_ms_median']:.1f} ms, "
              f"fuel {r['fuel_g']:.1f} g", file=sys.stderr)
    factors = [r["real_time_factor"] for r in reps]
    walls = [r["wall_s"] for r in reps]
    result = {
        "args": vars(args), "config": cfg,
        "median_real_time_factor": statistics.median(factors), "min_real_time_factor": min(factors),
        "max_real_time_factor": max(factors), "median_wall_s": statistics.median(walls),
        "runs": reps,
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count(),
                    "platform": platform.platform(), "python": platform.python_version()},
        "versions": reps[0]["versions"],
    }
    fd, tmp = tempfile.mkstemp(dir=out, prefix=".corridor_realtime-", suffix=".json")
    with os.fdopen(fd, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    os.replace(tmp, out / "corridor_realtime.json")
    print(f"{args.controller} N={args.horizon}, {args.runs} run(s): real-time factor median "
          f"{result['median_real_time_factor']:.1f}x (min {min(factors):.1f}x, max {max(factors):.1f}x), "
          f"wall median {result['median_wall_s']:.1f} s; results: {out / 'corridor_realtime.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
