"""Reading the JSON files llmdp writes for itself (the location priors): one header check.

Each such file names its format and version at the top, so a file of another program, or of
another llmdp release, is refused with what it is and how to rebuild it, never half-read.
"""

from __future__ import annotations

import json
from typing import Any

from llmdp.errors import DataError


def read_versioned_json(text: str, where: str, *, format: str, version: int,
                        fix: str) -> dict[str, Any]:
    """The file's top-level object, checked to be ``format`` at ``version``; a `DataError`
    naming ``where``, what is wrong and ``fix`` otherwise."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise DataError(f"{where} is not valid JSON ({exc}): {fix}") from None
    if not isinstance(data, dict) or data.get("format") != format:
        raise DataError(f"{where} is not an {format} file: {fix}")
    if data.get("version") != version:
        raise DataError(f"{where} has format version {data.get('version')!r}, this llmdp reads "
                        f"version {version}: {fix}")
    return data
