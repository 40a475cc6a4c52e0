"""Nothing in the user cache runs unless casadock wrote it: a tampered, truncated or
unmanifested entry is discarded and rebuilt, the folders are private and the user's own, an
unusable cache is one line of error, and concurrent processes build an entry once.

Each test fails on d79e134/5559cca (the loader executed cached modules before any check,
loaded compiled libraries by name, wrote without a lock and named temporaries by id()).
"""

from __future__ import annotations

import multiprocessing
import math
import os
import subprocess
import sys
import textwrap

import pytest

from casadock.progress import PREFIX
from casadock.cli import main
from casadock.model import cache
from casadock.derivation.generate import Target, write

MODULE = "INPUTS_SHA256 = 'h1'\nFUNCTIONS = ()\nVALUE = 42\n"


@pytest.fixture
def fresh_cache(tmp_path, monkeypatch):
    root = tmp_path / "cache"
    monkeypatch.setenv("CASADOCK_CACHE", str(root))
    cache.generated_module.cache_clear()
    yield root
    cache.generated_module.cache_clear()


def _load(name="fake_n1", text=MODULE, log=None):
    def render():
        if log:
            with open(log, "a") as fh:
                fh.write("rendered\n")
        return text

    return cache.on_demand(name, "a test module", lambda: "h1", lambda: Target(name, render))


def test_tampered_module_is_not_executed(fresh_cache, tmp_path, capfd):
    assert _load().VALUE == 42
    path = fresh_cache / "generated" / "fake_n1.py"
    marker = tmp_path / "pwned"
    path.write_text(MODULE + f"open({str(marker)!r}, 'w').close()\n")
    module = _load()
    assert not marker.exists(), "a tampered cache entry was executed"
    assert module.VALUE == 42
    err = capfd.readouterr().err
    assert "does not match" in err and "fake_n1.py" in err


def test_corrupt_module_is_regenerated(fresh_cache, capfd):
    _load()
    path = fresh_cache / "generated" / "fake_n1.py"
    path.write_text("INPUTS_SHA256 = 'h1'\nFUNCTIONS = (\n")  # truncated mid-statement: SyntaxError
    assert _load().VALUE == 42
    assert path.read_text() == MODULE
    assert "discarding cache entry" in capfd.readouterr().err


def test_module_without_manifest_is_rebuilt(fresh_cache, capfd):  # only what casadock wrote runs
    _load()
    (fresh_cache / "generated" / "fake_n1.py.sha256").unlink()
    assert _load().VALUE == 42
    assert "no manifest" in capfd.readouterr().err


def test_cache_folders_are_private(fresh_cache):
    _load()
    assert (fresh_cache / "generated").stat().st_mode & 0o777 == 0o700


@pytest.mark.skipif(os.getuid() != 0, reason="needs root to give a file to another user")
def test_entries_and_folders_of_another_user_are_not_used(fresh_cache, capfd):
    _load()
    path = fresh_cache / "generated" / "fake_n1.py"
    os.chown(path, 12345, 12345)
    assert _load().VALUE == 42
    assert "another user" in capfd.readouterr().err and path.stat().st_uid == os.getuid()
    os.chown(fresh_cache / "generated", 12345, 12345)
    with pytest.raises(OSError, match="belongs to uid 12345"):
        _load()


def test_truncated_library_is_rebuilt_not_loaded(tmp_path):  # loading it was a SIGBUS on the old code
    script = textwrap.dedent("""
        import glob, os, casadi as ca
        from casadock.model.compiled import compile_functions
        x = ca.SX.sym("x")
        f = ca.Function("robust_f", [x], [ca.sin(x) * 3])
        compile_functions([f], "-O0")
        lib, = glob.glob(os.path.join(os.environ["CASADOCK_CACHE"], "compiled", "*.so"))
        os.truncate(lib, 2000)
        g, = compile_functions([f], "-O0")
        print(float(g(0.5)))
    """)
    env = {**os.environ, "CASADOCK_CACHE": str(tmp_path / "cache")}
    proc = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-500:]
    assert abs(float(proc.stdout) - 1.438276615812609) < 1e-12
    assert "does not match" in proc.stderr


@pytest.mark.parametrize("kind", ["file", "unusable"])
def test_unusable_cache_is_one_line(tmp_path, monkeypatch, capfd, kind):
    target = tmp_path / "a_file"
    target.write_text("x")
    # a regular file, or a folder below a file (as unwritable as it gets for root)
    monkeypatch.setenv("CASADOCK_CACHE", str(target if kind == "file" else target / "sub"))
    cache.generated_module.cache_clear()
    try:
        code = main(["dock", "--links", "4", "--time-limit", "0.02"])
    finally:
        cache.generated_module.cache_clear()
    err = capfd.readouterr().err
    errors = [ln for ln in err.strip().splitlines() if not ln.startswith(PREFIX)]  # less progress lines
    assert code == 2 and len(errors) == 1 and "CASADOCK_CACHE" in err, err


def _build(root, log, _):
    os.environ["CASADOCK_CACHE"] = root

    def slow():
        with open(log, "a") as fh:
            fh.write("rendered\n")
        import time
        time.sleep(0.5)
        return MODULE

    return cache.on_demand("fake_n2", "a test module", lambda: "h1", lambda: Target("fake_n2", slow)).VALUE


def test_concurrent_processes_build_an_entry_once(fresh_cache, tmp_path):  # under the cache's flock
    log = tmp_path / "log"
    ctx = multiprocessing.get_context("fork")
    with ctx.Pool(2) as pool:
        values = pool.starmap(_build, [(str(fresh_cache), str(log), i) for i in range(2)])
    assert values == [42, 42]
    assert log.read_text().count("rendered") == 1


def test_generator_temporary_name_is_not_an_object_id(tmp_path):  # id() repeats across processes
    target = Target("fake_n3", lambda: MODULE)
    # What the old writer would have used as its temporary: occupied by a folder.
    (tmp_path / f"fake_n3.tmp{id(target)}").mkdir()
    path = write(target, tmp_path)
    assert path.read_text() == MODULE
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fake_n3.py", f"fake_n3.tmp{id(target)}"]


def test_a_lock_held_by_a_stopped_process_ends_in_one_sentence_not_a_hang(tmp_path):
    """A process stopped with Ctrl-Z keeps its flock: the next one waits, says so after a few
    seconds, and gives up with a CacheError naming the lock (here with a short timeout)."""
    import fcntl

    from casadock.errors import CacheError
    from casadock.model.cache import entry_lock

    entry = tmp_path / "entry.so"
    holder = os.open(tmp_path / "entry.so.lock", os.O_RDWR | os.O_CREAT, 0o600)
    fcntl.flock(holder, fcntl.LOCK_EX)  # another open file description: as another process's
    try:
        with pytest.raises(CacheError, match="entry.so.lock"):
            with entry_lock(entry, timeout=0.3):
                pass
    finally:
        os.close(holder)
    with entry_lock(entry, timeout=0.3):  # released: taken at once
        pass


def test_a_library_copied_onto_another_entry_is_rebuilt_not_loaded(tmp_path):
    """An entry and its manifest copied together onto another entry's name: the manifest names
    the entry it was written for, so the copy is discarded; with a manifest forged for the new
    name, the loaded functions' signatures differ from the ones asked for, and it is rebuilt.
    (Each step in a process of its own: a library a process has loaded must not change under it.)"""
    import hashlib

    env = {**os.environ, "CASADOCK_CACHE": str(tmp_path / "cache")}
    script = textwrap.dedent("""
        import sys, casadi as ca
        from casadock.model.compiled import compile_functions
        x1, x2 = ca.SX.sym("x", 1), ca.SX.sym("x", 2)
        small = ca.Function("copied_f", [x1], [ca.sin(x1)])
        large = ca.Function("copied_f", [x2], [ca.sin(x2) * 2])  # the same name, another signature
        if sys.argv[1] == "both":
            compile_functions([small], "-O0")
        g, = compile_functions([large], "-O0")
        assert g.size_in(0) == (2, 1), g
        print(float(g([0.5, 1.0])[1]))
    """)

    def run(what):
        proc = subprocess.run([sys.executable, "-c", script, what], env=env, capture_output=True, text=True,
                              timeout=120, cwd=tmp_path)
        assert proc.returncode == 0, proc.stderr
        assert float(proc.stdout) == pytest.approx(2 * math.sin(1.0))
        return proc.stderr

    run("both")
    folder = tmp_path / "cache" / "compiled"
    small_lib, large_lib = sorted(folder.glob("*.so"), key=lambda p: p.stat().st_mtime)
    for forge in (False, True):
        large_lib.write_bytes(small_lib.read_bytes())
        text = (folder / (small_lib.name + ".sha256")).read_text()
        if forge:
            text = f"{hashlib.sha256(large_lib.read_bytes()).hexdigest()} {large_lib.name}\n"
        (folder / (large_lib.name + ".sha256")).write_text(text)
        err = run("large")
        assert ("other inputs or outputs" if forge else "its manifest names") in err, err


def test_a_module_whose_sums_nest_past_the_compiler_s_limit_loads():
    """Generated modules of many links hold sums of thousands of terms, which Python's compiler
    nests as deeply (5371 levels at n = 100): deep_compile gives it the stack they need, and the
    recursion limit is the caller's again after."""
    from casadock.model.cache import deep_compile

    terms = 20000
    source = ("value = " + " + ".join(f"x{i % 7}" for i in range(terms)) + "\n").encode()
    limit = sys.getrecursionlimit()
    with pytest.raises(RecursionError):
        compile(source, "deep", "exec")
    space = {f"x{k}": k for k in range(7)}
    exec(deep_compile(source, "deep"), space)
    assert space["value"] == sum(i % 7 for i in range(terms))
    assert sys.getrecursionlimit() == limit
