"""What one model accepts: request parameters shaped per model, learned from the endpoint's 400s.

Callers ask for a call in logical terms (``max_tokens``, ``temperature``, a `Constraint`);
`RequestShape.wire` turns that into what this endpoint takes. OpenAI's reasoning models refuse
``max_tokens`` (they want ``max_completion_tokens``) and any temperature but the default; other
servers refuse fields they do not know. A refusal names the parameter (OpenAI's body carries
``"param"``, others name it in the message): `learn` returns the shape that avoids it, once, and
the client keeps it for every later request (the endpoint check records it in the run's
configuration, so worker processes start with it). Nothing here knows a model by name.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from typing import Any

#: Fields sent outside the SDK's typed arguments (the server's own extensions).
EXTRA_BODY = frozenset({"grammar", "structured_outputs", "guided_grammar", "guided_json",
                        "format"})
REASONING_EFFORTS = ("none", "minimal", "low", "medium", "high")
#: A reasoning model's answer budget when the caller gives none that fits thinking.
REASONING_BUDGET = 4096
#: Where each constraint style puts a grammar (GBNF) or a JSON schema in the request.
GRAMMAR_STYLES = ("llama.cpp", "vllm", "vllm-guided")
JSON_STYLES = ("json_schema",)


@dataclass(frozen=True)
class Constraint:
    """A decoding constraint for one call: a GBNF grammar and the same language as a schema."""

    grammar: str
    schema: Mapping[str, Any]
    name: str = "answer"


@dataclass(frozen=True)
class RequestShape:
    """How requests to one model are written: token field, temperature, effort, constraint."""

    token_param: str = "max_tokens"  # or "max_completion_tokens"
    send_temperature: bool = True
    reasoning: bool = False  # the model thinks before answering: budgets grow to fit it
    reasoning_effort: str | None = None
    constrain: str = "off"  # "off", or one of GRAMMAR_STYLES / JSON_STYLES
    dropped: tuple[str, ...] = field(default=())  # other fields the model refused

    @property
    def mode(self) -> str:
        """``grammar``, ``json`` or ``off``: what the constraint style is."""
        if self.constrain in GRAMMAR_STYLES:
            return "grammar"
        return "json" if self.constrain in JSON_STYLES else "off"

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_json(cls, text: str | None) -> RequestShape:
        """The shape a run's configuration stored; the default for none or a damaged one."""
        if not text:
            return cls()
        try:
            data = json.loads(text)
        except ValueError:
            return cls()
        if not isinstance(data, dict):
            return cls()
        shape = cls()
        checks = {"token_param": lambda v: v in ("max_tokens", "max_completion_tokens"),
                  "send_temperature": lambda v: isinstance(v, bool),
                  "reasoning": lambda v: isinstance(v, bool),
                  "reasoning_effort": lambda v: v is None or v in REASONING_EFFORTS,
                  "constrain": lambda v: v in ("off", *GRAMMAR_STYLES, *JSON_STYLES),
                  "dropped": lambda v: isinstance(v, list) and all(isinstance(x, str)
                                                                   for x in v)}
        for name, ok in checks.items():
            if name in data and ok(data[name]):
                value = tuple(data[name]) if name == "dropped" else data[name]
                shape = replace(shape, **{name: value})
        return shape

    def budget(self, asked: int | None, override: int | None) -> int | None:
        """The answer's token limit: ``--max-tokens`` if given, else the caller's, raised to
        REASONING_BUDGET for a model that thinks first (200 tokens end most thinking)."""
        if override is not None:
            return override
        if asked is not None and self.reasoning:
            return max(asked, REASONING_BUDGET)
        return asked

    def wire(self, params: Mapping[str, Any]) -> dict[str, Any]:
        """The request fields for logical ``params`` (max_tokens, temperature, constraint)."""
        out = {k: v for k, v in params.items() if k not in ("constraint", "max_tokens")}
        if params.get("max_tokens") is not None:
            out[self.token_param] = params["max_tokens"]
        if not self.send_temperature:
            out.pop("temperature", None)
        if self.reasoning_effort is not None:
            out["reasoning_effort"] = self.reasoning_effort
        constraint = params.get("constraint")
        if isinstance(constraint, Constraint):
            out.update(constraint_fields(self.constrain, constraint))
        for name in self.dropped:
            out.pop(name, None)
        return out

    def learn(self, refused: str | None) -> RequestShape | None:
        """The shape without the refused parameter, or None when there is nothing to change
        (the refusal is then the request's own problem, reported as it is)."""
        if refused == "max_tokens" and self.token_param == "max_tokens":
            return replace(self, token_param="max_completion_tokens", reasoning=True)
        if refused in ("max_tokens", "max_completion_tokens"):
            return None  # a limit refused under both names (too large, say): the 400 stands
        if refused == "temperature" and self.send_temperature:
            return replace(self, send_temperature=False, reasoning=True)
        if refused == "reasoning_effort" and self.reasoning_effort is not None:
            return replace(self, reasoning_effort=None)
        if refused in CONSTRAINT_FIELDS and self.constrain != "off":
            return replace(self, constrain="off")
        if refused in ("temperature", "reasoning_effort", *CONSTRAINT_FIELDS):
            return None  # already shaped away: the 400 is about something else
        if refused and refused not in self.dropped and refused not in CORE_FIELDS:
            return replace(self, dropped=(*self.dropped, refused))
        return None

    def reshaped(self, status: int, body: Any,
                 sent: Mapping[str, Any]) -> tuple[RequestShape, str] | None:
        """For an HTTP error that refuses a sent parameter (400 or 422 naming it) which the
        request can do without: the better shape and the parameter; else None."""
        if status not in (400, 422):
            return None
        refused = refused_parameter(body, sent)
        shape = self.learn(refused) if refused is not None else None
        return None if shape is None or refused is None else (shape, refused)

    def describe(self) -> str:
        """What is sent, in a few words, for the console."""
        parts = [self.token_param, "temperature" if self.send_temperature else "no temperature"]
        if self.reasoning_effort:
            parts.append(f"reasoning_effort {self.reasoning_effort}")
        parts.append(f"constrained by {self.constrain}" if self.constrain != "off"
                     else "unconstrained")
        parts += [f"no {name}" for name in self.dropped]
        return ", ".join(parts)


CORE_FIELDS = frozenset({"model", "messages"})
CONSTRAINT_FIELDS = frozenset({"grammar", "structured_outputs", "guided_grammar",
                               "response_format"})


def constraint_fields(style: str, constraint: Constraint) -> dict[str, Any]:
    """The request fields that carry ``constraint`` in ``style`` (none for ``off``)."""
    if style == "llama.cpp":
        return {"grammar": constraint.grammar}
    if style == "vllm":
        return {"structured_outputs": {"grammar": constraint.grammar}}
    if style == "vllm-guided":
        return {"guided_grammar": constraint.grammar}
    if style == "json_schema":
        return {"response_format": {"type": "json_schema", "json_schema": {
            "name": constraint.name, "schema": dict(constraint.schema), "strict": True}}}
    return {}


#: How servers say a field is refused (not: a value out of range, a context too long).
_REFUSAL = re.compile(r"unsupported|not supported|unrecognized|unknown|not permitted|"
                      r"not allowed|does not support|extra_forbidden|extra inputs|"
                      r"only the default", re.IGNORECASE)
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def refused_parameter(body: Any, sent: Mapping[str, Any]) -> str | None:
    """The request field a 400 body says was refused, if it names one that was sent.

    OpenAI's body has ``error.param``; vLLM, llama.cpp and others name it in the message
    (``Unsupported parameter: 'max_tokens'``, ``Unrecognized request argument supplied:
    grammar``, ``extra_forbidden ... 'guided_grammar'``)."""
    inner = body.get("error", body) if isinstance(body, Mapping) else body
    message = inner.get("message") if isinstance(inner, Mapping) else inner
    if isinstance(message, list):  # FastAPI/pydantic: a list of {"loc": [...], "msg": ...}
        message = json.dumps(message)[:2000]
    if not isinstance(message, str) or not _REFUSAL.search(message):
        return None
    candidates: list[str] = []
    param = inner.get("param") if isinstance(inner, Mapping) else None
    if isinstance(param, str):
        candidates.append(param.split(".", 1)[0].split("[", 1)[0])
    candidates += _WORD.findall(message[:2000])
    for name in candidates:
        if name in sent and name not in CORE_FIELDS:
            return name
    return None


def choice_constraint(options: Sequence[str], n: int) -> Constraint:
    """A list of exactly ``n`` of ``options`` (a belief answer): as GBNF, and as a schema
    whose ``ranking`` holds the list (OpenAI's schemas must be objects)."""
    item = " | ".join(json.dumps(json.dumps(o)) for o in options)
    items = ' ", " '.join(["item"] * n)
    grammar = f'root ::= "[" {items} "]"\nitem ::= {item}'
    schema = {"type": "object",
              "properties": {"ranking": {"type": "array",
                                         "items": {"type": "string", "enum": list(options)},
                                         "minItems": n, "maxItems": n}},
              "required": ["ranking"], "additionalProperties": False}
    return Constraint(grammar, schema, name="ranking")
