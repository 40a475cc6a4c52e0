# Generated code: do not edit by hand.
# Derivation: derivation/profiled.py
# Regenerate: casadock regenerate --links 3 --configuration docking_profiled
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: cf6591b4f317d7e79ffeca681b7883d2e50526caba3e8f88a8cd973b01441c8a
"""
Tug + 3-link profiled probe + debris, docking configuration (see derivation/profiled.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad])
"""

import casadi as ca

CONFIGURATION = 'docking_profiled'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('link_1.mass', 'kg'), ('link_2.mass', 'kg'), ('link_3.mass', 'kg'), ('link_1.centre', 'm'), ('link_2.centre', 'm'), ('link_3.centre', 'm'), ('link_1.inertia', 'kg m^2'), ('link_2.inertia', 'kg m^2'), ('link_3.inertia', 'kg m^2'), ('joint_1.stiffness', 'N m/rad'), ('joint_2.stiffness', 'N m/rad'), ('joint_3.stiffness', 'N m/rad'), ('joint_1.damping', 'N m s/rad'), ('joint_2.damping', 'N m s/rad'), ('joint_3.damping', 'N m s/rad'))
INPUTS_SHA256 = 'cf6591b4f317d7e79ffeca681b7883d2e50526caba3e8f88a8cd973b01441c8a'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad])
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
    w0 = m_link_1 + m_link_2 + m_link_3 + m_tug
    w1 = m_link_1 + m_link_2 + m_link_3
    w2 = -a_root*w1*ca.sin(theta_tug)
    w3 = (1/3)*l_probe*m_link_3
    w4 = c_link_1*m_link_1 + (1/3)*l_probe*m_link_2 + w3
    w5 = -w4*ca.sin(phi_1)
    w6 = c_link_2*m_link_2 + w3
    w7 = -w6*ca.sin(phi_2)
    w8 = -c_link_3*m_link_3*ca.sin(phi_3)
    w9 = a_root*w1*ca.cos(theta_tug)
    w10 = w4*ca.cos(phi_1)
    w11 = w6*ca.cos(phi_2)
    w12 = c_link_3*m_link_3*ca.cos(phi_3)
    w13 = a_root**2
    w14 = -theta_tug
    w15 = a_root*w4*ca.cos(phi_1 + w14)
    w16 = a_root*w6*ca.cos(phi_2 + w14)
    w17 = a_root*c_link_3*m_link_3*ca.cos(phi_3 + w14)
    w18 = l_probe**2
    w19 = (1/9)*m_link_3*w18
    w20 = l_probe*((1/3)*c_link_2*m_link_2 + (1/9)*l_probe*m_link_3)*ca.cos(phi_1 - phi_2)
    w21 = -phi_3
    w22 = (1/3)*c_link_3*l_probe*m_link_3*ca.cos(phi_1 + w21)
    w23 = (1/3)*c_link_3*l_probe*m_link_3*ca.cos(phi_2 + w21)
    out_M = ca.SX(ca.Sparsity.triplet(9, 9, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 6, 7, 8]), ca.vertcat(
        w0,
        w2,
        w5,
        w7,
        w8,
        w0,
        w9,
        w10,
        w11,
        w12,
        w2,
        w9,
        J_tug + m_link_1*w13 + m_link_2*w13 + m_link_3*w13,
        w15,
        w16,
        w17,
        w5,
        w10,
        w15,
        J_link_1 + m_link_1*(c_link_1**2) + (1/9)*m_link_2*w18 + w19,
        w20,
        w22,
        w7,
        w11,
        w16,
        w20,
        J_link_2 + m_link_2*(c_link_2**2) + w19,
        w23,
        w8,
        w12,
        w17,
        w22,
        w23,
        J_link_3 + m_link_3*(c_link_3**2),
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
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
    w75 = phi_1_dot**2
    w76 = (1/3)*l_probe*m_link_3
    w77 = c_link_1*m_link_1 + (1/3)*l_probe*m_link_2 + w76
    w78 = phi_2_dot**2
    w79 = c_link_2*m_link_2 + w76
    w80 = theta_tug_dot**2
    w81 = m_link_1 + m_link_2 + m_link_3
    w82 = phi_3_dot**2
    w83 = 1/v_slip
    w84 = -(1/3)*l_probe*w3*w2*w16
    w85 = -(1/3)*l_probe*w3*w0*w25 + w84
    w86 = -(1/3)*l_probe*w3*w2*w18
    w87 = -(1/3)*l_probe*w3*w0*w27 + w86
    w88 = -(1/3)*l_probe*w3*w2*w20
    w89 = -(1/3)*l_probe*w3*w0*w29 + w88
    w90 = w3*w2*w46
    w91 = w90 - w3*w0*w48
    w92 = a_root*w3*w2*w11
    w93 = w92 - a_root*w3*w0*w21
    w94 = ca.tanh(w83*(phi_1_dot*w85 + phi_2_dot*w87 + phi_3_dot*w89 + theta_debris_dot*w91 + theta_tug_dot*w93 + x_debris_dot*w72 + x_tug_dot*w73 + y_debris_dot*w64 + y_tug_dot*w71))
    w95 = w84 + (1/3)*l_probe*w3*w0*w25
    w96 = w86 + (1/3)*l_probe*w3*w0*w27
    w97 = w88 + (1/3)*l_probe*w3*w0*w29
    w98 = w3*w0*w48 + w90
    w99 = a_root*w3*w0*w21 + w92
    w100 = ca.tanh(w83*(phi_1_dot*w95 + phi_2_dot*w96 + phi_3_dot*w97 + theta_debris_dot*w98 + theta_tug_dot*w99 + x_debris_dot*w60 + x_tug_dot*w57 + y_debris_dot*w54 + y_tug_dot*w8))
    w101 = phi_1_dot - theta_tug_dot
    w102 = phi_1 + w9
    w103 = ca.sin(w102)
    w104 = ca.sin(phi_2 + w9)
    w105 = ca.sin(phi_3 + w9)
    w106 = phi_2_dot - phi_1_dot
    w107 = phi_2 - phi_1
    w108 = (1/3)*c_link_2*m_link_2 + (1/9)*l_probe*m_link_3
    w109 = -phi_2
    w110 = ca.sin(phi_1 + w109)
    w111 = -phi_3
    w112 = ca.sin(phi_1 + w111)
    w113 = phi_3_dot - phi_2_dot
    w114 = phi_3 + w109
    w115 = ca.sin(phi_2 + w111)
    out_F = ca.SX(ca.Sparsity.triplet(9, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8], [0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w63 + w64*w74 + w75*w77*ca.cos(phi_1) + w78*w79*ca.cos(phi_2) + a_root*w80*w81*ca.cos(theta_tug) + c_link_3*m_link_3*w82*ca.cos(phi_3) - mu_f*w73*w74*w94 - mu_f*w57*w63*w100,
        w73*w74 + w60*w63 + w75*w77*ca.sin(phi_1) + w78*w79*ca.sin(phi_2) + a_root*w80*w81*ca.sin(theta_tug) + c_link_3*m_link_3*w82*ca.sin(phi_3) - mu_f*w8*w63*w100 - mu_f*w71*w74*w94,
        d_joint_1*w101 + k_joint_1*w102 + w70*w74 + w51*w63 + a_root*w75*w77*w103 + a_root*w78*w79*w104 - mu_f*w99*w63*w100 - mu_f*w93*w74*w94 + a_root*c_link_3*m_link_3*w82*w105,
        d_joint_2*w106 + k_joint_2*w107 + w35*w63 + w66*w74 - d_joint_1*w101 - k_joint_1*w102 - a_root*w80*w77*w103 - l_probe*w78*w108*w110 - mu_f*w85*w74*w94 - mu_f*w95*w63*w100 - (1/3)*c_link_3*l_probe*m_link_3*w82*w112,
        d_joint_3*w113 + k_joint_3*w114 + w37*w63 + w67*w74 - d_joint_2*w106 - k_joint_2*w107 + l_probe*w75*w108*w110 - a_root*w80*w79*w104 - mu_f*w87*w74*w94 - mu_f*w96*w63*w100 - (1/3)*c_link_3*l_probe*m_link_3*w82*w115,
        w39*w63 + w68*w74 - d_joint_3*w113 - k_joint_3*w114 - mu_f*w89*w74*w94 - mu_f*w97*w63*w100 - a_root*c_link_3*m_link_3*w80*w105 + (1/3)*c_link_3*l_probe*m_link_3*w75*w112 + (1/3)*c_link_3*l_probe*m_link_3*w78*w115,
        w71*w74 + w54*w63 - mu_f*w60*w63*w100 - mu_f*w72*w74*w94,
        w57*w63 + w72*w74 - mu_f*w64*w74*w94 - mu_f*w54*w63*w100,
        w69*w74 + w49*w63 - mu_f*w98*w63*w100 - mu_f*w91*w74*w94,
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = (1/9)*m_link_3*w0
    w2 = a_root**2
    w3 = m_link_1 + m_link_2 + m_link_3 + m_tug
    w4 = (1/3)*l_probe*m_link_3
    w5 = c_link_1*m_link_1 + (1/3)*l_probe*m_link_2 + w4
    w6 = c_link_2*m_link_2 + w4
    w7 = -theta_tug
    w8 = phi_1 + w7
    w9 = m_link_1 + m_link_2 + m_link_3
    w10 = -phi_2
    w11 = -phi_3
    w12 = R_exit - R_throat
    w13 = -d_throat
    w14 = d_exit + w13
    w15 = 1/ca.sqrt(w12**2 + w14**2)
    w16 = theta_debris + w7
    w17 = ca.sin(w16)
    w18 = x_tug - x_debris
    w19 = ca.sin(theta_debris)
    w20 = y_tug - y_debris
    w21 = ca.cos(theta_debris)
    w22 = -theta_debris
    w23 = phi_1 + w22
    w24 = ca.sin(w23)
    w25 = phi_2 + w22
    w26 = ca.sin(w25)
    w27 = phi_3 + w22
    w28 = ca.sin(w27)
    w29 = a_root*ca.cos(w16)
    w30 = w18*w21
    w31 = -(y_debris - y_tug)*w19
    w32 = (1/3)*l_probe*ca.cos(w23)
    w33 = (1/3)*l_probe*ca.cos(w25)
    w34 = (1/3)*l_probe*ca.cos(w27)
    w35 = w12*(w13 + w29 + w30 + w31 + w32 + w33 + w34)/w14
    w36 = R_throat + a_root*w17 + w18*w19 - w20*w21 - (1/3)*l_probe*w24 - (1/3)*l_probe*w26 - (1/3)*l_probe*w28 + w35
    w37 = -r_tip
    w38 = w29 + w30 + w31 + w32 + w33 + w34
    w39 = ca.if_else(ca.logic_and((d_exit >= w38), (d_throat <= w38)), 1, 0)
    w40 = R_throat + w20*w21 - a_root*w17 - w18*w19 + (1/3)*l_probe*w24 + (1/3)*l_probe*w26 + (1/3)*l_probe*w28 + w35
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(phi_1_dot**2)*(J_link_1 + m_link_1*(c_link_1**2) + (1/9)*m_link_2*w0 + w1) + (1/2)*(phi_2_dot**2)*(J_link_2 + m_link_2*(c_link_2**2) + w1) + (1/2)*(phi_3_dot**2)*(J_link_3 + m_link_3*(c_link_3**2)) + (1/2)*(theta_tug_dot**2)*(J_tug + m_link_1*w2 + m_link_2*w2 + m_link_3*w2) + (1/2)*(x_tug_dot**2)*w3 + (1/2)*(y_tug_dot**2)*w3 + phi_1_dot*y_tug_dot*w5*ca.cos(phi_1) + phi_2_dot*y_tug_dot*w6*ca.cos(phi_2) - phi_1_dot*x_tug_dot*w5*ca.sin(phi_1) - phi_2_dot*x_tug_dot*w6*ca.sin(phi_2) + a_root*phi_1_dot*theta_tug_dot*w5*ca.cos(w8) + a_root*phi_2_dot*theta_tug_dot*w6*ca.cos(phi_2 + w7) + a_root*theta_tug_dot*y_tug_dot*w9*ca.cos(theta_tug) + c_link_3*m_link_3*phi_3_dot*y_tug_dot*ca.cos(phi_3) + l_probe*phi_1_dot*phi_2_dot*((1/3)*c_link_2*m_link_2 + (1/9)*l_probe*m_link_3)*ca.cos(phi_1 + w10) - a_root*theta_tug_dot*x_tug_dot*w9*ca.sin(theta_tug) - c_link_3*m_link_3*phi_3_dot*x_tug_dot*ca.sin(phi_3) + a_root*c_link_3*m_link_3*phi_3_dot*theta_tug_dot*ca.cos(phi_3 + w7) + (1/3)*c_link_3*l_probe*m_link_3*phi_1_dot*phi_3_dot*ca.cos(phi_1 + w11) + (1/3)*c_link_3*l_probe*m_link_3*phi_2_dot*phi_3_dot*ca.cos(phi_2 + w11),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_joint_1*(w8**2) + (1/2)*k_joint_2*((phi_2 - phi_1)**2) + (1/2)*k_joint_3*((phi_3 + w10)**2),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w15*w14*w36 > 0), (1/2)*c_N*((w37 + w15*w14*w36)**2)*w39, 0) + ca.if_else((r_tip - w15*w14*w40 > 0), (1/2)*c_N*((w37 + w15*w14*w40)**2)*w39, 0),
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
    w0 = c_link_2*m_link_2*phi_2_dot + (1/3)*l_probe*m_link_3*phi_2_dot
    w1 = ca.sin(phi_2)
    w2 = a_root*m_link_1*theta_tug_dot + a_root*m_link_2*theta_tug_dot + a_root*m_link_3*theta_tug_dot
    w3 = ca.sin(theta_tug)
    w4 = c_link_1*m_link_1*phi_1_dot + (1/3)*l_probe*m_link_2*phi_1_dot + (1/3)*l_probe*m_link_3*phi_1_dot
    w5 = ca.sin(phi_1)
    w6 = ca.sin(phi_3)
    w7 = ca.cos(phi_2)
    w8 = ca.cos(theta_tug)
    w9 = ca.cos(phi_1)
    w10 = ca.cos(phi_3)
    w11 = -theta_tug
    w12 = (1/3)*c_link_3*l_probe*m_link_3*phi_3_dot
    w13 = -phi_3
    w14 = (1/3)*l_probe*m_link_3*y_tug_dot
    w15 = l_probe**2
    w16 = (1/9)*m_link_3*phi_1_dot*w15
    w17 = (1/9)*m_link_3*phi_2_dot*w15
    w18 = (1/3)*a_root*l_probe*m_link_3*theta_tug_dot
    w19 = (1/3)*l_probe*m_link_3*x_tug_dot
    w20 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_link_1*x_tug_dot + m_link_2*x_tug_dot + m_link_3*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w2*w3 - w4*w5 - c_link_3*m_link_3*phi_3_dot*w6,
        m_debris*y_debris_dot + m_link_1*y_tug_dot + m_link_2*y_tug_dot + m_link_3*y_tug_dot + m_tug*y_tug_dot + w0*w7 + w2*w8 + w4*w9 + c_link_3*m_link_3*phi_3_dot*w10,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_link_1*phi_1_dot + J_link_2*phi_2_dot + J_link_3*phi_3_dot + J_tug*theta_tug_dot + (c_link_3*m_link_3*y_tug_dot + c_link_3*m_link_3*phi_3_dot*x_tug)*w10 + (a_root*c_link_3*m_link_3*phi_3_dot + a_root*c_link_3*m_link_3*theta_tug_dot)*ca.cos(phi_3 + w11) + ((1/3)*c_link_3*l_probe*m_link_3*phi_1_dot + w12)*ca.cos(phi_1 + w13) + ((1/3)*c_link_3*l_probe*m_link_3*phi_2_dot + w12)*ca.cos(phi_2 + w13) + (c_link_2*m_link_2*y_tug_dot + w14 + c_link_2*m_link_2*phi_2_dot*x_tug + (1/3)*l_probe*m_link_3*phi_2_dot*x_tug)*w7 + (w16 + w17 + (1/3)*c_link_2*l_probe*m_link_2*phi_1_dot + (1/3)*c_link_2*l_probe*m_link_2*phi_2_dot)*ca.cos(phi_1 - phi_2) + (a_root*c_link_2*m_link_2*phi_2_dot + a_root*c_link_2*m_link_2*theta_tug_dot + (1/3)*a_root*l_probe*m_link_3*phi_2_dot + w18)*ca.cos(phi_2 + w11) + (a_root*m_link_1*y_tug_dot + a_root*m_link_2*y_tug_dot + a_root*m_link_3*y_tug_dot + a_root*m_link_1*theta_tug_dot*x_tug + a_root*m_link_2*theta_tug_dot*x_tug + a_root*m_link_3*theta_tug_dot*x_tug)*w8 + (c_link_1*m_link_1*y_tug_dot + (1/3)*l_probe*m_link_2*y_tug_dot + w14 + c_link_1*m_link_1*phi_1_dot*x_tug + (1/3)*l_probe*m_link_2*phi_1_dot*x_tug + (1/3)*l_probe*m_link_3*phi_1_dot*x_tug)*w9 + (a_root*c_link_1*m_link_1*phi_1_dot + a_root*c_link_1*m_link_1*theta_tug_dot + (1/3)*a_root*l_probe*m_link_2*phi_1_dot + (1/3)*a_root*l_probe*m_link_2*theta_tug_dot + (1/3)*a_root*l_probe*m_link_3*phi_1_dot + w18)*ca.cos(phi_1 + w11) - (c_link_3*m_link_3*x_tug_dot - c_link_3*m_link_3*phi_3_dot*y_tug)*w6 - (c_link_2*m_link_2*x_tug_dot + w19 - c_link_2*m_link_2*phi_2_dot*y_tug - (1/3)*l_probe*m_link_3*phi_2_dot*y_tug)*w1 - (a_root*m_link_1*x_tug_dot + a_root*m_link_2*x_tug_dot + a_root*m_link_3*x_tug_dot - a_root*m_link_1*theta_tug_dot*y_tug - a_root*m_link_2*theta_tug_dot*y_tug - a_root*m_link_3*theta_tug_dot*y_tug)*w3 - (c_link_1*m_link_1*x_tug_dot + (1/3)*l_probe*m_link_2*x_tug_dot + w19 - c_link_1*m_link_1*phi_1_dot*y_tug - (1/3)*l_probe*m_link_2*phi_1_dot*y_tug - (1/3)*l_probe*m_link_3*phi_1_dot*y_tug)*w5 + m_debris*x_debris*y_debris_dot + m_link_1*phi_1_dot*(c_link_1**2) + m_link_1*theta_tug_dot*w20 + m_link_1*x_tug*y_tug_dot + m_link_2*phi_2_dot*(c_link_2**2) + m_link_2*theta_tug_dot*w20 + m_link_2*x_tug*y_tug_dot + m_link_3*phi_3_dot*(c_link_3**2) + m_link_3*theta_tug_dot*w20 + m_link_3*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_link_1*x_tug_dot*y_tug - m_link_2*x_tug_dot*y_tug - m_link_3*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + (1/9)*m_link_2*phi_1_dot*w15 + w16 + w17,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 9)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_tug
    w1 = 1/w0
    w2 = (1/3)*l_probe*m_link_3
    w3 = ca.cos(phi_2)
    w4 = ca.cos(theta_tug)
    w5 = ca.cos(phi_1)
    w6 = ca.cos(phi_3)
    w7 = -(1/3)*l_probe*m_link_3
    w8 = ca.sin(phi_2)
    w9 = ca.sin(theta_tug)
    w10 = ca.sin(phi_1)
    w11 = ca.sin(phi_3)
    w12 = a_root**2
    w13 = x_tug**2
    w14 = y_tug**2
    w15 = l_probe**2
    w16 = (2/9)*m_link_3*w15
    w17 = (2/3)*a_root*l_probe*m_link_3
    w18 = -theta_tug
    w19 = (2/3)*l_probe*m_link_3*x_tug
    w20 = -(2/3)*l_probe*m_link_3*y_tug
    w21 = -phi_3
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_link_1*x_tug + m_link_2*x_tug + m_link_3*x_tug + m_tug*x_tug + (c_link_2*m_link_2 + w2)*w3 + (a_root*m_link_1 + a_root*m_link_2 + a_root*m_link_3)*w4 + (c_link_1*m_link_1 + (1/3)*l_probe*m_link_2 + w2)*w5 + c_link_3*m_link_3*w6),
        w1*(m_debris*y_debris + m_link_1*y_tug + m_link_2*y_tug + m_link_3*y_tug + m_tug*y_tug - (-c_link_2*m_link_2 + w7)*w8 - (-a_root*m_link_1 - a_root*m_link_2 - a_root*m_link_3)*w9 - (-c_link_1*m_link_1 - (1/3)*l_probe*m_link_2 + w7)*w10 + c_link_3*m_link_3*w11),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_link_1 + J_link_2 + J_link_3 + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_link_1*w12 + m_link_1*(c_link_1**2) + m_link_1*w13 + m_link_1*w14 + m_link_2*w12 + m_link_2*(c_link_2**2) + m_link_2*w13 + m_link_2*w14 + m_link_3*w12 + m_link_3*(c_link_3**2) + m_link_3*w13 + m_link_3*w14 + m_tug*w13 + m_tug*w14 + (w16 + (2/3)*c_link_2*l_probe*m_link_2)*ca.cos(phi_1 - phi_2) + (2*a_root*c_link_2*m_link_2 + w17)*ca.cos(phi_2 + w18) + (2*c_link_2*m_link_2*x_tug + w19)*w3 + (2*a_root*c_link_1*m_link_1 + (2/3)*a_root*l_probe*m_link_2 + w17)*ca.cos(phi_1 + w18) + (2*a_root*m_link_1*x_tug + 2*a_root*m_link_2*x_tug + 2*a_root*m_link_3*x_tug)*w4 + (2*c_link_1*m_link_1*x_tug + (2/3)*l_probe*m_link_2*x_tug + w19)*w5 - (-2*c_link_2*m_link_2*y_tug + w20)*w8 - (-2*a_root*m_link_1*y_tug - 2*a_root*m_link_2*y_tug - 2*a_root*m_link_3*y_tug)*w9 - (-2*c_link_1*m_link_1*y_tug - (2/3)*l_probe*m_link_2*y_tug + w20)*w10 + (1/9)*m_link_2*w15 + w16 + 2*a_root*c_link_3*m_link_3*ca.cos(phi_3 + w18) + 2*c_link_3*m_link_3*x_tug*w6 + 2*c_link_3*m_link_3*y_tug*w11 + (2/3)*c_link_3*l_probe*m_link_3*ca.cos(phi_1 + w21) + (2/3)*c_link_3*l_probe*m_link_3*ca.cos(phi_2 + w21),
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
    out_moments = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -d_joint_1*(phi_1_dot - theta_tug_dot) - k_joint_1*(phi_1 - theta_tug),
        -d_joint_2*(phi_2_dot - phi_1_dot) - k_joint_2*(phi_2 - phi_1),
        -d_joint_3*(phi_3_dot - phi_2_dot) - k_joint_3*(phi_3 - phi_2),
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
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
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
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
    The nozzle's wall at axial position s in the debris frame [m]: its radius
    R(s) [m] and the largest |zeta| of the tip's centre clear of it, R(s) - r_tip / cos(alpha) [m].
    """
    s = ca.SX.sym("s", 1)
    s_axial = s[0]
    p = ca.SX.sym("p", 30)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, c_link_1, c_link_2, c_link_3, J_link_1, J_link_2, J_link_3, k_joint_1, k_joint_2, k_joint_3, d_joint_1, d_joint_2, d_joint_3 = ca.vertsplit(p)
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
