"""The planar retraction chain with a profile: links whose mass, centre, inertia and joint
springs are functions of the deployed length l, given with their l-derivatives.

The uniform retraction chain (derivation/chain.py, configuration ``retraction``) gives link i the
mass mu h, its centre at h/2 and the inertia mu h^3/12, and joint j the spring EJ/h, h = l/n. A
probe of varying cross-section has deployed part s = distance_from_tip in [0, l]: link i covers
its own stretch of the profile, which slides as l changes, so that each of these is a function
of l. Here they are parameters, with their derivatives over l (the runtime evaluates both from
the profile at the state's l, casadock.model.profile_links):

    link i  (i = 1 .. n, link 1 at the root):  m_i, m_i' [kg, kg/m]; the centre c_i from its
            root-side joint along the link, c_i', c_i'' [m, 1, 1/m]; the inertia about the
            centre J_i, J_i' [kg m^2, kg m];
    joint j (j = 1 .. n, joint 1 the root):    spring k_j, k_j' [N m/rad, N/rad], Kelvin-Voigt
            damper d_j [N m s/rad];
    the stowed probe at the root:              m_s, m_s' [kg, kg/m],

' = d/dl. The links are equal in length, h = l/n, so the joints sit where the uniform chain's
do. With the coordinates q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n, length) and the debris
welded to link n, as in the uniform chain, Lagrange's equations of

    T = sum_bodies m |v|^2 / 2 + J omega^2 / 2,   V_el = sum_j k_j psi_j^2 / 2,
    r_i = (root joint) + sum_{k<i} (l/n) e(phi_k) + c_i(l) e(phi_i)   (link i's centre),

are derivation/planar.py's, with every body's mass, inertia and centre coefficient now functions
of l: the Jacobian column of l takes c_i' e(phi_i), its derivative over l c_i'' e(phi_i) (the
centre's own acceleration along the link as the profile slides through it), and the variable-mass
terms m' v . w_k - (dm/dq_k) |v|^2 / 2 (and the inertia's) take m' = m_i' l'. The springs give
the generalised force -dV/dl = -sum_j k_j' psi_j^2 / 2 on the length. With m_i = mu l/n,
m_i' = mu/n, c_i = l/(2n), c_i' = 1/(2n), c_i'' = 0, J_i = mu (l/n)^3/12, J_i' = mu l^2/(4 n^3),
k_j = EJ n/l, k_j' = -EJ n/l^2, d_j = D n/l, m_s = mu (L - l), m_s' = -mu these are the uniform
chain's equations.

The parameter vector p is the uniform one without the probe's section properties (EJ, mu, D),
followed by the per-link values grouped by quantity (m_1 .. m_n, m_1' .. m_n', c_1 .. c_n, ...,
in the order of :data:`PER_LINK`), then m_s, m_s'.
"""

from __future__ import annotations

import sympy as sp

from .chain import ChainModel, _probe_point, coordinates
from .fingerprint import PROFILED_RETRACTION_CONFIGURATION
from .planar import Body, System, Term, Vec, accumulate, along, cartesian, dot
from .profiled import SECTION, _factored
from .symbols import P, PARAMETERS, Parameter

#: The configuration's name (its generated modules are ``retraction_profiled_n<links>``).
CONFIGURATION = PROFILED_RETRACTION_CONFIGURATION

#: The per-link and per-joint quantities, in the order of p: (name, symbol stem, unit); ``_dl``
#: is d/dl, ``_dl2`` d^2/dl^2.
PER_LINK = (
    ("link_{}.mass", "m_link_{}", "kg"),
    ("link_{}.mass_dl", "dm_link_{}", "kg/m"),
    ("link_{}.centre", "c_link_{}", "m"),
    ("link_{}.centre_dl", "dc_link_{}", "1"),
    ("link_{}.centre_dl2", "ddc_link_{}", "1/m"),
    ("link_{}.inertia", "J_link_{}", "kg m^2"),
    ("link_{}.inertia_dl", "dJ_link_{}", "kg m"),
    ("joint_{}.stiffness", "k_joint_{}", "N m/rad"),
    ("joint_{}.stiffness_dl", "dk_joint_{}", "N/rad"),
    ("joint_{}.damping", "d_joint_{}", "N m s/rad"),
)
#: The stowed probe's mass and its d/dl.
STOWED = (("stowed.mass", "m_stowed", "kg"), ("stowed.mass_dl", "dm_stowed", "kg/m"))


def parameters(links: int) -> tuple[Parameter, ...]:
    """The entries of p, in order (module docstring)."""
    scalars = tuple(par for par in PARAMETERS if par.name not in SECTION)
    per = tuple(Parameter(name.format(i), symbol.format(i), unit)
                for name, symbol, unit in PER_LINK for i in range(1, links + 1))
    return scalars + per + tuple(Parameter(*entry) for entry in STOWED)


def symbol(par: Parameter) -> sp.Symbol:
    return P[par.name] if par.name in P else sp.Symbol(par.symbol)


def parameter_vector(links: int) -> list[sp.Symbol]:
    return [symbol(par) for par in parameters(links)]


class SlidingSystem(System):
    """:class:`System` whose bodies' masses, inertias and centre coefficients depend on the
    length coordinate through symbols: ``rates`` maps each such symbol to its d/dl (a symbol
    too), and d/dl of an expression is the chain rule over them (derivation/planar.py's vectors
    differentiate only their angle and factor; here the coefficients as well)."""

    def __init__(self, q, qd, length: sp.Symbol, rates: dict[sp.Symbol, sp.Symbol]):
        super().__init__(q, qd)
        self.length, self.rates = length, rates

    def d_dl(self, expr: sp.Expr) -> sp.Expr:
        """d expr / dl by the chain rule over the symbols of ``rates`` (and l itself)."""
        expr = sp.sympify(expr)
        free = expr.free_symbols
        out = sp.diff(expr, self.length) if self.length in free else sp.S.Zero
        for s in free:
            if s in self.rates:
                out += sp.diff(expr, s) * self.rates[s]
        return out

    def diff(self, v: Vec, qk: sp.Symbol) -> Vec:
        out = v.diff(qk)
        if qk is not self.length:
            return out
        extra = []
        for t in v.terms:
            d = self.d_dl(t.coef)
            if d != 0:
                extra.append(Term(d, t.factor, t.angle, t.quarter))
        return Vec(out.terms + tuple(extra))

    def gradient(self, f: sp.Expr) -> list[sp.Expr]:
        return [self.d_dl(f) if qk is self.length else sp.S.Zero for qk in self.q]

    def jacobian(self, r: Vec) -> list[Vec]:
        return [self.diff(r, qk) for qk in self.q]

    def gradient_of_dot(self, u: Vec, v: Vec) -> list[sp.Expr]:
        out = []
        for qk in self.q:
            acc = self.new_sum()
            accumulate(acc, self.diff(u, qk), v)
            accumulate(acc, u, self.diff(v, qk))
            out.append(acc.expr())
        return out

    def velocity_product_forces(self) -> sp.Matrix:
        """b(q, qd) of derivation/planar.py, the Jacobian differentiated through the sliding
        coefficients too."""
        n = len(self.q)
        sums = [self.new_sum() for _ in range(n)]
        for body in self.bodies:
            w = self.jacobian(body.centre)
            bias = Vec()
            for i in range(n):
                for j in range(n):
                    dwij = self.diff(w[i], self.q[j])
                    if dwij.terms:
                        bias = bias + dwij.scale(self.qd[i] * self.qd[j])
            if bias.terms:
                for k in range(n):
                    if w[k].terms:
                        accumulate(sums[k], w[k], bias, body.mass)
            self._variable_inertia_forces(body, w, sums)
        return sp.Matrix([s.expr() for s in sums])

    def _variable_inertia_forces(self, body: Body, w: list[Vec], sums) -> None:
        """m' v . w_k - (dm/dq_k) |v|^2/2 and J' omega [k = b] - (dJ/dq_k) omega^2/2, the
        gradients by the chain rule (derivation/planar.py)."""
        dm = self.gradient(body.mass)
        if any(d != 0 for d in dm):
            v = self.velocity(body.centre)
            m_rate = sp.Add(*[d * qdk for d, qdk in zip(dm, self.qd)])
            speed2 = dot(v, v).expr()
            for k in range(len(self.q)):
                if w[k].terms:
                    accumulate(sums[k], w[k], v, m_rate)
                if dm[k] != 0:
                    sums[k].parts[("1", None, None)].append(-dm[k] * speed2 / 2)
        dJ = self.gradient(body.inertia)
        if any(d != 0 for d in dJ):
            j = self.q.index(body.attitude)
            omega = self.qd[j]
            sums[j].parts[("1", None, None)].append(sp.Add(*[d * qdk for d, qdk in zip(dJ, self.qd)]) * omega)
            for k, d in enumerate(dJ):
                if d != 0:
                    sums[k].parts[("1", None, None)].append(-d * omega**2 / 2)


def derive(links: int) -> ChainModel:
    """The welded retraction configuration's expressions with per-link values of l."""
    if links < 1:
        raise ValueError(f"links must be >= 1, not {links}")
    n = links
    q, units = coordinates("retraction", n)
    qd = [sp.Symbol(f"{s.name}_dot") for s in q]
    x1, y1, th1 = q[0:3]
    phi = q[3:3 + n]
    length = q[-1]
    per = parameter_vector(n)[-len(PER_LINK) * n - len(STOWED):]
    (mass, d_mass, centre, d_centre, dd_centre, inertia, d_inertia, stiffness, d_stiffness,
     damping) = (per[k * n:(k + 1) * n] for k in range(len(PER_LINK)))
    stowed, d_stowed = per[-2:]
    rates = {**dict(zip(mass, d_mass)), **dict(zip(centre, d_centre)), **dict(zip(d_centre, dd_centre)),
             **dict(zip(inertia, d_inertia)), **dict(zip(stiffness, d_stiffness)), stowed: d_stowed}

    m1, J1, a = P["tug.mass"], P["tug.inertia"], P["tug.probe_offset"]
    d_t = P["nozzle.throat_distance"]

    def link(fraction, angle) -> Vec:  # fraction * (l/n) * e(angle)
        return along(sp.Rational(fraction) / n, angle, factor=length)

    sys = SlidingSystem(q, qd, length, rates)
    tug_centre = cartesian(x1, y1)
    sys.bodies.append(Body("tug", m1, J1, tug_centre, th1))
    joint = tug_centre + along(a, th1)
    sys.bodies.append(Body("stowed_probe", stowed, sp.S.Zero, joint, th1))
    for i, ph in enumerate(phi):
        sys.bodies.append(Body(f"link_{i + 1}", mass[i], inertia[i], joint + along(centre[i], ph), ph))
        joint = joint + link(1, ph)
    tip = joint
    mid = _probe_point(a, th1, phi, tug_centre, link, sp.Rational(1, 2))

    axis = along(1, phi[-1], quarter=2)  # welded: the nozzle axis points back along link n
    debris_centre = tip - axis.scale(d_t)
    sys.bodies.append(Body("debris", P["debris.mass"], P["debris.inertia"], debris_centre, phi[-1]))

    outer, inner = list(phi), [th1] + list(phi[:-1])
    speed = dict(zip(q, qd))
    moments = [-(k * (o - i) + d * (speed[o] - speed[i])) for k, d, o, i in zip(stiffness, damping, outer, inner)]
    Q = [sp.S.Zero] * len(q)
    for m_j, o, i in zip(moments, outer, inner):  # moment m_j on the outer body, -m_j on the inner
        Q[q.index(o)] += m_j
        Q[q.index(i)] -= m_j
    V_el = sp.Add(*[k * (o - i) ** 2 / 2 for k, o, i in zip(stiffness, outer, inner)])
    Q[-1] += -sp.Add(*[dk * (o - i) ** 2 / 2 for dk, o, i in zip(d_stiffness, outer, inner)])  # -dV/dl

    rel_tip = tip - debris_centre
    lateral = axis.turn(1)
    s = dot(rel_tip, axis).expr()
    zeta = dot(rel_tip, lateral).expr()
    grad_s = sys.gradient_of_dot(rel_tip, axis)
    grad_zeta = sys.gradient_of_dot(rel_tip, lateral)

    M = sys.mass_matrix().applyfunc(_factored)
    b = sys.velocity_product_forces().applyfunc(_factored)
    px, py, H = sys.momentum()
    mid_v = sys.velocity(mid)
    zero = sp.zeros(2, 1)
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
        contact_energy=sp.S.Zero,
        momentum=sp.Matrix([px, py, H]),
        mass_properties=sp.Matrix(list(sys.mass_properties())),
        tip_local=sp.Matrix([s, zeta, sys.rate(grad_s), sys.rate(grad_zeta)]),
        gap=zero,
        gap_rate=zero,
        normal_force=zero,
        joint_moments=sp.Matrix(moments),
        mid_point=sp.Matrix([*mid.components(), *mid_v.components()]),
        nozzle_wall=sp.Matrix([sp.S.Zero, sp.S.Zero]),
    )
