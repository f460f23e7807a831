"""One registry mechanism: entries import, unknown names get one error, choices feed argparse."""

from __future__ import annotations

import pytest

from llmdp import registry
from llmdp.cli import build_parser
from llmdp.errors import ConfigError
from llmdp.registry import Registry

TABLES = [value for value in vars(registry).values() if isinstance(value, Registry)]


@pytest.mark.parametrize("table", TABLES, ids=[t.kind for t in TABLES])
def test_every_entry_imports(table: Registry) -> None:
    for name in table:
        assert table.get(name) is not None, f"{table.kind} {name} -> {table[name]}"


def test_an_unknown_name_names_the_choices_and_a_near_miss() -> None:
    with pytest.raises(ConfigError, match=r"unknown sampler 'priors' \(did you mean prior\?\): "
                                          r"choose one of random, prior, prior-top, llm"):
        registry.SAMPLERS.get("priors")
    with pytest.raises(ConfigError, match="unknown planner 'fast-downward': choose one of"):
        registry.PLANNERS.check("fast-downward")


def test_argparse_choices_come_from_the_registries() -> None:
    eval_parser = build_parser()._subparsers._group_actions[0].choices["eval"]
    choices = {a.dest: a.choices for a in eval_parser._actions if a.choices}
    assert choices["sampler"] == registry.SAMPLERS.names()
    assert choices["selector"] == registry.SELECTORS.names()
    assert choices["planner"] == registry.PLANNERS.names()
    assert choices["language"] == registry.LANGUAGES.names()
    assert choices["agent"] == registry.AGENTS.names()
    assert choices["executor"] == registry.EXECUTORS.names()
    assert choices["env"] == registry.ENVIRONMENTS.names()
