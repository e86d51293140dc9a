"""The evaluate stage's episode recorder: filmed frames per camera around first contact."""

import numpy as np

from kinocatch.methods.scripted import ScriptedMethod
from kinocatch.report import eval_plots
from kinocatch.world.env import CatchEnv


def _cheap_frames(env) -> None:
    """The filming logic is tested, not the looks: no shadow map and no multisampling, which
    are most of a frame's cost in software rendering (set before the first frame)."""
    env.unwrapped.model.vis.quality.shadowsize = 0
    env.unwrapped.model.vis.quality.offsamples = 0


def test_record_episode_films_each_camera_inside_the_window(params):
    method = ScriptedMethod(params)
    env = CatchEnv(
        params, variants=["sphere_larger"], render_mode="rgb_array", render_size=(48, 40)
    )
    _cheap_frames(env)
    row, rec, frames = eval_plots.record_episode(
        method, env, 5, cameras=("side", "closeup"), window=(-0.06, 0.1)
    )
    t_c = rec["first_contact_t"]
    assert t_c is not None and set(frames) == {"side", "closeup"}
    assert len(frames["side"]) == len(frames["closeup"]) >= 5
    for img, t in frames["closeup"]:
        assert img.shape == (40, 48, 3) and t_c - 0.06 <= t <= t_c + 0.1
    # the close-up sees something other than the scene camera
    assert not np.array_equal(frames["side"][0][0], frames["closeup"][0][0])
    _, _, few = eval_plots.record_episode(method, env, 5, cameras=("side",), n_frames=3)
    assert len(few["side"]) == 3
    assert eval_plots.first_catch(method, env, [5, 6, 7], max_tries=3) in (5, 6, 7, None)
    env.close()


def _synthetic_record(peak: float, t_c: float = 0.5) -> dict:
    t = np.linspace(0.0, 1.0, 501)
    force = peak * np.exp(-(((t - t_c) / 0.004) ** 2))
    return {
        "t": t,
        "force_n": force,
        "rel_speed": np.clip(4.0 - 10.0 * np.maximum(t - t_c, 0), 0.0, None),
        "palm_dist": np.abs(t - t_c),
        "rel_normal": np.zeros_like(t),
        "obj_speed": np.full_like(t, 5.0),
        "obj_vz": np.zeros_like(t),
        "hand": t >= t_c,
        "arm": np.zeros(t.size, bool),
        "floor": np.zeros(t.size, bool),
        "first_contact_t": t_c,
    }


def test_impact_profiles_say_median_and_interquartile_and_stay_nonnegative():
    import matplotlib

    matplotlib.use("Agg")
    records = {m: [_synthetic_record(p) for p in (20.0, 30.0, 40.0)] for m in ("baseline", "ours")}
    fig = eval_plots.impact_profiles_figure(records)
    for ax in fig.axes:
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert labels == ["median", "interquartile range"]
        assert ax.get_ylim()[0] == 0.0
    assert "mean" not in " ".join(a.get_title() for a in fig.axes)
    assert fig.axes[0].get_ylabel() and fig.axes[0].get_xlabel()


def test_catch_sequences_explain_their_markers():
    import matplotlib

    matplotlib.use("Agg")
    frames = [(np.zeros((8, 8, 3), np.uint8), 0.1 * k) for k in range(3)]
    fig = eval_plots.catch_sequences_figure([("ours", 1, frames, True)])
    assert any("palm site" in t.get_text() for t in fig.texts)


def test_object_variant_titles_do_not_overlap(params):
    import matplotlib

    matplotlib.use("Agg")
    from kinocatch.report.plotting import object_variants_figure

    fig = object_variants_figure(params, 16, 16)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    boxes = [a.title.get_window_extent(r) for a in fig.axes]
    images = [a.get_window_extent(r) for a in fig.axes]
    for tb in boxes:
        for ib in images:
            overlap = min(tb.y1, ib.y1) - max(tb.y0, ib.y0)
            xo = min(tb.x1, ib.x1) - max(tb.x0, ib.x0)
            assert overlap <= 0.5 or xo <= 0, "a title overlaps an image"


def test_scripted_episode_films_only_the_steps_asked_for(params):
    from kinocatch.control.interceptor import run_scripted_episode

    env = CatchEnv(
        params, variants=["sphere_larger"], render_mode="rgb_array", render_size=(32, 24)
    )
    _cheap_frames(env)
    every: list = []
    info = run_scripted_episode(env, params.scripted, seed=5, frames=every)
    assert info["n_steps"] == len(every)
    some: list = []
    run_scripted_episode(env, params.scripted, seed=5, frames=some, film_steps={2, 7})
    assert len(some) == 2
    assert np.array_equal(some[0], every[2]) and np.array_equal(some[1], every[7])
    env.close()
