"""Execution of a study: each run in a fresh child process (``execute_run``: the unit of work of
both backends, a local thread pool or Dask), its folder placed in one rename when complete,
signals (SIGTERM stops like Ctrl-C, children die with the parent), one sweep per folder
(a lock), the session record in study.json."""

from __future__ import annotations

import contextlib
import fcntl
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from ...errors import InputError, one_line
from .results import collect_results, write_results
from .state import ERROR_PREFIX, PARENT_ENV, place, read_json, run_state, write_run_json
from .schema import Study


# ----------------------------------------------------------------------------- one run (parent)
_STOPPING = threading.Event()
_CHILDREN: set = set()
_CHILDREN_LOCK = threading.Lock()


def _last_error(log_text: str, rc: int) -> str:
    for line in reversed(log_text.splitlines()):
        if line.startswith(ERROR_PREFIX):
            return line[len(ERROR_PREFIX):].strip()
    if rc < 0:
        try:
            name = signal.Signals(-rc).name
        except ValueError:
            name = f"signal {-rc}"
        what = f"run process killed by {name}"
    else:
        what = f"run process exited with code {rc}"
    tail = [ln.strip() for ln in log_text.splitlines() if ln.strip()]
    return what + (f"; last output: {tail[-1][:300]}" if tail else "")


def execute_run(payload: dict) -> dict:
    """Run one configuration in a fresh Python process; record the outcome in its run folder.

    ``payload``: run_id, config, scenario_path, out_dir, study, timeout_s. Used as the task of
    both backends (local thread pool and Dask workers). Returns a small status dict.
    """
    rid = payload["run_id"]
    runs = Path(payload["out_dir"]) / "runs"
    final = runs / rid
    runs.mkdir(parents=True, exist_ok=True)
    if run_state(final) == "ok":
        return {"run_id": rid, "status": "ok", "skipped": True}
    tmp = runs / f".tmp-{rid}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir()
    t0 = time.time()
    meta = {"run_id": rid, "config": payload["config"], "scenario_path": payload["scenario_path"],
            "study": payload.get("study"), "launched_unix": t0, "host": os.uname().nodename,
            "python": sys.executable}
    write_run_json(tmp / "run.json", meta)
    log_path = tmp / "log.txt"
    cmd = [sys.executable, "-m", "sumo_eacc.studies.sweep", str(tmp), str(final)]
    timeout = payload.get("timeout_s")
    rc, status = None, "failed"
    with open(log_path, "w+b") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env={**os.environ, "PYTHONUNBUFFERED": "1", PARENT_ENV: str(os.getpid())})
        with _CHILDREN_LOCK:
            _CHILDREN.add(proc)
        try:
            rc = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            rc = None
        finally:
            with _CHILDREN_LOCK:
                _CHILDREN.discard(proc)
        log.seek(0)
        text = log.read().decode("utf-8", "replace")
    wall = time.time() - t0
    if not tmp.is_dir() and run_state(final) == "ok":   # the run process placed a complete folder
        with contextlib.suppress(OSError):
            if (final / "log.txt").stat().st_size == 0:
                (final / "log.txt").unlink()
        return {"run_id": rid, "status": "ok", "wall_s": wall}
    if _STOPPING.is_set() or rc in (130, -signal.SIGINT):
        # interrupted by the user: not a failure, the next sweep redoes it
        shutil.rmtree(tmp, ignore_errors=True)
        return {"run_id": rid, "status": "interrupted"}
    error = f"timeout after {timeout:g} s" if rc is None else _last_error(text, rc)
    if not tmp.is_dir():  # the child placed its folder but it is not valid
        error = f"run folder incomplete after exit code {rc}"
        tmp.mkdir()
        write_run_json(tmp / "run.json", meta)
        (tmp / "log.txt").write_text(text)
    for p in tmp.iterdir():   # keep run.json + log.txt, drop partial results
        if p.name not in ("run.json", "log.txt"):
            shutil.rmtree(p) if p.is_dir() else p.unlink()
    write_run_json(tmp / "failed.json", {"run_id": rid, "status": "failed", "error": one_line(error),
                                      "returncode": rc, "wall_s": wall, "finished_unix": time.time()})
    placed = place(tmp, final)
    return {"run_id": rid, "status": "failed" if placed else "ok", "error": one_line(error), "wall_s": wall}


def _kill_children() -> None:
    with _CHILDREN_LOCK:
        procs = list(_CHILDREN)
    for p in procs:
        with contextlib.suppress(OSError):
            p.terminate()


# -------------------------------------------------------------------------------- the sweep
@dataclass
class SweepReport:
    total: int
    skipped: int
    ok: int
    failed: int
    interrupted: int
    wall_s: float
    runs_per_hour: float | None
    sim_s_per_wall_s: float | None
    results: dict
    failures: list


@contextlib.contextmanager
def _lock(out_dir: Path):
    out_dir.mkdir(parents=True, exist_ok=True)
    fh = open(out_dir / ".sweep.lock", "w")
    try:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            raise InputError(f"{out_dir}: another sweep is running on this folder") from None
        yield
    finally:
        fh.close()


def check_dask_address(address: str) -> int | None:
    """K for 'local:K', None for a scheduler address; InputError when malformed or no Dask."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        raise InputError("--dask needs the 'distributed' package (pip install sumo-eacc[dask])") from None
    address = address.strip()
    if address.startswith("local"):
        head, _, k = address.partition(":")
        if head != "local" or not k.isdigit() or not 1 <= int(k) <= 512:
            raise InputError(f"--dask local:K needs an integer K in [1, 512], got {address!r}")
        return int(k)
    if not address:
        raise InputError("--dask needs a scheduler address (tcp://host:8786) or local:K")
    return None


def _dask_client(address: str):
    from distributed import Client, LocalCluster

    k = check_dask_address(address)
    if k is not None:
        cluster = LocalCluster(n_workers=k, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
        return Client(cluster), cluster
    try:
        return Client(address, timeout="30s"), None
    except (OSError, TimeoutError) as exc:
        raise InputError(f"--dask {address}: cannot connect to the scheduler: {one_line(exc)}") from None


def _versions() -> dict:
    from ...provenance import git_commit, versions

    v = versions(with_solvers=True)
    v["git"] = git_commit()
    for dist in ("dask", "distributed", "tqdm", "matplotlib"):
        from importlib import metadata

        try:
            v[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            v[dist] = None
    return v


class _Progress:
    """Counts, the progress bar and the periodic results table of one sweep session."""

    def __init__(self, study: Study, out_dir: Path, skipped: int, progress: bool, on_result):
        self.study, self.out_dir, self.on_result = study, out_dir, on_result
        self.counts = {"ok": 0, "failed": 0, "interrupted": 0}
        self.failures: list[dict] = []
        self.bar = None
        if progress:
            from ... import console   # a bar on a terminal, a line every ~10 s in a log

            self.bar = console.progress(len(study.runs), desc=study.name, unit="runs", initial=skipped, ticker=True)
        self._last_write = 0.0

    def done(self, res: dict) -> None:
        st = res.get("status", "failed")
        self.counts[st if st in self.counts else "failed"] += 1
        if st == "failed":
            self.failures.append(res)
            if self.bar is not None:
                self.bar.write(f"run {res['run_id']} failed: {res.get('error')}")
        if self.bar is not None:
            self.bar.set_postfix(ok=self.counts["ok"], failed=self.counts["failed"], refresh=False)
            self.bar.update(1)
        if self.on_result is not None:
            self.on_result(res)
        if time.perf_counter() - self._last_write > 30.0:
            write_results(collect_results(self.study, self.out_dir), self.out_dir)
            self._last_write = time.perf_counter()

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _run_dask(address: str, payloads: list[dict], out_dir: Path, done) -> None:
    client, cluster = _dask_client(address)
    try:
        from distributed import as_completed

        token = uuid.uuid4().hex[:6]
        futs = [client.submit(execute_run, p, key=f"sumo-eacc-run-{p['run_id']}-{token}", pure=False, retries=0)
                for p in payloads]
        try:
            for fut in as_completed(futs):
                try:
                    res = fut.result()
                except Exception as exc:  # noqa: BLE001 - e.g. KilledWorker
                    rid = next(p["run_id"] for p, f in zip(payloads, futs) if f is fut)
                    res = _record_failure(out_dir, rid, f"dask task failed: {type(exc).__name__}: {exc}")
                done(res)
        except KeyboardInterrupt:
            client.cancel(futs)
            raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _run_local(workers: int, payloads: list[dict], done) -> None:
    from concurrent.futures import ThreadPoolExecutor, as_completed

    # K threads, each waiting on one fresh run process at a time (execute_run)
    pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="sweep-run")
    try:
        futs = [pool.submit(execute_run, p) for p in payloads]
        for fut in as_completed(futs):
            done(fut.result())
    except KeyboardInterrupt:
        _STOPPING.set()
        pool.shutdown(wait=False, cancel_futures=True)
        _kill_children()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _throughput(runs_dir: Path, payloads: list[dict]) -> tuple[float, float]:
    """(simulated s, run wall s) of the complete runs of this session."""
    sim = run_wall = 0.0
    for res in payloads:
        m = read_json(runs_dir / res["run_id"] / "run.json") or {}
        if run_state(runs_dir / res["run_id"]) == "ok" and m.get("sim_s"):
            sim += float(m["sim_s"])
            run_wall += float(m.get("wall_s") or 0.0)
    return sim, run_wall


def run_study(study: Study, out_dir, workers: int = 2, dask: str | None = None,
              progress: bool = True, on_result=None) -> SweepReport:
    """Execute every run of ``study`` not yet complete in ``out_dir``; write results + study.json."""
    out_dir = Path(out_dir).resolve()
    if workers < 1:
        raise InputError(f"--workers must be >= 1, got {workers}")
    if dask is not None:
        check_dask_address(dask)
    with _lock(out_dir):
        runs_dir = out_dir / "runs"
        runs_dir.mkdir(parents=True, exist_ok=True)
        for stale in list(runs_dir.glob(".tmp-*")) + list(runs_dir.glob(".old-*")):
            shutil.rmtree(stale, ignore_errors=True)
        todo = [s for s in study.runs if run_state(runs_dir / s.run_id) != "ok"]
        skipped = len(study.runs) - len(todo)
        session = {"started_unix": time.time(), "backend": f"dask {dask}" if dask else f"local {workers}",
                   "command": " ".join(sys.argv), "cwd": os.getcwd(), "to_run": len(todo), "skipped": skipped}
        study_json = out_dir / "study.json"
        prev = read_json(study_json) or {}
        sessions = list(prev.get("sessions", []))[-49:]
        info = {"study": study.to_dict(), "versions": _versions(), "sessions": sessions + [session],
                "run_ids": [s.run_id for s in study.runs]}
        write_run_json(study_json, info)
        payloads = [{"run_id": s.run_id, "config": s.config, "scenario_path": s.scenario_path,
                     "out_dir": str(out_dir), "study": study.name, "timeout_s": study.timeout_s}
                    for s in todo]
        prog = _Progress(study, out_dir, skipped, progress, on_result)
        t0 = time.perf_counter()
        _STOPPING.clear()
        interrupted = False
        old_term = None
        if threading.current_thread() is threading.main_thread():
            # SLURM/cluster time limits send SIGTERM: stop like Ctrl-C (complete runs are kept)
            old_term = signal.signal(signal.SIGTERM, _raise_interrupt)
        try:
            if dask:
                _run_dask(dask, payloads, out_dir, prog.done)
            else:
                _run_local(workers, payloads, prog.done)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            if old_term is not None:
                signal.signal(signal.SIGTERM, old_term)
            prog.close()
            wall = time.perf_counter() - t0
            df = collect_results(study, out_dir)
            files = write_results(df, out_dir)
            sim, run_wall = _throughput(runs_dir, [] if interrupted else payloads)
            counts = prog.counts
            n_new = counts["ok"] + counts["failed"]
            session.update({"finished_unix": time.time(), "wall_s": wall, "ok": counts["ok"],
                            "failed": counts["failed"], "interrupted": interrupted,
                            "runs_per_hour": n_new / wall * 3600.0 if wall > 0 and n_new else None,
                            "sim_s": sim,
                            "sim_s_per_wall_s": sim / wall if wall > 0 and sim else None,
                            "sim_s_per_run_wall_s": sim / run_wall if run_wall > 0 else None})
            info["sessions"][-1] = session
            info["status_counts"] = {k: int(v) for k, v in df["status"].value_counts().items()}
            write_run_json(study_json, info)
        if interrupted:
            raise KeyboardInterrupt
        return SweepReport(total=len(study.runs), skipped=skipped, ok=counts["ok"], failed=counts["failed"],
                           interrupted=counts["interrupted"], wall_s=wall,
                           runs_per_hour=session["runs_per_hour"], sim_s_per_wall_s=session["sim_s_per_wall_s"],
                           results=files, failures=prog.failures)


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt


def _record_failure(out_dir: Path, rid: str, error: str) -> dict:
    runs = Path(out_dir) / "runs"
    tmp = runs / f".tmp-{rid}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir(parents=True)
    write_run_json(tmp / "failed.json", {"run_id": rid, "status": "failed", "error": one_line(error),
                                      "returncode": None, "finished_unix": time.time()})
    placed = place(tmp, runs / rid)
    return {"run_id": rid, "status": "failed" if placed else "ok", "error": one_line(error)}
