"""The controlled buses of a co-simulation: per-bus state and the per-bus steps the driver takes.

``BusState`` holds one bus's controller, observer, monitor and supervisor and the liveness
facts read when it departs (``route_extent``). The controller is called every ``every`` steps
(``BusState.due``; its command is held in between) through ``call_controller``, the same
function in this process and in a worker of ``cosim.pool``; it never lets an exception crash
the run: it returns a ``ControllerFailure``, and ``BusState.take`` puts the error into the run
notes, applies the safe stopping law (``safe_stop``) and the step is recorded as
``fallback_level`` 3, ``solver_status`` ``error``. ``BusState.hold_at_stop`` holds a bus SUMO
has registered at its stop (speed 0, mode ``dwell``) and resumes one SUMO does not release
within ``RESUME_AFTER_S`` after the dwell (e.g. triggered). ``drop_stop`` removes a stop the
monitor declared missed from SUMO's plan.
"""

from __future__ import annotations

import math
import traceback
from dataclasses import dataclass
from typing import Any, Callable

from ..mpc.observation import Command
from .monitors import BusMonitor
from .observe import Observer
from .supervisor import CONTROLLED_SPEED_MODE, Supervisor

#: the safe stopping law after a controller error (m/s²): comfortable braking to a standstill
SAFE_STOP_DECEL_MPS2 = 2.0
#: a stop SUMO does not end within this after its dwell (s; e.g. a triggered stop) is resumed
RESUME_AFTER_S = 1.0
#: the safe gap d_s = d_min + h_s·v of a controller without settings: MPCSettings' defaults
#: (paper eq. 6)
DEFAULT_D_MIN_M = 4.0
DEFAULT_H_S_S = 1.0
#: the emission class of the controlled buses' HBEFA4 fuel column (an HBEFA4 city bus)
HBEFA4_BUS = "HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"


def safe_stop(obs, dt: float, status: str = "error") -> Command:
    v = max(0.0, obs.speed_mps - SAFE_STOP_DECEL_MPS2 * dt)
    return Command(speed_mps=v, accel_mps2=(v - obs.speed_mps) / dt, traction_N=0.0,
                   brake_N=float("nan"), engine_on=True, gear=-1, mode="safe-stop",
                   solve_ms=float("nan"), status=status, fallback_level=3)


@dataclass(frozen=True)
class ControllerFailure:
    """A controller call that raised or returned no usable command: ``error`` is the exception's
    repr, ``detail`` its traceback (6 frames), both plain text (they cross process boundaries)."""

    error: str
    detail: str


#: frames of a controller error's traceback kept in the run notes
TRACEBACK_LIMIT = 6


def call_controller(controller, obs) -> "Command | ControllerFailure":
    """``controller.step(obs)``, checked: a ``Command`` with a finite speed, else a
    ``ControllerFailure`` (never raises for the controller's own errors)."""
    try:
        cmd = controller.step(obs)
        if not isinstance(cmd, Command) or not math.isfinite(float(cmd.speed_mps)):
            raise TypeError(f"controller returned {cmd!r}")
        return cmd
    except Exception as exc:  # noqa: BLE001 - never crash the run
        return ControllerFailure(repr(exc), traceback.format_exc(limit=TRACEBACK_LIMIT))


@dataclass
class BusState:
    vid: str
    controller: Any
    observer: Observer
    monitor: BusMonitor
    supervisor: Supervisor
    passive: bool
    every: int
    d_min: float
    h_s: float
    decel_e: float
    engine_on: bool = True
    speed_mode: int = CONTROLLED_SPEED_MODE
    last_cmd: Command | None = None
    held_since: float | None = None
    steps: int = 0
    route_len: int = 0            # edges of the route (arrival = on its last edge)
    route_index: int = 0          # last observed route index
    route_length_m: float = float("nan")   # driving distance from the departure to the route's end
    stops_planned: int = 0        # stops in the plan at departure
    in_teleport: bool = False     # off the network in a SUMO teleport (kept; recorded again when back)

    def due(self) -> bool:
        """Whether the controller is called this step (else the held command is used)."""
        return self.last_cmd is None or self.steps % self.every == 0

    def take(self, result, obs, dt: float, on_error: Callable[["ControllerFailure"], None]) -> Command:
        """The command of this step from ``result``: what ``call_controller`` returned when the bus
        was ``due`` (a ``ControllerFailure`` is noted and gives the safe stop), else None (held)."""
        cmd = self.last_cmd
        if result is not None:
            if isinstance(result, Command):
                cmd = result
            else:
                on_error(result)
                cmd = safe_stop(obs, dt)
        self.steps += 1
        self.last_cmd = cmd
        return cmd

    def hold_at_stop(self, sim, st, v_cmd: float, mode: str, now: float) -> tuple[float, str]:
        """Speed 0 while SUMO holds the bus at its stop; resume a stop SUMO does not end."""
        if not st.stop_reached:
            return v_cmd, mode
        if st.dwell_remaining_s <= 0.0:
            self.held_since = self.held_since if self.held_since is not None else now
            if now - self.held_since > RESUME_AFTER_S:
                sim.vehicle.resume(self.vid)
                self.held_since = None
        else:
            self.held_since = None
        return 0.0, "dwell"

    def back_from_teleport(self, leader_decel) -> None:
        """SUMO put the bus back after a teleport (counted when it began): judge nothing across it."""
        self.in_teleport = False
        self.monitor.after_teleport()
        self.supervisor = Supervisor(self.decel_e, leader_decel)


def route_extent(sim, vid: str) -> tuple[float, int]:
    """(driving distance from where the bus is now to the end of its route's last edge, number of
    planned stops), read once when the bus departs. SUMO's default arrival is the end of the last
    edge (the TraCI API does not expose a vehicle's arrivalPos). NaN when SUMO cannot tell."""
    V = sim.vehicle
    length = float("nan")
    try:
        last = V.getRoute(vid)[-1]
        d = float(V.getDrivingDistance(vid, last, float(sim.lane.getLength(f"{last}_0"))))
        if d > -1e29:
            length = max(0.0, d)
    except Exception:  # noqa: BLE001 - unknown: the summary then has no route fraction
        pass
    try:
        stops = len(V.getStops(vid, 0))
    except Exception:  # noqa: BLE001
        stops = 0
    return length, stops


def drop_stop(sim, vid: str, stop_id: str, notes: list[str]) -> None:
    """Remove a missed stop from SUMO's plan so SUMO does not force a halt at the lane end."""
    try:
        stops = sim.vehicle.getStops(vid, 1)
        if stops and (stops[0].stoppingPlaceID == stop_id or not stops[0].stoppingPlaceID):
            sim.vehicle.replaceStop(vid, 0, "")
            notes.append(f"{vid}: missed stop {stop_id} removed from SUMO's plan")
    except Exception as exc:  # noqa: BLE001
        notes.append(f"{vid}: could not remove missed stop {stop_id}: {exc}")
