"""Tests of hybridopt.components.parameters: DeSmidt2020 against Tables 2/5/6 of ARL-CR-0850 (E8 row shift undone), in
SI."""

from __future__ import annotations

import dataclasses
import math

import pytest

from hybridopt.components.gears import contact_coefficient, gear_mass_constant, mass_constant_of
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util import units

P = DeSmidt2020

# (name, SI value, where it comes from). The tables state these values; unit conversions use the MODEL_NOTES
# constants, so each check is exact up to round-off (rel 1e-12).
TABLE_VALUES = [
    ("g", 9.81, "Tables 2/5/6"),
    ("rho", 1.225, "Tables 2/5/6"),
    ("lift_slope", 5.7, "Table 2"),
    ("cd0", 0.008, "Table 2"),
    ("solidity", 0.12, "Table 2"),
    ("theta_75", math.radians(10.0), "Table 2: 10 deg"),
    ("tip_speed_hover", 167.64, "Table 2: 550 ft/s"),
    ("n_blades", 4.0, "Table 2"),
    ("gear_efficiency", 0.97, "Tables 2/5/6"),
    ("pressure_angle", math.radians(20.0), "Table 2: 20 deg"),
    ("gear_density", 7870.0, "Table 5 (E8)"),
    ("gear_modulus", 200e9, "Table 5 (E8): 200 GPa"),
    ("gear_poisson", 0.29, "Table 5 (E8)"),
    ("gear_contact_strength", 125000 * 6894.757, "Table 5 (E8): 125000 psi"),
    ("fuel_lhv", 43.71e6, "Table 5 (E8): 43.71 MJ/kg"),
    ("fuel_density", 720.0, "Table 5 (E8)"),
    ("throttle_hover", 0.95, "Table 5 (E8)"),
    ("n_cylinders", 4.0, "Table 5 (E8)"),
    ("stroke_bore", 1.0, "Table 5 (E8)"),
    ("cell_voltage", 3.7, "Table 2: 3.7 V"),
    ("cell_resistance", 6.0e-3, "Table 2: 6 mOhm"),
    ("cell_capacity", 7920.0, "Table 2: 2200 mAh"),
    ("cell_mass", 0.06333, "Table 2: 63.33 g"),
    ("esc_efficiency", 0.85, "Table 2"),
    ("motor_current_max", 400.0, "Table 2"),
    ("structural_fraction", 0.25, "Table 2"),
    ("generator_copper_coeff", 0.25, "Table 6 (E6)"),
    ("motor_copper_coeff", 0.25, "E6 default"),
    ("c_rate_max", 10.0, "Eq 48"),
    ("stage_ratio_min", 0.2, "Eq 81-a"),
    ("stage_ratio_max", 2.0, "Eq 81-b"),
]


@pytest.mark.parametrize(("name", "value", "source"), TABLE_VALUES, ids=[t[0] for t in TABLE_VALUES])
def test_table_values_si(name, value, source):
    assert getattr(P, name) == pytest.approx(value, rel=1e-12)  # stated values, conversion round-off only


def test_table_values_in_report_units():
    # the same numbers read back in the report's units (one division each -> rel 1e-12)
    assert P.tip_speed_hover / units.FT == pytest.approx(550.0, rel=1e-12)
    assert math.degrees(P.theta_75) == pytest.approx(10.0, rel=1e-12)
    assert P.gear_contact_strength / units.PSI == pytest.approx(125000.0, rel=1e-12)
    assert P.cell_capacity / units.MAH == pytest.approx(2200.0, rel=1e-12)
    assert P.gear_modulus / 1e9 == pytest.approx(200.0, rel=1e-12)


def test_e8_row_shift_is_undone():
    # E8: the printed Table 5 right column is shifted one row (e.g. rho_g would read 200 GPa); the shifted
    # values must not appear in the wrong places
    assert P.gear_density == 7870.0 and P.gear_modulus == 200e9 and P.gear_poisson == 0.29
    assert P.stroke_bore == 1.0 and P.n_cylinders == 4.0 and P.throttle_hover == 0.95
    assert P.fuel_lhv == 43.71e6 and P.fuel_density == 720.0


def test_fit_coefficients():
    # coefficients of the empirical fits as printed in their equations: exact literals
    assert P.drag_area_coeff == pytest.approx(0.015 * 0.6, rel=1e-15)  # Eq 3
    assert (P.rotor_mass_p1, P.rotor_mass_p2, P.rotor_mass_p3) == (0.1207, -0.5122, 0.0)  # Eq 20
    assert (P.machine_mass_coeff, P.machine_mass_exp, P.machine_kv_coeff) == (0.137, 0.8587, 170.0)  # Eq 23/24
    assert (P.esc_mass_slope, P.esc_mass_offset) == (0.052, 5.747)  # Eq 52
    assert (P.tank_mass_slope, P.tank_mass_offset) == (42.72, 30.65)  # Eq 85
    assert P.gear_service_factor == pytest.approx(3.12, rel=1e-14)  # E7: 1.5*1.3*1.0*1.6*1.0
    assert P.engine_power_density * units.LITRE / units.HP == pytest.approx(86.7, rel=1e-12)  # Eq 69
    assert P.engine_mass_density * units.LITRE == pytest.approx(37.53, rel=1e-12)  # Eq 70


def test_gear_mass_constant():
    # MODEL_NOTES E7: rho_g pi kappa = 0.01123 kg/(N m); the note quotes 4 digits -> rel 1e-4
    assert mass_constant_of(P) == pytest.approx(0.01123, rel=1e-4)
    # and by hand from E7's formula: C_p^2 / (s_fc^2 cos(phi) sin(phi)) * 3.12 * rho_g * pi (round-off, 1e-12)
    phi = math.radians(20.0)
    cp2 = 200e9 / (2 * math.pi * (1 - 0.29**2))
    by_hand = 7870 * math.pi * cp2 / ((125000 * 6894.757) ** 2 * math.cos(phi) * math.sin(phi)) * 3.12
    assert mass_constant_of(P) == pytest.approx(by_hand, rel=1e-12)
    assert contact_coefficient() ** 2 == pytest.approx(cp2, rel=1e-12)  # Eq 34
    assert gear_mass_constant() == pytest.approx(mass_constant_of(P), rel=1e-15)  # same function


def test_gear_mass_constant_follows_overrides():
    # rho_g pi kappa is linear in rho_g and in the service factor, ~ 1/s_fc^2 (exact algebra, 1e-12)
    k = mass_constant_of(P)
    assert mass_constant_of(P.replace(gear_density=2 * 7870.0)) == pytest.approx(2 * k, rel=1e-12)
    assert mass_constant_of(P.replace(gear_strength_modifier=2.0)) == pytest.approx(k / 4, rel=1e-12)
    assert mass_constant_of(P.replace(gear_service_factor=1.0)) == pytest.approx(k / 3.12, rel=1e-12)


def test_replace():
    q = P.replace(rho=1.0, cell_mass=0.05)
    assert isinstance(q, Parameters)
    assert q.rho == 1.0 and q.cell_mass == 0.05
    assert q.g == P.g and q.tip_speed_hover == P.tip_speed_hover  # others untouched
    assert P.rho == 1.225 and P.cell_mass == 0.06333  # the original is not modified
    assert q != P and P.replace() == P


def test_replace_rejects_unknown_names():
    with pytest.raises(KeyError, match="not_a_parameter"):
        P.replace(not_a_parameter=1.0)
    with pytest.raises(KeyError, match="rhoo"):
        P.replace(rho=1.0, rhoo=1.0)  # one typo rejects the whole call


def test_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        P.rho = 1.0  # type: ignore[misc]


def test_every_field_has_metadata():
    names = Parameters.names()
    assert len(names) == len(set(names)) == len(dataclasses.fields(Parameters))
    for name in names:
        info = Parameters.info(name)
        for key in ("unit", "source", "doc", "user_unit"):
            assert isinstance(info.get(key), str) and info[key], f"{name} lacks {key}"


@pytest.mark.parametrize("name", Parameters.names())
def test_user_unit_is_parseable_and_consistent(name):
    # display unit and SI unit must have the same dimension, so a user value in user_unit converts to SI
    info = Parameters.info(name)
    if info["unit"] == info["user_unit"]:
        return
    assert units.dimension_of(info["user_unit"]) == units.dimension_of(info["unit"])


def test_info_and_as_dict():
    assert Parameters.info("tip_speed_hover")["user_unit"] == "ft/s"
    assert Parameters.info("cell_capacity")["unit"] == "C"
    with pytest.raises(KeyError):
        Parameters.info("nope")
    d = P.as_dict()
    assert list(d) == Parameters.names()
    assert d["gear_density"] == 7870.0
