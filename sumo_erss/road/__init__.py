"""Road geometry: Frenet reference lines and merge-zone discovery in SUMO networks."""
