"""sumo_erss.viz"""
