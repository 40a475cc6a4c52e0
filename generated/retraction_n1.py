# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 1 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: ba42667c637fdb8fd00ba41e234650632a15bccd3e0feee6fc2d0a6ad6f6b155
"""
Tug + 1-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 1
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'ba42667c637fdb8fd00ba41e234650632a15bccd3e0feee6fc2d0a6ad6f6b155'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = a_root*m_debris
    w3 = w2 + a_root*length*mu + a_root*mu*w0
    w4 = -w3*ca.sin(theta_tug)
    w5 = length**2
    w6 = d_throat*m_debris + length*m_debris + (1/2)*mu*w5
    w7 = ca.sin(phi_1)
    w8 = -w6*w7
    w9 = ca.cos(phi_1)
    w10 = (m_debris + (1/2)*length*mu)*w9
    w11 = w3*ca.cos(theta_tug)
    w12 = w6*w9
    w13 = -(-m_debris - (1/2)*length*mu)*w7
    w14 = a_root**2
    w15 = phi_1 - theta_tug
    w16 = (a_root*d_throat*m_debris + a_root*length*m_debris + (1/2)*a_root*mu*w5)*ca.cos(w15)
    w17 = (w2 + (1/2)*a_root*length*mu)*ca.sin(w15)
    out_M = ca.SX(ca.Sparsity.triplet(5, 5, [0, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 0, 1, 2, 4], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4]), ca.vertcat(
        w1,
        w4,
        w8,
        w10,
        w1,
        w11,
        w12,
        w13,
        w4,
        w11,
        J_tug + m_debris*w14 + length*mu*w14 + mu*w14*w0,
        w16,
        w17,
        w8,
        w12,
        w16,
        J_debris + m_debris*(d_throat**2) + m_debris*w5 + (1/3)*mu*(length**3) + 2*d_throat*length*m_debris,
        w10,
        w13,
        w17,
        m_debris + (1/4)*length*mu,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 2*length_dot*m_debris*phi_1_dot + (3/2)*length*length_dot*mu*phi_1_dot
    w1 = ca.sin(phi_1)
    w2 = theta_tug_dot**2
    w3 = -a_root*m_debris*w2
    w4 = l_probe - length
    w5 = ca.cos(theta_tug)
    w6 = length_dot**2
    w7 = phi_1_dot**2
    w8 = length**2
    w9 = ca.cos(phi_1)
    w10 = ca.sin(theta_tug)
    w11 = d_throat*m_debris*w7
    w12 = length*m_debris*w7
    w13 = phi_1 - theta_tug
    w14 = ca.cos(w13)
    w15 = ca.sin(w13)
    w16 = 1/length
    w17 = phi_1_dot - theta_tug_dot
    w18 = x_tug_dot**2
    w19 = y_tug_dot**2
    w20 = (a_root**2)*w2
    w21 = -2*a_root*theta_tug_dot*x_tug_dot*w10
    w22 = 2*a_root*theta_tug_dot*y_tug_dot*w5
    out_F = ca.SX(ca.Sparsity.triplet(5, 1, [0, 1, 2, 3, 4], [0, 0, 0, 0, 0]), ca.vertcat(
        w0*w1 - (w3 - a_root*length*mu*w2 - a_root*mu*w2*w4)*w5 - ((1/2)*mu*w6 - d_throat*m_debris*w7 - length*m_debris*w7 - (1/2)*mu*w8*w7)*w9,
        (a_root*m_debris*w2 + a_root*length*mu*w2 + a_root*mu*w2*w4)*w10 + (-(1/2)*mu*w6 + w11 + w12 + (1/2)*mu*w8*w7)*w1 - w0*w9,
        -(2*a_root*length_dot*m_debris*phi_1_dot + (3/2)*a_root*length*length_dot*mu*phi_1_dot)*w14 - ((1/2)*a_root*mu*w6 - a_root*d_throat*m_debris*w7 - a_root*length*m_debris*w7 - (1/2)*a_root*mu*w8*w7)*w15 + D_bend*w16*w17 + EJ*w16*w13,
        -(a_root*d_throat*m_debris*w2 + a_root*length*m_debris*w2 + (1/2)*a_root*mu*w8*w2)*w15 - D_bend*w16*w17 - EJ*w16*w13 - length_dot*mu*phi_1_dot*w8 - 2*d_throat*length_dot*m_debris*phi_1_dot - 2*length*length_dot*m_debris*phi_1_dot + (1/2)*length*length_dot*mu*x_tug_dot*w1 - (1/2)*length*length_dot*mu*y_tug_dot*w9 - (1/2)*a_root*length*length_dot*mu*theta_tug_dot*w14,
        (1/2)*mu*(w18 + w19 + (1/4)*w6 + w20 + (length_dot*x_tug_dot + length*phi_1_dot*y_tug_dot)*w9 - (-length_dot*y_tug_dot + length*phi_1_dot*x_tug_dot)*w1 + (1/4)*w8*w7 + a_root*length_dot*theta_tug_dot*w15 + w21 + w22 + a_root*length*phi_1_dot*theta_tug_dot*w14) - (w3 - (1/2)*a_root*length*mu*w2)*w14 - (1/2)*mu*(w18 + w19 + w20 + w21 + w22) - (1/4)*mu*w6 + w11 + w12 + (1/2)*EJ*(w13**2)/length**2 + (3/8)*mu*w8*w7 - (1/2)*length_dot*mu*x_tug_dot*w9 - (1/2)*length_dot*mu*y_tug_dot*w1 - (1/2)*a_root*length_dot*mu*theta_tug_dot*w15,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = length**2
    w1 = a_root**2
    w2 = l_probe - length
    w3 = m_debris + m_tug + length*mu + mu*w2
    w4 = a_root*m_debris
    w5 = phi_1 - theta_tug
    w6 = ca.cos(phi_1)
    w7 = d_throat*m_debris + length*m_debris + (1/2)*mu*w0
    w8 = w4 + a_root*length*mu + a_root*mu*w2
    w9 = ca.sin(phi_1)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(m_debris + (1/4)*length*mu) + (1/2)*(phi_1_dot**2)*(J_debris + m_debris*(d_throat**2) + m_debris*w0 + (1/3)*mu*(length**3) + 2*d_throat*length*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w1 + length*mu*w1 + mu*w1*w2) + (1/2)*(x_tug_dot**2)*w3 + (1/2)*(y_tug_dot**2)*w3 + length_dot*theta_tug_dot*(w4 + (1/2)*a_root*length*mu)*ca.sin(w5) + length_dot*x_tug_dot*(m_debris + (1/2)*length*mu)*w6 + phi_1_dot*theta_tug_dot*(a_root*d_throat*m_debris + a_root*length*m_debris + (1/2)*a_root*mu*w0)*ca.cos(w5) + phi_1_dot*y_tug_dot*w7*w6 + theta_tug_dot*y_tug_dot*w8*ca.cos(theta_tug) - length_dot*y_tug_dot*(-m_debris - (1/2)*length*mu)*w9 - phi_1_dot*x_tug_dot*w7*w9 - theta_tug_dot*x_tug_dot*w8*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*EJ*(w5**2)/length,
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(phi_1)
    w1 = l_probe - length
    w2 = a_root*m_debris*theta_tug_dot + a_root*length*mu*theta_tug_dot + a_root*mu*theta_tug_dot*w1
    w3 = ca.sin(theta_tug)
    w4 = length**2
    w5 = d_throat*m_debris*phi_1_dot + length*m_debris*phi_1_dot + (1/2)*mu*phi_1_dot*w4
    w6 = ca.sin(phi_1)
    w7 = ca.cos(theta_tug)
    w8 = phi_1 - theta_tug
    w9 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot + (length_dot*m_debris + (1/2)*length*length_dot*mu)*w0 - w2*w3 - w5*w6 + length*mu*x_tug_dot + mu*x_tug_dot*w1,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w2*w7 + w5*w0 - (-length_dot*m_debris - (1/2)*length*length_dot*mu)*w6 + length*mu*y_tug_dot + mu*y_tug_dot*w1,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_1_dot + J_tug*theta_tug_dot + (a_root*length_dot*m_debris + (1/2)*a_root*length*length_dot*mu)*ca.sin(w8) + (a_root*m_debris*y_tug_dot + a_root*length*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*mu*y_tug_dot*w1 + a_root*length*mu*theta_tug_dot*x_tug + a_root*mu*theta_tug_dot*x_tug*w1)*w7 + (a_root*d_throat*m_debris*phi_1_dot + a_root*d_throat*m_debris*theta_tug_dot + a_root*length*m_debris*phi_1_dot + a_root*length*m_debris*theta_tug_dot + (1/2)*a_root*mu*phi_1_dot*w4 + (1/2)*a_root*mu*theta_tug_dot*w4)*ca.cos(w8) + (d_throat*m_debris*y_tug_dot + length*m_debris*y_tug_dot + (1/2)*mu*y_tug_dot*w4 - length_dot*m_debris*y_tug + d_throat*m_debris*phi_1_dot*x_tug + length*m_debris*phi_1_dot*x_tug + (1/2)*mu*phi_1_dot*x_tug*w4 - (1/2)*length*length_dot*mu*y_tug)*w0 - (a_root*m_debris*x_tug_dot + a_root*length*mu*x_tug_dot + a_root*mu*x_tug_dot*w1 - a_root*m_debris*theta_tug_dot*y_tug - a_root*length*mu*theta_tug_dot*y_tug - a_root*mu*theta_tug_dot*y_tug*w1)*w3 - (d_throat*m_debris*x_tug_dot + length*m_debris*x_tug_dot + (1/2)*mu*x_tug_dot*w4 - length_dot*m_debris*x_tug - d_throat*m_debris*phi_1_dot*y_tug - length*m_debris*phi_1_dot*y_tug - (1/2)*length*length_dot*mu*x_tug - (1/2)*mu*phi_1_dot*y_tug*w4)*w6 + m_debris*phi_1_dot*(d_throat**2) + m_debris*phi_1_dot*w4 + m_debris*theta_tug_dot*w9 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + (1/3)*mu*phi_1_dot*(length**3) + length*mu*theta_tug_dot*w9 + length*mu*x_tug*y_tug_dot + mu*theta_tug_dot*w9*w1 + mu*x_tug*y_tug_dot*w1 - length*mu*x_tug_dot*y_tug - mu*x_tug_dot*y_tug*w1 + 2*d_throat*length*m_debris*phi_1_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = 1/w1
    w3 = ca.cos(theta_tug)
    w4 = length**2
    w5 = ca.cos(phi_1)
    w6 = ca.sin(theta_tug)
    w7 = ca.sin(phi_1)
    w8 = a_root**2
    w9 = x_tug**2
    w10 = y_tug**2
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + (a_root*m_debris + a_root*length*mu + a_root*mu*w0)*w3 + (d_throat*m_debris + length*m_debris + (1/2)*mu*w4)*w5 + length*mu*x_tug + mu*x_tug*w0),
        w2*(m_debris*y_tug + m_tug*y_tug - (-a_root*m_debris - a_root*length*mu - a_root*mu*w0)*w6 - (-d_throat*m_debris - length*m_debris - (1/2)*mu*w4)*w7 + length*mu*y_tug + mu*y_tug*w0),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w8 + m_debris*(d_throat**2) + m_debris*w4 + m_debris*w9 + m_debris*w10 + m_tug*w9 + m_tug*w10 + (a_root*mu*w4 + 2*a_root*d_throat*m_debris + 2*a_root*length*m_debris)*ca.cos(phi_1 - theta_tug) + (mu*x_tug*w4 + 2*d_throat*m_debris*x_tug + 2*length*m_debris*x_tug)*w5 + (2*a_root*m_debris*x_tug + 2*a_root*length*mu*x_tug + 2*a_root*mu*x_tug*w0)*w3 - (-mu*y_tug*w4 - 2*d_throat*m_debris*y_tug - 2*length*m_debris*y_tug)*w7 - (-2*a_root*m_debris*y_tug - 2*a_root*length*mu*y_tug - 2*a_root*mu*y_tug*w0)*w6 + (1/3)*mu*(length**3) + length*mu*w8 + length*mu*w9 + length*mu*w10 + mu*w8*w0 + mu*w9*w0 + mu*w10*w0 + 2*d_throat*length*m_debris,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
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
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/length
    out_moments = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        -D_bend*w0*(phi_1_dot - theta_tug_dot) - EJ*w0*(phi_1 - theta_tug),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.sin(theta_tug)
    w3 = ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/2)*length*w1,
        y_tug + a_root*w2 + (1/2)*length*w3,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot + (1/2)*length_dot*w1 - a_root*theta_tug_dot*w2 - (1/2)*length*phi_1_dot*w3,
        y_tug_dot + (1/2)*length_dot*w3 + a_root*theta_tug_dot*w0 + (1/2)*length*phi_1_dot*w1,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
