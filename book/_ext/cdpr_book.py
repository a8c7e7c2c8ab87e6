"""Small Sphinx fixes for the offline book (loaded through ``sphinx.local_extensions`` in _config.yml).

sphinx-thebe (and sphinx-togglebutton) register their inline configuration scripts once per
``env-before-read-docs`` event, which the build fires more than once; the second thebe copy redeclares a ``const`` and
throws in the browser. Drop repeated script entries from every page.

It also registers the pybtex style ``authoryear`` (pybtex's ``plain`` with labels such as
"Castrillón-Restrepo et al., 2020") so the bibliography's labels match the author-year citations
in the text (``bibtex_default_style: authoryear``).

Finally it starts the notebooks' kernels with CurveZMQ transport encryption: ipykernel logs "Kernel is running over
TCP without encryption" for every kernel that talks plain TCP. The setting is jupyter_client's
``KernelManager.transport_encryption`` ("auto": provision Curve keys when the kernelspec declares
``supported_encryption: curve``, as ipykernel's does); myst-nb (through jupyter-cache and nbclient) creates its kernel
managers without any traitlets configuration, so the setting is given as the trait's default.
"""

from __future__ import annotations

from pybtex.plugin import register_plugin
from pybtex.richtext import Text
from pybtex.style.formatting.plain import Style as PlainStyle
from pybtex.style.labels import BaseLabelStyle


def _script_key(js) -> tuple:
    attributes = getattr(js, "attributes", {}) or {}
    filename = getattr(js, "filename", js) or ""  # inline scripts come with None or ""
    return str(filename), tuple(sorted((k, str(v)) for k, v in attributes.items()))


def _drop_repeated_scripts(app, pagename, templatename, context, doctree):
    seen = set()
    unique = []
    for js in context.get("script_files", []):
        key = _script_key(js)
        if key not in seen:
            seen.add(key)
            unique.append(js)
    context["script_files"] = unique


def _who(entry) -> str:
    """Last names as the author_year citations print them; the title for a work without author or editor."""
    people = entry.persons.get("author") or entry.persons.get("editor") or []
    if not people:
        return Text.from_latex(entry.fields["title"]).render_as("text")
    last = [Text(*p.rich_last_names).render_as("text") for p in people]
    return last[0] if len(last) == 1 else f"{last[0]} and {last[1]}" if len(last) == 2 else f"{last[0]} et al."


class AuthorYearLabels(BaseLabelStyle):
    def format_labels(self, sorted_entries):
        for entry in sorted_entries:
            yield f"{_who(entry)}, {entry.fields.get('year', 'n.d.')}"


class AuthorYearStyle(PlainStyle):
    default_label_style = "authoryear"


def _encrypt_kernel_transport() -> None:
    import zmq
    from jupyter_client.manager import KernelManager

    if zmq.has("curve"):  # pyzmq's wheels bundle libsodium; without it the kernels keep plain TCP (and the warning)
        KernelManager.transport_encryption.default_value = "auto"


def setup(app):
    _encrypt_kernel_transport()
    register_plugin("pybtex.style.labels", "authoryear", AuthorYearLabels)
    register_plugin("pybtex.style.formatting", "authoryear", AuthorYearStyle)
    app.connect("html-page-context", _drop_repeated_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
