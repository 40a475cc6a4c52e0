"""The links of a retracting profiled probe as CasADi functions of the deployed length l: each
link's mass, centre, inertia and polar inertia, each joint's bending and torsion springs, the
stowed mass, and their derivatives over l.

The deployed part of length l is s = distance_from_tip in [0, l] (casadock.params.profile); cut
into n equal links, h = l/n, link i (0-based from the root) covers s in [b_i, t_i] =
[l (n - i - 1)/n, l (n - i)/n], its root-side joint at t_i. The integrals are those of
casadock.model.links (that module evaluates them at one length, in numbers; this one is their
function of l, tested equal to it), about the link's middle x_i = (b_i + t_i)/2, each piece of
the profile clipped to the link (v linear on a piece, so every integrand is a polynomial):

    m_i = int mu ds,   c_i = h/2 + int mu (x_i - s) ds / m_i,
    J_i = int mu (x_i - s)^2 ds - m_i (c_i - h/2)^2,   iota_i = int rho J_p ds   (over link i),
    k_j = 1 / int ds/EJ over [t_j - h/2, t_j + h/2] (j >= 1),   k_0 = (1/2) / int ds/EJ over [l - h/2, l],
    m_s = int mu ds over [l, L]   (the stowed probe, L = probe.length),

GJ's springs by the same series rule. The derivatives over l are CasADi's of these expressions,
so that they are exactly the derivatives of the values the model uses (the energy balance of the
retraction holds to the integrator's error, tested).

Smoothness: a link's ends move through the profile's stations as l changes. Where the profile
is continuous, m_i, J_i, k_j and c_i are continuously differentiable in l, and only c_i'' (and
m_i'', which the equations do not use) jumps when an end crosses a station: the equations of
motion stay continuous except for a jump of the force c_i'' l'^2, which CVODES steps through and
the collocation's piecewise-smooth constraints carry. At a step of the profile (two stations at
one distance) m_i' and c_i' would jump as an end crosses it, and with c_i' the links' kinetic
energy and momentum (the equations would need the impulse of a Dirac c_i''). So the table ramps
each step linearly over :data:`STEP_RAMP` = 10 cm (where the neighbouring pieces are longer),
the overlap of a telescopic mast's two sections, a tenth of a link of the 10 m probe at n = 10:
c_i' is then continuous and the energy balance and the momentum hold through the crossing:
at 10 cm and at 1 cm to 2e-7-1e-5 of the actuator's work, where without the ramp they miss by
2-3 % (``python docs/retraction_profiled.py --quick``; the two widths trade places with the
profile and n, the integrator's error). casadock.model.links, the docking's links, keeps the step.

The profile is an input (the table of :func:`profile_table`: its pieces, padded to a multiple of
:data:`PIECE_BLOCK`), not constants, so that one function (and the C compiled from the models
built on it) serves every profile of as many pieces.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np

from ..memo import memo
from ..params import Scenario
from ..params.profile import ProbeProfile
from ..params.tube import spatial_value

#: The columns of one piece of the table: its ends [m], and for each property (mu [kg/m], EJ and
#: GJ [N m^2], rho J_p [kg m]) its value at s0 and its slope over s.
PIECE = ("s0", "s1", "mu", "mu_slope", "EJ", "EJ_slope", "GJ", "GJ_slope", "iota", "iota_slope")
#: The table's pieces come in blocks of this many (unused ones of no length, beyond the probe).
PIECE_BLOCK = 4
#: The properties of the table, as casadock.params.profile names them.
PROPERTIES = ("mass_per_length", "bending_stiffness", "torsional_stiffness", "polar_inertia_per_length")
#: The outputs of :func:`link_property_function`: each value, then its d/dl (``_dl``); the
#: centre also d^2/dl^2. Per link (n rows, link 0 at the root) or per joint (joint 0 the root),
#: the stowed mass one row.
VALUES = ("mass", "centre", "inertia", "polar_inertia", "joint_stiffness", "torsional_stiffness", "stowed_mass")
OUTPUTS = tuple(name for v in VALUES for name in (v, f"{v}_dl")) + ("centre_dl2",)


def table_pieces(profile: ProbeProfile | None) -> int:
    """The table's number of pieces for ``profile`` (None: the uniform probe, one piece): one per
    piece of the profile and one per ramped step."""
    count = 1 if profile is None else len(_pieces(profile, "mass_per_length", STEP_RAMP))
    return PIECE_BLOCK * math.ceil(count / PIECE_BLOCK)


#: The width [m] over which the table ramps a step of the profile (module docstring).
STEP_RAMP = 0.1


def _stations(profile: ProbeProfile, name: str, ramp: float) -> tuple[list[float], list[float]]:
    """The stations and values of property ``name``, each step (two stations at one distance)
    replaced by a linear ramp between s - w/2 and s + w/2, w = ``ramp`` or less where a neighbouring
    piece is shorter than w."""
    s, v = list(profile.distance_from_tip), list(getattr(profile, name))
    if s[1] == s[0]:  # a step at the tip: the root side's value is the tip's
        s, v = s[1:], v[1:]
    out_s, out_v = [s[0]], [v[0]]
    k = 1
    while k < len(s):
        if k + 1 < len(s) and s[k + 1] == s[k]:
            w = min(ramp, s[k] - s[k - 1], s[k + 2] - s[k + 1])
            left = v[k - 1] + (v[k] - v[k - 1]) * (1 - w / 2 / (s[k] - s[k - 1]))
            right = v[k + 1] + (v[k + 2] - v[k + 1]) * (w / 2 / (s[k + 2] - s[k + 1]))
            out_s += [s[k] - w / 2, s[k] + w / 2]
            out_v += [left, right]
            k += 2
            continue
        out_s.append(s[k])
        out_v.append(v[k])
        k += 1
    return out_s, out_v


def _pieces(profile: ProbeProfile, name: str, ramp: float) -> list[tuple[float, float, float, float]]:
    """(s0, s1, v0, v1) of each linear piece of property ``name``, the steps ramped over
    ``ramp`` [m] (none: ramp 0, the profile's own pieces)."""
    if ramp == 0:
        return profile.pieces(name, 0.0, profile.reach)
    s, v = _stations(profile, name, ramp)  # two ramps may meet where a piece is shorter than both
    return [(s[k], s[k + 1], v[k], v[k + 1]) for k in range(len(s) - 1) if s[k + 1] > s[k]]


def profile_table(scenario: Scenario, pieces: int | None = None, ramp: float = STEP_RAMP) -> np.ndarray:
    """The table (pieces x :data:`PIECE`, flattened row by row) of the scenario's profile, its
    steps ramped over ``ramp`` [m] (:data:`STEP_RAMP`), or of its uniform probe as one piece.
    The last piece runs on beyond the probe's root (linear), so that a link's root end at l = L
    is inside it; the padding pieces have no length."""
    profile = scenario.probe.profile
    L = scenario.probe.length
    if profile is None:
        EJ = scenario.probe.bending_stiffness
        rows = [[0.0, L, scenario.probe.mass_per_length, 0.0, EJ, 0.0,
                 float(spatial_value(scenario, "probe.torsional_stiffness")), 0.0,
                 float(spatial_value(scenario, "probe.polar_inertia_per_length")), 0.0]]
    else:
        per = [_pieces(profile, name, ramp) for name in PROPERTIES]
        rows = []
        for k in range(len(per[0])):
            row = list(per[0][k][:2])
            for pieces_of in per:
                a, b, v0, v1 = pieces_of[k]
                row += [v0, (v1 - v0) / (b - a)]
            rows.append(row)
    end = 2.0 * max(L, rows[-1][1]) + 1.0
    rows[-1][1] = end
    count = PIECE_BLOCK * math.ceil(len(rows) / PIECE_BLOCK) if pieces is None else pieces
    if count < len(rows):
        raise ValueError(f"the profile has {len(rows)} pieces, more than the table's {count}")
    rows += [[end, end] + [1.0, 0.0] * len(PROPERTIES) for _ in range(count - len(rows))]
    return np.array(rows, float).ravel()


def _clipped(table, lo, hi):
    """Per piece (s0, v0 of each property, slope of each, lo_k, hi_k): the piece clipped to
    [lo, hi], empty (hi_k = lo_k) where they do not meet."""
    out = []
    for row in table:
        s0, s1 = row[0], row[1]
        a = ca.fmax(lo, s0)
        b = ca.fmax(ca.fmin(hi, s1), a)
        out.append((row, a, b))
    return out


def _moments(table, column: int, lo, hi, origin):
    """int v t^k ds, k = 0, 1, 2, t = origin - s, over [lo, hi], v the property of ``column``
    (the column of its value at s0; its slope the next), exactly: v = A - g t with A = v(origin)."""
    m = [0, 0, 0]
    for row, a, b in _clipped(table, lo, hi):
        v0, g = row[column], row[column + 1]
        A = v0 + g * (origin - row[0])
        t1, t2 = origin - b, origin - a
        for k in range(3):
            m[k] = m[k] + A * (t2 ** (k + 1) - t1 ** (k + 1)) / (k + 1) - g * (t2 ** (k + 2) - t1 ** (k + 2)) / (k + 2)
    return m


def _log1p_ratio(x):
    """log(1 + x) / x, its series near 0 (where the quotient loses its digits)."""
    small = ca.fabs(x) < 1e-3
    safe = ca.if_else(small, 1.0, x)
    series = 1 - x / 2 + x**2 / 3 - x**3 / 4 + x**4 / 5 - x**5 / 6
    return ca.if_else(small, series, ca.log1p(safe) / safe)


def _compliance(table, column: int, lo, hi):
    """int ds / v over [lo, hi] for v linear on each piece: (b - a) log(v(b)/v(a)) / (v(b) - v(a))."""
    total = 0
    for row, a, b in _clipped(table, lo, hi):
        v0, g = row[column], row[column + 1]
        va = v0 + g * (a - row[0])
        w = b - a
        total = total + w / va * _log1p_ratio(g * w / va)
    return total


def _springs(table, column: int, l, h, n: int):
    root = 0.5 / _compliance(table, column, l - h / 2, l)
    others = [1 / _compliance(table, column, l - j * h - h / 2, l - j * h + h / 2) for j in range(1, n)]
    return ca.vertcat(root, *others)


@memo(16)
def link_property_function(links: int, pieces: int) -> ca.Function:
    """``link_properties_of_length(length [m], probe_length [m], table) -> OUTPUTS``: the
    ``links`` links of the deployed length, the profile given as a table of ``pieces`` pieces
    (:func:`profile_table`); SX, every output a column (module docstring, :data:`OUTPUTS`)."""
    n = links
    l, L = ca.SX.sym("length"), ca.SX.sym("probe_length")
    tab = ca.SX.sym("table", pieces * len(PIECE))
    table = [[tab[k * len(PIECE) + c] for c in range(len(PIECE))] for k in range(pieces)]
    col = {name: PIECE.index(short) for name, short in zip(PROPERTIES, ("mu", "EJ", "GJ", "iota"))}
    h = l / n
    mass, centre, inertia, polar = [], [], [], []
    for i in range(n):
        top, bottom = l * (n - i) / n, l * (n - i - 1) / n
        middle = (top + bottom) / 2
        m0, m1, m2 = _moments(table, col["mass_per_length"], bottom, top, middle)
        offset = m1 / m0
        mass.append(m0)
        centre.append(h / 2 + offset)
        inertia.append(m2 - m0 * offset**2)
        polar.append(_moments(table, col["polar_inertia_per_length"], bottom, top, middle)[0])
    values = {
        "mass": ca.vertcat(*mass), "centre": ca.vertcat(*centre), "inertia": ca.vertcat(*inertia),
        "polar_inertia": ca.vertcat(*polar),
        "joint_stiffness": _springs(table, col["bending_stiffness"], l, h, n),
        "torsional_stiffness": _springs(table, col["torsional_stiffness"], l, h, n),
        "stowed_mass": _moments(table, col["mass_per_length"], l, L, (l + L) / 2)[0],
    }
    out = {}
    for name, v in values.items():
        out[name] = v
        out[f"{name}_dl"] = ca.jacobian(v, l)
    out["centre_dl2"] = ca.jacobian(out["centre_dl"], l)
    return ca.Function("link_properties_of_length", [l, L, tab], [out[name] for name in OUTPUTS],
                       ["length", "probe_length", "table"], list(OUTPUTS))


def link_properties_of_length(scenario: Scenario, links: int, ramp: float = STEP_RAMP) -> ca.Function:
    """The scenario's probe cut into ``links`` links as a function of the deployed length:
    ``f(length) -> OUTPUTS`` (:data:`OUTPUTS`; its profile, or its uniform probe, as constants,
    its steps ramped over ``ramp`` [m], none at 0)."""
    table = profile_table(scenario, ramp=ramp)
    f = link_property_function(links, len(table) // len(PIECE))
    l = ca.SX.sym("length")
    outs = f(l, scenario.probe.length, table)
    return ca.Function("link_properties_of_length", [l], list(outs), ["length"], list(OUTPUTS))
