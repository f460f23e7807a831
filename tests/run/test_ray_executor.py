"""`llmdp eval --executor ray` on a local Ray instance: same results as a sequential run, a killed
actor's game recorded and the actor replaced, Ray gone afterwards; and the option checks."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.config import RunConfig
from llmdp.envs.alfworld.games import list_games
from llmdp.run.executors.ray import locate, run_ray
from llmdp.run.run_folder import RunFolder

SPLIT = ["--split", "valid_train"]
RAY_DAEMONS = ("raylet", "gcs_server")


def ray_or_skip():
    """Ray, else skip; CI installs the extra (`pip install -e '.[test,ray]'`), so there: fail."""
    try:
        import ray
    except ImportError:
        message = "ray is not installed: `pip install -e '.[ray]'` to test --executor ray"
        if os.environ.get("CI"):
            pytest.fail(message + " (CI must install the ray extra in .ci/run)")
        pytest.skip(message)
    return ray


def _comparable(out: Path) -> list[dict]:
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    drop = {"wall_s", "planner_s"}
    return sorted(({k: v for k, v in r.items() if k not in drop} for r in records),
                  key=lambda r: r["game"])


def _processes() -> dict[int, tuple[int, str]]:
    """pid -> (parent pid, command line) of every process we can see."""
    table = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes().replace(b"\0", b" ").decode()
            ppid = int(Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        table[int(entry)] = (ppid, cmdline.strip())
    return table


def _ray_daemons() -> set[int]:
    return {pid for pid, (_ppid, cmd) in _processes().items()
            if any(name in cmd.split(" ", 1)[0] for name in RAY_DAEMONS)}


def _playing_actors() -> list[int]:
    """Our actors that are inside an episode now (Ray titles them `ray::EpisodeActor.play`)."""
    table, me = _processes(), os.getpid()

    def ours(pid: int) -> bool:
        while pid > 1:
            if pid == me:
                return True
            pid = table.get(pid, (0, ""))[0]
        return False

    return [pid for pid, (_ppid, cmd) in table.items()
            if cmd.startswith("ray::EpisodeActor.play") and ours(pid)]


@pytest.fixture(scope="module")
def ray_module():
    return ray_or_skip()


@pytest.fixture(scope="module")
def sequential(ray_module, tmp_path_factory) -> Path:
    """The `--workers 1` run to compare with (only worth its time when Ray is there)."""
    out = tmp_path_factory.mktemp("runs") / "sequential"
    assert llmdp(["eval", *SPLIT, "--limit", "3", "--out", str(out), "--workers", "1",
                  "--no-progress"]) == 0
    return out


def test_ray_run_equals_sequential_and_leaves_no_ray_behind(sequential: Path,
                                                              tmp_path: Path) -> None:
    before = _ray_daemons()
    out = tmp_path / "ray"
    done = subprocess.run(  # the user's command: it starts a local Ray and stops it at the end
        [sys.executable, "-m", "llmdp.cli", "eval", *SPLIT, "--limit", "3", "--out", str(out),
         "--executor", "ray", "--ray-address", "local", "--no-progress"],
        capture_output=True, text=True, timeout=240)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert _comparable(out) == _comparable(sequential)
    config = json.loads((out / "config.json").read_text())
    assert config["executor"] == "ray" and config["ray_address"] == "local"
    for line in (out / "results.jsonl").read_text().splitlines():
        game = json.loads(line)["game"]
        assert RunFolder(out).trace(game).exists()
    assert not (_ray_daemons() - before), "Ray daemons outlived the run that started them"
    # Where episodes ran is not part of a run's identity: the sequential run resumes it.
    assert llmdp(["eval", *SPLIT, "--limit", "3", "--out", str(out), "--workers", "1",
                  "--no-progress"]) == 0
    assert len(_comparable(out)) == 3


@pytest.fixture
def local_ray(ray_module) -> Iterator[None]:
    ray = ray_module
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        yield
    finally:
        ray.shutdown()


def test_an_actor_killed_mid_episode_is_recorded_and_replaced(local_ray, tmp_path: Path) -> None:
    games = list_games("valid_train")[:4]
    config = RunConfig(out=str(tmp_path / "run"), split="valid_train")
    results, killed = [], []

    def on_result(result, trace) -> None:
        results.append((result, trace))
        if not killed:  # as an OOM kill would: the other actor, in the middle of its episode
            for pid in _playing_actors()[:1]:
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)

    run_ray(games, config, on_result, address=None)  # joins the Ray this test started
    assert killed, "no actor was inside an episode when the first one ended"
    assert sorted(r.game for r, _ in results) == sorted(g.name for g in games)  # none lost
    failed = [(r, t) for r, t in results if r.error]
    assert len(failed) == 1
    result, trace = failed[0]
    assert result.error.startswith("Ray actor died during this episode") and not result.success
    assert trace[-1]["kind"] == "end" and trace[-1]["error"] == result.error
    assert all(r.success for r, _ in results if not r.error)  # the replacement played on


def test_ray_options_are_checked_before_anything_runs(tmp_path: Path, capsys,
                                                     monkeypatch) -> None:
    base = ["eval", *SPLIT, "--limit", "1", "--out", str(tmp_path / "run"), "--no-progress"]
    cases = [
        (["--ray-address", "auto"], "--ray-address only applies to --executor ray"),
        (["--executor", "ray", "--ray-address", " "], "--ray-address is empty"),
        (["--executor", "ray", "--ray-address", "nowhere"], "is not host:port"),
        (["--executor", "ray", "--ray-address", "127.0.0.1:1"], "no Ray cluster answers"),
    ]
    for extra, message in cases:
        assert llmdp([*base, *extra]) == 2
        assert message in capsys.readouterr().err
    monkeypatch.setitem(sys.modules, "ray", None)  # as if the extra were not installed
    assert llmdp([*base, "--executor", "ray"]) == 2
    assert "pip install 'llmdp[ray]'" in capsys.readouterr().err
    assert not (tmp_path / "run").exists()


def test_a_node_finds_games_under_its_own_data_folder(tmp_path: Path) -> None:
    game = list_games("valid_train")[0]
    elsewhere = type(game)(game.name, tmp_path / "driver-only" / "game.tw-pddl", game.task_type)
    assert locate(elsewhere, "alfworld").path == game.path  # via this node's $ALFWORLD_DATA
    assert locate(game, "alfworld") == game
