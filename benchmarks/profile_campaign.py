"""Where a mission-campaign problem's time goes (issue 29): each solve of
hybridopt.trades.campaign_hybrid.solve_problem (the default, each alternative, the repeat) of the problems
``sample(seed, i)``, split into IPOPT's calls, the builds (a mission NLP's symbolic build and an IPOPT
instance's compilation) and the rest; and, across them, the branch solves that fail (a branch's default
strategy, or its retry from the other branches' solutions, that ends without a success).

Prints one table per problem and the shares over all of them; the figures are wall times of this run (noisy
on a loaded machine: compare the shares, not the seconds, between runs).

    nice -n 19 python benchmarks/profile_campaign.py 0 2 4 6
"""

from __future__ import annotations

import argparse
import collections
import functools
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from hybridopt.optimizer import ipopt, nlp  # noqa: E402
from hybridopt.solvers import orchestrator as api  # noqa: E402
from hybridopt.trades import campaign_hybrid  # noqa: E402

OK = campaign_hybrid.OK
#: the timed parts of a solve: (owner, attribute, part); a part counts its outermost call only
PARTS = ((ipopt.Instance, "solve", "IPOPT"), (api, "mission_solver", "build"), (nlp.Solver, "_instance", "build"))


class Timer:
    """Seconds and calls per part, and the seconds of branch solves that fail, of the solves since
    :meth:`reset`."""

    def __init__(self) -> None:
        self.depth: collections.Counter[str] = collections.Counter()
        self.reset()

    def reset(self) -> None:
        self.seconds: collections.Counter[str] = collections.Counter()
        self.calls: collections.Counter[str] = collections.Counter()

    def wrap(self, fn: Callable[..., Any], part: str) -> Callable[..., Any]:
        @functools.wraps(fn)
        def timed(*args: Any, **kwargs: Any) -> Any:
            if self.depth[part]:  # inside another call of the same part: counted there
                return fn(*args, **kwargs)
            self.depth[part] += 1
            t0 = time.perf_counter()
            try:
                out = fn(*args, **kwargs)
            finally:
                self.depth[part] -= 1
                self.seconds[part] += time.perf_counter() - t0
                self.calls[part] += 1
            if part == "branch" and not getattr(out, "success", True):
                self.seconds["failed branches"] += time.perf_counter() - t0
            return out
        return timed

    def install(self) -> None:
        for owner, name, part in PARTS:
            setattr(owner, name, self.wrap(getattr(owner, name), part))
        # a branch's solve and, where it failed, its retry from the other branches' solutions
        api.solve_branch = self.wrap(api.solve_branch, "branch")
        api._retry_from = self.wrap(api._retry_from, "branch")


def profile(seed: int, index: int, timer: Timer) -> list[tuple[str, float, collections.Counter[str], int]]:
    """(label, wall s, seconds per part, IPOPT calls) of each solve of problem ``index``, as the campaign's
    worker solves them (one process, an empty solver cache first)."""
    d = campaign_hybrid.sample(seed, index)
    api.clear_cache()
    out = []
    for label, problem in [("default", d), *campaign_hybrid.alternatives(d), ("repeat", d)]:
        timer.reset()
        t0 = time.perf_counter()
        campaign_hybrid._solve_one(problem, 1e9)
        out.append((label, time.perf_counter() - t0, timer.seconds.copy(), timer.calls["IPOPT"]))
    return out


def table(rows: list[tuple[str, float, collections.Counter[str], int]]) -> list[str]:
    lines = ["| solve | wall s | IPOPT solves | IPOPT s | builds s | failed branch solves s | other s |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for label, wall, sec, n in rows:
        other = wall - sec["IPOPT"] - sec["build"]
        lines.append(f"| {label} | {wall:.2f} | {n} | {sec['IPOPT']:.2f} | {sec['build']:.2f} | "
                     f"{sec['failed branches']:.2f} | {other:.2f} |")
    return lines


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("indices", type=int, nargs="+", help="campaign problem indices")
    ap.add_argument("--seed", type=int, default=29)
    args = ap.parse_args()
    timer = Timer()
    timer.install()
    total: collections.Counter[str] = collections.Counter()
    for i in args.indices:
        rows = profile(args.seed, i, timer)
        d = campaign_hybrid.sample(args.seed, i)
        print(f"\nproblem {i} ({d['architecture']}, {d['objective']}, {len(d['mission'])} segments):\n")
        print("\n".join(table(rows)))
        for _label, wall, sec, n in rows:
            total.update({"wall": wall, "IPOPT solves": n, **sec})
    wall = total["wall"]
    print(f"\nall {len(args.indices)} problems: {wall:.1f} s; IPOPT {100 * total['IPOPT'] / wall:.1f} % "
          f"({total['IPOPT solves']:.0f} solves), builds {100 * total['build'] / wall:.1f} %, the rest "
          f"{100 * (wall - total['IPOPT'] - total['build']) / wall:.1f} %; in branch solves that fail (across "
          f"those) {100 * total['failed branches'] / wall:.1f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
