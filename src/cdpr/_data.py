"""Where the data files are: the package ``cdpr.data``.

The files stay in the repository's top-level ``data/`` folder (``data/README.md`` is their provenance page);
pyproject.toml maps the package ``cdpr.data`` onto that folder, so an installed wheel carries them in
``cdpr/data/`` and an editable install reads ``data/`` in place. Both are found with :mod:`importlib.resources`.
"""

from __future__ import annotations

import os
from importlib.resources import files
from pathlib import Path

__all__ = ["DATA_DIR", "data_path"]

#: The data folder: the package ``cdpr.data``, unless the environment variable ``CDPR_DATA`` names another.
DATA_DIR = Path(os.environ.get("CDPR_DATA") or str(files("cdpr.data")))


def data_path(name: str) -> Path:
    """Absolute path of a data file.

    Parameters
    ----------
    name : str
        File name inside :data:`DATA_DIR`, e.g. ``"paper.json"``.

    Returns
    -------
    pathlib.Path
        ``DATA_DIR / name`` (the file may not exist).
    """
    return DATA_DIR / name
