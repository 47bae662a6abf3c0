"""Sizing for failures and margins: rotor-out allocations, thrust-to-weight, climb and engine-out as NLP rows.

The requirements (problem-file ``safety:`` and ``sizing:``, :class:`Requirements`) size the rotor drives for a
maximum rotor thrust ``f_max = tau T_h``, ``tau`` (``thrust_ratio``) an NLP unknown and ``T_h = m g/N`` the
all-rotors hover thrust at the design gross mass. A fixed-pitch rotor in hover has constant C_T and C_Q, so its
torque is ``tau`` times the hover torque and its speed ``sqrt(tau)`` times the hover speed
(:mod:`hybridopt.components.rotor_layout`); the motors, gearboxes and ESC are sized there.

Rotor out (``safety: {rotor_out: ...}``): for each single failure case (one per class of the layout's
symmetries, :func:`rotor_layout.symmetric_failures`, unless the cases are listed) and each corner of the moment
box ``+-m (a_L, a_M, a_N)`` (``m`` the control margin, ``a_X`` the all-rotors half-widths at ``f_max``) the
working rotors' thrusts, in units of ``T_h`` (``u_i = f_i/T_h``, order one), are unknowns with the rows
``sum u = N`` and ``B^ u = corner`` (``B^`` the effectiveness matrix divided by the arm length and by ``k``:
both scale out, :mod:`rotor_layout`) and ``0 <= u_i <= tau``. A ninth allocation holds the hover with zero
moments; its battery power is within the battery's power limit. The rows are linear in ``u`` and ``tau``, so
at the optimum the limiting corner's allocation is the LP vertex of :func:`rotor_layout.max_along` at
``f_max = tau T_h`` (tests/test_failures.py).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from functools import lru_cache
from itertools import product
from typing import Any

import numpy as np

from hybridopt.components import rotor_layout
from hybridopt.optimizer.nlp import NLP
from hybridopt.util.elementary import sqrt

#: largest thrust ratio the NLP may choose (a rotor at 4x its hover thrust: far beyond any real motor margin)
TAU_MAX = 4.0
#: the letters of a spin pattern: P clockwise, N counter-clockwise seen from above; "standard" alternates
SPIN_STANDARD = "standard"


class SpinPatterns:
    """The allowed values of the ``spin`` branch key: ``standard`` or a P/N string of 4 to 8 letters."""

    def __contains__(self, value: object) -> bool:
        if value == SPIN_STANDARD:
            return True
        return isinstance(value, str) and 4 <= len(value) <= 8 and not set(value.upper()) - {"P", "N"}

    def __iter__(self) -> Iterator[str]:  # what an error message lists
        return iter((SPIN_STANDARD, "a string of P/N, one letter per rotor (e.g. PPNNPN)"))


SPIN_VALUES = SpinPatterns()


def spin_of(branch: Any) -> str | None:
    """The branch's spin pattern (None: the standard alternating one)."""
    spin = getattr(branch, "spin", SPIN_STANDARD)
    return None if spin in (None, SPIN_STANDARD) else str(spin).upper()


@dataclass(frozen=True)
class Requirements:
    """Failure and margin requirements of a design (SI). Hashable: part of the build options.

    rotor_out: False, True (every single rotor failure) or the 1-based rotors whose failure must be held;
    control_margin [-] of the all-rotors attainable moments; thrust_to_weight [-] of all rotors at their
    maximum thrust (1: none); climb_rate [m/s] a vertical climb at the design mass and condition (0: none);
    engine_out_hover [s] and engine_out_descent [m]: the emergency segment the battery alone carries.
    """

    rotor_out: bool | tuple[int, ...] = False
    control_margin: float = rotor_layout.DEFAULT_CONTROL_MARGIN
    thrust_to_weight: float = 1.0
    climb_rate: float = 0.0
    engine_out_hover: float = 0.0
    engine_out_descent: float = 0.0

    @property
    def sizes_thrust(self) -> bool:
        """Whether the rotor drives are sized above the hover (a ``thrust_ratio`` unknown)."""
        return bool(self.rotor_out) or self.thrust_to_weight > 1.0 or self.climb_rate > 0.0

    @property
    def engine_out(self) -> bool:
        return self.engine_out_hover > 0.0 or self.engine_out_descent > 0.0


def failure_cases(branch: Any, req: Requirements) -> list[int]:
    """The single failures posed (1-based): the listed ones, or one per symmetry class of the layout."""
    if not req.rotor_out:
        return []
    groups = rotor_layout.symmetric_failures(branch.n_rotors, spin_of(branch))
    if req.rotor_out is True:
        return [group[0] for group in groups]
    listed = [i for i in req.rotor_out if i <= branch.n_rotors]
    return [i for i in listed if next(j for j in listed if any(i in g and j in g for g in groups)) == i]


def _margin_at(n: int, spin: str | None, tau: float, failed: int) -> float:
    """The box margin (eight corner LPs) of failure ``failed`` at thrust ratio ``tau`` (weight 1)."""
    B = _normalised_rows(n, spin)
    f_lim = np.full(n, tau / n)
    extents = rotor_layout.moment_extents(B, f_lim)
    f_lim[failed - 1] = 0.0
    return rotor_layout.box_margin(B, f_lim, np.array([1.0, 0.0, 0.0, 0.0]), extents)[0]


@lru_cache(maxsize=64)
def required_thrust_ratio(n: int, spin: str | None, margin: float, failed: int, *, tol: float = 1e-6) -> float:
    """Smallest ``tau`` (in [1, TAU_MAX]) at which failure ``failed`` keeps the control margin (inf: none).

    The margin is a fraction of the all-rotors half-widths at ``f_max``, which grow with ``tau``: it rises with
    ``tau`` and, far above the need, falls again (PPNNPN rotor 1: 0.11 at 2, 0.22 at 3, 0.17 at 4). A scan in
    steps of 0.25 finds the first ``tau`` that holds, a bisection refines it. Design independent: a function of
    the layout, the spin pattern and the margin only.
    """
    step = 0.25
    hi = next((float(t) for t in np.arange(1.0, TAU_MAX + 1e-9, step) if _margin_at(n, spin, t, failed) >= margin),
              math.inf)
    if hi <= 1.0 or math.isinf(hi):
        return hi
    lo = hi - step
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if _margin_at(n, spin, mid, failed) >= margin else (mid, hi)
    return hi


def infeasible_reason(branch: Any, req: Requirements) -> str:
    """Why no design of this branch can meet the rotor-out requirement ('' if one can): the first failure that no
    thrust ratio up to TAU_MAX holds, in words (``rotor 1 out: no allocation holds pitch and yaw``)."""
    spin = spin_of(branch)
    for failed in failure_cases(branch, req):
        if math.isinf(required_thrust_ratio(branch.n_rotors, spin, req.control_margin, failed)):
            fm = rotor_layout.failure_margins(branch.n_rotors, TAU_MAX, spin=spin, required=req.control_margin)
            tolerant = "" if branch.n_rotors > 4 else " (a quadrotor is not rotor-out tolerant)"
            return f"{fm[failed - 1].reason()} at any thrust ratio up to {TAU_MAX:g}{tolerant}"
    return ""


def thrust_ratio_guess(branch: Any, req: Requirements) -> float:
    """A start of ``tau``: the rotor-out requirement's own (the LP) or the thrust-to-weight, 1 % above."""
    tau = max(1.0, req.thrust_to_weight)
    for failed in failure_cases(branch, req):
        tau = max(tau, required_thrust_ratio(branch.n_rotors, spin_of(branch), req.control_margin, failed))
    return min(1.01 * tau, TAU_MAX) if math.isfinite(tau) else TAU_MAX


def thrust_ratio_block(nlp: NLP, branch: Any, req: Requirements) -> Any:
    """The unknown ``thrust_ratio`` tau = f_max/T_h [-] in [max(1, thrust_to_weight), TAU_MAX]."""
    return nlp.variable("thrust_ratio", thrust_ratio_guess(branch, req), scale=1.0,
                        lb=max(1.0, req.thrust_to_weight), ub=TAU_MAX, kind="dimensionless",
                        doc="maximum rotor thrust / all-rotors hover thrust (sizes the drives)")


def _normalised_rows(n: int, spin: str | None) -> np.ndarray:
    """B^ (4 x N): thrust, roll, pitch, yaw rows of the effectiveness matrix with arm and k divided out."""
    return rotor_layout.effectiveness_matrix(rotor_layout.arm_angles(n), 1.0, rotor_layout.spin_signs(n, spin), 1.0)


def corners() -> list[tuple[int, int, int]]:
    """The eight corners of the moment box (roll, pitch, yaw signs) in a fixed order."""
    return list(product((1, -1), repeat=3))


def corner_tag(corner: tuple[int, int, int]) -> str:
    return "".join("p" if c > 0 else "m" for c in corner)


def allocation_block(nlp: NLP, branch: Any, req: Requirements, tau: Any,
                     hover_power: Callable[[list[Any]], Any] | None = None) -> None:
    """The rotor-out allocations of every failure case (unknowns ``rotor_out.<i>.<corner>.u<j>``).

    tau: the thrust ratio (symbol). hover_power(u): the power limit row of the
    zero-moment allocation ``u`` (list with 0 at the failed rotor), or None for no power row.
    hover_power(u) returns (lb, ub, expression, scale) of that row.
    """
    n, spin = branch.n_rotors, spin_of(branch)
    Bn = _normalised_rows(n, spin)
    half = 0.5 * np.abs(Bn[1:]).sum(axis=1)  # a_X / (d T_h tau): the all-rotors half-widths per unit tau
    for failed in failure_cases(branch, req):
        start = min(float(thrust_ratio_guess(branch, req)), n / (n - 1.0))
        for corner in [*corners(), None]:
            tag = f"rotor_out.{failed}.{corner_tag(corner) if corner else 'hover'}"
            u = [0.0 if j + 1 == failed else
                 nlp.variable(f"{tag}.u{j + 1}", start, scale=1.0, lb=0.0, ub=TAU_MAX, kind="dimensionless",
                              doc=f"rotor {j + 1} thrust / hover thrust with rotor {failed} out")
                 for j in range(n)]
            target = [0.0, 0.0, 0.0] if corner is None else [c * req.control_margin * h for c, h in zip(
                corner, half, strict=True)]
            rows = [sum(u) - n] + [sum(Bn[i + 1, j] * u[j] for j in range(n)) - (target[i] * tau if corner else 0.0)
                                   for i in range(3)]
            for name, row in zip(("thrust", *rotor_layout.AXES), rows, strict=True):
                nlp.equal(f"{tag}.{name}", row, scale=1.0, doc=f"rotor {failed} out: {name} of the allocation")
            for j in range(n):
                if j + 1 != failed:
                    nlp.bound(f"{tag}.limit{j + 1}", tau - u[j], lb=0.0, scale=1.0,
                              doc=f"rotor {j + 1} thrust within its drive's maximum (motor torque)")
            if corner is None and hover_power is not None:
                lb, ub, expr, scale = hover_power(u)
                nlp.bound(f"{tag}.battery_power", expr, lb=lb, ub=ub, scale=scale,
                          doc=f"rotor {failed} out: hover power within the battery's power limit")


def allocation_values(values: Any, branch: Any, failed: int, corner: tuple[int, int, int] | None) -> np.ndarray:
    """The allocation ``u`` (thrust / hover thrust) of a solved NLP at one failure and corner (None: hover)."""
    tag = f"rotor_out.{failed}.{corner_tag(corner) if corner else 'hover'}"
    return np.array([0.0 if j + 1 == failed else float(values[f"{tag}.u{j + 1}"]) for j in range(branch.n_rotors)])


def controllability(branch: Any, tau: float, req: Requirements) -> dict[str, Any]:
    """The independent LP check of a design's rotor-out authority at its thrust ratio ``tau``.

    Per single failure (1-based): the control margin (fraction of the all-rotors moment half-widths; -inf: the
    hover itself cannot be held), whether it meets the required margin, and the reason when not.
    """
    fm = rotor_layout.failure_margins(branch.n_rotors, tau, spin=spin_of(branch), required=req.control_margin)
    return {"thrust_ratio": float(tau), "required_margin": req.control_margin,
            "spin": spin_of(branch) or rotor_layout.standard_spin(branch.n_rotors),
            "failures": [{"rotor": m.failed, "margin": (m.margin if math.isfinite(m.margin) else None),
                          "roll": _finite(m.axis_margins["roll"]), "pitch": _finite(m.axis_margins["pitch"]),
                          "yaw": _finite(m.axis_margins["yaw"]), "held": m.recoverable, "reason": m.reason()}
                         for m in fm],
            "held": sum(m.recoverable for m in fm)}


def _finite(v: float) -> float | None:
    return float(v) if math.isfinite(v) else None


# the electric rotor drive sized for the maximum thrust ---------------------------------------------------------
def sized_electric_drive(hover: Mapping[str, Any], ratio: Any, eta: Any, geared: bool, n_rotors: int, P: Any,
                         thrust_ratio: Any) -> dict[str, Any]:
    """Motors, gearboxes and ESC sized for every rotor at ``thrust_ratio`` times its hover thrust.

    hover: :func:`blocks.hover_rotor` at the design gross mass; ratio, eta the gear ratio and efficiency. The
    fixed-pitch rotor at tau T_h turns at sqrt(tau) Omega_h with torque tau Q_h (rotor_layout: constant C_T,
    C_Q); the motor (Eq 23) and gearbox (Eq 37) are sized by its torque, the ESC (Eq 52) by its power. Returns
    the sizing (:func:`blocks.electric_drive_sizing` at the maximum), the hover drive with its electrics, and
    the maximum-thrust point (``max_thrust.*``).
    """
    from hybridopt.architectures import blocks  # blocks imports nothing of this module's callers

    drive = blocks.electric_drive(hover["rotor_torque"], hover["rotor_speed"], ratio, eta, n_rotors, P)
    top = blocks.electric_drive(thrust_ratio * hover["rotor_torque"], sqrt(thrust_ratio) * hover["rotor_speed"],
                                ratio, eta, n_rotors, P)
    sz = blocks.electric_drive_sizing(top["motor_torque"], top["motor_speed"], ratio, geared,
                                      top["esc_output_power"], P)
    hov = blocks.motor_electrics(drive["motor_torque"], drive["motor_speed"], sz["motor_torque_constant"], P)
    return {"drive": drive, "sizing": sz, "hover_electrics": hov,
            "max_thrust.motor_torque": top["motor_torque"], "max_thrust.motor_current": sz["motor_current"],
            "max_thrust.motor_speed": top["motor_speed"], "max_thrust.battery_power": top["esc_input_power"]}


def rotor_power(u: Any, hover: Mapping[str, Any], ratio: Any, eta: Any, P: Any) -> Any:
    """ESC input power [W] of one rotor's drive at thrust u T_h (u = thrust / hover thrust, fixed pitch)."""
    from hybridopt.architectures import blocks

    # sqrt(u + 1e-9): a working rotor at exactly zero thrust has a finite derivative
    return blocks.electric_drive(u * hover["rotor_torque"], sqrt(u + 1e-9) * hover["rotor_speed"], ratio, eta, 1,
                                 P)["esc_input_power"]


#: the emergency descent after an engine failure: its rate [m/s], flown at the hover power (conservative: a slow
#: descent needs a little less; 2 m/s stays far below the vortex-ring onset of these disk loadings)
ENGINE_OUT_DESCENT_RATE = 2.0


def requirements_block(nlp: NLP, branch: Any, req: Requirements, d: Mapping[str, Any], battery_mass: Any, P: Any,
                       *, supply: Any = None, guess_current: float = 20.0) -> None:
    """The rows of the requirements on a design whose every rotor has its own electric drive.

    d: the design quantities (``thrust_ratio``, ``max_thrust.*``, ``hover.rotor_torque``, ``hover.rotor_speed``,
    ``gear_ratio``, ``gear_efficiency``, ``hover.esc_input_power``) [SI]; battery_mass [kg]; supply [W]: the
    power another source delivers beside the battery (the hybrid's generator at its hover rating), None for a
    battery only. Rows: the motor current at the maximum thrust within i_m,max (Table 2); with
    ``thrust_to_weight`` the power of every rotor at that thrust (battery only: its discharge with C-rate and
    current, :func:`blocks.battery_block`; with a generator: the battery's share within its power limit
    U_c^2/(4 R_c) per cell, Eq 42); with ``rotor_out`` the allocations (:func:`allocation_block`) and the
    zero-moment hover's power within the same limit; with ``engine_out`` :func:`engine_out_block`.
    """
    from hybridopt.architectures import blocks

    if req.engine_out:
        engine_out_block(nlp, req, d["hover.esc_input_power"], battery_mass, P, guess_current)
    if not req.sizes_thrust:
        return
    tau = d["thrust_ratio"]
    nlp.bound("max_thrust.motor_current_limit", P.motor_current_max - d["max_thrust.motor_current"], lb=0.0,
              scale=100.0, doc="motor current at the maximum thrust <= i_m,max (Table 2)")
    hover = {"rotor_torque": d["hover.rotor_torque"], "rotor_speed": d["hover.rotor_speed"]}
    ratio, eta, n = d["gear_ratio"], d["gear_efficiency"], branch.n_rotors
    # the battery's power limit times its cells: finite at a battery mass of 0 (the hybrid's gamma = 0 family)
    battery_max = P.cell_voltage**2 / (4 * P.cell_resistance) * battery_mass / P.cell_mass
    other = 0.0 if supply is None else supply
    scale = 1e5  # W: the order of these vehicles' hover power
    if req.thrust_to_weight > 1.0:
        power = n * rotor_power(req.thrust_to_weight, hover, ratio, eta, P)
        nlp.output("thrust_to_weight.power", power, "power")
        if supply is None:
            bb = blocks.battery_block(nlp, "thrust_to_weight", power, battery_mass, P, guess_current)
            nlp.output("thrust_to_weight.c_rate", bb["c_rate"], "c_rate")
        else:
            nlp.bound("thrust_to_weight.battery_power", battery_max + other - power, lb=0.0, scale=scale,
                      doc="every rotor at thrust_to_weight: generator + battery power limit")

    def hover_power(u: list[Any]) -> tuple[float, float, Any, float]:
        p = sum(rotor_power(x, hover, ratio, eta, P) for x in u if not isinstance(x, float))
        return 0.0, math.inf, battery_max + other - p, scale

    allocation_block(nlp, branch, req, tau, hover_power)


def engine_out_block(nlp: NLP, req: Requirements, hover_power: Any, battery_mass: Any, P: Any,
                     guess_current: float) -> None:
    """The battery alone carries the emergency segment after an engine failure at the design gross mass.

    hover_power [W]: the ESC input power of the hover at the design mass and condition (all of it, from the
    battery). The segment lasts t_eo = engine_out_hover + engine_out_descent / ENGINE_OUT_DESCENT_RATE [s] at that
    power. Rows (:func:`blocks.battery_block` at ``engine_out``): the cell current of Eq 41 on its lower root,
    the C-rate (Eq 47-48) at that current, and ``engine_out.energy``: the discharge time Q_c/i_c >= t_eo.
    """
    from hybridopt.architectures import blocks

    t_eo = req.engine_out_hover + req.engine_out_descent / ENGINE_OUT_DESCENT_RATE
    bb = blocks.battery_block(nlp, "engine_out", hover_power, battery_mass + 1e-9, P, guess_current)
    nlp.bound("engine_out.energy", bb["discharge_time"] - t_eo, lb=0.0, scale=max(t_eo, 1.0),
              doc="the battery alone carries the engine-out segment (hover and descent at hover power)")
    nlp.output("engine_out.discharge_time", bb["discharge_time"], "time")
    nlp.output("engine_out.c_rate", bb["c_rate"], "c_rate")
    nlp.output("engine_out.segment_time", t_eo + 0 * bb["discharge_time"], "time")


def spins_for(n_rotors: int, spins: Any) -> list[str]:
    """The spin patterns of ``spins`` that fit ``n_rotors`` (``standard`` fits every even count)."""
    return [s if s == SPIN_STANDARD else s.upper() for s in spins
            if s == SPIN_STANDARD or len(s) == n_rotors]
