import os

os.environ.setdefault("MUJOCO_GL", "egl")

import mujoco
import numpy as np
import pytest

from kinocatch.assets import SceneIndex, build_model
from kinocatch.kinematics import site_rotation_target, solve_ik
from kinocatch.objects import make_variants
from kinocatch.params import load_params


@pytest.fixture(scope="session")
def params():
    return load_params(profile="paper")


@pytest.fixture(scope="session")
def variants(params):
    return make_variants(params.objects)


def palm_up_scene(params, variant, palm_pos=(0.45, 0.0, 0.45)):
    """Model + data with the arm holding the palm facing straight up (servo targets set)."""
    m = build_model(params, variant)
    d = mujoco.MjData(m)
    ix = SceneIndex(m)
    R = site_rotation_target([0.0, 0.0, 1.0], fingers_down=False)
    q, e_p, e_r = solve_ik(
        m,
        mujoco.MjData(m),
        ix.palm_site,
        ix.arm_qpos,
        ix.arm_dof,
        np.array(params.env.arm.home_q),
        ix.arm_range,
        np.array(palm_pos),
        R,
        iters=150,
    )
    assert e_p < 1e-3 and e_r < 1e-2, (e_p, e_r)
    d.qpos[ix.arm_qpos] = q
    d.ctrl[ix.kp_act] = q
    mujoco.mj_forward(m, d)
    return m, d, ix
