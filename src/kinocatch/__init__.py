"""kinocatch: impact-aware compliant catching via a learned kinodynamic trajectory manifold."""

import gymnasium as gym

ENV_ID = "kinocatch/Catch-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="kinocatch.world.env:CatchEnv")

__all__ = ["ENV_ID"]
