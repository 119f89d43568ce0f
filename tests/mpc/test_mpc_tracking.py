"""Free driving reaches the reference speed (issue 15, item 5: trip time against SUMO's driver).

The terminal cost-to-go priced the time the tail needs to reach v_term but not the fuel of the
kinetic energy it must buy, so accelerating inside the horizon always lost against deferring it:
on an empty road with a 13.89 m/s limit the HMPC settled at 9.5 m/s and the baseline at 10.75 m/s
(a430a6f), 23-35 % slower trips than SUMO's driver. And a bus that does drive at the limit must
see a lower limit ahead in time (a drop to 8.33 m/s entered its 1.6 s horizon 22 m before it:
level-3 fallbacks).
"""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc.bus import model as model_mod
from sumo_eacc.mpc.controller import MPCController, braking_envelope
from sumo_eacc.mpc.observation import Observation
from sumo_eacc.mpc.settings import MPCSettings

DT = 0.2
LIMIT = 13.89


@pytest.fixture(scope="module")
def bus_model():
    return model_mod.load_bus_model()


def drive(c, seconds, v0=0.0, grade=0.0, limits=None):
    """Closed loop on a straight road (the MPC's command obeyed exactly); speeds, statuses."""
    d_prof, lim_prof = limits if limits is not None else (np.array([0.0, 5000.0]), np.full(2, LIMIT))
    v, x, t = v0, 0.0, 0.0
    vs, xs, status = [], [], []
    for _ in range(int(seconds / DT)):
        d = d_prof - x
        keep = d > 0.0
        d = np.concatenate(([0.0], d[keep]))
        lim = np.concatenate(([np.interp(x, d_prof, lim_prof)], lim_prof[keep]))
        obs = Observation(time_s=t, speed_mps=v, accel_mps2=0.0, profile_distance_m=d,
                          profile_grade_rad=np.full(len(d), np.arctan(grade)), profile_speed_limit_mps=lim,
                          lights=(), leader=None, bus_stop=None)
        cmd = c.step(obs)
        x += DT / 2 * (v + cmd.speed_mps)
        v = cmd.speed_mps
        t += DT
        vs.append(v)
        xs.append(x)
        status.append(cmd.fallback_level)
    return np.array(vs), np.array(xs), np.array(status)


@pytest.mark.parametrize("grade", [0.0, 0.02])
@pytest.mark.parametrize("v0", [0.0, 9.8])
def test_baseline_cruises_at_the_limit(bus_model, grade, v0):
    c = MPCController(MPCSettings(formulation="baseline", horizon=8), bus_model)
    v, _, fb = drive(c, 60.0, v0, grade)
    assert np.all(fb == 0)
    assert v[-100:].mean() >= LIMIT - 0.3, v[-100:].mean()


@pytest.mark.parametrize("grade", [0.0, 0.02])
@pytest.mark.parametrize("v0", [0.0, 9.8])
def test_hmpc_pulses_and_glides_close_to_the_limit(bus_model, grade, v0):
    """The HMPC may glide below the reference, but around it: within 1.5 m/s on average, never
    below 12 m/s once it got there (old code: 9.5 m/s flat)."""
    c = MPCController(MPCSettings(formulation="hmpc", horizon=8), bus_model)
    v, _, fb = drive(c, 60.0, v0, grade)
    assert np.all(fb == 0)
    assert v[-100:].mean() >= LIMIT - 1.5, v[-100:].mean()
    assert v[-100:].min() >= 12.0, v[-100:].min()


@pytest.mark.parametrize("formulation", ["hmpc", "baseline"])
def test_a_lower_limit_ahead_is_met_without_a_fallback(bus_model, formulation):
    """A 50 km/h road turning 30 km/h 400 m on: the bus is at the lower limit where it starts,
    with no fallback (without the braking envelope: level-3 fallbacks at 13.7 m/s)."""
    d = np.array([0.0, 400.0, 400.001, 5000.0])
    lim = np.array([LIMIT, LIMIT, 8.33, 8.33])
    c = MPCController(MPCSettings(formulation=formulation, horizon=8), bus_model)
    v, x, fb = drive(c, 60.0, 13.0, 0.0, (d, lim))
    assert np.all(fb == 0), np.flatnonzero(fb)
    assert x[-1] > 450.0
    assert np.all(v[x > 400.5] <= 8.33 + 1e-6)


def test_braking_envelope():
    env = braking_envelope(np.array([0.0, 100.0, 100.001, 200.0]), np.array([14.0, 14.0, 8.0, 8.0]), 1.5)
    assert env[2] == 8.0 and env[3] == 8.0
    assert env[1] == pytest.approx(np.sqrt(64.0 + 2 * 1.5 * 0.001))
    assert env[0] == pytest.approx(min(14.0, np.sqrt(env[1] ** 2 + 2 * 1.5 * 100.0)))
