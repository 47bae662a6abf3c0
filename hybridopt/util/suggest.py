"""Help for a mistyped name: "did you mean" suggestions and the parameter names one architecture uses.

An error message about an unknown key, segment type, unit, quantity or parameter names the closest allowed
names (``difflib``, the standard library's similarity ratio); the list of allowed overrides is limited to the
parameters the architecture's NLPs depend on, not every parameter of the shared set.
"""

from __future__ import annotations

import difflib
import functools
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


@functools.cache
def architecture_parameters(architecture: str) -> tuple[str, ...]:
    """The model parameters some NLP of ``architecture`` depends on (every branch it allows, default options),
    in the parameter set's order: the overrides that change its answers."""
    from dataclasses import replace

    import casadi as ca

    from hybridopt import architectures
    from hybridopt.components.parameters import DeSmidt2020

    A = architectures.get(architecture)
    used: set[str] = set()
    for br in A.branches({k: tuple(v[0]) for k, v in A.BRANCH_KEYS.items()}):
        # with the rotor limits posed (a problem with conditions), so their parameters count as used
        opts = replace(A.make_options(next(iter(A.OBJECTIVES)), None, (), {}), rotor_limits=True)
        solver = A.build(br, opts, DeSmidt2020)
        nlp = solver.nlp
        exprs = ca.vertcat(ca.SX(nlp.objective), *nlp._g, *[ca.SX(b) for b in nlp.param_bounds.values()])
        used |= {str(s) for s in ca.symvar(exprs)}
    from hybridopt.inputs.conditions import CONDITION_PARAMETERS  # set under conditions:, never as overrides

    return tuple(n for n in DeSmidt2020.names() if n in used and n not in CONDITION_PARAMETERS)
