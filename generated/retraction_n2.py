# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 2 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: b60725d19d75a561f0deda545a355216d4c1a95cc190cea5560f7cc37b338b7d
"""
Tug + 2-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 2
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'b60725d19d75a561f0deda545a355216d4c1a95cc190cea5560f7cc37b338b7d'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = a_root*m_debris + a_root*length*mu + a_root*mu*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (1/2)*length*m_debris
    w5 = length**2
    w6 = w4 + (3/8)*mu*w5
    w7 = ca.sin(phi_1)
    w8 = -w6*w7
    w9 = d_throat*m_debris + w4 + (1/8)*mu*w5
    w10 = ca.sin(phi_2)
    w11 = -w9*w10
    w12 = (1/2)*m_debris
    w13 = w12 + (1/8)*length*mu
    w14 = ca.cos(phi_2)
    w15 = ca.cos(phi_1)
    w16 = w13*w14 + (w12 + (3/8)*length*mu)*w15
    w17 = w2*ca.cos(theta_tug)
    w18 = w6*w15
    w19 = w9*w14
    w20 = -(1/2)*m_debris
    w21 = -(w20 - (3/8)*length*mu)*w7 - (w20 - (1/8)*length*mu)*w10
    w22 = a_root**2
    w23 = (1/2)*a_root*length*m_debris
    w24 = -theta_tug
    w25 = phi_1 + w24
    w26 = (w23 + (3/8)*a_root*mu*w5)*ca.cos(w25)
    w27 = phi_2 + w24
    w28 = (a_root*d_throat*m_debris + w23 + (1/8)*a_root*mu*w5)*ca.cos(w27)
    w29 = (1/2)*a_root*m_debris
    w30 = (w29 + (1/8)*a_root*length*mu)*ca.sin(w27) + (w29 + (3/8)*a_root*length*mu)*ca.sin(w25)
    w31 = (1/4)*m_debris*w5
    w32 = length**3
    w33 = phi_1 - phi_2
    w34 = ca.cos(w33)
    w35 = (w31 + (1/16)*mu*w32 + (1/2)*d_throat*length*m_debris)*w34
    w36 = ca.sin(w33)
    w37 = (-(1/4)*length*m_debris - (1/16)*mu*w5)*w36
    w38 = ((1/2)*d_throat*m_debris + (1/4)*length*m_debris + (1/16)*mu*w5)*w36
    out_M = ca.SX(ca.Sparsity.triplet(6, 6, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5]), ca.vertcat(
        w1,
        w3,
        w8,
        w11,
        w16,
        w1,
        w17,
        w18,
        w19,
        w21,
        w3,
        w17,
        J_tug + m_debris*w22 + length*mu*w22 + mu*w22*w0,
        w26,
        w28,
        w30,
        w8,
        w18,
        w26,
        w31 + (1/6)*mu*w32,
        w35,
        w37,
        w11,
        w19,
        w28,
        w35,
        J_debris + m_debris*(d_throat**2) + w31 + (1/24)*mu*w32 + d_throat*length*m_debris,
        w38,
        w16,
        w21,
        w30,
        w37,
        w38,
        w12 + w13*w34 + (3/16)*length*mu,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = length_dot*m_debris*phi_1_dot + (9/8)*length*length_dot*mu*phi_1_dot
    w1 = ca.sin(phi_1)
    w2 = length_dot*m_debris*phi_2_dot + (3/8)*length*length_dot*mu*phi_2_dot
    w3 = ca.sin(phi_2)
    w4 = length_dot**2
    w5 = length**2
    w6 = phi_1_dot**2
    w7 = ca.cos(phi_1)
    w8 = theta_tug_dot**2
    w9 = l_probe - length
    w10 = ca.cos(theta_tug)
    w11 = (1/8)*mu*w4
    w12 = phi_2_dot**2
    w13 = ca.cos(phi_2)
    w14 = ca.sin(theta_tug)
    w15 = -theta_tug
    w16 = phi_1 + w15
    w17 = ca.cos(w16)
    w18 = phi_2 + w15
    w19 = ca.cos(w18)
    w20 = ca.sin(w16)
    w21 = ca.sin(w18)
    w22 = 1/length
    w23 = phi_1_dot - theta_tug_dot
    w24 = (1/2)*a_root*length*m_debris*w8
    w25 = phi_1 - phi_2
    w26 = ca.cos(w25)
    w27 = length**3
    w28 = ca.sin(w25)
    w29 = phi_2_dot - phi_1_dot
    w30 = phi_2 - phi_1
    w31 = -(1/2)*a_root*m_debris*w8
    w32 = x_tug_dot**2
    w33 = y_tug_dot**2
    w34 = (a_root**2)*w8
    w35 = -2*a_root*theta_tug_dot*x_tug_dot*w14
    w36 = 2*a_root*theta_tug_dot*y_tug_dot*w10
    w37 = (1/2)*length_dot*x_tug_dot
    w38 = -(1/2)*length_dot*y_tug_dot
    out_F = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        w0*w1 + w2*w3 - ((3/8)*mu*w4 - (3/8)*mu*w5*w6 - (1/2)*length*m_debris*w6)*w7 - (-a_root*m_debris*w8 - a_root*length*mu*w8 - a_root*mu*w8*w9)*w10 - (w11 - d_throat*m_debris*w12 - (1/2)*length*m_debris*w12 - (1/8)*mu*w5*w12)*w13,
        (-(3/8)*mu*w4 + (1/2)*length*m_debris*w6 + (3/8)*mu*w5*w6)*w1 + (a_root*m_debris*w8 + a_root*length*mu*w8 + a_root*mu*w8*w9)*w14 + (-(1/8)*mu*w4 + d_throat*m_debris*w12 + (1/2)*length*m_debris*w12 + (1/8)*mu*w5*w12)*w3 - w0*w7 - w2*w13,
        -(a_root*length_dot*m_debris*phi_1_dot + (9/8)*a_root*length*length_dot*mu*phi_1_dot)*w17 - (a_root*length_dot*m_debris*phi_2_dot + (3/8)*a_root*length*length_dot*mu*phi_2_dot)*w19 - ((3/8)*a_root*mu*w4 - (3/8)*a_root*mu*w5*w6 - (1/2)*a_root*length*m_debris*w6)*w20 - ((1/8)*a_root*mu*w4 - a_root*d_throat*m_debris*w12 - (1/2)*a_root*length*m_debris*w12 - (1/8)*a_root*mu*w5*w12)*w21 + 2*D_bend*w22*w23 + 2*EJ*w22*w16,
        -(w24 + (3/8)*a_root*mu*w5*w8)*w20 - ((1/2)*length*length_dot*m_debris*phi_2_dot + (3/16)*length_dot*mu*phi_2_dot*w5)*w26 - (-(1/16)*length*mu*w4 + (1/4)*m_debris*w5*w12 + (1/16)*mu*w27*w12 + (1/2)*d_throat*length*m_debris*w12)*w28 - 2*D_bend*w22*w23 - 2*EJ*w22*w16 + 2*D_bend*w22*w29 + 2*EJ*w22*w30 - (1/2)*length*length_dot*m_debris*phi_1_dot - (1/2)*length_dot*mu*phi_1_dot*w5 - (3/8)*length*length_dot*mu*y_tug_dot*w7 + (3/8)*length*length_dot*mu*x_tug_dot*w1 - (3/8)*a_root*length*length_dot*mu*theta_tug_dot*w17,
        -(a_root*d_throat*m_debris*w8 + w24 + (1/8)*a_root*mu*w5*w8)*w21 - (d_throat*length_dot*m_debris*phi_1_dot + (1/2)*length*length_dot*m_debris*phi_1_dot + (3/16)*length_dot*mu*phi_1_dot*w5)*w26 - (-(1/4)*m_debris*w5*w6 - (1/16)*mu*w27*w6 + (1/16)*length*mu*w4 - (1/2)*d_throat*length*m_debris*w6)*w28 - 2*D_bend*w22*w29 - 2*EJ*w22*w30 - d_throat*length_dot*m_debris*phi_2_dot - (1/2)*length*length_dot*m_debris*phi_2_dot - (1/8)*length_dot*mu*phi_2_dot*w5 - (1/8)*length*length_dot*mu*y_tug_dot*w13 + (1/8)*length*length_dot*mu*x_tug_dot*w3 - (1/8)*a_root*length*length_dot*mu*theta_tug_dot*w19,
        w22*(EJ*w22*(w16**2) + EJ*w22*(w30**2)) - (w31 - (3/8)*a_root*length*mu*w8)*w17 - (w31 - (1/8)*a_root*length*mu*w8)*w19 - ((1/2)*length_dot*m_debris*phi_2_dot - (1/2)*length_dot*m_debris*phi_1_dot - (3/16)*length*length_dot*mu*phi_1_dot + (3/16)*length*length_dot*mu*phi_2_dot)*w28 - (w11 - (1/2)*d_throat*m_debris*w12 - (1/4)*length*m_debris*w6 - (1/4)*length*m_debris*w12 - (1/16)*mu*w5*w6 - (1/16)*mu*w5*w12)*w26 - (3/16)*mu*w4 - (1/2)*mu*(w32 + w33 + w34 + w35 + w36) + (1/4)*mu*(w32 + w33 + (1/16)*w4 + w34 + (w37 + (1/2)*length*phi_1_dot*y_tug_dot)*w7 - (w38 + (1/2)*length*phi_1_dot*x_tug_dot)*w1 + (1/16)*w5*w6 + (1/2)*a_root*length_dot*theta_tug_dot*w20 + w35 + w36 + (1/2)*a_root*length*phi_1_dot*theta_tug_dot*w17) + (1/4)*mu*(w32 + w33 + (5/16)*w4 + w34 + ((1/4)*w4 + (1/4)*phi_1_dot*phi_2_dot*w5)*w26 + (length_dot*x_tug_dot + length*phi_1_dot*y_tug_dot)*w7 + (w37 + (1/2)*length*phi_2_dot*y_tug_dot)*w13 + (-(1/4)*length*length_dot*phi_1_dot + (1/4)*length*length_dot*phi_2_dot)*w28 - (-length_dot*y_tug_dot + length*phi_1_dot*x_tug_dot)*w1 - (w38 + (1/2)*length*phi_2_dot*x_tug_dot)*w3 + (1/4)*w5*w6 + (1/16)*w5*w12 + a_root*length_dot*theta_tug_dot*w20 + (1/2)*a_root*length_dot*theta_tug_dot*w21 + w35 + w36 + a_root*length*phi_1_dot*theta_tug_dot*w17 + (1/2)*a_root*length*phi_2_dot*theta_tug_dot*w19) + (1/2)*d_throat*m_debris*w12 + (1/4)*length*m_debris*w6 + (1/4)*length*m_debris*w12 + (3/64)*mu*w5*w12 + (11/64)*mu*w5*w6 - (3/8)*length_dot*mu*x_tug_dot*w7 - (3/8)*length_dot*mu*y_tug_dot*w1 - (1/8)*length_dot*mu*x_tug_dot*w13 - (1/8)*length_dot*mu*y_tug_dot*w3 - (3/8)*a_root*length_dot*mu*theta_tug_dot*w20 - (1/8)*a_root*length_dot*mu*theta_tug_dot*w21,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/2)*m_debris
    w1 = w0 + (1/8)*length*mu
    w2 = phi_1 - phi_2
    w3 = ca.cos(w2)
    w4 = length**2
    w5 = (1/4)*m_debris*w4
    w6 = length**3
    w7 = a_root**2
    w8 = l_probe - length
    w9 = m_debris + m_tug + length*mu + mu*w8
    w10 = (1/2)*a_root*m_debris
    w11 = -theta_tug
    w12 = phi_2 + w11
    w13 = phi_1 + w11
    w14 = ca.cos(phi_2)
    w15 = ca.cos(phi_1)
    w16 = -(1/2)*m_debris
    w17 = ca.sin(phi_1)
    w18 = ca.sin(phi_2)
    w19 = ca.sin(w2)
    w20 = (1/2)*a_root*length*m_debris
    w21 = (1/2)*length*m_debris
    w22 = w21 + (3/8)*mu*w4
    w23 = d_throat*m_debris + w21 + (1/8)*mu*w4
    w24 = a_root*m_debris + a_root*length*mu + a_root*mu*w8
    w25 = 1/length
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + w1*w3 + (3/16)*length*mu) + (1/2)*(phi_1_dot**2)*(w5 + (1/6)*mu*w6) + (1/2)*(phi_2_dot**2)*(J_debris + m_debris*(d_throat**2) + w5 + (1/24)*mu*w6 + d_throat*length*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w7 + length*mu*w7 + mu*w7*w8) + (1/2)*(x_tug_dot**2)*w9 + (1/2)*(y_tug_dot**2)*w9 + length_dot*theta_tug_dot*((w10 + (1/8)*a_root*length*mu)*ca.sin(w12) + (w10 + (3/8)*a_root*length*mu)*ca.sin(w13)) + length_dot*x_tug_dot*(w1*w14 + (w0 + (3/8)*length*mu)*w15) + length_dot*y_tug_dot*(-(w16 - (3/8)*length*mu)*w17 - (w16 - (1/8)*length*mu)*w18) + length_dot*phi_1_dot*(-(1/4)*length*m_debris - (1/16)*mu*w4)*w19 + length_dot*phi_2_dot*((1/2)*d_throat*m_debris + (1/4)*length*m_debris + (1/16)*mu*w4)*w19 + phi_1_dot*phi_2_dot*(w5 + (1/16)*mu*w6 + (1/2)*d_throat*length*m_debris)*w3 + phi_1_dot*theta_tug_dot*(w20 + (3/8)*a_root*mu*w4)*ca.cos(w13) + phi_1_dot*y_tug_dot*w22*w15 + phi_2_dot*theta_tug_dot*(a_root*d_throat*m_debris + w20 + (1/8)*a_root*mu*w4)*ca.cos(w12) + phi_2_dot*y_tug_dot*w23*w14 + theta_tug_dot*y_tug_dot*w24*ca.cos(theta_tug) - phi_1_dot*x_tug_dot*w22*w17 - phi_2_dot*x_tug_dot*w23*w18 - theta_tug_dot*x_tug_dot*w24*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        EJ*w25*(w13**2) + EJ*w25*((phi_2 - phi_1)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/2)*length_dot*m_debris
    w1 = ca.cos(phi_2)
    w2 = ca.cos(phi_1)
    w3 = length**2
    w4 = (1/2)*length*m_debris*phi_1_dot + (3/8)*mu*phi_1_dot*w3
    w5 = ca.sin(phi_1)
    w6 = l_probe - length
    w7 = a_root*m_debris*theta_tug_dot + a_root*length*mu*theta_tug_dot + a_root*mu*theta_tug_dot*w6
    w8 = ca.sin(theta_tug)
    w9 = d_throat*m_debris*phi_2_dot + (1/2)*length*m_debris*phi_2_dot + (1/8)*mu*phi_2_dot*w3
    w10 = ca.sin(phi_2)
    w11 = ca.cos(theta_tug)
    w12 = -(1/2)*length_dot*m_debris
    w13 = (1/2)*a_root*length_dot*m_debris
    w14 = -theta_tug
    w15 = phi_2 + w14
    w16 = phi_1 + w14
    w17 = (1/2)*a_root*length*m_debris*theta_tug_dot
    w18 = (1/2)*length*m_debris*y_tug_dot
    w19 = -(1/2)*length_dot*m_debris*y_tug
    w20 = (1/4)*m_debris*phi_1_dot*w3
    w21 = (1/4)*m_debris*phi_2_dot*w3
    w22 = length**3
    w23 = phi_1 - phi_2
    w24 = (1/2)*length*m_debris*x_tug_dot
    w25 = -(1/2)*length_dot*m_debris*x_tug
    w26 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot + (w0 + (1/8)*length*length_dot*mu)*w1 + (w0 + (3/8)*length*length_dot*mu)*w2 - w4*w5 - w7*w8 - w9*w10 + length*mu*x_tug_dot + mu*x_tug_dot*w6,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w4*w2 + w7*w11 + w9*w1 - (w12 - (3/8)*length*length_dot*mu)*w5 - (w12 - (1/8)*length*length_dot*mu)*w10 + length*mu*y_tug_dot + mu*y_tug_dot*w6,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_2_dot + J_tug*theta_tug_dot + (w13 + (1/8)*a_root*length*length_dot*mu)*ca.sin(w15) + (w13 + (3/8)*a_root*length*length_dot*mu)*ca.sin(w16) + ((1/2)*a_root*length*m_debris*phi_1_dot + w17 + (3/8)*a_root*mu*phi_1_dot*w3 + (3/8)*a_root*mu*theta_tug_dot*w3)*ca.cos(w16) + (a_root*m_debris*y_tug_dot + a_root*length*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*mu*y_tug_dot*w6 + a_root*length*mu*theta_tug_dot*x_tug + a_root*mu*theta_tug_dot*x_tug*w6)*w11 + (w18 + w19 + (3/8)*mu*y_tug_dot*w3 + (1/2)*length*m_debris*phi_1_dot*x_tug - (3/8)*length*length_dot*mu*y_tug + (3/8)*mu*phi_1_dot*x_tug*w3)*w2 + (w20 + w21 + (1/16)*mu*phi_1_dot*w22 + (1/16)*mu*phi_2_dot*w22 + (1/2)*d_throat*length*m_debris*phi_1_dot + (1/2)*d_throat*length*m_debris*phi_2_dot)*ca.cos(w23) + (a_root*d_throat*m_debris*phi_2_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/2)*a_root*length*m_debris*phi_2_dot + w17 + (1/8)*a_root*mu*phi_2_dot*w3 + (1/8)*a_root*mu*theta_tug_dot*w3)*ca.cos(w15) + (d_throat*m_debris*y_tug_dot + w18 + w19 + (1/8)*mu*y_tug_dot*w3 + d_throat*m_debris*phi_2_dot*x_tug + (1/2)*length*m_debris*phi_2_dot*x_tug - (1/8)*length*length_dot*mu*y_tug + (1/8)*mu*phi_2_dot*x_tug*w3)*w1 - (a_root*m_debris*x_tug_dot + a_root*length*mu*x_tug_dot + a_root*mu*x_tug_dot*w6 - a_root*m_debris*theta_tug_dot*y_tug - a_root*length*mu*theta_tug_dot*y_tug - a_root*mu*theta_tug_dot*y_tug*w6)*w8 - (w24 + w25 + (3/8)*mu*x_tug_dot*w3 - (3/8)*length*length_dot*mu*x_tug - (3/8)*mu*phi_1_dot*y_tug*w3 - (1/2)*length*m_debris*phi_1_dot*y_tug)*w5 - (d_throat*m_debris*x_tug_dot + w24 + w25 + (1/8)*mu*x_tug_dot*w3 - d_throat*m_debris*phi_2_dot*y_tug - (1/2)*length*m_debris*phi_2_dot*y_tug - (1/8)*length*length_dot*mu*x_tug - (1/8)*mu*phi_2_dot*y_tug*w3)*w10 + m_debris*phi_2_dot*(d_throat**2) + m_debris*theta_tug_dot*w26 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w20 + w21 + (1/6)*mu*phi_1_dot*w22 + (1/24)*mu*phi_2_dot*w22 + d_throat*length*m_debris*phi_2_dot + length*mu*theta_tug_dot*w26 + length*mu*x_tug*y_tug_dot + mu*theta_tug_dot*w26*w6 + mu*x_tug*y_tug_dot*w6 + (1/2)*d_throat*length_dot*m_debris*ca.sin(w23) - length*mu*x_tug_dot*y_tug - mu*x_tug_dot*y_tug*w6,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = 1/w1
    w3 = (1/2)*length*m_debris
    w4 = length**2
    w5 = ca.cos(phi_1)
    w6 = ca.cos(theta_tug)
    w7 = ca.cos(phi_2)
    w8 = -(1/2)*length*m_debris
    w9 = ca.sin(phi_1)
    w10 = ca.sin(theta_tug)
    w11 = ca.sin(phi_2)
    w12 = a_root**2
    w13 = x_tug**2
    w14 = y_tug**2
    w15 = a_root*length*m_debris
    w16 = -theta_tug
    w17 = length*m_debris*x_tug
    w18 = (1/2)*m_debris*w4
    w19 = length**3
    w20 = d_throat*length*m_debris
    w21 = -length*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + (w3 + (3/8)*mu*w4)*w5 + (a_root*m_debris + a_root*length*mu + a_root*mu*w0)*w6 + (d_throat*m_debris + w3 + (1/8)*mu*w4)*w7 + length*mu*x_tug + mu*x_tug*w0),
        w2*(m_debris*y_tug + m_tug*y_tug - (-(3/8)*mu*w4 + w8)*w9 - (-a_root*m_debris - a_root*length*mu - a_root*mu*w0)*w10 - (-d_throat*m_debris + w8 - (1/8)*mu*w4)*w11 + length*mu*y_tug + mu*y_tug*w0),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w12 + m_debris*(d_throat**2) + m_debris*w13 + m_debris*w14 + m_tug*w13 + m_tug*w14 + (w15 + (3/4)*a_root*mu*w4)*ca.cos(phi_1 + w16) + (w17 + (3/4)*mu*x_tug*w4)*w5 + (w18 + (1/8)*mu*w19 + w20)*ca.cos(phi_1 - phi_2) + (w15 + 2*a_root*d_throat*m_debris + (1/4)*a_root*mu*w4)*ca.cos(phi_2 + w16) + (w17 + 2*d_throat*m_debris*x_tug + (1/4)*mu*x_tug*w4)*w7 + (2*a_root*m_debris*x_tug + 2*a_root*length*mu*x_tug + 2*a_root*mu*x_tug*w0)*w6 + w18 - (w21 - (3/4)*mu*y_tug*w4)*w9 - (w21 - 2*d_throat*m_debris*y_tug - (1/4)*mu*y_tug*w4)*w11 - (-2*a_root*m_debris*y_tug - 2*a_root*length*mu*y_tug - 2*a_root*mu*y_tug*w0)*w10 + (5/24)*mu*w19 + w20 + length*mu*w12 + length*mu*w13 + length*mu*w14 + mu*w12*w0 + mu*w13*w0 + mu*w14*w0,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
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
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/length
    out_moments = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -2*D_bend*w0*(phi_1_dot - theta_tug_dot) - 2*EJ*w0*(phi_1 - theta_tug),
        -2*D_bend*w0*(phi_2_dot - phi_1_dot) - 2*EJ*w0*(phi_2 - phi_1),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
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
