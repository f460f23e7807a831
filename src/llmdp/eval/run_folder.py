"""A run folder on disk: ``config.json``, ``results.jsonl``, ``summary.json`` and ``traces/``,
read and written here.

The results file is the run's source of truth (`records`); each game's trace is written before
its result line, so a result always has its trace, and atomically, so a reader never sees half
of one. One eval at a time holds the folder (`lock`, an advisory flock on ``.lock``), so two
runs on one ``--out`` can no longer record every game twice.
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from llmdp.episode import legacy_trace_file_name, trace_file_name, trace_lines
from llmdp.errors import ConfigError
from llmdp.eval.records import EpisodeResult, append_result, read_results, repair, write_results
from llmdp.files import write_text_atomically

TRACES = "traces"
SUMMARY = "summary.json"
LOCK = ".lock"


def read_summary(folder: Path) -> dict:
    """A run folder's summary.json, or {} when it has none or it is unreadable (a summary is
    derived from the results, so nothing is lost: the next `llmdp eval` rewrites it)."""
    try:
        data = json.loads((Path(folder) / SUMMARY).read_text(encoding="utf-8"))
    except (OSError, ValueError, RecursionError):  # RecursionError: nested too deep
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
        """Where a game's trace goes: its name with "/" as "__" and a short hash
        (docs/traces.md)."""
        return self.path / TRACES / trace_file_name(game)

    def existing_trace(self, game: str) -> Path | None:
        """The game's trace as written by this llmdp, or by one before the hashed names."""
        for name in (trace_file_name(game), legacy_trace_file_name(game)):
            if name is not None and (self.path / TRACES / name).is_file():
                return self.path / TRACES / name
        return None

    def prepare(self) -> None:
        """Create the folder, or say why it cannot be written."""
        try:
            self.path.mkdir(parents=True, exist_ok=True)
            probe = self.path / f".write-test-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
        except OSError as exc:
            raise ConfigError(f"cannot write to run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None

    @contextmanager
    def lock(self) -> Iterator[None]:
        """Hold the folder for one eval; a second one stops at once with ConfigError."""
        path = self.path / LOCK
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as exc:
            raise ConfigError(f"cannot lock run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                if exc.errno not in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                    raise ConfigError(f"cannot lock run folder {self.path} ({exc.strerror}): "
                                      "choose another --out") from None
                holder = os.pread(fd, 32, 0).decode("ascii", "replace").strip() or "?"
                raise ConfigError(
                    f"{self.path} is in use by another llmdp eval (pid {holder}): wait for it "
                    "to finish, or choose another --out") from None
            os.ftruncate(fd, 0)
            os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
            yield
        finally:
            os.close(fd)  # releases the lock

    def write_config(self, text: str) -> None:
        write_text_atomically(self.config, text)

    def repair(self) -> int:
        """Drop damaged and duplicate lines; how many were dropped."""
        return repair(self.results)

    def load(self) -> list[EpisodeResult]:
        return read_results(self.results)

    def rewrite(self, results: list[EpisodeResult]) -> None:
        write_results(self.results, results)

    def record(self, result: EpisodeResult, trace: list[dict]) -> None:
        """Trace first, then the result line: a result always has its trace."""
        path = self.trace(result.game)
        write_text_atomically(path, "".join(line + "\n" for line in trace_lines(trace)))
        append_result(self.results, result)
