"""Numbers in the docs that stay true by themselves.

A number in ``README.md`` or ``docs/*.md`` is written between two HTML comments that say where
it comes from::

    the policy catches <!--v metrics/train.json:test_success_rate:.1%-->85.0 %<!--/v--> of ...

``FILE`` is a JSON file or ``params.yaml`` (relative to the repository root), ``KEY`` a dotted
path into it (list items by index), ``FORMAT`` a Python format spec, optionally prefixed by a
scale such as ``x1000:`` (seconds shown as milliseconds).  A percent format prints a space
before its sign.  :func:`sync_values` rewrites every such value from its source;
``python -m kinocatch.report --sync-readme`` applies it to the README and docs, and a test fails
when a committed page differs from its sources.  Whole blocks (Table I, the claims table) are
copied between ``<!-- NAME:start -->`` / ``<!-- NAME:end -->`` markers.
"""

from __future__ import annotations

import json
import re
from functools import cache
from pathlib import Path

import yaml

VALUE_RE = re.compile(
    r"<!--v (?P<src>[^:>]+):(?P<key>[^:>]+):(?P<fmt>[^>]*?)-->(?P<val>.*?)<!--/v-->"
)


@cache
def _load(path: Path, mtime: float):
    text = path.read_text()
    return yaml.safe_load(text) if path.suffix in (".yaml", ".yml") else json.loads(text)


def lookup(root: Path, src: str, key: str):
    """The value at dotted ``key`` of ``src`` (a JSON or YAML file under ``root``)."""
    path = root / src
    if not path.is_file():
        raise FileNotFoundError(f"documented value from {src}: file missing")
    cur = _load(path, path.stat().st_mtime)
    for part in key.split("."):
        if isinstance(cur, list):
            cur = cur[int(part)]
        elif isinstance(cur, dict) and part in cur:
            cur = cur[part]
        else:
            raise KeyError(f"documented value {src}:{key}: no '{part}'")
    return cur


def format_value(v, fmt: str) -> str:
    scale = 1.0
    m = re.match(r"x([0-9.e+-]+):(.*)", fmt)
    if m:
        scale, fmt = float(m.group(1)), m.group(2)
    if v is None:
        return "-"
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        v = v * scale if scale != 1.0 else v
        s = format(v, fmt)
        return s[:-1] + " %" if fmt.endswith("%") else s
    return format(v, fmt) if fmt else str(v)


def sync_values(text: str, root: Path) -> str:
    """``text`` with every marked value rewritten from its source."""

    def sub(m: re.Match) -> str:
        v = lookup(root, m.group("src").strip(), m.group("key").strip())
        new = format_value(v, m.group("fmt"))
        return f"<!--v {m.group('src')}:{m.group('key')}:{m.group('fmt')}-->{new}<!--/v-->"

    return VALUE_RE.sub(sub, text)


def sync_block(text: str, name: str, content: str) -> str:
    """``text`` with the lines between the ``name`` markers replaced by ``content``."""
    start, end = f"<!-- {name}:start -->", f"<!-- {name}:end -->"
    if text.count(start) != 1 or text.count(end) != 1:
        raise ValueError(f"expected exactly one pair of '{name}' markers")
    head, rest = text.split(start)
    _, tail = rest.split(end)
    return f"{head}{start}\n{content.strip()}\n{end}{tail}"
