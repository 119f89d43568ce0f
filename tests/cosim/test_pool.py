"""``--workers``: controllers solved in worker processes (``cosim.pool``) give the same numbers as
in process; a controller's error in a worker is the driver's counted safe fallback; a worker
that dies stops the run with one line and writes nothing. Each SUMO run in its own subprocess."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from sumo_eacc.errors import InputError

HERE = Path(__file__).resolve().parent
REPO = HERE.parent.parent
pytestmark = pytest.mark.sumo


def _py(code: str, timeout: float = 240) -> dict:
    code = f"import sys, json\nsys.path.insert(0, {str(HERE)!r})\nsys.path.insert(0, {str(REPO / 'tools')!r})\n" + code
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, cwd=REPO)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def fleet3(tmp_path_factory) -> Path:
    """city_grid with 3 buses: bus0 of line L1 at 0 s, bus1 and bus2 on rings of blocks from 1 and 2 s
    (tools/fleet_scaling.py's variant)."""
    sys.path.insert(0, str(REPO / "tools"))
    try:
        import fleet_scaling
    finally:
        sys.path.pop(0)
    return fleet_scaling.city_grid_variant(3, tmp_path_factory.mktemp("pool") / "city_grid_3")


def _without_timing(summary: dict) -> dict:
    """The summary without the wall times (solve_ms) and the keys that name the run's options and
    its output folder (the SUMO command writes the network totals' tripinfo there)."""
    s = json.loads(json.dumps(summary))
    s.pop("solve_ms", None)
    for b in s.get("buses") or []:
        b.pop("solve_ms", None)
    for k in ("workers", "command", "sumo_command"):
        s["config"].pop(k, None)
    return s


RUN_HMPC = """
from pathlib import Path
import pandas as pd
from sumo_eacc.studies.runner import RunRequest, run_one
r = run_one(RunRequest(scenario={scen!r}, controller="hmpc", buses="all", until_s=20, workers={k},
                       out_dir=Path({out!r})))
print(json.dumps({{"summary": r.summary, "files": sorted(r.sim.files)}}))
"""


def test_workers_change_no_number(fleet3, tmp_path):
    """hmpc, 3 buses controlled at once (bus0/bus2 in worker 0, bus1 in worker 1): the trace (every
    column but the wall time solve_ms) and the summary are identical with --workers 0 and 2."""
    import pandas as pd

    runs = {k: _py(RUN_HMPC.format(scen=str(fleet3), k=k, out=str(tmp_path / f"w{k}"))) for k in (0, 2)}
    s0, s2 = runs[0]["summary"], runs[2]["summary"]
    assert s0["config"]["workers"] == 0 and s2["config"]["workers"] == 2   # recorded in provenance
    assert s0["n_buses"] == 3 and s0["fallbacks"]["total"] == 0
    assert _without_timing(s0) == _without_timing(s2)
    t0, t2 = (pd.read_parquet(tmp_path / f"w{k}" / "trace.parquet") for k in (0, 2))
    assert t0["vehicle_id"].nunique() == 3 and len(t0) > 200
    cols = [c for c in t0.columns if c != "solve_ms"]
    pd.testing.assert_frame_equal(t0[cols], t2[cols], check_exact=True)


RUN_FOLLOWER = """
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
from pool_controllers import FollowerFactory
sc = load_scenario({scen!r}, buses_all=True)
r = run_simulation(sc, FollowerFactory(fail_every=23), RunOptions(until_s=20, workers={k}))
cols = [c for c in r.trace.columns if c != "solve_ms"]
print(json.dumps({{"summary": r.summary, "notes": r.notes,
                  "trace": r.trace[cols].astype(str).to_dict(orient="list")}}))
"""


def test_controller_error_in_worker_is_the_counted_fallback(fleet3):
    """Every 23rd call of each bus's controller raises: in a worker as in process the run goes on,
    each failure is a level-3 safe stop, counted and noted; the per-bus call counter lives in its
    pinned worker, so the trace is the in-process one."""
    runs = {k: _py(RUN_FOLLOWER.format(scen=str(fleet3), k=k)) for k in (0, 2)}
    fb0, fb2 = runs[0]["summary"]["fallbacks"], runs[2]["summary"]["fallbacks"]
    assert fb0["by_level"]["3"] >= 10 and fb0 == fb2
    assert any("test controller failure" in n for n in runs[2]["notes"])
    assert runs[0]["trace"] == runs[2]["trace"]


def test_dead_worker_one_line_error_nothing_written(fleet3, tmp_path):
    out = tmp_path / "out"
    code = f"""
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
from sumo_eacc.cosim.pool import WorkerError
from sumo_eacc.errors import InputError
from pool_controllers import FollowerFactory
sc = load_scenario({str(fleet3)!r}, buses_all=True)
try:
    run_simulation(sc, FollowerFactory(die_at_call=30), RunOptions(until_s=20, workers=2, out_dir={str(out)!r},
                                                                   sumo_outputs=("tripinfo",)))
    print(json.dumps({{"raised": None}}))
except WorkerError as exc:
    print(json.dumps({{"raised": str(exc), "input_error": isinstance(exc, InputError)}}))
"""
    r = _py(code)
    assert r["raised"] is not None and r["input_error"]     # the CLI's one-line error, exit 2
    assert "\n" not in r["raised"] and "killed by signal 9" in r["raised"]
    assert "no results were written" in r["raised"]
    assert not out.exists() or not any(out.iterdir())      # no summary, no trace, no partial SUMO output


def test_workers_option_checked():
    from sumo_eacc.studies.runner import RunRequest

    assert RunRequest(scenario="city_grid", workers="2").workers == 2
    with pytest.raises(InputError, match="--workers must be >= 0"):
        RunRequest(scenario="city_grid", workers=-1)
    with pytest.raises(InputError, match="--workers has no meaning for the 'sumo' peer"):
        RunRequest(scenario="city_grid", controller="sumo", workers=2)


def test_unpicklable_factory_refused_before_sumo_starts():
    r = _py("""
from sumo_eacc.scenario import load_scenario
from sumo_eacc.cosim.driver import run_simulation, RunOptions
from sumo_eacc.errors import InputError
from pool_controllers import Follower
try:
    run_simulation(load_scenario("city_grid"), lambda vid: Follower(), RunOptions(until_s=5, workers=2))
    print(json.dumps({"error": None}))
except InputError as exc:
    print(json.dumps({"error": str(exc)}))
""")
    assert r["error"] and "cannot be sent to a worker process" in r["error"]
