"""Real vehicles as sanity checks: published figures of multirotors in or near the report's class, each posed
as a mission problem (``problems/vehicle_*.yaml``) and solved with the default model; the prediction next to
the published figure, with the reason they differ and the source.

Only figures a cited page states are used (MODEL_NOTES rule: never an invented number); a vehicle whose
published figures do not pose a problem the tool can solve (e.g. a hybrid without a published fuel capacity or
takeoff mass) is left out, and the section says so.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from hybridopt.inputs.loader import load_problem
from hybridopt.solvers.orchestrator import solve
from hybridopt.util import units

KG, KM = 1.0, 1000.0

#: name, problem file, published figure (text, value SI, what is compared), why they differ, sources
VEHICLES: tuple[dict[str, Any], ...] = (
    {"vehicle": "Volocopter VoloDrone (electric, 18 rotors)", "file": "vehicle_volodrone",
     "published": "200 kg payload up to 40 km; 600 kg maximum takeoff mass", "compare": ("gross_mass", 600 * KG),
     "posed": "lightest battery-electric design (N_r 4 or 8) carrying 200 kg over 40 km",
     "why": "the tool's design carries no energy reserve, no redundancy and no certification margins and sizes "
            "the battery to the exact mission; a real MTOW also covers heavier structure for an 18-rotor, "
            "9 m airframe",
     "source": "AVweb 2021-10 (https://avweb.com/recent-updates/unmanned-vehicles/volocopter-conducts-first-public-"
               "volodrone-flight)"},
    {"vehicle": "Malloy / BAE T-650 (electric quadcopter, planned)", "file": "vehicle_malloy_t650",
     "published": "300 kg payload over 30 km; 80 km without payload", "compare": ("empty range", 80 * KM),
     "posed": "lightest battery-electric quadrotor carrying 300 kg over 30 km, then the same design flown empty",
     "why": "planned (marketing) figures of a design in development; the agreement of the empty range says the "
            "report's technology level is close to what the maker plans",
     "source": "New Atlas 2021-09 (https://newatlas.com/drones/bae-systems-t-650-heavy-lift-drone/)"},
    {"vehicle": "GRIFF Aviation GRIFF 300 (electric octocopter)", "file": "vehicle_griff300",
     "published": "225 kg payload, about 75 kg own weight (300 kg gross); up to 45 min of flight",
     "compare": ("hover_endurance", 45 * 60.0),
     "posed": "battery-electric octorotor with the longest hover endurance at 225 kg payload within 300 kg gross",
     "why": "75 kg for airframe, motors, rotors and battery is below what the report's weight fits give before "
            "any battery (structural fraction, Eqs 20-24): the published pairing of payload and flight time is "
            "not consistent with the report's technology, or the 45 min is not at full payload",
     "source": "newsogoos (https://newsogoos.com/publication/10682); UAS Vision 2016-12 "
               "(https://uasvision.com/2016/12/29/new-drone-can-hoist-500-pounds)"},
    {"vehicle": "DJI FlyCart 30 (electric, 4 arms, 8 coaxial rotors)", "file": "vehicle_dji_flycart30",
     "published": "30 kg payload over 16 km (dual battery); takeoff mass not in the cited sources",
     "compare": ("gross_mass", math.nan),
     "posed": "lightest battery-electric octorotor carrying 30 kg over 16 km (below the report's class: the "
              "size fits are extrapolated)",
     "why": "a feasibility check only (no published takeoff mass in the sources used): the tool finds the "
            "mission feasible with a light design; the real vehicle carries reserves, coaxial-rotor losses and "
            "a winch",
     "source": "The Register 2023-08-22 (https://forums.theregister.com/forum/all/2023/08/22/dji_flykart_30_cargo_"
               "drone/); Yicai 2023-09 (https://yicaiglobal.com/news/djis-first-cargo-drone-begins-operation-in-"
               "chinas-huangshan-resort)"},
)

#: left out, with the reason (no figure that poses a problem)
LEFT_OUT = ("Skyfront Perimeter 8 (hybrid: 5 h and 177 km payload-free published, no fuel capacity or takeoff mass "
            "in the sources found) and Harris Aerial Carrier H6 Hybrid (no payload or mission figure found) are "
            "left out: their published figures do not pose a problem without an invented number.")


def _predicted(res: Any, what: str) -> tuple[float, str]:
    best = res.best
    if best is None:
        viol = sorted({n for s in res.solutions for n, _ in s.violated})
        return math.nan, "no design in any branch (violated: " + ", ".join(viol) + ")"
    gross = units.convert(best["gross_mass"], "kg")
    txt = f"{best.branch}: gross {gross:.0f} kg, battery {units.convert(best['battery_mass'], 'kg'):.0f} kg"
    if what == "gross_mass":
        return best["gross_mass"], txt
    if what == "hover_endurance":
        return best["hover_endurance"], txt + f", hover endurance {best['hover_endurance'] / 60:.1f} min"
    off = dict(res.off_design)
    sol = off.get(what)
    val = sol["range"] if sol is not None and sol.values else math.nan
    return val, txt + f"; {what} {val / KM:.1f} km"


def vehicle_rows(problems: Path) -> list[dict[str, Any]]:
    """One row per vehicle of :data:`VEHICLES`: published, posed, predicted, ratio, why, source."""
    out = []
    for v in VEHICLES:
        res = solve(load_problem(problems / f"{v['file']}.yaml"), speed_sweep=False)
        what, published = v["compare"]
        value, txt = _predicted(res, what)
        ratio = value / published if math.isfinite(published) and math.isfinite(value) else math.nan
        out.append({"vehicle": v["vehicle"], "published": v["published"], "posed": v["posed"] + f" "
                    f"(`problems/{v['file']}.yaml`)", "model": txt,
                    "ratio": f"{ratio:.2f} ({what})" if math.isfinite(ratio) else "-", "why": v["why"],
                    "source": v["source"], "value": value, "published_value": published, "compared": what})
    return out
