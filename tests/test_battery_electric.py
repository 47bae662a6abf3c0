"""Battery-electric NLP (report Section 2): closure and trims against the reference procedure, optimum
against grid searches, the report's qualitative findings, sensitivities against finite differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.reference import battery_electric as ref
from hybridopt.solvers.orchestrator import get_solver, parameter_values
from hybridopt.util import units

LB = units.LB
GEARED, DIRECT = be.Branch(4, True), be.Branch(4, False)


def solver(branch=GEARED, objective="range", **kw):
    return get_solver(branch, be.Options(objective, **kw), guess={"payload_mass": 400 * LB, "battery_mass": 500 * LB})


def solve(branch=GEARED, objective="range", payload=400 * LB, bounds=None, params=P, **kw):
    return solver(branch, objective, **kw).solve(parameter_values(params, payload), bounds=bounds or {})


def fixed(battery_lb, ratio=None, speed=None):
    b = {"battery_mass": (battery_lb * LB,) * 2}
    if ratio is not None:
        b["gear_ratio"] = (ratio, ratio)
    if speed is not None:
        b["cruise_speed"] = (speed, speed)
    return b


# closure and trims equal the fixed point / root-finding of the same components ---------------------------
@pytest.mark.parametrize("branch,ratio", [(GEARED, 0.3), (GEARED, 0.2), (DIRECT, 1.0)])
@pytest.mark.parametrize("battery_lb", [250.0, 800.0])
def test_closure_equals_fixed_point(branch, ratio, battery_lb):
    sol = solve(branch, bounds=fixed(battery_lb, ratio if branch.geared else None, 25.0))
    assert sol.success
    d = be.close_design(battery_lb * LB, 400 * LB, ratio, branch, P)
    assert d["converged"]
    # issue 3: NLP closure equals the fixed-point result to 1e-8 relative
    assert sol["gross_mass"] == pytest.approx(d["gross_mass"], rel=1e-8)
    for k in ("rotor_radius", "motor_mass", "gearbox_mass", "esc_mass", "structure_mass", "hover.battery_power"):
        assert sol[k] == pytest.approx(float(d[k]), rel=1e-8, abs=1e-12)
    c = be.cruise_numeric(d, 25.0, ratio, branch, P, battery_mass=battery_lb * LB)
    # the trim equalities and the numeric roots of Eqs 5/14 are the same equations: 1e-8
    assert sol["cruise.induced_velocity"] == pytest.approx(c["induced_velocity"], rel=1e-8)
    assert sol["cruise.tip_speed"] == pytest.approx(c["tip_speed"], rel=1e-8)
    assert sol["range"] == pytest.approx(c["range"], rel=1e-8)
    assert sol.residuals["closure"] < 1e-8 * sol["gross_mass"]


# the optimum against grid searches of the same model ------------------------------------------------------
def test_direct_drive_range_beats_grid_and_matches_refined_grid():
    sol = solve(DIRECT, payload=200 * LB)
    assert sol.status == "optimal"
    grid = np.linspace(100, 2000, 20) * LB
    g = ref.grid_optimum(200 * LB, DIRECT, grid, (1.0,), "range")
    assert sol.objective >= g.best["range"] * (1 - 1e-9)  # issue 3: NLP >= best grid point
    r = ref.refined_optimum(200 * LB, DIRECT, grid, (1.0,), "range")
    assert sol.objective == pytest.approx(r["range"], rel=1e-3)  # issue 3: within 0.1 % of the refined grid
    assert sol["battery_mass"] == pytest.approx(r["battery_mass"], rel=0.05)  # flat optimum: 5 %


def test_geared_endurance_beats_grid_over_battery_and_ratio():
    bounds = {"gear_ratio": (0.05, 1.0)}
    sol = solve(GEARED, "hover_endurance", payload=400 * LB, bounds=bounds)
    assert sol.status == "optimal"
    bm, rs = np.linspace(200, 3000, 15) * LB, np.linspace(0.1, 0.5, 9)
    g = ref.grid_optimum(400 * LB, GEARED, bm, rs, "hover_endurance")
    assert sol.objective >= g.best["hover_endurance"] * (1 - 1e-9)
    r = ref.refined_optimum(400 * LB, GEARED, bm, rs, "hover_endurance", levels=5)
    assert sol.objective == pytest.approx(r["hover_endurance"], rel=1e-3)
    assert sol["gear_ratio"] == pytest.approx(r["gear_ratio"], abs=0.01)


def test_geared_range_at_fixed_battery_beats_grid():
    sol = solve(GEARED, "range", bounds={"battery_mass": (500 * LB,) * 2, "gear_ratio": (0.05, 1.0)})
    g = ref.grid_optimum(400 * LB, GEARED, [500 * LB], np.linspace(0.1, 0.6, 26), "range")
    assert sol.objective >= g.best["range"] * (1 - 1e-9)
    r = ref.refined_optimum(400 * LB, GEARED, [500 * LB], np.linspace(0.1, 0.6, 26), "range", levels=5)
    assert sol.objective == pytest.approx(r["range"], rel=1e-3)


# the report's battery-electric findings --------------------------------------------------------------------
@pytest.mark.parametrize("objective", ["range", "hover_endurance"])
@pytest.mark.parametrize("payload_lb", [100.0, 400.0])
def test_optimum_battery_mass_is_interior(objective, payload_lb):
    """Figs 11/12: an optimum battery mass exists (the range/endurance falls on both sides)."""
    sol = solve(DIRECT, objective, payload=payload_lb * LB)
    assert sol.status == "optimal"
    assert not any("battery_mass" in a for a, _ in sol.active)
    mb = sol["battery_mass"]
    for factor in (0.6, 1.6):
        other = solve(DIRECT, objective, payload=payload_lb * LB, bounds={"battery_mass": (factor * mb,) * 2})
        assert other.success and other.objective < sol.objective * (1 - 1e-3)


@pytest.mark.parametrize("objective", ["range", "hover_endurance"])
@pytest.mark.parametrize("payload_lb", [100.0, 400.0])
def test_gearing_beats_direct_drive(objective, payload_lb):
    """Figs 14/15: n = 0.2 beats direct drive in range and endurance, at the same battery and optimised."""
    direct = solve(DIRECT, objective, payload=payload_lb * LB)
    geared = solve(GEARED, objective, payload=payload_lb * LB, bounds={"gear_ratio": (0.2, 0.2)})
    assert geared.objective > direct.objective * 1.05
    same_battery = solve(GEARED, objective, payload=payload_lb * LB,
                         bounds={"gear_ratio": (0.2, 0.2), "battery_mass": (direct["battery_mass"],) * 2})
    assert same_battery.objective > direct.objective
    assert geared["battery_mass"] > direct["battery_mass"]  # "gearing enables a heavier battery"


def test_gearing_lowers_current_and_raises_voltage():
    """Figs 20/22: W_p = 400 lb; direct drive W_b = 500 lb vs n = 0.2 W_b = 1250 lb, at every speed."""
    for v in (5.0, 15.0, 25.0, 35.0):
        d = solve(DIRECT, bounds=fixed(500, speed=v))
        g = solve(GEARED, bounds=fixed(1250, 0.2, v))
        assert d.success and g.success
        assert g["cruise.motor_current"] < d["cruise.motor_current"]
        assert g["cruise.motor_voltage"] > d["cruise.motor_voltage"]
    assert g["hover.motor_current"] < d["hover.motor_current"]


@pytest.mark.parametrize("objective", ["range", "hover_endurance"])
@pytest.mark.parametrize("battery_lb", [250.0, 500.0, 750.0])
def test_interior_optimum_gear_ratio(objective, battery_lb):
    """Figs 17/18, Table 3: an interior optimum ratio at W_b = 250/500/750 lb, W_p = 400 lb (level 0.19-0.24;
    MODEL_NOTES R5: the model's optima sit at 0.23-0.27 and fall with W_b - recorded in results/)."""
    sol = solve(GEARED, objective, bounds={"battery_mass": (battery_lb * LB,) * 2, "gear_ratio": (0.05, 1.0)})
    assert sol.status == "optimal"
    n = sol["gear_ratio"]
    assert 0.15 < n < 0.35  # Table 3 level 0.19-0.24, tolerance: R5 trend not reproduced
    for other in (0.5 * n, 2 * n):
        o = solve(GEARED, objective, bounds={"battery_mass": (battery_lb * LB,) * 2, "gear_ratio": (other, other)})
        assert o.objective < sol.objective


# invariants -----------------------------------------------------------------------------------------------
def test_physical_invariants_at_optimum():
    sol = solve(GEARED)
    masses = ["gross_mass", "empty_mass", "rotor_mass", "motor_mass", "gearbox_mass", "esc_mass", "structure_mass",
              "battery_mass"]
    assert all(sol[m] > 0 for m in masses)
    n = 4
    parts = n * (sol["rotor_mass"] + sol["motor_mass"] + sol["gearbox_mass"]) + sol["esc_mass"] + sol["structure_mass"]
    assert sol["empty_mass"] == pytest.approx(parts, rel=1e-12)
    assert sol["gross_mass"] == pytest.approx(parts + sol["battery_mass"] + sol["payload_mass"], rel=1e-8)
    # power out <= power in along the chain, hover and cruise
    for tag in ("hover", "cruise"):
        assert sol[f"{tag}.battery_power"] > n * sol[f"{tag}.rotor_power"] > 0
    assert 0 < sol["hover.motor_efficiency"] <= 1 and 0 < sol["cruise.motor_efficiency"] <= 1
    assert sol["cruise.c_rate"] <= P.c_rate_max + 1e-9 and sol["hover.c_rate"] <= P.c_rate_max + 1e-9
    assert sol["hover.motor_current"] <= 400 + 1e-6 and sol["cruise.motor_current"] <= 400 + 1e-6
    assert sol["cruise.motor_torque"] <= sol["motor_torque_max"] * (1 + 1e-9)


def test_infeasible_payload_is_reported_with_named_constraints():
    sol = solve(GEARED, payload=20000 * LB)
    assert sol.status == "infeasible" and not sol.success
    names = [n for n, _ in sol.violated]
    assert "closure" in names or any("c_rate" in n or "current" in n for n in names)


# sensitivities ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name,rel_step", [("payload_mass", 1e-4), ("structural_fraction", 1e-4),
                                           ("esc_efficiency", 1e-5), ("cell_mass", 1e-4), ("rho", 1e-4),
                                           ("motor_copper_coeff", 1e-4)])
@pytest.mark.parametrize("branch", [GEARED, DIRECT])
def test_sensitivities_match_finite_differences(name, rel_step, branch):
    base = parameter_values(P, 300 * LB)
    s = solver(branch)
    sol = s.solve(base)
    h = rel_step * base[name]
    up = s.solve({**base, name: base[name] + h}, x0=sol)
    dn = s.solve({**base, name: base[name] - h}, x0=sol)
    fd = (up.objective - dn.objective) / (2 * h)
    assert sol.sensitivities[name] == pytest.approx(fd, rel=1e-4)  # issue 3: relative 1e-4


def test_sensitivity_to_fixed_design_variable():
    s = solver(GEARED)
    base = parameter_values(P, 300 * LB)
    mb = 600 * LB
    sol = s.solve(base, bounds={"battery_mass": (mb, mb)})
    h = 1e-4 * mb
    up = s.solve(base, bounds={"battery_mass": (mb + h,) * 2}, x0=sol)
    dn = s.solve(base, bounds={"battery_mass": (mb - h,) * 2}, x0=sol)
    assert sol.sensitivities["battery_mass"] == pytest.approx((up.objective - dn.objective) / (2 * h), rel=1e-4)


def test_warm_start_reuses_solver_and_converges_faster():
    s = solver(GEARED)
    base = parameter_values(P, 300 * LB)
    cold = s.solve(base)
    warm = s.solve({**base, "payload_mass": 310 * LB}, x0=cold, warm=cold)
    assert warm.success and warm.iterations <= cold.iterations
    same = get_solver(GEARED, be.Options("range"), guess={"payload_mass": 400 * LB, "battery_mass": 500 * LB})
    assert same is s  # built once per key


def test_v1_as_printed_variant_changes_the_answer():
    """MODEL_NOTES V1: the as-printed Eq 5 is selectable and gives a different (here shorter) range."""
    a = solve(GEARED)
    b = solve(GEARED, induced_velocity_equation="as_printed")
    assert a.success and b.success and not math.isclose(a.objective, b.objective, rel_tol=0.05)


@pytest.mark.parametrize("variant", [{"induced_velocity_equation": "as_printed"},
                                     {"induced_velocity_equation": "total_inflow"}, {"drag_area_mass_unit": "lb"},
                                     {"cap_cruise_motor_torque": False}])
def test_variants_agree_with_reference_at_fixed_design(variant):
    """V1/V8/V6/V7 are one switch each, honoured alike by the NLP and by the reference trim."""
    sol = solve(GEARED, bounds=fixed(600, 0.25, 30.0), **variant)
    d = be.close_design(600 * LB, 400 * LB, 0.25, GEARED, P)
    kw = {"induced_equation": variant.get("induced_velocity_equation", "derived"),
          "drag_in_lb": variant.get("drag_area_mass_unit") == "lb",
          "cap_torque": variant.get("cap_cruise_motor_torque", True)}
    c = be.cruise_numeric(d, 30.0, 0.25, GEARED, P, battery_mass=600 * LB, **kw)
    assert sol["range"] == pytest.approx(c["range"], rel=1e-8)
    if "drag_area_mass_unit" in variant:  # V6: (m/lb)^(2/3) = 1.69 x the drag area: a shorter range
        assert sol["range"] < solve(GEARED, bounds=fixed(600, 0.25, 30.0))["range"]


def test_custom_objective_example_runs():
    """README's Python-API example: custom objective and constraints hold at its optimum."""
    import runpy
    from pathlib import Path

    g = runpy.run_path(str(Path(__file__).resolve().parents[1] / "examples" / "custom_objective.py"))
    sol = g["sol"]
    assert sol.status == "optimal"
    assert sol["rotor_diameter"] <= 12 * units.FT * (1 + 1e-8) and sol["hover_endurance"] >= 480 * (1 - 1e-8)
    assert sol["range"] / sol["gross_mass"] > g["plain"]["range"] / g["plain"]["gross_mass"]
    # the problem-file strings build the same optimum as the Python functions
    assert g["same"].objective == pytest.approx(sol["range"] / sol["gross_mass"], rel=1e-6)
