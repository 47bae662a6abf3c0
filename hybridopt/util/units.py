"""Units: conversion factors to SI and parsing of quantity strings such as ``"400 lb"`` or ``"550 ft/s"``.

Everything inside hybridopt is SI; this module is used only at the edges (problem files, CLI, plots).
Angles are dimensionless (radians); rotational speeds are 1/s (RPM = pi/30 rad/s).
"""

from __future__ import annotations

import functools
import math
import re
from typing import Any

from hybridopt.util.suggest import did_you_mean

# conversion factors to SI (MODEL_NOTES "Units and constants")
LB = 0.45359237  # kg
FT = 0.3048  # m
INCH = 0.0254  # m
LBF = LB * 9.80665  # N (standard gravity; lbf is a force unit, the model's g is a separate parameter)
HP = 745.7  # W
KNOT = 0.514444  # m/s
MILE = 1609.344  # m
PSI = 6894.757  # Pa
RPM = math.pi / 30.0  # rad/s
MAH = 3.6  # C (1 mAh = 3.6 C; 2200 mAh = 7920 C)
MINUTE = 60.0  # s
HOUR = 3600.0  # s
LITRE = 1e-3  # m^3
DEG = math.pi / 180.0  # rad

# dimension vectors over (kg, m, s, A)
_DIMS = {
    "dimensionless": (0, 0, 0, 0),
    "mass": (1, 0, 0, 0),
    "length": (0, 1, 0, 0),
    "time": (0, 0, 1, 0),
    "current": (0, 0, 0, 1),
    "speed": (0, 1, -1, 0),
    "acceleration": (0, 1, -2, 0),
    "angular_speed": (0, 0, -1, 0),
    "force": (1, 1, -2, 0),
    "torque": (1, 2, -2, 0),
    "energy": (1, 2, -2, 0),
    "power": (1, 2, -3, 0),
    "pressure": (1, -1, -2, 0),
    "volume": (0, 3, 0, 0),
    "area": (0, 2, 0, 0),
    "density": (1, -3, 0, 0),
    "charge": (0, 0, 1, 1),
    "voltage": (1, 2, -3, -1),
    "resistance": (1, 2, -3, -2),
    "mass_flow": (1, 0, -1, 0),
    "specific_energy": (0, 2, -2, 0),
    "speed_constant": (-1, -2, 2, 1),
    "torque_constant": (1, 2, -2, -1),
}
DIMENSION_NAMES = {v: k for k, v in reversed(list(_DIMS.items()))}

# unit symbol -> (factor to SI, dimension vector)
_U: dict[str, tuple[float, tuple[int, int, int, int]]] = {}


def _reg(names: str, factor: float, dim: str) -> None:
    for n in names.split():
        _U[n] = (factor, _DIMS[dim])


_reg("kg", 1.0, "mass")
_reg("g", 1e-3, "mass")
_reg("lb lbs lbm", LB, "mass")
_reg("m", 1.0, "length")
_reg("km", 1e3, "length")
_reg("cm", 1e-2, "length")
_reg("mm", 1e-3, "length")
_reg("ft", FT, "length")
_reg("in inch", INCH, "length")
_reg("mi mile miles", MILE, "length")
_reg("nmi", 1852.0, "length")
_reg("s sec", 1.0, "time")
_reg("min", MINUTE, "time")
_reg("h hr hour hours", HOUR, "time")
_reg("A", 1.0, "current")
_reg("mA", 1e-3, "current")
_reg("kt kts knot knots", KNOT, "speed")
_reg("mph", MILE / HOUR, "speed")
_reg("kph", 1000.0 / HOUR, "speed")
_reg("rpm RPM", RPM, "angular_speed")
_reg("Hz", 2 * math.pi, "angular_speed")
_reg("rad", 1.0, "dimensionless")
_reg("deg", DEG, "dimensionless")
_reg("K", 1.0, "dimensionless")  # temperatures and their differences (affine units: units.parse_temperature)
_reg("%", 0.01, "dimensionless")
_reg("N", 1.0, "force")
_reg("kN", 1e3, "force")
_reg("lbf", LBF, "force")
_reg("J", 1.0, "energy")
_reg("kJ", 1e3, "energy")
_reg("MJ", 1e6, "energy")
_reg("Wh", 3600.0, "energy")
_reg("kWh", 3.6e6, "energy")
_reg("MWh", 3.6e9, "energy")
_reg("W", 1.0, "power")
_reg("kW", 1e3, "power")
_reg("hp Hp HP", HP, "power")
_reg("Pa", 1.0, "pressure")
_reg("kPa", 1e3, "pressure")
_reg("MPa", 1e6, "pressure")
_reg("GPa", 1e9, "pressure")
_reg("psi", PSI, "pressure")
_reg("L l litre liter litres liters", LITRE, "volume")
_reg("C", 1.0, "charge")
_reg("mAh", MAH, "charge")
_reg("Ah", 1000 * MAH, "charge")
_reg("V", 1.0, "voltage")
_reg("ohm Ohm", 1.0, "resistance")
_reg("mohm", 1e-3, "resistance")


class UnitError(ValueError):
    """A quantity string with an unknown unit or the wrong dimension."""


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_QTY = re.compile(rf"^\s*({_NUM})\s*(.*?)\s*$")
_TOKEN = re.compile(r"^([A-Za-z%]+)(?:\^?([-+]?\d+))?$")


@functools.lru_cache(maxsize=1024)  # a pure function of the text, asked for each value of a result file
def parse_unit(unit: str) -> tuple[float, tuple[int, int, int, int]]:
    """Factor to SI and dimension vector of a unit expression like ``ft/s``, ``N m``, ``kg/m^3``, ``1/s``."""
    unit = unit.strip()
    if unit in ("", "-", "1"):
        return 1.0, _DIMS["dimensionless"]
    if unit in _U:
        return _U[unit]
    factor, dim = 1.0, [0, 0, 0, 0]
    num, *dens = unit.split("/")
    for part, sign in [(num, 1)] + [(d, -1) for d in dens]:
        for tok in re.split(r"[\s*.·]+", part.strip()):
            if tok in ("", "1"):
                continue
            m = _TOKEN.match(tok)
            if not m or m.group(1) not in _U:
                raise UnitError(f"unknown unit '{tok}' in '{unit}'; {did_you_mean(m.group(1) if m else tok, _U)}"
                                f"known units: {', '.join(sorted(_U))}")
            f, d = _U[m.group(1)]
            e = sign * int(m.group(2) or 1)
            factor *= f**e
            dim = [a + e * b for a, b in zip(dim, d, strict=True)]
    return factor, tuple(dim)  # type: ignore[return-value]


def dimension_vector(dimension: str) -> tuple[int, int, int, int]:
    """The dimension vector over (kg, m, s, A) of a dimension name (``"speed"`` -> (0, 1, -1, 0))."""
    if dimension not in _DIMS:
        raise UnitError(f"unknown dimension {dimension!r}; known: {', '.join(_DIMS)}")
    return _DIMS[dimension]


def dimension_name(dim: tuple[int, int, int, int]) -> str:
    """Readable name of a dimension vector (or the vector itself); torque and energy share one vector and
    are told apart by the unit (:func:`unit_dimension`), not here."""
    return DIMENSION_NAMES.get(tuple(dim), f"kg^{dim[0]} m^{dim[1]} s^{dim[2]} A^{dim[3]}")


#: units of energy: same vector as a torque (kg m^2/s^2) but another quantity; kept apart in checks and names
_ENERGY_UNITS = ("J", "kJ", "MJ", "Wh", "kWh", "MWh")


def unit_dimension(unit: str) -> str:
    """Dimension name of a unit expression, telling energy (``Wh``, ``kWh``, ``MJ``, ``J``) from torque
    (``N m``, ``lbf ft``), which share a dimension vector."""
    dim = dimension_name(parse_unit(unit)[1])
    if dim == "torque" and any(t in _ENERGY_UNITS for t in re.split(r"[\s*.·/]+", unit.strip())):
        return "energy"
    return dim


#: a usual unit per dimension, for examples in error messages ("cruise distance needs a unit, e.g. 20 km")
EXAMPLE_UNITS = {
    "mass": "lb", "length": "km", "time": "min", "current": "A", "speed": "kt", "acceleration": "m/s^2",
    "angular_speed": "rpm", "force": "lbf", "torque": "N m", "energy": "kWh", "power": "kW", "pressure": "psi",
    "volume": "L", "area": "m^2", "density": "kg/m^3", "charge": "mAh", "voltage": "V", "resistance": "ohm",
    "mass_flow": "kg/h", "specific_energy": "Wh/kg", "speed_constant": "rpm/V", "torque_constant": "N m/A",
}
#: the noun a bare key name is completed with in messages (``cruise`` -> "cruise distance")
_NOUNS = {"length": "distance", "time": "duration", "speed": "speed", "mass": "mass", "power": "power",
          "energy": "energy", "specific_energy": "specific energy", "charge": "capacity"}


def needs_unit_message(key: str, dimension: str, value: float, unit: str | None = None) -> str:
    """The message for a bare number given where a quantity of ``dimension`` is expected, with an example in
    ``unit`` (default :data:`EXAMPLE_UNITS`): ``cruise distance needs a unit, e.g. `20 km` (a length)``."""
    parts = [p for p in re.sub(r"\[\d+\]", "", key).split(".") if p] or [key]
    noun = _NOUNS.get(dimension, "")
    # a positional last word names its parent (design.battery_mass.min -> "battery mass"); a generic one is
    # named with it (mission[0].cruise.distance -> "cruise distance")
    if parts[-1] == "to" and len(parts) > 1 and parts[-2] in ("climb", "descend"):  # the altitude reached
        parts = [*parts[:-1], "altitude"]
        words = " ".join(parts[-2:]).replace("_", " ")
    else:
        if parts[-1] in ("min", "max", "initial", "from", "to", "value") and len(parts) > 1:
            parts = parts[:-1]
        generic = parts[-1] in ("distance", "duration", "time", "speed")
        words = " ".join(parts[-2:] if generic and len(parts) > 1 else parts[-1:]).replace("_", " ")
    # a length named as a position (an altitude, a height, a radius) is not a "distance"
    positional = dimension == "length" and any(w in words for w in ("radius", "altitude", "height"))
    if noun and noun.split()[0] not in words and not positional:
        words = f"{words} {noun}"
    example = unit or ("m" if positional and "radius" not in words else EXAMPLE_UNITS.get(dimension, ""))
    what = dimension.replace("_", " ")
    if dimension == "angular_speed" and example.replace(" ", "") in ("1/h", "1/s", "1/min"):
        what = "rate per unit of time"  # a C-rate shares 1/s with an angular speed; it is not one
    return (f"{words} needs a unit, e.g. `{value:g} {example}` ({_article(what)} "
            f"{what}; a bare number is read only for dimensionless values and 0)")


def quantity_with_unit(value: Any, dimension: str, key: str, unit: str | None = None) -> float:
    """SI value of a dimensional quantity given in a problem file or a flag: a string with its unit, or 0 (the
    same in every unit); a bare non-zero number is refused with :func:`needs_unit_message` (is ``10`` a headwind
    of 10 m/s or 10 kt?). The one rule of every dimensional value (:meth:`hybridopt.inputs.checks.Ctx.number`
    applies it too). ``key`` names the value in the message; raises :class:`UnitError`."""
    if isinstance(value, bool):
        raise UnitError(f"expected a {dimension.replace('_', ' ')} with a unit, got {value!r}")
    if isinstance(value, int | float) or (isinstance(value, str) and _plain(value) is not None):
        v = float(value) if isinstance(value, int | float) else _plain(value)
        if v is not None and v != 0 and math.isfinite(v):
            raise UnitError(needs_unit_message(key, dimension, v, unit))
        return math.nan if v is None else v  # 0, or nan/inf: the caller's range check refuses those
    return parse_quantity(value, dimension)


def _plain(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def parse_quantity(text: str | float | int, dimension: str | None = None) -> float:
    """SI value of a quantity string such as ``"400 lb"``; a bare number is taken as SI.

    ``dimension`` (e.g. ``"mass"``, ``"speed"``) is checked if given; a mismatch or an unknown unit raises
    :class:`UnitError` naming what was expected.
    """
    if isinstance(text, bool):
        raise UnitError(f"expected a quantity, got {text!r}")
    if isinstance(text, int | float):
        return float(text)
    if dimension is not None and dimension not in _DIMS:
        raise UnitError(f"unknown dimension {dimension!r}; known: {', '.join(_DIMS)}")
    m = _QTY.match(str(text))
    if not m:
        raise UnitError(f"cannot read '{text}' as a number with a unit (e.g. '400 lb', '550 ft/s')")
    value, unit = float(m.group(1)), m.group(2)
    try:
        factor, dim = parse_unit(unit)
    except UnitError:
        if dimension is None:
            raise
        # the units of the expected dimension only, not every unit known
        known = units_of(dimension)
        raise UnitError(f"unknown unit '{unit}' in '{text}'; {did_you_mean(unit, known)}{dimension} units: "
                        f"{', '.join(known) or '-'} (and products / quotients / powers of units, e.g. ft/s, "
                        "kg/m^3)") from None
    named = unit_dimension(unit)
    if dimension is not None and (dim != _DIMS[dimension] or {named, dimension} == {"torque", "energy"}):
        raise UnitError(f"'{text}' is {_article(named)} {named.replace('_', ' ')}, expected "
                        f"{_article(dimension)} {dimension.replace('_', ' ')} (e.g. "
                        f"'{value:g} {EXAMPLE_UNITS.get(dimension, '')}')")
    return value * factor


def units_of(dimension: str) -> list[str]:
    """The named units of a dimension (``"mass"`` -> kg, lb, ...), sorted."""
    return sorted(u for u, (_, d) in _U.items() if d == _DIMS[dimension])


def convert(value: float, unit: str) -> float:
    """SI value expressed in ``unit`` (e.g. ``convert(181.4, "lb")``)."""
    return value / parse_unit(unit)[0]


def to_si(value: float, unit: str) -> float:
    """``value`` in ``unit`` converted to SI."""
    return value * parse_unit(unit)[0]


def dimension_of(unit: str) -> str:
    """Dimension name of a unit expression (``Wh`` an energy, ``N m`` a torque)."""
    return unit_dimension(unit)


#: affine temperature units: symbol -> (factor to K, offset [K] of an absolute reading)
_TEMPERATURE_UNITS = {"K": (1.0, 0.0), "degC": (1.0, 273.15), "°C": (1.0, 273.15), "C": (1.0, 273.15),
                      "degF": (5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0), "°F": (5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0)}


def parse_temperature(text: str | float | int, *, difference: bool) -> float:
    """Kelvin value of a temperature (``difference`` False: ``"-20 degC"``, ``"253.15 K"``, ``"-4 degF"``) or of a
    temperature difference (``difference`` True: ``"20 K"``, ``"20 degC"``; degF differences scale by 5/9).
    A temperature needs its unit (a bare number is refused, as every dimensional value of a problem file: is
    ``20`` K, degC or degF?), except a difference of 0. Raises :class:`UnitError` naming the allowed units."""
    if isinstance(text, bool):
        raise UnitError(f"expected a temperature, got {text!r}")
    if isinstance(text, str) and _plain(text) is not None:  # the command line's '0' is the file's 0
        text = _plain(text)  # type: ignore[assignment]
    if isinstance(text, int | float):
        if difference and text == 0:
            return 0.0
        example = f"{text:g} K" if difference else f"{text:g} degC"
        raise UnitError(f"a temperature{' difference' if difference else ''} needs a unit, e.g. `{example}` "
                        "(K, degC or degF)")
    m = _QTY.match(str(text))
    unit = m.group(2).strip() if m else ""
    if not m or unit not in _TEMPERATURE_UNITS:
        allowed = "K, degC, degF"
        raise UnitError(f"cannot read '{text}' as a temperature{' difference' if difference else ''} "
                        f"(a number with one of {allowed}, e.g. '{'20 K' if difference else '-20 degC'}')")
    factor, offset = _TEMPERATURE_UNITS[unit]
    value = float(m.group(1)) * factor
    return value if difference else value + offset
