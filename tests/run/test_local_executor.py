"""`--executor local` with worker processes, when workers die: a worker killed in the middle of
an episode has its game recorded as an error and is replaced; workers that keep dying while they
start stop the run with one line; and nothing the run started outlives it.

Kills land at moments the test proves: a worker is inside an episode while the scripted LLM
server holds its goal request, and a worker is starting while its planner zygote has just
appeared (the zygote needs a while to warm up before the worker can say it is ready).
"""

from __future__ import annotations

import multiprocessing
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from llmdp.config import RunConfig
from llmdp.envs.alfworld.games import list_games
from llmdp.run.executors.local import run_parallel
from tests.support.held_goals import WAIT_S, HeldGoals
from tests.support.openai_server import ScriptedOpenAIServer
from tests.support.processes import (
    TAG,
    deadline,
    kill_all,
    new_tag,
    own_resource_tracker,
    parent_of,
    survivors,
    tagged,
    tagged_env,
)


@pytest.fixture
def tag(monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """A tag in this process's environment: the workers, zygotes and planners it starts now
    carry it (none started before does)."""
    value = new_tag()
    monkeypatch.setenv(TAG, value)
    yield value
    kill_all(value)


def test_a_worker_killed_mid_episode_is_recorded_and_replaced(tag, tmp_path: Path,
                                                             monkeypatch) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")
    games = [g for g in list_games("valid_train") if g.task_type == "examine"][:4]
    held = HeldGoals(held=2)
    results, killed = [], []
    with ScriptedOpenAIServer(handler=held, lifetime_s=WAIT_S) as server:
        config = RunConfig(out=str(tmp_path / "run"), split="valid_train", language="llm",
                           base_url=server.url, model="scripted", no_cache=True, workers=2)

        def kill_one_playing_worker() -> None:
            try:
                if held.all_held.wait(WAIT_S):  # both workers are inside their episode
                    victim = multiprocessing.active_children()[0].pid
                    os.kill(victim, signal.SIGKILL)
                    killed.append(victim)
            finally:
                held.released.set()

        killer = threading.Thread(target=kill_one_playing_worker)
        killer.start()
        try:
            with deadline(WAIT_S, "the run with a killed worker never ended"):
                run_parallel(games, config, 2,
                             lambda result, trace: results.append((result, trace)))
        finally:
            held.released.set()
            killer.join(timeout=WAIT_S)
    assert killed, "the two workers never were inside an episode at once"
    assert sorted(r.game for r, _ in results) == sorted(g.name for g in games)  # each once
    failed = [(r, t) for r, t in results if r.error]
    assert len(failed) == 1, [r.error for r, _ in failed]
    result, trace = failed[0]
    assert result.error == "worker process died (exit code -9) during this episode"
    assert not result.success and result.steps == 0
    assert trace[-1]["kind"] == "end" and trace[-1]["error"] == result.error
    assert all(r.success for r, _ in results if not r.error)  # the replacement played on
    assert not multiprocessing.active_children()
    left = survivors(tag, ignore=own_resource_tracker)
    assert not left, f"outlived the run: {left}"


def _eval(out: Path, games: int) -> list[str]:
    return [sys.executable, "-m", "llmdp.cli", "eval", "--split", "valid_train", "--limit",
            str(games), "--out", str(out), "--workers", "2", "--no-progress",
            "--max-consecutive-errors", "0"]


def _starting_workers(tag: str) -> set[int]:
    """Workers of the tagged run whose planner zygote is up: they are building their agent."""
    table = tagged(tag)
    return {parent_of(pid) for pid, cmd in table.items()
            if "llmdp.planners._zygote" in cmd
            and "multiprocessing" in table.get(parent_of(pid), "")}


def test_workers_that_die_while_starting_stop_the_run_and_leave_nothing(tmp_path: Path) -> None:
    tag = new_tag()
    out = tmp_path / "run"
    proc = subprocess.Popen(_eval(out, 12), env=tagged_env(tag), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)
    killed: set[int] = set()
    ends = time.monotonic() + WAIT_S
    try:
        while proc.poll() is None and time.monotonic() < ends:
            for pid in _starting_workers(tag) - killed:  # as the OOM killer would, at start
                os.kill(pid, signal.SIGKILL)
                killed.add(pid)
            time.sleep(0.01)
        _, stderr = proc.communicate(timeout=WAIT_S)
        assert proc.returncode == 2, stderr
        assert "worker processes died while starting" in stderr
        assert "Traceback" not in stderr, stderr
        assert len(killed) >= 3
        left = survivors(tag)
        assert not left, f"outlived the run: {left}"
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate(timeout=60)
        kill_all(tag)


# Two games whose traces (about 70 KB and 230 KB with --sampler random --n 24, seed 1) are
# larger than a pipe holds (64 KB): once the run is gone nobody reads the workers' results.
BIG_GAMES = ("pick_clean_then_place_in_recep-Plate-None-Cabinet-13/trial_T20190909_123604_776156",
             "pick_clean_then_place_in_recep-Pot-None-DiningTable-26/trial_T20190906_210506_116438")


def test_a_run_killed_while_its_workers_play_leaves_no_worker_behind(tmp_path: Path) -> None:
    # After the kill each worker finishes its episode for a run that is gone; handing over
    # its result must not keep it (and its planner zygote) alive forever.
    data = tmp_path / "data"
    for game in BIG_GAMES:
        folder = data / "json_2.1.1" / "valid_train" / game
        folder.mkdir(parents=True)
        shutil.copy(Path(os.environ["ALFWORLD_DATA"]) / "json_2.1.1" / "valid_train" / game
                    / "game.tw-pddl", folder / "game.tw-pddl")
    tag = new_tag()
    held = HeldGoals(held=2)
    env = tagged_env(tag, NO_PROXY="127.0.0.1,localhost", no_proxy="127.0.0.1,localhost")
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        env.pop(name, None)
    with ScriptedOpenAIServer(handler=held, lifetime_s=WAIT_S) as server:
        proc = subprocess.Popen(
            [sys.executable, "-m", "llmdp.cli", "eval", "--data", str(data), "--split",
             "valid_train", "--out", str(tmp_path / "run"), "--workers", "2", "--no-progress",
             "--language", "llm", "--sampler", "random", "--n", "24", "--base-url", server.url,
             "--model", "scripted", "--no-cache"],
            env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True)
        try:
            assert held.all_held.wait(WAIT_S), "the two workers never were inside an episode"
            proc.send_signal(signal.SIGKILL)  # the run only, as `kill -9 PID` does
            proc.wait(timeout=60)
            assert proc.returncode == -signal.SIGKILL  # it was alive: the workers are orphans
            held.released.set()  # they finish their episode, for a run that is gone
            left = survivors(tag)
            assert not left, f"outlived the run: {left}"
        finally:
            held.released.set()
            if proc.poll() is None:
                proc.kill()
            kill_all(tag)
