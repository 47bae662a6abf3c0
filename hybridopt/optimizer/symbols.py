"""The declarations of the NLP core (:mod:`hybridopt.optimizer.nlp`): one scalar unknown, one parameter, one named
constraint group."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass
class Variable:
    """One scalar NLP unknown; the solver sees ``value/scale``."""

    name: str
    index: int
    scale: float
    lb: float
    ub: float
    init: float
    kind: str
    doc: str = ""
    category: str = "operating"  # "design": fixed by the sized vehicle (frozen off-design); "operating": free


@dataclass
class Parameter:
    """One scalar NLP parameter (changes between solves without a rebuild)."""

    name: str
    index: int
    value: float
    kind: str
    doc: str = ""


@dataclass
class ConstraintGroup:
    """A named block of constraints ``lb <= expr/scale <= ub`` (``lb == ub`` for equalities)."""

    name: str
    start: int
    stop: int
    lb: np.ndarray
    ub: np.ndarray
    scale: float
    equality: bool
    doc: str = ""


def scaled_bounds(lb: Any, ub: Any, n: int, scale: float, lows: list[float], highs: list[float]
                  ) -> tuple[np.ndarray, np.ndarray]:
    """A constraint group's ``n`` scaled bounds ``lb / scale``, ``ub / scale`` (scalars or arrays), appended to
    ``lows`` / ``highs`` and returned as arrays. Scalar bounds (a mission's hundreds of one-row groups) skip
    numpy's broadcast and ``tolist`` (the same values)."""
    if isinstance(lb, float | int) and isinstance(ub, float | int):
        lo, hi = float(lb) / scale, float(ub) / scale
        lows.extend([lo] * n)
        highs.extend([hi] * n)
        return np.full(n, lo), np.full(n, hi)
    lbv = np.broadcast_to(np.asarray(lb, float), (n,)) / scale
    ubv = np.broadcast_to(np.asarray(ub, float), (n,)) / scale
    lows.extend(lbv.tolist())
    highs.extend(ubv.tolist())
    return lbv, ubv
