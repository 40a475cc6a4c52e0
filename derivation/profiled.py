"""The planar docking chain with a profile: links and joints that differ along the probe.

The uniform chain (derivation/chain.py) gives every link the mass mu h, its centre at h/2 and
the inertia mu h^3/12, and every joint the spring EJ/h and the damper D/h. A probe of varying
cross-section (a tapered boom, a stepped telescopic mast) has none of these equal, so here each
link and joint carries its own values as parameters, the profile integrated over each link at
run time (casadock.model.profiled):

    link i  (i = 1 .. n, link 1 at the root):  mass m_i [kg], centre at c_i [m] from its
            root-side joint along the link, inertia J_i about its centre [kg m^2];
    joint j (j = 1 .. n, joint 1 the root, between the tug and link 1):  spring k_j [N m/rad],
            Kelvin-Voigt damper d_j [N m s/rad].

The links are equal in length, h = l/n (l = ``probe.length``), so the joints sit where the
uniform chain's do. Coordinates, bodies other than the links, contact law and outputs are the
uniform docking configuration's (same builders: derivation/planar.py, derivation/chain.py), so
m_i = mu h, c_i = h/2, J_i = mu h^3/12, k_j = EJ/h, d_j = D/h give the uniform chain's
equations (the same terms, summed in another order):

    M(q) q'' = Q(q, q') - b(q, q'),
    V_el = sum_j k_j (phi_j - phi_{j-1})^2 / 2   (phi_0 = theta_tug),
    moment of joint j on link j:  -(k_j (phi_j - phi_{j-1}) + d_j (phi_j' - phi_{j-1}')).

The parameter vector p is the uniform one without the probe's section properties (EJ, mu, D:
the links and joints carry them), followed by the per-link and per-joint values, grouped by
quantity: (m_1 .. m_n, c_1 .. c_n, J_1 .. J_n, k_1 .. k_n, d_1 .. d_n).
"""

from __future__ import annotations

import sympy as sp

from .chain import S_AXIAL, ChainModel, _nozzle_contact, _probe_point, coordinates, nozzle_wall
from .fingerprint import PROFILED_CONFIGURATION
from .planar import Body, System, along, cartesian, dot
from .symbols import P, PARAMETERS, Parameter

#: The configuration's name (its generated modules are ``docking_profiled_n<links>``).
CONFIGURATION = PROFILED_CONFIGURATION

#: The uniform parameters the links and joints replace.
SECTION = ("probe.bending_stiffness", "probe.mass_per_length", "probe.joint_damping")

#: The per-link and per-joint quantities, in the order of p: (name, symbol stem, unit).
PER_LINK = (
    ("link_{}.mass", "m_link_{}", "kg"),
    ("link_{}.centre", "c_link_{}", "m"),
    ("link_{}.inertia", "J_link_{}", "kg m^2"),
    ("joint_{}.stiffness", "k_joint_{}", "N m/rad"),
    ("joint_{}.damping", "d_joint_{}", "N m s/rad"),
)


def parameters(links: int) -> tuple[Parameter, ...]:
    """The entries of p, in order (module docstring)."""
    scalars = tuple(par for par in PARAMETERS if par.name not in SECTION)
    return scalars + tuple(Parameter(name.format(i), symbol.format(i), unit)
                           for name, symbol, unit in PER_LINK for i in range(1, links + 1))


def symbol(par: Parameter) -> sp.Symbol:
    """The SymPy symbol of an entry of p (the uniform parameters' own, from derivation/symbols.py)."""
    return P[par.name] if par.name in P else sp.Symbol(par.symbol)


def parameter_vector(links: int) -> list[sp.Symbol]:
    return [symbol(par) for par in parameters(links)]


def derive(links: int) -> ChainModel:
    """The docking configuration's expressions with per-link and per-joint parameters."""
    if links < 1:
        raise ValueError(f"links must be >= 1, not {links}")
    n = links
    q, units = coordinates("docking", n)
    qd = [sp.Symbol(f"{s.name}_dot") for s in q]
    x1, y1, th1 = q[0:3]
    phi = q[3:3 + n]
    x2, y2, th2 = q[-3:]
    per = parameter_vector(n)[-len(PER_LINK) * n:]
    mass, centre, inertia, stiffness, damping = (per[k * n:(k + 1) * n] for k in range(len(PER_LINK)))

    m1, J1, a, l = P["tug.mass"], P["tug.inertia"], P["tug.probe_offset"], P["probe.length"]
    h = l / n

    sys = System(q, qd)
    tug_centre = cartesian(x1, y1)
    sys.bodies.append(Body("tug", m1, J1, tug_centre, th1))
    joint = tug_centre + along(a, th1)
    for i, ph in enumerate(phi):
        sys.bodies.append(Body(f"link_{i + 1}", mass[i], inertia[i], joint + along(centre[i], ph), ph))
        joint = joint + along(h, ph)
    tip = joint
    mid = _probe_point(a, th1, phi, tug_centre, lambda fraction, angle: along(fraction * h, angle), sp.Rational(1, 2))

    axis = along(1, th2)  # the debris' nozzle axis, from its centre out through the exit
    debris_centre = cartesian(x2, y2)
    sys.bodies.append(Body("debris", P["debris.mass"], P["debris.inertia"], debris_centre, th2))

    # Joint j between body j-1 (the tug for j = 1) and link j, relative angle phi_j - phi_{j-1}.
    outer, inner = list(phi), [th1] + list(phi[:-1])
    speed = dict(zip(q, qd))
    moments = [-(k * (o - i) + d * (speed[o] - speed[i])) for k, d, o, i in zip(stiffness, damping, outer, inner)]
    Q = [sp.S.Zero] * len(q)
    for m_j, o, i in zip(moments, outer, inner):  # moment m_j on the outer body, -m_j on the inner
        Q[q.index(o)] += m_j
        Q[q.index(i)] -= m_j
    V_el = sp.Add(*[k * (o - i) ** 2 / 2 for k, o, i in zip(stiffness, outer, inner)])

    rel_tip = tip - debris_centre
    lateral = axis.turn(1)
    s = dot(rel_tip, axis).expr()
    zeta = dot(rel_tip, lateral).expr()
    grad_s = sys.gradient_of_dot(rel_tip, axis)
    grad_zeta = sys.gradient_of_dot(rel_tip, lateral)
    gap, gap_rate, normal, V_c, Q_c = _nozzle_contact(sys, s, zeta, grad_s, grad_zeta)
    Q = [a_ + b_ for a_, b_ in zip(Q, Q_c)]

    M = sys.mass_matrix().applyfunc(_factored)
    b = sys.velocity_product_forces().applyfunc(_factored)
    px, py, H = sys.momentum()
    mid_v = sys.velocity(mid)
    wall_radius, wall_cos, _ = nozzle_wall(S_AXIAL)
    return ChainModel(
        configuration=CONFIGURATION,
        links=n,
        q=q,
        qd=qd,
        coordinate_units=units,
        mass_matrix=M,
        forces=sp.Matrix(Q) - b,
        kinetic_energy=sys.kinetic_energy(M),
        elastic_energy=V_el,
        contact_energy=V_c,
        momentum=sp.Matrix([px, py, H]),
        mass_properties=sp.Matrix(list(sys.mass_properties())),
        tip_local=sp.Matrix([s, zeta, sys.rate(grad_s), sys.rate(grad_zeta)]),
        gap=gap,
        gap_rate=gap_rate,
        normal_force=normal,
        joint_moments=sp.Matrix(moments),
        mid_point=sp.Matrix([*mid.components(), *mid_v.components()]),
        nozzle_wall=sp.Matrix([wall_radius, wall_radius - P["contact.tip_radius"] / wall_cos]),
    )


def _factored(entry: sp.Expr) -> sp.Expr:
    """``entry`` (a sum of coefficient * trigonometric factor terms) with each coefficient's
    common factor taken out (:func:`_common_factor`).

    The coefficients are sums over the links outboard of a joint (its first moment
    m_j c_j + h sum_{k>j} m_k and the like), multiplied out by rates and lever arms; factored,
    each sum is one subexpression, which the generated code's common subexpressions share
    across the entries, as the uniform chain's single numbers are (a third fewer operations in
    the forces at n = 10)."""
    if entry.is_Add:
        return sp.Add(*[_factored(term) for term in entry.args])
    if entry.is_Mul:
        return sp.Mul(*[_common_factor(f) if f.is_Add else f for f in entry.args])
    return entry


def _common_factor(total: sp.Add) -> sp.Expr:
    """A sum of monomials as the symbols' powers common to every term times the rest's sum, its
    sign taken out so that a sum and its negative meet as one subexpression (what
    sympy.factor_terms does to such a sum but its rational content, at a small part of its
    cost; the content stays in: SymPy would multiply a lone rational back into the sum)."""
    powers = [term.as_coeff_Mul()[1].as_powers_dict() for term in total.args]
    common = {base: min(p.get(base, 0) for p in powers) for base in powers[0]
              if base.is_Symbol and all(p.get(base, 0) > 0 for p in powers)}
    factor = sp.Mul(*[base**exponent for base, exponent in common.items()])
    rest = sp.Add(*[term / factor for term in total.args]) if common else total
    if rest.could_extract_minus_sign():
        return sp.Mul(sp.S.NegativeOne, factor, -rest, evaluate=False)
    return factor * rest
