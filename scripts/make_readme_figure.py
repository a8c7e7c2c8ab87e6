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
    inp = cdpr.SizingInput()  # Table 1, the default ("paper") reading of the sizing program
    robot = inp.robot()
    p0, p1 = inp.move(robot)
    lengths = cdpr.inverse_kinematics(robot, float(p0[0]), float(p0[1]))
    ax = cdpr.plots.draw_robot(robot, float(p0[0]), float(p0[1]), desired=inp.bounds(robot),
                               path=([float(p0[0]), float(p1[0])], [float(p0[1]), float(p1[1])]), lengths=lengths)
    out.parent.mkdir(parents=True, exist_ok=True)
    ax.figure.savefig(out, dpi=110, bbox_inches="tight")
    return out


if __name__ == "__main__":
    print(main(Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_OUT))
