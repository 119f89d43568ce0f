"""SPaT from libsumo: the lights ahead of a vehicle as ``spat.LightAhead`` (plain data).

``lights_ahead(traci_like, veh_id, now_s)`` is called every control step for every controlled
bus; ``traci_like`` is the ``libsumo`` module (or ``traci``, or a fake with the same calls).
Program logics are cached per (tls, programID); the cache is checked cheaply every call against
the state SUMO reports for the bus's link and reloaded on a mismatch (e.g. ``setProgramLogic``
or a new simulation with the same ids). Windows are also cached per (tls, link, time) so several
buses approaching the same light in one step share the work.

Distances are getNextTLS's: from the vehicle front to the stop line (the end of the lane before
the junction), exactly the convention of ``LightAhead.distance_m``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..spat import LightAhead, PhaseSpec, SignalWindow, as_phase, latest_green_end, signal_class, \
    windows_from_program

_STATIC = 0  # libsumo.TRAFFICLIGHT_TYPE_STATIC


@dataclass(frozen=True)
class _Logic:
    program: str
    phases: tuple[PhaseSpec, ...]
    actuated: bool


class SpatReader:
    """Caching reader for one simulation. ``lights_ahead`` is the per-step entry point."""

    def __init__(self, traci_like: Any = None, horizon_s: float = 300.0):
        self.traci = traci_like
        self.horizon_s = horizon_s
        self._logics: dict[tuple[str, str], _Logic] = {}
        self._dyn: dict[str, tuple] = {}  # tls -> (now, program, phase, next_switch, spent)
        self._wins: dict[tuple, tuple[tuple[SignalWindow, ...], bool]] = {}
        self._wins_time = None
        self._abs: dict[tuple, tuple[tuple[float, float, str], ...]] = {}
        self._last_now = -float("inf")
        self._switched: set[str] = set()  # tls seen switching phase (getSpentDuration valid)
        self.reloads = 0

    def clear(self) -> None:
        self._logics.clear()
        self._dyn.clear()
        self._wins.clear()
        self._wins_time = None
        self._abs.clear()
        self._switched.clear()

    # ---- libsumo access -------------------------------------------------------------------
    def _logic(self, tls: str, program: str, reload: bool = False) -> _Logic | None:
        key = (tls, program)
        if not reload and key in self._logics:
            return self._logics[key]
        self.reloads += 1
        tl = self.traci.trafficlight
        found = None
        for lg in tl.getAllProgramLogics(tls):
            if lg.programID == program:
                found = lg
                break
        if found is None:
            self._logics.pop(key, None)
            return None
        logic = _Logic(program, tuple(as_phase(p) for p in found.phases),
                       int(found.type) != _STATIC)
        self._logics[key] = logic
        return logic

    def _dynamic(self, tls: str, now_s: float) -> tuple:
        d = self._dyn.get(tls)
        if d is not None and d[0] == now_s:
            return d
        tl = self.traci.trafficlight
        program = tl.getProgram(tls)
        phase = tl.getPhase(tls)
        nsw = tl.getNextSwitch(tls)
        if d is not None and (d[1] != program or d[2] != phase):
            self._switched.add(tls)
        d = (now_s, program, phase, nsw, None)
        self._dyn[tls] = d
        return d

    def _windows(self, tls: str, link: int, state_now: str, now_s: float,
                 horizon_s: float) -> tuple[tuple[SignalWindow, ...], bool, float]:
        if self._wins_time != now_s:
            self._wins.clear()
            self._wins_time = now_s
        key = (tls, link, horizon_s)
        hit = self._wins.get(key)
        if hit is not None:
            return hit
        _, program, phase, nsw, _ = self._dynamic(tls, now_s)
        next_in = nsw - now_s
        cls_now = signal_class(state_now)
        logic = self._logic(tls, program)
        ok = (logic is not None and 0 <= phase < len(logic.phases)
              and link < len(logic.phases[phase].state)
              and signal_class(logic.phases[phase].state[link]) == cls_now)
        if not ok:  # stale cache (or no usable logic): reload once
            logic = self._logic(tls, program, reload=True)
            ok = (logic is not None and 0 <= phase < len(logic.phases)
                  and link < len(logic.phases[phase].state)
                  and signal_class(logic.phases[phase].state[link]) == cls_now)
        if not ok:
            # state set directly via TraCI (program "online") or inconsistent: only "now" is known
            res = (tuple(w for w in (SignalWindow(0.0, max(0.0, next_in), cls_now),
                                     SignalWindow(max(0.0, next_in), horizon_s, "R"))
                         if w.end_s > w.start_s), False, float("nan"))
        else:
            # windows relative to the phase's scheduled switch are valid for the whole phase
            # (fixed time) or until SUMO reschedules (actuated): cache them in absolute time and
            # shift; computed to horizon past the switch, so coverage >= horizon from any now.
            tin = None
            if logic.actuated and tls in self._switched:
                # getSpentDuration ignores the offset until the first switch (it counts from t=0,
                # underestimating the time in phase, which would overstate the guaranteed
                # green): before a switch has been seen use the bound needing no elapsed time.
                tin = self.traci.trafficlight.getSpentDuration(tls)
            phase_start = None if tin is None else round(now_s - tin, 6)
            akey = (tls, link, program, phase, nsw, phase_start, horizon_s)
            absw = self._abs.get(akey)
            if absw is None:
                if len(self._abs) > 4096:
                    self._abs.clear()
                rel = windows_from_program(logic.phases, link, phase, next_in,
                                           max(0.0, next_in) + horizon_s,
                                           actuated=logic.actuated, time_in_phase_s=tin)
                absw = self._abs[akey] = tuple((w.start_s + now_s, w.end_s + now_s, w.state)
                                               for w in rel)
            latest = (latest_green_end(logic.phases, link, phase, next_in, tin) if logic.actuated
                      else float("nan"))
            res = (tuple(SignalWindow(max(0.0, a - now_s), b - now_s, st)
                         for a, b, st in absw if b > now_s and a - now_s < horizon_s),
                   not logic.actuated, latest)
        self._wins[key] = res
        return res

    def lights_ahead(self, veh_id: str, now_s: float, max_distance_m: float = 1000.0,
                     horizon_s: float | None = None) -> tuple[LightAhead, ...]:
        """The lights on ``veh_id``'s route within ``max_distance_m``, nearest first, with their
        windows relative to ``now_s`` (the current simulation time) up to ``horizon_s``."""
        if now_s < self._last_now:  # time went backwards: a new simulation
            self.clear()
        self._last_now = now_s
        hz = self.horizon_s if horizon_s is None else horizon_s
        out = []
        for tls, link, dist, state in self.traci.vehicle.getNextTLS(veh_id):
            if dist > max_distance_m:
                break
            wins, exact, latest = self._windows(tls, int(link), state, now_s, hz)
            out.append(LightAhead(tls_id=tls, distance_m=float(dist), windows=wins, exact=exact,
                                  link_index=int(link), green_latest_end_s=latest))
        return tuple(out)


_DEFAULT: dict[int, SpatReader] = {}


def lights_ahead(traci_like: Any, veh_id: str, now_s: float, max_distance_m: float = 1000.0,
                 horizon_s: float = 300.0, reader: SpatReader | None = None
                 ) -> tuple[LightAhead, ...]:
    """Functional entry point: a per-module default ``SpatReader`` (or the one given)."""
    if reader is None:
        reader = _DEFAULT.get(id(traci_like))
        if reader is None or reader.traci is not traci_like:
            reader = _DEFAULT[id(traci_like)] = SpatReader(traci_like, horizon_s)
    return reader.lights_ahead(veh_id, now_s, max_distance_m, horizon_s)
