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


def main(args) -> int:
    from ..bus.model import load_bus_model
    from ..bus.params import BusParams

    params = BusParams() if args.mass_kg is None else BusParams(mass_kg=args.mass_kg)
    if args.plot is not None and not args.plot.lower().endswith(".png"):
        raise InputError(f"--plot {args.plot}: the plot file must end in .png")
    model = load_bus_model(params)
    summary = model.summary()
    if args.plot:
        from ..studies.plots import plot_engine

        plot_engine(model, Path(args.plot))
        summary["plot"] = str(args.plot)
    if args.json:
        json.dump(summary, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        print(_table(summary))
        if args.plot:
            print(f"\nplot written to {args.plot}")
    return 0
