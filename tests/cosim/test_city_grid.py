"""city_grid end to end: buses yield at permissive left turns, every stop of the line is served.

With speedMode 0 throughout, the MPC (which does not model crossing foes) drove the bus into
oncoming cars at C1 (collisions at t = 184 s and 255 s). The driver hands junctions where the
bus has no priority to SUMO's junction model and counts the interventions.
"""

import json
import subprocess
import sys


def test_city_grid_left_turn_without_collision(tmp_path):
    out = tmp_path / "grid"
    subprocess.run([sys.executable, "-m", "sumo_eacc", "run", "city_grid", "--controller", "baseline",
                    "--buses", "all", "--until", "270", "--quiet", "--out", str(out)],
                   check=True, capture_output=True, text=True, timeout=600)
    s = json.loads((out / "summary.json").read_text())
    assert s["collisions"] == 0
    assert s["red_light_violations"] == 0
    assert s["bus_stops_missed"] == 0
    assert s["config"]["speed_mode"] == 0


def test_sumo_driver_serves_every_stop_of_the_line(tmp_path):
    """A bus queued behind another at an occupied stop is served with only its front inside."""
    out = tmp_path / "grid-sumo"
    subprocess.run([sys.executable, "-m", "sumo_eacc", "run", "city_grid", "--controller", "sumo",
                    "--buses", "all", "--quiet", "--out", str(out)],
                   check=True, capture_output=True, text=True, timeout=600)
    s = json.loads((out / "summary.json").read_text())
    assert s["bus_stops_missed"] == 0
    assert s["bus_stops_served"] == 15       # 3 buses x 5 stops
    assert s["collisions"] == 0
