"""What the find tasks (4-1 ... 4-4) know of things offline: living, non-living, plant, animal.

The shipped ``data/knowledge.json`` was learned from the game's answers on train variations
(`knowledge_learn`, rebuilt by ``llmdp data --env scienceworld --rebuild knowledge``). Each
thing name the game printed has the categories a ``focus on`` proved (true) or disproved
(false); the questions here combine them: an animal or a plant is living, a non-living thing is
neither, a living thing is not non-living. None means the game never said.

Names are looked up as printed (``baby wolf``, ``butterfly egg``, ``apple tree``); a name not
found falls back to its base name (``wolf``, ``butterfly``) when every known name of that base
agrees.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from llmdp.errors import DataError

FORMAT = "llmdp-scienceworld-knowledge"
VERSION = 1
FILE_NAME = "knowledge.json"
CATEGORIES = ("living", "non-living", "plant", "animal")
STAGE_PREFIXES = ("baby ", "adult ", "juvenile ", "young ", "hatchling ")
STAGE_SUFFIXES = (" egg",)
_ARTICLE = re.compile(r"^(?:a|an|the) ")
_STAGE_TAIL = re.compile(r" in the [\w -]+? stage\b.*$")
FIX = "rebuild it with `llmdp data --env scienceworld --rebuild knowledge`"


def normal(name: str) -> str:
    """A printed name in lookup form: lower case, no article, no ``in the X stage`` tail."""
    text = " ".join(str(name).lower().split())
    text = _ARTICLE.sub("", text)
    return _STAGE_TAIL.sub("", text).strip()


def base_name(name: str) -> str:
    """The name without a life stage: ``baby wolf`` -> ``wolf``, ``dove egg`` -> ``dove``."""
    text = normal(name)
    for prefix in STAGE_PREFIXES:
        if text.startswith(prefix) and len(text) > len(prefix):
            text = text[len(prefix):]
    for suffix in STAGE_SUFFIXES:
        if text.endswith(suffix) and len(text) > len(suffix):
            text = text[:-len(suffix)]
    return text


@dataclass(frozen=True)
class Knowledge:
    """The categories the game answered for each thing name."""

    things: dict[str, dict[str, bool | None]]  # name -> category -> answered
    source: dict[str, Any]
    ignored: dict[str, tuple[str, ...]] = field(default_factory=dict)  # name -> task ids

    def answered(self, name: str) -> dict[str, bool | None] | None:
        """The answered categories of a name, None if unknown. A category the game never
        answered for this name is taken from the other names of its base name (another life
        stage of the same species) when they all agree."""
        key = normal(name)
        base = base_name(key)
        same = [cats for known, cats in self.things.items() if base_name(known) == base]
        if key not in self.things and not same:
            return None
        own = self.things.get(key, {})
        return {category: own.get(category) if own.get(category) is not None else
                _agree(cats[category] for cats in same) for category in CATEGORIES}

    def ignored_in(self, name: str) -> tuple[str, ...]:
        """The find tasks whose game ignored a focus on ``name`` (score unchanged: in 4-2 the
        sink, stove, fridge, ...): focusing it there spends a step and gains nothing."""
        return self.ignored.get(normal(name), ())

    def target(self, name: str, category: str, task_id: str) -> bool:
        """Whether ``name`` is a safe focus for a find task: the game said it is of
        ``category`` and did not ignore its focus in ``task_id``."""
        return self.categories(name).get(category) is True and \
            task_id not in self.ignored_in(name)

    def categories(self, name: str) -> dict[str, bool | None]:
        """All four categories of a name, derived where the game answered one of them."""
        cats = dict(self.answered(name) or {})
        living, nonliving = cats.get("living"), cats.get("non-living")
        plant, animal = cats.get("plant"), cats.get("animal")
        if living is None:
            living = (not nonliving if nonliving is not None else
                      True if plant or animal else None)
        if nonliving is None and living is not None:
            nonliving = not living
        if living is False:
            plant = False if plant is None else plant
            animal = False if animal is None else animal
        if plant is True and animal is None:
            animal = False
        if animal is True and plant is None:
            plant = False
        if living is True and plant is False and animal is None:
            animal = True  # every living thing the game answered both for was one of them
        if living is True and animal is False and plant is None:
            plant = True
        return {"living": living, "non-living": nonliving, "plant": plant, "animal": animal}

    def is_living(self, name: str) -> bool | None:
        return self.categories(name)["living"]

    def is_plant(self, name: str) -> bool | None:
        return self.categories(name)["plant"]

    def is_animal(self, name: str) -> bool | None:
        return self.categories(name)["animal"]

    def names_of(self, category: str) -> list[str]:
        """The known names the game said are of ``category`` (derived answers included)."""
        if category not in CATEGORIES:
            raise ValueError(f"unknown category {category!r}: one of {', '.join(CATEGORIES)}")
        return sorted(name for name in self.things if self.categories(name)[category])


def _agree(values: Any) -> bool | None:
    found = set(values)
    return found.pop() if len(found) == 1 else None


def default_path() -> Path:
    return Path(str(resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)))


def read(path: Path | None = None) -> Knowledge:
    """The knowledge file (default: the shipped one); a one-line DataError if it is damaged."""
    path = Path(path) if path is not None else default_path()
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise DataError(f"cannot read ScienceWorld's knowledge file {path} "
                        f"({exc.strerror or exc}): {FIX}") from None
    except (ValueError, UnicodeDecodeError) as exc:
        raise DataError(f"ScienceWorld's knowledge file {path} is not JSON "
                        f"({str(exc).splitlines()[0][:120]}): {FIX}") from None
    return _parse(payload, path)


def _parse(payload: Any, path: Path) -> Knowledge:
    def bad(what: str) -> DataError:
        return DataError(f"ScienceWorld's knowledge file {path} is damaged ({what}): {FIX}")

    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise bad(f"no format {FORMAT!r}")
    if payload.get("version") != VERSION:
        raise bad(f"version {payload.get('version')!r}, this llmdp reads {VERSION}")
    raw, source = payload.get("things"), payload.get("source")
    if not isinstance(raw, dict) or not isinstance(source, dict):
        raise bad("no things or no source")
    things: dict[str, dict[str, bool | None]] = {}
    ignored: dict[str, tuple[str, ...]] = {}
    for name, entry in raw.items():
        if not isinstance(entry, dict):
            raise bad(f"thing {str(name)[:60]!r} is no object")
        cats = {category: entry.get(category) for category in CATEGORIES}
        if any(value not in (True, False, None) for value in cats.values()):
            raise bad(f"thing {str(name)[:60]!r} has a category that is not true/false/null")
        evidence = entry.get("evidence", [])
        if not isinstance(evidence, list) or not all(isinstance(e, dict) for e in evidence):
            raise bad(f"thing {str(name)[:60]!r} has evidence that is no list of objects")
        things[normal(name)] = cats
        tasks = sorted({str(e.get("task")) for e in evidence if e.get("focus") == "ignored"})
        if tasks:
            ignored[normal(name)] = tuple(tasks)
    return Knowledge(things, source, ignored)


@lru_cache(maxsize=1)
def shipped() -> Knowledge:
    """The shipped file, read once."""
    return read()


def is_living(name: str) -> bool | None:
    """Whether the game said ``name`` is living (None: unknown)."""
    return shipped().is_living(name)


def is_plant(name: str) -> bool | None:
    return shipped().is_plant(name)


def is_animal(name: str) -> bool | None:
    return shipped().is_animal(name)


def categories(name: str) -> dict[str, bool | None]:
    """The four categories of a name (None where unknown)."""
    return shipped().categories(name)
