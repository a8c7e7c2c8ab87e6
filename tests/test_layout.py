"""The package's layout: subpackages by the paper's parts, ``__all__`` everywhere, no private name crossing a
subpackage's border, no second name kept alive, nothing leaking from ``cdpr``."""

from __future__ import annotations

import ast
import importlib
import inspect
import re

import pytest

import cdpr
from conftest import ROOT

SRC = ROOT / "src" / "cdpr"
SUBPACKAGES = ("model", "sizing", "identification", "control", "motion", "report")  # + cdpr.video, loaded lazily
MODULES = sorted(p for p in SRC.rglob("*.py") if p.name != "__main__.py")


def _dotted(path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path):
    """(the importing module's package parts, the imported module's parts, the name) of every relative import."""
    package = list(path.relative_to(SRC).parts[:-1])
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package[: len(package) - (node.level - 1)]
            target = base + (node.module.split(".") if node.module else [])
            for alias in node.names:
                yield package, target, alias.name


def test_every_subpackage_exists_and_the_top_level_is_drawn_from_them():
    """The top level holds the subpackages and a few of their names (the paper's entry points), nothing of its own."""
    names = set()
    for sub in SUBPACKAGES:
        module = importlib.import_module(f"cdpr.{sub}")
        assert sub in cdpr.__all__ and module.__all__, sub
        names |= set(module.__all__)
    own = {n for n in cdpr.__all__ if not inspect.ismodule(getattr(cdpr, n))}
    assert own <= names | set(cdpr.paper.__all__), sorted(own - names - set(cdpr.paper.__all__))


@pytest.mark.parametrize("path", MODULES, ids=_dotted)
def test_every_module_has_an_all_of_its_own_names(path):
    module = importlib.import_module(_dotted(path))
    assert hasattr(module, "__all__"), f"{_dotted(path)} has no __all__"
    if path.name == "__init__.py":
        return
    tree = ast.parse(path.read_text())
    imported = {a.asname or a.name for n in tree.body if isinstance(n, ast.ImportFrom | ast.Import) for a in n.names}
    reexported = sorted(set(module.__all__) & imported)
    assert not reexported, f"{_dotted(path)} re-exports {reexported}: import them from where they are defined"


@pytest.mark.parametrize("path", MODULES, ids=_dotted)
def test_no_private_name_crosses_a_subpackage(path):
    """A private name crosses into another subpackage only from the module that defines it (issue 26: a sibling
    subpackage's module may lend a helper, ``from ..control.drive import _drive_steps``), never through a
    subpackage's ``__init__`` and never into a top-level module."""
    if path.name == "__init__.py":
        return
    crossing = []
    for package, target, name in _imports(path):
        own = package[0] if package else None
        other = target[0] if len(target) > 1 else None  # a top-level module (cdpr._validate, cdpr.units) is nobody's
        from_module = len(target) > 1 and (SRC / target[0]).is_dir()  # cdpr.<subpackage>.<module>
        if name.startswith("_") and not name.startswith("__") and (not package or (other != own and not from_module)):
            crossing.append(f"{name} from cdpr.{'.'.join(target)}")
    assert not crossing, f"{_dotted(path)} imports private names across subpackages: {crossing}"


def test_no_second_name_is_kept_alive():
    pattern = re.compile(r"former name|older paths?|\balias(es)?\b|old name|kept for", re.I)
    hits = [f"{p.relative_to(ROOT)}:{i}" for p in MODULES for i, line in enumerate(p.read_text().splitlines(), 1)
            if pattern.search(line)]
    assert not hits, hits


def test_nothing_else_leaks_from_cdpr():
    public = {n for n, obj in vars(cdpr).items() if not n.startswith("_") and not inspect.ismodule(obj)}
    assert public - set(cdpr.__all__) <= {"annotations"} - {"annotations"}, sorted(public - set(cdpr.__all__))
    assert "importlib" not in dir(cdpr) and "annotations" not in dir(cdpr)


def test_lazy_modules_load_on_first_use():
    for name in ("video", "plots", "explorers", "cli"):
        assert inspect.ismodule(getattr(cdpr, name))
    assert inspect.ismodule(cdpr.model.symbolic)
