"""Tests of hybridopt.util.units: conversion constants (MODEL_NOTES "Units and constants") and quantity parsing."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hybridopt.util import units
from hybridopt.util.units import UnitError, convert, parse_quantity, to_si

# --- conversion constants -----------------------------------------------------------------------------------


@pytest.mark.parametrize(("const", "value"), [
    (units.LB, 0.45359237),  # 1 lb = 0.45359237 kg (exact by definition)
    (units.FT, 0.3048),  # 1 ft = 0.3048 m (exact)
    (units.HP, 745.7),  # 1 hp = 745.7 W (MODEL_NOTES; not 750 W, see R1)
    (units.PSI, 6894.757),  # 1 psi = 6894.757 Pa
    (units.MILE, 1609.344),  # 1 mile = 1609.344 m (exact)
    (units.KNOT, 0.514444),  # 1 knot = 0.514444 m/s
    (units.RPM, math.pi / 30),  # 1 RPM = pi/30 rad/s
    (units.MINUTE, 60.0),  # 1 min = 60 s
    (units.LITRE, 1e-3),  # 1 L = 1e-3 m^3
    (units.INCH, 0.0254),  # 1 in = 0.0254 m (exact; Eq 20 uses inches)
    (units.DEG, math.pi / 180),  # 1 deg = pi/180 rad
], ids=["lb", "ft", "hp", "psi", "mile", "knot", "rpm", "min", "litre", "inch", "deg"])
def test_constants_match_model_notes(const, value):
    # MODEL_NOTES "Units and constants": the constants are stated exactly -> equality to round-off (1e-15)
    assert const == pytest.approx(value, rel=1e-15)


def test_mah_2200_is_7920_coulomb():
    # MODEL_NOTES: 2200 mAh = 7920 C (1 mAh = 3.6 C); exact up to round-off
    assert 2200 * units.MAH == pytest.approx(7920.0, rel=1e-15)
    assert parse_quantity("2200 mAh", "charge") == pytest.approx(7920.0, rel=1e-15)


# --- parse_quantity ---------------------------------------------------------------------------------------

PARSE_CASES = [
    ("400 lb", "mass", 400 * 0.45359237),  # 181.436948 kg
    ("550 ft/s", "speed", 167.64),  # Table 2 tip speed, 550 * 0.3048
    ("6 min", "time", 360.0),
    ("100 hp", "power", 74570.0),
    ("5000 RPM", "angular_speed", 5000 * math.pi / 30),  # 523.599 rad/s
    ("125000 psi", "pressure", 125000 * 6894.757),  # 861.845 MPa
    ("2200 mAh", "charge", 7920.0),
    ("1.5 L", "volume", 1.5e-3),
    ("60 knots", "speed", 60 * 0.514444),  # 30.867 m/s
    ("25 mi", "length", 25 * 1609.344),
    ("10 deg", "dimensionless", math.radians(10.0)),
    ("1.225 kg/m^3", "density", 1.225),
    ("10 N m", "torque", 10.0),
]


@pytest.mark.parametrize(("text", "dim", "si"), PARSE_CASES, ids=[c[0] for c in PARSE_CASES])
def test_parse_quantity(text, dim, si):
    # value * factor: one or two float multiplications -> round-off, 1e-14
    assert parse_quantity(text) == pytest.approx(si, rel=1e-14)
    assert parse_quantity(text, dim) == pytest.approx(si, rel=1e-14)
    assert units.dimension_of(text.split(" ", 1)[1]) == dim


def test_energy_and_specific_energy_units_have_their_own_names():
    # N m and J share a dimension vector; the unit tells a torque from an energy (Wh was once "a torque")
    assert units.dimension_of("N m") == "torque"
    assert units.dimension_of("Wh") == units.dimension_of("kWh") == units.dimension_of("MJ") == "energy"
    assert units.dimension_of("Wh/kg") == units.dimension_of("MJ/kg") == "specific_energy"
    assert parse_quantity("1 kWh", "energy") == 3.6e6  # 1000 Wh x 3600 s/h
    assert parse_quantity("250 Wh/kg", "specific_energy") == pytest.approx(9.0e5, rel=1e-15)  # 250 x 3600
    assert parse_quantity("43.71 MJ/kg", "specific_energy") == pytest.approx(43.71e6, rel=1e-15)
    with pytest.raises(UnitError, match="'10 J' is an energy, expected a torque"):
        parse_quantity("10 J", "torque")
    with pytest.raises(UnitError, match="'5 Wh' is an energy, expected a torque"):
        parse_quantity("5 Wh", "torque")
    with pytest.raises(UnitError, match="is a torque, expected an energy"):
        parse_quantity("10 N m", "energy")


def test_energy_units_have_the_energy_kind():
    from hybridopt.util.quantities import kind_of_unit

    assert [kind_of_unit(u) for u in ("Wh", "kWh", "MJ", "N m", "Wh/kg")] == ["energy"] * 3 + ["torque", "specific"]


def test_charge_units():
    # a cell capacity: 2200 mAh = 2.2 A h = 7920 C (1 A h = 3600 C)
    for text in ("2200 mAh", "2.2 Ah", "2.2 A h", "7920 C", "2200 mA h"):
        assert parse_quantity(text, "charge") == pytest.approx(7920.0, rel=1e-12), text


def test_bare_number_message_names_quantity_dimension_and_example():
    assert units.needs_unit_message("mission[1].cruise", "length", 20) == (
        "cruise distance needs a unit, e.g. `20 km` (a length; a bare number is read only for dimensionless "
        "values and 0)")
    assert units.needs_unit_message("mission[0].hover", "time", 5).startswith("hover duration needs a unit, "
                                                                               "e.g. `5 min`")
    assert units.needs_unit_message("design.battery_mass", "mass", 800).startswith("battery mass needs a unit")


def test_compound_units():
    assert parse_quantity("3 m/s^2", "acceleration") == pytest.approx(3.0, rel=1e-15)
    assert parse_quantity("86.7 hp/L") == pytest.approx(86.7 * 745.7 / 1e-3, rel=1e-14)  # Eq 69 density
    assert parse_quantity("12 1/s", "angular_speed") == 12.0
    assert parse_quantity("2 kg m^2") == 2.0
    assert parse_quantity("1 lbf", "force") == pytest.approx(0.45359237 * 9.80665, rel=1e-15)  # std gravity


@pytest.mark.parametrize("text", ["400", "  400  ", "4e2", "+400.0"])
def test_bare_number_string_is_si(text):
    assert parse_quantity(text) == 400.0
    assert parse_quantity(text, "dimensionless") == 400.0


@pytest.mark.parametrize("x", [400, 400.0, 1.5e-3, -2.0])
def test_bare_number_is_si(x):
    assert parse_quantity(x) == float(x)
    assert isinstance(parse_quantity(x), float)
    # a bare number is taken as SI even if a dimension is requested (no unit to check)
    assert parse_quantity(x, "mass") == float(x)


# --- errors -------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(("text", "expected", "got"), [
    ("400 lb", "length", "mass"),
    ("550 ft/s", "mass", "speed"),
    ("6 min", "speed", "time"),
    ("100 hp", "torque", "power"),
    ("10 N m", "power", "torque"),
    ("1.5 L", "area", "volume"),
])
def test_dimension_mismatch_names_the_expected_dimension(text, expected, got):
    with pytest.raises(UnitError) as exc:
        parse_quantity(text, expected)
    msg = str(exc.value)
    assert f"expected {'an' if expected[0] in 'aeiou' else 'a'} {expected}" in msg
    assert got in msg
    assert text in msg


@pytest.mark.parametrize(("text", "bad"), [("400 furlongs", "furlongs"), ("5 parsec/s", "parsec"),
                                           ("3 kg/fortnight", "fortnight"), ("1 slug", "slug")])
def test_unknown_unit_names_the_unit(text, bad):
    with pytest.raises(UnitError, match=f"unknown unit '{bad}'"):
        parse_quantity(text)
    with pytest.raises(UnitError, match=bad):
        parse_quantity(text, "mass")


@pytest.mark.parametrize("text", ["", "lb", "four hundred lb", "--3 kg"])
def test_unreadable_quantity_raises(text):
    with pytest.raises(UnitError):
        parse_quantity(text)


def test_bool_is_not_a_quantity():
    with pytest.raises(UnitError):
        parse_quantity(True)


def test_unit_error_is_a_value_error():
    assert issubclass(UnitError, ValueError)


# --- convert / to_si ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(("value", "unit", "si"), [
    (181.436948, "lb", 400.0),
    (167.64, "ft/s", 550.0),
    (74570.0, "hp", 100.0),
    (7920.0, "mAh", 2200.0),
    (360.0, "min", 6.0),
    (5000 * math.pi / 30, "RPM", 5000.0),
])
def test_convert_known_values(value, unit, si):
    # one division by an exact-ish factor -> round-off (and 9 digits typed for the lb case)
    assert convert(value, unit) == pytest.approx(si, rel=1e-9)


@settings(max_examples=200, deadline=None)
@given(x=st.floats(1e-6, 1e9), unit=st.sampled_from(["lb", "ft", "hp", "psi", "mi", "knots", "RPM", "mAh",
                                                     "min", "L", "deg", "ft/s", "kg/m^3", "N m", "hp/L",
                                                     "g", "in", "kW", "GPa", "mph"]))
def test_convert_round_trip(x, unit):
    # multiply then divide by the same factor: 2 roundings, rel 1e-14
    assert convert(to_si(x, unit), unit) == pytest.approx(x, rel=1e-14)
    assert to_si(convert(x, unit), unit) == pytest.approx(x, rel=1e-14)
    assert parse_quantity(f"{x!r} {unit}") == pytest.approx(to_si(x, unit), rel=1e-14)
