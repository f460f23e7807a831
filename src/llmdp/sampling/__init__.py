"""B -> N worlds, the third stage of Algorithm 1: belief samplers (`llmdp.registry.SAMPLERS`).

`base` holds the contract; `uniform` the paper's LLM-DP-random, `prior` draws in proportion to
a location prior fitted on train games (`location_prior`), `llm` asks a chat model (the paper's
LLM-DP, made cheap).
"""

from llmdp.sampling.base import BeliefSampler, Sample, dedupe

__all__ = ["BeliefSampler", "Sample", "dedupe"]
