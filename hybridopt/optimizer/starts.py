"""Starts of the unknowns an NLP defines from others (:meth:`hybridopt.optimizer.nlp.NLP.define`).

A cold start given as a dict (a multi-start's design values) sets some unknowns and leaves the others at their
declared initial values. An unknown that a row ties to others (a staged mission segment's start mass: the mass
the segments before leave) would then start off that row wherever the given values move what it depends on;
its start is worked out from the start itself instead.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import casadi as ca
import numpy as np

from hybridopt.optimizer.ipopt import Buffered


class DefinedStarts:
    """The defined unknowns of one solver: ``completed`` works out those a start leaves out.

    Parameters
    ----------
    nlp : hybridopt.optimizer.nlp.NLP
        The NLP with its ``definitions`` (variable name -> SI expression of the unknowns and parameters).
    x, p : casadi.SX
        The solver's scaled unknowns and its parameters (the symbols the expressions are in).
    """

    def __init__(self, nlp: Any, x: Any, p: Any) -> None:
        self._names = list(nlp.definitions)
        self._index = np.array([nlp.variables[n].index for n in self._names], dtype=int)
        self._scales = np.array([nlp.variables[n].scale for n in self._names])
        self._exprs, self._x, self._p = [nlp.definitions[n] for n in self._names], x, p
        self._fn: Buffered | None = None  # compiled on the first start that needs it

    def completed(self, xs: np.ndarray, p: np.ndarray, given: Mapping[str, float]) -> np.ndarray:
        """``xs`` (scaled) with every defined unknown that ``given`` leaves out worked out at ``xs`` and the
        parameter vector ``p``: in declaration order, one pass per definition (a chain, each reading the one
        before it, is then exact). A new array; ``xs`` itself where ``given`` sets them all."""
        out = np.array([n not in given for n in self._names])
        if not out.any():
            return xs
        if self._fn is None:
            self._fn = Buffered(ca.Function("defined_starts", [self._x, self._p],
                                            [ca.densify(ca.vertcat(*self._exprs))]))
        xs, rows = xs.copy(), self._index[out]
        for _ in range(len(self._names)):
            xs[rows] = (self._fn.call(xs, p)[0] / self._scales)[out]
        return xs
