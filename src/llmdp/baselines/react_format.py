"""ReAct's turn format, shared by the agent and every environment's worked examples."""

THINK_PREFIX = "think: "
THINK_REPLY = "OK."  # what the environment "answers" to a thought, as in ReAct
