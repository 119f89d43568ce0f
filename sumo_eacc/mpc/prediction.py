"""Lead-vehicle speed prediction over the horizon: PMPC, FTMPC, constant acceleration.

PMPC (prescient) uses the lead's known future speeds (a replayed profile); FTMPC (frozen
time) holds the current lead speed; "constant-accel" extrapolates the current acceleration,
clipped at standstill and at ``v_cap``. When PMPC has no future (an ordinary SUMO car), it
degrades to FTMPC, and the controller reports that in its mode string.
"""

from __future__ import annotations

import numpy as np

from .observation import LeaderObs


def predict_lead_speeds(leader: LeaderObs, horizon: int, dt_s: float, method: str,
                        v_cap_mps: float = 40.0) -> tuple[np.ndarray, str]:
    """N+1 lead speeds starting now, and the method actually used."""
    n = horizon + 1
    if method == "pmpc" and leader.future_speed_mps is not None and len(leader.future_speed_mps) >= 1:
        future = np.asarray(leader.future_speed_mps, float)[:n]
        if len(future) < n:  # profile ends inside the horizon: hold its last value
            future = np.concatenate([future, np.full(n - len(future), future[-1])])
        future = future.copy()
        future[0] = leader.speed_mps  # the measurement wins for "now"
        return np.clip(future, 0.0, v_cap_mps), "pmpc"
    if method == "constant-accel":
        t = np.arange(n) * dt_s
        return np.clip(leader.speed_mps + leader.accel_mps2 * t, 0.0, v_cap_mps), "constant-accel"
    return np.full(n, float(np.clip(leader.speed_mps, 0.0, v_cap_mps))), "ftmpc"
