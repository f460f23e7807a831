"""W and B: construction, updates from actions and real observation strings, invariants."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from llmdp.envs.alfworld.commands import to_sendable_command
from llmdp.envs.alfworld.goals import translate
from llmdp.envs.alfworld.names import to_pddl
from llmdp.envs.alfworld.observe import parse_task
from llmdp.envs.alfworld.world import WorldState
from llmdp.errors import BeliefError
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.world.base import is_placeholder
from tests.envs.alfworld.replay_commands import command_action
from tests.support.alfred import parse_goal, problem_text, satisfied, validate_plan

KITCHEN = (
    "cabinet 1",
    "cabinet 2",
    "coffeemachine 1",
    "countertop 1",
    "fridge 1",
    "microwave 1",
    "sinkbasin 1",
    "drawer 1",
)
SCENE = (
    "-= Welcome to TextWorld, ALFRED! =-\n\nYou are in the middle of a room. Looking quickly "
    "around you, you see a cabinet 1, a cabinet 2, a coffeemachine 1, a countertop 1, a "
    "fridge 1, a microwave 1, a sinkbasin 1, and a drawer 1.\n\n"
    "Your task is to: put a hot egg in countertop."
)


def goal_of(task: str):
    return parse_goal(translate(task))


def go(r: str) -> Action:
    return Action("GotoReceptacle", (r,))


@pytest.fixture
def egg_world() -> WorldState:
    return WorldState.from_scene(SCENE, goal_of(parse_task(SCENE)))


# ----- construction -----


def test_start_knows_receptacles_and_doubts_the_egg(egg_world: WorldState) -> None:
    w = egg_world
    assert w.receptacles == tuple(to_pddl(r) for r in KITCHEN)
    assert w.location is None and w.held is None
    assert w.beliefs() == {"egg_h1": frozenset(w.receptacles)}
    facts = w.facts({"egg_h1": "fridge_1"})
    assert Atom("inReceptacle", ("egg_h1", "fridge_1")) in facts
    for r in w.receptacles:
        assert Atom("isReceptacle", (r,)) in facts
    assert {a.args[0] for a in facts if a.predicate == "openable"} == {
        "cabinet_1",
        "cabinet_2",
        "fridge_1",
        "microwave_1",
        "drawer_1",
    }
    assert Atom("isSink", ("sinkbasin_1",)) in facts
    assert Atom("isMicrowave", ("microwave_1",)) in facts
    assert Atom("isFridge", ("fridge_1",)) in facts
    assert not any(a.predicate in ("atReceptacleLocation", "opened", "holds") for a in facts)
    assert dict(w.objects())["egg_h1"] == "egg"
    assert dict(w.objects())["cabinet_1"] == "cabinet"


def test_two_of_a_kind_and_a_lamp() -> None:
    two = WorldState(
        ["bed 1", "desk 1"], goal_of("find two cellphone and put them in bed.").required_items()
    )
    assert sorted(two.beliefs()) == ["cellphone_h1", "cellphone_h2"]
    lamp = WorldState(
        ["bed 1", "desk 1"], goal_of("look at alarmclock under the desklamp.").required_items()
    )
    assert sorted(lamp.beliefs()) == ["alarmclock_h1", "desklamp_h1"]
    facts = lamp.facts({"alarmclock_h1": "bed_1", "desklamp_h1": "desk_1"})
    assert Atom("isLight", ("desklamp_h1",)) in facts
    assert Atom("isLight", ("alarmclock_h1",)) not in facts


def test_receptacle_classes_of_the_goal_are_not_placeholders() -> None:
    w = WorldState(["bed 1", "desk 1"], {"cellphone": 1, "bed": 1, "safe": 1})
    assert list(w.beliefs()) == ["cellphone_h1"]


def test_an_empty_scene_is_refused() -> None:
    with pytest.raises(BeliefError, match="receptacles"):
        WorldState([], {"mug": 1})


def test_placeholder_names() -> None:
    assert is_placeholder("mug_h1") and is_placeholder("handtowel_h12")
    assert not is_placeholder("mug_1") and not is_placeholder("handtowel_1")


# ----- updates -----


def test_arriving_sees_contents_and_narrows_beliefs(egg_world: WorldState) -> None:
    w = egg_world
    assert w.apply(
        go("countertop_1"),
        "You arrive at countertop 1. On the countertop 1, you see a mug 1, and a knife 2.",
    )
    assert w.location == "countertop_1"
    assert w.at == {"mug_1": "countertop_1", "knife_2": "countertop_1"}
    assert "countertop_1" not in w.beliefs()["egg_h1"]
    # Same view again: nothing new, no replanning.
    assert not w.apply(
        go("countertop_1"),
        "You arrive at countertop 1. On the countertop 1, you see a mug 1, and a knife 2.",
    )


def test_closed_receptacle_hides_contents_until_opened(egg_world: WorldState) -> None:
    w = egg_world
    assert not w.apply(go("fridge_1"), "You arrive at fridge 1. The fridge 1 is closed.")
    assert "fridge_1" in w.beliefs()["egg_h1"]
    assert w.apply(
        Action("OpenReceptacle", ("fridge_1",)),
        "You open the fridge 1. The fridge 1 is open. In it, you see a egg 1, and a tomato 2.",
    )
    assert w.beliefs() == {}  # the real egg retired the placeholder
    assert w.at["egg_1"] == "fridge_1" and "fridge_1" in w.opened
    facts = w.facts({})
    assert Atom("opened", ("fridge_1",)) in facts
    assert Atom("inReceptacle", ("egg_1", "fridge_1")) in facts
    assert Atom("atReceptacleLocation", ("fridge_1",)) in facts
    # Objects of classes the goal does not name stay out of the problem.
    assert "tomato_2" not in dict(w.objects())


def test_a_cabinet_without_a_door_is_not_openable(egg_world: WorldState) -> None:
    """valid_train put-glassbottle-17: "On the cabinet 1, ..." and "open cabinet 1" does nothing."""
    w = egg_world
    assert Atom("openable", ("cabinet_1",)) in w.facts({"egg_h1": "fridge_1"})
    assert w.apply(go("cabinet_1"), "You arrive at cabinet 1. On the cabinet 1, you see nothing.")
    assert "cabinet_1" not in w.openable
    assert Atom("openable", ("cabinet_1",)) not in w.facts({"egg_h1": "fridge_1"})
    w.apply(go("drawer_1"), "You arrive at drawer 1. The drawer 1 is closed.")
    assert "drawer_1" in w.openable
    assert w.look_step("drawer_1") == Action("OpenReceptacle", ("drawer_1",))  # shut: open it


def test_a_whole_heat_episode_reaches_the_goal(egg_world: WorldState) -> None:
    w = egg_world
    goal = goal_of("put a hot egg in countertop.")
    steps = [
        (go("fridge_1"), "You arrive at fridge 1. The fridge 1 is closed."),
        (
            Action("OpenReceptacle", ("fridge_1",)),
            "You open the fridge 1. The fridge 1 is open. In it, you see a egg 1.",
        ),
        (
            Action("PickupObjectFromReceptacle", ("egg_1", "fridge_1")),
            "You pick up the egg 1 from the fridge 1.",
        ),
        (go("microwave_1"), "You arrive at microwave 1. The microwave 1 is closed."),
        (
            Action("HeatObject", ("egg_1", "microwave_1")),
            "You heat the egg 1 using the microwave 1.",
        ),
        (go("countertop_1"), "You arrive at countertop 1. On the countertop 1, you see nothing."),
        (Action("PutObject", ("egg_1", "countertop_1")), "You move the egg 1 to the countertop 1."),
    ]
    news = [w.apply(a, text) for a, text in steps]
    assert news == [False, True, False, False, False, True, False]
    facts = w.facts({})
    assert Atom("isHot", ("egg_1",)) in facts and Atom("holds", ("egg_1",)) not in facts
    assert satisfied(goal.formula, facts, w.objects())


def test_cool_undoes_hot_and_clean_is_kept(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("countertop_1"), "You arrive at countertop 1. On the countertop 1, you see a egg 1.")
    w.apply(
        Action("PickupObjectFromReceptacle", ("egg_1", "countertop_1")),
        "You pick up the egg 1 from the countertop 1.",
    )
    w.apply(
        Action("HeatObject", ("egg_1", "microwave_1")), "You heat the egg 1 using the microwave 1."
    )
    w.apply(
        Action("CleanObject", ("egg_1", "sinkbasin_1")),
        "You clean the egg 1 using the sinkbasin 1.",
    )
    w.apply(Action("CoolObject", ("egg_1", "fridge_1")), "You cool the egg 1 using the fridge 1.")
    assert w.cooled == {"egg_1"} and w.heated == set() and w.cleaned == {"egg_1"}


def test_nothing_happens_changes_nothing(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("countertop_1"), "You arrive at countertop 1. On the countertop 1, you see a egg 1.")
    before = w.facts({})
    for action in (
        Action("PickupObjectFromReceptacle", ("egg_1", "countertop_1")),
        Action("OpenReceptacle", ("cabinet_1",)),
        go("countertop_1"),
    ):
        assert not w.apply(action, "Nothing happens.")
    assert w.facts({}) == before


def test_goto_that_does_nothing_means_the_same_spot(egg_world: WorldState) -> None:
    """valid_unseen heat-egg-10: at coffeemachine 1, "go to countertop 1" does nothing."""
    w = egg_world
    w.apply(
        go("coffeemachine_1"),
        "You arrive at coffeemachine 1. On the coffeemachine 1, you see nothing.",
    )
    assert w.apply(go("countertop_1"), "Nothing happens.")
    assert w.here() == {"coffeemachine_1", "countertop_1"}
    facts = w.facts({"egg_h1": "countertop_1"})
    assert Atom("atReceptacleLocation", ("countertop_1",)) in facts
    assert Atom("atReceptacleLocation", ("coffeemachine_1",)) in facts
    # The agent's look is a "go to", which the game refuses here, so it is sent as "examine"
    # (the paper's answer to this quirk), and it sees the egg.
    assert w.look_step("countertop_1") == go("countertop_1")
    admissible = ("examine countertop 1", "go to fridge 1")
    assert to_sendable_command(go("countertop_1"), w.put_template, admissible) == \
        "examine countertop 1"
    assert w.update(go("countertop_1"), "examine countertop 1",
                    "On the countertop 1, you see a egg 1, and a mug 2.")
    assert w.at["egg_1"] == "countertop_1" and w.beliefs() == {}
    assert "countertop_1" in w.contents_seen
    assert not w.apply(
        Action("PickupObjectFromReceptacle", ("egg_1", "countertop_1")),
        "You pick up the egg 1 from the countertop 1.",
    )
    assert w.held == "egg_1"
    # Going elsewhere and back to the coffeemachine remembers both share one spot.
    w.apply(go("microwave_1"), "You arrive at microwave 1. The microwave 1 is closed.")
    assert w.here() == {"microwave_1"}
    w.apply(
        go("coffeemachine_1"),
        "You arrive at coffeemachine 1. On the coffeemachine 1, you see nothing.",
    )
    assert w.here() == {"coffeemachine_1", "countertop_1"}


def test_examining_a_receptacle_not_gone_to(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(
        go("coffeemachine_1"),
        "You arrive at coffeemachine 1. On the coffeemachine 1, you see nothing.",
    )
    assert w.observe_examine("countertop 1", "On the countertop 1, you see a egg 1.")
    assert "countertop_1" in w.here() and w.at["egg_1"] == "countertop_1"
    # An examine that fails teaches nothing.
    assert not w.observe_examine("fridge 1", "Nothing happens.")
    assert "fridge_1" not in w.here()


def test_acting_on_a_receptacle_not_gone_to(egg_world: WorldState) -> None:
    """An observation about another receptacle than the action's: take works at the spot."""
    w = egg_world
    w.apply(
        go("coffeemachine_1"),
        "You arrive at coffeemachine 1. On the coffeemachine 1, you see nothing.",
    )
    assert w.apply(
        Action("PickupObjectFromReceptacle", ("egg_1", "countertop_1")),
        "You pick up the egg 1 from the countertop 1.",
    )
    assert w.held == "egg_1" and "countertop_1" in w.here() and w.beliefs() == {}


def test_a_closed_neighbour_needs_opening_not_examining(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("cabinet_1"), "You arrive at cabinet 1. The cabinet 1 is closed.")
    assert w.apply(go("cabinet_2"), "Nothing happens.")
    assert w.look_step("cabinet_2") == Action("OpenReceptacle", ("cabinet_2",))
    assert not w.observe_examine("cabinet 2", "The cabinet 2 is closed.")
    assert w.apply(
        Action("OpenReceptacle", ("cabinet_2",)),
        "You open the cabinet 2. The cabinet 2 is open. In it, you see a egg 1.",
    )
    assert w.at["egg_1"] == "cabinet_2" and "cabinet_2" in w.opened


def test_look_tells_the_spot(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("cabinet_1"), "You arrive at cabinet 1. The cabinet 1 is closed.")
    assert w.observe("You are facing the cabinet 1, and cabinet 2. Next to it, you see nothing.")
    assert w.here() == {"cabinet_1", "cabinet_2"}
    assert not w.observe(
        "You are facing the cabinet 1, and cabinet 2. Next to it, you see nothing."
    )


def test_inventory_is_a_hard_fact(egg_world: WorldState) -> None:
    w = egg_world
    assert w.observe("You are carrying: a egg 3.")
    assert w.held == "egg_3" and w.beliefs() == {}
    assert w.observe("You are not carrying anything.")
    assert w.held is None


def test_examining_an_object_tells_its_state(egg_world: WorldState) -> None:
    w = egg_world
    w.observe("You are carrying: a egg 3.")
    assert w.observe("This is a hot and clean egg 3.")
    assert w.heated == {"egg_3"} and w.cleaned == {"egg_3"}


def test_an_object_listed_in_two_receptacles_keeps_one_location() -> None:
    """valid_train cool-pot-5: pot 1 is listed on stoveburner 4 and on stoveburner 2."""
    w = WorldState(["stoveburner 2", "stoveburner 4", "countertop 1"], {"pot": 1})
    w.apply(
        go("stoveburner_4"),
        "You arrive at stoveburner 4. On the stoveburner 4, you see a pot 3, and a pot 1.",
    )
    w.observe_examine("stoveburner 2", "On the stoveburner 2, you see a pot 1.")
    assert w.at == {"pot_3": "stoveburner_4", "pot_1": "stoveburner_2"}
    w.apply(
        Action("PickupObjectFromReceptacle", ("pot_1", "stoveburner_2")),
        "You pick up the pot 1 from the stoveburner 2.",
    )
    assert "pot_1" not in w.at and w.held == "pot_1"


def test_an_object_gone_from_a_seen_receptacle_is_not_believed_there() -> None:
    w = WorldState(["desk 1", "bed 1"], {"mug": 1})
    w.apply(go("desk_1"), "You arrive at desk 1. On the desk 1, you see a mug 1.")
    assert w.observe("On the desk 1, you see nothing.")
    assert "mug_1" not in w.at


def test_a_placeholder_with_nowhere_left_leaves_the_problem() -> None:
    w = WorldState(["desk 1", "bed 1"], {"mug": 1})
    w.apply(go("desk_1"), "You arrive at desk 1. On the desk 1, you see nothing.")
    w.apply(go("bed_1"), "You arrive at bed 1. On the bed 1, you see a pillow 1.")
    assert w.beliefs() == {"mug_h1": frozenset()}
    assert "mug_h1" not in dict(w.objects())
    assert not any("mug_h1" in a.args for a in w.facts({}))


def test_bad_samples_and_actions_are_refused(egg_world: WorldState) -> None:
    with pytest.raises(BeliefError, match="egg_h1"):
        egg_world.facts({})
    with pytest.raises(BeliefError, match="candidates"):
        egg_world.facts({"egg_h1": "nowhere_1"})
    with pytest.raises(BeliefError, match="unknown"):
        egg_world.facts({"egg_h1": "fridge_1", "mug_h9": "fridge_1"})
    with pytest.raises(BeliefError, match="GotoReceptacle"):
        egg_world.apply(Action("Fly", ("fridge_1",)), "You fly.")


def test_problem_prints_and_a_plan_solves_it(egg_world: WorldState) -> None:
    goal = goal_of("put a hot egg in countertop.")
    problem = egg_world.to_problem(goal, {"egg_h1": "fridge_1"})
    assert isinstance(problem, Problem) and problem.goal == goal.formula
    assert problem.objects == tuple(sorted(problem.objects))
    text = problem_text(problem)
    assert "(inReceptacle egg_h1 fridge_1)" in text and "(handEmpty)" in text
    plan = [
        go("fridge_1"),
        Action("OpenReceptacle", ("fridge_1",)),
        Action("PickupObjectFromReceptacle", ("egg_h1", "fridge_1")),
        go("microwave_1"),
        Action("HeatObject", ("egg_h1", "microwave_1")),
        go("countertop_1"),
        Action("PutObject", ("egg_h1", "countertop_1")),
    ]
    assert validate_plan(problem, plan)


# ----- recorded and live real episodes -----


def _replay_step(w: WorldState, record: dict) -> bool:
    command, text = record["command"], record["text"]
    action = command_action(command, w.held, w.location)
    if action is not None:
        return w.apply(action, text)
    if command.startswith("examine ") and to_pddl(command[8:]) in w.receptacles:
        return w.observe_examine(command[8:], text)
    return w.observe(text)


def _check_against_truth(w: WorldState, truth: dict, context: object) -> None:
    """W may know less than the engine, never something false."""
    for receptacle, contents in truth.get("contents", {}).items():
        r = to_pddl(receptacle)
        if r in w.contents_seen:
            believed = {o for o, where in w.at.items() if where == r}
            real = {to_pddl(o) for o in contents}
            assert believed <= real, context
            assert real <= set(w.types), context  # everything there was seen
    held = truth.get("holds", [])
    assert w.held == (to_pddl(held[0]) if held else None), context
    if w.location is not None:
        assert w.here() <= {to_pddl(r) for r in truth["at"]}, context
    assert w.opened <= {to_pddl(r) for r in truth.get("opened", [])}, context
    for key, known in (("hot", w.heated), ("cool", w.cooled), ("clean", w.cleaned)):
        assert known <= {to_pddl(o) for o in truth.get(key, [])}, context
    for p, where in w.beliefs().items():
        assert where.isdisjoint(w.contents_seen) and is_placeholder(p)


def test_recorded_episodes_never_contradict_the_engine(episodes: dict[str, list[dict]]) -> None:
    assert len(episodes) == 6
    for game, records in episodes.items():
        start, *steps = records
        assert start["command"] is None
        goal = goal_of(parse_task(start["text"]))
        w = WorldState.from_scene(start["text"], goal)
        for record in steps:
            _replay_step(w, record)
            _check_against_truth(w, record["truth"], (game, record["command"]))


LIVE = (
    "valid_train/pick_and_place_simple-Tomato-None-DiningTable-26/trial_T20190908_010933_200567",
    "valid_train/pick_cool_then_place_in_recep-Pot-None-CounterTop-5/trial_T20190908_073249_042493",
)


@pytest.mark.parametrize("relative", LIVE)
def test_walkthrough_through_w_reaches_the_goal(live_game, relative: str) -> None:
    """A real game now: W follows the expert, agrees with the engine, and ends at the goal."""
    game = live_game(relative)
    text = game.reset()
    goal = goal_of(parse_task(text))
    w = WorldState.from_scene(text, goal)
    for command in game.walkthrough:
        _replay_step(w, {"command": command, "text": game.step(command)})
        held = [o for _, o in game.facts("holds")]
        assert w.held == (to_pddl(held[0]) if held else None)
        for o, r in w.at.items():
            assert (o, r) in {(to_pddl(a), to_pddl(b)) for a, b in game.facts("inreceptacle")}
        doors = {to_pddl(r) for (r,) in game.facts("openable")}
        for r in w.contents_seen:
            assert (r in w.openable) == (r in doors), r
    assert game.won
    sample = {p: min(where) for p, where in w.beliefs().items()}
    assert satisfied(goal.formula, w.facts(sample), w.objects())


# ----- invariants on arbitrary (even contradictory) observation sequences -----

ROOM = ("cabinet 1", "cabinet 2", "countertop 1", "fridge 1", "sinkbasin 1")
THINGS = ("mug 1", "mug 2", "mug 3", "apple 1", "knife 1")
NEEDS = {"mug": 2, "apple": 1}


def _listing(names) -> str:
    items = [f"a {n}" for n in names]
    if not items:
        return "nothing"
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + ", and " + items[-1]


def _view(r: str, contents, closed: bool) -> str:
    if r.startswith(("cabinet", "fridge")):
        return (
            f"The {r} is closed."
            if closed
            else f"The {r} is open. In it, you see {_listing(contents)}."
        )
    return f"On the {r}, you see {_listing(contents)}."


_step = st.one_of(
    st.tuples(
        st.sampled_from(["arrive", "examine", "open"]),
        st.sampled_from(ROOM),
        st.lists(st.sampled_from(THINGS), unique=True, max_size=3),
        st.booleans(),
    ),
    st.tuples(st.sampled_from(["take", "put"]), st.sampled_from(THINGS), st.sampled_from(ROOM)),
    st.tuples(st.just("nothing"), st.sampled_from(ROOM)),
    st.tuples(st.just("inventory"), st.lists(st.sampled_from(THINGS), max_size=1)),
)


@settings(max_examples=150, deadline=None)
@given(st.lists(_step, max_size=25), st.randoms(use_true_random=False))
def test_invariants_hold_after_any_sequence(steps, rng) -> None:
    w = WorldState(ROOM, NEEDS)
    last_view: dict[str, set[str]] = {}  # receptacle -> objects of its latest full view, + put
    for step in steps:
        kind = step[0]
        if kind in ("arrive", "examine", "open"):
            _, r, contents, closed = step
            closed = closed and kind != "open"
            text = _view(r, contents, closed)
            if kind == "arrive":
                w.apply(go(to_pddl(r)), f"You arrive at {r}. {text}")
            elif kind == "open":
                w.apply(Action("OpenReceptacle", (to_pddl(r),)), f"You open the {r}. {text}")
            else:
                w.observe_examine(r, text)
            if "closed" not in text:
                last_view[to_pddl(r)] = {to_pddl(o) for o in contents}
        elif kind == "take":
            _, o, r = step
            w.apply(
                Action("PickupObjectFromReceptacle", (to_pddl(o), to_pddl(r))),
                f"You pick up the {o} from the {r}.",
            )
        elif kind == "put":
            _, o, r = step
            w.apply(Action("PutObject", (to_pddl(o), to_pddl(r))), f"You move the {o} to the {r}.")
            last_view.setdefault(to_pddl(r), set()).add(to_pddl(o))
        elif kind == "nothing":
            w.apply(go(to_pddl(step[1])), "Nothing happens.")
        else:
            w.observe(
                f"You are carrying: {_listing(step[1])}."
                if step[1]
                else "You are not carrying anything."
            )

        # Never believed in a receptacle it was seen absent from (unless put there since).
        for o, r in w.at.items():
            if r in w.contents_seen:
                assert o in last_view.get(r, set()), (o, r)
        # A seen object has exactly one location; the held one has none.
        assert w.held not in w.at
        beliefs = w.beliefs()
        sample = {p: rng.choice(sorted(where)) for p, where in beliefs.items() if where}
        facts = w.facts(sample)
        for name, _ in w.objects():
            places = [a for a in facts if a.predicate == "inReceptacle" and a.args[0] == name]
            held = Atom("holds", (name,)) in facts
            assert len(places) + held <= 1, name
            if is_placeholder(name):
                assert len(places) == 1 and places[0].args[1] == sample[name]
        # Placeholders never exceed what the goal needs, and only fill what is unseen.
        for cls, need in NEEDS.items():
            mine = [p for p in beliefs if p.startswith(cls + "_h")]
            real = [o for o in (*w.at, w.held) if o and w.types[o] == cls]
            assert len(mine) == max(0, need - len(real)) <= need
        for where in beliefs.values():
            assert where.isdisjoint(w.contents_seen) and where <= set(w.receptacles)


# ----- second pass: each part of W and B a user (or a sampler, a selector) reads -----


class _Needs:
    """A goal as the world state reads it: the items it needs (its formula is not read here)."""

    formula = None

    def __init__(self, items: dict[str, int]) -> None:
        self.items = items

    def required_items(self) -> dict[str, int]:
        return dict(self.items)


def test_names_with_h_inside_are_placeholders_only_when_they_end_in_h_and_a_number() -> None:
    assert is_placeholder("red_hot_pepper_h1")  # the last "_h" counts
    assert not is_placeholder("toilet_paper_hanger_1") and not is_placeholder("_h1")


def test_the_error_for_an_empty_scene_says_what_is_missing() -> None:
    with pytest.raises(BeliefError, match=r"^a world state needs the scene's receptacles; "
                                          r"none were given$"):
        WorldState([], {"mug": 1})


def test_a_class_the_scene_lists_or_a_need_of_zero_is_nothing_to_find() -> None:
    """A receptacle class is a place even when the vocabulary does not know it (here "crate"),
    both at the start and for a new goal; a count of 0 needs nothing."""
    scene = ["drawer 1", "crate 1"]
    w = WorldState(scene, {"apple": 2, "crate": 1, "drawer": 1, "mug": 0})
    assert sorted(w.placeholders) == ["apple_h1", "apple_h2"] and w.needs == {"apple": 2}
    w.set_goal(_Needs({"egg": 1, "crate": 1, "mug": 0}))
    assert w.needs == {"egg": 1} and list(w.placeholders) == ["egg_h1"]
    assert list(w.beliefs()) == ["egg_h1"]
    built = WorldState.from_scene(scene, _Needs({"apple": 1}))
    assert built.receptacles == ("drawer_1", "crate_1") and list(built.placeholders) == ["apple_h1"]


def test_known_facts_for_a_belief_question() -> None:
    w = WorldState(["countertop 1", "drawer 1"], {"mug": 1})
    assert w.known_facts() == "(nothing seen yet)"
    w.apply(go("countertop_1"), "You arrive at countertop 1. On the countertop 1, you see a "
                                "pen 1, and a mug 1.")
    w.apply(Action("PickupObjectFromReceptacle", ("pen_1", "countertop_1")),
            "You pick up the pen 1 from the countertop 1.")
    assert w.known_facts() == ("(atReceptacleLocation countertop_1)\n(holds pen_1)\n"
                               "(inReceptacle mug_1 countertop_1)")
    held_only = WorldState(["countertop 1"], {"mug": 1})
    held_only.observe("You are carrying: a mug 2.")
    assert held_only.known_facts() == "(holds mug_2)"


def test_the_fingerprint_changes_exactly_when_something_is_learned(egg_world: WorldState) -> None:
    twin = WorldState.from_scene(SCENE, goal_of(parse_task(SCENE)))
    assert egg_world.fingerprint() == twin.fingerprint()
    seen = [egg_world.fingerprint()]
    for action, text in (
        (go("fridge_1"), "You arrive at fridge 1. The fridge 1 is closed."),
        (Action("OpenReceptacle", ("fridge_1",)),
         "You open the fridge 1. The fridge 1 is open. In it, you see a egg 1."),
        (Action("PickupObjectFromReceptacle", ("egg_1", "fridge_1")),
         "You pick up the egg 1 from the fridge 1."),
        (Action("CoolObject", ("egg_1", "fridge_1")), "You cool the egg 1 using the fridge 1."),
    ):
        egg_world.apply(action, text)
        seen.append(egg_world.fingerprint())
    assert len(set(seen)) == len(seen)
    egg_world.apply(go("fridge_1"), "Nothing happens.")
    assert egg_world.fingerprint() == seen[-1]


def test_the_problem_is_named_alfworld(egg_world: WorldState) -> None:
    assert egg_world.to_problem(goal_of(parse_task(SCENE)), {"egg_h1": "fridge_1"}).name == \
        "alfworld"


def test_a_place_not_in_the_scene_is_its_own_spot_and_an_answer_about_it_teaches_nothing(
        egg_world: WorldState) -> None:
    assert egg_world.spot("bowl_1") == {"bowl_1"}
    before = egg_world.fingerprint()
    assert not egg_world.observe("You arrive at bowl 1. On the bowl 1, you see nothing.")
    assert egg_world.fingerprint() == before and egg_world.location is None


def test_an_examine_sent_for_a_go_to_is_a_look_from_where_the_agent_stands(
        egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("countertop_1"), "You arrive at countertop 1. On the countertop 1, you see nothing.")
    assert w.update(go("drawer_1"), "examine drawer 1",
                    "On the drawer 1, you see a egg 2.")
    assert w.location == "countertop_1" and w.here() == {"countertop_1", "drawer_1"}
    assert w.at["egg_2"] == "drawer_1"


def test_acting_somewhere_before_any_move_tells_where_the_agent_is() -> None:
    for text, where in (("You pick up the egg 1 from the countertop 1.", "countertop_1"),
                        ("You heat the egg 1 using the microwave 1.", "microwave_1"),
                        ("You put the egg 1 in/on the fridge 1.", "fridge_1")):
        w = WorldState(KITCHEN, {"egg": 1})
        assert w.observe(text)
        assert w.location == where, text


def test_arriving_moves_the_agent_and_does_not_join_spots(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("drawer_1"), "You arrive at drawer 1. The drawer 1 is closed.")
    w.apply(go("cabinet_1"), "You arrive at cabinet 1. The cabinet 1 is closed.")
    assert w.location == "cabinet_1" and w.here() == {"cabinet_1"}
    assert w.spot("drawer_1") == {"drawer_1"}


def test_a_receptacle_seen_closed_again_is_not_open(egg_world: WorldState) -> None:
    w = egg_world
    w.apply(go("drawer_1"), "You arrive at drawer 1. The drawer 1 is closed.")
    w.apply(Action("OpenReceptacle", ("drawer_1",)),
            "You open the drawer 1. The drawer 1 is open. In it, you see nothing.")
    assert w.opened == {"drawer_1"}
    w.observe("You arrive at drawer 1. The drawer 1 is closed.")  # someone's view, no action
    assert w.opened == set() and "drawer_1" in w.openable
    w.opened.add("drawer_1")
    assert w.observe("You close the drawer 1.") and w.opened == set()


def test_accepted_actions_take_effect_when_the_answer_names_nothing(egg_world: WorldState) -> None:
    """Effects come from the action the game accepted, whatever it printed."""
    w = egg_world
    w.observe("You are carrying: a egg 1.")
    w.opened.add("drawer_1")
    w.apply(Action("CloseReceptacle", ("drawer_1",)), "OK.")
    assert w.opened == set()
    w.apply(Action("CoolObject", ("egg_1", "fridge_1")), "OK.")
    w.apply(Action("HeatObject", ("egg_1", "microwave_1")), "OK.")
    assert (w.heated, w.cooled) == ({"egg_1"}, set())
    w.apply(Action("CoolObject", ("egg_1", "fridge_1")), "OK.")
    assert (w.heated, w.cooled) == (set(), {"egg_1"})


def test_a_device_answer_alone_undoes_the_opposite_state(egg_world: WorldState) -> None:
    w = egg_world
    w.observe("You are carrying: a egg 1.")
    w.observe("You heat the egg 1 using the microwave 1.")
    w.observe("You cool the egg 1 using the fridge 1.")
    assert (w.heated, w.cooled) == (set(), {"egg_1"})
    w.observe("You heat the egg 1 using the microwave 1.")
    assert (w.heated, w.cooled) == ({"egg_1"}, set())
    assert w.observe("This is a cool egg 1.") and w.cooled == {"egg_1"}


def test_a_look_before_any_move_places_the_agent_at_the_first_receptacle_it_faces(
        egg_world: WorldState) -> None:
    w = egg_world
    assert w.observe("You are facing the cabinet 2, and cabinet 1. Next to it, you see nothing.")
    assert w.location == "cabinet_2" and w.here() == {"cabinet_1", "cabinet_2"}
    w.apply(go("fridge_1"), "You arrive at fridge 1. The fridge 1 is closed.")
    w.observe("You are facing the fridge 1, and microwave 1. Next to it, you see nothing.")
    assert w.location == "fridge_1"  # already in that spot: the agent stays where it is


def test_clean_and_examined_facts_enter_the_problem() -> None:
    goal = parse_goal(translate("look at book under the desklamp."))
    w = WorldState(["desk 1", "bed 1"], goal.required_items())
    w.observe("You arrive at desk 1. On the desk 1, you see a book 1, a desklamp 1, and a pen 1.")
    w.apply(Action("CleanObject", ("book_1", "desk_1")), "OK.")
    w.apply(Action("examineObjectInLight", ("book_1", "desklamp_1", "desk_1")),
            "You turn on the desklamp 1.")
    w.examined.add(("pen_1", "desklamp_1"))  # a pen is no object of this goal's problems
    w.examined.add(("desklamp_1", "pen_1"))
    facts = w.facts({})
    assert Atom("isClean", ("book_1",)) in facts
    assert {a for a in facts if a.predicate == "examined"} == {
        Atom("examined", ("book_1", "desklamp_1"))}
    assert w.examined >= {("book_1", "desklamp_1")}


def test_an_unknown_action_names_the_domains_actions(egg_world: WorldState) -> None:
    from llmdp.envs.alfworld.domain import ACTION_NAMES

    with pytest.raises(BeliefError) as refused:
        egg_world.apply(Action("FlyTo", ("fridge_1",)), "OK.")
    assert str(refused.value) == ("unknown action 'FlyTo'; plans use the domain's actions: "
                                  + ", ".join(ACTION_NAMES))


def test_a_view_without_a_door_means_not_open(egg_world: WorldState) -> None:
    w = egg_world
    w.opened.add("drawer_1")
    w.observe("You arrive at drawer 1. On the drawer 1, you see nothing.")
    assert "drawer_1" not in w.opened and "drawer_1" not in w.openable


def test_answers_about_nothing_the_scene_or_w_knows_teach_nothing(egg_world: WorldState) -> None:
    w = egg_world
    assert not w.observe("You are facing the bowl 1. Next to it, you see nothing.")
    assert not w.observe("This is a hot egg 7.")  # an egg never seen: no state to keep
    assert w.location is None and w.heated == set()


def test_classes_and_the_summary_of_a_world_state(egg_world: WorldState) -> None:
    assert [egg_world.class_of(n) for n in ("egg_h1", "cabinet_2", "egg_3")] == [
        "egg", "cabinet", "egg"]
    assert repr(egg_world) == ("WorldState(at=None, held=None, seen=0 objects, looked in 0/8, "
                               "placeholders=['egg_h1'])")
