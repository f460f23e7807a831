"""Reporting runs: a run folder read back as figures (success rate, steps, tokens and costs per
task type and overall), row labels, the tables on a terminal or in Markdown/CSV (and their
compact layout for narrow output) and the self-contained HTML report with its templates. It
reads run folders only through `llmdp.run.run_folder.RunFolder`, so a damaged or hostile one is
refused in one place, and it writes nothing but its own outputs.
"""
