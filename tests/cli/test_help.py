"""`--help` tells the truth about defaults, and a typo gets a suggestion with the right usage."""

from __future__ import annotations

import argparse

import pytest

from llmdp.cli import build_parser
from llmdp.cli import main as llmdp
from llmdp.cli.parser import HelpFormatter


def all_parsers(parser: argparse.ArgumentParser, name: str = "llmdp"):
    """(name, parser) for `llmdp` and every subcommand below it."""
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub_name, sub in action.choices.items():
                yield from all_parsers(sub, f"{name} {sub_name}")


def bench_parsers() -> dict[str, argparse.ArgumentParser]:
    """The benchmarks parse their own options (`llmdp bench eval ...`)."""
    from llmdp.bench import eval as bench_eval
    from llmdp.bench import planner as bench_planner

    return {"llmdp bench eval": bench_eval.build_parser(),
            "llmdp bench planner": bench_planner.build_parser()}


def option_helps(parser: argparse.ArgumentParser) -> dict[str, str]:
    formatter = HelpFormatter(parser.prog)
    helps = {}
    for action in parser._actions:
        if not action.option_strings or action.default is argparse.SUPPRESS:
            continue  # positionals, --help, --version
        text = formatter._get_help_string(action) or ""
        helps[action.option_strings[-1]] = text % {**vars(action), "prog": parser.prog}
    return helps


def test_every_option_of_every_subcommand_states_its_default() -> None:
    parsers = [*all_parsers(build_parser()), *bench_parsers().items()]
    assert {name for name, _ in parsers} >= {"llmdp eval", "llmdp report", "llmdp play",
                                             "llmdp replay", "llmdp ablate", "llmdp prior fit",
                                             "llmdp prior show", "llmdp bench"}
    missing = {}
    for name, parser in parsers:
        for flag, text in option_helps(parser).items():
            if "default" not in text:
                missing[f"{name} {flag}"] = text
            assert "(default: None)" not in text and "(default: True)" not in text, (name, flag)
    assert not missing, missing


def test_flags_are_off_and_values_are_the_real_defaults(capsys) -> None:
    with pytest.raises(SystemExit):
        llmdp(["eval", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "--no-progress no progress bar (default: off)" in text
    assert "--n N worlds sampled per replan (default: 3)" in text
    assert "(default: runs/<split>-" in text and "(default: None)" not in text
    with pytest.raises(SystemExit):
        llmdp(["ablate", "--help"])
    assert "(default: valid_train)" in " ".join(capsys.readouterr().out.split())


def test_a_mistyped_option_is_named_with_the_subcommands_usage(capsys) -> None:
    with pytest.raises(SystemExit) as stop:
        llmdp(["eval", "--limt", "3"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: llmdp eval")
    assert "unrecognized arguments: --limt 3 (did you mean --limit?)" in err


def test_a_mistyped_subcommand_gets_a_suggestion(capsys) -> None:
    with pytest.raises(SystemExit) as stop:
        llmdp(["evl", "--limit", "3"])
    assert stop.value.code == 2
    assert "invalid choice: 'evl'" in capsys.readouterr().err.replace("\n", " ")
    with pytest.raises(SystemExit):
        llmdp(["evl"])
    assert "(did you mean eval?)" in capsys.readouterr().err


def test_nothing_close_gets_no_guess(capsys) -> None:
    with pytest.raises(SystemExit):
        llmdp(["report", "--zzzzzz", "runs/x"])
    err = capsys.readouterr().err
    assert err.startswith("usage: llmdp report") and "did you mean" not in err


def test_help_at_80_columns_breaks_lines_between_words_only(monkeypatch) -> None:
    # argparse broke "tw-⏎cooking" and game paths at their hyphens; a path longer than a line
    # stands alone on its line rather than in pieces.
    monkeypatch.setenv("COLUMNS", "80")
    for name, parser in [*all_parsers(build_parser()), *bench_parsers().items()]:
        for line in parser.format_help().splitlines():
            assert not line.rstrip().endswith("-") or line.rstrip().endswith(" -"), (name, line)
            assert len(line) <= 80 or len(line.split()) == 1, (name, line)


def test_the_top_level_help_names_every_environment() -> None:
    from llmdp.registry import ENVIRONMENTS

    description = build_parser().description
    assert all(name in description for name in ENVIRONMENTS.names()), description


def test_eval_help_states_the_default_out_of_other_environments(capsys,
                                                                 monkeypatch) -> None:
    from llmdp.config import RunConfig

    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    with pytest.raises(SystemExit):
        llmdp(["eval", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "environments other than the default: runs/<env>-<split>-...)" in text
    assert "-limit<K> or -first<K> for a selection" in text
    assert RunConfig(env="tw-cooking", limit=5).out == (
        "runs/tw-cooking-test-offline-prior-expected-n3-limit5-s1")
