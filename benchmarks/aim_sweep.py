"""Where should the object meet the hand?  Aim point against capture and force.

The base planner aims the object ``scripted.aim_offset_m`` distal of the palm centre, towards
the finger roots. This runs the scripted catcher (true launch state, randomization on, the
committed give) on validation throws with several aim offsets and reports success, the mean
peak contact force, the median relative contact speed (total and into the palm) and how often
the object ends on the floor. The relative contact speed barely changes with the aim, while the
force does: where the object lands on the hand is a second lever on the first impact, and this
shows what it costs in catches. Usage: ``python benchmarks/aim_sweep.py [n_throws]``; writes
``benchmarks/results/aim_sweep.json``.
"""

from __future__ import annotations

import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pandas as pd
from give_sweep import scripted_run, summarize
from validation import VALIDATION_SEED

from kinocatch.io import write_json
from kinocatch.params import REPO_ROOT, load_params
from kinocatch.runtime.episodes import episode_seeds
from kinocatch.runtime.fanout import local_cores, single_threaded
from kinocatch.world.env import CatchEnv

OFFSETS_M = [0.0, 0.02, 0.04, 0.06]


def run_offset(offset: float, n: int) -> dict:
    with single_threaded():
        p0 = load_params()
        p = p0.model_copy(
            update={"scripted": p0.scripted.model_copy(update={"aim_offset_m": offset})}
        )
        rows, _ = scripted_run(
            CatchEnv(p, randomize=True),
            p,
            episode_seeds(VALIDATION_SEED, n),
            p.scripted.contact_palm_speed_m_s,
        )
    df = pd.DataFrame(rows)
    return {
        "aim_offset_m": offset,
        **summarize(rows),
        "rel_contact_normal_speed_m_s_median": float(
            np.nanmedian(df["rel_contact_normal_speed_m_s"])
        ),
    }


def main(n: int = 150) -> None:
    committed = load_params().scripted.aim_offset_m
    with ProcessPoolExecutor(max_workers=min(local_cores(), len(OFFSETS_M))) as pool:
        rows = list(pool.map(run_offset, OFFSETS_M, [n] * len(OFFSETS_M)))
    for r in rows:
        print(
            f"aim {r['aim_offset_m']:.2f} m: success {r['success_rate']:.1%}, "
            f"force {r['peak_contact_force_n_mean']:.1f} N, "
            f"rel. speed {r['rel_contact_speed_m_s_median']:.2f} m/s, "
            f"floor {r['floor_rate']:.1%}"
        )
    write_json(
        REPO_ROOT / "benchmarks" / "results" / "aim_sweep.json",
        {
            "n_throws": n,
            "seed": VALIDATION_SEED,
            "committed_aim_offset_m": committed,
            "settings": rows,
        },
    )


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:2]))
