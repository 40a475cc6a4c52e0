# Generated code: do not edit by hand.
# Derivation: derivation/profiled_retraction.py
# Regenerate: casadock regenerate --links 3 --configuration retraction_profiled
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: fde50a425f69aa69089598dd814f6c286622aa7e5b3acb5d689c4e4c29bd8c1c
"""
Tug + 3-link profiled probe + debris, welded retraction configuration (see
derivation/profiled_retraction.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_3.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_3.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_3.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], link_3.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_3.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
"""

import casadi as ca

CONFIGURATION = 'retraction_profiled'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('link_1.mass', 'kg'), ('link_2.mass', 'kg'), ('link_3.mass', 'kg'), ('link_1.mass_dl', 'kg/m'), ('link_2.mass_dl', 'kg/m'), ('link_3.mass_dl', 'kg/m'), ('link_1.centre', 'm'), ('link_2.centre', 'm'), ('link_3.centre', 'm'), ('link_1.centre_dl', '1'), ('link_2.centre_dl', '1'), ('link_3.centre_dl', '1'), ('link_1.centre_dl2', '1/m'), ('link_2.centre_dl2', '1/m'), ('link_3.centre_dl2', '1/m'), ('link_1.inertia', 'kg m^2'), ('link_2.inertia', 'kg m^2'), ('link_3.inertia', 'kg m^2'), ('link_1.inertia_dl', 'kg m'), ('link_2.inertia_dl', 'kg m'), ('link_3.inertia_dl', 'kg m'), ('joint_1.stiffness', 'N m/rad'), ('joint_2.stiffness', 'N m/rad'), ('joint_3.stiffness', 'N m/rad'), ('joint_1.stiffness_dl', 'N/rad'), ('joint_2.stiffness_dl', 'N/rad'), ('joint_3.stiffness_dl', 'N/rad'), ('joint_1.damping', 'N m s/rad'), ('joint_2.damping', 'N m s/rad'), ('joint_3.damping', 'N m s/rad'), ('stowed.mass', 'kg'), ('stowed.mass_dl', 'kg/m'))
INPUTS_SHA256 = 'fde50a425f69aa69089598dd814f6c286622aa7e5b3acb5d689c4e4c29bd8c1c'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_3.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_3.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_3.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], link_3.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_3.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed + m_tug
    w1 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed
    w2 = -a_root*w1*ca.sin(theta_tug)
    w3 = (1/3)*length*m_debris
    w4 = (1/3)*length*m_link_3
    w5 = c_link_1*m_link_1 + w3 + (1/3)*length*m_link_2 + w4
    w6 = ca.sin(phi_1)
    w7 = -w5*w6
    w8 = c_link_2*m_link_2 + w3 + w4
    w9 = ca.sin(phi_2)
    w10 = -w8*w9
    w11 = c_link_3*m_link_3 + d_throat*m_debris + w3
    w12 = ca.sin(phi_3)
    w13 = -w11*w12
    w14 = (1/3)*m_debris
    w15 = w14 + dc_link_3*m_link_3
    w16 = ca.cos(phi_3)
    w17 = (1/3)*m_link_3
    w18 = w14 + w17 + dc_link_2*m_link_2
    w19 = ca.cos(phi_2)
    w20 = w14 + (1/3)*m_link_2 + w17 + dc_link_1*m_link_1
    w21 = ca.cos(phi_1)
    w22 = w15*w16 + w18*w19 + w20*w21
    w23 = a_root*w1*ca.cos(theta_tug)
    w24 = w5*w21
    w25 = w8*w19
    w26 = w11*w16
    w27 = w15*w12 + w18*w9 + w20*w6
    w28 = a_root**2
    w29 = -theta_tug
    w30 = phi_1 + w29
    w31 = a_root*w5*ca.cos(w30)
    w32 = phi_2 + w29
    w33 = a_root*w8*ca.cos(w32)
    w34 = phi_3 + w29
    w35 = a_root*w11*ca.cos(w34)
    w36 = a_root*w15*ca.sin(w34) + a_root*w18*ca.sin(w32) + a_root*w20*ca.sin(w30)
    w37 = length**2
    w38 = (1/9)*m_debris*w37
    w39 = (1/9)*m_link_3*w37
    w40 = (1/9)*length*m_debris
    w41 = (1/3)*c_link_2*m_link_2 + w40 + (1/9)*length*m_link_3
    w42 = phi_1 - phi_2
    w43 = ca.cos(w42)
    w44 = length*w41*w43
    w45 = (1/3)*c_link_3*m_link_3 + (1/3)*d_throat*m_debris + w40
    w46 = -phi_3
    w47 = phi_1 + w46
    w48 = ca.cos(w47)
    w49 = length*w45*w48
    w50 = (1/9)*m_debris
    w51 = w50 + (1/3)*dc_link_3*m_link_3
    w52 = ca.sin(w47)
    w53 = ca.sin(w42)
    w54 = -length*w51*w52 - length*(w50 + (1/9)*m_link_3 + (1/3)*dc_link_2*m_link_2)*w53
    w55 = phi_2 + w46
    w56 = ca.cos(w55)
    w57 = length*w45*w56
    w58 = ca.sin(w55)
    w59 = w41*w53 - length*w51*w58
    w60 = w45*w52 + w45*w58
    w61 = (2/9)*m_link_3
    w62 = (2/9)*m_debris
    w63 = w62 + (2/3)*dc_link_3*m_link_3
    out_M = ca.SX(ca.Sparsity.triplet(7, 7, [0, 2, 3, 4, 5, 6, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6, 0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6]), ca.vertcat(
        w0,
        w2,
        w7,
        w10,
        w13,
        w22,
        w0,
        w23,
        w24,
        w25,
        w26,
        w27,
        w2,
        w23,
        J_tug + m_debris*w28 + m_link_1*w28 + m_link_2*w28 + m_link_3*w28 + m_stowed*w28,
        w31,
        w33,
        w35,
        w36,
        w7,
        w24,
        w31,
        J_link_1 + m_link_1*(c_link_1**2) + w38 + (1/9)*m_link_2*w37 + w39,
        w44,
        w49,
        w54,
        w10,
        w25,
        w33,
        w44,
        J_link_2 + m_link_2*(c_link_2**2) + w38 + w39,
        w57,
        w59,
        w13,
        w26,
        w35,
        w49,
        w57,
        J_debris + J_link_3 + m_debris*(d_throat**2) + m_link_3*(c_link_3**2) + w38 + (2/3)*d_throat*length*m_debris,
        w60,
        w22,
        w27,
        w36,
        w54,
        w59,
        w60,
        w14 + (1/9)*m_link_2 + w61 + m_link_1*(dc_link_1**2) + m_link_2*(dc_link_2**2) + m_link_3*(dc_link_3**2) + w63*w48 + w63*w56 + (w62 + w61 + (2/3)*dc_link_2*m_link_2)*w43,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers minus the velocity-product and variable-mass inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = phi_3_dot**2
    w1 = length_dot**2
    w2 = c_link_3*m_link_3*w0 + d_throat*m_debris*w0 - dc_link_3*dm_link_3*w1 - ddc_link_3*m_link_3*w1 + (1/3)*length*m_debris*w0
    w3 = ca.cos(phi_3)
    w4 = -(1/3)*dm_link_3*w1
    w5 = phi_2_dot**2
    w6 = w4 + c_link_2*m_link_2*w5 - dc_link_2*dm_link_2*w1 - ddc_link_2*m_link_2*w1 + (1/3)*length*m_debris*w5 + (1/3)*length*m_link_3*w5
    w7 = ca.cos(phi_2)
    w8 = phi_1_dot**2
    w9 = -(1/3)*dm_link_2*w1 + w4 + c_link_1*m_link_1*w8 - dc_link_1*dm_link_1*w1 - ddc_link_1*m_link_1*w1 + (1/3)*length*m_debris*w8 + (1/3)*length*m_link_2*w8 + (1/3)*length*m_link_3*w8
    w10 = ca.cos(phi_1)
    w11 = theta_tug_dot**2
    w12 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed
    w13 = ca.cos(theta_tug)
    w14 = (2/3)*m_debris
    w15 = (2/3)*m_link_3
    w16 = c_link_1*dm_link_1
    w17 = (1/3)*dm_link_2*length
    w18 = (1/3)*dm_link_3*length
    w19 = w14 + (2/3)*m_link_2 + w15 + w16 + 2*dc_link_1*m_link_1 + w17 + w18
    w20 = ca.sin(phi_1)
    w21 = c_link_2*dm_link_2
    w22 = w14 + w15 + w21 + 2*dc_link_2*m_link_2 + w18
    w23 = ca.sin(phi_2)
    w24 = w14 + c_link_3*dm_link_3 + 2*dc_link_3*m_link_3
    w25 = ca.sin(phi_3)
    w26 = dm_link_1 + dm_link_2 + dm_link_3 + dm_stowed
    w27 = ca.sin(theta_tug)
    w28 = phi_1_dot - theta_tug_dot
    w29 = -theta_tug
    w30 = phi_1 + w29
    w31 = phi_3 + w29
    w32 = ca.sin(w31)
    w33 = phi_2 + w29
    w34 = ca.sin(w33)
    w35 = ca.sin(w30)
    w36 = a_root**2
    w37 = ca.cos(w30)
    w38 = ca.cos(w33)
    w39 = ca.cos(w31)
    w40 = phi_2_dot - phi_1_dot
    w41 = phi_2 - phi_1
    w42 = -(1/3)*ddc_link_3*m_link_3*w1
    w43 = (1/3)*c_link_3*m_link_3*w0
    w44 = (1/3)*d_throat*m_debris*w0
    w45 = (1/9)*length*m_debris*w0
    w46 = -(1/3)*dc_link_3*dm_link_3*w1 + w42 + w43 + w44 + w45
    w47 = -phi_3
    w48 = phi_1 + w47
    w49 = ca.sin(w48)
    w50 = -(1/3)*ddc_link_2*m_link_2*w1
    w51 = (1/3)*c_link_2*m_link_2*w5
    w52 = (1/9)*length*m_debris*w5
    w53 = (1/9)*length*m_link_3*w5
    w54 = -phi_2
    w55 = phi_1 + w54
    w56 = ca.sin(w55)
    w57 = w16 + w17 + w18
    w58 = (1/3)*length*m_debris
    w59 = (1/3)*length*m_link_3
    w60 = c_link_1**2
    w61 = length**2
    w62 = (2/9)*m_debris
    w63 = ca.cos(w55)
    w64 = w62 + (1/3)*c_link_3*dm_link_3 + (2/3)*dc_link_3*m_link_3
    w65 = ca.cos(w48)
    w66 = phi_3_dot - phi_2_dot
    w67 = phi_3 + w54
    w68 = (1/9)*m_debris*w61*w8
    w69 = phi_2 + w47
    w70 = ca.sin(w69)
    w71 = w21 + w18
    w72 = c_link_2**2
    w73 = (2/9)*length*m_debris
    w74 = ca.cos(w69)
    w75 = -(1/3)*c_link_3*dm_link_3*w1
    w76 = c_link_3**2
    w77 = (2/3)*c_link_3*m_link_3 + (2/3)*d_throat*m_debris + w73 + (1/3)*c_link_3*dm_link_3*length
    w78 = -(2/3)*dc_link_3*dm_link_3*w1
    w79 = (1/9)*length*m_debris*w8
    w80 = -(2/9)*dm_link_3*w1
    w81 = (1/9)*length*m_link_3*w8
    w82 = x_tug_dot**2
    w83 = y_tug_dot**2
    w84 = w36*w11
    w85 = dc_link_1**2
    w86 = -2*a_root*theta_tug_dot*x_tug_dot*w27
    w87 = 2*a_root*theta_tug_dot*y_tug_dot*w13
    w88 = dc_link_2**2
    w89 = (2/3)*length_dot*x_tug_dot
    w90 = (w89 + (2/3)*length*phi_1_dot*y_tug_dot)*w10
    w91 = -(2/3)*length_dot*y_tug_dot
    w92 = -(w91 + (2/3)*length*phi_1_dot*x_tug_dot)*w20
    w93 = (1/9)*w61*w8
    w94 = (2/3)*a_root*length_dot*theta_tug_dot*w35
    w95 = (2/3)*a_root*length*phi_1_dot*theta_tug_dot*w37
    w96 = (2/9)*w1
    w97 = dc_link_3**2
    w98 = (2/3)*dc_link_3*w1
    w99 = (2/3)*c_link_3*length_dot*phi_3_dot
    w100 = -(2/9)*m_debris*phi_1_dot
    w101 = (2/9)*m_debris*phi_3_dot
    w102 = (1/3)*c_link_3*dm_link_3*phi_3_dot
    w103 = (2/3)*dc_link_3*m_link_3*phi_3_dot
    w104 = (1/3)*m_debris
    w105 = (1/3)*m_link_3
    w106 = (1/3)*dm_link_3
    w107 = w106 + dc_link_2*dm_link_2
    w108 = (1/3)*dm_link_2 + w106 + dc_link_1*dm_link_1
    out_F = ca.SX(ca.Sparsity.triplet(7, 1, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w2*w3 + w6*w7 + w9*w10 - dm_link_1*length_dot*x_tug_dot - dm_link_2*length_dot*x_tug_dot - dm_link_3*length_dot*x_tug_dot - dm_stowed*length_dot*x_tug_dot + a_root*w11*w12*w13 + length_dot*phi_1_dot*w19*w20 + length_dot*phi_2_dot*w22*w23 + length_dot*phi_3_dot*w24*w25 + a_root*length_dot*theta_tug_dot*w26*w27,
        w2*w25 + w6*w23 + w9*w20 - dm_link_1*length_dot*y_tug_dot - dm_link_2*length_dot*y_tug_dot - dm_link_3*length_dot*y_tug_dot - dm_stowed*length_dot*y_tug_dot + a_root*w11*w12*w27 - length_dot*phi_1_dot*w19*w10 - length_dot*phi_2_dot*w22*w7 - length_dot*phi_3_dot*w24*w3 - a_root*length_dot*theta_tug_dot*w26*w13,
        d_joint_1*w28 + k_joint_1*w30 + a_root*w2*w32 + a_root*w6*w34 + a_root*w9*w35 - dm_link_1*length_dot*theta_tug_dot*w36 - dm_link_2*length_dot*theta_tug_dot*w36 - dm_link_3*length_dot*theta_tug_dot*w36 - dm_stowed*length_dot*theta_tug_dot*w36 + a_root*length_dot*x_tug_dot*w26*w27 - a_root*length_dot*phi_1_dot*w19*w37 - a_root*length_dot*phi_2_dot*w22*w38 - a_root*length_dot*phi_3_dot*w24*w39 - a_root*length_dot*y_tug_dot*w26*w13,
        d_joint_2*w40 + k_joint_2*w41 - d_joint_1*w28 - k_joint_1*w30 - dJ_link_1*length_dot*phi_1_dot - length*w46*w49 - length*(-(1/9)*dm_link_3*w1 - (1/3)*dc_link_2*dm_link_2*w1 + w50 + w51 + w52 + w53)*w56 + length_dot*x_tug_dot*w57*w20 - a_root*w11*(c_link_1*m_link_1 + w58 + (1/3)*length*m_link_2 + w59)*w35 - dm_link_1*length_dot*phi_1_dot*w60 - length_dot*y_tug_dot*w57*w10 - (2/9)*length*length_dot*m_debris*phi_1_dot - (2/9)*length*length_dot*m_link_2*phi_1_dot - (2/9)*length*length_dot*m_link_3*phi_1_dot - (1/9)*dm_link_2*length_dot*phi_1_dot*w61 - (1/9)*dm_link_3*length_dot*phi_1_dot*w61 - a_root*length_dot*theta_tug_dot*w57*w37 - length*length_dot*phi_2_dot*(w62 + (2/9)*m_link_3 + (1/3)*c_link_2*dm_link_2 + (1/9)*dm_link_3*length + (2/3)*dc_link_2*m_link_2)*w63 - length*length_dot*phi_3_dot*w64*w65 - 2*c_link_1*dc_link_1*length_dot*m_link_1*phi_1_dot,
        d_joint_3*w66 + k_joint_3*w67 + (-(1/3)*c_link_2*dm_link_2*w1 - (1/9)*dm_link_3*length*w1 + w68 + (1/9)*m_link_3*w61*w8 + (1/3)*c_link_2*length*m_link_2*w8)*w56 - d_joint_2*w40 - k_joint_2*w41 - dJ_link_2*length_dot*phi_2_dot - length*w46*w70 + length_dot*x_tug_dot*w71*w23 - a_root*w11*(c_link_2*m_link_2 + w58 + w59)*w34 - dm_link_2*length_dot*phi_2_dot*w72 - length_dot*phi_1_dot*((1/9)*dm_link_3*w61 + (2/3)*c_link_2*m_link_2 + w73 + (2/9)*length*m_link_3 + (1/3)*c_link_2*dm_link_2*length)*w63 - length_dot*y_tug_dot*w71*w7 - (2/9)*length*length_dot*m_debris*phi_2_dot - (2/9)*length*length_dot*m_link_3*phi_2_dot - (1/9)*dm_link_3*length_dot*phi_2_dot*w61 - a_root*length_dot*theta_tug_dot*w71*w38 - length*length_dot*phi_3_dot*w64*w74 - 2*c_link_2*dc_link_2*length_dot*m_link_2*phi_2_dot,
        (w75 + w68 + (1/3)*c_link_3*length*m_link_3*w8 + (1/3)*d_throat*length*m_debris*w8)*w49 + (w75 + (1/9)*m_debris*w61*w5 + (1/3)*c_link_3*length*m_link_3*w5 + (1/3)*d_throat*length*m_debris*w5)*w70 - d_joint_3*w66 - k_joint_3*w67 - dJ_link_3*length_dot*phi_3_dot - a_root*w11*(c_link_3*m_link_3 + d_throat*m_debris + w58)*w32 - dm_link_3*length_dot*phi_3_dot*w76 - length_dot*phi_1_dot*w77*w65 - length_dot*phi_2_dot*w77*w74 - (2/3)*d_throat*length_dot*m_debris*phi_3_dot - (2/9)*length*length_dot*m_debris*phi_3_dot + c_link_3*dm_link_3*length_dot*x_tug_dot*w25 - c_link_3*dm_link_3*length_dot*y_tug_dot*w3 - 2*c_link_3*dc_link_3*length_dot*m_link_3*phi_3_dot - a_root*c_link_3*dm_link_3*length_dot*theta_tug_dot*w39,
        (w78 + w42 + w43 + w44 + w79 + w45 + (1/3)*dc_link_3*length*m_link_3*w8)*w65 + (w78 + w42 + w43 + w44 + w52 + w45 + (1/3)*dc_link_3*length*m_link_3*w5)*w74 + (w80 - (2/3)*dc_link_2*dm_link_2*w1 + w50 + w51 + w79 + w52 + w81 + w53 + (1/3)*dc_link_2*length*m_link_2*w8)*w63 + (1/2)*dJ_link_1*w8 + (1/2)*dJ_link_2*w5 + (1/2)*dJ_link_3*w0 + (1/2)*dm_link_1*(w82 + w83 + w84 + w60*w8 + w85*w1 + (2*c_link_1*phi_1_dot*y_tug_dot + 2*dc_link_1*length_dot*x_tug_dot)*w10 - (-2*dc_link_1*length_dot*y_tug_dot + 2*c_link_1*phi_1_dot*x_tug_dot)*w20 + w86 + w87 + 2*a_root*c_link_1*phi_1_dot*theta_tug_dot*w37 + 2*a_root*dc_link_1*length_dot*theta_tug_dot*w35) + (1/2)*dm_link_2*(w82 + w83 + (1/9)*w1 + w84 + w72*w5 + w88*w1 + ((2/3)*dc_link_2*w1 + (2/3)*c_link_2*length*phi_1_dot*phi_2_dot)*w63 + w90 + (2*c_link_2*phi_2_dot*y_tug_dot + 2*dc_link_2*length_dot*x_tug_dot)*w7 + ((2/3)*c_link_2*length_dot*phi_2_dot - (2/3)*dc_link_2*length*length_dot*phi_1_dot)*w56 + w92 - (-2*dc_link_2*length_dot*y_tug_dot + 2*c_link_2*phi_2_dot*x_tug_dot)*w23 + w93 + w86 + w87 + w94 + 2*a_root*c_link_2*phi_2_dot*theta_tug_dot*w38 + 2*a_root*dc_link_2*length_dot*theta_tug_dot*w34 + w95) + (1/2)*dm_link_3*(w82 + w83 + w96 + w84 + w76*w0 + w97*w1 + (w96 + (2/9)*phi_1_dot*phi_2_dot*w61)*w63 + (w98 + (2/3)*c_link_3*length*phi_1_dot*phi_3_dot)*w65 + (w98 + (2/3)*c_link_3*length*phi_2_dot*phi_3_dot)*w74 + w90 + (w89 + (2/3)*length*phi_2_dot*y_tug_dot)*w7 + (2*c_link_3*phi_3_dot*y_tug_dot + 2*dc_link_3*length_dot*x_tug_dot)*w3 + (-(2/9)*length*length_dot*phi_1_dot + (2/9)*length*length_dot*phi_2_dot)*w56 + (w99 - (2/3)*dc_link_3*length*length_dot*phi_1_dot)*w49 + (w99 - (2/3)*dc_link_3*length*length_dot*phi_2_dot)*w70 + w92 - (w91 + (2/3)*length*phi_2_dot*x_tug_dot)*w23 - (-2*dc_link_3*length_dot*y_tug_dot + 2*c_link_3*phi_3_dot*x_tug_dot)*w25 + w93 + (1/9)*w61*w5 + w86 + w87 + w94 + (2/3)*a_root*length_dot*theta_tug_dot*w34 + 2*a_root*c_link_3*phi_3_dot*theta_tug_dot*w39 + 2*a_root*dc_link_3*length_dot*theta_tug_dot*w32 + w95 + (2/3)*a_root*length*phi_2_dot*theta_tug_dot*w38) + (1/2)*dm_stowed*(w82 + w83 + w84 + w86 + w87) + w80 - (1/2)*dk_joint_1*(w30**2) - (1/2)*dk_joint_2*(w41**2) - (1/2)*dk_joint_3*(w67**2) - (1/9)*dm_link_2*w1 - dm_link_1*w85*w1 - dm_link_2*w88*w1 - dm_link_3*w97*w1 - length_dot*(w100 + w101 - (2/3)*dc_link_3*m_link_3*phi_1_dot + w102 + w103 - (1/3)*dc_link_3*dm_link_3*length*phi_1_dot)*w49 - length_dot*(-(2/9)*m_debris*phi_2_dot + w101 - (2/3)*dc_link_3*m_link_3*phi_2_dot + w102 + w103 - (1/3)*dc_link_3*dm_link_3*length*phi_2_dot)*w70 - length_dot*(w100 - (2/9)*m_link_3*phi_1_dot + (2/9)*m_debris*phi_2_dot + (2/9)*m_link_3*phi_2_dot - (2/3)*dc_link_2*m_link_2*phi_1_dot - (1/9)*dm_link_3*length*phi_1_dot + (1/3)*c_link_2*dm_link_2*phi_2_dot + (1/9)*dm_link_3*length*phi_2_dot + (2/3)*dc_link_2*m_link_2*phi_2_dot - (1/3)*dc_link_2*dm_link_2*length*phi_1_dot)*w56 + w44 + w79 + w52 + w45 + (1/9)*length*m_link_2*w8 + w81 + w53 + a_root*w11*(w104 + dc_link_3*m_link_3)*w39 + a_root*w11*(w104 + w105 + dc_link_2*m_link_2)*w38 + a_root*w11*(w104 + (1/3)*m_link_2 + w105 + dc_link_1*m_link_1)*w37 + c_link_1*dc_link_1*m_link_1*w8 + c_link_2*dc_link_2*m_link_2*w5 + c_link_3*dc_link_3*m_link_3*w0 - dc_link_1*ddc_link_1*m_link_1*w1 - dc_link_2*ddc_link_2*m_link_2*w1 - dc_link_3*ddc_link_3*m_link_3*w1 - length_dot*x_tug_dot*w107*w7 - length_dot*x_tug_dot*w108*w10 - length_dot*y_tug_dot*w107*w23 - length_dot*y_tug_dot*w108*w20 - a_root*length_dot*theta_tug_dot*w107*w34 - a_root*length_dot*theta_tug_dot*w108*w35 - dc_link_3*dm_link_3*length_dot*x_tug_dot*w3 - dc_link_3*dm_link_3*length_dot*y_tug_dot*w25 - a_root*dc_link_3*dm_link_3*length_dot*theta_tug_dot*w32,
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
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/3)*m_debris
    w1 = (2/9)*m_link_3
    w2 = (2/9)*m_debris
    w3 = w2 + (2/3)*dc_link_3*m_link_3
    w4 = -phi_3
    w5 = phi_1 + w4
    w6 = ca.cos(w5)
    w7 = phi_2 + w4
    w8 = ca.cos(w7)
    w9 = -phi_2
    w10 = phi_1 + w9
    w11 = ca.cos(w10)
    w12 = length**2
    w13 = (1/9)*m_debris*w12
    w14 = (1/9)*m_link_3*w12
    w15 = a_root**2
    w16 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed + m_tug
    w17 = (1/9)*m_debris
    w18 = w17 + (1/3)*dc_link_3*m_link_3
    w19 = ca.sin(w5)
    w20 = ca.sin(w10)
    w21 = (1/9)*length*m_debris
    w22 = (1/3)*c_link_2*m_link_2 + w21 + (1/9)*length*m_link_3
    w23 = ca.sin(w7)
    w24 = (1/3)*c_link_3*m_link_3 + (1/3)*d_throat*m_debris + w21
    w25 = w0 + dc_link_3*m_link_3
    w26 = -theta_tug
    w27 = phi_3 + w26
    w28 = (1/3)*m_link_3
    w29 = w0 + w28 + dc_link_2*m_link_2
    w30 = phi_2 + w26
    w31 = w0 + (1/3)*m_link_2 + w28 + dc_link_1*m_link_1
    w32 = phi_1 + w26
    w33 = ca.cos(phi_3)
    w34 = ca.cos(phi_2)
    w35 = ca.cos(phi_1)
    w36 = ca.sin(phi_3)
    w37 = ca.sin(phi_2)
    w38 = ca.sin(phi_1)
    w39 = (1/3)*length*m_debris
    w40 = (1/3)*length*m_link_3
    w41 = c_link_1*m_link_1 + w39 + (1/3)*length*m_link_2 + w40
    w42 = c_link_2*m_link_2 + w39 + w40
    w43 = c_link_3*m_link_3 + d_throat*m_debris + w39
    w44 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + (1/9)*m_link_2 + w1 + m_link_1*(dc_link_1**2) + m_link_2*(dc_link_2**2) + m_link_3*(dc_link_3**2) + w3*w6 + w3*w8 + (w2 + w1 + (2/3)*dc_link_2*m_link_2)*w11) + (1/2)*(phi_1_dot**2)*(J_link_1 + m_link_1*(c_link_1**2) + w13 + (1/9)*m_link_2*w12 + w14) + (1/2)*(phi_2_dot**2)*(J_link_2 + m_link_2*(c_link_2**2) + w13 + w14) + (1/2)*(phi_3_dot**2)*(J_debris + J_link_3 + m_debris*(d_throat**2) + m_link_3*(c_link_3**2) + w13 + (2/3)*d_throat*length*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w15 + m_link_1*w15 + m_link_2*w15 + m_link_3*w15 + m_stowed*w15) + (1/2)*(x_tug_dot**2)*w16 + (1/2)*(y_tug_dot**2)*w16 + length_dot*phi_1_dot*(-length*w18*w19 - length*(w17 + (1/9)*m_link_3 + (1/3)*dc_link_2*m_link_2)*w20) + length_dot*phi_2_dot*(w22*w20 - length*w18*w23) + length_dot*phi_3_dot*(w24*w19 + w24*w23) + length_dot*theta_tug_dot*(a_root*w25*ca.sin(w27) + a_root*w29*ca.sin(w30) + a_root*w31*ca.sin(w32)) + length_dot*x_tug_dot*(w25*w33 + w29*w34 + w31*w35) + length_dot*y_tug_dot*(w25*w36 + w29*w37 + w31*w38) + phi_1_dot*y_tug_dot*w41*w35 + phi_2_dot*y_tug_dot*w42*w34 + phi_3_dot*y_tug_dot*w43*w33 - phi_1_dot*x_tug_dot*w41*w38 - phi_2_dot*x_tug_dot*w42*w37 - phi_3_dot*x_tug_dot*w43*w36 + a_root*phi_1_dot*theta_tug_dot*w41*ca.cos(w32) + a_root*phi_2_dot*theta_tug_dot*w42*ca.cos(w30) + a_root*phi_3_dot*theta_tug_dot*w43*ca.cos(w27) + a_root*theta_tug_dot*y_tug_dot*w44*ca.cos(theta_tug) + length*phi_1_dot*phi_2_dot*w22*w11 + length*phi_1_dot*phi_3_dot*w24*w6 + length*phi_2_dot*phi_3_dot*w24*w8 - a_root*theta_tug_dot*x_tug_dot*w44*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_joint_1*(w32**2) + (1/2)*k_joint_2*((phi_2 - phi_1)**2) + (1/2)*k_joint_3*((phi_3 + w9)**2),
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
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/3)*length_dot*m_debris
    w1 = ca.cos(phi_3)
    w2 = (1/3)*length_dot*m_link_3
    w3 = ca.cos(phi_2)
    w4 = ca.cos(phi_1)
    w5 = c_link_2*m_link_2*phi_2_dot + (1/3)*length*m_debris*phi_2_dot + (1/3)*length*m_link_3*phi_2_dot
    w6 = ca.sin(phi_2)
    w7 = c_link_3*m_link_3*phi_3_dot + d_throat*m_debris*phi_3_dot + (1/3)*length*m_debris*phi_3_dot
    w8 = ca.sin(phi_3)
    w9 = c_link_1*m_link_1*phi_1_dot + (1/3)*length*m_debris*phi_1_dot + (1/3)*length*m_link_2*phi_1_dot + (1/3)*length*m_link_3*phi_1_dot
    w10 = ca.sin(phi_1)
    w11 = a_root*m_debris*theta_tug_dot + a_root*m_link_1*theta_tug_dot + a_root*m_link_2*theta_tug_dot + a_root*m_link_3*theta_tug_dot + a_root*m_stowed*theta_tug_dot
    w12 = ca.sin(theta_tug)
    w13 = ca.cos(theta_tug)
    w14 = -(1/3)*length_dot*m_debris
    w15 = -(1/3)*length_dot*m_link_3
    w16 = (1/3)*a_root*length_dot*m_debris
    w17 = -theta_tug
    w18 = phi_3 + w17
    w19 = phi_1 - phi_2
    w20 = (1/3)*a_root*length_dot*m_link_3
    w21 = phi_2 + w17
    w22 = (1/3)*c_link_3*length_dot*m_link_3 + (1/3)*d_throat*length_dot*m_debris - (1/3)*dc_link_3*length*length_dot*m_link_3
    w23 = -phi_3
    w24 = phi_1 + w23
    w25 = phi_2 + w23
    w26 = phi_1 + w17
    w27 = length**2
    w28 = (1/9)*m_debris*phi_1_dot*w27
    w29 = (1/9)*m_debris*phi_2_dot*w27
    w30 = (1/9)*m_link_3*phi_1_dot*w27
    w31 = (1/9)*m_link_3*phi_2_dot*w27
    w32 = (1/9)*m_debris*phi_3_dot*w27
    w33 = (1/3)*c_link_3*length*m_link_3*phi_3_dot
    w34 = (1/3)*d_throat*length*m_debris*phi_3_dot
    w35 = (1/3)*a_root*length*m_debris*theta_tug_dot
    w36 = (1/3)*a_root*length*m_link_3*theta_tug_dot
    w37 = -(1/3)*length_dot*m_debris*y_tug
    w38 = (1/3)*length*m_debris*y_tug_dot
    w39 = -(1/3)*length_dot*m_link_3*y_tug
    w40 = (1/3)*length*m_link_3*y_tug_dot
    w41 = -(1/3)*length_dot*m_debris*x_tug
    w42 = (1/3)*length*m_debris*x_tug_dot
    w43 = -(1/3)*length_dot*m_link_3*x_tug
    w44 = (1/3)*length*m_link_3*x_tug_dot
    w45 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_link_1*x_tug_dot + m_link_2*x_tug_dot + m_link_3*x_tug_dot + m_stowed*x_tug_dot + m_tug*x_tug_dot + (w0 + dc_link_3*length_dot*m_link_3)*w1 + (w0 + w2 + dc_link_2*length_dot*m_link_2)*w3 + (w0 + (1/3)*length_dot*m_link_2 + w2 + dc_link_1*length_dot*m_link_1)*w4 - w5*w6 - w7*w8 - w9*w10 - w11*w12,
        m_debris*y_tug_dot + m_link_1*y_tug_dot + m_link_2*y_tug_dot + m_link_3*y_tug_dot + m_stowed*y_tug_dot + m_tug*y_tug_dot + w5*w3 + w7*w1 + w9*w4 + w11*w13 - (w14 - dc_link_3*length_dot*m_link_3)*w8 - (w14 + w15 - dc_link_2*length_dot*m_link_2)*w6 - (w14 - (1/3)*length_dot*m_link_2 + w15 - dc_link_1*length_dot*m_link_1)*w10,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_3_dot + J_link_1*phi_1_dot + J_link_2*phi_2_dot + J_link_3*phi_3_dot + J_tug*theta_tug_dot + (w16 + a_root*dc_link_3*length_dot*m_link_3)*ca.sin(w18) + ((1/3)*c_link_2*length_dot*m_link_2 - (1/3)*dc_link_2*length*length_dot*m_link_2)*ca.sin(w19) + (w16 + w20 + a_root*dc_link_2*length_dot*m_link_2)*ca.sin(w21) + w22*ca.sin(w24) + w22*ca.sin(w25) + (w16 + (1/3)*a_root*length_dot*m_link_2 + w20 + a_root*dc_link_1*length_dot*m_link_1)*ca.sin(w26) + (w28 + w29 + w30 + w31 + (1/3)*c_link_2*length*m_link_2*phi_1_dot + (1/3)*c_link_2*length*m_link_2*phi_2_dot)*ca.cos(w19) + (w28 + w32 + (1/3)*c_link_3*length*m_link_3*phi_1_dot + w33 + (1/3)*d_throat*length*m_debris*phi_1_dot + w34)*ca.cos(w24) + (w29 + w32 + (1/3)*c_link_3*length*m_link_3*phi_2_dot + w33 + (1/3)*d_throat*length*m_debris*phi_2_dot + w34)*ca.cos(w25) + (a_root*c_link_2*m_link_2*phi_2_dot + a_root*c_link_2*m_link_2*theta_tug_dot + (1/3)*a_root*length*m_debris*phi_2_dot + w35 + (1/3)*a_root*length*m_link_3*phi_2_dot + w36)*ca.cos(w21) + (a_root*c_link_3*m_link_3*phi_3_dot + a_root*c_link_3*m_link_3*theta_tug_dot + a_root*d_throat*m_debris*phi_3_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/3)*a_root*length*m_debris*phi_3_dot + w35)*ca.cos(w18) + (c_link_3*m_link_3*y_tug_dot + d_throat*m_debris*y_tug_dot + w37 + w38 + c_link_3*m_link_3*phi_3_dot*x_tug + d_throat*m_debris*phi_3_dot*x_tug - dc_link_3*length_dot*m_link_3*y_tug + (1/3)*length*m_debris*phi_3_dot*x_tug)*w1 + (a_root*c_link_1*m_link_1*phi_1_dot + a_root*c_link_1*m_link_1*theta_tug_dot + (1/3)*a_root*length*m_debris*phi_1_dot + w35 + (1/3)*a_root*length*m_link_2*phi_1_dot + (1/3)*a_root*length*m_link_2*theta_tug_dot + (1/3)*a_root*length*m_link_3*phi_1_dot + w36)*ca.cos(w26) + (c_link_2*m_link_2*y_tug_dot + w37 + w39 + w38 + w40 + c_link_2*m_link_2*phi_2_dot*x_tug - dc_link_2*length_dot*m_link_2*y_tug + (1/3)*length*m_debris*phi_2_dot*x_tug + (1/3)*length*m_link_3*phi_2_dot*x_tug)*w3 + (a_root*m_debris*y_tug_dot + a_root*m_link_1*y_tug_dot + a_root*m_link_2*y_tug_dot + a_root*m_link_3*y_tug_dot + a_root*m_stowed*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*m_link_1*theta_tug_dot*x_tug + a_root*m_link_2*theta_tug_dot*x_tug + a_root*m_link_3*theta_tug_dot*x_tug + a_root*m_stowed*theta_tug_dot*x_tug)*w13 + (c_link_1*m_link_1*y_tug_dot + w37 - (1/3)*length_dot*m_link_2*y_tug + w39 + w38 + (1/3)*length*m_link_2*y_tug_dot + w40 + c_link_1*m_link_1*phi_1_dot*x_tug - dc_link_1*length_dot*m_link_1*y_tug + (1/3)*length*m_debris*phi_1_dot*x_tug + (1/3)*length*m_link_2*phi_1_dot*x_tug + (1/3)*length*m_link_3*phi_1_dot*x_tug)*w4 - (c_link_3*m_link_3*x_tug_dot + d_throat*m_debris*x_tug_dot + w41 + w42 - c_link_3*m_link_3*phi_3_dot*y_tug - d_throat*m_debris*phi_3_dot*y_tug - dc_link_3*length_dot*m_link_3*x_tug - (1/3)*length*m_debris*phi_3_dot*y_tug)*w8 - (c_link_2*m_link_2*x_tug_dot + w41 + w43 + w42 + w44 - c_link_2*m_link_2*phi_2_dot*y_tug - dc_link_2*length_dot*m_link_2*x_tug - (1/3)*length*m_debris*phi_2_dot*y_tug - (1/3)*length*m_link_3*phi_2_dot*y_tug)*w6 - (a_root*m_debris*x_tug_dot + a_root*m_link_1*x_tug_dot + a_root*m_link_2*x_tug_dot + a_root*m_link_3*x_tug_dot + a_root*m_stowed*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*m_link_1*theta_tug_dot*y_tug - a_root*m_link_2*theta_tug_dot*y_tug - a_root*m_link_3*theta_tug_dot*y_tug - a_root*m_stowed*theta_tug_dot*y_tug)*w12 - (c_link_1*m_link_1*x_tug_dot + w41 - (1/3)*length_dot*m_link_2*x_tug + w43 + w42 + (1/3)*length*m_link_2*x_tug_dot + w44 - c_link_1*m_link_1*phi_1_dot*y_tug - dc_link_1*length_dot*m_link_1*x_tug - (1/3)*length*m_debris*phi_1_dot*y_tug - (1/3)*length*m_link_2*phi_1_dot*y_tug - (1/3)*length*m_link_3*phi_1_dot*y_tug)*w10 + m_debris*phi_3_dot*(d_throat**2) + m_debris*theta_tug_dot*w45 + m_debris*x_tug*y_tug_dot + m_link_1*phi_1_dot*(c_link_1**2) + m_link_1*theta_tug_dot*w45 + m_link_1*x_tug*y_tug_dot + m_link_2*phi_2_dot*(c_link_2**2) + m_link_2*theta_tug_dot*w45 + m_link_2*x_tug*y_tug_dot + m_link_3*phi_3_dot*(c_link_3**2) + m_link_3*theta_tug_dot*w45 + m_link_3*x_tug*y_tug_dot + m_stowed*theta_tug_dot*w45 + m_stowed*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_link_1*x_tug_dot*y_tug - m_link_2*x_tug_dot*y_tug - m_link_3*x_tug_dot*y_tug - m_stowed*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w28 + w29 + w32 + (1/9)*m_link_2*phi_1_dot*w27 + w30 + w31 + (2/3)*d_throat*length*m_debris*phi_3_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_2 + m_link_3 + m_stowed + m_tug
    w1 = 1/w0
    w2 = (1/3)*length*m_debris
    w3 = (1/3)*length*m_link_3
    w4 = ca.cos(phi_2)
    w5 = ca.cos(phi_3)
    w6 = ca.cos(phi_1)
    w7 = ca.cos(theta_tug)
    w8 = -(1/3)*length*m_debris
    w9 = -(1/3)*length*m_link_3
    w10 = ca.sin(phi_2)
    w11 = ca.sin(phi_3)
    w12 = ca.sin(phi_1)
    w13 = ca.sin(theta_tug)
    w14 = a_root**2
    w15 = x_tug**2
    w16 = y_tug**2
    w17 = length**2
    w18 = (2/9)*m_debris*w17
    w19 = (2/9)*m_link_3*w17
    w20 = (2/3)*d_throat*length*m_debris
    w21 = w18 + (2/3)*c_link_3*length*m_link_3 + w20
    w22 = -phi_3
    w23 = (2/3)*a_root*length*m_debris
    w24 = (2/3)*a_root*length*m_link_3
    w25 = -theta_tug
    w26 = (2/3)*length*m_debris*x_tug
    w27 = (2/3)*length*m_link_3*x_tug
    w28 = -(2/3)*length*m_debris*y_tug
    w29 = -(2/3)*length*m_link_3*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_link_1*x_tug + m_link_2*x_tug + m_link_3*x_tug + m_stowed*x_tug + m_tug*x_tug + (c_link_2*m_link_2 + w2 + w3)*w4 + (c_link_3*m_link_3 + d_throat*m_debris + w2)*w5 + (c_link_1*m_link_1 + w2 + (1/3)*length*m_link_2 + w3)*w6 + (a_root*m_debris + a_root*m_link_1 + a_root*m_link_2 + a_root*m_link_3 + a_root*m_stowed)*w7),
        w1*(m_debris*y_tug + m_link_1*y_tug + m_link_2*y_tug + m_link_3*y_tug + m_stowed*y_tug + m_tug*y_tug - (-c_link_2*m_link_2 + w8 + w9)*w10 - (-c_link_3*m_link_3 - d_throat*m_debris + w8)*w11 - (-c_link_1*m_link_1 + w8 - (1/3)*length*m_link_2 + w9)*w12 - (-a_root*m_debris - a_root*m_link_1 - a_root*m_link_2 - a_root*m_link_3 - a_root*m_stowed)*w13),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_link_1 + J_link_2 + J_link_3 + J_tug + m_debris*w14 + m_debris*(d_throat**2) + m_debris*w15 + m_debris*w16 + m_link_1*w14 + m_link_1*(c_link_1**2) + m_link_1*w15 + m_link_1*w16 + m_link_2*w14 + m_link_2*(c_link_2**2) + m_link_2*w15 + m_link_2*w16 + m_link_3*w14 + m_link_3*(c_link_3**2) + m_link_3*w15 + m_link_3*w16 + m_stowed*w14 + m_stowed*w15 + m_stowed*w16 + m_tug*w15 + m_tug*w16 + (w18 + w19 + (2/3)*c_link_2*length*m_link_2)*ca.cos(phi_1 - phi_2) + w21*ca.cos(phi_1 + w22) + w21*ca.cos(phi_2 + w22) + (2*a_root*c_link_2*m_link_2 + w23 + w24)*ca.cos(phi_2 + w25) + (2*a_root*c_link_3*m_link_3 + 2*a_root*d_throat*m_debris + w23)*ca.cos(phi_3 + w25) + (2*c_link_2*m_link_2*x_tug + w26 + w27)*w4 + (2*c_link_3*m_link_3*x_tug + 2*d_throat*m_debris*x_tug + w26)*w5 + (2*a_root*c_link_1*m_link_1 + w23 + (2/3)*a_root*length*m_link_2 + w24)*ca.cos(phi_1 + w25) + (2*c_link_1*m_link_1*x_tug + w26 + (2/3)*length*m_link_2*x_tug + w27)*w6 + (2*a_root*m_debris*x_tug + 2*a_root*m_link_1*x_tug + 2*a_root*m_link_2*x_tug + 2*a_root*m_link_3*x_tug + 2*a_root*m_stowed*x_tug)*w7 - (-2*c_link_2*m_link_2*y_tug + w28 + w29)*w10 - (-2*c_link_3*m_link_3*y_tug - 2*d_throat*m_debris*y_tug + w28)*w11 - (-2*c_link_1*m_link_1*y_tug + w28 - (2/3)*length*m_link_2*y_tug + w29)*w12 - (-2*a_root*m_debris*y_tug - 2*a_root*m_link_1*y_tug - 2*a_root*m_link_2*y_tug - 2*a_root*m_link_3*y_tug - 2*a_root*m_stowed*y_tug)*w13 + (1/3)*m_debris*w17 + (1/9)*m_link_2*w17 + w19 + w20,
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
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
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
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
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
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 47)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, dm_link_1, dm_link_2, dm_link_3, c_link_1, c_link_2, c_link_3, dc_link_1, dc_link_2, dc_link_3, ddc_link_1, ddc_link_2, ddc_link_3, J_link_1, J_link_2, J_link_3, dJ_link_1, dJ_link_2, dJ_link_3, k_joint_1, k_joint_2, k_joint_3, dk_joint_1, dk_joint_2, dk_joint_3, d_joint_1, d_joint_2, d_joint_3, m_stowed, dm_stowed = ca.vertsplit(p)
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
