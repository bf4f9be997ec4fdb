"""Tools for the project's own tests and docs, not for a run: nothing else in the package
imports this (import-linter's layers put it above the command line).

- ``reference.py``: docs/cli.md and docs/scenario-reference.md generated from the code
  (``python -m sumo_erss.devtools.reference DOCS_DIR`` writes them; tests/test_docs.py
  compares them with the pages).
"""
