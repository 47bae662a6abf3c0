"""Exact output sensitivities (hybridopt.optimizer.parametric, issue 25): the KKT system's dy/dp against the envelope
theorem's d(objective)/dp and against central differences of re-solves of the same model; the real-vehicle
terms' defaults leave the report's model unchanged."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from hybridopt.architectures import battery_electric as be
from hybridopt.components.parameters import DeSmidt2020
from hybridopt.inputs.loader import load_problem
from hybridopt.optimizer.parametric import output_sensitivities
from hybridopt.solvers import orchestrator as api

PROBLEMS = Path(__file__).resolve().parents[1] / "problems"
NAMES = ["structural_fraction", "fixed_equipment_mass", "arm_mass_per_rotor", "pack_cell_fraction",
         "usable_depth_of_discharge", "esc_efficiency"]


def _solved(problem):
    res = api.solve(problem, speed_sweep=False, explain=False)
    br = api.branch_of(problem, res.best)
    solver = api.problem_solver(problem, br)
    return res.best, solver, api._bounds(problem, br, solver)


@pytest.fixture(scope="module")
def quickstart():
    pr = load_problem(PROBLEMS / "quickstart.yaml")
    best, solver, bounds = _solved(pr)
    return pr, best, output_sensitivities(solver, best, NAMES, bounds)


def test_objective_row_is_the_envelope_theorem(quickstart):
    pr, best, sens = quickstart
    envelope = np.array([best.sensitivities[n] for n in NAMES])
    np.testing.assert_allclose(sens[pr.objective], envelope, rtol=1e-6, atol=1e-9 * np.abs(envelope).max())


@pytest.mark.parametrize("name", ["structural_fraction", "fixed_equipment_mass", "pack_cell_fraction"])
def test_outputs_match_central_differences(quickstart, name):
    """gross mass, battery mass and hover endurance: KKT derivative = (y(p+h) - y(p-h)) / 2h within 1e-4."""
    pr, best, sens = quickstart
    v = getattr(pr.params, name)
    h = 1e-4 * abs(v) if v else 1e-2
    sol = []
    for s in (1, -1):
        q = dataclasses.replace(pr, params=pr.params.replace(**{name: v + s * h}))
        sol.append(api.solve(q, speed_sweep=False, explain=False).best)
    i = NAMES.index(name)
    for out in ("gross_mass", "battery_mass", "hover_endurance", "range"):
        fd = (sol[0][out] - sol[1][out]) / (2 * h)
        assert sens[out][i] == pytest.approx(fd, rel=1e-4, abs=1e-6 * abs(best[out]))


def test_real_vehicle_terms_default_to_the_report():
    """Defaults 0 kg, 1, 1, 1: the report's model; each term moves the sizing the way its definition says."""
    assert (DeSmidt2020.fixed_equipment_mass, DeSmidt2020.arm_mass_per_rotor) == (0.0, 0.0)
    assert (DeSmidt2020.pack_cell_fraction, DeSmidt2020.usable_depth_of_discharge,
            DeSmidt2020.engine_installation_factor) == (1.0, 1.0, 1.0)


def test_equipment_and_arms_are_carried_by_the_structure():
    """At one hover sizing point, m_fe + N m_arm adds (1 + f_sm) times itself to the mass sum (Eq 53 bracket)."""
    br = be.Branch(n_rotors=8, geared=True)
    base = be.design_point(500.0, 150.0, 100.0, 0.3, br, DeSmidt2020)
    more = be.design_point(500.0, 150.0, 100.0, 0.3, br, DeSmidt2020.replace(fixed_equipment_mass=20.0,
                                                                               arm_mass_per_rotor=1.5))
    added = 20.0 + 8 * 1.5
    assert more["mass_sum"] - base["mass_sum"] == pytest.approx(added * 1.25, rel=1e-12)
    assert more["empty_mass"] - base["empty_mass"] == pytest.approx(added * 1.25, rel=1e-12)
