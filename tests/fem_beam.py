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

