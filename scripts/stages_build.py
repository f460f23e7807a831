"""Learn data/stages.json, step 2 of 2: the stage successions in the TRAIN looks recorded by
scripts/stages_learn.py. Each printed entry is followed over time by its place in the list: an
animal's stage word is its name without the lineage's species words (the words most of its
names share); a pot's plant prints "X seed" or "X tree in the S stage"."""

import json
import re
from collections import Counter
from pathlib import Path

RAW = Path("/tmp/stg/learn_raw.json")
OUT = Path("src/llmdp/envs/scienceworld/data/stages.json")
STAGE = re.compile(r"(.+?) in the ([\w -]+?) stage")
TIMING_HOW = (
    "8-1 train vars 0-5: `look at <animal>` and wait1 alternated after walking outside: the "
    "first stage changed between 9.5 and 11 units after game start, each later stage lasted "
    "10-10.5 units (14 commands of look at + wait1); var 3 from game start: `wait` + `look at` "
    "alternated changed the stage every 2 pairs (wait ~ 4.5 wait1); the notes' pure wait1 run: "
    "10 wait1 per stage")
SOURCE_HOW = (
    "teleport to outside, then 40 times `look around` + `wait1`; each printed entry followed "
    "over time by its place in the list: an animal's name changes (a turtle egg -> a hatchling "
    "turtle), its stage word is the name without the lineage's species words; a pot's plant "
    "prints 'X seed' or 'X tree in the S stage'. animal_first: the stages printed at game start "
    "in 8-1 that never followed another stage. 8-1 animals were outside on every train "
    "variation.")


def _article(s: str) -> str:
    return re.sub(r"^(a|an|the) ", "", s)


def _lines(text: str) -> list[str]:
    return [row.strip() for row in text.split("You also see")[0].split("\n")[1:] if row.strip()]


def _pot_stages(seq: list[str]) -> list[str]:
    out: list[str] = []
    for entry in seq:
        inner = entry.split("(containing ", 1)[1]
        match = STAGE.search(inner)
        stage = match[2] if match else ("seed" if re.match(r"a \w+ seed", inner) else None)
        if stage and (not out or out[-1] != stage):
            out.append(stage)
    return out


def _animal_stages(names: list[str]) -> list[str]:
    words = Counter(w for n in names for w in set(n.split()))
    top = max(words.values())
    species = {w for w, c in words.items() if c == top}
    return [(" ".join(w for w in n.split() if w not in species) or n) for n in names]


def main() -> None:
    runs = json.loads(RAW.read_text())
    pairs, firsts, plant_pairs, lineages = set(), set(), set(), []
    for run in runs:
        rows = [_lines(t) for t in run["looks"]]
        for i in range(len(rows[0])):
            seq: list[str] = []
            for row in rows:
                if not seq or seq[-1] != row[i]:
                    seq.append(row[i])
            if "flower pot" in rows[0][i]:
                stages = _pot_stages(seq)
                plant_pairs.update(zip(stages, stages[1:], strict=False))
                if len(stages) > 1:
                    lineages.append([run["task"], run["var"], "pot", stages])
                continue
            names = [_article(e) for e in seq]
            if len(names) < 2 or any("(" in n or "substance" in n for n in names):
                continue
            stages = _animal_stages(names)
            lineages.append([run["task"], run["var"], names])
            pairs.update(zip(stages, stages[1:], strict=False))
            if run["task"] == "identify-life-stages-1":
                firsts.add(stages[0])
    seconds = {b for _, b in pairs}
    data = {
        "format": "llmdp-scienceworld-stages-knowledge",
        "animal_next": sorted(map(list, pairs)),
        "animal_first": sorted(firsts - seconds),
        "not_goal_stages": ["dead"],
        "plant_stages": ["seed", "seedling", "adult", "reproducing"],
        "plant_next": sorted(map(list, plant_pairs)),
        "rooms": {"8-1": "outside"},
        "timing": {
            "units": {"wait": 4.5, "wait1": 1.0, "look at": 0.5, "look around": 0.0,
                      "inventory": 0.0, "refused": 0.0, "other": 1.0},
            "first_stage_min": 9.5, "stage_min": 9.5, "first_probe_max": 6.0, "gap_max": 7.0,
            "how": TIMING_HOW},
        "source": {"tasks": {"identify-life-stages-1": "train variations 0-5",
                             "identify-life-stages-2": "train variations 0-3"},
                   "how": SOURCE_HOW, "lineages": lineages, "date": "2026-12-21"},
    }
    OUT.write_text(json.dumps(data, indent=1))


if __name__ == "__main__":
    main()
