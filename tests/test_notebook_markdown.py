"""The chapters' markdown as MyST parses it: no line swallowed as a comment.

MyST reads a line whose first non-space character is ``%`` as a comment and drops it (mdit_py_plugins'
``myst_line_comment`` rule, which may interrupt a paragraph or a list item), so a sentence wrapped before a
per-cent sign loses its end. A glue role at the start of a line (``{glue:text}`x` % more``) is safe: the rule
looks at the source line, which starts with ``{``. The check parses every markdown cell with MyST's own parser,
configured with the book's extensions (book/_config.yml), and fails on any comment token.
"""

from __future__ import annotations

import nbformat
import pytest
import yaml
from markdown_it.renderer import RendererHTML
from myst_parser.config.main import MdParserConfig
from myst_parser.parsers.mdit import create_md_parser

from conftest import NOTEBOOKS, ROOT


def _parser():
    config = yaml.safe_load((ROOT / "book" / "_config.yml").read_text())
    extensions = set(config["parse"]["myst_enable_extensions"])
    return create_md_parser(MdParserConfig(enable_extensions=extensions), RendererHTML)


def _comments(text: str) -> list[str]:
    """The source lines MyST would drop as comments."""
    lines = text.splitlines()
    return [line for tok in _parser().parse(text) if tok.type == "myst_line_comment"
            for line in lines[tok.map[0]:tok.map[1]]]


def test_the_check_sees_what_myst_swallows():
    assert _comments("- the torque is 17.6\n  % above the stall torque") == ["  % above the stall torque"]
    assert _comments("{glue:text}`x:.1f` % above the stall torque") == []
    assert _comments("```\n% in a code block\n```") == []


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_markdown_line_is_a_myst_comment(path):
    nb = nbformat.read(path, as_version=4)
    bad = [(i, line) for i, cell in enumerate(nb.cells) if cell.cell_type == "markdown"
           for line in _comments(cell.source)]
    assert not bad, f"{path.name}: lines MyST drops as comments (cell, line): {bad}"
