"""Controllers solved in worker processes while libsumo steps in the main process (``--workers K``).

``ControllerPool(factory, workers)`` starts ``workers`` processes (``spawn``: nothing of libsumo
or of the main process's solver state is inherited). Each controlled bus is pinned to one worker
for its life, by departure order (the i-th bus to depart goes to worker ``i mod K``): its
controller is built there by ``factory(vehicle_id)`` and keeps its state (engine state, warm
start, presolve caches) in that process. Every step ``solve(requests)`` sends each worker one
message (the buses that joined or left it, and the ``Observation`` of each of its buses due for a
command) and reads one reply (a ``Command`` or a ``fleet.ControllerFailure`` per bus): one round
trip per worker per step, the workers solving side by side. The supervisor, the monitors and
the records stay in the main process.

Results do not depend on K: a controller sees the same observations in the same order wherever
it runs, no controller's state depends on another's, and the call is ``fleet.call_controller``
in both cases (a controller's error is a ``ControllerFailure``, the driver's safe fallback,
counted). Only ``solve_ms`` (wall time) differs, as it does between two runs in one process.
CVXPY's "Solution may be inaccurate" warnings raised in a worker are counted there and summed
into the run's count (``warnings``).

A worker that dies (killed, out of memory, a crash in a native solver) or whose controllers
cannot be built raises ``WorkerError``: one line, the run stops, and no result file is written
(the driver writes results only in ``finish``).
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import pickle
import signal
import time
from typing import Any, Callable

from ..errors import InputError, one_line

__all__ = ["ControllerPool", "WorkerError"]

log = logging.getLogger(__name__)

#: seconds a worker gets to exit after it was asked to (then it is terminated)
JOIN_TIMEOUT_S = 5.0


class WorkerError(InputError):
    """A controller worker died or could not build its controllers: the run cannot go on.
    (An ``InputError``: the command line prints it as one line and exits non-zero.)"""


def _worker_main(conn, factory: Callable[[str], Any], index: int, log_level: int) -> None:
    """The worker loop: ``("step", adds, drops, requests)`` -> ``("ok", results, warnings, cpu_s)``
    (``cpu_s``: the worker's CPU time so far, for benchmarks)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)   # Ctrl-C is the main process's to handle
    logging.basicConfig(level=log_level, format=f"worker {index}: %(levelname)s %(name)s: %(message)s")
    from .. import console
    from ..mpc.miqp.blas import openblas_threads
    from .fleet import call_controller

    # one OpenBLAS thread for the worker's life (the solves already run with one): K workers with
    # OpenBLAS's spinning threads each would take the cores from one another
    blas_scope = openblas_threads(1)   # kept: a collected generator would restore the threads
    blas_scope.__enter__()
    counted = console.CountedWarnings().start()
    controllers: dict[str, Any] = {}
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):   # the main process is gone
            return
        if msg[0] == "close":
            conn.send(("closed", counted.count))
            return
        _, adds, drops, requests = msg
        try:
            for vid in drops:
                controllers.pop(vid, None)
            for vid in adds:
                ctrl = factory(vid)
                ctrl.reset()
                controllers[vid] = ctrl
        except BaseException as exc:  # noqa: BLE001 - reported to the main process as one line
            conn.send(("fatal", f"controller worker {index} could not build a controller: {one_line(repr(exc))}"))
            return
        try:   # a controller's Exception is its ControllerFailure; anything else ends the worker
            results = [(vid, call_controller(controllers[vid], obs)) for vid, obs in requests]
        except BaseException as exc:  # noqa: BLE001
            conn.send(("fatal", f"controller worker {index}: a controller raised {one_line(repr(exc))}; "
                                "the run was stopped and no results were written"))
            return
        conn.send(("ok", results, counted.count, time.process_time()))


class ControllerPool:
    """``workers`` controller processes; buses pinned by departure order (module doc)."""

    def __init__(self, factory: Callable[[str], Any], workers: int):
        if workers < 1:
            raise InputError(f"--workers must be >= 1 for a pool, got {workers}")
        try:
            pickle.dumps(factory)
        except Exception as exc:  # noqa: BLE001
            raise InputError(f"--workers {workers}: the controller factory cannot be sent to a worker process "
                             f"({one_line(exc)}); run with --workers 0") from None
        ctx = mp.get_context("spawn")
        self.workers = workers
        self.procs = []
        self.conns = []
        self.home: dict[str, int] = {}       # vehicle id -> its worker
        self.departed = 0                    # buses assigned so far (the pinning order)
        self._adds: list[list[str]] = [[] for _ in range(workers)]
        self._drops: list[list[str]] = [[] for _ in range(workers)]
        self._warnings = [0] * workers
        #: CPU seconds each worker has used so far (as of its last reply; ``tools/fleet_scaling.py``)
        self.cpu_s = [0.0] * workers
        level = logging.getLogger().getEffectiveLevel()
        try:
            for i in range(workers):
                parent, child = ctx.Pipe()
                p = ctx.Process(target=_worker_main, args=(child, factory, i, level),
                                name=f"sumo-eacc-controller-{i}", daemon=True)
                p.start()
                child.close()
                self.procs.append(p)
                self.conns.append(parent)
        except Exception:
            self.close()
            raise

    @property
    def warnings(self) -> int:
        """CVXPY 'Solution may be inaccurate' warnings counted in the workers so far."""
        return sum(self._warnings)

    def add(self, vid: str) -> int:
        """Pin a bus that departed to its worker (the next in turn); its controller is built
        there with the next ``solve``."""
        w = self.departed % self.workers
        self.departed += 1
        self.home[vid] = w
        self._adds[w].append(vid)
        return w

    def drop(self, vid: str) -> None:
        """A bus that left: its controller goes with the next ``solve``."""
        w = self.home.pop(vid, None)
        if w is not None:
            self._drops[w].append(vid)

    def solve(self, requests: list[tuple[str, Any]]) -> dict[str, Any]:
        """``(vehicle id, Observation)`` pairs -> {vehicle id: Command | ControllerFailure}; one
        message to and one reply from each worker with something to do."""
        batches: list[list[tuple[str, Any]]] = [[] for _ in range(self.workers)]
        for vid, obs in requests:
            batches[self.home[vid]].append((vid, obs))
        busy = [w for w in range(self.workers) if batches[w] or self._adds[w] or self._drops[w]]
        for w in busy:
            self._send(w, ("step", self._adds[w], self._drops[w], batches[w]))
            self._adds[w], self._drops[w] = [], []
        out: dict[str, Any] = {}
        for w in busy:
            reply = self._recv(w)
            if reply[0] != "ok":
                raise WorkerError(reply[1])
            out.update(reply[1])
            self._warnings[w] = int(reply[2])
            self.cpu_s[w] = float(reply[3])
        return out

    def _send(self, w: int, msg) -> None:
        try:
            self.conns[w].send(msg)
        except (BrokenPipeError, EOFError, OSError):
            raise WorkerError(self._died(w)) from None

    def _recv(self, w: int):
        try:
            return self.conns[w].recv()
        except (EOFError, OSError):
            raise WorkerError(self._died(w)) from None

    def _died(self, w: int) -> str:
        p = self.procs[w]
        p.join(1.0)
        code = p.exitcode
        how = (f"was killed by signal {-code}" if code is not None and code < 0
               else f"exited with code {code}" if code is not None else "stopped answering")
        buses = sorted(v for v, h in self.home.items() if h == w)
        return (f"controller worker {w} {how}; its buses ({', '.join(buses) or 'none'}) have no controller, "
                "the run was stopped and no results were written")

    def close(self) -> None:
        """Ask every worker to exit (its last warning count is read), terminate any that does not."""
        for w, conn in enumerate(self.conns):
            try:
                conn.send(("close",))
                if conn.poll(JOIN_TIMEOUT_S):
                    reply = conn.recv()
                    if reply[0] == "closed":
                        self._warnings[w] = int(reply[1])
            except (BrokenPipeError, EOFError, OSError):
                pass
        for p in self.procs:
            p.join(JOIN_TIMEOUT_S)
            if p.is_alive():
                p.terminate()
                p.join(JOIN_TIMEOUT_S)
        for conn in self.conns:
            conn.close()
        self.conns, self.procs = [], []
