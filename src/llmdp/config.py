"""One typed run configuration, built from the command line and written to runs/NAME/config.json."""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from llmdp.errors import ConfigError

# Fields that do not change what a run computes: a resumed run may differ in these.
# The LLM cache and its patience only change how answers are fetched, not which ones.
NOT_IDENTITY = {"out", "limit", "workers", "data", "retry_errors", "progress",
                "cache", "no_cache", "llm_timeout", "llm_retries",
                "executor", "ray_address",  # where episodes run, not what they compute
                "fast_engine",  # the memoised TextWorld gives the same text, only sooner
                "label"}  # the row name in tables and reports


@dataclass(frozen=True)
class RunConfig:
    """Everything that decides what an evaluation computes (secrets are never part of it)."""

    out: str
    split: str = "valid_unseen"
    data: str | None = None
    agent: str = "llmdp"
    language: str = "offline"
    model: str | None = None
    base_url: str | None = None
    sampler: str = "prior"
    selector: str = "expected"
    n: int = 3
    seed: int = 1
    fallback: bool = True
    step_limit: int = 50
    planner: str = "bfsf"
    planner_timeout: float = 10.0
    limit: int | None = None
    workers: int = 1
    react_show_admissible: bool = False
    react_max_context: int = 16384
    retry_errors: bool = False
    progress: bool = True
    cache: str | None = None
    no_cache: bool = False
    llm_timeout: float = 60.0
    llm_retries: int = 5
    resample_every_replan: bool = False
    executor: str = "local"  # local (processes on this machine) or ray (a Ray cluster)
    ray_address: str | None = None
    fast_engine: bool = True  # memoised TextWorld internals (envs.textgen_cache, translate_cache)
    label: str | None = None  # row name in tables and reports (default: from the configuration)

    def identity(self) -> dict:
        """The fields two runs must share for one to resume the other."""
        return {k: v for k, v in asdict(self).items() if k not in NOT_IDENTITY}

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1, sort_keys=True) + "\n"

    @classmethod
    def from_file(cls, path: Path) -> RunConfig:
        data = json.loads(path.read_text(encoding="utf-8"))
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in known})


def check_resume(config: RunConfig, out: Path) -> None:
    """Refuse to mix two configurations in one results file; say how to proceed."""
    path = out / "config.json"
    if not path.exists():
        return
    try:
        previous = RunConfig.from_file(path)
    except (json.JSONDecodeError, TypeError) as exc:
        raise ConfigError(
            f"{path} is unreadable ({exc}): remove it or choose another --out"
        ) from None
    old, new = previous.identity(), config.identity()
    changed = sorted(k for k in new if old.get(k) != new[k])
    if changed:
        detail = ", ".join(f"{k}: {old.get(k)!r} -> {new[k]!r}" for k in changed)
        raise ConfigError(
            f"{out} holds a run with another configuration ({detail}): "
            "choose another --out, or repeat the original options to resume it"
        )
