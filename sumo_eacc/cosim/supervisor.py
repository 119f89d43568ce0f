"""The controller-independent safety supervisor and the junction yield rule.

Safety against the leader and at red lights is the job of this supervisor, applied by the driver
to every command of a controlled bus before ``setSpeed`` (``Supervisor.clamp``):

1. physics: 0 <= v' and v' >= v - b_e·dt (b_e = the bus's emergencyDecel), v' <= ``MAX_SPEED_MPS``;
2. gap: after this step the bus can still stop within C = gap - ``GAP_MARGIN_M`` + v_l²/(2 b_l)
   behind a leader that brakes at its own emergency deceleration b_l, the bus braking at
   b = ``BRAKE_SHARE`` · b_e: v'·dt (Euler) and (v + v')·dt/2 (ballistic) both plus
   v'²/(2b) + b·dt²/8 must fit in C (``v_stop``);
3. red/amber: once a light ahead is non-green (SUMO's state of the step just ended; a fixed-time
   light whose program is green for the coming step counts as green,
   ``Sensed.next_tls_green_in_s`` = 0) and, at some moment of that non-green interval,
   ``spat.could_stop(d, v, COMFORT_DECEL_MPS2)`` held (the amber rule the red-light monitor
   uses), v' is capped so the bus can still stop ``LINE_MARGIN_M`` before the line with b, or,
   at a fixed-time light whose program turns green in ``next_tls_green_in_s``, so that it cannot
   be at the line before that (``v_before_green``: a green-wave arrival just after the switch is
   not braked); a bus caught in the dilemma zone is never forced to brake;
4. junction: where ``observe`` reports a point the bus must not pass (``Sensed.junction_stop_m``
   from ``cosim.junction``: a foe in a conflict area ahead, a blocked exit), v' is capped so the
   bus can still stop ``LINE_MARGIN_M`` before it with b.

Rules after the gap rule are ``Supervisor.rules``: callables ``rule(st, v_now, dt) -> (cap_mps,
reason)`` (``math.inf`` when the rule has nothing to say); the first rule that binds names the
clamp. A new safety rule (e.g. a junction) is one more entry there.

The caps hold for SUMO's ballistic update as well as Euler (``v_stop``). A clamp is counted by
the monitor as ``ev_emergency_brake`` (the start of each supervised episode) and its reason is
in the ``supervisor`` trace column.

Yield rule (``must_yield``): controlled buses run with speedMode ``CONTROLLED_SPEED_MODE`` (0,
``setSpeed`` obeyed exactly). Within ``YIELD_ZONE_M`` of a junction where the bus has no
priority (a link state in ``YIELD_LINK_STATES``) and while crossing it, they run with
``YIELD_SPEED_MODE`` (25: safe speed, right of way, red light) so SUMO's junction model makes
them yield: the MPC does not model crossing foes.
"""

from __future__ import annotations

import math

from .monitors import COMFORT_DECEL_MPS2, could_stop, signal_class

#: the gap the bus keeps to a leader that brakes to a standstill (m): it must stop behind it,
#: not bumper to bumper
GAP_MARGIN_M = 1.0
#: the caps at a red light stop the front this far before the line: it protects the line
#: itself (the MPC aims 0.3 m before it)
LINE_MARGIN_M = 0.1
#: the supervisor's caps assume the bus brakes at this share of its emergency deceleration b_e:
#: the physics rule already lets v' fall by b_e·dt, and the caps must be reachable with head-room
#: below the physical limit
BRAKE_SHARE = 0.9
#: no command above this (m/s, 216 km/h, far above any bus or lane in SUMO): a controller
#: returning an absurd finite speed cannot launch the bus
MAX_SPEED_MPS = 60.0
#: a leader whose emergency deceleration SUMO does not give brakes at SUMO's default emergencyDecel
#: of passenger cars (m/s²): the hardest braking the gap rule must survive
DEFAULT_LEADER_DECEL_MPS2 = 9.0
#: a leader's deceleration is taken at least this (m/s²): a vType with emergencyDecel 0 would
#: make the leader's stopping distance v_l²/(2 b_l) infinite and the gap rule void
MIN_LEADER_DECEL_MPS2 = 1.0
#: a stop line more than this further than the one seen the step before is a further line of the
#: same light (a new approach: the amber rule starts again)
NEW_LINE_JUMP_M = 1.0
#: at a fixed-time red the supervisor admits a bus that cannot stop if it cannot reach the line
#: before the program's green either, its speed growing by at most this per second until then
#: (``v_before_green``; the MPCs accelerate at up to 1 m/s²)
RED_ACCEL_BOUND_MPS2 = 1.5
#: a command within this of a cap is not clamped (m/s): rounding, not a clamp
CAP_TOL_MPS = 1e-6

#: speedMode of controlled buses (exact), and near/inside junctions where they must yield.
CONTROLLED_SPEED_MODE = 0
YIELD_SPEED_MODE = 25
YIELD_ZONE_M = 40.0
#: link states where the bus must give way: permissive green, minor, equal, stop, all-way stop
YIELD_LINK_STATES = frozenset("gm=sw")


def v_stop(C: float, b: float, dt: float, v_now: float = 0.0) -> float:
    """Largest v' such that the bus, after this step, can still stop within C braking at b.

    The step itself covers v'·dt (Euler update) or (v_now + v')·dt/2 (SUMO's ballistic update,
    the corridor's setting): both must fit, so a fast bus braking hard is not credited with
    ending the step at v'. Braking at b in whole steps covers v'²/(2b) plus at most b·dt²/8 in
    the last, partial step (ballistic: r·dt/2 for the final speed r < b·dt).
    """
    C = C - b * dt * dt / 8.0
    if C <= 0:
        return 0.0
    euler = b * (-dt + math.sqrt(dt * dt + 2.0 * C / b))
    rest = C - v_now * dt / 2.0
    if rest <= 0:
        return 0.0
    ballistic = b * (-dt / 2.0 + math.sqrt(dt * dt / 4.0 + 2.0 * rest / b))
    return min(euler, ballistic)


def v_before_green(C: float, v_now: float, dt: float, green_in_s: float,
                   accel_mps2: float = RED_ACCEL_BOUND_MPS2) -> float:
    """Largest v' such that the bus does not cover C before a light turns green in
    ``green_in_s`` (a whole number of steps, >= dt), even if its speed then grows by
    ``accel_mps2``·dt in every step until the switch.

    This step covers v'·dt (Euler) or (v_now + v')·dt/2 (ballistic); the τ = green_in − dt
    seconds after it at most v'τ + a τ²/2 + a τ dt/2 (Euler's whole steps; ballistic covers
    less). The bound is forward-invariant: v'' = v' + a·dt satisfies it again one step later,
    so a bus it admits never has to brake for the red; at the switch the rule lets go."""
    if not math.isfinite(green_in_s):
        return 0.0
    tau = max(green_in_s - dt, 0.0)
    later = 0.5 * accel_mps2 * tau * (tau + dt)
    euler = (C - later) / (dt + tau)
    ballistic = (C - later - v_now * dt / 2.0) / (dt / 2.0 + tau)
    return max(0.0, min(euler, ballistic))


class Supervisor:
    """Controller-independent safety clamp (see module doc). One per bus."""

    def __init__(self, decel_e: float, leader_decel):
        self.b_e = decel_e
        self.b = BRAKE_SHARE * decel_e
        self.leader_decel = leader_decel   # callable(leader_id) -> m/s²
        self._approach = None
        self._must_stop = False
        self._last_d = None
        #: the rules after the gap rule, in order (see module doc)
        self.rules: list = [self._light_cap, self._junction_cap]

    def clamp(self, st, v_cmd: float, dt: float) -> tuple[float, str]:
        reason = ""
        v = st.speed_mps
        lo = max(0.0, v - self.b_e * dt)
        if not math.isfinite(v_cmd):
            v_cmd = lo
            reason = "nan"
        v_new = min(max(v_cmd, lo), MAX_SPEED_MPS)
        cap = self._gap_cap(st, v, dt)
        if v_new > cap + CAP_TOL_MPS:
            v_new, reason = max(cap, lo), "gap"
        for rule in self.rules:
            cap, why = rule(st, v, dt)
            if v_new > cap + CAP_TOL_MPS:
                v_new, reason = max(cap, lo), reason or why
        return v_new, reason

    def _gap_cap(self, st, v: float, dt: float) -> float:
        if not st.leader_id:
            return math.inf
        b_l = self.leader_decel(st.leader_id)
        C = st.leader_gap_m - GAP_MARGIN_M + st.leader_speed_mps ** 2 / (2.0 * b_l)
        return v_stop(C, self.b, dt, v)

    def _light_cap(self, st, v: float, dt: float) -> tuple[float, str]:
        if not st.next_tls:
            return math.inf, ""
        key = st.next_tls   # not the link: a lane change may change it for the same line
        if self._last_d is not None and st.next_tls_distance_m > self._last_d + NEW_LINE_JUMP_M:
            self._approach, self._must_stop = None, False   # a further line of the same light
        self._last_d = st.next_tls_distance_m
        # green by its fixed-time program for the coming step although SUMO still reports the red
        # that governed the step just ended (``Sensed.next_tls_green_in_s`` = 0): a bus meeting
        # the green wave's arrival 0.5 s after the switch was clamped 4.3 m before the line as if
        # it had to stop (paper_corridor_spat TS1 at t = 70.0 s, an emergency brake per approach)
        green_in = getattr(st, "next_tls_green_in_s", math.nan)
        if signal_class(st.next_tls_state) == "G" or green_in <= 0.0:
            self._approach, self._must_stop = None, False
            return math.inf, ""
        if self._approach != key:
            self._approach, self._must_stop = key, False
        if could_stop(st.next_tls_distance_m, v, COMFORT_DECEL_MPS2):
            self._must_stop = True
        if not self._must_stop:
            return math.inf, ""
        room = st.next_tls_distance_m - LINE_MARGIN_M
        cap = v_stop(room, self.b, dt, v)
        if math.isfinite(green_in):   # fixed-time: it is enough to reach the line after the switch
            cap = max(cap, v_before_green(room, v, dt, green_in))
        return cap, "red"


    def _junction_cap(self, st, v: float, dt: float) -> tuple[float, str]:
        # cosim.junction (via observe): a foe in a conflict area ahead or a blocked junction exit;
        # the bus must be able to stop LINE_MARGIN_M before the point (NaN: nothing to respect)
        d = getattr(st, "junction_stop_m", math.nan)
        if not math.isfinite(d):
            return math.inf, ""
        return v_stop(d - LINE_MARGIN_M, self.b, dt, v), "junction"


def leader_decel_fn(sim):
    """``f(leader_id) -> m/s²``: the leader's emergency deceleration (cached per vehicle)."""
    cache: dict[str, float] = {}

    def f(vid: str) -> float:
        b = cache.get(vid)
        if b is None:
            try:
                b = float(sim.vehicle.getEmergencyDecel(vid))
            except Exception:  # noqa: BLE001
                b = DEFAULT_LEADER_DECEL_MPS2
            cache[vid] = b = max(b, MIN_LEADER_DECEL_MPS2)
        return b
    return f


def must_yield(sim, vid: str, yielding: bool, lane_length: dict) -> bool:
    """Whether the bus approaches (within YIELD_ZONE_M) or is inside a junction where it has no
    priority. Inside the junction it keeps the mode it entered with."""
    V = sim.vehicle
    lane = V.getLaneID(vid)
    if lane.startswith(":"):
        return yielding
    links = V.getNextLinks(vid)
    if not links:
        return False
    link = links[0]
    state = link[5] if isinstance(link, tuple) else link.state
    if state not in YIELD_LINK_STATES:  # 'G'/'M' priority, red/amber: the controller's own job
        return False
    if lane not in lane_length:
        lane_length[lane] = float(sim.lane.getLength(lane))
    return lane_length[lane] - float(V.getLanePosition(vid)) <= YIELD_ZONE_M
