"""The values the paper reports, loaded once from ``data/paper.json``.

Every number the book compares with the paper is computed by the package;
the paper's own values live only in ``data/paper.json`` and are read here,
to be shown *beside* ours (see :func:`compare`). The comparisons the book
makes are listed in :mod:`cdpr.report.comparisons`, and shown by
:class:`cdpr.report.ComparisonTable` (:mod:`cdpr.report.tables`).
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ._data import data_path
from ._validate import real

__all__ = ["PAPER", "Reported", "Comparison", "compare"]


@dataclass(frozen=True)
class Reported:
    """One value reported by the paper.

    Attributes
    ----------
    key : str
        Dotted key in ``data/paper.json``, e.g. ``"sizing_output.torque"``.
    value : Any
        The value as printed in the paper (a number, list or mapping).
    unit : str
        Its unit, as we read it.
    source : str
        The table, figure, equation or section of the paper it comes from.
    printed : Any
        The value with the digits the paper prints: the same structure as
        ``value`` with every number replaced by its literal text in
        ``data/paper.json`` (typed as printed), e.g. ``"16.7119"``.
    """

    key: str
    value: Any
    unit: str
    source: str
    printed: Any = None

    def text(self, field: str | None = None) -> str:
        """The printed text of the value, or of one ``field`` of a mapping value (Tables 4 and 5).

        Parameters
        ----------
        field : str, optional
            A key of the mapping value, e.g. ``"ITAE"``; None for the whole value.
        """
        printed = self.printed if field is None else self.printed[field]
        return printed if isinstance(printed, str) else str(printed)


class _PaperValues(Mapping):
    """Read-only mapping from dotted keys to :class:`Reported` values.

    ``PAPER["identification.fit_percent"].value`` is 88.61; iterating gives
    every key in the file's order.

    Parameters
    ----------
    path : Path
        The JSON file (``data/paper.json``): sections of entries with ``value``, ``unit`` and ``source``.

    Examples
    --------
    >>> dt = PAPER["identification.sample_time"]
    >>> PAPER.value("identification.encoder_ppr"), dt.unit
    (4480, 's')
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        text = self.path.read_text(encoding="utf-8")
        raw = json.loads(text)
        literal = json.loads(text, parse_float=str, parse_int=str)  # the numbers as typed, i.e. as printed
        self._items: dict[str, Reported] = {}
        for section, entries in raw.items():
            if section.startswith("_"):
                continue
            for name, entry in entries.items():
                key = f"{section}.{name}"
                printed = literal[section][name]["value"]
                self._items[key] = Reported(key, entry["value"], entry["unit"], entry["source"], printed)

    def __getitem__(self, key: str) -> Reported:
        try:
            return self._items[key]
        except KeyError:
            raise KeyError(f"{key!r} is not in {self.path.name}; known keys: {', '.join(self._items)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def value(self, key: str) -> Any:
        """The bare value of ``key`` (shorthand for ``PAPER[key].value``).

        Parameters
        ----------
        key : str
            Dotted key, e.g. ``"motor.gear_ratio"``.
        """
        return self[key].value


@dataclass(frozen=True)
class Comparison:
    """A number of ours beside the paper's, with the difference.

    Attributes
    ----------
    quantity : str
        What is compared, in words.
    paper : float
        The paper's value.
    ours : float
        Our value, computed by the package.
    unit : str
        The unit both are given in.
    source : str
        Where the paper reports it.
    chapter : str
        The book's chapter that explains the comparison, e.g. ``"3.1"``.
    calibrated : bool
        True when ours comes from a stand-in parameter that was chosen so that
        the paper's value comes out: a calibration, not a result (every table
        labels it "calibrated to the paper").
    paper_printed : str
        The paper's value with the digits it prints (e.g. ``"16.7119"``);
        empty for values derived from several entries (then ``paper`` is shown).
    paper_inferred : bool
        True when the paper prints the value but not against this quantity, so that pairing them is our
        reading of its text (§3.3.2's "settling times 1.5 and 4 seconds": the 4 s for the PI); every table
        marks the paper's value "inferred".
    """

    quantity: str
    paper: float
    ours: float
    unit: str
    source: str
    chapter: str = ""
    calibrated: bool = False
    paper_printed: str = ""
    paper_inferred: bool = False

    @property
    def difference(self) -> float:
        """``ours - paper`` in ``unit``."""
        return self.ours - self.paper

    @property
    def difference_percent(self) -> float:
        """``100 (ours - paper) / |paper|``; NaN-free: ``inf`` if the paper's value is 0."""
        if self.paper == 0:
            return 0.0 if self.ours == 0 else float("inf")
        return 100.0 * (self.ours - self.paper) / abs(self.paper)


def compare(
    key: str, ours: float, quantity: str | None = None, *, field: str | None = None, chapter: str = "",
    calibrated: bool = False,
) -> Comparison:
    """Put ``ours`` beside the paper's value stored at ``key``.

    Parameters
    ----------
    key : str
        Dotted key into :data:`PAPER`.
    ours : float
        Our value, in the unit of the stored entry.
    quantity : str, optional
        A label; defaults to ``key``.
    field : str, optional
        For entries whose value is a mapping (Table 4, Table 5), the field to
        compare, e.g. ``"ITAE"``.
    chapter : str
        The chapter that explains the comparison.
    calibrated : bool
        Whether ours was calibrated to this very value (a stand-in parameter
        chosen so that it comes out); see :class:`Comparison`.
    """
    rep = PAPER[key]
    paper = rep.value[field] if field is not None else rep.value
    label = quantity or (f"{key}.{field}" if field else key)
    ours = real("ours", ours, unit=rep.unit)
    return Comparison(label, float(paper), ours, rep.unit, rep.source, chapter, calibrated, rep.text(field))


#: The paper's values: a read-only mapping from dotted keys of ``data/paper.json`` to :class:`Reported` values, in
#: the file's order; ``PAPER.value(key)`` is the bare value (``PAPER.value("identification.encoder_ppr")`` is 4480).
PAPER = _PaperValues(data_path("paper.json"))
