"""The probe cut into n equal rigid links: each link's mass, centre and inertia, each joint's
springs, from the scenario's profile (casadock.params.profile) or its uniform probe.

The deployed part of length l is s = distance_from_tip in [0, l]; with h = l/n, link i
(0-based from the root) covers s in [l - (i+1) h, l - i h], its root-side joint at
s = l - i h. With x = (l - i h) - s the distance from that joint along the link:

    m_i = int mu ds,   c_i = int mu x ds / m_i,   I_i = int mu (x - c_i)^2 ds   (over link i),
    iota_i = int rho J_p ds                                                  (over link i).

mu is linear on each piece of the profile, so every integrand is a polynomial of degree <= 3
on a piece: two Gauss-Legendre points per piece integrate it exactly.

Joint springs: the series stiffness of the probe between the centres of the two links a joint
joins, k_j = 1 / int ds/EJ over [l - (j + 1/2) h, l - (j - 1/2) h] (j >= 1); for the root
joint (j = 0), between the tug and link 0, the same harmonic mean of EJ over the root half
link, divided by h: k_0 = (1/2) / int ds/EJ over [l - h/2, l]. Uniform: EJ/h at every joint,
today's chain. The torsion springs follow the same rule with GJ. With EJ linear on a piece,
int ds/EJ = (s1 - s0) ln(EJ1/EJ0)/(EJ1 - EJ0) exactly. Why this rule (springs in series are
what a span of beam between two rigid links is, it is defined at a step, and its convergence
order): docs/design.md, "A probe of varying cross-section".
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..params import ParameterError, Scenario, require
from ..params.tube import spatial_value

#: Two Gauss-Legendre points on [0, 1]: exact for cubics.
_GAUSS_X = np.array([0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0)])


@dataclass(frozen=True)
class LinkProperties:
    """The n equal rigid links a deployed length l is cut into; index 0 at the root (tug), n-1 at the tip."""

    length: float                    # h = l / n [m]
    mass: np.ndarray                 # m_i = int mu ds over link i [kg]
    centre: np.ndarray               # distance of link i's centre of mass from its root-side joint [m]
    inertia: np.ndarray              # bending inertia of link i about its own centre of mass [kg m^2]
    joint_stiffness: np.ndarray      # bending spring of joint j [N m/rad]; j = 0 the root (tug-link 1)
    polar_inertia: np.ndarray        # int (polar inertia per length) ds over link i [kg m^2]
    torsional_stiffness: np.ndarray  # torsion spring of joint j [N m/rad]


def link_properties(scenario: Scenario, deployed_length: float, links: int) -> LinkProperties:
    """The links of the deployed length ``deployed_length`` [m] cut into ``links`` equal links
    (module docstring): from ``scenario.probe.profile``, or the uniform probe where it has none
    (mu h, h/2, mu h^3/12, EJ/h, iota h, GJ/h: today's chain)."""
    require("deployed_length", deployed_length, "m", 0, scenario.probe.length, low_open=True)
    if isinstance(links, bool) or not isinstance(links, (int, np.integer)) or links < 1:
        raise ParameterError(f"links = {links!r} is out of range: must be an integer >= 1")
    l, n = float(deployed_length), int(links)
    h = l / n
    profile = scenario.probe.profile
    if profile is None:
        mu, EJ = scenario.probe.mass_per_length, scenario.probe.bending_stiffness
        GJ = spatial_value(scenario, "probe.torsional_stiffness")
        iota = spatial_value(scenario, "probe.polar_inertia_per_length")
        full = np.ones(n)
        return LinkProperties(h, mu * h * full, h / 2 * full, mu * h**3 / 12 * full, EJ / h * full,
                              iota * h * full, GJ / h * full)
    root_side = l - h * np.arange(n)  # s of each link's root-side joint
    mass, first, second, polar = (np.empty(n) for _ in range(4))
    for i, top in enumerate(root_side):
        lo = max(top - h, 0.0)
        mass[i], first[i], second[i] = _moments(profile.pieces("mass_per_length", lo, top), top - h / 2)
        polar[i] = _moments(profile.pieces("polar_inertia_per_length", lo, top), top)[0]
    offset = first / mass  # of the centre of mass from the link's middle, towards the root
    centre = h / 2 + offset
    inertia = second - mass * offset**2
    return LinkProperties(h, mass, centre, inertia, _springs(profile, "bending_stiffness", l, h, n),
                          polar, _springs(profile, "torsional_stiffness", l, h, n))


def stowed_mass(scenario: Scenario, deployed_length: float) -> float:
    """The mass [kg] of the stowed part of the probe, s = distance_from_tip in
    [``deployed_length``, probe.length]: mu (L - l) for the uniform probe, the profile's
    integral otherwise (exact: mu is linear on each piece)."""
    L = scenario.probe.length
    profile = scenario.probe.profile
    if profile is None:
        return scenario.probe.mass_per_length * (L - deployed_length)
    return sum((s1 - s0) * (v0 + v1) / 2 for s0, s1, v0, v1 in profile.pieces("mass_per_length", deployed_length, L))


def _moments(pieces, origin: float) -> tuple[float, float, float]:
    """int v ds, int v x ds, int v x^2 ds with x = origin - s, over the linear pieces (exact;
    the moments are taken about the link's middle, where they cancel least)."""
    m0 = m1 = m2 = 0.0
    for s0, s1, v0, v1 in pieces:
        w = (s1 - s0) / 2
        for g in _GAUSS_X:
            s = s0 + (s1 - s0) * g
            v = v0 + (v1 - v0) * g
            x = origin - s
            m0, m1, m2 = m0 + w * v, m1 + w * v * x, m2 + w * v * x * x
    return m0, m1, m2


def _compliance(pieces) -> float:
    """int ds / v over linear pieces of v > 0, exactly."""
    total = 0.0
    for s0, s1, v0, v1 in pieces:
        ratio = v1 / v0
        # (s1 - s0) ln(v1/v0)/(v1 - v0), written through log1p for v1 near v0
        total += (s1 - s0) / v0 * (math.log1p(ratio - 1) / (ratio - 1) if abs(ratio - 1) > 1e-12 else 1 - (ratio - 1) / 2)
    return total


def _springs(profile, name: str, l: float, h: float, n: int) -> np.ndarray:
    """The joint springs of property ``name`` (EJ or GJ) by the series rule (module docstring)."""
    out = np.empty(n)
    out[0] = 0.5 / _compliance(profile.pieces(name, l - h / 2, l))
    for j in range(1, n):
        centre = l - j * h  # the joint's s; the span reaches the two links' middles
        out[j] = 1.0 / _compliance(profile.pieces(name, centre - h / 2, centre + h / 2))
    return out
