"""Results files: append, read back, and repair a line cut short by a crash."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.errors import LLMDPError
from llmdp.run.records import (
    EpisodeResult,
    append_result,
    checked_result,
    read_results,
    repair,
    scan,
    write_results,
)


def _result(i: int, **kw) -> EpisodeResult:
    return EpisodeResult(game=f"valid_unseen/t/{i}", task_type="put", success=True, steps=i, **kw)


def test_append_and_read(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    for i in range(3):
        append_result(path, _result(i, llm_tokens=10 * i))
    results = read_results(path)
    assert [r.steps for r in results] == [0, 1, 2]
    assert results[2].llm_tokens == 20 and results[0].error is None


def test_truncated_last_line_is_skipped_and_repaired(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    append_result(path, _result(1))
    append_result(path, _result(2))
    text = path.read_text()
    path.write_text(text + text.splitlines()[0][:25])  # a crash mid-write
    assert len(read_results(path)) == 2
    assert repair(path) == 1
    assert path.read_text() == text
    append_result(path, _result(3))
    assert [r.steps for r in read_results(path)] == [1, 2, 3]


def test_repair_drops_garbage_lines_and_keeps_good_ones(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    write_results(path, [_result(1), _result(2)])
    path.write_text(path.read_text().replace("\n", "\n{oops\n", 1))
    assert repair(path) == 1
    assert [r.steps for r in read_results(path)] == [1, 2]
    assert repair(tmp_path / "absent.jsonl") == 0


def test_a_whole_record_without_its_newline_is_a_cut_line(tmp_path: Path) -> None:
    # A crash between the record and its newline leaves valid JSON: it is still cut short
    # (the next append would glue onto it), so it is not read and repair drops it.
    path = tmp_path / "results.jsonl"
    append_result(path, _result(1))
    good = path.read_bytes()
    path.write_bytes(good + _result(2).to_json().encode())
    found = scan(path)
    assert [r.steps for r in found.results] == [1]
    assert (found.damaged, found.duplicates) == (1, 0)
    assert repair(path) == 1
    assert path.read_bytes() == good
    append_result(path, _result(2))
    assert [r.steps for r in read_results(path)] == [1, 2]
    assert path.read_bytes().endswith(b"\n") and path.read_bytes().count(b"\n") == 2


def test_a_second_line_for_a_game_is_a_duplicate_and_the_first_is_kept(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    second = EpisodeResult(game="valid_unseen/t/2", task_type="put", success=False, steps=2)
    write_results(path, [_result(1), second])
    append_result(path, EpisodeResult(game=_result(1).game, task_type="put", success=False,
                                      steps=9))
    found = scan(path)
    assert (found.damaged, found.duplicates, found.dropped) == (0, 1, 1)
    assert [(r.steps, r.success) for r in found.results] == [(1, True), (2, False)]
    assert found.good_lines == path.read_bytes().split(b"\n")[:2]
    assert repair(path) == 1 and repair(path) == 0
    assert [r.steps for r in read_results(path)] == [1, 2]


GOOD = {"game": "g", "task_type": "put", "success": True, "steps": 3}


@pytest.mark.parametrize("change", [
    {"game": None}, {"task_type": 7}, {"agent": 1}, {"success": 1}, {"success": "true"},
    {"extra": []}, {"error": 5}, {"steps": -1}, {"steps": 2.0}, {"steps": True},
    {"llm_tokens": -3}, {"prompt_tokens": "9"}, {"completion_tokens": 1.5},
    {"planner_calls": -1}, {"seed": "1"}, {"seed": 1.0}, {"planner_s": True},
    {"planner_s": "0.5"}, {"wall_s": -0.1}, {"wall_s": float("inf")},
    {"planner_s": float("nan")}, {"steps": 10**400}, {"llm_tokens": 10**400},
    {"prompt_tokens": 10**13}, {"wall_s": 1.7e308}, {"planner_s": 1e10}, {"seed": 10**400},
    {"score": "100"}, {"score": True}, {"score": float("nan")}, {"score": 1e308},
    {"best_score": "100"}, {"best_score": False}, {"best_score": 101},
], ids=lambda change: "-".join(f"{k}={v!r}" for k, v in change.items()))
def test_a_field_of_the_wrong_type_or_range_is_no_record(change: dict) -> None:
    assert checked_result(GOOD) is not None
    assert checked_result({**GOOD, **change}) is None


@pytest.mark.parametrize("missing", ["game", "task_type", "success", "steps"])
def test_each_required_field_is_required(missing: str) -> None:
    assert checked_result({k: v for k, v in GOOD.items() if k != missing}) is None


def test_optional_fields_in_range_are_kept() -> None:
    data = {**GOOD, "llm_tokens": 0, "prompt_tokens": 5, "completion_tokens": 2,
            "planner_calls": 4, "planner_s": 0, "wall_s": 1.5, "error": "boom", "seed": -2,
            "agent": "react", "extra": {"k": 1}, "unknown_field": "ignored", "score": -100}
    result = checked_result(data)
    assert result == EpisodeResult(game="g", task_type="put", success=True, steps=3,
                                   prompt_tokens=5, completion_tokens=2, planner_calls=4,
                                   planner_s=0, wall_s=1.5, error="boom", seed=-2,
                                   agent="react", extra={"k": 1}, score=-100)
    assert checked_result([GOOD]) is None and checked_result("g") is None


def test_a_file_that_is_only_a_cut_line_holds_no_record(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    path.write_bytes(_result(1).to_json().encode())  # the first append, cut before its newline
    found = scan(path)
    assert (found.results, found.damaged, found.duplicates) == ([], 1, 0)
    assert repair(path) == 1 and path.read_bytes() == b""


def test_blank_lines_are_passed_over_not_the_end(tmp_path: Path) -> None:
    path = tmp_path / "results.jsonl"
    path.write_text(_result(1).to_json() + "\n\n   \n" + _result(2).to_json() + "\n")
    found = scan(path)
    assert [r.steps for r in found.results] == [1, 2] and found.dropped == 0


def test_a_result_line_is_canonical_json(tmp_path: Path) -> None:
    # Sorted keys: the same result is the same bytes, so run folders compare and diff cleanly.
    line = _result(1).to_json()
    assert list(json.loads(line)) == sorted(json.loads(line))
    assert line == json.dumps(json.loads(line), sort_keys=True)


def test_a_results_path_that_is_no_file_is_one_clear_error(tmp_path: Path) -> None:
    folder = tmp_path / "results.jsonl"
    folder.mkdir()
    with pytest.raises(LLMDPError) as caught:
        scan(folder)
    assert str(caught.value) == (f"{folder} is a folder, not a regular file: llmdp uses a run "
                                 "folder's files only as they are, never through a link; delete "
                                 "or move it (llmdp writes its own), or choose another --out")
    blocked = tmp_path / "a-file"
    blocked.write_text("")
    with pytest.raises(LLMDPError) as caught:
        scan(blocked / "results.jsonl")  # its folder is a file
    assert str(caught.value) == (f"cannot read {blocked / 'results.jsonl'} (Not a directory): "
                                 "delete or move it (llmdp writes its own), or choose another "
                                 "--out")


def test_a_results_file_that_cannot_be_read_is_one_clear_error(tmp_path: Path,
                                                                monkeypatch) -> None:
    """A plain file the process may not read (permission denied for a normal user; the tests
    run as root here, so the refusal is injected where the file is read)."""
    import errno

    path = tmp_path / "results.jsonl"
    path.write_text('{"game": "g"}\n')

    def refuse(name, *args, **kwargs):
        raise PermissionError(errno.EACCES, "Permission denied", str(name))

    monkeypatch.setattr("llmdp.files.os.open", refuse)
    with pytest.raises(LLMDPError) as caught:
        scan(path)
    assert str(caught.value) == (f"cannot read {path} (Permission denied): delete or move it "
                                 "(llmdp writes its own), or choose another --out")



def test_an_error_reason_is_kept_without_control_characters() -> None:
    """The reason quotes LLM answers and game text; the run's failure table shows it."""
    result = EpisodeResult(game="g", task_type="put", success=False, steps=0,
                           error="goal: bad \x1b]52;c;ZXZpbA==\x07answer\x1b[2J\nnext")
    assert result.error == "goal: bad answer next"
