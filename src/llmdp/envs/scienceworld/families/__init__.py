"""The task families of the ScienceWorld agent (`base.Family`), in the order their parts join
the domain (`tap`: the sinks' water, shared by the families whose tasks need it; after heat,
so the merged domain lists the schemas in the order they had when heat declared ``fill``)."""

from __future__ import annotations

from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.circuit import FAMILY as CIRCUIT
from llmdp.envs.scienceworld.families.find import FAMILY as FIND
from llmdp.envs.scienceworld.families.genetics import FAMILY as GENETICS
from llmdp.envs.scienceworld.families.grow import FAMILY as GROW
from llmdp.envs.scienceworld.families.heat import FAMILY as HEAT
from llmdp.envs.scienceworld.families.incline import FAMILY as INCLINE
from llmdp.envs.scienceworld.families.lifespan import FAMILY as LIFESPAN
from llmdp.envs.scienceworld.families.mix import FAMILY as MIX
from llmdp.envs.scienceworld.families.stages import FAMILY as STAGES
from llmdp.envs.scienceworld.families.tap import FAMILY as TAP
from llmdp.envs.scienceworld.families.thermo import FAMILY as THERMO

FAMILIES: tuple[Family, ...] = (FIND, HEAT, TAP, THERMO, CIRCUIT, GROW, STAGES, LIFESPAN,
                                INCLINE, GENETICS, MIX)
