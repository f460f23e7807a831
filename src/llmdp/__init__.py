"""llmdp: the LLM Dynamic Planner (Dagan, Keller, Lascarides 2023) as a library and a command.

The Python API in a few names (imported on first use, so ``import llmdp`` stays cheap)::

    import llmdp

    config = llmdp.RunConfig(split="valid_train", sampler="random", selector="shortest")
    environment = llmdp.environment(config.env)
    game = environment.list_games(config.split)[0]
    with llmdp.build_agent(config) as agent:
        result, trace = llmdp.play_episode(agent, environment, game, config)
    print(result.success, result.steps, result.error)

    summary = llmdp.evaluate(config)  # `llmdp eval` in-process: the typed summary.json
"""

from __future__ import annotations

from importlib import metadata
from typing import TYPE_CHECKING, Any

try:
    __version__ = metadata.version("llmdp")
except metadata.PackageNotFoundError:  # pragma: no cover - run from a source tree
    __version__ = "0+unknown"

if TYPE_CHECKING:
    from llmdp.envs.contract import Environment

_LAZY = {
    "RunConfig": "llmdp.config",
    "build_agent": "llmdp.build",
    "play_episode": "llmdp.run.play_episode",
    "Episode": "llmdp.episode",
    "EpisodeResult": "llmdp.run.records",
    "evaluate": "llmdp.run.api",
    "Summary": "llmdp.run.summary_types",
}

__all__ = ["__version__", "environment", *_LAZY]


def environment(name: str | None = None) -> Environment:
    """The environment registered under ``name`` (`llmdp.registry.ENVIRONMENTS`; default:
    the default one, `llmdp.registry.DEFAULT_ENVIRONMENT`)."""
    from llmdp.registry import DEFAULT_ENVIRONMENT, ENVIRONMENTS

    return ENVIRONMENTS.get(name or DEFAULT_ENVIRONMENT)


def __dir__() -> list[str]:
    """The public names (the lazy ones too), not this module's imports."""
    return sorted(__all__)


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'llmdp' has no attribute {name!r}")
