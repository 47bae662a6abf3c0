"""Li-Po battery: pack properties, current, discharge time, minimum mass, C-rate (ARL-CR-0850 Sec 2.1.6).

MODEL_NOTES D6: only the cell count N_c = m_b/m_c sets the discharge time, through the power per cell; the
series/parallel split cancels (Eq 43), so it is treated as continuous. E11: Eq 43's "+-" is the lower
current root. E4: Eq 47 is C_rate = 3600/t_d.
"""

from __future__ import annotations

from hybridopt.components.parameters import DeSmidt2020 as _P
from hybridopt.components.parameters import Parameters
from hybridopt.util import units
from hybridopt.util.elementary import Scalar, exp, fmax, sqrt, where


def pack(n_series: Scalar, n_parallel: Scalar, *, cell_voltage: float = _P.cell_voltage,
         cell_resistance: float = _P.cell_resistance, cell_capacity: float = _P.cell_capacity,
         cell_mass: float = _P.cell_mass) -> dict[str, Scalar]:
    """Pack voltage U_b [V], capacity Q_b [C], resistance R_b [ohm], mass m_b [kg], energy E_b [J] (Eqs 38-39)."""
    u = n_series * cell_voltage
    q = n_parallel * cell_capacity
    return {"voltage": u, "capacity": q, "resistance": n_series / n_parallel * cell_resistance,
            "mass": n_series * n_parallel * cell_mass, "energy": q * u}


def current(power: Scalar, voltage: Scalar, resistance: Scalar) -> Scalar:
    """Battery current i_b [A] delivering ``power`` [W] from open-circuit ``voltage`` U_b [V] and R_b [ohm] (Eq 41)."""
    return voltage / (2 * resistance) - sqrt((voltage**2 / (4 * resistance) - power) / resistance)


def terminal_voltage(current_: Scalar, voltage: Scalar, resistance: Scalar) -> Scalar:
    """Terminal voltage V_b = U_b - R_b i_b [V] (Eq 40)."""
    return voltage - resistance * current_


def max_power(voltage: Scalar, resistance: Scalar) -> Scalar:
    """Theoretical maximum power U_b^2/(4 R_b) [W] (Eq 42)."""
    return voltage**2 / (4 * resistance)


def cell_current(cell_power: Scalar, *, cell_voltage: float = _P.cell_voltage,
                 cell_resistance: float = _P.cell_resistance) -> Scalar:
    """Current of one cell [A] delivering ``cell_power`` [W] (Eq 41 per cell, lower root E11)."""
    return (cell_voltage - sqrt(cell_voltage**2 - 4 * cell_resistance * cell_power)) / (2 * cell_resistance)


def cell_power_residual(cell_current_: Scalar, cell_power: Scalar, *, cell_voltage: float = _P.cell_voltage,
                        cell_resistance: float = _P.cell_resistance) -> Scalar:
    """NLP equality form of Eq 41 per cell [W]: U_c i_c - R_c i_c^2 - p (constrain i_c <= U_c/(2 R_c))."""
    return cell_voltage * cell_current_ - cell_resistance * cell_current_**2 - cell_power


def discharge_time(power: Scalar, mass: Scalar, *, cell_voltage: float = _P.cell_voltage,
                   cell_resistance: float = _P.cell_resistance, cell_capacity: float = _P.cell_capacity,
                   cell_mass: float = _P.cell_mass) -> Scalar:
    """Discharge time t_d [s] of a battery of ``mass`` [kg] at constant ``power`` [W] (Eq 43, per-cell form).

    t_d = Q_c / i_c with the cell current at the power per cell P m_c/m_b (D6, E11).
    """
    p_cell = power * cell_mass / mass
    return cell_capacity / cell_current(p_cell, cell_voltage=cell_voltage, cell_resistance=cell_resistance)


def minimum_mass(power: Scalar, time: Scalar, *, cell_voltage: float = _P.cell_voltage,
                 cell_resistance: float = _P.cell_resistance, cell_capacity: float = _P.cell_capacity,
                 cell_mass: float = _P.cell_mass) -> Scalar:
    """Minimum battery mass [kg] delivering ``power`` [W] for ``time`` [s] (Eq 45).

    m_b = m_c P t^2 / (Q_c (U_c t - Q_c R_c)) for t >= 2 Q_c R_c/U_c (25.7 s for the report's cell), the
    discharge time at the cell's maximum power. Below it Eq 45 inverts Eq 43 on the upper current root that
    E11 excludes, and the lightest battery is the one run at its maximum power, m_c P/(U_c^2/(4 R_c)) (which
    lasts longer than asked). The C-rate limit (t >= 360 s) keeps every model use on the first branch.
    """
    eq45 = cell_mass * power * time**2 / (cell_capacity * (cell_voltage * time - cell_capacity * cell_resistance))
    at_max_power = cell_mass * power / (cell_voltage**2 / (4 * cell_resistance))
    return where(time >= 2 * cell_capacity * cell_resistance / cell_voltage, eq45, at_max_power)


def energy_delivered(power: Scalar, time: Scalar) -> Scalar:
    """Energy delivered to the load E_load = P_b t_d [J] (Eq 44): the Ragone curve with :func:`discharge_time`."""
    return power * time


def c_rate(time: Scalar) -> Scalar:
    """C-rate [1/h] of a constant-power discharge lasting ``time`` [s] (Eq 47 with E4: 3600/t_d)."""
    return 3600.0 / time


def min_discharge_time(*, c_rate_max: float = _P.c_rate_max) -> float:
    """Shortest allowed discharge time [s] from the C-rate limit (Eq 48: 360 s for C_rate,max = 10)."""
    return 3600.0 / c_rate_max


def specific_energy(*, cell_voltage: float = _P.cell_voltage, cell_capacity: float = _P.cell_capacity,
                    cell_mass: float = _P.cell_mass) -> Scalar:
    """Pack-level specific energy e_b = U_c Q_c / m_c [J/kg] of cells of open-circuit voltage U_c [V], capacity
    Q_c [C] and mass m_c [kg] (Eqs 38-39: E_b = Q_b U_b, m_b = N_s N_p m_c). The report's cell (3.7 V,
    2200 mAh, 63.33 g): 462 700 J/kg = 128.5 Wh/kg. Nominal energy (open-circuit voltage), not the energy
    delivered at a power (Eq 44, lower by the resistive loss)."""
    return cell_voltage * cell_capacity / cell_mass


def cell_capacity_for(specific_energy_: Scalar, *, cell_voltage: float = _P.cell_voltage,
                      cell_mass: float = _P.cell_mass) -> Scalar:
    """The equivalent cell of a battery given by its pack-level specific energy e_b [J/kg]: the capacity
    Q_c = e_b m_c / U_c [C] of a cell of the given voltage U_c [V] and mass m_c [kg] (the inverse of
    :func:`specific_energy`).

    The one place a specific energy becomes cell data: the cell's voltage, resistance and mass stay, so the
    pack's maximum power per kg (U_c^2/(4 R_c m_c), Eq 42 per cell) and its losses at a given power per kg are
    the report cell's; only the charge per kg (and the C-rate at a current) change.
    """
    return specific_energy_ * cell_mass / cell_voltage


def pack_specific_energy(params: Parameters) -> float:
    """Pack-level specific energy [J/kg] of the cells of ``params`` (:func:`specific_energy`, Eqs 38-39): 128.5
    Wh/kg for the report's cell."""
    return float(specific_energy(cell_voltage=params.cell_voltage, cell_capacity=params.cell_capacity,
                                 cell_mass=params.cell_mass))


def with_specific_energy(params: Parameters, value: float | str) -> Parameters:
    """A copy of ``params`` whose cells store ``value`` [J/kg, or a quantity string such as ``"250 Wh/kg"``] per
    kg of battery: the equivalent cell of :func:`cell_capacity_for` (the capacity changes; voltage, resistance
    and mass per cell stay)."""
    e = units.parse_quantity(value, "specific_energy") if isinstance(value, str) else float(value)
    return params.replace(cell_capacity=float(cell_capacity_for(e, cell_voltage=params.cell_voltage,
                                                                cell_mass=params.cell_mass)))


def capacity_factor(temperature: Scalar, *, reference: float = _P.cell_reference_temperature,
                    coeff: float = _P.cell_capacity_temperature_coeff) -> Scalar:
    """Usable charge capacity relative to the rated one, Q(T)/Q_ref = 1 - k_Q (T_ref - T) below T_ref, 1 above
    [-] (linear in temperature: Alipour et al., Batteries 6(3):35, 2020, Sec 3; k_Q = 0.0078 1/K gives the 35 %
    loss at -20 degC in the middle of the 30-50 % of vendor data). ``temperature`` T and ``reference`` T_ref
    [K]; ``coeff`` k_Q [1/K]. Exactly 1 at T = T_ref."""
    return 1.0 - coeff * fmax(reference - temperature, 0.0 * temperature)


def resistance_factor(temperature: Scalar, *, reference: float = _P.cell_reference_temperature,
                      coeff: float = _P.cell_resistance_temperature_coeff) -> Scalar:
    """Cell resistance relative to the rated one, R(T)/R_ref = exp(B (1/T - 1/T_ref)) [-] (Arrhenius law of the
    charge-transfer resistance: Zhang, Xu and Jow, Electrochimica Acta 49:1057, 2004; B = E_a/R = 1843 K gives
    x3 at -20 degC, the low end of the 3-5x of cell data). ``temperature``, ``reference`` [K], ``coeff`` B [K].
    Exactly 1 at T = T_ref."""
    return exp(coeff * (1.0 / temperature - 1.0 / reference))
