"""Safety invariants as properties of the real MPCController (SUMO-free point-mass loop of
tests/mpc/closed_loop.py) over seeded random scenarios, and monitors proven by unsafe controllers.

Invariants, every step:
* gap ≥ d_min + h_s·v − 5 cm (the hard safe gap d_s of paper eq. 6);
* never past a stop line on amber/red after a moment of that non-green interval at which
  ``spat.could_stop(d, v, COMFORT_DECEL_MPS2)`` held (the one amber rule);
* every bus stop reached is served (never passed unserved);
* 0 ≤ v ≤ the speed limit (+0.1 m/s).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from closed_loop import FixedLight, run_closed_loop
from sumo_eacc.cosim.monitors import BusMonitor, SimEvents
from sumo_eacc.cosim.observe import Sensed
from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.observation import Command
from sumo_eacc.mpc.settings import MPCSettings
from sumo_eacc.spat import COMFORT_DECEL_MPS2, could_stop, signal_class

HERE = Path(__file__).resolve().parent
LIMIT = 14.0
GAP_TOL_M = 0.05


class Light(FixedLight):
    """closed_loop.FixedLight with windows from absolute cycle boundaries: its own loop
    (t += end - x) never ends when a boundary is closer than one ulp of t (t + dur == t) and
    fills the memory (seen with seed 5)."""

    def windows(self, now: float, horizon_s: float = 300.0):
        from sumo_eacc.spat import SignalWindow

        c0 = now - ((now + self.offset_s) % self.cycle_s)      # start of the running cycle
        out = []
        k = 0
        while True:
            base = c0 + k * self.cycle_s
            for a, b, st in ((0.0, self.green_s, "G"), (self.green_s, self.green_s + self.amber_s, "Y"),
                             (self.green_s + self.amber_s, self.cycle_s, "R")):
                lo, hi = base + a - now, base + b - now
                if hi > 1e-9:
                    out.append(SignalWindow(max(lo, 0.0), hi, st))
                if hi >= horizon_s:
                    return tuple(out)
            k += 1


@pytest.fixture(scope="module")
def hmpc():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8))


def random_lead(rng, duration_s: float):
    """Piecewise-constant acceleration in [-2.5, 1.2] m/s², speed kept in [0, 13] m/s."""
    dt = 0.1
    n = int(duration_s / dt) + 200
    v = np.empty(n)
    v[0] = rng.uniform(0.0, 10.0)
    a = 0.0
    for i in range(1, n):
        if i % int(rng.integers(20, 80)) == 0:
            a = rng.choice([rng.uniform(-2.5, -0.5), 0.0, rng.uniform(0.3, 1.2)])
        v[i] = min(max(v[i - 1] + a * dt, 0.0), 13.0)
    t = np.arange(n) * dt
    return lambda s: float(np.interp(s, t, v)), float(v[0])


def check_invariants(tr, settings, lights=(), stops=(), limit=LIMIT) -> dict:
    A = tr.arrays()
    t, x, v = A["t"], A["x"], A["v"]
    out = {"steps": len(t), "fallbacks": int((A["fallback"] > 0).sum())}
    # speed
    assert np.all(v >= -1e-9) and np.all(v <= limit + 0.1), (v.min(), v.max())
    # safe gap
    if np.isfinite(A["gap"]).any():
        margin = A["gap"] - (settings.d_min_m + settings.h_s_s * v)
        out["min_gap_margin_m"] = float(np.nanmin(margin))
        assert out["min_gap_margin_m"] >= -GAP_TOL_M, (out, t[int(np.nanargmin(margin))])
    # red lights (the monitor's rule, on the loop's exact light states)
    for L in lights:
        could = False
        for k in range(len(t) - 1):
            d = L.position_m - x[k]
            cls = signal_class(L.state(t[k]))
            if cls == "G":
                could = False
            elif d >= 0 and could_stop(d, v[k], COMFORT_DECEL_MPS2):
                could = True
            if x[k] < L.position_m <= x[k + 1]:   # the front crosses the line during step k
                assert not (cls != "G" and could), f"red-light violation at {L.tls_id}, t={t[k]:.1f}"
                could = False
    # bus stops: every stop the bus got to is served before it drives past its end
    for sid, (start, end) in stops:
        passed = np.flatnonzero(x > end + 0.5)
        if len(passed):
            assert sid in tr.dwell_served, f"bus stop {sid} missed (passed at t={t[passed[0]]:.1f})"
    return out


SLOW = pytest.mark.slow


@pytest.mark.parametrize("seed, duration", [(1, 25.0), (2, 25.0)] + [pytest.param(s, 90.0, marks=SLOW) for s in (3, 7, 8)])
def test_random_lead_never_inside_the_safe_gap(hmpc, seed, duration):
    rng = np.random.default_rng(seed)
    lead, v0 = random_lead(rng, duration)
    hmpc.reset()
    gap0 = rng.uniform(4.0 + v0 + 2.0, 40.0)
    tr = run_closed_loop(hmpc, duration, lead_speed=lead, lead_start_m=gap0, bus_v0=min(v0, 8.0),
                         speed_limit_mps=LIMIT)
    check_invariants(tr, hmpc.settings)


@pytest.mark.parametrize("seed", [4, 5] + [pytest.param(s, marks=SLOW) for s in (9, 10, 11)])
def test_random_light_and_bus_stop(hmpc, seed):
    rng = np.random.default_rng(seed)
    cycle = float(rng.uniform(40.0, 90.0))
    green = float(rng.uniform(0.4, 0.6) * cycle)
    light = Light("T", float(rng.uniform(120.0, 220.0)), cycle, green, 3.0, float(rng.uniform(0.0, cycle)))
    start = float(rng.uniform(light.position_m + 40.0, light.position_m + 120.0))
    stops = (("S", (start, start + float(rng.uniform(18.0, 30.0)))),)
    hmpc.reset()
    tr = run_closed_loop(hmpc, 55.0, lights=(light,), bus_stops=stops, bus_v0=float(rng.uniform(5.0, 12.0)),
                         speed_limit_mps=LIMIT, dwell_s=5.0)
    check_invariants(tr, hmpc.settings, lights=(light,), stops=stops)
    assert np.asarray(tr.x)[-1] > 100.0                       # it drove (it may wait at a red at the end)


@pytest.mark.parametrize("seed", [6] + [pytest.param(s, marks=SLOW) for s in (12, 13)])
def test_random_lead_through_a_light(hmpc, seed):
    """The lead ignores the light (it may pass on red): the bus must still stop for it."""
    rng = np.random.default_rng(seed)
    lead, v0 = random_lead(rng, 40.0)
    light = Light("T", float(rng.uniform(100.0, 200.0)), 60.0, 30.0, 3.0, float(rng.uniform(0, 60)))
    hmpc.reset()
    tr = run_closed_loop(hmpc, 40.0, lead_speed=lead, lead_start_m=20.0, bus_v0=min(v0, 8.0), lights=(light,),
                         speed_limit_mps=LIMIT)
    check_invariants(tr, hmpc.settings, lights=(light,))


def test_the_checker_itself_catches_violations():
    """The invariant checker must fail on a loop that breaks each rule (a constant 13 m/s bus)."""
    class Blind:
        dt_s, horizon = 0.2, 0
        settings = MPCSettings()

        def step(self, obs):
            return Command(13.0, 0.0, 0.0, 0.0, True, -1, "blind")
    red = Light("T", 100.0, 60.0, 1.0, 3.0, 10.0)      # red from t ≈ 0 to ~50 s
    with pytest.raises(AssertionError, match="red-light"):
        check_invariants(run_closed_loop(Blind(), 12.0, lights=(red,), bus_v0=13.0), Blind.settings, lights=(red,))
    with pytest.raises(AssertionError, match="missed"):
        stops = (("S", (50.0, 70.0)),)
        check_invariants(run_closed_loop(Blind(), 8.0, bus_stops=stops, bus_v0=13.0), Blind.settings, stops=stops)
    with pytest.raises(AssertionError):
        check_invariants(run_closed_loop(Blind(), 8.0, lead_speed=lambda t: 5.0, lead_start_m=30.0, bus_v0=13.0),
                         Blind.settings)
    with pytest.raises(AssertionError):
        check_invariants(run_closed_loop(Blind(), 3.0, bus_v0=13.0), Blind.settings, limit=10.0)


# ----------------------------------------------------------------- monitors: unsafe controllers
def _st(t, dist, v, **kw) -> Sensed:
    base = dict(vehicle_id="bus", time_s=t, edge="e1", lane="e1_0", lane_pos_m=dist, route_index=0,
                route_pos_m=dist, distance_m=dist, speed_mps=v, accel_mps2=0.0, grade_rad=0.0,
                speed_limit_mps=13.9, stop_state=0)
    base.update(kw)
    return Sensed(**base)


def _ev(t, ids=("bus",), arrived=(), changes=()):
    return SimEvents(t, (), frozenset(), frozenset(arrived), frozenset(ids), program_changes=frozenset(changes))


def test_monitor_jump_leader_vanished_and_program_change():
    m = BusMonitor("bus")
    m.update(_st(0.0, 0.0, 10.0, leader_id="car", leader_gap_m=30.0, leader_speed_mps=10.0), _ev(0.0, ("bus", "car")))
    ev = m.update(_st(0.2, 2.0, 10.0, leader_id="car", leader_gap_m=30.0, leader_speed_mps=10.0), _ev(0.2, ("bus", "car")))
    assert ev["ev_teleport"] == 0                                 # 2 m at 10 m/s: normal
    ev = m.update(_st(0.4, 40.0, 10.0, leader_id="car2", leader_gap_m=50.0, leader_speed_mps=9.0),
                  _ev(0.4, ("bus", "car2")))
    assert ev["ev_teleport"] == 1 and ev["ev_leader_vanished"] == 1 and ev["ev_cut_in"] == 0
    ev = m.update(_st(0.6, 42.0, 10.0, next_tls="T", next_tls_state="G", next_tls_distance_m=80.0),
                  _ev(0.6, ("bus", "car2"), changes=("T",)))   # car2 still there: out of sight, not lost
    assert ev["ev_program_change"] == 1 and ev["ev_leader_vanished"] == 0
    m2 = BusMonitor("bus")
    m2.update(_st(0.0, 0.0, 5.0, leader_id="car", leader_gap_m=20.0, leader_speed_mps=5.0), _ev(0.0, ("bus", "car")))
    ev = m2.update(_st(0.2, 1.0, 5.0), _ev(0.2, ("bus",), arrived=("car",)))
    assert ev["ev_leader_vanished"] == 0                          # it arrived: not lost


@pytest.mark.sumo
def test_unsafe_controller_trips_gap_speed_and_collision_monitors():
    """Complements tests/cosim/test_monitors.py (collisions, red lights, missed stops, negative
    margin): the speed-limit monitor trips too; with the supervisor on, collisions stay zero and
    the emergency-brake counter trips (the supervisor guards collisions, not d_s)."""
    code = f"""
import json, sys
sys.path[:0] = [{str(HERE.parent / "cosim")!r}]
from bad_controllers import reckless
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
r = run_simulation(load_scenario("paper_corridor"), lambda vid: reckless(),
                   RunOptions(until_s=40, safety_supervisor=SUP))
print(json.dumps(r.summary, default=str))
"""
    out = {}
    for sup in (False, True):
        p = subprocess.run([sys.executable, "-c", code.replace("SUP", str(sup))], capture_output=True, text=True,
                           timeout=180)
        assert p.returncode == 0, p.stderr[-2000:]
        out[sup] = json.loads(p.stdout.strip().splitlines()[-1])
    bad, guarded = out[False], out[True]
    assert bad["speeding_time_s"] > 0 and bad["min_gap_margin_m"] < 0 and bad["collisions"] >= 1
    assert guarded["collisions"] == 0 and guarded["emergency_brakes"] >= 1
    assert guarded["min_gap_margin_m"] is not None
