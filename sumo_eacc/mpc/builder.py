"""ONE CVXPY builder for every MPC of the paper (eq. 7, 8, 9), built once per shape.

The problem is DPP: every per-step number (measured speed, lead speeds, grade, gear
coefficients, reference speed, stop distance, weights that switch on and off) is a
``cp.Parameter``; a step only sets values. Scaled units: speed m/s, distance m, force kN,
power kW, cost kJ (in SI, SCIP has numerical trouble).

Shape options (``ProblemShape``):

- ``switching`` — the engine state n_k is binary (HMPC-EACC, pulse-and-glide); otherwise the
  engine is on throughout (baseline eq. 9, and the engine-on fallback QP).
- ``power_form`` — how the fuel power enters:
    * ``"qcqp"``: the paper's MIQCQP: P_k ≥ f_app(v_k, F_k) − P_max(1 − n_k), 0 ≤ P_k ≤ P_max n_k,
      cost ΔT·P_k. A quadratic constraint; solved by SCIP / Gurobi / Clarabel.
    * ``"qp"``: the exact MIQP reformulation: with n binary and F ≤ F_max n, n·f_app(v, F)
      = x00 n + x10 w + x01 F + q(w, F) with w = n·v, enforced exactly by McCormick rows for
      binary n; the convex limit f_app ≤ P_max becomes tangent (outer-approximation) cuts whose
      coefficients are parameters, refreshed from a cut pool. Quadratic objective, linear
      constraints: a (MI)QP for DAQP's branch & bound, OSQP, etc.

State space (corrected from the paper, see docs/deviations.md): with ψ1 the aero slope
(kN per m/s) and ψ0 its offset (kN) of the linearization F_a ≈ ψ1 v + ψ0,
v_{k+1} = (1 − ΔT ψ1/m_eq) v_k + ΔT/m_eq (F_k − B_k) − ΔT/m_eq (F_r,k + F_g,k + ψ0),
d_{k+1} = d_k + ΔT/2 (v_p,k + v_p,k+1 − v_k − v_k+1), s_{k+1} = s_k − ΔT/2 (v_k + v_k+1)
(trapezoidal distance, matching SUMO's ballistic position update).
"""

from __future__ import annotations

from dataclasses import dataclass

import cvxpy as cp
import numpy as np

POWER_FORMS = ("qcqp", "qp")
#: Parameter value that makes a distance constraint (gap, stop line) inactive, in m.
FAR_M = 1000.0
#: Cut slots per horizon step for f_app ≤ P_max in the "qp" form.
CUTS_PER_STEP = 2


@dataclass(frozen=True)
class ProblemShape:
    horizon: int
    switching: bool
    power_form: str = "qcqp"
    #: False: the engine bits are continuous in [0, 1] (the continuous relaxation). With the bits
    #: then fixed by an equality it is a convex problem, solved to high accuracy by a conic
    #: solver: the exact value of one engine sequence (the benchmark's reference scoring).
    integral: bool = True

    def __post_init__(self):
        if self.power_form not in POWER_FORMS:
            raise ValueError(f"power_form must be one of {POWER_FORMS}")


@dataclass(frozen=True)
class VehicleConstants:
    """Constants of the scaled model (fixed for a bus): masses in t, forces in kN."""

    dt_s: float
    m_eq_t: float
    aero_slope_kN_per_mps: float
    aero_offset_kN: float
    brake_max_kN: float
    accel_max_mps2: float
    stop_chords: tuple[tuple[float, float, float], ...]  # (d_from, v_from, slope): v ≤ v_from + slope (s − d_from)


#: A small curvature on the kinetic-energy shortfall variable (kJ per (m/s)²): DAQP needs a
#: strictly convex QP and the shortfall had only its linear price (w_kinetic ~ 300-500 kJ per
#: m/s); 1 kJ/(m/s)² is 3 % of the tracking cost-to-go weight at a 4 m/s deficit.
SHORT_CURVATURE_KJ = 1.0


def stop_chords(comfort_decel_mps2: float, v_cap_mps: float = 25.0) -> tuple[tuple[float, float, float], ...]:
    """Inner linear approximation of v ≤ sqrt(2 b s): chords of the concave curve.

    The chords lie below the curve, so satisfying all of them keeps the bus able to stop
    within s at deceleration b (conservative).
    """
    d_max = v_cap_mps**2 / (2 * comfort_decel_mps2)
    knots = np.concatenate([[0.0], np.geomspace(1.0, d_max, 7)])
    speeds = np.sqrt(2 * comfort_decel_mps2 * knots)
    chords = []
    for i in range(len(knots) - 1):
        slope = (speeds[i + 1] - speeds[i]) / (knots[i + 1] - knots[i])
        chords.append((float(knots[i]), float(speeds[i]), float(slope)))
    chords.append((float(d_max), float(v_cap_mps), 0.0))  # beyond the last knot: the cap itself
    return tuple(chords)


@dataclass
class Instance:
    """All numbers of one MPC step (plain arrays). Recorded instances replay a benchmark.

    Per-step arrays have length N unless noted. Gear data (``x00`` … ``gamma``, ``ft_max_kN``,
    ``p_max_kW``) are those of the gear predicted for each step; ``alpha, beta, gamma`` factor
    the Hessian: x20 v² + x11 vF + x02 F² = (α v + β F)² + (γ F)².
    """

    v0_mps: float
    d0_m: float
    s0_m: float
    f_prev_kN: float
    n_prev: float
    vp_mps: np.ndarray          # N+1 lead speeds
    v_min_mps: np.ndarray       # N, bounds on v_1..v_N
    v_max_mps: np.ndarray
    v_ref_mps: np.ndarray       # N
    resist_kN: np.ndarray       # N: F_r + F_g at the predicted positions
    x00: np.ndarray
    x10: np.ndarray
    x01: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    gamma: np.ndarray
    ft_max_kN: np.ndarray
    p_max_kW: np.ndarray
    w_gap: float                # effective ζ4 (0 in free driving)
    w_stop: float               # effective ζ5 (0 unless a stop is active)
    w_ref: float                # effective ζ6
    #: Terminal cost-to-go w_term (v_N − v_term)² (kJ per (m/s)²) and the restart cost still
    #: owed after the horizon when the engine is off at its end, w_restart (1 − n_{N−1}) (kJ).
    #: 0 = off (recorded instances from before they existed replay unchanged).
    w_term: float = 0.0
    v_term_mps: float = 0.0
    w_restart: float = 0.0
    #: The fuel still owed for the kinetic energy the bus must buy after the horizon to reach
    #: v_term: w_kinetic · max(0, v_term − v_N) (kJ per m/s; 0 = off).
    w_kinetic: float = 0.0
    #: N: the hard safe gap d_k ≥ d_min + h_s v_k is relaxed by this much at step k (m; None =
    #: zeros). Non-zero only when the measured gap is already below d_s (a cut-in, a merge, a
    #: bus inserted close behind a car): the gap a bus braking comfortably still lacks at each
    #: step (``MPCController._gap_relief``), so recovering is feasible without an emergency stop.
    gap_relief_m: np.ndarray | None = None
    # cut pool rows for the "qp" form: c0·n + cv·w + cF·F ≤ 0 (N × CUTS_PER_STEP each)
    cut_c0: np.ndarray | None = None
    cut_cv: np.ndarray | None = None
    cut_cf: np.ndarray | None = None
    #: 0-based gear predicted for each step (the rule at the previous plan's speeds; step 0 is
    #: the gear at the measured speed). Informational: the coefficients above already follow it.
    gear_index: np.ndarray | None = None

    def copy(self) -> "Instance":
        return Instance(**{k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()})


@dataclass
class Plan:
    """A solved (or fallback) plan over the horizon, in SI where named so."""

    v_mps: np.ndarray           # N+1
    traction_kN: np.ndarray     # N
    brake_kN: np.ndarray        # N
    engine_on: np.ndarray       # N (0/1)
    gap_m: np.ndarray           # N+1
    stop_m: np.ndarray          # N+1
    objective: float = float("nan")
    status: str = "optimal"


class MPCProblem:
    """The CVXPY problem for one shape; ``set(instance)`` then solve through ``mpc.solvers``."""

    def __init__(self, shape: ProblemShape, const: VehicleConstants, weights, d_min_m, h_s_s, d_max_m,
                 h_c_s, delta_ft_max_kN, stop_tolerance_m):
        self.shape = shape
        self.const = const
        N = shape.horizon
        dt = const.dt_s
        P = cp.Parameter
        self.p = {
            "v0": P(), "d0": P(), "s0": P(), "f_prev": P(), "n_prev": P(),
            "vp_trap": P(N),  # ΔT/2 (v_p,k + v_p,k+1)
            "v_min": P(N), "v_max": P(N), "c": P(N),
            "x00": P(N), "x10": P(N), "x01": P(N), "alpha": P(N), "beta": P(N), "gamma": P(N, nonneg=True),
            "ft_max": P(N, nonneg=True), "p_max": P(N, nonneg=True),
            "w_gap": P(nonneg=True), "w_stop": P(nonneg=True),
            # ζ6 (v − v_ref)² written as (√ζ6 v − √ζ6 v_ref)² so that it stays DPP
            "w_ref_sqrt": P(nonneg=True), "v_ref_scaled": P(N),
            # terminal cost-to-go w_term (v_N − v_term)² and the restart still owed after the
            # horizon, w_restart (1 − n_{N−1}) (see Instance and docs/deviations.md)
            # expanded as w_term v_N² − 2 (w_term v_term) v_N + w_term v_term² so that the weight
            # sits in the Hessian and the linear cost, not in an equality row (the B&B's reducer
            # keeps its basis factorization while the equality rows repeat)
            "w_term": P(nonneg=True), "w_term_v": P(), "w_term_c": P(nonneg=True), "w_restart": P(nonneg=True),
            # the kinetic energy still to buy after the horizon, w_kin · max(0, v_term − v_N)
            "w_kin": P(nonneg=True), "v_kin": P(),
            # how far the hard safe gap is relaxed at each step (0 unless the measured gap already
            # violates it: Instance.gap_relief_m)
            "gap_relief": P(N, nonneg=True),
        }
        p = self.p
        v = cp.Variable(N + 1, name="v")
        d = cp.Variable(N + 1, name="d")
        s = cp.Variable(N + 1, name="s")
        F = cp.Variable(N, nonneg=True, name="F")
        B = cp.Variable(N, nonneg=True, name="B")
        e2 = cp.Variable(N, nonneg=True, name="e2")
        e3 = cp.Variable(N, nonneg=True, name="e3")
        e4 = cp.Variable(N, nonneg=True, name="e4")
        short = cp.Variable(nonneg=True, name="short")  # max(0, v_term − v_N)
        self.v, self.d, self.s, self.F, self.B = v, d, s, F, B
        a = 1.0 - dt * const.aero_slope_kN_per_mps / const.m_eq_t
        b = dt / const.m_eq_t
        cons = [
            v[0] == p["v0"], d[0] == p["d0"], s[0] == p["s0"],
            v[1:] == a * v[:-1] + b * (F - B) + p["c"],
            d[1:] == d[:-1] + p["vp_trap"] - dt / 2 * (v[:-1] + v[1:]),
            s[1:] == s[:-1] - dt / 2 * (v[:-1] + v[1:]),
            v[1:] >= p["v_min"], v[1:] <= p["v_max"],
            B <= const.brake_max_kN,
            v[1:] - v[:-1] <= const.accel_max_mps2 * dt,           # the bus's max acceleration
            d[1:] >= d_min_m + h_s_s * v[1:] - p["gap_relief"],   # hard safe gap (eq. 7j)
            d[1:] <= d_max_m + h_c_s * v[1:] + e3,                # soft desired gap (eq. 7k)
            s[1:] >= 0,                                           # never past an active stop line
            s[1:] - e4 <= stop_tolerance_m,                       # close to the line (eq. 8d)
            short >= p["v_kin"] - v[N],
        ]
        for d_from, v_from, slope in const.stop_chords:           # can still stop at the line
            cons.append(v[N] <= v_from + slope * (s[N] - d_from))
        f_steps = cp.hstack([p["f_prev"], F[:-1]]) if N > 1 else cp.reshape(p["f_prev"], (1,), order="C")
        # |F_k − F_{k−1}| ≤ ΔF + e2 as two rows (cp.abs would add an auxiliary variable per step)
        cons += [F - f_steps <= delta_ft_max_kN + e2, f_steps - F <= delta_ft_max_kN + e2]

        cost_terms = []
        if shape.switching:
            n = cp.Variable(N, boolean=True, name="n") if shape.integral else cp.Variable(N, bounds=[0, 1], name="n")
            n_steps = cp.hstack([p["n_prev"], n[:-1]]) if N > 1 else cp.reshape(p["n_prev"], (1,), order="C")
            cost_terms.append(weights.switch * cp.sum_squares(n - n_steps))
            cost_terms.append(p["w_restart"] * (1 - n[N - 1]))
        else:
            n = None
        self.n = n
        on = n if n is not None else np.ones(N)
        cons += [F <= cp.multiply(p["ft_max"], on)]

        cost_terms.append(self._power_cost(shape, v, F, n, cons))

        cost_terms += [
            weights.brake_kN2 * cp.sum_squares(B),
            weights.traction_rate_kN2 * cp.sum_squares(e2),
            p["w_gap"] * cp.sum_squares(e3),
            p["w_stop"] * cp.sum_squares(e4),
            cp.sum_squares(p["w_ref_sqrt"] * v[1:] - p["v_ref_scaled"]),
            p["w_term"] * cp.square(v[N]) - 2 * p["w_term_v"] * v[N] + p["w_term_c"],
            p["w_kin"] * short + SHORT_CURVATURE_KJ * cp.square(short),
        ]
        self.e = (e2, e3, e4)
        self.constraints = cons
        self.problem = cp.Problem(cp.Minimize(cp.sum(cp.hstack(cost_terms))), cons)

    def _power_cost(self, shape, v, F, n, cons):
        """The fuel-power stage cost dt·Σ P (paper eq. 7a): the QCQP epigraph of the paper or the
        "qp" form with P_max by tangent cuts; appends its constraints to ``cons``."""
        p, N, dt = self.p, self.shape.horizon, self.const.dt_s
        P = cp.Parameter
        vk = v[:-1]
        if shape.power_form == "qcqp":
            Pw = cp.Variable(N, nonneg=True, name="P")  # P_ICE ≥ 0: otherwise switching off is rewarded
            f_app = (p["x00"] + cp.multiply(p["x10"], vk) + cp.multiply(p["x01"], F)
                     + cp.square(cp.multiply(p["alpha"], vk) + cp.multiply(p["beta"], F))
                     + cp.square(cp.multiply(p["gamma"], F)))
            if n is not None:
                cons += [f_app - cp.multiply(p["p_max"], 1 - n) <= Pw, Pw <= cp.multiply(p["p_max"], n)]
            else:
                cons += [f_app <= Pw, Pw <= p["p_max"]]
            return_value = dt * cp.sum(Pw)
            self.power = Pw
            self.w = None
        else:
            K = CUTS_PER_STEP
            p["cut_c0"] = P((N, K))
            p["cut_cv"] = P((N, K))
            p["cut_cf"] = P((N, K))
            if n is not None:
                w = cp.Variable(N, name="w")  # w = n·v, exact for binary n (McCormick)
                # bounds of v_0..v_{N-1} implied by the constraints (reachable set, see
                # speed_envelope): the tighter they are, the tighter the node relaxations
                p["w_lo"], p["w_hi"] = P(N), P(N)
                lo, hi = p["w_lo"], p["w_hi"]
                cons += [w <= cp.multiply(hi, n), w >= cp.multiply(lo, n),
                         w <= vk - lo + cp.multiply(lo, n), w >= vk - hi + cp.multiply(hi, n)]
                on_term = cp.multiply(p["x00"], n)
            else:
                w = vk
                on_term = p["x00"]
            power = (on_term + cp.multiply(p["x10"], w) + cp.multiply(p["x01"], F)
                     + cp.square(cp.multiply(p["alpha"], w) + cp.multiply(p["beta"], F))
                     + cp.square(cp.multiply(p["gamma"], F)))
            return_value = dt * cp.sum(power)
            on_col = n if n is not None else np.ones(N)
            for j in range(K):
                cons.append(cp.multiply(p["cut_c0"][:, j], on_col) + cp.multiply(p["cut_cv"][:, j], w)
                            + cp.multiply(p["cut_cf"][:, j], F) <= 0)
            self.power = power
            self.w = w
        return return_value

    def compiled(self):
        """The problem compiled once for ``DAQP_BNB`` (``mpc.compiled.CompiledProblem``), or None."""
        if not hasattr(self, "_compiled"):
            try:
                from .compiled import CompiledProblem

                self._compiled = CompiledProblem(self.problem)
            except (ImportError, ValueError, cp.error.SolverError):
                self._compiled = None
        return self._compiled

    # -- per step -----------------------------------------------------------------------------
    def set(self, inst: Instance) -> None:
        """Write one instance into the parameters (no recompilation: DPP)."""
        p = self.p
        dt = self.const.dt_s
        N = self.shape.horizon
        _put(p["v0"], float(inst.v0_mps))
        _put(p["d0"], float(inst.d0_m))
        _put(p["s0"], float(inst.s0_m))
        _put(p["f_prev"], float(inst.f_prev_kN))
        _put(p["n_prev"], float(inst.n_prev))
        vp = np.asarray(inst.vp_mps, float)
        _put(p["vp_trap"], dt / 2 * (vp[:-1] + vp[1:]))
        _put(p["v_min"], np.asarray(inst.v_min_mps, float))
        _put(p["v_max"], np.asarray(inst.v_max_mps, float))
        root = float(np.sqrt(max(inst.w_ref, 0.0)))
        _put(p["w_ref_sqrt"], root)
        _put(p["v_ref_scaled"], root * np.asarray(inst.v_ref_mps, float))
        w_t = max(float(inst.w_term), 0.0)
        _put(p["w_term"], w_t)
        _put(p["w_term_v"], w_t * float(inst.v_term_mps))
        _put(p["w_term_c"], w_t * float(inst.v_term_mps) ** 2)
        _put(p["w_restart"], float(inst.w_restart))
        _put(p["w_kin"], max(float(inst.w_kinetic), 0.0))
        _put(p["gap_relief"], np.zeros(N) if inst.gap_relief_m is None else np.asarray(inst.gap_relief_m, float))
        _put(p["v_kin"], float(inst.v_term_mps))
        _put(p["c"], -dt / self.const.m_eq_t * (np.asarray(inst.resist_kN, float) + self.const.aero_offset_kN))
        for key in ("x00", "x10", "x01", "alpha", "beta", "gamma"):
            _put(p[key], getattr(inst, key))
        _put(p["ft_max"], np.asarray(inst.ft_max_kN, float))
        _put(p["p_max"], np.asarray(inst.p_max_kW, float))
        _put(p["w_gap"], float(inst.w_gap))
        _put(p["w_stop"], float(inst.w_stop))
        if "w_lo" in p:
            lo, hi = speed_envelope(self.const, inst)
            _put(p["w_lo"], lo[:-1])
            _put(p["w_hi"], hi[:-1])
        if "cut_c0" in p:
            K = CUTS_PER_STEP
            if inst.cut_c0 is None:
                inst.cut_c0, inst.cut_cv, inst.cut_cf = -np.ones((N, K)), np.zeros((N, K)), np.zeros((N, K))
            _put(p["cut_c0"], np.asarray(inst.cut_c0, float))
            _put(p["cut_cv"], np.asarray(inst.cut_cv, float))
            _put(p["cut_cf"], np.asarray(inst.cut_cf, float))

    def plan(self, status: str = "optimal") -> Plan:
        """The current variable values as a Plan (call after a successful solve)."""
        N = self.shape.horizon
        n = np.round(self.n.value) if self.n is not None else np.ones(N)
        return Plan(
            v_mps=np.asarray(self.v.value, float).copy(),
            traction_kN=np.maximum(np.asarray(self.F.value, float), 0.0),
            brake_kN=np.maximum(np.asarray(self.B.value, float), 0.0),
            engine_on=n.astype(float),
            gap_m=np.asarray(self.d.value, float).copy(),
            stop_m=np.asarray(self.s.value, float).copy(),
            objective=float(self.problem.value) if self.problem.value is not None else float("nan"),
            status=status,
        )

    def max_violation(self) -> float:
        """Largest constraint violation of the current values (never trust a status alone)."""
        worst = 0.0
        for c in self.constraints:
            try:
                viol = c.violation()
            except (ValueError, TypeError):
                return float("inf")
            if viol is None or not np.all(np.isfinite(viol)):  # NaN would compare as "no violation"
                return float("inf")
            worst = max(worst, float(np.max(viol)) if np.size(viol) else 0.0)
        if self.n is not None:
            if self.n.value is None or not np.all(np.isfinite(self.n.value)):
                return float("inf")
            worst = max(worst, float(np.max(np.abs(self.n.value - np.round(self.n.value)))))
        return worst


def _put(param: cp.Parameter, value) -> None:
    """Set a parameter value after the checks CVXPY's setter makes (shape, finite, sign), at
    a tenth of its cost (~3 µs instead of ~40 µs; a step sets ~25 parameters)."""
    arr = np.asarray(value, dtype=float)
    if arr.shape != param.shape:
        if arr.size != param.size:
            raise ValueError(f"parameter {param.name()}: shape {arr.shape}, expected {param.shape}")
        arr = arr.reshape(param.shape)
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"parameter {param.name()}: non-finite value")
    if param.attributes["nonneg"] and np.any(arr < 0):
        raise ValueError(f"parameter {param.name()} must be nonnegative")
    param.save_value(arr)


def speed_envelope(const: VehicleConstants, inst: Instance) -> tuple[np.ndarray, np.ndarray]:
    """Bounds on v_0..v_N that every feasible plan satisfies (N+1 each, m/s).

    Forward reachability of the constraints themselves: v_{k+1} ≤ min(v_max, v_k + a_max ΔT,
    a v_k + b F_max + c_k) and v_{k+1} ≥ max(v_min, a v_k − b B_max + c_k), with a > 0 so the
    recursion on the bounds is exact. Being implied, they change no solution; they tighten
    the McCormick rows of w = n·v (from [0, v_max] to a band around v_0 in early steps),
    which halves the branch & bound nodes at N = 15 (measured). A small outward margin keeps
    float rounding from cutting off the extreme plans.
    """
    dt = const.dt_s
    a = 1.0 - dt * const.aero_slope_kN_per_mps / const.m_eq_t
    b = dt / const.m_eq_t
    c = -dt / const.m_eq_t * (np.asarray(inst.resist_kN, float) + const.aero_offset_kN)
    N = c.size
    lo = np.empty(N + 1)
    hi = np.empty(N + 1)
    lo[0] = hi[0] = float(inst.v0_mps)
    for k in range(N):
        hi[k + 1] = min(inst.v_max_mps[k], hi[k] + const.accel_max_mps2 * dt,
                        a * hi[k] + b * inst.ft_max_kN[k] + c[k])
        lo[k + 1] = max(inst.v_min_mps[k], a * lo[k] - b * const.brake_max_kN + c[k])
        hi[k + 1] = max(hi[k + 1], lo[k + 1])  # an infeasible instance stays infeasible elsewhere
    margin = 1e-6 * (1.0 + np.abs(hi))
    lo[1:] -= margin[1:]
    hi[1:] += margin[1:]
    return lo, hi


def gear_arrays(gears, gear_index: np.ndarray) -> dict[str, np.ndarray]:
    """Per-step f_app coefficients (kW; v m/s, F kN), Hessian factors and limits for given gears.

    ``gears`` is the bus model's list of ``GearFit``; ``gear_index`` holds 0-based indices.
    """
    keys = ("x00", "x10", "x01", "alpha", "beta", "gamma", "ft_max_kN", "p_max_kW")
    table = {k: [] for k in keys}
    for g in gear_index:
        fit = gears[int(g)]
        c = fit.coef
        x20, x11, x02 = c["x20"], c["x11"], c["x02"]
        alpha = np.sqrt(max(x20, 0.0))
        beta = x11 / (2 * alpha) if alpha > 1e-12 else 0.0
        gamma = np.sqrt(max(x02 - beta**2, 0.0))
        for k, val in zip(keys, (c["x00"], c["x10"], c["x01"], alpha, beta, gamma,
                                 fit.ft_max_N / 1000.0, fit.p_max_kW)):
            table[k].append(val)
    return {k: np.asarray(v, float) for k, v in table.items()}


def f_app_kW(coef, v_mps, f_kN):
    """f_app(v, F) = x00 + x10 v + x01 F + (α v + β F)² + (γ F)² in kW (F in kN) from the
    per-step coefficients in ``coef`` (a mapping: ``gear_arrays``' dict, a cut's row, or
    ``vars(instance)``); scalars or arrays."""
    lin = coef["alpha"] * v_mps + coef["beta"] * f_kN
    return coef["x00"] + coef["x10"] * v_mps + coef["x01"] * f_kN + lin ** 2 + (coef["gamma"] * f_kN) ** 2


def tangent_cut(fit_row: dict, v_mps: float, f_kN: float) -> tuple[float, float, float]:
    """Outer-approximation cut of f_app(v, F) ≤ P_max at (v, F), as c0·n + cv·w + cF·F ≤ 0.

    ``fit_row`` holds scalars x00, x10, x01, alpha, beta, gamma, p_max_kW. From
    f(v̄,F̄) + ∇f·((v,F) − (v̄,F̄)) ≤ f(v,F) ≤ P_max, multiplied by n with w = n v, F = n F.
    """
    a, b, g = fit_row["alpha"], fit_row["beta"], fit_row["gamma"]
    lin = a * v_mps + b * f_kN
    f_val = f_app_kW(fit_row, v_mps, f_kN)
    gv = fit_row["x10"] + 2 * a * lin
    gf = fit_row["x01"] + 2 * b * lin + 2 * g * g * f_kN
    c0 = f_val - gv * v_mps - gf * f_kN - fit_row["p_max_kW"]
    return float(c0), float(gv), float(gf)
