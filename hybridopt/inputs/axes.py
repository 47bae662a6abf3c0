"""Study axes in the user's terms: ``battery.specific_energy`` (Wh/kg) as a sweep or map axis.

A specific energy is no parameter of the model: the battery model knows cells (voltage, capacity, resistance,
mass). A swept specific energy e_b sets, at each point, the equivalent cell's capacity Q_c = e_b m_c / U_c
(:func:`hybridopt.components.battery.cell_capacity_for`, the one place a specific energy becomes cell data),
exactly as a problem file's ``battery: {specific_energy: ...}`` does once; the point keeps the name and the
value the user gave (J/kg inside, Wh/kg in every table and figure).
"""

from __future__ import annotations

from collections.abc import Callable, MutableMapping
from typing import Any

from hybridopt.components import battery
from hybridopt.components.parameters import Parameters

#: the axis name, in sweeps (``sweep:``, ``--set``) and maps (``map.x``, ``--x``)
SPECIFIC_ENERGY = "battery.specific_energy"
#: the quantity kind of its values (Wh/kg in both display systems)
KIND = "specific"


def reader(ctx: Any, params: Parameters) -> Callable[[str, Any], float]:
    """How one swept specific energy is read: a quantity such as ``'250 Wh/kg'`` to J/kg, refused where the
    cell capacity it gives is outside the capacity's physical range (the problem file's own rule)."""

    def read(key: str, value: Any) -> float:
        e = float(ctx.qty(key, value, "specific_energy"))
        ctx.check(key, battery.with_specific_energy(params, e).cell_capacity, params.range("cell_capacity"), value, "C",
                  " (as the cell capacity it gives, see docs/problem-files.md#battery)")
        return e

    return read


def apply(values: MutableMapping[str, float], specific_energy: float, params: Parameters) -> None:
    """Set the NLP parameter values ``values`` of a point at specific energy ``specific_energy`` [J/kg]: the
    equivalent cell's capacity [C] of cells of ``params``' voltage and mass."""
    values["cell_capacity"] = battery.with_specific_energy(params, specific_energy).cell_capacity
