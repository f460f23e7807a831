"""Row names for tables: a short label from a run's configuration, made unique across rows.

A label (or the folder name in its place) is someone's text: it is made `printable` here, once,
before any table, terminal or plot shows it.
"""

from __future__ import annotations

import json
from collections.abc import Sequence

from llmdp.printable import printable


def config_label(config: dict, fallback: str = "run") -> str:
    """A short name for a configuration: "LLM-DP (offline, random, n=3)", "ReAct (gpt-4o)"."""
    return printable(_label(config, fallback), lines=False)


def _label(config: dict, fallback: str) -> str:
    if not config:
        return fallback
    if config.get("label"):
        return str(config["label"])
    agent = str(config.get("agent", "llmdp"))
    if agent == "react":
        return f"ReAct ({config['model']})" if config.get("model") else "ReAct"
    parts: list[str] = []
    language = config.get("language")
    if language == "llm":
        parts.append(str(config.get("model") or "llm"))
    elif language:
        parts.append(str(language))
    if config.get("sampler"):
        parts.append(str(config["sampler"]))
    if config.get("selector") and config["selector"] != "shortest":
        parts.append(str(config["selector"]))
    if config.get("n") is not None:
        parts.append(f"n={config['n']}")
    if config.get("fallback") is False:
        parts.append("no fallback")
    name = "LLM-DP" if agent == "llmdp" else agent
    return f"{name} ({', '.join(parts)})" if parts else name


def unique_labels(configs: Sequence[dict], fallbacks: Sequence[str]) -> list[str]:
    """Config labels, with the keys that tell apart rows that would share a label appended."""
    labels = [config_label(c, fallback=name) for c, name in zip(configs, fallbacks, strict=True)]
    result = list(labels)
    for label in set(labels):
        same = [i for i, other in enumerate(labels) if other == label]
        if len(same) < 2:
            continue
        keys = sorted({k for i in same for k in configs[i]})
        differing = [k for k in keys if len({_text(configs[i].get(k)) for i in same}) > 1]
        for i in same:
            extra = "; ".join(f"{k}={_text(configs[i][k])}" for k in differing
                              if configs[i].get(k) is not None)  # no "games=null"
            extra = extra or fallbacks[i]
            result[i] = f"{label} [{printable(extra, lines=False)}]"
    return result


def _text(value: object) -> str:
    return value if isinstance(value, str) else json.dumps(value, sort_keys=True, default=str)
