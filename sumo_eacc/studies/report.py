"""Aggregate a sweep folder into ``report.md`` and PNG plots.

``build_report(out_dir) -> dict[name, Path]`` reads ``DIR/results.parquet`` (or ``.csv``) and
``DIR/study.json`` and writes, each atomically:

* ``report.md`` — overview, savings per scenario × controller/horizon, route completion and
  stalls, safety counts, solve times and wall cost, the runs without savings (a run that did not
  complete its route, or whose reference did not, has none: ``studies.savings``) with the reason,
  the failed runs with their error;
* ``report_savings.png`` — savings vs the reference controller: box + jittered points per
  controller/horizon, one panel per scenario (only when the study has a reference);
* ``report_fuel_time.png`` — fuel vs trip time, one panel per scenario, colour = controller/horizon;
* *Network effects* — the network totals of all vehicles (SUMO's tripinfo) per group and, against
  the reference, the paired differences (one pair per seed and other setting) of the non-bus travel
  time, time loss and the network fuel with a 95 % Student-t interval (``studies.network``): does
  eco-driving the buses cost other traffic anything; *Schedule adherence* — arrival delays at the
  stops against the ``sumo`` peer's same bus.

Groups are ``controller`` plus ``N=<horizon>`` for MPC controllers (``N=default`` when the grid
left the horizon to the scenario); every other grid column varies inside a group.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from .registry import MPC_CONTROLLERS, PEERS  # the one registry of controller names
from ..errors import InputError
from ..provenance import atomic_write, versions_line
from .network import DELTA_KEYS, t_interval, verdict
from .sweep.results import read_results

FIG_DPI = 130


def _group(row) -> str:
    c = row["controller"]
    if c in PEERS:
        return c
    h = row.get("horizon")
    try:
        return f"{c} N={int(h)}"
    except (TypeError, ValueError):
        return f"{c} N=default"


def _order(groups) -> list[str]:
    rank = {**{p: i for i, p in enumerate(PEERS)}, **{c: len(PEERS) + i for i, c in enumerate(reversed(MPC_CONTROLLERS))}}

    def key(g: str):
        name, _, n = g.partition(" N=")
        return (rank.get(name, 9), name, int(n) if n.isdigit() else -1)
    return sorted(set(groups), key=key)


def _fmt(v, nd=1) -> str:
    if v is None:
        return "–"
    try:
        f = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(f):
        return "–"
    if f == int(f) and abs(f) < 1e12 and nd == 0:
        return str(int(f))
    return f"{f:.{nd}f}"


def _truthy(x) -> bool | None:
    """A route_completed cell (bool, or its text after a CSV round trip); None when unknown."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return None
    if isinstance(x, str):
        return {"true": True, "1": True, "1.0": True, "false": False, "0": False, "0.0": False}.get(x.strip().lower())
    return bool(x)


def _md_table(header: list[str], rows: list[list]) -> str:
    def cell(x) -> str:
        return str(x).replace("|", "\\|").replace("\n", " ")
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(cell(x) for x in r) + " |" for r in rows]
    return "\n".join(out)


def save_figure(fig, path: Path) -> None:
    """A report figure as PNG, atomically (``provenance.atomic_write``)."""
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=FIG_DPI, bbox_inches="tight"))


def _scen_label(s: str) -> str:
    return Path(str(s)).name or str(s)


def _panels(n: int):
    import matplotlib.pyplot as plt

    cols = min(n, 3)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols + 0.6, 4.3 * rows), squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n]


def _colors(groups: list[str]) -> dict:
    import matplotlib

    cmap = matplotlib.colormaps["tab10"]
    return {g: cmap(i % 10) for i, g in enumerate(groups)}


def plot_savings(df, reference: str, path: Path) -> bool:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    d = df[(df["status"] == "ok") & df["savings_pct"].notna() & (df["controller"] != reference)]
    if d.empty:
        return False
    groups = _order(d["group"])
    colors = _colors(groups)
    scenarios = list(dict.fromkeys(d["scenario"]))
    fig, axes = _panels(len(scenarios))
    rng = np.random.default_rng(0)
    for ax, scen in zip(axes, scenarios):
        ds = d[d["scenario"] == scen]
        present = [g for g in groups if (ds["group"] == g).any()]
        data = [ds.loc[ds["group"] == g, "savings_pct"].to_numpy(float) for g in present]
        pos = np.arange(1, len(present) + 1)
        bp = ax.boxplot(data, positions=pos, widths=0.55, patch_artist=True, showfliers=False,
                        medianprops={"color": "black", "linewidth": 1.6})
        for patch, g in zip(bp["boxes"], present):
            patch.set_facecolor(colors[g])
            patch.set_alpha(0.35)
        for p, g, vals in zip(pos, present, data):
            ax.scatter(p + rng.uniform(-0.16, 0.16, len(vals)), vals, s=26, color=colors[g],
                       edgecolor="black", linewidth=0.5, zorder=3)
            ax.annotate(f"n={len(vals)}", (p, 1.0), xycoords=("data", "axes fraction"), ha="center",
                        va="bottom", fontsize=9, color="0.3")
        ax.axhline(0.0, color="0.4", linewidth=1, linestyle="--")
        ax.set_xticks(pos, present, rotation=20 if len(present) > 3 else 0, ha="right" if len(present) > 3 else "center")
        ax.set_title(_scen_label(scen), fontsize=12, pad=16)
        ax.set_ylabel(f"fuel savings vs {reference} [%] (per km)", fontsize=11)
        ax.grid(axis="y", alpha=0.3)
        ax.tick_params(labelsize=10)
    fig.suptitle("Fuel savings per controller and horizon", fontsize=13)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return True


def plot_fuel_time(df, path: Path) -> bool:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = df[(df["status"] == "ok") & df["fuel_g"].notna() & df["trip_time_s"].notna()]
    if d.empty:
        return False
    groups = _order(d["group"])
    colors = _colors(groups)
    markers = "osD^vP*X"
    scenarios = list(dict.fromkeys(d["scenario"]))
    fig, axes = _panels(len(scenarios))
    for ax, scen in zip(axes, scenarios):
        ds = d[d["scenario"] == scen]
        for i, g in enumerate(groups):
            dg = ds[ds["group"] == g]
            if dg.empty:
                continue
            ax.scatter(dg["trip_time_s"], dg["fuel_g"], s=40, color=colors[g], marker=markers[i % len(markers)],
                       edgecolor="black", linewidth=0.5, label=f"{g} ({len(dg)})", alpha=0.9)
        ax.set_title(_scen_label(scen), fontsize=12)
        ax.set_xlabel("trip time [s] (longest bus; capped by until_s)", fontsize=11)
        ax.set_ylabel("fuel [g] (all controlled buses)", fontsize=11)
        ax.grid(alpha=0.3)
        ax.tick_params(labelsize=10)
        ax.legend(fontsize=9, loc="best", framealpha=0.85)
    fig.suptitle("Fuel vs trip time (each point = one run)", fontsize=13)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return True


def _stats(vals) -> str:
    import numpy as np

    v = np.asarray([x for x in vals if x is not None and not (isinstance(x, float) and math.isnan(x))], float)
    if not len(v):
        return "–"
    if len(v) == 1:
        return f"{v[0]:.1f}"
    return f"{v.mean():.1f} ± {v.std(ddof=1):.1f} [{v.min():.1f}, {v.max():.1f}]"


def _header(df, info: dict, out_dir: Path) -> list[str]:
    """Title, the study, its versions and the last session's throughput."""
    study = info.get("study", {})
    reference = study.get("reference")
    lines = [f"# Study report: {study.get('name', out_dir.name)}", ""]
    if study.get("description"):
        lines += [study["description"], ""]
    counts = df["status"].value_counts().to_dict()
    lines += [f"- folder: `{out_dir.resolve()}`",
              f"- study file: `{study.get('path', '?')}` (sha256 {str(study.get('sha256', ''))[:12]})",
              f"- runs: {len(df)} — ok {counts.get('ok', 0)}, failed {counts.get('failed', 0)}, "
              f"pending {counts.get('pending', 0)}",
              f"- reference for savings: {reference or 'none'} (savings = 1 − fuel/fuel_ref per km, "
              "same other settings, only between runs whose every bus completed its route)"]
    dnotes = sorted({str(n) for n in df.get("data_note", []) if isinstance(n, str) and n})
    if dnotes:   # runs made without the data folder say what they really used
        lines.append(f"- **reference data missing**: {'; '.join(dnotes)} (set SUMO_EACC_DATA or provide "
                     "../shared/data)")
    grid = study.get("grid") or {}
    if grid:
        lines.append("- grid: " + "; ".join(f"{k} = {v}" for k, v in grid.items()))
    if study.get("until_s"):
        lines.append(f"- until_s cap: {study['until_s']:g} s")
    v = info.get("versions") or {}
    if v:
        lines.append(f"- versions: {versions_line(v)}")
    sess = [s for s in info.get("sessions", []) if s.get("finished_unix")]
    if sess and sess[-1].get("runs_per_hour"):
        s = sess[-1]
        lines.append(f"- last session: {s.get('backend')}, {s.get('ok', 0) + s.get('failed', 0)} runs in "
                     f"{s.get('wall_s', 0):.0f} s = {s['runs_per_hour']:.0f} runs/h, "
                     f"{_fmt(s.get('sim_s_per_wall_s'), 2)} simulated s per wall s")
    lines.append("")
    return lines


def _figures(df, reference, out_dir: Path, files: dict) -> list[str]:
    """The savings and fuel-vs-time figures (a stale savings figure removed)."""
    lines: list[str] = []
    if plot_savings(df, reference, out_dir / "report_savings.png") if reference else False:
        files["report_savings.png"] = out_dir / "report_savings.png"
        lines += ["## Fuel savings", "", "![savings](report_savings.png)", ""]
    else:
        if (out_dir / "report_savings.png").exists():   # a stale plot of an earlier report
            (out_dir / "report_savings.png").unlink()
        if reference:
            lines += ["## Fuel savings", "", "None: no run was compared with a complete reference run "
                      "(see *Runs without savings*).", ""]
    if plot_fuel_time(df, out_dir / "report_fuel_time.png"):
        files["report_fuel_time.png"] = out_dir / "report_fuel_time.png"
        lines += ["## Fuel vs trip time", "", "![fuel vs trip time](report_fuel_time.png)", ""]
    return lines


def _fuel_tables(ok, groups) -> list[str]:
    lines: list[str] = []
    rows = []
    for scen in dict.fromkeys(ok["scenario"]):
        for g in groups:
            d = ok[(ok["scenario"] == scen) & (ok["group"] == g)]
            if d.empty:
                continue
            rows.append([_scen_label(scen), g, len(d), _fmt(d["fuel_g"].mean()),
                         _fmt(d["fuel_l_per_100km"].mean()), _fmt(d["distance_km"].mean(), 3),
                         _fmt(d["trip_time_s"].mean()), _stats(d["savings_pct"].tolist())])
    lines += ["## Fuel and trip time (means over the runs of a group)", "",
              _md_table(["scenario", "controller", "runs", "fuel [g]", "fuel [L/100km]", "distance [km]",
                         "trip time [s]", "savings [%] mean ± sd [min, max]"], rows), ""]
    parts = [c for c in ("savings_standstill_pp", "savings_glide_pp", "savings_coast_pp", "savings_profile_pp",
                         "savings_restart_pp") if c in ok]
    dec_rows = []
    for scen in dict.fromkeys(ok["scenario"]):
        for g in groups:
            d = ok[(ok["scenario"] == scen) & (ok["group"] == g)]
            if parts and not d.empty and d[parts].notna().all(axis=1).any():
                dd = d[d[parts].notna().all(axis=1)]
                dec_rows.append([_scen_label(scen), g, len(dd)] + [_fmt(dd[c].mean(), 2) for c in parts]
                                + [_fmt(dd["savings_pct"].mean(), 2)])
    if dec_rows:
        lines += ["## Where the savings come from (percentage points of the reference's fuel, means)", "",
                  "Parts of `studies.savings.decompose` under the runs' one fuel accounting; they sum to "
                  "the saving.", "",
                  _md_table(["scenario", "controller", "runs", "standstill engine off", "glide",
                             "coast to stop", "speed profile", "restarts", "savings [%]"], dec_rows), ""]
    return lines


def _liveness_table(ok, groups) -> list[str]:
    import pandas as pd

    if "route_completed" not in ok:
        return []
    lines: list[str] = []
    live = []
    for g in groups:
        d = ok[ok["group"] == g]
        done = d["route_completed"].map(_truthy)
        frac = pd.to_numeric(d.get("route_fraction"), errors="coerce") if "route_fraction" in d else None
        stalled = pd.to_numeric(d.get("stalled_s"), errors="coerce") if "stalled_s" in d else None
        live.append([g, len(d), int((done == True).sum()),  # noqa: E712
                     _fmt(frac.min() * 100 if frac is not None and frac.notna().any() else None),
                     _fmt(stalled.sum() if stalled is not None else None),
                     int((stalled > 0).sum()) if stalled is not None else "–"])
    lines += ["## Route completion and stalls", "",
              "A run is complete when every bus arrived at the end of its route; stalled = time standing "
              "still with nothing to wait for (docs/outputs.md).", "",
              _md_table(["controller", "runs", "complete", "min route covered [%]", "stalled [s] (sum)",
                         "runs with a stall"], live), ""]
    return lines


def _safety_table(ok, groups) -> list[str]:
    lines: list[str] = []
    rows = []
    for g in groups:
        d = ok[ok["group"] == g]
        ev = (d[["collisions", "red_light_violations", "bus_stops_missed"]].fillna(0).sum(axis=1) > 0).sum()
        rows.append([g, len(d), _fmt(d["collisions"].sum(), 0), _fmt(d["red_light_violations"].sum(), 0),
                     _fmt(d["bus_stops_missed"].sum(), 0), _fmt(d["emergency_brakes"].sum(), 0),
                     _fmt(d["min_gap_margin_m"].min(), 2), int(ev)])
    lines += ["## Safety (sums over runs)", "",
              _md_table(["controller", "runs", "collisions", "red-light violations", "stops missed",
                         "supervisor clamps", "min gap margin [m]", "runs with an event"], rows), ""]
    return lines


def _solve_table(ok, groups) -> list[str]:
    lines: list[str] = []
    rows = []
    for g in groups:
        d = ok[ok["group"] == g]
        for solver in dict.fromkeys(d["solver"].fillna("default")):
            ds = d[d["solver"].fillna("default") == solver]
            sim, wall = ds["sim_s"].sum(), ds["wall_s"].sum()
            rows.append([g, solver if g not in PEERS else "–", len(ds),
                         _fmt(ds["solve_ms_median"].median()), _fmt(ds["solve_ms_p95"].max()),
                         _fmt(ds["fallbacks"].sum(), 0), _fmt(ds["wall_s"].mean()),
                         _fmt(sim / wall if wall else None, 2)])
    lines += ["## Solve time and cost", "",
              "solve ms: median over runs of the per-run median; p95: the worst per-run p95. "
              "wall = whole run process (start-up, SUMO, controller, writing).", "",
              _md_table(["controller", "solver", "runs", "solve ms median", "solve ms p95 (max)",
                         "fallback steps", "wall s per run", "sim s per wall s"], rows), ""]
    return lines


def _ci_cell(ci: dict, nd: int = 1) -> str:
    if ci["mean"] is None:
        return "–"
    if ci["lo"] is None:
        return f"{ci['mean']:+.{nd}f} (n={ci['n']})"
    return f"{ci['mean']:+.{nd}f} [{ci['lo']:+.{nd}f}, {ci['hi']:+.{nd}f}] (n={ci['n']})"


def _network_tables(ok, groups, reference) -> list[str]:
    """Network totals per group; paired differences against the reference with a t-interval;
    schedule delays against the sumo peer (``studies.network``)."""
    if "network.vehicles" not in ok or ok["network.vehicles"].isna().all():
        return []
    num = lambda d, c: d[c].astype("float64") if c in d else None  # noqa: E731
    rows, deltas, sched = [], [], []
    for scen in dict.fromkeys(ok["scenario"]):
        for g in groups:
            d = ok[(ok["scenario"] == scen) & (ok["group"] == g)]
            if d.empty:
                continue
            rows.append([_scen_label(scen), g, len(d)] + [_fmt(num(d, f"network.{k}").mean(), nd) for k, nd in (
                ("vehicles", 1), ("unfinished", 1), ("fuel_hbefa_g", 1), ("nonbus_trips", 1), ("nonbus_unfinished", 1),
                ("nonbus_travel_time_s_mean", 1), ("nonbus_time_loss_s_mean", 1), ("nonbus_time_loss_s_total", 0))])
            if reference and (d["controller"] != reference).all():
                cis = [t_interval(num(d, f"delta.network.{k}").tolist()) for k, _ in DELTA_KEYS]
                if any(ci["n"] for ci in cis):
                    deltas.append([_scen_label(scen), g] + [_ci_cell(ci) for ci in cis]
                                  + [verdict(ci) for ci in cis[:3]])
            if "schedule_delay_s_mean" in d and d["schedule_delay_s_mean"].notna().any() and (d["controller"] != "sumo").all():
                ci = t_interval(num(d, "schedule_delay_s_mean").tolist())
                sched.append([_scen_label(scen), g, ci["n"], _ci_cell(ci), _fmt(num(d, "schedule_delay_s_max").max()),
                              _fmt(num(d, "schedule_stops_matched").sum(), 0)])
    lines = ["## Network effects (all vehicles, SUMO's tripinfo)", "",
             "Every vehicle's trip as SUMO reports it, the same for every controller: HBEFA4 fuel of the emissions "
             "device (the controlled buses as SUMO sees them, without the engine model's engine-off accounting), "
             "travel time and SUMO's time loss of the non-bus trips that finished before the end (means); the "
             "unfinished ones are counted apart and their time loss up to the end is in the all-vehicles total "
             "(docs/outputs.md). Means over the runs of a group.", "",
             _md_table(["scenario", "controller", "runs", "vehicles", "still driving at end", "network fuel HBEFA4 [g]",
                        "non-bus trips finished", "non-bus unfinished", "non-bus travel time [s]",
                        "non-bus time loss [s]", "non-bus time loss, all [veh·s]"], rows), ""]
    if deltas:
        lines += [f"### Does eco-driving the buses cost other traffic anything? (against {reference}, paired)", "",
                  f"Each run minus the {reference} run with the same seed and other settings; mean [95 % two-sided "
                  "Student-t interval, mean ± t(0.975, n−1)·sd/√n] over the pairs. Positive = more than "
                  f"{reference}. The means over finished trips compare different sets of vehicles when the "
                  "runs finish different trips; the all-vehicles time loss (finished and unfinished, up to the "
                  "end) does not. The last three columns say what the interval of each non-bus delay says.", "",
                  _md_table(["scenario", "controller"] + [f"Δ {label}" for _, label in DELTA_KEYS]
                            + ["travel time", "time loss", "time loss, all vehicles"], deltas), ""]
    if sched:
        lines += ["## Schedule adherence (against the sumo peer's same bus)", "",
                  "Arrival at each stop served minus the `sumo` run's same bus at the same stop, same seed and "
                  "settings (positive = later); per run the mean over its matched stops, then mean [95 % "
                  "Student-t interval] over the runs; max = the largest single delay.", "",
                  _md_table(["scenario", "controller", "runs", "mean delay [s]", "max delay [s]", "stops matched"],
                            sched), ""]
    return lines


def _problems(df, ok, reference) -> list[str]:
    """Runs without savings, failed and pending runs."""
    lines: list[str] = []
    if reference and "savings_note" in df:
        nos = ok[ok["savings_note"].notna() & (ok["savings_note"].astype(str) != "")]
        if len(nos):
            rows = [[r["run_id"], _scen_label(r["scenario"]), r["group"], str(r["savings_note"])[:300]]
                    for _, r in nos.head(50).iterrows()]
            lines += ["## Runs without savings", "",
                      f"{len(nos)} run(s) have no savings (only runs whose every bus completed its route are "
                      "compared, and only against a complete reference run)"
                      + ("; the first 50 are listed" if len(nos) > 50 else "") + ".", "",
                      _md_table(["run_id", "scenario", "controller", "why"], rows), ""]
    failed = df[df["status"] == "failed"]
    lines += ["## Failed runs", ""]
    if failed.empty:
        lines += ["None.", ""]
    else:
        rows = [[r["run_id"], _scen_label(r["scenario"]), r["group"], str(r.get("error") or "")[:300]]
                for _, r in failed.iterrows()]
        lines += [f"{len(failed)} run(s) failed; the next `sumo-eacc sweep` of the same study retries them "
                  "(details in `runs/<run_id>/failed.json` and `log.txt`).", "",
                  _md_table(["run_id", "scenario", "controller", "error"], rows), ""]
    pending = df[df["status"] == "pending"]
    if len(pending):
        lines += [f"{len(pending)} run(s) not run yet (interrupted sweep): rerun the same sweep command.", ""]
    return lines


def build_report(out_dir) -> dict[str, Path]:
    """``report.md`` and the figures of a sweep folder; returns {name: path}."""
    out_dir = Path(out_dir)
    if not out_dir.is_dir():
        raise InputError(f"not a sweep folder: {out_dir}")
    df = read_results(out_dir)
    if df.empty:
        raise InputError(f"{out_dir}: the results table has no rows")
    missing = {"run_id", "status", "scenario", "controller"} - set(df.columns)
    if missing:
        raise InputError(f"{out_dir}: results table lacks column(s) {', '.join(sorted(missing))}")
    try:
        info = json.loads((out_dir / "study.json").read_text())
    except (OSError, ValueError):
        info = {}
    reference = info.get("study", {}).get("reference")
    df = df.copy()
    df["group"] = [_group(r) for _, r in df.iterrows()]
    ok = df[df["status"] == "ok"]
    files: dict[str, Path] = {}
    lines = _header(df, info, out_dir) + _figures(df, reference, out_dir, files)
    if len(ok):
        groups = _order(ok["group"])
        lines += _fuel_tables(ok, groups) + _liveness_table(ok, groups) + _safety_table(ok, groups)
        lines += _network_tables(ok, groups, reference) + _solve_table(ok, groups)
    lines += _problems(df, ok, reference)
    path = out_dir / "report.md"
    atomic_write(path, "\n".join(lines))
    files["report.md"] = path
    return files
