"""Scenarios: frozen configs, the TOML loader with ``--set`` overrides, the bundled catalogue."""
