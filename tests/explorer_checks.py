"""Checks shared by the explorers' widget tests: the stale mark, messages in the user's words, and the blit."""

from __future__ import annotations

import html
import io
import re
from collections.abc import Callable

import numpy as np
from PIL import Image

import cdpr
from cdpr.explorers._layout import NumberInput

#: Words that are Python identifiers the package's messages use for parameters without an underscore.
PARAMETERS = ("payload", "mass", "gap", "duration", "start", "end", "diameter", "reading", "x", "y")
#: Names a message must not cite: the package's public names with an underscore, and parameter names the
#: package's own messages used to cite.
_KNOWN = {n for sub in (cdpr.model, cdpr.sizing, cdpr.identification, cdpr.control, cdpr.motion, cdpr.report)
          for n in sub.__all__ if "_" in n} | {
    "dt", "settling_time_target", "fastest_controller", "pi_settling_bound", "tune_controller", "pid_tf",
    "velocity_tf", "num", "den", "output_kind", "encoder_ppr", "forward_euler", "backward_euler"}
_QUOTED = re.compile(r"'[^']*'|`[^`]*`|\"[^\"]*\"|“[^”]*”")  # the user's own names, examples of what to write


def assert_stale(app, *reason: str) -> None:
    """The shown table and figure are greyed under a "Not updated" banner naming each of ``reason``."""
    assert app.stale, "nothing marks the result stale"
    assert "cdpr-stale" in app.figure.image._dom_classes
    banner, _, rest = app.output.value.partition("<div class='cdpr-stale'>")
    assert "cdpr-stale-banner" in banner and "Not updated:" in banner
    assert rest, "the last table is not kept, greyed, under the banner"
    for r in reason:
        assert r in banner, (r, banner)


def assert_fresh(app) -> None:
    """No stale mark, no banner: the result shown is the inputs'."""
    assert not app.stale and app.error == ""
    assert "cdpr-stale" not in app.figure.image._dom_classes
    assert "cdpr-stale" not in app.output.value and "Not updated" not in app.output.value


def visible_text(value: str) -> str:
    """The text an HTML widget's ``value`` shows (tags dropped, entities decoded)."""
    return html.unescape(re.sub(r"<style>.*?</style>|<[^>]+>", " ", value, flags=re.S))


def identifiers(message: str) -> list[str]:
    """The Python identifiers ``message`` (text or HTML) shows outside quotes: words with an underscore, the
    package's parameter names, parameter names used as such, calls."""
    bare = _QUOTED.sub(" ", visible_text(message))
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", bare))
    named = [p for p in PARAMETERS if re.search(rf"(?<![\w'(]){p}\b\s*(?:must|=|needs|is )", bare)]
    return sorted(w for w in words if "_" in w or w in _KNOWN) + named + (["()"] if "()" in bare else [])


def assert_user_words(message: str, label: str | None = None) -> None:
    """``message`` (HTML or text) is shown, names ``label`` and holds no Python identifier nor traceback."""
    text = visible_text(message)
    assert text.strip(), "no message shown"
    if label is not None:
        assert label.lower() in text.lower(), (label, text)
    assert not identifiers(text) and "Traceback" not in text, text


def labels_in(message: str, app) -> list[str]:
    """The explorer's field labels that ``message`` names (in quotes)."""
    return [label for label in app.labels.values() if f"'{label}'" in message or message.startswith(label)]


def walk_bounds(app) -> list[tuple[str, float, str]]:
    """Each number input set alone to each end of its range: (field, value, message) of every refusal."""
    out = []
    for name, w in app.controls.items():
        old = w.value
        for v in w.bounds:
            with app.hold_updates():
                w.value = v
            app.update(draw=False)
            if app.error:
                out.append((name, v, app.error))
        with app.hold_updates():
            w.value = old
        app.update(draw=False)
    return out


def assert_typed_message(box: NumberInput, typed: float) -> None:
    """Typing ``typed`` (out of range): a message with the label, the value, the range, the unit and what to do."""
    box.text.value = typed
    msg = box.rejected
    lo, hi = box.bounds
    assert msg.startswith(box.label) and f"{typed:g}" in msg and f"between {lo:g} and {hi:g}{box.unit}" in msg
    assert "type a value in that range" in msg and not identifiers(msg), msg


def assert_blits(app, change: Callable[[], None]) -> None:
    """After ``change()`` the figure is redrawn over the saved background (no full draw), and a full redraw then
    gives the same pixels (what changed is drawn: a heading that changed with the data is no title)."""
    draws = app.figure.full_draws
    change()
    assert app.figure.full_draws == draws, "the change redrew the whole figure, not only its data"
    blitted = np.asarray(Image.open(io.BytesIO(app.figure.image.value)))
    app.figure._background = None
    app.figure.render()
    full = np.asarray(Image.open(io.BytesIO(app.figure.image.value)))
    assert blitted.shape == full.shape and np.abs(blitted.astype(int) - full).max() <= 1
