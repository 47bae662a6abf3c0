"""Where the two processes of a solve go (issue 29, docs/solve-strategy.md "Two processes"): each round of
:func:`hybridopt.solvers.orchestrator.solve_all` (its jobs and wall time), the cost of the pool's child (the
fork, a list's pickling), serially and with ``processes=2``, cold (an empty solver cache), in one run; beside
the walls, each process's CPU time and what the two-process run would take with each process on a free core
(this process's CPU time plus, per shared list, the child's CPU time beyond this process's share: a loaded
machine's walls say little about two processes):

- the three-architecture comparison of ``benchmarks/trust.py`` TWO_LEGS, and the same with the series hybrid's
  battery share fixed at 0 (``--no-battery``: the hybrid's battery-assist family removed, what a cheaper
  family costs at most);
- the series-hybrid mission ONE_LEG (its critical path: the branches' round, then the hover ceiling);
- the Section 5 IC engine (problems/ic_engine_400lb.yaml: two 0.05 s branches, the smallest list shared).

    python benchmarks/pool.py [compare|mission|ic|child ...] [--no-battery] [--repeats N]
"""

from __future__ import annotations

import argparse
import copy
import os
import pickle
import statistics
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

import trust  # noqa: E402

from hybridopt.inputs.loader import load_problem  # noqa: E402
from hybridopt.solvers import forked  # noqa: E402
from hybridopt.solvers import orchestrator as api  # noqa: E402
from hybridopt.trades.compare import solve_comparison  # noqa: E402

_ROUNDS: list[tuple[int, float, bool]] = []  # (jobs, wall s, shared with the child)
#: the CPU seconds each process spent on its share of each shared list (forked._take_all), by list: the child
#: writes its own to the file (its memory is its own), the parent here
_CPU = {"file": tempfile.NamedTemporaryFile("w", delete=False, suffix=".cpu").name, "parent": os.getpid(), "n": 0}


def _recorded(real):
    def run(self, fn, items, *args):
        t0, shared = time.perf_counter(), self.shared
        out = real(self, fn, items, *args)
        _ROUNDS.append((len(items), time.perf_counter() - t0, self.shared > shared))
        return out
    return run


def _cpu_counted(real):
    def run(*a, **kw):
        c0 = time.process_time()
        out = real(*a, **kw)
        with open(_CPU["file"], "a") as f:
            f.write(f"{'P' if os.getpid() == _CPU['parent'] else 'C'} {_CPU['n']} {time.process_time() - c0}\n")
        _CPU["n"] += 1  # the same count in both processes: the child is forked between two lists
        return out
    return run


forked.Pool.map = _recorded(forked.Pool.map)
forked._take_all = _cpu_counted(forked._take_all)


def _on_free_cores(parent_cpu: float) -> tuple[float, float]:
    """(the child's CPU s, the wall the run would take with each process on a free core: this process's CPU
    time plus, per shared list, what the child worked beyond this process's share) from :data:`_CPU`'s file."""
    shares: dict[str, dict[int, float]] = {"P": {}, "C": {}}
    with open(_CPU["file"]) as f:
        for line in f:
            who, i, cpu = line.split()
            shares[who][int(i)] = float(cpu)
    open(_CPU["file"], "w").close()
    child = shares["C"]
    return sum(child.values()), parent_cpu + sum(max(0.0, c - shares["P"].get(i, 0.0)) for i, c in child.items())


def _cases(no_battery: bool) -> dict[str, object]:
    two = copy.deepcopy(trust.TWO_LEGS)
    if no_battery:
        two["design"] = {"series_hybrid": {"battery_power_fraction": 0}}
    return {"compare": lambda p: solve_comparison(trust._load_comparison(two), speed_sweep=False, processes=p),
            "mission": lambda p: api.solve(trust.problem_from_dict(trust.ONE_LEG), speed_sweep=False, processes=p),
            "ic": lambda p: api.solve(load_problem(ROOT / "problems" / "ic_engine_400lb.yaml"), speed_sweep=False,
                                      processes=p)}


def _answers(res: object) -> list[tuple[object, ...]]:
    results = res.results.values() if hasattr(res, "results") else [res]
    return [(s.branch, s.status, s.objective) for r in results for s in r.solutions]


def measure(name: str, solve, repeats: int) -> None:
    """Serial and two-process walls, interleaved, the rounds of the last two-process run, the answers equal."""
    walls: dict[int, list[float]] = {1: [], 2: []}
    free: list[tuple[float, float, float]] = []  # (this process's CPU s, the child's, the free-core estimate)
    answers: dict[int, object] = {}
    for _ in range(repeats):
        for p in (1, 2):
            api.clear_cache()
            _ROUNDS.clear()
            c0, t0 = time.process_time(), time.perf_counter()
            answers[p] = _answers(solve(p))
            walls[p].append(time.perf_counter() - t0)
            cpu = time.process_time() - c0
            if p == 2:
                free.append((cpu, *_on_free_cores(cpu)))
    serial, two = statistics.median(walls[1]), statistics.median(walls[2])
    cpu, child, est = (statistics.median(f[i] for f in free) for i in range(3))
    print(f"{name}: serial {serial:.2f} s, 2 processes {two:.2f} s ({serial / two:.2f}x); answers equal: "
          f"{answers[1] == answers[2]}; CPU s this process {cpu:.2f}, the child {child:.2f}: on two free cores "
          f"about {est:.2f} s")
    for i, (n, wall, shared) in enumerate(_ROUNDS):
        print(f"  round {i + 1}: {n} jobs, {wall:.2f} s{' (shared)' if shared else ''}")


def _noop(x: object) -> object:
    return x


def child_cost(repeats: int) -> None:
    """The pool's fixed cost (fork and the first list of two no-ops, close) and a list's pickling (a mission
    Solution each way), in a process holding a solved mission's solvers."""
    res = api.solve(trust.problem_from_dict(trust.ONE_LEG), speed_sweep=False)
    sol, forks, lists = res.best, [], []
    size = len(pickle.dumps(sol))
    for _ in range(repeats):
        t0 = time.perf_counter()
        with forked.pooled(2) as pool:
            pool.map(_noop, [1, 2])
            t1 = time.perf_counter()
            pool.map(_noop, [sol] * 4)
            t2 = time.perf_counter()
        forks.append(t1 - t0 + time.perf_counter() - t2)
        lists.append((t2 - t1) / 4)
    print(f"child: fork, first list of 2 no-ops and close {1e3 * statistics.median(forks):.1f} ms; per job of a "
          f"mission Solution ({size / 1e3:.1f} kB pickled) {1e3 * statistics.median(lists):.2f} ms")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("what", nargs="*", default=["child", "ic", "mission", "compare"])
    ap.add_argument("--no-battery", action="store_true")
    ap.add_argument("--repeats", type=int, default=1)
    a = ap.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}, free CPU {forked.free_cpu()}")
    cases = _cases(a.no_battery)
    for what in a.what:
        if what == "child":
            child_cost(max(a.repeats, 3))
        else:
            measure(what + (" (series hybrid: no battery)" if a.no_battery and what == "compare" else ""),
                    cases[what], a.repeats)


if __name__ == "__main__":
    main()
