"""What a mission must mean before it is solved: climbs that go up, descents that go down, and descent rates
within the model's validity. Refused at load (exit 2, naming the key and the line) instead of ending as an
"infeasible" or a failed solve.

The altitude is followed through the segments from the condition the mission takes off at (the problem's
``conditions.altitude``, every swept value of it, or an off-design case's own): a ``climb`` must end above
where it starts, a ``descend`` below. A descent is flown on Leishman's measured induced-velocity curve
(:func:`hybridopt.components.rotor.descent_induced_velocity`), a fit over -2 v_h <= V_c <= 0 (Principles of
Helicopter Aerodynamics, 2nd ed. 2006, Sec 2.14.3): the rate must be at most twice the hover induced velocity
v_h = sqrt(DL / (2 rho)). The hover sizing fixes the disk loading DL = T/A from the parameters alone (Eq 17:
tip speed, pitch, solidity, lift slope; the mass cancels), so the bound is known at load: it is taken at the
thinnest air of the mission (v_h grows as rho^-1/2) and at the heaviest the vehicle can be (the design mass, times
1 + the payload picked up over the payload); a rate above it is outside the curve for every design.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from hybridopt.components import atmosphere, rotor


def disk_loading(params: Any) -> float:
    """Disk loading T/A [N/m^2] of the rotor sized at hover (Eq 17; independent of the mass and rotor count) at
    the parameters' design condition ``params`` (a :class:`hybridopt.components.parameters.Parameters`)."""
    area = rotor.hover_disk_area(1.0, 1, params.tip_speed_hover, theta_75=params.theta_75, g=params.g,
                                 rho=params.air_density, lift_slope=params.lift_slope, solidity=params.solidity)
    return params.g / area


def max_descent_rate(params: Any, altitude: float, temperature_offset: float, mass_factor: float = 1.0) -> float:
    """2 v_h [m/s]: the fastest vertical descent on Leishman's curve at ``altitude`` [m] and ``temperature_offset``
    [K], v_h = sqrt(DL m_f / (2 rho)) with ``mass_factor`` m_f the thrust relative to the design hover's [-]."""
    rho = params.rho * atmosphere.relative_density(altitude, temperature_offset)
    return 2.0 * math.sqrt(disk_loading(params) * mass_factor / (2.0 * rho))


def check(ctx: Any, key: str, mission: Any, params: Any, payload: float,
          start_altitudes: Sequence[float] | None = None, temperature_offset: float | None = None) -> None:
    """Refuse (``ctx.err``) a climb that does not go up, a descent that does not go down and a descent rate above
    :func:`max_descent_rate` at the thinnest air of the mission.

    Parameters
    ----------
    ctx
        The problem file's check context (:class:`hybridopt.inputs.checks.Ctx`).
    key
        The mission's key path (``mission``, ``off_design[0].mission``).
    mission
        The parsed :class:`hybridopt.missions.mission.Mission`.
    params
        The parameters at the take-off condition (``altitude`` [m], ``temperature_offset`` [K]).
    payload
        The design payload [kg] (the payload picked up is counted relative to it).
    start_altitudes
        Every take-off altitude the mission is flown from [m] (a sweep of ``conditions.altitude``); default
        the parameters' altitude.
    temperature_offset
        The mission's temperature offset [K]; default the parameters'.
    """
    starts = list(start_altitudes) if start_altitudes else [float(params.altitude)]
    dt = float(params.temperature_offset if temperature_offset is None else temperature_offset)
    low, high, where = min(starts), max(starts), "the take-off altitude"
    thinnest, picked_up, descents = high, 0.0, []
    for j, seg in enumerate(mission.segments):
        if seg.kind == "payload_change" and seg.mass_change is not None and seg.mass_change > 0:
            picked_up += seg.mass_change
        if seg.kind not in ("climb", "descend"):
            thinnest = max(thinnest, seg.altitude if seg.altitude is not None else high)
            continue
        up = seg.kind == "climb"
        if (up and not seg.to > high) or (not up and not seg.to < low):
            at = f"{low:g} m" if low == high else f"{low:g} m to {high:g} m"
            noun = "climb" if up else "descent"
            raise ctx.err(f"{key}[{j}].{seg.kind}.to", f"a {noun} must end {'above' if up else 'below'} where "
                          f"it starts ({where}, {at}), got {seg.to:g} m; allowed: an altitude "
                          f"{'above' if up else 'below'} it (a {'descend' if up else 'climb'} segment goes the "
                          "other way)")
        thinnest = max(thinnest, seg.to, high)
        if not up:
            descents.append(j)
        low = high = float(seg.to)
        where = f"the end of mission[{j}]"
    factor = 1.0 + picked_up / payload if payload > 0 else 1.0
    for j in descents:
        seg = mission.segments[j]
        limit = max_descent_rate(params, thinnest, dt, factor)
        if seg.rate > limit:
            raise ctx.err(f"{key}[{j}].descend.rate", f"{seg.rate:g} m/s is outside the descent model: Leishman's "
                          f"measured induced-velocity curve holds for descent rates up to 2 v_h = {limit:.3g} m/s "
                          f"(twice the hover induced velocity of any rotor sized with these parameters, at "
                          f"{thinnest:g} m); allowed: a rate in (0 m/s, {limit:.3g} m/s]")
