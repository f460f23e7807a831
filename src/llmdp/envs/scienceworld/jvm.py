"""ScienceWorld's simulator: one JVM per process, heap capped, reused by every episode.

PyPI ``scienceworld`` runs a Scala simulator in a JVM reached through py4j; each
``ScienceWorldEnv`` starts its own JVM (4-5 s) whose heap grows to gigabytes unless capped. So
a process keeps one `Simulator` (`shared`), started on first use with ``-Xmx512m
-XX:+UseSerialGC`` given to the child's command line only, and closed at exit (the JVM also
dies with its parent: py4j's ``die_on_exit``). The JVM keeps global state (one loaded task),
so one simulator plays one episode at a time; threads must not share it.

Stepping calls the server directly (`PythonInterface.step` plus the score and completion):
the stock ``ScienceWorldEnv.step`` recomputes every valid action each step, 10-30x slower;
`valid_actions` computes them only when asked.
"""

from __future__ import annotations

import atexit
import os
import shutil
import threading
from typing import Any

from llmdp.errors import DataError

JAVA_OPTIONS = ("-Xmx512m", "-XX:+UseSerialGC")
JAVA_HINT = ("ScienceWorld needs a Java runtime (11 or newer) on the PATH: on Debian/Ubuntu "
             "`apt-get install default-jre-headless`")
PACKAGE_HINT = "install it with `pip install scienceworld==1.2.3`"


class SimulatorError(DataError):
    """The simulator could not start or stopped answering (one line, naming the fix)."""


class Simulator:
    """One JVM running ScienceWorld, and the server calls llmdp makes of it."""

    def __init__(self, java_options: tuple[str, ...] = JAVA_OPTIONS) -> None:
        try:
            from py4j.java_gateway import GatewayParameters, JavaGateway, launch_gateway
            from scienceworld.constants import BASEPATH, JAR_PATH
        except ImportError as exc:
            raise SimulatorError(f"the scienceworld package is missing ({exc}): "
                                 f"{PACKAGE_HINT}") from None
        if shutil.which("java") is None and not os.environ.get("JAVA_HOME"):
            raise SimulatorError(f"no `java` on the PATH: {JAVA_HINT}")
        try:
            port, proc = launch_gateway(classpath=JAR_PATH, javaopts=list(java_options),
                                        die_on_exit=True, cwd=BASEPATH, return_proc=True,
                                        create_new_process_group=True)
            # No py4j finalizers: they call the JVM from the garbage collector at any moment
            # (even after it stopped); `strings` frees each list it reads instead.
            parameters = GatewayParameters(auto_field=True, port=port,
                                           enable_memory_management=False)
            self._gateway = JavaGateway(gateway_parameters=parameters, java_process=proc)
            self.server: Any = self._gateway.jvm.scienceworld.runtime.pythonapi.PythonInterface()
        except Exception as exc:  # py4j raises several kinds when the JVM does not come up
            raise SimulatorError(f"the ScienceWorld JVM did not start ({type(exc).__name__}: "
                                 f"{exc}): {JAVA_HINT}") from None
        self.pid: int = proc.pid
        self._proc = proc
        self.loaded: tuple[str, int, str] | None = None
        self.owner: object = None  # the game that loaded the variation now in the JVM

    def call(self, method: str, *args: Any) -> Any:
        """One server call; a dead or broken JVM becomes one SimulatorError line."""
        try:
            return getattr(self.server, method)(*args)
        except Exception as exc:  # Py4JNetworkError, Py4JJavaError: the JVM failed
            message = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else ""
            raise SimulatorError(f"the ScienceWorld simulator failed in {method} "
                                 f"({type(exc).__name__}: {message}): the episode is lost; "
                                 "a new simulator starts with the next one") from None

    def strings(self, method: str, *args: Any) -> list[str]:
        """A server call that answers a Java list, read into Python and freed in the JVM."""
        answer = self.call(method, *args)
        try:
            return [str(item) for item in answer]
        finally:
            self._gateway.detach(answer)

    def load(self, task: str, variation: int, simplifications: str = "",
             gold: bool = False) -> None:
        """Load one variation of a task (and make its gold path, for replay only)."""
        self.call("load", task, int(variation), simplifications, bool(gold))
        self.loaded = (task, int(variation), simplifications)

    def valid_actions(self) -> list[str]:
        """Every valid command now (slow: 0.1-0.3 s; only when something needs it)."""
        return self.strings("getValidActionObjectCombinations")

    def alive(self) -> bool:
        return self._proc.poll() is None

    def rss_bytes(self) -> int | None:
        """The JVM's resident memory (Linux), for measurements."""
        try:
            with open(f"/proc/{self.pid}/status", encoding="ascii") as status:
                for line in status:
                    if line.startswith("VmRSS:"):
                        return int(line.split()[1]) * 1024
        except OSError:
            return None
        return None

    def close(self) -> None:
        """Stop the JVM (safe to call twice)."""
        if self._proc.poll() is None:
            try:
                self._gateway.shutdown()
            except Exception:  # the JVM may already be gone
                pass
            if self._proc.poll() is None:
                self._proc.kill()
            self._proc.wait(timeout=10)


_LOCK = threading.Lock()
_SHARED: Simulator | None = None


def shared() -> Simulator:
    """This process's simulator: started on first use, restarted if its JVM died."""
    global _SHARED
    with _LOCK:
        if _SHARED is None or not _SHARED.alive():
            _SHARED = Simulator()
        return _SHARED


def close_shared() -> None:
    """Stop this process's simulator, if one runs (at exit, and for tests)."""
    global _SHARED
    with _LOCK:
        if _SHARED is not None:
            _SHARED.close()
            _SHARED = None


atexit.register(close_shared)
