"""Where a run's numbers came from: versions, the code's git commit, the machine, the games.

Recorded in each run's summary.json, so that a table can be traced back to what produced it
(lm-evaluation-harness writes the same next to its per-sample records).
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
from collections.abc import Iterable
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

CORE_PACKAGES = ("llmdp", "lapkt", "openai", "rich")


def now() -> str:
    """The time, ISO 8601 in UTC to the second."""
    return datetime.now(UTC).replace(microsecond=0).isoformat()


def games_hash(names: Iterable[str]) -> str:
    """One short id for a set of games: equal sets, equal ids (runs over different games are
    never averaged as seeds)."""
    digest = hashlib.sha256("\n".join(sorted(set(names))).encode()).hexdigest()
    return f"sha256:{digest[:16]}"


def versions(packages: Iterable[str] = ()) -> dict[str, str | None]:
    """Python's version and each distribution's (None when it is not installed)."""
    found: dict[str, str | None] = {"python": platform.python_version()}
    for name in (*CORE_PACKAGES, *packages):
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            found[name] = None
    return found


def git_state(where: Path | None = None) -> dict[str, object] | None:
    """The commit of the checkout llmdp runs from, and whether it had local changes; None
    when it is not run from a git checkout (an installed wheel)."""
    folder = where or Path(__file__).resolve().parent

    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(["git", "-C", str(folder), *args], capture_output=True,
                                  text=True, timeout=5)
        except (OSError, subprocess.SubprocessError):
            return None
        return done.stdout.strip() if done.returncode == 0 else None

    commit = git("rev-parse", "HEAD")
    if not commit:
        return None
    status = git("status", "--porcelain", "--untracked-files=no")
    return {"commit": commit, "dirty": bool(status) if status is not None else None}


def host() -> dict[str, object]:
    """The machine, as far as it explains speed (no host name: summaries get shared)."""
    return {"cpus": os.cpu_count(), "platform": platform.platform(),
            "machine": platform.machine()}
