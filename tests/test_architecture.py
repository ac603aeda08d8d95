"""The import graph of ``dmhub``: no cycle between its packages, and no import against the layer order.

Every module under ``backend/dmhub`` is parsed with :mod:`ast` (nothing is imported, so a cycle cannot hide
behind an import error). An import is any ``import``/``from … import`` statement — at module level, inside
a function, or under ``if TYPE_CHECKING`` — an ``importlib.import_module("dmhub.…")`` call with a literal
name, and every literal module name in a ``*_MODULES`` tuple (the lists that name modules to import at
start-up, e.g. ``dmhub.models.MODEL_MODULES``). A module belongs to the top-level package it lives in
(``dmhub/auth/service.py`` → ``auth``; ``dmhub/main.py`` → ``main``; ``dmhub/__init__.py`` is the root,
with ``core``).

:data:`LAYERS` is the documented order (docs/architecture.md): a package may import packages of lower
layers only — never one of a higher layer, never another package of its own layer. A new package must be
placed in it. A failure names the offending edges with file and line.
"""

from __future__ import annotations

import ast
import functools
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1] / "backend" / "dmhub"

#: The layers, lowest first. Packages of one layer do not know each other.
LAYERS: tuple[frozenset[str], ...] = tuple(
    frozenset(layer.split())
    for layer in (
        "core",  # config, db, errors, storage, principal, sqltypes, the command registry (and dmhub/__init__)
        "science",  # pure numpy/scipy
        "ingest figures",  # file formats → recordings; plotly figures of science results
        "audit",  # the audit log every domain writes to (its read routes get their guards from main)
        "auth",  # accounts, sessions, tokens, the policy table, the route requirements
        "projects",  # organisations, projects, memberships, ProjectAccess and require(...)
        "equipment jobs",  # equipment; the job runner, registry and rows
        "measurements health",  # uploads → staging → ingest → recording blobs; /healthz
        "analyses",  # analysis job kinds and their results
        "disturbance_models",  # models, their versions and the version lifecycle
        "requirements dynamics",  # requirement sets; wheel/cryocooler/gyro dynamics
        "compliance budget",  # compliance of model versions against requirements; the system budget
        "model_documents",  # the description document of a model version
        "reviews",  # the review of a version (built on the lifecycle of disturbance_models)
        "demo",  # the demonstration data set
        "models",  # every table (for Alembic and the tests)
        "main cli migrations",  # the composition roots: the app, the command, the migrations
    )
)
ROOT_PACKAGE = "core"  # ``from dmhub import __version__`` depends on dmhub/__init__.py, which imports nothing

#: ``(module, constant)`` lists of module names that are loaded late by design, with the reason.
LATE_BOUND: dict[tuple[str, str], str] = {
    ("dmhub.jobs.registry", "JOB_MODULES"): (
        "the job runner imports the job-kind modules by name when it starts (a plugin list; "
        "DMHUB_EXTRA_JOB_MODULES extends it): jobs never calls into them"
    ),
}


@dataclass(frozen=True)
class Edge:
    source: str  # importing module
    target: str  # imported module
    path: Path
    line: int
    how: str  # "module", "function", "import_module", "<NAME>_MODULES"

    def where(self) -> str:
        return f"{self.path.relative_to(ROOT.parents[1])}:{self.line}"

    def __str__(self) -> str:
        return (
            f"{self.where()}: {self.source} imports {self.target} ({self.how}) — "
            f"{package_of(self.source)} → {package_of(self.target)}"
        )


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def all_modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ROOT_PACKAGE


def _resolve_from(module: str, is_package: bool, node: ast.ImportFrom, modules: dict[str, Path]) -> list[str]:
    if node.level:
        base = module.split(".") if is_package else module.split(".")[:-1]
        base = base[: len(base) - node.level + 1]
        target = ".".join([*base, node.module] if node.module else base)
    else:
        target = node.module or ""
    # ``from dmhub.x import y`` names the submodule dmhub.x.y when there is one
    return [f"{target}.{a.name}" if f"{target}.{a.name}" in modules else target for a in node.names]


class _Imports(ast.NodeVisitor):
    """Collects the ``dmhub`` imports of one module, noting whether each is inside a function."""

    def __init__(self, module: str, path: Path, modules: dict[str, Path]) -> None:
        self.module, self.path, self.modules = module, path, modules
        self.depth = 0
        self.edges: dict[tuple[str, int], Edge] = {}

    def add(self, target: str, node: ast.AST, how: str | None = None) -> None:
        if target == "dmhub" or target.startswith("dmhub."):
            kind = how or ("function" if self.depth else "module")
            line = getattr(node, "lineno", 0)
            self.edges.setdefault((target, line), Edge(self.module, target, self.path, line, kind))

    def visit_FunctionDef(self, node: ast.FunctionDef | ast.AsyncFunctionDef) -> None:
        self.depth += 1
        self.generic_visit(node)
        self.depth -= 1

    visit_AsyncFunctionDef = visit_FunctionDef

    def visit_Import(self, node: ast.Import) -> None:
        for alias in node.names:
            self.add(alias.name, node)

    def visit_ImportFrom(self, node: ast.ImportFrom) -> None:
        for target in _resolve_from(self.module, self.path.name == "__init__.py", node, self.modules):
            self.add(target, node)

    def visit_Call(self, node: ast.Call) -> None:
        func = node.func
        name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
        if name in ("import_module", "__import__") and node.args:
            arg = node.args[0]
            if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                self.add(arg.value, node, "import_module")
        self.generic_visit(node)

    def visit_Assign(self, node: ast.Assign | ast.AnnAssign) -> None:
        targets = node.targets if isinstance(node, ast.Assign) else [node.target]
        for t in targets:
            if (
                isinstance(t, ast.Name)
                and t.id.endswith("_MODULES")
                and (self.module, t.id) not in LATE_BOUND
            ):
                for const in ast.walk(node.value) if node.value is not None else ():
                    if isinstance(const, ast.Constant) and isinstance(const.value, str):
                        self.add(const.value, const, t.id)
        self.generic_visit(node)

    visit_AnnAssign = visit_Assign


def imports_of(module: str, path: Path, modules: dict[str, Path]) -> list[Edge]:
    visitor = _Imports(module, path, modules)
    visitor.visit(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)))
    return list(visitor.edges.values())


@functools.cache
def package_edges() -> tuple[Edge, ...]:
    modules = all_modules()
    return tuple(
        e
        for m, p in modules.items()
        for e in imports_of(m, p, modules)
        if package_of(e.source) != package_of(e.target)
    )


def layer_of(package: str) -> int:
    for i, layer in enumerate(LAYERS):
        if package in layer:
            return i
    raise KeyError(package)


def find_cycles(edges: tuple[Edge, ...]) -> list[list[str]]:
    """The strongly connected components of more than one package (Tarjan), each sorted."""
    graph: dict[str, set[str]] = defaultdict(set)
    for e in edges:
        graph[package_of(e.source)].add(package_of(e.target))
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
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


# --- the tests --------------------------------------------------------------------------------------


def test_the_walker_sees_every_kind_of_import() -> None:
    """The parser itself, on the code it guards: a module-level, a function-level and a start-up list."""
    edges = package_edges()
    hows = {(e.source, e.target, e.how) for e in edges}
    assert ("dmhub.main", "dmhub.core.config", "module") in hows
    assert any(e.source == "dmhub.models" and e.how == "MODEL_MODULES" for e in edges)
    assert len(all_modules()) > 200


def test_every_package_has_a_layer() -> None:
    packages = {package_of(m) for m in all_modules()}
    placed = set().union(*LAYERS)
    assert not packages - placed, (
        f"place these packages in tests/test_architecture.py LAYERS: {packages - placed}"
    )
    assert not placed - packages, f"LAYERS names packages that do not exist: {placed - packages}"
    assert sum(len(layer) for layer in LAYERS) == len(placed), "a package is in two layers"


def test_no_import_cycle_between_packages() -> None:
    edges = package_edges()
    cycles = find_cycles(edges)
    lines = []
    for component in cycles:
        members = set(component)
        lines.append(f"cycle between {', '.join(component)}:")
        lines += [
            f"  {e}" for e in edges if package_of(e.source) in members and package_of(e.target) in members
        ]
    assert not cycles, "\n".join(lines)


def test_packages_import_only_lower_layers() -> None:
    bad = [e for e in package_edges() if layer_of(package_of(e.target)) >= layer_of(package_of(e.source))]
    assert not bad, "imports against the layer order (docs/architecture.md):\n" + "\n".join(
        f"  {e}" for e in sorted(bad, key=lambda e: (e.where(), e.target))
    )


def test_the_late_bound_lists_exist() -> None:
    """An entry of LATE_BOUND that no longer exists would silently excuse a future list of that name."""
    for module, constant in LATE_BOUND:
        tree = ast.parse(all_modules()[module].read_text(encoding="utf-8"))
        names = {
            t.id
            for n in ast.walk(tree)
            if isinstance(n, ast.Assign | ast.AnnAssign)
            for t in (n.targets if isinstance(n, ast.Assign) else [n.target])
            if isinstance(t, ast.Name)
        }
        assert constant in names, f"{module}.{constant} is gone: remove it from LATE_BOUND"
