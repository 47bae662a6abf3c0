"""Admissible ranges of problem inputs: the one place that says which values mean something physically.

Used by the problem-file checks (:mod:`hybridopt.inputs.checks`), the CLI and, through
:class:`Range` metadata, by the parameter set (:mod:`hybridopt.components.parameters`). Everything here is SI.
docs/problem-files.md ("Limits") lists the same numbers; keep the two together.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: largest accepted problem file [bytes]; pure-Python YAML parses this in well under a second
MAX_FILE_BYTES = 256 * 1024
#: deepest accepted nesting of YAML collections (aliases included); problem files need about 6
MAX_YAML_DEPTH = 50
#: most YAML aliases (``*name``) in one file
MAX_YAML_ALIASES = 100
#: most YAML nodes after alias expansion (a shipped file has about 100)
MAX_YAML_NODES = 10_000
#: most points of a sweep (the product of its axes), an off-design sweep or a Pareto front, unless confirmed
MAX_SWEEP_POINTS = 100_000
#: most multi-start solves per branch
MAX_MULTISTART = 1_000
#: a parameter with no declared range must be positive and at most this many times its report value
PARAMETER_FACTOR = 1e3


@dataclass(frozen=True)
class Range:
    """An interval of admissible SI values; ``lo_open`` / ``hi_open`` exclude the end points."""

    lo: float
    hi: float
    lo_open: bool = False
    hi_open: bool = False

    def __contains__(self, value: float) -> bool:
        if not math.isfinite(value):
            return False
        above = value > self.lo if self.lo_open else value >= self.lo
        below = value < self.hi if self.hi_open else value <= self.hi
        return above and below

    def text(self, unit: str = "") -> str:
        """Interval notation with a unit, e.g. ``(0 kg, 1e+05 kg]``."""
        u = f" {unit}" if unit else ""
        return f"{'(' if self.lo_open else '['}{self.lo:g}{u}, {self.hi:g}{u}{')' if self.hi_open else ']'}"


def positive(hi: float) -> Range:
    """(0, hi]: a quantity only a positive value of which is physical."""
    return Range(0.0, hi, lo_open=True)


def non_negative(hi: float) -> Range:
    """[0, hi]."""
    return Range(0.0, hi)


FRACTION = Range(0.0, 1.0, lo_open=True)  # (0, 1]: efficiencies, throttle, fuel fraction
OPEN_FRACTION = Range(0.0, 1.0, lo_open=True, hi_open=True)  # (0, 1): structural fraction, solidity

#: largest magnitude of a quantity of each dimension anywhere in a problem file (SI); "absurdly large" above
DIMENSION_CAPS = {
    "mass": 1e5,  # kg: 100 t, far above any multirotor
    "time": 1e6,  # s: about 11.6 days
    "length": 1e7,  # m: 10 000 km (the NLP's bound on a free distance)
    "speed": 300.0,  # m/s: about Mach 0.9
    "angular_speed": 1e5 * math.pi / 30,  # rad/s: 100 000 rpm
    "power": 1e8,  # W: 100 MW
    "current": 1e5,  # A
    "volume": 10.0,  # m^3
    "mass_flow": 100.0,  # kg/s
}
#: cap of a quantity of any other dimension (and of dimensionless constraint values)
GENERIC_CAP = 1e12
UNITS_SI = {"mass": "kg", "time": "s", "length": "m", "speed": "m/s", "angular_speed": "rad/s", "power": "W",
            "current": "A", "volume": "m^3", "mass_flow": "kg/s"}
#: gear ratios above this are outside the gear model (Eq 81); below it any positive ratio is computable
GEAR_RATIO_MAX = 2.0


def cap(dimension: str) -> float:
    """Largest magnitude accepted for a quantity of ``dimension`` (SI)."""
    return DIMENSION_CAPS.get(dimension, GENERIC_CAP)


def quantity_range(dimension: str, zero_ok: bool = False) -> Range:
    """Admissible range of a positive quantity (a mass, a duration, a distance...) of ``dimension``."""
    return non_negative(cap(dimension)) if zero_ok else positive(cap(dimension))


def design_range(name: str, dimension: str) -> Range:
    """Admissible range of a design variable wherever it appears (fixed, bounds, initial, sweep, ``--set``).

    The architecture's default bounds are only the search box of a free variable; a user may widen them up to
    this range: fractions in [0, 1), gear ratios in (0, 2] (Eq 81), durations in [0, cap] (0 = no segment),
    every other quantity positive up to its dimension's cap.
    """
    if dimension == "dimensionless" and "fraction" in name:
        return Range(0.0, 1.0, hi_open=True)
    if dimension == "dimensionless" and "ratio" in name:
        return positive(GEAR_RATIO_MAX)
    if dimension == "dimensionless":
        return positive(GENERIC_CAP)
    return quantity_range(dimension, zero_ok=dimension == "time")


def parameter_range(value: float, declared: Range | None) -> Range:
    """Admissible range of a model parameter: the declared one, else (0, PARAMETER_FACTOR * report value]."""
    if declared is not None:
        return declared
    return positive(PARAMETER_FACTOR * abs(value) if value else PARAMETER_FACTOR)
