"""Paths measured with Tracker (physlets.org/tracker), the program the paper filmed its robot with, read from the
text files of its data table, so that they sit beside the book's moves with the same deviation measure.

Tracker's *Export Data* (and *Copy Data*) writes a track's data table as
delimited text (tab, comma, semicolon or spaces, as chosen there):

* one track: a first line naming it (Tracker writes the name with its
  spaces as underscores, ``mass_A``; ``mass A`` is read too), a header row
  of the table's columns (``t``, ``x``, ``y``, and whichever others are
  shown, e.g. ``v_{x}``, ``pixelx``), then one row a step;
* several tracks side by side: a first line ``#multi:``, a row of the
  tracks' names, each over the first of its columns, the header row (one
  ``t``, then each track's columns), then the rows.

A frame a track has no mark on has empty cells there: that frame is
"lost" (no position, never interpolated). The positions are in Tracker's
own coordinate system and unit (set by its calibration tools; ``units``
says which); the deviation from the straight line between the path's ends
(:attr:`cdpr.video.TrackedPath.deviation`) does not depend on its origin
or orientation.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

import numpy as np

from .._validate import one_of
from .tracking import TrackedPath

__all__ = ["read_tracker"]

#: The length units Tracker's calibration may use, in metres.
_TRACKER_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
_LOST = "no mark on this frame in Tracker's table"
_SPACES = re.compile(r"\s+")
_SUFFIXES = (".txt", ".csv", ".tsv", ".dat")


def _text(path_or_text: str | os.PathLike[str]) -> tuple[str, str]:
    """(the text, its name): a file's contents, or the text itself."""
    if isinstance(path_or_text, os.PathLike) or ("\n" not in path_or_text and (
            Path(path_or_text).is_file() or Path(path_or_text).suffix.lower() in _SUFFIXES)):
        path = Path(path_or_text)
        if not path.is_file():
            raise ValueError(f"{path}: no such file; give the text file exported from Tracker's data table")
        return path.read_text(encoding="utf-8-sig"), path.name
    return path_or_text.lstrip("\ufeff"), "text"


def _delimiter(header: str) -> str | None:
    """The delimiter of the header row (None: runs of spaces)."""
    for d in ("\t", ",", ";"):
        if d in header:
            return d
    return None


def _cells(line: str, delimiter: str | None) -> list[str]:
    if delimiter is None:
        return _SPACES.split(line.strip())
    return [c.strip() for c in line.split(delimiter)]


def _number(cell: str, name: str, lineno: int, column: str, delimiter: str | None) -> float:
    if cell == "":
        return math.nan
    text = cell.replace(",", ".") if delimiter != "," else cell  # a decimal comma (e.g. with ";" or tabs)
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{name}, line {lineno}, column {column}: {cell!r} is not a number") from None
    if not math.isfinite(value):
        raise ValueError(f"{name}, line {lineno}, column {column}: {cell!r} is not a finite number")
    return value


def _table(lines: list[tuple[int, str]], name: str, delimiter: str | None,
           width: int) -> list[tuple[int, list[str]]]:
    """The data rows (line number, cells), each with the header's ``width`` cells."""
    rows = []
    for lineno, line in lines:
        cells = _cells(line, delimiter)
        while len(cells) > width and cells[-1] == "":
            cells.pop()  # Tracker ends each row with a delimiter
        if len(cells) != width:
            raise ValueError(f"{name}: line {lineno}: {len(cells)} values, the header has {width}; export the "
                             "table again from Tracker (File > Export > Data)")
        rows.append((lineno, cells))
    if not rows:
        raise ValueError(f"{name}: the table has a header but no rows")
    return rows


def _track(rows: list[tuple[int, list[str]]], cols: dict[str, int], name: str, delimiter: str | None,
           track: str, scale: float, t: np.ndarray) -> TrackedPath:
    """One track's path from its columns ``cols`` (x, y and, if shown, pixelx, pixely)."""
    def column(key: str) -> np.ndarray:
        if key not in cols:
            return np.full(len(rows), math.nan)
        return np.array([_number(cells[cols[key]], name, lineno, key, delimiter) for lineno, cells in rows])

    x, y = scale * column("x"), scale * column("y")
    u, v = column("pixelx"), column("pixely")
    found = np.isfinite(x) & np.isfinite(y)
    x[~found] = y[~found] = u[~found] = v[~found] = math.nan
    step = np.diff(t)
    fps = 1.0 / float(np.median(step)) if step.size and np.median(step) > 0 else math.nan
    return TrackedPath(t, x, y, u, v, tuple("ok" if f else "lost" for f in found),
                       tuple("" if f else _LOST for f in found), fps, f"{name}: {track}")


def _columns(header: list[str], first: int, last: int, name: str, track: str) -> dict[str, int]:
    """The columns of one track (indices ``first`` to ``last - 1`` of the header) by name."""
    cols = {header[i]: i for i in range(last - 1, first - 1, -1)}
    missing = [c for c in ("x", "y") if c not in cols]
    if missing:
        raise ValueError(f"{name}: track {track!r} has no {' or '.join(missing)} column (its columns: "
                         f"{header[first:last]}); show x and y in Tracker's data table and export it again")
    return cols


def read_tracker(path_or_text: str | os.PathLike[str], *, units: str = "m") -> tuple[TrackedPath, ...]:
    """The paths in a text file exported from Tracker's data table: one track, or several (``#multi:``).

    Parameters
    ----------
    path_or_text : str or os.PathLike
        The file (a path), or its text.
    units : str
        The length unit of Tracker's x and y: ``"m"``, ``"cm"`` or ``"mm"``.

    Returns
    -------
    tuple of TrackedPath
        One per track, in the file's order: t (s) from the ``t`` column, x and y (m), u and v (px) from
        ``pixelx`` and ``pixely`` where Tracker shows them (else NaN); quality "ok" where the row has
        numbers, "lost" where its cells are empty; fps from the median time step; source
        ``"<file>: <track>"``; no calibration.

    Raises
    ------
    ValueError
        For a file with no header, no ``t`` column, a track without x or y, a row with another number of
        values than the header (naming the line: "line 7: 2 values, the header has 3") or a cell that is
        not a number.
    """
    one_of("units", units, tuple(_TRACKER_UNITS))
    text, name = _text(path_or_text)
    lines = [(k + 1, line.rstrip("\r")) for k, line in enumerate(text.split("\n")) if line.strip()]
    if not lines:
        raise ValueError(f"{name} is empty; export Tracker's data table to a text file (File > Export > Data)")
    multi = lines[0][1].strip().lower().startswith("#multi")
    names_line: tuple[int, str] | None = None
    if multi:
        if len(lines) < 3:
            raise ValueError(f"{name}: a #multi: file needs a line of track names and a header row")
        names_line, (head_no, head), body = lines[1], lines[2], lines[3:]
    elif _cells(lines[0][1], _delimiter(lines[0][1]))[0] == "t":
        (head_no, head), body = lines[0], lines[1:]  # no name line
    else:
        if len(lines) < 2:
            raise ValueError(f"{name}: no header row after the track's name {lines[0][1].strip()!r}")
        names_line, (head_no, head), body = lines[0], lines[1], lines[2:]
    delimiter = _delimiter(head)
    header = _cells(head, delimiter)
    while header and header[-1] == "":
        header.pop()
    if "t" not in header:
        raise ValueError(f"{name}: line {head_no}: the header {header} has no t column; export Tracker's data "
                         "table with its time column t shown")
    rows = _table(body, name, delimiter, len(header))
    it = header.index("t")
    t = np.array([_number(cells[it], name, lineno, "t", delimiter) for lineno, cells in rows])
    if not np.isfinite(t).all():
        lineno = rows[int(np.flatnonzero(~np.isfinite(t))[0])][0]
        raise ValueError(f"{name}: line {lineno}: no time in the t column")
    scale = _TRACKER_UNITS[units]
    if not multi:
        track = names_line[1].strip() if names_line else Path(name).stem
        return (_track(rows, _columns(header, 0, len(header), name, track), name, delimiter, track, scale, t),)
    assert names_line is not None
    titles = _cells(names_line[1], delimiter)
    starts = [(i, c) for i, c in enumerate(titles) if c and i < len(header)]
    if not starts:
        raise ValueError(f"{name}: line {names_line[0]}: no track names over the columns")
    ends = [i for i, _ in starts[1:]] + [len(header)]
    return tuple(_track(rows, _columns(header, i, end, name, track), name, delimiter, track, scale, t)
                 for (i, track), end in zip(starts, ends, strict=True))


def _tracker_text(tracked: TrackedPath, name: str = "mass A", *, units: str = "m", delimiter: str = "\t") -> str:
    """``tracked`` as Tracker exports a track's data table: the name line (spaces as underscores, as Tracker
    writes it), the header ``t x y``, then one row a frame (a lost frame with empty x and y).

    Parameters
    ----------
    tracked : TrackedPath
        The path.
    name : str
        The track's name.
    units : str
        The length unit to write x and y in: ``"m"``, ``"cm"`` or ``"mm"``.
    delimiter : str
        Tab (Tracker's default), ``","`` or ``";"``.

    Returns
    -------
    str
        The text, ending in a newline; :func:`read_tracker` reads it back.
    """
    one_of("units", units, tuple(_TRACKER_UNITS))
    one_of("delimiter", delimiter, ("\t", ",", ";"))
    scale = 1.0 / _TRACKER_UNITS[units]
    lines = [name.strip().replace(" ", "_"), delimiter.join(("t", "x", "y"))]
    for t, x, y in zip(tracked.t, tracked.x, tracked.y, strict=True):
        cells = ["" if math.isnan(c) else repr(float(c * scale)) for c in (x, y)]
        lines.append(delimiter.join((repr(float(t)), *cells)))
    return "\n".join(lines) + "\n"
