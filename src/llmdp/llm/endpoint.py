"""The endpoint's URL and key, checked before anything is sent: one line naming what is wrong.

Without it a URL without a scheme reaches urllib as "unknown url type" (a traceback), one
without a host or with a space reaches http.client (whose error prints the URL, query key and
all), and a key ending in a newline is refused by httpx as an illegal header, reported as "no
server running". Nothing here prints the key, nor the URL's user info or query.
"""

from __future__ import annotations

from urllib.parse import urlsplit

from llmdp.errors import ConfigError
from llmdp.redact import add_secret, public_url, url_credentials

SCHEMES = ("http", "https")
EXAMPLE = "e.g. http://localhost:8000/v1 for vLLM, http://localhost:11434/v1 for Ollama"
_NAMES = {" ": "a space", "\n": "a newline", "\r": "a carriage return", "\t": "a tab"}


def checked_base_url(url: str, source: str = "--base-url") -> str:
    """``url`` if it is an http(s) URL with a host; else a ConfigError naming ``source``
    (--base-url or OPENAI_BASE_URL), what is wrong and the fix."""
    for secret in url_credentials(url):  # malformed: the whole URL counts as a secret
        add_secret(secret)
    where = f"{source} {public_url(url)}"
    for at, char in enumerate(url):
        if char.isspace() or not char.isprintable() or not char.isascii():
            what = _NAMES.get(char) or (f"a control character (U+{ord(char):04X})"
                                        if char.isascii() or not char.isprintable()
                                        else f"the non-ASCII character {char!r}")
            raise ConfigError(f"{where}: the URL has {what} at character {at + 1}: remove it "
                              "(percent-encode it if it belongs there), " + EXAMPLE)
    try:
        parts = urlsplit(url)
        host, _port = parts.hostname, parts.port
    except ValueError as exc:  # an unclosed "[", a port that is not a number or out of range
        raise ConfigError(f"{source}: the URL is malformed ({exc}): write "
                          f"http://HOST:PORT/v1, {EXAMPLE}") from None
    if parts.scheme.lower() not in SCHEMES or not url.lower().startswith(
            tuple(f"{s}://" for s in SCHEMES)):
        raise ConfigError(f"{where}: the URL needs a scheme, http:// or https:// "
                          f"({EXAMPLE})")
    if not host:
        raise ConfigError(f"{where}: the URL names no host: write http://HOST:PORT/v1, "
                          f"{EXAMPLE}")
    return url


def checked_api_key(key: str) -> str:
    """``key`` if it can be sent as a bearer token; else a ConfigError saying which character
    is wrong (never the key itself) and to fix OPENAI_API_KEY."""
    add_secret(key)
    for at, char in enumerate(key):
        if char.isspace() or not char.isprintable() or not char.isascii():
            what = _NAMES.get(char) or ("a non-ASCII character" if not char.isascii()
                                        else f"a control character (U+{ord(char):04X})")
            where = (f"ends in {what}" if at == len(key) - 1 else f"starts with {what}"
                     if at == 0 else f"has {what} at character {at + 1}")
            raise ConfigError(f"OPENAI_API_KEY {where}: an HTTP header cannot carry "
                              "it; set the key again without it (e.g. export "
                              "OPENAI_API_KEY=\"$(tr -d '[:space:]' < keyfile)\")")
    return key
