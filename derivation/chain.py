"""Tug + n-link elastic probe + debris: the planar model of docs/design.md, both stages.

Coordinates (absolute angles, so the mass matrix is a sum of cos(phi_i - phi_j) terms):

* ``docking``:    q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n, x_debris, y_debris, theta_debris)
* ``retraction``: q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n, length), the debris welded to
  link n (its nozzle axis along the link, its centre ``d_throat`` beyond the tip);
* ``retraction_pinned``: q = (x_tug, y_tug, theta_tug, phi_1 .. phi_n, theta_debris, length),
  the debris pinned at the tip.

Retraction. The deployed length l (coordinate ``length``) varies; ``probe.length`` is then the
whole probe, deployed plus stowed, whose mass mu * probe.length is conserved. The probe
shortens uniformly: every link has length h = l/n, mass mu h and inertia mu h^3/12, and the
joint springs stiffen to EJ/h; the stowed part, mu (probe.length - l), is a point mass at the
probe root riding with the tug. The actuator that reels the probe in is the generalised force
conjugate to l (the l-row of M q'' = F plus that force), so its power is force * l'.

Geometry. The tug's axis is e(theta_tug); the probe root is ``a_root`` ahead of the tug's
centre on that axis; link i (length h = l/n, mass mu h, inertia mu h^3/12) points along
e(phi_i); the tip is the free end of link n. The debris' body x-axis e(theta_debris) points
from its centre out through the nozzle; the nozzle is the cone between the throat plane
(axial coordinate s = d_throat, radius R_throat) and the exit plane (s = d_exit, radius
R_exit). Torsional springs EJ/h (and Kelvin-Voigt dampers D/h) sit at the root (between the
tug and link 1) and between consecutive links.

Contact. With the tip's axial and lateral coordinates (s, zeta) in the debris frame, the gap
to the upper (zeta > 0) and lower generatrix along the wall's normal is

    g_+- = (R(s) -+ zeta) cos(alpha) - r_tip,   R(s) = R_throat + (s - d_throat) tan(alpha),

alpha the half-angle of the cone. The normal force on the tip, inside the nozzle only, is
N = max(0, -c_N g - k_N g') for g < 0, and its generalised force N dg/dq is equal and
opposite on tip and debris by construction (g depends only on their relative pose), which
is why momentum and angular momentum are conserved through contact. Regularised Coulomb
friction -mu_f N tanh(v_t / v_slip) acts along the wall, v_t the tip's slip velocity.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .planar import Body, System, Vec, along, cartesian, dot
from .symbols import P

CONFIGURATIONS = ("docking", "retraction", "retraction_pinned")


@dataclass(frozen=True)
class ChainModel:
    """Every expression the code generator emits for one configuration and link count."""

    configuration: str
    links: int
    q: list[sp.Symbol]
    qd: list[sp.Symbol]
    coordinate_units: list[str]
    mass_matrix: sp.Matrix
    forces: sp.Matrix  # Q - b: M q'' = forces
    kinetic_energy: sp.Expr
    elastic_energy: sp.Expr
    contact_energy: sp.Expr
    momentum: sp.Matrix  # (px, py, H about the origin)
    mass_properties: sp.Matrix  # (total mass, x_G, y_G, polar inertia about the origin)
    tip_local: sp.Matrix  # (s, zeta, s', zeta') in the debris frame
    gap: sp.Matrix  # (g_upper, g_lower)
    gap_rate: sp.Matrix
    normal_force: sp.Matrix  # (N_upper, N_lower) >= 0
    joint_moments: sp.Matrix  # elastic + damping moment of each joint on the outer body
    mid_point: sp.Matrix  # position and velocity of the probe's middle (x, y, x', y')
    nozzle_wall: sp.Matrix  # (R(s), R(s) - r_tip / cos(alpha)) at s = S_AXIAL, see nozzle_wall()


#: The axial position in the debris frame [m], the argument of the emitted ``nozzle_wall``.
S_AXIAL = sp.Symbol("s_axial")


def coordinates(configuration: str, links: int) -> tuple[list[sp.Symbol], list[str]]:
    names = ["x_tug", "y_tug", "theta_tug"] + [f"phi_{i}" for i in range(1, links + 1)]
    units = ["m", "m", "rad"] + ["rad"] * links
    if configuration == "docking":
        names += ["x_debris", "y_debris", "theta_debris"]
        units += ["m", "m", "rad"]
    elif configuration == "retraction_pinned":
        names += ["theta_debris"]
        units += ["rad"]
    if configuration != "docking":
        names += ["length"]
        units += ["m"]
    return [sp.Symbol(nm) for nm in names], units


def nozzle_wall(s) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The nozzle's wall at axial position ``s`` [m] in the debris frame: its radius and the
    cosine and sine of the cone's half-angle alpha,

        R(s) = R_t + (s - d_t) (R_e - R_t) / (d_e - d_t)   [m],
        cos(alpha) = (d_e - d_t) / L,  sin(alpha) = (R_e - R_t) / L,
        L = sqrt((d_e - d_t)^2 + (R_e - R_t)^2)   the slant length [m].

    The one definition of the cone in casadock: the contact law below uses it, and the docking
    modules carry it as ``nozzle_wall(s, p)``, which the runtime reads (casadock.model.nozzle).
    """
    R_e, R_t = P["nozzle.exit_radius"], P["nozzle.throat_radius"]
    d_e, d_t = P["nozzle.exit_distance"], P["nozzle.throat_distance"]
    slant = sp.sqrt((d_e - d_t) ** 2 + (R_e - R_t) ** 2)
    return R_t + (s - d_t) * (R_e - R_t) / (d_e - d_t), (d_e - d_t) / slant, (R_e - R_t) / slant


def _indicator_inside(s) -> sp.Expr:
    """1 between the throat and exit planes, else 0."""
    return sp.Piecewise(
        (1, sp.And(s >= P["nozzle.throat_distance"], s <= P["nozzle.exit_distance"])), (0, True)
    )


def derive(configuration: str, links: int) -> ChainModel:
    if configuration not in CONFIGURATIONS:
        raise ValueError(f"configuration must be one of {CONFIGURATIONS}, not {configuration!r}")
    if links < 1:
        raise ValueError(f"links must be >= 1, not {links}")
    n = links
    q, units = coordinates(configuration, n)
    qd = [sp.Symbol(f"{s.name}_dot") for s in q]
    x1, y1, th1 = q[0:3]
    phi = q[3 : 3 + n]

    m1, J1, a = P["tug.mass"], P["tug.inertia"], P["tug.probe_offset"]
    l, EJ, mu, D = P["probe.length"], P["probe.bending_stiffness"], P["probe.mass_per_length"], P["probe.joint_damping"]
    m2, J2 = P["debris.mass"], P["debris.inertia"]
    d_t = P["nozzle.throat_distance"]
    # The deployed length: the parameter when docking, the coordinate ``length`` (the last
    # one) when retracting. ``link(f, angle)`` is the vector f * h * e(angle), h = length / n.
    deployed = l if configuration == "docking" else q[-1]
    h = deployed / n

    def link(fraction, angle) -> Vec:
        if configuration == "docking":
            return along(fraction * h, angle)
        return along(sp.Rational(fraction) / n, angle, factor=deployed)

    sys = System(q, qd)
    tug_centre = cartesian(x1, y1)
    sys.bodies.append(Body("tug", m1, J1, tug_centre, th1))
    joint = tug_centre + along(a, th1)
    if configuration != "docking":  # the stowed probe rides with the tug at the root
        sys.bodies.append(Body("stowed_probe", mu * (l - deployed), sp.S.Zero, joint, th1))
    for i, ph in enumerate(phi, start=1):
        sys.bodies.append(Body(f"link_{i}", mu * h, mu * h**3 / 12, joint + link(sp.Rational(1, 2), ph), ph))
        joint = joint + link(1, ph)
    tip = joint
    mid = _probe_point(a, th1, phi, tug_centre, link, sp.Rational(1, 2))

    # The debris' nozzle axis e(theta_debris), from its centre out through the exit.
    if configuration == "docking":
        x2, y2, th2 = q[-3:]
        axis = along(1, th2)
        debris_centre = cartesian(x2, y2)
        debris_attitude = th2
    elif configuration == "retraction":  # welded: the axis points back along link n
        axis = along(1, phi[-1], quarter=2)
        debris_centre = tip - axis.scale(d_t)
        debris_attitude = phi[-1]
    else:  # pinned at the tip
        axis = along(1, q[-2])
        debris_centre = tip - axis.scale(d_t)
        debris_attitude = q[-2]
    sys.bodies.append(Body("debris", m2, J2, debris_centre, debris_attitude))

    # Springs and dampers: joint j between body j-1 (the tug for j = 1) and link j; the
    # relative angle of joint j is phi_j - phi_{j-1} (phi_0 = theta_tug).
    outer = list(phi)
    inner = [th1] + list(phi[:-1])
    speed = dict(zip(q, qd))
    k_joint, c_joint = EJ / h, D / h
    moments = [-(k_joint * (o - i) + c_joint * (speed[o] - speed[i])) for o, i in zip(outer, inner)]
    Q = [sp.S.Zero] * len(q)
    for m_j, o, i in zip(moments, outer, inner):  # moment m_j on the outer body, -m_j on the inner
        Q[q.index(o)] += m_j
        Q[q.index(i)] -= m_j
    V_el = sp.Add(*[k_joint * (o - i) ** 2 / 2 for o, i in zip(outer, inner)])
    if configuration != "docking":  # springs stiffen as the probe shortens: -dV/dl = V/l
        Q[-1] += V_el / deployed

    # Tip in the debris frame: axial s and lateral zeta, with their gradients over q.
    rel_tip = tip - debris_centre
    lateral = axis.turn(1)
    s = dot(rel_tip, axis).expr()
    zeta = dot(rel_tip, lateral).expr()
    grad_s = sys.gradient_of_dot(rel_tip, axis)
    grad_zeta = sys.gradient_of_dot(rel_tip, lateral)
    s_dot, zeta_dot = sys.rate(grad_s), sys.rate(grad_zeta)

    if configuration == "docking":
        gap, gap_rate, normal, V_c, Q_c = _nozzle_contact(sys, s, zeta, grad_s, grad_zeta)
        Q = [a_ + b_ for a_, b_ in zip(Q, Q_c)]
    else:
        gap = gap_rate = normal = sp.zeros(2, 1)
        V_c = sp.S.Zero

    M = sys.mass_matrix()
    b = sys.velocity_product_forces()
    px, py, H = sys.momentum()
    mid_v = sys.velocity(mid)
    wall_radius, wall_cos, _ = nozzle_wall(S_AXIAL)
    return ChainModel(
        configuration=configuration,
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
        tip_local=sp.Matrix([s, zeta, s_dot, zeta_dot]),
        gap=gap,
        gap_rate=gap_rate,
        normal_force=normal,
        joint_moments=sp.Matrix(moments),
        mid_point=sp.Matrix([*mid.components(), *mid_v.components()]),
        nozzle_wall=sp.Matrix([wall_radius, wall_radius - P["contact.tip_radius"] / wall_cos]),
    )


def _probe_point(a, th1, phi, tug_centre: Vec, link, fraction) -> Vec:
    """The point of the probe at ``fraction`` of its length from the root; ``link(f, angle)``
    is f link lengths along ``angle``."""
    n = len(phi)
    reach = fraction * n  # in links
    point = tug_centre + along(a, th1)
    whole = int(reach)
    for ph in phi[:whole]:
        point = point + link(1, ph)
    rest = reach - whole
    if rest != 0:
        point = point + link(rest, phi[whole])
    return point


def _nozzle_contact(sys: System, s, zeta, grad_s, grad_zeta):
    """Gaps, gap rates, normal forces, penalty energy and generalised force of the wall."""
    c_N, k_N = P["contact.stiffness"], P["contact.damping"]
    mu_f, v_slip, r_tip = P["contact.friction"], P["contact.friction_velocity"], P["contact.tip_radius"]

    radius, cos_a, sin_a = nozzle_wall(s)
    inside = _indicator_inside(s)

    gaps, rates, normals = [], [], []
    V_c = sp.S.Zero
    Q_c = [sp.S.Zero] * len(sys.q)
    for side in (1, -1):  # upper wall (zeta > 0), lower wall
        g = (radius - side * zeta) * cos_a - r_tip
        # dg/dq = sin(a) ds/dq -+ cos(a) dzeta/dq: the wall's inward normal.
        grad = [sin_a * gs - side * cos_a * gz for gs, gz in zip(grad_s, grad_zeta)]
        g_dot = sys.rate(grad)
        # Unevaluated Max: SymPy's evaluation only looks for redundant arguments (there are
        # none here) and, through factor_terms on the whole force, cost half the derivation.
        push = sp.Max(0, -c_N * g - k_N * g_dot, evaluate=False)
        N = sp.Piecewise((push * inside, g < 0), (0, True))
        # Slip velocity along the generatrix (direction of increasing s), and its gradient
        # over qd, which is the generalised direction of the friction force.
        dv_t = [cos_a * gs + side * sin_a * gz for gs, gz in zip(grad_s, grad_zeta)]
        v_t = sys.rate(dv_t)
        friction = -mu_f * N * sp.tanh(v_t / v_slip)
        Q_c = [Qk + N * gk + friction * dk for Qk, gk, dk in zip(Q_c, grad, dv_t)]
        V_c += sp.Piecewise((c_N * g**2 / 2 * inside, g < 0), (0, True))
        gaps.append(g)
        rates.append(g_dot)
        normals.append(N)
    return sp.Matrix(gaps), sp.Matrix(rates), sp.Matrix(normals), V_c, Q_c
