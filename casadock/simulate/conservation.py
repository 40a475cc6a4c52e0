"""The integration's own check: energy and momenta along a run, and their drifts.

The contact force is internal and the docking undamped by default, so the linear and angular
momenta are conserved exactly by the equations, and the energy (kinetic + elastic + contact,
plus what the structural damping dissipated) too: what they drift by is the integration's
error. They are evaluated at every DIAGNOSTIC_STRIDE-th output point and at every point in
contact, where that error is made, by one function of a block of states (:func:`conservation_function`).
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..model import PlanarModel
from .evaluation import Evaluation

DIAGNOSTIC_STRIDE = 10
#: States per call of the conservation function: the points are evaluated a block at a time
#: through one buffer (the last block padded with copies of its last point), not converted to
#: and from CasADi matrices in one call of the whole run.
BLOCK = 256


@dataclass(frozen=True)
class Conservation:
    """Energy and momenta at the points of a run they were evaluated at, and the summary's four
    figures from them (all empty and None where the run skips them)."""

    t: np.ndarray  # (K,) s
    energy: np.ndarray  # (K,) J, kinetic + elastic + contact
    # (K, 3) px, py [kg m/s], H about the initial centre of mass [kg m^2/s]; spatial: (K, 6), the
    # linear momentum and H, three components each
    momentum: np.ndarray
    momentum_drift_rel: float | None = None
    angular_momentum_drift_rel: float | None = None
    # |T + V + V_c + dissipated - the start's|, relative: the integration error alone
    energy_drift_rel: float | None = None
    dissipated_energy_J: float | None = None

    def drifts(self) -> dict[str, float | None]:
        """The summary's fields (DIAGNOSTIC_FIELDS) by name."""
        return {name: getattr(self, name) for name in DIAGNOSTIC_FIELDS}

    @classmethod
    def skipped(cls, t: np.ndarray, components: int = 3) -> Conservation:
        """No points: a run that skips its diagnostics (``components`` of the momenta: 6 in 3-D)."""
        return cls(t[:0], np.zeros(0), np.zeros((0, components)))


#: The summary's fields that come from energy and momenta (None without them).
DIAGNOSTIC_FIELDS = ("momentum_drift_rel", "angular_momentum_drift_rel", "energy_drift_rel", "dissipated_energy_J")


def conservation_function(model) -> ca.Function:
    """(X, p) -> rows kinetic, elastic and contact energy [J], linear momentum [kg m/s] and
    angular momentum about the origin [kg m^2/s], a column per state of X (nx x BLOCK): the
    model's ``invariants`` (a docking model: casadock.simulate.functions.DockingModel)."""
    X, p = ca.MX.sym("X", model.nx, BLOCK), ca.MX.sym("p", len(model.parameter_names))
    rows = model.invariants(X, p)
    return ca.Function("docking_conservation", [X, p], [ca.vertcat(*rows)])


def _picked(t: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """The output points whose energy and momenta are evaluated: every DIAGNOSTIC_STRIDE-th,
    the last, and every one in contact (``normal`` (N, walls) > 0)."""
    pick = np.zeros(t.size, dtype=bool)
    pick[::DIAGNOSTIC_STRIDE] = True
    pick[-1] = True
    pick |= normal.max(axis=1) > 0
    return pick


def _evaluated(function: ca.Function, states: np.ndarray, p) -> np.ndarray:
    """``function``'s rows at each of ``states`` (rows), a block of BLOCK at a time."""
    evaluate = Evaluation(function)
    blocks = []
    for k in range(0, len(states), BLOCK):
        block = states[k:k + BLOCK]
        if len(block) < BLOCK:
            block = np.concatenate([block, np.repeat(block[-1:], BLOCK - len(block), axis=0)])
        blocks.append(evaluate(block.ravel(), p))
    return np.concatenate(blocks)[:len(states)]


def _relative(drift: float, reference: float) -> float | None:
    """``drift / reference``; None where the reference is zero (a start at rest, or one so
    slow that its momentum's square underflows): a relative drift of nothing is no figure,
    and 0 / 0 is no overflow."""
    return float(drift / reference) if reference > 0 else None


def conservation(model: PlanarModel, function: ca.Function, p, c, t, X, normal) -> Conservation:
    """Energy and momenta of the run (t, X: (N, 2 nq) states) at every DIAGNOSTIC_STRIDE-th
    output point and every point in contact (``normal`` (N, walls) > 0), by ``function``
    (:func:`conservation_function`, maybe compiled); the structural damping's dissipation
    (input ``c``) by the trapezoid rule over the whole output grid."""
    nq = model.nq
    pick = _picked(t, normal)
    rows = _evaluated(function, X[pick], p)
    kin, el, con, lin, ang = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3:5], rows[:, 5]
    _, centre, _ = model["mass_properties"](X[:1, :nq].T, p)
    cx, cy = centre.full().ravel()
    # Angular momentum about the (fixed) initial centre of mass: H_O - r_G0 x p.
    H = ang - (cx * lin[:, 1] - cy * lin[:, 0])
    dissipated = np.zeros(t.size)
    if np.any(c):
        P_d = np.asarray(model.damping.map(t.size)(X[:, nq:].T, c)[1]).ravel()
        dissipated[1:] = np.cumsum((P_d[1:] + P_d[:-1]) / 2 * np.diff(t))
    energy = kin + el + con
    return Conservation(
        t[pick], energy, np.column_stack([lin, H]),
        momentum_drift_rel=_relative(np.linalg.norm(lin - lin[0], axis=1).max(), np.linalg.norm(lin[0])),
        angular_momentum_drift_rel=_relative(np.abs(H - H[0]).max(), abs(H[0])),
        energy_drift_rel=_relative(np.abs(energy + dissipated[pick] - energy[0]).max(), energy[0]),
        dissipated_energy_J=float(dissipated[-1]),
    )


def spatial_conservation(model, function: ca.Function, p, t, X, normal) -> Conservation:
    """As :func:`conservation`, for the spatial model (casadock.model.spatial, undamped):
    ``momentum`` (K, 6) holds the linear momentum and the angular momentum about the initial
    centre of mass, three components each."""
    pick = _picked(t, normal)
    rows = _evaluated(function, X[pick], p)
    energy, lin, ang = rows[:, 0] + rows[:, 1] + rows[:, 2], rows[:, 3:6], rows[:, 6:9]
    centre = np.asarray(model.mass_properties(X[0], p)[1]).ravel()
    H = ang - np.cross(centre, lin)  # about the initial centre of mass: H_O - r_G0 x p
    return Conservation(
        t[pick], energy, np.column_stack([lin, H]),
        momentum_drift_rel=_relative(np.linalg.norm(lin - lin[0], axis=1).max(), np.linalg.norm(lin[0])),
        angular_momentum_drift_rel=_relative(np.linalg.norm(H - H[0], axis=1).max(), np.linalg.norm(H[0])),
        energy_drift_rel=_relative(np.abs(energy - energy[0]).max(), energy[0]),
        dissipated_energy_J=0.0,
    )
