"""`import llmdp` shows its API: dir() lists the public names, lazy ones included."""

from __future__ import annotations

import llmdp


def test_dir_lists_the_public_names_and_not_the_imports() -> None:
    names = dir(llmdp)
    assert {"RunConfig", "build_agent", "play_episode", "environment", "__version__"} <= set(names)
    assert "Any" not in names and "TYPE_CHECKING" not in names
    for name in llmdp.__all__:
        assert getattr(llmdp, name) is not None
