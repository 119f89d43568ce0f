"""Shared helpers of the reliability tests (issue #8): CLI runners that insist on one clean line."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "mpc"))   # closed_loop.py (SUMO-free loop)
sys.path.insert(0, str(HERE))


def cli_proc(*args, env: dict | None = None, timeout: float = 240, cwd=None) -> subprocess.CompletedProcess:
    """``python -m sumo_eacc ARGS`` in a fresh process (libsumo: one simulation per process)."""
    full_env = dict(os.environ)
    full_env.update(env or {})
    return subprocess.run([sys.executable, "-m", "sumo_eacc", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, env=full_env, cwd=cwd)


def one_line_error(command: str, returncode: int, stderr: str) -> str:
    """The single ``sumo-eacc CMD: error: ...`` line; fails on a traceback or on several lines."""
    assert "Traceback" not in stderr, stderr[-3000:]
    assert returncode == 2, (returncode, stderr[-3000:])
    lines = [ln for ln in stderr.strip().splitlines() if ln.strip()]
    assert len(lines) == 1, stderr
    assert lines[0].startswith(f"sumo-eacc {command}: error: "), lines[0]
    return lines[0]


@pytest.fixture
def proc_error():
    def check(command: str, *args, env=None, timeout=240, cwd=None) -> str:
        r = cli_proc(command, *args, env=env, timeout=timeout, cwd=cwd)
        return one_line_error(command, r.returncode, r.stderr)
    return check


@pytest.fixture
def inproc_error(capsys):
    from sumo_eacc.cli import main

    def check(command: str, *args) -> str:
        rc = main([command, *map(str, args)])
        err = capsys.readouterr().err
        return one_line_error(command, rc, err)
    return check
