"""ReAct's turn format, shared by the agent and every environment's worked examples."""

THINK_PREFIX = "think: "
THINK_REPLY = "OK."  # what the environment "answers" to a thought, as in ReAct


def example_messages(opening: str, turns: tuple[tuple[str, str, str], ...]
                     ) -> list[dict[str, str]]:
    """A worked example's chat turns: the opening, then each thought (answered "OK.") or
    action (answered with what the game said). ``turns`` are (kind, text, observation)."""
    out = [{"role": "user", "content": opening}]
    for kind, text, observation in turns:
        if kind == "think":
            out += [{"role": "assistant", "content": f"> {THINK_PREFIX}{text}"},
                    {"role": "user", "content": THINK_REPLY}]
        else:
            out += [{"role": "assistant", "content": f"> {text}"},
                    {"role": "user", "content": observation}]
    return out
