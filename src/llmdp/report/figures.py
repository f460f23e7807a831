"""The paper's figures from run folders: success and episode length per task type, mean ± sd.

Runs whose config.json differ only by seed (and output folder) and that played the same games
form one row; every figure is computed per run first and then averaged, so the sd is the spread
across seeds, not across episodes. Runs of one configuration over different games (a 12-game and
a 25-game run) are separate rows with a warning, and a run over part of its split says so
("12/134 games"). The task columns are the environment's (`Environment.task_types`), and its
column groups (`task_groups`) have figures too: the mean over their task types.
"""

from __future__ import annotations

import json
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from llmdp.errors import LLMDPError, ReportError
from llmdp.printable import printable
from llmdp.report import task_groups as tg
from llmdp.report.labels import config_label, unique_labels
from llmdp.run.records import EpisodeResult
from llmdp.run.run_folder import RunFolder

__all__ = ["OVERALL", "ReportError", "Row", "Run", "RunFigures", "Stat", "Summary",
           "config_label", "group_key", "load_run", "summarize", "summarize_runs"]

OVERALL = "overall"
# Config keys that do not change what a run measures; runs differing only in these share a row
# when they played the same games (`group_key`: the game set is part of the key).
NOT_GROUPING = ("seed", "out", "data", "workers", "retry_errors", "progress")


def with_defaults(config: dict) -> dict:
    """The config with RunConfig's defaults for fields an older run did not record yet, without
    the fields that never change what a run computes (so old and new runs still group)."""
    from dataclasses import asdict

    from llmdp.config import NOT_IDENTITY, RunConfig

    merged = {**asdict(RunConfig(out="")), **config}
    kept = {k: v for k, v in merged.items() if k not in NOT_GROUPING and k not in NOT_IDENTITY}
    if merged.get("label"):  # a named run is its own row, under its name
        kept["label"] = merged["label"]
    return kept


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
    summary: dict = field(default_factory=dict)  # its summary.json ({} for none)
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

    @property
    def games(self) -> frozenset[str]:
        return frozenset(r.game for r in self.results)

    @property
    def split_games(self) -> int | None:
        """How many games its split has, as its summary.json says; None without one (a report
        reads the run folder only: it never lists, let alone makes, the split's games)."""
        games = self.summary.get("games")
        total = games.get("split") if isinstance(games, dict) else None
        if isinstance(total, int) and not isinstance(total, bool) and total > 0:
            return total
        return None

    @property
    def coverage(self) -> str | None:
        """"12/134 games" for a run over part of its split; None for a whole one."""
        played, total = len(self.games), self.split_games
        if total is None:
            limited = self.config.get("limit") or self.config.get("first")
            return f"{played} game{'s' * (played != 1)}" if limited else None
        return f"{played}/{total} games" if played < total else None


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
    score: dict[str, float | None] = field(default_factory=dict)  # mean final game score

    @classmethod
    def of(cls, run: Run, task_types: Sequence[str], groups: tg.Groups = ()) -> RunFigures:
        """The figures per task type and overall, and per group of ``groups`` (the mean over
        its task types, `task_groups`)."""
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
        scored = {c: [r.score for r in rs if r.score is not None] for c, rs in by_type.items()}
        score = {c: (statistics.fmean(v) if v else None) for c, v in scored.items()}  # type: ignore[arg-type]
        if groups:
            episodes, won = (tg.with_groups(d, tg.group_sums(d, groups)) for d in (episodes, won))
            success, steps, score = (tg.with_groups(d, tg.group_means(d, groups))
                                     for d in (success, steps, score))
        tokens = sum(r.llm_tokens for r in results)
        return cls(
            run=run,
            episodes=episodes,
            won=won,
            success=success,
            steps=steps,
            score=score,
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
    score: dict[str, Stat] = field(default_factory=dict)
    tokens: Stat = Stat(None, None)
    tokens_per_episode: Stat = Stat(None, None)
    errors: Stat = Stat(None, None)
    episodes: Stat = Stat(None, None)
    games_in_label: bool = False  # "[games=12/134]" tells it from a row of the same config

    @classmethod
    def of(cls, label: str, config: dict, runs: Sequence[RunFigures],
           columns: Sequence[str], games_in_label: bool = False) -> Row:
        return cls(
            label=label,
            config=config,
            runs=tuple(runs),
            games_in_label=games_in_label,
            success={c: Stat.of(f.success[c] for f in runs) for c in columns},
            steps={c: Stat.of(f.steps[c] for f in runs) for c in columns},
            score={c: Stat.of(f.score[c] for f in runs) for c in columns},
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
    def coverage(self) -> str | None:
        """"12/134 games" when the row's runs played part of their split (they share games)."""
        return self.runs[0].run.coverage if self.runs else None

    @property
    def seed_note(self) -> str:
        """Which seeds the mean is over and, for part of a split, how much of it:
        "seed 1", "seeds 1, 2, 3 · 12/134 games"."""
        seeds = [str(s) if s is not None else "?" for s in self.seeds]
        note = f"seed {seeds[0]}" if len(seeds) == 1 else f"seeds {', '.join(seeds)}"
        return f"{note} · {self.coverage}" if self.coverage and not self.games_in_label else note


@dataclass(frozen=True)
class Summary:
    """The rows to compare, in the order their first run was given, and the task columns."""

    rows: tuple[Row, ...]
    task_types: tuple[str, ...] = ()
    warnings: tuple[str, ...] = ()  # e.g. runs of one configuration over different games
    groups: tg.Groups = ()  # the environments' column groups, with their shown task types

    @property
    def columns(self) -> tuple[str, ...]:
        """The task types, then "overall"."""
        return (*self.task_types, OVERALL)

    @property
    def group_columns(self) -> tuple[str, ...]:
        """The groups, then "overall" (without groups: `columns`)."""
        return (*(label for label, _ in self.groups), OVERALL) if self.groups else self.columns

    @property
    def scored(self) -> bool:
        """Whether any episode reports a game score (then the tables have a score table)."""
        return any(r.score is not None for row in self.rows for f in row.runs
                   for r in f.run.results)

    @property
    def splits(self) -> tuple[str, ...]:
        found = {str(r.config["split"]) for r in self.rows if r.config.get("split")}
        return tuple(sorted(found))

    @property
    def envs(self) -> tuple[str, ...]:
        """The environments the rows' runs played (runs from before --env: the default)."""
        from llmdp.registry import DEFAULT_ENVIRONMENT

        return tuple(sorted({str(r.config.get("env") or DEFAULT_ENVIRONMENT)
                             for r in self.rows}))


# ---------------------------------------------------------------- reading and grouping


def load_run(path: Path) -> Run:
    """Read one run folder (or its results.jsonl), with an error that names what is missing."""
    folder = RunFolder.holding(path)
    path, results_file = folder.path, folder.results
    if not path.exists():
        raise ReportError(
            f"run folder {path} does not exist: pass folders written by `llmdp eval --out DIR`"
        )
    if not path.is_dir():
        raise ReportError(f"{path} is not a run folder: pass one written by `llmdp eval --out`")
    if not results_file.exists():
        raise ReportError(
            f"run folder {path} has no {results_file.name}: is it a run folder? "
            f"(`llmdp eval --out {path}` writes one line there per finished episode)"
        )
    try:
        found = folder.scan()
    except LLMDPError as exc:
        raise ReportError(str(exc)) from None
    results = found.results
    if not results and found.damaged:
        raise ReportError(
            f"{results_file} holds no readable episode ({found.damaged} damaged line"
            f"{'s' * (found.damaged != 1)}: not JSON, a field of the wrong type or a number out "
            f"of range): `llmdp eval --out {path}` drops them and plays those games again, or "
            "leave this folder out"
        )
    if not results:
        raise ReportError(
            f"{results_file} holds no finished episode yet: let `llmdp eval --out {path}` "
            "finish at least one game, or leave this folder out"
        )
    try:
        config = folder.read_config()
    except LLMDPError as exc:
        raise ReportError(f"{exc} (without it the run is reported under its folder "
                          "name)") from None
    return Run(path, config, tuple(results), folder.read_summary(), found.dropped)


def config_key(run: Run) -> str:
    """Runs with equal keys differ only by seed or output folder."""
    if not run.config:  # nothing says what it is: it stands alone
        return f"path:{run.path}"
    return json.dumps(with_defaults(run.config), sort_keys=True, default=str)


def group_key(run: Run) -> str:
    """Runs with equal keys differ only by seed or output folder, and played the same games:
    the seeds of one row."""
    from llmdp.run.provenance import games_hash

    return f"{config_key(run)}|{games_hash(run.games)}"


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


def summarize_runs(runs: Sequence[Run]) -> Summary:
    """Group already loaded runs into rows (used by `summarize` and `print_table`)."""
    task_types = tg.task_types_of(runs)
    column_groups = tg.task_groups_of(runs, task_types)
    columns = (*task_types, *(label for label, _ in column_groups), OVERALL)
    groups: dict[str, list[Run]] = {}
    for run in runs:
        groups.setdefault(group_key(run), []).append(run)
    repeated: list[str] = []
    for key, group in groups.items():
        groups[key], said = _once_per_seed(group)
        repeated += said
    members = list(groups.values())
    configs = [with_defaults(group[0].config) for group in members]
    keys = [config_key(group[0]) for group in members]
    split = [k for k in dict.fromkeys(keys) if keys.count(k) > 1]  # one config, other games
    labels = unique_labels(
        [{**c, "games": _games_text(g[0])} if k in split else c
         for c, g, k in zip(configs, members, keys, strict=True)],
        [group[0].name for group in members])
    rows = []
    for label, config, group, key in zip(labels, configs, members, keys, strict=True):
        ordered = sorted(group, key=lambda r: (r.seed is None, r.seed if r.seed is not None else 0))
        rows.append(Row.of(label, config,
                           [RunFigures.of(run, task_types, column_groups) for run in ordered],
                           columns, games_in_label=key in split))
    warnings = tuple(_games_warning([g for g, k in zip(members, keys, strict=True) if k == key])
                     for key in split)
    said = (*repeated, *warnings)  # they name folders: someone's text, like the labels
    return Summary(tuple(rows), task_types, tuple(printable(w, lines=False) for w in said),
                   column_groups)


def _once_per_seed(group: list[Run]) -> tuple[list[Run], list[str]]:
    """The runs of one row, one per seed, and a warning for each run left out.

    Two runs of one configuration with one seed over the same games are one experiment twice
    (a copied folder, or a rerun): averaging them would report a spread over seeds that were
    never varied, so the first given is counted and the warning names both folders."""
    kept: dict[int, Run] = {}
    out, said = [], []
    for run in group:
        seed = run.seed
        if seed is None or seed not in kept:
            out.append(run)
            if seed is not None:
                kept[seed] = run
            continue
        first = kept[seed]
        said.append(f"{first.path or first.name} and {run.path or run.name} are one "
                    f"configuration with one seed ({seed}) over the same games: counted once "
                    f"(the first); for another seed run `llmdp eval --seed N`")
    return out, said


def _games_text(run: Run) -> str:
    total = run.split_games
    return f"{len(run.games)}/{total}" if total else str(len(run.games))


def _games_warning(groups: Sequence[Sequence[Run]]) -> str:
    first = groups[0][0]
    label = config_label(with_defaults(first.config), fallback=first.name)
    parts = [f"{', '.join(r.name for r in group)} ({_games_text(group[0])} games)"
             for group in groups]
    return (f"{label}: runs of one configuration played different games, so they are separate "
            f"rows, not seeds of one: {'; '.join(parts)}")
