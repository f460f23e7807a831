"""The paper's Table 1 from run folders: success and episode length per task type, mean ± sd.

Runs whose config.json differ only by seed (and output folder) form one row; every figure is
computed per run first and then averaged, so the sd is the spread across seeds, not across
episodes.
"""

from __future__ import annotations

import csv
import io
import json
import statistics
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from rich.console import Console
from rich.table import Table as RichTable
from rich.text import Text

from llmdp.errors import LLMDPError
from llmdp.eval.records import TASK_TYPES, EpisodeResult, read_results

OVERALL = "overall"
COLUMNS = (*TASK_TYPES, OVERALL)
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
FORMATS = ("rich", "markdown", "csv", "latex")
Format = Literal["rich", "markdown", "csv", "latex"]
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
    def of(cls, run: Run) -> RunFigures:
        results = run.results
        by_type = {column: [r for r in results if r.task_type == column] for column in TASK_TYPES}
        by_type[OVERALL] = list(results)
        episodes = {c: len(rs) for c, rs in by_type.items()}
        won = {c: sum(r.success for r in rs) for c, rs in by_type.items()}
        success = {c: (won[c] / episodes[c] if episodes[c] else None) for c in COLUMNS}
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
    def of(cls, label: str, config: dict, runs: Sequence[RunFigures]) -> Row:
        return cls(
            label=label,
            config=config,
            runs=tuple(runs),
            success={c: Stat.of(f.success[c] for f in runs) for c in COLUMNS},
            steps={c: Stat.of(f.steps[c] for f in runs) for c in COLUMNS},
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
    """The rows to compare, in the order their first run was given."""

    rows: tuple[Row, ...]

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
    results = read_results(results_file)
    if not results:
        raise ReportError(
            f"{results_file} holds no finished episode yet: let `llmdp eval --out {path}` "
            "finish at least one game, or leave this folder out"
        )
    config: dict = {}
    config_file = path / CONFIG_FILE
    if config_file.exists():
        try:
            config = json.loads(config_file.read_text(encoding="utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise ReportError(
                f"{config_file} is not valid JSON ({exc}): restore it or delete it "
                "(the run is then reported under its folder name)"
            ) from None
        if not isinstance(config, dict):
            raise ReportError(f"{config_file} is not a JSON object: restore it or delete it")
    return Run(path, config, tuple(results))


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


def summarize_runs(runs: Sequence[Run]) -> Summary:
    """Group already loaded runs into rows (used by `summarize` and `print_table`)."""
    groups: dict[str, list[Run]] = {}
    for run in runs:
        groups.setdefault(group_key(run), []).append(run)
    members = list(groups.values())
    configs = [_shared_config(group) for group in members]
    labels = _labels(configs, [group[0] for group in members])
    rows = []
    for label, config, group in zip(labels, configs, members, strict=True):
        ordered = sorted(group, key=lambda r: (r.seed is None, r.seed if r.seed is not None else 0))
        rows.append(Row.of(label, config, [RunFigures.of(run) for run in ordered]))
    return Summary(tuple(rows))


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


# ---------------------------------------------------------------- cells and table specs

Cell = tuple[str, str | None]  # (value, sd or None)
BLANK: Cell = ("—", None)


def fmt_tokens(value: float) -> str:
    """Token counts as the paper prints them: 633k, 67k, 9.16M, 4.7k."""
    if value < 1_000:
        return f"{value:.0f}"
    if value < 10_000:
        return f"{value / 1e3:.1f}k"
    if value < 1_000_000:
        return f"{value / 1e3:.0f}k"
    return f"{value / 1e6:.2f}M"


def _cell(stat: Stat, fmt) -> Cell:
    if stat.mean is None:
        return BLANK
    return fmt(stat.mean), (fmt(stat.sd) if stat.sd is not None else None)


def _fraction(value: float) -> str:
    return f"{value:.2f}"


def _count(value: float) -> str:
    return f"{value:.0f}" if float(value).is_integer() else f"{value:.1f}"


@dataclass(frozen=True)
class TableSpec:
    """One of the paper's two tables, already formatted, for every renderer to lay out."""

    title: str
    header: tuple[str, ...]
    labels: tuple[str, ...]
    notes: tuple[str, ...]  # per row: which seeds
    cells: tuple[tuple[Cell, ...], ...]
    caption: str


def paper_tables(summary: Summary) -> tuple[TableSpec, TableSpec]:
    """The accuracy table (with tokens and error counts) and the episode-length table."""
    labels = tuple(row.label for row in summary.rows)
    notes = tuple(row.seed_note for row in summary.rows)
    accuracy = TableSpec(
        title="Average accuracy",
        header=("Model", *TASK_TYPES, "overall ↑", "LLM tokens ↓", "tokens/episode",
                "episodes", "errors"),
        labels=labels,
        notes=notes,
        cells=tuple(
            (
                *(_cell(row.success[c], _fraction) for c in COLUMNS),
                _cell(row.tokens, fmt_tokens),
                _cell(row.tokens_per_episode, fmt_tokens),
                _cell(row.episodes, _count),
                (str(row.errors_total), None),
            )
            for row in summary.rows
        ),
        caption="Success rate per task type and overall, LLM tokens (prompt + completion) per "
        "run and per episode, and episodes per run: mean ± sd over seeds. Errors: episodes that "
        "ended in an error, summed over seeds.",
    )
    length = TableSpec(
        title="Average episode length",
        header=("Model", *TASK_TYPES, "overall ↓"),
        labels=labels,
        notes=notes,
        cells=tuple(
            tuple(_cell(row.steps[c], lambda v: f"{v:.2f}") for c in COLUMNS)
            for row in summary.rows
        ),
        caption="Actions sent to the environment per won episode (ReAct's thoughts not "
        "counted); mean ± sd over seeds.",
    )
    return accuracy, length


# ---------------------------------------------------------------- renderers


def render(summary: Summary, fmt: Format = "rich") -> str:
    """The two tables as text in one of FORMATS (rich = box-drawn plain text)."""
    if fmt == "rich":
        buffer = io.StringIO()
        console = Console(file=buffer, width=200, color_system=None, highlight=False)
        print_summary(summary, console)
        return buffer.getvalue()
    if fmt == "markdown":
        return _markdown(summary)
    if fmt == "csv":
        return _csv(summary)
    if fmt == "latex":
        return _latex(summary)
    raise ReportError(f"unknown table format {fmt!r}: choose one of {', '.join(FORMATS)}")


def rich_tables(summary: Summary) -> list[RichTable]:
    """The two tables as rich Tables (sd under the mean to keep columns narrow)."""
    tables = []
    for spec in paper_tables(summary):
        table = RichTable(title=spec.title, caption=spec.caption, title_style="bold",
                          caption_justify="left")
        table.add_column(spec.header[0], style="bold", overflow="fold")
        for name in spec.header[1:]:
            table.add_column(name, justify="right")
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            # Text, not markup: labels come from config files and may hold brackets.
            table.add_row(
                Text.assemble(label, ("\n" + note, "dim")),
                *(Text(value) if sd is None else Text.assemble(value, (f"\n± {sd}", "dim"))
                  for value, sd in cells),
            )
        tables.append(table)
    return tables


def print_summary(summary: Summary, console: Console) -> None:
    """Print both tables to a rich console (colours where it supports them)."""
    for table in rich_tables(summary):
        console.print(table)


def print_table(
    results: Sequence[EpisodeResult],
    console: Console,
    *,
    config: dict | None = None,
    title: str | None = None,
) -> None:
    """The paper's tables for one run in memory: the end of `llmdp eval`, or after Ctrl-C."""
    if title:
        console.print(title, style="bold", highlight=False)
    if not results:
        console.print("no finished episode yet: nothing to tabulate", highlight=False)
        return
    summary = summarize_runs([Run(None, dict(config or {}), tuple(results))])
    print_summary(summary, console)


def _joined(cell: Cell, pm: str = " ± ") -> str:
    value, sd = cell
    return value if sd is None else f"{value}{pm}{sd}"


def _md_escape(text: str) -> str:
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")


def _markdown(summary: Summary) -> str:
    out: list[str] = []
    for spec in paper_tables(summary):
        out.append(f"### {spec.title}\n")
        out.append("| " + " | ".join(spec.header) + " |")
        out.append("|" + "---|" + "---:|" * (len(spec.header) - 1))
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            name = _md_escape(f"{label} [{note}]")
            out.append("| " + " | ".join([name, *(_joined(c) for c in cells)]) + " |")
        out.append(f"\n{spec.caption}\n")
    return "\n".join(out)


def _csv(summary: Summary) -> str:
    """One line per row with every figure as a number (mean and sd columns), for scripts."""
    header = ["label", "seeds", "runs", "errors_total"]
    metrics: list[tuple[str, Callable[[Row], Stat]]] = []
    metrics.append(("episodes", lambda row: row.episodes))
    metrics += [(f"success_{c}", lambda row, c=c: row.success[c]) for c in COLUMNS]
    metrics += [(f"steps_{c}", lambda row, c=c: row.steps[c]) for c in COLUMNS]
    metrics += [
        ("llm_tokens", lambda row: row.tokens),
        ("tokens_per_episode", lambda row: row.tokens_per_episode),
        ("errors", lambda row: row.errors),
    ]
    for name, _ in metrics:
        header += [name, f"{name}_sd"]
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in summary.rows:
        line = [
            row.label,
            " ".join(str(s) for s in row.seeds),
            " ".join(str(f.run.path) if f.run.path else "" for f in row.runs),
            str(row.errors_total),
        ]
        for _, get in metrics:
            stat = get(row)
            line += [_number(stat.mean), _number(stat.sd)]
        writer.writerow(line)
    return buffer.getvalue()


def _number(value: float | None) -> str:
    if value is None:
        return ""
    return str(int(value)) if float(value).is_integer() else f"{value:.6g}"


_LATEX_SPECIALS = {
    "\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
    "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
    "±": r"$\pm$", "—": "---",
}


def latex_escape(text: str) -> str:
    """Text safe inside a LaTeX tabular cell."""
    return "".join(_LATEX_SPECIALS.get(ch, ch) for ch in text)


def _latex(summary: Summary) -> str:
    accuracy, length = paper_tables(summary)
    arrows = {"overall ↑": r"overall ($\uparrow$)", "overall ↓": r"overall ($\downarrow$)",
              "LLM tokens ↓": r"LLM Tokens ($\downarrow$)"}
    out = [r"\begin{table*}", r"\centering"]
    for spec, columns in ((accuracy, "lrrrrrr|r|rr|rr"), (length, "lrrrrrr|r")):
        out += [r"\begin{subtable}{\textwidth}", r"\centering", rf"\begin{{tabular}}{{{columns}}}",
                r"\toprule",
                rf"\multicolumn{{{len(spec.header)}}}{{c}}{{{latex_escape(spec.title)}}} \\",
                " & ".join(arrows.get(h, latex_escape(h)) for h in spec.header) + r" \\",
                r"\midrule"]
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            values = [
                value.replace("—", "---") if sd is None else rf"{value} $\pm$ {sd}"
                for value, sd in cells
            ]
            out.append(" & ".join([latex_escape(f"{label} [{note}]"), *values]) + r" \\")
        out += [r"\bottomrule", r"\end{tabular}", rf"\caption{{{latex_escape(spec.caption)}}}",
                r"\end{subtable}", ""]
    out += [r"\caption{Summary of model performance" +
            (f" on {latex_escape(', '.join(summary.splits))}" if summary.splits else "") + ".}",
            r"\end{table*}", ""]
    return "\n".join(out)
