# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 1 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: f682b29892bd88bf483fb6eaa580ee1ab344863c69ee8e71bbfc27d1a5d48998
"""
Tug + 1-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 1
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'f682b29892bd88bf483fb6eaa580ee1ab344863c69ee8e71bbfc27d1a5d48998'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = ca.sin(theta_tug)
    w3 = a_root*m_debris
    w4 = a_root*w0
    w5 = -w2*w3 - w2*w4
    w6 = ca.sin(phi_1)
    w7 = (l_probe)**2
    w8 = mu*w7/2
    w9 = m_debris*(-d_throat*w6 - l_probe*w6) - w6*w8
    w10 = ca.cos(theta_tug)
    w11 = w10*w3 + w10*w4
    w12 = ca.cos(phi_1)
    w13 = m_debris*(d_throat*w12 + l_probe*w12) + w12*w8
    w14 = (a_root)**2
    w15 = a_root*ca.cos(phi_1 - theta_tug)
    w16 = m_debris*(d_throat*w15 + l_probe*w15) + w15*w8
    out_M = ca.SX(ca.Sparsity.triplet(4, 4, [0, 2, 3, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w1,
        w5,
        w9,
        w1,
        w11,
        w13,
        w5,
        w11,
        J_tug + m_debris*w14 + w0*w14,
        w16,
        w9,
        w13,
        w16,
        J_debris + (l_probe)**3*mu/3 + m_debris*((d_throat)**2 + 2*d_throat*l_probe + w7),
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*(theta_tug_dot)**2
    w1 = w0*ca.cos(theta_tug)
    w2 = (phi_1_dot)**2
    w3 = w2*ca.cos(phi_1)
    w4 = l_probe*w3
    w5 = l_probe*mu
    w6 = w0*ca.sin(theta_tug)
    w7 = w2*ca.sin(phi_1)
    w8 = l_probe*w7
    w9 = 2*phi_1_dot - 2*theta_tug_dot
    w10 = 1/(2*l_probe)
    w11 = D_bend*w10
    w12 = 2*phi_1 - 2*theta_tug
    w13 = EJ*w10
    w14 = (l_probe)**2
    w15 = ca.sin(phi_1 - theta_tug)
    w16 = d_throat*w15
    w17 = a_root*w2
    w18 = l_probe*w15
    out_F = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        -m_debris*(-d_throat*w3 - w1 - w4) - w5*(-w1 - w4/2),
        -m_debris*(-d_throat*w7 - w6 - w8) - w5*(-w6 - w8/2),
        a_root*mu*w14*w15*w2/2 - m_debris*(-w16*w17 - w17*w18) + w11*w9 + w12*w13,
        -m_debris*(w0*w16 + w0*w18) - mu*w0*w14*w15/2 - w11*w9 - w12*w13,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (phi_1_dot)**2
    w1 = (theta_tug_dot)**2
    w2 = (x_tug_dot)**2 + (y_tug_dot)**2
    w3 = (l_probe)**2*w0
    w4 = l_probe*phi_1_dot
    w5 = y_tug_dot*ca.cos(phi_1)
    w6 = w4*w5
    w7 = x_tug_dot*ca.sin(phi_1)
    w8 = w4*w7
    w9 = phi_1 - theta_tug
    w10 = ca.cos(w9)
    w11 = a_root*theta_tug_dot
    w12 = w10*w11
    w13 = 2*w11
    w14 = (a_root)**2*w1 - w13*x_tug_dot*ca.sin(theta_tug) + w13*y_tug_dot*ca.cos(theta_tug) + w2
    w15 = 2*d_throat
    w16 = phi_1_dot*w15
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*w0/2 + J_tug*w1/2 + (l_probe)**3*mu*w0/24 + l_probe*mu*(w12*w4 + w14 + w3/4 + w6 - w8)/2 + m_debris*((d_throat)**2*w0 + l_probe*w0*w15 + w10*w13*w4 + w12*w16 + w14 + w16*w5 - w16*w7 + w3 + 2*w6 - 2*w8)/2 + m_tug*w2/2,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        EJ*(w9)**2/(2*l_probe),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.sin(theta_tug)
    w1 = m_debris*theta_tug_dot
    w2 = ca.sin(phi_1)
    w3 = m_debris*phi_1_dot
    w4 = w2*w3
    w5 = l_probe*mu
    w6 = theta_tug_dot*w0
    w7 = (l_probe)**2*phi_1_dot
    w8 = mu*w7/2
    w9 = a_root*ca.cos(theta_tug)
    w10 = ca.cos(phi_1)
    w11 = w10*w3
    w12 = theta_tug_dot*w9
    w13 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w14 = w10*y_tug_dot
    w15 = l_probe*w14
    w16 = w2*x_tug_dot
    w17 = l_probe*w16
    w18 = a_root*ca.cos(phi_1 - theta_tug)
    w19 = l_probe*phi_1_dot
    w20 = w18*w19
    w21 = theta_tug_dot*w18
    w22 = l_probe*w21
    w23 = w10*x_tug
    w24 = w19*w23
    w25 = w2*y_tug
    w26 = w19*w25
    w27 = (a_root)**2*theta_tug_dot - w0*x_tug_dot + w12*x_tug + w13 + w6*y_tug + w9*y_tug_dot
    w28 = d_throat*phi_1_dot
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -d_throat*w4 + l_probe*mu*x_tug_dot - l_probe*w4 + m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w2*w8 - w5*w6,
        d_throat*w11 + l_probe*w11 + m_debris*y_tug_dot + m_tug*y_tug_dot + w1*w9 + w10*w8 + w12*w5 + w5*y_tug_dot,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_1_dot + J_tug*theta_tug_dot + (l_probe)**3*mu*phi_1_dot/12 + m_debris*((d_throat)**2*phi_1_dot + d_throat*w14 - d_throat*w16 + d_throat*w21 + 2*l_probe*w28 + w15 - w17 + w18*w28 + w20 + w22 + w23*w28 + w24 + w25*w28 + w26 + w27 + w7) + m_tug*w13 + w5*(w15/2 - w17/2 + w20/2 + w22/2 + w24/2 + w26/2 + w27 + w7/4),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*m_debris
    w5 = ca.cos(phi_1)
    w6 = m_debris*w5
    w7 = a_root*w0
    w8 = (l_probe)**2
    w9 = mu*w8/2
    w10 = ca.sin(theta_tug)
    w11 = ca.sin(phi_1)
    w12 = m_debris*w11
    w13 = (x_tug)**2 + (y_tug)**2
    w14 = a_root*ca.cos(phi_1 - theta_tug)
    w15 = l_probe*w14
    w16 = w5*x_tug
    w17 = l_probe*w16
    w18 = w11*y_tug
    w19 = l_probe*w18
    w20 = 2*a_root
    w21 = (a_root)**2 + w10*w20*y_tug + w13 + w20*w3*x_tug
    w22 = 2*d_throat
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(d_throat*w6 + l_probe*w6 + m_debris*x_tug + m_tug*x_tug + w0*x_tug + w3*w4 + w3*w7 + w5*w9),
        w2*(d_throat*w12 + l_probe*w12 + m_debris*y_tug + m_tug*y_tug + w0*y_tug + w10*w4 + w10*w7 + w11*w9),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/12 + m_debris*((d_throat)**2 + l_probe*w22 + w14*w22 + 2*w15 + w16*w22 + 2*w17 + w18*w22 + 2*w19 + w21 + w8) + m_tug*w13 + w0*(w15 + w17 + w19 + w21 + w8/4),
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0], [0]), ca.vertcat(
        d_throat,
    ))
    out_velocity = ca.SX(2, 1)
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/(l_probe)**1)
    out_moments = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        -D_bend*w0*(phi_1_dot - theta_tug_dot) - EJ*w0*(phi_1 - theta_tug),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 4)
    x_tug, y_tug, theta_tug, phi_1 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 4)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.cos(theta_tug)
    w1 = l_probe/2
    w2 = w1*ca.cos(phi_1)
    w3 = a_root*ca.sin(theta_tug)
    w4 = w1*ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w0 + w2 + x_tug,
        w3 + w4 + y_tug,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w4 - theta_tug_dot*w3 + x_tug_dot,
        phi_1_dot*w2 + theta_tug_dot*w0 + y_tug_dot,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
