"""KPIs computed from a finished run's history, and their export."""
