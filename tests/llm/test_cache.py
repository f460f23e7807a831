"""The SQLite response cache: hits without traffic, keys, permissions, secrets, parallel writers."""

from __future__ import annotations

import os
import pickle
import stat
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from llmdp.errors import ConfigError
from llmdp.llm.cache import (
    CachedChatClient,
    ResponseCache,
    cache_key,
    default_cache_path,
    with_cache,
)
from llmdp.llm.client import ChatClient, Completion, RetryPolicy

KEY = "sk-test-SECRET123"
ASK = [{"role": "user", "content": "Where is the mug?"}]


def cached_client(server, path: Path, **options) -> CachedChatClient:
    client = ChatClient(
        "scripted", server.url, KEY, retry=RetryPolicy(1, 0.01), sleep=lambda _: None, **options
    )
    return CachedChatClient(client, ResponseCache(path))


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_second_identical_call_is_a_hit_with_no_request(openai_server, tmp_path):
    openai_server.push("In the cabinet.")
    llm = cached_client(openai_server, tmp_path / "c.sqlite")
    first = llm.complete(ASK, max_tokens=20)
    second = llm.complete(ASK, max_tokens=20)
    assert len(openai_server.chat_requests) == 1
    assert first.text == second.text == "In the cabinet."
    assert not first.cached and first.tokens > 0
    assert second.cached and second.tokens == 0
    assert (llm.hits, llm.misses) == (1, 1)
    # a fresh process-level view of the same file (another worker, or the next run) hits too
    again = cached_client(openai_server, tmp_path / "c.sqlite").complete(ASK, max_tokens=20)
    assert again.cached and len(openai_server.chat_requests) == 1


def test_key_depends_on_model_messages_and_params(openai_server, tmp_path):
    base = cache_key("m", ASK, {"temperature": 0, "max_tokens": 20})
    assert base == cache_key("m", [dict(ASK[0])], {"max_tokens": 20, "temperature": 0})
    assert base != cache_key("other", ASK, {"temperature": 0, "max_tokens": 20})
    assert base != cache_key("m", ASK, {"temperature": 0, "max_tokens": 21})
    assert base != cache_key("m", [{"role": "user", "content": "Where is the cup?"}], {})
    openai_server.push("a", "b")
    llm = cached_client(openai_server, tmp_path / "c.sqlite")
    assert llm.complete(ASK, max_tokens=20).text == "a"
    assert llm.complete(ASK, max_tokens=30).text == "b"


def test_nonzero_temperature_bypasses_the_cache(openai_server, tmp_path):
    openai_server.push("one", "two")
    llm = cached_client(openai_server, tmp_path / "c.sqlite", temperature=0.7)
    assert [llm.complete(ASK).text, llm.complete(ASK).text] == ["one", "two"]
    assert len(llm.cache) == 0


def test_no_cache_means_the_plain_client(openai_server):
    client = ChatClient("scripted", openai_server.url, KEY)
    assert with_cache(client, None) is client


def test_files_are_private_and_hold_no_secret(openai_server, tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    path = default_cache_path()
    assert path == tmp_path / "xdg" / "llmdp" / "responses.sqlite"
    openai_server.handler = lambda messages: f"answer to {messages[-1]['content']}"
    llm = cached_client(openai_server, path)
    for i in range(5):
        llm.complete([{"role": "user", "content": f"question {i}"}])
    assert mode(path.parent) == 0o700
    assert mode(path.parent.parent) == 0o700  # created by us too
    files = [p for p in path.parent.iterdir()]
    assert {p.name for p in files} >= {"responses.sqlite", "responses.sqlite-wal"}
    for p in files:
        assert mode(p) == 0o600, p
        data = p.read_bytes()
        assert KEY.encode() not in data
        assert b"authorization" not in data.lower() and b"bearer" not in data.lower()
    llm.cache.close()
    assert KEY.encode() not in path.read_bytes()


def test_existing_folder_is_left_alone(tmp_path):
    os.chmod(tmp_path, 0o755)
    cache = ResponseCache(tmp_path / "mine.sqlite")
    cache.put("k", "m", Completion("t", 1, 2))
    assert mode(tmp_path) == 0o755 and mode(tmp_path / "mine.sqlite") == 0o600


def test_default_path_without_xdg(monkeypatch, tmp_path):
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path))
    assert default_cache_path() == tmp_path / ".cache" / "llmdp" / "responses.sqlite"


def test_stored_usage_and_estimate_survive(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    cache.put("k", "m", Completion("text", 11, 3, estimated=True))
    hit = cache.get("k")
    assert (hit.text, hit.prompt_tokens, hit.completion_tokens, hit.estimated) == (
        "text",
        11,
        3,
        True,
    )
    assert cache.get("missing") is None
    clone = pickle.loads(pickle.dumps(cache))
    assert clone.get("k") == hit


def test_a_damaged_file_is_a_config_error(tmp_path):
    path = tmp_path / "c.sqlite"
    path.write_bytes(b"this is not a database" * 100)
    with pytest.raises(ConfigError, match="--no-cache"):
        ResponseCache(path).get("k")


WRITER = textwrap.dedent(
    """
    import sys
    from llmdp.llm.cache import ResponseCache
    from llmdp.llm.client import Completion
    cache = ResponseCache(sys.argv[1], busy_timeout_s=30)
    worker = sys.argv[2]
    for i in range(60):
        cache.put(f"{worker}-{i}", "m", Completion(f"answer {worker} {i}", i, 1))
        assert cache.get(f"{worker}-{i}") is not None
    """
)


def test_parallel_worker_processes_share_one_file(tmp_path):
    path = tmp_path / "shared.sqlite"
    workers = [
        subprocess.Popen([sys.executable, "-c", WRITER, str(path), str(w)]) for w in range(3)
    ]
    assert [w.wait(timeout=60) for w in workers] == [0, 0, 0]
    cache = ResponseCache(path)
    assert len(cache) == 180
    assert cache.get("2-59").text == "answer 2 59"


def test_an_answer_from_one_endpoint_is_never_replayed_to_another(tmp_path):
    from tests.support.openai_server import ScriptedOpenAIServer

    with ScriptedOpenAIServer(["from A"]) as a, ScriptedOpenAIServer(["from B"]) as b:
        assert cached_client(a, tmp_path / "c.sqlite").complete(ASK).text == "from A"
        assert cached_client(b, tmp_path / "c.sqlite").complete(ASK).text == "from B"
    assert cache_key("m", ASK, {}, "http://a/v1") != cache_key("m", ASK, {}, "http://b/v1")


def test_echoed_keys_surrogates_and_huge_counts_are_stored_clean(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    cache.put("k", "m", Completion(f"key {KEY}, half \udc80", 10**30, -4))
    hit = cache.get("k")
    assert hit.text == "key [redacted], half \ufffd"
    assert (hit.prompt_tokens, hit.completion_tokens) == (10_000_000, 0)
    cache.close()
    assert KEY.encode() not in (tmp_path / "c.sqlite").read_bytes()


@pytest.mark.parametrize("damage", ["garbage", "foreign"])
def test_a_damaged_cache_stops_eval_before_any_episode(tmp_path, damage, capsys, monkeypatch):
    import sqlite3

    from llmdp.cli import main as llmdp

    path = tmp_path / "c.sqlite"
    if damage == "garbage":
        path.write_bytes(b"SQLite format 3\x00" + b"\xff" * 5000)
    else:
        with sqlite3.connect(path) as conn:
            conn.execute("CREATE TABLE responses (id INTEGER, body BLOB)")
    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:9/v1")
    code = llmdp(["eval", "--split", "valid_train", "--limit", "2", "--workers", "1",
                  "--no-progress", "--cache", str(path), "--out", str(tmp_path / "run")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "--no-cache" in err, err
    assert not (tmp_path / "run" / "results.jsonl").exists()


CONVERSATIONS = {
    "system A": [{"role": "system", "content": "You find mugs."},
                 {"role": "user", "content": "Where is it?"}],
    "system B": [{"role": "system", "content": "You find plates."},
                 {"role": "user", "content": "Where is it?"}],
    "earlier turn": [{"role": "user", "content": "I lost a plate."},
                     {"role": "assistant", "content": "Look around."},
                     {"role": "user", "content": "Where is it?"}],
    "other earlier turn": [{"role": "user", "content": "I lost a mug."},
                           {"role": "assistant", "content": "Look around."},
                           {"role": "user", "content": "Where is it?"}],
    "other role": [{"role": "user", "content": "I lost a mug."},
                   {"role": "user", "content": "Look around."},
                   {"role": "user", "content": "Where is it?"}],
    "last only": [{"role": "user", "content": "Where is it?"}],
}


def test_every_message_of_a_conversation_is_in_the_key(openai_server, tmp_path):
    # Conversations that end alike but differ earlier are other questions: each is asked once
    # and answered for itself, never with another's cached answer.
    openai_server.handler = lambda messages: " | ".join(
        f"{m['role']}: {m['content']}" for m in messages)
    llm = cached_client(openai_server, tmp_path / "c.sqlite")
    answers = {name: llm.complete(messages).text for name, messages in CONVERSATIONS.items()}
    assert len(openai_server.chat_requests) == len(CONVERSATIONS)
    assert len(set(answers.values())) == len(CONVERSATIONS)
    again = {name: llm.complete(messages).text for name, messages in CONVERSATIONS.items()}
    assert again == answers and len(openai_server.chat_requests) == len(CONVERSATIONS)
    assert llm.hits == len(CONVERSATIONS)
    keys = {cache_key("m", messages, {}) for messages in CONVERSATIONS.values()}
    assert len(keys) == len(CONVERSATIONS)


def test_the_key_recipe_is_fixed_so_an_existing_cache_file_stays_valid():
    """The key is the sha256 of the canonical JSON written out here (sorted keys, no spaces,
    UTF-8 as is, the endpoint empty unless given): a cache file filled by one run keeps
    answering the next until KEY_VERSION is bumped."""
    import hashlib

    messages = [{"role": "system", "content": "Réponds."}, {"role": "user", "content": "où?"}]
    canonical = ('{"endpoint":"%s","messages":[{"content":"Réponds.","role":"system"},'
                 '{"content":"où?","role":"user"}],"model":"m","params":{"max_tokens":20,'
                 '"temperature":0},"v":2}')
    params = {"temperature": 0, "max_tokens": 20}
    for endpoint in ("", "http://a/v1"):
        expected = hashlib.sha256((canonical % endpoint).encode("utf-8")).hexdigest()
        assert cache_key("m", messages, params, endpoint) == expected
    assert cache_key("m", messages, params) == cache_key("m", messages, params, "")


def test_a_message_with_a_lone_surrogate_still_has_a_key():
    """Text decoded with errors="surrogateescape" (a game's stray byte) is asked and cached like
    any other; its key is that of the same canonical JSON with the surrogate passed through."""
    import hashlib

    messages = [{"role": "user", "content": "bad byte \udcff"}]
    canonical = ('{"endpoint":"","messages":[{"content":"bad byte \udcff","role":"user"}],'
                 '"model":"m","params":{},"v":2}')
    expected = hashlib.sha256(canonical.encode("utf-8", "surrogatepass")).hexdigest()
    assert cache_key("m", messages, {}) == expected


def test_a_hit_is_marked_free_and_keeps_the_stored_estimate(openai_server, tmp_path):
    """A cached answer made no request (0 attempts, 0 tokens) and says whether the original
    usage was estimated; every miss and every hit is counted."""
    path = tmp_path / "c.sqlite"
    llm = cached_client(openai_server, path)
    key = cache_key(llm.model, ASK, llm.client.request_params({"max_tokens": 20}), llm.endpoint)
    ResponseCache(path).put(key, llm.model, Completion("stored", 9, 4, estimated=True))
    hit = llm.complete(ASK, max_tokens=20)
    assert (hit.text, hit.cached, hit.estimated, hit.attempts, hit.tokens) == (
        "stored", True, True, 0, 0)
    assert openai_server.chat_requests == []
    openai_server.push("x", "y")
    llm.complete(ASK, max_tokens=21)
    llm.complete(ASK, max_tokens=22)
    assert (llm.hits, llm.misses) == (1, 2)


def test_the_request_parameters_reach_the_model_with_or_without_the_cache(openai_server,
                                                                          tmp_path):
    openai_server.push("one", "two")
    cold = cached_client(openai_server, tmp_path / "c.sqlite", temperature=0.7)
    cold.complete(ASK, max_tokens=17)
    cached = cached_client(openai_server, tmp_path / "c.sqlite")
    cached.complete(ASK, max_tokens=19)
    assert [r.params.get("max_tokens") for r in openai_server.chat_requests] == [17, 19]


def test_an_answer_for_one_model_is_not_replayed_for_another(openai_server, tmp_path):
    openai_server.push("from a", "from b")
    path = tmp_path / "c.sqlite"
    a = CachedChatClient(ChatClient("model-a", openai_server.url, KEY), ResponseCache(path))
    b = CachedChatClient(ChatClient("model-b", openai_server.url, KEY), ResponseCache(path))
    assert [a.complete(ASK).text, b.complete(ASK).text] == ["from a", "from b"]
    assert a.complete(ASK).cached and b.complete(ASK).text == "from b"


def test_with_a_cache_the_client_is_wrapped_around_it(openai_server, tmp_path):
    openai_server.push("answer")
    client = ChatClient("scripted", openai_server.url, KEY)
    wrapped = with_cache(client, ResponseCache(tmp_path / "c.sqlite"))
    assert isinstance(wrapped, CachedChatClient) and wrapped.client is client
    assert wrapped.complete(ASK).text == "answer" and wrapped.complete(ASK).cached


# ----- storage: what a run relies on when the cache file is shared, damaged or unwritable -----


def _drop_table(path: Path) -> None:
    import sqlite3

    with sqlite3.connect(path) as conn:
        conn.execute("DROP TABLE responses")


def test_a_failed_read_warns_and_asks_the_model_instead(tmp_path, caplog):
    cache = ResponseCache(tmp_path / "c.sqlite")
    cache.put("k", "m", Completion("t", 1, 2))
    _drop_table(cache.path)
    with caplog.at_level("WARNING", logger="llmdp.llm.cache"):
        assert cache.get("k") is None
    assert caplog.messages == [
        "LLM cache read failed (no such table: responses); asking the model instead"]


def test_a_failed_write_warns_and_the_run_goes_on(tmp_path, caplog):
    cache = ResponseCache(tmp_path / "c.sqlite")
    assert len(cache) == 0
    _drop_table(cache.path)
    with caplog.at_level("WARNING", logger="llmdp.llm.cache"):
        cache.put("k", "m", Completion("t", 1, 2))
    assert caplog.messages == [
        "LLM cache write failed (no such table: responses); the answer is not cached"]


def test_a_damaged_entry_warns_with_its_key_and_asks_the_model(tmp_path, caplog):
    import sqlite3

    cache = ResponseCache(tmp_path / "c.sqlite")
    key = "0123456789abcdef" * 4
    cache.put(key, "m", Completion("t", 1, 2))
    with sqlite3.connect(cache.path) as conn:
        conn.execute("UPDATE responses SET prompt_tokens = 'many' WHERE key = ?", (key,))
    with caplog.at_level("WARNING", logger="llmdp.llm.cache"):
        assert cache.get(key) is None
    assert caplog.messages == ["LLM cache entry 0123456789ab is damaged; asking the model instead"]


FIX = "Fix: delete or move the file, pass --cache PATH to another file, or use --no-cache"


def test_a_file_that_is_no_database_names_the_fix(tmp_path):
    path = tmp_path / "c.sqlite"
    path.write_bytes(b"this is not a database" * 100)
    with pytest.raises(ConfigError) as refused:
        ResponseCache(path).check()
    assert str(refused.value) == (
        f"cannot use the LLM response cache at {path}: file is not a database. Fix: pass "
        "--cache PATH to a writable file, delete a damaged cache file, or use --no-cache")


def test_another_programs_table_names_its_columns_and_the_fix(tmp_path):
    import sqlite3

    path = tmp_path / "c.sqlite"
    with sqlite3.connect(path) as conn:
        conn.execute("CREATE TABLE responses (id INTEGER, body BLOB)")
    with pytest.raises(ConfigError) as refused:
        ResponseCache(path).check()
    assert str(refused.value) == (f"{path} is not an llmdp response cache (its responses table "
                                  f"has columns id, body). {FIX}")


def test_a_table_that_cannot_be_read_is_damaged_with_the_fix(tmp_path):
    import sqlite3

    path = tmp_path / "c.sqlite"
    with sqlite3.connect(path) as conn:  # "responses" names a view of a table that is gone
        conn.execute("CREATE TABLE gone (x)")
        conn.execute("CREATE VIEW responses AS SELECT x FROM gone")
        conn.execute("DROP TABLE gone")
    with pytest.raises(ConfigError) as refused:
        ResponseCache(path).check()
    assert str(refused.value).startswith(f"the LLM response cache {path} is damaged (")
    assert str(refused.value).endswith(f"). {FIX}")


def test_a_good_cache_passes_the_check(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite")
    cache.check()
    cache.put("k", "m", Completion("t", 1, 2))
    cache.check()
    assert len(cache) == 1


def test_what_one_worker_stores_another_sees_at_once(tmp_path):
    """Each put is committed on its own (autocommit): a second connection to the file, as a
    parallel worker has, reads it without waiting for the first to close."""
    writer, reader = ResponseCache(tmp_path / "c.sqlite"), ResponseCache(tmp_path / "c.sqlite")
    writer.put("k", "m", Completion("t", 1, 2))
    assert reader.get("k") is not None and len(reader) == 1


def test_the_file_is_in_wal_mode_with_the_busy_timeout_asked_for(tmp_path):
    """Parallel workers write the same file: WAL lets readers go on during a write, and the
    busy timeout makes a writer wait for the lock instead of failing."""
    import sqlite3

    cache = ResponseCache(tmp_path / "c.sqlite", busy_timeout_s=2.5)
    assert len(cache) == 0
    with sqlite3.connect(cache.path) as conn:
        assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    conn = cache._connect()
    assert conn.execute("PRAGMA busy_timeout").fetchone()[0] == 2500
    assert conn.execute("PRAGMA synchronous").fetchone()[0] == 1  # NORMAL
    assert ResponseCache(tmp_path / "d.sqlite")._connect().execute(
        "PRAGMA busy_timeout").fetchone()[0] == 30_000  # the default: 30 s


def test_the_cache_may_be_used_from_another_thread(tmp_path):
    import threading

    cache = ResponseCache(tmp_path / "c.sqlite")
    cache.put("k", "m", Completion("t", 1, 2))
    got = []
    thread = threading.Thread(target=lambda: got.append(cache.get("k")))
    thread.start()
    thread.join(timeout=30)
    assert got and got[0] is not None and got[0].text == "t"


def test_each_process_opens_its_own_connection(tmp_path, monkeypatch):
    """A connection must not cross a fork: under another pid the cache connects anew, and
    closing there leaves the parent's connection open."""
    cache = ResponseCache(tmp_path / "c.sqlite")
    parent = cache._connect()
    assert cache._connect() is parent  # the same process keeps its connection
    monkeypatch.setattr(os, "getpid", lambda: -7)
    child = cache._connect()
    assert child is not parent
    cache._conn = parent  # as a forked child finds it: the parent's, under a foreign pid
    cache._pid = 12345
    cache.close()
    assert parent.execute("SELECT 1").fetchone() == (1,)  # not closed by the "child"
    assert cache._conn is None
    monkeypatch.undo()
    cache.close()
    assert cache.get("k") is None and cache._conn is not None  # reopens on the next use


def test_without_a_path_the_cache_lives_at_the_default_path(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    cache = ResponseCache()
    assert cache.path == default_cache_path() == tmp_path / "llmdp" / "responses.sqlite"
    assert repr(cache) == f"ResponseCache({str(cache.path)!r})"


def test_a_pickled_cache_keeps_its_path_and_busy_timeout(tmp_path):
    cache = ResponseCache(tmp_path / "c.sqlite", busy_timeout_s=2.5)
    assert len(cache) == 0
    clone = pickle.loads(pickle.dumps(cache))
    assert (clone.path, clone.busy_timeout_s) == (cache.path, 2.5)
    assert clone._conn is None  # it opens its own connection


def test_close_closes_this_process_connection_and_may_be_called_twice(tmp_path):
    import sqlite3

    cache = ResponseCache(tmp_path / "c.sqlite")
    conn = cache._connect()
    cache.close()
    with pytest.raises(sqlite3.ProgrammingError):
        conn.execute("SELECT 1")
    cache.close()  # nothing open: nothing to do
    cache.put("k", "m", Completion("t", 1, 2))  # and the next use opens it again
    assert cache.get("k").text == "t"


def test_an_existing_cache_file_keeps_the_mode_its_owner_gave_it(tmp_path):
    """llmdp makes its cache file private when it creates it; a file that is already there
    (made by the user, e.g. shared read-only with a group) is not changed."""
    path = tmp_path / "c.sqlite"
    ResponseCache(path).put("k", "m", Completion("t", 1, 2))
    os.chmod(path, 0o640)
    cache = ResponseCache(path)
    assert cache.get("k").text == "t"
    assert mode(path) == 0o640


def test_the_shape_and_the_constraint_are_in_the_key(openai_server, tmp_path):
    from llmdp.llm.shaping import Constraint, RequestShape

    openai_server.push("plain", "reasoning", "constrained", "other grammar")
    path = tmp_path / "c.sqlite"
    grammar = Constraint('root ::= "a"', {"type": "object"})
    answers = [
        cached_client(openai_server, path).complete(ASK, max_tokens=20).text,
        cached_client(openai_server, path, shape=RequestShape(
            "max_completion_tokens", False, True)).complete(ASK, max_tokens=20).text,
        cached_client(openai_server, path, shape=RequestShape(constrain="llama.cpp")).complete(
            ASK, max_tokens=20, constraint=grammar).text,
        cached_client(openai_server, path, shape=RequestShape(constrain="llama.cpp")).complete(
            ASK, max_tokens=20, constraint=Constraint('root ::= "b"', {})).text,
    ]
    assert answers == ["plain", "reasoning", "constrained", "other grammar"]
    # A reasoning model takes no temperature, yet its temperature-0 call is replayed.
    again = cached_client(openai_server, path, shape=RequestShape(
        "max_completion_tokens", False, True)).complete(ASK, max_tokens=20)
    assert again.cached and again.text == "reasoning" and len(openai_server.chat_requests) == 4


def test_an_answer_cut_at_the_limit_is_not_replayed(openai_server, tmp_path):
    from tests.support.openai_server import Reply

    openai_server.push(Reply(text="(:goal (hol", finish_reason="length"), "(:goal (holds ?t))")
    llm = cached_client(openai_server, tmp_path / "c.sqlite")
    assert llm.complete(ASK, max_tokens=5).cut
    second = llm.complete(ASK, max_tokens=5)
    assert not second.cached and not second.cut and len(llm.cache) == 1


def test_a_parameter_refused_mid_run_keys_the_answer_on_the_request_sent(openai_server,
                                                                         tmp_path):
    import json as _json

    from tests.support.openai_server import Reply
    from tests.support.providers import MAX_TOKENS_REFUSED

    openai_server.push(Reply(status=400, body=_json.dumps(MAX_TOKENS_REFUSED).encode()), "ok")
    path = tmp_path / "c.sqlite"
    llm = cached_client(openai_server, path)
    assert llm.complete(ASK, max_tokens=20).text == "ok"
    assert llm.client.stats.reshaped == 1 and llm.client.learned
    assert llm.complete(ASK, max_tokens=20).cached  # the next call is shaped so, and a hit
    sent = [r.params for r in openai_server.chat_requests]
    assert sent == [{"max_tokens": 20, "temperature": 0.0},
                    {"max_completion_tokens": 4096, "temperature": 0.0}]
