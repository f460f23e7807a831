"""Whole numbers read from text that people and programs hand us: ASCII digits, bounded length.

`str.isdigit` accepts superscripts ("²") and other scripts' digits, which `int` refuses or reads
unexpectedly, and `int` refuses strings of over 4300 digits: every check that a text is a whole
number goes through `is_whole_number`, so `int(text)` after it cannot raise.
"""

from __future__ import annotations

MAX_DIGITS = 18  # below 2**63: more than any count, seed, size or port llmdp reads


def is_whole_number(text: str, max_digits: int = MAX_DIGITS) -> bool:
    """Whether ``text`` is 1 to ``max_digits`` ASCII digits (no sign, no spaces)."""
    return 0 < len(text) <= max_digits and text.isascii() and text.isdigit()
