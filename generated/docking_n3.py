# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 3 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 0b48a244e106a19bae20f50ac0d0c6244c01f52072de0572eb18bb763cbd1ce6
"""
Tug + 3-link probe + debris, docking configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'docking'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '0b48a244e106a19bae20f50ac0d0c6244c01f52072de0572eb18bb763cbd1ce6'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = -a_root*l_probe*mu*ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = -(5/18)*mu*w2*ca.sin(phi_1)
    w4 = -(1/6)*mu*w2*ca.sin(phi_2)
    w5 = -(1/18)*mu*w2*ca.sin(phi_3)
    w6 = a_root*l_probe*mu*ca.cos(theta_tug)
    w7 = (5/18)*mu*w2*ca.cos(phi_1)
    w8 = (1/6)*mu*w2*ca.cos(phi_2)
    w9 = (1/18)*mu*w2*ca.cos(phi_3)
    w10 = -theta_tug
    w11 = (5/18)*a_root*mu*w2*ca.cos(phi_1 + w10)
    w12 = (1/6)*a_root*mu*w2*ca.cos(phi_2 + w10)
    w13 = (1/18)*a_root*mu*w2*ca.cos(phi_3 + w10)
    w14 = l_probe**3
    w15 = (1/18)*mu*w14*ca.cos(phi_1 - phi_2)
    w16 = -phi_3
    w17 = (1/54)*mu*w14*ca.cos(phi_1 + w16)
    w18 = (1/54)*mu*w14*ca.cos(phi_2 + w16)
    out_M = ca.SX(ca.Sparsity.triplet(9, 9, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 6, 7, 8]), ca.vertcat(
        w0,
        w1,
        w3,
        w4,
        w5,
        w0,
        w6,
        w7,
        w8,
        w9,
        w1,
        w6,
        J_tug + l_probe*mu*(a_root**2),
        w11,
        w12,
        w13,
        w3,
        w7,
        w11,
        (7/81)*mu*w14,
        w15,
        w17,
        w4,
        w8,
        w12,
        w15,
        (4/81)*mu*w14,
        w18,
        w5,
        w9,
        w13,
        w17,
        w18,
        (1/81)*mu*w14,
        m_debris,
        m_debris,
        J_debris,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = R_exit - R_throat
    w1 = -d_throat
    w2 = d_exit + w1
    w3 = 1/ca.sqrt(w0**2 + w2**2)
    w4 = ca.cos(theta_debris)
    w5 = w3*w0*w4
    w6 = ca.sin(theta_debris)
    w7 = w3*w2*w6
    w8 = w5 + w7
    w9 = -theta_tug
    w10 = theta_debris + w9
    w11 = ca.sin(w10)
    w12 = x_tug - x_debris
    w13 = y_tug - y_debris
    w14 = -theta_debris
    w15 = phi_1 + w14
    w16 = ca.sin(w15)
    w17 = phi_2 + w14
    w18 = ca.sin(w17)
    w19 = phi_3 + w14
    w20 = ca.sin(w19)
    w21 = ca.cos(w10)
    w22 = a_root*w21
    w23 = w12*w4
    w24 = -(y_debris - y_tug)*w6
    w25 = ca.cos(w15)
    w26 = (1/3)*l_probe*w25
    w27 = ca.cos(w17)
    w28 = (1/3)*l_probe*w27
    w29 = ca.cos(w19)
    w30 = (1/3)*l_probe*w29
    w31 = w0*(w1 + w22 + w23 + w24 + w26 + w28 + w30)/w2
    w32 = R_throat + a_root*w11 + w12*w6 - w13*w4 - (1/3)*l_probe*w16 - (1/3)*l_probe*w18 - (1/3)*l_probe*w20 + w31
    w33 = -r_tip
    w34 = -(1/3)*l_probe*w3*w0*w16
    w35 = w34 - (1/3)*l_probe*w3*w2*w25
    w36 = -(1/3)*l_probe*w3*w0*w18
    w37 = w36 - (1/3)*l_probe*w3*w2*w27
    w38 = -(1/3)*l_probe*w3*w0*w20
    w39 = w38 - (1/3)*l_probe*w3*w2*w29
    w40 = w13*w4
    w41 = -a_root*w11
    w42 = -w12*w6
    w43 = (1/3)*l_probe*w16
    w44 = (1/3)*l_probe*w18
    w45 = (1/3)*l_probe*w20
    w46 = w40 + w41 + w42 + w43 + w44 + w45
    w47 = w3*w0*w46
    w48 = (x_debris - x_tug)*w4 - a_root*w21 - w13*w6 - (1/3)*l_probe*w25 - (1/3)*l_probe*w27 - (1/3)*l_probe*w29
    w49 = w47 - w3*w2*w48
    w50 = a_root*w3*w0*w11
    w51 = w50 - a_root*w3*w2*w21
    w52 = -w3*w0*w4
    w53 = -w3*w2*w6
    w54 = w52 + w53
    w55 = w3*w2*w4
    w56 = -w3*w0*w6
    w57 = w55 + w56
    w58 = w3*w0*w6
    w59 = -w3*w2*w4
    w60 = w58 + w59
    w61 = w22 + w23 + w24 + w26 + w28 + w30
    w62 = ca.if_else(ca.logic_and((d_exit >= w61), (d_throat <= w61)), 1, 0)
    w63 = ca.if_else((r_tip - w3*w2*w32 > 0), ca.fmax(0, -c_N*(w33 + w3*w2*w32) - k_N*(phi_1_dot*w35 + phi_2_dot*w37 + phi_3_dot*w39 + theta_debris_dot*w49 + theta_tug_dot*w51 + x_debris_dot*w54 + x_tug_dot*w8 + y_debris_dot*w57 + y_tug_dot*w60))*w62, 0)
    w64 = w5 + w53
    w65 = R_throat + w40 + w41 + w42 + w43 + w44 + w45 + w31
    w66 = w34 + (1/3)*l_probe*w3*w2*w25
    w67 = w36 + (1/3)*l_probe*w3*w2*w27
    w68 = w38 + (1/3)*l_probe*w3*w2*w29
    w69 = w47 + w3*w2*w48
    w70 = w50 + a_root*w3*w2*w21
    w71 = w7 + w52
    w72 = w56 + w59
    w73 = w58 + w55
    w74 = ca.if_else((r_tip - w3*w2*w65 > 0), ca.fmax(0, -c_N*(w33 + w3*w2*w65) - k_N*(phi_1_dot*w66 + phi_2_dot*w67 + phi_3_dot*w68 + theta_debris_dot*w69 + theta_tug_dot*w70 + x_debris_dot*w71 + x_tug_dot*w64 + y_debris_dot*w72 + y_tug_dot*w73))*w62, 0)
    w75 = 1/v_slip
    w76 = -(1/3)*l_probe*w3*w2*w16
    w77 = -(1/3)*l_probe*w3*w0*w25 + w76
    w78 = -(1/3)*l_probe*w3*w2*w18
    w79 = -(1/3)*l_probe*w3*w0*w27 + w78
    w80 = -(1/3)*l_probe*w3*w2*w20
    w81 = -(1/3)*l_probe*w3*w0*w29 + w80
    w82 = w3*w2*w46
    w83 = w82 - w3*w0*w48
    w84 = a_root*w3*w2*w11
    w85 = w84 - a_root*w3*w0*w21
    w86 = ca.tanh(w75*(phi_1_dot*w77 + phi_2_dot*w79 + phi_3_dot*w81 + theta_debris_dot*w83 + theta_tug_dot*w85 + x_debris_dot*w72 + x_tug_dot*w73 + y_debris_dot*w64 + y_tug_dot*w71))
    w87 = w76 + (1/3)*l_probe*w3*w0*w25
    w88 = w78 + (1/3)*l_probe*w3*w0*w27
    w89 = w80 + (1/3)*l_probe*w3*w0*w29
    w90 = w3*w0*w48 + w82
    w91 = a_root*w3*w0*w21 + w84
    w92 = ca.tanh(w75*(phi_1_dot*w87 + phi_2_dot*w88 + phi_3_dot*w89 + theta_debris_dot*w90 + theta_tug_dot*w91 + x_debris_dot*w60 + x_tug_dot*w57 + y_debris_dot*w54 + y_tug_dot*w8))
    w93 = l_probe**2
    w94 = phi_2_dot**2
    w95 = phi_3_dot**2
    w96 = phi_1_dot**2
    w97 = theta_tug_dot**2
    w98 = 1/l_probe
    w99 = phi_1_dot - theta_tug_dot
    w100 = phi_1 + w9
    w101 = ca.sin(phi_2 + w9)
    w102 = ca.sin(phi_3 + w9)
    w103 = ca.sin(w100)
    w104 = phi_2_dot - phi_1_dot
    w105 = phi_2 - phi_1
    w106 = l_probe**3
    w107 = -phi_2
    w108 = ca.sin(phi_1 + w107)
    w109 = -phi_3
    w110 = ca.sin(phi_1 + w109)
    w111 = phi_3_dot - phi_2_dot
    w112 = phi_3 + w107
    w113 = ca.sin(phi_2 + w109)
    out_F = ca.SX(ca.Sparsity.triplet(9, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w63 + w64*w74 - mu_f*w73*w74*w86 - mu_f*w57*w63*w92 + (1/6)*mu*w93*w94*ca.cos(phi_2) + (1/18)*mu*w93*w95*ca.cos(phi_3) + (5/18)*mu*w93*w96*ca.cos(phi_1) + a_root*l_probe*mu*w97*ca.cos(theta_tug),
        w73*w74 + w60*w63 - mu_f*w8*w63*w92 - mu_f*w71*w74*w86 + (1/6)*mu*w93*w94*ca.sin(phi_2) + (1/18)*mu*w93*w95*ca.sin(phi_3) + (5/18)*mu*w93*w96*ca.sin(phi_1) + a_root*l_probe*mu*w97*ca.sin(theta_tug),
        w70*w74 + w51*w63 + 3*D_bend*w98*w99 + 3*EJ*w98*w100 - mu_f*w91*w63*w92 - mu_f*w85*w74*w86 + (1/6)*a_root*mu*w93*w94*w101 + (1/18)*a_root*mu*w93*w95*w102 + (5/18)*a_root*mu*w93*w96*w103,
        w35*w63 + w66*w74 - 3*D_bend*w98*w99 - 3*EJ*w98*w100 + 3*D_bend*w98*w104 + 3*EJ*w98*w105 - mu_f*w77*w74*w86 - mu_f*w87*w63*w92 - (1/18)*mu*w106*w94*w108 - (1/54)*mu*w106*w95*w110 - (5/18)*a_root*mu*w93*w97*w103,
        w37*w63 + w67*w74 - 3*D_bend*w98*w104 - 3*EJ*w98*w105 + 3*D_bend*w98*w111 + 3*EJ*w98*w112 - mu_f*w79*w74*w86 - mu_f*w88*w63*w92 - (1/54)*mu*w106*w95*w113 + (1/18)*mu*w106*w96*w108 - (1/6)*a_root*mu*w93*w97*w101,
        w39*w63 + w68*w74 - 3*D_bend*w98*w111 - 3*EJ*w98*w112 - mu_f*w81*w74*w86 - mu_f*w89*w63*w92 + (1/54)*mu*w106*w96*w110 + (1/54)*mu*w106*w94*w113 - (1/18)*a_root*mu*w93*w97*w102,
        w71*w74 + w54*w63 - mu_f*w60*w63*w92 - mu_f*w72*w74*w86,
        w57*w63 + w72*w74 - mu_f*w64*w74*w86 - mu_f*w54*w63*w92,
        w69*w74 + w49*w63 - mu_f*w90*w63*w92 - mu_f*w83*w74*w86,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = l_probe**3
    w2 = l_probe**2
    w3 = -phi_2
    w4 = -phi_3
    w5 = -theta_tug
    w6 = phi_1 + w5
    w7 = 1/l_probe
    w8 = R_exit - R_throat
    w9 = -d_throat
    w10 = d_exit + w9
    w11 = 1/ca.sqrt(w8**2 + w10**2)
    w12 = theta_debris + w5
    w13 = ca.sin(w12)
    w14 = x_tug - x_debris
    w15 = ca.sin(theta_debris)
    w16 = y_tug - y_debris
    w17 = ca.cos(theta_debris)
    w18 = -theta_debris
    w19 = phi_1 + w18
    w20 = ca.sin(w19)
    w21 = phi_2 + w18
    w22 = ca.sin(w21)
    w23 = phi_3 + w18
    w24 = ca.sin(w23)
    w25 = a_root*ca.cos(w12)
    w26 = w14*w17
    w27 = -(y_debris - y_tug)*w15
    w28 = (1/3)*l_probe*ca.cos(w19)
    w29 = (1/3)*l_probe*ca.cos(w21)
    w30 = (1/3)*l_probe*ca.cos(w23)
    w31 = w8*(w9 + w25 + w26 + w27 + w28 + w29 + w30)/w10
    w32 = R_throat + a_root*w13 + w14*w15 - w16*w17 - (1/3)*l_probe*w20 - (1/3)*l_probe*w22 - (1/3)*l_probe*w24 + w31
    w33 = -r_tip
    w34 = w25 + w26 + w27 + w28 + w29 + w30
    w35 = ca.if_else(ca.logic_and((d_exit >= w34), (d_throat <= w34)), 1, 0)
    w36 = R_throat + w16*w17 - a_root*w13 - w14*w15 + (1/3)*l_probe*w20 + (1/3)*l_probe*w22 + (1/3)*l_probe*w24 + w31
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(theta_tug_dot**2)*(J_tug + l_probe*mu*(a_root**2)) + (1/2)*(x_tug_dot**2)*w0 + (1/2)*(y_tug_dot**2)*w0 + (1/162)*mu*w1*(phi_3_dot**2) + (2/81)*mu*w1*(phi_2_dot**2) + (7/162)*mu*w1*(phi_1_dot**2) - (5/18)*mu*phi_1_dot*x_tug_dot*w2*ca.sin(phi_1) - (1/6)*mu*phi_2_dot*x_tug_dot*w2*ca.sin(phi_2) - (1/18)*mu*phi_3_dot*x_tug_dot*w2*ca.sin(phi_3) + (1/6)*mu*phi_2_dot*y_tug_dot*w2*ca.cos(phi_2) + (1/18)*mu*phi_1_dot*phi_2_dot*w1*ca.cos(phi_1 + w3) + (1/18)*mu*phi_3_dot*y_tug_dot*w2*ca.cos(phi_3) + (1/54)*mu*phi_1_dot*phi_3_dot*w1*ca.cos(phi_1 + w4) + (1/54)*mu*phi_2_dot*phi_3_dot*w1*ca.cos(phi_2 + w4) + (5/18)*mu*phi_1_dot*y_tug_dot*w2*ca.cos(phi_1) + a_root*l_probe*mu*theta_tug_dot*y_tug_dot*ca.cos(theta_tug) - a_root*l_probe*mu*theta_tug_dot*x_tug_dot*ca.sin(theta_tug) + (1/6)*a_root*mu*phi_2_dot*theta_tug_dot*w2*ca.cos(phi_2 + w5) + (1/18)*a_root*mu*phi_3_dot*theta_tug_dot*w2*ca.cos(phi_3 + w5) + (5/18)*a_root*mu*phi_1_dot*theta_tug_dot*w2*ca.cos(w6),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (3/2)*EJ*w7*(w6**2) + (3/2)*EJ*w7*((phi_2 - phi_1)**2) + (3/2)*EJ*w7*((phi_3 + w3)**2),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w11*w10*w32 > 0), (1/2)*c_N*((w33 + w11*w10*w32)**2)*w35, 0) + ca.if_else((r_tip - w11*w10*w36 > 0), (1/2)*c_N*((w33 + w11*w10*w36)**2)*w35, 0),
    ))
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = ca.sin(phi_1)
    w2 = ca.sin(phi_2)
    w3 = ca.sin(phi_3)
    w4 = ca.sin(theta_tug)
    w5 = ca.cos(phi_2)
    w6 = ca.cos(phi_3)
    w7 = ca.cos(phi_1)
    w8 = ca.cos(theta_tug)
    w9 = l_probe**3
    w10 = (1/54)*mu*phi_3_dot*w9
    w11 = -phi_3
    w12 = -theta_tug
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_tug*x_tug_dot + l_probe*mu*x_tug_dot - (5/18)*mu*phi_1_dot*w0*w1 - (1/6)*mu*phi_2_dot*w0*w2 - (1/18)*mu*phi_3_dot*w0*w3 - a_root*l_probe*mu*theta_tug_dot*w4,
        m_debris*y_debris_dot + m_tug*y_tug_dot + l_probe*mu*y_tug_dot + (1/6)*mu*phi_2_dot*w0*w5 + (1/18)*mu*phi_3_dot*w0*w6 + (5/18)*mu*phi_1_dot*w0*w7 + a_root*l_probe*mu*theta_tug_dot*w8,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + ((1/6)*mu*y_tug_dot*w0 + (1/6)*mu*phi_2_dot*x_tug*w0)*w5 + ((1/18)*mu*phi_1_dot*w9 + (1/18)*mu*phi_2_dot*w9)*ca.cos(phi_1 - phi_2) + ((1/18)*mu*y_tug_dot*w0 + (1/18)*mu*phi_3_dot*x_tug*w0)*w6 + ((1/54)*mu*phi_1_dot*w9 + w10)*ca.cos(phi_1 + w11) + ((1/54)*mu*phi_2_dot*w9 + w10)*ca.cos(phi_2 + w11) + ((5/18)*mu*y_tug_dot*w0 + (5/18)*mu*phi_1_dot*x_tug*w0)*w7 + (a_root*l_probe*mu*y_tug_dot + a_root*l_probe*mu*theta_tug_dot*x_tug)*w8 + ((1/6)*a_root*mu*phi_2_dot*w0 + (1/6)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_2 + w12) + ((1/18)*a_root*mu*phi_3_dot*w0 + (1/18)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_3 + w12) + ((5/18)*a_root*mu*phi_1_dot*w0 + (5/18)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_1 + w12) - ((1/6)*mu*x_tug_dot*w0 - (1/6)*mu*phi_2_dot*y_tug*w0)*w2 - ((1/18)*mu*x_tug_dot*w0 - (1/18)*mu*phi_3_dot*y_tug*w0)*w3 - ((5/18)*mu*x_tug_dot*w0 - (5/18)*mu*phi_1_dot*y_tug*w0)*w1 - (a_root*l_probe*mu*x_tug_dot - a_root*l_probe*mu*theta_tug_dot*y_tug)*w4 + m_debris*x_debris*y_debris_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_tug*x_tug_dot*y_tug + (1/81)*mu*phi_3_dot*w9 + (4/81)*mu*phi_2_dot*w9 + (7/81)*mu*phi_1_dot*w9 + l_probe*mu*theta_tug_dot*(a_root**2) + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = l_probe**2
    w3 = ca.cos(phi_2)
    w4 = ca.cos(phi_3)
    w5 = ca.cos(phi_1)
    w6 = ca.cos(theta_tug)
    w7 = ca.sin(phi_2)
    w8 = ca.sin(phi_3)
    w9 = ca.sin(phi_1)
    w10 = ca.sin(theta_tug)
    w11 = x_tug**2
    w12 = y_tug**2
    w13 = l_probe**3
    w14 = -phi_3
    w15 = -theta_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_tug*x_tug + l_probe*mu*x_tug + (1/6)*mu*w2*w3 + (1/18)*mu*w2*w4 + (5/18)*mu*w2*w5 + a_root*l_probe*mu*w6),
        w1*(m_debris*y_debris + m_tug*y_tug + l_probe*mu*y_tug + (1/6)*mu*w2*w7 + (1/18)*mu*w2*w8 + (5/18)*mu*w2*w9 + a_root*l_probe*mu*w10),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_tug*w11 + m_tug*w12 + (4/27)*mu*w13 + l_probe*mu*(a_root**2) + l_probe*mu*w11 + l_probe*mu*w12 + (1/9)*mu*w13*ca.cos(phi_1 - phi_2) + (1/27)*mu*w13*ca.cos(phi_1 + w14) + (1/27)*mu*w13*ca.cos(phi_2 + w14) + (1/3)*a_root*mu*w2*ca.cos(phi_2 + w15) + (1/3)*mu*x_tug*w2*w3 + (1/3)*mu*y_tug*w2*w7 + (1/9)*a_root*mu*w2*ca.cos(phi_3 + w15) + (1/9)*mu*x_tug*w2*w4 + (1/9)*mu*y_tug*w2*w8 + (5/9)*a_root*mu*w2*ca.cos(phi_1 + w15) + (5/9)*mu*x_tug*w2*w5 + (5/9)*mu*y_tug*w2*w9 + 2*a_root*l_probe*mu*x_tug*w6 + 2*a_root*l_probe*mu*y_tug*w10,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = theta_debris - theta_tug
    w1 = ca.cos(w0)
    w2 = x_tug - x_debris
    w3 = ca.cos(theta_debris)
    w4 = ca.sin(theta_debris)
    w5 = -theta_debris
    w6 = phi_1 + w5
    w7 = ca.cos(w6)
    w8 = phi_2 + w5
    w9 = ca.cos(w8)
    w10 = phi_3 + w5
    w11 = ca.cos(w10)
    w12 = y_tug - y_debris
    w13 = ca.sin(w0)
    w14 = ca.sin(w6)
    w15 = ca.sin(w8)
    w16 = ca.sin(w10)
    w17 = w12*w3 - a_root*w13 - w2*w4 + (1/3)*l_probe*w14 + (1/3)*l_probe*w15 + (1/3)*l_probe*w16
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*w1 + w2*w3 - (y_debris - y_tug)*w4 + (1/3)*l_probe*w7 + (1/3)*l_probe*w9 + (1/3)*l_probe*w11,
        w17,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        theta_debris_dot*w17 + x_tug_dot*w3 + y_tug_dot*w4 - x_debris_dot*w3 - y_debris_dot*w4 + a_root*theta_tug_dot*w13 - (1/3)*l_probe*phi_1_dot*w14 - (1/3)*l_probe*phi_2_dot*w15 - (1/3)*l_probe*phi_3_dot*w16,
        theta_debris_dot*((x_debris - x_tug)*w3 - a_root*w1 - w12*w4 - (1/3)*l_probe*w7 - (1/3)*l_probe*w9 - (1/3)*l_probe*w11) + x_debris_dot*w4 + y_tug_dot*w3 - x_tug_dot*w4 - y_debris_dot*w3 + a_root*theta_tug_dot*w1 + (1/3)*l_probe*phi_1_dot*w7 + (1/3)*l_probe*phi_2_dot*w9 + (1/3)*l_probe*phi_3_dot*w11,
    ))
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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


def contact():
    """
    Nozzle contact, upper and lower wall: gap along the wall normal [m]
    (negative when penetrating), its rate [m/s], normal force on the tip [N].
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 9)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = -r_tip
    w1 = R_exit - R_throat
    w2 = -d_throat
    w3 = d_exit + w2
    w4 = 1/ca.sqrt(w1**2 + w3**2)
    w5 = theta_debris - theta_tug
    w6 = ca.sin(w5)
    w7 = x_tug - x_debris
    w8 = ca.sin(theta_debris)
    w9 = y_tug - y_debris
    w10 = ca.cos(theta_debris)
    w11 = -theta_debris
    w12 = phi_1 + w11
    w13 = ca.sin(w12)
    w14 = phi_2 + w11
    w15 = ca.sin(w14)
    w16 = phi_3 + w11
    w17 = ca.sin(w16)
    w18 = ca.cos(w5)
    w19 = a_root*w18
    w20 = w7*w10
    w21 = -(y_debris - y_tug)*w8
    w22 = ca.cos(w12)
    w23 = (1/3)*l_probe*w22
    w24 = ca.cos(w14)
    w25 = (1/3)*l_probe*w24
    w26 = ca.cos(w16)
    w27 = (1/3)*l_probe*w26
    w28 = w1*(w2 + w19 + w20 + w21 + w23 + w25 + w27)/w3
    w29 = R_throat + a_root*w6 + w7*w8 - w9*w10 - (1/3)*l_probe*w13 - (1/3)*l_probe*w15 - (1/3)*l_probe*w17 + w28
    w30 = w0 + w4*w3*w29
    w31 = w9*w10
    w32 = -a_root*w6
    w33 = -w7*w8
    w34 = (1/3)*l_probe*w13
    w35 = (1/3)*l_probe*w15
    w36 = (1/3)*l_probe*w17
    w37 = R_throat + w31 + w32 + w33 + w34 + w35 + w36 + w28
    w38 = w0 + w4*w3*w37
    w39 = -(1/3)*l_probe*w4*w1*w13
    w40 = -(1/3)*l_probe*w4*w1*w15
    w41 = -(1/3)*l_probe*w4*w1*w17
    w42 = w4*w1*(w31 + w32 + w33 + w34 + w35 + w36)
    w43 = (x_debris - x_tug)*w10 - a_root*w18 - w9*w8 - (1/3)*l_probe*w22 - (1/3)*l_probe*w24 - (1/3)*l_probe*w26
    w44 = a_root*w4*w1*w6
    w45 = -w4*w1*w10
    w46 = -w4*w3*w8
    w47 = w4*w1*w10
    w48 = w4*w3*w8
    w49 = w4*w3*w10
    w50 = -w4*w1*w8
    w51 = w4*w1*w8
    w52 = -w4*w3*w10
    w53 = phi_1_dot*(w39 - (1/3)*l_probe*w4*w3*w22) + phi_2_dot*(w40 - (1/3)*l_probe*w4*w3*w24) + phi_3_dot*(w41 - (1/3)*l_probe*w4*w3*w26) + theta_debris_dot*(w42 - w4*w3*w43) + theta_tug_dot*(w44 - a_root*w4*w3*w18) + x_debris_dot*(w45 + w46) + x_tug_dot*(w47 + w48) + y_debris_dot*(w49 + w50) + y_tug_dot*(w51 + w52)
    w54 = phi_1_dot*(w39 + (1/3)*l_probe*w4*w3*w22) + phi_2_dot*(w40 + (1/3)*l_probe*w4*w3*w24) + phi_3_dot*(w41 + (1/3)*l_probe*w4*w3*w26) + theta_debris_dot*(w42 + w4*w3*w43) + theta_tug_dot*(w44 + a_root*w4*w3*w18) + x_debris_dot*(w48 + w45) + x_tug_dot*(w47 + w46) + y_debris_dot*(w50 + w52) + y_tug_dot*(w51 + w49)
    w55 = w19 + w20 + w21 + w23 + w25 + w27
    w56 = ca.if_else(ca.logic_and((d_exit >= w55), (d_throat <= w55)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w30,
        w38,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w53,
        w54,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((r_tip - w4*w3*w29 > 0), ca.fmax(0, -c_N*w30 - k_N*w53)*w56, 0),
        ca.if_else((r_tip - w4*w3*w37 > 0), ca.fmax(0, -c_N*w38 - k_N*w54)*w56, 0),
    ))
    return ca.Function("contact", [q, qd, p], [out_gap, out_gap_rate, out_normal_force], ["q", "qd", "p"], ["gap", "gap_rate", "normal_force"])


def nozzle_wall():
    """
    The nozzle's wall at axial position s in the debris frame [m] (the cone extended
    beyond its throat and exit planes): its radius R(s) = R_t + (s - d_t) (R_e - R_t) / (d_e - d_t)
    [m], and the largest |zeta| of the tip's centre clear of it, R(s) - r_tip / cos(alpha) [m],
    cos(alpha) = (d_e - d_t) / sqrt((d_e - d_t)^2 + (R_e - R_t)^2).
    """
    s = ca.SX.sym("s", 1)
    s_axial = s[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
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
