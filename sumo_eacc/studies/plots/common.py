"""What every figure shares: colours per controller (``studies.registry``), the result of a
figure (``PlotResult``: its file and the axes' labels), saving atomically, one vehicle's trace on
the common route coordinate (package doc), RMS jerk, the data note of figure titles."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..registry import CONTROLLERS

STATE_COLORS = {"G": "#2ca02c", "Y": "#ffbf00", "R": "#d62728"}
#: one colour per controller, in the registry's order (hmpc, baseline, sumo, glosa, acc, idm)
_CONTROLLER_PALETTE = ("#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")
SERIES_COLORS = {"lead": "0.45", **dict(zip(CONTROLLERS, _CONTROLLER_PALETTE))}
_FALLBACK = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]


@dataclass
class PlotResult:
    path: Path
    axes: list[dict] = field(default_factory=list)   # title, xlabel, ylabel per axis
    notes: list[str] = field(default_factory=list)



def _save(fig, path: Path) -> PlotResult:
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    axes = [{"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel()}
            for ax in fig.axes if ax.get_visible() and ax.axison]
    from ...provenance import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=110))
    finally:
        plt.close(fig)
    return PlotResult(path=path, axes=axes)


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def color_for(label: str, i: int = 0) -> str:
    low = label.lower()
    for key, col in SERIES_COLORS.items():
        if low.startswith(key):
            return col
    return _FALLBACK[i % len(_FALLBACK)]


def vehicle_trace(trace: pd.DataFrame, role: str = "bus", vehicle_id: str | None = None) -> pd.DataFrame:
    """Rows of one vehicle (first of ``role`` when no id is given), sorted by time, with
    ``route_pos_m`` added (see module doc)."""
    df = trace[trace["role"] == role] if vehicle_id is None else trace[trace["vehicle_id"] == vehicle_id]
    if vehicle_id is None and len(df):
        df = df[df["vehicle_id"] == df["vehicle_id"].iloc[0]]
    df = df.sort_values("time_s").reset_index(drop=True)
    return with_route_pos(df)


def with_route_pos(df: pd.DataFrame) -> pd.DataFrame:
    df = df.copy()
    if not len(df):
        df["route_pos_m"] = pd.Series(dtype=float)
        return df
    first_edge = str(df["edge"].iloc[0])
    on_first = df[(df["edge"] == first_edge)]
    off = (on_first["lane_pos_m"] - on_first["distance_m"]).to_numpy(float)
    off = off[np.isfinite(off)]
    offset = float(np.median(off)) if len(off) else 0.0
    df["route_pos_m"] = df["distance_m"].to_numpy(float) + offset
    df.attrs["first_edge"] = first_edge
    return df


def rms_jerk(df: pd.DataFrame) -> float | None:
    """RMS of d(accel)/dt of one vehicle's trace (m/s³)."""
    if len(df) < 3:
        return None
    t = df["time_s"].to_numpy(float)
    a = df["accel_mps2"].to_numpy(float)
    dt = np.diff(t)
    ok = dt > 0
    j = np.diff(a)[ok] / dt[ok]
    j = j[np.isfinite(j)]
    return float(np.sqrt(np.mean(j ** 2))) if len(j) else None


def data_note(summary: dict | None) -> str:
    """What a run really used when the reference data was missing ('' when everything was there):
    the built-in engine map instead of the ADVISOR one, a SUMO car instead of the replayed lead
    profile. Used in figure titles and in the compare / paper reports."""
    if not summary:
        return ""
    cfg = summary.get("config") or {}
    sc = cfg.get("scenario") or {}
    parts = []
    ref = str(cfg.get("engine_reference_map") or "")
    if ref.startswith("built-in"):
        parts.append("built-in engine map")
    if sc.get("lead_id") and sc.get("lead_profile") and not sc.get("lead_profile_used"):
        parts.append("lead: a SUMO car, not the recorded cycle")
    return ("no reference data: " + ", ".join(parts)) if parts else ""


def _title(base: str, note: str = "") -> str:
    return f"{base}\n({note})" if note else base

_LINESTYLES = ["-", "--", "-.", (0, (5, 1.5, 1, 1.5, 1, 1.5))]


def _styles(series: dict) -> dict:
    """Line style per label: the lead dotted, each controller group (first word) its own style."""
    groups: dict[str, object] = {}
    out = {}
    for label in series:
        if label.lower().startswith("lead"):
            out[label] = ":"
            continue
        g = label.split()[0]
        if g not in groups:
            groups[g] = _LINESTYLES[len(groups) % len(_LINESTYLES)]
        out[label] = groups[g]
    return out
