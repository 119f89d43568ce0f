"""spat_reader against a real libsumo simulation (run in a subprocess: one libsumo sim per
process) and against a fake traci module (caching, fallbacks)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path
from types import SimpleNamespace

import pytest

from sumo_eacc.cosim.spat_reader import SpatReader, lights_ahead
from sumo_eacc.spat import SignalWindow

REPO = Path(__file__).resolve().parents[2]

NODES = """<nodes>
 <node id="A" x="0" y="0"/>
 <node id="T1" x="400" y="0" type="traffic_light" tl="T1"/>
 <node id="T2" x="700" y="0" type="traffic_light" tl="T2"/>
 <node id="T3" x="1000" y="0" type="traffic_light" tl="T3"/>
 <node id="B" x="1300" y="0"/>
</nodes>"""
EDGES = """<edges>
 <edge id="AT1" from="A" to="T1" speed="13.9"/><edge id="T1T2" from="T1" to="T2" speed="13.9"/>
 <edge id="T2T3" from="T2" to="T3" speed="13.9"/><edge id="T3B" from="T3" to="B" speed="13.9"/>
</edges>"""
# T1: fixed time with an offset; T2: fixed time, other cycle and offset; T3: actuated.
TLS = """<additional>
 <tlLogic id="T1" type="static" programID="fix1" offset="17">
  <phase duration="30" state="G"/><phase duration="4" state="y"/><phase duration="33" state="r"/>
 </tlLogic>
 <tlLogic id="T2" type="static" programID="fix2" offset="41">
  <phase duration="20" state="G"/><phase duration="5" state="g"/><phase duration="3" state="y"/>
  <phase duration="2" state="u"/><phase duration="25" state="r"/>
 </tlLogic>
 <tlLogic id="T3" type="actuated" programID="act" offset="0">
  <param key="max-gap" value="2.0"/>
  <phase duration="18" state="G" minDur="14" maxDur="22"/><phase duration="3" state="y"/>
  <phase duration="20" state="r"/>
 </tlLogic>
</additional>"""
ROUTES = """<routes>
 <vType id="slow" maxSpeed="2"/>
 <route id="all" edges="AT1 T1T2 T2T3 T3B"/><route id="side" edges="T2T3 T3B"/>
 <vehicle id="bus" type="slow" route="all" depart="0"/>
 <flow id="f" route="side" begin="0" end="1000" probability="0.15"/>
</routes>"""

SCRIPT = r'''
import json, sys, time
import libsumo as ts
from sumo_eacc.cosim.spat_reader import SpatReader
from sumo_eacc.spat import signal_class, windows_from_program

d = sys.argv[1]
ts.start(["sumo", "-n", d + "/n.net.xml", "-r", d + "/r.rou.xml", "-a", d + "/tls.add.xml",
          "--step-length", "0.5", "--no-step-log", "true", "--seed", "7",
          "--no-warnings", "true"])
res = {"errors": [], "n_checked": 0, "n_guaranteed": 0, "n_not_red": 0}
# prediction at t=0, before any vehicle exists: straight from the program
pred = []  # (tls, made_at, abs_start, abs_end, state, exact)
for tls in ("T1", "T2"):
    lg = [l for l in ts.trafficlight.getAllProgramLogics(tls)
          if l.programID == ts.trafficlight.getProgram(tls)][0]
    w = windows_from_program(lg.phases, 0, ts.trafficlight.getPhase(tls),
                             ts.trafficlight.getNextSwitch(tls), 300.0)
    pred += [(tls, 0.0, x.start_s, x.end_s, x.state, True) for x in w]
reader = SpatReader(ts)
observed = {}  # (tls, time) -> class
calls, t_calls = 0, 0.0
DT = 0.5
T_END = 170.0  # > 2 cycles of T1 (67 s) and T2 (55 s)
step = 0
while ts.simulation.getTime() < T_END:
    ts.simulationStep()
    step += 1
    now = ts.simulation.getTime()
    if "bus" not in ts.vehicle.getIDList():
        continue
    t0 = time.perf_counter()
    lights = reader.lights_ahead("bus", now, max_distance_m=2000.0, horizon_s=300.0)
    t_calls += time.perf_counter() - t0
    calls += 1
    real = {tls: st for tls, _, _, st in ts.vehicle.getNextTLS("bus")}
    for la in lights:
        # the state reported after the step to `now` is the one that governed the move from
        # now - dt to now (a switch scheduled at `now` is executed at the start of the next step)
        observed[(la.tls_id, round(now - DT, 3))] = signal_class(real[la.tls_id])
        if (la.tls_id == "T3") == la.exact:
            res["errors"].append(f"{la.tls_id} exact={la.exact}")
        if step % 4 == 0:
            pred += [(la.tls_id, now, now + x.start_s, now + x.end_s, x.state, la.exact)
                     for x in la.windows]
    if step == 2:
        dist = {la.tls_id: la.distance_m for la in lights}
        pos = ts.vehicle.getLanePosition("bus")
        res["dist"] = dist
        res["pos"] = pos
ts.close()
for tls, made, a, b, st, exact in pred:
    for (t2, tt), cls in observed.items():
        if t2 != tls or not (a - 1e-6 <= tt < b - 1e-6):
            continue
        if exact:
            res["n_checked"] += 1
            if cls != st:
                res["errors"].append(f"{tls} predicted at {made}: {st} [{a},{b}) but {cls} at {tt}")
        elif st == "G":
            res["n_guaranteed"] += 1
            if cls != "G":
                res["errors"].append(f"{tls} guaranteed G at {made} [{a},{b}) but {cls} at {tt}")
        elif st == "Y":  # green or amber, never red
            res["n_not_red"] += 1
            if cls == "R":
                res["errors"].append(f"{tls} G-or-Y at {made} [{a},{b}) but R at {tt}")
res["us_per_call"] = 1e6 * t_calls / max(1, calls)
res["reloads"] = reader.reloads
res["errors"] = res["errors"][:40]
print("RESULT " + json.dumps(res))
'''


@pytest.mark.sumo
def test_predicted_windows_match_sumo(tmp_path):
    pytest.importorskip("libsumo")
    for name, text in {"n.nod.xml": NODES, "n.edg.xml": EDGES, "tls.add.xml": TLS,
                       "r.rou.xml": ROUTES}.items():
        (tmp_path / name).write_text(text)
    netconvert = Path(sys.executable).parent / "netconvert"
    cmd = [str(netconvert) if netconvert.exists() else "netconvert",
           "-n", "n.nod.xml", "-e", "n.edg.xml", "-o", "n.net.xml", "--no-turnarounds",
           "--no-warnings"]
    subprocess.run(cmd, cwd=tmp_path, check=True, capture_output=True, timeout=60)
    (tmp_path / "run.py").write_text(SCRIPT)
    env = dict(os.environ, PYTHONPATH=str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    p = subprocess.run([sys.executable, str(tmp_path / "run.py"), str(tmp_path)], env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-3000:]
    line = [l for l in p.stdout.splitlines() if l.startswith("RESULT ")][-1]
    res = json.loads(line[7:])
    print("lights_ahead: %.1f us/call (3 lights), %d logic loads, %d not-red checks" % (res["us_per_call"],
                                                                     res["reloads"], res["n_not_red"]))
    assert res["errors"] == []
    assert res["n_checked"] > 1000          # exact predictions compared step by step
    assert res["n_guaranteed"] > 50         # actuated guaranteed greens were exercised
    assert res["n_not_red"] > 10            # and actuated green-or-amber windows
    assert res["reloads"] == 3              # logics loaded once per (tls, program)
    # distance to the stop line from the vehicle front (lane AT1 ends at the stop line)
    assert res["dist"]["T1"] < res["dist"]["T2"] < res["dist"]["T3"]
    assert res["dist"]["T2"] - res["dist"]["T1"] == pytest.approx(300.0, abs=20.0)


# ---------------------------------------------------------------------------- fake traci
class FakeTL:
    def __init__(self):
        self.program = "p"
        self.phases = [SimpleNamespace(state="Gr", duration=30.0, minDur=30.0, maxDur=30.0,
                                       next=()),
                       SimpleNamespace(state="yr", duration=3.0, minDur=3.0, maxDur=3.0, next=()),
                       SimpleNamespace(state="rG", duration=27.0, minDur=27.0, maxDur=27.0,
                                       next=())]
        self.phase, self.next_switch, self.logic_calls = 0, 10.0, 0

    def getAllProgramLogics(self, tls):
        self.logic_calls += 1
        return [SimpleNamespace(programID=self.program, type=0, phases=self.phases)]

    def getProgram(self, tls):
        return self.program

    def getPhase(self, tls):
        return self.phase

    def getNextSwitch(self, tls):
        return self.next_switch

    def getSpentDuration(self, tls):
        return 0.0


def fake(state="G"):
    tl = FakeTL()
    veh = SimpleNamespace(getNextTLS=lambda v: [("J", 0, 120.0, state), ("K", 1, 5000.0, "r")])
    return SimpleNamespace(trafficlight=tl, vehicle=veh)


def test_fake_windows_and_cache():
    tr = fake()
    r = SpatReader(tr)
    (la,) = r.lights_ahead("bus", 0.0, max_distance_m=1000.0, horizon_s=100.0)
    assert la.distance_m == 120.0 and la.exact and la.link_index == 0
    assert la.windows[:3] == (SignalWindow(0.0, 10.0, "G"), SignalWindow(10.0, 13.0, "Y"),
                              SignalWindow(13.0, 40.0, "R"))
    for k in range(10):
        r.lights_ahead("bus", 0.2 * (k + 1))
    assert tr.trafficlight.logic_calls == 1
    tr.trafficlight.program = "q"  # program change -> new cache key
    r.lights_ahead("bus", 5.0)
    assert tr.trafficlight.logic_calls == 2


def test_fake_mismatch_reloads_then_falls_back():
    tr = fake(state="r")  # SUMO reports red although the program's phase 0 is green
    r = SpatReader(tr)
    (la,) = r.lights_ahead("bus", 1.0)
    assert not la.exact
    assert la.windows[0] == SignalWindow(0.0, 9.0, "R")
    assert la.state_at(50.0) == "R"
    assert tr.trafficlight.logic_calls == 2  # first load + one reload


def test_functional_entry_point():
    tr = fake()
    (la,) = lights_ahead(tr, "bus", 0.0, max_distance_m=500.0)
    assert la.tls_id == "J"
    assert len(lights_ahead(tr, "bus", 0.2, max_distance_m=6000.0)) == 2
