"""Command line: ``python -m cdpr size ...`` (the actuators) and ``python -m cdpr track VIDEO ...`` (a path).

``size [--payload 2 --pulley-radius 0.03 ...] [--reading corrected] [--json]``
prints the actuator sizing of :func:`cdpr.size_actuators` (paper §3.1) under
the chosen reading of the paper's program (``--reading``, default
``paper``; :data:`cdpr.sizing.SIZING_READINGS`) and its check against a motor's
torque–speed line (default: the paper's Table 3 motor): first along the
path (:func:`cdpr.motor_checks`: each instant's torque with its speed,
the move as set and run backwards), then the corner, peak torque with peak
speed while lifting, a conservative bound, and holding the peak torque at
rest, the bound while braking. Every motor line names its convention.

``track VIDEO --points U1 V1 U2 V2 U3 V3 U4 V4 --out path.csv [--frame-size W H]
[--colour '#1ec83c'] [--extra-point U V X Y ...] [--lens auto|none|K1|camera.json] [--no-snap]
[--overlay out.mp4]`` measures the effector's path from a video
(:func:`cdpr.video.track`, paper §4): the points are where the frame's
corners show in the video's first frame (px), bottom-left, bottom-right,
then the right and the left pulley (:func:`cdpr.video.frame_corners`; the
frame is the Table 1 robot's unless ``--frame-size`` says otherwise); each
``--extra-point`` adds a point of known frame coordinates (m), and more than
four points are solved in the least-squares sense. Every point is snapped to
the sub-pixel centre of the mark under it unless ``--no-snap``; the lens
is estimated from the frame's straight profiles (``--lens auto``, the
default; :func:`cdpr.video.calibrate_on_frame`).
``track VIDEO --first-frame frame.png`` writes the first frame with a pixel
grid (to read the points off) and exits. It writes the CSV atomically (the
calibration's points and residuals in its ``#`` header lines), prints
progress on stderr and a summary on stdout, the largest deviation with its
uncertainty from ±1 px on every calibration point
(:meth:`cdpr.video.TrackedPath.with_uncertainty`). Bad arguments or input print
one line to stderr and exit with code 2.

``python -m cdpr`` alone lists the commands; ``--version`` prints the
version. Output cut short by a closed pipe (``cdpr size --json | head``)
ends quietly, as Unix tools do.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from collections.abc import Callable
from dataclasses import fields
from pathlib import Path
from typing import NoReturn

from . import __version__
from ._validate import positive
from .model.trajectory import TIME_LAWS
from .sizing.actuators import SizingResult, size_actuators
from .sizing.dynamics import motor_checks
from .sizing.inputs import SIZING_READINGS, SizingInput, table1_robot
from .sizing.torque_speed import MotorSpec
from .units import m_to_mm, rad_s_to_rpm, rpm_to_rad_s
from .video.calibration import PlaneCalibration
from .video.lens import calibrate_on_frame
from .video.overlay import write_overlay
from .video.tracking import TrackedPath, VideoReader, track

__all__ = ["main"]

# Flags and their units; a ratio has none (its help and metavar say "ratio", never "1").
_UNITS = {"payload": "kg", "dimension_factor": "", "min_tension_factor": "", "move_time": "s"}
_OF_LIMIT = "of the limit"  # what a motor load (1 = the motor's limit) is printed with
# SizingInput's fields given as numbers (the rest, ``reading``, is a choice).
_NUMBERS = tuple(f.name for f in fields(SizingInput) if f.name != "reading")


class _OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line and exit code 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _build_parser() -> argparse.ArgumentParser:
    """The ``cdpr`` argument parser (sub-commands ``size`` and ``track``)."""
    parser = _OneLineParser(prog="cdpr", description="Models of the paper's parametric planar cable robot.")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_OneLineParser)
    size = sub.add_parser("size", help="size the actuators (paper §3.1, Tables 1-3)",
                          description="Size the two motors; defaults are the paper's Table 1.")
    defaults = SizingInput()
    for name in _NUMBERS:
        unit = _UNITS.get(name, "m")
        size.add_argument(f"--{name.replace('_', '-')}", type=float, default=getattr(defaults, name),
                          metavar=unit.upper() or "RATIO",
                          help=f"{name.replace('_', ' ')} ({unit or 'a ratio'}); default %(default)s")
    motor = MotorSpec.from_paper()
    size.add_argument("--reading", choices=SIZING_READINGS, default=defaults.reading,
                      help="reading of the paper's program: 'paper' (desired workspace from y = 0, eq. 8 as "
                           "printed; reproduces Table 2) or 'corrected' (workspace inside the frame, eq. 8 "
                           "derived); default %(default)s")
    size.add_argument("--time-law", choices=TIME_LAWS, default="constant", help="the move's time law")
    size.add_argument("--stall-torque", type=float, default=motor.stall_torque,
                      help="motor stall torque (N m); default Table 3's %(default)s")
    size.add_argument("--free-speed-rpm", type=float, default=rad_s_to_rpm(motor.free_speed),
                      help="motor free speed (rpm); default Table 3's %(default)s")
    size.add_argument("--json", action="store_true", help="print JSON instead of a table")
    _track_parser(sub)
    return parser


def _track_parser(sub: argparse._SubParsersAction[_OneLineParser]) -> None:
    rob = table1_robot()
    trk = sub.add_parser("track", help="measure the effector's path from a video (paper §4)",
                         description="Track the effector's marker through a video and write its path as CSV. "
                                     "Start with --first-frame to read the corners' pixels off a grid.")
    trk.add_argument("video", metavar="VIDEO", help="the video file (mp4 or avi)")
    trk.add_argument("--first-frame", metavar="PNG",
                     help="write the video's first frame with a pixel grid to PNG and exit")
    trk.add_argument("--points", type=float, nargs=8, metavar="PX",
                     help="u v of the frame's bottom-left, bottom-right, right-pulley and left-pulley corners in "
                          "the first frame (px)")
    trk.add_argument("--extra-point", type=float, nargs=4, action="append", default=[], metavar=("U", "V", "X", "Y"),
                     help="another calibration point: its pixel (u, v) and its frame coordinates (x, y) (m); "
                          "repeatable")
    trk.add_argument("--out", metavar="CSV", help="the CSV file to write")
    trk.add_argument("--frame-size", type=float, nargs=2, default=(rob.frame_width, rob.frame_height),
                     metavar="M", help="the frame's width W and height H (m); default the Table 1 robot's")
    trk.add_argument("--colour", dest="marker_color", default="#1ec83c",
                     help="the marker's colour, '#rrggbb'; default %(default)s")
    trk.add_argument("--lens", default="auto", metavar="auto|none|K1|JSON",
                     help="the lens's radial distortion: 'auto' (estimated from the frame's straight profiles; "
                          "none when they are not found), 'none', a number k1 (the distortion at the image's "
                          "corners as a fraction, < 0 barrel) or a camera.json; default %(default)s")
    trk.add_argument("--no-snap", action="store_true",
                     help="keep the points as typed (by default each is moved to the sub-pixel centre of the "
                          "mark under it)")
    trk.add_argument("--overlay", metavar="MP4",
                     help="also write the video with the detected marker circled on every frame")


def _format_result(res: SizingResult, motor: MotorSpec) -> str:
    """The result and the motor checks as an aligned text table, the along-path check first.

    Parameters
    ----------
    res : SizingResult
        The sizing printed.
    motor : MotorSpec
        The motor it is checked against.
    """
    chk = motor_checks(res, motor)
    path, reverse, corner, rest = chk["path"], chk["reverse"], chk["corner"], chk["rest"]

    def verdict(load: float) -> str:
        return "OK" if load <= 1.0 else "OVER"

    rows = [
        ("Minimum torque required", f"{res.torque:.6g}", "N m"),
        ("Maximum velocity", f"{res.speed:.6g}", "rad/s"),
        ("Maximum velocity", f"{res.speed_rpm:.6g}", "rpm"),
        ("Power", f"{res.power:.6g}", "W"),
        ("Power", f"{res.power_hp:.6g}", "HP"),
        ("Frame (W x H)", f"{res.robot.frame_width:.6g} x {res.robot.frame_height:.6g}", "m"),
        ("Torque peaks at", f"({res.peak_location[0]:.4g}, {res.peak_location[1]:.4g}), {res.peak_side}", "m"),
        ("Lowest tension / required", f"{res.min_tension:.4g} / {res.min_tension_required:.4g}", "N"),
        (path.label, f"{path.load:.4g} ({verdict(path.load)}, {path.quadrant})", _OF_LIMIT),
        (reverse.label, f"{reverse.load:.4g} ({verdict(reverse.load)}, {reverse.quadrant})", _OF_LIMIT),
        ("Motor torque margin along the path", f"{100 * path.torque_margin:+.2f}", "%"),
        ("Motor speed margin along the path", *((f"{100 * path.speed_margin:+.2f}", "%")
                                                if path.quadrant == "motoring" else ("unbounded", "(braking)"))),
        (corner.label, f"{corner.load:.4g} ({verdict(corner.load)})", _OF_LIMIT),
        (rest.label, f"{rest.load:.4g} ({verdict(rest.load)})", _OF_LIMIT),
    ]
    width = max(len(r[0]) for r in rows)
    vwidth = max(len(r[1]) for r in rows)
    lines = [f"Actuator sizing ('{res.input.reading}' reading, {res.time_law} time law)"]
    lines += [f"  {q.ljust(width)}  {v.rjust(vwidth)}  {u}" for q, v, u in rows]
    return "\n".join(lines)


def _json_checks(res: SizingResult, motor: MotorSpec) -> dict:
    """The motor checks for ``--json``, each key naming its convention (``path``, ``reverse``, ``corner``, ``rest``)."""
    chk = motor_checks(res, motor)
    out: dict[str, object] = {}
    for name in ("path", "reverse"):
        c = chk[name]
        out |= {f"motor_{name}_load": c.load, f"motor_{name}_ok": c.ok, f"motor_{name}_quadrant": c.quadrant,
                f"motor_{name}_torque_margin": c.torque_margin,
                f"motor_{name}_speed_margin": c.speed_margin if math.isfinite(c.speed_margin) else None}
    return {**out, "motor_corner_load": chk["corner"].load, "motor_corner_ok": chk["corner"].ok,
            "motor_rest_load": chk["rest"].load, "motor_rest_ok": chk["rest"].ok}


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the exit code (0, or 2 for bad arguments).

    Parameters
    ----------
    argv : list of str, optional
        Arguments after the program name; default ``sys.argv[1:]``.
    """
    parser = _build_parser()
    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        parser.print_help()
        return 0
    args = parser.parse_args(argv)
    try:
        return _track(args) if args.command == "track" else _size(args)
    except BrokenPipeError:  # the reader went away (``| head``): stop quietly, as Unix tools do
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # nothing left to flush at exit
        return 1


def _flags(message: str) -> str:
    """A model's message with each parameter named by its ``cdpr size`` flag (``--min-tension-factor``)."""
    for name in (*_NUMBERS, "stall_torque"):
        message = re.sub(rf"(?<![\w-]){name}\b", f"--{name.replace('_', '-')}", message)
    for side, flag in (("width", "length"), ("height", "height")):
        message = message.replace(f"frame_{side}", f"the frame's {side} (--workspace-{flag} × --dimension-factor)")
    return message


def _size(args: argparse.Namespace) -> int:
    """``cdpr size``: the sizing table or JSON; 0, or 2 with one line on stderr."""
    try:
        inp = SizingInput(**{name: getattr(args, name) for name in _NUMBERS}, reading=args.reading)
        free_speed = rpm_to_rad_s(positive("--free-speed-rpm", args.free_speed_rpm, "rpm"))
        motor = MotorSpec(args.stall_torque, free_speed, "command line")
        res = size_actuators(inp, args.time_law)
    except (ValueError, TypeError) as err:
        print(f"cdpr size: error: {_flags(str(err))}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({**res.as_dict(), **_json_checks(res, motor)}, indent=2))
    else:
        print(_format_result(res, motor))
    return 0


def _progress() -> Callable[[int, int], None]:
    """A progress printer for :func:`cdpr.video.track` that prints each count once (on stderr)."""
    shown: set[int] = set()

    def progress(done: int, total: int) -> None:
        if done not in shown:
            shown.add(done)
            print(f"cdpr track: {done}/{total or '?'} frames", file=sys.stderr, flush=True)
    return progress


def _calibration(args: argparse.Namespace) -> PlaneCalibration:
    """The calibration from the typed points (:func:`cdpr.video.calibrate_on_frame`: snapped unless
    ``--no-snap``, the lens resolved from ``--lens``); each step said on stderr."""
    w, h = (positive(f"--frame-size {n}", v, "m") for n, v in zip("WH", args.frame_size, strict=True))
    pixels = [args.points[i:i + 2] for i in range(0, 8, 2)] + [e[:2] for e in args.extra_point]
    points = [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)] + [e[2:] for e in args.extra_point]
    with VideoReader(args.video) as reader:
        first = reader.first_frame
    try:
        done = calibrate_on_frame(first, pixels, points, args.lens, snap=not args.no_snap)
    except ValueError as err:
        raise ValueError(f"--lens {args.lens}: {err}" if "lens" in str(err) and "--lens" not in str(err)
                         else str(err)) from None
    assert done.pixels is not None  # calibrate_on_frame keeps its points
    for k, ((u0, v0), (u1, v1), kind, message) in enumerate(zip(done.typed, done.pixels, done.snap_kinds,
                                                                  done.snap_messages, strict=True), start=1):
        if kind != "none":
            print(f"cdpr track: point {k}: ({u0:g}, {v0:g}) snapped to ({u1:.2f}, {v1:.2f}) px ({kind})",
                  file=sys.stderr)
        elif message:
            print(f"cdpr track: {message}", file=sys.stderr)
    print(f"cdpr track: {done.lens_message}", file=sys.stderr)
    cal = done
    for k, (r_px, r_m) in enumerate(zip(cal.residuals_px, cal.residuals_m, strict=True), start=1):
        print(f"cdpr track: point {k} residual {r_px:.2f} px, {m_to_mm(r_m):.2f} mm", file=sys.stderr)
    return cal


def _track(args: argparse.Namespace) -> int:
    """``cdpr track``: the first frame with a grid, or the path from a video as CSV; 0, or 2 with one line on
    stderr."""
    try:
        if args.first_frame is not None:
            out = write_overlay(args.video, None, args.first_frame)
            print(f"{out}: the first frame of {Path(args.video).name} with a pixel grid; read the corners' u v "
                  "off it for --points")
            return 0
        missing = [flag for flag, value in (("--points", args.points), ("--out", args.out)) if value is None]
        if missing:
            raise ValueError(f"{' and '.join(missing)} required (or --first-frame PNG to see the first frame)")
        if not Path(args.out).resolve().parent.is_dir():
            raise ValueError(f"--out: the folder of {args.out!r} does not exist; create it or give another path")
        cal = _calibration(args)
        path = track(args.video, cal, args.marker_color, progress=_progress())
        path.csv(args.out)
        if args.overlay is not None:
            write_overlay(args.video, path, args.overlay)
    except ValueError as err:
        print(f"cdpr track: error: {err}", file=sys.stderr)
        return 2
    print(_summary(path, args))
    return 0


def _summary(path: TrackedPath, args: argparse.Namespace) -> str:
    """The line ``cdpr track`` ends with: frames, the largest deviation with its uncertainty (the path's own
    calibration, 1 px on each point), the files."""
    files = args.out + (f" and {args.overlay}" if args.overlay is not None else "")
    spread = path.with_uncertainty(1.0).deviation_line
    return (f"{path.source}: {path.n_frames} frames at {path.fps:g} fps, {path.n_lost} lost; {spread} "
            f"(±1 px on every calibration point) from the straight line between its ends, "
            f"{path.max_deviation_percent:.3g} % of {m_to_mm(path.length):.1f} mm; written to {files}")
