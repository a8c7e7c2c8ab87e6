"""Regenerate data/step_response.csv (SYNTHETIC) and its checksum file.

The "true" motor and noise are cdpr.identification.synthetic's defaults (Table 3 of the paper
plus documented assumptions); the seed is cdpr.identification.make_step_data's default. Run from the
repository root:  python scripts/generate_step_data.py
"""

from __future__ import annotations

import cdpr
from cdpr._data import data_path
from cdpr.identification.stepdata import _STEP_DATA_FILE


def main() -> None:
    path = data_path(_STEP_DATA_FILE)
    data = cdpr.identification.make_step_data()
    digest = data.save(path)
    print(f"wrote {path} ({path.stat().st_size} bytes), seed {data.metadata['seed']}")
    print(f"sha256 {digest}")


if __name__ == "__main__":
    main()
