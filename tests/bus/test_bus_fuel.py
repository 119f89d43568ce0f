import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_eacc.bus.fuel import evaluate_trace, parse_cycle_csv, step_fuel
from sumo_eacc.bus.model import load_bus_model
from sumo_eacc.bus.params import BusParams
from sumo_eacc.errors import InputError


def test_engine_off_burns_nothing(any_model):
    for v, a in [(0, 0), (8, 0), (8, -1), (12, 0.3)]:
        s = step_fuel(any_model, v, a, 0.0, engine_on=False)
        assert s.fuel_g_s == 0.0
    assert not step_fuel(any_model, 8, 0.5, 0.0, engine_on=False).feasible  # traction without engine
    assert step_fuel(any_model, 8, -1.0, 0.0, engine_on=False).feasible  # gliding/braking is fine


def test_standstill_is_idle_fuel(any_model):
    e = any_model.engine
    s = step_fuel(any_model, 0.0, 0.0, 0.0, True)
    assert s.fuel_g_s == pytest.approx(e.idle_fuel_g_s)
    assert s.engine_speed_rad_s == pytest.approx(e.idle_speed_rad_s)
    assert s.traction_N == 0.0 and s.torque_Nm == 0.0
    # on a grade the brakes hold the bus; still idle fuel
    s = step_fuel(any_model, 0.0, 0.0, 0.05, True)
    assert s.fuel_g_s == pytest.approx(e.idle_fuel_g_s) and s.brake_N > 0
    # SUMO's noise on a standing bus (v ~ 1e-14, a ~ +-1e-15) is standstill whatever its sign
    for a in (5e-15, -5e-15):
        s = step_fuel(any_model, 1e-14, a, 0.0, True)
        assert s.traction_N == 0.0 and s.fuel_g_s == pytest.approx(e.idle_fuel_g_s)
    # a launch, however gentle, is not
    s = step_fuel(any_model, 0.0, 0.05, 0.0, True)
    assert s.traction_N > 0 and s.fuel_g_s > e.idle_fuel_g_s


def test_coasting_with_engine_on_burns_zero_torque_fuel_of_the_gear(any_model):
    e = any_model.engine
    s = step_fuel(any_model, 10.0, -0.8, 0.0, True)
    assert s.traction_N == 0 and s.brake_N > 0 and s.torque_Nm == 0
    assert s.fuel_g_s == pytest.approx(e.fuel_rate_g_s(s.engine_speed_rad_s, 0.0))
    assert s.fuel_g_s >= e.idle_fuel_g_s
    assert s.gear == any_model.gear_for(10.0, 0.0)


def test_traction_step_is_the_map_at_the_rule_gear(any_model):
    p, e = any_model.params, any_model.engine
    v, a = 9.0, 0.4
    s = step_fuel(any_model, v, a, 0.0, True)
    F = p.equivalent_mass_kg * a + p.rolling_coefficient * p.mass_kg * p.gravity_m_s2 + \
        0.5 * p.air_density_kg_m3 * p.frontal_area_m2 * p.drag_coefficient * v * v
    assert s.traction_N == pytest.approx(F)
    assert s.gear == any_model.gear_for(v, F)
    i = p.gear_ratios[s.gear] * p.final_drive_ratio
    assert s.engine_speed_rad_s == pytest.approx(v * i / p.wheel_radius_m)
    assert s.torque_Nm == pytest.approx(F * p.wheel_radius_m / (i * p.transmission_efficiency))
    assert s.fuel_g_s == pytest.approx(e.fuel_rate_g_s(s.engine_speed_rad_s, s.torque_Nm))
    # wheel energy / fuel energy is below engine efficiency x transmission efficiency
    assert F * v / (s.fuel_g_s * e.lhv_J_per_g) < 0.5 * p.transmission_efficiency


def test_physical_monotonicity(any_model):
    base = step_fuel(any_model, 8.0, 0.3, 0.0).fuel_g_s
    assert step_fuel(any_model, 8.0, 0.6, 0.0).fuel_g_s > base
    assert step_fuel(any_model, 8.0, 0.3, 0.03).fuel_g_s > base
    heavy = load_bus_model(BusParams(mass_kg=17_000)) if any_model.engine.source != "built-in parametric" else None
    if heavy is not None:
        assert step_fuel(heavy, 8.0, 0.3, 0.0).fuel_g_s > base


def test_infeasible_demand_is_counted_at_full_load(any_model):
    e = any_model.engine
    s = step_fuel(any_model, 8.0, 3.0, 0.0)  # ~ 350 kW at the wheel: beyond 210 kW
    assert not s.feasible
    assert s.torque_Nm == pytest.approx(float(e.max_torque_Nm(s.engine_speed_rad_s)))
    assert s.fuel_g_s >= step_fuel(any_model, 8.0, 1.0, 0.0).fuel_g_s
    tr = evaluate_trace(any_model, [0, 1, 2, 3], [8.0, 8.0, 11.0, 11.0])
    assert tr.infeasible_steps == 1 and tr.fuel_g_s[1] > 0


def test_trace_totals(any_model):
    e = any_model.engine
    t = np.arange(0, 101.0)
    tr = evaluate_trace(any_model, t, np.full(t.size, 10.0))
    assert tr.distance_km == pytest.approx(1.0)
    assert tr.duration_s == 100.0
    assert tr.fuel_g == pytest.approx(100 * step_fuel(any_model, 10.0, 0.0).fuel_g_s)
    assert tr.fuel_l_per_100km == pytest.approx(tr.fuel_g / e.fuel_density_g_per_L / 1.0 * 100)
    assert 10 < tr.fuel_l_per_100km < 40  # a 13.5 t bus cruising steadily at 36 km/h
    assert tr.idle_fuel_g == 0.0 and tr.infeasible_steps == 0
    idle = evaluate_trace(any_model, t, np.zeros(t.size))
    assert idle.fuel_g == pytest.approx(100 * e.idle_fuel_g_s) == pytest.approx(idle.idle_fuel_g)
    assert idle.distance_km == 0 and np.isnan(idle.fuel_l_per_100km)
    assert idle.totals()["fuel_l_per_100km"] is None
    off = evaluate_trace(any_model, t, np.zeros(t.size), engine_on=np.zeros(t.size, bool))
    assert off.fuel_g == 0.0


def test_trace_matches_step_fuel_and_engine_on_mask(any_model):
    t = np.arange(0, 41.0)
    v = np.clip(np.concatenate([np.linspace(0, 10, 15), np.full(15, 10), np.linspace(10, 0, 11)]), 0, None)
    on = np.ones(t.size, bool)
    on[20:28] = False
    tr = evaluate_trace(any_model, t, v, engine_on=on)
    for k in range(t.size - 1):
        s = step_fuel(any_model, 0.5 * (v[k] + v[k + 1]), v[k + 1] - v[k], 0.0, bool(on[k]))
        assert tr.fuel_g_s[k] == pytest.approx(s.fuel_g_s)
        assert tr.gear[k] == s.gear
    assert np.all(tr.fuel_g_s[20:28] == 0)


@pytest.mark.parametrize("t, v, msg", [
    ([0, 1], [0, -1], "negative"),
    ([0, 0, 1], [0, 1, 2], "increasing"),
    ([0, 1, 2], [0, np.nan, 2], "non-finite"),
    ([0, 1], [0, 20], "acceleration"),
    ([0], [0], "at least 2"),
    ([0, 1, 2], [0, 1], "expected"),
])
def test_trace_validation(model, t, v, msg):
    with pytest.raises(InputError, match=msg):
        evaluate_trace(model, t, v)


def test_step_fuel_is_a_pure_function(model):
    """The same step gives the same numbers on every call (no state carried between calls).
    Its speed per call is a benchmark (tools/bench_timing.py), never asserted in a unit test."""
    first = [step_fuel(model, 5.0 + 0.01 * k, 0.3, 0.01, True) for k in range(50)]
    again = [step_fuel(model, 5.0 + 0.01 * k, 0.3, 0.01, True) for k in range(50)]
    assert first == again
    assert all(np.isfinite(r.fuel_g_s) and r.fuel_g_s >= 0.0 for r in first)


def test_parse_cycle_csv_basic():
    c = parse_cycle_csv("# comment\ntime_s,speed_mps,grade_percent\n0,0,1\n# mid\n1,1.5,2\n", "grade_percent")
    assert c.time_s.tolist() == [0, 1] and c.speed_mps.tolist() == [0, 1.5]
    assert c.grade_rad[1] == pytest.approx(np.arctan(0.02))
    c = parse_cycle_csv("time_s,speed_mps,grade_decimal\n0,0,-0.07\n1,1,0\n", "grade_decimal")
    assert c.grade_rad[0] == pytest.approx(np.arctan(-0.07))


@pytest.mark.parametrize("text, msg", [
    ("", "no header"),
    ("time,speed\n0,0\n1,1\n", "no column 'time_s'"),
    ("time_s,speed_mps\n0,0\n", "at least 2"),
    ("time_s,speed_mps\n0,0\n1,abc\n", "not a number"),
    ("time_s,speed_mps\n0,0\n1,nan\n", "non-finite"),
    ("time_s,speed_mps\n0,0\n1,\n", "not a number"),
    ("time_s,speed_mps\n0,0\n1,-2\n", "negative"),
    ("time_s,speed_mps\n1,0\n0,1\n", "does not increase"),
    ("time_s,speed_mps\n0,0\n1,90\n", "km/h"),
])
def test_parse_cycle_csv_errors(text, msg):
    with pytest.raises(InputError, match=msg) as exc:
        parse_cycle_csv(text)
    assert "\n" not in str(exc.value)


_cell = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-5, 100).map(str),
                  st.text(alphabet="0123456789.-e,#\" nNaI", max_size=6))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(rows=st.lists(st.lists(_cell, min_size=0, max_size=4), max_size=12),
       header=st.sampled_from(["time_s,speed_mps", "speed_mps,time_s,grade_rad", "time_s", "x,y", ""]),
       junk=st.text(max_size=30))
def test_parser_and_evaluation_fuzz(model, rows, header, junk):
    text = header + "\n" + "\n".join(",".join(r) for r in rows) + ("\n" + junk if junk else "")
    try:
        c = parse_cycle_csv(text, "grade_rad" if "grade_rad" in header else None)
        r = evaluate_trace(model, c.time_s, c.speed_mps, c.grade_rad)
    except InputError as exc:
        assert "\n" not in str(exc)
        return
    assert np.isfinite(r.fuel_g) and r.fuel_g >= 0 and r.distance_km >= 0


@pytest.mark.parametrize("grade", [0.0, 0.03])
def test_full_load_accel_is_the_edge_of_what_the_engine_delivers(any_model, grade):
    """BusModel.full_load_accel_mps2 is where step_fuel turns infeasible: just below it some gear
    delivers the traction, just above none does (launch speeds included); it falls with speed
    above the launch, as the full-load power of a diesel spread over more speed does."""
    v = np.array([0.5, 2.0, 5.0, 7.0, 9.0, 10.74, 10.76, 12.0, 13.9, 16.0, 19.0])
    a = any_model.full_load_accel_mps2(v, grade)
    for vi, ai in zip(v, a):
        assert step_fuel(any_model, vi, ai - 0.01, grade, True).feasible, vi
        assert not step_fuel(any_model, vi, ai + 0.01, grade, True).feasible, vi
    hi = any_model.full_load_accel_mps2(np.arange(8.0, 20.0, 0.5))
    assert np.all(np.diff(hi) < 0)
    assert any_model.full_load_accel_mps2(12.0, 0.03) < any_model.full_load_accel_mps2(12.0, 0.0)
