"""The contract's Step.score: the game's score out of 100, or None without one."""

from __future__ import annotations

import pytest

from llmdp.envs.contract import Step, score_percent


def _step(info: dict) -> Step:
    return Step("ok", False, False, (), 1, {"won": False, "no_effect": False, **info})


def test_the_score_is_a_percentage_of_the_maximum() -> None:
    assert _step({"score": 3, "max_score": 4}).score == 75.0
    assert _step({"score": -100, "max_score": 100}).score == -100.0
    assert _step({}).score is None


@pytest.mark.parametrize("info", [{"score": 1}, {"score": 1, "max_score": 0},
                                  {"score": True, "max_score": 1},
                                  {"score": float("nan"), "max_score": 1},
                                  {"score": 1, "max_score": float("inf")},
                                  {"score": "1", "max_score": 1}])
def test_no_score_without_a_number_out_of_a_positive_maximum(info: dict) -> None:
    assert score_percent(info) is None


# ----- data tools: an environment without one says so, naming those that have it -----


def test_the_data_tools_each_environment_provides() -> None:
    from llmdp.envs.contract import provides
    from llmdp.registry import ENVIRONMENTS

    have = {name: {tool for tool in ("describe_data", "fit_prior", "rebuild")
                   if provides(ENVIRONMENTS.get(name), tool)} for name in ENVIRONMENTS.names()}
    assert have["alfworld"] == have["tw-cooking"] == {"describe_data", "fit_prior", "rebuild"}
    assert have["scienceworld"] == {"describe_data", "fit_prior", "rebuild"}
    assert ENVIRONMENTS.get("scienceworld").rebuilds == ("knowledge", "react-examples",
                                                         "house-map")
    assert ENVIRONMENTS.get("alfworld").rebuilds == ("react-examples", "vocabulary",
                                                     "planner-problems")
    assert ENVIRONMENTS.get("tw-cooking").rebuilds == ("react-examples",)


def test_a_missing_data_tool_is_one_line_naming_who_has_it() -> None:
    from llmdp.errors import ConfigError
    from llmdp.registry import ENVIRONMENTS

    science = ENVIRONMENTS.get("scienceworld")
    with pytest.raises(ConfigError, match="rebuilds no 'priors': choose one of knowledge, "
                                          "react-examples"):
        science.rebuild("priors")
