"""Where llmdp keeps its caches: ``$XDG_CACHE_HOME/llmdp`` (else ``~/.cache/llmdp``), private."""

from __future__ import annotations

import os
from pathlib import Path


def cache_root() -> Path:
    """``$XDG_CACHE_HOME/llmdp``, or ``~/.cache/llmdp`` (a relative XDG_CACHE_HOME is ignored)."""
    base = os.environ.get("XDG_CACHE_HOME") or ""
    root = Path(base) if os.path.isabs(base) else Path.home() / ".cache"
    return root / "llmdp"


def make_private_dirs(folder: Path) -> None:
    """mkdir -p with mode 0700 for the folders created here; existing ones (/tmp) are left alone."""
    missing = []
    probe = folder
    while not probe.exists():
        missing.append(probe)
        probe = probe.parent
    for path in reversed(missing):
        try:
            path.mkdir(mode=0o700)
        except FileExistsError:
            continue
        os.chmod(path, 0o700)
