"""Missions in problem files: the segment list (hover, cruise, climb, descend, payload_change, reserve) read into
a :class:`hybridopt.missions.mission.Mission`, every value checked with its key."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from hybridopt.missions.mission import SEGMENT_KINDS, Mission, Segment
from hybridopt.util.suggest import did_you_mean

_CONDITION_KEYS = ("altitude", "temperature_offset")


def _check_keys(key: str, spec: Mapping[str, Any], allowed: Sequence[str], err: Any) -> None:
    """Refuse a segment's unknown keys, naming them, the closest allowed one and the allowed list."""
    unknown = sorted(map(str, set(spec) - set(allowed)))
    if unknown:
        raise err(key, f"unknown key(s) {unknown}; {did_you_mean(unknown[0], allowed)}allowed: {', '.join(allowed)}")


def _hover(key: str, spec: Any, err: Any, qty: Any) -> Segment:
    if spec == "max":
        return Segment("hover")
    if isinstance(spec, Mapping):
        _check_keys(f"{key}.hover", spec, ("duration", "name", *_CONDITION_KEYS), err)
        dur = spec.get("duration", "max")
        return Segment("hover", None if dur == "max" else qty(f"{key}.hover.duration", dur, "time"),
                       name=str(spec.get("name", "")), **_own_conditions(f"{key}.hover", spec, err))
    return Segment("hover", qty(f"{key}.hover", spec, "time"))


def _cruise(key: str, spec: Any, err: Any, qty: Any) -> Segment:
    spec = spec if isinstance(spec, Mapping) else {"distance": spec}
    _check_keys(f"{key}.cruise", spec, ("distance", "speed", "name", "headwind", *_CONDITION_KEYS), err)
    dist = spec.get("distance", "max")
    if dist not in ("max", "radius"):
        dist = qty(f"{key}.cruise.distance", dist, "length")
    speed = spec.get("speed", "free")
    speed = None if speed == "free" else qty(f"{key}.cruise.speed", speed, "speed")
    wind = 0.0
    if "headwind" in spec:
        from hybridopt.util import units

        try:  # negative: a tailwind
            wind = units.quantity_with_unit(spec["headwind"], "speed", f"{key}.cruise.headwind")
        except units.UnitError as e:
            raise err(f"{key}.cruise.headwind", f"{e}; negative for a tailwind") from None
        if not abs(wind) < 100.0:
            raise err(f"{key}.cruise.headwind", f"must be a speed in (-100 m/s, 100 m/s), got {spec['headwind']!r}")
        if speed is not None and speed <= wind:
            raise err(f"{key}.cruise.headwind", f"the headwind {spec['headwind']!r} is not below the airspeed: "
                      "the vehicle would not advance over ground")
    return Segment("cruise", distance=dist, speed=speed, name=str(spec.get("name", "")), headwind=wind,
                   **_own_conditions(f"{key}.cruise", spec, err))


def _own_conditions(key: str, spec: Mapping[str, Any], err: Any, altitude_key: str = "altitude"
                    ) -> dict[str, float | None]:
    from hybridopt.inputs.conditions import segment_conditions

    alt, dt = segment_conditions(err, key, spec, altitude_key)
    return {"altitude": alt, "temperature_offset": dt}


def _vertical(key: str, kind: str, spec: Any, err: Any, qty: Any) -> Segment:
    """``climb: {to: 1500 m, rate: 2 m/s}`` / ``descend: {to: 0 m, rate: 3 m/s}``."""
    allowed = ("to", "rate", "temperature_offset", "name")
    if not isinstance(spec, Mapping) or not {"to", "rate"} <= set(spec):
        raise err(f"{key}.{kind}", f"must be a mapping with 'to' (an altitude) and 'rate' (a vertical speed), e.g. "
                  f"{{to: {'1500' if kind == 'climb' else '0'} m, rate: 2 m/s}}")
    _check_keys(f"{key}.{kind}", spec, allowed, err)
    to, _ = _own_conditions(f"{key}.{kind}", {"altitude": spec["to"]}, err, "to").values()
    dt = _own_conditions(f"{key}.{kind}", spec, err)["temperature_offset"]
    return Segment(kind, to=to, rate=qty(f"{key}.{kind}.rate", spec["rate"], "speed"), temperature_offset=dt,
                   name=str(spec.get("name", "")))


def _payload_change(key: str, spec: Any, err: Any) -> Segment:
    from hybridopt.components import limits
    from hybridopt.util import units

    if spec == "drop_all":
        return Segment("payload_change", mass_change=None)
    hint = "(e.g. '-400 lb' to drop, '100 lb' to pick up, 'drop_all')"
    if isinstance(spec, bool) or not isinstance(spec, int | float | str):
        raise err(f"{key}.payload_change", f"expected a mass {hint}, got {spec!r}")
    try:
        dm = units.quantity_with_unit(spec, "mass", f"{key}.payload_change")
    except (units.UnitError, OverflowError) as e:
        raise err(f"{key}.payload_change", f"{e} {hint}") from None
    if not abs(dm) <= limits.cap("mass"):  # also refuses nan
        raise err(f"{key}.payload_change", f"must be a mass in [-{limits.cap('mass'):g} kg, "
                  f"{limits.cap('mass'):g} kg], got {spec!r}")
    return Segment("payload_change", mass_change=dm)


def _reserve(key: str, spec: Any, err: Any, qty: Any) -> Segment:
    spec = spec if isinstance(spec, Mapping) else {"energy_fraction": spec}
    _check_keys(f"{key}.reserve", spec, ("energy_fraction", "time"), err)
    f = spec.get("energy_fraction", 0.0)
    if isinstance(f, bool) or not isinstance(f, int | float) or not 0 <= f < 1:
        raise err(f"{key}.reserve.energy_fraction", f"must be a number in [0, 1), got {f!r}")
    t = qty(f"{key}.reserve.time", spec["time"], "time") if "time" in spec else 0.0
    return Segment("reserve", energy_fraction=float(f), time=t)


def parse_mission(items: Sequence[Any], err: Any, qty: Any) -> Mission:
    """A mission from its problem-file form (a list of one-key mappings).

    ``err(key, msg)`` returns the exception to raise; ``qty(key, value, dimension)`` reads a positive
    quantity (checked against its dimension's cap). A mission must fly: at least one hover or cruise.
    """
    if not isinstance(items, list) or not items:
        raise err("mission", "must be a non-empty list of segments (hover, cruise, payload_change, reserve)")
    segs = []
    for i, item in enumerate(items):
        key = f"mission[{i}]"
        if not isinstance(item, Mapping) or len(item) != 1 or next(iter(item)) not in SEGMENT_KINDS:
            hint = did_you_mean(next(iter(item)), SEGMENT_KINDS) if isinstance(item, Mapping) and len(item) == 1 else ""
            raise err(key, f"{hint}each segment is a one-key mapping, one of {list(SEGMENT_KINDS)}")
        kind, spec = next(iter(item.items()))
        if kind == "hover":
            segs.append(_hover(key, spec, err, qty))
        elif kind == "cruise":
            segs.append(_cruise(key, spec, err, qty))
        elif kind in ("climb", "descend"):
            segs.append(_vertical(key, kind, spec, err, qty))
        elif kind == "payload_change":
            segs.append(_payload_change(key, spec, err))
        else:
            segs.append(_reserve(key, spec, err, qty))
    if not any(s.kind in ("hover", "cruise") for s in segs):  # climbs and descents alone carry no mission
        raise err("mission", "has no flight segment (hover or cruise); allowed: a list with at least one hover "
                  "or cruise segment (climb and descend only move between altitudes)")
    return Mission(tuple(segs))
