"""A goal's language as a decoding constraint: a GBNF grammar and a JSON schema from the domain.

Both admit exactly the goals `pddl.goal.parse_goal` reads: ``(:goal ...)`` with an optional
``exists`` over typed variables, then one fact or an ``and`` of facts and negated facts, each
fact one of the domain's public predicates with its arity, or ``=``; the variables' types are
the domain's classes. A server decoding under one cannot answer an unbalanced, unknown or
wrongly-sized goal; the validator still checks the rest (types of arguments, free variables).

The grammar is GBNF (llama.cpp's ``grammar``; vLLM's xgrammar reads it too). The schema is for
servers that take JSON only (OpenAI's ``response_format``, Ollama): its answer is an object of
variables and facts that `json_goal_text` writes back as the PDDL goal.
"""

from __future__ import annotations

import json
from typing import Any

from llmdp.llm.shaping import Constraint
from llmdp.pddl.domain import PlanningDomain

VARIABLE = r"^\?[a-z][a-z0-9_]*$"
TERM = r"^\??[a-z][a-z0-9_-]*$"
JSON_HINT = (
    "Reply with the goal as JSON: {\"exists\": [{\"var\": \"?t\", \"type\": \"mug\"}, ...], "
    "\"facts\": [{\"predicate\": \"inReceptacle\", \"args\": [\"?t\", \"?r\"], \"negated\": "
    "false}, ...]}."
)


def _literal(text: str) -> str:
    return json.dumps(text)  # a GBNF string literal is a JSON string


def goal_grammar(domain: PlanningDomain) -> str:
    """The GBNF grammar of the domain's goals."""
    predicates = sorted(domain.predicates.items())
    atoms = []
    for name, types in predicates:
        args = "".join(' " " term' for _ in types)
        atoms.append(f'"(" {_literal(name)}{args} ")"')
    types = " | ".join(_literal(t) for t in sorted(domain.known_types()))
    return "\n".join([
        'root ::= "(:goal " formula ")"',
        "formula ::= exists | body",
        'exists ::= "(exists (" decl (" " decl)* ") " body ")"',
        'decl ::= var " - " type',
        "body ::= conj | literal",
        'conj ::= "(and" (" " literal)+ ")"',
        'literal ::= fact | "(not " fact ")"',
        'fact ::= atom | "(= " term " " term ")"',
        f"atom ::= {' | '.join(atoms)}",
        "term ::= var | name",
        'var ::= "?" [a-z] [a-z0-9_]*',
        "name ::= [a-z] [a-z0-9_-]*",
        f"type ::= {types}",
    ])


def goal_schema(domain: PlanningDomain) -> dict[str, Any]:
    """The JSON schema of the domain's goals (strict: every field required, no others)."""
    term = {"type": "string", "pattern": TERM}
    facts = []
    for name, types in [*sorted(domain.predicates.items()), ("=", ("term", "term"))]:
        facts.append({
            "type": "object",
            "properties": {"predicate": {"type": "string", "enum": [name]},
                           "args": {"type": "array", "items": term,
                                    "minItems": len(types), "maxItems": len(types)},
                           "negated": {"type": "boolean"}},
            "required": ["predicate", "args", "negated"],
            "additionalProperties": False,
        })
    variable = {"type": "object",
                "properties": {"var": {"type": "string", "pattern": VARIABLE},
                               "type": {"type": "string",
                                        "enum": sorted(domain.known_types())}},
                "required": ["var", "type"], "additionalProperties": False}
    return {"type": "object",
            "properties": {"exists": {"type": "array", "items": variable},
                           "facts": {"type": "array", "items": {"anyOf": facts},
                                     "minItems": 1}},
            "required": ["exists", "facts"], "additionalProperties": False}


def goal_constraint(domain: PlanningDomain) -> Constraint:
    """The domain's goal language, as both a grammar and a schema."""
    return Constraint(goal_grammar(domain), goal_schema(domain), name="pddl_goal")


def json_goal_text(answer: str) -> str | None:
    """The PDDL goal an answer under `goal_schema` spells, or None if it is not such JSON
    (then the answer itself goes to the validator, which says what is wrong)."""
    try:
        data = json.loads(answer)
    except (ValueError, RecursionError):
        return None
    if not isinstance(data, dict) or not isinstance(data.get("facts"), list):
        return None
    facts = []
    for fact in data["facts"]:
        if not isinstance(fact, dict) or not isinstance(fact.get("predicate"), str):
            return None
        args = fact.get("args", [])
        if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
            return None
        atom = "(" + " ".join([fact["predicate"], *args]) + ")"
        facts.append(f"(not {atom})" if fact.get("negated") is True else atom)
    if not facts:
        return None
    body = facts[0] if len(facts) == 1 else "(and " + " ".join(facts) + ")"
    variables = data.get("exists") or []
    if not isinstance(variables, list):
        return None
    decls = []
    for v in variables:
        if not (isinstance(v, dict) and isinstance(v.get("var"), str)
                and isinstance(v.get("type"), str)):
            return None
        decls.append(f"{v['var']} - {v['type']}")
    if decls:
        body = f"(exists ({' '.join(decls)}) {body})"
    return f"(:goal {body})"

