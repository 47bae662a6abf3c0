"""The series-hybrid mission campaign (issue 29): random hybrid missions, each default answer compared with the
best of the structured alternatives.

:func:`sample_hybrid_mission` draws a series-hybrid mission problem: 1-3 cruise legs (payload drops and
reserves as the random campaign draws them, :func:`hybridopt.trades.campaign.sample_problem`'s mission sampler), a
design condition at 0-3000 m and -30..+25 K, objective ``gross_mass``, ``fuel_mass``, ``range`` or
``hover_time``, the battery share free. :func:`alternatives` gives the same problem solved other ways:
``multistart: 8``, each battery family forced (share 0; share >= 0.05) and every cruise speed fixed at 25, 35
and 45 m/s. :func:`verdict` compares the default with the best feasible alternative: ``"worse"`` (by more
than :data:`WORSE_TOL`, relative), ``"infeasible"`` (the default is not feasible where an alternative is) or
None. ``benchmarks/reliability_hybrid.py`` runs it and writes ``results/reliability_hybrid.md``.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from typing import Any

import numpy as np

from hybridopt.trades import campaign

#: a default worse than the best alternative by more than this (relative) is a miss (the issue's 0.1 %)
WORSE_TOL = 1e-3
OBJECTIVES = ("gross_mass", "fuel_mass", "range", "hover_time")
#: the cruise speeds an alternative fixes [m/s]
FIXED_SPEEDS = (25.0, 35.0, 45.0)
OK = ("optimal", "acceptable")


def sample_hybrid_mission(rng: np.random.Generator) -> dict[str, Any]:
    """A random valid series-hybrid mission problem dict (module docstring)."""
    payload_lb = float(rng.integers(100, 1001))
    objective = OBJECTIVES[int(rng.integers(len(OBJECTIVES)))]
    segs = campaign._mission(rng, "series_hybrid", payload_lb, objective)
    if rng.random() < 0.4 and objective != "radius":  # a third leg
        segs.insert(-1 if "reserve" in segs[-1] else len(segs),
                    {"cruise": {"distance": f"{rng.uniform(2, 30):.3g} km", "speed": "free"}})
    if not any("hover" in s for s in segs) and objective != "range":
        segs.insert(0, {"hover": f"{rng.uniform(0.5, 5):.2g} min"})
    prob: dict[str, Any] = {
        "architecture": "series_hybrid", "payload": f"{payload_lb:g} lb",
        "conditions": {"altitude": f"{rng.uniform(0, 3000):.0f} m",
                       "temperature_offset": f"{rng.uniform(-30, 25):.0f} K"},
        "design": {"battery_power_fraction": {"min": 0, "max": 0.9, "initial": 0}},
        "mission": segs, "objective": objective}
    return prob


def _with_speed(d: Mapping[str, Any], speed: float) -> dict[str, Any] | None:
    """The problem with every cruise leg's speed fixed at ``speed`` [m/s]; None where it has no free speed."""
    out = copy.deepcopy(dict(d))
    changed = False
    for seg in out["mission"]:
        if "cruise" in seg and isinstance(seg["cruise"], Mapping):
            seg["cruise"]["speed"] = f"{speed:g} m/s"
            changed = True
        elif "cruise" in seg:
            seg["cruise"] = {"distance": seg["cruise"], "speed": f"{speed:g} m/s"}
            changed = True
    return out if changed else None


def alternatives(d: Mapping[str, Any]) -> list[tuple[str, dict[str, Any]]]:
    """(label, problem dict) of the structured alternatives of a sampled problem."""
    out = [("multistart 8", campaign.with_multistart(d, 8)),
           ("no battery", {**d, "design": {**d.get("design", {}), "battery_power_fraction": 0}}),
           ("battery assist", {**d, "design": {**d.get("design", {}), "battery_power_fraction":
                                               {"min": 0.05, "max": 0.9, "initial": 0.3}}})]
    for v in FIXED_SPEEDS:
        alt = _with_speed(d, v)
        if alt is not None:
            out.append((f"cruise {v:g} m/s", alt))
    return out


def verdict(default: Mapping[str, Any], alts: Mapping[str, Mapping[str, Any]]) -> tuple[str | None, str]:
    """(``"worse"`` / ``"infeasible"`` / None, the best alternative's label) of a default record against its
    alternatives' records (:func:`hybridopt.trades.campaign.evaluate`)."""
    feasible = {k: r for k, r in alts.items() if r.get("status") in OK}
    if not feasible:
        return None, ""
    sense = next(iter(feasible.values()))["sense"]
    best = (max if sense == "max" else min)(feasible, key=lambda k: feasible[k]["objective"])
    if default.get("status") not in OK:
        return "infeasible", best
    a, b = default["objective"], feasible[best]["objective"]
    gain = (b - a) if sense == "max" else (a - b)
    return ("worse" if gain > WORSE_TOL * max(abs(a), 1e-12) else None), best
