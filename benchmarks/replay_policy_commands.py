"""Where does `ours` lose the policy's catches?  A chain of open-loop replays.

Runs the RL policy on validation throws (their own seed, never the test throws) and records the
joint-target reference it commanded at every control step (``dataset.CommandRecorder``, as the
build_dataset stage does).  The same throws (same seeds, so the same randomization draws) are
then run open loop by the compliant controller from launch, each time with a reference one step
further from the policy's own:

1. ``replay_stiff`` / ``replay_compliant``: the recorded commands themselves (controller stiff /
   with its stiffness schedule);
2. ``replay_grid``: the recorded commands resampled onto the dataset's H-point grid (what the
   manifold is trained on);
3. ``replay_reconstruction``: that grid trajectory encoded and decoded by the manifold,
   G(E(xi, c), c), projected onto the limits as the synthesis API does;
4. ``replay_generated``: the manifold's synthesis from the true launch state, G(M(c), c).

(``ours`` itself, planned from the launch-state estimate, is in Table I and in
``estimate_vs_true_state.py``.)  The hand closes by the controller's own rule throughout.  Also
reports how far the commanded joint target strays from the recorded one in step 1 while the
recorded episode lasts.  Usage: ``python benchmarks/replay_policy_commands.py [n_throws]``;
writes ``benchmarks/results/replay_policy_commands.json``.  Uses the committed paper-profile
artifacts.
"""

from __future__ import annotations

import sys

import numpy as np
import torch
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.manifold import dataset as kd
from kinocatch.manifold.model import ManifoldModel
from kinocatch.manifold.synthesis import Synthesizer
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.control import CompliantController

SEED = VALIDATION_SEED


class ReplayMethod:
    """Runs episode k with the fixed timed reference ``refs[k] = (times, q, qd, t_c)``."""

    def __init__(self, name: str, params, refs: list[tuple], stiff: bool, make_env):
        self.name, self.params, self.refs, self.stiff = name, params, refs, stiff
        self._make_env = make_env
        self.k, self.dev, self.t_end = -1, [], 0.0
        self.plan_ms: list[float] = []

    def make_env(self, params, randomize=True, render_mode=None):
        return self._make_env(params, randomize, render_mode)

    def reset(self, env, obs, info):
        self.k += 1
        times, q, qd, t_c = self.refs[self.k]
        self.ctrl = CompliantController(self.params.control, stiff=self.stiff)
        self.ctrl.reset(env.unwrapped, times, q, qd, t_c=t_c)
        self.t_end = times[-1]

    def step(self, env, obs):
        base = env.unwrapped
        out = self.ctrl.step(base, obs[:6])
        if base.command_time <= self.t_end:
            q_ref, _ = self.ctrl.reference_at(base.command_time)
            self.dev.append(float(np.abs(base.q_target - q_ref).max()))
        return out


def main(n: int = 100) -> dict:
    torch.set_num_threads(1)
    p = load_params(profile="paper")
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    seeds = episode_seeds(n, SEED)
    policy = build_methods(p, REPO_ROOT, ds, ["baseline"])["baseline"]
    rec = kd.CommandRecorder(policy)
    df = run_episodes(p, rec, seeds, desc="policy (recording)")
    model = ManifoldModel.load(REPO_ROOT / "models" / "manifold" / "ours")
    synth = Synthesizer(model, p.manifold.ood_threshold)

    steps = ("recorded", "grid", "reconstruction", "generated")
    refs: dict[str, list[tuple]] = {k: [] for k in steps}
    for (_, row), tr in zip(df.iterrows(), rec.arrays(), strict=True):
        x = np.array([[row[f"x0_{i}"] for i in range(6)]])
        gen = synth.synthesize(x)
        refs["generated"].append((gen.times[0], gen.q[0], gen.qd[0], gen.t_c[0]))
        t_phys = row["first_contact_time_s"]
        # no contact: close the hand at the generated t_c; an episode too short for the grid
        # (ended before t_c + post window) replays its recorded commands in step 2 (so that
        # step changes only the grid) and the generated reference in step 3 (nothing to encode)
        t_c = gen.t_c[0] if np.isnan(t_phys) else float(np.interp(t_phys, tr["t_phys"], tr["t"]))
        refs["recorded"].append((tr["t"], tr["q"], tr["qd"], t_c))
        try:
            q_h, qd_h = kd.resample(tr["t"], tr["q"], tr["qd"], t_c, ds.grid)
        except ValueError:
            refs["grid"].append(refs["recorded"][-1])
            refs["reconstruction"].append(refs["generated"][-1])
            continue
        refs["grid"].append((kd.time_grid(t_c, ds.grid), q_h, qd_h, t_c))
        r = synth.synthesize(x, z=model.encode(kd.pack(q_h, qd_h)[None], x))
        refs["reconstruction"].append((r.times[0], r.q[0], r.qd[0], r.t_c[0]))

    out = {"n_throws": n, "seed": SEED, "success_rate": {"baseline": float(df["success"].mean())}}
    runs = [
        ("replay_stiff", "recorded", True),
        ("replay_compliant", "recorded", False),
        ("replay_grid", "grid", False),
        ("replay_reconstruction", "reconstruction", False),
        ("replay_generated", "generated", False),
    ]
    for name, key, stiff in runs:
        m = ReplayMethod(name, p, refs[key], stiff, policy.make_env)
        r = run_episodes(p, m, seeds, desc=name)
        out["success_rate"][name] = float(r["success"].mean())
        if key == "recorded":
            out.setdefault("max_target_deviation_rad", {})[name] = float(np.max(m.dev))
    print(f"{'method':<24} success ({n} validation throws)")
    for k, v in out["success_rate"].items():
        print(f"{k:<24} {100 * v:5.1f} %")
    print("max |commanded - recorded joint target| (rad):", out["max_target_deviation_rad"])
    write_json(REPO_ROOT / "benchmarks" / "results" / "replay_policy_commands.json", out)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
