"""The default strategy of a branch solve: starts, families of local optima, random redraws last; monotone in
the number of starts.

A branch is solved (:func:`solve_families`) in this order, every step computed from the problem itself (never
from what the process solved before):

1. the default starts (the problem's own start and, only where it fails, the first redrawn one,
   :func:`hybridopt.solvers.orchestrator._starts`, :func:`redraws`), then the *family starts* of the problem
   (:func:`families`: starts that fix no bounds, e.g. the series hybrid's generator speed from below and from
   above) and the starts that depend on the best optimum so far (the series hybrid's fast-engine start where
   it hovers in the slow family, :func:`hybridopt.solvers.family_starts.hovers_slow`): :func:`first_steps`;
2. except where the series hybrid's battery splits the problem's bounds into two families
   (:func:`battery_problems`), discrete choices like the report's branches: "battery assist" (the share in
   [:data:`GAMMA_MIN`, max], from a start inside it) and "no battery" (``battery_power_fraction`` = 0: no
   battery share, no battery mass). Each is then a problem of its own, solved by its own step 1, every start
   computed from it (:func:`family_steps`), so the default is at least as good as each family forced;
3. only where nothing above succeeded: the fallbacks (random redraws, a walk up in payload) until one does;
4. ``multistart`` above the default: its redrawn starts (the default's one, where step 1 did not solve it,
   and the further ones). Steps 1-3 are those of the default, so a larger multistart keeps the default's best
   success and can only improve on it (issue 27).

The best success is returned (the most informative failure where none succeeds) with ``extra``: ``starts``
(starts and candidates tried), ``solves`` (IPOPT runs, fallbacks included), ``wall_time_s`` (the branch's
whole wall time) and ``families`` (each family's status and objective: the one reported and the others).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from hybridopt.optimizer.nlp import Solution, Solver, best_of
from hybridopt.optimizer.solution import better
from hybridopt.solvers import robust as solving
from hybridopt.util import activity

#: the starts of the default strategy (problem files' default ``multistart``)
DEFAULT_STARTS = 2
#: a follow-up start's optimum replaces the best so far only where better by more than this (relative): one
#: that re-solves the same optimum (campaign problem 15: 2e-16 better) leaves the answer as it was
FOLLOWUP_GAIN = 1e-9
#: the series hybrid's battery families (:func:`families`)
NO_BATTERY, BATTERY_ASSIST = "no battery", "battery assist"
#: the least battery share gamma_bpf of the "battery assist" family [-] (issue 29): at gamma -> 0 the battery
#: mass tends to 0 with its cell-current and charge rows still posed (the per-cell power, and so the charge
#: used per cell, tends to a finite value: cells sized by gamma P t_b, drawn at gamma P_k), so the family's
#: feasibility near 0 is the mission's, and a start at the boundary cost 500-iteration failures (issue 29's
#: two-leg mission). 0.05 is the campaign's forced family (:func:`hybridopt.trades.campaign_hybrid.alternatives`);
#: on the issue's one-leg mission 0.02, 0.05 and 0.1 gave every branch the same optimum
GAMMA_MIN = 0.05
#: the battery-assist family's start share where the problem's own initial share lies outside the family (the
#: default initial 0), started through the numeric twin at that share (the lead's measurement on the issue's
#: one-leg mission: from 0.3 most branches reached the default's optimum in one solve)
ASSIST_START = 0.3
#: IPOPT's status where it detected a local infeasibility (a verdict, unlike its iteration limit)
LOCALLY_INFEASIBLE = "Infeasible_Problem_Detected"
#: a start that depends on the best optimum so far (:func:`first_steps`): its named starts, none where it adds none
Followup = Callable[[Solution], Sequence[tuple[str, Mapping[str, float]]]]


def families(problem: Any, solver: Solver, branch: Any
             ) -> list[tuple[str, dict[str, tuple[float, float]], list[dict[str, float]]]]:
    """The deterministic family starts of a branch of ``problem``
    (:func:`hybridopt.solvers.family_starts.family_starts`: the series hybrid's generator speed from below and
    from above): (name, no bounds of its own, the design values of its one start over the problem's initial
    values). The battery families, which fix bounds, are
    :func:`battery_problems`: each is solved as a problem of its own, with these starts of its own."""
    from hybridopt.solvers.family_starts import family_starts

    return [(name, {}, [design]) for name, design in family_starts(problem, branch, solver.nlp.variables)]


def battery_problems(problem: Any, solver: Solver) -> list[tuple[str, dict[str, tuple[float, float]], Any,
                                                                 list[dict[str, float]]]]:
    """The series hybrid's battery families of ``problem`` (:func:`battery_families`) as problems of their own:
    (name, the bounds it fixes, the problem with that family's battery share, the design values of its
    further starts before its redrawn one). "battery assist" is the problem with the share in
    [:data:`GAMMA_MIN`, max] from its family start share, "no battery" the problem with the share fixed at 0
    (its further starts: the fuel twice and four times the problem's). Each is solved by the first steps of a
    problem of its own (:func:`family_steps`: its start, its generator-speed family starts and fast-engine
    start, each computed from that problem, and battery assist's redrawn start where its own fail beside a
    no-battery success; no battery's fuel starts in place of its redraw), so on a branch where a family
    succeeds the default answer is by construction at least as good as battery assist forced in the problem
    file (campaign problems 1394, 2106 and 1730 of ``results/reliability_hybrid.jsonl`` at 016c5fc: battery
    assist's one start failed or was beaten where the forced family's redrawn or fast-engine start, computed at
    the family's share, found a better optimum).
    None where the problem's share is fixed, has no range holding both 0 and values above GAMMA_MIN, or the
    solver has no share unknown: the problem's own bounds are one NLP, as the problem states it."""
    spec = problem.design.get("battery_power_fraction")
    if spec is None or "fixed" in spec or "battery_power_fraction" not in solver.nlp.variables:
        return []
    out = []
    for name, fixed, designs in battery_families(spec, problem.design.get("fuel_mass", {})):
        lo, hi = fixed["battery_power_fraction"]
        share = {"fixed": 0.0} if hi == 0.0 else {"min": lo, "max": hi,
                                                   "initial": designs[0]["battery_power_fraction"]}
        sub = dataclasses.replace(problem, design={**problem.design, "battery_power_fraction": share})
        out.append((name, fixed, sub, [{k: v for k, v in d.items() if k != "battery_power_fraction"}
                                       for d in designs[1:]]))
    return out


def battery_families(spec: Mapping[str, float], fuel: Mapping[str, float]
                     ) -> list[tuple[str, dict[str, tuple[float, float]], list[dict[str, float]]]]:
    """The series hybrid's battery families of a free share ``spec`` (its ``min``, ``max``, ``initial``) and the
    fuel's design spec ``fuel``, where the share's range holds 0 and values above :data:`GAMMA_MIN` (else
    none: the problem's own bounds are one NLP):

    - "battery assist": the share in [GAMMA_MIN, max], from the problem's initial share where it lies inside,
      else from :data:`ASSIST_START` (the middle of the range where that is outside it);
    - "no battery": the share fixed at 0 (no battery mass; the rows that then depend on fixed unknowns only are
      dropped by the IPOPT instance), from the problem's fuel and, where the fuel is free, twice and four
      times it (the fuel the battery's share carried must come from the tank: from the problem's fuel alone
      IPOPT can end locally infeasible, the issue's 60 km leg)."""
    lo, hi = spec.get("min", 0.0), spec.get("max", 1.0)
    if not lo <= 0.0 < GAMMA_MIN < hi:
        return []
    g0 = spec.get("initial")
    if g0 is None or not GAMMA_MIN <= g0 <= hi:
        g0 = ASSIST_START if ASSIST_START < hi else 0.5 * (GAMMA_MIN + hi)
    f0 = fuel.get("initial")
    more = [{"fuel_mass": k * f0} for k in (2.0, 4.0)
            if "fixed" not in fuel and f0 is not None and k * f0 <= fuel.get("max", float("inf"))]
    return [(BATTERY_ASSIST, {"battery_power_fraction": (GAMMA_MIN, hi)}, [{"battery_power_fraction": g0}]),
            (NO_BATTERY, {"battery_power_fraction": (0.0, 0.0)},
             [{"battery_power_fraction": 0.0}, *[{"battery_power_fraction": 0.0, **m} for m in more]])]


def _family(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
            name: str, starts: Sequence[Callable[[], Mapping[str, float]]]) -> list[Solution]:
    """A family start's optimum within ``bounds`` from its first start that succeeds (each start one IPOPT
    solve: a failure is not resumed nor redrawn, the other starts and the fallbacks cover it), named ``name``."""
    out = []
    for make in starts:
        sol = solving.attempt(solver, params, bounds, make(), diagnose=False)
        sol.extra["start"] = name
        out.append(sol)
        if sol.success:
            break
    return out


@dataclasses.dataclass(frozen=True)
class Steps:
    """The first steps (:func:`first_steps`) of one problem's solve on a branch: its ``starts``, the ``deferred``
    ones (each solved only where those before it failed), its family starts ``fams`` (name, no bounds, starts)
    and ``followups``, all computed from that problem; ``redrawn``: its default redrawn starts (a battery
    family's, :func:`family_steps`: solved after the other family's steps)."""

    starts: Sequence[Mapping[str, float]]
    fams: Sequence[tuple[str, dict[str, Any], Sequence[Callable[[], Mapping[str, float]]]]] = ()
    deferred: Sequence[Callable[[], Mapping[str, float]]] = ()
    followups: Sequence[Followup] = ()
    redrawn: Sequence[Callable[[], Mapping[str, float]]] = ()


def first_steps(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
                starts: Sequence[Mapping[str, float]],
                fams: Sequence[tuple[str, dict[str, Any], Sequence[Callable[[], Mapping[str, float]]]]],
                deferred: Sequence[Callable[[], Mapping[str, float]]] = (), *, diagnose: bool = True,
                followups: Sequence[Followup] = ()) -> list[Solution]:
    """Steps 1 and 2 of the module docstring for one NLP (``bounds``), the candidates every solve of it has (a
    single solve's, :func:`solve_families`, once per battery family there, and a study point's,
    :func:`hybridopt.trades.studies._first_start_solve`): the default ``starts`` (``deferred`` ones only where
    they fail) as one candidate, first, then each family start of ``fams`` (:func:`_family`), then the named
    starts each of ``followups`` gives for the best success so far (none where nothing succeeded: the series
    hybrid's fast-engine start where that optimum hovers in the slow family,
    :func:`hybridopt.solvers.family_starts.hovers_slow`). ``diagnose`` False: the starts' failures as IPOPT
    left them (:func:`hybridopt.solvers.robust.solve_robust`), for a caller with a path of its own after them."""
    cands = [solving.solve_robust(solver, params, bounds, starts, deferred=deferred, diagnose=diagnose)]
    for name, _, fstarts in fams:
        activity.note(f"{solver.nlp.name}: start '{name}'")
        cands += _family(solver, params, bounds, name, fstarts)
    best = best_of(cands)
    for follow in followups if best is not None else ():
        for name, start in follow(best):
            activity.note(f"{solver.nlp.name}: start '{name}'")
            sol = solving.attempt(solver, params, bounds, start, diagnose=False)
            if better(sol, best, FOLLOWUP_GAIN):
                sol.extra["start"] = name
                cands.append(sol)
                best = sol
            else:  # the same optimum or a poorer one: the answer stays bit for bit, its solves counted in it
                for k in ("starts", "solves"):
                    best.extra[k] = best.extra.get(k, 1) + sol.extra.get(k, 1)
    return cands


def family_steps(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
                 parts: Sequence[tuple[str, Mapping[str, tuple[float, float]], Steps]]) -> list[Solution]:
    """The first steps of a branch split into battery families (:func:`battery_problems`): each part (name, the
    bounds it fixes, its problem's :class:`Steps`) solved by :func:`first_steps` within its bounds, every
    candidate marked ``extra["family"]``; then battery assist from the no-battery optimum where its own
    steps gave no verdict (:func:`_assist_from_no_battery`)."""
    cands: list[Solution] = []
    for name, fixed, steps in parts:
        activity.note(f"{solver.nlp.name}: family '{name}'")
        sols = first_steps(solver, params, {**bounds, **fixed}, steps.starts, steps.fams, steps.deferred,
                           diagnose=False, followups=steps.followups)
        for sol in sols:
            sol.extra["family"] = name
        cands += sols
    # a family whose own starts all failed beside a family that succeeded: its redrawn start (the one the
    # problem with that family forced solves next) and its follow-ups from what that finds. Where no family
    # succeeded the branch has no optimum of its first steps, and the redraws are its fallbacks' (run where no
    # branch of the problem is feasible): on issue 29's two-leg mission its two infeasible branches' family
    # redraws cost 1.4 s and found nothing
    if best_of(cands) is not None:
        for name, fixed, steps in parts:
            if steps.redrawn and not any(c.success for c in cands if c.extra["family"] == name):
                sols = first_steps(solver, params, {**bounds, **fixed}, [], (), steps.redrawn, diagnose=False,
                                   followups=steps.followups)
                for sol in sols:
                    sol.extra["family"] = name
                cands += sols
    assist = {name: fixed for name, fixed, _ in parts}
    if BATTERY_ASSIST in assist and NO_BATTERY in assist:
        cands += _assist_from_no_battery(solver, params, bounds, assist[BATTERY_ASSIST], cands)
    return cands


def _assist_from_no_battery(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
                            assist: Mapping[str, tuple[float, float]], cands: Sequence[Solution]) -> list[Solution]:
    """Where battery assist's own steps (its start and, beside a no-battery success, its redrawn start) gave no
    verdict (IPOPT stopped at its iteration limit, or failed otherwise than by detecting a local infeasibility)
    and no battery succeeded: battery assist (its bounds ``assist`` on ``bounds``) re-solved from the
    no-battery optimum (primal start, its share 0 clipped to GAMMA_MIN), one more candidate of battery assist;
    else nothing. On campaign problem 28 (rng [29, 28], stage I and II geared, minimum fuel) battery assist from
    0.3 stops at the 500-iteration limit, and from the no-battery optimum it reaches 1.24287 kg of fuel at
    share 0.9 in 72 iterations (no battery: 2.33455 kg; its redrawn start, solved first, reaches the same in
    294). Where IPOPT detected battery assist infeasible (issue 29's two-leg mission: the charge row), the
    re-solve is not run: of the 110 series-hybrid campaign problems of the campaign log of 9605a5a one had that
    verdict beside a no-battery optimum, and the re-solve, run outside the answer, failed too
    (``benchmarks/battery_split.py``); after no verdict it succeeded 12 times."""
    tried = [c for c in cands if c.extra.get("family") == BATTERY_ASSIST]
    if any(c.success for c in tried) or all(c.extra.get("ipopt_status") == LOCALLY_INFEASIBLE for c in tried):
        return []
    none = best_of([c for c in cands if c.extra.get("family") == NO_BATTERY])
    if none is None:
        return []
    start = f"from the {NO_BATTERY} optimum"
    activity.note(f"{solver.nlp.name}: family '{BATTERY_ASSIST}' {start}")
    sol = solving.attempt(solver, params, {**bounds, **assist}, none, dual=False, diagnose=False)
    sol.extra["family"], sol.extra["start"] = BATTERY_ASSIST, start
    return [sol]


def solve_families(solver: Solver, params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]],
                   starts: Sequence[Mapping[str, float]], extra_starts: Sequence[Mapping[str, float]],
                   fallbacks: Sequence[solving.Fallback],
                   fams: Sequence[tuple[str, dict[str, Any], Sequence[Callable[[], Mapping[str, float]]]]],
                   deferred: Sequence[Callable[[], Mapping[str, float]]] = (), more: bool = False,
                   followups: Sequence[Followup] = (), run_fallbacks: bool = True,
                   parts: Sequence[tuple[str, Mapping[str, tuple[float, float]], Steps]] = ()) -> Solution:
    """The branch solve of the module docstring: ``starts`` (the default's), ``deferred`` (the default's further
    starts, each solved only where those before it failed), the family starts ``fams`` and ``followups``
    (:func:`first_steps`), or, where the branch splits into battery families, ``parts`` instead (each family's
    bounds and its own problem's steps, :func:`family_steps`); ``fallbacks`` only where nothing succeeded, then
    (``more``: a larger multistart, whose starts the deferred ones are) the deferred starts not solved yet and
    ``extra_starts``, within the problem's own bounds. Steps before the last are the default's whatever the
    multistart, so a larger one only adds candidates (issue 27).
    ``run_fallbacks`` False: step 3 left to the caller (:func:`hybridopt.solvers.orchestrator.solve` runs it
    only where no branch of the problem is feasible, :func:`with_fallbacks`); a failure then says so in
    ``extra["fallbacks"]`` ("pending")."""
    t0, n0 = time.perf_counter(), solver.solves_made()
    made: list[Callable[[], Mapping[str, float]]] = []

    def tracked(f: Callable[[], Mapping[str, float]]) -> Callable[[], Mapping[str, float]]:
        return lambda: made.append(f) or f()

    if parts:
        cands = family_steps(solver, params, bounds, parts)
    else:
        cands = first_steps(solver, params, bounds, starts, fams, [tracked(f) for f in deferred],
                            followups=followups)
    main = cands[0]
    pending = best_of(cands) is None and bool(fallbacks) and not run_fallbacks
    if best_of(cands) is None and fallbacks and run_fallbacks:
        activity.note(f"{solver.nlp.name}: no start succeeded, fallback starts")
        cands.append(solving.solve_robust(solver, params, bounds, [], fallbacks))
    rest = [f() for f in deferred if f not in made] if more else []
    cands += [solving.attempt(solver, params, bounds, s, diagnose=False) for s in [*rest, *extra_starts]]
    for c in cands:  # every candidate not of a fixed family is one of the problem's own bounds
        c.extra.setdefault("family", BATTERY_ASSIST if parts else "")
    best = best_of(cands)
    out = best if best is not None else main
    out.extra["starts"] = sum(c.extra.get("starts", 1) for c in cands)
    out.extra["solves"] = solver.solves_made() - n0  # every IPOPT run, a failed payload walk's steps too
    out.extra["wall_time_s"] = time.perf_counter() - t0
    if parts:  # discrete choices (bounds of their own), not starts
        out.extra["families"] = _family_table(cands, best)
    if pending:
        out.extra["fallbacks"] = "pending"
    if not out.success:
        out.extra["reason"] = solving.reason(out)
    return out


def with_fallbacks(failed: Solution, fallbacks: Sequence[solving.Fallback], solver: Solver,
                   params: Mapping[str, float], bounds: Mapping[str, tuple[float, float]]) -> Solution:
    """Step 3 of a branch solve left to the caller (``run_fallbacks`` False; ``failed`` its answer, whose
    default steps all failed): ``fallbacks`` in order until one succeeds; the better of its success and
    ``failed``, else ``failed``, with the starts, IPOPT solves and wall time of both."""
    t0, n0 = time.perf_counter(), solver.solves_made()
    activity.note(f"{solver.nlp.name}: no start succeeded, fallback starts")
    fb = solving.solve_robust(solver, params, bounds, [], fallbacks)
    # ``failed``: no default step succeeded; a larger multistart's further starts may have (kept if better)
    out = best_of([failed, fb]) or failed
    out.extra["starts"] = failed.extra.get("starts", 1) + fb.extra.get("starts", 0)
    out.extra["solves"] = int(failed.extra.get("solves", 1) + solver.solves_made() - n0)
    out.extra["wall_time_s"] = failed.extra.get("wall_time_s", 0.0) + time.perf_counter() - t0
    # a fallback solves the problem's own bounds: the family those are, as in the first pass's candidates
    out.extra["family"] = failed.extra.get("family", "")
    if "families" in failed.extra:  # the first pass's table, the fallback's success its own family's row
        table = [dict(f) for f in failed.extra["families"]]
        if fb.success:
            for f in table:
                f["reported"] = f["family"] == out.extra["family"]
                if f["reported"]:
                    f["status"], f["objective"] = fb.status, fb.objective
                    f.pop("reason", None)  # the family's failure no longer: its row is the fallback's success
        out.extra["families"] = table
    out.extra["fallbacks"] = "run"
    return out


def _family_table(cands: Sequence[Solution], best: Solution | None) -> list[dict[str, Any]]:
    """Per family: its best candidate's status and objective, and whether it is the answer."""
    table: dict[str, Solution] = {}
    for c in cands:
        name = c.extra["family"]
        have = table.get(name)
        if have is None or best_of([have, c]) is c and c.success:
            table[name] = c
    return [{"family": n, "status": s.status, "objective": s.objective if s.success else None,
             "reported": s is best, **({} if s.success else {"reason": solving.reason(s)})}
            for n, s in table.items()]


def redraws(draw: Callable[[int], list[dict[str, float]]], multistart: int) -> tuple[list, list]:
    """(the default's redrawn starts, extra starts) of a ``multistart``: the first ``multistart - 1`` of one
    fixed sequence of redrawn starts (``draw(n)``: its first n), split at the default's. The default's are
    deferred (:func:`solve_families`: solved only where the problem's own start fails; on the Section 5
    hybrid the redrawn start cost 53 IPOPT iterations beside the first start's 8, at the same optimum)."""
    n = max(multistart - 1, 0)
    drawn = draw(n)
    k = min(n, DEFAULT_STARTS - 1)
    return drawn[:k], drawn[k:]
