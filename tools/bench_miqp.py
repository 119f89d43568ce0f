"""A benchmark of the DAQP branch & bound (issue #6) on closed-loop MIQP instances.

``--family builder`` (default): the real controller's instances, recorded in the SUMO-free loop
of tests/mpc/closed_loop.py; ``--family synthetic``: the structure-alike synthetic family of
tests/mpc/synthetic_miqp.py (the MIQP tests use the same family). Both helpers live with the
tests; this tool imports them, never the reverse.

Usage::

    python tools/bench_miqp.py --N 8 15 25 --count 300 [--scip 60] [--time-limit 0.2]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import cvxpy as cp
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "mpc"))
from synthetic_miqp import EaccFamily, Scenario, closed_loop_instances  # noqa: E402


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
    from closed_loop import FixedLight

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
    from closed_loop import run_closed_loop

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
