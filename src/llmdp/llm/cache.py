"""A persistent response cache in SQLite, shared safely by parallel workers.

Keyed by a sha256 of the endpoint (its public URL), model, every message and the request
parameters (canonical JSON), so an answer from one server is never replayed to a run against
another; it stores the answer's text (cleaned of secrets, `redact`) and usage only, never a
key or a header. WAL mode and a busy timeout let several worker processes read and write the
same file at once. `check` finds a damaged or foreign file before a run starts.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import sqlite3
import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from llmdp.cache_dirs import cache_root, make_private_dirs
from llmdp.errors import ConfigError
from llmdp.llm.client import ChatModel, Completion, Message
from llmdp.llm.usage import MAX_CALL_TOKENS
from llmdp.redact import clean_text

log = logging.getLogger(__name__)

KEY_VERSION = 2  # bump when the key's recipe changes, so old entries are not reused wrongly
COLUMNS = ("key", "model", "text", "prompt_tokens", "completion_tokens", "estimated",
           "created_at")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS responses (
    key TEXT PRIMARY KEY,
    model TEXT NOT NULL,
    text TEXT NOT NULL,
    prompt_tokens INTEGER NOT NULL,
    completion_tokens INTEGER NOT NULL,
    estimated INTEGER NOT NULL DEFAULT 0,
    created_at REAL NOT NULL
)
"""


def default_cache_path() -> Path:
    """``$XDG_CACHE_HOME/llmdp/responses.sqlite``, or ``~/.cache/llmdp/responses.sqlite``."""
    return cache_root() / "responses.sqlite"


def cache_key(model: str, messages: Sequence[Message], params: Mapping[str, Any],
              endpoint: str = "") -> str:
    """sha256 of the canonical JSON of everything that determines the answer: the endpoint
    (public URL, no credentials), the model, every message and the parameters."""
    payload = {
        "v": KEY_VERSION,
        "endpoint": endpoint,
        "model": model,
        "messages": [dict(m) for m in messages],
        "params": dict(params),
    }
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"), ensure_ascii=False)
    return hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()


@dataclass(frozen=True)
class CachedResponse:
    """What the cache holds for one key: the text and the usage of the original call."""

    text: str
    prompt_tokens: int
    completion_tokens: int
    estimated: bool


def _create_private_file(path: Path) -> None:
    try:
        fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600)
    except FileExistsError:
        return
    os.close(fd)
    os.chmod(path, 0o600)  # in case the umask took bits away or added none we wanted


class ResponseCache:
    """Maps a request key to its answer; one SQLite file, opened lazily in each process."""

    def __init__(self, path: str | os.PathLike[str] | None = None, *, busy_timeout_s: float = 30.0):
        self.path = Path(path).expanduser() if path is not None else default_cache_path()
        self.busy_timeout_s = busy_timeout_s
        self._conn: sqlite3.Connection | None = None
        self._pid = 0
        self._lock = threading.Lock()

    def __repr__(self) -> str:
        return f"ResponseCache({str(self.path)!r})"

    def __getstate__(self) -> dict[str, Any]:
        # A connection must not cross a fork or a pickle: each worker opens its own.
        return {"path": self.path, "busy_timeout_s": self.busy_timeout_s}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__init__(state["path"], busy_timeout_s=state["busy_timeout_s"])

    def _connect(self) -> sqlite3.Connection:
        if self._conn is not None and self._pid == os.getpid():
            return self._conn
        try:
            make_private_dirs(self.path.parent)
            _create_private_file(self.path)
            conn = sqlite3.connect(
                self.path,
                timeout=self.busy_timeout_s,
                isolation_level=None,  # autocommit: each put is its own short transaction
                check_same_thread=False,
            )
            conn.execute(f"PRAGMA busy_timeout = {int(self.busy_timeout_s * 1000)}")
            conn.execute("PRAGMA journal_mode = WAL")
            conn.execute("PRAGMA synchronous = NORMAL")
            conn.execute(_SCHEMA)
        except (sqlite3.Error, OSError) as exc:
            raise ConfigError(
                f"cannot use the LLM response cache at {self.path}: {exc}. Fix: pass "
                "--cache PATH to a writable file, delete a damaged cache file, or use --no-cache"
            ) from None
        self._conn, self._pid = conn, os.getpid()
        return conn

    def check(self) -> None:
        """Open the cache and read it once: ConfigError naming the fix if it is damaged or
        another program's file (called before a run's first episode, not inside each)."""
        fix = ("Fix: delete or move the file, pass --cache PATH to another file, or use "
               "--no-cache")
        with self._lock:
            conn = self._connect()
            try:
                names = tuple(row[1] for row in conn.execute("PRAGMA table_info(responses)"))
                conn.execute("SELECT COUNT(*) FROM responses").fetchone()
            except sqlite3.Error as exc:
                raise ConfigError(f"the LLM response cache {self.path} is damaged ({exc}). "
                                  f"{fix}") from None
        if names != COLUMNS:
            raise ConfigError(f"{self.path} is not an llmdp response cache (its responses table "
                              f"has columns {', '.join(names)}). {fix}")

    def get(self, key: str) -> CachedResponse | None:
        """The stored answer for ``key``, or None."""
        with self._lock:
            conn = self._connect()
            try:
                row = conn.execute(
                    "SELECT text, prompt_tokens, completion_tokens, estimated "
                    "FROM responses WHERE key = ?",
                    (key,),
                ).fetchone()
            except sqlite3.Error as exc:
                log.warning("LLM cache read failed (%s); asking the model instead", exc)
                return None
        if row is None:
            return None
        try:
            return CachedResponse(clean_text(str(row[0])), _count(row[1]), _count(row[2]),
                                  bool(row[3]))
        except (TypeError, ValueError):
            log.warning("LLM cache entry %s is damaged; asking the model instead", key[:12])
            return None

    def put(self, key: str, model: str, completion: Completion) -> None:
        """Store an answer; a failed write costs a future call, so it warns instead of raising."""
        with self._lock:
            conn = self._connect()
            try:
                conn.execute(
                    "INSERT OR REPLACE INTO responses VALUES (?, ?, ?, ?, ?, ?, ?)",
                    (
                        key,
                        clean_text(model),
                        clean_text(completion.text),  # the choke point: no key is stored
                        _count(completion.prompt_tokens),
                        _count(completion.completion_tokens),
                        int(completion.estimated),
                        time.time(),
                    ),
                )
            except sqlite3.Error as exc:
                log.warning("LLM cache write failed (%s); the answer is not cached", exc)

    def __len__(self) -> int:
        with self._lock:
            return int(self._connect().execute("SELECT COUNT(*) FROM responses").fetchone()[0])

    def close(self) -> None:
        """Close this process's connection (it reopens on the next use)."""
        with self._lock:
            if self._conn is not None and self._pid == os.getpid():
                self._conn.close()
            self._conn = None


def _count(value: Any) -> int:
    """A token count as stored: a whole number from 0 to MAX_CALL_TOKENS."""
    return min(max(int(value), 0), MAX_CALL_TOKENS)


class CachedChatClient:
    """A ChatModel that answers repeated temperature-0 requests from a ResponseCache.

    A hit costs 0 tokens and is marked ``cached=True``; requests at another temperature go
    straight to the model, since their answers are meant to differ. The key holds the request
    as shaped for the model (token field, effort, constraint), so a change of any of them is
    another answer.
    """

    def __init__(self, client: Any, cache: ResponseCache | None) -> None:
        self.client = client
        self.cache = cache
        self.model: str = client.model
        self.hits = 0
        self.misses = 0

    def __repr__(self) -> str:
        return f"CachedChatClient({self.client!r}, {self.cache!r})"

    @property
    def endpoint(self) -> str:
        """The wrapped client's endpoint (redacted)."""
        return getattr(self.client, "endpoint", "")

    @property
    def shape(self) -> Any:
        """The wrapped client's request shape (`shaping.RequestShape`), if it has one."""
        return getattr(self.client, "shape", None)

    def complete(self, messages: Sequence[Message], **params: Any) -> Completion:
        """The cached answer if there is one, else the model's (then stored)."""
        if self.cache is None or not _deterministic(self.client, params):
            return self.client.complete(messages, **params)
        key = cache_key(self.model, messages, self.client.request_params(params), self.endpoint)
        hit = self.cache.get(key)
        if hit is not None:
            self.hits += 1
            return Completion(hit.text, 0, 0, cached=True, estimated=hit.estimated, attempts=0)
        self.misses += 1
        answer = self.client.complete(messages, **params)
        if not answer.cut:  # a cut answer is a failure to fix (--max-tokens), not to replay
            # Keyed on what was finally sent: a refused parameter reshapes the request.
            shaped = cache_key(self.model, messages, self.client.request_params(params),
                               self.endpoint)
            self.cache.put(shaped, self.model, answer)
        return answer


def _deterministic(client: Any, params: Mapping[str, Any]) -> bool:
    """A temperature-0 request (asked for; a reasoning model may take no temperature)."""
    check = getattr(client, "deterministic", None)
    if check is not None:
        return bool(check(params))
    return client.request_params(params).get("temperature") == 0


def with_cache(client: ChatModel, cache: ResponseCache | None) -> ChatModel:
    """``client`` behind ``cache``, or ``client`` itself when caching is off (--no-cache)."""
    return client if cache is None else CachedChatClient(client, cache)
