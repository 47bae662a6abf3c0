"""The one size cap of every study grid: sweeps, architecture maps, Pareto fronts and off-design sweeps, from a
file or from flags, checked on the product of the axes' point counts before any point is generated.

A grid of more than :data:`hybridopt.components.limits.MAX_SWEEP_POINTS` points is refused unless confirmed with
``--allow-large-sweep`` (``allow_large_sweep=True`` in Python); the refusal says how large the grid is and about
how much memory its points and result rows would take (:func:`memory_estimate`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from hybridopt.components import limits

#: how a larger study is confirmed (the command line's flag)
CONFIRM = "confirm a larger study with --allow-large-sweep"
#: memory of one study point and its result row [bytes], measured (``sys.getsizeof`` summed over the objects):
#: a point of the grid about 0.2 kB, a solved row of the quick start's sweep about 3.3 kB (27 entries)
BYTES_PER_POINT = 200
BYTES_PER_ROW = 3300


def memory_estimate(points: int, rows_per_point: int = 1) -> int:
    """About how many bytes a study of ``points`` grid points holds: the points and ``rows_per_point`` result
    rows per point (a map: one per architecture branch, plus the cell's own row).

    Parameters
    ----------
    points
        Grid points (the product of the axes' sizes).
    rows_per_point
        Result rows kept per point.

    Returns
    -------
    int
        Bytes (an order of magnitude: the rows' sizes vary with the architecture's outputs).
    """
    return points * (BYTES_PER_POINT + rows_per_point * BYTES_PER_ROW)


def _bytes_text(n: float) -> str:
    for unit in ("B", "kB", "MB", "GB", "TB"):
        if n < 1000 or unit == "TB":
            return f"{n:.3g} {unit}"
        n /= 1000
    return f"{n:.3g} TB"  # pragma: no cover (the loop returns)


def refusal(sizes: Sequence[int], rows_per_point: int = 1, what: str = "points") -> str | None:
    """The refusal of a grid of axes ``sizes`` above the cap (None within it): its size, the cap, the memory
    estimate and how to confirm; the product is computed exactly (no grid is generated)."""
    total = math.prod(sizes)
    if total <= limits.MAX_SWEEP_POINTS:
        return None
    shape = " x ".join(map(str, sizes)) + " = " if len(sizes) > 1 else ""
    return (f"{shape}{total} {what}; at most {limits.MAX_SWEEP_POINTS} (about "
            f"{_bytes_text(memory_estimate(total, rows_per_point))} of memory for the points and their results; "
            f"{CONFIRM})")


def check(ctx: Any, key: str, sizes: Sequence[int], rows_per_point: int = 1, what: str = "points") -> None:
    """Refuse (``ctx.err(key, ...)``, a :class:`hybridopt.inputs.problem.ProblemError`) a grid of axes ``sizes`` above
    the cap unless ``ctx.allow_large_sweep`` confirms it."""
    if ctx.allow_large_sweep:
        return
    text = refusal(sizes, rows_per_point, what)
    if text is not None:
        raise ctx.err(key, text)
