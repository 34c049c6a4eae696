"""The README's architecture statements, checked on the source (every import, also those inside
functions): no library module imports ``havmj.cli``, and the dependencies between modules have no
cycle but the documented facade ``havmj.mjcf.read`` over ``havmj.mjcf_read``."""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("havmj", "analytics")
#: The one allowed two-way pair: ``havmj.mjcf.read`` imports ``mjcf_read``, which reuses mjcf's names.
FACADES = {frozenset({"havmj.mjcf", "havmj.mjcf_read"})}


def _modules() -> dict[str, Path]:
    out = {}
    for package in PACKAGES:
        for path in (ROOT / package).rglob("*.py"):
            name = ".".join(path.relative_to(ROOT).with_suffix("").parts)
            out[name.removesuffix(".__init__")] = path
    return out


def _imports(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the package modules it imports (``from a.b import c`` counts ``a.b.c`` if a module)."""

    def known(name: str) -> str | None:
        while name and name not in modules:
            name = name.rpartition(".")[0]
        return name or None

    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                deps |= {known(a.name) for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                deps |= {known(f"{node.module}.{a.name}") for a in node.names}
        graph[name] = {d for d in deps if d and d != name}
    return graph


def test_no_library_module_imports_the_cli():
    graph = _imports(_modules())
    library = [m for m in graph if not m.startswith("havmj.cli") and m != "havmj.__main__"]
    offenders = sorted(m for m in library if any(d.startswith("havmj.cli") for d in graph[m]))
    assert offenders == []


def test_dependencies_have_no_cycle_but_the_documented_facade():
    graph = _imports(_modules())
    skip = {"havmj", "analytics", "havmj.__main__"}  # package inits re-export; the entry point
    edges = {
        m: {d for d in deps if d not in skip and frozenset({m, d}) not in FACADES}
        for m, deps in graph.items()
        if m not in skip and not m.startswith("havmj.cli")
    }
    cycles = []
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for d in sorted(edges.get(m, ())):
            if state.get(d) == 1:
                cycles.append([*path[path.index(d) :], d] if d in path else [m, d])
            elif d not in state:
                visit(d, [*path, d])
        state[m] = 2

    for m in sorted(edges):
        if m not in state:
            visit(m, [m])
    assert cycles == []
