"""Text for terminals and error lines: control characters out, long reasons cut in the middle."""

from __future__ import annotations

from llmdp.printable import clip, printable


def test_a_long_reason_keeps_its_start_and_its_end() -> None:
    """The path a reason names early must not push out what is wrong and the fix."""
    reason = "DataError: game file /" + "x" * 2000 + "/game.json is not valid JSON: restore it"
    cut = clip(reason)
    assert len(cut) == 600
    assert cut.startswith("DataError: game file /x") and " ... " in cut
    assert cut.endswith("/game.json is not valid JSON: restore it")
    assert clip("short") == "short" and clip("a" * 600) == "a" * 600


def test_escapes_never_survive() -> None:
    assert printable("a\x1b[2Jb\x1b]0;title\x07c") == "abc"
