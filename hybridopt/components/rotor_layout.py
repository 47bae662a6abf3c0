"""Rotor layout, spin pattern and control allocation of a multirotor in hover (rotor failures).

A rigid body in static hover, no ground effect, rotors in one plane on arms at equal angles around the hub.
Body axes: x forward, y right, z down; the arm of rotor ``i`` (numbered from 1, counted clockwise seen from
above, rotor 1 on the nose) points at ``phi_i = phi_0 + 2 pi (i-1)/N``. Rotor ``i`` at ``d (cos phi_i,
sin phi_i, 0)`` with thrust ``f_i`` up (along -z) gives the body the force and moments (Du, Quan, Yang, Cai 2015,
Eq 2; arXiv 1403.5986)::

    T = sum f_i,  L = -sum d sin(phi_i) f_i,  M = sum d cos(phi_i) f_i,  N = -sum s_i k_i f_i

``[T, L, M, N] = B f`` with ``B`` the *control effectiveness matrix*. ``s_i = +1`` for a rotor spinning
clockwise seen from above ("P"), ``-1`` counter-clockwise ("N"); its drag torque on the airframe is the
opposite of its spin. ``k_i = Q_i/T_i`` [m] is the rotor's torque per thrust from the rotor model
(``rotor.torque``, Eq 13): for a fixed-pitch rotor in hover ``C_T`` and ``C_Q`` are constants, so ``Q = k T``
exactly and ``k = R C_Q/C_T`` (``yaw_torque_coefficient``).

Controllability with a rotor out (Du et al.): with each thrust in ``[0, f_max,i]`` (0 for the failed rotor) the
attainable set ``Omega = {B f}`` is a convex polytope; the hover ``G = [W, 0, 0, 0]`` is controllable when it is
in the interior of ``Omega``. A hover held only on the boundary (a rotor at 0 or at its limit with no other
way to make some moment) does not count. We measure the distance to the boundary as a *control margin*: the
largest ``t`` such that every corner of the moment box ``[W, +-t a_L, +-t a_M, +-t a_N]`` is attainable, with
``a_X`` the half-width of moment ``X``'s attainable interval with all rotors working (``moment_extents``). The
box scales with each axis, so the margin does not depend on the arm length or ``k``, only on the arm angles, the
spin pattern and the ratio ``f_max/f_hover``. One small linear program per corner (``control_margin``), solved
by HiGHS through CasADi's ``conic`` interface (no dependency beyond CasADi); the tests compare with scipy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from itertools import product

import casadi as ca
import numpy as np

from hybridopt.util.elementary import Scalar, cos, sin

AXES = ("roll", "pitch", "yaw")
DEFAULT_CLEARANCE = 0.1  # tip-to-tip gap of neighbouring rotors as a fraction of the radius
DEFAULT_CONTROL_MARGIN = 0.05  # of the all-rotors attainable moment of each axis (issue 28)
_SPIN_SIGN = {"P": 1, "N": -1}


def arm_angles(n_rotors: int, *, offset: float = 0.0) -> np.ndarray:
    """Arm angles ``phi_i = offset + 2 pi (i-1)/N`` [rad], clockwise from the nose seen from above.

    n_rotors N [-], offset phi_0 [rad]. Equal spacing (the report's quadrotor, hexa- and octocopter).
    """
    if n_rotors < 1:
        raise ValueError(f"n_rotors must be positive, got {n_rotors}")
    return offset + 2 * math.pi * np.arange(n_rotors) / n_rotors


def arm_length(radius: Scalar, n_rotors: int, *, clearance: float = DEFAULT_CLEARANCE) -> Scalar:
    """Hub-to-rotor distance d [m] at which neighbouring rotor disks are ``clearance R`` apart tip to tip.

    Neighbouring hubs are a chord ``2 d sin(pi/N)`` apart, which must be ``(2 + c) R``:
    ``d = (2 + c) R / (2 sin(pi/N))``. radius R [m], n_rotors N [-] (>= 2), clearance c [-] (of R).
    """
    if n_rotors < 2:
        raise ValueError(f"an arm length needs at least 2 rotors, got {n_rotors}")
    return (2 + clearance) * radius / (2 * math.sin(math.pi / n_rotors))


def standard_spin(n_rotors: int) -> str:
    """The standard alternating pattern ``PNPN...`` of an even rotor count (neighbours spin oppositely)."""
    if n_rotors % 2:
        raise ValueError(f"the alternating spin pattern needs an even rotor count, got {n_rotors}")
    return "PN" * (n_rotors // 2)


def spin_signs(n_rotors: int, spin: str | None = None) -> tuple[int, ...]:
    """Spin signs ``s_i`` (+1 clockwise "P", -1 counter-clockwise "N" seen from above) of a pattern.

    spin: a string of ``P``/``N`` of length ``n_rotors`` (``"PPNNPN"``), None for ``standard_spin``.
    """
    pattern = standard_spin(n_rotors) if spin is None else spin.upper()
    if len(pattern) != n_rotors or set(pattern) - set(_SPIN_SIGN):
        raise ValueError(f"spin pattern {spin!r}: needs {n_rotors} letters P or N")
    return tuple(_SPIN_SIGN[c] for c in pattern)


def yaw_torque_coefficient(rotor_torque: Scalar, thrust: Scalar) -> Scalar:
    """Torque per thrust k = Q/T [m] of a rotor at its operating point (Q from Eq 13, ``rotor.torque``).

    rotor_torque Q [N m], thrust T [N]. For a fixed-pitch rotor in hover C_T and C_Q are constant, so the hover
    value holds at every thrust of that rotor.
    """
    return rotor_torque / thrust


def moments(thrusts: Sequence[Scalar], angles: Sequence[float], arm: Scalar, spin: Sequence[int],
            k_yaw: Scalar) -> tuple[Scalar, Scalar, Scalar, Scalar]:
    """Total thrust T [N] and body moments L, M, N [N m] of rotor thrusts ``f_i`` (Du et al. Eq 2).

    thrusts f_i [N] (floats or CasADi symbols), angles phi_i [rad], arm d [m], spin s_i [-], k_yaw k [m].
    """
    total = sum(thrusts)
    roll = -sum(arm * sin(p) * f for p, f in zip(angles, thrusts, strict=True))
    pitch = sum(arm * cos(p) * f for p, f in zip(angles, thrusts, strict=True))
    yaw = -sum(s * k_yaw * f for s, f in zip(spin, thrusts, strict=True))
    return total, roll, pitch, yaw


def effectiveness_matrix(angles: Sequence[float], arm: float, spin: Sequence[int], k_yaw: float) -> np.ndarray:
    """Control effectiveness matrix B (4 x N) with ``[T, L, M, N] = B f`` (Du et al. Eq 2).

    angles phi_i [rad], arm d [m], spin s_i [-], k_yaw k [m]. Rows: thrust [-], roll, pitch, yaw [m].
    """
    phi = np.asarray(angles, dtype=float)
    return np.vstack([np.ones_like(phi), -arm * np.sin(phi), arm * np.cos(phi),
                      -k_yaw * np.asarray(spin, dtype=float)])


def moment_extents(B: np.ndarray, f_max: Sequence[float]) -> np.ndarray:
    """Half-widths a_L, a_M, a_N [N m] of the attainable roll, pitch and yaw intervals with all rotors working.

    ``a_X = 1/2 sum_i |B_Xi| f_max,i`` (each moment alone over the box ``0 <= f_i <= f_max,i``). B the
    effectiveness matrix, f_max [N].
    """
    return 0.5 * np.abs(B[1:]) @ np.asarray(f_max, dtype=float)


@lru_cache(maxsize=32)
def _lp_solver(n_rotors: int) -> ca.Function:
    """HiGHS (CasADi ``conic``) for: minimise -t s.t. B f - c t = G, 0 <= f <= f_max, over x = [f, t]."""
    a = ca.Sparsity.dense(4, n_rotors + 1)
    h = ca.Sparsity(n_rotors + 1, n_rotors + 1)
    opts = {"highs": {"output_flag": False}, "error_on_fail": False}
    return ca.conic("rotor_out_lp", "highs", {"a": a, "h": h}, opts)


@dataclass(frozen=True)
class CornerLP:
    """The largest ``t`` with ``G + t c`` attainable, and the allocation there (None: no ``t`` at all)."""

    t: float | None
    thrusts: np.ndarray | None


def max_along(B: np.ndarray, f_max: Sequence[float], G: Sequence[float], c: Sequence[float], *,
              t_max: float = 10.0) -> CornerLP:
    """Largest ``t`` in ``[-t_max, t_max]`` with ``G + t c = B f`` for some ``0 <= f <= f_max`` (one LP).

    B (4 x N), f_max [N], G the required [T, L, M, N], c a direction of moments. Variables are scaled by the
    largest f_max; the rows by their norms (order one for HiGHS).
    """
    n = B.shape[1]
    scale = float(np.max(f_max))
    A = np.hstack([B * scale, -np.asarray(c, dtype=float)[:, None]])
    row = np.linalg.norm(A, axis=1)
    row[row == 0] = 1.0
    A = A / row[:, None]
    b = np.asarray(G, dtype=float) / row
    g = np.zeros(n + 1)
    g[-1] = -1.0
    lbx = np.append(np.zeros(n), -t_max)
    ubx = np.append(np.asarray(f_max, dtype=float) / scale, t_max)
    sol = _lp_solver(n)(h=ca.DM(n + 1, n + 1), g=g, a=A, lba=b, uba=b, lbx=lbx, ubx=ubx)
    if not _lp_solver(n).stats()["success"]:
        return CornerLP(None, None)
    x = np.asarray(sol["x"]).ravel()
    return CornerLP(float(x[-1]), x[:n] * scale)


@dataclass(frozen=True)
class FailureMargin:
    """Control authority of a hover with one rotor out (``failed``, numbered from 1; 0: all rotors working).

    margin: the largest fraction t of the all-rotors moment half-widths such that every corner of the box
    ``+-t (a_L, a_M, a_N)`` is attainable at hover thrust (-inf: the hover itself is not attainable).
    axis_margins: the same along each axis alone (roll, pitch, yaw). worst_corner: the signs of the limiting
    corner; thrusts [N]: the allocation there; limiting_axis: the axis whose margin is smallest.
    """

    failed: int
    margin: float
    axis_margins: dict[str, float]
    worst_corner: tuple[int, int, int] | None
    thrusts: np.ndarray | None
    limiting_axis: str
    required: float = DEFAULT_CONTROL_MARGIN
    extents: np.ndarray = field(default_factory=lambda: np.zeros(3))

    @property
    def recoverable(self) -> bool:
        """True if the margin reaches the required control margin."""
        return self.margin >= self.required - 1e-9

    def reason(self) -> str:
        """The failure in words: ``rotor 3 out: no allocation holds yaw`` (empty when recoverable)."""
        if self.recoverable:
            return ""
        who = f"rotor {self.failed} out" if self.failed else "all rotors working"
        if not math.isfinite(self.margin):
            return f"{who}: no allocation holds {self.limiting_axis}"
        return (f"{who}: no allocation holds {self.limiting_axis} with the {self.required:.0%} control margin "
                f"(margin {max(self.margin, 0.0) + 0.0:.1%})")


def control_margin(B: np.ndarray, f_max: Sequence[float], weight: float, *, failed: int = 0,
                   required: float = DEFAULT_CONTROL_MARGIN) -> FailureMargin:
    """Control margin of the hover of ``weight`` [N] with rotor ``failed`` out (1-based; 0 for none).

    B (4 x N) effectiveness matrix, f_max [N] each rotor's maximum thrust with all working, required [-] the
    control margin that counts as held. One LP per corner of the moment box and per axis (``max_along``).
    """
    f_max = np.asarray(f_max, dtype=float)
    extents = moment_extents(B, f_max)
    f_lim = f_max.copy()
    if failed:
        f_lim[failed - 1] = 0.0
    G = np.array([weight, 0.0, 0.0, 0.0])
    axis = {}
    for i, name in enumerate(AXES):
        ts = []
        for sign in (1, -1):
            c = np.zeros(4)
            c[i + 1] = sign * extents[i]
            ts.append(max_along(B, f_lim, G, c).t)
        axis[name] = -math.inf if None in ts else min(ts)
    worst = box_margin(B, f_lim, G, extents)
    if math.isfinite(worst[0]):
        low = min(axis.values())
        limiting = _and([a for a in AXES if axis[a] <= low + 1e-9])
    else:
        limiting = _hover_blocker(B, f_lim, G)
    return FailureMargin(failed, worst[0], axis, worst[1], worst[2], limiting, required, extents)


def _and(names: Sequence[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _hover_blocker(B: np.ndarray, f_lim: np.ndarray, G: np.ndarray) -> str:
    """The moments whose zero row makes the hover unattainable: the axes whose row, left out, lets it hold."""
    freed = []
    for i, name in enumerate(AXES):
        B_free = B.copy()
        B_free[i + 1] = 0.0
        if max_along(B_free, f_lim, G, np.zeros(4)).t is not None:
            freed.append(name)
    return _and(freed) if freed else "the hover with zero roll, pitch and yaw together"


def box_margin(B: np.ndarray, f_lim: np.ndarray, G: np.ndarray, extents: np.ndarray
               ) -> tuple[float, tuple[int, int, int] | None, np.ndarray | None]:
    """(margin, limiting corner, allocation there): the smallest of the eight corner LPs (-inf: one has none).

    B (4 x N), f_lim [N] the thrust limits (0 at a failed rotor), G the required [T, L, M, N], extents the
    moment half-widths a_L, a_M, a_N [N m] the corners are fractions of.
    """
    worst: tuple[float, tuple[int, int, int] | None, np.ndarray | None] = (math.inf, None, None)
    for corner in product((1, -1), repeat=3):
        res = max_along(B, f_lim, G, np.concatenate([[0.0], np.array(corner) * extents]))
        t = -math.inf if res.t is None else res.t
        if t < worst[0]:
            worst = (t, corner, res.thrusts)
    return worst


def failure_margins(n_rotors: int, thrust_ratio: float, *, spin: str | None = None,
                    required: float = DEFAULT_CONTROL_MARGIN, arm: float = 1.0, k_yaw: float = 0.05,
                    weight: float = 1.0) -> list[FailureMargin]:
    """Control margins of every single-rotor failure of an equally spaced layout.

    n_rotors N, thrust_ratio f_max/f_hover [-] of every rotor (f_hover = weight/N), spin pattern (None:
    standard), arm d [m], k_yaw [m], weight [N]. The margins do not depend on arm, k_yaw or weight.
    """
    B = effectiveness_matrix(arm_angles(n_rotors), arm, spin_signs(n_rotors, spin), k_yaw)
    f_max = np.full(n_rotors, thrust_ratio * weight / n_rotors)
    return [control_margin(B, f_max, weight, failed=i, required=required) for i in range(1, n_rotors + 1)]


#: the signed permutations of the body axes (x, y): the rotations by multiples of 90 degrees and the mirror
#: images about the axes and the diagonals; the candidate symmetries of the moment box
_AXIS_MAPS = [np.array(m, dtype=float) for m in (
    ((1, 0), (0, 1)), ((0, -1), (1, 0)), ((-1, 0), (0, -1)), ((0, 1), (-1, 0)),
    ((1, 0), (0, -1)), ((-1, 0), (0, 1)), ((0, 1), (1, 0)), ((0, -1), (-1, 0)))]


def symmetric_failures(n_rotors: int, spin: str | None = None) -> list[list[int]]:
    """Classes of single-rotor failures with equal control margins by symmetry (1-based rotor numbers).

    A map of the body axes (a rotation by a multiple of 90 degrees or a mirror image about an axis or a
    diagonal) is a symmetry of the failure problem if it maps the arms onto arms, keeps the spin pattern up to
    a reversal of every spin (a yaw moment's mirror image: the moment box is symmetric in yaw) and maps the
    roll/pitch box onto itself (a map that swaps roll and pitch only where a_L = a_M). A rotation by one arm
    of an octocopter (45 degrees) is not one: the box's corners are in the body axes. One failure per class is
    enough to check.
    """
    s = spin_signs(n_rotors, spin)
    phi = arm_angles(n_rotors)
    pos = np.c_[np.cos(phi), np.sin(phi)]
    extents = moment_extents(effectiveness_matrix(phi, 1.0, s, 1.0), np.ones(n_rotors))
    perms = []
    for R in _AXIS_MAPS:
        if R[0, 0] == 0 and abs(extents[0] - extents[1]) > 1e-9 * max(extents[:2]):
            continue  # swaps roll and pitch, whose half-widths differ
        image = pos @ R.T
        match = [int(np.argmin(np.linalg.norm(pos - q, axis=1))) for q in image]
        if any(np.linalg.norm(pos[j] - q) > 1e-9 for j, q in zip(match, image, strict=True)):
            continue
        mapped = tuple(s[match[i]] for i in range(n_rotors))
        if mapped == s or mapped == tuple(-x for x in s):
            perms.append(match)
    classes: list[list[int]] = []
    seen: set[int] = set()
    for i in range(n_rotors):
        if i not in seen:
            orbit = _orbit(i, perms)
            seen.update(orbit)
            classes.append([k + 1 for k in sorted(orbit)])
    return classes


def _orbit(i: int, perms: Sequence[Sequence[int]]) -> set[int]:
    """The rotors that the permutations ``perms`` (and their compositions) map rotor ``i`` to."""
    orbit, todo = {i}, [i]
    while todo:
        k = todo.pop()
        for m in perms:
            if m[k] not in orbit:
                orbit.add(m[k])
                todo.append(m[k])
    return orbit
