"""The shipped problem files: where they are (package data, or a clone's ``problems/``), their names and
one-line descriptions, and the lookup of ``hybridopt solve NAME``.

A wheel carries them as ``hybridopt/problems/*.yaml`` (copied there by ``setup.py``); a clone or an editable
install reads the top-level ``problems/`` folder, which is where they are edited.
"""

from __future__ import annotations

from pathlib import Path

import yaml

_PACKAGE = Path(__file__).resolve().parents[1]  # the hybridopt package folder


def problems_dir() -> Path:
    """The folder of the shipped problem files (the installed package data, else the clone's ``problems/``)."""
    packaged = _PACKAGE / "problems"
    if packaged.is_dir() and any(packaged.glob("*.yaml")):
        return packaged
    return _PACKAGE.parent / "problems"


def names() -> list[str]:
    """The shipped problems' names (file stems), sorted."""
    return sorted(p.stem for p in problems_dir().glob("*.yaml"))


def description(path: Path) -> str:
    """A problem file's one-line description: its ``name:`` key, else its first comment line."""
    text = path.read_text(encoding="utf-8")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError:
        data = None
    if isinstance(data, dict) and isinstance(data.get("name"), str):
        return data["name"]
    comments = [ln.lstrip("# ").strip() for ln in text.splitlines() if ln.startswith("#")]
    return comments[0] if comments else ""


def catalogue() -> list[tuple[str, str]]:
    """(name, one-line description) of every shipped problem, sorted by name."""
    folder = problems_dir()
    return [(n, description(folder / f"{n}.yaml")) for n in names()]


def resolve(arg: str) -> Path:
    """The problem file a command line names: an existing file as given, else the shipped problem of that name
    (``quickstart`` or ``quickstart.yaml``); a name that is neither is returned unchanged (the loader then says
    that the file does not exist)."""
    path = Path(arg)
    if path.is_file() or path.parent != Path("."):  # a folder of that name does not hide the shipped problem
        return path
    shipped = problems_dir() / (arg if arg.endswith((".yaml", ".yml")) else f"{arg}.yaml")
    return shipped if shipped.is_file() else path
