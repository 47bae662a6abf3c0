"""The architecture map: every architecture of a comparison solved at every point of a two-axis grid, the
winner and its margin per cell (``hybridopt map FILE --x NAME=from:to:N --y NAME=from:to:N``, or ``map:``).

An axis name is resolved to what a study point sets by the resolvers in :data:`RESOLVERS` (first match wins):
``payload`` (the design payload; the design mission carries it), ``mission.<segment name>.distance`` /
``.duration`` (a fixed cruise distance or hover duration, an NLP parameter of the mission), a design variable
(fixed there), a flight condition (``conditions.altitude``, ``.temperature_offset``, ``.battery_temperature``: the
design condition, as in a sweep) or a model parameter. A new family of names plugs in with one line,
``register_axis(resolver)``.

Points are solved by :func:`hybridopt.studies.run_points` (serial, local processes or Dask), per architecture
and branch, in a snake order over the grid so that each point is warm-started from a neighbour.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from hybridopt import grids
from hybridopt.axes import KIND as SPECIFIC_ENERGY_KIND
from hybridopt.axes import SPECIFIC_ENERGY
from hybridopt.axes import reader as specific_energy_reader
from hybridopt.conditions import SWEEP_NAMES
from hybridopt.conditions import read_value as read_condition
from hybridopt.problem_checks import Ctx, design_value, parameter_value
from hybridopt.problem_studies import axis as read_axis
from hybridopt.quantities import kind_of, kind_of_unit

OK = ("optimal", "acceptable")

#: a resolver: (problem, axis name, ctx, key) -> (point key, value reader (key, value) -> SI, display kind), or
#: None when the name is not of its family
Resolver = Callable[[Any, str, Ctx, str], "tuple[str, Callable[[str, Any], float], str] | None"]


def _payload(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    if name == "payload":
        return "payload", lambda k, v: ctx.qty(k, v, "mass"), "mass"
    return None


def _segment(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    if not name.startswith("mission."):
        return None
    parts = name.split(".")
    if problem.mission is None or len(parts) != 3 or parts[2] not in ("distance", "duration"):
        raise ctx.err(key, f"{name!r}: a mission axis is mission.<segment name>.distance or .duration (the "
                      "problem needs a mission with named segments)")
    kind, dim, seg_kind = ("distance", "length", "cruise") if parts[2] == "distance" else ("time", "time", "hover")
    names = [s.name for s in problem.mission.segments if s.name]
    for j, s in enumerate(problem.mission.segments):
        if s.name == parts[1]:
            fixed = s.distance if seg_kind == "cruise" else s.duration
            if s.kind != seg_kind or not isinstance(fixed, float):
                raise ctx.err(key, f"{name!r}: segment {parts[1]!r} must be a {seg_kind} segment with a set "
                              f"{parts[2]} (not max/radius/free)")
            return f"mission.{j}.{seg_kind}.set.{parts[2]}", lambda k, v: ctx.qty(k, v, dim), kind
    raise ctx.err(key, f"{name!r}: no mission segment named {parts[1]!r}; named segments: {names or 'none'}")


def _design(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    dv = problem.arch.DESIGN_VARIABLES.get(name)
    if dv is None:
        return None
    return name, lambda k, v: design_value(ctx, k, name, dv, v), kind_of(name)


def _parameter(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    if name not in problem.params.names():
        return None
    unit = problem.params.info(name)["unit"]
    return name, lambda k, v: parameter_value(ctx, k, problem.params, name, v), kind_of_unit(unit)


def _condition(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    """``conditions.altitude`` / ``.temperature_offset`` / ``.battery_temperature``: the design condition (and
    with it the design mission's), the same point key and reader as a sweep's."""
    if name not in SWEEP_NAMES:
        return None
    kind = "length" if name == "conditions.altitude" else "dimensionless"
    return name, lambda k, v: read_condition(ctx, k, SWEEP_NAMES[name], v, problem.params), kind


def _specific_energy(problem: Any, name: str, ctx: Ctx, key: str) -> Any:
    """``battery.specific_energy``: the equivalent cell of every point (:mod:`hybridopt.axes`); an architecture
    without a battery flies every cell the same."""
    if name != SPECIFIC_ENERGY:
        return None
    return name, specific_energy_reader(ctx, problem.params), SPECIFIC_ENERGY_KIND


RESOLVERS: list[Resolver] = [_payload, _segment, _condition, _specific_energy, _design, _parameter]


def register_axis(resolver: Resolver) -> None:
    """Add a family of axis names (tried before the design variables and parameters)."""
    RESOLVERS.insert(2, resolver)


@dataclass(frozen=True)
class Axis:
    """One map axis: its name as given, the point key per architecture, its display kind and SI values."""

    name: str
    keys: tuple[tuple[str, str], ...]  # (architecture, point key)
    kind: str
    values: tuple[float, ...]

    def key(self, arch: str) -> str:
        return dict(self.keys)[arch]

    @property
    def flat(self) -> bool:
        """Whether this is the absent y axis of a one-axis map (:func:`one_axis`)."""
        return self.name == ""


def one_axis(cmp: Any) -> Axis:
    """The y axis of a one-axis map (``--x`` only, or ``map: {x: ...}``): one cell of a key no solve reads."""
    return Axis("", tuple((a, "map.one_axis") for a in cmp.architectures), "dimensionless", (0.0,))


def resolve(ctx: Ctx, key: str, cmp: Any, name: str, spec: Any) -> Axis:
    """An axis of comparison ``cmp``: ``name`` resolved for every architecture, ``spec`` a list,
    ``{from, to, points}`` or the command line's ``from:to:N``."""
    if isinstance(spec, str):
        bits = spec.split(":")
        if len(bits) != 3:
            raise ctx.err(key, f"write NAME=from:to:points, e.g. payload=100lb:500lb:5, got {spec!r}")
        try:
            spec = {"from": bits[0], "to": bits[1], "points": int(bits[2])}
        except ValueError:
            raise ctx.err(key, f"points must be an integer, got {bits[2]!r}") from None
    keys, reader, kind = [], None, "dimensionless"
    for arch, problem in cmp.problems.items():
        found = next((r for res in RESOLVERS if (r := res(problem, name, ctx, key)) is not None), None)
        if found is None:
            raise ctx.err(key, f"cannot map over {name!r} for {arch}; allowed: payload, mission.<segment "
                          "name>.distance|duration, conditions.altitude|temperature_offset|battery_temperature, a "
                          "design variable or a parameter")
        keys.append((arch, found[0]))
        reader, kind = reader or found[1], found[2]
    values = read_axis(ctx, key, spec, reader)
    if name == "payload":  # the design mission carries each payload: it must hold what the mission drops
        from hybridopt.problem_studies import check_payload_on_board

        for problem in cmp.problems.values():
            if problem.mission is not None and problem.mission_payload is None:
                check_payload_on_board(ctx, "mission", problem.mission, values)
    return Axis(name, tuple(keys), kind, tuple(values))


def check_axes(ctx: Ctx, axes: Mapping[str, Axis]) -> None:
    """Two different axes (one name on both would leave one value per cell)."""
    if "x" in axes and "y" in axes and axes["x"].name == axes["y"].name:
        raise ctx.err("map", f"x and y must be different quantities, both are {axes['x'].name!r}")


def map_spec(ctx: Ctx, sec: Any, cmp: Any) -> dict[str, Axis]:
    """The ``map`` key of a comparison file: ``{x: {NAME: spec}, y: {NAME: spec}}``."""
    if not isinstance(sec, Mapping) or set(sec) not in ({"x", "y"}, {"x"}):
        raise ctx.err("map", "must be {x: {NAME: {from, to, points}}, y: {NAME: {from, to, points}}} (or x alone: "
                      "a one-axis map)")
    out = {"y": one_axis(cmp)}
    for ax in sec:
        a = sec[ax]
        if not isinstance(a, Mapping) or len(a) != 1:
            raise ctx.err(f"map.{ax}", "must be one NAME: {from, to, points} (or a list of values)")
        name, spec = next(iter(a.items()))
        out[ax] = resolve(ctx, f"map.{ax}.{name}", cmp, str(name), spec)
    check_axes(ctx, out)
    if len(out["x"].values) * len(out["y"].values) > 100_000 and not ctx.allow_large_sweep:
        raise ctx.err("map", "more than 100000 cells (confirm with --allow-large-sweep)")
    return out


@dataclass
class MapResult:
    """The solved map: one row per cell (x, y SI values, winner, margin, per architecture objective/status)."""

    comparison: Any
    x: Axis
    y: Axis
    rows: list[dict[str, Any]]
    wall_time: float = 0.0
    interrupted: bool = False
    points: int = 0
    per_arch: dict[str, list[dict[str, Any]]] = field(default_factory=dict)


def grid(x: Axis, y: Axis) -> list[tuple[int, int]]:
    """(i, j) of the cells in snake order: along x, back along x on the next y (each a neighbour of the last)."""
    return [(i, j) for j, i in grids.snake([len(y.values), len(x.values)])]


def winner(objectives: Mapping[str, float], sense: str) -> tuple[str, float]:
    """(winning architecture, margin in % of the runner-up's objective) among the finite objectives;
    ('none', nan) when none is feasible, margin nan when only one is."""
    ok = {a: v for a, v in objectives.items() if math.isfinite(v)}
    if not ok:
        return "none", math.nan
    order = sorted(ok, key=lambda a: ok[a], reverse=sense == "max")
    if len(order) == 1:
        return order[0], math.nan
    best, second = ok[order[0]], ok[order[1]]
    return order[0], 100.0 * abs(best - second) / max(abs(second), 1e-300)


def run_map(cmp: Any, x: Axis, y: Axis, *, workers: int | None = None, scheduler: str | None = None,
            progress: bool = False) -> MapResult:
    """Solve every architecture (each of its branches) at every cell; the best branch per architecture."""
    from hybridopt.studies import Progress, run_points

    cells = grid(x, y)
    t0 = time.perf_counter()
    n_tasks = sum(len(p.branches()) for p in cmp.problems.values()) * len(cells)
    prog = Progress(n_tasks, "map points") if progress else None
    best: dict[str, dict[tuple[int, int], dict[str, Any]]] = {}
    interrupted, per_arch = False, {}
    for arch, problem in cmp.problems.items():
        kx, ky = x.key(arch), y.key(arch)
        points = [{kx: x.values[i], ky: y.values[j]} for i, j in cells]
        tasks = [(bi, points) for bi in range(len(problem.branches()))]
        rows, stop = run_points(problem, tasks, workers=workers, scheduler=scheduler, progress=prog)
        per_arch[arch] = rows
        interrupted = interrupted or stop
        index = {(x.values[i], y.values[j]): (i, j) for i, j in cells}
        cell_best: dict[tuple[int, int], dict[str, Any]] = {}
        for r in rows:
            c = index[(r[kx], r[ky])]
            old = cell_best.get(c)
            better = old is None or (r["status"] in OK and (old["status"] not in OK or
                                     (r["objective"] > old["objective"]) == (problem.sense == "max")))
            if better:
                cell_best[c] = r
        best[arch] = cell_best
        if stop:
            break
    if prog:
        prog.close()
    rows = []
    for j in range(len(y.values)):
        for i in range(len(x.values)):
            objs, row = {}, {"x": x.values[i], "y": y.values[j]}
            for arch in cmp.problems:
                r = best.get(arch, {}).get((i, j))
                ok = r is not None and r["status"] in OK
                objs[arch] = r["objective"] if ok else math.nan
                row[f"{arch}.objective"] = objs[arch]
                row[f"{arch}.status"] = r["status"] if r is not None else "not solved"
                row[f"{arch}.branch"] = r["branch"] if ok else ""
                row[f"{arch}.violated"] = "" if ok or r is None else r.get("violated", "")
            row["winner"], row["margin"] = winner(objs, cmp.sense)
            rows.append(row)
    return MapResult(cmp, x, y, rows, time.perf_counter() - t0, interrupted, n_tasks, per_arch)


def verdict(result: MapResult) -> list[tuple[str, int, tuple[float, float], tuple[float, float]]]:
    """Per winner: (architecture, cells won, (x min, x max), (y min, y max)) in SI over the cells it wins."""
    out = []
    for arch in [*result.comparison.architectures, "none"]:
        won = [r for r in result.rows if r["winner"] == arch]
        if won:
            out.append((arch, len(won), (min(r["x"] for r in won), max(r["x"] for r in won)),
                        (min(r["y"] for r in won), max(r["y"] for r in won))))
    return out


def axes_from_flags(cmp: Any, source: str, flags: Sequence[tuple[str, str]]) -> dict[str, Axis]:
    """The axes of ``--x NAME=from:to:N`` / ``--y ...`` (``flags``: (axis, text)); raises ProblemError."""
    ctx = Ctx(source, {}, False)
    out = dict(cmp.map)
    for ax, text in flags:
        if "=" not in text:
            raise ctx.err(f"--{ax}", f"write NAME=from:to:points, e.g. payload=100lb:500lb:5, got {text!r}")
        name, spec = text.split("=", 1)
        out[ax] = resolve(ctx, f"--{ax} {name.strip()}", cmp, name.strip(), spec.strip())
    check_axes(ctx, out)
    return out
