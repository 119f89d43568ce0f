"""Signal phase and timing (SPaT) as plain data, and the green-wave optimal speed (paper eq. 1).

Times are relative to *now* (seconds from the current simulation time); distances are from the
bus front to the stop line. No SUMO here: ``cosim.spat_reader`` builds these from libsumo.

How the controller uses this module each control step (see ``docs/deviations.md``, section
"SPaT and green wave")::

    lights = obs.lights                                  # from cosim.spat_reader.lights_ahead
    stop = bus_stop_as_red(bs.stop_id, bs.distance_to_start_m, ...) if bs else None
    gw = green_wave_speed(lights, v_min, v_max, set_speed, bus_stop=stop)
    # track gw.v_ref_mps; if gw.stop_at is not None plan a stop at gw.stop_at.distance_m
    # (it is red until gw.stop_at's first green window, for a bus stop until the dwell is over)

Link-state classes (SUMO letters -> planning class):

* ``G``, ``g`` (minor green, yields) -> ``"G"``;
* ``y``, ``Y`` (amber) -> ``"Y"`` (planned as red);
* ``r``, ``R``, ``u`` (red-yellow, still red), ``s`` (stop sign: must halt) -> ``"R"``;
* ``o`` (off, blinking: yield) and ``O`` (off, no signal: priority) -> ``"G"``: the signal does
  not forbid passing, SUMO's right-of-way rules then govern; crossing is never a violation;
* anything unknown -> ``"R"`` (conservative).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Iterable, Sequence

INF = float("inf")

#: Default lowest green-wave speed [m/s] (``MPCSettings.green_wave_min_speed_mps`` takes it):
#: arriving at a crawl long after a green start is not a green wave (and the paper's v_min, the
#: road's minimum speed, is usually 0 in a city). 4 m/s = 14.4 km/h, SUMO's GLOSA device's
#: ``device.glosa.min-speed`` as the glosa peer sets it.
DEFAULT_V_MIN_MPS = 4.0
#: Default time margin [s] before the end of green (start of amber/red) at the planned arrival.
DEFAULT_MARGIN_S = 2.0
#: Default time margin [s] after a future green start at the planned arrival.
DEFAULT_START_MARGIN_S = 0.5
#: Smallest margin used before a red (windows are half-open, arrival exactly at red is red).
MIN_MARGIN_S = 1e-3
#: The amber rule's deceleration [m/s^2] (controller, supervisor, monitor, junction guard): a bus
#: that can no longer stop at the line braking this hard when the light turns amber is committed
#: and drives on. It is not the deceleration the MPC plans stops with
#: (``MPCSettings.comfort_decel_mps2`` = 1.5 m/s^2, for standing passengers): the amber
#: decision may ask more of the brakes than a planned stop does.
COMFORT_DECEL_MPS2 = 2.0

_CLASS = {"G": "G", "g": "G", "o": "G", "O": "G", "y": "Y", "Y": "Y",
          "r": "R", "R": "R", "u": "R", "s": "R"}


def signal_class(ch: str) -> str:
    """Planning class "G" | "Y" | "R" of one SUMO link-state letter (see module docstring)."""
    return _CLASS.get(ch, "R")


@dataclass(frozen=True)
class SignalWindow:
    """One interval of a light's state for the bus's own link: [start_s, end_s) from now.

    ``state`` is "G" (may pass), "Y" (amber; treated as red for planning) or "R" (must not pass).
    ``end_s`` may be ``float('inf')`` for the last known window.
    """

    start_s: float
    end_s: float
    state: str


@dataclass(frozen=True)
class LightAhead:
    """A signalized stop line ahead of the bus on its route.

    ``exact`` is False for actuated programs, whose windows are conservative bounds (green only
    where it is green for every admissible phase duration).
    ``kind`` is "tls" for a traffic light, "bus_stop" for a bus stop planned as a red light
    (see ``bus_stop_as_red``); then ``tls_id`` is the stop id.
    """

    tls_id: str
    distance_m: float
    windows: tuple[SignalWindow, ...] = field(default_factory=tuple)
    exact: bool = True
    link_index: int = -1
    kind: str = "tls"
    #: actuated lights: the latest time (s from now) the green that is on now can last (every
    #: phase of its green run at maxDur); nan when not known or not green now
    green_latest_end_s: float = float("nan")

    def state_at(self, t_s: float) -> str:
        """State at time ``t_s`` from now; "R" beyond the known windows (conservative)."""
        for w in self.windows:
            if w.start_s <= t_s < w.end_s:
                return w.state
        return "R"

    @property
    def current_state(self) -> str:
        return self.state_at(0.0)

    def window_at(self, t_s: float) -> SignalWindow | None:
        """The window containing ``t_s`` (None beyond the known windows)."""
        for w in self.windows:
            if w.start_s <= t_s < w.end_s:
                return w
        return None

    def green_windows(self) -> tuple[SignalWindow, ...]:
        """The maximal green intervals (adjacent "G" windows merged)."""
        return tuple(w for w in merge_windows(self.windows) if w.state == "G")


def merge_windows(windows: Iterable[SignalWindow]) -> tuple[SignalWindow, ...]:
    """Merge touching windows of the same state, drop empty ones, fill gaps with "R" (unknown is
    red). Input must be time-ordered; an overlap is clipped to the previous window's end."""
    out: list[SignalWindow] = []

    def push(start: float, end: float, state: str) -> None:
        if out and out[-1].state == state:
            out[-1] = SignalWindow(out[-1].start_s, end, state)
        else:
            out.append(SignalWindow(start, end, state))

    for w in windows:
        start = w.start_s if not out else max(w.start_s, out[-1].end_s)
        if not w.end_s > start:
            continue
        if out and start > out[-1].end_s + 1e-9:
            push(out[-1].end_s, start, "R")
        push(start, w.end_s, w.state)
    return tuple(out)


# --------------------------------------------------------------------------------------------
# Program -> windows
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PhaseSpec:
    """One phase of a cyclic signal program (libsumo ``TraCIPhase`` converts via ``as_phase``).

    ``next`` as in SUMO: () = the following phase, (k,) = phase k, several = branching (unknown).
    """

    state: str
    duration_s: float
    min_dur_s: float = -1.0
    max_dur_s: float = -1.0
    next: tuple[int, ...] = ()

    @property
    def min_s(self) -> float:
        return self.duration_s if self.min_dur_s < 0 or math.isnan(self.min_dur_s) else self.min_dur_s

    @property
    def max_s(self) -> float:
        return self.duration_s if self.max_dur_s < 0 or math.isnan(self.max_dur_s) else self.max_dur_s


def as_phase(p: Any) -> PhaseSpec:
    """A PhaseSpec from a PhaseSpec, a tuple (state, duration[, minDur, maxDur[, next]]) or an
    object with ``state, duration, minDur, maxDur[, next]`` attributes (libsumo TraCIPhase)."""
    if isinstance(p, PhaseSpec):
        return p
    if isinstance(p, (tuple, list)):
        state, dur, *rest = p
        mn = float(rest[0]) if len(rest) > 0 else -1.0
        mx = float(rest[1]) if len(rest) > 1 else -1.0
        nxt = tuple(int(k) for k in rest[2]) if len(rest) > 2 else ()
        return PhaseSpec(str(state), float(dur), mn, mx, nxt)
    return PhaseSpec(str(p.state), float(p.duration), float(getattr(p, "minDur", -1.0)),
                     float(getattr(p, "maxDur", -1.0)),
                     tuple(int(k) for k in (getattr(p, "next", ()) or ())))


def _successor(phases: Sequence[PhaseSpec], k: int) -> int | None:
    nxt = phases[k].next
    if not nxt:
        return (k + 1) % len(phases)
    if len(nxt) == 1 and 0 <= nxt[0] < len(phases):
        return nxt[0]
    return None  # branching program: the sequence is not known


def latest_green_end(phases: Sequence[Any], link_index: int, current_phase: int, next_switch_in_s: float,
                     time_in_phase_s: float | None = None) -> float:
    """Actuated program: the latest end (s from now) of the green run of ``link_index`` that is on
    in ``current_phase`` -- the current phase at maxDur, then every following phase of the same
    class at its maxDur; nan when the link is not green now."""
    ph = [as_phase(p) for p in phases]
    if not 0 <= current_phase < len(ph) or signal_class(ph[current_phase].state[link_index]) != "G":
        return float("nan")
    p0 = ph[current_phase]
    tin = 0.0 if time_in_phase_s is None else max(0.0, float(time_in_phase_s))
    end = max(float(next_switch_in_s), p0.max_s - tin)
    k, guard = current_phase, 0
    while guard < len(ph):
        guard += 1
        nk = _successor(ph, k)
        if nk is None or nk == current_phase or signal_class(ph[nk].state[link_index]) != "G":
            break
        k = nk
        end += ph[k].max_s
    return end


def windows_from_program(phases: Sequence[Any], link_index: int, current_phase: int,
                         next_switch_in_s: float, horizon_s: float = 300.0,
                         actuated: bool = False,
                         time_in_phase_s: float | None = None) -> tuple[SignalWindow, ...]:
    """Future windows of one link of a cyclic program, from now up to (at least) ``horizon_s``.

    ``next_switch_in_s``: time until the current phase's scheduled end (fixed-time) or until the
    program's next decision (actuated; the phase cannot end before it).
    Fixed-time: exact; consecutive windows of the same class are merged; the last window ends at
    the end of the phase that crosses the horizon (a program whose link never changes class
    gives a single window to ``inf``).
    Actuated (``actuated=True``): each phase k lasts in [minDur, maxDur]; its start lies in
    [S_min, S_max] (sums of the preceding phases' bounds) and its end in [S_min + min, S_max +
    max]. A class (G/Y) is *guaranteed* over [latest start, earliest end) of each run of
    same-class phases; the rest is unknown: "Y" where no red phase can be on (green or amber:
    never a green to plan on, but not red), else "R" (unknown = red). The current phase ends in
    [max(next_switch, minDur - t_in), max(next_switch, maxDur - t_in)]; with
    ``time_in_phase_s=None`` the earliest end is ``next_switch`` and the latest maxDur.
    A branching ``next`` ends the known sequence (red beyond).
    """
    ph = [as_phase(p) for p in phases]
    if not ph:
        return ()
    if not 0 <= current_phase < len(ph):
        raise ValueError(f"current_phase {current_phase} not in 0..{len(ph) - 1}")
    if link_index < 0 or any(link_index >= len(p.state) for p in ph):
        raise ValueError(f"link_index {link_index} outside the program's state strings")
    cls = [signal_class(p.state[link_index]) for p in ph]
    nsw = max(0.0, float(next_switch_in_s))
    if len(set(cls)) == 1 and all(not p.next or len(p.next) == 1 for p in ph):
        return (SignalWindow(0.0, INF, cls[0]),)
    if not actuated:
        if sum(p.duration_s for p in ph) <= 0:
            raise ValueError("program with zero cycle time")
        out: list[SignalWindow] = [SignalWindow(0.0, nsw, cls[current_phase])]
        t, k = nsw, current_phase
        while t < horizon_s:
            nk = _successor(ph, k)
            if nk is None:
                break
            k = nk
            out.append(SignalWindow(t, t + ph[k].duration_s, cls[k]))
            t += ph[k].duration_s
        merged = merge_windows(out)
        return merged if merged else (SignalWindow(0.0, nsw, cls[current_phase]),)

    # actuated: run the interval arithmetic per phase, then per run of equal class
    p0 = ph[current_phase]
    if time_in_phase_s is None:
        e_min, e_max = nsw, max(nsw, p0.max_s)
    else:
        tin = max(0.0, float(time_in_phase_s))
        e_min = max(nsw, p0.min_s - tin)
        e_max = max(nsw, p0.max_s - tin, e_min)
    # list of (class, s_min, s_max, e_min, e_max) per phase
    seq = [(cls[current_phase], 0.0, 0.0, e_min, e_max)]
    k = current_phase
    guard = 0
    while seq[-1][3] < horizon_s and guard < 10000:
        guard += 1
        nk = _successor(ph, k)
        if nk is None:
            break
        k = nk
        s_min, s_max = seq[-1][3], seq[-1][4]
        seq.append((cls[k], s_min, s_max, s_min + ph[k].min_s, s_max + ph[k].max_s))
        if ph[k].max_s <= 0 and ph[k].min_s <= 0 and guard > 4 * len(ph):
            break
    certain: list[SignalWindow] = []
    i = 0
    while i < len(seq):
        j = i
        while j + 1 < len(seq) and seq[j + 1][0] == seq[i][0]:
            j += 1
        start, end = seq[i][2], seq[j][3]  # latest start of the run, earliest end of the run
        if end > start and seq[i][0] != "R":
            certain.append(SignalWindow(start, end, seq[i][0]))
        i = j + 1
    # Where no red phase can be on, the unknown state is green or amber, never red: "Y" (not a
    # green to plan a crossing on; a bus that can no longer stop there is in the dilemma zone
    # and proceeds: the amber rule). As "R", an actuated green whose next decision is now read
    # red from now, and a bus that could not stop got a red stop target inside its braking
    # distance: an infeasible plan (Berlin fleet, level-3 fallbacks, issue 20). Phase k can be on
    # only within [its earliest start, its latest end); past the known sequence anything can.
    red_possible = [(q[1], q[4]) for q in seq if q[0] == "R"] + [(seq[-1][3], INF)]
    out: list[SignalWindow] = []

    def fill(a: float, b: float) -> None:
        cuts = sorted({a, b, *(x for iv in red_possible for x in iv if a < x < b)})
        for u, v in zip(cuts[:-1], cuts[1:]):
            red = any(lo <= u and v <= hi for lo, hi in red_possible)
            out.append(SignalWindow(u, v, "R" if red else "Y"))

    t = 0.0
    for w in certain:
        if w.start_s > t:
            fill(t, w.start_s)
        out.append(w)
        t = w.end_s
    if t < horizon_s:
        fill(t, horizon_s)
    elif not out:
        out.append(SignalWindow(t, t, "R"))
    return merge_windows(out)


# --------------------------------------------------------------------------------------------
# Stop decisions (shared by controller and red-light monitor)
# --------------------------------------------------------------------------------------------

def stopping_distance_m(speed_mps: float, decel_mps2: float, reaction_s: float = 0.0) -> float:
    """Distance to stand still from ``speed_mps`` at constant ``decel_mps2`` after ``reaction_s``."""
    v = max(0.0, float(speed_mps))
    if decel_mps2 <= 0:
        return INF if v > 0 else 0.0
    return v * max(0.0, reaction_s) + v * v / (2.0 * decel_mps2)


def could_stop(distance_m: float, speed_mps: float, decel_mps2: float = COMFORT_DECEL_MPS2,
               reaction_s: float = 0.0) -> bool:
    """Whether the bus can stand still at or before the stop line ``distance_m`` ahead with at
    most ``decel_mps2`` (after ``reaction_s``, e.g. one control step).

    THE amber rule, used by both the controller and the red-light monitor: at the moment a light
    turns non-green (amber or red) the bus must stop iff ``could_stop(d, v, COMFORT_DECEL_MPS2)``;
    otherwise it is in the dilemma zone and proceeds. The monitor counts a violation only when
    the bus crosses on amber/red after a moment (during that non-green interval) at which
    ``could_stop`` was True.
    """
    return stopping_distance_m(speed_mps, decel_mps2, reaction_s) <= max(0.0, distance_m) + 1e-9


def must_stop_for(light: LightAhead, speed_mps: float,
                  max_decel_mps2: float = COMFORT_DECEL_MPS2, *,
                  v_max_mps: float | None = None, margin_s: float = 0.0,
                  reaction_s: float = 0.0) -> bool:
    """Whether the bus must plan to halt at ``light``'s stop line now.

    * Amber/red now: if ``could_stop(d, v, max_decel)`` it must stop (amber = red), unless at its
      current speed it arrives when the light is green again (with ``margin_s`` before the next
      red). If it cannot stop: amber -> proceed if at its speed it is over the line before red
      can come (``clears_before_red``: the dilemma zone, not a violation), else stop; red -> it
      must still stop (braking harder than ``max_decel``), a red light never permits crossing.
    * Green now: it may pass if, at ``max(speed, v_max)``, it reaches the line before the end of
      this green minus ``margin_s``; otherwise it must stop iff it still ``could_stop``. An
      actuated green whose next decision is now (green or amber from now: "Y") is treated so too.
    A bus stop (``kind == "bus_stop"``) always requires a stop while it is red.
    """
    d = max(0.0, light.distance_m)
    v = max(0.0, speed_mps)
    state = light.current_state
    if light.kind == "bus_stop":
        return state != "G"
    if state == "G":
        w = light.window_at(0.0)
        end = w.end_s if w is not None else 0.0
        # extend over merged green
        for g in light.green_windows():
            if g.start_s <= 0.0 < g.end_s:
                end = g.end_s
        vf = max(v, v_max_mps or 0.0)
        if d <= 1e-9:
            return False
        if vf > 0 and d / vf <= end - margin_s:
            return False
        if not light.exact and vf > 0 and d / vf <= light.green_latest_end_s - margin_s:
            # actuated: only [minDur, maxDur] is known and an approaching bus extends the green
            # (gap actuation); a stop is planned when the amber comes, not at a green it can clear
            return False
        return could_stop(d, v, max_decel_mps2, reaction_s)
    # amber or red now
    if v > 0 and d > 0:
        t_arr = d / v
        for g in light.green_windows():
            if g.start_s <= t_arr <= g.end_s - margin_s:
                return False
    vf = max(v, v_max_mps or 0.0)
    if (state == "Y" and not light.exact and math.isfinite(light.green_latest_end_s) and vf > 0
            and d / vf <= light.green_latest_end_s - margin_s):
        # actuated, green now by its program, but its next decision is now (so green or amber
        # from now): as for a green, the stop is planned when the amber comes
        return False
    if could_stop(d, v, max_decel_mps2, reaction_s):
        return True
    if state == "R":
        return True
    # amber, no stop by the amber rule: drive on only if that takes the front over the line
    # before red can come; otherwise it must stop (braking harder than the rule), as for red
    return not clears_before_red(light, v)


def red_in_s(light: LightAhead) -> float:
    """Seconds from now until red can come at ``light``: the end of the green-or-amber windows
    that are on now (0 when red now, inf when it never turns red)."""
    t = 0.0
    for w in light.windows:
        if w.start_s > t + 1e-9 or w.state not in ("G", "Y"):
            break
        t = w.end_s
    return t


def clears_before_red(light: LightAhead, speed_mps: float) -> bool:
    """Whether the bus, at ``speed_mps``, has its front over the stop line before red can come.

    The amber rule lets a bus that cannot stop drive on; one that would then reach the line
    only after the amber has ended must stop all the same: 29 m before the line at 10.9 m/s
    with 1.4 s of amber left it reaches the line in the red (Berlin, bus_200:1.0 at t = 383 s,
    which drove on and met the red 16 m before the line: a safe stop at 3.6 m/s²). With only the
    current phase known (``red_in_s`` = inf) every amber counts as cleared; the baseline keeps
    its amber decision instead (``mpc.targets.stop_target``)."""
    v = max(0.0, float(speed_mps))
    d = max(0.0, light.distance_m)
    return d <= 1e-9 or (v > 0.0 and d / v <= red_in_s(light))


# --------------------------------------------------------------------------------------------
# Bus stops as red lights
# --------------------------------------------------------------------------------------------

def bus_stop_as_red(stop_id: str, distance_m: float,
                    dwell_remaining_s: float | None = None) -> LightAhead:
    """A bus stop as a stop target (the paper: a bus stop is red for the dwell time).

    Approaching (``dwell_remaining_s=None``): red for ever — the bus must halt there; its dwell
    starts only when it stands. Standing (``dwell_remaining_s >= 0``): red for the remaining
    dwell, then green. ``distance_m`` is to the point where the bus front must stop.
    """
    if dwell_remaining_s is None:
        wins = (SignalWindow(0.0, INF, "R"),)
    elif dwell_remaining_s <= 0:
        wins = (SignalWindow(0.0, INF, "G"),)
    else:
        wins = (SignalWindow(0.0, float(dwell_remaining_s), "R"),
                SignalWindow(float(dwell_remaining_s), INF, "G"))
    return LightAhead(tls_id=stop_id, distance_m=float(distance_m), windows=wins, exact=True,
                      kind="bus_stop")


# --------------------------------------------------------------------------------------------
# Green wave (paper eq. 1)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class GreenWave:
    """The green-wave reference for this step.

    ``v_ref_mps``: the speed to track. ``feasible``: a constant speed in [v_min, v_max] passes
    the next light (``target``) in green (True as well when there is no light to plan for).
    ``target``: the next light, passed in green at ``v_ref`` (None if infeasible or no light).
    ``window``: the (margin-free) green window of ``target`` in which the bus arrives.
    ``arrival_s``: planned arrival time at ``target``. ``covered``: all lights (a prefix of the
    lights ahead) that ``v_ref`` passes in green. ``stop_at``: where to plan a halt — the next
    light when no green wave exists, else the bus stop ahead of the next light, else None.
    """

    v_ref_mps: float
    target: LightAhead | None
    stop_at: LightAhead | None
    feasible: bool
    window: SignalWindow | None = None
    arrival_s: float = float("nan")
    covered: tuple[LightAhead, ...] = ()


Interval = tuple[float, float]
#: How ``green_wave_speed`` picks its speed among those that pass in green: "slowest" is the
#: paper's v_ref,min (eq. 1: "travelling at lower velocities leads to better fuel-efficiency");
#: "fastest" the highest not above the set speed. The slowest speed aims at the end of a green
#: that is already on (4 m/s for a light 64 m ahead with 18 s of green left), so any tracking lag
#: misses it: on city_grid the HMPC bus stopped at 13 reds where SUMO's driver stopped at 10 and
#: took 418-472 s per trip against 263-321 s (docs/deviations.md).
GREEN_WAVE_CHOICES = ("fastest", "slowest")


def feasible_speeds(light: LightAhead, v_min_mps: float, v_max_mps: float,
                    margin_s: float = DEFAULT_MARGIN_S,
                    start_margin_s: float = DEFAULT_START_MARGIN_S) -> list[tuple[float, float, SignalWindow]]:
    """Eq. 1 per green window j: speeds v in [v_min, v_max] with arrival d/v in
    [g_j + start_margin, r_j - margin], r_j = end of green (amber counts as red).

    A green that is on now has g = 0 (no start margin) -> upper bound v_max. A window ending at
    ``inf`` has lower bound 0 -> v_min. Returns (lo, hi, window) sorted by lo.
    """
    d = max(0.0, light.distance_m)
    margin_s = max(margin_s, MIN_MARGIN_S)  # [g, r) is half-open: never plan to arrive at r
    out = []
    for w in light.green_windows():
        g = w.start_s + start_margin_s if w.start_s > 0 else 0.0
        r = w.end_s - margin_s
        if r < g or r < 0:
            continue
        if d <= 1e-9:
            if g <= 0.0:
                out.append((v_min_mps, v_max_mps, w))
            continue
        lo = d / r if r > 0 and r < INF else (0.0 if r == INF else INF)
        hi = d / g if g > 0 else INF
        lo, hi = max(lo, v_min_mps), min(hi, v_max_mps)
        # round inwards: the arrival d/v computed in floating point must land in [g, r]
        while 0.0 < hi < INF and d / hi < g:
            hi = math.nextafter(hi, 0.0)
        while 0.0 < lo < INF and d / lo > r:
            lo = math.nextafter(lo, INF)
        if lo <= hi:
            out.append((lo, hi, w))
    out.sort(key=lambda x: x[0])
    return out


def _intersect(a: list[Interval], b: list[Interval]) -> list[Interval]:
    out = []
    for lo1, hi1 in a:
        for lo2, hi2 in b:
            lo, hi = max(lo1, lo2), min(hi1, hi2)
            if lo <= hi:
                out.append((lo, hi))
    out.sort()
    return out


def green_wave_speed(lights: Sequence[LightAhead], v_min_mps: float, v_max_mps: float,
                     set_speed_mps: float, *, bus_stop: LightAhead | None = None,
                     margin_s: float = DEFAULT_MARGIN_S,
                     start_margin_s: float = DEFAULT_START_MARGIN_S,
                     lookahead_m: float = 1000.0, max_lights: int = 3, choice: str = "slowest") -> GreenWave:
    """The green-wave optimal speed (paper eq. 1) for the lights ahead.

    Lights considered: sorted by distance, within ``lookahead_m``, at most ``max_lights``, and only
    those before ``bus_stop`` (the bus halts there; the paper recomputes after the stop). The
    reference is a constant speed in [v_min, v_max] that passes the next light in green *and* as
    many of the following lights as possible (the longest prefix with a common speed):
    ``choice="slowest"`` the lowest such speed (the paper's v_ref,min), ``"fastest"`` the highest
    one not above the set speed (the lowest one above it when none is below: GLOSA's usual rule,
    see GREEN_WAVE_CHOICES);
    if none passes even the next light: ``v_ref = min(set_speed, v_max)``, ``stop_at`` = that
    light, ``feasible=False``. Windows of inexact (actuated) lights are guaranteed greens only
    (``windows_from_program``), and unknown time is red. Use ``v_min_mps >= DEFAULT_V_MIN_MPS``.
    """
    v_max = float(v_max_mps)
    v_min = min(max(0.0, float(v_min_mps)), v_max)
    cruise = max(0.0, min(float(set_speed_mps), v_max))
    ls = sorted((l for l in lights if l.kind == "tls"), key=lambda l: l.distance_m)
    if bus_stop is not None:
        ls = [l for l in ls if l.distance_m < bus_stop.distance_m]
    ls = [l for l in ls if l.distance_m <= lookahead_m][:max(1, max_lights)]
    if not ls:
        return GreenWave(cruise, None, bus_stop, True)
    first = feasible_speeds(ls[0], v_min, v_max, margin_s, start_margin_s)
    if not first:
        return GreenWave(cruise, None, ls[0], False)
    best: list[Interval] = [(lo, hi) for lo, hi, _ in first]
    n = 1
    for l in ls[1:]:
        nxt = _intersect(best, [(lo, hi) for lo, hi, _ in
                                feasible_speeds(l, v_min, v_max, margin_s, start_margin_s)])
        if not nxt:
            break
        best, n = nxt, n + 1
    if choice == "fastest":
        below = [min(hi, cruise) for lo, hi in best if lo <= cruise]
        v_ref = max(below) if below else best[0][0]
    else:
        v_ref = best[0][0]
    target = ls[0]
    d = max(0.0, target.distance_m)
    arrival = d / v_ref if v_ref > 0 else (0.0 if d <= 1e-9 else INF)
    window = next((w for lo, hi, w in first if lo - 1e-9 <= v_ref <= hi + 1e-9), None)
    return GreenWave(v_ref, target, bus_stop, True, window, arrival, tuple(ls[:n]))
