"""Request shaping: a refusal names the parameter, the shape drops or renames it once, and the
wire request carries the token field, effort and constraint the model takes."""

from __future__ import annotations

from llmdp.llm.shaping import (
    REASONING_BUDGET,
    Constraint,
    RequestShape,
    choice_constraint,
    refused_parameter,
)
from tests.support.providers import MAX_TOKENS_REFUSED, TEMPERATURE_REFUSED, unrecognized

SENT = {"max_tokens": 200, "temperature": 0.0, "grammar": "root ::= \"x\""}


def test_openai_s_documented_refusals_name_their_parameter() -> None:
    assert refused_parameter(MAX_TOKENS_REFUSED, SENT) == "max_tokens"
    assert refused_parameter(TEMPERATURE_REFUSED, SENT) == "temperature"
    assert refused_parameter(unrecognized("grammar"), SENT) == "grammar"
    vllm = {"object": "error", "message": "[{'type': 'extra_forbidden', 'loc': ('body', "
            "'grammar'), 'msg': 'Extra inputs are not permitted'}]", "code": 400}
    assert refused_parameter(vllm, SENT) == "grammar"


def test_a_400_that_refuses_no_field_is_not_learned_from() -> None:
    too_long = {"error": {"message": "'max_tokens' is too large: 9000. This model's maximum "
                          "context length is 4096 tokens.", "param": None}}
    assert refused_parameter(too_long, SENT) is None
    assert refused_parameter({"error": {"message": "Unsupported parameter: 'seed'"}},
                             SENT) is None  # not sent: nothing to drop
    assert refused_parameter("garbage", SENT) is None and refused_parameter(None, SENT) is None


def test_learning_renames_the_limit_and_drops_the_temperature_once() -> None:
    shape = RequestShape().learn("max_tokens")
    assert shape == RequestShape(token_param="max_completion_tokens", reasoning=True)
    assert shape.learn("max_tokens") is None and shape.learn("max_completion_tokens") is None
    shape = shape.learn("temperature")
    assert shape is not None and shape.learn("temperature") is None
    assert shape.wire({"max_tokens": 10, "temperature": 0}) == {"max_completion_tokens": 10}
    constrained = RequestShape(constrain="llama.cpp")
    assert constrained.learn("grammar") == RequestShape()
    assert RequestShape().learn("messages") is None


def test_budgets_fit_thinking_unless_told() -> None:
    assert RequestShape().budget(200, None) == 200
    assert RequestShape(reasoning=True).budget(200, None) == REASONING_BUDGET
    assert RequestShape(reasoning=True).budget(200, 50) == 50


def test_each_style_puts_the_constraint_where_its_server_reads_it() -> None:
    c = Constraint("root ::= \"a\"", {"type": "object"}, name="n")
    wire = {style: RequestShape(constrain=style).wire({"constraint": c})
            for style in ("llama.cpp", "vllm", "vllm-guided", "json_schema", "off")}
    assert wire["llama.cpp"] == {"grammar": c.grammar}
    assert wire["vllm"] == {"structured_outputs": {"grammar": c.grammar}}
    assert wire["vllm-guided"] == {"guided_grammar": c.grammar}
    assert wire["json_schema"] == {"response_format": {"type": "json_schema", "json_schema": {
        "name": "n", "schema": {"type": "object"}, "strict": True}}}
    assert wire["off"] == {}


def test_a_stored_shape_reads_back_and_a_damaged_one_is_the_default() -> None:
    shape = RequestShape("max_completion_tokens", False, True, "low", "vllm", ("seed",))
    assert RequestShape.from_json(shape.to_json()) == shape
    for damaged in ("", "null", "[1]", "{", '{"token_param": "x", "constrain": 3}'):
        assert RequestShape.from_json(damaged) == RequestShape()


def test_a_belief_answer_s_grammar_lists_exactly_n_options() -> None:
    c = choice_constraint(["sofa_1", "bed 2"], 2)
    assert c.grammar == 'root ::= "[" item ", " item "]"\nitem ::= "\\"sofa_1\\"" | "\\"bed 2\\""'
    ranking = c.schema["properties"]["ranking"]
    assert ranking["items"]["enum"] == ["sofa_1", "bed 2"] and ranking["minItems"] == 2


def test_a_server_that_keeps_refusing_gets_one_reshape_then_the_error(openai_server) -> None:
    import json

    import pytest

    from llmdp.errors import LLMError
    from llmdp.llm.client import ChatClient, RetryPolicy
    from tests.support.openai_server import Reply

    refusal = json.dumps(TEMPERATURE_REFUSED).encode()
    openai_server.handler = lambda messages: Reply(status=400, body=refusal)
    client = ChatClient("scripted", openai_server.url, "sk-test", retry=RetryPolicy(3, 0.01),
                        sleep=lambda _: None)
    with pytest.raises(LLMError, match="HTTP 400"):
        client.complete([{"role": "user", "content": "hi"}], max_tokens=5)
    assert len(openai_server.chat_requests) == 2  # once as asked, once without temperature
    assert client.stats.reshaped == 1 and not client.shape.send_temperature
