"""The mission campaign of issue 29 (hybridopt.trades.campaign_hybrid): random series-hybrid, battery-electric
and IC-engine missions, each default answer against the best of its structured alternatives (multistart 8,
each battery family forced, cruise speeds fixed at 25/35/45 m/s) and against itself solved again after them.

One block of problems in ten is a study of its mission instead (a 3-point sweep or Pareto front, each point
compared with its single solve: hybridopt.trades.campaign_hybrid.solve_study).

One worker process per problem solves all of them (hybridopt.trades.campaign_hybrid.solve_task), each solve
within ``--limit`` seconds (past it, that solve's failure, reported); ``--workers N`` problems at once. Every
finished problem is appended to ``--log`` (one JSON line with the code it ran on: the git commit, ``+dirty``
with uncommitted changes to the package or this harness, or the package version outside a clone), so a run can
be stopped at any time and resumed (``--resume``: refused where the log holds rows of other code, unless
``--allow-mixed``) or reported (``--report-only``); results/reliability_hybrid.md is rewritten from the log
after every problem. Rows are of one code where the files their answers depend on are the same
(:data:`ANSWER_PATHS`: the package and this harness, by git's object ids): a log can be resumed on a later
commit that changed only results, docs or tests, so a campaign longer than a session is one campaign.

    nice -n 19 python benchmarks/reliability_hybrid.py --problems 2000 --workers 2 --resume
"""

from __future__ import annotations

import argparse
import collections
import functools
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hybridopt import __version__  # noqa: E402
from hybridopt.output.provenance import git_commit  # noqa: E402
from hybridopt.trades import campaign, campaign_hybrid  # noqa: E402
from hybridopt.util.files import write_text_atomic  # noqa: E402

_OUTCOMES = ((None, "default within 0.1 % of the best alternative, or within its absolute floor (or none feasible)"),
             ("worse", "default worse than the best alternative by > 0.1 %"),
             ("infeasible", "default not feasible where an alternative is"))


def _fmt(x: Any) -> str:
    return f"{x:.6g}" if isinstance(x, float) else str(x)


def _miss(r: dict[str, Any]) -> str:
    """One miss line: seed index, architecture, verdict, best alternative, default and best objectives."""
    best = r["alternatives"].get(r["best"], {})
    d = r["default"]
    return (f"- {r['index']} ({r['architecture']}): {r['verdict']}, best `{r['best']}`, default "
            f"{d.get('status')} {_fmt(d.get('objective'))}, best {best.get('status')} {_fmt(best.get('objective'))}")


def _solves(r: dict[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    """(label, record) of every solve of a problem's row: the default, each alternative and the repeat."""
    return [("default", r["default"]), *r["alternatives"].items(), ("repeat", r["repeat"])]


def _section(rows: list[dict[str, Any]], title: str) -> list[str]:
    kinds = collections.Counter(r["verdict"] for r in rows)
    n = len(rows)
    lines = [f"## {title}: {n} problems", "", "| outcome | problems | share |", "|---|---|---|"]
    lines += [f"| {label} | {kinds.get(k, 0)} | {100 * kinds.get(k, 0) / max(n, 1):.1f} % |" for k, label in _OUTCOMES]
    ok = sum(r["default"].get("status") in campaign_hybrid.OK for r in rows)
    same = sum(r["repeat"]["same"] for r in rows)
    n_solves = sum(len(_solves(r)) for r in rows)
    # every solve past its limit, the repeat's too (its record holds the status only)
    limited = [(r["index"], label) for r in rows for label, rec in _solves(r) if rec.get("status") == "time limit"]
    walls = sorted(r["wall_time"] for r in rows)
    lines += ["", f"Default feasible: {ok} of {n}. The default solved again after the alternatives, in the same "
              f"process: the same answer (status, every value to {campaign_hybrid.REPEAT_TOL:g}) in {same} of {n}.",
              f"Time per problem (default, alternatives and repeat): median {walls[n // 2] if n else 0:.1f} s, "
              f"max {walls[-1] if n else 0:.1f} s. Solves past the time limit: {len(limited)} of {n_solves} "
              f"(in {len({i for i, _ in limited})} problems)"
              + (f": {', '.join(f'{i} {label}' for i, label in limited)}." if limited else "."), ""]
    crashes = [(r["index"], label, rec.get("error_type")) for r in rows for label, rec in
               [("default", r["default"]), *r["alternatives"].items()] if rec.get("class") == "crash"]
    if crashes:
        lines += [f"Crashes: {crashes}.", ""]
    differ = [f"{r['index']} ({r['repeat']['status']}, {r['repeat']['difference']:.3g})" for r in rows
              if not r["repeat"]["same"]]
    lines += ["Repeats that differ (index, status, largest relative difference): " + (", ".join(differ) or "none")
              + ".", "", "Misses (seed index, architecture, verdict, best alternative, default and best objectives):",
              ""]
    lines += [_miss(r) for r in rows if r["verdict"]] or ["- none"]
    return [*lines, ""]


#: the issue's campaign: at least this many series-hybrid problems, and as many of the other two (not studies)
MIN_PROBLEMS = 1000
#: the issue's share of defaults worse than the best alternative by > 0.1 % it stays under
WORSE_SHARE = 0.005
#: study point verdicts that are misses: a point not equal to its single solve (beyond 0.1 % or the absolute
#: floor), either way. A point better than its single solve is the single solve missing an optimum of the same
#: problem (study 1730 at 016c5fc: 0.303 against 0.505 kg), not counted until then
STUDY_MISSES = ("worse", "infeasible", "better", "single infeasible")


def done_when(rows: list[dict[str, Any]]) -> list[str]:
    """What the rows lack of issue 29's campaign criterion (empty: met): >= :data:`MIN_PROBLEMS` series-hybrid
    problems and as many of the other two, in each group the default worse than the best alternative by > 0.1 %
    in under :data:`WORSE_SHARE`, never infeasible where an alternative is, every repeat the same, no worker
    killed, every study finished and no study point a miss (:data:`STUDY_MISSES`), all on one committed code."""
    done = [r for r in rows if "default" in r]
    groups = {"series-hybrid": [r for r in done if r["architecture"] == "series_hybrid"],
              "battery-electric and IC-engine": [r for r in done if r["architecture"] != "series_hybrid"]}
    out = []
    for name, mine in groups.items():
        worse = sum(r["verdict"] == "worse" for r in mine)
        if len(mine) < MIN_PROBLEMS:
            out.append(f"{len(mine)} {name} problems (< {MIN_PROBLEMS})")
        if mine and worse >= WORSE_SHARE * len(mine):
            out.append(f"{name} defaults worse by > 0.1 % in {worse} of {len(mine)} (not under 0.5 %)")
    counts = {"defaults infeasible where an alternative is feasible": sum(r["verdict"] == "infeasible" for r in done),
              "repeats that differ": sum(not r["repeat"]["same"] for r in done),
              "problems whose worker was killed or died": sum("default" not in r and "study" not in r for r in rows),
              "studies not finished": sum(r["study"]["status"] != "done" for r in rows if "study" in r),
              "study points not equal to their single solve (by > 0.1 %, or feasible on one side only)": sum(
                  p["verdict"] in STUDY_MISSES for r in rows if "study" in r for p in r["points"])}
    codes = {answers_of(r) for r in rows}
    if len(codes) > 1 or any(c == "not recorded" or c.endswith("+dirty") for c in codes):
        commits = {r.get("code", "not recorded") for r in rows}
        out.append(f"not all on one committed code ({', '.join(sorted(commits))})")
    return out + [f"{k} {name}" for name, k in counts.items() if k]


_POINT_OUTCOMES = (("equal", "equal to its single solve (to 1e-09 relative)"),
                   ("close", "within 0.1 % of its single solve (or its absolute floor), not to 1e-09"),
                   ("worse", "worse than its single solve by > 0.1 % (a miss)"),
                   ("infeasible", "not feasible where its single solve is (a miss)"),
                   ("better", "better than its single solve by > 0.1 % (a miss: the single solve's)"),
                   ("single infeasible", "feasible where its single solve is not (a miss: the single solve's)"),
                   ("none feasible", "neither feasible"))


def _point_line(r: dict[str, Any], pt: dict[str, Any]) -> str:
    """One study point that is not equal to its single solve: index, architecture, study, point, both answers."""
    where = ", ".join(f"{k} {_fmt(v)}" for k, v in pt["point"].items()) or "the problem without its front"
    gain = f", gain {pt['gain']:+.3g}" if pt.get("gain") is not None else ""
    return (f"- {r['index']} ({r['architecture']}, {r['kind']}) at {where}: {pt['verdict']}{gain}; study "
            f"{pt['study']['status']} {_fmt(pt['study']['objective'])}, single {pt['single']['status']} "
            f"{_fmt(pt['single']['objective'])}")


def _studies(rows: list[dict[str, Any]]) -> list[str]:
    """The section of the study problems (rows of :func:`hybridopt.trades.campaign_hybrid.solve_study`)."""
    archs = list(dict.fromkeys(campaign_hybrid.ARCHITECTURES))
    counts = {a: collections.Counter(p["verdict"] for r in rows if r["architecture"] == a for p in r["points"])
              for a in archs}
    n_points = sum(len(r["points"]) for r in rows)
    lines = [f"## Studies: {len(rows)} problems, {n_points} points", "",
             "Each a study of its problem's mission on one branch (hybridopt.trades.campaign_hybrid.sample_study: "
             "a 3-point sweep of the payload or the design altitude, or a 3-point Pareto front against the gross "
             "mass, or the fuel or battery mass where that is the objective) run by the public study API (as "
             "`hybridopt sweep` / `pareto`), every point compared with the single solve of its own problem "
             "(hybridopt.trades.campaign_hybrid.point_dict; a front with no point, with its problem's single "
             "solve).", "", "| study point | " + " | ".join(a.replace("_", " ") for a in archs) + " | all |",
             "|---|" + "---|" * (len(archs) + 1)]
    lines += [f"| {label} | " + " | ".join(str(counts[a].get(k, 0)) for a in archs)
              + f" | {sum(counts[a].get(k, 0) for a in archs)} |" for k, label in _POINT_OUTCOMES]
    unfinished = [f"{r['index']} {r['study']['status']}" for r in rows if r["study"]["status"] != "done"]
    walls = sorted(r["wall_time"] for r in rows)
    n = len(walls)
    lines += ["", f"Studies per kind: {dict(collections.Counter(r['kind'] for r in rows))}. Studies that did not "
              f"finish (index, status): {', '.join(unfinished) or 'none'}. Time per study problem (the study "
              f"and every single solve): median {walls[n // 2] if n else 0:.1f} s, max {walls[-1] if n else 0:.1f} "
              "s.", "", "Points not equal to their single solve (index, architecture, study, point, verdict, "
              "gain of the study point, both answers):", ""]
    lines += [_point_line(r, p) for r in rows for p in r["points"] if p["verdict"] != "equal"] or ["- none"]
    return [*lines, ""]


def _header(rows: list[dict[str, Any]], args: argparse.Namespace) -> list[str]:
    """The report's opening: what ran, on which code, how."""
    wall = sum(r.get("wall_time", 0.0) for r in rows)
    codes = collections.Counter(r.get("code", "not recorded") for r in rows)
    workers = sorted({r.get("workers", 1) for r in rows})
    nices = sorted({r["nice"] for r in rows if "nice" in r})
    limits = sorted({r.get("limit", args.limit) for r in rows}) or [args.limit]  # a row without: this run's
    n_studies = sum("study" in r for r in rows)
    seeds = sorted({r.get("seed", args.seed) for r in rows}) or [args.seed]
    lo, hi = min((r["index"] for r in rows), default=0), max((r["index"] for r in rows), default=0)
    lacking = done_when(rows)
    return ["# Mission campaign of issue 29: series hybrid, battery-electric, IC engine", "",
            "Generated by `python benchmarks/reliability_hybrid.py` (do not edit by hand): seed "
            f"{'/'.join(map(str, seeds))}, {len(rows)} problems finished (indices {lo}-{hi}: every second one a "
            "series hybrid, the others "
            f"battery-electric and IC engine in turn), {wall:.0f} s of solving (the problems' times added) in "
            f"{'/'.join(map(str, workers))} worker(s)"
            + (f" at nice {'/'.join(map(str, nices))}" if nices else "")
            + f", {'/'.join(f'{v:g}' for v in limits)} s limit a solve; load average at the end "
            f"{os.getloadavg()[0]:.1f}.", "",
            "Code (git commit, `+dirty` with uncommitted changes to the package or this harness; the package version "
            "outside a clone; commits whose package and harness are the same files are one code): "
            + ", ".join(f"`{c}` ({k} problems)" for c, k in codes.items()) + ".", "",
            f"**Done when** (issue 29: >= {MIN_PROBLEMS} series-hybrid problems and >= {MIN_PROBLEMS} of the other "
            "two; in each, the default worse than the best alternative by > 0.1 % in under 0.5 %; never "
            "infeasible where an alternative is; every repeat the same; every study point equal to its single "
            "solve (within 0.1 % or the absolute floor, both feasible or neither); all on one committed code): "
            + (f"**not met**: {'; '.join(lacking)}." if lacking else "**met**."), "",
            "Each problem: a random mission (hybridopt.trades.campaign_hybrid.sample_mission: 1-3 legs, drops, "
            "reserves, 0-3000 m, -30..+25 K; objective gross mass, fuel or battery mass, range or hover time) "
            "solved by default and by each alternative (multistart 8; for the series hybrid no battery and a "
            "battery share >= 0.05; every cruise speed fixed at 25, 35, 45 m/s), then the default again, all in "
            f"one process per problem (hybridopt.trades.campaign_hybrid.solve_problem); {n_studies} problems a "
            f"study of their mission instead (one block of {len(campaign_hybrid.ARCHITECTURES)} problems in "
            f"{campaign_hybrid.STUDY_EVERY}, hybridopt.trades.campaign_hybrid.is_study: below). A difference "
            "counts as worse only beyond 0.1 % and beyond an absolute floor near 0 (campaign_hybrid.ABS_TOL: "
            "1 g, 1 ms, 3 cm; a relative gap of an objective near 0 means nothing).", ""]


def report(rows: list[dict[str, Any]], args: argparse.Namespace) -> str:
    """The Markdown report of the finished problems ``rows`` (log records)."""
    rows = sorted(rows, key=lambda r: r["index"])
    hangs = [r["index"] for r in rows if "default" not in r and "study" not in r]
    done = [r for r in rows if "default" in r]
    lines = _header(rows, args)
    if hangs:
        lines += [f"Problems whose worker was killed or died (past the whole problem's deadline, or a crash of "
                  f"the process): {hangs}.", ""]
    for arch in dict.fromkeys(campaign_hybrid.ARCHITECTURES):
        mine = [r for r in done if r["architecture"] == arch]
        if mine:
            lines += _section(mine, arch.replace("_", " "))
    studies = [r for r in rows if "study" in r]
    if studies:
        lines += _studies(studies)
    return "\n".join(lines)


#: the files a campaign row's answers depend on (problems, alternatives and verdicts are the package's)
ANSWER_PATHS = ("hybridopt", "benchmarks/reliability_hybrid.py")


@functools.cache
def _answer_ids(commit: str) -> str | None:
    """git's object ids of :data:`ANSWER_PATHS` at ``commit`` (a tree and a blob), None where git cannot say."""
    try:
        run = subprocess.run(["git", "-C", str(ROOT), "rev-parse", *(f"{commit}:{p}" for p in ANSWER_PATHS)],
                             capture_output=True, text=True, timeout=10, stdin=subprocess.DEVNULL)
    except (OSError, subprocess.TimeoutExpired):
        return None
    ids = run.stdout.split()
    return "answers " + "/".join(i[:12] for i in ids) if run.returncode == 0 and len(ids) == 2 else None


def answers_of(row: dict[str, Any]) -> str:
    """The code a row's answers are of: its commit's :func:`_answer_ids` (a commit with uncommitted changes, or
    one git does not know: the recorded code itself, one of its own)."""
    code = row.get("code", "not recorded")
    return (_answer_ids(code) if len(code) == 40 else None) or code


def code_version() -> str:
    """The code a campaign runs on: the git commit (``+dirty`` with uncommitted changes to
    :data:`ANSWER_PATHS`: a change to the docs meanwhile is not one of the answers'), or ``hybridopt VERSION``
    where the package is not in a clone."""
    return git_commit(only=ANSWER_PATHS) or f"hybridopt {__version__}"


def check_versions(rows: list[dict[str, Any]], code: str, log: Path, allow_mixed: bool) -> str | None:
    """The refusal (a message) to resume a log that holds rows of code other than ``code`` (by
    :func:`answers_of`: a commit that changed only other files is the same code), unless ``allow_mixed``; None
    where the rows are all of it."""
    mine = answers_of({"code": code})
    other = collections.Counter(r.get("code", "not recorded") for r in rows if answers_of(r) != mine)
    if not other or allow_mixed:
        return None
    return (f"error: {log}: --resume: the log holds rows of other code ("
            + ", ".join(f"{c}: {k} rows" for c, k in other.items()) + f"); this run is {code}. Give "
            "--allow-mixed to add to them (the report lists each version), or start afresh without --resume.")


def _load(log: Path) -> list[dict[str, Any]]:
    if not log.exists():
        return []
    return [json.loads(line) for line in log.read_text().splitlines() if line.strip()]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--problems", type=int, default=2000)
    ap.add_argument("--seed", type=int, default=29)
    ap.add_argument("--limit", type=float, default=120.0, help="seconds a solve may take (default 120)")
    ap.add_argument("--workers", type=int, default=1, help="problems solved at once, each in its own process")
    ap.add_argument("--only", type=_indices, help="solve only these problem indices (comma-separated, e.g. "
                    "to solve a report's misses again), not 0 to --problems")
    ap.add_argument("--log", default=str(ROOT / "results" / "reliability_hybrid.jsonl"))
    ap.add_argument("--output", default=str(ROOT / "results" / "reliability_hybrid.md"))
    ap.add_argument("--resume", action="store_true", help="keep the log and solve only the problems not in it")
    ap.add_argument("--allow-mixed", action="store_true", help="resume a log that holds rows of other code")
    ap.add_argument("--report-only", action="store_true", help="write the report from the log, solve nothing")
    args = ap.parse_args(argv)
    if args.workers < 1:
        print(f"error: --workers: {args.workers}; allowed: an integer >= 1", file=sys.stderr)
        return 2
    log, out = Path(args.log), Path(args.output)
    rows = _load(log) if args.resume or args.report_only else []
    code = code_version()
    if args.resume and not args.report_only:
        refusal = check_versions(rows, code, log, args.allow_mixed)
        seeds = {r["seed"] for r in rows if "seed" in r} - {args.seed}
        if seeds:  # another seed's problem i is another problem: never one campaign
            refusal = f"error: {log}: --resume: the log holds problems of seed {sorted(seeds)}; this run is seed " \
                      f"{args.seed}; give --seed {min(seeds)} or start afresh without --resume."
        if refusal:
            print(refusal, file=sys.stderr)
            return 2
    if not args.report_only:
        run(rows, args, code, log, out)
    write_text_atomic(out, report(rows, args))
    return 0


def _indices(text: str) -> list[int]:
    try:
        out = [int(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: indices >= 0, comma-separated") from None
    if any(i < 0 for i in out):
        raise argparse.ArgumentTypeError(f"{text!r}: allowed: indices >= 0, comma-separated")
    return out


def _task(seed: int, index: int, limit: float) -> dict[str, Any]:
    study = campaign_hybrid.is_study(index)
    return {"problem": (campaign_hybrid.sample_study if study else campaign_hybrid.sample)(seed, index),
            "limit": limit}


def run(rows: list[dict[str, Any]], args: argparse.Namespace, code: str, log: Path, out: Path) -> None:
    """Solve the problems not in ``rows`` on ``args.workers`` processes, appending each to ``log`` (and to
    ``rows``, stamped with ``code``) and rewriting the report ``out`` as each one finishes."""
    if not args.resume:
        log.write_text("")
    have = {r["index"] for r in rows}
    todo = [i for i in dict.fromkeys(args.only if args.only is not None else range(args.problems)) if i not in have]
    tasks = [_task(args.seed, i, args.limit) for i in todo]
    # the default, every alternative and the repeat (a study: its points and their single solves), each within
    # the limit, and a margin to start up
    n_solves = 2 + 7
    nice = os.nice(0)

    def done(k: int, rec: dict[str, Any]) -> None:
        i = todo[k]
        row = {"index": i, "architecture": tasks[k]["problem"]["architecture"], "code": code,
               "seed": args.seed, "workers": args.workers, "nice": nice, "limit": args.limit, **rec}
        rows.append(row)
        with log.open("a") as f:
            f.write(json.dumps(row) + "\n")
        write_text_atomic(out, report(rows, args))
        if "study" in rec:
            verdicts = dict(collections.Counter(p["verdict"] for p in rec["points"]))
            print(f"{i} {row['architecture']} {rec['kind']}: {rec['study']['status']} {verdicts} "
                  f"({rec['wall_time']:.1f} s)", flush=True)
            return
        d = rec.get("default", {})
        print(f"{i} {row['architecture']}: {rec.get('verdict')} {rec.get('best')} {d.get('status')} "
              f"{d.get('objective')} ({rec.get('wall_time', 0):.1f} s)", flush=True)

    t0 = time.perf_counter()
    campaign.run_tasks(tasks, workers=args.workers, timeout=n_solves * args.limit + 60, progress=done,
                       fn=campaign_hybrid.solve_task)
    print(f"{len(todo)} problems in {time.perf_counter() - t0:.0f} s", flush=True)


if __name__ == "__main__":
    sys.exit(main())
