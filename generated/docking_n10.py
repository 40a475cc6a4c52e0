# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 10 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: f84647c3cb357c1bb94288ae8152d95a01741252e69a61c432b1cc5f3b53858b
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
INPUTS_SHA256 = 'f84647c3cb357c1bb94288ae8152d95a01741252e69a61c432b1cc5f3b53858b'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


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
    w0 = m_tug + l_probe*mu
    w1 = -a_root*l_probe*mu*ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = -(19/200)*mu*w2*ca.sin(phi_1)
    w4 = -(17/200)*mu*w2*ca.sin(phi_2)
    w5 = -(3/40)*mu*w2*ca.sin(phi_3)
    w6 = -(13/200)*mu*w2*ca.sin(phi_4)
    w7 = -(11/200)*mu*w2*ca.sin(phi_5)
    w8 = -(9/200)*mu*w2*ca.sin(phi_6)
    w9 = -(7/200)*mu*w2*ca.sin(phi_7)
    w10 = -(1/40)*mu*w2*ca.sin(phi_8)
    w11 = -(3/200)*mu*w2*ca.sin(phi_9)
    w12 = -(1/200)*mu*w2*ca.sin(phi_10)
    w13 = a_root*l_probe*mu*ca.cos(theta_tug)
    w14 = (19/200)*mu*w2*ca.cos(phi_1)
    w15 = (17/200)*mu*w2*ca.cos(phi_2)
    w16 = (3/40)*mu*w2*ca.cos(phi_3)
    w17 = (13/200)*mu*w2*ca.cos(phi_4)
    w18 = (11/200)*mu*w2*ca.cos(phi_5)
    w19 = (9/200)*mu*w2*ca.cos(phi_6)
    w20 = (7/200)*mu*w2*ca.cos(phi_7)
    w21 = (1/40)*mu*w2*ca.cos(phi_8)
    w22 = (3/200)*mu*w2*ca.cos(phi_9)
    w23 = (1/200)*mu*w2*ca.cos(phi_10)
    w24 = -theta_tug
    w25 = (19/200)*a_root*mu*w2*ca.cos(phi_1 + w24)
    w26 = (17/200)*a_root*mu*w2*ca.cos(phi_2 + w24)
    w27 = (3/40)*a_root*mu*w2*ca.cos(phi_3 + w24)
    w28 = (13/200)*a_root*mu*w2*ca.cos(phi_4 + w24)
    w29 = (11/200)*a_root*mu*w2*ca.cos(phi_5 + w24)
    w30 = (9/200)*a_root*mu*w2*ca.cos(phi_6 + w24)
    w31 = (7/200)*a_root*mu*w2*ca.cos(phi_7 + w24)
    w32 = (1/40)*a_root*mu*w2*ca.cos(phi_8 + w24)
    w33 = (3/200)*a_root*mu*w2*ca.cos(phi_9 + w24)
    w34 = (1/200)*a_root*mu*w2*ca.cos(phi_10 + w24)
    w35 = l_probe**3
    w36 = -phi_2
    w37 = (17/2000)*mu*w35*ca.cos(phi_1 + w36)
    w38 = -phi_3
    w39 = (3/400)*mu*w35*ca.cos(phi_1 + w38)
    w40 = -phi_4
    w41 = (13/2000)*mu*w35*ca.cos(phi_1 + w40)
    w42 = -phi_5
    w43 = (11/2000)*mu*w35*ca.cos(phi_1 + w42)
    w44 = -phi_6
    w45 = (9/2000)*mu*w35*ca.cos(phi_1 + w44)
    w46 = -phi_7
    w47 = (7/2000)*mu*w35*ca.cos(phi_1 + w46)
    w48 = -phi_8
    w49 = (1/400)*mu*w35*ca.cos(phi_1 + w48)
    w50 = -phi_9
    w51 = (3/2000)*mu*w35*ca.cos(phi_1 + w50)
    w52 = (1/2000)*mu*w35*ca.cos(phi_1 - phi_10)
    w53 = (3/400)*mu*w35*ca.cos(phi_2 + w38)
    w54 = (13/2000)*mu*w35*ca.cos(phi_2 + w40)
    w55 = (11/2000)*mu*w35*ca.cos(phi_2 + w42)
    w56 = (9/2000)*mu*w35*ca.cos(phi_2 + w44)
    w57 = (7/2000)*mu*w35*ca.cos(phi_2 + w46)
    w58 = (1/400)*mu*w35*ca.cos(phi_2 + w48)
    w59 = (3/2000)*mu*w35*ca.cos(phi_2 + w50)
    w60 = (1/2000)*mu*w35*ca.cos(phi_10 + w36)
    w61 = (13/2000)*mu*w35*ca.cos(phi_3 + w40)
    w62 = (11/2000)*mu*w35*ca.cos(phi_3 + w42)
    w63 = (9/2000)*mu*w35*ca.cos(phi_3 + w44)
    w64 = (7/2000)*mu*w35*ca.cos(phi_3 + w46)
    w65 = (1/400)*mu*w35*ca.cos(phi_3 + w48)
    w66 = (3/2000)*mu*w35*ca.cos(phi_3 + w50)
    w67 = (1/2000)*mu*w35*ca.cos(phi_10 + w38)
    w68 = (11/2000)*mu*w35*ca.cos(phi_4 + w42)
    w69 = (9/2000)*mu*w35*ca.cos(phi_4 + w44)
    w70 = (7/2000)*mu*w35*ca.cos(phi_4 + w46)
    w71 = (1/400)*mu*w35*ca.cos(phi_4 + w48)
    w72 = (3/2000)*mu*w35*ca.cos(phi_4 + w50)
    w73 = (1/2000)*mu*w35*ca.cos(phi_10 + w40)
    w74 = (9/2000)*mu*w35*ca.cos(phi_5 + w44)
    w75 = (7/2000)*mu*w35*ca.cos(phi_5 + w46)
    w76 = (1/400)*mu*w35*ca.cos(phi_5 + w48)
    w77 = (3/2000)*mu*w35*ca.cos(phi_5 + w50)
    w78 = (1/2000)*mu*w35*ca.cos(phi_10 + w42)
    w79 = (7/2000)*mu*w35*ca.cos(phi_6 + w46)
    w80 = (1/400)*mu*w35*ca.cos(phi_6 + w48)
    w81 = (3/2000)*mu*w35*ca.cos(phi_6 + w50)
    w82 = (1/2000)*mu*w35*ca.cos(phi_10 + w44)
    w83 = (1/400)*mu*w35*ca.cos(phi_7 + w48)
    w84 = (3/2000)*mu*w35*ca.cos(phi_7 + w50)
    w85 = (1/2000)*mu*w35*ca.cos(phi_10 + w46)
    w86 = (3/2000)*mu*w35*ca.cos(phi_8 + w50)
    w87 = (1/2000)*mu*w35*ca.cos(phi_10 + w48)
    w88 = (1/2000)*mu*w35*ca.cos(phi_10 + w50)
    out_M = ca.SX(ca.Sparsity.triplet(16, 16, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 14, 15]), ca.vertcat(
        w0,
        w1,
        w3,
        w4,
        w5,
        w6,
        w7,
        w8,
        w9,
        w10,
        w11,
        w12,
        w0,
        w13,
        w14,
        w15,
        w16,
        w17,
        w18,
        w19,
        w20,
        w21,
        w22,
        w23,
        w1,
        w13,
        J_tug + l_probe*mu*(a_root**2),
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
        w3,
        w14,
        w25,
        (7/750)*mu*w35,
        w37,
        w39,
        w41,
        w43,
        w45,
        w47,
        w49,
        w51,
        w52,
        w4,
        w15,
        w26,
        w37,
        (1/120)*mu*w35,
        w53,
        w54,
        w55,
        w56,
        w57,
        w58,
        w59,
        w60,
        w5,
        w16,
        w27,
        w39,
        w53,
        (11/1500)*mu*w35,
        w61,
        w62,
        w63,
        w64,
        w65,
        w66,
        w67,
        w6,
        w17,
        w28,
        w41,
        w54,
        w61,
        (19/3000)*mu*w35,
        w68,
        w69,
        w70,
        w71,
        w72,
        w73,
        w7,
        w18,
        w29,
        w43,
        w55,
        w62,
        w68,
        (2/375)*mu*w35,
        w74,
        w75,
        w76,
        w77,
        w78,
        w8,
        w19,
        w30,
        w45,
        w56,
        w63,
        w69,
        w74,
        (13/3000)*mu*w35,
        w79,
        w80,
        w81,
        w82,
        w9,
        w20,
        w31,
        w47,
        w57,
        w64,
        w70,
        w75,
        w79,
        (1/300)*mu*w35,
        w83,
        w84,
        w85,
        w10,
        w21,
        w32,
        w49,
        w58,
        w65,
        w71,
        w76,
        w80,
        w83,
        (7/3000)*mu*w35,
        w86,
        w87,
        w11,
        w22,
        w33,
        w51,
        w59,
        w66,
        w72,
        w77,
        w81,
        w84,
        w86,
        (1/750)*mu*w35,
        w88,
        w12,
        w23,
        w34,
        w52,
        w60,
        w67,
        w73,
        w78,
        w82,
        w85,
        w87,
        w88,
        (1/3000)*mu*w35,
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
    w17 = phi_10 + w14
    w18 = ca.sin(w17)
    w19 = phi_2 + w14
    w20 = ca.sin(w19)
    w21 = phi_3 + w14
    w22 = ca.sin(w21)
    w23 = phi_4 + w14
    w24 = ca.sin(w23)
    w25 = phi_5 + w14
    w26 = ca.sin(w25)
    w27 = phi_6 + w14
    w28 = ca.sin(w27)
    w29 = phi_7 + w14
    w30 = ca.sin(w29)
    w31 = phi_8 + w14
    w32 = ca.sin(w31)
    w33 = phi_9 + w14
    w34 = ca.sin(w33)
    w35 = ca.cos(w10)
    w36 = a_root*w35
    w37 = w12*w4
    w38 = -(y_debris - y_tug)*w6
    w39 = ca.cos(w15)
    w40 = (1/10)*l_probe*w39
    w41 = ca.cos(w17)
    w42 = (1/10)*l_probe*w41
    w43 = ca.cos(w19)
    w44 = (1/10)*l_probe*w43
    w45 = ca.cos(w21)
    w46 = (1/10)*l_probe*w45
    w47 = ca.cos(w23)
    w48 = (1/10)*l_probe*w47
    w49 = ca.cos(w25)
    w50 = (1/10)*l_probe*w49
    w51 = ca.cos(w27)
    w52 = (1/10)*l_probe*w51
    w53 = ca.cos(w29)
    w54 = (1/10)*l_probe*w53
    w55 = ca.cos(w31)
    w56 = (1/10)*l_probe*w55
    w57 = ca.cos(w33)
    w58 = (1/10)*l_probe*w57
    w59 = w0*(w1 + w36 + w37 + w38 + w40 + w42 + w44 + w46 + w48 + w50 + w52 + w54 + w56 + w58)/w2
    w60 = R_throat + a_root*w11 + w12*w6 - w13*w4 - (1/10)*l_probe*w16 - (1/10)*l_probe*w18 - (1/10)*l_probe*w20 - (1/10)*l_probe*w22 - (1/10)*l_probe*w24 - (1/10)*l_probe*w26 - (1/10)*l_probe*w28 - (1/10)*l_probe*w30 - (1/10)*l_probe*w32 - (1/10)*l_probe*w34 + w59
    w61 = -r_tip
    w62 = -(1/10)*l_probe*w3*w0*w18
    w63 = w62 - (1/10)*l_probe*w3*w2*w41
    w64 = -(1/10)*l_probe*w3*w0*w16
    w65 = w64 - (1/10)*l_probe*w3*w2*w39
    w66 = -(1/10)*l_probe*w3*w0*w20
    w67 = w66 - (1/10)*l_probe*w3*w2*w43
    w68 = -(1/10)*l_probe*w3*w0*w22
    w69 = w68 - (1/10)*l_probe*w3*w2*w45
    w70 = -(1/10)*l_probe*w3*w0*w24
    w71 = w70 - (1/10)*l_probe*w3*w2*w47
    w72 = -(1/10)*l_probe*w3*w0*w26
    w73 = w72 - (1/10)*l_probe*w3*w2*w49
    w74 = -(1/10)*l_probe*w3*w0*w28
    w75 = w74 - (1/10)*l_probe*w3*w2*w51
    w76 = -(1/10)*l_probe*w3*w0*w30
    w77 = w76 - (1/10)*l_probe*w3*w2*w53
    w78 = -(1/10)*l_probe*w3*w0*w32
    w79 = w78 - (1/10)*l_probe*w3*w2*w55
    w80 = -(1/10)*l_probe*w3*w0*w34
    w81 = w80 - (1/10)*l_probe*w3*w2*w57
    w82 = w13*w4
    w83 = -a_root*w11
    w84 = -w12*w6
    w85 = (1/10)*l_probe*w16
    w86 = (1/10)*l_probe*w18
    w87 = (1/10)*l_probe*w20
    w88 = (1/10)*l_probe*w22
    w89 = (1/10)*l_probe*w24
    w90 = (1/10)*l_probe*w26
    w91 = (1/10)*l_probe*w28
    w92 = (1/10)*l_probe*w30
    w93 = (1/10)*l_probe*w32
    w94 = (1/10)*l_probe*w34
    w95 = w82 + w83 + w84 + w85 + w86 + w87 + w88 + w89 + w90 + w91 + w92 + w93 + w94
    w96 = w3*w0*w95
    w97 = (x_debris - x_tug)*w4 - a_root*w35 - w13*w6 - (1/10)*l_probe*w39 - (1/10)*l_probe*w41 - (1/10)*l_probe*w43 - (1/10)*l_probe*w45 - (1/10)*l_probe*w47 - (1/10)*l_probe*w49 - (1/10)*l_probe*w51 - (1/10)*l_probe*w53 - (1/10)*l_probe*w55 - (1/10)*l_probe*w57
    w98 = w96 - w3*w2*w97
    w99 = a_root*w3*w0*w11
    w100 = w99 - a_root*w3*w2*w35
    w101 = -w3*w0*w4
    w102 = -w3*w2*w6
    w103 = w101 + w102
    w104 = w3*w2*w4
    w105 = -w3*w0*w6
    w106 = w104 + w105
    w107 = w3*w0*w6
    w108 = -w3*w2*w4
    w109 = w107 + w108
    w110 = w36 + w37 + w38 + w40 + w42 + w44 + w46 + w48 + w50 + w52 + w54 + w56 + w58
    w111 = ca.if_else(ca.logic_and((d_exit >= w110), (d_throat <= w110)), 1, 0)
    w112 = ca.if_else((r_tip - w3*w2*w60 > 0), ca.fmax(0, -c_N*(w61 + w3*w2*w60) - k_N*(phi_10_dot*w63 + phi_1_dot*w65 + phi_2_dot*w67 + phi_3_dot*w69 + phi_4_dot*w71 + phi_5_dot*w73 + phi_6_dot*w75 + phi_7_dot*w77 + phi_8_dot*w79 + phi_9_dot*w81 + theta_debris_dot*w98 + theta_tug_dot*w100 + x_debris_dot*w103 + x_tug_dot*w8 + y_debris_dot*w106 + y_tug_dot*w109))*w111, 0)
    w113 = w5 + w102
    w114 = R_throat + w82 + w83 + w84 + w85 + w86 + w87 + w88 + w89 + w90 + w91 + w92 + w93 + w94 + w59
    w115 = w62 + (1/10)*l_probe*w3*w2*w41
    w116 = w64 + (1/10)*l_probe*w3*w2*w39
    w117 = w66 + (1/10)*l_probe*w3*w2*w43
    w118 = w68 + (1/10)*l_probe*w3*w2*w45
    w119 = w70 + (1/10)*l_probe*w3*w2*w47
    w120 = w72 + (1/10)*l_probe*w3*w2*w49
    w121 = w74 + (1/10)*l_probe*w3*w2*w51
    w122 = w76 + (1/10)*l_probe*w3*w2*w53
    w123 = w78 + (1/10)*l_probe*w3*w2*w55
    w124 = w80 + (1/10)*l_probe*w3*w2*w57
    w125 = w96 + w3*w2*w97
    w126 = w99 + a_root*w3*w2*w35
    w127 = w7 + w101
    w128 = w105 + w108
    w129 = w107 + w104
    w130 = ca.if_else((r_tip - w3*w2*w114 > 0), ca.fmax(0, -c_N*(w61 + w3*w2*w114) - k_N*(phi_10_dot*w115 + phi_1_dot*w116 + phi_2_dot*w117 + phi_3_dot*w118 + phi_4_dot*w119 + phi_5_dot*w120 + phi_6_dot*w121 + phi_7_dot*w122 + phi_8_dot*w123 + phi_9_dot*w124 + theta_debris_dot*w125 + theta_tug_dot*w126 + x_debris_dot*w127 + x_tug_dot*w113 + y_debris_dot*w128 + y_tug_dot*w129))*w111, 0)
    w131 = 1/v_slip
    w132 = -(1/10)*l_probe*w3*w2*w18
    w133 = -(1/10)*l_probe*w3*w0*w41 + w132
    w134 = -(1/10)*l_probe*w3*w2*w16
    w135 = -(1/10)*l_probe*w3*w0*w39 + w134
    w136 = -(1/10)*l_probe*w3*w2*w20
    w137 = -(1/10)*l_probe*w3*w0*w43 + w136
    w138 = -(1/10)*l_probe*w3*w2*w22
    w139 = -(1/10)*l_probe*w3*w0*w45 + w138
    w140 = -(1/10)*l_probe*w3*w2*w24
    w141 = -(1/10)*l_probe*w3*w0*w47 + w140
    w142 = -(1/10)*l_probe*w3*w2*w26
    w143 = -(1/10)*l_probe*w3*w0*w49 + w142
    w144 = -(1/10)*l_probe*w3*w2*w28
    w145 = -(1/10)*l_probe*w3*w0*w51 + w144
    w146 = -(1/10)*l_probe*w3*w2*w30
    w147 = -(1/10)*l_probe*w3*w0*w53 + w146
    w148 = -(1/10)*l_probe*w3*w2*w32
    w149 = -(1/10)*l_probe*w3*w0*w55 + w148
    w150 = -(1/10)*l_probe*w3*w2*w34
    w151 = -(1/10)*l_probe*w3*w0*w57 + w150
    w152 = w3*w2*w95
    w153 = w152 - w3*w0*w97
    w154 = a_root*w3*w2*w11
    w155 = w154 - a_root*w3*w0*w35
    w156 = ca.tanh(w131*(phi_10_dot*w133 + phi_1_dot*w135 + phi_2_dot*w137 + phi_3_dot*w139 + phi_4_dot*w141 + phi_5_dot*w143 + phi_6_dot*w145 + phi_7_dot*w147 + phi_8_dot*w149 + phi_9_dot*w151 + theta_debris_dot*w153 + theta_tug_dot*w155 + x_debris_dot*w128 + x_tug_dot*w129 + y_debris_dot*w113 + y_tug_dot*w127))
    w157 = w132 + (1/10)*l_probe*w3*w0*w41
    w158 = w134 + (1/10)*l_probe*w3*w0*w39
    w159 = w136 + (1/10)*l_probe*w3*w0*w43
    w160 = w138 + (1/10)*l_probe*w3*w0*w45
    w161 = w140 + (1/10)*l_probe*w3*w0*w47
    w162 = w142 + (1/10)*l_probe*w3*w0*w49
    w163 = w144 + (1/10)*l_probe*w3*w0*w51
    w164 = w146 + (1/10)*l_probe*w3*w0*w53
    w165 = w148 + (1/10)*l_probe*w3*w0*w55
    w166 = w150 + (1/10)*l_probe*w3*w0*w57
    w167 = w3*w0*w97 + w152
    w168 = a_root*w3*w0*w35 + w154
    w169 = ca.tanh(w131*(phi_10_dot*w157 + phi_1_dot*w158 + phi_2_dot*w159 + phi_3_dot*w160 + phi_4_dot*w161 + phi_5_dot*w162 + phi_6_dot*w163 + phi_7_dot*w164 + phi_8_dot*w165 + phi_9_dot*w166 + theta_debris_dot*w167 + theta_tug_dot*w168 + x_debris_dot*w109 + x_tug_dot*w106 + y_debris_dot*w103 + y_tug_dot*w8))
    w170 = l_probe**2
    w171 = phi_8_dot**2
    w172 = phi_10_dot**2
    w173 = phi_3_dot**2
    w174 = phi_9_dot**2
    w175 = phi_7_dot**2
    w176 = phi_6_dot**2
    w177 = phi_5_dot**2
    w178 = phi_4_dot**2
    w179 = phi_2_dot**2
    w180 = phi_1_dot**2
    w181 = theta_tug_dot**2
    w182 = 1/l_probe
    w183 = phi_1_dot - theta_tug_dot
    w184 = phi_1 + w9
    w185 = ca.sin(phi_8 + w9)
    w186 = ca.sin(phi_10 + w9)
    w187 = ca.sin(phi_3 + w9)
    w188 = ca.sin(phi_9 + w9)
    w189 = ca.sin(phi_7 + w9)
    w190 = ca.sin(phi_6 + w9)
    w191 = ca.sin(phi_5 + w9)
    w192 = ca.sin(phi_4 + w9)
    w193 = ca.sin(phi_2 + w9)
    w194 = ca.sin(w184)
    w195 = phi_2_dot - phi_1_dot
    w196 = phi_2 - phi_1
    w197 = l_probe**3
    w198 = -phi_2
    w199 = ca.sin(phi_1 + w198)
    w200 = -phi_4
    w201 = ca.sin(phi_1 + w200)
    w202 = -phi_5
    w203 = ca.sin(phi_1 + w202)
    w204 = -phi_6
    w205 = ca.sin(phi_1 + w204)
    w206 = -phi_7
    w207 = ca.sin(phi_1 + w206)
    w208 = -phi_3
    w209 = ca.sin(phi_1 + w208)
    w210 = -phi_9
    w211 = ca.sin(phi_1 + w210)
    w212 = -phi_8
    w213 = ca.sin(phi_1 + w212)
    w214 = ca.sin(phi_1 - phi_10)
    w215 = phi_3_dot - phi_2_dot
    w216 = phi_3 + w198
    w217 = ca.sin(phi_2 + w200)
    w218 = ca.sin(phi_2 + w202)
    w219 = ca.sin(phi_2 + w204)
    w220 = ca.sin(phi_2 + w206)
    w221 = ca.sin(phi_2 + w208)
    w222 = ca.sin(phi_2 + w210)
    w223 = ca.sin(phi_2 + w212)
    w224 = ca.sin(phi_10 + w198)
    w225 = phi_4_dot - phi_3_dot
    w226 = phi_4 + w208
    w227 = ca.sin(phi_3 + w200)
    w228 = ca.sin(phi_3 + w202)
    w229 = ca.sin(phi_3 + w204)
    w230 = ca.sin(phi_3 + w206)
    w231 = ca.sin(phi_3 + w210)
    w232 = ca.sin(phi_3 + w212)
    w233 = ca.sin(phi_10 + w208)
    w234 = phi_5_dot - phi_4_dot
    w235 = phi_5 + w200
    w236 = ca.sin(phi_4 + w202)
    w237 = ca.sin(phi_4 + w204)
    w238 = ca.sin(phi_4 + w206)
    w239 = ca.sin(phi_4 + w210)
    w240 = ca.sin(phi_4 + w212)
    w241 = ca.sin(phi_10 + w200)
    w242 = phi_6_dot - phi_5_dot
    w243 = phi_6 + w202
    w244 = ca.sin(phi_5 + w204)
    w245 = ca.sin(phi_5 + w206)
    w246 = ca.sin(phi_5 + w210)
    w247 = ca.sin(phi_5 + w212)
    w248 = ca.sin(phi_10 + w202)
    w249 = phi_7_dot - phi_6_dot
    w250 = phi_7 + w204
    w251 = ca.sin(phi_6 + w206)
    w252 = ca.sin(phi_6 + w210)
    w253 = ca.sin(phi_6 + w212)
    w254 = ca.sin(phi_10 + w204)
    w255 = phi_8_dot - phi_7_dot
    w256 = phi_8 + w206
    w257 = ca.sin(phi_7 + w210)
    w258 = ca.sin(phi_7 + w212)
    w259 = ca.sin(phi_10 + w206)
    w260 = phi_9_dot - phi_8_dot
    w261 = phi_9 + w212
    w262 = ca.sin(phi_8 + w210)
    w263 = ca.sin(phi_10 + w212)
    w264 = phi_10_dot - phi_9_dot
    w265 = phi_10 + w210
    w266 = ca.sin(w265)
    out_F = ca.SX(ca.Sparsity.triplet(16, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w112 + w113*w130 - mu_f*w129*w130*w156 - mu_f*w106*w112*w169 + (1/40)*mu*w170*w171*ca.cos(phi_8) + (1/200)*mu*w170*w172*ca.cos(phi_10) + (3/40)*mu*w170*w173*ca.cos(phi_3) + (3/200)*mu*w170*w174*ca.cos(phi_9) + (7/200)*mu*w170*w175*ca.cos(phi_7) + (9/200)*mu*w170*w176*ca.cos(phi_6) + (11/200)*mu*w170*w177*ca.cos(phi_5) + (13/200)*mu*w170*w178*ca.cos(phi_4) + (17/200)*mu*w170*w179*ca.cos(phi_2) + (19/200)*mu*w170*w180*ca.cos(phi_1) + a_root*l_probe*mu*w181*ca.cos(theta_tug),
        w129*w130 + w109*w112 - mu_f*w8*w112*w169 - mu_f*w127*w130*w156 + (1/40)*mu*w170*w171*ca.sin(phi_8) + (1/200)*mu*w170*w172*ca.sin(phi_10) + (3/40)*mu*w170*w173*ca.sin(phi_3) + (3/200)*mu*w170*w174*ca.sin(phi_9) + (7/200)*mu*w170*w175*ca.sin(phi_7) + (9/200)*mu*w170*w176*ca.sin(phi_6) + (11/200)*mu*w170*w177*ca.sin(phi_5) + (13/200)*mu*w170*w178*ca.sin(phi_4) + (17/200)*mu*w170*w179*ca.sin(phi_2) + (19/200)*mu*w170*w180*ca.sin(phi_1) + a_root*l_probe*mu*w181*ca.sin(theta_tug),
        w126*w130 + w100*w112 + 10*D_bend*w182*w183 + 10*EJ*w182*w184 - mu_f*w168*w112*w169 - mu_f*w155*w130*w156 + (1/40)*a_root*mu*w170*w171*w185 + (1/200)*a_root*mu*w170*w172*w186 + (3/40)*a_root*mu*w170*w173*w187 + (3/200)*a_root*mu*w170*w174*w188 + (7/200)*a_root*mu*w170*w175*w189 + (9/200)*a_root*mu*w170*w176*w190 + (11/200)*a_root*mu*w170*w177*w191 + (13/200)*a_root*mu*w170*w178*w192 + (17/200)*a_root*mu*w170*w179*w193 + (19/200)*a_root*mu*w170*w180*w194,
        w65*w112 + w116*w130 - 10*D_bend*w182*w183 - 10*EJ*w182*w184 + 10*D_bend*w182*w195 + 10*EJ*w182*w196 - mu_f*w135*w130*w156 - mu_f*w158*w112*w169 - (17/2000)*mu*w197*w179*w199 - (13/2000)*mu*w197*w178*w201 - (11/2000)*mu*w197*w177*w203 - (9/2000)*mu*w197*w176*w205 - (7/2000)*mu*w197*w175*w207 - (3/400)*mu*w197*w173*w209 - (3/2000)*mu*w197*w174*w211 - (1/400)*mu*w197*w171*w213 - (1/2000)*mu*w197*w172*w214 - (19/200)*a_root*mu*w170*w181*w194,
        w67*w112 + w117*w130 - 10*D_bend*w182*w195 - 10*EJ*w182*w196 + 10*D_bend*w182*w215 + 10*EJ*w182*w216 - mu_f*w137*w130*w156 - mu_f*w159*w112*w169 - (13/2000)*mu*w197*w178*w217 - (11/2000)*mu*w197*w177*w218 - (9/2000)*mu*w197*w176*w219 - (7/2000)*mu*w197*w175*w220 - (3/400)*mu*w197*w173*w221 - (3/2000)*mu*w197*w174*w222 - (1/400)*mu*w197*w171*w223 + (1/2000)*mu*w197*w172*w224 + (17/2000)*mu*w197*w180*w199 - (17/200)*a_root*mu*w170*w181*w193,
        w69*w112 + w118*w130 - 10*D_bend*w182*w215 - 10*EJ*w182*w216 + 10*D_bend*w182*w225 + 10*EJ*w182*w226 - mu_f*w139*w130*w156 - mu_f*w160*w112*w169 - (13/2000)*mu*w197*w178*w227 - (11/2000)*mu*w197*w177*w228 - (9/2000)*mu*w197*w176*w229 - (7/2000)*mu*w197*w175*w230 - (3/2000)*mu*w197*w174*w231 - (1/400)*mu*w197*w171*w232 + (1/2000)*mu*w197*w172*w233 + (3/400)*mu*w197*w180*w209 + (3/400)*mu*w197*w179*w221 - (3/40)*a_root*mu*w170*w181*w187,
        w71*w112 + w119*w130 - 10*D_bend*w182*w225 - 10*EJ*w182*w226 + 10*D_bend*w182*w234 + 10*EJ*w182*w235 - mu_f*w141*w130*w156 - mu_f*w161*w112*w169 - (11/2000)*mu*w197*w177*w236 - (9/2000)*mu*w197*w176*w237 - (7/2000)*mu*w197*w175*w238 - (3/2000)*mu*w197*w174*w239 - (1/400)*mu*w197*w171*w240 + (1/2000)*mu*w197*w172*w241 + (13/2000)*mu*w197*w180*w201 + (13/2000)*mu*w197*w179*w217 + (13/2000)*mu*w197*w173*w227 - (13/200)*a_root*mu*w170*w181*w192,
        w73*w112 + w120*w130 - 10*D_bend*w182*w234 - 10*EJ*w182*w235 + 10*D_bend*w182*w242 + 10*EJ*w182*w243 - mu_f*w143*w130*w156 - mu_f*w162*w112*w169 - (9/2000)*mu*w197*w176*w244 - (7/2000)*mu*w197*w175*w245 - (3/2000)*mu*w197*w174*w246 - (1/400)*mu*w197*w171*w247 + (1/2000)*mu*w197*w172*w248 + (11/2000)*mu*w197*w180*w203 + (11/2000)*mu*w197*w179*w218 + (11/2000)*mu*w197*w173*w228 + (11/2000)*mu*w197*w178*w236 - (11/200)*a_root*mu*w170*w181*w191,
        w75*w112 + w121*w130 - 10*D_bend*w182*w242 - 10*EJ*w182*w243 + 10*D_bend*w182*w249 + 10*EJ*w182*w250 - mu_f*w145*w130*w156 - mu_f*w163*w112*w169 - (7/2000)*mu*w197*w175*w251 - (3/2000)*mu*w197*w174*w252 - (1/400)*mu*w197*w171*w253 + (1/2000)*mu*w197*w172*w254 + (9/2000)*mu*w197*w180*w205 + (9/2000)*mu*w197*w179*w219 + (9/2000)*mu*w197*w173*w229 + (9/2000)*mu*w197*w178*w237 + (9/2000)*mu*w197*w177*w244 - (9/200)*a_root*mu*w170*w181*w190,
        w77*w112 + w122*w130 - 10*D_bend*w182*w249 - 10*EJ*w182*w250 + 10*D_bend*w182*w255 + 10*EJ*w182*w256 - mu_f*w147*w130*w156 - mu_f*w164*w112*w169 - (3/2000)*mu*w197*w174*w257 - (1/400)*mu*w197*w171*w258 + (1/2000)*mu*w197*w172*w259 + (7/2000)*mu*w197*w180*w207 + (7/2000)*mu*w197*w179*w220 + (7/2000)*mu*w197*w173*w230 + (7/2000)*mu*w197*w178*w238 + (7/2000)*mu*w197*w177*w245 + (7/2000)*mu*w197*w176*w251 - (7/200)*a_root*mu*w170*w181*w189,
        w79*w112 + w123*w130 - 10*D_bend*w182*w255 - 10*EJ*w182*w256 + 10*D_bend*w182*w260 + 10*EJ*w182*w261 - mu_f*w149*w130*w156 - mu_f*w165*w112*w169 - (3/2000)*mu*w197*w174*w262 + (1/400)*mu*w197*w180*w213 + (1/400)*mu*w197*w179*w223 + (1/400)*mu*w197*w173*w232 + (1/400)*mu*w197*w178*w240 + (1/400)*mu*w197*w177*w247 + (1/400)*mu*w197*w176*w253 + (1/400)*mu*w197*w175*w258 + (1/2000)*mu*w197*w172*w263 - (1/40)*a_root*mu*w170*w181*w185,
        w81*w112 + w124*w130 - 10*D_bend*w182*w260 - 10*EJ*w182*w261 + 10*D_bend*w182*w264 + 10*EJ*w182*w265 - mu_f*w151*w130*w156 - mu_f*w166*w112*w169 + (1/2000)*mu*w197*w172*w266 + (3/2000)*mu*w197*w180*w211 + (3/2000)*mu*w197*w179*w222 + (3/2000)*mu*w197*w173*w231 + (3/2000)*mu*w197*w178*w239 + (3/2000)*mu*w197*w177*w246 + (3/2000)*mu*w197*w176*w252 + (3/2000)*mu*w197*w175*w257 + (3/2000)*mu*w197*w171*w262 - (3/200)*a_root*mu*w170*w181*w188,
        w63*w112 + w115*w130 - 10*D_bend*w182*w264 - 10*EJ*w182*w265 - mu_f*w133*w130*w156 - mu_f*w157*w112*w169 - (1/2000)*mu*w197*w179*w224 - (1/2000)*mu*w197*w173*w233 - (1/2000)*mu*w197*w178*w241 - (1/2000)*mu*w197*w177*w248 - (1/2000)*mu*w197*w176*w254 - (1/2000)*mu*w197*w175*w259 - (1/2000)*mu*w197*w171*w263 - (1/2000)*mu*w197*w174*w266 + (1/2000)*mu*w197*w180*w214 - (1/200)*a_root*mu*w170*w181*w186,
        w127*w130 + w103*w112 - mu_f*w109*w112*w169 - mu_f*w128*w130*w156,
        w106*w112 + w128*w130 - mu_f*w113*w130*w156 - mu_f*w103*w112*w169,
        w125*w130 + w98*w112 - mu_f*w167*w112*w169 - mu_f*w153*w130*w156,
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
    w0 = m_tug + l_probe*mu
    w1 = l_probe**3
    w2 = l_probe**2
    w3 = -phi_8
    w4 = -phi_2
    w5 = -phi_3
    w6 = -phi_4
    w7 = -phi_5
    w8 = -phi_6
    w9 = -phi_7
    w10 = -phi_9
    w11 = phi_10 + w10
    w12 = -theta_tug
    w13 = phi_1 + w12
    w14 = 1/l_probe
    w15 = R_exit - R_throat
    w16 = -d_throat
    w17 = d_exit + w16
    w18 = 1/ca.sqrt(w15**2 + w17**2)
    w19 = theta_debris + w12
    w20 = ca.sin(w19)
    w21 = x_tug - x_debris
    w22 = ca.sin(theta_debris)
    w23 = y_tug - y_debris
    w24 = ca.cos(theta_debris)
    w25 = -theta_debris
    w26 = phi_1 + w25
    w27 = ca.sin(w26)
    w28 = phi_10 + w25
    w29 = ca.sin(w28)
    w30 = phi_2 + w25
    w31 = ca.sin(w30)
    w32 = phi_3 + w25
    w33 = ca.sin(w32)
    w34 = phi_4 + w25
    w35 = ca.sin(w34)
    w36 = phi_5 + w25
    w37 = ca.sin(w36)
    w38 = phi_6 + w25
    w39 = ca.sin(w38)
    w40 = phi_7 + w25
    w41 = ca.sin(w40)
    w42 = phi_8 + w25
    w43 = ca.sin(w42)
    w44 = phi_9 + w25
    w45 = ca.sin(w44)
    w46 = a_root*ca.cos(w19)
    w47 = w21*w24
    w48 = -(y_debris - y_tug)*w22
    w49 = (1/10)*l_probe*ca.cos(w26)
    w50 = (1/10)*l_probe*ca.cos(w28)
    w51 = (1/10)*l_probe*ca.cos(w30)
    w52 = (1/10)*l_probe*ca.cos(w32)
    w53 = (1/10)*l_probe*ca.cos(w34)
    w54 = (1/10)*l_probe*ca.cos(w36)
    w55 = (1/10)*l_probe*ca.cos(w38)
    w56 = (1/10)*l_probe*ca.cos(w40)
    w57 = (1/10)*l_probe*ca.cos(w42)
    w58 = (1/10)*l_probe*ca.cos(w44)
    w59 = w15*(w16 + w46 + w47 + w48 + w49 + w50 + w51 + w52 + w53 + w54 + w55 + w56 + w57 + w58)/w17
    w60 = R_throat + a_root*w20 + w21*w22 - w23*w24 - (1/10)*l_probe*w27 - (1/10)*l_probe*w29 - (1/10)*l_probe*w31 - (1/10)*l_probe*w33 - (1/10)*l_probe*w35 - (1/10)*l_probe*w37 - (1/10)*l_probe*w39 - (1/10)*l_probe*w41 - (1/10)*l_probe*w43 - (1/10)*l_probe*w45 + w59
    w61 = -r_tip
    w62 = w46 + w47 + w48 + w49 + w50 + w51 + w52 + w53 + w54 + w55 + w56 + w57 + w58
    w63 = ca.if_else(ca.logic_and((d_exit >= w62), (d_throat <= w62)), 1, 0)
    w64 = R_throat + w23*w24 - a_root*w20 - w21*w22 + (1/10)*l_probe*w27 + (1/10)*l_probe*w29 + (1/10)*l_probe*w31 + (1/10)*l_probe*w33 + (1/10)*l_probe*w35 + (1/10)*l_probe*w37 + (1/10)*l_probe*w39 + (1/10)*l_probe*w41 + (1/10)*l_probe*w43 + (1/10)*l_probe*w45 + w59
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(theta_tug_dot**2)*(J_tug + l_probe*mu*(a_root**2)) + (1/2)*(x_tug_dot**2)*w0 + (1/2)*(y_tug_dot**2)*w0 + (1/240)*mu*w1*(phi_2_dot**2) + (1/375)*mu*w1*(phi_5_dot**2) + (1/600)*mu*w1*(phi_7_dot**2) + (1/1500)*mu*w1*(phi_9_dot**2) + (1/6000)*mu*w1*(phi_10_dot**2) + (7/1500)*mu*w1*(phi_1_dot**2) + (7/6000)*mu*w1*(phi_8_dot**2) + (11/3000)*mu*w1*(phi_3_dot**2) + (13/6000)*mu*w1*(phi_6_dot**2) + (19/6000)*mu*w1*(phi_4_dot**2) - (19/200)*mu*phi_1_dot*x_tug_dot*w2*ca.sin(phi_1) - (17/200)*mu*phi_2_dot*x_tug_dot*w2*ca.sin(phi_2) - (13/200)*mu*phi_4_dot*x_tug_dot*w2*ca.sin(phi_4) - (11/200)*mu*phi_5_dot*x_tug_dot*w2*ca.sin(phi_5) - (9/200)*mu*phi_6_dot*x_tug_dot*w2*ca.sin(phi_6) - (7/200)*mu*phi_7_dot*x_tug_dot*w2*ca.sin(phi_7) - (3/40)*mu*phi_3_dot*x_tug_dot*w2*ca.sin(phi_3) - (3/200)*mu*phi_9_dot*x_tug_dot*w2*ca.sin(phi_9) - (1/40)*mu*phi_8_dot*x_tug_dot*w2*ca.sin(phi_8) - (1/200)*mu*phi_10_dot*x_tug_dot*w2*ca.sin(phi_10) + (1/40)*mu*phi_8_dot*y_tug_dot*w2*ca.cos(phi_8) + (1/200)*mu*phi_10_dot*y_tug_dot*w2*ca.cos(phi_10) + (1/400)*mu*phi_1_dot*phi_8_dot*w1*ca.cos(phi_1 + w3) + (1/400)*mu*phi_2_dot*phi_8_dot*w1*ca.cos(phi_2 + w3) + (1/400)*mu*phi_3_dot*phi_8_dot*w1*ca.cos(phi_3 + w3) + (1/400)*mu*phi_4_dot*phi_8_dot*w1*ca.cos(phi_4 + w3) + (1/400)*mu*phi_5_dot*phi_8_dot*w1*ca.cos(phi_5 + w3) + (1/400)*mu*phi_6_dot*phi_8_dot*w1*ca.cos(phi_6 + w3) + (1/400)*mu*phi_7_dot*phi_8_dot*w1*ca.cos(phi_7 + w3) + (1/2000)*mu*phi_10_dot*phi_1_dot*w1*ca.cos(phi_1 - phi_10) + (1/2000)*mu*phi_10_dot*phi_2_dot*w1*ca.cos(phi_10 + w4) + (1/2000)*mu*phi_10_dot*phi_3_dot*w1*ca.cos(phi_10 + w5) + (1/2000)*mu*phi_10_dot*phi_4_dot*w1*ca.cos(phi_10 + w6) + (1/2000)*mu*phi_10_dot*phi_5_dot*w1*ca.cos(phi_10 + w7) + (1/2000)*mu*phi_10_dot*phi_6_dot*w1*ca.cos(phi_10 + w8) + (1/2000)*mu*phi_10_dot*phi_7_dot*w1*ca.cos(phi_10 + w9) + (1/2000)*mu*phi_10_dot*phi_8_dot*w1*ca.cos(phi_10 + w3) + (1/2000)*mu*phi_10_dot*phi_9_dot*w1*ca.cos(w11) + (3/40)*mu*phi_3_dot*y_tug_dot*w2*ca.cos(phi_3) + (3/200)*mu*phi_9_dot*y_tug_dot*w2*ca.cos(phi_9) + (3/400)*mu*phi_1_dot*phi_3_dot*w1*ca.cos(phi_1 + w5) + (3/400)*mu*phi_2_dot*phi_3_dot*w1*ca.cos(phi_2 + w5) + (3/2000)*mu*phi_1_dot*phi_9_dot*w1*ca.cos(phi_1 + w10) + (3/2000)*mu*phi_2_dot*phi_9_dot*w1*ca.cos(phi_2 + w10) + (3/2000)*mu*phi_3_dot*phi_9_dot*w1*ca.cos(phi_3 + w10) + (3/2000)*mu*phi_4_dot*phi_9_dot*w1*ca.cos(phi_4 + w10) + (3/2000)*mu*phi_5_dot*phi_9_dot*w1*ca.cos(phi_5 + w10) + (3/2000)*mu*phi_6_dot*phi_9_dot*w1*ca.cos(phi_6 + w10) + (3/2000)*mu*phi_7_dot*phi_9_dot*w1*ca.cos(phi_7 + w10) + (3/2000)*mu*phi_8_dot*phi_9_dot*w1*ca.cos(phi_8 + w10) + (7/200)*mu*phi_7_dot*y_tug_dot*w2*ca.cos(phi_7) + (7/2000)*mu*phi_1_dot*phi_7_dot*w1*ca.cos(phi_1 + w9) + (7/2000)*mu*phi_2_dot*phi_7_dot*w1*ca.cos(phi_2 + w9) + (7/2000)*mu*phi_3_dot*phi_7_dot*w1*ca.cos(phi_3 + w9) + (7/2000)*mu*phi_4_dot*phi_7_dot*w1*ca.cos(phi_4 + w9) + (7/2000)*mu*phi_5_dot*phi_7_dot*w1*ca.cos(phi_5 + w9) + (7/2000)*mu*phi_6_dot*phi_7_dot*w1*ca.cos(phi_6 + w9) + (9/200)*mu*phi_6_dot*y_tug_dot*w2*ca.cos(phi_6) + (9/2000)*mu*phi_1_dot*phi_6_dot*w1*ca.cos(phi_1 + w8) + (9/2000)*mu*phi_2_dot*phi_6_dot*w1*ca.cos(phi_2 + w8) + (9/2000)*mu*phi_3_dot*phi_6_dot*w1*ca.cos(phi_3 + w8) + (9/2000)*mu*phi_4_dot*phi_6_dot*w1*ca.cos(phi_4 + w8) + (9/2000)*mu*phi_5_dot*phi_6_dot*w1*ca.cos(phi_5 + w8) + (11/200)*mu*phi_5_dot*y_tug_dot*w2*ca.cos(phi_5) + (11/2000)*mu*phi_1_dot*phi_5_dot*w1*ca.cos(phi_1 + w7) + (11/2000)*mu*phi_2_dot*phi_5_dot*w1*ca.cos(phi_2 + w7) + (11/2000)*mu*phi_3_dot*phi_5_dot*w1*ca.cos(phi_3 + w7) + (11/2000)*mu*phi_4_dot*phi_5_dot*w1*ca.cos(phi_4 + w7) + (13/200)*mu*phi_4_dot*y_tug_dot*w2*ca.cos(phi_4) + (13/2000)*mu*phi_1_dot*phi_4_dot*w1*ca.cos(phi_1 + w6) + (13/2000)*mu*phi_2_dot*phi_4_dot*w1*ca.cos(phi_2 + w6) + (13/2000)*mu*phi_3_dot*phi_4_dot*w1*ca.cos(phi_3 + w6) + (17/200)*mu*phi_2_dot*y_tug_dot*w2*ca.cos(phi_2) + (17/2000)*mu*phi_1_dot*phi_2_dot*w1*ca.cos(phi_1 + w4) + (19/200)*mu*phi_1_dot*y_tug_dot*w2*ca.cos(phi_1) + a_root*l_probe*mu*theta_tug_dot*y_tug_dot*ca.cos(theta_tug) - a_root*l_probe*mu*theta_tug_dot*x_tug_dot*ca.sin(theta_tug) + (1/40)*a_root*mu*phi_8_dot*theta_tug_dot*w2*ca.cos(phi_8 + w12) + (1/200)*a_root*mu*phi_10_dot*theta_tug_dot*w2*ca.cos(phi_10 + w12) + (3/40)*a_root*mu*phi_3_dot*theta_tug_dot*w2*ca.cos(phi_3 + w12) + (3/200)*a_root*mu*phi_9_dot*theta_tug_dot*w2*ca.cos(phi_9 + w12) + (7/200)*a_root*mu*phi_7_dot*theta_tug_dot*w2*ca.cos(phi_7 + w12) + (9/200)*a_root*mu*phi_6_dot*theta_tug_dot*w2*ca.cos(phi_6 + w12) + (11/200)*a_root*mu*phi_5_dot*theta_tug_dot*w2*ca.cos(phi_5 + w12) + (13/200)*a_root*mu*phi_4_dot*theta_tug_dot*w2*ca.cos(phi_4 + w12) + (17/200)*a_root*mu*phi_2_dot*theta_tug_dot*w2*ca.cos(phi_2 + w12) + (19/200)*a_root*mu*phi_1_dot*theta_tug_dot*w2*ca.cos(w13),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        5*EJ*w14*(w13**2) + 5*EJ*w14*(w11**2) + 5*EJ*w14*((phi_2 - phi_1)**2) + 5*EJ*w14*((phi_3 + w4)**2) + 5*EJ*w14*((phi_4 + w5)**2) + 5*EJ*w14*((phi_5 + w6)**2) + 5*EJ*w14*((phi_6 + w7)**2) + 5*EJ*w14*((phi_7 + w8)**2) + 5*EJ*w14*((phi_8 + w9)**2) + 5*EJ*w14*((phi_9 + w3)**2),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w18*w17*w60 > 0), (1/2)*c_N*((w61 + w18*w17*w60)**2)*w63, 0) + ca.if_else((r_tip - w18*w17*w64 > 0), (1/2)*c_N*((w61 + w18*w17*w64)**2)*w63, 0),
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
    w0 = l_probe**2
    w1 = ca.sin(phi_1)
    w2 = ca.sin(phi_2)
    w3 = ca.sin(phi_4)
    w4 = ca.sin(phi_5)
    w5 = ca.sin(phi_6)
    w6 = ca.sin(phi_7)
    w7 = ca.sin(phi_3)
    w8 = ca.sin(phi_9)
    w9 = ca.sin(phi_8)
    w10 = ca.sin(phi_10)
    w11 = ca.sin(theta_tug)
    w12 = ca.cos(phi_8)
    w13 = ca.cos(phi_10)
    w14 = ca.cos(phi_3)
    w15 = ca.cos(phi_9)
    w16 = ca.cos(phi_7)
    w17 = ca.cos(phi_6)
    w18 = ca.cos(phi_5)
    w19 = ca.cos(phi_4)
    w20 = ca.cos(phi_2)
    w21 = ca.cos(phi_1)
    w22 = ca.cos(theta_tug)
    w23 = l_probe**3
    w24 = (1/400)*mu*phi_8_dot*w23
    w25 = -phi_8
    w26 = (1/2000)*mu*phi_10_dot*w23
    w27 = -phi_2
    w28 = -phi_3
    w29 = -phi_4
    w30 = -phi_5
    w31 = -phi_6
    w32 = -phi_7
    w33 = -phi_9
    w34 = (3/400)*mu*phi_3_dot*w23
    w35 = (3/2000)*mu*phi_9_dot*w23
    w36 = (7/2000)*mu*phi_7_dot*w23
    w37 = (9/2000)*mu*phi_6_dot*w23
    w38 = (11/2000)*mu*phi_5_dot*w23
    w39 = (13/2000)*mu*phi_4_dot*w23
    w40 = -theta_tug
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_tug*x_tug_dot + l_probe*mu*x_tug_dot - (19/200)*mu*phi_1_dot*w0*w1 - (17/200)*mu*phi_2_dot*w0*w2 - (13/200)*mu*phi_4_dot*w0*w3 - (11/200)*mu*phi_5_dot*w0*w4 - (9/200)*mu*phi_6_dot*w0*w5 - (7/200)*mu*phi_7_dot*w0*w6 - (3/40)*mu*phi_3_dot*w0*w7 - (3/200)*mu*phi_9_dot*w0*w8 - (1/40)*mu*phi_8_dot*w0*w9 - (1/200)*mu*phi_10_dot*w0*w10 - a_root*l_probe*mu*theta_tug_dot*w11,
        m_debris*y_debris_dot + m_tug*y_tug_dot + l_probe*mu*y_tug_dot + (1/40)*mu*phi_8_dot*w0*w12 + (1/200)*mu*phi_10_dot*w0*w13 + (3/40)*mu*phi_3_dot*w0*w14 + (3/200)*mu*phi_9_dot*w0*w15 + (7/200)*mu*phi_7_dot*w0*w16 + (9/200)*mu*phi_6_dot*w0*w17 + (11/200)*mu*phi_5_dot*w0*w18 + (13/200)*mu*phi_4_dot*w0*w19 + (17/200)*mu*phi_2_dot*w0*w20 + (19/200)*mu*phi_1_dot*w0*w21 + a_root*l_probe*mu*theta_tug_dot*w22,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + ((1/40)*mu*y_tug_dot*w0 + (1/40)*mu*phi_8_dot*x_tug*w0)*w12 + ((1/200)*mu*y_tug_dot*w0 + (1/200)*mu*phi_10_dot*x_tug*w0)*w13 + ((1/400)*mu*phi_1_dot*w23 + w24)*ca.cos(phi_1 + w25) + ((1/400)*mu*phi_2_dot*w23 + w24)*ca.cos(phi_2 + w25) + ((1/400)*mu*phi_3_dot*w23 + w24)*ca.cos(phi_3 + w25) + ((1/400)*mu*phi_4_dot*w23 + w24)*ca.cos(phi_4 + w25) + ((1/400)*mu*phi_5_dot*w23 + w24)*ca.cos(phi_5 + w25) + ((1/400)*mu*phi_6_dot*w23 + w24)*ca.cos(phi_6 + w25) + ((1/400)*mu*phi_7_dot*w23 + w24)*ca.cos(phi_7 + w25) + (w26 + (1/2000)*mu*phi_1_dot*w23)*ca.cos(phi_1 - phi_10) + (w26 + (1/2000)*mu*phi_2_dot*w23)*ca.cos(phi_10 + w27) + (w26 + (1/2000)*mu*phi_3_dot*w23)*ca.cos(phi_10 + w28) + (w26 + (1/2000)*mu*phi_4_dot*w23)*ca.cos(phi_10 + w29) + (w26 + (1/2000)*mu*phi_5_dot*w23)*ca.cos(phi_10 + w30) + (w26 + (1/2000)*mu*phi_6_dot*w23)*ca.cos(phi_10 + w31) + (w26 + (1/2000)*mu*phi_7_dot*w23)*ca.cos(phi_10 + w32) + (w26 + (1/2000)*mu*phi_8_dot*w23)*ca.cos(phi_10 + w25) + (w26 + (1/2000)*mu*phi_9_dot*w23)*ca.cos(phi_10 + w33) + ((3/40)*mu*y_tug_dot*w0 + (3/40)*mu*phi_3_dot*x_tug*w0)*w14 + ((3/200)*mu*y_tug_dot*w0 + (3/200)*mu*phi_9_dot*x_tug*w0)*w15 + ((3/400)*mu*phi_1_dot*w23 + w34)*ca.cos(phi_1 + w28) + ((3/400)*mu*phi_2_dot*w23 + w34)*ca.cos(phi_2 + w28) + ((3/2000)*mu*phi_1_dot*w23 + w35)*ca.cos(phi_1 + w33) + ((3/2000)*mu*phi_2_dot*w23 + w35)*ca.cos(phi_2 + w33) + ((3/2000)*mu*phi_3_dot*w23 + w35)*ca.cos(phi_3 + w33) + ((3/2000)*mu*phi_4_dot*w23 + w35)*ca.cos(phi_4 + w33) + ((3/2000)*mu*phi_5_dot*w23 + w35)*ca.cos(phi_5 + w33) + ((3/2000)*mu*phi_6_dot*w23 + w35)*ca.cos(phi_6 + w33) + ((3/2000)*mu*phi_7_dot*w23 + w35)*ca.cos(phi_7 + w33) + ((3/2000)*mu*phi_8_dot*w23 + w35)*ca.cos(phi_8 + w33) + ((7/200)*mu*y_tug_dot*w0 + (7/200)*mu*phi_7_dot*x_tug*w0)*w16 + ((7/2000)*mu*phi_1_dot*w23 + w36)*ca.cos(phi_1 + w32) + ((7/2000)*mu*phi_2_dot*w23 + w36)*ca.cos(phi_2 + w32) + ((7/2000)*mu*phi_3_dot*w23 + w36)*ca.cos(phi_3 + w32) + ((7/2000)*mu*phi_4_dot*w23 + w36)*ca.cos(phi_4 + w32) + ((7/2000)*mu*phi_5_dot*w23 + w36)*ca.cos(phi_5 + w32) + ((7/2000)*mu*phi_6_dot*w23 + w36)*ca.cos(phi_6 + w32) + ((9/200)*mu*y_tug_dot*w0 + (9/200)*mu*phi_6_dot*x_tug*w0)*w17 + ((9/2000)*mu*phi_1_dot*w23 + w37)*ca.cos(phi_1 + w31) + ((9/2000)*mu*phi_2_dot*w23 + w37)*ca.cos(phi_2 + w31) + ((9/2000)*mu*phi_3_dot*w23 + w37)*ca.cos(phi_3 + w31) + ((9/2000)*mu*phi_4_dot*w23 + w37)*ca.cos(phi_4 + w31) + ((9/2000)*mu*phi_5_dot*w23 + w37)*ca.cos(phi_5 + w31) + ((11/200)*mu*y_tug_dot*w0 + (11/200)*mu*phi_5_dot*x_tug*w0)*w18 + ((11/2000)*mu*phi_1_dot*w23 + w38)*ca.cos(phi_1 + w30) + ((11/2000)*mu*phi_2_dot*w23 + w38)*ca.cos(phi_2 + w30) + ((11/2000)*mu*phi_3_dot*w23 + w38)*ca.cos(phi_3 + w30) + ((11/2000)*mu*phi_4_dot*w23 + w38)*ca.cos(phi_4 + w30) + ((13/200)*mu*y_tug_dot*w0 + (13/200)*mu*phi_4_dot*x_tug*w0)*w19 + ((13/2000)*mu*phi_1_dot*w23 + w39)*ca.cos(phi_1 + w29) + ((13/2000)*mu*phi_2_dot*w23 + w39)*ca.cos(phi_2 + w29) + ((13/2000)*mu*phi_3_dot*w23 + w39)*ca.cos(phi_3 + w29) + ((17/200)*mu*y_tug_dot*w0 + (17/200)*mu*phi_2_dot*x_tug*w0)*w20 + ((17/2000)*mu*phi_1_dot*w23 + (17/2000)*mu*phi_2_dot*w23)*ca.cos(phi_1 + w27) + ((19/200)*mu*y_tug_dot*w0 + (19/200)*mu*phi_1_dot*x_tug*w0)*w21 + (a_root*l_probe*mu*y_tug_dot + a_root*l_probe*mu*theta_tug_dot*x_tug)*w22 + ((1/40)*a_root*mu*phi_8_dot*w0 + (1/40)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_8 + w40) + ((1/200)*a_root*mu*phi_10_dot*w0 + (1/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_10 + w40) + ((3/40)*a_root*mu*phi_3_dot*w0 + (3/40)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_3 + w40) + ((3/200)*a_root*mu*phi_9_dot*w0 + (3/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_9 + w40) + ((7/200)*a_root*mu*phi_7_dot*w0 + (7/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_7 + w40) + ((9/200)*a_root*mu*phi_6_dot*w0 + (9/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_6 + w40) + ((11/200)*a_root*mu*phi_5_dot*w0 + (11/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_5 + w40) + ((13/200)*a_root*mu*phi_4_dot*w0 + (13/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_4 + w40) + ((17/200)*a_root*mu*phi_2_dot*w0 + (17/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_2 + w40) + ((19/200)*a_root*mu*phi_1_dot*w0 + (19/200)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_1 + w40) - ((1/40)*mu*x_tug_dot*w0 - (1/40)*mu*phi_8_dot*y_tug*w0)*w9 - ((1/200)*mu*x_tug_dot*w0 - (1/200)*mu*phi_10_dot*y_tug*w0)*w10 - ((3/40)*mu*x_tug_dot*w0 - (3/40)*mu*phi_3_dot*y_tug*w0)*w7 - ((3/200)*mu*x_tug_dot*w0 - (3/200)*mu*phi_9_dot*y_tug*w0)*w8 - ((7/200)*mu*x_tug_dot*w0 - (7/200)*mu*phi_7_dot*y_tug*w0)*w6 - ((9/200)*mu*x_tug_dot*w0 - (9/200)*mu*phi_6_dot*y_tug*w0)*w5 - ((11/200)*mu*x_tug_dot*w0 - (11/200)*mu*phi_5_dot*y_tug*w0)*w4 - ((13/200)*mu*x_tug_dot*w0 - (13/200)*mu*phi_4_dot*y_tug*w0)*w3 - ((17/200)*mu*x_tug_dot*w0 - (17/200)*mu*phi_2_dot*y_tug*w0)*w2 - ((19/200)*mu*x_tug_dot*w0 - (19/200)*mu*phi_1_dot*y_tug*w0)*w1 - (a_root*l_probe*mu*x_tug_dot - a_root*l_probe*mu*theta_tug_dot*y_tug)*w11 + m_debris*x_debris*y_debris_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_tug*x_tug_dot*y_tug + (1/120)*mu*phi_2_dot*w23 + (1/300)*mu*phi_7_dot*w23 + (1/750)*mu*phi_9_dot*w23 + (1/3000)*mu*phi_10_dot*w23 + (2/375)*mu*phi_5_dot*w23 + (7/750)*mu*phi_1_dot*w23 + (7/3000)*mu*phi_8_dot*w23 + (11/1500)*mu*phi_3_dot*w23 + (13/3000)*mu*phi_6_dot*w23 + (19/3000)*mu*phi_4_dot*w23 + l_probe*mu*theta_tug_dot*(a_root**2) + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug,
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
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = l_probe**2
    w3 = ca.cos(phi_8)
    w4 = ca.cos(phi_10)
    w5 = ca.cos(phi_3)
    w6 = ca.cos(phi_9)
    w7 = ca.cos(phi_7)
    w8 = ca.cos(phi_6)
    w9 = ca.cos(phi_5)
    w10 = ca.cos(phi_4)
    w11 = ca.cos(phi_2)
    w12 = ca.cos(phi_1)
    w13 = ca.cos(theta_tug)
    w14 = ca.sin(phi_8)
    w15 = ca.sin(phi_10)
    w16 = ca.sin(phi_3)
    w17 = ca.sin(phi_9)
    w18 = ca.sin(phi_7)
    w19 = ca.sin(phi_6)
    w20 = ca.sin(phi_5)
    w21 = ca.sin(phi_4)
    w22 = ca.sin(phi_2)
    w23 = ca.sin(phi_1)
    w24 = ca.sin(theta_tug)
    w25 = x_tug**2
    w26 = y_tug**2
    w27 = l_probe**3
    w28 = -phi_8
    w29 = -phi_2
    w30 = -phi_3
    w31 = -phi_4
    w32 = -phi_5
    w33 = -phi_6
    w34 = -phi_7
    w35 = -phi_9
    w36 = -theta_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_tug*x_tug + l_probe*mu*x_tug + (1/40)*mu*w2*w3 + (1/200)*mu*w2*w4 + (3/40)*mu*w2*w5 + (3/200)*mu*w2*w6 + (7/200)*mu*w2*w7 + (9/200)*mu*w2*w8 + (11/200)*mu*w2*w9 + (13/200)*mu*w2*w10 + (17/200)*mu*w2*w11 + (19/200)*mu*w2*w12 + a_root*l_probe*mu*w13),
        w1*(m_debris*y_debris + m_tug*y_tug + l_probe*mu*y_tug + (1/40)*mu*w2*w14 + (1/200)*mu*w2*w15 + (3/40)*mu*w2*w16 + (3/200)*mu*w2*w17 + (7/200)*mu*w2*w18 + (9/200)*mu*w2*w19 + (11/200)*mu*w2*w20 + (13/200)*mu*w2*w21 + (17/200)*mu*w2*w22 + (19/200)*mu*w2*w23 + a_root*l_probe*mu*w24),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_tug*w25 + m_tug*w26 + (29/600)*mu*w27 + l_probe*mu*(a_root**2) + l_probe*mu*w25 + l_probe*mu*w26 + (1/200)*mu*w27*ca.cos(phi_1 + w28) + (1/200)*mu*w27*ca.cos(phi_2 + w28) + (1/200)*mu*w27*ca.cos(phi_3 + w28) + (1/200)*mu*w27*ca.cos(phi_4 + w28) + (1/200)*mu*w27*ca.cos(phi_5 + w28) + (1/200)*mu*w27*ca.cos(phi_6 + w28) + (1/200)*mu*w27*ca.cos(phi_7 + w28) + (1/1000)*mu*w27*ca.cos(phi_1 - phi_10) + (1/1000)*mu*w27*ca.cos(phi_10 + w29) + (1/1000)*mu*w27*ca.cos(phi_10 + w30) + (1/1000)*mu*w27*ca.cos(phi_10 + w31) + (1/1000)*mu*w27*ca.cos(phi_10 + w32) + (1/1000)*mu*w27*ca.cos(phi_10 + w33) + (1/1000)*mu*w27*ca.cos(phi_10 + w34) + (1/1000)*mu*w27*ca.cos(phi_10 + w28) + (1/1000)*mu*w27*ca.cos(phi_10 + w35) + (3/200)*mu*w27*ca.cos(phi_1 + w30) + (3/200)*mu*w27*ca.cos(phi_2 + w30) + (3/1000)*mu*w27*ca.cos(phi_1 + w35) + (3/1000)*mu*w27*ca.cos(phi_2 + w35) + (3/1000)*mu*w27*ca.cos(phi_3 + w35) + (3/1000)*mu*w27*ca.cos(phi_4 + w35) + (3/1000)*mu*w27*ca.cos(phi_5 + w35) + (3/1000)*mu*w27*ca.cos(phi_6 + w35) + (3/1000)*mu*w27*ca.cos(phi_7 + w35) + (3/1000)*mu*w27*ca.cos(phi_8 + w35) + (7/1000)*mu*w27*ca.cos(phi_1 + w34) + (7/1000)*mu*w27*ca.cos(phi_2 + w34) + (7/1000)*mu*w27*ca.cos(phi_3 + w34) + (7/1000)*mu*w27*ca.cos(phi_4 + w34) + (7/1000)*mu*w27*ca.cos(phi_5 + w34) + (7/1000)*mu*w27*ca.cos(phi_6 + w34) + (9/1000)*mu*w27*ca.cos(phi_1 + w33) + (9/1000)*mu*w27*ca.cos(phi_2 + w33) + (9/1000)*mu*w27*ca.cos(phi_3 + w33) + (9/1000)*mu*w27*ca.cos(phi_4 + w33) + (9/1000)*mu*w27*ca.cos(phi_5 + w33) + (11/1000)*mu*w27*ca.cos(phi_1 + w32) + (11/1000)*mu*w27*ca.cos(phi_2 + w32) + (11/1000)*mu*w27*ca.cos(phi_3 + w32) + (11/1000)*mu*w27*ca.cos(phi_4 + w32) + (13/1000)*mu*w27*ca.cos(phi_1 + w31) + (13/1000)*mu*w27*ca.cos(phi_2 + w31) + (13/1000)*mu*w27*ca.cos(phi_3 + w31) + (17/1000)*mu*w27*ca.cos(phi_1 + w29) + (1/20)*a_root*mu*w2*ca.cos(phi_8 + w36) + (1/20)*mu*x_tug*w2*w3 + (1/20)*mu*y_tug*w2*w14 + (1/100)*a_root*mu*w2*ca.cos(phi_10 + w36) + (1/100)*mu*x_tug*w2*w4 + (1/100)*mu*y_tug*w2*w15 + (3/20)*a_root*mu*w2*ca.cos(phi_3 + w36) + (3/20)*mu*x_tug*w2*w5 + (3/20)*mu*y_tug*w2*w16 + (3/100)*a_root*mu*w2*ca.cos(phi_9 + w36) + (3/100)*mu*x_tug*w2*w6 + (3/100)*mu*y_tug*w2*w17 + (7/100)*a_root*mu*w2*ca.cos(phi_7 + w36) + (7/100)*mu*x_tug*w2*w7 + (7/100)*mu*y_tug*w2*w18 + (9/100)*a_root*mu*w2*ca.cos(phi_6 + w36) + (9/100)*mu*x_tug*w2*w8 + (9/100)*mu*y_tug*w2*w19 + (11/100)*a_root*mu*w2*ca.cos(phi_5 + w36) + (11/100)*mu*x_tug*w2*w9 + (11/100)*mu*y_tug*w2*w20 + (13/100)*a_root*mu*w2*ca.cos(phi_4 + w36) + (13/100)*mu*x_tug*w2*w10 + (13/100)*mu*y_tug*w2*w21 + (17/100)*a_root*mu*w2*ca.cos(phi_2 + w36) + (17/100)*mu*x_tug*w2*w11 + (17/100)*mu*y_tug*w2*w22 + (19/100)*a_root*mu*w2*ca.cos(phi_1 + w36) + (19/100)*mu*x_tug*w2*w12 + (19/100)*mu*y_tug*w2*w23 + 2*a_root*l_probe*mu*x_tug*w13 + 2*a_root*l_probe*mu*y_tug*w24,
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
    w0 = theta_debris - theta_tug
    w1 = ca.cos(w0)
    w2 = x_tug - x_debris
    w3 = ca.cos(theta_debris)
    w4 = ca.sin(theta_debris)
    w5 = -theta_debris
    w6 = phi_1 + w5
    w7 = ca.cos(w6)
    w8 = phi_10 + w5
    w9 = ca.cos(w8)
    w10 = phi_2 + w5
    w11 = ca.cos(w10)
    w12 = phi_3 + w5
    w13 = ca.cos(w12)
    w14 = phi_4 + w5
    w15 = ca.cos(w14)
    w16 = phi_5 + w5
    w17 = ca.cos(w16)
    w18 = phi_6 + w5
    w19 = ca.cos(w18)
    w20 = phi_7 + w5
    w21 = ca.cos(w20)
    w22 = phi_8 + w5
    w23 = ca.cos(w22)
    w24 = phi_9 + w5
    w25 = ca.cos(w24)
    w26 = y_tug - y_debris
    w27 = ca.sin(w0)
    w28 = ca.sin(w6)
    w29 = ca.sin(w8)
    w30 = ca.sin(w10)
    w31 = ca.sin(w12)
    w32 = ca.sin(w14)
    w33 = ca.sin(w16)
    w34 = ca.sin(w18)
    w35 = ca.sin(w20)
    w36 = ca.sin(w22)
    w37 = ca.sin(w24)
    w38 = w26*w3 - a_root*w27 - w2*w4 + (1/10)*l_probe*w28 + (1/10)*l_probe*w29 + (1/10)*l_probe*w30 + (1/10)*l_probe*w31 + (1/10)*l_probe*w32 + (1/10)*l_probe*w33 + (1/10)*l_probe*w34 + (1/10)*l_probe*w35 + (1/10)*l_probe*w36 + (1/10)*l_probe*w37
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*w1 + w2*w3 - (y_debris - y_tug)*w4 + (1/10)*l_probe*w7 + (1/10)*l_probe*w9 + (1/10)*l_probe*w11 + (1/10)*l_probe*w13 + (1/10)*l_probe*w15 + (1/10)*l_probe*w17 + (1/10)*l_probe*w19 + (1/10)*l_probe*w21 + (1/10)*l_probe*w23 + (1/10)*l_probe*w25,
        w38,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        theta_debris_dot*w38 + x_tug_dot*w3 + y_tug_dot*w4 - x_debris_dot*w3 - y_debris_dot*w4 + a_root*theta_tug_dot*w27 - (1/10)*l_probe*phi_10_dot*w29 - (1/10)*l_probe*phi_1_dot*w28 - (1/10)*l_probe*phi_2_dot*w30 - (1/10)*l_probe*phi_3_dot*w31 - (1/10)*l_probe*phi_4_dot*w32 - (1/10)*l_probe*phi_5_dot*w33 - (1/10)*l_probe*phi_6_dot*w34 - (1/10)*l_probe*phi_7_dot*w35 - (1/10)*l_probe*phi_8_dot*w36 - (1/10)*l_probe*phi_9_dot*w37,
        theta_debris_dot*((x_debris - x_tug)*w3 - a_root*w1 - w26*w4 - (1/10)*l_probe*w7 - (1/10)*l_probe*w9 - (1/10)*l_probe*w11 - (1/10)*l_probe*w13 - (1/10)*l_probe*w15 - (1/10)*l_probe*w17 - (1/10)*l_probe*w19 - (1/10)*l_probe*w21 - (1/10)*l_probe*w23 - (1/10)*l_probe*w25) + x_debris_dot*w4 + y_tug_dot*w3 - x_tug_dot*w4 - y_debris_dot*w3 + a_root*theta_tug_dot*w1 + (1/10)*l_probe*phi_10_dot*w9 + (1/10)*l_probe*phi_1_dot*w7 + (1/10)*l_probe*phi_2_dot*w11 + (1/10)*l_probe*phi_3_dot*w13 + (1/10)*l_probe*phi_4_dot*w15 + (1/10)*l_probe*phi_5_dot*w17 + (1/10)*l_probe*phi_6_dot*w19 + (1/10)*l_probe*phi_7_dot*w21 + (1/10)*l_probe*phi_8_dot*w23 + (1/10)*l_probe*phi_9_dot*w25,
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
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    w14 = phi_10 + w11
    w15 = ca.sin(w14)
    w16 = phi_2 + w11
    w17 = ca.sin(w16)
    w18 = phi_3 + w11
    w19 = ca.sin(w18)
    w20 = phi_4 + w11
    w21 = ca.sin(w20)
    w22 = phi_5 + w11
    w23 = ca.sin(w22)
    w24 = phi_6 + w11
    w25 = ca.sin(w24)
    w26 = phi_7 + w11
    w27 = ca.sin(w26)
    w28 = phi_8 + w11
    w29 = ca.sin(w28)
    w30 = phi_9 + w11
    w31 = ca.sin(w30)
    w32 = ca.cos(w5)
    w33 = a_root*w32
    w34 = w7*w10
    w35 = -(y_debris - y_tug)*w8
    w36 = ca.cos(w12)
    w37 = (1/10)*l_probe*w36
    w38 = ca.cos(w14)
    w39 = (1/10)*l_probe*w38
    w40 = ca.cos(w16)
    w41 = (1/10)*l_probe*w40
    w42 = ca.cos(w18)
    w43 = (1/10)*l_probe*w42
    w44 = ca.cos(w20)
    w45 = (1/10)*l_probe*w44
    w46 = ca.cos(w22)
    w47 = (1/10)*l_probe*w46
    w48 = ca.cos(w24)
    w49 = (1/10)*l_probe*w48
    w50 = ca.cos(w26)
    w51 = (1/10)*l_probe*w50
    w52 = ca.cos(w28)
    w53 = (1/10)*l_probe*w52
    w54 = ca.cos(w30)
    w55 = (1/10)*l_probe*w54
    w56 = w1*(w2 + w33 + w34 + w35 + w37 + w39 + w41 + w43 + w45 + w47 + w49 + w51 + w53 + w55)/w3
    w57 = R_throat + a_root*w6 + w7*w8 - w9*w10 - (1/10)*l_probe*w13 - (1/10)*l_probe*w15 - (1/10)*l_probe*w17 - (1/10)*l_probe*w19 - (1/10)*l_probe*w21 - (1/10)*l_probe*w23 - (1/10)*l_probe*w25 - (1/10)*l_probe*w27 - (1/10)*l_probe*w29 - (1/10)*l_probe*w31 + w56
    w58 = w0 + w4*w3*w57
    w59 = w9*w10
    w60 = -a_root*w6
    w61 = -w7*w8
    w62 = (1/10)*l_probe*w13
    w63 = (1/10)*l_probe*w15
    w64 = (1/10)*l_probe*w17
    w65 = (1/10)*l_probe*w19
    w66 = (1/10)*l_probe*w21
    w67 = (1/10)*l_probe*w23
    w68 = (1/10)*l_probe*w25
    w69 = (1/10)*l_probe*w27
    w70 = (1/10)*l_probe*w29
    w71 = (1/10)*l_probe*w31
    w72 = R_throat + w59 + w60 + w61 + w62 + w63 + w64 + w65 + w66 + w67 + w68 + w69 + w70 + w71 + w56
    w73 = w0 + w4*w3*w72
    w74 = -(1/10)*l_probe*w4*w1*w15
    w75 = -(1/10)*l_probe*w4*w1*w13
    w76 = -(1/10)*l_probe*w4*w1*w17
    w77 = -(1/10)*l_probe*w4*w1*w19
    w78 = -(1/10)*l_probe*w4*w1*w21
    w79 = -(1/10)*l_probe*w4*w1*w23
    w80 = -(1/10)*l_probe*w4*w1*w25
    w81 = -(1/10)*l_probe*w4*w1*w27
    w82 = -(1/10)*l_probe*w4*w1*w29
    w83 = -(1/10)*l_probe*w4*w1*w31
    w84 = w4*w1*(w59 + w60 + w61 + w62 + w63 + w64 + w65 + w66 + w67 + w68 + w69 + w70 + w71)
    w85 = (x_debris - x_tug)*w10 - a_root*w32 - w9*w8 - (1/10)*l_probe*w36 - (1/10)*l_probe*w38 - (1/10)*l_probe*w40 - (1/10)*l_probe*w42 - (1/10)*l_probe*w44 - (1/10)*l_probe*w46 - (1/10)*l_probe*w48 - (1/10)*l_probe*w50 - (1/10)*l_probe*w52 - (1/10)*l_probe*w54
    w86 = a_root*w4*w1*w6
    w87 = -w4*w1*w10
    w88 = -w4*w3*w8
    w89 = w4*w1*w10
    w90 = w4*w3*w8
    w91 = w4*w3*w10
    w92 = -w4*w1*w8
    w93 = w4*w1*w8
    w94 = -w4*w3*w10
    w95 = phi_10_dot*(w74 - (1/10)*l_probe*w4*w3*w38) + phi_1_dot*(w75 - (1/10)*l_probe*w4*w3*w36) + phi_2_dot*(w76 - (1/10)*l_probe*w4*w3*w40) + phi_3_dot*(w77 - (1/10)*l_probe*w4*w3*w42) + phi_4_dot*(w78 - (1/10)*l_probe*w4*w3*w44) + phi_5_dot*(w79 - (1/10)*l_probe*w4*w3*w46) + phi_6_dot*(w80 - (1/10)*l_probe*w4*w3*w48) + phi_7_dot*(w81 - (1/10)*l_probe*w4*w3*w50) + phi_8_dot*(w82 - (1/10)*l_probe*w4*w3*w52) + phi_9_dot*(w83 - (1/10)*l_probe*w4*w3*w54) + theta_debris_dot*(w84 - w4*w3*w85) + theta_tug_dot*(w86 - a_root*w4*w3*w32) + x_debris_dot*(w87 + w88) + x_tug_dot*(w89 + w90) + y_debris_dot*(w91 + w92) + y_tug_dot*(w93 + w94)
    w96 = phi_10_dot*(w74 + (1/10)*l_probe*w4*w3*w38) + phi_1_dot*(w75 + (1/10)*l_probe*w4*w3*w36) + phi_2_dot*(w76 + (1/10)*l_probe*w4*w3*w40) + phi_3_dot*(w77 + (1/10)*l_probe*w4*w3*w42) + phi_4_dot*(w78 + (1/10)*l_probe*w4*w3*w44) + phi_5_dot*(w79 + (1/10)*l_probe*w4*w3*w46) + phi_6_dot*(w80 + (1/10)*l_probe*w4*w3*w48) + phi_7_dot*(w81 + (1/10)*l_probe*w4*w3*w50) + phi_8_dot*(w82 + (1/10)*l_probe*w4*w3*w52) + phi_9_dot*(w83 + (1/10)*l_probe*w4*w3*w54) + theta_debris_dot*(w84 + w4*w3*w85) + theta_tug_dot*(w86 + a_root*w4*w3*w32) + x_debris_dot*(w90 + w87) + x_tug_dot*(w89 + w88) + y_debris_dot*(w92 + w94) + y_tug_dot*(w93 + w91)
    w97 = w33 + w34 + w35 + w37 + w39 + w41 + w43 + w45 + w47 + w49 + w51 + w53 + w55
    w98 = ca.if_else(ca.logic_and((d_exit >= w97), (d_throat <= w97)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w58,
        w73,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w95,
        w96,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((r_tip - w4*w3*w57 > 0), ca.fmax(0, -c_N*w58 - k_N*w95)*w98, 0),
        ca.if_else((r_tip - w4*w3*w72 > 0), ca.fmax(0, -c_N*w73 - k_N*w96)*w98, 0),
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
