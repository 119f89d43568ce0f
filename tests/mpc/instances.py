"""Realistic MPC instances built by the real controller from synthetic observations."""

from __future__ import annotations

import numpy as np

from sumo_eacc.mpc.observation import BusStopAhead, LeaderObs, Observation
from sumo_eacc.spat import LightAhead, SignalWindow


def observation(kind: str, v0: float = 10.0, seed: int = 0) -> Observation:
    rng = np.random.default_rng(seed)
    prof_d = np.array([0.0, 100.0, 300.0, 5000.0])
    grade = rng.uniform(-0.02, 0.02, size=4)
    limit = np.array([13.9, 13.9, 13.9, 13.9])
    leader = lights = stop = None
    if kind == "follow":
        vl = float(rng.uniform(5, 13))
        future = np.clip(vl + np.cumsum(rng.normal(0, 0.15, size=40)), 0, 14)
        leader = LeaderObs("lead", float(rng.uniform(18, 45)), vl, 0.0, future)
    elif kind == "red":
        d = float(rng.uniform(40, 120))
        lights = (LightAhead("TS1", d, (SignalWindow(0, 30, "R"), SignalWindow(30, 60, "G"), SignalWindow(60, 1e9, "R"))),)
    elif kind == "green-wave":
        d = float(rng.uniform(150, 300))
        lights = (LightAhead("TS1", d, (SignalWindow(0, 10, "G"), SignalWindow(10, 40, "R"), SignalWindow(40, 80, "G"),
                                         SignalWindow(80, 1e9, "R"))),)
    elif kind == "bus-stop":
        d = float(rng.uniform(30, 90))
        stop = BusStopAhead("BS2", d, d + 25.0, 10.0)
    return Observation(0.0, v0, 0.0, prof_d, grade, limit, leader=leader, lights=lights or (), bus_stop=stop)


def standard_form(controller, kind: str, seed: int = 0):
    """The controller's MIQP for ``observation(kind, seed=seed)`` in CVXPY's QP standard form
    (``miqp.QPData``, through its compiled problem)."""
    inst, *_ = controller.build_instance(observation(kind, seed=seed))
    controller.problem.set(inst)
    qp, _ = controller.problem.compiled().qp_data()
    return qp
