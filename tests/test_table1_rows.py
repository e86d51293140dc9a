"""Table I's committed rows come back bit for bit: the committed models, run by today's code on
the first test throws, give the episode rows in ``results/eval_episodes.csv`` (every column
but the planning time).  A change meant to keep behaviour (a refactor, a faster path) that
moves a number fails here; one meant to change results reruns the evaluate stage."""

import numpy as np
import pandas as pd
import pytest

from kinocatch.manifold import dataset as kd
from kinocatch.methods.registry import build_methods
from kinocatch.params import REPO_ROOT, ComputeParams, load_params
from kinocatch.runtime.episodes import episode_seeds, run_episodes

N = 3
METHODS = ["baseline", "residual_rl", "ours", "ours_replan", "nearest"]
TIMING = ["plan_latency_ms"]


@pytest.fixture(scope="module")
def committed():
    rows = pd.read_csv(REPO_ROOT / "results" / "eval_episodes.csv")
    p = load_params(profile="paper")
    p = p.model_copy(update={"compute": ComputeParams(workers=1)})
    return p, rows


@pytest.mark.parametrize("name", METHODS)
def test_committed_rows_come_back_bit_for_bit(committed, name):
    p, rows = committed
    seeds = episode_seeds(p.evaluate.n_test_throws, p.evaluate.test_seed)[:N]
    ds = kd.load(REPO_ROOT / "data" / "dataset.npz")
    meth = build_methods(p, REPO_ROOT, ds, [name])[name]
    new = run_episodes(p, meth, seeds, progress=False).reset_index(drop=True)
    old = rows[rows["method"] == name].head(N).reset_index(drop=True)
    assert (old["seed"].to_numpy() == seeds).all()
    cols = [c for c in old.columns if c not in TIMING]
    for c in cols:
        a, b = old[c].to_numpy(), new[c].to_numpy()
        if a.dtype.kind == "f":
            assert np.array_equal(a, b.astype(float), equal_nan=True), (c, a, b)
        else:
            assert (a.astype(str) == b.astype(str)).all(), (c, a, b)
