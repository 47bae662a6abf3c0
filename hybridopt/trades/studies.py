"""Trade studies on built solvers: sweeps (1-D and full factorial), Pareto fronts by the epsilon-constraint
method with continuation, sensitivity tables; serial, over local processes, or on a Dask cluster.

Every study is a list of *points* (parameter values, fixed design values, epsilon bounds) solved per branch in
order on solvers built once per process. A point whose own problem has families (the series hybrid's free
battery share) is that problem (:func:`hybridopt.trades.study_points.point_problem`) solved by the default
strategy, so its answer is its single solve whatever the order, the serial/parallel split or the neighbours;
its neighbour's warm start is a second candidate, reported only where it is better. A point whose own problem
has no families starts from its single solve's first start (the same solve, so the same answer where it
succeeds), its neighbour's warm start again a second candidate; where that start fails, from the neighbour
and the study's starts. Points no problem states, and Monte Carlo samples (``single=False``), from their
neighbour's warm start.
"""

from __future__ import annotations

import contextlib
import functools
import math
import os
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, TextIO

from hybridopt.architectures.blocks.options import epsilon_parameter
from hybridopt.inputs.axes import SPECIFIC_ENERGY
from hybridopt.inputs.axes import apply as apply_specific_energy
from hybridopt.inputs.conditions import SWEEP_NAMES
from hybridopt.inputs.problem import Problem
from hybridopt.inputs.safety import with_controllability
from hybridopt.optimizer import parametric
from hybridopt.optimizer.nlp import Solution, best_of
from hybridopt.optimizer.solution import better
from hybridopt.output.answers import active_words
from hybridopt.solvers import robust as solving
from hybridopt.solvers import strategy
from hybridopt.solvers.infeasibility import reasons
from hybridopt.solvers.orchestrator import (
    _bounds,
    _families,
    _followups,
    _start,
    problem_parameters,
    problem_solver,
    problem_start,
    solve_branch,
)
from hybridopt.trades.study_points import point_problem
from hybridopt.util import grids, interrupts, termination

#: quantities recorded for every point of a study (those the architecture has)
OUTPUTS = ("gross_mass", "empty_mass", "battery_mass", "fuel_mass", "gear_ratio", "gear_ratio_I", "gear_ratio_II",
           "overall_ratio", "battery_power_fraction", "cruise_speed", "range", "hover_endurance", "rotor_diameter",
           "rotor_mass", "motor_mass", "gearbox_mass", "esc_mass", "structure_mass", "engine_mass",
           "generator_mass", "transmission_mass", "hover.battery_power", "hover.engine_power",
           "hover.motor_current", "hover.motor_voltage", "cruise.battery_power", "cruise.motor_current",
           "cruise.motor_voltage", "cruise.tip_speed", "cruise.engine_power", "cruise.fuel_flow",
           "cruise.collective", "cruise.throttle")
OK = ("optimal", "acceptable")


@dataclass
class StudyResult:
    """The rows of a study (one per branch and point; infeasible points kept as such)."""

    problem: Problem
    kind: str  # "sweep" | "pareto"
    names: list[str]  # the swept names (sweep) or [secondary objective] (pareto)
    rows: list[dict[str, Any]]
    interrupted: bool = False
    wall_time: float = 0.0
    meta: dict[str, Any] = field(default_factory=dict)

    def column(self, key: str, branch: str | None = None, **where: float) -> list[float]:
        """Values of ``key`` over the rows of one branch whose swept values equal ``where``."""
        return [r.get(key, math.nan) for r in self.rows if (branch is None or r["branch"] == branch)
                and all(math.isclose(r[k], v, rel_tol=1e-12, abs_tol=1e-12) for k, v in where.items())]

    @property
    def branches(self) -> list[str]:
        return list(dict.fromkeys(r["branch"] for r in self.rows))


SweepResult = StudyResult


class Progress:
    """Points done, rate and time left on one updating line - only when ``stream`` is a terminal."""

    def __init__(self, total: int, label: str = "points", stream: TextIO | None = None) -> None:
        self.total, self.label, self.done = total, label, 0
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = bool(getattr(self.stream, "isatty", lambda: False)())
        self.t0 = time.perf_counter()

    def update(self, n: int = 1) -> None:
        self.done += n
        if not self.enabled:
            return
        dt = time.perf_counter() - self.t0
        rate = self.done / dt if dt > 0 else 0.0
        left = (self.total - self.done) / rate if rate > 0 else math.nan
        self.stream.write(f"\r  {self.done}/{self.total} {self.label}, {rate:.1f}/s, {left:.0f} s left   ")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


# points ------------------------------------------------------------------------------------------------------
def _solve_points(problem: Problem, branch_index: int, points: Sequence[Mapping[str, float]],
                  options: Any = None, on_point: Callable[[], None] | None = None,
                  record: Sequence[str] = (), out: list[dict[str, Any]] | None = None,
                  stop: Callable[[], bool] | None = None, single: bool = True) -> list[dict[str, Any]]:
    """Solve one branch at each point in order: a point that is a problem of its own with families of fixed
    bounds (or a larger multistart) as that problem (its single solve, :func:`_point_solve`), one without from
    its single solve's first start and family starts (:func:`_first_start_solve`), each with the last
    success's warm start a second candidate; with ``single`` False or a point no problem states, from the last
    success (a continuation).

    Each row holds the point, status, objective and the values of :data:`OUTPUTS` and ``record``; rows are
    appended to ``out`` as they are solved, so an interruption keeps them. ``stop()`` True before a point ends
    the list there (a parallel study's parent asks its workers to stop).
    """
    keys = list(dict.fromkeys([*OUTPUTS, *problem.arch.SWEEP_OUTPUTS, problem.objective, *record]))
    branch = problem.branches()[branch_index]
    solver = problem_solver(problem, branch, options)
    base_bounds = _bounds(problem, branch, solver)
    start = {**problem_start(problem, branch, options),
             **problem.arch.start_point(branch, problem.initial(branch), problem.payload, problem.params,
                                        options or problem.options())}
    start = {k: v for k, v in start.items() if k in solver.nlp.variables}
    rows = out if out is not None else []
    prev: Solution | None = None
    for point in points:
        if stop is not None and stop():
            break
        params, bounds = _point_inputs(problem, solver, base_bounds, point)
        own = point_problem(problem, point, solver.nlp.parameters) if single else None
        near = functools.partial(_neighbour_solve, problem, branch, solver, params, bounds, start, prev, point, options)
        if own is None:
            sol = near()
        elif (strategy.battery_problems(own[0], solver)
              or own[0].multistart > strategy.DEFAULT_STARTS):
            sol = _point_solve(own, branch, solver, prev, options)
        else:
            sol = _first_start_solve(own, branch, solver, prev, options, near)
        if sol.success:
            prev = sol
        row = {**point, "branch": branch.name, "status": sol.status,
               "objective": sol.objective if sol.success else math.nan, "iterations": sol.iterations,
               "violated": reasons(sol, problem) if not sol.success else "",
               "active": "; ".join(active_words(sol, problem, problem.units, count=3)) if sol.success else ""}
        row.update({k: (sol.values[k] if sol.success else math.nan) for k in keys
                    if k in sol.values and k not in point})
        if problem.uncertainty is not None:  # each output's first-order sigma at this point, on the same solver
            on = problem_solver(own[0], branch, options) if own is not None else solver  # the point's own
            row.update(_sigma_columns(problem, on, sol, bounds, [k for k in keys if k in row]))
        rows.append(row)
        if on_point is not None:
            on_point()
    return rows


def _point_inputs(problem: Problem, solver: Any, base_bounds: Mapping[str, tuple[float, float]],
                  point: Mapping[str, float]) -> tuple[dict[str, float], dict[str, tuple[float, float]]]:
    """The NLP parameter values and design bounds (SI) of a study point: its payload, design condition,
    parameters and fixed design values."""
    params = problem_parameters(problem, point.get("payload", problem.payload))
    if problem.mission is not None and problem.mission_payload is None and "payload" in point:
        params["mission.payload"] = point["payload"]  # the design mission carries the design payload
    bounds = dict(base_bounds)
    for k, v in point.items():
        if k == "payload":
            continue
        if k in SWEEP_NAMES:  # the design condition, and with it the design mission's flight condition
            params[SWEEP_NAMES[k]] = v
            if f"mission.{SWEEP_NAMES[k]}" in solver.nlp.parameters:
                params[f"mission.{SWEEP_NAMES[k]}"] = v
        elif k == SPECIFIC_ENERGY:  # the equivalent cell's capacity (hybridopt.inputs.axes)
            apply_specific_energy(params, v, problem.params)
        elif k in solver.nlp.parameters:
            params[k] = v
        elif k in solver.nlp.variables:
            bounds[k] = (v, v)
    return params, bounds


#: a neighbour's warm start replaces the point's single solve only where it is better by more than this
#: (relative): at the same optimum the row is the single solve itself, whatever the order
NEIGHBOUR_GAIN = 1e-9


def _point_solve(own: tuple[Problem, dict[str, float]], branch: Any, solver: Any, prev: Solution | None,
                 options: Any) -> Solution:
    """A point that is a problem of its own (``own``: :func:`point_problem`): its single solve (the default
    strategy, :func:`hybridopt.solvers.orchestrator.solve_branch`) and, where the last success is a different
    start on the same solver, one warm solve from it; the neighbour's answer only where it is better by more than
    :data:`NEIGHBOUR_GAIN` (``extra["start"]`` says so)."""
    single, held = own
    sol = solve_branch(single, branch, options=options, parameters=held)
    # a point with its own solver (a condition that poses the rotor limits) has no warm start of the study's
    if prev is None or problem_solver(single, branch, options) is not solver:
        return sol
    params = {**problem_parameters(single), **held}
    near = solving.attempt(solver, params, _bounds(single, branch, solver), prev, diagnose=False)
    if not better(near, sol, NEIGHBOUR_GAIN):
        return sol
    near.extra["start"] = "from the neighbouring study point (better than the single solve)"
    near.branch, near.branch_value = branch.name, branch
    return with_controllability(single, branch, near)


def _first_start_solve(own: tuple[Problem, dict[str, float]], branch: Any, solver: Any, prev: Solution | None,
                       options: Any, near: Callable[[], Solution]) -> Solution:
    """A point that is a problem of its own without families of fixed bounds: the first steps of its single
    solve (:func:`hybridopt.solvers.strategy.first_steps` of the point's problem, the function
    :func:`hybridopt.solvers.orchestrator.solve_branch` calls: its first start and its family starts, their
    best the same) and, where the last success is a different start, one warm solve from it, reported only where
    better by more than :data:`NEIGHBOUR_GAIN`. Where none of them succeeds, the neighbour's path ``near()``
    (the last success, then the study's and the point's own starts), as before: the single solve's deferred
    redrawn start, fallback redraws and payload walk are not solved (at the 30 infeasible points of Figs 66-69
    under the closest reading they made that study 1.8x slower)."""
    single, held = own
    if problem_solver(single, branch, options) is not solver:  # a point with its own solver: its single solve
        return solve_branch(single, branch, options=options, parameters=held)
    params, bounds = {**problem_parameters(single), **held}, _bounds(single, branch, solver)
    first = best_of(strategy.first_steps(solver, params, bounds, [_start(single, branch, single.initial(branch))],
                                         _families(single, branch, solver), diagnose=False,
                                         followups=_followups(single, branch, solver)))
    if first is None:
        return near()
    first.branch, first.branch_value = branch.name, branch
    first = with_controllability(single, branch, first)
    if prev is None:
        return first
    warm = solving.attempt(solver, params, bounds, prev, diagnose=False)
    if not better(warm, first, NEIGHBOUR_GAIN):
        return first
    warm.extra["start"] = "from the neighbouring study point (better than the single solve's first start)"
    warm.branch, warm.branch_value = branch.name, branch
    return with_controllability(single, branch, warm)


def _neighbour_solve(problem: Problem, branch: Any, solver: Any, params: Mapping[str, float],
                     bounds: Mapping[str, tuple[float, float]], start: Mapping[str, float], prev: Solution | None,
                     point: Mapping[str, float], options: Any) -> Solution:
    """A point on the study's solver (``params``, ``bounds``: :func:`_point_inputs`): from the last success
    (primal-dual, then primal only), then the study's and the point's own starts."""
    # a bad warm start must not hide a feasible point, so the problem's own start follows where the
    # neighbour's fails
    own = _own_start(problem, branch, solver, point, params, bounds, options)
    return solving.solve_robust(solver, params, bounds, [prev if prev is not None else start],
                                [start, own] if prev is not None else [own])


def _sigma_columns(problem: Problem, solver: Any, sol: Solution, bounds: Mapping[str, tuple[float, float]],
                   keys: Sequence[str]) -> dict[str, float]:
    """``NAME sigma`` [SI] of the recorded outputs ``keys`` of a study point: the first-order standard deviation
    from the exact sensitivities of the point's optimum (:func:`hybridopt.optimizer.parametric.output_sigmas`,
    the swept design values held), NaN where the point has no design."""
    u = problem.uncertainty
    sig = parametric.output_sigmas(solver, sol, list(u.names), u.covariance, bounds) if sol.success else {}
    return {f"{k} sigma": sig.get(k, math.nan) for k in keys if k in solver._out_index}


def _own_start(problem: Problem, branch: Any, solver: Any, point: Mapping[str, float], params: Mapping[str, float],
               bounds: Mapping[str, tuple[float, float]], options: Any) -> Callable[[], Solution]:
    """The last fallback of a sweep point: a solve from the start built at the point's own design values.

    The study's start is built at the problem's design values; far from them (a swept cruise speed or stage
    ratio) it can fail at every point of a branch while the start built for the point solves (the series
    hybrid with stage I direct under the closest reading, MODEL_NOTES V1+V5+V6+V7)."""
    def run() -> Solution:
        guess = {**problem.initial(branch), **{k: v for k, v in point.items()
                                               if k in problem.design or k in solver.nlp.variables}}
        s = problem.arch.start_point(branch, guess, point.get("payload", problem.payload), problem.params,
                                     options or problem.options())
        return solving.attempt(solver, params, bounds, {k: v for k, v in s.items() if k in solver.nlp.variables})
    return run


#: seconds the parent of a parallel study waits, after Ctrl-C, for the running chunks to hand back their rows
STOP_GRACE = 0.7
#: seconds between two looks of a Dask task at the study's stop event (each look asks the scheduler)
_DASK_STOP_POLL = 0.2
_STOP: Any = None  # the stop event of a local worker process (set by _init_worker)
_DONE: Any = None  # the points-solved counter shared by a local study's workers (the parent's progress line)


def _init_worker(stop: Any, done: Any, parent: int | None = None) -> None:
    """Initializer of local worker processes: ignore SIGINT (the parent stops the study), die with the parent
    ``parent`` whatever ends it (``kill -9`` included), keep the study's stop event and points counter."""
    global _STOP, _DONE
    if parent is not None:
        termination.die_with_parent(parent)
    interrupts.ignore_in_worker()
    _STOP, _DONE = stop, done


def _count_point() -> None:
    with _DONE.get_lock():
        _DONE.value += 1


def _stop_check(event_name: str | None) -> Callable[[], bool] | None:
    """The stop check of a chunk: the local worker's event, or the Dask study's named event (polled)."""
    if event_name is None:
        ev = _STOP
        return None if ev is None else ev.is_set
    from distributed import Event

    ev, seen = Event(event_name), {"at": -math.inf, "set": False}

    def check() -> bool:
        now = time.monotonic()
        if not seen["set"] and now - seen["at"] >= _DASK_STOP_POLL:
            seen["at"], seen["set"] = now, ev.is_set()
        return seen["set"]

    return check


def _chunk_task(args: tuple[Problem, int, list[dict[str, float]], Any, tuple[str, ...], bool, str | None]
                ) -> list[dict[str, Any]]:
    problem, bi, points, options, record, single, event_name = args
    stop = _stop_check(event_name)
    if stop is not None and stop():  # queued after Ctrl-C: do not even build the solver
        return []
    on_point = _count_point if event_name is None and _DONE is not None else None
    return _solve_points(problem, bi, points, options, on_point, record=record, stop=stop, single=single)


def _chunks(points: list[dict[str, float]], n: int) -> list[list[dict[str, float]]]:
    n = max(1, min(n, len(points)))
    size = math.ceil(len(points) / n)
    return [points[i:i + size] for i in range(0, len(points), size)]


#: study size from which local processes are used by default: below it the processes' start-up and the rows'
#: transfer cost more than the second core gains. Measured on the quiet 2-core machine (benchmarks/run.py,
#: results/benchmarks.md): serial / 2 processes 0.54 / 0.30 s at 100 points, 1.64 / 0.87 s at 400; on a machine
#: whose cores are busy with other work the processes gain nothing (5 % slower at 100 points, level at 1600)
PARALLEL_FROM = 100


def default_workers(n_points: int) -> int:
    """Local processes for a study: all cores from :data:`PARALLEL_FROM` points, 1 (serial) below."""
    cores = os.cpu_count() or 1
    return 1 if n_points < PARALLEL_FROM else cores


def run_points(problem: Problem, tasks: list[tuple[int, list[dict[str, float]]]], *, options: Any = None,
               workers: int | None = None, scheduler: str | None = None, progress: Progress | None = None,
               record: Sequence[str] = (), single: bool = True) -> tuple[list[dict[str, Any]], bool]:
    """Solve per-branch point lists; serial, local processes or a Dask cluster. Returns (rows, interrupted).
    ``single`` False: every point from its neighbour's warm start only (Monte Carlo samples).

    Ctrl-C stops cleanly: the rows solved so far are returned with ``interrupted`` True.
    """
    total = sum(len(p) for _, p in tasks)
    workers = default_workers(total) if workers is None else workers
    rows: list[dict[str, Any]] = []
    if scheduler is None and workers <= 1:
        try:
            for bi, points in tasks:
                _solve_points(problem, bi, points, options, progress.update if progress else None,
                              record=record, out=rows, single=single)
        except KeyboardInterrupt:
            return rows, True
        return rows, False
    chunks = [(bi, chunk) for bi, points in tasks
              for chunk in _chunks(points, workers if scheduler is None else max(workers, 2))]
    if scheduler is not None:
        return _run_dask(scheduler, [(problem, bi, c, options, tuple(record), single) for bi, c in chunks], progress)
    return _run_local(workers, [(problem, bi, c, options, tuple(record), single, None) for bi, c in chunks],
                      progress)


def _run_dask(scheduler: str, jobs: list[tuple[Any, ...]], progress: Progress | None
              ) -> tuple[list[dict[str, Any]], bool]:
    """Chunks on a Dask cluster; Ctrl-C sets a cluster-wide event the running tasks poll between points."""
    import uuid

    from distributed import Client, Event

    with Client(scheduler) as client:
        name = f"hybridopt-stop-{uuid.uuid4().hex}"
        event = Event(name, client=client)
        futures: list[Any] = []
        try:
            futures += client.map(_chunk_task, [(*j, name) for j in jobs], pure=False)
            return _collect(futures, progress, event.set, lambda: client.cancel(futures))
        except KeyboardInterrupt:  # before the collection started
            event.set()
            client.cancel(futures)
            return [], True
        finally:
            event.clear()  # deletes the event on the scheduler


def _run_local(workers: int, jobs: list[tuple[Any, ...]], progress: Progress | None
               ) -> tuple[list[dict[str, Any]], bool]:
    """Chunks on local processes that ignore SIGINT; Ctrl-C sets a shared event they check between points."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    # fork (Linux) starts workers in milliseconds and needs no import guard in user scripts
    ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
    stop, done = ctx.Event(), ctx.Value("l", 0)
    ex = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker,
                             initargs=(stop, done, os.getpid()))
    futures: list[Any] = []

    def abandon() -> None:  # chunks still running after the grace time: their workers are stuck in one solve
        for f in futures:
            f.cancel()
        if not all(f.done() for f in futures):
            for proc in list(getattr(ex, "_processes", {}).values()):
                proc.terminate()

    try:
        with interrupts.blocked():  # fork happens at the first submit: a Ctrl-C before a worker's initializer
            futures += [ex.submit(_chunk_task, j) for j in jobs]  # ran must not reach the worker
        return _collect(futures, progress, stop.set, abandon, lambda: done.value)
    except KeyboardInterrupt:  # before the collection started (a pending Ctrl-C delivered on unblocking)
        stop.set()
        abandon()
        return [], True
    finally:
        ex.shutdown(wait=True, cancel_futures=True)


def _result(future: Any, progress: Progress | None, points_done: Callable[[], int] | None) -> Any:
    """The future's result; while waiting, the progress line follows the workers' points counter."""
    if progress is None or points_done is None:
        return future.result()
    while True:
        try:
            return future.result(timeout=0.25)
        except TimeoutError:  # concurrent.futures.TimeoutError is the builtin since Python 3.11
            progress.update(points_done() - progress.done)


def _collect(futures: Sequence[Any], progress: Progress | None, stop: Callable[[], None],
             abandon: Callable[[], None], points_done: Callable[[], int] | None = None
             ) -> tuple[list[dict[str, Any]], bool]:
    """Rows of the chunks in order. On Ctrl-C: ``stop()`` asks the workers to end their chunks after the point
    they solve; their rows are collected for up to :data:`STOP_GRACE` s, then ``abandon()`` drops the rest.
    ``points_done()`` (points solved by all workers so far) moves the progress line between chunks."""
    import asyncio

    results: list[list[dict[str, Any]]] = []
    try:
        for f in futures:
            results.append(_result(f, progress, points_done))
            if progress:
                progress.update(points_done() - progress.done if points_done else len(results[-1]))
    except KeyboardInterrupt:
        stop()
        deadline = time.monotonic() + STOP_GRACE
        with contextlib.suppress(KeyboardInterrupt):  # a second Ctrl-C: stop waiting, keep what has come back
            for f in futures[len(results):]:
                try:
                    results.append(f.result(timeout=max(0.0, deadline - time.monotonic())))
                except (Exception, asyncio.CancelledError):  # timed out, cancelled or failed: rows lost
                    continue
        abandon()
        return [r for res in results for r in res], True
    return [r for res in results for r in res], False


# sweeps ------------------------------------------------------------------------------------------------------
def sweep_points(problem: Problem, branch: Any, sweep: Mapping[str, Sequence[float]] | None = None
                 ) -> list[dict[str, float]]:
    """The full-factorial points of a sweep, without names the branch lacks, in the order they are solved:
    each one step from the one before (:func:`hybridopt.util.grids.snake`; :func:`run_sweep` returns the rows with
    the last name fastest)."""
    sweep = sweep if sweep is not None else problem.sweep
    return grids.snake_points({n: sweep[n] for n in sweep if n not in branch.inactive})


def run_sweep(problem: Problem, sweep: Mapping[str, Sequence[float | str]] | None = None, *,
              workers: int | None = 1, scheduler: str | None = None, progress: bool | Progress = False
              ) -> StudyResult:
    """Solve the problem at every point of a sweep (the problem's own, or ``sweep``: name -> SI values or
    quantity strings such as ``"300 lb"``, checked like the problem file's), per branch."""
    sweep = _si_sweep(problem, sweep) if sweep is not None else dict(problem.sweep)
    if not sweep:
        raise ValueError("the problem has no sweep; give one (name -> values)")
    tasks = [(bi, sweep_points(problem, br, sweep)) for bi, br in enumerate(problem.branches())]
    prog = progress if isinstance(progress, Progress) else (
        Progress(sum(len(p) for _, p in tasks)) if progress else None)
    t0 = time.perf_counter()
    rows, interrupted = run_points(problem, tasks, workers=workers, scheduler=scheduler, progress=prog)
    if prog:
        prog.close()
    rows = grids.raster_sorted(rows, sweep, [br.name for br in problem.branches()])
    return StudyResult(problem, "sweep", list(sweep), rows, interrupted, time.perf_counter() - t0)


def _si_sweep(problem: Problem, sweep: Mapping[str, Sequence[float | str]]) -> dict[str, list[float]]:
    """A Python sweep in SI: floats as given, quantity strings read and checked as in a problem file."""
    from hybridopt.inputs.checks import Ctx
    from hybridopt.inputs.studies import sweep_reader

    ctx = Ctx("<sweep>")
    return {name: [sweep_reader(ctx, name, name, problem.params, problem.arch)(f"{name}[{i}]", v)
                   if isinstance(v, str) else v for i, v in enumerate(values)] for name, values in sweep.items()}


# Pareto fronts -----------------------------------------------------------------------------------------------
def _sense_of(problem: Problem, name: str) -> str:
    return problem.arch.OBJECTIVES.get(name, ("max",))[0]


def pareto(problem: Problem, versus: str | Sequence[str], *, sense: str | Sequence[str | None] | None = None,
           points: int = 50, workers: int | None = 1, scheduler: str | None = None,
           progress: bool | Progress = False, limits: tuple[float, float] | None = None) -> StudyResult:
    """Pareto front of the problem's objective against one or two more quantities (epsilon constraints).

    The anchors are the optimum of each objective alone; the front places ``points`` epsilon bounds between
    them (``limits`` overrides the range of a single ``versus``, SI) and solves the primary objective with
    ``versus >= eps`` (or ``<=`` when ``versus`` is minimised) on ONE built solver per branch, each point
    warm-started from its neighbour. With two quantities (a three-objective front) the epsilon bounds form a
    grid of about ``points`` pairs. ``versus: payload`` sweeps the design payload instead (payload is a
    problem input). Dominated and failed points are kept in the rows but flagged (``dominated``, ``status``).
    """
    names = [versus] if isinstance(versus, str) else list(versus)
    if not 1 <= len(names) <= 2 or ("payload" in names and len(names) > 1):
        raise ValueError("versus: one quantity (or 'payload'), or two quantities for a three-objective front")
    senses_in = list(sense) if isinstance(sense, list | tuple) else [sense] * len(names)
    senses = [s or ("max" if n == "payload" else _sense_of(problem, n)) for n, s in zip(names, senses_in,
                                                                                            strict=True)]
    tasks = []
    anchors: dict[str, list[tuple[float, float]]] = {}
    grid_of: dict[str, dict[str, list[float]]] = {}  # a front's epsilon grid, per branch
    per_axis = points if len(names) == 1 else max(2, round(math.sqrt(points)))
    if limits is not None and not (all(math.isfinite(v) for v in limits) and limits[0] < limits[1]):
        raise ValueError(f"pareto limits must be finite with the lower one first, got {limits}")
    if names == ["payload"]:
        # a design payload must be positive (a vehicle sized for nothing is not a design): the front starts at
        # 1/points of the payload
        lo, hi = limits or (problem.payload / points, problem.payload)
        if lo <= 0:
            raise ValueError(f"a payload front needs positive payloads, got limits {limits}")
        values = [lo + (hi - lo) * i / (points - 1) for i in range(points)]
        tasks = [(bi, [{"payload": v} for v in values]) for bi, _ in enumerate(problem.branches())]
        options = None
    else:
        options = replace(problem.options(), epsilon=tuple(
            (n, ">=" if s == "max" else "<=") for n, s in zip(names, senses, strict=True)))
        for bi, br in enumerate(problem.branches()):
            a = solve_branch(problem, br)
            ends = [solve_branch(replace(problem, objective=n, sense=s), br) for n, s in zip(names, senses,
                                                                                            strict=True)]
            if not (a.success and all(e.success for e in ends)):
                tasks.append((bi, []))
                continue
            ranges = [limits if limits and len(names) == 1 else (a.values[n], e.values[n])
                      for n, e in zip(names, ends, strict=True)]
            anchors[br.name] = ranges
            axes = {epsilon_parameter(n): [lo + (hi - lo) * i / (per_axis - 1) for i in range(per_axis)]
                    for n, (lo, hi) in zip(names, ranges, strict=True)}
            grid_of[br.name] = axes
            tasks.append((bi, grids.snake_points(axes)))  # each bound one step from the last solved
    prog = progress if isinstance(progress, Progress) else (
        Progress(sum(len(p) for _, p in tasks), "front points") if progress else None)
    t0 = time.perf_counter()
    rows, interrupted = run_points(problem, tasks, options=options, workers=workers, scheduler=scheduler,
                                   progress=prog, record=tuple(n for n in names if n != "payload"))
    if prog:
        prog.close()
    if grid_of:  # a grid solved in snake order, returned in its raster order (one bound: already in order)
        rows = [r for br in problem.branches()
                for r in grids.raster_sorted([r for r in rows if r["branch"] == br.name], grid_of.get(br.name, {}))]
    for r in rows:
        for n in names:
            r.setdefault(n, math.nan)
    flag_dominated(rows, [(problem.objective, problem.sense), *zip(names, senses, strict=True)],
                   key_of={problem.objective: "objective"})
    return StudyResult(problem, "pareto", names, rows, interrupted, time.perf_counter() - t0,
                       {"versus": names if len(names) > 1 else names[0], "sense": senses if len(names) > 1
                        else senses[0], "anchors": anchors})


def flag_dominated(rows: list[dict[str, Any]], objectives: Sequence[tuple[str, str]],
                   key_of: Mapping[str, str] | None = None) -> None:
    """Mark each feasible row ``dominated`` True/False (per branch) for the given (name, sense) objectives."""
    key_of = key_of or {}

    def vec(r: dict[str, Any]) -> list[float]:
        return [(1 if s == "max" else -1) * r[key_of.get(n, n)] for n, s in objectives]

    for br in dict.fromkeys(r["branch"] for r in rows):
        feas = [r for r in rows if r["branch"] == br and r["status"] in OK]
        for r in rows:
            if r["branch"] == br and r["status"] not in OK:
                r["dominated"] = True
        for r in feas:
            v = vec(r)
            r["dominated"] = any(all(a >= b - 1e-9 * max(1.0, abs(b)) for a, b in zip(vec(o), v, strict=True))
                                 and any(a > b + 1e-9 * max(1.0, abs(b)) for a, b in zip(vec(o), v, strict=True))
                                 for o in feas if o is not r)


def front(result: StudyResult, branch: str | None = None) -> list[dict[str, Any]]:
    """The non-dominated feasible rows of a Pareto study (optionally of one branch)."""
    return [r for r in result.rows if r["status"] in OK and not r.get("dominated")
            and (branch is None or r["branch"] == branch)]
