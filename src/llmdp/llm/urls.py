"""The endpoint's URL as requests use it, and the header its key goes in (Azure's differs)."""

from __future__ import annotations

from urllib.parse import parse_qsl, urlsplit, urlunsplit

from llmdp.redact import public_url


def redact_url(url: str) -> str:
    """The URL without user info, query or fragment, so that errors never leak credentials."""
    return public_url(url) or ""


def request_url(url: str) -> tuple[str, dict[str, str]]:
    """The base URL requests are built on (no query: the SDK appends paths to it) and the
    query fields to send with every request (``?api_key=...`` stays a query field)."""
    parts = urlsplit(url)
    base = urlunsplit((parts.scheme, parts.netloc, parts.path.rstrip("/"), "", ""))
    return base, dict(parse_qsl(parts.query, keep_blank_values=True))


def is_azure(url: str) -> bool:
    """Whether the base URL is Azure OpenAI's (its host, or its deployments path)."""
    parts = urlsplit(url)
    host = (parts.hostname or "").lower()
    return (host.endswith((".openai.azure.com", ".cognitiveservices.azure.com",
                           ".services.ai.azure.com"))
            or "/openai/deployments/" in parts.path)


def auth_headers(url: str, key: str) -> dict[str, str]:
    """The key's header: Azure OpenAI's ``api-key``, everyone else's bearer token."""
    if is_azure(url):
        return {"api-key": key}
    return {"Authorization": f"Bearer {key}"}
