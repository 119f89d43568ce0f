"""Scenario studies: a Cartesian grid of co-simulation runs, each in a fresh process, resumable.

API
---
``load_study(path) -> Study``            parse + validate a study TOML (InputError, one line)
``expand_grid(grid, until_cap) -> list``  canonical run configs (deduplicated, in grid order)
``run_id(config) -> str``                 12 hex chars of sha256 of the canonical sorted JSON
``run_study(study, out_dir, ...)``        execute what is missing, write results + study.json
``collect_results(study, out_dir)``       the results table (one row per run) from the run folders
``execute_run(payload) -> dict``          one run in a fresh ``python -m sumo_eacc.studies.sweep``
                                          subprocess (the unit of work of both backends)

Layout of ``DIR``::

    DIR/study.json               provenance: versions, study config, sessions, throughput
    DIR/results.parquet|.csv     one row per run (written atomically)
    DIR/runs/<run_id>/           run.json (config + timing), summary.json, trace.parquet, log.txt
    DIR/runs/<run_id>/           ... or failed.json + run.json + log.txt for a failed run
    DIR/runs/.tmp-<run_id>-*     a run in progress (renamed into place when complete)
    DIR/variants/<run_id>/       SUMO input variant of a run with dwell_s/offset_shift_s/demand_scale

A run folder appears in one ``os.rename`` when the run is complete, so a killed sweep leaves
only complete runs (plus stale ``.tmp-*`` folders, removed by the next sweep). Rerunning the
same command skips every run whose ``summary.json`` is present and valid and retries failed ones.

Run parameters that SUMO's files define (``dwell_s``, ``offset_shift_s``, ``demand_scale``) are
applied by writing a *variant* of the scenario into ``DIR/variants/<run_id>/``: a
sumocfg that points at the original files, plus modified copies of only the files that change
(bus route file with new stop durations, an additional file with every tlLogic re-loaded as
program ``sweep_shift`` with shifted offset, ``<scale>`` for the demand with the buses and the
lead exempted through their vType ``scale``). ``mass_kg`` goes to the run as
``BusParams(mass_kg=…)``: the MPC plans with it and the fuel accounting uses it (``sumo-eacc run
--mass-kg``, ``RunOptions.bus_params``).
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import fcntl
import hashlib
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
import tomllib
import uuid
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from itertools import product
from pathlib import Path

from ..errors import InputError
from ..provenance import atomic_write, write_json
from .savings import decompose, fuel_savings_pct, incomplete_reason

# ------------------------------------------------------------------------------------ options
from ..cosim.peers import CONTROLLERS, PEERS  # the one registry of controller names (peers: SUMO drives)
PREDICTIONS = ("pmpc", "ftmpc", "constant-accel")
KNOWN_SOLVERS = ("DAQP_BNB", "GUROBI", "SCIP", "CLARABEL", "OSQP", "DAQP", "HIGHS", "ECOS")
MPC_ONLY = ("horizon", "prediction", "solver", "solver_time_limit_ms")

# every run option, in column order; None = the scenario's / run command's default
RUN_KEYS = ("scenario", "controller", "horizon", "prediction", "solver", "solver_time_limit_ms",
            "until_s", "seed", "buses", "mass_kg", "dwell_s", "offset_shift_s", "demand_scale")
DEFAULTS = {"controller": "hmpc", "seed": 42}
STUDY_KEYS = {"name": str, "description": str, "until_s": (int, float), "reference": str,
              "timeout_s": (int, float)}
MAX_RUNS = 100_000
ID_LEN = 12

#: where a run's saving comes from (``studies.savings.decompose``), percentage points of the reference's fuel
DECOMPOSITION_COLUMNS = {"savings_standstill_pp": "standstill_engine_off_g", "savings_glide_pp": "glide_g",
                         "savings_coast_pp": "coast_to_stop_g", "savings_profile_pp": "speed_profile_g",
                         "savings_restart_pp": "restart_g"}
METRIC_COLUMNS = ("fuel_g", "fuel_l_per_100km", "distance_km", "trip_time_s", "savings_pct",
                  "collisions", "red_light_violations", "bus_stops_missed", "min_gap_margin_m",
                  "emergency_brakes", "fallbacks", "solve_ms_median", "solve_ms_p95", "n_buses",
                  "sim_s", "wall_s", "route_fraction", "arrival_s", "stalled_s") + tuple(DECOMPOSITION_COLUMNS)
#: liveness of a run (summary keys, docs/outputs.md) and why its savings are n/a
LIVENESS_COLUMNS = ("route_completed", "route_note", "savings_note")
RESULT_COLUMNS = ("run_id", "status") + RUN_KEYS + METRIC_COLUMNS + LIVENESS_COLUMNS + ("error",)
INT_COLUMNS = ("horizon", "seed", "collisions", "red_light_violations", "bus_stops_missed",
               "emergency_brakes", "fallbacks", "n_buses")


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
    from ..bus.params import BusParams

    try:
        BusParams(mass_kg=m)
    except InputError as exc:
        raise InputError(f"[grid] {key}: {exc}") from None
    return m


def _solver(key, v):
    s = _text(key, v)
    if s.lower() == "default":
        return None
    for k in KNOWN_SOLVERS:
        if s.upper() == k:
            return k
    raise InputError(f"[grid] unknown solver {v!r}; choose from default, {', '.join(KNOWN_SOLVERS)}")


def _choice(choices):
    def check(key, v):
        s = _text(key, v).lower()
        if s not in choices:
            raise InputError(f"[grid] unknown {key} {v!r}; choose from {', '.join(choices)}")
        return s
    return check


def _horizon(key, v):
    n = _num(key, v, integer=True)
    if not 2 <= n <= 60:
        raise InputError(f"[grid] horizon must be an integer in [2, 60], got {v!r}")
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
    return out


def canonical_json(config: dict) -> str:
    return json.dumps(canonical(config), sort_keys=True, separators=(",", ":"), allow_nan=False)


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
class RunSpec:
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
    runs: tuple[RunSpec, ...]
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


def _one_line(text) -> str:
    return " ".join(str(text).split())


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
        raise InputError(f"{path}: malformed TOML: {_one_line(exc)}") from None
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
    runs = tuple(RunSpec(run_id(c), c, resolve_scenario(c["scenario"], study_dir)) for c in configs)
    return Study(name=name, description=st.get("description", ""), path=path.resolve(), until_s=until,
                 reference=reference, timeout_s=timeout, grid=grid, runs=runs, doc=doc,
                 sha256=hashlib.sha256(raw).hexdigest(), grid_points=points)


# --------------------------------------------------------------------------------- run state
def _read_json(p: Path):
    try:
        with open(p) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def run_state(run_dir: Path) -> str | None:
    """'ok' (summary.json present and valid), 'failed' (failed.json), or None (not run)."""
    s = _read_json(run_dir / "summary.json")
    if isinstance(s, dict) and "fuel_g" in s and "config" in s:
        return "ok"
    if (run_dir / "failed.json").is_file():
        return "failed"
    return None


def _place(tmp: Path, final: Path) -> bool:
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


def _write_json(p: Path, obj) -> None:
    write_json(p, obj, allow_nan=False, default=str)


# ----------------------------------------------------------------------------- one run (parent)
_STOPPING = threading.Event()
_CHILDREN: set = set()
_CHILDREN_LOCK = threading.Lock()
ERROR_PREFIX = "sweep-run error: "
PARENT_ENV = "SUMO_EACC_SWEEP_PARENT"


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
    _write_json(tmp / "run.json", meta)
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
        _write_json(tmp / "run.json", meta)
        (tmp / "log.txt").write_text(text)
    for p in tmp.iterdir():   # keep run.json + log.txt, drop partial results
        if p.name not in ("run.json", "log.txt"):
            shutil.rmtree(p) if p.is_dir() else p.unlink()
    _write_json(tmp / "failed.json", {"run_id": rid, "status": "failed", "error": _one_line(error),
                                      "returncode": rc, "wall_s": wall, "finished_unix": time.time()})
    placed = _place(tmp, final)
    return {"run_id": rid, "status": "failed" if placed else "ok", "error": _one_line(error), "wall_s": wall}


def _kill_children() -> None:
    with _CHILDREN_LOCK:
        procs = list(_CHILDREN)
    for p in procs:
        with contextlib.suppress(OSError):
            p.terminate()


# ------------------------------------------------------------------------------ one run (child)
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


def _fmt_num(x: float) -> str:
    return f"{x:.10g}"


def _vehicle_elements(root: ET.Element):
    for kind in ("vehicle", "trip", "flow"):
        yield from root.iter(kind)


def _write_xml(tree: ET.ElementTree, path: Path) -> None:
    ET.indent(tree)
    atomic_write(path, lambda tmp: tree.write(tmp, encoding="UTF-8", xml_declaration=True))


def build_variant(scenario, cfg: dict, folder: Path):
    """A Scenario whose SUMO files realize dwell_s / offset_shift_s / demand_scale (module doc)."""
    dwell, shift, scale = cfg.get("dwell_s"), cfg.get("offset_shift_s"), cfg.get("demand_scale")
    if dwell is None and shift is None and scale is None:
        return scenario, []
    folder.mkdir(parents=True, exist_ok=True)
    notes: list[str] = []
    files = list(scenario.route_files) + list(scenario.additional_files)
    trees = {p: ET.parse(p) for p in files}
    vtypes: dict[str, tuple[Path, ET.Element, ET.Element]] = {}   # id -> (file, parent, element)
    for p, t in trees.items():
        for parent in t.getroot().iter():
            for el in list(parent):
                if el.tag == "vType" and el.get("id"):
                    vtypes[el.get("id")] = (p, parent, el)
    routes = {el.get("id"): (p, el) for p, t in trees.items() for el in t.getroot().iter("route") if el.get("id")}

    def vclass(veh) -> str:
        t = veh.get("type", "DEFAULT_VEHTYPE")
        if t in vtypes:
            return vtypes[t][2].get("vClass", "passenger")
        return "bus" if t == "DEFAULT_BUSTYPE" else "passenger"

    vehicles = [(p, v) for p, t in trees.items() for v in _vehicle_elements(t.getroot())]
    changed: set[Path] = set()
    if dwell is not None:
        n = 0
        for p, veh in vehicles:
            if vclass(veh) != "bus":
                continue
            stops = list(veh.iter("stop"))
            rp = routes.get(veh.get("route", ""))
            if rp is not None:
                stops += list(rp[1].iter("stop"))
                changed.add(rp[0])
            for s in stops:
                s.set("duration", _fmt_num(dwell))
                s.attrib.pop("until", None)
                n += 1
            if stops:
                changed.add(p)
        if n == 0:
            raise InputError(f"dwell_s: scenario {scenario.name} has no bus <stop> to change")
        notes.append(f"dwell_s: {n} bus stops set to {dwell:g} s")
    if scale is not None:
        exempt = [(p, v) for p, v in vehicles if vclass(v) == "bus" or v.get("id") == scenario.lead_id]
        exempt_ids = {id(v) for _, v in exempt}
        used_by_others = {v.get("type", "DEFAULT_VEHTYPE") for _, v in vehicles if id(v) not in exempt_ids}
        done: dict[str, str] = {}
        for p, veh in exempt:
            t = veh.get("type", "DEFAULT_VEHTYPE")
            if t not in done:
                if t not in vtypes:
                    raise InputError(f"demand_scale: vehicle {veh.get('id')} uses the built-in type {t}; "
                                     "give it an explicit <vType> so it can be exempted from scaling")
                fp, parent, el = vtypes[t]
                target = el
                if t in used_by_others:   # shared with scaled traffic: give the exempt ones a copy
                    target = copy.deepcopy(el)
                    target.set("id", f"{t}__unscaled")
                    parent.insert(list(parent).index(el) + 1, target)
                old = float(target.get("scale", "1"))
                # x(1 + 1e-9): SUMO's quota floors scale·count; never lose a bus to rounding
                target.set("scale", _fmt_num(old / scale * (1 + 1e-9)))
                done[t] = target.get("id")
                changed.add(fp)
            if done[t] != t:
                veh.set("type", done[t])
                changed.add(p)
        notes.append(f"demand_scale: SUMO --scale {scale:g}; exempt: {', '.join(sorted(v.get('id') for _, v in exempt))}")
    new_paths: dict[Path, Path] = {}
    for i, p in enumerate(files):
        if p in changed:
            q = folder / f"{i:02d}_{p.name}"
            _write_xml(trees[p], q)
            new_paths[p] = q
    route_files = [new_paths.get(p, p) for p in scenario.route_files]
    add_files = [new_paths.get(p, p) for p in scenario.additional_files]
    if shift is not None:
        add = ET.Element("additional")
        n = 0
        for _, el in ET.iterparse(scenario.net_file, events=("end",)):
            if el.tag != "tlLogic":
                continue
            cycle = sum(float(ph.get("duration", "0")) for ph in el.iter("phase"))
            tl = ET.SubElement(add, "tlLogic", dict(el.attrib))
            tl.set("programID", "sweep_shift")
            off = float(el.get("offset", "0")) + shift
            tl.set("offset", _fmt_num(off % cycle if cycle > 0 else off))
            for child in el:
                tl.append(copy.deepcopy(child))
            n += 1
        if n == 0:
            raise InputError(f"offset_shift_s: the network of {scenario.name} has no traffic lights")
        q = folder / "sweep_offsets.add.xml"
        _write_xml(ET.ElementTree(add), q)
        add_files.append(q)
        notes.append(f"offset_shift_s: {n} traffic-light programs re-loaded with offset + {shift:g} s (mod cycle)")
    # the variant sumocfg: original options, file options pointing at original or modified files
    cfg_root = ET.parse(scenario.sumocfg).getroot()
    base = scenario.sumocfg.parent
    file_opts = {"net-file": [scenario.net_file], "route-files": route_files, "additional-files": add_files}
    for el in cfg_root.iter():
        if el.tag in file_opts:
            el.set("value", ",".join(str(Path(x).resolve()) for x in file_opts.pop(el.tag)))
        elif el.get("value") and el.tag.endswith("-file") and not Path(el.get("value")).is_absolute():
            el.set("value", str((base / el.get("value")).resolve()))
    inp = cfg_root.find("input")
    if inp is None:
        inp = ET.SubElement(cfg_root, "input")
    for tag, paths in file_opts.items():   # options the original cfg did not have
        if paths:
            ET.SubElement(inp, tag, value=",".join(str(Path(x).resolve()) for x in paths))
    if scale is not None:
        for el in list(cfg_root.iter("scale")):
            for parent in cfg_root.iter():
                if el in list(parent):
                    parent.remove(el)
        proc = cfg_root.find("processing")
        if proc is None:
            proc = ET.SubElement(cfg_root, "processing")
        ET.SubElement(proc, "scale", value=_fmt_num(scale))
    cfg_path = folder / scenario.sumocfg.name
    _write_xml(ET.ElementTree(cfg_root), cfg_path)
    overrides = dict(scenario.controller_overrides)
    if dwell is not None:
        overrides["dwell_s"] = float(dwell)
    variant = dataclasses.replace(scenario, sumocfg=cfg_path, route_files=tuple(route_files),
                                  additional_files=tuple(add_files), controller_overrides=overrides,
                                  notes=tuple(scenario.notes) + tuple(notes))
    return variant, notes


def _cpu_s() -> float:
    import resource

    ru = resource.getrusage(resource.RUSAGE_SELF)
    return ru.ru_utime + ru.ru_stime


def _child(tmp: Path, final: Path) -> int:
    from argparse import Namespace

    from ..commands import run as run_cmd
    from ..cosim.driver import RunOptions, run_simulation
    from ..scenario import load_scenario

    t_start = time.perf_counter()
    meta = json.loads((tmp / "run.json").read_text())
    cfg = meta["config"]
    ctrl = cfg["controller"]
    args = Namespace(controller=ctrl, horizon=cfg["horizon"], prediction=cfg["prediction"],
                     solver=cfg["solver"], solver_time_limit_ms=cfg["solver_time_limit_ms"],
                     until=cfg["until_s"], seed=cfg["seed"], trace_format="parquet",
                     buses="all" if cfg["buses"] == "all" else None, mass_kg=cfg["mass_kg"])
    v = run_cmd.validate(args)
    bus = cfg["buses"] if cfg["buses"] not in (None, "all") else None
    scenario = load_scenario(meta["scenario_path"], bus=bus, buses_all=cfg["buses"] == "all")
    # SUMO input variants live beside the runs (stable paths in summary.json), one folder per run
    scenario, notes = build_variant(scenario, cfg, final.parent.parent / "variants" / meta["run_id"])
    factory, settings = run_cmd.controller_factory(
        v["controller"], v["horizon"], v["prediction"], v["solver"], v["time_limit_ms"],
        scenario.controller_overrides if v["controller"] in ("hmpc", "baseline") else {},
        bus_params=v["bus_params"])
    run_config = {
        "command": f"sumo-eacc sweep (run {meta['run_id']})", "controller_name": v["controller"],
        "horizon": settings.horizon if settings is not None else 0, "solver_requested": v["solver"],
        "solver_time_limit_ms": v["time_limit_ms"], "settings": settings.to_dict() if settings else None,
        "sweep": {"run_id": meta["run_id"], "config": cfg, "study": meta.get("study"),
                  "mass_kg": cfg["mass_kg"], "variant_notes": notes},
    }
    opts = RunOptions(until_s=v["until"], seed=v["seed"] if v["seed"] is not None else 42,
                      prediction=settings.prediction if settings is not None else None,
                      progress=False, out_dir=tmp, trace_format="parquet", run_config=run_config,
                      bus_params=v["bus_params"])
    result = run_simulation(scenario, factory, opts)
    sim_s = float(result.trace["time_s"].max()) if len(result.trace) else 0.0
    meta.update({
        "steps": result.steps, "sim_s": sim_s, "sim_wall_s": result.wall_s,
        "loop_steps_per_s": result.loop_steps_per_s if math.isfinite(result.loop_steps_per_s) else None,
        "process_wall_s": time.perf_counter() - t_start,
        "cpu_s": _cpu_s(),
        "wall_s": time.time() - float(meta["launched_unix"]), "finished_unix": time.time(),
        "notes": [n.splitlines()[0] for n in result.notes],
    })
    _write_json(tmp / "run.json", meta)
    _place(tmp, final)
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
        print(ERROR_PREFIX + _one_line(exc), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(ERROR_PREFIX + "interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the parent records it as a failed run
        import traceback

        traceback.print_exc()
        print(ERROR_PREFIX + _one_line(f"{type(exc).__name__}: {exc}"), file=sys.stderr)
        return 1


# ------------------------------------------------------------------------------------ results
def _row(spec: RunSpec, run_dir: Path) -> dict:
    row = {"run_id": spec.run_id, "status": "pending", **{k: spec.config.get(k) for k in RUN_KEYS}}
    for k in METRIC_COLUMNS + LIVENESS_COLUMNS:
        row[k] = None
    row["error"] = None
    state = run_state(run_dir)
    meta = _read_json(run_dir / "run.json") or {}
    if state == "ok":
        s = _read_json(run_dir / "summary.json")
        row["status"] = "ok"
        for k in ("fuel_g", "fuel_l_per_100km", "distance_km", "trip_time_s", "collisions",
                  "red_light_violations", "bus_stops_missed", "min_gap_margin_m", "emergency_brakes",
                  "n_buses"):
            row[k] = s.get(k)
        row["fallbacks"] = (s.get("fallbacks") or {}).get("total")
        for k in ("route_completed", "route_fraction", "arrival_s", "stalled_s"):
            row[k] = s.get(k)
        row["route_note"] = incomplete_reason(s)
        row["_fuel_parts_g"] = s.get("fuel_parts_g")   # for the decomposition (not a results column)
        from .plots import data_note

        row["data_note"] = data_note(s) or None   # without the data folder: what the run really used
        row["solve_ms_median"] = (s.get("solve_ms") or {}).get("median")
        row["solve_ms_p95"] = (s.get("solve_ms") or {}).get("p95")
        row["sim_s"] = meta.get("sim_s")
        row["wall_s"] = meta.get("wall_s")
    elif state == "failed":
        f = _read_json(run_dir / "failed.json") or {}
        row["status"] = "failed"
        row["error"] = f.get("error") or "unknown error"
        row["wall_s"] = f.get("wall_s")
    return row


def add_savings(rows: list[dict], reference: str | None) -> None:
    """``savings_pct`` per km vs the reference controller's run with the same other settings
    (``studies.savings.fuel_savings_pct``): None, with the reason in ``savings_note``, unless both
    runs completed their routes."""
    if not reference:
        return
    by_id = {r["run_id"]: r for r in rows}
    for r in rows:
        if r["status"] != "ok":
            continue
        ref = by_id.get(run_id(reference_config({k: r[k] for k in RUN_KEYS}, reference)))
        if ref is None or ref["status"] != "ok":
            r["savings_pct"] = None
            r["savings_note"] = f"the {reference} run with the same settings " + (
                "is not in the study" if ref is None else f"is {ref['status']}")
            continue
        sv = fuel_savings_pct(ref, r, base_name=f"{reference} run {ref['run_id']}",
                              other_name=None if ref is r else "this run")
        r["savings_pct"], r["savings_note"] = sv
        if sv.pct is not None and ref is not r:
            d = decompose({**ref, "fuel_parts_g": ref.get("_fuel_parts_g")}, {**r, "fuel_parts_g": r.get("_fuel_parts_g")})
            for col, key in DECOMPOSITION_COLUMNS.items():
                r[col] = (d.get("pp") or {}).get(key)


def collect_results(study: Study, out_dir: Path):
    import pandas as pd

    runs = Path(out_dir) / "runs"
    rows = [_row(spec, runs / spec.run_id) for spec in study.runs]
    add_savings(rows, study.reference)
    df = pd.DataFrame.from_records(rows, columns=list(RESULT_COLUMNS))
    for k in METRIC_COLUMNS + ("horizon", "solver_time_limit_ms", "until_s", "seed", "mass_kg",
                               "dwell_s", "offset_shift_s", "demand_scale"):
        df[k] = pd.to_numeric(df[k], errors="coerce").astype("Int64" if k in INT_COLUMNS else "float64")
    for k in ("run_id", "status", "scenario", "controller", "prediction", "solver", "buses", "error",
              "route_completed", "route_note", "savings_note"):
        df[k] = df[k].astype("object").where(df[k].notna(), None)
    return df


def write_results(df, out_dir: Path) -> dict[str, Path]:
    out_dir = Path(out_dir)
    paths = {}
    for name, writer in (("results.parquet", lambda d, p: d.to_parquet(p, index=False)),
                         ("results.csv", lambda d, p: d.to_csv(p, index=False))):
        paths[name] = atomic_write(out_dir / name, lambda tmp, w=writer: w(df, tmp))
    return paths


def read_results(out_dir: Path):
    import pandas as pd

    out_dir = Path(out_dir)
    for name, reader in (("results.parquet", pd.read_parquet), ("results.csv", pd.read_csv)):
        p = out_dir / name
        if p.is_file():
            try:
                return reader(p)
            except Exception as exc:  # noqa: BLE001 - any parse problem is bad input
                raise InputError(f"{p}: cannot read the results table: {_one_line(exc)[:200]}") from None
    raise InputError(f"{out_dir}: no results.parquet or results.csv (run 'sumo-eacc sweep' first)")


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
        raise InputError(f"--dask {address}: cannot connect to the scheduler: {_one_line(exc)}") from None


def _versions() -> dict:
    from ..provenance import git_commit, versions

    v = versions(with_solvers=True)
    v["git"] = git_commit()
    for dist in ("dask", "distributed", "tqdm", "matplotlib"):
        from importlib import metadata

        try:
            v[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            v[dist] = None
    return v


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
        prev = _read_json(study_json) or {}
        sessions = list(prev.get("sessions", []))[-49:]
        info = {"study": study.to_dict(), "versions": _versions(), "sessions": sessions + [session],
                "run_ids": [s.run_id for s in study.runs]}
        _write_json(study_json, info)
        payloads = [{"run_id": s.run_id, "config": s.config, "scenario_path": s.scenario_path,
                     "out_dir": str(out_dir), "study": study.name, "timeout_s": study.timeout_s}
                    for s in todo]
        counts = {"ok": 0, "failed": 0, "interrupted": 0}
        failures: list[dict] = []
        t0 = time.perf_counter()
        bar = None
        if progress:
            from .. import console   # a bar on a terminal, a line every ~10 s in a log

            bar = console.progress(len(study.runs), desc=study.name, unit="runs", initial=skipped, ticker=True)
        last_write = [0.0]

        def done(res: dict) -> None:
            st = res.get("status", "failed")
            counts[st if st in counts else "failed"] += 1
            if st == "failed":
                failures.append(res)
                if bar is not None:
                    bar.write(f"run {res['run_id']} failed: {res.get('error')}")
            if bar is not None:
                bar.set_postfix(ok=counts["ok"], failed=counts["failed"], refresh=False)
                bar.update(1)
            if on_result is not None:
                on_result(res)
            if time.perf_counter() - last_write[0] > 30.0:
                write_results(collect_results(study, out_dir), out_dir)
                last_write[0] = time.perf_counter()

        _STOPPING.clear()
        interrupted = False
        old_term = None
        if threading.current_thread() is threading.main_thread():
            # SLURM/cluster time limits send SIGTERM: stop like Ctrl-C (complete runs are kept)
            old_term = signal.signal(signal.SIGTERM, _raise_interrupt)
        try:
            if dask:
                client, cluster = _dask_client(dask)
                try:
                    from distributed import as_completed

                    token = uuid.uuid4().hex[:6]
                    futs = [client.submit(execute_run, p, key=f"sumo-eacc-run-{p['run_id']}-{token}",
                                          pure=False, retries=0) for p in payloads]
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
            else:
                from concurrent.futures import ThreadPoolExecutor, as_completed as cf_completed

                # K threads, each waiting on one fresh run process at a time (execute_run)
                pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="sweep-run")
                try:
                    futs = [pool.submit(execute_run, p) for p in payloads]
                    for fut in cf_completed(futs):
                        done(fut.result())
                except KeyboardInterrupt:
                    _STOPPING.set()
                    pool.shutdown(wait=False, cancel_futures=True)
                    _kill_children()
                    raise
                finally:
                    pool.shutdown(wait=True, cancel_futures=True)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            if old_term is not None:
                signal.signal(signal.SIGTERM, old_term)
            if bar is not None:
                bar.close()
            wall = time.perf_counter() - t0
            df = collect_results(study, out_dir)
            files = write_results(df, out_dir)
            sim = 0.0
            run_wall = 0.0
            for res in ([] if interrupted else payloads):
                m = _read_json(runs_dir / res["run_id"] / "run.json") or {}
                if run_state(runs_dir / res["run_id"]) == "ok" and m.get("sim_s"):
                    sim += float(m["sim_s"])
                    run_wall += float(m.get("wall_s") or 0.0)
            n_new = counts["ok"] + counts["failed"]
            session.update({"finished_unix": time.time(), "wall_s": wall, "ok": counts["ok"],
                            "failed": counts["failed"], "interrupted": interrupted,
                            "runs_per_hour": n_new / wall * 3600.0 if wall > 0 and n_new else None,
                            "sim_s": sim,
                            "sim_s_per_wall_s": sim / wall if wall > 0 and sim else None,
                            "sim_s_per_run_wall_s": sim / run_wall if run_wall > 0 else None})
            info["sessions"][-1] = session
            info["status_counts"] = {k: int(v) for k, v in df["status"].value_counts().items()}
            _write_json(study_json, info)
        if interrupted:
            raise KeyboardInterrupt
        return SweepReport(total=len(study.runs), skipped=skipped, ok=counts["ok"], failed=counts["failed"],
                           interrupted=counts["interrupted"], wall_s=wall,
                           runs_per_hour=session["runs_per_hour"], sim_s_per_wall_s=session["sim_s_per_wall_s"],
                           results=files, failures=failures)


def _raise_interrupt(signum, frame):
    raise KeyboardInterrupt


def _record_failure(out_dir: Path, rid: str, error: str) -> dict:
    runs = Path(out_dir) / "runs"
    tmp = runs / f".tmp-{rid}-{uuid.uuid4().hex[:8]}"
    tmp.mkdir(parents=True)
    _write_json(tmp / "failed.json", {"run_id": rid, "status": "failed", "error": _one_line(error),
                                      "returncode": None, "finished_unix": time.time()})
    placed = _place(tmp, runs / rid)
    return {"run_id": rid, "status": "failed" if placed else "ok", "error": _one_line(error)}


if __name__ == "__main__":  # the run process of execute_run
    sys.exit(child_main(sys.argv[1:]))
