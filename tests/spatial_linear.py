"""The spatial model linearised at the straight state at rest, for the tests of its modes: the
Hessians of its kinetic energy in chosen rates and of its elastic energy in chosen coordinates."""

from __future__ import annotations

import casadi as ca
import numpy as np


def linearised_frequencies(model, p, rates: list[int], positions: list[int], rigid: int) -> np.ndarray:
    """The elastic circular frequencies [rad/s] of the family spanned by ``rates`` (indices into
    the state: the first ``rigid`` of them rigid motions, which no spring holds) and the
    ``positions`` that the springs act on (one for each of the other rates), the tug and the
    probe straight at rest, the debris far away. Asserts the rigid modes' frequencies vanish."""
    L = model.layout
    x = ca.SX.sym("x", L.size)
    kinetic, elastic, _ = model.energy(x, p)
    x0 = np.zeros(L.size)
    x0[L.q_tug.start] = x0[L.q_debris.start] = 1.0
    x0[L.r_debris] = [1e3, 0.0, 0.0]

    def hessian(energy, where):  # one reverse sweep, then forward sweeps along ``where`` only
        rows = ca.jacobian(ca.gradient(energy, x)[where], x)
        return np.asarray(ca.Function("H", [x], [rows])(x0))[:, where]

    M = hessian(kinetic, rates)
    K = np.zeros_like(M)
    K[rigid:, rigid:] = hessian(elastic, positions)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    assert np.all(np.abs(w2[:rigid]) <= 1e-9 * w2[rigid]), w2[:rigid + 1]
    return np.sqrt(w2[rigid:])
