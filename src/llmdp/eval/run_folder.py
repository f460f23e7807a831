"""A run folder on disk: ``config.json``, ``results.jsonl``, ``summary.json`` and ``traces/``,
read and written here.

The results file is the run's source of truth (`records`); each game's trace is written before
its result line, so a result always has its trace, and atomically, so a reader never sees half
of one.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

from llmdp.episode import trace_lines
from llmdp.errors import ConfigError
from llmdp.eval.records import EpisodeResult, append_result, read_results, repair, write_results
from llmdp.files import write_text_atomically

TRACES = "traces"
SUMMARY = "summary.json"


def read_summary(folder: Path) -> dict:
    """A run folder's summary.json, or {} when it has none or it is unreadable (a summary is
    derived from the results, so nothing is lost: the next `llmdp eval` rewrites it)."""
    try:
        data = json.loads((Path(folder) / SUMMARY).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


@dataclass(frozen=True)
class RunFolder:
    """The files of one run under ``path``."""

    path: Path

    @property
    def config(self) -> Path:
        return self.path / "config.json"

    @property
    def results(self) -> Path:
        return self.path / "results.jsonl"

    @property
    def summary(self) -> Path:
        return self.path / SUMMARY

    def write_summary(self, summary: dict) -> None:
        """Atomically: a reader sees the previous summary or this one, never half of one."""
        write_text_atomically(self.summary, json.dumps(summary, indent=1) + "\n")

    def trace(self, game: str) -> Path:
        """Where a game's trace goes: its name with "/" as "__" (docs/traces.md)."""
        return self.path / TRACES / (game.replace("/", "__") + ".jsonl")

    def prepare(self) -> None:
        """Create the folder, or say why it cannot be written."""
        try:
            self.path.mkdir(parents=True, exist_ok=True)
            probe = self.path / ".write-test"
            probe.write_text("")
            probe.unlink()
        except OSError as exc:
            raise ConfigError(f"cannot write to run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None

    def repair(self) -> int:
        """Drop lines a crash cut short; how many were dropped."""
        return repair(self.results)

    def load(self) -> list[EpisodeResult]:
        return read_results(self.results)

    def rewrite(self, results: list[EpisodeResult]) -> None:
        write_results(self.results, results)

    def record(self, result: EpisodeResult, trace: list[dict]) -> None:
        """Trace first, then the result line: a result always has its trace."""
        path = self.trace(result.game)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text("".join(line + "\n" for line in trace_lines(trace)), encoding="utf-8")
        tmp.replace(path)
        append_result(self.results, result)
