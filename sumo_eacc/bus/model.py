"""The assembled bus model: parameters, scaled engine, per-gear fits, aero linearization.

``load_bus_model()`` builds once per process and per (parameters, engine-map source) and keeps
the result in memory (the CVXPY fits take about a second; nothing is written to disk).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field

import numpy as np

from .engine import EngineMap, advisor_map_dir, load_engine_map
from .fit import GearFit, RegionGrid, fit_gears, region_grid
from .gearbox import best_gear, gear_speed_limits_mps, launch_speed_mps, max_traction_N
from .params import BusParams
from .resistance import AeroLinearization, aero_force_N, aero_linearization, grade_force_N, rolling_force_N

#: "light load" of gear_for_speed: flat-road resistance at v plus this gentle acceleration
LIGHT_LOAD_ACCEL_MPS2 = 0.2
#: scan step of the light-load gear table (a change closer than this to another is missed)
GEAR_TABLE_STEP_MPS = 0.01
#: Kickdown (``BusModel.kickdown_gears``): a horizon step whose demand reaches this share of its
#: light-load gear's traction limit is planned in the gear a full-throttle demand selects ...
KICKDOWN_ON_SHARE = 0.95
#: ... and a step already planned kicked down stays so while its demand is above this share of
#: the light-load gear's limit (hysteresis: no gear toggling between successive plans).
KICKDOWN_HOLD_SHARE = 0.85


@dataclass(eq=False)
class BusModel:
    params: BusParams
    engine: EngineMap
    gears: list[GearFit]
    aero: AeroLinearization
    grid: RegionGrid | None = field(default=None, repr=False)

    @property
    def launch_speed_mps(self) -> float:
        return launch_speed_mps(self.params, self.engine)

    def gear_speed_limits_mps(self, gear_index: int) -> tuple[float, float]:
        return gear_speed_limits_mps(self.params, self.engine, gear_index)

    def gear_for(self, v_mps: float, force_N: float) -> int:
        """0-based gear with the best efficiency (lowest fuel) at (v, F_t); −1 if none feasible."""
        g, _ = best_gear(self.params, self.engine, float(v_mps), float(force_N))
        return int(g)

    def gears_for(self, v_mps, force_N) -> np.ndarray:
        """Vectorized :meth:`gear_for`."""
        g, _ = best_gear(self.params, self.engine, v_mps, force_N)
        return np.asarray(g, int)

    def full_load_accel_mps2(self, v_mps, grade_rad=0.0):
        """The most the bus can accelerate at v: full-load traction of its strongest gear there
        (launch slip in 1st gear included) minus rolling, grade and aero resistance, over m_eq.
        What any driver of this bus can do; the SUMO peers get it as their vType's
        ``maxAccelProfile`` (``cosim.peers``)."""
        p = self.params
        v = np.maximum(np.asarray(v_mps, float), 0.0)
        ft = np.max(max_traction_N(p, self.engine, v), axis=0)
        resist = rolling_force_N(p, grade_rad) + grade_force_N(p, grade_rad) + aero_force_N(p, v)
        return (ft - resist) / p.equivalent_mass_kg

    def flat_traction_N(self, v_mps, accel_mps2: float):
        """Traction for ``accel_mps2`` at v on a flat road: rolling + aero + m_eq·a."""
        p = self.params
        return rolling_force_N(p, 0.0) + aero_force_N(p, v_mps) + p.equivalent_mass_kg * float(accel_mps2)

    def light_load_N(self, v_mps):
        """Representative light traction at v: flat-road rolling + aero + m_eq·0.2 m/s²."""
        return self.flat_traction_N(v_mps, LIGHT_LOAD_ACCEL_MPS2)

    def gear_for_speed(self, v_mps: float) -> int:
        """Gear the rule picks at light load (see :meth:`light_load_N`), for MPC horizon steps.

        Always a valid 0-based gear: if none is feasible at that load (far above the top gear's
        speed range), the highest gear whose speed range contains v, else the top gear.
        """
        return int(self.gears_for_speeds(np.array([v_mps], float))[0])

    def gears_for_speeds(self, v_mps) -> np.ndarray:
        """Vectorized :meth:`gear_for_speed` (one call per MPC step for the whole horizon).

        Looked up in a table of the rule's gear changes (``_speed_gear_table``); speeds within
        one scan step of a change, or outside the table, are evaluated by the rule itself."""
        v = np.maximum(np.asarray(v_mps, float), 0.0)
        table = self._speed_gear_table()
        if table is not None:
            edges, gears, v_top, tol = table
            i = np.searchsorted(edges, v)
            near = np.zeros(v.shape, bool)
            if edges.size:
                near = (np.abs(v - edges[np.clip(i - 1, 0, edges.size - 1)]) <= tol) | (
                    np.abs(v - edges[np.clip(i, 0, edges.size - 1)]) <= tol)
            direct = near | (v > v_top)
            g = gears[i].astype(int)
            if direct.any():
                g[direct] = self._gears_by_rule(v[direct])
            return g
        return self._gears_by_rule(v)

    def kickdown_gear(self, v_mps, accel_mps2: float) -> np.ndarray:
        """The gear an automatic selects at full throttle at v: the lowest-fuel gear that delivers
        the traction for ``accel_mps2`` on a flat road (the bus's acceleration limit), else the
        gear with the most traction there (vectorized, 0-based)."""
        v = np.maximum(np.asarray(v_mps, float), 0.0)
        g = self.gears_for(v, self.flat_traction_N(v, accel_mps2))
        strongest = np.argmax(max_traction_N(self.params, self.engine, v), axis=0)
        return np.where(g >= 0, g, strongest).astype(int)

    def kickdown_gears(self, v_mps, demand_N, accel_mps2: float, kicked=None, v_end_mps=None):
        """Load-dependent gears for MPC horizon steps: (gears, kicked, traction limit [N]).

        The light-load rule (:meth:`gears_for_speeds`) upshifts to 4th gear at 6.4 m/s, where the
        gear's 10.8 kN capped a plan at 0.66 m/s² although the bus has 1.0 m/s² up to 10 m/s in
        a lower gear (the gear regions of the paper's Fig. 3 divide the (v, F_t) map: a high
        demand lies in a lower gear's region). Where the demand ``demand_N`` (the previous plan's
        traction at that step) reaches ``KICKDOWN_ON_SHARE`` of the rule gear's limit -- or
        ``KICKDOWN_HOLD_SHARE`` where ``kicked`` says the step was kicked down already -- the step
        gets :meth:`kickdown_gear` and, as its limit, that gear's full-load traction over the
        step: the least at v, at ``v_end_mps`` (the fastest the step can end; default v) and
        between them (the fit's F_t,max is the largest of the whole region, and the accounting
        charges a step at its mean speed: the traction at the start speed alone let 212 steps of
        a city_grid run ask up to 3 % more than the engine has); elsewhere the rule gear and its
        fit's F_t,max. Arrays of the shape of ``v_mps``."""
        v = np.maximum(np.asarray(v_mps, float), 0.0)
        f = np.asarray(demand_N, float)
        rule = self.gears_for_speeds(v)
        limit = np.array([self.gears[int(g)].ft_max_N for g in rule], float)
        share = np.full(v.shape, KICKDOWN_ON_SHARE)
        if kicked is not None:
            share = np.where(np.asarray(kicked, bool), KICKDOWN_HOLD_SHARE, share)
        want = f >= share * limit
        gears, out = rule.copy(), limit.copy()
        if want.any():
            kd = self.kickdown_gear(v[want], accel_mps2)
            v_end = v if v_end_mps is None else np.maximum(np.asarray(v_end_mps, float), v)
            cols = np.arange(kd.size)
            full = np.min([max_traction_N(self.params, self.engine, vv[want])[kd, cols]
                           for vv in (v, 0.5 * (v + v_end), v_end)], axis=0)
            fit_max = np.array([self.gears[int(g)].ft_max_N for g in kd], float)
            cap = np.minimum(full, fit_max)
            better = cap > limit[want]
            idx = np.flatnonzero(want)[better]
            gears[idx], out[idx] = kd[better], cap[better]
            want = np.zeros(v.shape, bool)
            want[idx] = True
        return gears, want, out

    def _speed_gear_table(self):
        """(change speeds, gear on each interval, top speed, tolerance) of the light-load gear
        rule, scanned every ``GEAR_TABLE_STEP_MPS`` up to the top gear's speed limit and each
        change located by bisection to 1e-9 m/s; None if the scan finds none (then every call
        evaluates the rule)."""
        if "_gear_table" in self.__dict__:
            return self._gear_table
        table = None
        try:
            v_top = float(self.gear_speed_limits_mps(self.params.n_gears - 1)[1])
            grid = np.arange(0.0, v_top + GEAR_TABLE_STEP_MPS, GEAR_TABLE_STEP_MPS)
            gg = self._gears_by_rule(grid)
            edges = []
            for k in np.flatnonzero(np.diff(gg) != 0):
                lo, hi = grid[k], grid[k + 1]
                g_lo = gg[k]
                while hi - lo > 1e-9:
                    mid = 0.5 * (lo + hi)
                    if self._gears_by_rule(np.array([mid]))[0] == g_lo:
                        lo = mid
                    else:
                        hi = mid
                edges.append(hi)
            gears = np.concatenate([[gg[0]], gg[1:][np.diff(gg) != 0]])
            if edges and np.isfinite(v_top):
                table = (np.array(edges), gears, float(grid[-1]), 2e-9)
        except (ValueError, FloatingPointError):  # pragma: no cover - odd maps: use the rule
            table = None
        self._gear_table = table
        return table

    def _gears_by_rule(self, v: np.ndarray) -> np.ndarray:
        """The light-load gear rule itself (see :meth:`gear_for_speed`)."""
        g = self.gears_for(v, self.light_load_N(v))
        for i in np.flatnonzero(g < 0):
            g[i] = self.params.n_gears - 1 if v[i] > 0 else 0
            for gi in reversed(range(self.params.n_gears)):
                lo, hi = self.gear_speed_limits_mps(gi)
                if lo <= v[i] <= hi:
                    g[i] = gi
                    break
        return g

    def summary(self) -> dict:
        e = self.engine
        bsfc, w_b, t_b = e.best_bsfc()
        return {
            "reference_map": e.source,
            "reference_file": e.reference,
            "max_torque_Nm": e.peak_torque_Nm,
            "max_power_kW": e.max_power_kW(),
            "min_bsfc_g_per_kWh": bsfc,
            "min_bsfc_at_rpm": w_b * 30 / np.pi,
            "min_bsfc_at_Nm": t_b,
            "max_efficiency": e.max_efficiency(),
            "idle_speed_rpm": e.idle_speed_rad_s * 30 / np.pi,
            "max_speed_rpm": e.max_speed_rad_s * 30 / np.pi,
            "idle_fuel_g_s": e.idle_fuel_g_s,
            "torque_scale_f_T": e.torque_scale,
            "speed_scale_f_w": e.speed_scale,
            "lhv_J_per_g": e.lhv_J_per_g,
            "fuel_density_g_per_L": e.fuel_density_g_per_L,
            "launch_speed_mps": self.launch_speed_mps,
            "mass_kg": self.params.mass_kg,
            "aero": {"kind": self.aero.kind, "p1": self.aero.p1, "p2": self.aero.p2},
            "gears": [g.to_dict() for g in self.gears],
        }


def build_bus_model(params: BusParams | None = None, aero_kind: str = "fitted") -> BusModel:
    """Build without caching (engine map, region grid, CVXPY fits)."""
    p = params or BusParams()
    engine = load_engine_map(p)
    grid = region_grid(p, engine)
    gears = fit_gears(p, engine, grid)
    return BusModel(p, engine, gears, aero_linearization(p, aero_kind), grid)


_CACHE: dict = {}
_LOCK = threading.Lock()


def load_bus_model(params: BusParams | None = None, aero_kind: str = "fitted") -> BusModel:
    """The bus model for ``params`` (default bus), built once per process and map source."""
    p = params or BusParams()
    base = advisor_map_dir()
    key = (p, aero_kind, str(base) if base is not None else None)
    with _LOCK:
        model = _CACHE.get(key)
        if model is None:
            model = build_bus_model(p, aero_kind)
            _CACHE[key] = model
        return model


def clear_cache() -> None:
    with _LOCK:
        _CACHE.clear()
