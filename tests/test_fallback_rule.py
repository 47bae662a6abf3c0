"""The fallbacks of a branch run only where no branch of the problem is feasible (issue 29, L2 of the lead's
brief): every branch's default steps first, then the fallbacks where none succeeded; a failed branch beside a
feasible one gets neither fallbacks nor a retry from the solved branches and says so; the answer is the same
with one process or two."""

from __future__ import annotations

import pytest

from hybridopt.inputs.problem import problem_from_dict
from hybridopt.optimizer.nlp import Solver
from hybridopt.output.report import summary
from hybridopt.solvers import orchestrator as api
from hybridopt.solvers import robust as solving
from hybridopt.solvers import strategy

#: the Section 5 IC engine (400 lb payload, 15 lb fuel, maximum range): H and X, each ~10 IPOPT iterations
SPEC = {"architecture": "ic_engine", "payload": "400 lb", "design": {"fuel_mass": "15 lb"}}


class _Stopped:
    """A branch's solver whose every solve IPOPT stops after 3 iterations (its default steps fail for real:
    each takes 8-10 from the problem's own start); the fallbacks and retries use the solver itself."""

    def __init__(self, solver):
        self._solver = solver

    def solve(self, params=None, **kw):
        return self._solver.solve(params, **{**kw, "max_iter": 3})

    def __getattr__(self, name):
        return getattr(self._solver, name)


@pytest.fixture
def failing(monkeypatch):
    """``failing(*layouts)``: those branches' default steps fail; returns the fallbacks run, per branch name."""
    ran: list[str] = []
    real, fallbacks = strategy.solve_families, api._fallbacks

    def spied(problem, branch, *a, **kw):
        return [lambda f=f: ran.append(branch.name) or f() for f in fallbacks(problem, branch, *a, **kw)]

    def setup(*layouts):
        def solve_families(solver, *a, **kw):
            stopped = any(f"[{x}-type]" in solver.nlp.name for x in layouts)
            return real(_Stopped(solver) if stopped else solver, *a, **kw)

        monkeypatch.setattr(strategy, "solve_families", solve_families)
        monkeypatch.setattr(api, "_fallbacks", spied)
        return ran

    return setup


def _answers(res):
    return [(s.branch, s.status, s.objective, dict(s.values), s.extra.get("fallbacks"), s.extra.get("reason"))
            for s in res.solutions]


def test_a_branch_beside_a_feasible_one_runs_no_fallback_and_says_so(failing, monkeypatch):
    """X's default steps fail, H's succeed: neither X's fallbacks nor a retry from H's solution are run
    (``api.NO_RETRY``); X is left infeasible, its reason and the summary naming the rule. H is the answer, the
    same as with nothing failing (1e-9), and processes 2 gives the same solutions."""
    problem = problem_from_dict(SPEC)
    api.clear_cache()
    plain = api.solve(problem, speed_sweep=False, ceiling=False)
    ran = failing("X")
    calls: dict[str, int] = {}  # IPOPT solves per branch, counted at the solver
    solve = Solver.solve

    def counted(self, *a, **kw):
        calls[self.nlp.name] = calls.get(self.nlp.name, 0) + 1
        return solve(self, *a, **kw)

    monkeypatch.setattr(Solver, "solve", counted)
    res = api.solve(problem, speed_sweep=False, ceiling=False)
    h, x = res.solutions
    assert ran == [] and not x.success and h.success
    # the branch's solves: every IPOPT run of its first pass, nothing after it
    assert (h.extra["solves"], x.extra["solves"]) == (calls["ic_engine [H-type]"], calls["ic_engine [X-type]"])
    assert x.extra["solves"] == 4  # measured on this problem (5 with the retry, before api.NO_RETRY)
    why = "not run (nor a retry from another branch's solution): branch H-type is feasible"
    assert x.extra["fallbacks"] == why
    assert x.extra["reason"].endswith(f"no start succeeded, fallbacks {why}")
    assert f"no start succeeded; fallbacks {why}" in summary(res)
    assert res.best.objective == pytest.approx(plain.best.objective, rel=1e-9)
    api.clear_cache()
    assert _answers(api.solve(problem, speed_sweep=False, ceiling=False, processes=2)) == _answers(res)


def test_where_no_branch_is_feasible_every_branch_runs_its_fallbacks(failing):
    """Both branches' default steps fail: each runs its fallbacks (the first redrawn start solves it), the
    answer that of the plain solve (1e-7: another start, the same optimum), the IPOPT solves of both passes
    counted; processes 2 gives the same solutions."""
    problem = problem_from_dict(SPEC)
    api.clear_cache()
    plain = api.solve(problem, speed_sweep=False, ceiling=False)
    ran = failing("H", "X")
    res = api.solve(problem, speed_sweep=False, ceiling=False)
    assert sorted(set(ran)) == ["H-type", "X-type"]
    for s, p in zip(res.solutions, plain.solutions, strict=True):
        assert s.success and s.extra["fallbacks"] == "run"
        assert s.objective == pytest.approx(p.objective, rel=1e-7)
        assert s.extra["solves"] > p.extra["solves"]
    api.clear_cache()
    assert _answers(api.solve(problem, speed_sweep=False, ceiling=False, processes=2)) == _answers(res)


def test_a_capped_solve_is_the_uncapped_one_up_to_its_cap():
    """``max_iter`` (a role's cap, ``robust.ROLE_MAX_ITER``): a solve that converges within the cap is the
    uncapped solve bit for bit (the same IPOPT iterates: an instance per cap sharing the derivatives); below
    it IPOPT stops at exactly the cap (here at a point that violates the cruise momentum rows, 244 N: said)
    and the solution records the role's cap."""
    problem = problem_from_dict({**SPEC, "branches": {"layout": "H"}})
    br = problem.branches()[0]
    solver = api.problem_solver(problem, br)
    pv, bounds = api.problem_parameters(problem), api._bounds(problem, br, solver)
    poor = {k: (v * 1e-3 if "mass" in k else v) for k, v in api._start(problem, br, problem.initial(br)).items()}
    free = solving.attempt(solver, pv, bounds, poor, diagnose=False)
    assert free.success and free.iterations > 20  # 88 measured
    same = solving.attempt(solver, pv, bounds, poor, diagnose=False, max_iter=free.iterations)
    assert same.success and same.iterations == free.iterations and dict(same.values) == dict(free.values)
    cut = solving.attempt(solver, pv, bounds, poor, diagnose=False, max_iter=20)
    assert not cut.success and cut.iterations == 20 and cut.extra["iteration_cap"] == 20
    assert cut.violated and solving.reason(cut).startswith("violated: cruise.4.momentum")
