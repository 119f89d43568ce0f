"""`--mass-kg` reaches the fuel accounting (and the MPC's model) of a run."""

import json
import subprocess
import sys


def _run(tmp_path, name, *extra):
    out = tmp_path / name
    cmd = [sys.executable, "-m", "sumo_eacc", "run", "paper_corridor", "--controller", "sumo", "--until", "200",
           "--quiet", "--out", str(out), *extra]
    subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=300)
    return json.loads((out / "summary.json").read_text())


def test_heavier_bus_burns_more_on_the_same_trip(tmp_path):
    light = _run(tmp_path, "light")
    heavy = _run(tmp_path, "heavy", "--mass-kg", "20000")
    assert heavy["config"]["mass_kg"] == 20000
    assert heavy["distance_km"] == light["distance_km"]      # SUMO drives the same trace
    assert heavy["fuel_g"] > 1.05 * light["fuel_g"]


def test_absurd_mass_is_one_line_error(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sumo_eacc", "run", "paper_corridor", "--mass-kg", "5e6"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
