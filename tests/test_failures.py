"""Sizing for failures (issue 28): rotor-out allocations in the NLP against the independent LP, thrust-to-weight
sizing and its vertical climb, the problem-file keys and their bad input."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.architectures import blocks, failures
from hybridopt.components import rotor_layout as rl
from hybridopt.components.parameters import DeSmidt2020 as P
from hybridopt.inputs import problem as pr
from hybridopt.inputs.checks import ProblemError
from hybridopt.solvers import orchestrator as api

linprog = pytest.importorskip("scipy.optimize").linprog


def _problem(**extra):
    data = {"architecture": "battery_electric", "payload": "400 lb",
            "design": {"battery_mass": {"min": "50 lb", "max": "5000 lb", "initial": "1500 lb"}},
            "branches": {"n_rotors": 6, "drive": "geared", "spin": "PPNNPN"}, "objective": "range", **extra}
    return pr.problem_from_dict(data)


@pytest.fixture(scope="module")
def rotor_out_design():
    p = _problem(safety={"rotor_out": [1, 2, 3, 4]})
    br = p.branches()[0]
    return p, br, api.solve_branch(p, br)


def test_rotor_out_allocation_equals_the_lp(rotor_out_design) -> None:
    p, br, sol = rotor_out_design
    assert sol.success
    assert failures.failure_cases(br, p.requirements) == [1, 2]  # 3, 4 are mirror images of 2, 1
    tau = sol["thrust_ratio"]
    # the design-independent LP's smallest thrust ratio holding rotor 2 out with 5 % (the worst case)
    assert tau == pytest.approx(failures.required_thrust_ratio(6, "PPNNPN", 0.05, 2), abs=2e-6)
    W = sol["gross_mass"] * P.g
    B = rl.effectiveness_matrix(rl.arm_angles(6), 1.7, rl.spin_signs(6, "PPNNPN"), 0.06)
    f_max = np.full(6, tau * W / 6)
    lp = rl.control_margin(B, f_max, W, failed=2)
    assert lp.margin == pytest.approx(0.05, abs=1e-6)  # the worst failure sits exactly at the margin
    extents = rl.moment_extents(B, f_max)
    f_lim = f_max.copy()
    f_lim[1] = 0.0
    tied = 0
    for corner in failures.corners():
        c = np.concatenate([[0.0], np.array(corner) * extents])
        ours = rl.max_along(B, f_lim, np.array([W, 0, 0, 0]), c)
        ref = linprog(np.append(np.zeros(6), -1.0), A_eq=np.hstack([B, -c[:, None]]), b_eq=[W, 0, 0, 0],
                      bounds=[(0, f) for f in f_lim] + [(-10, 10)], method="highs")
        assert ours.t == pytest.approx(-ref.fun, abs=1e-7)
        if ours.t > 0.05 + 1e-6:
            continue
        tied += 1  # a limiting corner: the NLP's allocation there is the LP's vertex
        u = failures.allocation_values(sol.values, br, 2, corner)
        np.testing.assert_allclose(u, ours.thrusts / (W / 6), atol=1e-6)
        np.testing.assert_allclose(u, ref.x[:6] / (W / 6), atol=1e-6)
        at_max = [j + 1 for j in range(6) if abs(u[j] - tau) < 1e-6]
        assert at_max  # a rotor at its drive's maximum thrust: its motor at its torque limit
        names = {n for n, _ in sol.active}
        tag = f"rotor_out.2.{failures.corner_tag(corner)}"
        assert any(f"{tag}.limit{j}" in names for j in at_max) or tied > 1
    assert tied >= 1
    # the motor torque limit is the maximum-thrust torque: tau times the hover torque (fixed pitch: Q = k T)
    assert sol["motor_torque_max"] == pytest.approx(tau * sol["hover.motor_torque"], rel=1e-9)


def test_controllability_in_the_result(rotor_out_design) -> None:
    _, _, sol = rotor_out_design
    ctrl = sol.extra["controllability"]
    assert ctrl["spin"] == "PPNNPN" and ctrl["held"] == 4
    margins = [f["margin"] for f in ctrl["failures"]]
    assert margins[1] == pytest.approx(0.05, abs=1e-6) and margins[2] == pytest.approx(0.05, abs=1e-6)
    assert margins[4] is None and "rotor 5 out: no allocation holds" in ctrl["failures"][4]["reason"]


def test_standard_hexacopter_and_quadrotor_are_infeasible_with_the_reason() -> None:
    p = _problem(safety={"rotor_out": True}, branches={"n_rotors": [4, 6], "drive": "geared"})
    sols = {s.branch: s for s in (api.solve_branch(p, br) for br in p.branches())}
    quad, hexa = sols["N_r=4, geared"], sols["N_r=6, geared"]
    assert quad.status == hexa.status == "infeasible"
    assert quad.extra["reason"].startswith("rotor 1 out: no allocation holds pitch and yaw")
    assert "not rotor-out tolerant" in quad.extra["reason"]
    assert hexa.extra["reason"].startswith("rotor 1 out: no allocation holds")
    assert "5% control margin (margin 0.0%)" in hexa.extra["reason"]


def _climb_torque_ratio(values, branch, climb_rate: float) -> float:
    """Motor torque / its limit of the sized design in a vertical climb at its design mass (fixed pitch)."""
    Pv = blocks.at_condition(SimpleNamespace(**{n: getattr(P, n) for n in P.names()}), vertical=True)
    forces, v_i, v_t = blocks.fixed_pitch_trim_numeric(values["gross_mass"], climb_rate, values["disk_area"],
                                                       branch.n_rotors, Pv)
    c = be.cruise_performance(values, forces, v_i, v_t, climb_rate, values["gear_ratio"], branch, Pv)
    return c["motor_torque"] / values["motor_torque_max"]


def test_thrust_to_weight_sizes_a_design_that_climbs() -> None:
    plain = _problem(branches={"n_rotors": 4, "drive": "geared"})
    sized = _problem(branches={"n_rotors": 4, "drive": "geared"}, sizing={"thrust_to_weight": 1.6})
    br = plain.branches()[0]
    s0, s1 = api.solve_branch(plain, br), api.solve_branch(sized, br)
    assert s0.success and s1.success
    assert s1["thrust_ratio"] == pytest.approx(1.6, abs=1e-8)
    assert "lower bound of thrust_ratio" in {n for n, _ in s1.active}
    assert s1["motor_torque_max"] == pytest.approx(1.6 * s1["hover.motor_torque"], rel=1e-9)
    # the report's hover sizing cannot climb at all; the 1.6 design climbs at 5 m/s within its torque
    assert _climb_torque_ratio(dict(s0.values.items()), br, 1.0) > 1.0
    assert _climb_torque_ratio(dict(s1.values.items()), br, 5.0) < 1.0
    assert s1["max_thrust.motor_current"] <= P.motor_current_max + 1e-6
    assert s1["motor_mass"] > s0["motor_mass"] and s1["range"] < s0["range"]  # the margin costs range


@pytest.mark.parametrize(("extra", "key", "words"), [
    ({"safety": {"engine_out": {"hover": "2 min"}}}, "safety.engine_out", "has no engine"),
    ({"safety": {"rotor_out": "yes"}}, "safety.rotor_out", "true, false or a list"),
    ({"safety": {"rotor_out": [0, 2]}}, "safety.rotor_out", "numbered 1 to N_r"),
    ({"safety": {"rotor_outs": True}}, "safety.rotor_outs", "unknown key"),
    ({"safety": {"rotor_out": [1, 7]}}, "safety.rotor_out", "rotor 7 does not exist"),
    ({"safety": {"rotor_out": True, "control_margin": 0}}, "safety.control_margin", "must be in"),
    ({"sizing": {"thrust_to_weight": 5}}, "sizing.thrust_to_weight", "must be in"),
    ({"sizing": {"climb_rate": 2}}, "sizing.climb_rate", "speed"),
    ({"branches": {"n_rotors": 6, "spin": "PPNN"}}, "branches.spin", "4 letters"),
    ({"branches": {"n_rotors": 6, "spin": "PPXNPN"}}, "branches.spin", "must be one or a list"),
])
def test_bad_safety_input(extra, key, words) -> None:
    with pytest.raises(ProblemError) as e:
        _problem(**extra)
    assert e.value.key == key and words in str(e.value)


def test_keys_as_written_in_the_issue() -> None:
    p = _problem(safety={"rotor_out": True, "control_margin": "5 %"}, sizing={"thrust_to_weight": 1.6})
    assert p.requirements == failures.Requirements(rotor_out=True, control_margin=0.05, thrust_to_weight=1.6)
    assert [b.name for b in p.branches()] == ["N_r=6, geared, spin PPNNPN"]
    assert _problem().requirements is None


def test_schema_accepts_exactly_the_issue_keys() -> None:
    jsonschema = pytest.importorskip("jsonschema")
    from hybridopt.inputs.schema import json_schema

    schema = json_schema()
    base = {"architecture": "battery_electric", "payload": "400 lb", "branches": {"n_rotors": 6, "spin": "PPNNPN"},
            "safety": {"rotor_out": True, "control_margin": "5 %", "engine_out": {"hover": "2 min",
                                                                                   "descend_from": "150 m"}},
            "sizing": {"thrust_to_weight": 1.6, "climb_rate": "2 m/s"}}
    validator = jsonschema.Draft202012Validator(schema)
    validator.validate(base)
    for bad in ({"safety": {"rotorout": True}}, {"sizing": {"thrust_weight": 1.6}},
                {"safety": {"engine_out": {"hover": "2 min", "land": True}}},
                {"branches": {"n_rotors": 6, "spin": "PPXNPN"}}):
        assert not validator.is_valid({**base, **bad})


def _hybrid(**extra):
    data = {"architecture": "series_hybrid", "payload": "400 lb",
            "design": {"fuel_mass": "15 lb", "gear_ratio_I": 2.0, "gear_ratio_II": 0.3},
            "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"}, "mission": [{"cruise": "max"}],
            "objective": "range", "safety": {"engine_out": {"hover": "2 min", "descend_from": "150 m"}}, **extra}
    return pr.problem_from_dict(data)


def test_hybrid_engine_out_battery_carries_the_segment() -> None:
    p = _hybrid()
    sol = api.solve_branch(p, p.branches()[0])
    assert sol.success
    t_eo = 120.0 + 150.0 / failures.ENGINE_OUT_DESCENT_RATE
    assert sol["engine_out.segment_time"] == pytest.approx(t_eo)
    assert sol["engine_out.discharge_time"] >= t_eo - 1e-6  # energy row satisfied
    assert sol["engine_out.c_rate"] == pytest.approx(P.c_rate_max, rel=1e-6)  # the C-rate row active
    assert "engine_out.c_rate" in {n for n, _ in sol.active}
    assert sol["battery_mass"] > 10.0 and sol["battery_power_fraction"] > 0.1  # the "no battery" family is out
    # the battery alone delivers the whole hover power at the design mass: Eq 41 at the cell current
    i = sol["engine_out.cell_current"]
    p_cell = sol["hover.esc_input_power"] * P.cell_mass / sol["battery_mass"]
    assert P.cell_voltage * i - P.cell_resistance * i**2 == pytest.approx(p_cell, rel=1e-8)


def test_engine_out_without_a_battery_or_an_engine_is_said() -> None:
    p = _hybrid(design={"fuel_mass": "15 lb", "gear_ratio_I": 2.0, "gear_ratio_II": 0.3,
                        "battery_power_fraction": 0})
    sol = api.solve_branch(p, p.branches()[0])
    assert sol.status == "infeasible" and "battery_power_fraction is fixed at 0" in sol.extra["reason"]
    ic = pr.problem_from_dict({"architecture": "ic_engine", "payload": "400 lb", "design": {"fuel_mass": "15 lb"},
                               "safety": {"engine_out": {"hover": "2 min"}}})
    res = api.solve(ic, speed_sweep=False, explain=False)
    assert res.best is None and res.status == "infeasible"
    assert all("no engine-out capability" in s.extra["reason"] for s in res.solutions)


def test_climb_rate_sizing_matches_the_numeric_climb() -> None:
    p = _problem(branches={"n_rotors": 4, "drive": "geared"}, sizing={"climb_rate": "2 m/s"})
    br = p.branches()[0]
    sol = api.solve_branch(p, br)
    assert sol.success and "climb_sizing.motor_torque_sized" in {n for n, _ in sol.active}
    # the independent numeric vertical trim of the sized design at 2 m/s needs exactly its torque limit
    assert _climb_torque_ratio(dict(sol.values.items()), br, 2.0) == pytest.approx(1.0, abs=1e-8)
    assert sol["thrust_ratio"] == pytest.approx(sol["motor_torque_max"] / sol["hover.motor_torque"], rel=1e-9)
    assert 1.0 < sol["thrust_ratio"] < 1.2


def test_comparison_lists_what_an_architecture_cannot_have() -> None:
    from hybridopt.inputs.compare import comparison_from_dict

    cmp = comparison_from_dict({"architecture": "all", "payload": "400 lb", "mission": [{"cruise": "max"}],
                                "safety": {"rotor_out": True, "engine_out": {"hover": "2 min"}},
                                "sizing": {"thrust_to_weight": 1.5}})
    assert cmp.ignored["battery_electric"] == ["safety.engine_out"]
    assert cmp.ignored["ic_engine"] == ["safety.rotor_out", "sizing.thrust_to_weight"]
    assert cmp.problems["series_hybrid"].requirements == failures.Requirements(
        rotor_out=True, thrust_to_weight=1.5, engine_out_hover=120.0)
    assert cmp.problems["ic_engine"].requirements == failures.Requirements(engine_out_hover=120.0)
