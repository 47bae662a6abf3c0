"""A study point as a problem of its own: a point's answer is its single solve (issue 29).

A sweep point sets the payload, the design condition, model parameters and fixed design values. Solved on
the study's solver from its neighbour's warm start, its answer depended on the order, the serial/parallel
split and the neighbourhood (a map's hybrid cells differed from their single solves by up to 1.23 %). Where
the point can be written as a :class:`~hybridopt.problem.Problem` (:func:`point_problem`), the study solves
that problem's branch with the default strategy (:func:`hybridopt.api.solve_branch`): the same answer as
``hybridopt solve`` of that file, whatever was solved before.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from hybridopt.conditions import SWEEP_NAMES
from hybridopt.parameters import Parameters


def point_problem(problem: Any, point: Mapping[str, float]) -> Any | None:
    """``problem`` with the values of a study point set (SI): ``payload``, a design condition
    (``conditions.altitude``...), a model parameter, a design variable (fixed there). None where a name is
    none of these (a mission segment's distance or duration, an epsilon bound: the study's own path)."""
    params, design = {}, dict(problem.design)
    conditions = dict(problem.conditions)
    payload = problem.payload
    for name, value in point.items():
        if name == "payload":
            payload = float(value)
        elif name in SWEEP_NAMES:
            params[SWEEP_NAMES[name]] = float(value)
            conditions[SWEEP_NAMES[name]] = float(value)
        elif name in Parameters.names():
            params[name] = float(value)
        elif name in problem.arch.DESIGN_VARIABLES:
            design[name] = {"fixed": float(value)}
        else:
            return None
    return replace(problem, payload=payload, params=problem.params.replace(**params) if params else problem.params,
                   design=design, conditions=conditions, sweep={}, pareto={})
