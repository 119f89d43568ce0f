"""What a controller sees each step and what it answers: plain data, no SUMO, no CVXPY."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..spat import LightAhead


@dataclass(frozen=True)
class LeaderObs:
    """The vehicle ahead within sensor range.

    ``gap_m`` is bumper to bumper (SUMO's getLeader gap plus the follower's minGap).
    ``future_speed_mps`` (length N+1, starting now) is given for PMPC (prescient) runs only.
    """

    vehicle_id: str
    gap_m: float
    speed_mps: float
    accel_mps2: float = 0.0
    future_speed_mps: np.ndarray | None = None


@dataclass(frozen=True)
class BusStopAhead:
    """The next bus stop on the route that the bus must serve.

    Distances from the bus front to the stop's start and end positions; the bus must halt with
    its front inside [start, end]. ``dwell_s`` is the time it must stand there.
    """

    stop_id: str
    distance_to_start_m: float
    distance_to_end_m: float
    dwell_s: float


@dataclass(frozen=True)
class Observation:
    """The bus's state and preview at one control step.

    ``grade_rad`` and ``speed_limit_mps`` are sampled at the predicted positions of the horizon
    steps (length N); the co-simulation fills them from the route ahead.
    ``dwell_remaining_s`` > 0 while the bus is standing at a stop serving its dwell.
    """

    time_s: float
    speed_mps: float
    accel_mps2: float
    grade_rad: np.ndarray
    speed_limit_mps: np.ndarray
    leader: LeaderObs | None = None
    lights: tuple[LightAhead, ...] = field(default_factory=tuple)
    bus_stop: BusStopAhead | None = None
    dwell_remaining_s: float = 0.0
    min_speed_mps: float = 0.0


@dataclass(frozen=True)
class Command:
    """The controller's answer: the speed to reach at the end of this step, and diagnostics.

    ``fallback_level``: 0 = optimal MPC solution, 1 = previous plan shifted, 2 = engine-on
    continuous QP, 3 = safe stopping law. ``status`` is the grouped solver status.
    """

    speed_mps: float
    accel_mps2: float
    traction_N: float
    brake_N: float
    engine_on: bool
    gear: int
    mode: str
    v_ref_mps: float = float("nan")
    solve_ms: float = 0.0
    status: str = "optimal"
    fallback_level: int = 0
    stop_target_m: float = float("nan")
