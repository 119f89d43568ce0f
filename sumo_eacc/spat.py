"""Signal phase and timing (SPaT) as plain data, and the green-wave optimal speed (paper eq. 1).

Times are relative to *now* (seconds from the current simulation time); distances are from the
bus front to the stop line. No SUMO here: ``cosim.spat_reader`` builds these from libsumo.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class SignalWindow:
    """One interval of a light's state for the bus's own link: [start_s, end_s) from now.

    ``state`` is "G" (may pass), "Y" (amber; treated as red for planning) or "R" (must not pass).
    ``end_s`` may be ``float('inf')`` for the last known window.
    """

    start_s: float
    end_s: float
    state: str


@dataclass(frozen=True)
class LightAhead:
    """A signalized stop line ahead of the bus on its route.

    ``exact`` is False for actuated programs, whose windows are conservative bounds (green only
    where it is green for every admissible phase duration).
    """

    tls_id: str
    distance_m: float
    windows: tuple[SignalWindow, ...] = field(default_factory=tuple)
    exact: bool = True
    link_index: int = -1

    def state_at(self, t_s: float) -> str:
        """State at time ``t_s`` from now; "R" beyond the known windows (conservative)."""
        for w in self.windows:
            if w.start_s <= t_s < w.end_s:
                return w.state
        return "R"

    @property
    def current_state(self) -> str:
        return self.state_at(0.0)
