import numpy as np
import pytest

from kinocatch.world import reward as R


def test_stage1_terms():
    assert R.r_dist(0.0, 0.15) == 1.0 and R.r_dist(0.3, 0.15) == pytest.approx(np.exp(-2))
    assert R.r_align(np.array([1.0, 0, 0]), np.array([-4.0, 0, 0])) == pytest.approx(1.0)
    assert R.r_align(np.array([-1.0, 0, 0]), np.array([-4.0, 0, 0])) == 0.0
    assert R.r_progress(0.5, 0.4) == pytest.approx(0.1)


def test_stage2_terms():
    v = np.array([-4.0, 0, -2.0])
    assert R.r_vel(v, v, 1.0) == 1.0 and R.r_vel(np.zeros(3), v, 1.0) < 0.02
    assert R.r_drag(v / 4, v, np.linalg.norm(v)) == pytest.approx(0.25)
    assert R.r_drag(-v, v, np.linalg.norm(v)) == 0.0
    assert R.r_impact(4.0, 5.0, 20.0) == 0.0
    assert R.r_impact(45.0, 5.0, 20.0) == pytest.approx(-2.0)


def test_stage3_and_penalties():
    assert R.r_grasp(np.array([0.01, 0.02, 0.2, 0.3, 0.05]), 0.07) == pytest.approx(0.6)
    assert R.r_stable(0.0, 1.0) == 1.0 and R.r_stable(1.0, 1.0) < 0.01
    assert R.p_impulse(-25.0, 50.0) == 0.5
    assert R.p_collision(True) == 1.0 and R.p_collision(False) == 0.0
    lo, hi = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    assert R.p_limit(np.array([0.0, 0.0]), lo, hi, 0.1) == 0.0
    assert R.p_limit(np.array([0.95, -1.0]), lo, hi, 0.1) == pytest.approx(1.5)
    assert R.p_drop(True) == 1.0


def _inp(**kw):
    base = dict(
        stage=1,
        palm_to_intercept_m=0.1,
        prev_palm_to_intercept_m=0.12,
        palm_normal=np.array([1.0, 0, 0]),
        palm_vel=np.zeros(3),
        obj_vel=np.array([-4.0, 0, 0]),
        incoming_vel=np.array([-4.0, 0, 0]),
        in_contact_buffer=False,
        peak_force_n=0.0,
        force_change_n=0.0,
        tip_dists_m=np.full(5, 0.2),
        rel_speed_m_s=4.0,
        arm_contact=False,
        floor_contact=False,
        q=np.zeros(7),
        q_lo=-np.ones(7) * 3,
        q_hi=np.ones(7) * 3,
        success=False,
    )
    base.update(kw)
    return R.RewardInput(**base)


def test_compute_reward_stages_and_weights(params):
    cfg = params.reward
    total, terms = R.compute_reward(_inp(), cfg)
    assert set(terms) >= {"s1_dist", "s1_align", "s1_progress"} and "s3_grasp" not in terms
    assert total == pytest.approx(sum(terms.values()))
    _, t2 = R.compute_reward(_inp(stage=2, in_contact_buffer=True), cfg)
    assert "s2_vel" in t2 and "s2_drag" in t2 and "s1_dist" not in t2
    _, t3 = R.compute_reward(_inp(stage=3, tip_dists_m=np.zeros(5), rel_speed_m_s=0.0), cfg)
    assert t3["s3_grasp"] == pytest.approx(cfg.weights.grasp)
    # the force and arm-contact terms matter: a 100 N impact on the arm costs more than the
    # best stage-1 shaping a step can earn
    best, _ = R.compute_reward(_inp(palm_to_intercept_m=0.0), cfg)
    bad, tb = R.compute_reward(
        _inp(palm_to_intercept_m=0.0, peak_force_n=100.0, arm_contact=True), cfg
    )
    assert best - bad > 2 * best
    assert tb["pen_collision"] == -cfg.weights.collision
    _, ts = R.compute_reward(_inp(stage=3, success=True), cfg)
    assert ts["success"] == cfg.weights.success  # no force at all: the full bonus


def test_contact_speed_and_softness_terms():
    assert R.r_contact_speed(3.0, 3.0) == pytest.approx(-1.0)
    assert R.r_contact_speed(-1.0, 3.0) == 0.0
    assert R.gentle_fraction(20.0, 25.0, 50.0) == 1.0
    assert R.gentle_fraction(37.5, 25.0, 50.0) == pytest.approx(0.5)
    assert R.gentle_fraction(80.0, 25.0, 50.0) == 0.0


def test_gentleness_is_worth_a_real_share_of_the_return(params):
    """A soft catch earns more than a hard one by a margin set in params, not by rounding."""
    cfg = params.reward
    lo, hi = cfg.gentle_force_n
    _, soft = R.compute_reward(_inp(stage=3, success=True, episode_peak_force_n=lo), cfg)
    _, hard = R.compute_reward(_inp(stage=3, success=True, episode_peak_force_n=hi), cfg)
    gap = soft["success"] - hard["success"]
    assert gap == pytest.approx(cfg.weights.success * cfg.success_impact_share)
    assert gap >= 0.25 * cfg.weights.success
    # the first-contact term: paid once, proportional to the relative contact speed
    _, fast = R.compute_reward(_inp(stage=2, contact_speed_m_s=5.0), cfg)
    _, slow = R.compute_reward(_inp(stage=2, contact_speed_m_s=2.5), cfg)
    assert fast["s2_contact"] == pytest.approx(2 * slow["s2_contact"]) and fast["s2_contact"] < 0
    _, none = R.compute_reward(_inp(stage=2), cfg)
    assert "s2_contact" not in none


def test_float_paths_match_numpy():
    """The joint-limit penalty and the ballistic state in floats give numpy's numbers."""
    from kinocatch.world.throws import ballistic_state

    rng = np.random.default_rng(0)
    for _ in range(500):
        lo, hi = -rng.uniform(1, 3, 7), rng.uniform(1, 3, 7)
        q = rng.uniform(-3.2, 3.2, 7)
        intr = np.maximum(0.0, lo + 0.15 - q) + np.maximum(0.0, q - (hi - 0.15))
        assert R.p_limit(q, lo, hi, 0.15) == float(intr.sum() / 0.15)
        x0, g, t = rng.normal(size=6), rng.normal(size=3), float(rng.uniform(-1, 1))
        ref = np.concatenate([x0[:3] + x0[3:] * t + 0.5 * g * t * t, x0[3:] + g * t])
        assert np.array_equal(ballistic_state(x0, t, g), ref)
    q[2] = np.nan
    assert np.isnan(R.p_limit(q, lo, hi, 0.15))
