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


# ----- plugins: parts from other packages' entry points -----

@pytest.fixture
def site(tmp_path, monkeypatch):
    """A folder on sys.path for distributions made in the test; entry points read afresh."""
    folder = tmp_path / "site"
    folder.mkdir()
    monkeypatch.syspath_prepend(str(folder))
    monkeypatch.setenv(registry.SHOWN_ENV, "")  # restored (unset) after the test
    registry.installed_entry_points.cache_clear()
    yield folder
    registry.installed_entry_points.cache_clear()


SAMPLER_SOURCE = ("from llmdp.sampling.uniform import RandomSampler\n"
                  "class Mine(RandomSampler):\n    name = 'mine'\n")


def _samplers() -> Registry:
    return Registry("sampler", {"random": "llmdp.sampling.uniform:RandomSampler"},
                    group="llmdp.samplers")


def test_a_plugin_is_listed_without_being_imported_and_loads_when_chosen(site) -> None:
    import sys

    from tests.support.plugins import make_distribution

    make_distribution(site, "mine-plugin", {"llmdp.samplers": {"mine": "mine_plugin:Mine"}},
                      {"mine_plugin.py": SAMPLER_SOURCE})
    table = _samplers()
    assert table.names() == ["random", "mine"]
    assert table.plugins == {"mine": "mine-plugin 0.1"}
    assert "mine_plugin" not in sys.modules
    assert table.get("mine").name == "mine"


def test_a_broken_plugin_is_one_line_and_the_built_ins_still_work(site) -> None:
    from tests.support.plugins import make_distribution

    make_distribution(site, "broken", {"llmdp.samplers": {"broken": "broken_plugin:Nope"}},
                      {"broken_plugin.py": "import no_such_module_anywhere\n"})
    table = _samplers()
    assert table.get("random").name == "random"
    with pytest.raises(ConfigError) as caught:
        table.get("broken")
    message = str(caught.value)
    assert "\n" not in message
    assert message.startswith("the sampler plugin 'broken' from broken 0.1 cannot be loaded")
    assert "ModuleNotFoundError" in message and "fix or uninstall it" in message


def test_clashes_and_bad_names_are_left_out_with_one_warning_each(site, capsys) -> None:
    from tests.support.plugins import make_distribution

    make_distribution(site, "a-clash", {"llmdp.samplers": {
        "random": "a_clash:X", "twice": "a_clash:X", "bad\x1b[31mname": "a_clash:X",
        "dotless": "a_clash"}})
    make_distribution(site, "b-clash", {"llmdp.samplers": {"twice": "b_clash:X"}})
    table = _samplers()
    assert table.names() == ["random", "twice"]
    assert table["random"] == "llmdp.sampling.uniform:RandomSampler"  # the built-in wins
    assert table.plugins == {"twice": "a-clash 0.1"}
    err = capsys.readouterr().err.splitlines()
    assert len(err) == len(table.problems) == 4
    assert all(line.startswith("llmdp: warning: sampler plugin ") for line in err)
    assert "\x1b" not in "".join(err)
    assert any("'random' from a-clash 0.1 clashes with the built-in" in line for line in err)
    assert any("'twice' from b-clash 0.1 clashes with the one from a-clash 0.1" in line
               for line in err)
    table.names()
    _samplers().names()  # a worker process inherits what its parent said
    assert capsys.readouterr().err == ""  # said once


def test_the_domains_are_the_environments_own_under_their_pddl_names() -> None:
    stated = {}
    for name in registry.ENVIRONMENTS.built_in:
        stated.update(registry.ENVIRONMENTS.get(name).domains)
    assert stated and dict(registry.DOMAINS) == stated
    for pddl_name in stated:
        assert registry.DOMAINS.get(pddl_name).name == pddl_name


def test_the_default_environment_is_the_first_registered_and_its_folders_have_no_prefix() -> None:
    from llmdp.config import RunConfig

    first, other = registry.ENVIRONMENTS.built_in[:2]
    assert registry.DEFAULT_ENVIRONMENT == first == RunConfig().env
    name = "s-offline-prior-expected-n3-s1"
    assert RunConfig(env=first, split="s", language="offline").out == f"runs/{name}"
    assert RunConfig(env=other, split="s", language="offline").out == f"runs/{other}-{name}"
