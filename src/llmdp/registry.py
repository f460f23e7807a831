"""One lazy name -> "module:attr" registry for every pluggable part, and the tables themselves.

Each part is imported only when it is asked for, so an optional backend (Ray, an LLM client)
fails only when chosen, and `--help` lists choices without importing them. Every lookup of an
unknown name gives the same one-line `ConfigError`: "unknown <kind> X: choose one of ...".
Argparse choices come from `Registry.names()`.
"""

from __future__ import annotations

import difflib
import importlib
from collections.abc import Iterator, Mapping
from typing import Any

from llmdp.errors import ConfigError


class Registry(Mapping[str, str]):
    """Names of one kind of part (samplers, planners, ...) and where each lives."""

    def __init__(self, kind: str, entries: Mapping[str, str]) -> None:
        self.kind = kind
        self._entries = dict(entries)

    def names(self) -> list[str]:
        """The registered names, in registration order (the CLI's choices)."""
        return list(self._entries)

    def check(self, name: str) -> str:
        """``name`` if registered, else a ConfigError naming the choices (and a near miss)."""
        if name in self._entries:
            return name
        close = difflib.get_close_matches(str(name), self._entries, n=1, cutoff=0.6)
        hint = f" (did you mean {close[0]}?)" if close else ""
        raise ConfigError(
            f"unknown {self.kind} {name!r}{hint}: choose one of {', '.join(self._entries)}"
        )

    def get(self, name: str) -> Any:  # type: ignore[override]
        """The object registered under ``name``, imported now."""
        module, _, attr = self._entries[self.check(name)].partition(":")
        value: Any = importlib.import_module(module)
        for part in attr.split(".") if attr else ():
            value = getattr(value, part)
        return value

    def __getitem__(self, name: str) -> str:
        return self._entries[self.check(name)]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)


#: Environments (`--env`): each package's `Environment` object.
ENVIRONMENTS = Registry("environment", {
    "alfworld": "llmdp.envs.alfworld:ENVIRONMENT",
    "tw-cooking": "llmdp.envs.tw_cooking:ENVIRONMENT",
    "scienceworld": "llmdp.envs.scienceworld:ENVIRONMENT",
})
#: PDDL domains by their PDDL name (planner workers resolve a pool's domain with it).
DOMAINS = Registry("PDDL domain", {
    "alfred": "llmdp.envs.alfworld.planning:DOMAIN",
    "tw-cooking": "llmdp.envs.tw_cooking.domain:DOMAIN",
})
#: Goal generation (`--language`).
LANGUAGES = Registry("language module", {
    "offline": "llmdp.language.offline:OfflineLanguage",
    "llm": "llmdp.language.llm:LLMLanguage",
})
#: Belief samplers (`--sampler`).
SAMPLERS = Registry("sampler", {
    "random": "llmdp.sampling.uniform:RandomSampler",
    "prior": "llmdp.sampling.prior:PriorSampler",
    "prior-top": "llmdp.sampling.prior:PriorTopSampler",
    "llm": "llmdp.sampling.llm:LLMSampler",
})
#: Action selectors (`--selector`).
SELECTORS = Registry("selector", {
    "shortest": "llmdp.selection.shortest:ShortestPlanSelector",
    "expected": "llmdp.selection.expected:ExpectedStepsSelector",
})
#: Planners (`--planner`): in-process planner classes, run by the pool's workers.
PLANNERS = Registry("planner", {
    "bfsf": "llmdp.planners.lapkt_direct:BfsfPlanner",
    "bfsf-pddl": "llmdp.planners.lapkt_pddl:BfsfPddlPlanner",
})
#: Agents (`--agent`): context managers that build a ready agent from a run's parts.
AGENTS = Registry("agent", {
    "llmdp": "llmdp.build:llmdp_agent",
    "react": "llmdp.baselines.react:react_agent",
})
#: Executors (`--executor`): where the run loop's episodes are played.
EXECUTORS = Registry("executor", {
    "local": "llmdp.eval.executors.local:LocalExecutor",
    "ray": "llmdp.eval.executors.ray:RayExecutor",
})
#: Subcommands of `llmdp`: modules with `add_arguments(parser)` and `main(args)`.
COMMANDS = Registry("command", {
    "eval": "llmdp.cli.eval",
    "report": "llmdp.cli.report",
    "play": "llmdp.cli.play",
    "replay": "llmdp.cli.replay",
    "ablate": "llmdp.cli.ablate",
    "paper": "llmdp.cli.paper",
    "prior": "llmdp.cli.prior",
    "bench": "llmdp.cli.bench",
    "data": "llmdp.cli.data",
})
