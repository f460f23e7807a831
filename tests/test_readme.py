"""The README's Python API example runs as written, on a real game."""

from __future__ import annotations

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def python_blocks(text: str) -> list[str]:
    return re.findall(r"```python\n(.*?)```", text, flags=re.DOTALL)


def test_the_python_api_example_runs(capsys) -> None:
    (block,) = python_blocks(README.read_text(encoding="utf-8"))
    exec(compile(block, str(README), "exec"), {"__name__": "readme"})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "True 9 None"  # the first valid_train game, won in 9 steps at seed 1
    assert lines[1].startswith("{'kind': 'end', 'success': True")


def test_version_is_the_package_s() -> None:
    from importlib import metadata

    import llmdp

    assert llmdp.__version__ == metadata.version("llmdp")
