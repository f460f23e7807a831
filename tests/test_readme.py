"""The README's Python API example runs as written, on a real game."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.DOTALL)


def test_the_python_api_example_runs(capsys) -> None:
    block = python_blocks(README.read_text(encoding="utf-8"))[0]
    exec(compile(block, str(README), "exec"), {"__name__": "readme"})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "True 9 None"  # the first valid_train game, won in 9 steps at seed 1
    assert lines[1].startswith("{'kind': 'end', 'success': True")


def test_the_evaluate_and_gymnasium_examples_run(tmp_path, monkeypatch, capsys) -> None:
    """(In a temporary folder: the evaluate example writes runs/notebook.)"""
    monkeypatch.chdir(tmp_path)
    evaluate, gym = python_blocks(README.read_text(encoding="utf-8"))[1:]
    exec(compile(evaluate, str(README), "exec"), {"__name__": "readme"})
    exec(compile(gym, str(README), "exec"), {"__name__": "readme"})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "finished 2 1.0"
    assert lines[1].endswith("'overall': 2}")
    assert lines[2] == "0.0 False False 1"


def test_version_is_the_package_s() -> None:
    from importlib import metadata

    import llmdp

    assert llmdp.__version__ == metadata.version("llmdp")


def test_the_summary_json_example_has_the_fields_a_run_writes() -> None:
    import json

    from llmdp.config import RunConfig
    from llmdp.envs.alfworld import ENVIRONMENT
    from llmdp.report.figures import Run
    from llmdp.run.records import EpisodeResult
    from llmdp.run.summary import run_context, run_summary

    (block,) = re.findall(r"```json\n(.*?)```", README.read_text(encoding="utf-8"), re.DOTALL)
    example = json.loads(block)
    config = RunConfig(out="runs/x", data="/data")
    games = ENVIRONMENT.list_games("valid_unseen")[:2]
    results = tuple(EpisodeResult(game=g.name, task_type=g.task_type, success=True, steps=5)
                    for g in games)
    context = run_context(config, ENVIRONMENT, 134, games, "finished", "t0", 1.0)
    real = run_summary(Run(None, {}, results), ENVIRONMENT.task_types, context)
    assert list(example) == list(real)
    for part in ("games", "tokens", "errors", "wall_s", "provenance"):
        assert set(example[part]) == set(real[part]), part
    assert set(example["provenance"]["versions"]) == set(real["provenance"]["versions"])
    assert set(example["provenance"]["host"]) == set(real["provenance"]["host"])
