"""The paper's second measurement (§4): the effector's path from a video of the robot (OpenCV).

Calibration (§4)
----------------
Lens                    A lens's radial distortion, OpenCV's model with one coefficient.
PlaneCalibration        A camera calibrated on the robot's plane: image pixels ↔ frame metres (Fig. 1 coordinates).
calibrate               Calibrate the camera on the robot's plane from ≥ 4 points seen in the image.
frame_corners           The frame's four corners (m), the natural calibration points.

Calibration marks
-----------------
SnappedPoint            A typed point and the mark it snapped to.
snap_points             Snap each of ``pixels`` to the mark under it, labelled "point 1", "point 2", ...

The lens
--------
FrameCalibration        The camera calibrated on a first frame from typed points: what calibrate_on_frame did.
lens_from_checkerboard  The lens measured on a clip of a checkerboard (``cv2.calibrateCamera``.
read_lens               A lens from a camera.json.
write_lens              Write ``lens`` as a camera.json (both read_lens forms: focal, centre, k1 and OpenCV's).
resolve_lens            The lens the command line's ``--lens`` names, and one line for the user.
calibrate_on_frame      Calibrate the camera on ``image`` from typed points.

Synthetic videos
----------------
Camera                  The synthetic camera: image, timing, pose, lens, lighting and noise.
Disturbances            What a real scene adds to the synthetic picture, each off by default (render_move).
SyntheticVideo          A rendered synthetic video and the truth it was rendered from.
render_move             Render ``move`` to an mp4 video as Camera films it, and return the truth (labelled…

Tracking (§4)
-------------
VideoReader             A video file read one frame at a time (a context manager and an iterable of BGR frames).
TrackedPath             The marker's path measured from a video.
Detection               The marker found in one frame on its own (no history): detect_marker.
track                   Track the marker of ``marker_color`` through the video at ``path`` (streamed.
detect_marker           The marker in one frame on its own (the whole image, no history).
marker_color_at         The marker's colour from a click on it.
csv_text                ``path`` as CSV text.
write_csv               Write ``path`` as CSV (one row a frame; lost frames with empty positions) atomically.

Tracker's files (§4, Tracker)
-----------------------------
read_tracker            The paths in a text file exported from Tracker's data table.

Seeing that it tracked
----------------------
write_first_frame       Write the video's first frame with a labelled pixel grid to a PNG file, atomically.
write_overlay           Write ``video`` again with the detected marker circled on every frame ("ok" magenta,…

Accuracy and the error budget (§4, ours)
----------------------------------------
VideoMeasurement        A synthetic video tracked and compared with its truth, over the frames where the marker…
ErrorStudy              The tracking error as one setting changes.
DeviationUncertainty    A tracked path's largest deviation and its uncertainty from the calibration points' pixel…
TypedPoints             Calibration points given as a person gives them, and the calibration made from them on the…
CalibrationStudy        What the calibration, the lens and the compression add to the error of one filmed move.
filmed_error            The deviation and end-point error of a filmed path (x, y) against ``move``'s desired path,…
measure_move            Render ``move`` to ``path``, calibrate, track it, and compare with its truth.
error_study             The tracking error of ``move``'s synthetic video as ``parameter`` takes each of ``values``.
deviation_uncertainty   The largest deviation of ``tracked`` and its standard deviation from a ±``pixel_error``…
calibration_study       What the calibration, the lens and the compression add to the error of ``measurement``'s…
"""

from .accuracy import (
    CalibrationStudy,
    DeviationUncertainty,
    ErrorStudy,
    TypedPoints,
    VideoMeasurement,
    calibration_study,
    deviation_uncertainty,
    error_study,
    filmed_error,
    measure_move,
)
from .calibration import Lens, PlaneCalibration, calibrate, frame_corners
from .lens import FrameCalibration, calibrate_on_frame, lens_from_checkerboard, read_lens, resolve_lens, write_lens
from .marks import SnappedPoint, snap_points
from .overlay import write_first_frame, write_overlay
from .rendering import Camera, Disturbances, SyntheticVideo, render_move
from .tracker_data import read_tracker
from .tracking import Detection, TrackedPath, VideoReader, csv_text, detect_marker, marker_color_at, track, write_csv

__all__ = [
    "Lens", "PlaneCalibration", "calibrate", "frame_corners", "SnappedPoint", "snap_points", "FrameCalibration",
    "lens_from_checkerboard", "read_lens", "write_lens", "resolve_lens", "calibrate_on_frame", "Camera",
    "Disturbances", "SyntheticVideo", "render_move", "VideoReader", "TrackedPath", "Detection", "track",
    "detect_marker", "marker_color_at", "csv_text", "write_csv", "read_tracker", "write_first_frame",
    "write_overlay", "VideoMeasurement", "ErrorStudy", "DeviationUncertainty", "TypedPoints", "CalibrationStudy",
    "filmed_error", "measure_move", "error_study", "deviation_uncertainty", "calibration_study",
]
