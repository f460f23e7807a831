"""PDDL for any domain: immutable values, printers, a reader, the goal validator, a simulator."""
