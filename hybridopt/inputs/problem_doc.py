"""The problem as solved, after every default was filled in, as a problem-file mapping (SI values with their
units): embedded in ``result.yaml`` (``problem_as_solved``) so that a result says exactly what was solved,
not only the SHA-256 of the file it came from; :func:`hybridopt.inputs.problem.problem_from_dict` reads it back to
the same problem (``tests/test_problem_doc.py``)."""

from __future__ import annotations

import math
from typing import Any

from hybridopt.components.limits import UNITS_SI


def _q(value: float, dimension: str) -> Any:
    """An SI value as the problem file writes it: ``'136.0777 kg'``; a pure number stays a number."""
    unit = UNITS_SI.get(dimension, "")
    return f"{value:.10g} {unit}" if unit and unit != "-" else float(value)


def _design(problem: Any) -> dict[str, Any]:
    dims = {k: v.dimension for k, v in problem.arch.DESIGN_VARIABLES.items()}
    out: dict[str, Any] = {}
    for name, spec in problem.design.items():
        d = dims.get(name, "dimensionless")
        if "fixed" in spec or spec.get("min") == spec.get("max") is not None:  # an empty range is a value
            out[name] = _q(spec.get("fixed", spec.get("min")), d)
        else:
            out[name] = {k: _q(v, d) for k, v in spec.items() if v is not None and math.isfinite(v)}
    return out


def _segment(seg: Any) -> dict[str, Any]:
    """One mission segment in its problem-file form."""
    if seg.kind == "hover":
        body: Any = "max" if seg.duration is None else _q(seg.duration, "time")
    elif seg.kind == "cruise":
        body = {"distance": seg.distance if isinstance(seg.distance, str) else _q(seg.distance, "length")}
        if seg.speed is not None:
            body["speed"] = _q(seg.speed, "speed")
        if seg.headwind:
            body["headwind"] = _q(seg.headwind, "speed")
    elif seg.kind == "payload_change":
        return {"payload_change": "drop_all" if seg.mass_change is None else _q(seg.mass_change, "mass")}
    elif seg.kind == "reserve":
        return {"reserve": {"energy_fraction": float(seg.energy_fraction)}}
    else:  # climb, descend
        body = {"to": _q(seg.to, "length"), "rate": _q(seg.rate, "speed")}
    if isinstance(body, dict) or seg.name or seg.altitude is not None or seg.temperature_offset is not None:
        body = body if isinstance(body, dict) else {"duration": body} if body != "max" else {"duration": "max"}
        if seg.name:
            body["name"] = seg.name
        if seg.altitude is not None and seg.kind in ("hover", "cruise"):
            body["altitude"] = _q(seg.altitude, "length")
        if seg.temperature_offset is not None:
            body["temperature_offset"] = f"{seg.temperature_offset:.10g} K"
    if seg.kind == "hover" and isinstance(body, dict) and body.get("duration") == "max" and len(body) == 1:
        body = "max"
    return {seg.kind: body}


def mission_doc(mission: Any) -> list[dict[str, Any]]:
    """A mission in its problem-file form."""
    return [_segment(s) for s in mission.segments]


def as_solved(problem: Any) -> dict[str, Any]:
    """``problem`` (a validated :class:`hybridopt.inputs.problem.Problem`) as a problem-file mapping, every default
    filled in: design bounds and initial values, branches, variants, parameter overrides, the design
    condition, the mission and the solver settings. Off-design cases, studies and the vertical takeoff/landing
    flag are not repeated: the source file (its SHA-256 is in the provenance) has them."""
    out: dict[str, Any] = {"name": problem.name, "architecture": problem.architecture, "units": problem.units,
                           "payload": _q(problem.payload, "mass"), "design": _design(problem),
                           "branches": {k: list(v) for k, v in problem.branch_spec.items()}}
    if problem.overrides:
        out["overrides"] = {k: _q(v, _dimension(problem, k)) for k, v in problem.overrides.items()}
    if problem.conditions:
        out["conditions"] = {k: (_q(v, "length") if k == "altitude" else f"{v:.10g} K")
                             for k, v in problem.conditions.items()}
    if problem.mission is not None:
        out["mission"] = mission_doc(problem.mission)
    if problem.mission_payload is not None:
        out["mission_payload"] = _q(problem.mission_payload, "mass")
    out["objective"] = problem.objective if _named(problem) else {
        "maximize" if problem.sense == "max" else "minimize": problem.objective}
    out["constraints"] = list(problem.constraint_text)
    if problem.variants:
        out["variants"] = dict(problem.variants)
    out["solver"] = {"multistart": problem.multistart}
    return out


def _named(problem: Any) -> bool:
    """Whether the objective is a named one with its own sense (``range``), not ``{maximize: expression}``."""
    from hybridopt.missions.mission import MISSION_OBJECTIVES

    named = {**problem.arch.OBJECTIVES, **(MISSION_OBJECTIVES if problem.mission is not None else {})}
    return problem.objective in named and named[problem.objective][0] == problem.sense


def _dimension(problem: Any, name: str) -> str:
    from hybridopt.inputs.checks import parameter_dimension

    return parameter_dimension(problem.params, name)
