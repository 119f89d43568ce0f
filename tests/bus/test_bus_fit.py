import numpy as np
import pytest

from sumo_eacc.bus.fit import COEF_NAMES
from sumo_eacc.bus.gearbox import best_gear, gear_speed_limits_mps, max_traction_N


def test_four_gears_each_with_a_region(any_model):
    assert [g.gear for g in any_model.gears] == [1, 2, 3, 4]
    assert set(np.unique(any_model.grid.gear)) >= {0, 1, 2, 3}
    for g in any_model.gears:
        assert set(g.coef) == set(COEF_NAMES)


def test_hessians_psd(any_model):
    for g in any_model.gears:
        H = g.hessian()
        assert np.allclose(H, H.T)
        assert np.linalg.eigvalsh(H).min() >= -1e-9, g.gear
        # f_app is convex along random lines: second difference >= 0
        rng = np.random.default_rng(g.gear)
        for _ in range(50):
            x0, d = rng.uniform(0, 20, 2), rng.normal(size=2)
            f = [g.f_app_kW(*(x0 + s * d)) for s in (-1.0, 0.0, 1.0)]
            assert f[0] + f[2] - 2 * f[1] >= -1e-6


def test_fit_quality_per_gear(any_model):
    for g in any_model.gears:
        assert g.r2 >= 0.95, (g.gear, g.r2)
        assert g.rmse_kW < 25.0
        assert g.n_points > 100


def test_fit_matches_the_map_in_the_region_interior(any_model):
    """f_app in kW with v in m/s and F in kN reproduces the fuel power map to within a few RMSE."""
    grid = any_model.grid
    V, F = np.meshgrid(grid.v_mps, grid.force_N, indexing="ij")
    for g in any_model.gears:
        m = grid.gear == g.gear - 1
        pred = g.f_app_kW(V[m], F[m] / 1e3)
        assert np.mean(np.abs(pred - grid.fuel_power_kW[m])) < 1.5 * g.rmse_kW


def test_big_m_bound_f_app_at_zero_traction_below_p_max(any_model):
    for g in any_model.gears:
        v = np.linspace(g.v_min_mps, g.v_max_mps, 200)
        assert np.all(g.f_app_kW(v, 0.0) <= g.p_max_kW + 1e-6)
        # P_max bounds the map and f_app over the whole region
        grid = any_model.grid
        V, F = np.meshgrid(grid.v_mps, grid.force_N, indexing="ij")
        m = grid.gear == g.gear - 1
        assert g.p_max_kW >= np.max(grid.fuel_power_kW[m]) - 1e-9
        assert g.p_max_kW >= np.max(g.f_app_kW(V[m], F[m] / 1e3)) - 1e-6
        assert 200 < g.p_max_kW < 800  # fuel power of a 210 kW engine at ~35-40 % efficiency
        assert g.p_out_max_kW <= 211.0


def test_ft_max_is_deliverable_in_that_gear(any_model):
    p, e = any_model.params, any_model.engine
    for g in any_model.gears:
        lo, hi = gear_speed_limits_mps(p, e, g.gear - 1)
        v = np.linspace(lo, hi, 300)
        cap = max_traction_N(p, e, v)[g.gear - 1].max()
        assert 0 < g.ft_max_N <= cap + 1e-6
    ft = [g.ft_max_N for g in any_model.gears]
    assert ft == sorted(ft, reverse=True)


def _brute_force(p, e, v, F):
    """Independent feasibility and fuel per gear, straight from the definitions."""
    out = []
    for gi, ratio in enumerate(p.gear_ratios):
        i = ratio * p.final_drive_ratio
        w_locked = v * i / p.wheel_radius_m
        T = max(F, 0.0) * p.wheel_radius_m / (i * p.transmission_efficiency)
        w = w_locked
        if gi == 0 and w_locked < e.speed_for_torque_rad_s(e.peak_torque_Nm):
            # launch slip: the lowest engine speed >= max(locked, idle) that delivers T
            cands = np.linspace(max(w_locked, e.idle_speed_rad_s), e.max_speed_rad_s, 4000)
            okc = cands[e.max_torque_Nm(cands) >= T - 1e-6]
            if okc.size == 0:
                out.append(None)
                continue
            w = okc[0]
        if not (e.idle_speed_rad_s - 1e-9 <= w <= e.max_speed_rad_s + 1e-9) or T > e.max_torque_Nm(w) + 1e-6:
            out.append(None)
            continue
        out.append(e.fuel_rate_g_s(w, T))
    return out


def test_gear_rule_finds_a_feasible_gear_wherever_one_exists(any_model):
    p, e = any_model.params, any_model.engine
    vs = np.linspace(0.0, 24.0, 37)
    Fs = np.linspace(0.0, 40_000.0, 31)
    for v in vs:
        for F in Fs:
            fuels = _brute_force(p, e, v, F)
            g = any_model.gear_for(v, F)
            if all(f is None for f in fuels):
                assert g == -1, (v, F)
            else:
                assert g >= 0 and fuels[g] is not None, (v, F, g, fuels)
                best = min(f for f in fuels if f is not None)
                assert fuels[g] <= best * (1 + 2e-3) + 1e-6, (v, F, g, fuels)


def test_gear_for_speed_is_valid_and_upshifts_monotonically(any_model):
    gears = [any_model.gear_for_speed(v) for v in np.linspace(0, 30, 301)]
    assert list(any_model.gears_for_speeds(np.linspace(0, 30, 301))) == gears  # vectorized = scalar
    assert all(0 <= g < 4 for g in gears)
    assert gears == sorted(gears)
    assert gears[0] == 0 and gears[-1] == 3
    vf, Ff = np.meshgrid(np.linspace(0.1, 22, 50), [0.0, 5000.0])
    g, _ = best_gear(any_model.params, any_model.engine, vf, Ff)
    assert np.all(g >= 0)


def test_launch_speed(any_model):
    p = any_model.params
    v0 = any_model.launch_speed_mps
    assert v0 == pytest.approx(p.idle_speed_rad_s * p.wheel_radius_m / (3.43 * 5.34), rel=1e-4)
    assert any_model.gear_for(0.5 * v0, 10_000) == 0


def test_gear_table_matches_the_rule(any_model):
    """The tabulated light-load gear (change speeds by bisection) equals the rule itself."""
    rng = np.random.default_rng(3)
    table = any_model._speed_gear_table()
    assert table is not None and table[0].size >= 1  # a 4-speed bus changes gear
    edges = table[0]
    v = np.concatenate([rng.uniform(0.0, 35.0, 4000), edges, edges - 1e-6, edges + 1e-6,
                        edges - 3e-9, edges + 3e-9, [0.0, 1e-12]])
    assert np.array_equal(any_model.gears_for_speeds(v), any_model._gears_by_rule(np.maximum(v, 0.0)))


def test_kickdown_gear_delivers_the_acceleration_the_light_load_gear_cannot(any_model):
    """Physical property of the kickdown gear: at full throttle the transmission holds the gear
    that delivers the bus's acceleration limit (1 m/s², flat road), else its strongest gear; it
    never has less traction than the light-load gear's F_t,max where it replaces that gear."""
    from sumo_eacc.bus.gearbox import max_traction_N
    from sumo_eacc.bus.resistance import aero_force_N, rolling_force_N

    p = any_model.params
    v = np.linspace(0.5, 14.0, 55)
    kd = any_model.kickdown_gear(v, 1.0)
    full = max_traction_N(p, any_model.engine, v)
    need = rolling_force_N(p, 0.0) + aero_force_N(p, v) + p.equivalent_mass_kg * 1.0
    got = full[kd, np.arange(v.size)]
    assert np.all((got >= need - 1e-6) | (kd == np.argmax(full, axis=0)))
    gears, kicked, limit = any_model.kickdown_gears(v, np.full(v.size, 1e9), 1.0)
    rule = any_model.gears_for_speeds(v)
    rule_limit = np.array([any_model.gears[int(g)].ft_max_N for g in rule])
    assert np.all(limit[kicked] > rule_limit[kicked])
    assert np.all(gears[~kicked] == rule[~kicked]) and np.all(limit[~kicked] == rule_limit[~kicked])
    # a kicked-down step's limit is that gear's full load at v (the fit's F_t,max is its region's largest)
    assert np.all(limit[kicked] <= full[gears, np.arange(v.size)][kicked] + 1e-6)
    # above the 3->4 upshift of the light-load rule the 4th gear's 10.8 kN is what kickdown lifts
    top = v > 7.0
    assert kicked[top].all(), "a demand at the rule gear's limit kicks down above the last upshift"


def test_kickdown_has_hysteresis(model):
    v = np.full(4, 8.0)
    limit = model.gears[int(model.gears_for_speeds(v[:1])[0])].ft_max_N
    demand = np.array([0.96, 0.90, 0.90, 0.80]) * limit
    was = np.array([False, False, True, True])
    _, kicked, _ = model.kickdown_gears(v, demand, 1.0, kicked=was)
    assert kicked.tolist() == [True, False, True, False]
