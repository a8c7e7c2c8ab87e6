"""The video explorer (chapter 4): the effector's path measured from your own video of the robot.

Open a video (upload it, or — when the explorer runs on your own machine with ``make app`` — pick it on the
disk by path, with no transfer) and its first frame shows at once, with pixel axes. Click the frame's four
corners on it (bottom-left, bottom-right, then the right and the left pulley; "Next click sets" says which
point a click places and moves on to the next; drag a point to move it; the u, v boxes take typed values too),
add any other point whose frame coordinates you know, and click the marker with "Next click sets: marker
colour" to pick its colour. Each point snaps to the mark under it ("Snap to marks" turns it off) and the
lens's distortion is estimated from the first frame (a switch turns it off), both by
:func:`cdpr.video.calibrate_on_frame` as ``python -m cdpr track`` does; both positions of each point and the
calibration's residual per point (px and mm) are shown, with the lens's estimate. The frame slider scrubs
through the video with the marker drawn (detected in that frame, or the tracked centre once tracked). "Track"
measures the marker's path with :func:`cdpr.video.track` in the paper's Fig. 1 coordinates; the explorer shows
it, its largest deviation from the straight line between its ends with that number's uncertainty from a 1 px
error on each point (:meth:`cdpr.video.TrackedPath.with_uncertainty`), a CSV and, on request, the video with the
tracked marker drawn on every frame (:func:`cdpr.video.write_overlay`). "Tracker data" takes a path exported
from Tracker's data table instead (:func:`cdpr.video.read_tracker`; a "Track" list when the file holds several)
and shows it with the same deviation measure.

Until a video is opened it shows a short synthetic video of the horizontal move (labelled synthetic; rendered
by :func:`cdpr.video.render_move` at 640 × 360 and 15 fps, without lens distortion), tracked with its own
corners. A file that cannot be read leaves everything as it was and says why; an input that gives an error
clears the results, greys the figure and says "not updated" with the reason until it is fixed.

Clicks: ipyevents on an ``ipywidgets.Image`` of the frame. ipyevents reports a click on an Image in the
image's own pixels (``dataX``, ``dataY``: the event's position scaled by the image's natural over its shown
size, to the nearest pixel), so a click maps to a frame pixel however the page scales the picture (the frame
is shown at its own resolution beside its axes; snapping then refines it below a pixel), the frame is sent as
a plain JPEG (cheap to redraw while scrubbing), and its lab extension is a prebuilt one that Voilà loads like
ipywidgets' own. ipycanvas needs its canvas redrawn from Python through its own protocol and ipympl an
interactive figure whose every redraw is a round trip through matplotlib — both slower for a 1080p frame.
"""

from __future__ import annotations

import base64
import html
import json
import math
import tempfile
from pathlib import Path
from typing import Any

import cv2
import ipywidgets as widgets
import numpy as np
from ipyevents import Event
from ipyfilechooser import FileChooser
from jupyter_core.paths import jupyter_config_path
from matplotlib.figure import Figure

import cdpr
from cdpr.units import m_to_mm
from cdpr.video import (
    Camera,
    PlaneCalibration,
    TrackedPath,
    VideoReader,
    calibrate_on_frame,
    detect_marker,
    marker_color_at,
    read_tracker,
    render_move,
    track,
    write_overlay,
)

from ._layout import Explorer, FigureView, css_class, error_box, number_row
from .where import _where_line

__all__ = ["VideoApp"]

_CORNERS = ("Bottom-left", "Bottom-right", "Right pulley", "Left pulley")
_VIDEO_TYPES = (".mp4", ".avi", ".mov", ".m4v", ".mkv")
_SAMPLE_CAMERA = Camera(width=640, height=360, fps=15.0, exposure=1 / 120, k1=0.0)
_DEFAULT_LIMIT = 10 * 1024 ** 2  # B: tornado's websocket message limit when voila.json sets none
_DRAG_PX = 3.0  # px of the image: a press and release further apart than this is a drag
_GRAB_PX = 12.0  # px of the shown image: a press this close to a point grabs it
_KEY = ("Top: the frame shown (slider: any frame) with its pixel axes, the calibration points (circle: where "
        "you clicked or typed; cross: snapped to the mark; numbered), the marker (magenta) and, once tracked, "
        "the tracked path (red). Bottom: the path in the frame (mm; axes not to scale) with the straight line "
        "between its ends (black dashes), and the distance from that line over time. Lost frames are left "
        "out, never interpolated.")


def _upload_limit() -> int:
    """The largest upload the server takes (bytes): its websocket message limit.

    Voilà's ``Voila.tornado_settings.websocket_max_message_size`` from the first ``voila.json`` on the
    Jupyter config path (``make app`` points it at ``app/.jupyter``), else tornado's default of 10 MiB.
    """
    for folder in jupyter_config_path():
        conf = Path(folder) / "voila.json"
        if conf.is_file():
            settings = json.loads(conf.read_text()).get("Voila", {}).get("tornado_settings", {})
            if "websocket_max_message_size" in settings:
                return int(settings["websocket_max_message_size"])
    return _DEFAULT_LIMIT


def _size_text(n_bytes: float) -> str:
    return f"{n_bytes / 1024 ** 2:.0f} MB"


def _nice_step(span: float) -> int:
    """A round tick step (px) near ``span``: 1, 2 or 5 times a power of ten."""
    power = 10 ** math.floor(math.log10(max(span, 1.0)))
    return int(min((m * power for m in (1, 2, 5, 10)), key=lambda s: abs(s - span)))


def _with_pixel_axes(img: np.ndarray) -> tuple[np.ndarray, int]:
    """``img`` (BGR) with a pixel axis under it (u) and left of it (v); returns it and the left margin (px)."""
    h, w = img.shape[:2]
    s = max(w / 640, 0.5)
    left, bottom = int(round(34 * s)), int(round(16 * s))
    font, thick, tick = 0.38 * s, max(1, int(round(s))), int(round(4 * s))
    out = np.full((h + bottom, w + left, 3), 255, np.uint8)
    out[:h, left:] = img
    step = _nice_step(w / 7)
    for u in range(0, w, step):
        cv2.line(out, (left + u, h), (left + u, h + tick), (0, 0, 0), thick)
        (tw, th), _ = cv2.getTextSize(str(u), cv2.FONT_HERSHEY_SIMPLEX, font, thick)
        cv2.putText(out, str(u), (left + u - tw // 2, h + bottom - 2), cv2.FONT_HERSHEY_SIMPLEX, font, (0, 0, 0),
                    thick, cv2.LINE_AA)
    for v in range(0, h, step):
        cv2.line(out, (left - tick, v), (left, v), (0, 0, 0), thick)
        (tw, th), _ = cv2.getTextSize(str(v), cv2.FONT_HERSHEY_SIMPLEX, font, thick)
        cv2.putText(out, str(v), (left - tick - tw - 1, max(v + th // 2, th + 1)), cv2.FONT_HERSHEY_SIMPLEX, font,
                    (0, 0, 0), thick, cv2.LINE_AA)
    return out, left


def _fixed(u: float, v: float) -> tuple[int, int]:
    """A point in cv2's fixed-point form (4 fractional bits, ``shift=4``)."""
    return int(round(16 * u)), int(round(16 * v))


class VideoApp(Explorer):
    """The video explorer.

    Parameters
    ----------
    dpi : int
        Resolution of the figure (dots per inch).

    Attributes
    ----------
    upload : ipywidgets.FileUpload
        A video to send to the server (up to :attr:`upload_limit` bytes).
    chooser : ipyfilechooser.FileChooser
        A video on the server's disk, opened by path (no transfer; ``make app`` runs on your machine).
    tracker_upload : ipywidgets.FileUpload
        A path exported from Tracker's data table (text: a line naming the track, a ``t x y`` header; tab-,
        comma- or space-separated; ``#multi:`` with several tracks), read by :func:`cdpr.video.read_tracker` and
        shown with the same deviation measure.
    tracker_track : ipywidgets.Dropdown
        Which track of a Tracker file is shown (visible when the file has more than one).
    upload_message : ipywidgets.HTML
        What happened to the last video or Tracker file opened (``cdpr-error`` when it was refused).
    upload_limit : int
        The server's websocket message limit (bytes): ``Voila.tornado_settings.websocket_max_message_size`` from
        the ``voila.json`` on the Jupyter config path (``make app``: app/.jupyter), else tornado's 10 MiB.
    click_mode : ipywidgets.ToggleButtons
        What the next click on the frame sets: a point's index (0 = point 1) or ``"colour"`` (the marker's).
    points : list of (ipywidgets.FloatText, ipywidgets.FloatText)
        u, v (px) of each calibration point as clicked or typed: the frame's bottom-left, bottom-right,
        right-pulley and left-pulley corners, then the extra points (CSS classes ``cdpr-point-<k>-u``,
        ``cdpr-point-<k>-v``).
    extra_points : list of (ipywidgets.FloatText, ipywidgets.FloatText)
        x, y (m) of the points after the fourth, in the paper's Fig. 1 frame (``cdpr-point-<k>-x``, ``-y``).
    snap : ipywidgets.Checkbox
        Whether the points snap to the mark under them.
    lens_switch : ipywidgets.Checkbox
        Whether the lens's distortion estimated from the first frame is corrected.
    calibration_view : ipywidgets.HTML
        Each point as clicked and snapped (``cdpr-snapped-<k>`` with ``data-u``, ``data-v``) with its
        residual (``cdpr-residual-px-<k>``, ``cdpr-residual-mm-<k>``), the lens line, or what is missing.
    frame_width, frame_height : ipywidgets.FloatText
        The frame's W and H (m), the Table 1 robot's by default.
    colour : ipywidgets.ColorPicker
        The marker's colour.
    frame_slider : ipywidgets.IntSlider
        The frame shown (0 = the first).
    frame_image : ipywidgets.Image
        The frame shown, with its pixel axes: ``frame_margin`` px of axis left of the frame's pixel 0.
    frame_events : ipyevents.Event
        The mouse presses and releases on :attr:`frame_image` (handled by :meth:`on_frame_event`).
    track_button, overlay_button : ipywidgets.Button
        Track the video with the calibration; write the overlay video (once tracked).
    overlay_link : ipywidgets.HTML
        The overlay video's download link.
    numbers : dict
        ``frames``, ``fps`` (1/s), and once tracked ``lost``, ``length`` (mm), ``max_deviation`` (mm),
        ``deviation_sigma`` (mm), ``max_deviation_percent`` (%).
    """

    title = "The effector's path from a video"
    notebook = "video.ipynb"
    purpose = "Your own video of the robot: calibrate four corners, track the marker, compare with the desired path."
    chapter = "4 Results"
    page = "notebooks/08_results.html"

    what_fails = "Cannot measure this video"

    def __init__(self, dpi: int = 100):
        self._tmp = tempfile.TemporaryDirectory(prefix="cdpr-video-")
        robot = cdpr.table1_robot()
        move = cdpr.paper_moves(robot)["horizontal"]
        res = cdpr.simulate_move(robot, move.start, move.end)
        sample = render_move(Path(self._tmp.name) / "synthetic_horizontal.mp4", robot, res, _SAMPLE_CAMERA,
                             duration=3.0)
        self._down: tuple[int | None, float, float] | None = None
        self._calibration: PlaneCalibration | None = None
        self._snapped: PlaneCalibration | None = None  # the last calibration made, with its snapped points
        self._lens_line = ""
        self._build_video_inputs()
        self._build_point_inputs(sample.pixels)
        self.frame_width = self._box("Frame W (m)", robot.frame_width, "frame_width")
        self.frame_height = self._box("H (m)", robot.frame_height, "frame_height")
        self.marker_color = widgets.ColorPicker(value=sample.marker_color, description="Marker colour", concise=False,
                                          style={"description_width": "auto"}, layout={"width": "250px"})
        self.marker_color.add_class("cdpr-colour")
        self.frame_slider = widgets.IntSlider(0, 0, 1, description="Frame", continuous_update=False,
                                              style={"description_width": "auto"}, layout={"width": "400px"})
        self.frame_slider.add_class("cdpr-frame-slider")
        self.track_button = self._button("Track", "cdpr-track")
        self.overlay_button = self._button("Overlay video", "cdpr-overlay", disabled=True)
        self.overlay_link = widgets.HTML()
        self.overlay_link.add_class("cdpr-overlay-link")
        self.progress = widgets.HTML()
        self.progress.add_class("cdpr-progress")
        self.frame_info = widgets.HTML()
        self.frame_info.add_class("cdpr-frame-info")
        self.frame_image = widgets.Image(format="jpeg", layout={"width": "100%", "height": "auto"})
        self.frame_image.add_class("cdpr-frame")
        self.frame_events = Event(source=self.frame_image, watched_events=["mousedown", "mouseup"],
                                  prevent_default_action=True)
        self.frame_events.on_dom_event(self.on_frame_event)
        self.frame_margin = 0
        self._shown_size = (1, 1)
        view = FigureView((6.0, 2.3), dpi)
        self._init_plot(view.fig)
        groups = [("Video", [widgets.HBox([self.upload, self.upload_note]), self.chooser,
                             widgets.HBox([self.tracker_upload, self.tracker_track]), self.upload_message]),
                  ("Calibration: click the points on the frame (px)",
                   [self.click_mode, self.point_rows, widgets.HBox([self.add_button, self.remove_button]),
                    widgets.HBox([self.snap, self.lens_switch])]),
                  ("Frame and marker", [widgets.HBox([self.frame_width, self.frame_height]), self.marker_color,
                                        self.frame_slider, self.frame_info,
                                        widgets.HBox([self.track_button, self.overlay_button]),
                                        self.progress, self.overlay_link])]
        self._build(groups, view, _KEY + _where_line(self.notebook),
                    above_output=[self.calibration_view],
                    above_figure=[self.frame_image])
        self._open(sample.path, "synthetic horizontal move", synthetic=True)
        self._placed = [True] * len(self.points)
        self.upload.observe(self._on_upload, names="value")
        self.tracker_upload.observe(self._on_tracker_upload, names="value")
        self.tracker_track.observe(lambda _c: None if self._holding else self._show_tracker_path(), names="value")
        self.chooser.register_callback(self._on_choose)
        self.track_button.on_click(lambda _b: self.track())
        self.overlay_button.on_click(lambda _b: self.make_overlay())
        self.frame_slider.observe(lambda _c: self._show_frame(), names="value")
        for w in (self.snap, self.lens_switch, self.frame_width, self.frame_height):
            w.observe(lambda _c: self._calibration_changed(), names="value")
        self.marker_color.observe(lambda _c: self._inputs_changed(""), names="value")
        self._calibration_changed()
        self.track()

    # ------------------------------------------------------------ controls
    def _build_video_inputs(self) -> None:
        self.upload_limit = _upload_limit()
        self.upload = widgets.FileUpload(accept=",".join(_VIDEO_TYPES), multiple=False, description="Upload video",
                                         layout={"width": "auto"})
        self.upload.add_class("cdpr-upload")
        self.upload_note = widgets.HTML(
            f"<span class='cdpr-upload-limit' data-bytes='{self.upload_limit}' style='font-size:small'>up to "
            f"{_size_text(self.upload_limit)}; a larger one: open it by path below</span>")
        self.chooser = FileChooser(str(Path.home()), title="<small>Or open a video on this computer by path "
                                   "(no transfer):</small>", select_desc="Open…", change_desc="Open another…",
                                   filter_pattern=[f"*{s}" for s in _VIDEO_TYPES + tuple(t.upper() for t in
                                                                                         _VIDEO_TYPES)],
                                   layout=widgets.Layout(width="400px"))
        self.chooser.add_class("cdpr-chooser")
        self.upload_message = widgets.HTML()
        self.upload_message.add_class("cdpr-upload-message")
        self.tracker_upload = widgets.FileUpload(accept=".txt,.csv,.tsv,.dat", multiple=False,
                                                 description="Tracker data", layout={"width": "auto"},
                                                 tooltip="a path exported from Tracker's data table (t x y)")
        self.tracker_upload.add_class("cdpr-tracker-upload")
        self.tracker_track = widgets.Dropdown(description="Track", layout={"width": "250px", "display": "none"},
                                              style={"description_width": "auto"})
        self.tracker_track.add_class("cdpr-tracker-track")
        self._tracker_paths: dict[str, TrackedPath] = {}
        self._tracker_name = ""

    def _build_point_inputs(self, pixels: np.ndarray) -> None:
        self.points: list[tuple[widgets.FloatText, widgets.FloatText]] = []
        self.extra_points: list[tuple[widgets.FloatText, widgets.FloatText]] = []
        self.point_rows = widgets.VBox()
        self.click_mode = widgets.ToggleButtons(description="Next click sets", style={"description_width": "auto",
                                                                                      "button_width": "auto"})
        self.click_mode.add_class("cdpr-click-mode")
        for u, v in pixels:
            self._new_point(float(round(u, 1)), float(round(v, 1)))
        self.add_button = self._button("Add a point", "cdpr-add-point")
        self.remove_button = self._button("Remove the last", "cdpr-remove-point", disabled=True)
        self.add_button.on_click(lambda _b: self.add_point())
        self.remove_button.on_click(lambda _b: self.remove_point())
        self.snap = widgets.Checkbox(True, description="Snap to marks", indent=False, layout={"width": "130px"})
        self.snap.add_class("cdpr-snap")
        self.lens_switch = widgets.Checkbox(True, description="Correct the lens (estimated)", indent=False,
                                            layout={"width": "230px"})
        self.lens_switch.add_class("cdpr-lens")
        self.calibration_view = widgets.HTML()
        self.calibration_view.add_class("cdpr-calibration")

    @staticmethod
    def _box(label: str, value: float, name: str, width: str = "") -> widgets.FloatText:
        box = widgets.FloatText(value=value, description=label, style={"description_width": "auto"},
                                layout={"width": width or ("200px" if " " in label else "120px")})
        box.add_class(css_class(name))
        return box

    @staticmethod
    def _button(label: str, cls: str, disabled: bool = False) -> widgets.Button:
        b = widgets.Button(description=label, disabled=disabled, layout={"width": "auto"})
        b.add_class(cls)
        return b

    def _point_label(self, k: int) -> str:
        return f"point {k + 1} ({_CORNERS[k]})" if k < 4 else f"point {k + 1}"

    def _new_point(self, u: float, v: float, x: float = 0.0, y: float = 0.0) -> None:
        k = len(self.points)
        name = _CORNERS[k] if k < 4 else f"Point {k + 1}"
        pair = (self._box(f"{k + 1} {name} u", u, f"point_{k}_u", "175px"), self._box("v", v, f"point_{k}_v", "95px"))
        self.points.append(pair)
        row: list[widgets.Widget] = list(pair)
        if k >= 4:
            xy = (self._box("x (m)", x, f"point_{k}_x", "95px"), self._box("y", y, f"point_{k}_y", "80px"))
            self.extra_points.append(xy)
            row += list(xy)
            for w in xy:
                w.observe(lambda _c: self._calibration_changed(), names="value")
        for w in pair:
            w.observe(lambda _c, k=k: self._typed(k), names="value")
        self.point_rows.children = (*self.point_rows.children, widgets.HBox(row))
        self._mode_options()

    def _mode_options(self) -> None:
        keep = self.click_mode.value
        self.click_mode.options = [(str(k + 1), k) for k in range(len(self.points))] + [("marker colour",
                                                                                          "colour")]
        self.click_mode.value = keep if keep in [o[1] for o in self.click_mode.options] else 0

    def add_point(self) -> None:
        """Add a calibration point after the corners (its u, v from a click or typed, its x, y typed in m)."""
        k = len(self.points)
        self._new_point(0.0, 0.0)
        self._placed.append(False)
        self.click_mode.value = k
        self.remove_button.disabled = False
        self._calibration_changed()

    def remove_point(self) -> None:
        """Remove the last extra point (the four corners stay)."""
        if len(self.points) <= 4:
            return
        self.points.pop()
        self.extra_points.pop()
        self._placed.pop()
        self.point_rows.children = self.point_rows.children[:-1]
        self._mode_options()
        self.remove_button.disabled = len(self.points) <= 4
        self._calibration_changed()

    # ---------------------------------------------------------- the video
    def _open(self, path: Path, name: str, synthetic: bool = False) -> None:
        """Make ``path`` the video (already read once by :class:`VideoReader`) and show its first frame."""
        with VideoReader(path) as reader:
            self._first, self._size, self._n_frames = reader.first_frame, reader.size, reader.frame_count
            self._fps = reader.fps
        self.video_path, self.video_name, self.synthetic = path, name, synthetic
        self._frame_cache: dict[int, np.ndarray] = {0: self._first}
        self.result, self.error = None, ""
        self.overlay_link.value = ""
        self.overlay_button.disabled = True
        with self.hold_updates():
            self.frame_slider.value = 0
            self.frame_slider.max = max(self._n_frames - 1, 0)

    def _take(self, path: Path, name: str) -> None:
        self._open(path, name)
        self._placed = [False] * len(self.points)
        with self.hold_updates():  # the last video's points mean nothing here: unplaced, shown as 0
            for u, v in self.points:
                u.value, v.value = 0.0, 0.0
        self.click_mode.value = 0
        self._clear_plot()
        self.numbers = {"frames": float(self._n_frames)}
        self._show_message(f"<p>{html.escape(name)}: {self._size[0]} × {self._size[1]} px, {self._n_frames} "
                             "frames. Click the four corners on its first frame (the next click sets the point "
                             "shown in \"Next click sets\"), pick the marker's colour, then press Track.</p>")
        self._calibration_changed()

    def _refused(self, name: str, err: ValueError, path: Path) -> bool:
        msg = str(err).replace(str(path), name)
        self.upload_message.value = error_box(f"{name} was not loaded", ValueError(msg))
        return False

    def load_video(self, content: bytes, name: str) -> bool:
        """Take a video's bytes as the video and show its first frame; a file that cannot be read leaves
        everything as it was and says why.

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
        name = Path(name).name or "video.mp4"
        folder = Path(tempfile.mkdtemp(dir=self._tmp.name))
        path = folder / (name if Path(name).suffix.lower() in _VIDEO_TYPES else f"{name}.mp4")
        path.write_bytes(content)
        try:
            VideoReader(path).close()
        except ValueError as err:
            path.unlink(missing_ok=True)
            return self._refused(name, err, path)
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>{html.escape(name)} "
                                     f"taken ({len(content) / 1024 ** 2:.1f} MB).</span>")
        self._take(path, name)
        return True

    def load_path(self, path: str | Path) -> bool:
        """Open the video at ``path`` on this computer (read in place, never copied); a file that cannot be
        read leaves everything as it was and says why.

        Parameters
        ----------
        path : str or pathlib.Path
            The video file.

        Returns
        -------
        bool
            Whether the video was taken.
        """
        path = Path(path)
        try:
            VideoReader(path).close()
        except ValueError as err:
            return self._refused(path.name, err, path)
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>"
                                     f"{html.escape(path.name)} opened from {html.escape(str(path.parent))}."
                                     "</span>")
        self._take(path, path.name)
        return True

    def _on_upload(self, change: dict[str, Any]) -> None:
        if change["new"]:
            item = change["new"][0]
            self.load_video(bytes(item["content"]), item["name"])

    def _on_choose(self, chooser: FileChooser) -> None:
        if chooser.selected:
            self.load_path(chooser.selected)

    def load_tracker(self, content: bytes, name: str) -> bool:
        """Show a path exported from Tracker's data table beside the video's, with the same deviation measure;
        a file that cannot be read leaves everything as it was and says which line and why.

        Parameters
        ----------
        content : bytes
            The file's content (UTF-8 text).
        name : str
            Its name.

        Returns
        -------
        bool
            Whether the file was taken.
        """
        name = Path(name).name or "tracker.txt"
        try:
            paths = read_tracker(content.decode("utf-8-sig"))
        except UnicodeDecodeError:
            return self._refused(name, ValueError(f"{name} is not a text file; export Tracker's data table as "
                                                  "text (File > Export > Data)"), Path(name))
        except ValueError as err:
            return self._refused(name, err, Path(name))
        self._tracker_name = name
        self._tracker_paths = {p.source.split(": ", 1)[-1] or f"track {k + 1}": p for k, p in enumerate(paths)}
        names = list(self._tracker_paths)
        with self.hold_updates():
            self.tracker_track.options = names
            self.tracker_track.value = names[0]
        self.tracker_track.layout.display = "flex" if len(paths) > 1 else "none"
        self.upload_message.value = (f"<span class='cdpr-upload-ok' style='font-size:small'>{html.escape(name)} "
                                     f"taken: {len(paths)} track{'s' if len(paths) > 1 else ''} measured with "
                                     "Tracker; press Track to measure the video instead.</span>")
        self._show_tracker_path()
        return True

    def _show_tracker_path(self) -> None:
        """The Tracker track chosen, shown as the result (numbers and figure)."""
        path = self._tracker_paths.get(self.tracker_track.value or "")
        if path is None:
            return
        view: Any = path
        self.result, self.error = view, ""
        self.overlay_button.disabled, self.overlay_link.value = True, ""  # no video frames to draw it on
        rows = self.rows(view)
        self.numbers = {key: float(value) for _, value, _, key in rows}
        self._show_message("<table class='cdpr-results'>" + "".join(number_row(*r) for r in rows) + "</table>"
                           + self.notes(view))
        self.redraw(view)
        self.figure.render()
        self._show_frame()

    def _on_tracker_upload(self, change: dict[str, Any]) -> None:
        if change["new"]:
            item = change["new"][0]
            self.load_tracker(bytes(item["content"]), item["name"])

    # ------------------------------------------------------------ clicks
    def on_frame_event(self, event: dict[str, Any]) -> None:
        """Handle a mouse press or release on the frame (an ipyevents event: ``type``, and ``relativeX``,
        ``relativeY`` with ``boundingRectWidth``, ``boundingRectHeight`` in screen px, or ``dataX``, ``dataY`` in
        the shown image's pixels).

        The screen position is scaled to the image sent (whose size the explorer knows) rather than taken from
        ``dataX``: ipyevents scales by the image element's natural size, which the browser reports as 0 while
        a redrawn frame loads, so a click at that moment would be lost.

        A press and release at one place sets what "Next click sets" says (a point, then the next point is
        selected; or the marker's colour); a press on a point dragged elsewhere moves that point.

        Parameters
        ----------
        event : dict
            The ipyevents event.
        """
        u, v = self._event_pixel(event)
        if event["type"] == "mousedown":
            self._down = (self._grabbed(u, v, event), u, v)
            return
        if event["type"] != "mouseup":
            return
        grabbed, u0, v0 = self._down if self._down is not None else (None, u, v)  # a press lost: a click
        self._down = None
        w, h = self._size
        if not (0 <= u <= w - 1 and 0 <= v <= h - 1):
            return
        if grabbed is not None and math.hypot(u - u0, v - v0) > _DRAG_PX:
            self._set_point(grabbed, u, v)
        elif self.click_mode.value == "colour":
            self.marker_color.value = marker_color_at(self._frame(self.frame_slider.value), u, v)
        else:
            k = int(self.click_mode.value)
            self._set_point(k, u, v)
            self.click_mode.value = (k + 1) % len(self.points)

    def _event_pixel(self, event: dict[str, Any]) -> tuple[float, float]:
        """The frame pixel (u, v) of a mouse event (pixel centres at whole numbers, as OpenCV's)."""
        width, height = float(event.get("boundingRectWidth") or 0), float(event.get("boundingRectHeight") or 0)
        if width > 0 and height > 0 and "relativeX" in event:
            shown_w, shown_h = self._shown_size
            x = float(event["relativeX"]) / width * shown_w - 0.5
            y = float(event["relativeY"]) / height * shown_h - 0.5
            return round(x - self.frame_margin, 1), round(y, 1)
        return float(event["dataX"]) - self.frame_margin, float(event["dataY"])

    def _grabbed(self, u: float, v: float, event: dict[str, Any]) -> int | None:
        """The placed point nearest (u, v) within _GRAB_PX of the shown image, if any."""
        shown = float(event.get("boundingRectWidth") or 0.0)
        scale = (self._size[0] + self.frame_margin) / shown if shown > 0 else 1.0
        best, best_d = None, _GRAB_PX * scale
        for k, (bu, bv) in enumerate(self.points):
            d = math.hypot(bu.value - u, bv.value - v)
            if self._placed[k] and d <= best_d:
                best, best_d = k, d
        return best

    def _set_point(self, k: int, u: float, v: float) -> None:
        bu, bv = self.points[k]
        self._placed[k] = True
        with self.hold_updates():
            bu.value, bv.value = u, v
        self._calibration_changed()

    def _typed(self, k: int) -> None:
        if not self._holding:
            self._placed[k] = True
            self._calibration_changed()

    # ------------------------------------------------------- calibration
    def typed_points(self) -> np.ndarray:
        """The calibration points as clicked or typed (px, shape (n, 2))."""
        return np.array([[u.value, v.value] for u, v in self.points], float)

    def frame_points(self) -> np.ndarray:
        """The calibration points' frame coordinates (m, shape (n, 2)): the four corners, then the extras.

        Raises
        ------
        ValueError
            If the frame's W or H is not > 0 or an extra point's x, y is not a number.
        """
        w, h = float(self.frame_width.value), float(self.frame_height.value)
        if not (math.isfinite(w) and w > 0):
            raise ValueError(f"Frame W must be > 0 m, got {w:g}: type the frame's inner width in m")
        if not (math.isfinite(h) and h > 0):
            raise ValueError(f"H must be > 0 m, got {h:g}: type the frame's inner height in m")
        extra = [(float(x.value), float(y.value)) for x, y in self.extra_points]
        return np.array([(0.0, 0.0), (w, 0.0), (w, h), (0.0, h), *extra], float)

    def _check_pixels(self, pixels: np.ndarray) -> None:
        w, h = self._size
        for k, (u, v) in enumerate(pixels):
            if not self._placed[k]:
                raise ValueError(f"{self._point_label(k)} is not placed yet: click on it in the frame (with "
                                 f"\"Next click sets\" on {k + 1}) or type its u, v")
            for axis, c, hi in (("u", u, w - 1), ("v", v, h - 1)):
                if not (math.isfinite(c) and 0 <= c <= hi):
                    raise ValueError(f"{self._point_label(k)} {axis} = {c:g} px is outside the {w} × {h} px "
                                     f"frame ({axis} from 0 to {hi}): click on the mark in the frame or type "
                                     f"a {axis} in that range")

    def calibration(self) -> PlaneCalibration:
        """The calibration from the points (snapped when :attr:`snap` is on) and the lens (estimated when
        :attr:`lens_switch` is on) by :func:`cdpr.video.calibrate_on_frame`, as ``python -m cdpr track`` does
        (raises ValueError naming the field as labelled, its value and what to do)."""
        self._snapped = None
        pixels = self.typed_points()
        self._check_pixels(pixels)
        points = self.frame_points()
        lens = "auto" if self.lens_switch.value else "none"
        try:
            done = calibrate_on_frame(self._first, pixels, points, lens, snap=self.snap.value)
        except ValueError as err:
            raise ValueError(f"the calibration points do not give a calibration: {err}") from None
        self._snapped = done
        self._lens_line = done.lens_message if self.lens_switch.value else "lens: not corrected (switched off)"
        return done

    def _calibration_changed(self) -> None:
        try:
            self._calibration = self.calibration()
            self.calibration_view.value = self._calibration_table(self._calibration)
            reason = "the calibration changed since the last Track; press Track"
        except ValueError as err:
            self._calibration = None
            self.calibration_view.value = error_box("Calibration", err)
            reason = str(err)
        self._inputs_changed(reason)
        self._show_frame()

    def _calibration_table(self, cal: PlaneCalibration) -> str:
        rows = []
        assert cal.pixels is not None  # calibrate_on_frame keeps its points
        kinds = cal.snap_kinds if self.snap.value else ("not snapped",) * len(cal.typed)
        for k, ((u, v), (su, sv), kind, rp, rm) in enumerate(zip(cal.typed, cal.pixels, kinds, cal.residuals_px,
                                                                 cal.residuals_m, strict=True)):
            rows.append(f"<tr><td>{k + 1}</td><td>{u:.1f}, {v:.1f}</td><td><span class='cdpr-snapped-{k + 1}' "
                        f"data-u='{float(su)!r}' data-v='{float(sv)!r}' title='{kind}'>{su:.2f}, {sv:.2f}</span></td>"
                        f"<td><span class='cdpr-residual-px-{k + 1}' data-value='{float(rp)!r}'>{rp:.2f}</span>"
                        f"</td><td><span class='cdpr-residual-mm-{k + 1}' data-value='{m_to_mm(float(rm))!r}'>"
                        f"{m_to_mm(rm):.2f}</span></td></tr>")
        notes = [m for m in cal.snap_messages if m]
        return ("<table class='cdpr-results' style='font-size:11px; white-space:nowrap'><tr><td>#</td>"
                "<td>clicked (px)</td><td>snapped (px)</td><td colspan='2'>residual px, mm</td></tr>"
                + "".join(rows) + "</table>"
                + "".join(f"<p class='cdpr-warning'>{html.escape(m)}</p>" for m in notes)
                + f"<p class='cdpr-lens-line'>{html.escape(self._lens_line)}</p>")

    # ------------------------------------------------------- staleness
    def _inputs_changed(self, reason: str) -> None:
        """After an input change: a shown result no longer matches the inputs (greyed under "Not updated:
        ``reason``", the explorers' one pattern, until the next Track)."""
        if self.result is not None and reason:
            self.mark_stale(reason, "inputs")

    def _show_message(self, text: str) -> None:
        """Show ``text`` (HTML) in place of the results, with no stale mark (a new video, a Tracker file)."""
        self._table = text
        self.stale.clear()
        self._show_state()

    def update(self, draw: bool = True) -> None:
        """Track (see :meth:`compute`) and show the numbers; an error greys the last result under "Not updated"
        with the reason, as in every explorer.

        Parameters
        ----------
        draw : bool
            Whether to redraw the figure too.
        """
        super().update(draw)
        if self.result is not None:  # tracked with what the inputs now say: no older mark holds
            self.stale.clear()
            self._show_state()
        self.overlay_button.disabled = self.result is None
        self.overlay_link.value = ""
        self._show_frame()

    def track(self) -> None:
        """Track the video with the calibration, the frame's size and the marker's colour (the Track button)."""
        self.track_button.disabled = True
        try:
            self.update()
        finally:
            self.track_button.disabled = False
            self.progress.value = ""

    def _progress(self, done: int, total: int) -> None:
        self.progress.value = f"<small>tracking: frame {done} of {total or '?'}</small>"

    # ----------------------------------------------------------- numbers
    def compute(self) -> TrackedPath:
        """Track the current video with the calibration (raises ValueError naming the field to fix): the path, with
        its largest deviation's standard deviation from a 1 px error on each calibration point
        (:meth:`cdpr.video.TrackedPath.with_uncertainty`)."""
        cal = self.calibration()
        try:
            tracked = track(self.video_path, cal, self.marker_color.value, progress=self._progress)
        except ValueError as err:
            raise ValueError(str(err).replace(str(self.video_path), self.video_name)) from None
        return tracked.with_uncertainty()

    def _about(self, result: TrackedPath) -> tuple[str, str, bool]:
        """The name, the lens line and whether it is the synthetic sample, of the path shown: one tracked here (it
        has a calibration) or one read from a Tracker file (none)."""
        if result.calibration is None:
            return self._tracker_name, "measured with Tracker, in its own calibration", False
        return self.video_name, self._lens_line, self.synthetic

    def rows(self, result: TrackedPath) -> list[tuple[str, float, str, str]]:
        p = result
        return [("Frames", p.n_frames, "", "frames"),
                ("… lost (not interpolated)", p.n_lost, "", "lost"),
                ("Frame rate", p.fps, "1/s", "fps"),
                ("Distance between the ends", m_to_mm(p.length), "mm", "length"),
                ("Largest deviation from that line", m_to_mm(p.max_deviation), "mm", "max_deviation"),
                *([("… its uncertainty (1 px a point)", m_to_mm(p.deviation_sd), "mm", "deviation_sigma")]
                  if p.deviation_sd is not None else []),
                ("… in % of the distance", p.max_deviation_percent if p.length > 0 else 0.0, "%",
                 "max_deviation_percent")]

    def notes(self, result: TrackedPath) -> str:
        p, (name, lens, synthetic) = result, self._about(result)
        label = ("<p class='cdpr-warning'>SYNTHETIC video (rendered by cdpr from a simulated move).</p>"
                 if synthetic else "")
        flagged = sum(q == "partial" for q in p.quality)
        payload = base64.b64encode(p.csv().encode("utf-8")).decode("ascii")
        stem = Path(name).stem.replace(" ", "_") or "video"
        spread = ("" if p.deviation_sd is None else
                  f"<p class='cdpr-uncertainty'>{html.escape(p.deviation_line)} (± one standard deviation "
                  f"from a {p.pixel_error:g} px error on each point)</p>")
        return (f"{label}{spread}"
                f"<p>{html.escape(name)}: {p.n_frames} frames, {flagged} partly hidden, {p.n_lost} lost; "
                f"{html.escape(lens)}.</p><p><a download='{html.escape(stem)}_path.csv' "
                f"class='cdpr-download' href='data:text/csv;base64,{payload}'>Download the path (CSV)</a></p>")

    def make_overlay(self) -> None:
        """Write the video with the tracked marker drawn on every frame and offer it for download."""
        if self.result is None:
            return
        stem = Path(self.video_name).stem.replace(" ", "_") or "video"
        out = Path(tempfile.mkdtemp(dir=self._tmp.name)) / f"{stem}_overlay.mp4"
        self.overlay_button.disabled = True
        try:
            write_overlay(self.video_path, self.result, out, progress=self._progress)
        except ValueError as err:
            self.overlay_link.value = error_box("Cannot write the overlay video", err)
            return
        finally:
            self.overlay_button.disabled = False
            self.progress.value = ""
        payload = base64.b64encode(out.read_bytes()).decode("ascii")
        self.overlay_link.value = (f"<a download='{html.escape(out.name)}' class='cdpr-overlay-download' "
                                   f"href='data:video/mp4;base64,{payload}'>Download the overlay video "
                                   f"({out.stat().st_size / 1024 ** 2:.1f} MB)</a>")

    # ------------------------------------------------------------ frame
    def _frame(self, index: int) -> np.ndarray:
        if index not in self._frame_cache:
            if len(self._frame_cache) > 8:
                self._frame_cache = {0: self._first}
            with VideoReader(self.video_path) as reader:
                self._frame_cache[index] = reader.frame(index)
        return self._frame_cache[index]

    def _marker(self, index: int, img: np.ndarray) -> tuple[tuple[float, float, float] | None, str]:
        """(u, v, radius) px of the marker in frame ``index`` (tracked once tracked, else detected; None when
        there is none) and a line on it."""
        if self._tracked_here() and self.result is not None and index < self.result.n_frames:
            p = self.result
            if not np.isfinite(p.u[index]):
                return None, f"{p.quality[index]}: {p.reasons[index]}"
            where = f"tracked at ({p.u[index]:.1f}, {p.v[index]:.1f}) px, ({m_to_mm(p.x[index]):.1f}, " \
                    f"{m_to_mm(p.y[index]):.1f}) mm"
            return (float(p.u[index]), float(p.v[index]), 10.0), where + (
                f"; {p.quality[index]}: {p.reasons[index]}" if p.quality[index] != "ok" else "")
        found = detect_marker(img, self.marker_color.value)
        if found is None:
            return None, f"no marker of colour {self.marker_color.value} detected"
        u, v, area = found
        return (u, v, math.sqrt(area / math.pi) + 3.0), f"marker detected at ({u:.1f}, {v:.1f}) px (not tracked yet)"

    def _tracked_here(self) -> bool:
        """Whether the result shown was tracked on this video (not read from a Tracker file)."""
        return self.result is not None and self.result.calibration is not None

    def _show_frame(self) -> None:
        index = int(self.frame_slider.value)
        try:
            img = self._frame(index).copy()
        except ValueError as err:
            self.progress.value = error_box("Frame", err)
            return
        s = max(img.shape[1] / 640, 0.5)
        thick = max(1, int(round(s)))
        if self._tracked_here() and self.result is not None:
            p = self.result
            ok = np.isfinite(p.u)
            pts = np.round(16 * np.stack([p.u[ok], p.v[ok]], axis=-1)).astype(np.int32)
            cv2.polylines(img, [pts], False, (40, 40, 230), thick, cv2.LINE_AA, shift=4)
        marker, line = self._marker(index, img)
        self.frame_info.value = (f"<small>frame {index} (t = {index / self._fps:.2f} s): "
                                 f"{html.escape(line)}</small>")
        if marker is not None:
            cv2.circle(img, _fixed(marker[0], marker[1]), int(round(16 * marker[2])), (230, 0, 230), thick,
                       cv2.LINE_AA, shift=4)
        done = self._snapped
        snapped = list(done.pixels) if self.snap.value and done is not None and done.pixels is not None else []
        for k, (bu, bv) in enumerate(self.points):
            if not self._placed[k]:
                continue
            u, v = bu.value, bv.value
            cv2.circle(img, _fixed(u, v), int(16 * 5 * s), (0, 230, 255), thick, cv2.LINE_AA, shift=4)
            if k < len(snapped):
                su, sv = snapped[k]
                cv2.drawMarker(img, (int(round(su)), int(round(sv))), (255, 255, 0), cv2.MARKER_CROSS,
                               int(12 * s), thick)
            cv2.putText(img, str(k + 1), (int(u + 6 * s), int(v - 6 * s)), cv2.FONT_HERSHEY_SIMPLEX, 0.45 * s,
                        (0, 230, 255), thick, cv2.LINE_AA)
        shown, self.frame_margin = _with_pixel_axes(img)
        self._shown_size = (shown.shape[1], shown.shape[0])
        ok, jpeg = cv2.imencode(".jpg", shown, [cv2.IMWRITE_JPEG_QUALITY, 90])
        self.frame_image.value = jpeg.tobytes()

    # ----------------------------------------------------------- figure
    def _init_plot(self, fig: Figure) -> None:
        self._ax_path, self._ax_dev = fig.subplots(1, 2)
        (self._line,) = self._ax_path.plot([], [], "k--", lw=1.0)
        (self._path,) = self._ax_path.plot([], [], color="tab:purple", lw=1.4)
        self._ax_path.set_xlabel("x (mm)")
        self._ax_path.set_ylabel("y (mm)")
        (self._dev,) = self._ax_dev.plot([], [], color="tab:purple", lw=1.2)
        self._ax_dev.set_xlabel("time (s)")
        self._ax_dev.set_ylabel("deviation (mm)")

    def _clear_plot(self) -> None:
        """No path drawn (a new video, not tracked yet)."""
        for line in (self._line, self._path, self._dev):
            line.set_data([], [])
        self.figure.render()

    def redraw(self, result: TrackedPath) -> None:
        """Update the path and the deviation for ``result`` (rendered by :meth:`update`).

        Parameters
        ----------
        result : cdpr.video.TrackedPath
            What :meth:`compute` returned, or the Tracker path shown.
        """
        p = result
        ok = p.found
        (x0, y0), (x1, y1) = p.ends
        self._line.set_data([m_to_mm(x0), m_to_mm(x1)], [m_to_mm(y0), m_to_mm(y1)])
        self._path.set_data(m_to_mm(p.x[ok]), m_to_mm(p.y[ok]))
        self._dev.set_data(p.t[ok], m_to_mm(p.deviation))
        for ax in (self._ax_path, self._ax_dev):
            ax.relim()
            ax.autoscale_view()

