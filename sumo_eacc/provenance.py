"""What produced a result: package versions, solvers, git commit (for ``summary.json``), and the
machine it ran on (``machine_info``: ``paper``'s results.json and the ``bench`` recordings)."""

from __future__ import annotations

import os
import platform
import subprocess
from functools import lru_cache
from importlib import metadata
from pathlib import Path

from .config import REPO_ROOT


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


@lru_cache(maxsize=1)
def git_commit() -> dict | None:
    """{'commit': sha, 'dirty': bool} of the repository, or None outside a git checkout."""
    try:
        sha = subprocess.run(["git", "-C", str(REPO_ROOT), "rev-parse", "HEAD"], capture_output=True,
                             text=True, timeout=5)
        if sha.returncode != 0:
            return None
        st = subprocess.run(["git", "-C", str(REPO_ROOT), "status", "--porcelain", "--untracked-files=no"],
                            capture_output=True, text=True, timeout=5)
        return {"commit": sha.stdout.strip(), "dirty": bool(st.stdout.strip())}
    except (OSError, subprocess.SubprocessError):
        return None


def machine_info() -> dict:
    """The machine a result was measured on: CPU model and clock, logical and usable CPUs, memory,
    load average now (the one reader of /proc/cpuinfo and /proc/meminfo; every field None or
    "unknown" where the platform does not say)."""
    model, mhz = None, None
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            low = line.lower()
            if low.startswith("model name") and model is None:
                model = line.split(":", 1)[1].strip()
            elif low.startswith("cpu mhz") and mhz is None:
                mhz = float(line.split(":", 1)[1])
    except (OSError, ValueError):
        pass
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    try:
        load = [round(x, 2) for x in os.getloadavg()]
    except OSError:
        load = None
    mem = None
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith("MemTotal"):
                mem = round(int(line.split()[1]) / 1024 / 1024, 1)
    except (OSError, ValueError):
        pass
    return {"cpu_model": model or platform.processor() or "unknown", "cpu_mhz": mhz, "logical_cpus": os.cpu_count(),
            "usable_cpus": usable, "mem_gb": mem, "load_avg_1_5_15": load, "platform": platform.platform(),
            "python": platform.python_version()}


@lru_cache(maxsize=1)
def installed_solvers() -> tuple[str, ...]:
    try:
        import cvxpy

        return tuple(sorted(cvxpy.installed_solvers()))
    except Exception:  # noqa: BLE001 - provenance must never fail a run
        return ()


def versions(solver_used: str | None = None, with_solvers: bool = True) -> dict:
    """Versions of everything that can change a result."""
    from . import __version__

    out = {
        "sumo-eacc": __version__,
        "python": platform.python_version(),
        "sumo": _version("eclipse-sumo"),
        "libsumo": _version("libsumo"),
        "sumolib": _version("sumolib"),
        "cvxpy": _version("cvxpy"),
        "numpy": _version("numpy"),
        "pandas": _version("pandas"),
        "pyarrow": _version("pyarrow"),
        "solvers_installed": list(installed_solvers()) if with_solvers else None,
        "solver_used": solver_used,
        "git": git_commit(),
    }
    for dist in ("pyscipopt", "daqp", "gurobipy", "highspy"):
        v = _version(dist)
        if v:
            out[dist] = v
    return out


def versions_line(v: dict) -> str:
    """``versions()`` in one line for a Markdown result file (sumo-eacc, SUMO, cvxpy, python, git)."""
    git = v.get("git") or {}
    return (f"sumo-eacc {v.get('sumo-eacc')}, SUMO {v.get('sumo')}, cvxpy {v.get('cvxpy')}, python {v.get('python')}; "
            f"git {str(git.get('commit', '?'))[:10]}" + (" (dirty)" if git.get("dirty") else ""))


@lru_cache(maxsize=1)
def code_digest() -> str:
    """Digest of the package's source code (every ``sumo_eacc/**/*.py``): a cached result (a reused
    compare/sweep run folder, a benchmark recording) made by other code is not reused."""
    import hashlib

    h = hashlib.sha1()
    pkg = Path(__file__).resolve().parent
    for f in sorted(pkg.rglob("*.py")):
        h.update(str(f.relative_to(pkg)).encode())
        h.update(f.read_bytes())
    return h.hexdigest()[:12]


def atomic_write(path, content) -> Path:
    """Write ``path`` whole or not at all, the one atomic writer of the package: into a temp file
    in the same folder (a dotfile ending in ``.tmp``), then ``os.replace``; an interrupt at any
    point leaves the previous complete file and no temp. ``content``: text, bytes, or a function
    that writes the temp path it is given (``fig.savefig``, ``DataFrame.to_parquet``, an XML
    tree's ``write``; formats are then explicit, the temp name has no meaningful suffix).
    The file is readable by everyone (0644), as every output. Returns ``path``."""
    import tempfile

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=str(path.parent))
    try:
        if callable(content):
            os.close(fd)
            content(Path(tmp))
        else:
            with os.fdopen(fd, "wb") as fh:
                fh.write(content.encode() if isinstance(content, str) else content)
        os.chmod(tmp, 0o644)   # mkstemp makes 0600
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def write_json(path, obj, **dump_kw) -> Path:
    """``obj`` as indented JSON (``atomic_write``); ``dump_kw`` go to ``json.dumps``."""
    import json

    return atomic_write(path, json.dumps(obj, **{"indent": 2, **dump_kw}) + "\n")
