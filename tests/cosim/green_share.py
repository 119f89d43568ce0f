"""How much of an actuated green the SPaT reader lets a bus rely on (issue 22 item 2).

``python tests/cosim/green_share.py [--until S]`` builds the actuated-light scenario of
test_actuated_light.py, runs it in plain libsumo (SUMO drives every vehicle, so the traffic is the
same whichever checkout is measured) and, at every step, asks the checkout's own reader
(``cosim.spat_reader.SpatReader``, the one the driver uses) about the light ahead of each bus
that is within 300 m of a green stop line (``stop_lookahead_m``). The bus *needs* ``t = d / v_max``
to reach the line (v_max = the lane's limit, the fastest it may go: ``must_stop_for``'s rule) plus
the planner's 1 s margin. Over that green bus-time it prints:

* ``guaranteed_share`` -- the reader's guaranteed green (the window on now) lasts >= t + 1 s;
* ``bound_share`` -- the green bound the planner may use (the guaranteed window, or for an actuated
  light the latest end of the green, ``LightAhead.green_latest_end_s``) lasts >= t + 1 s;
* ``no_stop_share`` -- ``spat.must_stop_for(light, v, 2 m/s², v_max, margin_s=1)`` is False: the
  HMPC plans no stop at that green.

Run it against another checkout with ``PYTHONPATH=/path/to/checkout`` (``cd`` there). Output: one
JSON line.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
LOOKAHEAD_M = 300.0     # MPCSettings.stop_lookahead_m: the planner looks at lights this close
MARGIN_S = 1.0          # the controller's must_stop_for margin
DECEL_MPS2 = 2.0        # spat.COMFORT_DECEL_MPS2


def build(d: Path) -> Path:
    import sumo

    sys.path.insert(0, str(HERE))
    import test_actuated_light as act

    for name, text in (("t.nod.xml", act.NOD), ("t.edg.xml", act.EDG), ("t.rou.xml", act.ROU)):
        (d / name).write_text(text)
    subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "netconvert"), "-n", "t.nod.xml", "-e", "t.edg.xml",
                    "-o", "t.net.xml", "--tls.default-type", "actuated", "--no-turnarounds"],
                   cwd=d, check=True, capture_output=True)
    (d / "t.sumocfg").write_text('<configuration><input><net-file value="t.net.xml"/>'
                                 '<route-files value="t.rou.xml"/></input></configuration>')
    return d / "t.sumocfg"


def measure(cfg: Path, until_s: float = 470.0) -> dict:
    import libsumo as ls

    import sumo_eacc
    from sumo_eacc import spat
    from sumo_eacc.cosim.spat_reader import SpatReader

    ls.start(["sumo", "-c", str(cfg), "--step-length", "0.2", "--seed", "42", "--no-step-log", "true",
              "--no-warnings", "true"])
    reader = SpatReader(ls)
    green = guaranteed = bound = no_stop = 0
    t = 0.0
    try:
        while ls.simulation.getMinExpectedNumber() > 0 and t < until_s - 1e-9:
            ls.simulationStep()
            t = float(ls.simulation.getTime())
            for vid in ls.vehicle.getIDList():
                if ls.vehicle.getVehicleClass(vid) != "bus":
                    continue
                lights = reader.lights_ahead(vid, t, LOOKAHEAD_M)
                if not lights or lights[0].current_state != "G" or lights[0].distance_m <= 0:
                    continue
                light = lights[0]
                v = float(ls.vehicle.getSpeed(vid))
                v_max = float(ls.lane.getMaxSpeed(ls.vehicle.getLaneID(vid)))
                need = light.distance_m / v_max + MARGIN_S
                end = max((g.end_s for g in light.green_windows() if g.start_s <= 0.0 < g.end_s), default=0.0)
                latest = getattr(light, "green_latest_end_s", float("nan"))   # absent before cc52c63
                use = max(end, latest) if not light.exact and latest == latest else end
                green += 1
                guaranteed += end >= need
                bound += use >= need
                no_stop += not spat.must_stop_for(light, v, DECEL_MPS2, v_max_mps=v_max, margin_s=MARGIN_S)
    finally:
        ls.close()
    share = (lambda n: round(n / green, 4) if green else None)
    return {"code": str(Path(sumo_eacc.__file__).resolve().parents[1]), "green_bus_steps": green,
            "guaranteed_share": share(guaranteed), "bound_share": share(bound), "no_stop_share": share(no_stop)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--until", type=float, default=470.0)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as d:
        print(json.dumps(measure(build(Path(d)), a.until)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
