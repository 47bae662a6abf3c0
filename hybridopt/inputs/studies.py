"""The semantic pass over a problem file, part 2: sweeps, Pareto fronts, missions and off-design cases.

A swept value is checked exactly like the same value given once (a design variable against its admissible
range, a parameter against its physical range, a payload as a positive mass), and a study above
:data:`hybridopt.components.limits.MAX_SWEEP_POINTS` points is refused unless confirmed before any value is generated.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from types import ModuleType
from typing import Any

from hybridopt.components import limits
from hybridopt.components.parameters import Parameters
from hybridopt.inputs import mission_checks
from hybridopt.inputs import sizes as sizes_mod
from hybridopt.inputs.axes import SPECIFIC_ENERGY
from hybridopt.inputs.axes import reader as specific_energy_reader
from hybridopt.inputs.checks import (
    Ctx,
    architecture_parameters,
    design_value,
    flag,
    parameter_dimension,
    parameter_value,
)
from hybridopt.inputs.conditions import CONDITION_PARAMETERS, SWEEP_NAMES
from hybridopt.inputs.conditions import parse as parse_conditions
from hybridopt.inputs.conditions import read_value as read_condition
from hybridopt.util.suggest import did_you_mean

CONFIRM = " (confirm a larger study with --allow-large-sweep)"
OFF_DESIGN_KEYS = ("name", "mission", "payload", "fuel_fraction", "objective", "sweep", "conditions",
                   "vertical_takeoff_landing")


def sweep_dimension(name: str, params: Parameters, arch: ModuleType) -> str | None:
    """Dimension of a sweepable name (payload, design variable or parameter), None if not sweepable."""
    if name == "payload":
        return "mass"
    if name in arch.DESIGN_VARIABLES:
        return arch.DESIGN_VARIABLES[name].dimension
    if name in params.names():
        return parameter_dimension(params, name)
    if name in SWEEP_NAMES:
        return "length" if name == "conditions.altitude" else "dimensionless"
    if name == SPECIFIC_ENERGY:
        return "specific_energy"
    return None


def point_cap(ctx: Ctx) -> int | None:
    """Most points a study may have (None: confirmed, no cap)."""
    return None if ctx.allow_large_sweep else limits.MAX_SWEEP_POINTS


def axis(ctx: Ctx, key: str, spec: Any, one: Callable[[str, Any], float]) -> list[float]:
    """Values of one sweep axis: a non-empty list, or ``{from, to, points}``; each read by ``one(key, value)``.

    The point count is checked before any value is generated; the end points of a ``from/to`` axis are
    checked (the admissible ranges are intervals, so every value between them is admissible too).
    """
    if isinstance(spec, list) and spec:
        sizes_mod.check(ctx, key, [len(spec)], what="values")
        return [one(f"{key}[{i}]", v) for i, v in enumerate(spec)]
    if isinstance(spec, Mapping) and set(spec) == {"from", "to", "points"}:
        n = ctx.integer(f"{key}.points", spec["points"], 2, point_cap(ctx), CONFIRM)
        a, b = one(f"{key}.from", spec["from"]), one(f"{key}.to", spec["to"])
        return [a + (b - a) * i / (n - 1) for i in range(n)]
    raise ctx.err(key, "must be a non-empty list of values or {from, to, points}")


def _check_size(ctx: Ctx, key: str, sizes: Sequence[int]) -> None:
    sizes_mod.check(ctx, key, sizes)


def sweep_reader(ctx: Ctx, key: str, name: str, params: Parameters, arch: ModuleType
                 ) -> Callable[[str, Any], float]:
    """How one value of a swept ``name`` is read and checked (the same rule as the value given once)."""
    if name == "payload":
        return lambda k, v: ctx.qty(k, v, "mass")
    if name in arch.DESIGN_VARIABLES:
        dv = arch.DESIGN_VARIABLES[name]
        return lambda k, v: design_value(ctx, k, name, dv, v)
    if name in SWEEP_NAMES:
        return lambda k, v: read_condition(ctx, k, SWEEP_NAMES[name], v, params)
    if name == SPECIFIC_ENERGY:
        return specific_energy_reader(ctx, params)
    if name in CONDITION_PARAMETERS:
        raise ctx.err(key, f"sweep the flight condition as conditions.{name}")
    if name in params.names():
        return lambda k, v: parameter_value(ctx, k, params, name, v)
    hint = did_you_mean(name, ["payload", *arch.DESIGN_VARIABLES, *SWEEP_NAMES, SPECIFIC_ENERGY, *params.names()])
    raise ctx.err(key, f"cannot sweep {name!r}; {hint}allowed: payload, {', '.join(arch.DESIGN_VARIABLES)}, "
                  f"{', '.join(SWEEP_NAMES)}, {SPECIFIC_ENERGY} or a parameter of the {arch.NAME} model: "
                  f"{', '.join(architecture_parameters(arch.NAME))}")


def sweep(ctx: Ctx, sec: Any, params: Parameters, arch: ModuleType, key: str = "sweep") -> dict[str, list[float]]:
    """The ``sweep`` section (``key`` "" for the command line's ``--set``): name -> SI values, full factorial."""
    if sec is None:
        return {}
    if not isinstance(sec, Mapping) or not sec:
        raise ctx.err(key, "must be a mapping name -> list of values or {from, to, points}")
    out: dict[str, list[float]] = {}
    for name, spec in sec.items():
        k = f"{key}.{name}" if key else str(name)
        out[str(name)] = axis(ctx, k, spec, sweep_reader(ctx, k, str(name), params, arch))
        _check_size(ctx, key or "sweep", [len(v) for v in out.values()])
    return out


def pareto(ctx: Ctx, par: Any, arch: ModuleType, has_sweep: bool) -> dict[str, Any]:
    """The ``pareto`` section: {versus, sense, points}."""
    if par is None:
        return {}
    if not isinstance(par, Mapping) or "versus" not in par:
        raise ctx.err("pareto", "must be a mapping {versus: quantity, sense: max|min, points: N}")
    ctx.known("pareto", par, ("versus", "sense", "points"))
    vs = par["versus"] if isinstance(par["versus"], list) else [par["versus"]]
    if not 1 <= len(vs) <= 2 or any(v != "payload" and (not isinstance(v, str) or v not in arch.QUANTITIES)
                                    for v in vs):
        raise ctx.err("pareto.versus", f"one or two of: payload, {', '.join(sorted(arch.QUANTITIES))}; "
                      f"got {par['versus']!r}")
    if par.get("sense", "max") not in ("max", "min"):
        raise ctx.err("pareto.sense", "must be max or min")
    n = ctx.integer("pareto.points", par.get("points", 50), 3, point_cap(ctx), CONFIRM)
    if has_sweep:
        raise ctx.err("pareto", "a problem has either a sweep or a pareto front, not both")
    return {"versus": par["versus"], "sense": par.get("sense"), "points": n}


def check_payload_on_board(ctx: Ctx, key: str, mission: Any, payloads: Sequence[float]) -> None:
    """Refuse a mission that drops more payload than it carries, at every payload it is flown with."""
    from hybridopt.missions.mission import payload_shortfall

    for payload in payloads:
        bad = payload_shortfall(mission, payload)
        if bad is not None:
            j, on_board = bad
            raise ctx.err(f"{key}[{j}].payload_change", f"drops more payload than is on board: {on_board:g} kg "
                          f"would be left with {payload:g} kg at takeoff; allowed: a drop of at most the payload "
                          "carried (or drop_all)")


def mission_payload(ctx: Ctx, data: Mapping[str, Any], mission: Any) -> float | None:
    """``mission_payload``: the design mission's takeoff payload, a mass >= 0 (0: a ferry flight)."""
    if "mission_payload" not in data:
        return None
    if mission is None:
        raise ctx.err("mission_payload", "only meaningful with a 'mission'")
    return ctx.qty("mission_payload", data["mission_payload"], "mass", positive=False)


def _off_sweep(ctx: Ctx, key: str, sec: Any) -> dict[str, list[float]]:
    sec = ctx.mapping(f"{key}.sweep", sec, "payload and/or fuel_fraction -> values")
    out: dict[str, list[float]] = {}
    for sk, sv in sec.items():
        if sk == "payload":
            out[sk] = axis(ctx, f"{key}.sweep.payload", sv, lambda k, v: ctx.qty(k, v, "mass", positive=False))
        elif sk == "fuel_fraction":
            out[sk] = axis(ctx, f"{key}.sweep.fuel_fraction", sv,
                           lambda k, v: ctx.value(k, v, "dimensionless", limits.FRACTION))
        else:
            raise ctx.err(f"{key}.sweep.{sk}", "unknown key; an off-design sweep varies payload and/or fuel_fraction")
        _check_size(ctx, f"{key}.sweep", [len(v) for v in out.values()])
    return out


def off_design_case(ctx: Ctx, i: int, od: Any, design_payload: float, params: Parameters,
                    vertical: bool = True) -> dict[str, Any]:
    """One off-design case: its mission, payload (>= 0; default the design payload), fuel fraction, objective."""
    from hybridopt.inputs.mission_parse import parse_mission
    from hybridopt.missions import mission as mission_mod

    key = f"off_design[{i}]"
    if not isinstance(od, Mapping) or "mission" not in od:
        raise ctx.err(key, "each off-design case is a mapping with at least a 'mission' list")
    unknown = set(od) - set(OFF_DESIGN_KEYS)
    if unknown:
        first = sorted(map(str, unknown))[0]
        raise ctx.err(key, f"unknown key(s) {sorted(map(str, unknown))}; {did_you_mean(first, OFF_DESIGN_KEYS)}"
                      f"allowed: {', '.join(OFF_DESIGN_KEYS)}")
    osweep = _off_sweep(ctx, key, od.get("sweep"))
    # every message names the case's own key (a bare cruise here is not the design mission's mission[0])
    m = parse_mission(od["mission"], lambda k, msg: ctx.err(f"{key}.{k}", msg),
                      lambda k, *a, **kw: ctx.qty(f"{key}.{k}", *a, **kw))
    if flag(ctx, od, "vertical_takeoff_landing", vertical, f"{key}."):
        m = replace(m, vertical=mission_mod.VERTICAL)
    o = od.get("objective", m.objectives[3] if len(m.objectives) > 3 else "mission_time")
    if o not in m.objectives:
        raise ctx.err(f"{key}.objective", f"allowed for this mission: {m.objectives}")
    ff = ctx.value(f"{key}.fuel_fraction", od.get("fuel_fraction", 1.0), "dimensionless", limits.FRACTION)
    payload = ctx.qty(f"{key}.payload", od["payload"], "mass", positive=False) if "payload" in od else None
    carried = osweep.get("payload") or [design_payload if payload is None else payload]
    check_payload_on_board(ctx, f"{key}.mission", m, carried)
    conds = parse_conditions(ctx, f"{key}.conditions", od["conditions"], params) if "conditions" in od else {}
    mission_checks.check(ctx, f"{key}.mission", m, params.replace(**conds) if conds else params, design_payload)
    return {"name": str(od.get("name", f"off-design {i + 1}")), "mission": m, "objective": o,
            "sense": mission_mod.MISSION_OBJECTIVES.get(o, ("max",))[0], "payload": payload,
            "fuel_fraction": ff, "sweep": osweep, "conditions": conds}


def off_design(ctx: Ctx, data: Mapping[str, Any], design_payload: float, params: Parameters,
               vertical: bool = True
               ) -> tuple[dict[str, Any], ...]:
    """The ``off_design`` list."""
    sec = data.get("off_design") or []
    if not isinstance(sec, list):
        raise ctx.err("off_design", "must be a list of off-design missions")
    return tuple(off_design_case(ctx, i, od, design_payload, params, vertical) for i, od in enumerate(sec))
