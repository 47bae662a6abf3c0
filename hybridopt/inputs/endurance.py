"""What ``hover_endurance`` counts per architecture, and comparisons that would set unlike figures side by side.

``hover_endurance`` is the hover time at the design point on a full energy store, each architecture's own
output (report Sec 2-4):

=================  ==================  ===========================================================================
architecture       carriers counted    ``hover_endurance``
=================  ==================  ===========================================================================
battery_electric   battery             the battery's discharge time at the design hover power (Eq 45's battery)
ic_engine          fuel                m_f,0 / mdot_f,h: the full fuel load over the hover fuel flow (Eqs 71-73)
series_hybrid      fuel                m_f,0 / mdot_f,h with the battery supplying its share gamma_bpf of the
                                       hover power; the battery itself lasts only ``hover.battery_time``
=================  ==================  ===========================================================================

An architecture whose figure leaves out one of its energy carriers (:func:`uncounted`: the series hybrid with a
battery share that is free or fixed above 0) does not report an endurance comparable with the others': with a
large battery share the hybrid's fuel lasts for days while its battery is empty in minutes. A comparison whose
objective or constraints name ``hover_endurance`` is therefore refused for such an architecture, with the ways to
compare like with like (:func:`check_comparison`).
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

#: the energy carriers each shipped architecture's ``hover_endurance`` counts (the others of its ``ENERGY`` are
#: left out); an architecture not listed counts all its carriers
COUNTED: dict[str, tuple[str, ...]] = {"battery_electric": ("battery",), "ic_engine": ("fuel",),
                                       "series_hybrid": ("fuel",)}
#: (architecture, carrier) -> the design variable that, fixed at 0, takes the carrier out of the hover
ABSENT_AT_ZERO: dict[tuple[str, str], str] = {("series_hybrid", "battery"): "battery_power_fraction"}
#: what the carrier left out of a figure lasts instead (an output of the architecture)
INSTEAD: dict[tuple[str, str], str] = {("series_hybrid", "battery"): "hover.battery_time"}
_NAME = re.compile(r"(?<![\w.])hover_endurance(?![\w.])")


def uncounted(architecture: str, energy: tuple[str, ...], design: Mapping[str, Any]) -> tuple[str, ...]:
    """The energy carriers of ``energy`` that ``architecture``'s ``hover_endurance`` leaves out while they take
    part in the hover (a carrier whose share is fixed at 0 takes no part).

    Parameters
    ----------
    architecture
        The architecture's name.
    energy
        Its energy carriers (``ENERGY``: ``("fuel", "battery")``).
    design
        The problem's design specification (name -> ``{"fixed": SI value}`` or bounds).
    """
    counted = COUNTED.get(architecture, energy)
    out = []
    for carrier in energy:
        if carrier in counted:
            continue
        share = ABSENT_AT_ZERO.get((architecture, carrier))
        if share is not None and design.get(share, {}).get("fixed") == 0:
            continue
        out.append(carrier)
    return tuple(out)


def names_hover_endurance(text: str) -> bool:
    """Whether an objective or constraint text names ``hover_endurance``."""
    return bool(_NAME.search(text))


def check_comparison(ctx: Any, problems: Mapping[str, Any]) -> None:
    """Refuse (``ctx.err``) a comparison whose objective or a constraint names ``hover_endurance`` where an
    architecture's figure leaves out a carrier of its own (:func:`uncounted`)."""
    for arch, p in problems.items():
        missing = uncounted(arch, tuple(p.arch.ENERGY), p.design)
        if not missing:
            continue
        if names_hover_endurance(str(p.objective)):
            where = "objective"
        elif any(names_hover_endurance(str(c)) for c in p.constraint_text):
            where = "constraints"  # (an architecture's own list may lack some of the file's entries)
        else:
            continue
        carrier = missing[0]
        share = ABSENT_AT_ZERO.get((arch, carrier))
        instead = INSTEAD.get((arch, carrier))
        counted = ", ".join(COUNTED.get(arch, ()))
        raise ctx.err(where, f"hover_endurance means different things here: {arch}'s counts its {counted} only, "
                      f"not its {carrier}" + (f" (which lasts only {instead})" if instead else "") + ", while "
                      "the others count their whole energy store; compare like with like: "
                      + (f"fix design.{arch}.{share}: 0 (no {carrier} in the hover), " if share else "")
                      + "or compare another objective (range, gross_mass)")
