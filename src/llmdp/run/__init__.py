"""Running evaluations: the resumable run loop, one episode, the executors that play many, the
result records and the run folder they are written to (`run_folder.RunFolder`, the one reader
and writer of a run folder's files), which games a limited run plays, failures and fail-fast,
progress, provenance, summary.json and seed sweeps. A run ends by printing its tables, so the
loop calls `llmdp.report`; the reporting side reads what this package wrote only through
`RunFolder` and `records`.
"""
