"""The architecture, checked: layers import only the layers before them, no import cycles (lazy
imports included), no private names across modules, and no drawing library outside render/.

Layers, in order: the base (``bsviz.errors``, ``bsviz.files``, the package itself), ``geometry``
(mathematics), ``figures`` (figures as data), ``render`` (pixels), ``app`` (the application), and
on top ``bsviz.api``, the public facade (``bsviz.figure``, ``bsviz.render``, ``bsviz.curve_scene``)
that may use them all.

The package ``bsviz/__init__.py`` re-exports the mathematics, so it counts as geometry, with one
exception: it may import the facade ``bsviz.api``, and only inside its module ``__getattr__``
(lazily, on first use of a facade name), so that ``import bsviz`` loads the mathematics alone.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PKG = ROOT / "bsviz"
LAYERS = ["base", "geometry", "figures", "render", "app", "api"]
FACADE = "bsviz.api"
DRAWING = ("matplotlib", "pyvista", "vtk", "vtkmodules", "PIL", "imageio", "trame")


def module_name(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PKG.rglob("*.py"))}


def layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in LAYERS else "base"


def imports(path: Path):
    """Every bsviz module that ``path`` imports, at any depth in the file, with the names."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("bsviz"):
                    yield alias.name, []
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("bsviz"):
            names = [a.name for a in node.names]
            for name in names:  # ``from bsviz.figures import style`` imports a module
                if f"{node.module}.{name}" in MODULES:
                    yield f"{node.module}.{name}", []
            yield node.module, names


def graph() -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {m: set() for m in MODULES}
    for module, path in MODULES.items():
        for target, _ in imports(path):
            if target in MODULES and target != module:
                edges[module].add(target)
    return edges


def test_no_import_cycles():
    edges = graph()
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for n in sorted(edges[m]):
            if state.get(n) == 1:
                cycle = stack[stack.index(n) :] + [n]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if n not in state:
                visit(n)
        stack.pop()
        state[m] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m)


@pytest.mark.parametrize("module", sorted(MODULES))
def test_layers_import_only_earlier_layers(module):
    # the package itself is the public API: it re-exports the mathematics
    mine = LAYERS.index("geometry" if module == "bsviz" else layer(module))
    for target, _ in imports(MODULES[module]):
        if module == "bsviz" and target == FACADE:
            continue  # allowed lazily: see test_package_reaches_the_facade_only_lazily
        if target in MODULES and target != "bsviz":
            assert LAYERS.index(layer(target)) <= mine, (
                f"{module} ({layer(module)}) imports {target}"
            )


def test_package_reaches_the_facade_only_lazily():
    tree = ast.parse((PKG / "__init__.py").read_text())
    lazy = set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == "__getattr__":
            lazy |= {id(n) for n in ast.walk(node)}
    found = 0
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        if FACADE in names:
            found += 1
            assert id(node) in lazy, f"bsviz/__init__.py imports {FACADE} outside __getattr__"
    assert found, "bsviz.figure/render come from the facade"
    code = "import json, sys, bsviz; print(json.dumps([m for m in sys.modules if 'bsviz.' in m]))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = json.loads(out.stdout)
    assert all(layer(m) in ("base", "geometry") for m in loaded), loaded


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_private_names_across_modules(module):
    for target, names in imports(MODULES[module]):
        private = [n for n in names if n.startswith("_") and n != "__version__"]
        assert not private, f"{module} imports private {private} from {target}"


def test_lessons_use_only_the_public_api():
    """Lessons import ``bsviz``, ``bsviz.geometry.*`` and ``bsviz.figures.*`` at module level;
    only their ``__main__`` block may start the app."""
    for path in sorted((ROOT / "lessons").glob("*.py")):
        tree = ast.parse(path.read_text())
        for node in tree.body:
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("bsviz"):
                assert layer(node.module) in ("base", "geometry", "figures"), (
                    f"{path.name} imports {node.module}"
                )
                assert not any(a.name.startswith("_") for a in node.names), path.name


def test_nothing_outside_render_pulls_in_a_drawing_library():
    outside = [m for m in MODULES if layer(m) not in ("render", "app")]
    outside += ["bsviz.app.lessons", "bsviz.app.cache"]
    code = (
        "import importlib, sys\n"
        f"for m in {outside!r}: importlib.import_module(m)\n"
        f"bad = sorted(m for m in sys.modules if m.split('.')[0] in {DRAWING!r})\n"
        "print(','.join(bad))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "", f"drawing libraries imported: {out.stdout.strip()}"
