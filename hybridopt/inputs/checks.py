"""The semantic pass over a problem file, part 1: the error type, value checks and the plain sections.

Every check names the key path, the line (where the file has one) and what is allowed; the admissible
ranges come from :mod:`hybridopt.components.limits` (quantities, design variables) and the parameter metadata
(:meth:`hybridopt.components.parameters.Parameters.range`). Studies, missions and off-design cases are in
:mod:`hybridopt.inputs.studies`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any

from hybridopt.components import limits
from hybridopt.components.limits import Range
from hybridopt.components.parameters import Parameters
from hybridopt.util import expressions, quantities, units
from hybridopt.util.suggest import did_you_mean

EXAMPLE = {"mass": "'400 lb'", "speed": "'60 kt'", "time": "'10 min'", "length": "'25 mi'",
           "dimensionless": "0.2", "power": "'50 kW'", "current": "'400 A'", "angular_speed": "'5000 rpm'"}
DEFAULT_MULTISTART = 2
SOLVER_KEYS = {"multistart": f"integer in [1, {limits.MAX_MULTISTART}]", "verbose": "true or false"}


class ProblemError(ValueError):
    """Bad input in a problem file: names the file, the key path and (where known) the line."""

    def __init__(self, file: str, key: str, message: str, line: int | None = None):
        self.file, self.key, self.line, self.message = file, key, line, message
        where = f"{file}" + (f", line {line}" if line else "")
        super().__init__(f"{where}: {key or '<top level>'}: {message}")


def _plain_float(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def _parent(key: str) -> str:
    cut = max(key.rfind("."), key.rfind("["))
    return key[:cut] if cut > 0 else ""


@dataclass
class Ctx:
    """What every check needs: where the input came from, its line index and the study-size confirmation."""

    source: str = "<dict>"
    lines: Mapping[str, int] = field(default_factory=dict)
    allow_large_sweep: bool = False

    def err(self, key: str, msg: str) -> ProblemError:
        """A :class:`ProblemError` at ``key``, with the line of the key or of its nearest parent."""
        k = key
        while k and k not in self.lines:
            k = _parent(k)
        return ProblemError(self.source, key, msg, self.lines.get(k) if k else None)

    def number(self, key: str, value: Any, dim: str | None, unit: str | None = None, what: str = "") -> float:
        """SI value of a quantity string of dimension ``dim`` (None or ``dimensionless``: a plain number may
        be given); unchecked against a range.

        A bare number for a dimensional quantity is refused (``cruise: 20`` would be 20 m, ``hover: 5`` 5 s):
        the error names the quantity, its dimension and an example in ``unit`` (default a usual unit of the
        dimension). Only 0, the same in every unit, may be written bare.
        """
        if isinstance(value, bool) or not isinstance(value, int | float | str):
            with_unit = " with a unit" if dim and dim != "dimensionless" else ""
            example = EXAMPLE.get(dim or "dimensionless", "a number, or '<number> <unit>'")
            raise self.err(key, f"expected a {dim or 'number'}{with_unit} (e.g. {example}), got {value!r}")
        # a fit coefficient's unit may have no dimension name (units.dimension_name gives "kg^a m^b ..."):
        # a quantity string is then read without a dimension check
        checked = None if dim is None or dim.startswith("kg^") else dim
        try:
            # a plain number, also as a string (the command line's --set gives only strings)
            v = _plain_float(value) if isinstance(value, str) else float(value)
            if v is not None and v != 0 and math.isfinite(v) and checked != "dimensionless" and dim is not None:
                raise self.err(key, units.needs_unit_message(what or key, dim, v, unit))
            v = units.parse_quantity(value, checked) if v is None else v
        except units.UnitError as e:
            raise self.err(key, str(e)) from None
        except OverflowError:  # an integer literal too large for a float
            v = math.inf
        return v  # may be inf or nan: check() refuses those, naming the allowed range

    def check(self, key: str, v: float, rng: Range, given: Any, unit: str = "", note: str = "") -> float:
        """``v`` if it lies in ``rng`` (SI, shown in ``unit``); else an error saying what is allowed."""
        if v in rng:
            return v
        allowed = rng.text(unit)
        what = ("must be a finite number in" if not math.isfinite(v) else
                "must not be negative: allowed" if v < 0 <= rng.lo else "must be in")
        raise self.err(key, f"{what} {allowed}, got {given!r}{note}")

    def value(self, key: str, value: Any, dim: str, rng: Range, note: str = "", unit: str | None = None) -> float:
        """A number or quantity read and checked against ``rng`` (SI; shown in ``unit``, default the SI unit)."""
        unit = limits.UNITS_SI.get(dim, "") if unit is None else unit
        return self.check(key, self.number(key, value, dim), rng, value, unit, note)

    def qty(self, key: str, value: Any, dim: str, positive: bool = True) -> float:
        """A quantity of ``dim``: positive (or non-negative) and below the dimension's cap."""
        return self.value(key, value, dim, limits.quantity_range(dim, zero_ok=not positive))

    def integer(self, key: str, value: Any, lo: int, hi: int | None, confirm: str = "") -> int:
        """An integer in [lo, hi] (``hi`` None: no cap); ``confirm`` explains how to go above the cap."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.err(key, f"must be an integer >= {lo}, got {value!r}")
        if value < lo or (hi is not None and value > hi):
            raise self.err(key, f"must be an integer in [{lo}, {hi}]{confirm}, got {value!r}" if hi is not None
                           else f"must be an integer >= {lo}, got {value!r}")
        return value

    def mapping(self, key: str, value: Any, what: str) -> Mapping[Any, Any]:
        """``value`` if a mapping (None: empty); else an error."""
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            raise self.err(key, f"must be a mapping of {what}")
        return value

    def known(self, key: str, given: Mapping[Any, Any] | Any, allowed: Any) -> None:
        """Refuse keys of ``given`` not in ``allowed``."""
        for k in given:
            if k not in allowed:
                raise self.err(f"{key}.{k}" if key else str(k),
                               f"unknown key; {did_you_mean(k, allowed)}allowed: {', '.join(map(str, allowed))}")


# parameters ----------------------------------------------------------------------------------------------
def parameter_dimension(params: Parameters, name: str) -> str:
    """Dimension of a parameter's unit (``dimensionless`` for fit units that are not physical)."""
    try:
        return units.dimension_of(params.info(name)["unit"])
    except units.UnitError:
        return "dimensionless"


def parameter_value(ctx: Ctx, key: str, params: Parameters, name: str, value: Any) -> float:
    """An override or swept value of parameter ``name``, checked against its physical range."""
    unit = params.info(name)["unit"]
    v = ctx.number(key, value, parameter_dimension(params, name), params.info(name)["user_unit"])
    if isinstance(value, str) and _plain_float(value) is None:
        # a parameter is stored in its declared unit (SI, or a fit's own unit such as g or g/in^2): a
        # quantity string, read as SI, is expressed in that unit ('5.747 g' is esc_mass_offset 5.747)
        v /= units.parse_unit(unit)[0]
    return ctx.check(key, v, params.range(name), value, "" if unit == "-" else unit)


def overrides(ctx: Ctx, data: Mapping[str, Any], params: Parameters, architecture: str | None = None
              ) -> dict[str, float]:
    """The ``overrides`` section: parameter name -> SI value, each in its physical range. An unknown name is
    answered with the closest names and the parameters ``architecture``'s model uses (all without one)."""
    sec = ctx.mapping("overrides", data.get("overrides"), "parameter name -> value")
    out: dict[str, float] = {}
    for k, v in sec.items():
        if k not in params.names():
            used = architecture_parameters(architecture) if architecture else tuple(params.names())
            hint = did_you_mean(k, used) or did_you_mean(k, params.names())
            of = f"the parameters of the {architecture} model" if architecture else "the parameters"
            raise ctx.err(f"overrides.{k}", f"unknown parameter; {hint}allowed: {of}: {', '.join(used)}")
        out[k] = parameter_value(ctx, f"overrides.{k}", params, k, v)
    lo, hi = out.get("stage_ratio_min", params.stage_ratio_min), out.get("stage_ratio_max", params.stage_ratio_max)
    if lo >= hi:
        raise ctx.err("overrides.stage_ratio_min" if "stage_ratio_min" in out else "overrides.stage_ratio_max",
                      f"stage_ratio_min must be below stage_ratio_max (got {lo:g} >= {hi:g})")
    return out


BATTERY_KEYS = {"specific_energy": "pack-level specific energy, e.g. '250 Wh/kg' (instead of cell data)"}


def battery(ctx: Ctx, data: Mapping[str, Any], params: Parameters, overrides_: dict[str, float]
            ) -> tuple[Parameters, dict[str, float]]:
    """The ``battery`` section: a battery given by its pack-level specific energy instead of cell data. The
    equivalent cell (:func:`hybridopt.components.battery.with_specific_energy`) replaces
    ``cell_capacity``, which is then recorded with the overrides; giving both is refused."""
    sec = ctx.mapping("battery", data.get("battery"), "battery key -> value")
    ctx.known("battery", sec, BATTERY_KEYS)
    if "specific_energy" not in sec:
        return params, overrides_
    if "cell_capacity" in overrides_:
        raise ctx.err("battery.specific_energy", "give either battery.specific_energy or overrides.cell_capacity, "
                      "not both (the specific energy sets the cell capacity)")
    e = ctx.qty("battery.specific_energy", sec["specific_energy"], "specific_energy")
    from hybridopt.components.battery import with_specific_energy

    derived = with_specific_energy(params, e)
    ctx.check("battery.specific_energy", derived.cell_capacity, params.range("cell_capacity"), sec["specific_energy"],
              "C", " (as the cell capacity it gives, see docs/problem-files.md#battery)")
    return derived, {**overrides_, "cell_capacity": derived.cell_capacity}


# design variables ----------------------------------------------------------------------------------------
def design_value(ctx: Ctx, key: str, name: str, dv: Any, value: Any) -> float:
    """A fixed value, bound, initial value or swept value of design variable ``name``, in its admissible range."""
    note = " (a gear ratio above 2 is outside the gear model, Eq 81)" if "ratio" in name else ""
    return ctx.value(key, value, dv.dimension, limits.design_range(name, dv.dimension), note)


def _design_one(ctx: Ctx, name: str, dv: Any, spec: Any) -> dict[str, Any]:
    key = f"design.{name}"
    if spec == "free" or spec is None:
        return {"min": dv.lb, "max": dv.ub, "initial": dv.initial}
    if not isinstance(spec, Mapping):
        return {"fixed": design_value(ctx, key, name, dv, spec)}
    ctx.known(key, spec, ("min", "max", "initial"))
    d = {"min": design_value(ctx, f"{key}.min", name, dv, spec["min"]) if "min" in spec else dv.lb,
         "max": design_value(ctx, f"{key}.max", name, dv, spec["max"]) if "max" in spec else dv.ub,
         "initial": design_value(ctx, f"{key}.initial", name, dv, spec["initial"]) if "initial" in spec
         else dv.initial}
    if d["min"] >= d["max"]:
        raise ctx.err(key, f"min must be below max (got {spec.get('min', d['min'])} .. {spec.get('max', d['max'])})")
    if d["initial"] is not None and not d["min"] <= d["initial"] <= d["max"]:
        raise ctx.err(f"{key}.initial", "must lie between min and max")
    return d


def design(ctx: Ctx, data: Mapping[str, Any], A: ModuleType) -> dict[str, dict[str, Any]]:
    """The ``design`` section: every design variable fixed, or free with bounds and an initial value (SI)."""
    sec = ctx.mapping("design", data.get("design"), "design variable -> value")
    for k in sec:
        if k not in A.DESIGN_VARIABLES:
            raise ctx.err(f"design.{k}", f"unknown design variable; {did_you_mean(k, A.DESIGN_VARIABLES)}allowed: "
                          f"{list(A.DESIGN_VARIABLES)}")
    return {name: _design_one(ctx, name, dv, sec.get(name, "free")) for name, dv in A.DESIGN_VARIABLES.items()}


def branches(ctx: Ctx, data: Mapping[str, Any], A: ModuleType, design_: Mapping[str, Any]
             ) -> dict[str, tuple[Any, ...]]:
    """The ``branches`` section: each branch key one or a list of its allowed values."""
    sec = ctx.mapping("branches", data.get("branches"), f"branch key -> values, keys {list(A.BRANCH_KEYS)}")
    ctx.known("branches", sec, A.BRANCH_KEYS)
    spec: dict[str, tuple[Any, ...]] = {}
    for k, (allowed, default) in A.BRANCH_KEYS.items():
        v = sec.get(k, list(default))
        v = v if isinstance(v, list) else [v]
        if not v or any(isinstance(x, bool) or x not in allowed for x in v):
            raise ctx.err(f"branches.{k}", f"must be one or a list of {list(allowed)}, got {sec.get(k)!r}")
        spec[k] = tuple(v)
    return A.adjust_branches(spec, design_, explicit=set(sec))


# objective, constraints, variants, solver ----------------------------------------------------------------
def objective(ctx: Ctx, data: Mapping[str, Any], A: ModuleType, mission: Any) -> tuple[str, str]:
    """The ``objective``: (name, sense); a mission widens the named objectives to its free quantities."""
    named = A.OBJECTIVES
    if mission:  # the mission module only where there is one (a solve without imports none of it)
        from hybridopt.missions.mission import MISSION_OBJECTIVES

        named = {**A.OBJECTIVES, **MISSION_OBJECTIVES}
    allowed = ([o for o in named if o in mission.objectives or o in A.OBJECTIVES and o != "range"]
               if mission else list(A.OBJECTIVES))
    default = next(iter(A.OBJECTIVES))
    if mission:
        default = next((o for o in ("range", "radius", "hover_time") if o in mission.objectives), "gross_mass")
    obj = data.get("objective", default)
    if isinstance(obj, str):
        if obj not in allowed:
            raise ctx.err("objective", f"unknown objective {obj!r}; {did_you_mean(obj, allowed)}allowed: {allowed} or "
                          "{maximize|minimize: quantity}")
        return obj, named[obj][0]
    if isinstance(obj, Mapping) and len(obj) == 1 and next(iter(obj)) in ("maximize", "minimize"):
        quantity = next(iter(obj.values()))
        sense = "max" if next(iter(obj)) == "maximize" else "min"
        names = expression_quantities(A, mission)
        if isinstance(quantity, str) and not expressions.is_plain_name(quantity):
            try:
                return expressions.parse(quantity, names).text, sense
            except expressions.ExpressionError as e:
                raise ctx.err(f"objective.{next(iter(obj))}", str(e)) from None
        if not isinstance(quantity, str) or quantity not in names:
            raise ctx.err("objective", f"unknown quantity {quantity!r}; {did_you_mean(quantity, names)}allowed: "
                          f"{sorted(names)} or an expression of them such as 'range / gross_mass'")
        return quantity, sense
    raise ctx.err("objective", f"must be one of {list(A.OBJECTIVES)} or {{maximize|minimize: quantity or expression}}")


def expression_quantities(A: ModuleType, mission: Any = None) -> dict[str, str]:
    """name -> dimension of what constraints and objectives may use: the architecture's quantities, the
    payload and, with a mission, its quantities (``mission_time``, ``fuel_used``, ``radius``, ...)."""
    extra = ["payload_mass"]
    if mission is not None:
        from hybridopt.missions.mission import MISSION_OBJECTIVES

        extra += MISSION_OBJECTIVES
    names = {**quantities.dimensions_of(extra), **A.QUANTITIES}
    if mission is not None:
        # a mission has no canned range cruise (cruise.*, cruise_speed) and no range / radius / hover_time
        # without a segment that frees it: naming one would only fail (KeyError) when the NLP is built
        absent = set(MISSION_OBJECTIVES) - set(mission.objectives) - set(A.DESIGN_VARIABLES)
        names = {k: v for k, v in names.items()
                 if k not in absent and not k.startswith("cruise.") and k != "cruise_speed"}
    return names


#: the mission segment that gives a mission each of its free quantities
_FREED_BY = {"range": "a 'cruise: {distance: max}' segment", "radius": "a 'cruise: {distance: radius}' segment",
             "hover_time": "a 'hover: max' segment"}


def _mission_lacks(name: str, mission: Any) -> str:
    """Why a mission does not have quantity ``name`` ('' when that is not the reason)."""
    if mission is None:
        return ""
    if name in _FREED_BY:
        return f"this mission has no {name}: that needs {_FREED_BY[name]}; "
    if name.startswith("cruise.") or name == "cruise_speed":
        return "a mission has no single cruise (cruise.* and cruise_speed are the report's canned range problem's); "
    return ""


def constraints(ctx: Ctx, data: Mapping[str, Any], A: ModuleType, mission: Any = None
                ) -> tuple[list[tuple[str, str, float]], list[str]]:
    """The ``constraints`` list: (quantity or expression text, op, SI value) and the texts as given.

    Each is ``'Q op value unit'`` where Q is a quantity or an expression of quantities
    (:mod:`hybridopt.util.expressions`); the bound's unit must match Q's dimension.
    """
    sec = data.get("constraints") or []
    if not isinstance(sec, list):
        raise ctx.err("constraints", "must be a list of strings such as 'hover_endurance >= 10 min'")
    names = expression_quantities(A, mission)
    cons, text = [], []
    for i, c in enumerate(sec):
        key = f"constraints[{i}]"
        if not isinstance(c, str):
            raise ctx.err(key, f"cannot read {c!r}; write 'quantity >= value unit' (operators >=, <=, ==)")
        try:
            left, op, val = expressions.split_constraint(c)
            if expressions.is_plain_name(left) and left not in names:
                raise ctx.err(key, f"unknown quantity {left!r}; {_mission_lacks(left, mission)}"
                              f"{did_you_mean(left, names)}allowed: {sorted(names)} or an expression of them")
            expr = expressions.parse(left, names)
            v = expressions.bound_value(expr, val)
        except expressions.ExpressionError as e:
            raise ctx.err(key, str(e)) from None
        except units.UnitError as e:
            raise ctx.err(key, str(e)) from None
        dim = expr.dimension_name
        c_max = limits.cap(dim)
        cons.append((expr.text, op, ctx.check(key, v, Range(-c_max, c_max), val, limits.UNITS_SI.get(dim, ""))))
        text.append(c)
    return cons, text


def variants(ctx: Ctx, data: Mapping[str, Any], A: ModuleType) -> dict[str, Any]:
    """The ``variants`` section: model variant key -> one of its allowed values."""
    sec = ctx.mapping("variants", data.get("variants"), "variant -> value")
    for k, v in sec.items():
        if k not in A.VARIANTS:
            raise ctx.err(f"variants.{k}", f"unknown variant; {did_you_mean(k, A.VARIANTS)}allowed: {list(A.VARIANTS)}")
        if v not in A.VARIANTS[k] or isinstance(v, bool) != isinstance(A.VARIANTS[k][0], bool):
            raise ctx.err(f"variants.{k}", f"allowed values: {list(A.VARIANTS[k])}, got {v!r}")
    return dict(sec)


def solver(ctx: Ctx, data: Mapping[str, Any]) -> tuple[int, bool]:
    """The ``solver`` section: (multistart, verbose)."""
    sec = ctx.mapping("solver", data.get("solver"), f"{list(SOLVER_KEYS)}")
    ctx.known("solver", sec, SOLVER_KEYS)
    # two starts by default: the hover-sizing start and one redrawn; the campaign of results/reliability.md
    # found one start missing a better optimum (by > 0.1 %) in 2 of 166 sampled successes, a second finds both
    ms = ctx.integer("solver.multistart", sec.get("multistart", DEFAULT_MULTISTART), 1, limits.MAX_MULTISTART)
    verbose = sec.get("verbose", False)
    if not isinstance(verbose, bool):
        raise ctx.err("solver.verbose", f"must be true or false, got {verbose!r}")
    return ms, verbose


def flag(ctx: Ctx, data: Mapping[str, Any], key: str, default: bool, prefix: str = "") -> bool:
    """A true/false key (``prefix``: the key path of the mapping holding it)."""
    v = data.get(key, default)
    if not isinstance(v, bool):
        raise ctx.err(f"{prefix}{key}", f"must be true or false, got {v!r}")
    return v


def text_key(ctx: Ctx, data: Mapping[str, Any], key: str, default: str, what: str) -> str:
    """A non-empty string key (``name``, ``output``)."""
    v = data.get(key, default)
    if not isinstance(v, str) or not v.strip() or "\x00" in v:
        raise ctx.err(key, f"must be {what}, got {v!r}")
    return v


def variant_quantities(ctx: Ctx, A: ModuleType, variants_: Mapping[str, Any], objective_: str,
                       cons: list[tuple[str, str, float]], design_: Mapping[str, Mapping[str, Any]]) -> None:
    """A quantity that a chosen variant takes out of the NLP (the IC engine's per-node speed schedule has no
    single cruise_speed) may not be constrained, optimised or given a design value."""
    for variant, by_value in A.VARIANT_REMOVES.items():
        gone = by_value.get(variants_.get(variant, A.VARIANTS[variant][0]), ())
        why = f"not available with variants.{variant}: {variants_.get(variant)}"
        for i, (q, _, _) in enumerate(cons):
            for name in set(_names_in(q)) & set(gone):
                raise ctx.err(f"constraints[{i}]", f"{name} is {why}")
        for name in set(_names_in(objective_)) & set(gone):
            raise ctx.err("objective", f"{name} is {why}")
        for name in gone:
            spec = design_.get(name, {})
            if "fixed" in spec:
                raise ctx.err(f"design.{name}", f"a fixed {name} is {why}")


def _names_in(text: str) -> tuple[str, ...]:
    """The quantity names of a quantity or expression text (already checked)."""
    if expressions.is_plain_name(text):
        return (text,)
    try:
        return expressions.parse(text, quantities.AllNames()).names
    except expressions.ExpressionError:
        return ()


@functools.cache
def architecture_parameters(architecture: str) -> tuple[str, ...]:
    """The model parameters some NLP of ``architecture`` depends on (every branch it allows, default options),
    in the parameter set's order: the overrides that change its answers."""
    from dataclasses import replace

    import casadi as ca

    from hybridopt import architectures
    from hybridopt.components.parameters import DeSmidt2020

    A = architectures.get(architecture)
    used: set[str] = set()
    for br in A.branches({k: tuple(v[0]) for k, v in A.BRANCH_KEYS.items()}):
        # with the rotor limits posed (a problem with conditions), so their parameters count as used
        opts = replace(A.make_options(next(iter(A.OBJECTIVES)), None, (), {}), rotor_limits=True)
        solver = A.build(br, opts, DeSmidt2020)
        nlp = solver.nlp
        exprs = ca.vertcat(ca.SX(nlp.objective), *nlp._g, *[ca.SX(b) for b in nlp.param_bounds.values()])
        used |= {str(s) for s in ca.symvar(exprs)}
    # set under conditions:, never as overrides
    from hybridopt.inputs.conditions import CONDITION_PARAMETERS

    return tuple(n for n in DeSmidt2020.names() if n in used and n not in CONDITION_PARAMETERS)
