"""A game's ``game.z8`` checked before TextWorld hands it to the Z-machine interpreter.

The interpreter (Jericho's Frotz, native code) ends the whole process on a file it cannot run
("Fatal error: Unknown Z-code version"): with one worker that process is the run. So the story
file is read first, and a file that is not a Z-machine version 8 story of the length its header
states, or whose bytes do not add up to the header's checksum (a story damaged past its header,
which the interpreter may die on mid-game), is a `DataError`, which ends that episode alone.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

from llmdp.errors import DataError

VERSION = 8  # TextWorld compiles CookingWorld games for version 8
MAX_BYTES = 512 * 1024  # a version 8 story's largest size
HEADER_BYTES = 64
_LENGTH_AT, _LENGTH_SCALE = 0x1A, 8  # the header's file length, in units of 8 bytes (v8)
_CHECKSUM_AT = 0x1C  # the sum of the story's bytes after the header, modulo 0x10000


def check_story(path: Path) -> None:
    """Nothing if ``path`` is a regular file holding a whole version 8 story; a DataError
    naming the file and the fix otherwise."""
    fix = f"delete the folder {path.parent} and it is generated again on next use"
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)
        try:
            info = os.fstat(fd)
            story = _read_bounded(fd) if stat.S_ISREG(info.st_mode) else b""
        finally:
            os.close(fd)
    except OSError as exc:
        raise DataError(f"cannot read tw-cooking game file {path} ({exc.strerror}): "
                        f"{fix}") from None
    header = story[:HEADER_BYTES]
    if not stat.S_ISREG(info.st_mode) or not HEADER_BYTES <= info.st_size <= MAX_BYTES \
            or len(header) < HEADER_BYTES:
        raise DataError(f"tw-cooking game file {path} is not a Z-machine story file (a regular "
                        f"file of {HEADER_BYTES} to {MAX_BYTES} bytes): {fix}")
    stated = int.from_bytes(header[_LENGTH_AT:_LENGTH_AT + 2], "big") * _LENGTH_SCALE
    if header[0] != VERSION or not HEADER_BYTES < stated <= info.st_size:
        raise DataError(f"tw-cooking game file {path} is not a whole Z-machine version "
                        f"{VERSION} story (version byte {header[0]}, stated length {stated}, "
                        f"{info.st_size} bytes): {fix}")
    checksum = int.from_bytes(header[_CHECKSUM_AT:_CHECKSUM_AT + 2], "big")
    if sum(story[HEADER_BYTES:stated]) & 0xFFFF != checksum:
        raise DataError(f"tw-cooking game file {path} is damaged: its bytes do not add up to "
                        f"the checksum its header states: {fix}")


def _read_bounded(fd: int) -> bytes:
    """At most MAX_BYTES + 1 bytes of the file (one more tells a file too long)."""
    chunks, left = [], MAX_BYTES + 1
    while left > 0:
        chunk = os.read(fd, left)
        if not chunk:
            break
        chunks.append(chunk)
        left -= len(chunk)
    return b"".join(chunks)
