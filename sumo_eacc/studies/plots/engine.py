"""The scaled bus engine (paper Fig. 3): BSFC map and the gear regions in the (v, F_t) plane
(``sumo-eacc engine --plot``, the paper reproduction)."""

from __future__ import annotations

from pathlib import Path

from .common import PlotResult


def plot_engine(model, path: Path) -> None:
    """Two panels: engine BSFC map (rpm, N·m) and gear regions + BSFC in the (v, F_t) plane."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.patches import Patch

    e, p, grid = model.engine, model.params, model.grid
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 5.2), constrained_layout=True)
    # engine map
    w = np.linspace(e.min_speed_rad_s, e.max_speed_rad_s, 200)
    t = np.linspace(1.0, e.peak_torque_Nm, 200)
    W, T = np.meshgrid(w, t)
    B = np.asarray(e.bsfc_g_per_kWh(W, T), float)
    B[T > e.max_torque_Nm(W)] = np.nan
    levels = [205, 210, 215, 220, 230, 240, 260, 280, 320, 400, 500]
    cs = ax1.contour(W * 30 / np.pi, T, B, levels=levels, cmap="viridis_r")
    ax1.clabel(cs, fmt="%d", fontsize=8)
    ax1.plot(w * 30 / np.pi, e.max_torque_Nm(w), "k-", lw=2, label="full-load torque")
    b, wb, tb = e.best_bsfc()
    ax1.plot([wb * 30 / np.pi], [tb], "r*", ms=12, label=f"best BSFC {b:.0f} g/kWh")
    ax1.set_xlabel("engine speed [rpm]")
    ax1.set_ylabel("engine torque [N·m]")
    ax1.set_title(f"BSFC [g/kWh], {e.source}\n{e.max_power_kW():.0f} kW, {e.peak_torque_Nm:.0f} N·m")
    ax1.legend(loc="lower right")
    ax1.grid(alpha=0.3)
    # gear regions
    V, F = np.meshgrid(grid.v_mps, grid.force_N / 1e3, indexing="ij")
    colors = ["#fbb4ae", "#b3cde3", "#ccebc5", "#decbe4", "#fed9a6", "#ffffcc"][: p.n_gears]
    gear = np.where(grid.gear >= 0, grid.gear, np.nan)
    from matplotlib.colors import BoundaryNorm, ListedColormap

    cmap = ListedColormap(colors)
    ax2.pcolormesh(V, F, gear, cmap=cmap, norm=BoundaryNorm(np.arange(-0.5, p.n_gears), p.n_gears), shading="nearest")
    wheel_power = V * F  # kW
    with np.errstate(divide="ignore", invalid="ignore"):
        fuel_g_h = grid.fuel_power_kW / (e.lhv_J_per_g / 1e3) * 3600.0
        bsfc_vf = np.where(F > 0, fuel_g_h / np.maximum(grid.out_power_kW, 1e-9), np.nan)
    bsfc_vf[grid.gear < 0] = np.nan
    cs2 = ax2.contour(V, F, bsfc_vf, levels=levels, colors="k", linewidths=0.8)
    ax2.clabel(cs2, fmt="%d", fontsize=7)
    pw = ax2.contour(V, F, wheel_power, levels=[50, 100, 150], colors="gray", linestyles=":", linewidths=0.8)
    ax2.clabel(pw, fmt="%d kW", fontsize=7)
    handles = [Patch(facecolor=colors[i], edgecolor="k", label=f"gear {i + 1} (i = {p.gear_ratios[i]:.2f})")
               for i in range(p.n_gears)]
    handles.append(Patch(facecolor="white", edgecolor="k", label="no feasible gear"))
    ax2.legend(handles=handles, loc="upper right")
    ax2.set_xlabel("vehicle speed v [m/s]")
    ax2.set_ylabel("traction force F_t [kN]")
    ax2.set_title("gear regions (best efficiency) with BSFC [g/kWh] (black)\nand wheel power (dotted)")
    ax2.set_xlim(0, grid.v_mps[-1])
    ax2.set_ylim(0, grid.force_N[-1] / 1e3)
    ax2.grid(alpha=0.3)
    from ...provenance import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=120))
    finally:
        plt.close(fig)


def plot_engine_map(path: Path, model=None) -> PlotResult:
    """Paper Fig. 3: BSFC map with the four gear regions (the ``sumo-eacc engine --plot`` figure)."""
    from ...bus.model import load_bus_model

    model = model or load_bus_model()
    path = Path(path)
    plot_engine(model, path)
    return PlotResult(path=path, axes=[
        {"title": "BSFC [g/kWh]", "xlabel": "engine speed [rpm]", "ylabel": "engine torque [N·m]"},
        {"title": "gear regions", "xlabel": "vehicle speed v [m/s]", "ylabel": "traction force F_t [kN]"}])
