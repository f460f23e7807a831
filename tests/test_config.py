"""`llmdp eval`'s options: checked up front with one clear line, carried into RunConfig."""

from __future__ import annotations

import re

import pytest

from llmdp.cli import build_parser
from llmdp.cli import main as llmdp
from llmdp.config import RunConfig
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.errors import ConfigError
from llmdp.parts import Parts
from llmdp.registry import SAMPLERS
from llmdp.sampling.llm import LLMSampler


@pytest.fixture(autouse=True)
def no_endpoint(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))


def config(*args: str) -> RunConfig:
    return RunConfig.from_args(build_parser().parse_args(["eval", *args]))


def build_sampler(config: RunConfig):
    return SAMPLERS.get(config.sampler).build(Parts(config, ENVIRONMENT))


def test_llm_options_reach_the_config_but_not_its_identity() -> None:
    c = config("--language", "llm", "--sampler", "llm", "--base-url", "http://127.0.0.1:9/v1",
               "--cache", "/tmp/x.sqlite", "--llm-timeout", "5", "--llm-retries", "0",
               "--resample-every-replan")
    assert (c.cache, c.no_cache, c.llm_timeout, c.llm_retries) == ("/tmp/x.sqlite", False, 5.0, 0)
    assert c.resample_every_replan and c.out.endswith("llm-llm-expected-n3-every-s1")
    same = RunConfig(**{**c.__dict__, "cache": None, "no_cache": True, "llm_timeout": 60.0})
    assert same.identity() == c.identity()
    other = RunConfig(**{**c.__dict__, "resample_every_replan": False})
    assert other.identity() != c.identity()  # a different run, not a resumable one


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("--sampler", "llm"), "OPENAI_BASE_URL / --base-url"),
        (("--language", "llm"), "OPENAI_API_KEY"),
        (("--llm-timeout", "0"), "--llm-timeout must be positive"),
        (("--llm-retries", "-1"), "--llm-retries must be 0 or more"),
        (("--cache", "c.sqlite", "--no-cache"), "contradict"),
        (("--resample-every-replan",), "only applies to --sampler llm"),
    ],
)
def test_bad_llm_options_are_one_clear_line(args, message, capsys) -> None:
    with pytest.raises(ConfigError, match=message.replace("?", r"\?")):
        config(*args)
    assert llmdp(["eval", *args, "--limit", "1", "--workers", "2"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("llmdp: error:") and message in err[0]


def test_the_sampler_factory_needs_an_endpoint_and_builds_the_llm_sampler() -> None:
    offline = RunConfig(out="x", sampler="llm")
    with pytest.raises(ConfigError, match="OPENAI_BASE_URL"):
        build_sampler(offline)
    sampler = build_sampler(RunConfig(out="x", sampler="llm", base_url="http://127.0.0.1:9/v1",
                                      resample_every_replan=True, no_cache=True))
    assert isinstance(sampler, LLMSampler) and sampler.resample_every_replan
    assert build_sampler(RunConfig(out="x")).name == "prior"  # the default since the ablation


def test_no_fast_engine_reaches_the_config_and_a_run_may_resume_with_either() -> None:
    assert config().fast_engine and not config("--no-fast-engine").fast_engine
    assert config("--no-fast-engine").identity() == config().identity()


def test_label_names_the_row_without_changing_what_the_run_is() -> None:
    assert config("--label", " mine ").label == "mine" and config().label is None
    assert config("--label", "mine").identity() == config().identity()


def test_every_default_is_the_config_field_s_own() -> None:
    """The command line's defaults are RunConfig's: one place for each."""
    from dataclasses import fields

    parsed = config()
    defaults = RunConfig()
    for f in fields(RunConfig):
        if f.name not in ("out",):
            assert getattr(parsed, f.name) == getattr(defaults, f.name), f.name
    assert parsed.split == "valid_unseen" and parsed.step_limit == 50  # the environment's
    assert parsed.language == "offline"  # no endpoint configured


def test_numbers_must_be_finite_and_in_range() -> None:
    for args, message in ((("--planner-timeout", "inf"), "finite"),
                          (("--llm-timeout", "nan"), "finite"),
                          (("--n", "0"), "--n must be at least 1"),
                          (("--step-limit", "0"), "--step-limit must be at least 1"),
                          (("--workers", "0"), "--workers must be at least 1")):
        with pytest.raises(ConfigError, match=message):
            config(*args)


@pytest.mark.parametrize(("args", "message"), [
    (("--llm-timeout", "1e308"), "--llm-timeout must be at most 3600"),
    (("--llm-timeout", "inf"), "--llm-timeout must be a finite number"),
    (("--planner-timeout", "1e308"), "--planner-timeout must be at most 86400"),
    (("--planner-timeout", "nan"), "--planner-timeout must be a finite number"),
    (("--react-max-context", "-1"), "--react-max-context must be at least 1"),
    (("--react-max-context", "0"), "--react-max-context must be at least 1"),
    (("--react-max-context", "99999999999"), "--react-max-context must be at most"),
    (("--n", "1000000"), "--n must be at most 64"),
    (("--llm-retries", "1000000"), "--llm-retries must be at most 100"),
    (("--workers", "1000000"), "--workers must be at most 1024"),
])
def test_huge_and_non_finite_numbers_are_one_clear_line(args, message, capsys) -> None:
    assert llmdp(["eval", "--limit", "1", *args]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0], err


def test_the_client_refuses_a_timeout_it_cannot_keep() -> None:
    from llmdp.errors import LLMError
    from llmdp.llm.client import ChatClient

    with pytest.raises(LLMError, match="at most 3600"):
        ChatClient("m", "http://127.0.0.1:9/v1", timeout_s=1e308)


@pytest.mark.parametrize(
    ("env", "args", "language"),
    [
        ({}, (), "offline"),
        ({"OPENAI_BASE_URL": "http://127.0.0.1:9/v1"}, (), "llm"),
        ({"OPENAI_API_KEY": "sk-test"}, (), "llm"),
        ({}, ("--base-url", "http://127.0.0.1:9/v1"), "llm"),
        ({"OPENAI_API_KEY": "sk-test"}, ("--language", "offline"), "offline"),
        ({"OPENAI_BASE_URL": ""}, (), "offline"),  # set but empty: no endpoint
    ],
    ids=["nothing", "base-url-env", "api-key", "base-url-flag", "offline-chosen", "empty-url"],
)
def test_the_language_is_the_llm_when_an_endpoint_is_configured(env, args, language,
                                                                monkeypatch) -> None:
    for name, value in env.items():
        monkeypatch.setenv(name, value)
    c = config(*args)
    assert c.language == language
    assert c.out == f"runs/valid_unseen-{language}-prior-expected-n3-s1"


def test_the_default_folder_names_the_selection() -> None:
    # `--limit 12` after a full run must not resume (and so rewrite) the full run's folder.
    assert config("--limit", "12").out == "runs/valid_unseen-offline-prior-expected-n3-limit12-s1"
    assert config("--first", "5").out == "runs/valid_unseen-offline-prior-expected-n3-first5-s1"
    assert config("--env", "tw-cooking", "--limit", "2").out == (
        "runs/tw-cooking-test-offline-prior-expected-n3-limit2-s1")


@pytest.mark.parametrize(("values", "message"), [
    ({"n": 0}, "--n must be at least 1 (got 0)"),
    ({"workers": 0}, "--workers must be at least 1"),
    ({"planner_timeout": float("inf")}, "--planner-timeout must be a finite number"),
    ({"n": "3"}, "--n must be a number"),
])
def test_a_config_made_in_python_is_checked_as_the_command_line_is(values, message) -> None:
    # RunConfig(n=0) was accepted and failed later with an unrelated planner-pool message.
    with pytest.raises(ConfigError, match=re.escape(message)):
        RunConfig(**values)
