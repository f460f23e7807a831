"""Installed-looking distributions made in a test: a ``.dist-info`` with entry points, on a path.

`importlib.metadata` finds a distribution by its ``<name>-<version>.dist-info`` folder on
``sys.path`` (or PYTHONPATH in a subprocess); its ``entry_points.txt`` is what pip would write
from the package's ``[project.entry-points."<group>"]`` table.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path


def make_distribution(site: Path, name: str, entry_points: Mapping[str, Mapping[str, str]],
                      modules: Mapping[str, str] | None = None, version: str = "0.1") -> Path:
    """Write distribution ``name`` under ``site``: its metadata, its entry points (group ->
    name -> "module:attr") and its modules (relative path -> source); ``site`` itself."""
    info = site / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    lines = []
    for group, entries in entry_points.items():
        lines.append(f"[{group}]")
        lines += [f"{key} = {value}" for key, value in entries.items()]
        lines.append("")
    (info / "entry_points.txt").write_text("\n".join(lines))
    for relative, source in (modules or {}).items():
        path = site / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(source)
    return site
