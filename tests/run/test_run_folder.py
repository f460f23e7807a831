"""`RunFolder` is the one reader of a run folder: its config, results, summary and traces are
read through it, and no other module spells the folder's file names."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest

from llmdp.errors import ConfigError, UnsafeFileError
from llmdp.run.run_folder import RunFolder
from tests.report.conftest import LLMDP_RUNS

SRC = Path(__file__).resolve().parents[2] / "src" / "llmdp"


def test_a_fixture_run_reads_back_through_its_folder() -> None:
    folder = RunFolder(LLMDP_RUNS[0])
    config = folder.read_config()
    assert config["seed"] == 1 and config["agent"] == "llmdp"
    results = folder.read_results()
    assert len(results) == 12 and folder.has_results()
    assert folder.read_summary() == {}  # the fixtures carry no summary.json
    assert folder.has_traces() and len(folder.trace_files()) == 12
    trace = folder.read_trace(results[0].game)
    assert trace is not None and trace["steps"]


def test_a_results_file_names_its_folder() -> None:
    assert RunFolder.holding(LLMDP_RUNS[0] / "results.jsonl").path == LLMDP_RUNS[0]
    assert RunFolder.holding(LLMDP_RUNS[0]).path == LLMDP_RUNS[0]


def test_an_empty_folder_reads_as_no_run(tmp_path: Path) -> None:
    folder = RunFolder(tmp_path)
    assert folder.read_config() == {} and folder.read_results() == []
    assert folder.read_summary() == {} and folder.trace_files() == []
    assert not folder.has_results() and not folder.has_traces()
    assert folder.read_trace("valid_train/x/trial_1") is None
    (tmp_path / "results.jsonl").write_text("")
    assert not folder.has_results()  # an empty results file recorded no game


def test_a_damaged_or_linked_config_is_one_error(tmp_path: Path) -> None:
    (tmp_path / "config.json").write_text("{not json")
    with pytest.raises(ConfigError, match="not valid JSON"):
        RunFolder(tmp_path).read_config()
    (tmp_path / "config.json").unlink()
    (tmp_path / "config.json").symlink_to(LLMDP_RUNS[0] / "config.json")
    with pytest.raises(ConfigError, match="link"):
        RunFolder(tmp_path).read_config()


def test_a_linked_summary_is_refused(tmp_path: Path) -> None:
    target = tmp_path / "elsewhere.json"
    target.write_text(json.dumps({"games": {}}))
    (tmp_path / "summary.json").symlink_to(target)
    with pytest.raises(UnsafeFileError):
        RunFolder(tmp_path).read_summary()


def test_a_linked_trace_is_no_trace(tmp_path: Path) -> None:
    run = tmp_path / "run"
    shutil.copytree(LLMDP_RUNS[0], run)
    first = sorted((run / "traces").iterdir())[0]
    first.unlink()
    first.symlink_to(LLMDP_RUNS[0] / "traces" / first.name)
    assert first not in RunFolder(run).trace_files()
    assert len(RunFolder(run).trace_files()) == 11


def test_no_other_module_spells_the_folder_s_file_names() -> None:
    """Outside run_folder.py the names appear only in prose (docstrings, comments, messages
    that quote them): never as a path part in code."""
    names = r"config\.json|results\.jsonl|summary\.json|\.lock"
    spelled = re.compile(rf"""/\s*["'](?:{names}|traces)["']|["'](?:{names})["']\s*$""")
    # config.check_resume still opens config.json itself (config.py is being reworked for the
    # issue's point 2 at the same time; it moves behind RunFolder after that lands).
    allowed = {"run/run_folder.py", "config.py"}
    offenders = []
    for path in SRC.rglob("*.py"):
        if str(path.relative_to(SRC)) in allowed:
            continue
        for number, line in enumerate(path.read_text().splitlines(), start=1):
            if spelled.search(line):
                offenders.append(f"{path.relative_to(SRC)}:{number}: {line.strip()}")
    assert offenders == []
