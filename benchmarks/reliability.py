"""The random reliability campaign of issue 11; prints the figures and writes results/reliability.md.

    python benchmarks/reliability.py                         # 2000 problems, seed 0, 2 workers
    python benchmarks/reliability.py --problems 200 --seed 3 --output out/rel.md --json out/rel.json
    python benchmarks/reliability.py --pointer-only     # only the paragraph on the mission campaign, no solve

Problem ``i`` of seed ``S`` is ``hybridopt.trades.campaign.sample_problem(np.random.default_rng([S, i]))``: valid
problems over the documented ranges for the three architectures. Each is solved in a worker process with a
per-problem timeout and classified (hybridopt.trades.campaign.CLASSES); every 10th success and every infeasible or
failed problem is re-solved with ``solver: {multistart: 8}``. Done when (issue 11): 0 crashes, 0 hangs,
0 unnamed failures, multi-start 8 disagreeing in under 0.5 % of the re-solved problems. With ``--minimise``
the first example of each non-success class is shrunk (greedy deletion of keys while the class persists)
into a minimal reproducing problem.
"""

from __future__ import annotations

import argparse
import collections
import copy
import json
import math
import platform
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hybridopt import __version__, architectures  # noqa: E402
from hybridopt.trades.campaign import CLASSES, disagreement, evaluate, run_tasks, sample_problem, with_multistart  # noqa: E402,E501

DONE_WHEN = {"crash": 0, "hang": 0, "unnamed failure": 0}
DISAGREEMENT_TARGET = 0.005
MIN_PROBLEMS = 2000  # the campaign size
EXAMPLES = 3
#: the report's paragraph on the mission campaign of issue 29 (its report beside this one); it opens with
#: :data:`POINTER_MARK`, by which ``--pointer-only`` finds it
POINTER_MARK = "**Mission campaign (issue 29).**"
MISSION_POINTER = (
    f"{POINTER_MARK} This campaign samples whole problems; the series-hybrid, battery-electric and IC-engine "
    "missions (1-3 legs, drops, reserves, 0-3000 m, -30..+25 K), each default answer against the best of its "
    "structured alternatives (multistart 8, each battery family forced, cruise speeds fixed at 25/35/45 m/s) and "
    "against itself solved again, and sweeps and Pareto fronts of them against their points' single solves, are "
    "in [reliability_hybrid.md](reliability_hybrid.md) (`python benchmarks/reliability_hybrid.py`).")


def multistart_sample(records: Sequence[Mapping[str, Any]], every: int = 10) -> list[int]:
    """Indices re-solved with multi-start 8: every ``every``-th success (the 1st, 11th, ...) and every
    infeasible or failed one (named or not); not crashes, hangs, or problems that already use 8 starts."""
    out, n_ok = [], 0
    for i, r in enumerate(records):
        if r.get("multistart", 1) >= 8:
            continue
        if r["class"] in ("success", "inconsistent success"):
            n_ok += 1
            if n_ok % every == 1 or every == 1:
                out.append(i)
        elif r["class"] in ("infeasible", "failed", "unnamed failure"):
            out.append(i)
    return out


def run_campaign(n: int, seed: int, workers: int = 2, timeout: float = 120.0, every: int = 10,
                 progress: Callable[[str, int, int], None] | None = None) -> dict[str, Any]:
    """Sample ``n`` problems, solve them, re-solve a sample with multi-start 8 and record disagreements.

    Returns
    -------
    dict
        ``problems`` (the dicts), ``records`` (one per problem; ``multistart_record`` and ``disagreement``
        where re-solved), ``sampled`` (their indices), ``seed``, ``n``, ``wall_time`` [s].
    """
    t0 = time.perf_counter()
    problems = [sample_problem(np.random.default_rng([seed, i])) for i in range(n)]

    def tick(phase: str, total: int) -> Callable[[int, dict[str, Any]], None]:
        done = [0]

        def f(_i: int, _rec: dict[str, Any]) -> None:
            done[0] += 1
            if progress:
                progress(phase, done[0], total)
        return f

    records = run_tasks(problems, workers, timeout, tick("default", n))
    for p, r in zip(problems, records, strict=True):
        r["architecture"], r["multistart"] = p["architecture"], (p.get("solver") or {}).get("multistart", 1)
    sample = multistart_sample(records, every)
    multi = run_tasks([with_multistart(problems[i]) for i in sample], workers, timeout,
                      tick("multistart 8", len(sample)))
    for i, m in zip(sample, multi, strict=True):
        records[i]["multistart_record"] = m
        records[i]["disagreement"] = disagreement(records[i], m)
    return {"problems": problems, "records": records, "seed": seed, "n": n, "sampled": sample,
            "wall_time": time.perf_counter() - t0}


# minimal reproductions --------------------------------------------------------------------------------------
def _reductions(d: Mapping[str, Any]) -> list[dict[str, Any]]:
    """Problems one step simpler than ``d``: a key, an entry of a mapping or an element of a list removed,
    the payload rounded to 100 lb."""
    out = []
    for k, v in d.items():
        if k in ("architecture", "payload"):
            continue
        out.append({kk: vv for kk, vv in d.items() if kk != k})
        if isinstance(v, Mapping) and len(v) > 1:
            out += [{**d, k: {a: b for a, b in v.items() if a != sub}} for sub in v]
        if isinstance(v, list) and len(v) > 1:
            out += [{**d, k: v[:i] + v[i + 1:]} for i in range(len(v))]
    lb = float(str(d["payload"]).split()[0])
    if lb % 100:
        out.append({**d, "payload": f"{max(100, round(lb / 100) * 100):g} lb"})
    return out


def minimise(d: Mapping[str, Any], keeps: Callable[[dict[str, Any]], bool], rounds: int = 40) -> dict[str, Any]:
    """Greedy shrinking: take the first reduction that ``keeps`` the property, until none does."""
    best = copy.deepcopy(dict(d))
    for _ in range(rounds):
        nxt = next((c for c in _reductions(best) if keeps(c)), None)
        if nxt is None:
            return best
        best = nxt
    return best


def signature(r: Mapping[str, Any]) -> str:
    """The class of a record, crashes told apart by exception type and last frame (one defect each)."""
    return f"crash ({r.get('error_type')} in {r.get('frame')})" if r["class"] == "crash" else r["class"]


def minimal_examples(out: Mapping[str, Any]) -> dict[str, dict[str, Any]]:
    """One minimal reproducing problem per non-success class (each crash signature) and per disagreement
    kind, shrunk in this process (hangs are not shrunk: the first example is reported as it is)."""
    found: dict[str, dict[str, Any]] = {}
    for p, r in zip(out["problems"], out["records"], strict=True):
        cls, kind = signature(r), r.get("disagreement")
        if cls not in ("success", "hang") and cls not in found:
            found[cls] = minimise(p, lambda c, cls=cls: signature(evaluate(c)) == cls)
        if cls == "hang" and cls not in found:
            found[cls] = p
        if kind and f"multistart 8 {kind}" not in found:
            found[f"multistart 8 {kind}"] = minimise(
                p, lambda c, kind=kind: disagreement(evaluate(c), evaluate(with_multistart(c))) == kind)
    return found


# report -----------------------------------------------------------------------------------------------------
def compact(d: Mapping[str, Any]) -> str:
    """A problem dict as one line of YAML flow style (paste it into a file to reproduce)."""
    return yaml.safe_dump(dict(d), default_flow_style=True, sort_keys=False, width=math.inf).strip()


def _detail(r: Mapping[str, Any]) -> str:
    if r["class"] == "crash":
        return f"{r.get('error_type')}: {r.get('error')} ({r.get('frame')})"
    if r["class"] == "inconsistent success":
        return "; ".join(r.get("issues", [])[:3])
    if r["class"] == "unnamed failure":
        return f"no reason for branches {r.get('unnamed_branches')} (statuses {r.get('branches')})"
    if r["class"] in ("infeasible", "failed"):
        return "; ".join(f"{b}: {', '.join(v) or '-'}" for b, v in list(r.get("reasons", {}).items())[:2])
    return r.get("error", "")


def summary(out: Mapping[str, Any]) -> dict[str, Any]:
    """Counts per architecture and class, the disagreement figures and the Done-when verdict."""
    recs = out["records"]
    counts = collections.Counter((r["architecture"], r["class"]) for r in recs)
    total = collections.Counter(r["class"] for r in recs)
    sampled = [recs[i] for i in out["sampled"]]
    dis = collections.Counter(r["disagreement"] for r in sampled if r.get("disagreement"))
    ms_crash = sum(r["multistart_record"]["class"] in ("crash", "hang") for r in sampled)
    rate = sum(dis.values()) / len(sampled) if sampled else 0.0
    ok = (all(total[c] <= v for c, v in DONE_WHEN.items()) and rate < DISAGREEMENT_TARGET and not ms_crash
          and out["n"] >= MIN_PROBLEMS)
    n_ok = sum(r["status"] in ("optimal", "acceptable") for r in sampled)
    return {"counts": counts, "total": total, "sampled": len(sampled), "disagreements": dis, "rate": rate,
            "sampled_ok": n_ok, "sampled_not_ok": len(sampled) - n_ok,
            "multistart_crashes": ms_crash, "done": ok}


def report(out: Mapping[str, Any], minimal: Mapping[str, Mapping[str, Any]] | None = None) -> str:
    """The markdown report of a campaign."""
    s = summary(out)
    archs = architectures.names()
    lines = [f"# Reliability campaign (issue 11): {out['n']} random valid problems", "",
             f"Seed {out['seed']}; hybridopt {__version__}; Python {platform.python_version()}; wall time "
             f"{out['wall_time']:.0f} s. Regenerate: `python benchmarks/reliability.py --problems {out['n']} "
             f"--seed {out['seed']}`. Problem i is `sample_problem(np.random.default_rng([seed, i]))`.", "",
             MISSION_POINTER, "",
             f"**Done when** (>= {MIN_PROBLEMS} problems, 0 crashes, 0 hangs, 0 unnamed failures, multi-start 8 "
             "disagreeing in under 0.5 %, its re-solves never crashing): "
             f"**{'met' if s['done'] else 'not met'}**.", "",
             "| class | " + " | ".join(archs) + " | all |", "|---|" + "---:|" * (len(archs) + 1)]
    for c in CLASSES:
        if s["total"][c] or c in ("success", "crash", "hang", "unnamed failure"):
            lines.append(f"| {c} | " + " | ".join(str(s["counts"][(a, c)]) for a in archs) + f" | {s['total'][c]} |")
    lines.append("| total | " + " | ".join(str(sum(v for (a, _), v in s["counts"].items() if a == arch))
                                           for arch in archs) + f" | {out['n']} |")
    d = s["disagreements"]
    lines += ["", f"Multi-start 8 re-solved {s['sampled']} problems (every 10th success, every infeasible or failed "
              f"one): disagreement {100 * s['rate']:.2f} % ({d['better']} of {s['sampled_ok']} successes better by "
              f"> 0.1 % of the objective, {d['feasible']} of {s['sampled_not_ok']} infeasible or failed feasible); the "
              "re-solve itself crashed or hung in "
              f"{s['multistart_crashes']}.", ""]
    recs = out["records"]
    off = [st for r in recs for st in r.get("off_design", {}).values()]
    off_unnamed = sum(len(r.get("off_design_unnamed", [])) for r in recs)
    hidden = sum(bool(r.get("unnamed_branches")) for r in recs if r["class"] == "success")
    lines += [f"Off-design cases of successful designs: {len(off)} flown, "
              f"{sum(st not in ('optimal', 'acceptable') for st in off)} not solved ({off_unnamed} without a "
              f"reason). Successful problems with a branch that failed without a reason: {hidden}.", ""]
    crashes = collections.Counter(signature(r) for r in out["records"] if r["class"] == "crash")
    lines += [f"- {k}: {v}" for k, v in crashes.most_common()] + ([""] if crashes else [])
    lines += _examples(out)
    if minimal:
        lines += ["## Minimal reproductions", ""]
        lines += [f"- **{c}**: `{compact(p)}`" for c, p in minimal.items()]
    return "\n".join(lines) + "\n"


def with_pointer(text: str) -> str:
    """A report's text with :data:`MISSION_POINTER` as it is now: its paragraph (the line opening with
    :data:`POINTER_MARK`) replaced, or, in a report written before it had one, inserted before the Done-when
    paragraph; every other line as it was."""
    lines = text.split("\n")
    at = next((i for i, line in enumerate(lines) if line.startswith(POINTER_MARK)), None)
    if at is not None:
        lines[at] = MISSION_POINTER
    else:
        done = next((i for i, line in enumerate(lines) if line.startswith("**Done when**")), None)
        if done is None:
            raise ValueError("not a report of this campaign: no '**Done when**' paragraph")
        lines[done:done] = [MISSION_POINTER, ""]
    return "\n".join(lines)


def _examples(out: Mapping[str, Any]) -> list[str]:
    lines = []
    by_class: dict[str, list[int]] = collections.defaultdict(list)
    for i, r in enumerate(out["records"]):
        if r["class"] != "success":
            by_class[r["class"]].append(i)
        if r.get("disagreement"):
            by_class[f"multistart 8 {r['disagreement']}"].append(i)
    for c, idx in by_class.items():
        lines += [f"## {c} ({len(idx)})", ""]
        for i in idx[:EXAMPLES]:
            r = out["records"][i]
            what = _detail(r)
            if c.startswith("multistart"):
                m = r["multistart_record"]
                what = f"default {r['status']} {r.get('objective')}, multi-start 8 {m['status']} {m.get('objective')}"
            lines.append(f"- problem {i}: {what}  \n  `{compact(out['problems'][i])}`")
        lines.append("")
    return lines


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--problems", type=int, default=2000, help="number of random problems (default 2000)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per problem before it is a hang")
    ap.add_argument("--output", default=str(ROOT / "results" / "reliability.md"))
    ap.add_argument("--json", help="also write every problem and record to this JSON file")
    ap.add_argument("--minimise", action="store_true", help="shrink one example per failure class")
    ap.add_argument("--pointer-only", action="store_true", help="rewrite only the paragraph on the mission "
                    "campaign in the existing --output report, solving nothing")
    a = ap.parse_args(argv)
    if a.pointer_only:
        return _pointer_only(Path(a.output))
    if a.problems < 1 or a.workers < 1 or a.timeout <= 0:
        ap.error("--problems and --workers must be >= 1, --timeout > 0")

    def progress(phase: str, done: int, total: int) -> None:
        if done % 50 == 0 or done == total:
            print(f"  {phase}: {done}/{total}", file=sys.stderr, flush=True)

    out = run_campaign(a.problems, a.seed, a.workers, a.timeout, progress=progress)
    write(a.output, a.json, out, None)
    if a.minimise:  # the figures are written first: shrinking takes a while
        print("shrinking one example per class ...", file=sys.stderr, flush=True)
        write(a.output, a.json, out, minimal_examples(out))
    print(Path(a.output).read_text())
    return 0 if summary(out)["done"] else 1


def _pointer_only(path: Path) -> int:
    """``--pointer-only``: the report at ``path`` with its mission-campaign paragraph as it is now."""
    try:
        path.write_text(with_pointer(path.read_text()))
    except (OSError, ValueError) as e:
        print(f"error: {path}: --pointer-only: {e}", file=sys.stderr)
        return 2
    print(f"wrote {path}")
    return 0


def write(output: str, json_path: str | None, out: Mapping[str, Any], minimal: Mapping[str, Any] | None) -> None:
    """Write the markdown report (and the raw records as JSON)."""
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    Path(output).write_text(report(out, minimal))
    if json_path:
        Path(json_path).write_text(json.dumps({**out, "minimal": minimal}, indent=1, default=str))


if __name__ == "__main__":
    sys.exit(main())
