"""The video explorer (chapter 4): the effector's path measured from your own video of the robot.

Upload an mp4 or avi video, type where the frame's four corners show in its
first frame (px: bottom-left, bottom-right, then the right and the left
pulley; drawn on that frame), give the frame's size and pick the marker's
colour; :func:`cdpr.video.track` measures the marker's path in the paper's
Fig. 1 coordinates and the explorer shows it, its deviation from the
straight line between its ends and a CSV to download. Until a video is
uploaded it shows a short synthetic video of the horizontal move (labelled
synthetic; rendered by :func:`cdpr.video.render_move` at 640 × 360 and
15 fps, without lens distortion). A file that cannot be read leaves the
last result as it was and says why.
"""

from __future__ import annotations

import base64
import html
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import cv2
import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

import cdpr
from cdpr.video import Camera, TrackedPath, VideoReader, calibrate, csv_text, render_move, track

from ._layout import Explorer, FigureView, css_class, error_box

__all__ = ["VideoApp", "VideoView", "video_app"]

_CORNERS = ("Bottom-left", "Bottom-right", "Right pulley", "Left pulley")
_SAMPLE_CAMERA = Camera(width=640, height=360, fps=15.0, exposure=1 / 120, k1=0.0)
_KEY = ("Top: the video's first frame with the four calibration points (numbered as typed) and the tracked "
        "path (red). Middle: the path in the frame (mm; axes not to scale), with the straight line between its "
        "ends (black dashes). Bottom: the distance from that line over time. Frames where the marker was lost "
        "are left out, never interpolated. Run it live with <code>make app</code> (Voilà) or "
        "<code>make lab</code>.")


@dataclass(frozen=True)
class VideoView:
    """What the video explorer shows.

    Attributes
    ----------
    name : str
        The video's name.
    tracked : cdpr.video.TrackedPath
        The measured path.
    first_frame : ndarray
        The video's first frame (RGB, uint8).
    points : ndarray, shape (4, 2)
        The calibration points typed (px).
    synthetic : bool
        Whether it is the explorer's own synthetic sample.
    """

    name: str
    tracked: TrackedPath
    first_frame: np.ndarray
    points: np.ndarray
    synthetic: bool


class VideoApp(Explorer):
    """The video explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    upload : ipywidgets.FileUpload
        The video (mp4 or avi).
    upload_message : ipywidgets.HTML
        What happened to the last upload (``cdpr-error`` when it was refused).
    points : list of (ipywidgets.FloatText, ipywidgets.FloatText)
        u, v (px) of the frame's bottom-left, bottom-right, right-pulley and left-pulley corners
        (CSS classes ``cdpr-point-<k>-u``, ``cdpr-point-<k>-v``).
    frame_width, frame_height : ipywidgets.FloatText
        The frame's W and H (m), the Table 1 robot's by default.
    colour : ipywidgets.ColorPicker
        The marker's colour.
    track_button : ipywidgets.Button
        Tracks again with the typed points, frame size and colour.
    numbers : dict
        ``frames``, ``lost``, ``fps`` (1/s), ``length`` (mm), ``max_deviation`` (mm), ``max_deviation_percent``
        (%).
    """

    what_fails = "Cannot measure this video"

    def __init__(self, dpi: int = 100):
        self._tmp = tempfile.TemporaryDirectory(prefix="cdpr-video-")
        robot = cdpr.table1_robot()
        move = cdpr.paper_moves(robot)["horizontal"]
        res = cdpr.simulate_move(robot, move.start, move.end)
        sample = render_move(Path(self._tmp.name) / "synthetic_horizontal.mp4", robot, res, _SAMPLE_CAMERA,
                             duration=3.0)
        self.video_path, self.video_name, self.synthetic = sample.path, "synthetic horizontal move", True
        self.upload = widgets.FileUpload(accept=".mp4,.avi", multiple=False, description="Upload video",
                                         layout={"width": "auto"})
        self.upload.add_class("cdpr-upload")
        self.upload_message = widgets.HTML("<span style='font-size:small'>An mp4 or avi video; until one is "
                                           "uploaded, a SYNTHETIC video of the horizontal move.</span>")
        self.upload_message.add_class("cdpr-upload-message")
        self.points = [tuple(self._box(f"{label} {axis}" if axis == "u" else axis, float(round(c, 1)),
                                       f"point_{k}_{axis}") for axis, c in zip("uv", sample.pixels[k], strict=True))
                       for k, label in enumerate(_CORNERS)]
        rows = [widgets.HBox(list(pair)) for pair in self.points]
        self.frame_width = self._box("Frame W (m)", robot.frame_width, "frame_width")
        self.frame_height = self._box("H (m)", robot.frame_height, "frame_height")
        self.colour = widgets.ColorPicker(value=sample.colour, description="Marker colour", concise=False,
                                          style={"description_width": "150px"}, layout={"width": "300px"})
        self.colour.add_class("cdpr-colour")
        self.track_button = widgets.Button(description="Track again", layout={"width": "auto"})
        self.track_button.add_class("cdpr-track")
        view = FigureView((6.0, 6.4), dpi)
        self._init_plot(view.fig)
        groups = [("Video", [self.upload, self.upload_message]),
                  ("Calibration: the frame's corners in the first frame (px)", rows),
                  ("Frame and marker", [widgets.HBox([self.frame_width, self.frame_height]), self.colour,
                                        self.track_button])]
        self._build("The effector's path from a video", groups, view, _KEY)
        self.upload.observe(self._on_upload, names="value")
        self.track_button.on_click(lambda _b: self.update())
        self.update()

    @staticmethod
    def _box(label: str, value: float, name: str) -> widgets.FloatText:
        box = widgets.FloatText(value=value, description=label, style={"description_width": "auto"},
                                layout={"width": "200px" if " " in label else "120px"})
        box.add_class(css_class(name))
        return box

    # ---------------------------------------------------------- the video
    def load_video(self, content: bytes, name: str) -> bool:
        """Take a video's bytes as the video and track it; a file that cannot be read leaves everything as it
        was and says why.

        Parameters
        ----------
        content : bytes
            The file's content.
        name : str
            Its name (its extension tells the container).

        Returns
        -------
        bool
            Whether the video was taken.
        """
        suffix = Path(name).suffix.lower() if Path(name).suffix.lower() in (".mp4", ".avi") else ".mp4"
        path = Path(self._tmp.name) / f"upload_{len(list(Path(self._tmp.name).iterdir()))}{suffix}"
        path.write_bytes(content)
        try:
            VideoReader(path).close()
        except ValueError as err:
            path.unlink(missing_ok=True)
            msg = str(err).replace(str(path), name)
            self.upload_message.value = error_box(f"{name} was not loaded", ValueError(msg))
            return False
        self.video_path, self.video_name, self.synthetic = path, name, False
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>"
                                     f"{html.escape(name)} taken.</span>")
        self.update()
        return True

    def _on_upload(self, change: dict[str, Any]) -> None:
        if change["new"]:
            item = change["new"][0]
            self.load_video(bytes(item["content"]), item["name"])

    # ----------------------------------------------------------- numbers
    def typed_points(self) -> np.ndarray:
        """The four calibration points as typed (px, shape (4, 2))."""
        return np.array([[u.value, v.value] for u, v in self.points], float)

    def compute(self) -> VideoView:
        """Track the current video with the typed calibration (raises ValueError)."""
        w, h = float(self.frame_width.value), float(self.frame_height.value)
        if not (w > 0 and h > 0):
            raise ValueError(f"the frame's W and H must be > 0 (m), got {w:g} and {h:g}")
        with VideoReader(self.video_path) as reader:
            first, size = cv2.cvtColor(reader.first_frame, cv2.COLOR_BGR2RGB), reader.size
        pts = self.typed_points()
        cal = calibrate(pts, [(0.0, 0.0), (w, 0.0), (w, h), (0.0, h)], size)
        tracked = track(self.video_path, cal, self.colour.value)
        return VideoView(self.video_name, tracked, first, pts, self.synthetic)

    def rows(self, result: VideoView) -> list[tuple[str, float, str, str]]:
        p = result.tracked
        return [("Frames", p.n_frames, "", "frames"),
                ("… lost (not interpolated)", p.n_lost, "", "lost"),
                ("Frame rate", p.fps, "1/s", "fps"),
                ("Distance between the ends", 1e3 * p.length, "mm", "length"),
                ("Largest deviation from that line", 1e3 * p.max_deviation, "mm", "max_deviation"),
                ("… in % of the distance", p.max_deviation_percent if p.length > 0 else 0.0, "%",
                 "max_deviation_percent")]

    def notes(self, result: VideoView) -> str:
        p = result.tracked
        label = ("<p class='cdpr-warning'>SYNTHETIC video (rendered by cdpr from a simulated move).</p>"
                 if result.synthetic else "")
        flagged = sum(q == "partial" for q in p.quality)
        payload = base64.b64encode(csv_text(p).encode("utf-8")).decode("ascii")
        stem = Path(result.name).stem.replace(" ", "_") or "video"
        return (f"{label}<p>{html.escape(result.name)}: {p.n_frames} frames, {flagged} partly hidden, "
                f"{p.n_lost} lost.</p><p><a download='{html.escape(stem)}_path.csv' class='cdpr-download' "
                f"href='data:text/csv;base64,{payload}'>Download the path (CSV)</a></p>")

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        self._ax_frame, self._ax_path, self._ax_dev = fig.subplots(3, 1, height_ratios=[1.2, 1.0, 0.8])
        self._ax_frame.set_axis_off()
        self._image = None
        (self._corners,) = self._ax_frame.plot([], [], "o", color="yellow", mec="black", ms=5)
        (self._pixels,) = self._ax_frame.plot([], [], color="tab:red", lw=1.0)
        self._labels = [self._ax_frame.text(0, 0, str(k + 1), color="yellow", fontsize=8) for k in range(4)]
        (self._line,) = self._ax_path.plot([], [], "k--", lw=1.0)
        (self._path,) = self._ax_path.plot([], [], color="tab:purple", lw=1.4)
        self._ax_path.set_xlabel("x (mm)")
        self._ax_path.set_ylabel("y (mm)")
        (self._dev,) = self._ax_dev.plot([], [], color="tab:purple", lw=1.2)
        self._ax_dev.set_xlabel("time (s)")
        self._ax_dev.set_ylabel("deviation (mm)")

    def redraw(self, result: VideoView) -> None:
        """Update the first frame, the path and the deviation for ``result`` (rendered by :meth:`update`).

        Parameters
        ----------
        result : VideoView
            What :meth:`compute` returned.
        """
        p, img = result.tracked, result.first_frame
        if self._image is None:
            self._image = self._ax_frame.imshow(img)
        else:
            self._image.set_data(img)
            self._image.set_extent((-0.5, img.shape[1] - 0.5, img.shape[0] - 0.5, -0.5))
        self._ax_frame.set_xlim(-0.5, img.shape[1] - 0.5)
        self._ax_frame.set_ylim(img.shape[0] - 0.5, -0.5)
        self._corners.set_data(*result.points.T)
        for k, (label, (u, v)) in enumerate(zip(self._labels, result.points, strict=True)):
            label.set_position((u + 0.01 * img.shape[1], v - 0.01 * img.shape[0]))
            label.set_text(str(k + 1))
        self._pixels.set_data(p.u, p.v)
        ok = p.found
        (x0, y0), (x1, y1) = p.ends
        self._line.set_data([1e3 * x0, 1e3 * x1], [1e3 * y0, 1e3 * y1])
        self._path.set_data(1e3 * p.x[ok], 1e3 * p.y[ok])
        self._dev.set_data(p.t[ok], 1e3 * p.deviation)
        for ax in (self._ax_path, self._ax_dev):
            ax.relim()
            ax.autoscale_view()


def video_app(**kwargs: Any) -> VideoApp:
    """The video explorer (see :class:`VideoApp`).

    Parameters
    ----------
    **kwargs
        Passed on to :class:`VideoApp` (``dpi``).
    """
    return VideoApp(**kwargs)
