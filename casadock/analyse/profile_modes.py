"""Natural frequencies of a probe of varying cross-section with its tip bodies, bending and
torsion, from the continuum (derivation/profile.py, generated into ``casadock.generated.profile``).

The deployed part of length l runs from the tug (xi = 0) to the debris (xi = l); at xi the
profile's distance from the tip is s = l - xi. The beam is cut into spectral elements: the
profile's linear pieces within the deployed part, each further halved until no element is
longer than l / max(ELEMENTS, count/2) (the elements' degree is fixed, BUBBLES + 3; the k-th
mode has about k/2 waves along l, so each element holds about one wave at most). Assembled with shared end values (w, w') at
the element boundaries, the tip bodies' mass matrix added at the ends, the generalised
eigenproblem

    K c = omega^2 M c,   M > 0, K >= 0 with the two rigid modes (translation, rotation) its null space,

is solved through the Cholesky factor of K + sigma M (sigma > 0 a shift of the order of the
first elastic omega^2): the eigenvalues theta = 1/(omega^2 + sigma) of L^-1 M L^-T, the largest
first, keep the low modes accurate although the element modes are many orders higher. The
two largest (omega^2 = 0) are the rigid modes and are dropped. Torsion the same with one rigid
mode (the free rotation about the probe's axis).

A uniform probe (no profile) is the special case of one piece: its frequencies agree with the
determinant of casadock.analyse.modes to 1e-10 (tests/test_profile_modes.py).
"""

from __future__ import annotations

import functools

import numpy as np

from ..model.cache import profile_module
from ..params import ParameterError, Scenario, require
from ..params.tube import spatial_value

#: The longest element is l / max(ELEMENTS, count/2) (each piece of the profile halved until
#: it is not longer): uniform, 2 elements give 6 modes to 1e-12, 10 give 20 modes to 1e-10.
ELEMENTS = 2


@functools.lru_cache(maxsize=None)
def _function(name: str, elements: int):
    """The generated element function ``name`` mapped over ``elements`` elements (built once)."""
    return getattr(profile_module(), name)().map(elements)


@functools.lru_cache(maxsize=None)
def _ends(name: str):
    return getattr(profile_module(), name)()


#: The most modes asked for at once: the dense eigenproblem of count / 2 elements grows as the
#: count squared in memory and its cube in time (100 modes at one length: 6 s, 0.1 GB; 300:
#: 70 s, 0.8 GB; `casadock modes --count N --lengths 5 --scenario examples/tapered.toml`).
MAX_COUNT = 100


def _check(scenario: Scenario, length, count) -> tuple[float, int]:
    require("length", length, "m", 0, scenario.probe.length, low_open=True)
    require("count", count, "1", 1, MAX_COUNT, integer=True, cli="--count")
    return float(length), int(count)


def _pieces(scenario: Scenario, names: tuple[str, str], length: float,
            count: int) -> list[tuple[float, float, float, float, float]]:
    """(h, a0, a1, b0, b1) of each element from the root: its length and the properties
    ``names`` at its root-side (0) and tip-side (1) ends."""
    profile = scenario.probe.profile
    if profile is None:  # the uniform probe: one piece
        a, b = (spatial_value(scenario, f"probe.{n}") for n in names)
        pieces = [(0.0, length, a, a, b, b)]
    else:
        first, second = (profile.pieces(n, 0.0, length) for n in names)
        # in s from the tip; in xi = l - s from the root: reversed, and each piece's ends swapped
        pieces = [(length - s1, length - s0, v1, v0, w1, w0) for (s0, s1, v0, v1), (_, _, w0, w1)
                  in zip(reversed(first), reversed(second))]
    out = []
    longest = length / max(ELEMENTS, count / 2)
    for x0, x1, a0, a1, b0, b1 in pieces:
        parts = 1
        while (x1 - x0) / parts > longest * (1 + 1e-12):
            parts *= 2
        for k in range(parts):
            f0, f1 = k / parts, (k + 1) / parts
            out.append(((x1 - x0) / parts, a0 + (a1 - a0) * f0, a0 + (a1 - a0) * f1,
                        b0 + (b1 - b0) * f0, b0 + (b1 - b0) * f1))
    return out


def _assemble(name: str, elements, node_dofs: int) -> tuple[np.ndarray, np.ndarray]:
    """K, M of the elements (by the generated function ``name``, one column of its input
    each), sharing the ``node_dofs`` end values between neighbours; bubbles after all the nodes."""
    E = len(elements)
    Ke, Me = (np.asarray(m) for m in _function(name, E)(np.array(elements).T))
    size = Ke.shape[0]
    inner = size - 2 * node_dofs
    nodes = (E + 1) * node_dofs
    total = nodes + E * inner
    K, M = np.zeros((total, total)), np.zeros((total, total))
    for e in range(E):
        idx = np.r_[e * node_dofs: (e + 2) * node_dofs, nodes + e * inner: nodes + (e + 1) * inner]
        block = np.ix_(idx, idx)
        K[block] += Ke[:, e * size:(e + 1) * size]
        M[block] += Me[:, e * size:(e + 1) * size]
    return K, M


def _lowest(K: np.ndarray, M: np.ndarray, rigid: int, count: int, sigma: float) -> np.ndarray:
    """The ``count`` lowest omega [rad/s] of K c = omega^2 M c above its ``rigid`` zero modes."""
    L = np.linalg.cholesky(K + sigma * M)
    X = np.linalg.solve(L, M)
    A = np.linalg.solve(L, X.T)
    theta = np.linalg.eigvalsh((A + A.T) / 2)[::-1][: count + rigid]
    if theta.size < count + rigid:
        raise ParameterError(f"count (number of elastic modes) = {count} is out of range: the discretisation "
                             f"resolves at most {K.shape[0] - rigid}")
    return np.sqrt(np.maximum(1.0 / theta[rigid:] - sigma, 0.0))


def natural_frequencies(scenario: Scenario, length: float, count: int) -> np.ndarray:
    """The first ``count`` elastic bending circular frequencies [rad/s] of the deployed
    ``length`` [m] of the probe (its profile, or the uniform probe) between the tug and the
    debris, tip bodies as casadock.analyse.modes' physical convention."""
    length, count = _check(scenario, length, count)
    elements = _pieces(scenario, ("bending_stiffness", "mass_per_length"), length, count)
    K, M = _assemble("bending_element", elements, 2)
    tug, debris, nozzle = scenario.tug, scenario.debris, scenario.nozzle
    tips = [tug.mass, tug.inertia, tug.probe_offset, debris.mass, debris.inertia, nozzle.throat_distance]
    ends = np.r_[0, 1, len(elements) * 2, len(elements) * 2 + 1]
    M[np.ix_(ends, ends)] += np.asarray(_ends("tip_mass_matrix")(tips))
    EJ = max(e[1] for e in elements)
    mu = sum(e[0] * (e[3] + e[4]) / 2 for e in elements) / length
    return _lowest(K, M, 2, count, EJ / (mu * length**4))


def torsional_frequencies(scenario: Scenario, length: float, count: int) -> np.ndarray:
    """The first ``count`` elastic torsional circular frequencies [rad/s] of the deployed
    ``length`` [m] between the tug and the latched debris (their axial inertias), from the
    profile's GJ and rho J_p (or the uniform probe's, where unset a thin-walled tube's)."""
    length, count = _check(scenario, length, count)
    elements = _pieces(scenario, ("torsional_stiffness", "polar_inertia_per_length"), length, count)
    K, M = _assemble("torsion_element", elements, 1)
    ends = np.r_[0, len(elements)]
    M[np.ix_(ends, ends)] += np.asarray(_ends("end_inertias")([scenario.tug.axial_inertia,
                                                                scenario.debris.axial_inertia]))
    GJ = max(e[1] for e in elements)
    iota = sum(e[0] * (e[3] + e[4]) / 2 for e in elements) / length
    return _lowest(K, M, 1, count, GJ / (iota * length**2))
