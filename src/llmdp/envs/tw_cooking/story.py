"""A game's ``game.z8`` checked before TextWorld hands it to the Z-machine interpreter.

The interpreter (Jericho's Frotz, native code) ends the whole process on a file it cannot run
("Fatal error: Unknown Z-code version"): with one worker that process is the run. So the story
file's header is read first, and a file that is not a Z-machine version 8 story of the length
its header states is a `DataError`, which ends that episode alone.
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


def check_story(path: Path) -> None:
    """Nothing if ``path`` is a regular file holding a whole version 8 story; a DataError
    naming the file and the fix otherwise."""
    fix = f"delete the folder {path.parent} and it is generated again on next use"
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)
        try:
            info = os.fstat(fd)
            header = os.read(fd, HEADER_BYTES) if stat.S_ISREG(info.st_mode) else b""
        finally:
            os.close(fd)
    except OSError as exc:
        raise DataError(f"cannot read tw-cooking game file {path} ({exc.strerror}): "
                        f"{fix}") from None
    if not stat.S_ISREG(info.st_mode) or not HEADER_BYTES <= info.st_size <= MAX_BYTES \
            or len(header) < HEADER_BYTES:
        raise DataError(f"tw-cooking game file {path} is not a Z-machine story file (a regular "
                        f"file of {HEADER_BYTES} to {MAX_BYTES} bytes): {fix}")
    stated = int.from_bytes(header[_LENGTH_AT:_LENGTH_AT + 2], "big") * _LENGTH_SCALE
    if header[0] != VERSION or not HEADER_BYTES < stated <= info.st_size:
        raise DataError(f"tw-cooking game file {path} is not a whole Z-machine version "
                        f"{VERSION} story (version byte {header[0]}, stated length {stated}, "
                        f"{info.st_size} bytes): {fix}")
