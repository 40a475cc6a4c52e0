# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 3 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 558256d571ea9ee000b9452eff65d3a4cb0343475c093d1dd94c911b7df69ff7
"""
Tug + 3-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '558256d571ea9ee000b9452eff65d3a4cb0343475c093d1dd94c911b7df69ff7'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = a_root*m_debris + a_root*l_probe*mu
    w2 = -w1*ca.sin(theta_tug)
    w3 = (1/3)*l_probe*m_debris
    w4 = l_probe**2
    w5 = w3 + (5/18)*mu*w4
    w6 = -w5*ca.sin(phi_1)
    w7 = w3 + (1/6)*mu*w4
    w8 = -w7*ca.sin(phi_2)
    w9 = d_throat*m_debris + w3 + (1/18)*mu*w4
    w10 = -w9*ca.sin(phi_3)
    w11 = w1*ca.cos(theta_tug)
    w12 = w5*ca.cos(phi_1)
    w13 = w7*ca.cos(phi_2)
    w14 = w9*ca.cos(phi_3)
    w15 = a_root**2
    w16 = (1/3)*a_root*l_probe*m_debris
    w17 = -theta_tug
    w18 = (w16 + (5/18)*a_root*mu*w4)*ca.cos(phi_1 + w17)
    w19 = (w16 + (1/6)*a_root*mu*w4)*ca.cos(phi_2 + w17)
    w20 = (a_root*d_throat*m_debris + w16 + (1/18)*a_root*mu*w4)*ca.cos(phi_3 + w17)
    w21 = (1/9)*m_debris*w4
    w22 = l_probe**3
    w23 = (w21 + (1/18)*mu*w22)*ca.cos(phi_1 - phi_2)
    w24 = w21 + (1/54)*mu*w22 + (1/3)*d_throat*l_probe*m_debris
    w25 = -phi_3
    w26 = w24*ca.cos(phi_1 + w25)
    w27 = w24*ca.cos(phi_2 + w25)
    out_M = ca.SX(ca.Sparsity.triplet(6, 6, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5]), ca.vertcat(
        w0,
        w2,
        w6,
        w8,
        w10,
        w0,
        w11,
        w12,
        w13,
        w14,
        w2,
        w11,
        J_tug + m_debris*w15 + l_probe*mu*w15,
        w18,
        w19,
        w20,
        w6,
        w12,
        w18,
        w21 + (7/81)*mu*w22,
        w23,
        w26,
        w8,
        w13,
        w19,
        w23,
        w21 + (4/81)*mu*w22,
        w27,
        w10,
        w14,
        w20,
        w26,
        w27,
        J_debris + m_debris*(d_throat**2) + w21 + (1/81)*mu*w22 + (2/3)*d_throat*l_probe*m_debris,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = theta_tug_dot**2
    w1 = l_probe**2
    w2 = phi_1_dot**2
    w3 = phi_2_dot**2
    w4 = phi_3_dot**2
    w5 = -theta_tug
    w6 = phi_1 + w5
    w7 = ca.sin(w6)
    w8 = ca.sin(phi_2 + w5)
    w9 = ca.sin(phi_3 + w5)
    w10 = 1/l_probe
    w11 = phi_1_dot - theta_tug_dot
    w12 = l_probe**3
    w13 = -phi_2
    w14 = ca.sin(phi_1 + w13)
    w15 = (1/3)*a_root*l_probe*m_debris*w0
    w16 = (1/9)*m_debris*w1*w4 + (1/54)*mu*w12*w4 + (1/3)*d_throat*l_probe*m_debris*w4
    w17 = -phi_3
    w18 = ca.sin(phi_1 + w17)
    w19 = phi_2_dot - phi_1_dot
    w20 = phi_2 - phi_1
    w21 = -(1/9)*m_debris*w1*w2
    w22 = ca.sin(phi_2 + w17)
    w23 = phi_3_dot - phi_2_dot
    w24 = phi_3 + w13
    out_F = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        -(-a_root*m_debris*w0 - a_root*l_probe*mu*w0)*ca.cos(theta_tug) - (-(5/18)*mu*w1*w2 - (1/3)*l_probe*m_debris*w2)*ca.cos(phi_1) - (-(1/3)*l_probe*m_debris*w3 - (1/6)*mu*w1*w3)*ca.cos(phi_2) - (-d_throat*m_debris*w4 - (1/3)*l_probe*m_debris*w4 - (1/18)*mu*w1*w4)*ca.cos(phi_3),
        (a_root*m_debris*w0 + a_root*l_probe*mu*w0)*ca.sin(theta_tug) + ((1/3)*l_probe*m_debris*w2 + (5/18)*mu*w1*w2)*ca.sin(phi_1) + ((1/3)*l_probe*m_debris*w3 + (1/6)*mu*w1*w3)*ca.sin(phi_2) + (d_throat*m_debris*w4 + (1/3)*l_probe*m_debris*w4 + (1/18)*mu*w1*w4)*ca.sin(phi_3),
        -(-(5/18)*a_root*mu*w1*w2 - (1/3)*a_root*l_probe*m_debris*w2)*w7 - (-(1/3)*a_root*l_probe*m_debris*w3 - (1/6)*a_root*mu*w1*w3)*w8 - (-a_root*d_throat*m_debris*w4 - (1/3)*a_root*l_probe*m_debris*w4 - (1/18)*a_root*mu*w1*w4)*w9 + 3*D_bend*w10*w11 + 3*EJ*w10*w6,
        -((1/9)*m_debris*w1*w3 + (1/18)*mu*w12*w3)*w14 - (w15 + (5/18)*a_root*mu*w1*w0)*w7 - w16*w18 - 3*D_bend*w10*w11 - 3*EJ*w10*w6 + 3*D_bend*w10*w19 + 3*EJ*w10*w20,
        -(w21 - (1/18)*mu*w12*w2)*w14 - (w15 + (1/6)*a_root*mu*w1*w0)*w8 - w16*w22 - 3*D_bend*w10*w19 - 3*EJ*w10*w20 + 3*D_bend*w10*w23 + 3*EJ*w10*w24,
        -(w21 - (1/54)*mu*w12*w2 - (1/3)*d_throat*l_probe*m_debris*w2)*w18 - (-(1/9)*m_debris*w1*w3 - (1/54)*mu*w12*w3 - (1/3)*d_throat*l_probe*m_debris*w3)*w22 - (a_root*d_throat*m_debris*w0 + w15 + (1/18)*a_root*mu*w1*w0)*w9 - 3*D_bend*w10*w23 - 3*EJ*w10*w24,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = (1/9)*m_debris*w0
    w2 = l_probe**3
    w3 = a_root**2
    w4 = m_debris + m_tug + l_probe*mu
    w5 = -phi_2
    w6 = w1 + (1/54)*mu*w2 + (1/3)*d_throat*l_probe*m_debris
    w7 = -phi_3
    w8 = (1/3)*a_root*l_probe*m_debris
    w9 = -theta_tug
    w10 = phi_1 + w9
    w11 = (1/3)*l_probe*m_debris
    w12 = w11 + (5/18)*mu*w0
    w13 = w11 + (1/6)*mu*w0
    w14 = d_throat*m_debris + w11 + (1/18)*mu*w0
    w15 = a_root*m_debris + a_root*l_probe*mu
    w16 = 1/l_probe
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(phi_1_dot**2)*(w1 + (7/81)*mu*w2) + (1/2)*(phi_2_dot**2)*(w1 + (4/81)*mu*w2) + (1/2)*(phi_3_dot**2)*(J_debris + m_debris*(d_throat**2) + w1 + (1/81)*mu*w2 + (2/3)*d_throat*l_probe*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w3 + l_probe*mu*w3) + (1/2)*(x_tug_dot**2)*w4 + (1/2)*(y_tug_dot**2)*w4 + phi_1_dot*phi_2_dot*(w1 + (1/18)*mu*w2)*ca.cos(phi_1 + w5) + phi_1_dot*phi_3_dot*w6*ca.cos(phi_1 + w7) + phi_1_dot*theta_tug_dot*(w8 + (5/18)*a_root*mu*w0)*ca.cos(w10) + phi_1_dot*y_tug_dot*w12*ca.cos(phi_1) + phi_2_dot*phi_3_dot*w6*ca.cos(phi_2 + w7) + phi_2_dot*theta_tug_dot*(w8 + (1/6)*a_root*mu*w0)*ca.cos(phi_2 + w9) + phi_2_dot*y_tug_dot*w13*ca.cos(phi_2) + phi_3_dot*theta_tug_dot*(a_root*d_throat*m_debris + w8 + (1/18)*a_root*mu*w0)*ca.cos(phi_3 + w9) + phi_3_dot*y_tug_dot*w14*ca.cos(phi_3) + theta_tug_dot*y_tug_dot*w15*ca.cos(theta_tug) - phi_1_dot*x_tug_dot*w12*ca.sin(phi_1) - phi_2_dot*x_tug_dot*w13*ca.sin(phi_2) - phi_3_dot*x_tug_dot*w14*ca.sin(phi_3) - theta_tug_dot*x_tug_dot*w15*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (3/2)*EJ*w16*(w10**2) + (3/2)*EJ*w16*((phi_2 - phi_1)**2) + (3/2)*EJ*w16*((phi_3 + w5)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*m_debris*theta_tug_dot + a_root*l_probe*mu*theta_tug_dot
    w1 = ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = (1/3)*l_probe*m_debris*phi_1_dot + (5/18)*mu*phi_1_dot*w2
    w4 = ca.sin(phi_1)
    w5 = (1/3)*l_probe*m_debris*phi_2_dot + (1/6)*mu*phi_2_dot*w2
    w6 = ca.sin(phi_2)
    w7 = d_throat*m_debris*phi_3_dot + (1/3)*l_probe*m_debris*phi_3_dot + (1/18)*mu*phi_3_dot*w2
    w8 = ca.sin(phi_3)
    w9 = ca.cos(theta_tug)
    w10 = ca.cos(phi_1)
    w11 = ca.cos(phi_2)
    w12 = ca.cos(phi_3)
    w13 = (1/3)*l_probe*m_debris*y_tug_dot
    w14 = (1/9)*m_debris*phi_1_dot*w2
    w15 = (1/9)*m_debris*phi_2_dot*w2
    w16 = l_probe**3
    w17 = (1/3)*a_root*l_probe*m_debris*theta_tug_dot
    w18 = -theta_tug
    w19 = (1/9)*m_debris*phi_3_dot*w2
    w20 = (1/54)*mu*phi_3_dot*w16
    w21 = (1/3)*d_throat*l_probe*m_debris*phi_3_dot
    w22 = -phi_3
    w23 = (1/3)*l_probe*m_debris*x_tug_dot
    w24 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w3*w4 - w5*w6 - w7*w8 + l_probe*mu*x_tug_dot,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w0*w9 + w3*w10 + w5*w11 + w7*w12 + l_probe*mu*y_tug_dot,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_3_dot + J_tug*theta_tug_dot + (a_root*m_debris*y_tug_dot + a_root*l_probe*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*l_probe*mu*theta_tug_dot*x_tug)*w9 + (w13 + (1/6)*mu*y_tug_dot*w2 + (1/3)*l_probe*m_debris*phi_2_dot*x_tug + (1/6)*mu*phi_2_dot*x_tug*w2)*w11 + (w13 + (5/18)*mu*y_tug_dot*w2 + (1/3)*l_probe*m_debris*phi_1_dot*x_tug + (5/18)*mu*phi_1_dot*x_tug*w2)*w10 + (w14 + w15 + (1/18)*mu*phi_1_dot*w16 + (1/18)*mu*phi_2_dot*w16)*ca.cos(phi_1 - phi_2) + ((1/3)*a_root*l_probe*m_debris*phi_1_dot + w17 + (5/18)*a_root*mu*phi_1_dot*w2 + (5/18)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_1 + w18) + ((1/3)*a_root*l_probe*m_debris*phi_2_dot + w17 + (1/6)*a_root*mu*phi_2_dot*w2 + (1/6)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_2 + w18) + (d_throat*m_debris*y_tug_dot + w13 + (1/18)*mu*y_tug_dot*w2 + d_throat*m_debris*phi_3_dot*x_tug + (1/3)*l_probe*m_debris*phi_3_dot*x_tug + (1/18)*mu*phi_3_dot*x_tug*w2)*w12 + (w14 + w19 + (1/54)*mu*phi_1_dot*w16 + w20 + (1/3)*d_throat*l_probe*m_debris*phi_1_dot + w21)*ca.cos(phi_1 + w22) + (w15 + w19 + (1/54)*mu*phi_2_dot*w16 + w20 + (1/3)*d_throat*l_probe*m_debris*phi_2_dot + w21)*ca.cos(phi_2 + w22) + (a_root*d_throat*m_debris*phi_3_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/3)*a_root*l_probe*m_debris*phi_3_dot + w17 + (1/18)*a_root*mu*phi_3_dot*w2 + (1/18)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_3 + w18) - (a_root*m_debris*x_tug_dot + a_root*l_probe*mu*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*l_probe*mu*theta_tug_dot*y_tug)*w1 - (w23 + (1/6)*mu*x_tug_dot*w2 - (1/3)*l_probe*m_debris*phi_2_dot*y_tug - (1/6)*mu*phi_2_dot*y_tug*w2)*w6 - (w23 + (5/18)*mu*x_tug_dot*w2 - (5/18)*mu*phi_1_dot*y_tug*w2 - (1/3)*l_probe*m_debris*phi_1_dot*y_tug)*w4 - (d_throat*m_debris*x_tug_dot + w23 + (1/18)*mu*x_tug_dot*w2 - d_throat*m_debris*phi_3_dot*y_tug - (1/3)*l_probe*m_debris*phi_3_dot*y_tug - (1/18)*mu*phi_3_dot*y_tug*w2)*w8 + m_debris*phi_3_dot*(d_throat**2) + m_debris*theta_tug_dot*w24 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w14 + w15 + w19 + (1/81)*mu*phi_3_dot*w16 + (4/81)*mu*phi_2_dot*w16 + (7/81)*mu*phi_1_dot*w16 + l_probe*mu*theta_tug_dot*w24 + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug + (2/3)*d_throat*l_probe*m_debris*phi_3_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = ca.cos(theta_tug)
    w3 = (1/3)*l_probe*m_debris
    w4 = l_probe**2
    w5 = ca.cos(phi_2)
    w6 = ca.cos(phi_1)
    w7 = ca.cos(phi_3)
    w8 = ca.sin(theta_tug)
    w9 = -(1/3)*l_probe*m_debris
    w10 = ca.sin(phi_1)
    w11 = ca.sin(phi_2)
    w12 = ca.sin(phi_3)
    w13 = a_root**2
    w14 = x_tug**2
    w15 = y_tug**2
    w16 = l_probe**3
    w17 = (2/9)*m_debris*w4
    w18 = (2/3)*a_root*l_probe*m_debris
    w19 = -theta_tug
    w20 = (2/3)*l_probe*m_debris*x_tug
    w21 = (2/3)*d_throat*l_probe*m_debris
    w22 = (1/27)*mu*w16 + w17 + w21
    w23 = -phi_3
    w24 = -(2/3)*l_probe*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_tug*x_tug + (a_root*m_debris + a_root*l_probe*mu)*w2 + (w3 + (1/6)*mu*w4)*w5 + (w3 + (5/18)*mu*w4)*w6 + (d_throat*m_debris + w3 + (1/18)*mu*w4)*w7 + l_probe*mu*x_tug),
        w1*(m_debris*y_tug + m_tug*y_tug - (-a_root*m_debris - a_root*l_probe*mu)*w8 - (-(5/18)*mu*w4 + w9)*w10 - (w9 - (1/6)*mu*w4)*w11 - (-d_throat*m_debris + w9 - (1/18)*mu*w4)*w12 + l_probe*mu*y_tug),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w13 + m_debris*(d_throat**2) + m_debris*w14 + m_debris*w15 + m_tug*w14 + m_tug*w15 + ((1/9)*mu*w16 + w17)*ca.cos(phi_1 - phi_2) + (2*a_root*m_debris*x_tug + 2*a_root*l_probe*mu*x_tug)*w2 + ((1/3)*a_root*mu*w4 + w18)*ca.cos(phi_2 + w19) + ((1/3)*mu*x_tug*w4 + w20)*w5 + (w18 + (5/9)*a_root*mu*w4)*ca.cos(phi_1 + w19) + (w20 + (5/9)*mu*x_tug*w4)*w6 + w22*ca.cos(phi_1 + w23) + w22*ca.cos(phi_2 + w23) + (2*a_root*d_throat*m_debris + (1/9)*a_root*mu*w4 + w18)*ca.cos(phi_3 + w19) + (2*d_throat*m_debris*x_tug + (1/9)*mu*x_tug*w4 + w20)*w7 - (-2*a_root*m_debris*y_tug - 2*a_root*l_probe*mu*y_tug)*w8 - (-(5/9)*mu*y_tug*w4 + w24)*w10 - (w24 - (1/3)*mu*y_tug*w4)*w11 - (-2*d_throat*m_debris*y_tug + w24 - (1/9)*mu*y_tug*w4)*w12 + (1/3)*m_debris*w4 + (4/27)*mu*w16 + l_probe*mu*w13 + l_probe*mu*w14 + l_probe*mu*w15 + w21,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    out_moments = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -3*D_bend*w0*(phi_1_dot - theta_tug_dot) - 3*EJ*w0*(phi_1 - theta_tug),
        -3*D_bend*w0*(phi_2_dot - phi_1_dot) - 3*EJ*w0*(phi_2 - phi_1),
        -3*D_bend*w0*(phi_3_dot - phi_2_dot) - 3*EJ*w0*(phi_3 - phi_2),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.cos(phi_2)
    w3 = ca.sin(theta_tug)
    w4 = ca.sin(phi_1)
    w5 = ca.sin(phi_2)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/3)*l_probe*w1 + (1/6)*l_probe*w2,
        y_tug + a_root*w3 + (1/3)*l_probe*w4 + (1/6)*l_probe*w5,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot - a_root*theta_tug_dot*w3 - (1/3)*l_probe*phi_1_dot*w4 - (1/6)*l_probe*phi_2_dot*w5,
        y_tug_dot + a_root*theta_tug_dot*w0 + (1/3)*l_probe*phi_1_dot*w1 + (1/6)*l_probe*phi_2_dot*w2,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
