"""Bus schedule adherence from the trace: when a bus arrived at and left each stop it served.

``stop_times(df)`` (one bus's trace rows, time order) -> ``[{stop_id, arrival_s, departure_s,
dwell_s}]`` in the order served:

* ``arrival_s`` — ``time_s`` of the row with ``ev_stop_served`` = the stop: the step in which SUMO
  registered the stop with the bus inside it (``cosim.monitors``; the same rule for the MPCs and for
  SUMO's own drivers);
* ``departure_s`` — ``time_s`` of the first later row whose next stop (``stop_id``) is no longer
  this one: SUMO ended the stop in that step and the bus pulls off; ``None`` when the trace ends
  first (still dwelling at the run's end);
* ``dwell_s`` = departure − arrival.

Missed stops have no entry (they are ``missed_stops``). ``studies.network.schedule_delays``
compares these against the ``sumo`` peer's same bus.
"""

from __future__ import annotations

import math

import pandas as pd


def _t(x) -> float | None:
    x = float(x)
    return float(f"{x:.9g}") if math.isfinite(x) else None


def stop_times(df: pd.DataFrame) -> list[dict]:
    """Arrival and departure at each served stop of one bus (module doc)."""
    if "ev_stop_served" not in df or not len(df):
        return []
    times = df["time_s"].to_numpy(float)
    nxt = df["stop_id"].astype(str).to_numpy()
    served = df["ev_stop_served"].astype(str).to_numpy()
    out = []
    for i in (i for i, s in enumerate(served) if s):
        sid = served[i]
        j = next((k for k in range(i + 1, len(nxt)) if nxt[k] != sid), None)
        arr = _t(times[i])
        dep = _t(times[j]) if j is not None else None
        out.append({"stop_id": sid, "arrival_s": arr, "departure_s": dep,
                    "dwell_s": _t(dep - arr) if dep is not None and arr is not None else None})
    return out
