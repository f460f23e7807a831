"""The task reader on every recorded task sentence (fixtures/tasks.jsonl: four variations of
each of the 30 tasks, recorded by fixtures/record_tasks.py)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld import ENVIRONMENT
from llmdp.envs.scienceworld.games import TASK_TYPES, parse_name
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.errors import TaskParseError

ROWS = [json.loads(line) for line in
        (Path(__file__).parent / "fixtures" / "tasks.jsonl").read_text().splitlines()]
SENTENCE = {row["game"]: row["task"] for row in ROWS}


def test_the_fixture_covers_every_task() -> None:
    assert {parse_name(row["game"]).task.id for row in ROWS} == set(TASK_TYPES)


@pytest.mark.parametrize("row", ROWS, ids=lambda row: row["game"])
def test_every_sentence_reads_as_its_own_task(row: dict) -> None:
    spec = read_task(row["task"])
    assert spec.task_id == parse_name(row["game"]).task.id
    assert all(value and "  " not in value for value in spec.slots.values())
    assert ENVIRONMENT.task_type_of(row["task"]) == spec.task_id


@pytest.mark.parametrize(("game", "slots"), [
    ("1-1-boil/var-14", {"substance": "ice cream"}),
    ("2-1-use-thermometer/var-0", {"thing": "unknown substance B", "room": "living room",
                                   "threshold": "100.0", "above": "red", "below": "green",
                                   "box_room": "bathroom"}),
    ("2-2-measure-melting-point-known-substance/var-0", {
        "substance": "chocolate", "room": "kitchen", "threshold": "-10.0", "above": "blue",
        "below": "orange", "box_room": "kitchen"}),
    ("2-3-measure-melting-point-unknown-substance/var-1", {
        "substance": "liquid unknown substance J", "room": "kitchen", "threshold": "-10.0",
        "above": "yellow", "below": "purple", "box_room": "kitchen"}),
    ("3-2-power-component-renewable-vs-nonrenewable-energy/var-15", {
        "device": "electric motor", "source": "nonrenewable"}),
    ("3-3-test-conductivity/var-1", {"thing": "aluminum foil", "room": "workshop",
                                     "conductive": "green", "nonconductive": "blue"}),
    ("4-1-find-living-thing/var-225", {"box": "orange", "box_room": "living room"}),
    ("5-1-grow-plant/var-93", {"plant": "orange", "room": "bathroom"}),
    ("5-2-grow-fruit/var-62", {"fruit": "cherry", "room": "living room"}),
    ("6-3-chemistry-mix-paint-tertiary-color/var-18", {"paint": "yellow-orange",
                                                       "named_final": "orange"}),
    ("8-1-identify-life-stages-1/var-1", {"stages": "3", "animal": "wolf"}),
    ("9-3-inclined-plane-friction-unnamed-surfaces/var-1", {
        "plane_a": "unknown material C", "plane_b": "unknown material H", "which": "least"}),
    ("10-2-mendelian-genetics-unknown-plant/var-1", {
        "trait": "blue seed color", "plant": "unknown E", "dominant": "green",
        "recessive": "blue"}),
])
def test_the_slots_of_a_template(game: str, slots: dict) -> None:
    assert read_task(SENTENCE[game]).slots == slots


def test_the_task_command_reads_too_and_other_text_is_one_error() -> None:
    sentence = SENTENCE["4-3-find-plant/var-0"]
    assert read_task(f"Task description:\n{sentence}").task_id == "4-3"
    for text in ("", "You move to the kitchen.", "Your task is to " * 1000):
        with pytest.raises(TaskParseError, match="no ScienceWorld task template"):
            read_task(text)
    assert ENVIRONMENT.task_type_of("hello") == ""
