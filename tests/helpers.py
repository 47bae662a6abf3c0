"""Shared test helpers."""

from __future__ import annotations

import casadi as ca
import pytest


def assert_float_equals_casadi(fun, args, sym) -> None:
    """``fun`` gives the same number for floats and for CasADi ``sym`` (SX/MX) inputs: round-off, rel 1e-12."""
    xs = [sym.sym(f"x{i}") for i in range(len(args))]
    value = float(ca.Function("f", xs, [fun(*xs)])(*args))
    assert value == pytest.approx(float(fun(*args)), rel=1e-12)
