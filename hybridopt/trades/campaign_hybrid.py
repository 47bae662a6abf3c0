"""The mission campaign of issue 29: random series-hybrid (and battery-electric and IC-engine) missions, each
default answer compared with the best of the structured alternatives, all solved in one process per problem.

:func:`sample_mission` draws a mission problem: 1-3 cruise legs (payload drops and reserves as the random
campaign draws them, :func:`hybridopt.trades.campaign.sample_problem`'s mission sampler), a design condition at
0-3000 m and -30..+25 K, objective ``gross_mass``, ``fuel_mass`` (battery-electric: ``battery_mass``),
``range`` or ``hover_time``; the series hybrid's battery share free. :func:`sample_hybrid_mission` is its
series hybrid. :func:`alternatives` gives the same problem solved other ways: ``multistart: 8``, each battery
family forced (share 0; share >= 0.05) and every cruise speed fixed at 25, 35 and 45 m/s. :func:`verdict`
compares the default with the best feasible alternative: ``"worse"`` (by more than :data:`WORSE_TOL`,
relative), ``"infeasible"`` (the default is not feasible where an alternative is) or None.

:func:`solve_problem` (a campaign worker's task) solves one problem's default, its alternatives and the
default again (the determinism check: the same answer after the others, in the same process), each within a
time limit that counts as that solve's failure. ``benchmarks/reliability_hybrid.py`` runs it and writes
``results/reliability_hybrid.md``.

One block of :data:`ARCHITECTURES` in every :data:`STUDY_EVERY` (:func:`is_study`: problems 8-11, 48-51, ...)
is a study of its sampled mission instead (:func:`sample_study`): a 3-point sweep of the payload or the design
altitude, or a 3-point Pareto front against the gross mass (or, minimising it, the fuel or battery mass), on
one branch, run by the public study API (:func:`hybridopt.trades.studies.run_sweep`,
:func:`~hybridopt.trades.studies.pareto`, as ``hybridopt solve`` of a file with that ``sweep`` or ``pareto``).
:func:`solve_study` compares every point with the single solve of that point's problem (:func:`point_dict`;
:func:`point_verdict`).
"""

from __future__ import annotations

import contextlib
import copy
import math
import signal
import time
from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np

from hybridopt.trades import campaign

#: a default worse than the best alternative by more than this (relative) is a miss (the issue's 0.1 %)
WORSE_TOL = 1e-3
OBJECTIVES = ("gross_mass", "fuel_mass", "range", "hover_time")
#: the architectures sampled, by problem index modulo 4: half series hybrid, a quarter each of the others
ARCHITECTURES = ("series_hybrid", "battery_electric", "series_hybrid", "ic_engine")
#: the cruise speeds an alternative fixes [m/s]
FIXED_SPEEDS = (25.0, 35.0, 45.0)
OK = ("optimal", "acceptable")
#: the determinism check's tolerance: the default solved again after the alternatives (relative)
REPEAT_TOL = 1e-9
#: the absolute floor of the verdicts' tolerances, by the objective's quantity kind (SI): a difference below it
#: is no miss whatever the relative one. Near an objective of 0 a relative gap means nothing: on campaign
#: problem 210 (a front of maximum hover time at its lightest gross mass) the study point hovered 50.2
#: microseconds against its single solve's 50.8, "1 % worse". The floors are 1e-6 of the mission NLP's objective
#: scales (hybridopt.missions.mission.MISSION_OBJECTIVES: 1e3 kg, 1e3 s, 3e4 m), about IPOPT's precision there.
ABS_TOL = {"mass": 1e-3, "time": 1e-3, "distance": 3e-2}


def abs_tol(objective: str) -> float:
    """:data:`ABS_TOL` of an objective's quantity kind (0 for another kind: relative tolerances only)."""
    from hybridopt.util.quantities import kind_of

    return ABS_TOL.get(kind_of(objective), 0.0)


def sample_mission(rng: np.random.Generator, architecture: str = "series_hybrid") -> dict[str, Any]:
    """A random valid mission problem dict of ``architecture`` (module docstring)."""
    payload_lb = float(rng.integers(100, 1001))
    objective = OBJECTIVES[int(rng.integers(len(OBJECTIVES)))]
    if objective == "fuel_mass" and architecture == "battery_electric":
        objective = "battery_mass"  # its energy store
    segs = campaign._mission(rng, architecture, payload_lb, objective)
    if rng.random() < 0.4 and objective != "radius":  # a third leg
        segs.insert(-1 if "reserve" in segs[-1] else len(segs),
                    {"cruise": {"distance": f"{rng.uniform(2, 30):.3g} km", "speed": "free"}})
    if not any("hover" in s for s in segs) and objective != "range":
        segs.insert(0, {"hover": f"{rng.uniform(0.5, 5):.2g} min"})
    prob: dict[str, Any] = {
        "architecture": architecture, "payload": f"{payload_lb:g} lb",
        "conditions": {"altitude": f"{rng.uniform(0, 3000):.0f} m",
                       "temperature_offset": f"{rng.uniform(-30, 25):.0f} K"},
        "mission": segs, "objective": objective}
    if architecture == "series_hybrid":
        prob["design"] = {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}}
    return prob


def sample_hybrid_mission(rng: np.random.Generator) -> dict[str, Any]:
    """A random valid series-hybrid mission problem dict (:func:`sample_mission`)."""
    return sample_mission(rng, "series_hybrid")


def sample(seed: int, index: int) -> dict[str, Any]:
    """Problem ``index`` of the campaign of ``seed``: its architecture from :data:`ARCHITECTURES`."""
    return sample_mission(np.random.default_rng([seed, index]), ARCHITECTURES[index % len(ARCHITECTURES)])


#: one block of len(ARCHITECTURES) problems in this many is a study (:func:`is_study`)
STUDY_EVERY = 10
#: the branch a study is posed on (one: each point is one NLP, and the front's epsilon grid one for all)
STUDY_BRANCHES = {"series_hybrid": {"stage_I": "geared", "stage_II": "geared"},
                  "battery_electric": {"drive": "geared"}, "ic_engine": {"layout": "X"}}
#: the points of a study: payload factors, design altitudes added [m], Pareto points
STUDY_PAYLOADS, STUDY_ALTITUDES, STUDY_POINTS = (1.0, 1.05, 1.1), (0.0, 300.0, 600.0), 3


def is_study(index: int) -> bool:
    """Whether problem ``index`` is a study (:func:`sample_study`): the third block of
    ``len(ARCHITECTURES)`` problems in every :data:`STUDY_EVERY` (each architecture in its share)."""
    return (index // len(ARCHITECTURES)) % STUDY_EVERY == 2


def sample_study(seed: int, index: int) -> dict[str, Any]:
    """Problem ``index``'s mission (:func:`sample`) as a study on the branch :data:`STUDY_BRANCHES`: a sweep of
    the payload (:data:`STUDY_PAYLOADS` times it) or of the design altitude (:data:`STUDY_ALTITUDES` above it),
    or a Pareto front of :data:`STUDY_POINTS` points against the gross mass (or, where that is the objective,
    the fuel or battery mass), drawn from the random stream ``[seed, index, 1]``."""
    d = sample(seed, index)
    rng = np.random.default_rng([seed, index, 1])
    d["branches"] = dict(STUDY_BRANCHES[d["architecture"]])
    kind = int(rng.integers(3))
    if kind == 0:
        lb = float(d["payload"].split()[0])
        d["sweep"] = {"payload": [f"{lb * f:.4g} lb" for f in STUDY_PAYLOADS]}
    elif kind == 1:
        alt = float(d["conditions"]["altitude"].split()[0])
        d["sweep"] = {"conditions.altitude": [f"{alt + h:.0f} m" for h in STUDY_ALTITUDES]}
    else:
        store = "battery_mass" if d["architecture"] == "battery_electric" else "fuel_mass"
        d["pareto"] = {"versus": store if d["objective"] == "gross_mass" else "gross_mass", "points": STUDY_POINTS}
    return d


def point_dict(d: Mapping[str, Any], row: Mapping[str, Any]) -> dict[str, Any]:
    """The problem dict of one study row of ``d`` (:func:`sample_study`) solved alone: its payload or design
    altitude set (SI, every digit), or its epsilon bound a constraint (``versus <= bound kg``: the versus
    quantities are masses, minimised)."""
    out = {k: copy.deepcopy(v) for k, v in d.items() if k not in ("sweep", "pareto")}
    if "pareto" in d:
        name = d["pareto"]["versus"]
        out["constraints"] = [*out.get("constraints", []), f"{name} <= {row[f'epsilon.{name}']!r} kg"]
    elif "payload" in d["sweep"]:
        out["payload"] = f"{row['payload']!r} kg"
    else:
        out["conditions"]["altitude"] = f"{row['conditions.altitude']!r} m"
    return out


def point_verdict(study: Mapping[str, Any], single: Mapping[str, Any], sense: str, atol: float = 0.0
                  ) -> tuple[str, float | None]:
    """(verdict, relative gain of the study point over its single solve, positive where the study is better)
    of a study point's record against its single solve's: ``"equal"`` (within :data:`REPEAT_TOL`), ``"close"``
    (within :data:`WORSE_TOL` relative or ``atol`` absolute, the objective's :func:`abs_tol`), ``"worse"`` /
    ``"better"`` (by more), ``"infeasible"`` (the point fails where its single solve does not), ``"single
    infeasible"`` (the other way round), ``"none feasible"``; the gain None where one is not feasible)."""
    ok_s, ok_1 = study.get("status") in OK, single.get("status") in OK
    if not (ok_s and ok_1):
        return ("none feasible" if not (ok_s or ok_1) else "infeasible" if ok_1 else "single infeasible"), None
    a, b = study["objective"], single["objective"]
    diff = (a - b) if sense == "max" else (b - a)
    gain = diff / max(abs(b), 1e-12)
    if abs(gain) <= REPEAT_TOL:
        return "equal", gain
    if abs(gain) <= WORSE_TOL or abs(diff) <= atol:
        return "close", gain
    return ("better" if gain > 0 else "worse"), gain


def _with_speed(d: Mapping[str, Any], speed: float) -> dict[str, Any] | None:
    """The problem with every free cruise speed fixed at ``speed`` [m/s] (a speed the problem gives is the
    problem's, kept); None where it has no free speed."""
    out = copy.deepcopy(dict(d))
    changed = False
    for seg in out["mission"]:
        if "cruise" in seg and isinstance(seg["cruise"], Mapping):
            if seg["cruise"].get("speed", "free") == "free":
                seg["cruise"]["speed"] = f"{speed:g} m/s"
                changed = True
        elif "cruise" in seg:
            seg["cruise"] = {"distance": seg["cruise"], "speed": f"{speed:g} m/s"}
            changed = True
    return out if changed else None


def alternatives(d: Mapping[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    """(label, problem dict) of the structured alternatives of a sampled problem."""
    out = [("multistart 8", campaign.with_multistart(d, 8))]
    if "battery_power_fraction" in d.get("design", {}):  # the series hybrid's battery families
        out += [("no battery", {**d, "design": {**d["design"], "battery_power_fraction": 0}}),
                ("battery assist", {**d, "design": {**d["design"], "battery_power_fraction":
                                                    {"min": 0.05, "max": 0.9, "initial": 0.3}}})]
    for v in FIXED_SPEEDS:
        alt = _with_speed(d, v)
        if alt is not None:
            out.append((f"cruise {v:g} m/s", alt))
    return out


def verdict(default: Mapping[str, Any], alts: Mapping[str, Mapping[str, Any]], atol: float = 0.0
            ) -> tuple[str | None, str]:
    """(``"worse"`` / ``"infeasible"`` / None, the best alternative's label) of a default record against its
    alternatives' records (:func:`hybridopt.trades.campaign.evaluate`); worse: by more than :data:`WORSE_TOL`
    relative and ``atol`` absolute (the objective's :func:`abs_tol`)."""
    feasible = {k: r for k, r in alts.items() if r.get("status") in OK}
    if not feasible:
        return None, ""
    sense = next(iter(feasible.values()))["sense"]
    best = (max if sense == "max" else min)(feasible, key=lambda k: feasible[k]["objective"])
    if default.get("status") not in OK:
        return "infeasible", best
    a, b = default["objective"], feasible[best]["objective"]
    gain = (b - a) if sense == "max" else (a - b)
    return ("worse" if gain > max(WORSE_TOL * max(abs(a), 1e-12), atol) else None), best


class TimeLimit(BaseException):
    """A solve past its time limit (a BaseException: no ``except Exception`` of the solve path takes it)."""


@contextlib.contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    """Raise :class:`TimeLimit` in the block once it has run ``seconds`` [s] (SIGALRM, main thread, POSIX)."""
    armed = {"on": True}

    def hit(signum: int, frame: Any) -> None:
        if armed["on"]:
            # again soon: CasADi turns an exception raised inside IPOPT into a failed solve and goes on
            signal.setitimer(signal.ITIMER_REAL, 0.05)
            raise TimeLimit

    old = signal.signal(signal.SIGALRM, hit)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        armed["on"] = False
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, old)


def _solve_one(problem_dict: Mapping[str, Any], limit: float, explain: bool = False
                ) -> tuple[dict[str, Any], dict[str, float]]:
    """One solve of a problem dict in this process (its record, the best answer's values): its optimum (no
    hover ceiling: it does not move the optimum) and, with ``explain``, why it is infeasible where it is (no
    verdict needs it: the record names the violated constraints either way)."""
    from hybridopt.inputs.problem import ProblemError, problem_from_dict
    from hybridopt.solvers import orchestrator as api

    t0 = time.perf_counter()
    try:
        problem = problem_from_dict(problem_dict)
    except ProblemError as e:
        return {"class": "rejected", "status": "rejected", "error": str(e), "wall_time": 0.0}, {}
    try:
        with time_limit(limit):
            result = api.solve(problem, speed_sweep=False, explain=explain, ceiling=False)
        rec = campaign.classify(problem, result)
        values = dict(result.best.values) if result.best is not None else {}
    except TimeLimit:
        rec, values = {"class": "time limit", "status": "time limit"}, {}
    except Exception as e:  # noqa: BLE001 - a campaign records every escaping exception as a crash
        # the limit raised inside a CasADi call comes back as that call's SystemError, caused by it
        rec = {"class": "time limit", "status": "time limit"} if _caused_by_limit(e) else {
            "class": "crash", "status": "crash", "error_type": type(e).__name__, "error": str(e)[:300]}
        values = {}
    rec["wall_time"] = time.perf_counter() - t0
    return rec, values


def _caused_by_limit(exc: BaseException | None) -> bool:
    """Whether an exception is, or was raised from, a :class:`TimeLimit`."""
    seen = 0
    while exc is not None and seen < 16:
        if isinstance(exc, TimeLimit):
            return True
        exc, seen = exc.__cause__ or exc.__context__, seen + 1
    return False


def repeat_difference(a: Mapping[str, float], b: Mapping[str, float]) -> float:
    """The largest relative difference (1e-12 absolute floor) between two answers' values; inf where their
    names differ, 0 where both are empty (no answer twice)."""
    if set(a) != set(b):
        return math.inf
    return max((abs(a[k] - b[k]) / max(abs(a[k]), 1e-12) for k in a if abs(a[k] - b[k]) > 1e-12), default=0.0)


def solve_problem(task: Mapping[str, Any]) -> dict[str, Any]:
    """A campaign worker's task ``{"problem": dict, "limit": s}``: the default (from an empty solver cache, as
    a fresh ``hybridopt solve``), each alternative and the default again on the solvers they built, each within
    ``limit`` [s]. Returns ``default`` and ``alternatives`` (label -> record), ``verdict``, ``best``,
    ``repeat`` (the default again: ``difference``, :func:`repeat_difference`; ``same``: within
    :data:`REPEAT_TOL` with the same status) and ``wall_time`` [s]."""
    from hybridopt.solvers import orchestrator as api

    d, limit = task["problem"], float(task["limit"])
    t0 = time.perf_counter()
    api.clear_cache()
    default, first = _solve_one(d, limit)
    alts = {label: _solve_one(alt, limit)[0] for label, alt in alternatives(d)}
    again, second = _solve_one(d, limit)
    diff = repeat_difference(first, second)
    kind, best = verdict(default, alts, abs_tol(d["objective"]))
    same = again.get("status") == default.get("status") and diff <= REPEAT_TOL
    return {"default": default, "alternatives": alts, "verdict": kind, "best": best,
            "repeat": {"status": again.get("status"), "difference": diff, "same": same},
            "wall_time": time.perf_counter() - t0}


def _run_study(d: Mapping[str, Any], limit: float) -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """A study problem dict run by the public study API within ``limit`` [s]: (its record: ``status``
    ``"done"``, ``"time limit"``, ``"rejected"`` or ``"crash"``, ``wall_time``; its rows)."""
    from hybridopt.inputs.problem import ProblemError, problem_from_dict
    from hybridopt.trades import studies

    t0 = time.perf_counter()
    rows: list[dict[str, Any]] = []
    try:
        problem = problem_from_dict(d)
        with time_limit(limit):
            result = studies.run_sweep(problem) if problem.sweep else studies.pareto(
                problem, problem.pareto["versus"], sense=problem.pareto["sense"], points=problem.pareto["points"])
        rec, rows = {"status": "done"}, result.rows
    except ProblemError as e:
        rec = {"status": "rejected", "error": str(e)}
    except TimeLimit:
        rec = {"status": "time limit"}
    except Exception as e:  # noqa: BLE001 - a campaign records every escaping exception as a crash
        rec = {"status": "time limit"} if _caused_by_limit(e) else {
            "status": "crash", "error_type": type(e).__name__, "error": str(e)[:300]}
    rec["wall_time"] = time.perf_counter() - t0
    return rec, rows


def solve_study(task: Mapping[str, Any]) -> dict[str, Any]:
    """A campaign worker's task ``{"problem": study dict, "limit": s}`` (:func:`sample_study`): the study
    from an empty solver cache within ``STUDY_POINTS * limit``, then each row's single solve (:func:`point_dict`)
    within ``limit`` [s], compared (:func:`point_verdict`). A front with no rows (an anchor not feasible) is
    compared with the single solve of its problem without the front. Returns ``study`` (its record), ``points``
    (per row: the point, ``study`` and ``single`` status and objective, ``verdict``, ``gain``), ``sense`` and
    ``wall_time`` [s]."""
    from hybridopt.solvers import orchestrator as api

    d, limit = task["problem"], float(task["limit"])
    t0 = time.perf_counter()
    api.clear_cache()
    study, rows = _run_study(d, STUDY_POINTS * limit)
    sense = "max" if d["objective"] in ("range", "hover_time") else "min"  # the single solve's, where it has one
    keys = ["epsilon." + d["pareto"]["versus"]] if "pareto" in d else list(d["sweep"])
    points = []
    for row in rows or ([{}] if study["status"] == "done" else []):
        single, _ = _solve_one(point_dict(d, row) if row else {k: v for k, v in d.items() if k != "pareto"}, limit)
        mine = {"status": row.get("status", "no front"),
                "objective": row["objective"] if row.get("status") in OK else None}
        sense = single.get("sense", sense)
        kind, gain = point_verdict(mine, single, sense, abs_tol(d["objective"]))
        points.append({"point": {k: row[k] for k in keys if k in row}, "study": mine,
                       "single": {"status": single["status"], "objective": single.get("objective"),
                                  "wall_time": single["wall_time"]}, "verdict": kind, "gain": gain})
    return {"kind": "pareto" if "pareto" in d else "sweep", "study": study, "points": points, "sense": sense,
            "wall_time": time.perf_counter() - t0}


def solve_task(task: Mapping[str, Any]) -> dict[str, Any]:
    """A campaign worker's task: :func:`solve_study` where the problem dict is a study (it has a ``sweep`` or
    ``pareto``), else :func:`solve_problem`."""
    d = task["problem"]
    return solve_study(task) if "sweep" in d or "pareto" in d else solve_problem(task)
