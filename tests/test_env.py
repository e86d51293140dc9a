import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env

import kinocatch
from kinocatch.control.interceptor import run_scripted_episode
from kinocatch.world.env import ACT_DIM, OBS_DIM, CatchEnv
from kinocatch.world.throws import ClosestApproach, closest_approach


@pytest.fixture(scope="module")
def env(params):
    e = CatchEnv(params, variants=["sphere_larger", "box_smaller"])
    yield e
    e.close()


def test_registered_id_and_checkers(params):
    e = gym.make(kinocatch.ENV_ID, params=params, variants=["sphere_larger"])
    gym_check_env(e.unwrapped, skip_render_check=True)
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    sb3_check_env(CatchEnv(params, variants=["capsule_smaller"]), warn=True)
    assert e.observation_space.shape == (OBS_DIM,) and e.action_space.shape == (ACT_DIM,)
    e.close()


def _rollout(env, seed):
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [obs]
    done = False
    while not done:
        obs, r, term, trunc, info = env.step(rng.uniform(-1, 1, ACT_DIM))
        out.append(obs)
        out.append(np.array([r]))
        done = term or trunc
    return np.concatenate(out), info


def test_same_seed_same_episode(env):
    a, ia = _rollout(env, 5)
    b, ib = _rollout(env, 5)
    c, _ = _rollout(env, 6)
    assert np.array_equal(a, b)
    assert ia["metrics"] == ib["metrics"] or str(ia["metrics"]) == str(ib["metrics"])
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_episode_ends_with_metrics(env):
    _, info = _rollout(env, 1)
    m = info["metrics"]
    for key in (
        "success",
        "peak_contact_force_n",
        "net_force_n",
        "peak_velocity_mm_s",
        "first_contact_time_s",
        "interception_error_m",
        "time_to_stabilize_s",
        "max_joint_torque_nm",
        "floor_contact",
        "arm_contact",
    ):
        assert key in m
    assert not m["unstable"]
    assert "reward_terms" in info


def test_bad_actions_and_options(env):
    env.reset(seed=0)
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.full(ACT_DIM, np.nan))
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    env.step(np.full(ACT_DIM, 7.0))  # documented: clipped to [-1, 1]
    assert np.all(np.abs(env.qd_ref) <= env.params.env.arm.vel_limit_rad_s + 1e-9)
    with pytest.raises(KeyError, match="teapot"):
        env.reset(seed=0, options={"variant": "teapot"})
    with pytest.raises(ValueError, match="x0"):
        env.reset(seed=0, options={"x0": [1.0, 2.0]})
    with pytest.raises(ValueError, match="catch zone"):
        env.reset(seed=0, options={"x0": [2.5, 0.0, 1.0, 4.0, 0.0, 1.0]})  # thrown away
    with pytest.raises(KeyError, match="unknown object variant"):
        CatchEnv(env.params, variants=["teapot"])


def test_given_initial_state_is_used(env):
    x0 = np.array([2.5, 0.1, 1.0, -3.5, -0.1, 1.5])
    env.reset(seed=0, options={"x0": x0, "variant": "box_smaller", "mass": 0.05})
    np.testing.assert_allclose(env.object_state(), x0)
    assert env.model.body_mass[env.scene.ix.object_body] == 0.05


def test_scripted_catcher_catches_some(params):
    """The world is catchable: the scripted catcher (perfect state) succeeds on some throws."""
    e = CatchEnv(params, randomize=False)
    wins = [
        run_scripted_episode(e, params.scripted, seed=s)["metrics"]["success"]
        for s in range(1000, 1012)
    ]
    assert sum(wins) >= 3


def test_no_instability_over_random_episodes(params):
    e = CatchEnv(params)
    rng = np.random.default_rng(0)
    for s in range(30):
        e.reset(seed=s)
        done = False
        while not done:
            _, _, te, tr, info = e.step(rng.uniform(-1, 1, ACT_DIM))
            done = te or tr
        assert not info["metrics"]["unstable"]


def test_estimate_bias_shifts_every_object_estimate(params):
    e = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    obs0, info = e.reset(seed=3)
    delta = np.array([0.03, -0.02, 0.01, 0.2, -0.1, 0.05])
    e.set_estimate_bias(delta)
    delta_set = delta.copy()
    delta[0] = 1.0  # the env keeps its own copy
    np.testing.assert_array_equal(e.estimate_bias, delta_set)
    delta = delta_set
    obs1, _ = e.reset(seed=3)
    np.testing.assert_allclose(obs1[:6] - obs0[:6], delta, atol=1e-6)  # t = 0
    a = np.zeros(ACT_DIM)
    o_a = e.step(a)[0]
    e.set_estimate_bias(np.zeros(6))
    assert not e.estimate_bias.any()
    e.reset(seed=3)
    o_b = e.step(a)[0]
    t = e.data.time
    shift = np.r_[delta[:3] + delta[3:] * t, delta[3:]]
    np.testing.assert_allclose(o_a[:6] - o_b[:6], shift, atol=1e-5)
    with pytest.raises(ValueError, match="estimate bias"):
        e.set_estimate_bias([np.nan] * 6)
    with pytest.raises(ValueError, match="estimate bias steps"):
        e.set_estimate_bias(delta, steps=-1)
    e.close()


def test_transient_estimate_bias_covers_the_first_estimates_of_each_episode(params):
    e0 = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    e = CatchEnv(params, variants=["sphere_larger"], randomize=False)
    delta = np.array([0.03, -0.02, 0.01, 0.2, -0.1, 0.05])
    e.set_estimate_bias(delta, steps=1)
    for _ in range(2):  # the bias comes back with every reset
        gaps = [np.abs(e.reset(seed=3)[0][:6] - e0.reset(seed=3)[0][:6]).max()]
        for _ in range(3):
            gaps.append(
                np.abs(e.step(np.zeros(ACT_DIM))[0][:6] - e0.step(np.zeros(ACT_DIM))[0][:6]).max()
            )
        assert min(gaps[:2]) > 1e-3 and max(gaps[2:]) < 1e-6  # reset + 1 step, then none
    e.close()
    e0.close()


def test_closest_approach_is_the_nearest_point_of_the_sampled_path():
    rng = np.random.default_rng(0)
    g = np.array([0.0, 0.0, -9.81])
    ca = ClosestApproach(g)
    t = np.linspace(0.0, 1.2, 61)[:, None]
    for _ in range(500):
        x, point = rng.normal(size=6) * [1, 1, 1, 3, 3, 3], rng.normal(size=3)
        path = x[:3] + x[3:] * t + g * (0.5 * t**2)  # written out independently
        k = int(np.argmin(np.sum((path - point) ** 2, axis=1)))
        p, tk = ca(x, point)
        np.testing.assert_allclose(p, path[k], atol=1e-12)
        assert tk == t[k, 0]
        p2, t2 = closest_approach(x, point, g)
        assert np.array_equal(p2, p) and t2 == tk
    with pytest.raises(ValueError, match="state"):
        closest_approach(np.zeros(5), np.zeros(3), g)


def test_throughput_measurement_replays_the_env_physics(params):
    from kinocatch.world.throughput import measure_env_throughput

    r = measure_env_throughput(params, 120, seed=3)
    fs, j = params.env.frame_skip, params.randomization.control.timing_jitter_substeps
    assert 120 * (fs - j) <= r["n_substeps"] <= 120 * (fs + j)  # every substep replayed once
    assert r["env_steps_per_s"] > 0 and r["raw_physics_steps_per_s_over_frame_skip"] > 0
    assert r["env_vs_raw_throughput_ratio"] == pytest.approx(
        r["env_steps_per_s"] / r["raw_physics_steps_per_s_over_frame_skip"]
    )


def test_free_flight_follows_the_ballistic_prediction_whatever_the_mass(params):
    """The object's mass is set per episode; the model's derived constants must follow it.

    Without ``mj_setConst`` after the mass change, MuJoCo's mass matrix of the free body kept
    the nominal mass while gravity used the new one: the object flew with gravity scaled by
    mass / nominal mass and ended up to 13 cm off its ballistic path at t = 0.5 s.
    """
    from kinocatch.world.throws import ballistic_state

    e = CatchEnv(params, randomize=True)
    lo, hi = params.objects.mass_range_kg
    for seed, mass in ((0, lo), (1, hi), (2, 0.5 * (lo + hi))):
        _, info = e.reset(seed=seed, options={"mass": mass})
        x0 = info["x0"]
        for _ in range(20):  # 0.4 s: before the object can reach the arm
            e.step(np.zeros(ACT_DIM, np.float32))
            assert e.rec.first_contact_t is None
        t = e.data.time
        err = np.linalg.norm(e.object_state()[:3] - ballistic_state(x0, t, e.g)[:3])
        # what is left is the integrator's own error, g dt t / 2 (about 4 mm at 0.4 s), plus
        # the gravity tilt of the control randomization (at most 0.2 deg)
        assert err < 0.008, (mass, err)
    e.close()


def test_observation_layout_is_the_docstring_table(params):
    """The entries CatchEnv's docstring lists, read back from the simulator (no noise)."""
    env = CatchEnv(params, randomize=False)
    obs, _ = env.reset(seed=4)
    for _ in range(5):  # past the proprioception and vision delays
        obs, *_ = env.step(np.zeros(ACT_DIM, dtype=np.float32))
    sc, d = env.scene, env.data
    palm, normal = env.palm_pose()
    tol = dict(atol=1e-4)
    np.testing.assert_allclose(obs[43:50], env.q_target - d.qpos[sc.arm_q], **tol)
    np.testing.assert_allclose(obs[30:33], obs[0:3] - palm, **tol)
    np.testing.assert_allclose(obs[33:36], obs[3:6] - env.palm_velocity(), **tol)
    v = obs[3:6]
    np.testing.assert_allclose(obs[36], normal @ -v / np.linalg.norm(v), **tol)
    assert obs[41] == pytest.approx(env.steps / env.max_steps)
    assert obs[42] in (0.0, 1.0)
    # arm joints and fingers, as read (delayed) by the proprioception
    proprio = env._proprio()
    assert proprio.shape == (24,)
    assert np.all(np.abs(obs[6:13]) <= np.pi * 2) and np.all(np.isfinite(obs[20:30]))
    assert "## Observation space" in CatchEnv.__doc__ and "| 43-49 |" in CatchEnv.__doc__
