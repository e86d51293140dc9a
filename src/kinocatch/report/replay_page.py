"""The 3D replay page: one self-contained HTML file that opens from the file system offline.

The page is the replay data of :func:`kinocatch.evaluation.replay.record_replays` as JSON plus
the viewer, ``assets/replay_viewer.js``: ``web/replay/viewer.js`` bundled with three.js into
one classic script (``cd web/replay && npm ci && npm run build``; the bundle is committed, so
neither Node nor the network is needed to write or open the page).  A classic script rather
than ES modules because a browser refuses module imports from ``file://``.
"""

from __future__ import annotations

import json
from pathlib import Path

from kinocatch.io import atomic_file

VIEWER = Path(__file__).with_name("assets") / "replay_viewer.js"


def replay_html(data: dict, title: str = "kinocatch: catches in 3D") -> str:
    """The page for ``data`` (the viewer inlined, the data as JSON)."""
    if not data.get("throws"):
        raise ValueError("replay page: no throws to show")
    if not VIEWER.is_file():
        raise FileNotFoundError(
            f"replay viewer bundle missing: {VIEWER} (build it: cd web/replay && npm ci && "
            "npm run build)"
        )
    # '</' would end the script element early; JSON allows the escaped form
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    viewer = VIEWER.read_text(encoding="utf-8")
    return (
        "<!doctype html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{title}</title>\n</head>\n<body>\n"
        f'<script id="replay-data" type="application/json">{payload}</script>\n'
        f"<script>\n{viewer}\n</script>\n</body>\n</html>\n"
    )


def write_replay_page(path: Path, data: dict) -> Path:
    """Write the page atomically (UTF-8); returns ``path``."""
    html = replay_html(data).encode("utf-8")
    with atomic_file(path) as tmp:
        tmp.write_bytes(html)
    return Path(path)
