"""The package's shape (docs/layout.md): no import cycles, imports that follow the data
flow, a small top floor, short modules, and no pointer to files outside the repository."""

import ast
import re
from pathlib import Path

from tests.shared import ROOT

PKG = ROOT / "gaitopt"
# the data flow; a package may import those before it, the shared top floor, and the
# schema module (`config`) of any section, which a scenario reads
FLOW = ["model", "controller", "simulation", "evaluation", "problem", "optimiser", "runfolder",
        "sweep", "tools", "report", "usdeid"]
TOP = {"gaitopt", "gaitopt.errors", "gaitopt.config"}


def _modules() -> dict[str, Path]:
    out = {}
    for p in PKG.rglob("*.py"):
        name = ".".join(p.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
        out[name] = p
    return out


def _imports(mods: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the gaitopt modules it imports anywhere (functions included), except
    under `if TYPE_CHECKING:`."""
    def resolve(n: str) -> str:
        while n and n not in mods:
            n = n.rpartition(".")[0]
        return n
    out: dict[str, set[str]] = {}
    for name, p in mods.items():
        tree = ast.parse(p.read_text())
        skip = {id(n) for node in ast.walk(tree) if isinstance(node, ast.If)
                and "TYPE_CHECKING" in ast.unparse(node.test) for n in ast.walk(node)}
        deps = set()
        for node in ast.walk(tree):
            if id(node) in skip:
                continue
            if isinstance(node, ast.Import):
                deps |= {resolve(a.name) for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                deps |= {resolve(f"{node.module}.{a.name}") for a in node.names}
        out[name] = {d for d in deps if d.startswith("gaitopt") and d != name}
    return out


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while not comp or comp[-1] != v:
                comp.append(stack.pop())
                on.discard(comp[-1])
            if len(comp) > 1:
                found.append(sorted(comp))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_import_cycle_at_module_level_or_inside_functions():
    assert _cycles(_imports(_modules())) == []


def test_packages_import_only_what_comes_before_them_in_the_data_flow():
    graph = _imports(_modules())
    rank = {p: i for i, p in enumerate(FLOW)}

    def package(m: str) -> str | None:
        parts = m.split(".")
        return parts[1] if len(parts) > 1 and parts[1] in rank else None
    upward = [(a, b) for a, deps in graph.items() for b in deps
              if package(a) and package(b) and rank[package(b)] > rank[package(a)]
              and not b.endswith(".config")]
    assert upward == []
    # the top floor below the command line imports no package (errors, config)
    assert all(d in TOP for m in TOP for d in graph[m])


def test_top_floor_and_module_sizes():
    top = sorted(p.name for p in PKG.glob("*.py"))
    assert len(top) <= 8, top
    long = {n: len(p.read_text().splitlines()) for n, p in _modules().items()}
    assert {n: k for n, k in long.items() if k > 400} == {}


def test_product_files_point_at_nothing_outside_the_repository():
    pattern = re.compile(r"\.\./shared|shared/spec|h1922-facts|usdeid-facts|optimisation-hints")
    files = [*PKG.rglob("*.py"), *(ROOT / "docs").glob("*.md"), *(ROOT / "scenarios").rglob("*"),
             ROOT / "README.md"]
    hits = [f"{p.relative_to(ROOT)}:{i}" for p in files if p.is_file()
            for i, line in enumerate(p.read_text(errors="replace").splitlines(), 1)
            if pattern.search(line)]
    assert hits == []


def test_shipped_results_and_scenarios_name_no_path_of_a_machine():
    """Stored paths are relative (to the run folder, the scenario or the checkout)."""
    pattern = re.compile(r"(?<![\w.])/(?:home|root|tmp|work|Users|mnt|opt)/")
    files = [p for d in ("results", "scenarios") for p in (ROOT / d).rglob("*")
             if p.suffix in (".json", ".yaml", ".txt", ".par", ".md", ".log")]
    hits = [f"{p.relative_to(ROOT)}:{i}" for p in files
            for i, line in enumerate(p.read_text(errors="replace").splitlines(), 1)
            if pattern.search(line)]
    assert hits == []
