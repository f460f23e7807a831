"""Untrusted text (labels, model names, task types, paths) reaches rich and matplotlib as text:
never as markup (`[/]`) or mathtext (`$\\foo$`), so it can neither break nor restyle output."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.cli import main as llmdp
from tests.report.conftest import LLMDP_RUNS

HOSTILE = "[/][bold]$\\foo$ $x^{$"


def test_hostile_labels_models_and_task_types_are_shown_as_text(run_copy, tmp_path: Path,
                                                               capsys) -> None:
    run = run_copy(LLMDP_RUNS[0], "hostile [/] names")
    config = json.loads((run / "config.json").read_text())
    config.update(label=HOSTILE, model="[/]")
    (run / "config.json").write_text(json.dumps(config))
    lines = (run / "results.jsonl").read_text().splitlines()
    first = json.loads(lines[0])
    first["task_type"] = "put$\\frac$"
    (run / "results.jsonl").write_text("\n".join([json.dumps(first), *lines[1:]]) + "\n")
    assert llmdp(["report", str(run)]) == 0  # rich tables
    assert llmdp(["report", str(run), "--format", "markdown"]) == 0
    assert "[/][bold]$\\\\foo$" in capsys.readouterr().out  # the label, as written
    assert llmdp(["report", str(run), "--html", str(tmp_path / "r.html")]) == 0
    assert "$\\foo$" in (tmp_path / "r.html").read_text()


def test_a_run_folder_with_brackets_in_its_path(tmp_path: Path, capsys) -> None:
    out = tmp_path / "mk[/]x [bold]"
    args = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress",
            "--label", HOSTILE, "--out", str(out)]
    assert llmdp(args) == 0
    assert llmdp(args) == 0  # resuming prints the path again
    printed = capsys.readouterr().out
    assert str(out) in printed.replace("\n", "") and "[/][bold]" in printed
