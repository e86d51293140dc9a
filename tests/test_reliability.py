"""Same seed, same dataset hash and metrics; missing or corrupted artifacts stop clearly."""

import json

import numpy as np
import pytest
import torch

from kinocatch.manifold import dataset as kd
from kinocatch.manifold.losses import loss_rec, loss_smooth
from kinocatch.methods.scripted import ScriptedMethod
from kinocatch.report import document as report
from kinocatch.runtime.episodes import episode_seeds, run_episodes
from kinocatch.world.objects import make_variants


def _build(params, seeds):
    rec = kd.CommandRecorder(ScriptedMethod(params))
    df = run_episodes(params, rec, seeds, progress=False)
    cfg = params.dataset.model_copy(update={"interpolation": "linear"})
    return df, kd.build(df, rec.arrays(), cfg, list(make_variants(params.objects)))


def test_same_seed_same_dataset_hash_and_metrics(params):
    seeds = episode_seeds(8, 77)
    df1, ds1 = _build(params, seeds)
    df2, ds2 = _build(params, seeds)
    assert len(ds1) > 0
    assert ds1.content_hash() == ds2.content_hash()
    cols = [c for c in df1.columns if c != "plan_latency_ms"]
    assert df1[cols].equals(df2[cols])
    _, ds3 = _build(params, episode_seeds(8, 78))
    assert ds3.content_hash() != ds1.content_hash()


def test_recorded_reference_respects_the_limits(params):
    _, ds = _build(params, episode_seeds(8, 77))
    q, qd = ds.q_qd()
    assert np.abs(qd).max() <= params.env.arm.vel_limit_rad_s + 1e-9


def test_report_stops_on_missing_or_corrupted_metrics(tmp_path):
    with pytest.raises(FileNotFoundError, match="env_check.json"):
        report.build_report(tmp_path)
    (tmp_path / "metrics").mkdir()
    (tmp_path / "metrics" / "env_check.json").write_text("{trunc")
    with pytest.raises(ValueError, match="not valid JSON"):
        report.build_report(tmp_path)


def test_loss_rec_weights_and_loss_smooth():
    x = torch.zeros(2, 4, dtype=torch.float64)
    y = torch.tensor([[1.0, 0, 0, 0], [0, 0, 0, 2.0]], dtype=torch.float64)
    w = torch.tensor([1.0, 1.0, 0.5, 0.5], dtype=torch.float64)
    assert float(loss_rec(x, y, w)) == pytest.approx(((1.0 + 0) / 4 + (0.5 * 4) / 4) / 2)
    line = torch.linspace(0, 1, 10, dtype=torch.float64)[None, :, None].expand(2, 10, 7)
    assert float(loss_smooth(line)) == pytest.approx(0.0, abs=1e-24)
    assert float(loss_smooth(line**2)) > 0
    json.dumps({"ok": True})
