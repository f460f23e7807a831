"""A run folder someone damaged: numbers no float holds, a summary nested too deep, control
characters in a label. `llmdp report` answers with a table or one line, never a traceback, and
nothing it prints moves the cursor, retitles the window or writes the clipboard."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.run.run_folder import RunFolder
from tests.report.conftest import LLMDP_RUNS


def _edit_results(run: Path, **values) -> None:
    lines = [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines()]
    (run / "results.jsonl").write_text("".join(json.dumps({**line, **values}) + "\n"
                                               for line in lines))


@pytest.mark.parametrize("values", [{"steps": 10**400}, {"llm_tokens": 10**400},
                                    {"wall_s": 1.7e308}], ids=lambda v: next(iter(v)))
def test_numbers_out_of_range_are_damaged_lines_not_a_traceback(run_copy, tmp_path: Path,
                                                                capsys, values) -> None:
    run = run_copy(LLMDP_RUNS[0])
    (run / "summary.json").unlink(missing_ok=True)
    _edit_results(run, **values)
    assert llmdp(["report", str(run), "--html", str(tmp_path / "r.html")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert "no readable episode" in err and "number out of range" in err


def test_one_line_out_of_range_leaves_the_others_reported(run_copy, tmp_path: Path,
                                                          capsys) -> None:
    run = run_copy(LLMDP_RUNS[0])
    lines = (run / "results.jsonl").read_text().splitlines()
    first = {**json.loads(lines[0]), "wall_s": 1.7e308}
    (run / "results.jsonl").write_text("\n".join([json.dumps(first), *lines[1:]]) + "\n")
    assert llmdp(["report", str(run), "--html", str(tmp_path / "r.html")]) == 0
    assert "left out 1 damaged" in capsys.readouterr().err


def test_a_summary_nested_too_deep_is_no_summary(tmp_path: Path) -> None:
    (tmp_path / "summary.json").write_text("[" * 200_000 + "]" * 200_000)
    assert RunFolder(tmp_path).read_summary() == {}


def test_control_characters_in_a_label_never_reach_the_terminal(run_copy, tmp_path: Path,
                                                                capsys) -> None:
    run = run_copy(LLMDP_RUNS[0])
    config = json.loads((run / "config.json").read_text())
    config["label"] = "\x1b[2J\x1b[Hmine\x1b]0;title\x07 \x1b]52;c;ZXZpbA==\x07run\x07"
    (run / "config.json").write_text(json.dumps(config))
    lines = [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines()]
    lines[0].update(task_type="pu\x1b[31mt", error="boom\x1b]0;x\x07", success=False)
    (run / "results.jsonl").write_text("".join(json.dumps(line) + "\n" for line in lines))
    for extra in ([], ["--format", "markdown"], ["--html", str(tmp_path / "r.html")]):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            assert llmdp(["report", str(run), *extra]) == 0
        said = capsys.readouterr()
        assert "mine run" in said.out
        assert not any(c in said.out + said.err for c in "\x1b\x07"), said
        assert not [w for w in caught if "Glyph" in str(w.message)]  # matplotlib's, with ESC
    assert "\x1b" not in (tmp_path / "r.html").read_text()
