"""A SUMO-free closed loop for controller tests: point-mass bus and lead on a straight road.

The bus follows the commanded speed exactly (as SUMO does with speedMode 0) and positions
advance with the trapezoidal (ballistic) rule, like SUMO's ballistic update.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sumo_eacc.mpc.observation import BusStopAhead, LeaderObs, Observation
from sumo_eacc.spat import LightAhead, SignalWindow


@dataclass
class FixedLight:
    tls_id: str
    position_m: float
    cycle_s: float
    green_s: float
    amber_s: float
    offset_s: float = 0.0

    def state(self, t: float) -> str:
        x = (t + self.offset_s) % self.cycle_s
        return "G" if x < self.green_s else ("Y" if x < self.green_s + self.amber_s else "R")

    def windows(self, now: float, horizon_s: float = 300.0) -> tuple[SignalWindow, ...]:
        out, t = [], now
        while t < now + horizon_s:
            x = (t + self.offset_s) % self.cycle_s
            st = self.state(t)
            end_x = self.green_s if st == "G" else (self.green_s + self.amber_s if st == "Y" else self.cycle_s)
            dur = end_x - x
            if dur <= 1e-9:  # t sits on a phase boundary up to rounding: step past it
                t += 1e-6
                continue
            out.append(SignalWindow(t - now, t - now + dur, st))
            t += dur
        return tuple(out)


@dataclass
class Trace:
    t: list = field(default_factory=list)
    x: list = field(default_factory=list)
    v: list = field(default_factory=list)
    a: list = field(default_factory=list)
    engine_on: list = field(default_factory=list)
    gap: list = field(default_factory=list)
    lead_v: list = field(default_factory=list)
    lead_x: list = field(default_factory=list)
    fallback: list = field(default_factory=list)
    mode: list = field(default_factory=list)
    solve_ms: list = field(default_factory=list)
    dwell_served: list = field(default_factory=list)

    def arrays(self) -> dict:
        return {k: np.asarray(v) for k, v in self.__dict__.items()}


def run_closed_loop(controller, duration_s: float, lead_speed=None, lead_start_m: float = 30.0,
                    bus_v0: float = 10.0, lights=(), bus_stops=(), speed_limit_mps: float = 16.0,
                    grade_rad: float = 0.0, prescient: bool = True, bus_length_m: float = 12.0,
                    dwell_s: float = 10.0) -> Trace:
    """Run ``controller`` for ``duration_s``. ``lead_speed(t)`` gives the lead's speed or None."""
    dt = controller.dt_s
    steps = int(round(duration_s / dt))
    x, v, a_prev = 0.0, bus_v0, 0.0
    lead_x = lead_start_m + bus_length_m
    served = set()
    dwell_left = 0.0
    tr = Trace()
    prof_d = np.array([0.0, 5000.0])
    for i in range(steps):
        t = i * dt
        leader = None
        if lead_speed is not None:
            vl = float(lead_speed(t))
            gap = lead_x - x - bus_length_m
            future = np.array([lead_speed(t + k * dt) for k in range(controller.horizon + 2)]) if prescient else None
            if gap <= 150:
                leader = LeaderObs("lead", gap, vl, 0.0, future)
        la = tuple(LightAhead(L.tls_id, L.position_m - x, L.windows(t)) for L in lights if L.position_m - x > -0.1)
        stop = None
        for sid, (start, end) in bus_stops:
            if sid not in served and end - x > -0.5:
                stop = BusStopAhead(sid, start - x, end - x, dwell_s)
                break
        if stop is not None and dwell_left <= 0 and v < 0.05 and stop.distance_to_start_m <= 0 <= stop.distance_to_end_m:
            dwell_left = dwell_s
        obs = Observation(t, v, a_prev, prof_d, np.full(2, grade_rad), np.full(2, speed_limit_mps),
                          leader=leader, lights=la, bus_stop=stop, dwell_remaining_s=dwell_left)
        cmd = controller.step(obs)
        if dwell_left > 0:
            dwell_left -= dt
            if dwell_left <= 1e-9:
                served.add(stop.stop_id)
                dwell_left = 0.0
                tr.dwell_served.append(stop.stop_id)
        v_new = max(cmd.speed_mps, 0.0) if dwell_left <= 0 else 0.0
        tr.t.append(t); tr.x.append(x); tr.v.append(v); tr.engine_on.append(cmd.engine_on)
        tr.gap.append(lead_x - x - bus_length_m if lead_speed is not None else np.nan)
        tr.lead_v.append(lead_speed(t) if lead_speed is not None else np.nan)
        tr.lead_x.append(lead_x)
        tr.fallback.append(cmd.fallback_level); tr.mode.append(cmd.mode); tr.solve_ms.append(cmd.solve_ms)
        a_prev = (v_new - v) / dt
        tr.a.append(a_prev)
        x += dt / 2 * (v + v_new)
        if lead_speed is not None:
            lead_x += dt / 2 * (lead_speed(t) + lead_speed(t + dt))
        v = v_new
    return tr
