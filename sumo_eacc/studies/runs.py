"""Running ``sumo-eacc run`` child processes for the studies that compare runs (``compare``,
``paper``): ``RunSpec`` is one invocation; ``execute_runs(specs, runs_dir, workers)`` runs the
missing ones (``python -m sumo_eacc run ... --out runs_dir/<name>``, which is
``studies.runner.run_one``), at most ``workers`` at a time, and reuses finished ones. A run is
finished iff its ``summary.json`` exists (the driver writes it last, atomically); ``spec.json``
beside it records the spec it was made with and the code digest: a finished run made with another
spec or other code is run again. Each run's stdout/stderr go to ``runs_dir/<name>/run.log``.
libsumo allows one simulation per process, hence one process per run.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable

from ..errors import InputError
from ..provenance import write_json
from .registry import PEERS


def done_text(s: dict) -> str:
    """The progress line's numbers of a finished run: fuel 0.1 g, trip 0.1 s, solve median 0.1 ms
    (n/a without a solver: the SUMO peers)."""
    def f(v, unit):
        return "n/a" if not isinstance(v, (int, float)) else f"{v:.1f}{unit}"

    return (f"fuel {f(s.get('fuel_g'), ' g')}, trip {f(s.get('trip_time_s'), ' s')}, "
            f"solve median {f((s.get('solve_ms') or {}).get('median'), ' ms')}")


@dataclass(frozen=True)
class RunSpec:
    """One ``sumo-eacc run`` invocation."""

    name: str
    scenario: str
    controller: str
    horizon: int | None = None
    prediction: str | None = None
    solver: str | None = None
    until_s: float | None = None
    seed: int = 42
    purpose: str = ""
    solver_time_limit_ms: float | None = None
    start_stop: str | None = None     # the fuel accounting's engine-stop policy (None: the default, off)
    spat: str | None = None           # hmpc only: "current" = the SPaT ablation
    buses: str | None = None          # run --buses: "all" | "line:ID[,ID]" (None: the scenario's buses)
    drive: str | None = None          # MPCs only: run --drive (mpc.settings.DRIVE_STYLES)

    def argv(self, out_dir: Path) -> list[str]:
        a = [sys.executable, "-m", "sumo_eacc", "run", self.scenario, "--controller", self.controller,
             "--out", str(out_dir), "--seed", str(self.seed)]
        opts = [("--start-stop", self.start_stop), ("--until", self.until_s), ("--buses", self.buses)]
        if self.controller not in PEERS:   # the MPC's options
            opts[:0] = [("--horizon", self.horizon), ("--prediction", self.prediction), ("--solver", self.solver),
                        ("--solver-time-limit-ms", self.solver_time_limit_ms), ("--spat", self.spat),
                        ("--drive", self.drive)]
        for flag, value in opts:
            if value is not None:
                a += [flag, value if isinstance(value, str) else f"{value:g}"]
        return a

    def key(self) -> dict:
        d = asdict(self)
        d.pop("purpose")
        for k in ("solver_time_limit_ms", "start_stop", "spat", "buses", "drive"):  # keys of runs made before these fields
            if d[k] is None:
                d.pop(k)
        from ..provenance import code_digest

        d["code"] = code_digest()   # a run folder made by other code is run again
        return d


@dataclass
class RunOutcome:
    spec: RunSpec
    out_dir: Path
    status: str                 # "reused" | "done" | "failed"
    wall_s: float | None = None
    error: str | None = None
    summary: dict | None = None


def is_finished(run_dir: Path, spec: RunSpec | None = None) -> bool:
    if not (run_dir / "summary.json").is_file():
        return False
    if spec is None:
        return True
    try:
        old = json.loads((run_dir / "spec.json").read_text())
    except (OSError, ValueError):
        return True   # summary without spec.json: made by hand / older layout; trust it
    return old.get("key") == spec.key()


def read_summary(run_dir: Path) -> dict:
    try:
        return json.loads((Path(run_dir) / "summary.json").read_text())
    except (OSError, ValueError) as exc:
        raise InputError(f"{run_dir}/summary.json unreadable: {exc}") from None


def subprocess_runner(spec: RunSpec, run_dir: Path, procs: dict | None = None) -> tuple[int, str]:
    """Run one spec in its own process; returns (exit code, last error line)."""
    run_dir.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    env.setdefault("PYTHONUNBUFFERED", "1")
    env.setdefault("OMP_NUM_THREADS", "1")
    with open(run_dir / "run.log", "w") as log:
        log.write("$ " + " ".join(spec.argv(run_dir)) + "\n")
        log.flush()
        p = subprocess.Popen(spec.argv(run_dir), stdout=log, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        if procs is not None:
            procs[spec.name] = p
        cpu_s = None
        try:
            try:   # wait4: the child's CPU time too (its share of a core on a shared machine)
                _, status, ru = os.wait4(p.pid, 0)
                p.returncode = rc = os.waitstatus_to_exitcode(status)
                cpu_s = ru.ru_utime + ru.ru_stime
            except (AttributeError, ChildProcessError):
                rc = p.wait()
        finally:
            if procs is not None:
                procs.pop(spec.name, None)
    if cpu_s is not None:
        try:
            (run_dir / ".cpu_s").write_text(f"{cpu_s:.3f}\n")
        except OSError:
            pass
    err = ""
    if rc != 0:
        try:
            lines = [ln for ln in (run_dir / "run.log").read_text().splitlines() if ln.strip()]
            errs = [ln for ln in lines if "error" in ln.lower()]
            err = (errs or lines or [""])[-1].strip()
        except OSError:
            err = ""
    return rc, err


Runner = Callable[[RunSpec, Path], tuple[int, str]]


def _partition(specs: list[RunSpec], runs_dir: Path, log) -> tuple[dict[str, RunOutcome], list[RunSpec]]:
    """(the finished runs reused, the runs to do); a finished run made with another spec or other
    code loses its summary.json (it is run again)."""
    outcomes: dict[str, RunOutcome] = {}
    todo = []
    for s in specs:
        d = runs_dir / s.name
        if is_finished(d, s):
            outcomes[s.name] = RunOutcome(s, d, "reused", summary=read_summary(d))
        else:
            if (d / "summary.json").exists():
                log(f"  {s.name}: finished run made with other settings; running it again")
                (d / "summary.json").unlink()
            todo.append(s)
    return outcomes, todo


class _Execution:
    """The runs of one ``execute_runs`` call: a thread per run (at most ``workers``), a heartbeat
    line while runs are active, the first input error stops the rest."""

    def __init__(self, todo: list[RunSpec], runs_dir: Path, runner: Runner | None, log, outcomes: dict):
        self.todo, self.runs_dir, self.runner, self.log, self.outcomes = todo, runs_dir, runner, log, outcomes
        self.procs: dict = {}
        self.lock = threading.Lock()
        self.started: dict[str, float] = {}
        self.stop = threading.Event()
        self.fatal: list[str] = []
        self.done = 0
        self.t_start = time.monotonic()

    def work(self, spec: RunSpec) -> None:
        d = self.runs_dir / spec.name
        if self.stop.is_set():
            return
        with self.lock:
            self.started[spec.name] = time.monotonic()
        self.log(f"  start {spec.name}: {spec.purpose or spec.scenario}")
        t0 = time.monotonic()
        try:
            rc, err = subprocess_runner(spec, d, self.procs) if self.runner is None else self.runner(spec, d)
        except Exception as exc:  # noqa: BLE001 - one failed run must not lose the others
            rc, err = 1, repr(exc)
        wall = time.monotonic() - t0
        with self.lock:
            self.started.pop(spec.name, None)
            self.done += 1
            n = self.done
        if rc == 0 and (d / "summary.json").is_file():
            self._finished(spec, d, wall, n)
        else:
            msg = err or f"exit code {rc}"
            self.outcomes[spec.name] = RunOutcome(spec, d, "failed", wall, error=msg)
            self.log(f"  [{n}/{len(self.todo)}] FAILED {spec.name} after {wall:.0f} s: {msg}")
            if rc == 2:
                self.fatal.append(f"run {spec.name}: {msg}")
                self.stop.set()

    def _finished(self, spec: RunSpec, d: Path, wall: float, n: int) -> None:
        cpu = None
        try:
            cpu = float((d / ".cpu_s").read_text())
            (d / ".cpu_s").unlink()
        except (OSError, ValueError):
            pass
        write_json(d / "spec.json", {"key": spec.key(), "purpose": spec.purpose, "wall_s": round(wall, 2),
                                     "finished_unix": round(time.time(), 1),
                                     "cpu_s": None if cpu is None else round(cpu, 2)})
        self.outcomes[spec.name] = RunOutcome(spec, d, "done", wall, summary=read_summary(d))
        s = self.outcomes[spec.name].summary
        self.log(f"  [{n}/{len(self.todo)}] done {spec.name} in {wall:.0f} s: {done_text(s)}")

    def beat(self, heartbeat_s: float) -> None:
        while not self.stop.wait(heartbeat_s):
            with self.lock:
                active = {k: time.monotonic() - v for k, v in self.started.items()}
            if active:
                self.log(f"  ... {time.monotonic() - self.t_start:.0f} s elapsed, {self.done}/{len(self.todo)} done; "
                         "running: " + ", ".join(f"{k} ({v:.0f} s)" for k, v in active.items()))

    def run(self, workers: int, heartbeat_s: float) -> None:
        from concurrent.futures import ThreadPoolExecutor

        threading.Thread(target=self.beat, args=(heartbeat_s,), daemon=True).start()
        try:
            with ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
                futs = [pool.submit(self.work, s) for s in self.todo]
                try:
                    for f in futs:
                        while not f.done():
                            time.sleep(0.2)
                except KeyboardInterrupt:
                    self.stop.set()
                    for f in futs:
                        f.cancel()
                    for p in list(self.procs.values()):
                        try:
                            os.killpg(p.pid, 2)   # SIGINT to the run's own process group only
                        except OSError:
                            pass
                    raise
        finally:
            self.stop.set()


def execute_runs(specs: list[RunSpec], runs_dir: Path, workers: int = 2, runner: Runner | None = None,
                 log: Callable[[str], None] | None = None, heartbeat_s: float | None = None) -> dict[str, RunOutcome]:
    """Run what is missing (at most ``workers`` processes at a time); reuse finished runs.

    An input error of a run (exit code 2, e.g. a solver that cannot solve the problem) stops
    everything and is raised as InputError; other failures are recorded and the rest continues.
    """
    log = log or (lambda s: print(s, file=sys.stderr, flush=True))
    if heartbeat_s is None:   # a progress line every ~10 s (console.progress_interval_s)
        from ..console import progress_interval_s

        heartbeat_s = progress_interval_s() or 10.0
    runs_dir = Path(runs_dir)
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise InputError("duplicate run names")
    outcomes, todo = _partition(specs, runs_dir, log)
    if outcomes:
        log(f"reusing {len(outcomes)} finished run(s): {', '.join(outcomes)}")
    if not todo:
        return {s.name: outcomes[s.name] for s in specs}
    log(f"running {len(todo)} run(s), {workers} at a time (logs in {runs_dir}/<name>/run.log)")
    ex = _Execution(todo, runs_dir, runner, log, outcomes)
    ex.run(workers, heartbeat_s)
    if ex.fatal:
        raise InputError(ex.fatal[0])
    return {s.name: outcomes[s.name] for s in specs if s.name in outcomes}
