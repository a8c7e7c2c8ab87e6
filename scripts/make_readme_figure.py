"""Draw the README's picture: the paper's Table 1 robot at the start of its sizing move.

The PNG is committed (a README cannot show a build artefact), so keep it small; redraw it with
``make readme-figure`` (or ``python scripts/make_readme_figure.py [OUT.png]``) after changing the drawing.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import cdpr  # noqa: E402
import cdpr.plots  # noqa: E402

DEFAULT_OUT = Path(__file__).resolve().parents[1] / "book" / "images" / "robot.png"


def main(out: Path = DEFAULT_OUT) -> Path:
    """Draw the robot and write it to ``out`` (PNG, about 40 kB); return the path."""
    robot = cdpr.table1_robot()
    v = cdpr.PAPER.value
    length, height = v("sizing_input.workspace_length"), v("sizing_input.workspace_height")
    x0, y0 = robot.desired_to_frame(v("sizing_input.x_initial"), v("sizing_input.y_initial"), length, height)
    x1, y1 = robot.desired_to_frame(v("sizing_input.x_final"), v("sizing_input.y_final"), length, height)
    ax = cdpr.plots.draw_robot(robot, float(x0), float(y0), desired=robot.desired_workspace(length, height),
                               path=([float(x0), float(x1)], [float(y0), float(y1)]))
    out.parent.mkdir(parents=True, exist_ok=True)
    ax.figure.savefig(out, dpi=110, bbox_inches="tight")
    return out


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_OUT))
