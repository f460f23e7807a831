"""`llmdp eval`: run an agent on every game of a split, resumably, and print the paper's table."""

from __future__ import annotations

import argparse
import os
from dataclasses import asdict
from pathlib import Path

from rich.console import Console

from llmdp.config import RunConfig, check_resume
from llmdp.envs.games import list_games
from llmdp.errors import ConfigError
from llmdp.eval.records import repair, write_results
from llmdp.eval.runner import load_results, pending_games, record, results_path, run_episode_safely
from llmdp.planners import PLANNERS
from llmdp.sampling import SAMPLERS
from llmdp.selector import SELECTORS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--split", default="valid_unseen", help="split to evaluate on")
    parser.add_argument("--data", default=None, help="ALFWorld data folder (else $ALFWORLD_DATA)")
    parser.add_argument("--out", default=None,
                        help="run folder (default runs/<split>-<language>-<sampler>-n<N>-s<seed>)")
    parser.add_argument("--agent", default="llmdp", choices=["llmdp", "react"],
                        help="llmdp (the paper's planner agent) or react (the LLM-only baseline)")
    parser.add_argument("--react-show-admissible", action="store_true",
                        help="ReAct: append the admissible commands to each observation")
    parser.add_argument("--react-max-context", type=int, default=16384,
                        help="ReAct: stop an episode whose conversation would exceed this many "
                             "tokens")
    parser.add_argument("--language", default=None, choices=["offline", "llm"],
                        help="goal generation: offline rules or an LLM (default: llm when "
                             "OPENAI_BASE_URL or OPENAI_API_KEY is set, else offline)")
    parser.add_argument("--model", default=None, help="chat model name for --language llm")
    parser.add_argument("--base-url", default=None, help="OpenAI-compatible endpoint URL")
    parser.add_argument("--cache", default=None, metavar="PATH",
                        help="LLM response cache file (default ~/.cache/llmdp/responses.sqlite)")
    parser.add_argument("--no-cache", action="store_true",
                        help="ask the LLM every time: no response cache")
    parser.add_argument("--llm-timeout", type=float, default=60.0, metavar="S",
                        help="seconds to wait for one LLM answer before retrying")
    parser.add_argument("--llm-retries", type=int, default=5, metavar="K",
                        help="retries of an LLM call (rate limits, 5xx, dropped connections)")
    parser.add_argument("--resample-every-replan", action="store_true",
                        help="--sampler llm: ask the LLM again at every replan (the paper's "
                             "behaviour) instead of once per object and episode")
    parser.add_argument("--sampler", default="prior", choices=sorted(SAMPLERS),
                        help="belief sampler (prior: learned from train games; random: the "
                             "paper's LLM-DP-random; llm: the paper's LLM-DP)")
    parser.add_argument("--selector", default="expected", choices=sorted(SELECTORS),
                        help="action selector (expected: fewest expected search steps; "
                             "shortest: the paper's)")
    parser.add_argument("--n", type=int, default=3, help="worlds sampled per replan")
    parser.add_argument("--seed", type=int, default=1, help="run seed (fixes every random choice)")
    parser.add_argument("--no-fallback", dest="fallback", action="store_false",
                        help="no random resampling when no sampled world gives a plan")
    parser.add_argument("--step-limit", type=int, default=50, help="actions per episode")
    parser.add_argument("--planner", default="bfsf", choices=sorted(PLANNERS),
                        help="bfsf: our grounding fed to LAPKT's BFS(f) (fast); bfsf-pddl: PDDL "
                             "text through Tarski and clingo (the reference path)")
    parser.add_argument("--planner-timeout", type=float, default=10.0,
                        help="seconds per planning problem")
    parser.add_argument("--limit", type=int, default=None, help="only the first K games")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="episodes played in parallel processes (default: number of cores)")
    parser.add_argument("--executor", default="local", choices=["local", "ray"],
                        help="local: --workers processes on this machine; ray: one actor per "
                             "CPU of a Ray cluster (needs `pip install 'llmdp[ray]'`)")
    parser.add_argument("--ray-address", default=None, metavar="ADDR",
                        help="--executor ray: the cluster to join (host:port, ray://host:port, "
                             "auto, or local for a new instance; default $RAY_ADDRESS, else a "
                             "running local cluster, else a new one)")
    parser.add_argument("--label", default=None, metavar="NAME",
                        help="this run's row name in tables and reports (default: built from "
                             "the configuration, e.g. 'LLM-DP (offline, prior, expected, n=3)')")
    parser.add_argument("--no-fast-engine", dest="fast_engine", action="store_false",
                        help="run TextWorld as shipped, without the memoised PDDL translation "
                             "and text-grammar parsing (same results, slower)")
    parser.add_argument("--retry-errors", action="store_true",
                        help="re-run only the episodes that ended in an error")
    parser.add_argument("--no-progress", dest="progress", action="store_false",
                        help="no progress bar")


def config_from_args(args: argparse.Namespace) -> RunConfig:
    """Check every option and build the run configuration."""
    if args.n < 1:
        raise ConfigError(f"--n must be at least 1 (got {args.n})")
    if args.step_limit < 1:
        raise ConfigError(f"--step-limit must be at least 1 (got {args.step_limit})")
    if args.limit is not None and args.limit < 1:
        raise ConfigError(f"--limit must be at least 1 (got {args.limit})")
    if args.workers < 1:
        raise ConfigError(f"--workers must be at least 1 (got {args.workers})")
    if args.ray_address is not None and args.executor != "ray":
        raise ConfigError("--ray-address only applies to --executor ray: add --executor ray "
                          "or drop --ray-address")
    if args.ray_address is not None and not args.ray_address.strip():
        raise ConfigError("--ray-address is empty: pass host:port, ray://host:port, auto or "
                          "local, or leave it out")
    if args.executor == "ray":
        import importlib.util

        from llmdp.eval.ray_executor import NEED_RAY, check_address

        if importlib.util.find_spec("ray") is None:
            raise ConfigError(NEED_RAY)
        check_address(args.ray_address)  # now, not after minutes of Ray retrying
    if args.planner_timeout <= 0:
        raise ConfigError(f"--planner-timeout must be positive (got {args.planner_timeout})")
    if args.llm_timeout <= 0:
        raise ConfigError(f"--llm-timeout must be positive (got {args.llm_timeout})")
    if args.llm_retries < 0:
        raise ConfigError(f"--llm-retries must be 0 or more (got {args.llm_retries})")
    if args.cache is not None and args.no_cache:
        raise ConfigError("--cache PATH and --no-cache contradict each other: pass one of them")
    if args.resample_every_replan and args.sampler != "llm":
        raise ConfigError("--resample-every-replan only applies to --sampler llm "
                          f"(got --sampler {args.sampler})")
    endpoint = bool(args.base_url or os.environ.get("OPENAI_BASE_URL")
                    or os.environ.get("OPENAI_API_KEY"))
    language = args.language or ("llm" if endpoint else "offline")
    if args.agent == "llmdp" and "llm" in (language, args.sampler) and not endpoint:
        from llmdp.llm.factory import NO_ENDPOINT

        raise ConfigError(NO_ENDPOINT)  # here, not in worker processes that would just die
    if args.agent == "react" and (args.language == "offline" or not endpoint):
        raise ConfigError("--agent react is LLM-only: it has no offline mode; configure an "
                          "endpoint (OPENAI_BASE_URL / OPENAI_API_KEY, --base-url)")
    name = (f"react-{args.model or 'model'}" if args.agent == "react"
            else f"{language}-{args.sampler}-{args.selector}-n{args.n}")
    if args.resample_every_replan:
        name += "-every"
    out = args.out or f"runs/{args.split}-{name}-s{args.seed}"
    return RunConfig(
        out=out, split=args.split, data=args.data, agent=args.agent, language=language,
        model=args.model, base_url=args.base_url, sampler=args.sampler, selector=args.selector,
        n=args.n, seed=args.seed, fallback=args.fallback, step_limit=args.step_limit,
        planner=args.planner, planner_timeout=args.planner_timeout, limit=args.limit,
        workers=args.workers, retry_errors=args.retry_errors,
        progress=args.progress, react_show_admissible=args.react_show_admissible,
        react_max_context=args.react_max_context, cache=args.cache, no_cache=args.no_cache,
        llm_timeout=args.llm_timeout, llm_retries=args.llm_retries,
        resample_every_replan=args.resample_every_replan,
        executor=args.executor, ray_address=args.ray_address, fast_engine=args.fast_engine,
        label=args.label.strip() if args.label else None,
    )


def prepare_out(out: Path) -> None:
    """Create the run folder, or say why it cannot be written."""
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / ".write-test"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"cannot write to run folder {out} ({exc.strerror}): "
                          "choose another --out") from None


def main(args: argparse.Namespace) -> int:
    from llmdp.agent_factory import build_agent
    from llmdp.language.offline import STAND_IN_NOTE

    console = Console(stderr=False)
    config = config_from_args(args)
    games = list_games(config.split, config.data)
    if config.limit is not None:
        games = games[: config.limit]
    out = Path(config.out)
    prepare_out(out)
    check_resume(config, out)
    (out / "config.json").write_text(config.to_json(), encoding="utf-8")
    dropped = repair(results_path(out))
    if dropped:
        console.print(f"repaired {results_path(out)}: dropped {dropped} truncated line(s)")
    results = load_results(out)
    if config.retry_errors:
        kept = [r for r in results if not r.error]
        if len(kept) != len(results):
            write_results(results_path(out), kept)
            console.print(f"retrying {len(results) - len(kept)} episode(s) that ended in an error")
        results = kept
    todo = pending_games(games, results)
    names = {g.name for g in games}
    done = [r for r in results if r.game in names]
    if len(todo) < len(games):
        console.print(f"resuming {out}: {len(games) - len(todo)} of {len(games)} games done")
    interrupted = False
    from llmdp.eval.progress import Progress

    quiet = None if config.progress else True
    with Progress(total=len(games), done=done, quiet=quiet, console=console) as bar:

        def on_result(result, trace) -> None:
            record(out, result, trace)
            done.append(result)
            bar.update(result)

        try:
            if config.executor == "ray" or (config.workers > 1 and len(todo) > 1):
                from llmdp.eval.parallel import run_parallel

                if config.language == "offline":
                    console.print(f"language: {STAND_IN_NOTE}", style="dim")
                if config.agent == "llmdp" and "llm" in (config.language, config.sampler):
                    from llmdp.llm.factory import build_chat, describe

                    console.print(f"LLM: {describe(build_chat(config))}", style="dim")
                if config.executor == "ray":
                    from llmdp.eval.ray_executor import run_ray

                    run_ray(todo, config, on_result, config.ray_address)
                else:
                    run_parallel(todo, config, config.workers, on_result)
            else:
                with build_agent(config, console) as play:
                    for game in todo:
                        on_result(*run_episode_safely(play, game, config))
        except KeyboardInterrupt:
            interrupted = True
    from llmdp.eval.tables import print_table

    print_table(done, console, config=asdict(config), title=f"{out}")
    console.print(f"results: {results_path(out)}")
    if interrupted:
        console.print("interrupted: re-run the same command to resume", style="yellow")
        return 130
    return 0

