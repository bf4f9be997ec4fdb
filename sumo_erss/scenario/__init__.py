"""sumo_erss.scenario"""
