"""YAML text of a result document, byte for byte what ``yaml.dump(data, sort_keys=False)`` writes, faster.

A result file of a four-branch problem has about 13 000 nodes; PyYAML's representer walks them in Python even
with libyaml's emitter (45 ms of a 0.85 s ``hybridopt solve``). This writer covers the block style PyYAML uses
for plain data (mappings with string keys, lists, ``str``/``int``/``float``/``bool``/``None``) and hands the
whole document to PyYAML wherever it would have to decide more than that: a string that is not written plain,
a line long enough for PyYAML to fold, a key that is not a short plain string, any other type. So its output
is PyYAML's in every case (``tests/test_outputs.py`` compares them on the shipped problems' result files).
"""

from __future__ import annotations

import functools
import math
from typing import Any

import yaml

_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)  # libyaml's emitter where PyYAML has it
_WIDTH = 80  # PyYAML's default best_width: a plain scalar past it may be folded at a space


class _Fallback(Exception):
    """The document needs a decision only PyYAML makes."""


def dump(data: Any) -> str:
    """The YAML text of ``data`` (block style, keys in insertion order), as ``yaml.dump`` writes it."""
    out: list[str] = []
    try:
        if type(data) is dict and data:
            _mapping(data, 0, out, seen=set())
        elif type(data) is list and data:
            _sequence(data, 0, out, seen=set())
        else:
            raise _Fallback
    except _Fallback:
        return yaml.dump(data, Dumper=_DUMPER, sort_keys=False)
    return "".join(out)


@functools.lru_cache(maxsize=4096)
def _string(s: str) -> str | None:
    """PyYAML's one-line text of ``s`` (plain, or quoted where it would resolve to another type or needs
    escaping), asked of PyYAML once per distinct string; None where it takes more than one line."""
    text = yaml.dump(s, Dumper=_DUMPER)
    for end in ("\n...\n", "\n"):
        if text.endswith(end):
            text = text[: -len(end)]
            break
    return None if "\n" in text or "\n" in s else text


def _scalar(v: Any) -> str:
    t = type(v)
    if t is str:
        text = _string(v)
        if text is None:
            raise _Fallback
        return text
    if t is bool:
        return "true" if v else "false"
    if t is int:
        return str(v)
    if t is float:
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        text = repr(v).lower()
        return text.replace("e", ".0e", 1) if "." not in text and "e" in text else text
    if v is None:
        return "null"
    raise _Fallback


def _line(out: list[str], head: str, value: str = "") -> None:
    """One line: ``head`` (indent, key) and a scalar ``value``. PyYAML folds a scalar at a space that it
    reaches past column 80 (``best_width``): such a line is left to PyYAML (the check is one column early)."""
    if len(head) + len(value) > _WIDTH:
        at = value.rfind(" ")
        if at >= 0 and len(head) + at >= _WIDTH:
            raise _Fallback
    out.append(head + value + "\n")


def _key(k: Any) -> str:
    if type(k) is not str or len(k) > 100:
        raise _Fallback
    return _scalar(k)


def _enter(node: Any, seen: set[int]) -> None:
    """A container met twice is an anchor and an alias in PyYAML's text (``&id001`` / ``*id001``)."""
    if id(node) in seen:
        raise _Fallback
    seen.add(id(node))


def _mapping(d: dict[str, Any], indent: int, out: list[str], first: str | None = None, *,
             seen: set[int]) -> None:
    """Block mapping at ``indent``; ``first``: the prefix of its first line (``"- "`` in a sequence)."""
    _enter(d, seen)
    pad = " " * indent
    for i, (k, v) in enumerate(d.items()):
        head = (first if i == 0 and first is not None else pad) + _key(k) + ":"
        if type(v) is dict:
            if not v:
                _line(out, head, " {}")
            else:
                _line(out, head)
                _mapping(v, indent + 2, out, seen=seen)
        elif type(v) is list:
            if not v:
                _line(out, head, " []")
            else:
                _line(out, head)
                _sequence(v, indent, out, seen=seen)  # PyYAML's sequences in a mapping are not indented
        else:
            _line(out, head + " ", _scalar(v))


def _sequence(items: list[Any], indent: int, out: list[str], first: str | None = None, *,
              seen: set[int]) -> None:
    _enter(items, seen)
    pad = " " * indent
    for i, v in enumerate(items):
        head = (first if i == 0 and first is not None else pad) + "- "
        if type(v) is dict:
            if not v:
                _line(out, head, "{}")
            else:
                _mapping(v, indent + 2, out, first=head, seen=seen)
        elif type(v) is list:
            if not v:
                _line(out, head, "[]")
            else:
                _sequence(v, indent + 2, out, first=head, seen=seen)
        else:
            _line(out, head, _scalar(v))
