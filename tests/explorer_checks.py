"""Checks shared by the explorers' widget tests: the stale mark, and messages in the user's words."""

from __future__ import annotations

import re

from cdpr.explorers._layout import NumberInput

#: Words that are Python identifiers the package's messages use for parameters without an underscore.
PARAMETERS = ("payload", "mass", "gap", "duration", "start", "end", "diameter", "reading", "x", "y")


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


def identifiers(message: str) -> list[str]:
    """The Python identifiers in ``message``: words with an underscore, and parameter names used as such."""
    words = re.findall(r"\b\w*_\w*\b", message)
    bare = [p for p in PARAMETERS if re.search(rf"(?<![\w'(]){p}\b\s*(?:must|=|needs|is )", message)]
    return words + bare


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
