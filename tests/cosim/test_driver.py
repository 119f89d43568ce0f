"""The co-simulation loop with test-only controllers (each SUMO run in its own subprocess)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sumo_eacc.mpc.observation import Command

HERE = Path(__file__).resolve().parent
pytestmark = pytest.mark.sumo


class PFollower:
    """Test-only controller implementing the protocol: proportional gap follower that stops at
    bus stops (middle of the front window) and at non-green lights it can comfortably stop for."""

    name = "p-follower"
    horizon = 0
    dt_s = 0.2

    def __init__(self, fail_every: int = 0, interrupt_at: int = 0):
        self.fail_every = fail_every
        self.interrupt_at = interrupt_at
        self.calls = 0

    def reset(self):
        self.calls = 0

    def step(self, obs):
        self.calls += 1
        if self.interrupt_at and self.calls == self.interrupt_at:
            raise KeyboardInterrupt
        if self.fail_every and self.calls % self.fail_every == 0:
            raise RuntimeError("test controller failure")
        v = obs.speed_mps
        target = float(np.min(obs.speed_limit_at(np.linspace(0.0, 40.0, 9))))
        if obs.leader is not None:
            target = min(target, obs.leader.speed_mps + 0.4 * (obs.leader.gap_m - (4.0 + 1.0 * v)))
        bs = obs.bus_stop
        if bs is not None and obs.dwell_remaining_s <= 0.0:
            aim = 0.5 * (bs.distance_to_start_m + bs.distance_to_end_m)
            if aim > -0.5:
                target = min(target, 0.0 if aim < 0.2 else math.sqrt(3.0 * aim))
        for light in obs.lights[:1]:
            d = light.distance_m - 1.0
            if light.current_state != "G" and v * v / 3.0 <= d + 0.5:
                target = min(target, 0.0 if d < 0.2 else math.sqrt(3.0 * d))
        v_next = min(max(target, v - 2.0 * self.dt_s, 0.0), v + 1.0 * self.dt_s)
        return Command(speed_mps=v_next, accel_mps2=(v_next - v) / self.dt_s, traction_N=0.0, brake_N=0.0,
                       engine_on=True, gear=-1, mode="p", solve_ms=0.1)


def _py(code: str, timeout: float = 150) -> dict:
    code = f"import sys, json\nsys.path.insert(0, {str(HERE)!r})\n" + code
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_p_follower_on_corridor_with_failures():
    s = _py("""
from test_driver import PFollower
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
sc = load_scenario("paper_corridor")
r = run_simulation(sc, lambda vid: PFollower(fail_every=50), RunOptions(until_s=200))
bus = r.trace[r.trace.role == "bus"]
exact = bus[(bus.supervisor == "") & (bus.mode != "dwell")]
nxt = bus.speed_mps.shift(-1)
err = float((exact.applied_speed_mps - nxt.loc[exact.index]).abs().iloc[:-1].max())
print(json.dumps({"summary": r.summary, "err": err, "notes": r.notes}))
""")
    summ = s["summary"]
    assert summ["collisions"] == 0 and summ["red_light_violations"] == 0
    assert summ["fallbacks"]["by_level"]["3"] >= 10      # every 50th call failed, never crashed
    assert any("test controller failure" in n for n in s["notes"])
    assert s["err"] < 1e-6                                # speedMode 0: setSpeed obeyed exactly


def test_interrupt_leaves_previous_results(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text('{"old": true}')
    code = f"""
from test_driver import PFollower
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
sc = load_scenario("paper_corridor")
try:
    run_simulation(sc, lambda vid: PFollower(interrupt_at=100), RunOptions(until_s=100, out_dir={str(out)!r}))
    print(json.dumps({{"interrupted": False}}))
except KeyboardInterrupt:
    print(json.dumps({{"interrupted": True}}))
"""
    assert _py(code)["interrupted"]
    assert sorted(p.name for p in out.iterdir()) == ["summary.json"]
    assert json.loads((out / "summary.json").read_text()) == {"old": True}


def test_fleet_buses_all_city_grid():
    s = _py("""
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
from sumo_eacc.cosim.peers import make_peer
sc = load_scenario("city_grid", buses_all=True)
r = run_simulation(sc, lambda vid: make_peer("sumo"), RunOptions(until_s=200))
print(json.dumps(r.summary))
""")
    assert s["n_buses"] >= 3
    assert s["fuel_g"] == pytest.approx(sum(b["fuel_g"] for b in s["buses"]), rel=1e-6)
    assert s["collisions"] == 0


DRT_SETUP = r"""
import os, sumo, sumolib
from pathlib import Path
home = Path(sumo.SUMO_HOME) / "tools" / "game" / "DRT"
out = Path(OUT)
net = sumolib.net.readNet(str(home / "osm.net.xml"))
stops = {s.id: s for s in sumolib.xml.parse(str(home / "drtstops.xml"), "busStop")}
a, b = stops["bs0"], stops["bs11"]
ea, eb = net.getLane(a.lane).getEdge(), net.getLane(b.lane).getEdge()
path, _ = net.getShortestPath(ea, eb, vClass="bus")
(out / "bus.rou.xml").write_text(f'''<routes>
  <vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" emergencyDecel="7" sigma="0"
         emissionClass="HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"/>
  <vehicle id="bus" type="bus" depart="0" departLane="best" departPos="{float(a.endPos) + 1:.1f}">
    <route edges="{' '.join(e.getID() for e in path)}"/>
    <stop busStop="bs11" duration="10"/>
  </vehicle>
</routes>''')
(out / "drt.sumocfg").write_text(f'''<configuration><input>
  <net-file value="{home / 'osm.net.xml'}"/><route-files value="bus.rou.xml"/>
  <additional-files value="{home / 'drtstops.xml'}"/></input><time><end value="900"/></time></configuration>''')
"""


def test_network_we_did_not_build(tmp_path):
    """SUMO's shipped Berlin-Adlershof OSM net (actuated lights), a generated bus route + stop."""
    s = _py(f"OUT = {str(tmp_path)!r}\n" + DRT_SETUP + """
from test_driver import PFollower
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
sc = load_scenario(out / "drt.sumocfg")
r = run_simulation(sc, lambda vid: PFollower(), RunOptions(until_s=700))
tls = sorted(set(r.trace.next_tls) - {""})
print(json.dumps({"summary": r.summary, "tls": tls, "notes": sc.notes}))
""", timeout=200)
    summ = s["summary"]
    assert len(s["tls"]) >= 3, s["tls"]
    assert any("first vehicle of vClass bus" in n for n in s["notes"])
    assert summ["collisions"] == 0 and summ["red_light_violations"] == 0
    assert summ["served_stops"] == ["bs11"], summ


def test_cosimulation_steps_equal_run_simulation():
    """CoSimulation's start / step / close / finish is run_simulation, step by step: the same trace
    (but the solve times) and summary; step() says when the run is over."""
    s = _py("""
from test_driver import PFollower
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import CoSimulation, RunOptions, run_simulation
sc = load_scenario("paper_corridor")
opt = RunOptions(until_s=60)
a = run_simulation(sc, lambda vid: PFollower(), opt)
cs = CoSimulation(sc, lambda vid: PFollower(), opt)
cs.start()
n = 0
try:
    while cs.step():
        n += 1
finally:
    cs.close()
b = cs.finish()
cols = [c for c in a.trace.columns if c != "solve_ms"]
same = a.trace[cols].equals(b.trace[cols])
drop = lambda d: {k: v for k, v in d.items() if k not in ("solve_ms", "buses")}
print(json.dumps({"same_trace": bool(same), "same_summary": drop(a.summary) == drop(b.summary),
                  "steps": [a.steps, b.steps, n + 1], "fuel": [a.summary["fuel_g"], b.summary["fuel_g"]]}))
""")
    assert s["same_trace"] and s["same_summary"], s
    assert s["steps"][0] == s["steps"][1] == s["steps"][2] == 300   # 60 s of 0.2 s steps
    assert s["fuel"][0] == s["fuel"][1] and s["fuel"][0] > 0
