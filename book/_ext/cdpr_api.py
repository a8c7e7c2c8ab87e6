"""The API chapter's directive: ``.. cdpr-api:: <module>`` documents every public name of ``cdpr.<module>``.

A name is documented by the shortest path a user reaches it by: ``cdpr.<name>`` for the paper's entry points
(``cdpr.__all__``), ``cdpr.<subpackage>.<name>`` for the rest of a subpackage's ``__all__`` (``cdpr.model``,
``cdpr.video``, ...), ``cdpr.<module>.<name>`` for a module's own (``cdpr.units``, ``cdpr.model.symbolic``,
``cdpr.cli``). The directive writes an autosummary table, then an autodoc entry per name (numpydoc sections
rendered by ``sphinx.ext.napoleon``). A module constant is shown with its value and its ``#:`` comment.

Cross-references written with a module path (``cdpr.model.statics.drum_load_torques``) or relative to a module
(``:func:`tune_controller``` in a submodule's docstring) are resolved to the documented path when the written one
is not documented. Numpydoc writes absolute values as ``|x|``, which reStructuredText would read as a
substitution: outside inline literals and roles they are rendered as they are written.

When the build ends, every public name of the package must have been documented by some ``cdpr-api`` directive:
a missing one is a warning, hence an error under ``-W`` (add its module to a page of book/api/).
"""

from __future__ import annotations

import importlib
import inspect
import re
from types import ModuleType

from docutils import nodes
from docutils.parsers.rst import directives
from docutils.statemachine import StringList
from sphinx.pycode import ModuleAnalyzer
from sphinx.util import logging
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles

logger = logging.getLogger(__name__)

#: Every module whose ``__all__`` holds public names: the subpackages, and the modules loaded on first use.
PUBLIC_MODULES = ("model", "sizing", "identification", "control", "motion", "report", "paper", "units", "video",
                  "plots", "explorers", "explorers.where", "model.symbolic", "cli")
_SHORT_VALUE = 70  # characters: longer reprs (tuples of records, mappings) are not shown
_LITERALS = re.compile(r"(``.+?``|`[^`]*`)")
_BARS = re.compile(r"(?<![\\|])\|(?=[^\s|])([^|]*?[^\s|\\])\|(?![_|])")


def _module_names(module: ModuleType) -> list[str]:
    """The public names of ``module``: its ``__all__``, or (a package without one) what its star-imports bring."""
    if hasattr(module, "__all__"):
        return list(module.__all__)
    return [n for n, obj in vars(module).items() if not n.startswith("_") and not inspect.ismodule(obj)
            and getattr(obj, "__module__", "").startswith(module.__name__)]


def public_names() -> set[str]:
    """Every public name of the package, fully qualified as the API chapter documents it."""
    names = set()
    for mod in PUBLIC_MODULES:
        module = importlib.import_module(f"cdpr.{mod}")
        names |= {_qualified(module, n) for n in _module_names(module)}
    return names


def _exports(path: str, name: str, obj) -> bool:
    """Whether the module at ``path`` lists ``name`` in its ``__all__`` as this very object."""
    module = importlib.import_module(path)
    return name in getattr(module, "__all__", ()) and getattr(module, name, None) is obj


def _qualified(module: ModuleType, name: str) -> str:
    """The shortest path that reaches ``module.name``: the top level, its subpackage, or the module itself."""
    obj = getattr(module, name)
    parts = module.__name__.split(".")
    for k in range(1, len(parts)):
        path = ".".join(parts[:k])
        if _exports(path, name, obj):
            return f"{path}.{name}"
    return f"{module.__name__}.{name}"


def _data_entry(module: ModuleType, qualname: str, value) -> list[str]:
    modname, _, name = qualname.rpartition(".")
    comments = ModuleAnalyzer.for_module(module.__name__).find_attr_docs()
    text = repr(value)
    lines = [f".. py:data:: {name}", f"   :module: {modname}"]
    if len(text) <= _SHORT_VALUE and "\n" not in text:
        lines.append(f"   :value: {text}")
    lines.append("")
    lines += [f"   {line}" for line in comments.get(("", name), [])]
    return [*lines, ""]


def _inherited_option(cls: type) -> list[str]:
    """The members ``cls`` inherits from the package's own (private) bases, not those of other libraries' bases."""
    own = [base for base in cls.__mro__[1:] if base.__module__.startswith("cdpr")]
    if not own:
        return []
    others = [base.__name__ for base in cls.__mro__[1:] if not base.__module__.startswith("cdpr")]
    return [f"   :inherited-members: {', '.join(others)}"]


def _alias_entry(qualname: str, documented_as: str, kind: str) -> list[str]:
    modname, _, name = qualname.rpartition(".")
    role = "class" if kind == "class" else "func"
    return [f".. py:{kind}:: {name}", f"   :module: {modname}", "", f"   The same as :{role}:`{documented_as}`.", ""]


class CdprApi(SphinxDirective):
    """``.. cdpr-api:: kinematics`` (option ``:exclude: NAME ...`` for a name another section documents)."""

    required_arguments = 1
    option_spec = {"exclude": directives.unchanged}

    def run(self) -> list[nodes.Node]:
        module = importlib.import_module(f"cdpr.{self.arguments[0]}")
        exclude = set(self.options.get("exclude", "").split())
        names = [n for n in _module_names(module) if n not in exclude]
        qualified = [_qualified(module, n) for n in names]
        lines = [f".. py:module:: {module.__name__}", "", ".. currentmodule:: cdpr", "", ".. autosummary::", ""]
        # Constants are left out of the table: autosummary would summarise their type's docstring (dict, float).
        lines += [f"   {q.removeprefix('cdpr.')}" for n, q in zip(names, qualified, strict=True)
                  if callable(getattr(module, n))] + [""]
        seen = self.env.temp_data.setdefault("cdpr_api_objects", {})  # id(object) -> the name it is documented as
        for name, qual in zip(names, qualified, strict=True):
            obj = getattr(module, name)
            if (inspect.isclass(obj) or callable(obj)) and id(obj) in seen:
                lines += _alias_entry(qual, seen[id(obj)], "class" if inspect.isclass(obj) else "function")
            elif inspect.isclass(obj):
                lines += [f".. autoclass:: {qual}", "   :members:", *_inherited_option(obj), ""]
            elif callable(obj):
                lines += [f".. autofunction:: {qual}", ""]
            else:
                lines += _data_entry(module, qual, obj)
            if inspect.isclass(obj) or callable(obj):
                seen.setdefault(id(obj), qual)
        documented = getattr(self.env, "cdpr_api_documented", set())
        self.env.cdpr_api_documented = documented | set(qualified)
        node = nodes.section()
        node.document = self.state.document
        nested_parse_with_titles(self.state, StringList(lines, source=f"cdpr-api {module.__name__}"), node)
        return node.children


def _escape_bars(app, what, name, obj, options, lines) -> None:
    """``|x|`` (an absolute value) as written, outside inline literals and roles."""
    for i, line in enumerate(lines):
        if "|" in line:
            parts = _LITERALS.split(line)
            lines[i] = "".join(p if k % 2 else _BARS.sub(r"\\|\1\\|", p) for k, p in enumerate(parts))


def _candidates(target: str, module: str | None) -> list[str]:
    """Shorter spellings of a Python cross-reference target: module paths left out, or relative to ``module``
    and its packages (``cdpr.model.statics.drum_load_torques`` may be ``cdpr.model.drum_load_torques``)."""
    parts = target.split(".")
    if parts[0] == "cdpr":
        return [".".join(parts[:i] + parts[j:]) for i in range(len(parts) - 2, 0, -1) for j in range(i + 1, len(parts))]
    packages = module.split(".") if module else ["cdpr"]
    return [".".join([*packages[:k], target]) for k in range(len(packages), 0, -1)]


def _one_module_more(key: list[str], target: list[str]) -> bool:
    """Whether ``key`` is ``target`` with one module name inserted after its package (``cdpr.<subpackage>``)."""
    return len(key) == len(target) + 1 and any(key[:i] == target[:i] and key[i + 1:] == target[i:]
                                               for i in range(2, len(target)))


def _resolve_top_level(app, env, node, contnode):
    """A reference by module path or relative name to its top-level entry; a class's field to the class."""
    if node.get("refdomain") != "py":
        return None
    py = env.get_domain("py")
    target = node["reftarget"]
    candidates = _candidates(target, node.get("py:module"))
    if node.get("py:class") and "." not in target:
        candidates += _candidates(f"{node['py:class']}.{target}", node.get("py:module"))
    # Last, a name documented under one module only (``cdpr.video.Lens`` is ``cdpr.video.calibration.Lens``).
    short = target.rsplit(".", 1)[-1]
    within = target.rsplit(".", 1)[0] + "." if "." in target else "cdpr."
    matches = [k for k in py.objects if k.startswith(within) and k.endswith(f".{short}")]
    candidates += matches if len(matches) == 1 else []
    # or the target with its module left out (``cdpr.video.SyntheticVideo.pixels`` is
    # ``cdpr.video.rendering.SyntheticVideo.pixels``), when one module documents it
    inserted = [k for k in py.objects if _one_module_more(k.split("."), target.split("."))]
    candidates += inserted if len(inserted) == 1 else []
    # or a name relative to a page's ``cdpr`` (an autosummary line, a top-level entry's docstring) that its
    # subpackage documents: the one entry ending in the target, else the one under the referring module's package
    if not target.startswith("cdpr."):
        ending = [k for k in py.objects if k.endswith(f".{target}")]
        package = ".".join((node.get("py:module") or "cdpr").split(".")[:2])
        page = node.get("refdoc", "")
        if package == "cdpr" and page.startswith("book/api/"):  # an API page: its subpackage (book/api/video)
            package = f"cdpr.{page.rsplit('/', 1)[-1]}"
        near = [k for k in ending if k.startswith(f"{package}.")]
        candidates += ending if len(ending) == 1 else near if len(near) == 1 else []
    for candidate in candidates:
        if candidate in py.objects:
            return py.resolve_xref(env, node["refdoc"], app.builder, node["reftype"], candidate, node, contnode)
    if node["reftype"] == "attr":  # a dataclass field, documented in its class's Parameters section
        for candidate in candidates:
            owner, _, field = candidate.rpartition(".")
            entry = py.objects.get(owner)
            if entry and entry.objtype == "class" and field in getattr(_resolve(owner), "__dataclass_fields__", {}):
                return py.resolve_xref(env, node["refdoc"], app.builder, "class", owner, node, contnode)
    return None


def _resolve(qualname: str):
    module, _, name = qualname.rpartition(".")
    try:
        return getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError):
        return None


def _check_complete(app, env) -> None:
    missing = sorted(public_names() - getattr(env, "cdpr_api_documented", set()))
    if missing:
        logger.warning("the API chapter does not document %s: add their modules to a page of book/api/",
                       ", ".join(missing))


def _merge(app, env, docnames, other) -> None:
    env.cdpr_api_documented = getattr(env, "cdpr_api_documented", set()) | getattr(other, "cdpr_api_documented",
                                                                                 set())


def setup(app):
    for extension in ("sphinx.ext.autodoc", "sphinx.ext.autosummary", "sphinx.ext.napoleon"):
        app.setup_extension(extension)
    app.add_directive("cdpr-api", CdprApi)
    app.connect("autodoc-process-docstring", _escape_bars)
    app.connect("missing-reference", _resolve_top_level)
    app.connect("env-merge-info", _merge)
    app.connect("env-check-consistency", _check_complete)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
