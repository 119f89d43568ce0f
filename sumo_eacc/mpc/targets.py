"""Which stop the MPC plans for this step: a bus stop, a red (or amber) light, or none, and the
free-driving reference speed (the green wave, paper eq. 1, for the HMPC with full SPaT; the
baseline sees only the current phase of the next light).

Pure functions of the settings, the observation and the previous step's amber decision
(``MPCController.build_instance`` calls ``stop_target``); the amber rule and the windows are
``sumo_eacc.spat``'s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import spat
from .observation import Observation
from .settings import MPCSettings

#: Front of the bus this far before the end of a bus stop (it must halt inside the stop).
BUS_STOP_END_MARGIN_M = 1.0
#: A light reported with its stop line at most this far behind the front still governs (a
#: front standing on the line, within rounding, has not crossed it).
LIGHT_BEHIND_M = 0.5


@dataclass
class StopTarget:
    kind: str          # "red" | "bus_stop"
    ident: str
    distance_m: float  # to the point where the front should halt


def stop_target(s: MPCSettings, switching: bool, obs: Observation, v_cap: float,
                amber_stop: str = "") -> tuple[StopTarget | None, float, str, str]:
    """The active stop (if any), the reference speed for free driving, a mode tag, and the light
    whose amber the amber rule decided to stop for ('' if none); ``switching``: the HMPC (engine
    on/off), which plans with the full SPaT when ``s.spat == "full"``.

    ``amber_stop``: that decision of the previous step. The amber rule decides once, when the
    light turns amber, and the bus keeps stopping while it stays amber and braking can still stop
    it before the line: re-decided every step, a baseline bus braking comfortably (1.5 m/s²) for
    an amber saw ``could_stop`` at the rule's 2 m/s² turn false on the way, drove on and met the
    red 16 m before the line at 11 m/s (Berlin, bus_200:1.0 at t = 383 s: a safe stop at
    3.6 m/s²; the baseline sees only the current phase, so ``spat.clears_before_red`` cannot
    tell it that the amber ends before it arrives)."""
    v = max(obs.speed_mps, 0.0)
    set_speed = min(s.set_speed_mps or v_cap, v_cap)  # v_cap = min(limit here, bus top speed)
    targets: list[StopTarget] = []
    bs = obs.bus_stop
    if bs is not None and bs.distance_to_end_m <= s.stop_lookahead_m and bs.distance_to_end_m > -1.0:
        aim = bs.distance_to_end_m - BUS_STOP_END_MARGIN_M
        if aim < bs.distance_to_start_m:  # very short stop: aim at its middle
            aim = 0.5 * (bs.distance_to_start_m + bs.distance_to_end_m)
        targets.append(StopTarget("bus_stop", bs.stop_id, aim))
    lights = [light for light in obs.lights if light.distance_m >= -LIGHT_BEHIND_M]
    v_ref = set_speed
    tag = "cruise"
    decided = ""
    held = next((light for light in lights if amber_stop and light.tls_id == amber_stop and light.kind == "tls"
                 and light.current_state == "Y"), None)
    if held is not None:
        aim = red_aim(s, held, v, decided=True)
        if aim is not None:
            targets.append(StopTarget("red", held.tls_id, aim))
            decided = held.tls_id
    if switching and s.spat == "full":  # HMPC: full SPaT, green wave
        before_stop = [light for light in lights if bs is None or light.distance_m < bs.distance_to_start_m]
        if before_stop:
            gw = spat.green_wave_speed(before_stop, s.green_wave_min_speed_mps, v_cap, set_speed,
                                        choice=s.green_wave_choice, margin_s=s.green_wave_margin_s)
            v_ref = gw.v_ref_mps
            tag = "green-wave" if gw.feasible else "plan-stop"
            if not gw.feasible and gw.stop_at is not None and gw.stop_at.kind != "bus_stop" \
                    and not clears_actuated_green(s, gw.stop_at, v, v_cap):
                aim = red_aim(s, gw.stop_at, v)
                if aim is not None:
                    targets.append(StopTarget("red", gw.stop_at.tls_id, aim))
        for light in lights:
            if light.distance_m <= s.stop_lookahead_m and spat.must_stop_for(
                    light, v, spat.COMFORT_DECEL_MPS2, v_max_mps=v_cap, margin_s=1.0):
                aim = red_aim(s, light, v)
                if aim is not None:
                    targets.append(StopTarget("red", light.tls_id, aim))
                    if light.current_state == "Y" and not decided and _tight(s, light, v):
                        decided = light.tls_id
                    break
    else:  # baseline (and HMPC with spat="current"): only the current phase of the next light
        if lights:
            nxt = lights[0]
            now_only = spat.LightAhead(nxt.tls_id, nxt.distance_m,
                                       (spat.SignalWindow(0.0, float("inf"), nxt.current_state),),
                                       exact=True, link_index=nxt.link_index)
            if nxt.distance_m <= s.stop_lookahead_m and spat.must_stop_for(
                    now_only, v, spat.COMFORT_DECEL_MPS2, v_max_mps=v_cap):
                aim = red_aim(s, now_only, v)
                if aim is not None:
                    targets.append(StopTarget("red", nxt.tls_id, aim))
                    if nxt.current_state == "Y" and not decided and _tight(s, nxt, v):
                        decided = nxt.tls_id
    if not targets:
        return None, v_ref, tag, decided
    best = min(targets, key=lambda t: t.distance_m)
    return best, v_ref, ("stop-" + best.kind), decided


def _tight(s: MPCSettings, light: spat.LightAhead, v: float) -> bool:
    """A stop for ``light`` needs more than the planned stops' comfortable deceleration: only then
    can braking comfortably turn the amber rule's ``could_stop`` false on the way, so only then is
    the amber decision kept (``stop_target``). Planned stops at or above the amber rule's own
    deceleration (``--drive punctual``: 2.5 m/s²) may brake late enough to turn it false from any
    start, so then every decision to stop for an amber is kept: re-decided, a bus braking at
    1.5-1.8 m/s² 14 m before an amber at 8 m/s drove on, and the supervisor, which keeps the
    amber rule's first answer as the red-light monitor does, braked it at 6.3 m/s² (city_grid,
    planned stops at 2.5 m/s², bus2 at D3, t = 339.2 s)."""
    if s.comfort_decel_mps2 >= spat.COMFORT_DECEL_MPS2:
        return True
    return max(light.distance_m, 0.0) < v * v / (2.0 * s.comfort_decel_mps2)


def clears_actuated_green(s: MPCSettings, light: spat.LightAhead, v: float, v_cap: float) -> bool:
    """An actuated light that is green now and that the bus may pass by the amber rule
    (``spat.must_stop_for``: it can cross before the latest end of this green): the green wave
    sees only the guaranteed green, which ends at the next possible switch -- under its 2 s
    margin at every step while SUMO extends the phase step by step -- so it found no green
    speed and planned a stop at a green line. The stop is planned when the amber comes
    (Berlin GS_cluster_1673527224: a bus stood 0.3 m before that green line for 40 s)."""
    # green by its program now (``green_latest_end_s`` is finite): also when its next decision
    # is now, which the windows give as "Y" (green or amber from now)
    return (not light.exact and math.isfinite(light.green_latest_end_s)
            and light.current_state in ("G", "Y")
            and not spat.must_stop_for(light, v, spat.COMFORT_DECEL_MPS2, v_max_mps=v_cap, margin_s=1.0))


def red_aim(s: MPCSettings, light: spat.LightAhead, v: float, decided: bool = False) -> float | None:
    """Where the front should halt for ``light`` (m ahead), or None: proceed.

    The aim is ``stop_line_margin_m`` before the line when the bus can still stop there at
    the comfortable deceleration. Otherwise: a light that is green now (its green ends within
    the planning margin) is passed -- the bus is in the dilemma zone and the light still
    permits crossing; so is an amber one the bus cannot stop for at the amber rule's
    deceleration (``spat.could_stop`` with ``spat.COMFORT_DECEL_MPS2``, the red-light
    monitor's rule: the dilemma zone) if it is over the line before red can come
    (``spat.clears_before_red``); otherwise it is stopped for as close before the line
    as braking allows, never behind the bus (a stop target behind the front makes the plan infeasible:
    seen 0.098 m before a line at 0.525 m/s, aim -0.2 m, a level-3 safe stop 5 cm short).
    ``decided``: the amber rule already decided to stop for this amber (``stop_target``): the
    bus keeps stopping. At an amber that even the brake limit cannot stop it for it drives on,
    whether or not it would be over the line before red (stopping at 4.5 m/s² on the line and
    crawling over it in the red is worse: Berlin bus_300:1.0, t = 701 s).
    """
    d = max(light.distance_m, 0.0)
    aim = d - s.stop_line_margin_m
    if aim >= v * v / (2.0 * s.comfort_decel_mps2):
        return aim
    if light.current_state == "G":
        return None
    if light.current_state == "Y" and not decided and not spat.could_stop(d, v, spat.COMFORT_DECEL_MPS2) \
            and spat.clears_before_red(light, v):
        return None  # amber it cannot stop for by the amber rule, over the line in time: proceed
    # the shortest stop of the discrete plan: v²/(2 b) plus up to v ΔT/2 of the trapezoid
    shortest = v * v / (2.0 * s.max_brake_decel_mps2) + 0.5 * v * s.dt_s
    if light.current_state == "Y" and shortest > d:
        return None  # amber and no braking stops it before the line (any more): drive on
    if shortest > d and green_whenever_reached(s, light, d, v):
        return None  # no braking stops it before the line, and the light is green by then: drive on
    return min(d, max(aim, shortest))


def green_whenever_reached(s: MPCSettings, light: spat.LightAhead, d: float, v: float) -> bool:
    """A fixed-time light (``exact``) that is green at every time the bus can reach its line
    ``d`` m ahead from v: from the earliest arrival (``max_accel_mps2``) to the latest
    (``max_brake_decel_mps2``; never, if braking stops it first) in one green window.

    Then a stop target for it is both impossible and needless. It came from the green wave's
    0.5 s start margin: a bus at 7.4 m/s 2.4 m before a red that turned green 0.2 s later
    arrived 0.13 s after the switch; the green wave found no speed, the stop target at the line
    made the plan infeasible and the level-3 safe stop braked it at 4.5 m/s² (city_grid, C3,
    ``--drive punctual``, bus2 at t = 302.8 s). The supervisor still holds the bus before
    the line until the green (``Sensed.next_tls_green_in_s``)."""
    if not light.exact or v <= 0.0:
        return False
    a, b = s.max_accel_mps2, s.max_brake_decel_mps2
    early = (math.sqrt(v * v + 2.0 * a * d) - v) / a
    disc = v * v - 2.0 * b * d
    if disc < 0.0:
        return False  # braking can still stop it before the line: the stop target is feasible
    late = (v - math.sqrt(disc)) / b
    w = light.window_at(early)
    return w is not None and w.state == "G" and w.end_s > late
