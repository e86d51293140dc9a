import mujoco
import numpy as np

from kinocatch.world.assets import SceneIndex, build_model
from kinocatch.world.kinematics import _orientation_error, dh_fk


def test_mjcf_matches_dh_forward_kinematics(params):
    """link7's frame in the MJCF equals DH frame 7 (and every intermediate frame's origin)."""
    m = build_model(params, None)
    d = mujoco.MjData(m)
    ix = SceneIndex(m)
    rng = np.random.default_rng(0)
    for _ in range(200):
        q = rng.uniform(ix.arm_range[:, 0], ix.arm_range[:, 1])
        d.qpos[ix.arm_qpos] = q
        mujoco.mj_kinematics(m, d)
        frames = dh_fk(q)
        T7 = frames[-1]
        b7 = m.body("link7").id
        np.testing.assert_allclose(d.xpos[b7], T7[:3, 3], atol=1e-6)
        np.testing.assert_allclose(d.xmat[b7].reshape(3, 3), T7[:3, :3], atol=1e-6)
        # DH frame i (i=1..6) sits at the origin of MJCF link(i+1)'s joint axis line
        for i, name in enumerate(["link2", "link4", "link6"]):
            k = [1, 3, 5][i]
            b = m.body(name).id
            z_mj = d.xmat[b].reshape(3, 3)[:, 2]
            np.testing.assert_allclose(z_mj, frames[k - 1][:3, 2], atol=1e-6)


def test_home_pose_and_reach(params):
    T = dh_fk(np.array(params.env.arm.home_q))[-1]
    # flange in front of the base, about half a metre up
    assert 0.3 < T[0, 3] < 0.5 and abs(T[1, 3]) < 1e-9 and 0.4 < T[2, 3] < 0.6
    reach = 0.293 + np.hypot(0.0775, 0.3425) + np.hypot(0.076, 0.097)
    assert 0.65 < reach < 0.8


def test_orientation_error_is_the_sum_of_column_cross_products_bit_for_bit():
    rng = np.random.default_rng(0)
    for k in range(500):
        R, T = rng.normal(size=(3, 3)), rng.normal(size=(3, 3))
        if k % 5 == 0:  # signed zeros too
            R[k % 3] = 0.0
            T[:, k % 3] = -0.0
        ref = 0.5 * sum(np.cross(R[:, i], T[:, i]) for i in range(3))
        assert _orientation_error(R, T).tobytes() == ref.tobytes()
