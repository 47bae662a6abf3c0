"""AeroSandbox's ``Opti`` on the battery-electric range problem of ``problems/quickstart.yaml``: the peer of
``benchmarks/run.py`` (issue 14 (b)). Optional: ``pip install -e ".[bench]"``; without aerosandbox the
benchmark row says why it was not measured.

The geared quad (N_r = 4), the quick start's best branch, written the way an AeroSandbox user would: ``asb.Opti``
variables with initial guesses, scales and bounds, ``subject_to`` constraints, ``maximize``, ``opti.solve()``;
the payload an ``opti.parameter``. The physics comes from the same pure compositions as hybridopt's NLP
(:func:`hybridopt.architectures.battery_electric.design_point` and ``cruise_performance``, the rotor and
battery components), the equations, bounds and scales of hybridopt's NLP are written here: gross-mass closure
(Eq 1), hover motor current (D5), the per-cell battery discharge at hover and in cruise (Eq 41, its lower
root, C-rate Eq 48), the cruise trim (Eq 5 with E1, Eqs 10/11/14 and the physical root), the cruise motor
limits (D5, V7's torque cap on) and the quick start's ``hover_endurance >= 10 min``. The start is
hybridopt's numeric start (the same start for both). IPOPT's options are hybridopt's (tolerances, warm-start
pushes); ``opti.solve`` builds its IPOPT instance on every call, as AeroSandbox does.
``tests/test_benchmarks.py`` checks that it reaches hybridopt's optimum to 1e-6.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from hybridopt.architectures import battery_electric as be
from hybridopt.architectures import blocks
from hybridopt.components import battery, rotor
from hybridopt.components.parameters import DeSmidt2020, Parameters
from hybridopt.util import units

#: IPOPT options of hybridopt's NLP (hybridopt/optimizer/nlp.py) and of its primal-dual warm restart
IPOPT = {"ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7, "ipopt.max_iter": 500, "ipopt.mu_strategy": "adaptive",
         "ipopt.bound_relax_factor": 0.0, "ipopt.honor_original_bounds": "yes", "show_eval_warnings": False}
WARM = {**IPOPT, "ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-6, "ipopt.warm_start_bound_push": 1e-9,
        "ipopt.warm_start_mult_bound_push": 1e-9, "ipopt.warm_start_slack_bound_push": 1e-9,
        "ipopt.mu_strategy": "monotone"}
PAYLOAD = 400 * units.LB
HOVER_ENDURANCE_MIN = 600.0  # s: the quick start's constraint `hover_endurance >= 10 min`


def missing() -> str | None:
    """Why the peer cannot run here (aerosandbox absent or not importable), or None."""
    try:
        import aerosandbox  # noqa: F401
    except Exception as exc:  # an incompatible install fails in many ways; the row reports the reason
        return f"aerosandbox not importable ({type(exc).__name__}: {exc})"
    return None


@dataclass
class Peer:
    """The AeroSandbox model: its ``Opti``, the payload parameter and the range expression [m]."""

    opti: Any
    payload: Any
    range: Any
    iterations: int = 0

    def solve(self, payload: float, warm: Any = None) -> tuple[float, Any, bool]:
        """Cold from the start given at declaration (``warm`` None) or primal-dual from a previous solution;
        returns (range [m], AeroSandbox solution, success)."""
        if warm is not None:
            self.opti.set_initial_from_sol(warm)
        try:
            sol = self.opti.solve({self.payload: payload}, verbose=False, options=WARM if warm is not None else IPOPT)
        except RuntimeError:
            self.iterations = -1
            return math.nan, None, False
        st = sol.stats()
        self.iterations = int(st["iter_count"])
        return float(sol(self.range)), sol, bool(st["success"])


def battery_electric(P: Parameters = DeSmidt2020, payload: float = PAYLOAD) -> Peer:
    """The quick start's geared quad written with ``asb.Opti`` (see the module docstring)."""
    import aerosandbox as asb

    branch = be.Branch(4, True)
    bounds = {"battery_mass": (50 * units.LB, 4000 * units.LB), "gear_ratio": (0.2, 1.0), "cruise_speed": (1.0, 100.0)}
    g0 = {"battery_mass": 800 * units.LB, "gear_ratio": 0.25, "cruise_speed": 30.0}
    s = be.start_point(branch, g0, payload, P)
    gs = be.initial_guess(g0["battery_mass"], payload, g0["gear_ratio"], g0["cruise_speed"], branch, P)
    opti = asb.Opti()
    m_p = opti.parameter(payload)
    m = opti.variable(init_guess=s["gross_mass"], scale=s["gross_mass"], lower_bound=1.0, upper_bound=1e5)
    m_b = opti.variable(init_guess=s["battery_mass"], scale=max(s["battery_mass"], 10.0),
                        lower_bound=bounds["battery_mass"][0], upper_bound=bounds["battery_mass"][1])
    n = opti.variable(init_guess=s["gear_ratio"], scale=0.5, lower_bound=bounds["gear_ratio"][0],
                      upper_bound=bounds["gear_ratio"][1])
    d = be.design_point(m, m_b, m_p, n, branch, P)
    opti.subject_to((m - d["mass_sum"]) / s["gross_mass"] == 0)  # Eq 1
    opti.subject_to((P.motor_current_max - d["hover.motor_current"]) / 100.0 >= 0)  # D5 at hover
    t_h = _battery(opti, d["hover.battery_power"], m_b, s["hover.cell_current"], P)
    opti.subject_to(t_h / HOVER_ENDURANCE_MIN >= 1.0)
    v = opti.variable(init_guess=s["cruise_speed"], scale=30.0, lower_bound=bounds["cruise_speed"][0],
                      upper_bound=bounds["cruise_speed"][1])
    vi0, vt0 = s["cruise.induced_velocity"], s["cruise.tip_speed"]
    v_i = opti.variable(init_guess=vi0, scale=vi0, lower_bound=1e-3, upper_bound=200.0)
    v_t = opti.variable(init_guess=vt0, scale=vt0, lower_bound=1.0, upper_bound=600.0)
    f = blocks.flight_forces(m, v, branch.n_rotors, P)
    opti.subject_to(rotor.induced_velocity_residual(v_i, f["thrust"], d["disk_area"], v, f["tilt"],
                                                    rho=P.air_density) / vi0**4 == 0)  # Eq 5 (E1)
    opti.subject_to(rotor.trim_residual(f["thrust"], v_t, P.theta_75, v_i, d["disk_area"], v, f["tilt"],
                                        rho=P.air_density, lift_slope=P.lift_slope, solidity=P.solidity)
                    / gs["thrust"] == 0)  # Eqs 10/11/14
    opti.subject_to(rotor.trim_branch_margin(v_t, v_i, v, f["tilt"], theta_75=P.theta_75) / vt0 >= 0)
    c = be.cruise_performance({**d, "gross_mass": m}, f, v_i, v_t, v, n, branch, P)
    opti.subject_to(((1 + 1e-6) * d["motor_torque_max"] - c["motor_torque"]) / gs["motor_torque_max"] >= 0)
    opti.subject_to((P.motor_current_max - c["motor_current"]) / 100.0 >= 0)
    rng = v * _battery(opti, c["battery_power"], m_b, s["cruise.cell_current"], P)
    opti.maximize(rng / be.OBJECTIVES["range"][1])
    return Peer(opti, m_p, rng)


def _battery(opti: Any, power: Any, battery_mass: Any, i0: float, P: Parameters) -> Any:
    """Per-cell discharge at constant power (Eq 41, lower root E11, C-rate Eq 48): the discharge time [s]."""
    i_c = opti.variable(init_guess=i0, scale=max(i0, 1e-12), lower_bound=1e-6)
    p_cell = power * P.cell_mass / battery_mass
    opti.subject_to(battery.cell_power_residual(i_c, p_cell, cell_voltage=P.cell_voltage,
                                                cell_resistance=P.cell_resistance) / (3.7 * max(i0, 1.0)) == 0)
    opti.subject_to((P.cell_voltage / (2 * P.cell_resistance) - i_c) / 100.0 >= 0)
    t_d = P.cell_capacity / i_c
    opti.subject_to((P.c_rate_max - battery.c_rate(t_d)) / 10.0 >= 0)
    return t_d
