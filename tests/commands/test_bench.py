"""`sumo-eacc bench` replay (SUMO-free): every solver sees the same instances; the fast path's
rows carry the exactness against the reference."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "mpc"))
from instances import observation  # noqa: E402

from sumo_eacc.studies.bench import replay  # noqa: E402
from sumo_eacc.mpc import solvers  # noqa: E402
from sumo_eacc.mpc.controller import AUTO  # noqa: E402

FIELDS = {"formulation", "horizon", "solver", "default_solver", "median_ms", "p95_ms", "p99_ms", "max_ms",
          "steps", "optimal_fraction"}


@pytest.mark.skipif("SCIP" not in solvers.installed("miqcqp"), reason="SCIP reference not installed")
def test_replay_is_exact_against_the_reference():
    obs = [observation(kind, seed=s) for s, kind in enumerate(("follow", "red", "bus-stop", "free"))]
    rows, gaps = replay(obs, "hmpc", 8, ["DAQP_BNB", "SCIP"], "SCIP", AUTO)
    by = {r["solver"]: r for r in rows}
    assert set(by) == {"DAQP_BNB", "SCIP"}
    for r in rows:
        assert FIELDS <= set(r) and r["steps"] == 4 and r["median_ms"] > 0
    fast = by["DAQP_BNB"]
    assert fast["default_solver"] and not by["SCIP"]["default_solver"]
    assert fast["time_limit_ms"] is not None and fast["time_limit_ms"] < 200
    assert fast["exact_instances"] + fast["limited_steps"] + fast["steps_without_reference"] >= 4
    assert len(gaps) == fast["exact_instances"] >= 3
    assert max(gaps) <= 1e-6  # never worse than SCIP's engine sequence, scored exactly
    assert min(gaps) >= -1e-4  # and not far better either (SCIP itself stops within 1e-6)


def test_rel_gap_is_signed_with_a_floor():
    from sumo_eacc.studies.bench import rel_gap

    assert rel_gap(101.0, 100.0) == pytest.approx(0.01)
    assert rel_gap(99.0, 100.0) == pytest.approx(-0.01)
    assert rel_gap(2e-8, 4e-8) == pytest.approx(-2e-8)  # near-zero objectives compare absolutely


def test_baseline_replay_fast_path_equals_clarabel():
    """The baseline's default (engine-on QP through DAQP_BNB) against CLARABEL on the paper's QCQP."""
    obs = [observation(kind, seed=s) for s, kind in enumerate(("follow", "red", "green-wave", "free"))]
    rows, gaps = replay(obs, "baseline", 8, ["DAQP_BNB", "CLARABEL"], "CLARABEL", AUTO)
    by = {r["solver"]: r for r in rows}
    assert by["DAQP_BNB"]["default_solver"] and by["DAQP_BNB"]["optimal_fraction"] == 1.0
    assert len(gaps) == by["DAQP_BNB"]["exact_instances"] == 4
    assert max(abs(g) for g in gaps) <= 1e-6


@pytest.mark.parametrize("kind", ["follow", "red", "bus-stop"])
def test_exact_value_scores_an_engine_sequence_independently(kind):
    """CLARABEL on the fixed-bits QCQP gives the fast path's optimum for the fast path's bits."""
    from sumo_eacc.studies.bench import ExactValue, rel_gap
    from sumo_eacc.mpc.controller import MPCController
    from sumo_eacc.mpc.settings import MPCSettings

    c = MPCController(MPCSettings(formulation="hmpc", horizon=8))
    inst, *_ = c.build_instance(observation(kind, seed=0))
    plan, res = c.solve_instance(inst.copy(), None)
    score = ExactValue(c, "SCIP")
    assert [name for name, *_ in score.scorers] == ["CLARABEL", "SCIP"]
    value = score(plan.engine_on, inst)
    assert value is not None and abs(rel_gap(res.objective, value)) <= 1e-6
    assert score.counts["CLARABEL"] + score.counts["SCIP"] == 1
    worse = score(1.0 - plan.engine_on, inst)  # another sequence can only cost more
    assert worse is None or worse >= value - 1e-6 * abs(value)


def test_recording_round_trips_as_json_in_a_private_cache(tmp_path, monkeypatch):
    """The recorded observations are JSON in the user's cache (not a pickle in a world-writable
    /tmp): exact round trip; only observation types are rebuilt."""
    import json

    import numpy as np

    from sumo_eacc.studies.bench import cache_dir, decode, encode

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    d = cache_dir()
    assert d == tmp_path / "cache" / "sumo-eacc" and (d.stat().st_mode & 0o077) == 0
    obs = [observation(kind, seed=s) for s, kind in enumerate(("follow", "red", "bus-stop", "free"))]
    back = decode(json.loads(json.dumps(encode(obs))))
    assert len(back) == 4 and any(o.lights for o in back) and any(o.leader is not None for o in back)
    for a, b in zip(obs, back):
        assert type(a) is type(b)
        for name, va in vars(a).items():
            vb = getattr(b, name)
            if isinstance(va, np.ndarray):
                assert vb.dtype == va.dtype and np.array_equal(va, vb, equal_nan=True)
            else:
                assert repr(va) == repr(vb), name
    with pytest.raises(ValueError, match="not an observation type"):
        decode({"__type__": ["os", "system"], "command": "true"})


@pytest.mark.parametrize("argv, needle", [
    (["--solvers", "NOPE"], "--solvers: unknown solver 'NOPE'"),
    (["--solvers", "DAQP_BNB,NOPE"], "--solvers: unknown solver 'NOPE'"),
    (["--solvers", "default"], "--solvers: name a solver"),
    (["--reference", "FOO"], "--reference: unknown solver 'FOO'"),
])
def test_unknown_solver_is_one_line_exit_2(argv, needle, capsys, monkeypatch):
    from sumo_eacc.cli import main
    from sumo_eacc.studies import bench

    monkeypatch.setattr(bench, "run_bench", lambda *a, **k: pytest.fail("benchmarked despite a bad solver"))
    assert main(["bench", *argv]) == 2
    err = capsys.readouterr().err
    assert needle in err and err.count("\n") == 1


def test_solver_names_are_canonical():
    from sumo_eacc.commands.bench import _solvers

    assert _solvers("--solvers", "daqp_bnb, scip,DAQP_BNB") == "DAQP_BNB,SCIP" and _solvers("--solvers", None) is None
