"""Test-only unsafe controllers that deliberately trip the monitors (run in SUMO subprocesses)."""

from __future__ import annotations

from sumo_eacc.mpc.observation import Command


class ConstantSpeed:
    """Always ``speed_mps``; ignores leaders, lights, stops and the speed limit."""

    horizon = 0
    dt_s = 0.2

    def __init__(self, speed_mps: float, name: str, mode: str):
        self.speed_mps = speed_mps
        self.name = name
        self.mode = mode

    def reset(self):
        pass

    def step(self, obs):
        return Command(speed_mps=self.speed_mps, accel_mps2=0.0, traction_N=0.0, brake_N=0.0, engine_on=True,
                       gear=-1, mode=self.mode)


def always_fast() -> ConstantSpeed:
    """15 m/s everywhere (tests/cosim/test_monitors.py)."""
    return ConstantSpeed(15.0, "always-fast", "bad")


def reckless() -> ConstantSpeed:
    """16 m/s, above the corridor's 13.9 m/s limit (tests/reliability/test_rel_safety.py)."""
    return ConstantSpeed(16.0, "reckless", "reckless")
