"""Safety and service monitors, independent of the controller.

They read the same per-step ``Sensed`` values the Observation was built from, the command the
driver applied, and simulation-wide events read once per step (``SimEvents``); they never
touch SUMO themselves. Every finding is an *event column* of the trace row (so the summary can
be recomputed from the trace alone):

* ``ev_collision``  — a new collision (pair not colliding the step before) involving the bus
  (SUMO ``simulation.getCollisions``; the driver runs SUMO with ``--collision.mingap-factor 0``,
  i.e. physical overlap only, and ``--collision.action warn``).
* ``ev_red_light``  — the bus front crossed a stop line while its link was amber/red and, at
  some moment of that non-green interval, ``spat.could_stop(d, v, COMFORT_DECEL_MPS2)`` held
  (the one amber rule of ``spat.py``; red lights are always preceded by such a moment unless the
  light jumped straight from green to red in front of the bus).
* ``ev_stop_served`` / ``ev_stop_missed`` — stop id. Served: SUMO registered the stop *and* the
  bus front stood inside [startPos, endPos] (SUMO also "registers" a stop after a forced
  emergency halt at the end of the lane when the bus overshot it; that counts as missed).
  Missed: the bus passed the stop's end on its lane without being served.
* ``ev_stop_at_red`` — the bus came to a halt within 60 m before a non-green light.
* ``gap_margin_m`` = leader gap − safe gap d_s (``safe_gap_m``); the summary takes the min.
* ``speeding`` — speed above the lane limit + 0.1 m/s.
* ``ev_emergency_brake`` — the driver's safety supervisor started clamping the command.
* ``ev_sumo_override`` — SUMO's speed differs from the speed the driver set (e.g. SUMO brakes
  hard into a stop it thinks the bus is about to miss): SUMO never overrides silently.
* ``ev_teleport`` (SUMO's teleport, or a jump along the route the speed cannot explain, e.g.
  ``vehicle.moveTo``; a teleport that takes the bus off the network is counted once, on its last
  row before it, and the bus is recorded again when SUMO puts it back), ``ev_vanished`` (removed
  without arriving), ``ev_cut_in`` (a new leader more than ``CUT_IN_DROP_M`` closer than the one
  before, or, where there was none, closer than the safe gap: a vehicle merging or crossing in
  front inside a junction, seen at 2.6 m, issue 19 finding 4),
  ``ev_leader_vanished`` (the leader left the simulation while within sensor range),
  ``ev_program_change`` (the bus's next light changed program or timing at run time; the
  driver's ``TlsWatch`` says which lights changed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..spat import COMFORT_DECEL_MPS2, could_stop, signal_class

EVENT_COLUMNS = (
    "ev_collision", "ev_red_light", "ev_stop_served", "ev_stop_missed", "ev_stop_at_red",
    "ev_emergency_brake", "ev_sumo_override", "ev_teleport", "ev_vanished", "ev_cut_in",
    "ev_leader_vanished", "ev_program_change", "speeding", "gap_margin_m",
)

STOP_TOL_M = 0.5
#: a new leader this much closer than the previous one cut in
CUT_IN_DROP_M = 3.0
HALT_MPS = 0.1
#: getStopState bit of a vehicle parked at its stop (off the lane; libsumo's stopState bit 1)
STOP_PARKING = 2


@dataclass
class SimEvents:
    """Simulation-wide facts of one step, read once by the driver."""

    time_s: float
    collisions: tuple[tuple[str, str], ...] = ()
    teleports: frozenset = frozenset()
    arrived: frozenset = frozenset()
    vehicle_ids: frozenset = frozenset()
    program_changes: frozenset = frozenset()   # lights whose program/timing changed this step
    light_states: dict = field(default_factory=dict)  # tls id -> state string after this step
    teleporting: frozenset = frozenset()       # vehicles in a SUMO teleport (off the network)


def empty_events() -> dict:
    return {"ev_collision": 0, "ev_red_light": 0, "ev_stop_served": "", "ev_stop_missed": "",
            "ev_stop_at_red": 0, "ev_emergency_brake": 0, "ev_sumo_override": 0, "ev_teleport": 0,
            "ev_vanished": 0, "ev_cut_in": 0, "ev_leader_vanished": 0, "ev_program_change": 0, "speeding": False,
            "gap_margin_m": float("nan")}


@dataclass
class BusMonitor:
    """Per-bus monitor state. ``update`` once per step, after sensing and before applying."""

    vehicle_id: str
    comfort_decel_mps2: float = COMFORT_DECEL_MPS2
    counts: dict = field(default_factory=dict)
    _prev: object = None
    _pairs: frozenset = frozenset()
    _approach: tuple | None = None      # (tls, link) of the current non-green interval
    _could_stop: bool = False
    _served: set = field(default_factory=set)
    _missed: set = field(default_factory=set)
    _last_applied: float | None = None
    _supervising: bool = False

    def update(self, st, sim: SimEvents, safe_gap_m: float = float("nan"),
               supervisor_reason: str = "") -> dict:
        ev = empty_events()
        prev = self._prev
        v = self.vehicle_id
        # collisions
        pairs = frozenset(p for p in sim.collisions if v in p)
        ev["ev_collision"] = len(pairs - self._pairs)
        self._pairs = pairs
        ev["ev_teleport"] = int(v in sim.teleports)
        # a jump along the route that the speed cannot explain (vehicle.moveTo, TraCI teleport)
        # (the odometer getDistance counts such a jump; lane changes do not move it)
        if prev is not None and math.isfinite(st.distance_m) and math.isfinite(prev.distance_m):
            reach = max(prev.speed_mps, st.speed_mps) * max(st.time_s - prev.time_s, 0.0) + 1.0
            if abs(st.distance_m - prev.distance_m) > reach:
                ev["ev_teleport"] = 1
        # SUMO override of the speed set last step
        if self._last_applied is not None and abs(st.speed_mps - self._last_applied) > 0.05:
            ev["ev_sumo_override"] = 1
        # red light: track the non-green interval of the next light, detect crossing
        # (a lane change may change the link index of the same stop line: the approach is keyed
        # by the light id, and a crossing needs the stop line within reach of this step)
        if prev is not None and prev.next_tls:
            moved = max(prev.speed_mps, st.speed_mps) * max(st.time_s - prev.time_s, 0.0)
            crossed = ((st.next_tls != prev.next_tls
                        or not (st.next_tls_distance_m <= prev.next_tls_distance_m + 1.0))
                       and prev.next_tls_distance_m <= moved + 1.0)
            if crossed:
                # the state that governed this step ([t - dt, t)), else the one read last step
                now_state = sim.light_states.get(prev.next_tls, "")
                link = prev.next_tls_link
                state = now_state[link] if 0 <= link < len(now_state) else prev.next_tls_state
                cls = signal_class(state) if state else "G"
                green_now = signal_class(prev.next_tls_state or "G") == "G" or cls == "G"
                if not green_now and self._could_stop and self._approach == prev.next_tls \
                        and not ev["ev_teleport"]:   # a teleport is counted once, as a teleport
                    ev["ev_red_light"] = 1
                self._approach, self._could_stop = None, False
        if st.next_tls:
            key = st.next_tls
            cls = signal_class(st.next_tls_state)
            if cls == "G":
                self._approach, self._could_stop = None, False
            else:
                if self._approach != key:
                    self._approach, self._could_stop = key, False
                if could_stop(st.next_tls_distance_m, st.speed_mps, self.comfort_decel_mps2):
                    self._could_stop = True
            # halted before a non-green light
            if (prev is not None and prev.speed_mps > HALT_MPS >= st.speed_mps and cls != "G"
                    and st.next_tls_distance_m < 60.0 and not st.stop_reached):
                ev["ev_stop_at_red"] = 1
        # bus stops
        if st.stop_id:
            if st.stop_reached and st.stop_id not in self._served and st.stop_id not in self._missed:
                # SUMO registered the stop: served when the front is inside [startPos, endPos]
                # (a bus queued behind another one at an occupied stop is registered with only
                # its front inside); an emergency halt past the end after an overshoot is missed
                # a bus parked at its stop (parking="1") is off the lane: getLaneID is '' while
                # it stands there, and SUMO only parks it once it reached the stop
                parked = bool(st.stop_state & STOP_PARKING) and st.lane == ""
                inside = parked or (st.lane == st.stop_lane
                                    and st.stop_start_m - STOP_TOL_M <= st.lane_pos_m <= st.stop_end_m + STOP_TOL_M)
                if inside:
                    self._served.add(st.stop_id)
                    ev["ev_stop_served"] = st.stop_id
                else:
                    self._missed.add(st.stop_id)
                    ev["ev_stop_missed"] = st.stop_id
            elif (not st.stop_reached and st.stop_id not in self._missed
                  and st.edge == st.stop_lane.rsplit("_", 1)[0]
                  and st.lane_pos_m > st.stop_end_m + STOP_TOL_M):
                self._missed.add(st.stop_id)
                ev["ev_stop_missed"] = st.stop_id
        # leader
        if st.leader_id:
            if math.isfinite(safe_gap_m):
                ev["gap_margin_m"] = st.leader_gap_m - safe_gap_m
            if prev is not None and prev.leader_id != st.leader_id and (
                    (prev.leader_id and st.leader_gap_m < prev.leader_gap_m - CUT_IN_DROP_M)
                    or (not prev.leader_id and st.leader_gap_m < safe_gap_m)):
                ev["ev_cut_in"] = 1
        # the leader left the simulation without arriving (also when another car is seen behind it)
        if prev is not None and prev.leader_id and prev.leader_id != st.leader_id \
                and prev.leader_id not in sim.vehicle_ids and prev.leader_id not in sim.arrived \
                and prev.leader_id not in sim.teleporting:
            ev["ev_leader_vanished"] = 1
        ev["ev_program_change"] = int(bool(st.next_tls) and st.next_tls in sim.program_changes)
        ev["speeding"] = bool(st.speed_mps > st.speed_limit_mps + 0.1)
        # supervisor events
        sup = bool(supervisor_reason)
        ev["ev_emergency_brake"] = int(sup and not self._supervising)
        self._supervising = sup
        self._prev = st
        for k, val in ev.items():
            if k.startswith("ev_") and val:
                self.counts[k] = self.counts.get(k, 0) + 1
        return ev

    @property
    def approached(self) -> str | None:
        """The light the bus had ahead at its last update (its state is read after the next step)."""
        return self._prev.next_tls if self._prev is not None else None

    def after_teleport(self) -> None:
        """The bus is back on the network after a SUMO teleport (counted when it began): nothing
        is judged across the jump (no second teleport from the odometer, no line crossing, no
        cut-in), and the speed SUMO gives it is no override."""
        self._prev = None
        self._approach, self._could_stop = None, False
        self._last_applied = None

    def applied(self, speed_mps: float | None) -> None:
        """The speed the driver set for the coming step (None for SUMO-driven peers)."""
        self._last_applied = speed_mps

    def missed(self, stop_id: str) -> bool:
        return stop_id in self._missed
