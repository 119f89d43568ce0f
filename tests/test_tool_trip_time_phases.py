"""tools/trip_time_phases.py: pairs each run with the reference run of the same scenario, seed and
light shift, bus by bus, and never puts an incomplete run into a ratio."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("trip_time_phases", ROOT / "tools" / "trip_time_phases.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


def _run(study: Path, name: str, ctrl: str, shift: float, buses: list[tuple]):
    d = study / "runs" / name
    d.mkdir(parents=True)
    (d / "run.json").write_text(json.dumps({"config": {"scenario": "grid", "controller": ctrl, "seed": 42,
                                                       "offset_shift_s": shift}}))
    (d / "summary.json").write_text(json.dumps({"buses": [
        {"vehicle_id": v, "trip_time_s": t, "route_completed": done, "stops_at_red": 1, "stalled_s": 0.0}
        for v, t, done in buses]}))


def test_pairs_by_shift_and_bus(tmp_path, capsys):
    tool = _tool()
    _run(tmp_path, "a", "sumo", 0.0, [("b0", 100.0, True), ("b1", 200.0, True)])
    _run(tmp_path, "b", "hmpc", 0.0, [("b0", 110.0, True), ("b1", 200.0, True)])
    _run(tmp_path, "c", "sumo", 7.0, [("b0", 100.0, True), ("b1", 100.0, True)])
    _run(tmp_path, "d", "hmpc", 7.0, [("b0", 130.0, True), ("b1", 101.0, True)])
    out = tmp_path / "stats.json"
    assert tool.main([str(tmp_path), "--json", str(out)]) == 0
    rows = {r["bus"]: r for r in json.loads(out.read_text())["rows"]}
    assert rows["b0"]["mean_pct"] == 20.0 and rows["b0"]["max_pct"] == 30.0 and rows["b0"]["within"] == 1
    assert rows["b1"]["mean_pct"] == 0.5 and rows["b1"]["within"] == 2 and rows["b1"]["n"] == 2
    assert "grid b0: mean +20.0 %" in capsys.readouterr().out


def test_incomplete_runs_are_listed_not_counted(tmp_path, capsys):
    tool = _tool()
    _run(tmp_path, "a", "sumo", 0.0, [("b0", 100.0, True)])
    _run(tmp_path, "b", "hmpc", 0.0, [("b0", 300.0, False)])
    _run(tmp_path, "c", "sumo", 7.0, [("b0", 100.0, True)])
    _run(tmp_path, "d", "hmpc", 7.0, [("b0", 105.0, True)])
    assert tool.main([str(tmp_path)]) == 1
    text = capsys.readouterr().out
    assert "0: incomplete" in text and "mean +5.0 %" in text


def test_bad_input_is_one_line(tmp_path, capsys):
    tool = _tool()
    assert tool.main([str(tmp_path / "none")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not a study folder" in err
    (tmp_path / "runs").mkdir()
    assert tool.main([str(tmp_path)]) == 2
