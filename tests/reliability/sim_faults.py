"""Fault injection into a real libsumo run (``RunOptions.step_hooks``); run as a script, one
simulation per process:

    python sim_faults.py '{"faults": [["remove", "bus", 50]], "until": 60, "controller": "p"}'

prints one JSON line: the summary, the notes, what each fault did (time or "not triggered") and
a few trace facts. Faults (all in the paper corridor unless ``scenario`` says otherwise):

* ``["remove", VEH, T]``: ``vehicle.remove`` at T.
* ``["jump", VEH, T, DX]``: ``vehicle.moveTo`` DX m further on its lane at T (a teleport).
* ``["cut_in", T]``: from T on, as soon as the bus has a leader on its own lane with room, a
  short car is added (``vehicle.add``) and placed (``moveTo``) in the middle of the gap.
* ``["tls_early", TLS, D]``: while the bus is D m or less before TLS and it shows green, the
  running phase is cut to 0.5 s (``setPhaseDuration``): green ends early.
* ``["tls_program", TLS, T, PROGRAM]``: ``trafficlight.setProgram`` at T.
* ``["tls_actuated", TLS, T, D]``: from T on, once TLS is the bus's next light within D m, it
  switches (``setProgramLogic``) to an actuated copy of its program (type 3, green minDur 5 s):
  with ``tls_early`` an actuated green ends early.

``"controller": "hmpc"`` drives the bus with the real MPC (``"flaky": K``: every K-th solve, through
``Problem.solve`` or the compiled fast path, raises inside the solver call), otherwise the P-follower of tests/cosim/test_driver.py.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "cosim"))


class Faults:
    def __init__(self, specs):
        self.specs = [list(s) for s in specs]
        self.done: dict[int, object] = {}

    def __call__(self, sim, t):
        V = sim.vehicle
        ids = set(V.getIDList())
        for i, f in enumerate(self.specs):
            if i in self.done:
                continue
            kind = f[0]
            if kind == "remove" and t >= f[2] and f[1] in ids:
                V.remove(f[1])
                self.done[i] = t
            elif kind == "jump" and t >= f[2] and f[1] in ids:
                lane = V.getLaneID(f[1])
                pos = V.getLanePosition(f[1]) + f[3]
                if lane and pos < sim.lane.getLength(lane) - 1.0:
                    V.moveTo(f[1], lane, pos)
                    self.done[i] = t
            elif kind == "cut_in" and t >= f[1] and "bus" in ids:
                lead = V.getLeader("bus", 150.0)
                if lead and lead[0] and lead[1] > 9.0:
                    lane = V.getLaneID("bus")
                    lead_lane = V.getLaneID(lead[0])
                    if lane == lead_lane:
                        front = V.getLanePosition("bus") + V.getMinGap("bus") + 0.5 * lead[1] + 2.0
                        if "cutter_t" not in sim.vehicletype.getIDList():
                            sim.vehicletype.copy("DEFAULT_VEHTYPE", "cutter_t")
                            sim.vehicletype.setLength("cutter_t", 4.0)
                        rid = "cutter_route"
                        if rid not in sim.route.getIDList():
                            sim.route.add(rid, list(V.getRoute("bus"))[V.getRouteIndex("bus"):])
                        V.add("cutter", rid, typeID="cutter_t", departSpeed=str(max(V.getSpeed("bus"), 0.0)))
                        V.moveTo("cutter", lane, front)
                        V.setSpeed("cutter", V.getSpeed(lead[0]))
                        self.done[i] = t
            elif kind == "cut_in_release" and i - 1 in self.done and t >= self.done[i - 1] + f[1]:
                if "cutter" in ids:
                    V.setSpeed("cutter", -1)
                self.done[i] = t
            elif kind == "tls_early" and "bus" in ids:
                for tls, _link, dist, state in V.getNextTLS("bus"):
                    if tls == f[1]:
                        if dist <= f[2] and state in "Gg":
                            sim.trafficlight.setPhaseDuration(tls, 0.5)
                            self.done[i] = (t, round(dist, 1), round(V.getSpeed("bus"), 2))
                        break
            elif kind == "tls_actuated" and t >= f[2] and "bus" in ids:
                nxt = V.getNextTLS("bus")
                if not nxt or nxt[0][0] != f[1] or nxt[0][2] > f[3]:
                    continue
                tl = sim.trafficlight
                cur = next(lg for lg in tl.getAllProgramLogics(f[1]) if lg.programID == tl.getProgram(f[1]))
                phases = [tl.Phase(p.duration, p.state, 5.0 if "G" in p.state else p.duration,
                                   60.0 if "G" in p.state else p.duration) for p in cur.phases]
                tl.setProgramLogic(f[1], tl.Logic("act", 3, tl.getPhase(f[1]), phases))
                self.done[i] = t
            elif kind == "tls_program" and t >= f[2]:
                sim.trafficlight.setProgram(f[1], f[3])
                self.done[i] = t


def main(spec: dict) -> dict:
    from sumo_eacc.cosim.driver import RunOptions, run_simulation
    from sumo_eacc.scenario import load_scenario

    sc = load_scenario(spec.get("scenario", "paper_corridor"))
    if spec.get("controller", "p") == "p":
        from test_driver import PFollower

        factory = lambda vid: PFollower()  # noqa: E731
    else:
        from sumo_eacc.mpc.controller import MPCController
        from sumo_eacc.mpc.settings import MPCSettings

        settings = MPCSettings(formulation="hmpc", horizon=8, **spec.get("settings", {}))
        factory = lambda vid: MPCController(settings)  # noqa: E731
        if spec.get("flaky"):  # every k-th solve raises inside the solver call (both CVXPY paths)
            import cvxpy as cp

            from sumo_eacc.mpc.compiled import CompiledProblem

            calls, k = [0], int(spec["flaky"])

            def make_flaky(real):
                def flaky(prob, *a, **kw):
                    calls[0] += 1
                    if calls[0] % k == 0:
                        raise ZeroDivisionError("injected solver crash")
                    return real(prob, *a, **kw)
                return flaky
            cp.Problem.solve = make_flaky(cp.Problem.solve)
            CompiledProblem.solve = make_flaky(CompiledProblem.solve)
    faults = Faults(spec.get("faults", []))
    opts = RunOptions(until_s=spec.get("until", 60), step_hooks=(faults,),
                      sumo_args=tuple(spec.get("sumo_args", ())), prediction="pmpc",
                      out_dir=Path(spec["out"]) if spec.get("out") else None)
    r = run_simulation(sc, factory, opts)
    bus = r.trace[r.trace.role == "bus"]
    gap_ok = bus[bus.leader_id != ""]
    margin = (gap_ok.leader_gap_m - gap_ok.safe_gap_m).min() if len(gap_ok) else math.nan
    return {"summary": r.summary, "notes": [n.splitlines()[0] for n in r.notes],
            "done": {str(k): v for k, v in faults.done.items()},
            "leaders": sorted(set(bus.leader_id) - {""}), "t_end": float(bus.time_s.max()),
            "min_margin": None if margin != margin else float(margin),
            "supervisor": bus.supervisor.value_counts().to_dict(),
            "max_speed_over_limit": float((bus.speed_mps - bus.speed_limit_mps).max())}


if __name__ == "__main__":
    print(json.dumps(main(json.loads(sys.argv[1])), default=str))
