"""What the command line prints and where it writes: ``--quiet``, ``--json``, the output folder per command
and the notice when a run overwrites an earlier result.

- Normal: the summary and the ``wrote:`` line on stdout; notices on stderr.
- ``--quiet``: nothing but errors (on stderr).
- ``--json``: one JSON document on stdout (nothing else there); notices stay on stderr unless ``--quiet``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

#: the files that mark a folder as holding a result of hybridopt (``hybridopt plot`` redraws from them)
RESULT_FILES = ("result.yaml", "study.yaml", "sensitivity.yaml", "map.yaml")


class Console:
    """The printing conventions of one command (from its ``--quiet`` and ``--json`` flags)."""

    def __init__(self, args: argparse.Namespace):
        self.quiet = bool(getattr(args, "quiet", False))
        self.json = bool(getattr(args, "json", False))
        self.xlsx = bool(getattr(args, "xlsx", False))

    def say(self, text: str) -> None:
        """Human-readable output (summary, ``wrote:``): stdout, unless ``--quiet`` or ``--json``."""
        if not (self.quiet or self.json):
            print(text)

    def note(self, text: str) -> None:
        """A notice (not an error): stderr, unless ``--quiet``."""
        if not self.quiet:
            print(f"note: {text}", file=sys.stderr)

    def wrote(self, paths: list[Any]) -> None:
        """The ``wrote:`` line; with ``--xlsx``, first ``tables.xlsx``: every CSV file written, one sheet each
        (added to ``paths``, which the ``--json`` document lists)."""
        csvs = [Path(p) for p in paths if str(p).endswith(".csv")]
        if self.xlsx and csvs:
            import os

            from hybridopt.output.provenance import provenance
            from hybridopt.output.tables import write_workbook

            folder = Path(os.path.commonpath([str(p.parent) for p in csvs]))
            paths.append(write_workbook(csvs, folder / "tables.xlsx", provenance()))
        self.say("wrote: " + ", ".join(str(p) for p in paths))

    @property
    def emits(self) -> bool:
        """Whether :meth:`emit` prints."""
        return self.json and not self.quiet

    def emit(self, document: dict[str, Any] | Callable[[], dict[str, Any]]) -> None:
        """The ``--json`` document on stdout (non-finite numbers as null, so any JSON reader takes it); a
        callable is called only then (a result's document costs as much as its result file)."""
        if self.emits:
            doc = document() if callable(document) else document
            print(json.dumps(jsonable(doc), indent=2, allow_nan=False))

    @property
    def progress(self) -> bool:
        """Whether a study shows its progress line (on a terminal only, and never with ``--quiet``)."""
        return not self.quiet


def jsonable(v: Any) -> Any:
    """``v`` with tuples as lists, paths as strings, numpy scalars as numbers and NaN/inf as None."""
    if isinstance(v, dict):
        return {str(k): jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [jsonable(x) for x in v]
    if isinstance(v, Path):
        return str(v)
    if isinstance(v, bool) or v is None or isinstance(v, str | int):
        return v
    try:
        f = float(v)
    except (TypeError, ValueError):
        return str(v)
    return f if math.isfinite(f) else None


def folder_for(args: argparse.Namespace, problem: Any, kind: str) -> str:
    """The output folder of a command: ``--output`` as given, else ``<the file's output>/<kind>`` (``solve``,
    ``sweep``, ``pareto``, ``sensitivity``), so that each command keeps its own result."""
    # an explicit empty --output is an error (check_output_folder says so), not the file's default
    return args.output if getattr(args, "output", None) is not None else f"{problem.output}/{kind}"


def notice_overwrite(console: Console, folder: str | Path) -> None:
    """Say so when ``folder`` already holds a result that this run replaces."""
    folder = Path(folder)
    found = [f for f in RESULT_FILES if (folder / f).is_file()]
    if found:
        console.note(f"{folder} holds an earlier result ({', '.join(found)}); overwriting it")
