"""Synthetic HMPC-EACC MIQP instances and a benchmark of the DAQP branch & bound (issue #6).

The family reproduces the structure of the exact ("perspective") MIQP of the paper's MIQCQP
(Sec. IV) in scaled units (v m/s, forces kN, power kW, cost kJ): speed/gap/stop-distance
states, traction F >= 0, brake B >= 0, engine bit n, lifted w = n v (McCormick), slacks
e1..e4, engine power n*f_app(v, F) written exactly as x00 n + x10 w + x01 F + g(w, F) with
g the homogeneous quadratic part, and the power limit f_app <= P_max n as linear tangent cuts.
Parameters are cp.Parameter (DPP), so a family is compiled once and re-solved per instance.

Instances come from a closed loop: a leader with a random speed profile, random grade, green
wave reference speeds and occasional stops; the plan's first input is applied to the same
model and the horizon shifts, so consecutive instances look like what the controller sees.

Usage::

    python tools/bench_miqp.py --N 8 15 25 --count 300 [--scip 60] [--time-limit 0.2]
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass

import cvxpy as cp
import numpy as np

DT = 0.2
M_EQ = 15000.0  # kg
B_GAIN = DT / M_EQ * 1e3  # (m/s) per kN per step
V_BOUND = 20.0  # global speed bound (m/s) used by McCormick
B_MAX = 80.0  # kN
DF_MAX = 2.0  # kN per step
D_MIN, H_S = 3.0, 0.6
D_MAX, H_C = 15.0, 1.8

# gear table: (v_lo, v_hi, Ft_max kN, x00, x10, x01, x20, x02, x11, P_max)
GEARS = [
    (0.0, 3.5, 40.0, 7.0, 0.9, 1.55, 0.20, 0.060, 0.14, 210.0),
    (3.0, 6.5, 28.0, 7.5, 0.6, 1.50, 0.10, 0.070, 0.12, 210.0),
    (6.0, 9.5, 20.0, 8.0, 0.45, 1.45, 0.06, 0.080, 0.12, 210.0),
    (9.0, 13.0, 15.0, 8.5, 0.35, 1.40, 0.045, 0.090, 0.11, 210.0),
    (12.5, 99.0, 11.0, 9.0, 0.30, 1.40, 0.035, 0.100, 0.10, 210.0),
]


def gear_for(v):
    for i, g in enumerate(GEARS):
        if v < g[1]:
            return i
    return len(GEARS) - 1


def homog(x20, x02, x11, w, F):
    return x20 * w * w + x02 * F * F + x11 * w * F


@dataclass
class Weights:
    z1: float = 0.05  # brake^2
    z2: float = 2.0  # engine switch
    z3: float = 1.0  # traction-rate slack^2
    z4: float = 0.1  # soft gap slack^2
    z5: float = 2e-3  # stop slack^2 (the slack is the distance to the stop line, m)
    z6: float = 0.5  # (v - vref)^2


class EaccFamily:
    """A DPP CVXPY problem of horizon N; ``set(...)`` fills the parameters of one instance.

    ``switch="abs"`` models zeta2 (n_k - n_{k-1})^2 as zeta2*e1 with e1 >= |n_k - n_{k-1}|
    (equal for binaries, tighter relaxation); ``"square"`` keeps the square.
    ``block``: list of (lo, hi) index ranges in which the engine bit is held (move blocking).
    """

    def __init__(self, N, switch="abs", n_cuts=3, block=None):
        self.N = N
        self.switch = switch
        self.n_cuts = n_cuts
        P = cp.Parameter
        self.p = p = dict(
            v0=P(), d0=P(), s0=P(), n_prev=P(), F_prev=P(nonneg=True),
            vp=P(N + 1), a=P(N), c=P(N), vmax=P(N), vref=P(N), dm=P(), s_lb=P(),
            Ftmax=P(N, nonneg=True), x00=P(N, nonneg=True), x10=P(N, nonneg=True),
            x01=P(N, nonneg=True), r1=P(N), r2=P(N), r3=P(N),
            cw=P((n_cuts, N)), cF=P((n_cuts, N)), cn=P((n_cuts, N)),
            z4=P(nonneg=True), z5=P(nonneg=True), sz6=P(nonneg=True), sz6vref=P(N),
        )
        wts = Weights()
        self.wts = wts
        v = cp.Variable(N + 1, name="v")
        d = cp.Variable(N + 1, name="d")
        s = cp.Variable(N + 1, name="s")
        F = cp.Variable(N, name="F")
        B = cp.Variable(N, name="B")
        n = cp.Variable(N, boolean=True, name="n")
        w = cp.Variable(N, name="w")
        e2 = cp.Variable(N, name="e2")
        e3 = cp.Variable(N, name="e3")
        e4 = cp.Variable(N, name="e4")
        self.x = dict(v=v, d=d, s=s, F=F, B=B, n=n, w=w, e2=e2, e3=e3, e4=e4)
        nprev = cp.hstack([p["n_prev"], n[:-1]])
        Fprev = cp.hstack([p["F_prev"], F[:-1]])
        cons = [
            v[0] == p["v0"], d[0] == p["d0"], s[0] == p["s0"],
            v[1:] == cp.multiply(p["a"], v[:-1]) + B_GAIN * (F - B) + p["c"],
            d[1:] == d[:-1] + DT / 2 * (p["vp"][:-1] + p["vp"][1:] - v[:-1] - v[1:]),
            s[1:] == s[:-1] - DT / 2 * (v[:-1] + v[1:]),
            v[1:] >= 0, v[1:] <= p["vmax"],
            d[1:] >= D_MIN + H_S * v[1:],
            d[1:] <= D_MAX + H_C * v[1:] + e3, e3 >= 0,
            s[1:] >= p["s_lb"], s[1:] - e4 <= p["dm"], e4 >= 0,
            F >= 0, F <= cp.multiply(p["Ftmax"], n), B >= 0, B <= B_MAX,
            F - Fprev <= DF_MAX + e2, Fprev - F <= DF_MAX + e2, e2 >= 0,
            # McCormick for w = n v with 0 <= v <= V_BOUND
            w >= 0, w <= V_BOUND * n, w <= v[:-1], w >= v[:-1] - V_BOUND * (1 - n),
            # power limit f_app <= P_max n as tangent cuts of n*f_app (valid at n = 0 too)
            cp.multiply(p["cw"], cp.vstack([w] * n_cuts))
            + cp.multiply(p["cF"], cp.vstack([F] * n_cuts))
            + cp.multiply(p["cn"], cp.vstack([n] * n_cuts)) <= 0,
        ]
        if block is not None:  # move blocking of the engine bit: n[i] == n[j] in a block
            for lo, hi in block:
                for k in range(lo + 1, hi):
                    cons.append(n[k] == n[lo])
        energy = (cp.sum(cp.multiply(p["x00"], n) + cp.multiply(p["x10"], w) + cp.multiply(p["x01"], F))
                  + cp.sum_squares(cp.multiply(p["r1"], w) + cp.multiply(p["r2"], F))
                  + cp.sum_squares(cp.multiply(p["r3"], F)))
        cost = DT * energy + wts.z1 * cp.sum_squares(B) + wts.z3 * cp.sum_squares(e2)
        cost += p["z4"] * cp.sum_squares(e3) + p["z5"] * cp.sum_squares(e4)
        cost += cp.sum_squares(p["sz6"] * v[1:] - p["sz6vref"])  # z6 (v - vref)^2, DPP form
        if switch == "abs":
            e1 = cp.Variable(N, name="e1")
            self.x["e1"] = e1
            cons += [e1 >= n - nprev, e1 >= nprev - n]
            cost += wts.z2 * cp.sum(e1)
        else:
            cost += wts.z2 * cp.sum_squares(n - nprev)
        self.problem = cp.Problem(cp.Minimize(cost), cons)
        self.cost_expr = cost

    # ------------------------------------------------------------------ parameters
    def set(self, v0, d0, s0, n_prev, F_prev, vp, grade, vmax, vref, stop, dm, gears, z4, z6):
        N, p = self.N, self.p
        p["v0"].value = v0
        p["d0"].value = d0
        p["s0"].value = s0
        p["n_prev"].value = float(n_prev)
        p["F_prev"].value = max(F_prev, 0.0)
        p["vp"].value = np.asarray(vp, float)
        psi = 0.5 * 1.2 * 8.0 * 0.6 * 15.0  # N/(m/s), linearized aero slope
        p["a"].value = np.full(N, 1 - DT / M_EQ * psi)
        mg = 13000 * 9.81
        res_kN = (mg * np.sin(grade) + 0.008 * mg * np.cos(grade) + 0.5 * 1.2 * 8 * 0.6 * (-30.0)) / 1e3
        p["c"].value = -B_GAIN * res_kN
        p["vmax"].value = np.asarray(vmax, float)
        p["vref"].value = np.asarray(vref, float)
        p["dm"].value = dm
        p["s_lb"].value = 0.0 if stop else -1e3
        p["z5"].value = self.wts.z5 if stop else 0.0
        p["z4"].value = z4
        p["sz6"].value = np.sqrt(z6)
        p["sz6vref"].value = np.sqrt(z6) * np.asarray(vref, float)
        self.z6 = z6
        G = np.array([GEARS[g] for g in gears])
        Ft, x00, x10, x01, x20, x02, x11, Pm = (G[:, i] for i in range(2, 10))
        p["Ftmax"].value = Ft
        p["x00"].value = x00
        p["x10"].value = x10
        p["x01"].value = x01
        p["r1"].value = np.sqrt(x20)
        p["r2"].value = x11 / (2 * np.sqrt(x20))
        p["r3"].value = np.sqrt(np.maximum(x02 - x11 ** 2 / (4 * x20), 0.0))
        self.coef = dict(x00=x00, x10=x10, x01=x01, x20=x20, x02=x02, x11=x11, Pmax=Pm, Ftmax=Ft)
        # tangent cuts of x00 n + x10 w + x01 F + g(w,F) <= Pmax n at points z_j
        vhi = np.array([min(GEARS[g][1], V_BOUND) for g in gears])
        pts = [(0.5 * vhi, 0.9 * Ft), (vhi, 0.5 * Ft), (0.25 * vhi, Ft)][: self.n_cuts]
        cw, cF, cn = [], [], []
        for wb, Fb in pts:
            gw = 2 * x20 * wb + x11 * Fb
            gF = 2 * x02 * Fb + x11 * wb
            cw.append(x10 + gw)
            cF.append(x01 + gF)
            cn.append(x00 - homog(x20, x02, x11, wb, Fb) - Pm)
        p["cw"].value = np.array(cw)
        p["cF"].value = np.array(cF)
        p["cn"].value = np.array(cn)

    # ------------------------------------------------------------------ checking
    def values(self):
        return {k: np.asarray(x.value, float) for k, x in self.x.items()}

    def violation(self, x):
        """Max constraint violation of a candidate (dict of arrays) for the current params."""
        p = {k: (np.asarray(q.value, float) if q.value is not None else None) for k, q in self.p.items()}
        v, d, s, F, B, n, w = (x[k] for k in "v d s F B n w".split())
        e2, e3, e4 = x["e2"], x["e3"], x["e4"]
        viol = [
            abs(v[0] - p["v0"]), abs(d[0] - p["d0"]), abs(s[0] - p["s0"]),
            np.abs(v[1:] - (p["a"] * v[:-1] + B_GAIN * (F - B) + p["c"])).max(),
            np.abs(d[1:] - (d[:-1] + DT / 2 * (p["vp"][:-1] + p["vp"][1:] - v[:-1] - v[1:]))).max(),
            np.abs(s[1:] - (s[:-1] - DT / 2 * (v[:-1] + v[1:]))).max(),
            (-v[1:]).max(), (v[1:] - p["vmax"]).max(),
            (D_MIN + H_S * v[1:] - d[1:]).max(), (d[1:] - D_MAX - H_C * v[1:] - e3).max(), (-e3).max(),
            (p["s_lb"] - s[1:]).max(), (s[1:] - e4 - p["dm"]).max(), (-e4).max(),
            (-F).max(), (F - p["Ftmax"] * n).max(), (-B).max(), (B - B_MAX).max(),
            np.abs(n - np.round(n)).max(), (-n).max(), (n - 1).max(),
            (np.abs(F - np.r_[p["F_prev"], F[:-1]]) - DF_MAX - e2).max(), (-e2).max(),
            np.abs(w - n * v[:-1]).max(),
            (p["cw"] * w + p["cF"] * F + p["cn"] * n).max(),
        ]
        if "e1" in x:
            nprev = np.r_[p["n_prev"], n[:-1]]
            viol.append((np.abs(n - nprev) - x["e1"]).max())
        return float(max(viol))

    def true_cost(self, x):
        """The MIQP objective evaluated at a candidate with binary n (perspective form)."""
        p = {k: (np.asarray(q.value, float) if q.value is not None else None) for k, q in self.p.items()}
        c = self.coef
        v, F, B, n, w = x["v"], x["F"], x["B"], np.round(x["n"]), x["w"]
        en = (c["x00"] * n + c["x10"] * w + c["x01"] * F + homog(c["x20"], c["x02"], c["x11"], w, F)).sum()
        nprev = np.r_[p["n_prev"], n[:-1]]
        wt = self.wts
        return float(DT * en + wt.z1 * (B ** 2).sum() + wt.z2 * np.abs(n - nprev).sum()
                     + wt.z3 * (x["e2"] ** 2).sum() + p["z4"] * (x["e3"] ** 2).sum()
                     + p["z5"] * (x["e4"] ** 2).sum() + self.z6 * ((v[1:] - p["vref"]) ** 2).sum())


# ---------------------------------------------------------------------- closed loop scenarios
class Scenario:
    """A random closed-loop drive: leader profile, grade, reference speed, stops."""

    def __init__(self, seed, steps=400):
        rng = np.random.default_rng(seed)
        self.rng = rng
        T = steps + 60
        # leader: piecewise constant accelerations
        acc = np.zeros(T)
        k = 0
        while k < T:
            L = rng.integers(10, 60)
            acc[k:k + L] = rng.choice([-1.2, -0.6, 0.0, 0.0, 0.4, 0.8])
            k += L
        vl = np.empty(T)
        vl[0] = rng.uniform(4, 12)
        for k in range(1, T):
            vl[k] = np.clip(vl[k - 1] + DT * acc[k - 1], 0.0, 14.0)
        self.vl = vl
        self.has_leader = rng.random() < 0.6
        self.grade = np.deg2rad(rng.uniform(-2.5, 2.5)) * np.ones(T)
        self.vlim = rng.choice([11.1, 13.9])
        self.vref = rng.uniform(6.0, self.vlim)
        self.stop_at = rng.uniform(60, 200) if rng.random() < 0.5 else None
        self.steps = steps


def closed_loop_instances(fam: EaccFamily, scen: Scenario, solve, count):
    """Yield (setter kwargs, warm start n) of consecutive closed-loop steps; ``solve`` is called
    after each yield with the family's parameters set and must return the plan (dict) or None."""
    N = fam.N
    v = min(scen.vl[0] * 0.9, scen.vlim)
    d = D_MIN + H_S * v + 10.0
    pos = 0.0
    lead_pos = d
    n_prev, F_prev = 1, 5.0
    plan_n = None
    for k in range(min(count, scen.steps)):
        vp = scen.vl[k:k + N + 1] if scen.has_leader else np.full(N + 1, 30.0)
        dd = d if scen.has_leader else 60.0
        stop = scen.stop_at is not None and (scen.stop_at - pos) > -1 and \
            (scen.stop_at - pos) < 80
        s0 = (scen.stop_at - pos) if stop else 500.0
        vpred = np.full(N, v)
        gears = [gear_for(x) for x in vpred]
        kw = dict(v0=v, d0=dd, s0=s0, n_prev=n_prev, F_prev=F_prev, vp=vp,
                  grade=scen.grade[k:k + N], vmax=np.full(N, scen.vlim),
                  vref=np.full(N, scen.vref), stop=stop, dm=2.0, gears=gears,
                  z4=0.1 if scen.has_leader else 0.0, z6=0.0 if scen.has_leader else 0.5)
        warm = None if plan_n is None else np.r_[plan_n[1:], plan_n[-1]]
        fam.set(**kw)
        plan = yield kw, warm
        if plan is None:
            # infeasible or failed: emulate a fallback (gentle braking, engine off)
            v_new = max(v - 0.2, 0.0)
            n_prev, F_prev = 0, 0.0
            plan_n = None
        else:
            v_new = float(plan["v"][1])
            n_prev = int(round(plan["n"][0]))
            F_prev = float(plan["F"][0])
            plan_n = np.round(plan["n"]).astype(int)
        pos += DT * (v + v_new) / 2
        if scen.has_leader:
            lead_pos += DT * (scen.vl[k] + scen.vl[k + 1]) / 2
            d = lead_pos - pos
        v = v_new
        if stop and s0 < 0.5 and v < 0.05:
            scen.stop_at = None  # served the stop


def record_instances(N, n_scen, per_scen, seed=0, solver=None, **fam_kw):
    """Closed-loop parameter sets (list of (kwargs, warm)) generated with ``solver``."""
    from sumo_eacc.mpc.miqp import DAQP_BNB

    fam = EaccFamily(N, **fam_kw)
    solver = solver or DAQP_BNB()
    out = []
    for i in range(n_scen):
        scen = Scenario(seed * 1000 + i)
        gen = closed_loop_instances(fam, scen, None, per_scen)
        try:
            kw, warm = next(gen)
            while True:
                out.append((kw, warm))
                try:
                    fam.problem.solve(solver=solver, binary_start=warm, time_limit=1.0)
                    plan = fam.values() if fam.problem.status in ("optimal", "optimal_inaccurate", "user_limit") and fam.x["n"].value is not None else None
                except cp.error.SolverError:
                    plan = None
                kw, warm = gen.send(plan)
        except StopIteration:
            pass
    return fam, out


def stats_ms(t):
    t = np.asarray(t) * 1e3
    return dict(median=np.median(t), p95=np.percentile(t, 95), p99=np.percentile(t, 99), max=t.max())


def fmt(s):
    return f"median {s['median']:7.2f}  p95 {s['p95']:7.2f}  p99 {s['p99']:7.2f}  max {s['max']:7.2f} ms"


# ---------------------------------------------------------------------- real builder instances
def builder_scenarios():
    """SUMO-free closed-loop scenarios of the real controller (tests/mpc/closed_loop.py)."""
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "mpc"))
    from closed_loop import FixedLight  # noqa: F401

    def lead_wave(t):
        return max(0.0, 9.0 + 3.0 * np.sin(0.08 * t) + (-4.0 if 30 < t % 60 < 38 else 0.0))

    return [
        ("follow-wave", dict(lead_speed=lead_wave, bus_v0=9.0, lead_start_m=25.0)),
        ("follow-const", dict(lead_speed=lambda t: 10.0, bus_v0=10.0, lead_start_m=30.0)),
        ("red-light", dict(lights=[FixedLight("TS1", 120.0, 60.0, 25.0, 3.0, 10.0)], bus_v0=11.0)),
        ("bus-stop", dict(bus_stops=[("BS1", (90.0, 115.0))], bus_v0=10.0)),
        ("free-lights", dict(lights=[FixedLight("TS1", 200.0, 70.0, 30.0, 3.0, 0.0),
                                     FixedLight("TS2", 420.0, 70.0, 30.0, 3.0, 25.0)], bus_v0=8.0)),
    ]


def record_builder_instances(N, seconds_per_scenario=30.0, time_limit_ms=200.0, **settings_kw):
    """Run the real MPCController in the SUMO-free loop; record every main-problem instance
    with the warm start the controller passes (shifted previous engine plan)."""
    from sumo_eacc.mpc.controller import MPCController
    from sumo_eacc.mpc.settings import MPCSettings

    scen = builder_scenarios()
    from closed_loop import run_closed_loop  # path set by builder_scenarios()

    ctrl = MPCController(MPCSettings(formulation="hmpc", horizon=N, solver="DAQP_BNB",
                                     solver_time_limit_ms=time_limit_ms, **settings_kw))
    records = []
    orig = ctrl.solve_instance

    def recording(inst, time_limit_ms=None):
        warm = None
        if ctrl.prev_plan is not None:
            e = ctrl.prev_plan.engine_on
            warm = np.concatenate([e[1:], e[-1:]])
        rec_set = ctrl.problem.set

        def set_and_record(i):
            records.append((name, i.copy(), None if warm is None else warm.copy()))
            rec_set(i)

        ctrl.problem.set = set_and_record
        try:
            return orig(inst, time_limit_ms)
        finally:
            ctrl.problem.set = rec_set

    ctrl.solve_instance = recording
    for name, kw in scen:
        ctrl.reset()
        t0, n0 = time.perf_counter(), len(records)
        tr = run_closed_loop(ctrl, seconds_per_scenario, **kw).arrays()
        print(f"   {name}: {len(records) - n0} instances, {time.perf_counter() - t0:.1f} s, solve ms median "
              f"{np.median(tr['solve_ms']):.1f} max {np.max(tr['solve_ms']):.0f}, fallbacks "
              f"{int(np.sum(tr['fallback'] > 0))}, engine off {np.mean(~tr['engine_on'].astype(bool)):.2f}",
              flush=True)
    return ctrl, records


def bench_builder(N, seconds, scip_count, time_limit, bnb="python", no_warm=False, relaxation=False,
                  recs=None, **settings_kw):
    import warnings

    from sumo_eacc.mpc.compiled import CompiledProblem
    from sumo_eacc.mpc.miqp import DAQP_BNB

    t0 = time.perf_counter()
    if recs is None:
        ctrl, recs = record_builder_instances(N, seconds, **settings_kw)
        print(f"N={N}: recorded {len(recs)} closed-loop instances of the real builder in "
              f"{time.perf_counter() - t0:.1f} s", flush=True)
    else:
        from sumo_eacc.mpc.controller import MPCController
        from sumo_eacc.mpc.settings import MPCSettings

        ctrl = MPCController(MPCSettings(formulation="hmpc", horizon=N, solver="DAQP_BNB", **settings_kw))
    prob = ctrl.problem
    comp = CompiledProblem(prob.problem, DAQP_BNB(), bnb=bnb, relaxation=relaxation)
    wall, cpu, nodes, objs, viols, st = [], [], [], [], [], {}
    for name, inst, warm in recs:
        prob.set(inst)
        t, c = time.perf_counter(), time.process_time()
        comp.solve(binary_start=None if no_warm else warm, time_limit=time_limit)
        wall.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
        st[comp.status] = st.get(comp.status, 0) + 1
        nodes.append(comp.stats["nodes"])
        ok = comp.status in ("optimal", "user_limit")
        objs.append(comp.value if ok else np.nan)
        viols.append(prob.max_violation() if ok else np.nan)
    bnb = bnb + {"auto": "+auto", True: "+perspective", False: ""}[relaxation]
    print(f"  DAQP_BNB[{bnb}] compiled wall: {fmt(stats_ms(wall))}")
    print(f"  DAQP_BNB[{bnb}] compiled cpu : {fmt(stats_ms(cpu))}   nodes median {np.median(nodes):.0f} "
          f"p99 {np.percentile(nodes, 99):.0f} max {max(nodes)}   {st}   max viol {np.nanmax(viols):.1e}")
    per = {}
    for (name, _, _), w in zip(recs, wall):
        per.setdefault(name, []).append(w)
    print("   per scenario median/max ms: " + ", ".join(
        f"{k} {np.median(v) * 1e3:.1f}/{np.max(v) * 1e3:.0f}" for k, v in per.items()))
    sub = np.linspace(0, len(recs) - 1, min(len(recs), 100)).astype(int)
    tp = []
    for i in sub:
        name, inst, warm = recs[i]
        prob.set(inst)
        t = time.perf_counter()
        prob.problem.solve(solver=DAQP_BNB(), binary_start=None if no_warm else warm, time_limit=time_limit, bnb=bnb,
                           relaxation=relaxation)
        tp.append(time.perf_counter() - t)
    print(f"  DAQP_BNB[{bnb}] prob.solve   : {fmt(stats_ms(tp))}  ({len(sub)} instances)")
    if scip_count:
        sub = np.linspace(0, len(recs) - 1, min(len(recs), scip_count)).astype(int)
        ts, worst, nfail = [], 0.0, 0
        for i in sub:
            name, inst, warm = recs[i]
            prob.set(inst)
            t = time.perf_counter()
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    prob.problem.solve(solver=cp.SCIP, scip_params={"limits/gap": 1e-9, "display/verblevel": 0,
                                                                    "parallel/maxnthreads": 1})
            except cp.error.SolverError:
                nfail += 1
                continue
            ts.append(time.perf_counter() - t)
            if prob.problem.status == "optimal" and np.isfinite(objs[i]):
                worst = max(worst, abs(objs[i] - prob.problem.value) / max(1.0, abs(prob.problem.value)))
        print(f"  SCIP prob.solve            : {fmt(stats_ms(ts))}  ({len(ts)} instances, {nfail} SCIP failures)"
              f"  max |rel. diff| of objective {worst:.1e}")
    return recs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--N", type=int, nargs="+", default=[8, 15, 25])
    ap.add_argument("--family", choices=["builder", "synthetic"], default="builder")
    ap.add_argument("--seconds", type=float, default=30.0, help="closed-loop seconds per scenario (builder)")
    ap.add_argument("--count", type=int, default=300, help="instances per horizon (synthetic)")
    ap.add_argument("--per-scenario", type=int, default=60)
    ap.add_argument("--scip", type=int, default=40, help="instances also solved by SCIP")
    ap.add_argument("--time-limit", type=float, default=None, help="s")
    ap.add_argument("--bnb", default="python", choices=["python", "native"])
    ap.add_argument("--no-warm", action="store_true")
    ap.add_argument("--relaxation", default="auto", choices=["auto", "on", "off"],
                    help="perspective-cut node relaxation (auto: from 10 binaries)")
    ap.add_argument("--load", help="replay instances pickled by --save (file pattern with {N})")
    ap.add_argument("--save", help="pickle the recorded instances (file pattern with {N})")
    ap.add_argument("--switch", default="abs", choices=["abs", "square"])
    ap.add_argument("--block", type=int, default=0,
                    help="move-block the engine bit after this many free steps (0 = off)")
    ap.add_argument("--block-len", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    from sumo_eacc.mpc.miqp import limit_blas_threads

    limit_blas_threads(1)
    for N in args.N:
        if args.family == "builder":
            import pickle

            recs = pickle.load(open(args.load.format(N=N), "rb")) if args.load else None
            recs = bench_builder(N, args.seconds, args.scip, args.time_limit, bnb=args.bnb, no_warm=args.no_warm,
                                 relaxation={"auto": "auto", "on": True, "off": False}[args.relaxation], recs=recs)
            if args.save:
                pickle.dump(recs, open(args.save.format(N=N), "wb"))
        else:
            bench_synthetic(N, args)


def bench_synthetic(N, args):
    from sumo_eacc.mpc.compiled import CompiledProblem
    from sumo_eacc.mpc.miqp import DAQP_BNB

    block = None
    if args.block:
        block = [(lo, min(lo + args.block_len, N)) for lo in range(args.block, N, args.block_len)]
    n_scen = max(1, args.count // args.per_scenario)
    t0 = time.perf_counter()
    fam, inst = record_instances(N, n_scen, args.per_scenario, seed=args.seed, switch=args.switch, block=block)
    print(f"N={N}: recorded {len(inst)} synthetic closed-loop instances in {time.perf_counter() - t0:.1f} s")
    comp = CompiledProblem(fam.problem, DAQP_BNB(), bnb=args.bnb)
    times, nodes, objs, viols, statuses = [], [], [], [], {}
    for kw, warm in inst:
        fam.set(**kw)
        t = time.perf_counter()
        comp.solve(binary_start=None if args.no_warm else warm, time_limit=args.time_limit)
        times.append(time.perf_counter() - t)
        statuses[comp.status] = statuses.get(comp.status, 0) + 1
        nodes.append(comp.stats.get("nodes", 0))
        if fam.x["n"].value is not None:
            viols.append(fam.violation(fam.values()))
            objs.append(comp.value)
        else:
            objs.append(np.nan)
    print(f"  DAQP_BNB compiled: {fmt(stats_ms(times))}  nodes median {np.median(nodes):.0f} max {max(nodes)}"
          f"  {statuses}  max viol {max(viols) if viols else float('nan'):.1e}")
    if args.scip:
        ts, worst = [], 0.0
        idx = np.linspace(0, len(inst) - 1, min(args.scip, len(inst))).astype(int)
        for i in idx:
            kw, warm = inst[i]
            fam.set(**kw)
            t = time.perf_counter()
            try:
                fam.problem.solve(solver=cp.SCIP, scip_params={"limits/gap": 1e-9})
            except cp.error.SolverError:
                continue
            ts.append(time.perf_counter() - t)
            if fam.problem.status == "optimal" and np.isfinite(objs[i]):
                worst = max(worst, abs(objs[i] - fam.problem.value) / max(1.0, abs(fam.problem.value)))
        print(f"  SCIP prob.solve  : {fmt(stats_ms(ts))}  ({len(ts)} inst)  max |rel diff| {worst:.1e}")


if __name__ == "__main__":
    main()
