"""Network totals of a run: every vehicle's trip as SUMO reports it (issue 19, "network-level effects").

SUMO's own tripinfo output of **all** vehicles (``--tripinfo-output`` with
``--tripinfo-output.write-unfinished``) and the emissions device on every vehicle
(``--device.emissions.probability 1``) give, per vehicle: depart, arrival (-1 while still driving at
the end), duration, ``timeLoss`` (time lost against driving at the desired speed) and the HBEFA4
``fuel_abs`` / ``CO2_abs`` (mg) of its emission class. ``cosim.sumo_command.build(network=True)``
asks SUMO for them; ``summarize_tripinfo`` turns them into ``summary["network"]``:

=============================  =====================================================================
key                            meaning
=============================  =====================================================================
vehicles                       vehicles SUMO wrote a tripinfo for: every vehicle that departed before
                               the run's end, finished or not (vehicles SUMO could not insert yet are
                               not counted)
finished / unfinished          of them, arrived before the end / still driving at the end
fuel_hbefa_g, co2_g            sum of the emissions device's fuel / CO2 over all vehicles, finished or
                               not, up to the end (HBEFA4 of each vehicle's emission class; the
                               controlled buses with the HBEFA4 city-bus class the driver gives them)
buses_fuel_hbefa_g             the part of the vehicles of vClass bus (controlled or not);
nonbus_fuel_hbefa_g            the rest (all other vehicles)
nonbus_trips                   finished trips of the vehicles that are not of vClass bus
nonbus_travel_time_s_mean      mean duration of those finished trips
nonbus_time_loss_s_mean        mean SUMO ``timeLoss`` of those finished trips
nonbus_unfinished              non-bus vehicles still driving at the end (not in the two means)
nonbus_time_loss_s_total       ``timeLoss`` of every non-bus vehicle, finished or not, up to the end
                               (the delay the window saw; no selection by who finished)
vehicles_without_emissions     vehicles without the emissions device (fuel/CO2 are then null)
=============================  =====================================================================

The figures are computed the same way for every controller (HMPC, baseline, SUMO's peers): they are
SUMO's HBEFA4 for every vehicle as SUMO drove it. They do not know the engine model's fuel
accounting (engine-off glides and start-stop are not in HBEFA4), and which trips finish inside the
window differs by controller, so the two means are over different sets of vehicles; the unfinished
ones are counted apart, never mixed in.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd

#: summary["network"] keys that compare and sweep tables show as ``network.<key>``
NETWORK_KEYS = ("vehicles", "fuel_hbefa_g", "co2_g", "nonbus_trips", "nonbus_travel_time_s_mean",
                "nonbus_time_loss_s_mean")
#: the keys compare / sweep tables carry (``studies.network.network_columns``)
TABLE_KEYS = NETWORK_KEYS + ("unfinished", "nonbus_unfinished", "nonbus_time_loss_s_total", "buses_fuel_hbefa_g",
                             "nonbus_fuel_hbefa_g")
#: the SUMO options the network totals need (value, why); the user's own choice wins
NETWORK_SETTINGS = {"device.emissions.probability": (
    "1", "every vehicle carries the emissions device: HBEFA4 fuel and CO2 of all vehicles in tripinfo")}
_COLUMNS = ("id", "depart", "arrival", "duration", "timeLoss", "vType", "fuel_abs", "CO2_abs")
_NUMERIC = ("depart", "arrival", "duration", "timeLoss", "fuel_abs", "CO2_abs")


def read_tripinfo(path) -> pd.DataFrame:
    """SUMO's tripinfo file (``.parquet``, ``.csv`` or ``.xml`` as SUMO writes it) as one row per
    vehicle with the columns ``id, depart, arrival, duration, timeLoss, vType, fuel_abs, CO2_abs``
    (emissions NaN for a vehicle without the emissions device)."""
    path = Path(path)
    if path.suffix == ".xml":
        rows = []
        for el in ET.parse(path).getroot().iter("tripinfo"):
            em = el.find("emissions")
            rows.append({"id": el.get("id"), "depart": el.get("depart"), "arrival": el.get("arrival"),
                         "duration": el.get("duration"), "timeLoss": el.get("timeLoss"), "vType": el.get("vType"),
                         "fuel_abs": em.get("fuel_abs") if em is not None else None,
                         "CO2_abs": em.get("CO2_abs") if em is not None else None})
        df = pd.DataFrame.from_records(rows, columns=list(_COLUMNS))
    else:
        raw = pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path, sep=None, engine="python")
        # SUMO's flat names: tripinfo_<attr> and emissions_<attr>
        names = {f"tripinfo_{c}": c for c in _COLUMNS} | {"emissions_fuel_abs": "fuel_abs", "emissions_CO2_abs": "CO2_abs"}
        df = raw.rename(columns=names)
        for c in _COLUMNS:
            if c not in df:
                df[c] = np.nan
        df = df[list(_COLUMNS)]
        df = df[df["id"].notna()]
    for c in _NUMERIC:
        df[c] = pd.to_numeric(df[c], errors="coerce").astype("float64")
    df["id"] = df["id"].astype(str)
    df["vType"] = df["vType"].astype(str)
    return df.reset_index(drop=True)


def _f(x):
    if x is None:
        return None
    x = float(x)
    return float(f"{x:.9g}") if math.isfinite(x) else None


def summarize_tripinfo(trips: pd.DataFrame, vclass_of_type: dict[str, str]) -> dict:
    """``summary["network"]`` from ``read_tripinfo``'s table (module doc). ``vclass_of_type``: each
    vType's vClass (read from SUMO at the end of the run); a vType it does not list counts as not a
    bus."""
    finished = (trips["arrival"] >= 0).to_numpy()
    bus = trips["vType"].map(lambda t: vclass_of_type.get(t) == "bus").to_numpy(bool)
    no_em = int((trips["fuel_abs"].isna() | trips["CO2_abs"].isna()).sum())
    nb_done = trips[~bus & finished]

    def total_g(col, mask=None):
        vals = trips[col] if mask is None else trips.loc[mask, col]
        return None if no_em else _f(float(vals.sum()) / 1000.0)   # SUMO: mg

    def mean(col):
        return _f(nb_done[col].mean()) if len(nb_done) else None

    return {
        "vehicles": int(len(trips)),
        "finished": int(finished.sum()),
        "unfinished": int((~finished).sum()),
        "fuel_hbefa_g": total_g("fuel_abs"),
        "co2_g": total_g("CO2_abs"),
        "buses_fuel_hbefa_g": total_g("fuel_abs", bus),
        "nonbus_fuel_hbefa_g": total_g("fuel_abs", ~bus),
        "bus_vehicles": int(bus.sum()),
        "nonbus_trips": int(len(nb_done)),
        "nonbus_travel_time_s_mean": mean("duration"),
        "nonbus_time_loss_s_mean": mean("timeLoss"),
        "nonbus_unfinished": int((~bus & ~finished).sum()),
        "nonbus_time_loss_s_total": _f(trips.loc[~bus, "timeLoss"].sum()),
        "vehicles_without_emissions": no_em,
    }


def network_summary(path: Path | None, vtypes: dict[str, tuple[str, str]], settings: dict,
                    notes: list[str] | None = None) -> dict | None:
    """``summary["network"]`` of a run: the totals from SUMO's tripinfo file at ``path`` (None when
    the run has none, or when SUMO left it empty or unreadable: then a line in ``notes``), with
    where they come from. ``vtypes``: vType -> (vClass, emission class) read from SUMO;
    ``settings``: the run's ``config.sumo_settings``."""
    if path is None or not Path(path).is_file():
        return None
    try:
        trips = read_tripinfo(path)
    except Exception as exc:  # noqa: BLE001 - SUMO's file (e.g. 0 bytes when no trip ended): never lose the run
        if notes is not None:
            notes.append(f"no network totals: SUMO's tripinfo {Path(path).name} is empty or unreadable "
                         f"({type(exc).__name__}); summary.json has network: null")
        return None
    out = summarize_tripinfo(trips, {t: c for t, (c, _) in vtypes.items()})
    used = set(trips["vType"])
    dev = settings.get("device.emissions.probability") or {}
    out["source"] = {"tripinfo": Path(path).name if not Path(path).name.startswith(".") else "tripinfo (not kept)",
                     "emissions_device_probability": dev.get("value"), "set_by": dev.get("set_by"),
                     "emission_classes": {t: e for t, (_, e) in sorted(vtypes.items()) if t in used}}
    return out


def read_vtypes(sim) -> dict[str, tuple[str, str]]:
    """vType -> (vClass, emission class) of every vType SUMO knows (read before SUMO closes)."""
    T = sim.vehicletype
    return {t: (T.getVehicleClass(t), T.getEmissionClass(t)) for t in T.getIDList()}

