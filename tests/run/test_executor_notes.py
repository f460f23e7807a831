"""The executors' one-line notes (agents built in other processes) say the LLM exactly when
the run needs one (`llmdp.needs`)."""

from __future__ import annotations

import io

import pytest
from rich.console import Console

from llmdp.config import RunConfig
from llmdp.run.executors.base import Executor


def _notes(**values) -> str:
    out = io.StringIO()
    config = RunConfig(out="runs/x", base_url="http://localhost:9/v1", model="m",
                       no_cache=True, **values)
    Executor(config, Console(file=out, width=200, soft_wrap=True)).announce()
    return out.getvalue()


@pytest.mark.parametrize(("values", "llm"), [
    ({"language": "offline", "sampler": "random"}, False),
    ({"language": "offline", "sampler": "llm"}, True),
    ({"language": "llm", "sampler": "prior"}, True),
    ({"agent": "react"}, True),
])
def test_the_llm_is_named_when_a_part_of_the_run_needs_it(values, llm) -> None:
    text = _notes(**values)
    assert ("LLM: model m at http://localhost:9/v1" in text) == llm
    assert ("language: offline" in text) == (values.get("language") == "offline")
