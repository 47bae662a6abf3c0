"""The problem-file reference page, generated from the one schema (:func:`hybridopt.inputs.schema.json_schema`) and
the architectures' declared metadata, so that the documentation cannot drift from what the loader accepts.

``python -m hybridopt.inputs.schema_doc`` prints it; the documentation site builds it (``mkdocs_hooks.py``).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from hybridopt import architectures
from hybridopt.inputs.schema import json_schema


def _type(spec: Mapping[str, Any]) -> str:
    """A schema node's accepted values in a few words."""
    if "enum" in spec:
        return " or ".join(f"`{v}`" for v in spec["enum"])
    if "const" in spec:
        return f"`{spec['const']}`"
    if "anyOf" in spec:
        return "; or ".join(_type(s) for s in spec["anyOf"])
    if "$ref" in spec:
        return "see below"
    t = spec.get("type", "any")
    if isinstance(t, list):
        return "a number with a unit" if set(t) == {"string", "number"} else " or ".join(t)
    if t == "object" and "properties" in spec:
        return "{" + ", ".join(spec["properties"]) + "}"
    return {"object": "a mapping", "array": "a list", "string": "a string", "boolean": "true or false",
            "integer": "an integer", "number": "a number"}.get(t, str(t))


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _top_keys(schema: Mapping[str, Any]) -> list[str]:
    req = set(schema.get("required", ()))
    out = ["## Top-level keys", "", "| key | accepts | what it is |", "|---|---|---|"]
    from hybridopt.inputs.problem import TOP_KEYS

    for key, spec in schema["properties"].items():
        what = spec.get("description") or schema["$defs"].get(key, {}).get("description", "") or TOP_KEYS.get(key, "")
        accepts = "a mapping (see [Model parameters](#model-parameters))" if key == "overrides" else _type(spec)
        out.append(f"| `{key}`{' (required)' if key in req else ''} | {_cell(accepts)} | {_cell(what)} |")
    return out


def _parameters() -> list[str]:
    from hybridopt.components.parameters import DeSmidt2020 as P

    out = ["## Model parameters", "", "Names for `overrides:` and sweep/map axes, with the unit a value is given in "
           "and the report's source (the default set `DeSmidt2020`):", "",
           "| parameter | default | unit | what it is | source |", "|---|---|---|---|---|"]
    from hybridopt.util import units

    for name in P.names():
        info = P.info(name)
        unit = info.get("user_unit") or info["unit"]
        try:
            v = getattr(P, name)
            value = f"{units.convert(v, unit):.6g}" if unit not in ("", "-") else f"{v:.6g}"
        except (units.UnitError, TypeError, ValueError):
            value = str(getattr(P, name))
        out.append(f"| `{name}` | {value} | {_cell(unit)} | {_cell(info.get('doc', ''))} | "
                   f"{_cell(info.get('source', ''))} |")
    return out


def _segments(schema: Mapping[str, Any]) -> list[str]:
    items = schema["$defs"]["mission"]["items"]["properties"]
    out = ["## Mission segments", "", "Each item of `mission:` (and of an off-design case's) is one segment, a "
           "mapping of one key:", "", "| segment | accepts |", "|---|---|"]
    out += [f"| `{k}` | {_cell(_type(v))} |" for k, v in items.items()]
    return out


def _conditions(schema: Mapping[str, Any]) -> list[str]:
    spec = schema["$defs"]["conditions"]
    out = ["## Flight conditions", "", "`conditions:` (the design condition) and an off-design case's `conditions:`:",
           "", "| key | accepts |", "|---|---|"]
    out += [f"| `{k}` | {_cell(v.get('description') or _type(v))} |" for k, v in spec.get("properties", {}).items()]
    return out


def _design_of(schema: Mapping[str, Any], arch: str) -> Mapping[str, Any]:
    for rule in schema.get("allOf", ()):
        if rule.get("if", {}).get("properties", {}).get("architecture", {}).get("const") == arch:
            return rule["then"]["properties"].get("design", {}).get("properties", {})
    return {}


def _architecture(schema: Mapping[str, Any], name: str) -> list[str]:
    A = architectures.get(name)
    out = [f"## Architecture `{name}`", "", "Design variables (`design:`; each a fixed value, `free` or "
           "`{min, max, initial}`):", "", "| variable | what it is |", "|---|---|"]
    out += [f"| `{k}` | {_cell(v.get('description', ''))} |" for k, v in _design_of(schema, name).items()]
    out += ["", "Branches (`branches:`, one value or a list: each combination is solved and compared):", ""]
    out += [f"- `{k}`: {', '.join(f'`{v}`' for v in allowed)} (default {', '.join(map(str, default))})"
            for k, (allowed, default) in A.BRANCH_KEYS.items()]
    out += ["", "Objectives (`objective:`): " + ", ".join(f"`{k}` ({s})" for k, (s, _) in A.OBJECTIVES.items())
            + "; or `{maximize|minimize: quantity or expression}`.", "",
            "Quantities for constraints and expressions: " + ", ".join(f"`{q}`" for q in A.QUANTITIES)
            + ". With a mission: `mission_time`, `fuel_used`, `gross_mass`, `empty_mass`, and `range`, `radius`, "
            "`hover_time` where a segment frees them (no `cruise.*`: a mission has no single cruise).", ""]
    if A.VARIANTS:
        out += ["Model variants (`variants:`, the default first):", ""]
        out += [f"- `{k}`: {', '.join(f'`{v}`' for v in vals)}" for k, vals in A.VARIANTS.items()]
        out.append("")
    return out


def markdown() -> str:
    """The problem-file reference as Markdown: every top-level key, mission segment, condition and, per
    architecture, its design variables, branches, objectives, quantities and variants."""
    schema = json_schema()
    lines = ["# Problem-file reference", "",
             "Generated from the JSON Schema of problem files (`hybridopt schema`) and the architectures' declared "
             "metadata, so it lists exactly what the loader accepts. The guide with examples is "
             "[Problem files](../problem-files.md).", ""]
    lines += _top_keys(schema) + [""] + _segments(schema) + [""] + _conditions(schema) + [""]
    for name in architectures.names():
        lines += _architecture(schema, name)
    lines += _parameters()
    return "\n".join(lines) + "\n"


if __name__ == "__main__":  # pragma: no cover
    print(markdown(), end="")
