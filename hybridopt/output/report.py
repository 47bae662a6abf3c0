"""Readable summaries, machine-readable result files and the standard plots of a solved problem."""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from hybridopt.optimizer.nlp import Solution
from hybridopt.output.result import (  # noqa: F401 (read_result re-exported with the result files' readers)
    branch_of,
    mass_rows,
    read_result,
    vertical_limit,
)
from hybridopt.output.result_files import (  # noqa: F401 (the result files' writers and readers, re-exported)
    column_kind,
    parameter_unit,
    read_sensitivity,
    read_study,
    result_dict,
    sensitivity_csv,
    sensitivity_table,
    study_meta,
    write_result,
    write_sensitivity,
    write_study,
)
from hybridopt.util.quantities import fmt, kind_of, sigma_display, to_display

_fmt = fmt  # one number format for the summary and the plots (the registry's)


def _row(sol: Solution, name: str, system: str, label: str | None = None) -> str | None:
    if name not in sol.values:
        return None
    v, u = sol.display(name, system)
    return f"  {label or name:<28} {_fmt(v):>12}{_pm(sol, name, system)} {u}".rstrip()


def _pm(sol: Solution, name: str, system: str) -> str:
    """`` +- 41``: the first-order sigma of output ``name`` in its display unit, where the problem has an
    ``uncertainty`` (else empty), for "872 +- 41 lb"."""
    return pm_text(sol.sigma.get(name) if sol.sigma else None, sol.kinds.get(name, "dimensionless"), system)


def pm_text(sigma: float | None, kind: str, system: str = "us") -> str:
    """`` +- 41`` for a finite nonzero sigma [SI] of a quantity of ``kind`` (display unit), else empty."""
    if not sigma or not math.isfinite(sigma):
        return ""
    return f" +- {_fmt(sigma_display(sigma, kind, system))}"


def fmt_objective(sol: Solution, system: str = "us") -> str:
    """The objective value of a solution in display units, e.g. '62.97 mi' ('872 +- 41 lb' with a sigma)."""
    v, u = to_display(sol.objective, sol.objective_kind, system)
    pm = _pm(sol, sol.objective_name, system) if sol.objective_name in sol.values else ""
    return f"{_fmt(v)}{pm} {u}".strip()


def _failure(sol: Solution, problem: Any = None, system: str = "us") -> str:
    """Why a solve failed, in words with numbers, never empty: a vertical takeoff or landing it cannot make,
    its violated limits (:func:`hybridopt.output.answers.failure_words`), or IPOPT's reason where none is violated."""
    from hybridopt.output.answers import failure_words

    lead = vertical_limit(sol, problem) if sol.violated else ""
    return lead or failure_words(sol, problem, system)


def _q(v: float, kind: str, system: str) -> str:
    """``value unit`` of an SI value in the display unit of ``kind``."""
    x, u = to_display(v, kind, system)
    return f"{_fmt(x)} {u}".strip()


def summary(result: Any, system: str = "us") -> str:
    """A readable multi-section summary of a :class:`~hybridopt.output.result.ProblemResult`."""
    p = result.problem
    lines = [f"hybridopt: {p.name} ({p.architecture}, payload {_q(p.payload, 'mass', system)}, "
             f"objective: {p.sense} {p.objective})"]
    if p.rotor_limits:
        lines.append(condition_line(p))
    lines.append("branches:")
    for s in result.solutions:
        mark = "*" if s is result.best else " "
        starts, solves = s.extra.get("starts", 1), s.extra.get("solves", 1)
        tried = (f"{starts} starts, " if starts > 1 else "") + (f"{solves} solves, " if solves > 1 else "")
        # an infeasible or failed branch has no objective value to show
        what = f"{p.objective} = {_q(s.objective, s.objective_kind, system)}" if s.success else "no design"
        # the branch's whole wall time (every start, family and fallback), not its last IPOPT solve's
        wall = s.extra.get("wall_time_s", s.wall_time)
        lines.append(f" {mark} {s.branch:<28} {s.status:<11} {what}  ({tried}{s.iterations} it, "
                     f"{1e3 * wall:.1f} ms)")
        lines += _family_lines(s, p.objective, system)
        if str(s.extra.get("fallbacks", "")).startswith("not run"):  # the strategy's rule, said (issue 29)
            lines.append(f"     no start succeeded; fallbacks {s.extra['fallbacks']}")
    best = result.best
    if best is None:
        lines.append("no branch found a feasible design:")
        why = getattr(result, "infeasibility", {}).get("lines")
        if why:  # in the user's words: their constraints' nearest feasible bounds, or the physical limits
            lines += [f"  {w}" for w in why]
        if not why:
            lines += [f"  {s.branch}: {_failure(s, p, system)}" for s in result.solutions]
        return "\n".join(lines)
    lines.append(f"best: {best.branch}")
    rows = p.arch.SUMMARY
    lines.append("design:")
    lines += [r for n in rows["design"] if (r := _row(best, n, system))]
    lines += _mass_lines(best, [(n, n, per_rotor) for n, per_rotor in rows["masses"]],
                         branch_of(p, best).n_rotors, system)
    lines += [r for n in ("empty_mass", "gross_mass") if (r := _row(best, n, system))]
    lines.append("performance:")
    lines += [r for n in rows["performance"] if (r := _row(best, n, system))]
    if p.mission is not None:
        lines += mission_lines(best, p.mission, system)
    lines += _off_design_lines(result, system)
    from hybridopt.inputs.safety import summary_lines  # rotor-out margins and requirements (issue 28)

    lines += summary_lines(result)
    if best.active:
        obj_v, obj_u = to_display(1.0, best.objective_kind, system)
        lines.append(f"active constraints (d objective / d limit, {obj_u or 'objective'} per SI unit of the limit):")
        from hybridopt.output.answers import phrase

        for name, mult in best.active:  # in words (the names stay in result.yaml's active_constraints)
            lines.append(f"  {phrase(name, best, binding=True, problem=p, system=system):<64} {mult * obj_v:.4g}")
    lines.append(f"top sensitivities (% objective per % parameter; d {p.objective} / d parameter):")
    for r in sensitivity_table(best, p.params, system, top=8):
        lines.append(f"  {r['name']:<28} {r['log_sensitivity']:>+9.3f} % per %   {r['per_user_unit']:.4g} "
                     f"{r['unit']}")
    return "\n".join(lines)


#: a battery lighter than this [kg] is no battery (the no-battery family's, or IPOPT's 1e-9 kg of one): "none"
ABSENT_MASS = 1e-6


def _family_lines(sol: Solution, objective: str, system: str) -> list[str]:
    """The families of a branch (:mod:`hybridopt.solvers.strategy`): each one's status and objective (a failed
    one's reason), the reported one marked."""
    fams = sol.extra.get("families") or []
    if len(fams) < 2:
        return []
    parts = [f"{f['family']} {f['status']}" + (f" {_q(f['objective'], sol.objective_kind, system)}"
                                                if f["objective"] is not None else "")
             + (f" ({f['reason']})" if f.get("reason") else "")  # a failed family's why: the rows it violates
             + (" (reported)" if f["reported"] else "") for f in fams]
    return [f"     families: {'; '.join(parts)}"]


def _mass_lines(sol: Solution, items: list[tuple[str, str, bool]], n_rotors: int, system: str) -> list[str]:
    """The masses: the value column is always the total on the vehicle; a per-rotor item says how many and
    the mass of each (``rotor_mass, 4 rotors   32.35 lb  (8.087 lb each)``)."""
    out = ["masses (totals on the vehicle):"]
    for r in mass_rows(sol.values, items, n_rotors):
        total = "none" if r["name"] == "battery_mass" and abs(r["total"]) < ABSENT_MASS else \
            _q(r["total"], "mass", system)
        if r["count"] > 1:
            name = f"{r['name']}, {r['count']} rotors"
            out.append(f"  {name:<28} {total:>15}  ({_q(r['each'], 'mass', system)} each)")
        else:
            out.append(f"  {r['name']:<28} {total:>15}")
    return out


def _off_design_lines(result: Any, system: str) -> list[str]:
    """The off-design sweeps and cases of a result, the design frozen."""
    p, lines = result.problem, []
    for name, rows_ in getattr(result, "off_design_sweeps", {}).items():
        ok = [r for r in rows_ if r["status"] in ("optimal", "acceptable")]
        case = next(c for c in p.off_design if c["name"] == name)
        lines.append(f"off-design sweep '{name}' (design frozen): {len(ok)}/{len(rows_)} feasible, "
                     f"{case['objective']} over {' x '.join(case['sweep'])}")
        for r in rows_:
            at = ", ".join(f"{k} = {_q(r[k], column_kind(k, p), system)}" for k in case["sweep"])
            lines.append(f"  {at}: {r['status']}" + (f", {case['objective']} = "
                                                     f"{_q(r['objective'], kind_of(case['objective']), system)}"
                                                     if r["status"] in ("optimal", "acceptable")
                                                     else f" ({r['violated']})"))
    for name, sol in getattr(result, "off_design", []):
        case = next(c for c in p.off_design if c["name"] == name)
        at = f" at {_condition_text(case['conditions'], p.params)}" if case.get("conditions") else ""
        if sol.success:
            lines.append(f"off-design '{name}' (design frozen){at}: {sol.status}, {sol.objective_name} = "
                         f"{_q(sol.objective, sol.objective_kind, system)}")
            lines += mission_lines(sol, case["mission"], system)
        else:  # no objective value for an infeasible case
            lines.append(f"off-design '{name}' (design frozen){at}: {sol.status}")
            lines.append(f"  {_failure(sol, p, system)}")
    return lines + _ceiling_lines(getattr(result, "hover_ceiling", {}), system)


def _ceiling_lines(ceiling: Mapping[str, Any], system: str) -> list[str]:
    if not ceiling:
        return []
    h = ceiling["altitude"]
    at_least = ">= " if ceiling.get("at_least") else ""  # the search's cap: a bound, not a value
    what = "cannot hover at the design condition" if h is None else (
        f"{at_least}{_q(h, 'length', system)} ISA{ceiling['temperature_offset']:+g} K")
    words = ceiling.get("limit_words", ceiling["limits"])
    ends = f", limited by {'; '.join(words)}" if words else ""
    return [f"hover ceiling at the design gross mass: {what}{ends}"]


def _condition_text(conditions: Mapping[str, float], params: Any) -> str:
    h = conditions.get("altitude", params.altitude)
    dt = conditions.get("temperature_offset", params.temperature_offset)
    text = f"{_fmt(h)} m ISA{dt:+g} K"
    if "battery_temperature" in conditions:
        text += f", battery {conditions['battery_temperature'] - 273.15:g} degC"
    return text


def condition_line(p: Any) -> str:
    """The design condition: altitude, offset, and what the model derives from them."""
    q = p.params
    return (f"conditions: design at {_condition_text(p.conditions, q)} (air density {q.air_density:.4g} kg/m^3, "
            f"piston lapse {q.engine_lapse:.3f}, speed of sound {q.speed_of_sound:.4g} m/s)")


def mission_lines(sol: Solution, mission: Any, system: str = "us") -> list[str]:
    """One line per mission segment: speed, distance, time and fuel burned where the segment has them."""
    out = [f"mission (takeoff {_fmt(sol.display('takeoff_mass', system)[0])} "
           f"{sol.display('takeoff_mass', system)[1]}):"]
    for j, seg in enumerate(mission.segments):
        tag = f"mission.{j}.{seg.kind}"
        if seg.kind == "payload_change":
            if seg.mass_change is None:
                out.append(f"  {j}: payload drop (all on board)")
            else:
                v, u = to_display(seg.mass_change, "mass", system)
                out.append(f"  {j}: payload change {_fmt(v)} {u}")
            continue
        parts = []
        for key, label in ((f"{tag}.speed", "speed"), (f"{tag}.distance", "distance"), (f"{tag}.time", "time"),
                           (f"{tag}.fuel_burned", "fuel")):
            if key in sol.values:
                v, u = sol.display(key, system)
                parts.append(f"{label} {_fmt(v)} {u}")
        if seg.kind == "reserve":
            parts.append(f"keeps {100 * seg.energy_fraction:.0f} % of the energy")
        if sol.values.get(f"{tag}.altitude") or sol.values.get(f"{tag}.temperature_offset") or seg.headwind:
            h, hu = to_display(sol[f"{tag}.altitude"], "length", system)  # the run's units (--units us: ft, kt)
            w, wu = to_display(seg.headwind, "speed", system)
            parts.append(f"at {_fmt(h)} {hu} ISA{sol[f'{tag}.temperature_offset']:+g} K"
                         + (f", headwind {_fmt(w)} {wu}" if seg.headwind else ""))
        if seg.kind == "cruise" and seg.speed is not None:
            v, u = to_display(seg.speed, "speed", system)
            parts.insert(0, f"speed {_fmt(v)} {u} (fixed)")
        out.append(f"  {j}: {seg.label:<10} " + ", ".join(parts))
    if "mission.battery_charge_used" in sol.values and abs(sol.values.get("battery_mass", 1.0)) < ABSENT_MASS:
        out.append("  battery: none")
    elif "mission.battery_charge_used" in sol.values:
        # + 0.0 turns the -0.0 of a hybrid's empty battery share (a tiny negative from IPOPT) into 0.0
        out.append(f"  battery charge used: {round(100 * sol['mission.battery_charge_used'], 1) + 0.0:.1f} %")
    if "fuel_used" in sol.values and sol["fuel_used"] > 0:
        v, u = sol.display("fuel_used", system)
        out.append(f"  fuel used: {_fmt(v)} {u}")
    return out


def sweep_summary(result: Any, system: str = "us") -> str:
    """One line per branch: points solved, feasible, and the best point (sweeps and Pareto fronts)."""
    p = result.problem
    what = "front vs" if result.kind == "pareto" else "sweep over"
    lines = [f"hybridopt {result.kind}: {p.name}, {what} {' x '.join(result.names)} ({p.sense} {p.objective}); "
             f"{len(result.rows)} points in {result.wall_time:.2f} s"
             + (" - INTERRUPTED, the points solved so far are kept" if result.interrupted else "")]
    for br in result.branches:
        rows = [r for r in result.rows if r["branch"] == br]
        ok = [r for r in rows if r["status"] in ("optimal", "acceptable")]
        line = f"  {br:<28} {len(ok)}/{len(rows)} feasible"
        if result.kind == "pareto":
            line += f", {sum(1 for r in ok if not r.get('dominated'))} on the front"
        if ok:
            best = (max if p.sense == "max" else min)(ok, key=lambda r: r["objective"])
            at = ", ".join(f"{k} = {_q(best[k], column_kind(k, p), system)}" for k in result.names)
            kind = kind_of(p.objective)
            pm = pm_text(best.get(f"{p.objective} sigma"), kind, system)  # with an uncertainty: "872 +- 41 lb"
            x, unit = to_display(best["objective"], kind, system)
            line += f"; best {p.objective} = {f'{_fmt(x)}{pm} {unit}'.strip()} at {at}"
        lines.append(line)
    return "\n".join(lines)
