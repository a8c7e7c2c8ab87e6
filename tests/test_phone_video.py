"""The headline of the video measurement, at reduced size: a synthetic video filmed the way a phone on a tripod films
it, measured the way a person does (labelled synthetic, seeded).

The phone: H.264 at crf 23 (libx264, 4:2:0), a wide lens whose barrel distortion is 6 % of the radius at the image's
corners (``video_frames.corner_camera``), light flickering ±10 % from frame to frame, and a skin-coloured hand
crossing the orange marker (the hand's hue) for six frames, four of them hiding more than half of it. The person:
the four corners typed as whole pixels 1 to 1.5 px off (the nearest whole pixel, then one more away from the
truth, on every coordinate: ``video_frames.typed_corners``), snapped and the lens estimated from the frame
(``calibrate_on_frame(lens="auto", snap=True)``), as the CLI and the explorer do by default.
The truth is the renderer's.

Size: 960 × 540 at 10 fps, 2.5 s of each of the paper's loaded moves (26 frames), against the paper's 1920 × 1080 at
60 fps (benchmarks/bench_video.py runs the same scene at full size and checks the targets there: <= 0.5 mm RMS,
<= 1.5 mm worst). The bound here is stated in pixels of the frame at the workspace's centre (1.65 mm at this
size): the marker is 18 px across here (its colour 9 px in 4:2:0), so its centre, like the snapped corners, is good
to a fraction of this larger pixel. Over 6 seeds of the noise and the three moves this scene measured at most
0.31 px RMS and 1.16 px worst; the bound is 0.35 px RMS and 1.25 px worst (0.58 mm and 2.1 mm at this size).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from video_frames import CORNER_K1, corner_camera, corner_k1, typed_corners

from cdpr.video import VideoReader, calibrate_on_frame, frame_corners, render_move, track

PHONE = dict(crf=23, flicker=0.1, hand=(10, 16))  # what a phone's video adds to the picture
ORANGE = "#ff7f0e"  # the hue of skin
RMS_PX, WORST_PX = 0.35, 1.25  # of the frame at the workspace's centre, over the visible frames
FALSE_OK_PX = 2.0  # an "ok" frame farther than this from the truth is a false lock


@pytest.mark.parametrize("name", ["horizontal", "diagonal", "vertical"])
def test_a_phone_video_measured_as_a_person_does(tmp_path, robot, simulated_moves, name):
    video = render_move(tmp_path / f"{name}.mp4", robot, simulated_moves[name],
                        dataclasses.replace(corner_camera(960, 540, fps=10), **PHONE), marker_color=ORANGE,
                        duration=2.5, seed=1)
    assert corner_k1(video) == pytest.approx(CORNER_K1)
    typed = typed_corners(video.pixels)
    assert np.abs(typed - video.pixels).min() >= 1.0 and np.abs(typed - video.pixels).max() <= 1.5
    with VideoReader(video.path) as reader:
        first = reader.first_frame
    made = calibrate_on_frame(first, typed, frame_corners(robot), lens="auto", snap=True)
    lens = made.lens
    assert lens is not None and lens.k1 == pytest.approx(CORNER_K1, abs=0.005), made.lens_message
    tracked = track(video.path, made, video.marker_color)

    quality = np.array(tracked.quality)
    hidden = video.hidden > 0.5
    assert hidden.sum() == 4 and (quality[hidden] == "lost").all()  # every hidden frame lost
    pixel = video.calibration.pixel_size(*robot.desired_centre(0.9, 0.3))
    err = np.hypot(tracked.x - video.x, tracked.y - video.y)
    assert not ((quality == "ok") & (err > FALSE_OK_PX * pixel)).any()  # no false "ok"
    seen = video.visible & tracked.found
    assert seen.sum() == video.visible.sum() >= 20  # every visible frame found
    rms, worst = np.sqrt(np.mean(err[seen] ** 2)), err[seen].max()
    assert rms <= RMS_PX * pixel and worst <= WORST_PX * pixel, (rms / pixel, worst / pixel)
