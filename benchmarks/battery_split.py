"""Evidence for issue 29's battery split (:func:`hybridopt.solvers.strategy.battery_families`): each logged campaign
problem's default solved on this code, against the log's default and its best alternative.

The log is ``benchmarks/reliability_hybrid.py``'s (``results/reliability_hybrid.jsonl``: each row's default
record, every alternative's and the best's label, on the code it names). Each of its problems of the chosen
architecture (the study rows skipped) is re-made from its seed and index
(:func:`hybridopt.trades.campaign_hybrid.sample`) and solved by its default as the campaign's default is
(:func:`hybridopt.trades.campaign_hybrid.solve_problem`: from an empty solver cache, no speed sweep, no
explanation, no hover ceiling, within ``--limit`` seconds), one process. Every IPOPT solve is recorded with
its role (:func:`install`: a family, a follow-up start, the fallbacks, the branch's main solves), IPOPT status
and iterations: the evidence for an iteration cap of a role.

Per problem, the default's objective against the log's (better / equal / worse by more than 1e-9, worse by
more than 0.1 %, infeasible where the log's default is feasible) and against the log's best alternative (worse
by more than 0.1 %: a miss of the campaign's rule), and the default's wall time before (the log's) and after.
Every problem that moved by more than 1e-9 is listed. Rows are appended to ``--out`` (JSON lines) as they
finish, so a run can be stopped and resumed (``--resume``); the summary (Markdown) is printed at the end and
with ``--report-only``.

    nice -n 5 python benchmarks/battery_split.py --log results/reliability_hybrid.jsonl --out split.jsonl
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hybridopt.optimizer import nlp  # noqa: E402
from hybridopt.solvers import strategy  # noqa: E402
from hybridopt.trades import campaign_hybrid  # noqa: E402
from hybridopt.util import activity  # noqa: E402

#: a default within this (relative) of the log's is the same answer
SAME = 1e-9
_SOLVES: list[dict[str, Any]] = []
_ROLE = ["main"]
_COUNTERFACTUAL_S = [0.0]


def install() -> None:
    """Record every IPOPT solve of this process: its role (from the strategy's progress notes: "family 'X'"
    a family X, "start 'Y'" a follow-up start Y, "fallback" the fallbacks, else the branch's main solves),
    success, IPOPT status and iterations."""
    note, solve = activity.note, nlp.Solver.solve

    def noted(text: str, *a: Any, **k: Any) -> Any:
        if "family '" in text or "start '" in text:
            _ROLE[0] = text.split(": ", 1)[-1].replace("'", "")
        elif "fallback" in text:
            _ROLE[0] = "fallback"
        elif "solving" in text:
            _ROLE[0] = "main"
        return note(text, *a, **k)

    def recorded(self: Any, params: Any = None, **kw: Any) -> Any:
        sol = solve(self, params, **kw)
        _SOLVES.append({"role": _ROLE[0], "success": bool(sol.success),
                        "status": str(sol.extra.get("ipopt_status")), "iterations": int(sol.iterations),
                        "violated": [n for n, _ in sol.violated[:3]] if not sol.success else []})
        return sol

    activity.note, nlp.Solver.solve = noted, recorded
    strategy._assist_from_no_battery = _with_counterfactual(strategy._assist_from_no_battery)


def _with_counterfactual(rescue: Any) -> Any:
    """:func:`hybridopt.solvers.strategy._assist_from_no_battery` that, where it skips the re-solve (battery
    assist detected infeasible) and no battery succeeded, runs it anyway outside the answer: recorded as role
    "counterfactual", with whether it would have been the branch's best candidate (the evidence that skipping
    it loses nothing); its wall time kept apart (``_COUNTERFACTUAL_S``)."""
    from hybridopt.optimizer.nlp import best_of
    from hybridopt.solvers import robust

    def run(solver: Any, params: Any, bounds: Any, assist: Any, cands: Any) -> list[Any]:
        out = rescue(solver, params, bounds, assist, cands)
        none = best_of([c for c in cands if c.extra.get("family") == strategy.NO_BATTERY])
        tried = [c for c in cands if c.extra.get("family") == strategy.BATTERY_ASSIST]
        if out or none is None or any(c.success for c in tried):
            return out
        t0, old = time.perf_counter(), _ROLE[0]
        _ROLE[0] = "counterfactual"
        sol = robust.attempt(solver, params, {**bounds, **assist}, none, dual=False, diagnose=False)
        _ROLE[0] = old
        _SOLVES[-1]["best"] = best_of([*cands, sol]) is sol
        _COUNTERFACTUAL_S[0] += time.perf_counter() - t0
        return out

    return run


def gain(new: float, old: float, sense: str) -> float:
    """How much better ``new`` is than ``old`` (relative to ``old``, > 0 better), sense-aware."""
    return ((new - old) if sense == "max" else (old - new)) / max(abs(old), 1e-12)


def solve_row(row: Mapping[str, Any], limit: float) -> dict[str, Any]:
    """A log row's problem solved by its default on this code: the comparison record."""
    from hybridopt.solvers import orchestrator as api

    d = campaign_hybrid.sample(int(row["seed"]), int(row["index"]))
    _SOLVES.clear()
    _COUNTERFACTUAL_S[0] = 0.0
    api.clear_cache()
    rec, values = campaign_hybrid._solve_one(d, limit)
    old, best = row["default"], row["alternatives"].get(row["best"], {})
    ok = campaign_hybrid.OK
    out = {"index": row["index"], "status": rec.get("status"), "objective": rec.get("objective"),
           "wall_time": rec["wall_time"] - _COUNTERFACTUAL_S[0], "counterfactual_s": _COUNTERFACTUAL_S[0],
           "log_status": old.get("status"), "log_objective": old.get("objective"),
           "log_wall_time": old.get("wall_time"), "best": row["best"], "best_objective": best.get("objective"),
           "share": values.get("battery_power_fraction"), "solves": list(_SOLVES)}
    if rec.get("status") in ok and old.get("status") in ok:
        out["gain"] = gain(rec["objective"], old["objective"], old["sense"])
    if rec.get("status") in ok and best.get("status") in ok:
        out["gain_best"] = gain(rec["objective"], best["objective"], old["sense"])
    return out


def _kind(r: Mapping[str, Any]) -> str:
    if r["log_status"] in campaign_hybrid.OK and r["status"] not in campaign_hybrid.OK:
        return "infeasible where the log is feasible"
    g = r.get("gain")
    if g is None:
        return "both infeasible"
    return "better" if g > SAME else "worse" if g < -SAME else "equal"


def _iterations(rs: Sequence[Mapping[str, Any]], role: str, success: bool) -> str:
    its = sorted(f["iterations"] for r in rs for f in r["solves"] if f["role"] == role and f["success"] == success)
    if not its:
        return "none"
    return (f"{len(its)}, median {its[len(its) // 2]}, max {its[-1]}, > 150: {sum(i > 150 for i in its)}, "
            f"> 300: {sum(i > 300 for i in its)}")


def _at_least_share(r: Mapping[str, Any]) -> bool:
    from hybridopt.solvers.strategy import GAMMA_MIN

    return r.get("share") is not None and abs(r["share"] - GAMMA_MIN) < 1e-6


def summary(rs: Sequence[Mapping[str, Any]]) -> str:
    """The Markdown summary of the comparison records ``rs``."""
    kinds = [_kind(r) for r in rs]
    worse_pct = [r["index"] for r in rs if r.get("gain", 0.0) < -campaign_hybrid.WORSE_TOL]
    miss = [r["index"] for r in rs if r.get("gain_best", 0.0) < -campaign_hybrid.WORSE_TOL]
    at_least = [r["index"] for r in rs if _at_least_share(r)]
    cf_rows = [(r["index"], f) for r in rs for f in r["solves"] if f["role"] == "counterfactual"]
    cf = [f for _, f in cf_rows]
    cf_best = sorted({i for i, f in cf_rows if f.get("best")})
    before = sum(r["log_wall_time"] or 0.0 for r in rs)
    after = sum(r["wall_time"] for r in rs)
    lines = [f"# Battery split: {len(rs)} campaign problems' defaults against the log", "",
             "| outcome | problems |", "|---|---|"]
    lines += [f"| {k} | {kinds.count(k)} |" for k in ("better", "equal", "worse", "infeasible where the log is "
                                                        "feasible", "both infeasible")]
    lines += ["", f"Worse than the log's default by > 0.1 %: {worse_pct or 'none'}. Worse than the log's best "
              f"alternative by > 0.1 % (a campaign miss): {miss or 'none'}.",
              f"Default wall time, sum over the problems: before (log) {before:.1f} s, after {after:.1f} s "
              f"(ratio {after / max(before, 1e-9):.2f}; the log's on its own machine load).",
              f"Answers whose battery share is within 1e-6 of GAMMA_MIN (battery assist on its least share: the "
              f"gap (0, GAMMA_MIN) could hold a better one): {at_least or 'none'}.",
              "",
              f"Re-solves from the no-battery optimum skipped (battery assist detected infeasible), run outside "
              f"the answer: {len(cf)}, {sum(f['success'] for f in cf)} succeeded, {len(cf_best)} would have been "
              f"their branch's best candidate (problems {cf_best or 'none'}); their "
              f"{sum(r.get('counterfactual_s', 0.0) for r in rs):.1f} s not in the wall time.", "",
              "IPOPT solves per role (successes and failures: count, iterations):", ""]
    roles = sorted({f["role"] for r in rs for f in r["solves"]})
    lines += [f"- {role}: successes {_iterations(rs, role, True)}; failures {_iterations(rs, role, False)}"
              for role in roles]
    lines += ["", "Every problem that moved by more than 1e-9 (index: log default -> this default, relative gain):",
              ""]
    lines += [f"- {r['index']}: {r['log_objective']:.10g} -> {r['objective']:.10g} ({r['gain']:+.3g})"
              for r in rs if r.get("gain") is not None and abs(r["gain"]) > SAME]
    lines += [f"- {r['index']}: {r['log_status']} -> {r['status']}" for r in rs if r.get("gain") is None
              and r["status"] != r["log_status"]]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", required=True, help="a reliability_hybrid.py log (JSON lines)")
    ap.add_argument("--out", required=True, help="JSON lines: one comparison record per problem")
    ap.add_argument("--architecture", default="series_hybrid")
    ap.add_argument("--limit", type=float, default=180.0, help="seconds a problem's default may take")
    ap.add_argument("--resume", action="store_true", help="solve only the problems not in --out")
    ap.add_argument("--report-only", action="store_true", help="print the summary of --out, solve nothing")
    a = ap.parse_args(argv)
    out = Path(a.out)
    done = [json.loads(line) for line in out.read_text().splitlines()] if out.exists() and (
        a.resume or a.report_only) else []
    if not a.report_only:
        if not a.resume:
            out.write_text("")
        install()
        seen = {r["index"] for r in done}
        rows = [json.loads(line) for line in Path(a.log).read_text().splitlines()]
        for row in rows:
            if row["architecture"] != a.architecture or "default" not in row or row["index"] in seen:
                continue
            t0 = time.perf_counter()
            rec = solve_row(row, a.limit)
            done.append(rec)
            with out.open("a") as f:
                f.write(json.dumps(rec) + "\n")
            print(f"{rec['index']}: {_kind(rec)} ({time.perf_counter() - t0:.1f} s)", flush=True)
    print(summary(done))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
