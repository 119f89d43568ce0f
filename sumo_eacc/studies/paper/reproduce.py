"""``reproduce``: run (or reuse) every planned run, collect the tables, draw the figures, write
results.json and report.md.

results.json is deterministic: the same command on the same code gives the same file apart from
the timings and timestamps that ``timing_free`` removes (wall and CPU times, per-step solve times
and everything derived from them, the clock, the machine's load).
"""

from __future__ import annotations

import copy
import sys
import time
from dataclasses import asdict
from datetime import datetime, timezone
from pathlib import Path

from ...provenance import atomic_write, write_json
from ..runs import RunOutcome, execute_runs, read_summary
from ..savings import DEFINITION as SAVINGS_DEFINITION
from .collect import collect
from .figures import make_figures
from .plan import FOLLOW_KEEP_UP, FOLLOWING, PAPER, execution_order, plan_runs, profile_end_s
from .report import report_markdown
from .runs import read_run_trace

#: keys whose values are timings or timestamps, wherever they occur in results.json
TIMING_KEYS = frozenset({"wall_s", "cpu_s", "cpu_share", "finished_unix", "started_utc", "finished_utc", "machine",
                         "load_avg_at_end", "runs_time", "solve_ms", "solve_ms_summary", "solve_ms_window"})
#: per-step time statistics (Table III and its windows)
TIMING_STATS = frozenset({"median", "mean", "p95", "p99", "max", "over_200ms"})


def timing_free(res: dict) -> dict:
    """``res`` without its timings and timestamps (``TIMING_KEYS`` anywhere, Table III's time
    statistics): what two runs of the same command on the same code have in common, byte for byte."""
    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in TIMING_KEYS}
        if isinstance(x, list):
            return [strip(v) for v in x]
        return x

    out = strip(copy.deepcopy(res))
    t3 = out.get("table3") or {}
    for k in list(t3):
        if k.endswith("_ms") and k[1:-3].isdigit():
            t3.pop(k)
    for part in [t3.get(f"n{n}") for n in (8, 15, 25)] + list((t3.get("window") or {}).values()) \
            + list((t3.get("following_n8") or {}).values()):
        for k in TIMING_STATS & set(part or {}):
            part.pop(k)
    return out


def _relative_paths(res: dict, out: Path) -> None:
    """Run folders relative to DIR (the folder can be moved / copied)."""
    for r in res["runs"].values():
        for k in ("dir", "summary_path"):
            if r.get(k):
                try:
                    r[k] = str(Path(r[k]).resolve().relative_to(out.resolve()))
                except ValueError:
                    pass


def _runs_time(runs: dict) -> dict:
    walls = [r.get("wall_s") for r in runs.values() if r.get("wall_s")]
    ends = [(r["finished_unix"], r["wall_s"]) for r in runs.values() if r.get("finished_unix") and r.get("wall_s")]
    return {"sum_wall_s": round(sum(walls), 1) if walls else None, "max_wall_s": max(walls) if walls else None,
            "span_s": round(max(e for e, _ in ends) - min(e - w for e, w in ends), 1)
            if len(ends) == len(walls) and ends else None}


def _traces(specs, outcomes) -> dict:
    traces = {}
    for s in specs:
        o = outcomes.get(s.name)
        if o is not None and o.status in ("done", "reused"):
            tr = read_run_trace(o.out_dir)
            if tr is not None:
                traces[s.name] = tr
    return traces


def _settings(key: dict) -> dict:
    """A run's settings from its spec key: without the code digest, the scenario by its folder name
    (the same runs read from another checkout)."""
    out = {k: v for k, v in key.items() if k != "code"}
    if out.get("scenario"):
        out["scenario"] = Path(str(out["scenario"])).name
    return out


def existing_runs(specs, runs_dir: Path, log) -> dict[str, RunOutcome]:
    """``--report-only``: the finished runs in ``runs_dir`` whose settings are the planned ones,
    whatever code made them (each run's summary names its commit; report.md lists them)."""
    import json as _json

    found = {}
    for s in specs:
        d = Path(runs_dir) / s.name
        if not (d / "summary.json").is_file():
            log(f"  {s.name}: no finished run in {d}")
            continue
        try:
            key = _json.loads((d / "spec.json").read_text()).get("key") or {}
        except (OSError, ValueError):
            key = {}
        if _settings(key) != _settings(s.key()):
            log(f"  {s.name}: the run in {d} was made with other settings; not used")
            continue
        found[s.name] = RunOutcome(s, d, "reused", summary=read_summary(d))
    return found


def reproduce(out: Path, quick: bool = False, workers: int = 2, solver: str | None = None,
              until_cap: float | None = None, runner=None, log=None, command: str = "sumo-eacc paper",
              report_only: bool = False) -> dict:
    """Run (or reuse) everything, write results.json, report.md and the figures into ``out``;
    ``report_only``: run nothing, rebuild them from the finished runs in ``out/runs``."""
    from ...mpc.settings import MPCSettings
    from ...provenance import machine_info, versions

    log = log or (lambda s: print(s, file=sys.stderr, flush=True))
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t_start = time.monotonic()
    started = datetime.now(timezone.utc).isoformat(timespec="seconds")
    machine = machine_info()
    vers = versions()   # the code as the reproduction starts, before its outputs touch a tracked file (dirty)
    specs = plan_runs(quick=quick, solver=solver, until_cap=until_cap)
    log(f"sumo-eacc paper: {len(specs)} runs {'read from' if report_only else 'into'} {out}/runs "
        f"({'quick' if quick else 'full'}; machine {machine['cpu_model']}, {machine['usable_cpus']} cores)")
    if report_only:
        outcomes = existing_runs(specs, out / "runs", log)
    else:
        outcomes = execute_runs(execution_order(specs), out / "runs", workers=workers, runner=runner, log=log)
    traces = _traces(specs, outcomes)
    log("collecting results and drawing figures")
    try:
        profile_end = profile_end_s(FOLLOWING)
    except Exception:  # noqa: BLE001 - unreadable profile: Table I falls back to the route rule
        profile_end = None
    res = collect(specs, outcomes, traces, profile_end_s=profile_end)
    _relative_paths(res, out)
    figs, fig_notes, crossings = make_figures(specs, outcomes, traces, out)
    solver_used = next((r.get("solver") for n, r in res["runs"].items() if n.startswith("t2_hmpc") and r.get("solver")),
                       None)
    failed = [{"name": n, "error": r.get("error") or r["status"]} for n, r in res["runs"].items()
              if r["status"] not in ("done", "reused")]
    res.update({
        "paper": PAPER, "figures": figs, "figure_notes": fig_notes, "lead_light_crossings": crossings,
        "failed": failed, "complete": not failed, "versions": {**vers, "solver_used": solver_used},
        "config": {
            "command": command, "quick": quick, "report_only": report_only, "workers": workers, "solver": solver,
            "solver_used": solver_used,
            "until_cap_s": until_cap, "started_utc": started,
            "finished_utc": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "wall_s": round(time.monotonic() - t_start, 1), "machine": machine,
            "load_avg_at_end": machine_info()["load_avg_1_5_15"], "runs_time": _runs_time(res["runs"]),
            "mpc_settings": MPCSettings().to_dict(), "runs": [asdict(s) for s in specs],
            "savings_definition": SAVINGS_DEFINITION + "; reference = preceding vehicle (Table I: complete = "
                                  f"lasted to the end of its cycle and covered >= {FOLLOW_KEEP_UP:g} of its "
                                  "distance), baseline (Table II, SPaT corridor); both under the same fuel "
                                  "accounting",
        },
    })
    write_json(out / "results.json", res, default=str, allow_nan=False)
    atomic_write(out / "report.md", report_markdown(res))
    return res
