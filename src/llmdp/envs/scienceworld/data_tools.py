"""ScienceWorld's data tools (`llmdp data --rebuild`): remake the find tasks' knowledge file
(``knowledge``) from the game's answers on train variations (`knowledge_learn`), and ReAct's
worked examples (``react-examples``) from the gold paths of train variations (`react_build`)."""

from __future__ import annotations

import logging
import time
from pathlib import Path

from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically

REBUILDS = ("knowledge", "react-examples", "house-map", "lifespan")
REPEATS = 2  # each (find task, name) is asked in this many variations
LOG = logging.getLogger(__name__)


def rebuild(name: str, data: str | None, out: Path | None, seed: int | None) -> list[str]:
    """Remake one of `REBUILDS`. For ``knowledge``, ``seed`` shifts which task plays which
    train variation (`knowledge_build.default_plan`'s offset; default 0)."""
    if name not in REBUILDS:
        raise ConfigError(f"the scienceworld environment rebuilds no {name!r}: choose one of "
                          f"{', '.join(REBUILDS)}")
    if name == "react-examples":
        return _react_examples(out, seed)
    if name == "house-map":
        return _house_map(out)
    if name == "lifespan":
        return _lifespan(out)
    return _knowledge(out, 0 if seed is None else seed)


def _house_map(out: Path | None) -> list[str]:
    """The doors of two train variations of each task (the first, and the one a quarter in)."""
    import json

    from llmdp.envs.scienceworld.games import TASKS
    from llmdp.envs.scienceworld.house_map import default_path, learn

    payload = learn((task.name, index) for task in TASKS
                    for index in (0, task.variations // 4))
    out = out or default_path()
    write_text_atomically(out, json.dumps(payload, indent=1, sort_keys=True) + "\n")
    return [f"wrote {out}: {len(payload['doors'])} doors, from "
            f"{len(payload['source']['variations'])} train variations"]


def _lifespan(out: Path | None) -> list[str]:
    """7-1 / 7-2's lifespan tiers from focus answers on every train variation."""
    from llmdp.envs.scienceworld import jvm
    from llmdp.envs.scienceworld.families import lifespan_learn as learner

    start = time.perf_counter()
    rows = learner.learn(jvm.shared(), learner.default_plan(), log=LOG.info)
    payload = learner.build(rows, time.perf_counter() - start)
    out = out or learner.default_path()
    write_text_atomically(out, learner.to_json(payload))
    tiers = [a["tier"] for a in payload["animals"].values()]
    return [f"wrote {out}: {len(tiers)} animals, {sum(t is not None for t in tiers)} with a "
            f"tier, from {len(rows)} train variations ({payload['source']['probes']} probes)"]


def _knowledge(out: Path | None, offset: int) -> list[str]:
    from llmdp.envs.scienceworld import jvm
    from llmdp.envs.scienceworld.knowledge import default_path
    from llmdp.envs.scienceworld.knowledge_build import build, default_plan, to_json
    from llmdp.envs.scienceworld.knowledge_learn import learn

    plan = default_plan(offset=offset)
    start = time.perf_counter()
    probes, sightings = learn(jvm.shared(), plan, repeats=REPEATS, log=LOG.info)
    payload = build(probes, sightings, plan, time.perf_counter() - start)
    out = out or default_path()
    write_text_atomically(out, to_json(payload))
    things = payload["things"]
    known = sum(any(e[c] is not None for c in payload["categories"]) for e in things.values())
    return [f"wrote {out}: {len(things)} names seen, {known} with a category, from "
            f"{len(plan)} train variations ({len(probes)} probes, "
            f"{payload['source']['seconds']:.0f} s)"]


def _react_examples(out: Path | None, seed: int | None) -> list[str]:
    from llmdp.envs.scienceworld import react_build
    from llmdp.envs.scienceworld.react_examples import examples_path

    if seed is not None:
        raise ConfigError("--seed means nothing to react-examples: its train variations are "
                          "chosen per topic (react_build.SPECS)")
    payload = react_build.build_file()
    out = out or examples_path()
    write_text_atomically(out, react_build.to_json(payload))
    examples = payload["examples"]
    steps = sum(1 for e in examples for kind, _, _ in e["turns"] if kind == "act")
    return [f"wrote {out}: {len(examples)} examples ({steps} game steps) from train variations "
            f"{', '.join(e['game'].split('/', 1)[1] for e in examples)}"]
