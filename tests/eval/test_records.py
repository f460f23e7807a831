"""Results files: append, read back, and repair a line cut short by a crash."""

from __future__ import annotations

from pathlib import Path

from llmdp.eval.records import EpisodeResult, append_result, read_results, repair, write_results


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
