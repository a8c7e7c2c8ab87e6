"""Tests of ``cdpr.video.tracker_data``: Tracker's data-table exports read (fixtures written here from Tracker's
export format: the track's name with its spaces as underscores, the header row, the rows with a delimiter at the
end, empty cells where a frame has no mark; the ``#multi:`` form with the tracks side by side), a round trip, the
deviation of a path read from Tracker, and every malformed file naming its line."""

from __future__ import annotations

import numpy as np
import pytest

from cdpr.video import read_tracker, track, tracker_text

# as Tracker's Export Data writes one point mass ("mass A") in cm, tab-delimited: a delimiter ends each row, and the
# frame at t = 0.1 s has no mark
ONE_TRACK = ("mass_A\n"
             "t\tx\ty\t\n"
             "0.0\t10.0\t20.0\t\n"
             "0.05\t11.0\t20.5\t\n"
             "0.1\t\t\t\n"
             "0.15\t13.0\t21.5\t\n")

# two point masses side by side, comma-delimited, with the pixel columns shown
MULTI = ("#multi:\n"
         ",mass A,,,,mass B,,,,\n"
         "t,x,y,pixelx,pixely,x,y,pixelx,pixely,\n"
         "0,0.10,0.20,100,200,0.50,0.60,500,600,\n"
         "0.0333,0.11,0.21,110,210,,,,,\n"
         "0.0667,0.12,0.22,120,220,0.52,0.62,520,620,\n")


def test_one_track_in_cm(tmp_path):
    path = tmp_path / "tracker.txt"
    path.write_text(ONE_TRACK)
    (tracked,) = read_tracker(path, units="cm")
    assert tracked.source == "tracker.txt: mass_A" and tracked.n_frames == 4
    assert tracked.quality == ("ok", "ok", "lost", "ok") and tracked.n_lost == 1
    np.testing.assert_allclose(tracked.t, [0.0, 0.05, 0.1, 0.15])
    np.testing.assert_allclose(tracked.x[[0, 1, 3]], [0.10, 0.11, 0.13])
    assert np.isnan(tracked.x[2]) and np.isnan(tracked.u).all() and tracked.fps == pytest.approx(20.0)
    # the same deviation measure as the book's: (11, 20.5) cm lies 0 from the line (10, 20)–(13, 21.5), by hand
    assert tracked.max_deviation == pytest.approx(0.0, abs=1e-12) and tracked.length == pytest.approx(
        np.hypot(0.03, 0.015))


@pytest.mark.parametrize("text", [
    "mass A\nt x y\n0 1 2\n0.5 1.5 2.5\n",                    # spaces, the name as typed
    # semicolons, decimal commas, CRLF, a BOM, one more column
    "\ufeffmass A\r\nt;x;y;v_{x}\r\n0;1;2;0\r\n0,5;1,5;2,5;1\r\n",
    "t,x,y\n0,1,2\n0.5,1.5,2.5\n",                            # no name line
], ids=["spaces", "semicolons", "no-name"])
def test_delimiters(text):
    (tracked,) = read_tracker(text)
    np.testing.assert_allclose(np.c_[tracked.t, tracked.x, tracked.y], [[0, 1, 2], [0.5, 1.5, 2.5]])
    assert tracked.source == ("text: text" if text.startswith("t,") else "text: mass A")


def test_multi_tracks_side_by_side():
    a, b = read_tracker(MULTI)
    assert (a.source, b.source) == ("text: mass A", "text: mass B")
    np.testing.assert_allclose(a.x, [0.10, 0.11, 0.12])
    np.testing.assert_allclose(a.u, [100, 110, 120])
    assert b.quality == ("ok", "lost", "ok") and b.y[2] == pytest.approx(0.62) and b.v[2] == 620


def test_round_trip(small_video):
    tracked = track(small_video.path, small_video.calibration, small_video.marker_color)
    for units, delimiter in (("m", "\t"), ("mm", ",")):
        text = tracker_text(tracked, "mass A", units=units, delimiter=delimiter)
        assert text.splitlines()[:2] == ["mass_A", delimiter.join("txy")]
        (back,) = read_tracker(text, units=units)
        assert back.found.tolist() == tracked.found.tolist() and back.source == "text: mass_A"
        np.testing.assert_allclose(np.c_[back.t, back.x, back.y], np.c_[tracked.t, tracked.x, tracked.y],
                                   rtol=1e-12, atol=1e-15)
        assert back.fps == pytest.approx(tracked.fps)
        if units == "m":  # in mm, x / 1e-3 * 1e-3 may differ from x in its last bit
            assert tracker_text(back, "mass A", units=units, delimiter=delimiter) == text


@pytest.mark.parametrize("text, message", [
    ("mass_A\nt\tx\ty\n0\t1\t2\n0.1\t1\t2\n0.2\t1\t2\n0.3\t1\t2\n0.4\t1\n",
     r"text: line 7: 2 values, the header has 3"),
    ("mass_A\nx\ty\n1\t2\n", r"text: line 2: the header \['x', 'y'\] has no t column"),
    ("mass_A\nt\tx\ty\n0\t1\tabc\n", r"text, line 3, column y: 'abc' is not a number"),
    ("mass_A\nt\tx\tvx\n0\t1\t2\n", r"track 'mass_A' has no y column"),
    ("\n\n", r"text is empty"),
    ("missing.txt", r"missing\.txt: no such file"),
], ids=["short-row", "no-t", "not-a-number", "no-y", "empty", "missing"])
def test_malformed_files_name_their_line(text, message):
    with pytest.raises(ValueError, match=message):
        read_tracker(text)
    with pytest.raises(ValueError, match="units must be one of"):
        read_tracker(ONE_TRACK, units="inch")
