"""Where the repository's ``data/`` folder is."""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["DATA_DIR", "data_path"]

#: The repository's data folder; ``CDPR_DATA`` overrides it.
DATA_DIR = Path(os.environ.get("CDPR_DATA", Path(__file__).resolve().parents[2] / "data"))


def data_path(name: str) -> Path:
    """Absolute path of the data file ``name`` in :data:`DATA_DIR`."""
    return DATA_DIR / name
