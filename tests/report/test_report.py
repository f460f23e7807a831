"""`llmdp report`: formats to stdout and files, clear errors, and an HTML file that stands alone."""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from llmdp.cli import report as report_cli
from llmdp.errors import ReportError
from llmdp.report import report
from llmdp.report.tables import summarize
from tests.report.conftest import LLMDP_RUNS, PAYLOAD, REACT_RUN, hostile_run


def parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    report_cli.add_arguments(parser)
    return parser.parse_args(list(argv))


def test_each_format_to_stdout(capsys) -> None:
    runs = [str(p) for p in (*LLMDP_RUNS, REACT_RUN)]
    for fmt, marker in (("markdown", "| Model | clean |"), ("csv", "label,seeds,runs,"),
                        ("latex", r"\begin{tabular}"), ("rich", "Average accuracy")):
        assert report_cli.main(parse(*runs, "--format", fmt)) == 0
        out = capsys.readouterr().out
        assert marker in out and "0.83" in out, fmt


def test_out_file_format_follows_its_suffix(tmp_path: Path, capsys) -> None:
    for name, marker in (("t.md", "### Average accuracy"), ("t.csv", "label,seeds"),
                         ("t.tex", r"\toprule"), ("t.txt", "┃ Model")):
        out = tmp_path / "sub" / name
        assert report_cli.main(parse(str(LLMDP_RUNS[0]), "--out", str(out))) == 0
        assert marker in out.read_text(encoding="utf-8"), name
        assert f"wrote {out}" in capsys.readouterr().out
    forced = tmp_path / "t.md"
    report_cli.main(parse(str(LLMDP_RUNS[0]), "--out", str(forced), "--format", "csv"))
    assert forced.read_text().startswith("label,")


def test_missing_run_folder_is_a_report_error(tmp_path: Path) -> None:
    with pytest.raises(ReportError, match="does not exist"):
        report_cli.main(parse(str(tmp_path / "missing")))


def test_cli_gives_one_error_line(tmp_path: Path) -> None:
    result = subprocess.run([sys.executable, "-m", "llmdp.cli", "report", str(tmp_path)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "has no results.jsonl" in lines[0]


def test_html_needs_nothing_from_the_network(tmp_path: Path) -> None:
    out = tmp_path / "report.html"
    assert report_cli.main(parse(*(str(p) for p in (*LLMDP_RUNS, REACT_RUN)), "--html", str(out),
                             "--out", str(tmp_path / "t.md"))) == 0
    text = out.read_text(encoding="utf-8")
    csp = re.search(r'http-equiv="Content-Security-Policy" content="([^"]+)"', text).group(1)
    assert "default-src &#x27;none&#x27;" in csp and "script-src &#x27;sha256-" in csp
    # nothing is fetched: no external src/href, no <link>, no CSS imports or remote urls
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", text, re.I)
    assert "<link" not in text and "@import" not in text and "url(http" not in text
    assert text.count("<svg") == 4 and text.count('<table class="paper">') == 2
    data = json.loads(_data_block(text))
    assert [len(run["episodes"]) for run in data["runs"]] == [12, 12, 12, 12]
    assert all(ep["trace"] and ep["trace"]["steps"] for run in data["runs"]
               for ep in run["episodes"])


def test_untrusted_text_is_escaped_in_the_file(tmp_path: Path, run_copy) -> None:
    run = hostile_run(run_copy)
    text = report.build_html(summarize([run]))
    assert len(re.findall(r"<script", text, re.I)) == 2  # the data block and the report's own
    assert PAYLOAD not in text and "<b>model</b>" not in text and "<img" not in text
    assert "&lt;b&gt;model&lt;/b&gt;" in text  # the label in the tables, escaped
    block = _data_block(text)
    assert "<" not in block and ">" not in block and "&" not in block
    assert "\\u003cscript\\u003ealert(1)\\u003c/script\\u003e" in block
    assert json.loads(block)["runs"][0]["episodes"][0]["trace"]["steps"][0]["observation"] \
        == PAYLOAD


def test_script_json_round_trips() -> None:
    value = {"a": "</script><!-- & \u2028 >", "b": [1, None, True]}
    text = report.script_json(value)
    assert not set("<>&\u2028") & set(text) and json.loads(text) == value


def test_a_run_without_traces_still_reports(tmp_path: Path, run_copy) -> None:
    run = run_copy(REACT_RUN, "no-traces")
    for trace in (run / "traces").iterdir():
        trace.unlink()
    (run / "traces").rmdir()
    text = report.build_html(summarize([run]))
    assert all(ep["trace"] is None for ep in json.loads(_data_block(text))["runs"][0]["episodes"])


def test_the_subtitle_names_the_environment_the_runs_played(run_copy) -> None:
    alfworld = report.build_html(summarize([LLMDP_RUNS[0]]))
    assert "LLM Dynamic Planner on ALFWorld" in alfworld
    run = run_copy(REACT_RUN, "cooking")
    config = json.loads((run / "config.json").read_text())
    (run / "config.json").write_text(json.dumps({**config, "env": "tw-cooking"}))
    cooking = report.build_html(summarize([run]))
    assert "LLM Dynamic Planner on TextWorld&#x27;s CookingWorld" in cooking or \
        "LLM Dynamic Planner on TextWorld's CookingWorld" in cooking


def _data_block(text: str) -> str:
    return re.search(r'<script type="application/json" id="llmdp-data">(.*?)</script>', text,
                     re.S).group(1)

