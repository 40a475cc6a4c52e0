"""Structural damping of the probe as a modal damping ratio, at every deployed length.

The probe's joints are where its bending lives: the joint angles psi = B q (psi_1 = phi_1 -
theta_tug, psi_j = phi_j - phi_(j-1); B constant, 0/+-1, read off the derivation's
``joint_moments``). Structural damping is a Rayleigh dissipation function in the joint rates,

    R = 1/2 psi'^T C_j psi'   [W],     Q_d = -dR/dq' = -B^T C_j B q'   [N, N m],

so it is a set of internal moments between neighbouring bodies: it conserves linear and
angular momentum exactly (any C_j), and it vanishes on every rigid motion (B q' = 0 there),
also in the large, nonlinear motion. The dissipated power is P_d = psi'^T C_j psi' >= 0.

C_j is chosen so that the chain linearised at the straight probe, M x'' + C x' + K x = 0 with
K = B^T diag(EJ/h) B and C = B^T C_j B, has every elastic mode damped at the ratio zeta:

    C = M S diag(2 zeta omega_k) S^T M,     C_j = B^+T C B^+,

S the mass-normalised elastic mode shapes (S^T M S = I, so S^T C S = diag(2 zeta omega_k):
exactly modal). C is zero on the rigid modes, which span null(B), so it is of the form
B^T C_j B and B^+ (B's pseudo-inverse) recovers C_j uniquely. A Kelvin-Voigt joint damper
(C_j = D/h I, ``probe.joint_damping``) gives instead zeta_k = D omega_k / (2 EJ): too little on
the first modes or far too much on the link modes (docs/retraction.md).

The retraction shortens the links, so C_j depends on the deployed length l: it is
interpolated in l by Chebyshev polynomials of degree DEGREE fitted at Chebyshev points of
[shortest, longest] (their error is tested through the decay rates they give). The models
take the numbers as an input: a fixed length (the docking stage) its upper triangle ``c``
(row by row), the retraction stage the series

    d = (shortest, longest, c_0, ..., c_DEGREE)   c_k the upper triangle of the k-th
                                                  Chebyshev coefficient matrix
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..params import ParameterError, Scenario

#: Degree of the Chebyshev interpolation of C_j(l); the fit's error on 1/l^2-like entries
#: over l in [L/4, L] is about 3^-DEGREE.
DEGREE = 12
#: The damping ratio of the retraction stage when a scenario leaves it unset: deployable
#: booms and truss masts show 0.5-2 % of critical in their first modes (docs/design.md).
RETRACTION_DAMPING_RATIO = 0.01
#: ... and of the docking stage, undamped as in the paper.
DOCKING_DAMPING_RATIO = 0.0
STAGE_RATIOS = {"docking": DOCKING_DAMPING_RATIO, "retraction": RETRACTION_DAMPING_RATIO}


def damping_ratio(scenario: Scenario, stage: str) -> float:
    """``probe.damping_ratio`` of the scenario, or the stage's default when it is unset."""
    value = scenario.probe.damping_ratio
    return STAGE_RATIOS[stage] if value is None else float(value)


def triangle(links: int) -> int:
    """Entries of C_j's upper triangle: the docking model's damping input."""
    return links * (links + 1) // 2


def series_size(links: int) -> int:
    """Length of the retraction model's damping input ``d``."""
    return 2 + (DEGREE + 1) * triangle(links)


def eigenproblem(M: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The modes of M x'' + K x = 0 as the symmetric eigenproblem of L^-1 K L^-T (M = L L^T):
    the squared angular frequencies w2 [rad^2/s^2] ascending, its orthonormal eigenvectors V
    (columns) and L; the mass-normalised shapes (S^T M S = I) are L^-T V."""
    L = np.linalg.cholesky(M)
    A = np.linalg.solve(L, np.linalg.solve(L, K).T)
    w2, V = np.linalg.eigh((A + A.T) / 2)
    return w2, V, L


def rigid_modes(M: np.ndarray, joints: int) -> int:
    """How many modes of a chain over M's coordinates have no stiffness: the motions that bend
    none of its ``joints`` (null(B)), one per coordinate beyond the joints."""
    return M.shape[0] - joints


def joint_damping(M: np.ndarray, K: np.ndarray, B: np.ndarray, ratio: float) -> np.ndarray:
    """C_j [N m s] giving every elastic mode of (M, K) the damping ratio ``ratio`` (module
    docstring), over the coordinates of M, K and B's columns."""
    w2, V, L = eigenproblem(M, K)
    rigid = rigid_modes(M, B.shape[0])
    S = np.linalg.solve(L.T, V[:, rigid:])
    omega = np.sqrt(np.maximum(w2[rigid:], 0.0))
    MS = M @ S
    C = MS @ np.diag(2 * ratio * omega) @ MS.T
    Bp = np.linalg.pinv(B)
    Cj = Bp.T @ C @ Bp
    return (Cj + Cj.T) / 2


def _nodes(shortest: float, longest: float) -> np.ndarray:
    k = np.arange(2 * DEGREE + 1)
    return (shortest + longest) / 2 + (longest - shortest) / 2 * np.cos(math.pi * (k + 0.5) / len(k))


def upper(C: np.ndarray) -> np.ndarray:
    """The upper triangle of C, row by row: the docking model's damping input."""
    return C[np.triu_indices(C.shape[0])]


def symmetric(c, n: int, zeros):
    """The symmetric n x n matrix whose upper triangle, row by row, is ``c`` (the inverse of
    :func:`upper`); ``zeros`` the empty matrix to fill (``np.zeros((n, n))``, ``ca.SX(n, n)``)."""
    C = zeros
    for e, (i, j) in enumerate(zip(*np.triu_indices(n))):
        C[i, j] = C[j, i] = c[e]
    return C


def series(joint_damping_at, links: int, shortest: float, longest: float) -> np.ndarray:
    """``d`` for C_j(l) = ``joint_damping_at(l)`` over [shortest, longest] [m]: a least-squares
    Chebyshev fit at 2 DEGREE + 1 Chebyshev points (a constant when shortest = longest)."""
    if not (0 < shortest <= longest and math.isfinite(longest)):
        raise ParameterError(f"the damped lengths must satisfy 0 < shortest <= longest, not "
                             f"[{shortest!r}, {longest!r}] m")
    A = np.zeros((DEGREE + 1, triangle(links)))
    if longest - shortest < 1e-12 * longest:
        A[0] = upper(joint_damping_at(longest))
    else:
        lengths = _nodes(shortest, longest)
        s = (2 * lengths - shortest - longest) / (longest - shortest)
        V = np.polynomial.chebyshev.chebvander(s, DEGREE)
        Y = np.stack([upper(joint_damping_at(L)) for L in lengths])
        A = np.linalg.lstsq(V, Y, rcond=None)[0]
    return np.concatenate([[shortest, longest], A.ravel()])


def series_upper(d, length, links: int):
    """The upper triangle of C_j(length) from the series ``d`` (SX, MX or numbers)."""
    shortest, longest = d[0], d[1]
    # a fixed length has span 0 and only its constant term: s is then irrelevant
    s = (2 * length - shortest - longest) / ca.fmax(longest - shortest, 1e-12 * longest)
    T = [1, s]
    for _ in range(2, DEGREE + 1):
        T.append(2 * s * T[-1] - T[-2])
    m = triangle(links)
    return sum(T[k] * d[2 + k * m: 2 + (k + 1) * m] for k in range(DEGREE + 1))


def damping_function(B: np.ndarray) -> ca.Function:
    """SX function (qd, c) -> (Q_d, P_d): the generalised damping forces -B^T C_j B q'
    [N, N m] and the dissipated power psi'^T C_j psi' [W], C_j from its upper triangle c."""
    n, nq = B.shape
    qd, c = ca.SX.sym("qd", nq), ca.SX.sym("c", triangle(n))
    C = symmetric(c, n, ca.SX(n, n))
    psi_rate = ca.mtimes(ca.DM(B), qd)
    moment = ca.mtimes(C, psi_rate)
    return ca.Function("damping", [qd, c], [-ca.mtimes(ca.DM(B).T, moment), ca.dot(psi_rate, moment)],
                       ["qd", "c"], ["Q_d", "P_d"])
