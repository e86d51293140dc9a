import mujoco
import numpy as np
import pytest

from kinocatch.world.assets import SceneIndex, build_model
from kinocatch.world.throws import Throw, ballistic_state, in_box, sample_throws, validate_throw


def test_sampled_throws_reach_target_at_flight_time(params):
    g = np.array(params.env.gravity)
    throws = sample_throws(500, 3, params.throws, g)
    for t in throws:
        assert in_box(t.p0, params.throws.launch) and in_box(t.target, params.throws.target)
        np.testing.assert_allclose(
            ballistic_state(t.x0, t.flight_time, g)[:3], t.target, atol=1e-12
        )
    speeds = np.array([t.speed for t in throws])
    assert 2.5 < speeds.min() and speeds.max() < 6.5  # "about 3-6 m/s"


def test_simulated_free_flight_reaches_target(params, variants):
    """MuJoCo's free flight (no drag) carries the object to the target at time T."""
    m = build_model(params, variants["sphere_larger"])
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    d = mujoco.MjData(m)
    ix = SceneIndex(m)
    for t in sample_throws(5, 11, params.throws, params.env.gravity):
        mujoco.mj_resetData(m, d)
        d.qpos[ix.object_qpos : ix.object_qpos + 3] = t.p0
        d.qpos[ix.object_qpos + 3] = 1.0
        d.qvel[ix.object_dof : ix.object_dof + 3] = t.v0
        n = int(round(t.flight_time / m.opt.timestep))
        for _ in range(n):
            mujoco.mj_step(m, d)
        err = np.linalg.norm(
            d.qpos[ix.object_qpos : ix.object_qpos + 3]
            - ballistic_state(t.x0, n * m.opt.timestep, params.env.gravity)[:3]
        )
        assert err < 0.01  # semi-implicit integration error over ~0.7 s


def test_same_seed_same_throws(params):
    a = sample_throws(5, 7, params.throws, params.env.gravity)
    b = sample_throws(5, 7, params.throws, params.env.gravity)
    assert all(np.array_equal(x.x0, y.x0) for x, y in zip(a, b, strict=True))


def test_throw_outside_catch_zone_is_rejected(params):
    bad = Throw(
        p0=np.array([2.5, 0, 1.0]),
        v0=np.array([-4.0, 3.0, 1.0]),
        target=np.full(3, np.nan),
        flight_time=np.nan,
        spin=np.zeros(3),
    )
    with pytest.raises(ValueError, match="catch zone"):
        validate_throw(bad, params.throws, params.env.gravity)
    nan = Throw(
        p0=np.array([np.nan, 0, 1.0]),
        v0=np.zeros(3),
        target=np.zeros(3),
        flight_time=1.0,
        spin=np.zeros(3),
    )
    with pytest.raises(ValueError, match="finite"):
        validate_throw(nan, params.throws, params.env.gravity)
    good = sample_throws(1, 0, params.throws, params.env.gravity)[0]
    validate_throw(good, params.throws, params.env.gravity)


def test_fit_launch_state_recovers_the_launch_state(params):
    from kinocatch.world.throws import fit_launch_state

    g = np.asarray(params.env.gravity)
    rng = np.random.default_rng(3)
    x0 = np.array([2.5, 0.1, 1.1, -4.0, -0.2, 1.5])
    t = np.arange(1, 31) * 0.02
    clean = np.array([ballistic_state(x0, ti, g) for ti in t])
    np.testing.assert_allclose(fit_launch_state(t, clean, g), x0, atol=1e-9)
    noisy = clean + rng.normal(size=clean.shape) * np.r_[[0.015] * 3, [0.1] * 3]
    est = fit_launch_state(t, noisy, g)
    single = fit_launch_state(t[:1], noisy[:1], g)
    # the fit over 30 observations beats the single-observation estimate on velocity
    assert np.linalg.norm(est[3:] - x0[3:]) < np.linalg.norm(single[3:] - x0[3:])
    assert np.linalg.norm(est[3:] - x0[3:]) < 0.1
    with pytest.raises(ValueError, match="non-finite"):
        fit_launch_state(t, np.full_like(clean, np.nan), g)


def test_running_launch_fit_is_the_batch_fit(params):
    """LaunchFit after each reading equals fit_launch_state over every reading so far."""
    from kinocatch.world.throws import LaunchFit, fit_launch_state

    g = np.asarray(params.env.gravity)
    rng = np.random.default_rng(5)
    t = np.sort(rng.uniform(0.0, 1.0, 40))
    x = rng.normal(size=(40, 6))
    fit = LaunchFit(g)
    with pytest.raises(ValueError, match="no readings"):
        fit.estimate()
    for k in range(40):
        fit.add(t[k], x[k])
        np.testing.assert_allclose(
            fit.estimate(), fit_launch_state(t[: k + 1], x[: k + 1], g), rtol=1e-9, atol=1e-9
        )
    assert fit.n == 40 and np.array_equal(fit.last, x[-1])
    with pytest.raises(ValueError, match="non-finite"):
        fit.add(1.0, np.full(6, np.inf))
    assert fit.n == 40  # a rejected reading changes nothing
