"""The order in which a study visits a full-factorial grid, so that every point is warm-started from a neighbour.

A study solves its points in turn, each warm-started from the last one solved (a continuation). In the plain
(raster) order of a full factorial, the first point of each new row follows the last point of the row before:
the far end of the grid. A warm start from there is no neighbour's, and which local optimum it reaches depends on
IPOPT's path (the series hybrid has two close ones, its generator's two operating-point families). In the
reflected (snake, boustrophedon) order every point follows a neighbour: one step in one axis. Studies solve in
that order and hand their rows back in the raster order a user reads (last name fastest).
"""

from __future__ import annotations

from collections.abc import Hashable, Mapping, Sequence
from typing import Any


def snake(sizes: Sequence[int]) -> list[tuple[int, ...]]:
    """Every index tuple of a grid of ``sizes`` (first index slowest), each one step from the one before.

    The last index runs forward, then backward on the next value of the index before it, and so on at every
    level (the reflected mixed-radix order): consecutive tuples differ by one in exactly one index.

    Parameters
    ----------
    sizes : sequence of int
        Number of values along each axis (an axis of size 0 makes the grid empty).

    Returns
    -------
    list of tuple of int
        ``prod(sizes)`` index tuples; for one axis, ``0 .. n - 1`` in order.
    """
    order: list[tuple[int, ...]] = [()]
    for n in reversed(sizes):  # build from the fastest axis outwards
        order = [(i, *rest) for i in range(n) for rest in (order if i % 2 == 0 else order[::-1])]
    return order


def snake_points(axes: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """The full-factorial points of ``axes`` (name -> values) in :func:`snake` order."""
    names = list(axes)
    return [{n: axes[n][k] for n, k in zip(names, idx, strict=True)} for idx in snake([len(axes[n]) for n in names])]


def raster_sorted(rows: Sequence[Mapping[str, Any]], axes: Mapping[str, Sequence[Hashable]],
                  group: Sequence[Hashable] = (), group_key: str = "branch") -> list[Any]:
    """``rows`` (each holding its point's axis values) in raster order: by ``group`` (the rows'
    ``group_key`` value's position in it, where given), then by axis position, the last name fastest.

    A row without an axis's name (an axis its branch lacks) sorts as that axis's first value; rows of one
    point keep their order (the sort is stable)."""
    pos = {n: {v: k for k, v in reversed(list(enumerate(vals)))} for n, vals in axes.items()}
    gpos = {g: k for k, g in enumerate(group)}

    def key(r: Mapping[str, Any]) -> tuple[int, ...]:
        g = gpos.get(r.get(group_key), len(gpos)) if gpos else 0
        return (g, *(pos[n].get(r[n], 0) if n in r else 0 for n in axes))
    return sorted(rows, key=key)
