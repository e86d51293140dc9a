"""Can the direct policy learn to give?  Fine-tuning it under a reward that pays for a soft catch.

The committed direct policy (``models/direct_policy``) meets the object with its palm nearly at rest
(``metrics/dataset.json``: relative contact speed about 0.97 of the incoming), so the manifold
distilled from it has no soft catch to copy.  A scripted palm that moves with the object at
contact lowers the peak force by about a quarter (``studies/give_sweep.py``), so a give is
there to be found.  This study continues PPO from the committed policy (its weights, optimizer
state and observation statistics; the step count and the learning-rate schedule start again)
for ``steps`` more steps under a reward variant, keeps the checkpoint with the best validation
score on ``train.val_seed``'s throws (as the pipeline does) and runs it, and the committed policy,
on the studies' validation throws: success, peak force, and the relative contact speed over
the incoming one.  ``committed`` fine-tunes with the committed reward, so the extra steps alone
are measured too; ``soft_match_explore`` also resets the policy's exploration noise.
``scratch_soft_match`` trains a new policy from scratch under ``soft_match_explore``'s reward
instead (the pipeline's hyper-parameters and exploration), so what a fine-tune cannot show,
whether a run that discovers the catch under this reward discovers a give with it, is measured
for the steps given.  ``scratch_give_shaping`` trains from scratch under the committed reward
plus a study-only shaping term (:class:`GiveShaping`, a wrapper around the training env): before
first contact, while the object is within ``zone_m`` of the palm, each step pays ``weight`` times
the palm's speed along the object's direction of flight over ``speed_m_s`` (clipped to [0, 1]).
The committed reward pays that motion only after contact (``r_drag``, in the drag buffer) and
through the contact-speed term once at contact, although a palm must start moving about
0.1 s before contact to be moving with the object when it arrives.

Usage: ``python studies/direct_give.py VARIANT [steps [n_throws]]``; writes
``studies/results/direct_give_<VARIANT>.json`` and keeps the checkpoints and the fine-tuned
policy in ``checkpoints/direct_give_<VARIANT>/`` (git-ignored).  It chose nothing: the
pipeline trains its policy from scratch, and a reward change would be decided by a
full-budget run.
"""

from __future__ import annotations

import shutil
import sys
import time
from pathlib import Path

import gymnasium as gym
import harness
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from kinocatch.learn import envs as learn_envs
from kinocatch.learn.envs import (
    POLICY_FILE,
    VECNORM_FILE,
    behaviour_fingerprint,
    make_env,
    train_config_hash,
)
from kinocatch.learn.training import History, save_checkpoint, train
from kinocatch.methods.policy import PolicyMethod
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.world.reward import vector_norm

VARIANTS = {
    "committed": {},
    # the strongest variant of studies/reward_trials.py: the whole success bonus is paid for
    # softness (full at 20 N, none at 40 N), and three times the contact-speed term
    "all_bonus_soft_contact_speed": {
        "reward.success_impact_share": 1.0,
        "reward.gentle_force_n": [20.0, 40.0],
        "reward.weights.contact_speed": 6.0,
    },
    # that, ten times the stage-2 velocity matching, and more exploration (below)
    "soft_match_explore": {
        "reward.success_impact_share": 1.0,
        "reward.gentle_force_n": [20.0, 40.0],
        "reward.weights.contact_speed": 6.0,
        "reward.weights.vel": 5.0,
    },
}
# from scratch under soft_match_explore's reward: the pipeline's training budget's first
# steps, with no committed policy to start from (``scratch_<variant>``)
VARIANTS["scratch_soft_match"] = VARIANTS["soft_match_explore"]
# from scratch under the committed reward (which is soft_match_explore's) plus GiveShaping
VARIANTS["scratch_give_shaping"] = {}
SCRATCH = {"scratch_soft_match", "scratch_give_shaping"}
SHAPING = {"scratch_give_shaping": {"zone_m": 0.6, "weight": 2.0, "speed_m_s": 1.5}}
# the policy's log standard deviation reset to this at the start of fine-tuning (the committed
# policy explores with about train.log_std_init = -2 after training)
LOG_STD = {"soft_match_explore": -1.0}
KEYS = ("success_rate", "peak_contact_force_n", "rel_over_incoming_median", "floor_rate")


class GiveShaping(gym.Wrapper):
    """Adds a pre-contact give term to the training reward (study only, ground truth as the
    reward's other terms): before the first hand contact, with the object within ``zone_m`` of
    the palm, ``weight * clip(palm_vel . u / speed_m_s, 0, 1)`` per step, ``u`` the unit vector
    of the object's velocity."""

    def __init__(self, env: gym.Env, zone_m: float, weight: float, speed_m_s: float):
        super().__init__(env)
        self.zone_m, self.weight, self.speed = zone_m, weight, speed_m_s

    def step(self, action):
        obs, r, term, trunc, info = self.env.step(action)
        base = self.env.unwrapped
        if base.rec.first_contact_t is None:
            obj = base.object_state()
            palm, _ = base.palm_pose()
            speed = vector_norm(obj[3:])
            if speed > 1e-6 and vector_norm(obj[:3] - palm) < self.zone_m:
                along = float(base.palm_velocity() @ obj[3:]) / speed
                r += self.weight * min(1.0, max(0.0, along / self.speed))
        return obs, r, term, trunc, info


def shaped_envs(shaping: dict):
    """Make the training envs (``kinocatch.learn.envs.make_env``, looked up when each env is
    built, in this process and in forked workers) carry :class:`GiveShaping`."""
    plain = learn_envs.make_env

    def make_env_shaped(params, randomize=True, render_mode=None):
        return GiveShaping(plain(params, randomize, render_mode), **shaping)

    learn_envs.make_env = make_env_shaped


def seed_checkpoint(
    policy_dir: Path, ckpt_dir: Path, params, total: int, log_std: float | None = None
) -> None:
    """A checkpoint at step 0 in ``ckpt_dir`` holding the policy in ``policy_dir``, written
    for ``params`` and a budget of ``total`` steps, so that :func:`train` resumes from it;
    ``log_std`` resets the policy's exploration noise."""
    venv = VecNormalize.load(
        str(policy_dir / VECNORM_FILE), DummyVecEnv([lambda: make_env(params)])
    )
    model = PPO.load(policy_dir / POLICY_FILE, env=venv, device="cpu")
    model.num_timesteps = 0  # the schedule runs over the fine-tuning budget
    if log_std is not None:
        with torch.no_grad():
            model.policy.log_std.fill_(log_std)
    cfg_hash = train_config_hash(params) + f"-{total}"
    save_checkpoint(model, ckpt_dir, History(), cfg_hash, behaviour_fingerprint(params))
    venv.close()


def main(variant: str, steps: int = 300_000, n: int = 150) -> dict:
    torch.set_num_threads(1)
    overrides = VARIANTS[variant]
    p = load_params(
        profile="paper",
        overrides={
            **overrides,
            "compute.workers": 1,
            "train.eval_every": 50_000,
            "train.checkpoint_every": 50_000,
            "train.n_val_throws": harness.N_SELECT,
        },
    )
    seeds = harness.validation_seeds(n)
    committed = REPO_ROOT / "models" / "direct_policy"
    before = harness.run(p, PolicyMethod.load(committed, p), seeds, progress=False)
    # the fine-tuned policy is kept (git-ignored) for a longer run or a closer look
    ckpt = REPO_ROOT / "checkpoints" / f"direct_give_{variant}"
    out = ckpt / "policy_out"
    shutil.rmtree(ckpt, ignore_errors=True)
    if variant not in SCRATCH:
        seed_checkpoint(committed, ckpt, p, steps, LOG_STD.get(variant))
    if variant in SHAPING:
        shaped_envs(SHAPING[variant])
    t0 = time.perf_counter()
    hist, summary = train(p, ckpt, out, steps, progress=True, policy_method=PolicyMethod)
    wall = time.perf_counter() - t0
    after = harness.run(p, PolicyMethod.load(out, p), seeds, progress=False)
    res = {
        "variant": variant,
        "from_scratch": variant in SCRATCH,
        "overrides": overrides,
        "log_std_reset": LOG_STD.get(variant),
        "shaping": SHAPING.get(variant),
        "steps": steps,
        "n_throws": n,
        "seed": harness.VALIDATION_SEED,
        "committed_policy": before,
        "fine_tuned": after | {"best_step": int(hist.best_step), "wall_s": wall},
        "validation": hist.val,
        "learning_curve": [
            {k: r[k] for k in ("step", "success_rate", "peak_force_n", "ep_return")}
            for r in hist.train
        ],
    }
    harness.write_results(f"direct_give_{variant}", res, {})
    print(f"{variant}, {steps} steps, {n} validation throws")
    for name, r in (("committed policy", before), ("fine-tuned", after)):
        print(f"{name:<18}" + "  ".join(f"{k} {r[k]:.3f}" for k in KEYS))
    return res


if __name__ == "__main__":
    if len(sys.argv) < 2 or sys.argv[1] not in VARIANTS:
        sys.exit(f"usage: python studies/direct_give.py {{{'|'.join(VARIANTS)}}} [steps [n]]")
    main(sys.argv[1], *[int(a) for a in sys.argv[2:4]])
