"""sumo_erss.study"""
