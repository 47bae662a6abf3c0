"""'Did you mean' suggestions for typos, and allowed-value lists limited to the architecture at hand."""

from __future__ import annotations

import pytest

from hybridopt.components.parameters import DeSmidt2020
from hybridopt.inputs.checks import architecture_parameters
from hybridopt.inputs.problem import ProblemError, problem_from_dict
from hybridopt.util import units
from hybridopt.util.suggest import close_matches, did_you_mean

BASE = {"architecture": "battery_electric", "payload": "400 lb", "design": {"battery_mass": "800 lb"},
        "branches": {"n_rotors": 4, "drive": "geared"}}


def message(**changes) -> str:
    with pytest.raises(ProblemError) as e:
        problem_from_dict({**BASE, **changes})
    return str(e.value)


def test_close_matches_best_first_and_nothing_for_nonsense():
    assert close_matches("hoover", ["hover", "cruise", "reserve", "payload_change"]) == ["hover"]
    assert close_matches("xyzzy", ["hover", "cruise"]) == []
    assert did_you_mean("LB", ["lb", "kg"]) == "did you mean 'lb'? "  # a case slip is always offered
    assert did_you_mean("xyzzy", ["hover"]) == ""


def test_mistyped_segment_type_key_quantity_and_unit():
    seg = message(mission=[{"hoover": "2 min"}, {"cruise": {"distance": "10 km"}}])
    assert "mission[0]: did you mean 'hover'?" in seg
    dur = message(mission=[{"hover": {"duraton": "2 min"}}, {"cruise": {"distance": "10 km", "sped": "60 kt"}}])
    assert "mission[0].hover: unknown key(s) ['duraton']; did you mean 'duration'?" in dur
    assert "did you mean 'speed'?" in message(mission=[{"cruise": {"distance": "10 km", "sped": "60 kt"}}])
    assert "did you mean 'rate'?" in message(mission=[{"climb": {"to": "100 m", "rate": "2 m/s", "rat": 1}}])
    assert "did you mean 'objective'?" in message(objectve="range")
    assert "did you mean 'hover_endurance'?" in message(constraints=["hover_endurence >= 10 min"])
    assert "did you mean 'gross_mass'?" in message(objective={"minimize": "gross_mas"})
    unit = message(payload="400 lbz")
    assert "unknown unit 'lbz'" in unit and "did you mean 'lb'" in unit
    assert "mass units: g, kg, lb, lbm, lbs" in unit and "mph" not in unit  # the units of a mass only
    assert "did you mean 'battery_electric'?" in message(architecture="battery_electic")
    assert "did you mean 'gear_ratio'?" in message(design={"gear_ration": 0.3})
    with pytest.raises(units.UnitError, match="did you mean 'mi'"):
        units.parse_quantity("5 mii", "length")


def test_unknown_override_lists_the_architectures_parameters_only():
    be = message(overrides={"structual_fraction": 0.3})
    assert "overrides.structual_fraction: unknown parameter; did you mean 'structural_fraction'" in be
    allowed = be.split("model: ", 1)[1]
    names = set(allowed.split(", "))
    assert {"cell_mass", "structural_fraction", "motor_copper_coeff"} <= names
    assert not names & {"fuel_lhv", "throttle_hover", "n_cylinders", "generator_copper_coeff"}  # engine-only
    assert len(names) < len(DeSmidt2020.names())
    ic = message(architecture="ic_engine", overrides={"fuel_lvh": 1.0}, design={}, branches={})
    ic_names = set(ic.split("model: ", 1)[1].split(", "))
    assert "did you mean 'fuel_lhv'?" in ic and "fuel_lhv" in ic_names and "cell_mass" not in ic_names


@pytest.mark.parametrize("arch", ["battery_electric", "ic_engine", "series_hybrid"])
def test_each_listed_parameter_is_one_the_model_depends_on(arch):
    used = architecture_parameters(arch)
    assert set(used) <= set(DeSmidt2020.names())
    assert "n_blades" not in used  # declared "not used by the model" in the parameter set
    assert {"g", "rho", "structural_fraction", "tip_speed_hover"} <= set(used)
