"""cdpr.explorers.where: the app's index and each explorer's last line, in the book and under ``make app``."""

from __future__ import annotations

import json
import re

import pytest

from cdpr.explorers.where import _APP_ENV, _explorers, _in_app, _where_line, index_html
from conftest import ROOT


def test_the_index_lists_every_app_notebook_once():
    served = {p.name for p in (ROOT / "app").glob("*.ipynb")} - {"index.ipynb"}
    assert sorted(e.notebook for e in _explorers()) == sorted(served)


def test_each_explorer_is_its_notebooks_and_names_an_existing_chapter():
    for e in _explorers():
        app = json.loads((ROOT / "app" / e.notebook).read_text())
        cls = re.search(r"from cdpr\.explorers import (\w+App)", "".join(app["cells"][0]["source"])).group(1)
        assert cls == e.__name__, f"{e.notebook} serves {cls}, not {e.__name__}"
        assert e.title and e.purpose, e.__name__
        notebook = ROOT / e.page.replace(".html", ".ipynb")
        assert notebook.is_file(), e.page
        heading = json.loads(notebook.read_text())["cells"][0]["source"][0]
        assert heading.startswith(f"# {e.chapter.split()[0]}"), (e.chapter, heading)


@pytest.mark.parametrize("value,expected", [("", False), ("0", False), ("1", True), ("yes", True)])
def test_in_app_reads_the_variable(monkeypatch, value, expected):
    monkeypatch.setenv(_APP_ENV, value)
    assert _in_app() is expected


def test_outside_the_app_the_key_says_how_to_run_it_live(monkeypatch):
    monkeypatch.delenv(_APP_ENV, raising=False)
    assert "make app" in _where_line("sizing_app.ipynb") and "href" not in _where_line("sizing_app.ipynb")


def test_inside_the_app_the_key_links_to_the_index_and_the_chapter(monkeypatch):
    monkeypatch.setenv(_APP_ENV, "1")
    line = _where_line("tuning.ipynb")
    assert "make app" not in line
    assert "href='index.ipynb'" in line and "href='../static/book/notebooks/06_controllers.html'" in line


def test_unknown_notebook_is_refused():
    with pytest.raises(ValueError, match="notebook must be one of"):
        _where_line("nope.ipynb")


def test_index_html_has_each_title_purpose_and_chapter():
    page = index_html()
    for e in _explorers():
        assert f"href='{e.notebook}'" in page and e.purpose.replace("'", "&#x27;") in page
        assert f"../static/book/{e.page}" in page
