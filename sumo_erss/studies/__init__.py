"""Studies: batches of runs in worker processes, and the performance benchmark."""
