import json
import subprocess
import sys

import pytest

from sumo_eacc import config
from sumo_eacc.cli import main


def run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_engine_json(capsys):
    rc, out, err = run(capsys, "engine", "--json")
    assert rc == 0, err
    s = json.loads(out)
    for key in ("max_torque_Nm", "max_power_kW", "min_bsfc_g_per_kWh", "max_efficiency", "reference_map", "gears"):
        assert key in s
    assert s["max_power_kW"] == pytest.approx(210, rel=0.02)
    assert s["min_bsfc_g_per_kWh"] == pytest.approx(204, rel=0.03)
    assert [g["gear"] for g in s["gears"]] == [1, 2, 3, 4]
    for g in s["gears"]:
        assert set(g["coefficients"]) == {"x00", "x10", "x01", "x20", "x02", "x11"}
        for key in ("ratio", "rmse_kW", "r2", "p_max_kW", "ft_max_N"):
            assert isinstance(g[key], float)
        assert g["r2"] >= 0.95


def test_engine_table(capsys):
    rc, out, _ = run(capsys, "engine")
    assert rc == 0
    assert "max power" in out and "R²" in out and out.count("\n") > 12


def test_engine_plot(capsys, tmp_path):
    png = tmp_path / "sub" / "map.png"
    rc, out, err = run(capsys, "engine", "--plot", str(png))
    assert rc == 0, err
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    assert not [p for p in png.parent.iterdir() if p.name.startswith(".engine-")]  # no temp left


def test_engine_plot_bad_suffix(capsys, tmp_path):
    rc, _, err = run(capsys, "engine", "--plot", str(tmp_path / "map.pdf"))
    assert rc == 2 and err.count("\n") == 1


def test_fuel_example_cycle_without_data_dir(capsys, monkeypatch):
    monkeypatch.setattr(config, "data_dir", lambda required=False: None)
    rc, out, err = run(capsys, "fuel", "--json")
    assert rc == 0, err
    r = json.loads(out)
    assert r["reference_map"] == "built-in parametric"
    assert r["infeasible_steps"] == 0 and r["distance_km"] > 1.0
    assert 20 < r["fuel_l_per_100km"] < 80


def test_fuel_text_output(capsys):
    rc, out, _ = run(capsys, "fuel")
    assert rc == 0 and "L/100 km" in out and "idle fuel" in out


def test_fuel_cycle_with_grade_and_mass(capsys, tmp_path):
    f = tmp_path / "c.csv"
    f.write_text("# test\ntime_s,speed_mps,grade_percent\n" + "".join(f"{t},{min(t, 8)},{3 if t > 4 else 0}\n" for t in range(30)))
    rc, out, _ = run(capsys, "fuel", str(f), "--grade-column", "grade_percent", "--json")
    flat = json.loads(out)
    rc2, out2, _ = run(capsys, "fuel", str(f), "--grade-column", "grade_percent", "--mass-kg", "17000", "--json")
    heavy = json.loads(out2)
    assert rc == rc2 == 0
    for key in ("distance_km", "duration_s", "fuel_g", "fuel_l_per_100km", "idle_fuel_g", "infeasible_steps", "reference_map"):
        assert key in flat
    assert heavy["fuel_g"] > flat["fuel_g"] and heavy["mass_kg"] == 17000


@pytest.mark.parametrize("content, extra", [
    (None, []),  # missing file
    ("time,speed\n0,0\n1,1\n", []),
    ("time_s,speed_mps\n0,0\n1,nan\n", []),
    ("time_s,speed_mps\n0,0\n1,-1\n", []),
    ("time_s,speed_mps\n0,0\n0,1\n", []),
    ("time_s,speed_mps\n0,0\n1,15\n", []),  # 15 m/s² in one second
    ("time_s,speed_mps\n0,0\n1,1\n", ["--mass-kg", "50"]),
    ("time_s,speed_mps\n0,0\n1,1\n", ["--grade-column", "slope"]),
    (b"\xff\xfe\x00bin", []),
])
def test_fuel_bad_input_is_one_line_exit_2(capsys, tmp_path, content, extra):
    f = tmp_path / "bad.csv"
    if isinstance(content, bytes):
        f.write_bytes(content)
    elif content is not None:
        f.write_text(content)
    rc, out, err = run(capsys, "fuel", str(f), *extra)
    assert rc == 2
    assert err.startswith("sumo-eacc fuel: error: ") and err.count("\n") == 1, err


def test_no_traceback_in_subprocess(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("time_s,speed_mps\n0,0\n1,abc\n")
    p = subprocess.run([sys.executable, "-m", "sumo_eacc", "fuel", str(f)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2
    assert "Traceback" not in p.stderr and p.stderr.count("\n") == 1
    assert "not a number" in p.stderr
