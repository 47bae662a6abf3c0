"""Starting values of defined unknowns (:meth:`hybridopt.nlp.NLP.define`): an unknown that a row ties to other
unknowns (a staged mission segment's start mass = the mass the segments before leave) is worked out from a
caller's start that leaves it out, so that the row is met where IPOPT begins (kept out of ``nlp.py``, whose
size the layer rules cap)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import casadi as ca
import numpy as np

from hybridopt.nlp_ipopt import Buffered


def define(nlp: Any, name: str, expr: Any) -> None:
    """The start of unknown ``name`` where a caller's start (a dict) leaves it out: ``expr`` (SI) at that
    start, not the declared initial value. Definitions are applied in declaration order (one may read an
    earlier one's unknown)."""
    if name not in nlp.variables:
        raise KeyError(f"unknown NLP variable {name!r}")
    nlp.definitions[name] = expr


def completed(solver: Any, xs: np.ndarray, p: np.ndarray, given: Mapping[str, float]) -> np.ndarray:
    """``xs`` (scaled) with the defined unknowns the start ``given`` leaves out worked out, in declaration order
    (each pass of the definitions fixes at least the next one of a chain); the function is built on first use
    and kept in the solver's lazy pieces."""
    defs = solver.nlp.definitions
    fn = solver._lazy.get("definitions")
    if fn is None:
        x, p_sym = solver._problem["x"], solver._problem["p"]
        names = list(defs)
        idx = np.array([solver.nlp.variables[n].index for n in names], dtype=int)
        scales = np.array([solver.nlp.variables[n].scale for n in names])
        fn = solver._lazy["definitions"] = (idx, Buffered(ca.Function(
            "definitions", [x, p_sym], [ca.densify(ca.vertcat(*[defs[n] for n in names]))])), scales, names)
    idx, f, scales, names = fn
    keep = np.array([n in given for n in names])
    if keep.all():
        return xs
    xs = xs.copy()
    for _ in range(len(names)):
        new = f.call(xs, p)[0] / scales
        xs[idx[~keep]] = new[~keep]
    return xs
