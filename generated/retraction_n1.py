# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 1 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 330f69f2ce6a52cbedea1f25ef15bec32ecdbc96a8044cc5818cfadd01fb445a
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
INPUTS_SHA256 = '330f69f2ce6a52cbedea1f25ef15bec32ecdbc96a8044cc5818cfadd01fb445a'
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
    w0 = m_debris + m_tug + l_probe*mu
    w1 = a_root*m_debris + a_root*l_probe*mu
    w2 = -w1*ca.sin(theta_tug)
    w3 = l_probe**2
    w4 = d_throat*m_debris + l_probe*m_debris + (1/2)*mu*w3
    w5 = -w4*ca.sin(phi_1)
    w6 = w1*ca.cos(theta_tug)
    w7 = w4*ca.cos(phi_1)
    w8 = a_root**2
    w9 = (a_root*d_throat*m_debris + a_root*l_probe*m_debris + (1/2)*a_root*mu*w3)*ca.cos(phi_1 - theta_tug)
    out_M = ca.SX(ca.Sparsity.triplet(4, 4, [0, 2, 3, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w0,
        w2,
        w5,
        w0,
        w6,
        w7,
        w2,
        w6,
        J_tug + m_debris*w8 + l_probe*mu*w8,
        w9,
        w5,
        w7,
        w9,
        J_debris + m_debris*(d_throat**2) + m_debris*w3 + (1/3)*mu*(l_probe**3) + 2*d_throat*l_probe*m_debris,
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
    w0 = theta_tug_dot**2
    w1 = phi_1_dot**2
    w2 = l_probe**2
    w3 = phi_1 - theta_tug
    w4 = ca.sin(w3)
    w5 = 1/l_probe
    w6 = phi_1_dot - theta_tug_dot
    out_F = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        -(-a_root*m_debris*w0 - a_root*l_probe*mu*w0)*ca.cos(theta_tug) - (-d_throat*m_debris*w1 - l_probe*m_debris*w1 - (1/2)*mu*w2*w1)*ca.cos(phi_1),
        (a_root*m_debris*w0 + a_root*l_probe*mu*w0)*ca.sin(theta_tug) + (d_throat*m_debris*w1 + l_probe*m_debris*w1 + (1/2)*mu*w2*w1)*ca.sin(phi_1),
        -(-a_root*d_throat*m_debris*w1 - a_root*l_probe*m_debris*w1 - (1/2)*a_root*mu*w2*w1)*w4 + D_bend*w5*w6 + EJ*w5*w3,
        -(a_root*d_throat*m_debris*w0 + a_root*l_probe*m_debris*w0 + (1/2)*a_root*mu*w2*w0)*w4 - D_bend*w5*w6 - EJ*w5*w3,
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
    w0 = l_probe**2
    w1 = a_root**2
    w2 = m_debris + m_tug + l_probe*mu
    w3 = phi_1 - theta_tug
    w4 = d_throat*m_debris + l_probe*m_debris + (1/2)*mu*w0
    w5 = a_root*m_debris + a_root*l_probe*mu
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(phi_1_dot**2)*(J_debris + m_debris*(d_throat**2) + m_debris*w0 + (1/3)*mu*(l_probe**3) + 2*d_throat*l_probe*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w1 + l_probe*mu*w1) + (1/2)*(x_tug_dot**2)*w2 + (1/2)*(y_tug_dot**2)*w2 + phi_1_dot*theta_tug_dot*(a_root*d_throat*m_debris + a_root*l_probe*m_debris + (1/2)*a_root*mu*w0)*ca.cos(w3) + phi_1_dot*y_tug_dot*w4*ca.cos(phi_1) + theta_tug_dot*y_tug_dot*w5*ca.cos(theta_tug) - phi_1_dot*x_tug_dot*w4*ca.sin(phi_1) - theta_tug_dot*x_tug_dot*w5*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*EJ*(w3**2)/l_probe,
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
    w0 = a_root*m_debris*theta_tug_dot + a_root*l_probe*mu*theta_tug_dot
    w1 = ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = d_throat*m_debris*phi_1_dot + l_probe*m_debris*phi_1_dot + (1/2)*mu*phi_1_dot*w2
    w4 = ca.sin(phi_1)
    w5 = ca.cos(theta_tug)
    w6 = ca.cos(phi_1)
    w7 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w3*w4 + l_probe*mu*x_tug_dot,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w0*w5 + w3*w6 + l_probe*mu*y_tug_dot,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_1_dot + J_tug*theta_tug_dot + (a_root*m_debris*y_tug_dot + a_root*l_probe*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*l_probe*mu*theta_tug_dot*x_tug)*w5 + (d_throat*m_debris*y_tug_dot + l_probe*m_debris*y_tug_dot + (1/2)*mu*y_tug_dot*w2 + d_throat*m_debris*phi_1_dot*x_tug + l_probe*m_debris*phi_1_dot*x_tug + (1/2)*mu*phi_1_dot*x_tug*w2)*w6 + (a_root*d_throat*m_debris*phi_1_dot + a_root*d_throat*m_debris*theta_tug_dot + a_root*l_probe*m_debris*phi_1_dot + a_root*l_probe*m_debris*theta_tug_dot + (1/2)*a_root*mu*phi_1_dot*w2 + (1/2)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_1 - theta_tug) - (a_root*m_debris*x_tug_dot + a_root*l_probe*mu*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*l_probe*mu*theta_tug_dot*y_tug)*w1 - (d_throat*m_debris*x_tug_dot + l_probe*m_debris*x_tug_dot + (1/2)*mu*x_tug_dot*w2 - d_throat*m_debris*phi_1_dot*y_tug - l_probe*m_debris*phi_1_dot*y_tug - (1/2)*mu*phi_1_dot*y_tug*w2)*w4 + m_debris*phi_1_dot*(d_throat**2) + m_debris*phi_1_dot*w2 + m_debris*theta_tug_dot*w7 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + (1/3)*mu*phi_1_dot*(l_probe**3) + l_probe*mu*theta_tug_dot*w7 + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug + 2*d_throat*l_probe*m_debris*phi_1_dot,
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
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = ca.cos(theta_tug)
    w3 = l_probe**2
    w4 = ca.cos(phi_1)
    w5 = ca.sin(theta_tug)
    w6 = ca.sin(phi_1)
    w7 = a_root**2
    w8 = x_tug**2
    w9 = y_tug**2
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_tug*x_tug + (a_root*m_debris + a_root*l_probe*mu)*w2 + (d_throat*m_debris + l_probe*m_debris + (1/2)*mu*w3)*w4 + l_probe*mu*x_tug),
        w1*(m_debris*y_tug + m_tug*y_tug - (-a_root*m_debris - a_root*l_probe*mu)*w5 - (-d_throat*m_debris - l_probe*m_debris - (1/2)*mu*w3)*w6 + l_probe*mu*y_tug),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w7 + m_debris*(d_throat**2) + m_debris*w3 + m_debris*w8 + m_debris*w9 + m_tug*w8 + m_tug*w9 + (2*a_root*m_debris*x_tug + 2*a_root*l_probe*mu*x_tug)*w2 + (a_root*mu*w3 + 2*a_root*d_throat*m_debris + 2*a_root*l_probe*m_debris)*ca.cos(phi_1 - theta_tug) + (mu*x_tug*w3 + 2*d_throat*m_debris*x_tug + 2*l_probe*m_debris*x_tug)*w4 - (-2*a_root*m_debris*y_tug - 2*a_root*l_probe*mu*y_tug)*w5 - (-mu*y_tug*w3 - 2*d_throat*m_debris*y_tug - 2*l_probe*m_debris*y_tug)*w6 + (1/3)*mu*(l_probe**3) + l_probe*mu*w7 + l_probe*mu*w8 + l_probe*mu*w9 + 2*d_throat*l_probe*m_debris,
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
    w0 = 1/l_probe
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
