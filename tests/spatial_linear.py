"""Helpers of the spatial model's tests: its parameter vector with chosen values (some outside
what a Scenario allows, as a wall switched off), and the model linearised at the straight state
at rest (the Hessians of its kinetic energy in chosen rates and of its elastic energy in chosen
coordinates)."""

from __future__ import annotations

import casadi as ca
import numpy as np


#: the spatial-only values the tests use (a thin aluminium tube of the long probe's EJ and mu:
#: GJ = EJ / (1 + nu), iota = mu r^2 with r = 1.2 cm; a tug and a debris of distinct axial inertia)
SPATIAL = {"tug.axial_inertia": 60.0, "probe.torsional_stiffness": 1460.0,
           "probe.polar_inertia_per_length": 1.5e-4, "debris.axial_inertia": 600.0}


def parameters(model, scenario, **values) -> np.ndarray:
    """The model's parameter vector: ``values`` (dotted names), then :data:`SPATIAL`, then the
    scenario's."""
    merged = {**SPATIAL, **values}
    return np.array([merged[k] if k in merged else float(scenario.value(k)) for k in model.parameter_names])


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
