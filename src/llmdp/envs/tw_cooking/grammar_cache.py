"""TextWorld's parsed text grammars, kept on disk between generation workers.

Each new process that makes games first parses TextWorld's ``.twg`` text grammars with TatSu
(3 s on an idle core, far more on a busy one: the largest cost after the Inform compiler, and
paid again by every worker of every run). TextWorld keeps the parses in a class-level dict
(`Grammar._cache`, file path -> parsed grammar); this module saves that dict beside the games
and preloads it into new workers. An entry is used only while its file's size and mtime are
the ones it was parsed from, and the file name holds TextWorld's version.
"""

from __future__ import annotations

import os
import pickle
from pathlib import Path

_loaded: set[str] = set()


def cache_file(folder: Path) -> Path:
    import textworld

    return folder / f".textworld-{textworld.__version__}-grammars.pickle"


def _stamp(path: str) -> tuple[int, int] | None:
    try:
        info = os.stat(path)
    except OSError:
        return None
    return info.st_size, info.st_mtime_ns


def preload(folder: Path) -> int:
    """Put the saved parses whose files are unchanged into TextWorld's cache; how many."""
    from textworld.generator.text_grammar import Grammar

    try:
        entries = pickle.loads(cache_file(folder).read_bytes())
    except Exception:  # absent, truncated, or from another TextWorld: parse afresh
        return 0
    if not isinstance(entries, dict):
        return 0
    for path, (stamp, grammar) in entries.items():
        if stamp is not None and _stamp(path) == stamp:
            Grammar._cache.setdefault(path, grammar)
            _loaded.add(path)
    return len(_loaded)


def save(folder: Path) -> None:
    """Write TextWorld's cache if it holds parses the file lacks (atomically: a reader sees
    the old file or the new one)."""
    from textworld.generator.text_grammar import Grammar

    if set(Grammar._cache) <= _loaded:
        return
    entries = {path: (_stamp(path), grammar) for path, grammar in Grammar._cache.items()}
    target = cache_file(folder)
    temp = target.with_name(f"{target.name}.{os.getpid()}.tmp")
    try:
        temp.write_bytes(pickle.dumps(entries, protocol=pickle.HIGHEST_PROTOCOL))
        os.replace(temp, target)
    except OSError:  # a cache: the games are made all the same
        temp.unlink(missing_ok=True)
        return
    _loaded.update(entries)
