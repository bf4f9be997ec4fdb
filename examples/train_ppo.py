"""Train a small PPO policy on ``sumo_erss/Merge-v0`` behind the eRSS shield
(docs/gym.md, "Example"). Needs the ``rl`` extra: ``pip install 'sumo-erss[rl]'``.

    python examples/train_ppo.py --timesteps 20000 --scenario merge-dense

Meta actions at 1 Hz, normalised observations, two environments in their own processes
(libsumo runs one SUMO per process). The policy is saved to ``--out``; the script then
drives one episode with it and prints the return, the shield's interventions and the
ego-responsible time (``info["cost"]``).
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence

import sumo_erss.envs


def parse(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="merge-dense", help="a bundled scenario or a TOML")
    p.add_argument("--timesteps", type=int, default=20_000, help="environment steps to train")
    p.add_argument("--envs", type=int, default=2, help="environments, one process each")
    p.add_argument("--shield", default="erss", choices=("erss", "none"))
    p.add_argument("--out", default="out/ppo_merge", help="where the policy is saved")
    return p.parse_args(argv)


def main(argv: Sequence[str] | None = None) -> float:
    args = parse(argv)
    import gymnasium as gym
    from stable_baselines3 import PPO
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    kwargs = {
        "scenario": args.scenario,
        "action": "meta",
        "shield": args.shield,
        "policy_period_s": 1.0,
        "normalize": True,
    }
    vec = make_vec_env(
        sumo_erss.envs.ENV_ID, n_envs=args.envs, env_kwargs=kwargs, vec_env_cls=SubprocVecEnv
    )
    model = PPO("MultiInputPolicy", vec, n_steps=max(8, min(256, args.timesteps)), verbose=0)
    model.learn(total_timesteps=args.timesteps)
    model.save(args.out)
    vec.close()

    env = gym.make(sumo_erss.envs.ENV_ID, **kwargs)
    obs, _ = env.reset(seed=1)
    total, interventions, cost = 0.0, 0, 0.0
    while True:
        action, _ = model.predict(obs, deterministic=True)
        obs, reward, terminated, truncated, info = env.step(int(action))
        total += float(reward)
        interventions += int(info["shield"]["intervened"])
        cost += info["cost"]
        if terminated or truncated:
            break
    env.close()
    print(
        f"return {total:.2f}, shield interventions {interventions}, ego-responsible "
        f"{cost:.1f} s, {info['status']}: {info['reason']}"
    )
    return total


if __name__ == "__main__":
    main()
