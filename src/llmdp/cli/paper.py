"""`llmdp paper`: the paper's Table 1 on the configured endpoint, over seeds, in one command.

    llmdp paper [--split valid_unseen] [--seeds 1-3] [--model MODEL] [--out runs/paper-<split>]

Runs the paper's three rows, each as ordinary `llmdp eval` runs in ``<out>/<row>/s<seed>``
(so an interrupted sweep resumes): LLM-DP (`--language llm --sampler llm --selector shortest
--resample-every-replan`), LLM-DP-random (`--language llm --sampler random --selector
shortest`) and ReAct (`--agent react`). Then it prints Table 1 over them and writes
``<out>/table1.md`` (and ``--html FILE`` when asked).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from llmdp.config import DEFAULTS, RunConfig, add_run_options, selection_suffix
from llmdp.errors import ConfigError

#: The paper's rows: name -> (label, the options that make it).
ROWS = {
    "llmdp": ("LLM-DP", {"language": "llm", "sampler": "llm", "selector": "shortest",
                         "resample_every_replan": True}),
    "llmdp-random": ("LLM-DP-random", {"language": "llm", "sampler": "random",
                                       "selector": "shortest"}),
    "react": ("ReAct", {"agent": "react"}),
}
OPTIONS = ["env", "split", "data", "model", "base_url", "limit", "first", "workers", "cache",
           "no_cache", "llm_timeout", "llm_retries", "executor", "ray_address", "progress",
           "retry_errors", "max_consecutive_errors", "endpoint_check"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from llmdp.run.sweep import SEEDS_HELP

    add_run_options(parser, OPTIONS)
    parser.add_argument("--seeds", default="1-3", metavar="LIST", help=f"seeds ({SEEDS_HELP})")
    parser.add_argument("--rows", default=",".join(ROWS), metavar="LIST",
                        help=f"which of the paper's rows to run ({', '.join(ROWS)})")
    parser.add_argument("--out", default=None, metavar="DIR",
                        help="folder of the runs and table1.md (default: runs/paper-<split>, with "
                        "-limit<K> or -first<K> for a selection)")
    parser.add_argument("--html", type=Path, default=None, metavar="FILE",
                        help="also write the HTML report there (default: none)")


def rows(text: str) -> list[str]:
    """The rows asked for, checked."""
    names = [r.strip() for r in text.split(",") if r.strip()]
    unknown = [r for r in names if r not in ROWS]
    if not names or unknown:
        raise ConfigError(f"--rows: unknown {unknown or text!r}; choose from {', '.join(ROWS)}")
    return names


def configs(args: argparse.Namespace) -> tuple[Path, list[RunConfig]]:
    """Every run of the sweep, checked (an endpoint is needed) before the first is played."""
    from llmdp.run.sweep import parse_seeds

    split = args.split or DEFAULTS.split
    out = Path(args.out or f"runs/paper-{split}{selection_suffix(args.limit, args.first)}")
    model = args.model or "gpt-4o-mini"
    planned = []
    for name in rows(args.rows):
        label, options = ROWS[name]
        for seed in parse_seeds(args.seeds):
            values = {**vars(args), **options, "seed": seed, "out": str(out / name / f"s{seed}"),
                      "label": f"{label} ({model})"}
            planned.append(RunConfig.from_args(argparse.Namespace(**values)))
    return out, planned


def main(args: argparse.Namespace) -> int:
    from llmdp.console import LogConsole
    from llmdp.run.sweep import report, run_all

    out, planned = configs(args)
    console = LogConsole()
    code = run_all(planned, console)
    if code != 130:
        report([c.out for c in planned], console, markdown=out / "table1.md", html=args.html)
    return code
