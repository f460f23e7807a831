"""Pickles that llmdp wrote itself, and only those: a keyed signature checked before unpickling.

Unpickling runs code, so a file someone planted in a cache folder must never be unpickled.
Each cache file is ``magic + HMAC-SHA256(key, file name + NUL + payload) + payload``; the key
is ``.key`` in the cache folder: 32 random bytes, created 0600, used only if it is a plain file
owned by this user that nobody else can read. A file without our signature is ignored (and
recomputed by its cache); without a usable key a cache stays in memory.
"""

from __future__ import annotations

import hashlib
import hmac
import logging
import os
import pickle
import stat
from pathlib import Path

from llmdp.cache_dirs import make_private_dirs

KEY_FILE = ".key"
MAC_BYTES = 32
_keys: dict[Path, bytes | None] = {}
log = logging.getLogger(__name__)


def signing_key(folder: Path, what: str) -> bytes | None:
    """This user's key for ``folder`` (created on first use), or None if it is not safe;
    ``what`` names the cache in the warning ("translations stay in memory")."""
    if folder not in _keys:
        _keys[folder] = _load_or_create_key(folder, what)
    return _keys[folder]


def _load_or_create_key(folder: Path, what: str) -> bytes | None:
    path = folder / KEY_FILE
    try:
        make_private_dirs(folder)
        if not path.exists() and not path.is_symlink():
            tmp = folder / f".key.{os.getpid()}.tmp"
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
            with os.fdopen(fd, "wb") as handle:
                handle.write(os.urandom(MAC_BYTES))
            try:
                os.link(tmp, path)  # atomic: a parallel worker's key wins, whole
            except FileExistsError:
                pass
            finally:
                tmp.unlink(missing_ok=True)
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
        with os.fdopen(fd, "rb") as handle:
            info = os.fstat(handle.fileno())
            key = handle.read(MAC_BYTES + 1) if stat.S_ISREG(info.st_mode) else b""
    except OSError as exc:
        log.warning("cache key %s is unusable (%s): %s", path, exc, what)
        return None
    if (not stat.S_ISREG(info.st_mode) or info.st_uid != os.getuid()
            or info.st_mode & 0o077 or len(key) != MAC_BYTES):
        log.warning("cache key %s is not a private %d-byte file of this user: %s (delete it "
                    "to make a new one)", path, MAC_BYTES, what)
        return None
    return key


def _mac(key: bytes, name: str, payload: bytes) -> bytes:
    return hmac.new(key, name.encode() + b"\0" + payload, hashlib.sha256).digest()


def seal(key: bytes, magic: bytes, name: str, payload: bytes) -> bytes:
    """The file's bytes: ``payload`` signed for the file ``name``."""
    return magic + _mac(key, name, payload) + payload


def unseal(key: bytes | None, magic: bytes, name: str, blob: bytes) -> bytes | None:
    """The payload of a file we signed, or None for any other (unsigned, foreign, tampered)."""
    head, mac = blob[: len(magic)], blob[len(magic) : len(magic) + MAC_BYTES]
    payload = blob[len(magic) + MAC_BYTES :]
    if key is None or head != magic or not hmac.compare_digest(mac, _mac(key, name, payload)):
        return None
    return payload


def read_blob(path: Path, limit: int) -> bytes | None:
    """A cache file's bytes (a plain file, not a link, at most ``limit`` bytes), else None."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError:
        return None
    with os.fdopen(fd, "rb") as handle:
        if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
            return None
        blob = handle.read(limit + 1)
    return blob if len(blob) <= limit else None


def loads_signed(key: bytes | None, magic: bytes, path: Path, limit: int) -> object | None:
    """Unpickle ``path`` if and only if it carries our signature; None otherwise."""
    blob = read_blob(path, limit)
    payload = unseal(key, magic, path.name, blob) if blob is not None else None
    if payload is None:
        return None
    try:  # signed by us: only our own pickles get here
        return pickle.loads(payload)
    except Exception:  # written by an incompatible library version
        return None
