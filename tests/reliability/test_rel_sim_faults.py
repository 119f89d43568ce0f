"""Simulator and solver faults inside real libsumo runs (one subprocess per run, see sim_faults.py):
no crash, each event logged in the notes and counted in the summary (``events``), and safety
kept: zero collisions, zero red-light violations."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import cli_proc

HERE = Path(__file__).resolve().parent
pytestmark = pytest.mark.sumo


def _faults(spec: dict, timeout: float = 240) -> dict:
    r = subprocess.run([sys.executable, str(HERE / "sim_faults.py"), json.dumps(spec)], capture_output=True,
                       text=True, timeout=timeout)
    assert r.returncode == 0, r.stderr[-3000:]
    return json.loads(r.stdout.strip().splitlines()[-1])


def _safe(s: dict) -> None:
    assert s["collisions"] == 0, s["collisions"]
    assert s["red_light_violations"] == 0
    for b in s["buses"]:
        assert b["collisions"] == 0 and b["red_light_violations"] == 0


def test_vehicles_cut_in_vanish_teleport_and_the_bus_removed():
    """A car cuts in between bus and lead (vehicle.add + moveTo), is removed, the lead is removed,
    the bus is moved 30 m ahead (a teleport) and finally removed (vehicle.remove)."""
    r = _faults({"faults": [["cut_in", 135], ["remove", "cutter", 150], ["remove", "lead", 160],
                            ["jump", "bus", 165, 30], ["remove", "bus", 175]], "until": 180})
    assert len(r["done"]) == 5, r["done"]                       # every fault really happened
    s = r["summary"]
    _safe(s)
    ev = s["events"]
    from sumo_eacc.config import data_dir

    # with the data directory the lead replays the Denver cycle and stands right ahead at 160 s
    # (its removal is a second leader loss); without it SUMO drives the lead far out of range
    lost = 2 if data_dir(required=False) is not None else 1
    assert ev["cut_ins"] >= 1 and ev["leader_lost"] >= lost and ev["teleports"] >= 1 and ev["bus_removed"] == 1, ev
    assert (ev["bus_removed"], ev["cut_ins"], ev["leader_lost"], ev["teleports"]) == \
        (s["vanished"], s["cut_ins"], s["leader_vanished"], s["teleports"])
    assert "cutter" in r["leaders"]
    notes = " | ".join(r["notes"])
    for needle in ("cut in", "leader vanished", "teleported", "bus vanished at t=175.0 s"):
        assert needle in notes, notes
    assert r["t_end"] == pytest.approx(174.8)                   # the run ended with its bus, cleanly


def test_green_ended_early_is_stopped_for_or_passed_in_the_dilemma_zone():
    """Fixed-time TS1's green is cut at ~67 m (the bus could stop: it must, and before the line);
    TS3 is switched to an actuated program once it is the next light, and its green ends early at
    ~34 m at 13.9 m/s (dilemma zone: it may pass, not a violation). Before the supervisor
    accounted for SUMO's ballistic update the bus crossed TS1 on red here."""
    r = _faults({"faults": [["remove", "lead", 5], ["tls_early", "TS1", 70], ["tls_actuated", "TS3", 0, 500],
                            ["tls_early", "TS3", 35]], "until": 200})
    assert set(r["done"]) == {"0", "1", "2", "3"}, r["done"]
    s = r["summary"]
    _safe(s)
    # TS1's cut and TS3's switch to the actuated program; an actuated green ending early is normal
    assert s["events"]["program_changes"] == 2 and s["events"]["leader_lost"] == 1, s["events"]
    assert sum("program/timing changed" in n for n in r["notes"]) == 2
    # the P-follower would not stop at TS1: the supervisor (or SUMO's own red-light braking, if the
    # speed mode keeps it) did, and every intervention is on record
    assert r["supervisor"].get("red", 0) > 0 or s["sumo_overrides"] > 0


def test_program_switch_and_a_crashing_solver_with_the_real_mpc():
    """The real HMPC-EACC, every 7th CVXPY solve raising inside the solver; TS1 switched to its
    'off' program and back while the bus approaches it."""
    r = _faults({"controller": "hmpc", "flaky": 7, "until": 16,
                 "faults": [["remove", "lead", 5], ["tls_program", "TS1", 9, "off"], ["tls_program", "TS1", 12, "0"]]})
    s = r["summary"]
    _safe(s)
    fb = s["fallbacks"]
    assert fb["total"] >= 5 and fb["total"] == sum(fb["by_level"].values()), fb
    assert s["events"]["program_changes"] == 2 and s["events"]["leader_lost"] == 1


@pytest.mark.parametrize("until", [pytest.param(145, id="fast"), pytest.param(260, id="full", marks=pytest.mark.slow)])
def test_one_ms_time_limit_on_the_corridor(tmp_path, until):
    """--solver-time-limit-ms 1 (the lead stands until ~129 s, then stop-and-go; the full variant
    follows it for 130 s): the run finishes, safely, and the summary counts fallbacks by level."""
    out = tmp_path / "tl1"
    r = cli_proc("run", "paper_corridor", "--solver-time-limit-ms", "1", "--until", str(until), "--out", out,
                 "--quiet", timeout=600)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-3000:]
    s = json.loads((out / "summary.json").read_text())
    _safe(s)
    fb = s["fallbacks"]
    assert set(fb["by_level"]) == {"1", "2", "3"} and fb["total"] == sum(fb["by_level"].values())
    assert s["config"]["solver_time_limit_ms"] == 1.0
    assert s["trip_time_s"] >= until - 10 and s["distance_km"] > (0.2 if until > 200 else 0.01)   # it drove
    print("1 ms time limit: fallbacks", fb, "events", s["events"])
