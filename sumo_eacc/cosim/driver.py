"""The co-simulation loop: SUMO -> observe -> controller -> safety supervisor -> setSpeed -> step.

API
---
``run_simulation(scenario, controller_factory, options=RunOptions()) -> RunResult``

* ``controller_factory(vehicle_id) -> controller``; one controller per controlled bus (fleets).
  A controller has ``step(obs) -> Command``, ``horizon``, ``dt_s``, ``name``, ``reset()``;
  optional: ``passive = True`` (a SUMO-driven peer: never setSpeed, only observed and logged),
  ``sumo_args(bus_ids) -> list[str]`` (extra SUMO options, e.g. the GLOSA device),
  ``settings`` (``d_min_m``, ``h_s_s`` for the safe gap; ``solver``), ``solver`` (name used).
* The step length is 0.2 s (``RunOptions.step_length_s``); a controller with a larger ``dt_s``
  (integer multiple) is called every k steps and its command is held.

Speed-mode decision
-------------------
Controlled buses run with **speedMode 0** (``CONTROLLED_SPEED_MODE``): ``setSpeed`` is obeyed
exactly, so SUMO does not reshape the controller's command by its vType accel/decel limits or its
Krauss safe speed (speedMode 31 would). The one exception is a junction where the bus has no
priority (a permissive left turn 'g', an unsignalized minor approach): the MPC does not model
crossing foes, so within ``YIELD_ZONE_M`` of such a junction and while crossing it the bus runs
with ``YIELD_SPEED_MODE`` (25: safe speed, right of way, red light) and SUMO's junction model
makes it yield; every step where SUMO's speed then differs from the command is counted
(``ev_sumo_override``), never silent. (With speedMode 0 throughout, buses turning left at a
permissive green collided with oncoming traffic in city_grid; with speedMode 8 they still did.)
Safety against the leader and at red lights is the job of an explicit, controller-independent
**safety supervisor** in this module, applied to every command before setSpeed:

1. physics: 0 <= v' and v' >= v - b_e·dt (b_e = the bus's emergencyDecel);
2. gap: after this step the bus can still stop within C = gap - 1 m + v_l²/(2 b_l) behind a
   leader that brakes at its own emergency deceleration (b = 0.9 b_e): v'·dt (Euler) and
   (v + v')·dt/2 (ballistic) both plus v'²/(2b) + b·dt²/8 must fit in C (``_v_stop``);
3. red/amber: once a light ahead is non-green and, at some moment of that non-green interval,
   ``spat.could_stop(d, v, COMFORT_DECEL_MPS2)`` held (the amber rule the red-light monitor
   uses), v' is capped so the bus can still stop 0.1 m before the line with b; a bus caught in
   the dilemma zone is never forced to brake.

A clamp counts ``ev_emergency_brake`` (the start of each supervised episode) and the reason is in
the ``supervisor`` trace column. SUMO still enforces two things on its own, both detected and
counted (``ev_sumo_override``: SUMO's speed differs from the one set): it brakes (up to the
emergency decel) into a planned stop it would otherwise overshoot, and it halts a bus at the end
of a lane whose stop it overshot. The driver removes a stop the monitor declared missed
(``replaceStop(.., "")``) so the run continues normally after a miss. Without the supervisor
(``RunOptions.safety_supervisor=False``, used by tests to prove the monitors) collisions and
red-light runs are possible.

Bus stops: the controller plans the halt (``BusStopAhead`` gives the window in which SUMO
registers the stop: the whole bus inside [startPos, endPos]); once SUMO registers it, the driver
holds speed 0 (mode ``dwell``) until SUMO ends the stop after its duration; a stop SUMO does not
end within 1 s after the dwell (e.g. triggered) is ``resume``d.

Liveness: when a bus departs the driver records its route length (driving distance to the end of
the route's last edge) and planned stops in every row of it (``route_length_m``,
``stops_planned``), the distance to its next stop's serving point (``stop_distance_m``), and marks
its last row ``ev_arrived`` when it leaves by arriving at the end of its route (not removed);
``record.summarize`` turns them into ``route_completed``, ``route_fraction``, ``arrival_s`` and
``stalled_s`` (``cosim.liveness``).

Lead replay: the scenario's lead replays its profile with speedMode 0 (setSpeed each step from
the profile sampled at sim time - depart time + dt, linear interpolation). After the profile
ends the lead is handed back to SUMO (speedMode 31). Without a data dir it is an ordinary SUMO
car. The lead is logged through the same bus model (role ``lead``).

Controller exceptions never crash the run: they are logged (first ones with traceback in the
run notes), the safe stopping law (−2 m/s² to standstill) is applied, and the step is recorded
as ``fallback_level`` 3, ``solver_status`` ``error``.
"""

from __future__ import annotations

import logging
import math
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pandas as pd

from ..errors import InputError
from ..mpc.observation import Command
from ..scenario import Scenario, load_profile, validate_in_sim
from . import record
from .accounting import fuel_columns
from .monitors import COMFORT_DECEL_MPS2, BusMonitor, SimEvents, could_stop, signal_class
from .observe import NetworkCache, Observer, ObserverConfig, make_spat

log = logging.getLogger(__name__)

HBEFA4_BUS = "HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"
SAFE_STOP_DECEL_MPS2 = 2.0
GAP_MARGIN_M = 1.0
LINE_MARGIN_M = 0.1   # protects the line itself; the MPC aims 0.3 m before it
DEFAULT_D_MIN_M = 4.0   # MPCSettings defaults (paper eq. 6) when a controller has no settings
DEFAULT_H_S_S = 1.0
#: speedMode of controlled buses (exact), and near/inside junctions where they must yield.
CONTROLLED_SPEED_MODE = 0
YIELD_SPEED_MODE = 25
YIELD_ZONE_M = 40.0
#: link states where the bus must give way: permissive green, minor, equal, stop, all-way stop
YIELD_LINK_STATES = frozenset("gm=sw")


def _must_yield(sim, vid: str, yielding: bool, lane_length: dict) -> bool:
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


@dataclass(frozen=True)
class RunOptions:
    until_s: float | None = None          # None: the scenario's until_s
    seed: int = 42
    step_length_s: float = 0.2
    prediction: str | None = None         # "pmpc": give the controller the lead's future speeds
    sensor_range_m: float = 100.0
    safety_supervisor: bool = True
    speed_mode: int | None = None         # None: CONTROLLED_SPEED_MODE (+ YIELD_SPEED_MODE at junctions)
    gui: bool = False
    progress: bool = False
    out_dir: Path | None = None           # None: do not write files
    trace_format: str = "parquet"         # parquet | csv
    sumo_args: tuple[str, ...] = ()       # the user's own SUMO options (cosim.sumo_command: checked, win)
    begin_s: float | None = None          # SUMO --begin (None: the configuration's)
    sumo_outputs: tuple[str, ...] = ()    # SUMO's own outputs of all vehicles: fcd, emission, tripinfo
    sumo_output_format: str = "parquet"   # parquet | csv | xml (SUMO picks it from the extension)
    sumo_warnings: bool = False           # show SUMO's warnings (-v); always shown with gui
    record_lead: bool = True
    bus_params: Any = None                # bus.params.BusParams for the fuel accounting (None: defaults)
    fuel_accounting: Any = None           # bus.fuel.FuelAccounting (None: its defaults, start_stop off)
    run_config: dict = field(default_factory=dict)   # extra, for summary["config"]
    # callables ``hook(sim, t)`` run every step right after ``simulationStep`` and before anything
    # is read (fault injection in tests: remove / move / add vehicles, change light programs)
    step_hooks: tuple = ()


@dataclass
class RunResult:
    trace: pd.DataFrame
    summary: dict
    out_dir: Path | None
    files: dict
    steps: int
    wall_s: float
    loop_steps_per_s: float
    notes: list[str]


@dataclass
class _Bus:
    vid: str
    controller: Any
    observer: Observer
    monitor: BusMonitor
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


@dataclass
class _Lead:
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

    def advance(self, dt: float, speed_now: float) -> None:
        self.held = self.obey and speed_now < self.wanted - self.HELD_MPS
        if not self.held:
            self.clock += dt


_EVENT_NOTES = (("ev_teleport", "teleported (SUMO teleport or a jump along the route)"),
                ("ev_cut_in", "a vehicle cut in"), ("ev_leader_vanished", "the leader vanished without arriving"))


def _safe_stop(obs, dt: float, status: str = "error") -> Command:
    v = max(0.0, obs.speed_mps - SAFE_STOP_DECEL_MPS2 * dt)
    return Command(speed_mps=v, accel_mps2=(v - obs.speed_mps) / dt, traction_N=0.0,
                   brake_N=float("nan"), engine_on=True, gear=-1, mode="safe-stop",
                   solve_ms=float("nan"), status=status, fallback_level=3)


def _v_stop(C: float, b: float, dt: float, v_now: float = 0.0) -> float:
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


class Supervisor:
    """Controller-independent safety clamp (see module doc). One per bus."""

    def __init__(self, decel_e: float, leader_decel):
        self.b_e = decel_e
        self.b = 0.9 * decel_e
        self.leader_decel = leader_decel   # callable(leader_id) -> m/s²
        self._approach = None
        self._must_stop = False
        self._last_d = None

    def clamp(self, st, v_cmd: float, dt: float) -> tuple[float, str]:
        reason = ""
        v = st.speed_mps
        lo = max(0.0, v - self.b_e * dt)
        if not math.isfinite(v_cmd):
            v_cmd = lo
            reason = "nan"
        v_new = min(max(v_cmd, lo), 60.0)
        if st.leader_id:
            b_l = self.leader_decel(st.leader_id)
            C = st.leader_gap_m - GAP_MARGIN_M + st.leader_speed_mps ** 2 / (2.0 * b_l)
            cap = _v_stop(C, self.b, dt, v)
            if v_new > cap + 1e-6:
                v_new, reason = max(cap, lo), "gap"
        if st.next_tls:
            key = st.next_tls   # not the link: a lane change may change it for the same line
            if self._last_d is not None and st.next_tls_distance_m > self._last_d + 1.0:
                self._approach, self._must_stop = None, False   # a further line of the same light
            self._last_d = st.next_tls_distance_m
            if signal_class(st.next_tls_state) == "G":
                self._approach, self._must_stop = None, False
            else:
                if self._approach != key:
                    self._approach, self._must_stop = key, False
                if could_stop(st.next_tls_distance_m, v, COMFORT_DECEL_MPS2):
                    self._must_stop = True
                if self._must_stop:
                    cap = _v_stop(st.next_tls_distance_m - LINE_MARGIN_M, self.b, dt, v)
                    if v_new > cap + 1e-6:
                        v_new, reason = max(cap, lo), reason or "red"
        return v_new, reason


class TlsWatch:
    """Run-time changes of the lights the buses approach (``SimEvents.program_changes``).

    A change is a new program id (``setProgram``), or, for a static (fixed-time) program, a phase
    that ends before its scheduled switch (``setPhase``) or a switch time that moves within the
    same phase (``setPhaseDuration``). Actuated programs reschedule by design: only their
    program id is watched.
    """

    def __init__(self, sim, dt: float):
        self.sim = sim
        self.dt = dt
        self.watched: set[str] = set()
        self._last: dict[str, tuple] = {}
        self._static: dict[tuple[str, str], bool] = {}

    def _is_static(self, tls: str, program: str) -> bool:
        key = (tls, program)
        if key not in self._static:
            static = False
            try:
                for lg in self.sim.trafficlight.getAllProgramLogics(tls):
                    if lg.programID == program:
                        static = int(lg.type) == 0
                        break
            except Exception:  # noqa: BLE001 - an unknown logic is simply not judged
                pass
            self._static[key] = static
        return self._static[key]

    def step(self, now: float) -> frozenset:
        changed = set()
        tl = self.sim.trafficlight
        for tls in self.watched:
            try:
                cur = (tl.getProgram(tls), tl.getPhase(tls), float(tl.getNextSwitch(tls)))
            except Exception:  # noqa: BLE001
                continue
            last = self._last.get(tls)
            self._last[tls] = cur
            if last is None:
                continue
            if cur[0] != last[0]:
                changed.add(tls)
            elif self._is_static(tls, cur[0]):
                if cur[1] != last[1] and now < last[2] - 0.5 * self.dt:
                    changed.add(tls)          # switched before its scheduled time
                elif cur[1] == last[1] and abs(cur[2] - last[2]) > 1e-6:
                    changed.add(tls)          # the switch time of the running phase moved
        return frozenset(changed)


def _leader_decel_fn(sim):
    cache: dict[str, float] = {}

    def f(vid: str) -> float:
        b = cache.get(vid)
        if b is None:
            try:
                b = float(sim.vehicle.getEmergencyDecel(vid))
            except Exception:  # noqa: BLE001
                b = 9.0
            cache[vid] = b = max(b, 1.0)
        return b
    return f


def _sumo_binary(gui: bool) -> str:
    import sumo

    name = "sumo-gui" if gui else "sumo"
    return str(Path(sumo.SUMO_HOME) / "bin" / name)


def _accounting_config(opt: RunOptions) -> dict:
    from ..bus.fuel import FuelAccounting
    from ..bus.model import load_bus_model

    acc = opt.fuel_accounting or FuelAccounting()
    try:
        return acc.to_dict(load_bus_model(opt.bus_params))
    except Exception:  # noqa: BLE001 - the model's absence is already in the notes
        return acc.to_dict()


def run_simulation(scenario: Scenario, controller_factory: Callable[[str], Any],
                   options: RunOptions | None = None) -> RunResult:
    """Run one co-simulation; write results to ``options.out_dir`` if given (atomically)."""
    opt = options or RunOptions()
    if opt.trace_format not in ("parquet", "csv"):
        raise InputError(f"unknown trace format {opt.trace_format!r}; choose parquet or csv")
    dt = float(opt.step_length_s)
    until = float(opt.until_s if opt.until_s is not None else scenario.until_s)
    if not until > 0:
        raise InputError(f"--until must be positive, got {until}")
    notes: list[str] = list(scenario.notes)
    speed_mode = opt.speed_mode if opt.speed_mode is not None else CONTROLLED_SPEED_MODE
    lane_lengths: dict[str, float] = {}

    # a probe controller tells us the peer type / extra SUMO args before SUMO starts
    probe = controller_factory(scenario.bus_ids[0] if scenario.bus_ids else "")
    from . import sumo_command

    # the SUMO options (sumo-eacc's < the peer's, e.g. GLOSA for every id a controlled bus may
    # have < the user's own); see cosim.sumo_command
    scmd = sumo_command.build(scenario, until_s=until, seed=opt.seed, begin_s=opt.begin_s, dt=dt, gui=opt.gui,
                              user_args=opt.sumo_args, peer=probe, bus_ids=scenario.sumo_bus_ids(until, dt),
                              outputs=opt.sumo_outputs, output_format=opt.sumo_output_format,
                              out_dir=opt.out_dir, show_warnings=opt.sumo_warnings)
    notes += scmd.notes
    probe_used = [False]

    lead_profile = load_profile(scenario.lead_profile) if scenario.lead_profile else None

    if opt.gui:
        import traci as sim
    else:
        import libsumo as sim
    sumo_cmd = [_sumo_binary(opt.gui)] + scmd.argv
    sumo_command.prepare_outputs(scmd)
    try:
        sim.start(sumo_cmd)
    except Exception as exc:  # noqa: BLE001
        raise InputError(f"SUMO could not start {scenario.sumocfg.name}: {' '.join(str(exc).split())}") from None
    finally:
        scmd.cleanup()   # SUMO has read the peer's vType file

    rec = record.Recorder()
    buses: dict[str, _Bus] = {}
    done: set[str] = set()
    lead: _Lead | None = None
    wanted = set(scenario.bus_ids)          # requested vehicle or flow ids
    claimed: dict[str, str] = {}            # request (or fleet bus) -> the vehicle that answered it
    validated = False
    ctrl_errors = 0
    steps = 0
    t_loop = 0.0
    wall0 = time.perf_counter()
    cache = NetworkCache(sim)
    spat = make_spat(sim)
    leader_decel = _leader_decel_fn(sim)
    supervisors: dict[str, Supervisor] = {}
    tls_watch = TlsWatch(sim, dt)
    leader_at_end: dict[str, bool] = {}     # leaders of the last step: on their last route edge?
    teleporting: set[str] = set()           # vehicles in a SUMO teleport, off the network
    route_len: dict[str, int] = {}
    ctrl_cfg: dict = {}
    pbar = None
    from .. import console

    # CVXPY's "Solution may be inaccurate" warnings: counted (summary), not printed every time
    solver_warnings = console.CountedWarnings().start()
    try:
        if opt.progress:   # a tqdm bar on a terminal, a line every ~10 s in a log (console.progress)
            pbar = console.progress(int(until), desc=scenario.name, unit="sim s", initial=int(opt.begin_s or 0))
        V = sim.vehicle

        def lead_future(leader_id: str, now: float, n: int, step: float):
            if lead is None or leader_id != lead.vid or lead.profile is None or lead.released or lead.held:
                return None   # while SUMO holds an obeying lead back, its future is not the profile
            tp, vp = lead.profile
            return np.interp(lead.clock + step * np.arange(n), tp, vp)

        def is_bus(vid: str) -> bool:
            # decided at departure from SUMO's vClass and line (a flow's instances may draw their
            # vType from a distribution); a requested flow is answered by its first bus instance
            req = scenario.request_for(vid, V.getVehicleClass(vid), V.getLine(vid))
            if req is None or req in claimed:
                return False
            claimed[req] = vid
            return True

        def add_bus(vid: str, now: float) -> None:
            nonlocal validated
            if not validated:
                validate_in_sim(scenario, sim, vid)
                validated = True
            if not probe_used[0] and (not scenario.bus_ids or claimed.get(scenario.bus_ids[0]) == vid):
                ctrl = probe
                probe_used[0] = True
            else:
                ctrl = controller_factory(vid)
            ctrl.reset()
            if hasattr(ctrl, "on_depart"):   # e.g. a peer that switches the bus to another vType
                note = ctrl.on_depart(sim, vid)
                if note:
                    notes.append(note)
            passive = bool(getattr(ctrl, "passive", False))
            cdt = float(getattr(ctrl, "dt_s", dt) or dt)
            every = max(1, int(round(cdt / dt)))
            if abs(every * dt - cdt) > 1e-6:
                raise InputError(f"controller dt {cdt} s is not a multiple of the step length {dt} s")
            settings = getattr(ctrl, "settings", None)
            d_min = float(getattr(settings, "d_min_m", DEFAULT_D_MIN_M))
            h_s = float(getattr(settings, "h_s_s", DEFAULT_H_S_S))
            horizon = int(getattr(ctrl, "horizon", 0) or 0)
            ocfg = ObserverConfig(sensor_range_m=opt.sensor_range_m, dt_s=cdt,
                                  future_steps=(horizon + 1) if opt.prediction == "pmpc" else 0)
            obs = Observer(sim, vid, cache, ocfg, spat=spat, lead_future=lead_future)
            if V.getEmissionClass(vid) != HBEFA4_BUS:
                notes.append(f"{vid}: emission class {V.getEmissionClass(vid)} replaced by {HBEFA4_BUS} for fuel_hbefa")
                V.setEmissionClass(vid, HBEFA4_BUS)
            if not passive:
                V.setSpeedMode(vid, speed_mode)
            decel_e = float(V.getEmergencyDecel(vid))
            route_length_m, stops_planned = _route_extent(sim, vid)
            buses[vid] = _Bus(vid, ctrl, obs, BusMonitor(vid), passive, every, d_min, h_s, decel_e,
                              route_len=len(V.getRoute(vid)), route_length_m=route_length_m,
                              stops_planned=stops_planned)
            supervisors[vid] = Supervisor(decel_e, leader_decel)
            if not ctrl_cfg:
                ctrl_cfg.update(name=getattr(ctrl, "name", type(ctrl).__name__), horizon=horizon, dt_s=cdt,
                                passive=passive, solver=getattr(ctrl, "solver", None),
                                settings=(settings.to_dict() if hasattr(settings, "to_dict") else None))

        while True:
            t0 = time.perf_counter()
            sim.simulationStep()
            now = float(sim.simulation.getTime())
            steps += 1
            for hook in opt.step_hooks:
                hook(sim, now)
            departed = sim.simulation.getDepartedIDList()
            arrived = frozenset(sim.simulation.getArrivedIDList())
            ids = frozenset(V.getIDList())
            cols = tuple((c.collider, c.victim) for c in sim.simulation.getCollisions())
            # a SUMO teleport takes the vehicle off the network (out of getIDList) until it ends
            tp_start = frozenset(sim.simulation.getStartingTeleportIDList())
            tp_end = frozenset(sim.simulation.getEndingTeleportIDList())
            teleporting = (teleporting | tp_start) - tp_end
            # vehicle.remove reports the vehicle as arrived: a leader "arriving" off its last edge
            # was removed, and the monitors must see it vanish
            removed = frozenset(v for v in arrived if leader_at_end.get(v) is False)
            # the states that governed the step just simulated, of the lights the buses approached:
            # a bus that crossed a line in this step is judged by them (not by the state read a
            # step earlier: a light turning green as a standing bus pulls off is no violation)
            approached = {b.monitor.approached for b in buses.values()} - {None, ""}
            ev = SimEvents(now, cols, tp_start, arrived - removed,
                           ids, program_changes=tls_watch.step(now),
                           light_states={t: sim.trafficlight.getRedYellowGreenState(t) for t in approached},
                           teleporting=frozenset(teleporting))
            leader_at_end = {}
            for tls in ev.program_changes:
                notes.append(f"light {tls}: program/timing changed at run time (t={now:.1f} s)")
            for vid in departed:
                if vid == scenario.lead_id and lead is None:
                    lead = _Lead(vid, now, lead_profile, odo0=float(V.getDistance(vid)),
                                 obey=scenario.lead_obey_lights)
                    if lead_profile is not None and not lead.obey:
                        V.setSpeedMode(vid, 0)
                elif vid not in buses and vid not in done and is_bus(vid):
                    add_bus(vid, now)
            # vehicles that left
            for vid in list(buses):
                b = buses[vid]
                if vid in ids:
                    if b.in_teleport:   # back on the network: recording resumes, counted once already
                        b.in_teleport = False
                        b.monitor.after_teleport()
                        supervisors[vid] = Supervisor(b.decel_e, leader_decel)
                        notes.append(f"{vid}: back on the network after a SUMO teleport at t={now:.1f} s "
                                     f"(edge {V.getRoadID(vid)})")
                    continue
                if vid in teleporting and vid not in arrived:
                    if not b.in_teleport:   # the teleport is counted on the bus's last row before it
                        b.in_teleport = True
                        rec.mark_last(vid, "ev_teleport", 1)
                        b.monitor.counts["ev_teleport"] = b.monitor.counts.get("ev_teleport", 0) + 1
                        notes.append(f"{vid}: teleported (SUMO teleport, off the network) at t={now:.1f} s")
                    continue
                # vehicle.remove also reports the bus as "arrived": an arrival off the last
                # route edge is a removal (a bus arriving out of a teleport has arrived)
                if vid not in arrived or (buses[vid].route_index < buses[vid].route_len - 1
                                          and not b.in_teleport):
                    rec.mark_last(vid, "ev_vanished", 1)
                    notes.append(f"{vid} vanished at t={now:.1f} s without arriving (removed)")
                else:   # arrived at the end of its route during the step that ended at `now`
                    rec.mark_last(vid, "ev_arrived", 1)
                done.add(vid)
                del buses[vid]
            # lead replay (speed to reach at the end of the coming step)
            if lead is not None and lead.vid in ids:
                if lead.profile is not None and not lead.released:
                    tp, vp = lead.profile
                    if now > lead.t_dep:
                        lead.advance(dt, float(V.getSpeed(lead.vid)))
                    t_rel = lead.clock + dt
                    if t_rel > tp[-1]:
                        lead.released = True
                        V.setSpeed(lead.vid, -1)
                        V.setSpeedMode(lead.vid, 31)
                        notes.append(f"lead profile ended at t={now:.1f} s; lead handed back to SUMO")
                    else:
                        lead.wanted = float(np.interp(t_rel, tp, vp))
                        V.setSpeed(lead.vid, lead.wanted)
                if opt.record_lead:
                    _record_lead(sim, rec, lead, now, cache)
            # controlled buses: observe, decide, supervise, apply, monitor, record
            for vid, b in buses.items():
                if b.in_teleport:
                    continue
                obs, st = b.observer.observe(now)
                b.route_index = max(b.route_index, int(st.route_index))
                cmd = b.last_cmd
                if cmd is None or b.steps % b.every == 0:
                    try:
                        cmd = b.controller.step(obs)
                        if not isinstance(cmd, Command) or not math.isfinite(float(cmd.speed_mps)):
                            raise TypeError(f"controller returned {cmd!r}")
                    except Exception as exc:  # noqa: BLE001 - never crash the run
                        ctrl_errors += 1
                        if ctrl_errors <= 3:
                            notes.append(f"controller error at t={now:.1f} s for {vid}: {exc!r}\n"
                                         + traceback.format_exc(limit=6))
                        log.warning("controller error at t=%.1f for %s: %r", now, vid, exc)
                        cmd = _safe_stop(obs, dt)
                b.steps += 1
                b.last_cmd = cmd
                applied = float("nan")
                reason = ""
                mode = cmd.mode
                if not b.passive:
                    v_cmd = float(cmd.speed_mps)
                    if st.stop_reached:
                        v_cmd, mode = 0.0, "dwell"
                        if st.dwell_remaining_s <= 0.0:
                            b.held_since = b.held_since if b.held_since is not None else now
                            if now - b.held_since > 1.0:
                                V.resume(vid)
                                b.held_since = None
                        else:
                            b.held_since = None
                    if opt.safety_supervisor:
                        applied, reason = supervisors[vid].clamp(st, v_cmd, dt)
                    else:
                        applied = max(0.0, v_cmd)
                safe_gap = b.d_min + b.h_s * st.speed_mps
                evs = b.monitor.update(st, ev, safe_gap, reason)
                if evs["ev_stop_missed"]:
                    _drop_stop(sim, vid, evs["ev_stop_missed"], notes)
                for key, what in _EVENT_NOTES:
                    if evs[key]:
                        notes.append(f"{vid}: {what} at t={now:.1f} s"
                                     + (f" ({st.leader_id}, gap {st.leader_gap_m:.1f} m)" if key == "ev_cut_in" else ""))
                        log.info("%s: %s at t=%.1f", vid, what, now)
                if not b.passive:
                    if speed_mode == CONTROLLED_SPEED_MODE:
                        yielding = _must_yield(sim, vid, b.speed_mode == YIELD_SPEED_MODE, lane_lengths)
                        want = YIELD_SPEED_MODE if yielding else CONTROLLED_SPEED_MODE
                        if want != b.speed_mode:
                            V.setSpeedMode(vid, want)
                            b.speed_mode = want
                    V.setSpeed(vid, applied)
                    b.monitor.applied(applied)
                row = _row(st, "bus", b.engine_on, cmd, mode, applied, reason, safe_gap)
                row.update(evs)
                row["route_length_m"] = b.route_length_m
                row["stops_planned"] = b.stops_planned
                if obs.bus_stop is not None:
                    row["stop_distance_m"] = obs.bus_stop.distance_to_start_m
                rec.add(row)
                if st.next_tls:
                    tls_watch.watched.add(st.next_tls)
                if st.leader_id and st.leader_id not in leader_at_end:
                    try:
                        n = route_len.get(st.leader_id)
                        if n is None:
                            n = route_len[st.leader_id] = len(V.getRoute(st.leader_id))
                        leader_at_end[st.leader_id] = V.getRouteIndex(st.leader_id) >= n - 1
                    except Exception:  # noqa: BLE001 - unknown: treat an arrival as an arrival
                        pass
                b.engine_on = True if b.passive else bool(cmd.engine_on)
            t_loop += time.perf_counter() - t0
            if pbar is not None and steps % 5 == 0:
                pbar.update_to(min(int(now), int(until)))
            if now >= until - 1e-9:
                break
            if not buses and validated and not scenario.buses_all and all(claimed.get(r) in done for r in wanted):
                break  # every controlled bus has arrived
            if sim.simulation.getMinExpectedNumber() <= 0:
                break
        if not validated:
            raise InputError(
                f"bus {', '.join(sorted(wanted)) or _fleet_label(scenario)} never departed "
                f"by t={until:g} s; check its depart time or raise --until")
        missing = sorted(r for r in wanted if r not in claimed)
        if missing:
            notes.append(f"not departed by t={until:g} s: {', '.join(missing)}")
    finally:
        solver_warnings.stop()
        if pbar is not None:
            pbar.close()
        try:
            sim.close()
        except Exception:  # noqa: BLE001
            pass

    trace = rec.frame()
    trace, density, ref_map = fuel_columns(trace, notes, opt.bus_params, opt.fuel_accounting, dt)
    config = {
        "scenario": scenario.to_dict(),
        "controller": ctrl_cfg,
        "step_length_s": dt,
        "until_s": until,
        "seed": int(opt.seed),
        "prediction": opt.prediction,
        "sensor_range_m": opt.sensor_range_m,
        "safety_supervisor": opt.safety_supervisor,
        "speed_mode": speed_mode,
        "sumo_command": sumo_cmd[1:],
        "sumo_settings": {k: {"value": v, "set_by": who} for k, (v, who) in scmd.settings.items()},
        "begin_s": opt.begin_s,
        "sumo_outputs": {k: f.name for k, (_, f) in scmd.outputs.items()},
        "trace_format": opt.trace_format,
        "fuel_density_g_per_L": density,
        "engine_reference_map": ref_map,
        "fuel_accounting": _accounting_config(opt),
        "solver": ctrl_cfg.get("solver"),
        "solver_inaccurate_warnings": solver_warnings.count,
        **opt.run_config,
    }
    if solver_warnings.count:
        notes.append(f"CVXPY warned 'Solution may be inaccurate' {solver_warnings.count} times (summary key "
                     "solver_inaccurate_warnings); every solution used passed the constraint check")
    summary = record.summarize(trace, config)
    wall = time.perf_counter() - wall0
    files: dict = {}
    if opt.out_dir is not None:
        notes_text = "\n".join(notes) + ("\n" if notes else "")
        sumo_files = scmd.finish_outputs()   # SUMO's own outputs (closed with SUMO), before summary.json
        files = record.write_results(Path(opt.out_dir), trace, summary, opt.trace_format,
                                     extra={"notes.txt": notes_text} if notes else None)
        files.update(sumo_files)
    return RunResult(trace=trace, summary=summary, out_dir=Path(opt.out_dir) if opt.out_dir else None,
                     files=files, steps=steps, wall_s=wall,
                     loop_steps_per_s=steps / t_loop if t_loop > 0 else float("nan"), notes=notes)


def _route_extent(sim, vid: str) -> tuple[float, int]:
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


def _fleet_label(scenario: Scenario) -> str:
    on = f" of line {', '.join(scenario.bus_lines)}" if scenario.bus_lines else ""
    return f"(any vehicle of vClass bus{on})"


def _drop_stop(sim, vid: str, stop_id: str, notes: list[str]) -> None:
    """Remove a missed stop from SUMO's plan so SUMO does not force a halt at the lane end."""
    try:
        stops = sim.vehicle.getStops(vid, 1)
        if stops and (stops[0].stoppingPlaceID == stop_id or not stops[0].stoppingPlaceID):
            sim.vehicle.replaceStop(vid, 0, "")
            notes.append(f"{vid}: missed stop {stop_id} removed from SUMO's plan")
    except Exception as exc:  # noqa: BLE001
        notes.append(f"{vid}: could not remove missed stop {stop_id}: {exc}")


def _row(st, role: str, engine_on: bool, cmd: Command | None, mode: str, applied: float,
         reason: str, safe_gap: float) -> dict:
    nan = float("nan")
    return {
        "time_s": st.time_s, "vehicle_id": st.vehicle_id, "role": role, "edge": st.edge,
        "lane_pos_m": st.lane_pos_m, "distance_m": st.distance_m, "speed_mps": st.speed_mps,
        "accel_mps2": st.accel_mps2, "grade_rad": st.grade_rad, "speed_limit_mps": st.speed_limit_mps,
        "traction_N": nan, "brake_N": nan, "engine_on": engine_on, "gear": -1, "fuel_g_s": nan,
        "fuel_hbefa_g_s": st.fuel_hbefa_g_s,
        "leader_id": st.leader_id, "leader_gap_m": st.leader_gap_m, "leader_speed_mps": st.leader_speed_mps,
        "v_ref_mps": cmd.v_ref_mps if cmd else nan, "mode": mode,
        "next_tls": st.next_tls, "next_tls_state": st.next_tls_state,
        "next_tls_distance_m": st.next_tls_distance_m, "stop_id": st.stop_id,
        "dwell_remaining_s": st.dwell_remaining_s,
        "cmd_speed_mps": cmd.speed_mps if cmd else nan, "applied_speed_mps": applied,
        "supervisor": reason, "solve_ms": cmd.solve_ms if cmd else nan,
        "solver_status": cmd.status if cmd else "", "fallback_level": cmd.fallback_level if cmd else 0,
        "safe_gap_m": safe_gap,
        "route_length_m": nan, "stops_planned": 0, "stop_distance_m": nan, "ev_arrived": 0,
    }


def _record_lead(sim, rec: record.Recorder, lead: _Lead, now: float, cache: NetworkCache) -> None:
    from .monitors import empty_events
    from .observe import Sensed

    V = sim.vehicle
    v = lead.vid
    lane = V.getLaneID(v)
    st = Sensed(vehicle_id=v, time_s=now, edge=V.getRoadID(v), lane=lane, lane_pos_m=V.getLanePosition(v),
                route_index=V.getRouteIndex(v), route_pos_m=float("nan"),
                distance_m=float(V.getDistance(v)) - lead.odo0, speed_mps=V.getSpeed(v),
                accel_mps2=V.getAcceleration(v), grade_rad=math.radians(V.getSlope(v)),
                speed_limit_mps=cache.lane_speed(lane) if lane else float("nan"), stop_state=0)
    st.fuel_hbefa_g_s = V.getFuelConsumption(v) / 1000.0
    mode = "replay" if lead.profile is not None and not lead.released else "sumo"
    row = _row(st, "lead", True, None, mode, float("nan"), "", float("nan"))
    ev = empty_events()
    ev["ev_collision"] = 0
    row.update(ev)
    rec.add(row)
