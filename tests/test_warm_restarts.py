"""A mission's warm restart starts near IPOPT's central path (hybridopt.optimizer.ipopt.MISSION_WARM_OPTIONS: slacks and
bound multipliers pushed to the barrier parameter, 1e-6). With the pushes of a range problem's warm start (1e-9),
the 12-segment series-hybrid mission's restarts took 11 (+2 % payload), 4 (-2 %) and 23 (+5 %) iterations, and
the -2 % one stopped 1.25e-5 (relative) short of the optimum while IPOPT reported success; now each takes 6
(measured) and reaches the optimum a cold solve finds."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

from hybridopt.inputs.loader import load_problem
from hybridopt.optimizer import ipopt as nlp_ipopt
from hybridopt.solvers import orchestrator as api

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from run import _mission_problem  # noqa: E402  (the issue-14 benchmark's 12-segment series-hybrid mission)


def test_a_mission_nlp_warm_starts_on_the_central_path_and_a_range_nlp_as_before():
    mission = _mission_problem(1)
    s = api.problem_solver(mission, mission.branches()[0])
    assert s.nlp.warm_options == nlp_ipopt.MISSION_WARM_OPTIONS
    pushes = [k for k in nlp_ipopt.MISSION_WARM_OPTIONS if k.endswith("push")]
    assert len(pushes) == 3 and all(nlp_ipopt.MISSION_WARM_OPTIONS[k] == nlp_ipopt.WARM_OPTIONS["ipopt.mu_init"]
                                    for k in pushes)
    rng = load_problem(ROOT / "problems" / "hybrid_400lb.yaml")
    assert api.problem_solver(rng, rng.branches()[0]).nlp.warm_options == {}


@pytest.fixture(scope="module")
def twelve():
    problem = _mission_problem(12)
    branch = problem.branches()[0]
    solver = api.problem_solver(problem, branch)
    return problem, solver, api._bounds(problem, branch, solver), api.solve_branch(problem, branch)


@pytest.mark.parametrize("scale", [1.02, 0.98, 1.05])
def test_twelve_segment_mission_warm_restart_reaches_the_cold_optimum_in_few_iterations(twelve, scale):
    problem, solver, bounds, sol = twelve
    pv = api.problem_parameters(problem)
    pv = {**pv, "payload_mass": scale * pv["payload_mass"], "mission.payload": scale * pv["mission.payload"]}
    warm = solver.solve(pv, bounds=bounds, x0=sol, warm=sol)
    cold = solver.solve(pv, bounds=bounds, x0=sol)  # primal only: IPOPT from mu = 0.1
    assert warm.status == cold.status == "optimal"
    # IPOPT's tolerance (tol 1e-10); the old pushes stopped 1.25e-5 short at -2 %
    assert warm.objective == pytest.approx(cold.objective, rel=1e-8)
    assert warm.iterations <= 8  # measured 6 at each scale (the old pushes: 11, 4, 23)
