"""Read ScienceWorld's task sentences: which of the 30 tasks it is, and the slots its template
fills (the substance, the boxes, the threshold, the rooms, ...). The offline language module's
first half; only the printed sentence is read (`tests/envs/scienceworld/fixtures/tasks.jsonl`
holds four real ones per task).

The templates are the game's own wording. Known quirk: 6-3's sentence names the secondary
colour as the final paint, while the game wants the tertiary one focused (``paint`` is the
tertiary colour, ``named_final`` what the sentence says).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from llmdp.errors import TaskParseError

_NUM = r"-?\d+(?:\.\d+)?"
_BOX = r"(?P<{}>[\w -]+?) box"
_TEMPLATES: tuple[tuple[str, str], ...] = (
    ("1-1", r"Your task is to boil (?P<substance>.+?)\. For compounds without a boiling point"),
    ("1-2", r"Your task is to melt (?P<substance>.+?)\. First, focus on the substance\."),
    ("1-3", r"Your task is to freeze (?P<substance>.+?)\. First, focus on the substance\."),
    ("1-4", r"Your task is to change the state of matter of (?P<substance>.+?)\. First, focus "
            r"on the substance\."),
    ("2-1", r"Your task is to measure the temperature of (?P<thing>.+?), which is located "
            r"around the (?P<room>.+?)\. First, focus on the thermometer\. .*? temperature is "
            rf"above (?P<threshold>{_NUM}) degrees celsius, place it in the {_BOX.format('above')}"
            rf"\. .*? below {_NUM} degrees celsius, place it in the {_BOX.format('below')}\. "
            r"The boxes are located around the (?P<box_room>.+?)\.$"),
    ("2-3", r"Your task is to measure the melting point of (?P<substance>(?:solid|liquid|gas) "
            r"unknown substance \w+), which is located around the (?P<room>.+?)\. .*? is above "
            rf"(?P<threshold>{_NUM}) degrees celsius, focus on the {_BOX.format('above')}\. .*? "
            rf"below {_NUM} degrees celsius, focus on the {_BOX.format('below')}\. The boxes are "
            r"located around the (?P<box_room>.+?)\.$"),
    ("2-2", r"Your task is to measure the melting point of (?P<substance>.+?), which is located "
            rf"around the (?P<room>.+?)\. .*? is above (?P<threshold>{_NUM}) degrees celsius, "
            rf"focus on the {_BOX.format('above')}\. .*? below {_NUM} degrees celsius, focus on "
            rf"the {_BOX.format('below')}\. The boxes are located around the (?P<box_room>.+?)\.$"),
    ("3-2", r"Your task is to turn on the (?P<device>.+?) by powering it using a "
            r"(?P<source>renewable|nonrenewable) power source\."),
    ("3-1", r"Your task is to turn on the (?P<device>.+?)\. First, focus on the (?P=device)\."),
    ("3-4", r"Your task is to determine if (?P<thing>unknown substance \w+) is electrically "
            r"conductive\. The (?P=thing) is located around the (?P<room>.+?)\. .*?If it is "
            rf"electrically conductive, place it in the {_BOX.format('conductive')}\. If it is "
            rf"electrically nonconductive, place it in the {_BOX.format('nonconductive')}\."),
    ("3-3", r"Your task is to determine if (?P<thing>.+?) is electrically conductive\. The "
            r"(?P=thing) is located around the (?P<room>.+?)\. .*?If it is electrically "
            rf"conductive, place it in the {_BOX.format('conductive')}\. If it is electrically "
            rf"nonconductive, place it in the {_BOX.format('nonconductive')}\."),
    ("4-1", r"Your task is to find a\(n\) living thing\. .*? move it to the "
            rf"{_BOX.format('box')} in the (?P<box_room>.+?)\.$"),
    ("4-2", r"Your task is to find a\(n\) non-living thing\. .*? move it to the "
            rf"{_BOX.format('box')} in the (?P<box_room>.+?)\.$"),
    ("4-3", r"Your task is to find a\(n\) plant\. .*? move it to the "
            rf"{_BOX.format('box')} in the (?P<box_room>.+?)\.$"),
    ("4-4", r"Your task is to find a\(n\) animal\. .*? move it to the "
            rf"{_BOX.format('box')} in the (?P<box_room>.+?)\.$"),
    ("5-1", r"Your task is to grow an? (?P<plant>.+?) plant from seed\. Seeds can be found in "
            r"the (?P<room>.+?)\."),
    ("5-2", r"Your task is to grow an? (?P<fruit>.+?)\. This will require growing several "
            r"plants.*? Seeds can be found in the (?P<room>.+?)\."),
    ("6-1", r"Your task is to use chemistry to create the substance '(?P<substance>.+?)'\. A "
            r"recipe and some of the ingredients might be found near the (?P<room>.+?)\."),
    ("6-3", r"Your task is to use chemistry to create (?P<paint>[\w-]+-[\w-]+) paint\. When you "
            r"are part-way done.*? focus on the (?P<named_final>[\w-]+) paint\.$"),
    ("6-2", r"Your task is to use chemistry to create (?P<paint>[\w-]+) paint\. When you are "
            r"done"),
    ("7-3", r"Your task is to find the animal with the longest life span, then the shortest "
            r"life span\. .*?The animals are in the '(?P<room>.+?)' location\."),
    ("7-1", r"Your task is to find the animal with the longest life span\. +The animals are in "
            r"the '(?P<room>.+?)' location\."),
    ("7-2", r"Your task is to find the animal with the shortest life span\. +The animals are in "
            r"the '(?P<room>.+?)' location\."),
    ("8-1", r"Your task is to focus on the (?P<stages>\d+) life stages of the (?P<animal>.+?), "
            r"starting from earliest to latest\.$"),
    ("8-2", r"Your task is to focus on the life stages of the (?P<plant>.+?) plant, starting "
            r"from earliest to latest\. The plants are located (?P<room>.+?)\.$"),
    ("9-1", r"Your task is to determine which of the two inclined planes \((?P<plane_a>.+?), "
            r"(?P<plane_b>.+?)\) has the (?P<which>steepest|shallowest) angle\."),
    ("9-3", r"Your task is to determine which of the two inclined planes \((?P<plane_a>unknown "
            r"material \w+), (?P<plane_b>unknown material \w+)\) has the (?P<which>most|least) "
            r"friction\."),
    ("9-2", r"Your task is to determine which of the two inclined planes \((?P<plane_a>.+?), "
            r"(?P<plane_b>.+?)\) has the (?P<which>most|least) friction\."),
    ("10-2", r"Your task is to determine whether (?P<trait>.+?) is a dominant or recessive "
             r"trait in the (?P<plant>unknown \w+) plant\. If the trait is dominant, focus on "
             rf"the {_BOX.format('dominant')}\. If the trait is recessive, focus on the "
             rf"{_BOX.format('recessive')}\.$"),
    ("10-1", r"Your task is to determine whether (?P<trait>.+?) is a dominant or recessive "
             r"trait in the (?P<plant>.+?) plant\. If the trait is dominant, focus on the "
             rf"{_BOX.format('dominant')}\. If the trait is recessive, focus on the "
             rf"{_BOX.format('recessive')}\.$"),
)
_COMPILED = tuple((task_id, re.compile(pattern, re.S)) for task_id, pattern in _TEMPLATES)
MAX_TASK_TEXT = 4000  # the longest task sentence is about 500 characters


@dataclass(frozen=True)
class TaskSpec:
    """A task sentence read: its task id and the slots of its template."""

    task_id: str
    slots: dict[str, str] = field(default_factory=dict)


def read_task(sentence: str) -> TaskSpec:
    """The task a sentence states; `TaskParseError` naming the problem if none fits."""
    text = " ".join(str(sentence)[:MAX_TASK_TEXT].split())
    if text.startswith("Task description:"):
        text = text[len("Task description:"):].strip()
    for task_id, pattern in _COMPILED:
        match = pattern.search(text)
        if match:
            return TaskSpec(task_id, {k: v.strip() for k, v in match.groupdict().items()
                                      if v is not None})
    raise TaskParseError(f"no ScienceWorld task template fits {text[:120]!r}: is it a "
                         "ScienceWorld task sentence?")
