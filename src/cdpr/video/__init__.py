"""The paper's second measurement (§4): the effector's path from a video of the robot (OpenCV).

Calibration (§4)
----------------
Lens                    A lens's radial distortion, OpenCV's model with one coefficient (read, written, measured).
PlaneCalibration        A camera calibrated on the robot's plane: image pixels ↔ frame metres (Fig. 1 coordinates).
calibrate               Calibrate the camera on the robot's plane from ≥ 4 points seen in the image.
frame_corners           The frame's four corners (m), the natural calibration points.

Calibration on the first frame: marks and the lens
--------------------------------------------------
calibrate_on_frame      Calibrate the camera on ``image`` from typed points: snap them, resolve the lens, calibrate…

Synthetic videos
----------------
Camera                  The synthetic camera: image, timing, pose, lens, lighting, noise and the scene's additions.
SyntheticVideo          A rendered synthetic video, its truth and, once tracked, the measurement against it.
render_move             Render ``move`` to an mp4 video as Camera films it, and return the truth (labelled…

Tracking (§4)
-------------
VideoReader             A video file read one frame at a time (a context manager and an iterable of BGR frames).
TrackedPath             The marker's path measured from a video (its deviation's uncertainty; written as CSV).
track                   Track the marker of ``marker_color`` through the video at ``path`` (streamed.
detect_marker           The marker in one frame on its own (the whole image, no history).
marker_color_at         The marker's colour from a click on it.

Tracker's files (§4, Tracker)
-----------------------------
read_tracker            The paths in a text file exported from Tracker's data table.

Seeing that it tracked
----------------------
write_overlay           The tracked path drawn on every frame (an mp4), or the first frame with a pixel grid (a PNG).

Accuracy and the error budget (§4, ours)
----------------------------------------
VideoErrorStudy         The video measurement's error over a table of conditions (error_study, calibration_study).
measure_move            Render ``move`` to ``path``, calibrate, track it, and compare with its truth.
error_study             The tracking error of ``move``'s synthetic video as ``parameter`` takes each of ``values``.
calibration_study       What the calibration, the lens and the compression add to the error of ``measurement``'s…
"""

from .accuracy import (
    VideoErrorStudy,
    calibration_study,
    error_study,
    measure_move,
)
from .calibration import Lens, PlaneCalibration, calibrate, frame_corners
from .lens import calibrate_on_frame
from .overlay import write_overlay
from .rendering import Camera, SyntheticVideo, render_move
from .tracker_data import read_tracker
from .tracking import TrackedPath, VideoReader, detect_marker, marker_color_at, track

__all__ = [
    "Lens", "PlaneCalibration", "calibrate", "frame_corners", "calibrate_on_frame", "Camera",
    "SyntheticVideo", "render_move", "VideoReader", "TrackedPath", "track", "detect_marker", "marker_color_at",
    "read_tracker", "write_overlay", "VideoErrorStudy", "measure_move", "error_study",
    "calibration_study",
]
