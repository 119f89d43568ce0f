"""Study schema and canonical run ids: a study TOML (``[study]`` + ``[grid]``) validated into a
``Study`` whose runs are the canonical configurations of the grid.

``RUN_KEYS`` are the run options (the columns of the results table, in order); ``canonical``
fills the defaults and drops MPC-only options for SUMO's peers, so ``run_id`` (12 hex chars of
the sha256 of the canonical sorted JSON) is the same for every spelling of the same run. The
names a value may take come from ``studies.registry``.
"""

from __future__ import annotations

import hashlib
import json
import math
import tomllib
from dataclasses import dataclass, field
from itertools import product
from pathlib import Path

from ...errors import InputError, one_line
from .. import registry
from ..registry import CONTROLLERS, PEERS, PREDICTIONS  # noqa: F401 - the one registry
from ...mpc.settings import DRIVE_STYLES

# every run option, in column order; None = the scenario's / run command's default
RUN_KEYS = ("scenario", "controller", "horizon", "prediction", "solver", "solver_time_limit_ms",
            "until_s", "seed", "buses", "mass_kg", "dwell_s", "offset_shift_s", "demand_scale", "drive")
#: keys added after studies were run: left out of a run's id while unset, so the ids (and the
#: finished runs) of those studies stay valid
LATER_KEYS = ("drive",)
#: options a SUMO peer ignores (None in its canonical config)
MPC_ONLY = tuple(k for k in registry.MPC_ONLY_OPTIONS if k in RUN_KEYS)
DEFAULTS = {"controller": "hmpc", "seed": 42}
STUDY_KEYS = {"name": str, "description": str, "until_s": (int, float), "reference": str,
              "timeout_s": (int, float)}
MAX_RUNS = 100_000
ID_LEN = 12


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _num(key, v, lo=None, hi=None, lo_open=False, integer=False):
    if integer:
        if not isinstance(v, int) or isinstance(v, bool):
            raise InputError(f"[grid] {key} must be an integer, got {v!r}")
    elif not _is_num(v):
        raise InputError(f"[grid] {key} must be a number, got {v!r}")
    if not math.isfinite(v):
        raise InputError(f"[grid] {key} must be finite, got {v!r}")
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise InputError(f"[grid] {key} must be {'>' if lo_open else '>='} {lo:g}, got {v!r}")
    if hi is not None and v > hi:
        raise InputError(f"[grid] {key} must be <= {hi:g}, got {v!r}")
    return int(v) if integer else float(v)


def _text(key, v):
    if not isinstance(v, str) or not v.strip():
        raise InputError(f"[grid] {key} must be a non-empty string, got {v!r}")
    return v.strip()




def _mass(key, v):
    m = _num(key, v, lo=0, lo_open=True)
    lo, hi = registry.MASS_RANGE_KG   # bus.params.BusParams's plausible range
    if not lo <= m <= hi:
        raise InputError(f"[grid] {key}: bus parameter mass_kg={v!r} is outside the plausible range [{lo:g}, {hi:g}]")
    return m


def _solver(key, v):
    s = _text(key, v)
    try:
        return registry.check_solver(s)
    except InputError as exc:
        raise InputError(f"[grid] {exc}") from None


def _choice(choices):
    def check(key, v):
        s = _text(key, v).lower()
        if s not in choices:
            raise InputError(f"[grid] unknown {key} {v!r}; choose from {', '.join(choices)}")
        return s
    return check




def _horizon(key, v):
    n = _num(key, v, integer=True)
    lo, hi = registry.HORIZON_RANGE
    if not lo <= n <= hi:
        raise InputError(f"[grid] horizon must be an integer in [{lo}, {hi}], got {v!r}")
    return n


VALIDATORS = {
    "scenario": _text,
    "controller": _choice(CONTROLLERS),
    "horizon": _horizon,
    "prediction": _choice(PREDICTIONS),
    "solver": _solver,
    "solver_time_limit_ms": lambda k, v: _num(k, v, lo=0, hi=600_000, lo_open=True),
    "until_s": lambda k, v: _num(k, v, lo=0, hi=1e6, lo_open=True),
    "seed": lambda k, v: _num(k, v, lo=0, hi=2**31 - 1, integer=True),
    "buses": _text,
    "mass_kg": _mass,
    "dwell_s": lambda k, v: _num(k, v, lo=0, hi=3600),
    "offset_shift_s": lambda k, v: _num(k, v, lo=-3600, hi=3600),
    "demand_scale": lambda k, v: _num(k, v, lo=0, hi=20, lo_open=True),
    "drive": _choice(tuple(DRIVE_STYLES)),
}
assert set(VALIDATORS) == set(RUN_KEYS)


# --------------------------------------------------------------------------------- canonical
def canonical(config: dict) -> dict:
    """Every key of RUN_KEYS, defaults filled, MPC-only options dropped (None) for SUMO peers."""
    out = {k: config.get(k, DEFAULTS.get(k)) for k in RUN_KEYS}
    unknown = set(config) - set(RUN_KEYS)
    if unknown:
        raise InputError(f"unknown run option(s): {', '.join(sorted(unknown))}")
    if out["controller"] in PEERS:
        for k in MPC_ONLY:
            out[k] = None
    if out["buses"] is not None and out["buses"].lower() == "all":
        out["buses"] = "all"
    if out["drive"] == "eco":   # the default style: the same run as no style (and its id)
        out["drive"] = None
    return out


def canonical_json(config: dict) -> str:
    c = canonical(config)
    for k in LATER_KEYS:
        if c[k] is None:
            del c[k]
    return json.dumps(c, sort_keys=True, separators=(",", ":"), allow_nan=False)


def run_id(config: dict) -> str:
    """Short stable id: sha256 of the canonical configuration as sorted compact JSON."""
    return hashlib.sha256(canonical_json(config).encode()).hexdigest()[:ID_LEN]


def reference_config(config: dict, reference: str) -> dict:
    """The run a config's savings are computed against: same settings, the reference controller."""
    ref = dict(canonical(config))
    ref["controller"] = reference
    return canonical(ref)


def expand_grid(grid: dict, until_cap: float | None = None) -> list[dict]:
    """Canonical configs of the Cartesian product, deduplicated (peers collapse over MPC options)."""
    keys = [k for k in RUN_KEYS if k in grid]
    seen: set[str] = set()
    out: list[dict] = []
    for values in product(*(grid[k] for k in keys)):
        cfg = dict(zip(keys, values))
        if until_cap is not None:
            cfg["until_s"] = min(cfg["until_s"], until_cap) if cfg.get("until_s") is not None else until_cap
        cfg = canonical(cfg)
        rid = run_id(cfg)
        if rid not in seen:
            seen.add(rid)
            out.append(cfg)
    return out



# ------------------------------------------------------------------------------------- study
@dataclass(frozen=True)
class StudyRun:
    """One run of a study: its id, canonical configuration and resolved scenario path."""

    run_id: str
    config: dict
    scenario_path: str          # resolved (absolute when found), passed to load_scenario


@dataclass(frozen=True)
class Study:
    name: str
    description: str
    path: Path
    until_s: float | None
    reference: str | None
    timeout_s: float | None
    grid: dict                  # key -> tuple of validated values
    runs: tuple[StudyRun, ...]
    doc: dict = field(default_factory=dict)
    sha256: str = ""
    grid_points: int = 0

    def to_dict(self) -> dict:
        return {"name": self.name, "description": self.description, "path": str(self.path),
                "sha256": self.sha256, "until_s": self.until_s, "reference": self.reference,
                "timeout_s": self.timeout_s, "grid": {k: list(v) for k, v in self.grid.items()},
                "grid_points": self.grid_points, "runs": len(self.runs), "toml": self.doc}


def resolve_scenario(text: str, study_dir: Path) -> str:
    """cwd-relative, then study-file-relative; otherwise as given (a network name or a missing path)."""
    p = Path(text).expanduser()
    if p.is_absolute():
        return str(p)
    for base in (Path.cwd(), study_dir):
        if (base / p).exists():
            return str((base / p).resolve())
    return text


def load_study(path) -> Study:
    path = Path(path)
    if path.is_dir():
        raise InputError(f"{path}: is a folder; give a study .toml file")
    if not path.is_file():
        raise InputError(f"study file not found: {path}")
    raw = path.read_bytes()
    try:
        doc = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{path}: malformed TOML: {one_line(exc)}") from None
    for section in doc:
        if section not in ("study", "grid"):
            raise InputError(f"{path}: unknown section [{section}] (allowed: study, grid)")
        if not isinstance(doc[section], dict):
            raise InputError(f"{path}: '{section}' must be a table [{section}]")
    st = doc.get("study", {})
    for key, val in st.items():
        if key not in STUDY_KEYS:
            raise InputError(f"{path}: unknown key '{key}' in [study] (allowed: {', '.join(STUDY_KEYS)})")
        typ = STUDY_KEYS[key]
        if not isinstance(val, typ) or isinstance(val, bool):
            raise InputError(f"{path}: [study] {key} must be a {'number' if typ != str else 'string'}, got {val!r}")
    name = st.get("name", path.stem)
    if not name.strip():
        raise InputError(f"{path}: [study] name must not be empty")
    until = st.get("until_s")
    if until is not None and not (math.isfinite(until) and 0 < until <= 1e6):
        raise InputError(f"{path}: [study] until_s must be in (0, 1e6], got {until!r}")
    until = float(until) if until is not None else None
    timeout = st.get("timeout_s")
    if timeout is not None and not (math.isfinite(timeout) and timeout > 0):
        raise InputError(f"{path}: [study] timeout_s must be a positive number, got {timeout!r}")
    if "grid" not in doc:
        raise InputError(f"{path}: missing [grid] table (the run options to vary)")
    grid: dict[str, tuple] = {}
    for key, val in doc["grid"].items():
        if key not in VALIDATORS:
            raise InputError(f"{path}: unknown key '{key}' in [grid] (allowed: {', '.join(RUN_KEYS)})")
        vals = val if isinstance(val, list) else [val]
        if not vals:
            raise InputError(f"{path}: [grid] {key} is an empty list (the grid would be empty)")
        try:
            checked = tuple(VALIDATORS[key](key, v) for v in vals)
        except InputError as exc:
            raise InputError(f"{path}: {exc}") from None
        if len(set(checked)) != len(checked):
            raise InputError(f"{path}: [grid] {key} lists a value twice: {vals!r}")
        grid[key] = checked
    if "scenario" not in grid:
        raise InputError(f"{path}: [grid] needs at least one scenario")
    points = math.prod(len(v) for v in grid.values())
    if points > MAX_RUNS:
        raise InputError(f"{path}: the grid has {points} points (max {MAX_RUNS})")
    controllers = grid.get("controller", (DEFAULTS["controller"],))
    reference = st.get("reference")
    if reference is not None:
        reference = reference.lower()
        if reference not in CONTROLLERS:
            raise InputError(f"{path}: [study] unknown reference controller {st['reference']!r}")
        if reference not in controllers:
            raise InputError(f"{path}: [study] reference '{reference}' is not among the [grid] controllers "
                             f"({', '.join(controllers)})")
    elif "sumo" in controllers and len(controllers) > 1:
        reference = "sumo"
    configs = expand_grid(grid, until)
    study_dir = path.resolve().parent
    runs = tuple(StudyRun(run_id(c), c, resolve_scenario(c["scenario"], study_dir)) for c in configs)
    return Study(name=name, description=st.get("description", ""), path=path.resolve(), until_s=until,
                 reference=reference, timeout_s=timeout, grid=grid, runs=runs, doc=doc,
                 sha256=hashlib.sha256(raw).hexdigest(), grid_points=points)
