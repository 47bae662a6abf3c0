"""YAML problem files: the format, its validation (file, key path, line, what is allowed), its JSON Schema,
and the translation into NLP builds and solves.

The format is declared once, in :data:`SPEC`; validation, ``hybridopt schema`` and docs/problem-files.md
all follow it.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from hybridopt import units
from hybridopt.architectures import battery_electric as be
from hybridopt.parameters import DeSmidt2020, Parameters

PARAMETER_SETS: dict[str, Parameters] = {"DeSmidt2020": DeSmidt2020}
ARCHITECTURES = ("battery_electric",)
DRIVES = ("geared", "direct")
ROTOR_COUNTS = (4, 6, 8)
OBJECTIVE_NAMES = tuple(be.OBJECTIVES)
CONSTRAINT_QUANTITIES = {
    "range": "length", "hover_endurance": "time", "gross_mass": "mass", "empty_mass": "mass",
    "battery_mass": "mass", "cruise_speed": "speed", "gear_ratio": "dimensionless", "rotor_diameter": "length",
    "hover.motor_current": "current", "cruise.motor_current": "current", "hover.battery_power": "power",
    "cruise.battery_power": "power", "cruise.c_rate": "dimensionless", "hover.c_rate": "dimensionless",
    "cruise.tip_speed": "speed",
}
DESIGN_DIMENSIONS = {"battery_mass": "mass", "gear_ratio": "dimensionless", "cruise_speed": "speed"}
DEFAULT_BOUNDS = {"battery_mass": (1.0, 5000.0), "gear_ratio": (0.2, 1.0), "cruise_speed": (1.0, 100.0)}
DEFAULT_INITIAL = {"battery_mass": None, "gear_ratio": 0.25, "cruise_speed": 30.0}
TOP_KEYS = {
    "name": "a title for the study (string)",
    "architecture": f"one of {list(ARCHITECTURES)}",
    "parameters": f"parameter set name, one of {list(PARAMETER_SETS)} (default DeSmidt2020)",
    "overrides": "mapping of parameter name -> value with unit, e.g. {structural_fraction: 0.3}",
    "payload": "design payload, a mass such as '400 lb' (required)",
    "design": f"mapping of design variables {list(DESIGN_DIMENSIONS)} -> fixed value, 'free' or "
              "{min, max, initial}",
    "branches": "mapping {n_rotors: [4, 6, 8], drive: [geared, direct]}",
    "objective": f"one of {list(OBJECTIVE_NAMES)}, or {{maximize|minimize: quantity}}",
    "constraints": "list of strings 'quantity >= value unit', e.g. 'hover_endurance >= 10 min'",
    "variants": "mapping of model variants (MODEL_NOTES V1/V7/V6): induced_velocity_equation: derived|as_printed; "
                "cap_cruise_motor_torque: true|false; drag_area_mass_unit: kg|lb",
    "solver": "mapping {multistart: int >= 1, verbose: bool}",
    "output": "output folder (relative to the current directory), default out/<file stem>",
    "sweep": "mapping name -> list of values or {from, to, points}; names: payload, a design variable or a "
             "parameter; several names give the full factorial, the last one varies fastest",
}
VARIANT_KEYS = {"induced_velocity_equation": ("derived", "as_printed"), "cap_cruise_motor_torque": (True, False),
                "drag_area_mass_unit": ("kg", "lb")}
SOLVER_KEYS = {"multistart": "integer >= 1", "verbose": "true or false"}


class ProblemError(ValueError):
    """Bad input in a problem file: names the file, the key path and (where known) the line."""

    def __init__(self, file: str, key: str, message: str, line: int | None = None):
        self.file, self.key, self.line = file, key, line
        where = f"{file}" + (f", line {line}" if line else "")
        super().__init__(f"{where}: {key or '<top level>'}: {message}")


# YAML with line numbers --------------------------------------------------------------------------------
def _line_index(node: yaml.Node, prefix: str = "", out: dict[str, int] | None = None) -> dict[str, int]:
    out = {} if out is None else out
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            path = f"{prefix}.{k.value}" if prefix else str(k.value)
            out[path] = k.start_mark.line + 1
            _line_index(v, path, out)
    elif isinstance(node, yaml.SequenceNode):
        for i, v in enumerate(node.value):
            path = f"{prefix}[{i}]"
            out[path] = v.start_mark.line + 1
            _line_index(v, path, out)
    return out


@dataclass
class Problem:
    """A validated problem (SI values)."""

    name: str
    architecture: str
    params: Parameters
    payload: float
    design: dict[str, dict[str, Any]]  # name -> {"fixed": value} or {"min", "max", "initial"}
    n_rotors: tuple[int, ...] = (4,)
    drives: tuple[str, ...] = ("geared", "direct")
    objective: str = "range"
    sense: str = "max"
    constraints: tuple[tuple[str, str, float], ...] = ()
    constraint_text: tuple[str, ...] = ()
    induced_equation: str = "derived"
    cap_cruise_torque: bool = True
    drag_mass_in_lb: bool = False
    multistart: int = 1
    verbose: bool = False
    output: str = "out/problem"
    source: str = "<dict>"
    overrides: dict[str, float] = field(default_factory=dict)
    sweep: dict[str, list[float]] = field(default_factory=dict)

    def options(self) -> be.Options:
        """NLP build options of this problem."""
        return be.Options(objective=(self.objective, self.sense), constraints=self.constraints,
                          induced_equation=self.induced_equation, cap_cruise_torque=self.cap_cruise_torque,
                          drag_mass_in_lb=self.drag_mass_in_lb)

    def branches(self) -> list[be.Branch]:
        return be.branches(self.n_rotors, self.drives)

    def bounds(self, branch: be.Branch) -> dict[str, tuple[float, float]]:
        """SI bounds of the design variables for one branch (a fixed value is equal bounds)."""
        out = {}
        for name, spec in self.design.items():
            if name == "gear_ratio" and not branch.geared:
                continue
            if name == "cruise_speed" and not self.options().needs_cruise:
                continue
            out[name] = (spec["fixed"], spec["fixed"]) if "fixed" in spec else (spec["min"], spec["max"])
        return out

    def initial(self, branch: be.Branch) -> dict[str, float]:
        """SI initial guesses of the design variables."""
        g: dict[str, float] = {"payload_mass": self.payload}
        for name, spec in self.design.items():
            g[name] = spec.get("fixed", spec.get("initial"))
        if g.get("battery_mass") is None:
            g["battery_mass"] = max(1.2 * self.payload, 20.0)
        if not branch.geared:
            g["gear_ratio"] = 1.0
        return g


def load_problem(path: str | Path) -> Problem:
    """Read and validate a YAML problem file; raise :class:`ProblemError` on any bad input."""
    path = Path(path)
    fname = str(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise ProblemError(fname, "", f"cannot read the file ({e.strerror})") from None
    try:
        node = yaml.compose(text)
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ProblemError(fname, "", f"malformed YAML: {getattr(e, 'problem', e)}",
                           mark.line + 1 if mark else None) from None
    lines = _line_index(node) if node is not None else {}
    return problem_from_dict(data, source=fname, lines=lines, default_output=f"out/{path.stem}")


def problem_from_dict(data: Any, *, source: str = "<dict>", lines: Mapping[str, int] | None = None,
                      default_output: str = "out/problem") -> Problem:
    """Validate a problem given as a mapping (the YAML content); raise :class:`ProblemError`."""
    lines = lines or {}

    def err(key: str, msg: str) -> ProblemError:
        line = lines.get(key)
        if line is None and "." in key:
            line = lines.get(key.rsplit(".", 1)[0])
        return ProblemError(source, key, msg, line)

    if not isinstance(data, Mapping):
        raise err("", "the file must be a mapping of keys (see docs/problem-files.md)")
    for k in data:
        if k not in TOP_KEYS:
            raise err(str(k), f"unknown key; allowed keys: {', '.join(TOP_KEYS)}")

    def qty(key: str, value: Any, dim: str, positive: bool = True) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float | str):
            raise err(key, f"expected a {dim} with a unit (e.g. {_EXAMPLE[dim]}), got {value!r}")
        try:
            v = units.parse_quantity(value, dim)
        except units.UnitError as e:
            raise err(key, str(e)) from None
        if not math.isfinite(v) or (positive and v <= 0):
            raise err(key, f"must be a positive {dim}, got {value!r}")
        return v

    arch = data.get("architecture")
    if arch is None:
        raise err("architecture", f"missing; allowed: {list(ARCHITECTURES)}")
    if arch not in ARCHITECTURES:
        raise err("architecture", f"unknown architecture {arch!r}; allowed: {list(ARCHITECTURES)} "
                  "(ic_engine and series_hybrid arrive with their own issues)")
    pset = data.get("parameters", "DeSmidt2020")
    if pset not in PARAMETER_SETS:
        raise err("parameters", f"unknown parameter set {pset!r}; allowed: {list(PARAMETER_SETS)}")
    params = PARAMETER_SETS[pset]
    overrides: dict[str, float] = {}
    ov = data.get("overrides") or {}
    if not isinstance(ov, Mapping):
        raise err("overrides", "must be a mapping of parameter name -> value")
    for k, v in ov.items():
        key = f"overrides.{k}"
        if k not in params.names():
            raise err(key, f"unknown parameter; allowed: {', '.join(params.names())}")
        info = params.info(k)
        try:
            dim = units.dimension_of(info["unit"])
        except units.UnitError:
            dim = None
        if isinstance(v, str):
            try:
                val = units.parse_quantity(v, dim) if dim else float(v)
            except (units.UnitError, ValueError) as e:
                raise err(key, f"{e} (the parameter's unit is {info['unit']})") from None
        elif isinstance(v, int | float) and not isinstance(v, bool):
            val = float(v)
        else:
            raise err(key, f"expected a number or a quantity in {info['unit']}, got {v!r}")
        if not math.isfinite(val) or (val < 0 and k not in _SIGNED_PARAMETERS):
            raise err(key, f"must be a finite non-negative value, got {v!r}")
        if k in _FRACTION_PARAMETERS and not 0 < val <= 1:
            raise err(key, f"must be in (0, 1], got {v!r}")
        overrides[k] = val
    params = params.replace(**overrides) if overrides else params

    if "payload" not in data:
        raise err("payload", "missing; give the design payload as a mass, e.g. payload: 400 lb")
    payload = qty("payload", data["payload"], "mass", positive=False)
    if payload < 0:
        raise err("payload", "must not be negative")

    design: dict[str, dict[str, Any]] = {}
    dsec = data.get("design") or {}
    if not isinstance(dsec, Mapping):
        raise err("design", "must be a mapping of design variable -> value")
    for k in dsec:
        if k not in DESIGN_DIMENSIONS:
            raise err(f"design.{k}", f"unknown design variable; allowed: {list(DESIGN_DIMENSIONS)}")
    for name, dim in DESIGN_DIMENSIONS.items():
        key = f"design.{name}"
        spec = dsec.get(name, "free")
        lo, hi = DEFAULT_BOUNDS[name]
        if spec == "free" or spec is None:
            design[name] = {"min": lo, "max": hi, "initial": DEFAULT_INITIAL[name]}
        elif isinstance(spec, Mapping):
            for sk in spec:
                if sk not in ("min", "max", "initial"):
                    raise err(f"{key}.{sk}", "unknown key; allowed: min, max, initial")
            d = {"min": qty(f"{key}.min", spec["min"], dim) if "min" in spec else lo,
                 "max": qty(f"{key}.max", spec["max"], dim) if "max" in spec else hi,
                 "initial": qty(f"{key}.initial", spec["initial"], dim) if "initial" in spec else
                 DEFAULT_INITIAL[name]}
            if d["min"] >= d["max"]:
                raise err(key, f"min must be below max (got {spec.get('min')} .. {spec.get('max')})")
            if d["initial"] is not None and not d["min"] <= d["initial"] <= d["max"]:
                raise err(f"{key}.initial", "must lie between min and max")
            design[name] = d
        else:
            design[name] = {"fixed": qty(key, spec, dim)}
        if name == "gear_ratio":
            v = design[name].get("fixed", design[name].get("max"))
            if v is not None and v > 2.0:
                raise err(key, "a gear ratio (output/input speed) above 2 is outside the gear model (Eq 81)")

    br = data.get("branches") or {}
    if not isinstance(br, Mapping):
        raise err("branches", "must be a mapping {n_rotors: [...], drive: [...]}")
    for k in br:
        if k not in ("n_rotors", "drive"):
            raise err(f"branches.{k}", "unknown key; allowed: n_rotors, drive")
    nr = br.get("n_rotors", [4])
    nr = [nr] if isinstance(nr, int) else nr
    if not isinstance(nr, list) or not nr or any(isinstance(x, bool) or x not in ROTOR_COUNTS for x in nr):
        raise err("branches.n_rotors", f"must be one or a list of {list(ROTOR_COUNTS)}, got {nr!r}")
    drives = br.get("drive", list(DRIVES))
    drives = [drives] if isinstance(drives, str) else drives
    if not isinstance(drives, list) or not drives or any(d not in DRIVES for d in drives):
        raise err("branches.drive", f"must be one or a list of {list(DRIVES)}, got {drives!r}")
    if "fixed" in design["gear_ratio"]:
        if design["gear_ratio"]["fixed"] == 1.0:
            drives = ["direct"]
        elif "direct" in drives and "drive" not in br:
            drives = ["geared"]

    obj = data.get("objective", "range")
    if isinstance(obj, str):
        if obj not in be.OBJECTIVES:
            raise err("objective", f"unknown objective {obj!r}; allowed: {list(OBJECTIVE_NAMES)} or "
                      "{maximize|minimize: quantity}")
        objective, sense = obj, be.OBJECTIVES[obj][0]
    elif isinstance(obj, Mapping) and len(obj) == 1 and next(iter(obj)) in ("maximize", "minimize"):
        sense = "max" if next(iter(obj)) == "maximize" else "min"
        objective = next(iter(obj.values()))
        if objective not in CONSTRAINT_QUANTITIES:
            raise err("objective", f"unknown quantity {objective!r}; allowed: {sorted(CONSTRAINT_QUANTITIES)}")
    else:
        raise err("objective", f"must be one of {list(OBJECTIVE_NAMES)} or {{maximize|minimize: quantity}}")

    cons, ctext = [], []
    csec = data.get("constraints") or []
    if not isinstance(csec, list):
        raise err("constraints", "must be a list of strings such as 'hover_endurance >= 10 min'")
    for i, c in enumerate(csec):
        key = f"constraints[{i}]"
        m = re.match(r"^\s*([A-Za-z_.]+)\s*(>=|<=|==)\s*(.+?)\s*$", str(c)) if isinstance(c, str) else None
        if not m:
            raise err(key, f"cannot read {c!r}; write 'quantity >= value unit' (operators >=, <=, ==)")
        q, op, val = m.groups()
        if q not in CONSTRAINT_QUANTITIES:
            raise err(key, f"unknown quantity {q!r}; allowed: {sorted(CONSTRAINT_QUANTITIES)}")
        dim = CONSTRAINT_QUANTITIES[q]
        try:
            v = units.parse_quantity(val, dim) if dim != "dimensionless" else float(val)
        except (units.UnitError, ValueError) as e:
            raise err(key, str(e)) from None
        cons.append((q, op, v))
        ctext.append(str(c))

    var = data.get("variants") or {}
    if not isinstance(var, Mapping):
        raise err("variants", "must be a mapping")
    for k, v in var.items():
        if k not in VARIANT_KEYS:
            raise err(f"variants.{k}", f"unknown variant; allowed: {list(VARIANT_KEYS)}")
        if v not in VARIANT_KEYS[k] or isinstance(v, bool) != isinstance(VARIANT_KEYS[k][0], bool):
            raise err(f"variants.{k}", f"allowed values: {list(VARIANT_KEYS[k])}, got {v!r}")

    sol = data.get("solver") or {}
    if not isinstance(sol, Mapping):
        raise err("solver", "must be a mapping")
    for k in sol:
        if k not in SOLVER_KEYS:
            raise err(f"solver.{k}", f"unknown key; allowed: {list(SOLVER_KEYS)}")
    ms = sol.get("multistart", 1)
    if isinstance(ms, bool) or not isinstance(ms, int) or ms < 1:
        raise err("solver.multistart", f"must be an integer >= 1, got {ms!r}")
    verbose = sol.get("verbose", False)
    if not isinstance(verbose, bool):
        raise err("solver.verbose", f"must be true or false, got {verbose!r}")
    out = data.get("output", default_output)
    if not isinstance(out, str) or not out.strip():
        raise err("output", "must be a folder path")
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str):
        raise err("name", "must be a string")
    sweep = _sweep(data.get("sweep"), params, err, qty)

    return Problem(name=name, architecture=arch, params=params, payload=payload, design=design,
                   n_rotors=tuple(nr), drives=tuple(drives), objective=objective, sense=sense,
                   constraints=tuple(cons), constraint_text=tuple(ctext),
                   induced_equation=var.get("induced_velocity_equation", "derived"),
                   cap_cruise_torque=var.get("cap_cruise_motor_torque", True),
                   drag_mass_in_lb=var.get("drag_area_mass_unit", "kg") == "lb", multistart=ms, verbose=verbose,
                   output=out, source=source, overrides=overrides, sweep=sweep)


def sweep_dimension(name: str, params: Parameters) -> str | None:
    """Dimension of a sweepable name (payload, design variable or parameter), None if not sweepable."""
    if name == "payload":
        return "mass"
    if name in DESIGN_DIMENSIONS:
        return DESIGN_DIMENSIONS[name]
    if name in params.names():
        try:
            return units.dimension_of(params.info(name)["unit"])
        except units.UnitError:
            return "dimensionless"
    return None


def _sweep(sec: Any, params: Parameters, err: Any, qty: Any) -> dict[str, list[float]]:
    if sec is None:
        return {}
    if not isinstance(sec, Mapping) or not sec:
        raise err("sweep", "must be a mapping name -> list of values or {from, to, points}")
    out: dict[str, list[float]] = {}
    for name, spec in sec.items():
        key = f"sweep.{name}"
        dim = sweep_dimension(str(name), params)
        if dim is None:
            raise err(key, f"cannot sweep {name!r}; allowed: payload, {', '.join(DESIGN_DIMENSIONS)} or a "
                      "parameter name")

        def val(k: str, v: Any, dim: str = dim) -> float:
            if dim == "dimensionless" and isinstance(v, int | float) and not isinstance(v, bool):
                return float(v)
            return qty(k, v, dim, positive=False)

        if isinstance(spec, list) and spec:
            values = [val(f"{key}[{i}]", v) for i, v in enumerate(spec)]
        elif isinstance(spec, Mapping) and set(spec) == {"from", "to", "points"}:
            n = spec["points"]
            if isinstance(n, bool) or not isinstance(n, int) or n < 2:
                raise err(f"{key}.points", "must be an integer >= 2")
            a, b = val(f"{key}.from", spec["from"]), val(f"{key}.to", spec["to"])
            values = [a + (b - a) * i / (n - 1) for i in range(n)]
        else:
            raise err(key, "must be a non-empty list of values or {from, to, points}")
        if any(v <= 0 for v in values) and name != "payload":
            raise err(key, "swept values must be positive")
        out[str(name)] = values
    return out


_EXAMPLE = {"mass": "'400 lb'", "speed": "'60 kt'", "time": "'10 min'", "length": "'25 mi'",
            "dimensionless": "0.2", "power": "'50 kW'", "current": "'400 A'"}
_SIGNED_PARAMETERS = {"rotor_mass_p2", "rotor_mass_p3"}
_FRACTION_PARAMETERS = {"esc_efficiency", "gear_efficiency", "unit_ratio_efficiency", "throttle_hover"}


def json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the problem-file format, for editor completion and checking."""
    quantity = {"type": ["string", "number"], "description": "number with a unit, e.g. '400 lb'"}
    design_var = {"oneOf": [
        {"const": "free"}, quantity,
        {"type": "object", "additionalProperties": False,
         "properties": {"min": quantity, "max": quantity, "initial": quantity}}]}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "hybridopt problem file", "type": "object", "additionalProperties": False,
        "required": ["architecture", "payload"],
        "properties": {
            "name": {"type": "string", "description": TOP_KEYS["name"]},
            "architecture": {"enum": list(ARCHITECTURES), "description": TOP_KEYS["architecture"]},
            "parameters": {"enum": list(PARAMETER_SETS), "default": "DeSmidt2020"},
            "overrides": {"type": "object", "additionalProperties": False,
                          "properties": {n: {**quantity, "description": f"{DeSmidt2020.info(n)['doc']} "
                                             f"[{DeSmidt2020.info(n)['unit']}]"} for n in DeSmidt2020.names()}},
            "payload": {**quantity, "description": TOP_KEYS["payload"]},
            "design": {"type": "object", "additionalProperties": False,
                       "properties": {n: design_var for n in DESIGN_DIMENSIONS}},
            "branches": {"type": "object", "additionalProperties": False, "properties": {
                "n_rotors": {"oneOf": [{"enum": list(ROTOR_COUNTS)},
                                       {"type": "array", "items": {"enum": list(ROTOR_COUNTS)}, "minItems": 1}]},
                "drive": {"oneOf": [{"enum": list(DRIVES)},
                                    {"type": "array", "items": {"enum": list(DRIVES)}, "minItems": 1}]}}},
            "objective": {"oneOf": [
                {"enum": list(OBJECTIVE_NAMES)},
                {"type": "object", "maxProperties": 1, "minProperties": 1, "additionalProperties": False,
                 "properties": {"maximize": {"enum": sorted(CONSTRAINT_QUANTITIES)},
                                "minimize": {"enum": sorted(CONSTRAINT_QUANTITIES)}}}]},
            "constraints": {"type": "array", "items": {
                "type": "string", "pattern": r"^\s*[A-Za-z_.]+\s*(>=|<=|==)\s*.+$",
                "description": f"quantity op value; quantities: {sorted(CONSTRAINT_QUANTITIES)}"}},
            "variants": {"type": "object", "additionalProperties": False, "properties": {
                "induced_velocity_equation": {"enum": ["derived", "as_printed"]},
                "cap_cruise_motor_torque": {"type": "boolean"}, "drag_area_mass_unit": {"enum": ["kg", "lb"]}}},
            "solver": {"type": "object", "additionalProperties": False, "properties": {
                "multistart": {"type": "integer", "minimum": 1}, "verbose": {"type": "boolean"}}},
            "output": {"type": "string", "description": TOP_KEYS["output"]},
            "sweep": {"type": "object", "description": TOP_KEYS["sweep"], "additionalProperties": {"oneOf": [
                {"type": "array", "items": quantity, "minItems": 1},
                {"type": "object", "required": ["from", "to", "points"], "additionalProperties": False,
                 "properties": {"from": quantity, "to": quantity, "points": {"type": "integer", "minimum": 2}}}]}},
        },
    }
