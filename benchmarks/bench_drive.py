"""30 s of closed loop at 100 Hz through the drive model, per controller (target <= 50 ms).

Run: python benchmarks/bench_drive.py ; prints the median of 15 runs.
"""

import cdpr
from _timing import median_time


def main(repeats: int = 15) -> dict[str, float]:
    plant = cdpr.paper_motor().position_tf
    sig = cdpr.control.pattern_signal(0.01)
    out = {}
    for name, c in cdpr.paper_controllers().items():
        drive = cdpr.DriveParams(dead_band=0.3, anti_windup=True)
        out[name] = median_time(lambda c=c, d=drive: cdpr.simulate_drive(c, plant, sig.t, sig.r, d), repeats)
        print(f"{name:4s} {sig.t.size} samples: median {1e3 * out[name]:.1f} ms (target <= 50 ms)")
    return out


if __name__ == "__main__":
    main()
