# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 10 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 7388fa406c4fb7008fff6cde27bf14dd789ad7c8311f8ce72eda40b73bfd1bf3
"""
Tug + 10-link probe + debris, docking configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'docking'
LINKS = 10
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('phi_4', 'rad'), ('phi_5', 'rad'), ('phi_6', 'rad'), ('phi_7', 'rad'), ('phi_8', 'rad'), ('phi_9', 'rad'), ('phi_10', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '7388fa406c4fb7008fff6cde27bf14dd789ad7c8311f8ce72eda40b73bfd1bf3'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_tug + w0
    w2 = a_root*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (l_probe)**2*mu
    w5 = 19*w4/200
    w6 = -w5*ca.sin(phi_1)
    w7 = 17*w4/200
    w8 = -w7*ca.sin(phi_2)
    w9 = 3*w4/40
    w10 = -w9*ca.sin(phi_3)
    w11 = 13*w4/200
    w12 = -w11*ca.sin(phi_4)
    w13 = 11*w4/200
    w14 = -w13*ca.sin(phi_5)
    w15 = 9*w4/200
    w16 = -w15*ca.sin(phi_6)
    w17 = 7*w4/200
    w18 = -w17*ca.sin(phi_7)
    w19 = w4/40
    w20 = -w19*ca.sin(phi_8)
    w21 = 3*w4/200
    w22 = -w21*ca.sin(phi_9)
    w23 = w4/200
    w24 = -w23*ca.sin(phi_10)
    w25 = w2*ca.cos(theta_tug)
    w26 = w5*ca.cos(phi_1)
    w27 = w7*ca.cos(phi_2)
    w28 = w9*ca.cos(phi_3)
    w29 = w11*ca.cos(phi_4)
    w30 = w13*ca.cos(phi_5)
    w31 = w15*ca.cos(phi_6)
    w32 = w17*ca.cos(phi_7)
    w33 = w19*ca.cos(phi_8)
    w34 = w21*ca.cos(phi_9)
    w35 = w23*ca.cos(phi_10)
    w36 = -theta_tug
    w37 = a_root*w5*ca.cos(phi_1 + w36)
    w38 = a_root*w7*ca.cos(phi_2 + w36)
    w39 = a_root*w9*ca.cos(phi_3 + w36)
    w40 = a_root*w11*ca.cos(phi_4 + w36)
    w41 = a_root*w13*ca.cos(phi_5 + w36)
    w42 = a_root*w15*ca.cos(phi_6 + w36)
    w43 = a_root*w17*ca.cos(phi_7 + w36)
    w44 = a_root*w19*ca.cos(phi_8 + w36)
    w45 = a_root*w21*ca.cos(phi_9 + w36)
    w46 = a_root*w23*ca.cos(phi_10 + w36)
    w47 = (l_probe)**3*mu
    w48 = -phi_2
    w49 = 17*w47*ca.cos(phi_1 + w48)/2000
    w50 = -phi_3
    w51 = 3*w47/400
    w52 = w51*ca.cos(phi_1 + w50)
    w53 = -phi_4
    w54 = 13*w47/2000
    w55 = w54*ca.cos(phi_1 + w53)
    w56 = -phi_5
    w57 = 11*w47/2000
    w58 = w57*ca.cos(phi_1 + w56)
    w59 = -phi_6
    w60 = 9*w47/2000
    w61 = w60*ca.cos(phi_1 + w59)
    w62 = -phi_7
    w63 = 7*w47/2000
    w64 = w63*ca.cos(phi_1 + w62)
    w65 = -phi_8
    w66 = w47/400
    w67 = w66*ca.cos(phi_1 + w65)
    w68 = -phi_9
    w69 = 3*w47/2000
    w70 = w69*ca.cos(phi_1 + w68)
    w71 = w47/2000
    w72 = w71*ca.cos(phi_1 - phi_10)
    w73 = w51*ca.cos(phi_2 + w50)
    w74 = w54*ca.cos(phi_2 + w53)
    w75 = w57*ca.cos(phi_2 + w56)
    w76 = w60*ca.cos(phi_2 + w59)
    w77 = w63*ca.cos(phi_2 + w62)
    w78 = w66*ca.cos(phi_2 + w65)
    w79 = w69*ca.cos(phi_2 + w68)
    w80 = w71*ca.cos(phi_10 + w48)
    w81 = w54*ca.cos(phi_3 + w53)
    w82 = w57*ca.cos(phi_3 + w56)
    w83 = w60*ca.cos(phi_3 + w59)
    w84 = w63*ca.cos(phi_3 + w62)
    w85 = w66*ca.cos(phi_3 + w65)
    w86 = w69*ca.cos(phi_3 + w68)
    w87 = w71*ca.cos(phi_10 + w50)
    w88 = w57*ca.cos(phi_4 + w56)
    w89 = w60*ca.cos(phi_4 + w59)
    w90 = w63*ca.cos(phi_4 + w62)
    w91 = w66*ca.cos(phi_4 + w65)
    w92 = w69*ca.cos(phi_4 + w68)
    w93 = w71*ca.cos(phi_10 + w53)
    w94 = w60*ca.cos(phi_5 + w59)
    w95 = w63*ca.cos(phi_5 + w62)
    w96 = w66*ca.cos(phi_5 + w65)
    w97 = w69*ca.cos(phi_5 + w68)
    w98 = w71*ca.cos(phi_10 + w56)
    w99 = w63*ca.cos(phi_6 + w62)
    w100 = w66*ca.cos(phi_6 + w65)
    w101 = w69*ca.cos(phi_6 + w68)
    w102 = w71*ca.cos(phi_10 + w59)
    w103 = w66*ca.cos(phi_7 + w65)
    w104 = w69*ca.cos(phi_7 + w68)
    w105 = w71*ca.cos(phi_10 + w62)
    w106 = w69*ca.cos(phi_8 + w68)
    w107 = w71*ca.cos(phi_10 + w65)
    w108 = w71*ca.cos(phi_10 + w68)
    out_M = ca.SX(ca.Sparsity.triplet(16, 16, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 14, 15]), ca.vertcat(
        w1,
        w3,
        w6,
        w8,
        w10,
        w12,
        w14,
        w16,
        w18,
        w20,
        w22,
        w24,
        w1,
        w25,
        w26,
        w27,
        w28,
        w29,
        w30,
        w31,
        w32,
        w33,
        w34,
        w35,
        w3,
        w25,
        J_tug + (a_root)**2*w0,
        w37,
        w38,
        w39,
        w40,
        w41,
        w42,
        w43,
        w44,
        w45,
        w46,
        w6,
        w26,
        w37,
        7*w47/750,
        w49,
        w52,
        w55,
        w58,
        w61,
        w64,
        w67,
        w70,
        w72,
        w8,
        w27,
        w38,
        w49,
        w47/120,
        w73,
        w74,
        w75,
        w76,
        w77,
        w78,
        w79,
        w80,
        w10,
        w28,
        w39,
        w52,
        w73,
        11*w47/1500,
        w81,
        w82,
        w83,
        w84,
        w85,
        w86,
        w87,
        w12,
        w29,
        w40,
        w55,
        w74,
        w81,
        19*w47/3000,
        w88,
        w89,
        w90,
        w91,
        w92,
        w93,
        w14,
        w30,
        w41,
        w58,
        w75,
        w82,
        w88,
        2*w47/375,
        w94,
        w95,
        w96,
        w97,
        w98,
        w16,
        w31,
        w42,
        w61,
        w76,
        w83,
        w89,
        w94,
        13*w47/3000,
        w99,
        w100,
        w101,
        w102,
        w18,
        w32,
        w43,
        w64,
        w77,
        w84,
        w90,
        w95,
        w99,
        w47/300,
        w103,
        w104,
        w105,
        w20,
        w33,
        w44,
        w67,
        w78,
        w85,
        w91,
        w96,
        w100,
        w103,
        7*w47/3000,
        w106,
        w107,
        w22,
        w34,
        w45,
        w70,
        w79,
        w86,
        w92,
        w97,
        w101,
        w104,
        w106,
        w47/750,
        w108,
        w24,
        w35,
        w46,
        w72,
        w80,
        w87,
        w93,
        w98,
        w102,
        w105,
        w107,
        w108,
        w47/3000,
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
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (theta_tug_dot)**2
    w1 = a_root*w0
    w2 = w1*ca.cos(theta_tug)
    w3 = (phi_1_dot)**2
    w4 = w3*ca.cos(phi_1)
    w5 = l_probe/20
    w6 = l_probe/10
    w7 = mu*w6
    w8 = (phi_2_dot)**2
    w9 = w8*ca.cos(phi_2)
    w10 = w2 + w4*w6
    w11 = (phi_3_dot)**2
    w12 = w11*ca.cos(phi_3)
    w13 = w10 + w6*w9
    w14 = (phi_4_dot)**2
    w15 = w14*ca.cos(phi_4)
    w16 = w12*w6 + w13
    w17 = (phi_5_dot)**2
    w18 = w17*ca.cos(phi_5)
    w19 = w15*w6 + w16
    w20 = (phi_6_dot)**2
    w21 = w20*ca.cos(phi_6)
    w22 = w18*w6 + w19
    w23 = (phi_7_dot)**2
    w24 = w23*ca.cos(phi_7)
    w25 = w21*w6 + w22
    w26 = (phi_8_dot)**2
    w27 = w26*ca.cos(phi_8)
    w28 = w24*w6 + w25
    w29 = (phi_9_dot)**2
    w30 = w29*ca.cos(phi_9)
    w31 = w27*w6 + w28
    w32 = (phi_10_dot)**2
    w33 = w32*w5
    w34 = -d_throat
    w35 = d_exit + w34
    w36 = -R_throat
    w37 = R_exit + w36
    w38 = (1/ca.sqrt((w35)**2 + (w37)**2))
    w39 = ca.sin(theta_debris)
    w40 = ca.cos(theta_debris)
    w41 = (1/(w35)**1)
    w42 = w37*w41
    w43 = w40*w42
    w44 = w39 + w43
    w45 = -theta_tug
    w46 = theta_debris + w45
    w47 = a_root*ca.cos(w46)
    w48 = -theta_debris
    w49 = phi_1 + w48
    w50 = w6*ca.cos(w49)
    w51 = phi_10 + w48
    w52 = w6*ca.cos(w51)
    w53 = phi_2 + w48
    w54 = w6*ca.cos(w53)
    w55 = phi_3 + w48
    w56 = w6*ca.cos(w55)
    w57 = phi_4 + w48
    w58 = w6*ca.cos(w57)
    w59 = phi_5 + w48
    w60 = w6*ca.cos(w59)
    w61 = phi_6 + w48
    w62 = w6*ca.cos(w61)
    w63 = phi_7 + w48
    w64 = w6*ca.cos(w63)
    w65 = phi_8 + w48
    w66 = w6*ca.cos(w65)
    w67 = phi_9 + w48
    w68 = w6*ca.cos(w67)
    w69 = -w39*y_debris + w39*y_tug - w40*x_debris + w40*x_tug + w47 + w50 + w52 + w54 + w56 + w58 + w60 + w62 + w64 + w66 + w68
    w70 = ca.if_else(ca.logic_and((d_exit >= w69), (d_throat <= w69)), 1, 0)
    w71 = w34 + w69
    w72 = ca.sin(w46)
    w73 = a_root*w72
    w74 = w6*ca.sin(w49)
    w75 = w6*ca.sin(w51)
    w76 = w6*ca.sin(w53)
    w77 = w6*ca.sin(w55)
    w78 = w6*ca.sin(w57)
    w79 = w6*ca.sin(w59)
    w80 = w6*ca.sin(w61)
    w81 = w6*ca.sin(w63)
    w82 = w6*ca.sin(w65)
    w83 = w6*ca.sin(w67)
    w84 = w39*x_debris - w39*x_tug - w40*y_debris + w40*y_tug - w73 + w74 + w75 + w76 + w77 + w78 + w79 + w80 + w81 + w82 + w83
    w85 = r_tip - w35*w38*(-w36 + w37*w41*w71 - w84)
    w86 = w35*w38
    w87 = w39*w42
    w88 = -w40 + w87
    w89 = -w88
    w90 = w86*y_debris_dot
    w91 = w86*y_tug_dot
    w92 = -w44
    w93 = w86*x_debris_dot
    w94 = w42*w73
    w95 = -w47 + w94
    w96 = theta_tug_dot*w86
    w97 = w42*w75
    w98 = -w52 - w97
    w99 = phi_10_dot*w86
    w100 = w42*w74
    w101 = -w100 - w50
    w102 = phi_1_dot*w86
    w103 = w42*w76
    w104 = -w103 - w54
    w105 = phi_2_dot*w86
    w106 = w42*w77
    w107 = -w106 - w56
    w108 = phi_3_dot*w86
    w109 = w42*w78
    w110 = -w109 - w58
    w111 = phi_4_dot*w86
    w112 = w42*w79
    w113 = -w112 - w60
    w114 = phi_5_dot*w86
    w115 = w42*w80
    w116 = -w115 - w62
    w117 = phi_6_dot*w86
    w118 = w42*w81
    w119 = -w118 - w64
    w120 = phi_7_dot*w86
    w121 = w42*w82
    w122 = -w121 - w66
    w123 = phi_8_dot*w86
    w124 = w42*w83
    w125 = -w124 - w68
    w126 = phi_9_dot*w86
    w127 = w42*w84 + w69
    w128 = theta_debris_dot*w86
    w129 = ca.if_else((w85 > 0), w70*ca.fmax(0, c_N*w85 - k_N*(w101*w102 + w104*w105 + w107*w108 + w110*w111 + w113*w114 + w116*w117 + w119*w120 + w122*w123 + w125*w126 + w127*w128 + w44*w86*x_tug_dot + w88*w91 + w89*w90 + w92*w93 + w95*w96 + w98*w99)), 0)
    w130 = -w39 + w43
    w131 = r_tip - w35*w38*(R_throat + w42*w71 + w84)
    w132 = w40 + w87
    w133 = -w130
    w134 = -w132
    w135 = w47 + w94
    w136 = w52 - w97
    w137 = -w100 + w50
    w138 = -w103 + w54
    w139 = -w106 + w56
    w140 = -w109 + w58
    w141 = -w112 + w60
    w142 = -w115 + w62
    w143 = -w118 + w64
    w144 = -w121 + w66
    w145 = -w124 + w68
    w146 = w37*w41*w84 - w69
    w147 = ca.if_else((w131 > 0), w70*ca.fmax(0, c_N*w131 - k_N*(w102*w137 + w105*w138 + w108*w139 + w111*w140 + w114*w141 + w117*w142 + w120*w143 + w123*w144 + w126*w145 + w128*w146 + w130*w86*x_tug_dot + w132*w91 + w133*w93 + w134*w90 + w135*w96 + w136*w99)), 0)
    w148 = w37*w38
    w149 = w148*w39
    w150 = w40*w86
    w151 = w149 - w150
    w152 = (1/(v_slip)**1)
    w153 = -w69
    w154 = w148*(phi_10_dot*w52 + phi_1_dot*w50 + phi_2_dot*w54 + phi_3_dot*w56 + phi_4_dot*w58 + phi_5_dot*w60 + phi_6_dot*w62 + phi_7_dot*w64 + phi_8_dot*w66 + phi_9_dot*w68 + theta_debris_dot*w153 + theta_tug_dot*w47 + w39*x_debris_dot - w39*x_tug_dot - w40*y_debris_dot + w40*y_tug_dot)
    w155 = a_root*theta_tug_dot*w72 - phi_10_dot*w75 - phi_1_dot*w74 - phi_2_dot*w76 - phi_3_dot*w77 - phi_4_dot*w78 - phi_5_dot*w79 - phi_6_dot*w80 - phi_7_dot*w81 - phi_8_dot*w82 - phi_9_dot*w83 + theta_debris_dot*w84 - w39*y_debris_dot + w39*y_tug_dot - w40*x_debris_dot + w40*x_tug_dot
    w156 = mu_f*w129*ca.tanh(w152*(w154 + w155*w86))
    w157 = w149 + w150
    w158 = mu_f*w147*ca.tanh(w152*(-w154 + w155*w35*w38))
    w159 = w1*ca.sin(theta_tug)
    w160 = w3*ca.sin(phi_1)
    w161 = w8*ca.sin(phi_2)
    w162 = w159 + w160*w6
    w163 = w11*ca.sin(phi_3)
    w164 = w161*w6 + w162
    w165 = w14*ca.sin(phi_4)
    w166 = w163*w6 + w164
    w167 = w17*ca.sin(phi_5)
    w168 = w165*w6 + w166
    w169 = w20*ca.sin(phi_6)
    w170 = w167*w6 + w168
    w171 = w23*ca.sin(phi_7)
    w172 = w169*w6 + w170
    w173 = w26*ca.sin(phi_8)
    w174 = w171*w6 + w172
    w175 = w29*ca.sin(phi_9)
    w176 = w173*w6 + w174
    w177 = w148*w40
    w178 = w39*w86
    w179 = w177 + w178
    w180 = w177 - w178
    w181 = 2*phi_1_dot
    w182 = -2*theta_tug_dot + w181
    w183 = 5/l_probe
    w184 = D_bend*w183
    w185 = 2*phi_1
    w186 = -2*theta_tug + w185
    w187 = EJ*w183
    w188 = (l_probe)**2
    w189 = ca.sin(phi_1 + w45)
    w190 = a_root*w6
    w191 = w189*w190*w3
    w192 = ca.sin(phi_2 + w45)
    w193 = w192*w8
    w194 = a_root*w5
    w195 = ca.sin(phi_3 + w45)
    w196 = w11*w195
    w197 = w190*w193 + w191
    w198 = ca.sin(phi_4 + w45)
    w199 = w14*w198
    w200 = w190*w196 + w197
    w201 = ca.sin(phi_5 + w45)
    w202 = w17*w201
    w203 = w190*w199 + w200
    w204 = ca.sin(phi_6 + w45)
    w205 = w20*w204
    w206 = w190*w202 + w203
    w207 = ca.sin(phi_7 + w45)
    w208 = w207*w23
    w209 = w190*w205 + w206
    w210 = ca.sin(phi_8 + w45)
    w211 = w210*w26
    w212 = w190*w208 + w209
    w213 = ca.sin(phi_9 + w45)
    w214 = w213*w29
    w215 = w190*w211 + w212
    w216 = ca.sin(phi_10 + w45)
    w217 = w148*w47
    w218 = 2*phi_2_dot
    w219 = w181 - w218
    w220 = 2*phi_2
    w221 = w185 - w220
    w222 = w188/200
    w223 = w1*w6
    w224 = w189*w223
    w225 = -phi_2
    w226 = ca.sin(phi_1 + w225)
    w227 = w226*w8
    w228 = -phi_3
    w229 = ca.sin(phi_1 + w228)
    w230 = w11*w229
    w231 = w188/100
    w232 = w224 + w227*w231
    w233 = -phi_4
    w234 = ca.sin(phi_1 + w233)
    w235 = w14*w234
    w236 = w230*w231 + w232
    w237 = -phi_5
    w238 = ca.sin(phi_1 + w237)
    w239 = w17*w238
    w240 = w231*w235 + w236
    w241 = -phi_6
    w242 = ca.sin(phi_1 + w241)
    w243 = w20*w242
    w244 = w231*w239 + w240
    w245 = -phi_7
    w246 = ca.sin(phi_1 + w245)
    w247 = w23*w246
    w248 = w231*w243 + w244
    w249 = -phi_8
    w250 = ca.sin(phi_1 + w249)
    w251 = w250*w26
    w252 = w231*w247 + w248
    w253 = -phi_9
    w254 = ca.sin(phi_1 + w253)
    w255 = w254*w29
    w256 = w231*w251 + w252
    w257 = ca.sin(phi_1 - phi_10)
    w258 = w222*w32
    w259 = w148*w50
    w260 = w74*w86
    w261 = 2*phi_3_dot
    w262 = w218 - w261
    w263 = 2*phi_3
    w264 = w220 - w263
    w265 = w1*w5
    w266 = w226*w3
    w267 = ca.sin(phi_2 + w228)
    w268 = w11*w267
    w269 = w192*w223 - w231*w266
    w270 = ca.sin(phi_2 + w233)
    w271 = w14*w270
    w272 = w231*w268 + w269
    w273 = ca.sin(phi_2 + w237)
    w274 = w17*w273
    w275 = w231*w271 + w272
    w276 = ca.sin(phi_2 + w241)
    w277 = w20*w276
    w278 = w231*w274 + w275
    w279 = ca.sin(phi_2 + w245)
    w280 = w23*w279
    w281 = w231*w277 + w278
    w282 = ca.sin(phi_2 + w249)
    w283 = w26*w282
    w284 = w231*w280 + w281
    w285 = ca.sin(phi_2 + w253)
    w286 = w285*w29
    w287 = w231*w283 + w284
    w288 = ca.sin(phi_10 + w225)
    w289 = w148*w54
    w290 = w76*w86
    w291 = 2*phi_4_dot
    w292 = w261 - w291
    w293 = 2*phi_4
    w294 = w263 - w293
    w295 = w229*w3
    w296 = w267*w8
    w297 = ca.sin(phi_3 + w233)
    w298 = w14*w297
    w299 = w195*w223 - w231*w295 - w231*w296
    w300 = ca.sin(phi_3 + w237)
    w301 = w17*w300
    w302 = w231*w298 + w299
    w303 = ca.sin(phi_3 + w241)
    w304 = w20*w303
    w305 = w231*w301 + w302
    w306 = ca.sin(phi_3 + w245)
    w307 = w23*w306
    w308 = w231*w304 + w305
    w309 = ca.sin(phi_3 + w249)
    w310 = w26*w309
    w311 = w231*w307 + w308
    w312 = ca.sin(phi_3 + w253)
    w313 = w29*w312
    w314 = w231*w310 + w311
    w315 = ca.sin(phi_10 + w228)
    w316 = w148*w56
    w317 = w77*w86
    w318 = 2*phi_5_dot
    w319 = w291 - w318
    w320 = 2*phi_5
    w321 = w293 - w320
    w322 = w234*w3
    w323 = w270*w8
    w324 = w11*w297
    w325 = w231*w322
    w326 = w231*w323
    w327 = w231*w324
    w328 = ca.sin(phi_4 + w237)
    w329 = ca.sin(phi_4 + w241)
    w330 = w20*w329
    w331 = w17*w231*w328 + w198*w223 - w325 - w326 - w327
    w332 = ca.sin(phi_4 + w245)
    w333 = w23*w332
    w334 = w231*w330 + w331
    w335 = ca.sin(phi_4 + w249)
    w336 = w26*w335
    w337 = w231*w333 + w334
    w338 = ca.sin(phi_4 + w253)
    w339 = w29*w338
    w340 = w231*w336 + w337
    w341 = ca.sin(phi_10 + w233)
    w342 = w148*w58
    w343 = w78*w86
    w344 = 2*phi_6_dot
    w345 = w318 - w344
    w346 = 2*phi_6
    w347 = w320 - w346
    w348 = w238*w3
    w349 = w273*w8
    w350 = w11*w300
    w351 = w14*w328
    w352 = ca.sin(phi_5 + w241)
    w353 = w231*w348
    w354 = w231*w349
    w355 = w231*w350
    w356 = w231*w351
    w357 = -a_root*l_probe*w0*w201/10 + w353 + w354 + w355 + w356
    w358 = ca.sin(phi_5 + w245)
    w359 = ca.sin(phi_5 + w249)
    w360 = w26*w359
    w361 = w20*w231*w352 + w201*w223 + w23*w231*w358 - w353 - w354 - w355 - w356
    w362 = ca.sin(phi_5 + w253)
    w363 = w29*w362
    w364 = w231*w360 + w361
    w365 = ca.sin(phi_10 + w237)
    w366 = w148*w60
    w367 = w79*w86
    w368 = 2*phi_7_dot
    w369 = w344 - w368
    w370 = 2*phi_7
    w371 = w346 - w370
    w372 = w242*w3
    w373 = w276*w8
    w374 = w11*w303
    w375 = w14*w329
    w376 = w17*w352
    w377 = ca.sin(phi_6 + w245)
    w378 = -a_root*l_probe*w0*w204/10 + w231*w372 + w231*w373 + w231*w374 + w231*w375 + w231*w376
    w379 = ca.sin(phi_6 + w249)
    w380 = -w188*w23*w377/100 + w378
    w381 = ca.sin(phi_6 + w253)
    w382 = -w188*w26*w379/100 + w380
    w383 = ca.sin(phi_10 + w241)
    w384 = w148*w62
    w385 = w80*w86
    w386 = 2*phi_8_dot
    w387 = w368 - w386
    w388 = 2*phi_8
    w389 = w370 - w388
    w390 = w246*w3
    w391 = w279*w8
    w392 = w11*w306
    w393 = w14*w332
    w394 = w17*w358
    w395 = w20*w377
    w396 = ca.sin(phi_7 + w249)
    w397 = -a_root*l_probe*w0*w207/10 + w231*w390 + w231*w391 + w231*w392 + w231*w393 + w231*w394 + w231*w395
    w398 = ca.sin(phi_7 + w253)
    w399 = -w188*w26*w396/100 + w397
    w400 = ca.sin(phi_10 + w245)
    w401 = w148*w64
    w402 = w81*w86
    w403 = -2*phi_9_dot
    w404 = w386 + w403
    w405 = -2*phi_9
    w406 = w388 + w405
    w407 = w250*w3
    w408 = w282*w8
    w409 = w11*w309
    w410 = w14*w335
    w411 = w17*w359
    w412 = w20*w379
    w413 = w23*w396
    w414 = ca.sin(phi_8 + w253)
    w415 = -a_root*l_probe*w0*w210/10 + w231*w407 + w231*w408 + w231*w409 + w231*w410 + w231*w411 + w231*w412 + w231*w413
    w416 = ca.sin(phi_10 + w249)
    w417 = w148*w66
    w418 = w82*w86
    w419 = 2*phi_10_dot + w403
    w420 = 2*phi_10 + w405
    w421 = w254*w3
    w422 = w285*w8
    w423 = w11*w312
    w424 = w14*w338
    w425 = w17*w362
    w426 = w20*w381
    w427 = w23*w398
    w428 = w26*w414
    w429 = ca.sin(phi_10 + w253)
    w430 = w148*w68
    w431 = w83*w86
    w432 = w148*w52
    w433 = w75*w86
    w434 = w148*w153
    out_F = ca.SX(ca.Sparsity.triplet(16, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w129*w35*w38*w44 + w130*w147*w35*w38 + w151*w156 - w157*w158 - w7*(-w10 - w5*w9) - w7*(-w2 - w4*w5) - w7*(-w12*w5 - w13) - w7*(-w15*w5 - w16) - w7*(-w18*w5 - w19) - w7*(-w21*w5 - w22) - w7*(-w24*w5 - w25) - w7*(-w27*w5 - w28) - w7*(-w30*w5 - w31) - w7*(-w30*w6 - w31 - w33*ca.cos(phi_10)),
        w129*w35*w38*w88 + w132*w147*w35*w38 - w156*w179 + w158*w180 - w7*(-w159 - w160*w5) - w7*(-w161*w5 - w162) - w7*(-w163*w5 - w164) - w7*(-w165*w5 - w166) - w7*(-w167*w5 - w168) - w7*(-w169*w5 - w170) - w7*(-w171*w5 - w172) - w7*(-w173*w5 - w174) - w7*(-w175*w5 - w176) - w7*(-w175*w6 - w176 - w33*ca.sin(phi_10)),
        a_root*mu*w188*w189*w3/200 + w129*w35*w38*w95 + w135*w147*w35*w38 - w156*(w217 + w73*w86) - w158*(a_root*w35*w38*w72 - w217) + w182*w184 + w186*w187 - w7*(-w191 - w193*w194) - w7*(-w194*w196 - w197) - w7*(-w194*w199 - w200) - w7*(-w194*w202 - w203) - w7*(-w194*w205 - w206) - w7*(-w194*w208 - w209) - w7*(-w194*w211 - w212) - w7*(-w194*w214 - w215) - w7*(-a_root*w216*w33 - w190*w214 - w215),
        -mu*w1*w189*w222 + w101*w129*w35*w38 + w137*w147*w35*w38 - w156*(w259 - w260) - w158*(-w259 - w260) - w182*w184 - w184*w219 - w186*w187 - w187*w221 - w7*(w222*w227 + w224) - w7*(w222*w230 + w232) - w7*(w222*w235 + w236) - w7*(w222*w239 + w240) - w7*(w222*w243 + w244) - w7*(w222*w247 + w248) - w7*(w222*w251 + w252) - w7*(w222*w255 + w256) - w7*(w231*w255 + w256 + w257*w258),
        w104*w129*w35*w38 + w138*w147*w35*w38 - w156*(w289 - w290) - w158*(-w289 - w290) + w184*w219 - w184*w262 + w187*w221 - w187*w264 - w7*(w192*w265 - w222*w266) - w7*(w222*w268 + w269) - w7*(w222*w271 + w272) - w7*(w222*w274 + w275) - w7*(w222*w277 + w278) - w7*(w222*w280 + w281) - w7*(w222*w283 + w284) - w7*(w222*w286 + w287) - w7*(w231*w286 - w258*w288 + w287),
        w107*w129*w35*w38 + w139*w147*w35*w38 - w156*(w316 - w317) - w158*(-w316 - w317) + w184*w262 - w184*w292 + w187*w264 - w187*w294 - w7*(w222*w298 + w299) - w7*(w222*w301 + w302) - w7*(w222*w304 + w305) - w7*(w222*w307 + w308) - w7*(w222*w310 + w311) - w7*(w222*w313 + w314) - w7*(w231*w313 - w258*w315 + w314) - w7*(a_root*l_probe*w0*w195/20 - w222*w295 - w222*w296),
        w110*w129*w35*w38 + w140*w147*w35*w38 - w156*(w342 - w343) - w158*(-w342 - w343) + w184*w292 - w184*w319 + w187*w294 - w187*w321 - w7*(w222*w330 + w331) - w7*(w222*w333 + w334) - w7*(w222*w336 + w337) - w7*(w222*w339 + w340) - w7*(w231*w339 - w258*w341 + w340) - w7*(a_root*l_probe*w0*w198/20 - w222*w322 - w222*w323 - w222*w324) - w7*(a_root*l_probe*w0*w198/10 + w17*w188*w328/200 - w325 - w326 - w327),
        w113*w129*w35*w38 + w141*w147*w35*w38 - w156*(w366 - w367) - w158*(-w366 - w367) + w184*w319 - w184*w345 + w187*w321 - w187*w347 - w7*(w222*w360 + w361) - w7*(w222*w363 + w364) - w7*(w188*w20*w352/200 - w357) - w7*(w231*w363 - w258*w365 + w364) - w7*(w188*w20*w352/100 + w188*w23*w358/200 - w357) - w7*(a_root*l_probe*w0*w201/20 - w222*w348 - w222*w349 - w222*w350 - w222*w351),
        w116*w129*w35*w38 + w142*w147*w35*w38 - w156*(w384 - w385) - w158*(-w384 - w385) + w184*w345 - w184*w369 + w187*w347 - w187*w371 - w7*(w188*w23*w377/200 - w378) - w7*(w188*w26*w379/200 - w380) - w7*(w188*w29*w381/200 - w382) - w7*(w188*w29*w381/100 - w258*w383 - w382) - w7*(a_root*l_probe*w0*w204/20 - w222*w372 - w222*w373 - w222*w374 - w222*w375 - w222*w376),
        w119*w129*w35*w38 + w143*w147*w35*w38 - w156*(w401 - w402) - w158*(-w401 - w402) + w184*w369 - w184*w387 + w187*w371 - w187*w389 - w7*(w188*w26*w396/200 - w397) - w7*(w188*w29*w398/200 - w399) - w7*(w188*w29*w398/100 - w258*w400 - w399) - w7*(a_root*l_probe*w0*w207/20 - w222*w390 - w222*w391 - w222*w392 - w222*w393 - w222*w394 - w222*w395),
        w122*w129*w35*w38 + w144*w147*w35*w38 - w156*(w417 - w418) - w158*(-w417 - w418) + w184*w387 - w184*w404 + w187*w389 - w187*w406 - w7*(w188*w29*w414/200 - w415) - w7*(w188*w29*w414/100 - w258*w416 - w415) - w7*(a_root*l_probe*w0*w210/20 - w222*w407 - w222*w408 - w222*w409 - w222*w410 - w222*w411 - w222*w412 - w222*w413),
        w125*w129*w35*w38 + w145*w147*w35*w38 - w156*(w430 - w431) - w158*(-w430 - w431) + w184*w404 + w184*w419 + w187*w406 + w187*w420 - w7*(a_root*l_probe*w0*w213/20 - w222*w421 - w222*w422 - w222*w423 - w222*w424 - w222*w425 - w222*w426 - w222*w427 - w222*w428) - w7*(a_root*l_probe*w0*w213/10 - w231*w421 - w231*w422 - w231*w423 - w231*w424 - w231*w425 - w231*w426 - w231*w427 - w231*w428 - w258*w429),
        w129*w35*w38*w98 + w136*w147*w35*w38 - w156*(w432 - w433) - w158*(-w432 - w433) - w184*w419 - w187*w420 - w7*(w11*w222*w315 + w14*w222*w341 + w17*w222*w365 + w20*w222*w383 + w216*w265 + w222*w23*w400 - w222*w257*w3 + w222*w26*w416 + w222*w288*w8 + w222*w29*w429),
        w129*w35*w38*w92 + w133*w147*w35*w38 - w151*w156 + w157*w158,
        w129*w35*w38*w89 + w134*w147*w35*w38 + w156*w179 - w158*w180,
        w127*w129*w35*w38 + w146*w147*w35*w38 - w156*(w434 + w84*w86) - w158*(w35*w38*w84 - w434),
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (theta_tug_dot)**2
    w1 = (phi_10_dot)**2
    w2 = (l_probe)**3*mu/24000
    w3 = (phi_1_dot)**2
    w4 = (phi_2_dot)**2
    w5 = (phi_3_dot)**2
    w6 = (phi_4_dot)**2
    w7 = (phi_5_dot)**2
    w8 = (phi_6_dot)**2
    w9 = (phi_7_dot)**2
    w10 = (phi_8_dot)**2
    w11 = (phi_9_dot)**2
    w12 = (x_tug_dot)**2 + (y_tug_dot)**2
    w13 = (l_probe)**2
    w14 = w13*w3
    w15 = l_probe/10
    w16 = phi_1_dot*w15
    w17 = x_tug_dot*ca.sin(phi_1)
    w18 = y_tug_dot*ca.cos(phi_1)
    w19 = -theta_tug
    w20 = phi_1 + w19
    w21 = a_root*theta_tug_dot
    w22 = w21*ca.cos(w20)
    w23 = 2*w21
    w24 = (a_root)**2*w0 + w12 - w23*x_tug_dot*ca.sin(theta_tug) + w23*y_tug_dot*ca.cos(theta_tug)
    w25 = l_probe*mu/20
    w26 = w13*w4
    w27 = phi_2_dot*w15
    w28 = x_tug_dot*ca.sin(phi_2)
    w29 = y_tug_dot*ca.cos(phi_2)
    w30 = phi_1_dot*w13
    w31 = w30/100
    w32 = -phi_2
    w33 = phi_1 + w32
    w34 = phi_2_dot*ca.cos(w33)
    w35 = w21*ca.cos(phi_2 + w19)
    w36 = l_probe/5
    w37 = phi_1_dot*w36
    w38 = w14/100 - w17*w37 + w18*w37 + w22*w37 + w24
    w39 = w13*w5
    w40 = phi_3_dot*w15
    w41 = x_tug_dot*ca.sin(phi_3)
    w42 = y_tug_dot*ca.cos(phi_3)
    w43 = -phi_3
    w44 = phi_3_dot*ca.cos(phi_1 + w43)
    w45 = phi_2_dot*w13
    w46 = w45/100
    w47 = phi_2 + w43
    w48 = phi_3_dot*ca.cos(w47)
    w49 = w21*ca.cos(phi_3 + w19)
    w50 = phi_2_dot*w36
    w51 = w30/50
    w52 = w26/100 - w28*w50 + w29*w50 + w34*w51 + w35*w50 + w38
    w53 = w13*w6
    w54 = phi_4_dot*w15
    w55 = x_tug_dot*ca.sin(phi_4)
    w56 = y_tug_dot*ca.cos(phi_4)
    w57 = -phi_4
    w58 = phi_4_dot*ca.cos(phi_1 + w57)
    w59 = phi_4_dot*ca.cos(phi_2 + w57)
    w60 = phi_3_dot*w13
    w61 = w60/100
    w62 = phi_3 + w57
    w63 = phi_4_dot*ca.cos(w62)
    w64 = w21*ca.cos(phi_4 + w19)
    w65 = phi_3_dot*w36
    w66 = w45/50
    w67 = w39/100 - w41*w65 + w42*w65 + w44*w51 + w48*w66 + w49*w65 + w52
    w68 = w13*w7
    w69 = phi_5_dot*w15
    w70 = x_tug_dot*ca.sin(phi_5)
    w71 = y_tug_dot*ca.cos(phi_5)
    w72 = -phi_5
    w73 = phi_5_dot*ca.cos(phi_1 + w72)
    w74 = phi_5_dot*ca.cos(phi_2 + w72)
    w75 = phi_5_dot*ca.cos(phi_3 + w72)
    w76 = phi_4_dot*w13
    w77 = w76/100
    w78 = phi_4 + w72
    w79 = phi_5_dot*ca.cos(w78)
    w80 = w21*ca.cos(phi_5 + w19)
    w81 = phi_4_dot*w36
    w82 = w60/50
    w83 = w51*w58 + w53/100 - w55*w81 + w56*w81 + w59*w66 + w63*w82 + w64*w81 + w67
    w84 = w13*w8
    w85 = phi_6_dot*w15
    w86 = x_tug_dot*ca.sin(phi_6)
    w87 = y_tug_dot*ca.cos(phi_6)
    w88 = -phi_6
    w89 = phi_6_dot*ca.cos(phi_1 + w88)
    w90 = phi_6_dot*ca.cos(phi_2 + w88)
    w91 = phi_6_dot*ca.cos(phi_3 + w88)
    w92 = phi_6_dot*ca.cos(phi_4 + w88)
    w93 = phi_5_dot*w13
    w94 = w93/100
    w95 = phi_5 + w88
    w96 = phi_6_dot*ca.cos(w95)
    w97 = w21*ca.cos(phi_6 + w19)
    w98 = phi_5_dot*w36
    w99 = w76/50
    w100 = w51*w73 + w66*w74 + w68/100 - w70*w98 + w71*w98 + w75*w82 + w79*w99 + w80*w98 + w83
    w101 = w13*w9
    w102 = phi_7_dot*w15
    w103 = x_tug_dot*ca.sin(phi_7)
    w104 = y_tug_dot*ca.cos(phi_7)
    w105 = -phi_7
    w106 = phi_7_dot*ca.cos(phi_1 + w105)
    w107 = phi_7_dot*ca.cos(phi_2 + w105)
    w108 = phi_7_dot*ca.cos(phi_3 + w105)
    w109 = phi_7_dot*ca.cos(phi_4 + w105)
    w110 = phi_7_dot*ca.cos(phi_5 + w105)
    w111 = phi_6_dot*w13
    w112 = w111/100
    w113 = phi_6 + w105
    w114 = phi_7_dot*ca.cos(w113)
    w115 = w21*ca.cos(phi_7 + w19)
    w116 = phi_6_dot*w36
    w117 = w93/50
    w118 = w100 - w116*w86 + w116*w87 + w116*w97 + w117*w96 + w51*w89 + w66*w90 + w82*w91 + w84/100 + w92*w99
    w119 = w10*w13
    w120 = phi_8_dot*w15
    w121 = x_tug_dot*ca.sin(phi_8)
    w122 = y_tug_dot*ca.cos(phi_8)
    w123 = -phi_8
    w124 = phi_8_dot*ca.cos(phi_1 + w123)
    w125 = phi_8_dot*ca.cos(phi_2 + w123)
    w126 = phi_8_dot*ca.cos(phi_3 + w123)
    w127 = phi_8_dot*ca.cos(phi_4 + w123)
    w128 = phi_8_dot*ca.cos(phi_5 + w123)
    w129 = phi_8_dot*ca.cos(phi_6 + w123)
    w130 = phi_7_dot*w13
    w131 = w130/100
    w132 = phi_7 + w123
    w133 = phi_8_dot*ca.cos(w132)
    w134 = w21*ca.cos(phi_8 + w19)
    w135 = phi_7_dot*w36
    w136 = w111/50
    w137 = w101/100 - w103*w135 + w104*w135 + w106*w51 + w107*w66 + w108*w82 + w109*w99 + w110*w117 + w114*w136 + w115*w135 + w118
    w138 = w11*w13
    w139 = phi_9_dot*w15
    w140 = x_tug_dot*ca.sin(phi_9)
    w141 = y_tug_dot*ca.cos(phi_9)
    w142 = -phi_9
    w143 = phi_9_dot*ca.cos(phi_1 + w142)
    w144 = phi_9_dot*ca.cos(phi_2 + w142)
    w145 = phi_9_dot*ca.cos(phi_3 + w142)
    w146 = phi_9_dot*ca.cos(phi_4 + w142)
    w147 = phi_9_dot*ca.cos(phi_5 + w142)
    w148 = phi_9_dot*ca.cos(phi_6 + w142)
    w149 = phi_9_dot*ca.cos(phi_7 + w142)
    w150 = phi_8_dot*w13/100
    w151 = phi_8 + w142
    w152 = phi_9_dot*ca.cos(w151)
    w153 = w21*ca.cos(phi_9 + w19)
    w154 = phi_8_dot*w36
    w155 = w130/50
    w156 = w117*w128 + w119/100 - w121*w154 + w122*w154 + w124*w51 + w125*w66 + w126*w82 + w127*w99 + w129*w136 + w133*w155 + w134*w154 + w137
    w157 = phi_9_dot*w36
    w158 = phi_10_dot*w15
    w159 = phi_10 + w142
    w160 = 5*EJ/l_probe
    w161 = -d_throat
    w162 = d_exit + w161
    w163 = -R_throat
    w164 = R_exit + w163
    w165 = (1/ca.sqrt((w162)**2 + (w164)**2))
    w166 = (1/(w162)**1)
    w167 = ca.cos(theta_debris)
    w168 = ca.sin(theta_debris)
    w169 = theta_debris + w19
    w170 = -theta_debris
    w171 = phi_1 + w170
    w172 = phi_10 + w170
    w173 = phi_2 + w170
    w174 = phi_3 + w170
    w175 = phi_4 + w170
    w176 = phi_5 + w170
    w177 = phi_6 + w170
    w178 = phi_7 + w170
    w179 = phi_8 + w170
    w180 = phi_9 + w170
    w181 = a_root*ca.cos(w169) + w15*ca.cos(w171) + w15*ca.cos(w172) + w15*ca.cos(w173) + w15*ca.cos(w174) + w15*ca.cos(w175) + w15*ca.cos(w176) + w15*ca.cos(w177) + w15*ca.cos(w178) + w15*ca.cos(w179) + w15*ca.cos(w180) - w167*x_debris + w167*x_tug - w168*y_debris + w168*y_tug
    w182 = w161 + w181
    w183 = -a_root*ca.sin(w169) + w15*ca.sin(w171) + w15*ca.sin(w172) + w15*ca.sin(w173) + w15*ca.sin(w174) + w15*ca.sin(w175) + w15*ca.sin(w176) + w15*ca.sin(w177) + w15*ca.sin(w178) + w15*ca.sin(w179) + w15*ca.sin(w180) - w167*y_debris + w167*y_tug + w168*x_debris - w168*x_tug
    w184 = r_tip - w162*w165*(-w163 + w164*w166*w182 - w183)
    w185 = c_N*ca.if_else(ca.logic_and((d_exit >= w181), (d_throat <= w181)), 1, 0)/2
    w186 = r_tip - w162*w165*(R_throat + w164*w166*w182 + w183)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*(theta_debris_dot)**2/2 + J_tug*w0/2 + m_debris*((x_debris_dot)**2 + (y_debris_dot)**2)/2 + m_tug*w12/2 + w1*w2 + w10*w2 + w11*w2 + w2*w3 + w2*w4 + w2*w5 + w2*w6 + w2*w7 + w2*w8 + w2*w9 + w25*(w14/400 - w16*w17 + w16*w18 + w16*w22 + w24) + w25*(w26/400 - w27*w28 + w27*w29 + w27*w35 + w31*w34 + w38) + w25*(w31*w44 + w39/400 - w40*w41 + w40*w42 + w40*w49 + w46*w48 + w52) + w25*(w31*w58 + w46*w59 + w53/400 - w54*w55 + w54*w56 + w54*w64 + w61*w63 + w67) + w25*(w31*w73 + w46*w74 + w61*w75 + w68/400 - w69*w70 + w69*w71 + w69*w80 + w77*w79 + w83) + w25*(w100 + w31*w89 + w46*w90 + w61*w91 + w77*w92 + w84/400 - w85*w86 + w85*w87 + w85*w97 + w94*w96) + w25*(w101/400 - w102*w103 + w102*w104 + w102*w115 + w106*w31 + w107*w46 + w108*w61 + w109*w77 + w110*w94 + w112*w114 + w118) + w25*(w112*w129 + w119/400 - w120*w121 + w120*w122 + w120*w134 + w124*w31 + w125*w46 + w126*w61 + w127*w77 + w128*w94 + w131*w133 + w137) + w25*(w112*w148 + w131*w149 + w138/400 - w139*w140 + w139*w141 + w139*w153 + w143*w31 + w144*w46 + w145*w61 + w146*w77 + w147*w94 + w150*w152 + w156) + w25*(phi_10_dot*phi_9_dot*w13*ca.cos(w159)/100 + phi_10_dot*w112*ca.cos(phi_10 + w88) + phi_10_dot*w131*ca.cos(phi_10 + w105) + phi_10_dot*w150*ca.cos(phi_10 + w123) + phi_10_dot*w31*ca.cos(phi_1 - phi_10) + phi_10_dot*w46*ca.cos(phi_10 + w32) + phi_10_dot*w61*ca.cos(phi_10 + w43) + phi_10_dot*w77*ca.cos(phi_10 + w57) + phi_10_dot*w94*ca.cos(phi_10 + w72) + phi_8_dot*w13*w152/50 + w1*w13/400 + w117*w147 + w136*w148 + w138/100 - w140*w157 + w141*w157 + w143*w51 + w144*w66 + w145*w82 + w146*w99 + w149*w155 + w153*w157 + w156 + w158*w21*ca.cos(phi_10 + w19) - w158*x_tug_dot*ca.sin(phi_10) + w158*y_tug_dot*ca.cos(phi_10)),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w113)**2*w160 + (w132)**2*w160 + (w151)**2*w160 + (w159)**2*w160 + w160*(w20)**2 + w160*(w33)**2 + w160*(w47)**2 + w160*(w62)**2 + w160*(w78)**2 + w160*(w95)**2,
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((w184 > 0), (w184)**2*w185, 0) + ca.if_else((w186 > 0), w185*(w186)**2, 0),
    ))
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = a_root*ca.sin(theta_tug)
    w2 = theta_tug_dot*w1
    w3 = ca.sin(phi_10)
    w4 = (l_probe)**2
    w5 = phi_10_dot*w4
    w6 = w5/200
    w7 = mu*w6
    w8 = ca.sin(phi_1)
    w9 = phi_1_dot*w4
    w10 = 19*mu*w9/200
    w11 = ca.sin(phi_2)
    w12 = phi_2_dot*w4
    w13 = 17*mu*w12/200
    w14 = ca.sin(phi_3)
    w15 = phi_3_dot*w4
    w16 = 3*mu*w15/40
    w17 = ca.sin(phi_4)
    w18 = phi_4_dot*w4
    w19 = 13*mu*w18/200
    w20 = ca.sin(phi_5)
    w21 = phi_5_dot*w4
    w22 = 11*mu*w21/200
    w23 = ca.sin(phi_6)
    w24 = phi_6_dot*w4
    w25 = 9*mu*w24/200
    w26 = ca.sin(phi_7)
    w27 = phi_7_dot*w4
    w28 = 7*mu*w27/200
    w29 = ca.sin(phi_8)
    w30 = phi_8_dot*w4
    w31 = mu*w30/40
    w32 = ca.sin(phi_9)
    w33 = phi_9_dot*w4
    w34 = 3*mu*w33/200
    w35 = a_root*ca.cos(theta_tug)
    w36 = theta_tug_dot*w35
    w37 = ca.cos(phi_10)
    w38 = ca.cos(phi_1)
    w39 = ca.cos(phi_2)
    w40 = ca.cos(phi_3)
    w41 = ca.cos(phi_4)
    w42 = ca.cos(phi_5)
    w43 = ca.cos(phi_6)
    w44 = ca.cos(phi_7)
    w45 = ca.cos(phi_8)
    w46 = ca.cos(phi_9)
    w47 = (l_probe)**3*mu/12000
    w48 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w49 = l_probe/20
    w50 = w8*x_tug_dot
    w51 = w38*y_tug_dot
    w52 = phi_1_dot*w49
    w53 = -theta_tug
    w54 = a_root*ca.cos(phi_1 + w53)
    w55 = theta_tug_dot*w54
    w56 = w38*x_tug
    w57 = w8*y_tug
    w58 = (a_root)**2*theta_tug_dot - w1*x_tug_dot + w2*y_tug + w35*y_tug_dot + w36*x_tug + w48
    w59 = w0/10
    w60 = w11*x_tug_dot
    w61 = w39*y_tug_dot
    w62 = -phi_2
    w63 = ca.cos(phi_1 + w62)
    w64 = w63/200
    w65 = phi_2_dot*w49
    w66 = a_root*ca.cos(phi_2 + w53)
    w67 = theta_tug_dot*w66
    w68 = w39*x_tug
    w69 = w11*y_tug
    w70 = w9/100
    w71 = l_probe/10
    w72 = phi_1_dot*w71
    w73 = -w50*w71 + w51*w71 + w54*w72 + w55*w71 + w56*w72 + w57*w72 + w58 + w70
    w74 = w14*x_tug_dot
    w75 = w40*y_tug_dot
    w76 = -phi_3
    w77 = ca.cos(phi_1 + w76)
    w78 = w77/200
    w79 = ca.cos(phi_2 + w76)
    w80 = w79/200
    w81 = phi_3_dot*w49
    w82 = a_root*ca.cos(phi_3 + w53)
    w83 = theta_tug_dot*w82
    w84 = w40*x_tug
    w85 = w14*y_tug
    w86 = w12/100
    w87 = phi_2_dot*w71
    w88 = -w60*w71 + w61*w71 + w63*w70 + w63*w86 + w66*w87 + w67*w71 + w68*w87 + w69*w87 + w73 + w86
    w89 = w17*x_tug_dot
    w90 = w41*y_tug_dot
    w91 = -phi_4
    w92 = ca.cos(phi_1 + w91)
    w93 = w92/200
    w94 = ca.cos(phi_2 + w91)
    w95 = w94/200
    w96 = ca.cos(phi_3 + w91)
    w97 = w96/200
    w98 = phi_4_dot*w49
    w99 = a_root*ca.cos(phi_4 + w53)
    w100 = theta_tug_dot*w99
    w101 = w41*x_tug
    w102 = w17*y_tug
    w103 = w15/100
    w104 = phi_3_dot*w71
    w105 = w103*w77 + w103*w79 + w103 + w104*w82 + w104*w84 + w104*w85 + w70*w77 - w71*w74 + w71*w75 + w71*w83 + w79*w86 + w88
    w106 = w20*x_tug_dot
    w107 = w42*y_tug_dot
    w108 = -phi_5
    w109 = ca.cos(phi_1 + w108)
    w110 = w109/200
    w111 = ca.cos(phi_2 + w108)
    w112 = w111/200
    w113 = ca.cos(phi_3 + w108)
    w114 = w113/200
    w115 = ca.cos(phi_4 + w108)
    w116 = w115/200
    w117 = phi_5_dot*w49
    w118 = a_root*ca.cos(phi_5 + w53)
    w119 = theta_tug_dot*w118
    w120 = w42*x_tug
    w121 = w20*y_tug
    w122 = w18/100
    w123 = phi_4_dot*w71
    w124 = w100*w71 + w101*w123 + w102*w123 + w103*w96 + w105 + w122*w92 + w122*w94 + w122*w96 + w122 + w123*w99 + w70*w92 - w71*w89 + w71*w90 + w86*w94
    w125 = w23*x_tug_dot
    w126 = w43*y_tug_dot
    w127 = -phi_6
    w128 = ca.cos(phi_1 + w127)
    w129 = w128/200
    w130 = ca.cos(phi_2 + w127)
    w131 = w130/200
    w132 = ca.cos(phi_3 + w127)
    w133 = w132/200
    w134 = ca.cos(phi_4 + w127)
    w135 = w134/200
    w136 = ca.cos(phi_5 + w127)
    w137 = w136/200
    w138 = phi_6_dot*w49
    w139 = a_root*ca.cos(phi_6 + w53)
    w140 = theta_tug_dot*w139
    w141 = w43*x_tug
    w142 = w23*y_tug
    w143 = w21/100
    w144 = phi_5_dot*w71
    w145 = w103*w113 - w106*w71 + w107*w71 + w109*w143 + w109*w70 + w111*w143 + w111*w86 + w113*w143 + w115*w122 + w115*w143 + w118*w144 + w119*w71 + w120*w144 + w121*w144 + w124 + w143
    w146 = w26*x_tug_dot
    w147 = w44*y_tug_dot
    w148 = -phi_7
    w149 = ca.cos(phi_1 + w148)
    w150 = w149/200
    w151 = ca.cos(phi_2 + w148)
    w152 = w151/200
    w153 = ca.cos(phi_3 + w148)
    w154 = w153/200
    w155 = ca.cos(phi_4 + w148)
    w156 = w155/200
    w157 = ca.cos(phi_5 + w148)
    w158 = w157/200
    w159 = ca.cos(phi_6 + w148)
    w160 = w159/200
    w161 = phi_7_dot*w49
    w162 = a_root*ca.cos(phi_7 + w53)
    w163 = theta_tug_dot*w162
    w164 = w44*x_tug
    w165 = w26*y_tug
    w166 = w24/100
    w167 = phi_6_dot*w71
    w168 = w103*w132 + w122*w134 - w125*w71 + w126*w71 + w128*w166 + w128*w70 + w130*w166 + w130*w86 + w132*w166 + w134*w166 + w136*w143 + w136*w166 + w139*w167 + w140*w71 + w141*w167 + w142*w167 + w145 + w166
    w169 = w29*x_tug_dot
    w170 = w45*y_tug_dot
    w171 = -phi_8
    w172 = ca.cos(phi_1 + w171)
    w173 = w172/200
    w174 = ca.cos(phi_2 + w171)
    w175 = w174/200
    w176 = ca.cos(phi_3 + w171)
    w177 = w176/200
    w178 = ca.cos(phi_4 + w171)
    w179 = w178/200
    w180 = ca.cos(phi_5 + w171)
    w181 = w180/200
    w182 = ca.cos(phi_6 + w171)
    w183 = w182/200
    w184 = ca.cos(phi_7 + w171)
    w185 = w184/200
    w186 = phi_8_dot*w49
    w187 = a_root*ca.cos(phi_8 + w53)
    w188 = theta_tug_dot*w187
    w189 = w45*x_tug
    w190 = w29*y_tug
    w191 = w27/100
    w192 = phi_7_dot*w71
    w193 = w103*w153 + w122*w155 + w143*w157 - w146*w71 + w147*w71 + w149*w191 + w149*w70 + w151*w191 + w151*w86 + w153*w191 + w155*w191 + w157*w191 + w159*w166 + w159*w191 + w162*w192 + w163*w71 + w164*w192 + w165*w192 + w168 + w191
    w194 = w32*x_tug_dot
    w195 = w46*y_tug_dot
    w196 = -phi_9
    w197 = ca.cos(phi_1 + w196)
    w198 = w197/200
    w199 = ca.cos(phi_2 + w196)
    w200 = w199/200
    w201 = ca.cos(phi_3 + w196)
    w202 = w201/200
    w203 = ca.cos(phi_4 + w196)
    w204 = w203/200
    w205 = ca.cos(phi_5 + w196)
    w206 = w205/200
    w207 = ca.cos(phi_6 + w196)
    w208 = w207/200
    w209 = ca.cos(phi_7 + w196)
    w210 = w209/200
    w211 = ca.cos(phi_8 + w196)
    w212 = w211/200
    w213 = phi_9_dot*w49
    w214 = a_root*ca.cos(phi_9 + w53)
    w215 = theta_tug_dot*w214
    w216 = w46*x_tug
    w217 = w32*y_tug
    w218 = w30/100
    w219 = phi_8_dot*w71
    w220 = w103*w176 + w122*w178 + w143*w180 + w166*w182 - w169*w71 + w170*w71 + w172*w218 + w172*w70 + w174*w218 + w174*w86 + w176*w218 + w178*w218 + w180*w218 + w182*w218 + w184*w191 + w184*w218 + w187*w219 + w188*w71 + w189*w219 + w190*w219 + w193 + w218
    w221 = w33/100
    w222 = w3*w49
    w223 = w37*w49
    w224 = ca.cos(phi_1 - phi_10)
    w225 = ca.cos(phi_10 + w62)
    w226 = ca.cos(phi_10 + w76)
    w227 = ca.cos(phi_10 + w91)
    w228 = ca.cos(phi_10 + w108)
    w229 = ca.cos(phi_10 + w127)
    w230 = ca.cos(phi_10 + w148)
    w231 = ca.cos(phi_10 + w171)
    w232 = ca.cos(phi_10 + w196)
    w233 = phi_9_dot*w71
    w234 = a_root*w49*ca.cos(phi_10 + w53)
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_debris_dot + m_tug*x_tug_dot - w0*w2 - w10*w8 - w11*w13 - w14*w16 - w17*w19 - w20*w22 - w23*w25 - w26*w28 - w29*w31 - w3*w7 - w32*w34,
        m_debris*y_debris_dot + m_tug*y_tug_dot + w0*w36 + w0*y_tug_dot + w10*w38 + w13*w39 + w16*w40 + w19*w41 + w22*w42 + w25*w43 + w28*w44 + w31*w45 + w34*w46 + w37*w7,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + m_debris*(x_debris*y_debris_dot - x_debris_dot*y_debris) + m_tug*w48 + phi_10_dot*w47 + phi_1_dot*w47 + phi_2_dot*w47 + phi_3_dot*w47 + phi_4_dot*w47 + phi_5_dot*w47 + phi_6_dot*w47 + phi_7_dot*w47 + phi_8_dot*w47 + phi_9_dot*w47 + w59*(-w49*w50 + w49*w51 + w49*w55 + w52*w54 + w52*w56 + w52*w57 + w58 + w9/400) + w59*(w12*w64 + w12/400 - w49*w60 + w49*w61 + w49*w67 + w64*w9 + w65*w66 + w65*w68 + w65*w69 + w73) + w59*(w12*w80 + w15*w78 + w15*w80 + w15/400 - w49*w74 + w49*w75 + w49*w83 + w78*w9 + w81*w82 + w81*w84 + w81*w85 + w88) + w59*(w100*w49 + w101*w98 + w102*w98 + w105 + w12*w95 + w15*w97 + w18*w93 + w18*w95 + w18*w97 + w18/400 - w49*w89 + w49*w90 + w9*w93 + w98*w99) + w59*(-w106*w49 + w107*w49 + w110*w21 + w110*w9 + w112*w12 + w112*w21 + w114*w15 + w114*w21 + w116*w18 + w116*w21 + w117*w118 + w117*w120 + w117*w121 + w119*w49 + w124 + w21/400) + w59*(w12*w131 - w125*w49 + w126*w49 + w129*w24 + w129*w9 + w131*w24 + w133*w15 + w133*w24 + w135*w18 + w135*w24 + w137*w21 + w137*w24 + w138*w139 + w138*w141 + w138*w142 + w140*w49 + w145 + w24/400) + w59*(w12*w152 - w146*w49 + w147*w49 + w15*w154 + w150*w27 + w150*w9 + w152*w27 + w154*w27 + w156*w18 + w156*w27 + w158*w21 + w158*w27 + w160*w24 + w160*w27 + w161*w162 + w161*w164 + w161*w165 + w163*w49 + w168 + w27/400) + w59*(w12*w175 + w15*w177 - w169*w49 + w170*w49 + w173*w30 + w173*w9 + w175*w30 + w177*w30 + w179*w18 + w179*w30 + w181*w21 + w181*w30 + w183*w24 + w183*w30 + w185*w27 + w185*w30 + w186*w187 + w186*w189 + w186*w190 + w188*w49 + w193 + w30/400) + w59*(w12*w200 + w15*w202 + w18*w204 - w194*w49 + w195*w49 + w198*w33 + w198*w9 + w200*w33 + w202*w33 + w204*w33 + w206*w21 + w206*w33 + w208*w24 + w208*w33 + w210*w27 + w210*w33 + w212*w30 + w212*w33 + w213*w214 + w213*w216 + w213*w217 + w215*w49 + w220 + w33/400) + w59*(phi_10_dot*w222*y_tug + phi_10_dot*w223*x_tug + phi_10_dot*w234 + theta_tug_dot*w234 + w103*w201 + w12*w225/200 + w122*w203 + w143*w205 + w15*w226/200 + w166*w207 + w18*w227/200 + w191*w209 - w194*w71 + w195*w71 + w197*w221 + w197*w70 + w199*w221 + w199*w86 + w201*w221 + w203*w221 + w205*w221 + w207*w221 + w209*w221 + w21*w228/200 + w211*w218 + w211*w221 + w214*w233 + w215*w71 + w216*w233 + w217*w233 + w220 + w221 - w222*x_tug_dot + w223*y_tug_dot + w224*w6 + w224*w9/200 + w225*w6 + w226*w6 + w227*w6 + w228*w6 + w229*w24/200 + w229*w6 + w230*w27/200 + w230*w6 + w231*w30/200 + w231*w6 + w232*w33/200 + w232*w6 + w5/400),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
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
    w8 = 19*w7/200
    w9 = ca.cos(phi_10)
    w10 = w7/200
    w11 = ca.cos(phi_2)
    w12 = 17*w7/200
    w13 = ca.cos(phi_3)
    w14 = 3*w7/40
    w15 = ca.cos(phi_4)
    w16 = 13*w7/200
    w17 = ca.cos(phi_5)
    w18 = 11*w7/200
    w19 = ca.cos(phi_6)
    w20 = 9*w7/200
    w21 = ca.cos(phi_7)
    w22 = 7*w7/200
    w23 = ca.cos(phi_8)
    w24 = w7/40
    w25 = ca.cos(phi_9)
    w26 = 3*w7/200
    w27 = ca.sin(theta_tug)
    w28 = ca.sin(phi_1)
    w29 = ca.sin(phi_10)
    w30 = ca.sin(phi_2)
    w31 = ca.sin(phi_3)
    w32 = ca.sin(phi_4)
    w33 = ca.sin(phi_5)
    w34 = ca.sin(phi_6)
    w35 = ca.sin(phi_7)
    w36 = ca.sin(phi_8)
    w37 = ca.sin(phi_9)
    w38 = (x_tug)**2 + (y_tug)**2
    w39 = l_probe/10
    w40 = -theta_tug
    w41 = a_root*ca.cos(phi_1 + w40)
    w42 = w5*x_tug
    w43 = w28*y_tug
    w44 = 2*a_root
    w45 = (a_root)**2 + w27*w44*y_tug + w3*w44*x_tug + w38
    w46 = w0/10
    w47 = -phi_2
    w48 = w6*ca.cos(phi_1 + w47)
    w49 = a_root*ca.cos(phi_2 + w40)
    w50 = w11*x_tug
    w51 = w30*y_tug
    w52 = l_probe/5
    w53 = w41*w52 + w42*w52 + w43*w52 + w45
    w54 = -phi_3
    w55 = ca.cos(phi_1 + w54)
    w56 = w6/100
    w57 = ca.cos(phi_2 + w54)
    w58 = a_root*ca.cos(phi_3 + w40)
    w59 = w13*x_tug
    w60 = w31*y_tug
    w61 = w48/50 + w49*w52 + w50*w52 + w51*w52 + w53
    w62 = -phi_4
    w63 = ca.cos(phi_1 + w62)
    w64 = ca.cos(phi_2 + w62)
    w65 = ca.cos(phi_3 + w62)
    w66 = a_root*ca.cos(phi_4 + w40)
    w67 = w15*x_tug
    w68 = w32*y_tug
    w69 = w6/50
    w70 = w52*w58 + w52*w59 + w52*w60 + w55*w69 + w57*w69 + w61
    w71 = -phi_5
    w72 = ca.cos(phi_1 + w71)
    w73 = ca.cos(phi_2 + w71)
    w74 = ca.cos(phi_3 + w71)
    w75 = ca.cos(phi_4 + w71)
    w76 = a_root*ca.cos(phi_5 + w40)
    w77 = w17*x_tug
    w78 = w33*y_tug
    w79 = w52*w66 + w52*w67 + w52*w68 + w63*w69 + w64*w69 + w65*w69 + w70
    w80 = -phi_6
    w81 = ca.cos(phi_1 + w80)
    w82 = ca.cos(phi_2 + w80)
    w83 = ca.cos(phi_3 + w80)
    w84 = ca.cos(phi_4 + w80)
    w85 = ca.cos(phi_5 + w80)
    w86 = a_root*ca.cos(phi_6 + w40)
    w87 = w19*x_tug
    w88 = w34*y_tug
    w89 = w52*w76 + w52*w77 + w52*w78 + w69*w72 + w69*w73 + w69*w74 + w69*w75 + w79
    w90 = -phi_7
    w91 = ca.cos(phi_1 + w90)
    w92 = ca.cos(phi_2 + w90)
    w93 = ca.cos(phi_3 + w90)
    w94 = ca.cos(phi_4 + w90)
    w95 = ca.cos(phi_5 + w90)
    w96 = ca.cos(phi_6 + w90)
    w97 = a_root*ca.cos(phi_7 + w40)
    w98 = w21*x_tug
    w99 = w35*y_tug
    w100 = w52*w86 + w52*w87 + w52*w88 + w69*w81 + w69*w82 + w69*w83 + w69*w84 + w69*w85 + w89
    w101 = -phi_8
    w102 = ca.cos(phi_1 + w101)
    w103 = ca.cos(phi_2 + w101)
    w104 = ca.cos(phi_3 + w101)
    w105 = ca.cos(phi_4 + w101)
    w106 = ca.cos(phi_5 + w101)
    w107 = ca.cos(phi_6 + w101)
    w108 = ca.cos(phi_7 + w101)
    w109 = a_root*ca.cos(phi_8 + w40)
    w110 = w23*x_tug
    w111 = w36*y_tug
    w112 = w100 + w52*w97 + w52*w98 + w52*w99 + w69*w91 + w69*w92 + w69*w93 + w69*w94 + w69*w95 + w69*w96
    w113 = -phi_9
    w114 = ca.cos(phi_1 + w113)
    w115 = ca.cos(phi_2 + w113)
    w116 = ca.cos(phi_3 + w113)
    w117 = ca.cos(phi_4 + w113)
    w118 = ca.cos(phi_5 + w113)
    w119 = ca.cos(phi_6 + w113)
    w120 = ca.cos(phi_7 + w113)
    w121 = ca.cos(phi_8 + w113)
    w122 = a_root*ca.cos(phi_9 + w40)
    w123 = w25*x_tug
    w124 = w37*y_tug
    w125 = w102*w69 + w103*w69 + w104*w69 + w105*w69 + w106*w69 + w107*w69 + w108*w69 + w109*w52 + w110*w52 + w111*w52 + w112
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_debris + m_tug*x_tug + w0*x_tug + w10*w9 + w11*w12 + w13*w14 + w15*w16 + w17*w18 + w19*w20 + w21*w22 + w23*w24 + w25*w26 + w3*w4 + w5*w8),
        w2*(m_debris*y_debris + m_tug*y_tug + w0*y_tug + w10*w29 + w12*w30 + w14*w31 + w16*w32 + w18*w33 + w20*w34 + w22*w35 + w24*w36 + w26*w37 + w27*w4 + w28*w8),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/1200 + m_debris*((x_debris)**2 + (y_debris)**2) + m_tug*w38 + w46*(w39*w41 + w39*w42 + w39*w43 + w45 + w6/400) + w46*(w39*w49 + w39*w50 + w39*w51 + w48/100 + w53 + w6/80) + w46*(w39*w58 + w39*w59 + w39*w60 + w55*w56 + w56*w57 + 9*w6/400 + w61) + w46*(w39*w66 + w39*w67 + w39*w68 + w56*w63 + w56*w64 + w56*w65 + 13*w6/400 + w70) + w46*(w39*w76 + w39*w77 + w39*w78 + w56*w72 + w56*w73 + w56*w74 + w56*w75 + 17*w6/400 + w79) + w46*(w39*w86 + w39*w87 + w39*w88 + w56*w81 + w56*w82 + w56*w83 + w56*w84 + w56*w85 + 21*w6/400 + w89) + w46*(w100 + w39*w97 + w39*w98 + w39*w99 + w56*w91 + w56*w92 + w56*w93 + w56*w94 + w56*w95 + w56*w96 + w6/16) + w46*(w102*w56 + w103*w56 + w104*w56 + w105*w56 + w106*w56 + w107*w56 + w108*w56 + w109*w39 + w110*w39 + w111*w39 + w112 + 29*w6/400) + w46*(w114*w56 + w115*w56 + w116*w56 + w117*w56 + w118*w56 + w119*w56 + w120*w56 + w121*w56 + w122*w39 + w123*w39 + w124*w39 + w125 + 33*w6/400) + w46*(a_root*w39*ca.cos(phi_10 + w40) + w114*w69 + w115*w69 + w116*w69 + w117*w69 + w118*w69 + w119*w69 + w120*w69 + w121*w69 + w122*w52 + w123*w52 + w124*w52 + w125 + w29*w39*y_tug + w39*w9*x_tug + w56*ca.cos(phi_1 - phi_10) + w56*ca.cos(phi_10 + w101) + w56*ca.cos(phi_10 + w113) + w56*ca.cos(phi_10 + w47) + w56*ca.cos(phi_10 + w54) + w56*ca.cos(phi_10 + w62) + w56*ca.cos(phi_10 + w71) + w56*ca.cos(phi_10 + w80) + w56*ca.cos(phi_10 + w90) + 37*w6/400),
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_debris)
    w1 = ca.sin(theta_debris)
    w2 = theta_debris - theta_tug
    w3 = a_root*ca.cos(w2)
    w4 = -theta_debris
    w5 = phi_1 + w4
    w6 = l_probe/10
    w7 = w6*ca.cos(w5)
    w8 = phi_10 + w4
    w9 = w6*ca.cos(w8)
    w10 = phi_2 + w4
    w11 = w6*ca.cos(w10)
    w12 = phi_3 + w4
    w13 = w6*ca.cos(w12)
    w14 = phi_4 + w4
    w15 = w6*ca.cos(w14)
    w16 = phi_5 + w4
    w17 = w6*ca.cos(w16)
    w18 = phi_6 + w4
    w19 = w6*ca.cos(w18)
    w20 = phi_7 + w4
    w21 = w6*ca.cos(w20)
    w22 = phi_8 + w4
    w23 = w6*ca.cos(w22)
    w24 = phi_9 + w4
    w25 = w6*ca.cos(w24)
    w26 = -w0*x_debris + w0*x_tug - w1*y_debris + w1*y_tug + w11 + w13 + w15 + w17 + w19 + w21 + w23 + w25 + w3 + w7 + w9
    w27 = ca.sin(w2)
    w28 = w6*ca.sin(w5)
    w29 = w6*ca.sin(w8)
    w30 = w6*ca.sin(w10)
    w31 = w6*ca.sin(w12)
    w32 = w6*ca.sin(w14)
    w33 = w6*ca.sin(w16)
    w34 = w6*ca.sin(w18)
    w35 = w6*ca.sin(w20)
    w36 = w6*ca.sin(w22)
    w37 = w6*ca.sin(w24)
    w38 = -a_root*w27 - w0*y_debris + w0*y_tug + w1*x_debris - w1*x_tug + w28 + w29 + w30 + w31 + w32 + w33 + w34 + w35 + w36 + w37
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w26,
        w38,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*theta_tug_dot*w27 - phi_10_dot*w29 - phi_1_dot*w28 - phi_2_dot*w30 - phi_3_dot*w31 - phi_4_dot*w32 - phi_5_dot*w33 - phi_6_dot*w34 - phi_7_dot*w35 - phi_8_dot*w36 - phi_9_dot*w37 + theta_debris_dot*w38 - w0*x_debris_dot + w0*x_tug_dot - w1*y_debris_dot + w1*y_tug_dot,
        phi_10_dot*w9 + phi_1_dot*w7 + phi_2_dot*w11 + phi_3_dot*w13 + phi_4_dot*w15 + phi_5_dot*w17 + phi_6_dot*w19 + phi_7_dot*w21 + phi_8_dot*w23 + phi_9_dot*w25 - theta_debris_dot*w26 + theta_tug_dot*w3 - w0*y_debris_dot + w0*y_tug_dot + w1*x_debris_dot - w1*x_tug_dot,
    ))
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 10/l_probe
    w1 = D_bend*w0
    w2 = EJ*w0
    w3 = -phi_9_dot
    w4 = -phi_9
    out_moments = ca.SX(ca.Sparsity.triplet(10, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -w1*(phi_1_dot - theta_tug_dot) - w2*(phi_1 - theta_tug),
        -w1*(-phi_1_dot + phi_2_dot) - w2*(-phi_1 + phi_2),
        -w1*(-phi_2_dot + phi_3_dot) - w2*(-phi_2 + phi_3),
        -w1*(-phi_3_dot + phi_4_dot) - w2*(-phi_3 + phi_4),
        -w1*(-phi_4_dot + phi_5_dot) - w2*(-phi_4 + phi_5),
        -w1*(-phi_5_dot + phi_6_dot) - w2*(-phi_5 + phi_6),
        -w1*(-phi_6_dot + phi_7_dot) - w2*(-phi_6 + phi_7),
        -w1*(-phi_7_dot + phi_8_dot) - w2*(-phi_7 + phi_8),
        -w1*(-phi_8_dot - w3) - w2*(-phi_8 - w4),
        -w1*(phi_10_dot + w3) - w2*(phi_10 + w4),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.cos(theta_tug)
    w1 = l_probe/10
    w2 = w1*ca.cos(phi_1)
    w3 = w1*ca.cos(phi_2)
    w4 = w1*ca.cos(phi_3)
    w5 = w1*ca.cos(phi_4)
    w6 = w1*ca.cos(phi_5)
    w7 = a_root*ca.sin(theta_tug)
    w8 = w1*ca.sin(phi_1)
    w9 = w1*ca.sin(phi_2)
    w10 = w1*ca.sin(phi_3)
    w11 = w1*ca.sin(phi_4)
    w12 = w1*ca.sin(phi_5)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w0 + w2 + w3 + w4 + w5 + w6 + x_tug,
        w10 + w11 + w12 + w7 + w8 + w9 + y_tug,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w8 - phi_2_dot*w9 - phi_3_dot*w10 - phi_4_dot*w11 - phi_5_dot*w12 - theta_tug_dot*w7 + x_tug_dot,
        phi_1_dot*w2 + phi_2_dot*w3 + phi_3_dot*w4 + phi_4_dot*w5 + phi_5_dot*w6 + theta_tug_dot*w0 + y_tug_dot,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def contact():
    """
    Nozzle contact, upper and lower wall: gap along the wall normal [m]
    (negative when penetrating), its rate [m/s], normal force on the tip [N].
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = -d_throat
    w1 = d_exit + w0
    w2 = -R_throat
    w3 = R_exit + w2
    w4 = (1/ca.sqrt((w1)**2 + (w3)**2))
    w5 = (1/(w1)**1)
    w6 = ca.cos(theta_debris)
    w7 = ca.sin(theta_debris)
    w8 = theta_debris - theta_tug
    w9 = a_root*ca.cos(w8)
    w10 = -theta_debris
    w11 = phi_1 + w10
    w12 = l_probe/10
    w13 = w12*ca.cos(w11)
    w14 = phi_10 + w10
    w15 = w12*ca.cos(w14)
    w16 = phi_2 + w10
    w17 = w12*ca.cos(w16)
    w18 = phi_3 + w10
    w19 = w12*ca.cos(w18)
    w20 = phi_4 + w10
    w21 = w12*ca.cos(w20)
    w22 = phi_5 + w10
    w23 = w12*ca.cos(w22)
    w24 = phi_6 + w10
    w25 = w12*ca.cos(w24)
    w26 = phi_7 + w10
    w27 = w12*ca.cos(w26)
    w28 = phi_8 + w10
    w29 = w12*ca.cos(w28)
    w30 = phi_9 + w10
    w31 = w12*ca.cos(w30)
    w32 = w13 + w15 + w17 + w19 + w21 + w23 + w25 + w27 + w29 + w31 - w6*x_debris + w6*x_tug - w7*y_debris + w7*y_tug + w9
    w33 = w0 + w32
    w34 = a_root*ca.sin(w8)
    w35 = w12*ca.sin(w11)
    w36 = w12*ca.sin(w14)
    w37 = w12*ca.sin(w16)
    w38 = w12*ca.sin(w18)
    w39 = w12*ca.sin(w20)
    w40 = w12*ca.sin(w22)
    w41 = w12*ca.sin(w24)
    w42 = w12*ca.sin(w26)
    w43 = w12*ca.sin(w28)
    w44 = w12*ca.sin(w30)
    w45 = -w34 + w35 + w36 + w37 + w38 + w39 + w40 + w41 + w42 + w43 + w44 - w6*y_debris + w6*y_tug + w7*x_debris - w7*x_tug
    w46 = r_tip - w1*w4*(-w2 + w3*w33*w5 - w45)
    w47 = -w46
    w48 = w3*w5
    w49 = r_tip - w1*w4*(R_throat + w33*w48 + w45)
    w50 = -w49
    w51 = w48*w6
    w52 = w51 + w7
    w53 = w1*w4
    w54 = w53*x_tug_dot
    w55 = w48*w7
    w56 = w55 - w6
    w57 = w53*y_debris_dot
    w58 = w53*y_tug_dot
    w59 = w53*x_debris_dot
    w60 = w34*w48
    w61 = theta_tug_dot*w53
    w62 = w36*w48
    w63 = phi_10_dot*w53
    w64 = w35*w48
    w65 = phi_1_dot*w53
    w66 = w37*w48
    w67 = phi_2_dot*w53
    w68 = w38*w48
    w69 = phi_3_dot*w53
    w70 = w39*w48
    w71 = phi_4_dot*w53
    w72 = w40*w48
    w73 = phi_5_dot*w53
    w74 = w41*w48
    w75 = phi_6_dot*w53
    w76 = w42*w48
    w77 = phi_7_dot*w53
    w78 = w43*w48
    w79 = phi_8_dot*w53
    w80 = w44*w48
    w81 = phi_9_dot*w53
    w82 = theta_debris_dot*w53
    w83 = w52*w54 - w52*w59 - w56*w57 + w56*w58 + w61*(w60 - w9) + w63*(-w15 - w62) + w65*(-w13 - w64) + w67*(-w17 - w66) + w69*(-w19 - w68) + w71*(-w21 - w70) + w73*(-w23 - w72) + w75*(-w25 - w74) + w77*(-w27 - w76) + w79*(-w29 - w78) + w81*(-w31 - w80) + w82*(w32 + w45*w48)
    w84 = w55 + w6
    w85 = w51 - w7
    w86 = w54*w85 - w57*w84 + w58*w84 - w59*w85 + w61*(w60 + w9) + w63*(w15 - w62) + w65*(w13 - w64) + w67*(w17 - w66) + w69*(w19 - w68) + w71*(w21 - w70) + w73*(w23 - w72) + w75*(w25 - w74) + w77*(w27 - w76) + w79*(w29 - w78) + w81*(w31 - w80) + w82*(w3*w45*w5 - w32)
    w87 = ca.if_else(ca.logic_and((d_exit >= w32), (d_throat <= w32)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w47,
        w50,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w83,
        w86,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((w46 > 0), w87*ca.fmax(0, -c_N*w47 - k_N*w83), 0),
        ca.if_else((w49 > 0), w87*ca.fmax(0, -c_N*w50 - k_N*w86), 0),
    ))
    return ca.Function("contact", [q, qd, p], [out_gap, out_gap_rate, out_normal_force], ["q", "qd", "p"], ["gap", "gap_rate", "normal_force"])
