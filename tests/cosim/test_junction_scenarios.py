"""Whole bus fleets through junctions made here with netconvert (issue 20 item 4): a priority
junction where a car stalls across the bus's path, a merge inside a junction, a bus stop at the
end of a turn lane whose exit backs up, and two lines sharing a corridor and its stops. Every
bus is controlled (``--buses all``); each run must end with 0 collisions, 0 teleports, 0 s
standing inside a junction, no engine-off crawl inside one, every route completed, and
fallbacks under 0.1 % of the bus-steps (see ``assert_safe_and_live``).

On main before issue 20 (speedMode 0 with priority, no junction foes, no exit check) the stalled
car is hit (collision) and buses stood inside the junctions of the turn-lane and shared-corridor
scenarios; see the commit message for the figures.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

pytestmark = pytest.mark.sumo

BUS = '<vType id="bus" vClass="bus" length="12" minGap="2.5" accel="1.0" decel="3.5" maxSpeed="16" sigma="0"/>'
#: cars brake no harder than the MPC plans (3 m/s²): behind a car braking at SUMO's default 4.5 m/s²
#: to yield, the MPC's hard safe gap becomes infeasible (level-1/3 fallbacks) -- an MPC limitation
#: of its own (issue 20 note), not a junction's
CAR = '<vType id="car" vClass="passenger" sigma="0.5" decel="3.0"/>'


def build(tmp: Path, nod: str, edg: str, rou: str, add: str = "", con: str = "",
          netconvert_args: tuple[str, ...] = ()) -> Path:
    """A SUMO configuration from plain-XML nodes/edges(/connections) and routes (and stops)."""
    import sumo

    files = {"t.nod.xml": f"<nodes>{nod}</nodes>", "t.edg.xml": f"<edges>{edg}</edges>",
             "t.rou.xml": f"<routes>{BUS}{CAR}{rou}</routes>"}
    if con:
        files["t.con.xml"] = f"<connections>{con}</connections>"
    if add:
        files["t.add.xml"] = f"<additional>{add}</additional>"
    for name, text in files.items():
        (tmp / name).write_text(text)
    cmd = [str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
           "-o", "t.net.xml", "--no-turnarounds", *netconvert_args]
    if con:
        cmd += ["-x", "t.con.xml"]
    subprocess.run(cmd, cwd=tmp, check=True, capture_output=True)
    extra = '<additional-files value="t.add.xml"/>' if add else ""
    (tmp / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                   f'<route-files value="t.rou.xml"/>{extra}</input></configuration>')
    return tmp / "t.sumocfg"


def run_fleet(cfg: Path, out: Path, controller: str, until: float, stall: tuple | None = None) -> dict:
    """CFG with every bus controlled (``--buses all``, the default MPC settings) in a child process;
    with ``stall = (lane, t0, seconds)``
    the first car that is on internal lane ``lane`` after t0 stands still there for that long
    (a breakdown inside the junction, through ``RunOptions.step_hooks``)."""
    code = textwrap.dedent(f"""
        import json, sys
        from pathlib import Path
        from sumo_eacc.cosim.driver import RunOptions, run_simulation
        from sumo_eacc.mpc.controller import make_controller
        from sumo_eacc.scenario import load_scenario

        stall = {stall!r}
        state = {{}}

        def hook(sim, t):
            if stall is None:
                return
            lane, t0, hold = stall
            V = sim.vehicle
            vid = state.get("car")
            if vid is None and t >= t0:
                for v in sim.lane.getLastStepVehicleIDs(lane):
                    if V.getVehicleClass(v) == "passenger" and V.getLanePosition(v) > 5.5:
                        state["car"], state["t"] = v, t
                        V.setSpeedMode(v, 0)
                        V.setSpeed(v, 0.0)
                        break
            elif vid is not None and "released" not in state and t >= state["t"] + hold:
                if vid in V.getIDList():
                    V.setSpeed(vid, -1)
                    V.setSpeedMode(vid, 31)
                state["released"] = t

        sc = load_scenario({str(cfg)!r}, buses_all=True)
        factory = lambda vid: make_controller({controller!r})
        r = run_simulation(sc, factory, RunOptions(until_s={until}, out_dir=Path({str(out)!r}),
                                                    step_hooks=(hook,)))
        print(json.dumps({{"stalled": state.get("car"), "stall_t": state.get("t")}}))
    """)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=1800)
    assert p.returncode == 0, p.stderr[-3000:]
    facts = json.loads(p.stdout.strip().splitlines()[-1])
    s = json.loads((out / "summary.json").read_text())
    s["_facts"] = facts
    return s


def assert_safe_and_live(s: dict, out: Path, min_buses: int) -> pd.DataFrame:
    b = pd.read_parquet(out / "trace.parquet")
    b = b[b["role"] == "bus"]
    inside = b["edge"].astype(str).str.startswith(":") & (b["speed_mps"] < 0.1)
    levels = b["fallback_level"].to_numpy()
    # fallbacks where junctions matter: a junction stop ahead, or the front inside a junction
    at_junction = (np.isfinite(b["junction_stop_m"].to_numpy(float))
                   | b["edge"].astype(str).str.startswith(":").to_numpy())
    print({k: s.get(k) for k in ("n_buses", "collisions", "teleports", "red_light_violations",
                                 "stalled_s", "route_completed", "fallbacks", "emergency_brakes")},
          "junction standing steps", int(inside.sum()), "fallback share", f"{(levels > 0).mean():.3%}",
          "at junctions", int(((levels > 0) & at_junction).sum()))
    assert s["n_buses"] >= min_buses
    assert s["collisions"] == 0, "a controlled bus collided"
    assert s["teleports"] == 0
    assert s["red_light_violations"] == 0
    assert int(inside.sum()) == 0, f"buses stood inside a junction for {0.2 * inside.sum():.1f} s"
    # issue 19 finding 5: never an engine-off coast to a crawl inside a junction (measured 0 rows in
    # these five and in Berlin --buses all N=8 900 s at 4e14142; a guard, no mechanism forbids it)
    crawl_off = (b["edge"].astype(str).str.startswith(":") & (b["speed_mps"] < 1.0)
                 & ~b["engine_on"].astype(bool))
    assert int(crawl_off.sum()) == 0, f"engine off below 1 m/s inside a junction on {int(crawl_off.sum())} rows"
    # the goal, < 0.1 % of the bus-steps (measured 0-0.078 % at 4e14142 + the merge rule of
    # observe._link_leader_stop; 0.07-0.62 % before the MPC's relaxed safe gap, 1b61433). Left: a
    # bus at 1.8 m/s when a foe appears at the junction entry (its stop 0 m ahead, merge), and a
    # bus standing at a red line 0.3 m ahead (turn lane), 2-3 level-2/3 steps each
    assert (levels > 0).mean() < 0.001, f"fallbacks on {(levels > 0).mean():.2%} of the bus-steps"
    assert s["route_completed"] is True
    return b


# ------------------------------------------------------------------------------ priority junction
PRIO_NOD = ('<node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/><node id="E" x="600" y="0"/>'
            '<node id="N" x="300" y="300"/><node id="S" x="300" y="-300"/>')
PRIO_EDG = ('<edge id="WA" from="W" to="A" numLanes="1" speed="13.89" priority="2"/>'
            '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>'
            '<edge id="NA" from="N" to="A" numLanes="1" speed="13.89" priority="1"/>'
            '<edge id="AS" from="A" to="S" numLanes="1" speed="13.89" priority="1"/>')


def test_priority_junction_car_stalled_across_the_bus_path(tmp_path):
    """Buses on the priority road (W-E), buses and cars on the minor road (N-S) that must yield;
    one crossing car stalls for 60 s on its internal lane, across the major road: the buses of
    the major road must wait for it before the junction."""
    rou = ('<flow id="busWE" type="bus" begin="0" end="200" period="25" from="WA" to="AE" line="WE"/>'
           '<flow id="busNS" type="bus" begin="10" end="200" period="40" from="NA" to="AS" line="NS"/>'
           '<flow id="carNS" type="car" begin="0" end="300" period="9" from="NA" to="AS"/>')
    cfg = build(tmp_path, PRIO_NOD, PRIO_EDG, rou)
    out = tmp_path / "out"
    s = run_fleet(cfg, out, "hmpc", 330, stall=(":A_0_0", 20.0, 60.0))
    assert s["_facts"]["stalled"], "no crossing car stalled"
    b = assert_safe_and_live(s, out, min_buses=10)
    # the buses on the major road stopped for it (outside the junction)
    stood = b[(b["edge"] == "WA") & (b["speed_mps"] < 0.1) & (b["time_s"] > s["_facts"]["stall_t"])
              & (b["time_s"] < s["_facts"]["stall_t"] + 60.0)]
    assert len(stood) > 0, "no bus waited for the stalled car"


def via_of(cfg: Path, from_edge: str, to_edge: str) -> str:
    """The internal lane of the connection from_edge -> to_edge in the built network."""
    import xml.etree.ElementTree as ET

    for c in ET.parse(cfg.parent / "t.net.xml").getroot().iter("connection"):
        if c.get("from") == from_edge and c.get("to") == to_edge and c.get("via"):
            return c.get("via")
    raise AssertionError(f"no connection {from_edge} -> {to_edge}")


# ------------------------------------------------------------------------------ merge
@pytest.mark.slow  # CI time (40 s); on 026b753 it failed only for the missing trace columns
def test_merge_inside_a_junction(tmp_path):
    """Two roads merge into one lane inside a priority junction (the minor branch yields); buses
    and cars on both branches; a car of the minor branch stalls for 40 s on its internal lane
    where it merges, in the path of the major branch."""
    nod = ('<node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/><node id="E" x="700" y="0"/>'
           '<node id="N" x="100" y="200"/>')
    edg = ('<edge id="WA" from="W" to="A" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="NA" from="N" to="A" numLanes="1" speed="13.89" priority="1"/>'
           '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>')
    rou = ('<flow id="busW" type="bus" begin="0" end="200" period="30" from="WA" to="AE" line="W"/>'
           '<flow id="busN" type="bus" begin="12" end="200" period="45" from="NA" to="AE" line="N"/>'
           '<flow id="carN" type="car" begin="0" end="300" period="10" from="NA" to="AE"/>')
    cfg = build(tmp_path, nod, edg, rou)
    out = tmp_path / "out"
    s = run_fleet(cfg, out, "hmpc", 330, stall=(via_of(cfg, "NA", "AE"), 25.0, 40.0))
    assert s["_facts"]["stalled"], "no merging car stalled"
    assert_safe_and_live(s, out, min_buses=10)


# ------------------------------------------------------------------------------ turn lane
def test_bus_stop_at_the_end_of_a_turn_lane_with_the_exit_backed_up(tmp_path):
    """A two-lane approach whose right lane is a turn lane with a bus stop at its very end; the
    buses turn right into a 60 m street whose light (at S) holds a queue of cars back into the
    junction's exit. A bus leaving the stop must wait at the stop line, not inside the junction."""
    nod = ('<node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/><node id="E" x="600" y="0"/>'
           '<node id="S" x="300" y="-60" type="traffic_light"/><node id="T" x="300" y="-400"/>'
           '<node id="X" x="500" y="-60"/>')
    edg = ('<edge id="WA" from="W" to="A" numLanes="2" speed="13.89" priority="2"/>'
           '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="AS" from="A" to="S" numLanes="1" speed="13.89" priority="1"/>'
           '<edge id="ST" from="S" to="T" numLanes="1" speed="13.89" priority="1"/>'
           '<edge id="XS" from="X" to="S" numLanes="1" speed="13.89" priority="1"/>')
    con = ('<connection from="WA" to="AS" fromLane="0" toLane="0"/>'
           '<connection from="WA" to="AE" fromLane="1" toLane="0"/>')
    add = '<busStop id="turn" lane="WA_0" startPos="250" endPos="288" lines="R"/>'
    stop = '<stop busStop="turn" duration="15"/>'
    rou = (f'<flow id="busR" type="bus" begin="0" end="240" period="40" from="WA" to="ST" line="R">{stop}</flow>'
           '<flow id="carR" type="car" begin="0" end="330" period="5" from="WA" to="ST" departLane="0"/>'
           '<flow id="carX" type="car" begin="0" end="330" period="7" from="XS" to="ST"/>'
           '<flow id="carE" type="car" begin="0" end="330" period="9" from="WA" to="AE" departLane="1"/>')
    cfg = build(tmp_path, nod, edg, rou, add=add, con=con)
    out = tmp_path / "out"
    s = run_fleet(cfg, out, "hmpc", 460)
    b = assert_safe_and_live(s, out, min_buses=5)
    assert s["bus_stops_missed"] == 0 and s["bus_stops_served"] >= 5
    waited = b[(b["junction_reason"] == "exit") & (b["speed_mps"] < 0.1)]
    assert len(waited) > 0, "no bus had to wait for the exit (the scenario did not back up)"


# ------------------------------------------------------------------------------ shared corridor
# CI time (~50 s). It failed from dd0b36b (the MPC at its reference speed) until queue_tail: busW.3
# approached A at 13.9 m/s behind two cars following busN.2, which rolled at 1.5 m/s from a queue
# to its dwell at s1; the exit looked free (every vehicle on it moving), the bus entered behind
# the cars and stood 17.8 s inside A. tests/cosim/test_junction_guard.py has the fast unit guard.
@pytest.mark.slow
def test_two_lines_sharing_a_corridor_and_its_stops(tmp_path):
    """Lines W and N join at junction A and share the corridor A-E-F with a stop just after A
    (its start 4 m into AE) and one on EF: a bus arriving while another dwells right after the
    junction must wait before A, not stand inside it."""
    nod = ('<node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/><node id="E" x="600" y="0"/>'
           '<node id="F" x="900" y="0"/><node id="N" x="300" y="300"/>')
    edg = ('<edge id="WA" from="W" to="A" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="NA" from="N" to="A" numLanes="1" speed="13.89" priority="1"/>'
           '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="EF" from="E" to="F" numLanes="1" speed="13.89" priority="2"/>')
    add = ('<busStop id="s1" lane="AE_0" startPos="4" endPos="30" lines="W N"/>'
           '<busStop id="s2" lane="EF_0" startPos="150" endPos="180" lines="W N"/>')
    stops = '<stop busStop="s1" duration="20"/><stop busStop="s2" duration="20"/>'
    # each line every 80 s, line N 15 s after line W: it arrives while the W bus dwells (20 s)
    rou = (f'<flow id="busW" type="bus" begin="0" end="300" period="80" from="WA" to="EF" line="W">{stops}</flow>'
           f'<flow id="busN" type="bus" begin="15" end="300" period="80" from="NA" to="EF" line="N">{stops}</flow>'
           '<flow id="car" type="car" begin="5" end="330" period="15" from="WA" to="EF"/>')
    cfg = build(tmp_path, nod, edg, rou, add=add)
    out = tmp_path / "out"
    s = run_fleet(cfg, out, "hmpc", 480)
    b = assert_safe_and_live(s, out, min_buses=8)
    assert s["bus_stops_missed"] == 0
    waited = b[(b["junction_reason"] == "exit") & (b["speed_mps"] < 0.1)]
    assert len(waited) > 0, "no bus had to wait for the stop after the junction to clear"


# ------------------------------------------------------------------------------ left turn waiting inside
def test_left_turn_waiting_inside_the_junction_on_the_bus_lane(tmp_path):
    """One lane per approach: cars turning left from the buses' lane wait inside the junction for
    oncoming traffic; a bus going straight behind one must wait behind it (its body still
    overlaps the straight path), not drive into it (Berlin, junction 26748910)."""
    nod = ('<node id="W" x="0" y="0"/><node id="A" x="300" y="0" type="priority"/><node id="E" x="600" y="0"/>'
           '<node id="N" x="300" y="300"/>')
    edg = ('<edge id="WA" from="W" to="A" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="AW" from="A" to="W" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="AE" from="A" to="E" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="EA" from="E" to="A" numLanes="1" speed="13.89" priority="2"/>'
           '<edge id="AN" from="A" to="N" numLanes="1" speed="13.89" priority="1"/>'
           '<edge id="NA" from="N" to="A" numLanes="1" speed="13.89" priority="1"/>')
    rou = ('<flow id="bus" type="bus" begin="0" end="240" period="30" from="WA" to="AE" line="WE"/>'
           '<flow id="left" type="car" begin="0" end="300" period="11" from="WA" to="AN"/>'
           '<flow id="oncoming" type="car" begin="0" end="300" period="5" from="EA" to="AW"/>')
    cfg = build(tmp_path, nod, edg, rou)
    out = tmp_path / "out"
    s = run_fleet(cfg, out, "hmpc", 330)
    b = assert_safe_and_live(s, out, min_buses=8)
    waited = b[(b["junction_reason"] == "foe") & (b["speed_mps"] < 0.1) & (b["edge"] == "WA")]
    assert len(waited) > 0, "no bus waited behind a left turn"
