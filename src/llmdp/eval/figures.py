"""The paper's figures from run folders: success and episode length per task type, mean ± sd.

Runs whose config.json differ only by seed (and output folder) form one row; every figure is
computed per run first and then averaged, so the sd is the spread across seeds, not across
episodes. The task columns are the environment's (`Environment.task_types`).
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from llmdp.errors import LLMDPError
from llmdp.eval.records import EpisodeResult, scan

OVERALL = "overall"
# Config keys that do not change what a run measures; runs differing only in these share a row
# (`limit` is not among them: runs over different games are not averaged).
NOT_GROUPING = ("seed", "out", "data", "workers", "retry_errors", "progress")


def _with_defaults(config: dict) -> dict:
    """The config with RunConfig's defaults for fields an older run did not record yet, without
    the fields that never change what a run computes (so old and new runs still group)."""
    from dataclasses import asdict

    from llmdp.config import NOT_IDENTITY, RunConfig

    merged = {**asdict(RunConfig(out="")), **config}
    kept = {k: v for k, v in merged.items() if k not in NOT_GROUPING and k not in NOT_IDENTITY}
    if merged.get("label"):  # a named run is its own row, under its name
        kept["label"] = merged["label"]
    return kept
RESULTS_FILE = "results.jsonl"
CONFIG_FILE = "config.json"


class ReportError(LLMDPError):
    """A run folder to report on is missing, empty or unreadable."""


@dataclass(frozen=True)
class Stat:
    """Mean and sample sd of one figure over seeds; sd is None with fewer than two seeds."""

    mean: float | None
    sd: float | None
    values: tuple[float, ...] = ()

    @classmethod
    def of(cls, values: Iterable[float | None]) -> Stat:
        present = tuple(float(v) for v in values if v is not None)
        if not present:
            return cls(None, None, ())
        sd = statistics.stdev(present) if len(present) > 1 else None
        return cls(statistics.fmean(present), sd, present)


@dataclass(frozen=True)
class Run:
    """One run folder as read from disk (or one in-memory run for `print_table`)."""

    path: Path | None
    config: dict
    results: tuple[EpisodeResult, ...]
    skipped: int = 0  # damaged or duplicate lines of its results.jsonl, left out

    @property
    def seed(self) -> int | None:
        if "seed" in self.config:
            return self.config["seed"]
        seeds = {r.seed for r in self.results}
        return seeds.pop() if len(seeds) == 1 else None

    @property
    def name(self) -> str:
        return self.path.name if self.path is not None else "this run"


@dataclass(frozen=True)
class RunFigures:
    """The paper's figures for one run (one seed)."""

    run: Run
    episodes: dict[str, int]
    won: dict[str, int]
    success: dict[str, float | None]
    steps: dict[str, float | None]  # mean steps over won episodes
    tokens: int
    tokens_per_episode: float | None
    errors: int

    @classmethod
    def of(cls, run: Run, task_types: Sequence[str]) -> RunFigures:
        results = run.results
        by_type = {column: [r for r in results if r.task_type == column] for column in task_types}
        by_type[OVERALL] = list(results)
        episodes = {c: len(rs) for c, rs in by_type.items()}
        won = {c: sum(r.success for r in rs) for c, rs in by_type.items()}
        success = {c: (won[c] / episodes[c] if episodes[c] else None) for c in by_type}
        steps = {
            c: (statistics.fmean(r.steps for r in rs if r.success) if won[c] else None)
            for c, rs in by_type.items()
        }
        tokens = sum(r.llm_tokens for r in results)
        return cls(
            run=run,
            episodes=episodes,
            won=won,
            success=success,
            steps=steps,
            tokens=tokens,
            tokens_per_episode=tokens / len(results) if results else None,
            errors=sum(r.error is not None for r in results),
        )


@dataclass(frozen=True)
class Row:
    """One table row: the runs of one configuration, averaged over their seeds."""

    label: str
    config: dict
    runs: tuple[RunFigures, ...]
    success: dict[str, Stat] = field(default_factory=dict)
    steps: dict[str, Stat] = field(default_factory=dict)
    tokens: Stat = Stat(None, None)
    tokens_per_episode: Stat = Stat(None, None)
    errors: Stat = Stat(None, None)
    episodes: Stat = Stat(None, None)

    @classmethod
    def of(cls, label: str, config: dict, runs: Sequence[RunFigures],
           columns: Sequence[str]) -> Row:
        return cls(
            label=label,
            config=config,
            runs=tuple(runs),
            success={c: Stat.of(f.success[c] for f in runs) for c in columns},
            steps={c: Stat.of(f.steps[c] for f in runs) for c in columns},
            tokens=Stat.of(f.tokens for f in runs),
            tokens_per_episode=Stat.of(f.tokens_per_episode for f in runs),
            errors=Stat.of(f.errors for f in runs),
            episodes=Stat.of(f.episodes[OVERALL] for f in runs),
        )

    @property
    def errors_total(self) -> int:
        return sum(f.errors for f in self.runs)

    @property
    def seeds(self) -> tuple[int | None, ...]:
        return tuple(f.run.seed for f in self.runs)

    @property
    def seed_note(self) -> str:
        """Which seeds the mean is over: "seed 1" or "seeds 1, 2, 3"."""
        seeds = [str(s) if s is not None else "?" for s in self.seeds]
        return f"seed {seeds[0]}" if len(seeds) == 1 else f"seeds {', '.join(seeds)}"


@dataclass(frozen=True)
class Summary:
    """The rows to compare, in the order their first run was given, and the task columns."""

    rows: tuple[Row, ...]
    task_types: tuple[str, ...] = ()

    @property
    def columns(self) -> tuple[str, ...]:
        """The task types, then "overall"."""
        return (*self.task_types, OVERALL)

    @property
    def splits(self) -> tuple[str, ...]:
        found = {str(r.config["split"]) for r in self.rows if r.config.get("split")}
        return tuple(sorted(found))


# ---------------------------------------------------------------- reading and grouping


def load_run(path: Path) -> Run:
    """Read one run folder (or its results.jsonl), with an error that names what is missing."""
    path = Path(path)
    if path.is_file() and path.name == RESULTS_FILE:
        path = path.parent
    if not path.exists():
        raise ReportError(
            f"run folder {path} does not exist: pass folders written by `llmdp eval --out DIR`"
        )
    if not path.is_dir():
        raise ReportError(f"{path} is not a run folder: pass one written by `llmdp eval --out`")
    results_file = path / RESULTS_FILE
    if not results_file.exists():
        raise ReportError(
            f"run folder {path} has no {RESULTS_FILE}: is it a run folder? "
            f"(`llmdp eval --out {path}` writes one line there per finished episode)"
        )
    try:
        found = scan(results_file)
    except LLMDPError as exc:
        raise ReportError(str(exc)) from None
    results = found.results
    if not results:
        raise ReportError(
            f"{results_file} holds no finished episode yet: let `llmdp eval --out {path}` "
            "finish at least one game, or leave this folder out"
        )
    config: dict = {}
    config_file = path / CONFIG_FILE
    if config_file.exists() or config_file.is_symlink():
        from llmdp.config import read_config

        try:
            config = read_config(config_file)
        except LLMDPError as exc:
            raise ReportError(f"{exc} (without it the run is reported under its folder "
                              "name)") from None
    return Run(path, config, tuple(results), found.dropped)


def group_key(run: Run) -> str:
    """Runs with equal keys differ only by seed or output folder."""
    if not run.config:  # nothing says what it is: it stands alone
        return f"path:{run.path}"
    return json.dumps(_with_defaults(run.config), sort_keys=True, default=str)


def summarize(runs: Sequence[Path]) -> Summary:
    """Read run folders and group those that differ only by seed into rows of mean ± sd."""
    if not runs:
        raise ReportError("no run folder given: pass one or more folders written by `llmdp eval`")
    loaded: list[Run] = []
    seen: set[Path] = set()
    for path in runs:
        run = load_run(Path(path))
        key = run.path.resolve() if run.path else None
        if key in seen:
            continue
        seen.add(key)
        loaded.append(run)
    return summarize_runs(loaded)


def task_types_of(runs: Sequence[Run]) -> tuple[str, ...]:
    """The task columns: each run's environment's, in its order (then any other type seen)."""
    from llmdp.registry import ENVIRONMENTS

    columns: dict[str, None] = {}
    for run in runs:
        env = str(run.config.get("env") or "alfworld")
        if env in ENVIRONMENTS:
            columns.update(dict.fromkeys(ENVIRONMENTS.get(env).task_types))
    seen = sorted({r.task_type for run in runs for r in run.results} - set(columns))
    return (*columns, *seen)


def summarize_runs(runs: Sequence[Run]) -> Summary:
    """Group already loaded runs into rows (used by `summarize` and `print_table`)."""
    task_types = task_types_of(runs)
    columns = (*task_types, OVERALL)
    groups: dict[str, list[Run]] = {}
    for run in runs:
        groups.setdefault(group_key(run), []).append(run)
    members = list(groups.values())
    configs = [_shared_config(group) for group in members]
    labels = _labels(configs, [group[0] for group in members])
    rows = []
    for label, config, group in zip(labels, configs, members, strict=True):
        ordered = sorted(group, key=lambda r: (r.seed is None, r.seed if r.seed is not None else 0))
        rows.append(Row.of(label, config, [RunFigures.of(run, task_types) for run in ordered],
                           columns))
    return Summary(tuple(rows), task_types)


def _shared_config(group: Sequence[Run]) -> dict:
    return _with_defaults(group[0].config)


# ---------------------------------------------------------------- row labels


def config_label(config: dict, fallback: str = "run") -> str:
    """A short name for a configuration: "LLM-DP (offline, random, n=3)", "ReAct (gpt-4o)"."""
    if not config:
        return fallback
    if config.get("label"):
        return str(config["label"])
    agent = str(config.get("agent", "llmdp"))
    if agent == "react":
        return f"ReAct ({config['model']})" if config.get("model") else "ReAct"
    parts: list[str] = []
    language = config.get("language")
    if language == "llm":
        parts.append(str(config.get("model") or "llm"))
    elif language:
        parts.append(str(language))
    if config.get("sampler"):
        parts.append(str(config["sampler"]))
    if config.get("selector") and config["selector"] != "shortest":
        parts.append(str(config["selector"]))
    if config.get("n") is not None:
        parts.append(f"n={config['n']}")
    if config.get("fallback") is False:
        parts.append("no fallback")
    name = "LLM-DP" if agent == "llmdp" else agent
    return f"{name} ({', '.join(parts)})" if parts else name


def _labels(configs: Sequence[dict], firsts: Sequence[Run]) -> list[str]:
    """Config labels, with the keys that tell apart rows that would share a label appended."""
    labels = [config_label(c, fallback=run.name) for c, run in zip(configs, firsts, strict=True)]
    result = list(labels)
    for label in set(labels):
        same = [i for i, other in enumerate(labels) if other == label]
        if len(same) < 2:
            continue
        keys = sorted({k for i in same for k in configs[i]})
        differing = [k for k in keys if len({_text(configs[i].get(k)) for i in same}) > 1]
        for i in same:
            extra = "; ".join(f"{k}={_text(configs[i].get(k))}" for k in differing)
            result[i] = f"{label} [{extra}]" if extra else f"{label} [{firsts[i].name}]"
    return result


def _text(value: object) -> str:
    return value if isinstance(value, str) else json.dumps(value, sort_keys=True, default=str)


