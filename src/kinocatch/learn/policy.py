"""The trained policy on disk: :func:`save_policy` writes it atomically, :func:`load_policy`
reads it back with a clear error for a missing, mismatched or broken folder.  The policy as a
catching method is :class:`kinocatch.methods.policy.PolicyMethod`.
"""

from __future__ import annotations

import json
import pickle
from pathlib import Path

from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from kinocatch.io import atomic_dir, write_json
from kinocatch.learn.envs import CONFIG_FILE, POLICY_FILE, VECNORM_FILE, train_config_hash
from kinocatch.params import Params


def save_policy(model: PPO, venv: VecNormalize, out_dir: Path, params: Params) -> None:
    """Policy + VecNormalize statistics + a small config, written atomically."""
    cfg = {
        "format_version": 1,
        "action_mode": params.train.action_mode,
        "num_timesteps": int(model.num_timesteps),
        "config_hash": train_config_hash(params),
    }
    with atomic_dir(out_dir) as tmp:
        model.save(tmp / POLICY_FILE)
        venv.save(str(tmp / VECNORM_FILE))
        write_json(tmp / CONFIG_FILE, cfg)


def load_policy(policy_dir: str | Path, params: Params) -> tuple[PPO, VecNormalize]:
    """The PPO model and its VecNormalize statistics saved in ``policy_dir``.

    Raises ``FileNotFoundError`` for a missing file and ``ValueError`` for a policy of another
    action mode than ``params.train.action_mode`` or files that do not load.
    """
    d = Path(policy_dir)
    for f in (POLICY_FILE, VECNORM_FILE, CONFIG_FILE):
        if not (d / f).is_file():
            raise FileNotFoundError(f"policy folder {d} lacks {f}; run the train_rl stage")
    cfg = json.loads((d / CONFIG_FILE).read_text())
    if cfg.get("action_mode") != params.train.action_mode:
        raise ValueError(
            f"policy in {d} uses action mode {cfg.get('action_mode')!r}, params say "
            f"{params.train.action_mode!r}"
        )
    try:
        model = PPO.load(d / POLICY_FILE, device="cpu")
        with open(d / VECNORM_FILE, "rb") as fh:
            vecnorm = pickle.load(fh)
    except Exception as err:  # truncated/corrupted files
        raise ValueError(f"cannot load the policy in {d}: {err}") from err
    return model, vecnorm
