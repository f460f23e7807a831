"""The builder of CookingWorld's ReAct example: train seeds only, and the shipped file's format
(the full rebuild plays seed 10001: `llmdp data --env tw-cooking --rebuild react-examples`,
checked by hand to give back the committed file)."""

from __future__ import annotations

import json

import pytest

from llmdp.envs.tw_cooking import react_build
from llmdp.envs.tw_cooking.react_examples import examples_path
from llmdp.errors import ConfigError


@pytest.mark.parametrize("seed", [1, 1001, 10501])
def test_the_example_comes_from_a_train_seed_only(seed: int) -> None:
    with pytest.raises(ConfigError, match="must come from a train seed"):
        react_build.build_file(seed, None)


def test_the_shipped_file_is_in_the_builders_format() -> None:
    text = examples_path().read_text(encoding="utf-8")
    assert react_build.to_json(json.loads(text)) == text
    assert json.loads(text)["built_by"] == react_build.BUILT_BY
    assert react_build.SEED == 10001 and json.loads(text)["examples"][0]["game"].endswith(
        f"seed-{react_build.SEED}")
