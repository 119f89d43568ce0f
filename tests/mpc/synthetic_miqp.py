"""Synthetic HMPC-EACC MIQP instances (issue #6), for the MIQP tests and tools/bench_miqp.py.

The family reproduces the structure of the exact ("perspective") MIQP of the paper's MIQCQP
(Sec. IV) in scaled units (v m/s, forces kN, power kW, cost kJ): speed/gap/stop-distance
states, traction F >= 0, brake B >= 0, engine bit n, lifted w = n v (McCormick), slacks
e1..e4, engine power n*f_app(v, F) written exactly as x00 n + x10 w + x01 F + g(w, F) with
g the homogeneous quadratic part, and the power limit f_app <= P_max n as linear tangent cuts.
Parameters are cp.Parameter (DPP), so a family is compiled once and re-solved per instance.

Instances come from a closed loop: a leader with a random speed profile, random grade, green
wave reference speeds and occasional stops; the plan's first input is applied to the same
model and the horizon shifts, so consecutive instances look like what the controller sees.
The numbers below are a plausible city bus, not the project's bus model (``bus/``).
"""

from __future__ import annotations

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
