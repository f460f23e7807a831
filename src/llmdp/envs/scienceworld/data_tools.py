"""ScienceWorld's data tools (`llmdp data --rebuild`): remake ReAct's worked examples
(``react-examples``) from the gold paths of train variations (`react_build`)."""

from __future__ import annotations

from pathlib import Path

from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically

REBUILDS = ("react-examples",)


def rebuild(name: str, data: str | None, out: Path | None, seed: int | None) -> list[str]:
    """Remake one of `REBUILDS`."""
    if name not in REBUILDS:
        raise ConfigError(f"the scienceworld environment rebuilds no {name!r}: choose one of "
                          f"{', '.join(REBUILDS)}")
    return _react_examples(out, seed)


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
