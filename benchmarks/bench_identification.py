"""Timings of §3.3.1: loading the step data, generating it, and each identification (medians)."""

from __future__ import annotations

import cdpr
from _timing import median_time


def main() -> None:
    est = cdpr.load_step_data().estimation()
    args = (est.time, est.pwm_percent, est.speed_deg_s)
    cases = {
        "load_step_data (checksum + parse)": cdpr.load_step_data,
        "make_step_data (simulate both experiments)": cdpr.identification.make_step_data,
        "identify_first_order (target <= 1 s)": lambda: cdpr.identify_first_order(*args),
        "identify_first_order with a dead time": lambda: cdpr.identify_first_order(*args, max_delay=0.5),
        "identify_second_order": lambda: cdpr.identification.identify_second_order(*args),
        "chapter 3.3.1 comparisons": lambda: cdpr.report.comparisons.chapter("3.3.1"),
    }
    print(f"{est.time.size} samples in the estimation experiment")
    for name, fn in cases.items():
        print(f"{name:45s} median {median_time(fn, repeat=7) * 1e3:8.1f} ms")


if __name__ == "__main__":
    main()
