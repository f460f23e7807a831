"""Making CookingWorld games with TextWorld's own generator, in parallel worker processes.

One game is one folder ``seed-<N>/`` holding ``game.z8`` (what is played: text needs the
Inform build), ``game.json`` (TextWorld's logic, read by the engine for won/lost/admissible
commands; its metadata has the walkthrough and recipe) and ``game.ni`` (the Inform 7 source).
A game is generated in a hidden temporary folder beside its place and renamed into place when
complete, so an interrupted run leaves no half game.

Workers are `spawn`ed with ``PYTHONHASHSEED=0``: the generator iterates a set of strings when it
writes the fail conditions, so only a fixed hash seed makes the same seed give byte-identical
``.ni`` files (the walkthrough and texts depend on the seed alone). Each worker memoises
TextWorld's knowledge base, which it would otherwise re-parse for every game, and starts with
the text grammars parsed by earlier workers (`grammar_cache`, signed, in llmdp's own cache:
nothing in a data folder is ever unpickled); the Inform 7 compiler (~2 s a
game on an idle core, twice without ``--drop``) is the rest of the cost.
"""

from __future__ import annotations

import errno
import io
import itertools
import multiprocessing
import os
import shutil
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager, redirect_stdout
from pathlib import Path

from llmdp.envs.tw_cooking.settings import CookingSettings
from llmdp.errors import ConfigError, DataError

GAME_FILE = "game.z8"
JSON_FILE = "game.json"
SOURCE_FILE = "game.ni"
GAME_FILES = (GAME_FILE, JSON_FILE, SOURCE_FILE)
HASH_SEED = "0"
_STOP_WAIT_S = 10.0  # a stopped worker cleans up and exits well within this
FIX_COMPILER = ("reinstall TextWorld (pip install --force-reinstall textworld), whose wheel "
                "ships Inform 7, or point INFORM_HOME at a working inform7-6M62 folder")


def seed_folder(folder: Path, seed: int) -> Path:
    """Where one seed's game lives inside a settings folder."""
    return folder / f"seed-{seed}"


def is_complete(game_folder: Path) -> bool:
    """All three files are there and none is empty (a game is renamed into place whole, so
    anything less was damaged afterwards and is made again)."""
    return all((game_folder / name).is_file() and (game_folder / name).stat().st_size > 0
               for name in GAME_FILES)


def default_workers() -> int:
    """Two at most: each worker is one busy core (the Inform compiler)."""
    return max(1, min(2, os.cpu_count() or 1))


def inform7_compiler() -> Path:
    """TextWorld's Inform 7 compiler `ni`, checked before any game is started."""
    from textworld.generator.inform7.world2inform7 import I7_DEFAULT_PATH

    home = Path(os.environ.get("INFORM_HOME", I7_DEFAULT_PATH))
    ni = home / "share" / "inform7" / "Compilers" / "ni"
    if not (ni.is_file() and os.access(ni, os.X_OK)):
        raise DataError(f"the Inform 7 compiler {ni} is missing or not executable, so no "
                        f"tw-cooking game can be made: {FIX_COMPILER}")
    return ni


def generate_game(settings: CookingSettings, seed: int, game_folder: Path) -> Path:
    """Generate one game into ``game_folder`` (replacing a damaged one) and return its .z8.

    Byte-identical output needs ``PYTHONHASHSEED=0`` in this process: use `ensure_games`."""
    import textworld
    import textworld.challenges

    if game_folder.is_symlink():
        raise DataError(f"{game_folder} is a symbolic link, not a game folder llmdp made: "
                        "remove the link (the game is made again in its place)")
    try:
        game_folder.parent.mkdir(parents=True, exist_ok=True)
        temp = Path(tempfile.mkdtemp(prefix=f".{game_folder.name}-", dir=game_folder.parent))
    except OSError as exc:
        raise _cannot_write(game_folder, seed, exc) from None
    scratch = temp / "tmp"  # TextWorld's Inform project folders, gone with ``temp``
    previous_tempdir = tempfile.tempdir
    try:
        scratch.mkdir()
        tempfile.tempdir = str(scratch)
        options = textworld.GameOptions()
        options.seeds = seed
        options.path = str(temp / GAME_FILE)
        options.file_ext = ".z8"
        options.force_recompile = True
        _, make, _ = textworld.challenges.CHALLENGES["tw-cooking"]
        with redirect_stdout(io.StringIO()):  # TextWorld prints while it works
            game = make(settings=settings.for_textworld(), options=options)
            textworld.generator.compile_game(game, options)
        shutil.rmtree(scratch)
        _move_into_place(temp, game_folder)
    except OSError as exc:
        raise _cannot_write(game_folder, seed, exc) from None
    except Exception as exc:
        if _disk_full(game_folder.parent):  # the compiler says only that it failed
            raise _cannot_write(game_folder, seed, OSError(errno.ENOSPC, "the disk is full")
                                ) from None
        raise DataError(f"generating tw-cooking game seed {seed} ({settings.slug}) failed "
                        f"({_first_line(exc)}): {FIX_COMPILER}, or report the seed") from None
    finally:  # also on SystemExit, which a stopped worker raises (`_init_worker`)
        tempfile.tempdir = previous_tempdir
        shutil.rmtree(temp, ignore_errors=True)
    return game_folder / GAME_FILE


MIN_FREE_BYTES = 64 * 1024 * 1024  # a game takes under 1 MB, the compiler's temp files more


def _disk_full(folder: Path) -> bool:
    try:
        return shutil.disk_usage(folder).free < MIN_FREE_BYTES
    except OSError:
        return False


def _cannot_write(game_folder: Path, seed: int, exc: OSError) -> DataError:
    """A file-system failure while making a game: its reason, not "reinstall TextWorld"."""
    reason = exc.strerror or type(exc).__name__
    return DataError(f"cannot write tw-cooking game seed {seed} into {game_folder.parent} "
                     f"({reason}): free space, make the folder writable, or choose another "
                     "--data folder")


def _move_into_place(temp: Path, game_folder: Path) -> None:
    """Rename the finished game into place; a damaged old one goes, a whole one made meanwhile
    by another process stays (it is the same game)."""
    if game_folder.exists() and not is_complete(game_folder):
        shutil.rmtree(game_folder)
    try:
        os.rename(temp, game_folder)
    except OSError:
        if not is_complete(game_folder):
            raise


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    lines = [line for line in text.splitlines() if line.strip() and "=" not in line[:3]]
    return f"{type(exc).__name__}: {lines[0].strip() if lines else text}"


# ----- worker processes -----

def _stop_worker(signum: int, frame: object) -> None:
    raise SystemExit(128 + signum)  # unwinds the game being made: its temporary folders go


def _init_worker() -> None:
    """Refuse to run with hash randomisation; leave Ctrl-C to the parent, which stops the
    workers with SIGTERM (cleaning up as they exit); preload the parsed text grammars;
    memoise the knowledge base."""
    if sys.flags.hash_randomization:
        raise RuntimeError("tw-cooking workers need PYTHONHASHSEED=0")
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from textworld.generator.data import KnowledgeBase

    from llmdp.envs.tw_cooking import grammar_cache

    grammar_cache.preload(grammar_cache.cache_folder())

    original = KnowledgeBase.load.__func__
    cache: dict = {}

    def load(cls, target_dir=None, logic_path=None, grammar_path=None):
        key = (target_dir, logic_path, grammar_path)
        if key not in cache:
            cache[key] = original(cls, target_dir=target_dir, logic_path=logic_path,
                                  grammar_path=grammar_path)
        return cache[key]

    KnowledgeBase.load = classmethod(load)


def _work(settings: CookingSettings, seed: int, game_folder: Path) -> tuple[int, float]:
    from llmdp.envs.tw_cooking import grammar_cache

    start = time.perf_counter()
    signal.signal(signal.SIGTERM, _stop_worker)  # between games, SIGTERM ends us at once
    try:
        generate_game(settings, seed, game_folder)
        grammar_cache.save(grammar_cache.cache_folder())
    except SystemExit as stop:  # stopped: the game's temporary folders are gone; so are we
        os._exit(stop.code if isinstance(stop.code, int) else 1)
    finally:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
    return seed, time.perf_counter() - start


@contextmanager
def _fixed_hash_seed() -> Iterator[None]:
    """Spawned workers inherit the environment they are started in."""
    old = os.environ.get("PYTHONHASHSEED")
    os.environ["PYTHONHASHSEED"] = HASH_SEED
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("PYTHONHASHSEED", None)
        else:
            os.environ["PYTHONHASHSEED"] = old


Report = Callable[[int, float], None]


def ensure_games(settings: CookingSettings, seeds: Iterable[int], folder: Path,
                 workers: int | None = None, progress: bool = True) -> list[int]:
    """Generate the games of ``seeds`` missing from ``folder``; return the seeds made.

    ``progress``: a rich bar on a terminal, plain lines otherwise (stderr); False is quiet.
    """
    from llmdp.envs.tw_cooking.progress import generation_progress

    if workers is not None and workers < 1:
        raise ConfigError(f"--workers must be at least 1 (got {workers})")
    missing = [s for s in dict.fromkeys(seeds) if not is_complete(seed_folder(folder, s))]
    if not missing:
        return []
    inform7_compiler()
    workers = min(workers or default_workers(), len(missing))
    with generation_progress(settings, folder, len(missing), workers, progress) as report:
        _run_pool(settings, missing, folder, workers, report)
    return missing


def _run_pool(settings: CookingSettings, seeds: list[int], folder: Path, workers: int,
              report: Report) -> None:
    """Run the seeds on ``workers`` processes, a few jobs ahead of them (so a stop is at once,
    whatever the number of seeds); stop at the first failure, Ctrl-C or SIGTERM, with every
    worker (games already made stay: each is whole)."""
    context = multiprocessing.get_context("spawn")
    with _fixed_hash_seed(), _sigterm_raises():  # workers start as jobs are submitted
        pool = ProcessPoolExecutor(workers, mp_context=context, initializer=_init_worker)
        try:
            _feed(pool, settings, iter(seeds), folder, 2 * workers, report)
        except BrokenProcessPool as exc:
            _stop(pool)
            raise DataError(f"a tw-cooking generation worker died ({exc}): run again (games "
                            "made so far are kept), with --workers 1 if memory is short") from None
        except BaseException:
            _stop(pool)
            raise
        pool.shutdown(wait=True)


def _feed(pool: ProcessPoolExecutor, settings: CookingSettings, seeds: Iterator[int],
          folder: Path, ahead: int, report: Report) -> None:
    running: set[Future] = set()
    while True:
        for seed in itertools.islice(seeds, max(0, ahead - len(running))):
            running.add(pool.submit(_work, settings, seed, seed_folder(folder, seed)))
        if not running:
            return
        done, running = wait(running, return_when=FIRST_COMPLETED)
        for future in done:
            report(*future.result())


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what is queued and end every worker (SIGTERM: each removes its temporary
    folders; SIGKILL for one that does not exit in time)."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(_STOP_WAIT_S)
        if process.is_alive():
            process.kill()
            process.join()


@contextmanager
def _sigterm_raises() -> Iterator[None]:
    """SIGTERM unwinds like Ctrl-C (so the workers are stopped, not orphaned); exit 143."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def terminated(signum: int, frame: object) -> None:
        raise SystemExit(128 + signum)

    previous = signal.signal(signal.SIGTERM, terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
