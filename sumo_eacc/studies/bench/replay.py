"""The solver benchmark of ``sumo-eacc bench``: closed-loop replay on recorded paper-corridor steps.

1. Record: the paper corridor runs in SUMO (in a child process: libsumo holds one simulation per
   process) with the baseline MPC driving the bus, and every step's ``Observation`` is stored
   (from ``--start`` s, K steps). The recording is cached in the user's cache folder
   (``cache_dir``: ``$XDG_CACHE_HOME/sumo-eacc`` or ``~/.cache/sumo-eacc``, private) as JSON of the
   observation dataclasses (``encode``/``decode``: only the observation types are rebuilt),
   keyed by what it depends on (``_recording_digest``).
2. Replay: for each formulation (hmpc, baseline), horizon (8, 15, 25) and solver, a fresh
   controller processes the same observation sequence; each step's instance is built once from
   the fast path's own previous plan, then solved by every solver, so all see the same
   instances. Timing covers parameter update, the CVXPY call and unpacking; each solver is timed
   in its own pass over the stored instances. The exact rows are checked against the reference
   solver (SCIP, or Gurobi where usable): relative objective gap.
"""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import time
from pathlib import Path

import numpy as np

from ...errors import InputError
from ...provenance import atomic_write

HORIZONS = (8, 15, 25)
#: Largest constraint violation (scaled units) of a reference plan whose value is used, per
#: (scorer, status group); other scorers 1e-6.
SCORE_VIOLATION_MAX = {("CLARABEL", "optimal"): 2e-3, ("CLARABEL", "inaccurate"): 1e-4, ("SCIP", None): 1e-6}


def _record(start_s: float, steps: int, out: str) -> None:  # runs in a child process
    from ...cosim.driver import RunOptions, run_simulation
    from ...mpc.controller import MPCController
    from ...mpc.settings import MPCSettings
    from ...scenario import load_scenario

    scenario = load_scenario("paper_corridor")
    recorded = []

    class Recorder(MPCController):
        def step(self, obs):
            if obs.time_s >= start_s and len(recorded) < steps:
                recorded.append(obs)
            return super().step(obs)

    settings = MPCSettings(formulation="baseline", horizon=8)
    until = start_s + steps * 0.2 + 5.0
    run_simulation(scenario, lambda vid: Recorder(settings), RunOptions(until_s=until, prediction="pmpc"))
    atomic_write(Path(out), json.dumps(encode(recorded)))


def _recording_digest() -> str:
    """Digest of what the recorded steps depend on (the package's code, the corridor's files,
    the data directory in use): a cached recording from other code or data is not reused."""
    import hashlib

    from ...bus.engine import advisor_map_dir
    from ...config import NETWORKS_DIR
    from ...provenance import code_digest

    h = hashlib.sha1(code_digest().encode())
    for f in sorted((NETWORKS_DIR / "paper_corridor").rglob("*")):
        if f.is_file():
            h.update(str(f.relative_to(f.parents[1])).encode())
            h.update(f.read_bytes())
    h.update(str(advisor_map_dir()).encode())
    return h.hexdigest()[:12]


def cache_dir() -> Path:
    """The user's cache folder for recordings (created private, 0700)."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    d = Path(base) / "sumo-eacc"
    d.mkdir(parents=True, exist_ok=True, mode=0o700)
    return d


def recording_path(start_s: float, steps: int) -> Path:
    return cache_dir() / f"bench_obs_{int(start_s)}_{steps}_{_recording_digest()}.json"


def _load(path: Path) -> list | None:
    try:
        return decode(json.loads(path.read_text()))
    except (OSError, ValueError, KeyError, TypeError):
        return None     # unreadable or not ours: recorded again


def record_observations(start_s: float, steps: int, cache: Path) -> list:
    """K observations of the baseline-driven corridor bus from ``start_s`` (cached in ``cache``)."""
    obs = _load(cache) if cache.exists() else None
    if obs is not None and len(obs) >= steps:
        return obs[:steps]
    ctx = mp.get_context("spawn")
    tmp = cache.with_name(f".{cache.name}.{os.getpid()}.rec")
    proc = ctx.Process(target=_record, args=(start_s, steps, str(tmp)))
    proc.start()
    proc.join()
    obs = _load(tmp) if proc.exitcode == 0 and tmp.exists() else None
    if obs is None:
        tmp.unlink(missing_ok=True)
        raise InputError("recording the corridor steps failed (see the messages above)")
    if len(obs) < steps:  # the bus arrived (or the run ended) before K steps were recorded
        tmp.unlink()
        raise InputError(f"only {len(obs)} of {steps} steps recorded from t={start_s:g} s on the corridor; "
                         "lower --start or --steps")
    os.replace(tmp, cache)   # the child wrote it whole (atomic_write); this names it
    return obs[:steps]


#: the only types ``decode`` rebuilds (module, class name)
_TYPES = {("sumo_eacc.mpc.observation", n) for n in ("Observation", "LeaderObs", "BusStopAhead")} | \
         {("sumo_eacc.spat", n) for n in ("LightAhead", "SignalWindow", "PhaseSpec")}


def encode(obj):
    """Observations as JSON values: dataclasses by type name and fields, arrays with dtype, tuples
    marked; floats exactly (``json`` writes repr, NaN and Infinity included)."""
    import dataclasses

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        cls = type(obj)
        return {"__type__": [cls.__module__, cls.__name__],
                **{f.name: encode(getattr(obj, f.name)) for f in dataclasses.fields(obj)}}
    if isinstance(obj, np.ndarray):
        return {"__ndarray__": obj.tolist(), "dtype": str(obj.dtype)}
    if isinstance(obj, tuple):
        return {"__tuple__": [encode(x) for x in obj]}
    if isinstance(obj, list):
        return [encode(x) for x in obj]
    if isinstance(obj, dict):
        return {str(k): encode(v) for k, v in obj.items()}
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def decode(value):
    """``encode``'s inverse; a type outside ``_TYPES`` is a ValueError (nothing else is built)."""
    import importlib

    if isinstance(value, list):
        return [decode(x) for x in value]
    if not isinstance(value, dict):
        return value
    if "__ndarray__" in value:
        return np.asarray(value["__ndarray__"], dtype=value["dtype"])
    if "__tuple__" in value:
        return tuple(decode(x) for x in value["__tuple__"])
    if "__type__" in value:
        mod, name = value["__type__"]
        if (mod, name) not in _TYPES:
            raise ValueError(f"not an observation type: {mod}.{name}")
        cls = getattr(importlib.import_module(mod), name)
        return cls(**{k: decode(v) for k, v in value.items() if k != "__type__"})
    return {k: decode(v) for k, v in value.items()}


class ExactValue:
    """Exact objective of a given engine sequence: the paper's MIQCQP with the bits fixed is a
    convex QCQP, solved by CLARABEL (interior point, independent of the MIQP path and of SCIP);
    where CLARABEL does not reach a checked optimum (engine-off steps pin P_ICE to 0: no
    interior), the reference solver re-solves the MIQCQP with the bits fixed. A value counts only
    when its plan meets the constraints (``SCORE_VIOLATION_MAX``); else the step has no reference.

    Why not SCIP's own objective: SCIP accepts bits within 1e-6 of 0/1 and small constraint
    violations (1e-5 seen here), which put its "optimum" up to 2e-6 below the exact one; and SCIP
    re-solving with the bits fixed was off by 5.5e-6 on one corridor step (its fixed-bits plan
    violating the limits by 1e-5). The reference is the engine sequence's exact value.
    ``counts``: how many values came from each scorer.
    """

    def __init__(self, controller, solver: str):
        import cvxpy as cp

        from ...mpc import solvers as S
        from ...mpc.builder import ProblemShape

        shape = controller.problem.shape
        self.scorers = []
        names = (["CLARABEL"] if "CLARABEL" in S.installed("convex") else []) + [solver]
        for name in names:
            mp = controller.make_problem(ProblemShape(shape.horizon, True, "qcqp", integral=name != "CLARABEL"))
            bits = cp.Parameter(shape.horizon)
            prob = cp.Problem(mp.problem.objective, list(mp.problem.constraints) + [mp.n == bits])
            self.scorers.append((name, mp, bits, prob))
        self.counts = {name: 0 for name in names} | {"none": 0}

    def __call__(self, bits, instance) -> float | None:
        """The value of ``bits`` for ``instance`` (None if every scoring solve fails)."""
        for name, mp, param, prob in self.scorers:
            value = self._score(name, mp, param, prob, bits, instance)
            if value is not None:
                self.counts[name] += 1
                return value
        self.counts["none"] += 1
        return None

    @staticmethod
    def _score(name, mp, param, prob, bits, instance):
        import warnings

        from ...mpc import solvers as S

        mp.set(instance)
        param.value = np.clip(np.round(np.asarray(bits, float)), 0.0, 1.0)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                prob.solve(solver=name, **S.solver_options(name, None))
        except Exception:  # noqa: BLE001 - a failed scoring leaves the instance to the next scorer
            return None
        group = S.group_of(prob.status)
        if prob.value is None or group not in (S.OPTIMAL, S.INACCURATE):
            return None
        # a value counts only when its plan meets the constraints: SCIP's to 1e-6 (its
        # fixed-bits re-solve that was 5.5e-6 low violated them by 1e-5); CLARABEL's interior
        # point to the project's feasibility tolerance (optimal) or 1e-4 (reduced accuracy) —
        # measured on 60 corridor steps at N = 25: its values agree with the exact QP path to
        # 3e-8 even where its plan is 4e-4 off a row
        limit = SCORE_VIOLATION_MAX.get((name, group), SCORE_VIOLATION_MAX.get((name, None), 1e-6))
        if not mp.max_violation() <= limit:
            return None
        return float(prob.value)


def rel_gap(value: float, reference: float) -> float:
    """(value − reference) / max(|reference|, 1): signed, in objective units below 1 (kJ)."""
    return (value - reference) / max(abs(reference), 1.0)


def replay(observations, formulation: str, horizon: int, solvers_: list[str], reference: str | None,
           time_limit_ms, other_limit_ms: float | None = None) -> tuple[list[dict], list[float]]:
    """Time every solver on the same instances; exactness of the fast path against ``reference``.

    Two passes: the fast path runs the observation sequence in closed loop (each step's instance
    built from its own previous plan) and the instances are kept; then every other solver solves
    those same instances (the qp-form ones warm-started from the same previous plan). Timing
    each solver in its own pass keeps one solver's caches and threads out of another's times.

    ``time_limit_ms``: the fast path's limit (``controller.AUTO`` = the real-time mode's budget,
    None = unlimited, as in the default deterministic mode). Returns the rows and the signed
    relative objective gaps (``rel_gap``: positive = the fast path is worse than the reference's
    engine sequence, scored exactly by ``ExactValue``) of the steps the fast path proved optimal
    (the exact rows); steps stopped by the limit are reported in the row (count, largest proven
    gap, largest gap to the reference). ``other_limit_ms`` caps every other solve; an instance
    without a usable reference is counted, not compared.
    """
    from ...mpc import solvers as S
    from ...mpc.controller import AUTO, MPCController
    from ...mpc.settings import MPCSettings

    # AUTO: the real-time mode's budget (the benchmark measures the real-time path; runs default
    # to the deterministic mode, i.e. to ``time_limit_ms=None`` here)
    driver = MPCController(MPCSettings(formulation=formulation, horizon=horizon, solver="default",
                                       realtime=time_limit_ms == AUTO))
    limit = driver.time_limit_ms() if time_limit_ms == AUTO else time_limit_ms
    times = {driver.solver: []}
    optimal = {driver.solver: 0}
    steps = []  # (instance, previous plan, result) of the fast path
    proven = []
    for obs in observations:
        inst, *_ = driver.build_instance(obs)
        base, prev = inst.copy(), driver.prev_plan
        t0 = time.perf_counter()
        plan, res = driver.solve_instance(inst, limit)
        times[driver.solver].append((time.perf_counter() - t0) * 1000.0)
        optimal[driver.solver] += res.group == S.OPTIMAL
        if res.group == S.LIMIT:
            st = driver.problem.problem.solver_stats
            extra = (st.extra_stats or {}) if st is not None else {}
            proven.append(float(extra.get("gap", float("inf"))))
        steps.append((base, prev, res))
        if plan is not None:
            driver.prev_plan, driver.plan_age = plan, 0
            driver.n_applied = float(plan.engine_on[0])
            driver.f_applied_kN = float(plan.traction_kN[0])
    gaps, limited_gaps = [], []
    no_reference = 0
    ref_scorer = None
    for name in solvers_:
        if name == driver.solver:
            continue
        try:
            ctrl = MPCController(MPCSettings(formulation=formulation, horizon=horizon, solver=name))
        except InputError:
            continue
        scorer = None
        if name == reference and ctrl.problem.n is not None:
            scorer = ref_scorer = ExactValue(ctrl, reference)
        times[name], optimal[name] = [], 0
        for base, prev, res in steps:
            other = base.copy()
            if ctrl.problem.shape.power_form == "qp":
                ctrl.prev_plan, ctrl.plan_age = prev, 0
            t0 = time.perf_counter()
            _, r = ctrl.solve_instance(other, other_limit_ms)
            times[name].append((time.perf_counter() - t0) * 1000.0)
            optimal[name] += r.group == S.OPTIMAL
            if name != reference:
                continue
            # SCIP's "gaplimit" (proven within its 1e-6 gap) comes through CVXPY as
            # optimal_inaccurate, like its time limit: both count, as usable checked plans
            ref_obj = None
            if r.usable:
                ref_obj = r.objective
                if scorer is not None and ctrl.problem.n.value is not None:
                    ref_obj = scorer(ctrl.problem.n.value, base)
            if ref_obj is None:
                no_reference += 1
            elif res.usable:
                gap = rel_gap(res.objective, ref_obj)
                (gaps if res.group == S.OPTIMAL else limited_gaps).append(gap)
    rows = []
    for name, ts in times.items():
        arr = np.asarray(ts)
        fast = name == driver.solver
        row = {"formulation": formulation, "horizon": horizon, "solver": name,
               "default_solver": fast, "median_ms": float(np.median(arr)),
               "p95_ms": float(np.percentile(arr, 95)), "p99_ms": float(np.percentile(arr, 99)),
               "max_ms": float(arr.max()), "steps": int(arr.size),
               "optimal_fraction": optimal[name] / max(arr.size, 1),
               "time_limit_ms": limit if fast else other_limit_ms}
        if fast and reference:
            row.update(max_rel_obj_gap_vs_reference=float(max(gaps)) if gaps else None,
                       min_rel_obj_gap_vs_reference=float(min(gaps)) if gaps else None,
                       exact_instances=len(gaps), limited_steps=len(proven),
                       steps_without_reference=no_reference if reference in times else None,
                       max_proven_gap_limited=float(max(proven)) if proven else None,
                       max_rel_obj_gap_limited=float(max(limited_gaps)) if limited_gaps else None,
                       reference_scored_by=dict(ref_scorer.counts) if ref_scorer is not None else None)
        rows.append(row)
    return rows, gaps
