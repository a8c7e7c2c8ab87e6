"""The package installs as a wheel: built from the sources, installed into a fresh venv outside the repository.

The wheel is built from a copy of the files it is made of (pyproject.toml, README.md, src/, data/) in a temporary
folder, so the build leaves nothing in the work tree, without build isolation (setuptools is pinned in
requirements.txt), hence offline. The fresh venv has no pip and no packages of its own: the wheel goes in with
``--no-deps``, and a ``.pth`` file lends it this environment's site-packages for numpy, scipy, control, ... (a
``.pth`` line adds a folder to ``sys.path`` without running the ``.pth`` files in it, so the editable install of
this checkout stays invisible there). Every run happens in the temporary folder with ``CDPR_DATA`` unset.
"""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
import zipfile

import pytest

import cdpr
from conftest import ROOT, timeout_s

_BUILD_INPUTS = ("pyproject.toml", "README.md", "src", "data")

_PROBE = """
import json, cdpr
print(json.dumps({"file": cdpr.__file__, "paper_file": str(cdpr.PAPER.path),
                  "fit_percent": cdpr.PAPER["identification.fit_percent"].value,
                  "paper_keys": len(cdpr.PAPER), "step_samples": len(cdpr.load_step_data().time)}))
"""


def _run(args, cwd, env):
    done = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout_s(120))
    assert done.returncode == 0, f"{' '.join(map(str, args))} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(python of the fresh venv, the wheel, working folder, environment) after building and installing."""
    tmp = tmp_path_factory.mktemp("wheel")
    tree = tmp / "tree"
    for name in _BUILD_INPUTS:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, tree / name, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
        else:
            tree.mkdir(exist_ok=True)
            shutil.copy2(src, tree / name)
    env = {k: v for k, v in os.environ.items() if k not in ("CDPR_DATA", "PYTHONPATH")}
    _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "--no-index",
          "-w", tmp / "dist", tree], tmp, env)
    (wheel,) = (tmp / "dist").glob("*.whl")
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", venv], tmp, env)
    python = venv / "bin" / "python"
    purelib = _run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], tmp, env).strip()
    (venv / purelib / "_dependencies.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    _run([sys.executable, "-m", "pip", "--python", python, "install", "-q", "--no-deps", "--no-index", wheel],
         tmp, env)
    return python, wheel, tmp, env


def test_wheel_holds_every_module_and_data_file(installed):
    _, wheel, _, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    modules = {p.relative_to(ROOT / "src").as_posix() for p in (ROOT / "src" / "cdpr").rglob("*.py")}
    data = {f"cdpr/data/{p.name}" for p in (ROOT / "data").iterdir() if p.is_file()}
    assert modules - names == set(), "add the missing subpackages to [tool.setuptools] packages in pyproject.toml"
    assert data - names == set(), "add the missing data files to [tool.setuptools.package-data]"


def test_installed_package_reads_its_own_data(installed):
    python, _, tmp, env = installed
    out = json.loads(_run([python, "-W", "error", "-c", _PROBE], tmp, env))
    venv = str(tmp / "venv")
    assert out["file"].startswith(venv) and out["paper_file"].startswith(venv)
    # The reference: data/paper.json of this checkout, read with the json module alone.
    raw = json.loads((ROOT / "data" / "paper.json").read_text(encoding="utf-8"))
    assert out["fit_percent"] == raw["identification"]["fit_percent"]["value"]
    assert out["paper_keys"] == sum(len(v) for k, v in raw.items() if not k.startswith("_"))
    assert out["step_samples"] == len(cdpr.load_step_data().time)


def test_installed_cli_prints_json(installed):
    python, _, tmp, env = installed
    out = json.loads(_run([python, "-m", "cdpr", "size", "--json"], tmp, env))
    assert out["torque_Nm"] == cdpr.size_actuators().torque
