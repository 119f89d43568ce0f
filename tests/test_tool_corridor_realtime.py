"""tools/corridor_realtime.py: a short corridor run measured in its own process."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _tool():
    spec = importlib.util.spec_from_file_location("corridor_realtime", ROOT / "tools" / "corridor_realtime.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_reports_the_real_time_factor_with_provenance(tmp_path):
    tool = _tool()
    assert tool.main(["--runs", "1", "--until", "8", "--horizon", "8", "--out", str(tmp_path)]) == 0
    d = json.loads((tmp_path / "corridor_realtime.json").read_text())
    (r,) = d["runs"]
    assert r["simulated_s"] > 0 and r["wall_s"] > 0
    assert abs(r["real_time_factor"] - r["simulated_s"] / r["wall_s"]) < 1e-9
    assert d["median_real_time_factor"] == r["real_time_factor"]
    assert r["collisions"] == 0 and r["red_light_violations"] == 0 and r["fallbacks"] == 0
    assert r["solve_ms_median"] > 0 and r["steps"] > 0
    assert d["versions"]["sumo"] and d["config"]["horizon"] == 8 and r["config"]["controller"]["solver"]
    # a second call measures again (never reuses the finished run's timing)
    first = r["wall_s"]
    assert tool.main(["--runs", "1", "--until", "8", "--horizon", "8", "--out", str(tmp_path)]) == 0
    again = json.loads((tmp_path / "corridor_realtime.json").read_text())["runs"][0]["wall_s"]
    assert again != first
