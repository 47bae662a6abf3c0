"""What the validation rows share: the closest variant set, the memoised studies and their curves.

A study used by several rows (or by several architectures' rows) is solved once per ``hybridopt validate``;
:func:`clear` forgets them, so the table never depends on what ran before in the process.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from hybridopt.inputs.loader import load_problem
from hybridopt.inputs.problem import Problem
from hybridopt.trades.studies import StudyResult as SweepResult
from hybridopt.trades.studies import run_sweep
from hybridopt.util import units

LB, MI = units.LB, units.MILE

Row = dict[str, Any]

#: the variant set MODEL_NOTES finds closest to the report, in full: V1 (Eq 5 as printed), V5 (copper-loss
#: coefficient 0.658 with B_R in milliohm, for the motors AND the generator), V6 (Eq 3 with the mass in lb),
#: V7 (no cap of cruise motor/generator torque)
CLOSEST = {"variants": {"induced_velocity_equation": "as_printed", "drag_area_mass_unit": "lb",
                        "cap_cruise_motor_torque": False},
           "overrides": {"motor_copper_coeff": 0.658, "generator_copper_coeff": 0.658}}
CLOSEST_LABEL = "V1+V5+V6+V7"
#: the electric machines each architecture has (the IC engine has none: V5 does not apply to it)
_MACHINES = {"battery_electric": ("motor_copper_coeff",), "ic_engine": (),
             "series_hybrid": ("motor_copper_coeff", "generator_copper_coeff")}


def closest(p: Problem) -> Problem:
    """The problem under the closest variant set (the switches and machines its architecture has)."""
    variants = {k: v for k, v in CLOSEST["variants"].items() if k in p.arch.VARIANTS}
    overrides = {k: v for k, v in CLOSEST["overrides"].items() if k in _MACHINES.get(p.architecture, (k,))}
    return dataclasses.replace(p, variants={**p.variants, **variants}, params=p.params.replace(**overrides),
                               overrides={**p.overrides, **overrides})


_MEMO: dict[tuple[str, str, str], SweepResult] = {}


def clear() -> None:
    """Forget the studies solved so far."""
    _MEMO.clear()


def sweep(folder: Path, name: str, variant: str = "derived", edit: Callable[[Problem], Problem] | None = None,
          tag: str = "") -> SweepResult:
    """The study of the shipped problem file ``folder/name.yaml`` (``variant`` "closest": under
    :data:`CLOSEST`; ``edit``, named by ``tag``: a change of the study the problem-file limits do not allow,
    such as a stage ratio beyond Eq 81), solved once per validation."""
    key = (str(folder), name + tag, variant)
    if key not in _MEMO:  # a study used by several rows runs once per validation
        p = load_problem(folder / f"{name}.yaml")
        if edit is not None:
            p = edit(p)
        if variant != "derived":
            p = closest(p)
        _MEMO[key] = run_sweep(p)
    return _MEMO[key]


def ok(r: dict[str, Any]) -> bool:
    """Whether a study row solved."""
    return r["status"] in ("optimal", "acceptable")


def curve_family(res: SweepResult, branch: str, x: str, y: str, group: str, label: str, group_unit: str,
                 y_unit: str, x_unit: str | None, interior: list[bool]) -> list[tuple[str, list[float], list[float]]]:
    """One curve of ``y`` over ``x`` per swept value of ``group`` (display units), appending to ``interior``
    whether each curve's maximum lies strictly inside the swept range."""
    family = []
    for g in res.problem.sweep[group]:
        xs, ys = xy(res, branch, x, y, **{group: g})
        k = int(np.nanargmax(ys))
        interior.append(0 < k < len(xs) - 1)
        family.append((f"{label} = {units.convert(g, group_unit):.0f} {group_unit}",
                       [units.convert(v, x_unit) for v in xs] if x_unit else xs,
                       [units.convert(v, y_unit) for v in ys]))
    return family


def xy(res: SweepResult, branch: str, x: str, y: str, **where: float) -> tuple[list[float], list[float]]:
    """``x`` and ``y`` [SI] of the rows of ``branch`` where every ``where`` column equals its value (``y`` NaN
    where the row did not solve)."""
    rows = [r for r in res.rows if r["branch"] == branch and all(math.isclose(r[k], v) for k, v in where.items())]
    return [r[x] for r in rows], [r[y] if ok(r) else math.nan for r in rows]


def linear_fit_r2(xs: list[float], ys: list[float]) -> tuple[float, np.ndarray]:
    """R^2 of the least-squares line through the finite points of (``xs``, ``ys``), and ``ys`` as an array."""
    x, y = np.array(xs), np.array(ys, float)
    good = np.isfinite(y)
    fit = np.polyfit(x[good], y[good], 1)
    r2 = 1 - np.sum((y[good] - np.polyval(fit, x[good])) ** 2) / np.sum((y[good] - y[good].mean()) ** 2)
    return r2, y


# --- verdicts computed from the numbers -----------------------------------------------------------------------

#: grades of a check, best first; a row's verdict is the worst grade of its checks
REPRODUCED, WITHIN, QUALITATIVE, NOT_REPRODUCED = 0, 1, 2, 3


@dataclasses.dataclass(frozen=True)
class Check:
    """One number of the tool against the report's value or band ``[low, high]``, with our tolerance ``tol``
    (absolute, in ``unit``) outside the band; or, with ``unit == "claim"``, a yes/no statement (``value`` 1/0).

    ``trend`` says whether the qualitative statement behind the number holds (a number outside twice the
    tolerance is then "qualitative", else "not reproduced"); ``fail`` is the grade of a false claim.
    """

    name: str
    value: float
    low: float
    high: float
    tol: float = 0.0
    unit: str = ""
    trend: bool | None = None
    fail: int = NOT_REPRODUCED
    fmt: str = ".3g"

    @property
    def deviation(self) -> float:
        """Distance of ``value`` outside ``[low, high]`` (0 inside; inf where the number is missing)."""
        if not math.isfinite(self.value):
            return math.inf
        return max(self.low - self.value, self.value - self.high, 0.0)

    @property
    def grade(self) -> int:
        """REPRODUCED within ``tol``, WITHIN twice ``tol``, else QUALITATIVE (``trend`` holds) or NOT_REPRODUCED."""
        if self.unit == "claim":
            return REPRODUCED if self.value > 0.5 else self.fail
        d = self.deviation
        if d <= self.tol * (1 + 1e-9):
            return REPRODUCED
        if d <= 2 * self.tol and self.tol > 0:
            return WITHIN
        return QUALITATIVE if self.trend else NOT_REPRODUCED

    def target_text(self) -> str:
        """The report's value or band as text."""
        u = f" {self.unit}" if self.unit and self.unit != "claim" else ""
        if self.low == self.high:
            return f"{self.low:{self.fmt}}{u}"
        if math.isinf(self.high):
            return f">= {self.low:{self.fmt}}{u}"
        if math.isinf(self.low):
            return f"<= {self.high:{self.fmt}}{u}"
        return f"{self.low:{self.fmt}}-{self.high:{self.fmt}}{u}"

    def tolerance_text(self) -> str:
        """The stated tolerance: "name: target +- tol"."""
        if self.unit == "claim":
            return f"{self.name}: yes"
        u = f" {self.unit}" if self.unit else ""
        return f"{self.name}: {self.target_text()} +- {self.tol:{self.fmt}}{u}"

    def result_text(self) -> str:
        """The tool's number against the report's."""
        if self.unit == "claim":
            return f"{self.name}: {'yes' if self.value > 0.5 else 'no'}"
        u = f" {self.unit}" if self.unit else ""
        return f"{self.name} {self.value:{self.fmt}}{u} (report {self.target_text()})"

    def as_dict(self) -> dict[str, Any]:
        """The check for ``validation.json``."""
        return {"name": self.name, "value": self.value, "low": self.low, "high": self.high, "tol": self.tol,
                "unit": self.unit, "deviation": self.deviation, "grade": GRADES[self.grade]}


GRADES = ("reproduced", "reproduced within", "qualitative", "not reproduced")


def claim(name: str, holds: bool, fail: int = NOT_REPRODUCED) -> Check:
    """A yes/no statement of the report as a check (``fail``: its grade when it does not hold)."""
    return Check(name, 1.0 if holds else 0.0, 1.0, 1.0, unit="claim", fail=fail)


def near(name: str, value: float, target: float, tol: float, unit: str = "", trend: bool | None = None,
         fmt: str = ".3g") -> Check:
    """``value`` against the report's single number ``target`` +- ``tol``."""
    return Check(name, float(value), target, target, tol, unit, trend, fmt=fmt)


def verdict(checks: list[Check]) -> str:
    """The verdict wording computed from ``checks``: reproduced / reproduced within X / qualitative /
    not reproduced, naming the checks that set it."""
    if not checks:
        return "-"
    worst = max(c.grade for c in checks)
    if worst == REPRODUCED:
        return "reproduced"
    bad = [c for c in checks if c.grade == worst]
    if worst == WITHIN:
        c = max(bad, key=lambda c: c.deviation / c.tol)
        u = f" {c.unit}" if c.unit else ""
        return (f"reproduced within {c.deviation:{c.fmt}}{u} (tolerance {c.tol:{c.fmt}}{u}: "
                + "; ".join(b.result_text() for b in bad) + ")")
    return GRADES[worst] + ": " + "; ".join(b.result_text() for b in bad)


def row(rid: str, source: str, report: str, model: str, checks: list[Check], *, rule: str = "-",
        variant: str = "-", variant_checks: list[Check] | None = None, note: str = "") -> Row:
    """One table row: the verdicts computed from ``checks`` (default model) and ``variant_checks`` (the
    closest reading); the tolerance column from the checks' stated tolerances; ``note`` explains a miss."""
    tol = "; ".join(dict.fromkeys(c.tolerance_text() for c in checks)) or "-"
    return {"id": rid, "source": source, "report": report, "tolerance": tol, "rule": rule, "model": model,
            "verdict": verdict(checks), "variant": variant,
            "verdict_variant": verdict(variant_checks) if variant_checks else "-",
            "checks": [c.as_dict() for c in checks],
            "variant_checks": [c.as_dict() for c in variant_checks or []],
            "grade": GRADES[max(c.grade for c in checks)] if checks else "-",
            "grade_variant": GRADES[max(c.grade for c in variant_checks)] if variant_checks else "-",
            "note": note}
