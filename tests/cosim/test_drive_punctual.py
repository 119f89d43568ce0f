"""``--drive punctual`` (issue 15 item 5): in SUMO, every controlled bus's trip time is within
+15 % of SUMO's own driver (the ``sumo`` peer) driving the same bus on the same scenario and
seed, with every stop served, no stall, no collision, no red-light violation, and no step asking
more traction than the engine has (kickdown caps a step at the lower gear's full load)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.sumo


def _run(tmp_path, scenario, *args, name):
    out = tmp_path / name
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", scenario, *args, "--quiet", "--out", str(out)],
                       capture_output=True, text=True, timeout=1200)
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("scenario, buses, stops", [("city_grid", ["--buses", "all"], 5),
                                                    ("paper_corridor_spat", [], 3)])
def test_punctual_trip_time_within_15_percent_of_sumos_driver(tmp_path, scenario, buses, stops):
    hmpc = _run(tmp_path, scenario, "--controller", "hmpc", "--drive", "punctual", *buses, name="hmpc")
    peer = _run(tmp_path, scenario, "--controller", "sumo", *buses, name="sumo")
    assert hmpc["config"]["drive"] == "punctual" and peer["config"]["drive"] is None
    assert hmpc["config"]["settings"]["gear_prediction"] == "kickdown"
    assert hmpc["config"]["settings"]["green_wave_margin_s"] == 0.5
    peer_trip = {b["vehicle_id"]: b["trip_time_s"] for b in peer["buses"]}
    assert len(hmpc["buses"]) == len(peer_trip) >= 1
    for b in hmpc["buses"]:
        assert b["route_completed"] is True and b["stalled_s"] == 0.0
        assert b["bus_stops_served"] == stops and b["bus_stops_missed"] == 0
        assert b["trip_time_s"] <= 1.15 * peer_trip[b["vehicle_id"]], (b["vehicle_id"], b["trip_time_s"],
                                                                       peer_trip[b["vehicle_id"]])
    assert hmpc["collisions"] == 0 and hmpc["red_light_violations"] == 0
    assert hmpc["beyond_engine_steps"] == 0
    assert hmpc["fallbacks"]["by_level"]["3"] == 0
    assert hmpc["fuel_g"] < peer["fuel_g"]   # still an eco-driver: less fuel than SUMO's driver
