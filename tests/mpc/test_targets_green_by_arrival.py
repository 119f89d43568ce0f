"""A red light the bus can no longer stop for but which is green whenever the bus can reach its
line (``mpc.targets.green_whenever_reached``): no impossible stop target, no level-3 safe stop."""

from __future__ import annotations

import numpy as np
import pytest

from sumo_eacc import spat
from sumo_eacc.mpc.controller import make_controller
from sumo_eacc.mpc.observation import Observation
from sumo_eacc.mpc.settings import MPCSettings
from sumo_eacc.mpc.targets import green_whenever_reached, red_aim


def _red_then_green(d, green_at_s, exact=True):
    return spat.LightAhead("C3", d, (spat.SignalWindow(0.0, green_at_s, "R"), spat.SignalWindow(green_at_s, 30.0, "G"),
                                     spat.SignalWindow(30.0, 1e9, "R")), exact=exact)


@pytest.mark.parametrize("style", [{}, {"comfort_decel_mps2": 2.5, "gear_prediction": "kickdown",
                                        "green_wave_margin_s": 0.5}])
def test_green_before_the_bus_can_arrive_is_driven_through_not_a_safe_stop(style):
    """city_grid, --drive punctual, bus2 at t = 302.8 s: 7.38 m/s, 2.43 m before C3, red for
    0.2 s more. It was a level-3 fallback (safe stop at 4.5 m/s²) in both styles."""
    c = make_controller("hmpc", horizon=8, **style)
    obs = Observation(0.0, 7.38, -1.25, np.array([0.0, 2000.0]), np.zeros(2), np.full(2, 13.9),
                      lights=(_red_then_green(2.43, 0.2),))
    cmd = c.step(obs)
    assert cmd.fallback_level == 0 and cmd.speed_mps > 6.5
    assert not np.isfinite(cmd.stop_target_m)


def test_the_rule_needs_green_over_every_possible_arrival():
    s = MPCSettings(formulation="hmpc")
    assert green_whenever_reached(s, _red_then_green(2.43, 0.2), 2.43, 7.38)
    assert not green_whenever_reached(s, _red_then_green(2.43, 0.6), 2.43, 7.38)   # can arrive in the red
    assert not green_whenever_reached(s, _red_then_green(2.43, 0.2, exact=False), 2.43, 7.38)  # actuated
    assert not green_whenever_reached(s, _red_then_green(30.0, 0.2), 30.0, 7.38)   # it can still stop
    # red_aim: the stop target stays where the bus may arrive in the red
    assert red_aim(s, _red_then_green(2.43, 0.6), 7.38) == pytest.approx(2.43)
    assert red_aim(s, _red_then_green(2.43, 0.2), 7.38) is None
