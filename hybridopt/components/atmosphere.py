"""The International Standard Atmosphere (ISO 2533:1975; ICAO Doc 7488/3), troposphere and lower stratosphere
(0-20 km geopotential altitude), with a temperature offset (an "ISA + dT" day), and the piston-engine power lapse.

The report (ARL-CR-0850) flies at one density, rho = 1.225 kg/m^3 (Tables 2/5/6), which is the ISA sea-level
value: at ``altitude = 0`` and ``temperature_offset = 0`` every function here returns the report's conditions.

Convention of an offset day: the pressure is the ISA pressure at the (pressure) altitude and only the
temperature is shifted, so the density is p / (R T) with T = T_ISA(h) + dT (the usual performance-engineering
convention; e.g. Gudmundsson, *General Aviation Aircraft Design*, 2014, Sec 16.3).

Every function accepts floats, numpy arrays and CasADi symbols alike; SI units throughout.
"""

from __future__ import annotations

from hybridopt.util.elementary import Scalar, exp, sqrt, where

#: ISA constants (ISO 2533:1975 Table 1)
SEA_LEVEL_TEMPERATURE = 288.15  # T0 [K]
SEA_LEVEL_PRESSURE = 101325.0  # p0 [Pa]
SEA_LEVEL_DENSITY = 1.225  # rho0 [kg/m^3] (1.2250 to 5 digits: p0 / (R T0))
GAS_CONSTANT = 287.05287  # specific gas constant of dry air R [J/(kg K)]
GRAVITY = 9.80665  # standard gravity g0 [m/s^2]
LAPSE_RATE = -0.0065  # troposphere temperature gradient [K/m]
TROPOPAUSE = 11000.0  # [m]
TROPOPAUSE_TEMPERATURE = SEA_LEVEL_TEMPERATURE + LAPSE_RATE * TROPOPAUSE  # 216.65 K
TROPOPAUSE_PRESSURE = SEA_LEVEL_PRESSURE * (TROPOPAUSE_TEMPERATURE / SEA_LEVEL_TEMPERATURE) ** (
    -GRAVITY / (GAS_CONSTANT * LAPSE_RATE))  # 22632.06 Pa
CEILING = 20000.0  # top of the isothermal layer modelled here [m]
GAMMA = 1.4  # ratio of specific heats of air [-]

#: Gagg-Farrar piston power lapse constant (Gagg and Farrar, "Altitude performance of aircraft engines equipped
#: with gear-driven superchargers", SAE Journal 1934; as in Gudmundsson 2014, Eq 7-16): P/P_SL = (sigma - c)/(1 - c)
GAGG_FARRAR_C = 0.117


def isa_temperature(altitude: Scalar) -> Scalar:
    """ISA temperature T_ISA(h) [K] at geopotential ``altitude`` h [m] (0..20 km: troposphere, then isothermal)."""
    return where(altitude <= TROPOPAUSE, SEA_LEVEL_TEMPERATURE + LAPSE_RATE * altitude, TROPOPAUSE_TEMPERATURE)


def pressure(altitude: Scalar) -> Scalar:
    """ISA static pressure p(h) [Pa] at ``altitude`` [m] (hydrostatic, ISO 2533 Eqs 12-13); independent of the
    temperature offset by the offset-day convention."""
    tropo = SEA_LEVEL_PRESSURE * (isa_temperature(altitude) / SEA_LEVEL_TEMPERATURE) ** (
        -GRAVITY / (GAS_CONSTANT * LAPSE_RATE))
    strato = TROPOPAUSE_PRESSURE * exp(-GRAVITY * (altitude - TROPOPAUSE) / (GAS_CONSTANT * TROPOPAUSE_TEMPERATURE))
    return where(altitude <= TROPOPAUSE, tropo, strato)


def temperature(altitude: Scalar, temperature_offset: Scalar = 0.0) -> Scalar:
    """Static air temperature T = T_ISA(h) + dT [K]; ``temperature_offset`` dT [K]."""
    return isa_temperature(altitude) + temperature_offset


def density(altitude: Scalar, temperature_offset: Scalar = 0.0) -> Scalar:
    """Air density rho = p(h) / (R (T_ISA(h) + dT)) [kg/m^3] (ideal gas, ISO 2533 Eq 3)."""
    return pressure(altitude) / (GAS_CONSTANT * temperature(altitude, temperature_offset))


def speed_of_sound(altitude: Scalar, temperature_offset: Scalar = 0.0) -> Scalar:
    """Speed of sound a = sqrt(gamma R T) [m/s] (ISO 2533 Eq 18)."""
    return sqrt(GAMMA * GAS_CONSTANT * temperature(altitude, temperature_offset))


def density_ratio(altitude: Scalar, temperature_offset: Scalar = 0.0) -> Scalar:
    """sigma = rho / rho_0 [-], rho_0 the ISA sea-level density."""
    return density(altitude, temperature_offset) / SEA_LEVEL_DENSITY


def piston_power_lapse(sigma: Scalar, *, critical_sigma: Scalar = 1.0, c: float = GAGG_FARRAR_C) -> Scalar:
    """Full-throttle power of a piston engine relative to its rating, P/P_rated [-], by Gagg-Farrar.

    ``sigma`` density ratio rho/rho_0 [-] of the flight condition; ``critical_sigma`` the density ratio at which
    the engine keeps its rated power (1: naturally aspirated, rated at ISA sea level; below 1: a turbo- or
    supercharged engine flat-rated up to that density, lapsing like a naturally aspirated one above it).
    Returns (sigma/sigma_c - c)/(1 - c), and 1 where sigma >= sigma_c (the flat-rated band; a denser day is
    not credited with more power than the rating, which the report's sizing at throttle 0.95 assumes).
    """
    ratio = sigma / critical_sigma
    return where(ratio >= 1.0, 1.0 + 0 * ratio, (ratio - c) / (1.0 - c))


def relative_density(altitude: Scalar, temperature_offset: Scalar = 0.0) -> Scalar:
    """rho(h, dT) / rho(0, 0) [-]: the density ratio relative to this module's own sea-level ISA density.

    Exactly 1.0 at ``altitude = 0``, ``temperature_offset = 0`` (the same float operations in numerator and
    denominator), so a model density ``rho_SL * relative_density(h, dT)`` reproduces ``rho_SL`` bit for bit at
    sea level ISA. ``altitude`` [m], ``temperature_offset`` [K].
    """
    return density(altitude, temperature_offset) / density(0.0, 0.0)


def flight_condition(sea_level_density: Scalar, altitude: Scalar, temperature_offset: Scalar,
                     flat_rating_altitude: Scalar = 0.0) -> dict[str, Scalar]:
    """The air at a flight condition as the model uses it.

    ``sea_level_density`` the model's sea-level ISA density rho_SL [kg/m^3] (the report's 1.225); ``altitude``
    h [m]; ``temperature_offset`` dT [K]; ``flat_rating_altitude`` h_c [m], the ISA altitude up to which a
    turbo- or supercharged piston engine keeps its rated power (0: naturally aspirated).
    Returns ``air_density`` rho_SL rho(h, dT)/rho(0, 0) [kg/m^3], ``engine_lapse`` (Gagg-Farrar,
    :func:`piston_power_lapse`, at sigma = rho(h, dT)/rho(0, 0) with sigma_c = rho(h_c, 0)/rho(0, 0)) [-]
    and ``speed_of_sound`` a(h, dT) [m/s]. At h = 0, dT = 0, h_c = 0 these are exactly rho_SL and 1.
    """
    sigma = relative_density(altitude, temperature_offset)
    return {"air_density": sea_level_density * sigma,
            "engine_lapse": piston_power_lapse(sigma, critical_sigma=relative_density(flat_rating_altitude)),
            "speed_of_sound": speed_of_sound(altitude, temperature_offset)}
