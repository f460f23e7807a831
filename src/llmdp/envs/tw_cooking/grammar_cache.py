"""TextWorld's parsed text grammars, kept on disk between generation workers.

Each new process that makes games first parses TextWorld's ``.twg`` text grammars with TatSu
(3 s on an idle core, far more on a busy one: the largest cost after the Inform compiler, and
paid again by every worker of every run). TextWorld keeps the parses in a class-level dict
(`Grammar._cache`, file path -> parsed grammar); this module saves that dict and preloads it
into new workers. An entry is used only while its file's size and mtime are the ones it was
parsed from, and the file name holds TextWorld's version.

The file is a pickle, so it lives in llmdp's own private cache, never in a data folder (which
may come from anyone), under ``$LLMDP_GRAMMARS``, else ``$XDG_CACHE_HOME/llmdp/grammars``, and
is signed with this user's key (`llmdp.signed_pickle`): a file without our signature is never
unpickled, only parsed afresh and overwritten. ``LLMDP_GRAMMARS=off`` keeps no file.
"""

from __future__ import annotations

import os
import pickle
from pathlib import Path

from llmdp.cache_dirs import cache_root, make_private_dirs
from llmdp.signed_pickle import loads_signed, seal, signing_key

ENV_VAR = "LLMDP_GRAMMARS"
MAGIC = b"llmdp-signed-grammars-1\n"
_MAX_BYTES = 64 << 20  # the parses of TextWorld's grammars are ~1 MB
_OFF = "keeps the text grammars in memory"
_loaded: set[str] = set()


def cache_folder() -> Path | None:
    """Where the parses persist, or None when ``LLMDP_GRAMMARS=off``."""
    setting = os.environ.get(ENV_VAR, "").strip()
    if setting.lower() in {"off", "0", "none", "false"}:
        return None
    return Path(setting).expanduser() if setting else cache_root() / "grammars"


def cache_file(folder: Path) -> Path:
    import textworld

    return folder / f"textworld-{textworld.__version__}-grammars.pickle"


def _stamp(path: str) -> tuple[int, int] | None:
    try:
        info = os.stat(path)
    except OSError:
        return None
    return info.st_size, info.st_mtime_ns


def preload(folder: Path | None) -> int:
    """Put the saved parses whose files are unchanged into TextWorld's cache; how many."""
    from textworld.generator.text_grammar import Grammar

    if folder is None:
        return 0
    try:
        make_private_dirs(folder)
    except OSError:
        return 0
    entries = loads_signed(signing_key(folder, _OFF), MAGIC, cache_file(folder), _MAX_BYTES)
    if not isinstance(entries, dict):  # absent, not ours, or from another TextWorld
        return 0
    for path, (stamp, grammar) in entries.items():
        if stamp is not None and _stamp(path) == stamp:
            Grammar._cache.setdefault(path, grammar)
            _loaded.add(path)
    return len(_loaded)


def save(folder: Path | None) -> None:
    """Write TextWorld's cache if it holds parses the file lacks (atomically: a reader sees
    the old file or the new one)."""
    from textworld.generator.text_grammar import Grammar

    if folder is None or set(Grammar._cache) <= _loaded:
        return
    key = signing_key(folder, _OFF)
    if key is None:
        return
    entries = {path: (_stamp(path), grammar) for path, grammar in Grammar._cache.items()}
    target = cache_file(folder)
    temp = target.with_name(f"{target.name}.{os.getpid()}.tmp")
    try:
        payload = pickle.dumps(entries, protocol=pickle.HIGHEST_PROTOCOL)
        temp.write_bytes(seal(key, MAGIC, target.name, payload))
        os.replace(temp, target)
    except OSError:  # a cache: the games are made all the same
        temp.unlink(missing_ok=True)
        return
    _loaded.update(entries)
