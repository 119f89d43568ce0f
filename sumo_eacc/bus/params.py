"""Parameters of the 12 m diesel city bus (Mercedes-Benz Citaro class), SI units in the names.

Every default has a source. ``bus_parameters.csv`` / ``transmission_gear_ratios.csv`` refer to
the reference-data tables in ``$SUMO_EACC_DATA/vehicle/`` (see that folder's README); the
numbers are written here so the package works without the data directory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace

from ..errors import InputError

RPM = math.pi / 30.0  # rad/s per rpm


def rpm_to_rad_s(rpm: float) -> float:
    return rpm * RPM


@dataclass(frozen=True)
class BusParams:
    """A 12 m city bus with a 6.4 L OM 906 hLA-class diesel and a 4-speed ZF 4HP590 automatic.

    Defaults and their sources:

    - ``mass_kg`` = 13 500 kg **test mass** = curb 11 500 kg + 2 000 kg payload, both from the
      VECTO generic city bus (``bus_parameters.csv``: vecto_demo_citybus curb_mass / payload_mass;
      VECTO's own "Loading" for this vehicle). About 27 passengers at 75 kg, i.e. a partly loaded
      bus; well below the Citaro's 18 000 kg GVW (Daimler Citaro technical information).
    - ``rot_mass_factor`` = 1.08: m_eq = 1.08·m. From the VECTO demo bus inertias
      (wheels 20 + 18 kg·m², engine 3.8 kg·m²) reduced to the wheel (r = 0.465 m) in 3rd gear of
      the 4HP590 (3.43/2.01/**1.42**/1.00 × 5.34): (38 + 3.8·7.58²)/0.465² ≈ 1190 kg ≈ 0.088·m.
      A single constant as in the paper's eq. (2) (it is ≈ 1.45 in 1st and ≈ 1.05 in 4th gear).
    - ``drag_coefficient`` = 0.67 and ``frontal_area_m2`` = 8.0 m²: VECTO demo city bus
      (commit dda626f; the release file gives CdA = 5.36 m² = 0.67 × 8.0).
    - ``air_density_kg_m3`` = 1.225: ISO 2533 standard atmosphere at sea level, 15 °C.
    - ``rolling_coefficient`` = 0.007: VECTO demo city bus RRC (ISO, both axles).
      (ADVISOR WH_HEAVY gives 0.00938 for an older tyre.)
    - ``wheel_radius_m`` = 0.465 m: VECTO demo dynamic radius; Citaro tyres are 275/70 R22.5
      (0.478 m unloaded).
    - ``final_drive_ratio`` = 5.34 and ``gear_ratios`` = (3.43, 2.01, 1.42, 1.00): ADVISOR
      TX_ZF4HP590 (``transmission_gear_ratios.csv``; ADVISOR notes the final drive as
      "actual ratio unknown").
    - ``transmission_efficiency`` = 0.85: ADVISOR TX_ZF4HP590, constant for the whole driveline.
    - ``idle_speed_rad_s`` = 700 rpm: the lowest speed of the scaled reference map (ADVISOR
      FC_CI60 starts at 1200 rpm; 1200 rpm / f_w = 700 rpm with the default max speed), so idle
      fuel is read from the map, not extrapolated. Heavy-duty diesels idle at 550–700 rpm
      (VECTO demo city-bus engine: 600 rpm).
    - ``max_brake_force_N`` = 90 000 N: UNECE R13 minimum service-brake performance for M3
      vehicles (5.0 m/s² mean fully developed deceleration) at the 18 000 kg GVW.
    - ``gravity_m_s2`` = 9.81 (as the paper).
    - ``engine_max_torque_Nm`` = 1120 N·m and ``engine_rated_power_kW`` = 210 kW: Mercedes-Benz
      OM 906 hLA in the Euro V Citaro (Daimler "The Citaro: Technical Information";
      ``bus_parameters.csv`` citaro_euro5 engine: "210 kW, 1120 N m at 1300 rpm").
    - ``engine_max_speed_rad_s`` = 2450 rpm: the governed maximum speed w_e,max,new of eq. (10).
      No data sheet value was found; it is chosen so that the scaled ADVISOR map reaches the
      rated 210 kW (60.11 kW · f_T / f_w = 209.9 kW). Cross-check: the map's peak-torque speed
      (2200 rpm ref) then lands at 1283 rpm, matching the data sheet's "1120 N m at 1300 rpm".
    - ``engine_displacement_L`` = 6.37 L: OM 906 hLA (``bus_parameters.csv``); used only by the
      built-in parametric (Willans) fallback map.
    """

    mass_kg: float = 13_500.0
    rot_mass_factor: float = 1.08
    drag_coefficient: float = 0.67
    frontal_area_m2: float = 8.0
    air_density_kg_m3: float = 1.225
    rolling_coefficient: float = 0.007
    wheel_radius_m: float = 0.465
    final_drive_ratio: float = 5.34
    gear_ratios: tuple[float, ...] = (3.43, 2.01, 1.42, 1.00)
    transmission_efficiency: float = 0.85
    idle_speed_rad_s: float = field(default_factory=lambda: rpm_to_rad_s(700.0))
    max_brake_force_N: float = 90_000.0
    gravity_m_s2: float = 9.81
    engine_max_torque_Nm: float = 1120.0
    engine_rated_power_kW: float = 210.0
    engine_max_speed_rad_s: float = field(default_factory=lambda: rpm_to_rad_s(2450.0))
    engine_displacement_L: float = 6.37

    # (low, high) plausible ranges; anything outside is an impossible value -> InputError
    _LIMITS = {
        "mass_kg": (2_000.0, 40_000.0),
        "rot_mass_factor": (1.0, 2.0),
        "drag_coefficient": (0.1, 2.0),
        "frontal_area_m2": (1.0, 20.0),
        "air_density_kg_m3": (0.5, 1.6),
        "rolling_coefficient": (0.0005, 0.05),
        "wheel_radius_m": (0.2, 1.2),
        "final_drive_ratio": (1.0, 20.0),
        "transmission_efficiency": (0.5, 1.0),
        "idle_speed_rad_s": (rpm_to_rad_s(300.0), rpm_to_rad_s(1500.0)),
        "max_brake_force_N": (1_000.0, 1_000_000.0),
        "gravity_m_s2": (9.0, 10.5),
        "engine_max_torque_Nm": (100.0, 5_000.0),
        "engine_rated_power_kW": (20.0, 1_000.0),
        "engine_max_speed_rad_s": (rpm_to_rad_s(800.0), rpm_to_rad_s(6000.0)),
        "engine_displacement_L": (0.5, 30.0),
    }

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.name == "gear_ratios":
                continue
            value = getattr(self, f.name)
            try:
                x = float(value)
            except (TypeError, ValueError):
                raise InputError(f"bus parameter {f.name}={value!r} is not a number") from None
            lo, hi = self._LIMITS[f.name]
            if not (math.isfinite(x) and lo <= x <= hi):
                raise InputError(f"bus parameter {f.name}={value!r} is outside the plausible range [{lo:g}, {hi:g}]")
            object.__setattr__(self, f.name, x)
        try:
            ratios = tuple(float(r) for r in self.gear_ratios)
        except (TypeError, ValueError):
            raise InputError(f"bus parameter gear_ratios={self.gear_ratios!r} is not a list of numbers") from None
        if not 1 <= len(ratios) <= 12:
            raise InputError(f"bus parameter gear_ratios needs 1..12 gears, got {len(ratios)}")
        if not all(math.isfinite(r) and 0.3 <= r <= 15.0 for r in ratios):
            raise InputError(f"bus parameter gear_ratios={ratios} has a ratio outside [0.3, 15]")
        if any(b >= a for a, b in zip(ratios, ratios[1:])):
            raise InputError(f"bus parameter gear_ratios={ratios} must be strictly decreasing (1st gear first)")
        object.__setattr__(self, "gear_ratios", ratios)
        if self.engine_max_speed_rad_s < 1.5 * self.idle_speed_rad_s:
            raise InputError("bus parameter engine_max_speed_rad_s must be at least 1.5 x idle_speed_rad_s")

    @property
    def equivalent_mass_kg(self) -> float:
        """m_eq of eq. (2): vehicle mass times the rotating-mass factor."""
        return self.rot_mass_factor * self.mass_kg

    @property
    def n_gears(self) -> int:
        return len(self.gear_ratios)

    def overall_ratio(self, gear_index: int) -> float:
        """Gearbox × final drive for a 0-based gear index."""
        return self.gear_ratios[gear_index] * self.final_drive_ratio

    def with_mass(self, mass_kg: float) -> "BusParams":
        return replace(self, mass_kg=mass_kg)
