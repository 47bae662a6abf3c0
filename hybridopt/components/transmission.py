"""Three-stage H-type and X-type transmissions of the IC-engine quadrotor (ARL-CR-0850 Sec 3.1.5).

One engine drives four rotors through three gear stages (Fig 29). Ratio convention as in
:mod:`hybridopt.components.gears` (Eq 29, MODEL_NOTES E5): ``n = output speed / input speed``, so a
reduction has ``n < 1``; the overall ratio is ``n = n_I n_II n_III`` with ``Omega_r = n Omega_e`` (Eq 76).

- H-type: stages I and II are power dividers (one input gear, two output gears), stage III is an ordinary
  stage; multiplicities 1/2/4 (Eq 77-a).
- X-type: stages I and III are ordinary stages, stage II is a 1:1 face-gear power divider (one input pinion,
  four output pinions, ``n_II = 1``); multiplicities 1/1/4 (Eq 78-a).

Each stage mass is Eq 37 at that stage's design input torque, written in engine power ``P_e`` [W] and engine
speed ``Omega_e`` [rad/s] (Eqs 77-b, 78-b). The stage input powers are ``P_e``, ``P_e/2``, ``P_e/4`` (H) and
``P_e``, ``P_e``, ``P_e/4`` (X) as the report states, i.e. without the upstream stage losses. The three stages
always exist (they distribute the power): no ratio-1 mass dropout and efficiency ``0.97^3`` (Eq 83,
MODEL_NOTES D9). The ``rho`` of Eqs 77/78 is the gear density, ``rho pi kappa = k_gear`` = 0.01123 kg/(N m)
(MODEL_NOTES E7).

The mass functions are pure and work on floats, numpy arrays and CasADi symbols alike. The minimum-mass stage
split for a given overall ratio (Eqs 79-81) is solved by :func:`minimum_mass_split` (a small CasADi/IPOPT
NLP, built once per layout) and, as an independent check, by the brute-force grid search
:func:`minimum_mass_split_grid`. The report calls the search non-convex, and it is in the plain ratios; but
every stage mass is a posynomial of the stage ratios (positive coefficients, e.g. (1 + n)(1 + 2/n^2) =
1 + n + 2/n + 2/n^2) and Eq 76 and the bounds of Eq 81 are monomial, so in the log ratios it is a geometric
program: convex, one minimum. The NLP is posed in log ratios and keeps a few starts anyway, as a safeguard.

Derivation check of Eqs 77-b/78-b (all consistent with Eqs 32-37): a mesh of ratio ``n`` carrying pinion
torque ``TQ`` needs ``b R_p^2 = kappa (1 + n) TQ`` and weighs ``rho_g pi b (R_p^2 + R_g^2)`` with
``R_g = R_p/n``. A divider with ``k`` output gears shares the tooth load among ``k`` meshes (``TQ/k`` each)
and carries ``k`` output gears: ``rho_g pi kappa (TQ/k)(1 + n)(1 + k/n^2)`` - Eq 77-b stages I and II with
``k = 2``. X-type stage II (our reading; the report gives only the result): the face gear is the smallest
that fits pinions 45 deg apart (four outputs at 90 deg, the input between two of them),
``R_p = sin(pi/8) (R_g + R_p)``, so its mesh ratio is ``n_f = sin(pi/8)/(1 - sin(pi/8))``; ``1 + n_f`` and
``1/n_f = 1/sin(pi/8) - 1`` are Eq 78-b's factors, and the ``2`` fits the input pinion plus four output
pinions each sized for a quarter of the load.

Misprints found: none in Eqs 76-83. (Text only: the stage layouts are in Fig 29, not "Fig. 28" as the
paragraph after Eq 77-b says; the prose thresholds "n < 0.2 (H) / n < 0.3 (X)" for all-reduction splits are
read from the figures and are approximate - the model's first-stage crossing is at n ~0.21 (H) and ~0.30 (X).)

References: ARL-CR-0850 (DeSmidt 2020), Sec 2.1.5 (Eq 37), Sec 3.1.5 (Eqs 76-83, Table 4, Figs 30-33).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from hybridopt.components.gears import _K_GEAR, stage_mass
from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.util.elementary import Scalar

LAYOUTS = ("H", "X")
MULTIPLICITIES = {"H": (1, 2, 4), "X": (1, 1, 4)}
"""Number of gearboxes of stages I, II, III (Eqs 77-a, 78-a); the last entry is the rotor count N_r = 4."""
X_STAGE_II_RATIO = 1.0
"""Ratio of the X-type face-gear stage II (Sec 3.1.5: input and output pinions of one size)."""
_SIN_PI_8 = math.sin(math.pi / 8)


def _divider_mass(torque_in: Scalar, ratio: Scalar, n_outputs: int, *, k_gear: float) -> Scalar:
    """Mass [kg] of a power-dividing stage with ``n_outputs`` output gears (Eq 37 with the load shared).

    k_gear (TQ_in/k)(1 + n)(1 + k/n^2); equals :func:`gears.stage_mass` for ``n_outputs == 1``.
    """
    return k_gear * (torque_in / n_outputs) * (1 + ratio) * (1 + n_outputs / ratio**2)


# --------------------------------------------------------------------------------------------- kinematics


def overall_ratio(n_i: Scalar, n_ii: Scalar, n_iii: Scalar) -> Scalar:
    """Overall transmission ratio n = n_I n_II n_III [-] (Eq 76)."""
    return n_i * n_ii * n_iii


def rotor_speed(engine_speed: Scalar, ratio: Scalar) -> Scalar:
    """Rotor speed Omega_r = n Omega_e [rad/s] (Eq 76). engine_speed [rad/s], ratio overall n [-]."""
    return ratio * engine_speed


def ratio_split_residual(ratio: Scalar, n_i: Scalar, n_ii: Scalar, n_iii: Scalar) -> Scalar:
    """Residual n - n_I n_II n_III [-] of the stage split (Eq 76, Eqs 79/80 constraint); 0 when consistent."""
    return ratio - overall_ratio(n_i, n_ii, n_iii)


def efficiency(eta_i: Scalar = _P.gear_efficiency, eta_ii: Scalar = _P.gear_efficiency,
               eta_iii: Scalar = _P.gear_efficiency) -> Scalar:
    """Overall transmission efficiency eta_gb = eta_I eta_II eta_III [-] (Eq 83): 0.97^3 = 0.912673.

    All three stages always exist (MODEL_NOTES D9), so there is no ratio-1 efficiency exception here.
    """
    return eta_i * eta_ii * eta_iii


def engine_power(rotor_power: Scalar, *, n_rotors: float = 4.0, eta_gb: Scalar | None = None) -> Scalar:
    """Engine output power P_e = N_r P_r / eta_gb [W] for rotor power ``rotor_power`` [W] per rotor (Eq 82-b).

    n_rotors N_r [-]; eta_gb overall transmission efficiency [-], default :func:`efficiency` (0.97^3).
    """
    eta = efficiency() if eta_gb is None else eta_gb
    return n_rotors * rotor_power / eta


# ------------------------------------------------------------------------------------------ stage masses


def h_stage_masses(n_i: Scalar, n_ii: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *,
                   k_gear: float = _K_GEAR) -> tuple[Scalar, Scalar, Scalar]:
    """Masses [kg] of ONE gearbox of each stage (m_I,H, m_II,H, m_III,H) of the H-type transmission (Eq 77-b).

    n_i, n_ii, n_iii stage ratios [-]; power engine power P_e [W]; speed engine speed Omega_e [rad/s];
    k_gear rho_g pi kappa [kg/(N m)].

    - m_I,H = k P_e/(2 Omega_e) (1 + n_I)(1 + 2/n_I^2): divider, input torque P_e/Omega_e, two outputs;
    - m_II,H = k P_e/(4 Omega_e) (1 + n_II)/n_I (1 + 2/n_II^2): divider, input torque P_e/(2 n_I Omega_e);
    - m_III,H = k P_e/(4 Omega_e) (1 + n_III)/(n_I n_II) (1 + 1/n_III^2): Eq 37 at P_e/(4 n_I n_II Omega_e).
    """
    torque = power / speed
    m_i = _divider_mass(torque, n_i, 2, k_gear=k_gear)
    m_ii = _divider_mass(torque / (2 * n_i), n_ii, 2, k_gear=k_gear)
    m_iii = stage_mass(torque / (4 * n_i * n_ii), n_iii, k_gear=k_gear)
    return m_i, m_ii, m_iii


def h_mass(n_i: Scalar, n_ii: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *,
           k_gear: float = _K_GEAR) -> Scalar:
    """Total H-type transmission mass m_gb,H = m_I + 2 m_II + 4 m_III [kg] (Eq 77-a); arguments as
    :func:`h_stage_masses`."""
    m_i, m_ii, m_iii = h_stage_masses(n_i, n_ii, n_iii, power, speed, k_gear=k_gear)
    return m_i + 2 * m_ii + 4 * m_iii


def x_stage_masses(n_i: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *,
                   k_gear: float = _K_GEAR) -> tuple[Scalar, Scalar, Scalar]:
    """Masses [kg] of ONE gearbox of each stage (m_I,X, m_II,X, m_III,X) of the X-type transmission (Eq 78-b).

    n_i, n_iii stage ratios [-] (stage II is 1:1, :data:`X_STAGE_II_RATIO`); power P_e [W]; speed
    Omega_e [rad/s]; k_gear rho_g pi kappa [kg/(N m)]. With s = sin(pi/8):

    - m_I,X = k P_e/Omega_e (1 + n_I)(1 + 1/n_I^2): Eq 37 at the engine torque;
    - m_II,X = k P_e/(n_I Omega_e) (1 + s/(1 - s))(2 + (1/s - 1)^2): face-gear divider;
    - m_III,X = k P_e/(4 Omega_e) (1 + n_III)/n_I (1 + 1/n_III^2): Eq 37 at P_e/(4 n_I Omega_e).
    """
    torque = power / speed
    m_i = stage_mass(torque, n_i, k_gear=k_gear)
    m_ii = k_gear * torque / n_i * (1 + _SIN_PI_8 / (1 - _SIN_PI_8)) * (2 + (1 / _SIN_PI_8 - 1) ** 2)
    m_iii = stage_mass(torque / (4 * n_i), n_iii, k_gear=k_gear)
    return m_i, m_ii, m_iii


def x_mass(n_i: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *, k_gear: float = _K_GEAR) -> Scalar:
    """Total X-type transmission mass m_gb,X = m_I + m_II + 4 m_III [kg] (Eq 78-a); arguments as
    :func:`x_stage_masses`."""
    m_i, m_ii, m_iii = x_stage_masses(n_i, n_iii, power, speed, k_gear=k_gear)
    return m_i + m_ii + 4 * m_iii


def stage_masses(layout: str, n_i: Scalar, n_ii: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *,
                 k_gear: float = _K_GEAR) -> tuple[Scalar, Scalar, Scalar]:
    """Per-gearbox stage masses [kg] of ``layout`` "H" or "X" (for "X", ``n_ii`` is ignored: it is 1)."""
    if _check_layout(layout) == "H":
        return h_stage_masses(n_i, n_ii, n_iii, power, speed, k_gear=k_gear)
    return x_stage_masses(n_i, n_iii, power, speed, k_gear=k_gear)


def total_mass(layout: str, n_i: Scalar, n_ii: Scalar, n_iii: Scalar, power: Scalar, speed: Scalar, *,
               k_gear: float = _K_GEAR) -> Scalar:
    """Total transmission mass [kg] of ``layout`` "H" (Eq 77-a) or "X" (Eq 78-a; ``n_ii`` ignored)."""
    m = stage_masses(layout, n_i, n_ii, n_iii, power, speed, k_gear=k_gear)
    c = MULTIPLICITIES[layout]
    return c[0] * m[0] + c[1] * m[1] + c[2] * m[2]


def _check_layout(layout: str) -> str:
    if layout not in LAYOUTS:
        raise ValueError(f"unknown transmission layout {layout!r}; expected one of {LAYOUTS}")
    return layout


# ------------------------------------------------------------------------------- minimum-mass stage split


@dataclass(frozen=True)
class TransmissionSplit:
    """A stage split of a three-stage transmission and its masses (result of the Eqs 79-81 search).

    stage_ratios (n_I, n_II, n_III) [-]; stage_masses mass of ONE gearbox per stage [kg]; multiplicities
    gearboxes per stage; total_mass [kg]; status solver/search status text; success True if a split within
    the bounds was found. An infeasible request has NaN ratios and masses and ``success=False``.
    """

    layout: str
    ratio: float
    power: float
    speed: float
    stage_ratios: tuple[float, float, float]
    stage_masses: tuple[float, float, float]
    multiplicities: tuple[int, int, int]
    total_mass: float
    status: str
    success: bool

    @property
    def stage_total_masses(self) -> tuple[float, float, float]:
        """Mass of all gearboxes of each stage [kg] (stage mass times multiplicity)."""
        return tuple(m * c for m, c in zip(self.stage_masses, self.multiplicities, strict=True))


def ratio_range(layout: str = "H", *, ratio_min: float = _P.stage_ratio_min,
                ratio_max: float = _P.stage_ratio_max) -> tuple[float, float]:
    """Overall ratios reachable within the stage bounds (Eq 81): [min^3, max^3] (H), [min^2, max^2] (X)."""
    k = 3 if _check_layout(layout) == "H" else 2
    return ratio_min**k, ratio_max**k


def _split(layout: str, n: float, power: float, speed: float, ratios, k_gear: float, status: str,
           success: bool) -> TransmissionSplit:
    ratios = tuple(float(r) for r in ratios)
    masses = tuple(float(m) for m in stage_masses(layout, *ratios, power, speed, k_gear=k_gear))
    c = MULTIPLICITIES[layout]
    total = float(sum(m * ci for m, ci in zip(masses, c, strict=True)))
    return TransmissionSplit(layout, float(n), float(power), float(speed), ratios, masses, c, total, status,
                             success)


def _infeasible(layout: str, n: float, power: float, speed: float, status: str) -> TransmissionSplit:
    nan = float("nan")
    return TransmissionSplit(layout, float(n), float(power), float(speed), (nan, nan, nan), (nan, nan, nan),
                             MULTIPLICITIES[layout], nan, status, False)


def _check_request(layout: str, n: float, power: float, speed: float, ratio_min: float,
                   ratio_max: float) -> str | None:
    """Validate inputs; return an infeasibility message if ``n`` cannot be reached within the bounds."""
    _check_layout(layout)
    if not (power > 0 and speed > 0):
        raise ValueError(f"power and speed must be positive, got power={power!r} W, speed={speed!r} rad/s")
    if not 0 < ratio_min <= ratio_max:
        raise ValueError(f"need 0 < ratio_min <= ratio_max, got {ratio_min!r}, {ratio_max!r}")
    lo, hi = ratio_range(layout, ratio_min=ratio_min, ratio_max=ratio_max)
    if layout == "X" and not ratio_min <= X_STAGE_II_RATIO <= ratio_max:
        return f"infeasible: X-type stage II ratio 1 outside the stage bounds [{ratio_min:g}, {ratio_max:g}]"
    if not (n > 0 and lo * (1 - 1e-12) <= n <= hi * (1 + 1e-12)):
        return (f"infeasible: overall ratio n = {n:g} outside [{lo:g}, {hi:g}] reachable by the "
                f"{layout}-type stages within [{ratio_min:g}, {ratio_max:g}] (Eq 81)")
    return None


_SOLVERS: dict[str, ca.Function] = {}
_IPOPT_OPTIONS = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.tol": 1e-10,
                 "ipopt.honor_original_bounds": "yes"}
_SUCCESS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")


def _solver(layout: str) -> ca.Function:
    """The minimum-mass NLP of ``layout``, built once and cached (Eqs 79/80 in log ratios).

    Variables x = log of the free stage ratios (H: n_I, n_II, n_III; X: n_I, n_III), parameters
    p = [n, P_e, Omega_e, k_gear]; objective total mass / (k_gear P_e / Omega_e) (~10, well scaled);
    constraint sum(x) - log(n) = 0 (Eq 76, linear in log ratios); stage bounds as variable bounds.
    """
    if layout not in _SOLVERS:
        p = ca.MX.sym("p", 4)
        n, power, speed, k_gear = p[0], p[1], p[2], p[3]
        nx = 3 if layout == "H" else 2
        x = ca.MX.sym("x", nx)
        r = ca.exp(x)
        if layout == "H":
            m = h_mass(r[0], r[1], r[2], power, speed, k_gear=k_gear)
        else:
            m = x_mass(r[0], r[1], power, speed, k_gear=k_gear)
        f = m / (k_gear * power / speed)
        g = ca.sum1(x) - ca.log(n)
        _SOLVERS[layout] = ca.nlpsol(f"transmission_split_{layout}", "ipopt",
                                     {"x": x, "p": p, "f": f, "g": g}, _IPOPT_OPTIONS)
    return _SOLVERS[layout]


def _starts(layout: str, n: float, lo: float, hi: float, n_starts: int) -> list[np.ndarray]:
    """Initial log ratios: the equal split plus log-spaced first-stage ratios, the rest split equally."""
    ln_lo, ln_hi, ln_n = math.log(lo), math.log(hi), math.log(n)
    nx = 3 if layout == "H" else 2
    starts = [np.full(nx, ln_n / nx)]
    for x1 in np.linspace(ln_lo, ln_hi, max(n_starts - 1, 0) + 2)[1:-1]:
        rest = np.full(nx - 1, (ln_n - x1) / (nx - 1))
        starts.append(np.concatenate([[x1], rest]))
    return [np.clip(s, ln_lo, ln_hi) for s in starts]


def minimum_mass_split(n: float, power: float, speed: float, layout: str = "H", *,
                       ratio_min: float = _P.stage_ratio_min, ratio_max: float = _P.stage_ratio_max,
                       k_gear: float = _K_GEAR, n_starts: int = 5) -> TransmissionSplit:
    """Minimum-mass stage split of an ``layout`` ("H"/"X") transmission of overall ratio ``n`` (Eqs 79-81).

    n overall ratio [-]; power design engine power P_e [W]; speed design engine speed Omega_e [rad/s];
    ratio_min, ratio_max stage bounds (Eq 81: 0.2, 2.0); k_gear rho_g pi kappa [kg/(N m)]; n_starts
    number of IPOPT starts (the equal split and log-spaced first-stage ratios; the split is non-convex in
    the plain ratios but convex in their logarithms, so the starts are a safeguard). Solved with IPOPT on a
    cached NLP (built once per layout); returns the lightest successful start. For the X layout n_II = 1 is
    fixed. An ``n`` outside the reachable range returns an infeasible :class:`TransmissionSplit`
    (``success=False``) instead of raising.
    """
    msg = _check_request(layout, n, power, speed, ratio_min, ratio_max)
    if msg is not None:
        return _infeasible(layout, n, power, speed, msg)
    solver = _solver(layout)
    ln_lo, ln_hi = math.log(ratio_min), math.log(ratio_max)
    nx = 3 if layout == "H" else 2
    p = [n, power, speed, k_gear]
    best, best_ok, best_status = None, False, ""
    for x0 in _starts(layout, n, ratio_min, ratio_max, n_starts):
        sol = solver(x0=x0, p=p, lbx=[ln_lo] * nx, ubx=[ln_hi] * nx, lbg=0, ubg=0)
        status = solver.stats()["return_status"]
        ok = status in _SUCCESS
        f = float(sol["f"])
        if best is None or (ok and not best_ok) or (ok == best_ok and f < best[0]):
            best, best_ok, best_status = (f, np.exp(np.asarray(sol["x"]).ravel())), ok, status
    # make Eq 76 hold exactly: recompute the free ratio farthest from its bounds from the product
    x = np.log(best[1])
    i = int(np.argmax(np.minimum(x - ln_lo, ln_hi - x)))
    x[i] = math.log(n) - (np.sum(x) - x[i])
    r = np.exp(x)
    ratios = (r[0], r[1], r[2]) if layout == "H" else (r[0], X_STAGE_II_RATIO, r[1])
    return _split(layout, n, power, speed, ratios, k_gear, best_status, best_ok)


def minimum_mass_split_grid(n: float, power: float, speed: float, layout: str = "H", resolution: int = 401,
                            *, ratio_min: float = _P.stage_ratio_min, ratio_max: float = _P.stage_ratio_max,
                            k_gear: float = _K_GEAR, refinements: int = 2) -> TransmissionSplit:
    """Brute-force minimum-mass split (Eqs 79-81) on a dense grid; the independent check of
    :func:`minimum_mass_split`.

    H: a ``resolution`` x ``resolution`` log-spaced grid over (n_II, n_III) in the stage bounds,
    n_I = n/(n_II n_III) (Eq 79), points with n_I out of bounds discarded. X: a log-spaced grid over n_III,
    n_II = 1, n_I = n/n_III (Eq 80). Then ``refinements`` times a grid of the same resolution over +-2 cells
    around the best point. Arguments as :func:`minimum_mass_split`; status ``"grid"``.
    """
    msg = _check_request(layout, n, power, speed, ratio_min, ratio_max)
    if msg is not None:
        return _infeasible(layout, n, power, speed, msg)
    ln_lo, ln_hi = math.log(ratio_min), math.log(ratio_max)
    if resolution < 2:
        raise ValueError(f"resolution must be at least 2, got {resolution!r}")
    centre, half = None, None
    for _ in range(refinements + 1):
        if centre is None:
            axis = [np.linspace(ln_lo, ln_hi, resolution)] * (2 if layout == "H" else 1)
        else:
            axis = [np.linspace(max(c - h, ln_lo), min(c + h, ln_hi), resolution)
                    for c, h in zip(centre, half, strict=True)]
        half = [2 * (a[1] - a[0]) for a in axis]
        if layout == "H":
            x2, x3 = np.meshgrid(axis[0], axis[1], indexing="ij")
            x1 = math.log(n) - x2 - x3
            m = h_mass(np.exp(x1), np.exp(x2), np.exp(x3), power, speed, k_gear=k_gear)
        else:
            x3 = axis[0]
            x1 = math.log(n) - x3
            m = x_mass(np.exp(x1), np.exp(x3), power, speed, k_gear=k_gear)
        m = np.where((x1 >= ln_lo - 1e-12) & (x1 <= ln_hi + 1e-12), m, np.inf)
        i = np.unravel_index(np.argmin(m), m.shape)
        if not np.isfinite(m[i]):
            return _infeasible(layout, n, power, speed,
                               "infeasible: no grid point satisfies the stage bounds")
        centre = [x2[i], x3[i]] if layout == "H" else [x3[i]]
        best = (x1[i], centre)
    x1, rest = best
    ratios = ((math.exp(x1), math.exp(rest[0]), math.exp(rest[1])) if layout == "H"
              else (math.exp(x1), X_STAGE_II_RATIO, math.exp(rest[0])))
    return _split(layout, n, power, speed, ratios, k_gear, "grid", True)
