"""`sumo-eacc sweep STUDY.toml --out DIR [--workers K | --dask ADDRESS | --dask local:K]`.

Runs the Cartesian grid of a study file, every run in its own fresh process, into
``DIR/runs/<run_id>/``; writes ``DIR/results.parquet`` + ``results.csv`` (one row per run) and
``DIR/study.json`` (provenance). Rerunning the same command skips complete runs and retries
failed ones. Exit code 0 when every run succeeded, 1 when some failed, 2 for a bad study file.
See docs/studies.md.
"""

from __future__ import annotations

import sys
from pathlib import Path

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("study", metavar="STUDY.toml", help="study file ([study] + [grid])")
    parser.add_argument("--out", required=True, metavar="DIR", help="study folder (created; reused to resume)")
    grp = parser.add_mutually_exclusive_group()
    grp.add_argument("--workers", default="2", metavar="K", help="local run processes at a time (default 2)")
    grp.add_argument("--dask", default=None, metavar="ADDRESS",
                     help="submit the runs to a Dask scheduler (tcp://host:8786) or 'local:K' for a LocalCluster")
    parser.add_argument("--dry-run", action="store_true", help="validate and list the runs; run nothing")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def main(args) -> int:
    from ..studies import sweep

    try:
        workers = int(args.workers)
    except ValueError:
        raise InputError(f"--workers must be an integer, got {args.workers!r}") from None
    if not 1 <= workers <= 256:
        raise InputError(f"--workers must be in [1, 256], got {workers}")
    if args.dask is not None and not args.dask.strip():
        raise InputError("--dask needs a scheduler address or local:K")
    study = sweep.load_study(args.study)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError(f"--out {out}: exists and is not a folder")
    runs_dir = out / "runs"
    done = sum(1 for s in study.runs if sweep.run_state(runs_dir / s.run_id) == "ok")
    collapsed = study.grid_points - len(study.runs)
    print(f"study {study.name}: {len(study.runs)} runs"
          + (f" ({study.grid_points} grid points; {collapsed} collapse: the SUMO peers ignore MPC options)"
             if collapsed else "")
          + f", {done} already complete; reference: {study.reference or 'none'}", file=sys.stderr)
    if args.dry_run:
        for s in study.runs:
            state = sweep.run_state(runs_dir / s.run_id) or "todo"
            cfg = " ".join(f"{k}={v}" for k, v in s.config.items() if v is not None)
            print(f"{s.run_id}  {state:<6}  {cfg}")
        return 0
    rep = sweep.run_study(study, out, workers=workers, dask=args.dask, progress=not args.quiet)
    rate = f"{rep.runs_per_hour:.0f} runs/h" if rep.runs_per_hour else "no new runs"
    sim = f", {rep.sim_s_per_wall_s:.2f} simulated s per wall s" if rep.sim_s_per_wall_s else ""
    print(f"{rep.total} runs: {rep.skipped} already complete, {rep.ok} ran ok, {rep.failed} failed; "
          f"{rep.wall_s:.1f} s wall ({rate}{sim})", file=sys.stderr)
    for f in rep.failures:
        print(f"failed {f['run_id']}: {f.get('error')}", file=sys.stderr)
    print(f"results: {rep.results['results.parquet']} (+ results.csv, study.json, runs/)")
    return 1 if rep.failed else 0
