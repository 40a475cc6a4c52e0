"""Helpers of the spatial model's tests: its parameter vector with chosen values (some outside
what a Scenario allows, as a wall switched off), and the model linearised at the straight state
at rest (the Hessians of its kinetic energy in chosen rates and of its elastic energy in chosen
coordinates)."""

from __future__ import annotations

import casadi as ca
import numpy as np

from casadock.model.cache import spatial_module


#: the spatial-only values the tests use (a thin aluminium tube of the long probe's EJ and mu:
#: GJ = EJ / (1 + nu), iota = mu r^2 with r = 1.2 cm; a tug and a debris of distinct axial inertia)
SPATIAL = {"tug.axial_inertia": 60.0, "probe.torsional_stiffness": 1460.0,
           "probe.polar_inertia_per_length": 1.5e-4, "debris.axial_inertia": 600.0}


def parameters(model, scenario, **values) -> np.ndarray:
    """The model's parameter vector: ``values`` (dotted names), then :data:`SPATIAL`, then the
    scenario's; the links and joints those of the uniform probe, written out here: mass mu h at
    h/2, bending inertia mu h^3/12, polar inertia iota h, springs EJ/h and GJ/h, damper D/h."""
    merged = {**SPATIAL, **values}
    value = {k: merged[k] if k in merged else float(scenario.value(k)) for k, _ in spatial_module().PARAMETERS}
    h = value["probe.length"] / model.links
    mu, EJ, GJ = value["probe.mass_per_length"], value["probe.bending_stiffness"], value["probe.torsional_stiffness"]
    per = {"link_{}.mass": mu * h, "link_{}.centre": h / 2, "link_{}.inertia": mu * h**3 / 12,
           "link_{}.polar_inertia": value["probe.polar_inertia_per_length"] * h, "joint_{}.stiffness": EJ / h,
           "joint_{}.torsional_stiffness": GJ / h, "joint_{}.damping": value["probe.joint_damping"] / h}
    value.update({name.format(i + 1): v for name, v in per.items() for i in range(model.links)})
    return np.array([value[k] for k in model.parameter_names])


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
