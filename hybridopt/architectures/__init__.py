"""Architectures: each module composes the components into one NLP per discrete branch.

Every architecture module offers the same small interface, which the problem-file layer, the API, the
reports and the studies use without knowing the architecture:

- ``NAME``; ``OBJECTIVES``: name -> (sense, typical magnitude SI); ``DESIGN_VARIABLES``: name ->
  :class:`DesignVariable`; ``BRANCH_KEYS``: problem-file key -> (allowed values, default values);
  ``QUANTITIES``: names usable in constraints and ``{maximize|minimize: ...}`` -> dimension; ``VARIANTS``:
  problem-file variant key -> allowed values (default first); ``SUMMARY``: rows of the printed summary;
  ``MASS_ITEMS``: (label, output name, multiplied by the rotor count) of the mass-breakdown plot.
- ``branches(spec)`` -> list of frozen ``Branch`` objects, each with ``name``, ``n_rotors`` and
  ``inactive`` (design variables the branch does not have);
- ``make_options(objective, sense, constraints, variants)`` -> a frozen, hashable ``Options``;
- ``build(branch, options, params, *, guess, verbose)`` -> :class:`~hybridopt.nlp.Solver`;
- ``start_point(branch, design, payload, params, options)`` -> SI starting values of every NLP unknown,
  consistent with the closed-form hover sizing at the given design values;
- ``kind_of(name)`` -> quantity kind for display.
"""

from __future__ import annotations

import importlib
import importlib.util
from dataclasses import dataclass
from types import ModuleType


@dataclass(frozen=True)
class DesignVariable:
    """A design variable a problem may fix or bound: dimension, default bounds (SI) and initial guess."""

    dimension: str
    lb: float
    ub: float
    initial: float | None
    doc: str


_MODULES = {"battery_electric": "hybridopt.architectures.battery_electric",
            "ic_engine": "hybridopt.architectures.ic_engine",
            "series_hybrid": "hybridopt.architectures.series_hybrid"}


def names() -> list[str]:
    """Names of the available (installed) architectures."""
    return [n for n, m in _MODULES.items() if importlib.util.find_spec(m) is not None]


def get(name: str) -> ModuleType:
    """The architecture module called ``name`` (KeyError if unknown)."""
    return importlib.import_module(_MODULES[name])


def register(name: str, module: str) -> None:
    """Make an architecture module available under ``name``."""
    _MODULES[name] = module
