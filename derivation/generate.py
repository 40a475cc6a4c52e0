"""Writers of generated/: the only code that creates or checks the generated modules."""

from __future__ import annotations

import difflib
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from . import (boundary_module, chain, chain_module, profile_module, profiled, profiled_module, profiled_retraction,
               profiled_retraction_module, spatial_module, spatial_retraction_module, torsion_module)
from .fingerprint import HERE

#: generated/ beside derivation/ (repo) or casadock/generated beside casadock/derivation (installed).
DEFAULT_TARGET = HERE.parent / "generated"

#: Link counts whose chain modules are committed: the reference n and the small n of the tests.
COMMITTED_LINKS = (1, 2, 3, 10)
COMMITTED_CONFIGURATIONS = ("docking", "retraction")
#: Every configuration a chain module is generated for: derivation/chain.py's and the profiled ones.
CONFIGURATIONS = chain.CONFIGURATIONS + (profiled.CONFIGURATION, profiled_retraction.CONFIGURATION)
#: Link counts whose profiled docking modules are committed: the reference n and the tests' n.
COMMITTED_PROFILED_LINKS = (3, 10)
#: ... and of the profiled retraction modules.
COMMITTED_PROFILED_RETRACTION_LINKS = (2, 3, 10)


@dataclass(frozen=True)
class Target:
    """One generated module: its file name (without .py) and the function that renders it."""

    name: str
    render: Callable[[], str]


def chain_target(configuration: str, links: int) -> Target:
    """The chain module of one configuration (derivation/chain.py's, or the profiled docking
    or retraction chain, derivation/profiled.py, derivation/profiled_retraction.py) and link count."""
    if configuration == profiled.CONFIGURATION:
        return Target(profiled_module.name(links), lambda: profiled_module.render(links))
    if configuration == profiled_retraction.CONFIGURATION:
        return Target(profiled_retraction_module.name(links), lambda: profiled_retraction_module.render(links))
    return Target(chain_module.module_name(configuration, links),
                  lambda: chain_module.render(configuration, links))


def boundary_target() -> Target:
    return Target(boundary_module.MODULE, boundary_module.render)


def spatial_target() -> Target:
    return Target(spatial_module.MODULE, spatial_module.render)


def spatial_retraction_target() -> Target:
    return Target(spatial_retraction_module.MODULE, spatial_retraction_module.render)


def torsion_target() -> Target:
    return Target(torsion_module.MODULE, torsion_module.render)


def profile_target() -> Target:
    return Target(profile_module.MODULE, profile_module.render)


def committed() -> list[Target]:
    """Every module that lives in the repository's generated/."""
    chains = [chain_target(c, n) for c in COMMITTED_CONFIGURATIONS for n in COMMITTED_LINKS]
    chains += [chain_target(profiled.CONFIGURATION, n) for n in COMMITTED_PROFILED_LINKS]
    chains += [chain_target(profiled_retraction.CONFIGURATION, n) for n in COMMITTED_PROFILED_RETRACTION_LINKS]
    return chains + [boundary_target(), spatial_target(), spatial_retraction_target(), torsion_target(), profile_target()]


def write(target: Target, into: Path = DEFAULT_TARGET) -> Path:
    into.mkdir(parents=True, exist_ok=True)
    path = into / f"{target.name}.py"
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=into)  # a unique name
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(target.render())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)  # atomic: a concurrent reader never sees half a module
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def check(target: Target, into: Path = DEFAULT_TARGET) -> str | None:
    """None when the module in ``into`` is up to date, else a one-line diff summary."""
    path = into / f"{target.name}.py"
    if not path.exists():
        return f"{path}: missing"
    current, fresh = path.read_text(), target.render()
    if current == fresh:
        return None
    diff = [d for d in difflib.unified_diff(current.splitlines(), fresh.splitlines(), lineterm="", n=0)
            if d[:1] in "+-" and not d.startswith(("+++", "---"))]
    return f"{path}: stale ({len(diff)} lines differ; first: {diff[0][:100] if diff else ''})"
