"""The task families of the ScienceWorld agent (`base.Family`), in the order their parts join
the domain."""

from __future__ import annotations

from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.find import FAMILY as FIND
from llmdp.envs.scienceworld.families.grow import FAMILY as GROW

FAMILIES: tuple[Family, ...] = (FIND, GROW)
