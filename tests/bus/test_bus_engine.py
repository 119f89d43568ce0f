import csv

import numpy as np
import pytest

from sumo_eacc import config
from sumo_eacc.bus import engine as eng
from sumo_eacc.bus.params import RPM, BusParams


def test_best_bsfc_within_3_percent_of_204(any_model):
    bsfc, w, t = any_model.engine.best_bsfc()
    assert bsfc == pytest.approx(204.0, rel=0.03)
    assert t > 0 and any_model.engine.min_speed_rad_s <= w <= any_model.engine.max_speed_rad_s


def test_efficiency_below_half_everywhere(any_model):
    e = any_model.engine
    W, T = e.envelope_points(150, 150)
    assert np.max(e.efficiency(W, T)) < 0.5
    # also on every stored grid cell, including the unreachable ones above full load
    Wg, Tg = np.meshgrid(e.speed_grid_rad_s, e.torque_grid_Nm, indexing="ij")
    assert np.max(e.efficiency(Wg, Tg)) < 0.5
    assert np.min(e.efficiency(W, T)) > 0.0


def test_scaled_to_the_bus_engine(any_model):
    e = any_model.engine
    assert e.peak_torque_Nm == pytest.approx(1120.0, rel=1e-6)
    assert e.max_power_kW() == pytest.approx(210.0, rel=0.02)
    assert e.max_speed_rad_s == pytest.approx(2450 * RPM, rel=1e-6)
    assert e.min_speed_rad_s == pytest.approx(700 * RPM, rel=1e-4)


def test_fuel_rises_with_torque_and_idle_is_map_at_zero_torque(any_model):
    e = any_model.engine
    w = np.linspace(e.min_speed_rad_s, e.max_speed_rad_s, 40)
    for wi in w:
        t = np.linspace(0, e.max_torque_Nm(wi), 30)
        f = e.fuel_rate_g_s(np.full_like(t, wi), t)
        assert np.all(np.diff(f) > -1e-9)
    assert e.idle_fuel_g_s == pytest.approx(e.fuel_rate_g_s(e.idle_speed_rad_s, 0.0))
    assert 0.15 < e.idle_fuel_g_s < 0.8  # 0.6-3 L/h: a heavy-duty diesel at idle


def test_zero_torque_fuel_rises_with_speed_after_fill_repair(any_model):
    e = any_model.engine
    f0 = e.fuel_g_s[:, 0]
    assert np.all(np.diff(f0) > 0)
    assert np.max(np.diff(f0) / f0[:-1]) < 0.15  # no jumps like the raw 0.374 -> 0.517 -> 0.659


def test_scaling_keeps_each_normalized_point_efficiency(model):
    if model.engine.source != eng.SOURCE_ADVISOR:
        pytest.skip("no ADVISOR FC_CI60 data in the data dir")
    e = model.engine
    path = config.data_file(eng.ADVISOR_LONG)
    with open(path) as fh:
        rows = [r for r in csv.DictReader(fh) if float(r["within_max_torque"]) > 0 and float(r["torque_Nm"]) > 0]
    checked = 0
    for r in rows:
        w, t, f = float(r["speed_rad_s"]), float(r["torque_Nm"]), float(r["fuel_g_s"])
        if float(r["speed_rpm"]) >= eng.ADVISOR_FILL_FROM_RPM and t < 20:
            continue  # repaired fill cells
        eta_ref = w * t / (f * e.lhv_J_per_g)
        assert e.efficiency(w / e.speed_scale, t * e.torque_scale) == pytest.approx(eta_ref, rel=1e-9)
        checked += 1
    assert checked > 600
    # the literal eq. 11 (T_new w_new / (m_ref H_u)) would exceed 1 somewhere: that is why it is not used
    literal = max(float(r["speed_rad_s"]) * float(r["torque_Nm"]) / (float(r["fuel_g_s"]) * e.lhv_J_per_g)
                  for r in rows) * e.torque_scale / e.speed_scale
    assert literal > 1.0


def test_sources(model, builtin_model):
    assert builtin_model.engine.source == "built-in parametric"
    assert model.engine.source in ("ADVISOR FC_CI60 scaled", "built-in parametric")
    if config.data_dir() is not None and (config.data_dir() / eng.ADVISOR_LONG).is_file():
        assert model.engine.source == "ADVISOR FC_CI60 scaled"
        assert model.engine.fuel_density_g_per_L == 843.0


def test_empty_data_dir_falls_back_to_builtin(tmp_path, monkeypatch):
    monkeypatch.setenv(config.ENV_VAR, str(tmp_path))
    e = eng.load_engine_map(BusParams())
    assert e.source == "built-in parametric"
    assert e.fuel_density_g_per_L == eng.DEFAULT_DENSITY_G_PER_L


def test_no_data_dir_falls_back_to_builtin(monkeypatch):
    monkeypatch.setattr(config, "data_dir", lambda required=False: None)
    assert eng.load_engine_map().source == "built-in parametric"


def test_malformed_map_is_an_input_error(tmp_path, monkeypatch):
    (tmp_path / "engines").mkdir()
    (tmp_path / eng.ADVISOR_LONG).write_text("speed_rad_s,torque_Nm\n1,2\n")
    (tmp_path / eng.ADVISOR_LIMITS).write_text("speed_rad_s,max_torque_Nm\n1,2\n")
    monkeypatch.setenv(config.ENV_VAR, str(tmp_path))
    from sumo_eacc.errors import InputError

    with pytest.raises(InputError):
        eng.load_engine_map(BusParams())


def _broken_copy(tmp_path, has_data, long_lines=None, limits_lines=None):
    """The data folder's FC_CI60 tables with the fuel map / full-load table cut to their first lines."""
    if not has_data:
        pytest.skip("needs the data folder's FC_CI60 tables")
    src = config.data_dir()
    (tmp_path / "engines").mkdir()
    for rel, keep in ((eng.ADVISOR_LONG, long_lines), (eng.ADVISOR_LIMITS, limits_lines), (eng.ADVISOR_JSON, None)):
        text = (src / rel).read_text()
        if keep is not None:
            text = "".join(text.splitlines(keepends=True)[:keep])
        (tmp_path / rel).write_text(text)
    return tmp_path


@pytest.mark.parametrize("long_lines, limits_lines", [(1, None), (20, None), (None, 1)],
                         ids=["fuel-map-header-only", "fuel-map-20-lines", "full-load-header-only"])
def test_truncated_tables_are_one_line_input_errors(tmp_path, monkeypatch, has_data, long_lines, limits_lines):
    """A new user's broken copies of the data folder (session 8): a header-only fuel map gave an
    IndexError, one cut to 20 lines a RuntimeError in the gear fit, a header-only full-load table
    a ValueError: tracebacks. Each is now an InputError naming the map."""
    from sumo_eacc.bus.model import build_bus_model
    from sumo_eacc.errors import InputError

    d = _broken_copy(tmp_path, has_data, long_lines, limits_lines)
    monkeypatch.setenv(config.ENV_VAR, str(d))
    with pytest.raises(InputError) as exc:
        build_bus_model(BusParams())
    msg = str(exc.value)
    assert "\n" not in msg and "engine map" in msg
