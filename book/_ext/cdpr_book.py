"""Small Sphinx fixes for the offline book (loaded through ``sphinx.local_extensions`` in _config.yml).

sphinx-thebe (and sphinx-togglebutton) register their inline configuration scripts once per
``env-before-read-docs`` event, which the build fires more than once; the second thebe copy redeclares a ``const`` and
throws in the browser. Drop repeated script entries from every page.
"""

from __future__ import annotations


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


def setup(app):
    app.connect("html-page-context", _drop_repeated_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
