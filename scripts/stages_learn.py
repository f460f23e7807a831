"""Learn data/stages.json (the stages family) from TRAIN variations, step 1 of 2: record what
`look around` prints outside over time (teleport outside, then 40 x `look around` + `wait1`).

Run: PYTHONPATH=src python scripts/stages_learn.py; then scripts/stages_build.py.
"""

import json
from pathlib import Path

from llmdp.envs.scienceworld import jvm

RAW = Path("/tmp/stg/learn_raw.json")
TRAIN = [("identify-life-stages-1", v) for v in range(6)] + \
    [("identify-life-stages-2", v) for v in range(4)]


def main() -> None:
    sim = jvm.shared()
    runs = []
    for task, var in TRAIN:
        sim.load(task, var, "teleportAction", False)
        sim.call("step", "teleport to outside")
        desc = sim.call("getTaskDescription")
        looks = []
        for _ in range(40):
            looks.append(str(sim.call("step", "look around")))
            sim.call("step", "wait1")
        runs.append({"task": task, "var": var, "desc": desc, "looks": looks})
        print(task, var, flush=True)
    RAW.parent.mkdir(parents=True, exist_ok=True)
    RAW.write_text(json.dumps(runs))


if __name__ == "__main__":
    main()
