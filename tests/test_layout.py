"""The package's shape: no import cycle, imports at the top of modules.

The import graph is read from the source (``ast``): an edge A -> B for every module-level
``import`` of an octomj module B by module A (an import of ``octomj.x.y`` also runs the
package ``octomj.x``). Imports under ``if TYPE_CHECKING:`` are annotations only and not
counted. A second graph adds the imports inside functions: the dependencies between
packages go one way in it too (``octomj.warp`` depends on ``octomj.env``, never the
reverse)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import octomj

ROOT = Path(octomj.__file__).parent


def _modules() -> dict[str, Path]:
    out = {}
    for path in ROOT.rglob("*.py"):
        rel = path.relative_to(ROOT.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


MODULES = _modules()


def _package(name: str) -> str:
    return name if MODULES[name].name == "__init__.py" else name.rpartition(".")[0]


def _targets(module: str, node: ast.AST) -> list[str]:
    """The octomj modules an import statement runs (the named ones and their packages)."""
    names = []
    if isinstance(node, ast.Import):
        names = [alias.name for alias in node.names]
    elif isinstance(node, ast.ImportFrom):
        if node.level:
            base = _package(module)
            for _ in range(node.level - 1):
                base = base.rpartition(".")[0]
            base = f"{base}.{node.module}" if node.module else base
        else:
            base = node.module or ""
        names = [base] + [f"{base}.{alias.name}" for alias in node.names]
    # the packages above the importing module are initialised before it runs: not edges
    parts = module.split(".")
    above = {".".join(parts[:k]) for k in range(1, len(parts) + 1)}
    out = []
    for name in names:
        parts = name.split(".")
        for k in range(2, len(parts) + 1):  # the packages it runs on the way
            prefix = ".".join(parts[:k])
            if prefix in MODULES and prefix not in above:
                out.append(prefix)
    return out


def _is_type_checking(node: ast.If) -> bool:
    return isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING"


def _module_level_imports(tree: ast.Module):
    for node in tree.body:
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        elif isinstance(node, ast.If) and not _is_type_checking(node):
            for sub in node.body + node.orelse:
                if isinstance(sub, (ast.Import, ast.ImportFrom)):
                    yield sub
        elif isinstance(node, ast.Try):
            for sub in node.body + [s for h in node.handlers for s in h.body] + node.orelse:
                if isinstance(sub, (ast.Import, ast.ImportFrom)):
                    yield sub


def _all_imports(tree: ast.Module):
    """Every import statement, at any depth (functions, methods, branches), but those under
    ``if TYPE_CHECKING:``."""
    skip = {id(sub) for node in ast.walk(tree) if isinstance(node, ast.If)
            and _is_type_checking(node) for s in node.body for sub in ast.walk(s)}
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)) and id(node) not in skip:
            yield node


def _graph(everywhere: bool = False) -> dict[str, set[str]]:
    """Module -> the octomj modules it imports at module level (``everywhere``: anywhere)."""
    graph = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text())
        nodes = _all_imports(tree) if everywhere else _module_level_imports(tree)
        graph[name] = {t for node in nodes for t in _targets(name, node)}
    return graph


def _top(module: str) -> str:
    """The first-level package (or module) of octomj a module belongs to."""
    parts = module.split(".")
    return ".".join(parts[:2])


def package_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """The first-level packages' graph: an edge P -> Q for any import between their modules."""
    out: dict[str, set[str]] = {}
    for a, deps in graph.items():
        out.setdefault(_top(a), set()).update(_top(b) for b in deps if _top(b) != _top(a))
    return out


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if m.startswith("octomj") and state.get(m) == 1 and m != "octomj":
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def test_the_graph_sees_known_edges():
    graph = _graph()
    assert "octomj.tasks" in graph["octomj.scenarios"]
    assert "octomj.env.physics" in graph["octomj.env.task"]
    assert "octomj.sweep" in graph["octomj.cli"] and "octomj.sweep.results" in graph["octomj.cli"]
    assert "octomj.controllers.base" in graph["octomj.controllers.closed_loop"]
    assert "octomj.controllers" not in graph["octomj.controllers.closed_loop"]


def test_no_import_cycle():
    # the root package imports its submodules (config, plugins, version) by design, and every
    # submodule import runs the root first: edges into "octomj" itself are not cycles
    assert _cycle(_graph()) is None, " -> ".join(_cycle(_graph()))


def test_env_never_imports_warp_even_inside_a_function():
    graph = package_graph(_graph(everywhere=True))
    assert "octomj.env" in graph["octomj.warp"]
    assert "octomj.warp" not in graph["octomj.env"]


def test_packages_depend_one_way_counting_function_level_imports():
    """No cycle between the first-level packages, imports inside functions included; the
    command line (which imports everything) and the root package are left out."""
    graph = package_graph(_graph(everywhere=True))
    leave = {"octomj", "octomj.cli", "octomj.__main__"}
    graph = {a: {b for b in deps if b not in leave} for a, deps in graph.items()
             if a not in leave}
    assert _cycle(graph) is None, " -> ".join(_cycle(graph))


def test_a_planted_function_level_cycle_is_found(tmp_path):
    """Two packages whose modules import each other only inside functions: the graph with
    function-level imports has the cycle, the module-level one does not."""
    a = ast.parse("def f():\n    from octomj.warp import batch\n")
    b = ast.parse("import numpy\n\ndef g():\n    from ..env import physics\n")
    edges = {"octomj.env.physics": {t for n in _all_imports(a)
                                    for t in _targets("octomj.env.physics", n)},
             "octomj.warp.batch": {t for n in _all_imports(b)
                                   for t in _targets("octomj.warp.batch", n)}}
    assert _cycle(package_graph(edges)) is not None
    flat = {"octomj.env.physics": {t for n in _module_level_imports(a)
                                   for t in _targets("octomj.env.physics", n)}}
    assert not flat["octomj.env.physics"]


def test_a_cycle_would_be_found():
    assert _cycle({"octomj.a": {"octomj.b"}, "octomj.b": {"octomj.a"}}) == \
        ["octomj.a", "octomj.b", "octomj.a"]


def test_library_never_imports_the_command_line():
    graph = _graph()
    users = sorted(n for n, deps in graph.items()
                   if "octomj.cli" in deps and n != "octomj.__main__"
                   and not n.startswith("octomj.cli"))
    assert users == []


def test_exceptions_module_is_a_leaf():
    assert not _graph()["octomj.errors"]


def _octomj_imports(path: Path):
    """(module, name) of every ``from octomj... import name`` anywhere in a file."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0 \
                and node.module.split(".")[0] == "octomj":
            for alias in node.names:
                yield node.module, alias.name


SCRIPTS = sorted(p for folder in ("docs", "examples", "tools")
                 for p in (ROOT.parent / folder).glob("*.py"))


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_scripts_import_what_exists(script):
    """The measurement, example and tool scripts name only what the package has (they run
    by hand, so a renamed function would otherwise go unnoticed)."""
    import importlib

    for module, name in _octomj_imports(script):
        mod = importlib.import_module(module)
        if not hasattr(mod, name):
            importlib.import_module(f"{module}.{name}")  # a submodule
