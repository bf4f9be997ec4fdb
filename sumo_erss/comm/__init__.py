"""sumo_erss.comm"""
