"""The co-simulation loop: SUMO -> observe -> controller -> safety supervisor -> setSpeed -> step.

API
---
``run_simulation(scenario, controller_factory, options=RunOptions()) -> RunResult``, which is
``CoSimulation(scenario, controller_factory, options).run()``: ``start()`` (SUMO), ``step()``
until it returns False, ``close()``, ``finish()`` (trace, summary, files).

* ``controller_factory(vehicle_id) -> controller``; one controller per controlled bus (fleets).
  A controller has ``step(obs) -> Command``, ``horizon``, ``dt_s``, ``name``, ``reset()``;
  optional: ``passive = True`` (a SUMO-driven peer: never setSpeed, only observed and logged),
  ``sumo_args(bus_ids) -> list[str]`` (extra SUMO options, e.g. the GLOSA device),
  ``on_depart(sim, vid) -> note | None``, ``settings`` (``d_min_m``, ``h_s_s`` for the safe gap;
  ``solver``), ``solver`` (name used).
* The step length is 0.2 s (``RunOptions.step_length_s``); a controller with a larger ``dt_s``
  (integer multiple) is called every k steps and its command is held.
* ``RunOptions.workers`` K >= 2: the controllers are built and solved in K worker processes
  (``cosim.pool``; the factory must pickle), each bus pinned to one worker by departure order,
  while libsumo, the observers, the supervisor, the monitors and the records stay here. Each step
  observes every bus first, then gets the due commands (in process, or one round trip per
  worker), then supervises, applies and records bus by bus; so the numbers do not depend on K
  (only ``solve_ms``, a wall time, does). 0 or 1: every controller in this process (default).

The parts: ``supervisor`` (the safety clamp applied to every command before setSpeed, the junction
yield rule), ``fleet`` (per-bus state, the controller call that never crashes the run, holding
at stops), ``lead`` (the lead replay), ``tls_watch`` (run-time program changes of the lights the
buses approach), ``monitors`` (events), ``record`` (trace rows, summary, files), ``accounting``
(fuel columns).

Speed-mode decision
-------------------
Controlled buses run with **speedMode 0** (``supervisor.CONTROLLED_SPEED_MODE``): ``setSpeed`` is
obeyed exactly, so SUMO does not reshape the controller's command by its vType accel/decel limits
or its Krauss safe speed (speedMode 31 would). The one exception is a junction where the bus has
no priority (a permissive left turn 'g', an unsignalized minor approach): the MPC does not model
crossing foes, so near and inside such a junction the bus runs with ``YIELD_SPEED_MODE`` (25) and
SUMO's junction model makes it yield (``supervisor.must_yield``); every step where SUMO's speed
then differs from the command is counted (``ev_sumo_override``), never silent. (With speedMode 0
throughout, buses turning left at a permissive green collided with oncoming traffic in
city_grid; with speedMode 8 they still did.) SUMO still enforces two things on its own, both
detected and counted (``ev_sumo_override``): it brakes (up to the emergency decel) into a planned
stop it would otherwise overshoot, and it halts a bus at the end of a lane whose stop it
overshot. The driver removes a stop the monitor declared missed (``replaceStop(.., "")``) so the
run continues normally after a miss. Without the supervisor (``RunOptions.safety_supervisor=
False``, used by tests to prove the monitors) collisions and red-light runs are possible.

Bus stops: the controller plans the halt (``BusStopAhead`` gives the window in which SUMO
registers the stop); once SUMO registers it, the driver holds speed 0 (mode ``dwell``) until
SUMO ends the stop after its duration (``fleet.BusState.hold_at_stop``).

Teleports: a bus SUMO teleports off the network (``getStartingTeleportIDList``; it leaves
getIDList until ``getEndingTeleportIDList``) is kept, counted once as a teleport on its last row
before it, and recorded again when it is back; it is not "vanished".

Liveness: when a bus departs the driver records its route length and planned stops in every row
of it (``route_length_m``, ``stops_planned``), the distance to its next stop's serving point
(``stop_distance_m``), and marks its last row ``ev_arrived`` when it leaves by arriving at the end
of its route (not removed); ``record.summarize`` turns them into ``route_completed``,
``route_fraction``, ``arrival_s`` and ``stalled_s`` (``cosim.liveness``).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import pandas as pd

from ..errors import InputError
from ..scenario import Scenario, load_profile, validate_in_sim
from . import network, record
from .accounting import fuel_columns
from .fleet import (DEFAULT_D_MIN_M, DEFAULT_H_S_S, HBEFA4_BUS, BusState, ControllerFailure, call_controller,
                    drop_stop, route_extent)
from .lead import LeadReplay
from .monitors import BusMonitor, SimEvents
from .observe import NetworkCache, Observer, ObserverConfig, make_spat
from .pool import ControllerPool, WorkerError
from .supervisor import (CONTROLLED_SPEED_MODE, YIELD_SPEED_MODE, Supervisor, leader_decel_fn,
                         must_yield)
from .tls_watch import TlsWatch

__all__ = ["RunOptions", "RunResult", "CoSimulation", "run_simulation", "HBEFA4_BUS"]

log = logging.getLogger(__name__)

#: controller errors whose traceback goes into the run notes (all are counted and logged)
NOTED_ERRORS = 3
#: the progress bar is updated every this many steps (1 s of simulated time at 0.2 s)
PROGRESS_EVERY_STEPS = 5
_EVENT_NOTES = (("ev_teleport", "teleported (SUMO teleport or a jump along the route)"),
                ("ev_cut_in", "a vehicle cut in"), ("ev_leader_vanished", "the leader vanished without arriving"))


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
    network: bool = False                 # network totals of all vehicles from SUMO's tripinfo (cosim.network)
    record_lead: bool = True
    bus_params: Any = None                # bus.params.BusParams for the fuel accounting (None: defaults)
    fuel_accounting: Any = None           # bus.fuel.FuelAccounting (None: its defaults, start_stop off)
    run_config: dict = field(default_factory=dict)   # extra, for summary["config"]
    # callables ``hook(sim, t)`` run every step right after ``simulationStep`` and before anything
    # is read (fault injection in tests: remove / move / add vehicles, change light programs)
    step_hooks: tuple = ()
    workers: int = 0                      # >= 2: controllers in that many worker processes (cosim.pool)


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


def _fleet_label(scenario: Scenario) -> str:
    on = f" of line {', '.join(scenario.bus_lines)}" if scenario.bus_lines else ""
    return f"(any vehicle of vClass bus{on})"


def run_simulation(scenario: Scenario, controller_factory: Callable[[str], Any],
                   options: RunOptions | None = None) -> RunResult:
    """Run one co-simulation; write results to ``options.out_dir`` if given (atomically)."""
    return CoSimulation(scenario, controller_factory, options).run()


class CoSimulation:
    """One co-simulation run: ``start``, ``step`` (False when the run is over), ``close``, ``finish``."""

    def __init__(self, scenario: Scenario, controller_factory: Callable[[str], Any],
                 options: RunOptions | None = None):
        opt = self.opt = options or RunOptions()
        if opt.trace_format not in ("parquet", "csv"):
            raise InputError(f"unknown trace format {opt.trace_format!r}; choose parquet or csv")
        self.scenario = scenario
        self.controller_factory = controller_factory
        self.dt = float(opt.step_length_s)
        self.until = float(opt.until_s if opt.until_s is not None else scenario.until_s)
        if not self.until > 0:
            raise InputError(f"--until must be positive, got {self.until}")
        self.notes: list[str] = list(scenario.notes)
        self.speed_mode = opt.speed_mode if opt.speed_mode is not None else CONTROLLED_SPEED_MODE
        if isinstance(opt.workers, bool) or not isinstance(opt.workers, int) or opt.workers < 0:
            raise InputError(f"--workers must be an integer >= 0, got {opt.workers!r}")
        # a probe controller tells us the peer type / extra SUMO args before SUMO starts
        self.probe = controller_factory(scenario.bus_ids[0] if scenario.bus_ids else "")
        self.probe_used = False
        from . import sumo_command

        # the SUMO options (sumo-eacc's < the peer's, e.g. GLOSA for every id a controlled bus may
        # have < the user's own); see cosim.sumo_command
        self.scmd = sumo_command.build(
            scenario, until_s=self.until, seed=opt.seed, begin_s=opt.begin_s, dt=self.dt, gui=opt.gui,
            user_args=opt.sumo_args, peer=self.probe, bus_ids=scenario.sumo_bus_ids(self.until, self.dt),
            outputs=opt.sumo_outputs, output_format=opt.sumo_output_format, out_dir=opt.out_dir,
            show_warnings=opt.sumo_warnings, network=opt.network)
        self.notes += self.scmd.notes
        self.lead_profile = load_profile(scenario.lead_profile) if scenario.lead_profile else None
        self.sim = None
        self.pool: ControllerPool | None = None
        self.pool_warnings = 0
        self.use_pool = opt.workers >= 2 and not getattr(self.probe, "passive", False)
        if opt.workers >= 2 and not self.use_pool:
            self.notes.append(f"--workers {opt.workers}: SUMO drives the buses (no controller to solve); "
                              "everything ran in the main process")

    # ---- start / close / finish -----------------------------------------------------------------
    def start(self) -> None:
        """Start SUMO and set up the run's state."""
        from .. import console
        from . import sumo_command

        opt = self.opt
        if opt.gui:
            import traci as sim
        else:
            import libsumo as sim
        self.sumo_cmd = [_sumo_binary(opt.gui)] + self.scmd.argv
        if self.use_pool:   # started first: the workers import while SUMO loads the network
            self.pool = ControllerPool(self.controller_factory, opt.workers)
        sumo_command.prepare_outputs(self.scmd)
        try:
            sim.start(self.sumo_cmd)
        except Exception as exc:  # noqa: BLE001
            raise InputError(f"SUMO could not start {self.scenario.sumocfg.name}: "
                             f"{' '.join(str(exc).split())}") from None
        finally:
            self.scmd.cleanup()   # SUMO has read the peer's vType file
        self.sim = sim
        self.rec = record.Recorder()
        self.buses: dict[str, BusState] = {}
        self.done: set[str] = set()
        self.lead: LeadReplay | None = None
        self.wanted = set(self.scenario.bus_ids)   # requested vehicle or flow ids
        self.claimed: dict[str, str] = {}          # request (or fleet bus) -> the vehicle that answered it
        self.validated = False
        self.ctrl_errors = 0
        self.steps = 0
        self.t_loop = 0.0
        self.wall0 = time.perf_counter()
        self.cache = NetworkCache(sim)
        self.spat = make_spat(sim)
        self.leader_decel = leader_decel_fn(sim)
        self.tls_watch = TlsWatch(sim, self.dt)
        self.leader_at_end: dict[str, bool] = {}   # leaders of the last step: on their last route edge?
        self.route_len: dict[str, int] = {}
        self.teleporting: set[str] = set()         # vehicles in a SUMO teleport, off the network
        self.lane_lengths: dict[str, float] = {}
        self.ctrl_cfg: dict = {}
        self.pbar = None
        # CVXPY's "Solution may be inaccurate" warnings: counted (summary), not printed every time
        self.solver_warnings = console.CountedWarnings().start()
        if opt.progress:   # a tqdm bar on a terminal, a line every ~10 s in a log (console.progress)
            self.pbar = console.progress(int(self.until), desc=self.scenario.name, unit="sim s",
                                         initial=int(opt.begin_s or 0))

    def run(self) -> RunResult:
        try:
            self.start()
            while self.step():
                pass
            self._check_departed()
        except WorkerError:
            self.close()
            self.scmd.discard_outputs()   # nothing half-written
            raise
        finally:
            self.close()
        return self.finish()

    def close(self) -> None:
        """Stop SUMO (and the controller workers, the warning counter, the progress bar); safe to
        call twice."""
        if self.pool is not None:
            self.pool.close()
            self.pool_warnings = self.pool.warnings
            self.pool = None
        if self.sim is None:
            return
        if getattr(self, "solver_warnings", None) is not None:
            self.solver_warnings.stop()
        if getattr(self, "pbar", None) is not None:
            self.pbar.close()
        try:   # vType -> (vClass, emission class) for the network totals, while SUMO still knows them
            self.vtypes = network.read_vtypes(self.sim) if self.opt.network else {}
        except Exception:  # noqa: BLE001 - unknown: every vehicle then counts as not a bus
            self.vtypes = {}
        try:
            self.sim.close()
        except Exception:  # noqa: BLE001
            pass
        self.sim = None

    def _check_departed(self) -> None:
        if not self.validated:
            raise InputError(
                f"bus {', '.join(sorted(self.wanted)) or _fleet_label(self.scenario)} never departed "
                f"by t={self.until:g} s; check its depart time or raise --until")
        missing = sorted(r for r in self.wanted if r not in self.claimed)
        if missing:
            self.notes.append(f"not departed by t={self.until:g} s: {', '.join(missing)}")

    def finish(self) -> RunResult:
        """The trace with its fuel columns, the summary, the result files (after ``close``)."""
        opt, notes = self.opt, self.notes
        trace = self.rec.frame()
        trace, density, ref_map = fuel_columns(trace, notes, opt.bus_params, opt.fuel_accounting, self.dt)
        config = self._config(density, ref_map)
        if config["solver_inaccurate_warnings"]:
            notes.append(f"CVXPY warned 'Solution may be inaccurate' {config['solver_inaccurate_warnings']} times "
                         "(summary key solver_inaccurate_warnings); every solution used passed the constraint check")
        summary = record.summarize(trace, config)
        summary["network"] = None   # network totals of all vehicles: from SUMO's tripinfo (cosim.network)
        wall = time.perf_counter() - self.wall0
        files: dict = {}
        if opt.out_dir is not None:
            sumo_files = self.scmd.finish_outputs()   # SUMO's own outputs (closed with SUMO), before summary.json
            summary["network"] = network.network_summary(self.scmd.network_file, getattr(self, "vtypes", {}),
                                                         config["sumo_settings"], notes)
            self.scmd.discard_network_file()
            notes_text = "\n".join(notes) + ("\n" if notes else "")
            files = record.write_results(Path(opt.out_dir), trace, summary, opt.trace_format,
                                         extra={"notes.txt": notes_text} if notes else None)
            files.update(sumo_files)
        return RunResult(trace=trace, summary=summary, out_dir=Path(opt.out_dir) if opt.out_dir else None,
                         files=files, steps=self.steps, wall_s=wall,
                         loop_steps_per_s=self.steps / self.t_loop if self.t_loop > 0 else float("nan"),
                         notes=notes)

    def _config(self, density: float, ref_map) -> dict:
        opt, scmd = self.opt, self.scmd
        return {
            "scenario": self.scenario.to_dict(),
            "controller": self.ctrl_cfg,
            "step_length_s": self.dt,
            "until_s": self.until,
            "seed": int(opt.seed),
            "prediction": opt.prediction,
            "sensor_range_m": opt.sensor_range_m,
            "safety_supervisor": opt.safety_supervisor,
            "speed_mode": self.speed_mode,
            "sumo_command": self.sumo_cmd[1:],
            "sumo_settings": {k: {"value": v, "set_by": who} for k, (v, who) in scmd.settings.items()},
            "begin_s": opt.begin_s,
            "sumo_outputs": {k: f.name for k, (_, f) in scmd.outputs.items()},
            "network_totals": bool(opt.network and scmd.network_file is not None),
            "trace_format": opt.trace_format,
            "fuel_density_g_per_L": density,
            "engine_reference_map": ref_map,
            "fuel_accounting": _accounting_config(opt),
            "solver": self.ctrl_cfg.get("solver"),
            "solver_inaccurate_warnings": self.solver_warnings.count + self.pool_warnings,
            "workers": int(opt.workers),
            **opt.run_config,
        }

    # ---- one step ---------------------------------------------------------------------------------
    def step(self) -> bool:
        """One SUMO step and the decisions taken after it; False when the run is over."""
        t0 = time.perf_counter()
        ev = self._advance()
        now = ev.time_s
        self._departures(now)
        self._leavers(ev, now)
        lead, ids = self.lead, ev.vehicle_ids
        if lead is not None and lead.vid in ids:
            lead.step(self.sim, now, self.dt, self.notes)
            if self.opt.record_lead:
                self.rec.add(lead.row(self.sim, now, self.cache))
        # controlled buses: observe all, decide (here or in the workers), then supervise, apply,
        # monitor, record bus by bus
        seen = []
        for b in self.buses.values():
            if not b.in_teleport:
                obs, st = b.observer.observe(now)
                b.route_index = max(b.route_index, int(st.route_index))
                seen.append((b, obs, st))
        for (b, obs, st), cmd in zip(seen, self._decide(seen, now)):
            self._control(b, obs, st, cmd, now, ev)
        self.t_loop += time.perf_counter() - t0
        if self.pbar is not None and self.steps % PROGRESS_EVERY_STEPS == 0:
            self.pbar.update_to(min(int(now), int(self.until)))
        if now >= self.until - 1e-9:
            return False
        if (not self.buses and self.validated and not self.scenario.buses_all
                and all(self.claimed.get(r) in self.done for r in self.wanted)):
            return False  # every controlled bus has arrived
        return self.sim.simulation.getMinExpectedNumber() > 0

    def _advance(self) -> SimEvents:
        """``simulationStep``, the step hooks, and the simulation-wide facts of the step."""
        sim = self.sim
        S = sim.simulation
        sim.simulationStep()
        now = float(S.getTime())
        self.steps += 1
        for hook in self.opt.step_hooks:
            hook(sim, now)
        self._departed = S.getDepartedIDList()
        arrived = frozenset(S.getArrivedIDList())
        ids = frozenset(sim.vehicle.getIDList())
        cols = tuple((c.collider, c.victim) for c in S.getCollisions())
        # a SUMO teleport takes the vehicle off the network (out of getIDList) until it ends
        tp_start = frozenset(S.getStartingTeleportIDList())
        tp_end = frozenset(S.getEndingTeleportIDList())
        self.teleporting = (self.teleporting | tp_start) - tp_end
        # vehicle.remove reports the vehicle as arrived: a leader "arriving" off its last edge
        # was removed, and the monitors must see it vanish
        removed = frozenset(v for v in arrived if self.leader_at_end.get(v) is False)
        # the states that governed the step just simulated, of the lights the buses approached:
        # a bus that crossed a line in this step is judged by them (not by the state read a
        # step earlier: a light turning green as a standing bus pulls off is no violation)
        approached = {b.monitor.approached for b in self.buses.values()} - {None, ""}
        ev = SimEvents(now, cols, tp_start, arrived - removed, ids,
                       program_changes=self.tls_watch.step(now),
                       light_states={t: sim.trafficlight.getRedYellowGreenState(t) for t in approached},
                       teleporting=frozenset(self.teleporting))
        self._arrived = arrived
        self.leader_at_end = {}
        for tls in ev.program_changes:
            self.notes.append(f"light {tls}: program/timing changed at run time (t={now:.1f} s)")
        return ev

    def _departures(self, now: float) -> None:
        for vid in self._departed:
            if vid == self.scenario.lead_id and self.lead is None:
                self.lead = LeadReplay.depart(self.sim, vid, now, self.lead_profile, self.scenario.lead_obey_lights)
            elif vid not in self.buses and vid not in self.done and self._is_bus(vid):
                self._add_bus(vid)

    def _leavers(self, ev: SimEvents, now: float) -> None:
        """Buses that left getIDList: arrived, removed, or in a SUMO teleport (kept)."""
        rec, notes, arrived = self.rec, self.notes, self._arrived
        for vid in list(self.buses):
            b = self.buses[vid]
            if vid in ev.vehicle_ids:
                if b.in_teleport:   # back on the network: recording resumes, counted once already
                    b.back_from_teleport(self.leader_decel)
                    notes.append(f"{vid}: back on the network after a SUMO teleport at t={now:.1f} s "
                                 f"(edge {self.sim.vehicle.getRoadID(vid)})")
                continue
            if vid in self.teleporting and vid not in arrived:
                if not b.in_teleport:   # the teleport is counted on the bus's last row before it
                    b.in_teleport = True
                    rec.mark_last(vid, "ev_teleport", 1)
                    b.monitor.counts["ev_teleport"] = b.monitor.counts.get("ev_teleport", 0) + 1
                    notes.append(f"{vid}: teleported (SUMO teleport, off the network) at t={now:.1f} s")
                continue
            # vehicle.remove also reports the bus as "arrived": an arrival off the last
            # route edge is a removal (a bus arriving out of a teleport has arrived)
            if vid not in arrived or (b.route_index < b.route_len - 1 and not b.in_teleport):
                rec.mark_last(vid, "ev_vanished", 1)
                notes.append(f"{vid} vanished at t={now:.1f} s without arriving (removed)")
            else:   # arrived at the end of its route during the step that ended at `now`
                rec.mark_last(vid, "ev_arrived", 1)
            self.done.add(vid)
            del self.buses[vid]
            if self.pool is not None:
                self.pool.drop(vid)

    # ---- buses ------------------------------------------------------------------------------------
    def _is_bus(self, vid: str) -> bool:
        # decided at departure from SUMO's vClass and line (a flow's instances may draw their
        # vType from a distribution); a requested flow is answered by its first bus instance
        V = self.sim.vehicle
        req = self.scenario.request_for(vid, V.getVehicleClass(vid), V.getLine(vid))
        if req is None or req in self.claimed:
            return False
        self.claimed[req] = vid
        return True

    def _lead_future(self, leader_id: str, now: float, n: int, step: float):
        return None if self.lead is None else self.lead.future(leader_id, n, step)

    def _add_bus(self, vid: str) -> None:
        sim, opt, scenario, dt = self.sim, self.opt, self.scenario, self.dt
        V = sim.vehicle
        if not self.validated:
            validate_in_sim(scenario, sim, vid)
            self.validated = True
        if self.pool is not None:   # built in its worker; the probe answers what the driver asks here
            ctrl = self.probe
            self.pool.add(vid)
        elif not self.probe_used and (not scenario.bus_ids or self.claimed.get(scenario.bus_ids[0]) == vid):
            ctrl = self.probe
            self.probe_used = True
        else:
            ctrl = self.controller_factory(vid)
        if self.pool is None:
            ctrl.reset()
        if hasattr(ctrl, "on_depart"):   # e.g. a peer that switches the bus to another vType
            note = ctrl.on_depart(sim, vid)
            if note:
                self.notes.append(note)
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
        obs = Observer(sim, vid, self.cache, ocfg, spat=self.spat, lead_future=self._lead_future)
        if V.getEmissionClass(vid) != HBEFA4_BUS:
            self.notes.append(f"{vid}: emission class {V.getEmissionClass(vid)} replaced by {HBEFA4_BUS} for fuel_hbefa")
            V.setEmissionClass(vid, HBEFA4_BUS)
        if not passive:
            V.setSpeedMode(vid, self.speed_mode)
        decel_e = float(V.getEmergencyDecel(vid))
        route_length_m, stops_planned = route_extent(sim, vid)
        self.buses[vid] = BusState(vid, None if self.pool is not None else ctrl, obs, BusMonitor(vid),
                                   Supervisor(decel_e, self.leader_decel),
                                   passive, every, d_min, h_s, decel_e, route_len=len(V.getRoute(vid)),
                                   route_length_m=route_length_m, stops_planned=stops_planned)
        if not self.ctrl_cfg:
            self.ctrl_cfg.update(name=getattr(ctrl, "name", type(ctrl).__name__), horizon=horizon, dt_s=cdt,
                                 passive=passive, solver=getattr(ctrl, "solver", None),
                                 settings=(settings.to_dict() if hasattr(settings, "to_dict") else None))

    def _controller_error(self, vid: str, now: float, failure: ControllerFailure) -> None:
        self.ctrl_errors += 1
        if self.ctrl_errors <= NOTED_ERRORS:
            self.notes.append(f"controller error at t={now:.1f} s for {vid}: {failure.error}\n{failure.detail}")
        log.warning("controller error at t=%.1f for %s: %s", now, vid, failure.error)

    def _decide(self, seen: list, now: float) -> list:
        """The command of every observed bus: the due ones from their controllers (in this
        process, or one round trip per worker), the others held (``BusState.due``/``take``)."""
        due = [(b.vid, obs) for b, obs, _ in seen if b.due()]
        if self.pool is not None:
            results = self.pool.solve(due)
        else:
            results = {vid: call_controller(self.buses[vid].controller, obs) for vid, obs in due}
        return [b.take(results.get(b.vid), obs, self.dt,
                       lambda failure, vid=b.vid: self._controller_error(vid, now, failure))
                for b, obs, _ in seen]

    def _control(self, b: BusState, obs, st, cmd, now: float, ev: SimEvents) -> None:
        """One bus, one step after its observation and command: supervise, monitor, apply, record."""
        sim, vid, dt = self.sim, b.vid, self.dt
        applied = float("nan")
        reason = ""
        mode = cmd.mode
        if not b.passive:
            v_cmd, mode = b.hold_at_stop(sim, st, float(cmd.speed_mps), mode, now)
            if self.opt.safety_supervisor:
                applied, reason = b.supervisor.clamp(st, v_cmd, dt)
            else:
                applied = max(0.0, v_cmd)
        safe_gap = b.d_min + b.h_s * st.speed_mps
        evs = b.monitor.update(st, ev, safe_gap, reason)
        if evs["ev_stop_missed"]:
            drop_stop(sim, vid, evs["ev_stop_missed"], self.notes)
        for key, what in _EVENT_NOTES:
            if evs[key]:
                self.notes.append(f"{vid}: {what} at t={now:.1f} s"
                                  + (f" ({st.leader_id}, gap {st.leader_gap_m:.1f} m)" if key == "ev_cut_in" else ""))
                log.info("%s: %s at t=%.1f", vid, what, now)
        if not b.passive:
            self._apply(b, applied)
        row = record.trace_row(st, "bus", b.engine_on, cmd, mode, applied, reason, safe_gap)
        row.update(evs)
        row["route_length_m"] = b.route_length_m
        row["stops_planned"] = b.stops_planned
        if obs.bus_stop is not None:
            row["stop_distance_m"] = obs.bus_stop.distance_to_start_m
        self.rec.add(row)
        if st.next_tls:
            self.tls_watch.watched.add(st.next_tls)
        if st.leader_id and st.leader_id not in self.leader_at_end:
            self._note_leader_at_end(st.leader_id)
        b.engine_on = True if b.passive else bool(cmd.engine_on)

    def _apply(self, b: BusState, applied: float) -> None:
        """The speed mode (yield near junctions without priority) and the speed for the coming step."""
        V = self.sim.vehicle
        if self.speed_mode == CONTROLLED_SPEED_MODE:
            yielding = must_yield(self.sim, b.vid, b.speed_mode == YIELD_SPEED_MODE, self.lane_lengths)
            want = YIELD_SPEED_MODE if yielding else CONTROLLED_SPEED_MODE
            if want != b.speed_mode:
                V.setSpeedMode(b.vid, want)
                b.speed_mode = want
        V.setSpeed(b.vid, applied)
        b.monitor.applied(applied)

    def _note_leader_at_end(self, leader_id: str) -> None:
        V = self.sim.vehicle
        try:
            n = self.route_len.get(leader_id)
            if n is None:
                n = self.route_len[leader_id] = len(V.getRoute(leader_id))
            self.leader_at_end[leader_id] = V.getRouteIndex(leader_id) >= n - 1
        except Exception:  # noqa: BLE001 - unknown: treat an arrival as an arrival
            pass
