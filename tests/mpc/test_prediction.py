"""mpc/prediction.py: the lead's speeds over the horizon (PMPC, FTMPC, constant acceleration)."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc.mpc.observation import LeaderObs
from sumo_eacc.mpc.prediction import predict_lead_speeds


def lead(v=10.0, a=0.0, future=None):
    return LeaderObs("lead", 30.0, v, a, None if future is None else np.asarray(future, float))


@pytest.mark.parametrize("N", [1, 8, 25])
def test_every_method_gives_n_plus_one_speeds_starting_with_the_measurement(N):
    for method, leader in (("pmpc", lead(7.0, future=np.linspace(6.0, 9.0, 40))), ("ftmpc", lead(7.0)),
                           ("constant-accel", lead(7.0, 0.5))):
        v, used = predict_lead_speeds(leader, N, 0.2, method)
        assert v.shape == (N + 1,) and used == method
        assert v[0] == 7.0


def test_pmpc_uses_the_known_future_and_holds_its_last_value():
    v, used = predict_lead_speeds(lead(5.0, future=[4.0, 6.0, 8.0]), 5, 0.2, "pmpc")
    assert used == "pmpc"
    # the measurement wins for now; the profile follows; past its end its last value holds
    assert v.tolist() == [5.0, 6.0, 8.0, 8.0, 8.0, 8.0]


def test_pmpc_without_a_future_is_ftmpc_and_says_so():
    v, used = predict_lead_speeds(lead(6.5), 8, 0.2, "pmpc")
    assert used == "ftmpc"
    assert np.all(v == 6.5)


def test_constant_accel_extrapolates_and_stops_at_standstill_and_the_cap():
    v, _ = predict_lead_speeds(lead(2.0, -2.0), 8, 0.2, "constant-accel")
    assert v[:6].tolist() == pytest.approx([2.0, 1.6, 1.2, 0.8, 0.4, 0.0])
    assert np.all(v >= 0.0) and np.all(np.diff(v) <= 0.0)
    up, _ = predict_lead_speeds(lead(19.0, 3.0), 8, 0.2, "constant-accel", v_cap_mps=20.0)
    assert up.max() == 20.0 and np.all(np.diff(up) >= 0.0)


def test_no_method_predicts_negative_or_capped_speeds():
    rng = np.random.default_rng(0)
    for _ in range(200):
        v0 = float(rng.uniform(-1.0, 50.0))
        leader = lead(v0, float(rng.uniform(-5, 5)), rng.uniform(-2.0, 50.0, 30))
        for method in ("pmpc", "ftmpc", "constant-accel"):
            v, _ = predict_lead_speeds(leader, 15, 0.2, method, v_cap_mps=40.0)
            assert np.all(v >= 0.0) and np.all(v <= 40.0)
