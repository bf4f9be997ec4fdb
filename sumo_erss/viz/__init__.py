"""Figures (matplotlib, the optional ``viz`` extra). The core never imports this package."""
