"""Speed benchmarks behind ``llmdp bench``: planner paths (`planner`), env vs agent (`eval`)."""
