"""hybridopt: joint sizing and optimisation of multirotor VTOL UAV propulsion (after ARL-CR-0850).

The public API (``docs/python-api.md``)::

    import hybridopt

    problem = hybridopt.load_problem("quickstart")      # a shipped problem's name or a YAML file's path
    result = hybridopt.solve(problem)                    # every branch solved, the best one chosen
    print(result.status, result.best.values["range"])   # SI: metres

Functions: :func:`load_problem`, :func:`solve`, :func:`sweep`, :func:`pareto`, :func:`compare`, :func:`map`,
:func:`register_architecture`. Types (imported on first use, so that ``import hybridopt`` stays light):
``Problem``, ``Comparison``, ``ProblemResult``, ``Solution``, ``StudyResult``, ``ComparisonResult``,
``MapResult``, ``Parameters``, ``DeSmidt2020``, ``ProblemError``.

This module is the top layer: it may import every sub-package, inside its functions only.
"""

from __future__ import annotations

import importlib
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

__version__ = "0.1.0"

#: public name -> (module, attribute), imported on first access
_LAZY = {
    "Problem": ("hybridopt.inputs.problem", "Problem"),
    "ProblemError": ("hybridopt.inputs.checks", "ProblemError"),
    "Comparison": ("hybridopt.inputs.compare", "Comparison"),
    "ProblemResult": ("hybridopt.output.result", "ProblemResult"),
    "Solution": ("hybridopt.optimizer.solution", "Solution"),
    "StudyResult": ("hybridopt.trades.studies", "StudyResult"),
    "ComparisonResult": ("hybridopt.trades.compare", "ComparisonResult"),
    "MapResult": ("hybridopt.trades.archmap", "MapResult"),
    "Parameters": ("hybridopt.components.parameters", "Parameters"),
    "DeSmidt2020": ("hybridopt.components.parameters", "DeSmidt2020"),
}

__all__ = ["__version__", "compare", "load_problem", "map", "pareto", "register_architecture", "solve", "sweep",
           *_LAZY]


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        module, attr = _LAZY[name]
        return getattr(importlib.import_module(module), attr)
    raise AttributeError(f"module 'hybridopt' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))


def load_problem(source: str | Path | Mapping[str, Any], *, allow_large_sweep: bool = False) -> Any:
    """Read and validate a problem: the name of a shipped problem (``"quickstart"``; the list is
    ``hybridopt problems``), a YAML file's path, or a mapping with the file's keys. A problem whose
    ``architecture`` is a list or ``all`` gives a ``Comparison``.

    Raises ``ProblemError`` naming the file, the key and what is allowed. ``allow_large_sweep`` confirms a
    study above the point cap (the command line's ``--allow-large-sweep``).
    """
    from hybridopt.inputs import loader, shipped

    if isinstance(source, Mapping):
        return loader.problem_or_comparison(source, allow_large_sweep=allow_large_sweep)
    return loader.load_problem(shipped.resolve(str(source)), allow_large_sweep=allow_large_sweep)


def solve(problem: Any, *, speed_sweep: bool = True, explain: bool = True) -> Any:
    """Solve every branch of a ``Problem`` (solvers built once and cached) and return its ``ProblemResult``:
    ``status``, ``best`` (a ``Solution``, SI values) and every branch's solution. A failed or infeasible
    problem is an answer too: ``status`` says so and ``infeasibility`` names the violated constraints.

    ``speed_sweep`` also computes the performance-vs-speed curves; ``explain`` the nearest feasible bounds
    when no branch is feasible.
    """
    from hybridopt.trades import uncertainty  # the orchestrator's solve, with the problem's uncertainty

    return uncertainty.solve(problem, speed_sweep=speed_sweep, explain=explain)


def sweep(problem: Any, values: Mapping[str, Sequence[float | str]] | None = None, *, workers: int | None = 1,
          scheduler: str | None = None) -> Any:
    """Solve ``problem`` at every point of a full-factorial sweep: its own ``sweep:`` section, or ``values``
    (name -> SI values or quantity strings such as ``"300 lb"``). ``workers`` local processes or a Dask
    ``scheduler`` address; a ``StudyResult`` (``rows``: one dict per point and branch)."""
    from hybridopt.trades import studies

    return studies.run_sweep(problem, values, workers=workers, scheduler=scheduler)


def pareto(problem: Any, versus: str | Sequence[str], *, points: int = 50, workers: int | None = 1,
           scheduler: str | None = None, **options: Any) -> Any:
    """The Pareto front of the problem's objective against ``versus`` (one or two more objectives) by epsilon
    constraints, ``points`` bounds between the anchors; a ``StudyResult`` whose rows say which are dominated.
    ``options``: ``sense`` and ``limits`` of :func:`hybridopt.trades.studies.pareto`."""
    from hybridopt.trades import studies

    return studies.pareto(problem, versus, points=points, workers=workers, scheduler=scheduler, **options)


def compare(comparison: Any) -> Any:
    """Solve each architecture of a ``Comparison`` (a problem file whose ``architecture`` is a list or
    ``all``) and return the ``ComparisonResult``: each architecture's ``ProblemResult``, the winner by the
    shared objective and its margin [%]."""
    from hybridopt.trades.compare import solve_comparison

    return solve_comparison(comparison)


def map(comparison: Any, x: str | None = None, y: str | None = None, *, workers: int | None = None,
        scheduler: str | None = None) -> Any:
    """The architecture map of a ``Comparison``: every architecture solved at every cell of a two-axis grid,
    the winner per cell (a ``MapResult``). The axes are the file's ``map:`` section, or ``x`` / ``y`` written
    as on the command line (``"payload=100lb:500lb:5"``)."""
    from hybridopt.inputs.map_axes import axes_from_flags
    from hybridopt.trades import archmap

    flags = [(name, text) for name, text in (("x", x), ("y", y)) if text]
    axes = axes_from_flags(comparison, comparison.source, flags)
    if set(axes) != {"x", "y"}:
        raise ValueError("a map needs two axes: give x and y, or a map: section in the file")
    return archmap.run_map(comparison, axes["x"], axes["y"], workers=workers, scheduler=scheduler)


def register_architecture(name: str, module: Any) -> Any:
    """Make an architecture (a module or its dotted path with the members of ``docs/architecture.md``)
    available under ``name``; raises ``ArchitectureError`` naming every missing or wrong member."""
    from hybridopt import architectures

    return architectures.register(name, module)
