"""The package's import graph, read from the source (no imports executed).

Used by ``tests/test_architecture.py`` (layering, cycles, module size, DVC dependencies) and by
``python tests/architecture.py --write-dvc-deps``, which rewrites each notebook stage's
``src/kinocatch`` dependencies in ``dvc.yaml`` from the imports its notebook reaches.
"""

from __future__ import annotations

import ast
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "src" / "kinocatch"

# layers, lowest first: a module may import its own layer and the ones below
LAYERS = [
    {"kinocatch", "kinocatch.io", "kinocatch.params", "kinocatch.artifacts"},
    {"kinocatch.world"},
    {"kinocatch.control"},
    {"kinocatch.runtime"},
    {"kinocatch.learn"},
    {"kinocatch.manifold"},
    {"kinocatch.methods"},
    {"kinocatch.evaluation"},
    {"kinocatch.report"},
    {"kinocatch.notebook", "kinocatch.cli", "kinocatch.__main__"},
]


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PKG.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PKG.rglob("*.py"))}


def layer(mod: str) -> int:
    for k, names in enumerate(LAYERS):
        for n in names:
            if mod == n or (n != "kinocatch" and mod.startswith(n + ".")):
                return k
    raise KeyError(f"{mod} is in no layer")


def imports_of_source(text: str, known: dict[str, Path], package: str = "") -> set[str]:
    """kinocatch modules imported anywhere in ``text`` (module level or inside functions)."""
    out = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        else:
            continue
        for n in names:
            if n.split(".")[0] != "kinocatch":
                continue
            while n not in known and "." in n:
                n = n.rsplit(".", 1)[0]
            if n in known:
                out.add(n)
    return out


def graph() -> dict[str, set[str]]:
    known = modules()
    return {m: imports_of_source(p.read_text(), known) - {m} for m, p in known.items()}


def with_parents(mods: set[str]) -> set[str]:
    """Importing ``a.b.c`` runs ``a`` and ``a.b`` first."""
    out = set(mods)
    for m in mods:
        parts = m.split(".")
        out |= {".".join(parts[:k]) for k in range(1, len(parts))}
    return out


def closure(start: set[str], g: dict[str, set[str]]) -> set[str]:
    seen, todo = set(), list(with_parents(start))
    while todo:
        m = todo.pop()
        if m in seen:
            continue
        seen.add(m)
        todo += list(with_parents(g[m]) - seen)
    return seen


def notebook_imports(path: Path) -> set[str]:
    nb = json.loads(path.read_text())
    src = "\n".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "code")
    return imports_of_source(src, modules())


def entry_modules(cmd: str) -> set[str] | None:
    """The modules a stage command starts from (None: it runs no kinocatch code)."""
    words = cmd.split()
    nb = next((w for w in words if w.endswith(".ipynb")), None)
    if nb:  # papermill runs the notebook through kinocatch.notebook
        return notebook_imports(ROOT / nb) | {"kinocatch.notebook"}
    if "-m" in words:
        mod = words[words.index("-m") + 1]
        known = modules()
        return {f"{mod}.__main__" if f"{mod}.__main__" in known else mod}
    return None


def stage_deps(cmd: str) -> list[str]:
    """What of ``src/kinocatch`` a stage command runs, sorted: each subpackage it imports
    from as its folder, each top-level module as its file."""
    known, g = modules(), graph()
    mods = closure(entry_modules(cmd) or set(), g)
    out = set()
    for m in mods:
        rel = known[m].relative_to(ROOT)
        out.add(str(rel.parents[len(rel.parts) - 4]) if len(rel.parts) > 3 else str(rel))
    return sorted(out)


def write_dvc_deps() -> None:
    """Replace the src/kinocatch entries of every notebook stage's deps in dvc.yaml."""
    import yaml

    path = ROOT / "dvc.yaml"
    lines = path.read_text().splitlines(keepends=True)
    stages = yaml.safe_load("".join(lines))["stages"]
    out, stage, in_deps = [], None, False
    for line in lines:
        s = line.strip()
        if line.startswith("  ") and not line.startswith("   ") and s.endswith(":"):
            stage = s[:-1]
        if s == "deps:":
            in_deps = True
            out.append(line)
            st = stages.get(stage, {})
            cmd = st.get("cmd") or st.get("do", {}).get("cmd", "")
            if entry_modules(cmd) is not None:
                ind = line[: len(line) - len(line.lstrip())] + "  "
                out += [f"{ind}- {d}\n" for d in stage_deps(cmd)]
            continue
        if in_deps and s.startswith("- src/kinocatch/"):
            continue  # replaced above
        if in_deps and not s.startswith("- "):
            in_deps = False
        out.append(line)
    path.write_text("".join(out))


if __name__ == "__main__" and "--write-dvc-deps" in sys.argv:
    write_dvc_deps()
