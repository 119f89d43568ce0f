"""Peers: buses driven by SUMO itself, logged exactly like a controlled bus — and the one
registry of every controller name (``CONTROLLERS``) that ``run``, ``compare``, ``sweep`` and
``report`` accept.

==========  ==================================================================================
name        what drives the bus
==========  ==================================================================================
``hmpc``    HMPC-EACC (``mpc``): pulse-and-glide, green wave from the full signal programs
``baseline`` the baseline MPC (``mpc``): engine always on, only the current light phase
``sumo``    SUMO's default driver: the bus vType's car-following model (Krauss in networks/)
``glosa``   ``sumo`` plus SUMO's GLOSA device (green light optimal speed advisory), ``GLOSA``
``acc``     SUMO's ACC car-following model (``carFollowModel="ACC"``, Milanés & Shladover)
``idm``     SUMO's Intelligent Driver Model (``carFollowModel="IDM"``, Treiber)
==========  ==================================================================================

GLOSA device settings (``GLOSA``; SUMO's options ``--device.glosa.*``, defaults in SUMO 1.28:
range 100 m, min-speed 5 m/s, max-speedfactor 1.1, add-switchtime 0): the bus gets the same
information and limits as HMPC-EACC — range 300 m (the MPC plans stops within
``MPCSettings.stop_lookahead_m`` = 300 m; a typical V2I range; the bus's leader sensor sees 100
m), min-speed 4 m/s (the MPC's ``green_wave_min_speed_mps``) and max-speedfactor 1.0 (never
above the speed limit, as the MPC). With SUMO's default 100 m the device never acted on the
shipped corridor (trace identical to ``sumo``) and barely on city_grid (+0.04 % fuel); with these
settings the corridor bus uses 0.8 % less fuel and the city_grid fleet 5.3 % less (README).
``--sumo-args "--device.glosa.range 500"`` changes any of them.

The same bus for every driver: every peer drives a copy of the bus's own vType (every attribute
and ``<param>`` kept), loaded as an additional file (``sumo_additional``); the bus is switched to
it when it departs (``on_depart``: ``vehicle.setType``). The copy adds SUMO's speed-dependent
acceleration limit (``speedTable`` + ``maxAccelProfile``, SUMO >= 1.21): at each speed the
smaller of the vType's ``accel`` and what the bus model's engine can do at full load on a flat
road (``BusModel.full_load_accel_mps2``, strongest gear). Without it SUMO's driver accelerated at
a constant 1.0 m/s² up to 13.9 m/s, which the engine cannot deliver above ~11 m/s (0.70 m/s² at
14 m/s): 83 of 350 accelerating steps of the paper_corridor_spat peer needed more traction than
the engine has, and the fuel accounting charged them at the full-load limit instead — a stronger
bus than the one the MPCs drive. Grades are not in the profile (SUMO's Krauss ignores them);
steps that still exceed the engine are counted in the summary (``beyond_engine_steps``).
A vType that defines its own ``maxAccelProfile`` keeps it. ACC / IDM change ``carFollowModel``
in the copy too. The other vehicles keep their types.

A peer implements the controller protocol with ``passive = True``: the driver never calls
setSpeed for it, only observes; ``step(obs)`` returns a Command that *describes* what SUMO did
(speed, acceleration; engine always on), so the trace has the same columns for every bus.
Optional hooks the driver / ``cosim.sumo_command`` use: ``sumo_args(bus_ids)`` (extra SUMO
options), ``sumo_additional(scenario)`` (XML of an extra additional file), ``on_depart(sim,
vid)`` (returns a note or None).
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import InputError
from ..mpc.observation import Command, Observation

#: the MPC controllers (``mpc.controller.MPCController`` formulations)
MPC_CONTROLLERS = ("hmpc", "baseline")

#: SUMO's GLOSA device as the ``glosa`` peer configures it (option -> value)
GLOSA = {"device.glosa.range": "300", "device.glosa.min-speed": "4", "device.glosa.max-speedfactor": "1.0"}

#: peer name -> one-line description (for --help and the README)
PEERS = {
    "sumo": "SUMO's own driver (the bus vType's car-following model)",
    "glosa": "SUMO's driver with SUMO's GLOSA device (range 300 m, min speed 4 m/s, no speeding)",
    "acc": "SUMO's ACC car-following model on the bus (carFollowModel=\"ACC\")",
    "idm": "SUMO's Intelligent Driver Model on the bus (carFollowModel=\"IDM\")",
}

#: every controller name, in the order tables list them
CONTROLLERS = MPC_CONTROLLERS + tuple(PEERS)
#: the default set of ``compare``
DEFAULT_COMPARE = ("hmpc", "baseline", "sumo", "glosa")


def is_peer(name: str) -> bool:
    return str(name).lower() in PEERS


#: speeds of the peers' ``speedTable`` (SUMO interpolates ``maxAccelProfile`` linearly), m/s
PROFILE_SPEEDS_MPS = tuple(float(v) for v in range(0, 31))
#: SUMO's default ``accel`` of vClass bus (a vType without ``accel``), m/s²
#: (sumo.dlr.de/docs/Vehicle_Type_Parameter_Defaults.html)
SUMO_BUS_DEFAULT_ACCEL_MPS2 = 1.2


#: each knot of the profile is the engine's least full-load acceleration within this window
#: around it (m/s): SUMO interpolates linearly between knots at the step's start speed and the
#: accounting charges the step at its end speed, so the knots must hold for both across a
#: gear change (2nd gear ends at 10.75 m/s)
PROFILE_WINDOW_MPS = (-1.0, 1.25)


def engine_accel_profile(model, accel_cap_mps2: float) -> tuple[str, str]:
    """(``speedTable``, ``maxAccelProfile``) attribute values: at each speed knot the smaller of
    ``accel_cap_mps2`` and the least full-load acceleration of the bus on a flat road within
    ``PROFILE_WINDOW_MPS`` of it (never negative), three decimals, rounded down."""
    import numpy as np

    v = np.asarray(PROFILE_SPEEDS_MPS, float)
    lo, hi = PROFILE_WINDOW_MPS
    grid = np.arange(0.0, v[-1] + hi + 0.005, 0.01)
    env = model.full_load_accel_mps2(grid)
    a = np.array([env[(grid >= x + lo - 1e-9) & (grid <= x + hi + 1e-9)].min() for x in v])
    a = np.clip(np.minimum(a, float(accel_cap_mps2)), 0.0, None)
    return " ".join(f"{x:g}" for x in v), " ".join(f"{np.floor(x * 1000) / 1000:.3f}" for x in a)


class SumoPeer:
    """SUMO's own driver for the bus (its vType's car-following model, within the engine's
    full-load acceleration: module doc)."""

    name = "sumo"
    passive = True
    horizon = 0
    #: the vType copies' id suffix
    type_suffix = "engine"

    def __init__(self, dt_s: float = 0.2, bus_params=None):
        self.dt_s = dt_s
        self.bus_params = bus_params

    def reset(self) -> None:
        pass

    def type_id(self, vtype: str) -> str:
        return f"{vtype}@{self.type_suffix}"

    def copy_attrs(self, attrs: dict) -> dict:
        """The copy's attributes from the original's (a subclass changes the model)."""
        return attrs

    def keep_child(self, child) -> bool:
        return True

    def sumo_additional(self, scenario) -> str:
        """An additional file with a copy of every bus vType of the scenario (module doc)."""
        from ..bus.model import load_bus_model

        model = load_bus_model(self.bus_params)
        root = ET.Element("additional")
        seen: set[str] = set()

        def add(attrs: dict, children=()):
            attrs = self.copy_attrs(dict(attrs))
            if "maxAccelProfile" not in attrs:
                cap = float(attrs.get("accel", SUMO_BUS_DEFAULT_ACCEL_MPS2))
                attrs["speedTable"], attrs["maxAccelProfile"] = engine_accel_profile(model, cap)
            el = ET.SubElement(root, "vType", attrs)
            for child in children:
                if self.keep_child(child):
                    el.append(child)

        for f in list(scenario.route_files) + list(scenario.additional_files):
            try:
                doc = _read_root(Path(f))
            except (OSError, ET.ParseError, EOFError):
                continue
            for vt in doc.iter("vType"):
                vid = vt.get("id", "")
                if not vid or vid in seen or vt.get("vClass", "passenger") != "bus":
                    continue
                seen.add(vid)
                attrs = {k: v for k, v in vt.attrib.items() if k not in ("probability",)}
                attrs["id"] = self.type_id(vid)
                add(attrs, list(vt))
        if "DEFAULT_BUSTYPE" not in seen:
            add({"id": self.type_id("DEFAULT_BUSTYPE"), "vClass": "bus"})
        return ET.tostring(root, encoding="unicode")

    def on_depart(self, sim, vid: str) -> str | None:
        cur = sim.vehicle.getTypeID(vid)
        try:
            sim.vehicle.setType(vid, self.type_id(cur))
        except Exception:  # noqa: BLE001 - no such copy: the vType is not of vClass bus in the files
            return (f"{vid}: vType {cur} is not a bus vType of the route files; SUMO drives it with "
                    f"its own vType ({self.name}), without the engine's acceleration limit")
        return None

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

    def __init__(self, dt_s: float = 0.2, settings: dict | None = None, bus_params=None):
        super().__init__(dt_s, bus_params)
        self.settings = dict(GLOSA if settings is None else settings)

    def sumo_args(self, bus_ids) -> list[str]:
        ids = [b for b in bus_ids if b]
        if not ids:
            raise InputError("glosa: no bus ids to equip with the GLOSA device")
        args = ["--device.glosa.explicit", ",".join(ids)]
        for k, v in self.settings.items():
            args += [f"--{k}", str(v)]
        return args


def _read_root(path: Path):
    with open(path, "rb") as fh:
        gz = fh.read(2) == b"\x1f\x8b"
    with (gzip.open(path, "rb") if gz else open(path, "rb")) as fh:
        return ET.parse(fh).getroot()


class CarFollowPeer(SumoPeer):
    """SUMO's driver with another of SUMO's car-following models on the bus (see module doc)."""

    def __init__(self, model: str, dt_s: float = 0.2, bus_params=None):
        super().__init__(dt_s, bus_params)
        self.model = model
        self.name = model.lower()
        self.type_suffix = model

    def copy_attrs(self, attrs: dict) -> dict:
        attrs["carFollowModel"] = self.model
        return attrs

    def keep_child(self, child) -> bool:
        return child.tag != "carFollowing"   # an explicit <carFollowing-...> of the old model


def make_peer(name: str, dt_s: float = 0.2, bus_params=None):
    """The peer ``name``; ``bus_params`` is the bus whose engine limits its acceleration."""
    name = str(name).lower()
    if name == "sumo":
        return SumoPeer(dt_s, bus_params)
    if name == "glosa":
        return GlosaPeer(dt_s, bus_params=bus_params)
    if name == "acc":
        return CarFollowPeer("ACC", dt_s, bus_params)
    if name == "idm":
        return CarFollowPeer("IDM", dt_s, bus_params)
    raise InputError(f"unknown peer {name!r}; choose from {', '.join(PEERS)}")
