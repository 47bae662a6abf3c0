"""A problem file read into a :class:`~hybridopt.inputs.problem.Problem`, or into a
:class:`~hybridopt.inputs.compare.Comparison` when its ``architecture`` is a list or ``all``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hybridopt.inputs import safe_yaml
from hybridopt.inputs.checks import ProblemError
from hybridopt.inputs.compare import comparison_from_dict, is_comparison
from hybridopt.inputs.problem import problem_from_dict


def load_problem(path: str | Path, *, allow_large_sweep: bool = False) -> Any:
    """Read and validate a YAML problem file; raise :class:`ProblemError` on any bad input. A file whose
    ``architecture`` is a list or ``all`` gives a :class:`hybridopt.inputs.compare.Comparison`.

    ``allow_large_sweep`` confirms a sweep, off-design sweep or Pareto front above
    :data:`hybridopt.components.limits.MAX_SWEEP_POINTS` points (the CLI's ``--allow-large-sweep``).
    """
    path = Path(path)
    try:
        data, node = safe_yaml.load(safe_yaml.read_text(path))
        lines = safe_yaml.line_index(node)
    except safe_yaml.YamlInputError as e:
        raise ProblemError(str(path), e.key, e.message, e.line) from None
    return problem_or_comparison(data, source=str(path), lines=lines, default_output=f"out/{path.stem}",
                                 allow_large_sweep=allow_large_sweep)


def problem_or_comparison(data: Any, *, source: str = "<dict>", lines: Any = None, default_output: str = "out/problem",
                          allow_large_sweep: bool = False) -> Any:
    """A problem (or a comparison, by its ``architecture``) from the mapping a problem file holds."""
    reader = comparison_from_dict if is_comparison(data) else problem_from_dict
    return reader(data, source=source, lines=lines, default_output=default_output,
                  allow_large_sweep=allow_large_sweep)
