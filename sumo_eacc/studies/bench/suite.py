"""The whole benchmark: every formulation, horizon and solver on one recording
(``run_bench(BenchConfig) -> document``), the document written as it grows."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ...errors import InputError
from ...provenance import write_json
from ..registry import FORMULATIONS, HORIZON_RANGE
from .replay import record_observations, recording_path, replay

#: the paper's Table III (mean ms per step), beside the measurements
PAPER_MS = {"n8": 23, "n15": 71, "n25": 224, "machine": "MATLAB R2020a + Gurobi, i7-7500U"}
EXACTNESS_DEFINITION = ("(fast path - reference) / max(|reference|, 1) over the steps the fast path proved "
                        "optimal; for the hmpc MIQCQP the reference is the exact value of the reference "
                        "solver's engine sequence (bits fixed: CLARABEL on the convex QCQP, else the "
                        "reference solver re-solving; see reference_scored_by in the rows)")


@dataclass(frozen=True)
class BenchConfig:
    """What ``sumo-eacc bench`` measures (validated)."""

    steps: int = 300
    start_s: float = 140.0
    horizons: tuple[int, ...] = (8, 15, 25)
    formulations: tuple[str, ...] = FORMULATIONS
    solvers: str | None = None          # comma-separated; None: every installed solver
    reference: str | None = None        # None: GUROBI where usable, else SCIP (hmpc); CLARABEL (baseline)
    time_limit_ms: object = "auto"      # "auto" (the real-time budget), None (unlimited) or ms
    reference_time_limit_ms: float | None = 60_000.0

    def __post_init__(self):
        lo, hi = HORIZON_RANGE
        tl = self.time_limit_ms
        if not (1 <= self.steps <= 20_000) or not self.horizons or any(not lo <= h <= hi for h in self.horizons) \
                or not (0 <= self.start_s <= 3000) or (isinstance(tl, float) and not 0 < tl <= 600_000):
            raise InputError(f"--steps must be in [1, 20000], horizons in [{lo}, {hi}], --start in [0, 3000] s, "
                             "--time-limit-ms in (0, 600000]")
        for f in self.formulations:
            if f not in FORMULATIONS:
                raise InputError(f"unknown formulation {f!r}; choose {', '.join(FORMULATIONS)}")


def _exactness(ref: str | None, gaps: list[float]) -> dict:
    return {"max_rel_obj_gap": float(max(gaps)) if gaps else None,
            "min_rel_obj_gap": float(min(gaps)) if gaps else None,
            "instances": len(gaps), "reference": ref, "definition": EXACTNESS_DEFINITION}


def _solver_names(formulation: str, solvers: str | None) -> list[str]:
    from ...mpc import solvers as S

    if solvers:
        return solvers.split(",")
    if formulation == "hmpc":
        return sorted(set(S.installed("miqcqp") + S.installed("miqp")))
    # the engine-on QCQP: its convex solvers and the "qp" form's DAQP; SCIP (a branch & cut
    # MINLP solver, minutes per horizon on this convex problem) on request
    names = sorted(set(S.installed("convex") + S.installed("miqp")) - {"SCIP"})
    if "DAQP" in S.cp.installed_solvers():
        names.append("DAQP")
    return names


def run_bench(cfg: BenchConfig, out: Path | None = None, on_row: Callable[[dict], None] | None = None) -> dict:
    """Record (or reuse) the corridor steps, replay every formulation x horizon x solver; the
    document (results, exactness, machine, versions) is written to ``out`` after each horizon."""
    from ... import provenance
    from ...mpc import solvers as S
    from ...mpc.controller import AUTO

    reference = cfg.reference or ("GUROBI" if "GUROBI" in S.installed("miqcqp") else "SCIP")
    tl = AUTO if cfg.time_limit_ms == "auto" else cfg.time_limit_ms
    observations = record_observations(cfg.start_s, cfg.steps, recording_path(cfg.start_s, cfg.steps))
    config = {"steps": cfg.steps, "start_s": cfg.start_s, "horizons": list(cfg.horizons),
              "formulations": list(cfg.formulations), "solvers": cfg.solvers, "reference": reference,
              "time_limit_ms": cfg.time_limit_ms, "reference_time_limit_ms": cfg.reference_time_limit_ms}
    results: list[dict] = []
    gaps_by: dict[str, tuple[str, list[float]]] = {}  # formulation -> (reference, gaps)

    def document(done: bool) -> dict:
        main_ref, main_gaps = gaps_by.get("hmpc", (reference, []))
        return {"results": results, "exactness": _exactness(main_ref, main_gaps),
                "exactness_by_formulation": {f: _exactness(r, g) for f, (r, g) in gaps_by.items()},
                "complete": done, "machine": machine(), "steps": cfg.steps, "start_s": cfg.start_s,
                "config": config, "versions": provenance.versions(), "paper_ms": dict(PAPER_MS)}

    for f in cfg.formulations:
        names = _solver_names(f, cfg.solvers)
        # the baseline (convex): CLARABEL's interior point on the paper's QCQP is the reference
        ref_f = reference if f == "hmpc" else (cfg.reference or "CLARABEL")
        if ref_f not in names:
            names.append(ref_f)
        for n in cfg.horizons:
            rows, gaps = replay(observations, f, n, names, ref_f, tl, cfg.reference_time_limit_ms)
            results += rows
            gaps_by.setdefault(f, (ref_f, []))[1].extend(gaps)
            for r in rows:
                if on_row is not None:
                    on_row(r)
            if out is not None:  # keep what is measured so far (a long reference solve can take minutes)
                write_json(out, document(False))
    doc = document(True)
    if out is not None:
        write_json(out, doc)
    return doc


def machine() -> dict:
    """``provenance.machine_info()`` plus the keys older recordings used (``cpu``, ``cores``)."""
    from ...provenance import machine_info

    m = machine_info()
    return {"cpu": m["cpu_model"], "cores": m["logical_cpus"], **m}


__all__ = ["BenchConfig", "PAPER_MS", "machine", "run_bench"]
