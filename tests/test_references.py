"""The docs and docstrings name only what exists: repository paths, kinocatch modules and the
names in them, and git tags."""

import re
import subprocess

from architecture import ROOT, modules

MODS = modules()
TICK = re.compile(r"`([^`\n]+)`")
PATHLIKE = re.compile(r"^[\w.\-]+(/[\w.\-@]*)+/?$")
ROLE = re.compile(
    r":(?:mod|func|class|meth|data|attr):`~?(kinocatch\.[\w.]+)`|``(kinocatch\.[\w.]+)``"
)
DOCS = [ROOT / "README.md", ROOT / "REPORT.md", *sorted((ROOT / "docs").rglob("*.md"))]


def _named_in(module: str, name: str) -> bool:
    return re.search(rf"\b{re.escape(name)}\b", MODS[module].read_text()) is not None


def dotted_exists(tok: str) -> bool:
    """``kinocatch.a.b[.name[.attr]]``: the longest module prefix exists and names the next part."""
    parts = tok.rstrip(".").split(".")
    for k in range(len(parts), 0, -1):
        mod = ".".join(parts[:k])
        if mod in MODS:
            return k == len(parts) or _named_in(mod, parts[k])
    return False


IGNORED = {
    line.strip().strip("/")
    for line in (ROOT / ".gitignore").read_text().splitlines()
    if line.strip() and not line.startswith("#")
}


def path_exists(tok: str, page) -> bool:
    if tok.split("/")[0] in IGNORED:  # a folder the runs make (runs/, checkpoints/)
        return True
    bases = [ROOT, page.parent, ROOT / "src" / "kinocatch"]
    exts = ("", ".png", ".json", ".csv", ".md", ".py")  # a figure or file named by its stem
    return any((b / (tok + e)).exists() for b in bases for e in exts)


def broken_references() -> list[str]:
    bad = []
    tags = set(
        subprocess.run(
            ["git", "tag", "-l"], cwd=ROOT, capture_output=True, text=True
        ).stdout.split()
    )
    for page in DOCS:
        text = page.read_text()
        for m in TICK.finditer(text):
            tok = m.group(1).strip()
            if any(c in tok for c in "<>*${} ()") or tok.startswith(("http", "/", "..")):
                continue  # a pattern, a command, a placeholder
            if tok.startswith("kinocatch.") and not dotted_exists(tok):
                bad.append(f"{page.name}: module or name `{tok}`")
            elif "/" in tok and PATHLIKE.match(tok) and not path_exists(tok, page):
                bad.append(f"{page.name}: path `{tok}`")
        for m in re.finditer(r"\btag `([^`]+)`", text):
            if m.group(1) not in tags:
                bad.append(f"{page.name}: git tag `{m.group(1)}`")
    for f in sorted((ROOT / "src").rglob("*.py")):
        for m in ROLE.finditer(f.read_text()):
            tok = m.group(1) or m.group(2)
            if not dotted_exists(tok):
                bad.append(f"{f.relative_to(ROOT)}: `{tok}`")
    return bad


def test_docs_and_docstrings_name_only_what_exists():
    bad = broken_references()
    assert not bad, "\n".join(bad)


def test_the_check_finds_a_broken_reference(tmp_path, monkeypatch):
    page = tmp_path / "page.md"
    page.write_text("see `studies/no_such_study.py`, `kinocatch.world.nope` and tag `nope`\n")
    monkeypatch.setattr(__import__(__name__), "DOCS", [page])
    bad = broken_references()
    assert any("no_such_study" in b for b in bad)
    assert any("kinocatch.world.nope" in b for b in bad)
    assert any("git tag" in b for b in bad)
