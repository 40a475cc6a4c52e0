"""The package's floors (README, Layout): imports flow one way, cli -> report -> studies ->
{ocp, simulate, analyse} -> model -> generated, with the drive's vocabulary under ocp and
simulate, and params and the small helpers at the ground; no floor imports another of its
level; no study imports a sibling study (studies.latched is the compositions they share,
studies.summary the records their summaries are made of); no
module imports itself back through others; only the model floor reaches generated/ and
derivation/."""

from __future__ import annotations

import ast
from pathlib import Path

import casadock

PACKAGE = Path(casadock.__file__).resolve().parent
FLOORS = {"cli": 6, "report": 5, "studies": 4, "ocp": 3, "simulate": 3, "analyse": 3, "model": 2, "drive": 1,
          "params": 0, "records": 0, "progress": 0, "parallel": 0, "errors": 0, "interrupt": 0, "atomic": 0, "budget": 0, "memo": 0, "__init__": 7, "__main__": 7}


def _module(path: Path) -> str:
    rel = path.relative_to(PACKAGE).with_suffix("")
    return ".".join(("casadock",) + rel.parts).removesuffix(".__init__")


def _imports(path: Path) -> set[str]:
    """Absolute names of the casadock modules ``path`` imports (at any depth of the file)."""
    module = _module(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level:
            base = package.split(".")
            base = base[:len(base) - node.level + 1]
            target = ".".join(base + ([node.module] if node.module else []))
            if node.module:  # `from .. import x` imports x, not the package itself
                out.add(target)
            out.update(f"{target}.{a.name}" for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("casadock"):
            out.add(node.module)
    return out


def _graph() -> dict[str, set[str]]:
    files = {_module(p): p for p in PACKAGE.rglob("*.py") if "derivation" not in p.parts and "generated" not in p.parts}
    return {m: {t for t in _imports(p) if t in files} - {m} for m, p in files.items()}


def _floor(module: str) -> str:
    return module.split(".")[1] if module.count(".") else "__init__"


def test_imports_flow_down_the_floors():
    bad = []
    for module, targets in _graph().items():
        here = _floor(module)
        for t in targets:
            there = _floor(t)
            if here == there or FLOORS[here] == FLOORS[there] == 0:
                continue  # within a floor; the ground's helpers use each other
            if FLOORS[there] >= FLOORS[here]:
                bad.append(f"{module} -> {t}")
    assert not bad, bad


def test_no_study_imports_a_sibling_study():
    graph = _graph()
    bad = [f"{m} -> {t}" for m, ts in graph.items() if _floor(m) == "studies" for t in ts
           if _floor(t) == "studies" and t not in ("casadock.studies", "casadock.studies.latched", "casadock.studies.summary")
           and m != "casadock.studies"]
    assert not bad, bad


def test_the_import_graph_has_no_circle():
    graph = _graph()
    # packages import their modules to re-export them: a package -> its own module is not a
    # circle back to it
    edges = {m: {t for t in ts if not (t.startswith(m + ".") and m.count(".") == 1)} for m, ts in graph.items()}
    state: dict[str, int] = {}

    def visit(m, path):
        state[m] = 1
        for t in edges.get(m, ()):
            if state.get(t) == 1:
                raise AssertionError(" -> ".join(path + [m, t]))
            if t not in state:
                visit(t, path + [m])
        state[m] = 2

    for m in edges:
        if m not in state:
            visit(m, [])


def test_only_the_model_floor_reaches_generated_and_derivation():
    """(and regenerate, the command that writes generated/)"""
    bad = []
    for path in PACKAGE.rglob("*.py"):
        if "derivation" in path.parts or "generated" in path.parts:
            continue
        module = _module(path)
        reaches = [t for t in _imports(path) if t.startswith(("casadock.derivation", "casadock.generated"))]
        if reaches and _floor(module) != "model" and module != "casadock.cli.regenerate":
            bad.append(f"{module} -> {reaches}")
    assert not bad, bad
