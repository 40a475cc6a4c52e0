"""The spatial model's pieces (docs/design.md, The spatial model), derived in SymPy.

A full symbolic mass matrix of a three-dimensional chain swells with n; instead SymPy derives
the pieces that do not depend on the number of links, one builder per physical law, and the
runtime (casadock.model.spatial) assembles them into the articulated-body algorithm, O(n) per
right-hand side:

* kinematics: a probe joint's rotation, the map from its coordinate rates to the relative
  angular velocity, the velocity-product term of that map; a free body's attitude from its
  quaternion and the quaternion's rate;
* inertia: a probe link, the tug and the debris as rigid bodies (mass, centre, inertia tensor);
  each link's own values are arguments (:class:`Link`), so that one module serves the uniform
  probe and a probe of varying cross-section alike;
* springs and damping: the joint's elastic potential and the moments of its springs and
  dampers, each joint's values arguments too;
* nozzle: the conical wall in three dimensions, the gap along its normal;
* contact: the penalty law on that gap, and regularised Coulomb friction along the wall.

Frames. Right-handed. A probe joint carries three coordinates alpha = (alpha_x, alpha_y,
alpha_z): the outer link's frame is the inner frame turned by

    R(alpha) = R_z(alpha_z) R_y(alpha_y) R_x(alpha_x),

a bend about z (the planar model's in-plane bend, so that the plane z = 0 is the planar model
exactly), a bend about y, and a twist about the link's own axis x. These Cardan angles are
singular only at alpha_y = +-90 deg, a joint folded square over one link, far outside the
Euler-Bernoulli beam the chain stands for (the runtime refuses a start near it); the two
free bodies, which tumble through every attitude, carry quaternions instead.

Each link's frame has its origin at its inner joint and x along the link, of length h = l/n;
its centre is at (c, 0, 0) (h/2 for a uniform probe). The tug's frame has its origin at its centre of mass and x along the
probe's axis (the root joint at (a, 0, 0)). The debris' frame has its origin at its centre and
x along its axis, the nozzle at negative x: the exit plane at x = -d_exit, the throat at
x = -d_throat.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .chain import nozzle_wall  # the one cone: its parameters' symbols are the spatial ones too
from .symbols import P, PARAMETERS, Parameter

#: The parameters the spatial model adds to the planar parameter vector (SI units; the runtime's
#: casadock.params.SPATIAL_ONLY also counts its initial conditions).
SPATIAL_ADDED = (
    Parameter("tug.axial_inertia", "J_tug_axial", "kg m^2"),
    Parameter("probe.torsional_stiffness", "GJ", "N m^2"),
    Parameter("probe.polar_inertia_per_length", "iota", "kg m"),
    Parameter("debris.axial_inertia", "J_debris_axial", "kg m^2"),
)

#: Entries of the spatial modules' parameter vector ``p``, in order: the planar model's, then
#: the spatial model's own.
SPATIAL_PARAMETERS: tuple[Parameter, ...] = PARAMETERS + SPATIAL_ADDED

#: SymPy symbol of every spatial parameter, by vocabulary name.
PS = {**P, **{par.name: sp.Symbol(par.symbol) for par in SPATIAL_ADDED}}

#: Below this radial distance from the nozzle's axis [m] the gap's normal is not defined; the
#: radius is floored smoothly, rho = sqrt(y^2 + z^2 + RHO_FLOOR^2), which moves the gap of a tip
#: anywhere near the wall (rho >~ R_throat) by less than 1e-17 m.
RHO_FLOOR = sp.Rational(1, 10**9)

#: The slip speed's floor [m/s] in the friction direction v_t / |v_t|, for the same reason.
SLIP_FLOOR = sp.Rational(1, 10**12)


def parameter_vector() -> list[sp.Symbol]:
    return [PS[par.name] for par in SPATIAL_PARAMETERS]


def vector(name: str) -> sp.Matrix:
    """A column of three symbols ``name_x, name_y, name_z``."""
    return sp.Matrix(sp.symbols(f"{name}_x {name}_y {name}_z", real=True))


# ---------------------------------------------------------------------------------------------
# Kinematics
# ---------------------------------------------------------------------------------------------

def _rot(axis: int, angle) -> sp.Matrix:
    c, s = sp.cos(angle), sp.sin(angle)
    i, j = [k for k in range(3) if k != axis]
    R = sp.eye(3)
    R[i, i], R[i, j], R[j, i], R[j, j] = c, -s, s, c
    if axis == 1:  # about y the sines sit the other way round: R_y = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
        R[i, j], R[j, i] = s, -s
    return R


def _vee(W: sp.Matrix) -> sp.Matrix:
    """The vector of a skew matrix: W v = w x v."""
    return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])


@dataclass(frozen=True)
class JointKinematics:
    """A probe joint: rotation R(alpha) of the outer frame in the inner one; S(alpha), the
    outer frame's angular velocity relative to the inner one, in outer-frame coordinates, per
    unit of alpha' (omega_rel = S alpha'); and bias = (dS/dt) alpha', its velocity-product
    part of the relative angular acceleration."""

    alpha: sp.Matrix
    alpha_dot: sp.Matrix
    rotation: sp.Matrix
    rate_map: sp.Matrix
    bias: sp.Matrix


def joint_kinematics() -> JointKinematics:
    """R = R_z R_y R_x, and S read off R^T dR/dt column by column; checked against the
    closed form S = [e_x, R_x^T e_y, R_x^T R_y^T e_z]."""
    alpha, alpha_dot = vector("alpha"), vector("alpha_dot")
    ax, ay, az = alpha
    R = _rot(2, az) * _rot(1, ay) * _rot(0, ax)
    S = sp.Matrix.hstack(*[_vee(sp.simplify(R.T * R.diff(a))) for a in alpha])
    e = sp.eye(3)
    closed = sp.Matrix.hstack(e[:, 0], _rot(0, ax).T * e[:, 1], _rot(0, ax).T * _rot(1, ay).T * e[:, 2])
    assert sp.simplify(S - closed) == sp.zeros(3, 3)
    w = S * alpha_dot
    bias = sp.Matrix([sum(sp.diff(w[i], a) * ad for a, ad in zip(alpha, alpha_dot)) for i in range(3)])
    return JointKinematics(alpha, alpha_dot, R, S, sp.simplify(bias))


@dataclass(frozen=True)
class Attitude:
    """A free body's attitude: quaternion (w, x, y, z) -> rotation matrix body -> inertial,
    normalised so that it is a rotation for any nonzero quaternion; and the quaternion's rate
    q' = q (x) (0, omega) / 2 for the body-frame angular velocity omega."""

    quaternion: sp.Matrix
    omega: sp.Matrix
    rotation: sp.Matrix
    rate: sp.Matrix


def attitude() -> Attitude:
    qw, qx, qy, qz = sp.symbols("q_w q_x q_y q_z", real=True)
    quat = sp.Matrix([qw, qx, qy, qz])
    omega = vector("omega")
    v = sp.Matrix([qx, qy, qz])
    V = sp.Matrix([[0, -qz, qy], [qz, 0, -qx], [-qy, qx, 0]])
    R = sp.eye(3) + 2 * (qw * V + V * V) / (quat.T * quat)[0]
    rate = sp.Matrix([-v.dot(omega), *(qw * omega + v.cross(omega))]) / 2
    return Attitude(quat, omega, R, rate)


# ---------------------------------------------------------------------------------------------
# Inertia
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RigidBody:
    """Mass [kg], centre of mass in the body's frame [m], inertia tensor about the centre [kg m^2]."""

    mass: sp.Expr
    centre: sp.Matrix
    inertia: sp.Matrix


@dataclass(frozen=True)
class Link:
    """A probe link's own values, the symbols of the link arguments of the generated functions
    (the runtime integrates the probe's profile over each link: casadock.model.links): mass [kg],
    the centre's distance from the link's root-side joint [m], the bending inertia about the
    centre [kg m^2] and the polar inertia [kg m^2]; the springs of the joint at its root side,
    bending [N m/rad] (both planes) and torsion [N m/rad], and its bending damper [N m s/rad]."""

    mass: sp.Symbol
    centre: sp.Symbol
    inertia: sp.Symbol
    polar_inertia: sp.Symbol
    bending_stiffness: sp.Symbol
    torsional_stiffness: sp.Symbol
    damping: sp.Symbol


def link_symbols() -> Link:
    return Link(*sp.symbols("m_link c_link J_link Jp_link k_bend k_twist d_bend", real=True))


def link_body(link: Link) -> RigidBody:
    """A probe link: its mass at (c, 0, 0), the polar inertia about its axis x and the bending
    inertia about both transverse axes (a round section's; for a uniform probe mu h at h/2,
    mu h^3/12 and iota h: no rotary inertia of the section, as the planar chain)."""
    J = link.inertia
    return RigidBody(link.mass, sp.Matrix([link.centre, 0, 0]), sp.diag(link.polar_inertia, J, J))


def tug_body() -> RigidBody:
    """The tug: axial inertia about the probe's axis x, ``tug.inertia`` about both transverse axes."""
    J = PS["tug.inertia"]
    return RigidBody(PS["tug.mass"], sp.zeros(3, 1), sp.diag(PS["tug.axial_inertia"], J, J))


def debris_body() -> RigidBody:
    """The debris, axisymmetric about its axis x."""
    J = PS["debris.inertia"]
    return RigidBody(PS["debris.mass"], sp.zeros(3, 1), sp.diag(PS["debris.axial_inertia"], J, J))


# ---------------------------------------------------------------------------------------------
# Springs and damping
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class JointLoad:
    """Moments of a joint's spring and damper on the outer link, conjugate to alpha [N m], and
    the spring's potential [J]."""

    moments: sp.Matrix
    potential: sp.Expr


def joint_load(alpha: sp.Matrix, alpha_dot: sp.Matrix, link: Link) -> JointLoad:
    """The joint's bending springs k in both planes and torsional spring k_t, and its
    Kelvin-Voigt damper d on both bends (torsion has none in the docking stage); for a uniform
    probe k = EJ/h, k_t = GJ/h, d = D/h, as the planar chain (root joint included):

        V = k/2 (alpha_y^2 + alpha_z^2) + k_t/2 alpha_x^2,   tau = -dV/d(alpha) - d (0, alpha_y', alpha_z')."""
    k, k_t, d = link.bending_stiffness, link.torsional_stiffness, link.damping
    ax, ay, az = alpha
    V = k / 2 * (ay**2 + az**2) + k_t / 2 * ax**2
    damper = sp.Matrix([0, alpha_dot[1], alpha_dot[2]]) * d
    return JointLoad(-sp.Matrix([sp.diff(V, a) for a in alpha]) - damper, V)


# ---------------------------------------------------------------------------------------------
# Nozzle and contact
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Gap:
    """The tip's gap to the nozzle's wall along the wall's normal [m] (negative when
    penetrating), its gradient in the tip's debris-frame position (the wall's unit inward
    normal), and whether the tip is between the throat and exit planes."""

    gap: sp.Expr
    normal: sp.Matrix
    inside: sp.Expr


def cone_gap(point: sp.Matrix) -> Gap:
    """For the tip's centre at ``point`` = (x, y, z) in the debris frame: axial distance
    s = -x, radius rho = sqrt(y^2 + z^2), and

        g = (R(s) - rho) cos(alpha) - r_tip,
        dg/d(point) = (-sin(alpha), -cos(alpha) y/rho, -cos(alpha) z/rho),

    in the plane z = 0 the planar model's lower/upper gap, whichever is nearer."""
    x, y, z = point
    s = -x
    R, cos_a, _ = nozzle_wall(s)
    rho = sp.sqrt(y**2 + z**2 + RHO_FLOOR**2)
    g = (R - rho) * cos_a - PS["contact.tip_radius"]
    normal = sp.Matrix([sp.diff(g, c) for c in point])
    inside = sp.And(s >= PS["nozzle.throat_distance"], s <= PS["nozzle.exit_distance"])
    return Gap(g, normal, inside)


@dataclass(frozen=True)
class ContactLaw:
    """The wall's force on the tip in the debris frame [N], the normal force [N], the gap's
    rate [m/s] and the penalty energy [J]."""

    force: sp.Matrix
    normal_force: sp.Expr
    gap_rate: sp.Expr
    energy: sp.Expr


def penalty_contact(gap: Gap, velocity: sp.Matrix) -> ContactLaw:
    """The planar model's law on the 3-D wall, ``velocity`` the tip's velocity relative to the
    debris in its frame:

        N = max(0, -c_N g - k_N g')  for g < 0 between the throat and exit planes, else 0,
        f = N n - mu_f N tanh(|v_t| / v_slip) v_t / |v_t|,   v_t = v - (n . v) n,

    n the wall's normal; friction along the slip in the wall's tangent plane, which in the
    plane z = 0 is the planar model's friction along the generatrix."""
    c_N, k_N = PS["contact.stiffness"], PS["contact.damping"]
    mu_f, v_slip = PS["contact.friction"], PS["contact.friction_velocity"]
    n = gap.normal
    g_dot = n.dot(velocity)
    push = sp.Max(0, -c_N * gap.gap - k_N * g_dot, evaluate=False)
    touching = sp.And(gap.gap < 0, gap.inside)
    N = sp.Piecewise((push, touching), (0, True))
    v_t = velocity - g_dot * n
    slip = sp.sqrt(v_t.dot(v_t) + SLIP_FLOOR**2)
    force = N * n - mu_f * N * sp.tanh(slip / v_slip) / slip * v_t
    energy = sp.Piecewise((c_N * gap.gap**2 / 2, touching), (0, True))
    return ContactLaw(force, N, g_dot, energy)


# ---------------------------------------------------------------------------------------------
# The configuration
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SpatialPieces:
    """Every expression the spatial docking module emits (the runtime assembles them)."""

    joint: JointKinematics
    attitude: Attitude
    link_values: Link
    link: RigidBody
    tug: RigidBody
    debris: RigidBody
    load: JointLoad
    tip: sp.Matrix
    tip_velocity: sp.Matrix
    gap: Gap
    contact: ContactLaw
    s_axial: sp.Symbol
    wall: tuple[sp.Expr, sp.Expr]


def spatial_docking() -> SpatialPieces:
    """The docking configuration in three dimensions: tug and debris free, the probe's tip
    against the nozzle's cone."""
    joint = joint_kinematics()
    link = link_symbols()
    tip, tip_velocity = vector("tip"), vector("tip_dot")
    gap = cone_gap(tip)
    s = sp.Symbol("s_axial")
    radius, cos_a, _ = nozzle_wall(s)
    return SpatialPieces(
        joint=joint,
        attitude=attitude(),
        link_values=link,
        link=link_body(link),
        tug=tug_body(),
        debris=debris_body(),
        load=joint_load(joint.alpha, joint.alpha_dot, link),
        tip=tip,
        tip_velocity=tip_velocity,
        gap=gap,
        contact=penalty_contact(gap, tip_velocity),
        s_axial=s,
        wall=(radius, radius - PS["contact.tip_radius"] / cos_a),
    )
