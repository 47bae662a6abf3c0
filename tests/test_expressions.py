"""Custom objectives and constraints as expressions (hybridopt.util.expressions), in problem files and in Python, and
the one options vocabulary (the Python option names are the problem-file keys)."""

from __future__ import annotations

import math
import warnings

import casadi as ca
import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.architectures import ic_engine as ic
from hybridopt.architectures import series_hybrid as sh
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs.problem import ProblemError, problem_from_dict
from hybridopt.solvers.orchestrator import get_solver, parameter_values, solve
from hybridopt.util import expressions as E
from hybridopt.util import units

DIMS = {**be.QUANTITIES, "mission_time": "time"}
GEARED = be.Branch(n_rotors=4, geared=True)
LB = units.LB


# --- parsing, dimensions, evaluation ------------------------------------------------------------------------
def test_dimension_of_expressions():
    assert E.parse("range / gross_mass", DIMS).dimension_name == "kg^-1 m^1"
    assert E.parse("range / mission_time", DIMS).dimension_name == "speed"
    assert E.parse("hover.battery_power / hover.motor_current", DIMS).dimension_name == "voltage"
    assert E.parse("sqrt(rotor_diameter ** 2)", DIMS).dimension_name == "length"
    assert E.parse("-2 * range + range", DIMS).names == ("range",)


def test_kind_of_an_expression_follows_its_dimension():
    from hybridopt.util.quantities import kind_of

    assert kind_of("range / mission_time") == "speed"
    assert kind_of("gross_mass / payload_mass") == "dimensionless"  # a ratio, not an angle
    assert kind_of("range / gross_mass") == "dimensionless"  # m/kg: no display kind, shown in SI
    assert kind_of("hover.battery_power * hover_endurance") == "energy"


def test_expression_evaluates_on_floats_and_casadi_alike():
    e = E.parse("range / gross_mass ** 2 * sqrt(gross_mass)", DIMS)
    assert e({"range": 9000.0, "gross_mass": 4.0}) == pytest.approx(9000.0 / 16 * 2, rel=1e-15)
    x = ca.SX.sym("x")
    f = ca.Function("f", [x], [e({"range": 9000.0, "gross_mass": x})])
    assert float(f(4.0)) == pytest.approx(1125.0, rel=1e-15)


def test_constraint_bound_units_are_checked_against_the_expression():
    expr, op, v = E.parse_constraint("range / mission_time >= 30 kt", DIMS)
    assert (expr.text, op) == ("range / mission_time", ">=") and v == pytest.approx(30 * 0.514444, rel=1e-15)
    assert E.parse_constraint("range / gross_mass >= 0.1 mi/lb", DIMS)[2] == pytest.approx(0.1 * 1609.344 / LB)
    assert E.parse_constraint("gear_ratio <= 0.5", DIMS)[2] == 0.5  # dimensionless: a bare number
    with pytest.raises(E.ExpressionError, match="'30 min' is a time, expected a speed"):
        E.parse_constraint("range / mission_time >= 30 min", DIMS)
    with pytest.raises(E.ExpressionError, match="range needs a unit, e.g. `500 km`"):
        E.parse_constraint("range >= 500", DIMS)


@pytest.mark.parametrize("text", [
    "__import__('os').system('true')", "range.__class__", "open('x')", "range[0]", "(lambda: 1)()",
    "'range'", "range if range else gross_mass", "[range]", "range and gross_mass", "range < gross_mass",
    "range ** gross_mass", "range ** 100", "eval('1')", "range + gross_mass", "nonexistent / range", "",
])
def test_anything_but_arithmetic_over_quantities_is_refused(text):
    with pytest.raises(E.ExpressionError):
        E.parse(text, DIMS)


# --- problem files ------------------------------------------------------------------------------------------
BASE = {"architecture": "battery_electric", "payload": "400 lb", "branches": {"n_rotors": 4, "drive": "geared"},
        "design": {"battery_mass": {"min": "50 lb", "max": "4000 lb", "initial": "300 lb"}, "gear_ratio": 0.25}}


def test_problem_file_expression_objective_equals_the_python_callable():
    """{maximize: range / gross_mass} in a file = the README's callable custom objective (same NLP otherwise)."""
    prob = problem_from_dict({**BASE, "objective": {"maximize": "range / gross_mass"},
                              "constraints": ["rotor_diameter <= 12 ft", "hover_endurance >= 8 min"]})
    assert prob.objective == "range / gross_mass" and prob.sense == "max"
    r = solve(prob, speed_sweep=False).best
    ref = get_solver(GEARED, be.Options(
        ("range_per_mass", "max"), custom_objective=lambda q: q["range"] / q["gross_mass"], custom_scale=50.0,
        constraints=(("rotor_diameter", "<=", 12 * units.FT), ("hover_endurance", ">=", 480.0))),
        guess={"payload_mass": 400 * LB, "battery_mass": 300 * LB}).solve(
        parameter_values(P, 400 * LB), bounds={"gear_ratio": (0.25, 0.25)})
    assert r.status == ref.status == "optimal"
    assert r.objective == pytest.approx(ref["range"] / ref["gross_mass"], rel=1e-6)
    assert r["range / gross_mass"] == pytest.approx(r["range"] / r["gross_mass"], rel=1e-12)
    assert r.objective_kind == "dimensionless"  # m/kg has no display kind


def test_problem_file_expression_constraint_is_active_at_its_bound():
    """A speed-like ratio bounded above: range / hover_endurance <= 0.8 x its value at the range optimum holds
    with equality at the new optimum (a tighter design flies less far)."""
    free = solve(problem_from_dict({**BASE, "constraints": ["hover_endurance >= 8 min"]}), speed_sweep=False).best
    bound = 0.8 * free["range"] / free["hover_endurance"]
    prob = problem_from_dict({**BASE, "constraints": ["hover_endurance >= 8 min",
                                                      f"range / hover_endurance <= {bound / units.KNOT!r} kt"]})
    s = solve(prob, speed_sweep=False).best
    assert s is not None and s.status == "optimal"
    assert s["range"] / s["hover_endurance"] == pytest.approx(bound, rel=1e-6)
    assert s["range"] < free["range"]


@pytest.mark.parametrize(("extra", "key", "msg"), [
    ({"objective": {"maximize": "range / __import__('os')"}}, "objective.maximize", "not allowed"),
    ({"objective": {"maximize": "range / gros_mass"}}, "objective.maximize", "unknown quantity 'gros_mass'"),
    ({"constraints": ["range / gross_mass >= 3 kt"]}, "constraints[0]", "'3 kt' is a speed, expected a kg^-1 m^1"),
    ({"constraints": ["range + gross_mass >= 3 kg"]}, "constraints[0]", "cannot add or subtract length and mass"),
    ({"constraints": ["range / hover_endurance >= 30"]}, "constraints[0]", "needs a unit, e.g. `30 kt`"),
])
def test_bad_expressions_name_the_key(extra, key, msg):
    with pytest.raises(ProblemError) as e:
        problem_from_dict({**BASE, **extra})
    assert e.value.key == key and msg in str(e.value), str(e.value)


def test_expression_over_mission_quantities():
    """With a mission, its quantities join: payload_mass / mission_time (a delivery rate) as a constraint."""
    prob = problem_from_dict({**BASE, "mission": [{"hover": "1 min"}, {"cruise": {"distance": "10 km"}}],
                              "objective": "gross_mass", "constraints": ["payload_mass / mission_time >= 20 kg/min"]})
    s = solve(prob).best
    assert s.status == "optimal"
    assert 400 * LB / s["mission_time"] >= 20 / 60 * (1 - 1e-6)


# --- Python API: strings as user input, one vocabulary --------------------------------------------------------
def test_options_take_problem_file_strings():
    o = be.Options({"maximize": "range / gross_mass"}, constraints=("hover_endurance >= 10 min", "range >= 20 mi"))
    assert o.objective == ("range / gross_mass", "max")
    assert o.constraints == (("hover_endurance", ">=", 600.0), ("range", ">=", pytest.approx(20 * 1609.344)))
    assert P.replace(tip_speed_hover="600 ft/s").tip_speed_hover == pytest.approx(600 * 0.3048, rel=1e-15)
    assert P.replace(esc_mass_offset="5 g").esc_mass_offset == 5.0  # stored in its declared unit (g)
    with pytest.raises(units.UnitError):
        P.replace(cell_mass="3 V")


@pytest.mark.parametrize(("A", "old", "new"), [
    (be, {"induced_equation": "as_printed"}, {"induced_velocity_equation": "as_printed"}),
    (be, {"drag_mass_in_lb": True}, {"drag_area_mass_unit": "lb"}),
    (be, {"cap_cruise_torque": False}, {"cap_cruise_motor_torque": False}),
    (ic, {"speed_schedule": "per_node"}, {"cruise_speed_schedule": "per_node"}),
    (sh, {"speed_schedule": "per_node", "cap_cruise_torque": False},
     {"cruise_speed_schedule": "per_node", "cap_cruise_motor_torque": False}),
])
def test_old_python_option_names_still_work_with_a_deprecation_warning(A, old, new):
    with pytest.warns(DeprecationWarning, match="is deprecated; use"):
        o = A.Options("range", **old)
    assert o == A.Options("range", **new)  # the same build (and solver-cache key)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        A.Options("range", **new)  # the new names warn nothing
    name = next(iter(old))
    with pytest.warns(DeprecationWarning):
        assert getattr(o, name) == old[name]


def test_options_names_equal_problem_file_variant_keys():
    """Every variant key of a problem file is an Options field of that architecture (with the same value
    vocabulary), except the cruise discretisation counts, which are both."""
    for A in (be, ic, sh):
        fields = set(A.Options.__dataclass_fields__)
        assert set(A.VARIANTS) <= fields, set(A.VARIANTS) - fields
        opts = A.make_options("range", variants={k: v[-1] for k, v in A.VARIANTS.items()})
        for k, allowed in A.VARIANTS.items():
            assert getattr(opts, k) == (int(allowed[-1]) if isinstance(allowed[-1], int) and not
                                        isinstance(allowed[-1], bool) else allowed[-1]), (A.__name__, k)


def test_readme_python_example_runs_with_strings():
    """The Python API accepts quantity strings where it takes user input and keeps SI floats out."""
    sol = get_solver(GEARED, be.Options("range", constraints=("hover_endurance >= 10 min",)),
                     guess={"payload_mass": 400 * LB}).solve(parameter_values(P, "400 lb"))
    assert sol.status == "optimal" and sol["hover_endurance"] >= 600 * (1 - 1e-8)
    assert sol.parameters["payload_mass"] == pytest.approx(400 * LB, rel=1e-15)
    assert math.isfinite(sol["range"])


def test_python_sweep_takes_quantity_strings():
    from hybridopt.trades.studies import run_sweep

    prob = problem_from_dict({**BASE, "constraints": ["hover_endurance >= 8 min"]})
    a = run_sweep(prob, {"payload": ["300 lb", "400 lb"]})
    b = run_sweep(prob, {"payload": [300 * LB, 400 * LB]})
    assert [r["payload"] for r in a.rows] == [300 * LB, 400 * LB]
    assert [r["objective"] for r in a.rows] == pytest.approx([r["objective"] for r in b.rows], rel=1e-9)
    with pytest.raises(ProblemError, match="'300 V' is a voltage, expected a mass"):
        run_sweep(prob, {"payload": ["300 V"]})
