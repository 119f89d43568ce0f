"""What a controller sees each step and what it answers: plain data, no SUMO, no CVXPY."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..spat import LightAhead


@dataclass(frozen=True)
class LeaderObs:
    """The vehicle ahead within sensor range.

    ``gap_m`` is bumper to bumper (SUMO's getLeader gap plus the follower's minGap).
    ``future_speed_mps`` (sampled every control step dt, starting now; at least N+1 long when
    given) is given for PMPC (prescient) runs only, e.g. when the lead replays a known profile.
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

    The route ahead is a profile sampled by distance from the bus front:
    ``profile_distance_m`` (increasing, starting at 0), ``profile_grade_rad`` and
    ``profile_speed_limit_mps`` at those distances; the controller interpolates them at its own
    predicted positions. ``dwell_remaining_s`` > 0 while the bus stands at a stop serving its dwell.
    ``vehicle_id`` names the controlled bus (fleets run one controller per bus).
    """

    time_s: float
    speed_mps: float
    accel_mps2: float
    profile_distance_m: np.ndarray
    profile_grade_rad: np.ndarray
    profile_speed_limit_mps: np.ndarray
    leader: LeaderObs | None = None
    lights: tuple[LightAhead, ...] = field(default_factory=tuple)
    bus_stop: BusStopAhead | None = None
    dwell_remaining_s: float = 0.0
    min_speed_mps: float = 0.0
    vehicle_id: str = ""
    distance_m: float = 0.0

    def grade_at(self, distance_ahead_m: np.ndarray) -> np.ndarray:
        """Grade (rad) at distances ahead, held constant beyond the profile."""
        return np.interp(distance_ahead_m, self.profile_distance_m, self.profile_grade_rad)

    def speed_limit_at(self, distance_ahead_m: np.ndarray) -> np.ndarray:
        """Speed limit (m/s) at distances ahead, held constant beyond the profile."""
        return np.interp(distance_ahead_m, self.profile_distance_m, self.profile_speed_limit_mps)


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
