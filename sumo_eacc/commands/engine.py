"""`sumo-eacc engine`: the scaled bus engine, per-gear fuel-power fits, optional BSFC plot."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..errors import InputError


def add_arguments(parser):
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--plot", metavar="FILE.png", default=None,
                        help="draw the BSFC map and the four gear regions in the (v, F_t) plane")
    parser.add_argument("--mass-kg", type=float, default=None, metavar="M",
                        help="vehicle test mass in kg (only affects gear_for_speed's light load)")


def _table(s: dict) -> str:
    lines = [
        f"engine map        {s['reference_map']}",
        f"max torque        {s['max_torque_Nm']:.0f} N·m",
        f"max power         {s['max_power_kW']:.1f} kW",
        f"best BSFC         {s['min_bsfc_g_per_kWh']:.1f} g/kWh at {s['min_bsfc_at_rpm']:.0f} rpm, {s['min_bsfc_at_Nm']:.0f} N·m",
        f"max efficiency    {s['max_efficiency']:.3f}",
        f"speed range       {s['idle_speed_rpm']:.0f} (idle) .. {s['max_speed_rpm']:.0f} rpm",
        f"idle fuel         {s['idle_fuel_g_s']:.3f} g/s",
        f"scaling           f_T = {s['torque_scale_f_T']:.4f}, f_w = {s['speed_scale_f_w']:.4f}",
        f"aero linear       {s['aero']['kind']}: p1 = {s['aero']['p1']:.3f}, p2 = {s['aero']['p2']:.3f}",
        "",
        "f_app [kW] = x00 + x10 v + x01 F + x20 v² + x02 F² + x11 v F   (v in m/s, F in kN)",
        f"{'gear':>4} {'ratio':>5} {'x00':>9} {'x10':>9} {'x01':>9} {'x20':>8} {'x02':>8} {'x11':>8}"
        f" {'RMSE kW':>8} {'R²':>6} {'Pmax kW':>8} {'Ftmax kN':>8} {'v m/s':>11}",
    ]
    for g in s["gears"]:
        c = g["coefficients"]
        lines.append(
            f"{g['gear']:>4} {g['ratio']:>5.2f} {c['x00']:>9.3f} {c['x10']:>9.3f} {c['x01']:>9.3f} {c['x20']:>8.4f}"
            f" {c['x02']:>8.4f} {c['x11']:>8.4f} {g['rmse_kW']:>8.2f} {g['r2']:>6.3f} {g['p_max_kW']:>8.1f}"
            f" {g['ft_max_N'] / 1e3:>8.2f} {g['v_min_mps']:>5.2f}-{g['v_max_mps']:<5.2f}")
    return "\n".join(lines)


def plot(model, path: Path) -> None:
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
    from ..provenance import atomic_write

    try:
        atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=120))
    finally:
        plt.close(fig)


def main(args) -> int:
    from ..bus.model import load_bus_model
    from ..bus.params import BusParams

    params = BusParams() if args.mass_kg is None else BusParams(mass_kg=args.mass_kg)
    if args.plot is not None and not args.plot.lower().endswith(".png"):
        raise InputError(f"--plot {args.plot}: the plot file must end in .png")
    model = load_bus_model(params)
    summary = model.summary()
    if args.plot:
        plot(model, Path(args.plot))
        summary["plot"] = str(args.plot)
    if args.json:
        json.dump(summary, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(_table(summary))
        if args.plot:
            print(f"\nplot written to {args.plot}")
    return 0
