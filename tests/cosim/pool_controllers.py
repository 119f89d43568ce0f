"""Test-only controllers and factories for ``--workers`` (``cosim.pool``): picklable by reference,
so a worker process builds them (tests/cosim/test_pool.py)."""

from __future__ import annotations

import multiprocessing as mp
import os
import signal

from sumo_eacc.mpc.observation import Command


class Follower:
    """A proportional speed follower with per-bus state: its command depends on how many times
    it was called (``calls``), so a bus that changed controller mid-run would show in the trace;
    every ``fail_every``-th call raises (the driver's safe fallback)."""

    name = "test-follower"
    horizon = 0
    dt_s = 0.2

    def __init__(self, fail_every: int = 0, die_at_call: int = 0):
        self.fail_every = fail_every
        self.die_at_call = die_at_call
        self.calls = 0

    def reset(self):
        self.calls = 0

    def step(self, obs):
        self.calls += 1
        if self.die_at_call and self.calls == self.die_at_call and mp.current_process().name.startswith(
                "sumo-eacc-controller"):
            os.kill(os.getpid(), signal.SIGKILL)   # only ever in a worker process
        if self.fail_every and self.calls % self.fail_every == 0:
            raise RuntimeError("test controller failure")
        target = 6.0 + (self.calls % 7) * 0.5
        if obs.leader is not None:
            target = min(target, obs.leader.speed_mps + 0.4 * (obs.leader.gap_m - (4.0 + obs.speed_mps)))
        v = min(max(target, obs.speed_mps - 0.4, 0.0), obs.speed_mps + 0.2)
        return Command(speed_mps=v, accel_mps2=(v - obs.speed_mps) / self.dt_s, traction_N=0.0, brake_N=0.0,
                       engine_on=True, gear=-1, mode="p", solve_ms=0.1)


class FollowerFactory:
    def __init__(self, fail_every: int = 0, die_at_call: int = 0):
        self.fail_every = fail_every
        self.die_at_call = die_at_call

    def __call__(self, vid: str) -> Follower:
        return Follower(self.fail_every, self.die_at_call)
