"""The paper's figures from the runs' traces: Fig. 3 (engine map), Fig. 6 (following), Fig. 7a/b
(space-time diagram with the lights, fuel rate) for Table II at N = 8 and 15 and for the SPaT
corridor, and the corridor speeds."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..runs import RunSpec
from .plan import CORRIDOR, SPAT_CORRIDOR

#: the corridor figures: (file suffix, scenario, {label: run name}, title)
CORRIDOR_FIGURES = (
    ("n8", CORRIDOR, {"HMPC-EACC": "t2_hmpc_n8", "baseline": "t2_baseline_n8"}, "paper_corridor, N=8"),
    ("n15", CORRIDOR, {"HMPC-EACC": "t2_hmpc_n15", "baseline": "t2_baseline_n15"}, "paper_corridor, N=15"),
    ("spat_n8", SPAT_CORRIDOR, {"HMPC-EACC": "spat_hmpc_n8", "HMPC-EACC, current phase only": "spat_hmpc_n8_nospat",
                                "baseline": "spat_baseline_n8"},
     "paper_corridor_spat (lead obeys the lights), N=8"),
)

CAPTIONS = {
    "fig3_engine_map.png": "Fig. 3 — scaled engine BSFC map (left) and the four gear regions in the (v, F_t) plane (right).",
    "fig6_following.png": "Fig. 6 — vehicle following: speeds, gap with the d_s/d_c band, traction force, engine state.",
    "fig7a_space_time_n8.png": "Fig. 7a — space-time diagram, N = 8 (phases from the fixed-time programs of the net file).",
    "fig7b_fuel_rate_n8.png": "Fig. 7b — fuel mass flow rate and cumulative fuel, N = 8.",
    "fig7a_space_time_n15.png": "Fig. 7a at N = 15.",
    "fig7b_fuel_rate_n15.png": "Fig. 7b at N = 15.",
    "speed_corridor_n8.png": "Corridor speeds, N = 8.",
    "speed_corridor_n15.png": "Corridor speeds, N = 15.",
    "fig7a_space_time_spat_n8.png": "Fig. 7a on the SPaT corridor (lead obeys the lights and is lost at BS2), N = 8: "
                                    "HMPC-EACC with the full SPaT and with the current phase only, baseline.",
    "fig7b_fuel_rate_spat_n8.png": "Fig. 7b on the SPaT corridor, N = 8.",
    "speed_corridor_spat_n8.png": "SPaT corridor speeds, N = 8.",
}


def _lead_crossings(lead, lights) -> list[dict]:
    """When the lead crossed each light and the light's state then."""
    out = []
    lp, lt = lead["route_pos_m"].to_numpy(float), lead["time_s"].to_numpy(float)
    for ls in lights:
        i = int(np.searchsorted(lp, ls.position_m))
        if 0 < i < len(lp):
            tc = float(lt[i])
            cls = next((c for a, b, c in ls.intervals if a <= tc < b), "?")
            out.append({"tls": ls.tls_id, "time_s": tc, "state": cls})
    return out


def _corridor_figures(key: str, scenario: str, labels: dict, title: str, traces: dict, out: Path, dnote: str):
    """Fig. 7a/7b and the speeds of one corridor comparison: (files, notes, lead crossings)."""
    from ...scenario import load_scenario
    from .. import plots

    series = {lab: plots.vehicle_trace(traces[name]) for lab, name in labels.items() if traces.get(name) is not None}
    if not series:
        return [], [], []
    sc = load_scenario(scenario)
    src = next(traces[name] for name in labels.values() if traces.get(name) is not None)
    lead = plots.vehicle_trace(src, "lead") if (src["role"] == "lead").any() else None
    first = next(iter(series.values()))
    t0 = min(float(x["time_s"].min()) for x in series.values())
    t1 = max(float(x["time_s"].max()) for x in series.values())
    lights = plots.light_schedules(first, sc.net_file, sc.additional_files, t0, t1)
    stops = plots.bus_stop_marks(first, sc.additional_files)
    crossings = _lead_crossings(lead, lights) if lead is not None else []
    reach = max(float(x["route_pos_m"].max()) for x in series.values())
    reached = [ls.tls_id for ls in lights if ls.position_m < reach - 5.0]
    zoom = [z for z in ("TS3", "TS5") if z in reached] or reached[-2:]
    st = dict(series)
    if lead is not None:
        st["lead (preceding vehicle)"] = lead
    r = plots.plot_space_time(st, lights, stops, out / f"fig7a_space_time_{key}.png", zoom=zoom,
                              title=plots._title(f"Fig. 7a: {title}: " + " vs ".join(series)
                                                 + ", lights TS1/TS3/TS5, bus stops BS2/BS4/BS6", dnote))
    files = [r.path.name]
    files.append(plots.plot_fuel_rate(series, out / f"fig7b_fuel_rate_{key}.png",
                                      title=plots._title(f"Fig. 7b: fuel mass flow, {title}", dnote)).path.name)
    files.append(plots.plot_speed(st, out / f"speed_corridor_{key}.png", title=f"{title}: speed").path.name)
    return files, list(r.notes), crossings


def make_figures(specs: list[RunSpec], outcomes: dict, traces: dict, out: Path) -> tuple[list[str], list[str], list[dict]]:
    """Every figure into ``out``: (file names, notes, the lead's light crossings of Table II N = 8)."""
    from ...mpc.settings import MPCSettings
    from .. import plots

    figs, notes, crossings = [], [], []
    s = MPCSettings()
    # what the runs really used without the reference data (built-in map, a SUMO car as lead)
    dnote = next((n for n in (plots.data_note(o.summary) for o in outcomes.values() if o.summary) if n), "")
    try:
        figs.append(plots.plot_engine_map(out / "fig3_engine_map.png").path.name)
    except Exception as exc:  # noqa: BLE001 - a figure must not lose the tables
        notes.append(f"Fig. 3 not drawn: {exc}")
    hosts, lead = {}, None
    for pred, label in (("ftmpc", "HMPC-EACC (FTMPC)"), ("pmpc", "HMPC-EACC (PMPC)")):
        tr = traces.get(f"t1_{pred}_n8")
        if tr is not None:
            hosts[label] = plots.vehicle_trace(tr)
            if lead is None and (tr["role"] == "lead").any():
                lead = plots.vehicle_trace(tr, "lead")
    if hosts:
        who = "(Denver bus cycle replay)" if "lead:" not in dnote else "(a SUMO car)"
        figs.append(plots.plot_following(hosts, lead, out / "fig6_following.png", d_max_m=s.d_max_m, h_c_s=s.h_c_s,
                                         title=plots._title("Fig. 6: HMPC-EACC (N=8) following the preceding "
                                                            f"vehicle {who}, following_straight", dnote)).path.name)
    for key, scenario, labels, title in CORRIDOR_FIGURES:
        try:
            f, n, c = _corridor_figures(key, scenario, labels, title, traces, out, dnote)
        except Exception as exc:  # noqa: BLE001 - a figure must not lose the tables
            notes.append(f"{title}: figures not drawn: {exc}")
            continue
        figs += f
        notes += n
        if key == "n8":
            crossings = c
    return figs, notes, crossings
