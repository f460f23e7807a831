"""A run folder on disk: ``config.json``, ``results.jsonl``, ``summary.json`` and ``traces/``,
read and written here and nowhere else (the run loop, the report, the ablation grid, the seed
sweep and the benchmarks all go through `RunFolder`).

The results file is the run's source of truth (`records`); each game's trace is written before
its result line, so a result always has its trace, and atomically, so a reader never sees half
of one. One eval at a time holds the folder (`lock`, an advisory flock on ``.lock``), so two
runs on one ``--out`` can no longer record every game twice.

A run folder may have been damaged, or handed over by someone: its files are read and written
only as regular files, never through a symbolic link (`llmdp.files.read_plain_file`,
``links=False``), and a link, a pipe or a device where one of them belongs stops the eval
before anything is written (`RunFolder.prepare`).
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from llmdp.episode import legacy_trace_file_name, read_trace, trace_file_name, trace_lines
from llmdp.errors import ConfigError
from llmdp.files import (
    read_plain_file,
    refuse_unsafe,
    unsafe_file_error,
    write_text_atomically,
)
from llmdp.run.records import EpisodeResult, Scan, append_result, repair, scan, write_results

CONFIG = "config.json"
RESULTS = "results.jsonl"
TRACES = "traces"
SUMMARY = "summary.json"
LOCK = ".lock"
MAX_SUMMARY_BYTES = 16 << 20  # a summary is a few KB


@dataclass(frozen=True)
class RunFolder:
    """The files of one run under ``path``."""

    path: Path

    @classmethod
    def holding(cls, path: Path) -> RunFolder:
        """The run folder at ``path``, or the one whose results file ``path`` is."""
        path = Path(path)
        return cls(path.parent if path.is_file() and path.name == RESULTS else path)

    @property
    def config(self) -> Path:
        return self.path / CONFIG

    @property
    def results(self) -> Path:
        return self.path / RESULTS

    @property
    def summary(self) -> Path:
        return self.path / SUMMARY

    def has_results(self) -> bool:
        """Whether its results file exists and holds anything (a run that recorded a game)."""
        return self.results.is_file() and self.results.stat().st_size > 0

    def read_config(self) -> dict:
        """Its config.json as `llmdp.config.read_config` checks it, or {} when it has none; a
        ConfigError naming the damage (a link, a folder, not JSON, a field of the wrong type)."""
        if not self.config.exists() and not self.config.is_symlink():
            return {}
        from llmdp.config import read_config

        return read_config(self.config)

    def read_summary(self) -> dict:
        """Its summary.json, or {} when it has none or it is damaged (a summary is derived from
        the results, so nothing is lost: the next `llmdp eval` rewrites it); an UnsafeFileError
        when it is a link, a pipe, a device or far too large."""
        raw = read_plain_file(self.summary, MAX_SUMMARY_BYTES)
        try:
            data = json.loads(raw.decode("utf-8")) if raw is not None else {}
        except (ValueError, RecursionError):
            return {}
        return data if isinstance(data, dict) else {}

    def write_summary(self, summary: dict) -> None:
        """Atomically: a reader sees the previous summary or this one, never half of one."""
        write_text_atomically(self.summary, json.dumps(summary, indent=1) + "\n", links=False)

    def trace(self, game: str) -> Path:
        """Where a game's trace goes: its name with "/" as "__" and a short hash
        (docs/traces.md)."""
        return self.path / TRACES / trace_file_name(game)

    def existing_trace(self, game: str) -> Path | None:
        """The game's trace as written by this llmdp, or by one before the hashed names (a
        link is no trace: it is never followed)."""
        traces = self.path / TRACES
        if traces.is_symlink():
            return None
        for name in (trace_file_name(game), legacy_trace_file_name(game)):
            path = traces / name if name is not None else None
            if path is not None and path.is_file() and not path.is_symlink():
                return path
        return None

    def has_traces(self) -> bool:
        return (self.path / TRACES).is_dir()

    def trace_files(self) -> list[Path]:
        """Every trace file here, by name (links are no traces: never followed)."""
        traces = self.path / TRACES
        if traces.is_symlink() or not traces.is_dir():
            return []
        return sorted(p for p in traces.glob("*.jsonl") if p.is_file() and not p.is_symlink())

    def read_trace(self, game: str) -> dict | None:
        """The game's trace as `llmdp.episode.read_trace` reads it; None without one."""
        path = self.existing_trace(game)
        return read_trace(path) if path is not None else None

    def prepare(self) -> None:
        """Create the folder, or say why it cannot be written; refuse one whose files are
        links or special files (UnsafeFileError), before anything is written."""
        try:
            self.path.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise ConfigError(f"cannot write to run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None
        self.check()
        try:
            probe = self.path / f".write-test-{os.getpid()}"
            probe.write_text("")
            probe.unlink()
        except OSError as exc:
            raise ConfigError(f"cannot write to run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None

    def check(self) -> None:
        """No file an eval reads or writes here is a link, a pipe or a device, and traces/ is
        absent or a real folder of regular files; an UnsafeFileError otherwise."""
        for path in (self.path / LOCK, self.config, self.results, self.summary):
            refuse_unsafe(path, let_folder=True)  # a folder in the way: its reader or writer says
        traces = self.path / TRACES
        refuse_unsafe(traces, folder=True)
        if traces.is_dir():
            with os.scandir(traces) as entries:
                for entry in entries:
                    if not entry.name.startswith(".") and not entry.is_file(follow_symlinks=False):
                        refuse_unsafe(Path(entry.path))

    @contextmanager
    def lock(self) -> Iterator[None]:
        """Hold the folder for one eval; a second one stops at once with ConfigError."""
        path = self.path / LOCK
        try:
            fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_NONBLOCK, 0o666)
        except OSError as exc:
            refuse_unsafe(path)
            raise ConfigError(f"cannot lock run folder {self.path} ({exc.strerror}): "
                              "choose another --out") from None
        try:
            mode = os.fstat(fd).st_mode
            if not stat.S_ISREG(mode):
                raise unsafe_file_error(path, mode)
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
        write_text_atomically(self.config, text, links=False)

    def repair(self) -> int:
        """Drop damaged and duplicate lines; how many were dropped."""
        return repair(self.results)

    def scan(self) -> Scan:
        """Its results file line by line: the good records and how many lines were not."""
        return scan(self.results)

    def read_results(self) -> list[EpisodeResult]:
        """Its good records (each game once; damaged lines skipped); [] without a results file."""
        return self.scan().results

    def rewrite(self, results: list[EpisodeResult]) -> None:
        write_results(self.results, results)

    def record(self, result: EpisodeResult, trace: list[dict]) -> None:
        """Trace first, then the result line: a result always has its trace."""
        path = self.trace(result.game)
        refuse_unsafe(path.parent, folder=True)
        write_text_atomically(path, "".join(line + "\n" for line in trace_lines(trace)),
                              links=False)
        append_result(self.results, result)
