"""The package's shape: a short top level by the paper, literal ``__all__`` lists, catalogues that list them.

The top level holds the paper's entry points and the subpackages (``cdpr.__all__``, at most ``TOP_LEVEL_MAX``
names); every other name is reached through its subpackage by one path. Each ``__all__`` is a literal list, so
that mypy and a reader see the same names as ``import *``; each subpackage's docstring is its catalogue, keyed by
the paper: every name of its ``__all__`` appears there once, at the start of a line. The counts of public names
and of dataclasses may not grow past what they are: at most 200 and 40, the aims of the issue that cut them.
"""

from __future__ import annotations

import ast
import importlib
import re
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "book" / "_ext"))
from cdpr_api import public_names  # noqa: E402

SRC = ROOT / "src" / "cdpr"
TOP_LEVEL_MAX = 60
SUBPACKAGES = ("model", "sizing", "identification", "control", "motion", "report", "video", "plots", "explorers")
#: Ratchets: the counts today; lower them as names and records merge.
PUBLIC_NAMES_MAX = 200
DATACLASSES_MAX = 40


def _literal_all(path) -> list[str]:
    """The module's ``__all__`` as written: a list of string literals, at module level."""
    tree = ast.parse(path.read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "__all__" for t in node.targets):
            assert isinstance(node.value, ast.List), f"{path}: __all__ is not a list literal"
            assert all(isinstance(e, ast.Constant) and isinstance(e.value, str) for e in node.value.elts), (
                f"{path}: __all__ holds something other than string literals")
            return [e.value for e in node.value.elts]
    raise AssertionError(f"{path} has no module-level __all__")


def test_the_top_level_is_short_and_literal():
    import cdpr

    names = _literal_all(SRC / "__init__.py")
    assert names == list(cdpr.__all__)
    assert len(names) <= TOP_LEVEL_MAX, f"{len(names)} top-level names, more than {TOP_LEVEL_MAX}"
    assert len(set(names)) == len(names)
    for name in names:
        assert hasattr(cdpr, name), f"cdpr.__all__ names {name!r}, which cdpr does not have"


@pytest.mark.parametrize("sub", SUBPACKAGES)
def test_a_subpackage_lists_its_names_literally_and_in_its_catalogue(sub):
    module = importlib.import_module(f"cdpr.{sub}")
    names = _literal_all(SRC / sub / "__init__.py")
    assert names == list(module.__all__)
    missing = [n for n in names if not hasattr(module, n)]
    assert not missing, f"cdpr.{sub}.__all__ names what it does not have: {missing}"
    listed = re.findall(r"^\s*([A-Za-z_]\w*)\s{2,}\S", module.__doc__ or "", re.M)
    assert sorted(listed) == sorted(names), (
        f"cdpr.{sub}'s catalogue (its docstring) and its __all__ differ: only in the catalogue "
        f"{sorted(set(listed) - set(names))}, only in __all__ {sorted(set(names) - set(listed))}, "
        f"twice {sorted({n for n in listed if listed.count(n) > 1})}")


def test_every_top_level_name_is_also_in_its_subpackage():
    """One path per thing: a top-level entry point is its subpackage's name, re-exported."""
    import cdpr

    modules = SUBPACKAGES + ("paper", "units")
    owners = {n for sub in modules for n in importlib.import_module(f"cdpr.{sub}").__all__}
    loose = [n for n in cdpr.__all__ if n not in owners and n not in modules]
    assert not loose, f"top-level names that no subpackage lists: {loose}"


def test_no_module_imports_the_package_to_reach_a_sibling():
    """A model module reaches its siblings by relative imports; the explorers, apps on top of the package, use it
    as a reader does (``import cdpr``)."""
    offenders = []
    for path in SRC.rglob("*.py"):
        if path.parent.name == "explorers":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import) and any(a.name == "cdpr" for a in node.names):
                offenders.append(str(path.relative_to(ROOT)))
            if isinstance(node, ast.ImportFrom) and node.module == "cdpr" and node.level == 0:
                offenders.append(str(path.relative_to(ROOT)))
    assert not offenders, f"`import cdpr` inside the package: {offenders}"


def test_the_counts_do_not_grow():
    dataclasses = sum(p.read_text().count("@dataclass") for p in SRC.rglob("*.py"))
    public = len(public_names())
    assert public <= PUBLIC_NAMES_MAX, f"{public} public names, more than {PUBLIC_NAMES_MAX}"
    assert dataclasses <= DATACLASSES_MAX, f"{dataclasses} dataclasses, more than {DATACLASSES_MAX}"
