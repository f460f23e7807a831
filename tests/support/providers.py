"""Provider modes of the scripted server: what each one accepts and answers, as documented.

Each `Provider` says how one kind of endpoint treats a chat request: which fields it refuses
with which 400 body, whether it ignores fields it does not know (vLLM, llama.cpp, Ollama) or
refuses them (OpenAI, Azure), where it reads a grammar or a JSON schema, how its reasoning
shows (OpenAI: only as ``usage.completion_tokens_details.reasoning_tokens``; DeepSeek-R1 and
Qwen3 without a reasoning parser: ``<think>...</think>`` in the content; vLLM with one:
``reasoning_content``) and, for Azure, the deployment URL, ``api-version`` query and
``api-key`` header. The scripted server applies one (``ScriptedOpenAIServer(provider=...)``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

#: Fields of OpenAI's chat completions request (what a strict server accepts).
OPENAI_FIELDS = frozenset({
    "model", "messages", "temperature", "top_p", "n", "stream", "stop", "max_tokens",
    "max_completion_tokens", "presence_penalty", "frequency_penalty", "logit_bias", "user",
    "seed", "response_format", "tools", "tool_choice", "logprobs", "top_logprobs",
    "reasoning_effort", "parallel_tool_calls", "store", "metadata", "modalities",
    "service_tier", "prediction", "audio", "stream_options", "verbosity",
})


def openai_error(message: str, param: str | None, code: str | None) -> dict[str, Any]:
    """OpenAI's error body (also Azure's for these)."""
    return {"error": {"message": message, "type": "invalid_request_error", "param": param,
                      "code": code}}


MAX_TOKENS_REFUSED = openai_error(
    "Unsupported parameter: 'max_tokens' is not supported with this model. Use "
    "'max_completion_tokens' instead.", "max_tokens", "unsupported_parameter")
TEMPERATURE_REFUSED = openai_error(
    "Unsupported value: 'temperature' does not support 0 with this model. Only the default "
    "(1) value is supported.", "temperature", "unsupported_value")


def unrecognized(name: str) -> dict[str, Any]:
    """OpenAI's answer to a field it does not know."""
    return openai_error(f"Unrecognized request argument supplied: {name}", None, None)


@dataclass(frozen=True)
class Provider:
    """How one kind of endpoint treats a chat request."""

    name: str
    reasoning_model: bool = False  # refuses max_tokens and a temperature other than 1
    strict: bool = False  # refuses fields OpenAI's API does not have
    grammar_field: str | None = None  # "grammar" (llama.cpp), "structured_outputs" (vLLM)
    json_schema: bool = True  # honours response_format {"type": "json_schema"}
    reasoning: str | None = None  # "hidden", "think" or "reasoning_content"
    azure: bool = False
    listed: tuple[str, ...] | None = None  # what GET /models lists (None: the server's models)
    reasoning_tokens: int = 48  # "hidden": what one answer's thinking costs
    extra: dict[str, Any] = field(default_factory=dict)

    def refusal(self, body: dict[str, Any]) -> dict[str, Any] | None:
        """The 400 body this provider answers ``body`` with, or None if it takes it."""
        if self.reasoning_model:
            if "max_tokens" in body:
                return MAX_TOKENS_REFUSED
            if "temperature" in body and body["temperature"] != 1:
                return TEMPERATURE_REFUSED
        if self.strict:
            for name in body:
                if name not in OPENAI_FIELDS:
                    return unrecognized(name)
        return None

    def constraint(self, body: dict[str, Any]) -> tuple[str, Any] | None:
        """("grammar", GBNF) or ("json", schema) if this provider decodes under one."""
        if self.grammar_field == "grammar" and isinstance(body.get("grammar"), str):
            return "grammar", body["grammar"]
        if self.grammar_field == "structured_outputs":
            outputs = body.get("structured_outputs")
            if isinstance(outputs, dict) and isinstance(outputs.get("grammar"), str):
                return "grammar", outputs["grammar"]
        fmt = body.get("response_format")
        if self.json_schema and isinstance(fmt, dict) and fmt.get("type") == "json_schema":
            schema = (fmt.get("json_schema") or {}).get("schema")
            if isinstance(schema, dict):
                return "json", schema
        return None

    def limit(self, body: dict[str, Any]) -> int | None:
        """The answer's token limit the request asks for."""
        for name in ("max_completion_tokens", "max_tokens"):
            if type(body.get(name)) is int:
                return int(body[name])
        return None


PROVIDERS = {p.name: p for p in (
    Provider("openai-chat", strict=True),
    Provider("openai-reasoning", strict=True, reasoning_model=True, reasoning="hidden"),
    Provider("azure", strict=True, azure=True),
    Provider("vllm", grammar_field="structured_outputs"),
    Provider("llama.cpp", grammar_field="grammar", listed=("/models/local-model.gguf",)),
    Provider("ollama"),
    Provider("think", json_schema=False, reasoning="think"),
    Provider("reasoning-content", grammar_field="structured_outputs",
             reasoning="reasoning_content"),
)}

AZURE_NOT_FOUND = {"error": {"code": "404", "message": "Resource not found"}}
AZURE_DENIED = {"error": {"code": "401", "message": (
    "Access denied due to invalid subscription key or wrong API endpoint. Make sure to "
    "provide a valid key for an active subscription and use a correct regional API endpoint "
    "for your resource.")}}


def azure_route(path: str) -> str | None:
    """The deployment of an Azure chat path ``/openai/deployments/<d>/chat/completions``."""
    parts = path.partition("?")[0].strip("/").split("/")
    if len(parts) == 5 and parts[:2] == ["openai", "deployments"] and parts[3:] == [
            "chat", "completions"]:
        return parts[2]
    return None


def literal_answer(kind: str, constraint: Any) -> str | None:
    """What a constrained decoder must answer when the language holds one answer only (a
    grammar ``root ::= "word"``, a schema of one enum): the endpoint check's test."""
    import json
    import re

    if kind == "grammar":
        match = re.fullmatch(r'\s*root\s*::=\s*"([^"\\]*)"\s*', constraint)
        return match.group(1) if match else None
    props = constraint.get("properties") if isinstance(constraint, dict) else None
    if isinstance(props, dict) and len(props) == 1:
        (name, spec), = props.items()
        if isinstance(spec, dict) and isinstance(spec.get("enum"), list) and len(spec["enum"]) == 1:
            return json.dumps({name: spec["enum"][0]})
    return None
