import mujoco
import numpy as np
import torch

from kinocatch.manifold.fk_torch import ArmFK
from kinocatch.world.assets import SceneIndex, build_model


def test_torch_fk_matches_mujoco(params):
    m = build_model(params, None)
    d = mujoco.MjData(m)
    ix = SceneIndex(m)
    fk = ArmFK(m, ix.palm_site, ix.arm_qpos)
    rng = np.random.default_rng(0)
    lo, hi = ix.arm_range[:, 0], ix.arm_range[:, 1]
    qs = rng.uniform(lo, hi, size=(200, 7))
    pos, rot = fk(torch.tensor(qs))
    for k, q in enumerate(qs):
        d.qpos[ix.arm_qpos] = q
        mujoco.mj_kinematics(m, d)
        np.testing.assert_allclose(pos[k].numpy(), d.site_xpos[ix.palm_site], atol=1e-6)
        np.testing.assert_allclose(
            rot[k].numpy(), d.site_xmat[ix.palm_site].reshape(3, 3), atol=1e-6
        )


def test_torch_fk_is_differentiable(params):
    m = build_model(params, None)
    ix = SceneIndex(m)
    fk = ArmFK(m, ix.palm_site, ix.arm_qpos)
    q = torch.tensor(params.env.arm.home_q, dtype=torch.float64, requires_grad=True)
    J = torch.autograd.functional.jacobian(lambda x: fk(x)[0], q)
    d = mujoco.MjData(m)
    d.qpos[ix.arm_qpos] = params.env.arm.home_q
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    jacp = np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, d, jacp, None, ix.palm_site)
    np.testing.assert_allclose(J.numpy(), jacp[:, ix.arm_dof], atol=1e-6)


def test_numpy_positions_match_torch_fk(params):
    m = build_model(params, None)
    ix = SceneIndex(m)
    fk = ArmFK(m, ix.palm_site, ix.arm_qpos)
    rng = np.random.default_rng(1)
    lo, hi = ix.arm_range[:, 0], ix.arm_range[:, 1]
    qs = rng.uniform(lo, hi, size=(4, 13, 7))  # any leading shape
    with torch.no_grad():
        ref = fk(torch.tensor(qs))[0].numpy()
    got = fk.positions(qs)
    assert got.shape == (4, 13, 3)
    np.testing.assert_allclose(got, ref, rtol=0, atol=1e-12)
    np.testing.assert_allclose(fk.positions(qs[0, 0]), ref[0, 0], rtol=0, atol=1e-12)
