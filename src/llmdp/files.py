"""Writing files that people and other programs read: whole or not at all, and nothing else.

Every file llmdp writes goes through here, so every one gets the same guarantees: the text is
cleaned of secrets and unencodable characters (`redact.clean_text`, the writers' choke point);
a symlink is followed, never replaced; a device or a pipe (``--out /dev/stdout``) is written in
place, never turned into a regular file; a regular file is replaced atomically through a
temporary file beside it, which never outlives a failure; and any failure is a `WriteError`
naming the file and the reason (a full disk, a read-only file system, a folder in the way).

A run folder's own files are another matter: the folder may have been damaged or planted, so
they are written with ``links=False`` and read with `read_plain_file`: never through a symbolic
link, only as regular files (a pipe, a device or /dev/zero is refused before it is read), and
read up to a size bound; anything else is an `UnsafeFileError` naming the file and the fix.
"""

from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

from llmdp.errors import UnsafeFileError, WriteError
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


RUN_FOLDER_FIX = "delete or move it (llmdp writes its own), or choose another --out"


def _kind(mode: int) -> str:
    if stat.S_ISLNK(mode):
        return "a symbolic link"
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a named pipe"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    return "a socket" if stat.S_ISSOCK(mode) else "a special file"


def refuse_unsafe(path: Path, *, folder: bool = False, let_folder: bool = False,
                  fix: str = RUN_FOLDER_FIX) -> None:
    """Nothing, when ``path`` is absent or a regular file (a real folder with ``folder``, not a
    link to one; a folder passes too with ``let_folder``: its writer says it is in the way);
    an UnsafeFileError naming what it is and ``fix`` otherwise."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return
    except OSError as exc:
        raise UnsafeFileError(f"cannot read {path} ({exc.strerror}): {fix}") from None
    if let_folder and stat.S_ISDIR(mode):
        return
    if not (stat.S_ISDIR if folder else stat.S_ISREG)(mode):
        raise unsafe_file_error(path, mode, fix, "a folder" if folder else "a regular file")


def unsafe_file_error(path: Path, mode: int, fix: str = RUN_FOLDER_FIX,
                      wanted: str = "a regular file") -> UnsafeFileError:
    """The error for ``path``, of ``mode``, where ``wanted`` belongs."""
    return UnsafeFileError(f"{path} is {_kind(mode)}, not {wanted}: llmdp uses a run folder's "
                           f"files only as they are, never through a link; {fix}")


def read_plain_file(path: Path, limit: int, *, fix: str = RUN_FOLDER_FIX) -> bytes | None:
    """The bytes of ``path``, a regular file (not a link) of at most ``limit`` bytes; None when
    it does not exist; an UnsafeFileError naming the file and ``fix`` for anything else (the
    open never follows a link nor waits on a pipe)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_NOCTTY)
    except FileNotFoundError:
        return None
    except OSError as exc:
        refuse_unsafe(path, fix=fix)  # a link (ELOOP) says what it is
        raise UnsafeFileError(f"cannot read {path} ({exc.strerror}): {fix}") from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        raise unsafe_file_error(path, mode, fix)
    with os.fdopen(fd, "rb") as handle:
        try:
            data = handle.read(limit + 1)
        except OSError as exc:
            raise UnsafeFileError(f"cannot read {path} ({exc.strerror}): {fix}") from None
    if len(data) > limit:
        raise UnsafeFileError(f"{path} is larger than {limit:,} bytes, more than llmdp writes "
                              f"there: {fix}")
    return data


def write_text_atomically(path: Path, text: str, *, links: bool = True) -> None:
    """Write ``text`` to ``path`` so that a reader sees the old file or the new, never half;
    a WriteError naming the file when it cannot be written. ``links=False`` (a run folder's
    files): an UnsafeFileError if ``path`` is a link or not a regular file."""
    path = Path(path)
    data = clean_text(text).encode("utf-8")
    if not links:
        refuse_unsafe(path, let_folder=True)
    target = _target(path) if links else path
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


def append_line(path: Path, line: str, *, links: bool = True) -> None:
    """Append one line with a single write and fsync, so a crash leaves at most one bad line;
    ``links=False``: never through a link, only to a regular file (UnsafeFileError)."""
    data = (clean_text(line).rstrip("\n") + "\n").encode("utf-8")
    flags = os.O_WRONLY | os.O_APPEND | os.O_CREAT
    if not links:
        refuse_unsafe(path, let_folder=True)
        flags |= os.O_NOFOLLOW | os.O_NONBLOCK
    try:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(path, flags, 0o666)
    except OSError as exc:
        raise _fail(Path(path), exc) from None
    mode = os.fstat(fd).st_mode
    if not links and not stat.S_ISREG(mode):
        os.close(fd)
        raise unsafe_file_error(path, mode)
    try:
        _write_all(fd, data)
        if stat.S_ISREG(mode):
            os.fsync(fd)
    except OSError as exc:
        raise _fail(Path(path), exc) from None
    finally:
        os.close(fd)
