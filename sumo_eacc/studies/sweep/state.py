"""The state of a run folder (``run_state``), placing a finished folder in one rename
(``place``), the JSON files of a run, and what the parent and the run process share."""

from __future__ import annotations

import json
import os
import shutil
import uuid
from pathlib import Path

from ...provenance import write_json

#: the run process's last line on failure starts with this (the parent records what follows)
ERROR_PREFIX = "sweep-run error: "
#: the parent's pid, for the run process (it exits if the parent is already gone)
PARENT_ENV = "SUMO_EACC_SWEEP_PARENT"


def read_json(p: Path):
    try:
        with open(p) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def run_state(run_dir: Path) -> str | None:
    """'ok' (summary.json present and valid), 'failed' (failed.json), or None (not run)."""
    s = read_json(run_dir / "summary.json")
    if isinstance(s, dict) and "fuel_g" in s and "config" in s:
        return "ok"
    if (run_dir / "failed.json").is_file():
        return "failed"
    return None


def place(tmp: Path, final: Path) -> bool:
    """Move a finished tmp run folder into place atomically; a complete run already there wins."""
    try:
        os.rename(tmp, final)
        return True
    except OSError:
        pass
    if run_state(final) == "ok":
        shutil.rmtree(tmp, ignore_errors=True)
        return False
    old = final.parent / f".old-{final.name}-{uuid.uuid4().hex[:8]}"
    try:
        os.rename(final, old)
    except FileNotFoundError:
        pass
    os.rename(tmp, final)
    shutil.rmtree(old, ignore_errors=True)
    return True


def write_run_json(p: Path, obj) -> None:
    """run.json / failed.json (strict JSON: no NaN)."""
    write_json(p, obj, allow_nan=False, default=str)
