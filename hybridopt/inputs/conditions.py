"""Flight conditions in problem files: the ``conditions`` section (top level and per off-design case), the
per-segment ``altitude`` / ``temperature_offset`` keys, and the sweep names ``conditions.altitude`` /
``conditions.temperature_offset``.

A condition is carried by NLP parameters, never by the build: the design condition by the model parameters
``altitude`` and ``temperature_offset`` (the hover sizing point; :func:`hybridopt.architectures.blocks
.declare_parameters`), the flight condition of a mission's segments by ``mission.altitude`` and
``mission.temperature_offset`` (:mod:`hybridopt.missions.mission`). A design mission flies at the design condition;
an off-design case at its own, with the design frozen at the one it was sized at.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from hybridopt.components.parameters import Parameters
from hybridopt.util import units

#: the keys of a ``conditions`` mapping and what they accept
CONDITION_KEYS = {
    "altitude": "ISA altitude, a length such as '2000 m' or '6500 ft' (default 0 m)",
    "temperature_offset": "ISA temperature offset, a difference in K or degC such as '20 K' (default 0 K)",
    "battery_temperature": "cell temperature for the capacity/resistance correction, e.g. '-20 degC' "
                           "(default: none, as in the report)",
}
#: sweepable condition names -> the model parameter (design condition) they set
SWEEP_NAMES = {"conditions.altitude": "altitude", "conditions.temperature_offset": "temperature_offset",
               "conditions.battery_temperature": "battery_temperature"}
#: parameters a ``conditions`` section sets (an override of them, or of ``rho`` beside ``conditions``, is refused)
CONDITION_PARAMETERS = ("altitude", "temperature_offset", "battery_temperature")


def read_value(ctx: Any, key: str, name: str, value: Any, params: Parameters) -> float:
    """One condition value (SI: m, K) read and checked against the parameter's range."""
    try:
        if name == "altitude":
            v = ctx.number(key, value, "length")
        else:
            v = units.parse_temperature(value, difference=name == "temperature_offset")
    except units.UnitError as e:
        raise ctx.err(key, str(e)) from None
    unit = params.info(name)["unit"]
    return ctx.check(key, v, params.range(name), value, unit)


def parse(ctx: Any, key: str, spec: Any, params: Parameters) -> dict[str, float]:
    """A ``conditions`` mapping -> {parameter name: SI value} for the keys given."""
    if not isinstance(spec, Mapping):
        raise ctx.err(key, f"must be a mapping with keys {', '.join(CONDITION_KEYS)}, e.g. "
                           "{altitude: 2000 m, temperature_offset: 20 K}")
    ctx.known(key, spec, CONDITION_KEYS)
    return {str(k): read_value(ctx, f"{key}.{k}", str(k), v, params) for k, v in spec.items()}


def design_conditions(ctx: Any, data: Mapping[str, Any], params: Parameters, overrides: Mapping[str, float]
                      ) -> dict[str, float]:
    """The top-level ``conditions`` (empty without one); refuses it beside an override of ``rho`` and any
    override of a condition parameter (one place for each concept)."""
    for name in CONDITION_PARAMETERS:
        if name in overrides:
            raise ctx.err(f"overrides.{name}", f"{name} is a flight condition; give it as conditions: "
                                               f"{{{name}: ...}}, not as an override")
    if "conditions" not in data:
        return {}
    if "rho" in overrides:
        raise ctx.err("overrides.rho", "an air-density override cannot be combined with 'conditions' (which "
                                       "derive the density from the ISA atmosphere); give one of the two")
    return parse(ctx, "conditions", data["conditions"], params)


def segment_conditions(ctx_err: Any, key: str, spec: Mapping[str, Any], altitude_key: str = "altitude"
                       ) -> tuple[float | None, float | None]:
    """(altitude [m], temperature offset [K]) of one mission segment, None where the segment gives none; a
    bare non-zero number is refused (:func:`hybridopt.util.units.quantity_with_unit`). ``altitude_key``: the name the
    file gives the altitude (``to`` of a climb or descent), used in the messages."""
    alt = dt = None
    if "altitude" in spec:
        try:
            alt = units.quantity_with_unit(spec["altitude"], "length", f"{key}.{altitude_key}")
        except units.UnitError as e:
            raise ctx_err(f"{key}.{altitude_key}", str(e)) from None
    if "temperature_offset" in spec:
        try:
            dt = units.parse_temperature(spec["temperature_offset"], difference=True)
        except units.UnitError as e:
            raise ctx_err(f"{key}.temperature_offset", str(e)) from None
    rng = Parameters.range("altitude")
    if alt is not None and alt not in rng:
        raise ctx_err(f"{key}.{altitude_key}", f"must be in {rng.text('m')}, got {spec['altitude']!r}")
    rng_t = Parameters.range("temperature_offset")
    if dt is not None and dt not in rng_t:
        raise ctx_err(f"{key}.temperature_offset", f"must be in {rng_t.text('K')}, got {spec['temperature_offset']!r}")
    return alt, dt
