"""Episodes on a Ray cluster (`llmdp eval --executor ray`); the driver alone writes results.

One actor per CPU of the cluster builds its agent once and keeps it warm (the process's imports
and the planner zygote's LAPKT warm-up cost about a second; the agent itself is cheap) and plays
the games it is handed one at a time, so a slow game never holds others back. An actor that dies
mid-episode (a segfault in native code, an OOM kill, a lost node) is replaced and its game
recorded as an error rather than lost. Results equal a sequential run's: each episode's
randomness derives from the run seed and the game (`episodes.episode_rng`), not from which actor
played it or when. Ctrl-C kills the actors, which ends the episodes they were playing.

Every node needs llmdp installed (`pip install 'llmdp[ray]'`) and the ALFWorld data, either at
the driver's path or under the node's own $ALFWORLD_DATA. Secrets never travel through Ray: an
LLM run needs OPENAI_API_KEY in the environment the nodes' `ray start` ran in.
"""

from __future__ import annotations

import os
import socket
from collections.abc import Sequence
from contextlib import ExitStack
from dataclasses import asdict
from pathlib import Path

from llmdp.config import RunConfig
from llmdp.envs.contract import Game
from llmdp.errors import ConfigError, DataError, LLMDPError
from llmdp.numbers import is_whole_number
from llmdp.planners._lapkt import silence_stdout_for_good  # loads no native code
from llmdp.printable import clip
from llmdp.registry import ENVIRONMENTS
from llmdp.run.executors.base import Executor, OnResult, plain
from llmdp.run.play_episode import failed_result
from llmdp.run.records import EpisodeResult

MAX_FAILED_STARTS = 3
CONNECT_TIMEOUT_S = 5.0
NEED_RAY = ("--executor ray needs Ray, an optional extra: pip install 'llmdp[ray]' "
            "(or use the default --executor local)")
# Settings (no secrets) that change how, not what, a node computes; a local instance inherits
# the driver's environment anyway, a cluster started elsewhere does not.
FORWARDED_ENV = ("OPENAI_BASE_URL", "LLMDP_PLANNER_MEMORY_MB")


def import_ray():
    """Ray, or a ConfigError saying how to install it."""
    try:
        import ray
    except ImportError:
        raise ConfigError(NEED_RAY) from None
    return ray


class RayExecutor(Executor):
    """``--executor ray``: one actor per CPU of a Ray cluster."""

    name = "ray"

    @classmethod
    def check(cls, config: RunConfig) -> None:
        import importlib.util

        if importlib.util.find_spec("ray") is None:
            raise ConfigError(NEED_RAY)
        check_address(config.ray_address)  # now, not after minutes of Ray retrying

    def run(self, games: Sequence[Game], on_result: OnResult) -> None:
        self.announce()
        run_ray(games, self.config, on_result, self.config.ray_address)


def locate(game: Game, env: str) -> Game:
    """The game at the driver's path, else under this node's own data folder."""
    if game.path.exists():
        return game
    try:
        moved = ENVIRONMENTS.get(env).find_game(game.name)
    except DataError:
        return game  # the episode's error will name the missing file
    return Game(game.name, moved.path, game.task_type)


class EpisodeActor:
    """One agent, built once, that plays the games the driver hands it."""

    def __init__(self, config_dict: dict) -> None:
        from llmdp.build import build_agent

        silence_stdout_for_good()
        self._config = RunConfig(**config_dict)
        self._environment = ENVIRONMENTS.get(self._config.env)
        self._stack = ExitStack()
        self._agent = self._stack.enter_context(build_agent(self._config, console=None))

    def ready(self) -> int:
        return os.getpid()

    def play(self, name: str, path: str, task_type: str) -> tuple[dict, list[dict]]:
        from llmdp.run.play_episode import play_episode

        game = locate(Game(name, Path(path), task_type), self._config.env)
        result, trace = play_episode(self._agent, self._environment, game, self._config)
        return asdict(result), [r.to_dict() for r in trace]

    def close(self) -> None:
        self._stack.close()


def connect(ray, address: str | None) -> bool:
    """Join the cluster at `address` (None: $RAY_ADDRESS or a running one, else a new local
    instance; "local": always a new one); True when this call started Ray and must stop it.
    If the caller already called `ray.init`, its cluster is used and `address` is ignored."""
    if ray.is_initialized():  # the caller (a notebook, a test, a sweep script) owns it
        return False
    check_address(address)
    env = {k: os.environ[k] for k in FORWARDED_ENV if os.environ.get(k)}
    try:
        ray.init(address=address, include_dashboard=False, log_to_driver=False,
                 runtime_env={"env_vars": env} if env else None)
    except (ConnectionError, ValueError, RuntimeError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        where = f"at {address}" if address else "(from $RAY_ADDRESS or a running cluster)"
        raise ConfigError(
            f"cannot join a Ray cluster {where}: {first}; start one with `ray start --head`, "
            "pass its address with --ray-address, or use --ray-address local"
        ) from None
    return True


def check_address(address: str | None) -> None:
    """Ray waits minutes on an address nobody listens at; a TCP probe says so at once."""
    if address is None or address in ("auto", "local"):
        return
    hostport = address.split("://", 1)[-1].rstrip("/")
    host, sep, port = hostport.rpartition(":")
    if not sep or not is_whole_number(port, max_digits=5):
        raise ConfigError(f"--ray-address {address!r} is not host:port, ray://host:port, auto "
                          "or local: pass one of those")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        raise ConfigError(
            f"no Ray cluster answers at {address} ({exc.strerror or exc}): start one there with "
            "`ray start --head`, check the address, or use --ray-address local"
        ) from None


def _cluster_cpus(ray) -> int:
    return max(1, int(ray.cluster_resources().get("CPU", 1)))


def run_ray(
    games: Sequence[Game],
    config: RunConfig,
    on_result: OnResult,
    address: str | None,
    max_in_flight: int | None = None,
) -> None:
    """Play `games` on Ray actors (at most `max_in_flight`, default one per cluster CPU),
    calling `on_result` in the driver as each episode ends."""
    if not games:
        return
    ray = import_ray()
    started = connect(ray, address)
    try:
        _ActorPool(ray, games, config, on_result).run(max_in_flight or _cluster_cpus(ray))
    finally:
        if started:
            ray.shutdown()


class _ActorPool:
    """The driver's side of `run_ray`: actors, what each plays, what is left."""

    def __init__(self, ray, games: Sequence[Game], config: RunConfig,
                 on_result: OnResult) -> None:
        self.ray, self.config, self.on_result = ray, config, on_result
        self.actor_class = ray.remote(num_cpus=1, max_restarts=0)(EpisodeActor)
        self.config_dict = asdict(config)
        self.pending = list(games)
        self.in_flight: dict = {}  # ObjectRef -> (actor, the game it plays, None while starting)
        self.closing: list = []  # (actor, ObjectRef of its close call)
        self.failed_starts = 0

    def run(self, size: int) -> None:
        ray = self.ray
        try:
            for _ in range(min(len(self.pending), size)):
                self.start_actor()
            while self.in_flight:
                done, _ = ray.wait(list(self.in_flight), num_returns=1, timeout=0.5)  # Ctrl-C
                for ref in done:
                    self.collect(ref)
            if self.closing:
                ray.wait([ref for _actor, ref in self.closing], num_returns=len(self.closing),
                         timeout=10)
        finally:
            for actor, _ in [*self.in_flight.values(), *self.closing]:  # ends their episodes
                ray.kill(actor)

    def start_actor(self) -> None:
        actor = self.actor_class.remote(self.config_dict)
        self.in_flight[actor.ready.remote()] = (actor, None)

    def hand_out(self, actor) -> None:
        if self.pending:
            game = self.pending.pop(0)
            ref = actor.play.remote(game.name, str(game.path), game.task_type)
            self.in_flight[ref] = (actor, game)
        else:  # nothing left for it: close its planner pool cleanly
            self.closing.append((actor, actor.close.remote()))

    def collect(self, ref) -> None:
        """One finished call: a ready actor, an episode, or a failure to record and replace."""
        from ray.exceptions import RayActorError, RayError

        actor, game = self.in_flight.pop(ref)
        try:
            value = self.ray.get(ref)
        except RayActorError as exc:  # the process or its node is gone: replace it
            self.ray.kill(actor)
            if game is None:
                self.failed_start(exc)
            else:
                self.on_result(*_failed(game, self.config, "Ray actor died", exc))
            if self.pending:
                self.start_actor()
            return
        except RayError as exc:  # the call failed but the actor lives on
            if game is None:
                self.ray.kill(actor)
                self.failed_start(exc)
                if self.pending:
                    self.start_actor()
                return
            self.on_result(*_failed(game, self.config, "Ray call failed", exc))
        else:
            if game is not None:
                result, trace = value
                self.on_result(EpisodeResult.from_dict(result), trace)
        self.hand_out(actor)

    def failed_start(self, exc: Exception) -> None:
        self.failed_starts += 1
        if self.failed_starts >= MAX_FAILED_STARTS:
            raise LLMDPError(
                f"{self.failed_starts} Ray actors died while building the agent; the last said: "
                f"{_last_line(exc)} (run with --executor local --workers 1 to see it in full)"
            ) from None


def _failed(game: Game, config: RunConfig, what: str, exc: Exception):
    reason = f"{what} during this episode ({type(exc).__name__}: {_last_line(exc)})"[:400]
    return plain(*failed_result(game, config, reason))


def _last_line(exc: Exception) -> str:
    """Ray's messages end with the cause (after a traceback); that line says the most."""
    lines = [line.strip() for line in str(exc).splitlines() if line.strip()]
    return clip(lines[-1]) if lines else type(exc).__name__
