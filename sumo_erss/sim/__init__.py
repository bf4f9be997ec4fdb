"""Co-simulation with SUMO: the backend (the only libsumo/traci importer), the loop, monitors."""
