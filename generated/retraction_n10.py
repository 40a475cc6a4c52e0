# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 10 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 8dfb9c916ac5b376010018310578c87d433c692da300706ac4d41298c23dd656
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
INPUTS_SHA256 = '8dfb9c916ac5b376010018310578c87d433c692da300706ac4d41298c23dd656'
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
    w0 = m_debris + m_tug + l_probe*mu
    w1 = a_root*m_debris + a_root*l_probe*mu
    w2 = -w1*ca.sin(theta_tug)
    w3 = (1/10)*l_probe*m_debris
    w4 = l_probe**2
    w5 = w3 + (19/200)*mu*w4
    w6 = -w5*ca.sin(phi_1)
    w7 = w3 + (17/200)*mu*w4
    w8 = -w7*ca.sin(phi_2)
    w9 = w3 + (3/40)*mu*w4
    w10 = -w9*ca.sin(phi_3)
    w11 = w3 + (13/200)*mu*w4
    w12 = -w11*ca.sin(phi_4)
    w13 = w3 + (11/200)*mu*w4
    w14 = -w13*ca.sin(phi_5)
    w15 = w3 + (9/200)*mu*w4
    w16 = -w15*ca.sin(phi_6)
    w17 = w3 + (7/200)*mu*w4
    w18 = -w17*ca.sin(phi_7)
    w19 = w3 + (1/40)*mu*w4
    w20 = -w19*ca.sin(phi_8)
    w21 = w3 + (3/200)*mu*w4
    w22 = -w21*ca.sin(phi_9)
    w23 = d_throat*m_debris + w3 + (1/200)*mu*w4
    w24 = -w23*ca.sin(phi_10)
    w25 = w1*ca.cos(theta_tug)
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
    w36 = a_root**2
    w37 = (1/10)*a_root*l_probe*m_debris
    w38 = -theta_tug
    w39 = (w37 + (19/200)*a_root*mu*w4)*ca.cos(phi_1 + w38)
    w40 = (w37 + (17/200)*a_root*mu*w4)*ca.cos(phi_2 + w38)
    w41 = (w37 + (3/40)*a_root*mu*w4)*ca.cos(phi_3 + w38)
    w42 = (w37 + (13/200)*a_root*mu*w4)*ca.cos(phi_4 + w38)
    w43 = (w37 + (11/200)*a_root*mu*w4)*ca.cos(phi_5 + w38)
    w44 = (w37 + (9/200)*a_root*mu*w4)*ca.cos(phi_6 + w38)
    w45 = (w37 + (7/200)*a_root*mu*w4)*ca.cos(phi_7 + w38)
    w46 = (w37 + (1/40)*a_root*mu*w4)*ca.cos(phi_8 + w38)
    w47 = (w37 + (3/200)*a_root*mu*w4)*ca.cos(phi_9 + w38)
    w48 = (a_root*d_throat*m_debris + w37 + (1/200)*a_root*mu*w4)*ca.cos(phi_10 + w38)
    w49 = (1/100)*m_debris*w4
    w50 = l_probe**3
    w51 = -phi_2
    w52 = (w49 + (17/2000)*mu*w50)*ca.cos(phi_1 + w51)
    w53 = w49 + (3/400)*mu*w50
    w54 = -phi_3
    w55 = w53*ca.cos(phi_1 + w54)
    w56 = w49 + (13/2000)*mu*w50
    w57 = -phi_4
    w58 = w56*ca.cos(phi_1 + w57)
    w59 = w49 + (11/2000)*mu*w50
    w60 = -phi_5
    w61 = w59*ca.cos(phi_1 + w60)
    w62 = w49 + (9/2000)*mu*w50
    w63 = -phi_6
    w64 = w62*ca.cos(phi_1 + w63)
    w65 = w49 + (7/2000)*mu*w50
    w66 = -phi_7
    w67 = w65*ca.cos(phi_1 + w66)
    w68 = w49 + (1/400)*mu*w50
    w69 = -phi_8
    w70 = w68*ca.cos(phi_1 + w69)
    w71 = w49 + (3/2000)*mu*w50
    w72 = -phi_9
    w73 = w71*ca.cos(phi_1 + w72)
    w74 = w49 + (1/2000)*mu*w50 + (1/10)*d_throat*l_probe*m_debris
    w75 = w74*ca.cos(phi_1 - phi_10)
    w76 = w53*ca.cos(phi_2 + w54)
    w77 = w56*ca.cos(phi_2 + w57)
    w78 = w59*ca.cos(phi_2 + w60)
    w79 = w62*ca.cos(phi_2 + w63)
    w80 = w65*ca.cos(phi_2 + w66)
    w81 = w68*ca.cos(phi_2 + w69)
    w82 = w71*ca.cos(phi_2 + w72)
    w83 = w74*ca.cos(phi_10 + w51)
    w84 = w56*ca.cos(phi_3 + w57)
    w85 = w59*ca.cos(phi_3 + w60)
    w86 = w62*ca.cos(phi_3 + w63)
    w87 = w65*ca.cos(phi_3 + w66)
    w88 = w68*ca.cos(phi_3 + w69)
    w89 = w71*ca.cos(phi_3 + w72)
    w90 = w74*ca.cos(phi_10 + w54)
    w91 = w59*ca.cos(phi_4 + w60)
    w92 = w62*ca.cos(phi_4 + w63)
    w93 = w65*ca.cos(phi_4 + w66)
    w94 = w68*ca.cos(phi_4 + w69)
    w95 = w71*ca.cos(phi_4 + w72)
    w96 = w74*ca.cos(phi_10 + w57)
    w97 = w62*ca.cos(phi_5 + w63)
    w98 = w65*ca.cos(phi_5 + w66)
    w99 = w68*ca.cos(phi_5 + w69)
    w100 = w71*ca.cos(phi_5 + w72)
    w101 = w74*ca.cos(phi_10 + w60)
    w102 = w65*ca.cos(phi_6 + w66)
    w103 = w68*ca.cos(phi_6 + w69)
    w104 = w71*ca.cos(phi_6 + w72)
    w105 = w74*ca.cos(phi_10 + w63)
    w106 = w68*ca.cos(phi_7 + w69)
    w107 = w71*ca.cos(phi_7 + w72)
    w108 = w74*ca.cos(phi_10 + w66)
    w109 = w71*ca.cos(phi_8 + w72)
    w110 = w74*ca.cos(phi_10 + w69)
    w111 = w74*ca.cos(phi_10 + w72)
    out_M = ca.SX(ca.Sparsity.triplet(13, 13, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12]), ca.vertcat(
        w0,
        w2,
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
        w0,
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
        w2,
        w25,
        J_tug + m_debris*w36 + l_probe*mu*w36,
        w39,
        w40,
        w41,
        w42,
        w43,
        w44,
        w45,
        w46,
        w47,
        w48,
        w6,
        w26,
        w39,
        w49 + (7/750)*mu*w50,
        w52,
        w55,
        w58,
        w61,
        w64,
        w67,
        w70,
        w73,
        w75,
        w8,
        w27,
        w40,
        w52,
        w49 + (1/120)*mu*w50,
        w76,
        w77,
        w78,
        w79,
        w80,
        w81,
        w82,
        w83,
        w10,
        w28,
        w41,
        w55,
        w76,
        w49 + (11/1500)*mu*w50,
        w84,
        w85,
        w86,
        w87,
        w88,
        w89,
        w90,
        w12,
        w29,
        w42,
        w58,
        w77,
        w84,
        w49 + (19/3000)*mu*w50,
        w91,
        w92,
        w93,
        w94,
        w95,
        w96,
        w14,
        w30,
        w43,
        w61,
        w78,
        w85,
        w91,
        w49 + (2/375)*mu*w50,
        w97,
        w98,
        w99,
        w100,
        w101,
        w16,
        w31,
        w44,
        w64,
        w79,
        w86,
        w92,
        w97,
        w49 + (13/3000)*mu*w50,
        w102,
        w103,
        w104,
        w105,
        w18,
        w32,
        w45,
        w67,
        w80,
        w87,
        w93,
        w98,
        w102,
        w49 + (1/300)*mu*w50,
        w106,
        w107,
        w108,
        w20,
        w33,
        w46,
        w70,
        w81,
        w88,
        w94,
        w99,
        w103,
        w106,
        w49 + (7/3000)*mu*w50,
        w109,
        w110,
        w22,
        w34,
        w47,
        w73,
        w82,
        w89,
        w95,
        w100,
        w104,
        w107,
        w109,
        w49 + (1/750)*mu*w50,
        w111,
        w24,
        w35,
        w48,
        w75,
        w83,
        w90,
        w96,
        w101,
        w105,
        w108,
        w110,
        w111,
        J_debris + m_debris*(d_throat**2) + w49 + (1/3000)*mu*w50 + (1/5)*d_throat*l_probe*m_debris,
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
    w0 = theta_tug_dot**2
    w1 = l_probe**2
    w2 = phi_1_dot**2
    w3 = phi_2_dot**2
    w4 = phi_4_dot**2
    w5 = phi_5_dot**2
    w6 = phi_6_dot**2
    w7 = phi_7_dot**2
    w8 = phi_3_dot**2
    w9 = phi_9_dot**2
    w10 = phi_8_dot**2
    w11 = phi_10_dot**2
    w12 = -theta_tug
    w13 = phi_1 + w12
    w14 = ca.sin(w13)
    w15 = ca.sin(phi_2 + w12)
    w16 = ca.sin(phi_4 + w12)
    w17 = ca.sin(phi_5 + w12)
    w18 = ca.sin(phi_6 + w12)
    w19 = ca.sin(phi_7 + w12)
    w20 = ca.sin(phi_3 + w12)
    w21 = ca.sin(phi_9 + w12)
    w22 = ca.sin(phi_8 + w12)
    w23 = ca.sin(phi_10 + w12)
    w24 = 1/l_probe
    w25 = phi_1_dot - theta_tug_dot
    w26 = l_probe**3
    w27 = -phi_2
    w28 = ca.sin(phi_1 + w27)
    w29 = (1/100)*m_debris*w1*w8 + (3/400)*mu*w26*w8
    w30 = -phi_3
    w31 = ca.sin(phi_1 + w30)
    w32 = (1/100)*m_debris*w1*w4 + (13/2000)*mu*w26*w4
    w33 = -phi_4
    w34 = ca.sin(phi_1 + w33)
    w35 = (1/100)*m_debris*w1*w5 + (11/2000)*mu*w26*w5
    w36 = -phi_5
    w37 = ca.sin(phi_1 + w36)
    w38 = (1/100)*m_debris*w1*w6 + (9/2000)*mu*w26*w6
    w39 = -phi_6
    w40 = ca.sin(phi_1 + w39)
    w41 = (1/100)*m_debris*w1*w7 + (7/2000)*mu*w26*w7
    w42 = -phi_7
    w43 = ca.sin(phi_1 + w42)
    w44 = (1/100)*m_debris*w1*w10 + (1/400)*mu*w26*w10
    w45 = -phi_8
    w46 = ca.sin(phi_1 + w45)
    w47 = (1/100)*m_debris*w1*w9 + (3/2000)*mu*w26*w9
    w48 = -phi_9
    w49 = ca.sin(phi_1 + w48)
    w50 = (1/10)*a_root*l_probe*m_debris*w0
    w51 = (1/100)*m_debris*w1*w11 + (1/2000)*mu*w26*w11 + (1/10)*d_throat*l_probe*m_debris*w11
    w52 = ca.sin(phi_1 - phi_10)
    w53 = phi_2_dot - phi_1_dot
    w54 = phi_2 - phi_1
    w55 = ca.sin(phi_10 + w27)
    w56 = -(1/100)*m_debris*w1*w2
    w57 = ca.sin(phi_2 + w30)
    w58 = ca.sin(phi_2 + w33)
    w59 = ca.sin(phi_2 + w36)
    w60 = ca.sin(phi_2 + w39)
    w61 = ca.sin(phi_2 + w42)
    w62 = ca.sin(phi_2 + w45)
    w63 = ca.sin(phi_2 + w48)
    w64 = phi_3_dot - phi_2_dot
    w65 = phi_3 + w27
    w66 = ca.sin(phi_10 + w30)
    w67 = -(1/100)*m_debris*w1*w3
    w68 = ca.sin(phi_3 + w33)
    w69 = ca.sin(phi_3 + w36)
    w70 = ca.sin(phi_3 + w39)
    w71 = ca.sin(phi_3 + w42)
    w72 = ca.sin(phi_3 + w45)
    w73 = ca.sin(phi_3 + w48)
    w74 = phi_4_dot - phi_3_dot
    w75 = phi_4 + w30
    w76 = ca.sin(phi_10 + w33)
    w77 = -(1/100)*m_debris*w1*w8
    w78 = ca.sin(phi_4 + w36)
    w79 = ca.sin(phi_4 + w39)
    w80 = ca.sin(phi_4 + w42)
    w81 = ca.sin(phi_4 + w45)
    w82 = ca.sin(phi_4 + w48)
    w83 = phi_5_dot - phi_4_dot
    w84 = phi_5 + w33
    w85 = ca.sin(phi_10 + w36)
    w86 = -(1/100)*m_debris*w1*w4
    w87 = ca.sin(phi_5 + w39)
    w88 = ca.sin(phi_5 + w42)
    w89 = ca.sin(phi_5 + w45)
    w90 = ca.sin(phi_5 + w48)
    w91 = phi_6_dot - phi_5_dot
    w92 = phi_6 + w36
    w93 = ca.sin(phi_10 + w39)
    w94 = -(1/100)*m_debris*w1*w5
    w95 = ca.sin(phi_6 + w42)
    w96 = ca.sin(phi_6 + w45)
    w97 = ca.sin(phi_6 + w48)
    w98 = phi_7_dot - phi_6_dot
    w99 = phi_7 + w39
    w100 = ca.sin(phi_10 + w42)
    w101 = -(1/100)*m_debris*w1*w6
    w102 = ca.sin(phi_7 + w45)
    w103 = ca.sin(phi_7 + w48)
    w104 = phi_8_dot - phi_7_dot
    w105 = phi_8 + w42
    w106 = ca.sin(phi_10 + w45)
    w107 = -(1/100)*m_debris*w1*w7
    w108 = ca.sin(phi_8 + w48)
    w109 = phi_9_dot - phi_8_dot
    w110 = phi_9 + w45
    w111 = phi_10 + w48
    w112 = ca.sin(w111)
    w113 = -(1/100)*m_debris*w1*w10
    w114 = phi_10_dot - phi_9_dot
    out_F = ca.SX(ca.Sparsity.triplet(13, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -(-a_root*m_debris*w0 - a_root*l_probe*mu*w0)*ca.cos(theta_tug) - (-(19/200)*mu*w1*w2 - (1/10)*l_probe*m_debris*w2)*ca.cos(phi_1) - (-(17/200)*mu*w1*w3 - (1/10)*l_probe*m_debris*w3)*ca.cos(phi_2) - (-(13/200)*mu*w1*w4 - (1/10)*l_probe*m_debris*w4)*ca.cos(phi_4) - (-(11/200)*mu*w1*w5 - (1/10)*l_probe*m_debris*w5)*ca.cos(phi_5) - (-(9/200)*mu*w1*w6 - (1/10)*l_probe*m_debris*w6)*ca.cos(phi_6) - (-(7/200)*mu*w1*w7 - (1/10)*l_probe*m_debris*w7)*ca.cos(phi_7) - (-(3/40)*mu*w1*w8 - (1/10)*l_probe*m_debris*w8)*ca.cos(phi_3) - (-(3/200)*mu*w1*w9 - (1/10)*l_probe*m_debris*w9)*ca.cos(phi_9) - (-(1/10)*l_probe*m_debris*w10 - (1/40)*mu*w1*w10)*ca.cos(phi_8) - (-d_throat*m_debris*w11 - (1/10)*l_probe*m_debris*w11 - (1/200)*mu*w1*w11)*ca.cos(phi_10),
        (a_root*m_debris*w0 + a_root*l_probe*mu*w0)*ca.sin(theta_tug) + ((1/10)*l_probe*m_debris*w2 + (19/200)*mu*w1*w2)*ca.sin(phi_1) + ((1/10)*l_probe*m_debris*w3 + (17/200)*mu*w1*w3)*ca.sin(phi_2) + ((1/10)*l_probe*m_debris*w8 + (3/40)*mu*w1*w8)*ca.sin(phi_3) + ((1/10)*l_probe*m_debris*w4 + (13/200)*mu*w1*w4)*ca.sin(phi_4) + ((1/10)*l_probe*m_debris*w5 + (11/200)*mu*w1*w5)*ca.sin(phi_5) + ((1/10)*l_probe*m_debris*w6 + (9/200)*mu*w1*w6)*ca.sin(phi_6) + ((1/10)*l_probe*m_debris*w7 + (7/200)*mu*w1*w7)*ca.sin(phi_7) + ((1/10)*l_probe*m_debris*w10 + (1/40)*mu*w1*w10)*ca.sin(phi_8) + ((1/10)*l_probe*m_debris*w9 + (3/200)*mu*w1*w9)*ca.sin(phi_9) + (d_throat*m_debris*w11 + (1/10)*l_probe*m_debris*w11 + (1/200)*mu*w1*w11)*ca.sin(phi_10),
        -(-(19/200)*a_root*mu*w1*w2 - (1/10)*a_root*l_probe*m_debris*w2)*w14 - (-(17/200)*a_root*mu*w1*w3 - (1/10)*a_root*l_probe*m_debris*w3)*w15 - (-(13/200)*a_root*mu*w1*w4 - (1/10)*a_root*l_probe*m_debris*w4)*w16 - (-(11/200)*a_root*mu*w1*w5 - (1/10)*a_root*l_probe*m_debris*w5)*w17 - (-(9/200)*a_root*mu*w1*w6 - (1/10)*a_root*l_probe*m_debris*w6)*w18 - (-(7/200)*a_root*mu*w1*w7 - (1/10)*a_root*l_probe*m_debris*w7)*w19 - (-(3/40)*a_root*mu*w1*w8 - (1/10)*a_root*l_probe*m_debris*w8)*w20 - (-(3/200)*a_root*mu*w1*w9 - (1/10)*a_root*l_probe*m_debris*w9)*w21 - (-(1/10)*a_root*l_probe*m_debris*w10 - (1/40)*a_root*mu*w1*w10)*w22 - (-a_root*d_throat*m_debris*w11 - (1/10)*a_root*l_probe*m_debris*w11 - (1/200)*a_root*mu*w1*w11)*w23 + 10*D_bend*w24*w25 + 10*EJ*w24*w13,
        -((1/100)*m_debris*w1*w3 + (17/2000)*mu*w26*w3)*w28 - w29*w31 - w32*w34 - w35*w37 - w38*w40 - w41*w43 - w44*w46 - w47*w49 - (w50 + (19/200)*a_root*mu*w1*w0)*w14 - w51*w52 - 10*D_bend*w24*w25 - 10*EJ*w24*w13 + 10*D_bend*w24*w53 + 10*EJ*w24*w54,
        w51*w55 - (-(17/2000)*mu*w26*w2 + w56)*w28 - w29*w57 - w32*w58 - w35*w59 - w38*w60 - w41*w61 - w44*w62 - w47*w63 - (w50 + (17/200)*a_root*mu*w1*w0)*w15 - 10*D_bend*w24*w53 - 10*EJ*w24*w54 + 10*D_bend*w24*w64 + 10*EJ*w24*w65,
        w51*w66 - (-(3/400)*mu*w26*w2 + w56)*w31 - (-(3/400)*mu*w26*w3 + w67)*w57 - w32*w68 - w35*w69 - w38*w70 - w41*w71 - w44*w72 - w47*w73 - (w50 + (3/40)*a_root*mu*w1*w0)*w20 - 10*D_bend*w24*w64 - 10*EJ*w24*w65 + 10*D_bend*w24*w74 + 10*EJ*w24*w75,
        w51*w76 - (-(13/2000)*mu*w26*w2 + w56)*w34 - (-(13/2000)*mu*w26*w3 + w67)*w58 - (-(13/2000)*mu*w26*w8 + w77)*w68 - w35*w78 - w38*w79 - w41*w80 - w44*w81 - w47*w82 - (w50 + (13/200)*a_root*mu*w1*w0)*w16 - 10*D_bend*w24*w74 - 10*EJ*w24*w75 + 10*D_bend*w24*w83 + 10*EJ*w24*w84,
        w51*w85 - (-(11/2000)*mu*w26*w2 + w56)*w37 - (-(11/2000)*mu*w26*w3 + w67)*w59 - (-(11/2000)*mu*w26*w8 + w77)*w69 - (-(11/2000)*mu*w26*w4 + w86)*w78 - w38*w87 - w41*w88 - w44*w89 - w47*w90 - (w50 + (11/200)*a_root*mu*w1*w0)*w17 - 10*D_bend*w24*w83 - 10*EJ*w24*w84 + 10*D_bend*w24*w91 + 10*EJ*w24*w92,
        w51*w93 - (-(9/2000)*mu*w26*w2 + w56)*w40 - (-(9/2000)*mu*w26*w3 + w67)*w60 - (-(9/2000)*mu*w26*w8 + w77)*w70 - (-(9/2000)*mu*w26*w4 + w86)*w79 - (-(9/2000)*mu*w26*w5 + w94)*w87 - w41*w95 - w44*w96 - w47*w97 - (w50 + (9/200)*a_root*mu*w1*w0)*w18 - 10*D_bend*w24*w91 - 10*EJ*w24*w92 + 10*D_bend*w24*w98 + 10*EJ*w24*w99,
        w51*w100 - (-(7/2000)*mu*w26*w2 + w56)*w43 - (-(7/2000)*mu*w26*w3 + w67)*w61 - (-(7/2000)*mu*w26*w8 + w77)*w71 - (-(7/2000)*mu*w26*w4 + w86)*w80 - (-(7/2000)*mu*w26*w5 + w94)*w88 - (-(7/2000)*mu*w26*w6 + w101)*w95 - w44*w102 - w47*w103 - (w50 + (7/200)*a_root*mu*w1*w0)*w19 - 10*D_bend*w24*w98 - 10*EJ*w24*w99 + 10*D_bend*w24*w104 + 10*EJ*w24*w105,
        w51*w106 - (w56 - (1/400)*mu*w26*w2)*w46 - (w67 - (1/400)*mu*w26*w3)*w62 - (w77 - (1/400)*mu*w26*w8)*w72 - (w86 - (1/400)*mu*w26*w4)*w81 - (w94 - (1/400)*mu*w26*w5)*w89 - (w101 - (1/400)*mu*w26*w6)*w96 - (w107 - (1/400)*mu*w26*w7)*w102 - w47*w108 - (w50 + (1/40)*a_root*mu*w1*w0)*w22 - 10*D_bend*w24*w104 - 10*EJ*w24*w105 + 10*D_bend*w24*w109 + 10*EJ*w24*w110,
        w51*w112 - (-(3/2000)*mu*w26*w2 + w56)*w49 - (-(3/2000)*mu*w26*w3 + w67)*w63 - (-(3/2000)*mu*w26*w8 + w77)*w73 - (-(3/2000)*mu*w26*w4 + w86)*w82 - (-(3/2000)*mu*w26*w5 + w94)*w90 - (-(3/2000)*mu*w26*w6 + w101)*w97 - (-(3/2000)*mu*w26*w7 + w107)*w103 - (-(3/2000)*mu*w26*w10 + w113)*w108 - (w50 + (3/200)*a_root*mu*w1*w0)*w21 - 10*D_bend*w24*w109 - 10*EJ*w24*w110 + 10*D_bend*w24*w114 + 10*EJ*w24*w111,
        (w67 - (1/2000)*mu*w26*w3 - (1/10)*d_throat*l_probe*m_debris*w3)*w55 + (w77 - (1/2000)*mu*w26*w8 - (1/10)*d_throat*l_probe*m_debris*w8)*w66 + (w86 - (1/2000)*mu*w26*w4 - (1/10)*d_throat*l_probe*m_debris*w4)*w76 + (w94 - (1/2000)*mu*w26*w5 - (1/10)*d_throat*l_probe*m_debris*w5)*w85 + (w101 - (1/2000)*mu*w26*w6 - (1/10)*d_throat*l_probe*m_debris*w6)*w93 + (w107 - (1/2000)*mu*w26*w7 - (1/10)*d_throat*l_probe*m_debris*w7)*w100 + (w113 - (1/2000)*mu*w26*w10 - (1/10)*d_throat*l_probe*m_debris*w10)*w106 + (-(1/100)*m_debris*w1*w9 - (1/2000)*mu*w26*w9 - (1/10)*d_throat*l_probe*m_debris*w9)*w112 - (w56 - (1/2000)*mu*w26*w2 - (1/10)*d_throat*l_probe*m_debris*w2)*w52 - (a_root*d_throat*m_debris*w0 + w50 + (1/200)*a_root*mu*w1*w0)*w23 - 10*D_bend*w24*w114 - 10*EJ*w24*w111,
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
    w0 = l_probe**2
    w1 = (1/100)*m_debris*w0
    w2 = l_probe**3
    w3 = a_root**2
    w4 = m_debris + m_tug + l_probe*mu
    w5 = w1 + (1/2000)*mu*w2 + (1/10)*d_throat*l_probe*m_debris
    w6 = -phi_2
    w7 = -phi_3
    w8 = -phi_4
    w9 = -phi_5
    w10 = -phi_6
    w11 = -phi_7
    w12 = -phi_8
    w13 = -phi_9
    w14 = phi_10 + w13
    w15 = (1/10)*a_root*l_probe*m_debris
    w16 = -theta_tug
    w17 = (1/10)*l_probe*m_debris
    w18 = d_throat*m_debris + w17 + (1/200)*mu*w0
    w19 = w1 + (3/400)*mu*w2
    w20 = w1 + (13/2000)*mu*w2
    w21 = w1 + (11/2000)*mu*w2
    w22 = w1 + (9/2000)*mu*w2
    w23 = w1 + (7/2000)*mu*w2
    w24 = w1 + (1/400)*mu*w2
    w25 = w1 + (3/2000)*mu*w2
    w26 = phi_1 + w16
    w27 = w17 + (19/200)*mu*w0
    w28 = w17 + (17/200)*mu*w0
    w29 = w17 + (3/40)*mu*w0
    w30 = w17 + (13/200)*mu*w0
    w31 = w17 + (11/200)*mu*w0
    w32 = w17 + (9/200)*mu*w0
    w33 = w17 + (7/200)*mu*w0
    w34 = w17 + (1/40)*mu*w0
    w35 = w17 + (3/200)*mu*w0
    w36 = a_root*m_debris + a_root*l_probe*mu
    w37 = 1/l_probe
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(phi_10_dot**2)*(J_debris + m_debris*(d_throat**2) + w1 + (1/3000)*mu*w2 + (1/5)*d_throat*l_probe*m_debris) + (1/2)*(phi_1_dot**2)*(w1 + (7/750)*mu*w2) + (1/2)*(phi_2_dot**2)*(w1 + (1/120)*mu*w2) + (1/2)*(phi_3_dot**2)*(w1 + (11/1500)*mu*w2) + (1/2)*(phi_4_dot**2)*(w1 + (19/3000)*mu*w2) + (1/2)*(phi_5_dot**2)*(w1 + (2/375)*mu*w2) + (1/2)*(phi_6_dot**2)*(w1 + (13/3000)*mu*w2) + (1/2)*(phi_7_dot**2)*(w1 + (1/300)*mu*w2) + (1/2)*(phi_8_dot**2)*(w1 + (7/3000)*mu*w2) + (1/2)*(phi_9_dot**2)*(w1 + (1/750)*mu*w2) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w3 + l_probe*mu*w3) + (1/2)*(x_tug_dot**2)*w4 + (1/2)*(y_tug_dot**2)*w4 + phi_10_dot*phi_1_dot*w5*ca.cos(phi_1 - phi_10) + phi_10_dot*phi_2_dot*w5*ca.cos(phi_10 + w6) + phi_10_dot*phi_3_dot*w5*ca.cos(phi_10 + w7) + phi_10_dot*phi_4_dot*w5*ca.cos(phi_10 + w8) + phi_10_dot*phi_5_dot*w5*ca.cos(phi_10 + w9) + phi_10_dot*phi_6_dot*w5*ca.cos(phi_10 + w10) + phi_10_dot*phi_7_dot*w5*ca.cos(phi_10 + w11) + phi_10_dot*phi_8_dot*w5*ca.cos(phi_10 + w12) + phi_10_dot*phi_9_dot*w5*ca.cos(w14) + phi_10_dot*theta_tug_dot*(a_root*d_throat*m_debris + w15 + (1/200)*a_root*mu*w0)*ca.cos(phi_10 + w16) + phi_10_dot*y_tug_dot*w18*ca.cos(phi_10) + phi_1_dot*phi_2_dot*(w1 + (17/2000)*mu*w2)*ca.cos(phi_1 + w6) + phi_1_dot*phi_3_dot*w19*ca.cos(phi_1 + w7) + phi_1_dot*phi_4_dot*w20*ca.cos(phi_1 + w8) + phi_1_dot*phi_5_dot*w21*ca.cos(phi_1 + w9) + phi_1_dot*phi_6_dot*w22*ca.cos(phi_1 + w10) + phi_1_dot*phi_7_dot*w23*ca.cos(phi_1 + w11) + phi_1_dot*phi_8_dot*w24*ca.cos(phi_1 + w12) + phi_1_dot*phi_9_dot*w25*ca.cos(phi_1 + w13) + phi_1_dot*theta_tug_dot*(w15 + (19/200)*a_root*mu*w0)*ca.cos(w26) + phi_1_dot*y_tug_dot*w27*ca.cos(phi_1) + phi_2_dot*phi_3_dot*w19*ca.cos(phi_2 + w7) + phi_2_dot*phi_4_dot*w20*ca.cos(phi_2 + w8) + phi_2_dot*phi_5_dot*w21*ca.cos(phi_2 + w9) + phi_2_dot*phi_6_dot*w22*ca.cos(phi_2 + w10) + phi_2_dot*phi_7_dot*w23*ca.cos(phi_2 + w11) + phi_2_dot*phi_8_dot*w24*ca.cos(phi_2 + w12) + phi_2_dot*phi_9_dot*w25*ca.cos(phi_2 + w13) + phi_2_dot*theta_tug_dot*(w15 + (17/200)*a_root*mu*w0)*ca.cos(phi_2 + w16) + phi_2_dot*y_tug_dot*w28*ca.cos(phi_2) + phi_3_dot*phi_4_dot*w20*ca.cos(phi_3 + w8) + phi_3_dot*phi_5_dot*w21*ca.cos(phi_3 + w9) + phi_3_dot*phi_6_dot*w22*ca.cos(phi_3 + w10) + phi_3_dot*phi_7_dot*w23*ca.cos(phi_3 + w11) + phi_3_dot*phi_8_dot*w24*ca.cos(phi_3 + w12) + phi_3_dot*phi_9_dot*w25*ca.cos(phi_3 + w13) + phi_3_dot*theta_tug_dot*(w15 + (3/40)*a_root*mu*w0)*ca.cos(phi_3 + w16) + phi_3_dot*y_tug_dot*w29*ca.cos(phi_3) + phi_4_dot*phi_5_dot*w21*ca.cos(phi_4 + w9) + phi_4_dot*phi_6_dot*w22*ca.cos(phi_4 + w10) + phi_4_dot*phi_7_dot*w23*ca.cos(phi_4 + w11) + phi_4_dot*phi_8_dot*w24*ca.cos(phi_4 + w12) + phi_4_dot*phi_9_dot*w25*ca.cos(phi_4 + w13) + phi_4_dot*theta_tug_dot*(w15 + (13/200)*a_root*mu*w0)*ca.cos(phi_4 + w16) + phi_4_dot*y_tug_dot*w30*ca.cos(phi_4) + phi_5_dot*phi_6_dot*w22*ca.cos(phi_5 + w10) + phi_5_dot*phi_7_dot*w23*ca.cos(phi_5 + w11) + phi_5_dot*phi_8_dot*w24*ca.cos(phi_5 + w12) + phi_5_dot*phi_9_dot*w25*ca.cos(phi_5 + w13) + phi_5_dot*theta_tug_dot*(w15 + (11/200)*a_root*mu*w0)*ca.cos(phi_5 + w16) + phi_5_dot*y_tug_dot*w31*ca.cos(phi_5) + phi_6_dot*phi_7_dot*w23*ca.cos(phi_6 + w11) + phi_6_dot*phi_8_dot*w24*ca.cos(phi_6 + w12) + phi_6_dot*phi_9_dot*w25*ca.cos(phi_6 + w13) + phi_6_dot*theta_tug_dot*(w15 + (9/200)*a_root*mu*w0)*ca.cos(phi_6 + w16) + phi_6_dot*y_tug_dot*w32*ca.cos(phi_6) + phi_7_dot*phi_8_dot*w24*ca.cos(phi_7 + w12) + phi_7_dot*phi_9_dot*w25*ca.cos(phi_7 + w13) + phi_7_dot*theta_tug_dot*(w15 + (7/200)*a_root*mu*w0)*ca.cos(phi_7 + w16) + phi_7_dot*y_tug_dot*w33*ca.cos(phi_7) + phi_8_dot*phi_9_dot*w25*ca.cos(phi_8 + w13) + phi_8_dot*theta_tug_dot*(w15 + (1/40)*a_root*mu*w0)*ca.cos(phi_8 + w16) + phi_8_dot*y_tug_dot*w34*ca.cos(phi_8) + phi_9_dot*theta_tug_dot*(w15 + (3/200)*a_root*mu*w0)*ca.cos(phi_9 + w16) + phi_9_dot*y_tug_dot*w35*ca.cos(phi_9) + theta_tug_dot*y_tug_dot*w36*ca.cos(theta_tug) - phi_10_dot*x_tug_dot*w18*ca.sin(phi_10) - phi_1_dot*x_tug_dot*w27*ca.sin(phi_1) - phi_2_dot*x_tug_dot*w28*ca.sin(phi_2) - phi_3_dot*x_tug_dot*w29*ca.sin(phi_3) - phi_4_dot*x_tug_dot*w30*ca.sin(phi_4) - phi_5_dot*x_tug_dot*w31*ca.sin(phi_5) - phi_6_dot*x_tug_dot*w32*ca.sin(phi_6) - phi_7_dot*x_tug_dot*w33*ca.sin(phi_7) - phi_8_dot*x_tug_dot*w34*ca.sin(phi_8) - phi_9_dot*x_tug_dot*w35*ca.sin(phi_9) - theta_tug_dot*x_tug_dot*w36*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        5*EJ*w37*(w26**2) + 5*EJ*w37*(w14**2) + 5*EJ*w37*((phi_2 - phi_1)**2) + 5*EJ*w37*((phi_3 + w6)**2) + 5*EJ*w37*((phi_4 + w7)**2) + 5*EJ*w37*((phi_5 + w8)**2) + 5*EJ*w37*((phi_6 + w9)**2) + 5*EJ*w37*((phi_7 + w10)**2) + 5*EJ*w37*((phi_8 + w11)**2) + 5*EJ*w37*((phi_9 + w12)**2),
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
    w0 = a_root*m_debris*theta_tug_dot + a_root*l_probe*mu*theta_tug_dot
    w1 = ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = (1/10)*l_probe*m_debris*phi_1_dot + (19/200)*mu*phi_1_dot*w2
    w4 = ca.sin(phi_1)
    w5 = (1/10)*l_probe*m_debris*phi_2_dot + (17/200)*mu*phi_2_dot*w2
    w6 = ca.sin(phi_2)
    w7 = (1/10)*l_probe*m_debris*phi_3_dot + (3/40)*mu*phi_3_dot*w2
    w8 = ca.sin(phi_3)
    w9 = (1/10)*l_probe*m_debris*phi_4_dot + (13/200)*mu*phi_4_dot*w2
    w10 = ca.sin(phi_4)
    w11 = (1/10)*l_probe*m_debris*phi_5_dot + (11/200)*mu*phi_5_dot*w2
    w12 = ca.sin(phi_5)
    w13 = (1/10)*l_probe*m_debris*phi_6_dot + (9/200)*mu*phi_6_dot*w2
    w14 = ca.sin(phi_6)
    w15 = (1/10)*l_probe*m_debris*phi_7_dot + (7/200)*mu*phi_7_dot*w2
    w16 = ca.sin(phi_7)
    w17 = (1/10)*l_probe*m_debris*phi_8_dot + (1/40)*mu*phi_8_dot*w2
    w18 = ca.sin(phi_8)
    w19 = (1/10)*l_probe*m_debris*phi_9_dot + (3/200)*mu*phi_9_dot*w2
    w20 = ca.sin(phi_9)
    w21 = d_throat*m_debris*phi_10_dot + (1/10)*l_probe*m_debris*phi_10_dot + (1/200)*mu*phi_10_dot*w2
    w22 = ca.sin(phi_10)
    w23 = ca.cos(theta_tug)
    w24 = ca.cos(phi_1)
    w25 = ca.cos(phi_2)
    w26 = ca.cos(phi_3)
    w27 = ca.cos(phi_4)
    w28 = ca.cos(phi_5)
    w29 = ca.cos(phi_6)
    w30 = ca.cos(phi_7)
    w31 = ca.cos(phi_8)
    w32 = ca.cos(phi_9)
    w33 = ca.cos(phi_10)
    w34 = (1/10)*l_probe*m_debris*y_tug_dot
    w35 = (1/100)*m_debris*phi_1_dot*w2
    w36 = (1/100)*m_debris*phi_2_dot*w2
    w37 = l_probe**3
    w38 = -phi_2
    w39 = (1/100)*m_debris*phi_3_dot*w2
    w40 = (3/400)*mu*phi_3_dot*w37
    w41 = -phi_3
    w42 = (1/100)*m_debris*phi_4_dot*w2
    w43 = (13/2000)*mu*phi_4_dot*w37
    w44 = -phi_4
    w45 = (1/100)*m_debris*phi_5_dot*w2
    w46 = (11/2000)*mu*phi_5_dot*w37
    w47 = -phi_5
    w48 = (1/100)*m_debris*phi_6_dot*w2
    w49 = (9/2000)*mu*phi_6_dot*w37
    w50 = -phi_6
    w51 = (1/100)*m_debris*phi_7_dot*w2
    w52 = (7/2000)*mu*phi_7_dot*w37
    w53 = -phi_7
    w54 = (1/100)*m_debris*phi_8_dot*w2
    w55 = (1/400)*mu*phi_8_dot*w37
    w56 = -phi_8
    w57 = (1/100)*m_debris*phi_9_dot*w2
    w58 = (3/2000)*mu*phi_9_dot*w37
    w59 = -phi_9
    w60 = (1/10)*a_root*l_probe*m_debris*theta_tug_dot
    w61 = -theta_tug
    w62 = (1/100)*m_debris*phi_10_dot*w2
    w63 = (1/2000)*mu*phi_10_dot*w37
    w64 = (1/10)*d_throat*l_probe*m_debris*phi_10_dot
    w65 = (1/10)*l_probe*m_debris*x_tug_dot
    w66 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w3*w4 - w5*w6 - w7*w8 - w9*w10 - w11*w12 - w13*w14 - w15*w16 - w17*w18 - w19*w20 - w21*w22 + l_probe*mu*x_tug_dot,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w0*w23 + w3*w24 + w5*w25 + w7*w26 + w9*w27 + w11*w28 + w13*w29 + w15*w30 + w17*w31 + w19*w32 + w21*w33 + l_probe*mu*y_tug_dot,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_10_dot + J_tug*theta_tug_dot + (a_root*m_debris*y_tug_dot + a_root*l_probe*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*l_probe*mu*theta_tug_dot*x_tug)*w23 + (w34 + (1/40)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_8_dot*x_tug + (1/40)*mu*phi_8_dot*x_tug*w2)*w31 + (w34 + (3/40)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_3_dot*x_tug + (3/40)*mu*phi_3_dot*x_tug*w2)*w26 + (w34 + (3/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_9_dot*x_tug + (3/200)*mu*phi_9_dot*x_tug*w2)*w32 + (w34 + (7/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_7_dot*x_tug + (7/200)*mu*phi_7_dot*x_tug*w2)*w30 + (w34 + (9/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_6_dot*x_tug + (9/200)*mu*phi_6_dot*x_tug*w2)*w29 + (w34 + (11/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_5_dot*x_tug + (11/200)*mu*phi_5_dot*x_tug*w2)*w28 + (w34 + (13/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_4_dot*x_tug + (13/200)*mu*phi_4_dot*x_tug*w2)*w27 + (w34 + (17/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_2_dot*x_tug + (17/200)*mu*phi_2_dot*x_tug*w2)*w25 + (w34 + (19/200)*mu*y_tug_dot*w2 + (1/10)*l_probe*m_debris*phi_1_dot*x_tug + (19/200)*mu*phi_1_dot*x_tug*w2)*w24 + (w35 + w36 + (17/2000)*mu*phi_1_dot*w37 + (17/2000)*mu*phi_2_dot*w37)*ca.cos(phi_1 + w38) + (w35 + w39 + (3/400)*mu*phi_1_dot*w37 + w40)*ca.cos(phi_1 + w41) + (w35 + w42 + (13/2000)*mu*phi_1_dot*w37 + w43)*ca.cos(phi_1 + w44) + (w35 + w45 + (11/2000)*mu*phi_1_dot*w37 + w46)*ca.cos(phi_1 + w47) + (w35 + w48 + (9/2000)*mu*phi_1_dot*w37 + w49)*ca.cos(phi_1 + w50) + (w35 + w51 + (7/2000)*mu*phi_1_dot*w37 + w52)*ca.cos(phi_1 + w53) + (w35 + w54 + (1/400)*mu*phi_1_dot*w37 + w55)*ca.cos(phi_1 + w56) + (w35 + w57 + (3/2000)*mu*phi_1_dot*w37 + w58)*ca.cos(phi_1 + w59) + (w36 + w39 + (3/400)*mu*phi_2_dot*w37 + w40)*ca.cos(phi_2 + w41) + (w36 + w42 + (13/2000)*mu*phi_2_dot*w37 + w43)*ca.cos(phi_2 + w44) + (w36 + w45 + (11/2000)*mu*phi_2_dot*w37 + w46)*ca.cos(phi_2 + w47) + (w36 + w48 + (9/2000)*mu*phi_2_dot*w37 + w49)*ca.cos(phi_2 + w50) + (w36 + w51 + (7/2000)*mu*phi_2_dot*w37 + w52)*ca.cos(phi_2 + w53) + (w36 + w54 + (1/400)*mu*phi_2_dot*w37 + w55)*ca.cos(phi_2 + w56) + (w36 + w57 + (3/2000)*mu*phi_2_dot*w37 + w58)*ca.cos(phi_2 + w59) + (w39 + w42 + (13/2000)*mu*phi_3_dot*w37 + w43)*ca.cos(phi_3 + w44) + (w39 + w45 + (11/2000)*mu*phi_3_dot*w37 + w46)*ca.cos(phi_3 + w47) + (w39 + w48 + (9/2000)*mu*phi_3_dot*w37 + w49)*ca.cos(phi_3 + w50) + (w39 + w51 + (7/2000)*mu*phi_3_dot*w37 + w52)*ca.cos(phi_3 + w53) + (w39 + w54 + (1/400)*mu*phi_3_dot*w37 + w55)*ca.cos(phi_3 + w56) + (w39 + w57 + (3/2000)*mu*phi_3_dot*w37 + w58)*ca.cos(phi_3 + w59) + (w42 + w45 + (11/2000)*mu*phi_4_dot*w37 + w46)*ca.cos(phi_4 + w47) + (w42 + w48 + (9/2000)*mu*phi_4_dot*w37 + w49)*ca.cos(phi_4 + w50) + (w42 + w51 + (7/2000)*mu*phi_4_dot*w37 + w52)*ca.cos(phi_4 + w53) + (w42 + w54 + (1/400)*mu*phi_4_dot*w37 + w55)*ca.cos(phi_4 + w56) + (w42 + w57 + (3/2000)*mu*phi_4_dot*w37 + w58)*ca.cos(phi_4 + w59) + (w45 + w48 + (9/2000)*mu*phi_5_dot*w37 + w49)*ca.cos(phi_5 + w50) + (w45 + w51 + (7/2000)*mu*phi_5_dot*w37 + w52)*ca.cos(phi_5 + w53) + (w45 + w54 + (1/400)*mu*phi_5_dot*w37 + w55)*ca.cos(phi_5 + w56) + (w45 + w57 + (3/2000)*mu*phi_5_dot*w37 + w58)*ca.cos(phi_5 + w59) + (w48 + w51 + (7/2000)*mu*phi_6_dot*w37 + w52)*ca.cos(phi_6 + w53) + (w48 + w54 + (1/400)*mu*phi_6_dot*w37 + w55)*ca.cos(phi_6 + w56) + (w48 + w57 + (3/2000)*mu*phi_6_dot*w37 + w58)*ca.cos(phi_6 + w59) + (w51 + w54 + (1/400)*mu*phi_7_dot*w37 + w55)*ca.cos(phi_7 + w56) + (w51 + w57 + (3/2000)*mu*phi_7_dot*w37 + w58)*ca.cos(phi_7 + w59) + (w54 + w57 + (3/2000)*mu*phi_8_dot*w37 + w58)*ca.cos(phi_8 + w59) + ((1/10)*a_root*l_probe*m_debris*phi_1_dot + w60 + (19/200)*a_root*mu*phi_1_dot*w2 + (19/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_1 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_2_dot + w60 + (17/200)*a_root*mu*phi_2_dot*w2 + (17/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_2 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_3_dot + w60 + (3/40)*a_root*mu*phi_3_dot*w2 + (3/40)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_3 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_4_dot + w60 + (13/200)*a_root*mu*phi_4_dot*w2 + (13/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_4 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_5_dot + w60 + (11/200)*a_root*mu*phi_5_dot*w2 + (11/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_5 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_6_dot + w60 + (9/200)*a_root*mu*phi_6_dot*w2 + (9/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_6 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_7_dot + w60 + (7/200)*a_root*mu*phi_7_dot*w2 + (7/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_7 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_8_dot + w60 + (1/40)*a_root*mu*phi_8_dot*w2 + (1/40)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_8 + w61) + ((1/10)*a_root*l_probe*m_debris*phi_9_dot + w60 + (3/200)*a_root*mu*phi_9_dot*w2 + (3/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_9 + w61) + (d_throat*m_debris*y_tug_dot + w34 + (1/200)*mu*y_tug_dot*w2 + d_throat*m_debris*phi_10_dot*x_tug + (1/10)*l_probe*m_debris*phi_10_dot*x_tug + (1/200)*mu*phi_10_dot*x_tug*w2)*w33 + (w62 + w35 + w63 + (1/2000)*mu*phi_1_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_1_dot)*ca.cos(phi_1 - phi_10) + (w62 + w36 + w63 + (1/2000)*mu*phi_2_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_2_dot)*ca.cos(phi_10 + w38) + (w62 + w39 + w63 + (1/2000)*mu*phi_3_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_3_dot)*ca.cos(phi_10 + w41) + (w62 + w42 + w63 + (1/2000)*mu*phi_4_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_4_dot)*ca.cos(phi_10 + w44) + (w62 + w45 + w63 + (1/2000)*mu*phi_5_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_5_dot)*ca.cos(phi_10 + w47) + (w62 + w48 + w63 + (1/2000)*mu*phi_6_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_6_dot)*ca.cos(phi_10 + w50) + (w62 + w51 + w63 + (1/2000)*mu*phi_7_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_7_dot)*ca.cos(phi_10 + w53) + (w62 + w54 + w63 + (1/2000)*mu*phi_8_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_8_dot)*ca.cos(phi_10 + w56) + (w62 + w57 + w63 + (1/2000)*mu*phi_9_dot*w37 + w64 + (1/10)*d_throat*l_probe*m_debris*phi_9_dot)*ca.cos(phi_10 + w59) + (a_root*d_throat*m_debris*phi_10_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/10)*a_root*l_probe*m_debris*phi_10_dot + w60 + (1/200)*a_root*mu*phi_10_dot*w2 + (1/200)*a_root*mu*theta_tug_dot*w2)*ca.cos(phi_10 + w61) - (a_root*m_debris*x_tug_dot + a_root*l_probe*mu*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*l_probe*mu*theta_tug_dot*y_tug)*w1 - (w65 + (1/40)*mu*x_tug_dot*w2 - (1/10)*l_probe*m_debris*phi_8_dot*y_tug - (1/40)*mu*phi_8_dot*y_tug*w2)*w18 - (w65 + (3/40)*mu*x_tug_dot*w2 - (3/40)*mu*phi_3_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_3_dot*y_tug)*w8 - (w65 + (3/200)*mu*x_tug_dot*w2 - (3/200)*mu*phi_9_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_9_dot*y_tug)*w20 - (w65 + (7/200)*mu*x_tug_dot*w2 - (7/200)*mu*phi_7_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_7_dot*y_tug)*w16 - (w65 + (9/200)*mu*x_tug_dot*w2 - (9/200)*mu*phi_6_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_6_dot*y_tug)*w14 - (w65 + (11/200)*mu*x_tug_dot*w2 - (11/200)*mu*phi_5_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_5_dot*y_tug)*w12 - (w65 + (13/200)*mu*x_tug_dot*w2 - (13/200)*mu*phi_4_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_4_dot*y_tug)*w10 - (w65 + (17/200)*mu*x_tug_dot*w2 - (17/200)*mu*phi_2_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_2_dot*y_tug)*w6 - (w65 + (19/200)*mu*x_tug_dot*w2 - (19/200)*mu*phi_1_dot*y_tug*w2 - (1/10)*l_probe*m_debris*phi_1_dot*y_tug)*w4 - (d_throat*m_debris*x_tug_dot + w65 + (1/200)*mu*x_tug_dot*w2 - d_throat*m_debris*phi_10_dot*y_tug - (1/10)*l_probe*m_debris*phi_10_dot*y_tug - (1/200)*mu*phi_10_dot*y_tug*w2)*w22 + m_debris*phi_10_dot*(d_throat**2) + m_debris*theta_tug_dot*w66 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w62 + w35 + w36 + w39 + w42 + w45 + w48 + w51 + w54 + w57 + (1/120)*mu*phi_2_dot*w37 + (1/300)*mu*phi_7_dot*w37 + (1/750)*mu*phi_9_dot*w37 + (1/3000)*mu*phi_10_dot*w37 + (2/375)*mu*phi_5_dot*w37 + (7/750)*mu*phi_1_dot*w37 + (7/3000)*mu*phi_8_dot*w37 + (11/1500)*mu*phi_3_dot*w37 + (13/3000)*mu*phi_6_dot*w37 + (19/3000)*mu*phi_4_dot*w37 + l_probe*mu*theta_tug_dot*w66 + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug + (1/5)*d_throat*l_probe*m_debris*phi_10_dot,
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
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = ca.cos(theta_tug)
    w3 = (1/10)*l_probe*m_debris
    w4 = l_probe**2
    w5 = ca.cos(phi_8)
    w6 = ca.cos(phi_3)
    w7 = ca.cos(phi_9)
    w8 = ca.cos(phi_7)
    w9 = ca.cos(phi_6)
    w10 = ca.cos(phi_5)
    w11 = ca.cos(phi_4)
    w12 = ca.cos(phi_2)
    w13 = ca.cos(phi_1)
    w14 = ca.cos(phi_10)
    w15 = ca.sin(theta_tug)
    w16 = -(1/10)*l_probe*m_debris
    w17 = ca.sin(phi_1)
    w18 = ca.sin(phi_2)
    w19 = ca.sin(phi_4)
    w20 = ca.sin(phi_5)
    w21 = ca.sin(phi_6)
    w22 = ca.sin(phi_7)
    w23 = ca.sin(phi_3)
    w24 = ca.sin(phi_9)
    w25 = ca.sin(phi_8)
    w26 = ca.sin(phi_10)
    w27 = a_root**2
    w28 = x_tug**2
    w29 = y_tug**2
    w30 = (1/50)*m_debris*w4
    w31 = l_probe**3
    w32 = w30 + (1/200)*mu*w31
    w33 = -phi_8
    w34 = w30 + (3/200)*mu*w31
    w35 = -phi_3
    w36 = w30 + (3/1000)*mu*w31
    w37 = -phi_9
    w38 = w30 + (7/1000)*mu*w31
    w39 = -phi_7
    w40 = w30 + (9/1000)*mu*w31
    w41 = -phi_6
    w42 = w30 + (11/1000)*mu*w31
    w43 = -phi_5
    w44 = w30 + (13/1000)*mu*w31
    w45 = -phi_4
    w46 = -phi_2
    w47 = (1/5)*a_root*l_probe*m_debris
    w48 = -theta_tug
    w49 = (1/5)*l_probe*m_debris*x_tug
    w50 = (1/5)*d_throat*l_probe*m_debris
    w51 = w30 + (1/1000)*mu*w31 + w50
    w52 = -(1/5)*l_probe*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_tug*x_tug + (a_root*m_debris + a_root*l_probe*mu)*w2 + (w3 + (1/40)*mu*w4)*w5 + (w3 + (3/40)*mu*w4)*w6 + (w3 + (3/200)*mu*w4)*w7 + (w3 + (7/200)*mu*w4)*w8 + (w3 + (9/200)*mu*w4)*w9 + (w3 + (11/200)*mu*w4)*w10 + (w3 + (13/200)*mu*w4)*w11 + (w3 + (17/200)*mu*w4)*w12 + (w3 + (19/200)*mu*w4)*w13 + (d_throat*m_debris + w3 + (1/200)*mu*w4)*w14 + l_probe*mu*x_tug),
        w1*(m_debris*y_tug + m_tug*y_tug - (-a_root*m_debris - a_root*l_probe*mu)*w15 - (-(19/200)*mu*w4 + w16)*w17 - (-(17/200)*mu*w4 + w16)*w18 - (-(13/200)*mu*w4 + w16)*w19 - (-(11/200)*mu*w4 + w16)*w20 - (-(9/200)*mu*w4 + w16)*w21 - (-(7/200)*mu*w4 + w16)*w22 - (-(3/40)*mu*w4 + w16)*w23 - (-(3/200)*mu*w4 + w16)*w24 - (w16 - (1/40)*mu*w4)*w25 - (-d_throat*m_debris + w16 - (1/200)*mu*w4)*w26 + l_probe*mu*y_tug),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w27 + m_debris*(d_throat**2) + m_debris*w28 + m_debris*w29 + m_tug*w28 + m_tug*w29 + w32*ca.cos(phi_1 + w33) + w32*ca.cos(phi_2 + w33) + w32*ca.cos(phi_3 + w33) + w32*ca.cos(phi_4 + w33) + w32*ca.cos(phi_5 + w33) + w32*ca.cos(phi_6 + w33) + w32*ca.cos(phi_7 + w33) + w34*ca.cos(phi_1 + w35) + w34*ca.cos(phi_2 + w35) + w36*ca.cos(phi_1 + w37) + w36*ca.cos(phi_2 + w37) + w36*ca.cos(phi_3 + w37) + w36*ca.cos(phi_4 + w37) + w36*ca.cos(phi_5 + w37) + w36*ca.cos(phi_6 + w37) + w36*ca.cos(phi_7 + w37) + w36*ca.cos(phi_8 + w37) + w38*ca.cos(phi_1 + w39) + w38*ca.cos(phi_2 + w39) + w38*ca.cos(phi_3 + w39) + w38*ca.cos(phi_4 + w39) + w38*ca.cos(phi_5 + w39) + w38*ca.cos(phi_6 + w39) + w40*ca.cos(phi_1 + w41) + w40*ca.cos(phi_2 + w41) + w40*ca.cos(phi_3 + w41) + w40*ca.cos(phi_4 + w41) + w40*ca.cos(phi_5 + w41) + w42*ca.cos(phi_1 + w43) + w42*ca.cos(phi_2 + w43) + w42*ca.cos(phi_3 + w43) + w42*ca.cos(phi_4 + w43) + w44*ca.cos(phi_1 + w45) + w44*ca.cos(phi_2 + w45) + w44*ca.cos(phi_3 + w45) + (w30 + (17/1000)*mu*w31)*ca.cos(phi_1 + w46) + (2*a_root*m_debris*x_tug + 2*a_root*l_probe*mu*x_tug)*w2 + (w47 + (1/20)*a_root*mu*w4)*ca.cos(phi_8 + w48) + (w47 + (3/20)*a_root*mu*w4)*ca.cos(phi_3 + w48) + (w47 + (3/100)*a_root*mu*w4)*ca.cos(phi_9 + w48) + (w47 + (7/100)*a_root*mu*w4)*ca.cos(phi_7 + w48) + (w47 + (9/100)*a_root*mu*w4)*ca.cos(phi_6 + w48) + (w47 + (11/100)*a_root*mu*w4)*ca.cos(phi_5 + w48) + (w47 + (13/100)*a_root*mu*w4)*ca.cos(phi_4 + w48) + (w47 + (17/100)*a_root*mu*w4)*ca.cos(phi_2 + w48) + (w47 + (19/100)*a_root*mu*w4)*ca.cos(phi_1 + w48) + (w49 + (1/20)*mu*x_tug*w4)*w5 + (w49 + (3/20)*mu*x_tug*w4)*w6 + (w49 + (3/100)*mu*x_tug*w4)*w7 + (w49 + (7/100)*mu*x_tug*w4)*w8 + (w49 + (9/100)*mu*x_tug*w4)*w9 + (w49 + (11/100)*mu*x_tug*w4)*w10 + (w49 + (13/100)*mu*x_tug*w4)*w11 + (w49 + (17/100)*mu*x_tug*w4)*w12 + (w49 + (19/100)*mu*x_tug*w4)*w13 + w51*ca.cos(phi_1 - phi_10) + w51*ca.cos(phi_10 + w46) + w51*ca.cos(phi_10 + w35) + w51*ca.cos(phi_10 + w45) + w51*ca.cos(phi_10 + w43) + w51*ca.cos(phi_10 + w41) + w51*ca.cos(phi_10 + w39) + w51*ca.cos(phi_10 + w33) + w51*ca.cos(phi_10 + w37) + (2*a_root*d_throat*m_debris + w47 + (1/100)*a_root*mu*w4)*ca.cos(phi_10 + w48) + (2*d_throat*m_debris*x_tug + w49 + (1/100)*mu*x_tug*w4)*w14 - (-2*a_root*m_debris*y_tug - 2*a_root*l_probe*mu*y_tug)*w15 - (-(19/100)*mu*y_tug*w4 + w52)*w17 - (-(17/100)*mu*y_tug*w4 + w52)*w18 - (-(13/100)*mu*y_tug*w4 + w52)*w19 - (-(11/100)*mu*y_tug*w4 + w52)*w20 - (-(9/100)*mu*y_tug*w4 + w52)*w21 - (-(7/100)*mu*y_tug*w4 + w52)*w22 - (-(3/20)*mu*y_tug*w4 + w52)*w23 - (-(3/100)*mu*y_tug*w4 + w52)*w24 - (w52 - (1/20)*mu*y_tug*w4)*w25 - (-2*d_throat*m_debris*y_tug + w52 - (1/100)*mu*y_tug*w4)*w26 + (1/10)*m_debris*w4 + (29/600)*mu*w31 + l_probe*mu*w27 + l_probe*mu*w28 + l_probe*mu*w29 + w50,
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
    w0 = 1/l_probe
    out_moments = ca.SX(ca.Sparsity.triplet(10, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -10*D_bend*w0*(phi_1_dot - theta_tug_dot) - 10*EJ*w0*(phi_1 - theta_tug),
        -10*D_bend*w0*(phi_2_dot - phi_1_dot) - 10*EJ*w0*(phi_2 - phi_1),
        -10*D_bend*w0*(phi_3_dot - phi_2_dot) - 10*EJ*w0*(phi_3 - phi_2),
        -10*D_bend*w0*(phi_4_dot - phi_3_dot) - 10*EJ*w0*(phi_4 - phi_3),
        -10*D_bend*w0*(phi_5_dot - phi_4_dot) - 10*EJ*w0*(phi_5 - phi_4),
        -10*D_bend*w0*(phi_6_dot - phi_5_dot) - 10*EJ*w0*(phi_6 - phi_5),
        -10*D_bend*w0*(phi_7_dot - phi_6_dot) - 10*EJ*w0*(phi_7 - phi_6),
        -10*D_bend*w0*(phi_8_dot - phi_7_dot) - 10*EJ*w0*(phi_8 - phi_7),
        -10*D_bend*w0*(phi_9_dot - phi_8_dot) - 10*EJ*w0*(phi_9 - phi_8),
        -10*D_bend*w0*(phi_10_dot - phi_9_dot) - 10*EJ*w0*(phi_10 - phi_9),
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
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.cos(phi_2)
    w3 = ca.cos(phi_3)
    w4 = ca.cos(phi_4)
    w5 = ca.cos(phi_5)
    w6 = ca.sin(theta_tug)
    w7 = ca.sin(phi_1)
    w8 = ca.sin(phi_2)
    w9 = ca.sin(phi_3)
    w10 = ca.sin(phi_4)
    w11 = ca.sin(phi_5)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/10)*l_probe*w1 + (1/10)*l_probe*w2 + (1/10)*l_probe*w3 + (1/10)*l_probe*w4 + (1/10)*l_probe*w5,
        y_tug + a_root*w6 + (1/10)*l_probe*w7 + (1/10)*l_probe*w8 + (1/10)*l_probe*w9 + (1/10)*l_probe*w10 + (1/10)*l_probe*w11,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot - a_root*theta_tug_dot*w6 - (1/10)*l_probe*phi_1_dot*w7 - (1/10)*l_probe*phi_2_dot*w8 - (1/10)*l_probe*phi_3_dot*w9 - (1/10)*l_probe*phi_4_dot*w10 - (1/10)*l_probe*phi_5_dot*w11,
        y_tug_dot + a_root*theta_tug_dot*w0 + (1/10)*l_probe*phi_1_dot*w1 + (1/10)*l_probe*phi_2_dot*w2 + (1/10)*l_probe*phi_3_dot*w3 + (1/10)*l_probe*phi_4_dot*w4 + (1/10)*l_probe*phi_5_dot*w5,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
