"""An independent Euler-Bernoulli finite-element model of the probe with tip bodies (tests only).

Cubic Hermite elements (deflection and slope at each node), consistent mass matrices, the tug
and the debris as rigid bodies welded to the end nodes with their centres ``a`` behind the root
and ``d`` beyond the tip: y_c = w - a theta (tug), y_c = w + d theta (debris). Written from the
textbook element matrices, sharing no code with casadock.
"""

from __future__ import annotations

import numpy as np


def element_matrices(EJ: float, mu: float, h: float) -> tuple[np.ndarray, np.ndarray]:
    k = EJ / h**3 * np.array([[12, 6 * h, -12, 6 * h],
                              [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                              [-12, -6 * h, 12, -6 * h],
                              [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    m = mu * h / 420 * np.array([[156, 22 * h, 54, -13 * h],
                                 [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                 [54, 13 * h, 156, -22 * h],
                                 [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    return k, m


def frequencies(*, length, EJ, mu, m1, J1, m2, J2, a=0.0, d=0.0, elements=200, count=4) -> np.ndarray:
    """The first ``count`` elastic circular frequencies [rad/s] (the two rigid modes dropped)."""
    h = length / elements
    n = 2 * (elements + 1)
    K = np.zeros((n, n))
    M = np.zeros((n, n))
    k, m = element_matrices(EJ, mu, h)
    for e in range(elements):
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += k
        M[s, s] += m
    # Tip bodies: kinetic energy 1/2 m (w -+ a theta)^2 + 1/2 J theta^2 at the end nodes.
    for node, mass, inertia, arm in ((0, m1, J1, -a), (elements, m2, J2, d)):
        T = np.array([[1.0, arm], [0.0, 1.0]])  # (y_c, theta) from (w, theta)
        s = slice(2 * node, 2 * node + 2)
        M[s, s] += T.T @ np.diag([mass, inertia]) @ T
    # Shift and invert: the lowest modes become the largest eigenvalues theta = 1/(omega^2 + sigma)
    # of L^-1 M L^-T, K + sigma M = L L^T, which keeps them accurate although the stiffest
    # element modes are ~1e9 times higher and the tip masses ~1e5 times the element masses.
    sigma = 1.0 if max(m1, m2) > 0 else 0.1
    L = np.linalg.cholesky(K + sigma * M)
    X = np.linalg.solve(L, M)
    A = np.linalg.solve(L, X.T)
    theta = np.linalg.eigvalsh((A + A.T) / 2)[::-1][: count + 2]
    w2 = 1.0 / theta - sigma
    return np.sqrt(w2[2:])



# ---------------------------------------------------------------------------------------------
# A probe of varying cross-section: EJ and mu linear along each element
# ---------------------------------------------------------------------------------------------

#: Four Gauss-Legendre points on [0, 1]: exact for degree 7 (mu N_i N_k with N cubic, mu linear).
_G4, _W4 = np.polynomial.legendre.leggauss(4)
_G4, _W4 = (_G4 + 1) / 2, _W4 / 2


def _hermite(t: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Hermite shape functions and their second xi-derivatives at t in [0, 1]: (4, len(t)) each."""
    N = np.array([1 - 3 * t**2 + 2 * t**3, h * (t - 2 * t**2 + t**3), 3 * t**2 - 2 * t**3, h * (t**3 - t**2)])
    d2 = np.array([-6 + 12 * t, h * (-4 + 6 * t), 6 - 12 * t, h * (6 * t - 2)]) / h**2
    return N, d2


def tapered_element_matrices(EJ0, EJ1, mu0, mu1, h):
    """Stiffness and consistent mass of a Hermite element whose EJ and mu are linear from
    (EJ0, mu0) at its first node to (EJ1, mu1) at its second (exact Gauss quadrature)."""
    N, d2 = _hermite(_G4, h)
    EJ = EJ0 + (EJ1 - EJ0) * _G4
    mu = mu0 + (mu1 - mu0) * _G4
    k = h * (d2 * (_W4 * EJ)) @ d2.T
    m = h * (N * (_W4 * mu)) @ N.T
    return k, m


def _mesh(stations, values, elements: int):
    """Nodes and each element's end values of piecewise-linear properties given at ``stations``
    (xi from the root, sorted; two equal stations: a step), about ``elements`` elements in all,
    every station a node."""
    stations = np.asarray(stations, dtype=float)
    total = stations[-1] - stations[0]
    out = []  # (h, [(v0, v1) per property])
    for k in range(len(stations) - 1):
        a, b = stations[k], stations[k + 1]
        if b <= a:
            continue
        count = max(1, round(elements * (b - a) / total))
        for e in range(count):
            f0, f1 = e / count, (e + 1) / count
            out.append(((b - a) / count, [(v[k] + (v[k + 1] - v[k]) * f0, v[k] + (v[k + 1] - v[k]) * f1)
                                          for v in values]))
    return out


def _lowest(K, M, count, rigid, sigma):
    L = np.linalg.cholesky(K + sigma * M)
    X = np.linalg.solve(L, M)
    A = np.linalg.solve(L, X.T)
    theta = np.linalg.eigvalsh((A + A.T) / 2)[::-1][: count + rigid]
    return np.sqrt(1.0 / theta[rigid:] - sigma)


def profile_frequencies(*, stations, EJ, mu, m1, J1, m2, J2, a=0.0, d=0.0, elements=100, count=4) -> np.ndarray:
    """:func:`frequencies` of a probe whose EJ and mu are piecewise linear between ``stations``
    (xi [m] from the tug's end, the first 0, the last the length)."""
    mesh = _mesh(stations, (np.asarray(EJ, float), np.asarray(mu, float)), elements)
    n = 2 * (len(mesh) + 1)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e, (h, ((EJ0, EJ1), (mu0, mu1))) in enumerate(mesh):
        k, m = tapered_element_matrices(EJ0, EJ1, mu0, mu1, h)
        s = slice(2 * e, 2 * e + 4)
        K[s, s] += k
        M[s, s] += m
    for node, mass, inertia, arm in ((0, m1, J1, -a), (len(mesh), m2, J2, d)):
        T = np.array([[1.0, arm], [0.0, 1.0]])
        s = slice(2 * node, 2 * node + 2)
        M[s, s] += T.T @ np.diag([mass, inertia]) @ T
    return _lowest(K, M, count, 2, 1.0 if max(m1, m2) > 0 else 0.1)


def torsion_frequencies(*, stations, GJ, iota, I1, I2, elements=200, count=4) -> np.ndarray:
    """Elastic torsional circular frequencies [rad/s] of a shaft with GJ and iota piecewise
    linear between ``stations`` (xi [m] from the tug), the axial inertias I1 (tug) and I2
    (debris) at its ends: linear elements, consistent mass (the rigid rotation dropped)."""
    mesh = _mesh(stations, (np.asarray(GJ, float), np.asarray(iota, float)), elements)
    n = len(mesh) + 1
    K, M = np.zeros((n, n)), np.zeros((n, n))
    g, w = np.polynomial.legendre.leggauss(2)
    g, w = (g + 1) / 2, w / 2
    for e, (h, ((G0, G1), (i0, i1))) in enumerate(mesh):
        N = np.array([1 - g, g])
        k = (G0 + G1) / 2 / h * np.array([[1.0, -1.0], [-1.0, 1.0]])
        m = h * (N * (w * (i0 + (i1 - i0) * g))) @ N.T
        K[e:e + 2, e:e + 2] += k
        M[e:e + 2, e:e + 2] += m
    M[0, 0] += I1
    M[-1, -1] += I2
    return _lowest(K, M, count, 1, 1.0)


def richardson(fine: np.ndarray, coarse: np.ndarray, order: int) -> np.ndarray:
    """The extrapolation of two results at element sizes h and 2h whose error is ~ h^order."""
    return (2**order * fine - coarse) / (2**order - 1)
