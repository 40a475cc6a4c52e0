# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 3 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 1a36828c9eea9792d9f2809544b8e7e2d8a2f3b2c45c6cc4baf73a1af6575716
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
INPUTS_SHA256 = '1a36828c9eea9792d9f2809544b8e7e2d8a2f3b2c45c6cc4baf73a1af6575716'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact')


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
    w0 = l_probe*mu
    w1 = m_tug + w0
    w2 = a_root*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (l_probe)**2*mu
    w5 = 5*w4/18
    w6 = -w5*ca.sin(phi_1)
    w7 = w4/6
    w8 = -w7*ca.sin(phi_2)
    w9 = w4/18
    w10 = -w9*ca.sin(phi_3)
    w11 = w2*ca.cos(theta_tug)
    w12 = w5*ca.cos(phi_1)
    w13 = w7*ca.cos(phi_2)
    w14 = w9*ca.cos(phi_3)
    w15 = -theta_tug
    w16 = a_root*w5*ca.cos(phi_1 + w15)
    w17 = a_root*w7*ca.cos(phi_2 + w15)
    w18 = a_root*w9*ca.cos(phi_3 + w15)
    w19 = (l_probe)**3*mu
    w20 = w19*ca.cos(phi_1 - phi_2)/18
    w21 = -phi_3
    w22 = w19/54
    w23 = w22*ca.cos(phi_1 + w21)
    w24 = w22*ca.cos(phi_2 + w21)
    out_M = ca.SX(ca.Sparsity.triplet(9, 9, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 6, 7, 8]), ca.vertcat(
        w1,
        w3,
        w6,
        w8,
        w10,
        w1,
        w11,
        w12,
        w13,
        w14,
        w3,
        w11,
        J_tug + (a_root)**2*w0,
        w16,
        w17,
        w18,
        w6,
        w12,
        w16,
        7*w19/81,
        w20,
        w23,
        w8,
        w13,
        w17,
        w20,
        4*w19/81,
        w24,
        w10,
        w14,
        w18,
        w23,
        w24,
        w19/81,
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
    w0 = (theta_tug_dot)**2
    w1 = a_root*w0
    w2 = w1*ca.cos(theta_tug)
    w3 = (phi_1_dot)**2
    w4 = w3*ca.cos(phi_1)
    w5 = l_probe/6
    w6 = l_probe/3
    w7 = mu*w6
    w8 = (phi_2_dot)**2
    w9 = w8*ca.cos(phi_2)
    w10 = w2 + w4*w6
    w11 = (phi_3_dot)**2
    w12 = w11*w5
    w13 = -d_throat
    w14 = d_exit + w13
    w15 = R_exit - R_throat
    w16 = (1/ca.sqrt((w14)**2 + (w15)**2))
    w17 = ca.sin(theta_debris)
    w18 = ca.cos(theta_debris)
    w19 = (1/(w14)**1)
    w20 = w15*w19
    w21 = w18*w20
    w22 = w17 + w21
    w23 = -theta_tug
    w24 = theta_debris + w23
    w25 = a_root*ca.cos(w24)
    w26 = -theta_debris
    w27 = phi_1 + w26
    w28 = w6*ca.cos(w27)
    w29 = phi_2 + w26
    w30 = w6*ca.cos(w29)
    w31 = phi_3 + w26
    w32 = w6*ca.cos(w31)
    w33 = -w17*y_debris + w17*y_tug - w18*x_debris + w18*x_tug + w25 + w28 + w30 + w32
    w34 = ca.if_else(ca.logic_and((d_exit >= w33), (d_throat <= w33)), 1, 0)
    w35 = ca.sin(w24)
    w36 = a_root*w35
    w37 = w17*x_tug
    w38 = w18*y_debris
    w39 = w17*x_debris
    w40 = w18*y_tug
    w41 = w6*ca.sin(w27)
    w42 = w6*ca.sin(w29)
    w43 = w6*ca.sin(w31)
    w44 = R_throat + w20*(w13 + w33)
    w45 = r_tip - w14*w16*(w36 + w37 + w38 - w39 - w40 - w41 - w42 - w43 + w44)
    w46 = w14*w16
    w47 = w17*w20
    w48 = -w18 + w47
    w49 = -w48
    w50 = w46*y_debris_dot
    w51 = w46*y_tug_dot
    w52 = -w22
    w53 = w46*x_debris_dot
    w54 = w20*w36
    w55 = -w25 + w54
    w56 = theta_tug_dot*w46
    w57 = w20*w41
    w58 = -w28 - w57
    w59 = phi_1_dot*w46
    w60 = w20*w42
    w61 = -w30 - w60
    w62 = phi_2_dot*w46
    w63 = w20*w43
    w64 = -w32 - w63
    w65 = phi_3_dot*w46
    w66 = -w36 - w37 - w38 + w39 + w40 + w41 + w42 + w43
    w67 = w20*w66 + w33
    w68 = theta_debris_dot*w46
    w69 = ca.if_else((w45 > 0), w34*ca.fmax(0, c_N*w45 - k_N*(w22*w46*x_tug_dot + w48*w51 + w49*w50 + w52*w53 + w55*w56 + w58*w59 + w61*w62 + w64*w65 + w67*w68)), 0)
    w70 = -w17 + w21
    w71 = r_tip - w14*w16*(w44 + w66)
    w72 = w18 + w47
    w73 = -w70
    w74 = -w72
    w75 = w25 + w54
    w76 = w28 - w57
    w77 = w30 - w60
    w78 = w32 - w63
    w79 = w15*w19*w66 - w33
    w80 = ca.if_else((w71 > 0), w34*ca.fmax(0, c_N*w71 - k_N*(w46*w70*x_tug_dot + w50*w74 + w51*w72 + w53*w73 + w56*w75 + w59*w76 + w62*w77 + w65*w78 + w68*w79)), 0)
    w81 = w15*w16
    w82 = w17*w81
    w83 = w18*w46
    w84 = w82 - w83
    w85 = (1/(v_slip)**1)
    w86 = -w33
    w87 = w81*(phi_1_dot*w28 + phi_2_dot*w30 + phi_3_dot*w32 + theta_debris_dot*w86 + theta_tug_dot*w25 + w17*x_debris_dot - w17*x_tug_dot - w18*y_debris_dot + w18*y_tug_dot)
    w88 = a_root*theta_tug_dot*w35 - phi_1_dot*w41 - phi_2_dot*w42 - phi_3_dot*w43 + theta_debris_dot*w66 - w17*y_debris_dot + w17*y_tug_dot - w18*x_debris_dot + w18*x_tug_dot
    w89 = mu_f*w69*ca.tanh(w85*(w46*w88 + w87))
    w90 = w82 + w83
    w91 = mu_f*w80*ca.tanh(w85*(w14*w16*w88 - w87))
    w92 = w1*ca.sin(theta_tug)
    w93 = w3*ca.sin(phi_1)
    w94 = w8*ca.sin(phi_2)
    w95 = w6*w93 + w92
    w96 = w18*w81
    w97 = w17*w46
    w98 = w96 + w97
    w99 = w96 - w97
    w100 = 2*phi_1_dot
    w101 = -2*theta_tug_dot + w100
    w102 = 3/(2*l_probe)
    w103 = D_bend*w102
    w104 = 2*phi_1
    w105 = -2*theta_tug + w104
    w106 = EJ*w102
    w107 = (l_probe)**2
    w108 = ca.sin(phi_1 + w23)
    w109 = a_root*w6
    w110 = w108*w109*w3
    w111 = ca.sin(phi_2 + w23)
    w112 = w111*w8
    w113 = ca.sin(phi_3 + w23)
    w114 = w25*w81
    w115 = 2*phi_2_dot
    w116 = w100 - w115
    w117 = 2*phi_2
    w118 = w104 - w117
    w119 = w107/18
    w120 = w1*w6
    w121 = w108*w120
    w122 = ca.sin(phi_1 - phi_2)
    w123 = w122*w8
    w124 = w107/9
    w125 = -phi_3
    w126 = ca.sin(phi_1 + w125)
    w127 = w11*w119
    w128 = w28*w81
    w129 = w41*w46
    w130 = -2*phi_3_dot + w115
    w131 = -2*phi_3 + w117
    w132 = w122*w3
    w133 = ca.sin(phi_2 + w125)
    w134 = w30*w81
    w135 = w42*w46
    w136 = w32*w81
    w137 = w43*w46
    w138 = w81*w86
    out_F = ca.SX(ca.Sparsity.triplet(9, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w14*w16*w22*w69 + w14*w16*w70*w80 - w7*(-w10 - w5*w9) - w7*(-w2 - w4*w5) - w7*(-w10 - w12*ca.cos(phi_3) - w6*w9) + w84*w89 - w90*w91,
        w14*w16*w48*w69 + w14*w16*w72*w80 - w7*(-w5*w93 - w92) - w7*(-w5*w94 - w95) - w7*(-w12*ca.sin(phi_3) - w6*w94 - w95) - w89*w98 + w91*w99,
        a_root*mu*w107*w108*w3/18 + w101*w103 + w105*w106 + w14*w16*w55*w69 + w14*w16*w75*w80 - w7*(-a_root*w112*w5 - w110) - w7*(-a_root*w113*w12 - w109*w112 - w110) - w89*(w114 + w36*w46) - w91*(a_root*w14*w16*w35 - w114),
        -mu*w1*w108*w119 - w101*w103 - w103*w116 - w105*w106 - w106*w118 + w14*w16*w58*w69 + w14*w16*w76*w80 - w7*(w119*w123 + w121) - w7*(w121 + w123*w124 + w126*w127) - w89*(w128 - w129) - w91*(-w128 - w129),
        w103*w116 - w103*w130 + w106*w118 - w106*w131 + w14*w16*w61*w69 + w14*w16*w77*w80 - w7*(w1*w111*w5 - w119*w132) - w7*(w111*w120 - w124*w132 + w127*w133) - w89*(w134 - w135) - w91*(-w134 - w135),
        w103*w130 + w106*w131 + w14*w16*w64*w69 + w14*w16*w78*w80 - w7*(a_root*l_probe*w0*w113/6 - w119*w126*w3 - w119*w133*w8) - w89*(w136 - w137) - w91*(-w136 - w137),
        w14*w16*w52*w69 + w14*w16*w73*w80 - w84*w89 + w90*w91,
        w14*w16*w49*w69 + w14*w16*w74*w80 + w89*w98 - w91*w99,
        w14*w16*w67*w69 + w14*w16*w79*w80 - w89*(w138 + w46*w66) - w91*(-w138 + w14*w16*w66),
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
    w0 = (theta_tug_dot)**2
    w1 = (phi_1_dot)**2
    w2 = (l_probe)**3*mu/648
    w3 = (phi_2_dot)**2
    w4 = (phi_3_dot)**2
    w5 = (x_tug_dot)**2 + (y_tug_dot)**2
    w6 = (l_probe)**2
    w7 = w1*w6
    w8 = l_probe/3
    w9 = phi_1_dot*w8
    w10 = x_tug_dot*ca.sin(phi_1)
    w11 = y_tug_dot*ca.cos(phi_1)
    w12 = -theta_tug
    w13 = phi_1 + w12
    w14 = a_root*theta_tug_dot
    w15 = w14*ca.cos(w13)
    w16 = 2*w14
    w17 = (a_root)**2*w0 - w16*x_tug_dot*ca.sin(theta_tug) + w16*y_tug_dot*ca.cos(theta_tug) + w5
    w18 = l_probe*mu/6
    w19 = w3*w6
    w20 = phi_2_dot*w8
    w21 = x_tug_dot*ca.sin(phi_2)
    w22 = y_tug_dot*ca.cos(phi_2)
    w23 = phi_1_dot*w6/9
    w24 = phi_1 - phi_2
    w25 = phi_2_dot*ca.cos(w24)
    w26 = w14*ca.cos(phi_2 + w12)
    w27 = 2*l_probe/3
    w28 = phi_1_dot*w27
    w29 = -w10*w28 + w11*w28 + w15*w28 + w17 + w7/9
    w30 = phi_2_dot*w27
    w31 = phi_3_dot*w8
    w32 = -phi_3
    w33 = phi_2 + w32
    w34 = 3*EJ/(2*l_probe)
    w35 = -d_throat
    w36 = d_exit + w35
    w37 = R_exit - R_throat
    w38 = (1/ca.sqrt((w36)**2 + (w37)**2))
    w39 = theta_debris + w12
    w40 = a_root*ca.sin(w39)
    w41 = ca.sin(theta_debris)
    w42 = w41*x_tug
    w43 = ca.cos(theta_debris)
    w44 = w43*y_debris
    w45 = w41*x_debris
    w46 = w43*y_tug
    w47 = -theta_debris
    w48 = phi_1 + w47
    w49 = w8*ca.sin(w48)
    w50 = phi_2 + w47
    w51 = w8*ca.sin(w50)
    w52 = phi_3 + w47
    w53 = w8*ca.sin(w52)
    w54 = a_root*ca.cos(w39) - w41*y_debris + w41*y_tug - w43*x_debris + w43*x_tug + w8*ca.cos(w48) + w8*ca.cos(w50) + w8*ca.cos(w52)
    w55 = R_throat + w37*(w35 + w54)/w36
    w56 = r_tip - w36*w38*(w40 + w42 + w44 - w45 - w46 - w49 - w51 - w53 + w55)
    w57 = c_N*ca.if_else(ca.logic_and((d_exit >= w54), (d_throat <= w54)), 1, 0)/2
    w58 = r_tip - w36*w38*(-w40 - w42 - w44 + w45 + w46 + w49 + w51 + w53 + w55)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*(theta_debris_dot)**2/2 + J_tug*w0/2 + m_debris*((x_debris_dot)**2 + (y_debris_dot)**2)/2 + m_tug*w5/2 + w1*w2 + w18*(-w10*w9 + w11*w9 + w15*w9 + w17 + w7/36) + w18*(w19/36 - w20*w21 + w20*w22 + w20*w26 + w23*w25 + w29) + w18*(2*phi_1_dot*w25*w6/9 + phi_2_dot*phi_3_dot*w6*ca.cos(w33)/9 + phi_3_dot*w23*ca.cos(phi_1 + w32) + w14*w31*ca.cos(phi_3 + w12) + w19/9 - w21*w30 + w22*w30 + w26*w30 + w29 - w31*x_tug_dot*ca.sin(phi_3) + w31*y_tug_dot*ca.cos(phi_3) + w4*w6/36) + w2*w3 + w2*w4,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w13)**2*w34 + (w24)**2*w34 + (w33)**2*w34,
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((w56 > 0), (w56)**2*w57, 0) + ca.if_else((w58 > 0), w57*(w58)**2, 0),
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
    w0 = l_probe*mu
    w1 = a_root*ca.sin(theta_tug)
    w2 = theta_tug_dot*w1
    w3 = ca.sin(phi_1)
    w4 = (l_probe)**2
    w5 = phi_1_dot*w4
    w6 = 5*mu*w5/18
    w7 = ca.sin(phi_2)
    w8 = phi_2_dot*w4
    w9 = mu*w8/6
    w10 = ca.sin(phi_3)
    w11 = phi_3_dot*w4
    w12 = mu*w11/18
    w13 = a_root*ca.cos(theta_tug)
    w14 = theta_tug_dot*w13
    w15 = ca.cos(phi_1)
    w16 = ca.cos(phi_2)
    w17 = ca.cos(phi_3)
    w18 = (l_probe)**3*mu/324
    w19 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w20 = l_probe/6
    w21 = w3*x_tug_dot
    w22 = w15*y_tug_dot
    w23 = phi_1_dot*w20
    w24 = -theta_tug
    w25 = a_root*ca.cos(phi_1 + w24)
    w26 = theta_tug_dot*w25
    w27 = w15*x_tug
    w28 = w3*y_tug
    w29 = (a_root)**2*theta_tug_dot - w1*x_tug_dot + w13*y_tug_dot + w14*x_tug + w19 + w2*y_tug
    w30 = w0/3
    w31 = w7*x_tug_dot
    w32 = w16*y_tug_dot
    w33 = ca.cos(phi_1 - phi_2)
    w34 = w33/18
    w35 = phi_2_dot*w20
    w36 = a_root*ca.cos(phi_2 + w24)
    w37 = theta_tug_dot*w36
    w38 = w16*x_tug
    w39 = w7*y_tug
    w40 = w5/9
    w41 = l_probe/3
    w42 = phi_1_dot*w41
    w43 = -w21*w41 + w22*w41 + w25*w42 + w26*w41 + w27*w42 + w28*w42 + w29 + w40
    w44 = w8/9
    w45 = w10*w20
    w46 = w17*w20
    w47 = -phi_3
    w48 = ca.cos(phi_1 + w47)/18
    w49 = ca.cos(phi_2 + w47)/18
    w50 = phi_2_dot*w41
    w51 = a_root*w20*ca.cos(phi_3 + w24)
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_debris_dot + m_tug*x_tug_dot - w0*w2 - w10*w12 - w3*w6 - w7*w9,
        m_debris*y_debris_dot + m_tug*y_tug_dot + w0*w14 + w0*y_tug_dot + w12*w17 + w15*w6 + w16*w9,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + m_debris*(x_debris*y_debris_dot - x_debris_dot*y_debris) + m_tug*w19 + phi_1_dot*w18 + phi_2_dot*w18 + phi_3_dot*w18 + w30*(-w20*w21 + w20*w22 + w20*w26 + w23*w25 + w23*w27 + w23*w28 + w29 + w5/36) + w30*(-w20*w31 + w20*w32 + w20*w37 + w34*w5 + w34*w8 + w35*w36 + w35*w38 + w35*w39 + w43 + w8/36) + w30*(phi_3_dot*w45*y_tug + phi_3_dot*w46*x_tug + phi_3_dot*w51 + theta_tug_dot*w51 + w11*w48 + w11*w49 + w11/36 - w31*w41 + w32*w41 + w33*w40 + w33*w44 + w36*w50 + w37*w41 + w38*w50 + w39*w50 + w43 + w44 - w45*x_tug_dot + w46*y_tug_dot + w48*w5 + w49*w8),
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
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*w0
    w5 = ca.cos(phi_1)
    w6 = (l_probe)**2
    w7 = mu*w6
    w8 = 5*w7/18
    w9 = ca.cos(phi_2)
    w10 = w7/6
    w11 = ca.cos(phi_3)
    w12 = w7/18
    w13 = ca.sin(theta_tug)
    w14 = ca.sin(phi_1)
    w15 = ca.sin(phi_2)
    w16 = ca.sin(phi_3)
    w17 = (x_tug)**2 + (y_tug)**2
    w18 = -theta_tug
    w19 = ca.cos(phi_1 + w18)
    w20 = l_probe/3
    w21 = a_root*w20
    w22 = w20*x_tug
    w23 = w20*y_tug
    w24 = 2*a_root
    w25 = (a_root)**2 + w13*w24*y_tug + w17 + w24*w3*x_tug
    w26 = w0/3
    w27 = ca.cos(phi_1 - phi_2)
    w28 = w6/9
    w29 = ca.cos(phi_2 + w18)
    w30 = 2*l_probe/3
    w31 = a_root*w30
    w32 = w30*x_tug
    w33 = w30*y_tug
    w34 = w14*w33 + w19*w31 + w25 + w32*w5
    w35 = -phi_3
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_debris + m_tug*x_tug + w0*x_tug + w10*w9 + w11*w12 + w3*w4 + w5*w8),
        w2*(m_debris*y_debris + m_tug*y_tug + w0*y_tug + w10*w15 + w12*w16 + w13*w4 + w14*w8),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/108 + m_debris*((x_debris)**2 + (y_debris)**2) + m_tug*w17 + w26*(w14*w23 + w19*w21 + w22*w5 + w25 + w6/36) + w26*(w15*w23 + w21*w29 + w22*w9 + w27*w28 + w34 + 5*w6/36) + w26*(w11*w22 + w15*w33 + w16*w23 + w21*ca.cos(phi_3 + w18) + 2*w27*w6/9 + w28*ca.cos(phi_1 + w35) + w28*ca.cos(phi_2 + w35) + w29*w31 + w32*w9 + w34 + w6/4),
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
    w0 = ca.cos(theta_debris)
    w1 = ca.sin(theta_debris)
    w2 = theta_debris - theta_tug
    w3 = a_root*ca.cos(w2)
    w4 = -theta_debris
    w5 = phi_1 + w4
    w6 = l_probe/3
    w7 = w6*ca.cos(w5)
    w8 = phi_2 + w4
    w9 = w6*ca.cos(w8)
    w10 = phi_3 + w4
    w11 = w6*ca.cos(w10)
    w12 = -w0*x_debris + w0*x_tug - w1*y_debris + w1*y_tug + w11 + w3 + w7 + w9
    w13 = ca.sin(w2)
    w14 = w6*ca.sin(w5)
    w15 = w6*ca.sin(w8)
    w16 = w6*ca.sin(w10)
    w17 = -a_root*w13 - w0*y_debris + w0*y_tug + w1*x_debris - w1*x_tug + w14 + w15 + w16
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w12,
        w17,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*theta_tug_dot*w13 - phi_1_dot*w14 - phi_2_dot*w15 - phi_3_dot*w16 + theta_debris_dot*w17 - w0*x_debris_dot + w0*x_tug_dot - w1*y_debris_dot + w1*y_tug_dot,
        phi_1_dot*w7 + phi_2_dot*w9 + phi_3_dot*w11 - theta_debris_dot*w12 + theta_tug_dot*w3 - w0*y_debris_dot + w0*y_tug_dot + w1*x_debris_dot - w1*x_tug_dot,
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
    w0 = 3/l_probe
    w1 = D_bend*w0
    w2 = EJ*w0
    out_moments = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -w1*(phi_1_dot - theta_tug_dot) - w2*(phi_1 - theta_tug),
        -w1*(-phi_1_dot + phi_2_dot) - w2*(-phi_1 + phi_2),
        -w1*(-phi_2_dot + phi_3_dot) - w2*(-phi_2 + phi_3),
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
    w0 = a_root*ca.cos(theta_tug)
    w1 = l_probe/3
    w2 = w1*ca.cos(phi_1)
    w3 = l_probe/6
    w4 = w3*ca.cos(phi_2)
    w5 = a_root*ca.sin(theta_tug)
    w6 = w1*ca.sin(phi_1)
    w7 = w3*ca.sin(phi_2)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w0 + w2 + w4 + x_tug,
        w5 + w6 + w7 + y_tug,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w6 - phi_2_dot*w7 - theta_tug_dot*w5 + x_tug_dot,
        phi_1_dot*w2 + phi_2_dot*w4 + theta_tug_dot*w0 + y_tug_dot,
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
    w0 = -d_throat
    w1 = d_exit + w0
    w2 = R_exit - R_throat
    w3 = (1/ca.sqrt((w1)**2 + (w2)**2))
    w4 = theta_debris - theta_tug
    w5 = a_root*ca.sin(w4)
    w6 = ca.sin(theta_debris)
    w7 = w6*x_tug
    w8 = ca.cos(theta_debris)
    w9 = w8*y_debris
    w10 = w6*x_debris
    w11 = w8*y_tug
    w12 = -theta_debris
    w13 = phi_1 + w12
    w14 = l_probe/3
    w15 = w14*ca.sin(w13)
    w16 = phi_2 + w12
    w17 = w14*ca.sin(w16)
    w18 = phi_3 + w12
    w19 = w14*ca.sin(w18)
    w20 = a_root*ca.cos(w4)
    w21 = w14*ca.cos(w13)
    w22 = w14*ca.cos(w16)
    w23 = w14*ca.cos(w18)
    w24 = w20 + w21 + w22 + w23 - w6*y_debris + w6*y_tug - w8*x_debris + w8*x_tug
    w25 = (1/(w1)**1)
    w26 = w2*w25
    w27 = R_throat + w26*(w0 + w24)
    w28 = r_tip - w1*w3*(-w10 - w11 - w15 - w17 - w19 + w27 + w5 + w7 + w9)
    w29 = -w28
    w30 = w10 + w11 + w15 + w17 + w19 - w5 - w7 - w9
    w31 = r_tip - w1*w3*(w27 + w30)
    w32 = -w31
    w33 = w26*w8
    w34 = w33 + w6
    w35 = w1*w3
    w36 = w35*x_tug_dot
    w37 = w26*w6
    w38 = w37 - w8
    w39 = w35*y_debris_dot
    w40 = w35*y_tug_dot
    w41 = w35*x_debris_dot
    w42 = w26*w5
    w43 = theta_tug_dot*w35
    w44 = w15*w26
    w45 = phi_1_dot*w35
    w46 = w17*w26
    w47 = phi_2_dot*w35
    w48 = w19*w26
    w49 = phi_3_dot*w35
    w50 = theta_debris_dot*w35
    w51 = w34*w36 - w34*w41 - w38*w39 + w38*w40 + w43*(-w20 + w42) + w45*(-w21 - w44) + w47*(-w22 - w46) + w49*(-w23 - w48) + w50*(w24 + w26*w30)
    w52 = w37 + w8
    w53 = w33 - w6
    w54 = w36*w53 - w39*w52 + w40*w52 - w41*w53 + w43*(w20 + w42) + w45*(w21 - w44) + w47*(w22 - w46) + w49*(w23 - w48) + w50*(w2*w25*w30 - w24)
    w55 = ca.if_else(ca.logic_and((d_exit >= w24), (d_throat <= w24)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w29,
        w32,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w51,
        w54,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((w28 > 0), w55*ca.fmax(0, -c_N*w29 - k_N*w51), 0),
        ca.if_else((w31 > 0), w55*ca.fmax(0, -c_N*w32 - k_N*w54), 0),
    ))
    return ca.Function("contact", [q, qd, p], [out_gap, out_gap_rate, out_normal_force], ["q", "qd", "p"], ["gap", "gap_rate", "normal_force"])
