"""The solve of a problem: its solvers built once and cached, its parameter values, every branch solved by the
robust strategy, off-design missions, the hover ceiling and the speed sweep. The public entry point is
:func:`hybridopt.solve`.
"""

from __future__ import annotations

import functools
import math
import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from hybridopt import architectures
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.inputs.problem import Problem
from hybridopt.optimizer import parametric
from hybridopt.optimizer.nlp import Solution, Solver, best_of
from hybridopt.optimizer.solution import better
from hybridopt.output.result import ProblemResult, branch_of, vertical_limit
from hybridopt.solvers import robust as solving
from hybridopt.solvers import strategy
from hybridopt.util import activity, grids, units

_CACHE: dict[tuple[Any, ...], Solver] = {}
#: the starting values a problem's own build declares (:func:`problem_start`): a pure function of its key,
#: kept so that a problem's repeated solves build it once; bounded (a long study's points)
_DECLARED: dict[tuple[Any, ...], dict[str, float]] = {}
_DECLARED_MAX = 256


def clear_cache() -> None:
    """Forget every built solver and declared start (memory only: no answer depends on them)."""
    _CACHE.clear()
    _DECLARED.clear()


def _frozen(values: Mapping[str, Any] | None) -> tuple[tuple[str, float], ...]:
    """A hashable, order-free form of SI values (a build's guess)."""
    return tuple(sorted((k, float(v)) for k, v in (values or {}).items() if v is not None))


def get_solver(branch: Any, options: Any, guess: Mapping[str, float] | None = None,
               params: Parameters | None = None, architecture: str = "battery_electric") -> Solver:
    """The (cached) solver of an architecture, branch, build options, starting guess and parameter set; built on
    first use only.

    Parameter values are NLP parameters, so one build serves every parameter set, payload and bound. ``guess``
    and ``params`` set only the declared starting values and scales; they are part of the key, so a solver is
    a pure function of the arguments (never of what the process built before). A problem's solvers are built
    at the defaults (:func:`problem_solver`) and its starts computed from the problem (:func:`problem_start`).
    """
    # custom callables compare by identity; the key holds them (not their ids), so a new function can never
    # meet a solver built for a collected one at the same address
    key = (architecture, branch, options, options.custom_objective, tuple(c[1] for c in options.custom_constraints),
           _frozen(guess), params)
    if key not in _CACHE:
        kwargs = {"params": params} if params is not None else {}
        _CACHE[key] = architectures.get(architecture).build(branch, options, guess=guess, **kwargs)
    return _CACHE[key]


def parameter_values(params: Parameters, payload: float | str) -> dict[str, float]:
    """NLP parameter values (SI) for a parameter set and a payload (SI kg, or a quantity such as ``"400 lb"``)."""
    return {**params.as_dict(), "payload_mass": units.parse_quantity(payload, "mass") if isinstance(payload, str)
            else payload}


def _design_ranges(problem: Problem, branch: Any) -> dict[str, tuple[float, float]]:
    """SI ranges of the branch's free design variables (those a multi-start redraws)."""
    return {name: (spec["min"], spec["max"]) for name, spec in problem.design.items()
            if "fixed" not in spec and name not in branch.inactive}


def _starts(problem: Problem, branch: Any) -> tuple[list[dict[str, float]], list[dict[str, float]],
                                                     list[dict[str, float]]]:
    """Design-value starts (the default's, its deferred ones, the further ones of a larger ``multistart``): the
    problem's initial values, plus ``multistart - 1`` redrawn ones, the first of one fixed sequence
    (:func:`strategy.redraws`)."""
    g = problem.initial(branch)
    deferred, extra = strategy.redraws(
        lambda n: solving.perturbed_starts(g, _design_ranges(problem, branch), n, seed=0), problem.multistart)
    return [g], deferred, extra


def mission_solver(problem: Problem, branch: Any, mission: Any, objective: str, sense: str,
                   options: Any = None) -> Solver:
    """The (cached) solver of a mission flown by one branch of the problem's architecture."""
    from hybridopt.missions import mission as mission_mod

    options = options or problem.options()
    if problem.verbose:  # IPOPT's output asked for: a build of the problem's own, not cached
        return mission_mod.build(problem.architecture, branch, options, mission, problem.params,
                                 guess=problem.initial(branch), objective=objective, sense=sense, verbose=True)
    key = ("mission", problem.architecture, branch, options, mission, objective, sense)
    if key not in _CACHE:
        # built at the architecture's default guess and the report's parameters: the compiled solver (its
        # scales and declared starts) never depends on which problem asked first; starts: problem_start
        _CACHE[key] = mission_mod.build(problem.architecture, branch, options, mission, DeSmidt2020,
                                        objective=objective, sense=sense)
    return _CACHE[key]


def problem_start(problem: Problem, branch: Any, options: Any = None, mission: Any = None,
                  objective: str | None = None, sense: str | None = None) -> dict[str, float]:
    """SI starting value of every unknown of the problem's build for ``branch``: those a build with the
    problem's own initial design values and parameters declares (the numeric twin's closed design and the
    mission's points at it). A pure function of the problem (memoised): the start of a solve never depends on
    the solvers built before. ``mission`` (default the problem's) and its ``objective``/``sense``: an
    off-design mission's build."""
    from hybridopt.missions import mission as mission_mod

    options = options or problem.options()
    guess = problem.initial(branch)
    mission = mission if mission is not None else problem.mission
    objective, sense = objective or problem.objective, sense or problem.sense
    key = (problem.architecture, branch, options, options.custom_objective,
           tuple(c[1] for c in options.custom_constraints), mission, objective, sense, _frozen(guess), problem.params)
    if key not in _DECLARED and mission is None and not problem.verbose:
        # an architecture's build declares its start_point at the guess (tests/test_study_points.py): where that
        # covers every unknown, it is the declared start without a build (~40 ms of the hybrid's, per point)
        numeric = problem.arch.start_point(branch, guess, problem.payload, problem.params, options)
        names = get_solver(branch, options, architecture=problem.architecture).nlp.variables
        if all(k in numeric and math.isfinite(numeric[k]) for k in names):
            return {k: float(numeric[k]) for k in names}
    if key not in _DECLARED:
        if mission is None:
            built = problem.arch.build(branch, options, problem.params, guess=guess)
        else:
            built = mission_mod.build(problem.architecture, branch, options, mission, problem.params, guess=guess,
                                      objective=objective, sense=sense)
        if len(_DECLARED) >= _DECLARED_MAX:
            _DECLARED.clear()
        _DECLARED[key] = {n: float(v.init) for n, v in built.nlp.variables.items()}
    return dict(_DECLARED[key])


#: the mission's flight-condition parameters (hybridopt.missions.mission) and the model parameters they default to
FLIGHT_CONDITION = {"mission.altitude": "altitude", "mission.temperature_offset": "temperature_offset",
                    "mission.battery_temperature": "battery_temperature"}


def flight_condition(params: Parameters, conditions: Mapping[str, float] | None = None) -> dict[str, float]:
    """Values of a mission's flight-condition parameters: ``conditions`` (an off-design case's, SI) where given,
    else the design condition of ``params``."""
    given = conditions or {}
    return {k: given.get(name, getattr(params, name)) for k, name in FLIGHT_CONDITION.items()}


def problem_parameters(problem: Problem, payload: float | None = None) -> dict[str, float]:
    """NLP parameter values of a problem: the model's, the design payload and, with a mission, its payload and
    flight condition (the design condition)."""
    pv = parameter_values(problem.params, problem.payload if payload is None else payload)
    if problem.mission is not None:
        pv["mission.payload"] = problem.mission_payload if problem.mission_payload is not None else pv["payload_mass"]
        pv["mission.fuel_fraction"] = 1.0
        pv.update(flight_condition(problem.params))
    return pv


def problem_solver(problem: Problem, branch: Any, options: Any = None) -> Solver:
    """The solver of one branch of a problem (cached unless IPOPT output is asked for)."""
    if problem.mission is not None:
        return mission_solver(problem, branch, problem.mission, problem.objective, problem.sense, options)
    options = options or problem.options()
    if problem.verbose:
        return problem.arch.build(branch, options, problem.params, guess=problem.initial(branch), verbose=True)
    return get_solver(branch, options, architecture=problem.architecture)  # at the defaults: see problem_start


def _bounds(problem: Problem, branch: Any, solver: Solver) -> dict[str, tuple[float, float]]:
    return {k: v for k, v in problem.bounds(branch).items() if k in solver.nlp.variables}


#: redrawn starts tried, after the problem's own, when no start of a branch succeeds (the campaign of
#: results/reliability.md: with 3, multi-start 8 still found 5 of 316 "infeasible" problems feasible)
RETRY_STARTS = 7
#: their seed (the default strategy's redraws use seed 0)
RETRY_SEED = 3


def _start(problem: Problem, branch: Any, design: Mapping[str, float], payload: float | None = None
           ) -> dict[str, float]:
    """The architecture's numeric start (SI) at design values ``design`` over the problem's own start of every
    unknown (:func:`problem_start`): poor at worst, never missing."""
    return {**problem_start(problem, branch),
            **problem.arch.start_point(branch, design, problem.payload if payload is None else payload,
                                       problem.params, problem.options())}


def _payload_walk(problem: Problem, branch: Any, solver: Solver, bounds: Mapping[str, tuple[float, float]],
                  fraction: float = 0.5, parameters: Mapping[str, float] | None = None,
                  max_iter: int | None = None) -> Any:
    """A fallback: solve at ``fraction`` of the design payload (where a start closes more easily), then walk the
    payload up to the design's (:func:`solving.continuation`, each solve within ``max_iter``); ``parameters``:
    NLP parameter values held."""
    def run() -> Solution | None:
        p0 = fraction * problem.payload
        start = _start(problem, branch, {**problem.initial(branch), "payload_mass": p0}, p0)

        def at(s: float) -> dict[str, float]:
            pv = problem_parameters(problem, p0 + s * (problem.payload - p0))
            if problem.mission is not None and problem.mission_payload is None:
                pv["mission.payload"] = pv["payload_mass"]
            return {**pv, **(parameters or {})}

        return solving.continuation(solver, at, bounds, start, max_iter=max_iter)

    return run


def _fallbacks(problem: Problem, branch: Any, solver: Solver, pv: Mapping[str, float],
               bounds: Mapping[str, tuple[float, float]], parameters: Mapping[str, float] | None = None
               ) -> list[Any]:
    """A branch's fallbacks: :data:`RETRY_STARTS` redrawn starts, then a walk up in payload, each solve within
    the fallback role's iteration cap (:data:`hybridopt.solvers.robust.ROLE_MAX_ITER`)."""
    # the redraws are one fixed sequence (never dependent on multistart: more starts only add), drawn where the
    # first fallback runs (most branch solves need none: 0.4 ms of the Section 5 hybrid's 6 ms)
    redrawn = functools.cache(lambda: solving.perturbed_starts(problem.initial(branch), _design_ranges(problem, branch),
                                                               RETRY_STARTS, seed=RETRY_SEED))
    cap = solving.ROLE_MAX_ITER["fallback"]
    return [*(lambda i=i: solving.attempt(solver, pv, bounds, _start(problem, branch, redrawn()[i]), max_iter=cap)
              for i in range(RETRY_STARTS)),
            _payload_walk(problem, branch, solver, bounds, parameters=parameters, max_iter=cap)]


def solve_branch(problem: Problem, branch: Any, *, options: Any = None,
                 parameters: Mapping[str, float] | None = None, fallbacks: bool = True) -> Solution:
    """Solve one branch of a problem by :func:`strategy.solve_families`: the problem's default starts, each
    consistent with the hover sizing, and its families (the series hybrid's "no battery"); where none
    succeeds, redrawn starts and a walk up in payload (``fallbacks`` False: left to :func:`solve_fallbacks`,
    the failure marked ``extra["fallbacks"]`` "pending"); then a larger ``multistart``'s further starts.
    ``options`` (default the problem's) and ``parameters`` (NLP parameter values over the problem's): a study
    point no problem file states (a Pareto front's epsilon bound, a mission segment's distance)."""
    from hybridopt.inputs.safety import branch_reason, infeasible_solution, with_controllability

    reason = branch_reason(problem, branch)
    if reason:  # no design of this branch can meet a requirement: said without a solve
        return infeasible_solution(problem, branch, reason)
    activity.note(f"{problem.architecture}: solving {branch.name}")
    solver = problem_solver(problem, branch, options)
    pv = {**problem_parameters(problem), **(parameters or {})}
    bounds = _bounds(problem, branch, solver)
    _, deferred, extra = _starts(problem, branch)
    # the battery families (series hybrid): each a problem of its own, solved by its own whole first steps; the
    # problem's own steps then only its redrawn start, which a larger multistart solves in its own bounds
    parts = [(name, fixed, _first_steps(sub, branch, solver, further))
             for name, fixed, sub, further in strategy.battery_problems(problem, solver)]
    own = _first_steps(problem, branch, solver) if not parts else strategy.Steps(
        [], deferred=[lambda s=s: _start(problem, branch, s) for s in deferred])
    best = strategy.solve_families(solver, pv, bounds, own.starts, [_start(problem, branch, s) for s in extra],
                                   _fallbacks(problem, branch, solver, pv, bounds, parameters), own.fams,
                                   own.deferred, more=problem.multistart > strategy.DEFAULT_STARTS,
                                   followups=own.followups, run_fallbacks=fallbacks, parts=parts)
    best.branch, best.branch_value = branch.name, branch
    return with_controllability(problem, branch, best)


def solve_fallbacks(problem: Problem, branch: Any, first: Solution) -> Solution:
    """The fallbacks :func:`solve_branch` left pending (``fallbacks`` False) of a branch whose first pass
    ``first`` no default step solved (:func:`strategy.with_fallbacks`)."""
    from hybridopt.inputs.safety import with_controllability

    solver = problem_solver(problem, branch)
    pv, bounds = problem_parameters(problem), _bounds(problem, branch, solver)
    best = strategy.with_fallbacks(first, _fallbacks(problem, branch, solver, pv, bounds), solver, pv, bounds)
    best.branch, best.branch_value = branch.name, branch
    return with_controllability(problem, branch, best)


def _fallback_item(problem: Problem, item: tuple[Any, Solution]) -> Solution:
    """:func:`solve_fallbacks` of ``item`` (branch, its first pass) in :func:`hybridopt.solvers.forked.map_shared`'s
    argument order."""
    return solve_fallbacks(problem, item[0], item[1])


def _families(problem: Problem, branch: Any, solver: Solver) -> list[tuple[str, Any, list[Any]]]:
    """:func:`strategy.families` of a branch with their starts (each computed when tried)."""
    g = problem.initial(branch)
    return [(name, fixed, [lambda d=d: _start(problem, branch, {**g, **d}) for d in designs])
            for name, fixed, designs in strategy.families(problem, solver, branch)]


def _first_steps(problem: Problem, branch: Any, solver: Solver, further: Sequence[Mapping[str, float]] | None = None
                 ) -> strategy.Steps:
    """The first steps of a branch of ``problem`` (:class:`strategy.Steps`), every start computed from
    ``problem`` itself: its own start, its family starts and follow-ups, and its default redrawn start, solved
    only where those before it failed; with ``further`` (a battery family's, :func:`strategy.battery_problems`):
    those design values (over its initial ones) each only where those before it failed, and, where there are
    none, the redrawn start apart (:func:`strategy.family_steps`). No battery's further starts (its fuel twice
    and four times the problem's) stand in for its redraw: in the 1000 series-hybrid problems of
    ``results/reliability_hybrid.jsonl`` at 016c5fc no battery forced (its start and redraw) never beat the
    default, whose no battery had those starts and no redraw."""
    default, deferred, _ = _starts(problem, branch)
    g = problem.initial(branch)
    redrawn = [lambda s=s: _start(problem, branch, s) for s in deferred]
    later = [lambda d=d: _start(problem, branch, {**g, **d}) for d in further or ()]
    return strategy.Steps([_start(problem, branch, s) for s in default], _families(problem, branch, solver),
                          redrawn if further is None else later, _followups(problem, branch, solver),
                          () if further is None or later else redrawn)


def _followups(problem: Problem, branch: Any, solver: Solver) -> list[strategy.Followup]:
    """:func:`strategy.first_steps`' starts that depend on the best optimum so far: the series hybrid's
    fast-engine start (:func:`hybridopt.solvers.family_starts.fast_engine_start`, computed from the problem
    alone) where that optimum hovers in the slow-engine family."""
    from hybridopt.solvers import family_starts

    if "generator_speed" not in solver.nlp.variables:
        return []
    g = problem.initial(branch)

    def fast(best: Solution) -> list[tuple[str, dict[str, float]]]:
        if not family_starts.hovers_slow(problem, best.values):
            return []
        return [(name, _start(problem, branch, {**g, **d}))
                for name, d in family_starts.fast_engine_start(problem, branch)]

    return [fast]


def solve_branches(problem: Problem, branches: Sequence[Any]) -> list[Solution]:
    """:func:`solve_branch` of each branch, in order."""
    return [solve_branch(problem, br) for br in branches]


def _solve_one(problem: Problem, fallbacks: bool, branch: Any) -> Solution:
    """:func:`solve_branch` with the arguments in a job's order."""
    return solve_branch(problem, branch, fallbacks=fallbacks)


#: the expected cost [s] of a job by architecture and kind (the order of a pooled list only, heaviest first,
#: never an answer): CPU seconds per job measured on issue 29's two-leg comparison (benchmarks/trust.py
#: TWO_LEGS: a series-hybrid branch 2.5-5.1 s, its hover ceiling 0.6 s; a battery-electric branch 0.2 s, its
#: fallbacks 0.5-1.8 s; an IC-engine branch 0.2 s, its ceiling 0.25 s), else the architecture's branch cost
#: (an explanation: a few solves of the problem)
_COST = {("series_hybrid", "branch"): 4.0, ("series_hybrid", "ceiling"): 0.6,
         ("battery_electric", "branch"): 0.2, ("battery_electric", "fallbacks"): 1.2,
         ("ic_engine", "branch"): 0.2, ("ic_engine", "ceiling"): 0.25}


def _job(problem: Problem, kind: str, fn: Any, *args: Any) -> tuple[float, Any, tuple[Any, ...]]:
    """A job of a pooled list: (its expected cost, :data:`_COST`; a module-level function; its picklable
    arguments)."""
    arch = problem.architecture
    return _COST.get((arch, kind), _COST.get((arch, "branch"), 1.0)), fn, args


def _run_job(job: tuple[float, Any, tuple[Any, ...]]) -> Any:
    """One job of :func:`_drive`'s list, in whichever process takes it."""
    return job[1](*job[2])


def solve(problem: Problem, *, speed_sweep: bool = True, explain: bool = True, processes: int = 1,
          ceiling: bool = True) -> ProblemResult:
    """Solve every branch of ``problem`` and pick the best; optionally sweep speed at the best design.

    Every branch's default steps first (its starts and families, :func:`solve_branch` without fallbacks); only
    where none of them solved any branch, the fallbacks of each branch (:func:`solve_fallbacks`), so that a
    feasible problem is not called infeasible for a poor start. A failed branch beside a feasible one gets no
    further solve (neither fallbacks nor a retry from the solved branches' values, :data:`NO_RETRY`) and says so
    in its reason (and ``extra["fallbacks"]``: "not run (...): branch ... is feasible"). Where no branch is
    feasible and ``explain``, ``infeasibility`` says why in words: each user constraint with the best value
    the others allow (one more solve per constraint), else the physical limits met. ``processes`` 2: each of
    these steps' jobs (the branches, then the fallbacks, then the explanation, the speed sweep, the off-design
    cases and the hover ceiling) shared with one forked child (the same solutions whatever the split,
    :func:`solve_all`; ``hybridopt solve`` does).
    ``ceiling`` False: no hover ceiling (a campaign's alternatives need only the optimum)."""
    return solve_all([problem], speed_sweep=speed_sweep, explain=explain, processes=processes, ceiling=ceiling)[0]


def solve_all(problems: Sequence[Problem], *, speed_sweep: bool = True, explain: bool = True, processes: int = 1,
              ceiling: bool = True) -> list[ProblemResult]:
    """:func:`solve` of each problem (a comparison's architectures), their steps run as one job list per
    round over all problems, heaviest first (:func:`_drive`): each problem's result is its own :func:`solve`'s,
    serially or with ``processes`` 2, whatever the other problems."""
    procs = 1 if any(p.verbose for p in problems) else processes
    return _drive([_steps(p, speed_sweep=speed_sweep, explain=explain, ceiling=ceiling, processes=processes)
                   for p in problems], procs)


def _drive(steps: list[Any], processes: int) -> list[ProblemResult]:
    """Run the generators ``steps`` (:func:`_steps`) in rounds: every job they yield in a round is one list,
    heaviest first (stable: a problem's jobs in its own order), shared with one forked child kept for every
    round (:func:`hybridopt.solvers.forked.pooled`: the parent from the front, the child from the back); each
    generator gets its jobs' results back in its order, until it returns its result."""
    from hybridopt.solvers.forked import pooled

    out: list[Any] = [None] * len(steps)
    pending = dict(enumerate(steps))
    jobs = {i: next(g) for i, g in pending.items()}
    with pooled(processes) as pool:
        while jobs:
            order = _dealt(sorted(((i, k) for i in jobs for k in range(len(jobs[i]))),
                                  key=lambda ik: -jobs[ik[0]][ik[1]][0]))
            results = pool.map(_run_job, [jobs[i][k] for i, k in order])
            back: dict[int, list[Any]] = {i: [None] * len(js) for i, js in jobs.items()}
            for (i, k), r in zip(order, results, strict=True):
                back[i][k] = r
            nxt = {}
            for i in jobs:
                try:
                    nxt[i] = pending[i].send(back[i])
                except StopIteration as done:
                    out[i] = done.value
            jobs = nxt
    return out


def _dealt(heaviest_first: list[Any]) -> list[Any]:
    """A list taken from both ends (the parent from the front, the child from the back) in which each process
    takes the heaviest job left to it first: the jobs dealt in turn to the front and to the back."""
    return heaviest_first[::2] + heaviest_first[1::2][::-1]


def _steps(problem: Problem, *, speed_sweep: bool, explain: bool, ceiling: bool, processes: int) -> Any:
    """:func:`solve`'s steps as a generator: it yields each step's jobs (``_job`` tuples, never an empty list),
    is sent their results in order, and returns the :class:`ProblemResult`."""
    branches = problem.branches()
    sols = yield [_job(problem, "branch", _solve_one, problem, False, br) for br in branches]
    if not any(s.success and s.extra.get("fallbacks") != "pending" for s in sols):
        # no branch's default steps succeeded: each such branch's fallbacks (the same steps whatever the
        # multistart, so a larger one still only adds candidates)
        sols = yield from _each_failed(problem, branches, sols, "fallbacks", _fallback_item,
                                       lambda s: s.extra.get("fallbacks") == "pending")
    best = best_of(sols)
    if best is not None:  # a branch nothing of its own solved, beside a feasible one: no more solves (_not_run)
        for s in sols:
            if not s.success:
                _not_run(s, best)
    res = ProblemResult(problem, sols, best)
    tail = _tail(problem, res, speed_sweep=speed_sweep, explain=explain, ceiling=ceiling, processes=processes)
    if tail:
        for (key, _), value in zip(tail, (yield [job for _, job in tail]), strict=True):
            if key == "off_design":
                res.off_design.append(value)
            elif key.startswith("sweep:"):
                res.off_design_sweeps[key[len("sweep:"):]] = value
            else:
                setattr(res, key, value)
    return res


def _tail(problem: Problem, res: ProblemResult, *, speed_sweep: bool, explain: bool, ceiling: bool,
          processes: int) -> list[tuple[str, Any]]:
    """The jobs after the branches, each independent of the others (so shared like the branches): the
    infeasibility explanation, or the speed sweep, each off-design case and the hover ceiling of the best
    design; each as (the result's attribute, its job)."""
    best = res.best
    if best is None:
        return [("infeasibility", _job(problem, "explanation", _explained, problem, res, processes))] if explain else []
    tail = []
    if speed_sweep and problem.mission is None:
        tail.append(("speed_sweep", _job(problem, "speed_sweep", performance_vs_speed, problem, best)))
    for case in problem.off_design:
        if case.get("sweep"):
            tail.append((f"sweep:{case['name']}", _job(problem, "off_design", off_design_sweep, problem, best, case)))
        else:
            tail.append(("off_design", _job(problem, "off_design", _named_off_design, problem, best, case)))
    if problem.rotor_limits and ceiling:  # a problem about conditions: where the design can still hover
        tail.append(("hover_ceiling", _job(problem, "ceiling", hover_ceiling, problem, best)))
    return tail


def _named_off_design(problem: Problem, design: Solution, case: Mapping[str, Any]) -> tuple[str, Solution]:
    """(the case's name, :func:`solve_off_design` of it): an entry of ``ProblemResult.off_design``."""
    return case["name"], solve_off_design(problem, design, case)


def _explained(problem: Problem, res: ProblemResult, processes: int) -> dict[str, Any]:
    """``ProblemResult.infeasibility`` of a result without a feasible branch
    (:func:`hybridopt.solvers.infeasibility.explain`)."""
    from hybridopt.solvers.infeasibility import explain as why

    # its re-solves (a relaxed constraint, a leg's distance left free) are read for their optimum only: no hover
    # ceiling of theirs is reported; their jobs go to the running pool's child where it is idle (this job the
    # only one of its round), else are solved here (hybridopt.solvers.forked.Pool.map)
    return why(problem, res, lambda p: solve(p, speed_sweep=False, explain=False, ceiling=False,
                                             processes=processes), getattr(problem, "units", "us"))


def _each_failed(problem: Problem, branches: Sequence[Any], sols: list[Solution], kind: str, fn: Any,
                 which: Any) -> Any:
    """``sols`` with ``fn(problem, (branch, solution))`` in place of each solution that ``which`` selects, as
    one step's jobs of :func:`_steps` (a generator: ``yield from`` it; no jobs where none is selected)."""
    todo = [i for i, s in enumerate(sols) if which(s)]
    out = list(sols)
    if todo:
        done = yield [_job(problem, kind, fn, problem, (branches[i], sols[i])) for i in todo]
        for i, s in zip(todo, done, strict=True):
            out[i] = s
    return out


#: why a failed branch beside a feasible one is not retried from the solved branches' values
#: (:func:`_retry_from`): where the retry ran (before issue 29's pool), none of 537 on 1229 campaign problems
#: succeeded (results/strategy_evidence.md), nor any of the retries of issue 29's two-leg comparison and of
#: campaign problems rng [29, 0..] (docs/solve-strategy.md)
NO_RETRY = "nor a retry from another branch's solution"


def _not_run(sol: Solution, best: Solution) -> None:
    """Say why a failed branch had no further solves: another branch is feasible. Its fallbacks, where its
    default steps failed ("pending": the rule of :func:`solve`: on the campaign of issue 29 a fallback never
    found a problem's answer beside a feasible branch), and the retry from the solved branches (:data:`NO_RETRY`),
    not run."""
    why = f"not run ({NO_RETRY}): branch {best.branch} is feasible"
    if sol.extra.get("fallbacks") == "pending":
        sol.extra["fallbacks"] = why
        sol.extra["reason"] = f"{sol.extra.get('reason') or solving.reason(sol)}; no start succeeded, fallbacks {why}"
    elif sol.extra.get("fallbacks") == "run":  # its fallbacks failed; another branch's succeeded
        sol.extra["reason"] = (f"{sol.extra.get('reason') or solving.reason(sol)}; no start or fallback succeeded, "
                               f"{NO_RETRY} ({best.branch}): not run")


def _retry_from(problem: Problem, branch: Any, failed: Solution, solved: Sequence[Solution]) -> Solution:
    """Re-solve a failed branch from the solved branches' values (shared unknowns by name); its starts, IPOPT
    solves and wall time added to the branch's. Not a step of :func:`solve` (:data:`NO_RETRY`): the
    counterfactual of ``benchmarks/strategy_evidence.py``."""
    t0 = time.perf_counter()
    solver = problem_solver(problem, branch)
    n0 = solver.solves_made()
    pv, bounds = problem_parameters(problem), _bounds(problem, branch, solver)
    starts = [{k: v for k, v in n.values.items() if k in solver.nlp.variables} for n in solved]
    sol = solving.solve_robust(solver, pv, bounds, starts, max_iter=solving.ROLE_MAX_ITER["retry"])
    spent = {"solves": failed.extra.get("solves", 1) + solver.solves_made() - n0,
             "wall_time_s": failed.extra.get("wall_time_s", failed.wall_time) + time.perf_counter() - t0}
    if not sol.success:
        failed.extra["starts"] = failed.extra.get("starts", 1) + sol.extra.get("starts", 0)
        failed.extra.update(spent)
        return failed
    sol.extra.update(spent)
    sol.extra["starts"] = failed.extra.get("starts", 1) + sol.extra["starts"]
    sol.extra["start"] = "from another branch's solution"
    sol.branch, sol.branch_value = branch.name, branch
    return sol


#: outputs recorded at each point of an off-design sweep (those the mission has)
OFF_DESIGN_OUTPUTS = ("range", "radius", "hover_time", "takeoff_mass", "fuel_used", "mission_time",
                      "mission.battery_charge_used")


def off_design_sweep(problem: Problem, design: Solution, case: Mapping[str, Any]) -> list[dict[str, Any]]:
    """An off-design mission over payloads and/or fuel fractions (full factorial), the design frozen, on one
    built solver: each point its single solve (:func:`solve_off_design` of that case) and, as a second
    candidate kept only where it is better, a warm start from the previous point solved, one step away
    (solved in snake order, :mod:`hybridopt.util.grids`; the rows come back with the last name fastest)."""
    from hybridopt.output.answers import failure_words

    rows, prev = [], None
    for point in grids.snake_points(case["sweep"]):
        c = {**case, **point}
        sol = solve_off_design(problem, design, c)
        if prev is not None:  # the neighbour's answer only where better than the single solve (issue 29)
            near = solve_off_design(problem, design, c, x0=prev, walk=False)
            sol = near if better(near, sol) else sol
        if sol.success:
            prev = sol
        row = {**point, "status": sol.status, "objective": sol.objective if sol.success else math.nan,
               "violated": "" if sol.success else failure_words(sol, problem, problem.units),
               "limit": vertical_limit(sol, problem)}
        row.update({k: (sol.values[k] if sol.success else math.nan) for k in OFF_DESIGN_OUTPUTS if k in sol.values})
        if problem.uncertainty is not None:  # the frozen design's first-order sigma at this point
            row.update(off_design_sigmas(problem, design, c, sol))
        speeds = {k: sol.values[k] for k in sol.values if k.endswith(".speed") and k.startswith("mission.")}
        row.update({k: (v if sol.success else math.nan) for k, v in speeds.items()})
        rows.append(row)
    return grids.raster_sorted(rows, case["sweep"])


def solve_off_design(problem: Problem, design: Solution, case: Mapping[str, Any], x0: Solution | None = None,
                     *, walk: bool = True) -> Solution:
    """Fly another mission with the design frozen: its sizing variables fixed at ``design``'s values, the
    design payload as designed; only operating variables (speeds, trims, engine points) are free.

    A solve that fails from ``x0`` (default: the design's own values) is retried by continuation from the
    design's payload and full tank (:func:`_design_walk`), unless ``walk`` is False."""
    branch = branch_of(problem, design)
    solver, frozen = _off_design_solver(problem, design, case)
    pv = parameter_values(problem.params, problem.payload)
    pv["mission.payload"] = case["payload"] if case.get("payload") is not None else problem.payload
    pv["mission.fuel_fraction"] = case.get("fuel_fraction", 1.0)
    pv.update(flight_condition(problem.params, case.get("conditions")))  # the design stays at its own condition
    from_design = {k: design.values[k] for k in solver.nlp.variables if k in design.values}
    walks = [_design_walk(solver, pv, frozen, from_design, problem.payload, flight_condition(problem.params))]
    sol = solving.solve_robust(solver, pv, frozen, [x0 if x0 is not None else from_design], walks if walk else [])
    sol.branch, sol.branch_value = branch.name, branch
    return sol


def _off_design_solver(problem: Problem, design: Solution, case: Mapping[str, Any]
                       ) -> tuple[Solver, dict[str, tuple[float, float]]]:
    """The solver of an off-design case flown by ``design``'s branch and its frozen bounds (SI)."""
    # the problem's constraints bound the design, which is frozen here (and may name quantities the case's
    # mission does not have, e.g. the design problem's cruise_speed): the case flies without them
    solver = mission_solver(problem, branch_of(problem, design), case["mission"], case["objective"], case["sense"],
                            problem.options(constraints=False))
    # the design block's unknowns (variables of category "design": the sizing variables and the unknowns of
    # its closure) are frozen at the design's values: IPOPT cannot wander off the frozen design's own solution
    return solver, {k: (design[k], design[k]) for k in solver.nlp.in_category("design") if k in design.values}


def off_design_sigmas(problem: Problem, design: Solution, case: Mapping[str, Any], sol: Solution
                      ) -> dict[str, float]:
    """``NAME sigma`` [SI] of the recorded outputs of an off-design point ``sol`` of ``case``: the first-order
    standard deviation under the problem's ``uncertainty`` of what :func:`solve_off_design` answers (the design
    block's unknowns held at ``design``'s values, what the model computes from them and the parameters - the
    takeoff mass through the structural fraction, the drag, the cells' energy - moving, the flight
    re-optimised), from the exact sensitivities of the point's optimum; NaN where it has no answer. The
    objective's is ``objective sigma``."""
    u = problem.uncertainty
    solver, frozen = _off_design_solver(problem, design, case)
    sig = parametric.output_sigmas(solver, sol, list(u.names), u.covariance, frozen) if sol.success else {}
    out = {f"{k} sigma": sig.get(k, math.nan) for k in OFF_DESIGN_OUTPUTS if k in sol.values}
    out["objective sigma"] = sig.get(case["objective"], math.nan)
    return out


def hover_ceiling(problem: Problem, design: Solution, *, top: float = 11000.0, tolerance: float = 1.0
                  ) -> dict[str, Any]:
    """The highest ISA altitude [m] (at the problem's temperature offset) at which the frozen ``design`` still
    hovers at its gross mass (design payload, full tank): bisection on the feasibility of a 1 s hover flown
    off-design (:func:`solve_off_design`), to ``tolerance`` [m]. Returns ``altitude`` [m] (None where it cannot
    hover even at the design altitude, ``top`` where it still hovers there) and ``limits``: the violated
    constraints just above the ceiling (what ends the hover: the engine's throttle limit, a motor's torque cap).
    """
    from hybridopt.missions.mission import Mission, Segment

    case = {"mission": Mission((Segment("hover", 1.0),)), "objective": "fuel_used", "sense": "min",
            "payload": problem.payload, "fuel_fraction": 1.0}

    def at(h: float, x0: Solution | None) -> Solution:
        # a point of the search starts from the last hovering one, a primal-dual start at most a few km lower:
        # where it fails, the walk from the design's condition (up to 26 more solves) is not tried, as it
        # never rescued one (the comparison and campaign missions of issue 29: the same ceilings)
        return solve_off_design(problem, design, {**case, "conditions": {
            "altitude": h, "temperature_offset": problem.params.temperature_offset}}, x0=x0, walk=x0 is None)

    from hybridopt.output.answers import phrases

    def ends(sol: Solution) -> dict[str, Any]:  # what ends the hover: group last-names, and in words
        words = phrases([n for n, _ in sol.violated], sol, system=getattr(problem, "units", "us"), count=3)
        return {"limits": sorted({n.split(".")[-1] for n, _ in sol.violated}),
                "limit_words": [w.replace(" in the hover (mission segment 1)", "") for w in words]}

    lo_h = problem.params.altitude
    lo = at(lo_h, None)
    if not lo.success:
        return {"altitude": None, **ends(lo), "limits": [n for n, _ in lo.violated[:3]],
                "temperature_offset": problem.params.temperature_offset}
    # a design sized by its hover (a minimum-mass design mostly is) hovers no higher than its own altitude: the
    # bisection's first failure at that end, solved first, is its answer where it fails (every mid above then
    # fails, the search's premise), one solve instead of ~14 failed ones with their fallback walks
    edge = top
    while edge - lo_h > tolerance:
        edge = 0.5 * (lo_h + edge)
    if edge < top:
        first = at(edge, lo)
        if not first.success:
            return {"altitude": lo_h, **ends(first), "temperature_offset": problem.params.temperature_offset}
    hi_h, hi = top, at(top, lo)
    if hi.success:  # the search's cap, not a ceiling: a bound ("at least"), said so
        return {"altitude": top, "at_least": True, "limits": [], "limit_words": [],
                "temperature_offset": problem.params.temperature_offset}
    while hi_h - lo_h > tolerance:
        mid = 0.5 * (lo_h + hi_h)
        s = at(mid, lo)
        if s.success:
            lo_h, lo = mid, s
        else:
            hi_h, hi = mid, s
    return {"altitude": lo_h, **ends(hi), "temperature_offset": problem.params.temperature_offset}


def _design_walk(solver: Solver, pv: Mapping[str, float], frozen: Mapping[str, tuple[float, float]],
                 start: Mapping[str, float], design_payload: float,
                 design_condition: Mapping[str, float] | None = None) -> Any:
    """A fallback for an off-design solve: continuation in payload, fuel fraction and flight condition from the
    design's (design payload, full tank, the design condition: the design's own solution is a good start there)
    to the case's. A start far from the design (an empty vehicle, a part-filled tank, 2000 m higher) can lead
    IPOPT astray where the path does not (the series hybrid's mission NLP)."""
    cond = {k: v for k, v in (design_condition or {}).items() if k in pv}  # none given: the condition is not walked
    keys = ("mission.payload", "mission.fuel_fraction", *cond)
    origin = {"mission.payload": design_payload, "mission.fuel_fraction": 1.0, **cond}
    target = {k: pv[k] for k in keys}

    def at(s: float) -> dict[str, float]:
        return {**pv, **{k: origin[k] + s * (target[k] - origin[k]) for k in keys}}

    def run() -> Solution | None:
        if target == origin:
            return None
        sol = solving.continuation(solver, at, frozen, start, min_step=1.0 / 32)
        if sol is not None:
            n = sol.extra["solves"]
            sol.extra["start"] = f"continuation in payload, fuel fraction and condition from the design's ({n} solves)"
        return sol

    return run


def performance_vs_speed(problem: Problem, sol: Solution, speeds: Sequence[float] | None = None
                         ) -> dict[str, list[Any]]:
    """Range and power chain of the solved design (battery, ratio frozen) over cruise speed, warm-started
    (primal-dual) from the optimum outwards to the first infeasible speed each way (``feasible``: solved and
    feasible; ``solved`` False: past the feasibility edge, not solved)."""
    branch = branch_of(problem, sol)
    if "range" not in problem.arch.OBJECTIVES:
        return {}
    solver = problem_solver(problem, branch, problem.options("range", "max", constraints=False))
    if "cruise_speed" not in solver.nlp.variables:
        return {}
    pv = parameter_values(problem.params, problem.payload)
    v_opt = sol.values.get("cruise_speed", 30.0)
    speeds = list(speeds) if speeds is not None else sorted(set(np.linspace(2.0, 1.8 * v_opt, 30).tolist()))
    # freeze the design (every design variable but the speed) at the solution
    fixed = {k: (sol[k], sol[k]) for k in problem.arch.DESIGN_VARIABLES
             if k != "cruise_speed" and k in solver.nlp.variables and k in sol.values}
    keys = list(problem.arch.SPEED_SWEEP_KEYS)
    out: dict[str, list[Any]] = {"speed": [], **{k: [] for k in keys}, "feasible": [], "solved": []}
    # start at the optimum and walk outwards both ways, each point warm-started (primal-dual) from its
    # neighbour; a walk stops at its first infeasible speed (the feasibility edge): the speeds past it are
    # marked infeasible and not solved (``solved`` False), which is where most of the sweep's iterations went
    results: dict[float, Solution | None] = {}
    # the optimum itself is a primal-dual start where it was solved on this very solver (no extra constraints)
    same = solver is problem_solver(problem, branch) and sol.lam_g.size == solver._lbg.size
    start = sol if same else {k: sol.values[k] for k in solver.nlp.variables if k in sol.values}
    for direction in (1, -1):
        prev: Solution | None = None
        edge = False
        for v in sorted((s for s in speeds if (s >= v_opt) == (direction == 1)), key=lambda s: abs(s - v_opt)):
            if edge:
                results[v] = None
                continue
            # the edge's verdict is all the sweep keeps: no numeric diagnosis of why (30 ms for the hybrid)
            s = solving.attempt(solver, pv, {**fixed, "cruise_speed": (v, v)}, prev if prev else start,
                                diagnose=False)
            results[v] = s
            if s.success:
                prev = s
            else:
                edge = True
    for v in sorted(results):
        s = results[v]
        ok = s is not None and s.success
        out["speed"].append(v)
        out["feasible"].append(ok)
        out["solved"].append(s is not None)
        for k in keys:
            out[k].append(s.values.get(k, math.nan) if ok else math.nan)
    return out
