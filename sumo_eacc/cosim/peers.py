"""Peers: buses driven by SUMO itself, logged exactly like a controlled bus.

* ``sumo``  — SUMO's default driver (the bus's vType car-following model), no setSpeed.
* ``glosa`` — the same, plus SUMO's GLOSA device on the bus (``--device.glosa.explicit``,
  option names checked with ``sumo --help`` in SUMO 1.28; device defaults: range 100 m).

A peer implements the controller protocol with ``passive = True``: the driver never calls
setSpeed for it, only observes; ``step(obs)`` returns a Command that *describes* what SUMO did
(speed, acceleration; engine always on), so the trace has the same columns for every bus.
``sumo_args(bus_ids)`` gives the extra SUMO command-line options the peer needs.
"""

from __future__ import annotations

from ..errors import InputError
from ..mpc.observation import Command, Observation

PEERS = ("sumo", "glosa")


class SumoPeer:
    """SUMO's own driver for the bus (its vType's car-following model)."""

    name = "sumo"
    passive = True
    horizon = 0

    def __init__(self, dt_s: float = 0.2):
        self.dt_s = dt_s

    def reset(self) -> None:
        pass

    def sumo_args(self, bus_ids) -> list[str]:
        return []

    def step(self, obs: Observation) -> Command:
        return Command(
            speed_mps=obs.speed_mps, accel_mps2=obs.accel_mps2, traction_N=float("nan"),
            brake_N=float("nan"), engine_on=True, gear=-1, mode=self.name,
            solve_ms=float("nan"), status="n/a", fallback_level=0,
        )


class GlosaPeer(SumoPeer):
    """SUMO's default driver plus SUMO's GLOSA device (green light optimal speed advisory)."""

    name = "glosa"

    def __init__(self, dt_s: float = 0.2, range_m: float | None = None):
        super().__init__(dt_s)
        self.range_m = range_m

    def sumo_args(self, bus_ids) -> list[str]:
        ids = [b for b in bus_ids if b]
        if not ids:
            raise InputError("glosa: no bus ids to equip with the GLOSA device")
        args = ["--device.glosa.explicit", ",".join(ids)]
        if self.range_m is not None:
            args += ["--device.glosa.range", str(self.range_m)]
        return args


def make_peer(name: str, dt_s: float = 0.2):
    if name == "sumo":
        return SumoPeer(dt_s)
    if name == "glosa":
        return GlosaPeer(dt_s)
    raise InputError(f"unknown peer {name!r}; choose from {', '.join(PEERS)}")


def fleet_ids_for_glosa(scenario) -> list[str]:
    """Static ids of every bus GLOSA must equip (flows are expanded when they give ``number``)."""
    ids: list[str] = list(scenario.bus_ids)
    if scenario.buses_all:
        for vid, d in scenario.vehicles.items():
            if d["vclass"] != "bus" or (scenario.bus_line and d["line"] != scenario.bus_line):
                continue
            if d["kind"] == "flow":
                if not d.get("number"):
                    raise InputError(f"glosa with --buses all: flow '{vid}' has no 'number'; list its buses explicitly")
                ids += [f"{vid}.{i}" for i in range(int(d["number"]))]
            elif vid not in ids:
                ids.append(vid)
    return ids
