"""Translate each game's PDDL once, not four times, and once per machine: the bulk of a reset.

TextWorld builds a `PddlState` when a game loads and again at every reset, and each build runs
Fast Downward's PDDL-to-SAS translation twice (a plain task, and an "optimised" one used only by
the expert planner's `replan`). Profiling a reset shows those translations are ~70% of it. The
translation is a pure function of the domain and problem text, so we memoise it, and serve the
plain translation where the optimised one was asked for: llmdp never requests the expert's
`policy_commands`, the only user of the optimised task, and the plain one is equally valid (only
the expert's search would be slower).

The memo has two levels: a few games in memory (load + reset of the current game always hit),
and one compressed pickle per game on disk, under ``$LLMDP_TRANSLATIONS`` or else
``$XDG_CACHE_HOME/llmdp/translations`` (~60 KB a game), so that a second run over the same
games skips translation altogether (a reset took 0.47 s, then 0.18 s here). The key hashes the
problem and the versions of Python and Fast Downward's translator; an unreadable entry is
recomputed and rewritten. ``LLMDP_TRANSLATIONS=off`` keeps the memo in memory only.

Unpickling runs code, so a planted file must never be unpickled: each entry is signed with
this user's key (`llmdp.signed_pickle`), and the signature is checked before anything is
decompressed or unpickled. An unsigned, foreign or tampered entry is recomputed and
overwritten; without a usable key the memo stays in memory.
"""

from __future__ import annotations

import functools
import hashlib
import logging
import os
import pickle
import sys
import zlib
from collections import OrderedDict
from importlib import metadata
from pathlib import Path

from llmdp.cache_dirs import cache_root, make_private_dirs
from llmdp.signed_pickle import KEY_FILE, read_blob, seal, signing_key, unseal

_CACHE_SIZE = 4  # a few games' worth: load + reset of the current game always hit
ENV_VAR = "LLMDP_TRANSLATIONS"
MAGIC = b"llmdp-signed-translation-1\n"
_MAX_ENTRY_BYTES = 64 << 20  # ~60 KB a game: anything far larger is not ours
__all__ = ["KEY_FILE", "MAGIC", "disk_folder", "install", "stats"]
_installed = False
_cache: OrderedDict[tuple[str, str], tuple[object, str]] = OrderedDict()
stats = {"hits": 0, "misses": 0, "disk_hits": 0, "disk_writes": 0}
log = logging.getLogger(__name__)


def disk_folder() -> Path | None:
    """Where translations persist, or None when ``LLMDP_TRANSLATIONS=off``."""
    setting = os.environ.get(ENV_VAR, "").strip()
    if setting.lower() in {"off", "0", "none", "false"}:
        return None
    return Path(setting).expanduser() if setting else cache_root() / "translations"


@functools.cache  # reading package metadata scans site-packages: once per process
def _version_tag() -> str:
    try:
        textworld = metadata.version("textworld")  # ships fast_downward's translator
    except metadata.PackageNotFoundError:
        textworld = "?"
    return f"py{sys.version_info[0]}.{sys.version_info[1]}-textworld{textworld}"


def _disk_path(folder: Path, domain: str, problem: str) -> Path:
    digest = hashlib.sha256()
    for part in (_version_tag(), domain, problem):
        digest.update(part.encode("utf-8"))
        digest.update(b"\0")
    name = digest.hexdigest()
    return folder / name[:2] / f"{name}.pickle.z"


def _signing_key(folder: Path) -> bytes | None:
    """This user's key for ``folder`` (created on first use), or None if it is not safe."""
    return signing_key(folder, "translations stay in memory")


def _read(path: Path) -> tuple[object, str] | None:
    blob = read_blob(path, _MAX_ENTRY_BYTES)
    if blob is None:
        return None
    payload = unseal(_signing_key(path.parent.parent), MAGIC, path.name, blob)
    if payload is None:
        log.warning("ignoring unreadable translation cache entry %s (unsigned or not ours): "
                    "translating again", path)
        return None
    try:  # signed by us: only our own pickles get here
        task, sas = pickle.loads(zlib.decompress(payload))
    except Exception as exc:  # an entry from an incompatible library version
        log.warning("ignoring unreadable translation cache entry %s (%s)", path, exc)
        return None
    return task, sas


def _write(path: Path, result: tuple[object, str]) -> None:
    key = _signing_key(path.parent.parent)
    if key is None:
        return
    try:
        make_private_dirs(path.parent)
        payload = zlib.compress(pickle.dumps(result, protocol=pickle.HIGHEST_PROTOCOL), 1)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        try:
            tmp.write_bytes(seal(key, MAGIC, path.name, payload))
            os.replace(tmp, path)  # atomic: parallel workers never see half a file
        finally:
            tmp.unlink(missing_ok=True)
        stats["disk_writes"] += 1
    except OSError as exc:  # a read-only or full disk only costs speed
        log.warning("cannot write the translation cache at %s (%s)", path, exc)


def install() -> None:
    """Route TextWorld's calls to `fast_downward.pddl2sas` through the memo (idempotent)."""
    global _installed
    if _installed:
        return
    import fast_downward

    original = fast_downward.pddl2sas

    def pddl2sas(domain: str, problem: str, verbose: bool = False, optimize: bool = False):
        key = (domain, problem)
        if key in _cache:
            stats["hits"] += 1
            _cache.move_to_end(key)
            return _cache[key]
        stats["misses"] += 1
        folder = disk_folder()
        path = _disk_path(folder, domain, problem) if folder is not None else None
        result = _read(path) if path is not None else None
        if result is not None:
            stats["disk_hits"] += 1
        else:
            result = original(domain, problem, verbose=verbose, optimize=False)
            if path is not None:
                _write(path, result)
        _cache[key] = result
        if len(_cache) > _CACHE_SIZE:
            _cache.popitem(last=False)
        return result

    pddl2sas.__wrapped__ = original  # type: ignore[attr-defined]
    fast_downward.pddl2sas = pddl2sas
    _installed = True
