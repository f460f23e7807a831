"""Writes outside a run folder (`report --out/--html`): symlinks followed, devices and pipes
written in place and never replaced, folders refused, all in one clear line."""

from __future__ import annotations

import os
import stat
import threading
import time
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.errors import UnsafeFileError, WriteError
from llmdp.files import read_plain_file, write_text_atomically

RUN = str(Path(__file__).parent / "report" / "fixtures" / "llmdp-s1")


def _identity(path: Path | str) -> tuple[int, int, int]:
    info = os.lstat(path)
    return info.st_mode, info.st_rdev, info.st_ino


@pytest.mark.parametrize("flag", ["--out", "--html"])
def test_a_symlink_is_followed_not_replaced(tmp_path: Path, flag: str) -> None:
    target = tmp_path / "real.md"
    target.write_text("old")
    target.chmod(0o640)
    link = tmp_path / "link.md"
    link.symlink_to(target)
    assert llmdp(["report", RUN, flag, str(link)]) == 0
    assert link.is_symlink() and link.resolve() == target
    assert "Average accuracy" in target.read_text()
    assert stat.S_IMODE(target.stat().st_mode) == 0o640  # the replaced file keeps its mode
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.md", "real.md"]


def test_dev_null_is_written_in_place_and_stays_a_device() -> None:
    before = _identity("/dev/null")
    assert llmdp(["report", RUN, "--out", "/dev/null", "--format", "csv"]) == 0
    assert _identity("/dev/null") == before


@pytest.mark.skipif(os.geteuid() != 0, reason="making device nodes needs root")
@pytest.mark.parametrize(("minor", "code", "words"), [(3, 0, ""), (7, 2, "No space left")])
def test_a_device_node_is_never_turned_into_a_file(tmp_path: Path, capsys, minor, code,
                                                   words) -> None:
    device = tmp_path / "device"  # our own copy of /dev/null (1, 3) or /dev/full (1, 7)
    os.mknod(device, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
    before = _identity(device)
    assert llmdp(["report", RUN, "--html", str(device)]) == code
    assert _identity(device) == before
    assert words in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["device"]


def test_a_pipe_is_written_in_place_or_refused_at_once(tmp_path: Path, capsys) -> None:
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    assert llmdp(["report", RUN, "--out", str(fifo), "--format", "csv"]) == 2  # no reader
    assert "No such device or address" in capsys.readouterr().err
    received: list[bytes] = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_bytes()))
    reader.start()
    for _ in range(500):  # until the reader has the pipe open
        try:
            write_text_atomically(fifo, "label,seeds\n")
            break
        except WriteError:
            time.sleep(0.01)
    reader.join(timeout=10)
    assert received == [b"label,seeds\n"] and stat.S_ISFIFO(os.lstat(fifo).st_mode)


def test_a_folder_is_refused_in_one_line(tmp_path: Path, capsys) -> None:
    assert llmdp(["report", RUN, "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "is a folder" in err


def test_read_plain_file_bounds_and_refuses(tmp_path: Path) -> None:
    plain = tmp_path / "plain"
    plain.write_bytes(b"12345")
    assert read_plain_file(plain, 5) == b"12345"
    assert read_plain_file(tmp_path / "absent", 5) is None
    with pytest.raises(UnsafeFileError, match="larger than 4 bytes"):
        read_plain_file(plain, 4)
    (tmp_path / "link").symlink_to(plain)
    with pytest.raises(UnsafeFileError, match="symbolic link"):
        read_plain_file(tmp_path / "link", 5)
    with pytest.raises(UnsafeFileError, match="a folder"):
        read_plain_file(tmp_path, 5)
