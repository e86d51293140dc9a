"""Benchmark: the 3D replay page in headless Chromium (software WebGL, no GPU).

    python benchmarks/replay_page.py [--page figures/replay.html] [--loads 5] [--play-s 3]

Measures the page's size, its load time from the file system (navigation to the viewer ready,
the median of ``--loads`` fresh loads) and its frame rate while playing (frames drawn per second
over ``--play-s`` seconds at 1x after ``--warm-s`` seconds of playing, the median of the same
loads), at a 1280 x 800 window, with the resolution scale the viewer settled on (it lowers its
rendering resolution while playing when frames are slow, down to half), and the frame rate
again at a 640 x 400 window (half the loads); then, in one more load, what a frame costs the
viewer itself and the frame rate with the 3D canvas hidden (:func:`diagnose`).  Saves a still
of the page (figures/replay.png, the README's picture of it) and writes
benchmarks/results/replay_page.json.
"""

from __future__ import annotations

import argparse
import platform
import time
from pathlib import Path

import numpy as np

from kinocatch.io import atomic_file, write_json
from kinocatch.params import REPO_ROOT
from kinocatch.report.browser import chromium_path, open_page

WIDTH, HEIGHT = 1280, 800
SMALL = (640, 400)  # a half-size window: how the frame rate scales with the pixels drawn


READY = "window.replay && window.replay.ready"


def fps_playing(pg, warm_s: float, play_s: float) -> float:
    """Frames drawn per second over ``play_s`` s of playing, after ``warm_s`` s of it."""
    pg.evaluate("window.replay.setPlaying(true)")
    pg.wait_for_timeout(int(1000 * warm_s))
    f0 = pg.evaluate("window.replay.state().frames")
    w0 = time.perf_counter()
    pg.wait_for_timeout(int(1000 * play_s))
    return (pg.evaluate("window.replay.state().frames") - f0) / (time.perf_counter() - w0)


def measure(
    page: Path, play_s: float, still: Path | None, warm_s: float = 2.0, size=(WIDTH, HEIGHT)
) -> dict:
    t0 = time.perf_counter()
    with open_page(page, *size) as (pg, messages):
        pg.wait_for_function(READY, timeout=30000)
        load_s = time.perf_counter() - t0
        nav_ms = pg.evaluate("performance.now()")  # since navigation started
        if still is not None:
            st = pg.evaluate("window.replay.state()")
            pg.evaluate(f"window.replay.setTime({st['t0']} + 0.62 * ({st['t1']} - {st['t0']}))")
            png = pg.screenshot()
            with atomic_file(still) as tmp:
                tmp.write_bytes(png)
        pg.evaluate("window.replay.setTime(window.replay.state().t0)")
        fps = fps_playing(pg, warm_s, play_s)
        scale = pg.evaluate("window.replay.state().scale")
        errors = [m for m in messages if m[0] in ("error", "pageerror")]
    return {
        "load_s": load_s,
        "ready_after_navigation_ms": nav_ms,
        "fps": fps,
        "scale": scale,
        "errors": errors,
    }


DRAW_MS = """() => {
  const gl = document.getElementById("view").getContext("webgl2");
  const st = window.replay.state();
  const n = 40, ms = [];
  for (let k = 0; k < n; k++) {
    const a = performance.now();
    window.replay.setTime(st.t0 + (k / n) * (st.t1 - st.t0));
    gl.finish();
    ms.push(performance.now() - a);
  }
  ms.sort((x, y) => x - y);
  return ms[n >> 1];
}"""


def diagnose(page: Path, play_s: float, warm_s: float) -> dict:
    """Where a slow frame's time goes: the viewer's own work for one frame at full resolution
    (the scene's draw calls and the trace, the GPU finished: median of 40 synchronous draws),
    and the frame rate while playing with the 3D canvas hidden (everything but showing it)."""
    with open_page(page, WIDTH, HEIGHT) as (pg, _):
        pg.wait_for_function(READY, timeout=30000)
        draw_ms = pg.evaluate(DRAW_MS)
        pg.evaluate("document.getElementById('view').style.visibility = 'hidden'")
        fps = fps_playing(pg, warm_s, play_s)
    return {"draw_ms_full_resolution": draw_ms, "fps_3d_canvas_hidden": fps}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--page", default=str(REPO_ROOT / "figures" / "replay.html"))
    ap.add_argument("--loads", type=int, default=5)
    ap.add_argument("--play-s", type=float, default=3.0)
    ap.add_argument("--warm-s", type=float, default=2.0)
    ap.add_argument("--still", default=str(REPO_ROOT / "figures" / "replay.png"))
    args = ap.parse_args()
    page = Path(args.page)
    runs = [
        measure(page, args.play_s, Path(args.still) if k == 0 and args.still else None, args.warm_s)
        for k in range(args.loads)
    ]
    small = [
        measure(page, args.play_s, None, args.warm_s, SMALL) for _ in range(max(1, args.loads // 2))
    ]
    out = {
        "machine": f"{platform.node()} ({platform.processor() or platform.machine()}), "
        f"{__import__('os').cpu_count()} CPUs",
        "browser": chromium_path(),
        "window": [WIDTH, HEIGHT],
        "page_bytes": page.stat().st_size,
        "viewer_bytes": (REPO_ROOT / "src/kinocatch/report/assets/replay_viewer.js").stat().st_size,
        "load_s_median": float(np.median([r["load_s"] for r in runs])),
        "ready_after_navigation_ms_median": float(
            np.median([r["ready_after_navigation_ms"] for r in runs])
        ),
        "fps_median": float(np.median([r["fps"] for r in runs])),
        "scale_median": float(np.median([r["scale"] for r in runs])),
        "runs": runs,
        "small_window": list(SMALL),
        "small_fps_median": float(np.median([r["fps"] for r in small])),
        "small_scale_median": float(np.median([r["scale"] for r in small])),
        "small_runs": small,
        "diagnosis": diagnose(page, args.play_s, args.warm_s),
        "targets": {"load_s": 2.0, "fps": 30.0, "page_bytes": 5_000_000},
    }
    print(f"page {out['page_bytes'] / 1e6:.2f} MB (viewer {out['viewer_bytes'] / 1e6:.2f} MB)")
    print(
        f"load {out['load_s_median']:.2f} s (browser start included), viewer ready "
        f"{out['ready_after_navigation_ms_median']:.0f} ms after navigation; "
        f"{out['fps_median']:.1f} fps playing at {out['scale_median']:.2f} of full "
        f"resolution (median of {len(runs)}); at {SMALL[0]} x {SMALL[1]}: "
        f"{out['small_fps_median']:.1f} fps at {out['small_scale_median']:.2f}"
    )
    dg = out["diagnosis"]
    print(
        f"one frame's draw calls: {dg['draw_ms_full_resolution']:.1f} ms at full resolution; "
        f"{dg['fps_3d_canvas_hidden']:.1f} fps playing with the 3D canvas hidden"
    )
    if any(r["errors"] for r in runs):
        print("console errors:", [r["errors"] for r in runs])
    write_json(REPO_ROOT / "benchmarks" / "results" / "replay_page.json", out)


if __name__ == "__main__":
    main()
