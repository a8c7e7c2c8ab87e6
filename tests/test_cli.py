"""``python -m cdpr size`` and ``track``: the same numbers as the API, one-line errors with exit code 2."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest

import cdpr
from cdpr.cli import _build_parser, main
from cdpr.sizing.dynamics import _path_check
from cdpr.video import calibrate, frame_corners, track
from conftest import timeout_s
from references import CORR_RPM, CORR_TAU, PAPER_RPM, PAPER_TAU


def _json(capsys, *args):
    assert main(["size", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_table1_defaults_match_the_api(capsys):
    out = _json(capsys)
    res = cdpr.size_actuators()
    assert out["torque_Nm"] == res.torque
    assert out["speed_rad_s"] == res.speed
    assert out["speed_rpm"] == res.speed_rpm
    assert out["power_W"] == res.power
    assert out["power_hp"] == res.power_hp
    assert out["motor_path_ok"] is _path_check(res.input, cdpr.MotorSpec.from_paper(), res.time_law,
                                                         "forward").ok


def test_options_reach_the_model(capsys):
    out = _json(capsys, "--payload", "2", "--pulley-radius", "0.03", "--time-law", "quintic")
    res = cdpr.size_actuators(cdpr.SizingInput(payload=2.0, pulley_radius=0.03), "quintic")
    assert out["torque_Nm"] == res.torque and out["speed_rad_s"] == res.speed


def test_reading_flag(capsys):
    """Default 'paper' (Table 2 within 1 %); both readings are the hand closed forms of references.py."""
    paper = _json(capsys)
    assert paper["reading"] == "paper" and paper["motor_path_quadrant"] == "braking" and paper["motor_path_ok"]
    assert paper["motor_reverse_quadrant"] == "motoring" and paper["motor_reverse_ok"] and not paper["motor_corner_ok"]
    assert paper["torque_Nm"] == pytest.approx(1.3741, rel=0.01) and paper["speed_rpm"] == pytest.approx(16.7119,
                                                                                                       rel=0.01)
    corr = _json(capsys, "--reading", "corrected")
    assert corr["reading"] == "corrected" and not corr["motor_path_ok"] and not corr["motor_rest_ok"]
    assert corr["torque_Nm"] == pytest.approx(CORR_TAU, rel=1e-9) and corr["speed_rpm"] == pytest.approx(CORR_RPM,
                                                                                                        rel=1e-9)
    assert paper["torque_Nm"] == pytest.approx(PAPER_TAU, rel=1e-9) and paper["speed_rpm"] == pytest.approx(PAPER_RPM,
                                                                                                          rel=1e-9)
    assert main(["size", "--reading", "corrected"]) == 0
    assert "'corrected' reading" in capsys.readouterr().out


def test_motor_options(capsys):
    out = _json(capsys, "--stall-torque", "10", "--free-speed-rpm", "300")
    motor = cdpr.MotorSpec(10.0, cdpr.units.rpm_to_rad_s(300))
    assert out["motor_corner_load"] == pytest.approx(cdpr.size_actuators().corner_check(motor, "motoring").load)
    assert out["motor_path_load"] == pytest.approx(_path_check(None, motor, "constant", "forward").load)
    assert out["motor_path_ok"] and out["motor_corner_ok"] and out["motor_rest_load"] == pytest.approx(
        cdpr.size_actuators().torque / 10.0)


def test_motor_verdict_leads_along_the_path(capsys):
    """The along-path loads by hand from the move's own (torque, speed) pairs: the drop pays cable out while the
    torque pulls it in (braking, |τ|/τ_s - |ω|/ω_0), the lift winds it in (motoring, |τ|/τ_s + |ω|/ω_0); the corner
    (peak torque with peak speed, lifting) bounds the lift from above."""
    out = _json(capsys)
    motor = cdpr.MotorSpec.from_paper()
    prof = cdpr.size_actuators(cdpr.SizingInput(), "constant")
    tau, om = abs(prof.drum_torque) / motor.stall_torque, abs(prof.drum_speed) / motor.free_speed
    assert prof.drum_torque.min() > 0 and prof.drum_speed.min() >= 0  # pulls in throughout, pays out throughout: a drop
    assert out["motor_path_load"] == pytest.approx((tau - om).max(), rel=1e-12)
    assert out["motor_reverse_load"] == pytest.approx((tau + om).max(), rel=1e-12)
    res = cdpr.size_actuators()
    corner = res.torque / motor.stall_torque + res.speed / motor.free_speed
    assert out["motor_corner_load"] == pytest.approx(corner, rel=1e-12)
    assert corner >= out["motor_reverse_load"]
    assert main(["size"]) == 0
    lines = [ln for ln in capsys.readouterr().out.splitlines() if "Motor" in ln or "bound" in ln]
    assert "along the path, as set" in lines[0] and "braking" in lines[0] and "(OK" in lines[0]
    assert "Corner bound, lifting" in lines[-2] and "(OVER)" in lines[-2] and "at rest" in lines[-1]
    assert all("along the path" in ln or "bound" in ln for ln in lines)


def test_table_output(capsys):
    assert main(["size"]) == 0
    text = capsys.readouterr().out
    res = cdpr.size_actuators()
    assert f"{res.torque:.6g}" in text and f"{res.speed_rpm:.6g}" in text and f"{res.power_hp:.6g}" in text
    assert "Minimum torque required" in text


@pytest.mark.parametrize("args,needle", [
    (["size", "--payload", "-1"], "--payload"),
    (["size", "--payload", "abc"], "--payload"),
    (["size", "--min-tension-factor", "0.5"], "--min-tension-factor"),
    (["size", "--x-final", "2"], "--x-final"),
    (["size", "--time-law", "cubic"], "--time-law"),
    (["size", "--reading", "ours"], "--reading"),
    (["size", "--stall-torque", "0"], "--stall-torque"),
    (["size", "--free-speed-rpm", "-5"], "--free-speed-rpm must be a finite number > 0 (rpm), got -5.0"),
    (["size", "--effector-width", "2"], "the frame's width (--workspace-length × --dimension-factor)"),
    (["size", "--no-such-option"], "unrecognized"),
    (["--payload", "2"], "command"),
])
def test_bad_arguments_one_line_exit_2(capsys, args, needle):
    with pytest.raises(SystemExit) as exc:
        code = main(args)
        raise SystemExit(code)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and needle in err


@pytest.mark.parametrize("flag", [a.option_strings[0] for a in _build_parser()._subparsers._group_actions[0]
                                  .choices["size"]._actions if a.type is float])
def test_a_bad_size_number_is_named_by_its_flag(capsys, flag):
    """Every number flag of ``cdpr size`` given a value out of its range: the one-line message names the flag,
    never the model's parameter (``min_tension_factor``) or another identifier."""
    assert main(["size", f"{flag}=-1e6"]) == 2
    err = capsys.readouterr().err
    assert flag in err and not re.search(r"\b[a-z]+_[a-z_]+\b", err), err


def test_python_dash_m_entry_point():
    ok = subprocess.run([sys.executable, "-m", "cdpr", "size", "--json"], capture_output=True, text=True,
                        timeout=timeout_s(120))
    assert ok.returncode == 0 and json.loads(ok.stdout)["torque_Nm"] == cdpr.size_actuators().torque
    bad = subprocess.run([sys.executable, "-m", "cdpr", "size", "--payload", "0"], capture_output=True,
                         text=True, timeout=timeout_s(120))
    assert bad.returncode == 2 and bad.stdout == "" and len(bad.stderr.splitlines()) == 1


# --- python -m cdpr track (cdpr.video) ------------------------------------------------------------------------------
def _points(video):
    return [f"{c:.4f}" for c in video.pixels.ravel()]


def test_cli_track_writes_the_csv_and_reports_progress(tmp_path, small_video, capsys):
    """The exact corners, no snapping, no lens: the path is the package's for the same calibration."""
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--no-snap", "--lens", "none"]) == 0
    captured = capsys.readouterr()
    assert "cdpr track: 16/16 frames" in captured.err
    cal = calibrate(small_video.pixels.round(4), frame_corners(small_video.robot), (480, 270))
    ref = track(small_video.path, cal)
    assert ref.with_uncertainty(1.0).deviation_line in captured.out
    lines = out.read_text().splitlines()
    notes = [ln for ln in lines if ln.startswith("# calibration point")]
    assert len(notes) == 4 and len(lines) == 4 + 1 + 1 + 16  # points, the lens, the header, a row a frame
    for note, r_px in zip(notes, cal.residuals_px, strict=True):
        assert f"residual {r_px:.3f} px" in note


@pytest.mark.parametrize("points, message", [
    (["1", "1", "2", "2", "3", "3", "4", "4"], "pixels are collinear"),
    (["1", "1", "900", "2", "300", "200", "4", "200"], "point 2 (900, 2) px is outside the 480 × 270 px picture"),
])
def test_cli_track_bad_points_exit_2_and_write_nothing(tmp_path, small_video, capsys, points, message):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *points, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and not out.exists()


def test_cli_track_marker_never_found_writes_nothing(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--colour", "#2040ff"]) == 2
    assert "was found in none of its 16 frames" in capsys.readouterr().err and not out.exists()


def test_cli_track_first_frame_writes_the_grid_and_exits(tmp_path, small_video, capsys):
    import cv2

    png = tmp_path / "frame.png"
    assert main(["track", str(small_video.path), "--first-frame", str(png)]) == 0
    image = cv2.imread(str(png))
    assert image.shape[:2] == (270, 480)  # the video's own size: pixels read off it are the video's
    assert str(png) in capsys.readouterr().out


def test_cli_track_needs_points_and_out_unless_first_frame(tmp_path, small_video, capsys):
    assert main(["track", str(small_video.path)]) == 2
    err = capsys.readouterr().err
    assert "--points and --out required" in err and "--first-frame" in err and err.count("\n") == 1


def test_cli_track_snaps_typed_points_to_the_marks(tmp_path, small_video, capsys):
    """Corners typed as whole pixels (up to ~1.5 px off) snap back: the path is the one from the true pixels."""
    out = tmp_path / "path.csv"
    typed = [f"{c:.0f}" for c in small_video.pixels.ravel()]
    assert main(["track", str(small_video.path), "--points", *typed, "--out", str(out), "--lens", "none"]) == 0
    err = capsys.readouterr().err
    assert err.count("snapped to") == 4
    exact = track(small_video.path, calibrate(small_video.pixels, frame_corners(small_video.robot), (480, 270)))
    rows = [line.split(",") for line in out.read_text().splitlines() if not line.startswith("#")][1:]
    xs = [float(r[1]) for r in rows if r[1]]
    assert max(abs(a - b) for a, b in zip(xs, exact.x[exact.found], strict=True)) < 1e-3  # m: 1 mm


def test_cli_track_no_snap_keeps_the_typed_points(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--no-snap", "--lens", "none"]) == 0
    assert "snapped" not in capsys.readouterr().err


def test_cli_track_extra_point_is_a_fifth_calibration_point(tmp_path, small_video, capsys):
    """A fifth point of known frame coordinates: the bottom bar's midpoint, where the true calibration images it."""
    cal = small_video.calibration
    w = small_video.robot.frame_width
    u, v = (float(c) for c in cal.to_pixels(w / 2, 0.0))
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--no-snap", "--lens", "none", "--extra-point", f"{u:.4f}", f"{v:.4f}", f"{w / 2}", "0"]) == 0
    err = capsys.readouterr().err
    assert "point 5 residual" in err


@pytest.mark.parametrize("spec", ["none", "-0.03", "auto"])
def test_cli_track_lens_options_say_what_they_used(tmp_path, small_video, capsys, spec):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--lens", spec]) == 0
    assert "lens" in capsys.readouterr().err


def test_cli_track_bad_lens_is_one_line(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--lens", "fisheye"]) == 2
    err = capsys.readouterr().err
    assert "--lens" in err and err.count("\n") == 1 and not out.exists()


def test_cli_track_overlay_writes_every_frame(tmp_path, small_video, capsys):
    from cdpr.video import VideoReader

    out, overlay = tmp_path / "path.csv", tmp_path / "overlay.mp4"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out),
                 "--overlay", str(overlay)]) == 0
    with VideoReader(overlay) as reader:
        assert reader.size == (480, 270) and sum(1 for _ in reader) == 16
    assert str(overlay) in capsys.readouterr().out


def test_cli_track_reports_the_deviation_with_its_uncertainty(tmp_path, small_video, capsys):
    out = tmp_path / "path.csv"
    assert main(["track", str(small_video.path), "--points", *_points(small_video), "--out", str(out)]) == 0
    captured = capsys.readouterr()
    assert " ± " in captured.out and "mm" in captured.out
    assert captured.err.count("16/16 frames") == 1  # progress printed once


def test_cli_alone_lists_the_commands_and_has_a_version(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    assert "size" in out and "track" in out
    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0 and cdpr.__version__ in capsys.readouterr().out


def test_cli_closed_pipe_ends_quietly():
    """``cdpr size --json | head -2``: no BrokenPipeError traceback."""
    run = subprocess.run(f"{sys.executable} -m cdpr size --json | head -2", shell=True, capture_output=True,
                         text=True, timeout=timeout_s(120))
    assert len(run.stdout.splitlines()) == 2 and "Traceback" not in run.stderr and "BrokenPipe" not in run.stderr


def test_cli_size_prints_no_unit_one():
    """A motor load (1 = the motor's limit) is printed "of the limit", a ratio flag is "a ratio": never "1"."""
    out = subprocess.run([sys.executable, "-m", "cdpr", "size"], capture_output=True, text=True,
                         timeout=timeout_s(120)).stdout
    assert [ln.split()[-1] for ln in out.splitlines() if ln.rstrip().endswith(" 1")] == []
    assert out.count("of the limit") == 4
    helptext = subprocess.run([sys.executable, "-m", "cdpr", "size", "--help"], capture_output=True, text=True,
                              timeout=timeout_s(120)).stdout
    assert "(1)" not in helptext and "--dimension-factor RATIO" in helptext


def test_cli_track_not_a_video_is_one_line_on_stderr(tmp_path):
    """An mp4 with no moov atom (random bytes): FFmpeg's own "moov atom not found" (printed by OpenCV's backend
    to the process's stderr, hence a subprocess here) stays quiet; only cdpr's one line is shown."""
    bad = tmp_path / "broken.mp4"
    bad.write_bytes(b"\x00\x00\x00\x18ftypmp42\x00\x00\x00\x00mp42isom" + bytes(4000))
    run = subprocess.run([sys.executable, "-m", "cdpr", "track", str(bad), "--first-frame", str(tmp_path / "f.png")],
                         capture_output=True, text=True, timeout=timeout_s(120))
    assert run.returncode == 2
    assert run.stderr.splitlines() == [f"cdpr track: error: {bad} is not a video; give an mp4 or avi file "
                                       "(H.264, MPEG-4 or MJPG)"], run.stderr
