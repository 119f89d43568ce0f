"""Run-time changes of the lights the buses approach (``SimEvents.program_changes``): the light
watcher. The driver adds each bus's next light to ``TlsWatch.watched`` and calls ``step(now)``
once per simulation step, before the monitors read the step's events.
"""

from __future__ import annotations


class TlsWatch:
    """Run-time changes of the lights the buses approach (``SimEvents.program_changes``).

    A change is a new program id (``setProgram``), or, for a static (fixed-time) program, a phase
    that ends before its scheduled switch (``setPhase``) or a switch time that moves within the
    same phase (``setPhaseDuration``). Actuated programs reschedule by design: only their
    program id is watched.
    """

    def __init__(self, sim, dt: float):
        self.sim = sim
        self.dt = dt
        self.watched: set[str] = set()
        self._last: dict[str, tuple] = {}
        self._static: dict[tuple[str, str], bool] = {}

    def _is_static(self, tls: str, program: str) -> bool:
        key = (tls, program)
        if key not in self._static:
            static = False
            try:
                for lg in self.sim.trafficlight.getAllProgramLogics(tls):
                    if lg.programID == program:
                        static = int(lg.type) == 0
                        break
            except Exception:  # noqa: BLE001 - an unknown logic is simply not judged
                pass
            self._static[key] = static
        return self._static[key]

    def step(self, now: float) -> frozenset:
        changed = set()
        tl = self.sim.trafficlight
        for tls in self.watched:
            try:
                cur = (tl.getProgram(tls), tl.getPhase(tls), float(tl.getNextSwitch(tls)))
            except Exception:  # noqa: BLE001
                continue
            last = self._last.get(tls)
            self._last[tls] = cur
            if last is None:
                continue
            if cur[0] != last[0]:
                changed.add(tls)
            elif self._is_static(tls, cur[0]):
                if cur[1] != last[1] and now < last[2] - 0.5 * self.dt:
                    changed.add(tls)          # switched before its scheduled time
                elif cur[1] == last[1] and abs(cur[2] - last[2]) > 1e-6:
                    changed.add(tls)          # the switch time of the running phase moved
        return frozenset(changed)
