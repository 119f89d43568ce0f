import dataclasses
import math

import pytest

from sumo_eacc.bus.params import BusParams, rpm_to_rad_s
from sumo_eacc.errors import InputError


def test_defaults_are_the_documented_bus():
    p = BusParams()
    assert p.mass_kg == 13_500.0  # curb 11 500 + payload 2 000 (VECTO demo city bus)
    assert p.gear_ratios == (3.43, 2.01, 1.42, 1.00)
    assert p.final_drive_ratio == 5.34
    assert p.transmission_efficiency == 0.85
    assert p.gravity_m_s2 == 9.81
    assert p.equivalent_mass_kg == pytest.approx(1.08 * 13_500.0)
    assert p.engine_max_torque_Nm == 1120.0 and p.engine_rated_power_kW == 210.0
    assert p.idle_speed_rad_s == pytest.approx(rpm_to_rad_s(700))


def test_frozen_and_hashable():
    p = BusParams()
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.mass_kg = 1.0
    assert hash(p) == hash(BusParams())
    assert p.with_mass(15_000).mass_kg == 15_000


def test_every_default_has_a_source_in_the_docstring():
    doc = BusParams.__doc__
    for f in dataclasses.fields(BusParams):
        assert f"``{f.name}``" in doc, f.name


@pytest.mark.parametrize("name, value", [
    ("mass_kg", -1.0), ("mass_kg", 1e9), ("mass_kg", math.nan), ("mass_kg", "heavy"),
    ("rot_mass_factor", 0.9), ("drag_coefficient", 0.0), ("frontal_area_m2", math.inf),
    ("rolling_coefficient", 0.5), ("wheel_radius_m", 0.0), ("transmission_efficiency", 1.2),
    ("idle_speed_rad_s", 0.0), ("max_brake_force_N", -5.0), ("gravity_m_s2", 1.6),
])
def test_impossible_values_raise_one_line_input_error(name, value):
    with pytest.raises(InputError) as exc:
        BusParams(**{name: value})
    assert name in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("ratios", [(), (1.0, 2.0), (3.0, 3.0), (3.0, -1.0), ("a",)])
def test_bad_gear_ratios(ratios):
    with pytest.raises(InputError):
        BusParams(gear_ratios=ratios)


def test_max_speed_must_exceed_idle():
    with pytest.raises(InputError):
        BusParams(idle_speed_rad_s=rpm_to_rad_s(1000), engine_max_speed_rad_s=rpm_to_rad_s(1200))
