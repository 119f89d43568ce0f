"""studies.savings: the one definition of fuel savings (per km, complete runs only)."""

from __future__ import annotations

import pytest

from sumo_eacc.studies.savings import Savings, fuel_savings_pct, incomplete_reason, savings_per_km_pct


def _run(fuel_g, km, done=True, frac=None, vid="bus0", end=None, **kw):
    frac = 1.0 if done and frac is None else frac
    bus = {"vehicle_id": vid, "route_completed": done, "route_fraction": frac,
           "route_end": end or ("arrived" if done else "running")}
    return {"fuel_g": fuel_g, "fuel_hbefa_g": kw.pop("hbefa", None), "distance_km": km, "route_completed": done,
            "route_fraction": frac, "buses": [bus], **kw}


def test_per_distance_numbers():
    base = _run(900.0, 1.8)                       # 500 g/km
    assert fuel_savings_pct(base, _run(810.0, 1.8)) == Savings(pytest.approx(10.0), None)
    # 400 g/km over a longer trip: 20 % per km although it burned more grams than the base
    sv = fuel_savings_pct(base, _run(960.0, 2.4))
    assert sv.pct == pytest.approx(20.0) and sv.reason is None and sv.text() == "+20.00 %"
    assert fuel_savings_pct(base, base).pct == 0.0
    assert fuel_savings_pct(base, _run(1100.0, 2.0)).pct == pytest.approx(-10.0)
    assert savings_per_km_pct(900.0, 1.8, 450.0, 1.8) == pytest.approx(50.0)
    for bad in ((None, 1.8, 450.0, 1.8), (900.0, 0.0, 450.0, 1.8), (900.0, 1.8, 450.0, 0.0), (0.0, 1.8, 1.0, 1.0),
                (float("nan"), 1.8, 1.0, 1.0)):
        assert savings_per_km_pct(*bad) is None
    hb = fuel_savings_pct(_run(1.0, 1.0, hbefa=1000.0), _run(1.0, 2.0, hbefa=1500.0), fuel_key="fuel_hbefa_g")
    assert hb.pct == pytest.approx(25.0)


def test_incomplete_runs_have_no_savings_and_say_why():
    base = _run(900.0, 1.8)
    short = _run(280.0, 0.37, done=False, frac=0.62)
    sv = fuel_savings_pct(base, short, other_name="hmpc")
    assert sv.pct is None
    assert sv.reason == "hmpc: bus0 did not complete its route (62 % covered, cut by the run's end)"
    assert sv.text() == "n/a (hmpc: bus0 did not complete its route (62 % covered, cut by the run's end))"
    # an incomplete reference refuses every comparison, the reference named first
    sv = fuel_savings_pct(short, base, base_name="sumo", other_name="hmpc")
    assert sv.pct is None and sv.reason.startswith("sumo: bus0 did not complete")
    # fleets: one bus short is enough
    fleet = _run(900.0, 3.6)
    fleet["buses"].append({"vehicle_id": "bus1", "route_completed": False, "route_fraction": 0.4, "route_end": "removed"})
    assert incomplete_reason(fleet) == "bus1 did not complete its route (40 % covered, removed)"
    # a summary made before route_completed existed is not trusted
    assert "unknown" in fuel_savings_pct(base, {"fuel_g": 1.0, "distance_km": 1.0}).reason
    assert "unknown" in incomplete_reason({"fuel_g": 1.0, "buses": [{"vehicle_id": "b"}]})
    # table rows carry the reason precomputed
    assert incomplete_reason({"route_completed": False, "route_note": "bus0 stuck"}) == "bus0 stuck"
    assert incomplete_reason({"route_completed": False, "route_fraction": 0.5}) == "did not complete its route (50 % covered)"
    assert fuel_savings_pct(None, base).reason == "reference: no summary"
    # complete but no distance: no number, a reason
    sv = fuel_savings_pct(base, _run(None, 1.8))
    assert sv.pct is None and "fuel_g" in sv.reason


def test_completeness_hook():
    base, other = _run(900.0, 1.8, done=False, frac=0.7), _run(810.0, 1.8, done=False, frac=0.7)
    assert fuel_savings_pct(base, other).pct is None
    assert fuel_savings_pct(base, other, completeness=lambda s: None).pct == pytest.approx(10.0)


def test_decomposition_of_a_synthetic_pair_with_a_known_answer():
    """Base: 1000 g over 2 km, all-on profile 1000 g, idles throughout. Other: 1 km (scaled x2),
    all-on profile 440 g (880 g on the base's distance: 120 g from the speed profile), engine off
    standing 20 g (40 g), gliding 15 g (30 g) and coasting to stops 10 g (20 g), 3 restarts of
    5 g (30 g): fuel 440 - 20 - 25 + 15 = 410 g (820 g), saving 180 g = 18 %."""
    from sumo_eacc.studies.savings import decompose

    def parts(allon, stand, glide, coast, restart):
        fuel = allon - stand - glide - coast + restart
        return {"fuel_g": fuel, "allon_g": allon, "standstill_engine_off_g": stand, "moving_engine_off_g": glide + coast,
                "glide_g": glide, "coast_to_stop_g": coast, "restart_g": restart}

    base = _run(1000.0, 2.0, fuel_parts_g=parts(1000.0, 0.0, 0.0, 0.0, 0.0))
    other = _run(410.0, 1.0, fuel_parts_g=parts(440.0, 20.0, 15.0, 10.0, 15.0))
    d = decompose(base, other)
    assert d["savings_pct"] == pytest.approx(18.0)
    assert d["speed_profile_g"] == pytest.approx(120.0)
    assert d["standstill_engine_off_g"] == pytest.approx(40.0)
    assert d["glide_g"] == pytest.approx(30.0) and d["coast_to_stop_g"] == pytest.approx(20.0)
    assert d["moving_engine_off_g"] == pytest.approx(50.0)
    assert d["restart_g"] == pytest.approx(-30.0)
    assert d["total_g"] == pytest.approx(180.0)
    parts_sum = d["speed_profile_g"] + d["standstill_engine_off_g"] + d["moving_engine_off_g"] + d["restart_g"]
    assert parts_sum == pytest.approx(d["total_g"], abs=1.0)
    assert d["pp"]["total_g"] == pytest.approx(18.0)
    short = _run(280.0, 0.37, done=False, frac=0.62, fuel_parts_g=parts(280.0, 0, 0, 0, 0))
    assert decompose(base, short, other_name="hmpc")["savings_pct"] is None


def test_coverage_is_floored_to_a_tenth_never_rounded_up_to_100():
    from sumo_eacc.cosim.liveness import coverage_pct, warnings

    assert coverage_pct(0.9994) == "99.9 %" and coverage_pct(0.99999) == "99.9 %" and coverage_pct(1.0) == "100 %"
    assert coverage_pct(0.62) == "62 %" and coverage_pct(0.29) == "29 %" and coverage_pct(0.0366) == "3.6 %"
    bus = {"vehicle_id": "bus_245:0.0", "route_completed": False, "route_fraction": 0.9994, "route_end": "running"}
    assert warnings({"buses": [bus]}) == ["WARNING bus_245:0.0 did not complete its route: 99.9 % of its route "
                                          "covered (still driving when the run ended)"]
    assert incomplete_reason({"buses": [bus]}).startswith("bus_245:0.0 did not complete its route (99.9 % covered")
