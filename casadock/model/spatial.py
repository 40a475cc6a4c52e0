"""The spatial docking model: the generated pieces assembled into the articulated-body algorithm.

The generated module ``spatial_docking`` (derivation/spatial.py) holds what SymPy derives once
for any number of links: a joint's rotation, rate map and bias, a quaternion's rotation and
rate, the bodies' inertia, the joints' springs and dampers, the nozzle's gap and the contact
law. This module assembles them for n links into one ODE, O(n) per evaluation:

* the tug with the probe is a tree on a floating base: Featherstone's articulated-body
  algorithm (Rigid Body Dynamics Algorithms, 2008, ch. 7 and 9.4) in body coordinates, spatial
  vectors ordered (angular; linear), the base's velocity that of the tug's centre of mass;
* the debris is a free rigid body (Euler's and Newton's equations in its frame);
* the wall's force on the tip acts on link n at its tip and, equal and opposite, on the
  debris at the same point, so that momentum and angular momentum are conserved through
  contact.

State x = (positions, velocities), see :class:`SpatialLayout`:

    positions  = (r_tug [m], q_tug [1] (w, x, y, z), alpha_1 .. alpha_n [rad], r_debris [m], q_debris [1]),
    velocities = (omega_tug [rad/s], v_tug [m/s], alpha_dot_1 .. alpha_dot_n [rad/s], omega_debris, v_debris),

r inertial positions of the centres, q the bodies' attitude quaternions (body -> inertial),
alpha_i = (twist, bend about y, bend about z) of joint i, omega and v each body's angular
velocity and its centre's velocity in the body's own frame.
"""

from __future__ import annotations

from dataclasses import dataclass
import casadi as ca
import numpy as np

from ..memo import memo
from ..params import Scenario
from ..params.tube import spatial_value
from .cache import spatial_module
from .links import LinkProperties, link_properties


@dataclass(frozen=True)
class SpatialLayout:
    """Where each part of the spatial state sits in x (slices), for n links."""

    links: int

    @property
    def positions(self) -> int:
        return 14 + 3 * self.links

    @property
    def size(self) -> int:
        return self.positions + 12 + 3 * self.links

    def _at(self, start: int, width: int) -> slice:
        return slice(start, start + width)

    @property
    def r_tug(self) -> slice:
        return self._at(0, 3)

    @property
    def q_tug(self) -> slice:
        return self._at(3, 4)

    @property
    def alpha(self) -> slice:
        return self._at(7, 3 * self.links)

    @property
    def r_debris(self) -> slice:
        return self._at(7 + 3 * self.links, 3)

    @property
    def q_debris(self) -> slice:
        return self._at(10 + 3 * self.links, 4)

    @property
    def omega_tug(self) -> slice:
        return self._at(self.positions, 3)

    @property
    def v_tug(self) -> slice:
        return self._at(self.positions + 3, 3)

    @property
    def alpha_dot(self) -> slice:
        return self._at(self.positions + 6, 3 * self.links)

    @property
    def omega_debris(self) -> slice:
        return self._at(self.positions + 6 + 3 * self.links, 3)

    @property
    def v_debris(self) -> slice:
        return self._at(self.positions + 9 + 3 * self.links, 3)


# ---------------------------------------------------------------------------------------------
# Spatial algebra (Featherstone's notation): motion vectors (omega; v), force vectors (n; f)
# ---------------------------------------------------------------------------------------------

def _skew(v):
    return ca.vertcat(ca.horzcat(0, -v[2], v[1]), ca.horzcat(v[2], 0, -v[0]), ca.horzcat(-v[1], v[0], 0))


def _cross_motion(v, m):
    """v x m for motion vectors."""
    return ca.vertcat(ca.cross(v[:3], m[:3]), ca.cross(v[:3], m[3:]) + ca.cross(v[3:], m[:3]))


def _cross_force(v, f):
    """v x* f: a motion vector acting on a force vector."""
    return ca.vertcat(ca.cross(v[:3], f[:3]) + ca.cross(v[3:], f[3:]), ca.cross(v[:3], f[3:]))


def _transform(E, r):
    """The motion transform from a parent frame to a child frame whose axes are E (child
    coordinates of the parent's unit vectors) and whose origin is at r in the parent frame."""
    zero = ca.SX.zeros(3, 3)
    return ca.vertcat(ca.horzcat(E, zero), ca.horzcat(-ca.mtimes(E, _skew(r)), E))


def _spatial_inertia(mass, centre, inertia):
    """A rigid body's spatial inertia about its frame's origin, from its mass, centre and
    inertia tensor about the centre."""
    C = _skew(centre)
    return ca.vertcat(ca.horzcat(inertia + mass * ca.mtimes(C, C.T), mass * C),
                      ca.horzcat(mass * C.T, mass * ca.SX.eye(3)))


# ---------------------------------------------------------------------------------------------
# The model
# ---------------------------------------------------------------------------------------------

#: The links' and joints' values that follow the generated module's parameters in p, a block of
#: n each ({} the 1-based link or joint, joint 1 the root): the arguments of the generated
#: ``link_body`` and ``joint_load`` (derivation/spatial.py, Link), for links of varying section.
LINK_VALUES = ("link_{}.mass", "link_{}.centre", "link_{}.inertia", "link_{}.polar_inertia", "joint_{}.stiffness",
               "joint_{}.torsional_stiffness", "joint_{}.damping")


#: The rows of SpatialModel.outputs: the tip (s, y, z) in the debris frame (s = -x, the axial
#: distance from the debris centre towards the exit), the gap, its rate and the normal force at
#: the cone's wall, the tug's angular acceleration in its frame, the root joint's moments on
#: link 1 (twist, bend about y, bend about z).
TIP, GAP, GAP_RATE, FORCE, ALPHA, ROOT = slice(0, 3), slice(3, 4), slice(4, 5), slice(5, 6), slice(6, 9), slice(9, 12)
OUTPUT_ROWS = 12


@dataclass(frozen=True)
class SpatialModel:
    """The spatial docking model for n links: its CasADi functions of the state x
    (:class:`SpatialLayout`) and the parameters p (``parameter_names``).

    ``ode`` (x, p, c) -> x' and ``outputs`` (x, p, c) -> :data:`OUTPUT_ROWS` rows, c the
    structural damping's input, empty here (the docking stage is undamped; its Kelvin-Voigt
    joint dampers are parameters); ``contact`` (x, p) -> (gap [m], gap rate [m/s], normal force
    [N]); ``energy`` (x, p) -> (kinetic, elastic, contact) [J]; ``momentum`` (x, p) -> (linear
    [kg m/s], angular about the inertial origin [kg m^2/s]); ``mass_properties`` (x, p) ->
    (total mass [kg], centre of mass [m]), inertial coordinates; ``geometry`` (x, p) -> (the
    probe's points from its root to its tip, 3 x (n + 1) [m], the debris' rotation, body to
    inertial), for pictures."""

    links: int
    layout: SpatialLayout
    parameter_names: tuple[str, ...]
    ode: ca.Function
    outputs: ca.Function
    contact: ca.Function
    energy: ca.Function
    momentum: ca.Function
    mass_properties: ca.Function
    geometry: ca.Function

    n_c = 0  # the ODE's damping input: none

    @property
    def nx(self) -> int:
        return self.layout.size

    def parameter_vector(self, scenario: Scenario, links: LinkProperties | None = None) -> np.ndarray:
        """``p``: the generated module's parameters from a scenario (SI units; the probe's
        torsion, where unset, that of a thin-walled round tube: casadock.params.tube), then the
        links' and joints' values (:data:`LINK_VALUES`) from ``links`` (default: the scenario's
        probe, uniform or profiled, cut into this model's links: casadock.model.links), each
        joint's bending damper D/h, D = ``probe.joint_damping``, as the planar chain's."""
        n = self.links
        links = links or link_properties(scenario, scenario.probe.length, n)
        scalars = [float(spatial_value(scenario, name)) for name in self.parameter_names[:-len(LINK_VALUES) * n]]
        damping = np.full(n, scenario.probe.joint_damping / links.length)
        return np.concatenate([scalars, links.mass, links.centre, links.inertia, links.polar_inertia,
                               links.joint_stiffness, links.torsional_stiffness, damping])

    def contact_rows(self, X, p) -> list:
        """The gap, gap rate and normal force rows of the states X (columns)."""
        return list(self.contact.map(X.size2())(X, p))

    def invariants(self, X, p) -> list:
        """Rows kinetic, elastic and contact energy, linear momentum (3) and angular momentum
        about the origin (3) of the states X (columns)."""
        K = X.size2()
        return [*self.energy.map(K)(X, p), *self.momentum.map(K)(X, p)]


@dataclass(frozen=True)
class _Chain:
    """The tree's kinematics at a state, link by link (index 0 the tug)."""

    rotations: list  # body -> inertial
    origins: list  # inertial position of each frame's origin
    transforms: list  # parent -> child motion transforms, links 1..n
    subspaces: list  # 6x3 motion subspaces, links 1..n
    velocities: list  # spatial velocities in each body's frame
    biases: list  # velocity-product accelerations, links 1..n
    inertias: list  # spatial inertias about each frame's origin


def _chain(fns: dict, x, p, links: list, h, a_root, layout: SpatialLayout) -> _Chain:
    """``links``: each link's (mass, centre, inertia tensor), from its generated ``link_body``."""
    n = layout.links
    tug_mass, tug_inertia = fns["bodies"](p)[:2]  # p: the generated module's parameters
    R_tug, _ = fns["attitude"](x[layout.q_tug], x[layout.omega_tug])
    v0 = ca.vertcat(x[layout.omega_tug], x[layout.v_tug])
    chain = _Chain([R_tug], [x[layout.r_tug]], [], [], [v0], [], [_spatial_inertia(tug_mass, ca.SX.zeros(3), tug_inertia)])
    alpha, alpha_dot = x[layout.alpha], x[layout.alpha_dot]
    for i in range(n):
        a_i, ad_i = alpha[3 * i:3 * i + 3], alpha_dot[3 * i:3 * i + 3]
        R_j, S_j, bias_j = fns["joint"](a_i, ad_i)
        offset = ca.vertcat(a_root if i == 0 else h, 0, 0)
        X = _transform(R_j.T, offset)
        S = ca.vertcat(S_j, ca.SX.zeros(3, 3))
        v_joint = ca.mtimes(S, ad_i)
        v = ca.mtimes(X, chain.velocities[-1]) + v_joint
        chain.origins.append(chain.origins[-1] + ca.mtimes(chain.rotations[-1], offset))
        chain.rotations.append(ca.mtimes(chain.rotations[-1], R_j))
        chain.transforms.append(X)
        chain.subspaces.append(S)
        chain.velocities.append(v)
        chain.biases.append(_cross_motion(v, v_joint) + ca.vertcat(bias_j, 0, 0, 0))
        chain.inertias.append(_spatial_inertia(*links[i]))
    return chain


def articulated(chain: _Chain, forces: list, taus: list) -> tuple:
    """The articulated-body algorithm on the floating tree: the tug's spatial acceleration
    (its frame) and each joint's alpha''. ``forces``: each body's bias force less the external
    forces on it, about its frame's origin in its frame (for a rigid body v x* I v)."""
    n = len(chain.transforms)
    IA, pA = list(chain.inertias), list(forces)
    U, D_inv, u = [None] * n, [None] * n, [None] * n
    for i in reversed(range(n)):
        k = i + 1
        S = chain.subspaces[i]
        U[i] = ca.mtimes(IA[k], S)
        D_inv[i] = ca.inv(ca.mtimes(S.T, U[i]))
        u[i] = taus[i] - ca.mtimes(S.T, pA[k])
        Ia = IA[k] - ca.mtimes([U[i], D_inv[i], U[i].T])
        pa = pA[k] + ca.mtimes(Ia, chain.biases[i]) + ca.mtimes([U[i], D_inv[i], u[i]])
        X = chain.transforms[i]
        IA[k - 1] = IA[k - 1] + ca.mtimes([X.T, Ia, X])
        pA[k - 1] = pA[k - 1] + ca.mtimes(X.T, pa)
    a0 = -ca.solve(IA[0], pA[0])
    acc, alpha_ddot = a0, []
    for i in range(n):
        a_i = ca.mtimes(chain.transforms[i], acc) + chain.biases[i]
        add = ca.mtimes(D_inv[i], u[i] - ca.mtimes(U[i].T, a_i))
        acc = a_i + ca.mtimes(chain.subspaces[i], add)
        alpha_ddot.append(add)
    return a0, ca.vertcat(*alpha_ddot)


@memo(32)
def spatial_model(links: int) -> SpatialModel:
    """The spatial docking model with ``links`` links (SX functions, interpreted)."""
    g = spatial_module()
    fns = {name: getattr(g, name)() for name in g.FUNCTIONS}
    n = links
    names = tuple(name for name, _ in g.PARAMETERS) + tuple(v.format(i + 1) for v in LINK_VALUES for i in range(n))
    layout = SpatialLayout(links)
    x = ca.SX.sym("x", layout.size)
    p = ca.SX.sym("p", len(names))
    h = p[names.index("probe.length")] / n
    per = ca.reshape(p[len(g.PARAMETERS):], n, len(LINK_VALUES))  # a row per link, a column per value
    bodies = [fns["link_body"](per[i, :4].T) for i in range(n)]
    generated = p[:len(g.PARAMETERS)]  # the generated functions' p
    chain = _chain(fns, x, generated, bodies, h, p[names.index("tug.probe_offset")], layout)

    taus, elastic = [], 0
    alpha, alpha_dot = x[layout.alpha], x[layout.alpha_dot]
    for i in range(n):
        moments, potential = fns["joint_load"](alpha[3 * i:3 * i + 3], alpha_dot[3 * i:3 * i + 3], per[i, 4:].T)
        taus.append(moments)
        elastic = elastic + potential

    # The tip and its contact with the debris' nozzle.
    R_n, o_n, v_n = chain.rotations[-1], chain.origins[-1], chain.velocities[-1]
    reach = ca.vertcat(h, 0, 0)
    tip = o_n + ca.mtimes(R_n, reach)
    tip_velocity = ca.mtimes(R_n, v_n[3:] + ca.cross(v_n[:3], reach))
    R_d, q_d_rate = fns["attitude"](x[layout.q_debris], x[layout.omega_debris])
    w_d, v_d = x[layout.omega_debris], x[layout.v_debris]
    tip_d = ca.mtimes(R_d.T, tip - x[layout.r_debris])
    tip_d_rate = ca.mtimes(R_d.T, tip_velocity) - v_d - ca.cross(w_d, tip_d)
    gap, gap_rate, normal_force, force_d, contact_energy = fns["contact"](tip_d, tip_d_rate, generated)
    f_link = ca.mtimes([R_n.T, R_d, force_d])
    tip_force = ca.vertcat(ca.cross(reach, f_link), f_link)

    forces = [_cross_force(v, ca.mtimes(I, v)) for v, I in zip(chain.velocities, chain.inertias)]
    forces[n] = forces[n] - tip_force
    a_tug, alpha_ddot = articulated(chain, forces, taus)

    tug_mass, _, m_d, I_d = fns["bodies"](generated)
    torque_d = ca.cross(tip_d, -force_d)
    w_d_dot = ca.solve(I_d, torque_d - ca.cross(w_d, ca.mtimes(I_d, w_d)))
    v_d_dot = -force_d / m_d - ca.cross(w_d, v_d)

    R_t, q_t_rate = fns["attitude"](x[layout.q_tug], x[layout.omega_tug])
    xdot = ca.vertcat(
        ca.mtimes(R_t, x[layout.v_tug]), q_t_rate, alpha_dot,
        ca.mtimes(R_d, v_d), q_d_rate,
        a_tug, alpha_ddot, w_d_dot, v_d_dot,
    )

    kinetic = sum(ca.mtimes([v.T, I, v]) / 2 for v, I in zip(chain.velocities, chain.inertias))
    kinetic = kinetic + (m_d * ca.dot(v_d, v_d) + ca.mtimes([w_d.T, I_d, w_d])) / 2
    linear, angular = 0, 0
    for R, o, v, I in zip(chain.rotations, chain.origins, chain.velocities, chain.inertias):
        h_body = ca.mtimes(I, v)  # (angular about the frame's origin; linear), body frame
        l_world = ca.mtimes(R, h_body[3:])
        linear = linear + l_world
        angular = angular + ca.mtimes(R, h_body[:3]) + ca.cross(o, l_world)
    l_d = ca.mtimes(R_d, m_d * v_d)
    linear = linear + l_d
    angular = angular + ca.mtimes([R_d, I_d, w_d]) + ca.cross(x[layout.r_debris], l_d)

    moment = tug_mass * chain.origins[0] + m_d * x[layout.r_debris]  # sum of m r over the bodies
    mass = tug_mass + m_d
    for R, o, (link_mass, link_centre, _) in zip(chain.rotations[1:], chain.origins[1:], bodies):
        moment = moment + link_mass * (o + ca.mtimes(R, link_centre))
        mass = mass + link_mass
    centre = moment / mass

    c = ca.SX.sym("c", 0)
    rows = ca.vertcat(-tip_d[0], tip_d[1:], gap, gap_rate, normal_force, a_tug[:3], taus[0])
    assert rows.size1() == OUTPUT_ROWS
    xs, ps, xpc = ["x", "p"], [x, p], [x, p, c]
    return SpatialModel(
        links=n,
        layout=layout,
        parameter_names=names,
        ode=ca.Function("spatial_ode", xpc, [ca.cse(xdot)], ["x", "p", "c"], ["xdot"]),
        outputs=ca.Function("spatial_outputs", xpc, [ca.cse(rows)], ["x", "p", "c"], ["rows"]),
        contact=ca.Function("spatial_contact", ps, [gap, gap_rate, normal_force], xs, ["gap", "gap_rate", "normal_force"]),
        energy=ca.Function("spatial_energy", ps, [kinetic, elastic, contact_energy], xs,
                           ["kinetic", "elastic", "contact"]),
        momentum=ca.Function("spatial_momentum", ps, [linear, angular], xs, ["linear", "angular"]),
        mass_properties=ca.Function("spatial_mass_properties", ps, [mass, centre], xs, ["mass", "centre"]),
        geometry=ca.Function("spatial_geometry", ps, [ca.horzcat(*chain.origins[1:], tip), R_d], xs,
                             ["probe", "debris_rotation"]),
    )
