"""ScienceWorld's location prior: its weights, its file, and the fitter's counting (no JVM)."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from llmdp.envs.scienceworld import prior_fit, priors
from llmdp.envs.scienceworld.observe import parse_room
from llmdp.envs.scienceworld.priors import ScienceWorldPrior, TaskCounts
from llmdp.errors import ConfigError, DataError

KITCHEN = """This room is called the kitchen. In it, you see: 
\tthe agent
\ta substance called air
\ta counter. On the counter is: a bowl (containing a red apple, a banana), a drawer.
\ta cupboard. The cupboard door is open. In the cupboard is: a ceramic cup (containing nothing), \
a metal pot (containing nothing).
\ta fridge. The fridge door is open. In the fridge is: a wood cup (containing orange juice).
\ta thermometer, currently reading a temperature of 10 degrees celsius
You also see:
\tA door to the hallway (that is closed)
\tA door to the outside (that is closed)"""  # noqa: W291 (the game prints the space)
HALLWAY = """This room is called the hallway. In it, you see: 
\tthe agent
\ta picture
You also see:
\tA door to the kitchen (that is closed)"""  # noqa: W291
OUTSIDE = """This outside location is called the outside. Here you see: 
\ta frog egg
\ta baby wolf
\ta fire pit. The fire pit door is open. In the fire pit is: nothing.
You also see:
\tA door to the kitchen (that is closed)"""  # noqa: W291
ROOMS = {"kitchen": KITCHEN, "hallway": HALLWAY, "outside": OUTSIDE}
KINDS = {"frog egg": {"living", "animal"}, "baby wolf": {"living", "animal"},
         "picture": {"nonliving"}, "banana": {"nonliving"}}


def counted(texts=(KITCHEN, HALLWAY, OUTSIDE), times: int = 3) -> TaskCounts:
    counts = TaskCounts()
    for _ in range(times):
        for text in texts:
            room = parse_room(text)
            assert room is not None
            prior_fit.add_room(counts, room)
    return counts


@pytest.fixture
def prior() -> ScienceWorldPrior:
    return ScienceWorldPrior({"2-1": counted(), "4-1": counted((HALLWAY,), 2)}, {"split": "x"},
                             categories=lambda name: KINDS.get(name, set()))


ROOM_PLACES = {"kitchen": "kitchen", "hallway": "hallway", "outside": "outside"}


def test_weights_favour_the_room_where_a_class_was_counted(prior):
    weights = prior.weights("thermometer", ROOM_PLACES)
    assert max(weights, key=weights.get) == "kitchen"
    assert weights["kitchen"] > 5 * weights["outside"]
    assert all(w > 0 for w in weights.values())


def test_things_inside_a_container_count_for_it_not_the_room(prior):
    places = {"fridge": "fridge", "cupboard": "cupboard", "kitchen": "kitchen"}
    weights = prior.weights("metal_pot", places)
    assert weights["cupboard"] > 5 * weights["fridge"]
    assert weights["cupboard"] > 2 * weights["kitchen"]
    assert "metal_pot" not in prior.pooled.seen  # not visible without opening the cupboard
    assert prior.pooled.hidden["metal_pot"] == {"kitchen": 3}


def test_unknown_classes_get_uniform_weights(prior):
    assert set(prior.weights("unicorn", ROOM_PLACES).values()) == {1.0}
    nameless = prior.with_categories(None)
    assert set(nameless.weights("living", ROOM_PLACES).values()) == {1.0}


def test_a_kind_aggregates_its_names(prior):
    weights = prior.weights("animal", ROOM_PLACES)
    assert max(weights, key=weights.get) == "outside"
    both = prior.weights("animal_living", ROOM_PLACES)
    assert max(both, key=both.get) == "outside"
    assert prior.kind_names("nonliving") == frozenset({"picture", "banana"})
    answers = prior.with_categories(lambda n: {"non-living": n == "picture", "living": False})
    assert answers.kind_names("nonliving") == frozenset({"picture"})


def test_the_task_counts_come_before_the_pooled_ones(prior):
    world = SimpleNamespace(task=SimpleNamespace(task_id="4-1"))
    pooled = prior.weights("picture", ROOM_PLACES)
    task = prior.weights("picture", ROOM_PLACES, world)
    assert task["hallway"] > pooled["hallway"]


def test_class_of_placeholders_duplicates_and_places(prior):
    assert prior.class_of("thermometer_h1") == "thermometer"
    assert prior.class_of("living_h1") == "living"
    assert prior.class_of("fridge_2") == "fridge"
    assert prior.class_of("kitchen") == "kitchen"
    assert prior.class_of("flower_pot_3") == "flower_pot_3"  # not counted: kept whole
    assert prior.goal_factor(None) == 1.0


def test_an_unknown_place_gets_the_items_mean_rate(prior):
    weights = prior.weights("thermometer", {"kitchen": "kitchen", "attic": "attic"})
    assert 0 < weights["attic"] <= weights["kitchen"]
    world = SimpleNamespace(class_of=lambda place: "fridge")
    via_world = prior.weights("orange_juice", {"fridge_x": "fridge_x"}, world)
    assert via_world["fridge_x"] == pytest.approx(prior.rate("orange_juice", "fridge"))


def test_the_file_round_trips(prior, tmp_path):
    text = prior.to_json()
    json.loads(text)
    again = ScienceWorldPrior.from_json(text)
    assert again.tasks == prior.tasks and again.source == prior.source


@pytest.mark.parametrize("text", ["{not json", '{"format": "other"}',
                                  '{"format": "llmdp-scienceworld-priors", "version": 99}',
                                  '{"format": "llmdp-scienceworld-priors", "version": 1, '
                                  '"tasks": {"1-1": {"visits": []}}}'])
def test_a_damaged_file_is_one_line_naming_the_fix(text, tmp_path):
    path = tmp_path / "priors.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(DataError) as info:
        priors.read(str(path))
    message = str(info.value)
    assert "\n" not in message and "llmdp prior fit --env scienceworld" in message


def test_a_missing_file_names_the_fix(tmp_path):
    with pytest.raises(DataError, match="llmdp prior fit --env scienceworld"):
        priors.read(str(tmp_path / "none.json"))


def test_the_shipped_prior_loads_and_knows_the_house():
    shipped = priors.load()
    assert {"kitchen", "outside", "greenhouse"} <= shipped.rooms
    assert {"fridge", "cupboard"} <= shipped.containers
    assert shipped.source["scienceworld"] and shipped.source["variations"]
    for task, indices in shipped.source["variations"].items():
        from llmdp.envs.scienceworld.games import BY_ID

        assert all(i in BY_ID[task].fold("train") for i in indices)
    places = {r: r for r in shipped.rooms}
    weights = shipped.weights("thermometer", places)
    assert max(weights, key=weights.get) == "kitchen"


def test_the_environment_serves_and_shows_the_prior():
    from llmdp.envs.scienceworld import ENVIRONMENT

    model = ENVIRONMENT.location_prior()
    assert model.class_of("thermometer_h1") == "thermometer"
    table = ENVIRONMENT.show_prior("thermometer", None, 5, None)
    assert table.row_count == 5


def test_counting_a_look(prior):
    room = parse_room(KITCHEN)
    visible, inside, instances = prior_fit.sightings(room)
    assert {"thermometer", "bowl", "red_apple", "counter", "air"} <= visible
    assert "agent" not in visible and "metal_pot" not in visible
    assert inside == {"cupboard": {"ceramic_cup", "metal_pot"},
                      "fridge": {"wood_cup", "orange_juice"}}
    assert instances == {"cupboard": 1, "fridge": 1}


def test_a_tour_visits_every_room_through_the_doors():
    said = []
    here = ["hallway"]

    def step(command: str) -> str:
        said.append(command)
        if command.startswith("teleport to "):
            here[0] = command.removeprefix("teleport to ")
            return f"You teleport to the {here[0]}."
        return ROOMS[here[0]]

    rooms = prior_fit.tour(step)
    assert [r.name for r in rooms] == ["hallway", "kitchen", "outside"]
    assert said.count("look around") == 3


def test_spread_and_the_fit_guards():
    assert prior_fit.spread(list(range(10)), 3) == [0, 4, 9]
    assert prior_fit.spread([1, 2], 5) == [1, 2]
    assert prior_fit.spread([1, 2], 0) == []
    with pytest.raises(ConfigError, match="refusing"):
        prior_fit.fit_prior("dev")
    with pytest.raises(ConfigError, match="drop --settings"):
        prior_fit.fit_prior("train", "easy")


def test_the_prior_sampler_draws_from_it(prior):
    import random

    from llmdp.sampling.prior import PriorSampler

    sampler = PriorSampler(prior)
    beliefs = {"thermometer_h1": frozenset({"kitchen", "outside", "hallway"}),
               "animal_h1": frozenset({"kitchen", "outside", "fridge"})}
    marginals = sampler.marginals(beliefs)
    assert max(marginals["thermometer_h1"], key=marginals["thermometer_h1"].get) == "kitchen"
    assert max(marginals["animal_h1"], key=marginals["animal_h1"].get) == "outside"
    worlds = sampler.sample(beliefs, 3, random.Random(0))
    assert len(worlds) == 3 and all(set(w) == set(beliefs) for w in worlds)
