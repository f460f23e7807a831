"""The one choke point for secrets and unencodable text: every writer passes through `scrub`.

What llmdp writes (the response cache, results.jsonl, traces, config.json, the report, the
console's error lines) comes partly from servers and models, which may echo the API key. So
every writer calls `scrub` (structured data) or `redact` (finished text) just before writing,
and the LLM client cleans each answer at the boundary (`clean_text`). Known secrets are
``$OPENAI_API_KEY``, keys handed to a client, and credentials in a base URL (user info,
key-like query values), each registered with `add_secret`; bearer tokens are redacted
wherever they appear. Lone surrogates (JSON can carry them, UTF-8 cannot) become U+FFFD.
"""

from __future__ import annotations

import base64
import os
import re
import threading
from typing import Any
from urllib.parse import parse_qsl, unquote, urlsplit, urlunsplit

REDACTED = "[redacted]"
MIN_SECRET = 8  # shorter values would redact ordinary words (and JSON's own, like "true")
MIN_PREFIX = 12  # a key cut short (by a server or a log) is still redacted from this length
PLACEHOLDERS = frozenset({"no-key", "sk-no-key", "EMPTY", "none"})  # local servers' dummies
_CREDENTIAL_NAME = re.compile(r"key|token|secret|pass|auth|sig|cred", re.IGNORECASE)
_BEARER = re.compile(r"(?i)\b(bearer\s+)[A-Za-z0-9._~+/=-]{4,}")
_SURROGATE = re.compile("[\ud800-\udfff]")

_registered: set[str] = set()
_lock = threading.Lock()


def add_secret(value: str | None) -> None:
    """Remember a secret for this process, so that every writer redacts it from now on."""
    if isinstance(value, str) and len(value) >= MIN_SECRET and value not in PLACEHOLDERS:
        with _lock:
            _registered.add(value)


def url_credentials(url: str | None) -> list[str]:
    """The secrets inside a URL: user name, password, and values of key-like query fields."""
    if not url:
        return []
    try:
        parts = urlsplit(url)
        user, password = unquote(parts.username or ""), unquote(parts.password or "")
        found = [user, password, _basic(user, password) if password else ""]
        found += [v for k, v in parse_qsl(parts.query) if _CREDENTIAL_NAME.search(k)]
    except ValueError:  # a malformed port or bracket: treat the whole URL as secret
        return [url]
    return [s for s in found if s]


def _basic(user: str, password: str) -> str:
    """The Basic auth token httpx sends for a URL's user info (a server may echo it)."""
    return base64.b64encode(f"{user}:{password}".encode()).decode("ascii")


def public_url(url: str | None) -> str | None:
    """The URL as it may be stored and shown: no user info, query or fragment."""
    if url is None:
        return None
    try:
        parts = urlsplit(url)
        host = parts.hostname or ""
        port = parts.port
    except ValueError:
        return "[unreadable URL]"
    if ":" in host:  # an IPv6 address keeps its brackets
        host = f"[{host}]"
    if port is not None:
        host = f"{host}:{port}"
    return urlunsplit((parts.scheme, host, parts.path.rstrip("/"), "", ""))


def known_secrets() -> list[str]:
    """Every secret to redact now, longest first (so a key inside a longer one goes whole)."""
    found = set(_registered)
    key = os.environ.get("OPENAI_API_KEY") or ""
    if len(key) >= MIN_SECRET and key not in PLACEHOLDERS:
        found.add(key)
    found.update(s for s in url_credentials(os.environ.get("OPENAI_BASE_URL"))
                 if len(s) >= MIN_SECRET)
    return sorted(found, key=len, reverse=True)


def redact(text: str) -> str:
    """``text`` without any known secret (whole, or a long enough head of one) or bearer token."""
    found = known_secrets()
    for secret in found:  # whole secrets first: a head of one must not break up another
        if secret in text:
            text = text.replace(secret, REDACTED)
    for secret in found:
        if len(secret) > MIN_PREFIX and secret[:MIN_PREFIX] in text:
            text = _redact_heads(text, secret)
    return _BEARER.sub(lambda m: m.group(1) + REDACTED, text) if "earer" in text else text


def _redact_heads(text: str, secret: str) -> str:
    """Redact each run of ``text`` that is a head of ``secret`` of MIN_PREFIX characters or more."""
    out, start = [], 0
    head = secret[:MIN_PREFIX]
    while (at := text.find(head, start)) >= 0:
        end = at + MIN_PREFIX
        while end < len(text) and end - at < len(secret) and text[end] == secret[end - at]:
            end += 1
        out += [text[start:at], REDACTED]
        start = end
    return "".join(out) + text[start:]


def clean_text(text: str) -> str:
    """Text safe to keep and write: lone surrogates replaced, secrets redacted."""
    if _SURROGATE.search(text):
        text = _SURROGATE.sub("\ufffd", text)
    return redact(text)


def scrub(value: Any) -> Any:
    """``value`` (JSON-like: dicts, lists, strings, numbers) with every string cleaned."""
    if isinstance(value, str):
        return clean_text(value)
    if isinstance(value, dict):
        return {scrub(k) if isinstance(k, str) else k: scrub(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [scrub(v) for v in value]
    return value
