"""ALFWorld's domain file, its named parts, its :types section and its generic interface."""

from __future__ import annotations

from pddl.parser.domain import DomainParser
from tarski.io import FstripsReader

import pddl
from llmdp.envs.alfworld import vocabulary
from llmdp.envs.alfworld.domain import (
    ACTION_NAMES,
    ACTION_PARAMETERS,
    INTERNAL_PREDICATES,
    PREDICATES,
    derived_facts,
    domain_text,
    is_subtype,
    type_facts,
)
from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.pddl.model import Atom


def _parsed(text: str) -> pddl.core.Domain:
    return DomainParser()(text)


def test_packaged_file_is_what_domain_text_prints() -> None:
    from importlib import resources

    packaged = resources.files("llmdp.envs.alfworld").joinpath("domain.pddl").read_text()
    assert domain_text() == packaged == DOMAIN.pddl_text()


def test_pddl_package_reads_the_predicates_and_actions_we_name() -> None:
    domain = _parsed(domain_text())
    signatures = {
        str(p.name): tuple(str(sorted(t.type_tags)[0]) for t in p.terms)
        for p in domain.predicates
    }
    assert signatures == {**PREDICATES, **INTERNAL_PREDICATES}
    actions = {str(a.name): tuple(str(sorted(p.type_tags)[0]) for p in a.parameters)
               for a in domain.actions}
    assert actions == ACTION_PARAMETERS
    assert set(ACTION_NAMES) == set(actions)


def test_types_cover_the_vocabulary_and_extra_classes() -> None:
    domain = _parsed(domain_text(["spaceship", "receptacle"]))
    types = {str(k): str(v) if v else "object" for k, v in domain.types.items()}
    assert types["receptacle"] == "object" and types["item"] == "object"
    assert all(types[c] == "receptacle" for c in vocabulary.receptacle_types())
    assert all(types[c] == "item" for c in vocabulary.item_types())
    assert types["spaceship"] == "item"


def test_tarski_reads_the_domain() -> None:
    reader = FstripsReader(raise_on_error=True, theories=None)
    reader.parse_domain_string(domain_text())
    assert set(reader.problem.actions) == set(ACTION_NAMES)


def test_type_hierarchy() -> None:
    assert is_subtype("mug", "item") and is_subtype("mug", "object") and is_subtype("mug", "mug")
    assert is_subtype("fridge", "receptacle") and not is_subtype("fridge", "item")
    assert not is_subtype("mug", "receptacle") and not is_subtype("item", "mug")
    assert is_subtype("somethingnew", "item")


def test_predicate_and_action_names_in_any_case() -> None:
    assert DOMAIN.canonical_predicate("inreceptacle") == "inReceptacle"
    assert DOMAIN.canonical_predicate("ISHOT") == "isHot"
    assert DOMAIN.canonical_predicate("isWarm") is None
    assert DOMAIN.canonical_action("gotoreceptacle") == "GotoReceptacle"
    assert DOMAIN.canonical_action("Fly") is None


def test_the_generic_interface_answers_as_the_module_does() -> None:
    """`planning.DOMAIN` is the module behind `PlanningDomain`: same types, facts, findables."""
    for cls, parent in (("mug", "item"), ("fridge", "receptacle"), ("item", "object"),
                        ("object", ""), ("spaceship", "item")):
        assert DOMAIN.parent_type(cls) == parent
        assert DOMAIN.is_subtype(cls, parent or cls) and is_subtype(cls, parent or cls)
    assert DOMAIN.is_findable("mug") and not DOMAIN.is_findable("fridge")
    assert DOMAIN.constant_type("mug_1", DOMAIN.known_types()) == "mug"
    assert DOMAIN.constant_type("spaceship_1", DOMAIN.known_types()) is None
    init = {Atom("opened", ("fridge_1",))}
    assert DOMAIN.derived_facts(init) == derived_facts(init)
    assert DOMAIN.public_facts(derived_facts(init)) == frozenset(init)
    assert DOMAIN.param_names("examined") == ("?o", "?l")
    assert DOMAIN.param_names("inReceptacle") == ("?o", "?r")


def test_hand_empty_is_derived_from_holds() -> None:
    empty = derived_facts({Atom("opened", ("fridge_1",)), Atom("handEmpty")})
    assert Atom("handEmpty") in empty
    holding = derived_facts({Atom("holds", ("mug_1",)), Atom("handEmpty")})
    assert Atom("handEmpty") not in holding and Atom("holds", ("mug_1",)) in holding


def test_type_facts_follow_the_vocabulary() -> None:
    facts = type_facts([("fridge_1", "fridge"), ("sinkbasin_1", "sinkbasin"),
                        ("microwave_1", "microwave"), ("countertop_1", "countertop"),
                        ("desklamp_1", "desklamp"), ("mug_1", "mug")])
    assert {Atom("isFridge", ("fridge_1",)), Atom("openable", ("fridge_1",)),
            Atom("isSink", ("sinkbasin_1",)), Atom("isMicrowave", ("microwave_1",)),
            Atom("isReceptacle", ("countertop_1",)), Atom("isLight", ("desklamp_1",))} <= facts
    assert Atom("openable", ("countertop_1",)) not in facts
    assert not any("mug_1" in a.args for a in facts)
