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


def _parts(moving: float, red: float) -> dict:
    return {"moving": moving, "bus_stop": 50.0, "red_light": red, "junction": 0.0, "queue": 0.0,
            "stalled": 0.0, "start_up": 0.0}


def test_splits_the_difference_into_moving_and_red(tmp_path, capsys):
    """With the trip-time parts (cosim.trip_time) in the summaries: the mean difference in moving
    and in standing at red, and on how many shifts the bus stood at a red the reference passed."""
    tool = _tool()
    for name, ctrl, shift, moving, red, by_light in [
            ("a", "sumo", 0.0, 170.0, 40.0, {"C2": 40.0}), ("b", "hmpc", 0.0, 200.0, 66.0, {"C1": 26.0, "C2": 40.0}),
            ("c", "sumo", 7.0, 170.0, 20.0, {"C2": 20.0}), ("d", "hmpc", 7.0, 190.0, 0.0, {})]:
        d = tmp_path / "runs" / name
        d.mkdir(parents=True)
        (d / "run.json").write_text(json.dumps({"config": {"scenario": "grid", "controller": ctrl, "seed": 42,
                                                           "offset_shift_s": shift}}))
        (d / "summary.json").write_text(json.dumps({"buses": [
            {"vehicle_id": "b0", "trip_time_s": moving + red + 50.0, "route_completed": True, "stops_at_red": 1,
             "stalled_s": 0.0, "trip_time_budget_s": _parts(moving, red), "red_light_s_by_light": by_light}]}))
    out = tmp_path / "stats.json"
    assert tool.main([str(tmp_path), "--json", str(out)]) == 0
    row = json.loads(out.read_text())["rows"][0]
    assert row["moving_delta_s_mean"] == 25.0 and row["red_delta_s_mean"] == 3.0
    assert row["shifts_red_where_reference_passed"] == 1
    text = capsys.readouterr().out
    assert "stood at a red the reference passed on 1/2 shifts" in text
    assert "0: +21.5 % (316.0/260.0 s, red 1/1; moving +30.0 s, at red +26.0 s, stood at red where the reference did not: C1)" in text
