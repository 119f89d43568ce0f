"""Observation -> Command: HMPC-EACC (paper eq. 7/8) and the baseline MPC (eq. 9).

Both controllers are one class, ``MPCController``, configured by ``MPCSettings.formulation``;
the problems come from the one builder (``mpc.builder``). Per step:

1. mode logic — follow the leader within sensor range, otherwise drive free on the
   green-wave reference (HMPC) or the set speed (baseline); a stop target (a light that must
   be stopped for, or the next bus stop: ``mpc.targets``) activates d_ITS ≥ 0 and the
   stop-line term ζ5;
2. the instance — lead prediction (PMPC / FTMPC / constant-accel), grade and speed limits at
   the positions of the previous plan, the gear per horizon step from the previous plan's
   speeds (hence f_app coefficients, P_max, F_t,max);
3. solve, check, and on any failure the fallback chain (``Command.fallback_level``):
   1 previous plan shifted, 2 engine-on continuous QP, 3 safe stopping law.
"""

from __future__ import annotations

import dataclasses
import logging
import time

import numpy as np

from .. import spat
# Below STANDSTILL_MPS a predicted horizon step counts as standing (with start-stop: no rolling
# or uphill resistance): the fuel accounting's own standstill speed, so a plan the model lets
# stand engine-off is one the accounting counts as standing (a private 0.1 m/s let the bus crawl
# engine-off up +2 % at 0.08 m/s, which the accounting saw as needing traction).
from ..bus.fuel import STANDSTILL_MPS
from . import solvers
from .builder import (FAR_M, CUTS_PER_STEP, Instance, MPCProblem, Plan, ProblemShape, VehicleConstants,
                      f_app_kW, gear_arrays, stop_chords, tangent_cut)
from .observation import Command, LeaderObs, Observation
from .prediction import predict_lead_speeds
from .settings import MPCSettings
from .targets import StopTarget, stop_target

log = logging.getLogger(__name__)

#: Distance beyond which the stop-line pull ζ5 is scaled down as (STOP_PULL_M / s0)².
STOP_PULL_M = 15.0
#: Real-time mode only (``MPCSettings.realtime`` without ``solver_time_limit_ms``): the share of
#: the control step ΔT the main solve may search; on expiry it returns its best plan with the
#: proven gap. The rest of the 200 ms step covers the root bound, polishing and unpacking
#: (measured ≤ 15 ms at N = 25). The default mode is deterministic: no limit, no clock.
REALTIME_BUDGET_FRACTION = 0.85
#: A cut of f_app ≤ P_max is seeded where f_app at the seed point is above (1 − this)·P_max.
CUT_SEED_MARGIN = 0.25
#: ``solve_instance``'s default: :meth:`MPCController.time_limit_ms` (None when deterministic).
AUTO = "auto"
#: The terminal stop chords cover speeds up to this factor × the bus top speed (a bus can enter
#: a step above its cap by the speed limit's own step; the chords must bound it there too).
STOP_CHORD_SPEED_FACTOR = 1.25
#: Lead prediction: no leader is predicted faster than this [m/s] (144 km/h: above any urban
#: limit, a bound for a noisy speed measurement, not a behaviour).
LEAD_SPEED_CAP_MPS = 40.0
#: A relaxed safe gap (``MPCController._gap_relief``) leaves this much room beyond the comfortable
#: braking plan that meets it exactly (solver tolerances must not make that plan infeasible).
GAP_RELIEF_MARGIN_M = 0.05
#: A plan counts as exceeding P_max only by more than this [kW] (0.25 % of the 210 kW engine:
#: below what the per-gear fuel-power fit resolves, its RMSE is 6-17 kW).
POWER_VIOLATION_TOL_KW = 0.5
#: Cut rounds of the "qp" power form per step: each replaces the weaker cut at a violating step
#: by the tangent there; four bound a step's work when the limit binds at several steps (the
#: plan of the last round is used, its P_max excess logged).
MAX_CUT_ROUNDS = 4
#: Fallback level 1 (the shifted previous plan) only while the bus is where that plan expected:
#: its speed within this [m/s] of the plan's (one step at 2.5 m/s² of disagreement).
SHIFT_SPEED_TOL_MPS = 0.5
#: ... and only while the shifted plan can still stop at the stop target braking up to this
#: factor × the comfortable deceleration (a fallback may brake a little harder than planned).
SHIFT_STOP_DECEL_FACTOR = 1.2
#: Fallback level 3 (the safe stopping law) brakes up to this factor × the MPC's brake limit
#: (3 m/s² → 4.5 m/s², SUMO's default passenger-car decel; a bus's emergency decel is ~7 m/s²).
SAFE_STOP_DECEL_FACTOR = 1.5


def realtime_budget_ms(dt_s: float) -> float:
    """Search budget per control step of ``dt_s`` seconds in real-time mode, in ms."""
    return REALTIME_BUDGET_FRACTION * dt_s * 1000.0


def _resolve_solver(settings: MPCSettings) -> tuple[str, str]:
    """(solver name, power form) for the main problem of this formulation."""
    from ..errors import InputError

    switching = settings.formulation == "hmpc"
    name = settings.solver.upper()
    if name != "DEFAULT":
        # a solver that is not installed (or cannot solve this problem class) would fail every
        # step and the run would silently drive on fallbacks: refuse it before anything starts
        kinds = ("miqp", "miqcqp") if switching else ("convex", "miqp", "miqcqp")
        usable = sorted({n for k in kinds for n in solvers.installed(k)}
                        | ({"DAQP"} if not switching and "DAQP" in solvers.cp.installed_solvers() else set()))
        if name in ("OSQP", "DAQP") and switching:
            raise InputError(f"solver {name} cannot solve the mixed-integer HMPC problem; use SCIP, GUROBI or DAQP_BNB")
        if name not in usable:
            present = (name in solvers.cp.installed_solvers() and name != "GUROBI") or (
                name == "GUROBI" and solvers._gurobi_usable()) or solvers.custom_solver(name) is not None
            why = f"cannot solve the {settings.formulation} problem" if present else "is not installed or not usable"
            raise InputError(f"solver {settings.solver} {why}; usable here: {', '.join(usable)}")
    if name == "DEFAULT":
        if switching:
            fast = solvers.installed("miqp")
            if "DAQP_BNB" in fast:
                return "DAQP_BNB", "qp"
            return solvers.installed("miqcqp")[0], "qcqp"
        # the engine-on QP through the same compiled path (no bits: one DAQP solve per cut
        # round); measured on the recorded corridor steps equal to CLARABEL's QCQP optimum
        # (sumo-eacc bench: |gap| <= 9.4e-7) at 1.3-2.2x its speed
        if "DAQP_BNB" in solvers.installed("miqp"):
            return "DAQP_BNB", "qp"
        return "CLARABEL", "qcqp"
    if name == "DAQP_BNB":
        return name, "qp"
    if name in ("OSQP", "DAQP"):
        return name, "qp"
    return name, "qcqp"


def braking_envelope(distance_m: np.ndarray, limit_mps: np.ndarray, decel_mps2: float) -> np.ndarray:
    """The speed limit at each knot lowered to what still reaches every later (lower) limit
    braking at ``decel_mps2``: env_i = min(lim_i, √(env_{i+1}² + 2 b (s_{i+1} − s_i)))."""
    d = np.asarray(distance_m, float)
    env = np.asarray(limit_mps, float).copy()
    for i in range(len(env) - 2, -1, -1):
        env[i] = min(env[i], float(np.sqrt(env[i + 1] ** 2 + 2.0 * decel_mps2 * max(d[i + 1] - d[i], 0.0))))
    return env


class MPCController:
    """HMPC-EACC (``formulation="hmpc"``) or the baseline (``"baseline"``); one instance per bus."""

    def __init__(self, settings: MPCSettings | None = None, bus_model=None):
        from ..bus.model import load_bus_model

        self.settings = settings or MPCSettings()
        s = self.settings
        self.model = bus_model or load_bus_model()
        self.name = s.formulation
        self.horizon = s.horizon
        self.dt_s = s.dt_s
        self.switching = s.formulation == "hmpc"
        p = self.model.params
        m_eq_t = p.equivalent_mass_kg / 1000.0
        aero = self.model.aero if s.aero == "fitted" else None
        if aero is None:
            from ..bus.resistance import aero_linearization

            aero = aero_linearization(p, "paper")
        k_aero = 0.5 * p.air_density_kg_m3 * p.frontal_area_m2 * p.drag_coefficient / 1000.0  # kN per m²/s²
        self.k_aero_kN_s2_m2 = k_aero
        self.const = VehicleConstants(
            dt_s=s.dt_s, m_eq_t=m_eq_t, aero_slope_kN_per_mps=k_aero * aero.p1,
            aero_offset_kN=k_aero * aero.p2, brake_max_kN=s.max_brake_decel_mps2 * m_eq_t,
            accel_max_mps2=s.max_accel_mps2,
            stop_chords=stop_chords(s.comfort_decel_mps2, max(s.max_speed_mps, 1.0) * STOP_CHORD_SPEED_FACTOR))
        self.solver, form = _resolve_solver(s)
        self.switch_kJ = s.weights.switch + 0.5 * self.restart_kJ()
        # the best efficiency wheel energy can be bought at (engine map's best point × drivetrain)
        self.eta_buy = float(self.model.engine.max_efficiency()) * self.model.params.transmission_efficiency
        weights = dataclasses.replace(s.weights, switch=self.switch_kJ)
        self._common = (self.const, weights, s.d_min_m, s.h_s_s, s.d_max_m, s.h_c_s, s.delta_ft_max_N / 1000.0,
                        s.stop_tolerance_m)
        self.problem = self.make_problem(ProblemShape(s.horizon, self.switching, form))
        self.fallback_problem = self.make_problem(ProblemShape(s.horizon, False, "qcqp"))
        self.fallback_solver = solvers.installed("convex")[0]
        if self.solver == "DAQP_BNB":
            self.problem.compiled()  # compile now, not inside the first real-time step
        self.reset()

    def restart_kJ(self) -> float:
        """Fuel energy of one engine restart under the run's fuel accounting [kJ] (0 for the
        baseline, whose engine never stops while it drives)."""
        if not self.switching:
            return 0.0
        from ..bus.fuel import FuelAccounting

        grams = FuelAccounting(start_stop=self.settings.start_stop,
                               restart_fuel_g=self.settings.restart_fuel_g).restart_g(self.model)
        return grams * self.model.engine.lhv_J_per_g / 1000.0

    def make_problem(self, shape: ProblemShape) -> MPCProblem:
        """An ``MPCProblem`` of another shape with this controller's constants and weights."""
        return MPCProblem(shape, *self._common)

    # ------------------------------------------------------------------------------------------
    def reset(self) -> None:
        self.prev_plan: Plan | None = None
        self.prev_kicked: np.ndarray | None = None  # the steps of prev_plan planned kicked down
        self._kicked: np.ndarray | None = None
        self.plan_age = 0
        self.n_applied = 1.0
        self.f_applied_kN = 0.0
        self.last_instance: Instance | None = None
        self.last_result: solvers.SolveResult | None = None
        self.amber_stop = ""  # the light whose amber the amber rule decided to stop for (mpc.targets)

    # ------------------------------------------------------------------------------------------
    def build_instance(self, obs: Observation) -> tuple[Instance, str, StopTarget | None, float]:
        """The numbers of this step's MPC (pure function of obs, the previous plan and the previous
        step's amber decision, ``amber_stop``)."""
        s = self.settings
        N, dt = s.horizon, s.dt_s
        v0 = max(float(obs.speed_mps), 0.0)
        # predicted speeds/positions from the previous plan (shifted), else constant speed
        if self.prev_plan is not None and self.plan_age + 1 < len(self.prev_plan.v_mps):
            prev_v = self.prev_plan.v_mps[1 + self.plan_age:]
            prev_v = np.concatenate([prev_v, np.full(N + 1 - len(prev_v), prev_v[-1])])[: N + 1]
            prev_v = prev_v.copy()
            prev_v[0] = v0
        else:
            prev_v = np.full(N + 1, v0)
        pos = np.concatenate([[0.0], np.cumsum(dt / 2 * (prev_v[:-1] + prev_v[1:]))])
        # the limits ahead, lowered where a lower limit follows within comfortable braking
        # (a bus at 13.9 m/s saw a drop to 8.3 m/s only 22 m before it, inside its 1.6 s
        # horizon, and could not brake for it: level-3 fallbacks)
        envelope = braking_envelope(obs.profile_distance_m, obs.profile_speed_limit_mps, s.comfort_decel_mps2)
        limits = np.minimum(np.interp(pos[1:], obs.profile_distance_m, envelope), s.max_speed_mps)
        v_cap = float(min(obs.speed_limit_at(np.array([0.0]))[0], s.max_speed_mps))
        # the grade over each step: the mean of its start and end grade, the rule by which the fuel
        # accounting charges each trace step (cosim.accounting.step_mean_grade, SUMO's getSlope at
        # both ends), so a glide the MPC plans with the engine off needs no traction in the trace
        ends = obs.grade_at(pos)
        grade = 0.5 * (ends[:-1] + ends[1:])
        p = self.model.params
        resist_kN = (p.rolling_coefficient * p.mass_kg * p.gravity_m_s2 * np.cos(grade)
                     + p.mass_kg * p.gravity_m_s2 * np.sin(grade)) / 1000.0
        # the linear aero model ψ1 v + ψ0 made exact at the predicted speed (its error there joins
        # the per-step disturbance; the slope stays a constant of the model): a glide planned
        # with the fitted line at 13.9 m/s, where it is 120 N below ½ρAc_w v², needed traction
        # with the engine off on 16 % of following_straight's engine-off steps
        c = self.const
        v_bar = np.maximum(prev_v[:-1], 0.0)
        resist_kN = resist_kN + (self.k_aero_kN_s2_m2 * v_bar ** 2
                                 - (c.aero_slope_kN_per_mps * v_bar + c.aero_offset_kN))
        if s.start_stop == "on":
            # A standing bus is held by static friction / its brakes: resistance cannot push it
            # backwards (else standing still needs traction, i.e. the engine on). Downhill forces
            # that would roll it forward stay and must be braked. With start_stop "off" the
            # paper's model stands: rolling and uphill resistance at v = 0, so a standing bus
            # holds itself with traction and its engine stays on (as the accounting idles it).
            resist_kN = np.where(prev_v[:-1] < STANDSTILL_MPS, np.minimum(resist_kN, 0.0), resist_kN)
        gears, ft_max_N = self._gears(prev_v)
        g = gear_arrays(self.model.gears, gears)
        if ft_max_N is not None:   # kickdown: a kicked-down step's limit is its gear's full load
            g["ft_max_kN"] = ft_max_N / 1000.0

        stop, v_ref, mode, self.amber_stop = stop_target(s, self.switching, obs, v_cap, self.amber_stop)
        leader = obs.leader
        following = leader is not None and leader.gap_m <= s.sensor_range_m
        if following:
            vp, used = predict_lead_speeds(leader, N, dt, s.prediction, v_cap_mps=LEAD_SPEED_CAP_MPS)
            d0 = float(leader.gap_m)
            mode = f"follow-{used}" + ("" if stop is None else "+" + mode)
        else:
            vp = np.full(N + 1, max(v_cap, v0))
            d0 = FAR_M
        w = s.weights
        w_gap = w.gap_m2 if following else 0.0
        if following:
            w_ref = 0.0  # paper: ζ6 off while following
        else:
            w_ref = w.speed_ref_mps2
        s0 = FAR_M
        w_stop = 0.0
        if stop is not None:
            s0 = max(stop.distance_m, 0.0)
            w_stop = w.stop_line_m2 * min(1.0, (STOP_PULL_M / max(s0, 1e-3)) ** 2)
        # the speed the bus must reach after the horizon: the reference, and not faster than
        # the leader it follows
        v_goal = min(v_ref, v_cap, float(vp[-1])) if following else min(v_ref, v_cap)
        w_term, v_term, w_restart = self._cost_to_go(v0, v_goal, s0)
        # the kinetic energy to buy is the free-driving bus's affair: behind a leader the leader
        # sets the pace (FTMPC holds a braking leader's speed, and pricing the catch-up closed
        # the gap to a leader stopping at a red until the safe gap was infeasible)
        w_kinetic = self._kinetic_to_go(v0, v_term) if w_term > 0.0 and not following else 0.0
        gap_relief = self._gap_relief(v0, d0, vp, resist_kN, leader) if following else None
        inst = Instance(
            v0_mps=v0, d0_m=d0, s0_m=s0, f_prev_kN=self.f_applied_kN, n_prev=self.n_applied,
            vp_mps=vp, v_min_mps=np.zeros(N), v_max_mps=np.maximum(limits, 0.1),
            v_ref_mps=np.full(N, min(v_ref, v_cap)), resist_kN=resist_kN,
            x00=g["x00"], x10=g["x10"], x01=g["x01"], alpha=g["alpha"], beta=g["beta"], gamma=g["gamma"],
            ft_max_kN=g["ft_max_kN"], p_max_kW=g["p_max_kW"], w_gap=w_gap, w_stop=w_stop, w_ref=w_ref,
            w_term=w_term, v_term_mps=v_term, w_restart=w_restart, w_kinetic=w_kinetic, gear_index=gears,
            gap_relief_m=gap_relief)
        if self.problem.shape.power_form == "qp":
            self._seed_cuts(inst, prev_v, g)
        return inst, mode, stop, float(min(v_ref, v_cap))

    def _gears(self, prev_v: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """The gear of each horizon step at the previous plan's speeds: (0-based gears, traction
        limit [N] or None for the gears' fitted F_t,max). ``gear_prediction = "light-load"``: the
        rule's gear; ``"kickdown"``: kicked down where the previous plan's traction there reached
        its gear's limit (``BusModel.kickdown_gears``; without a previous plan: the rule)."""
        N = self.horizon
        if self.settings.gear_prediction == "light-load":
            self._kicked = None
            return self.model.gears_for_speeds(prev_v[:-1]), None
        demand = np.zeros(N)
        kicked = np.zeros(N, bool)
        if self.prev_plan is not None:
            demand = 1000.0 * _shifted(self.prev_plan.traction_kN, self.plan_age + 1, N, 0.0)
            if self.prev_kicked is not None:
                kicked = _shifted(self.prev_kicked, self.plan_age + 1, N, False).astype(bool)
        a_max, dt = self.settings.max_accel_mps2, self.settings.dt_s
        gears, kicked, ft_max_N = self.model.kickdown_gears(prev_v[:-1], demand, a_max, kicked=kicked,
                                                            v_end_mps=prev_v[1:] + a_max * dt)
        self._kicked = kicked
        return gears, ft_max_N

    def _gap_relief(self, v0: float, d0: float, vp: np.ndarray, resist_kN: np.ndarray,
                    leader: LeaderObs | None = None) -> np.ndarray | None:
        """How far the hard safe gap is relaxed at each horizon step (``Instance.gap_relief_m``),
        or None (not at all) while some plan from the measured state keeps it.

        No plan keeps d_k >= d_s(v_k) = d_min + h_s v_k from the first step when the measured gap is
        already below d_s (a car cutting in, a vehicle merging in front inside a junction at ~3 m,
        a bus inserted close behind a car), nor later when the leader brakes to a stop harder than
        the bus can follow (a car stopping to yield at 3 m/s²: the bus at 11 m/s 23.5 m behind
        needed 3.1 m/s² > its 3.0): the problem was infeasible and the bus got a shifted old plan
        or the level-3 safe stop (issue 20). Then step k may lack what a reference plan lacks there
        behind the predicted leader, plus ``GAP_RELIEF_MARGIN_M``. When the gap is violated now,
        the reference brakes at ``comfort_decel_mps2`` -- the MPC recovers at least that fast, with
        no emergency stop -- or harder, up to the brake limit, when that would not stop the bus
        d_min behind where the leader would stop (braking as hard as it brakes now, at least
        comfortably). When the gap holds now it brakes at the brake limit (the plan keeping the largest
        d_k - h_s v_k at every step: the relief is 0 wherever the problem was feasible without it,
        and its numbers are then exactly those without it)."""
        s = self.settings
        N, dt = s.horizon, s.dt_s
        vp = np.asarray(vp, float)[: N + 1]
        if d0 < s.d_min_m + s.h_s_s * v0:
            v_l = float(vp[0])
            b_l = max(s.comfort_decel_mps2, -float(leader.accel_mps2) if leader is not None else 0.0)
            room = d0 + v_l * v_l / (2.0 * b_l) - s.d_min_m
            need = v0 * v0 / (2.0 * room) if room > 1e-6 else float("inf")
            decel = min(max(s.comfort_decel_mps2, need), s.max_brake_decel_mps2)
            v = np.maximum(v0 - decel * dt * np.arange(N + 1), 0.0)
        else:   # the bus's own model at full brake, no traction (builder: v' = a v + b (F - B) + c)
            c = self.const
            a, b = 1.0 - dt * c.aero_slope_kN_per_mps / c.m_eq_t, dt / c.m_eq_t
            drift = -b * (np.asarray(resist_kN, float) + c.aero_offset_kN)
            v = np.empty(N + 1)
            v[0] = v0
            for k in range(N):
                v[k + 1] = max(0.0, a * v[k] - b * c.brake_max_kN + drift[k])
        d = d0 + np.concatenate([[0.0], np.cumsum(dt / 2 * (vp[:-1] + vp[1:] - v[:-1] - v[1:]))])
        short = s.d_min_m + s.h_s_s * v[1:] - d[1:]
        if not np.any(short > 0.0):
            return None
        return np.where(short > 0.0, short + GAP_RELIEF_MARGIN_M, 0.0)

    def _kinetic_to_go(self, v0: float, v_term: float) -> float:
        """w_kinetic [kJ per m/s]: the fuel of the kinetic energy still to buy after the horizon,
        per m/s of speed short of v_term, m_eq v̄ / (η_max η_trans), v̄ = (v0 + v_term)/2 (see
        :meth:`_cost_to_go`)."""
        return self.const.m_eq_t * 0.5 * (v0 + v_term) / self.eta_buy

    def _cost_to_go(self, v0: float, v_goal: float, s0: float) -> tuple[float, float, float]:
        """Terminal cost-to-go of the tracking term: (w_term, v_term, w_restart).

        Beyond the horizon the bus still has to reach ``v_goal`` (the reference speed; while
        following, not above the leader's predicted speed at the horizon's end), at best at
        ``max_accel_mps2``; the stage cost ζ6 (v − v_ref)² it pays on the way is the cost-to-go
        V(v_N) = ζ6 Σ_j (δ − j a ΔT)² ≈ ζ6 δ³ / (3 a ΔT), δ = v_term − v_N ≥ 0. Without it a short
        horizon sees only the fuel and the switching cost of a launch, not its payoff: a bus
        standing with the engine off before a green light found standing "optimal" at N = 8
        (docs/design.md, "Cost-to-go"). V is cubic; the builder takes the convex quadratic
        w_term (v_N − v_term)² with the slope of V at the measured speed, w_term =
        ζ6 δ0 / (2 a ΔT), δ0 = v_term − v0 (0 at the reference speed: cruising and gliding near
        v_ref are left as they were). With a stop ahead the bus cannot pass it faster than it can
        still stop there: v_term = min(v_ref, √(2 b_comfort s0)) (0 at a stop line). A switching
        controller that ends the horizon with the engine off while below v_term still owes the
        restart: ζ2 (1 − n_{N−1}). While following, ζ6 is off inside the horizon (paper) but the
        cost-to-go keeps it: a bus behind a leader that drives away must still catch up.

        V prices the time the tail needs, not the fuel it burns: the tail's acceleration to
        v_term looked free, so accelerating inside the horizon (real fuel) always lost against
        deferring it to the tail, and every MPC settled 3-4 m/s below its reference (free road,
        13.9 m/s limit: HMPC 9.5, baseline 10.75 m/s; trip times 23-35 % over SUMO's driver).
        The builder therefore adds the fuel of the kinetic energy the tail must still buy,
        w_kinetic · max(0, v_term − v_N) (:meth:`_kinetic_to_go`): accelerating now or later
        then costs the same fuel, and the tracking decides. Both terms exist only below v_term.
        """
        s = self.settings
        v_term = v_goal if s0 >= FAR_M else min(v_goal, float(np.sqrt(2.0 * s.comfort_decel_mps2 * s0)))
        deficit = v_term - v0
        if deficit <= 0.0:
            return 0.0, 0.0, 0.0
        w_term = s.weights.speed_ref_mps2 * deficit / (2.0 * s.max_accel_mps2 * s.dt_s)
        return w_term, v_term, (self.switch_kJ if self.switching else 0.0)

    def _seed_cuts(self, inst: Instance, prev_v: np.ndarray, g: dict) -> None:
        """Cut pool for f_app ≤ P_max: tangents at the previous plan and at full traction, at
        the horizon steps where the limit can bind, i.e. where f_app at that point is within
        ``CUT_SEED_MARGIN`` of P_max. Elsewhere the slot holds the null cut −n ≤ 0, which the
        reduction turns into a bound (no row for DAQP). f_app is convex in F, so at a given
        speed its largest value over [0, F_max] is at F = 0 (≤ P_max by the fit) or at F_max: a
        step whose full-traction value at the predicted speed is far below P_max reaches the
        limit only if its speed moves far from the prediction, and then the cut rounds of
        ``solve_instance`` add the tangent at the plan's point.
        (On the paper corridor the limit never binds: the seeded rows were 12 % of DAQP's.)"""
        N = self.horizon
        c0 = -np.ones((N, CUTS_PER_STEP)); cv = np.zeros_like(c0); cf = np.zeros_like(c0)
        prev_f = np.zeros(N)
        if self.prev_plan is not None:
            tail = self.prev_plan.traction_kN[self.plan_age + 1:]
            prev_f[: len(tail)] = tail[:N]
        v = np.maximum(prev_v[:N], 0.0)
        pts = ((v, prev_f), (v, g["ft_max_kN"]))
        for j, (vv, ff) in enumerate(pts):
            val = f_app_kW(g, vv, ff)
            for k in np.flatnonzero(val >= (1.0 - CUT_SEED_MARGIN) * g["p_max_kW"]):
                row = {key: g[key][k] for key in ("x00", "x10", "x01", "alpha", "beta", "gamma")}
                row["p_max_kW"] = g["p_max_kW"][k]
                c0[k, j], cv[k, j], cf[k, j] = tangent_cut(row, float(vv[k]), float(ff[k]))
        inst.cut_c0, inst.cut_cv, inst.cut_cf = c0, cv, cf

    def _power_violations(self, inst: Instance, plan: Plan) -> list[int]:
        """Horizon steps with the engine on whose plan exceeds P_max by more than POWER_VIOLATION_TOL_KW."""
        val = f_app_kW(vars(inst), plan.v_mps[:-1], plan.traction_kN)
        on = np.asarray(plan.engine_on) >= 0.5
        return [int(k) for k in np.flatnonzero(on & (val > inst.p_max_kW + POWER_VIOLATION_TOL_KW))]

    # ------------------------------------------------------------------------------------------
    def time_limit_ms(self) -> float | None:
        """The solver time limit of a step. Default (deterministic mode): None, no solver looks
        at the clock, so a run gives the same numbers on any machine and load. Real-time mode
        on request: ``solver_time_limit_ms``, else with ``realtime`` the budget
        ``REALTIME_BUDGET_FRACTION`` × ΔT, for whichever solver is configured."""
        s = self.settings
        if s.solver_time_limit_ms is not None:
            return s.solver_time_limit_ms
        if s.realtime:
            return realtime_budget_ms(s.dt_s)
        return None

    def solve_instance(self, inst: Instance, time_limit_ms: float | None | str = AUTO
                       ) -> tuple[Plan | None, solvers.SolveResult]:
        """Solve the main problem for one instance (used by the loop and by the benchmark).

        ``time_limit_ms``: ``AUTO`` = :meth:`time_limit_ms`, None = no limit (no clock: the
        cut rounds then end only when P_max holds or after four rounds). A limit covers all cut
        rounds of the "qp" form together. ``DAQP_BNB`` gets ``settings.solver_options``.
        """
        prob = self.problem
        if time_limit_ms == AUTO:
            time_limit_ms = self.time_limit_ms()
        t_end = None if time_limit_ms is None else time.perf_counter() + time_limit_ms / 1000.0
        extra = {}
        if self.solver == "DAQP_BNB":
            extra.update(self.settings.solver_options.daqp_bnb_kwargs())
        if self.solver == "DAQP_BNB" and self.prev_plan is not None and self.switching:
            shifted = np.concatenate([self.prev_plan.engine_on[1:], self.prev_plan.engine_on[-1:]])
            extra["binary_start"] = shifted
        result = None
        plan = None
        for _ in range(MAX_CUT_ROUNDS):  # cut rounds (qp form); one round for the qcqp form
            t_round = time.perf_counter()
            left_ms = None if t_end is None else max((t_end - t_round) * 1000.0, 1.0)
            prob.set(inst)
            new = solvers.solve(prob, self.solver, left_ms, **extra)
            if not new.usable:  # a later cut round failing keeps the earlier round's plan
                return (plan, result) if plan is not None else (None, new)
            result = new
            plan = prob.plan(result.group)
            if prob.shape.power_form != "qp":
                return plan, result
            bad = self._power_violations(inst, plan)
            if not bad:
                return plan, result
            now = time.perf_counter()
            if t_end is not None and t_end - now < now - t_round:  # no time for another round
                log.info("cut rounds stopped by the time limit: P_max exceeded at %d steps", len(bad))
                return plan, result
            for k in bad:  # replace the weaker cut of step k by the tangent at the violating point
                row = {key: getattr(inst, key)[k] for key in ("x00", "x10", "x01", "alpha", "beta", "gamma")}
                row["p_max_kW"] = inst.p_max_kW[k]
                inst.cut_c0[k, 0], inst.cut_cv[k, 0], inst.cut_cf[k, 0] = tangent_cut(
                    row, float(plan.v_mps[k]), float(plan.traction_kN[k]))
        return plan, result

    def step(self, obs: Observation) -> Command:
        t0 = time.perf_counter()
        s = self.settings
        if obs.dwell_remaining_s > 0.0:  # standing at a bus stop: hold; engine off only with start-stop
            self.prev_plan = None
            self.n_applied = 0.0 if self.switching and s.start_stop == "on" else 1.0
            self.f_applied_kN = 0.0
            return Command(0.0, 0.0, 0.0, 0.0, bool(self.n_applied), self.model.gear_for_speed(0.0) + 1,
                           "dwell", solve_ms=0.0, status="skipped")
        inst, mode, stop, v_ref = self.build_instance(obs)
        self.last_instance = inst
        plan, result = self.solve_instance(inst)
        self.last_result = result
        level = 0
        if plan is None:
            log.info("t=%.1f %s: main solve %s (%s)", obs.time_s, self.name, result.group, result.message)
            plan, level = self._fallback(obs, inst)
        else:
            self.prev_plan, self.plan_age = plan, 0
            self.prev_kicked = self._kicked
        v1 = float(max(plan.v_mps[1], 0.0))
        engine_on = bool(plan.engine_on[0] > 0.5)
        self.n_applied = 1.0 if engine_on else 0.0
        self.f_applied_kN = float(plan.traction_kN[0])
        gear = int(inst.gear_index[0]) + 1  # the rule's gear at the measured speed (prev_v[0] = v0)
        solve_ms = (time.perf_counter() - t0) * 1000.0
        return Command(
            speed_mps=v1, accel_mps2=(v1 - obs.speed_mps) / s.dt_s, traction_N=1000.0 * float(plan.traction_kN[0]),
            brake_N=1000.0 * float(plan.brake_kN[0]), engine_on=engine_on, gear=gear, mode=mode,
            v_ref_mps=v_ref, solve_ms=solve_ms, status=result.group if level == 0 else f"fallback{level}:{result.group}",
            fallback_level=level, stop_target_m=stop.distance_m if stop is not None else float("nan"))

    # ------------------------------------------------------------------------------------------
    def _fallback(self, obs: Observation, inst: Instance) -> tuple[Plan, int]:
        """Level 1 shifted previous plan, 2 engine-on QP, 3 safe stopping law."""
        s = self.settings
        prev = self.prev_plan
        if prev is not None and self.plan_age + 2 < len(prev.v_mps):
            age = self.plan_age + 1
            v_now, v_next = float(obs.speed_mps), float(prev.v_mps[age + 1])
            ok = abs(prev.v_mps[age] - v_now) < SHIFT_SPEED_TOL_MPS
            gap_next = inst.d0_m + s.dt_s / 2 * (inst.vp_mps[0] + inst.vp_mps[1] - v_now - v_next)
            ok &= gap_next >= s.d_min_m + s.h_s_s * v_next
            stop_next = inst.s0_m - s.dt_s / 2 * (v_now + v_next)
            ok &= stop_next >= 0 and spat.could_stop(stop_next, v_next, s.comfort_decel_mps2 * SHIFT_STOP_DECEL_FACTOR)
            if ok:
                self.plan_age = age
                shifted = Plan(prev.v_mps[age:], prev.traction_kN[age:], prev.brake_kN[age:],
                               prev.engine_on[age:], prev.gap_m[age:], prev.stop_m[age:], status="shifted")
                shifted.v_mps = np.concatenate([[v_now], shifted.v_mps[1:]])
                return shifted, 1
        self.fallback_problem.set(inst)
        res = solvers.solve(self.fallback_problem, self.fallback_solver, None)
        if res.usable:
            plan = self.fallback_problem.plan(res.group)
            self.prev_plan, self.plan_age = plan, 0
            self.prev_kicked = self._kicked
            return plan, 2
        self.prev_plan = None
        return self._safe_stop_plan(obs, inst), 3

    def _safe_stop_plan(self, obs: Observation, inst: Instance) -> Plan:
        """Brake: at least comfortably, harder when a stop line or the leader demands it."""
        s = self.settings
        v = max(float(obs.speed_mps), 0.0)
        need = s.comfort_decel_mps2
        if inst.s0_m < FAR_M:
            need = max(need, v * v / (2 * max(inst.s0_m, 0.1)))
        if inst.d0_m < FAR_M:
            vp = float(inst.vp_mps[0])
            closing = max(v - vp, 0.0)
            room = max(inst.d0_m - s.d_min_m, 0.1)
            need = max(need, closing * closing / (2 * room))
        decel = min(need, s.max_brake_decel_mps2 * SAFE_STOP_DECEL_FACTOR)
        v1 = max(0.0, v - decel * s.dt_s)
        N = self.horizon
        vs = np.concatenate([[v], np.full(N, v1)])
        brake = np.full(N, self.const.m_eq_t * decel)
        return Plan(vs, np.zeros(N), brake, np.ones(N) if not self.switching else np.zeros(N),
                    np.full(N + 1, inst.d0_m), np.full(N + 1, inst.s0_m), status="safe-stop")


def _shifted(values, start: int, n: int, empty) -> np.ndarray:
    """``values[start:]`` as n entries: cut, or padded with its last entry (``empty`` if none)."""
    tail = np.asarray(values)[start:][:n]
    pad = tail[-1] if tail.size else empty
    return np.concatenate([tail, np.full(n - tail.size, pad, dtype=tail.dtype if tail.size else None)])


def make_controller(formulation: str, **settings_kw) -> MPCController:
    """Convenience: ``make_controller("hmpc", horizon=15, prediction="ftmpc")``."""
    return MPCController(MPCSettings(formulation=formulation, **settings_kw))
