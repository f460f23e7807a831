"""PDDL values, printers, the ALFWorld domain, the goal parser and a plan simulator."""
