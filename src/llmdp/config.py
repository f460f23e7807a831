"""One typed run configuration: every default once, the command line built from it.

Each field of `RunConfig` carries its help text and flag in its metadata; `add_run_options`
turns them into argparse options (choices from the registries), and `RunConfig.from_args`
checks every value (finite, within its range) and resolves what depends on the environment
(the split, the language when an endpoint is configured). The configuration is written to
runs/NAME/config.json without secrets (`public`: no credentials in --base-url), and read back
through `read_config`, which turns any damage into one error line.
"""

from __future__ import annotations

import argparse
import functools
import json
import math
import os
import re
from collections.abc import Iterable
from dataclasses import MISSING, asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from llmdp import registry
from llmdp.errors import ConfigError, LLMDPError, UnsafeFileError
from llmdp.files import read_plain_file
from llmdp.llm.client import DEFAULT_TIMEOUT_S as LLM_TIMEOUT_S
from llmdp.llm.client import MAX_TIMEOUT_S as LLM_MAX_TIMEOUT_S
from llmdp.needs import LLM, endpoint_configured, part_needs
from llmdp.planners.base import DEFAULT_TIMEOUT_S
from llmdp.redact import public_url, scrub


def option(default: Any, help: str, **kw: Any) -> Any:
    """A configuration field with its command-line help (and flag, choices, type...)."""
    return field(default=default, metadata={"help": help, **kw})


@dataclass(frozen=True)
class RunConfig:
    """Everything that decides what an evaluation computes (secrets are never part of it)."""

    out: str = option("", "run folder (default: runs/<split>-<language>-<sampler>-<selector>-"
                      "n<N>-s<seed>; ReAct: runs/<split>-react-<model>-s<seed>; before -s: "
                      "-every for --resample-every-replan, -limit<K> or -first<K> for a "
                      "selection; environments other than the default: "
                      "runs/<env>-<split>-...)")
    env: str = option(registry.DEFAULT_ENVIRONMENT, "environment", choices="ENVIRONMENTS")
    split: str = option("", "split to evaluate on (default: the environment's test split: "
                        "{default_split})")
    settings: str = option("", "the environment's game settings: a preset name or key=value "
                           "list ({settings_help}; the others have none)")
    data: str | None = option(None, "data folder (default: the environment's: {data_default})")
    agent: str = option("llmdp", "llmdp (the paper's planner agent) or react (the LLM-only "
                        "baseline)", choices="AGENTS")
    language: str = option("", "goal generation: offline rules or an LLM (default: llm when "
                           "OPENAI_BASE_URL or OPENAI_API_KEY is set, else offline)",
                           choices="LANGUAGES")
    model: str | None = option(None, "chat model name for the LLM parts (default: gpt-4o-mini)")
    base_url: str | None = option(None, "OpenAI-compatible endpoint URL (default: "
                                  "$OPENAI_BASE_URL, else OpenAI's when OPENAI_API_KEY is set)")
    sampler: str = option("prior", "belief sampler (prior: learned from train games; random: "
                          "the paper's LLM-DP-random; llm: the paper's LLM-DP)",
                          choices="SAMPLERS")
    selector: str = option("expected", "action selector (expected: fewest expected search "
                           "steps; shortest: the paper's)", choices="SELECTORS")
    n: int = option(3, "worlds sampled per replan", minimum=1, maximum=64)
    seed: int = option(1, "run seed (fixes every random choice)")
    fallback: bool = option(True, "no random resampling when no sampled world gives a plan",
                            flag="--no-fallback")
    step_limit: int | None = option(None, "actions per episode (default: the environment's: "
                                    "{default_step_limit})", minimum=1, maximum=10_000,
                                    type=int)
    planner: str = option("bfsf", "bfsf: the domain's grounding fed to LAPKT's BFS(f) (fast); "
                          "bfsf-pddl: PDDL text through Tarski and clingo (the reference path)",
                          choices="PLANNERS")
    planner_timeout: float = option(DEFAULT_TIMEOUT_S, "seconds per planning problem",
                                    positive=True, maximum=86_400)
    limit: int | None = option(None, "only K games, spread over the task types (round-robin in "
                               "the table's order, the same games for every seed; default: "
                               "every game)", minimum=1, type=int, metavar="K")
    first: int | None = option(None, "only the first K games by name (how --limit chose before; "
                               "to resume such a run; default: every game)", minimum=1,
                               type=int, metavar="K")
    workers: int = option(os.cpu_count() or 1, "episodes played in parallel processes "
                          "(default: number of cores)", minimum=1, maximum=1024)
    react_show_admissible: bool = option(False, "ReAct: append the admissible commands to each "
                                         "observation")
    react_max_context: int = option(16384, "ReAct: stop an episode whose conversation would "
                                    "exceed this many tokens", minimum=1, maximum=10_000_000)
    retry_errors: bool = option(False, "re-run only the episodes that ended in an error")
    max_consecutive_errors: int = option(3, "stop the run when this many episodes in a row fail "
                                         "with the same LLM or environment error (0: never)",
                                         minimum=0, metavar="K")
    endpoint_check: bool = option(True, "skip the check, before the run, that the LLM endpoint "
                                  "answers with the model (e.g. to replay a run from its "
                                  "response cache with no server)", flag="--no-endpoint-check")
    progress: bool = option(True, "no progress bar", flag="--no-progress")
    cache: str | None = option(None, "LLM response cache file (default: "
                               "~/.cache/llmdp/responses.sqlite)", metavar="PATH")
    no_cache: bool = option(False, "ask the LLM every time: no response cache")
    llm_timeout: float = option(LLM_TIMEOUT_S, "seconds one LLM request may take, connecting "
                                "and reading included, before it is retried", positive=True,
                                maximum=LLM_MAX_TIMEOUT_S, metavar="S")
    max_tokens: int | None = option(None, "the token limit of every LLM answer (default: each "
                                    "call's own, e.g. 200 for a goal, 4096 for a model that "
                                    "reasons first)", minimum=1, maximum=1_000_000, type=int)
    temperature: float | None = option(None, "sampling temperature of LLM calls (default 0; "
                                       "not sent to a model that refuses it)", minimum=0,
                                       maximum=2, type=float, metavar="T")
    reasoning_effort: str | None = option(None, "reasoning models' effort (default: none sent)",
                                          choices=("none", "minimal", "low", "medium", "high"))
    constrain: str = option("off", "decode goals and LLM belief answers under a grammar from "
                            "the domain (grammar: GBNF for llama.cpp, vLLM), a JSON schema "
                            "(json: response_format), whichever the endpoint honours (auto, "
                            "probed once), or not (off)",
                            choices=("auto", "grammar", "json", "off"))
    price_in: float | None = option(None, "price per million prompt tokens, for the cost line "
                                    "(default: none, no built-in prices)", minimum=0, type=float)
    price_out: float | None = option(None, "price per million completion tokens, reasoning "
                                     "included (default: none)", minimum=0, type=float)
    endpoint_shape: str | None = option(None, "what the endpoint check learned of the model "
                                        "(set by the run, not on the command line)",
                                        hidden=True)
    llm_retries: int = option(5, "retries of an LLM call (rate limits, 5xx, dropped "
                              "connections)", minimum=0, maximum=100, metavar="K")
    resample_every_replan: bool = option(False, "--sampler llm: ask the LLM again at every "
                                         "replan (the paper's behaviour) instead of once per "
                                         "object and episode")
    executor: str = option("local", "local: --workers processes on this machine; ray: one "
                           "actor per CPU of a Ray cluster (needs `pip install 'llmdp[ray]'`)",
                           choices="EXECUTORS")
    ray_address: str | None = option(None, "--executor ray: the cluster to join (host:port, "
                                     "ray://host:port, auto, or local for a new instance; "
                                     "default $RAY_ADDRESS, else a running local cluster, else "
                                     "a new one)", metavar="ADDR")
    fast_engine: bool = option(True, "run the game engine as shipped, without llmdp's memoised "
                               "internals (same results, slower)", flag="--no-fast-engine")
    label: str | None = option(None, "this run's row name in tables and reports (default: "
                               "built from the configuration, e.g. 'LLM-DP (offline, prior, "
                               "expected, n=3)')", metavar="NAME")

    def __post_init__(self) -> None:
        """Check every value's range (from Python as from the command line: `RunConfig(n=0)`
        must not fail later in the planner pool), then fill what depends on the environment
        and the endpoint (`resolved_fields`)."""
        for f in fields(self):
            _check_range(f, getattr(self, f.name))
        for name, value in resolved_fields(self).items():
            object.__setattr__(self, name, value)

    def public(self) -> dict:
        """The fields as they may be stored and shown: --base-url without credentials."""
        data = asdict(self)
        data["base_url"] = public_url(self.base_url)
        return scrub(data)

    def identity(self) -> dict:
        """The fields two runs must share for one to resume the other."""
        return {k: v for k, v in self.public().items() if k not in NOT_IDENTITY}

    def to_json(self) -> str:
        return json.dumps(self.public(), indent=1, sort_keys=True) + "\n"

    @classmethod
    def from_file(cls, path: Path) -> RunConfig:
        """The configuration of a run folder's config.json (ConfigError if it is damaged)."""
        data = read_config(path)
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in known})

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> RunConfig:
        """Check every option and resolve the configuration (ConfigError naming the fix)."""
        values = {f.name: getattr(args, f.name) for f in fields(cls) if hasattr(args, f.name)}
        for f in fields(cls):  # "" defaults are resolved later; argparse leaves them None
            if f.default == "" and values.get(f.name, "") is None:
                values[f.name] = ""
        for f in fields(cls):
            if f.name in values:
                _check_range(f, values[f.name])
        config = cls(**values)
        check_combinations(config)
        return config


# Fields that do not change what a run computes: a resumed run may differ in these.
# The LLM cache and its patience only change how answers are fetched, not which ones.
NOT_IDENTITY = {"out", "limit", "first", "workers", "data", "retry_errors", "progress",
                "max_consecutive_errors", "endpoint_check",  # when to stop, not what to compute
                "cache", "no_cache", "llm_timeout", "llm_retries",
                "executor", "ray_address",  # where episodes run, not what they compute
                "fast_engine",  # the memoised engine gives the same text, only sooner
                "price_in", "price_out",  # what tokens cost, not which tokens
                "endpoint_shape",  # learned anew by each run's endpoint check
                "label"}  # the row name in tables and reports


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def _check_range(f: Any, value: Any) -> None:
    meta = f.metadata
    flag = meta.get("flag", _flag(f.name))
    if value is None or isinstance(value, bool):
        return
    bounded = "minimum" in meta or "maximum" in meta or meta.get("positive")
    if bounded and not isinstance(value, int | float):
        raise ConfigError(f"{flag} must be a number (got {value!r})")
    if isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"{flag} must be a finite number (got {value})")
    if "minimum" in meta and value < meta["minimum"]:
        least = "0 or more" if meta["minimum"] == 0 else f"at least {meta['minimum']}"
        raise ConfigError(f"{flag} must be {least} (got {value})")
    if meta.get("positive") and value <= 0:
        raise ConfigError(f"{flag} must be positive (got {value})")
    if "maximum" in meta and value > meta["maximum"]:
        raise ConfigError(f"{flag} must be at most {meta['maximum']:g} (got {value:g})")


def check_values(values: dict[str, Any]) -> None:
    """Check options that do not go through `RunConfig.from_args` (play's) against their
    fields' ranges; ConfigError naming the flag and the range."""
    by_name = {f.name: f for f in fields(RunConfig)}
    for name, value in values.items():
        _check_range(by_name[name], value)


def add_run_options(parser: argparse.ArgumentParser, names: Iterable[str] | None = None) -> None:
    """Argparse options for the `RunConfig` fields ``names`` (default: all), from their
    metadata; every default is the field's own, and `--help` shows it."""
    wanted = set(names) if names is not None else None
    for f in fields(RunConfig):
        if (wanted is not None and f.name not in wanted) or f.metadata.get("hidden"):
            continue
        meta = dict(f.metadata)
        kwargs: dict[str, Any] = {"dest": f.name, "help": re.sub(
            r"\{(\w+)\}", lambda m: registry.environment_facts(m[1]), meta["help"])}
        default = f.default if f.default is not MISSING else None
        if isinstance(default, bool):
            flag = meta.get("flag", _flag(f.name))
            kwargs["action"] = "store_false" if default else "store_true"
        else:
            flag = _flag(f.name)
            kwargs["default"] = None if default == "" else default
            kwargs["type"] = meta.get("type") or (type(default) if isinstance(default, int | float)
                                                  else str)
            if isinstance(meta.get("choices"), tuple):
                kwargs["choices"] = meta["choices"]
            elif "choices" in meta:
                kwargs["choices"] = getattr(registry, meta["choices"]).names()
            if "metavar" in meta:
                kwargs["metavar"] = meta["metavar"]
        parser.add_argument(flag, **kwargs)


def check_selection(limit: int | None, first: int | None) -> None:
    """--limit and --first choose games two ways; only one may be given."""
    if limit is not None and first is not None:
        raise ConfigError("--limit K (spread over the task types) and --first K (the first by "
                          "name) choose games two ways: pass one of them")


def check_combinations(config: RunConfig) -> None:
    """Options that contradict each other, or need something that is not there."""
    if config.ray_address is not None and config.executor != "ray":
        raise ConfigError("--ray-address only applies to --executor ray: add --executor ray "
                          "or drop --ray-address")
    if config.ray_address is not None and not config.ray_address.strip():
        raise ConfigError("--ray-address is empty: pass host:port, ray://host:port, auto or "
                          "local, or leave it out")
    check_selection(config.limit, config.first)
    if config.cache is not None and config.no_cache:
        raise ConfigError("--cache PATH and --no-cache contradict each other: pass one of them")
    if config.resample_every_replan and config.sampler != "llm":
        raise ConfigError("--resample-every-replan only applies to --sampler llm "
                          f"(got --sampler {config.sampler})")
    needs = part_needs(config)
    llm_agent = LLM in needs["agent"]  # an agent that is an LLM has no offline mode
    if llm_agent and (config.language == "offline" or not endpoint_configured(config)):
        raise ConfigError(f"--agent {config.agent} is LLM-only: it has no offline mode; "
                          "configure an endpoint (OPENAI_BASE_URL / OPENAI_API_KEY, --base-url)")
    if any(LLM in need for need in needs.values()) and not endpoint_configured(config):
        from llmdp.llm.factory import NO_ENDPOINT

        raise ConfigError(NO_ENDPOINT)  # here, not in worker processes that would just die


def selection_suffix(limit: int | None, first: int | None) -> str:
    """The default run folder's mark of a selection ("-limit12", "-first5"; "" for every
    game): a smaller eval never resumes, and so rewrites, the full run's folder."""
    return f"-limit{limit}" if limit else f"-first{first}" if first else ""


def resolved_fields(config: RunConfig) -> dict[str, Any]:
    """What an unset field means: the environment's split and step limit, the LLM language
    when an endpoint is configured (else offline), and a run folder named after the rest."""
    environment = registry.ENVIRONMENTS.get(config.env)
    split = config.split or environment.default_split
    language = config.language or ("llm" if endpoint_configured(config) else "offline")
    name = (f"react-{config.model or 'model'}" if config.agent == "react"
            else f"{language}-{config.sampler}-{config.selector}-n{config.n}")
    if config.resample_every_replan:
        name += "-every"
    name += selection_suffix(config.limit, config.first)
    prefix = environment.run_name_prefix
    prefix = f"{config.env}-" if prefix is None else prefix
    return {
        "split": split,
        "language": language,
        "out": config.out or f"runs/{prefix}{split}-{name}-s{config.seed}",
        "label": config.label.strip() if config.label and config.label.strip() else None,
        "step_limit": config.step_limit or environment.default_step_limit,
    }


MAX_CONFIG_BYTES = 1 << 20  # a run's config.json is under 1 KB
_JSON_TYPES: dict[str, tuple[type, ...]] = {"str": (str,), "int": (int,),
                                            "float": (int, float), "bool": (bool,)}


def _fits(f: Any, value: Any) -> bool:
    """Whether a config.json value has its RunConfig field's type (finite, for numbers)."""
    names = [name.strip() for name in str(f.type).split("|")]
    if value is None:
        return "None" in names
    if isinstance(value, bool):
        return "bool" in names
    if isinstance(value, float) and not math.isfinite(value):
        return False
    return any(isinstance(value, _JSON_TYPES.get(name, ())) for name in names)


def read_config(path: Path) -> dict:
    """A run folder's config.json as a dict whose RunConfig fields have their types, or a
    ConfigError naming the damage (a folder, not UTF-8, not JSON, not an object, a bad field)."""
    fix = "restore it, delete it, or choose another --out"
    if path.is_dir():
        raise ConfigError(f"{path} is a folder, not a run's config file: {fix}")
    try:  # never through a link, only a regular file, of a bounded size
        raw = read_plain_file(path, MAX_CONFIG_BYTES, fix=fix)
        if raw is None:
            raise ConfigError(f"{path} does not exist: {fix}")
        data = json.loads(raw.decode("utf-8"))
    except UnsafeFileError as exc:
        raise ConfigError(str(exc)) from None
    except UnicodeDecodeError:
        raise ConfigError(f"{path} is not UTF-8 text: {fix}") from None
    except (ValueError, RecursionError) as exc:
        raise ConfigError(f"{path} is not valid JSON ({exc}): {fix}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path} holds {type(data).__name__ if data is not None else 'null'}, "
                          f"not a JSON object: {fix}")
    for f in fields(RunConfig):
        if f.name in data and not _fits(f, data[f.name]):
            shown = json.dumps(data[f.name], default=str)[:40]
            raise ConfigError(f"{path}: {f.name} is {shown}, not a value of type {f.type}: {fix}")
    if "base_url" in data:
        data["base_url"] = public_url(data["base_url"])
    return scrub(data)


def check_resume(config: RunConfig, out: Path) -> None:
    """Refuse to mix two configurations in one results file; say how to proceed."""
    path = out / "config.json"
    if not path.exists() and not path.is_symlink():
        return
    try:
        previous = RunConfig.from_file(path)
    except ConfigError:
        raise
    except (LLMDPError, TypeError, ValueError) as exc:
        raise ConfigError(
            f"{path} describes no run this llmdp can resume ({exc}): remove it or choose "
            "another --out"
        ) from None
    old, new = previous.identity(), config.identity()
    changed = sorted(k for k in new if old.get(k) != new[k])
    if changed:
        detail = ", ".join(f"{k}: {old.get(k)!r} -> {new[k]!r}" for k in changed)
        raise ConfigError(
            f"{out} holds a run with another configuration ({detail}): "
            "choose another --out, or repeat the original options to resume it"
        )


@functools.cache
def __getattr__(name: str) -> Any:
    """`DEFAULTS`, the defaults resolved (the default environment's split and the like), made
    when first asked for: importing this module looks nothing up."""
    if name == "DEFAULTS":
        return RunConfig(out="runs/default")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
