"""sumo_erss.road"""
