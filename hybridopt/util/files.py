"""The one writer of every output file: atomic (temp file in the same folder + rename), umask-respecting, and a
check of the output folder that runs before any solve.

Atomic writes mean a reader (or a second run writing into the same folder) sees either the old file or the
new one, never a half-written or interleaved one; an interruption leaves no partial file behind.
"""

from __future__ import annotations

import errno
import os
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from hybridopt.util.termination import remove_stale_temps, temp_name


class OutputError(OSError):
    """An output folder or file that cannot be created or written (bad ``--output``, full disk, ...)."""

    def __str__(self) -> str:  # the one-line message alone, without OSError's "[Errno N]" prefix
        return str(self.strerror)


def _describe(e: OSError) -> str:
    return e.strerror or str(e)


def _open_temp(folder: Path, name: str) -> tuple[Path, IO[bytes]]:
    """A new hidden temp file next to its target, created with mode 0o666 so the kernel applies the umask
    (and any default ACL) exactly as for a plain ``open(..., 'w')``; ``tempfile.mkstemp`` would force 0o600."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_BINARY", 0)
    for _ in range(100):
        tmp = folder / temp_name(name)  # the writer's host and pid: a killed run's file is found as stale
        try:
            fd = os.open(tmp, flags, 0o666)
        except FileExistsError:
            continue
        return tmp, os.fdopen(fd, "wb")
    raise FileExistsError(errno.EEXIST, "no free temporary name", str(folder))


def _write_atomic(path: str | Path, fill: Callable[[IO[bytes]], None]) -> Path:
    """Write ``path`` by ``fill(file)`` on a temp file in the same folder, then rename it into place."""
    path = Path(path)
    try:
        tmp, f = _open_temp(path.parent, path.name)
    except OSError as e:
        raise OutputError(e.errno, f"cannot write {path}: {_describe(e)}") from None
    try:
        with f:
            fill(f)
            f.flush()
            os.fsync(f.fileno())  # the rename must not reach the disk before the data (crash safety)
        os.replace(tmp, path)
    except BaseException as e:  # Ctrl-C included: never leave the temp file behind
        tmp.unlink(missing_ok=True)
        if isinstance(e, OSError) and not isinstance(e, OutputError):
            raise OutputError(e.errno, f"cannot write {path}: {_describe(e)}") from None
        raise
    return path


def write_text_atomic(path: str | Path, text: str, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` atomically; the file's mode follows the umask.

    Parameters
    ----------
    path
        Target file; its folder must exist.
    text
        Content.
    encoding
        Text encoding.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OutputError
        When the file cannot be written (the message names it and the reason).
    """
    data = text.encode(encoding)
    return _write_atomic(path, lambda f: f.write(data))


#: the resolution of every PNG written (a figure to paste into a report)
FIGURE_DPI = 200


def save_figure_atomic(fig: Any, path: str | Path, **kw: Any) -> Path:
    """Save a matplotlib figure to ``path`` atomically (format from the suffix unless ``format`` is given).

    Parameters
    ----------
    fig
        A :class:`matplotlib.figure.Figure`.
    path
        Target file (``.png``, ``.pdf``, ``.svg``); its folder must exist.
    **kw
        Passed to ``fig.savefig``.

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    kw.setdefault("format", path.suffix.lstrip(".").lower() or "png")
    kw.setdefault("dpi", FIGURE_DPI)
    if kw["format"] == "png":  # zlib level 1: the same pixels, files as small (flat plot colours), half the time
        kw.setdefault("pil_kwargs", {"compress_level": 1})
    # ``tight_layout`` leaves a placeholder layout engine on the figure, and savefig then draws the whole
    # figure twice (a layout pass, then the render: a third of a plot's time). The layout is already in
    # place, so the engine goes (the same public call a figure without one has): one draw, the same pixels.
    engine = fig.get_layout_engine() if hasattr(fig, "get_layout_engine") else None
    if engine is not None and type(engine).__name__ == "PlaceHolderLayoutEngine":
        fig.set_layout_engine(None)
    return _write_atomic(path, lambda f: fig.savefig(f, **kw))


def _nearest_existing(path: Path) -> tuple[Path, list[str]]:
    """The deepest existing ancestor of ``path`` (or ``path`` itself) and the missing names below it."""
    missing: list[str] = []
    p = path
    while not p.exists() and p != p.parent:
        if p.is_symlink():  # a dangling link cannot be made into a folder
            raise OutputError(errno.ENOENT, f"output folder {path}: {p} is a broken symbolic link")
        missing.insert(0, p.name)
        p = p.parent
    return p, missing


def _check_names(path: Path, base: Path, missing: list[str]) -> None:
    try:
        limit = os.pathconf(base, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):
        limit = 255
    for name in missing:
        if len(os.fsencode(name)) > limit:
            raise OutputError(errno.ENAMETOOLONG, f"output folder {path!s:.200}: the name {name[:40]}... is "
                              f"longer than {limit} bytes")


def check_output_folder(path: str | Path) -> Path:
    """Verify, before any solving, that ``path`` can be created (if missing) and written; create nothing.

    The deepest existing ancestor must be a folder, writable and searchable: a temp file is created in it and
    removed (this catches read-only file systems and also holds for root, which ignores permission bits).

    Parameters
    ----------
    path
        The output folder.

    Returns
    -------
    Path
        ``path`` as a :class:`~pathlib.Path`.

    Raises
    ------
    OutputError
        With a one-line message: exists as a file, under a file, no permission, invalid name.
    """
    raw = os.fspath(path)
    if not raw or "\0" in raw:
        raise OutputError(errno.EINVAL, f"output folder {raw!r}: not a valid folder name (empty or holding a "
                          "NUL character)")
    path = base = Path(raw)
    try:
        base, missing = _nearest_existing(path)
        if not base.is_dir():
            what = "is a file, not a folder" if base == path else f"{base} is a file, not a folder"
            raise OutputError(errno.ENOTDIR, f"output folder {path}: {what}")
        _check_names(path, base, missing)
        tmp, f = _open_temp(base, "hybridopt-write-check")
        f.close()
        tmp.unlink()
    except OutputError:
        raise
    except OSError as e:
        where = "" if base == path else f" ({base})"
        raise OutputError(e.errno, f"output folder {path}: cannot write{where}: {_describe(e)}") from None
    return path


def check_output_file(path: str | Path) -> Path:
    """Verify, before any work, that the file ``path`` can be written (its folder as in
    :func:`check_output_folder`, and ``path`` is not an existing folder)."""
    path = Path(path)
    if path.is_dir():
        raise OutputError(errno.EISDIR, f"output file {path}: is a folder")
    check_output_folder(path.parent)
    return path


def make_folder(path: str | Path) -> Path:
    """Create the output folder (and parents) if missing; an :class:`OutputError` names it on failure. The
    temporary files a killed run left in it are removed (:func:`hybridopt.util.termination.remove_stale_temps`)."""
    path = Path(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise OutputError(e.errno, f"output folder {path}: {_describe(e)}") from None
    remove_stale_temps(path)
    return path
