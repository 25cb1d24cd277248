"""The shape of the Python code, read with ast (nothing is imported): no import circle in
granular_validation or in benchmarks/, no private name (a leading underscore) imported or
used across modules, no ``sys.path`` edit anywhere in the repository, and every
``__init__.py`` of the package an index of the modules it holds."""

from __future__ import annotations

import ast
import subprocess
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from granular_validation.core.paths import PROJECT_DIR

PACKAGE = PROJECT_DIR / "validation" / "granular_validation"


def tracked_python_files() -> list[Path]:
    """The repository's Python files (git's tracked and untracked-but-not-ignored ones)."""
    out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard",
                          "*.py"], cwd=PROJECT_DIR, capture_output=True, text=True, check=True)
    return [PROJECT_DIR / line for line in out.stdout.splitlines()
            if (PROJECT_DIR / line).is_file()]


@dataclass(frozen=True)
class Module:
    """A Python file and the dotted name it is imported by."""

    path: Path
    name: str

    @property
    def package(self) -> str:
        """The package a relative import of this module starts from."""
        return self.name if self.path.name == "__init__.py" else self.name.rpartition(".")[0]

    def tree(self) -> ast.Module:
        return ast.parse(self.path.read_text(), filename=str(self.path))


def package_modules() -> dict[str, Module]:
    """Every module of granular_validation by its dotted name."""
    found = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        found[name] = Module(path, name)
    return found


def folder_modules(folder: Path) -> dict[str, Module]:
    """The scripts of a folder run as ``python folder/x.py``: each imports its siblings
    by their bare names (the script's folder is first on sys.path)."""
    return {p.stem: Module(p, p.stem) for p in sorted(folder.glob("*.py"))}


def imported(module: Module, known: dict[str, Module]) -> Iterator[tuple[ast.AST, str, str | None]]:
    """(node, module imported, name imported from it or None) for every import of
    ``module`` that resolves to one of ``known``, at any depth (deferred imports and
    those under TYPE_CHECKING count: they are dependencies all the same)."""
    for node in ast.walk(module.tree()):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in known:
                    yield node, alias.name, None
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = module.package.split(".")
                base = base[:len(base) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                if submodule in known:
                    yield node, submodule, None
                elif source in known:
                    yield node, source, alias.name


def dependencies(modules: dict[str, Module]) -> dict[str, set[str]]:
    """The import graph: each module to the modules it imports (itself left out)."""
    return {name: {target for _, target, _ in imported(m, modules) if target != name}
            for name, m in modules.items()}


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The import circles of a graph: its strongly connected components of more than one
    module (Tarjan's algorithm), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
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


def is_private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def private_uses(module: Module, known: dict[str, Module]) -> list[str]:
    """Private names of another module that ``module`` imports (``from m import _x``) or
    reads (``m._x``, ``m`` bound to another module), with their line numbers."""
    problems = []
    bound: set[str] = set()
    for node, target, name in imported(module, known):
        if target == module.name:
            continue
        if name is not None and is_private(name):
            problems.append(f"{module.path.name}:{node.lineno}: imports {name} of {target}")
        if isinstance(node, ast.Import):
            bound.update(a.asname or a.name.partition(".")[0] for a in node.names)
        else:
            bound.update(a.asname or a.name for a in node.names
                         if name is None or a.name == name)
    for node in ast.walk(module.tree()):
        if (isinstance(node, ast.Attribute) and is_private(node.attr)
                and isinstance(node.value, ast.Name) and node.value.id in bound):
            problems.append(f"{module.path.name}:{node.lineno}: uses "
                            f"{node.value.id}.{node.attr}")
    return problems


def test_no_import_circle_in_the_package() -> None:
    """granular_validation's modules import one another without a circle, counting the
    imports made inside functions and under TYPE_CHECKING."""
    assert circles(dependencies(package_modules())) == []


def test_no_import_circle_in_the_benchmarks() -> None:
    """benchmarks/*.py import one another without a circle."""
    assert circles(dependencies(folder_modules(PROJECT_DIR / "benchmarks"))) == []


def test_circle_finder_finds_a_circle() -> None:
    """The check above can fail: a graph a -> b -> c -> a, c -> d has the circle a, b, c."""
    assert circles({"a": {"b"}, "b": {"c"}, "c": {"a", "d"}, "d": set()}) == [["a", "b", "c"]]


def scopes() -> list[dict[str, Module]]:
    """Every Python file of the repository with the modules its imports can name: the
    package's (for the package, the tests and the benchmarks) and its own folder's."""
    package = package_modules()
    out = []
    for path in tracked_python_files():
        if path.is_relative_to(PACKAGE):
            out.append({**package, "__self__": next(m for m in package.values()
                                                    if m.path == path)})
        else:
            siblings = folder_modules(path.parent)
            out.append({**package, **siblings, "__self__": siblings[path.stem]})
    return out


def test_no_private_name_across_modules() -> None:
    """No module imports or reads another module's private names (leading underscore):
    what a module shares it names publicly."""
    problems = []
    for scope in scopes():
        module = scope.pop("__self__")
        problems += [f"{module.path.relative_to(PROJECT_DIR)}: {p}"
                     for p in private_uses(module, scope)]
    assert problems == []


def test_private_use_finder_finds_one(tmp_path: Path) -> None:
    """The check above can fail: ``from .b import _x`` and ``b._y`` are both found."""
    (tmp_path / "a.py").write_text("from b import _x\nimport b\nprint(b._y, b.__name__)\n")
    (tmp_path / "b.py").write_text("_x = _y = 1\n")
    known = folder_modules(tmp_path)
    assert private_uses(known["a"], known) == ["a.py:1: imports _x of b", "a.py:3: uses b._y"]


def sys_path_edits(tree: ast.Module) -> list[int]:
    """Lines that change sys.path: a call of one of its methods, an assignment to it or
    to an item of it, site.addsitedir."""
    lines = []
    for node in ast.walk(tree):
        target = None
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            target = node.func.value
            if (isinstance(target, ast.Name) and target.id == "site"
                    and node.func.attr == "addsitedir"):
                lines.append(node.lineno)
                continue
        elif isinstance(node, (ast.Assign, ast.AugAssign)):
            for t in node.targets if isinstance(node, ast.Assign) else [node.target]:
                target = t.value if isinstance(t, ast.Subscript) else t
                if ast.unparse(target) == "sys.path":
                    lines.append(node.lineno)
            continue
        if target is not None and ast.unparse(target) == "sys.path":
            lines.append(node.lineno)
    return lines


def test_no_sys_path_edit_in_the_repository() -> None:
    """No Python file of the repository edits sys.path: the package is installed (the
    .venv's editable install), the benchmarks import it as any program does."""
    problems = [f"{p.relative_to(PROJECT_DIR)}:{line}" for p in tracked_python_files()
                for line in sys_path_edits(ast.parse(p.read_text()))]
    assert problems == []


@pytest.mark.parametrize("source,lines", [
    ("import sys\nsys.path.insert(0, 'x')\n", [2]),
    ("import sys\nsys.path = ['x']\n", [2]),
    ("import sys\nsys.path[0] = 'x'\nsys.path += ['y']\n", [2, 3]),
    ("import site\nsite.addsitedir('x')\n", [2]),
    ("import sys\nprint(sys.path)\n", []),
], ids=["insert", "assign", "item-and-augment", "addsitedir", "read"])
def test_sys_path_edit_finder(source: str, lines: list[int]) -> None:
    """The check above finds each way of editing sys.path, and not a read."""
    assert sys_path_edits(ast.parse(source)) == lines


def test_every_package_index_names_its_modules() -> None:
    """Each __init__.py's docstring names every module and subpackage beside it, so that
    reading it tells what the package holds."""
    problems = []
    for init in sorted(PACKAGE.rglob("__init__.py")):
        doc = ast.get_docstring(ast.parse(init.read_text())) or ""
        held = sorted({p.stem for p in init.parent.glob("*.py")} - {"__init__", "__main__"}
                      | {p.parent.name for p in init.parent.glob("*/__init__.py")})
        problems += [f"{init.relative_to(PACKAGE)}: {name}" for name in held
                     if f"{name}`" not in doc and f"{name}.py" not in doc]
    assert problems == []
