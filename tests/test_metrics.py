import numpy as np
import pytest

from kinocatch.world import metrics as M
from kinocatch.world.metrics import EpisodeRecorder, episode_metrics, is_success
from kinocatch.world.probes import settle_in_palm


def _settle(params, variant, closed: bool, steps=1500, drop_height=None):
    r = settle_in_palm(params, variant, closed, steps=steps, drop_height=drop_height)
    return r.model, r.data, r.ix, r.force, r.penetration


def test_object_resting_in_palm_feels_its_weight(params, variants):
    v = variants["box_larger"]
    m, d, ix, F, _ = _settle(params, v, closed=False, steps=600)
    mg = m.body_mass[ix.object_body] * 9.81
    f_end = F[-100:].mean(axis=0)
    assert abs(np.linalg.norm(f_end) - mg) < 0.05 * mg
    assert f_end[2] > 0.95 * mg  # pointing up, against gravity


def test_higher_drop_gives_larger_peak(params, variants):
    v = variants["sphere_smaller"]
    peaks = []
    for h in (0.02, 0.15):
        *_, F, _ = _settle(params, v, closed=False, steps=400, drop_height=h)
        peaks.append(np.linalg.norm(F, axis=1).max())
    assert peaks[1] > 1.5 * peaks[0]


def test_closed_hand_sinks_less_than_2mm(params, variants):
    for name in ("box_larger", "sphere_smaller", "capsule_smaller", "ellipsoid_larger"):
        *_, F, pens = _settle(params, variants[name], closed=True)
        assert np.linalg.norm(F[-1]) > 0.1, name  # still held
        assert pens[-300:].max() < 0.002, (name, pens[-300:].max())


def _record(rel_speed, dist, hand=True, arm=False, floor=False, dt=0.002, T=1.6):
    t = np.arange(dt, T + dt / 2, dt)
    n = t.size
    return {
        "t": t,
        "force_n": np.zeros(n),
        "obj_vz": np.zeros(n),
        "rel_speed": np.full(n, rel_speed),
        "palm_dist": np.full(n, dist),
        "hand": np.full(n, hand),
        "arm": np.full(n, arm),
        "floor": np.full(n, floor),
    }


def test_success_rule(params):
    cfg = params.success
    assert is_success(_record(0.05, 0.04), cfg)
    assert not is_success(_record(0.05, 0.04, arm=True), cfg)  # pinned against the forearm
    assert not is_success(_record(0.5, 0.04), cfg)  # still moving
    assert not is_success(_record(0.05, 0.2), cfg)  # not in the hand
    rec = _record(0.05, 0.04)
    rec["floor"][10] = True  # touched the floor once
    assert not is_success(rec, cfg)


def test_episode_metrics_windows(params):
    cfg = params.success
    rec = _record(0.05, 0.04)
    rec["force_n"][:] = 1.0
    k0 = 300
    rec["force_n"][k0 + 2] = 80.0
    rec["rel_speed"][k0 + 20] = 0.3  # a rebound after the impact transient
    m = episode_metrics(rec, float(rec["t"][k0]), cfg)
    assert m["peak_contact_force_n"] == 80.0
    n_win = int(round(cfg.net_force_window_s / 0.002)) + 1
    assert abs(m["net_force_n"] - (n_win - 1 + 80.0) / n_win) < 0.5
    assert m["peak_velocity_mm_s"] == 300.0
    assert m["success"]
    er = EpisodeRecorder()
    assert er.first_contact_t is None


def test_pulse_width_is_the_half_maximum_span_around_the_peak():
    t = np.arange(10) * 0.002
    f = np.array([0, 0, 10, 30, 40, 25, 15, 0, 30, 0], dtype=float)
    # >= 20 N around the peak: samples 3..5 (the later 30 N spike is a separate pulse)
    assert M.pulse_width(t, f) == pytest.approx(3 * 0.002)
    assert np.isnan(M.pulse_width(t, np.zeros(10)))


def test_contact_approach_reads_the_substep_before_first_contact():
    rec = {
        "t": np.array([0.1, 0.2, 0.3]),
        "rel_speed": np.array([5.0, 3.5, 0.5]),
        "rel_normal": np.array([4.8, 3.2, 0.1]),
        "obj_speed": np.array([5.1, 5.0, 1.0]),
    }
    out = M.contact_approach(rec, 0.3)
    assert out == {
        "rel_contact_speed_m_s": 3.5,
        "rel_contact_normal_speed_m_s": 3.2,
        "incoming_speed_m_s": 5.0,
    }
    assert np.isnan(M.contact_approach(rec, None)["rel_contact_speed_m_s"])
    assert np.isnan(M.contact_approach(rec, 0.1)["rel_contact_speed_m_s"])
