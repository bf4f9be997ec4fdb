"""Pure numpy safety math in SI units: RSS Lemmas 1-2 and eRSS Definitions 1-5. No SUMO."""
