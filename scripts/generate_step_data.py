"""Regenerate data/step_response.csv (SYNTHETIC) and its checksum file.

The "true" motor and noise are cdpr.identification.synthetic's defaults (Table 3 of the paper
plus documented assumptions); the seed is cdpr.identification.synthetic.SEED. Run from the
repository root:  python scripts/generate_step_data.py
"""

from __future__ import annotations

import cdpr
from cdpr._data import data_path
from cdpr.identification.synthetic import SEED


def main() -> None:
    path = data_path(cdpr.STEP_DATA_FILE)
    digest = cdpr.save_step_data(cdpr.make_step_data(SEED), path)
    print(f"wrote {path} ({path.stat().st_size} bytes), seed {SEED}")
    print(f"sha256 {digest}")


if __name__ == "__main__":
    main()
