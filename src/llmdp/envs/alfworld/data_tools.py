"""ALFWorld's data tools: what the data folder holds, fitting the location prior, and
rebuilding the shipped files (`llmdp data`, `llmdp prior fit`), from train games only.

ALFWorld's games are downloaded (`alfworld-download`), not made: `describe` only counts them.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from rich.table import Table

from llmdp.errors import ConfigError, DataError
from llmdp.files import write_text_atomically

TRAIN = "train"
#: Where the planner benchmark's saved problems live (relative to the repository's root).
PLANNER_PROBLEMS = Path("benchmarks/planner_problems")


def describe(split: str | None, data: str | None, settings: str, workers: int | None) -> str:
    """Count the games of ``split`` (default: of every split present) in the data folder."""
    from llmdp.envs.alfworld import ENVIRONMENT

    if settings or workers is not None:
        raise ConfigError("ALFWorld's games are downloaded, not generated: drop --preset, "
                          "--settings and --workers (options of environments that make games)")
    folder = ENVIRONMENT.data_folder(data)
    counts = {}
    for name in [split] if split else ENVIRONMENT.splits:
        try:
            counts[name] = len(ENVIRONMENT.list_games(name, data))
        except DataError:
            if split:
                raise
    listed = ", ".join(f"{name} {n} games" for name, n in counts.items()) or "no splits"
    return (f"alfworld: games are downloaded, not generated (`alfworld-download`, or "
            f"--data DIR / $ALFWORLD_DATA); {folder} holds {listed}")


def fit_prior(split: str, data: str | None, out: Path | None, *, alpha: float | None,
              limit: int | None, force: bool) -> list[str]:
    """Fit the location prior on a split's games and write it (default: the shipped file)."""
    from llmdp.envs.alfworld import priors
    from llmdp.envs.alfworld.games import SPLITS, list_games, read_game_file
    from llmdp.sampling.location_prior import check_fit_split

    check_fit_split(split, force, is_train=split == TRAIN)
    if split not in SPLITS:
        raise ConfigError(f"unknown ALFWorld split {split!r}: choose one of {', '.join(SPLITS)}")
    if alpha is not None and alpha <= 0:
        raise ConfigError(f"--alpha must be positive (got {alpha})")
    if limit is not None and limit < 1:
        raise ConfigError(f"--limit must be at least 1 (got {limit})")
    games = list_games(split, data)[:limit]
    pairs = [(g.name, read_game_file(g.path)["pddl_problem"]) for g in games]
    prior = priors.fit(pairs, split, alpha=alpha)
    out = out or priors.default_path()
    write_text_atomically(out, prior.to_json())
    lines = []
    if prior.selection:
        scores = ", ".join(f"{a:g}: {v:.4f}" for a, v in sorted(prior.selection.items()))
        lines.append(f"held-out log-likelihood per alpha (floor-plan folds): {scores}")
    lines.append(f"wrote {out}: {len(prior.instances)} item classes from {len(games)} "
                 f"{split} games, alpha {prior.alpha:g}")
    return lines


def show_prior(item: str, scene: str | None, top: int, file: str | None) -> Table:
    """The prior's receptacle ranking for an item class, in a scene or one of each class."""
    from llmdp.envs.alfworld import priors
    from llmdp.envs.alfworld.names import to_pddl
    from llmdp.envs.alfworld.vocabulary import class_of, receptacle_types

    prior = priors.load(file)
    if scene:
        receptacles = [to_pddl(r.strip()) for r in scene.split(",") if r.strip()]
    else:
        receptacles = [f"{c}_1" for c in sorted(receptacle_types())]
    dist = prior.distribution(item, {r: class_of(r) for r in receptacles})
    note = "" if prior.known_item(item) else " (unknown item class: pooled back-off)"
    table = Table(title=f"where to look for a {item}{note}")
    table.add_column("receptacle")
    table.add_column("rate", justify="right")
    table.add_column("P(here)", justify="right")
    for r, p in sorted(dist.items(), key=lambda kv: -kv[1])[:top]:
        table.add_row(r, f"{prior.rate(item, class_of(r)):.3f}", f"{p:.3f}")
    return table


def rebuild(name: str, data: str | None, out: Path | None, seed: int | None) -> list[str]:
    """Remake one of the environment's `rebuilds` from the train games of ``data``."""
    builders: dict[str, Callable[[str | None, Path | None, int | None], list[str]]] = {
        "react-examples": _react_examples, "vocabulary": _vocabulary,
        "planner-problems": _planner_problems}
    if name not in builders:
        raise ConfigError(f"the alfworld environment rebuilds no {name!r}: choose one of "
                          f"{', '.join(builders)}")
    return builders[name](data, out, seed)


def _shipped(file_name: str) -> Path:
    from importlib import resources

    return Path(str(resources.files("llmdp.envs.alfworld").joinpath("data", file_name)))


def _react_examples(data: str | None, out: Path | None, seed: int | None) -> list[str]:
    from llmdp.envs.alfworld import react_build
    from llmdp.envs.alfworld.react_examples import EXAMPLES_FILE

    payload, log = react_build.build(data, 0 if seed is None else seed)
    out = out or _shipped(EXAMPLES_FILE)
    write_text_atomically(out, react_build.to_json(payload))
    return [*log, f"wrote {out}"]


def _vocabulary(data: str | None, out: Path | None, seed: int | None) -> list[str]:
    from llmdp.envs.alfworld import vocabulary_build
    from llmdp.envs.alfworld.games import resolve_data_dir

    _no_seed(seed, "vocabulary")
    vocabulary = vocabulary_build.build(resolve_data_dir(data))
    out = out or _shipped("vocabulary.json")
    write_text_atomically(out, vocabulary_build.to_json(vocabulary))
    counts, *found = vocabulary_build.summary(vocabulary)
    return [f"wrote {out}: {counts}", *found]


def _planner_problems(data: str | None, out: Path | None, seed: int | None) -> list[str]:
    from llmdp.envs.alfworld.games import resolve_data_dir
    from llmdp.envs.alfworld.scenes import benchmark_problems, write_problems

    problems = benchmark_problems(resolve_data_dir(data), seed=3 if seed is None else seed)
    out = out or PLANNER_PROBLEMS
    write_problems(out, problems)
    return [f"wrote {len(problems)} problems to {out}"]


def _no_seed(seed: int | None, name: str) -> None:
    if seed is not None:
        raise ConfigError(f"--seed means nothing to --rebuild {name} (it reads every train "
                          "game): drop it")
