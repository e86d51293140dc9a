"""Opening a page of the project in a real browser: Debian's Chromium, headless, driven by
Playwright (no browser download: the system one, ``/usr/bin/chromium``, or ``$CHROMIUM``).

The flags keep Chromium off the network (the page must work offline) and give WebGL a software
renderer (SwiftShader) where there is no GPU.  Used by the replay page's browser test, its
benchmark (load time, frame rate) and the README's still of it.
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
)


def chromium_path() -> str:
    """The Chromium executable: ``$CHROMIUM``, else ``chromium`` on the PATH."""
    path = os.environ.get("CHROMIUM") or shutil.which("chromium")
    if not path:
        raise FileNotFoundError(
            "no Chromium found: install Debian's package (make setup does: apt-get install "
            "chromium) or point $CHROMIUM at one"
        )
    return path


@contextmanager
def open_page(path: Path, width: int = 1280, height: int = 800) -> Iterator[tuple[object, list]]:
    """``(page, messages)`` for ``path`` opened from the file system; ``messages`` collects
    ``(kind, text)`` of every console message and uncaught page error as they come."""
    from playwright.sync_api import sync_playwright

    path = Path(path).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"no page at {path}")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium_path(), args=list(CHROMIUM_FLAGS))
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            messages: list[tuple[str, str]] = []
            page.on("console", lambda m: messages.append((m.type, m.text)))
            page.on("pageerror", lambda e: messages.append(("pageerror", str(e))))
            page.goto(path.as_uri())
            yield page, messages
        finally:
            browser.close()
