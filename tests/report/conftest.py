"""Fixtures for the report tests: the hand-made run folders and a headless Chromium.

The browser is Debian's `chromium`, driven over the DevTools protocol on a pipe
(`--remote-debugging-pipe`: commands on fd 3, answers on fd 4, each JSON message ended by NUL),
so the tests need no websocket client and no network.
"""

from __future__ import annotations

import base64
import json
import os
import select
import shutil
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

FIXTURES = Path(__file__).parent / "fixtures"
LLMDP_RUNS = tuple(FIXTURES / f"llmdp-s{seed}" for seed in (1, 2, 3))
REACT_RUN = FIXTURES / "react-s1"
PAYLOAD = "<script>alert(1)</script>"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--hide-scrollbars", "--mute-audio",
)


def chromium_or_skip() -> str:
    """The Chromium binary; skip where it is absent (CI installs it, so there it must exist)."""
    if os.path.exists(CHROMIUM):
        return CHROMIUM
    message = (f"{CHROMIUM} is absent: install Debian's chromium (`apt-get install -y chromium`) "
               "to run the HTML report's browser tests")
    if os.environ.get("CI"):
        pytest.fail(message + " (CI must install it in .ci/run)")
    pytest.skip(message)


class DevToolsError(RuntimeError):
    """Chromium answered a DevTools command with an error, or did not answer in time."""


class Chromium:
    """One headless Chromium process and its DevTools pipe."""

    def __init__(self, profile: Path) -> None:
        binary = chromium_or_skip()
        to_chrome_r, self._to_chrome = os.pipe()
        self._from_chrome, from_chrome_w = os.pipe()
        # bash (dash takes one-digit fds only) puts our pipe ends on fds 3 and 4 for Chromium.
        script = f'exec "$0" "$@" 3<&{to_chrome_r} 4>&{from_chrome_w}'
        self.proc = subprocess.Popen(
            ["bash", "-c", script, binary, *CHROMIUM_FLAGS, f"--user-data-dir={profile}",
             "--remote-debugging-pipe", "about:blank"],
            pass_fds=(to_chrome_r, from_chrome_w), stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=(profile / "chromium.log").open("wb"),
        )
        self.log = profile / "chromium.log"
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buffer = b""
        self._next_id = 0
        self.events: list[dict] = []

    def send(self, method: str, params: dict | None = None, session: str | None = None,
             timeout: float = 20.0) -> dict:
        self._next_id += 1
        message: dict = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        try:
            os.write(self._to_chrome, json.dumps(message).encode() + b"\0")
        except BrokenPipeError:
            raise DevToolsError(self._died(method)) from None
        deadline = time.monotonic() + timeout
        while True:
            reply = self._receive(deadline, method)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise DevToolsError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def _died(self, method: str) -> str:
        lines = [line for line in self.log.read_text(errors="replace").splitlines()
                 if "dbus" not in line]
        return (f"Chromium is gone (exit code {self.proc.poll()}) before {method}; "
                f"its log ends: {lines[-5:]}")

    def wait_event(self, method: str, session: str, timeout: float = 20.0) -> dict:
        deadline = time.monotonic() + timeout
        for index, event in enumerate(self.events):
            if event.get("method") == method and event.get("sessionId") == session:
                return self.events.pop(index)
        while True:
            event = self._receive(deadline, method)
            if event.get("method") == method and event.get("sessionId") == session:
                return event
            self.events.append(event)

    def _receive(self, deadline: float, waiting_for: str) -> dict:
        while b"\0" not in self._buffer:
            remaining = deadline - time.monotonic()
            ready, _, _ = select.select([self._from_chrome], [], [], max(remaining, 0))
            if not ready:
                raise DevToolsError(f"no answer from Chromium in time ({waiting_for})")
            chunk = os.read(self._from_chrome, 1 << 20)
            if not chunk:
                raise DevToolsError(f"Chromium closed its DevTools pipe ({waiting_for})")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def open(self, url: str, width: int = 1400, height: int = 3000) -> Page:
        """A new tab showing `url` once its load event fired."""
        target = self.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.send("Target.attachToTarget", {"targetId": target, "flatten": True})[
            "sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.send(f"{domain}.enable", session=session)
        self.send("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False},
                  session=session)
        self.send("Page.navigate", {"url": url}, session=session)
        self.wait_event("Page.loadEventFired", session)
        return Page(self, session, target)

    def close(self) -> None:
        try:
            self.send("Browser.close", timeout=5)
        except (DevToolsError, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=10)
        for fd in (self._to_chrome, self._from_chrome):
            try:
                os.close(fd)
            except OSError:
                pass


class Page:
    """One tab: evaluate JavaScript, take screenshots, see what events it raised."""

    def __init__(self, browser: Chromium, session: str, target: str) -> None:
        self.browser, self.session, self.target = browser, session, target

    def eval(self, expression: str):
        """The value of a JavaScript expression (a promise is awaited)."""
        result = self.browser.send("Runtime.evaluate",
                                   {"expression": expression, "returnByValue": True,
                                    "awaitPromise": True},
                                   session=self.session)
        if "exceptionDetails" in result:
            raise DevToolsError(f"{expression!r} raised {result['exceptionDetails']}")
        return result["result"].get("value")

    def screenshot(self) -> bytes:
        data = self.browser.send("Page.captureScreenshot", {"format": "png"},
                                 session=self.session)["data"]
        return base64.b64decode(data)

    def events(self, method: str) -> list[dict]:
        return [e for e in self.browser.events
                if e.get("method") == method and e.get("sessionId") == self.session]

    def close(self) -> None:
        self.browser.send("Target.closeTarget", {"targetId": self.target})


@pytest.fixture(scope="session")
def chromium(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Chromium]:
    chromium_or_skip()
    browser = Chromium(tmp_path_factory.mktemp("chromium-profile"))
    try:
        yield browser
    finally:
        browser.close()


@pytest.fixture
def run_copy(tmp_path: Path):
    """Copy a fixture run folder into tmp_path (to edit it) and return the copy's path."""

    def copy(source: Path, name: str | None = None) -> Path:
        target = tmp_path / (name or source.name)
        shutil.copytree(source, target)
        return target

    return copy


def hostile_run(run_copy) -> Path:
    """A copy of seed 1 whose first trace and config carry HTML/JS payloads."""
    run = run_copy(LLMDP_RUNS[0], "hostile")
    config = json.loads((run / "config.json").read_text())
    config["model"] = "<b>model</b>"
    (run / "config.json").write_text(json.dumps(config))
    first = json.loads((run / "results.jsonl").read_text().splitlines()[0])["game"]
    trace = run / "traces" / (first.replace("/", "__") + ".jsonl")
    lines = [json.loads(line) for line in trace.read_text().splitlines()]
    lines[0]["task"] = "put a <img src=x onerror=\"window.pwned='task'\"> in shelf & more."
    lines[0]["scene"] = "</script><script>window.pwned='scene'</script>"
    lines[1]["observation"] = PAYLOAD
    lines[1]["action"] = "<img src=x onerror=\"window.pwned='action'\">"
    lines[1]["thought"] = "<iframe src=\"javascript:window.parent.pwned='thought'\"></iframe>"
    lines[1]["worlds"][0] = {"<b>h1</b>": "<script>window.pwned='world'</script>"}
    lines[1]["plans"][0]["plan"][0] = "<svg onload=\"window.pwned='plan'\">"
    for plan in lines[1]["plans"]:  # as the agent writes them: in the worlds' order, unnamed
        del plan["world"]
    lines[1]["plans"][1]["message"] = "<i>timed out</i>"
    lines[1]["chosen"]["reason"] = "<a href=\"javascript:window.pwned='reason'\">why</a>"
    trace.write_text("".join(json.dumps(line) + "\n" for line in lines))
    return run
