"""Command-line argument checks: every flag is validated before anything is solved or written.

Flag values are checked by argparse ``type`` functions (one line, exit 2 via :class:`Parser`); what needs
a loaded problem (``--set``, ``--versus``, the size of a study) is checked by :func:`load_problems` with the
same rules as the problem file (:mod:`hybridopt.inputs.studies`).
"""

from __future__ import annotations

import argparse
import contextlib
import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any, NoReturn

from hybridopt.components import limits
from hybridopt.inputs import sizes
from hybridopt.util import units

FORMATS = ("png", "pdf", "svg")


class UsageError(Exception):
    """A bad command line: one message, exit status 2."""


class Parser(argparse.ArgumentParser):
    """ArgumentParser whose errors are one line and an exception (the caller returns 2), not a usage dump."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(f"{self.prog}: {message} (see {self.prog} --help)")


def integer(lo: int, what: str = "") -> Callable[[str], int]:
    """argparse type: an integer >= ``lo``."""

    def read(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be an integer >= {lo}, got {text!r}") from None
        if v < lo:
            raise argparse.ArgumentTypeError(f"must be an integer >= {lo}{what}, got {v}")
        return v

    return read


def number(rng: limits.Range, what: str = "") -> Callable[[str], float]:
    """argparse type: a plain number in ``rng``."""

    def read(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"must be a number in {rng.text()}, got {text!r}") from None
        if v not in rng:
            raise argparse.ArgumentTypeError(f"must be a number in {rng.text()}{what}, got {text!r}")
        return v

    return read


def quantity(dim: str) -> Callable[[str], str]:
    """argparse type: a positive quantity of ``dim`` below its cap (the text is kept for display)."""

    def read(text: str) -> str:
        try:
            v = units.parse_quantity(text, dim)
        except units.UnitError as e:
            raise argparse.ArgumentTypeError(str(e)) from None
        rng = limits.quantity_range(dim)
        if v not in rng:
            raise argparse.ArgumentTypeError(f"must be a {dim} in {rng.text(limits.UNITS_SI[dim])}, got {text!r}")
        return text

    return read


def formats(text: str) -> str:
    """argparse type: plot formats, comma separated, each one of :data:`FORMATS` (the text is kept)."""
    out = [f.strip() for f in text.split(",") if f.strip()]
    if not out or any(f not in FORMATS for f in out):
        raise argparse.ArgumentTypeError(f"allowed: one or more of {', '.join(FORMATS)} (comma separated), "
                                         f"got {text!r}")
    return text


def text(what: str) -> Callable[[str], str]:
    """argparse type: a non-empty string (an output folder, a scheduler address)."""

    def read(value: str) -> str:
        if not value.strip() or "\x00" in value:
            raise argparse.ArgumentTypeError(f"must be {what}, got {value!r}")
        return value

    return read


def folder(value: str) -> str:
    """argparse type: an existing folder."""
    if not Path(value).is_dir():
        raise argparse.ArgumentTypeError(f"no such folder: {value!r}")
    return value


FRACTION = number(limits.FRACTION)
POSITIVE_RATIO = number(limits.positive(limits.GEAR_RATIO_MAX), " (Eq 81: a gear stage ratio is at most 2)")
RATIO = number(limits.Range(0.0, math.inf, lo_open=True, hi_open=True))


def _fail(message: str) -> NoReturn:
    raise UsageError(message)


def check_transmission(args: argparse.Namespace) -> None:
    """``transmission --ratio``: within the range the layout's stages reach (Eq 81)."""
    from hybridopt.components.transmission import ratio_range

    lo, hi = ratio_range(args.layout)
    if not lo * (1 - 1e-12) <= args.ratio <= hi * (1 + 1e-12):
        _fail(f"--ratio: must be in [{lo:g}, {hi:g}] for the {args.layout}-type transmission (stages within "
              f"[0.2, 2], Eq 81), got {args.ratio:g}")


def _sweep_spec(item: str) -> tuple[str, Any]:
    """``NAME=a,b,c`` or ``NAME=from:to:points`` -> (name, the problem-file form of its values)."""
    if "=" not in item:
        _fail(f"--set: {item!r}: write NAME=a,b,c or NAME=from:to:points")
    name, spec = (x.strip() for x in item.split("=", 1))
    if not name:
        _fail(f"--set: {item!r}: the name before '=' is empty")
    parts = spec.split(":")
    if len(parts) == 3:
        points: Any = parts[2].strip()
        with contextlib.suppress(ValueError):  # a non-integer is named by the shared check ("an integer >= 2")
            points = int(points)
        return name, {"from": parts[0].strip(), "to": parts[1].strip(), "points": points}
    values = [x.strip() for x in spec.split(",") if x.strip()]
    if not values:
        _fail(f"--set: {name}: no values; write {name}=a,b,c or {name}=from:to:points")
    return name, values


def with_sweep(problem: Any, sets: list[str], allow_large: bool = False) -> Any:
    """The problem with the sweep given on the command line, checked exactly like a file's ``sweep``."""
    from hybridopt.inputs import studies
    from hybridopt.inputs.checks import Ctx
    from hybridopt.inputs.problem import ProblemError

    if not sets:
        if not problem.sweep:
            raise ProblemError(problem.source, "sweep", "the file has no sweep; give one with --set NAME=VALUES")
        return problem
    spec: dict[str, Any] = {}
    for item in sets:
        name, values = _sweep_spec(item)
        if name in spec:
            _fail(f"--set: {name}: given twice; each name may be swept once")
        spec[name] = values
    ctx = Ctx("--set", {}, allow_large)
    sweep = studies.sweep(ctx, spec, problem.params, problem.arch, key="")
    if problem.mission is not None and problem.mission_payload is None and "payload" in sweep:
        studies.check_payload_on_board(ctx, "mission", problem.mission, sweep["payload"])
    return replace(problem, sweep=sweep, pareto={})


def check_pareto(args: argparse.Namespace, problems: list[Any]) -> None:
    """``--versus`` names quantities of every file's architecture; ``--points`` within the study cap."""
    big = None if args.allow_large_sweep or args.points is None else sizes.refusal([args.points])
    if big is not None:
        _fail(f"--points: {big}")
    if args.versus is None:
        return
    names = [v.strip() for v in args.versus.split(",")]
    if not 1 <= len(names) <= 2 or ("payload" in names and len(names) > 1):
        _fail(f"--versus: one quantity (or payload), or two comma-separated quantities; got {args.versus!r}")
    for p in problems:
        for v in names:
            if v != "payload" and v not in p.arch.QUANTITIES:
                from hybridopt.util.suggest import did_you_mean

                _fail(f"--versus: unknown quantity {v!r} for {p.architecture} ({p.source}); "
                      f"{did_you_mean(v, ['payload', *p.arch.QUANTITIES])}allowed: payload, "
                      f"{', '.join(sorted(p.arch.QUANTITIES))}")


def load_problems(args: argparse.Namespace) -> list[Any]:
    """The command's problem files, loaded and checked with the flags that change them (``--set``,
    ``--verbose``, ``--allow-large-sweep``); raises ``ProblemError`` or :class:`UsageError`."""
    from hybridopt.inputs import shipped
    from hybridopt.inputs.loader import load_problem
    from hybridopt.inputs.problem import ProblemError
    from hybridopt.util.suggest import did_you_mean

    allow = getattr(args, "allow_large_sweep", False)
    files = [shipped.resolve(f) for f in getattr(args, "files", None) or [args.file]]
    for f in files:
        if not f.exists():  # neither a file nor a shipped problem's name
            raise ProblemError(str(f), "", f"cannot read the file: no such file, nor a shipped problem of that "
                               f"name; {did_you_mean(f.stem, shipped.names())}the shipped problems: `hybridopt "
                               "problems`")
    problems = [load_problem(f, allow_large_sweep=allow) for f in files]
    from hybridopt.inputs.compare import Comparison

    if any(isinstance(p, Comparison) for p in problems) or args.command == "map":
        for c in problems:
            for p in getattr(c, "problems", {}).values():
                p.verbose = p.verbose or args.verbose
        return problems  # checked by the comparison path of the command line
    if args.command == "sweep":
        problems[0] = with_sweep(problems[0], args.set, allow)
    if args.command == "pareto":
        check_pareto(args, problems)
    for p in problems:
        p.verbose = p.verbose or args.verbose
    return problems


def display_units(args: argparse.Namespace, problems: list[Any]) -> str:
    """The display system: the ``--units`` flag, else the first file's ``units`` key, else us; written into
    every problem (and a comparison's problems) so that what a solve words itself (a study row's reasons, an
    off-design case's limit) is in the same units as the summary."""
    system = args.units or getattr(problems[0], "units", "us")
    for p in problems:
        for q in [p, *getattr(p, "problems", {}).values()]:
            if hasattr(q, "payload"):
                q.units = system
    return str(system)


def check_xlsx(args: argparse.Namespace) -> None:
    """``--xlsx`` needs openpyxl (the extra ``xlsx``): refused before anything is solved or written."""
    if not getattr(args, "xlsx", False):
        return
    try:
        import openpyxl  # noqa: F401
    except ImportError:
        raise UsageError('--xlsx needs openpyxl, which is not installed: pip install "hybridopt-vtol[xlsx]"'
                         ) from None

