"""`llmdp.evaluate`: the run loop from Python, returning the typed summary.json.

Real ALFWorld games, offline, in this process (one worker): the returned `Summary` is the run
folder's summary.json, typed; a second call resumes the folder; bad options raise llmdp's
errors (never SystemExit).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

import llmdp
from llmdp.errors import ConfigError, DataError
from llmdp.run.summary_types import Summary, TaskFigures


def _options(out: Path) -> dict:
    return {"out": str(out), "split": "valid_train", "limit": 2, "workers": 1,
            "sampler": "random", "selector": "shortest"}


def test_evaluate_returns_the_run_folders_summary_typed_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "run"
    summary = llmdp.evaluate(llmdp.RunConfig(**_options(out)), quiet=True)
    stored = json.loads((out / "summary.json").read_text())
    assert isinstance(summary, Summary)
    assert summary.to_dict() == stored
    assert summary.status == "finished" and summary.games.finished == 2
    assert summary.games.split == 200 and summary.games.selection == "spread"
    assert summary.task_types == ("clean", "cool", "examine", "heat", "put", "puttwo")
    assert isinstance(summary.tasks["clean"], TaskFigures)
    assert summary.overall.episodes == 2 == len((out / "results.jsonl").read_text().splitlines())
    assert summary.overall.won == stored["won"]["overall"]
    assert summary.success == stored["success"]["overall"]
    assert summary.tokens.total == 0 and summary.errors.total == 0
    assert summary.config["limit"] == 2 and summary.run == str(out)

    again = llmdp.evaluate(**_options(out), quiet=True)  # the same run: resumed, nothing played
    assert again.tasks == summary.tasks and again.games == summary.games
    assert len((out / "results.jsonl").read_text().splitlines()) == 2
    assert Summary.read(out) == again


@pytest.mark.parametrize(("options", "message"), [
    ({"n": 0}, "--n must be at least 1"),
    ({"limit": 3, "first": 3}, "choose games two ways"),
    ({"sampel": "random"}, "did you mean sampler"),
])
def test_bad_options_raise_llmdps_errors(tmp_path: Path, options: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        llmdp.evaluate(out=str(tmp_path / "run"), split="valid_train", quiet=True, **options)
    assert not (tmp_path / "run").exists()


def test_a_missing_data_folder_raises_a_data_error(tmp_path: Path) -> None:
    with pytest.raises(DataError):
        llmdp.evaluate(out=str(tmp_path / "run"), data=str(tmp_path / "none"), quiet=True)


def test_a_config_and_keywords_together_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="not both"):
        llmdp.evaluate(llmdp.RunConfig(out=str(tmp_path)), limit=2)


def test_a_damaged_summary_reads_as_one_data_error(tmp_path: Path) -> None:
    (tmp_path / "summary.json").write_text('{"format": "llmdp-summary/1"}')
    with pytest.raises(DataError, match="re-run `llmdp eval`"):
        Summary.read(tmp_path)
    with pytest.raises(DataError):
        Summary.read(tmp_path / "absent")


def test_a_summary_that_is_a_pipe_is_refused_without_hanging(tmp_path: Path) -> None:
    import os

    from llmdp.errors import UnsafeFileError

    os.mkfifo(tmp_path / "summary.json")
    with pytest.raises(UnsafeFileError, match="summary.json"):
        Summary.read(tmp_path)


def test_ctrl_c_writes_the_partial_summary_and_raises_keyboard_interrupt(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import llmdp.run.run as run_module
    from tests.run.test_run_endings import CtrlCAfterFirst, _Registry

    monkeypatch.setattr(run_module, "EXECUTORS", _Registry(CtrlCAfterFirst))
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        llmdp.evaluate(**_options(out), quiet=True)
    summary = Summary.read(out)
    assert summary.status == "interrupted" and summary.games.finished == 1


def test_scores_reasoning_repairs_and_cost_survive_the_typed_view(tmp_path: Path) -> None:
    """What ScienceWorld's scores and a priced reasoning model add to summary.json is in the
    typed summary too, and written back the same."""

    out = tmp_path / "run"
    data = llmdp.evaluate(split="valid_train", limit=1, out=str(out), quiet=True).to_dict()
    data = {**data, "score": {t: (50.0 if t == "overall" else None) for t in data["episodes"]},
            "tokens": {**data["tokens"], "reasoning": 7}, "goal_repairs": 2,
            "cost": {"total": 0.1, "per_episode": 0.1, "price_in": 1.0, "price_out": 2.0}}
    typed = Summary.from_dict(data)
    assert typed.to_dict() == data
    assert typed.overall.score == 50.0 and typed.tokens.reasoning == 7
    assert typed.goal_repairs == 2 and typed.cost["total"] == 0.1
