"""The lead replay: the scenario's lead vehicle drives its recorded speed profile.

The lead replays its profile with speedMode 0 (``setSpeed`` each step from the profile sampled at
its replay clock + dt, linear interpolation). A lead that obeys the lights (``[lead]
obey_lights``) keeps SUMO's checks on; while SUMO holds it back (a red light, a queue) its clock
pauses and the controllers get no prescient future of it. After the profile ends the lead is
handed back to SUMO (``HANDBACK_SPEED_MODE``). Without a data dir it is an ordinary SUMO car. The
lead is logged through the same bus model (role ``lead``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .monitors import empty_events
from .observe import NetworkCache, Sensed
from .record import trace_row

#: the speedMode of a replaying lead (setSpeed exact) and of a lead handed back to SUMO (all of
#: SUMO's checks on: its default)
REPLAY_SPEED_MODE = 0
HANDBACK_SPEED_MODE = 31


@dataclass
class LeadReplay:
    vid: str
    t_dep: float
    profile: tuple | None
    released: bool = False
    odo0: float = 0.0
    obey: bool = False      # SUMO's checks on (red lights, leaders): the clock pauses while held
    clock: float = 0.0      # profile time replayed so far (= time since departure unless held)
    wanted: float = 0.0     # the profile speed asked for in the last step

    #: a lead more than this below the profile speed it was asked for is held back by SUMO
    #: (a red light, a queue): its profile's clock waits
    HELD_MPS = 0.5

    held: bool = False      # SUMO holds it back this step (red light, queue)

    @classmethod
    def depart(cls, sim, vid: str, now: float, profile: tuple | None, obey: bool) -> "LeadReplay":
        """The lead departed at ``now``: start its replay (SUMO's checks off unless it obeys)."""
        lead = cls(vid, now, profile, odo0=float(sim.vehicle.getDistance(vid)), obey=obey)
        if profile is not None and not obey:
            sim.vehicle.setSpeedMode(vid, REPLAY_SPEED_MODE)
        return lead

    def advance(self, dt: float, speed_now: float) -> None:
        self.held = self.obey and speed_now < self.wanted - self.HELD_MPS
        if not self.held:
            self.clock += dt

    def step(self, sim, now: float, dt: float, notes: list[str]) -> None:
        """Set the speed to reach at the end of the coming step (or hand the lead back)."""
        if self.profile is None or self.released:
            return
        V = sim.vehicle
        tp, vp = self.profile
        if now > self.t_dep:
            self.advance(dt, float(V.getSpeed(self.vid)))
        t_rel = self.clock + dt
        if t_rel > tp[-1]:
            self.released = True
            V.setSpeed(self.vid, -1)
            V.setSpeedMode(self.vid, HANDBACK_SPEED_MODE)
            notes.append(f"lead profile ended at t={now:.1f} s; lead handed back to SUMO")
        else:
            self.wanted = float(np.interp(t_rel, tp, vp))
            V.setSpeed(self.vid, self.wanted)

    def future(self, leader_id: str, n: int, step: float):
        """The lead's next ``n`` profile speeds ``step`` s apart, for a bus following it (pmpc);
        None when the leader is not the replaying lead (or SUMO holds it back)."""
        if leader_id != self.vid or self.profile is None or self.released or self.held:
            return None   # while SUMO holds an obeying lead back, its future is not the profile
        tp, vp = self.profile
        return np.interp(self.clock + step * np.arange(n), tp, vp)

    def row(self, sim, now: float, cache: NetworkCache) -> dict:
        """The lead's trace row (role ``lead``; no command, no monitor but its own events)."""
        V = sim.vehicle
        v = self.vid
        lane = V.getLaneID(v)
        st = Sensed(vehicle_id=v, time_s=now, edge=V.getRoadID(v), lane=lane, lane_pos_m=V.getLanePosition(v),
                    route_index=V.getRouteIndex(v), route_pos_m=float("nan"),
                    distance_m=float(V.getDistance(v)) - self.odo0, speed_mps=V.getSpeed(v),
                    accel_mps2=V.getAcceleration(v), grade_rad=math.radians(V.getSlope(v)),
                    speed_limit_mps=cache.lane_speed(lane) if lane else float("nan"), stop_state=0)
        st.fuel_hbefa_g_s = V.getFuelConsumption(v) / 1000.0
        mode = "replay" if self.profile is not None and not self.released else "sumo"
        row = trace_row(st, "lead", True, None, mode, float("nan"), "", float("nan"))
        ev = empty_events()
        ev["ev_collision"] = 0
        row.update(ev)
        return row
