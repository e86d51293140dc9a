import numpy as np

from kinocatch.world.env import CatchEnv
from kinocatch.world.randomization import ControlRandomizer, ObservationRandomizer


def test_dynamics_draws_within_ranges_and_restored_exactly(params):
    env = CatchEnv(params, variants=["box_smaller"], randomize=True)
    scene = env.scene
    nominal = {k: v.copy() for k, v in scene.dyn.nominal.items()}
    c = params.randomization.dynamics
    for seed in range(20):
        env.reset(seed=seed)
        f = env.dyn_factors
        for key, rng in [
            ("joint_damping", c.joint_damping_scale),
            ("joint_friction", c.joint_friction_scale),
            ("joint_armature", c.joint_armature_scale),
            ("body_inertia", c.body_inertia_scale),
            ("geom_friction", c.geom_friction_scale),
            ("actuator_gain", c.actuator_gain_scale),
            ("contact_solver", c.contact_solver_scale),
        ]:
            assert f[key].min() >= rng[0] and f[key].max() <= rng[1], key
        dofs = scene.dyn.robot_dofs
        np.testing.assert_allclose(
            env.model.dof_damping[dofs], nominal["dof_damping"][dofs] * f["joint_damping"]
        )
    scene.dyn.restore()
    for k, v in nominal.items():
        assert np.array_equal(getattr(env.model, k), v), k  # bit-exact, no drift after 20 resets
    # with randomization off the model is the nominal one
    env_off = CatchEnv(params, variants=["box_smaller"], randomize=False)
    env_off.reset(seed=3)
    assert np.array_equal(env_off.model.dof_damping, env_off.scene.dyn.nominal["dof_damping"])


def test_observation_pipeline_draws_and_delays(params):
    cfg = params.randomization.observation
    r = ObservationRandomizer(cfg, params.env.gravity, 0.02)
    seen = set()
    for seed in range(50):
        d = r.reset(np.random.default_rng(seed), np.zeros(24), np.zeros(6))
        assert cfg.proprio_delay_steps[0] <= d.proprio_delay <= cfg.proprio_delay_steps[1]
        assert cfg.vision_period_steps[0] <= d.vision_period <= cfg.vision_period_steps[1]
        assert cfg.vision_delay_steps[0] <= d.vision_delay <= cfg.vision_delay_steps[1]
        assert cfg.vision_dropout_prob[0] <= d.dropout_prob <= cfg.vision_dropout_prob[1]
        seen.add((d.proprio_delay, d.vision_period, d.vision_delay))
    assert len(seen) > 4
    # noise magnitude: perceived arm q around the truth with ~arm_q_noise_rad std
    r.reset(np.random.default_rng(0), np.zeros(24), np.zeros(6))
    errs = np.array([r.observe(np.zeros(24), np.zeros(6))[0][:7] for _ in range(2000)])
    assert abs(errs.std() - cfg.arm_q_noise_rad) < 0.2 * cfg.arm_q_noise_rad
    # disabled: exact, undelayed
    off = ObservationRandomizer(cfg.model_copy(update={"enabled": False}), params.env.gravity, 0.02)
    off.reset(np.random.default_rng(0), np.zeros(24), np.zeros(6))
    p = np.arange(24.0)
    x = np.array([1.0, 2, 3, -4, 0, 1])
    pp, xx = off.observe(p, x)
    assert np.array_equal(pp, p) and np.array_equal(xx, x)


def test_control_pipeline(params):
    cfg = params.randomization.control
    r = ControlRandomizer(cfg, frame_skip=10)
    for seed in range(30):
        d = r.reset(np.random.default_rng(seed), np.zeros(19))
        assert cfg.backlash_rad[0] <= d.backlash <= cfg.backlash_rad[1]
        assert d.gravity_tilt_rad <= np.deg2rad(cfg.gravity_tilt_deg) + 1e-12
        g = r.tilted_gravity(np.array([0, 0, -9.81]))
        assert abs(np.linalg.norm(g) - 9.81) < 1e-9
        assert np.degrees(np.arccos(-g[2] / 9.81)) <= cfg.gravity_tilt_deg + 1e-9
        n = {r.n_substeps() for _ in range(100)}
        assert n <= {9, 10, 11}
    # command delay of one step: the first new command arrives one step late
    r.reset(np.random.default_rng(0), np.zeros(19))
    r.draw.command_delay = 1
    from collections import deque

    r.buf = deque([np.zeros(19)] * 2, maxlen=2)
    r.draw.backlash = 0.0
    r.draw.packet_loss_prob = 0.0
    assert np.all(r.command(np.ones(19), 7) == 0)
    assert np.all(r.command(np.ones(19) * 2, 7) == 1)
    # backlash: a small reversal inside the dead band does not move the output
    r.draw.backlash = 0.01
    r.buf = deque([np.zeros(19)], maxlen=1)
    r.backlash_state = np.zeros(19)
    out1 = r.command(np.full(19, 0.1), 7)[:7]
    out2 = r.command(np.full(19, 0.097), 7)[:7]
    np.testing.assert_allclose(out1, 0.095)
    np.testing.assert_allclose(out2, 0.095)


def test_dynamics_draws_leave_the_derived_constants_current(params):
    """apply() and restore() on their own (no env reset) keep mj_setConst's constants current."""
    import mujoco  # noqa: PLC0415

    env = CatchEnv(params, variants=["box_smaller"], randomize=True)
    m, dyn = env.model, env.scene.dyn
    derived = ("body_invweight0", "dof_invweight0", "body_subtreemass")

    def stale() -> list[str]:
        before = {k: getattr(m, k).copy() for k in derived}
        mujoco.mj_setConst(m, mujoco.MjData(m))  # what the constants should be
        return [k for k in derived if not np.array_equal(getattr(m, k), before[k])]

    rng = np.random.default_rng(0)
    for _ in range(3):
        dyn.apply(rng)  # new inertias
        assert stale() == []
        dyn.restore()
        assert stale() == []
    dyn.apply(rng, object_mass=0.07)  # and a new object mass
    assert m.body_mass[env.scene.ix.object_body] == 0.07
    assert stale() == []


def test_delayed_vision_is_never_ahead_of_the_object(params):
    """Noise off, delays and periods on: every perceived state is the true one at its time.

    The vision buffer starts with the object's ballistic past, so the first readings after
    launch are propagated from real (earlier) states, not from the launch state re-labelled.
    """
    cfg = params.randomization.observation.model_copy(
        update={
            "object_pos_noise_m": 0.0,
            "object_vel_noise_m_s": 0.0,
            "vision_dropout_prob": (0.0, 0.0),
        }
    )
    dt = 0.02
    r = ObservationRandomizer(cfg, params.env.gravity, dt)
    g = np.asarray(params.env.gravity)
    x0 = np.array([2.5, 0.1, 1.1, -5.0, 0.2, 1.5])

    def true(t):
        return np.concatenate([x0[:3] + x0[3:] * t + 0.5 * g * t * t, x0[3:] + g * t])

    seen = set()
    for seed in range(40):
        d = r.reset(np.random.default_rng(seed), np.zeros(24), x0)
        seen.add((d.vision_period, d.vision_delay))
        for k in range(6):  # the reset's reading is step 0 at t = 0
            _, est = r.observe(np.zeros(24), true(k * dt))
            np.testing.assert_allclose(est, true(k * dt), atol=1e-12)
    assert len(seen) == 4  # every period/delay combination was exercised
