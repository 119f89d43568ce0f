"""Results are written atomically (temp file in the same folder + rename) everywhere: an interrupt at
the worst moment (just before the rename) leaves the previous complete file and no stray temp;
a Ctrl-C'd run leaves the previous complete results (or none) and says so."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sumo_eacc.config import NETWORKS_DIR


class Interrupted(BaseException):
    pass


@pytest.fixture
def replace_interrupted(monkeypatch):
    """``os.replace`` raises (a Ctrl-C just before the rename)."""
    def boom(*a, **k):
        raise Interrupted
    monkeypatch.setattr(os, "replace", boom)


def _fig():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    return fig


def _writers():
    from sumo_eacc import provenance
    from sumo_eacc.cosim import record
    from sumo_eacc.studies import plots, report, sweep

    frame = pd.DataFrame({"run_id": ["a"], "status": ["ok"]})
    return {
        # name: (file written, write(folder)); provenance.atomic_write is the one atomic writer
        "text (compare.md, report.md)": ("report.md", lambda d: provenance.atomic_write(d / "report.md", "# new")),
        "json (results.json, study.json, bench.json)": ("results.json",
                                                        lambda d: provenance.write_json(d / "results.json", {})),
        "report figure": ("fig.png", lambda d: report.save_figure(_fig(), d / "fig.png")),
        "plots figure": ("space_time.png", lambda d: plots._save(_fig(), d / "space_time.png")),
        "sweep results table": ("results.parquet", lambda d: sweep.write_results(frame, d)),
        "engine plot": ("engine.png", lambda d: plots.plot_engine(_model(), d / "engine.png")),
        "run trace + summary": ("summary.json", lambda d: record.write_results(d, _trace(), {"new": True})),
    }


def _model():
    from sumo_eacc.bus.model import load_bus_model

    return load_bus_model()


def _trace():
    from sumo_eacc.cosim.record import TRACE_COLUMNS

    return pd.DataFrame({c: [0.0] for c in TRACE_COLUMNS})


@pytest.mark.parametrize("name", sorted(_writers()))
def test_interrupt_before_rename_keeps_the_previous_file(tmp_path, replace_interrupted, name):
    target, write = _writers()[name]
    (tmp_path / target).write_bytes(b"OLD")
    with pytest.raises(Interrupted):
        write(tmp_path)
    left = sorted(p.name for p in tmp_path.iterdir())
    if name == "run trace + summary":
        # several files: the old summary.json is dropped before the renames (its presence marks
        # a complete set), so a failed rename leaves the previous set or no complete set at all
        assert "summary.json" not in left or (tmp_path / target).read_bytes() == b"OLD"
        assert not [n for n in left if n.endswith(".tmp")], left
        return
    assert (tmp_path / target).read_bytes() == b"OLD"
    assert left == [target], left   # no stray temp


@pytest.mark.parametrize("name", sorted(_writers()))
def test_writers_complete_normally(tmp_path, name):
    target, write = _writers()[name]
    write(tmp_path)
    assert (tmp_path / target).stat().st_size > 0
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp") or p.name.startswith(".")]


def _wait_until_simulating(p, hang_guard_s: float = 600.0) -> None:
    """Until the child has loaded libsumo (it is then inside the command, whose Ctrl-C handling
    is tested), however slow the machine: a readiness condition, not a time budget. Without
    /proc (not Linux) a fixed wait."""
    maps = Path(f"/proc/{p.pid}/maps")
    if not maps.parent.exists():
        time.sleep(8.0)
        return
    deadline = time.monotonic() + hang_guard_s  # only against a hung child
    while p.poll() is None and time.monotonic() < deadline:
        try:
            if "libsumo" in maps.read_text():
                time.sleep(1.0)  # into the simulation (any point after this is inside the command)
                return
        except OSError:
            pass
        time.sleep(0.1)


def _sigint_run(out):
    # the whole corridor (--until 3000) runs for minutes: still running when it is interrupted.
    # SIGINT back to its default in the child: a test run started in the background (nohup, `&`)
    # inherits SIGINT ignored, and Python then keeps ignoring it (Unix nohup semantics)
    p = subprocess.Popen([sys.executable, "-m", "sumo_eacc", "run", str(NETWORKS_DIR / "paper_corridor"),
                          "--controller", "hmpc", "--until", "3000", "--out", str(out), "--quiet"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    _wait_until_simulating(p)
    assert p.poll() is None, "the run ended before it could be interrupted"
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    return p.returncode, err


@pytest.mark.sumo
def test_sigint_keeps_previous_results_and_says_so(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text('{"previous": true}\n')
    (out / "trace.parquet").write_bytes(b"previous trace")
    rc, err = _sigint_run(out)
    assert rc == 130, (rc, err[-2000:])
    assert "Traceback" not in err and err.strip().splitlines()[-1] == \
        "sumo-eacc run: interrupted; complete results only were kept"
    assert sorted(p.name for p in out.iterdir()) == ["summary.json", "trace.parquet"]
    summary = json.loads((out / "summary.json").read_text())
    if summary != {"previous": True}:   # Ctrl-C while writing is deferred: the new set is complete
        from sumo_eacc.cosim.record import read_trace, summarize

        assert summarize(read_trace(out / "trace.parquet"), summary["config"], summary["versions"]) == summary
    else:
        assert (out / "trace.parquet").read_bytes() == b"previous trace"


@pytest.mark.sumo
def test_sigint_without_previous_results_leaves_none(tmp_path):
    out = tmp_path / "fresh"
    rc, err = _sigint_run(out)
    assert rc == 130 and "interrupted" in err
    assert not out.exists() or not any(out.iterdir())
