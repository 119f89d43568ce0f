"""MPC settings as one validated dataclass: horizon, weights, gaps, limits, solver choice.

Units: weights act on the *scaled* problem (forces kN, power kW, cost kJ, distances m,
speeds m/s). One set of weights serves every scenario (documented in docs/deviations.md).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from .. import spat
from ..errors import InputError
from .solver_options import SolverOptions

FORMULATIONS = ("hmpc", "baseline")
PREDICTIONS = ("pmpc", "ftmpc", "constant-accel")


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


@dataclass(frozen=True)
class Weights:
    """Cost weights ζ1..ζ6 of paper eq. 7/8/9 (scaled units, cost in kJ)."""

    brake_kN2: float = 0.2          # ζ1 · F_b² : braking wastes kinetic energy
    switch: float = 8.0             # ζ2 · ε1² : engine on/off switching (kJ per switch)
    traction_rate_kN2: float = 2.0  # ζ3 · ε2² : traction change above ΔF_t,max per step
    gap_m2: float = 1.0             # ζ4 · ε3² : gap above the desired d_c (following only)
    stop_line_m2: float = 0.5       # ζ5 · ε4² : distance to the stop line (stop active only; scaled
                                    # down as (15 m / s0)² beyond 15 m, see controller)
    speed_ref_mps2: float = 3.0     # ζ6 · (v − v_ref)² : green-wave tracking (free driving only)

    def __post_init__(self):
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if not _is_number(value):
                raise InputError(f"weight {f.name} must be a number, got {value!r}")
            if not (value >= 0.0) or value != value or value == float("inf"):
                raise InputError(f"weight {f.name} must be a finite number >= 0, got {value}")


@dataclass(frozen=True)
class MPCSettings:
    """Everything that defines one controller instance.

    Gaps follow paper eq. 6: d_s = d_min + h_s v (hard), d_c = d_max + h_c v (soft).
    """

    formulation: str = "hmpc"
    horizon: int = 8
    dt_s: float = 0.2
    prediction: str = "pmpc"
    weights: Weights = field(default_factory=Weights)
    d_min_m: float = 4.0            # standstill safe gap
    h_s_s: float = 1.0              # safe time headway
    d_max_m: float = 10.0           # desired-gap offset
    h_c_s: float = 2.0              # desired time headway
    sensor_range_m: float = 100.0   # paper: follow while the leader is within 100 m
    delta_ft_max_N: float = 1500.0  # ΔF_t,max per step (comfort)
    max_brake_decel_mps2: float = 3.0   # brake limit F_b,max / m_eq
    max_accel_mps2: float = 1.0         # the bus vType's accel (SUMO caps launches there; comfort)
    comfort_decel_mps2: float = 1.5     # planned stops, terminal "can still stop" (the amber rule: spat.COMFORT_DECEL_MPS2)
    stop_line_margin_m: float = 0.3     # aim the front this far before a red stop line
    stop_tolerance_m: float = 0.5       # d_m of eq. 8: "close to the line"
    dwell_s: float = 10.0               # bus-stop dwell (paper s_t)
    set_speed_mps: float | None = None  # driver's set speed; None = the speed limit
    green_wave_min_speed_mps: float = spat.DEFAULT_V_MIN_MPS  # 4 m/s
    green_wave_choice: str = "fastest"  # spat.GREEN_WAVE_CHOICES; "slowest" = the paper's v_ref,min
    #: the gear of each horizon step: "light-load" = the rule's gear at the predicted speed (our
    #: reading of the paper); "kickdown" = a lower gear where the previous plan asked its gear's
    #: full traction (``BusModel.kickdown_gears``; faster launches, more fuel: docs/studies.md)
    gear_prediction: str = "light-load"
    #: the green wave plans to cross a light at least this long before its green ends (amber or
    #: red); spat.DEFAULT_MARGIN_S
    green_wave_margin_s: float = spat.DEFAULT_MARGIN_S
    #: the HMPC's traffic-light information: "full" SPaT (future phases, green wave) or "current"
    #: (only the current phase of the next light, as the baseline: the SPaT ablation)
    spat: str = "full"
    solver: str = "default"             # "default" = fastest exact path installed
    # Solve mode. Default: deterministic (no solver looks at the clock; the same command gives the
    # same numbers on any machine and load). Real-time mode on request: ``realtime`` = the main
    # solve of a step gets the budget 0.85·ΔT, ``solver_time_limit_ms`` = that budget in ms (also
    # real-time); a search that runs out returns its best plan with status ``limit``.
    solver_time_limit_ms: float | None = None
    realtime: bool = False
    solver_options: SolverOptions = field(default_factory=SolverOptions)  # numerics of DAQP_BNB
    aero: str = "fitted"                # "fitted" or "paper" linearization
    stop_lookahead_m: float = 300.0     # plan stops (lights, bus stops) within this distance
    max_speed_mps: float = 20.0         # bus top speed cap on top of the speed limits
    #: engine-stop policy, the same as the run's fuel accounting (``bus.fuel.FuelAccounting``):
    #: "off" (paper-literal) keeps the paper's rolling/uphill resistance at v = 0, so standing
    #: needs the engine on, and idles through a bus-stop dwell; "on" lets a standing bus's
    #: engine stop (brakes hold it; the resistance of standing steps is clamped to <= 0)
    start_stop: str = "off"
    #: fuel of one engine restart [g], the fuel accounting's (``bus.fuel.FuelAccounting``); None:
    #: the policy's default (off: 0, as the paper; on: 10 s of idle fuel). The HMPC prices it: each switch costs
    #: ζ2 + (restart fuel energy)/2 (a glide is two switches and one restart)
    restart_fuel_g: float | None = None

    def __post_init__(self):
        # types first (values come from TOML [controller] tables): a wrong type is bad input
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            kind = str(f.type)
            if kind == "str" and not isinstance(value, str):
                raise InputError(f"controller setting {f.name} must be a string, got {value!r}")
            if kind == "int" and (not isinstance(value, int) or isinstance(value, bool)):
                raise InputError(f"controller setting {f.name} must be an integer, got {value!r}")
            if kind.startswith("float") and not (_is_number(value) or (value is None and "None" in kind)):
                raise InputError(f"controller setting {f.name} must be a number, got {value!r}")
        if not isinstance(self.weights, Weights):
            raise InputError(f"controller setting weights must be a table of weights, got {self.weights!r}")
        if not isinstance(self.realtime, bool):
            raise InputError(f"controller setting realtime must be true or false, got {self.realtime!r}")
        if not isinstance(self.solver_options, SolverOptions):
            raise InputError(f"controller setting solver_options must be a table of solver options, "
                             f"got {self.solver_options!r}")
        if self.formulation not in FORMULATIONS:
            raise InputError(f"unknown formulation {self.formulation!r}; choose from {', '.join(FORMULATIONS)}")
        if self.prediction not in PREDICTIONS:
            raise InputError(f"unknown prediction {self.prediction!r}; choose from {', '.join(PREDICTIONS)}")
        if not isinstance(self.horizon, int) or not 2 <= self.horizon <= 60:
            raise InputError(f"horizon must be an integer in [2, 60], got {self.horizon!r}")
        if not 0.01 <= self.dt_s <= 2.0:
            raise InputError(f"dt_s must be in [0.01, 2] s, got {self.dt_s}")
        positive = ("d_min_m", "sensor_range_m", "max_speed_mps", "delta_ft_max_N", "max_brake_decel_mps2",
                    "comfort_decel_mps2", "stop_tolerance_m")
        for name in positive:
            value = getattr(self, name)
            if not (value > 0.0) or value == float("inf"):
                raise InputError(f"{name} must be positive and finite, got {value}")
        for name in ("h_s_s", "h_c_s", "d_max_m", "dwell_s", "stop_line_margin_m", "green_wave_min_speed_mps"):
            value = getattr(self, name)
            if not (value >= 0.0) or value == float("inf"):
                raise InputError(f"{name} must be >= 0 and finite, got {value}")
        if self.d_max_m + 1e-9 < self.d_min_m or self.h_c_s + 1e-9 < self.h_s_s:
            raise InputError("the desired gap (d_max, h_c) must not be below the safe gap (d_min, h_s)")
        if not 0.0 <= self.green_wave_margin_s <= 10.0:
            raise InputError(f"green_wave_margin_s must be in [0, 10] s, got {self.green_wave_margin_s}")
        if self.comfort_decel_mps2 > self.max_brake_decel_mps2:
            raise InputError("comfort_decel_mps2 must not exceed max_brake_decel_mps2")
        if self.solver_time_limit_ms is not None and not 0.1 <= self.solver_time_limit_ms <= 600_000:
            raise InputError(f"solver time limit must be in [0.1, 600000] ms, got {self.solver_time_limit_ms}")
        if self.set_speed_mps is not None and not 0.5 <= self.set_speed_mps <= 40:
            raise InputError(f"set_speed_mps must be in [0.5, 40], got {self.set_speed_mps}")
        if self.restart_fuel_g is not None and not 0.0 <= self.restart_fuel_g <= 100.0:
            raise InputError(f"restart_fuel_g must be in [0, 100] g, got {self.restart_fuel_g}")
        for name, choices in (("spat", ("full", "current")), ("green_wave_choice", ("fastest", "slowest")),
                              ("start_stop", ("off", "on")), ("aero", ("fitted", "paper")),
                              ("gear_prediction", ("light-load", "kickdown"))):
            value = getattr(self, name)
            if value not in choices:
                raise InputError(f"{name} must be {' or '.join(repr(c) for c in choices)}, got {value!r}")

    def replace(self, **changes) -> "MPCSettings":
        """A copy with some fields changed (validated again); ``weights`` may be a dict."""
        if isinstance(changes.get("weights"), dict):
            bad = set(changes["weights"]) - {f.name for f in dataclasses.fields(Weights)}
            if bad:
                raise InputError(f"unknown weight(s): {', '.join(sorted(map(str, bad)))} "
                                 f"(allowed: {', '.join(f.name for f in dataclasses.fields(Weights))})")
            changes["weights"] = dataclasses.replace(self.weights, **changes["weights"])
        if isinstance(changes.get("solver_options"), dict):
            names = {f.name for f in dataclasses.fields(SolverOptions)}
            bad = set(changes["solver_options"]) - names
            if bad:
                raise InputError(f"unknown solver option(s): {', '.join(sorted(map(str, bad)))} "
                                 f"(allowed: {', '.join(sorted(names))})")
            changes["solver_options"] = dataclasses.replace(self.solver_options, **changes["solver_options"])
        unknown = set(changes) - {f.name for f in dataclasses.fields(self)}
        if unknown:
            raise InputError(f"unknown controller setting(s): {', '.join(sorted(unknown))}")
        return dataclasses.replace(self, **changes)

    @property
    def solver_mode(self) -> str:
        """"deterministic" (default: no wall-clock decision) or "realtime" (a time budget per step)."""
        return "realtime" if self.realtime or self.solver_time_limit_ms is not None else "deterministic"

    def to_dict(self) -> dict:
        """All fields (``solver_options`` as a table) and the derived ``solver_mode``."""
        return {**dataclasses.asdict(self), "solver_mode": self.solver_mode}


#: Driving styles (``sumo-eacc run/compare --drive``): MPCSettings overrides on top of the
#: scenario's [controller] block. "eco" is the default HMPC (our reading of the paper).
#: "punctual" drives for SUMO's driver's trip time at the price of fuel: planned stops at
#: 2.5 m/s² (the brake limit is 3, SUMO's driver brakes at 3.5; at 3.0 the stop rows had no
#: slack: 17 fallback steps on city_grid against 2, same trip times), ten times the
#: speed-tracking weight ζ6, kickdown launches and green-wave arrivals down to 0.5 s before the
#: amber (docs/studies.md, *Trip time over the phase of the lights*; issue 15 item 5).
DRIVE_STYLES = {
    "eco": {},
    "punctual": {"comfort_decel_mps2": 2.5, "weights": {"speed_ref_mps2": 30.0},
                 "gear_prediction": "kickdown", "green_wave_margin_s": 0.5},
}


def drive_style_name(drive: str) -> str:
    """The style's name (case-insensitive, as the controller names), or an input error."""
    name = str(drive).strip().lower()
    if name not in DRIVE_STYLES:
        raise InputError(f"--drive must be {' or '.join(repr(k) for k in DRIVE_STYLES)}, got {drive!r}")
    return name


def with_drive_style(overrides: dict, drive: str | None) -> dict:
    """``overrides`` with the style's settings on top (``weights`` merged key by key)."""
    if drive is None:
        return dict(overrides)
    out = dict(overrides)
    for key, value in DRIVE_STYLES[drive_style_name(drive)].items():
        if key == "weights":
            old = out.get("weights") or {}
            old = dataclasses.asdict(old) if dataclasses.is_dataclass(old) else dict(old)
            out["weights"] = {**old, **value}
        else:
            out[key] = value
    return out
