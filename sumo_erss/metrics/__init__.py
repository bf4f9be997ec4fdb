"""sumo_erss.metrics"""
