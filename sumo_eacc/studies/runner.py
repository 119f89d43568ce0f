"""The one runner: a ``RunRequest`` (every option of one co-simulation, validated) ->
``run_one(request) -> RunResult``.

``sumo-eacc run`` builds a request from its options and calls ``run_one`` in-process; ``compare``
and ``paper`` run ``sumo-eacc run`` in child processes (``studies.runs.RunSpec.argv``, one
libsumo simulation per process); a ``sweep`` child builds its request from the run's grid
config (``sweep.child``). So every run is validated and its controller built here.

``RunRequest`` fields may be given as text (as from the command line) or as values; the checks
run in ``__post_init__`` in the order of the command's options, with the option names in the
messages (``InputError``, one line). Derived values (``accounting``, ``bus_params``,
``buses_all``, ``bus_lines``) are filled in there.

``prepare(request) -> PreparedRun`` loads the scenario (and its SUMO input variant), resolves
the fuel accounting and builds the controller factory (a bad solver is refused before SUMO
starts); ``run_one(request, before_start=None)`` = prepare, ``before_start(prepared)`` (the
``run`` command prints there), simulate, and drop files of an earlier run in the same folder
that this run did not write again.
"""

from __future__ import annotations

import dataclasses
import math
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from ..errors import InputError
from . import registry

#: trace formats of a run folder
TRACE_FORMATS = ("parquet", "csv")
#: ``--spat`` values (``MPCSettings.spat``)
SPAT_CHOICES = ("full", "current")
#: the most controller worker processes a run may start (``--workers``)
MAX_WORKERS = 64
#: files of a run folder that belong to one run (removed when a rerun did not write them again)
RUN_FILES = ("notes.txt",) + tuple(f"{k}.{x}" for k in ("fcd", "emission", "tripinfo") for x in ("parquet", "csv", "xml"))


def number(name: str, value, kind=float, lo=None, hi=None, lo_open=False):
    """``value`` (text or number; None stays None) as ``kind``, finite, within [lo, hi] (``lo_open``:
    > lo); InputError naming the option otherwise."""
    if value is None:
        return None
    if kind is int and isinstance(value, float) and not value.is_integer():
        raise InputError(f"{name} must be an integer, got {value!r}")
    try:
        v = kind(value)
    except (TypeError, ValueError, OverflowError):
        raise InputError(f"{name} must be {'an integer' if kind is int else 'a number'}, got {value!r}") from None
    if isinstance(v, float) and not math.isfinite(v):
        raise InputError(f"{name} must be finite, got {value!r}")
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise InputError(f"{name} must be {'>' if lo_open else '>='} {lo}, got {value}")
    if hi is not None and v > hi:
        raise InputError(f"{name} must be <= {hi}, got {value}")
    return v


def on_off(name: str, value) -> bool:
    """An on/off option (``True``/``False`` or the text ``on``/``off``)."""
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text not in ("on", "off"):
        raise InputError(f"{name} must be 'on' or 'off', got {value!r}")
    return text == "on"


def fuel_accounting(start_stop=None, fuel_cutoff=None, restart_fuel_g=None):
    """The run's ``FuelAccounting`` from the --start-stop / --fuel-cutoff / --restart-fuel-g
    values (None: defaults)."""
    from ..bus.fuel import START_STOP_POLICIES, FuelAccounting

    kw = {}
    if start_stop is not None:
        if str(start_stop).lower() not in START_STOP_POLICIES:
            raise InputError(f"--start-stop must be one of {', '.join(START_STOP_POLICIES)}, got {start_stop!r}")
        kw["start_stop"] = str(start_stop).lower()
    if fuel_cutoff is not None and str(fuel_cutoff).lower() != "none":
        kw["fuel_cutoff_above_rpm"] = number("--fuel-cutoff", fuel_cutoff, float, lo=0, hi=10_000)
    if restart_fuel_g is not None:
        kw["restart_fuel_g"] = number("--restart-fuel-g", restart_fuel_g, float, lo=0, hi=100)
    return FuelAccounting(**kw)


@dataclass(frozen=True)
class RunRequest:
    """One co-simulation: every option of ``sumo-eacc run`` (module doc)."""

    scenario: str
    controller: str = "hmpc"
    horizon: int | None = None
    prediction: str | None = None
    solver: str | None = None
    solver_time_limit_ms: float | None = None
    realtime: bool = False
    until_s: float | None = None
    seed: int = 42
    trace_format: str = "parquet"
    bus: str | None = None                 # a vehicle or flow id
    buses: str | None = None               # "all" | "line:ID[,ID]"
    begin_s: float | None = None
    sumo_args: tuple[str, ...] = ()        # SUMO option tokens (``cosim.sumo_command.split_sumo_args``)
    sumo_outputs: tuple[str, ...] | str | None = ()   # "fcd,emission,tripinfo" | "all" | kinds
    sumo_output_format: str | None = None   # None: parquet; a format without sumo_outputs is an error
    gui: bool = False
    start_stop: str | None = None
    fuel_cutoff: float | str | None = None
    restart_fuel_g: float | None = None
    spat: str | None = None
    drive: str | None = None               # mpc.settings.DRIVE_STYLES (None: the scenario's settings)
    mass_kg: float | None = None
    #: SUMO input variant (``studies.variants``: dwell_s, offset_shift_s, demand_scale) and its folder
    variant: Mapping[str, Any] = field(default_factory=dict)
    variant_dir: Path | None = None
    out_dir: Path | None = None            # None: out/<scenario>-<controller>-N<h>
    progress: bool = False
    sumo_warnings: bool = False
    #: network totals of all vehicles from SUMO's tripinfo (``cosim.network``): True/"on" or False/"off"
    network: bool | str = True
    #: controllers solved in this many worker processes (``cosim.pool``; 0 or 1: in this process);
    #: never changes a number, only the wall time
    workers: int = 0
    command: str = "sumo-eacc run"         # recorded in summary.json config.command
    run_config: Mapping[str, Any] = field(default_factory=dict)   # more keys for summary.json config
    # derived in __post_init__
    accounting: Any = field(init=False, repr=False, compare=False, default=None)
    bus_params: Any = field(init=False, repr=False, compare=False, default=None)
    buses_all: bool = field(init=False, default=False)
    bus_lines: tuple[str, ...] = field(init=False, default=())

    def __post_init__(self):
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 - frozen: normalize once
        ctrl = str(self.controller).lower()
        if ctrl not in registry.CONTROLLERS:
            raise InputError(f"unknown controller {self.controller!r}; choose from {', '.join(registry.CONTROLLERS)}")
        set_("controller", ctrl)
        lo, hi = registry.HORIZON_RANGE
        h = number("--horizon", self.horizon, int, lo=lo)   # one message below the range: "must be >= 2"
        if h is not None and h > hi:
            raise InputError(f"--horizon {h} is absurd (max {hi} steps = {hi * 0.2:g} s)")
        set_("horizon", h)
        if self.prediction is not None and self.prediction not in registry.PREDICTIONS:
            raise InputError(f"unknown prediction {self.prediction!r}; choose from {', '.join(registry.PREDICTIONS)}")
        if self.solver is not None:
            registry.check_solver(self.solver)
        set_("solver_time_limit_ms", number("--solver-time-limit-ms", self.solver_time_limit_ms, float, lo=0,
                                            hi=600_000, lo_open=True))
        set_("until_s", number("--until", self.until_s, float, lo=0, hi=1e6, lo_open=True))
        set_("seed", number("--seed", 42 if self.seed is None else self.seed, int, lo=0, hi=2**31 - 1))
        set_("workers", number("--workers", 0 if self.workers is None else self.workers, int, lo=0, hi=MAX_WORKERS))
        if self.trace_format not in TRACE_FORMATS:
            raise InputError(f"unknown trace format {self.trace_format!r}; choose parquet or csv")
        from ..scenario import parse_buses

        buses_all, lines = parse_buses(self.buses)
        set_("buses_all", buses_all)
        set_("bus_lines", lines)
        self._check_sumo_options()
        set_("network", on_off("--network", self.network))
        if registry.is_peer(ctrl):
            for name, val in (("--horizon", self.horizon), ("--prediction", self.prediction),
                              ("--solver", self.solver), ("--solver-time-limit-ms", self.solver_time_limit_ms),
                              ("--realtime", self.realtime or None), ("--workers", self.workers or None),
                              ("--drive", self.drive)):
                if val is not None:
                    raise InputError(f"{name} has no meaning for the '{ctrl}' peer (SUMO drives the bus)")
        acc = fuel_accounting(self.start_stop, self.fuel_cutoff, self.restart_fuel_g)
        set_("accounting", acc)
        if self.start_stop is not None:   # None stays None: the scenario's [controller] start_stop then
            set_("start_stop", acc.start_stop)
        set_("fuel_cutoff", acc.fuel_cutoff_above_rpm)
        set_("restart_fuel_g", acc.restart_fuel_g if self.restart_fuel_g is not None else None)
        mlo, mhi = (int(x) if float(x).is_integer() else x for x in registry.MASS_RANGE_KG)   # '40000' in messages
        mass = number("--mass-kg", self.mass_kg, float, lo=mlo, hi=mhi)
        set_("mass_kg", mass)
        if mass is not None:
            from ..bus.params import BusParams

            set_("bus_params", BusParams().with_mass(mass))
        if self.spat is not None:
            if ctrl != "hmpc":
                raise InputError("--spat applies to the hmpc controller only (the baseline knows only the current phase)")
            if self.spat not in SPAT_CHOICES:
                raise InputError(f"--spat must be 'full' or 'current', got {self.spat!r}")
        if self.drive is not None:
            from ..mpc.settings import drive_style_name

            set_("drive", drive_style_name(self.drive))   # an unknown style: one line, before SUMO starts
        if self.out_dir is not None:
            set_("out_dir", Path(self.out_dir))

    def _check_sumo_options(self) -> None:
        """--begin, the SUMO option tokens, --sumo-output, --gui: checked before anything starts
        (``cosim.sumo_command``)."""
        from ..cosim import sumo_command as sc

        begin = number("--begin", self.begin_s, float, lo=0, hi=1e6)
        if begin is not None and self.until_s is not None and begin >= self.until_s:
            raise InputError(f"--begin {begin:g} must be before --until {self.until_s:g}")
        object.__setattr__(self, "begin_s", begin)
        tokens = tuple(self.sumo_args or ())
        sc.check_user_args(tokens)
        object.__setattr__(self, "sumo_args", tokens)
        outputs = self.sumo_outputs
        if outputs is None or isinstance(outputs, str):
            outputs = sc.parse_outputs(outputs)
        object.__setattr__(self, "sumo_outputs", tuple(outputs))
        fmt = str(self.sumo_output_format or "parquet").lower()
        if fmt not in sc.OUTPUT_FORMATS:
            raise InputError(f"--sumo-output-format must be one of {', '.join(sc.OUTPUT_FORMATS)}, got {fmt!r}")
        if self.sumo_output_format is not None and not outputs:
            raise InputError(f"--sumo-output-format {fmt} needs --sumo-output fcd,emission,tripinfo (or all): "
                             "without it SUMO writes none of its own outputs")
        object.__setattr__(self, "sumo_output_format", fmt)
        if self.gui:
            sc.check_display()

    @property
    def is_mpc(self) -> bool:
        return self.controller in registry.MPC_CONTROLLERS


@dataclass
class PreparedRun:
    """What ``prepare`` made of a request: everything but the simulation."""

    request: RunRequest
    scenario: Any                 # scenario.Scenario (its SUMO input variant if the request has one)
    accounting: Any               # bus.fuel.FuelAccounting (the scenario's start_stop where the request has none)
    factory: Callable[[str], Any]  # vehicle id -> controller
    settings: Any                 # mpc.settings.MPCSettings, None for a peer
    out_dir: Path
    variant_notes: list[str] = field(default_factory=list)

    @property
    def horizon(self) -> int:
        return self.settings.horizon if self.settings is not None else 0


@dataclass
class RunResult:
    """The simulation's result (``cosim.driver.RunResult``) with what was run."""

    prepared: PreparedRun
    sim: Any                      # cosim.driver.RunResult: trace, summary, files, steps, wall_s, notes

    @property
    def out_dir(self) -> Path:
        return self.prepared.out_dir

    @property
    def summary(self) -> dict:
        return self.sim.summary


def scenario_accounting(accounting, request_start_stop, scenario):
    """The request's accounting, with the scenario's ``[controller] start_stop`` where the request
    does not set it: one policy for the controller's model and every vehicle's fuel."""
    from ..bus.fuel import FuelAccounting

    wanted = (scenario.controller_overrides or {}).get("start_stop")
    if request_start_stop is None and wanted is not None:
        return FuelAccounting(**{**dataclasses.asdict(accounting), "start_stop": wanted})
    return accounting


def controller_factory(request: RunRequest, overrides: Mapping, bus_params=None):
    """``(factory, settings)``: a factory ``vehicle_id -> controller`` (MPC settings built and
    validated once; the first controller built now, so a bad solver is an input error before
    SUMO starts) and the ``MPCSettings`` (None for a peer)."""
    ctrl = request.controller
    if registry.is_peer(ctrl):
        from ..cosim.peers import make_peer

        make_peer(ctrl, bus_params=bus_params)
        return (lambda vid: make_peer(ctrl, bus_params=bus_params)), None
    from ..mpc.settings import MPCSettings

    kw = {**overrides, "formulation": ctrl}
    for key, value in (("horizon", request.horizon), ("prediction", request.prediction),
                       ("solver", request.solver), ("solver_time_limit_ms", request.solver_time_limit_ms)):
        if value is not None:
            kw[key] = value
    if request.realtime:
        kw["realtime"] = True
    settings = MPCSettings().replace(**kw)
    return MPCFactory(settings, bus_params), settings


class MPCFactory:
    """``vehicle_id -> MPCController`` of one run's settings. The first controller is built when
    the factory is made (a bad solver is an input error before SUMO starts) and handed out first.
    Picklable (settings and bus parameters only), so ``--workers`` builds the controllers in
    its worker processes (``cosim.pool``)."""

    def __init__(self, settings, bus_params=None):
        self.settings = settings
        self.bus_params = bus_params
        self._first = [self._build()]

    def _build(self):
        from ..bus.model import load_bus_model
        from ..mpc.controller import MPCController

        return MPCController(self.settings, bus_model=load_bus_model(self.bus_params))

    def __call__(self, vid: str):
        return self._first.pop() if self._first else self._build()

    def __getstate__(self):
        return {"settings": self.settings, "bus_params": self.bus_params}

    def __setstate__(self, state):
        self.settings = state["settings"]
        self.bus_params = state["bus_params"]
        self._first = []


def realtime_note(settings) -> str:
    """What real-time mode (``--realtime`` / ``--solver-time-limit-ms``) means for the numbers."""
    from ..mpc.controller import realtime_budget_ms

    ms = settings.solver_time_limit_ms if settings.solver_time_limit_ms is not None else realtime_budget_ms(settings.dt_s)
    how = "--solver-time-limit-ms" if settings.solver_time_limit_ms is not None else "--realtime: 0.85 x the step"
    return (f"real-time mode: every solve stops after {ms:g} ms of wall clock ({how}), so the results depend on "
            "this machine's speed and load and may differ between runs; without --realtime and "
            "--solver-time-limit-ms runs are deterministic")


def prepare(request: RunRequest) -> PreparedRun:
    """Load the scenario (and its variant), resolve the accounting, build the controllers."""
    from ..scenario import load_scenario
    from .variants import build_variant

    scenario = load_scenario(request.scenario, bus=request.bus, buses_all=request.buses_all,
                             bus_lines=request.bus_lines)
    notes: list[str] = []
    if any(request.variant.get(k) is not None for k in request.variant):
        if request.variant_dir is None:
            raise InputError("a SUMO input variant needs a folder to be written into")
        scenario, notes = build_variant(scenario, dict(request.variant), request.variant_dir)
    accounting = scenario_accounting(request.accounting, request.start_stop, scenario)
    overrides = {}
    if request.is_mpc:
        overrides = {**scenario.controller_overrides, "start_stop": accounting.start_stop,
                     "restart_fuel_g": accounting.restart_fuel_g}
        if request.spat is not None:
            overrides["spat"] = request.spat
        from ..mpc.settings import with_drive_style

        overrides = with_drive_style(overrides, request.drive)
    factory, settings = controller_factory(request, overrides, bus_params=request.bus_params)
    if settings is not None and settings.solver_mode == "realtime":   # said first, in notes.txt too
        scenario = dataclasses.replace(scenario, notes=(realtime_note(settings),) + tuple(scenario.notes))
    h = settings.horizon if settings is not None else 0
    out = request.out_dir if request.out_dir is not None else Path("out") / f"{scenario.name}-{request.controller}-N{h}"
    blocker = next((q for q in (out, *out.parents) if q.exists()), None)
    if blocker is not None and not blocker.is_dir():  # found now, not after the whole simulation
        raise InputError(f"--out {out}: {blocker} exists and is not a folder")
    return PreparedRun(request, scenario, accounting, factory, settings, out, notes)


def run_config(prep: PreparedRun) -> dict:
    """``summary.json``'s ``config`` keys the runner adds (the driver adds the scenario, the
    accounting and the versions)."""
    r, s = prep.request, prep.settings
    cfg = {"command": r.command, "controller_name": r.controller, "horizon": prep.horizon,
           "solver_requested": r.solver, "solver_time_limit_ms": r.solver_time_limit_ms,
           "settings": s.to_dict() if s is not None else None,
           "drive": (r.drive or "eco") if s is not None else None, "mass_kg": r.mass_kg,
           "workers": r.workers}
    cfg.update(r.run_config)
    if prep.variant_notes:
        cfg["variant_notes"] = list(prep.variant_notes)
    return cfg


def run_options(prep: PreparedRun, **extra):
    """The driver's ``RunOptions`` of a prepared run (``extra``: more ``RunOptions`` fields, e.g.
    the ``step_hooks`` a benchmark times the steps with)."""
    from ..cosim.driver import RunOptions

    r = prep.request
    return RunOptions(until_s=r.until_s, seed=r.seed, prediction=prep.settings.prediction if prep.settings else None,
                      gui=r.gui, progress=r.progress, out_dir=prep.out_dir, trace_format=r.trace_format,
                      run_config=run_config(prep), bus_params=r.bus_params, fuel_accounting=prep.accounting,
                      begin_s=r.begin_s, sumo_args=r.sumo_args, sumo_outputs=r.sumo_outputs,
                      sumo_output_format=r.sumo_output_format, sumo_warnings=r.sumo_warnings, network=r.network,
                      workers=r.workers, **extra)


def run_one(request: RunRequest, before_start: Callable[[PreparedRun], None] | None = None,
            **extra) -> RunResult:
    """Prepare, call ``before_start(prepared)``, simulate (``cosim.driver.run_simulation`` with
    ``run_options(prepared, **extra)``), then drop an earlier run's files this run did not write
    again."""
    from ..cosim.driver import run_simulation

    prep = prepare(request)
    if before_start is not None:
        before_start(prep)
    fresh = prep.out_dir is not None and not Path(prep.out_dir).exists()
    try:
        sim = run_simulation(prep.scenario, prep.factory, run_options(prep, **extra))
    except BaseException:   # an interrupted or failed run leaves no half-written network tripinfo
        from ..cosim.sumo_command import drop_network_file

        drop_network_file(prep.out_dir)
        if fresh and Path(prep.out_dir).is_dir() and not any(Path(prep.out_dir).iterdir()):
            Path(prep.out_dir).rmdir()   # nor the empty folder SUMO's outputs needed
        raise
    drop_stale(prep.out_dir, sim.files)
    return RunResult(prep, sim)


def drop_stale(out: Path, written: dict) -> None:
    """A rerun replaces the earlier run: its files this run did not write again go, and so do its
    figures (``--plot`` draws them anew)."""
    names = {Path(p).name for p in written.values()} | set(written)
    for name in RUN_FILES:
        p = out / name
        if name not in names and p.is_file():
            p.unlink()
    plots = out / "plots"
    if plots.is_dir() and all(f.is_dir() or f.suffix == ".png" for f in plots.rglob("*")):
        shutil.rmtree(plots, ignore_errors=True)
