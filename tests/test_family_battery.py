"""Issue 29: the series hybrid's battery as two families (hybridopt.solvers.strategy.battery_families): "battery
assist", its share in [GAMMA_MIN, max] from a start inside it, and "no battery", its share fixed at 0; both
solved, the best reported and the other listed with its reason where it fails."""

from __future__ import annotations

import pytest

from hybridopt.inputs.problem import problem_from_dict
from hybridopt.optimizer import nlp
from hybridopt.output import report
from hybridopt.solvers import orchestrator as api
from hybridopt.solvers import strategy

#: the issue's conditions: 300 kg payload, 3 min hovers, 1500 m ISA+15, minimum gross mass
ISSUE = {"architecture": "series_hybrid", "payload": "300 kg",
         "conditions": {"altitude": "1500 m", "temperature_offset": "15 K"}, "objective": "gross_mass"}
#: benchmarks/trust.py ONE_LEG's branch of least gross mass
ONE_LEG = {**ISSUE, "branches": {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"},
           "mission": [{"hover": "3 min"}, {"cruise": {"distance": "60 km", "name": "outbound"}}, {"hover": "3 min"}]}
#: benchmarks/trust.py TWO_LEGS (series hybrid), its branch of least gross mass
TWO_LEGS = {**ISSUE, "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"},
            "mission": [{"hover": "3 min"}, {"cruise": {"distance": "30 km", "name": "outbound"}}, {"hover": "3 min"},
                        {"cruise": {"distance": "30 km", "name": "return"}}, {"hover": "3 min"}]}


@pytest.fixture
def solves(monkeypatch):
    """Every IPOPT solve of the test: (the battery share's bounds, IPOPT status, iterations)."""
    seen = []
    solve = nlp.Solver.solve

    def recorded(self, params=None, **kw):
        sol = solve(self, params, **kw)
        share = (kw.get("bounds") or {}).get("battery_power_fraction")
        seen.append((share, str(sol.extra.get("ipopt_status")), sol.iterations))
        return sol

    monkeypatch.setattr(nlp.Solver, "solve", recorded)
    return seen


def _families(sol):
    return {f["family"]: f for f in sol.extra["families"]}


def test_one_leg_battery_assist_is_solved_away_from_share_0(solves):
    """The issue's 60 km leg (stage I direct, II geared): the answer is battery assist, 552.476 kg (the answer
    of 9605a5a, whose problem's own start began at share 0, and of the problem with the share in [0.05, 0.9]
    from 0.3: measured 552.47594012 both; 1e-6), no battery 622.256 kg listed beside it. No IPOPT solve poses
    the share on [0, max]: battery assist's least share is GAMMA_MIN, no battery's is fixed at 0."""
    problem = problem_from_dict(ONE_LEG)
    sol = api.solve_branch(problem, problem.branches()[0])
    fams = _families(sol)
    assert fams[strategy.BATTERY_ASSIST]["reported"] and not fams[strategy.NO_BATTERY]["reported"]
    assert sol.objective == pytest.approx(552.47594012, rel=1e-6)
    assert fams[strategy.NO_BATTERY]["objective"] == pytest.approx(622.25609954, rel=1e-6)
    assert sol["battery_power_fraction"] > strategy.GAMMA_MIN
    shares = {s for s, _, _ in solves}
    assert shares <= {(strategy.GAMMA_MIN, 0.9), (0.0, 0.0)}
    assert (strategy.GAMMA_MIN, 0.9) in shares and (0.0, 0.0) in shares


def test_two_legs_battery_assist_is_infeasible_from_both_its_starts_naming_the_charge_row(solves):
    """Two 30 km legs between three 3 min hovers: the battery is sized for t_b = max(t_h, 3600/C_max) = 6 min
    (t_h fixed at 0, D10) and the mission hovers 9 min, so no battery share meets ``mission.battery_charge``.
    Battery assist ends infeasible from its start, Infeasible_Problem_Detected, and again from its redrawn start
    (solved as in the problem with battery assist's bounds forced: measured 291 and 146 iterations); a verdict,
    so no re-solve from the no-battery optimum. Its reason names the charge row; no battery is the answer,
    591.898 kg (9605a5a's, measured 591.89847004; 1e-6). Three IPOPT solves in all (measured 524 iterations;
    on 9605a5a the problem's own start at share 0 took 500 iterations, its restart 500, the deferred redraw
    ~200 and the re-solve from the no-battery optimum 500)."""
    problem = problem_from_dict(TWO_LEGS)
    sol = api.solve_branch(problem, problem.branches()[0])
    fams = _families(sol)
    assist = fams[strategy.BATTERY_ASSIST]
    assert assist["status"] == "infeasible" and assist["reason"].startswith("violated: mission.battery_charge")
    assert fams[strategy.NO_BATTERY]["reported"]
    assert sol.objective == pytest.approx(591.89847004, rel=1e-6)
    assert len(solves) == sol.extra["solves"] == 3
    assert [st for s, st, _ in solves if s == (strategy.GAMMA_MIN, 0.9)] == [strategy.LOCALLY_INFEASIBLE] * 2
    assert sum(its for _, _, its in solves) < 1000  # below two solves at IPOPT's limit
    line = report._family_lines(sol, problem.objective, "si")[0]
    assert "battery assist infeasible (violated: mission.battery_charge" in line and "(reported)" in line


#: campaign problem 28 (rng [29, 28]: 530 lb, 1883 m ISA+20, 3.8 min hover then 14 km, minimum fuel; stage I
#: and II geared)
PROBLEM_28 = {"architecture": "series_hybrid", "payload": "530 lb",
              "conditions": {"altitude": "1883 m", "temperature_offset": "20 K"},
              "mission": [{"hover": "3.8 min"}, {"cruise": {"distance": "14 km", "speed": "free"}}],
              "objective": "fuel_mass", "design": {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}},
              "branches": {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"}}


def test_battery_assist_whose_start_stops_at_the_iteration_limit_is_solved_from_its_redrawn_start(solves):
    """Campaign problem 28: battery assist from 0.3 stops at IPOPT's 500-iteration limit (no verdict); its
    redrawn start (the problem with battery assist's bounds forced solves the same two) reaches the answer of
    9605a5a, 1.24287 kg at share 0.9 (measured 1.2428665306; 1e-6); no battery 2.33455 kg beside it. Three
    IPOPT solves: battery assist's start, no battery's start, then battery assist's redrawn start (solved where
    its own starts failed beside a no-battery success)."""
    problem = problem_from_dict(PROBLEM_28)
    sol = api.solve_branch(problem, problem.branches()[0])
    fams = _families(sol)
    assert fams[strategy.BATTERY_ASSIST]["reported"]
    assert fams[strategy.NO_BATTERY]["objective"] == pytest.approx(2.33455477, rel=1e-6)
    assert sol.objective == pytest.approx(1.2428665306, rel=1e-6)
    assert sol["battery_power_fraction"] == pytest.approx(0.9, abs=1e-6)
    assert [(s, st) for s, st, _ in solves] == [((strategy.GAMMA_MIN, 0.9), "Maximum_Iterations_Exceeded"),
                                              ((0.0, 0.0), "Solve_Succeeded"),
                                              ((strategy.GAMMA_MIN, 0.9), "Solve_Succeeded")]


def test_battery_assist_without_a_verdict_is_re_solved_from_the_no_battery_optimum(solves):
    """strategy.family_steps on problem 28 with battery assist's steps cut to its start from 0.3 (which stops at
    IPOPT's 500-iteration limit, no verdict): battery assist is re-solved from the no-battery optimum (2.33455
    kg of fuel) and reaches 1.24287 kg at share 0.9, the answer of its redrawn start (measured 1.2428665306;
    1e-6)."""
    problem = problem_from_dict(PROBLEM_28)
    branch = problem.branches()[0]
    solver = api.problem_solver(problem, branch)
    parts = [(name, fixed, api._first_steps(sub, branch, solver, further))
             for name, fixed, sub, further in strategy.battery_problems(problem, solver)]
    name, fixed, steps = parts[0]
    assert name == strategy.BATTERY_ASSIST
    parts[0] = (name, fixed, strategy.Steps(steps.starts))  # its start only
    cands = strategy.family_steps(solver, api.problem_parameters(problem), api._bounds(problem, branch, solver),
                                  parts)
    resolved = [c for c in cands if c.extra.get("start") == "from the no battery optimum"]
    assert len(resolved) == 1 and resolved[0].extra["family"] == strategy.BATTERY_ASSIST
    assert resolved[0].objective == pytest.approx(1.2428665306, rel=1e-6)
    assert [st for _, st, _ in solves] == ["Maximum_Iterations_Exceeded", "Solve_Succeeded", "Solve_Succeeded"]


@pytest.mark.parametrize(("spec", "expected"), [
    ({"min": 0.0, "max": 0.9, "initial": 0.0}, [(strategy.GAMMA_MIN, 0.9, strategy.ASSIST_START)]),
    ({"min": 0.0, "max": 0.9, "initial": 0.6}, [(strategy.GAMMA_MIN, 0.9, 0.6)]),  # its own initial: inside
    ({"min": 0.0, "max": 0.2, "initial": 0.0}, [(strategy.GAMMA_MIN, 0.2, 0.125)]),  # 0.3 outside: the middle
    ({"min": 0.1, "max": 0.9, "initial": 0.3}, []),  # a least share above 0: the problem's one NLP
    ({"min": 0.0, "max": 0.05, "initial": 0.0}, []),  # no share above GAMMA_MIN: the problem's one NLP
])
def test_the_battery_split_applies_where_the_share_may_be_0_and_above_gamma_min(spec, expected):
    """battery_families: battery assist's bounds and start share, "no battery" beside it; none where the
    problem's own bounds keep the battery or leave no room above GAMMA_MIN."""
    fams = strategy.battery_families(spec, {"initial": 5.0, "min": 0.1, "max": 500.0})
    got = [(b["battery_power_fraction"][0], b["battery_power_fraction"][1], s[0]["battery_power_fraction"])
           for name, b, s in fams if name == strategy.BATTERY_ASSIST]
    assert got == [pytest.approx(e) for e in expected]
    if expected:
        names = {name: (b, s) for name, b, s in fams}
        assert names[strategy.NO_BATTERY][0] == {"battery_power_fraction": (0.0, 0.0)}
        assert [s.get("fuel_mass") for s in names[strategy.NO_BATTERY][1]] == [None, 10.0, 20.0]


def _solution(success: bool, objective: float, family: str) -> nlp.Solution:
    """A stub solve's result (no IPOPT): status, objective and family only."""
    return nlp.Solution(status="optimal" if success else "infeasible", success=success, objective=objective,
                        objective_name="gross_mass", objective_kind="mass", sense="min", iterations=1,
                        wall_time=0.0, values={}, kinds={}, parameters={}, residuals={},
                        violated=[] if success else [("mission.battery_charge", 1.0)], active=[], sensitivities={},
                        extra={"family": family})


class _Counting:
    """A solver stand-in for :func:`strategy.with_fallbacks`: its name and the solves made, nothing else."""

    class nlp:  # noqa: N801 - the attribute a solver has
        name = "stub"

    def solves_made(self) -> int:
        return 0


def test_a_fallbacks_success_replaces_its_familys_failure_and_reason():
    """Every default step failed (both families infeasible, each with its reason); a fallback of the problem's
    own bounds succeeds: the family row it is reported under shows its status and objective, no stale reason."""
    failed = _solution(False, float("nan"), strategy.BATTERY_ASSIST)
    failed.extra["families"] = strategy._family_table(
        [failed, _solution(False, float("nan"), strategy.NO_BATTERY)], None)
    assert all("reason" in f for f in failed.extra["families"])
    out = strategy.with_fallbacks(failed, [lambda: _solution(True, 600.0, "")], _Counting(), {}, {})
    rows = {f["family"]: f for f in out.extra["families"]}
    assert rows[strategy.BATTERY_ASSIST] == {"family": strategy.BATTERY_ASSIST, "status": "optimal",
                                             "objective": 600.0, "reported": True}
    assert rows[strategy.NO_BATTERY]["reason"] == "violated: mission.battery_charge (1)"
    assert out.success and out.extra["fallbacks"] == "run"


#: campaign problems of results/reliability_hybrid.jsonl (016c5fc) whose default answer missed an optimum that
#: the same family forced (``battery_power_fraction: {min: 0.05, max: 0.9, initial: 0.3}``) found, on the branch
#: of the best alternative: (problem dict, branch, the forced family's answer [kg of fuel], the default's then)
_FUEL = {"objective": "fuel_mass", "design": {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}}}
MISSED = {
    # battery assist's start from 0.3 locally infeasible; its redrawn start (the forced family's) reaches it
    1394: ({"architecture": "series_hybrid", "payload": "603 lb",
            "conditions": {"altitude": "2831 m", "temperature_offset": "-1 K"},
            "mission": [{"hover": "2.6 min"}, {"cruise": {"distance": "4.25 km", "speed": "free"}},
                        {"payload_change": "-291.4 lb"}, {"cruise": {"distance": "18.9 km", "speed": "free"}},
                        {"reserve": 0.13}], **_FUEL},
           {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"}, 1.9528278884, 3.13442806),
    # the fast-engine start computed at battery assist's share 0.3 (at share 0 it re-solved the 2.22283 kg one)
    2106: ({"architecture": "series_hybrid", "payload": "388 lb",
            "conditions": {"altitude": "834 m", "temperature_offset": "-24 K"},
            "mission": [{"hover": "3.8 min"}, {"cruise": {"distance": "11.8 km", "speed": "free"}},
                        {"payload_change": "-209.7 lb"}, {"cruise": {"distance": "27.3 km", "speed": "free"}},
                        {"cruise": {"distance": "10.3 km", "speed": "free"}}], **_FUEL},
           {"n_rotors": 4, "stage_I": "direct", "stage_II": "geared"}, 2.2176915730, 2.22283090),
    # the single solve of study 1730's first Pareto point (the front's point: 0.30296 kg)
    1730: ({"architecture": "series_hybrid", "payload": "111 lb",
            "conditions": {"altitude": "1516 m", "temperature_offset": "-11 K"},
            "mission": [{"hover": "4.9 min"}, {"cruise": {"distance": "14.1 km", "speed": "free"}}],
            "constraints": ["gross_mass <= 92.24981363914 kg"], **_FUEL},
           {"n_rotors": 4, "stage_I": "geared", "stage_II": "geared"}, 0.3029599619, 0.50509744),
}


@pytest.mark.parametrize("index", sorted(MISSED))
def test_the_default_is_at_least_the_forced_battery_assist_family(index):
    """Each battery family is solved as the problem with that family forced would be (its start, redrawn start,
    generator-speed and fast-engine starts, each computed at the family's share: strategy.battery_problems), so
    the default reaches the forced family's answer on the three campaign problems it missed at 016c5fc (forced
    family measured on the same branch; 1e-6), and that family forced gives no better one."""
    d, branches, forced, before = MISSED[index]
    problem = problem_from_dict({**d, "branches": branches})
    sol = api.solve_branch(problem, problem.branches()[0])
    assert sol.success and sol.objective == pytest.approx(forced, rel=1e-6)
    assert sol.objective < before * (1 - 1e-3)
    alone = problem_from_dict({**d, "branches": branches, "design": {"battery_power_fraction": {
        "min": strategy.GAMMA_MIN, "max": 0.9, "initial": strategy.ASSIST_START}}})
    assert not strategy.battery_problems(alone, api.problem_solver(alone, alone.branches()[0]))
    assert api.solve_branch(alone, alone.branches()[0]).objective >= sol.objective * (1 - 1e-9)
