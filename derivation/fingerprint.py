"""Hash of the derivation inputs, importable without SymPy.

The runtime uses it to tell whether a cached generated module is still current; the
generator writes it into every header.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

HERE = Path(__file__).resolve().parent

#: The derivation files that determine the chain modules' text.
CHAIN_SOURCES = ("symbols.py", "planar.py", "chain.py", "emit.py", "chain_module.py")

#: The profiled docking chain's configuration (derivation/profiled.py), named here so that the
#: runtime can tell its modules' hash without SymPy.
PROFILED_CONFIGURATION = "docking_profiled"

#: The derivation files that determine the profiled docking chain's modules.
PROFILED_SOURCES = CHAIN_SOURCES + ("profiled.py", "profiled_module.py")

#: The profiled retraction chain's configuration (derivation/profiled_retraction.py).
PROFILED_RETRACTION_CONFIGURATION = "retraction_profiled"

#: The derivation files that determine the profiled retraction chain's modules.
PROFILED_RETRACTION_SOURCES = PROFILED_SOURCES + ("profiled_retraction.py", "profiled_retraction_module.py")

#: The derivation files that determine the boundary-problem module's text (chain_module.py
#: supplies its header and parameter argument).
BOUNDARY_SOURCES = ("symbols.py", "emit.py", "chain_module.py", "boundary.py", "boundary_module.py")


#: The derivation files that determine the spatial docking module's text.
SPATIAL_SOURCES = ("symbols.py", "planar.py", "chain.py", "emit.py", "chain_module.py", "spatial.py", "spatial_module.py")

#: The derivation files that determine the spatial retraction module's text.
SPATIAL_RETRACTION_SOURCES = SPATIAL_SOURCES + ("spatial_retraction.py", "spatial_retraction_module.py")

#: The derivation files that determine the torsional boundary problem's module.
TORSION_SOURCES = ("symbols.py", "planar.py", "chain.py", "emit.py", "chain_module.py", "spatial.py", "torsion.py",
                   "torsion_module.py")

#: The derivation files that determine the profiled probe's boundary-problem module.
PROFILE_SOURCES = ("symbols.py", "planar.py", "chain.py", "emit.py", "chain_module.py", "boundary.py", "spatial.py",
                   "profile.py", "profile_module.py")


def inputs_hash(sources: tuple[str, ...], *extra: str) -> str:
    h = hashlib.sha256()
    for name in sources:
        h.update(name.encode())
        h.update((HERE / name).read_bytes())
    for e in extra:
        h.update(e.encode())
    return h.hexdigest()


def chain_hash(configuration: str, links: int) -> str:
    return inputs_hash(CHAIN_SOURCES, configuration, str(links))


def profiled_hash(links: int) -> str:
    return inputs_hash(PROFILED_SOURCES, PROFILED_CONFIGURATION, str(links))


def profiled_retraction_hash(links: int) -> str:
    return inputs_hash(PROFILED_RETRACTION_SOURCES, PROFILED_RETRACTION_CONFIGURATION, str(links))


def module_hash(configuration: str, links: int) -> str:
    """The inputs hash of the chain module of ``configuration`` (chain.py's or a profiled one)."""
    if configuration == PROFILED_CONFIGURATION:
        return profiled_hash(links)
    if configuration == PROFILED_RETRACTION_CONFIGURATION:
        return profiled_retraction_hash(links)
    return chain_hash(configuration, links)


def boundary_hash() -> str:
    return inputs_hash(BOUNDARY_SOURCES, "boundary")


def spatial_hash() -> str:
    return inputs_hash(SPATIAL_SOURCES, "spatial_docking")


def spatial_retraction_hash() -> str:
    return inputs_hash(SPATIAL_RETRACTION_SOURCES, "spatial_retraction")


def torsion_hash() -> str:
    return inputs_hash(TORSION_SOURCES, "torsion")


def profile_hash() -> str:
    return inputs_hash(PROFILE_SOURCES, "profile")
