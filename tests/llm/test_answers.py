"""Reasoning set aside: think blocks closed, unclosed or opened by the template, and the
reasoning fields servers send beside the content."""

from __future__ import annotations

from llmdp.llm.answers import (
    MAX_REASONING_CHARS,
    message_reasoning,
    split_reasoning,
    trace_reasoning,
)


def test_think_blocks_are_reasoning_and_the_rest_is_the_answer() -> None:
    assert split_reasoning("<think>draft (:goal (a))</think>\n(:goal (b))") == (
        "(:goal (b))", "draft (:goal (a))")
    assert split_reasoning("<THINK>x</THINK>y<think>z</think>") == ("y", "x\nz")
    assert split_reasoning("(:goal (b))") == ("(:goal (b))", "")


def test_a_block_the_template_opened_ends_at_its_closing_tag() -> None:
    assert split_reasoning("drafting (:goal (a))\n</think>\n\n(:goal (b))") == (
        "(:goal (b))", "drafting (:goal (a))")


def test_an_unclosed_block_is_all_reasoning() -> None:
    assert split_reasoning("<think>still thinking (:goal (a") == ("", "still thinking (:goal (a")


def test_reasoning_fields_beside_the_content() -> None:
    assert message_reasoning({"reasoning_content": " why "}) == "why"
    assert message_reasoning({"reasoning": "how", "content": "x"}) == "how"
    assert message_reasoning({"reasoning_content": 3}) == ""


def test_the_trace_keeps_a_bounded_reasoning() -> None:
    kept = trace_reasoning("x" * (MAX_REASONING_CHARS + 10))
    assert kept.startswith("x" * MAX_REASONING_CHARS) and kept.endswith("[... 10 more chars]")
