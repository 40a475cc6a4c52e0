"""CasADi functions compiled to C by the machine's compiler, cached on disk.

CasADi evaluates an SX function by interpreting its instruction list; the same function
generated as C and compiled runs without that interpretation, several times faster for the
largest functions (docs/performance.md).
Compiling the largest takes tens of seconds, so each shared library is kept in the folder
``compiled`` of casadock's user cache (casadock.model.cache.cache_dir), named by the hash of its C
source and flags: a set of functions is compiled once per machine, and reused whatever the
scenario's numbers as long as those are inputs rather than constants.

The compiler is ``$CC``, else gcc, else cc. A compiled function has only the derivatives
compiled with it.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import casadi as ca

from .cache import discard, entry_lock, private_dir, store, verified_bytes


def compiler() -> str | None:
    """Path of the C compiler, or None."""
    for name in (os.environ.get("CC"), "gcc", "cc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def compile_functions(functions: list[ca.Function], optimisation: str = "-O2", log=None,
                      derivatives: tuple[ca.Function, ...] = (), options: dict | None = None) -> list[ca.Function]:
    """``functions`` compiled into one shared library, or loaded from the cache if it is there,
    as CasADi external functions with the same names, inputs, outputs and sparsity. The
    ``derivatives`` (e.g. ``f.forward(1)``, ``f.reverse(1)``) go into the library too, where
    CasADi finds them by name when it differentiates the external ``f``; ``options`` go to
    ``casadi.external`` (e.g. ``{"enable_fd": True}``: derivatives by finite differences, for
    a function whose derivatives a caller needs to exist but never evaluates). ``log(msg)``
    hears of a compilation. Raises RuntimeError naming the compiler when there is none or it fails.

    A cached library is loaded only after its bytes match the SHA-256 recorded when it was
    built (casadock.model.cache): a truncated or altered file is discarded and rebuilt, never
    mapped (a truncated library would kill the process with SIGBUS), and one that does not
    load is rebuilt once."""
    cc = compiler()
    if cc is None:
        raise RuntimeError("no C compiler found (tried $CC, gcc, cc)")
    flags = (optimisation, "-fPIC", "-shared")
    gen = ca.CodeGenerator("casadock_functions.c")
    for f in (*functions, *derivatives):
        gen.add(f)
    source = gen.dump()
    key = hashlib.sha256((source + " ".join(flags)).encode()).hexdigest()[:20]
    folder = private_dir("compiled")
    lib = folder / f"functions_{key}.so"
    names = ", ".join(f.name() for f in functions)
    for attempt in range(2):
        try:
            if verified_bytes(lib) is None:
                with entry_lock(lib):
                    if verified_bytes(lib) is None:  # another process may have built it meanwhile
                        if log:
                            log(f"compiling {names} to C with {Path(cc).name} {optimisation} (once per machine: "
                                f"{folder})")
                        with tempfile.TemporaryDirectory(dir=folder) as tmp:
                            c_file, so_file = Path(tmp) / "functions.c", Path(tmp) / "functions.so"
                            c_file.write_text(source)
                            subprocess.run([cc, *flags, str(c_file), "-o", str(so_file), "-lm"], check=True,
                                           capture_output=True, text=True)
                            store(lib, so_file.read_bytes())  # atomic, then its manifest
        except (OSError, subprocess.CalledProcessError) as exc:
            detail = (getattr(exc, "stderr", None) or str(exc)).strip()
            raise RuntimeError(f"compiling {names} with {cc} failed: "
                               f"{detail.splitlines()[-1] if detail else exc!r}") from None
        try:
            loaded = _external(functions, lib, fresh=attempt > 0, options=options or {})
        except RuntimeError as exc:
            if attempt:
                raise RuntimeError(f"the compiled library {lib} does not load: {str(exc).splitlines()[-1]}") from None
            discard(lib, "it does not load")
            continue
        odd = next((f.name() for f, g in zip(functions, loaded) if not _same_signature(f, g)), None)
        if odd is None:
            return loaded
        if attempt:
            raise RuntimeError(f"the compiled library {lib} does not hold the functions it was built for ({odd})")
        discard(lib, f"its {odd} has other inputs or outputs than the one it is loaded for")
    raise AssertionError("unreachable")


def _external(functions: list[ca.Function], lib: Path, fresh: bool, options: dict) -> list[ca.Function]:
    """``functions`` loaded from ``lib``; ``fresh``: through a new name, since the dynamic loader
    hands a process the library it already loaded from a path again, even after the file
    under that path was discarded and rebuilt."""
    if not fresh:
        return [ca.external(f.name(), str(lib), options) for f in functions]
    alias = lib.with_name(f".{lib.stem}.{os.getpid()}.{time.monotonic_ns()}.so")
    shutil.copyfile(lib, alias)
    try:
        return [ca.external(f.name(), str(alias), options) for f in functions]
    finally:
        alias.unlink(missing_ok=True)  # the process keeps its mapping


def _same_signature(f: ca.Function, g: ca.Function) -> bool:
    """Whether ``g`` takes and gives what ``f`` does: the same number of inputs and outputs,
    each of the same sparsity (a library under another entry's name would not)."""
    return (f.n_in() == g.n_in() and f.n_out() == g.n_out()
            and all(f.sparsity_in(i) == g.sparsity_in(i) for i in range(f.n_in()))
            and all(f.sparsity_out(i) == g.sparsity_out(i) for i in range(f.n_out())))
