"""`llmdp prior fit`: dispatched to the chosen environment; train games only unless forced."""

from __future__ import annotations

from pathlib import Path

from llmdp.cli import main
from llmdp.envs.tw_cooking.priors import CookingPrior
from tests.envs.tw_cooking.small_games import SPLIT, data_root


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(["prior", "fit", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_scienceworld_refuses_evaluation_variations_before_it_plays(capsys) -> None:
    code, _, err = run(capsys, "--env", "scienceworld", "--split", "dev")
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "refusing to fit the prior on split 'dev'" in err
    code, _, err = run(capsys, "--env", "scienceworld", "--alpha", "1")
    assert code == 2 and "drop --alpha" in err


def test_tw_cooking_refuses_test_seeds_unless_forced(capsys, tmp_path: Path) -> None:
    out_file = tmp_path / "priors.json"
    args = ("--env", "tw-cooking", "--settings", "small", "--split", SPLIT,
            "--data", str(data_root()), "--out", str(out_file))
    code, _, err = run(capsys, *args)
    assert code == 2 and "refusing to fit the prior on split 'seeds:1-2'" in err
    assert not out_file.exists()
    code, out, _ = run(capsys, *args, "--force")
    assert code == 0 and f"from 2 {SPLIT} games" in out.replace("\n", "")
    prior = CookingPrior.from_json(out_file.read_text())
    assert prior.counts
