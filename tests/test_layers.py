"""The packages' dependency order, walked over every import (module and function level).

    nets  <-  scenarios  <-  sim  <-  analysis  <-  evo  <-  evo.cli  <-  benchmarks

A module may import from its own layer or the layers to its left, never to its right,
and the modules' import graph has no cycle: an import inside a function only ever saves
start-up time, it never dodges a cycle.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LAYERS = ("nets", "scenarios", "sim", "analysis", "evo", "evo.cli", "benchmarks")


def layer_of(module: str) -> str | None:
    """The layer a dotted module name belongs to (None: outside the project)."""
    if module == "evo.cli" or module.startswith("evo.cli."):
        return "evo.cli"
    top = module.split(".")[0]
    return top if top in LAYERS else None


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def imported_modules(path: Path) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import statement in ``path``; ``from a import
    b`` counts as an import of ``a.b`` when ``a/b`` is a module, else of ``a``."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            for alias in node.names:
                candidate = f"{base}.{alias.name}"
                is_module = (ROOT / Path(*candidate.split("."))).with_suffix(".py").exists() or (
                    ROOT / Path(*candidate.split(".")) / "__init__.py"
                ).exists()
                found.append((node.lineno, candidate if is_module else base))
    return found


def project_modules() -> dict[str, Path]:
    paths = [
        p
        for layer in ("nets", "scenarios", "sim", "analysis", "evo", "benchmarks")
        for p in (ROOT / layer).rglob("*.py")
    ]
    return {module_name(p): p for p in paths}


def upward_imports(modules: dict[str, Path]) -> list[str]:
    rank = {layer: i for i, layer in enumerate(LAYERS)}
    bad = []
    for name, path in modules.items():
        source = layer_of(name)
        for line, target in imported_modules(path):
            target_layer = layer_of(target)
            if target_layer is not None and rank[target_layer] > rank[source]:
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {target} ({target_layer})")
    return bad


def import_cycle(modules: dict[str, Path]) -> list[str] | None:
    """One cycle of the module import graph, or None."""
    graph = {
        name: sorted({t for _, t in imported_modules(path) if t in modules and t != name})
        for name, path in modules.items()
    }
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in graph[node]:
            if state.get(nxt) == 1:
                return stack[stack.index(nxt) :] + [nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in graph:
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_no_import_points_up_the_layer_order():
    assert upward_imports(project_modules()) == []


def test_the_module_import_graph_has_no_cycle():
    cycle = import_cycle(project_modules())
    assert cycle is None, " -> ".join(cycle or [])


def test_the_walk_catches_an_upward_import_inside_a_function(tmp_path, monkeypatch):
    fake = tmp_path / "nets"
    fake.mkdir()
    (fake / "__init__.py").write_text("")
    (fake / "bad.py").write_text("def f():\n    from evo.run import Evolution\n")
    (tmp_path / "evo").mkdir()
    (tmp_path / "evo" / "__init__.py").write_text("")
    (tmp_path / "evo" / "run.py").write_text("import nets.bad\n")
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    modules = {module_name(p): p for p in tmp_path.rglob("*.py")}
    assert upward_imports(modules) == ["nets/bad.py:2 imports evo.run (evo)"]
    assert import_cycle(modules) == ["evo.run", "nets.bad", "evo.run"]
