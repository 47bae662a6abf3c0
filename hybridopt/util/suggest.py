"""Help for a mistyped name: "did you mean" suggestions.

An error message about an unknown key, segment type, unit, quantity or parameter names the closest allowed
names (``difflib``, the standard library's similarity ratio). The parameters one architecture uses (the
allowed overrides) are :func:`hybridopt.inputs.checks.architecture_parameters`.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def close_matches(word: object, allowed: Iterable[object], n: int = 3, cutoff: float = 0.6) -> list[str]:
    """The allowed names closest to ``word`` (best first; none below the similarity ``cutoff``)."""
    names = [str(a) for a in allowed]
    text = str(word)
    found = difflib.get_close_matches(text, names, n=n, cutoff=cutoff)
    # a case slip ('LB', 'Hover') is always a match
    found += [a for a in names if a.lower() == text.lower() and a not in found]
    return found[:n]


def did_you_mean(word: object, allowed: Iterable[object]) -> str:
    """``"did you mean 'hover'? "`` (with a trailing space, to precede the allowed list) or ``""``."""
    found = close_matches(word, allowed)
    if not found:
        return ""
    return "did you mean " + " or ".join(repr(f) for f in found) + "? "
