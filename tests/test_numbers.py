"""Whole numbers read from text: ASCII digits of a bounded length, so int() cannot raise."""

from __future__ import annotations

import pytest

from llmdp.numbers import is_whole_number


@pytest.mark.parametrize("text", ["0", "7", "123456789012345678"])
def test_ascii_digits_are_whole_numbers(text: str) -> None:
    assert is_whole_number(text) and int(text) >= 0


@pytest.mark.parametrize("text", ["", "\u00b2", "\u0663", "\uff11", "1\u00b9", "-1", "+1", " 1",
                                  "1.0", "1e3", "1234567890123456789", "9" * 5000])
def test_anything_else_is_not(text: str) -> None:
    assert not is_whole_number(text)


def test_the_length_bound_is_the_callers() -> None:
    assert is_whole_number("12345", max_digits=5) and not is_whole_number("123456", max_digits=5)
