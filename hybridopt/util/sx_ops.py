"""Fast arithmetic on CasADi SX: the same expression nodes, built several times faster.

Why: CasADi 3.8's Python operators on ``SX`` (``x * y``, ``x + 1.0``, ``ca.sin(x)``) go through SWIG's
resolution of every overload of ``times``/``plus``/... (DM, SX, MX, sparsity, numpy conversions), 17-25 us per
operation on the 2-core machine of ``results/benchmarks.md``; ``SX.binary(OP_MUL, x, y)`` and
``SX.unary(OP_SIN, x)`` have one signature and take 2-6 us. An NLP build is a few thousand such operations
per branch (most of a problem's build time), so :func:`install` points ``SX``'s arithmetic operators at
``SX.binary``/``SX.unary`` for the operand types a model uses (SX, float, int, numpy float64) and leaves every
other case (numpy arrays, DM, MX, ...) to CasADi's own operator.

The node is the same: CasADi's operators are themselves ``binary(op, x, y)`` / ``unary(op, x)`` (with the same
simplifications, e.g. ``x**2`` -> ``sq(x)``, ``x * 1`` -> ``x``); ``tests/test_sx_ops.py`` checks that every
architecture's NLP built with and without them serialises to the identical CasADi function.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca
import numpy as np

SX = ca.SX
_binary = SX.binary
_unary = SX.unary
_NUMBERS = (float, int, np.float64)  # exact types (bool is not an operand of a model)
_OPERANDS = (SX, *_NUMBERS)

#: operator name -> CasADi operation (x op y); the reflected operators swap the operands
_BINARY = {"__add__": ca.OP_ADD, "__sub__": ca.OP_SUB, "__mul__": ca.OP_MUL, "__truediv__": ca.OP_DIV,
           "__pow__": ca.OP_POW}
_REFLECTED = {"__radd__": ca.OP_ADD, "__rsub__": ca.OP_SUB, "__rmul__": ca.OP_MUL, "__rtruediv__": ca.OP_DIV,
              "__rpow__": ca.OP_POW}

_ORIGINAL: dict[str, Callable[..., Any]] = {}


def _forward(op: int, slow: Callable[..., Any]) -> Callable[..., Any]:
    def method(x: Any, y: Any) -> Any:
        if type(y) in _OPERANDS:
            return _binary(op, x, y)
        return slow(x, y)

    return method


def _reflected(op: int, slow: Callable[..., Any]) -> Callable[..., Any]:
    def method(x: Any, y: Any) -> Any:  # y op x, x the SX
        if type(y) in _NUMBERS:
            return _binary(op, y, x)
        return slow(x, y)

    return method


def _neg(x: Any) -> Any:
    return _unary(ca.OP_NEG, x)


def install() -> None:
    """Point ``SX``'s arithmetic operators at the fast path (idempotent)."""
    if _ORIGINAL:
        return
    for name, op in _BINARY.items():
        _ORIGINAL[name] = getattr(SX, name)
        setattr(SX, name, _forward(op, _ORIGINAL[name]))
    for name, op in _REFLECTED.items():
        _ORIGINAL[name] = getattr(SX, name)
        setattr(SX, name, _reflected(op, _ORIGINAL[name]))
    _ORIGINAL["__neg__"] = SX.__neg__
    SX.__neg__ = _neg


def uninstall() -> None:
    """CasADi's own operators back (the tests compare builds with and without the fast path)."""
    for name, method in _ORIGINAL.items():
        setattr(SX, name, method)
    _ORIGINAL.clear()


def unary(op: int, slow: Callable[[Any], Any]) -> Callable[[Any], Any]:
    """``slow(x)`` (a CasADi function such as ``ca.sin``) through ``SX.unary(op, x)`` for an SX ``x``."""
    def f(x: Any) -> Any:
        if type(x) is SX and _ORIGINAL:
            return _unary(op, x)
        return slow(x)

    return f


def binary(op: int, slow: Callable[[Any, Any], Any]) -> Callable[[Any, Any], Any]:
    """``slow(x, y)`` (e.g. ``ca.fmax``) through ``SX.binary(op, x, y)`` for SX/number operands."""
    def f(x: Any, y: Any) -> Any:
        if _ORIGINAL and type(x) in _OPERANDS and type(y) in _OPERANDS and (type(x) is SX or type(y) is SX):
            return _binary(op, x, y)
        return slow(x, y)

    return f
