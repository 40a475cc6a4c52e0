# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 2 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 6e4a6f378111fb6e546107bda1e5a983cf65051bf5be9707bea134f1ea288b4f
"""
Tug + 2-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 2
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '6e4a6f378111fb6e546107bda1e5a983cf65051bf5be9707bea134f1ea288b4f'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = a_root*m_debris + a_root*l_probe*mu
    w2 = -w1*ca.sin(theta_tug)
    w3 = (1/2)*l_probe*m_debris
    w4 = l_probe**2
    w5 = w3 + (3/8)*mu*w4
    w6 = -w5*ca.sin(phi_1)
    w7 = d_throat*m_debris + w3 + (1/8)*mu*w4
    w8 = -w7*ca.sin(phi_2)
    w9 = w1*ca.cos(theta_tug)
    w10 = w5*ca.cos(phi_1)
    w11 = w7*ca.cos(phi_2)
    w12 = a_root**2
    w13 = (1/2)*a_root*l_probe*m_debris
    w14 = -theta_tug
    w15 = (w13 + (3/8)*a_root*mu*w4)*ca.cos(phi_1 + w14)
    w16 = (a_root*d_throat*m_debris + w13 + (1/8)*a_root*mu*w4)*ca.cos(phi_2 + w14)
    w17 = (1/4)*m_debris*w4
    w18 = l_probe**3
    w19 = (w17 + (1/16)*mu*w18 + (1/2)*d_throat*l_probe*m_debris)*ca.cos(phi_1 - phi_2)
    out_M = ca.SX(ca.Sparsity.triplet(5, 5, [0, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4]), ca.vertcat(
        w0,
        w2,
        w6,
        w8,
        w0,
        w9,
        w10,
        w11,
        w2,
        w9,
        J_tug + m_debris*w12 + l_probe*mu*w12,
        w15,
        w16,
        w6,
        w10,
        w15,
        w17 + (1/6)*mu*w18,
        w19,
        w8,
        w11,
        w16,
        w19,
        J_debris + m_debris*(d_throat**2) + w17 + (1/24)*mu*w18 + d_throat*l_probe*m_debris,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = theta_tug_dot**2
    w1 = l_probe**2
    w2 = phi_1_dot**2
    w3 = phi_2_dot**2
    w4 = -theta_tug
    w5 = phi_1 + w4
    w6 = ca.sin(w5)
    w7 = ca.sin(phi_2 + w4)
    w8 = 1/l_probe
    w9 = phi_1_dot - theta_tug_dot
    w10 = (1/2)*a_root*l_probe*m_debris*w0
    w11 = l_probe**3
    w12 = ca.sin(phi_1 - phi_2)
    w13 = phi_2_dot - phi_1_dot
    w14 = phi_2 - phi_1
    out_F = ca.SX(ca.Sparsity.triplet(5, 1, [0, 1, 2, 3, 4], [0, 0, 0, 0, 0]), ca.vertcat(
        -(-a_root*m_debris*w0 - a_root*l_probe*mu*w0)*ca.cos(theta_tug) - (-(3/8)*mu*w1*w2 - (1/2)*l_probe*m_debris*w2)*ca.cos(phi_1) - (-d_throat*m_debris*w3 - (1/2)*l_probe*m_debris*w3 - (1/8)*mu*w1*w3)*ca.cos(phi_2),
        (a_root*m_debris*w0 + a_root*l_probe*mu*w0)*ca.sin(theta_tug) + ((1/2)*l_probe*m_debris*w2 + (3/8)*mu*w1*w2)*ca.sin(phi_1) + (d_throat*m_debris*w3 + (1/2)*l_probe*m_debris*w3 + (1/8)*mu*w1*w3)*ca.sin(phi_2),
        -(-(3/8)*a_root*mu*w1*w2 - (1/2)*a_root*l_probe*m_debris*w2)*w6 - (-a_root*d_throat*m_debris*w3 - (1/2)*a_root*l_probe*m_debris*w3 - (1/8)*a_root*mu*w1*w3)*w7 + 2*D_bend*w8*w9 + 2*EJ*w8*w5,
        -(w10 + (3/8)*a_root*mu*w1*w0)*w6 - ((1/4)*m_debris*w1*w3 + (1/16)*mu*w11*w3 + (1/2)*d_throat*l_probe*m_debris*w3)*w12 - 2*D_bend*w8*w9 - 2*EJ*w8*w5 + 2*D_bend*w8*w13 + 2*EJ*w8*w14,
        -(-(1/4)*m_debris*w1*w2 - (1/16)*mu*w11*w2 - (1/2)*d_throat*l_probe*m_debris*w2)*w12 - (a_root*d_throat*m_debris*w0 + w10 + (1/8)*a_root*mu*w1*w0)*w7 - 2*D_bend*w8*w13 - 2*EJ*w8*w14,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = (1/4)*m_debris*w0
    w2 = l_probe**3
    w3 = a_root**2
    w4 = m_debris + m_tug + l_probe*mu
    w5 = (1/2)*a_root*l_probe*m_debris
    w6 = -theta_tug
    w7 = phi_1 + w6
    w8 = (1/2)*l_probe*m_debris
    w9 = w8 + (3/8)*mu*w0
    w10 = d_throat*m_debris + w8 + (1/8)*mu*w0
    w11 = a_root*m_debris + a_root*l_probe*mu
    w12 = 1/l_probe
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(phi_1_dot**2)*(w1 + (1/6)*mu*w2) + (1/2)*(phi_2_dot**2)*(J_debris + m_debris*(d_throat**2) + w1 + (1/24)*mu*w2 + d_throat*l_probe*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w3 + l_probe*mu*w3) + (1/2)*(x_tug_dot**2)*w4 + (1/2)*(y_tug_dot**2)*w4 + phi_1_dot*phi_2_dot*(w1 + (1/16)*mu*w2 + (1/2)*d_throat*l_probe*m_debris)*ca.cos(phi_1 - phi_2) + phi_1_dot*theta_tug_dot*(w5 + (3/8)*a_root*mu*w0)*ca.cos(w7) + phi_1_dot*y_tug_dot*w9*ca.cos(phi_1) + phi_2_dot*theta_tug_dot*(a_root*d_throat*m_debris + w5 + (1/8)*a_root*mu*w0)*ca.cos(phi_2 + w6) + phi_2_dot*y_tug_dot*w10*ca.cos(phi_2) + theta_tug_dot*y_tug_dot*w11*ca.cos(theta_tug) - phi_1_dot*x_tug_dot*w9*ca.sin(phi_1) - phi_2_dot*x_tug_dot*w10*ca.sin(phi_2) - theta_tug_dot*x_tug_dot*w11*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        EJ*w12*(w7**2) + EJ*w12*((phi_2 - phi_1)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*m_debris*theta_tug_dot + a_root*l_probe*mu*theta_tug_dot
    w1 = ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = (1/2)*l_probe*m_debris*phi_1_dot + (3/8)*mu*phi_1_dot*w2
    w4 = ca.sin(phi_1)
    w5 = d_throat*m_debris*phi_2_dot + (1/2)*l_probe*m_debris*phi_2_dot + (1/8)*mu*phi_2_dot*w2
    w6 = ca.sin(phi_2)
    w7 = ca.cos(theta_tug)
    w8 = ca.cos(phi_1)
    w9 = ca.cos(phi_2)
    w10 = (1/2)*l_probe*m_debris*y_tug_dot
    w11 = (1/2)*a_root*l_probe*m_debris*theta_tug_dot
    w12 = -theta_tug
    w13 = (1/4)*m_debris*phi_1_dot*w2
    w14 = (1/4)*m_debris*phi_2_dot*w2
    w15 = l_probe**3
    w16 = (1/2)*l_probe*m_debris*x_tug_dot
    w17 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w3*w4 - w5*w6 + l_probe*mu*x_tug_dot,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w0*w7 + w3*w8 + w5*w9 + l_probe*mu*y_tug_dot,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_2_dot + J_tug*theta_tug_dot + (a_root*m_debris*y_tug_dot + a_root*l_probe*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*l_probe*mu*theta_tug_dot*x_tug)*w7 + (w10 + (3/8)*mu*y_tug_dot*w2 + (1/2)*l_probe*m_debris*phi_1_dot*x_tug + (3/8)*mu*phi_1_dot*x_tug*w2)*w8 + ((1/2)*a_root*l_probe*m_debris*phi_1_dot + w11 + (3/8)*a_root*mu*phi_1_dot*w2 + (3/8)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_1 + w12) + (d_throat*m_debris*y_tug_dot + w10 + (1/8)*mu*y_tug_dot*w2 + d_throat*m_debris*phi_2_dot*x_tug + (1/2)*l_probe*m_debris*phi_2_dot*x_tug + (1/8)*mu*phi_2_dot*x_tug*w2)*w9 + (w13 + w14 + (1/16)*mu*phi_1_dot*w15 + (1/16)*mu*phi_2_dot*w15 + (1/2)*d_throat*l_probe*m_debris*phi_1_dot + (1/2)*d_throat*l_probe*m_debris*phi_2_dot)*ca.cos(phi_1 - phi_2) + (a_root*d_throat*m_debris*phi_2_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/2)*a_root*l_probe*m_debris*phi_2_dot + w11 + (1/8)*a_root*mu*phi_2_dot*w2 + (1/8)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_2 + w12) - (a_root*m_debris*x_tug_dot + a_root*l_probe*mu*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*l_probe*mu*theta_tug_dot*y_tug)*w1 - (w16 + (3/8)*mu*x_tug_dot*w2 - (3/8)*mu*phi_1_dot*y_tug*w2 - (1/2)*l_probe*m_debris*phi_1_dot*y_tug)*w4 - (d_throat*m_debris*x_tug_dot + w16 + (1/8)*mu*x_tug_dot*w2 - d_throat*m_debris*phi_2_dot*y_tug - (1/2)*l_probe*m_debris*phi_2_dot*y_tug - (1/8)*mu*phi_2_dot*y_tug*w2)*w6 + m_debris*phi_2_dot*(d_throat**2) + m_debris*theta_tug_dot*w17 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w13 + w14 + (1/6)*mu*phi_1_dot*w15 + (1/24)*mu*phi_2_dot*w15 + d_throat*l_probe*m_debris*phi_2_dot + l_probe*mu*theta_tug_dot*w17 + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = ca.cos(theta_tug)
    w3 = (1/2)*l_probe*m_debris
    w4 = l_probe**2
    w5 = ca.cos(phi_1)
    w6 = ca.cos(phi_2)
    w7 = ca.sin(theta_tug)
    w8 = -(1/2)*l_probe*m_debris
    w9 = ca.sin(phi_1)
    w10 = ca.sin(phi_2)
    w11 = a_root**2
    w12 = x_tug**2
    w13 = y_tug**2
    w14 = a_root*l_probe*m_debris
    w15 = -theta_tug
    w16 = l_probe*m_debris*x_tug
    w17 = (1/2)*m_debris*w4
    w18 = l_probe**3
    w19 = d_throat*l_probe*m_debris
    w20 = -l_probe*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_tug*x_tug + (a_root*m_debris + a_root*l_probe*mu)*w2 + (w3 + (3/8)*mu*w4)*w5 + (d_throat*m_debris + w3 + (1/8)*mu*w4)*w6 + l_probe*mu*x_tug),
        w1*(m_debris*y_tug + m_tug*y_tug - (-a_root*m_debris - a_root*l_probe*mu)*w7 - (-(3/8)*mu*w4 + w8)*w9 - (-d_throat*m_debris + w8 - (1/8)*mu*w4)*w10 + l_probe*mu*y_tug),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w11 + m_debris*(d_throat**2) + m_debris*w12 + m_debris*w13 + m_tug*w12 + m_tug*w13 + (w14 + (3/4)*a_root*mu*w4)*ca.cos(phi_1 + w15) + (w16 + (3/4)*mu*x_tug*w4)*w5 + (2*a_root*m_debris*x_tug + 2*a_root*l_probe*mu*x_tug)*w2 + (w17 + (1/8)*mu*w18 + w19)*ca.cos(phi_1 - phi_2) + (w14 + 2*a_root*d_throat*m_debris + (1/4)*a_root*mu*w4)*ca.cos(phi_2 + w15) + (w16 + 2*d_throat*m_debris*x_tug + (1/4)*mu*x_tug*w4)*w6 + w17 - (w20 - (3/4)*mu*y_tug*w4)*w9 - (-2*a_root*m_debris*y_tug - 2*a_root*l_probe*mu*y_tug)*w7 - (w20 - 2*d_throat*m_debris*y_tug - (1/4)*mu*y_tug*w4)*w10 + (5/24)*mu*w18 + w19 + l_probe*mu*w11 + l_probe*mu*w12 + l_probe*mu*w13,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    out_moments = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -2*D_bend*w0*(phi_1_dot - theta_tug_dot) - 2*EJ*w0*(phi_1 - theta_tug),
        -2*D_bend*w0*(phi_2_dot - phi_1_dot) - 2*EJ*w0*(phi_2 - phi_1),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.sin(theta_tug)
    w3 = ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/2)*l_probe*w1,
        y_tug + a_root*w2 + (1/2)*l_probe*w3,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot - a_root*theta_tug_dot*w2 - (1/2)*l_probe*phi_1_dot*w3,
        y_tug_dot + a_root*theta_tug_dot*w0 + (1/2)*l_probe*phi_1_dot*w1,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
