"""The simulator's start-up errors, without starting a JVM."""

from __future__ import annotations

import pytest

from llmdp.envs.scienceworld import jvm


def test_no_java_is_one_line_naming_the_install(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(jvm.shutil, "which", lambda name: None)
    monkeypatch.delenv("JAVA_HOME", raising=False)
    with pytest.raises(jvm.SimulatorError, match="default-jre-headless") as caught:
        jvm.Simulator()
    assert "\n" not in str(caught.value)


def test_a_java_that_does_not_start_is_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    import py4j.java_gateway

    def broken(**_kw):
        raise OSError("exec format error")

    monkeypatch.setattr(py4j.java_gateway, "launch_gateway", broken)
    with pytest.raises(jvm.SimulatorError, match="JVM did not start .*exec format error"):
        jvm.Simulator()
