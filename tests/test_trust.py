"""The series hybrid you can trust (issue 29): an answer is a pure function of the problem and its options,
never of what the process solved before; more starts never lose an answer (issue 27)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from hybridopt import api
from hybridopt.problem import problem_from_dict

#: the issue's mission: 300 kg payload, 3 min hovers, 1500 m ISA+15, minimum gross mass, one 60 km leg
LEG_60KM = {"architecture": "series_hybrid", "payload": "300 kg",
            "conditions": {"altitude": "1500 m", "temperature_offset": "15 K"},
            "branches": {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"},
            "mission": [{"hover": "3 min"}, {"cruise": {"distance": "60 km", "name": "outbound"}},
                        {"hover": "3 min"}],
            "objective": "gross_mass"}


def _same(a, b, rel=1e-9):
    """Every unknown of two solutions equal to ``rel`` (relative, 1e-12 absolute floor)."""
    assert a.status == b.status
    assert set(a.values) == set(b.values)
    for k in a.values:
        assert b.values[k] == pytest.approx(a.values[k], rel=rel, abs=1e-12), k


#: a short mission of the same structure (the fast test's)
SHORT = {**LEG_60KM, "mission": [{"hover": "1 min"}, {"cruise": {"distance": "10 km", "name": "outbound"}}]}


@pytest.mark.parametrize("spec", [
    pytest.param(LEG_60KM, marks=pytest.mark.slow),
    SHORT,
    {"architecture": "series_hybrid", "payload": "400 lb", "design": {"fuel_mass": "15 lb"}},
    {"architecture": "ic_engine", "payload": "400 lb", "design": {"fuel_mass": "15 lb"}, "branches": {"layout": "H"}},
], ids=["hybrid-60km", "hybrid-mission", "hybrid-section5", "ic-section5"])
def test_an_answer_does_not_depend_on_what_was_solved_before(spec):
    """The same problem solved in a fresh cache and after problems of other payloads on the same (cached)
    solvers gives the same answer to 1e-9: the cache holds compiled functions only, and every start is
    computed from the problem itself (the issue: 857.4 kg fresh, 848.3 kg after other problems)."""
    problem = problem_from_dict(spec)
    branch = problem.branches()[0]
    api.clear_cache()
    fresh = api.solve_branch(problem, branch)
    assert fresh.success
    other = replace(problem, payload=0.8 * problem.payload)
    after = api.solve_branch(other, branch)  # on the solvers the first problem built
    _same(fresh, api.solve_branch(problem, branch))
    api.clear_cache()
    _same(after, api.solve_branch(other, branch))  # a problem solved after another = its solve in a fresh cache
