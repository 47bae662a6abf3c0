"""A mission's constraints name only what its NLP has: a ``range`` constraint (or ``cruise.*``) on a mission
without a ``cruise: {distance: max}`` segment is refused at load time (exit 2), never a KeyError at build time
(issue 26)."""

from __future__ import annotations

from pathlib import Path

import pytest

from hybridopt import architectures
from hybridopt.commands.main import main
from hybridopt.inputs import checks as problem_checks
from hybridopt.inputs.loader import load_problem
from hybridopt.solvers import orchestrator as api

HEAD = {
    "battery_electric": "design: {battery_mass: {min: 20 lb, max: 2000 lb, initial: 300 lb}}\n"
                        "branches: {n_rotors: 4, drive: geared}\n",
    "ic_engine": "branches: {layout: X}\n",
    "series_hybrid": "branches: {stage_I: geared, stage_II: geared}\n",
}
MISSION = "mission: [{hover: 2 min}, {cruise: {distance: 10 km, speed: free}}]\nobjective: gross_mass\n"


def _file(tmp_path: Path, arch: str, extra: str = "") -> Path:
    p = tmp_path / f"{arch}.yaml"
    p.write_text(f"architecture: {arch}\npayload: 400 lb\n{HEAD[arch]}{MISSION}{extra}"
                 f"output: {tmp_path / 'out'}\n")
    return p


@pytest.mark.parametrize("arch", list(HEAD))
@pytest.mark.parametrize("constraint", ["range >= 500 mi", "range / gross_mass >= 10 m/kg",
                                        "cruise_speed >= 20 m/s"])
def test_range_without_max_cruise_is_exit_2(tmp_path, capsys, arch, constraint):
    path = _file(tmp_path, arch, f"constraints: ['{constraint}']\n")
    assert main(["solve", str(path)]) == 2
    err = capsys.readouterr().err
    assert "constraints[0]" in err and "Traceback" not in err and "KeyError" not in err
    if constraint.startswith("range >="):
        assert "cruise: {distance: max}" in err
    assert not (tmp_path / "out").exists()


def test_range_with_max_cruise_still_allowed(tmp_path):
    p = tmp_path / "be.yaml"
    p.write_text("architecture: battery_electric\npayload: 400 lb\n" + HEAD["battery_electric"]
                 + "mission: [{hover: 2 min}, {cruise: {distance: max}}]\nobjective: gross_mass\n"
                 + "constraints: ['range >= 5 km']\n")
    assert load_problem(p).constraints[0][:2] == ("range", ">=")


@pytest.mark.parametrize("arch", list(HEAD))
def test_every_allowed_mission_quantity_is_an_output(tmp_path, arch):
    """Each name the checker allows in a mission's constraints is an output of the mission's built NLP."""
    problem = load_problem(_file(tmp_path, arch))
    names = problem_checks.expression_quantities(architectures.get(arch), problem.mission)
    branch = problem.branches()[0]
    nlp = api.mission_solver(problem, branch, problem.mission, problem.objective, problem.sense).nlp
    missing = [n for n in names if n not in nlp.outputs and n not in nlp.variables]
    assert missing == []
