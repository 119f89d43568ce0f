#!/usr/bin/env python
"""Trip time of every controlled bus against SUMO's driver, over the phase of the lights.

    sumo-eacc sweep examples/trip_time_phases.toml --out out/trip_time_phases
    python tools/trip_time_phases.py out/trip_time_phases [--controller hmpc] [--reference sumo]
                                     [--bound-pct 15] [--json FILE]

Reads the study's run folders (``runs/<id>/run.json`` + ``summary.json``), pairs every run of
``--controller`` with the ``--reference`` run of the same scenario, seed and light shift
(``offset_shift_s``), and prints per scenario and bus the trip-time ratio at each shift, its
mean and worst case, how often the bus stopped at red in each, and how many shifts are within
``--bound-pct``. A run that did not complete its route (``route_completed`` false) is listed as
such and never enters a ratio. Exit code 0 when every run was complete, 1 otherwise (2 on bad
input).

Why phases: on one seed a bus's trip time is a lottery over the cycle. A driver that crosses a
light in the last 0.2 s of its green saves a whole red; the HMPC plans to pass at least 2 s
before a green ends (``spat.DEFAULT_MARGIN_S``) and, when it cannot, glides to the next green.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO))

from sumo_eacc.studies.network import reds_stood_only_by  # noqa: E402 - after the path


def _read(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def collect(study: Path) -> list[dict]:
    """One row per (run, bus): config keys, bus id, trip time, completion, stops at red."""
    rows = []
    for run_dir in sorted((study / "runs").glob("*")):
        meta, summ = _read(run_dir / "run.json"), _read(run_dir / "summary.json")
        if meta is None or summ is None:
            continue
        cfg = meta.get("config") or {}
        buses = summ.get("buses") or [dict(summ, vehicle_id=(summ.get("config") or {}).get("bus_id", "bus"))]
        for b in buses:
            rows.append({
                "scenario": cfg.get("scenario"), "controller": cfg.get("controller"), "seed": cfg.get("seed"),
                "shift": float(cfg.get("offset_shift_s") or 0.0), "bus": b.get("vehicle_id"),
                "trip_s": b.get("trip_time_s"), "completed": bool(b.get("route_completed")),
                "stops_at_red": b.get("stops_at_red"), "stalled_s": b.get("stalled_s"),
                "parts": b.get("trip_time_budget_s"), "red_by_light": b.get("red_light_s_by_light") or {},
            })
    return rows


def pair(rows: list[dict], controller: str, reference: str) -> dict:
    """{(scenario, bus): [(shift, seed, ctrl row, ref row), ...]} for rows present in both."""
    ref = {(r["scenario"], r["seed"], r["shift"], r["bus"]): r for r in rows if r["controller"] == reference}
    out = defaultdict(list)
    for r in rows:
        if r["controller"] != controller:
            continue
        q = ref.get((r["scenario"], r["seed"], r["shift"], r["bus"]))
        if q is not None:
            out[(r["scenario"], r["bus"])].append((r["shift"], r["seed"], r, q))
    for v in out.values():
        v.sort(key=lambda x: (x[1], x[0]))
    return dict(out)


def table(pairs: dict, bound_pct: float) -> tuple[list[str], list[dict], bool]:
    lines, stats, complete = [], [], True
    for (scen, bus), items in sorted(pairs.items()):
        ratios, cells, d_moving, d_red, missed = [], [], [], [], 0
        for shift, _seed, r, q in items:
            if not (r["completed"] and q["completed"]) or not r["trip_s"] or not q["trip_s"]:
                complete = False
                cells.append(f"{shift:g}: incomplete")
                continue
            pct = 100.0 * (r["trip_s"] / q["trip_s"] - 1.0)
            ratios.append(pct)
            where = ""
            if r["parts"] and q["parts"]:   # cosim.trip_time: moving vs standing at red lights
                dm = r["parts"]["moving"] - q["parts"]["moving"]
                dr = r["parts"]["red_light"] - q["parts"]["red_light"]
                d_moving.append(dm)
                d_red.append(dr)
                passed = list(reds_stood_only_by(r["red_by_light"], q["red_by_light"]))
                missed += bool(passed)
                where = (f"; moving {dm:+.1f} s, at red {dr:+.1f} s"
                         + (f", stood at red where the reference did not: {', '.join(passed)}" if passed else ""))
            cells.append(f"{shift:g}: {pct:+.1f} % ({r['trip_s']:.1f}/{q['trip_s']:.1f} s, red {r['stops_at_red']}/{q['stops_at_red']}{where})")
        if ratios:
            mean = sum(ratios) / len(ratios)
            within = sum(p <= bound_pct for p in ratios)
            st = {"scenario": scen, "bus": bus, "mean_pct": round(mean, 2), "max_pct": round(max(ratios), 2),
                  "min_pct": round(min(ratios), 2), "within": within, "n": len(ratios)}
            extra = ""
            if d_moving:
                st.update(moving_delta_s_mean=round(sum(d_moving) / len(d_moving), 2),
                          red_delta_s_mean=round(sum(d_red) / len(d_red), 2), shifts_red_where_reference_passed=missed)
                extra = (f"; mean moving {st['moving_delta_s_mean']:+.1f} s, at red {st['red_delta_s_mean']:+.1f} s; "
                         f"stood at a red the reference passed on {missed}/{len(d_moving)} shifts")
            stats.append(st)
            lines.append(f"{scen} {bus}: mean {mean:+.1f} %, worst {max(ratios):+.1f} %, best {min(ratios):+.1f} %, "
                         f"{within}/{len(ratios)} shifts within +{bound_pct:g} %{extra}")
        lines += ["    " + c for c in cells]
    return lines, stats, complete


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("study", type=Path, help="the study folder of `sumo-eacc sweep`")
    ap.add_argument("--controller", default="hmpc")
    ap.add_argument("--reference", default="sumo")
    ap.add_argument("--bound-pct", type=float, default=15.0)
    ap.add_argument("--json", type=Path, help="also write the statistics here")
    a = ap.parse_args(argv)
    if not (a.study / "runs").is_dir():
        print(f"trip_time_phases: error: {a.study} is not a study folder (no runs/)", file=sys.stderr)
        return 2
    pairs = pair(collect(a.study), a.controller, a.reference)
    if not pairs:
        print(f"trip_time_phases: error: no {a.controller} run of {a.study} has a {a.reference} run with "
              "the same scenario, seed and shift", file=sys.stderr)
        return 2
    lines, stats, complete = table(pairs, a.bound_pct)
    print(f"trip time {a.controller} vs {a.reference} (+ = slower), per light shift [s]:")
    print("\n".join(lines))
    if a.json:
        from sumo_eacc.provenance import write_json
        write_json(a.json, {"controller": a.controller, "reference": a.reference, "bound_pct": a.bound_pct,
                            "rows": stats, "all_complete": complete})
    return 0 if complete else 1


if __name__ == "__main__":
    sys.exit(main())
