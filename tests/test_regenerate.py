"""The committed generated/ is exactly what the derivation writes, deterministically, and the
generated modules stand alone (casadi only, headers that say how to regenerate them).

Two regenerations run as subprocesses in the background while this process renders every
committed module itself (2 cores): one writes all modules with a different PYTHONHASHSEED,
the other runs ``--check`` (n = 2, both configurations) on a copy of generated/ with one of
the two files edited. The full renders are the slow tier's; the quick tier keeps the cheap
forms of the same guarantee: every header's inputs hash is the present derivation's, one
module (docking_n2) rendered twice gives the committed bytes, and ``--check`` finds the edit.
"""

from __future__ import annotations

import ast
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import casadi
import pytest
import sympy

from casadock.derivation import fingerprint, generate

REPO = Path(__file__).resolve().parents[1]
GENERATED = REPO / "generated"
TARGETS = {t.name: t for t in generate.committed()}
FIX = "python -m derivation"  # what a failure message tells the developer to run
EDITED = "docking_n2"


def _committed_bytes(name: str) -> bytes:
    return (GENERATED / f"{name}.py").read_bytes()


def _parse_name(name: str) -> tuple[str, int]:
    configuration, n = re.fullmatch(r"(\w+)_n(\d+)", name).groups()
    return configuration, int(n)


def _background(args: list[str], folder: Path, **env):
    """``python -m derivation *args`` started in the background; yields (Popen, folder) and
    kills it at the end if it is still running."""
    proc = subprocess.Popen([sys.executable, "-m", "derivation", *args], cwd=REPO, env={**os.environ, **env},
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    yield proc, folder
    if proc.poll() is None:
        proc.kill()
    proc.communicate()


@pytest.fixture(scope="module")
def hash_seed_regeneration(tmp_path_factory):
    """Every committed module written into a fresh folder with a different PYTHONHASHSEED."""
    fresh = tmp_path_factory.mktemp("regen_hashseed")
    yield from _background(["--into", str(fresh)], fresh, PYTHONHASHSEED="12345")


@pytest.fixture(scope="module")
def stale_check(tmp_path_factory):
    """``--check`` on a copy of generated/ with one module edited by hand."""
    stale = tmp_path_factory.mktemp("regen_stale")
    for name in TARGETS:
        shutil.copy(GENERATED / f"{name}.py", stale / f"{name}.py")
    path = stale / f"{EDITED}.py"
    path.write_text(path.read_text() + "# edited by hand\n")
    # --links 2: both configurations at n = 2, one of them edited (a full check would
    # render every module a third time; the time budget of this file is 60 s on 2 cores)
    yield from _background(["--check", "--links", "2", "--into", str(stale)], stale)


def _finish(proc: subprocess.Popen) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=120)
    return proc.returncode, out, err


def test_generated_folder_holds_exactly_the_committed_modules():
    on_disk = {p.stem for p in GENERATED.glob("*.py")} - {"__init__"}
    assert on_disk == set(TARGETS), (
        f"generated/ and derivation.generate.committed() disagree: extra {sorted(on_disk - set(TARGETS))}, "
        f"missing {sorted(set(TARGETS) - on_disk)}; fix with: {FIX}")


@pytest.mark.slow
@pytest.mark.parametrize("name", list(TARGETS))
def test_regenerating_gives_the_committed_bytes(name, hash_seed_regeneration, stale_check, tmp_path):
    # the two background regenerations are requested here, so that they run beside these renders
    path = generate.write(TARGETS[name], tmp_path)
    assert path == tmp_path / f"{name}.py"
    assert path.read_bytes() == _committed_bytes(name), (
        f"generated/{name}.py is not what the derivation writes; fix with: {FIX}  "
        f"(or: {_expected_header(name)[0]})")
    assert [p.name for p in tmp_path.iterdir()] == [f"{name}.py"]  # no temporary file left behind


def test_rendering_twice_gives_identical_text():
    target = TARGETS["docking_n2"]
    first, second = target.render(), target.render()
    assert first == second
    assert first.encode() == _committed_bytes("docking_n2")


@pytest.mark.slow
def test_regenerating_with_another_hash_seed_gives_the_committed_bytes(hash_seed_regeneration):
    proc, folder = hash_seed_regeneration
    code, out, err = _finish(proc)
    assert code == 0, err
    written = sorted(p.stem for p in folder.glob("*.py"))
    assert written == sorted(TARGETS), out
    for name in TARGETS:
        assert (folder / f"{name}.py").read_bytes() == _committed_bytes(name), (
            f"{name}: output depends on PYTHONHASHSEED (or generated/ is stale; fix with: {FIX})")
    assert sorted(p.name for p in folder.iterdir()) == sorted(f"{n}.py" for n in TARGETS)


def test_check_names_the_stale_file_and_the_fix(stale_check):
    proc, folder = stale_check
    code, out, err = _finish(proc)
    assert code == 1, (code, out, err)
    assert str(folder / f"{EDITED}.py") in err and "stale" in err, err
    assert "retraction_n2.py" not in err, err  # only the edited module is reported
    assert "fix with:" in err and "casadock regenerate" in err and "python -m derivation" in err, err


def test_check_passes_on_an_up_to_date_folder_and_reports_a_missing_module(tmp_path):
    shutil.copy(GENERATED / "retraction_n1.py", tmp_path / "retraction_n1.py")
    ok = subprocess.run([sys.executable, "-m", "derivation", "--check", "--links", "1", "--configuration",
                         "retraction", "--into", str(tmp_path)], cwd=REPO, capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert "up to date" in ok.stdout
    missing = subprocess.run([sys.executable, "-m", "derivation", "--check", "--links", "1", "--configuration",
                              "docking", "--into", str(tmp_path)], cwd=REPO, capture_output=True, text=True)
    assert missing.returncode == 1
    assert str(tmp_path / "docking_n1.py") in missing.stderr and "missing" in missing.stderr
    assert "fix with:" in missing.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["retraction_n1.py"]  # --check writes nothing


def _expected_header(name: str) -> tuple[str, str, dict]:
    """(regenerate command, inputs hash, constants) that module ``name`` must carry."""
    if name == "boundary":
        digest = fingerprint.boundary_hash()
        return "casadock regenerate", digest, {"INPUTS_SHA256": digest}
    if name == "torsion":
        digest = fingerprint.torsion_hash()
        return "casadock regenerate", digest, {"INPUTS_SHA256": digest}
    if name == "profile":
        digest = fingerprint.profile_hash()
        return "casadock regenerate", digest, {"INPUTS_SHA256": digest}
    if name == "spatial_docking":
        digest = fingerprint.spatial_hash()
        return "casadock regenerate", digest, {"INPUTS_SHA256": digest, "CONFIGURATION": name}
    if name == "spatial_retraction":
        digest = fingerprint.spatial_retraction_hash()
        return "casadock regenerate", digest, {"INPUTS_SHA256": digest, "CONFIGURATION": name}
    configuration, links = _parse_name(name)
    digest = fingerprint.module_hash(configuration, links)
    return (f"casadock regenerate --links {links} --configuration {configuration}", digest,
            {"INPUTS_SHA256": digest, "CONFIGURATION": configuration, "LINKS": links})


@pytest.mark.parametrize("name", list(TARGETS))
def test_header_names_command_versions_and_inputs_hash(name):
    command, digest, constants = _expected_header(name)
    text = _committed_bytes(name).decode("ascii")
    header = []
    for line in text.splitlines():
        if not line.startswith("#"):
            break
        header.append(line)
    joined = "\n".join(header)
    assert "do not edit" in joined.lower()
    assert f"# Regenerate: {command}" in header
    assert f"SymPy {sympy.__version__}" in joined
    major_minor = ".".join(casadi.__version__.split(".")[:2])
    assert f"CasADi {major_minor}" in joined
    assert f"# Derivation inputs sha256: {digest}" in header
    assert re.fullmatch(r"[0-9a-f]{64}", digest)
    assert not re.search(r"\b(19|20)\d\d-\d\d-\d\d\b", joined), "no dates in the header"
    module = ast.parse(text)
    consts = {node.targets[0].id: ast.literal_eval(node.value) for node in module.body
              if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name)
              and node.targets[0].id in ("INPUTS_SHA256", "CONFIGURATION", "LINKS")}
    assert consts == constants


def test_the_header_command_works():
    """The command printed in a header, run with --check, finds the committed module current."""
    line = next(ln for ln in _committed_bytes("retraction_n1").decode().splitlines()
                if ln.startswith("# Regenerate: "))
    command = line.removeprefix("# Regenerate: ").split()
    assert command[0] == "casadock"
    exe = Path(sys.executable).with_name("casadock")
    if not exe.exists():
        pytest.skip("the casadock console script is not installed beside this interpreter")
    run = subprocess.run([str(exe), *command[1:], "--check"], cwd=REPO, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "up to date" in run.stdout


def test_the_inputs_hash_follows_the_derivation_sources(tmp_path, monkeypatch):
    """The digest covers every derivation source and the configuration and link count."""
    h = fingerprint.chain_hash("docking", 1)
    assert h != fingerprint.chain_hash("docking", 2) != fingerprint.chain_hash("retraction", 2)
    assert h != fingerprint.chain_hash("retraction", 1)
    for name in fingerprint.CHAIN_SOURCES:
        shutil.copy(fingerprint.HERE / name, tmp_path / name)
    monkeypatch.setattr(fingerprint, "HERE", tmp_path)
    assert fingerprint.chain_hash("docking", 1) == h
    for name in fingerprint.CHAIN_SOURCES:
        original = (tmp_path / name).read_bytes()
        (tmp_path / name).write_bytes(original + b"\n")
        assert fingerprint.chain_hash("docking", 1) != h, name
        (tmp_path / name).write_bytes(original)


def test_the_profiled_hash_follows_its_own_sources_and_leaves_the_uniform_ones(tmp_path, monkeypatch):
    """The profiled chain's digest covers the uniform chain's sources and its own two; the uniform
    chain's digest (in the planar headers) does not cover the profiled chain's files. The runtime
    names the profiled configuration as the derivation does."""
    from casadock.model.chain import PROFILED

    assert PROFILED == fingerprint.PROFILED_CONFIGURATION
    assert set(fingerprint.CHAIN_SOURCES) < set(fingerprint.PROFILED_SOURCES)
    h, uniform = fingerprint.profiled_hash(3), fingerprint.chain_hash("docking", 3)
    assert h != fingerprint.profiled_hash(10) and h != uniform
    assert fingerprint.module_hash(PROFILED, 3) == h and fingerprint.module_hash("docking", 3) == uniform
    for name in fingerprint.PROFILED_SOURCES:
        shutil.copy(fingerprint.HERE / name, tmp_path / name)
    monkeypatch.setattr(fingerprint, "HERE", tmp_path)
    for name in ("profiled.py", "profiled_module.py"):
        original = (tmp_path / name).read_bytes()
        (tmp_path / name).write_bytes(original + b"\n")
        assert fingerprint.profiled_hash(3) != h, name
        assert fingerprint.chain_hash("docking", 3) == uniform, name
        (tmp_path / name).write_bytes(original)


def test_the_profiled_retraction_hash_follows_its_own_sources_and_leaves_the_others(tmp_path, monkeypatch):
    """The profiled retraction chain's digest covers the profiled docking chain's sources and its
    own two; neither the uniform nor the profiled docking chain's digest covers its files. The
    runtime names its configuration as the derivation does."""
    from casadock.model.chain import PROFILED, PROFILED_RETRACTION

    assert PROFILED_RETRACTION == fingerprint.PROFILED_RETRACTION_CONFIGURATION
    assert set(fingerprint.PROFILED_SOURCES) < set(fingerprint.PROFILED_RETRACTION_SOURCES)
    h = fingerprint.profiled_retraction_hash(3)
    uniform, docking = fingerprint.chain_hash("retraction", 3), fingerprint.profiled_hash(3)
    assert h != fingerprint.profiled_retraction_hash(10) and h not in (uniform, docking)
    assert fingerprint.module_hash(PROFILED_RETRACTION, 3) == h and fingerprint.module_hash(PROFILED, 3) == docking
    for name in fingerprint.PROFILED_RETRACTION_SOURCES:
        shutil.copy(fingerprint.HERE / name, tmp_path / name)
    monkeypatch.setattr(fingerprint, "HERE", tmp_path)
    for name in ("profiled_retraction.py", "profiled_retraction_module.py"):
        original = (tmp_path / name).read_bytes()
        (tmp_path / name).write_bytes(original + b"\n")
        assert fingerprint.profiled_retraction_hash(3) != h, name
        assert (fingerprint.chain_hash("retraction", 3), fingerprint.profiled_hash(3)) == (uniform, docking), name
        (tmp_path / name).write_bytes(original)


@pytest.mark.parametrize("name", list(TARGETS))
def test_generated_module_imports_casadi_alone(name):
    tree = ast.parse(_committed_bytes(name).decode())
    imports = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            imports += [(a.name, a.asname) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            imports.append((node.module, None))
    assert imports == [("casadi", "ca")], imports
    assert "sympy" not in _committed_bytes(name).decode().replace("SymPy", "")


_NO_SYMPY = r"""
import importlib.util, sys
from pathlib import Path
sys.modules["sympy"] = None  # any import of sympy now raises ImportError
import numpy as np
for path in sys.argv[1:]:
    path = Path(path)
    spec = importlib.util.spec_from_file_location("gen_" + path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name in module.FUNCTIONS:
        f = getattr(module, name)()
        args = [np.linspace(1.0, 2.0, f.size1_in(i)) if n == "p" else np.linspace(0.1, 0.2, f.size1_in(i))
                for i, n in enumerate(f.name_in())]
        out = f(*args)
        for o in (out if isinstance(out, (tuple, list)) else [out]):
            assert np.all(np.isfinite(np.array(o))), (path.stem, name)
assert sys.modules["sympy"] is None
bad = sorted(m for m in sys.modules if m.split(".")[0] in ("derivation", "casadock"))
assert not bad, bad
print("ok", len(sys.argv) - 1)
"""


def test_generated_modules_run_without_sympy():
    paths = [str(GENERATED / f"{name}.py") for name in TARGETS]
    run = subprocess.run([sys.executable, "-c", _NO_SYMPY, *paths], capture_output=True, text=True,
                         cwd=Path("/"))
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == f"ok {len(paths)}"
