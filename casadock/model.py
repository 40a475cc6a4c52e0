"""Model assembly: load a generated module and build the CasADi functions the studies use.

Generated modules are looked up, in order, in the committed ``casadock.generated`` package
and in the user cache (``$CASADOCK_CACHE``, else ``$XDG_CACHE_HOME/casadock``, else
``~/.cache/casadock``), where any other link count is generated on first use (this needs
SymPy and takes a few seconds; it is done once). A cached module whose derivation-input hash
no longer matches the installed derivation is regenerated.
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import sys
import warnings
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Callable

import casadi as ca
import numpy as np

from .compiled import compile_functions
from .derivation.fingerprint import chain_hash
from .params import Scenario


def cache_dir() -> Path:
    if os.environ.get("CASADOCK_CACHE"):
        return Path(os.environ["CASADOCK_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "casadock"


def _module_name(configuration: str, links: int) -> str:
    return f"{configuration}_n{links}"


def _from_file(path: Path, name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f"casadock_cache_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_generated(name: str, inputs_sha256: str, target: Callable[[], object], what: str) -> ModuleType:
    """The generated module ``name`` whose derivation-input hash is ``inputs_sha256``: the
    committed one if current, else the user cache's, else generated into the cache by
    ``target()`` (a ``derivation.generate.Target``; building it imports SymPy)."""
    try:
        module = importlib.import_module(f"casadock.generated.{name}")
        if module.INPUTS_SHA256 == inputs_sha256:
            return module
    except ModuleNotFoundError:
        pass
    path = cache_dir() / "generated" / f"{name}.py"
    if path.exists():
        module = _from_file(path, name)
        if getattr(module, "INPUTS_SHA256", None) == inputs_sha256:
            return module
    from .derivation import generate  # needs SymPy: only on this path

    print(f"casadock: generating {what} into {path.parent} (once; later runs reuse it)", file=sys.stderr)
    generate.write(target(), path.parent)
    return _from_file(path, name)


def generated_module(configuration: str, links: int) -> ModuleType:
    """The generated chain module for a configuration and link count."""

    def target():
        from .derivation import generate

        return generate.chain_target(configuration, links)

    return load_generated(_module_name(configuration, links), chain_hash(configuration, links), target,
                          f"the {configuration} model for {links} links")


@dataclass(frozen=True)
class ChainModel:
    """The CasADi functions of one configuration and link count, plus the ODE assembled from them.

    State ``x = (q, qd)``; the ODE is ``x' = (qd, M(q, p)^-1 F(q, qd, p))``, the linear system
    solved numerically by CasADi (LDL), never inverted symbolically.
    """

    configuration: str
    links: int
    coordinates: tuple[str, ...]
    parameter_names: tuple[str, ...]
    functions: dict[str, ca.Function]
    ode: ca.Function  # (x, p) -> xdot
    accelerations: ca.Function  # (x, p) -> qdd

    @property
    def nq(self) -> int:
        return len(self.coordinates)

    def index(self, coordinate: str) -> int:
        return self.coordinates.index(coordinate)

    def parameter_vector(self, scenario: Scenario) -> np.ndarray:
        """``p`` in the generated order, from a scenario (SI units throughout)."""
        return np.array([float(scenario.value(name)) for name in self.parameter_names])

    def __getitem__(self, name: str) -> ca.Function:
        return self.functions[name]


#: Besides the ODE and the accelerations, the functions evaluated at every output point,
#: which ``compiled`` models turn into machine code.
HOT_FUNCTIONS = ("tip", "contact", "energy", "momentum")


@lru_cache(maxsize=None)
def chain_model(configuration: str, links: int, compiled: bool = False) -> ChainModel:
    """The model of ``configuration`` with ``links`` links. ``compiled`` turns the ODE, the
    accelerations and the HOT_FUNCTIONS into C (casadock.compiled: a few seconds of gcc, once
    per machine; the docking run is then about twice as fast), falling back to the
    interpreted functions, with a warning, where compilation fails. Compiled functions have no derivatives: for explicit
    integrators and output evaluation only."""
    module = generated_module(configuration, links)
    functions = {name: getattr(module, name)() for name in module.FUNCTIONS}
    nq = len(module.COORDINATES)
    x = ca.MX.sym("x", 2 * nq)
    p = ca.MX.sym("p", len(module.PARAMETERS))
    q, qd = x[:nq], x[nq:]
    M = functions["mass_matrix"](q, p)
    F = functions["forces"](q, qd, p)
    qdd = ca.solve(M, F, "ldl")
    ode = ca.Function("ode", [x, p], [ca.vertcat(qd, qdd)], ["x", "p"], ["xdot"])
    acc = ca.Function("accelerations", [x, p], [qdd], ["x", "p"], ["qdd"])
    if compiled:
        hot = [name for name in HOT_FUNCTIONS if name in functions]
        try:
            # -O2 ran the accelerations twice as fast as -O1 for a second more of compilation
            ode, acc, *fast = compile_functions([ode, acc, *(functions[name] for name in hot)], "-O2")
            functions.update(zip(hot, fast))
        except RuntimeError as exc:
            warnings.warn(f"{exc}; using the interpreted functions", RuntimeWarning, stacklevel=2)
    return ChainModel(
        configuration=configuration,
        links=links,
        coordinates=tuple(c for c, _ in module.COORDINATES),
        parameter_names=tuple(n for n, _ in module.PARAMETERS),
        functions=functions,
        ode=ode,
        accelerations=acc,
    )
