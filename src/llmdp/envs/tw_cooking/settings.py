"""CookingWorld settings (`tw-make tw-cooking` options), their named presets, and the splits.

A `CookingSettings` is what TextWorld's generator is given; its `slug` names the cache folder
(``r3-t2-g12-open-cook-cut-drop``), so two spellings of the same settings share their games.
Splits are seed ranges: `test`, `dev`, `train`, or ``seeds:201-300`` / ``seeds:7`` /
``seeds:1,5,9`` for any other.
"""

from __future__ import annotations

import re
from dataclasses import asdict, dataclass
from typing import Any

from llmdp.errors import ConfigError
from llmdp.numbers import is_whole_number

GO_CHOICES = (1, 6, 9, 12)  # TextWorld's: rooms in the house
MAX_RECIPE = 5
SKILLS = ("open", "cook", "cut", "drop")  # the boolean settings, in the slug's order
KEYS = ("recipe", "take", "go", *SKILLS)
SLUG = re.compile(r"r([0-9]+)-t([0-9]+)-g([0-9]+)((?:-[a-z]+)*)")


@dataclass(frozen=True)
class CookingSettings:
    """One difficulty setting of CookingWorld (see `tw-make tw-cooking --help`)."""

    recipe: int = 1  # ingredients in the recipe
    take: int = 0  # of them to be found in the house (the rest are held at the start)
    go: int = 1  # rooms
    open: bool = False  # doors and containers start closed
    cook: bool = False  # ingredients need cooking
    cut: bool = False  # ingredients need cutting
    drop: bool = False  # a limited inventory

    def __post_init__(self) -> None:
        if not 1 <= self.recipe <= MAX_RECIPE:
            raise ConfigError(f"tw-cooking recipe={self.recipe}: choose 1 to {MAX_RECIPE}")
        if not 0 <= self.take <= self.recipe:
            raise ConfigError(f"tw-cooking take={self.take}: choose 0 to recipe ({self.recipe})")
        if self.go not in GO_CHOICES:
            raise ConfigError(
                f"tw-cooking go={self.go}: choose one of {', '.join(map(str, GO_CHOICES))}"
            )

    @property
    def slug(self) -> str:
        """A stable, file-name-safe name: ``r3-t2-g12-open-cook-cut-drop``."""
        skills = [name for name in SKILLS if getattr(self, name)]
        return "-".join([f"r{self.recipe}", f"t{self.take}", f"g{self.go}", *skills])

    def flags(self) -> str:
        """The same settings as `tw-make tw-cooking` options (for people)."""
        skills = [f"--{name}" for name in SKILLS if getattr(self, name)]
        return " ".join([f"--recipe {self.recipe}", f"--take {self.take}", f"--go {self.go}",
                         *skills])

    def for_textworld(self) -> dict[str, Any]:
        """The ``settings`` mapping of `textworld.challenges.tw_cooking.make`, with tw-make's
        defaults for what llmdp does not vary (one recipe seed, foods from every split)."""
        return {**asdict(self), "recipe_seed": 0, "split": None}


#: Named presets; "hard" is the issue's (and the anchor's) setting.
PRESETS: dict[str, CookingSettings] = {
    "hard": CookingSettings(recipe=3, take=2, go=12, open=True, cook=True, cut=True, drop=True),
    "medium": CookingSettings(recipe=2, take=1, go=6, open=True, cook=True, cut=True, drop=True),
    "small": CookingSettings(recipe=1, take=1, go=1, open=True, cook=True, cut=True),
}
DEFAULT_PRESET = "hard"

SETTINGS_HELP = (
    f"a preset ({', '.join(PRESETS)}), key=value pairs such as "
    "'recipe=2,take=1,go=6,open,cook,cut,drop', tw-make options such as "
    "'--recipe 2 --take 1 --go 6 --open --cook --cut --drop', or a slug such as "
    "'r2-t1-g6-open-cook-cut-drop'"
)


def parse_settings(text: str | CookingSettings) -> CookingSettings:
    """A preset name, ``key=value`` pairs, tw-make options or a slug -> settings."""
    if isinstance(text, CookingSettings):
        return text
    spec = str(text).strip()
    if spec in PRESETS:
        return PRESETS[spec]
    if not spec:
        raise ConfigError(f"empty tw-cooking settings: pass {SETTINGS_HELP}")
    if match := SLUG.fullmatch(spec):
        pairs = [("recipe", match[1]), ("take", match[2]), ("go", match[3])]
        pairs += [(skill, "") for skill in match[4].split("-") if skill]
    elif spec.startswith("--"):
        pairs = _flag_pairs(spec)
    else:
        pairs = [tuple(part.strip().partition("=")[::2]) for part in spec.split(",")]
    return _from_pairs(spec, pairs)


def _flag_pairs(spec: str) -> list[tuple[str, str]]:
    """``--recipe 2 --open`` -> [("recipe", "2"), ("open", "")]."""
    pairs: list[tuple[str, str]] = []
    for token in spec.split():
        if token.startswith("--"):
            key, _, value = token[2:].partition("=")
            pairs.append((key, value))
        elif pairs and not pairs[-1][1]:
            pairs[-1] = (pairs[-1][0], token)
        else:
            raise ConfigError(f"tw-cooking settings {_shown(spec)}: stray value {token!r}; "
                              f"pass {SETTINGS_HELP}")
    return pairs


def _from_pairs(spec: str, pairs: list[tuple[str, str]]) -> CookingSettings:
    values: dict[str, Any] = {}
    for key, value in pairs:
        key = key.strip().lower()
        if key not in KEYS:
            raise ConfigError(f"tw-cooking settings {_shown(spec)}: unknown key {_shown(key)}; "
                              f"the keys are {', '.join(KEYS)} "
                              "(e.g. 'recipe=2,take=1,go=6,open,cook')")
        if key in SKILLS:
            if value.strip().lower() not in ("", "true", "yes", "1"):
                raise ConfigError(f"tw-cooking settings {_shown(spec)}: {key} is a switch; write "
                                  f"'{key}' to turn it on, leave it out to turn it off")
            values[key] = True
        elif not is_whole_number(value.strip()):
            raise ConfigError(f"tw-cooking settings {_shown(spec)}: {key} needs a whole number "
                              f"(e.g. {key}=1)")
        else:
            values[key] = int(value.strip())
    return CookingSettings(**values)


def _shown(text: str, limit: int = 40) -> str:
    """``text`` quoted for a message, cut to ``limit`` characters (a 5000-digit value is not
    echoed whole)."""
    return repr(text if len(text) <= limit else text[:limit] + "...")


def settings_name(settings: CookingSettings) -> str:
    """The preset's name if the settings are a preset's, else their slug (games' names)."""
    return next((name for name, preset in PRESETS.items() if preset == settings), settings.slug)


# ----- splits: seed ranges -----

SPLITS: dict[str, range] = {
    "test": range(1, 101),
    "dev": range(1001, 1101),
    "train": range(10001, 10501),
}
DEFAULT_SPLIT = "test"
SEEDS_PREFIX = "seeds:"
MAX_SEED = 2**32 - 1  # numpy's RandomState takes seeds below 2**32
MAX_SPLIT_GAMES = 100_000
SPLIT_HELP = (
    f"{', '.join(f'{n} (seeds {r.start}-{r.stop - 1})' for n, r in SPLITS.items())}, or "
    "seeds:A-B, seeds:N or seeds:A,B,C"
)


def split_seeds(split: str) -> list[int]:
    """The seeds of a split, sorted and without repeats; ConfigError naming the choices."""
    name = str(split).strip()
    if name in SPLITS:
        return list(SPLITS[name])
    if not name.startswith(SEEDS_PREFIX):
        raise ConfigError(f"unknown tw-cooking split {_shown(name)}: choose {SPLIT_HELP}")
    seeds: set[int] = set()
    for part in name[len(SEEDS_PREFIX):].split(","):
        match = re.fullmatch(r"\s*([0-9]{1,18})\s*(?:-\s*([0-9]{1,18})\s*)?", part)
        if not match:
            raise ConfigError(f"tw-cooking split {_shown(name)}: {_shown(part.strip())} is not a "
                              "seed or a range; write seeds:201-300, seeds:7 or seeds:1,5,9")
        low, high = int(match[1]), int(match[2] or match[1])
        if low > high or high > MAX_SEED:
            raise ConfigError(f"tw-cooking split {_shown(name)}: seeds go from 0 to {MAX_SEED}, "
                              f"low to high (got {_shown(part.strip())})")
        if len(seeds) + high - low >= MAX_SPLIT_GAMES:
            raise ConfigError(f"tw-cooking split {_shown(name)} has over {MAX_SPLIT_GAMES} games: "
                              "choose a smaller range")
        seeds.update(range(low, high + 1))
    return sorted(seeds)
