"""4-speed automatic: engine operating point per gear and the best-efficiency gear rule.

Engine speed = v · i_g · i_fd / r_wheel; engine torque = F_t · r_wheel / (i_g · i_fd · η_t).

Launch (1st gear only): a city-bus automatic starts through a torque converter; it is modeled
as a torque-preserving slipping element (clutch-like: engine torque = wheel torque/(i·η_t), no
torque multiplication). While the locked 1st-gear speed is below the speed at which the engine
first reaches peak torque, the engine runs at max(locked speed, idle, lowest speed whose full-load
torque covers the demand). So below the launch speed (where locked 1st gear reaches idle) the
engine idles (or runs faster when the torque demand needs it) and slips; the slip loss
(w_engine − w_locked)·T is paid in fuel.

Gear rule: among the feasible gears (idle ≤ engine speed ≤ max, torque ≤ full load) take the one
with the lowest fuel rate. For a locked gear the wheel power F·v and η_t are the same in every
gear, so this is exactly "best engine efficiency"; it also defines the choice at F_t ≤ 0 (engine
at zero torque: lowest fuel = lowest feasible engine speed) and in the launch slip region.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .engine import EngineMap
from .params import BusParams


def overall_ratios(p: BusParams) -> np.ndarray:
    return np.asarray(p.gear_ratios, float) * p.final_drive_ratio


def engine_speed_rad_s(p: BusParams, v_mps, gear_index: int):
    """Locked engine speed in a 0-based gear."""
    return np.asarray(v_mps, float) * p.overall_ratio(gear_index) / p.wheel_radius_m


def engine_torque_Nm(p: BusParams, force_N, gear_index: int):
    """Engine torque for a wheel traction force in a 0-based gear (η_t on the engine side)."""
    return np.asarray(force_N, float) * p.wheel_radius_m / (p.overall_ratio(gear_index) * p.transmission_efficiency)


def launch_speed_mps(p: BusParams, engine: EngineMap) -> float:
    """Speed at which locked 1st gear turns the engine at idle."""
    return engine.idle_speed_rad_s * p.wheel_radius_m / p.overall_ratio(0)


def slip_limit_rad_s(engine: EngineMap) -> float:
    """Engine speed at which the full-load curve first reaches peak torque (end of launch slip)."""
    return float(engine.speed_for_torque_rad_s(engine.peak_torque_Nm))


def gear_speed_limits_mps(p: BusParams, engine: EngineMap, gear_index: int) -> tuple[float, float]:
    """(v_min, v_max) where the gear is speed-feasible (1st gear: from standstill, via slip)."""
    k = p.wheel_radius_m / p.overall_ratio(gear_index)
    v_lo = 0.0 if gear_index == 0 else engine.idle_speed_rad_s * k
    return v_lo, engine.max_speed_rad_s * k


@dataclass(frozen=True)
class OperatingPoints:
    """Per-gear operating point; arrays have shape (n_gears, *broadcast(v, F).shape)."""

    speed_rad_s: np.ndarray
    torque_Nm: np.ndarray
    fuel_g_s: np.ndarray
    speed_ok: np.ndarray
    feasible: np.ndarray


def operating_points(p: BusParams, engine: EngineMap, v_mps, force_N) -> OperatingPoints:
    v, F = np.broadcast_arrays(np.asarray(v_mps, float), np.asarray(force_N, float))
    shape = (p.n_gears,) + (1,) * v.ndim
    ratios = overall_ratios(p).reshape(shape)
    w = v[None] * ratios / p.wheel_radius_m
    T = np.maximum(F, 0.0)[None] * p.wheel_radius_m / (ratios * p.transmission_efficiency)
    w_idle, w_max = engine.idle_speed_rad_s, engine.max_speed_rad_s
    speed_ok = (w >= w_idle - 1e-9) & (w <= w_max + 1e-9)
    # launch slip in 1st gear
    w_slip = slip_limit_rad_s(engine)
    w1_locked = w[0]
    slipping = w1_locked < w_slip
    need = engine.speed_for_torque_rad_s(T[0])
    w1 = np.where(slipping, np.maximum(np.maximum(w1_locked, w_idle), np.where(np.isfinite(need), need, w_slip)), w1_locked)
    w = w.copy()
    w[0] = w1
    speed_ok = speed_ok.copy()
    speed_ok[0] = np.where(slipping, True, speed_ok[0])
    t_max = engine.max_torque_Nm(w)
    feasible = speed_ok & (T <= t_max + 1e-6)
    fuel = np.asarray(engine.fuel_rate_g_s(w, T), float).reshape(w.shape)
    return OperatingPoints(w, T, fuel, speed_ok, feasible)


def best_gear(p: BusParams, engine: EngineMap, v_mps, force_N):
    """0-based gear with the lowest fuel among feasible gears, −1 where none is feasible."""
    op = operating_points(p, engine, v_mps, force_N)
    cost = np.where(op.feasible, op.fuel_g_s, np.inf)
    g = np.argmin(cost, axis=0)
    g = np.where(np.isfinite(np.min(cost, axis=0)), g, -1)
    return g, op


def max_traction_N(p: BusParams, engine: EngineMap, v_mps):
    """Full-load traction per gear (n_gears, ...); 0 where the gear is not speed-feasible."""
    v = np.asarray(v_mps, float)
    shape = (p.n_gears,) + (1,) * v.ndim
    ratios = overall_ratios(p).reshape(shape)
    w = v[None] * ratios / p.wheel_radius_m
    speed_ok = (w >= engine.idle_speed_rad_s - 1e-9) & (w <= engine.max_speed_rad_s + 1e-9)
    t = np.where(speed_ok, engine.max_torque_Nm(w), 0.0)
    slipping = w[0] < slip_limit_rad_s(engine)
    t = t.copy()
    t[0] = np.where(slipping, engine.peak_torque_Nm, t[0])
    return t * ratios * p.transmission_efficiency / p.wheel_radius_m


def full_load_point(p: BusParams, engine: EngineMap, v_mps):
    """Where to evaluate an undeliverable demand: the gear with the most traction at full load.

    Returns (gear, engine speed, torque, traction) arrays. Above the top gear's max speed the top
    gear is used with the engine speed clamped to its maximum.
    """
    v = np.asarray(v_mps, float)
    ft = max_traction_N(p, engine, v)
    g = np.argmax(ft, axis=0)
    none = np.max(ft, axis=0) <= 0
    g = np.where(none, p.n_gears - 1, g)
    ratios = overall_ratios(p)[g]
    w = v * ratios / p.wheel_radius_m
    w = np.clip(w, engine.idle_speed_rad_s, engine.max_speed_rad_s)
    slipping = (g == 0) & (v * ratios / p.wheel_radius_m < slip_limit_rad_s(engine))
    w = np.where(slipping, slip_limit_rad_s(engine), w)
    T = engine.max_torque_Nm(w)
    F = T * ratios * p.transmission_efficiency / p.wheel_radius_m
    return g, w, T, F
