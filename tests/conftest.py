import os

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np
import pytest

from kinocatch.manifold.dataset import Dataset, pack, time_grid
from kinocatch.params import load_params
from kinocatch.world.objects import make_variants


@pytest.fixture(scope="session")
def params():
    return load_params(profile="paper")


@pytest.fixture(scope="session")
def variants(params):
    return make_variants(params.objects)


def analytic_dataset(cond, grid, t_c_of, trajectory) -> Dataset:
    """A one-variant Dataset of analytic trajectories, one per condition row.

    ``t_c_of(c)`` gives the interception time, ``trajectory(c, t)`` the (q, qd) arrays (H, 7)
    on the dataset time grid ``t = time_grid(t_c, grid)``.
    """
    xi, tc = [], []
    for c in cond:
        t_c = t_c_of(c)
        xi.append(pack(*trajectory(c, time_grid(t_c, grid))))
        tc.append(t_c)
    n = len(cond)
    return Dataset(
        xi=np.asarray(xi, np.float32),
        cond=cond,
        t_c=np.asarray(tc),
        variant_id=np.zeros(n, np.int64),
        mass_kg=np.full(n, 0.05),
        seed=np.arange(n),
        variants=["sphere_larger"],
        horizon_pre=grid.horizon_pre,
        horizon_post=grid.horizon_post,
        post_window_s=grid.post_window_s,
        interpolation=grid.interpolation,
    )
