"""Time series of one or several vehicles: following (paper Fig. 6), speed with the leader and
v_ref, fuel rate (Fig. 7b) and cumulative fuel, engine state and gear, traction/brake force, and
the gap with d_s / d_c."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .common import _FALLBACK, PlotResult, _plt, _save, _styles, color_for


def plot_following(hosts: dict[str, pd.DataFrame], lead: pd.DataFrame | None, path: Path,
                   d_max_m: float = 10.0, h_c_s: float = 2.0, title: str = "") -> PlotResult:
    """Paper Fig. 6: speeds (lead, hosts, speed limit), gap with the d_s / d_c band, traction
    force and engine state. ``hosts``: label -> one bus's trace."""
    plt = _plt()
    fig, axs = plt.subplots(4, 1, figsize=(12, 11), sharex=True, constrained_layout=True,
                            gridspec_kw={"height_ratios": [3, 2.2, 2, 1.2]})
    ax_v, ax_g, ax_f, ax_e = axs
    first = next(iter(hosts.values())) if hosts else None
    if lead is not None and len(lead):
        ax_v.plot(lead["time_s"], lead["speed_mps"] * 3.6, color="0.35", lw=1.0, label="preceding vehicle $v_p$")
    if first is not None and len(first):
        ax_v.plot(first["time_s"], first["speed_limit_mps"] * 3.6, "k--", lw=1.0, label="speed limit $v_{max}$")
    for i, (label, df) in enumerate(hosts.items()):
        c = _FALLBACK[i % len(_FALLBACK)]
        ax_v.plot(df["time_s"], df["speed_mps"] * 3.6, color=c, lw=1.1, label=f"host {label}")
        gap = df["leader_gap_m"].to_numpy(float)
        v = df["speed_mps"].to_numpy(float)
        ax_g.plot(df["time_s"], gap, color=c, lw=1.1, label=f"gap $d_{{rel}}$ {label}")
        if i == 0:
            ds = df["safe_gap_m"].to_numpy(float)
            dc = d_max_m + h_c_s * v
            ax_g.fill_between(df["time_s"], ds, dc, color="#2ca02c", alpha=0.18, lw=0,
                              label="desired region $d_s \\leq d_{rel} \\leq d_c$")
            ax_g.plot(df["time_s"], ds, color="#d62728", lw=0.9, label="safe gap $d_s$ (hard)")
            ax_g.plot(df["time_s"], dc, color="#2ca02c", lw=0.9, ls="--", label="desired gap $d_c$ (soft)")
        ax_f.plot(df["time_s"], df["traction_N"] / 1e3, color=c, lw=0.9, label=f"$F_t$ {label}")
        ax_e.step(df["time_s"], df["engine_on"].astype(int) + (0.04 * i), where="post", color=c, lw=1.0,
                  label=f"engine {label}")
    ax_v.set_ylabel("speed [km/h]")
    ax_v.set_title(title or "Vehicle following: preceding vehicle and HMPC-EACC host")
    lo, hi = ax_v.get_ylim()
    ax_v.set_ylim(min(lo, 0.0), hi * 1.3)   # room for the legend above the speed limit
    ax_v.legend(loc="upper right", ncol=4, fontsize=8)
    ax_g.set_ylabel("gap to leader [m]")
    ax_g.set_title("inter-vehicle distance (NaN = no leader within sensor range)")
    if first is not None and len(first):
        finite = first["leader_gap_m"].to_numpy(float)
        finite = finite[np.isfinite(finite)]
        if len(finite):
            ax_g.set_ylim(0, min(150.0, float(np.percentile(finite, 99)) * 1.3 + 5))
    ax_g.legend(loc="upper right", ncol=2, fontsize=8)
    ax_f.set_ylabel("traction force $F_t$ [kN]")
    ax_f.set_title("traction force at the wheels (bus model)")
    ax_f.legend(loc="upper right", fontsize=8)
    ax_e.set_ylabel("engine")
    ax_e.set_yticks([0, 1], ["OFF", "ON"])
    ax_e.set_ylim(-0.2, 1.3)
    ax_e.set_title("engine state (pulse and glide)")
    ax_e.set_xlabel("time [s]")
    ax_e.legend(loc="lower right", fontsize=8)
    for ax in axs:
        ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_fuel_rate(series: dict[str, pd.DataFrame], path: Path, title: str = "", hbefa: bool = False) -> PlotResult:
    """Paper Fig. 7b: fuel mass flow over time (engine model) and cumulative fuel; with
    ``hbefa`` also SUMO's HBEFA4 fuel of the same trace (dashed)."""
    plt = _plt()
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(12, 7.5), sharex=True, constrained_layout=True,
                                  gridspec_kw={"height_ratios": [2, 1.3]})
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        f = df["fuel_g_s"].to_numpy(float)
        t = df["time_s"].to_numpy(float)
        model = " engine model" if hbefa else ""
        ax.plot(t, f, color=c, lw=0.8, alpha=0.85, label=f"{label}{model}")
        dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.2
        total = np.nancumsum(f) * dt
        ax2.plot(t, total, color=c, lw=1.4, label=f"{label}{model}: {total[-1] if len(total) else 0:.0f} g")
        if hbefa:
            h = df["fuel_hbefa_g_s"].to_numpy(float)
            ax.plot(t, h, color=c, lw=0.8, alpha=0.55, ls="--", label=f"{label} HBEFA4")
            ch = np.nancumsum(h) * dt
            ax2.plot(t, ch, color=c, lw=1.2, ls="--", label=f"{label} HBEFA4: {ch[-1] if len(ch) else 0:.0f} g")
    ax.set_ylabel("fuel rate [g/s]")
    ax.set_title(title or ("Fuel mass flow rate: bus engine model (solid) and SUMO HBEFA4 (dashed)" if hbefa
                           else "Fuel mass flow rate (bus engine model)"))
    ax.legend(loc="upper right", fontsize=8, ncol=2 if hbefa else 1)
    ax.grid(alpha=0.3)
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("cumulative fuel [g]")
    ax2.set_title("cumulative fuel")
    ax2.legend(loc="upper left", fontsize=8, ncol=2 if hbefa else 1)
    ax2.grid(alpha=0.3)
    return _save(fig, path)


def plot_speed(series: dict[str, pd.DataFrame], path: Path, title: str = "", v_ref: bool = False,
               leader: bool = False) -> PlotResult:
    """Speed over time of every series with the first series' speed limit. ``v_ref``: also each
    series' reference speed (the green-wave / set speed the MPC tracks while driving free);
    ``leader``: without a ``lead`` series, the speed of what a single bus followed
    (``leader_speed_mps``, within the sensor range)."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(12, 5.5 if v_ref else 5), constrained_layout=True)
    styles = _styles(series)
    first = True
    buses = [df for label, df in series.items() if not label.lower().startswith("lead")]
    if leader and len(buses) == 1 and "lead" not in series and buses[0]["leader_speed_mps"].notna().any():
        ax.plot(buses[0]["time_s"], buses[0]["leader_speed_mps"] * 3.6, color="0.45", lw=1.0, ls=":",
                label="leader (within sensor range)")
    for i, (label, df) in enumerate(series.items()):
        if first and len(df) and not label.lower().startswith("lead"):
            ax.plot(df["time_s"], df["speed_limit_mps"] * 3.6, "k--", lw=0.9, label="speed limit")
            first = False
        c = color_for(label, i)
        ax.plot(df["time_s"], df["speed_mps"] * 3.6, color=c, lw=1.1, ls=styles[label], label=label)
        if v_ref and not label.lower().startswith("lead") and df["v_ref_mps"].notna().any():
            ax.plot(df["time_s"], df["v_ref_mps"] * 3.6, color=c, lw=0.8, alpha=0.55, ls=(0, (2, 2)),
                    label=f"$v_{{ref}}$ {label}")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [km/h]")
    ax.set_title(title or "Speed")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.0), hi * (1.3 if v_ref else 1.2))   # room for the legend above the speed limit
    ax.legend(loc="upper right", fontsize=8, ncol=3 if v_ref else 1)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_engine_gear(series: dict[str, pd.DataFrame], path: Path, title: str = "") -> PlotResult:
    """Engine state (on/off: pulse and glide) and gear (the bus model's gear rule; 0 = standing or
    none feasible) over time."""
    plt = _plt()
    fig, (ax_e, ax_g) = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True, constrained_layout=True,
                                     gridspec_kw={"height_ratios": [1, 1.6]})
    n = len(series)
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        off = 0.06 * i - 0.03 * (n - 1)
        on = df["engine_on"].astype(int).to_numpy() + off
        ax_e.step(df["time_s"], on, where="post", color=c, lw=1.1, label=label)
        gear = np.maximum(df["gear"].to_numpy(float), 0) + off
        ax_g.step(df["time_s"], gear, where="post", color=c, lw=1.1, label=label)
    ax_e.set_yticks([0, 1], ["OFF", "ON"])
    ax_e.set_ylim(-0.4, 1.4)
    ax_e.set_ylabel("engine")
    ax_e.set_title(title or "Engine state and gear")
    ax_e.legend(loc="center right", fontsize=8)
    ax_g.set_ylabel("gear (0 = none)")
    ax_g.set_xlabel("time [s]")
    ax_g.set_title("gear of the bus model (rule-based gear choice)")
    ax_g.yaxis.get_major_locator().set_params(integer=True)
    ax_g.legend(loc="upper right", fontsize=8)
    for ax in (ax_e, ax_g):
        ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_forces(series: dict[str, pd.DataFrame], path: Path, title: str = "") -> PlotResult:
    """Traction force F_t and brake force F_b at the wheels (bus model, from the driven speed)."""
    plt = _plt()
    fig, (ax_t, ax_b) = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True, constrained_layout=True)
    styles = _styles(series)
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        ax_t.plot(df["time_s"], df["traction_N"] / 1e3, color=c, lw=0.9, ls=styles[label], label=label)
        ax_b.plot(df["time_s"], df["brake_N"] / 1e3, color=c, lw=0.9, ls=styles[label], label=label)
    ax_t.set_ylabel("traction $F_t$ [kN]")
    ax_t.set_title(title or "Traction and brake force at the wheels (bus model)")
    ax_t.legend(loc="upper right", fontsize=8)
    ax_b.set_ylabel("brake $F_b$ [kN]")
    ax_b.set_xlabel("time [s]")
    ax_b.set_title("brake force (service brakes; engine braking is not modelled)")
    ax_b.legend(loc="upper right", fontsize=8)
    for ax in (ax_t, ax_b):
        ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_gap(series: dict[str, pd.DataFrame], path: Path, d_max_m: float = 10.0, h_c_s: float = 2.0,
             title: str = "", sensor_range_m: float = 100.0) -> PlotResult | None:
    """Gap to the leader while following (leader within the sensor range) with the safe gap d_s
    (hard: ``safe_gap_m`` = d_min + h_s v) and the desired gap d_c = d_max + h_c v (soft).
    None when no series ever had a leader within range."""
    if not any(((df["leader_gap_m"] <= sensor_range_m) & df["leader_gap_m"].notna()).any() for df in series.values()):
        return None
    plt = _plt()
    fig, ax = plt.subplots(figsize=(12, 5.5), constrained_layout=True)
    styles = _styles(series)
    top = 0.0
    for i, (label, df) in enumerate(series.items()):
        c = color_for(label, i)
        gap = df["leader_gap_m"].to_numpy(float)
        gap = np.where(gap <= sensor_range_m, gap, np.nan)
        v = df["speed_mps"].to_numpy(float)
        following = np.isfinite(gap)
        ds = np.where(following, df["safe_gap_m"].to_numpy(float), np.nan)
        dc = np.where(following, d_max_m + h_c_s * v, np.nan)
        ax.plot(df["time_s"], gap, color=c, lw=1.2, ls=styles[label], label=f"gap $d_{{rel}}$ {label}")
        if i == 0 or len(series) <= 2:
            ax.fill_between(df["time_s"], ds, dc, where=following, color=c, alpha=0.10, lw=0)
            ax.plot(df["time_s"], ds, color="#d62728", lw=0.9, alpha=0.9 if i == 0 else 0.5,
                    label=f"safe gap $d_s$ (hard) {label}")
            ax.plot(df["time_s"], dc, color="#2ca02c", lw=0.9, ls="--", alpha=0.9 if i == 0 else 0.5,
                    label=f"desired gap $d_c$ (soft) {label}")
        if np.isfinite(gap).any():
            top = max(top, float(np.nanpercentile(gap, 99)))
    ax.set_ylim(0, min(sensor_range_m * 1.05, top * 1.3 + 5))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("gap to leader [m]")
    ax.set_title(title or "Gap to the leader while following (gaps: NaN = no leader within sensor range)")
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    return _save(fig, path)
