"""A linearised planar chain of rigid links, and its torsion, built from casadock.model.links'
LinkProperties alone (tests only): the independent small model the profiled chain's
convergence to the continuum is measured with (tests/test_profile_modes.py,
benchmarks/profile_convergence.py)."""

from __future__ import annotations

import numpy as np

from casadock.model.links import link_properties
from casadock.params import Scenario


def chain_bending(sc: Scenario, length: float, n: int) -> np.ndarray:
    """Elastic frequencies of the linearised planar chain: the root's lateral displacement y,
    the tug's angle and the links' absolute angles; the debris welded to the last link (its
    centre d beyond the tip), the tug's centre a behind the root."""
    L = link_properties(sc, length, n)
    h = L.length
    size = n + 2  # y, tug angle, link angles
    rows, weights = [], []

    def lateral(arm_link=None, arm=0.0, joint=0):
        """The row of the lateral displacement of a point ``arm`` along link ``arm_link``
        beyond joint ``joint`` (y + h sum of the earlier links' angles)."""
        r = np.zeros(size)
        r[0] = 1.0
        r[2:2 + joint] += h
        if arm_link is not None:
            r[2 + arm_link] += arm
        return r

    tug = lateral()
    tug[1] -= sc.tug.probe_offset
    rows += [tug, np.eye(size)[1]]
    weights += [sc.tug.mass, sc.tug.inertia]
    for i in range(n):
        rows += [lateral(i, L.centre[i], i), np.eye(size)[2 + i]]
        weights += [L.mass[i], L.inertia[i]]
    rows += [lateral(n - 1, h + sc.nozzle.throat_distance, n - 1), np.eye(size)[1 + n]]
    weights += [sc.debris.mass, sc.debris.inertia]
    A = np.array(rows)
    M = A.T @ np.diag(weights) @ A
    D = np.zeros((n, size))  # joint j bends link j against link j - 1 (the tug for j = 0)
    for j in range(n):
        D[j, 2 + j], D[j, 1 + j] = 1.0, -1.0
    K = D.T @ np.diag(L.joint_stiffness) @ D
    return elastic(K, M, 2)


def chain_torsion(sc: Scenario, length: float, n: int) -> np.ndarray:
    """Elastic torsional frequencies of the chain: the tug's and the links' twists, the debris
    latched to the last link."""
    L = link_properties(sc, length, n)
    M = np.diag(np.r_[sc.tug.axial_inertia, L.polar_inertia])
    M[-1, -1] += sc.debris.axial_inertia
    D = np.zeros((n, n + 1))
    for j in range(n):
        D[j, j + 1], D[j, j] = 1.0, -1.0
    return elastic(D.T @ np.diag(L.torsional_stiffness) @ D, M, 1)


def elastic(K, M, rigid, sigma=0.01):
    """omega [rad/s] of K v = omega^2 M v above its ``rigid`` zero modes, through the Cholesky
    factor of K + sigma M (the light, short links make M ill-conditioned at large n)."""
    Lc = np.linalg.cholesky(K + sigma * M)
    A = np.linalg.solve(Lc, np.linalg.solve(Lc, M).T)
    theta = np.linalg.eigvalsh((A + A.T) / 2)[::-1]
    w2 = 1 / theta - sigma
    assert np.all(np.abs(w2[:rigid]) < 1e-8 * w2[rigid])  # the rigid modes: zero to round-off
    return np.sqrt(w2[rigid:])
