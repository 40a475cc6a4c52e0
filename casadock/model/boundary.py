"""The tip-mass boundary problem's generated functions (derivation/boundary.py), by name."""

from __future__ import annotations

import casadi as ca
import numpy as np

from ..memo import memo
from ..params import Scenario
from .cache import boundary_module


@memo(32)
def function(name: str) -> ca.Function:
    """The generated function ``name`` (see the module's FUNCTIONS)."""
    return getattr(boundary_module(), name)()


@memo(64)
def _mapped(name: str, n: int) -> ca.Function:
    return function(name).map(n)


def call(name: str, *args) -> list[np.ndarray]:
    """Evaluate a generated function on N points at once (columns); outputs as numpy arrays."""
    n = max(np.shape(a)[-1] if np.ndim(a) == 2 else np.size(a) for a in args)
    cols = [np.atleast_2d(np.asarray(a, dtype=float)) if np.ndim(a) != 2 else np.asarray(a, float) for a in args]
    cols = [np.repeat(c, n, axis=1) if c.shape[1] == 1 and n > 1 else c for c in cols]
    out = _mapped(name, n)(*cols)
    out = out if isinstance(out, (list, tuple)) else [out]
    return [np.asarray(o) for o in out]


def parameter_names() -> tuple[str, ...]:
    return tuple(n for n, _ in boundary_module().PARAMETERS)


def parameter_vector(params: Scenario, length: float | None = None) -> np.ndarray:
    """``p`` of the generated functions (SI), with the probe length replaced if given."""
    values = {n: float(params.value(n)) for n in parameter_names()}
    if length is not None:
        values["probe.length"] = float(length)
    return np.array([values[n] for n in parameter_names()])
