# Generated code: do not edit by hand.
# Derivation: derivation/spatial.py
# Regenerate: casadock regenerate
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 8ee793841ca4fbd8c98369a3c7a430cf3c281064b62fd848697b6e69a8ef756e
"""
The spatial docking model's pieces (see derivation/spatial.py), independent of the number of
links: casadock.model.spatial assembles them into the articulated-body algorithm.

Each builder returns a casadi.Function with named inputs and outputs.
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
"""

import casadi as ca

CONFIGURATION = 'spatial_docking'
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('tug.axial_inertia', 'kg m^2'), ('probe.torsional_stiffness', 'N m^2'), ('probe.polar_inertia_per_length', 'kg m'), ('debris.axial_inertia', 'kg m^2'))
INPUTS_SHA256 = '8ee793841ca4fbd8c98369a3c7a430cf3c281064b62fd848697b6e69a8ef756e'
FUNCTIONS = ('joint', 'attitude', 'link_body', 'bodies', 'joint_load', 'contact', 'nozzle_wall')


def joint():
    """
    A probe joint R = R_z(alpha_z) R_y(alpha_y) R_x(alpha_x): the outer link's frame in
    the inner one [1]; S, the relative angular velocity in the outer frame per unit
    alpha' [1]; bias = (dS/dt) alpha' [rad/s^2].
    """
    alpha = ca.SX.sym("alpha", 3)
    alpha_x, alpha_y, alpha_z = ca.vertsplit(alpha)
    alpha_dot = ca.SX.sym("alpha_dot", 3)
    alpha_dot_x, alpha_dot_y, alpha_dot_z = ca.vertsplit(alpha_dot)
    w0 = ca.cos(alpha_y)
    w1 = ca.cos(alpha_z)
    w2 = ca.sin(alpha_z)
    w3 = ca.sin(alpha_y)
    w4 = -w3
    w5 = ca.cos(alpha_x)
    w6 = ca.sin(alpha_x)
    w7 = w0*w6
    w8 = w5*w0
    out_rotation = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2, 0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1, 2, 2, 2]), ca.vertcat(
        w0*w1,
        w0*w2,
        w4,
        -w5*w2 + w1*w6*w3,
        w5*w1 + w6*w3*w2,
        w7,
        w6*w2 + w5*w1*w3,
        -w1*w6 + w5*w3*w2,
        w8,
    ))
    out_rate_map = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2, 0, 1, 2], [0, 1, 1, 2, 2, 2]), ca.vertcat(
        1,
        w5,
        -w6,
        w4,
        w7,
        w8,
    ))
    out_bias = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -alpha_dot_y*alpha_dot_z*w0,
        -alpha_dot_x*alpha_dot_y*w6 + alpha_dot_x*alpha_dot_z*w5*w0 - alpha_dot_y*alpha_dot_z*w6*w3,
        -alpha_dot_x*alpha_dot_y*w5 - alpha_dot_x*alpha_dot_z*w0*w6 - alpha_dot_y*alpha_dot_z*w5*w3,
    ))
    return ca.Function("joint", [alpha, alpha_dot], [out_rotation, out_rate_map, out_bias], ["alpha", "alpha_dot"], ["rotation", "rate_map", "bias"])


def attitude():
    """
    A free body's rotation body -> inertial from its quaternion (normalised) [1],
    and the quaternion's rate q' = q (x) (0, omega) / 2 [1/s].
    """
    quaternion = ca.SX.sym("quaternion", 4)
    q_w, q_x, q_y, q_z = ca.vertsplit(quaternion)
    omega = ca.SX.sym("omega", 3)
    omega_x, omega_y, omega_z = ca.vertsplit(omega)
    w0 = q_x**2
    w1 = q_y**2
    w2 = q_z**2
    w3 = 1/(q_w**2 + w0 + w1 + w2)
    w4 = -2*w1
    w5 = -2*w2
    w6 = 2*q_x*q_y
    w7 = 2*q_x*q_z
    w8 = -2*w0
    w9 = 2*q_y*q_z
    out_rotation = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2, 0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1, 2, 2, 2]), ca.vertcat(
        1 + w3*(w4 + w5),
        w3*(2*q_w*q_z + w6),
        w3*(-2*q_w*q_y + w7),
        w3*(-2*q_w*q_z + w6),
        1 + w3*(w8 + w5),
        w3*(2*q_w*q_x + w9),
        w3*(2*q_w*q_y + w7),
        w3*(-2*q_w*q_x + w9),
        1 + w3*(w8 + w4),
    ))
    out_rate = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        -(1/2)*omega_x*q_x - (1/2)*omega_y*q_y - (1/2)*omega_z*q_z,
        (1/2)*omega_x*q_w + (1/2)*omega_z*q_y - (1/2)*omega_y*q_z,
        (1/2)*omega_x*q_z + (1/2)*omega_y*q_w - (1/2)*omega_z*q_x,
        (1/2)*omega_y*q_x + (1/2)*omega_z*q_w - (1/2)*omega_x*q_y,
    ))
    return ca.Function("attitude", [quaternion, omega], [out_rotation, out_rate], ["quaternion", "omega"], ["rotation", "rate"])


def link_body():
    """
    A probe link's mass [kg], centre in its frame [m] and inertia tensor about
    the centre [kg m^2], from its own values.
    """
    link = ca.SX.sym("link", 4)
    m_link, c_link, J_link, Jp_link = ca.vertsplit(link)
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        m_link,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(3, 1, [0], [0]), ca.vertcat(
        c_link,
    ))
    out_inertia = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2], [0, 1, 2]), ca.vertcat(
        Jp_link,
        J_link,
        J_link,
    ))
    return ca.Function("link_body", [link], [out_mass, out_centre, out_inertia], ["link"], ["mass", "centre", "inertia"])


def bodies():
    """
    Mass [kg] and inertia tensor about the centre [kg m^2] of the tug and the
    debris.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
    """
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    out_tug_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        m_tug,
    ))
    out_tug_inertia = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2], [0, 1, 2]), ca.vertcat(
        J_tug_axial,
        J_tug,
        J_tug,
    ))
    out_debris_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        m_debris,
    ))
    out_debris_inertia = ca.SX(ca.Sparsity.triplet(3, 3, [0, 1, 2], [0, 1, 2]), ca.vertcat(
        J_debris_axial,
        J_debris,
        J_debris,
    ))
    return ca.Function("bodies", [p], [out_tug_mass, out_tug_inertia, out_debris_mass, out_debris_inertia], ["p"], ["tug_mass", "tug_inertia", "debris_mass", "debris_inertia"])


def joint_load():
    """
    A joint's spring and damper moments on the outer link, conjugate to alpha
    [N m], and the springs' potential [J], from the joint's own values.
    """
    alpha = ca.SX.sym("alpha", 3)
    alpha_x, alpha_y, alpha_z = ca.vertsplit(alpha)
    alpha_dot = ca.SX.sym("alpha_dot", 3)
    alpha_dot_x, alpha_dot_y, alpha_dot_z = ca.vertsplit(alpha_dot)
    joint = ca.SX.sym("joint", 3)
    k_bend, k_twist, d_bend = ca.vertsplit(joint)
    out_moments = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -alpha_x*k_twist,
        -alpha_dot_y*d_bend - alpha_y*k_bend,
        -alpha_dot_z*d_bend - alpha_z*k_bend,
    ))
    out_potential = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_bend*(alpha_y**2 + alpha_z**2) + (1/2)*k_twist*(alpha_x**2),
    ))
    return ca.Function("joint_load", [alpha, alpha_dot, joint], [out_moments, out_potential], ["alpha", "alpha_dot", "joint"], ["moments", "potential"])


def contact():
    """
    The nozzle wall on the tip, debris frame: gap along the wall's normal [m]
    (negative when penetrating), its rate [m/s], the normal force [N], the force on
    the tip [N] and the penalty energy [J].
    """
    tip = ca.SX.sym("tip", 3)
    tip_x, tip_y, tip_z = ca.vertsplit(tip)
    tip_dot = ca.SX.sym("tip_dot", 3)
    tip_dot_x, tip_dot_y, tip_dot_z = ca.vertsplit(tip_dot)
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    w0 = R_exit - R_throat
    w1 = -d_throat
    w2 = d_exit + w1
    w3 = 1/ca.sqrt(w0**2 + w2**2)
    w4 = 1/1000000000000000000 + tip_y**2 + tip_z**2
    w5 = -tip_x
    w6 = R_throat - (ca.sqrt(w4)) + w0*(w1 + w5)/w2
    w7 = -r_tip + w3*w2*w6
    w8 = 1/ca.sqrt(w4)
    w9 = -tip_dot_x*w3*w0 - tip_dot_y*tip_y*w3*w8*w2 - tip_dot_z*tip_z*w3*w8*w2
    w10 = ca.logic_and(ca.logic_and((d_exit >= w5), (d_throat <= w5)), (r_tip - w3*w2*w6 > 0))
    w11 = ca.if_else(w10, ca.fmax(0, -c_N*w7 - k_N*w9), 0)
    w12 = tip_dot_x + w3*w0*w9
    w13 = tip_dot_y + tip_y*w3*w8*w2*w9
    w14 = tip_dot_z + tip_z*w3*w8*w2*w9
    w15 = 1/1000000000000000000000000 + w12**2 + w13**2 + w14**2
    w16 = 1/ca.sqrt(w15)
    w17 = ca.tanh((ca.sqrt(w15))/v_slip)
    out_gap = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w7,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w9,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w11,
    ))
    out_force = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -w3*w0*w11 - mu_f*w16*w12*w11*w17,
        -mu_f*w16*w13*w11*w17 - tip_y*w3*w8*w2*w11,
        -mu_f*w16*w14*w11*w17 - tip_z*w3*w8*w2*w11,
    ))
    out_energy = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else(w10, (1/2)*c_N*(w7**2), 0),
    ))
    return ca.Function("contact", [tip, tip_dot, p], [out_gap, out_gap_rate, out_normal_force, out_force, out_energy], ["tip", "tip_dot", "p"], ["gap", "gap_rate", "normal_force", "force", "energy"])


def nozzle_wall():
    """
    The cone's radius R(s) [m] and the largest radius of the tip's centre clear
    of the wall, R(s) - r_tip / cos(alpha) [m].
    """
    s = ca.SX.sym("s", 1)
    s_axial = s[0]
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    w0 = -d_throat
    w1 = d_exit + w0
    w2 = 1/w1
    w3 = R_exit - R_throat
    w4 = w2*w3*(s_axial + w0)
    out_radius = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        R_throat + w4,
    ))
    out_tip_bound = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        R_throat + w4 - r_tip*w2*(ca.sqrt(w3**2 + w1**2)),
    ))
    return ca.Function("nozzle_wall", [s, p], [out_radius, out_tip_bound], ["s", "p"], ["radius", "tip_bound"])
