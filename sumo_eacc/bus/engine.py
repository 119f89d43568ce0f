"""The scaled bus engine (paper Sec. III-A): a fuel-rate map on a speed × torque grid.

Two builders, one class:

- :func:`scaled_advisor_map` — ADVISOR FC_CI60 (Mercedes 1.7 L OM668-family diesel, ORNL data)
  scaled with eq. (10): torque × f_T = T_max,new / T_max,ref, speed ÷ f_w = w_max,ref / w_max,new.
  Fuel flow scales with power, ṁ_new = ṁ_ref · f_T / f_w, so every normalized operating point
  keeps its efficiency (BSFC). The literal eq. (11) (T_new·w_new / (ṁ_ref·H_u)) would multiply
  efficiencies by f_T/f_w ≈ 3.5 (> 1); see docs/deviations.md.
- :func:`parametric_map` — a built-in Willans-line diesel model for the same engine, used when no
  data directory (or no FC_CI60 file) is available.

:func:`load_engine_map` picks one; ``EngineMap.source`` says which.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import config
from ..errors import InputError
from .params import RPM, BusParams

ADVISOR_LONG = "engines/om668_advisor_FC_CI60_fuel_map_long.csv"
ADVISOR_LIMITS = "engines/om668_advisor_FC_CI60_limits.csv"
ADVISOR_JSON = "engines/om668_advisor_FC_CI60.json"

SOURCE_ADVISOR = "ADVISOR FC_CI60 scaled"
SOURCE_PARAMETRIC = "built-in parametric"

#: built-in fuel properties when the map's own data are not available
DEFAULT_LHV_J_PER_G = 42_800.0  # diesel (EN 590) lower heating value, typical 42.6-43.0 MJ/kg
DEFAULT_DENSITY_G_PER_L = 835.0  # EN 590 allows 820-845 kg/m³ at 15 °C; 835 is the usual mid value
#: ADVISOR repair: at and above this reference speed the lowest three torque columns are fill
ADVISOR_FILL_FROM_RPM = 2500.0


@dataclass(eq=False)
class EngineMap:
    """Fuel-rate map of the bus engine, SI units.

    ``fuel_g_s[i, j]`` is the fuel rate at ``speed_grid_rad_s[i]`` and ``torque_grid_Nm[j]``;
    queries are bilinear and clamp to the grid. Torques above the full-load curve are not
    physical: use :meth:`max_torque_Nm`. Negative torques are treated as 0 (no engine braking
    model; no overrun fuel cut-off).
    """

    speed_grid_rad_s: np.ndarray
    torque_grid_Nm: np.ndarray
    fuel_g_s: np.ndarray
    full_load_speed_rad_s: np.ndarray
    full_load_torque_Nm: np.ndarray
    idle_speed_rad_s: float
    lhv_J_per_g: float
    fuel_density_g_per_L: float
    source: str
    reference: str = ""
    torque_scale: float = 1.0
    speed_scale: float = 1.0
    notes: tuple[str, ...] = ()
    idle_fuel_g_s: float = field(init=False)

    def __post_init__(self) -> None:
        self.speed_grid_rad_s = np.asarray(self.speed_grid_rad_s, float)
        self.torque_grid_Nm = np.asarray(self.torque_grid_Nm, float)
        self.fuel_g_s = np.asarray(self.fuel_g_s, float)
        self.full_load_speed_rad_s = np.asarray(self.full_load_speed_rad_s, float)
        self.full_load_torque_Nm = np.asarray(self.full_load_torque_Nm, float)
        if self.fuel_g_s.shape != (self.speed_grid_rad_s.size, self.torque_grid_Nm.size):
            raise InputError(f"engine map {self.source}: fuel grid shape {self.fuel_g_s.shape} does not match the axes")
        if not (np.all(np.isfinite(self.fuel_g_s)) and np.all(self.fuel_g_s >= 0)):
            raise InputError(f"engine map {self.source}: fuel rates must be finite and non-negative")
        if np.any(np.diff(self.speed_grid_rad_s) <= 0) or np.any(np.diff(self.torque_grid_Nm) <= 0):
            raise InputError(f"engine map {self.source}: grid axes must be strictly increasing")
        # running maximum of the full-load curve: lowest speed that delivers a torque (launch slip)
        fine = np.linspace(self.min_speed_rad_s, self.max_speed_rad_s, 400)
        self._fine_speed = fine
        self._fine_runmax = np.maximum.accumulate(self.max_torque_Nm(fine))
        self.idle_speed_rad_s = float(max(self.idle_speed_rad_s, self.min_speed_rad_s))
        self.idle_fuel_g_s = float(self.fuel_rate_g_s(self.idle_speed_rad_s, 0.0))

    # --- limits ---------------------------------------------------------------------------
    @property
    def min_speed_rad_s(self) -> float:
        return float(self.speed_grid_rad_s[0])

    @property
    def max_speed_rad_s(self) -> float:
        return float(min(self.speed_grid_rad_s[-1], self.full_load_speed_rad_s[-1]))

    @property
    def peak_torque_Nm(self) -> float:
        return float(self.full_load_torque_Nm.max())

    def max_torque_Nm(self, speed_rad_s):
        """Full-load torque (N·m) at an engine speed; 0 outside [min, max] speed."""
        w = np.asarray(speed_rad_s, float)
        t = np.interp(w, self.full_load_speed_rad_s, self.full_load_torque_Nm)
        inside = (w >= self.min_speed_rad_s - 1e-9) & (w <= self.max_speed_rad_s + 1e-9)
        return np.where(inside, t, 0.0)

    def max_power_kW(self) -> float:
        w = np.linspace(self.min_speed_rad_s, self.max_speed_rad_s, 2000)
        return float(np.max(w * self.max_torque_Nm(w)) / 1e3)

    def speed_for_torque_rad_s(self, torque_Nm):
        """Lowest engine speed whose full-load torque reaches ``torque_Nm`` (inf if none)."""
        t = np.asarray(torque_Nm, float)
        rm, ws = self._fine_runmax, self._fine_speed
        top = rm[-1] * (1 + 1e-6)
        k = np.clip(np.searchsorted(rm, np.minimum(t, rm[-1]), side="left"), 1, rm.size - 1)
        lo, hi = rm[k - 1], rm[k]
        with np.errstate(divide="ignore", invalid="ignore"):
            frac = np.where(hi > lo, (t - lo) / (hi - lo), 1.0)
        w = ws[k - 1] + np.clip(frac, 0.0, 1.0) * (ws[k] - ws[k - 1])
        w = np.where(t <= rm[0], ws[0], w)
        return np.where(t <= top, w, np.inf)

    # --- fuel --------------------------------------------------------------------------------
    def fuel_rate_g_s(self, speed_rad_s, torque_Nm):
        """Fuel rate (g/s), bilinear in the grid, clamped to it; negative torque counts as 0."""
        ws, ts = self.speed_grid_rad_s, self.torque_grid_Nm
        w = np.clip(np.asarray(speed_rad_s, float), ws[0], ws[-1])
        t = np.clip(np.asarray(torque_Nm, float), ts[0], ts[-1])
        i = np.clip(np.searchsorted(ws, w, side="right") - 1, 0, ws.size - 2)
        j = np.clip(np.searchsorted(ts, t, side="right") - 1, 0, ts.size - 2)
        fw = (w - ws[i]) / (ws[i + 1] - ws[i])
        ft = (t - ts[j]) / (ts[j + 1] - ts[j])
        f = self.fuel_g_s
        out = (f[i, j] * (1 - fw) * (1 - ft) + f[i + 1, j] * fw * (1 - ft)
               + f[i, j + 1] * (1 - fw) * ft + f[i + 1, j + 1] * fw * ft)
        return out if out.ndim else float(out)

    def fuel_power_kW(self, speed_rad_s, torque_Nm):
        return np.asarray(self.fuel_rate_g_s(speed_rad_s, torque_Nm)) * self.lhv_J_per_g / 1e3

    def efficiency(self, speed_rad_s, torque_Nm):
        """Brake efficiency T·w / (ṁ·H_u); 0 for T ≤ 0."""
        w = np.asarray(speed_rad_s, float)
        t = np.asarray(torque_Nm, float)
        fuel_w = np.asarray(self.fuel_rate_g_s(w, t)) * self.lhv_J_per_g
        with np.errstate(divide="ignore", invalid="ignore"):
            eta = np.where((t > 0) & (fuel_w > 0), w * t / fuel_w, 0.0)
        return eta if eta.ndim else float(eta)

    def bsfc_g_per_kWh(self, speed_rad_s, torque_Nm):
        w = np.asarray(speed_rad_s, float)
        t = np.asarray(torque_Nm, float)
        with np.errstate(divide="ignore", invalid="ignore"):
            b = np.where(t > 0, np.asarray(self.fuel_rate_g_s(w, t)) * 3.6e6 / (w * t), np.nan)
        return b if b.ndim else float(b)

    def envelope_points(self, n_speed: int = 120, n_torque: int = 120):
        """A grid of (speed, torque) points with 0 < T ≤ full load, for summaries and tests."""
        w = np.linspace(self.min_speed_rad_s, self.max_speed_rad_s, n_speed)
        tm = self.max_torque_Nm(w)
        frac = np.linspace(0.0, 1.0, n_torque + 1)[1:]
        W = np.repeat(w[:, None], n_torque, axis=1)
        T = tm[:, None] * frac[None, :]
        return W.ravel(), T.ravel()

    def best_bsfc(self) -> tuple[float, float, float]:
        """(min BSFC g/kWh, speed rad/s, torque N·m) inside the full-load envelope."""
        W, T = self.envelope_points()
        b = self.bsfc_g_per_kWh(W, T)
        k = int(np.nanargmin(b))
        return float(b[k]), float(W[k]), float(T[k])

    def max_efficiency(self) -> float:
        W, T = self.envelope_points()
        return float(np.max(self.efficiency(W, T)))


# ------------------------------------------------------------------------------------------
#: the smallest FC_CI60 grid the reader accepts (the low-torque repair reads torque column 3)
MIN_GRID_SPEEDS = 3
MIN_GRID_TORQUES = 4


def _read_advisor(long_path: Path, limits_path: Path, json_path: Path | None):
    try:
        with open(long_path, newline="") as fh:
            rows = [r for r in csv.DictReader(line for line in fh if not line.lstrip().startswith("#"))]
        speed = np.array([float(r["speed_rad_s"]) for r in rows])
        torque = np.array([float(r["torque_Nm"]) for r in rows])
        fuel = np.array([float(r["fuel_g_s"]) for r in rows])
        within = np.array([float(r["within_max_torque"]) for r in rows]) > 0.5
        with open(limits_path, newline="") as fh:
            lrows = [r for r in csv.DictReader(line for line in fh if not line.lstrip().startswith("#"))]
        lim_speed = np.array([float(r["speed_rad_s"]) for r in lrows])
        lim_torque = np.array([float(r["max_torque_Nm"]) for r in lrows])
    except (KeyError, ValueError, TypeError) as exc:
        raise InputError(f"engine map {long_path.parent}: malformed FC_CI60 table ({exc!s})") from None
    where = f"engine map {long_path.parent}"
    if not (np.all(np.isfinite(speed)) and np.all(np.isfinite(torque)) and np.all(np.isfinite(fuel))
            and np.all(np.isfinite(lim_speed)) and np.all(np.isfinite(lim_torque))):
        raise InputError(f"{where}: a cell of the FC_CI60 tables is not a finite number")
    ws = np.unique(speed)
    ts = np.unique(torque)
    if ws.size < MIN_GRID_SPEEDS or ts.size < MIN_GRID_TORQUES:
        raise InputError(f"{where}: the fuel map has {ws.size} speeds x {ts.size} torques; at least "
                         f"{MIN_GRID_SPEEDS} x {MIN_GRID_TORQUES} are needed")
    if lim_speed.size < 2 or np.any(np.diff(lim_speed) <= 0) or np.any(lim_torque <= 0):
        raise InputError(f"{where}: the full-load table needs at least 2 rows of increasing speed "
                         "and positive torque")
    if np.any(fuel < 0) or ws[0] < 0 or ts[0] < 0:
        raise InputError(f"{where}: negative speed, torque or fuel in the fuel map")
    if ws.size * ts.size != speed.size:
        raise InputError(f"engine map {long_path}: not a full speed x torque grid")
    grid = np.full((ws.size, ts.size), np.nan)
    inside = np.zeros((ws.size, ts.size), bool)
    i = np.searchsorted(ws, speed)
    j = np.searchsorted(ts, torque)
    grid[i, j] = fuel
    inside[i, j] = within
    lhv, density = DEFAULT_LHV_J_PER_G, DEFAULT_DENSITY_G_PER_L
    if json_path is not None:
        try:
            meta = json.loads(json_path.read_text())
            lhv = float(meta.get("fc_fuel_lhv", lhv))
            density = float(meta.get("fc_fuel_den", density))
        except (ValueError, OSError, AttributeError):
            raise InputError(f"engine map {json_path}: unreadable JSON") from None
    return ws, ts, grid, inside, lim_speed, lim_torque, lhv, density


def repair_advisor_low_torque(speed_rad_s, torque_Nm, fuel_g_s, from_rpm: float = ADVISOR_FILL_FROM_RPM):
    """Replace the nearest-neighbour fill at low torque and high speed (data README caveat).

    In FC_CI60 the first three torque columns (0, 6.8, 13.6 N·m) are flat (e.g. 0.659 g/s at
    2600 rpm for all three) and the zero-torque fuel jumps 0.374 → 0.517 → 0.659 g/s between
    2400 and 2600 rpm: fill, not measurement. From 2500 rpm up, the zero-torque fuel is replaced
    by a friction-power law ṁ_0 = a·w + b·w² least-squares fitted to the measured 1200-2400 rpm
    zero-torque column (max deviation there 0.01 g/s), and the 6.8 and 13.6 N·m cells by linear
    interpolation in torque between that value and the 20.3 N·m cell.
    """
    fuel = np.array(fuel_g_s, float, copy=True)
    rows = speed_rad_s >= from_rpm * RPM - 0.05  # CSV speeds are rounded to 1e-3 rad/s
    if not rows.any() or rows.all():
        return fuel
    w_ok = speed_rad_s[~rows]
    A = np.column_stack([w_ok, w_ok**2])
    (a, b), *_ = np.linalg.lstsq(A, fuel[~rows, 0], rcond=None)
    w = speed_rad_s[rows]
    f0 = a * w + b * w * w
    f3 = fuel[rows, 3]
    fuel[rows, 0] = f0
    for j in (1, 2):
        fuel[rows, j] = f0 + (f3 - f0) * (torque_Nm[j] - torque_Nm[0]) / (torque_Nm[3] - torque_Nm[0])
    return fuel


def extrapolate_above_full_load(torque_Nm, fuel_g_s, inside):
    """Replace the unreachable cells above the max-torque curve (nearest-neighbour fill in
    ADVISOR, up to 0.54 efficiency there) by the Willans line through the last two cells inside
    the curve, so bilinear queries at full load blend with a physical continuation."""
    fuel = np.array(fuel_g_s, float, copy=True)
    for i in range(fuel.shape[0]):
        k = int(np.flatnonzero(inside[i]).max()) if inside[i].any() else 1
        k = max(k, 1)
        slope = (fuel[i, k] - fuel[i, k - 1]) / (torque_Nm[k] - torque_Nm[k - 1])
        fuel[i, k + 1:] = fuel[i, k] + slope * (torque_Nm[k + 1:] - torque_Nm[k])
    return fuel


def scaled_advisor_map(p: BusParams, base: Path) -> EngineMap:
    """ADVISOR FC_CI60 scaled to ``p``'s engine (eq. 10), fuel scaled with power."""
    json_path = base / ADVISOR_JSON
    ws, ts, grid, inside, lim_w, lim_t, lhv, density = _read_advisor(
        base / ADVISOR_LONG, base / ADVISOR_LIMITS, json_path if json_path.is_file() else None)
    if np.any(np.isnan(grid)):
        raise InputError(f"engine map {base / ADVISOR_LONG}: missing grid cells")
    grid = repair_advisor_low_torque(ws, ts, grid)
    grid = extrapolate_above_full_load(ts, grid, inside)
    f_T = p.engine_max_torque_Nm / float(np.max(lim_t))
    f_w = float(ws[-1]) / p.engine_max_speed_rad_s
    notes = (
        f"f_T = {p.engine_max_torque_Nm:g}/{np.max(lim_t):.3f} = {f_T:.4f}",
        f"f_w = {ws[-1]:.2f}/{p.engine_max_speed_rad_s:.2f} = {f_w:.4f}",
        "fuel scaled by f_T/f_w (efficiency kept per normalized point)",
        f"low-torque fill repaired at >= {ADVISOR_FILL_FROM_RPM:g} rpm (reference)",
        "cells above the max-torque curve replaced by the Willans-line extrapolation",
        f"{int(inside.sum())} of {inside.size} reference cells inside the max-torque curve",
    )
    return EngineMap(
        speed_grid_rad_s=ws / f_w,
        torque_grid_Nm=ts * f_T,
        fuel_g_s=grid * (f_T / f_w),
        full_load_speed_rad_s=lim_w / f_w,
        full_load_torque_Nm=lim_t * f_T,
        idle_speed_rad_s=p.idle_speed_rad_s,
        lhv_J_per_g=lhv,
        fuel_density_g_per_L=density,
        source=SOURCE_ADVISOR,
        reference=str(base / ADVISOR_LONG),
        torque_scale=f_T,
        speed_scale=f_w,
        notes=notes,
    )


# ------------------------------------------------------------------------------------------
#: Willans-line constants of the built-in map (Guzzella & Onder, "Introduction to Modeling and
#: Control of Internal Combustion Engine Systems", 2nd ed., Springer 2010, Sec. 2.3: p_me =
#: e·p_mf − p_me0, with e ≈ 0.4-0.5 and friction p_me0 ≈ 1-2 bar for turbocharged diesels).
WILLANS_E_MAX = 0.44  # peak internal (indicated) efficiency
WILLANS_E_DROP = 0.15  # relative loss of e at ±(speed of peak torque) away from it
WILLANS_PME0_BAR = 1.2  # friction mep at low speed
WILLANS_PME0_SPEED_BAR = 0.8  # friction growth (bar) at max speed, ∝ speed²


def parametric_full_load(p: BusParams, w):
    """Full-load torque of the built-in engine: OM 906 hLA shape.

    Points (fraction of max speed → torque): 700 rpm 0.67·T_max; flat T_max from 1200 to
    1600 rpm (data sheet: 1120 N·m at 1300 rpm); rated power at 2200 rpm (Euro V OM 906 hLA
    rated speed); governor droop to 0.55·rated torque at max speed. Speeds are scaled with
    ``engine_max_speed_rad_s`` / 2450 rpm.
    """
    k = p.engine_max_speed_rad_s / (2450.0 * RPM)
    w_rated = 2200.0 * RPM * k
    t_rated = p.engine_rated_power_kW * 1e3 / w_rated
    t_rated = min(t_rated, p.engine_max_torque_Nm)
    xs = np.array([700.0, 1200.0, 1600.0, 2200.0, 2450.0]) * RPM * k
    ys = np.array([0.67 * p.engine_max_torque_Nm, p.engine_max_torque_Nm, p.engine_max_torque_Nm, t_rated, 0.55 * t_rated])
    return xs, ys, np.interp(w, xs, ys)


def parametric_map(p: BusParams) -> EngineMap:
    """Built-in Willans-line diesel map for the 1120 N·m / 210 kW / 6.37 L engine.

    Fuel power P_f = (P_e + P_fric) / e(w), with P_e = T·w, P_fric = p_me0(w)·V_d·w/(4π),
    e(w) = e_max·(1 − k·((w − w_pk)/w_pk)²), p_me0 = 1.2 bar + 0.8 bar·(w/w_max)².
    Efficiency rises with load to ≈ 0.41 at full load near 1300 rpm (BSFC ≈ 204 g/kWh, the same
    best value as the ADVISOR map); there is no mid-load BSFC island (a Willans line has none).
    """
    k = p.engine_max_speed_rad_s / (2450.0 * RPM)
    ws = np.linspace(700.0 * RPM * k, p.engine_max_speed_rad_s, 36)
    ts = np.linspace(0.0, p.engine_max_torque_Nm * 1.05, 43)
    xs, ys, _ = parametric_full_load(p, ws)
    w_pk = 1300.0 * RPM * k
    e = WILLANS_E_MAX * (1.0 - WILLANS_E_DROP * ((ws - w_pk) / w_pk) ** 2)
    pme0 = (WILLANS_PME0_BAR + WILLANS_PME0_SPEED_BAR * (ws / p.engine_max_speed_rad_s) ** 2) * 1e5
    p_fric = pme0 * p.engine_displacement_L * 1e-3 * ws / (4 * math.pi)
    p_e = ws[:, None] * ts[None, :]
    fuel_power_W = (p_e + p_fric[:, None]) / e[:, None]
    return EngineMap(
        speed_grid_rad_s=ws,
        torque_grid_Nm=ts,
        fuel_g_s=fuel_power_W / DEFAULT_LHV_J_PER_G,
        full_load_speed_rad_s=xs,
        full_load_torque_Nm=ys,
        idle_speed_rad_s=p.idle_speed_rad_s,
        lhv_J_per_g=DEFAULT_LHV_J_PER_G,
        fuel_density_g_per_L=DEFAULT_DENSITY_G_PER_L,
        source=SOURCE_PARAMETRIC,
        reference="Willans line (Guzzella & Onder 2010), OM 906 hLA data-sheet full load",
        notes=("no data directory or no FC_CI60 files: built-in Willans model",),
    )


def advisor_map_dir() -> Path | None:
    """The data directory if it holds the FC_CI60 tables, else None (→ built-in map)."""
    base = config.data_dir(required=False)
    if base is None:
        return None
    if (base / ADVISOR_LONG).is_file() and (base / ADVISOR_LIMITS).is_file():
        return base
    return None


def load_engine_map(p: BusParams | None = None) -> EngineMap:
    """The scaled ADVISOR map when the data dir has it, otherwise the built-in parametric map."""
    p = p or BusParams()
    base = advisor_map_dir()
    if base is None:
        return parametric_map(p)
    return scaled_advisor_map(p, base)
