"""One lazy name -> "module:attr" registry for every pluggable part, and the tables themselves.

Each part is imported only when it is asked for, so an optional backend (Ray, an LLM client)
fails only when chosen, and `--help` lists choices without importing them. Every lookup of an
unknown name gives the same one-line `ConfigError`: "unknown <kind> X: choose one of ...".
Argparse choices come from `Registry.names()`.

Other packages add parts through entry points, one group per kind (``llmdp.environments``,
``llmdp.domains``, ``llmdp.languages``, ``llmdp.samplers``, ``llmdp.selectors``,
``llmdp.planners``, ``llmdp.agents``, ``llmdp.executors``; docs/adding-an-environment.md),
read once, on a registry's first use, without importing them. A plugin is imported only when
chosen; one that fails to import, clashes with a built-in or another plugin, or has a name that
is no plain word is reported in one line (`Registry.problems`, printed once to stderr), and
never breaks the built-in parts.

What a part needs to run (an LLM endpoint: ``"llm"``) is a fact of its registration: a
built-in's `Part` states it here, a plugin's object has a ``needs`` attribute; `llmdp.needs`
reads them for a whole run. The environments state their PDDL domains (`Environment.domains`),
from which `DOMAINS` is derived.
"""

from __future__ import annotations

import difflib
import functools
import importlib
import re
import sys
from collections.abc import Callable, Iterable, Iterator, Mapping
from importlib import metadata
from typing import Any, NamedTuple

from llmdp.errors import ConfigError

#: A plugin's name: it becomes a command-line choice, a run folder's name and a table cell.
PLUGIN_NAME = re.compile(r"[a-z0-9][a-z0-9_.-]{0,39}", re.IGNORECASE)
_VALUE = re.compile(r"[A-Za-z_][\w.]*:[A-Za-z_][\w.]*")


@functools.cache
def installed_entry_points() -> metadata.EntryPoints:
    """Every installed distribution's entry points, read once per process."""
    try:
        return metadata.entry_points()
    except Exception:  # noqa: BLE001 - a damaged distribution must not stop llmdp
        return metadata.EntryPoints(())


def _shown(text: object, limit: int = 40) -> str:
    """Someone else's text as one plain line: control characters escaped, cut to ``limit``."""
    return str(text).encode("unicode_escape").decode("ascii")[:limit]


class Part(NamedTuple):
    """A built-in part's place ("module:attr") and what it needs to run (`llmdp.needs`),
    stated here so that nothing is imported to learn it."""

    target: str
    needs: Iterable[str] = ()


def _source(entry: metadata.EntryPoint) -> str:
    dist = getattr(entry, "dist", None)
    if dist is None:
        return "an unknown distribution"
    return f"{_shown(dist.name)} {_shown(dist.version, 20)}"


class Registry(Mapping[str, str]):
    """Names of one kind of part (samplers, planners, ...) and where each lives; with a
    ``group``, the built-ins and then the plugins of that entry-point group."""

    def __init__(self, kind: str,
                 entries: Mapping[str, str | Part] | Callable[[], Mapping[str, str]],
                 group: str | None = None) -> None:
        self.kind = kind
        self.group = group
        self._given = entries
        self._builtin_entries: dict[str, str] | None = None
        self._needs = {name: frozenset(entry.needs) for name, entry in
                       (entries.items() if isinstance(entries, Mapping) else ())
                       if isinstance(entry, Part)}
        self._all: dict[str, str] | None = None
        #: Plugin name -> the distribution that registered it ("name version").
        self.plugins: dict[str, str] = {}
        #: One line per plugin that was left out, and why.
        self.problems: list[str] = []

    @property
    def _builtin(self) -> dict[str, str]:
        """The built-in names -> "module:attr" (a callable's, when first needed)."""
        if self._builtin_entries is None:
            given = self._given() if callable(self._given) else self._given
            self._builtin_entries = {name: entry.target if isinstance(entry, Part) else entry
                                     for name, entry in given.items()}
        return self._builtin_entries

    @property
    def _entries(self) -> dict[str, str]:
        if self._all is None:
            self._all = {**self._builtin, **self._read_plugins()}
            _warn_once(self.problems)
        return self._all

    def _read_plugins(self) -> dict[str, str]:
        if not self.group:
            return {}
        found: dict[str, str] = {}
        entries = installed_entry_points().select(group=self.group)
        # By distribution, then name: which of two clashing plugins wins must not depend on
        # the order the file system lists folders in.
        for entry in sorted(entries, key=lambda e: (_source(e), e.name)):
            source = _source(entry)
            shown = _shown(entry.name)
            problem = None
            if not PLUGIN_NAME.fullmatch(entry.name):
                problem = f"{self.kind} plugin {shown!r} from {source} is no plain name"
            elif not _VALUE.fullmatch(entry.value.replace(" ", "")):
                problem = (f"{self.kind} plugin {shown!r} from {source} points at "
                           f"{_shown(entry.value, 60)!r}, not module:attribute")
            elif entry.name in self._builtin:
                problem = (f"{self.kind} plugin {shown!r} from {source} clashes with the "
                           "built-in one of that name")
            elif entry.name in found:
                problem = (f"{self.kind} plugin {shown!r} from {source} clashes with the one "
                           f"from {self.plugins[entry.name]}")
            if problem:
                self.problems.append(f"{problem}: left out (rename it in {source}'s entry "
                                     "points, or uninstall it)")
                continue
            found[entry.name] = entry.value.replace(" ", "")
            self.plugins[entry.name] = source
        return found

    @property
    def built_in(self) -> tuple[str, ...]:
        """The built-in names in registration order (no plugin is read for them)."""
        return tuple(self._builtin)

    def names(self) -> list[str]:
        """The registered names, built-ins first in registration order (the CLI's choices)."""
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
        """The object registered under ``name``, imported now (a plugin that fails to import
        is a ConfigError naming its distribution)."""
        target = self._entries[self.check(name)]
        if name not in self.plugins:
            return load(target)
        try:
            return load(target)
        except Exception as exc:  # noqa: BLE001 - any failure of someone else's code
            detail = _shown(" ".join(f"{type(exc).__name__}: {exc}".split()), 200)
            raise ConfigError(f"the {self.kind} plugin {name!r} from {self.plugins[name]} "
                              f"cannot be loaded ({target}: {detail}): fix or uninstall it"
                              ) from None

    def needs(self, name: str) -> frozenset[str]:
        """What the part ``name`` needs to run (``"llm"``: an LLM endpoint): a built-in's as
        registered, a plugin's from its object's ``needs`` attribute (imported now)."""
        if self.check(name) not in self.plugins:
            return self._needs.get(name, frozenset())
        declared = getattr(self.get(name), "needs", ())
        if isinstance(declared, str):
            declared = (declared,)
        try:
            words: frozenset | None = frozenset(declared)
        except TypeError:  # not iterable, or of unhashable items
            words = None
        if words is None or not all(isinstance(w, str) and PLUGIN_NAME.fullmatch(w)
                                    for w in words):
            raise ConfigError(f"the {self.kind} plugin {name!r} from {self.plugins[name]} "
                              f"declares needs={_shown(declared, 60)!r}, not a set of names "
                              "such as {'llm'}: fix or uninstall it")
        return words

    def __getitem__(self, name: str) -> str:
        return self._entries[self.check(name)]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)


#: The warnings this process or its parent showed already (worker processes inherit it, so a
#: run with W workers says each once, not W + 1 times).
SHOWN_ENV = "LLMDP_PLUGIN_WARNINGS_SHOWN"


def _warn_once(lines: list[str]) -> None:
    import hashlib
    import os

    shown = set(os.environ.get(SHOWN_ENV, "").split(","))
    for line in lines:
        key = hashlib.sha256(line.encode()).hexdigest()[:12]
        if key not in shown:
            print(f"llmdp: warning: {line}", file=sys.stderr)
            shown.add(key)
    if lines:
        os.environ[SHOWN_ENV] = ",".join(sorted(k for k in shown if k))


def load(target: str) -> Any:
    """The object at ``module:attr`` (the module imported now)."""
    module, _, attr = target.partition(":")
    value: Any = importlib.import_module(module)
    for part in attr.split(".") if attr else ():
        value = getattr(value, part)
    return value


#: Environments (`--env`): each package's `Environment` object.
ENVIRONMENTS = Registry("environment", {
    "alfworld": "llmdp.envs.alfworld:ENVIRONMENT",
    "tw-cooking": "llmdp.envs.tw_cooking:ENVIRONMENT",
    "scienceworld": "llmdp.envs.scienceworld:ENVIRONMENT",
}, group="llmdp.environments")
#: `--env`'s default: the first environment registered.
DEFAULT_ENVIRONMENT = next(iter(ENVIRONMENTS.built_in))


def _environment_domains() -> dict[str, str]:
    """PDDL name -> "module:attr" of each built-in environment's domains, as the environment
    states them (`Environment.domains`); read on first use, importing no domain."""
    found: dict[str, str] = {}
    for name in ENVIRONMENTS.built_in:
        found.update(getattr(ENVIRONMENTS.get(name), "domains", {}))
    return found


def environment_facts(attribute: str) -> str:
    """One fact of every built-in environment that states it, for `--help`
    ("alfworld: valid_unseen; tw-cooking: test"), read when a parser is built."""
    shown = []
    for name in ENVIRONMENTS.built_in:
        value = getattr(ENVIRONMENTS.get(name), attribute, None)
        if value:
            shown.append(f"{name}: {value}")
    return "; ".join(shown) or "none"


#: PDDL domains by their PDDL name (planner workers resolve a pool's domain with it): the
#: environments' own, then the plugins of ``llmdp.domains``.
DOMAINS = Registry("PDDL domain", _environment_domains, group="llmdp.domains")
#: Goal generation (`--language`).
LANGUAGES = Registry("language module", {
    "offline": "llmdp.language.offline:OfflineLanguage",
    "llm": Part("llmdp.language.llm:LLMLanguage", needs={"llm"}),
}, group="llmdp.languages")
#: Belief samplers (`--sampler`).
SAMPLERS = Registry("sampler", {
    "random": "llmdp.sampling.uniform:RandomSampler",
    "prior": "llmdp.sampling.prior:PriorSampler",
    "prior-top": "llmdp.sampling.prior:PriorTopSampler",
    "llm": Part("llmdp.sampling.llm:LLMSampler", needs={"llm"}),
}, group="llmdp.samplers")
#: Action selectors (`--selector`).
SELECTORS = Registry("selector", {
    "shortest": "llmdp.selection.shortest:ShortestPlanSelector",
    "expected": "llmdp.selection.expected:ExpectedStepsSelector",
}, group="llmdp.selectors")
#: Planners (`--planner`): in-process planner classes, run by the pool's workers.
PLANNERS = Registry("planner", {
    "bfsf": "llmdp.planners.lapkt_direct:BfsfPlanner",
    "bfsf-pddl": "llmdp.planners.lapkt_pddl:BfsfPddlPlanner",
}, group="llmdp.planners")
#: Agents (`--agent`): context managers that build a ready agent from a run's parts.
AGENTS = Registry("agent", {
    "llmdp": "llmdp.build:llmdp_agent",
    "react": Part("llmdp.baselines.react:react_agent", needs={"llm"}),
}, group="llmdp.agents")
#: Executors (`--executor`): where the run loop's episodes are played.
EXECUTORS = Registry("executor", {
    "local": "llmdp.run.executors.local:LocalExecutor",
    "ray": "llmdp.run.executors.ray:RayExecutor",
}, group="llmdp.executors")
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
    "list": "llmdp.cli.list",
})
