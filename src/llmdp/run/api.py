"""`llmdp.evaluate`: `llmdp eval` from Python (a notebook, a script), as lm-evaluation-harness'
`simple_evaluate` is its command from Python.

The same resumable run loop in the same run folder, so a notebook and the command share runs;
the typed summary comes back instead of an exit code, and what the command would report as an
error (a bad option, missing data, a dead endpoint, a failed write, repeated failures) raises
llmdp's exception instead. Ctrl-C stops the run as in the command (the partial summary is
written) and is raised on as KeyboardInterrupt.
"""

from __future__ import annotations

import difflib
from dataclasses import asdict, fields
from typing import TYPE_CHECKING, Any

from llmdp.config import RunConfig, check_combinations, check_values
from llmdp.errors import ConfigError, LLMDPError
from llmdp.run.summary_types import Summary

if TYPE_CHECKING:
    from rich.console import Console


def evaluate(config: RunConfig | None = None, /, *, console: Console | None = None,
             quiet: bool = False, **options: Any) -> Summary:
    """Play (or resume) the run of ``config`` (else of ``RunConfig(**options)``) and return its
    summary.json as a `Summary`; ``quiet`` prints nothing, ``console`` prints there."""
    from rich.console import Console

    from llmdp.run.run import run_loop

    config = _config(config, options)
    outcome = run_loop(config, console or Console(quiet=quiet))
    if isinstance(outcome.ending, KeyboardInterrupt):
        raise KeyboardInterrupt
    if isinstance(outcome.ending, LLMDPError):  # a failed write, repeated failures
        raise outcome.ending
    assert outcome.summary is not None  # only a failed write leaves it unwritten
    return Summary.from_dict(outcome.summary)


def _config(config: RunConfig | None, options: dict[str, Any]) -> RunConfig:
    """The run's configuration, checked as `llmdp eval` checks its options."""
    if config is not None and options:
        raise ConfigError("pass a RunConfig or its fields as keywords, not both: "
                          "dataclasses.replace(config, ...) changes a RunConfig")
    if config is None:
        known = [f.name for f in fields(RunConfig)]
        for name in options:
            if name not in known:
                close = difflib.get_close_matches(name, known, n=1)
                hint = f" (did you mean {close[0]}?)" if close else ""
                raise ConfigError(f"RunConfig has no field {name!r}{hint}")
        config = RunConfig(**options)
    check_values(asdict(config))
    check_combinations(config)
    return config
