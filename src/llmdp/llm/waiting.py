"""How long to wait before retrying an LLM call, and saying so when the wait is long.

A server's Retry-After is its own text: ``Retry-After: 99999999`` once made each retry wait
the 120 s cap without a word (ten minutes a call). A wait of `LONG_WAIT_S` or more is one
line on stderr naming the endpoint, the reason, the wait and the retry; a server asking for
more than `FAIL_FAST_FACTOR` times the cap is not waited for at all: the call fails now with
what the server asked, since its retries would only be refused again.
"""

from __future__ import annotations

import email.utils
import sys
import time
from collections.abc import Mapping

from llmdp.errors import LLMError
from llmdp.redact import clean_text

LONG_WAIT_S = 10.0
FAIL_FAST_FACTOR = 10.0


def retry_delay(asked: float | None, backoff: float, cap: float, *, endpoint: str, reason: str,
                retry: int, retries: int) -> float:
    """Seconds to wait before retry ``retry`` of ``retries``: the server's ``asked`` (its
    Retry-After) up to ``cap``, else ``backoff``; LLMError when it asks for far longer."""
    if asked is not None and asked > FAIL_FAST_FACTOR * cap:
        raise LLMError(clean_text(
            f"LLM endpoint {endpoint} answered {reason} and asks to wait {asked:.0f} s before "
            f"a retry (Retry-After), far over the {cap:g} s llmdp waits: rerun later "
            "(finished episodes are kept), or use another endpoint"))
    delay = min(backoff if asked is None else asked, cap)
    if delay >= LONG_WAIT_S:
        note = f" (Retry-After asked {asked:.0f} s)" if asked is not None and asked > cap else ""
        say(f"llmdp: note: {endpoint} answered {reason}: waiting {delay:.0f} s{note}, retry "
            f"{retry} of {retries}")
    return delay


def say(line: str) -> None:
    """One line on stderr (workers share it with the run), cleaned of secrets."""
    print(clean_text(" ".join(line.split())), file=sys.stderr, flush=True)


def parse_retry_after(headers: Mapping[str, str] | None) -> float | None:
    """Seconds a server asks us to wait (``retry-after-ms``, ``Retry-After`` seconds or date)."""
    if not headers:
        return None
    for name, divisor in (("retry-after-ms", 1000.0), ("retry-after", 1.0)):
        value = headers.get(name)
        if value is None:
            continue
        try:
            seconds = float(value) / divisor
        except ValueError:
            parsed = email.utils.parsedate_tz(value) if divisor == 1.0 else None
            if parsed is None:
                continue
            seconds = email.utils.mktime_tz(parsed) - time.time()
        if seconds == seconds:  # not NaN
            return max(0.0, seconds)
    return None
