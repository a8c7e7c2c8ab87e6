"""Every chapter notebook executes cleanly and is stored without outputs.

Execution uses nbclient with the project's kernel, as the book build does.
A cell that raises, or that writes anything to stderr (warnings included),
fails the test.
"""

from __future__ import annotations

import nbformat
import pytest
from nbclient import NotebookClient

from conftest import NOTEBOOKS, timeout_s

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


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
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(nb, timeout=round(timeout_s(240)), kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    stderr = [
        (i, "".join(o.get("text", "")))
        for i, c in enumerate(nb.cells) if c.cell_type == "code"
        for o in c.outputs if o.output_type == "stream" and o.name == "stderr"
    ]
    assert not stderr, f"{path.name} wrote to stderr: {stderr}"
    errors = [(i, o.get("ename")) for i, c in enumerate(nb.cells) if c.cell_type == "code"
              for o in c.outputs if o.output_type == "error"]
    assert not errors, f"{path.name} has error outputs: {errors}"
