"""Run `llmdp eval` against the scripted model that knows the answers, and report the server's side.

    python -m tests.support.scripted_eval [--lifetime S] [--stats FILE] [--handler react
        [--apology-p P] [--wrong-p P]] -- EVAL-ARGS...

starts a ScriptedOpenAIServer with `KnowingModel` (or, with ``--handler react``, the
walkthrough-playing ReAct model of tests/support/scripted_react.py for ``--agent react``)
on 127.0.0.1, runs
``python -m llmdp.cli eval EVAL-ARGS --base-url <server> --model scripted`` in a subprocess
(no API key, loopback never proxied), and prints one JSON line: the eval's exit code, the chat
requests the server received and the tokens it reported (cl100k_base) for the episodes (the
endpoint check's short chats are counted apart). This is how the closing
numbers of the LLM issue were measured; the test suite runs the same path on a few games.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from tests.support.openai_server import ScriptedOpenAIServer, is_probe
from tests.support.scripted_model import KnowingModel


def run(eval_args: list[str], lifetime_s: float = 3600.0, seed: int = 0,
        model: Any = None) -> dict:
    """Serve the knowing model (or `model`) for one eval run; the server's counts once done."""
    model = KnowingModel(seed=seed) if model is None else model
    env = {k: v for k, v in os.environ.items() if k not in ("OPENAI_API_KEY", "OPENAI_BASE_URL")}
    env.update(NO_PROXY="127.0.0.1,localhost", no_proxy="127.0.0.1,localhost")
    start = time.perf_counter()
    def handler(messages: list[dict]) -> Any:  # the endpoint check's chat is not the model's
        return "OK" if is_probe(messages) else model(messages)

    with ScriptedOpenAIServer(handler=handler, lifetime_s=lifetime_s) as server:
        command = [sys.executable, "-m", "llmdp.cli", "eval", *eval_args,
                   "--base-url", server.url, "--model", "scripted"]
        # the server dies at lifetime_s: a run still going then fails (TimeoutExpired), not hangs
        code = subprocess.run(command, env=env, cwd=Path.cwd(), timeout=lifetime_s).returncode
        stopped_early = server.stopped
        prompt, completion, _ = server.tokens_except(is_probe)  # the episodes' tokens
        return {
            "exit_code": code,
            "chat_requests": len(server.chat_requests),
            "endpoint_check_chats": sum(is_probe(r.messages) for r in server.chat_requests),
            "asked": dict(model.asked),
            "prompt_tokens": prompt,
            "completion_tokens": completion,
            "server_outlived_run": not stopped_early,
            "wall_s": round(time.perf_counter() - start, 1),
        }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lifetime", type=float, default=3600.0,
                        help="seconds the server lives (longer than the run)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random rankings")
    parser.add_argument("--stats", default=None, help="also write the JSON line to this file")
    parser.add_argument("--handler", choices=("knowing", "react"), default="knowing",
                        help="react: the walkthrough ReAct model, for `--agent react`")
    parser.add_argument("--apology-p", type=float, default=0.0,
                        help="react handler: chance per turn of an off-format apology")
    parser.add_argument("--wrong-p", type=float, default=0.0,
                        help="react handler: chance per turn of a wrong go-to")
    parser.add_argument("eval_args", nargs=argparse.REMAINDER,
                        help="arguments for llmdp eval, after --")
    args = parser.parse_args(argv)
    eval_args = args.eval_args[1:] if args.eval_args[:1] == ["--"] else args.eval_args
    model = None
    if args.handler == "react":
        from tests.support.scripted_react import WalkthroughReactModel

        known = argparse.ArgumentParser(add_help=False)
        known.add_argument("--split", default="valid_unseen")
        known.add_argument("--limit", type=int, default=None)
        split = known.parse_known_args(eval_args)[0]
        model = WalkthroughReactModel.for_split(split.split, split.limit, seed=args.seed,
                                                apology_p=args.apology_p, wrong_p=args.wrong_p)
    stats = run(eval_args, args.lifetime, args.seed, model)
    line = json.dumps(stats, sort_keys=True)
    print(line)
    if args.stats:
        Path(args.stats).write_text(line + "\n", encoding="utf-8")
    return 0 if stats["exit_code"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
