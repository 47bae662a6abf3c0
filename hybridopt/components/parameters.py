"""The report's fixed model parameters as one named, documented, overridable parameter set.

``DeSmidt2020`` holds Tables 2, 5 and 6 of ARL-CR-0850 (with the Table 5 row shift of MODEL_NOTES E8
undone) plus the constants of the empirical fits the report quotes in its equations. Every value is SI
unless its ``unit`` says it is a fit coefficient in the fit's own units. Component functions take these
as keyword defaults, so one number lives in one place.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass, field
from typing import Any

from hybridopt.components.limits import FRACTION, OPEN_FRACTION, Range, non_negative, parameter_range
from hybridopt.util import units

_ANGLE = Range(0.0, math.pi / 2, lo_open=True, hi_open=True)


def _p(value: float, unit: str, source: str, doc: str, user_unit: str | None = None, *,
       valid: Range | None = None) -> Any:
    # ``valid`` is the physical range of an override or a sweep; without one, a parameter must be positive
    # and at most limits.PARAMETER_FACTOR times the report's value (so 0 and 1e308 are refused)
    return field(default=value, metadata={"unit": unit, "source": source, "doc": doc,
                                          "user_unit": user_unit or unit, "range": parameter_range(value, valid)})


@dataclass(frozen=True)
class Parameters:
    """Fixed model parameters (SI). Use :meth:`replace` for per-problem overrides."""

    # environment
    g: float = _p(9.81, "m/s^2", "Tables 2/5/6", "acceleration of gravity")
    rho: float = _p(1.225, "kg/m^3", "Tables 2/5/6", "air density at sea level ISA (the report's only condition)")
    # flight condition (ISA, components/atmosphere.py): set by a problem file's ``conditions``, not ``overrides``
    altitude: float = _p(0.0, "m", "ISO 2533", "altitude of the design condition (ISA geopotential)",
                         valid=Range(-500.0, 11000.0))
    temperature_offset: float = _p(0.0, "K", "ISO 2533", "temperature offset of the day, T = T_ISA(h) + dT",
                                   valid=Range(-80.0, 60.0))
    engine_flat_rating_altitude: float = _p(
        0.0, "m", "Gudmundsson 2014 Sec 7.3.2", "ISA altitude up to which the piston engine keeps its rated "
        "power (0: naturally aspirated; a turbo/supercharged engine's critical altitude)",
        valid=non_negative(11000.0))
    # rotor operating limits at every point (defaults far from any point of the report's problems)
    tip_mach_max: float = _p(0.95, "-", "Leishman 2006 Sec 5.4 / 7.2", "advancing-tip Mach number limit",
                             valid=Range(0.3, 2.0))
    # 0.2 is a hover bound (blade-element mean lift coefficient 6 C_T/sigma = 1.2), above the forward-flight
    # stall onset 0.12-0.14 the same section gives; not lowered: the battery-electric hot-and-high designs cruise
    # at 0.121-0.133 (issue 27), so 0.12 would move those results (0.14 would not bind them)
    blade_loading_max: float = _p(0.2, "-", "Leishman 2006 Sec 5.4 (forward-flight stall C_T/sigma ~0.12-0.14 is "
                                  "lower: give 0.14 for it)", "blade loading limit C_T/sigma (a hover bound)",
                                  valid=Range(0.01, 1.0))
    # rotor and airframe
    lift_slope: float = _p(5.7, "1/rad", "Tables 2/5/6", "blade lift-curve slope a_L")
    cd0: float = _p(0.008, "-", "Tables 2/5/6", "blade profile drag coefficient C_d0")
    solidity: float = _p(0.12, "-", "Tables 2/5/6", "rotor solidity sigma", valid=OPEN_FRACTION)
    theta_75: float = _p(math.radians(10.0), "rad", "Tables 2/5/6",
                         "blade pitch at 3/4 span (fixed pitch) / collective in hover", "deg", valid=_ANGLE)
    tip_speed_hover: float = _p(550 * units.FT, "m/s", "Tables 2/5/6", "blade tip speed at hover v_t,h",
                                "ft/s")
    n_blades: float = _p(4.0, "-", "Tables 2/5/6", "blades per rotor (not used by the model)")
    profile_mu_coeff: float = _p(4.6, "-", "Eq 12 (E2)", "advance-ratio coefficient of profile power")
    drag_area_coeff: float = _p(0.015 * 0.6, "m^2/kg^(2/3)", "Eq 3", "f = coeff * m^(2/3)")
    rotor_mass_p1: float = _p(0.1207, "g/in^2", "Eq 20", "rotor mass fit p1 (diameter in inches)")
    rotor_mass_p2: float = _p(-0.5122, "g/in", "Eq 20", "rotor mass fit p2", valid=Range(-1e3, 1e3))
    rotor_mass_p3: float = _p(0.0, "g", "Eq 20", "rotor mass fit p3", valid=Range(-1e4, 1e4))
    structural_fraction: float = _p(0.25, "-", "Tables 2/5/6, Eqs 53/86/104", "structural mass fraction f_sm",
                                     valid=OPEN_FRACTION)
    # electric machines (motor and generator share one model)
    machine_mass_coeff: float = _p(0.137, "kg/(N m)^0.8587", "Eqs 23/91", "machine mass fit coefficient")
    machine_mass_exp: float = _p(0.8587, "-", "Eqs 23/91", "machine mass fit exponent")
    machine_kv_coeff: float = _p(170.0, "RPM kg/V", "Eqs 24/92", "speed-constant fit B_K")
    motor_copper_coeff: float = _p(0.25, "1/(J s)", "MODEL_NOTES E6/V5", "motor a_m = R_m/K_m^2",
                                    valid=non_negative(250.0))
    generator_copper_coeff: float = _p(0.25, "1/(J s)", "Table 6, E6", "generator a_g = R_g/K_g^2",
                                        valid=non_negative(250.0))
    motor_current_max: float = _p(400.0, "A", "Tables 2/6", "motor current constraint i_m,max")
    # ESC
    esc_efficiency: float = _p(0.85, "-", "Tables 2/6", "ESC efficiency eta_esc", valid=FRACTION)
    esc_mass_slope: float = _p(0.052, "g/W", "Eq 52", "ESC mass per output watt")
    esc_mass_offset: float = _p(5.747, "g", "Eq 52", "ESC mass offset", valid=non_negative(5747.0))
    # gears
    gear_efficiency: float = _p(0.97, "-", "Tables 2/5/6, Eq 83", "efficiency of one gear stage",
                                 valid=FRACTION)
    unit_ratio_efficiency: float = _p(1.0, "-", "MODEL_NOTES D4/V3", "efficiency of a ratio-1 (absent) stage",
                                       valid=FRACTION)
    pressure_angle: float = _p(math.radians(20.0), "rad", "Tables 2/5/6", "gear pressure angle phi", "deg",
                                valid=_ANGLE)
    gear_density: float = _p(7870.0, "kg/m^3", "Tables 2/5/6 (E8)", "gear material density rho_g")
    gear_modulus: float = _p(200e9, "Pa", "Tables 2/5/6 (E8)", "gear elastic modulus E", "GPa")
    gear_poisson: float = _p(0.29, "-", "Tables 2/5/6 (E8)", "gear Poisson ratio nu",
                               valid=Range(0.0, 0.5, lo_open=True, hi_open=True))
    gear_contact_strength: float = _p(125000 * units.PSI, "Pa", "Tables 2/5/6 (E8)",
                                      "material contact strength s_fc", "psi")
    gear_service_factor: float = _p(1.5 * 1.3 * 1.0 * 1.6 * 1.0, "-", "Eq 32/37 (E7)",
                                    "Ko Kd Ks Kf Cf = 1.5*1.3*1.0*1.6*1.0")
    gear_strength_modifier: float = _p(1.0, "-", "Eq 36", "Z_N C_H / (K_T K_R)")
    stage_ratio_min: float = _p(0.2, "-", "Eq 81-a", "minimum ratio of one stage")
    stage_ratio_max: float = _p(2.0, "-", "Eq 81-b", "maximum ratio of one stage")
    # battery (Li-Po cell)
    cell_voltage: float = _p(3.7, "V", "Tables 2/6", "cell open-circuit voltage U_c")
    cell_resistance: float = _p(6.0e-3, "ohm", "Tables 2/6", "cell resistance R_c")
    cell_capacity: float = _p(2200 * units.MAH, "C", "Tables 2/6", "cell charge capacity Q_c", "mAh")
    cell_mass: float = _p(0.06333, "kg", "Tables 2/6", "mass per cell m_c", "g")
    c_rate_max: float = _p(10.0, "1/h", "Eq 48", "maximum C-rate")
    # cell temperature (components/battery.py capacity_factor / resistance_factor): at the reference
    # temperature both factors are exactly 1, the report's cell
    battery_temperature: float = _p(298.15, "K", "issue 12", "cell temperature (set by conditions)",
                                    valid=Range(213.15, 333.15))
    cell_reference_temperature: float = _p(298.15, "K", "Alipour et al. 2020 (Batteries 6(3):35)",
                                           "temperature of the rated capacity and resistance",
                                           valid=Range(253.15, 333.15))
    cell_capacity_temperature_coeff: float = _p(
        0.0078, "1/K", "Alipour et al. 2020, Sec 3; issue 12 (30-50 % loss at -20 degC)",
        "capacity lost per kelvin below the reference (35 % at -20 degC)", valid=non_negative(0.02))
    cell_resistance_temperature_coeff: float = _p(
        1843.0, "K", "Zhang, Xu, Jow 2004 (Electrochim. Acta 49:1057), Arrhenius R_ct",
        "Arrhenius constant E_a/R of the cell resistance (x3 at -20 degC)", valid=non_negative(10000.0))
    # piston engine
    piston_speed_torque: float = _p(6.0, "m/s", "Sec 3.1.4", "mean piston speed of max torque v_TQ")
    piston_speed_power: float = _p(12.0, "m/s", "Sec 3.1.4, Eq 65", "mean piston speed of max power v_P")
    piston_speed_redline: float = _p(20.0, "m/s", "Sec 3.1.4", "redline mean piston speed v_max (18-20)")
    engine_power_density: float = _p(86.7 * units.HP / units.LITRE, "W/m^3", "Eq 69",
                                     "P_e,max per displacement (86.7 hp/L)", "hp/L")
    engine_mass_density: float = _p(37.53 / units.LITRE, "kg/m^3", "Eq 70",
                                    "engine mass per displacement (37.53 kg/L)", "kg/L")
    stroke_bore: float = _p(1.0, "-", "Tables 5/6 (E8)", "stroke-over-bore ratio SB")
    n_cylinders: float = _p(4.0, "-", "Tables 5/6 (E8)", "number of cylinders N_cyl")
    throttle_hover: float = _p(0.95, "-", "Tables 5/6 (E8)", "engine throttle at the hover sizing point",
                                valid=FRACTION)
    fuel_lhv: float = _p(43.71e6, "J/kg", "Tables 5/6 (E8)", "fuel lower heating value", "MJ/kg")
    fuel_density: float = _p(720.0, "kg/m^3", "Tables 5/6 (E8)", "fuel density rho_f")
    tank_mass_slope: float = _p(42.72, "g/L", "Eq 85", "fuel tank mass per litre")
    tank_mass_offset: float = _p(30.65, "g", "Eq 85", "fuel tank mass offset", valid=non_negative(30650.0))
    # real-vehicle terms (issue 25, docs/calibration.md): the report has none of them, so their defaults are
    # the report's model exactly (0 kg, fraction 1, factor 1); a calibration to published vehicles sets them
    fixed_equipment_mass: float = _p(
        0.0, "kg", "issue 25 (not in the report: calibrated to published vehicles)",
        "fixed equipment mass m_fe carried by the structure (avionics, landing gear, payload interface)",
        valid=non_negative(1000.0))
    arm_mass_per_rotor: float = _p(
        0.0, "kg", "issue 25 (booms and motor mounts: a few percent of gross per rotor on heavy-lift multirotors)",
        "arm/boom mass per rotor m_arm (N m_arm added to the carried mass)", valid=non_negative(200.0))
    pack_cell_fraction: float = _p(
        1.0, "-", "issue 25 (cell-to-pack mass ratio of Li-ion packs, 0.7-0.85)",
        "mass of the cells over the mass of the pack f_pack (housing, BMS, wiring: 1 = bare cells)",
        valid=Range(0.3, 1.0))
    usable_depth_of_discharge: float = _p(
        1.0, "-", "issue 25 (usable DoD 0.8-0.9 of a flight pack with reserve)",
        "fraction of each cell's charge the mission may use (scales Q_c at every point)", valid=Range(0.3, 1.0))
    engine_installation_factor: float = _p(
        1.0, "-", "issue 25; Raymer, Aircraft Design (installed engine 2.575 W_dry^0.922 lb: 1.65-1.9 at 50-300 lb)",
        "installed over dry engine mass k_inst (cooling, exhaust, mounts, starter)", valid=Range(1.0, 3.0))

    def replace(self, **overrides: float | str) -> Parameters:
        """A copy with some values replaced (SI floats, or quantity strings such as ``tip_speed_hover="600
        ft/s"``, read in the parameter's declared unit); unknown names raise ``KeyError``."""
        unknown = set(overrides) - set(self.names())
        if unknown:
            raise KeyError(f"unknown parameter(s) {sorted(unknown)}; allowed: {self.names()}")
        return dataclasses.replace(self, **{k: self._read(k, v) for k, v in overrides.items()})

    @classmethod
    def _read(cls, name: str, value: float | str) -> float:
        """A value in the parameter's declared unit: a float as is, a quantity string converted."""
        if not isinstance(value, str):
            return value  # type: ignore[return-value]
        unit = cls.info(name)["unit"]
        try:
            factor, vector = units.parse_unit(unit)
        except units.UnitError:  # a fit unit that is no unit expression: the number is in that unit
            return float(value)
        got = units.parse_quantity(value)
        if units.parse_unit(value.strip().split(None, 1)[1] if " " in value.strip() else "")[1] != vector:
            raise units.UnitError(f"{name}: '{value}' is not in a unit of {units.dimension_of(unit)} ({unit})")
        return got / factor

    @classmethod
    def names(cls) -> list[str]:
        """Names of all parameters, in declaration order."""
        return [f.name for f in dataclasses.fields(cls)]

    @classmethod
    def info(cls, name: str) -> dict[str, str]:
        """Unit, source, description and display unit of one parameter."""
        return dict(_metadata(cls)[name])  # KeyError for an unknown name

    @classmethod
    def range(cls, name: str) -> Range:
        """Physical range (SI) of one parameter's value, for overrides and sweeps."""
        return cls.info(name)["range"]  # type: ignore[return-value]

    def as_dict(self) -> dict[str, float]:
        """All values (SI) by name."""
        return {n: getattr(self, n) for n in self.names()}

    @functools.cached_property
    def air_density(self) -> float:
        """Air density [kg/m^3] at the condition (``rho`` scaled by the ISA ratio; = ``rho`` at sea level ISA)."""
        return float(self._condition()["air_density"])

    @functools.cached_property
    def engine_lapse(self) -> float:
        """Full-throttle piston power at the condition relative to the rating [-] (Gagg-Farrar)."""
        return float(self._condition()["engine_lapse"])

    @functools.cached_property
    def speed_of_sound(self) -> float:
        """Speed of sound [m/s] at the condition."""
        return float(self._condition()["speed_of_sound"])

    def _condition(self) -> dict[str, Any]:
        from hybridopt.components.atmosphere import flight_condition

        return flight_condition(self.rho, self.altitude, self.temperature_offset, self.engine_flat_rating_altitude)


DeSmidt2020 = Parameters()
"""The parameter set of ARL-CR-0850 (DeSmidt 2020), Tables 2, 5, 6 and the empirical fits."""


@functools.cache
def _metadata(cls: type) -> dict[str, Any]:
    """Each declared field's metadata by name (a result file asks :meth:`Parameters.info` once per parameter
    and branch; the fields of a dataclass never change)."""
    return {f.name: f.metadata for f in dataclasses.fields(cls)}
