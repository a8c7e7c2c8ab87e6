"""Checks that a message an explorer shows is in the user's words: no Python identifier, the field's label named."""

from __future__ import annotations

import html
import re

import cdpr

#: Names a message must not quote: the package's public names with an underscore, and parameter names the
#: package's own messages used to cite.
_KNOWN = {n for n in cdpr.__all__ if "_" in n} | {
    "dt", "settling_time_target", "fastest_controller", "pi_settling_bound", "tune_controller", "pid_tf",
    "velocity_tf", "num", "den", "output_kind", "encoder_ppr", "forward_euler", "backward_euler"}
_QUOTED = re.compile(r"'[^']*'|`[^`]*`|\"[^\"]*\"|“[^”]*”")  # the user's own names, examples of what to write


def visible_text(value: str) -> str:
    """The text an HTML widget's ``value`` shows (tags dropped, entities decoded)."""
    return html.unescape(re.sub(r"<style>.*?</style>|<[^>]+>", " ", value, flags=re.S))


def assert_user_words(message: str, label: str | None = None) -> None:
    """``message`` (HTML or text) names ``label`` and holds no Python identifier outside quotes."""
    text = visible_text(message)
    assert text.strip(), "no message shown"
    if label is not None:
        assert label.lower() in text.lower(), (label, text)
    bare = _QUOTED.sub(" ", text)
    words = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", bare))
    assert not [w for w in words if "_" in w], text
    assert not words & _KNOWN, text
    assert "()" not in bare and "Traceback" not in text, text
