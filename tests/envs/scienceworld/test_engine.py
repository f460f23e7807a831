"""A ScienceWorld variation on the real simulator: the contract, a won gold path, a lost
focus, the folds against the JVM's own, the heap cap, and a JVM that died."""

from __future__ import annotations

from pathlib import Path

import pytest

from llmdp.envs.contract import check_env
from llmdp.envs.scienceworld import ENVIRONMENT, jvm
from llmdp.envs.scienceworld.engine import ScienceWorldEnv
from llmdp.envs.scienceworld.games import BY_ID, TASKS, find_game

SHORT = "4-2-find-non-living-thing/var-225"  # a gold path of 7 commands


def test_the_env_keeps_the_contract(deadline: jvm.Simulator) -> None:
    env = ENVIRONMENT.make(find_game(SHORT), step_limit=4)
    check_env(env, probe_command="look around")


def test_reset_gives_the_task_and_the_room(deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game(SHORT))
    start = env.reset()
    assert start.task.startswith("Your task is to find a(n) non-living thing.")
    assert start.text.startswith(start.task)
    assert "This room is called the art studio." in start.text
    assert start.admissible == () and start.info["score"] == 0


def test_the_gold_path_wins_with_score_100(deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game(SHORT))
    env.reset()
    walkthrough = env.walkthrough
    assert 4 <= len(walkthrough) <= 12
    for command in walkthrough:
        step = env.step(command)
        if step.done:
            break
    assert step.won and step.terminated and not step.truncated
    assert step.info["score"] == step.info["best_score"] == 100 and step.score == 100.0
    assert step.steps == len(walkthrough)


def test_free_commands_count_as_steps_but_not_as_moves(deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game(SHORT))
    env.reset()
    look = env.step("look around")
    wait = env.step("open door to hallway")
    assert look.steps == 1 and look.info["moves"] == 0
    assert wait.steps == 2 and wait.info["moves"] == 1 and wait.info["score"] > 0


def test_a_wrong_focus_loses_with_score_minus_100(deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game("4-1-find-living-thing/var-225"))
    env.reset()
    step = env.step("focus on air")  # air is no living thing
    assert step.terminated and not step.won and step.info["lost"]
    assert step.info["score"] == -100 and step.score == -100.0 and step.info["best_score"] == 0
    assert "focus on the air" in step.info["lost_reason"]


def test_unknown_commands_and_valid_actions(deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game(SHORT))
    env.reset()
    bad = env.step("fly to the moon")
    assert bad.no_effect and bad.observation == "No known action matches that input."
    valid = env.valid_actions()
    assert "open door" in valid and "look around" in valid and "focus on bowl" in valid


def test_variation_counts_and_folds_are_the_simulators(deadline: jvm.Simulator) -> None:
    counts = {t.name: int(deadline.call("getTaskMaxVariations", t.name)) for t in TASKS}
    assert counts == {t.name: t.variations for t in TASKS}
    for task_id in ("1-1", "8-1", "7-1"):  # remainders of 2, 2 and 1 go to test
        task = BY_ID[task_id]
        deadline.load(task.name, 0)
        for fold, method in (("train", "getVariationsTrain"), ("dev", "getVariationsDev"),
                             ("test", "getVariationsTest")):
            assert [int(v) for v in deadline.strings(method)] == list(task.fold(fold)), \
                (task_id, fold)


def test_the_jvm_heap_is_capped(deadline: jvm.Simulator) -> None:
    command = Path(f"/proc/{deadline.pid}/cmdline").read_bytes().split(b"\0")
    assert b"-Xmx512m" in command and b"-XX:+UseSerialGC" in command


def test_a_game_loaded_over_another_stops_the_first(deadline: jvm.Simulator) -> None:
    first = ScienceWorldEnv(find_game(SHORT))
    first.reset()
    second = ScienceWorldEnv(find_game("7-1-lifespan-longest-lived/var-93"))
    second.reset()
    with pytest.raises(RuntimeError, match="one game at a time per process"):
        first.step("look around")
    assert second.step("look around").steps == 1


def test_a_dead_jvm_fails_the_episode_and_the_next_one_starts_a_new_jvm(
        deadline: jvm.Simulator) -> None:
    env = ScienceWorldEnv(find_game(SHORT))
    env.reset()
    deadline._proc.kill()
    deadline._proc.wait(timeout=30)
    with pytest.raises(jvm.SimulatorError, match="ScienceWorld simulator failed in step"):
        env.step("look around")
    again = ScienceWorldEnv(find_game(SHORT))
    assert "art studio" in again.reset().text
    assert jvm.shared().pid != deadline.pid
