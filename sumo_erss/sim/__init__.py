"""sumo_erss.sim"""
