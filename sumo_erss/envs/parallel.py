"""A PettingZoo ``ParallelEnv`` of the merge: every automated vehicle an agent.

Until the scenario has an automated fleet (the automation issue), the one automated
vehicle is the ego, so the environment has one agent, named by the ego's id; its
observation, action, reward and info are :class:`~.merge_env.MergeEnv`'s
(docs/gym.md, "Many agents").
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from sumo_erss.envs.merge_env import MergeEnv


class MergeParallelEnv(ParallelEnv[str, dict[str, np.ndarray], Any]):  # type: ignore[misc]
    """The merge for PettingZoo (one agent: the ego)."""

    metadata = {"name": "sumo_erss_merge_v0", "render_modes": ["rgb_array"]}  # noqa: RUF012

    def __init__(self, **kwargs: Any) -> None:
        self.env = MergeEnv(**kwargs)
        self.render_mode = self.env.render_mode
        self.possible_agents = [self.env.scenario.ego.id]
        self.agents: list[str] = []

    def observation_space(self, agent: str) -> spaces.Space[Any]:
        self._known(agent)
        return self.env.observation_space

    def action_space(self, agent: str) -> spaces.Space[Any]:
        self._known(agent)
        return self.env.action_space

    def _known(self, agent: str) -> None:
        if agent not in self.possible_agents:
            raise ValueError(f"MergeParallelEnv: no agent {agent!r}, only {self.possible_agents}")

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, dict[str, np.ndarray]], dict[str, dict[str, Any]]]:
        obs, info = self.env.reset(seed=seed, options=options)
        self.agents = list(self.possible_agents)
        ego = self.agents[0]
        return {ego: obs}, {ego: info}

    def step(
        self, actions: dict[str, Any]
    ) -> tuple[
        dict[str, dict[str, np.ndarray]],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        if not self.agents:
            raise RuntimeError("MergeParallelEnv.step: call reset() first (the episode has ended)")
        ego = self.agents[0]
        if set(actions) != {ego}:
            raise ValueError(
                f"MergeParallelEnv.step: actions must be for {[ego]}, got {sorted(actions)}"
            )
        obs, reward, terminated, truncated, info = self.env.step(actions[ego])
        if terminated or truncated:
            self.agents = []
        return {ego: obs}, {ego: reward}, {ego: terminated}, {ego: truncated}, {ego: info}

    def render(self) -> np.ndarray | None:
        return self.env.render()

    def close(self) -> None:
        self.env.close()
