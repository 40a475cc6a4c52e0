"""The one door to generated code: committed modules, and on-demand ones in the user cache.

Generated modules are looked up, in order, in the committed ``casadock.generated`` package,
trusted as they are (they are part of the installed package; their staleness is ``casadock
regenerate --check``'s and the test suite's job), and in the user cache (``$CASADOCK_CACHE``,
else ``$XDG_CACHE_HOME/casadock``, else ``~/.cache/casadock``), where any other link count is
generated on first use. Only that path reaches derivation/ (and SymPy), lazily: a cached
module whose derivation-input hash no longer matches the installed derivation is regenerated.

Integrity of the cache (generated modules here, compiled libraries in casadock.model.compiled):

* every entry has a sidecar manifest ``<entry>.sha256``, the SHA-256 of the entry's bytes,
  written (atomically) by casadock right after the entry. An entry is used only if its bytes
  match the manifest -- checked *before* a module is executed (the verified bytes themselves
  are executed, not the file re-read) or a library is loaded. A missing manifest, a
  mismatch, a truncated or unloadable entry is removed and rebuilt, with one line on stderr;
* the cache folders are created private (0700), must belong to this user, and an entry or
  manifest owned by another user is never used;
* entries are written to a temporary file in the same folder and renamed into place, under
  an exclusive ``fcntl.flock`` on a per-entry lock file, so concurrent processes build an
  entry once (the second waits, then finds it).

A cache that cannot be used at all (``$CASADOCK_CACHE`` a regular file, a read-only or
foreign folder) raises :class:`casadock.errors.CacheError`, one sentence.
"""

from __future__ import annotations

import contextlib
import hashlib
import importlib
import os
import shutil
import stat
import sys
import threading
import time
from pathlib import Path
from types import ModuleType

from .. import progress
from ..atomic import write_bytes
from ..errors import CacheError
from ..memo import memo

try:
    import fcntl
except ImportError:  # not POSIX: no locking (entries are still written atomically)
    fcntl = None


def cache_dir() -> Path:
    """casadock's user cache folder."""
    if os.environ.get("CASADOCK_CACHE"):
        return Path(os.environ["CASADOCK_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "casadock"


def warn(message: str) -> None:
    progress.say(f"casadock: {message}")


def _owned(st: os.stat_result) -> bool:
    return not hasattr(os, "getuid") or st.st_uid == os.getuid()


def private_dir(sub: str) -> Path:
    """``cache_dir() / sub``, created 0700 if need be, checked to be a folder of this user's
    that this process can write; CacheError otherwise."""
    root = cache_dir()
    path = root / sub
    env = "$CASADOCK_CACHE" if os.environ.get("CASADOCK_CACHE") else "the cache folder"
    for folder in (root, path):
        try:
            folder.mkdir(mode=0o700, parents=True, exist_ok=True)
            st = folder.stat()
        except FileExistsError:
            raise CacheError(f"{env} {str(folder)!r} is not a directory: point CASADOCK_CACHE at a folder") from None
        except OSError as exc:
            raise CacheError(f"{env} {str(folder)!r} cannot be created: {exc.strerror or exc} "
                             "(set CASADOCK_CACHE to a writable folder)") from None
        if not stat.S_ISDIR(st.st_mode):
            raise CacheError(f"{env} {str(folder)!r} is not a directory: point CASADOCK_CACHE at a folder")
        if not _owned(st):
            raise CacheError(f"{env} {str(folder)!r} belongs to uid {st.st_uid}, not to you (uid {os.getuid()}): "
                             "casadock does not run code from a cache others control; set CASADOCK_CACHE to a "
                             "folder of your own")
    st = path.stat()
    if st.st_mode & 0o077:  # ours, but others may write or read it: make it private
        with contextlib.suppress(OSError):
            os.chmod(path, 0o700)
    if not os.access(path, os.W_OK | os.X_OK):
        raise CacheError(f"{env} folder {str(path)!r} is not writable (set CASADOCK_CACHE to a writable folder)")
    return path


def manifest(path: Path) -> Path:
    return path.with_name(path.name + ".sha256")


def digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def discard(path: Path, why: str) -> None:
    """Remove a cache entry and its manifest, saying why in one line."""
    warn(f"discarding cache entry {path} ({why}); rebuilding it")
    for p in (path, manifest(path)):
        with contextlib.suppress(FileNotFoundError):
            if p.is_dir() and not p.is_symlink():  # a folder where the entry belongs: it goes too,
                shutil.rmtree(p)  # or every later run would fall back to the slow code
            else:
                p.unlink()


def verified_bytes(path: Path) -> bytes | None:
    """The bytes of the cache entry ``path`` if it exists, belongs to this user and matches
    its manifest; None if it does not exist; otherwise it is discarded (one warning) and None."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return None
    try:
        side = manifest(path)
        if not stat.S_ISREG(st.st_mode):
            raise ValueError("not a regular file")
        if not _owned(st) or not _owned(os.lstat(side)):
            raise ValueError("owned by another user")
        data = path.read_bytes()
        recorded, *named = side.read_text(encoding="ascii").split()
    except FileNotFoundError:
        discard(path, "no manifest: not written by this casadock")
        return None
    except (OSError, ValueError, IndexError, UnicodeDecodeError) as exc:
        discard(path, str(exc) or "unreadable manifest")
        return None
    if named != [path.name]:  # a manifest copied with its entry onto another entry's name
        discard(path, f"its manifest names {named[0] if named else 'no entry'!r}, not {path.name!r}")
        return None
    if digest(data) != recorded:
        discard(path, "its SHA-256 does not match the one recorded when it was written: truncated or altered")
        return None
    return data


def store(path: Path, data: bytes) -> None:
    """Write the entry ``path`` and then its manifest (the entry's SHA-256 and its name, so that a
    manifest copied with its entry onto another name does not vouch for it), each atomically."""
    write_bytes(path, data, 0o600)
    write_bytes(manifest(path), f"{digest(data)} {path.name}\n".encode("ascii"), 0o600)


@contextlib.contextmanager
def entry_lock(path: Path, timeout: float | None = None):
    """An exclusive lock on ``<entry>.lock`` beside ``path`` (fcntl.flock), held while the
    entry is checked and built so that concurrent processes build it once.

    A process that dies releases its lock; one that is stopped (Ctrl-Z) keeps it. So the lock
    is polled: after LOCK_NOTICE seconds one line says who is waiting for what, and after
    ``timeout`` (LOCK_TIMEOUT: longer than the largest build takes) the wait ends in a
    CacheError naming the lock file, never a silent hang."""
    if fcntl is None:
        yield
        return
    timeout = LOCK_TIMEOUT if timeout is None else timeout
    lock = path.with_name(path.name + ".lock")
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o600)
    try:
        waited, told = 0.0, False
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if waited >= timeout:
                    raise CacheError(f"another process has held the cache lock {str(lock)!r} for {waited:.0f} s: "
                                     "if it is stopped (Ctrl-Z), resume or end it; or set CASADOCK_CACHE to another "
                                     "folder") from None
                if waited >= LOCK_NOTICE and not told:
                    warn(f"waiting for another casadock process building {path.name} (lock {lock})")
                    told = True
                time.sleep(LOCK_POLL)
                waited += LOCK_POLL
        yield
    finally:
        os.close(fd)  # releases the lock


#: seconds between tries of a held cache lock, before its one-line notice, and before giving up
LOCK_POLL, LOCK_NOTICE, LOCK_TIMEOUT = 0.1, 5.0, 1800.0


def _from_source(data: bytes, path: Path, name: str) -> ModuleType:
    """Execute verified module text (the bytes that were checked, not the file again)."""
    module = ModuleType(f"casadock_cache_{name}")
    module.__file__ = str(path)
    exec(deep_compile(data, str(path)), module.__dict__)
    return module


#: the stack [bytes] and recursion limit that deep_compile gives Python's compiler
COMPILE_STACK, COMPILE_RECURSION = 512 * 2**20, 1_000_000


def deep_compile(source: bytes, filename: str):
    """``compile(source, filename, "exec")`` in a thread of its own with a deep stack and a high
    recursion limit: a generated module's long sums nest as deeply as they have terms (5371
    levels at n = 100 links), past the compiler's limit at the default recursion limit; run
    as bytecode they are a flat sequence of additions."""
    result: dict = {}

    def work():
        try:
            result["code"] = compile(source, filename, "exec")
        except BaseException as exc:  # noqa: BLE001 - handed to the caller's thread
            result["error"] = exc

    previous_limit, previous_stack = sys.getrecursionlimit(), threading.stack_size()
    with _COMPILE_LOCK:  # the recursion limit is the interpreter's, the stack size every new thread's
        sys.setrecursionlimit(max(previous_limit, COMPILE_RECURSION))
        threading.stack_size(COMPILE_STACK)
        try:
            worker = threading.Thread(target=work, name="casadock-compile")
            worker.start()
        finally:
            threading.stack_size(previous_stack)
        worker.join()
        sys.setrecursionlimit(previous_limit)
    if "error" in result:
        raise result["error"]
    return result["code"]


_COMPILE_LOCK = threading.Lock()


def _committed(name: str) -> ModuleType | None:
    try:
        return importlib.import_module(f"casadock.generated.{name}")
    except ModuleNotFoundError:
        return None


def _usable(data: bytes | None, path: Path, name: str, inputs: str) -> ModuleType | None:
    """The module from verified bytes if it runs, has its functions and is up to date."""
    if data is None:
        return None
    try:
        module = _from_source(data, path, name)
        missing = [f for f in getattr(module, "FUNCTIONS", ()) if not callable(getattr(module, f, None))]
        if missing or not hasattr(module, "FUNCTIONS"):
            raise AttributeError(f"missing {', '.join(missing) or 'FUNCTIONS'}")
    except Exception as exc:  # noqa: BLE001 - whatever a broken module raises, it is rebuilt
        discard(path, f"it does not load: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
        return None
    if getattr(module, "INPUTS_SHA256", None) != inputs:
        return None  # stale: the derivation changed since; regenerated below
    return module


def on_demand(name: str, what: str, inputs_hash, target) -> ModuleType:
    """The cached module ``name`` if it is verified and its derivation-input hash is
    ``inputs_hash()``, else generated into the cache by ``target()`` (a
    ``derivation.generate.Target``)."""
    folder = private_dir("generated")
    path = folder / f"{name}.py"
    inputs = inputs_hash()
    module = _usable(verified_bytes(path), path, name, inputs)
    if module is not None:
        return module
    with entry_lock(path):
        module = _usable(verified_bytes(path), path, name, inputs)  # another process may have built it
        if module is not None:
            return module
        progress.say(f"casadock: generating {what} into {folder} (once; later runs reuse it)")
        data = target().render().encode("utf-8")
        try:
            store(path, data)
        except OSError as exc:
            raise CacheError(f"cannot write {str(path)!r}: {exc.strerror or exc}") from None
    return _from_source(data, path, name)


@memo(64)
def generated_module(configuration: str, links: int) -> ModuleType:
    """The generated chain module for a configuration (derivation/chain.py's, or the profiled
    docking chain's, derivation/profiled.py) and link count."""
    name = f"{configuration}_n{links}"
    module = _committed(name)
    if module is not None:
        return module

    def inputs_hash():
        from ..derivation.fingerprint import module_hash

        return module_hash(configuration, links)

    def target():
        from ..derivation import generate

        return generate.chain_target(configuration, links)

    return on_demand(name, f"the {configuration} model for {links} links", inputs_hash, target)


def _single_module(name: str, what: str, hash_name: str, target_name: str) -> ModuleType:
    """A generated module that does not depend on the link count: committed, or generated on
    demand by ``derivation.generate.<target_name>()``, its inputs hashed by
    ``derivation.fingerprint.<hash_name>()`` (both imported only then: they need SymPy's tree)."""
    module = _committed(name)
    if module is not None:
        return module

    def inputs_hash():
        from ..derivation import fingerprint

        return getattr(fingerprint, hash_name)()

    def target():
        from ..derivation import generate

        return getattr(generate, target_name)()

    return on_demand(name, what, inputs_hash, target)


@memo(1)
def boundary_module() -> ModuleType:
    """The generated module of the tip-mass boundary problem."""
    return _single_module("boundary", "the boundary-problem module", "boundary_hash", "boundary_target")


@memo(1)
def spatial_module() -> ModuleType:
    """The generated module of the spatial docking model's pieces."""
    return _single_module("spatial_docking", "the spatial docking model", "spatial_hash", "spatial_target")


@memo(1)
def spatial_retraction_module() -> ModuleType:
    """The generated module of the spatial retraction model's own pieces."""
    return _single_module("spatial_retraction", "the spatial retraction model", "spatial_retraction_hash",
                          "spatial_retraction_target")


@memo(1)
def torsion_module() -> ModuleType:
    """The generated module of the probe's torsional boundary problem."""
    return _single_module("torsion", "the torsional boundary problem", "torsion_hash", "torsion_target")


@memo(1)
def profile_module() -> ModuleType:
    """The generated module of the profiled probe's boundary problems."""
    return _single_module("profile", "the profiled boundary problems", "profile_hash", "profile_target")


def fingerprint(name: str) -> str:
    """The derivation-input hash (``INPUTS_SHA256``, the one its header carries) of the
    generated module ``name``: ``docking_n10``, ``retraction_n5``, ``boundary``,
    ``spatial_docking``, ``torsion`` or ``profile``; the module is loaded (committed or cached) if it was not."""
    singles = {"boundary": boundary_module, "spatial_docking": spatial_module,
               "spatial_retraction": spatial_retraction_module, "torsion": torsion_module, "profile": profile_module}
    if name in singles:
        return singles[name]().INPUTS_SHA256
    configuration, _, links = name.rpartition("_n")
    return generated_module(configuration, int(links)).INPUTS_SHA256
