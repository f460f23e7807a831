"""`llmdp eval --seeds` (one run folder per seed, then the report) and `llmdp paper` (the
paper's three rows over seeds on the configured endpoint, then Table 1)."""

from __future__ import annotations

from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.errors import ConfigError
from llmdp.run.sweep import parse_seeds
from tests.support.scripted_model import KnowingModel


@pytest.fixture
def no_endpoint_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)


def test_seed_lists_and_ranges() -> None:
    assert parse_seeds("1,2,3") == parse_seeds("1-3") == parse_seeds(" 1-2, 3,2 ") == [1, 2, 3]
    assert parse_seeds("1-3,7") == [1, 2, 3, 7] and parse_seeds("5") == [5]
    for bad in ("", "a", "3-1", "1,,2", "1-"):
        with pytest.raises(ConfigError, match="--seeds takes"):
            parse_seeds(bad)


def fake_run(played: list):
    """Stands in for `run.run.run`: records the configuration, writes one won episode."""
    from llmdp.run.records import EpisodeResult, append_result

    def run(config, console=None) -> int:
        played.append(config)
        out = Path(config.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "config.json").write_text(config.to_json())
        append_result(out / "results.jsonl", EpisodeResult(
            game="valid_train/x/trial_1", task_type="put", success=True, steps=4 + config.seed,
            seed=config.seed))
        return 0

    return run


def test_eval_seeds_plays_one_folder_per_seed_then_reports_them(no_endpoint_env, tmp_path: Path,
                                                                monkeypatch, capsys) -> None:
    played: list = []
    monkeypatch.setattr("llmdp.run.sweep.run", fake_run(played))
    out = tmp_path / "sweep"
    assert llmdp(["eval", "--split", "valid_train", "--limit", "1", "--sampler", "random",
                  "--selector", "shortest", "--seeds", "1-3", "--out", str(out)]) == 0
    assert [(c.seed, c.out, c.limit) for c in played] == [
        (seed, str(out / f"s{seed}"), 1) for seed in (1, 2, 3)]
    printed = capsys.readouterr().out
    assert "report over 3 runs" in printed
    lines = printed.splitlines()
    for seed in (1, 2, 3):  # each run's whole folder on its line, never cut to fit a rule
        assert f"── run {seed}/3: {out / f's{seed}'}" in lines
    assert "#1 LLM-DP (offline, random, n=3) · seeds 1, 2, 3" in printed
    assert "[seeds 1, 2, 3 · 1 game]" in (out / "report.md").read_text()  # no summary.json
    assert "| 6.00 ± 1.00 |" in (out / "report.md").read_text()  # steps 5, 6, 7 over seeds
    played.clear()
    monkeypatch.chdir(tmp_path)
    assert llmdp(["eval", "--seeds", "4,5", "--first", "2"]) == 0  # no --out: the default names
    assert [c.out for c in played] == [f"runs/valid_unseen-offline-prior-expected-n3-first2-s{s}"
                                       for s in (4, 5)]


def test_seed_and_seeds_together_are_refused(no_endpoint_env, tmp_path: Path, capsys) -> None:
    assert llmdp(["eval", "--seed", "2", "--seeds", "1,2", "--out", str(tmp_path)]) == 2
    assert "--seed and --seeds" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_paper_plans_the_papers_three_rows_over_seeds(no_endpoint_env, monkeypatch,
                                                      tmp_path: Path) -> None:
    from llmdp.cli import build_parser, paper

    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:1/v1")
    args = build_parser().parse_args(["paper", "--seeds", "1,2", "--model", "m", "--out",
                                      str(tmp_path), "--limit", "12"])
    out, planned = paper.configs(args)
    assert out == tmp_path and len(planned) == 6
    by_label = {}
    for config in planned:
        by_label.setdefault(config.label, []).append(config)
        assert config.model == "m" and config.limit == 12 and config.split == "valid_unseen"
    llmdp_dp, random_dp, react = (by_label[f"{name} (m)"][0] for name in
                                  ("LLM-DP", "LLM-DP-random", "ReAct"))
    assert (llmdp_dp.language, llmdp_dp.sampler, llmdp_dp.selector,
            llmdp_dp.resample_every_replan) == ("llm", "llm", "shortest", True)
    assert (random_dp.language, random_dp.sampler, random_dp.selector) == ("llm", "random",
                                                                           "shortest")
    assert react.agent == "react"
    assert [c.out for c in by_label["ReAct (m)"]] == [str(tmp_path / "react" / f"s{s}")
                                                      for s in (1, 2)]
    # Without --out the folder names the selection: a quick paper never resumes the full one.
    quick = build_parser().parse_args(["paper", "--model", "m", "--limit", "12"])
    assert paper.configs(quick)[0] == Path("runs/paper-valid_unseen-limit12")
    full = build_parser().parse_args(["paper", "--model", "m"])
    assert paper.configs(full)[0] == Path("runs/paper-valid_unseen")


def test_paper_needs_an_endpoint(no_endpoint_env, tmp_path: Path, capsys) -> None:
    assert llmdp(["paper", "--out", str(tmp_path)]) == 2
    assert "need an LLM endpoint" in capsys.readouterr().err


def test_paper_end_to_end_writes_table_1(openai_server, no_endpoint_env, tmp_path: Path,
                                         capsys) -> None:
    openai_server.handler = KnowingModel(seed=1)
    out = tmp_path / "paper"
    assert llmdp(["paper", "--rows", "llmdp-random", "--seeds", "1", "--split", "valid_train",
                  "--limit", "1", "--workers", "1", "--no-progress", "--no-cache",
                  "--base-url", openai_server.url, "--model", "scripted",
                  "--out", str(out)]) == 0
    table = (out / "table1.md").read_text()
    assert "| LLM-DP-random (scripted) [seed 1 · 1/200 games] | " in table
    assert (out / "llmdp-random" / "s1" / "summary.json").exists()
    assert "wrote" in capsys.readouterr().out
