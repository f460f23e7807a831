"""Learn data/mix.json's recipes (the mix family) from the game's answers on TRAIN variations:
6-1 vars 0-15 (teleport to the task's room, `read recipe`), 6-3 var 0 (pour two primaries in the
jug, `mix jug`; then one more primary from the large cupboard, `mix jug`, `look at jug`).
Prints what the game answered and checks it against the shipped file (exit 1 if they differ).

Run: PYTHONPATH=src python scripts/mix_learn.py
"""

import itertools
import json
import re
import sys
from pathlib import Path

from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.tasks import read_task

DATA = Path(__file__).parents[1] / "src/llmdp/envs/scienceworld/data/mix.json"
PRIMARIES = ("red", "blue", "yellow")
_RECIPE = re.compile(r"To make (?P<made>.+?), you need to mix (?P<parts>.+?)\.")
_MADE = re.compile(r"mix to produce (?:an? )?(?P<made>.+?)\.")
_HOLDS = re.compile(r"a jug \(containing (?P<made>.+?)\)")


def recipes_6_1(sim) -> dict[str, list[str]]:
    out = {}
    for var in range(16):
        sim.load("chemistry-mix", var, "teleportAction", False)
        room = read_task(sim.call("getTaskDescription")).slots["room"]
        sim.call("step", f"teleport to {room}")
        read = _RECIPE.search(str(sim.call("step", "read recipe")))
        out[read["made"]] = [p.strip() for p in read["parts"].split(",")]
        print("6-1", var, read["made"], out[read["made"]], flush=True)
    return out


def _fresh(sim) -> None:
    sim.load("chemistry-mix-paint-tertiary-color", 0, "teleportAction", False)
    sim.call("step", "teleport to art studio")
    sim.call("step", "open large cupboard")


def _pour(sim, colour: str, where: str = "in art studio") -> None:
    sim.call("step", f"pour cup containing {colour} paint {where} in jug")


def paints(sim) -> tuple[dict[str, list[str]], dict[str, str]]:
    """Secondaries from two primaries, tertiaries from a secondary and a primary (the name a
    look shows; the mix answer's name where it differs)."""
    recipes, printed_as = {}, {}
    for a, b in itertools.combinations(PRIMARIES, 2):
        for c in PRIMARIES:
            _fresh(sim)
            _pour(sim, a)
            _pour(sim, b)
            secondary = _MADE.search(str(sim.call("step", "mix jug")))["made"]
            recipes.setdefault(secondary, [f"{b} paint", f"{a} paint"])
            _pour(sim, c, "in large cupboard")
            said = _MADE.search(str(sim.call("step", "mix jug")))["made"]
            shown = _HOLDS.search(str(sim.call("step", "look at jug")))["made"]
            print("6-3 var 0", a, b, "->", secondary, "+", c, "->", said, "/", shown, flush=True)
            if shown != "brown paint":
                recipes[shown] = [secondary, f"{c} paint"]
            if said != shown:
                printed_as[said] = shown
    return recipes, printed_as


def main() -> int:
    sim = jvm.shared()
    learned = recipes_6_1(sim)
    paint_recipes, printed_as = paints(sim)
    learned.update(paint_recipes)
    shipped = json.loads(DATA.read_text())
    same = {k: sorted(v) for k, v in learned.items()} == \
        {k: sorted(v) for k, v in shipped["recipes"].items()} and \
        printed_as == shipped["printed_as"]
    print("matches data/mix.json" if same else "DIFFERS from data/mix.json")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
