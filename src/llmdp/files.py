"""Writing files that people and other programs read: whole or not at all."""

from __future__ import annotations

import os
from pathlib import Path

from llmdp.errors import LLMDPError


def write_text_atomically(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file, so a reader never sees half of it;
    an LLMDPError naming the file when it cannot be written."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.name}.tmp")
        tmp.write_text(text, encoding="utf-8")
        os.replace(tmp, path)
    except OSError as exc:
        raise LLMDPError(f"cannot write {path} ({exc.strerror}): choose another file") from None
