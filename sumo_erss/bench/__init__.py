"""``sumo-erss bench``: the performance ratios of docs/performance.md (``run.run_bench``)."""
