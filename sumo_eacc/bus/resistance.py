"""Driving resistances (paper eqs. 3-5) and the safety gaps (eqs. 6-7). Pure numpy, SI units.

Rolling and grade resistance use the vehicle mass m_v (not m_eq), as in eq. (4)-(5).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .params import BusParams

#: the paper's line fit of v² (eq. 3): F_a ≈ ½ρAc_w (p1 v + p2)
PAPER_P1 = 27.711
PAPER_P2 = -168.459

#: speed range (m/s) of the "fitted" linearization: 0 .. 15 m/s = 54 km/h, the city-bus range
#: (the urban cycles in the data dir top out at 40-54 km/h)
FIT_V_MAX_MPS = 15.0


def rolling_force_N(p: BusParams, grade_rad=0.0):
    """F_r = c_r m_v g cos θ (eq. 4). Acts only while moving; callers handle standstill."""
    return p.rolling_coefficient * p.mass_kg * p.gravity_m_s2 * np.cos(grade_rad)


def grade_force_N(p: BusParams, grade_rad=0.0):
    """F_g = m_v g sin θ (eq. 5); positive uphill."""
    return p.mass_kg * p.gravity_m_s2 * np.sin(grade_rad)


def aero_force_N(p: BusParams, v_mps):
    """F_a = ½ ρ A_f c_w v² (eq. 3, exact quadratic form)."""
    return 0.5 * p.air_density_kg_m3 * p.frontal_area_m2 * p.drag_coefficient * np.square(v_mps)


@dataclass(frozen=True)
class AeroLinearization:
    """v² ≈ p1·v + p2 (m²/s²), so F_a ≈ ½ρAc_w (p1 v + p2)."""

    p1: float
    p2: float
    kind: str = "custom"

    def force_N(self, p: BusParams, v_mps):
        return 0.5 * p.air_density_kg_m3 * p.frontal_area_m2 * p.drag_coefficient * (self.p1 * np.asarray(v_mps) + self.p2)

    def zero_crossing_mps(self) -> float:
        """Speed below which the linear model pushes the bus forward (p2 < 0)."""
        return -self.p2 / self.p1 if self.p2 < 0 else 0.0


def aero_linearization(p: BusParams | None = None, kind: str = "fitted", v_max_mps: float = FIT_V_MAX_MPS) -> AeroLinearization:
    """The linear aero model used by the MPC.

    ``kind="paper"``: p1 = 27.711, p2 = −168.459 (paper eq. 3). That line is the least-squares
    fit of v² over about 5.5-22 m/s (slope a+b, intercept −(a²+4ab+b²)/6 solved for a, b); it is
    negative below 6.08 m/s and gives −0.54 kN at standstill for this bus.

    ``kind="fitted"`` (default): least squares of v² on [0, v_max] subject to F_a(0) ≥ 0. The
    unconstrained fit has p2 = −v_max²/6 < 0, so the constraint is active and the solution is the
    line through the origin, p1 = ∫v³/∫v² = ¾·v_max (11.25 at 15 m/s), p2 = 0. It never pushes
    the bus forward at low speed; its error stays below 0.2 kN on 0-15 m/s. ``p`` is unused (the
    fit is in v² units) and accepted for a uniform signature.
    """
    if kind == "paper":
        return AeroLinearization(PAPER_P1, PAPER_P2, "paper")
    if kind == "fitted":
        if not (v_max_mps > 0 and np.isfinite(v_max_mps)):
            raise InputError(f"aero fit range v_max={v_max_mps!r} must be a positive speed")
        return AeroLinearization(0.75 * float(v_max_mps), 0.0, "fitted")
    raise InputError(f"unknown aero linearization {kind!r}: use 'fitted' or 'paper'")


def safe_gap_m(v_mps, d_min_m: float, h_s_s: float):
    """d_s = d_min + h_s·v (eq. 6): minimum safety distance."""
    return d_min_m + h_s_s * np.asarray(v_mps)


def desired_gap_m(v_mps, d_max_m: float, h_c_s: float):
    """d_c = d_max + h_c·v (eq. 7): desired (upper) inter-vehicle distance."""
    return d_max_m + h_c_s * np.asarray(v_mps)
