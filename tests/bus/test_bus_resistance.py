import numpy as np
import pytest

from sumo_eacc.bus.params import BusParams
from sumo_eacc.bus.resistance import (aero_force_N, aero_linearization, desired_gap_m, grade_force_N,
                                      rolling_force_N, safe_gap_m)
from sumo_eacc.errors import InputError

P = BusParams()


def test_resistance_formulas():
    assert rolling_force_N(P, 0.0) == pytest.approx(0.007 * 13_500 * 9.81)
    th = np.arctan(0.05)
    assert rolling_force_N(P, th) == pytest.approx(0.007 * 13_500 * 9.81 * np.cos(th))
    assert grade_force_N(P, th) == pytest.approx(13_500 * 9.81 * np.sin(th))
    assert grade_force_N(P, -th) == pytest.approx(-grade_force_N(P, th))
    assert aero_force_N(P, 10.0) == pytest.approx(0.5 * 1.225 * 8.0 * 0.67 * 100.0)


def test_paper_linearization_is_negative_at_low_speed():
    lin = aero_linearization(P, "paper")
    assert (lin.p1, lin.p2) == (27.711, -168.459)
    assert lin.zero_crossing_mps() == pytest.approx(6.079, abs=1e-3)
    assert lin.force_N(P, 0.0) < -500  # pushes a standing bus forward


def test_fitted_linearization_is_nonnegative_and_close_on_the_bus_range():
    lin = aero_linearization(P)
    assert lin.kind == "fitted"
    v = np.linspace(0, 15, 301)
    assert np.all(lin.force_N(P, v) >= 0)
    assert np.max(np.abs(lin.force_N(P, v) - aero_force_N(P, v))) < 200.0
    # it is the least-squares line through the origin: no other slope does better
    err = lambda p1: np.sum((p1 * v - v**2) ** 2)  # noqa: E731
    assert err(lin.p1) <= min(err(lin.p1 * 0.98), err(lin.p1 * 1.02))


def test_unknown_linearization():
    with pytest.raises(InputError):
        aero_linearization(P, "cubic")


def test_gaps():
    assert safe_gap_m(10.0, 5.0, 1.2) == pytest.approx(17.0)
    assert desired_gap_m(np.array([0.0, 10.0]), 20.0, 2.0).tolist() == [20.0, 40.0]
