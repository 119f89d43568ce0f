"""`sumo-eacc fuel CYCLE.csv`: fuel of a speed trace through the backward QSS bus model."""

from __future__ import annotations

import json
import sys
from pathlib import Path

EXAMPLE_CYCLE = Path(__file__).resolve().parent.parent / "resources" / "example_cycle.csv"


def add_arguments(parser):
    parser.add_argument("cycle", nargs="?", default=None,
                        help="CSV with columns time_s, speed_mps ('#' lines are comments); "
                             "default: the packaged constructed example cycle")
    parser.add_argument("--grade-column", default=None, metavar="NAME",
                        help="column with the road grade: *_rad in rad, *_deg in degrees, "
                             "*_percent in %%, otherwise a fraction rise/run (e.g. grade_decimal)")
    parser.add_argument("--mass-kg", type=float, default=None, metavar="M",
                        help="vehicle test mass in kg (default 13500: curb 11500 + 2000 payload)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def main(args) -> int:
    from ..bus.fuel import evaluate_cycle, read_cycle_csv
    from ..bus.model import load_bus_model
    from ..bus.params import BusParams

    params = BusParams() if args.mass_kg is None else BusParams(mass_kg=args.mass_kg)
    path = Path(args.cycle) if args.cycle else EXAMPLE_CYCLE
    cycle = read_cycle_csv(path, args.grade_column)
    model = load_bus_model(params)
    result = evaluate_cycle(model, cycle)
    out = {"cycle": str(path), "mass_kg": params.mass_kg, **result.totals()}
    if args.json:
        json.dump(out, sys.stdout, indent=2)
        sys.stdout.write("\n")
        return 0
    l100 = out["fuel_l_per_100km"]
    print(f"cycle            {out['cycle']}")
    print(f"engine map       {out['reference_map']}  (mass {params.mass_kg:.0f} kg)")
    print(f"distance         {out['distance_km']:.3f} km in {out['duration_s']:.0f} s")
    print(f"fuel             {out['fuel_g']:.1f} g = {out['fuel_l']:.3f} L"
          + (f" = {l100:.1f} L/100 km" if l100 is not None else " (no distance: L/100 km undefined)"))
    print(f"idle fuel        {out['idle_fuel_g']:.1f} g at standstill")
    print(f"infeasible steps {out['infeasible_steps']} of {out['steps']}"
          + ("  (demand above full load: evaluated at the full-load limit)" if out["infeasible_steps"] else ""))
    return 0
