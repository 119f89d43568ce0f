"""The run process of a sweep (``python -m sumo_eacc.studies.sweep TMP_DIR FINAL_DIR``): the run
configuration in TMP_DIR/run.json becomes a ``RunRequest`` for the one runner
(``studies.runner.run_one``), its SUMO input variant in DIR/variants/<run_id>/; the finished
folder is placed at FINAL_DIR in one rename."""

from __future__ import annotations

import json
import math
import os
import signal
import sys
import time
from pathlib import Path

from ...errors import InputError, one_line
from .state import ERROR_PREFIX, PARENT_ENV, place, write_run_json


def _set_parent_death_signal() -> None:
    """Linux: die with the process (thread) that started us, so a killed sweep leaves no orphans."""
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6", use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    parent = os.environ.get(PARENT_ENV)
    if parent and parent.isdigit() and os.getppid() != int(parent):
        os._exit(143)   # the parent died before prctl took effect


def _cpu_s() -> float:
    import resource

    ru = resource.getrusage(resource.RUSAGE_SELF)
    return ru.ru_utime + ru.ru_stime


def request_for(meta: dict, tmp: Path, final: Path):
    """The ``RunRequest`` of a sweep run (its grid config in run.json): SUMO input variants in
    DIR/variants/<run_id>/ (stable paths in summary.json), results into ``tmp``."""
    from ..runner import RunRequest
    from ..variants import VARIANT_KEYS

    cfg = meta["config"]
    buses = cfg.get("buses")
    selection = buses is not None and (buses == "all" or str(buses).startswith("line:"))
    return RunRequest(
        scenario=meta["scenario_path"], controller=cfg["controller"], horizon=cfg["horizon"],
        prediction=cfg["prediction"], solver=cfg["solver"], solver_time_limit_ms=cfg["solver_time_limit_ms"],
        until_s=cfg["until_s"], seed=cfg["seed"], bus=None if selection else buses,
        buses=buses if selection else None, mass_kg=cfg["mass_kg"], drive=cfg.get("drive"),
        variant={k: cfg.get(k) for k in VARIANT_KEYS}, variant_dir=final.parent.parent / "variants" / meta["run_id"],
        out_dir=tmp, command=f"sumo-eacc sweep (run {meta['run_id']})",
        run_config={"sweep": {"run_id": meta["run_id"], "config": cfg, "study": meta.get("study"),
                              "mass_kg": cfg["mass_kg"]}})


def _child(tmp: Path, final: Path) -> int:
    from ..runner import run_one

    t_start = time.perf_counter()
    meta = json.loads((tmp / "run.json").read_text())
    result = run_one(request_for(meta, tmp, final)).sim
    sim_s = float(result.trace["time_s"].max()) if len(result.trace) else 0.0
    meta.update({
        "steps": result.steps, "sim_s": sim_s, "sim_wall_s": result.wall_s,
        "loop_steps_per_s": result.loop_steps_per_s if math.isfinite(result.loop_steps_per_s) else None,
        "process_wall_s": time.perf_counter() - t_start,
        "cpu_s": _cpu_s(),
        "wall_s": time.time() - float(meta["launched_unix"]), "finished_unix": time.time(),
        "notes": [n.splitlines()[0] for n in result.notes],
    })
    write_run_json(tmp / "run.json", meta)
    place(tmp, final)
    return 0


def child_main(argv: list[str]) -> int:
    """``python -m sumo_eacc.studies.sweep TMP_DIR FINAL_DIR``: run the config in TMP_DIR/run.json."""
    _set_parent_death_signal()
    if len(argv) != 2:
        print(ERROR_PREFIX + "usage: python -m sumo_eacc.studies.sweep TMP_DIR FINAL_DIR", file=sys.stderr)
        return 2
    try:
        return _child(Path(argv[0]), Path(argv[1]))
    except InputError as exc:
        print(ERROR_PREFIX + one_line(exc), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(ERROR_PREFIX + "interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the parent records it as a failed run
        import traceback

        traceback.print_exc()
        print(ERROR_PREFIX + one_line(f"{type(exc).__name__}: {exc}"), file=sys.stderr)
        return 1
