"""What processes a test started, found by a tag in their environment, and waiting on them.

Every process inherits its parent's environment, and a process in a session of its own (the
planner zygote) too; so a tag set in the environment of the run a test starts marks all of it,
whoever reparented what. `tagged_env` gives such an environment, `tagged` the live processes
that carry the tag, `wait_until` polls a condition with a deadline (no fixed sleeps), and
`deadline` bounds a blocking call in the main thread.
"""

from __future__ import annotations

import os
import signal
import time
import uuid
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

TAG = "LLMDP_TEST_PROCESS_TAG"


def new_tag() -> str:
    return uuid.uuid4().hex


def tagged_env(tag: str, **extra: str) -> dict[str, str]:
    """This process's environment, with the tag (and ``extra``) added."""
    return {**os.environ, TAG: tag, **extra}


def _state(pid: int) -> str:
    """The process's state letter (Z: a zombie, dead but not yet reaped), or '' if gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return ""


def tagged(tag: str) -> dict[int, str]:
    """pid -> command line of every live process (zombies are dead) whose environment holds
    the tag, this one excepted."""
    marker = f"{TAG}={tag}".encode()
    found = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            environ = Path(f"/proc/{entry}/environ").read_bytes()
            cmdline = Path(f"/proc/{entry}/cmdline").read_bytes()
        except OSError:
            continue
        if marker in environ.split(b"\0") and _state(int(entry)) not in ("", "Z"):
            found[int(entry)] = cmdline.replace(b"\0", b" ").decode(errors="replace").strip()
    return found


def parent_of(pid: int) -> int:
    try:
        return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
    except (OSError, IndexError, ValueError):
        return 0


def wait_until(condition: Callable[[], object], timeout_s: float, poll_s: float = 0.02):
    """The condition's first truthy value, polled until ``timeout_s``; its last value (falsy)
    when time ran out. A deadline for a test that would otherwise hang, never a measurement."""
    deadline = time.monotonic() + timeout_s
    while True:
        value = condition()
        if value or time.monotonic() >= deadline:
            return value
        time.sleep(poll_s)


class DeadlinePassed(Exception):
    """A blocking call did not return in time (raised in the main thread by `deadline`)."""


@contextmanager
def deadline(seconds: float, what: str) -> Iterator[None]:
    """Raise DeadlinePassed into the main thread if the block runs past ``seconds``: a call
    that would wait forever (for a lost worker, a game never handed back) fails instead of
    hanging the suite. The block's own cleanup (``finally``) still runs."""

    def expire(signum, frame) -> None:
        raise DeadlinePassed(f"{what}: still waiting after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    outer, _ = signal.setitimer(signal.ITIMER_REAL, seconds)
    if outer and outer < seconds:  # inside a shorter deadline (the test's own): keep it
        signal.signal(signal.SIGALRM, previous)
        signal.setitimer(signal.ITIMER_REAL, outer)
    started = time.monotonic()
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if outer:  # an enclosing deadline goes on counting
            left = outer - (time.monotonic() - started)
            signal.setitimer(signal.ITIMER_REAL, max(left, 0.001))


def survivors(tag: str, timeout_s: float = 30.0,
              ignore: Callable[[int, str], bool] = lambda pid, cmd: False) -> dict[int, str]:
    """The tagged processes (but those ``ignore(pid, cmdline)`` spares) still alive once every
    one had ``timeout_s`` to end: empty when none outlived the run. A process that learns of
    its end from a closed pipe takes a moment."""

    def alive() -> dict[int, str]:
        return {pid: cmd for pid, cmd in tagged(tag).items() if not ignore(pid, cmd)}

    wait_until(lambda: not alive(), timeout_s, poll_s=0.1)
    return alive()


def own_resource_tracker(pid: int, cmd: str) -> bool:
    """multiprocessing's resource tracker of this process: it lives as long as this process
    (by design), not as long as a run the process started."""
    return parent_of(pid) == os.getpid() and "multiprocessing.resource_tracker" in cmd


def kill_all(tag: str) -> None:
    """SIGKILL every tagged process (a test's cleanup, so that a failure leaves nothing)."""
    import signal

    for pid in tagged(tag):
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass


@contextmanager
def ctrl_c_delivered() -> Iterator[None]:
    """Children started inside take Ctrl-C as from a terminal. A test run started as a
    background job inherits SIGINT ignored (the shell sets it so), a child inherits that
    through exec, and Python then never installs its KeyboardInterrupt handler: a test that
    sends SIGINT would see it ignored."""
    before = signal.getsignal(signal.SIGINT)
    if before is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)  # SIG_DFL after exec
    try:
        yield
    finally:
        if before is signal.SIG_IGN:
            signal.signal(signal.SIGINT, before)
