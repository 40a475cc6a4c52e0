# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 10 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: a5177b40916b5648e6a4dfaf84399bc550ec40f030e9345164feae170f0c87f8
"""
Tug + 10-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 10
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('phi_4', 'rad'), ('phi_5', 'rad'), ('phi_6', 'rad'), ('phi_7', 'rad'), ('phi_8', 'rad'), ('phi_9', 'rad'), ('phi_10', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'a5177b40916b5648e6a4dfaf84399bc550ec40f030e9345164feae170f0c87f8'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = ca.sin(theta_tug)
    w3 = a_root*m_debris
    w4 = a_root*w0
    w5 = -w2*w3 - w2*w4
    w6 = ca.sin(phi_1)
    w7 = l_probe/10
    w8 = m_debris*w7
    w9 = (l_probe)**2
    w10 = mu*w9
    w11 = 19*w10/200
    w12 = -w11*w6 - w6*w8
    w13 = ca.sin(phi_2)
    w14 = 17*w10/200
    w15 = -w13*w14 - w13*w8
    w16 = ca.sin(phi_3)
    w17 = 3*w10/40
    w18 = -w16*w17 - w16*w8
    w19 = ca.sin(phi_4)
    w20 = 13*w10/200
    w21 = -w19*w20 - w19*w8
    w22 = ca.sin(phi_5)
    w23 = 11*w10/200
    w24 = -w22*w23 - w22*w8
    w25 = ca.sin(phi_6)
    w26 = 9*w10/200
    w27 = -w25*w26 - w25*w8
    w28 = ca.sin(phi_7)
    w29 = 7*w10/200
    w30 = -w28*w29 - w28*w8
    w31 = ca.sin(phi_8)
    w32 = w10/40
    w33 = -w31*w32 - w31*w8
    w34 = ca.sin(phi_9)
    w35 = 3*w10/200
    w36 = -w34*w35 - w34*w8
    w37 = ca.sin(phi_10)
    w38 = w10/200
    w39 = m_debris*(-d_throat*w37 - w37*w7) - w37*w38
    w40 = ca.cos(theta_tug)
    w41 = w3*w40 + w4*w40
    w42 = ca.cos(phi_1)
    w43 = w11*w42 + w42*w8
    w44 = ca.cos(phi_2)
    w45 = w14*w44 + w44*w8
    w46 = ca.cos(phi_3)
    w47 = w17*w46 + w46*w8
    w48 = ca.cos(phi_4)
    w49 = w20*w48 + w48*w8
    w50 = ca.cos(phi_5)
    w51 = w23*w50 + w50*w8
    w52 = ca.cos(phi_6)
    w53 = w26*w52 + w52*w8
    w54 = ca.cos(phi_7)
    w55 = w29*w54 + w54*w8
    w56 = ca.cos(phi_8)
    w57 = w32*w56 + w56*w8
    w58 = ca.cos(phi_9)
    w59 = w35*w58 + w58*w8
    w60 = ca.cos(phi_10)
    w61 = m_debris*(d_throat*w60 + w60*w7) + w38*w60
    w62 = (a_root)**2
    w63 = -theta_tug
    w64 = ca.cos(phi_1 + w63)
    w65 = w3*w7
    w66 = a_root*w11*w64 + w64*w65
    w67 = ca.cos(phi_2 + w63)
    w68 = a_root*w14*w67 + w65*w67
    w69 = ca.cos(phi_3 + w63)
    w70 = a_root*w17*w69 + w65*w69
    w71 = ca.cos(phi_4 + w63)
    w72 = a_root*w20*w71 + w65*w71
    w73 = ca.cos(phi_5 + w63)
    w74 = a_root*w23*w73 + w65*w73
    w75 = ca.cos(phi_6 + w63)
    w76 = a_root*w26*w75 + w65*w75
    w77 = ca.cos(phi_7 + w63)
    w78 = a_root*w29*w77 + w65*w77
    w79 = ca.cos(phi_8 + w63)
    w80 = a_root*w32*w79 + w65*w79
    w81 = ca.cos(phi_9 + w63)
    w82 = a_root*w35*w81 + w65*w81
    w83 = a_root*ca.cos(phi_10 + w63)
    w84 = m_debris*(d_throat*w83 + w7*w83) + w38*w83
    w85 = w9/100
    w86 = m_debris*w85
    w87 = (l_probe)**3*mu
    w88 = -phi_2
    w89 = ca.cos(phi_1 + w88)
    w90 = w86*w89 + 17*w87*w89/2000
    w91 = -phi_3
    w92 = ca.cos(phi_1 + w91)
    w93 = 3*w87/400
    w94 = w86*w92 + w92*w93
    w95 = -phi_4
    w96 = ca.cos(phi_1 + w95)
    w97 = 13*w87/2000
    w98 = w86*w96 + w96*w97
    w99 = -phi_5
    w100 = ca.cos(phi_1 + w99)
    w101 = 11*w87/2000
    w102 = w100*w101 + w100*w86
    w103 = -phi_6
    w104 = ca.cos(phi_1 + w103)
    w105 = 9*w87/2000
    w106 = w104*w105 + w104*w86
    w107 = -phi_7
    w108 = ca.cos(phi_1 + w107)
    w109 = 7*w87/2000
    w110 = w108*w109 + w108*w86
    w111 = -phi_8
    w112 = ca.cos(phi_1 + w111)
    w113 = w87/400
    w114 = w112*w113 + w112*w86
    w115 = -phi_9
    w116 = ca.cos(phi_1 + w115)
    w117 = 3*w87/2000
    w118 = w116*w117 + w116*w86
    w119 = ca.cos(phi_1 - phi_10)
    w120 = w87/2000
    w121 = d_throat*w7
    w122 = m_debris*(w119*w121 + w119*w85) + w119*w120
    w123 = ca.cos(phi_2 + w91)
    w124 = w123*w86 + w123*w93
    w125 = ca.cos(phi_2 + w95)
    w126 = w125*w86 + w125*w97
    w127 = ca.cos(phi_2 + w99)
    w128 = w101*w127 + w127*w86
    w129 = ca.cos(phi_2 + w103)
    w130 = w105*w129 + w129*w86
    w131 = ca.cos(phi_2 + w107)
    w132 = w109*w131 + w131*w86
    w133 = ca.cos(phi_2 + w111)
    w134 = w113*w133 + w133*w86
    w135 = ca.cos(phi_2 + w115)
    w136 = w117*w135 + w135*w86
    w137 = ca.cos(phi_10 + w88)
    w138 = m_debris*(w121*w137 + w137*w85) + w120*w137
    w139 = ca.cos(phi_3 + w95)
    w140 = w139*w86 + w139*w97
    w141 = ca.cos(phi_3 + w99)
    w142 = w101*w141 + w141*w86
    w143 = ca.cos(phi_3 + w103)
    w144 = w105*w143 + w143*w86
    w145 = ca.cos(phi_3 + w107)
    w146 = w109*w145 + w145*w86
    w147 = ca.cos(phi_3 + w111)
    w148 = w113*w147 + w147*w86
    w149 = ca.cos(phi_3 + w115)
    w150 = w117*w149 + w149*w86
    w151 = ca.cos(phi_10 + w91)
    w152 = m_debris*(w121*w151 + w151*w85) + w120*w151
    w153 = ca.cos(phi_4 + w99)
    w154 = w101*w153 + w153*w86
    w155 = ca.cos(phi_4 + w103)
    w156 = w105*w155 + w155*w86
    w157 = ca.cos(phi_4 + w107)
    w158 = w109*w157 + w157*w86
    w159 = ca.cos(phi_4 + w111)
    w160 = w113*w159 + w159*w86
    w161 = ca.cos(phi_4 + w115)
    w162 = w117*w161 + w161*w86
    w163 = ca.cos(phi_10 + w95)
    w164 = m_debris*(w121*w163 + w163*w85) + w120*w163
    w165 = ca.cos(phi_5 + w103)
    w166 = w105*w165 + w165*w86
    w167 = ca.cos(phi_5 + w107)
    w168 = w109*w167 + w167*w86
    w169 = ca.cos(phi_5 + w111)
    w170 = w113*w169 + w169*w86
    w171 = ca.cos(phi_5 + w115)
    w172 = w117*w171 + w171*w86
    w173 = ca.cos(phi_10 + w99)
    w174 = m_debris*(w121*w173 + w173*w85) + w120*w173
    w175 = ca.cos(phi_6 + w107)
    w176 = w109*w175 + w175*w86
    w177 = ca.cos(phi_6 + w111)
    w178 = w113*w177 + w177*w86
    w179 = ca.cos(phi_6 + w115)
    w180 = w117*w179 + w179*w86
    w181 = ca.cos(phi_10 + w103)
    w182 = m_debris*(w121*w181 + w181*w85) + w120*w181
    w183 = ca.cos(phi_7 + w111)
    w184 = w113*w183 + w183*w86
    w185 = ca.cos(phi_7 + w115)
    w186 = w117*w185 + w185*w86
    w187 = ca.cos(phi_10 + w107)
    w188 = m_debris*(w121*w187 + w187*w85) + w120*w187
    w189 = ca.cos(phi_8 + w115)
    w190 = w117*w189 + w189*w86
    w191 = ca.cos(phi_10 + w111)
    w192 = m_debris*(w121*w191 + w191*w85) + w120*w191
    w193 = ca.cos(phi_10 + w115)
    w194 = m_debris*(w121*w193 + w193*w85) + w120*w193
    out_M = ca.SX(ca.Sparsity.triplet(13, 13, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12]), ca.vertcat(
        w1,
        w5,
        w12,
        w15,
        w18,
        w21,
        w24,
        w27,
        w30,
        w33,
        w36,
        w39,
        w1,
        w41,
        w43,
        w45,
        w47,
        w49,
        w51,
        w53,
        w55,
        w57,
        w59,
        w61,
        w5,
        w41,
        J_tug + m_debris*w62 + w0*w62,
        w66,
        w68,
        w70,
        w72,
        w74,
        w76,
        w78,
        w80,
        w82,
        w84,
        w12,
        w43,
        w66,
        w86 + 7*w87/750,
        w90,
        w94,
        w98,
        w102,
        w106,
        w110,
        w114,
        w118,
        w122,
        w15,
        w45,
        w68,
        w90,
        w86 + w87/120,
        w124,
        w126,
        w128,
        w130,
        w132,
        w134,
        w136,
        w138,
        w18,
        w47,
        w70,
        w94,
        w124,
        w86 + 11*w87/1500,
        w140,
        w142,
        w144,
        w146,
        w148,
        w150,
        w152,
        w21,
        w49,
        w72,
        w98,
        w126,
        w140,
        w86 + 19*w87/3000,
        w154,
        w156,
        w158,
        w160,
        w162,
        w164,
        w24,
        w51,
        w74,
        w102,
        w128,
        w142,
        w154,
        w86 + 2*w87/375,
        w166,
        w168,
        w170,
        w172,
        w174,
        w27,
        w53,
        w76,
        w106,
        w130,
        w144,
        w156,
        w166,
        w86 + 13*w87/3000,
        w176,
        w178,
        w180,
        w182,
        w30,
        w55,
        w78,
        w110,
        w132,
        w146,
        w158,
        w168,
        w176,
        w86 + w87/300,
        w184,
        w186,
        w188,
        w33,
        w57,
        w80,
        w114,
        w134,
        w148,
        w160,
        w170,
        w178,
        w184,
        w86 + 7*w87/3000,
        w190,
        w192,
        w36,
        w59,
        w82,
        w118,
        w136,
        w150,
        w162,
        w172,
        w180,
        w186,
        w190,
        w86 + w87/750,
        w194,
        w39,
        w61,
        w84,
        w122,
        w138,
        w152,
        w164,
        w174,
        w182,
        w188,
        w192,
        w194,
        J_debris + m_debris*((d_throat)**2 + d_throat*l_probe/5 + w85) + w87/3000,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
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
    w33 = ca.cos(phi_10)
    w34 = w32*w33
    w35 = w30*w6 + w31
    w36 = d_throat*w32
    w37 = w1*ca.sin(theta_tug)
    w38 = w3*ca.sin(phi_1)
    w39 = w8*ca.sin(phi_2)
    w40 = w37 + w38*w6
    w41 = w11*ca.sin(phi_3)
    w42 = w39*w6 + w40
    w43 = w14*ca.sin(phi_4)
    w44 = w41*w6 + w42
    w45 = w17*ca.sin(phi_5)
    w46 = w43*w6 + w44
    w47 = w20*ca.sin(phi_6)
    w48 = w45*w6 + w46
    w49 = w23*ca.sin(phi_7)
    w50 = w47*w6 + w48
    w51 = w26*ca.sin(phi_8)
    w52 = w49*w6 + w50
    w53 = w29*ca.sin(phi_9)
    w54 = w51*w6 + w52
    w55 = ca.sin(phi_10)
    w56 = w32*w55
    w57 = w53*w6 + w54
    w58 = 2*phi_1_dot
    w59 = -2*theta_tug_dot + w58
    w60 = 5/l_probe
    w61 = D_bend*w60
    w62 = 2*phi_1
    w63 = -2*theta_tug + w62
    w64 = EJ*w60
    w65 = (l_probe)**2
    w66 = -theta_tug
    w67 = ca.sin(phi_1 + w66)
    w68 = a_root*w6
    w69 = w3*w67*w68
    w70 = ca.sin(phi_2 + w66)
    w71 = w70*w8
    w72 = a_root*w5
    w73 = ca.sin(phi_3 + w66)
    w74 = w11*w73
    w75 = w68*w71 + w69
    w76 = ca.sin(phi_4 + w66)
    w77 = w14*w76
    w78 = w68*w74 + w75
    w79 = ca.sin(phi_5 + w66)
    w80 = w17*w79
    w81 = w68*w77 + w78
    w82 = ca.sin(phi_6 + w66)
    w83 = w20*w82
    w84 = w68*w80 + w81
    w85 = ca.sin(phi_7 + w66)
    w86 = w23*w85
    w87 = w68*w83 + w84
    w88 = ca.sin(phi_8 + w66)
    w89 = w26*w88
    w90 = w68*w86 + w87
    w91 = ca.sin(phi_9 + w66)
    w92 = w29*w91
    w93 = w68*w89 + w90
    w94 = ca.sin(phi_10 + w66)
    w95 = a_root*w94
    w96 = w32*w95
    w97 = w68*w92 + w93
    w98 = 2*phi_2_dot
    w99 = w58 - w98
    w100 = 2*phi_2
    w101 = -w100 + w62
    w102 = w65/200
    w103 = w1*w6
    w104 = w103*w67
    w105 = -phi_2
    w106 = ca.sin(phi_1 + w105)
    w107 = w106*w8
    w108 = -phi_3
    w109 = ca.sin(phi_1 + w108)
    w110 = w109*w11
    w111 = w65/100
    w112 = w104 + w107*w111
    w113 = -phi_4
    w114 = ca.sin(phi_1 + w113)
    w115 = w114*w14
    w116 = w110*w111 + w112
    w117 = -phi_5
    w118 = ca.sin(phi_1 + w117)
    w119 = w118*w17
    w120 = w111*w115 + w116
    w121 = -phi_6
    w122 = ca.sin(phi_1 + w121)
    w123 = w122*w20
    w124 = w111*w119 + w120
    w125 = -phi_7
    w126 = ca.sin(phi_1 + w125)
    w127 = w126*w23
    w128 = w111*w123 + w124
    w129 = -phi_8
    w130 = ca.sin(phi_1 + w129)
    w131 = w130*w26
    w132 = w111*w127 + w128
    w133 = -phi_9
    w134 = ca.sin(phi_1 + w133)
    w135 = w134*w29
    w136 = w111*w131 + w132
    w137 = ca.sin(phi_1 - phi_10)
    w138 = w137*w32
    w139 = w111*w135 + w136
    w140 = w36*w6
    w141 = 2*phi_3_dot
    w142 = -w141 + w98
    w143 = 2*phi_3
    w144 = w100 - w143
    w145 = w106*w3
    w146 = ca.sin(phi_2 + w108)
    w147 = w11*w146
    w148 = w103*w70 - w111*w145
    w149 = ca.sin(phi_2 + w113)
    w150 = w14*w149
    w151 = w111*w147 + w148
    w152 = ca.sin(phi_2 + w117)
    w153 = w152*w17
    w154 = w111*w150 + w151
    w155 = ca.sin(phi_2 + w121)
    w156 = w155*w20
    w157 = w111*w153 + w154
    w158 = ca.sin(phi_2 + w125)
    w159 = w158*w23
    w160 = w111*w156 + w157
    w161 = ca.sin(phi_2 + w129)
    w162 = w161*w26
    w163 = w111*w159 + w160
    w164 = ca.sin(phi_2 + w133)
    w165 = w164*w29
    w166 = w111*w162 + w163
    w167 = ca.sin(phi_10 + w105)
    w168 = w167*w32
    w169 = w111*w165 + w166
    w170 = 2*phi_4_dot
    w171 = w141 - w170
    w172 = 2*phi_4
    w173 = w143 - w172
    w174 = w109*w3
    w175 = w146*w8
    w176 = ca.sin(phi_3 + w113)
    w177 = w14*w176
    w178 = w103*w73 - w111*w174 - w111*w175
    w179 = ca.sin(phi_3 + w117)
    w180 = w17*w179
    w181 = w111*w177 + w178
    w182 = ca.sin(phi_3 + w121)
    w183 = w182*w20
    w184 = w111*w180 + w181
    w185 = ca.sin(phi_3 + w125)
    w186 = w185*w23
    w187 = w111*w183 + w184
    w188 = ca.sin(phi_3 + w129)
    w189 = w188*w26
    w190 = w111*w186 + w187
    w191 = ca.sin(phi_3 + w133)
    w192 = w191*w29
    w193 = w111*w189 + w190
    w194 = ca.sin(phi_10 + w108)
    w195 = w194*w32
    w196 = w111*w192 + w193
    w197 = 2*phi_5_dot
    w198 = w170 - w197
    w199 = 2*phi_5
    w200 = w172 - w199
    w201 = w114*w3
    w202 = w149*w8
    w203 = w11*w176
    w204 = w111*w201
    w205 = w111*w202
    w206 = w111*w203
    w207 = ca.sin(phi_4 + w117)
    w208 = ca.sin(phi_4 + w121)
    w209 = w20*w208
    w210 = w103*w76 + w111*w17*w207 - w204 - w205 - w206
    w211 = ca.sin(phi_4 + w125)
    w212 = w211*w23
    w213 = w111*w209 + w210
    w214 = ca.sin(phi_4 + w129)
    w215 = w214*w26
    w216 = w111*w212 + w213
    w217 = ca.sin(phi_4 + w133)
    w218 = w217*w29
    w219 = w111*w215 + w216
    w220 = ca.sin(phi_10 + w113)
    w221 = w220*w32
    w222 = w111*w218 + w219
    w223 = 2*phi_6_dot
    w224 = w197 - w223
    w225 = 2*phi_6
    w226 = w199 - w225
    w227 = w118*w3
    w228 = w152*w8
    w229 = w11*w179
    w230 = w14*w207
    w231 = ca.sin(phi_5 + w121)
    w232 = w111*w227
    w233 = w111*w228
    w234 = w111*w229
    w235 = w111*w230
    w236 = -a_root*l_probe*w0*w79/10 + w232 + w233 + w234 + w235
    w237 = ca.sin(phi_5 + w125)
    w238 = -w20*w231*w65/100 + w236
    w239 = ca.sin(phi_5 + w129)
    w240 = w239*w26
    w241 = w103*w79 + w111*w20*w231 + w111*w23*w237 - w232 - w233 - w234 - w235
    w242 = ca.sin(phi_5 + w133)
    w243 = w242*w29
    w244 = w111*w240 + w241
    w245 = ca.sin(phi_10 + w117)
    w246 = w245*w32
    w247 = 2*phi_7_dot
    w248 = w223 - w247
    w249 = 2*phi_7
    w250 = w225 - w249
    w251 = w122*w3
    w252 = w155*w8
    w253 = w11*w182
    w254 = w14*w208
    w255 = w17*w231
    w256 = ca.sin(phi_6 + w125)
    w257 = -a_root*l_probe*w0*w82/10 + w111*w251 + w111*w252 + w111*w253 + w111*w254 + w111*w255
    w258 = ca.sin(phi_6 + w129)
    w259 = -w23*w256*w65/100 + w257
    w260 = ca.sin(phi_6 + w133)
    w261 = -w258*w26*w65/100 + w259
    w262 = ca.sin(phi_10 + w121)
    w263 = w262*w32
    w264 = -w260*w29*w65/100 + w261
    w265 = 2*phi_8_dot
    w266 = w247 - w265
    w267 = 2*phi_8
    w268 = w249 - w267
    w269 = w126*w3
    w270 = w158*w8
    w271 = w11*w185
    w272 = w14*w211
    w273 = w17*w237
    w274 = w20*w256
    w275 = ca.sin(phi_7 + w129)
    w276 = -a_root*l_probe*w0*w85/10 + w111*w269 + w111*w270 + w111*w271 + w111*w272 + w111*w273 + w111*w274
    w277 = ca.sin(phi_7 + w133)
    w278 = -w26*w275*w65/100 + w276
    w279 = ca.sin(phi_10 + w125)
    w280 = w279*w32
    w281 = -w277*w29*w65/100 + w278
    w282 = -2*phi_9_dot
    w283 = w265 + w282
    w284 = -2*phi_9
    w285 = w267 + w284
    w286 = w130*w3
    w287 = w161*w8
    w288 = w11*w188
    w289 = w14*w214
    w290 = w17*w239
    w291 = w20*w258
    w292 = w23*w275
    w293 = ca.sin(phi_8 + w133)
    w294 = -a_root*l_probe*w0*w88/10 + w111*w286 + w111*w287 + w111*w288 + w111*w289 + w111*w290 + w111*w291 + w111*w292
    w295 = ca.sin(phi_10 + w129)
    w296 = w295*w32
    w297 = -w29*w293*w65/100 + w294
    w298 = 2*phi_10_dot + w282
    w299 = 2*phi_10 + w284
    w300 = w134*w3
    w301 = w164*w8
    w302 = w11*w191
    w303 = w14*w217
    w304 = w17*w242
    w305 = w20*w260
    w306 = w23*w277
    w307 = w26*w293
    w308 = ca.sin(phi_10 + w133)
    w309 = w308*w32
    w310 = -a_root*l_probe*w0*w91/10 + w111*w300 + w111*w301 + w111*w302 + w111*w303 + w111*w304 + w111*w305 + w111*w306 + w111*w307
    w311 = w1*w94
    w312 = w137*w3
    w313 = w167*w8
    w314 = w11*w194
    w315 = w14*w220
    w316 = w17*w245
    w317 = w20*w262
    w318 = w23*w279
    w319 = w26*w295
    w320 = w29*w308
    w321 = d_throat*w6
    out_F = ca.SX(ca.Sparsity.triplet(13, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -m_debris*(-w33*w36 - w34*w6 - w35) - w7*(-w10 - w5*w9) - w7*(-w2 - w4*w5) - w7*(-w12*w5 - w13) - w7*(-w15*w5 - w16) - w7*(-w18*w5 - w19) - w7*(-w21*w5 - w22) - w7*(-w24*w5 - w25) - w7*(-w27*w5 - w28) - w7*(-w30*w5 - w31) - w7*(-w34*w5 - w35),
        -m_debris*(-w36*w55 - w56*w6 - w57) - w7*(-w37 - w38*w5) - w7*(-w39*w5 - w40) - w7*(-w41*w5 - w42) - w7*(-w43*w5 - w44) - w7*(-w45*w5 - w46) - w7*(-w47*w5 - w48) - w7*(-w49*w5 - w50) - w7*(-w5*w51 - w52) - w7*(-w5*w53 - w54) - w7*(-w5*w56 - w57),
        a_root*mu*w3*w65*w67/200 - m_debris*(-w36*w95 - w6*w96 - w97) + w59*w61 + w63*w64 - w7*(-w69 - w71*w72) - w7*(-w5*w96 - w97) - w7*(-w72*w74 - w75) - w7*(-w72*w77 - w78) - w7*(-w72*w80 - w81) - w7*(-w72*w83 - w84) - w7*(-w72*w86 - w87) - w7*(-w72*w89 - w90) - w7*(-w72*w92 - w93),
        -m_debris*(w111*w138 + w137*w140 + w139) - mu*w1*w102*w67 - w101*w64 - w59*w61 - w61*w99 - w63*w64 - w7*(w102*w107 + w104) - w7*(w102*w110 + w112) - w7*(w102*w115 + w116) - w7*(w102*w119 + w120) - w7*(w102*w123 + w124) - w7*(w102*w127 + w128) - w7*(w102*w131 + w132) - w7*(w102*w135 + w136) - w7*(w102*w138 + w139),
        -m_debris*(-w111*w168 - w140*w167 + w169) + w101*w64 - w142*w61 - w144*w64 + w61*w99 - w7*(w102*w147 + w148) - w7*(w102*w150 + w151) - w7*(w102*w153 + w154) - w7*(w102*w156 + w157) - w7*(w102*w159 + w160) - w7*(w102*w162 + w163) - w7*(w102*w165 + w166) - w7*(-w102*w168 + w169) - w7*(w1*w5*w70 - w102*w145),
        -m_debris*(-w111*w195 - w140*w194 + w196) + w142*w61 + w144*w64 - w171*w61 - w173*w64 - w7*(w102*w177 + w178) - w7*(w102*w180 + w181) - w7*(w102*w183 + w184) - w7*(w102*w186 + w187) - w7*(w102*w189 + w190) - w7*(w102*w192 + w193) - w7*(-w102*w195 + w196) - w7*(a_root*l_probe*w0*w73/20 - w102*w174 - w102*w175),
        -m_debris*(-w111*w221 - w140*w220 + w222) + w171*w61 + w173*w64 - w198*w61 - w200*w64 - w7*(w102*w209 + w210) - w7*(w102*w212 + w213) - w7*(w102*w215 + w216) - w7*(w102*w218 + w219) - w7*(-w102*w221 + w222) - w7*(a_root*l_probe*w0*w76/20 - w102*w201 - w102*w202 - w102*w203) - w7*(a_root*l_probe*w0*w76/10 + w17*w207*w65/200 - w204 - w205 - w206),
        -m_debris*(-w111*w246 - w140*w245 + w23*w237*w65/100 - w238 + w239*w26*w65/100 + w242*w29*w65/100) + w198*w61 + w200*w64 - w224*w61 - w226*w64 - w7*(w102*w240 + w241) - w7*(w102*w243 + w244) - w7*(w20*w231*w65/200 - w236) - w7*(w23*w237*w65/200 - w238) - w7*(-w102*w246 + w111*w243 + w244) - w7*(a_root*l_probe*w0*w79/20 - w102*w227 - w102*w228 - w102*w229 - w102*w230),
        -m_debris*(-w111*w263 - w140*w262 - w264) + w224*w61 + w226*w64 - w248*w61 - w250*w64 - w7*(-w102*w263 - w264) - w7*(w23*w256*w65/200 - w257) - w7*(w258*w26*w65/200 - w259) - w7*(w260*w29*w65/200 - w261) - w7*(a_root*l_probe*w0*w82/20 - w102*w251 - w102*w252 - w102*w253 - w102*w254 - w102*w255),
        -m_debris*(-w111*w280 - w140*w279 - w281) + w248*w61 + w250*w64 - w266*w61 - w268*w64 - w7*(-w102*w280 - w281) - w7*(w26*w275*w65/200 - w276) - w7*(w277*w29*w65/200 - w278) - w7*(a_root*l_probe*w0*w85/20 - w102*w269 - w102*w270 - w102*w271 - w102*w272 - w102*w273 - w102*w274),
        -m_debris*(-w111*w296 - w140*w295 - w297) + w266*w61 + w268*w64 - w283*w61 - w285*w64 - w7*(-w102*w296 - w297) - w7*(w29*w293*w65/200 - w294) - w7*(a_root*l_probe*w0*w88/20 - w102*w286 - w102*w287 - w102*w288 - w102*w289 - w102*w290 - w102*w291 - w102*w292),
        -m_debris*(-w111*w309 - w140*w308 - w310) + w283*w61 + w285*w64 + w298*w61 + w299*w64 - w7*(-w102*w309 - w310) - w7*(a_root*l_probe*w0*w91/20 - w102*w300 - w102*w301 - w102*w302 - w102*w303 - w102*w304 - w102*w305 - w102*w306 - w102*w307),
        -m_debris*(d_throat*w311 - w111*w312 + w111*w313 + w111*w314 + w111*w315 + w111*w316 + w111*w317 + w111*w318 + w111*w319 + w111*w320 + w311*w6 - w312*w321 + w313*w321 + w314*w321 + w315*w321 + w316*w321 + w317*w321 + w318*w321 + w319*w321 + w320*w321) - w298*w61 - w299*w64 - w7*(-w102*w312 + w102*w313 + w102*w314 + w102*w315 + w102*w316 + w102*w317 + w102*w318 + w102*w319 + w102*w320 + w311*w5),
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (phi_10_dot)**2
    w1 = (theta_tug_dot)**2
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
    w14 = w13/400
    w15 = phi_1_dot*ca.sin(phi_1)
    w16 = l_probe/10
    w17 = w16*x_tug_dot
    w18 = phi_1_dot*ca.cos(phi_1)
    w19 = w16*y_tug_dot
    w20 = -theta_tug
    w21 = phi_1 + w20
    w22 = phi_1_dot*ca.cos(w21)
    w23 = a_root*theta_tug_dot
    w24 = w16*w23
    w25 = 2*x_tug_dot
    w26 = 2*y_tug_dot
    w27 = (a_root)**2*w1 + w12 - w23*w25*ca.sin(theta_tug) + w23*w26*ca.cos(theta_tug)
    w28 = l_probe*mu/20
    w29 = phi_2_dot*ca.sin(phi_2)
    w30 = phi_2_dot*ca.cos(phi_2)
    w31 = -phi_2
    w32 = phi_1 + w31
    w33 = phi_2_dot*ca.cos(w32)
    w34 = w13/100
    w35 = phi_1_dot*w34
    w36 = phi_2_dot*ca.cos(phi_2 + w20)
    w37 = l_probe/5
    w38 = w37*x_tug_dot
    w39 = w37*y_tug_dot
    w40 = w23*w37
    w41 = -w15*w38 + w18*w39 + w22*w40 + w27 + w3*w34
    w42 = phi_3_dot*ca.sin(phi_3)
    w43 = phi_3_dot*ca.cos(phi_3)
    w44 = -phi_3
    w45 = phi_3_dot*ca.cos(phi_1 + w44)
    w46 = phi_2 + w44
    w47 = phi_3_dot*ca.cos(w46)
    w48 = phi_2_dot*w34
    w49 = phi_3_dot*ca.cos(phi_3 + w20)
    w50 = w13/50
    w51 = phi_1_dot*w50
    w52 = -w29*w38 + w30*w39 + w33*w51 + w34*w4 + w36*w40 + w41
    w53 = phi_4_dot*ca.sin(phi_4)
    w54 = phi_4_dot*ca.cos(phi_4)
    w55 = -phi_4
    w56 = phi_4_dot*ca.cos(phi_1 + w55)
    w57 = phi_4_dot*ca.cos(phi_2 + w55)
    w58 = phi_3 + w55
    w59 = phi_4_dot*ca.cos(w58)
    w60 = phi_3_dot*w34
    w61 = phi_4_dot*ca.cos(phi_4 + w20)
    w62 = phi_2_dot*w50
    w63 = w34*w5 - w38*w42 + w39*w43 + w40*w49 + w45*w51 + w47*w62 + w52
    w64 = phi_5_dot*ca.sin(phi_5)
    w65 = phi_5_dot*ca.cos(phi_5)
    w66 = -phi_5
    w67 = phi_5_dot*ca.cos(phi_1 + w66)
    w68 = phi_5_dot*ca.cos(phi_2 + w66)
    w69 = phi_5_dot*ca.cos(phi_3 + w66)
    w70 = phi_4 + w66
    w71 = phi_5_dot*ca.cos(w70)
    w72 = phi_4_dot*w34
    w73 = phi_5_dot*ca.cos(phi_5 + w20)
    w74 = phi_3_dot*w50
    w75 = w34*w6 - w38*w53 + w39*w54 + w40*w61 + w51*w56 + w57*w62 + w59*w74 + w63
    w76 = phi_6_dot*ca.sin(phi_6)
    w77 = phi_6_dot*ca.cos(phi_6)
    w78 = -phi_6
    w79 = phi_6_dot*ca.cos(phi_1 + w78)
    w80 = phi_6_dot*ca.cos(phi_2 + w78)
    w81 = phi_6_dot*ca.cos(phi_3 + w78)
    w82 = phi_6_dot*ca.cos(phi_4 + w78)
    w83 = phi_5 + w78
    w84 = phi_6_dot*ca.cos(w83)
    w85 = phi_5_dot*w34
    w86 = phi_6_dot*ca.cos(phi_6 + w20)
    w87 = phi_4_dot*w50
    w88 = w34*w7 - w38*w64 + w39*w65 + w40*w73 + w51*w67 + w62*w68 + w69*w74 + w71*w87 + w75
    w89 = phi_7_dot*ca.sin(phi_7)
    w90 = phi_7_dot*ca.cos(phi_7)
    w91 = -phi_7
    w92 = phi_7_dot*ca.cos(phi_1 + w91)
    w93 = phi_7_dot*ca.cos(phi_2 + w91)
    w94 = phi_7_dot*ca.cos(phi_3 + w91)
    w95 = phi_7_dot*ca.cos(phi_4 + w91)
    w96 = phi_7_dot*ca.cos(phi_5 + w91)
    w97 = phi_6 + w91
    w98 = phi_7_dot*ca.cos(w97)
    w99 = phi_6_dot*w34
    w100 = phi_7_dot*ca.cos(phi_7 + w20)
    w101 = phi_5_dot*w50
    w102 = w101*w84 + w34*w8 - w38*w76 + w39*w77 + w40*w86 + w51*w79 + w62*w80 + w74*w81 + w82*w87 + w88
    w103 = phi_8_dot*ca.sin(phi_8)
    w104 = phi_8_dot*ca.cos(phi_8)
    w105 = -phi_8
    w106 = phi_8_dot*ca.cos(phi_1 + w105)
    w107 = phi_8_dot*ca.cos(phi_2 + w105)
    w108 = phi_8_dot*ca.cos(phi_3 + w105)
    w109 = phi_8_dot*ca.cos(phi_4 + w105)
    w110 = phi_8_dot*ca.cos(phi_5 + w105)
    w111 = phi_8_dot*ca.cos(phi_6 + w105)
    w112 = phi_7 + w105
    w113 = phi_8_dot*ca.cos(w112)
    w114 = phi_7_dot*w34
    w115 = phi_8_dot*ca.cos(phi_8 + w20)
    w116 = phi_6_dot*w50
    w117 = w100*w40 + w101*w96 + w102 + w116*w98 + w34*w9 - w38*w89 + w39*w90 + w51*w92 + w62*w93 + w74*w94 + w87*w95
    w118 = phi_9_dot*ca.sin(phi_9)
    w119 = phi_9_dot*ca.cos(phi_9)
    w120 = -phi_9
    w121 = phi_9_dot*ca.cos(phi_1 + w120)
    w122 = phi_9_dot*ca.cos(phi_2 + w120)
    w123 = phi_9_dot*ca.cos(phi_3 + w120)
    w124 = phi_9_dot*ca.cos(phi_4 + w120)
    w125 = phi_9_dot*ca.cos(phi_5 + w120)
    w126 = phi_9_dot*ca.cos(phi_6 + w120)
    w127 = phi_9_dot*ca.cos(phi_7 + w120)
    w128 = phi_8 + w120
    w129 = phi_8_dot*phi_9_dot*ca.cos(w128)
    w130 = phi_9_dot*ca.cos(phi_9 + w20)
    w131 = phi_7_dot*w50
    w132 = w10*w34 + w101*w110 - w103*w38 + w104*w39 + w106*w51 + w107*w62 + w108*w74 + w109*w87 + w111*w116 + w113*w131 + w115*w40 + w117
    w133 = ca.sin(phi_10)
    w134 = phi_10_dot*w133
    w135 = ca.cos(phi_10)
    w136 = phi_10_dot*w135
    w137 = phi_1_dot*ca.cos(phi_1 - phi_10)
    w138 = phi_10_dot*w34
    w139 = phi_2_dot*ca.cos(phi_10 + w31)
    w140 = phi_3_dot*ca.cos(phi_10 + w44)
    w141 = phi_4_dot*ca.cos(phi_10 + w55)
    w142 = phi_5_dot*ca.cos(phi_10 + w66)
    w143 = phi_6_dot*ca.cos(phi_10 + w78)
    w144 = phi_7_dot*ca.cos(phi_10 + w91)
    w145 = phi_8_dot*ca.cos(phi_10 + w105)
    w146 = phi_10 + w120
    w147 = phi_9_dot*ca.cos(w146)
    w148 = w23*ca.cos(phi_10 + w20)
    w149 = phi_10_dot*w148
    w150 = w101*w125 + w11*w34 + w116*w126 - w118*w38 + w119*w39 + w121*w51 + w122*w62 + w123*w74 + w124*w87 + w127*w131 + w129*w50 + w130*w40 + w132
    w151 = d_throat*w37
    w152 = d_throat*phi_10_dot
    w153 = phi_10_dot*w50
    w154 = phi_10_dot*w151
    w155 = 5*EJ/l_probe
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*w0/2 + J_tug*w1/2 + m_debris*((d_throat)**2*w0 + w0*w151 + w0*w34 - w133*w152*w25 - w134*w38 + w135*w152*w26 + w136*w39 + w137*w153 + w137*w154 + w139*w153 + w139*w154 + w140*w153 + w140*w154 + w141*w153 + w141*w154 + w142*w153 + w142*w154 + w143*w153 + w143*w154 + w144*w153 + w144*w154 + w145*w153 + w145*w154 + w147*w153 + w147*w154 + 2*w148*w152 + w149*w37 + w150)/2 + m_tug*w12/2 + w0*w2 + w10*w2 + w11*w2 + w2*w3 + w2*w4 + w2*w5 + w2*w6 + w2*w7 + w2*w8 + w2*w9 + w28*(w14*w3 - w15*w17 + w18*w19 + w22*w24 + w27) + w28*(w14*w4 - w17*w29 + w19*w30 + w24*w36 + w33*w35 + w41) + w28*(w14*w5 - w17*w42 + w19*w43 + w24*w49 + w35*w45 + w47*w48 + w52) + w28*(w14*w6 - w17*w53 + w19*w54 + w24*w61 + w35*w56 + w48*w57 + w59*w60 + w63) + w28*(w14*w7 - w17*w64 + w19*w65 + w24*w73 + w35*w67 + w48*w68 + w60*w69 + w71*w72 + w75) + w28*(w14*w8 - w17*w76 + w19*w77 + w24*w86 + w35*w79 + w48*w80 + w60*w81 + w72*w82 + w84*w85 + w88) + w28*(w100*w24 + w102 + w14*w9 - w17*w89 + w19*w90 + w35*w92 + w48*w93 + w60*w94 + w72*w95 + w85*w96 + w98*w99) + w28*(w10*w14 - w103*w17 + w104*w19 + w106*w35 + w107*w48 + w108*w60 + w109*w72 + w110*w85 + w111*w99 + w113*w114 + w115*w24 + w117) + w28*(w11*w14 + w114*w127 - w118*w17 + w119*w19 + w121*w35 + w122*w48 + w123*w60 + w124*w72 + w125*w85 + w126*w99 + w129*w34 + w130*w24 + w132) + w28*(w0*w14 - w134*w17 + w136*w19 + w137*w138 + w138*w139 + w138*w140 + w138*w141 + w138*w142 + w138*w143 + w138*w144 + w138*w145 + w138*w147 + w149*w16 + w150),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w112)**2*w155 + (w128)**2*w155 + (w146)**2*w155 + w155*(w21)**2 + w155*(w32)**2 + w155*(w46)**2 + w155*(w58)**2 + w155*(w70)**2 + w155*(w83)**2 + w155*(w97)**2,
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.sin(theta_tug)
    w1 = m_debris*theta_tug_dot
    w2 = ca.sin(phi_10)
    w3 = d_throat*w2
    w4 = m_debris*phi_10_dot
    w5 = l_probe/10
    w6 = w4*w5
    w7 = ca.sin(phi_1)
    w8 = phi_1_dot*w7
    w9 = m_debris*w5
    w10 = ca.sin(phi_2)
    w11 = phi_2_dot*w10
    w12 = ca.sin(phi_3)
    w13 = phi_3_dot*w12
    w14 = ca.sin(phi_4)
    w15 = phi_4_dot*w14
    w16 = ca.sin(phi_5)
    w17 = phi_5_dot*w16
    w18 = ca.sin(phi_6)
    w19 = phi_6_dot*w18
    w20 = ca.sin(phi_7)
    w21 = phi_7_dot*w20
    w22 = ca.sin(phi_8)
    w23 = phi_8_dot*w22
    w24 = ca.sin(phi_9)
    w25 = phi_9_dot*w24
    w26 = l_probe*mu
    w27 = theta_tug_dot*w0
    w28 = (l_probe)**2
    w29 = w28/200
    w30 = phi_10_dot*w29
    w31 = mu*w30
    w32 = mu*w28
    w33 = 19*w32/200
    w34 = 17*w32/200
    w35 = 3*w32/40
    w36 = 13*w32/200
    w37 = 11*w32/200
    w38 = 9*w32/200
    w39 = 7*w32/200
    w40 = w32/40
    w41 = 3*w32/200
    w42 = a_root*ca.cos(theta_tug)
    w43 = ca.cos(phi_10)
    w44 = d_throat*w43
    w45 = ca.cos(phi_1)
    w46 = phi_1_dot*w45
    w47 = ca.cos(phi_2)
    w48 = phi_2_dot*w47
    w49 = ca.cos(phi_3)
    w50 = phi_3_dot*w49
    w51 = ca.cos(phi_4)
    w52 = phi_4_dot*w51
    w53 = ca.cos(phi_5)
    w54 = phi_5_dot*w53
    w55 = ca.cos(phi_6)
    w56 = phi_6_dot*w55
    w57 = ca.cos(phi_7)
    w58 = phi_7_dot*w57
    w59 = ca.cos(phi_8)
    w60 = phi_8_dot*w59
    w61 = ca.cos(phi_9)
    w62 = phi_9_dot*w61
    w63 = theta_tug_dot*w42
    w64 = (l_probe)**3*mu/12000
    w65 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w66 = w28/400
    w67 = l_probe/20
    w68 = w67*x_tug_dot
    w69 = w67*y_tug_dot
    w70 = -theta_tug
    w71 = ca.cos(phi_1 + w70)
    w72 = a_root*w67
    w73 = w71*w72
    w74 = w67*x_tug
    w75 = w67*y_tug
    w76 = (a_root)**2*theta_tug_dot - w0*x_tug_dot + w27*y_tug + w42*y_tug_dot + w63*x_tug + w65
    w77 = w26/10
    w78 = -phi_2
    w79 = ca.cos(phi_1 + w78)
    w80 = w29*w79
    w81 = ca.cos(phi_2 + w70)
    w82 = w72*w81
    w83 = w28/100
    w84 = phi_1_dot*w83
    w85 = w5*x_tug_dot
    w86 = w5*y_tug_dot
    w87 = a_root*w5
    w88 = w71*w87
    w89 = w5*x_tug
    w90 = w5*y_tug
    w91 = phi_1_dot*w88 + theta_tug_dot*w88 + w45*w86 + w46*w89 - w7*w85 + w76 + w8*w90 + w84
    w92 = -phi_3
    w93 = ca.cos(phi_1 + w92)
    w94 = w29*w93
    w95 = ca.cos(phi_2 + w92)
    w96 = w29*w95
    w97 = ca.cos(phi_3 + w70)
    w98 = w72*w97
    w99 = phi_2_dot*w83
    w100 = w81*w87
    w101 = phi_2_dot*w100 + theta_tug_dot*w100 - w10*w85 + w11*w90 + w47*w86 + w48*w89 + w79*w84 + w79*w99 + w91 + w99
    w102 = -phi_4
    w103 = ca.cos(phi_1 + w102)
    w104 = w103*w29
    w105 = ca.cos(phi_2 + w102)
    w106 = w105*w29
    w107 = ca.cos(phi_3 + w102)
    w108 = w107*w29
    w109 = ca.cos(phi_4 + w70)
    w110 = w109*w72
    w111 = phi_3_dot*w83
    w112 = w87*w97
    w113 = phi_3_dot*w112 + theta_tug_dot*w112 + w101 + w111*w93 + w111*w95 + w111 - w12*w85 + w13*w90 + w49*w86 + w50*w89 + w84*w93 + w95*w99
    w114 = -phi_5
    w115 = ca.cos(phi_1 + w114)
    w116 = w115*w29
    w117 = ca.cos(phi_2 + w114)
    w118 = w117*w29
    w119 = ca.cos(phi_3 + w114)
    w120 = w119*w29
    w121 = ca.cos(phi_4 + w114)
    w122 = w121*w29
    w123 = ca.cos(phi_5 + w70)
    w124 = w123*w72
    w125 = phi_4_dot*w83
    w126 = w109*w87
    w127 = phi_4_dot*w126 + theta_tug_dot*w126 + w103*w125 + w103*w84 + w105*w125 + w105*w99 + w107*w111 + w107*w125 + w113 + w125 - w14*w85 + w15*w90 + w51*w86 + w52*w89
    w128 = -phi_6
    w129 = ca.cos(phi_1 + w128)
    w130 = w129*w29
    w131 = ca.cos(phi_2 + w128)
    w132 = w131*w29
    w133 = ca.cos(phi_3 + w128)
    w134 = w133*w29
    w135 = ca.cos(phi_4 + w128)
    w136 = w135*w29
    w137 = ca.cos(phi_5 + w128)
    w138 = w137*w29
    w139 = ca.cos(phi_6 + w70)
    w140 = w139*w72
    w141 = phi_5_dot*w83
    w142 = w123*w87
    w143 = phi_5_dot*w142 + theta_tug_dot*w142 + w111*w119 + w115*w141 + w115*w84 + w117*w141 + w117*w99 + w119*w141 + w121*w125 + w121*w141 + w127 + w141 - w16*w85 + w17*w90 + w53*w86 + w54*w89
    w144 = -phi_7
    w145 = ca.cos(phi_1 + w144)
    w146 = w145*w29
    w147 = ca.cos(phi_2 + w144)
    w148 = w147*w29
    w149 = ca.cos(phi_3 + w144)
    w150 = w149*w29
    w151 = ca.cos(phi_4 + w144)
    w152 = w151*w29
    w153 = ca.cos(phi_5 + w144)
    w154 = w153*w29
    w155 = ca.cos(phi_6 + w144)
    w156 = w155*w29
    w157 = ca.cos(phi_7 + w70)
    w158 = w157*w72
    w159 = phi_6_dot*w83
    w160 = w139*w87
    w161 = phi_6_dot*w160 + theta_tug_dot*w160 + w111*w133 + w125*w135 + w129*w159 + w129*w84 + w131*w159 + w131*w99 + w133*w159 + w135*w159 + w137*w141 + w137*w159 + w143 + w159 - w18*w85 + w19*w90 + w55*w86 + w56*w89
    w162 = -phi_8
    w163 = ca.cos(phi_1 + w162)
    w164 = w163*w29
    w165 = ca.cos(phi_2 + w162)
    w166 = w165*w29
    w167 = ca.cos(phi_3 + w162)
    w168 = w167*w29
    w169 = ca.cos(phi_4 + w162)
    w170 = w169*w29
    w171 = ca.cos(phi_5 + w162)
    w172 = w171*w29
    w173 = ca.cos(phi_6 + w162)
    w174 = w173*w29
    w175 = ca.cos(phi_7 + w162)
    w176 = w175*w29
    w177 = ca.cos(phi_8 + w70)
    w178 = w177*w72
    w179 = phi_7_dot*w83
    w180 = w157*w87
    w181 = phi_7_dot*w180 + theta_tug_dot*w180 + w111*w149 + w125*w151 + w141*w153 + w145*w179 + w145*w84 + w147*w179 + w147*w99 + w149*w179 + w151*w179 + w153*w179 + w155*w159 + w155*w179 + w161 + w179 - w20*w85 + w21*w90 + w57*w86 + w58*w89
    w182 = -phi_9
    w183 = ca.cos(phi_1 + w182)
    w184 = w183*w29
    w185 = ca.cos(phi_2 + w182)
    w186 = w185*w29
    w187 = ca.cos(phi_3 + w182)
    w188 = w187*w29
    w189 = ca.cos(phi_4 + w182)
    w190 = w189*w29
    w191 = ca.cos(phi_5 + w182)
    w192 = w191*w29
    w193 = ca.cos(phi_6 + w182)
    w194 = w193*w29
    w195 = ca.cos(phi_7 + w182)
    w196 = w195*w29
    w197 = ca.cos(phi_8 + w182)
    w198 = w197*w29
    w199 = ca.cos(phi_9 + w70)
    w200 = w199*w72
    w201 = phi_8_dot*w83
    w202 = w177*w87
    w203 = phi_8_dot*w202 + theta_tug_dot*w202 + w111*w167 + w125*w169 + w141*w171 + w159*w173 + w163*w201 + w163*w84 + w165*w201 + w165*w99 + w167*w201 + w169*w201 + w171*w201 + w173*w201 + w175*w179 + w175*w201 + w181 + w201 - w22*w85 + w23*w90 + w59*w86 + w60*w89
    w204 = ca.cos(phi_1 - phi_10)
    w205 = ca.cos(phi_10 + w78)
    w206 = ca.cos(phi_10 + w92)
    w207 = ca.cos(phi_10 + w102)
    w208 = ca.cos(phi_10 + w114)
    w209 = ca.cos(phi_10 + w128)
    w210 = ca.cos(phi_10 + w144)
    w211 = ca.cos(phi_10 + w162)
    w212 = ca.cos(phi_10 + w182)
    w213 = phi_1_dot*w204
    w214 = phi_2_dot*w205
    w215 = phi_3_dot*w206
    w216 = phi_4_dot*w207
    w217 = phi_5_dot*w208
    w218 = phi_6_dot*w209
    w219 = phi_7_dot*w210
    w220 = phi_8_dot*w211
    w221 = phi_9_dot*w212
    w222 = a_root*ca.cos(phi_10 + w70)
    w223 = phi_10_dot*w222
    w224 = theta_tug_dot*w222
    w225 = phi_10_dot*x_tug
    w226 = w225*w43
    w227 = phi_10_dot*y_tug
    w228 = w2*w227
    w229 = phi_9_dot*w83
    w230 = w199*w87
    w231 = phi_9_dot*w230 + theta_tug_dot*w230 + w111*w187 + w125*w189 + w141*w191 + w159*w193 + w179*w195 + w183*w229 + w183*w84 + w185*w229 + w185*w99 + w187*w229 + w189*w229 + w191*w229 + w193*w229 + w195*w229 + w197*w201 + w197*w229 + w203 + w229 - w24*w85 + w25*w90 + w61*w86 + w62*w89
    w232 = phi_10_dot*w83
    w233 = d_throat*phi_10_dot
    w234 = w233*w5
    w235 = d_throat*w5
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w11*w34 - w11*w9 - w13*w35 - w13*w9 - w15*w36 - w15*w9 - w17*w37 - w17*w9 - w19*w38 - w19*w9 - w2*w31 - w2*w6 - w21*w39 - w21*w9 - w23*w40 - w23*w9 - w25*w41 - w25*w9 - w26*w27 - w3*w4 - w33*w8 - w8*w9,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w1*w42 + w26*w63 + w26*y_tug_dot + w31*w43 + w33*w46 + w34*w48 + w35*w50 + w36*w52 + w37*w54 + w38*w56 + w39*w58 + w4*w44 + w40*w60 + w41*w62 + w43*w6 + w46*w9 + w48*w9 + w50*w9 + w52*w9 + w54*w9 + w56*w9 + w58*w9 + w60*w9 + w62*w9,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_10_dot + J_tug*theta_tug_dot + m_debris*((d_throat)**2*phi_10_dot + d_throat*w224 + l_probe*w233/5 + w111*w206 + w125*w207 + w141*w208 + w159*w209 + w179*w210 - w2*w85 + w201*w211 + w204*w232 + w204*w234 + w204*w84 + w205*w232 + w205*w234 + w205*w99 + w206*w232 + w206*w234 + w207*w232 + w207*w234 + w208*w232 + w208*w234 + w209*w232 + w209*w234 + w210*w232 + w210*w234 + w211*w232 + w211*w234 + w212*w229 + w212*w232 + w212*w234 + w213*w235 + w214*w235 + w215*w235 + w216*w235 + w217*w235 + w218*w235 + w219*w235 + w220*w235 + w221*w235 + w222*w233 + w223*w5 + w224*w5 + w225*w44 + w226*w5 + w227*w3 + w228*w5 + w231 + w232 - w3*x_tug_dot + w43*w86 + w44*y_tug_dot) + m_tug*w65 + phi_10_dot*w64 + phi_1_dot*w64 + phi_2_dot*w64 + phi_3_dot*w64 + phi_4_dot*w64 + phi_5_dot*w64 + phi_6_dot*w64 + phi_7_dot*w64 + phi_8_dot*w64 + phi_9_dot*w64 + w77*(phi_1_dot*w66 + phi_1_dot*w73 + theta_tug_dot*w73 + w45*w69 + w46*w74 - w68*w7 + w75*w8 + w76) + w77*(phi_1_dot*w80 + phi_2_dot*w66 + phi_2_dot*w80 + phi_2_dot*w82 + theta_tug_dot*w82 - w10*w68 + w11*w75 + w47*w69 + w48*w74 + w91) + w77*(phi_1_dot*w94 + phi_2_dot*w96 + phi_3_dot*w66 + phi_3_dot*w94 + phi_3_dot*w96 + phi_3_dot*w98 + theta_tug_dot*w98 + w101 - w12*w68 + w13*w75 + w49*w69 + w50*w74) + w77*(phi_1_dot*w104 + phi_2_dot*w106 + phi_3_dot*w108 + phi_4_dot*w104 + phi_4_dot*w106 + phi_4_dot*w108 + phi_4_dot*w110 + phi_4_dot*w66 + theta_tug_dot*w110 + w113 - w14*w68 + w15*w75 + w51*w69 + w52*w74) + w77*(phi_1_dot*w116 + phi_2_dot*w118 + phi_3_dot*w120 + phi_4_dot*w122 + phi_5_dot*w116 + phi_5_dot*w118 + phi_5_dot*w120 + phi_5_dot*w122 + phi_5_dot*w124 + phi_5_dot*w66 + theta_tug_dot*w124 + w127 - w16*w68 + w17*w75 + w53*w69 + w54*w74) + w77*(phi_1_dot*w130 + phi_2_dot*w132 + phi_3_dot*w134 + phi_4_dot*w136 + phi_5_dot*w138 + phi_6_dot*w130 + phi_6_dot*w132 + phi_6_dot*w134 + phi_6_dot*w136 + phi_6_dot*w138 + phi_6_dot*w140 + phi_6_dot*w66 + theta_tug_dot*w140 + w143 - w18*w68 + w19*w75 + w55*w69 + w56*w74) + w77*(phi_1_dot*w146 + phi_2_dot*w148 + phi_3_dot*w150 + phi_4_dot*w152 + phi_5_dot*w154 + phi_6_dot*w156 + phi_7_dot*w146 + phi_7_dot*w148 + phi_7_dot*w150 + phi_7_dot*w152 + phi_7_dot*w154 + phi_7_dot*w156 + phi_7_dot*w158 + phi_7_dot*w66 + theta_tug_dot*w158 + w161 - w20*w68 + w21*w75 + w57*w69 + w58*w74) + w77*(phi_1_dot*w164 + phi_2_dot*w166 + phi_3_dot*w168 + phi_4_dot*w170 + phi_5_dot*w172 + phi_6_dot*w174 + phi_7_dot*w176 + phi_8_dot*w164 + phi_8_dot*w166 + phi_8_dot*w168 + phi_8_dot*w170 + phi_8_dot*w172 + phi_8_dot*w174 + phi_8_dot*w176 + phi_8_dot*w178 + phi_8_dot*w66 + theta_tug_dot*w178 + w181 - w22*w68 + w23*w75 + w59*w69 + w60*w74) + w77*(phi_1_dot*w184 + phi_2_dot*w186 + phi_3_dot*w188 + phi_4_dot*w190 + phi_5_dot*w192 + phi_6_dot*w194 + phi_7_dot*w196 + phi_8_dot*w198 + phi_9_dot*w184 + phi_9_dot*w186 + phi_9_dot*w188 + phi_9_dot*w190 + phi_9_dot*w192 + phi_9_dot*w194 + phi_9_dot*w196 + phi_9_dot*w198 + phi_9_dot*w200 + phi_9_dot*w66 + theta_tug_dot*w200 + w203 - w24*w68 + w25*w75 + w61*w69 + w62*w74) + w77*(phi_10_dot*w66 - w2*w68 + w204*w30 + w205*w30 + w206*w30 + w207*w30 + w208*w30 + w209*w30 + w210*w30 + w211*w30 + w212*w30 + w213*w29 + w214*w29 + w215*w29 + w216*w29 + w217*w29 + w218*w29 + w219*w29 + w220*w29 + w221*w29 + w223*w67 + w224*w67 + w226*w67 + w228*w67 + w231 + w43*w69),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*m_debris
    w5 = ca.cos(phi_10)
    w6 = d_throat*m_debris
    w7 = ca.cos(phi_1)
    w8 = l_probe/10
    w9 = m_debris*w8
    w10 = ca.cos(phi_2)
    w11 = ca.cos(phi_3)
    w12 = ca.cos(phi_4)
    w13 = ca.cos(phi_5)
    w14 = ca.cos(phi_6)
    w15 = ca.cos(phi_7)
    w16 = ca.cos(phi_8)
    w17 = ca.cos(phi_9)
    w18 = a_root*w0
    w19 = (l_probe)**2
    w20 = mu*w19
    w21 = 19*w20/200
    w22 = w20/200
    w23 = 17*w20/200
    w24 = 3*w20/40
    w25 = 13*w20/200
    w26 = 11*w20/200
    w27 = 9*w20/200
    w28 = 7*w20/200
    w29 = w20/40
    w30 = 3*w20/200
    w31 = ca.sin(theta_tug)
    w32 = ca.sin(phi_10)
    w33 = ca.sin(phi_1)
    w34 = ca.sin(phi_2)
    w35 = ca.sin(phi_3)
    w36 = ca.sin(phi_4)
    w37 = ca.sin(phi_5)
    w38 = ca.sin(phi_6)
    w39 = ca.sin(phi_7)
    w40 = ca.sin(phi_8)
    w41 = ca.sin(phi_9)
    w42 = (x_tug)**2 + (y_tug)**2
    w43 = -theta_tug
    w44 = ca.cos(phi_1 + w43)
    w45 = a_root*w8
    w46 = w8*x_tug
    w47 = w8*y_tug
    w48 = 2*a_root
    w49 = (a_root)**2 + w3*w48*x_tug + w31*w48*y_tug + w42
    w50 = w0/10
    w51 = -phi_2
    w52 = ca.cos(phi_1 + w51)
    w53 = w19/100
    w54 = ca.cos(phi_2 + w43)
    w55 = l_probe/5
    w56 = a_root*w55
    w57 = w55*x_tug
    w58 = w55*y_tug
    w59 = w33*w58 + w44*w56 + w49 + w57*w7
    w60 = -phi_3
    w61 = ca.cos(phi_1 + w60)
    w62 = ca.cos(phi_2 + w60)
    w63 = ca.cos(phi_3 + w43)
    w64 = w19/50
    w65 = w10*w57 + w34*w58 + w52*w64 + w54*w56 + w59
    w66 = -phi_4
    w67 = ca.cos(phi_1 + w66)
    w68 = ca.cos(phi_2 + w66)
    w69 = ca.cos(phi_3 + w66)
    w70 = ca.cos(phi_4 + w43)
    w71 = w11*w57 + w35*w58 + w56*w63 + w61*w64 + w62*w64 + w65
    w72 = -phi_5
    w73 = ca.cos(phi_1 + w72)
    w74 = ca.cos(phi_2 + w72)
    w75 = ca.cos(phi_3 + w72)
    w76 = ca.cos(phi_4 + w72)
    w77 = ca.cos(phi_5 + w43)
    w78 = w12*w57 + w36*w58 + w56*w70 + w64*w67 + w64*w68 + w64*w69 + w71
    w79 = -phi_6
    w80 = ca.cos(phi_1 + w79)
    w81 = ca.cos(phi_2 + w79)
    w82 = ca.cos(phi_3 + w79)
    w83 = ca.cos(phi_4 + w79)
    w84 = ca.cos(phi_5 + w79)
    w85 = ca.cos(phi_6 + w43)
    w86 = w13*w57 + w37*w58 + w56*w77 + w64*w73 + w64*w74 + w64*w75 + w64*w76 + w78
    w87 = -phi_7
    w88 = ca.cos(phi_1 + w87)
    w89 = ca.cos(phi_2 + w87)
    w90 = ca.cos(phi_3 + w87)
    w91 = ca.cos(phi_4 + w87)
    w92 = ca.cos(phi_5 + w87)
    w93 = ca.cos(phi_6 + w87)
    w94 = ca.cos(phi_7 + w43)
    w95 = w14*w57 + w38*w58 + w56*w85 + w64*w80 + w64*w81 + w64*w82 + w64*w83 + w64*w84 + w86
    w96 = -phi_8
    w97 = ca.cos(phi_1 + w96)
    w98 = ca.cos(phi_2 + w96)
    w99 = ca.cos(phi_3 + w96)
    w100 = ca.cos(phi_4 + w96)
    w101 = ca.cos(phi_5 + w96)
    w102 = ca.cos(phi_6 + w96)
    w103 = ca.cos(phi_7 + w96)
    w104 = ca.cos(phi_8 + w43)
    w105 = w15*w57 + w39*w58 + w56*w94 + w64*w88 + w64*w89 + w64*w90 + w64*w91 + w64*w92 + w64*w93 + w95
    w106 = -phi_9
    w107 = ca.cos(phi_1 + w106)
    w108 = ca.cos(phi_2 + w106)
    w109 = ca.cos(phi_3 + w106)
    w110 = ca.cos(phi_4 + w106)
    w111 = ca.cos(phi_5 + w106)
    w112 = ca.cos(phi_6 + w106)
    w113 = ca.cos(phi_7 + w106)
    w114 = ca.cos(phi_8 + w106)
    w115 = ca.cos(phi_9 + w43)
    w116 = w100*w64 + w101*w64 + w102*w64 + w103*w64 + w104*w56 + w105 + w16*w57 + w40*w58 + w64*w97 + w64*w98 + w64*w99
    w117 = ca.cos(phi_1 - phi_10)
    w118 = ca.cos(phi_10 + w51)
    w119 = ca.cos(phi_10 + w60)
    w120 = ca.cos(phi_10 + w66)
    w121 = ca.cos(phi_10 + w72)
    w122 = ca.cos(phi_10 + w79)
    w123 = ca.cos(phi_10 + w87)
    w124 = ca.cos(phi_10 + w96)
    w125 = ca.cos(phi_10 + w106)
    w126 = ca.cos(phi_10 + w43)
    w127 = w5*x_tug
    w128 = w32*y_tug
    w129 = w107*w64 + w108*w64 + w109*w64 + w110*w64 + w111*w64 + w112*w64 + w113*w64 + w114*w64 + w115*w56 + w116 + w17*w57 + w41*w58
    w130 = d_throat*w55
    w131 = 2*d_throat
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + w0*x_tug + w10*w23 + w10*w9 + w11*w24 + w11*w9 + w12*w25 + w12*w9 + w13*w26 + w13*w9 + w14*w27 + w14*w9 + w15*w28 + w15*w9 + w16*w29 + w16*w9 + w17*w30 + w17*w9 + w18*w3 + w21*w7 + w22*w5 + w3*w4 + w5*w6 + w5*w9 + w7*w9),
        w2*(m_debris*y_tug + m_tug*y_tug + w0*y_tug + w18*w31 + w21*w33 + w22*w32 + w23*w34 + w24*w35 + w25*w36 + w26*w37 + w27*w38 + w28*w39 + w29*w40 + w30*w41 + w31*w4 + w32*w6 + w32*w9 + w33*w9 + w34*w9 + w35*w9 + w36*w9 + w37*w9 + w38*w9 + w39*w9 + w40*w9 + w41*w9),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/1200 + m_debris*((d_throat)**2 + d_throat*w126*w48 + w117*w130 + w117*w64 + w118*w130 + w118*w64 + w119*w130 + w119*w64 + w120*w130 + w120*w64 + w121*w130 + w121*w64 + w122*w130 + w122*w64 + w123*w130 + w123*w64 + w124*w130 + w124*w64 + w125*w130 + w125*w64 + w126*w56 + w127*w131 + w127*w55 + w128*w131 + w128*w55 + w129 + w130 + w19/10) + m_tug*w42 + w50*(w19/400 + w33*w47 + w44*w45 + w46*w7 + w49) + w50*(w10*w46 + w19/80 + w34*w47 + w45*w54 + w52*w53 + w59) + w50*(w11*w46 + 9*w19/400 + w35*w47 + w45*w63 + w53*w61 + w53*w62 + w65) + w50*(w12*w46 + 13*w19/400 + w36*w47 + w45*w70 + w53*w67 + w53*w68 + w53*w69 + w71) + w50*(w13*w46 + 17*w19/400 + w37*w47 + w45*w77 + w53*w73 + w53*w74 + w53*w75 + w53*w76 + w78) + w50*(w14*w46 + 21*w19/400 + w38*w47 + w45*w85 + w53*w80 + w53*w81 + w53*w82 + w53*w83 + w53*w84 + w86) + w50*(w15*w46 + w19/16 + w39*w47 + w45*w94 + w53*w88 + w53*w89 + w53*w90 + w53*w91 + w53*w92 + w53*w93 + w95) + w50*(w100*w53 + w101*w53 + w102*w53 + w103*w53 + w104*w45 + w105 + w16*w46 + 29*w19/400 + w40*w47 + w53*w97 + w53*w98 + w53*w99) + w50*(w107*w53 + w108*w53 + w109*w53 + w110*w53 + w111*w53 + w112*w53 + w113*w53 + w114*w53 + w115*w45 + w116 + w17*w46 + 33*w19/400 + w41*w47) + w50*(w117*w53 + w118*w53 + w119*w53 + w120*w53 + w121*w53 + w122*w53 + w123*w53 + w124*w53 + w125*w53 + w126*w45 + w127*w8 + w128*w8 + w129 + 37*w19/400),
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 13)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 13)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot = ca.vertsplit(qd)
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
