# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 3 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 2fea971de8a5a86310ed4b418ffadd06a6873cbad9496fe21abf6c0c3edfba6a
"""
Tug + 3-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '2fea971de8a5a86310ed4b418ffadd06a6873cbad9496fe21abf6c0c3edfba6a'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = a_root*m_debris + a_root*length*mu + a_root*mu*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (1/3)*length*m_debris
    w5 = length**2
    w6 = w4 + (5/18)*mu*w5
    w7 = ca.sin(phi_1)
    w8 = -w6*w7
    w9 = w4 + (1/6)*mu*w5
    w10 = ca.sin(phi_2)
    w11 = -w9*w10
    w12 = (1/18)*mu*w5
    w13 = d_throat*m_debris + w4 + w12
    w14 = ca.sin(phi_3)
    w15 = -w13*w14
    w16 = (1/3)*m_debris
    w17 = ca.cos(phi_2)
    w18 = ca.cos(phi_3)
    w19 = ca.cos(phi_1)
    w20 = (w16 + (1/6)*length*mu)*w17 + (w16 + (1/18)*length*mu)*w18 + (w16 + (5/18)*length*mu)*w19
    w21 = w2*ca.cos(theta_tug)
    w22 = w6*w19
    w23 = w9*w17
    w24 = w13*w18
    w25 = -(1/3)*m_debris
    w26 = -(w25 - (5/18)*length*mu)*w7 - (w25 - (1/6)*length*mu)*w10 - (w25 - (1/18)*length*mu)*w14
    w27 = a_root**2
    w28 = (1/3)*a_root*length*m_debris
    w29 = -theta_tug
    w30 = phi_1 + w29
    w31 = (w28 + (5/18)*a_root*mu*w5)*ca.cos(w30)
    w32 = phi_2 + w29
    w33 = (w28 + (1/6)*a_root*mu*w5)*ca.cos(w32)
    w34 = phi_3 + w29
    w35 = (a_root*d_throat*m_debris + w28 + (1/18)*a_root*mu*w5)*ca.cos(w34)
    w36 = (1/3)*a_root*m_debris
    w37 = (w36 + (1/6)*a_root*length*mu)*ca.sin(w32) + (w36 + (1/18)*a_root*length*mu)*ca.sin(w34) + (w36 + (5/18)*a_root*length*mu)*ca.sin(w30)
    w38 = (1/9)*m_debris*w5
    w39 = length**3
    w40 = phi_1 - phi_2
    w41 = ca.cos(w40)
    w42 = (w38 + (1/18)*mu*w39)*w41
    w43 = w38 + (1/54)*mu*w39 + (1/3)*d_throat*length*m_debris
    w44 = -phi_3
    w45 = phi_1 + w44
    w46 = ca.cos(w45)
    w47 = w43*w46
    w48 = -(1/9)*length*m_debris
    w49 = ca.sin(w40)
    w50 = w48 - (1/54)*mu*w5
    w51 = ca.sin(w45)
    w52 = (w48 - (1/18)*mu*w5)*w49 + w50*w51
    w53 = phi_2 + w44
    w54 = ca.cos(w53)
    w55 = w43*w54
    w56 = ca.sin(w53)
    w57 = (1/9)*length*m_debris
    w58 = w50*w56 + (w57 + w12)*w49
    w59 = (1/3)*d_throat*m_debris + w57 + (1/54)*mu*w5
    w60 = w59*w51 + w59*w56
    w61 = (2/9)*m_debris
    w62 = w61 + (1/27)*length*mu
    out_M = ca.SX(ca.Sparsity.triplet(7, 7, [0, 2, 3, 4, 5, 6, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6]), ca.vertcat(
        w1,
        w3,
        w8,
        w11,
        w15,
        w20,
        w1,
        w21,
        w22,
        w23,
        w24,
        w26,
        w3,
        w21,
        J_tug + m_debris*w27 + length*mu*w27 + mu*w27*w0,
        w31,
        w33,
        w35,
        w37,
        w8,
        w22,
        w31,
        w38 + (7/81)*mu*w39,
        w42,
        w47,
        w52,
        w11,
        w23,
        w33,
        w42,
        w38 + (4/81)*mu*w39,
        w55,
        w58,
        w15,
        w24,
        w35,
        w47,
        w55,
        J_debris + m_debris*(d_throat**2) + w38 + (1/81)*mu*w39 + (2/3)*d_throat*length*m_debris,
        w60,
        w20,
        w26,
        w37,
        w52,
        w58,
        w60,
        w16 + (w61 + (1/9)*length*mu)*w41 + w62*w46 + w62*w54 + (5/36)*length*mu,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (2/3)*length_dot*m_debris*phi_1_dot + (5/6)*length*length_dot*mu*phi_1_dot
    w1 = ca.sin(phi_1)
    w2 = (2/3)*length_dot*m_debris*phi_2_dot + (1/2)*length*length_dot*mu*phi_2_dot
    w3 = ca.sin(phi_2)
    w4 = (2/3)*length_dot*m_debris*phi_3_dot + (1/6)*length*length_dot*mu*phi_3_dot
    w5 = ca.sin(phi_3)
    w6 = length_dot**2
    w7 = phi_2_dot**2
    w8 = length**2
    w9 = ca.cos(phi_2)
    w10 = phi_1_dot**2
    w11 = ca.cos(phi_1)
    w12 = theta_tug_dot**2
    w13 = l_probe - length
    w14 = ca.cos(theta_tug)
    w15 = phi_3_dot**2
    w16 = ca.cos(phi_3)
    w17 = ca.sin(theta_tug)
    w18 = -theta_tug
    w19 = phi_1 + w18
    w20 = ca.cos(w19)
    w21 = phi_2 + w18
    w22 = ca.cos(w21)
    w23 = phi_3 + w18
    w24 = ca.cos(w23)
    w25 = ca.sin(w21)
    w26 = ca.sin(w19)
    w27 = ca.sin(w23)
    w28 = 1/length
    w29 = phi_1_dot - theta_tug_dot
    w30 = (1/3)*a_root*length*m_debris*w12
    w31 = (2/9)*length*length_dot*m_debris*phi_2_dot
    w32 = -phi_2
    w33 = phi_1 + w32
    w34 = ca.cos(w33)
    w35 = (1/18)*length_dot*mu*phi_3_dot*w8 + (2/9)*length*length_dot*m_debris*phi_3_dot
    w36 = -phi_3
    w37 = phi_1 + w36
    w38 = ca.cos(w37)
    w39 = length**3
    w40 = ca.sin(w33)
    w41 = -(1/54)*length*mu*w6 + (1/9)*m_debris*w8*w15 + (1/54)*mu*w39*w15 + (1/3)*d_throat*length*m_debris*w15
    w42 = ca.sin(w37)
    w43 = phi_2_dot - phi_1_dot
    w44 = phi_2 - phi_1
    w45 = (2/9)*length*length_dot*m_debris*phi_1_dot
    w46 = phi_2 + w36
    w47 = ca.cos(w46)
    w48 = -(1/9)*m_debris*w8*w10
    w49 = ca.sin(w46)
    w50 = phi_3_dot - phi_2_dot
    w51 = phi_3 + w32
    w52 = (1/54)*length*mu*w6
    w53 = -(1/3)*a_root*m_debris*w12
    w54 = -(2/9)*length_dot*m_debris*phi_1_dot
    w55 = (2/9)*length_dot*m_debris*phi_3_dot
    w56 = (1/18)*length*length_dot*mu*phi_3_dot
    w57 = -(1/9)*length*m_debris*w10
    w58 = -(1/9)*length*m_debris*w7
    w59 = (1/27)*mu*w6
    w60 = -(1/3)*d_throat*m_debris*w15
    w61 = -(1/9)*length*m_debris*w15
    w62 = -(1/54)*mu*w8*w15
    w63 = x_tug_dot**2
    w64 = y_tug_dot**2
    w65 = (a_root**2)*w12
    w66 = -2*a_root*theta_tug_dot*x_tug_dot*w17
    w67 = 2*a_root*theta_tug_dot*y_tug_dot*w14
    w68 = (1/3)*length_dot*x_tug_dot
    w69 = -(1/3)*length_dot*y_tug_dot
    w70 = (1/9)*w6
    w71 = (2/3)*length_dot*x_tug_dot
    w72 = (w71 + (2/3)*length*phi_1_dot*y_tug_dot)*w11
    w73 = -(1/9)*length*length_dot*phi_1_dot
    w74 = -(2/3)*length_dot*y_tug_dot
    w75 = -(w74 + (2/3)*length*phi_1_dot*x_tug_dot)*w1
    w76 = (1/9)*w8*w10
    w77 = (2/3)*a_root*length_dot*theta_tug_dot*w26
    w78 = (2/3)*a_root*length*phi_1_dot*theta_tug_dot*w20
    w79 = (1/9)*length*length_dot*phi_3_dot
    out_F = ca.SX(ca.Sparsity.triplet(7, 1, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w0*w1 + w2*w3 + w4*w5 - ((1/6)*mu*w6 - (1/3)*length*m_debris*w7 - (1/6)*mu*w8*w7)*w9 - ((5/18)*mu*w6 - (5/18)*mu*w8*w10 - (1/3)*length*m_debris*w10)*w11 - (-a_root*m_debris*w12 - a_root*length*mu*w12 - a_root*mu*w12*w13)*w14 - ((1/18)*mu*w6 - d_throat*m_debris*w15 - (1/3)*length*m_debris*w15 - (1/18)*mu*w8*w15)*w16,
        (-(5/18)*mu*w6 + (1/3)*length*m_debris*w10 + (5/18)*mu*w8*w10)*w1 + (-(1/6)*mu*w6 + (1/3)*length*m_debris*w7 + (1/6)*mu*w8*w7)*w3 + (a_root*m_debris*w12 + a_root*length*mu*w12 + a_root*mu*w12*w13)*w17 + (-(1/18)*mu*w6 + d_throat*m_debris*w15 + (1/3)*length*m_debris*w15 + (1/18)*mu*w8*w15)*w5 - w0*w11 - w2*w9 - w4*w16,
        -((2/3)*a_root*length_dot*m_debris*phi_1_dot + (5/6)*a_root*length*length_dot*mu*phi_1_dot)*w20 - ((2/3)*a_root*length_dot*m_debris*phi_2_dot + (1/2)*a_root*length*length_dot*mu*phi_2_dot)*w22 - ((2/3)*a_root*length_dot*m_debris*phi_3_dot + (1/6)*a_root*length*length_dot*mu*phi_3_dot)*w24 - ((1/6)*a_root*mu*w6 - (1/3)*a_root*length*m_debris*w7 - (1/6)*a_root*mu*w8*w7)*w25 - ((5/18)*a_root*mu*w6 - (5/18)*a_root*mu*w8*w10 - (1/3)*a_root*length*m_debris*w10)*w26 - ((1/18)*a_root*mu*w6 - a_root*d_throat*m_debris*w15 - (1/3)*a_root*length*m_debris*w15 - (1/18)*a_root*mu*w8*w15)*w27 + 3*D_bend*w28*w29 + 3*EJ*w28*w19,
        -(w30 + (5/18)*a_root*mu*w8*w12)*w26 - ((1/6)*length_dot*mu*phi_2_dot*w8 + w31)*w34 - w35*w38 - (-(1/18)*length*mu*w6 + (1/9)*m_debris*w8*w7 + (1/18)*mu*w39*w7)*w40 - w41*w42 - 3*D_bend*w28*w29 - 3*EJ*w28*w19 + 3*D_bend*w28*w43 + 3*EJ*w28*w44 - (7/27)*length_dot*mu*phi_1_dot*w8 - (2/9)*length*length_dot*m_debris*phi_1_dot - (5/18)*length*length_dot*mu*y_tug_dot*w11 + (5/18)*length*length_dot*mu*x_tug_dot*w1 - (5/18)*a_root*length*length_dot*mu*theta_tug_dot*w20,
        -(w30 + (1/6)*a_root*mu*w8*w12)*w25 - ((1/6)*length_dot*mu*phi_1_dot*w8 + w45)*w34 - w35*w47 - (w48 - (1/18)*mu*w39*w10 + (1/18)*length*mu*w6)*w40 - w41*w49 - 3*D_bend*w28*w43 - 3*EJ*w28*w44 + 3*D_bend*w28*w50 + 3*EJ*w28*w51 - (4/27)*length_dot*mu*phi_2_dot*w8 - (2/9)*length*length_dot*m_debris*phi_2_dot - (1/6)*length*length_dot*mu*y_tug_dot*w9 + (1/6)*length*length_dot*mu*x_tug_dot*w3 - (1/6)*a_root*length*length_dot*mu*theta_tug_dot*w22,
        -(a_root*d_throat*m_debris*w12 + w30 + (1/18)*a_root*mu*w8*w12)*w27 - ((1/18)*length_dot*mu*phi_1_dot*w8 + (2/3)*d_throat*length_dot*m_debris*phi_1_dot + w45)*w38 - ((1/18)*length_dot*mu*phi_2_dot*w8 + (2/3)*d_throat*length_dot*m_debris*phi_2_dot + w31)*w47 - (w48 - (1/54)*mu*w39*w10 + w52 - (1/3)*d_throat*length*m_debris*w10)*w42 - (-(1/9)*m_debris*w8*w7 - (1/54)*mu*w39*w7 + w52 - (1/3)*d_throat*length*m_debris*w7)*w49 - 3*D_bend*w28*w50 - 3*EJ*w28*w51 - (2/3)*d_throat*length_dot*m_debris*phi_3_dot - (2/9)*length*length_dot*m_debris*phi_3_dot - (1/27)*length_dot*mu*phi_3_dot*w8 - (1/18)*length*length_dot*mu*y_tug_dot*w16 + (1/18)*length*length_dot*mu*x_tug_dot*w5 - (1/18)*a_root*length*length_dot*mu*theta_tug_dot*w24,
        w28*((3/2)*EJ*w28*(w19**2) + (3/2)*EJ*w28*(w44**2) + (3/2)*EJ*w28*(w51**2)) - (w53 - (5/18)*a_root*length*mu*w12)*w20 - (w53 - (1/6)*a_root*length*mu*w12)*w22 - (w53 - (1/18)*a_root*length*mu*w12)*w24 - (w54 + (2/9)*length_dot*m_debris*phi_2_dot - (1/6)*length*length_dot*mu*phi_1_dot + (1/6)*length*length_dot*mu*phi_2_dot)*w40 - (w54 + w55 - (1/18)*length*length_dot*mu*phi_1_dot + w56)*w42 - (-(2/9)*length_dot*m_debris*phi_2_dot + w55 - (1/18)*length*length_dot*mu*phi_2_dot + w56)*w49 - ((1/9)*mu*w6 + w57 + w58 - (1/18)*mu*w8*w10 - (1/18)*mu*w8*w7)*w34 - (w59 + w60 + w57 + w61 - (1/54)*mu*w8*w10 + w62)*w38 - (w59 + w60 + w58 + w61 - (1/54)*mu*w8*w7 + w62)*w47 - (5/36)*mu*w6 - (1/2)*mu*(w63 + w64 + w65 + w66 + w67) + (1/6)*mu*(w63 + w64 + (1/36)*w6 + w65 + (w68 + (1/3)*length*phi_1_dot*y_tug_dot)*w11 - (w69 + (1/3)*length*phi_1_dot*x_tug_dot)*w1 + (1/36)*w8*w10 + w66 + w67 + (1/3)*a_root*length_dot*theta_tug_dot*w26 + (1/3)*a_root*length*phi_1_dot*theta_tug_dot*w20) + (1/6)*mu*(w63 + w64 + (5/36)*w6 + w65 + (w70 + (1/9)*phi_1_dot*phi_2_dot*w8)*w34 + (w68 + (1/3)*length*phi_2_dot*y_tug_dot)*w9 + w72 + (w73 + (1/9)*length*length_dot*phi_2_dot)*w40 + w75 - (w69 + (1/3)*length*phi_2_dot*x_tug_dot)*w3 + w76 + (1/36)*w8*w7 + w66 + w67 + (1/3)*a_root*length_dot*theta_tug_dot*w25 + w77 + (1/3)*a_root*length*phi_2_dot*theta_tug_dot*w22 + w78) + (1/6)*mu*(w63 + w64 + (1/4)*w6 + w65 + (w70 + (1/9)*phi_1_dot*phi_3_dot*w8)*w38 + (w70 + (1/9)*phi_2_dot*phi_3_dot*w8)*w47 + ((2/9)*w6 + (2/9)*phi_1_dot*phi_2_dot*w8)*w34 + (w68 + (1/3)*length*phi_3_dot*y_tug_dot)*w16 + w72 + (w71 + (2/3)*length*phi_2_dot*y_tug_dot)*w9 + (-(2/9)*length*length_dot*phi_1_dot + (2/9)*length*length_dot*phi_2_dot)*w40 + (w73 + w79)*w42 + (-(1/9)*length*length_dot*phi_2_dot + w79)*w49 + w75 - (w74 + (2/3)*length*phi_2_dot*x_tug_dot)*w3 - (w69 + (1/3)*length*phi_3_dot*x_tug_dot)*w5 + w76 + (1/9)*w8*w7 + (1/36)*w8*w15 + w66 + w67 + (1/3)*a_root*length_dot*theta_tug_dot*w27 + w77 + (2/3)*a_root*length_dot*theta_tug_dot*w25 + (1/3)*a_root*length*phi_3_dot*theta_tug_dot*w24 + w78 + (2/3)*a_root*length*phi_2_dot*theta_tug_dot*w22) + (1/3)*d_throat*m_debris*w15 + (1/9)*length*m_debris*w10 + (1/9)*length*m_debris*w7 + (1/9)*length*m_debris*w15 + (1/72)*mu*w8*w15 + (11/216)*mu*w8*w7 + (19/216)*mu*w8*w10 - (5/18)*length_dot*mu*x_tug_dot*w11 - (5/18)*length_dot*mu*y_tug_dot*w1 - (1/6)*length_dot*mu*x_tug_dot*w9 - (1/6)*length_dot*mu*y_tug_dot*w3 - (1/18)*length_dot*mu*x_tug_dot*w16 - (1/18)*length_dot*mu*y_tug_dot*w5 - (5/18)*a_root*length_dot*mu*theta_tug_dot*w26 - (1/6)*a_root*length_dot*mu*theta_tug_dot*w25 - (1/18)*a_root*length_dot*mu*theta_tug_dot*w27,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/3)*m_debris
    w1 = (2/9)*m_debris
    w2 = -phi_2
    w3 = phi_1 + w2
    w4 = ca.cos(w3)
    w5 = w1 + (1/27)*length*mu
    w6 = -phi_3
    w7 = phi_1 + w6
    w8 = ca.cos(w7)
    w9 = phi_2 + w6
    w10 = ca.cos(w9)
    w11 = length**2
    w12 = (1/9)*m_debris*w11
    w13 = length**3
    w14 = a_root**2
    w15 = l_probe - length
    w16 = m_debris + m_tug + length*mu + mu*w15
    w17 = -(1/9)*length*m_debris
    w18 = ca.sin(w3)
    w19 = w17 - (1/54)*mu*w11
    w20 = ca.sin(w7)
    w21 = ca.sin(w9)
    w22 = (1/9)*length*m_debris
    w23 = (1/18)*mu*w11
    w24 = (1/3)*d_throat*m_debris + w22 + (1/54)*mu*w11
    w25 = (1/3)*a_root*m_debris
    w26 = -theta_tug
    w27 = phi_2 + w26
    w28 = phi_3 + w26
    w29 = phi_1 + w26
    w30 = ca.cos(phi_2)
    w31 = ca.cos(phi_3)
    w32 = ca.cos(phi_1)
    w33 = -(1/3)*m_debris
    w34 = ca.sin(phi_1)
    w35 = ca.sin(phi_2)
    w36 = ca.sin(phi_3)
    w37 = w12 + (1/54)*mu*w13 + (1/3)*d_throat*length*m_debris
    w38 = (1/3)*a_root*length*m_debris
    w39 = (1/3)*length*m_debris
    w40 = w39 + (5/18)*mu*w11
    w41 = w39 + (1/6)*mu*w11
    w42 = d_throat*m_debris + w39 + w23
    w43 = a_root*m_debris + a_root*length*mu + a_root*mu*w15
    w44 = 1/length
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + (w1 + (1/9)*length*mu)*w4 + w5*w8 + w5*w10 + (5/36)*length*mu) + (1/2)*(phi_1_dot**2)*(w12 + (7/81)*mu*w13) + (1/2)*(phi_2_dot**2)*(w12 + (4/81)*mu*w13) + (1/2)*(phi_3_dot**2)*(J_debris + m_debris*(d_throat**2) + w12 + (1/81)*mu*w13 + (2/3)*d_throat*length*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w14 + length*mu*w14 + mu*w14*w15) + (1/2)*(x_tug_dot**2)*w16 + (1/2)*(y_tug_dot**2)*w16 + length_dot*phi_1_dot*((w17 - (1/18)*mu*w11)*w18 + w19*w20) + length_dot*phi_2_dot*(w19*w21 + (w22 + w23)*w18) + length_dot*phi_3_dot*(w24*w20 + w24*w21) + length_dot*theta_tug_dot*((w25 + (1/6)*a_root*length*mu)*ca.sin(w27) + (w25 + (1/18)*a_root*length*mu)*ca.sin(w28) + (w25 + (5/18)*a_root*length*mu)*ca.sin(w29)) + length_dot*x_tug_dot*((w0 + (1/6)*length*mu)*w30 + (w0 + (1/18)*length*mu)*w31 + (w0 + (5/18)*length*mu)*w32) + length_dot*y_tug_dot*(-(w33 - (5/18)*length*mu)*w34 - (w33 - (1/6)*length*mu)*w35 - (w33 - (1/18)*length*mu)*w36) + phi_1_dot*phi_2_dot*(w12 + (1/18)*mu*w13)*w4 + phi_1_dot*phi_3_dot*w37*w8 + phi_1_dot*theta_tug_dot*(w38 + (5/18)*a_root*mu*w11)*ca.cos(w29) + phi_1_dot*y_tug_dot*w40*w32 + phi_2_dot*phi_3_dot*w37*w10 + phi_2_dot*theta_tug_dot*(w38 + (1/6)*a_root*mu*w11)*ca.cos(w27) + phi_2_dot*y_tug_dot*w41*w30 + phi_3_dot*theta_tug_dot*(a_root*d_throat*m_debris + w38 + (1/18)*a_root*mu*w11)*ca.cos(w28) + phi_3_dot*y_tug_dot*w42*w31 + theta_tug_dot*y_tug_dot*w43*ca.cos(theta_tug) - phi_1_dot*x_tug_dot*w40*w34 - phi_2_dot*x_tug_dot*w41*w35 - phi_3_dot*x_tug_dot*w42*w36 - theta_tug_dot*x_tug_dot*w43*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (3/2)*EJ*w44*(w29**2) + (3/2)*EJ*w44*((phi_2 - phi_1)**2) + (3/2)*EJ*w44*((phi_3 + w2)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (1/3)*length_dot*m_debris
    w1 = ca.cos(phi_2)
    w2 = ca.cos(phi_3)
    w3 = ca.cos(phi_1)
    w4 = length**2
    w5 = (1/3)*length*m_debris*phi_1_dot + (5/18)*mu*phi_1_dot*w4
    w6 = ca.sin(phi_1)
    w7 = (1/3)*length*m_debris*phi_2_dot + (1/6)*mu*phi_2_dot*w4
    w8 = ca.sin(phi_2)
    w9 = l_probe - length
    w10 = a_root*m_debris*theta_tug_dot + a_root*length*mu*theta_tug_dot + a_root*mu*theta_tug_dot*w9
    w11 = ca.sin(theta_tug)
    w12 = d_throat*m_debris*phi_3_dot + (1/3)*length*m_debris*phi_3_dot + (1/18)*mu*phi_3_dot*w4
    w13 = ca.sin(phi_3)
    w14 = ca.cos(theta_tug)
    w15 = -(1/3)*length_dot*m_debris
    w16 = (1/3)*a_root*length_dot*m_debris
    w17 = -theta_tug
    w18 = phi_2 + w17
    w19 = phi_3 + w17
    w20 = phi_1 + w17
    w21 = (1/9)*m_debris*phi_1_dot*w4
    w22 = (1/9)*m_debris*phi_2_dot*w4
    w23 = length**3
    w24 = (1/3)*a_root*length*m_debris*theta_tug_dot
    w25 = -(1/3)*length_dot*m_debris*y_tug
    w26 = (1/3)*length*m_debris*y_tug_dot
    w27 = (1/9)*m_debris*phi_3_dot*w4
    w28 = (1/54)*mu*phi_3_dot*w23
    w29 = (1/3)*d_throat*length*m_debris*phi_3_dot
    w30 = -phi_3
    w31 = phi_1 + w30
    w32 = phi_2 + w30
    w33 = -(1/3)*length_dot*m_debris*x_tug
    w34 = (1/3)*length*m_debris*x_tug_dot
    w35 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_tug*x_tug_dot + (w0 + (1/6)*length*length_dot*mu)*w1 + (w0 + (1/18)*length*length_dot*mu)*w2 + (w0 + (5/18)*length*length_dot*mu)*w3 - w5*w6 - w7*w8 - w10*w11 - w12*w13 + length*mu*x_tug_dot + mu*x_tug_dot*w9,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w5*w3 + w7*w1 + w10*w14 + w12*w2 - (w15 - (5/18)*length*length_dot*mu)*w6 - (w15 - (1/6)*length*length_dot*mu)*w8 - (w15 - (1/18)*length*length_dot*mu)*w13 + length*mu*y_tug_dot + mu*y_tug_dot*w9,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_3_dot + J_tug*theta_tug_dot + (w16 + (1/6)*a_root*length*length_dot*mu)*ca.sin(w18) + (w16 + (1/18)*a_root*length*length_dot*mu)*ca.sin(w19) + (w16 + (5/18)*a_root*length*length_dot*mu)*ca.sin(w20) + (w21 + w22 + (1/18)*mu*phi_1_dot*w23 + (1/18)*mu*phi_2_dot*w23)*ca.cos(phi_1 - phi_2) + ((1/3)*a_root*length*m_debris*phi_1_dot + w24 + (5/18)*a_root*mu*phi_1_dot*w4 + (5/18)*a_root*mu*theta_tug_dot*w4)*ca.cos(w20) + ((1/3)*a_root*length*m_debris*phi_2_dot + w24 + (1/6)*a_root*mu*phi_2_dot*w4 + (1/6)*a_root*mu*theta_tug_dot*w4)*ca.cos(w18) + (a_root*m_debris*y_tug_dot + a_root*length*mu*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*mu*y_tug_dot*w9 + a_root*length*mu*theta_tug_dot*x_tug + a_root*mu*theta_tug_dot*x_tug*w9)*w14 + (w25 + w26 + (1/6)*mu*y_tug_dot*w4 - (1/6)*length*length_dot*mu*y_tug + (1/3)*length*m_debris*phi_2_dot*x_tug + (1/6)*mu*phi_2_dot*x_tug*w4)*w1 + (w25 + w26 + (5/18)*mu*y_tug_dot*w4 - (5/18)*length*length_dot*mu*y_tug + (1/3)*length*m_debris*phi_1_dot*x_tug + (5/18)*mu*phi_1_dot*x_tug*w4)*w3 + (w21 + w27 + (1/54)*mu*phi_1_dot*w23 + w28 + (1/3)*d_throat*length*m_debris*phi_1_dot + w29)*ca.cos(w31) + (w22 + w27 + (1/54)*mu*phi_2_dot*w23 + w28 + (1/3)*d_throat*length*m_debris*phi_2_dot + w29)*ca.cos(w32) + (a_root*d_throat*m_debris*phi_3_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/3)*a_root*length*m_debris*phi_3_dot + w24 + (1/18)*a_root*mu*phi_3_dot*w4 + (1/18)*a_root*mu*theta_tug_dot*w4)*ca.cos(w19) + (d_throat*m_debris*y_tug_dot + w25 + w26 + (1/18)*mu*y_tug_dot*w4 + d_throat*m_debris*phi_3_dot*x_tug - (1/18)*length*length_dot*mu*y_tug + (1/3)*length*m_debris*phi_3_dot*x_tug + (1/18)*mu*phi_3_dot*x_tug*w4)*w2 - (a_root*m_debris*x_tug_dot + a_root*length*mu*x_tug_dot + a_root*mu*x_tug_dot*w9 - a_root*m_debris*theta_tug_dot*y_tug - a_root*length*mu*theta_tug_dot*y_tug - a_root*mu*theta_tug_dot*y_tug*w9)*w11 - (w33 + w34 + (1/6)*mu*x_tug_dot*w4 - (1/3)*length*m_debris*phi_2_dot*y_tug - (1/6)*length*length_dot*mu*x_tug - (1/6)*mu*phi_2_dot*y_tug*w4)*w8 - (w33 + w34 + (5/18)*mu*x_tug_dot*w4 - (5/18)*length*length_dot*mu*x_tug - (5/18)*mu*phi_1_dot*y_tug*w4 - (1/3)*length*m_debris*phi_1_dot*y_tug)*w6 - (d_throat*m_debris*x_tug_dot + w33 + w34 + (1/18)*mu*x_tug_dot*w4 - d_throat*m_debris*phi_3_dot*y_tug - (1/3)*length*m_debris*phi_3_dot*y_tug - (1/18)*length*length_dot*mu*x_tug - (1/18)*mu*phi_3_dot*y_tug*w4)*w13 + m_debris*phi_3_dot*(d_throat**2) + m_debris*theta_tug_dot*w35 + m_debris*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w21 + w22 + w27 + (1/81)*mu*phi_3_dot*w23 + (4/81)*mu*phi_2_dot*w23 + (7/81)*mu*phi_1_dot*w23 + length*mu*theta_tug_dot*w35 + length*mu*x_tug*y_tug_dot + mu*theta_tug_dot*w35*w9 + mu*x_tug*y_tug_dot*w9 - length*mu*x_tug_dot*y_tug - mu*x_tug_dot*y_tug*w9 + (1/3)*d_throat*length_dot*m_debris*ca.sin(w31) + (1/3)*d_throat*length_dot*m_debris*ca.sin(w32) + (2/3)*d_throat*length*m_debris*phi_3_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe - length
    w1 = m_debris + m_tug + length*mu + mu*w0
    w2 = 1/w1
    w3 = (1/3)*length*m_debris
    w4 = length**2
    w5 = ca.cos(phi_2)
    w6 = ca.cos(phi_1)
    w7 = ca.cos(theta_tug)
    w8 = ca.cos(phi_3)
    w9 = -(1/3)*length*m_debris
    w10 = ca.sin(phi_1)
    w11 = ca.sin(phi_2)
    w12 = ca.sin(theta_tug)
    w13 = ca.sin(phi_3)
    w14 = a_root**2
    w15 = x_tug**2
    w16 = y_tug**2
    w17 = length**3
    w18 = (2/9)*m_debris*w4
    w19 = (2/3)*a_root*length*m_debris
    w20 = -theta_tug
    w21 = (2/3)*length*m_debris*x_tug
    w22 = (2/3)*d_throat*length*m_debris
    w23 = (1/27)*mu*w17 + w18 + w22
    w24 = -phi_3
    w25 = -(2/3)*length*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + (w3 + (1/6)*mu*w4)*w5 + (w3 + (5/18)*mu*w4)*w6 + (a_root*m_debris + a_root*length*mu + a_root*mu*w0)*w7 + (d_throat*m_debris + w3 + (1/18)*mu*w4)*w8 + length*mu*x_tug + mu*x_tug*w0),
        w2*(m_debris*y_tug + m_tug*y_tug - (-(5/18)*mu*w4 + w9)*w10 - (w9 - (1/6)*mu*w4)*w11 - (-a_root*m_debris - a_root*length*mu - a_root*mu*w0)*w12 - (-d_throat*m_debris + w9 - (1/18)*mu*w4)*w13 + length*mu*y_tug + mu*y_tug*w0),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*w14 + m_debris*(d_throat**2) + m_debris*w15 + m_debris*w16 + m_tug*w15 + m_tug*w16 + ((1/9)*mu*w17 + w18)*ca.cos(phi_1 - phi_2) + ((1/3)*a_root*mu*w4 + w19)*ca.cos(phi_2 + w20) + ((1/3)*mu*x_tug*w4 + w21)*w5 + (w19 + (5/9)*a_root*mu*w4)*ca.cos(phi_1 + w20) + (w21 + (5/9)*mu*x_tug*w4)*w6 + w23*ca.cos(phi_1 + w24) + w23*ca.cos(phi_2 + w24) + (2*a_root*d_throat*m_debris + (1/9)*a_root*mu*w4 + w19)*ca.cos(phi_3 + w20) + (2*a_root*m_debris*x_tug + 2*a_root*length*mu*x_tug + 2*a_root*mu*x_tug*w0)*w7 + (2*d_throat*m_debris*x_tug + (1/9)*mu*x_tug*w4 + w21)*w8 - (-(5/9)*mu*y_tug*w4 + w25)*w10 - (w25 - (1/3)*mu*y_tug*w4)*w11 - (-2*a_root*m_debris*y_tug - 2*a_root*length*mu*y_tug - 2*a_root*mu*y_tug*w0)*w12 - (-2*d_throat*m_debris*y_tug + w25 - (1/9)*mu*y_tug*w4)*w13 + (1/3)*m_debris*w4 + (4/27)*mu*w17 + length*mu*w14 + length*mu*w15 + length*mu*w16 + mu*w14*w0 + mu*w15*w0 + mu*w16*w0 + w22,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/length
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
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.cos(phi_2)
    w3 = ca.sin(theta_tug)
    w4 = ca.sin(phi_1)
    w5 = ca.sin(phi_2)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/3)*length*w1 + (1/6)*length*w2,
        y_tug + a_root*w3 + (1/3)*length*w4 + (1/6)*length*w5,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot + (1/3)*length_dot*w1 + (1/6)*length_dot*w2 - a_root*theta_tug_dot*w3 - (1/3)*length*phi_1_dot*w4 - (1/6)*length*phi_2_dot*w5,
        y_tug_dot + (1/3)*length_dot*w4 + (1/6)*length_dot*w5 + a_root*theta_tug_dot*w0 + (1/3)*length*phi_1_dot*w1 + (1/6)*length*phi_2_dot*w2,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
