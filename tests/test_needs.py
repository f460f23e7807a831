"""What a run needs is read from its parts' registrations, in one place, importing nothing."""

from __future__ import annotations

import subprocess
import sys

import pytest

from llmdp import registry
from llmdp.config import RunConfig
from llmdp.errors import ConfigError
from llmdp.needs import LLM, part_needs, run_needs
from llmdp.registry import Part, Registry


@pytest.fixture
def offline(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)


def test_a_built_in_part_states_its_needs_without_being_imported() -> None:
    table = Registry("sampler", {"far": Part("no_such_module_anywhere:X", needs={"llm"}),
                                 "near": "no_such_module_anywhere:Y"})
    assert table.needs("far") == {LLM} and table.needs("near") == frozenset()
    assert table["far"] == "no_such_module_anywhere:X"
    assert "no_such_module_anywhere" not in sys.modules


def test_the_llm_parts_need_an_llm_and_the_others_nothing() -> None:
    assert registry.LANGUAGES.needs("llm") == registry.SAMPLERS.needs("llm") == {LLM}
    assert registry.AGENTS.needs("react") == {LLM}
    for table in (registry.LANGUAGES, registry.SAMPLERS, registry.SELECTORS,
                  registry.PLANNERS, registry.AGENTS, registry.EXECUTORS):
        for name in table:
            assert table.needs(name) <= {LLM}
            assert (LLM in table.needs(name)) == (name in ("llm", "react")), (table.kind, name)


@pytest.mark.parametrize(("values", "llm"), [
    ({"language": "offline"}, False),
    ({"language": "offline", "sampler": "random", "selector": "shortest"}, False),
    ({"language": "llm"}, True),
    ({"language": "offline", "sampler": "llm"}, True),
    ({"agent": "react"}, True),
])
def test_a_run_needs_an_llm_when_one_of_its_parts_does(values, llm, monkeypatch) -> None:
    monkeypatch.setenv("OPENAI_BASE_URL", "http://localhost:9/v1")
    config = RunConfig(out="runs/x", **values)
    assert (LLM in run_needs(config)) == llm
    assert (LLM in part_needs(config)["agent"]) == (values.get("agent") == "react")


def test_the_unset_language_is_resolved_before_its_needs_are_read(offline, monkeypatch) -> None:
    assert LLM not in run_needs(RunConfig(out="runs/x"))
    monkeypatch.setenv("OPENAI_BASE_URL", "http://localhost:9/v1")
    assert LLM in run_needs(RunConfig(out="runs/x"))


def _plugin_agents(site, module: str, source: str) -> Registry:
    from tests.support.plugins import make_distribution

    make_distribution(site, "needy", {"llmdp.agents": {"needy": f"{module}:Agent"}},
                      {f"{module}.py": source})
    return Registry("agent", {}, group="llmdp.agents")


@pytest.fixture
def site(tmp_path, monkeypatch):
    folder = tmp_path / "site"
    folder.mkdir()
    monkeypatch.syspath_prepend(str(folder))
    monkeypatch.setenv(registry.SHOWN_ENV, "")
    registry.installed_entry_points.cache_clear()
    yield folder
    registry.installed_entry_points.cache_clear()


def test_a_plugin_states_its_needs_on_its_object(site) -> None:
    table = _plugin_agents(site, "needy_a", "class Agent:\n    needs = {'llm'}\n")
    assert table.needs("needy") == {LLM}


def test_a_plugin_without_needs_needs_nothing(site) -> None:
    table = _plugin_agents(site, "needy_b", "class Agent:\n    pass\n")
    assert table.needs("needy") == frozenset()


def test_a_plugin_s_damaged_needs_are_one_line(site) -> None:
    table = _plugin_agents(site, "needy_c", "class Agent:\n    needs = [3, 'x\\x1b[31m']\n")
    with pytest.raises(ConfigError, match=r"the agent plugin 'needy' from needy 0\.1 declares "
                                          r"needs=.* not a set of names"):
        table.needs("needy")


def test_no_endpoint_is_one_line_naming_what_needs_it(offline) -> None:
    from llmdp.config import check_combinations
    from llmdp.llm.factory import NO_ENDPOINT

    with pytest.raises(ConfigError) as caught:
        check_combinations(RunConfig(out="runs/x", sampler="llm"))
    assert str(caught.value) == NO_ENDPOINT
    with pytest.raises(ConfigError, match="--agent react is LLM-only: it has no offline mode"):
        check_combinations(RunConfig(out="runs/x", agent="react"))
    check_combinations(RunConfig(out="runs/x", sampler="random"))


def test_importing_the_configuration_imports_no_environment() -> None:
    code = ("import sys, llmdp.config, llmdp.needs\n"
            "print([m for m in sys.modules if m.startswith('llmdp.envs.')])")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
