"""Where things start: per-instance location rates of item classes, learned from train games only.

The statistic is a per-instance rate, not a class share: a kitchen with 12 cabinets must not give
each cabinet the whole "cabinet" mass. For item class o and receptacle class c,

    rate(o, c) = (found(o, c) + alpha * base(c)) / (instances(o, c) + alpha)

where found(o, c) counts the instances of c that hold at least one o, and instances(o, c) the
instances of c, both over the train games whose scene contains an o. ``base(c)`` (the same ratio
pooled over all item classes) smooths pairs seen rarely or never together, and is the back-off
for an item class never seen in train; an unknown receptacle class backs off to the item's own
pooled rate. ``alpha`` is chosen at fit time by held-out likelihood on train, grouped by floor
plan so that held-out scenes are unseen scenes, as in valid_unseen.

One more fact is learned per task type: how often a target starts in its own goal
receptacle's class, against what the rates predict. ALFRED never starts a put task already
done (no mug in the coffeemachine of "put a mug in coffeemachine"), so `goal_factor` is near 0
there and near 1 for clean/heat/cool tasks; the sampler applies it when it knows the goal.

This module is the model and its fitting math, for any environment whose scenes are "place
instances of classes, and which places hold each item class"; ALFWorld's scenes, task kinds and
shipped file (``envs/alfworld/data/priors.json``, ``llmdp prior fit --split train``) are in
`llmdp.envs.alfworld.priors`.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from llmdp.errors import ConfigError, DataError
from llmdp.versioned_json import read_versioned_json

FORMAT = "llmdp-location-priors"
VERSION = 1
ALPHAS = (0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0)  # smoothing strengths tried at fit time
FOLDS = 5
FIX = "rebuild it with `llmdp prior fit --split train`"


def check_fit_split(split: str, force: bool, *, is_train: bool) -> None:
    """Refuse to learn from evaluation games unless told to: a prior fitted on them leaks
    them into the agent (``force`` is for experiments, never a shipped file)."""
    if not is_train and not force:
        raise ConfigError(
            f"refusing to fit the prior on split {split!r}: its games are for evaluation, and "
            "a prior fitted on them leaks them into the agent; use --split train, or add "
            "--force for an experiment (never ship that file)"
        )


@dataclass(frozen=True)
class Scene:
    """One game's starting layout: receptacle instances by class, and where each item class is."""

    receptacles: Mapping[str, str]  # receptacle instance -> class
    placed: Mapping[str, frozenset[str]]  # item class -> receptacle instances holding one

    def instances(self) -> Counter[str]:
        """How many instances of each receptacle class the scene has."""
        return Counter(self.receptacles.values())


@dataclass
class Counts:
    """found[o][c] and instances[o][c] summed over scenes (see the module docstring)."""

    found: dict[str, Counter[str]] = field(default_factory=lambda: defaultdict(Counter))
    instances: dict[str, Counter[str]] = field(default_factory=lambda: defaultdict(Counter))

    def add(self, scene: Scene) -> None:
        sizes = scene.instances()
        for item, holders in scene.placed.items():
            self.instances[item].update(sizes)
            self.found[item].update(scene.receptacles[r] for r in holders)


@dataclass(frozen=True)
class LocationPrior:
    """Smoothed per-instance rates rate(item class, receptacle class); see the module docstring."""

    found: Mapping[str, Mapping[str, int]]
    instances: Mapping[str, Mapping[str, int]]
    alpha: float
    source: Mapping[str, object] = field(default_factory=dict)
    selection: Mapping[str, float] = field(default_factory=dict)  # alpha -> held-out log-lik
    # task kind -> (instances of the goal's receptacle class holding a target at the start,
    # how many the unconditional rates expect): ALFRED never starts a put task already done.
    goal_counts: Mapping[str, tuple[float, float]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.alpha <= 0:
            raise DataError(f"location prior smoothing alpha must be positive, got {self.alpha}")
        base_k: Counter[str] = Counter()
        base_m: Counter[str] = Counter()
        for item, per in self.instances.items():
            base_m.update(per)
            base_k.update(self.found.get(item, {}))
        total_k, total_m = sum(base_k.values()), sum(base_m.values())
        if total_m == 0 or total_k == 0:
            raise DataError(f"location prior has no observations: {FIX}")
        object.__setattr__(self, "_global", total_k / total_m)
        object.__setattr__(
            self, "_base", {c: (base_k[c] + self._global) / (m + 1) for c, m in base_m.items()}
        )
        item_rates = {}
        for item, per in self.instances.items():
            k, m = sum(self.found.get(item, {}).values()), sum(per.values())
            item_rates[item] = (k + self._global) / (m + 1)
        object.__setattr__(self, "_item", item_rates)

    # ----- queries -----

    def goal_factor(self, kind: str) -> float:
        """How much likelier (below 1: rarer) a target starts in its goal receptacle's class."""
        found, expected = self.goal_counts.get(kind, (0.0, 0.0))
        return (found + 1) / (expected + 1)

    def known_item(self, item: str) -> bool:
        """Whether train games ever showed where this item class starts."""
        return item in self.instances

    def base_rate(self, receptacle: str) -> float:
        """P(an instance of this receptacle class holds a given item), pooled over items."""
        return self._base.get(receptacle, self._global)  # type: ignore[attr-defined]

    def rate(self, item: str, receptacle: str) -> float:
        """P(one instance of receptacle class ``receptacle`` holds an ``item``), smoothed."""
        per_m = self.instances.get(item)
        if per_m is None:  # item never seen in train: what any item does in this receptacle
            return self.base_rate(receptacle)
        if receptacle not in self._base:  # type: ignore[attr-defined]
            return self._item[item]  # type: ignore[attr-defined]
        k = self.found.get(item, {}).get(receptacle, 0)
        m = per_m.get(receptacle, 0)
        return (k + self.alpha * self.prior_mean(item, receptacle)) / (m + self.alpha)

    def prior_mean(self, item: str, receptacle: str) -> float:
        """What rate(item, receptacle) shrinks towards: the receptacle's pooled rate.

        (An item-popularity x receptacle-capacity mean scored within 0.002 nats of it in mean
        held-out log-likelihood on train floor-plan folds, so the simpler pooled rate is kept.)
        """
        return self.base_rate(receptacle)

    def weights(self, item: str, receptacles: Mapping[str, str]) -> dict[str, float]:
        """Unnormalised per-instance weights for ``item`` over receptacle instance -> class."""
        return {r: self.rate(item, c) for r, c in receptacles.items()}

    def distribution(self, item: str, receptacles: Mapping[str, str]) -> dict[str, float]:
        """P(the ``item`` sought is in receptacle r), over the given receptacle instances."""
        weights = self.weights(item, receptacles)
        total = sum(weights.values())
        return {r: w / total for r, w in weights.items()} if total > 0 else {}

    # ----- storage -----

    def to_json(self) -> str:
        """The file's text: a small header, then one line per item class (readable diffs)."""
        header = {
            "format": FORMAT,
            "version": VERSION,
            "source": dict(self.source),
            "alpha": self.alpha,
            "selection": {str(a): round(v, 5) for a, v in sorted(self.selection.items())},
            "goal_counts": {k: [round(f, 3), round(e, 3)] for k, (f, e)
                            in sorted(self.goal_counts.items())},
        }
        lines = [f"{json.dumps(k)}: {json.dumps(v, sort_keys=True)}," for k, v in header.items()]
        items = [
            f"  {json.dumps(item)}: " + json.dumps(
                {c: [int(self.found.get(item, {}).get(c, 0)), int(m)]
                 for c, m in sorted(per.items())})
            for item, per in sorted(self.instances.items())
        ]
        return "{\n" + "\n".join(lines) + '\n"items": {\n' + ",\n".join(items) + "\n}}\n"

    @classmethod
    def from_json(cls, text: str, where: str = "location prior") -> LocationPrior:
        data = read_versioned_json(text, where, format=FORMAT, version=VERSION, fix=FIX)
        try:
            items = data["items"]
            found = {i: {c: int(km[0]) for c, km in per.items()} for i, per in items.items()}
            inst = {i: {c: int(km[1]) for c, km in per.items()} for i, per in items.items()}
            selection = {float(a): float(v) for a, v in data.get("selection", {}).items()}
            goal = {k: (float(v[0]), float(v[1])) for k, v in data.get("goal_counts", {}).items()}
            return cls(found, inst, float(data["alpha"]), data.get("source", {}), selection, goal)
        except (KeyError, TypeError, ValueError, IndexError) as exc:
            raise DataError(f"{where} is malformed ({type(exc).__name__}: {exc}): {FIX}") from None


# ----- fitting -----


def scene_group(game_name: str) -> str:
    """The floor plan a game is set in (``.../pick_and_place_simple-Mug-None-Desk-308/...``)."""
    task = game_name.rstrip("/").split("/")[-2] if "/" in game_name else game_name
    return task.rsplit("-", 1)[-1]


def count(scenes: Iterable[Scene]) -> Counts:
    """found and instances summed over scenes."""
    counts = Counts()
    for scene in scenes:
        counts.add(scene)
    return counts


def held_out_loglik(train: Counts, test: Sequence[Scene], alpha: float) -> tuple[float, int]:
    """Sum of log P(true receptacle instance) of every placed item in ``test``, and how many."""
    prior = LocationPrior(train.found, train.instances, alpha)
    total, n = 0.0, 0
    for scene in test:
        for item, holders in scene.placed.items():
            dist = prior.distribution(item, scene.receptacles)
            for r in holders:
                # Each holder is one place the agent could find the item: its mass among all.
                total += math.log(max(dist.get(r, 0.0), 1e-12))
                n += 1
    return total, n


def choose_alpha(scenes: Sequence[Scene], groups: Sequence[str]) -> dict[float, float]:
    """Mean held-out log-likelihood per alpha, folds grouped by floor plan."""
    plans = sorted(set(groups))
    fold_of = {g: i % FOLDS for i, g in enumerate(plans)}
    scores = {}
    for alpha in ALPHAS:
        total, n = 0.0, 0
        for fold in range(FOLDS):
            train = count(s for s, g in zip(scenes, groups, strict=True) if fold_of[g] != fold)
            test = [s for s, g in zip(scenes, groups, strict=True) if fold_of[g] == fold]
            t, k = held_out_loglik(train, test, alpha)
            total, n = total + t, n + k
        scores[alpha] = total / max(n, 1)
    return scores


def fit_counts(scenes: Sequence[tuple[str, Scene]], groups: Sequence[str], split: str,
               alpha: float | None = None) -> LocationPrior:
    """The prior of (game name, scene) pairs; alpha by held-out likelihood over ``groups``
    (one per scene: games of one group, a floor plan, are held out together)."""
    if not scenes:
        raise DataError("no games to fit the location prior on: check --split and --data")
    plain = [scene for _, scene in scenes]
    selection: dict[float, float] = {}
    if alpha is None:
        selection = choose_alpha(plain, groups)
        alpha = max(selection, key=lambda a: (selection[a], -a))
    counts = count(plain)
    digest = hashlib.sha256("\n".join(sorted(name for name, _ in scenes)).encode()).hexdigest()
    source = {"split": split, "games": len(scenes), "games_sha256": digest[:16]}
    return LocationPrior(
        {i: dict(c) for i, c in counts.found.items()},
        {i: dict(c) for i, c in counts.instances.items()},
        alpha, source, selection,
    )
