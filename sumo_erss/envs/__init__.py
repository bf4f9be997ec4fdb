"""Gymnasium and PettingZoo environments on the project's ramps (docs/gym.md); needs the
``gym`` extra (``pip install sumo-erss[gym]``).

Importing this package registers ``sumo_erss/Merge-v0`` with Gymnasium; Gymnasium
releases before 1.0 also load it from the package's ``gymnasium.envs`` entry point.
"""

from __future__ import annotations

import gymnasium

from sumo_erss.envs.merge_env import MergeEnv

ENV_ID = "sumo_erss/Merge-v0"

__all__ = ["ENV_ID", "MergeEnv", "register_envs"]


def register_envs() -> None:
    """Register ``sumo_erss/Merge-v0`` (again: a no-op when it is registered)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="sumo_erss.envs.merge_env:MergeEnv")


register_envs()
