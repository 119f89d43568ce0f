"""Junction safety and liveness of a controlled bus (issue 20): where the bus front must halt
because of the junctions ahead, and how long a bus stood inside one.

Why this exists
---------------
A controlled bus runs with speedMode 0 (``setSpeed`` obeyed exactly) wherever it has priority, so
SUMO's junction model does not brake it for anything; ``vehicle.getLeader`` sees only vehicles on
the bus's own lane sequence. Two things a SUMO driver respects were therefore invisible:

1. **a foe in the conflict area**: a vehicle on a *crossing* internal lane (stuck in the junction,
   or committed to cross) -- measured on a netconvert priority junction: a bus at 10 m/s with a
   car standing across its internal lane had ``getLeader`` = None and drove into it (SUMO's own
   driver, speedMode 31, halts 2.5 m before the conflict area);
2. **a blocked exit**: the lane after the junction is full, so a bus that enters stands inside the
   junction (SUMO's drivers do not enter a junction they cannot leave).

What is read (libsumo, per bus and step)
----------------------------------------
* ``vehicle.getJunctionFoes(bus, dist)`` (SUMO >= 1.17): per foe of every internal lane ahead
  within ``dist`` the distances of the bus front (``egoDist``, ``egoExitDist``) and of the foe's
  front (``foeDist``, ``foeExitDist``) to entering / leaving the conflict area along their lanes,
  and who must yield. A foe *blocks* the conflict area (``foe_blocks``) while its back has not left
  it and either its front is in it (``foeDist < 0``) or it moves on an internal lane towards it
  and either the bus must yield to it or it cannot stop before it any more (it should yield but
  is committed). A foe standing before the conflict area (waiting, e.g. at a left turn's
  internal stop) or still approaching on a normal lane does not: yielding to approaching foes at
  links without priority stays SUMO's job (the driver's yield speed mode).
* ``vehicle.getNextLinks(bus)``: the junctions ahead (entry = end of the lane before it, via
  lane, exit lane). The exit of the next junction is *blocked* (``exit_blocked``) when the space
  behind the most upstream vehicle that will stand on the exit lane (and the lanes after it,
  while the bus would not fit on one) is shorter than the bus plus its minGap (``queue_tail``: a
  slow vehicle (< ``BLOCKER_MPS``), one driving to a stop of its own there, and the moving
  vehicles that will queue up behind either); the vehicles already on the bus's via lane ahead
  of it take their share of that space too. A stop line of the bus's next light that
  is not green (``vehicle.getNextTLS``) closer behind the exit than that counts as a standing
  vehicle there (Berlin 1769589022: a bus waited at a red 6 m behind the junction, front inside).

* the other links of the bus's approach lane (``JunctionGuard.sibling_stop``): a vehicle on one
  of them whose back is still where its path overlaps the bus's path (``sibling_overlap``, from
  the lane shapes) -- a left turn waiting inside the junction on the bus's own approach lane --
  blocks like a leader: the bus halts ``FOE_GAP_M`` behind its back. ``getJunctionFoes`` puts that
  conflict where the two paths part, not where the car's body already is.

What it answers (``JunctionGuard.stop``)
----------------------------------------
A ``JunctionStop``: the distance from the bus front to the point it must not pass, the reason
(``foe`` / ``exit``) and the vehicle. For a foe: ``FOE_GAP_M`` before the conflict area, or the
junction entry when the bus has not entered yet and can still stop there comfortably (it then
waits outside, not inside, the junction). For a blocked exit: the junction entry, only when the bus
could stop there comfortably when the block was first seen (``spat.could_stop`` at
``COMFORT_DECEL_MPS2``, latched like the amber rule); a bus already committed drives on behind its
leader. The stop enters the controller as an observation it already understands: a red light of
kind ``junction`` at that distance (``JunctionStop.as_light``; never part of the green wave); the
safety supervisor caps the speed so the bus can still halt there.

A leader SUMO reports on an internal lane of that junction other than the bus's own via lane
(``is_link_leader``: crossing or merging in front of it, its gap clipped to 0 at the conflict
point) is, while a junction stop is active, the junction stop's business: ``observe`` then does
not give it to the controller as a leader to follow (the supervisor still clamps on it).

``junction_standing_s``: the time a bus stood (speed < 0.1 m/s) with its front on an internal
lane (edge id ``:...``), from the trace.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..spat import COMFORT_DECEL_MPS2, INF, LightAhead, SignalWindow, could_stop

#: the bus front halts this far before a conflict area a foe blocks (SUMO's default minGap 2.5 m)
FOE_GAP_M = 2.5
#: a vehicle slower than this does not free the space behind it soon: it blocks an exit
BLOCKER_MPS = 1.0
#: standing: the liveness / monitors' halting speed
HALT_MPS = 0.1
#: junction foes are looked for this far ahead at least (and as far as stopping needs, + margin)
FOE_LOOKAHEAD_M = 50.0
FOE_LOOKAHEAD_MAX_M = 120.0
#: vehicles on a sibling link of the bus's lane overlap its path while nearer than half the two
#: widths (a car: 1.8 m) plus this margin
FOE_WIDTH_M = 1.8
SIBLING_MARGIN_M = 0.2
#: a committed foe is assumed to brake at most at its vType decel; unknown: a car's 4.5 m/s²
DEFAULT_FOE_DECEL_MPS2 = 4.5


def is_internal(lane_or_edge: str) -> bool:
    return bool(lane_or_edge) and lane_or_edge.startswith(":")


def junction_of(internal_lane: str) -> str:
    """The junction id of an internal lane ``:<junction>_<link>_<lane>`` ('' for a normal lane)."""
    if not is_internal(internal_lane):
        return ""
    parts = internal_lane[1:].rsplit("_", 2)
    return parts[0] if len(parts) == 3 else internal_lane[1:]


@dataclass(frozen=True)
class JunctionFoe:
    """One row of ``vehicle.getJunctionFoes`` plus the foe's own state."""

    foe_id: str
    ego_dist_m: float        # bus front -> entering the conflict area (along the bus's lanes)
    foe_dist_m: float        # foe front -> entering the conflict area (along its lanes)
    ego_exit_m: float        # bus front -> leaving the conflict area
    foe_exit_m: float        # foe front -> leaving the conflict area
    ego_lane: str
    foe_lane: str
    ego_yields: bool         # the junction logic makes the bus respond to (yield to) the foe
    foe_yields: bool
    foe_speed_mps: float = 0.0
    foe_length_m: float = 5.0
    foe_decel_mps2: float = DEFAULT_FOE_DECEL_MPS2
    foe_on_internal: bool = False


def foe_blocks(f: JunctionFoe, dt_s: float) -> bool:
    """Whether the foe holds (or is committed to enter) the conflict area ahead of the bus."""
    if not f.ego_dist_m > 0.0:
        return False          # the bus front is already in (or past) the conflict area
    if f.foe_exit_m + f.foe_length_m <= 0.0:
        return False          # the foe's back has left the conflict area
    if f.foe_dist_m < 0.0:
        return True           # the foe's front is in it
    v = max(0.0, f.foe_speed_mps)
    if not f.foe_on_internal or v < HALT_MPS:
        return False          # approaching or waiting: it can (and, without priority, will) stop
    if f.ego_yields or not f.foe_yields:
        return True           # moving inside the junction towards it, and the bus has no priority
    b = max(f.foe_decel_mps2, 0.5)
    return f.foe_dist_m < v * v / (2.0 * b) + v * dt_s   # it should yield, but it cannot stop


@dataclass(frozen=True)
class JunctionStop:
    """Where the bus front must halt because of a junction ahead."""

    distance_m: float        # bus front -> the point it must not pass (>= 0)
    reason: str              # "foe" | "exit"
    vehicle_id: str          # the foe in the conflict area / the vehicle blocking the exit
    junction_id: str = ""

    def as_light(self) -> LightAhead:
        """The stop as the controller sees it: a red light of kind ``junction``, red for ever."""
        return LightAhead(tls_id=f"junction:{self.junction_id}:{self.reason}:{self.vehicle_id}",
                          distance_m=float(self.distance_m), windows=(SignalWindow(0.0, INF, "R"),),
                          exact=True, kind="junction")


@dataclass(frozen=True)
class JunctionAhead:
    """The next junction on the bus's lanes (from ``vehicle.getNextLinks``)."""

    junction_id: str
    entry_m: float           # bus front -> the end of the lane before the junction
    via_lane: str            # first internal lane of the bus's link ('' : no internal lane)
    exit_lane: str           # the lane after the junction
    length_m: float          # internal length of the link


def foe_stop(foes, dt_s: float, speed_mps: float, entry: JunctionAhead | None,
             outside: str | None = None) -> JunctionStop | None:
    """The nearest halt point before a blocking foe (see module doc), or None. ``outside``: the
    junction the bus already chose to wait in front of (kept while it brakes there, even once it
    could no longer stop there comfortably from its current speed)."""
    best: JunctionStop | None = None
    for f in foes:
        if not foe_blocks(f, dt_s):
            continue
        d = max(0.0, f.ego_dist_m - FOE_GAP_M)
        jid = junction_of(f.ego_lane)
        if entry is not None and entry.junction_id == jid and 0.0 <= entry.entry_m <= d + 1e-9 \
                and (outside == jid or could_stop(entry.entry_m, speed_mps, COMFORT_DECEL_MPS2)):
            d = entry.entry_m     # wait outside the junction, not inside it
        if best is None or d < best.distance_m:
            best = JunctionStop(d, "foe", f.foe_id, jid)
    return best


def _seg_dist(p: np.ndarray, poly: np.ndarray) -> float:
    """Distance from point p to the polyline ``poly`` (n x 2)."""
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * ab - p).T)))


def sibling_overlap(own: np.ndarray, sibling: np.ndarray, half_widths_m: float, step_m: float = 0.25) -> float:
    """Arc length along the ``sibling`` path (points n x 2) up to its first point farther than
    ``half_widths_m`` from the ``own`` path; the whole sibling length if it never gets that far."""
    if len(own) < 2 or len(sibling) < 2:
        return 0.0
    s = 0.0
    for a, b in zip(sibling[:-1], sibling[1:]):
        seg = float(np.hypot(*(b - a)))
        n = max(1, int(math.ceil(seg / step_m)))
        for k in range(n):
            p = a + (b - a) * (k / n)
            if _seg_dist(p, own) > half_widths_m:
                return s + seg * k / n
        s += seg
    return s


def exit_blocked(free_m: float, blocker_speed_mps: float, need_m: float) -> bool:
    """The bus (needing ``need_m`` behind the last vehicle) would not fit after the junction."""
    return free_m < need_m and blocker_speed_mps < BLOCKER_MPS


@dataclass(frozen=True)
class ExitVehicle:
    """A vehicle on the lanes after a junction's exit, along them from the exit."""

    vehicle_id: str
    front_m: float
    length_m: float
    speed_mps: float
    stop_front_m: float = INF   # its next stop ends here on these lanes (INF: none; read if moving)


def queue_tail(vehicles, gap_m: float) -> tuple[float, float, str]:
    """(where the back of the most upstream vehicle that will stand on the exit lanes will be, the
    speed of the vehicle that stands first in that queue, its id); (INF, INF, '') if none will.

    A vehicle stands there when it is slow already (< ``BLOCKER_MPS``), when it is driving to a
    stop of its own on these lanes (it halts with its front at the stop's end: a bus rolling up
    to a stop right after the junction -- shared corridor, busN.2 left a queue behind busN.1 at
    1.5 m/s and dwelt 15 m further on while a bus entered behind the cars that queued behind it),
    or when one ahead of it will (it queues up ``gap_m`` behind that one's back). Moving vehicles
    ahead of every standing one drive away."""
    limit, tail = INF, (INF, INF, "")
    root_speed, root = INF, ""
    for v in sorted(vehicles, key=lambda c: -c.front_m):      # downstream first
        if v.speed_mps < BLOCKER_MPS:
            front = v.front_m
            if not root:
                root_speed, root = v.speed_mps, v.vehicle_id
        elif v.stop_front_m < INF and v.stop_front_m >= v.front_m - 0.5:
            front = min(v.stop_front_m, limit)
            if not root:
                root_speed, root = 0.0, v.vehicle_id
        elif limit < INF:
            front = limit
        else:
            continue
        tail = (front - v.length_m, root_speed, root)
        limit = front - v.length_m - gap_m
    return tail


def is_link_leader(leader_lane: str, bus_lane: str, ahead: JunctionAhead | None) -> bool:
    """A leader SUMO reports on an internal lane of the junction ahead that is not the bus's own
    via lane (an MSLink "link leader"): a vehicle crossing or merging in front of the bus before
    the bus has entered, not one it follows. Its gap is to the conflict point (SUMO clips it at 0:
    the bus waiting at the line sees 0 m + minGap), below any safe gap a follower keeps."""
    return (ahead is not None and is_internal(leader_lane) and not is_internal(bus_lane)
            and junction_of(leader_lane) == ahead.junction_id and leader_lane != ahead.via_lane)


def _as_foe(row) -> tuple:
    """(foeId, egoDist, foeDist, egoExitDist, foeExitDist, egoLane, foeLane, egoResponse,
    foeResponse) of libsumo's TraCIJunctionFoe, as a tuple (libsumo) or an object (traci)."""
    if isinstance(row, tuple):
        return row
    return (row.foeId, row.egoDist, row.foeDist, row.egoExitDist, row.foeExitDist, row.egoLane,
            row.foeLane, row.egoResponse, row.foeResponse)


class JunctionGuard:
    """Reads SUMO for one bus each step (see module doc). One per bus; SUMO >= 1.17."""

    def __init__(self, sim, veh_id: str, length_m: float, min_gap_m: float, dt_s: float):
        self.sim = sim
        self.veh = veh_id
        self.length = float(length_m)
        self.min_gap = float(min_gap_m)
        self.dt = float(dt_s)
        self._lane_len: dict[str, float] = {}
        self._vtype: dict[str, tuple[float, float]] = {}
        self._latched: str | None = None   # junction whose blocked exit the bus stops for
        self._outside: str | None = None   # junction before which the bus waits for a foe
        self.ahead: JunctionAhead | None = None   # the next junction, as of the last ``stop``
        self.width = float(sim.vehicle.getWidth(veh_id))
        self._overlap: dict[tuple[str, str], float] = {}

    def _length(self, lane: str) -> float:
        got = self._lane_len.get(lane)
        if got is None:
            got = self._lane_len[lane] = float(self.sim.lane.getLength(lane))
        return got

    def _foe_type(self, vid: str) -> tuple[float, float]:
        got = self._vtype.get(vid)
        if got is None:
            V = self.sim.vehicle
            got = self._vtype[vid] = (float(V.getLength(vid)), float(V.getDecel(vid)))
        return got

    def next_junction(self, lane: str, lane_pos: float) -> JunctionAhead | None:
        """The junction the bus approaches on a normal lane (None inside one or without links)."""
        if is_internal(lane) or not lane:
            return None
        links = self.sim.vehicle.getNextLinks(self.veh)
        if not links:
            return None
        to_lane, via, length = links[0][0], links[0][4], links[0][7]
        if not via:
            return None
        return JunctionAhead(junction_of(via), self._length(lane) - float(lane_pos), via, to_lane,
                             float(length))

    def foes(self, speed_mps: float) -> list[JunctionFoe]:
        V = self.sim.vehicle
        dist = min(FOE_LOOKAHEAD_MAX_M, max(FOE_LOOKAHEAD_M, speed_mps * speed_mps / 2.0 + 20.0))
        out = []
        for row in V.getJunctionFoes(self.veh, dist):
            r = _as_foe(row)
            fid = r[0]
            try:
                length, decel = self._foe_type(fid)
                f_lane = V.getLaneID(fid)
                f_speed = float(V.getSpeed(fid))
            except Exception:  # noqa: BLE001 - the foe left in this step: nothing to respect
                continue
            out.append(JunctionFoe(fid, float(r[1]), float(r[2]), float(r[3]), float(r[4]), r[5], r[6],
                                   bool(r[7]), bool(r[8]), f_speed, length, decel, is_internal(f_lane)))
        return out

    def exit_space(self, ahead: JunctionAhead) -> tuple[float, float, str, float]:
        """(free metres the bus would have after the junction, the speed of the vehicle that
        bounds them, its id, the metres the bus needs there): ``queue_tail`` of the vehicles on the
        exit lane (and the lanes after it, while the bus would not fit on them), and the bus needs
        its length + minGap plus what the vehicles already on its via lane ahead of it take."""
        V, L = self.sim.vehicle, self.sim.lane
        need = self.length + self.min_gap
        for vid in L.getLastStepVehicleIDs(ahead.via_lane):
            if vid != self.veh:
                need += self._foe_type(vid)[0] + self.min_gap
        lane, seen, queued, cars = ahead.exit_lane, 0.0, 0.0, []
        for _ in range(4):     # the lanes after the exit while the bus would not fit on them
            for vid in L.getLastStepVehicleIDs(lane):
                if vid == self.veh:
                    continue
                length, speed = self._foe_type(vid)[0], float(V.getSpeed(vid))
                front = seen + float(V.getLanePosition(vid))
                stop_front = INF
                if speed >= BLOCKER_MPS:
                    queued += length + self.min_gap
                    nxt_stop = V.getStops(vid, 1)
                    if nxt_stop and nxt_stop[0].lane == lane:
                        stop_front = seen + float(nxt_stop[0].endPos)
                cars.append(ExitVehicle(vid, front, length, speed, stop_front))
            free, v_block, blocker = queue_tail(cars, self.min_gap)
            if math.isfinite(free):
                return free, v_block, blocker, need
            seen += self._length(lane)
            if seen - queued >= need:
                break
            nxt = [c for c in L.getLinks(lane) if c[0]]
            if len(nxt) != 1:     # a branch: the bus's own continuation is not known here
                break
            lane = nxt[0][0]
            seen += float(nxt[0][7]) if nxt[0][4] else 0.0
        return INF, INF, "", need

    def _path(self, via: str) -> tuple[np.ndarray, list[tuple[str, float]]]:
        """Shape points of an internal lane and the internal lanes after it (an internal junction's
        second part), and (lane, start offset) of each along that path."""
        L = self.sim.lane
        pts, parts, off = [], [], 0.0
        lane = via
        for _ in range(3):
            parts.append((lane, off))
            pts.extend(L.getShape(lane))
            off += self._length(lane)
            nxt = [c[4] for c in L.getLinks(lane) if c[4] and is_internal(c[4])]
            if len(nxt) != 1:
                break
            lane = nxt[0]
        return np.asarray(pts, float), parts

    def sibling_overlap_m(self, own_via: str, sibling_via: str) -> float:
        """How far along ``sibling_via`` (another link of the bus's own approach lane) a vehicle's
        body still overlaps the bus's path through the junction: the first point of the sibling's
        path farther than ``half_widths`` from the bus's path (cached per pair)."""
        key = (own_via, sibling_via)
        got = self._overlap.get(key)
        if got is None:
            own, _ = self._path(own_via)
            sib, _ = self._path(sibling_via)
            got = sibling_overlap(own, sib, 0.5 * (self.width + FOE_WIDTH_M) + SIBLING_MARGIN_M)
            self._overlap[key] = got
        return got

    def sibling_stop(self, lane: str, ahead: JunctionAhead | None) -> JunctionStop | None:
        """A vehicle on another link of the bus's approach lane (e.g. a left turn waiting inside the
        junction) whose back still overlaps the bus's path: the bus halts behind its back.
        ``vehicle.getJunctionFoes`` places such a conflict where the paths cross at their end, not
        where the foe's body already is (Berlin: a bus went straight into a car waiting 5.6 m into
        its left turn, getLeader None, foeDist +0.1 m)."""
        if ahead is None:
            return None
        V, L = self.sim.vehicle, self.sim.lane
        best: JunctionStop | None = None
        for link in L.getLinks(lane):
            via = link[4]
            if not via or via == ahead.via_lane:
                continue
            overlap = self.sibling_overlap_m(ahead.via_lane, via)
            if overlap <= 0.0:
                continue
            for part, off in self._path(via)[1]:
                if off >= overlap:
                    break
                for vid in L.getLastStepVehicleIDs(part):
                    back = off + float(V.getLanePosition(vid)) - self._foe_type(vid)[0]
                    if back < overlap:
                        d = max(0.0, ahead.entry_m + max(back, 0.0) - FOE_GAP_M)
                        if best is None or d < best.distance_m:
                            best = JunctionStop(d, "foe", vid, ahead.junction_id)
        return best

    def stop(self, lane: str, lane_pos: float, speed_mps: float, tls_distance_m: float = math.nan,
             tls_state: str = "", tls_id: str = "") -> JunctionStop | None:
        """Where the bus front must halt now (None: nothing to respect). ``tls_*``: the bus's next
        light (``vehicle.getNextTLS``): a non-green line closer behind the junction's exit than
        the bus needs blocks that exit like a standing vehicle (the bus would wait for it with its
        back in the junction)."""
        ahead = self.ahead = self.next_junction(lane, lane_pos)
        best = foe_stop(self.foes(speed_mps), self.dt, speed_mps, ahead, self._outside)
        sib = self.sibling_stop(lane, ahead)
        if sib is not None and (best is None or sib.distance_m < best.distance_m):
            best = sib
        self._outside = (best.junction_id if best is not None and ahead is not None
                         and best.junction_id == ahead.junction_id and best.distance_m == ahead.entry_m
                         else None)
        if ahead is None:
            self._latched = None
            return best
        free, v_block, blocker, need = self.exit_space(ahead)
        if math.isfinite(tls_distance_m) and tls_state[:1] not in ("G", "g", "o", "O", ""):
            room = tls_distance_m - (ahead.entry_m + ahead.length_m)
            if -1e-6 < room < free:
                free, v_block, blocker = room, 0.0, f"tls:{tls_id}"
        if exit_blocked(free, v_block, need):
            if self._latched == ahead.junction_id or could_stop(ahead.entry_m, speed_mps, COMFORT_DECEL_MPS2):
                self._latched = ahead.junction_id
                d = max(0.0, ahead.entry_m)
                if best is None or d < best.distance_m:
                    best = JunctionStop(d, "exit", blocker, ahead.junction_id)
        else:
            self._latched = None
        return best


def junction_standing_mask(edge, speed_mps) -> np.ndarray:
    """Rows where the bus stands with its front inside a junction."""
    e = np.asarray(edge, dtype=object).astype(str)
    v = np.asarray(speed_mps, dtype=float)
    inside = np.array([x.startswith(":") for x in e], dtype=bool)
    return inside & np.isfinite(v) & (v < HALT_MPS)


def junction_standing_s(edge, speed_mps, dt_s: float) -> float:
    """Seconds one bus stood inside a junction (rows of its trace · step length)."""
    return float(junction_standing_mask(edge, speed_mps).sum()) * float(dt_s)
