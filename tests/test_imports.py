"""The project's modules: every one imports, none imports another in a circle, the harness's
subpackages depend on each other one way only, and the names and folders the README and the
docs give exist.

The circle check reads the code (ast), not a running interpreter: every `import` and `from ...
import` counts, at module level and inside functions alike (a function-level import closes a
circle just as well; it only fails later, at the first call). Importing `a.b.c` also runs the
`__init__.py` of `a` and `a.b`, except those of the packages the importer itself lies in.
"""
from __future__ import annotations

import ast
import graphlib
import importlib
import re
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# scripts that the FMU build ships as top-level modules of the FMU (not packages of pyproject.toml)
SLAVE_SCRIPTS = sorted((ROOT / "fmu_src").glob("*_fmu/*.py"))


def package_roots() -> dict[str, Path]:
    """Top-level package -> its folder, as pyproject.toml maps them (package-dir)."""
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    return {name: ROOT / folder for name, folder in cfg["tool"]["setuptools"]["package-dir"].items()}


def project_modules(roots: dict[str, Path], scripts=()) -> dict[str, Path]:
    """Module name -> file: every .py of each package and of its subpackages (folders with an
    __init__.py all the way down; data folders with scripts are none), and `scripts` as
    top-level modules."""
    found = {}
    for name, folder in roots.items():
        for path in sorted(folder.rglob("*.py")):
            parts = path.relative_to(folder).parent.parts
            if not all((folder.joinpath(*parts[:i + 1]) / "__init__.py").is_file() for i in range(len(parts))):
                continue
            found[".".join((name, *parts) + (() if path.stem == "__init__" else (path.stem,)))] = path
    for path in scripts:
        found[path.stem] = path
    return found


def imported(name: str, path: Path, known) -> set[str]:
    """The modules of `known` that module `name` (file `path`) imports anywhere in its code."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[:len(package.split(".")) - (node.level - 1)]
                base = ".".join(up + ([node.module] if node.module else []))
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        else:
            continue
        for target in targets:
            if target in known and target != name:
                out.add(target)
            parts = target.split(".")
            for i in range(1, len(parts)):          # the packages on the way: their __init__ runs
                parent = ".".join(parts[:i])
                if parent in known and not (name == parent or name.startswith(parent + ".")):
                    out.add(parent)
    return out


def import_graph(modules: dict[str, Path]) -> dict[str, set[str]]:
    return {name: imported(name, path, modules) for name, path in modules.items()}


def circle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import circle of `graph` (a -> b -> ... -> a), or None when there is none."""
    try:
        graphlib.TopologicalSorter(graph).prepare()
    except graphlib.CycleError as exc:
        return list(reversed(exc.args[1]))        # graphlib lists it from the imported side
    return None


def by_package(graph: dict[str, set[str]], package: str) -> dict[str, set[str]]:
    """The graph of `package`'s subpackages (and top-level modules): an arrow where any module
    of one imports any module of another."""
    def part(m):
        rest = m[len(package) + 1:].split(".")
        return f"{package}.{rest[0]}" if m.startswith(package + ".") else None
    out = {}
    for m, deps in graph.items():
        a = part(m)
        if a is not None:
            out.setdefault(a, set()).update(b for b in map(part, deps) if b not in (None, a))
    return out


MODULES = project_modules(package_roots(), SLAVE_SCRIPTS)
GRAPH = import_graph(MODULES)


def test_the_checker_finds_a_circle_closed_inside_a_function(tmp_path):
    pkg = tmp_path / "pkg"
    for folder in (pkg / "sub", pkg / "data"):
        folder.mkdir(parents=True)
    files = {"__init__.py": "", "a.py": "from . import b\n",
             "b.py": "def f():\n    from .a import g\n    return g\n",
             "c.py": "X = 1\n", "d.py": "import pkg.sub.f\n",
             "sub/__init__.py": "from . import e\n", "sub/e.py": "from pkg.sub import f\nimport pkg.c\n",
             "sub/f.py": "", "data/script.py": "import pkg.a\n"}
    for rel, text in files.items():
        (pkg / rel).write_text(text)
    mods = project_modules({"pkg": pkg})
    assert set(mods) == {"pkg", "pkg.a", "pkg.b", "pkg.c", "pkg.d", "pkg.sub", "pkg.sub.e", "pkg.sub.f"}
    graph = import_graph(mods)
    assert graph["pkg.b"] == {"pkg.a"}                      # inside a function
    assert graph["pkg.d"] == {"pkg.sub", "pkg.sub.f"}       # pkg.sub's __init__ runs on the way
    assert graph["pkg.sub.e"] == {"pkg.sub.f", "pkg.c"}     # not the package it lies in
    assert circle(graph) in (["pkg.a", "pkg.b", "pkg.a"], ["pkg.b", "pkg.a", "pkg.b"])
    graph["pkg.b"] = set()
    assert circle(graph) is None
    (pkg / "c.py").write_text("import pkg.d\n")             # c -> d -> sub/__init__ -> e -> c
    (pkg / "b.py").write_text("")
    found = circle(import_graph(project_modules({"pkg": pkg})))
    assert found is not None and found[0] == found[-1] and set(found) == {"pkg.c", "pkg.d", "pkg.sub", "pkg.sub.e"}


def test_the_project_has_modules_in_every_package():
    assert {"flatwagon.simulator", "flatwagon_harness.cli", "flatwagon_harness.fmu.build",
            "flatwagon_harness.run.scenario_file", "flatwagon_harness.studies.sweep",
            "flatwagon_fmu_slave", "tracklayout_fmu_slave", "slave_support"} <= set(MODULES)


def test_no_import_circle_in_the_project():
    assert circle(GRAPH) is None, f"import circle: {' -> '.join(circle(GRAPH))}"


def test_the_harness_subpackages_depend_one_way():
    packages = by_package(GRAPH, "flatwagon_harness")
    assert circle(packages) is None, f"subpackages in a circle: {' -> '.join(circle(packages))}"
    assert not any("flatwagon_harness.cli" in deps for deps in packages.values())   # nothing imports the verbs
    assert not any(m.startswith("flatwagon_harness") for m in GRAPH["flatwagon"] | set().union(
        *(d for m, d in GRAPH.items() if m.startswith("flatwagon."))))               # the model knows no harness


@pytest.mark.parametrize("name", sorted(m for m in MODULES if m.count(".") or m in package_roots()
                                        if not m.endswith(".__main__")))
def test_every_module_imports(name):
    importlib.import_module(name)


def test_the_fmu_slaves_import_beside_their_support_module():
    """As the build ships them: <slave>.py with slave_support.py as <slave>_support.py."""
    code = ("import importlib.util, sys\n"
            "for path in sys.argv[2:]:\n"
            "    name = path.rsplit('/', 1)[1][:-3]\n"
            "    spec = importlib.util.spec_from_file_location(name + '_support', sys.argv[1])\n"
            "    support = importlib.util.module_from_spec(spec); sys.modules[spec.name] = support\n"
            "    spec.loader.exec_module(support)\n"
            "    spec = importlib.util.spec_from_file_location(name, path)\n"
            "    spec.loader.exec_module(importlib.util.module_from_spec(spec))\n"
            "    print('imported', name)\n")
    support = MODULES["slave_support"]
    slaves = [str(p) for p in SLAVE_SCRIPTS if p != support]
    proc = subprocess.run([sys.executable, "-c", code, str(support), *slaves], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("imported") == len(slaves) == 4   # FlatWagon, TrackLayout, FlexTrack, LumpedTrack


# -- what the README and the docs name ----------------------------------------------------------

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _resolve(dotted: str):
    """The object `dotted` names: the longest importable module prefix, then attributes."""
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ModuleNotFoundError:
            continue
        for attr in parts[i:]:
            obj = getattr(obj, attr)
        return obj
    raise ModuleNotFoundError(dotted)


def documented_names() -> set[str]:
    """Every dotted name of the project's packages the README and the docs give (`a.b.c`, and
    `from a.b import c, d` as a.b.c, a.b.d)."""
    names = set()
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        for module, items in re.findall(r"from (flatwagon\w*(?:\.\w+)*) import ([\w, ]+)", text):
            names.update(f"{module}.{item.strip()}" for item in items.split(",") if item.strip())
        names.update(re.findall(r"\b(flatwagon_harness(?:\.\w+)+)", text))
    return names


def test_every_name_the_docs_give_exists():
    names = documented_names()
    assert "flatwagon_harness.fmu.ssp.parameter_set" in names and "flatwagon.simulator.Simulator" in names
    missing = []
    for name in sorted(names):
        try:
            _resolve(name)
        except (ImportError, AttributeError):
            missing.append(name)
    assert not missing, f"named in README.md or docs/ but not found: {missing}"


def test_the_readme_layout_table_matches_the_harness_folder():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    table = text.split("## What is where", 1)[1].split("\n## ", 1)[0]
    named = set(re.findall(r"`(harness/[\w/.]*)`", table))
    folders = {f"harness/{p.name}/" for p in (ROOT / "harness").iterdir() if p.is_dir() and p.name != "__pycache__"}
    assert folders <= named, f"folders of harness/ the table leaves out: {sorted(folders - named)}"
    assert all((ROOT / n).exists() for n in named), [n for n in named if not (ROOT / n).exists()]
    # the table says that each folder imports only those below it
    row = {f"flatwagon_harness.{m.group(1)}": m.start() for m in re.finditer(r"`harness/(\w+)/`", table)}
    upward = [(a, b) for a, deps in by_package(GRAPH, "flatwagon_harness").items() for b in deps
              if a in row and b in row and row[b] < row[a]]
    assert not upward, f"imports of a folder above the importer in the table: {upward}"
