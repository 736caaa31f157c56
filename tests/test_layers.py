"""fl/ in three layers, each importing only downward: the engine imports neither experiments
nor the command line, experiments do not import the command line, and no two modules of
fl/ import each other, however indirectly (imports inside functions count; those only a
type checker reads do not)."""

from __future__ import annotations

import ast
from pathlib import Path

FL = Path(__file__).resolve().parents[1] / "fl"
#: a layer -> the layers it must not import
FORBIDDEN = {"engine": ("experiments", "cli"), "experiments": ("cli",)}


def _module(path: Path) -> str:
    parts = list(path.relative_to(FL.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _runtime_nodes(tree: ast.AST) -> list[ast.AST]:
    """Every node outside ``if TYPE_CHECKING:`` blocks."""
    out, stack = [], [tree]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and getattr(node.test, "id", getattr(node.test, "attr", None)) == "TYPE_CHECKING":
            stack.extend(node.orelse)
            continue
        out.append(node)
        stack.extend(ast.iter_child_nodes(node))
    return out


def import_graph() -> dict[str, set[str]]:
    """module -> the fl modules it imports (``fl.engine.server`` and so on)."""
    files = {_module(p): p for p in FL.rglob("*.py")}
    graph: dict[str, set[str]] = {m: set() for m in files}
    for module, path in files.items():
        package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
        for node in _runtime_nodes(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")[: len(package.split(".")) - node.level + 1]
                    target = ".".join(base + ([node.module] if node.module else []))
                elif (node.module or "").startswith("fltp.fl"):
                    target = node.module[len("fltp."):]
                else:
                    continue
                names = [target, *(f"{target}.{a.name}" for a in node.names)]
            elif isinstance(node, ast.Import):
                names = [a.name[len("fltp."):] for a in node.names if a.name.startswith("fltp.fl")]
            else:
                continue
            graph[module] |= {n for n in names if n in files and n != module}
    return graph


def _layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def test_layers_import_only_downward():
    wrong = sorted(f"{m} imports {t}" for m, targets in import_graph().items() for t in targets
                   if _layer(t) in FORBIDDEN.get(_layer(m), ()))
    assert not wrong, "imports against the layering:\n" + "\n".join(wrong)


def test_every_module_sits_in_a_layer():
    loose = sorted(m for m in import_graph() if m != "fl" and _layer(m) not in ("engine", "experiments", "cli"))
    assert not loose, f"modules outside fl/engine, fl/experiments and fl/cli: {loose}"


def strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's components of more than one module."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_cycles():
    cycles = strongly_connected(import_graph())
    assert not cycles, "modules that import each other: " + "; ".join(" <-> ".join(c) for c in cycles)


def test_the_check_finds_a_cycle_and_a_wrong_way_import():
    graph = {"fl.engine.a": {"fl.engine.b"}, "fl.engine.b": {"fl.engine.a", "fl.experiments.c"},
             "fl.experiments.c": set()}
    assert strongly_connected(graph) == [["fl.engine.a", "fl.engine.b"]]
    assert [t for t in graph["fl.engine.b"] if _layer(t) in FORBIDDEN["engine"]] == ["fl.experiments.c"]
