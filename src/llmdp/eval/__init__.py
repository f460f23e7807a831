"""Running evaluations: result records, the resumable runner, tables and reports."""
