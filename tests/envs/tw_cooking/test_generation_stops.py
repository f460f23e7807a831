"""A large generation stops on the first Ctrl-C or SIGTERM, with its workers and the resource
tracker, and leaves no temporary folder (its own nor TextWorld's Inform projects)."""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

import pytest

from llmdp.envs.tw_cooking.settings import PRESETS
from tests.support.processes import (
    ctrl_c_delivered,
    kill_all,
    new_tag,
    survivors,
    tagged,
    tagged_env,
    wait_until,
)

SLUG = PRESETS["small"].slug
DEADLINE_S = 120


@pytest.mark.parametrize("signum, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_stops_a_large_generation_with_its_children(tmp_path: Path, signum: int,
                                                             code: int) -> None:
    data, scratch = tmp_path / "data", tmp_path / "tmp"
    scratch.mkdir()
    tag = new_tag()
    command = [sys.executable, "-m", "llmdp.cli", "data", "--env", "tw-cooking", "--settings",
               "small", "--split", "seeds:1-100000", "--workers", "1", "--data", str(data)]
    with ctrl_c_delivered():
        process = subprocess.Popen(command, env=tagged_env(tag, TMPDIR=str(scratch)),
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # Under way: the worker and the resource tracker started, and a game being made.
        started = wait_until(lambda: len(tagged(tag)) >= 3 and
                             any((data / SLUG).glob(".seed-*")), DEADLINE_S)
        assert started, "generation did not start"
        process.send_signal(signum)  # to the main process only, as `timeout -s INT` does
        _, err = process.communicate(timeout=DEADLINE_S)
        assert process.returncode == code, err
        assert "Traceback" not in err, err
        assert survivors(tag) == {}  # no worker, no resource tracker
        assert list((data / SLUG).glob(".seed-*")) == []
        assert list(scratch.glob("tmp_inform*")) == []
    finally:
        if process.poll() is None:
            process.kill()
            process.wait(timeout=DEADLINE_S)
        kill_all(tag)
