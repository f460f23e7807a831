"""Writing files that people and other programs read: whole or not at all, and nothing else.

Every file llmdp writes goes through here, so every one gets the same guarantees: the text is
cleaned of secrets and unencodable characters (`redact.clean_text`, the writers' choke point);
a symlink is followed, never replaced; a device or a pipe (``--out /dev/stdout``) is written in
place, never turned into a regular file; a regular file is replaced atomically through a
temporary file beside it, which never outlives a failure; and any failure is a `WriteError`
naming the file and the reason (a full disk, a read-only file system, a folder in the way).
"""

from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

from llmdp.errors import WriteError
from llmdp.redact import clean_text


def _fail(path: Path, exc: OSError) -> WriteError:
    reason = exc.strerror or type(exc).__name__
    return WriteError(f"cannot write {path} ({reason}): free space, make it writable, or "
                      "choose another file")


def _target(path: Path) -> Path:
    """Where writing ``path`` really writes: a symlink's target (followed to the end)."""
    return Path(os.path.realpath(path)) if path.is_symlink() else path


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def write_text_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` so that a reader sees the old file or the new, never half;
    a WriteError naming the file when it cannot be written."""
    path = Path(path)
    data = clean_text(text).encode("utf-8")
    target = _target(path)
    try:
        mode = target.stat().st_mode
    except FileNotFoundError:
        mode = None
    except OSError as exc:
        raise _fail(path, exc) from None
    if mode is not None and stat.S_ISDIR(mode):
        raise WriteError(f"cannot write {path}: it is a folder; name a file instead")
    if mode is not None and not stat.S_ISREG(mode):
        _write_in_place(path, target, data)  # a device or a pipe: never replaced
        return
    _replace(path, target, data, None if mode is None else stat.S_IMODE(mode))


def _write_in_place(path: Path, target: Path, data: bytes) -> None:
    try:  # non-blocking to open (a pipe nobody reads fails at once), blocking to write
        fd = os.open(target, os.O_WRONLY | os.O_NOCTTY | os.O_NONBLOCK)
        os.set_blocking(fd, True)
    except OSError as exc:
        raise _fail(path, exc) from None
    try:
        _write_all(fd, data)
    except OSError as exc:
        raise _fail(path, exc) from None
    finally:
        os.close(fd)


def _replace(path: Path, target: Path, data: bytes, mode: int | None) -> None:
    # A short name of its own: the target's name may already be as long as names may be.
    tmp = target.with_name(f".llmdp-{os.getpid()}-{secrets.token_hex(6)}.tmp")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # the umask applies
    except OSError as exc:
        raise _fail(path, exc) from None
    try:
        try:
            _write_all(fd, data)
            if mode is not None:
                os.fchmod(fd, mode)  # a replaced file keeps its permissions
        finally:
            os.close(fd)
        os.replace(tmp, target)
    except OSError as exc:
        tmp.unlink(missing_ok=True)
        raise _fail(path, exc) from None


def append_line(path: Path, line: str) -> None:
    """Append one line with a single write and fsync, so a crash leaves at most one bad line."""
    data = (clean_text(line).rstrip("\n") + "\n").encode("utf-8")
    try:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
    except OSError as exc:
        raise _fail(Path(path), exc) from None
    try:
        _write_all(fd, data)
        if stat.S_ISREG(os.fstat(fd).st_mode):
            os.fsync(fd)
    except OSError as exc:
        raise _fail(Path(path), exc) from None
    finally:
        os.close(fd)
