"""Small numeric helpers of the reference procedures (floats only; never inside an NLP)."""

from __future__ import annotations

import math
from collections.abc import Callable


def golden_max(f: Callable[[float], float], lo: float, hi: float, x_best: float = math.nan,
               f_best: float = -math.inf, tol: float = 1e-7) -> tuple[float, float]:
    """Maximiser of a unimodal ``f`` on [lo, hi] by golden section (relative width ``tol``), or the given
    best point if that is better: (x, f(x))."""
    r = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - r * (b - a), a + r * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol * max(1.0, abs(b)):
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - r * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + r * (b - a)
            fd = f(d)
    for x, fx in ((c, fc), (d, fd)):
        if fx > f_best:
            x_best, f_best = x, fx
    return x_best, f_best


def golden_min(f: Callable[[float], float], lo: float, hi: float, tol: float = 1e-11) -> float:
    """Minimiser of a unimodal ``f`` on [lo, hi] by golden section to relative width ``tol``."""
    x, _ = golden_max(lambda v: -f(v), lo, hi, tol=tol)
    return x


def fixed_point(step: Callable[[float], tuple[float, object]], x0: float, *, tol: float = 1e-13,
                max_iter: int = 500, limit: float = 1e6) -> tuple[float, object, int, str]:
    """Iterate ``x <- step(x)`` (the report's sizing loops: Figs 3, 24, 43) until the relative change is below
    ``tol``. ``step`` returns (x_new, state); x_new NaN (or None) means the point cannot be evaluated.

    Returns (x, state of the last evaluation, iterations, status) with status "converged", "failed" (not
    evaluable, not finite or above ``limit``: the loop diverges) or "max_iter".
    """
    x, state = x0, None
    for it in range(1, max_iter + 1):
        x_new, state = step(x)
        if x_new is None or not math.isfinite(x_new) or x_new > limit:
            return x, state, it, "failed"
        if abs(x_new - x) <= tol * x_new:
            return x_new, state, it, "converged"
        x = x_new
    return x, state, max_iter, "max_iter"
