"""Every chapter notebook executes cleanly and is stored without outputs.

Execution uses nbclient with the project's kernel, as the book build does.
A cell that raises, or that writes anything to stderr (warnings included),
fails the test. ``make test`` builds the book first, which executes every
notebook: when the book's executed copy (book/_build/jupyter_execute) is
newer than the notebook, the package and its data, and holds the same
cells, its outputs are checked instead of executing the notebook again.
"""

from __future__ import annotations

from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

from conftest import NOTEBOOKS, ROOT, timeout_s

EXECUTED = ROOT / "book" / "_build" / "jupyter_execute" / "notebooks"
SOURCES = [*(ROOT / "src" / "cdpr").rglob("*.py"), *(ROOT / "data").iterdir()]

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def _built(path: Path):
    """The book build's executed copy of ``path``, when it is fresh (newer than every input) and has its cells."""
    copy = EXECUTED / path.name
    if not copy.is_file() or copy.stat().st_mtime < max(p.stat().st_mtime for p in [path, *SOURCES]):
        return None
    built, source = nbformat.read(copy, as_version=4), nbformat.read(path, as_version=4)
    same = [c.source for c in built.cells] == [c.source for c in source.cells]
    return built if same else None


def _executed(path: Path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=round(timeout_s(240)), kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    return nb


def _ids(paths):
    return [p.stem for p in paths]


def test_there_is_a_notebook_per_chapter():
    numbers = [p.name[:2] for p in NOTEBOOKS]
    assert numbers == [f"{i:02d}" for i in range(10)], numbers


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_notebook_is_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    dirty = [i for i, c in enumerate(nb.cells)
             if c.cell_type == "code" and (c.outputs or c.execution_count is not None)]
    assert not dirty, f"{path.name}: cells {dirty} have outputs or execution counts; strip them"


@pytest.mark.notebook
@pytest.mark.timeout(300)
@pytest.mark.parametrize("path", NOTEBOOKS, ids=_ids(NOTEBOOKS))
def test_notebook_executes_without_errors_or_stderr(path):
    nb = _built(path) or _executed(path)
    stderr = [
        (i, "".join(o.get("text", "")))
        for i, c in enumerate(nb.cells) if c.cell_type == "code"
        for o in c.outputs if o.output_type == "stream" and o.name == "stderr"
    ]
    assert not stderr, f"{path.name} wrote to stderr: {stderr}"
    errors = [(i, o.get("ename")) for i, c in enumerate(nb.cells) if c.cell_type == "code"
              for o in c.outputs if o.output_type == "error"]
    assert not errors, f"{path.name} has error outputs: {errors}"
