"""The Gymnasium adapter: both environments pass Gymnasium's own `check_env`, through
`gymnasium.make`; seeded resets choose games reproducibly, a game can be named, and an
episode plays to a win with the reward, terminated and info Gymnasium's users expect."""

from __future__ import annotations

import subprocess
import sys
import warnings

import gymnasium
import pytest
from gymnasium.utils.env_checker import check_env

import llmdp.gym
from tests.envs.tw_cooking.small_games import PRESET, SPLIT, data_root

ALFWORLD = {"split": "valid_train"}


def _cooking() -> dict:
    return {"split": SPLIT, "settings": PRESET, "data": str(data_root())}


def _checked(env_id: str, options: dict) -> list[str]:
    """check_env on the made environment; the warnings it gave."""
    env = gymnasium.make(env_id, **options)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    return [str(w.message) for w in caught if "unclosed file" not in str(w.message)]


def test_alfworld_passes_check_env() -> None:
    assert _checked("llmdp/ALFWorld-v0", ALFWORLD) == []


def test_cooking_world_passes_check_env() -> None:
    assert _checked("llmdp/TWCooking-v0", _cooking()) == []


def test_a_seeded_reset_chooses_a_game_and_a_named_one_is_played_as_asked() -> None:
    env = gymnasium.make("llmdp/ALFWorld-v0", **ALFWORLD)
    first = env.reset(seed=7)[1]["game"]
    assert env.reset(seed=7)[1]["game"] == first
    assert len({env.reset(seed=s)[1]["game"] for s in range(6)}) > 1
    name = "valid_train/pick_clean_then_place_in_recep-SoapBar-None-CounterTop-409/" \
           "trial_T20190908_025402_020595"
    obs, info = env.reset(options={"game": name})
    assert info["game"] == name and info["task"] == "put a clean soapbar in countertop."
    assert info["task"] in obs and "go to countertop 1" in info["admissible_commands"]
    env.close()


def test_the_walkthrough_wins_with_reward_one_and_terminated() -> None:
    env = gymnasium.make("llmdp/TWCooking-v0", **_cooking())
    obs, info = env.reset(options={"game": "small/seed-1"})
    assert env.observation_space.contains(obs)
    commands = env.unwrapped._game_env.walkthrough  # replaying the expert, as a test may
    for i, command in enumerate(commands):
        obs, reward, terminated, truncated, info = env.step(command)
        assert env.observation_space.contains(obs)
        if i < len(commands) - 1:
            assert (reward, terminated, truncated) == (0.0, False, False)
    assert (reward, terminated, truncated, info["won"]) == (1.0, True, False, True)
    assert info["steps"] == len(commands)
    env.close()


def test_the_step_limit_truncates() -> None:
    env = gymnasium.make("llmdp/ALFWorld-v0", step_limit=2, **ALFWORLD)
    env.reset(seed=1)
    assert env.step("look")[2:4] == (False, False)
    assert env.step("look")[2:4] == (False, True)
    env.close()


def test_observations_stay_in_the_text_space() -> None:
    assert llmdp.gym.to_text("caf\u00e9\x1b[31m\n", 5) == "caf??"
    assert llmdp.gym.to_text("a" * 10, 4) == "aaaa"


def test_the_ids_are_made_without_importing_llmdp_gym_first() -> None:
    code = ("import gymnasium; env = gymnasium.make('llmdp.gym:llmdp/ALFWorld-v0', "
            "split='valid_train'); print(type(env.unwrapped).__name__)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "TextGameEnv"


@pytest.mark.parametrize("mode", ["human", "rgb_array"])
def test_an_unknown_render_mode_is_one_error(mode: str) -> None:
    from llmdp.errors import ConfigError

    with pytest.raises(ConfigError, match="render_mode"):
        llmdp.gym.TextGameEnv(render_mode=mode)
