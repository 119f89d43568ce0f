"""Independent check: our QSS fuel vs SUMO's own HBEFA4 city-bus model on the same speed trace."""

import os
import subprocess

import numpy as np
import pytest

from sumo_eacc import config
from sumo_eacc.bus.fuel import evaluate_cycle, read_cycle_csv

EMISSION_CLASS = "HBEFA4/UBus_Std_gt15-18t_Euro-VI_A-C"
CYCLES = ["cycles/advisor_manhattan_bus.csv", "cycles/advisor_nuremberg_bus_route36.csv"]


def _cycle_path(rel):
    base = config.data_dir()
    if base is None or not (base / rel).is_file():
        pytest.skip(f"reference data dir missing (need {rel}; set {config.ENV_VAR})")
    return base / rel


def _straight_net(tmp_path):
    import sumo

    (tmp_path / "n.nod.xml").write_text('<nodes><node id="a" x="0" y="0"/><node id="b" x="8000" y="0"/></nodes>')
    (tmp_path / "e.edg.xml").write_text('<edges><edge id="ab" from="a" to="b" numLanes="1" speed="30"/></edges>')
    netconvert = os.path.join(sumo.SUMO_HOME, "bin", "netconvert")
    subprocess.run([netconvert, "-n", str(tmp_path / "n.nod.xml"), "-e", str(tmp_path / "e.edg.xml"),
                    "-o", str(tmp_path / "net.xml"), "--no-warnings"], check=True, capture_output=True, timeout=60)
    (tmp_path / "r.rou.xml").write_text(
        f'<routes><vType id="bus" vClass="bus" length="12" accel="5" decel="10" emergencyDecel="10" '
        f'emissionClass="{EMISSION_CLASS}"/><route id="r" edges="ab"/>'
        '<vehicle id="bus0" type="bus" route="r" depart="0" departSpeed="0" departPos="10"/></routes>')
    return tmp_path / "net.xml", tmp_path / "r.rou.xml"


def sumo_fuel_g(tmp_path, time_s, speed_mps, dt=1.0):
    """Drive the trace in SUMO (speedMode 0, setSpeed each step); sum getFuelConsumption (mg/s)·dt."""
    libsumo = pytest.importorskip("libsumo")
    net, rou = _straight_net(tmp_path)
    tt = np.arange(time_s[0], time_s[-1] + 1e-9, dt)
    vv = np.interp(tt, time_s, speed_mps)
    libsumo.start(["sumo", "-n", str(net), "-r", str(rou), "--step-length", str(dt), "--no-step-log",
                   "--no-warnings"])
    try:
        libsumo.simulationStep()
        libsumo.vehicle.setSpeedMode("bus0", 0)
        fuel_g, err = 0.0, 0.0
        for k in range(1, tt.size):
            libsumo.vehicle.setSpeed("bus0", float(vv[k]))
            libsumo.simulationStep()
            err = max(err, abs(libsumo.vehicle.getSpeed("bus0") - vv[k]))
            fuel_g += libsumo.vehicle.getFuelConsumption("bus0") * dt / 1000.0
        dist_m = libsumo.vehicle.getDistance("bus0")
    finally:
        libsumo.close()
    return fuel_g, dist_m, err


@pytest.mark.sumo
@pytest.mark.parametrize("rel", CYCLES)
def test_qss_fuel_within_30_percent_of_sumo_hbefa4(rel, tmp_path, model):
    cycle = read_cycle_csv(_cycle_path(rel))
    ours = evaluate_cycle(model, cycle)
    theirs_g, dist_m, err = sumo_fuel_g(tmp_path, cycle.time_s, cycle.speed_mps)
    assert err < 1e-6  # SUMO followed the trace exactly
    assert dist_m / 1e3 == pytest.approx(ours.distance_km, rel=1e-3)
    dens = model.engine.fuel_density_g_per_L
    print(f"\n{rel}: ours {ours.fuel_g:.0f} g = {ours.fuel_l_per_100km:.1f} L/100 km; "
          f"SUMO {EMISSION_CLASS} {theirs_g:.0f} g = {theirs_g / dens / ours.distance_km * 100:.1f} L/100 km "
          f"(ratio {ours.fuel_g / theirs_g:.3f}, {ours.infeasible_steps} infeasible steps)")
    assert ours.fuel_g == pytest.approx(theirs_g, rel=0.30)
