"""The text of a drawn figure: where each label is (its drawn extent in pixels), which labels overlap, and
the one rule that keeps them apart: annotations (the values and limits written beside points) are moved off
any other text before a figure is saved (:func:`hybridopt.outputs.save_figure_atomic`).

Titles, axis labels, tick labels and legends are laid out by matplotlib (``tight_layout``, the legend's own
layout) and are only checked; an annotation is the one text placed at data coordinates, where two curves' best
points or a point and a tick label can put two texts on top of each other.
"""

from __future__ import annotations

from typing import Any

#: overlap smaller than this many pixels in either direction is touching, not overlapping (anti-aliasing)
TOUCH = 1.0


def texts(fig: Any) -> list[Any]:
    """Every drawn, non-empty text of ``fig``: figure texts and legends; per axes its titles, axis labels,
    offset texts, the tick labels of the ticks drawn (not those beyond the view), annotations and legend."""
    out: list[Any] = [*fig.texts]
    for leg in getattr(fig, "legends", []):
        out += [*leg.get_texts(), leg.get_title()]
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        out += [ax.title, getattr(ax, "_left_title", None), getattr(ax, "_right_title", None), *ax.texts]
        for axis in (ax.xaxis, ax.yaxis):
            if not axis.get_visible():  # a twin's shared axis: drawn once, by the other axes
                continue
            out += [axis.label, axis.get_offset_text()]
            drawn = axis._update_ticks() if hasattr(axis, "_update_ticks") else axis.get_major_ticks()
            out += [lab for tick in drawn for lab in (tick.label1, tick.label2)]
        leg = ax.get_legend()
        if leg is not None and leg.get_visible():
            out += [*leg.get_texts(), leg.get_title()]
    seen: dict[int, Any] = {}
    for t in out:
        if t is not None and t.get_visible() and t.get_text().strip():
            seen.setdefault(id(t), t)
    return list(seen.values())


def extents(fig: Any) -> list[tuple[Any, Any]]:
    """(text artist, its drawn bounding box in display pixels) of every text of ``fig``, after a draw."""
    renderer = _renderer(fig)
    return [(t, t.get_window_extent(renderer)) for t in texts(fig)]


def _renderer(fig: Any) -> Any:
    """The figure drawn once (on an Agg canvas where a closed figure has none) and its renderer."""
    if not hasattr(fig.canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _overlap(a: Any, b: Any) -> bool:
    w = min(a.x1, b.x1) - max(a.x0, b.x0)
    h = min(a.y1, b.y1) - max(a.y0, b.y0)
    return w > TOUCH and h > TOUCH


def overlaps(fig: Any) -> list[tuple[str, str]]:
    """The pairs of texts of ``fig`` whose drawn extents overlap (their strings); empty for a clean figure."""
    boxes = extents(fig)
    out = []
    for i, (ta, a) in enumerate(boxes):
        for tb, b in boxes[i + 1:]:
            if _overlap(a, b):
                out.append((ta.get_text(), tb.get_text()))
    return out


def declutter(fig: Any, step: float = 4.0, tries: int = 60) -> None:
    """Move each annotation of ``fig`` that overlaps another text up (then down) by ``step`` points until it is
    clear or ``tries`` steps were made; the arrowless offset annotations of the plots only."""
    from matplotlib.text import Annotation

    notes = [t for ax in getattr(fig, "axes", ()) for t in ax.texts if isinstance(t, Annotation) and t.get_visible()
             and t.get_text().strip()]
    if not notes:
        return
    renderer = _renderer(fig)
    for note in notes:
        x0, y0 = note.xyann
        for k in range(tries):
            box = note.get_window_extent(renderer)
            others = [o.get_window_extent(renderer) for o in texts(fig) if o is not note]
            if not any(_overlap(box, o) for o in others):
                break
            # alternate above and below, farther each time: the nearest free place
            n = k // 2 + 1
            note.xyann = (x0, y0 + (n if k % 2 == 0 else -n) * step)
