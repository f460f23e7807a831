"""A conformance check for environment adapters, in the spirit of Gymnasium's `check_env`."""

from __future__ import annotations

from llmdp.envs.alfworld import NOTHING_HAPPENS, Reset, Step


def check_env(env, probe_command: str = "look") -> None:
    """Raise AssertionError where `env` breaks the adapter contract the agents rely on."""
    start = env.reset()
    assert isinstance(start, Reset), "reset() must return a Reset"
    assert start.task and start.scene, "reset() must give the task and scene sentences"
    assert start.receptacles, "the scene must list receptacles"
    assert all(f"go to {r}" in start.admissible for r in start.receptacles), \
        "every listed receptacle must be reachable with 'go to'"
    step = env.step(probe_command)
    assert isinstance(step, Step) and isinstance(step.observation, str)
    assert step.steps == 1 and not step.won
    bad = env.step("fly to the moon")
    assert bad.observation == NOTHING_HAPPENS, "an inapplicable command must say Nothing happens."
    while not bad.done:
        bad = env.step(probe_command)
    assert bad.steps == env.step_limit and not bad.won, "the step limit must end the episode"
    again = env.reset()
    assert again.task == start.task and env.steps == 0, "reset() must restart the same game"
