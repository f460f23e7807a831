"""Text safe to show on a terminal: no escape sequences or other control characters.

Labels, folder names, game text and echoed input come from outside; an ESC sequence in them
would clear the screen, retitle the window or write the clipboard (OSC 52) when printed, and
matplotlib warns about each control character with the raw character in the warning. So every
such text passes `printable` before a terminal or a plot sees it: escape sequences are removed
whole, other control characters (C0 but tab and newline, DEL, C1, bidirectional overrides) go.
"""

from __future__ import annotations

import re

# CSI (ESC [ ... final), OSC and the string commands (ESC ] P X ^ _ ... BEL or ESC \), and the
# two-character escapes; C1's single-byte CSI and OSC likewise.
_SEQUENCE = re.compile(
    r"(?:\x1b\[|\x9b)[0-?]*[ -/]*[@-~]?"
    r"|(?:\x1b[\]PX^_]|[\x9d\x90\x98\x9e\x9f])[^\x07\x1b\x9c]*(?:\x07|\x1b\\|\x9c)?"
    r"|\x1b[ -/]*[0-~]?"
)
_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
_LINE_BREAKS = re.compile("[\t\n]")


def printable(text: str, *, lines: bool = True) -> str:
    """``text`` without escape sequences or control characters; with ``lines=False`` tabs and
    newlines become spaces too (a label is one line)."""
    if not _CONTROL.search(text) and (lines or not _LINE_BREAKS.search(text)):
        return text
    text = _CONTROL.sub("", _SEQUENCE.sub("", text))
    return text if lines else _LINE_BREAKS.sub(" ", text)


def clip(text: str, limit: int = 600) -> str:
    """``text`` cut to at most ``limit`` characters by dropping its middle: a reason names a
    path early and says what is wrong and the fix late, so a long path must not push those
    out of an error line."""
    if len(text) <= limit:
        return text
    head = limit // 4
    tail = limit - head - 5
    return f"{text[:head]} ... {text[-tail:]}"
