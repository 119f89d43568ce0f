"""`sumo-eacc bench`: closed-loop solver benchmark on recorded paper-corridor steps.

1. Record: the paper corridor runs in SUMO (in a child process: libsumo holds one simulation per
   process) with the baseline MPC driving the bus, and every step's ``Observation`` is stored
   (from ``--start`` s, K steps). The recording is cached next to the output.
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
import pickle
import tempfile
import time
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..provenance import write_json

HORIZONS = (8, 15, 25)
#: Largest constraint violation (scaled units) of a reference plan whose value is used, per
#: (scorer, status group); other scorers 1e-6.
SCORE_VIOLATION_MAX = {("CLARABEL", "optimal"): 2e-3, ("CLARABEL", "inaccurate"): 1e-4, ("SCIP", None): 1e-6}


def add_arguments(parser):
    parser.add_argument("--steps", default="300", help="closed-loop steps K recorded per horizon (default 300)")
    parser.add_argument("--start", default="140", help="simulated time (s) at which recording starts")
    parser.add_argument("--horizons", default="8,15,25", help="comma-separated horizons")
    parser.add_argument("--formulations", default="hmpc,baseline",
                        help="comma-separated controllers to benchmark: hmpc, baseline (default both)")
    parser.add_argument("--solvers", default=None, help="comma-separated; default: every installed solver")
    parser.add_argument("--reference", default=None, help="reference solver for exactness (default SCIP)")
    parser.add_argument("--time-limit-ms", default=None,
                        help="per-step time limit of the fast path (default: the real-time mode's budget, "
                             "0.85 x 200 ms; 'none' = unlimited, as runs are by default); reference solvers are "
                             "never limited")
    parser.add_argument("--reference-time-limit-ms", default="60000",
                        help="cap on each reference / other-solver solve in ms, or 'none' (an instance without a usable "
                             "reference is left out of the exactness check and counted)")
    parser.add_argument("--json", action="store_true", help="print the JSON result")
    parser.add_argument("--out", default=None, help="write the JSON here (atomically)")


def _record(start_s: float, steps: int, out: str) -> None:  # runs in a child process
    from ..cosim.driver import RunOptions, run_simulation
    from ..mpc.controller import MPCController
    from ..mpc.settings import MPCSettings
    from ..scenario import load_scenario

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
    with open(out, "wb") as fh:
        pickle.dump(recorded, fh)


def _recording_digest() -> str:
    """Digest of what the recorded steps depend on (the package's code, the corridor's files,
    the data directory in use): a cached recording from other code or data is not reused."""
    import hashlib

    from ..bus.engine import advisor_map_dir
    from ..config import NETWORKS_DIR
    from ..provenance import code_digest

    h = hashlib.sha1(code_digest().encode())
    for f in sorted((NETWORKS_DIR / "paper_corridor").rglob("*")):
        if f.is_file():
            h.update(str(f.relative_to(f.parents[1])).encode())
            h.update(f.read_bytes())
    h.update(str(advisor_map_dir()).encode())
    return h.hexdigest()[:12]


def record_observations(start_s: float, steps: int, cache: Path) -> list:
    if cache.exists():
        with open(cache, "rb") as fh:
            obs = pickle.load(fh)
        if len(obs) >= steps:
            return obs[:steps]
    ctx = mp.get_context("spawn")
    tmp = cache.with_suffix(".tmp")
    proc = ctx.Process(target=_record, args=(start_s, steps, str(tmp)))
    proc.start()
    proc.join()
    if proc.exitcode != 0 or not tmp.exists():
        raise InputError("recording the corridor steps failed (see the messages above)")
    with open(tmp, "rb") as fh:
        obs = pickle.load(fh)
    if len(obs) < steps:  # the bus arrived (or the run ended) before K steps were recorded
        tmp.unlink()
        raise InputError(f"only {len(obs)} of {steps} steps recorded from t={start_s:g} s on the corridor; "
                         "lower --start or --steps")
    os.replace(tmp, cache)
    return obs[:steps]


def _machine() -> dict:
    """``provenance.machine_info()`` plus the keys older recordings used (``cpu``, ``cores``)."""
    from ..provenance import machine_info

    m = machine_info()
    return {"cpu": m["cpu_model"], "cores": m["logical_cpus"], **m}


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

        from ..mpc import solvers as S
        from ..mpc.builder import ProblemShape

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

        from ..mpc import solvers as S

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
    from ..mpc import solvers as S
    from ..mpc.controller import AUTO, MPCController
    from ..mpc.settings import MPCSettings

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


def main(args) -> int:
    from ..mpc import solvers as S
    from ..mpc.controller import AUTO

    try:
        steps = int(args.steps)
        start = float(args.start)
        horizons = [int(h) for h in str(args.horizons).split(",") if h]
        if args.time_limit_ms is None:
            tl = AUTO
        elif str(args.time_limit_ms).lower() == "none":
            tl = None
        else:
            tl = float(args.time_limit_ms)
    except ValueError:
        raise InputError("--steps, --start and --horizons must be numbers, --time-limit-ms a number or 'none'") from None
    if not (1 <= steps <= 20_000) or not horizons or any(not 2 <= h <= 60 for h in horizons) \
            or not (0 <= start <= 3000) or (isinstance(tl, float) and not 0 < tl <= 600_000):
        raise InputError("--steps must be in [1, 20000], horizons in [2, 60], --start in [0, 3000] s, "
                         "--time-limit-ms in (0, 600000]")
    formulations = [f for f in str(args.formulations).split(",") if f]
    for f in formulations:
        if f not in ("hmpc", "baseline"):
            raise InputError(f"unknown formulation {f!r}; choose hmpc, baseline")
    reference = args.reference or ("GUROBI" if "GUROBI" in S.installed("miqcqp") else "SCIP")
    cache = Path(tempfile.gettempdir()) / f"sumo_eacc_bench_obs_{int(start)}_{steps}_{_recording_digest()}.pkl"
    observations = record_observations(start, steps, cache)
    try:
        ref_tl = None if str(args.reference_time_limit_ms).lower() == "none" else float(args.reference_time_limit_ms)
    except ValueError:
        raise InputError("--reference-time-limit-ms must be a number of ms or 'none'") from None
    from .. import provenance

    config = {"steps": steps, "start_s": start, "horizons": horizons, "formulations": formulations,
              "solvers": args.solvers, "reference": reference, "time_limit_ms": tl if tl != AUTO else "auto",
              "reference_time_limit_ms": ref_tl}
    results = []
    gaps_by: dict[str, tuple[str, list[float]]] = {}  # formulation -> (reference, gaps)

    def exactness(ref: str | None, gaps: list[float]) -> dict:
        return {"max_rel_obj_gap": float(max(gaps)) if gaps else None,
                "min_rel_obj_gap": float(min(gaps)) if gaps else None,
                "instances": len(gaps), "reference": ref,
                "definition": "(fast path - reference) / max(|reference|, 1) over the steps the fast path proved "
                              "optimal; for the hmpc MIQCQP the reference is the exact value of the reference "
                              "solver's engine sequence (bits fixed: CLARABEL on the convex QCQP, else the "
                              "reference solver re-solving; see reference_scored_by in the rows)"}

    def document(done: bool) -> dict:
        main_ref, main_gaps = gaps_by.get("hmpc", (reference, []))
        return {"results": results,
                "exactness": exactness(main_ref, main_gaps),
                "exactness_by_formulation": {f: exactness(r, g) for f, (r, g) in gaps_by.items()},
                "complete": done, "machine": _machine(), "steps": steps, "start_s": start, "config": config,
                "versions": provenance.versions(),
                "paper_ms": {"n8": 23, "n15": 71, "n25": 224, "machine": "MATLAB R2020a + Gurobi, i7-7500U"}}

    for f in formulations:
        if args.solvers:
            names = args.solvers.split(",")
        elif f == "hmpc":
            names = sorted(set(S.installed("miqcqp") + S.installed("miqp")))
        else:  # the engine-on QCQP: its convex solvers and the "qp" form's DAQP; SCIP (a
            # branch & cut MINLP solver, minutes per horizon on this convex problem) on request
            names = sorted(set(S.installed("convex") + S.installed("miqp")) - {"SCIP"})
            if "DAQP" in S.cp.installed_solvers():
                names.append("DAQP")
        # the baseline (convex): CLARABEL's interior point on the paper's QCQP is the reference
        ref_f = reference if f == "hmpc" else (args.reference or "CLARABEL")
        if ref_f not in names:
            names.append(ref_f)
        for n in horizons:
            rows, gaps = replay(observations, f, n, names, ref_f, tl, ref_tl)
            results += rows
            gaps_by.setdefault(f, (ref_f, []))[1].extend(gaps)
            for r in rows:
                print(f"{f:8s} N={n:2d} {r['solver']:9s} median {r['median_ms']:8.2f} ms  p95 {r['p95_ms']:8.2f}  "
                      f"p99 {r['p99_ms']:8.2f}  max {r['max_ms']:8.2f}  optimal {r['optimal_fraction']:.2f}",
                      flush=True)
            if args.out:  # keep what is measured so far (a long reference solve can take minutes)
                write_json(Path(args.out), document(False))
    doc = document(True)
    if args.out:
        write_json(Path(args.out), doc)
    if args.json:
        print(json.dumps(doc, indent=2))
    return 0
