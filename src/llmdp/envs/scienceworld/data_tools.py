"""ScienceWorld's data tools (`llmdp data --rebuild`): remake the find tasks' knowledge file
(``knowledge``) from the game's answers on train variations (`knowledge_learn`)."""

from __future__ import annotations

import logging
import time
from pathlib import Path

from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically

REBUILDS = ("knowledge",)
REPEATS = 2  # each (find task, name) is asked in this many variations
LOG = logging.getLogger(__name__)


def rebuild(name: str, data: str | None, out: Path | None, seed: int | None) -> list[str]:
    """Remake one of `REBUILDS`. ``seed`` shifts which task plays which train variation
    (`knowledge_build.default_plan`'s offset; default 0)."""
    if name not in REBUILDS:
        raise ConfigError(f"the scienceworld environment rebuilds no {name!r}: choose one of "
                          f"{', '.join(REBUILDS)}")
    return _knowledge(out, 0 if seed is None else seed)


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
