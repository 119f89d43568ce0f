"""A collision of a controlled bus is a hard failure of a run (issue 20): summary.json says so in
``failure`` and ``sumo-eacc run`` exits 1 with one line on stderr; the result files stay complete."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from sumo_eacc.cosim import record


def _trace(collide: bool):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parent / "cosim"))
    from test_record import _trace as make   # noqa: E402 - the synthetic trace of the record tests

    t = make()
    if not collide:
        t["ev_collision"] = 0
    return t


def test_summary_failure_names_the_first_collision():
    s = record.summarize(_trace(True), {"step_length_s": 0.2, "solver": None}, {"test": "1"})
    assert s["collisions"] == 1
    assert s["failure"] == "1 collision of controlled buses (first: bus at t=4.2 s on e)"
    ok = record.summarize(_trace(False), {"step_length_s": 0.2, "solver": None}, {"test": "1"})
    assert ok["collisions"] == 0 and ok["failure"] is None


@pytest.mark.parametrize("quiet", [True, False])
def test_run_exits_1_with_one_line_after_a_collision(monkeypatch, capsys, tmp_path, quiet):
    from sumo_eacc.commands import run
    from sumo_eacc.studies import runner

    summary = record.summarize(_trace(True), {"step_length_s": 0.2, "solver": None}, {"test": "1"})
    sim = SimpleNamespace(summary=summary, notes=[], files={}, steps=50, wall_s=1.0, loop_steps_per_s=50.0)
    monkeypatch.setattr(runner, "run_one", lambda req, before_start=None: SimpleNamespace(out_dir=tmp_path, sim=sim))
    monkeypatch.setattr(run, "request", lambda args: None)
    args = SimpleNamespace(quiet=quiet, plot=False)
    assert run.main(args) == 1
    err = [ln for ln in capsys.readouterr().err.splitlines() if "error" in ln]
    assert err == [f"sumo-eacc run: error: the run failed: 1 collision of controlled buses (first: bus at "
                   f"t=4.2 s on e); results in {tmp_path}/"]
    summary["failure"] = None
    assert run.main(args) == 0
