"""`llmdp list`: what this llmdp can run: environments (their splits and sizes), languages,
samplers, selectors, planners, agents and executors, plugins included.

Sizes come only where they are cheap (`Environment.game_names`: ALFWorld counts its game
files; CookingWorld knows its seed ranges); no game is made or read to count it. Every line
fits 80 columns; ``--format json`` gives the same for scripts. Text from plugins is shown
escaped (a plugin is someone else's code).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from llmdp import registry

WIDTH = 80
#: The parts `llmdp eval` is built from, as (title, option, registry).
PARTS = (
    ("languages", "--language", registry.LANGUAGES),
    ("samplers", "--sampler", registry.SAMPLERS),
    ("selectors", "--selector", registry.SELECTORS),
    ("planners", "--planner", registry.PLANNERS),
    ("agents", "--agent", registry.AGENTS),
    ("executors", "--executor", registry.EXECUTORS),
)
FORMAT = "llmdp-list/1"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--format", choices=("text", "json"), default="text",
                        help="text for people, json for scripts")


def main(args: argparse.Namespace) -> int:
    listing = gather()
    if args.format == "json":
        print(json.dumps(listing, indent=1))
    else:
        print("\n".join(render(listing)))
    sys.stdout.flush()
    return 0


def plain(text: object, limit: int = 60) -> str:
    """Someone else's text as one printable line, cut to ``limit`` characters."""
    shown = str(text).encode("unicode_escape").decode("ascii")
    return shown if len(shown) <= limit else shown[:limit - 1] + "…"


def _source(table: registry.Registry, name: str) -> str:
    return f"plugin: {table.plugins[name]}" if name in table.plugins else "built-in"


def gather() -> dict[str, Any]:
    """Everything `llmdp list` shows, as JSON-ready data."""
    listing: dict[str, Any] = {"format": FORMAT, "environments": [
        _environment(name) for name in registry.ENVIRONMENTS]}
    for title, option, table in PARTS:
        listing[title] = [{"name": name, "source": _source(table, name), "option": option}
                          for name in table]
    tables = (registry.ENVIRONMENTS, registry.DOMAINS, *(t for _, _, t in PARTS))
    listing["problems"] = [line for table in tables for line in table.problems]
    return listing


def _environment(name: str) -> dict[str, Any]:
    entry: dict[str, Any] = {"name": name, "source": _source(registry.ENVIRONMENTS, name),
                             "title": None, "default_split": None, "splits": [],
                             "problem": None}
    try:
        environment = registry.ENVIRONMENTS.get(name)
        entry["title"] = plain(environment.title or name)
        entry["default_split"] = plain(environment.default_split)
        splits = [str(s) for s in environment.splits][:20]
        made = bool(environment.made_on_first_use)
    except Exception as exc:  # noqa: BLE001 - a plugin's object may be anything
        entry["problem"] = plain(" ".join(str(exc).split()) or type(exc).__name__, 200)
        return entry
    for split in splits:
        entry["splits"].append({"name": plain(split, 24), "made_on_first_use": made,
                                **_size(environment, split)})
    return entry


def _size(environment: Any, split: str) -> dict[str, Any]:
    """The split's size if cheap to know, else why not."""
    try:
        names = environment.game_names(split)
    except Exception as exc:  # noqa: BLE001 - missing data, or a plugin's own failure
        return {"games": None, "problem": plain(" ".join(str(exc).split()), 200)}
    return {"games": len(names) if names is not None else None, "problem": None}


def render(listing: dict[str, Any]) -> list[str]:
    """The listing as lines of at most `WIDTH` columns."""
    lines = ["environments (--env)"]
    for env in listing["environments"]:
        origin = "" if env["source"] == "built-in" else f" ({plain(env['source'], 40)})"
        lines.append(f"  {env['name']}: {env['title'] or '?'}{origin}")
        if env["problem"]:
            lines.append(f"    cannot be loaded: {env['problem']}")
        width = max((len(s["name"]) for s in env["splits"]), default=0)
        for split in env["splits"]:
            lines.append(f"    {split['name']:<{width}}  {_split_note(split, env)}")
    for title, option, _ in PARTS:
        lines += ["", f"{title} ({option})"]
        width = max((len(p["name"]) for p in listing[title]), default=0)
        lines += [f"  {p['name']:<{width}}  {plain(p['source'], 60)}" for p in listing[title]]
    if listing["problems"]:
        lines += ["", "plugins left out"]
        lines += [f"  {plain(line, 200)}" for line in listing["problems"]]
    return [_fit(line) for line in lines]


def _split_note(split: dict[str, Any], env: dict[str, Any]) -> str:
    if split["problem"]:
        note = "unavailable (`llmdp list --format json` says why)"
    elif split["games"] is None:
        note = "made on first use" if split["made_on_first_use"] else "not counted"
    else:
        count = split["games"]
        note = f"{count} game{'s' if count != 1 else ''}" + (", made on first use"
                                            if split["made_on_first_use"] else "")
    return note + (" (default)" if split["name"] == env["default_split"] else "")


def _fit(line: str) -> str:
    return line if len(line) <= WIDTH else line[:WIDTH - 1] + "…"
