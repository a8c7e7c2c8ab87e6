"""Every public function and class has a numpydoc docstring that documents each of its arguments.

In the spirit of python-control's ``control/tests/docstrings_test.py``. The public names are those of the book's
API chapter (``public_names`` in book/_ext/cdpr_api.py: ``cdpr.<name>``, ``cdpr.<subpackage>.<name>`` and the
names of ``cdpr.units`` and the lazily loaded modules). For a function, each parameter of its signature (``*args`` and
``**kwargs`` included) must be listed in its Parameters section
(``name : type``; ``x, y : float`` documents both). A class's constructor parameters (a dataclass's fields) may
be listed under Parameters or Attributes; a public method defined in the package needs a docstring, and one that
takes arguments besides ``self`` a Parameters section for them.
"""

from __future__ import annotations

import importlib
import inspect
import re
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "book" / "_ext"))
from cdpr_api import public_names  # noqa: E402

_SECTION = re.compile(r"^(\S[^\n]*)\n-{3,}\s*$", re.M)
_ENTRY = re.compile(r"^(\*{0,2}\w+(?:\s*,\s*\*{0,2}\w+)*)\s*(?::.*)?$")


def _resolve(qualname: str):
    module, _, name = qualname.rpartition(".")
    return getattr(importlib.import_module(module), name)


def _sections(doc: str) -> dict[str, set[str]]:
    """The names each numpydoc section documents (entries at the section's left margin)."""
    heads = list(_SECTION.finditer(doc))
    out = {}
    for k, head in enumerate(heads):
        body = doc[head.end():heads[k + 1].start() if k + 1 < len(heads) else len(doc)]
        names = set()
        for line in body.splitlines():
            match = _ENTRY.match(line) if line and not line[0].isspace() else None
            if match:
                names |= {n.strip().lstrip("*") for n in match.group(1).split(",")}
        out[head.group(1).strip()] = names
    return out


def _parameters(func, skip_first: bool) -> list[str]:
    try:
        params = list(inspect.signature(func).parameters.values())
    except (TypeError, ValueError):
        return []
    return [p.name for p in params[int(skip_first):]]


def _gaps(doc: str | None, params: list[str], sections: tuple[str, ...], where: str) -> list[str]:
    if not doc:
        return [f"{where}: no docstring"]
    documented = set().union(*(_sections(doc).get(s, set()) for s in sections))
    missing = [p for p in params if p not in documented]
    if missing:
        return [f"{where}: {' or '.join(sections)} section does not document {', '.join(missing)}"]
    return []


def _constructor_parameters(cls: type) -> list[str]:
    """The constructor's parameters, when the package defines the constructor (not for a plain tuple subclass)."""
    maker = next((c for c in cls.__mro__ if "__init__" in vars(c) or "__new__" in vars(c)), object)
    return _parameters(cls, False) if maker.__module__.startswith("cdpr") else []


def _own_methods(cls: type):
    for name, member in vars(cls).items():
        if name.startswith("_") or not (inspect.isfunction(member) or isinstance(member, classmethod | staticmethod
                                                                                 | property)):
            continue
        yield name, member


def docstring_gaps(qualname: str) -> list[str]:
    """What the docstring of ``qualname`` (and of its class's own public methods) is missing."""
    obj = _resolve(qualname)
    if not (inspect.isclass(obj) or callable(obj)):
        return []  # constants: their ``#:`` comment is optional
    if not inspect.isclass(obj):
        return _gaps(inspect.getdoc(obj), _parameters(obj, False), ("Parameters",), qualname)
    gaps = _gaps(obj.__doc__ and inspect.getdoc(obj), _constructor_parameters(obj), ("Parameters", "Attributes"),
                 qualname)
    for name, member in _own_methods(obj):
        where = f"{qualname}.{name}"
        if isinstance(member, property):
            gaps += [] if member.__doc__ else [f"{where}: no docstring"]
            continue
        func = member.__func__ if isinstance(member, classmethod | staticmethod) else member
        skip = not isinstance(member, staticmethod)
        gaps += _gaps(inspect.getdoc(func), _parameters(func, skip), ("Parameters",), where)
    return gaps


PUBLIC = sorted(public_names())


@pytest.mark.parametrize("qualname", PUBLIC)
def test_docstring_documents_every_argument(qualname):
    gaps = docstring_gaps(qualname)
    assert not gaps, "\n".join(gaps)


def test_the_checker_reads_numpydoc():
    """The parser against a hand-written docstring: two names on one line, ``**kwargs``, a second section."""
    doc = "Summary.\n\nParameters\n----------\nx, y : float\n    Position.\n**kwargs\n    Passed on.\n\n" \
          "Returns\n-------\nfloat\n    Something.\n"
    assert _sections(doc) == {"Parameters": {"x", "y", "kwargs"}, "Returns": {"float"}}
