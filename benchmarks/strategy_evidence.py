"""Evidence for a cheaper default strategy (issue 29): every IPOPT solve of the campaign's problems' defaults,
by role, and what the fallbacks of a failed branch buy.

The problems are those of ``benchmarks/reliability_hybrid.py`` (:func:`hybridopt.trades.campaign_hybrid.sample`,
the same seed: series hybrid, battery-electric and IC engine; the study rows skipped). Each is solved by its
default only, as the campaign's default is (:func:`hybridopt.solvers.orchestrator.solve`: one process, from an
empty solver cache, no speed sweep, no explanation, no hover ceiling), with the solve path instrumented as
``benchmarks/profile_trust.py`` does (its roles: main, family, freed, fallback, retry; no file of the package
edited). Every solve is recorded (problem index, architecture, branch, role, IPOPT status, iterations, wall time,
objective, and whether it became its branch's answer).

- **L1, iteration caps per role**: per role, the iterations of the solves that succeeded and of those whose
  success became the branch's answer (max, 99th percentile by nearest rank, the count above 100/150/200/300),
  and what the failures burn (at IPOPT's limit of 500, infeasible); per role and cap, the iterations and time
  it would save and, estimated from the recorded candidates, the problems whose answer it would move.
- **L2, fallbacks only where they can change the answer**: per problem, the branches whose answer came from a
  fallback (redrawn starts, the walk up in payload); of those, how many are the problem's best (or within
  0.1 % of it) and what the retry from the problem's branches solved without a fallback alone
  (:func:`hybridopt.solvers.orchestrator._retry_from`, re-solved here, its solves kept apart) answers; and the
  wall time and solves of the fallbacks of branches that stayed infeasible.

Each problem appends its solves and its branches to ``--log`` (JSON lines) as it finishes, so a run can be
stopped at any time, resumed (``--resume``) or summarised (``--report-only``); ``--summary`` (Markdown) is
rewritten every ``--every`` seconds and at the end. Run it outside the repository's results, one process:

    nice -n 5 python benchmarks/strategy_evidence.py --problems 600 --log evidence/solves.jsonl \\
        --summary evidence/levers.md --resume
"""

from __future__ import annotations

import argparse
import collections
import copy
import functools
import json
import math
import subprocess
import sys
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import profile_trust  # noqa: E402

from hybridopt.optimizer import nlp  # noqa: E402
from hybridopt.solvers import orchestrator, strategy  # noqa: E402
from hybridopt.trades import campaign_hybrid  # noqa: E402
from hybridopt.util.files import write_text_atomic  # noqa: E402

#: iteration caps the summary counts the solves above (IPOPT's limit is 500, hybridopt.optimizer.nlp)
CAPS = (100, 150, 200, 300)
#: within this of the problem's best (relative) a fallback-only branch counts as the best (the issue's 0.1 %)
BEST_TOL = campaign_hybrid.WORSE_TOL
ROLES = ("main", "family", "freed", "fallback", "retry")

_STATE: dict[str, Any] = {"branch": "", "phase": "default", "family": "", "fallback_s": collections.Counter(),
                          "fallback_calls": collections.Counter()}
_SOLVES: list[dict[str, Any]] = []  # this problem's solves, each with its Solution ("sol") until recorded


def install() -> None:
    """:func:`profile_trust.install` (the roles), then each solve recorded with its branch, and each fallback of
    a branch timed (this process only)."""
    profile_trust.install()
    solve = nlp.Solver.solve

    def recorded(self: nlp.Solver, params: Mapping[str, float] | None = None, **kw: Any) -> nlp.Solution:
        t0 = time.perf_counter()
        sol = solve(self, params, **kw)
        restart = isinstance(kw.get("x0"), nlp.Solution)  # from a previous solve: a restart or a polish
        role, first = profile_trust._ROLE[0], False
        if role == "main" and not restart:  # the branch's first cold start is its own, a later one deferred
            cold = _STATE.setdefault("cold", collections.Counter())
            cold[_STATE["branch"], _STATE["phase"]] += 1
            first = cold[_STATE["branch"], _STATE["phase"]] == 1
        _SOLVES.append({"branch": _STATE["branch"], "role": role, "phase": _STATE["phase"],
                        "from_solution": restart, "family": _STATE["family"] if role in ("family", "freed") else "",
                        "first": first, "status": str(sol.extra.get("ipopt_status")),
                        "success": bool(sol.success), "iterations": int(sol.iterations),
                        "wall": time.perf_counter() - t0,
                        "objective": float(sol.objective) if sol.success else None, "sol": sol})
        return sol

    nlp.Solver.solve = recorded
    orchestrator.solve_branch = _in_branch(orchestrator.solve_branch, lambda a: a[1])
    orchestrator._retry_from = _in_branch(orchestrator._retry_from, lambda a: a[1])
    strategy._family = _named(strategy._family)
    families = strategy.solve_families

    def solve_families(solver: Any, params: Any, bounds: Any, starts: Any, extra: Any,
                       fallbacks: Sequence[Any], *rest: Any, **kw: Any) -> nlp.Solution:
        return families(solver, params, bounds, starts, extra,
                        [_timed_fallback(f) if callable(f) else f for f in fallbacks], *rest, **kw)

    strategy.solve_families = solve_families


def _in_branch(fn: Callable[..., Any], branch: Callable[[tuple[Any, ...]], Any]) -> Callable[..., Any]:
    """``fn`` with its solves recorded under the branch its arguments name."""
    @functools.wraps(fn)
    def run(*a: Any, **k: Any) -> Any:
        old, _STATE["branch"] = _STATE["branch"], branch(a).name
        try:
            return fn(*a, **k)
        finally:
            _STATE["branch"] = old
    return run


def _named(fn: Callable[..., Any]) -> Callable[..., Any]:
    """:func:`strategy._family` with its solves recorded under the family's name (its fourth argument)."""
    @functools.wraps(fn)
    def run(*a: Any, **k: Any) -> Any:
        old, _STATE["family"] = _STATE["family"], a[3]
        try:
            return fn(*a, **k)
        finally:
            _STATE["family"] = old
    return run


def _timed_fallback(fn: Callable[[], Any]) -> Callable[[], Any]:
    """A fallback whose wall time (its starts computed and its solves) is added to its branch's."""
    def run() -> Any:
        t0 = time.perf_counter()
        try:
            return fn()
        finally:
            _STATE["fallback_s"][_STATE["branch"]] += time.perf_counter() - t0
            _STATE["fallback_calls"][_STATE["branch"]] += 1
    return run


def _better_by(a: float, b: float, sense: str) -> float:
    """How much ``a`` beats ``b`` (relative to ``b``; negative: worse) in ``sense``."""
    return ((a - b) if sense == "max" else (b - a)) / max(abs(b), 1e-12)


def _counterfactual(problem: Any, res: Any, branches: Sequence[dict[str, Any]]) -> None:
    """For each branch answered by a fallback: the retry from the branches solved without one alone (what the
    default answers where its fallbacks do not run), its solves recorded in the phase ``counterfactual``."""
    plain = [s for s, b in zip(res.solutions, branches, strict=True) if s.success and b["source"] != "fallback"]
    _STATE["phase"] = "counterfactual"
    try:
        for sol, b in zip(res.solutions, branches, strict=True):
            if b["source"] != "fallback":
                continue
            if not plain:
                b["retry"] = {"status": "nothing to retry from", "objective": None}
                continue
            t0, n0 = time.perf_counter(), len(_SOLVES)
            failed = copy.copy(sol)
            failed.extra = dict(sol.extra)
            again = orchestrator._retry_from(problem, sol.branch_value, failed, plain)
            ok = again is not failed and again.success
            b["retry"] = {"status": again.status if ok else "failed", "objective": again.objective if ok else None,
                          "solves": len(_SOLVES) - n0, "wall": time.perf_counter() - t0}
    finally:
        _STATE["phase"] = "default"


def solve_problem(index: int, d: Mapping[str, Any], limit: float) -> dict[str, Any]:
    """Problem ``index`` (dict ``d``) by its default, instrumented: its row (branches, status, best objective,
    wall time); its solves are left in ``_SOLVES``."""
    from hybridopt.inputs.problem import ProblemError, problem_from_dict

    orchestrator.clear_cache()
    _SOLVES.clear()
    profile_trust._SOLVES.clear()
    _STATE["fallback_s"].clear()
    _STATE["fallback_calls"].clear()
    _STATE.pop("cold", None)
    row: dict[str, Any] = {"kind": "problem", "index": index, "architecture": d["architecture"],
                           "objective_name": d["objective"]}
    t0 = time.perf_counter()
    try:
        problem = problem_from_dict(d)
        with campaign_hybrid.time_limit(limit):
            res = orchestrator.solve(problem, speed_sweep=False, explain=False, ceiling=False)
    except ProblemError as e:
        return {**row, "status": "rejected", "error": str(e)[:300], "wall": 0.0, "branches": []}
    except campaign_hybrid.TimeLimit:
        return {**row, "status": "time limit", "wall": time.perf_counter() - t0, "branches": []}
    row["wall"] = time.perf_counter() - t0
    best = res.best
    row.update(status=res.status, best=best.objective if best is not None else None,
               sense=best.sense if best is not None else problem.sense)
    row["branches"] = branches = []
    for sol in res.solutions:
        mine = [r for r in _SOLVES if r["sol"] is sol]
        for r in mine:
            r["answer"] = True
        source = mine[-1]["role"] if mine else "no solve"  # a branch refused without a solve has none
        gap = _better_by(best.objective, sol.objective, best.sense) if sol.success and best is not None else None
        branches.append({"branch": sol.branch, "status": sol.status, "success": bool(sol.success),
                         "objective": sol.objective if sol.success else None, "source": source, "gap": gap,
                         "fallback_s": _STATE["fallback_s"].get(sol.branch, 0.0),
                         "fallback_calls": _STATE["fallback_calls"].get(sol.branch, 0),
                         "fallback_solves": sum(r["role"] == "fallback" and r["branch"] == sol.branch
                                                for r in _SOLVES)})
    _counterfactual(problem, res, branches)
    return row


def records(index: int, arch: str) -> list[dict[str, Any]]:
    """This problem's solves as log rows (the Solutions dropped)."""
    return [{"kind": "solve", "index": index, "architecture": arch, "answer": False,
             **{k: v for k, v in r.items() if k != "sol"}} for r in _SOLVES]


def _rank(values: Sequence[int], q: float) -> int | None:
    """The ``q`` quantile by nearest rank (None for no values)."""
    if not values:
        return None
    v = sorted(values)
    return v[max(math.ceil(q * len(v)) - 1, 0)]


def _dist(its: Sequence[int]) -> str:
    """``n | max | p99 | >100 | >150 | >200 | >300`` of a list of iteration counts."""
    if not its:
        return "0 | - | - | " + " | ".join("-" for _ in CAPS)
    return f"{len(its)} | {max(its)} | {_rank(its, 0.99)} | " + " | ".join(str(sum(i > c for i in its)) for c in CAPS)


def _role_of(r: Mapping[str, Any]) -> str:
    """The role a summary row shows: the main role split into the branch's own start, its deferred (redrawn)
    start and its solves from a previous solve (the restart from an iteration limit, a polish); a family's
    solves and those freed from its optimum by the family's name."""
    if r["role"] == "main":
        return "main (from a solve)" if r["from_solution"] else "main (own start)" if r["first"] else \
            "main (deferred start)"
    return f"{r['role']}: {r['family']}" if r.get("family") else r["role"]


def l1_tables(solves: Sequence[Mapping[str, Any]]) -> list[str]:
    """The L1 tables: successes and answers' iterations per role, and the failures' cost."""
    by = collections.defaultdict(list)
    for r in solves:
        by[_role_of(r)].append(r)
    def order(k: str) -> tuple[int, str]:
        lead = k.split()[0].rstrip(":")
        return ROLES.index(lead) if lead in ROLES else len(ROLES), k

    roles = sorted(by, key=order)
    caps = " | ".join(f"> {c}" for c in CAPS)
    out = ["| role | successes | max | p99 | " + caps + " | answers | max | p99 | " + caps + " |",
           "|---|" + "---|" * (6 + 2 * len(CAPS))]
    for k in roles:
        ok = [r["iterations"] for r in by[k] if r["success"]]
        ans = [r["iterations"] for r in by[k] if r["success"] and r["answer"]]
        out.append(f"| {k} | {_dist(ok)} | {_dist(ans)} |")
    out += ["", "Failures per role: solves, their iterations and IPOPT wall time; those at the iteration limit "
            "(Maximum_Iterations_Exceeded) and those IPOPT ended infeasible (Infeasible_Problem_Detected); the "
            "other statuses. The iterations and time a cap would save (each solve above it cut at it, its time "
            "in proportion; a success above it lost):", "",
            "| role | solves | failures | iterations | wall s | at limit | its | wall s | infeasible | its | wall s "
            "| other statuses | " + " | ".join(f"cap {c}: its saved, s saved, successes lost (answers)" for c in CAPS)
            + " |", "|---|" + "---|" * (11 + len(CAPS))]
    for k in roles:
        out.append(_failure_row(k, by[k]))
    return out


def _failure_row(role: str, rs: Sequence[Mapping[str, Any]]) -> str:
    """One role's row of the failures' table."""
    bad = [r for r in rs if not r["success"]]

    def cost(sel: Iterable[Mapping[str, Any]]) -> str:
        sel = list(sel)
        return f"{len(sel)} | {sum(r['iterations'] for r in sel)} | {sum(r['wall'] for r in sel):.1f}"

    other = collections.Counter(r["status"] for r in bad
                                if r["status"] not in ("Maximum_Iterations_Exceeded", "Infeasible_Problem_Detected"))
    saved = []
    for c in CAPS:
        over = [r for r in rs if r["iterations"] > c]
        its = sum(r["iterations"] - c for r in over)
        secs = sum(r["wall"] * (r["iterations"] - c) / r["iterations"] for r in over)
        lost = [r for r in over if r["success"]]
        saved.append(f"{its}, {secs:.1f}, {len(lost)} ({sum(r['answer'] for r in lost)})")
    return (f"| {role} | {len(rs)} | {cost(bad)} | "
            f"{cost(r for r in bad if r['status'] == 'Maximum_Iterations_Exceeded')} | "
            f"{cost(r for r in bad if r['status'] == 'Infeasible_Problem_Detected')} | "
            f"{', '.join(f'{s} {n}' for s, n in other.most_common()) or '-'} | " + " | ".join(saved) + " |")


def _capped_answer(recs: Sequence[Mapping[str, Any]], role: str, cap: int, sense: str) -> tuple[str, float | None]:
    """A branch's answer (``"same"``, ``"other"`` with its objective, or ``"none"``: no candidate left, its
    fallbacks would run) where the solves of ``role`` stop at ``cap`` iterations, from its recorded candidates
    alone: the successes of main, family and freed solves and the answer itself, less the successes of
    ``role`` above the cap (and a freed solve whose family optimum is one of them)."""
    kept: list[Mapping[str, Any]] = []
    lost_family = False
    for r in recs:
        over = r["role"] == role and r["iterations"] > cap
        if r["role"] == "family":
            lost_family = over and r["success"]
        if not r["success"] or over or (r["role"] == "freed" and role == "family" and lost_family):
            continue
        if r["role"] in ("main", "family", "freed") or r["answer"]:
            kept.append(r)
    if not kept:
        return "none", None
    best = (max if sense == "max" else min)(kept, key=lambda r: r["objective"])
    return ("same" if any(r["answer"] for r in kept if r is best) else "other"), best["objective"]


def _capped_problem(row: Mapping[str, Any], by: Mapping[tuple[int, str], Sequence[Mapping[str, Any]]], role: str,
                    cap: int) -> tuple[str, int, int]:
    """(``"same"``, ``"moved"`` by > 0.1 % or ``"left"`` to a branch's fallbacks, branches moved by > 0.1 %,
    branches left) of a feasible problem where ``role``'s solves stop at ``cap`` (:func:`_capped_answer`)."""
    objs, b_moved, b_left = [], 0, 0
    for b in row["branches"]:
        if b["success"]:
            kind, obj = _capped_answer(by[row["index"], b["branch"]], role, cap, row["sense"])
            b_left += kind == "none"
            b_moved += kind == "other" and -_better_by(obj, b["objective"], row["sense"]) > BEST_TOL
            objs += [] if obj is None else [obj]
    best = (max if row["sense"] == "max" else min)(objs) if objs else None
    if best is not None and -_better_by(best, row["best"], row["sense"]) <= BEST_TOL:
        return "same", b_moved, b_left
    # worse: the answer moves, unless a branch left to its fallbacks might still give it
    return ("left" if b_left else "moved"), b_moved, b_left


def cap_table(rows: Sequence[Mapping[str, Any]], solves: Sequence[Mapping[str, Any]]) -> list[str]:
    """Per role and cap: the problems whose answer moves by > 0.1 % where that role's solves stop at the cap
    (:func:`_capped_problem`, each branch from its recorded candidates), those whose answer the fallbacks of a
    branch left with no candidate would decide, and the indices of both."""
    by: dict[tuple[int, str], list[Mapping[str, Any]]] = collections.defaultdict(list)
    for r in solves:
        by[r["index"], r["branch"]].append(r)
    out = ["| role capped | " + " | ".join(f"cap {c}: problems moved > 0.1 % / left to fallbacks (branches "
                                          "moved / left)" for c in CAPS) + " |", "|---|" + "---|" * len(CAPS)]
    where = []
    for role in ROLES:
        cells = []
        for cap in CAPS:
            got = [(row["index"], *_capped_problem(row, by, role, cap)) for row in rows if row.get("best") is not None]
            ids = {k: [i for i, kind, _, _ in got if kind == k] for k in ("moved", "left")}
            cells.append(f"{len(ids['moved'])} / {len(ids['left'])} ({sum(g[2] for g in got)} / "
                         f"{sum(g[3] for g in got)})")
            if ids["moved"] or ids["left"]:
                where.append(f"- {role} at {cap}: moved {ids['moved'] or 'none'}; left {ids['left'] or 'none'}")
        out.append(f"| {role} | " + " | ".join(cells) + " |")
    return [*out, "", "Their problem indices:", "", *(where or ["- none"])]


def _without_fallbacks(row: Mapping[str, Any]) -> float | None:
    """The problem's best objective where no fallback runs: its branches solved without one and the
    counterfactual retries of those answered by one (None: nothing feasible)."""
    objs = [b["objective"] for b in row["branches"] if b["success"] and b["source"] not in ("fallback", "retry")]
    objs += [b["retry"]["objective"] for b in row["branches"] if b.get("retry", {}).get("objective") is not None]
    if not objs:
        return None
    return (max if row["sense"] == "max" else min)(objs)


def _retry_verdict(row: Mapping[str, Any], b: Mapping[str, Any]) -> str:
    """The counterfactual retry of a fallback-only branch against the fallback's answer."""
    r = b["retry"]
    if r["objective"] is None:
        return r["status"]
    gain = _better_by(r["objective"], b["objective"], row["sense"])
    return "same (0.1 %)" if abs(gain) <= BEST_TOL else "better" if gain > 0 else "worse"


def l2_tables(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """The L2 tables per architecture: the fallback-only branches, their counterfactual retries, the problems
    whose answer they change, and the cost of fallbacks that did not answer."""
    archs = list(dict.fromkeys(campaign_hybrid.ARCHITECTURES))
    out = ["| architecture | problems | branches | fallbacks ran | answered by a fallback | of those the best | "
           "within 0.1 % of the best | retry alone: same (0.1 %) / better / worse / failed / nothing to retry from "
           "| problems whose answer moves > 0.1 % without fallbacks | of those infeasible without |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for a in archs:
        mine = [r for r in rows if r["architecture"] == a]
        brs = [(r, b) for r in mine for b in r["branches"]]
        fb = [(r, b) for r, b in brs if b["source"] == "fallback"]
        kinds = collections.Counter(_retry_verdict(r, b) for r, b in fb)
        moved = [r for r in mine if _moves(r)]
        ran = sum(b["fallback_calls"] > 0 for _, b in brs)
        best = [sum(b["gap"] is not None and b["gap"] <= tol for _, b in fb) for tol in (1e-12, BEST_TOL)]
        out.append(f"| {a.replace('_', ' ')} | {len(mine)} | {len(brs)} | {ran} | {len(fb)} | {best[0]} | {best[1]} | "
                   + " / ".join(str(kinds.get(k, 0)) for k in ("same (0.1 %)", "better", "worse", "failed",
                                                               "nothing to retry from"))
                   + f" | {len(moved)} | {sum(_without_fallbacks(r) is None for r in moved)} |")
    out += ["", "The wall time (the fallbacks' starts computed and their solves) and IPOPT solves of the fallbacks, "
            "by what became of their branch; beside them the problems' whole default wall time:", "",
            "| architecture | default wall s | answered by a fallback: branches, s, solves | rescued by the retry "
            "after failed fallbacks: branches, s, solves | stayed infeasible, another branch feasible: branches, s, "
            "solves | stayed infeasible, no branch feasible: branches, s, solves |",
            "|---|---|---|---|---|---|"]
    for a in archs:
        mine = [r for r in rows if r["architecture"] == a]
        ran = [(r, b) for r in mine for b in r["branches"] if b["fallback_calls"] > 0]
        cells = []
        for sel in (lambda r, b: b["source"] == "fallback", lambda r, b: b["source"] == "retry" and b["success"],
                    lambda r, b: not b["success"] and r.get("best") is not None,
                    lambda r, b: not b["success"] and r.get("best") is None):
            bs = [b for r, b in ran if sel(r, b)]
            cells.append(f"{len(bs)}, {sum(b['fallback_s'] for b in bs):.1f}, {sum(b['fallback_solves'] for b in bs)}")
        out.append(f"| {a.replace('_', ' ')} | {sum(r['wall'] for r in mine):.1f} | " + " | ".join(cells) + " |")
    return out


def _moves(row: Mapping[str, Any]) -> bool:
    """Whether the problem's answer moves by > 0.1 % (or becomes infeasible) where no fallback runs."""
    if row.get("best") is None:
        return False
    alt = _without_fallbacks(row)
    return alt is None or -_better_by(alt, row["best"], row["sense"]) > BEST_TOL


def _g(x: float | None, none: str = "") -> str:
    return none if x is None else f"{x:.6g}"


def best_list(rows: Sequence[Mapping[str, Any]], near: bool = True) -> list[str]:
    """Every problem where a fallback-only branch is the best or within 0.1 % of it (``near`` False: every
    fallback-only branch)."""
    out = []
    for r in rows:
        for b in r["branches"]:
            if b["source"] == "fallback" and b["gap"] is not None and (b["gap"] <= BEST_TOL or not near):
                ret, alt = b["retry"], _without_fallbacks(r)
                off = -_better_by(b["objective"], r["best"], r["sense"])  # relative to the best
                where = "the best" if b["gap"] <= 1e-12 else f"{off:.2%} worse than the best"
                out.append(f"- {r['index']} ({r['architecture']}, {r['objective_name']}): {b['branch']} "
                           f"{b['objective']:.6g} ({where}); retry alone {ret['status']} {_g(ret['objective'])}; "
                           f"without fallbacks the problem's best {_g(alt, 'infeasible')}"
                           + (" (moves > 0.1 %)" if _moves(r) else ""))
    return out or ["- none"]


def summary(rows: Sequence[Mapping[str, Any]], solves: Sequence[Mapping[str, Any]]) -> str:
    """The Markdown summary of the finished problems ``rows`` and their ``solves`` (log rows)."""
    rows = sorted(rows, key=lambda r: r["index"])
    done = [r for r in rows if r["status"] not in ("time limit", "rejected")]
    count = collections.Counter(r["architecture"] for r in done)
    default = [s for s in solves if s["phase"] == "default"]
    lines = ["# Evidence for a cheaper default strategy (issue 29)", "",
             f"Generated by `python benchmarks/strategy_evidence.py` ({solve_path()}): seed "
             f"{ARGS_SEED[0]}, {len(done)} problems solved by their default ("
             + ", ".join(f"{n} {a.replace('_', ' ')}" for a, n in count.items())
             + f"; indices {rows[0]['index'] if rows else 0}-{rows[-1]['index'] if rows else 0}, the study rows "
             f"skipped), {len(default)} IPOPT solves, {sum(s['wall'] for s in default):.0f} s in IPOPT, "
             f"{sum(r['wall'] for r in rows):.0f} s of defaults. Past the time limit or rejected: "
             f"{[r['index'] for r in rows if r not in done] or 'none'}.", "",
             "## L1: iterations per role", "",
             "Every solve of the defaults (the counterfactual retries of L2 not counted). Successes: every solve "
             "IPOPT ended optimal or acceptable; answers: those whose solution became their branch's answer. "
             "Columns: count, max, 99th percentile (nearest rank), the count above each cap.", ""]
    lines += l1_tables(default)
    lines += ["", "What a cap per role would change, from the recorded candidates alone (an estimate: a capped "
              "solve is a failure, every other solve as recorded; the restart from an iteration limit and the "
              "fallbacks a capped branch would then run are not modelled): the problems whose answer moves by "
              "> 0.1 % and those where it would move unless a branch the default solved, left with no candidate, got "
              "it back from its fallbacks; in brackets the branches that move by > 0.1 % and those left:", ""]
    lines += cap_table(done, default)
    lines += ["", "## L2: fallbacks", "",
              "A branch answered by a fallback: its default starts and families all failed and a redrawn start or "
              "the walk up in payload solved it. Its retry alone: orchestrator._retry_from from the problem's "
              "branches solved without a fallback. Without fallbacks: the best of those branches and the "
              "retries.", ""]
    lines += l2_tables(done)
    lines += ["", "Problems where a branch answered by a fallback is the best or within 0.1 % of it:", ""]
    lines += best_list(done)
    lines += ["", "Every branch answered by a fallback:", "", *best_list(done, near=False)]
    return "\n".join(lines) + "\n"


ARGS_SEED = [29]


def solve_path() -> str:
    """The code the solves ran: the last commit that changed ``hybridopt/`` and whether it is modified since
    (this script never edits it), at the time of writing."""
    def git(*a: str) -> str:
        try:
            return subprocess.run(["git", *a], cwd=ROOT, capture_output=True, text=True, timeout=10).stdout.strip()
        except (OSError, subprocess.TimeoutExpired):
            return ""

    last = git("log", "-1", "--format=%h", "--", "hybridopt")
    if not last:
        return "the package outside a clone"
    return f"hybridopt/ as of commit {last}" + (", modified" if git("status", "--porcelain", "--", "hybridopt") else "")


def _load(log: Path) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """(problem rows, solve rows) of a log."""
    rows, solves = [], []
    if log.exists():
        for line in log.read_text().splitlines():
            if line.strip():
                rec = json.loads(line)
                (rows if rec["kind"] == "problem" else solves).append(rec)
    return rows, solves


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--problems", type=int, default=600, help="problem indices 0 to this (the studies skipped)")
    ap.add_argument("--seed", type=int, default=29)
    ap.add_argument("--limit", type=float, default=180.0, help="seconds a problem's default may take")
    ap.add_argument("--log", required=True, help="JSON lines: every solve and every problem")
    ap.add_argument("--summary", required=True, help="the Markdown summary")
    ap.add_argument("--every", type=float, default=60.0, help="seconds between rewrites of the summary")
    ap.add_argument("--resume", action="store_true", help="keep the log and solve only the problems not in it")
    ap.add_argument("--report-only", action="store_true", help="write the summary from the log, solve nothing")
    args = ap.parse_args(argv)
    ARGS_SEED[0] = args.seed
    log, out = Path(args.log), Path(args.summary)
    rows, solves = _load(log) if args.resume or args.report_only else ([], [])
    if not args.report_only:
        if not args.resume:
            log.write_text("")
        install()
        have, last = {r["index"] for r in rows}, time.perf_counter()
        for i in range(args.problems):
            if i in have or campaign_hybrid.is_study(i):
                continue
            d = campaign_hybrid.sample(args.seed, i)
            row = solve_problem(i, d, args.limit)
            new = records(i, d["architecture"])
            rows.append(row)
            solves += new
            with log.open("a") as f:
                f.write("".join(json.dumps(r) + "\n" for r in [*new, row]))
            print(f"{i} {d['architecture']}: {row['status']} {row.get('best')} ({row['wall']:.1f} s, "
                  f"{len(new)} solves)", flush=True)
            if time.perf_counter() - last > args.every:
                write_text_atomic(out, summary(rows, solves))
                last = time.perf_counter()
    write_text_atomic(out, summary(rows, solves))
    return 0


if __name__ == "__main__":
    sys.exit(main())
