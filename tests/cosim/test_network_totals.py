"""Network totals of all vehicles (issue 19 item 3): SUMO's tripinfo read and summed
(``cosim.network``), the SUMO options they need (``cosim.sumo_command``), the stops' arrival and
departure times of a bus (``cosim.schedule``), and a short real run."""

from __future__ import annotations

import json
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.cosim import network, schedule
from sumo_eacc.cosim import sumo_command as sc

# two finished cars, one car and one bus still driving at the end (SUMO writes arrival -1)
TRIPS = [("car1", 0.0, 50.0, 50.0, 10.0, "car", 20000.0, 62000.0),
         ("car2", 10.0, 40.0, 30.0, 4.0, "car", 10000.0, 31000.0),
         ("car3", 20.0, -1.0, 100.0, 60.0, "car", 30000.0, 93000.0),
         ("bus0", 0.0, -1.0, 120.0, 40.0, "bus", 300000.0, 950000.0)]
VCLASS = {"car": "passenger", "bus": "bus"}


def _write(path, trips, without_emissions=()):
    if path.suffix == ".xml":
        lines = ["<tripinfos>"]
        for i, dep, arr, dur, loss, vt, fuel, co2 in trips:
            em = "" if i in without_emissions else f'<emissions fuel_abs="{fuel}" CO2_abs="{co2}"/>'
            lines.append(f'<tripinfo id="{i}" depart="{dep}" arrival="{arr}" duration="{dur}" timeLoss="{loss}" '
                         f'vType="{vt}" vaporized="{"end" if arr < 0 else ""}">{em}</tripinfo>')
        path.write_text("\n".join(lines + ["</tripinfos>"]))
        return
    df = pd.DataFrame.from_records(trips, columns=["tripinfo_id", "tripinfo_depart", "tripinfo_arrival",
                                                   "tripinfo_duration", "tripinfo_timeLoss", "tripinfo_vType",
                                                   "emissions_fuel_abs", "emissions_CO2_abs"])
    df.loc[df["tripinfo_id"].isin(without_emissions), ["emissions_fuel_abs", "emissions_CO2_abs"]] = np.nan
    df.to_parquet(path, index=False) if path.suffix == ".parquet" else df.to_csv(path, sep=";", index=False)


@pytest.mark.parametrize("suffix", [".xml", ".parquet", ".csv"])
def test_totals_by_hand(tmp_path, suffix):
    f = tmp_path / f"tripinfo{suffix}"
    _write(f, TRIPS)
    s = network.summarize_tripinfo(network.read_tripinfo(f), VCLASS)
    assert (s["vehicles"], s["finished"], s["unfinished"]) == (4, 2, 2)
    assert s["fuel_hbefa_g"] == pytest.approx(360.0) and s["co2_g"] == pytest.approx(1136.0)   # mg -> g
    assert s["buses_fuel_hbefa_g"] == pytest.approx(300.0) and s["nonbus_fuel_hbefa_g"] == pytest.approx(60.0)
    # the means are over the finished non-bus trips only; car3 is counted apart and in the total
    assert s["nonbus_trips"] == 2 and s["nonbus_unfinished"] == 1
    assert s["nonbus_travel_time_s_mean"] == pytest.approx(40.0)
    assert s["nonbus_time_loss_s_mean"] == pytest.approx(7.0)
    assert s["nonbus_time_loss_s_total"] == pytest.approx(74.0)
    assert s["vehicles_without_emissions"] == 0


def test_a_vehicle_without_the_emissions_device_leaves_the_fuel_unknown(tmp_path):
    f = tmp_path / "tripinfo.xml"
    _write(f, TRIPS, without_emissions=("car2",))
    s = network.summarize_tripinfo(network.read_tripinfo(f), VCLASS)
    assert s["vehicles_without_emissions"] == 1
    assert s["fuel_hbefa_g"] is None and s["co2_g"] is None   # not a silent partial sum
    assert s["nonbus_travel_time_s_mean"] == pytest.approx(40.0)


SCEN = SimpleNamespace(sumocfg=NETWORKS_DIR / "paper_corridor" / "paper_corridor.sumocfg", additional_files=(),
                       route_files=())


def _opt(argv, name):
    return argv[argv.index(f"--{name}") + 1] if f"--{name}" in argv else None


def test_sumo_options_of_the_network_totals(tmp_path):
    off = sc.build(SCEN, until_s=10, seed=1, out_dir=tmp_path)
    assert off.network_file is None and "--device.emissions.probability" not in off.argv
    on = sc.build(SCEN, until_s=10, seed=1, out_dir=tmp_path, network=True)
    assert _opt(on.argv, "device.emissions.probability") == "1"
    assert on.settings["device.emissions.probability"] == ("1", "sumo-eacc")
    assert on.network_hidden and _opt(on.argv, "tripinfo-output") == str(on.network_file)
    assert _opt(on.argv, "tripinfo-output.write-unfinished") == "true"
    assert "SUMO outputs" not in sc.describe(on)        # the hidden file is not one of the user's outputs
    kept = sc.build(SCEN, until_s=10, seed=1, out_dir=tmp_path, network=True, outputs=("tripinfo",),
                    output_format="xml")
    assert not kept.network_hidden and kept.network_file == tmp_path / "tripinfo.xml"
    assert kept.argv.count("--tripinfo-output") == 1
    mine = sc.build(SCEN, until_s=10, seed=1, out_dir=tmp_path, network=True,
                    user_args=["--device.emissions.probability", "0.5", "--tripinfo-output", "t.xml"])
    assert mine.settings["device.emissions.probability"] == ("0.5", "user")   # the user's choice wins
    assert mine.network_file is None and any("no network totals" in n for n in mine.notes)


def _bus_rows(stops_at):
    """One bus's trace rows (0.2 s): next stop id per row; served rows marked."""
    rows = []
    for k, (sid, served) in enumerate(stops_at):
        rows.append({"time_s": round(0.2 * (k + 1), 6), "stop_id": sid, "ev_stop_served": sid if served else ""})
    return pd.DataFrame(rows)


def test_stop_times_arrival_departure_dwell():
    seq = [("S1", False)] * 3 + [("S1", True)] + [("S1", False)] * 50 + [("S2", False)] * 10 + [("S2", True)] \
        + [("S2", False)] * 4
    st = schedule.stop_times(_bus_rows(seq))
    assert [s["stop_id"] for s in st] == ["S1", "S2"]
    assert st[0]["arrival_s"] == pytest.approx(0.8) and st[0]["departure_s"] == pytest.approx(11.0)
    assert st[0]["dwell_s"] == pytest.approx(10.2)
    # still dwelling at S2 when the trace ends: no departure
    assert st[1]["arrival_s"] == pytest.approx(13.0) and st[1]["departure_s"] is None and st[1]["dwell_s"] is None


def _run(*args):
    return subprocess.run([sys.executable, "-m", "sumo_eacc", "run", str(NETWORKS_DIR / "city_grid"),
                           "--controller", "sumo", "--until", "80", "--quiet", *map(str, args)],
                          capture_output=True, text=True, timeout=300)


@pytest.mark.sumo
def test_run_has_network_totals_by_default_and_they_change_nothing_else(tmp_path):
    on, off = tmp_path / "on", tmp_path / "off"
    r = _run("--out", on)
    assert r.returncode == 0, r.stderr[-2000:]
    assert _run("--out", off, "--network", "off").returncode == 0
    s = json.loads((on / "summary.json").read_text())
    net = s["network"]
    assert set(network.NETWORK_KEYS) <= set(net) and s["config"]["network_totals"] is True
    assert net["vehicles"] == net["finished"] + net["unfinished"] and net["vehicles"] > 20
    assert net["nonbus_trips"] > 0 and net["nonbus_time_loss_s_mean"] >= 0
    assert net["source"]["emission_classes"]["car"].startswith("HBEFA4/")
    # the controlled buses' HBEFA4 in tripinfo is the trace's raw HBEFA4 (SUMO's own rate, summed)
    tr = pd.read_parquet(on / "trace.parquet")
    raw = float(tr.loc[tr["role"] == "bus", "fuel_hbefa_raw_g_s"].sum()) * 0.2
    assert net["buses_fuel_hbefa_g"] == pytest.approx(raw, rel=0.01)
    assert net["fuel_hbefa_g"] > net["buses_fuel_hbefa_g"] > 0
    # the run folder keeps no tripinfo file it was not asked for
    assert not list(on.glob("*tripinfo*")) and not list(on.glob(".*tripinfo*"))
    s_off = json.loads((off / "summary.json").read_text())
    assert s_off["network"] is None and s_off["config"]["network_totals"] is False
    assert "device.emissions.probability" not in s_off["config"]["sumo_settings"]
    pd.testing.assert_frame_equal(tr, pd.read_parquet(off / "trace.parquet"))
    assert [b["stop_times"] for b in s["buses"]] == [b["stop_times"] for b in s_off["buses"]]
    assert s["buses"][0]["stop_times"][0]["stop_id"] == "L1_S1"


def test_an_empty_tripinfo_is_a_note_not_a_crash(tmp_path):
    """SUMO left a 0-byte tripinfo.parquet (tools/game/DRT_demo.sumocfg, no trip ended): the run
    crashed in pyarrow. Now the run keeps its results, network is null and a note says why."""
    f = tmp_path / ".network-tripinfo.parquet"
    f.write_bytes(b"")
    notes: list[str] = []
    assert network.network_summary(f, {}, {}, notes) is None
    assert len(notes) == 1 and "empty or unreadable" in notes[0]
    assert network.network_summary(tmp_path / "none.parquet", {}, {}, notes) is None and len(notes) == 1
