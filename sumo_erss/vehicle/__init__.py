"""sumo_erss.vehicle"""
