"""Backward quasi-static (QSS) fuel evaluation: speed, acceleration, grade → fuel.

Per step: demand F = m_eq·a + F_r + F_g + F_a (exact ½ρAc_w v²); F > 0 is traction, F < 0 brake.
Rules (see docs/deviations.md, "Vehicle and engine model"):

- engine off → 0 g/s (a positive traction demand with the engine off is counted infeasible).
- standstill (v ≈ 0 and a ≤ 0) → no rolling resistance; brakes hold any grade; engine on burns
  the idle fuel (map at idle speed, zero torque).
- engine on, F ≤ 0 while moving (coasting/braking) → the engine stays in the gear the rule
  picks at zero torque (lowest feasible engine speed) and burns that speed's zero-torque fuel.
  No overrun fuel cut-off is modeled; below the launch speed this is the idle fuel.
- engine on, F > 0 → best-efficiency gear (launch slip in 1st gear, see ``gearbox``), fuel from
  the map at that speed and torque.
- a demand no gear can deliver (or a brake force above ``max_brake_force_N``) is counted in
  ``infeasible`` and its fuel is evaluated at the full-load limit of the gear with the most
  traction — not dropped.

``step_fuel`` (one step, scalar, used by the co-simulation each control step) and
``evaluate_trace`` (vectorized) share the same numpy core. No CVXPY here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .gearbox import best_gear, full_load_point
from .model import BusModel
from .resistance import aero_force_N, grade_force_N, rolling_force_N

#: below this speed (m/s) and with a ≤ STANDSTILL_ACCEL_MPS2 the bus is at standstill
STANDSTILL_MPS = 0.05
#: accelerations up to this (m/s²) at standstill speed are numerical noise of a standing bus
#: (SUMO reports e.g. v = 5e-15 m/s, a = ±1e-15 m/s²), not a launch: over a 0.2 s step it is
#: 2e-4 m/s. With a ≤ 0 alone, the sign of that noise decided between idle fuel and the
#: rolling resistance as traction (+17 % fuel rate) on 720 standing steps of a corridor run.
STANDSTILL_ACCEL_MPS2 = 1e-3
#: accelerations beyond these bounds are not a bus (measurement glitch or unit error)
MAX_ACCEL_MPS2 = 6.0
MIN_ACCEL_MPS2 = -10.0


@dataclass(frozen=True)
class StepFuel:
    fuel_g_s: float
    gear: int  # 0-based; −1 at standstill or with the engine off
    traction_N: float
    brake_N: float
    engine_speed_rad_s: float
    torque_Nm: float
    feasible: bool


@dataclass(frozen=True)
class TraceFuel:
    """Per-step arrays (step k covers time_s[k] .. time_s[k+1]) and totals."""

    time_s: np.ndarray
    dt_s: np.ndarray
    speed_mps: np.ndarray  # mean speed of the step
    accel_mps2: np.ndarray
    grade_rad: np.ndarray
    engine_on: np.ndarray
    traction_N: np.ndarray
    brake_N: np.ndarray
    gear: np.ndarray
    engine_speed_rad_s: np.ndarray
    torque_Nm: np.ndarray
    fuel_g_s: np.ndarray
    feasible: np.ndarray
    standstill: np.ndarray
    fuel_g: float
    distance_km: float
    duration_s: float
    fuel_l_per_100km: float  # nan when the distance is 0
    idle_fuel_g: float
    infeasible_steps: int
    fuel_density_g_per_L: float
    reference_map: str

    def totals(self) -> dict:
        l100 = self.fuel_l_per_100km
        return {
            "distance_km": self.distance_km,
            "duration_s": self.duration_s,
            "fuel_g": self.fuel_g,
            "fuel_l": self.fuel_g / self.fuel_density_g_per_L,
            "fuel_l_per_100km": None if not np.isfinite(l100) else l100,
            "idle_fuel_g": self.idle_fuel_g,
            "infeasible_steps": self.infeasible_steps,
            "steps": int(self.dt_s.size),
            "reference_map": self.reference_map,
        }


def _core(model: BusModel, v, a, grade, engine_on):
    p, e = model.params, model.engine
    v = np.maximum(np.asarray(v, float), 0.0)
    a = np.asarray(a, float)
    grade = np.asarray(grade, float)
    on = np.asarray(engine_on, bool)
    v, a, grade, on = np.broadcast_arrays(v, a, grade, on)
    standstill = (v < STANDSTILL_MPS) & (a <= STANDSTILL_ACCEL_MPS2)
    demand = (p.equivalent_mass_kg * a + rolling_force_N(p, grade) + grade_force_N(p, grade) + aero_force_N(p, v))
    demand = np.where(standstill, 0.0, demand)
    traction = np.maximum(demand, 0.0)
    # at standstill the brakes hold the bus on any grade
    brake = np.where(standstill, np.abs(grade_force_N(p, grade)), np.maximum(-demand, 0.0))
    g, op = best_gear(p, e, v, traction)
    gi = np.clip(g, 0, None)
    take = lambda arr: np.take_along_axis(arr, gi[None], axis=0)[0]  # noqa: E731
    w = take(op.speed_rad_s)
    T = take(op.torque_Nm)
    fuel = take(op.fuel_g_s)
    ok = g >= 0
    # undeliverable traction → full-load limit of the strongest gear
    if not np.all(ok):
        gf, wf, Tf, _ = full_load_point(p, e, v)
        g = np.where(ok, g, gf)
        w = np.where(ok, w, wf)
        T = np.where(ok, T, Tf)
        fuel = np.where(ok, fuel, np.asarray(e.fuel_rate_g_s(wf, Tf)))
    # standstill: idle
    g = np.where(standstill, -1, g)
    w = np.where(standstill, e.idle_speed_rad_s, w)
    T = np.where(standstill, 0.0, T)
    fuel = np.where(standstill, e.idle_fuel_g_s, fuel)
    # engine off
    feasible = ok & (brake <= p.max_brake_force_N) & (on | (traction <= 0.0))
    fuel = np.where(on, fuel, 0.0)
    g = np.where(on, g, -1)
    w = np.where(on, w, 0.0)
    T = np.where(on, T, 0.0)
    return dict(traction=traction, brake=brake, gear=g.astype(int), w=w, T=T, fuel=fuel,
                feasible=feasible, standstill=standstill)


# --- fuel accounting: one engine-stop policy for every vehicle ---------------------------------
START_STOP_POLICIES = ("off", "on")
#: Default delay [s] after which a standing vehicle's engine stops with ``start_stop="on"``
#: (production stop-start systems shut down within 1-3 s of a braked standstill; 3 s keeps
#: queue creep from counting as a stop).
DEFAULT_START_STOP_DELAY_S = 3.0
#: A restart costs the fuel of this many seconds of idling: US DOE Vehicle Technologies Office,
#: Fact of the Week #1239 (2022), after Argonne National Laboratory (2013), "Which Is Greener:
#: Idle, or Stop and Restart?" -- idling longer than about 10 s uses more fuel than a restart.
RESTART_IDLE_EQUIVALENT_S = 10.0
#: An engine-off row whose trace needs less traction than this [N] is a glide: the difference
#: between the MPC's model and this exact evaluation (0.1 N typical; 50 N is 0.003 m/s² for the
#: bus), not a step that needed the engine
ENGINE_OFF_TRACTION_TOL_N = 50.0


@dataclass(frozen=True)
class FuelAccounting:
    """How a speed trace and its engine commands become fuel, the same for every vehicle.

    - ``start_stop="off"`` (paper-literal): an engine that is on idles while the vehicle stands;
      a vehicle that comes to a standstill with its engine off restarts it (the paper's model
      applies rolling resistance at v = 0, so standing needs the engine on).
    - ``start_stop="on"``: every vehicle's engine stops after standing ``start_stop_delay_s``
      (an engine that arrives off stays off) and restarts when the vehicle moves off.
    - Every restart (off -> on) costs ``restart_fuel_g``, whatever caused it (a stop-start restart
      or the end of a glide). None = the policy's default: 0 with ``"off"`` (the paper's QSS
      model counts no restart fuel), ``RESTART_IDLE_EQUIVALENT_S`` of the engine's idle fuel with
      ``"on"``.
    - ``fuel_cutoff_above_rpm``: overrun fuel cut-off -- no fuel while the vehicle moves with
      the engine on, no traction demanded, and the engine (in the gear the gearbox rule picks)
      above this speed; None = no cut-off (the paper's QSS model).
    - While moving, an engine commanded off although the trace needs traction is counted
      (``engine_off_traction``) and burns fuel as if on: the trace could not be driven otherwise.
    """

    start_stop: str = "off"
    start_stop_delay_s: float = DEFAULT_START_STOP_DELAY_S
    restart_fuel_g: float | None = None
    fuel_cutoff_above_rpm: float | None = None

    def __post_init__(self):
        if self.start_stop not in START_STOP_POLICIES:
            raise InputError(f"start_stop must be one of {', '.join(START_STOP_POLICIES)}, got {self.start_stop!r}")
        if not _finite_in(self.start_stop_delay_s, 0.0, 600.0):
            raise InputError(f"start_stop_delay_s must be in [0, 600] s, got {self.start_stop_delay_s!r}")
        if self.restart_fuel_g is not None and not _finite_in(self.restart_fuel_g, 0.0, 100.0):
            raise InputError(f"restart_fuel_g must be in [0, 100] g, got {self.restart_fuel_g!r}")
        if self.fuel_cutoff_above_rpm is not None and not _finite_in(self.fuel_cutoff_above_rpm, 0.0, 10000.0):
            raise InputError(f"fuel_cutoff_above_rpm must be in [0, 10000] rpm or none, got {self.fuel_cutoff_above_rpm!r}")

    def restart_g(self, model: BusModel) -> float:
        if self.restart_fuel_g is not None:
            return float(self.restart_fuel_g)
        if self.start_stop == "off":
            return 0.0
        return RESTART_IDLE_EQUIVALENT_S * float(model.engine.idle_fuel_g_s)

    def to_dict(self, model: BusModel | None = None) -> dict:
        """The settings as recorded in a summary (the restart fuel resolved when a model is given)."""
        out = {"start_stop": self.start_stop, "start_stop_delay_s": self.start_stop_delay_s,
               "restart_fuel_g": self.restart_fuel_g, "fuel_cutoff_above_rpm": self.fuel_cutoff_above_rpm,
               "fuel_cutoff": "none" if self.fuel_cutoff_above_rpm is None else f"above {self.fuel_cutoff_above_rpm:g} rpm"}
        if model is not None:
            out["restart_fuel_g_resolved"] = self.restart_g(model)
        return out

    @classmethod
    def from_dict(cls, d: dict | None) -> "FuelAccounting":
        d = dict(d or {})
        keys = {"start_stop", "start_stop_delay_s", "restart_fuel_g", "fuel_cutoff_above_rpm"}
        return cls(**{k: v for k, v in d.items() if k in keys})


def _finite_in(x, lo: float, hi: float) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) and lo <= x <= hi


def account_rows(model: BusModel, dt_s: float, v_mps, a_mps2, grade_rad, engine_cmd,
                 accounting: FuelAccounting | None = None) -> dict[str, np.ndarray]:
    """Fuel of ONE vehicle's rows (time order, step ``dt_s``) under ``accounting``.

    Returns per-row arrays: ``fuel_g_s`` (restart fuel included on the restart row, so
    Σ fuel_g_s·dt is the total), ``fuel_allon_g_s`` (the same rows with the engine on throughout,
    no restarts: the speed profile's own fuel), ``engine_on`` (the engine state after the policy),
    ``restart`` and ``engine_off_traction`` (bool), ``standstill``, ``gear``, ``traction``, ``brake``,
    ``beyond_engine`` (bool: moving, and the traction or braking asked is more than the bus can
    deliver; such a row is charged at the full-load limit, ``_core``).
    """
    acc = accounting or FuelAccounting()
    v = np.maximum(np.asarray(v_mps, float), 0.0)
    n = v.size
    cmd = np.asarray(engine_cmd, bool).reshape(n)
    r = _core(model, v, a_mps2, grade_rad, np.ones(n, bool))
    still, traction = r["standstill"], r["traction"]
    on = np.empty(n, bool)
    restart = np.zeros(n, bool)
    off_traction = (~cmd) & (~still) & (traction > ENGINE_OFF_TRACTION_TOL_N)
    prev, stood = True, 0.0   # an engine runs at departure
    for k in range(n):
        if still[k]:
            stood += dt_s
            now = True if acc.start_stop == "off" else (prev and stood <= acc.start_stop_delay_s + 1e-9)
        else:
            stood = 0.0
            now = bool(cmd[k] or traction[k] > ENGINE_OFF_TRACTION_TOL_N)
        restart[k] = now and not prev
        on[k] = prev = now
    fuel_allon = np.asarray(r["fuel"], float).copy()
    if acc.fuel_cutoff_above_rpm is not None:
        cut = (~still) & (traction <= 0.0) & (r["w"] * 30.0 / np.pi > acc.fuel_cutoff_above_rpm)
        fuel_allon = np.where(cut, 0.0, fuel_allon)
    fuel = np.where(on, fuel_allon, 0.0) + restart * (acc.restart_g(model) / dt_s)
    return {"fuel_g_s": fuel, "fuel_allon_g_s": fuel_allon, "engine_on": on, "restart": restart,
            "engine_off_traction": off_traction, "standstill": still,
            "gear": np.where(on, r["gear"], -1).astype(int), "traction": traction, "brake": r["brake"],
            "beyond_engine": (~still) & (~np.asarray(r["feasible"], bool))}


def fuel_parts(dt_s: float, fuel_g_s, fuel_allon_g_s, engine_on, standstill, restart,
               restart_fuel_g: float) -> dict[str, float]:
    """Split ONE vehicle's accounted fuel (rows of ``account_rows``) into the parts that a
    savings decomposition compares (g):

    ``allon_g`` the speed profile with the engine on throughout; ``standstill_engine_off_g`` and
    ``moving_engine_off_g`` the fuel that profile would burn on the rows where the engine is off
    (standing / moving), the latter split into ``glide_g`` (an engine-off spell that ends
    moving: pulse and glide) and ``coast_to_stop_g`` (one that ends at a standstill);
    ``restart_g`` the restarts. fuel = allon − standstill_engine_off − moving_engine_off +
    restart (exactly, up to rounding), also returned as ``fuel_g``.
    """
    f = np.asarray(fuel_allon_g_s, float) * dt_s
    on = np.asarray(engine_on, bool)
    still = np.asarray(standstill, bool)
    n = on.size
    off_moving = (~on) & (~still)
    glide = np.zeros(n, bool)
    k = 0
    while k < n:
        if off_moving[k]:
            j = k
            while j + 1 < n and off_moving[j + 1]:
                j += 1
            ends_moving = j + 1 < n and not still[j + 1]
            glide[k:j + 1] = ends_moving
            k = j + 1
        else:
            k += 1
    restarts = int(np.asarray(restart, bool).sum())
    return {"fuel_g": float(np.nansum(np.asarray(fuel_g_s, float)) * dt_s), "allon_g": float(np.nansum(f)),
            "standstill_engine_off_g": float(np.nansum(f[(~on) & still])),
            "moving_engine_off_g": float(np.nansum(f[off_moving])),
            "glide_g": float(np.nansum(f[off_moving & glide])),
            "coast_to_stop_g": float(np.nansum(f[off_moving & ~glide])),
            "restart_g": restarts * float(restart_fuel_g), "restarts": restarts}


def step_fuel(model: BusModel, v_mps: float, a_mps2: float, grade_rad: float = 0.0, engine_on: bool = True) -> StepFuel:
    """Fuel rate and operating point for one step (instantaneous speed and acceleration)."""
    r = _core(model, float(v_mps), float(a_mps2), float(grade_rad), bool(engine_on))
    return StepFuel(
        fuel_g_s=float(r["fuel"]),
        gear=int(r["gear"]),
        traction_N=float(r["traction"]),
        brake_N=float(r["brake"]),
        engine_speed_rad_s=float(r["w"]),
        torque_Nm=float(r["T"]),
        feasible=bool(r["feasible"]),
    )


def _as_1d(name: str, x, n: int | None = None) -> np.ndarray:
    try:
        arr = np.asarray(x, dtype=float).ravel()
    except (TypeError, ValueError):
        raise InputError(f"{name} must be numbers") from None
    if n is not None and arr.size != n:
        raise InputError(f"{name} has {arr.size} values, expected {n}")
    if not np.all(np.isfinite(arr)):
        k = int(np.flatnonzero(~np.isfinite(arr))[0])
        raise InputError(f"{name} has a missing or non-finite value at row {k + 1}")
    return arr


def evaluate_trace(model: BusModel, time_s, speed_mps, grade_rad=None, engine_on=None) -> TraceFuel:
    """Fuel of a speed trace. Step k uses the mean speed and the mean acceleration of
    [t_k, t_k+1], the grade and the engine state at t_k; distance is the trapezoid integral."""
    t = _as_1d("time_s", time_s)
    n = t.size
    if n < 2:
        raise InputError(f"a speed trace needs at least 2 samples, got {n}")
    v = _as_1d("speed_mps", speed_mps, n)
    if np.any(v < 0):
        k = int(np.flatnonzero(v < 0)[0])
        raise InputError(f"speed_mps is negative ({v[k]:g}) at row {k + 1}")
    dt = np.diff(t)
    if np.any(dt <= 0):
        k = int(np.flatnonzero(dt <= 0)[0])
        raise InputError(f"time_s is not strictly increasing at row {k + 2} ({t[k]:g} -> {t[k + 1]:g})")
    grade = np.zeros(n) if grade_rad is None else _as_1d("grade_rad", grade_rad, n)
    if np.any(np.abs(grade) > 0.35):
        k = int(np.flatnonzero(np.abs(grade) > 0.35)[0])
        raise InputError(f"grade {grade[k]:g} rad at row {k + 1} is beyond any road (|grade| > 0.35 rad)")
    on = np.ones(n, bool) if engine_on is None else np.asarray(engine_on, bool).ravel()
    if on.size != n:
        raise InputError(f"engine_on has {on.size} values, expected {n}")
    a = np.diff(v) / dt
    bad = (a > MAX_ACCEL_MPS2) | (a < MIN_ACCEL_MPS2)
    if np.any(bad):
        k = int(np.flatnonzero(bad)[0])
        raise InputError(f"impossible acceleration {a[k]:.2f} m/s² between rows {k + 1} and {k + 2} "
                         f"(allowed {MIN_ACCEL_MPS2:g} .. {MAX_ACCEL_MPS2:g}); check units (m/s) and time stamps (s)")
    vm = 0.5 * (v[1:] + v[:-1])
    r = _core(model, vm, a, grade[:-1], on[:-1])
    fuel_g = float(np.sum(r["fuel"] * dt))
    dist_km = float(np.sum(vm * dt)) / 1e3
    dens = model.engine.fuel_density_g_per_L
    l100 = fuel_g / dens / dist_km * 100.0 if dist_km > 0 else float("nan")
    idle_g = float(np.sum(np.where(r["standstill"], r["fuel"], 0.0) * dt))
    return TraceFuel(
        time_s=t[:-1], dt_s=dt, speed_mps=vm, accel_mps2=a, grade_rad=grade[:-1], engine_on=on[:-1],
        traction_N=r["traction"], brake_N=r["brake"], gear=r["gear"], engine_speed_rad_s=r["w"],
        torque_Nm=r["T"], fuel_g_s=r["fuel"], feasible=r["feasible"], standstill=r["standstill"],
        fuel_g=fuel_g, distance_km=dist_km, duration_s=float(t[-1] - t[0]), fuel_l_per_100km=l100,
        idle_fuel_g=idle_g, infeasible_steps=int(np.sum(~r["feasible"])),
        fuel_density_g_per_L=dens, reference_map=model.engine.source,
    )


# --- cycle CSV -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Cycle:
    time_s: np.ndarray
    speed_mps: np.ndarray
    grade_rad: np.ndarray | None
    source: str


def _grade_to_rad(name: str, values: np.ndarray) -> np.ndarray:
    """Grade column units by name: *_rad → rad, *_deg → degrees, *_percent/*_pct → %, else a
    fraction rise/run (e.g. ``grade_decimal``)."""
    low = name.lower()
    if low.endswith("_rad"):
        return values
    if low.endswith("_deg"):
        return np.radians(values)
    if low.endswith(("_percent", "_pct", "%")):
        return np.arctan(values / 100.0)
    return np.arctan(values)


def parse_cycle_csv(text: str, grade_column: str | None = None, source: str = "cycle") -> Cycle:
    """Parse a speed-trace CSV (``time_s, speed_mps`` [, grade]); '#' lines are comments.

    Raises InputError (one line) for anything that is not a usable trace; never another error.
    """
    import csv
    import io

    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if not lines:
        raise InputError(f"{source}: no header and no data (only comments or empty)")
    try:
        rows = list(csv.reader(io.StringIO("\n".join(lines))))
    except csv.Error as exc:
        raise InputError(f"{source}: not a CSV file ({exc})") from None
    header = [h.strip() for h in rows[0]]
    need = ["time_s", "speed_mps"] + ([grade_column] if grade_column else [])
    idx = {}
    for name in need:
        if name not in header:
            raise InputError(f"{source}: no column {name!r} (columns: {', '.join(repr(str(h)) for h in header)[:200]})")
        idx[name] = header.index(name)
    data = {name: [] for name in need}
    for lineno, row in enumerate(rows[1:], start=2):
        for name in need:
            j = idx[name]
            cell = row[j].strip() if j < len(row) else ""
            try:
                x = float(cell)
            except ValueError:
                raise InputError(f"{source}: data row {lineno - 1}: {name}={cell[:30]!r} is not a number") from None
            if not np.isfinite(x):
                raise InputError(f"{source}: data row {lineno - 1}: {name} is {cell[:30]!r} (missing or non-finite)")
            data[name].append(x)
    t = np.array(data["time_s"], float)
    if t.size < 2:
        raise InputError(f"{source}: needs at least 2 data rows, has {t.size}")
    v = np.array(data["speed_mps"], float)
    if np.any(v < 0):
        k = int(np.flatnonzero(v < 0)[0])
        raise InputError(f"{source}: data row {k + 1}: negative speed {v[k]:g} m/s")
    dt = np.diff(t)
    if np.any(dt <= 0):
        k = int(np.flatnonzero(dt <= 0)[0])
        raise InputError(f"{source}: data row {k + 2}: time_s does not increase ({t[k]:g} -> {t[k + 1]:g})")
    if v.max() > 60.0:
        raise InputError(f"{source}: speed {v.max():g} m/s is not a bus speed (km/h instead of m/s?)")
    grade = None
    if grade_column:
        grade = _grade_to_rad(grade_column, np.array(data[grade_column], float))
    return Cycle(t, v, grade, source)


def read_cycle_csv(path, grade_column: str | None = None) -> Cycle:
    from pathlib import Path

    path = Path(path)
    if not path.is_file():
        raise InputError(f"cycle file not found: {path}")
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text CSV file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read ({exc.strerror})") from None
    return parse_cycle_csv(text, grade_column, str(path))


def evaluate_cycle(model: BusModel, cycle: Cycle, engine_on=None) -> TraceFuel:
    """``evaluate_trace`` for a parsed cycle; InputErrors name the cycle file."""
    try:
        return evaluate_trace(model, cycle.time_s, cycle.speed_mps, cycle.grade_rad, engine_on)
    except InputError as exc:
        raise InputError(f"{cycle.source}: {exc}") from None
