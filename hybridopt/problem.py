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
from types import ModuleType
from typing import Any

import yaml

from hybridopt import architectures, units
from hybridopt.parameters import DeSmidt2020, Parameters

PARAMETER_SETS: dict[str, Parameters] = {"DeSmidt2020": DeSmidt2020}
TOP_KEYS = {
    "name": "a title for the study (string)",
    "architecture": "the propulsion architecture (see docs/problem-files.md)",
    "parameters": f"parameter set name, one of {list(PARAMETER_SETS)} (default DeSmidt2020)",
    "overrides": "mapping of parameter name -> value with unit, e.g. {structural_fraction: 0.3}",
    "payload": "design payload, a mass such as '400 lb' (required)",
    "design": "mapping of design variables -> fixed value, 'free' or {min, max, initial}",
    "branches": "mapping of discrete choices, e.g. {n_rotors: [4, 6, 8], drive: [geared, direct]}",
    "objective": "a named objective, or {maximize|minimize: quantity}",
    "constraints": "list of strings 'quantity >= value unit', e.g. 'hover_endurance >= 10 min'",
    "variants": "mapping of model variants (MODEL_NOTES V1-V8) of the architecture",
    "solver": "mapping {multistart: int >= 1, verbose: bool}",
    "output": "output folder (relative to the current directory), default out/<file stem>",
    "sweep": "mapping name -> list of values or {from, to, points}; names: payload, a design variable or a "
             "parameter; several names give the full factorial, the last one varies fastest",
    "pareto": "mapping {versus: quantity or payload, sense: max|min, points: int >= 3}: the Pareto front of the "
              "objective against a second quantity (epsilon constraint)",
    "mission": "the design mission: a list of segments (hover, cruise, payload_change, reserve), see "
               "docs/problem-files.md",
    "mission_payload": "payload at takeoff on the design mission (default: the design payload)",
    "off_design": "list of off-design missions flown by the frozen design: {name, mission, payload, "
                  "fuel_fraction, objective}",
}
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
    branch_spec: dict[str, tuple[Any, ...]] = field(default_factory=dict)
    objective: str = "range"
    sense: str = "max"
    constraints: tuple[tuple[str, str, float], ...] = ()
    constraint_text: tuple[str, ...] = ()
    variants: dict[str, Any] = field(default_factory=dict)
    multistart: int = 1
    verbose: bool = False
    output: str = "out/problem"
    source: str = "<dict>"
    overrides: dict[str, float] = field(default_factory=dict)
    sweep: dict[str, list[float]] = field(default_factory=dict)
    pareto: dict[str, Any] = field(default_factory=dict)
    mission: Any = None  # hybridopt.mission.Mission
    mission_payload: float | None = None
    off_design: tuple[dict[str, Any], ...] = ()

    @property
    def arch(self) -> ModuleType:
        """The architecture module."""
        return architectures.get(self.architecture)

    def options(self, objective: str | None = None, sense: str | None = None, constraints: bool = True) -> Any:
        """NLP build options of this problem (optionally with another objective and without constraints)."""
        return self.arch.make_options(objective or self.objective, sense if objective else (sense or self.sense),
                                      self.constraints if constraints else (), self.variants)

    def branches(self) -> list[Any]:
        return self.arch.branches(self.branch_spec)

    def bounds(self, branch: Any) -> dict[str, tuple[float, float]]:
        """SI bounds of the branch's design variables (a fixed value is equal bounds)."""
        return {name: (spec["fixed"], spec["fixed"]) if "fixed" in spec else (spec["min"], spec["max"])
                for name, spec in self.design.items() if name not in branch.inactive}

    def initial(self, branch: Any) -> dict[str, float]:
        """SI initial guesses of the branch's design variables (and the payload)."""
        g: dict[str, float] = {"payload_mass": self.payload}
        for name, spec in self.design.items():
            if name not in branch.inactive:
                v = spec.get("fixed", spec.get("initial"))
                g[name] = v if v is not None else self.arch.default_initial(name, self.payload)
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
        raise err("architecture", f"missing; allowed: {architectures.names()}")
    if arch not in architectures.names():
        raise err("architecture", f"unknown architecture {arch!r}; allowed: {architectures.names()}")
    A = architectures.get(arch)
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
        if k not in A.DESIGN_VARIABLES:
            raise err(f"design.{k}", f"unknown design variable; allowed: {list(A.DESIGN_VARIABLES)}")
    for name, dv in A.DESIGN_VARIABLES.items():
        key = f"design.{name}"
        spec = dsec.get(name, "free")
        dim, lo, hi = dv.dimension, dv.lb, dv.ub

        def dq(k: str, v: Any, dim: str = dim, zero_ok: bool = lo <= 0) -> float:
            # zero is a valid value of a variable whose default range starts at 0 (a fraction, a duration)
            if dim == "dimensionless" and isinstance(v, int | float) and not isinstance(v, bool):
                if not math.isfinite(v) or v < 0 or (v == 0 and not zero_ok):
                    raise err(k, f"must be a {'non-negative' if zero_ok else 'positive'} number, got {v!r}")
                return float(v)
            x = qty(k, v, dim, positive=not zero_ok)
            if x < 0:
                raise err(k, f"must not be negative, got {v!r}")
            return x

        if spec == "free" or spec is None:
            design[name] = {"min": lo, "max": hi, "initial": dv.initial}
        elif isinstance(spec, Mapping):
            for sk in spec:
                if sk not in ("min", "max", "initial"):
                    raise err(f"{key}.{sk}", "unknown key; allowed: min, max, initial")
            d = {"min": dq(f"{key}.min", spec["min"]) if "min" in spec else lo,
                 "max": dq(f"{key}.max", spec["max"]) if "max" in spec else hi,
                 "initial": dq(f"{key}.initial", spec["initial"]) if "initial" in spec else dv.initial}
            if d["min"] >= d["max"]:
                raise err(key, f"min must be below max (got {spec.get('min')} .. {spec.get('max')})")
            if d["initial"] is not None and not d["min"] <= d["initial"] <= d["max"]:
                raise err(f"{key}.initial", "must lie between min and max")
            design[name] = d
        else:
            design[name] = {"fixed": dq(key, spec)}
        limit = getattr(dv, "hard_max", None) or (2.0 if "ratio" in name else None)
        v = design[name].get("fixed", design[name].get("max"))
        if limit is not None and v is not None and v > limit:
            raise err(key, f"a gear ratio (output/input speed) above {limit:g} is outside the gear model (Eq 81)")

    br = data.get("branches") or {}
    if not isinstance(br, Mapping):
        raise err("branches", f"must be a mapping with keys {list(A.BRANCH_KEYS)}")
    branch_spec: dict[str, tuple[Any, ...]] = {}
    for k in br:
        if k not in A.BRANCH_KEYS:
            raise err(f"branches.{k}", f"unknown key; allowed: {', '.join(A.BRANCH_KEYS)}")
    for k, (allowed, default) in A.BRANCH_KEYS.items():
        v = br.get(k, list(default))
        v = v if isinstance(v, list) else [v]
        if not v or any(isinstance(x, bool) or x not in allowed for x in v):
            raise err(f"branches.{k}", f"must be one or a list of {list(allowed)}, got {br.get(k)!r}")
        branch_spec[k] = tuple(v)
    if hasattr(A, "adjust_branches"):
        branch_spec = A.adjust_branches(branch_spec, design, explicit=set(br))

    from hybridopt import mission as mission_mod

    mission = None
    if "mission" in data:
        mission = mission_mod.parse_mission(data["mission"], err, qty)
    named = {**A.OBJECTIVES, **mission_mod.MISSION_OBJECTIVES} if mission else A.OBJECTIVES
    allowed_obj = ([o for o in named if o in mission.objectives or o in A.OBJECTIVES and o != "range"]
                   if mission else list(A.OBJECTIVES))
    default_obj = next(iter(A.OBJECTIVES))
    if mission:
        default_obj = next((o for o in ("range", "radius", "hover_time") if o in mission.objectives), "gross_mass")
    obj = data.get("objective", default_obj)
    if isinstance(obj, str):
        if obj not in allowed_obj:
            raise err("objective", f"unknown objective {obj!r}; allowed: {allowed_obj} or "
                      "{maximize|minimize: quantity}")
        objective, sense = obj, named[obj][0]
    elif isinstance(obj, Mapping) and len(obj) == 1 and next(iter(obj)) in ("maximize", "minimize"):
        sense = "max" if next(iter(obj)) == "maximize" else "min"
        objective = next(iter(obj.values()))
        if objective not in A.QUANTITIES:
            raise err("objective", f"unknown quantity {objective!r}; allowed: {sorted(A.QUANTITIES)}")
    else:
        raise err("objective", f"must be one of {list(A.OBJECTIVES)} or {{maximize|minimize: quantity}}")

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
        if q not in A.QUANTITIES:
            raise err(key, f"unknown quantity {q!r}; allowed: {sorted(A.QUANTITIES)}")
        dim = A.QUANTITIES[q]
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
        if k not in A.VARIANTS:
            raise err(f"variants.{k}", f"unknown variant; allowed: {list(A.VARIANTS)}")
        if v not in A.VARIANTS[k] or isinstance(v, bool) != isinstance(A.VARIANTS[k][0], bool):
            raise err(f"variants.{k}", f"allowed values: {list(A.VARIANTS[k])}, got {v!r}")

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
    sweep = _sweep(data.get("sweep"), params, A, err, qty)
    par = data.get("pareto")
    pareto: dict[str, Any] = {}
    if par is not None:
        if not isinstance(par, Mapping) or "versus" not in par:
            raise err("pareto", "must be a mapping {versus: quantity, sense: max|min, points: N}")
        for k in par:
            if k not in ("versus", "sense", "points"):
                raise err(f"pareto.{k}", "unknown key; allowed: versus, sense, points")
        vs = par["versus"] if isinstance(par["versus"], list) else [par["versus"]]
        if not 1 <= len(vs) <= 2 or any(v != "payload" and v not in A.QUANTITIES for v in vs):
            raise err("pareto.versus", f"one or two of: payload, {', '.join(sorted(A.QUANTITIES))}; "
                      f"got {par['versus']!r}")
        if par.get("sense", "max") not in ("max", "min"):
            raise err("pareto.sense", "must be max or min")
        n = par.get("points", 50)
        if isinstance(n, bool) or not isinstance(n, int) or n < 3:
            raise err("pareto.points", "must be an integer >= 3")
        if sweep:
            raise err("pareto", "a problem has either a sweep or a pareto front, not both")
        pareto = {"versus": par["versus"], "sense": par.get("sense"), "points": n}

    mission_payload = None
    if "mission_payload" in data:
        if mission is None:
            raise err("mission_payload", "only meaningful with a 'mission'")
        mission_payload = qty("mission_payload", data["mission_payload"], "mass", positive=False)
    off: list[dict[str, Any]] = []
    osec = data.get("off_design") or []
    if osec and mission is None and not isinstance(osec, list):
        raise err("off_design", "must be a list of off-design missions")
    if not isinstance(osec, list):
        raise err("off_design", "must be a list of off-design missions")
    for i, od in enumerate(osec):
        key = f"off_design[{i}]"
        if not isinstance(od, Mapping) or "mission" not in od:
            raise err(key, "each off-design case is a mapping with at least a 'mission' list")
        unknown = set(od) - {"name", "mission", "payload", "fuel_fraction", "objective", "sweep"}
        if unknown:
            raise err(key, f"unknown key(s) {sorted(unknown)}; allowed: name, mission, payload, fuel_fraction, "
                      "objective, sweep")
        osweep: dict[str, list[float]] = {}
        for sk, sv in (od.get("sweep") or {}).items():
            if sk not in ("payload", "fuel_fraction"):
                raise err(f"{key}.sweep.{sk}", "an off-design sweep varies payload and/or fuel_fraction")
            if isinstance(sv, Mapping) and set(sv) == {"from", "to", "points"}:
                n = sv["points"]
                if isinstance(n, bool) or not isinstance(n, int) or n < 2:
                    raise err(f"{key}.sweep.{sk}.points", "must be an integer >= 2")
                lo_hi = [qty(f"{key}.sweep.{sk}.{e}", sv[e], "mass", positive=False) if sk == "payload"
                         else float(sv[e]) for e in ("from", "to")]
                osweep[sk] = [lo_hi[0] + (lo_hi[1] - lo_hi[0]) * j / (n - 1) for j in range(n)]
            elif isinstance(sv, list) and sv:
                osweep[sk] = [qty(f"{key}.sweep.{sk}[{j}]", x, "mass", positive=False) if sk == "payload"
                              else float(x) for j, x in enumerate(sv)]
            else:
                raise err(f"{key}.sweep.{sk}", "must be a list of values or {from, to, points}")
            if sk == "fuel_fraction" and any(not 0 < x <= 1 for x in osweep[sk]):
                raise err(f"{key}.sweep.{sk}", "fuel fractions must lie in (0, 1]")
        m = mission_mod.parse_mission(od["mission"], lambda k, msg, i=i: err(f"off_design[{i}].{k}", msg), qty)
        o = od.get("objective", m.objectives[3] if len(m.objectives) > 3 else "mission_time")
        if o not in m.objectives:
            raise err(f"{key}.objective", f"allowed for this mission: {m.objectives}")
        ff = od.get("fuel_fraction", 1.0)
        if isinstance(ff, bool) or not isinstance(ff, int | float) or not 0 < ff <= 1:
            raise err(f"{key}.fuel_fraction", f"must be in (0, 1], got {ff!r}")
        off.append({"name": str(od.get("name", f"off-design {i + 1}")), "mission": m, "objective": o,
                    "sense": mission_mod.MISSION_OBJECTIVES.get(o, ("max",))[0],
                    "payload": qty(f"{key}.payload", od["payload"], "mass", positive=False) if "payload" in od
                    else None, "fuel_fraction": float(ff), "sweep": osweep})
    return Problem(name=name, architecture=arch, params=params, payload=payload, design=design,
                   branch_spec=branch_spec, objective=objective, sense=sense, constraints=tuple(cons),
                   constraint_text=tuple(ctext), variants=dict(var), multistart=ms, verbose=verbose, output=out,
                   source=source, overrides=overrides, sweep=sweep, pareto=pareto, mission=mission,
                   mission_payload=mission_payload, off_design=tuple(off))


def sweep_dimension(name: str, params: Parameters, arch: ModuleType) -> str | None:
    """Dimension of a sweepable name (payload, design variable or parameter), None if not sweepable."""
    if name == "payload":
        return "mass"
    if name in arch.DESIGN_VARIABLES:
        return arch.DESIGN_VARIABLES[name].dimension
    if name in params.names():
        try:
            return units.dimension_of(params.info(name)["unit"])
        except units.UnitError:
            return "dimensionless"
    return None


def _sweep(sec: Any, params: Parameters, arch: ModuleType, err: Any, qty: Any) -> dict[str, list[float]]:
    if sec is None:
        return {}
    if not isinstance(sec, Mapping) or not sec:
        raise err("sweep", "must be a mapping name -> list of values or {from, to, points}")
    out: dict[str, list[float]] = {}
    for name, spec in sec.items():
        key = f"sweep.{name}"
        dim = sweep_dimension(str(name), params, arch)
        if dim is None:
            raise err(key, f"cannot sweep {name!r}; allowed: payload, {', '.join(arch.DESIGN_VARIABLES)} or a "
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
        zero_ok = name in arch.DESIGN_VARIABLES and arch.DESIGN_VARIABLES[name].lb <= 0
        if name != "payload" and any(v < 0 or (v == 0 and not zero_ok) for v in values):
            raise err(key, f"swept values must be {'non-negative' if zero_ok else 'positive'}")
        out[str(name)] = values
    return out


_EXAMPLE = {"mass": "'400 lb'", "speed": "'60 kt'", "time": "'10 min'", "length": "'25 mi'",
            "dimensionless": "0.2", "power": "'50 kW'", "current": "'400 A'", "angular_speed": "'5000 rpm'"}
_SIGNED_PARAMETERS = {"rotor_mass_p2", "rotor_mass_p3"}
_FRACTION_PARAMETERS = {"esc_efficiency", "gear_efficiency", "unit_ratio_efficiency", "throttle_hover"}


def json_schema() -> dict[str, Any]:
    """JSON Schema (draft 2020-12) of the problem-file format, for editor completion and checking.

    The common keys are described once; what depends on the architecture (design variables, branches,
    objectives, constraint quantities, variants) is given per architecture with ``if``/``then``.
    """
    from hybridopt.mission import MISSION_OBJECTIVES

    quantity = {"type": ["string", "number"], "description": "number with a unit, e.g. '400 lb'"}
    design_var = {"anyOf": [
        {"const": "free"}, quantity,
        {"type": "object", "additionalProperties": False,
         "properties": {"min": quantity, "max": quantity, "initial": quantity}}]}

    def one_or_list(allowed: tuple[Any, ...]) -> dict[str, Any]:
        return {"anyOf": [{"enum": list(allowed)},
                          {"type": "array", "items": {"enum": list(allowed)}, "minItems": 1}]}

    per_arch = []
    for name in architectures.names():
        A = architectures.get(name)
        per_arch.append({"if": {"properties": {"architecture": {"const": name}}}, "then": {"properties": {
            "design": {"type": "object", "additionalProperties": False,
                       "properties": {n: {**design_var, "description": f"{dv.doc} [{dv.dimension}]"}
                                      for n, dv in A.DESIGN_VARIABLES.items()}},
            "branches": {"type": "object", "additionalProperties": False,
                         "properties": {k: one_or_list(allowed) for k, (allowed, _) in A.BRANCH_KEYS.items()}},
            "objective": {"anyOf": [
                {"enum": list(dict.fromkeys([*A.OBJECTIVES, *MISSION_OBJECTIVES]))},
                {"type": "object", "maxProperties": 1, "minProperties": 1, "additionalProperties": False,
                 "properties": {"maximize": {"enum": sorted(A.QUANTITIES)},
                                "minimize": {"enum": sorted(A.QUANTITIES)}}}]},
            "constraints": {"type": "array", "items": {
                "type": "string", "pattern": r"^\s*[A-Za-z_.]+\s*(>=|<=|==)\s*.+$",
                "description": f"quantity op value; quantities: {sorted(A.QUANTITIES)}"}},
            "variants": {"type": "object", "additionalProperties": False,
                         "properties": {k: {"enum": list(v)} for k, v in A.VARIANTS.items()}},
        }}})
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "hybridopt problem file", "type": "object", "additionalProperties": False,
        "required": ["architecture", "payload"],
        "properties": {
            "name": {"type": "string", "description": TOP_KEYS["name"]},
            "architecture": {"enum": architectures.names(), "description": TOP_KEYS["architecture"]},
            "parameters": {"enum": list(PARAMETER_SETS), "default": "DeSmidt2020"},
            "overrides": {"type": "object", "additionalProperties": False,
                          "properties": {n: {**quantity, "description": f"{DeSmidt2020.info(n)['doc']} "
                                             f"[{DeSmidt2020.info(n)['unit']}]"} for n in DeSmidt2020.names()}},
            "payload": {**quantity, "description": TOP_KEYS["payload"]},
            "design": {"type": "object", "description": TOP_KEYS["design"]},
            "branches": {"type": "object", "description": TOP_KEYS["branches"]},
            "objective": {"description": TOP_KEYS["objective"]},
            "constraints": {"type": "array", "items": {"type": "string"}, "description": TOP_KEYS["constraints"]},
            "variants": {"type": "object", "description": TOP_KEYS["variants"]},
            "solver": {"type": "object", "additionalProperties": False, "properties": {
                "multistart": {"type": "integer", "minimum": 1}, "verbose": {"type": "boolean"}}},
            "output": {"type": "string", "description": TOP_KEYS["output"]},
            "sweep": {"type": "object", "description": TOP_KEYS["sweep"], "additionalProperties": {"anyOf": [
                {"type": "array", "items": quantity, "minItems": 1},
                {"type": "object", "required": ["from", "to", "points"], "additionalProperties": False,
                 "properties": {"from": quantity, "to": quantity, "points": {"type": "integer", "minimum": 2}}}]}},
            "mission": {"$ref": "#/$defs/mission"},
            "mission_payload": {**quantity, "description": TOP_KEYS["mission_payload"]},
            "off_design": {"type": "array", "description": TOP_KEYS["off_design"], "items": {
                "type": "object", "required": ["mission"], "additionalProperties": False, "properties": {
                    "name": {"type": "string"}, "mission": {"$ref": "#/$defs/mission"}, "payload": quantity,
                    "fuel_fraction": {"type": "number", "exclusiveMinimum": 0, "maximum": 1},
                    "objective": {"enum": list(MISSION_OBJECTIVES)},
                    "sweep": {"type": "object", "additionalProperties": False, "properties": {
                        "payload": {"anyOf": [{"type": "array", "items": quantity}, {"type": "object"}]},
                        "fuel_fraction": {"anyOf": [{"type": "array", "items": {"type": "number"}},
                                                    {"type": "object"}]}}}}}},
            "pareto": {"type": "object", "description": TOP_KEYS["pareto"], "required": ["versus"],
                       "additionalProperties": False, "properties": {
                           "versus": {"type": "string"}, "sense": {"enum": ["max", "min"]},
                           "points": {"type": "integer", "minimum": 3}}},
        },
        "allOf": per_arch,
        "$defs": {"mission": {"type": "array", "minItems": 1, "description": TOP_KEYS["mission"], "items": {
            "type": "object", "minProperties": 1, "maxProperties": 1, "additionalProperties": False, "properties": {
                "hover": {"anyOf": [quantity, {"const": "max"}, {"type": "object", "additionalProperties": False,
                                                                 "properties": {"duration": quantity,
                                                                                "name": {"type": "string"}}}]},
                "cruise": {"anyOf": [quantity, {"enum": ["max", "radius"]}, {
                    "type": "object", "additionalProperties": False, "properties": {
                        "distance": quantity, "speed": quantity, "name": {"type": "string"}}}]},
                "payload_change": {"anyOf": [quantity, {"const": "drop_all"}]},
                "reserve": {"anyOf": [{"type": "number"}, {"type": "object", "additionalProperties": False,
                                                           "properties": {"energy_fraction": {"type": "number"},
                                                                          "time": quantity}}]}}}}},
    }
