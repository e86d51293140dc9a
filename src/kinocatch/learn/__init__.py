"""Learning to catch: the policy's action interfaces and PPO training (stable-baselines3)."""
