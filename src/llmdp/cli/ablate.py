"""`llmdp ablate`: run a sampler x selector x n grid on a split and print one comparison table.

    llmdp ablate --split valid_train [--samplers random,prior] [--selectors shortest,expected]
                 [--n 1,3,5] [--out runs/ablation-valid_train] [--workers 2] [--limit K]

Each configuration is an ordinary `llmdp eval` run in its own folder under --out
(``<sampler>-<selector>-n<N>``), so an interrupted grid resumes where it stopped and a second
call with other values adds rows. The table lists every run folder under --out: success, mean
steps over won episodes (overall and per task type), planner calls and wall time per episode.
"""

from __future__ import annotations

import argparse
import itertools
import statistics
from dataclasses import dataclass
from pathlib import Path

from rich.console import Console
from rich.table import Table

from llmdp.config import DEFAULTS, RunConfig, add_run_options
from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically
from llmdp.registry import ENVIRONMENTS, SAMPLERS, SELECTORS, Registry
from llmdp.run.records import EpisodeResult
from llmdp.run.run_folder import RunFolder


def _names(value: str, known: Registry, what: str) -> list[str]:
    names = [v.strip() for v in value.split(",") if v.strip()]
    unknown = [v for v in names if v not in known]
    if not names or unknown:
        raise ConfigError(f"--{what}: unknown {unknown or value!r}; choose from "
                          f"{', '.join(known.names())}")
    return names


def _ns(value: str) -> list[int]:
    try:
        ns = [int(v) for v in value.split(",") if v.strip()]
    except ValueError:
        raise ConfigError(f"--n takes comma-separated integers (got {value!r})") from None
    if not ns or min(ns) < 1:
        raise ConfigError(f"--n values must be at least 1 (got {value!r})")
    return ns


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_run_options(parser, ["env", "data", "limit", "workers"])
    parser.add_argument("--split", default="valid_train",
                        help="split to evaluate on (a dev split: never tune on the test split)")
    parser.add_argument("--samplers", default="random,prior", help="comma-separated samplers")
    parser.add_argument("--selectors", default="shortest,expected",
                        help="comma-separated selectors")
    parser.add_argument("--n", default="1,3,5", help="comma-separated worlds per replan")
    parser.add_argument("--seed", type=int, default=1, help="run seed")
    parser.add_argument("--out", default=None, help="grid folder (default: runs/ablation-<split>)")
    parser.add_argument("--table-only", action="store_true",
                        help="print the table of the runs already under --out; run nothing")
    parser.add_argument("--markdown", action="store_true",
                        help="print the table as Markdown (it is always saved as "
                             "<out>/ablation.md)")


@dataclass(frozen=True)
class GridRow:
    """One configuration's figures."""

    name: str
    sampler: str
    selector: str
    n: int
    episodes: int
    won: int
    steps: float | None
    steps_by_type: dict[str, float | None]
    planner_calls: float
    wall_s: float
    errors: int

    @classmethod
    def of(cls, name: str, config: dict, results: list[EpisodeResult],
           task_types: tuple[str, ...]) -> GridRow:
        won = [r for r in results if r.success]

        def mean_steps(rs: list[EpisodeResult]) -> float | None:
            return statistics.fmean(r.steps for r in rs) if rs else None

        return cls(
            name=name,
            sampler=str(config.get("sampler", "?")),
            selector=str(config.get("selector", "?")),
            n=int(config.get("n", 0)),
            episodes=len(results),
            won=len(won),
            steps=mean_steps(won),
            steps_by_type={t: mean_steps([r for r in won if r.task_type == t])
                           for t in task_types},
            planner_calls=statistics.fmean(r.planner_calls for r in results),
            wall_s=statistics.fmean(r.wall_s for r in results),
            errors=sum(r.error is not None for r in results),
        )


def run_name(sampler: str, selector: str, n: int) -> str:
    return f"{sampler}-{selector}-n{n}"


def collect(out: Path, task_types: tuple[str, ...]) -> list[GridRow]:
    """Every finished run folder under ``out``, in grid order."""
    rows = []
    for path in sorted(p for p in out.iterdir() if RunFolder(p).has_results()):
        folder = RunFolder(path)
        results = folder.read_results()
        if not results:
            continue
        rows.append(GridRow.of(folder.path.name, folder.read_config(), results, task_types))
    samplers, selectors = SAMPLERS.names(), SELECTORS.names()

    def order(r: GridRow) -> tuple:
        return (samplers.index(r.sampler) if r.sampler in samplers else len(samplers),
                selectors.index(r.selector) if r.selector in selectors else len(selectors),
                r.n, r.name)

    return sorted(rows, key=order)


def table(rows: list[GridRow], split: str, task_types: tuple[str, ...]) -> Table:
    grid = Table(title=f"ablation on {split}: steps are means over won episodes")
    for column in headers(task_types):
        grid.add_column(column, justify="left" if column in ("sampler", "selector") else "right")
    best = min((r.steps for r in rows if r.steps is not None), default=None)
    for r in rows:
        cells = _cells(r, task_types)
        if r.steps is not None and r.steps == best:
            cells[4] = f"[bold]{cells[4]}[/bold]"
        grid.add_row(*cells)
    return grid


def headers(task_types: tuple[str, ...]) -> tuple[str, ...]:
    return ("sampler", "selector", "n", "success", "steps", *task_types, "planner calls/ep",
            "wall s/ep")


def _cells(r: GridRow, task_types: tuple[str, ...]) -> list[str]:
    def num(x: float | None) -> str:
        return "-" if x is None else f"{x:.2f}"

    success = f"{r.won}/{r.episodes} ({r.won / r.episodes:.2f})"
    if r.errors:
        success += f", {r.errors} errors"
    return [r.sampler, r.selector, str(r.n), success, num(r.steps),
            *(num(r.steps_by_type[t]) for t in task_types),
            f"{r.planner_calls:.1f}", f"{r.wall_s:.2f}"]


def markdown(rows: list[GridRow], split: str, task_types: tuple[str, ...]) -> str:
    """The grid as a Markdown table (for notes and pull requests)."""
    names = headers(task_types)
    lines = [f"Ablation on {split} (steps: mean actions over won episodes)", "",
             "| " + " | ".join(names) + " |",
             "|" + "|".join("---" if i < 2 else "---:" for i in range(len(names))) + "|"]
    lines += ["| " + " | ".join(_cells(r, task_types)) + " |" for r in rows]
    return "\n".join(lines) + "\n"


def run_grid(args: argparse.Namespace, out: Path, env: str, console: Console) -> int:
    """Each configuration of the grid as an ordinary run; the worst exit code (a run with
    failed episodes does not stop the grid, Ctrl-C does)."""
    from llmdp.run.run import run

    worst = 0
    for sampler, selector, n in itertools.product(_names(args.samplers, SAMPLERS, "samplers"),
                                                  _names(args.selectors, SELECTORS, "selectors"),
                                                  _ns(args.n)):
        name = run_name(sampler, selector, n)
        console.rule(f"{args.split} (--split): {name}")
        config = RunConfig(
            out=str(out / name), env=env, split=args.split, data=args.data,
            sampler=sampler, selector=selector, n=n, seed=args.seed,
            language="offline", limit=args.limit, workers=args.workers,
            progress=False)
        code = run(config, console)
        if code == 130:
            return code
        worst = max(worst, code)
    return worst


def main(args: argparse.Namespace) -> int:
    console = Console(width=200) if not Console().is_terminal else Console()
    env = args.env or DEFAULTS.env
    task_types = ENVIRONMENTS.get(env).task_types
    out = Path(args.out or f"runs/ablation-{args.split}")
    code = 0 if args.table_only else run_grid(args, out, env, console)
    if code == 130:
        return code
    if not out.is_dir():
        raise ConfigError(f"{out} holds no runs yet: run `llmdp ablate --out {out}` first")
    rows = collect(out, task_types)
    if not rows:
        raise ConfigError(f"{out} holds no finished runs yet: run `llmdp ablate --out {out}`")
    text = markdown(rows, args.split, task_types)
    write_text_atomically(out / "ablation.md", text)
    if args.markdown:
        print(text, end="")
    else:
        console.print(table(rows, args.split, task_types))
    return code
