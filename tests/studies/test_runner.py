"""The one runner's request (``studies.runner.RunRequest``) and the one registry (``studies.registry``):
validation before anything starts, the same request from text (the command line) and values (a
sweep's grid), a sweep run's request (no SUMO)."""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_eacc.bus.params import BusParams
from sumo_eacc.cosim import peers
from sumo_eacc.errors import InputError
from sumo_eacc.mpc import settings, solvers
from sumo_eacc.studies import registry
from sumo_eacc.studies.runner import RunRequest
from sumo_eacc.studies.sweep import canonical, request_for


def test_registry_takes_the_names_from_where_they_are_defined():
    assert registry.CONTROLLERS is peers.CONTROLLERS and registry.PEERS is peers.PEERS
    assert registry.PREDICTIONS is settings.PREDICTIONS
    names = registry.solver_names()
    assert names[0] == "default"
    assert set(solvers.MIQP_SOLVERS + solvers.MIQCQP_SOLVERS + solvers.CONVEX_SOLVERS) <= set(names)
    assert registry.MASS_RANGE_KG == BusParams._LIMITS["mass_kg"]
    assert registry.check_solver("scip") == "SCIP" and registry.check_solver("default") is None
    with pytest.raises(InputError, match="unknown solver 'nope'"):
        registry.check_solver("nope")


def test_text_and_values_give_the_same_request():
    text = RunRequest("paper_corridor", controller="HMPC", horizon="15", until_s="60", seed="3", mass_kg="15000",
                      start_stop="on", restart_fuel_g="2")
    vals = RunRequest("paper_corridor", controller="hmpc", horizon=15, until_s=60.0, seed=3, mass_kg=15000.0,
                      start_stop="on", restart_fuel_g=2.0)
    assert text == vals
    assert text.bus_params.mass_kg == 15000 and text.accounting.start_stop == "on"
    assert text.accounting.restart_fuel_g == 2.0 and not text.buses_all


@pytest.mark.parametrize("kw, needle", [
    ({"mass_kg": 50_000}, f"--mass-kg must be <= {BusParams._LIMITS['mass_kg'][1]:g}, got 50000"),  # run: 60000
    ({"mass_kg": 1_500}, f"--mass-kg must be >= {BusParams._LIMITS['mass_kg'][0]:g}, got 1500"),
    ({"horizon": 100}, "absurd"),
    ({"horizon": 8.5}, "integer"),
    ({"horizon": 0}, "--horizon must be >= 2, got 0"),   # one message below the range, 0 or 1
    ({"horizon": 1}, "--horizon must be >= 2, got 1"),
    ({"controller": "sumo", "horizon": 8}, "no meaning for the 'sumo' peer"),
    ({"controller": "baseline", "spat": "current"}, "--spat applies to the hmpc controller only"),
    ({"spat": "some"}, "--spat must be 'full' or 'current'"),
    ({"buses": "line:"}, "needs at least one line id"),
    ({"until_s": 50, "begin_s": 60}, "--begin 60 must be before --until 50"),
    ({"sumo_outputs": "fcd,bogus"}, "bogus"),
    ({"start_stop": "maybe"}, "--start-stop must be one of"),
    ({"network": "maybe"}, "--network must be 'on' or 'off'"),
])
def test_bad_requests_are_one_line_input_errors(kw, needle):
    with pytest.raises(InputError) as exc:
        RunRequest("paper_corridor", **kw)
    assert needle in str(exc.value) and "\n" not in str(exc.value)


def test_network_totals_are_on_by_default():
    assert RunRequest("paper_corridor").network is True
    assert RunRequest("paper_corridor", network="off").network is False


def _meta(buses, **cfg):
    return {"run_id": "abc", "scenario_path": "city_grid", "study": "s",
            "config": canonical({"scenario": "city_grid", "controller": "sumo", "buses": buses, **cfg})}


def test_a_sweep_run_request_selects_buses_like_run(tmp_path):
    """``buses = "line:L1"`` is run's --buses line:L1 (the old sweep took it for a vehicle id)."""
    final = tmp_path / "runs" / "abc"
    r = request_for(_meta("line:L1,L2"), tmp_path / "tmp", final)
    assert r.bus is None and r.buses_all and r.bus_lines == ("L1", "L2")
    r = request_for(_meta("all"), tmp_path / "tmp", final)
    assert r.bus is None and r.buses_all and r.bus_lines == ()
    r = request_for(_meta("bus0", dwell_s=15.0), tmp_path / "tmp", final)
    assert r.bus == "bus0" and not r.buses_all
    assert r.variant["dwell_s"] == 15.0 and r.variant_dir == tmp_path / "variants" / "abc"
    assert r.out_dir == Path(tmp_path / "tmp") and r.run_config["sweep"]["run_id"] == "abc"


@pytest.mark.parametrize("kw, says", [({}, None), ({"realtime": True}, "after 170 ms"),
                                      ({"solver_time_limit_ms": "50"}, "after 50 ms"),
                                      ({"realtime": True, "solver_time_limit_ms": "50"}, "after 50 ms")])
def test_realtime_mode_is_announced_in_the_runs_notes(kw, says):
    from sumo_eacc.studies.runner import prepare

    prep = prepare(RunRequest("paper_corridor", controller="baseline", **kw))
    notes = [n for n in prep.scenario.notes if n.startswith("real-time mode")]
    if says is None:
        assert notes == [] and prep.settings.solver_mode == "deterministic"
    else:
        assert len(notes) == 1 and says in notes[0] and "depend on this machine's speed" in notes[0]
