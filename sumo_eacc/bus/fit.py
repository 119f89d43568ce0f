"""Per-gear convex quadratic fit of the fuel-power map (paper eqs. 12-14), solved with CVXPY.

Fuel power map (eq. 12): P_e = F_t·v / (η_e·η_t) = ṁ_fuel·H_u. The fit uses ṁ·H_u from the
engine map directly: identical to eq. (12) for F_t > 0 and also defined at F_t = 0, where the
engine still burns fuel (eq. 12 is 0/0 there). This is why f_app(v, 0) > 0, as the paper notes.

f_app(v, F) = x00 + x10 v + x01 F + x20 v² + x02 F² + x11 v F, **kW with v in m/s, F in kN**.
Its Hessian is [[2 x20, x11], [x11, 2 x02]], so convexity is [[x20, x11/2], [x11/2, x02]] ⪰ 0.
(The paper's eq. 14 writes [[x02, x11], [x11, x20]] ⪰ 0, i.e. x11² ≤ x02·x20, which is four
times stricter on x11 than needed.) Each gear is fitted by least squares over its own region
of the (v, F) plane (where the gear rule picks it), with the extra constraint
f_app(v, 0) ≤ P_max at both ends of the gear's speed range (f_app(·, 0) is convex in v, so the
ends suffice): the MPC's big-M (f_app − P_max(1−n) ≤ P_ICE ≤ P_max n) needs it when the engine
is off.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .engine import EngineMap
from .gearbox import best_gear, gear_speed_limits_mps, max_traction_N
from .params import BusParams

COEF_NAMES = ("x00", "x10", "x01", "x20", "x02", "x11")

#: Strict-convexity margin of the fit: Hessian ⪰ margin·I in the normalized fit variables
#: (v/v_s, F/F_s, P/P_s, all O(1)). Without it three of the four gears land on the PSD
#: boundary (rank-one Hessian, γ² ≈ 1e-7 kW/kN²): the MPC's QP then has a direction with
#: curvature ~1e-9 of the largest (condition ~2e9) and DAQP's branch & bound nodes cost ~25 %
#: more. The margin raises each fit's RMSE by at most 0.02 kW (0.12 %; docs/deviations.md).
HESSIAN_MARGIN = 1e-3
#: fitting grid resolution
GRID_DV_MPS = 0.25
GRID_N_FORCE = 81


@dataclass(frozen=True)
class GearFit:
    """One gear's quadratic fuel-power model and its validity data.

    ``p_max_kW``: the largest fuel power (kW) in the gear's region, of the map and of f_app (the
    MPC's P_max: P_ICE is fuel power, so P_max must bound f_app where the gear is used).
    ``p_out_max_kW``: largest engine output (brake) power in the region.
    ``ft_max_N``: the largest traction force of the gear's region (the MPC's F_t,max in that gear).
    ``v_min_mps``/``v_max_mps``: speed range of the region. ``rmse_kW``/``r2`` on the region.
    """

    gear: int
    ratio: float
    coef: dict
    p_max_kW: float
    ft_max_N: float
    v_min_mps: float
    v_max_mps: float
    rmse_kW: float
    r2: float
    p_out_max_kW: float = float("nan")
    n_points: int = 0

    def f_app_kW(self, v_mps, force_kN):
        c = self.coef
        v = np.asarray(v_mps, float)
        f = np.asarray(force_kN, float)
        out = c["x00"] + c["x10"] * v + c["x01"] * f + c["x20"] * v * v + c["x02"] * f * f + c["x11"] * v * f
        return out if np.ndim(out) else float(out)

    def hessian(self) -> np.ndarray:
        """[[x20, x11/2], [x11/2, x02]] (half the Hessian of f_app)."""
        c = self.coef
        return np.array([[c["x20"], c["x11"] / 2.0], [c["x11"] / 2.0, c["x02"]]])

    def to_dict(self) -> dict:
        return {
            "gear": self.gear,
            "ratio": self.ratio,
            "coefficients": {k: float(self.coef[k]) for k in COEF_NAMES},
            "rmse_kW": self.rmse_kW,
            "r2": self.r2,
            "p_max_kW": self.p_max_kW,
            "p_out_max_kW": self.p_out_max_kW,
            "ft_max_N": self.ft_max_N,
            "v_min_mps": self.v_min_mps,
            "v_max_mps": self.v_max_mps,
        }


@dataclass(frozen=True)
class RegionGrid:
    """The (v, F) grid with the gear the rule picks (−1: none feasible) and the fuel power."""

    v_mps: np.ndarray  # (n_v,)
    force_N: np.ndarray  # (n_f,)
    gear: np.ndarray  # (n_v, n_f), 0-based
    fuel_power_kW: np.ndarray  # (n_v, n_f), of the chosen gear (nan where none)
    out_power_kW: np.ndarray  # (n_v, n_f)


def region_grid(p: BusParams, engine: EngineMap, dv: float = GRID_DV_MPS, n_force: int = GRID_N_FORCE) -> RegionGrid:
    v_top = gear_speed_limits_mps(p, engine, p.n_gears - 1)[1]
    v = np.arange(0.0, v_top + 1e-9, dv)
    f_peak = float(np.max(max_traction_N(p, engine, v)))
    F = np.linspace(0.0, f_peak, n_force)
    V, FF = np.meshgrid(v, F, indexing="ij")
    g, op = best_gear(p, engine, V, FF)
    gi = np.clip(g, 0, None)
    take = lambda a: np.take_along_axis(a, gi[None], axis=0)[0]  # noqa: E731
    fuel = take(op.fuel_g_s)
    power = np.where(g >= 0, fuel * engine.lhv_J_per_g / 1e3, np.nan)
    out = np.where(g >= 0, take(op.speed_rad_s) * take(op.torque_Nm) / 1e3, np.nan)
    return RegionGrid(v, F, g, power, out)


def fit_gear(v_mps: np.ndarray, force_kN: np.ndarray, power_kW: np.ndarray, p_cap_kW: float, v_ends: tuple[float, float]):
    """Least-squares convex quadratic; returns the coefficient dict. Solved in CVXPY (CLARABEL).

    Solved in normalized variables (v/v_s, F/F_s, P/P_s, all O(1)) for conditioning; a diagonal
    rescaling keeps the Hessian PSD. [[a, c/2], [c/2, b]] ⪰ μ I is written as the equivalent
    second-order cone ||(c, a − b)|| ≤ a + b − 2μ (μ = ``HESSIAN_MARGIN``).
    """
    import cvxpy as cp

    v, f, b = (np.asarray(a, float).ravel() for a in (v_mps, force_kN, power_kW))
    vs = max(float(np.max(np.abs(v))), 1e-3)
    fs = max(float(np.max(np.abs(f))), 1e-3)
    ps = max(float(np.sqrt(np.mean(b * b))), 1e-3)
    vn, fn, bn = v / vs, f / fs, b / ps
    A = np.column_stack([np.ones_like(vn), vn, fn, vn * vn, fn * fn, vn * fn])
    y = cp.Variable(6)
    # [[a - μ, c/2], [c/2, b - μ]] ⪰ 0 ⇔ ||(c, a − b)|| ≤ a + b − 2μ (μ = HESSIAN_MARGIN)
    cons = [cp.SOC(y[3] + y[4] - 2 * HESSIAN_MARGIN, cp.hstack([y[5], y[3] - y[4]]))]
    for ve in v_ends:
        u = ve / vs
        cons.append(y[0] + y[1] * u + y[3] * u * u <= p_cap_kW / ps)
    prob = cp.Problem(cp.Minimize(cp.sum_squares(A @ y - bn) / len(bn)), cons)
    for solver in ("CLARABEL", "SCS"):
        try:
            prob.solve(solver=solver)
        except cp.error.SolverError:  # pragma: no cover - solver availability
            continue
        if y.value is not None and prob.status == "optimal":
            break
    if y.value is None:  # pragma: no cover
        raise RuntimeError(f"fuel-power fit failed: {prob.status}")
    yn = np.array(y.value, float)
    xv = ps * yn / np.array([1.0, vs, fs, vs * vs, fs * fs, vs * fs])
    # project the (solver-tolerance) Hessian onto the PSD cone exactly
    Hm = np.array([[xv[3], xv[5] / 2], [xv[5] / 2, xv[4]]])
    evals, evecs = np.linalg.eigh(Hm)
    if evals.min() < 0:
        Hm = evecs @ np.diag(np.maximum(evals, 0.0)) @ evecs.T
        xv[3], xv[4], xv[5] = Hm[0, 0], Hm[1, 1], 2 * Hm[0, 1]
    return dict(zip(COEF_NAMES, (float(c) for c in xv)))


def fit_gears(p: BusParams, engine: EngineMap, grid: RegionGrid | None = None) -> list[GearFit]:
    grid = grid or region_grid(p, engine)
    V, FF = np.meshgrid(grid.v_mps, grid.force_N, indexing="ij")
    fits = []
    for gi in range(p.n_gears):
        mask = grid.gear == gi
        if not np.any(mask):
            raise InputError(f"gear {gi + 1} is never chosen by the gear rule on engine map {engine.source} "
                             f"({engine.reference or 'built in'}): check the gear ratios and the map's speed "
                             "and torque range")
        v, F, P = V[mask], FF[mask], grid.fuel_power_kW[mask]
        v_lo, v_hi = float(v.min()), float(v.max())
        p_map_max = float(P.max())
        coef = fit_gear(v, F / 1e3, P, p_map_max, (v_lo, v_hi))
        fit = GearFit(gi + 1, p.gear_ratios[gi], coef, 0, 0, v_lo, v_hi, 0, 0)
        pred = np.asarray(fit.f_app_kW(v, F / 1e3))
        resid = pred - P
        sst = float(np.sum((P - P.mean()) ** 2))
        r2 = 1.0 - float(np.sum(resid**2)) / sst if sst > 0 else 1.0
        p_max = max(p_map_max, float(pred.max()))
        fits.append(GearFit(
            gear=gi + 1,
            ratio=float(p.gear_ratios[gi]),
            coef=coef,
            p_max_kW=p_max,
            ft_max_N=float(F.max()),
            v_min_mps=v_lo,
            v_max_mps=v_hi,
            rmse_kW=float(np.sqrt(np.mean(resid**2))),
            r2=r2,
            p_out_max_kW=float(np.nanmax(grid.out_power_kW[mask])),
            n_points=int(mask.sum()),
        ))
    return fits
