"""SUMO -> ``Observation`` for one bus every control step (plus the raw ``Sensed`` values that
the recorder and the monitors need).

Conventions
-----------
* Distances are from the bus **front**. ``LeaderObs.gap_m`` is bumper to bumper: SUMO's
  ``getLeader`` gap (which excludes the follower's minGap) plus the bus's minGap.
* Leaders are seen within ``sensor_range_m`` (paper: 100 m).
* The route profile ahead (grade, speed limit) is sampled by distance along the bus's route from
  a per-route cache built once (z from ``simulation.convert3D`` — libsumo's ``lane.getShape`` is
  2-D — and ``lane.getMaxSpeed``; internal junction lanes included). Speed limits are step
  functions: each change is two samples 1 mm apart.
* The next bus stop comes from ``vehicle.getStops``; its distances come from
  ``getDrivingDistance``. SUMO registers a stop only when the *whole* bus stands inside
  [startPos, endPos] (measured in SUMO 1.28: front at startPos + 9.9 m fails for a 12 m bus), so
  ``BusStopAhead.distance_to_start_m`` is to ``min(startPos + bus length, endPos)``: "front
  inside [start, end]" in the Observation contract then means "SUMO serves the stop".
* ``dwell_remaining_s`` while SUMO holds the bus at a stop: StopData.duration (SUMO counts it
  down while the bus stands; measured), or ``until - now`` when later.
* Lights come from ``cosim.spat_reader.lights_ahead`` (full SPaT windows).
* Junctions (``cosim.junction``, issue 20): where the front must halt for a foe in a conflict
  area ahead or before a junction whose exit is blocked is ``Sensed.junction_stop_m`` (NaN: none;
  the reason and the vehicle beside it), and reaches the controller as a red light of kind
  ``junction`` at that distance among ``Observation.lights`` (``ObserverConfig.junction_guard``
  False: not read, as before issue 20). A leader SUMO reports on an internal lane of the junction
  ahead crossing in front of the bus (``Sensed.leader_is_link``; not one merging into its exit
  lane, which it follows) is such a stop of its own (reason ``link``): SUMO's gap to it is to the
  conflict point (clipped at 0 + minGap), the point the bus must not pass before that vehicle has
  gone. While a junction stop is active before the leader's back, or the leader is such a link
  leader, it is not the Observation's leader: the bus halts before reaching it anyway, and a gap
  below the safe gap it did not cause made the MPC infeasible (level-3 fallbacks while waiting).
  A light whose line lies less than the bus's length + minGap behind the exit of the junction
  it approaches is given with its line at that junction's entry (``_lines_before_junctions``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from ..mpc.observation import BusStopAhead, LeaderObs, Observation
from .junction import JunctionGuard, JunctionStop, is_link_leader

from .spat_reader import SpatReader

INVALID = -1e29  # SUMO's INVALID_DOUBLE_VALUE is -2^30; anything this negative is invalid
STOP_REACHED = 1  # StopData.stopFlags / getStopState bit
#: where the front may halt at a stop shorter than the bus: its last metres (see observe)
SHORT_STOP_WINDOW_M = 0.1


@dataclass
class Sensed:
    """Raw per-step values of one vehicle, read once, shared by observe/record/monitors."""

    vehicle_id: str
    time_s: float
    edge: str
    lane: str
    lane_pos_m: float
    route_index: int
    route_pos_m: float           # position along the cached route profile
    distance_m: float            # odometer since departure
    speed_mps: float
    accel_mps2: float
    grade_rad: float
    speed_limit_mps: float       # lane max speed here
    stop_state: int
    leader_id: str = ""
    leader_gap_m: float = float("nan")   # bumper to bumper
    leader_speed_mps: float = float("nan")
    next_tls: str = ""
    next_tls_link: int = -1
    next_tls_state: str = ""
    next_tls_distance_m: float = float("nan")
    #: when the next light's link is green by its program (s from now; 0: already for the coming
    #: step; inf: not within the windows), for a fixed-time program; NaN otherwise. SUMO reports the
    #: state that governed the step just ended, so a light whose red ends now still reads 'r'
    #: (``Observer.observe``; the supervisor's red rule)
    next_tls_green_in_s: float = float("nan")
    stop_id: str = ""                    # the next (or current) planned stop
    stop_lane: str = ""
    stop_start_m: float = float("nan")   # lane positions of the stop
    stop_end_m: float = float("nan")
    stop_reached: bool = False
    stop_dist_to_end_m: float = float("nan")
    stop_duration_s: float = 0.0
    dwell_remaining_s: float = 0.0
    min_gap_m: float = 2.5
    length_m: float = 12.0
    fuel_hbefa_g_s: float = float("nan")  # SUMO's getFuelConsumption (HBEFA4), g/s
    junction_stop_m: float = float("nan")  # front -> where it must halt for a junction (cosim.junction)
    junction_reason: str = ""              # "foe" | "exit" | "link" | ""
    junction_vehicle: str = ""             # the foe in the conflict area / the exit's blocker
    junction_id: str = ""
    leader_is_link: bool = False           # the leader crosses/merges in the junction ahead (junction.is_link_leader)


def green_in_s(light) -> float:
    """When ``light`` (a ``spat.LightAhead``) is green by its windows: s from now, 0 when green
    for the coming step, inf when no green window is known."""
    for w in light.windows:
        if w.state == "G" and w.end_s > 0.0:
            return max(0.0, w.start_s)
    return math.inf


@dataclass
class RouteProfile:
    """Static along-route samples for one route: cumulative start of each route edge."""

    edges: tuple[str, ...]
    edge_start_m: np.ndarray      # route position of each edge's start
    edge_length_m: np.ndarray
    s_m: np.ndarray               # sample positions (increasing)
    grade_rad: np.ndarray         # grade of the segment starting at each sample (a point vehicle)
    limit_mps: np.ndarray
    z_m: np.ndarray | None = None  # elevation at each sample (lane shape, convert3D)

    def chord_grade_rad(self, s_front_m, length_m: float) -> np.ndarray:
        """The grade SUMO reports for a vehicle of ``length_m`` whose front is at ``s_front_m``
        (``vehicle.getSlope``: the slope of the chord from the back position to the front
        position, MSVehicle::getSlope), from the elevation samples; the back does not go behind
        the route start. The controller plans with it and the fuel accounting counts with
        getSlope, so an engine-off glide predicted by the MPC is what the trace shows."""
        s = np.asarray(s_front_m, float)
        if self.z_m is None or length_m <= 0.0:
            return np.interp(s, self.s_m, self.grade_rad)
        back = np.maximum(s - length_m, self.s_m[0])
        run = s - back
        dz = np.interp(s, self.s_m, self.z_m) - np.interp(back, self.s_m, self.z_m)
        chord = np.arctan2(dz, np.where(run > 1e-6, run, 1.0))
        point = np.interp(s, self.s_m, self.grade_rad)
        return np.where(run > 1e-6, chord, point)


class NetworkCache:
    """Static network data shared by all observers of one simulation (per edge/route)."""

    def __init__(self, sim, sample_m: float = 5.0):
        self.sim = sim
        self.sample_m = sample_m
        self._routes: dict[tuple[str, ...], RouteProfile] = {}
        self._edge: dict[str, tuple] = {}
        self._lane_speed: dict[str, float] = {}

    def lane_speed(self, lane: str) -> float:
        v = self._lane_speed.get(lane)
        if v is None:
            v = self._lane_speed[lane] = float(self.sim.lane.getMaxSpeed(lane))
        return v

    def _lane_for(self, edge: str) -> str:
        n = self.sim.edge.getLaneNumber(edge)
        for i in range(n):
            lane = f"{edge}_{i}"
            allowed = self.sim.lane.getAllowed(lane)
            if not allowed or "bus" in allowed:
                return lane
        return f"{edge}_0"

    def _edge_samples(self, edge: str):
        """(length, s[], z[], limit) of one regular edge, cached."""
        got = self._edge.get(edge)
        if got is None:
            lane = self._lane_for(edge)
            length = float(self.sim.lane.getLength(lane))
            n = max(2, int(math.ceil(length / self.sample_m)) + 1)
            s = np.linspace(0.0, length, n)
            z = np.array([self.sim.simulation.convert3D(edge, float(min(x, length)), 0)[2] for x in s])
            got = self._edge[edge] = (lane, length, s, z, self.lane_speed(lane))
        return got

    def _connection(self, lane: str, next_edge: str) -> tuple[float, float]:
        """(length, speed limit) of the internal connection lane -> next_edge."""
        edge = lane.rsplit("_", 1)[0]
        lanes = [lane] + [f"{edge}_{i}" for i in range(self.sim.edge.getLaneNumber(edge))]
        for ln in lanes:
            for link in self.sim.lane.getLinks(ln):
                to_lane, via, length = link[0], link[4], link[7]
                if to_lane.rsplit("_", 1)[0] == next_edge:
                    speed = self.lane_speed(via) if via else self.lane_speed(to_lane)
                    return float(length if via else 0.0), speed
        return 0.0, self.lane_speed(lane)

    def route(self, edges: tuple[str, ...]) -> RouteProfile:
        prof = self._routes.get(edges)
        if prof is not None:
            return prof
        starts, lengths = [], []
        ss, gs, ls, zs = [], [], [], []
        pos = 0.0
        for i, edge in enumerate(edges):
            lane, length, s, z, limit = self._edge_samples(edge)
            starts.append(pos)
            lengths.append(length)
            ds = np.diff(s)
            grade = np.arcsin(np.clip(np.diff(z) / np.where(ds > 0, ds, 1.0), -0.5, 0.5))
            grade = np.append(grade, grade[-1] if len(grade) else 0.0)
            # limit changes are steps: duplicate the edge start 1 mm later
            ss.extend((pos + s).tolist())
            gs.extend(grade.tolist())
            ls.extend([limit] * len(s))
            zs.extend(z.tolist())
            pos += length
            if i + 1 < len(edges):
                clen, climit = self._connection(lane, edges[i + 1])
                if clen > 0:  # the internal lane: elevation straight from edge end to next start
                    z_next = float(self._edge_samples(edges[i + 1])[3][0])
                    ss.extend([pos + 1e-3, pos + clen])
                    rise = math.asin(max(-0.5, min(0.5, (z_next - float(z[-1])) / clen)))
                    gs.extend([rise, rise])
                    ls.extend([climit, climit])
                    zs.extend([float(z[-1]), z_next])
                    pos += clen
        s_arr = np.asarray(ss)
        # make strictly increasing (edge ends and next starts coincide): shift duplicates by 1 mm
        for k in range(1, len(s_arr)):
            if s_arr[k] <= s_arr[k - 1]:
                s_arr[k] = s_arr[k - 1] + 1e-3
        prof = RouteProfile(tuple(edges), np.asarray(starts), np.asarray(lengths), s_arr,
                            np.asarray(gs), np.asarray(ls), np.asarray(zs, float))
        self._routes[edges] = prof
        return prof


@dataclass
class ObserverConfig:
    sensor_range_m: float = 100.0
    profile_length_m: float = 500.0
    lights_range_m: float = 1000.0
    future_steps: int = 0            # > 0: fill LeaderObs.future_speed_mps for the replayed lead
    dt_s: float = 0.2
    junction_guard: bool = True      # read junction foes / blocked exits (cosim.junction)


class Observer:
    """Builds the Observation of one bus. Create one per bus; share the ``NetworkCache``."""

    def __init__(self, sim, veh_id: str, cache: NetworkCache, config: ObserverConfig | None = None,
                 spat=None, lead_future=None):
        self.sim = sim
        self.veh = veh_id
        self.cache = cache
        self.cfg = config or ObserverConfig()
        self.spat = spat if spat is not None else SpatReader(sim)  # no silent current-phase-only mode
        self.lead_future = lead_future   # callable(leader_id, now_s, n, dt) -> array | None
        self.min_gap = float(sim.vehicle.getMinGap(veh_id))
        self.length = float(sim.vehicle.getLength(veh_id))
        self.max_speed = float(sim.vehicle.getMaxSpeed(veh_id))
        self._route_key: tuple[str, ...] | None = None
        self._profile: RouteProfile | None = None
        self._odo0 = float(sim.vehicle.getDistance(veh_id))
        self.junction = (JunctionGuard(sim, veh_id, self.length, self.min_gap, self.cfg.dt_s)
                         if self.cfg.junction_guard else None)

    # -- route -----------------------------------------------------------------------------
    def _route(self) -> RouteProfile:
        edges = tuple(self.sim.vehicle.getRoute(self.veh))
        if edges != self._route_key:
            self._route_key = edges
            self._profile = self.cache.route(edges)
        return self._profile

    def route_position(self, prof: RouteProfile, idx: int, edge: str, lane_pos: float) -> float:
        if idx < 0 or idx >= len(prof.edges):
            return float("nan")
        if edge.startswith(":"):  # internal lane after route edge idx
            return float(prof.edge_start_m[idx] + prof.edge_length_m[idx] + lane_pos)
        return float(prof.edge_start_m[idx] + lane_pos)

    # -- main ------------------------------------------------------------------------------
    def sense(self, now_s: float) -> Sensed:
        sim, v = self.sim, self.veh
        V = sim.vehicle
        edge = V.getRoadID(v)
        lane = V.getLaneID(v)
        lane_pos = float(V.getLanePosition(v))
        idx = int(V.getRouteIndex(v))
        prof = self._route()
        route_pos = self.route_position(prof, idx, edge, lane_pos)
        speed = float(V.getSpeed(v))
        st = Sensed(
            vehicle_id=v, time_s=now_s, edge=edge, lane=lane, lane_pos_m=lane_pos, route_index=idx,
            route_pos_m=route_pos, distance_m=float(V.getDistance(v)) - self._odo0,
            speed_mps=speed, accel_mps2=float(V.getAcceleration(v)),
            grade_rad=math.radians(float(V.getSlope(v))),
            speed_limit_mps=self.cache.lane_speed(lane) if lane else float("nan"),
            stop_state=int(V.getStopState(v)), min_gap_m=self.min_gap, length_m=self.length,
            fuel_hbefa_g_s=float(V.getFuelConsumption(v)) / 1000.0,
        )
        lead = V.getLeader(v, self.cfg.sensor_range_m)
        if lead and lead[0] and lead[1] >= -1e9:
            gap = float(lead[1]) + self.min_gap
            if gap <= self.cfg.sensor_range_m:
                st.leader_id = lead[0]
                st.leader_gap_m = gap
                st.leader_speed_mps = float(V.getSpeed(lead[0]))
        tls = V.getNextTLS(v)
        if tls:
            t0 = tls[0]
            st.next_tls, st.next_tls_link, st.next_tls_distance_m, st.next_tls_state = \
                t0[0], int(t0[1]), float(t0[2]), t0[3]
        stops = V.getStops(v, 1)
        if stops:
            s = stops[0]
            st.stop_id = s.stoppingPlaceID or f"{s.lane}@{s.endPos:.0f}"
            st.stop_lane = s.lane
            st.stop_start_m = float(s.startPos)
            st.stop_end_m = float(s.endPos)
            st.stop_duration_s = float(s.duration)
            # StopData.stopFlags never carries the 'reached' bit in SUMO 1.28; getStopState does.
            # While stopped, StopData.duration counts down: it is the remaining dwell.
            st.stop_reached = bool(st.stop_state & STOP_REACHED) and s.arrival > INVALID
            if st.stop_reached:
                remaining = float(s.duration)
                if s.until > INVALID:
                    remaining = max(remaining, float(s.until) - now_s)
                st.dwell_remaining_s = max(0.0, remaining)
                st.stop_dist_to_end_m = st.stop_end_m - lane_pos
            else:
                d_end = V.getDrivingDistance(v, s.lane.rsplit("_", 1)[0], float(s.endPos))
                st.stop_dist_to_end_m = float(d_end) if d_end > INVALID else float("nan")
        if self.junction is not None:
            js = self.junction.stop(lane, lane_pos, speed, st.next_tls_distance_m, st.next_tls_state, st.next_tls)
            if js is not None:
                st.junction_stop_m, st.junction_reason = js.distance_m, js.reason
                st.junction_vehicle, st.junction_id = js.vehicle_id, js.junction_id
            if st.leader_id:
                self._link_leader_stop(st, V.getLaneID(st.leader_id), lane)
        return st

    def _link_leader_stop(self, st: Sensed, leader_lane: str, lane: str) -> None:
        """A leader crossing in front of the bus in the junction ahead (``junction.is_link_leader``
        on a lane that does not lead into the bus's exit lane) is a junction stop (reason ``link``)
        at SUMO's gap to it, less the minGap the observer added: the conflict point the bus must not
        pass before that vehicle has gone (SUMO clips it at 0). Kept when a junction stop is nearer
        already. One merging into the bus's exit lane is followed: it stays the leader (its gap is
        a following gap behind its back, not a point to stop at -- a car merging ahead of a bus
        braking for the red line behind the merge was at 3.2 m, a stop there infeasible; the MPC's
        relaxed safe gap, ``MPCController._gap_relief``, copes with it being close)."""
        ahead = self.junction.ahead
        st.leader_is_link = (is_link_leader(leader_lane, lane, ahead)
                             and not any(c[0] == ahead.exit_lane for c in self.sim.lane.getLinks(leader_lane)))
        d = max(0.0, st.leader_gap_m - self.min_gap)
        if st.leader_is_link and not d >= st.junction_stop_m:    # NaN: no stop yet
            st.junction_stop_m, st.junction_reason = d, "link"
            st.junction_vehicle, st.junction_id = st.leader_id, ahead.junction_id

    def observe(self, now_s: float, st: Sensed | None = None) -> tuple[Observation, Sensed]:
        st = st or self.sense(now_s)
        prof = self._profile
        leader = None
        # a junction stop before the leader's back (or a leader crossing/merging in front of the bus
        # waiting at a junction) is the junction stop's business (cosim.junction): the bus halts
        # before that vehicle is reached, so it is no leader to keep the safe gap to in this plan
        # (the supervisor still clamps on it)
        if st.leader_id and not (math.isfinite(st.junction_stop_m)
                                 and (st.leader_is_link or st.junction_stop_m <= st.leader_gap_m)):
            future = None
            if self.cfg.future_steps and self.lead_future is not None:
                future = self.lead_future(st.leader_id, now_s, self.cfg.future_steps, self.cfg.dt_s)
            leader = LeaderObs(
                vehicle_id=st.leader_id, gap_m=st.leader_gap_m, speed_mps=st.leader_speed_mps,
                accel_mps2=float(self.sim.vehicle.getAcceleration(st.leader_id)),
                future_speed_mps=future,
            )
        # route profile ahead
        d, g, lim = self._profile_ahead(prof, st)
        bus_stop = None
        if st.stop_id and math.isfinite(st.stop_dist_to_end_m):
            length = st.stop_end_m - st.stop_start_m
            to_end = st.stop_dist_to_end_m
            # the whole bus inside where it fits; a stop shorter than the bus (a 10 m stop, a 12 m
            # bus: the window was of length 0) is registered by SUMO 1.28 only with the front close
            # to its end (measured: halts 0.2-0.5 m before the end register, 1.5 m before never,
            # end - 1.0 m not reliably): plan the front into its last SHORT_STOP_WINDOW_M
            to_start = to_end - (length - self.length if length >= self.length else min(length, SHORT_STOP_WINDOW_M))
            bus_stop = BusStopAhead(st.stop_id, float(to_start), float(to_end), st.stop_duration_s)
        lights = self.spat.lights_ahead(self.veh, now_s, self.cfg.lights_range_m)
        lights = self._lines_before_junctions(tuple(lights))
        st.next_tls_green_in_s = next(
            (green_in_s(light) for light in lights if light.kind == "tls" and light.exact
             and light.tls_id == st.next_tls and light.link_index == st.next_tls_link), math.nan)
        if math.isfinite(st.junction_stop_m):
            # first among equals: at a light's own line the junction's stop is the one to keep
            js = JunctionStop(st.junction_stop_m, st.junction_reason, st.junction_vehicle, st.junction_id)
            lights = tuple(sorted((js.as_light(),) + tuple(lights), key=lambda light: light.distance_m))
        obs = Observation(
            time_s=now_s, speed_mps=st.speed_mps, accel_mps2=st.accel_mps2,
            profile_distance_m=d, profile_grade_rad=g, profile_speed_limit_mps=lim,
            leader=leader, lights=lights, bus_stop=bus_stop,
            dwell_remaining_s=st.dwell_remaining_s, vehicle_id=self.veh, distance_m=st.distance_m,
        )
        return obs, st

    def _lines_before_junctions(self, lights: tuple) -> tuple:
        """A light whose stop line lies closer behind the exit of the junction the bus approaches
        than the bus needs (its length + minGap) is planned with its line at that junction's
        entry: stopping at the real line would leave the bus inside the junction (Berlin
        1769589022 -> GS_1769589042: a 6.25 m junction, then 0.2 m of lane to the line; the HMPC
        stopped for the red there with its front 6.15 m into the junction). Only while the bus
        is still before the junction: once in it, the real line is the one to stop at."""
        ahead = self.junction.ahead if self.junction is not None else None
        if ahead is None or not lights:
            return lights
        exit_m = ahead.entry_m + ahead.length_m
        need = self.length + self.min_gap
        return tuple(dataclasses.replace(light, distance_m=max(0.0, ahead.entry_m))
                     if light.kind == "tls" and 0.0 <= light.distance_m - exit_m < need else light
                     for light in lights)

    def _profile_ahead(self, prof: RouteProfile, st: Sensed):
        s0 = st.route_pos_m
        if prof is None or not math.isfinite(s0):
            lim = min(st.speed_limit_mps, self.max_speed)
            return np.array([0.0, 1.0]), np.full(2, st.grade_rad), np.full(2, lim)
        i0 = int(np.searchsorted(prof.s_m, s0, side="right"))
        i1 = int(np.searchsorted(prof.s_m, s0 + self.cfg.profile_length_m, side="right"))
        s = prof.s_m[i0:i1] - s0
        lim = prof.limit_mps[i0:i1]
        j = max(0, i0 - 1)
        here_lim = st.speed_limit_mps if math.isfinite(st.speed_limit_mps) else prof.limit_mps[j]
        d = np.concatenate(([0.0], s))
        lim = np.minimum(np.concatenate(([here_lim], lim)), self.max_speed)
        # grade as SUMO reports it for this bus (front-back chord): exact between the points
        # where the front or the back passes an elevation sample
        back = prof.s_m[(prof.s_m + self.length > s0) & (prof.s_m + self.length < s0 + self.cfg.profile_length_m)]
        if len(d) >= 2:
            knots = np.union1d(d, back + self.length - s0)
            lim = np.interp(knots, d, lim)  # the same piecewise-linear limit, more knots
            d = knots
        g = prof.chord_grade_rad(s0 + d, self.length)
        if len(d) < 2:  # at the very end of the route
            d = np.array([0.0, 1.0])
            g = np.repeat(g[:1], 2)
            lim = np.repeat(lim[:1], 2)
        return d, g, lim


def make_spat(sim):
    """The SPaT reader of this simulation (share one among the observers of a run)."""
    return SpatReader(sim)
