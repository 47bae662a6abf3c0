"""The text of a drawn figure: where each label is (its drawn extent in pixels), which labels overlap, and
the one rule that keeps them apart: annotations (the values and limits written beside points) are moved off
any other text before a figure is saved (:func:`hybridopt.output.plots.style.save_figure_atomic`).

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


def _renderer(fig: Any, draw: bool = True) -> Any:
    """The figure's renderer (on an Agg canvas where a closed figure has none), the figure drawn once first
    where ``draw`` (a text's extent needs no draw: the save path skips it, the check draws as the file will)."""
    if not hasattr(fig.canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    if draw:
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


def declutter(fig: Any, step: float = 4.0, tries: int = 80) -> None:
    """Place each annotation of ``fig`` at the offset nearest its own (up or down by ``step`` points, at most
    ``tries`` places) where it overlaps no text placed before it; a too-wide axes title is wrapped first."""
    from matplotlib.text import Annotation

    if _wrap_titles(fig):
        fig.tight_layout()  # a wrapped title is taller: lay the figure out again around it
    notes = [t for ax in getattr(fig, "axes", ()) for t in ax.texts if isinstance(t, Annotation) and t.get_visible()
             and t.get_text().strip()]
    if not notes:
        return
    renderer = _renderer(fig)  # drawn: a legend at loc="best" is placed by the draw
    placed = [t.get_window_extent(renderer) for t in texts(fig) if t not in notes]
    # greedy, the largest first (it has the fewest places to go): each at the nearest offset clear of every
    # text placed so far
    for note in sorted(notes, key=lambda t: -len(t.get_text())):
        x0, y0 = note.xyann
        for k in range(tries):
            n = (k + 1) // 2
            note.xyann = (x0, y0 + (n if k % 2 else -n) * step)
            box = note.get_window_extent(renderer)
            inside = fig.bbox.x0 <= box.x0 and box.x1 <= fig.bbox.x1 and fig.bbox.y0 <= box.y0 and box.y1 <= fig.bbox.y1
            if inside and not any(_overlap(box, o) for o in placed):
                break
        else:  # no clear place within reach: where it was asked for
            note.xyann = (x0, y0)
        placed.append(note.get_window_extent(renderer))


def _wrap_titles(fig: Any) -> bool:
    """Wrap each axes title wider than its axes (a long problem name would run over the tick labels beside
    it) onto as many lines as it needs; whether any was wrapped."""
    import textwrap

    axes = [ax for ax in getattr(fig, "axes", ()) if ax.get_visible() and ax.get_title()]
    if not axes:
        return False
    renderer = _renderer(fig, draw=False)
    wrapped = False
    for ax in axes:
        title = ax.title
        width, room = title.get_window_extent(renderer).width, ax.get_window_extent(renderer).width
        if width > room > 0:
            chars = max(20, int(len(title.get_text()) * room / width * 0.95))
            title.set_text(textwrap.fill(title.get_text().replace("\n", " "), chars))
            wrapped = True
    return wrapped

