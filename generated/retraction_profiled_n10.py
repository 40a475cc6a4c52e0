# Generated code: do not edit by hand.
# Derivation: derivation/profiled_retraction.py
# Regenerate: casadock regenerate --links 10 --configuration retraction_profiled
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 7f145493579eacc211928249d374e2bad80f5432cb6e61add85af554fbf8e3a4
"""
Tug + 10-link profiled probe + debris, welded retraction configuration (see
derivation/profiled_retraction.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_4.mass [kg], link_5.mass [kg], link_6.mass [kg], link_7.mass [kg], link_8.mass [kg], link_9.mass [kg], link_10.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_3.mass_dl [kg/m], link_4.mass_dl [kg/m], link_5.mass_dl [kg/m], link_6.mass_dl [kg/m], link_7.mass_dl [kg/m], link_8.mass_dl [kg/m], link_9.mass_dl [kg/m], link_10.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_4.centre [m], link_5.centre [m], link_6.centre [m], link_7.centre [m], link_8.centre [m], link_9.centre [m], link_10.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_3.centre_dl [1], link_4.centre_dl [1], link_5.centre_dl [1], link_6.centre_dl [1], link_7.centre_dl [1], link_8.centre_dl [1], link_9.centre_dl [1], link_10.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_3.centre_dl2 [1/m], link_4.centre_dl2 [1/m], link_5.centre_dl2 [1/m], link_6.centre_dl2 [1/m], link_7.centre_dl2 [1/m], link_8.centre_dl2 [1/m], link_9.centre_dl2 [1/m], link_10.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_4.inertia [kg m^2], link_5.inertia [kg m^2], link_6.inertia [kg m^2], link_7.inertia [kg m^2], link_8.inertia [kg m^2], link_9.inertia [kg m^2], link_10.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], link_3.inertia_dl [kg m], link_4.inertia_dl [kg m], link_5.inertia_dl [kg m], link_6.inertia_dl [kg m], link_7.inertia_dl [kg m], link_8.inertia_dl [kg m], link_9.inertia_dl [kg m], link_10.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_4.stiffness [N m/rad], joint_5.stiffness [N m/rad], joint_6.stiffness [N m/rad], joint_7.stiffness [N m/rad], joint_8.stiffness [N m/rad], joint_9.stiffness [N m/rad], joint_10.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_3.stiffness_dl [N/rad], joint_4.stiffness_dl [N/rad], joint_5.stiffness_dl [N/rad], joint_6.stiffness_dl [N/rad], joint_7.stiffness_dl [N/rad], joint_8.stiffness_dl [N/rad], joint_9.stiffness_dl [N/rad], joint_10.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], joint_4.damping [N m s/rad], joint_5.damping [N m s/rad], joint_6.damping [N m s/rad], joint_7.damping [N m s/rad], joint_8.damping [N m s/rad], joint_9.damping [N m s/rad], joint_10.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
"""

import casadi as ca

CONFIGURATION = 'retraction_profiled'
LINKS = 10
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('phi_4', 'rad'), ('phi_5', 'rad'), ('phi_6', 'rad'), ('phi_7', 'rad'), ('phi_8', 'rad'), ('phi_9', 'rad'), ('phi_10', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('link_1.mass', 'kg'), ('link_2.mass', 'kg'), ('link_3.mass', 'kg'), ('link_4.mass', 'kg'), ('link_5.mass', 'kg'), ('link_6.mass', 'kg'), ('link_7.mass', 'kg'), ('link_8.mass', 'kg'), ('link_9.mass', 'kg'), ('link_10.mass', 'kg'), ('link_1.mass_dl', 'kg/m'), ('link_2.mass_dl', 'kg/m'), ('link_3.mass_dl', 'kg/m'), ('link_4.mass_dl', 'kg/m'), ('link_5.mass_dl', 'kg/m'), ('link_6.mass_dl', 'kg/m'), ('link_7.mass_dl', 'kg/m'), ('link_8.mass_dl', 'kg/m'), ('link_9.mass_dl', 'kg/m'), ('link_10.mass_dl', 'kg/m'), ('link_1.centre', 'm'), ('link_2.centre', 'm'), ('link_3.centre', 'm'), ('link_4.centre', 'm'), ('link_5.centre', 'm'), ('link_6.centre', 'm'), ('link_7.centre', 'm'), ('link_8.centre', 'm'), ('link_9.centre', 'm'), ('link_10.centre', 'm'), ('link_1.centre_dl', '1'), ('link_2.centre_dl', '1'), ('link_3.centre_dl', '1'), ('link_4.centre_dl', '1'), ('link_5.centre_dl', '1'), ('link_6.centre_dl', '1'), ('link_7.centre_dl', '1'), ('link_8.centre_dl', '1'), ('link_9.centre_dl', '1'), ('link_10.centre_dl', '1'), ('link_1.centre_dl2', '1/m'), ('link_2.centre_dl2', '1/m'), ('link_3.centre_dl2', '1/m'), ('link_4.centre_dl2', '1/m'), ('link_5.centre_dl2', '1/m'), ('link_6.centre_dl2', '1/m'), ('link_7.centre_dl2', '1/m'), ('link_8.centre_dl2', '1/m'), ('link_9.centre_dl2', '1/m'), ('link_10.centre_dl2', '1/m'), ('link_1.inertia', 'kg m^2'), ('link_2.inertia', 'kg m^2'), ('link_3.inertia', 'kg m^2'), ('link_4.inertia', 'kg m^2'), ('link_5.inertia', 'kg m^2'), ('link_6.inertia', 'kg m^2'), ('link_7.inertia', 'kg m^2'), ('link_8.inertia', 'kg m^2'), ('link_9.inertia', 'kg m^2'), ('link_10.inertia', 'kg m^2'), ('link_1.inertia_dl', 'kg m'), ('link_2.inertia_dl', 'kg m'), ('link_3.inertia_dl', 'kg m'), ('link_4.inertia_dl', 'kg m'), ('link_5.inertia_dl', 'kg m'), ('link_6.inertia_dl', 'kg m'), ('link_7.inertia_dl', 'kg m'), ('link_8.inertia_dl', 'kg m'), ('link_9.inertia_dl', 'kg m'), ('link_10.inertia_dl', 'kg m'), ('joint_1.stiffness', 'N m/rad'), ('joint_2.stiffness', 'N m/rad'), ('joint_3.stiffness', 'N m/rad'), ('joint_4.stiffness', 'N m/rad'), ('joint_5.stiffness', 'N m/rad'), ('joint_6.stiffness', 'N m/rad'), ('joint_7.stiffness', 'N m/rad'), ('joint_8.stiffness', 'N m/rad'), ('joint_9.stiffness', 'N m/rad'), ('joint_10.stiffness', 'N m/rad'), ('joint_1.stiffness_dl', 'N/rad'), ('joint_2.stiffness_dl', 'N/rad'), ('joint_3.stiffness_dl', 'N/rad'), ('joint_4.stiffness_dl', 'N/rad'), ('joint_5.stiffness_dl', 'N/rad'), ('joint_6.stiffness_dl', 'N/rad'), ('joint_7.stiffness_dl', 'N/rad'), ('joint_8.stiffness_dl', 'N/rad'), ('joint_9.stiffness_dl', 'N/rad'), ('joint_10.stiffness_dl', 'N/rad'), ('joint_1.damping', 'N m s/rad'), ('joint_2.damping', 'N m s/rad'), ('joint_3.damping', 'N m s/rad'), ('joint_4.damping', 'N m s/rad'), ('joint_5.damping', 'N m s/rad'), ('joint_6.damping', 'N m s/rad'), ('joint_7.damping', 'N m s/rad'), ('joint_8.damping', 'N m s/rad'), ('joint_9.damping', 'N m s/rad'), ('joint_10.damping', 'N m s/rad'), ('stowed.mass', 'kg'), ('stowed.mass_dl', 'kg/m'))
INPUTS_SHA256 = '7f145493579eacc211928249d374e2bad80f5432cb6e61add85af554fbf8e3a4'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_4.mass [kg], link_5.mass [kg], link_6.mass [kg], link_7.mass [kg], link_8.mass [kg], link_9.mass [kg], link_10.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_3.mass_dl [kg/m], link_4.mass_dl [kg/m], link_5.mass_dl [kg/m], link_6.mass_dl [kg/m], link_7.mass_dl [kg/m], link_8.mass_dl [kg/m], link_9.mass_dl [kg/m], link_10.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_4.centre [m], link_5.centre [m], link_6.centre [m], link_7.centre [m], link_8.centre [m], link_9.centre [m], link_10.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_3.centre_dl [1], link_4.centre_dl [1], link_5.centre_dl [1], link_6.centre_dl [1], link_7.centre_dl [1], link_8.centre_dl [1], link_9.centre_dl [1], link_10.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_3.centre_dl2 [1/m], link_4.centre_dl2 [1/m], link_5.centre_dl2 [1/m], link_6.centre_dl2 [1/m], link_7.centre_dl2 [1/m], link_8.centre_dl2 [1/m], link_9.centre_dl2 [1/m], link_10.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_4.inertia [kg m^2], link_5.inertia [kg m^2], link_6.inertia [kg m^2], link_7.inertia [kg m^2], link_8.inertia [kg m^2], link_9.inertia [kg m^2], link_10.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], link_3.inertia_dl [kg m], link_4.inertia_dl [kg m], link_5.inertia_dl [kg m], link_6.inertia_dl [kg m], link_7.inertia_dl [kg m], link_8.inertia_dl [kg m], link_9.inertia_dl [kg m], link_10.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_4.stiffness [N m/rad], joint_5.stiffness [N m/rad], joint_6.stiffness [N m/rad], joint_7.stiffness [N m/rad], joint_8.stiffness [N m/rad], joint_9.stiffness [N m/rad], joint_10.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_3.stiffness_dl [N/rad], joint_4.stiffness_dl [N/rad], joint_5.stiffness_dl [N/rad], joint_6.stiffness_dl [N/rad], joint_7.stiffness_dl [N/rad], joint_8.stiffness_dl [N/rad], joint_9.stiffness_dl [N/rad], joint_10.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], joint_4.damping [N m s/rad], joint_5.damping [N m s/rad], joint_6.damping [N m s/rad], joint_7.damping [N m s/rad], joint_8.damping [N m s/rad], joint_9.damping [N m s/rad], joint_10.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed + m_tug
    w1 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed
    w2 = -a_root*w1*ca.sin(theta_tug)
    w3 = (1/10)*length*m_debris
    w4 = (1/10)*length*m_link_10
    w5 = (1/10)*length*m_link_3
    w6 = (1/10)*length*m_link_4
    w7 = (1/10)*length*m_link_5
    w8 = (1/10)*length*m_link_6
    w9 = (1/10)*length*m_link_7
    w10 = (1/10)*length*m_link_8
    w11 = (1/10)*length*m_link_9
    w12 = c_link_1*m_link_1 + w3 + w4 + (1/10)*length*m_link_2 + w5 + w6 + w7 + w8 + w9 + w10 + w11
    w13 = ca.sin(phi_1)
    w14 = -w12*w13
    w15 = c_link_2*m_link_2 + w3 + w4 + w5 + w6 + w7 + w8 + w9 + w10 + w11
    w16 = ca.sin(phi_2)
    w17 = -w15*w16
    w18 = c_link_3*m_link_3 + w3 + w4 + w6 + w7 + w8 + w9 + w10 + w11
    w19 = ca.sin(phi_3)
    w20 = -w18*w19
    w21 = c_link_4*m_link_4 + w3 + w4 + w7 + w8 + w9 + w10 + w11
    w22 = ca.sin(phi_4)
    w23 = -w21*w22
    w24 = c_link_5*m_link_5 + w3 + w4 + w8 + w9 + w10 + w11
    w25 = ca.sin(phi_5)
    w26 = -w24*w25
    w27 = c_link_6*m_link_6 + w3 + w4 + w9 + w10 + w11
    w28 = ca.sin(phi_6)
    w29 = -w27*w28
    w30 = c_link_7*m_link_7 + w3 + w4 + w10 + w11
    w31 = ca.sin(phi_7)
    w32 = -w30*w31
    w33 = c_link_8*m_link_8 + w3 + w4 + w11
    w34 = ca.sin(phi_8)
    w35 = -w33*w34
    w36 = c_link_9*m_link_9 + w3 + w4
    w37 = ca.sin(phi_9)
    w38 = -w36*w37
    w39 = c_link_10*m_link_10 + d_throat*m_debris + w3
    w40 = ca.sin(phi_10)
    w41 = -w39*w40
    w42 = (1/10)*m_debris
    w43 = w42 + dc_link_10*m_link_10
    w44 = ca.cos(phi_10)
    w45 = (1/10)*m_link_10
    w46 = w42 + w45 + dc_link_9*m_link_9
    w47 = ca.cos(phi_9)
    w48 = (1/10)*m_link_9
    w49 = w42 + w45 + w48 + dc_link_8*m_link_8
    w50 = ca.cos(phi_8)
    w51 = (1/10)*m_link_8
    w52 = w42 + w45 + w51 + w48 + dc_link_7*m_link_7
    w53 = ca.cos(phi_7)
    w54 = (1/10)*m_link_7
    w55 = w42 + w45 + w54 + w51 + w48 + dc_link_6*m_link_6
    w56 = ca.cos(phi_6)
    w57 = (1/10)*m_link_6
    w58 = w42 + w45 + w57 + w54 + w51 + w48 + dc_link_5*m_link_5
    w59 = ca.cos(phi_5)
    w60 = (1/10)*m_link_5
    w61 = w42 + w45 + w60 + w57 + w54 + w51 + w48 + dc_link_4*m_link_4
    w62 = ca.cos(phi_4)
    w63 = (1/10)*m_link_4
    w64 = w42 + w45 + w63 + w60 + w57 + w54 + w51 + w48 + dc_link_3*m_link_3
    w65 = ca.cos(phi_3)
    w66 = (1/10)*m_link_3
    w67 = w42 + w45 + w66 + w63 + w60 + w57 + w54 + w51 + w48 + dc_link_2*m_link_2
    w68 = ca.cos(phi_2)
    w69 = w42 + w45 + (1/10)*m_link_2 + w66 + w63 + w60 + w57 + w54 + w51 + w48 + dc_link_1*m_link_1
    w70 = ca.cos(phi_1)
    w71 = w43*w44 + w46*w47 + w49*w50 + w52*w53 + w55*w56 + w58*w59 + w61*w62 + w64*w65 + w67*w68 + w69*w70
    w72 = a_root*w1*ca.cos(theta_tug)
    w73 = w12*w70
    w74 = w15*w68
    w75 = w18*w65
    w76 = w21*w62
    w77 = w24*w59
    w78 = w27*w56
    w79 = w30*w53
    w80 = w33*w50
    w81 = w36*w47
    w82 = w39*w44
    w83 = w43*w40 + w46*w37 + w49*w34 + w52*w31 + w55*w28 + w58*w25 + w61*w22 + w64*w19 + w67*w16 + w69*w13
    w84 = a_root**2
    w85 = -theta_tug
    w86 = phi_1 + w85
    w87 = a_root*w12*ca.cos(w86)
    w88 = phi_2 + w85
    w89 = a_root*w15*ca.cos(w88)
    w90 = phi_3 + w85
    w91 = a_root*w18*ca.cos(w90)
    w92 = phi_4 + w85
    w93 = a_root*w21*ca.cos(w92)
    w94 = phi_5 + w85
    w95 = a_root*w24*ca.cos(w94)
    w96 = phi_6 + w85
    w97 = a_root*w27*ca.cos(w96)
    w98 = phi_7 + w85
    w99 = a_root*w30*ca.cos(w98)
    w100 = phi_8 + w85
    w101 = a_root*w33*ca.cos(w100)
    w102 = phi_9 + w85
    w103 = a_root*w36*ca.cos(w102)
    w104 = phi_10 + w85
    w105 = a_root*w39*ca.cos(w104)
    w106 = a_root*w43*ca.sin(w104) + a_root*w46*ca.sin(w102) + a_root*w49*ca.sin(w100) + a_root*w52*ca.sin(w98) + a_root*w55*ca.sin(w96) + a_root*w58*ca.sin(w94) + a_root*w61*ca.sin(w92) + a_root*w64*ca.sin(w90) + a_root*w67*ca.sin(w88) + a_root*w69*ca.sin(w86)
    w107 = length**2
    w108 = (1/100)*m_debris*w107
    w109 = (1/100)*m_link_10*w107
    w110 = (1/100)*m_link_3*w107
    w111 = (1/100)*m_link_4*w107
    w112 = (1/100)*m_link_5*w107
    w113 = (1/100)*m_link_6*w107
    w114 = (1/100)*m_link_7*w107
    w115 = (1/100)*m_link_8*w107
    w116 = (1/100)*m_link_9*w107
    w117 = (1/100)*length*m_debris
    w118 = (1/100)*length*m_link_10
    w119 = (1/100)*length*m_link_4
    w120 = (1/100)*length*m_link_5
    w121 = (1/100)*length*m_link_6
    w122 = (1/100)*length*m_link_7
    w123 = (1/100)*length*m_link_8
    w124 = (1/100)*length*m_link_9
    w125 = (1/10)*c_link_2*m_link_2 + w117 + w118 + (1/100)*length*m_link_3 + w119 + w120 + w121 + w122 + w123 + w124
    w126 = -phi_2
    w127 = phi_1 + w126
    w128 = ca.cos(w127)
    w129 = length*w125*w128
    w130 = (1/10)*c_link_3*m_link_3 + w117 + w118 + w119 + w120 + w121 + w122 + w123 + w124
    w131 = -phi_3
    w132 = phi_1 + w131
    w133 = ca.cos(w132)
    w134 = length*w130*w133
    w135 = (1/10)*c_link_4*m_link_4 + w117 + w118 + w120 + w121 + w122 + w123 + w124
    w136 = -phi_4
    w137 = phi_1 + w136
    w138 = ca.cos(w137)
    w139 = length*w135*w138
    w140 = (1/10)*c_link_5*m_link_5 + w117 + w118 + w121 + w122 + w123 + w124
    w141 = -phi_5
    w142 = phi_1 + w141
    w143 = ca.cos(w142)
    w144 = length*w140*w143
    w145 = (1/10)*c_link_6*m_link_6 + w117 + w118 + w122 + w123 + w124
    w146 = -phi_6
    w147 = phi_1 + w146
    w148 = ca.cos(w147)
    w149 = length*w145*w148
    w150 = (1/10)*c_link_7*m_link_7 + w117 + w118 + w123 + w124
    w151 = -phi_7
    w152 = phi_1 + w151
    w153 = ca.cos(w152)
    w154 = length*w150*w153
    w155 = (1/10)*c_link_8*m_link_8 + w117 + w118 + w124
    w156 = -phi_8
    w157 = phi_1 + w156
    w158 = ca.cos(w157)
    w159 = length*w155*w158
    w160 = (1/10)*c_link_9*m_link_9 + w117 + w118
    w161 = -phi_9
    w162 = phi_1 + w161
    w163 = ca.cos(w162)
    w164 = length*w160*w163
    w165 = (1/10)*c_link_10*m_link_10 + (1/10)*d_throat*m_debris + w117
    w166 = phi_1 - phi_10
    w167 = ca.cos(w166)
    w168 = length*w165*w167
    w169 = (1/100)*m_debris
    w170 = w169 + (1/10)*dc_link_10*m_link_10
    w171 = ca.sin(w166)
    w172 = (1/100)*m_link_10
    w173 = w169 + w172 + (1/10)*dc_link_9*m_link_9
    w174 = ca.sin(w162)
    w175 = (1/100)*m_link_9
    w176 = w169 + w172 + w175 + (1/10)*dc_link_8*m_link_8
    w177 = ca.sin(w157)
    w178 = (1/100)*m_link_8
    w179 = w169 + w172 + w178 + w175 + (1/10)*dc_link_7*m_link_7
    w180 = ca.sin(w152)
    w181 = (1/100)*m_link_7
    w182 = w169 + w172 + w181 + w178 + w175 + (1/10)*dc_link_6*m_link_6
    w183 = ca.sin(w147)
    w184 = (1/100)*m_link_6
    w185 = w169 + w172 + w184 + w181 + w178 + w175 + (1/10)*dc_link_5*m_link_5
    w186 = ca.sin(w142)
    w187 = (1/100)*m_link_5
    w188 = w169 + w172 + w187 + w184 + w181 + w178 + w175 + (1/10)*dc_link_4*m_link_4
    w189 = ca.sin(w137)
    w190 = (1/100)*m_link_4
    w191 = w169 + w172 + w190 + w187 + w184 + w181 + w178 + w175 + (1/10)*dc_link_3*m_link_3
    w192 = ca.sin(w132)
    w193 = ca.sin(w127)
    w194 = -length*w170*w171 - length*w173*w174 - length*w176*w177 - length*w179*w180 - length*w182*w183 - length*w185*w186 - length*w188*w189 - length*w191*w192 - length*(w169 + w172 + (1/100)*m_link_3 + w190 + w187 + w184 + w181 + w178 + w175 + (1/10)*dc_link_2*m_link_2)*w193
    w195 = phi_2 + w131
    w196 = ca.cos(w195)
    w197 = length*w130*w196
    w198 = phi_2 + w136
    w199 = ca.cos(w198)
    w200 = length*w135*w199
    w201 = phi_2 + w141
    w202 = ca.cos(w201)
    w203 = length*w140*w202
    w204 = phi_2 + w146
    w205 = ca.cos(w204)
    w206 = length*w145*w205
    w207 = phi_2 + w151
    w208 = ca.cos(w207)
    w209 = length*w150*w208
    w210 = phi_2 + w156
    w211 = ca.cos(w210)
    w212 = length*w155*w211
    w213 = phi_2 + w161
    w214 = ca.cos(w213)
    w215 = length*w160*w214
    w216 = phi_10 + w126
    w217 = ca.cos(w216)
    w218 = length*w165*w217
    w219 = ca.sin(w216)
    w220 = ca.sin(w213)
    w221 = ca.sin(w210)
    w222 = ca.sin(w207)
    w223 = ca.sin(w204)
    w224 = ca.sin(w201)
    w225 = ca.sin(w198)
    w226 = ca.sin(w195)
    w227 = w125*w193 + length*w170*w219 - length*w173*w220 - length*w176*w221 - length*w179*w222 - length*w182*w223 - length*w185*w224 - length*w188*w225 - length*w191*w226
    w228 = phi_3 + w136
    w229 = ca.cos(w228)
    w230 = length*w135*w229
    w231 = phi_3 + w141
    w232 = ca.cos(w231)
    w233 = length*w140*w232
    w234 = phi_3 + w146
    w235 = ca.cos(w234)
    w236 = length*w145*w235
    w237 = phi_3 + w151
    w238 = ca.cos(w237)
    w239 = length*w150*w238
    w240 = phi_3 + w156
    w241 = ca.cos(w240)
    w242 = length*w155*w241
    w243 = phi_3 + w161
    w244 = ca.cos(w243)
    w245 = length*w160*w244
    w246 = phi_10 + w131
    w247 = ca.cos(w246)
    w248 = length*w165*w247
    w249 = ca.sin(w246)
    w250 = ca.sin(w243)
    w251 = ca.sin(w240)
    w252 = ca.sin(w237)
    w253 = ca.sin(w234)
    w254 = ca.sin(w231)
    w255 = ca.sin(w228)
    w256 = w130*w192 + w130*w226 + length*w170*w249 - length*w173*w250 - length*w176*w251 - length*w179*w252 - length*w182*w253 - length*w185*w254 - length*w188*w255
    w257 = phi_4 + w141
    w258 = ca.cos(w257)
    w259 = length*w140*w258
    w260 = phi_4 + w146
    w261 = ca.cos(w260)
    w262 = length*w145*w261
    w263 = phi_4 + w151
    w264 = ca.cos(w263)
    w265 = length*w150*w264
    w266 = phi_4 + w156
    w267 = ca.cos(w266)
    w268 = length*w155*w267
    w269 = phi_4 + w161
    w270 = ca.cos(w269)
    w271 = length*w160*w270
    w272 = phi_10 + w136
    w273 = ca.cos(w272)
    w274 = length*w165*w273
    w275 = ca.sin(w272)
    w276 = ca.sin(w269)
    w277 = ca.sin(w266)
    w278 = ca.sin(w263)
    w279 = ca.sin(w260)
    w280 = ca.sin(w257)
    w281 = w135*w189 + w135*w225 + w135*w255 + length*w170*w275 - length*w173*w276 - length*w176*w277 - length*w179*w278 - length*w182*w279 - length*w185*w280
    w282 = phi_5 + w146
    w283 = ca.cos(w282)
    w284 = length*w145*w283
    w285 = phi_5 + w151
    w286 = ca.cos(w285)
    w287 = length*w150*w286
    w288 = phi_5 + w156
    w289 = ca.cos(w288)
    w290 = length*w155*w289
    w291 = phi_5 + w161
    w292 = ca.cos(w291)
    w293 = length*w160*w292
    w294 = phi_10 + w141
    w295 = ca.cos(w294)
    w296 = length*w165*w295
    w297 = ca.sin(w294)
    w298 = ca.sin(w291)
    w299 = ca.sin(w288)
    w300 = ca.sin(w285)
    w301 = ca.sin(w282)
    w302 = w140*w186 + w140*w224 + w140*w254 + w140*w280 + length*w170*w297 - length*w173*w298 - length*w176*w299 - length*w179*w300 - length*w182*w301
    w303 = phi_6 + w151
    w304 = ca.cos(w303)
    w305 = length*w150*w304
    w306 = phi_6 + w156
    w307 = ca.cos(w306)
    w308 = length*w155*w307
    w309 = phi_6 + w161
    w310 = ca.cos(w309)
    w311 = length*w160*w310
    w312 = phi_10 + w146
    w313 = ca.cos(w312)
    w314 = length*w165*w313
    w315 = ca.sin(w312)
    w316 = ca.sin(w309)
    w317 = ca.sin(w306)
    w318 = ca.sin(w303)
    w319 = w145*w183 + w145*w223 + w145*w253 + w145*w279 + w145*w301 + length*w170*w315 - length*w173*w316 - length*w176*w317 - length*w179*w318
    w320 = phi_7 + w156
    w321 = ca.cos(w320)
    w322 = length*w155*w321
    w323 = phi_7 + w161
    w324 = ca.cos(w323)
    w325 = length*w160*w324
    w326 = phi_10 + w151
    w327 = ca.cos(w326)
    w328 = length*w165*w327
    w329 = ca.sin(w326)
    w330 = ca.sin(w323)
    w331 = ca.sin(w320)
    w332 = w150*w180 + w150*w222 + w150*w252 + w150*w278 + w150*w300 + w150*w318 + length*w170*w329 - length*w173*w330 - length*w176*w331
    w333 = phi_8 + w161
    w334 = ca.cos(w333)
    w335 = length*w160*w334
    w336 = phi_10 + w156
    w337 = ca.cos(w336)
    w338 = length*w165*w337
    w339 = ca.sin(w336)
    w340 = ca.sin(w333)
    w341 = w155*w177 + w155*w221 + w155*w251 + w155*w277 + w155*w299 + w155*w317 + w155*w331 + length*w170*w339 - length*w173*w340
    w342 = phi_10 + w161
    w343 = ca.cos(w342)
    w344 = length*w165*w343
    w345 = ca.sin(w342)
    w346 = w160*w174 + w160*w220 + w160*w250 + w160*w276 + w160*w298 + w160*w316 + w160*w330 + w160*w340 + length*w170*w345
    w347 = w165*w171 - w165*w219 - w165*w249 - w165*w275 - w165*w297 - w165*w315 - w165*w329 - w165*w339 - w165*w345
    w348 = (1/50)*m_link_3
    w349 = (1/50)*m_debris
    w350 = w349 + (1/5)*dc_link_10*m_link_10
    w351 = (1/50)*m_link_10
    w352 = w349 + w351 + (1/5)*dc_link_9*m_link_9
    w353 = (1/50)*m_link_9
    w354 = w349 + w351 + w353 + (1/5)*dc_link_8*m_link_8
    w355 = (1/50)*m_link_8
    w356 = w349 + w351 + w355 + w353 + (1/5)*dc_link_7*m_link_7
    w357 = (1/50)*m_link_7
    w358 = w349 + w351 + w357 + w355 + w353 + (1/5)*dc_link_6*m_link_6
    w359 = (1/50)*m_link_6
    w360 = w349 + w351 + w359 + w357 + w355 + w353 + (1/5)*dc_link_5*m_link_5
    w361 = (1/50)*m_link_5
    w362 = w349 + w351 + w361 + w359 + w357 + w355 + w353 + (1/5)*dc_link_4*m_link_4
    w363 = (1/50)*m_link_4
    w364 = w349 + w351 + w363 + w361 + w359 + w357 + w355 + w353 + (1/5)*dc_link_3*m_link_3
    out_M = ca.SX(ca.Sparsity.triplet(14, 14, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13, 13]), ca.vertcat(
        w0,
        w2,
        w14,
        w17,
        w20,
        w23,
        w26,
        w29,
        w32,
        w35,
        w38,
        w41,
        w71,
        w0,
        w72,
        w73,
        w74,
        w75,
        w76,
        w77,
        w78,
        w79,
        w80,
        w81,
        w82,
        w83,
        w2,
        w72,
        J_tug + m_debris*w84 + m_link_1*w84 + m_link_10*w84 + m_link_2*w84 + m_link_3*w84 + m_link_4*w84 + m_link_5*w84 + m_link_6*w84 + m_link_7*w84 + m_link_8*w84 + m_link_9*w84 + m_stowed*w84,
        w87,
        w89,
        w91,
        w93,
        w95,
        w97,
        w99,
        w101,
        w103,
        w105,
        w106,
        w14,
        w73,
        w87,
        J_link_1 + m_link_1*(c_link_1**2) + w108 + w109 + (1/100)*m_link_2*w107 + w110 + w111 + w112 + w113 + w114 + w115 + w116,
        w129,
        w134,
        w139,
        w144,
        w149,
        w154,
        w159,
        w164,
        w168,
        w194,
        w17,
        w74,
        w89,
        w129,
        J_link_2 + m_link_2*(c_link_2**2) + w108 + w109 + w110 + w111 + w112 + w113 + w114 + w115 + w116,
        w197,
        w200,
        w203,
        w206,
        w209,
        w212,
        w215,
        w218,
        w227,
        w20,
        w75,
        w91,
        w134,
        w197,
        J_link_3 + m_link_3*(c_link_3**2) + w108 + w109 + w111 + w112 + w113 + w114 + w115 + w116,
        w230,
        w233,
        w236,
        w239,
        w242,
        w245,
        w248,
        w256,
        w23,
        w76,
        w93,
        w139,
        w200,
        w230,
        J_link_4 + m_link_4*(c_link_4**2) + w108 + w109 + w112 + w113 + w114 + w115 + w116,
        w259,
        w262,
        w265,
        w268,
        w271,
        w274,
        w281,
        w26,
        w77,
        w95,
        w144,
        w203,
        w233,
        w259,
        J_link_5 + m_link_5*(c_link_5**2) + w108 + w109 + w113 + w114 + w115 + w116,
        w284,
        w287,
        w290,
        w293,
        w296,
        w302,
        w29,
        w78,
        w97,
        w149,
        w206,
        w236,
        w262,
        w284,
        J_link_6 + m_link_6*(c_link_6**2) + w108 + w109 + w114 + w115 + w116,
        w305,
        w308,
        w311,
        w314,
        w319,
        w32,
        w79,
        w99,
        w154,
        w209,
        w239,
        w265,
        w287,
        w305,
        J_link_7 + m_link_7*(c_link_7**2) + w108 + w109 + w115 + w116,
        w322,
        w325,
        w328,
        w332,
        w35,
        w80,
        w101,
        w159,
        w212,
        w242,
        w268,
        w290,
        w308,
        w322,
        J_link_8 + m_link_8*(c_link_8**2) + w108 + w109 + w116,
        w335,
        w338,
        w341,
        w38,
        w81,
        w103,
        w164,
        w215,
        w245,
        w271,
        w293,
        w311,
        w325,
        w335,
        J_link_9 + m_link_9*(c_link_9**2) + w108 + w109,
        w344,
        w346,
        w41,
        w82,
        w105,
        w168,
        w218,
        w248,
        w274,
        w296,
        w314,
        w328,
        w338,
        w344,
        J_debris + J_link_10 + m_debris*(d_throat**2) + m_link_10*(c_link_10**2) + w108 + (1/5)*d_throat*length*m_debris,
        w347,
        w71,
        w83,
        w106,
        w194,
        w227,
        w256,
        w281,
        w302,
        w319,
        w332,
        w341,
        w346,
        w347,
        w42 + (1/20)*m_link_6 + (1/25)*m_link_5 + w348 + (1/100)*m_link_2 + (2/25)*m_link_9 + (3/50)*m_link_7 + (3/100)*m_link_4 + (7/100)*m_link_8 + (9/100)*m_link_10 + m_link_1*(dc_link_1**2) + m_link_10*(dc_link_10**2) + m_link_2*(dc_link_2**2) + m_link_3*(dc_link_3**2) + m_link_4*(dc_link_4**2) + m_link_5*(dc_link_5**2) + m_link_6*(dc_link_6**2) + m_link_7*(dc_link_7**2) + m_link_8*(dc_link_8**2) + m_link_9*(dc_link_9**2) + w350*w167 + w350*w217 + w350*w247 + w350*w273 + w350*w295 + w350*w313 + w350*w327 + w350*w337 + w350*w343 + w352*w163 + w352*w214 + w352*w244 + w352*w270 + w352*w292 + w352*w310 + w352*w324 + w352*w334 + w354*w158 + w354*w211 + w354*w241 + w354*w267 + w354*w289 + w354*w307 + w354*w321 + w356*w153 + w356*w208 + w356*w238 + w356*w264 + w356*w286 + w356*w304 + w358*w148 + w358*w205 + w358*w235 + w358*w261 + w358*w283 + w360*w143 + w360*w202 + w360*w232 + w360*w258 + w362*w138 + w362*w199 + w362*w229 + w364*w133 + w364*w196 + (w349 + w351 + w348 + w363 + w361 + w359 + w357 + w355 + w353 + (1/5)*dc_link_2*m_link_2)*w128,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers minus the velocity-product and variable-mass inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = phi_10_dot**2
    w1 = length_dot**2
    w2 = c_link_10*m_link_10*w0 + d_throat*m_debris*w0 - dc_link_10*dm_link_10*w1 - ddc_link_10*m_link_10*w1 + (1/10)*length*m_debris*w0
    w3 = ca.cos(phi_10)
    w4 = -(1/10)*dm_link_10*w1
    w5 = phi_9_dot**2
    w6 = w4 + c_link_9*m_link_9*w5 - dc_link_9*dm_link_9*w1 - ddc_link_9*m_link_9*w1 + (1/10)*length*m_debris*w5 + (1/10)*length*m_link_10*w5
    w7 = ca.cos(phi_9)
    w8 = -(1/10)*dm_link_9*w1
    w9 = phi_8_dot**2
    w10 = w4 + w8 + c_link_8*m_link_8*w9 - dc_link_8*dm_link_8*w1 - ddc_link_8*m_link_8*w1 + (1/10)*length*m_debris*w9 + (1/10)*length*m_link_10*w9 + (1/10)*length*m_link_9*w9
    w11 = ca.cos(phi_8)
    w12 = -(1/10)*dm_link_8*w1
    w13 = phi_7_dot**2
    w14 = w4 + w12 + w8 + c_link_7*m_link_7*w13 - dc_link_7*dm_link_7*w1 - ddc_link_7*m_link_7*w1 + (1/10)*length*m_debris*w13 + (1/10)*length*m_link_10*w13 + (1/10)*length*m_link_8*w13 + (1/10)*length*m_link_9*w13
    w15 = ca.cos(phi_7)
    w16 = -(1/10)*dm_link_7*w1
    w17 = phi_6_dot**2
    w18 = w4 + w16 + w12 + w8 + c_link_6*m_link_6*w17 - dc_link_6*dm_link_6*w1 - ddc_link_6*m_link_6*w1 + (1/10)*length*m_debris*w17 + (1/10)*length*m_link_10*w17 + (1/10)*length*m_link_7*w17 + (1/10)*length*m_link_8*w17 + (1/10)*length*m_link_9*w17
    w19 = ca.cos(phi_6)
    w20 = -(1/10)*dm_link_6*w1
    w21 = phi_5_dot**2
    w22 = w4 + w20 + w16 + w12 + w8 + c_link_5*m_link_5*w21 - dc_link_5*dm_link_5*w1 - ddc_link_5*m_link_5*w1 + (1/10)*length*m_debris*w21 + (1/10)*length*m_link_10*w21 + (1/10)*length*m_link_6*w21 + (1/10)*length*m_link_7*w21 + (1/10)*length*m_link_8*w21 + (1/10)*length*m_link_9*w21
    w23 = ca.cos(phi_5)
    w24 = -(1/10)*dm_link_5*w1
    w25 = phi_4_dot**2
    w26 = w4 + w24 + w20 + w16 + w12 + w8 + c_link_4*m_link_4*w25 - dc_link_4*dm_link_4*w1 - ddc_link_4*m_link_4*w1 + (1/10)*length*m_debris*w25 + (1/10)*length*m_link_10*w25 + (1/10)*length*m_link_5*w25 + (1/10)*length*m_link_6*w25 + (1/10)*length*m_link_7*w25 + (1/10)*length*m_link_8*w25 + (1/10)*length*m_link_9*w25
    w27 = ca.cos(phi_4)
    w28 = -(1/10)*dm_link_4*w1
    w29 = phi_3_dot**2
    w30 = w4 + w28 + w24 + w20 + w16 + w12 + w8 + c_link_3*m_link_3*w29 - dc_link_3*dm_link_3*w1 - ddc_link_3*m_link_3*w1 + (1/10)*length*m_debris*w29 + (1/10)*length*m_link_10*w29 + (1/10)*length*m_link_4*w29 + (1/10)*length*m_link_5*w29 + (1/10)*length*m_link_6*w29 + (1/10)*length*m_link_7*w29 + (1/10)*length*m_link_8*w29 + (1/10)*length*m_link_9*w29
    w31 = ca.cos(phi_3)
    w32 = -(1/10)*dm_link_3*w1
    w33 = phi_2_dot**2
    w34 = w4 + w32 + w28 + w24 + w20 + w16 + w12 + w8 + c_link_2*m_link_2*w33 - dc_link_2*dm_link_2*w1 - ddc_link_2*m_link_2*w1 + (1/10)*length*m_debris*w33 + (1/10)*length*m_link_10*w33 + (1/10)*length*m_link_3*w33 + (1/10)*length*m_link_4*w33 + (1/10)*length*m_link_5*w33 + (1/10)*length*m_link_6*w33 + (1/10)*length*m_link_7*w33 + (1/10)*length*m_link_8*w33 + (1/10)*length*m_link_9*w33
    w35 = ca.cos(phi_2)
    w36 = phi_1_dot**2
    w37 = w4 - (1/10)*dm_link_2*w1 + w32 + w28 + w24 + w20 + w16 + w12 + w8 + c_link_1*m_link_1*w36 - dc_link_1*dm_link_1*w1 - ddc_link_1*m_link_1*w1 + (1/10)*length*m_debris*w36 + (1/10)*length*m_link_10*w36 + (1/10)*length*m_link_2*w36 + (1/10)*length*m_link_3*w36 + (1/10)*length*m_link_4*w36 + (1/10)*length*m_link_5*w36 + (1/10)*length*m_link_6*w36 + (1/10)*length*m_link_7*w36 + (1/10)*length*m_link_8*w36 + (1/10)*length*m_link_9*w36
    w38 = ca.cos(phi_1)
    w39 = theta_tug_dot**2
    w40 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed
    w41 = ca.cos(theta_tug)
    w42 = (1/5)*m_debris
    w43 = w42 + c_link_10*dm_link_10 + 2*dc_link_10*m_link_10
    w44 = ca.sin(phi_10)
    w45 = (1/5)*m_link_10
    w46 = (1/5)*m_link_3
    w47 = (1/5)*m_link_4
    w48 = (1/5)*m_link_5
    w49 = (1/5)*m_link_6
    w50 = (1/5)*m_link_7
    w51 = (1/5)*m_link_8
    w52 = (1/5)*m_link_9
    w53 = c_link_1*dm_link_1
    w54 = (1/10)*dm_link_10*length
    w55 = (1/10)*dm_link_2*length
    w56 = (1/10)*dm_link_3*length
    w57 = (1/10)*dm_link_4*length
    w58 = (1/10)*dm_link_5*length
    w59 = (1/10)*dm_link_6*length
    w60 = (1/10)*dm_link_7*length
    w61 = (1/10)*dm_link_8*length
    w62 = (1/10)*dm_link_9*length
    w63 = w42 + w45 + (1/5)*m_link_2 + w46 + w47 + w48 + w49 + w50 + w51 + w52 + w53 + 2*dc_link_1*m_link_1 + w54 + w55 + w56 + w57 + w58 + w59 + w60 + w61 + w62
    w64 = ca.sin(phi_1)
    w65 = c_link_2*dm_link_2
    w66 = w42 + w45 + w46 + w47 + w48 + w49 + w50 + w51 + w52 + w65 + 2*dc_link_2*m_link_2 + w54 + w56 + w57 + w58 + w59 + w60 + w61 + w62
    w67 = ca.sin(phi_2)
    w68 = c_link_3*dm_link_3
    w69 = w42 + w45 + w47 + w48 + w49 + w50 + w51 + w52 + w68 + 2*dc_link_3*m_link_3 + w54 + w57 + w58 + w59 + w60 + w61 + w62
    w70 = ca.sin(phi_3)
    w71 = c_link_4*dm_link_4
    w72 = w42 + w45 + w48 + w49 + w50 + w51 + w52 + w71 + 2*dc_link_4*m_link_4 + w54 + w58 + w59 + w60 + w61 + w62
    w73 = ca.sin(phi_4)
    w74 = c_link_5*dm_link_5
    w75 = w42 + w45 + w49 + w50 + w51 + w52 + w74 + 2*dc_link_5*m_link_5 + w54 + w59 + w60 + w61 + w62
    w76 = ca.sin(phi_5)
    w77 = c_link_6*dm_link_6
    w78 = w42 + w45 + w50 + w51 + w52 + w77 + 2*dc_link_6*m_link_6 + w54 + w60 + w61 + w62
    w79 = ca.sin(phi_6)
    w80 = c_link_7*dm_link_7
    w81 = w42 + w45 + w51 + w52 + w80 + 2*dc_link_7*m_link_7 + w54 + w61 + w62
    w82 = ca.sin(phi_7)
    w83 = c_link_8*dm_link_8
    w84 = w42 + w45 + w52 + w83 + 2*dc_link_8*m_link_8 + w54 + w62
    w85 = ca.sin(phi_8)
    w86 = c_link_9*dm_link_9
    w87 = w42 + w45 + w86 + 2*dc_link_9*m_link_9 + w54
    w88 = ca.sin(phi_9)
    w89 = dm_link_1 + dm_link_10 + dm_link_2 + dm_link_3 + dm_link_4 + dm_link_5 + dm_link_6 + dm_link_7 + dm_link_8 + dm_link_9 + dm_stowed
    w90 = ca.sin(theta_tug)
    w91 = phi_1_dot - theta_tug_dot
    w92 = -theta_tug
    w93 = phi_1 + w92
    w94 = phi_10 + w92
    w95 = ca.sin(w94)
    w96 = phi_9 + w92
    w97 = ca.sin(w96)
    w98 = phi_8 + w92
    w99 = ca.sin(w98)
    w100 = phi_7 + w92
    w101 = ca.sin(w100)
    w102 = phi_6 + w92
    w103 = ca.sin(w102)
    w104 = phi_5 + w92
    w105 = ca.sin(w104)
    w106 = phi_4 + w92
    w107 = ca.sin(w106)
    w108 = phi_3 + w92
    w109 = ca.sin(w108)
    w110 = phi_2 + w92
    w111 = ca.sin(w110)
    w112 = ca.sin(w93)
    w113 = a_root**2
    w114 = ca.cos(w94)
    w115 = ca.cos(w93)
    w116 = ca.cos(w110)
    w117 = ca.cos(w108)
    w118 = ca.cos(w106)
    w119 = ca.cos(w104)
    w120 = ca.cos(w102)
    w121 = ca.cos(w100)
    w122 = ca.cos(w98)
    w123 = ca.cos(w96)
    w124 = phi_2_dot - phi_1_dot
    w125 = phi_2 - phi_1
    w126 = -(1/10)*ddc_link_10*m_link_10*w1
    w127 = (1/10)*c_link_10*m_link_10*w0
    w128 = (1/10)*d_throat*m_debris*w0
    w129 = (1/100)*length*m_debris*w0
    w130 = -(1/10)*dc_link_10*dm_link_10*w1 + w126 + w127 + w128 + w129
    w131 = phi_1 - phi_10
    w132 = ca.sin(w131)
    w133 = -(1/100)*dm_link_10*w1
    w134 = -(1/10)*ddc_link_9*m_link_9*w1
    w135 = (1/10)*c_link_9*m_link_9*w5
    w136 = (1/100)*length*m_debris*w5
    w137 = (1/100)*length*m_link_10*w5
    w138 = w133 - (1/10)*dc_link_9*dm_link_9*w1 + w134 + w135 + w136 + w137
    w139 = -phi_9
    w140 = phi_1 + w139
    w141 = ca.sin(w140)
    w142 = -(1/100)*dm_link_9*w1
    w143 = -(1/10)*ddc_link_8*m_link_8*w1
    w144 = (1/10)*c_link_8*m_link_8*w9
    w145 = (1/100)*length*m_debris*w9
    w146 = (1/100)*length*m_link_10*w9
    w147 = (1/100)*length*m_link_9*w9
    w148 = w133 + w142 - (1/10)*dc_link_8*dm_link_8*w1 + w143 + w144 + w145 + w146 + w147
    w149 = -phi_8
    w150 = phi_1 + w149
    w151 = ca.sin(w150)
    w152 = -(1/100)*dm_link_8*w1
    w153 = -(1/10)*ddc_link_7*m_link_7*w1
    w154 = (1/10)*c_link_7*m_link_7*w13
    w155 = (1/100)*length*m_debris*w13
    w156 = (1/100)*length*m_link_10*w13
    w157 = (1/100)*length*m_link_8*w13
    w158 = (1/100)*length*m_link_9*w13
    w159 = w133 + w152 + w142 - (1/10)*dc_link_7*dm_link_7*w1 + w153 + w154 + w155 + w156 + w157 + w158
    w160 = -phi_7
    w161 = phi_1 + w160
    w162 = ca.sin(w161)
    w163 = -(1/100)*dm_link_7*w1
    w164 = -(1/10)*ddc_link_6*m_link_6*w1
    w165 = (1/10)*c_link_6*m_link_6*w17
    w166 = (1/100)*length*m_debris*w17
    w167 = (1/100)*length*m_link_10*w17
    w168 = (1/100)*length*m_link_7*w17
    w169 = (1/100)*length*m_link_8*w17
    w170 = (1/100)*length*m_link_9*w17
    w171 = w133 + w163 + w152 + w142 - (1/10)*dc_link_6*dm_link_6*w1 + w164 + w165 + w166 + w167 + w168 + w169 + w170
    w172 = -phi_6
    w173 = phi_1 + w172
    w174 = ca.sin(w173)
    w175 = -(1/100)*dm_link_6*w1
    w176 = -(1/10)*ddc_link_5*m_link_5*w1
    w177 = (1/10)*c_link_5*m_link_5*w21
    w178 = (1/100)*length*m_debris*w21
    w179 = (1/100)*length*m_link_10*w21
    w180 = (1/100)*length*m_link_6*w21
    w181 = (1/100)*length*m_link_7*w21
    w182 = (1/100)*length*m_link_8*w21
    w183 = (1/100)*length*m_link_9*w21
    w184 = w133 + w175 + w163 + w152 + w142 - (1/10)*dc_link_5*dm_link_5*w1 + w176 + w177 + w178 + w179 + w180 + w181 + w182 + w183
    w185 = -phi_5
    w186 = phi_1 + w185
    w187 = ca.sin(w186)
    w188 = -(1/100)*dm_link_5*w1
    w189 = -(1/10)*ddc_link_4*m_link_4*w1
    w190 = (1/10)*c_link_4*m_link_4*w25
    w191 = (1/100)*length*m_debris*w25
    w192 = (1/100)*length*m_link_10*w25
    w193 = (1/100)*length*m_link_5*w25
    w194 = (1/100)*length*m_link_6*w25
    w195 = (1/100)*length*m_link_7*w25
    w196 = (1/100)*length*m_link_8*w25
    w197 = (1/100)*length*m_link_9*w25
    w198 = w133 + w188 + w175 + w163 + w152 + w142 - (1/10)*dc_link_4*dm_link_4*w1 + w189 + w190 + w191 + w192 + w193 + w194 + w195 + w196 + w197
    w199 = -phi_4
    w200 = phi_1 + w199
    w201 = ca.sin(w200)
    w202 = -(1/100)*dm_link_4*w1
    w203 = -(1/10)*ddc_link_3*m_link_3*w1
    w204 = (1/10)*c_link_3*m_link_3*w29
    w205 = (1/100)*length*m_debris*w29
    w206 = (1/100)*length*m_link_10*w29
    w207 = (1/100)*length*m_link_4*w29
    w208 = (1/100)*length*m_link_5*w29
    w209 = (1/100)*length*m_link_6*w29
    w210 = (1/100)*length*m_link_7*w29
    w211 = (1/100)*length*m_link_8*w29
    w212 = (1/100)*length*m_link_9*w29
    w213 = w133 + w202 + w188 + w175 + w163 + w152 + w142 - (1/10)*dc_link_3*dm_link_3*w1 + w203 + w204 + w205 + w206 + w207 + w208 + w209 + w210 + w211 + w212
    w214 = -phi_3
    w215 = phi_1 + w214
    w216 = ca.sin(w215)
    w217 = -(1/10)*ddc_link_2*m_link_2*w1
    w218 = (1/10)*c_link_2*m_link_2*w33
    w219 = (1/100)*length*m_debris*w33
    w220 = (1/100)*length*m_link_10*w33
    w221 = (1/100)*length*m_link_3*w33
    w222 = (1/100)*length*m_link_4*w33
    w223 = (1/100)*length*m_link_5*w33
    w224 = (1/100)*length*m_link_6*w33
    w225 = (1/100)*length*m_link_7*w33
    w226 = (1/100)*length*m_link_8*w33
    w227 = (1/100)*length*m_link_9*w33
    w228 = -phi_2
    w229 = phi_1 + w228
    w230 = ca.sin(w229)
    w231 = w53 + w54 + w55 + w56 + w57 + w58 + w59 + w60 + w61 + w62
    w232 = (1/10)*length*m_debris
    w233 = (1/10)*length*m_link_10
    w234 = (1/10)*length*m_link_3
    w235 = (1/10)*length*m_link_4
    w236 = (1/10)*length*m_link_5
    w237 = (1/10)*length*m_link_6
    w238 = (1/10)*length*m_link_7
    w239 = (1/10)*length*m_link_8
    w240 = (1/10)*length*m_link_9
    w241 = c_link_1**2
    w242 = length**2
    w243 = (1/50)*m_debris
    w244 = w243 + (1/5)*dc_link_10*m_link_10 + (1/10)*c_link_10*dm_link_10
    w245 = ca.cos(w131)
    w246 = (1/50)*m_link_10
    w247 = (1/50)*m_link_4
    w248 = (1/50)*m_link_5
    w249 = (1/50)*m_link_6
    w250 = (1/50)*m_link_7
    w251 = (1/50)*m_link_8
    w252 = (1/50)*m_link_9
    w253 = (1/100)*dm_link_10*length
    w254 = (1/100)*dm_link_4*length
    w255 = (1/100)*dm_link_5*length
    w256 = (1/100)*dm_link_6*length
    w257 = (1/100)*dm_link_7*length
    w258 = (1/100)*dm_link_8*length
    w259 = (1/100)*dm_link_9*length
    w260 = ca.cos(w229)
    w261 = w243 + w246 + w247 + w248 + w249 + w250 + w251 + w252 + (1/5)*dc_link_3*m_link_3 + (1/10)*c_link_3*dm_link_3 + w253 + w254 + w255 + w256 + w257 + w258 + w259
    w262 = ca.cos(w215)
    w263 = w243 + w246 + w248 + w249 + w250 + w251 + w252 + (1/5)*dc_link_4*m_link_4 + (1/10)*c_link_4*dm_link_4 + w253 + w255 + w256 + w257 + w258 + w259
    w264 = ca.cos(w200)
    w265 = w243 + w246 + w249 + w250 + w251 + w252 + (1/5)*dc_link_5*m_link_5 + (1/10)*c_link_5*dm_link_5 + w253 + w256 + w257 + w258 + w259
    w266 = ca.cos(w186)
    w267 = w243 + w246 + w250 + w251 + w252 + (1/5)*dc_link_6*m_link_6 + (1/10)*c_link_6*dm_link_6 + w253 + w257 + w258 + w259
    w268 = ca.cos(w173)
    w269 = w243 + w246 + w251 + w252 + (1/5)*dc_link_7*m_link_7 + (1/10)*c_link_7*dm_link_7 + w253 + w258 + w259
    w270 = ca.cos(w161)
    w271 = w243 + w246 + w252 + (1/5)*dc_link_8*m_link_8 + (1/10)*c_link_8*dm_link_8 + w253 + w259
    w272 = ca.cos(w150)
    w273 = w243 + w246 + (1/5)*dc_link_9*m_link_9 + (1/10)*c_link_9*dm_link_9 + w253
    w274 = ca.cos(w140)
    w275 = phi_3_dot - phi_2_dot
    w276 = phi_3 + w228
    w277 = -(1/100)*dm_link_10*length*w1
    w278 = -(1/100)*dm_link_4*length*w1
    w279 = -(1/100)*dm_link_5*length*w1
    w280 = -(1/100)*dm_link_6*length*w1
    w281 = -(1/100)*dm_link_7*length*w1
    w282 = -(1/100)*dm_link_8*length*w1
    w283 = -(1/100)*dm_link_9*length*w1
    w284 = (1/100)*m_debris*w242*w36
    w285 = (1/100)*m_link_10*w242*w36
    w286 = (1/100)*m_link_4*w242*w36
    w287 = (1/100)*m_link_5*w242*w36
    w288 = (1/100)*m_link_6*w242*w36
    w289 = (1/100)*m_link_7*w242*w36
    w290 = (1/100)*m_link_8*w242*w36
    w291 = (1/100)*m_link_9*w242*w36
    w292 = phi_10 + w228
    w293 = ca.sin(w292)
    w294 = phi_2 + w139
    w295 = ca.sin(w294)
    w296 = phi_2 + w149
    w297 = ca.sin(w296)
    w298 = phi_2 + w160
    w299 = ca.sin(w298)
    w300 = phi_2 + w172
    w301 = ca.sin(w300)
    w302 = phi_2 + w185
    w303 = ca.sin(w302)
    w304 = phi_2 + w199
    w305 = ca.sin(w304)
    w306 = phi_2 + w214
    w307 = ca.sin(w306)
    w308 = w65 + w54 + w56 + w57 + w58 + w59 + w60 + w61 + w62
    w309 = c_link_2**2
    w310 = (1/50)*length*m_debris
    w311 = (1/50)*length*m_link_10
    w312 = (1/50)*length*m_link_4
    w313 = (1/50)*length*m_link_5
    w314 = (1/50)*length*m_link_6
    w315 = (1/50)*length*m_link_7
    w316 = (1/50)*length*m_link_8
    w317 = (1/50)*length*m_link_9
    w318 = (1/100)*dm_link_10*w242
    w319 = (1/100)*dm_link_4*w242
    w320 = (1/100)*dm_link_5*w242
    w321 = (1/100)*dm_link_6*w242
    w322 = (1/100)*dm_link_7*w242
    w323 = (1/100)*dm_link_8*w242
    w324 = (1/100)*dm_link_9*w242
    w325 = ca.cos(w292)
    w326 = ca.cos(w306)
    w327 = ca.cos(w304)
    w328 = ca.cos(w302)
    w329 = ca.cos(w300)
    w330 = ca.cos(w298)
    w331 = ca.cos(w296)
    w332 = ca.cos(w294)
    w333 = phi_4_dot - phi_3_dot
    w334 = phi_4 + w214
    w335 = -(1/10)*c_link_3*dm_link_3*w1
    w336 = (1/100)*m_debris*w242*w33
    w337 = (1/100)*m_link_10*w242*w33
    w338 = (1/100)*m_link_5*w242*w33
    w339 = (1/100)*m_link_6*w242*w33
    w340 = (1/100)*m_link_7*w242*w33
    w341 = (1/100)*m_link_8*w242*w33
    w342 = (1/100)*m_link_9*w242*w33
    w343 = phi_10 + w214
    w344 = ca.sin(w343)
    w345 = phi_3 + w139
    w346 = ca.sin(w345)
    w347 = phi_3 + w149
    w348 = ca.sin(w347)
    w349 = phi_3 + w160
    w350 = ca.sin(w349)
    w351 = phi_3 + w172
    w352 = ca.sin(w351)
    w353 = phi_3 + w185
    w354 = ca.sin(w353)
    w355 = phi_3 + w199
    w356 = ca.sin(w355)
    w357 = w68 + w54 + w57 + w58 + w59 + w60 + w61 + w62
    w358 = c_link_3**2
    w359 = (1/5)*c_link_3*m_link_3 + w310 + w311 + w312 + w313 + w314 + w315 + w316 + w317 + w318 + w319 + w320 + w321 + w322 + w323 + w324 + (1/10)*c_link_3*dm_link_3*length
    w360 = ca.cos(w343)
    w361 = ca.cos(w355)
    w362 = ca.cos(w353)
    w363 = ca.cos(w351)
    w364 = ca.cos(w349)
    w365 = ca.cos(w347)
    w366 = ca.cos(w345)
    w367 = phi_5_dot - phi_4_dot
    w368 = phi_5 + w199
    w369 = -(1/10)*c_link_4*dm_link_4*w1
    w370 = (1/100)*m_debris*w242*w29
    w371 = (1/100)*m_link_10*w242*w29
    w372 = (1/100)*m_link_6*w242*w29
    w373 = (1/100)*m_link_7*w242*w29
    w374 = (1/100)*m_link_8*w242*w29
    w375 = (1/100)*m_link_9*w242*w29
    w376 = phi_10 + w199
    w377 = ca.sin(w376)
    w378 = phi_4 + w139
    w379 = ca.sin(w378)
    w380 = phi_4 + w149
    w381 = ca.sin(w380)
    w382 = phi_4 + w160
    w383 = ca.sin(w382)
    w384 = phi_4 + w172
    w385 = ca.sin(w384)
    w386 = phi_4 + w185
    w387 = ca.sin(w386)
    w388 = w71 + w54 + w58 + w59 + w60 + w61 + w62
    w389 = c_link_4**2
    w390 = (1/5)*c_link_4*m_link_4 + w310 + w311 + w313 + w314 + w315 + w316 + w317 + w318 + w320 + w321 + w322 + w323 + w324 + (1/10)*c_link_4*dm_link_4*length
    w391 = ca.cos(w376)
    w392 = ca.cos(w386)
    w393 = ca.cos(w384)
    w394 = ca.cos(w382)
    w395 = ca.cos(w380)
    w396 = ca.cos(w378)
    w397 = phi_6_dot - phi_5_dot
    w398 = phi_6 + w185
    w399 = -(1/10)*c_link_5*dm_link_5*w1
    w400 = (1/100)*m_debris*w242*w25
    w401 = (1/100)*m_link_10*w242*w25
    w402 = (1/100)*m_link_7*w242*w25
    w403 = (1/100)*m_link_8*w242*w25
    w404 = (1/100)*m_link_9*w242*w25
    w405 = phi_10 + w185
    w406 = ca.sin(w405)
    w407 = phi_5 + w139
    w408 = ca.sin(w407)
    w409 = phi_5 + w149
    w410 = ca.sin(w409)
    w411 = phi_5 + w160
    w412 = ca.sin(w411)
    w413 = phi_5 + w172
    w414 = ca.sin(w413)
    w415 = w74 + w54 + w59 + w60 + w61 + w62
    w416 = c_link_5**2
    w417 = (1/5)*c_link_5*m_link_5 + w310 + w311 + w314 + w315 + w316 + w317 + w318 + w321 + w322 + w323 + w324 + (1/10)*c_link_5*dm_link_5*length
    w418 = ca.cos(w405)
    w419 = ca.cos(w413)
    w420 = ca.cos(w411)
    w421 = ca.cos(w409)
    w422 = ca.cos(w407)
    w423 = phi_7_dot - phi_6_dot
    w424 = phi_7 + w172
    w425 = -(1/10)*c_link_6*dm_link_6*w1
    w426 = (1/100)*m_debris*w242*w21
    w427 = (1/100)*m_link_10*w242*w21
    w428 = (1/100)*m_link_8*w242*w21
    w429 = (1/100)*m_link_9*w242*w21
    w430 = phi_10 + w172
    w431 = ca.sin(w430)
    w432 = phi_6 + w139
    w433 = ca.sin(w432)
    w434 = phi_6 + w149
    w435 = ca.sin(w434)
    w436 = phi_6 + w160
    w437 = ca.sin(w436)
    w438 = w77 + w54 + w60 + w61 + w62
    w439 = c_link_6**2
    w440 = (1/5)*c_link_6*m_link_6 + w310 + w311 + w315 + w316 + w317 + w318 + w322 + w323 + w324 + (1/10)*c_link_6*dm_link_6*length
    w441 = ca.cos(w430)
    w442 = ca.cos(w436)
    w443 = ca.cos(w434)
    w444 = ca.cos(w432)
    w445 = phi_8_dot - phi_7_dot
    w446 = phi_8 + w160
    w447 = -(1/10)*c_link_7*dm_link_7*w1
    w448 = (1/100)*m_debris*w242*w17
    w449 = (1/100)*m_link_10*w242*w17
    w450 = (1/100)*m_link_9*w242*w17
    w451 = phi_10 + w160
    w452 = ca.sin(w451)
    w453 = phi_7 + w139
    w454 = ca.sin(w453)
    w455 = phi_7 + w149
    w456 = ca.sin(w455)
    w457 = w80 + w54 + w61 + w62
    w458 = c_link_7**2
    w459 = (1/5)*c_link_7*m_link_7 + w310 + w311 + w316 + w317 + w318 + w323 + w324 + (1/10)*c_link_7*dm_link_7*length
    w460 = ca.cos(w451)
    w461 = ca.cos(w455)
    w462 = ca.cos(w453)
    w463 = phi_9_dot - phi_8_dot
    w464 = phi_9 + w149
    w465 = -(1/10)*c_link_8*dm_link_8*w1
    w466 = (1/100)*m_debris*w242*w13
    w467 = (1/100)*m_link_10*w242*w13
    w468 = phi_10 + w149
    w469 = ca.sin(w468)
    w470 = phi_8 + w139
    w471 = ca.sin(w470)
    w472 = w83 + w54 + w62
    w473 = c_link_8**2
    w474 = (1/5)*c_link_8*m_link_8 + w310 + w311 + w317 + w318 + w324 + (1/10)*c_link_8*dm_link_8*length
    w475 = ca.cos(w468)
    w476 = ca.cos(w470)
    w477 = phi_10_dot - phi_9_dot
    w478 = phi_10 + w139
    w479 = -(1/10)*c_link_9*dm_link_9*w1
    w480 = (1/100)*m_debris*w242*w9
    w481 = ca.sin(w478)
    w482 = w86 + w54
    w483 = c_link_9**2
    w484 = (1/5)*c_link_9*m_link_9 + w310 + w311 + w318 + (1/10)*c_link_9*dm_link_9*length
    w485 = ca.cos(w478)
    w486 = -(1/10)*c_link_10*dm_link_10*w1
    w487 = c_link_10**2
    w488 = (1/5)*c_link_10*m_link_10 + (1/5)*d_throat*m_debris + w310 + (1/10)*c_link_10*dm_link_10*length
    w489 = -(1/5)*dc_link_10*dm_link_10*w1
    w490 = (1/100)*length*m_debris*w36
    w491 = -(1/50)*dm_link_10*w1
    w492 = -(1/5)*dc_link_9*dm_link_9*w1
    w493 = (1/100)*length*m_link_10*w36
    w494 = -(1/50)*dm_link_9*w1
    w495 = -(1/5)*dc_link_8*dm_link_8*w1
    w496 = (1/100)*length*m_link_9*w36
    w497 = -(1/50)*dm_link_8*w1
    w498 = -(1/5)*dc_link_7*dm_link_7*w1
    w499 = (1/100)*length*m_link_8*w36
    w500 = -(1/50)*dm_link_7*w1
    w501 = -(1/5)*dc_link_6*dm_link_6*w1
    w502 = (1/100)*length*m_link_7*w36
    w503 = -(1/50)*dm_link_6*w1
    w504 = -(1/5)*dc_link_5*dm_link_5*w1
    w505 = (1/100)*length*m_link_6*w36
    w506 = -(1/50)*dm_link_5*w1
    w507 = -(1/5)*dc_link_4*dm_link_4*w1
    w508 = (1/100)*length*m_link_5*w36
    w509 = -(1/50)*dm_link_4*w1
    w510 = -(1/5)*dc_link_3*dm_link_3*w1
    w511 = (1/100)*length*m_link_4*w36
    w512 = -(1/50)*dm_link_3*w1
    w513 = (1/100)*length*m_link_3*w36
    w514 = x_tug_dot**2
    w515 = y_tug_dot**2
    w516 = w113*w39
    w517 = dc_link_1**2
    w518 = -2*a_root*theta_tug_dot*x_tug_dot*w90
    w519 = 2*a_root*theta_tug_dot*y_tug_dot*w41
    w520 = dc_link_10**2
    w521 = (1/50)*w1
    w522 = (w521 + (1/50)*phi_1_dot*phi_2_dot*w242)*w260
    w523 = (w521 + (1/50)*phi_1_dot*phi_3_dot*w242)*w262
    w524 = (w521 + (1/50)*phi_1_dot*phi_4_dot*w242)*w264
    w525 = (w521 + (1/50)*phi_1_dot*phi_5_dot*w242)*w266
    w526 = (w521 + (1/50)*phi_1_dot*phi_6_dot*w242)*w268
    w527 = (w521 + (1/50)*phi_1_dot*phi_7_dot*w242)*w270
    w528 = (w521 + (1/50)*phi_1_dot*phi_8_dot*w242)*w272
    w529 = (w521 + (1/50)*phi_2_dot*phi_3_dot*w242)*w326
    w530 = (w521 + (1/50)*phi_2_dot*phi_4_dot*w242)*w327
    w531 = (w521 + (1/50)*phi_2_dot*phi_5_dot*w242)*w328
    w532 = (w521 + (1/50)*phi_2_dot*phi_6_dot*w242)*w329
    w533 = (w521 + (1/50)*phi_2_dot*phi_7_dot*w242)*w330
    w534 = (w521 + (1/50)*phi_2_dot*phi_8_dot*w242)*w331
    w535 = (w521 + (1/50)*phi_3_dot*phi_4_dot*w242)*w361
    w536 = (w521 + (1/50)*phi_3_dot*phi_5_dot*w242)*w362
    w537 = (w521 + (1/50)*phi_3_dot*phi_6_dot*w242)*w363
    w538 = (w521 + (1/50)*phi_3_dot*phi_7_dot*w242)*w364
    w539 = (w521 + (1/50)*phi_3_dot*phi_8_dot*w242)*w365
    w540 = (w521 + (1/50)*phi_4_dot*phi_5_dot*w242)*w392
    w541 = (w521 + (1/50)*phi_4_dot*phi_6_dot*w242)*w393
    w542 = (w521 + (1/50)*phi_4_dot*phi_7_dot*w242)*w394
    w543 = (w521 + (1/50)*phi_4_dot*phi_8_dot*w242)*w395
    w544 = (w521 + (1/50)*phi_5_dot*phi_6_dot*w242)*w419
    w545 = (w521 + (1/50)*phi_5_dot*phi_7_dot*w242)*w420
    w546 = (w521 + (1/50)*phi_5_dot*phi_8_dot*w242)*w421
    w547 = (w521 + (1/50)*phi_6_dot*phi_7_dot*w242)*w442
    w548 = (w521 + (1/50)*phi_6_dot*phi_8_dot*w242)*w443
    w549 = (w521 + (1/50)*phi_7_dot*phi_8_dot*w242)*w461
    w550 = (1/5)*dc_link_10*w1
    w551 = (1/5)*length_dot*x_tug_dot
    w552 = (w551 + (1/5)*length*phi_1_dot*y_tug_dot)*w38
    w553 = (w551 + (1/5)*length*phi_2_dot*y_tug_dot)*w35
    w554 = (w551 + (1/5)*length*phi_3_dot*y_tug_dot)*w31
    w555 = (w551 + (1/5)*length*phi_4_dot*y_tug_dot)*w27
    w556 = (w551 + (1/5)*length*phi_5_dot*y_tug_dot)*w23
    w557 = (w551 + (1/5)*length*phi_6_dot*y_tug_dot)*w19
    w558 = (w551 + (1/5)*length*phi_7_dot*y_tug_dot)*w15
    w559 = (w551 + (1/5)*length*phi_8_dot*y_tug_dot)*w11
    w560 = -(1/50)*length*length_dot*phi_1_dot
    w561 = (w560 + (1/50)*length*length_dot*phi_2_dot)*w230
    w562 = (1/50)*length*length_dot*phi_3_dot
    w563 = (w560 + w562)*w216
    w564 = (1/50)*length*length_dot*phi_4_dot
    w565 = (w560 + w564)*w201
    w566 = (1/50)*length*length_dot*phi_5_dot
    w567 = (w560 + w566)*w187
    w568 = (1/50)*length*length_dot*phi_6_dot
    w569 = (w560 + w568)*w174
    w570 = (1/50)*length*length_dot*phi_7_dot
    w571 = (w560 + w570)*w162
    w572 = (1/50)*length*length_dot*phi_8_dot
    w573 = (w560 + w572)*w151
    w574 = (1/50)*length*length_dot*phi_9_dot
    w575 = -(1/50)*length*length_dot*phi_2_dot
    w576 = (w575 + w562)*w307
    w577 = (w575 + w564)*w305
    w578 = (w575 + w566)*w303
    w579 = (w575 + w568)*w301
    w580 = (w575 + w570)*w299
    w581 = (w575 + w572)*w297
    w582 = -(1/50)*length*length_dot*phi_3_dot
    w583 = (w582 + w564)*w356
    w584 = (w582 + w566)*w354
    w585 = (w582 + w568)*w352
    w586 = (w582 + w570)*w350
    w587 = (w582 + w572)*w348
    w588 = -(1/50)*length*length_dot*phi_4_dot
    w589 = (w588 + w566)*w387
    w590 = (w588 + w568)*w385
    w591 = (w588 + w570)*w383
    w592 = (w588 + w572)*w381
    w593 = -(1/50)*length*length_dot*phi_5_dot
    w594 = (w593 + w568)*w414
    w595 = (w593 + w570)*w412
    w596 = (w593 + w572)*w410
    w597 = -(1/50)*length*length_dot*phi_6_dot
    w598 = (w597 + w570)*w437
    w599 = (w597 + w572)*w435
    w600 = -(1/50)*length*length_dot*phi_7_dot
    w601 = (w600 + w572)*w456
    w602 = (1/5)*c_link_10*length_dot*phi_10_dot
    w603 = -(1/5)*length_dot*y_tug_dot
    w604 = -(w603 + (1/5)*length*phi_1_dot*x_tug_dot)*w64
    w605 = -(w603 + (1/5)*length*phi_2_dot*x_tug_dot)*w67
    w606 = -(w603 + (1/5)*length*phi_3_dot*x_tug_dot)*w70
    w607 = -(w603 + (1/5)*length*phi_4_dot*x_tug_dot)*w73
    w608 = -(w603 + (1/5)*length*phi_5_dot*x_tug_dot)*w76
    w609 = -(w603 + (1/5)*length*phi_6_dot*x_tug_dot)*w79
    w610 = -(w603 + (1/5)*length*phi_7_dot*x_tug_dot)*w82
    w611 = -(w603 + (1/5)*length*phi_8_dot*x_tug_dot)*w85
    w612 = (1/100)*w242*w36
    w613 = (1/100)*w242*w33
    w614 = (1/100)*w242*w29
    w615 = (1/100)*w242*w25
    w616 = (1/100)*w242*w21
    w617 = (1/100)*w242*w17
    w618 = (1/100)*w242*w13
    w619 = (1/100)*w242*w9
    w620 = (1/5)*a_root*length_dot*theta_tug_dot*w112
    w621 = (1/5)*a_root*length_dot*theta_tug_dot*w111
    w622 = (1/5)*a_root*length_dot*theta_tug_dot*w109
    w623 = (1/5)*a_root*length_dot*theta_tug_dot*w107
    w624 = (1/5)*a_root*length_dot*theta_tug_dot*w105
    w625 = (1/5)*a_root*length_dot*theta_tug_dot*w103
    w626 = (1/5)*a_root*length_dot*theta_tug_dot*w101
    w627 = (1/5)*a_root*length_dot*theta_tug_dot*w99
    w628 = (1/5)*a_root*length*phi_1_dot*theta_tug_dot*w115
    w629 = (1/5)*a_root*length*phi_2_dot*theta_tug_dot*w116
    w630 = (1/5)*a_root*length*phi_3_dot*theta_tug_dot*w117
    w631 = (1/5)*a_root*length*phi_4_dot*theta_tug_dot*w118
    w632 = (1/5)*a_root*length*phi_5_dot*theta_tug_dot*w119
    w633 = (1/5)*a_root*length*phi_6_dot*theta_tug_dot*w120
    w634 = (1/5)*a_root*length*phi_7_dot*theta_tug_dot*w121
    w635 = (1/5)*a_root*length*phi_8_dot*theta_tug_dot*w122
    w636 = dc_link_2**2
    w637 = dc_link_3**2
    w638 = (1/5)*dc_link_3*w1
    w639 = (1/5)*c_link_3*length_dot*phi_3_dot
    w640 = dc_link_4**2
    w641 = (1/5)*dc_link_4*w1
    w642 = (1/5)*c_link_4*length_dot*phi_4_dot
    w643 = dc_link_5**2
    w644 = (1/5)*dc_link_5*w1
    w645 = (1/5)*c_link_5*length_dot*phi_5_dot
    w646 = dc_link_6**2
    w647 = (1/5)*dc_link_6*w1
    w648 = (1/5)*c_link_6*length_dot*phi_6_dot
    w649 = dc_link_7**2
    w650 = (1/5)*dc_link_7*w1
    w651 = (1/5)*c_link_7*length_dot*phi_7_dot
    w652 = dc_link_8**2
    w653 = (1/5)*dc_link_8*w1
    w654 = (1/5)*c_link_8*length_dot*phi_8_dot
    w655 = dc_link_9**2
    w656 = (1/5)*dc_link_9*w1
    w657 = (1/5)*c_link_9*length_dot*phi_9_dot
    w658 = -(1/50)*m_debris*phi_2_dot
    w659 = (1/50)*m_debris*phi_10_dot
    w660 = (1/5)*dc_link_10*m_link_10*phi_10_dot
    w661 = (1/10)*c_link_10*dm_link_10*phi_10_dot
    w662 = -(1/50)*m_debris*phi_3_dot
    w663 = -(1/50)*m_debris*phi_4_dot
    w664 = -(1/50)*m_debris*phi_5_dot
    w665 = -(1/50)*m_debris*phi_6_dot
    w666 = -(1/50)*m_debris*phi_7_dot
    w667 = -(1/50)*m_debris*phi_8_dot
    w668 = -(1/50)*m_debris*phi_1_dot
    w669 = -(1/50)*m_link_10*phi_1_dot
    w670 = (1/50)*m_debris*phi_9_dot
    w671 = (1/50)*m_link_10*phi_9_dot
    w672 = -(1/100)*dm_link_10*length*phi_1_dot
    w673 = (1/5)*dc_link_9*m_link_9*phi_9_dot
    w674 = (1/10)*c_link_9*dm_link_9*phi_9_dot
    w675 = (1/100)*dm_link_10*length*phi_9_dot
    w676 = -(1/50)*m_link_10*phi_2_dot
    w677 = -(1/100)*dm_link_10*length*phi_2_dot
    w678 = -(1/50)*m_link_10*phi_3_dot
    w679 = -(1/100)*dm_link_10*length*phi_3_dot
    w680 = -(1/50)*m_link_10*phi_4_dot
    w681 = -(1/100)*dm_link_10*length*phi_4_dot
    w682 = -(1/50)*m_link_10*phi_5_dot
    w683 = -(1/100)*dm_link_10*length*phi_5_dot
    w684 = -(1/50)*m_link_10*phi_6_dot
    w685 = -(1/100)*dm_link_10*length*phi_6_dot
    w686 = -(1/50)*m_link_10*phi_7_dot
    w687 = -(1/100)*dm_link_10*length*phi_7_dot
    w688 = -(1/50)*m_link_9*phi_1_dot
    w689 = (1/50)*m_debris*phi_8_dot
    w690 = (1/50)*m_link_10*phi_8_dot
    w691 = (1/50)*m_link_9*phi_8_dot
    w692 = -(1/100)*dm_link_9*length*phi_1_dot
    w693 = (1/5)*dc_link_8*m_link_8*phi_8_dot
    w694 = (1/10)*c_link_8*dm_link_8*phi_8_dot
    w695 = (1/100)*dm_link_10*length*phi_8_dot
    w696 = (1/100)*dm_link_9*length*phi_8_dot
    w697 = -(1/50)*m_link_9*phi_2_dot
    w698 = -(1/100)*dm_link_9*length*phi_2_dot
    w699 = -(1/50)*m_link_9*phi_3_dot
    w700 = -(1/100)*dm_link_9*length*phi_3_dot
    w701 = -(1/50)*m_link_9*phi_4_dot
    w702 = -(1/100)*dm_link_9*length*phi_4_dot
    w703 = -(1/50)*m_link_9*phi_5_dot
    w704 = -(1/100)*dm_link_9*length*phi_5_dot
    w705 = -(1/50)*m_link_9*phi_6_dot
    w706 = -(1/100)*dm_link_9*length*phi_6_dot
    w707 = -(1/50)*m_link_8*phi_1_dot
    w708 = (1/50)*m_debris*phi_7_dot
    w709 = (1/50)*m_link_10*phi_7_dot
    w710 = (1/50)*m_link_8*phi_7_dot
    w711 = (1/50)*m_link_9*phi_7_dot
    w712 = -(1/100)*dm_link_8*length*phi_1_dot
    w713 = (1/5)*dc_link_7*m_link_7*phi_7_dot
    w714 = (1/10)*c_link_7*dm_link_7*phi_7_dot
    w715 = (1/100)*dm_link_10*length*phi_7_dot
    w716 = (1/100)*dm_link_8*length*phi_7_dot
    w717 = (1/100)*dm_link_9*length*phi_7_dot
    w718 = -(1/50)*m_link_8*phi_2_dot
    w719 = -(1/100)*dm_link_8*length*phi_2_dot
    w720 = -(1/50)*m_link_8*phi_3_dot
    w721 = -(1/100)*dm_link_8*length*phi_3_dot
    w722 = -(1/50)*m_link_8*phi_4_dot
    w723 = -(1/100)*dm_link_8*length*phi_4_dot
    w724 = -(1/50)*m_link_8*phi_5_dot
    w725 = -(1/100)*dm_link_8*length*phi_5_dot
    w726 = -(1/50)*m_link_7*phi_1_dot
    w727 = (1/50)*m_debris*phi_6_dot
    w728 = (1/50)*m_link_10*phi_6_dot
    w729 = (1/50)*m_link_7*phi_6_dot
    w730 = (1/50)*m_link_8*phi_6_dot
    w731 = (1/50)*m_link_9*phi_6_dot
    w732 = -(1/100)*dm_link_7*length*phi_1_dot
    w733 = (1/5)*dc_link_6*m_link_6*phi_6_dot
    w734 = (1/10)*c_link_6*dm_link_6*phi_6_dot
    w735 = (1/100)*dm_link_10*length*phi_6_dot
    w736 = (1/100)*dm_link_7*length*phi_6_dot
    w737 = (1/100)*dm_link_8*length*phi_6_dot
    w738 = (1/100)*dm_link_9*length*phi_6_dot
    w739 = -(1/50)*m_link_7*phi_2_dot
    w740 = -(1/100)*dm_link_7*length*phi_2_dot
    w741 = -(1/50)*m_link_7*phi_3_dot
    w742 = -(1/100)*dm_link_7*length*phi_3_dot
    w743 = -(1/50)*m_link_7*phi_4_dot
    w744 = -(1/100)*dm_link_7*length*phi_4_dot
    w745 = -(1/50)*m_link_6*phi_1_dot
    w746 = (1/50)*m_debris*phi_5_dot
    w747 = (1/50)*m_link_10*phi_5_dot
    w748 = (1/50)*m_link_6*phi_5_dot
    w749 = (1/50)*m_link_7*phi_5_dot
    w750 = (1/50)*m_link_8*phi_5_dot
    w751 = (1/50)*m_link_9*phi_5_dot
    w752 = -(1/100)*dm_link_6*length*phi_1_dot
    w753 = (1/5)*dc_link_5*m_link_5*phi_5_dot
    w754 = (1/10)*c_link_5*dm_link_5*phi_5_dot
    w755 = (1/100)*dm_link_10*length*phi_5_dot
    w756 = (1/100)*dm_link_6*length*phi_5_dot
    w757 = (1/100)*dm_link_7*length*phi_5_dot
    w758 = (1/100)*dm_link_8*length*phi_5_dot
    w759 = (1/100)*dm_link_9*length*phi_5_dot
    w760 = -(1/50)*m_link_6*phi_2_dot
    w761 = -(1/100)*dm_link_6*length*phi_2_dot
    w762 = -(1/50)*m_link_6*phi_3_dot
    w763 = -(1/100)*dm_link_6*length*phi_3_dot
    w764 = -(1/50)*m_link_5*phi_1_dot
    w765 = (1/50)*m_debris*phi_4_dot
    w766 = (1/50)*m_link_10*phi_4_dot
    w767 = (1/50)*m_link_5*phi_4_dot
    w768 = (1/50)*m_link_6*phi_4_dot
    w769 = (1/50)*m_link_7*phi_4_dot
    w770 = (1/50)*m_link_8*phi_4_dot
    w771 = (1/50)*m_link_9*phi_4_dot
    w772 = -(1/100)*dm_link_5*length*phi_1_dot
    w773 = (1/5)*dc_link_4*m_link_4*phi_4_dot
    w774 = (1/10)*c_link_4*dm_link_4*phi_4_dot
    w775 = (1/100)*dm_link_10*length*phi_4_dot
    w776 = (1/100)*dm_link_5*length*phi_4_dot
    w777 = (1/100)*dm_link_6*length*phi_4_dot
    w778 = (1/100)*dm_link_7*length*phi_4_dot
    w779 = (1/100)*dm_link_8*length*phi_4_dot
    w780 = (1/100)*dm_link_9*length*phi_4_dot
    w781 = -(1/50)*m_link_5*phi_2_dot
    w782 = -(1/100)*dm_link_5*length*phi_2_dot
    w783 = -(1/50)*m_link_4*phi_1_dot
    w784 = (1/50)*m_debris*phi_3_dot
    w785 = (1/50)*m_link_10*phi_3_dot
    w786 = (1/50)*m_link_4*phi_3_dot
    w787 = (1/50)*m_link_5*phi_3_dot
    w788 = (1/50)*m_link_6*phi_3_dot
    w789 = (1/50)*m_link_7*phi_3_dot
    w790 = (1/50)*m_link_8*phi_3_dot
    w791 = (1/50)*m_link_9*phi_3_dot
    w792 = -(1/100)*dm_link_4*length*phi_1_dot
    w793 = (1/5)*dc_link_3*m_link_3*phi_3_dot
    w794 = (1/10)*c_link_3*dm_link_3*phi_3_dot
    w795 = (1/100)*dm_link_10*length*phi_3_dot
    w796 = (1/100)*dm_link_4*length*phi_3_dot
    w797 = (1/100)*dm_link_5*length*phi_3_dot
    w798 = (1/100)*dm_link_6*length*phi_3_dot
    w799 = (1/100)*dm_link_7*length*phi_3_dot
    w800 = (1/100)*dm_link_8*length*phi_3_dot
    w801 = (1/100)*dm_link_9*length*phi_3_dot
    w802 = (1/10)*m_debris
    w803 = (1/10)*m_link_10
    w804 = (1/10)*m_link_9
    w805 = (1/10)*m_link_8
    w806 = (1/10)*m_link_7
    w807 = (1/10)*m_link_6
    w808 = (1/10)*m_link_5
    w809 = (1/10)*m_link_4
    w810 = (1/10)*m_link_3
    w811 = (1/10)*dm_link_10
    w812 = w811 + dc_link_9*dm_link_9
    w813 = (1/10)*dm_link_9
    w814 = w811 + w813 + dc_link_8*dm_link_8
    w815 = (1/10)*dm_link_8
    w816 = w811 + w815 + w813 + dc_link_7*dm_link_7
    w817 = (1/10)*dm_link_7
    w818 = w811 + w817 + w815 + w813 + dc_link_6*dm_link_6
    w819 = (1/10)*dm_link_6
    w820 = w811 + w819 + w817 + w815 + w813 + dc_link_5*dm_link_5
    w821 = (1/10)*dm_link_5
    w822 = w811 + w821 + w819 + w817 + w815 + w813 + dc_link_4*dm_link_4
    w823 = (1/10)*dm_link_4
    w824 = w811 + w823 + w821 + w819 + w817 + w815 + w813 + dc_link_3*dm_link_3
    w825 = (1/10)*dm_link_3
    w826 = w811 + w825 + w823 + w821 + w819 + w817 + w815 + w813 + dc_link_2*dm_link_2
    w827 = w811 + (1/10)*dm_link_2 + w825 + w823 + w821 + w819 + w817 + w815 + w813 + dc_link_1*dm_link_1
    out_F = ca.SX(ca.Sparsity.triplet(14, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w2*w3 + w6*w7 + w10*w11 + w14*w15 + w18*w19 + w22*w23 + w26*w27 + w30*w31 + w34*w35 + w37*w38 - dm_link_1*length_dot*x_tug_dot - dm_link_10*length_dot*x_tug_dot - dm_link_2*length_dot*x_tug_dot - dm_link_3*length_dot*x_tug_dot - dm_link_4*length_dot*x_tug_dot - dm_link_5*length_dot*x_tug_dot - dm_link_6*length_dot*x_tug_dot - dm_link_7*length_dot*x_tug_dot - dm_link_8*length_dot*x_tug_dot - dm_link_9*length_dot*x_tug_dot - dm_stowed*length_dot*x_tug_dot + a_root*w39*w40*w41 + length_dot*phi_10_dot*w43*w44 + length_dot*phi_1_dot*w63*w64 + length_dot*phi_2_dot*w66*w67 + length_dot*phi_3_dot*w69*w70 + length_dot*phi_4_dot*w72*w73 + length_dot*phi_5_dot*w75*w76 + length_dot*phi_6_dot*w78*w79 + length_dot*phi_7_dot*w81*w82 + length_dot*phi_8_dot*w84*w85 + length_dot*phi_9_dot*w87*w88 + a_root*length_dot*theta_tug_dot*w89*w90,
        w2*w44 + w6*w88 + w10*w85 + w14*w82 + w18*w79 + w22*w76 + w26*w73 + w30*w70 + w34*w67 + w37*w64 - dm_link_1*length_dot*y_tug_dot - dm_link_10*length_dot*y_tug_dot - dm_link_2*length_dot*y_tug_dot - dm_link_3*length_dot*y_tug_dot - dm_link_4*length_dot*y_tug_dot - dm_link_5*length_dot*y_tug_dot - dm_link_6*length_dot*y_tug_dot - dm_link_7*length_dot*y_tug_dot - dm_link_8*length_dot*y_tug_dot - dm_link_9*length_dot*y_tug_dot - dm_stowed*length_dot*y_tug_dot + a_root*w39*w40*w90 - length_dot*phi_10_dot*w43*w3 - length_dot*phi_1_dot*w63*w38 - length_dot*phi_2_dot*w66*w35 - length_dot*phi_3_dot*w69*w31 - length_dot*phi_4_dot*w72*w27 - length_dot*phi_5_dot*w75*w23 - length_dot*phi_6_dot*w78*w19 - length_dot*phi_7_dot*w81*w15 - length_dot*phi_8_dot*w84*w11 - length_dot*phi_9_dot*w87*w7 - a_root*length_dot*theta_tug_dot*w89*w41,
        d_joint_1*w91 + k_joint_1*w93 + a_root*w2*w95 + a_root*w6*w97 + a_root*w10*w99 + a_root*w14*w101 + a_root*w18*w103 + a_root*w22*w105 + a_root*w26*w107 + a_root*w30*w109 + a_root*w34*w111 + a_root*w37*w112 - dm_link_1*length_dot*theta_tug_dot*w113 - dm_link_10*length_dot*theta_tug_dot*w113 - dm_link_2*length_dot*theta_tug_dot*w113 - dm_link_3*length_dot*theta_tug_dot*w113 - dm_link_4*length_dot*theta_tug_dot*w113 - dm_link_5*length_dot*theta_tug_dot*w113 - dm_link_6*length_dot*theta_tug_dot*w113 - dm_link_7*length_dot*theta_tug_dot*w113 - dm_link_8*length_dot*theta_tug_dot*w113 - dm_link_9*length_dot*theta_tug_dot*w113 - dm_stowed*length_dot*theta_tug_dot*w113 + a_root*length_dot*x_tug_dot*w89*w90 - a_root*length_dot*phi_10_dot*w43*w114 - a_root*length_dot*phi_1_dot*w63*w115 - a_root*length_dot*phi_2_dot*w66*w116 - a_root*length_dot*phi_3_dot*w69*w117 - a_root*length_dot*phi_4_dot*w72*w118 - a_root*length_dot*phi_5_dot*w75*w119 - a_root*length_dot*phi_6_dot*w78*w120 - a_root*length_dot*phi_7_dot*w81*w121 - a_root*length_dot*phi_8_dot*w84*w122 - a_root*length_dot*phi_9_dot*w87*w123 - a_root*length_dot*y_tug_dot*w89*w41,
        d_joint_2*w124 + k_joint_2*w125 - d_joint_1*w91 - k_joint_1*w93 - dJ_link_1*length_dot*phi_1_dot - length*w130*w132 - length*w138*w141 - length*w148*w151 - length*w159*w162 - length*w171*w174 - length*w184*w187 - length*w198*w201 - length*w213*w216 - length*(w133 - (1/100)*dm_link_3*w1 + w202 + w188 + w175 + w163 + w152 + w142 - (1/10)*dc_link_2*dm_link_2*w1 + w217 + w218 + w219 + w220 + w221 + w222 + w223 + w224 + w225 + w226 + w227)*w230 + length_dot*x_tug_dot*w231*w64 - a_root*w39*(c_link_1*m_link_1 + w232 + w233 + (1/10)*length*m_link_2 + w234 + w235 + w236 + w237 + w238 + w239 + w240)*w112 - dm_link_1*length_dot*phi_1_dot*w241 - length_dot*y_tug_dot*w231*w38 - (1/50)*length*length_dot*m_debris*phi_1_dot - (1/50)*length*length_dot*m_link_10*phi_1_dot - (1/50)*length*length_dot*m_link_2*phi_1_dot - (1/50)*length*length_dot*m_link_3*phi_1_dot - (1/50)*length*length_dot*m_link_4*phi_1_dot - (1/50)*length*length_dot*m_link_5*phi_1_dot - (1/50)*length*length_dot*m_link_6*phi_1_dot - (1/50)*length*length_dot*m_link_7*phi_1_dot - (1/50)*length*length_dot*m_link_8*phi_1_dot - (1/50)*length*length_dot*m_link_9*phi_1_dot - (1/100)*dm_link_10*length_dot*phi_1_dot*w242 - (1/100)*dm_link_2*length_dot*phi_1_dot*w242 - (1/100)*dm_link_3*length_dot*phi_1_dot*w242 - (1/100)*dm_link_4*length_dot*phi_1_dot*w242 - (1/100)*dm_link_5*length_dot*phi_1_dot*w242 - (1/100)*dm_link_6*length_dot*phi_1_dot*w242 - (1/100)*dm_link_7*length_dot*phi_1_dot*w242 - (1/100)*dm_link_8*length_dot*phi_1_dot*w242 - (1/100)*dm_link_9*length_dot*phi_1_dot*w242 - a_root*length_dot*theta_tug_dot*w231*w115 - length*length_dot*phi_10_dot*w244*w245 - length*length_dot*phi_2_dot*(w243 + w246 + (1/50)*m_link_3 + w247 + w248 + w249 + w250 + w251 + w252 + (1/5)*dc_link_2*m_link_2 + (1/10)*c_link_2*dm_link_2 + w253 + (1/100)*dm_link_3*length + w254 + w255 + w256 + w257 + w258 + w259)*w260 - length*length_dot*phi_3_dot*w261*w262 - length*length_dot*phi_4_dot*w263*w264 - length*length_dot*phi_5_dot*w265*w266 - length*length_dot*phi_6_dot*w267*w268 - length*length_dot*phi_7_dot*w269*w270 - length*length_dot*phi_8_dot*w271*w272 - length*length_dot*phi_9_dot*w273*w274 - 2*c_link_1*dc_link_1*length_dot*m_link_1*phi_1_dot,
        d_joint_3*w275 + k_joint_3*w276 + (-(1/10)*c_link_2*dm_link_2*w1 + w277 - (1/100)*dm_link_3*length*w1 + w278 + w279 + w280 + w281 + w282 + w283 + w284 + w285 + (1/100)*m_link_3*w242*w36 + w286 + w287 + w288 + w289 + w290 + w291 + (1/10)*c_link_2*length*m_link_2*w36)*w230 - d_joint_2*w124 - k_joint_2*w125 + length*w130*w293 - dJ_link_2*length_dot*phi_2_dot - length*w138*w295 - length*w148*w297 - length*w159*w299 - length*w171*w301 - length*w184*w303 - length*w198*w305 - length*w213*w307 + length_dot*x_tug_dot*w308*w67 - a_root*w39*(c_link_2*m_link_2 + w232 + w233 + w234 + w235 + w236 + w237 + w238 + w239 + w240)*w111 - dm_link_2*length_dot*phi_2_dot*w309 - length_dot*phi_1_dot*((1/5)*c_link_2*m_link_2 + w310 + w311 + (1/50)*length*m_link_3 + w312 + w313 + w314 + w315 + w316 + w317 + w318 + (1/100)*dm_link_3*w242 + w319 + w320 + w321 + w322 + w323 + w324 + (1/10)*c_link_2*dm_link_2*length)*w260 - length_dot*y_tug_dot*w308*w35 - (1/50)*length*length_dot*m_debris*phi_2_dot - (1/50)*length*length_dot*m_link_10*phi_2_dot - (1/50)*length*length_dot*m_link_3*phi_2_dot - (1/50)*length*length_dot*m_link_4*phi_2_dot - (1/50)*length*length_dot*m_link_5*phi_2_dot - (1/50)*length*length_dot*m_link_6*phi_2_dot - (1/50)*length*length_dot*m_link_7*phi_2_dot - (1/50)*length*length_dot*m_link_8*phi_2_dot - (1/50)*length*length_dot*m_link_9*phi_2_dot - (1/100)*dm_link_10*length_dot*phi_2_dot*w242 - (1/100)*dm_link_3*length_dot*phi_2_dot*w242 - (1/100)*dm_link_4*length_dot*phi_2_dot*w242 - (1/100)*dm_link_5*length_dot*phi_2_dot*w242 - (1/100)*dm_link_6*length_dot*phi_2_dot*w242 - (1/100)*dm_link_7*length_dot*phi_2_dot*w242 - (1/100)*dm_link_8*length_dot*phi_2_dot*w242 - (1/100)*dm_link_9*length_dot*phi_2_dot*w242 - a_root*length_dot*theta_tug_dot*w308*w116 - length*length_dot*phi_10_dot*w244*w325 - length*length_dot*phi_3_dot*w261*w326 - length*length_dot*phi_4_dot*w263*w327 - length*length_dot*phi_5_dot*w265*w328 - length*length_dot*phi_6_dot*w267*w329 - length*length_dot*phi_7_dot*w269*w330 - length*length_dot*phi_8_dot*w271*w331 - length*length_dot*phi_9_dot*w273*w332 - 2*c_link_2*dc_link_2*length_dot*m_link_2*phi_2_dot,
        d_joint_4*w333 + k_joint_4*w334 + (w335 + w277 + w278 + w279 + w280 + w281 + w282 + w283 + w284 + w285 + w286 + w287 + w288 + w289 + w290 + w291 + (1/10)*c_link_3*length*m_link_3*w36)*w216 + (w335 + w277 + w278 + w279 + w280 + w281 + w282 + w283 + w336 + w337 + (1/100)*m_link_4*w242*w33 + w338 + w339 + w340 + w341 + w342 + (1/10)*c_link_3*length*m_link_3*w33)*w307 - d_joint_3*w275 - k_joint_3*w276 + length*w130*w344 - dJ_link_3*length_dot*phi_3_dot - length*w138*w346 - length*w148*w348 - length*w159*w350 - length*w171*w352 - length*w184*w354 - length*w198*w356 + length_dot*x_tug_dot*w357*w70 - a_root*w39*(c_link_3*m_link_3 + w232 + w233 + w235 + w236 + w237 + w238 + w239 + w240)*w109 - dm_link_3*length_dot*phi_3_dot*w358 - length_dot*phi_1_dot*w359*w262 - length_dot*phi_2_dot*w359*w326 - length_dot*y_tug_dot*w357*w31 - (1/50)*length*length_dot*m_debris*phi_3_dot - (1/50)*length*length_dot*m_link_10*phi_3_dot - (1/50)*length*length_dot*m_link_4*phi_3_dot - (1/50)*length*length_dot*m_link_5*phi_3_dot - (1/50)*length*length_dot*m_link_6*phi_3_dot - (1/50)*length*length_dot*m_link_7*phi_3_dot - (1/50)*length*length_dot*m_link_8*phi_3_dot - (1/50)*length*length_dot*m_link_9*phi_3_dot - (1/100)*dm_link_10*length_dot*phi_3_dot*w242 - (1/100)*dm_link_4*length_dot*phi_3_dot*w242 - (1/100)*dm_link_5*length_dot*phi_3_dot*w242 - (1/100)*dm_link_6*length_dot*phi_3_dot*w242 - (1/100)*dm_link_7*length_dot*phi_3_dot*w242 - (1/100)*dm_link_8*length_dot*phi_3_dot*w242 - (1/100)*dm_link_9*length_dot*phi_3_dot*w242 - a_root*length_dot*theta_tug_dot*w357*w117 - length*length_dot*phi_10_dot*w244*w360 - length*length_dot*phi_4_dot*w263*w361 - length*length_dot*phi_5_dot*w265*w362 - length*length_dot*phi_6_dot*w267*w363 - length*length_dot*phi_7_dot*w269*w364 - length*length_dot*phi_8_dot*w271*w365 - length*length_dot*phi_9_dot*w273*w366 - 2*c_link_3*dc_link_3*length_dot*m_link_3*phi_3_dot,
        d_joint_5*w367 + k_joint_5*w368 + (w369 + w277 + w279 + w280 + w281 + w282 + w283 + w284 + w285 + w287 + w288 + w289 + w290 + w291 + (1/10)*c_link_4*length*m_link_4*w36)*w201 + (w369 + w277 + w279 + w280 + w281 + w282 + w283 + w336 + w337 + w338 + w339 + w340 + w341 + w342 + (1/10)*c_link_4*length*m_link_4*w33)*w305 + (w369 + w277 + w279 + w280 + w281 + w282 + w283 + w370 + w371 + (1/100)*m_link_5*w242*w29 + w372 + w373 + w374 + w375 + (1/10)*c_link_4*length*m_link_4*w29)*w356 - d_joint_4*w333 - k_joint_4*w334 + length*w130*w377 - dJ_link_4*length_dot*phi_4_dot - length*w138*w379 - length*w148*w381 - length*w159*w383 - length*w171*w385 - length*w184*w387 + length_dot*x_tug_dot*w388*w73 - a_root*w39*(c_link_4*m_link_4 + w232 + w233 + w236 + w237 + w238 + w239 + w240)*w107 - dm_link_4*length_dot*phi_4_dot*w389 - length_dot*phi_1_dot*w390*w264 - length_dot*phi_2_dot*w390*w327 - length_dot*phi_3_dot*w390*w361 - length_dot*y_tug_dot*w388*w27 - (1/50)*length*length_dot*m_debris*phi_4_dot - (1/50)*length*length_dot*m_link_10*phi_4_dot - (1/50)*length*length_dot*m_link_5*phi_4_dot - (1/50)*length*length_dot*m_link_6*phi_4_dot - (1/50)*length*length_dot*m_link_7*phi_4_dot - (1/50)*length*length_dot*m_link_8*phi_4_dot - (1/50)*length*length_dot*m_link_9*phi_4_dot - (1/100)*dm_link_10*length_dot*phi_4_dot*w242 - (1/100)*dm_link_5*length_dot*phi_4_dot*w242 - (1/100)*dm_link_6*length_dot*phi_4_dot*w242 - (1/100)*dm_link_7*length_dot*phi_4_dot*w242 - (1/100)*dm_link_8*length_dot*phi_4_dot*w242 - (1/100)*dm_link_9*length_dot*phi_4_dot*w242 - a_root*length_dot*theta_tug_dot*w388*w118 - length*length_dot*phi_10_dot*w244*w391 - length*length_dot*phi_5_dot*w265*w392 - length*length_dot*phi_6_dot*w267*w393 - length*length_dot*phi_7_dot*w269*w394 - length*length_dot*phi_8_dot*w271*w395 - length*length_dot*phi_9_dot*w273*w396 - 2*c_link_4*dc_link_4*length_dot*m_link_4*phi_4_dot,
        d_joint_6*w397 + k_joint_6*w398 + (w399 + w277 + w280 + w281 + w282 + w283 + w284 + w285 + w288 + w289 + w290 + w291 + (1/10)*c_link_5*length*m_link_5*w36)*w187 + (w399 + w277 + w280 + w281 + w282 + w283 + w336 + w337 + w339 + w340 + w341 + w342 + (1/10)*c_link_5*length*m_link_5*w33)*w303 + (w399 + w277 + w280 + w281 + w282 + w283 + w370 + w371 + w372 + w373 + w374 + w375 + (1/10)*c_link_5*length*m_link_5*w29)*w354 + (w399 + w277 + w280 + w281 + w282 + w283 + w400 + w401 + (1/100)*m_link_6*w242*w25 + w402 + w403 + w404 + (1/10)*c_link_5*length*m_link_5*w25)*w387 - d_joint_5*w367 - k_joint_5*w368 + length*w130*w406 - dJ_link_5*length_dot*phi_5_dot - length*w138*w408 - length*w148*w410 - length*w159*w412 - length*w171*w414 + length_dot*x_tug_dot*w415*w76 - a_root*w39*(c_link_5*m_link_5 + w232 + w233 + w237 + w238 + w239 + w240)*w105 - dm_link_5*length_dot*phi_5_dot*w416 - length_dot*phi_1_dot*w417*w266 - length_dot*phi_2_dot*w417*w328 - length_dot*phi_3_dot*w417*w362 - length_dot*phi_4_dot*w417*w392 - length_dot*y_tug_dot*w415*w23 - (1/50)*length*length_dot*m_debris*phi_5_dot - (1/50)*length*length_dot*m_link_10*phi_5_dot - (1/50)*length*length_dot*m_link_6*phi_5_dot - (1/50)*length*length_dot*m_link_7*phi_5_dot - (1/50)*length*length_dot*m_link_8*phi_5_dot - (1/50)*length*length_dot*m_link_9*phi_5_dot - (1/100)*dm_link_10*length_dot*phi_5_dot*w242 - (1/100)*dm_link_6*length_dot*phi_5_dot*w242 - (1/100)*dm_link_7*length_dot*phi_5_dot*w242 - (1/100)*dm_link_8*length_dot*phi_5_dot*w242 - (1/100)*dm_link_9*length_dot*phi_5_dot*w242 - a_root*length_dot*theta_tug_dot*w415*w119 - length*length_dot*phi_10_dot*w244*w418 - length*length_dot*phi_6_dot*w267*w419 - length*length_dot*phi_7_dot*w269*w420 - length*length_dot*phi_8_dot*w271*w421 - length*length_dot*phi_9_dot*w273*w422 - 2*c_link_5*dc_link_5*length_dot*m_link_5*phi_5_dot,
        d_joint_7*w423 + k_joint_7*w424 + (w425 + w277 + w281 + w282 + w283 + w284 + w285 + w289 + w290 + w291 + (1/10)*c_link_6*length*m_link_6*w36)*w174 + (w425 + w277 + w281 + w282 + w283 + w336 + w337 + w340 + w341 + w342 + (1/10)*c_link_6*length*m_link_6*w33)*w301 + (w425 + w277 + w281 + w282 + w283 + w370 + w371 + w373 + w374 + w375 + (1/10)*c_link_6*length*m_link_6*w29)*w352 + (w425 + w277 + w281 + w282 + w283 + w400 + w401 + w402 + w403 + w404 + (1/10)*c_link_6*length*m_link_6*w25)*w385 + (w425 + w277 + w281 + w282 + w283 + w426 + w427 + (1/100)*m_link_7*w242*w21 + w428 + w429 + (1/10)*c_link_6*length*m_link_6*w21)*w414 - d_joint_6*w397 - k_joint_6*w398 + length*w130*w431 - dJ_link_6*length_dot*phi_6_dot - length*w138*w433 - length*w148*w435 - length*w159*w437 + length_dot*x_tug_dot*w438*w79 - a_root*w39*(c_link_6*m_link_6 + w232 + w233 + w238 + w239 + w240)*w103 - dm_link_6*length_dot*phi_6_dot*w439 - length_dot*phi_1_dot*w440*w268 - length_dot*phi_2_dot*w440*w329 - length_dot*phi_3_dot*w440*w363 - length_dot*phi_4_dot*w440*w393 - length_dot*phi_5_dot*w440*w419 - length_dot*y_tug_dot*w438*w19 - (1/50)*length*length_dot*m_debris*phi_6_dot - (1/50)*length*length_dot*m_link_10*phi_6_dot - (1/50)*length*length_dot*m_link_7*phi_6_dot - (1/50)*length*length_dot*m_link_8*phi_6_dot - (1/50)*length*length_dot*m_link_9*phi_6_dot - (1/100)*dm_link_10*length_dot*phi_6_dot*w242 - (1/100)*dm_link_7*length_dot*phi_6_dot*w242 - (1/100)*dm_link_8*length_dot*phi_6_dot*w242 - (1/100)*dm_link_9*length_dot*phi_6_dot*w242 - a_root*length_dot*theta_tug_dot*w438*w120 - length*length_dot*phi_10_dot*w244*w441 - length*length_dot*phi_7_dot*w269*w442 - length*length_dot*phi_8_dot*w271*w443 - length*length_dot*phi_9_dot*w273*w444 - 2*c_link_6*dc_link_6*length_dot*m_link_6*phi_6_dot,
        d_joint_8*w445 + k_joint_8*w446 + (w447 + w277 + w282 + w283 + w284 + w285 + w290 + w291 + (1/10)*c_link_7*length*m_link_7*w36)*w162 + (w447 + w277 + w282 + w283 + w336 + w337 + w341 + w342 + (1/10)*c_link_7*length*m_link_7*w33)*w299 + (w447 + w277 + w282 + w283 + w370 + w371 + w374 + w375 + (1/10)*c_link_7*length*m_link_7*w29)*w350 + (w447 + w277 + w282 + w283 + w400 + w401 + w403 + w404 + (1/10)*c_link_7*length*m_link_7*w25)*w383 + (w447 + w277 + w282 + w283 + w426 + w427 + w428 + w429 + (1/10)*c_link_7*length*m_link_7*w21)*w412 + (w447 + w277 + w282 + w283 + w448 + w449 + (1/100)*m_link_8*w242*w17 + w450 + (1/10)*c_link_7*length*m_link_7*w17)*w437 - d_joint_7*w423 - k_joint_7*w424 + length*w130*w452 - dJ_link_7*length_dot*phi_7_dot - length*w138*w454 - length*w148*w456 + length_dot*x_tug_dot*w457*w82 - a_root*w39*(c_link_7*m_link_7 + w232 + w233 + w239 + w240)*w101 - dm_link_7*length_dot*phi_7_dot*w458 - length_dot*phi_1_dot*w459*w270 - length_dot*phi_2_dot*w459*w330 - length_dot*phi_3_dot*w459*w364 - length_dot*phi_4_dot*w459*w394 - length_dot*phi_5_dot*w459*w420 - length_dot*phi_6_dot*w459*w442 - length_dot*y_tug_dot*w457*w15 - (1/50)*length*length_dot*m_debris*phi_7_dot - (1/50)*length*length_dot*m_link_10*phi_7_dot - (1/50)*length*length_dot*m_link_8*phi_7_dot - (1/50)*length*length_dot*m_link_9*phi_7_dot - (1/100)*dm_link_10*length_dot*phi_7_dot*w242 - (1/100)*dm_link_8*length_dot*phi_7_dot*w242 - (1/100)*dm_link_9*length_dot*phi_7_dot*w242 - a_root*length_dot*theta_tug_dot*w457*w121 - length*length_dot*phi_10_dot*w244*w460 - length*length_dot*phi_8_dot*w271*w461 - length*length_dot*phi_9_dot*w273*w462 - 2*c_link_7*dc_link_7*length_dot*m_link_7*phi_7_dot,
        d_joint_9*w463 + k_joint_9*w464 + (w465 + w277 + w283 + w284 + w285 + w291 + (1/10)*c_link_8*length*m_link_8*w36)*w151 + (w465 + w277 + w283 + w336 + w337 + w342 + (1/10)*c_link_8*length*m_link_8*w33)*w297 + (w465 + w277 + w283 + w370 + w371 + w375 + (1/10)*c_link_8*length*m_link_8*w29)*w348 + (w465 + w277 + w283 + w400 + w401 + w404 + (1/10)*c_link_8*length*m_link_8*w25)*w381 + (w465 + w277 + w283 + w426 + w427 + w429 + (1/10)*c_link_8*length*m_link_8*w21)*w410 + (w465 + w277 + w283 + w448 + w449 + w450 + (1/10)*c_link_8*length*m_link_8*w17)*w435 + (w465 + w277 + w283 + w466 + w467 + (1/100)*m_link_9*w242*w13 + (1/10)*c_link_8*length*m_link_8*w13)*w456 - d_joint_8*w445 - k_joint_8*w446 + length*w130*w469 - dJ_link_8*length_dot*phi_8_dot - length*w138*w471 + length_dot*x_tug_dot*w472*w85 - a_root*w39*(c_link_8*m_link_8 + w232 + w233 + w240)*w99 - dm_link_8*length_dot*phi_8_dot*w473 - length_dot*phi_1_dot*w474*w272 - length_dot*phi_2_dot*w474*w331 - length_dot*phi_3_dot*w474*w365 - length_dot*phi_4_dot*w474*w395 - length_dot*phi_5_dot*w474*w421 - length_dot*phi_6_dot*w474*w443 - length_dot*phi_7_dot*w474*w461 - length_dot*y_tug_dot*w472*w11 - (1/50)*length*length_dot*m_debris*phi_8_dot - (1/50)*length*length_dot*m_link_10*phi_8_dot - (1/50)*length*length_dot*m_link_9*phi_8_dot - (1/100)*dm_link_10*length_dot*phi_8_dot*w242 - (1/100)*dm_link_9*length_dot*phi_8_dot*w242 - a_root*length_dot*theta_tug_dot*w472*w122 - length*length_dot*phi_10_dot*w244*w475 - length*length_dot*phi_9_dot*w273*w476 - 2*c_link_8*dc_link_8*length_dot*m_link_8*phi_8_dot,
        d_joint_10*w477 + k_joint_10*w478 + (w479 + w277 + w284 + w285 + (1/10)*c_link_9*length*m_link_9*w36)*w141 + (w479 + w277 + w336 + w337 + (1/10)*c_link_9*length*m_link_9*w33)*w295 + (w479 + w277 + w370 + w371 + (1/10)*c_link_9*length*m_link_9*w29)*w346 + (w479 + w277 + w400 + w401 + (1/10)*c_link_9*length*m_link_9*w25)*w379 + (w479 + w277 + w426 + w427 + (1/10)*c_link_9*length*m_link_9*w21)*w408 + (w479 + w277 + w448 + w449 + (1/10)*c_link_9*length*m_link_9*w17)*w433 + (w479 + w277 + w466 + w467 + (1/10)*c_link_9*length*m_link_9*w13)*w454 + (w479 + w277 + w480 + (1/100)*m_link_10*w242*w9 + (1/10)*c_link_9*length*m_link_9*w9)*w471 - d_joint_9*w463 - k_joint_9*w464 + length*w130*w481 - dJ_link_9*length_dot*phi_9_dot + length_dot*x_tug_dot*w482*w88 - a_root*w39*(c_link_9*m_link_9 + w232 + w233)*w97 - dm_link_9*length_dot*phi_9_dot*w483 - length_dot*phi_1_dot*w484*w274 - length_dot*phi_2_dot*w484*w332 - length_dot*phi_3_dot*w484*w366 - length_dot*phi_4_dot*w484*w396 - length_dot*phi_5_dot*w484*w422 - length_dot*phi_6_dot*w484*w444 - length_dot*phi_7_dot*w484*w462 - length_dot*phi_8_dot*w484*w476 - length_dot*y_tug_dot*w482*w7 - (1/50)*length*length_dot*m_debris*phi_9_dot - (1/50)*length*length_dot*m_link_10*phi_9_dot - (1/100)*dm_link_10*length_dot*phi_9_dot*w242 - a_root*length_dot*theta_tug_dot*w482*w123 - length*length_dot*phi_10_dot*w244*w485 - 2*c_link_9*dc_link_9*length_dot*m_link_9*phi_9_dot,
        (w486 + w284 + (1/10)*c_link_10*length*m_link_10*w36 + (1/10)*d_throat*length*m_debris*w36)*w132 - d_joint_10*w477 - k_joint_10*w478 - (w486 + w336 + (1/10)*c_link_10*length*m_link_10*w33 + (1/10)*d_throat*length*m_debris*w33)*w293 - (w486 + w370 + (1/10)*c_link_10*length*m_link_10*w29 + (1/10)*d_throat*length*m_debris*w29)*w344 - (w486 + w400 + (1/10)*c_link_10*length*m_link_10*w25 + (1/10)*d_throat*length*m_debris*w25)*w377 - (w486 + w426 + (1/10)*c_link_10*length*m_link_10*w21 + (1/10)*d_throat*length*m_debris*w21)*w406 - (w486 + w448 + (1/10)*c_link_10*length*m_link_10*w17 + (1/10)*d_throat*length*m_debris*w17)*w431 - (w486 + w466 + (1/10)*c_link_10*length*m_link_10*w13 + (1/10)*d_throat*length*m_debris*w13)*w452 - (w486 + w480 + (1/10)*c_link_10*length*m_link_10*w9 + (1/10)*d_throat*length*m_debris*w9)*w469 - (w486 + (1/100)*m_debris*w242*w5 + (1/10)*c_link_10*length*m_link_10*w5 + (1/10)*d_throat*length*m_debris*w5)*w481 - dJ_link_10*length_dot*phi_10_dot - a_root*w39*(c_link_10*m_link_10 + d_throat*m_debris + w232)*w95 - dm_link_10*length_dot*phi_10_dot*w487 - length_dot*phi_1_dot*w488*w245 - length_dot*phi_2_dot*w488*w325 - length_dot*phi_3_dot*w488*w360 - length_dot*phi_4_dot*w488*w391 - length_dot*phi_5_dot*w488*w418 - length_dot*phi_6_dot*w488*w441 - length_dot*phi_7_dot*w488*w460 - length_dot*phi_8_dot*w488*w475 - length_dot*phi_9_dot*w488*w485 - (1/5)*d_throat*length_dot*m_debris*phi_10_dot - (1/50)*length*length_dot*m_debris*phi_10_dot + c_link_10*dm_link_10*length_dot*x_tug_dot*w44 - c_link_10*dm_link_10*length_dot*y_tug_dot*w3 - 2*c_link_10*dc_link_10*length_dot*m_link_10*phi_10_dot - a_root*c_link_10*dm_link_10*length_dot*theta_tug_dot*w114,
        (w489 + w126 + w127 + w128 + w129 + w490 + (1/10)*dc_link_10*length*m_link_10*w36)*w245 + (w489 + w126 + w127 + w128 + w129 + w219 + (1/10)*dc_link_10*length*m_link_10*w33)*w325 + (w489 + w126 + w127 + w128 + w129 + w205 + (1/10)*dc_link_10*length*m_link_10*w29)*w360 + (w489 + w126 + w127 + w128 + w129 + w191 + (1/10)*dc_link_10*length*m_link_10*w25)*w391 + (w489 + w126 + w127 + w128 + w129 + w178 + (1/10)*dc_link_10*length*m_link_10*w21)*w418 + (w489 + w126 + w127 + w128 + w129 + w166 + (1/10)*dc_link_10*length*m_link_10*w17)*w441 + (w489 + w126 + w127 + w128 + w129 + w155 + (1/10)*dc_link_10*length*m_link_10*w13)*w460 + (w489 + w126 + w127 + w128 + w129 + w145 + (1/10)*dc_link_10*length*m_link_10*w9)*w475 + (w489 + w126 + w127 + w128 + w129 + w136 + (1/10)*dc_link_10*length*m_link_10*w5)*w485 + (w491 + w492 + w134 + w135 + w490 + w136 + w493 + w137 + (1/10)*dc_link_9*length*m_link_9*w36)*w274 + (w491 + w492 + w134 + w135 + w219 + w136 + w220 + w137 + (1/10)*dc_link_9*length*m_link_9*w33)*w332 + (w491 + w492 + w134 + w135 + w205 + w136 + w206 + w137 + (1/10)*dc_link_9*length*m_link_9*w29)*w366 + (w491 + w492 + w134 + w135 + w191 + w136 + w192 + w137 + (1/10)*dc_link_9*length*m_link_9*w25)*w396 + (w491 + w492 + w134 + w135 + w178 + w136 + w179 + w137 + (1/10)*dc_link_9*length*m_link_9*w21)*w422 + (w491 + w492 + w134 + w135 + w166 + w136 + w167 + w137 + (1/10)*dc_link_9*length*m_link_9*w17)*w444 + (w491 + w492 + w134 + w135 + w155 + w136 + w156 + w137 + (1/10)*dc_link_9*length*m_link_9*w13)*w462 + (w491 + w492 + w134 + w135 + w145 + w136 + w146 + w137 + (1/10)*dc_link_9*length*m_link_9*w9)*w476 + (w491 + w494 + w495 + w143 + w144 + w490 + w145 + w493 + w146 + w496 + w147 + (1/10)*dc_link_8*length*m_link_8*w36)*w272 + (w491 + w494 + w495 + w143 + w144 + w219 + w145 + w220 + w146 + w227 + w147 + (1/10)*dc_link_8*length*m_link_8*w33)*w331 + (w491 + w494 + w495 + w143 + w144 + w205 + w145 + w206 + w146 + w212 + w147 + (1/10)*dc_link_8*length*m_link_8*w29)*w365 + (w491 + w494 + w495 + w143 + w144 + w191 + w145 + w192 + w146 + w197 + w147 + (1/10)*dc_link_8*length*m_link_8*w25)*w395 + (w491 + w494 + w495 + w143 + w144 + w178 + w145 + w179 + w146 + w183 + w147 + (1/10)*dc_link_8*length*m_link_8*w21)*w421 + (w491 + w494 + w495 + w143 + w144 + w166 + w145 + w167 + w146 + w170 + w147 + (1/10)*dc_link_8*length*m_link_8*w17)*w443 + (w491 + w494 + w495 + w143 + w144 + w155 + w145 + w156 + w146 + w158 + w147 + (1/10)*dc_link_8*length*m_link_8*w13)*w461 + (w491 + w497 + w494 + w498 + w153 + w154 + w490 + w155 + w493 + w156 + w499 + w157 + w496 + w158 + (1/10)*dc_link_7*length*m_link_7*w36)*w270 + (w491 + w497 + w494 + w498 + w153 + w154 + w219 + w155 + w220 + w156 + w226 + w157 + w227 + w158 + (1/10)*dc_link_7*length*m_link_7*w33)*w330 + (w491 + w497 + w494 + w498 + w153 + w154 + w205 + w155 + w206 + w156 + w211 + w157 + w212 + w158 + (1/10)*dc_link_7*length*m_link_7*w29)*w364 + (w491 + w497 + w494 + w498 + w153 + w154 + w191 + w155 + w192 + w156 + w196 + w157 + w197 + w158 + (1/10)*dc_link_7*length*m_link_7*w25)*w394 + (w491 + w497 + w494 + w498 + w153 + w154 + w178 + w155 + w179 + w156 + w182 + w157 + w183 + w158 + (1/10)*dc_link_7*length*m_link_7*w21)*w420 + (w491 + w497 + w494 + w498 + w153 + w154 + w166 + w155 + w167 + w156 + w169 + w157 + w170 + w158 + (1/10)*dc_link_7*length*m_link_7*w17)*w442 + (w491 + w500 + w497 + w494 + w501 + w164 + w165 + w490 + w166 + w493 + w167 + w502 + w168 + w499 + w169 + w496 + w170 + (1/10)*dc_link_6*length*m_link_6*w36)*w268 + (w491 + w500 + w497 + w494 + w501 + w164 + w165 + w219 + w166 + w220 + w167 + w225 + w168 + w226 + w169 + w227 + w170 + (1/10)*dc_link_6*length*m_link_6*w33)*w329 + (w491 + w500 + w497 + w494 + w501 + w164 + w165 + w205 + w166 + w206 + w167 + w210 + w168 + w211 + w169 + w212 + w170 + (1/10)*dc_link_6*length*m_link_6*w29)*w363 + (w491 + w500 + w497 + w494 + w501 + w164 + w165 + w191 + w166 + w192 + w167 + w195 + w168 + w196 + w169 + w197 + w170 + (1/10)*dc_link_6*length*m_link_6*w25)*w393 + (w491 + w500 + w497 + w494 + w501 + w164 + w165 + w178 + w166 + w179 + w167 + w181 + w168 + w182 + w169 + w183 + w170 + (1/10)*dc_link_6*length*m_link_6*w21)*w419 + (w491 + w503 + w500 + w497 + w494 + w504 + w176 + w177 + w490 + w178 + w493 + w179 + w505 + w180 + w502 + w181 + w499 + w182 + w496 + w183 + (1/10)*dc_link_5*length*m_link_5*w36)*w266 + (w491 + w503 + w500 + w497 + w494 + w504 + w176 + w177 + w219 + w178 + w220 + w179 + w224 + w180 + w225 + w181 + w226 + w182 + w227 + w183 + (1/10)*dc_link_5*length*m_link_5*w33)*w328 + (w491 + w503 + w500 + w497 + w494 + w504 + w176 + w177 + w205 + w178 + w206 + w179 + w209 + w180 + w210 + w181 + w211 + w182 + w212 + w183 + (1/10)*dc_link_5*length*m_link_5*w29)*w362 + (w491 + w503 + w500 + w497 + w494 + w504 + w176 + w177 + w191 + w178 + w192 + w179 + w194 + w180 + w195 + w181 + w196 + w182 + w197 + w183 + (1/10)*dc_link_5*length*m_link_5*w25)*w392 + (w491 + w506 + w503 + w500 + w497 + w494 + w507 + w189 + w190 + w490 + w191 + w493 + w192 + w508 + w193 + w505 + w194 + w502 + w195 + w499 + w196 + w496 + w197 + (1/10)*dc_link_4*length*m_link_4*w36)*w264 + (w491 + w506 + w503 + w500 + w497 + w494 + w507 + w189 + w190 + w219 + w191 + w220 + w192 + w223 + w193 + w224 + w194 + w225 + w195 + w226 + w196 + w227 + w197 + (1/10)*dc_link_4*length*m_link_4*w33)*w327 + (w491 + w506 + w503 + w500 + w497 + w494 + w507 + w189 + w190 + w205 + w191 + w206 + w192 + w208 + w193 + w209 + w194 + w210 + w195 + w211 + w196 + w212 + w197 + (1/10)*dc_link_4*length*m_link_4*w29)*w361 + (w491 + w509 + w506 + w503 + w500 + w497 + w494 + w510 + w203 + w204 + w490 + w205 + w493 + w206 + w511 + w207 + w508 + w208 + w505 + w209 + w502 + w210 + w499 + w211 + w496 + w212 + (1/10)*dc_link_3*length*m_link_3*w36)*w262 + (w491 + w509 + w506 + w503 + w500 + w497 + w494 + w510 + w203 + w204 + w219 + w205 + w220 + w206 + w222 + w207 + w223 + w208 + w224 + w209 + w225 + w210 + w226 + w211 + w227 + w212 + (1/10)*dc_link_3*length*m_link_3*w33)*w326 + (w491 + w512 + w509 + w506 + w503 + w500 + w497 + w494 - (1/5)*dc_link_2*dm_link_2*w1 + w217 + w218 + w490 + w219 + w493 + w220 + w513 + w221 + w511 + w222 + w508 + w223 + w505 + w224 + w502 + w225 + w499 + w226 + w496 + w227 + (1/10)*dc_link_2*length*m_link_2*w36)*w260 + (1/2)*dJ_link_1*w36 + (1/2)*dJ_link_10*w0 + (1/2)*dJ_link_2*w33 + (1/2)*dJ_link_3*w29 + (1/2)*dJ_link_4*w25 + (1/2)*dJ_link_5*w21 + (1/2)*dJ_link_6*w17 + (1/2)*dJ_link_7*w13 + (1/2)*dJ_link_8*w9 + (1/2)*dJ_link_9*w5 + (1/2)*dm_link_1*(w514 + w515 + w516 + w241*w36 + w517*w1 + (2*c_link_1*phi_1_dot*y_tug_dot + 2*dc_link_1*length_dot*x_tug_dot)*w38 - (-2*dc_link_1*length_dot*y_tug_dot + 2*c_link_1*phi_1_dot*x_tug_dot)*w64 + w518 + w519 + 2*a_root*c_link_1*phi_1_dot*theta_tug_dot*w115 + 2*a_root*dc_link_1*length_dot*theta_tug_dot*w112) + (1/2)*dm_link_10*(w514 + w515 + (9/100)*w1 + w516 + w487*w0 + w520*w1 + w522 + w523 + w524 + w525 + w526 + w527 + w528 + (w521 + (1/50)*phi_1_dot*phi_9_dot*w242)*w274 + w529 + w530 + w531 + w532 + w533 + w534 + (w521 + (1/50)*phi_2_dot*phi_9_dot*w242)*w332 + w535 + w536 + w537 + w538 + w539 + (w521 + (1/50)*phi_3_dot*phi_9_dot*w242)*w366 + w540 + w541 + w542 + w543 + (w521 + (1/50)*phi_4_dot*phi_9_dot*w242)*w396 + w544 + w545 + w546 + (w521 + (1/50)*phi_5_dot*phi_9_dot*w242)*w422 + w547 + w548 + (w521 + (1/50)*phi_6_dot*phi_9_dot*w242)*w444 + w549 + (w521 + (1/50)*phi_7_dot*phi_9_dot*w242)*w462 + (w521 + (1/50)*phi_8_dot*phi_9_dot*w242)*w476 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_1_dot)*w245 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_2_dot)*w325 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_3_dot)*w360 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_4_dot)*w391 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_5_dot)*w418 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_6_dot)*w441 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_7_dot)*w460 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_8_dot)*w475 + (w550 + (1/5)*c_link_10*length*phi_10_dot*phi_9_dot)*w485 + w552 + w553 + w554 + w555 + w556 + w557 + w558 + w559 + (w551 + (1/5)*length*phi_9_dot*y_tug_dot)*w7 + (2*c_link_10*phi_10_dot*y_tug_dot + 2*dc_link_10*length_dot*x_tug_dot)*w3 + w561 + w563 + w565 + w567 + w569 + w571 + w573 + (w560 + w574)*w141 + w576 + w577 + w578 + w579 + w580 + w581 + (w575 + w574)*w295 + w583 + w584 + w585 + w586 + w587 + (w582 + w574)*w346 + w589 + w590 + w591 + w592 + (w588 + w574)*w379 + w594 + w595 + w596 + (w593 + w574)*w408 + w598 + w599 + (w597 + w574)*w433 + w601 + (w600 + w574)*w454 + (-(1/50)*length*length_dot*phi_8_dot + w574)*w471 + (w602 - (1/5)*dc_link_10*length*length_dot*phi_1_dot)*w132 + w604 + w605 + w606 + w607 + w608 + w609 + w610 + w611 - (w603 + (1/5)*length*phi_9_dot*x_tug_dot)*w88 - (-2*dc_link_10*length_dot*y_tug_dot + 2*c_link_10*phi_10_dot*x_tug_dot)*w44 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_2_dot)*w293 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_3_dot)*w344 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_4_dot)*w377 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_5_dot)*w406 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_6_dot)*w431 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_7_dot)*w452 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_8_dot)*w469 - (w602 - (1/5)*dc_link_10*length*length_dot*phi_9_dot)*w481 + w612 + w613 + w614 + w615 + w616 + w617 + w618 + w619 + (1/100)*w242*w5 + w518 + w519 + w620 + w621 + w622 + w623 + w624 + w625 + w626 + w627 + (1/5)*a_root*length_dot*theta_tug_dot*w97 + 2*a_root*c_link_10*phi_10_dot*theta_tug_dot*w114 + 2*a_root*dc_link_10*length_dot*theta_tug_dot*w95 + w628 + w629 + w630 + w631 + w632 + w633 + w634 + w635 + (1/5)*a_root*length*phi_9_dot*theta_tug_dot*w123) + (1/2)*dm_link_2*(w514 + w515 + (1/100)*w1 + w516 + w309*w33 + w636*w1 + ((1/5)*dc_link_2*w1 + (1/5)*c_link_2*length*phi_1_dot*phi_2_dot)*w260 + w552 + (2*c_link_2*phi_2_dot*y_tug_dot + 2*dc_link_2*length_dot*x_tug_dot)*w35 + ((1/5)*c_link_2*length_dot*phi_2_dot - (1/5)*dc_link_2*length*length_dot*phi_1_dot)*w230 + w604 - (-2*dc_link_2*length_dot*y_tug_dot + 2*c_link_2*phi_2_dot*x_tug_dot)*w67 + w612 + w518 + w519 + w620 + 2*a_root*c_link_2*phi_2_dot*theta_tug_dot*w116 + 2*a_root*dc_link_2*length_dot*theta_tug_dot*w111 + w628) + (1/2)*dm_link_3*(w514 + w515 + w521 + w516 + w358*w29 + w637*w1 + w522 + (w638 + (1/5)*c_link_3*length*phi_1_dot*phi_3_dot)*w262 + (w638 + (1/5)*c_link_3*length*phi_2_dot*phi_3_dot)*w326 + w552 + w553 + (2*c_link_3*phi_3_dot*y_tug_dot + 2*dc_link_3*length_dot*x_tug_dot)*w31 + w561 + (w639 - (1/5)*dc_link_3*length*length_dot*phi_1_dot)*w216 + (w639 - (1/5)*dc_link_3*length*length_dot*phi_2_dot)*w307 + w604 + w605 - (-2*dc_link_3*length_dot*y_tug_dot + 2*c_link_3*phi_3_dot*x_tug_dot)*w70 + w612 + w613 + w518 + w519 + w620 + w621 + 2*a_root*c_link_3*phi_3_dot*theta_tug_dot*w117 + 2*a_root*dc_link_3*length_dot*theta_tug_dot*w109 + w628 + w629) + (1/2)*dm_link_4*(w514 + w515 + (3/100)*w1 + w516 + w389*w25 + w640*w1 + w522 + w523 + w529 + (w641 + (1/5)*c_link_4*length*phi_1_dot*phi_4_dot)*w264 + (w641 + (1/5)*c_link_4*length*phi_2_dot*phi_4_dot)*w327 + (w641 + (1/5)*c_link_4*length*phi_3_dot*phi_4_dot)*w361 + w552 + w553 + w554 + (2*c_link_4*phi_4_dot*y_tug_dot + 2*dc_link_4*length_dot*x_tug_dot)*w27 + w561 + w563 + w576 + (w642 - (1/5)*dc_link_4*length*length_dot*phi_1_dot)*w201 + (w642 - (1/5)*dc_link_4*length*length_dot*phi_2_dot)*w305 + (w642 - (1/5)*dc_link_4*length*length_dot*phi_3_dot)*w356 + w604 + w605 + w606 - (-2*dc_link_4*length_dot*y_tug_dot + 2*c_link_4*phi_4_dot*x_tug_dot)*w73 + w612 + w613 + w614 + w518 + w519 + w620 + w621 + w622 + 2*a_root*c_link_4*phi_4_dot*theta_tug_dot*w118 + 2*a_root*dc_link_4*length_dot*theta_tug_dot*w107 + w628 + w629 + w630) + (1/2)*dm_link_5*(w514 + w515 + (1/25)*w1 + w516 + w416*w21 + w643*w1 + w522 + w523 + w524 + w529 + w530 + w535 + (w644 + (1/5)*c_link_5*length*phi_1_dot*phi_5_dot)*w266 + (w644 + (1/5)*c_link_5*length*phi_2_dot*phi_5_dot)*w328 + (w644 + (1/5)*c_link_5*length*phi_3_dot*phi_5_dot)*w362 + (w644 + (1/5)*c_link_5*length*phi_4_dot*phi_5_dot)*w392 + w552 + w553 + w554 + w555 + (2*c_link_5*phi_5_dot*y_tug_dot + 2*dc_link_5*length_dot*x_tug_dot)*w23 + w561 + w563 + w565 + w576 + w577 + w583 + (w645 - (1/5)*dc_link_5*length*length_dot*phi_1_dot)*w187 + (w645 - (1/5)*dc_link_5*length*length_dot*phi_2_dot)*w303 + (w645 - (1/5)*dc_link_5*length*length_dot*phi_3_dot)*w354 + (w645 - (1/5)*dc_link_5*length*length_dot*phi_4_dot)*w387 + w604 + w605 + w606 + w607 - (-2*dc_link_5*length_dot*y_tug_dot + 2*c_link_5*phi_5_dot*x_tug_dot)*w76 + w612 + w613 + w614 + w615 + w518 + w519 + w620 + w621 + w622 + w623 + 2*a_root*c_link_5*phi_5_dot*theta_tug_dot*w119 + 2*a_root*dc_link_5*length_dot*theta_tug_dot*w105 + w628 + w629 + w630 + w631) + (1/2)*dm_link_6*(w514 + w515 + (1/20)*w1 + w516 + w439*w17 + w646*w1 + w522 + w523 + w524 + w525 + w529 + w530 + w531 + w535 + w536 + w540 + (w647 + (1/5)*c_link_6*length*phi_1_dot*phi_6_dot)*w268 + (w647 + (1/5)*c_link_6*length*phi_2_dot*phi_6_dot)*w329 + (w647 + (1/5)*c_link_6*length*phi_3_dot*phi_6_dot)*w363 + (w647 + (1/5)*c_link_6*length*phi_4_dot*phi_6_dot)*w393 + (w647 + (1/5)*c_link_6*length*phi_5_dot*phi_6_dot)*w419 + w552 + w553 + w554 + w555 + w556 + (2*c_link_6*phi_6_dot*y_tug_dot + 2*dc_link_6*length_dot*x_tug_dot)*w19 + w561 + w563 + w565 + w567 + w576 + w577 + w578 + w583 + w584 + w589 + (w648 - (1/5)*dc_link_6*length*length_dot*phi_1_dot)*w174 + (w648 - (1/5)*dc_link_6*length*length_dot*phi_2_dot)*w301 + (w648 - (1/5)*dc_link_6*length*length_dot*phi_3_dot)*w352 + (w648 - (1/5)*dc_link_6*length*length_dot*phi_4_dot)*w385 + (w648 - (1/5)*dc_link_6*length*length_dot*phi_5_dot)*w414 + w604 + w605 + w606 + w607 + w608 - (-2*dc_link_6*length_dot*y_tug_dot + 2*c_link_6*phi_6_dot*x_tug_dot)*w79 + w612 + w613 + w614 + w615 + w616 + w518 + w519 + w620 + w621 + w622 + w623 + w624 + 2*a_root*c_link_6*phi_6_dot*theta_tug_dot*w120 + 2*a_root*dc_link_6*length_dot*theta_tug_dot*w103 + w628 + w629 + w630 + w631 + w632) + (1/2)*dm_link_7*(w514 + w515 + (3/50)*w1 + w516 + w458*w13 + w649*w1 + w522 + w523 + w524 + w525 + w526 + w529 + w530 + w531 + w532 + w535 + w536 + w537 + w540 + w541 + w544 + (w650 + (1/5)*c_link_7*length*phi_1_dot*phi_7_dot)*w270 + (w650 + (1/5)*c_link_7*length*phi_2_dot*phi_7_dot)*w330 + (w650 + (1/5)*c_link_7*length*phi_3_dot*phi_7_dot)*w364 + (w650 + (1/5)*c_link_7*length*phi_4_dot*phi_7_dot)*w394 + (w650 + (1/5)*c_link_7*length*phi_5_dot*phi_7_dot)*w420 + (w650 + (1/5)*c_link_7*length*phi_6_dot*phi_7_dot)*w442 + w552 + w553 + w554 + w555 + w556 + w557 + (2*c_link_7*phi_7_dot*y_tug_dot + 2*dc_link_7*length_dot*x_tug_dot)*w15 + w561 + w563 + w565 + w567 + w569 + w576 + w577 + w578 + w579 + w583 + w584 + w585 + w589 + w590 + w594 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_1_dot)*w162 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_2_dot)*w299 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_3_dot)*w350 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_4_dot)*w383 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_5_dot)*w412 + (w651 - (1/5)*dc_link_7*length*length_dot*phi_6_dot)*w437 + w604 + w605 + w606 + w607 + w608 + w609 - (-2*dc_link_7*length_dot*y_tug_dot + 2*c_link_7*phi_7_dot*x_tug_dot)*w82 + w612 + w613 + w614 + w615 + w616 + w617 + w518 + w519 + w620 + w621 + w622 + w623 + w624 + w625 + 2*a_root*c_link_7*phi_7_dot*theta_tug_dot*w121 + 2*a_root*dc_link_7*length_dot*theta_tug_dot*w101 + w628 + w629 + w630 + w631 + w632 + w633) + (1/2)*dm_link_8*(w514 + w515 + (7/100)*w1 + w516 + w473*w9 + w652*w1 + w522 + w523 + w524 + w525 + w526 + w527 + w529 + w530 + w531 + w532 + w533 + w535 + w536 + w537 + w538 + w540 + w541 + w542 + w544 + w545 + w547 + (w653 + (1/5)*c_link_8*length*phi_1_dot*phi_8_dot)*w272 + (w653 + (1/5)*c_link_8*length*phi_2_dot*phi_8_dot)*w331 + (w653 + (1/5)*c_link_8*length*phi_3_dot*phi_8_dot)*w365 + (w653 + (1/5)*c_link_8*length*phi_4_dot*phi_8_dot)*w395 + (w653 + (1/5)*c_link_8*length*phi_5_dot*phi_8_dot)*w421 + (w653 + (1/5)*c_link_8*length*phi_6_dot*phi_8_dot)*w443 + (w653 + (1/5)*c_link_8*length*phi_7_dot*phi_8_dot)*w461 + w552 + w553 + w554 + w555 + w556 + w557 + w558 + (2*c_link_8*phi_8_dot*y_tug_dot + 2*dc_link_8*length_dot*x_tug_dot)*w11 + w561 + w563 + w565 + w567 + w569 + w571 + w576 + w577 + w578 + w579 + w580 + w583 + w584 + w585 + w586 + w589 + w590 + w591 + w594 + w595 + w598 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_1_dot)*w151 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_2_dot)*w297 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_3_dot)*w348 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_4_dot)*w381 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_5_dot)*w410 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_6_dot)*w435 + (w654 - (1/5)*dc_link_8*length*length_dot*phi_7_dot)*w456 + w604 + w605 + w606 + w607 + w608 + w609 + w610 - (-2*dc_link_8*length_dot*y_tug_dot + 2*c_link_8*phi_8_dot*x_tug_dot)*w85 + w612 + w613 + w614 + w615 + w616 + w617 + w618 + w518 + w519 + w620 + w621 + w622 + w623 + w624 + w625 + w626 + 2*a_root*c_link_8*phi_8_dot*theta_tug_dot*w122 + 2*a_root*dc_link_8*length_dot*theta_tug_dot*w99 + w628 + w629 + w630 + w631 + w632 + w633 + w634) + (1/2)*dm_link_9*(w514 + w515 + (2/25)*w1 + w516 + w483*w5 + w655*w1 + w522 + w523 + w524 + w525 + w526 + w527 + w528 + w529 + w530 + w531 + w532 + w533 + w534 + w535 + w536 + w537 + w538 + w539 + w540 + w541 + w542 + w543 + w544 + w545 + w546 + w547 + w548 + w549 + (w656 + (1/5)*c_link_9*length*phi_1_dot*phi_9_dot)*w274 + (w656 + (1/5)*c_link_9*length*phi_2_dot*phi_9_dot)*w332 + (w656 + (1/5)*c_link_9*length*phi_3_dot*phi_9_dot)*w366 + (w656 + (1/5)*c_link_9*length*phi_4_dot*phi_9_dot)*w396 + (w656 + (1/5)*c_link_9*length*phi_5_dot*phi_9_dot)*w422 + (w656 + (1/5)*c_link_9*length*phi_6_dot*phi_9_dot)*w444 + (w656 + (1/5)*c_link_9*length*phi_7_dot*phi_9_dot)*w462 + (w656 + (1/5)*c_link_9*length*phi_8_dot*phi_9_dot)*w476 + w552 + w553 + w554 + w555 + w556 + w557 + w558 + w559 + (2*c_link_9*phi_9_dot*y_tug_dot + 2*dc_link_9*length_dot*x_tug_dot)*w7 + w561 + w563 + w565 + w567 + w569 + w571 + w573 + w576 + w577 + w578 + w579 + w580 + w581 + w583 + w584 + w585 + w586 + w587 + w589 + w590 + w591 + w592 + w594 + w595 + w596 + w598 + w599 + w601 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_1_dot)*w141 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_2_dot)*w295 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_3_dot)*w346 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_4_dot)*w379 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_5_dot)*w408 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_6_dot)*w433 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_7_dot)*w454 + (w657 - (1/5)*dc_link_9*length*length_dot*phi_8_dot)*w471 + w604 + w605 + w606 + w607 + w608 + w609 + w610 + w611 - (-2*dc_link_9*length_dot*y_tug_dot + 2*c_link_9*phi_9_dot*x_tug_dot)*w88 + w612 + w613 + w614 + w615 + w616 + w617 + w618 + w619 + w518 + w519 + w620 + w621 + w622 + w623 + w624 + w625 + w626 + w627 + 2*a_root*c_link_9*phi_9_dot*theta_tug_dot*w123 + 2*a_root*dc_link_9*length_dot*theta_tug_dot*w97 + w628 + w629 + w630 + w631 + w632 + w633 + w634 + w635) + (1/2)*dm_stowed*(w514 + w515 + w516 + w518 + w519) - (9/100)*dm_link_10*w1 - (7/100)*dm_link_8*w1 - (3/50)*dm_link_7*w1 - (3/100)*dm_link_4*w1 - (2/25)*dm_link_9*w1 - (1/2)*dk_joint_1*(w93**2) - (1/2)*dk_joint_10*(w478**2) - (1/2)*dk_joint_2*(w125**2) - (1/2)*dk_joint_3*(w276**2) - (1/2)*dk_joint_4*(w334**2) - (1/2)*dk_joint_5*(w368**2) - (1/2)*dk_joint_6*(w398**2) - (1/2)*dk_joint_7*(w424**2) - (1/2)*dk_joint_8*(w446**2) - (1/2)*dk_joint_9*(w464**2) - (1/20)*dm_link_6*w1 - (1/25)*dm_link_5*w1 + w512 - (1/100)*dm_link_2*w1 + length_dot*(w658 + w659 - (1/5)*dc_link_10*m_link_10*phi_2_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_2_dot)*w293 + length_dot*(w662 + w659 - (1/5)*dc_link_10*m_link_10*phi_3_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_3_dot)*w344 + length_dot*(w663 + w659 - (1/5)*dc_link_10*m_link_10*phi_4_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_4_dot)*w377 + length_dot*(w664 + w659 - (1/5)*dc_link_10*m_link_10*phi_5_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_5_dot)*w406 + length_dot*(w665 + w659 - (1/5)*dc_link_10*m_link_10*phi_6_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_6_dot)*w431 + length_dot*(w666 + w659 - (1/5)*dc_link_10*m_link_10*phi_7_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_7_dot)*w452 + length_dot*(w667 + w659 - (1/5)*dc_link_10*m_link_10*phi_8_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_8_dot)*w469 + length_dot*(-(1/50)*m_debris*phi_9_dot + w659 - (1/5)*dc_link_10*m_link_10*phi_9_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_9_dot)*w481 - dm_link_1*w517*w1 - dm_link_10*w520*w1 - dm_link_2*w636*w1 - dm_link_3*w637*w1 - dm_link_4*w640*w1 - dm_link_5*w643*w1 - dm_link_6*w646*w1 - dm_link_7*w649*w1 - dm_link_8*w652*w1 - dm_link_9*w655*w1 - length_dot*(w668 + w659 - (1/5)*dc_link_10*m_link_10*phi_1_dot + w660 + w661 - (1/10)*dc_link_10*dm_link_10*length*phi_1_dot)*w132 - length_dot*(w668 + w669 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_1_dot + w672 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_1_dot)*w141 - length_dot*(w658 + w676 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_2_dot + w677 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_2_dot)*w295 - length_dot*(w662 + w678 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_3_dot + w679 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_3_dot)*w346 - length_dot*(w663 + w680 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_4_dot + w681 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_4_dot)*w379 - length_dot*(w664 + w682 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_5_dot + w683 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_5_dot)*w408 - length_dot*(w665 + w684 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_6_dot + w685 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_6_dot)*w433 - length_dot*(w666 + w686 + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_7_dot + w687 + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_7_dot)*w454 - length_dot*(w667 - (1/50)*m_link_10*phi_8_dot + w670 + w671 - (1/5)*dc_link_9*m_link_9*phi_8_dot - (1/100)*dm_link_10*length*phi_8_dot + w673 + w674 + w675 - (1/10)*dc_link_9*dm_link_9*length*phi_8_dot)*w471 - length_dot*(w668 + w669 + w688 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_1_dot + w672 + w692 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_1_dot)*w151 - length_dot*(w658 + w676 + w697 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_2_dot + w677 + w698 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_2_dot)*w297 - length_dot*(w662 + w678 + w699 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_3_dot + w679 + w700 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_3_dot)*w348 - length_dot*(w663 + w680 + w701 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_4_dot + w681 + w702 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_4_dot)*w381 - length_dot*(w664 + w682 + w703 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_5_dot + w683 + w704 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_5_dot)*w410 - length_dot*(w665 + w684 + w705 + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_6_dot + w685 + w706 + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_6_dot)*w435 - length_dot*(w666 + w686 - (1/50)*m_link_9*phi_7_dot + w689 + w690 + w691 - (1/5)*dc_link_8*m_link_8*phi_7_dot + w687 - (1/100)*dm_link_9*length*phi_7_dot + w693 + w694 + w695 + w696 - (1/10)*dc_link_8*dm_link_8*length*phi_7_dot)*w456 - length_dot*(w668 + w669 + w707 + w688 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_1_dot + w672 + w712 + w692 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_1_dot)*w162 - length_dot*(w658 + w676 + w718 + w697 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_2_dot + w677 + w719 + w698 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_2_dot)*w299 - length_dot*(w662 + w678 + w720 + w699 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_3_dot + w679 + w721 + w700 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_3_dot)*w350 - length_dot*(w663 + w680 + w722 + w701 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_4_dot + w681 + w723 + w702 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_4_dot)*w383 - length_dot*(w664 + w682 + w724 + w703 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_5_dot + w683 + w725 + w704 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_5_dot)*w412 - length_dot*(w665 + w684 - (1/50)*m_link_8*phi_6_dot + w705 + w708 + w709 + w710 + w711 - (1/5)*dc_link_7*m_link_7*phi_6_dot + w685 - (1/100)*dm_link_8*length*phi_6_dot + w706 + w713 + w714 + w715 + w716 + w717 - (1/10)*dc_link_7*dm_link_7*length*phi_6_dot)*w437 - length_dot*(w668 + w669 + w726 + w707 + w688 + w727 + w728 + w729 + w730 + w731 - (1/5)*dc_link_6*m_link_6*phi_1_dot + w672 + w732 + w712 + w692 + w733 + w734 + w735 + w736 + w737 + w738 - (1/10)*dc_link_6*dm_link_6*length*phi_1_dot)*w174 - length_dot*(w658 + w676 + w739 + w718 + w697 + w727 + w728 + w729 + w730 + w731 - (1/5)*dc_link_6*m_link_6*phi_2_dot + w677 + w740 + w719 + w698 + w733 + w734 + w735 + w736 + w737 + w738 - (1/10)*dc_link_6*dm_link_6*length*phi_2_dot)*w301 - length_dot*(w662 + w678 + w741 + w720 + w699 + w727 + w728 + w729 + w730 + w731 - (1/5)*dc_link_6*m_link_6*phi_3_dot + w679 + w742 + w721 + w700 + w733 + w734 + w735 + w736 + w737 + w738 - (1/10)*dc_link_6*dm_link_6*length*phi_3_dot)*w352 - length_dot*(w663 + w680 + w743 + w722 + w701 + w727 + w728 + w729 + w730 + w731 - (1/5)*dc_link_6*m_link_6*phi_4_dot + w681 + w744 + w723 + w702 + w733 + w734 + w735 + w736 + w737 + w738 - (1/10)*dc_link_6*dm_link_6*length*phi_4_dot)*w385 - length_dot*(w664 + w682 - (1/50)*m_link_7*phi_5_dot + w724 + w703 + w727 + w728 + w729 + w730 + w731 - (1/5)*dc_link_6*m_link_6*phi_5_dot + w683 - (1/100)*dm_link_7*length*phi_5_dot + w725 + w704 + w733 + w734 + w735 + w736 + w737 + w738 - (1/10)*dc_link_6*dm_link_6*length*phi_5_dot)*w414 - length_dot*(w668 + w669 + w745 + w726 + w707 + w688 + w746 + w747 + w748 + w749 + w750 + w751 - (1/5)*dc_link_5*m_link_5*phi_1_dot + w672 + w752 + w732 + w712 + w692 + w753 + w754 + w755 + w756 + w757 + w758 + w759 - (1/10)*dc_link_5*dm_link_5*length*phi_1_dot)*w187 - length_dot*(w658 + w676 + w760 + w739 + w718 + w697 + w746 + w747 + w748 + w749 + w750 + w751 - (1/5)*dc_link_5*m_link_5*phi_2_dot + w677 + w761 + w740 + w719 + w698 + w753 + w754 + w755 + w756 + w757 + w758 + w759 - (1/10)*dc_link_5*dm_link_5*length*phi_2_dot)*w303 - length_dot*(w662 + w678 + w762 + w741 + w720 + w699 + w746 + w747 + w748 + w749 + w750 + w751 - (1/5)*dc_link_5*m_link_5*phi_3_dot + w679 + w763 + w742 + w721 + w700 + w753 + w754 + w755 + w756 + w757 + w758 + w759 - (1/10)*dc_link_5*dm_link_5*length*phi_3_dot)*w354 - length_dot*(w663 + w680 - (1/50)*m_link_6*phi_4_dot + w743 + w722 + w701 + w746 + w747 + w748 + w749 + w750 + w751 - (1/5)*dc_link_5*m_link_5*phi_4_dot + w681 - (1/100)*dm_link_6*length*phi_4_dot + w744 + w723 + w702 + w753 + w754 + w755 + w756 + w757 + w758 + w759 - (1/10)*dc_link_5*dm_link_5*length*phi_4_dot)*w387 - length_dot*(w668 + w669 + w764 + w745 + w726 + w707 + w688 + w765 + w766 + w767 + w768 + w769 + w770 + w771 - (1/5)*dc_link_4*m_link_4*phi_1_dot + w672 + w772 + w752 + w732 + w712 + w692 + w773 + w774 + w775 + w776 + w777 + w778 + w779 + w780 - (1/10)*dc_link_4*dm_link_4*length*phi_1_dot)*w201 - length_dot*(w658 + w676 + w781 + w760 + w739 + w718 + w697 + w765 + w766 + w767 + w768 + w769 + w770 + w771 - (1/5)*dc_link_4*m_link_4*phi_2_dot + w677 + w782 + w761 + w740 + w719 + w698 + w773 + w774 + w775 + w776 + w777 + w778 + w779 + w780 - (1/10)*dc_link_4*dm_link_4*length*phi_2_dot)*w305 - length_dot*(w662 + w678 - (1/50)*m_link_5*phi_3_dot + w762 + w741 + w720 + w699 + w765 + w766 + w767 + w768 + w769 + w770 + w771 - (1/5)*dc_link_4*m_link_4*phi_3_dot + w679 - (1/100)*dm_link_5*length*phi_3_dot + w763 + w742 + w721 + w700 + w773 + w774 + w775 + w776 + w777 + w778 + w779 + w780 - (1/10)*dc_link_4*dm_link_4*length*phi_3_dot)*w356 - length_dot*(w668 + w669 + w783 + w764 + w745 + w726 + w707 + w688 + w784 + w785 + w786 + w787 + w788 + w789 + w790 + w791 - (1/5)*dc_link_3*m_link_3*phi_1_dot + w672 + w792 + w772 + w752 + w732 + w712 + w692 + w793 + w794 + w795 + w796 + w797 + w798 + w799 + w800 + w801 - (1/10)*dc_link_3*dm_link_3*length*phi_1_dot)*w216 - length_dot*(w658 + w676 - (1/50)*m_link_4*phi_2_dot + w781 + w760 + w739 + w718 + w697 + w784 + w785 + w786 + w787 + w788 + w789 + w790 + w791 - (1/5)*dc_link_3*m_link_3*phi_2_dot + w677 - (1/100)*dm_link_4*length*phi_2_dot + w782 + w761 + w740 + w719 + w698 + w793 + w794 + w795 + w796 + w797 + w798 + w799 + w800 + w801 - (1/10)*dc_link_3*dm_link_3*length*phi_2_dot)*w307 - length_dot*(w668 + w669 - (1/50)*m_link_3*phi_1_dot + w783 + w764 + w745 + w726 + w707 + w688 + (1/50)*m_debris*phi_2_dot + (1/50)*m_link_10*phi_2_dot + (1/50)*m_link_3*phi_2_dot + (1/50)*m_link_4*phi_2_dot + (1/50)*m_link_5*phi_2_dot + (1/50)*m_link_6*phi_2_dot + (1/50)*m_link_7*phi_2_dot + (1/50)*m_link_8*phi_2_dot + (1/50)*m_link_9*phi_2_dot - (1/5)*dc_link_2*m_link_2*phi_1_dot + w672 - (1/100)*dm_link_3*length*phi_1_dot + w792 + w772 + w752 + w732 + w712 + w692 + (1/5)*dc_link_2*m_link_2*phi_2_dot + (1/10)*c_link_2*dm_link_2*phi_2_dot + (1/100)*dm_link_10*length*phi_2_dot + (1/100)*dm_link_3*length*phi_2_dot + (1/100)*dm_link_4*length*phi_2_dot + (1/100)*dm_link_5*length*phi_2_dot + (1/100)*dm_link_6*length*phi_2_dot + (1/100)*dm_link_7*length*phi_2_dot + (1/100)*dm_link_8*length*phi_2_dot + (1/100)*dm_link_9*length*phi_2_dot - (1/10)*dc_link_2*dm_link_2*length*phi_1_dot)*w230 + w128 + w129 + w490 + w219 + w205 + w191 + w178 + w166 + w155 + w145 + w136 + w493 + w220 + w206 + w192 + w179 + w167 + w156 + w146 + w137 + (1/100)*length*m_link_2*w36 + w513 + w221 + w511 + w222 + w207 + w508 + w223 + w208 + w193 + w505 + w224 + w209 + w194 + w180 + w502 + w225 + w210 + w195 + w181 + w168 + w499 + w226 + w211 + w196 + w182 + w169 + w157 + w496 + w227 + w212 + w197 + w183 + w170 + w158 + w147 + a_root*w39*(w802 + dc_link_10*m_link_10)*w114 + a_root*w39*(w802 + w803 + dc_link_9*m_link_9)*w123 + a_root*w39*(w802 + w803 + w804 + dc_link_8*m_link_8)*w122 + a_root*w39*(w802 + w803 + w805 + w804 + dc_link_7*m_link_7)*w121 + a_root*w39*(w802 + w803 + w806 + w805 + w804 + dc_link_6*m_link_6)*w120 + a_root*w39*(w802 + w803 + w807 + w806 + w805 + w804 + dc_link_5*m_link_5)*w119 + a_root*w39*(w802 + w803 + w808 + w807 + w806 + w805 + w804 + dc_link_4*m_link_4)*w118 + a_root*w39*(w802 + w803 + w809 + w808 + w807 + w806 + w805 + w804 + dc_link_3*m_link_3)*w117 + a_root*w39*(w802 + w803 + w810 + w809 + w808 + w807 + w806 + w805 + w804 + dc_link_2*m_link_2)*w116 + a_root*w39*(w802 + w803 + (1/10)*m_link_2 + w810 + w809 + w808 + w807 + w806 + w805 + w804 + dc_link_1*m_link_1)*w115 + c_link_1*dc_link_1*m_link_1*w36 + c_link_10*dc_link_10*m_link_10*w0 + c_link_2*dc_link_2*m_link_2*w33 + c_link_3*dc_link_3*m_link_3*w29 + c_link_4*dc_link_4*m_link_4*w25 + c_link_5*dc_link_5*m_link_5*w21 + c_link_6*dc_link_6*m_link_6*w17 + c_link_7*dc_link_7*m_link_7*w13 + c_link_8*dc_link_8*m_link_8*w9 + c_link_9*dc_link_9*m_link_9*w5 - dc_link_1*ddc_link_1*m_link_1*w1 - dc_link_10*ddc_link_10*m_link_10*w1 - dc_link_2*ddc_link_2*m_link_2*w1 - dc_link_3*ddc_link_3*m_link_3*w1 - dc_link_4*ddc_link_4*m_link_4*w1 - dc_link_5*ddc_link_5*m_link_5*w1 - dc_link_6*ddc_link_6*m_link_6*w1 - dc_link_7*ddc_link_7*m_link_7*w1 - dc_link_8*ddc_link_8*m_link_8*w1 - dc_link_9*ddc_link_9*m_link_9*w1 - length_dot*x_tug_dot*w812*w7 - length_dot*x_tug_dot*w814*w11 - length_dot*x_tug_dot*w816*w15 - length_dot*x_tug_dot*w818*w19 - length_dot*x_tug_dot*w820*w23 - length_dot*x_tug_dot*w822*w27 - length_dot*x_tug_dot*w824*w31 - length_dot*x_tug_dot*w826*w35 - length_dot*x_tug_dot*w827*w38 - length_dot*y_tug_dot*w812*w88 - length_dot*y_tug_dot*w814*w85 - length_dot*y_tug_dot*w816*w82 - length_dot*y_tug_dot*w818*w79 - length_dot*y_tug_dot*w820*w76 - length_dot*y_tug_dot*w822*w73 - length_dot*y_tug_dot*w824*w70 - length_dot*y_tug_dot*w826*w67 - length_dot*y_tug_dot*w827*w64 - a_root*length_dot*theta_tug_dot*w812*w97 - a_root*length_dot*theta_tug_dot*w814*w99 - a_root*length_dot*theta_tug_dot*w816*w101 - a_root*length_dot*theta_tug_dot*w818*w103 - a_root*length_dot*theta_tug_dot*w820*w105 - a_root*length_dot*theta_tug_dot*w822*w107 - a_root*length_dot*theta_tug_dot*w824*w109 - a_root*length_dot*theta_tug_dot*w826*w111 - a_root*length_dot*theta_tug_dot*w827*w112 - dc_link_10*dm_link_10*length_dot*x_tug_dot*w3 - dc_link_10*dm_link_10*length_dot*y_tug_dot*w44 - a_root*dc_link_10*dm_link_10*length_dot*theta_tug_dot*w95,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/10)*m_debris
    w1 = (1/50)*m_link_3
    w2 = (1/50)*m_debris
    w3 = w2 + (1/5)*dc_link_10*m_link_10
    w4 = phi_1 - phi_10
    w5 = ca.cos(w4)
    w6 = -phi_2
    w7 = phi_10 + w6
    w8 = ca.cos(w7)
    w9 = -phi_3
    w10 = phi_10 + w9
    w11 = ca.cos(w10)
    w12 = -phi_4
    w13 = phi_10 + w12
    w14 = ca.cos(w13)
    w15 = -phi_5
    w16 = phi_10 + w15
    w17 = ca.cos(w16)
    w18 = -phi_6
    w19 = phi_10 + w18
    w20 = ca.cos(w19)
    w21 = -phi_7
    w22 = phi_10 + w21
    w23 = ca.cos(w22)
    w24 = -phi_8
    w25 = phi_10 + w24
    w26 = ca.cos(w25)
    w27 = -phi_9
    w28 = phi_10 + w27
    w29 = ca.cos(w28)
    w30 = (1/50)*m_link_10
    w31 = w2 + w30 + (1/5)*dc_link_9*m_link_9
    w32 = phi_1 + w27
    w33 = ca.cos(w32)
    w34 = phi_2 + w27
    w35 = ca.cos(w34)
    w36 = phi_3 + w27
    w37 = ca.cos(w36)
    w38 = phi_4 + w27
    w39 = ca.cos(w38)
    w40 = phi_5 + w27
    w41 = ca.cos(w40)
    w42 = phi_6 + w27
    w43 = ca.cos(w42)
    w44 = phi_7 + w27
    w45 = ca.cos(w44)
    w46 = phi_8 + w27
    w47 = ca.cos(w46)
    w48 = (1/50)*m_link_9
    w49 = w2 + w30 + w48 + (1/5)*dc_link_8*m_link_8
    w50 = phi_1 + w24
    w51 = ca.cos(w50)
    w52 = phi_2 + w24
    w53 = ca.cos(w52)
    w54 = phi_3 + w24
    w55 = ca.cos(w54)
    w56 = phi_4 + w24
    w57 = ca.cos(w56)
    w58 = phi_5 + w24
    w59 = ca.cos(w58)
    w60 = phi_6 + w24
    w61 = ca.cos(w60)
    w62 = phi_7 + w24
    w63 = ca.cos(w62)
    w64 = (1/50)*m_link_8
    w65 = w2 + w30 + w64 + w48 + (1/5)*dc_link_7*m_link_7
    w66 = phi_1 + w21
    w67 = ca.cos(w66)
    w68 = phi_2 + w21
    w69 = ca.cos(w68)
    w70 = phi_3 + w21
    w71 = ca.cos(w70)
    w72 = phi_4 + w21
    w73 = ca.cos(w72)
    w74 = phi_5 + w21
    w75 = ca.cos(w74)
    w76 = phi_6 + w21
    w77 = ca.cos(w76)
    w78 = (1/50)*m_link_7
    w79 = w2 + w30 + w78 + w64 + w48 + (1/5)*dc_link_6*m_link_6
    w80 = phi_1 + w18
    w81 = ca.cos(w80)
    w82 = phi_2 + w18
    w83 = ca.cos(w82)
    w84 = phi_3 + w18
    w85 = ca.cos(w84)
    w86 = phi_4 + w18
    w87 = ca.cos(w86)
    w88 = phi_5 + w18
    w89 = ca.cos(w88)
    w90 = (1/50)*m_link_6
    w91 = w2 + w30 + w90 + w78 + w64 + w48 + (1/5)*dc_link_5*m_link_5
    w92 = phi_1 + w15
    w93 = ca.cos(w92)
    w94 = phi_2 + w15
    w95 = ca.cos(w94)
    w96 = phi_3 + w15
    w97 = ca.cos(w96)
    w98 = phi_4 + w15
    w99 = ca.cos(w98)
    w100 = (1/50)*m_link_5
    w101 = w2 + w30 + w100 + w90 + w78 + w64 + w48 + (1/5)*dc_link_4*m_link_4
    w102 = phi_1 + w12
    w103 = ca.cos(w102)
    w104 = phi_2 + w12
    w105 = ca.cos(w104)
    w106 = phi_3 + w12
    w107 = ca.cos(w106)
    w108 = (1/50)*m_link_4
    w109 = w2 + w30 + w108 + w100 + w90 + w78 + w64 + w48 + (1/5)*dc_link_3*m_link_3
    w110 = phi_1 + w9
    w111 = ca.cos(w110)
    w112 = phi_2 + w9
    w113 = ca.cos(w112)
    w114 = phi_1 + w6
    w115 = ca.cos(w114)
    w116 = length**2
    w117 = (1/100)*m_debris*w116
    w118 = (1/100)*m_link_10*w116
    w119 = (1/100)*m_link_3*w116
    w120 = (1/100)*m_link_4*w116
    w121 = (1/100)*m_link_5*w116
    w122 = (1/100)*m_link_6*w116
    w123 = (1/100)*m_link_7*w116
    w124 = (1/100)*m_link_8*w116
    w125 = (1/100)*m_link_9*w116
    w126 = a_root**2
    w127 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed + m_tug
    w128 = (1/100)*length*m_debris
    w129 = (1/10)*c_link_10*m_link_10 + (1/10)*d_throat*m_debris + w128
    w130 = ca.sin(w4)
    w131 = ca.sin(w7)
    w132 = ca.sin(w10)
    w133 = ca.sin(w13)
    w134 = ca.sin(w16)
    w135 = ca.sin(w19)
    w136 = ca.sin(w22)
    w137 = ca.sin(w25)
    w138 = ca.sin(w28)
    w139 = (1/100)*m_debris
    w140 = w139 + (1/10)*dc_link_10*m_link_10
    w141 = (1/100)*m_link_10
    w142 = w139 + w141 + (1/10)*dc_link_9*m_link_9
    w143 = ca.sin(w32)
    w144 = (1/100)*m_link_9
    w145 = w139 + w141 + w144 + (1/10)*dc_link_8*m_link_8
    w146 = ca.sin(w50)
    w147 = (1/100)*m_link_8
    w148 = w139 + w141 + w147 + w144 + (1/10)*dc_link_7*m_link_7
    w149 = ca.sin(w66)
    w150 = (1/100)*m_link_7
    w151 = w139 + w141 + w150 + w147 + w144 + (1/10)*dc_link_6*m_link_6
    w152 = ca.sin(w80)
    w153 = (1/100)*m_link_6
    w154 = w139 + w141 + w153 + w150 + w147 + w144 + (1/10)*dc_link_5*m_link_5
    w155 = ca.sin(w92)
    w156 = (1/100)*m_link_5
    w157 = w139 + w141 + w156 + w153 + w150 + w147 + w144 + (1/10)*dc_link_4*m_link_4
    w158 = ca.sin(w102)
    w159 = (1/100)*m_link_4
    w160 = w139 + w141 + w159 + w156 + w153 + w150 + w147 + w144 + (1/10)*dc_link_3*m_link_3
    w161 = ca.sin(w110)
    w162 = ca.sin(w114)
    w163 = (1/100)*length*m_link_10
    w164 = (1/100)*length*m_link_4
    w165 = (1/100)*length*m_link_5
    w166 = (1/100)*length*m_link_6
    w167 = (1/100)*length*m_link_7
    w168 = (1/100)*length*m_link_8
    w169 = (1/100)*length*m_link_9
    w170 = (1/10)*c_link_2*m_link_2 + w128 + w163 + (1/100)*length*m_link_3 + w164 + w165 + w166 + w167 + w168 + w169
    w171 = ca.sin(w34)
    w172 = ca.sin(w52)
    w173 = ca.sin(w68)
    w174 = ca.sin(w82)
    w175 = ca.sin(w94)
    w176 = ca.sin(w104)
    w177 = ca.sin(w112)
    w178 = (1/10)*c_link_3*m_link_3 + w128 + w163 + w164 + w165 + w166 + w167 + w168 + w169
    w179 = ca.sin(w36)
    w180 = ca.sin(w54)
    w181 = ca.sin(w70)
    w182 = ca.sin(w84)
    w183 = ca.sin(w96)
    w184 = ca.sin(w106)
    w185 = (1/10)*c_link_4*m_link_4 + w128 + w163 + w165 + w166 + w167 + w168 + w169
    w186 = ca.sin(w38)
    w187 = ca.sin(w56)
    w188 = ca.sin(w72)
    w189 = ca.sin(w86)
    w190 = ca.sin(w98)
    w191 = (1/10)*c_link_5*m_link_5 + w128 + w163 + w166 + w167 + w168 + w169
    w192 = ca.sin(w40)
    w193 = ca.sin(w58)
    w194 = ca.sin(w74)
    w195 = ca.sin(w88)
    w196 = (1/10)*c_link_6*m_link_6 + w128 + w163 + w167 + w168 + w169
    w197 = ca.sin(w42)
    w198 = ca.sin(w60)
    w199 = ca.sin(w76)
    w200 = (1/10)*c_link_7*m_link_7 + w128 + w163 + w168 + w169
    w201 = ca.sin(w44)
    w202 = ca.sin(w62)
    w203 = (1/10)*c_link_8*m_link_8 + w128 + w163 + w169
    w204 = ca.sin(w46)
    w205 = (1/10)*c_link_9*m_link_9 + w128 + w163
    w206 = w0 + dc_link_10*m_link_10
    w207 = -theta_tug
    w208 = phi_10 + w207
    w209 = (1/10)*m_link_10
    w210 = w0 + w209 + dc_link_9*m_link_9
    w211 = phi_9 + w207
    w212 = (1/10)*m_link_9
    w213 = w0 + w209 + w212 + dc_link_8*m_link_8
    w214 = phi_8 + w207
    w215 = (1/10)*m_link_8
    w216 = w0 + w209 + w215 + w212 + dc_link_7*m_link_7
    w217 = phi_7 + w207
    w218 = (1/10)*m_link_7
    w219 = w0 + w209 + w218 + w215 + w212 + dc_link_6*m_link_6
    w220 = phi_6 + w207
    w221 = (1/10)*m_link_6
    w222 = w0 + w209 + w221 + w218 + w215 + w212 + dc_link_5*m_link_5
    w223 = phi_5 + w207
    w224 = (1/10)*m_link_5
    w225 = w0 + w209 + w224 + w221 + w218 + w215 + w212 + dc_link_4*m_link_4
    w226 = phi_4 + w207
    w227 = (1/10)*m_link_4
    w228 = w0 + w209 + w227 + w224 + w221 + w218 + w215 + w212 + dc_link_3*m_link_3
    w229 = phi_3 + w207
    w230 = (1/10)*m_link_3
    w231 = w0 + w209 + w230 + w227 + w224 + w221 + w218 + w215 + w212 + dc_link_2*m_link_2
    w232 = phi_2 + w207
    w233 = w0 + w209 + (1/10)*m_link_2 + w230 + w227 + w224 + w221 + w218 + w215 + w212 + dc_link_1*m_link_1
    w234 = phi_1 + w207
    w235 = ca.cos(phi_10)
    w236 = ca.cos(phi_9)
    w237 = ca.cos(phi_8)
    w238 = ca.cos(phi_7)
    w239 = ca.cos(phi_6)
    w240 = ca.cos(phi_5)
    w241 = ca.cos(phi_4)
    w242 = ca.cos(phi_3)
    w243 = ca.cos(phi_2)
    w244 = ca.cos(phi_1)
    w245 = ca.sin(phi_10)
    w246 = ca.sin(phi_9)
    w247 = ca.sin(phi_8)
    w248 = ca.sin(phi_7)
    w249 = ca.sin(phi_6)
    w250 = ca.sin(phi_5)
    w251 = ca.sin(phi_4)
    w252 = ca.sin(phi_3)
    w253 = ca.sin(phi_2)
    w254 = ca.sin(phi_1)
    w255 = (1/10)*length*m_debris
    w256 = c_link_10*m_link_10 + d_throat*m_debris + w255
    w257 = (1/10)*length*m_link_10
    w258 = (1/10)*length*m_link_3
    w259 = (1/10)*length*m_link_4
    w260 = (1/10)*length*m_link_5
    w261 = (1/10)*length*m_link_6
    w262 = (1/10)*length*m_link_7
    w263 = (1/10)*length*m_link_8
    w264 = (1/10)*length*m_link_9
    w265 = c_link_1*m_link_1 + w255 + w257 + (1/10)*length*m_link_2 + w258 + w259 + w260 + w261 + w262 + w263 + w264
    w266 = c_link_2*m_link_2 + w255 + w257 + w258 + w259 + w260 + w261 + w262 + w263 + w264
    w267 = c_link_3*m_link_3 + w255 + w257 + w259 + w260 + w261 + w262 + w263 + w264
    w268 = c_link_4*m_link_4 + w255 + w257 + w260 + w261 + w262 + w263 + w264
    w269 = c_link_5*m_link_5 + w255 + w257 + w261 + w262 + w263 + w264
    w270 = c_link_6*m_link_6 + w255 + w257 + w262 + w263 + w264
    w271 = c_link_7*m_link_7 + w255 + w257 + w263 + w264
    w272 = c_link_8*m_link_8 + w255 + w257 + w264
    w273 = c_link_9*m_link_9 + w255 + w257
    w274 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + (1/20)*m_link_6 + (1/25)*m_link_5 + w1 + (1/100)*m_link_2 + (2/25)*m_link_9 + (3/50)*m_link_7 + (3/100)*m_link_4 + (7/100)*m_link_8 + (9/100)*m_link_10 + m_link_1*(dc_link_1**2) + m_link_10*(dc_link_10**2) + m_link_2*(dc_link_2**2) + m_link_3*(dc_link_3**2) + m_link_4*(dc_link_4**2) + m_link_5*(dc_link_5**2) + m_link_6*(dc_link_6**2) + m_link_7*(dc_link_7**2) + m_link_8*(dc_link_8**2) + m_link_9*(dc_link_9**2) + w3*w5 + w3*w8 + w3*w11 + w3*w14 + w3*w17 + w3*w20 + w3*w23 + w3*w26 + w3*w29 + w31*w33 + w31*w35 + w31*w37 + w31*w39 + w31*w41 + w31*w43 + w31*w45 + w31*w47 + w49*w51 + w49*w53 + w49*w55 + w49*w57 + w49*w59 + w49*w61 + w49*w63 + w65*w67 + w65*w69 + w65*w71 + w65*w73 + w65*w75 + w65*w77 + w79*w81 + w79*w83 + w79*w85 + w79*w87 + w79*w89 + w91*w93 + w91*w95 + w91*w97 + w91*w99 + w101*w103 + w101*w105 + w101*w107 + w109*w111 + w109*w113 + (w2 + w30 + w1 + w108 + w100 + w90 + w78 + w64 + w48 + (1/5)*dc_link_2*m_link_2)*w115) + (1/2)*(phi_10_dot**2)*(J_debris + J_link_10 + m_debris*(d_throat**2) + m_link_10*(c_link_10**2) + w117 + (1/5)*d_throat*length*m_debris) + (1/2)*(phi_1_dot**2)*(J_link_1 + m_link_1*(c_link_1**2) + w117 + w118 + (1/100)*m_link_2*w116 + w119 + w120 + w121 + w122 + w123 + w124 + w125) + (1/2)*(phi_2_dot**2)*(J_link_2 + m_link_2*(c_link_2**2) + w117 + w118 + w119 + w120 + w121 + w122 + w123 + w124 + w125) + (1/2)*(phi_3_dot**2)*(J_link_3 + m_link_3*(c_link_3**2) + w117 + w118 + w120 + w121 + w122 + w123 + w124 + w125) + (1/2)*(phi_4_dot**2)*(J_link_4 + m_link_4*(c_link_4**2) + w117 + w118 + w121 + w122 + w123 + w124 + w125) + (1/2)*(phi_5_dot**2)*(J_link_5 + m_link_5*(c_link_5**2) + w117 + w118 + w122 + w123 + w124 + w125) + (1/2)*(phi_6_dot**2)*(J_link_6 + m_link_6*(c_link_6**2) + w117 + w118 + w123 + w124 + w125) + (1/2)*(phi_7_dot**2)*(J_link_7 + m_link_7*(c_link_7**2) + w117 + w118 + w124 + w125) + (1/2)*(phi_8_dot**2)*(J_link_8 + m_link_8*(c_link_8**2) + w117 + w118 + w125) + (1/2)*(phi_9_dot**2)*(J_link_9 + m_link_9*(c_link_9**2) + w117 + w118) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w126 + m_link_1*w126 + m_link_10*w126 + m_link_2*w126 + m_link_3*w126 + m_link_4*w126 + m_link_5*w126 + m_link_6*w126 + m_link_7*w126 + m_link_8*w126 + m_link_9*w126 + m_stowed*w126) + (1/2)*(x_tug_dot**2)*w127 + (1/2)*(y_tug_dot**2)*w127 + length_dot*phi_10_dot*(w129*w130 - w129*w131 - w129*w132 - w129*w133 - w129*w134 - w129*w135 - w129*w136 - w129*w137 - w129*w138) + length_dot*phi_1_dot*(-length*w140*w130 - length*w142*w143 - length*w145*w146 - length*w148*w149 - length*w151*w152 - length*w154*w155 - length*w157*w158 - length*w160*w161 - length*(w139 + w141 + (1/100)*m_link_3 + w159 + w156 + w153 + w150 + w147 + w144 + (1/10)*dc_link_2*m_link_2)*w162) + length_dot*phi_2_dot*(w170*w162 + length*w140*w131 - length*w142*w171 - length*w145*w172 - length*w148*w173 - length*w151*w174 - length*w154*w175 - length*w157*w176 - length*w160*w177) + length_dot*phi_3_dot*(w178*w161 + w178*w177 + length*w140*w132 - length*w142*w179 - length*w145*w180 - length*w148*w181 - length*w151*w182 - length*w154*w183 - length*w157*w184) + length_dot*phi_4_dot*(w185*w158 + w185*w176 + w185*w184 + length*w140*w133 - length*w142*w186 - length*w145*w187 - length*w148*w188 - length*w151*w189 - length*w154*w190) + length_dot*phi_5_dot*(w191*w155 + w191*w175 + w191*w183 + w191*w190 + length*w140*w134 - length*w142*w192 - length*w145*w193 - length*w148*w194 - length*w151*w195) + length_dot*phi_6_dot*(w196*w152 + w196*w174 + w196*w182 + w196*w189 + w196*w195 + length*w140*w135 - length*w142*w197 - length*w145*w198 - length*w148*w199) + length_dot*phi_7_dot*(w200*w149 + w200*w173 + w200*w181 + w200*w188 + w200*w194 + w200*w199 + length*w140*w136 - length*w142*w201 - length*w145*w202) + length_dot*phi_8_dot*(w203*w146 + w203*w172 + w203*w180 + w203*w187 + w203*w193 + w203*w198 + w203*w202 + length*w140*w137 - length*w142*w204) + length_dot*phi_9_dot*(w205*w143 + w205*w171 + w205*w179 + w205*w186 + w205*w192 + w205*w197 + w205*w201 + w205*w204 + length*w140*w138) + length_dot*theta_tug_dot*(a_root*w206*ca.sin(w208) + a_root*w210*ca.sin(w211) + a_root*w213*ca.sin(w214) + a_root*w216*ca.sin(w217) + a_root*w219*ca.sin(w220) + a_root*w222*ca.sin(w223) + a_root*w225*ca.sin(w226) + a_root*w228*ca.sin(w229) + a_root*w231*ca.sin(w232) + a_root*w233*ca.sin(w234)) + length_dot*x_tug_dot*(w206*w235 + w210*w236 + w213*w237 + w216*w238 + w219*w239 + w222*w240 + w225*w241 + w228*w242 + w231*w243 + w233*w244) + length_dot*y_tug_dot*(w206*w245 + w210*w246 + w213*w247 + w216*w248 + w219*w249 + w222*w250 + w225*w251 + w228*w252 + w231*w253 + w233*w254) + phi_10_dot*y_tug_dot*w256*w235 + phi_1_dot*y_tug_dot*w265*w244 + phi_2_dot*y_tug_dot*w266*w243 + phi_3_dot*y_tug_dot*w267*w242 + phi_4_dot*y_tug_dot*w268*w241 + phi_5_dot*y_tug_dot*w269*w240 + phi_6_dot*y_tug_dot*w270*w239 + phi_7_dot*y_tug_dot*w271*w238 + phi_8_dot*y_tug_dot*w272*w237 + phi_9_dot*y_tug_dot*w273*w236 - phi_10_dot*x_tug_dot*w256*w245 - phi_1_dot*x_tug_dot*w265*w254 - phi_2_dot*x_tug_dot*w266*w253 - phi_3_dot*x_tug_dot*w267*w252 - phi_4_dot*x_tug_dot*w268*w251 - phi_5_dot*x_tug_dot*w269*w250 - phi_6_dot*x_tug_dot*w270*w249 - phi_7_dot*x_tug_dot*w271*w248 - phi_8_dot*x_tug_dot*w272*w247 - phi_9_dot*x_tug_dot*w273*w246 + a_root*phi_10_dot*theta_tug_dot*w256*ca.cos(w208) + a_root*phi_1_dot*theta_tug_dot*w265*ca.cos(w234) + a_root*phi_2_dot*theta_tug_dot*w266*ca.cos(w232) + a_root*phi_3_dot*theta_tug_dot*w267*ca.cos(w229) + a_root*phi_4_dot*theta_tug_dot*w268*ca.cos(w226) + a_root*phi_5_dot*theta_tug_dot*w269*ca.cos(w223) + a_root*phi_6_dot*theta_tug_dot*w270*ca.cos(w220) + a_root*phi_7_dot*theta_tug_dot*w271*ca.cos(w217) + a_root*phi_8_dot*theta_tug_dot*w272*ca.cos(w214) + a_root*phi_9_dot*theta_tug_dot*w273*ca.cos(w211) + a_root*theta_tug_dot*y_tug_dot*w274*ca.cos(theta_tug) + length*phi_10_dot*phi_1_dot*w129*w5 + length*phi_10_dot*phi_2_dot*w129*w8 + length*phi_10_dot*phi_3_dot*w129*w11 + length*phi_10_dot*phi_4_dot*w129*w14 + length*phi_10_dot*phi_5_dot*w129*w17 + length*phi_10_dot*phi_6_dot*w129*w20 + length*phi_10_dot*phi_7_dot*w129*w23 + length*phi_10_dot*phi_8_dot*w129*w26 + length*phi_10_dot*phi_9_dot*w129*w29 + length*phi_1_dot*phi_2_dot*w170*w115 + length*phi_1_dot*phi_3_dot*w178*w111 + length*phi_1_dot*phi_4_dot*w185*w103 + length*phi_1_dot*phi_5_dot*w191*w93 + length*phi_1_dot*phi_6_dot*w196*w81 + length*phi_1_dot*phi_7_dot*w200*w67 + length*phi_1_dot*phi_8_dot*w203*w51 + length*phi_1_dot*phi_9_dot*w205*w33 + length*phi_2_dot*phi_3_dot*w178*w113 + length*phi_2_dot*phi_4_dot*w185*w105 + length*phi_2_dot*phi_5_dot*w191*w95 + length*phi_2_dot*phi_6_dot*w196*w83 + length*phi_2_dot*phi_7_dot*w200*w69 + length*phi_2_dot*phi_8_dot*w203*w53 + length*phi_2_dot*phi_9_dot*w205*w35 + length*phi_3_dot*phi_4_dot*w185*w107 + length*phi_3_dot*phi_5_dot*w191*w97 + length*phi_3_dot*phi_6_dot*w196*w85 + length*phi_3_dot*phi_7_dot*w200*w71 + length*phi_3_dot*phi_8_dot*w203*w55 + length*phi_3_dot*phi_9_dot*w205*w37 + length*phi_4_dot*phi_5_dot*w191*w99 + length*phi_4_dot*phi_6_dot*w196*w87 + length*phi_4_dot*phi_7_dot*w200*w73 + length*phi_4_dot*phi_8_dot*w203*w57 + length*phi_4_dot*phi_9_dot*w205*w39 + length*phi_5_dot*phi_6_dot*w196*w89 + length*phi_5_dot*phi_7_dot*w200*w75 + length*phi_5_dot*phi_8_dot*w203*w59 + length*phi_5_dot*phi_9_dot*w205*w41 + length*phi_6_dot*phi_7_dot*w200*w77 + length*phi_6_dot*phi_8_dot*w203*w61 + length*phi_6_dot*phi_9_dot*w205*w43 + length*phi_7_dot*phi_8_dot*w203*w63 + length*phi_7_dot*phi_9_dot*w205*w45 + length*phi_8_dot*phi_9_dot*w205*w47 - a_root*theta_tug_dot*x_tug_dot*w274*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_joint_1*(w234**2) + (1/2)*k_joint_10*(w28**2) + (1/2)*k_joint_2*((phi_2 - phi_1)**2) + (1/2)*k_joint_3*((phi_3 + w6)**2) + (1/2)*k_joint_4*((phi_4 + w9)**2) + (1/2)*k_joint_5*((phi_5 + w12)**2) + (1/2)*k_joint_6*((phi_6 + w15)**2) + (1/2)*k_joint_7*((phi_7 + w18)**2) + (1/2)*k_joint_8*((phi_8 + w21)**2) + (1/2)*k_joint_9*((phi_9 + w24)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/10)*length_dot*m_debris
    w1 = ca.cos(phi_10)
    w2 = (1/10)*length_dot*m_link_10
    w3 = ca.cos(phi_9)
    w4 = (1/10)*length_dot*m_link_9
    w5 = ca.cos(phi_8)
    w6 = (1/10)*length_dot*m_link_8
    w7 = ca.cos(phi_7)
    w8 = (1/10)*length_dot*m_link_7
    w9 = ca.cos(phi_6)
    w10 = (1/10)*length_dot*m_link_6
    w11 = ca.cos(phi_5)
    w12 = (1/10)*length_dot*m_link_5
    w13 = ca.cos(phi_4)
    w14 = (1/10)*length_dot*m_link_4
    w15 = ca.cos(phi_3)
    w16 = (1/10)*length_dot*m_link_3
    w17 = ca.cos(phi_2)
    w18 = ca.cos(phi_1)
    w19 = c_link_10*m_link_10*phi_10_dot + d_throat*m_debris*phi_10_dot + (1/10)*length*m_debris*phi_10_dot
    w20 = ca.sin(phi_10)
    w21 = c_link_9*m_link_9*phi_9_dot + (1/10)*length*m_debris*phi_9_dot + (1/10)*length*m_link_10*phi_9_dot
    w22 = ca.sin(phi_9)
    w23 = c_link_8*m_link_8*phi_8_dot + (1/10)*length*m_debris*phi_8_dot + (1/10)*length*m_link_10*phi_8_dot + (1/10)*length*m_link_9*phi_8_dot
    w24 = ca.sin(phi_8)
    w25 = c_link_7*m_link_7*phi_7_dot + (1/10)*length*m_debris*phi_7_dot + (1/10)*length*m_link_10*phi_7_dot + (1/10)*length*m_link_8*phi_7_dot + (1/10)*length*m_link_9*phi_7_dot
    w26 = ca.sin(phi_7)
    w27 = c_link_6*m_link_6*phi_6_dot + (1/10)*length*m_debris*phi_6_dot + (1/10)*length*m_link_10*phi_6_dot + (1/10)*length*m_link_7*phi_6_dot + (1/10)*length*m_link_8*phi_6_dot + (1/10)*length*m_link_9*phi_6_dot
    w28 = ca.sin(phi_6)
    w29 = c_link_5*m_link_5*phi_5_dot + (1/10)*length*m_debris*phi_5_dot + (1/10)*length*m_link_10*phi_5_dot + (1/10)*length*m_link_6*phi_5_dot + (1/10)*length*m_link_7*phi_5_dot + (1/10)*length*m_link_8*phi_5_dot + (1/10)*length*m_link_9*phi_5_dot
    w30 = ca.sin(phi_5)
    w31 = c_link_4*m_link_4*phi_4_dot + (1/10)*length*m_debris*phi_4_dot + (1/10)*length*m_link_10*phi_4_dot + (1/10)*length*m_link_5*phi_4_dot + (1/10)*length*m_link_6*phi_4_dot + (1/10)*length*m_link_7*phi_4_dot + (1/10)*length*m_link_8*phi_4_dot + (1/10)*length*m_link_9*phi_4_dot
    w32 = ca.sin(phi_4)
    w33 = c_link_3*m_link_3*phi_3_dot + (1/10)*length*m_debris*phi_3_dot + (1/10)*length*m_link_10*phi_3_dot + (1/10)*length*m_link_4*phi_3_dot + (1/10)*length*m_link_5*phi_3_dot + (1/10)*length*m_link_6*phi_3_dot + (1/10)*length*m_link_7*phi_3_dot + (1/10)*length*m_link_8*phi_3_dot + (1/10)*length*m_link_9*phi_3_dot
    w34 = ca.sin(phi_3)
    w35 = c_link_2*m_link_2*phi_2_dot + (1/10)*length*m_debris*phi_2_dot + (1/10)*length*m_link_10*phi_2_dot + (1/10)*length*m_link_3*phi_2_dot + (1/10)*length*m_link_4*phi_2_dot + (1/10)*length*m_link_5*phi_2_dot + (1/10)*length*m_link_6*phi_2_dot + (1/10)*length*m_link_7*phi_2_dot + (1/10)*length*m_link_8*phi_2_dot + (1/10)*length*m_link_9*phi_2_dot
    w36 = ca.sin(phi_2)
    w37 = c_link_1*m_link_1*phi_1_dot + (1/10)*length*m_debris*phi_1_dot + (1/10)*length*m_link_10*phi_1_dot + (1/10)*length*m_link_2*phi_1_dot + (1/10)*length*m_link_3*phi_1_dot + (1/10)*length*m_link_4*phi_1_dot + (1/10)*length*m_link_5*phi_1_dot + (1/10)*length*m_link_6*phi_1_dot + (1/10)*length*m_link_7*phi_1_dot + (1/10)*length*m_link_8*phi_1_dot + (1/10)*length*m_link_9*phi_1_dot
    w38 = ca.sin(phi_1)
    w39 = a_root*m_debris*theta_tug_dot + a_root*m_link_1*theta_tug_dot + a_root*m_link_10*theta_tug_dot + a_root*m_link_2*theta_tug_dot + a_root*m_link_3*theta_tug_dot + a_root*m_link_4*theta_tug_dot + a_root*m_link_5*theta_tug_dot + a_root*m_link_6*theta_tug_dot + a_root*m_link_7*theta_tug_dot + a_root*m_link_8*theta_tug_dot + a_root*m_link_9*theta_tug_dot + a_root*m_stowed*theta_tug_dot
    w40 = ca.sin(theta_tug)
    w41 = ca.cos(theta_tug)
    w42 = -(1/10)*length_dot*m_debris
    w43 = -(1/10)*length_dot*m_link_10
    w44 = -(1/10)*length_dot*m_link_9
    w45 = -(1/10)*length_dot*m_link_8
    w46 = -(1/10)*length_dot*m_link_7
    w47 = -(1/10)*length_dot*m_link_6
    w48 = -(1/10)*length_dot*m_link_5
    w49 = -(1/10)*length_dot*m_link_4
    w50 = -(1/10)*length_dot*m_link_3
    w51 = (1/10)*a_root*length_dot*m_debris
    w52 = -theta_tug
    w53 = phi_10 + w52
    w54 = -phi_2
    w55 = phi_1 + w54
    w56 = (1/10)*c_link_3*length_dot*m_link_3 - (1/10)*dc_link_3*length*length_dot*m_link_3
    w57 = -phi_3
    w58 = phi_1 + w57
    w59 = phi_2 + w57
    w60 = (1/10)*c_link_4*length_dot*m_link_4 - (1/10)*dc_link_4*length*length_dot*m_link_4
    w61 = -phi_4
    w62 = phi_1 + w61
    w63 = phi_2 + w61
    w64 = phi_3 + w61
    w65 = (1/10)*c_link_5*length_dot*m_link_5 - (1/10)*dc_link_5*length*length_dot*m_link_5
    w66 = -phi_5
    w67 = phi_1 + w66
    w68 = phi_2 + w66
    w69 = phi_3 + w66
    w70 = phi_4 + w66
    w71 = (1/10)*c_link_6*length_dot*m_link_6 - (1/10)*dc_link_6*length*length_dot*m_link_6
    w72 = -phi_6
    w73 = phi_1 + w72
    w74 = phi_2 + w72
    w75 = phi_3 + w72
    w76 = phi_4 + w72
    w77 = phi_5 + w72
    w78 = (1/10)*c_link_7*length_dot*m_link_7 - (1/10)*dc_link_7*length*length_dot*m_link_7
    w79 = -phi_7
    w80 = phi_1 + w79
    w81 = phi_2 + w79
    w82 = phi_3 + w79
    w83 = phi_4 + w79
    w84 = phi_5 + w79
    w85 = phi_6 + w79
    w86 = (1/10)*c_link_8*length_dot*m_link_8 - (1/10)*dc_link_8*length*length_dot*m_link_8
    w87 = -phi_8
    w88 = phi_1 + w87
    w89 = phi_2 + w87
    w90 = phi_3 + w87
    w91 = phi_4 + w87
    w92 = phi_5 + w87
    w93 = phi_6 + w87
    w94 = phi_7 + w87
    w95 = (1/10)*c_link_9*length_dot*m_link_9 - (1/10)*dc_link_9*length*length_dot*m_link_9
    w96 = -phi_9
    w97 = phi_1 + w96
    w98 = phi_2 + w96
    w99 = phi_3 + w96
    w100 = phi_4 + w96
    w101 = phi_5 + w96
    w102 = phi_6 + w96
    w103 = phi_7 + w96
    w104 = phi_8 + w96
    w105 = (1/10)*a_root*length_dot*m_link_10
    w106 = phi_9 + w52
    w107 = (1/10)*c_link_10*length_dot*m_link_10 + (1/10)*d_throat*length_dot*m_debris - (1/10)*dc_link_10*length*length_dot*m_link_10
    w108 = phi_1 - phi_10
    w109 = (1/10)*a_root*length_dot*m_link_9
    w110 = phi_8 + w52
    w111 = (1/10)*a_root*length_dot*m_link_8
    w112 = phi_7 + w52
    w113 = (1/10)*a_root*length_dot*m_link_7
    w114 = phi_6 + w52
    w115 = length**2
    w116 = (1/100)*m_debris*phi_10_dot*w115
    w117 = (1/100)*m_debris*phi_1_dot*w115
    w118 = (1/10)*c_link_10*length*m_link_10*phi_10_dot
    w119 = (1/10)*d_throat*length*m_debris*phi_10_dot
    w120 = (1/100)*m_debris*phi_2_dot*w115
    w121 = phi_10 + w54
    w122 = (1/100)*m_debris*phi_3_dot*w115
    w123 = phi_10 + w57
    w124 = (1/100)*m_debris*phi_4_dot*w115
    w125 = phi_10 + w61
    w126 = (1/100)*m_debris*phi_5_dot*w115
    w127 = phi_10 + w66
    w128 = (1/100)*m_debris*phi_6_dot*w115
    w129 = phi_10 + w72
    w130 = (1/100)*m_debris*phi_7_dot*w115
    w131 = phi_10 + w79
    w132 = (1/100)*m_debris*phi_8_dot*w115
    w133 = phi_10 + w87
    w134 = (1/100)*m_debris*phi_9_dot*w115
    w135 = phi_10 + w96
    w136 = (1/100)*m_link_10*phi_1_dot*w115
    w137 = (1/100)*m_link_10*phi_9_dot*w115
    w138 = (1/10)*c_link_9*length*m_link_9*phi_9_dot
    w139 = (1/100)*m_link_10*phi_2_dot*w115
    w140 = (1/100)*m_link_10*phi_3_dot*w115
    w141 = (1/100)*m_link_10*phi_4_dot*w115
    w142 = (1/100)*m_link_10*phi_5_dot*w115
    w143 = (1/100)*m_link_10*phi_6_dot*w115
    w144 = (1/100)*m_link_10*phi_7_dot*w115
    w145 = (1/100)*m_link_10*phi_8_dot*w115
    w146 = (1/10)*a_root*length*m_debris*theta_tug_dot
    w147 = (1/10)*a_root*length*m_link_10*theta_tug_dot
    w148 = (1/10)*a_root*length_dot*m_link_6
    w149 = phi_5 + w52
    w150 = -(1/10)*length_dot*m_debris*y_tug
    w151 = (1/10)*length*m_debris*y_tug_dot
    w152 = (1/10)*a_root*length_dot*m_link_5
    w153 = phi_4 + w52
    w154 = (1/100)*m_link_9*phi_1_dot*w115
    w155 = (1/100)*m_link_9*phi_8_dot*w115
    w156 = (1/10)*c_link_8*length*m_link_8*phi_8_dot
    w157 = (1/100)*m_link_9*phi_2_dot*w115
    w158 = (1/100)*m_link_9*phi_3_dot*w115
    w159 = (1/100)*m_link_9*phi_4_dot*w115
    w160 = (1/100)*m_link_9*phi_5_dot*w115
    w161 = (1/100)*m_link_9*phi_6_dot*w115
    w162 = (1/100)*m_link_9*phi_7_dot*w115
    w163 = (1/10)*a_root*length*m_link_9*theta_tug_dot
    w164 = -(1/10)*length_dot*m_link_10*y_tug
    w165 = (1/10)*length*m_link_10*y_tug_dot
    w166 = (1/10)*a_root*length_dot*m_link_4
    w167 = phi_3 + w52
    w168 = (1/10)*a_root*length_dot*m_link_3
    w169 = phi_2 + w52
    w170 = (1/100)*m_link_8*phi_1_dot*w115
    w171 = (1/100)*m_link_8*phi_7_dot*w115
    w172 = (1/10)*c_link_7*length*m_link_7*phi_7_dot
    w173 = (1/100)*m_link_8*phi_2_dot*w115
    w174 = (1/100)*m_link_8*phi_3_dot*w115
    w175 = (1/100)*m_link_8*phi_4_dot*w115
    w176 = (1/100)*m_link_8*phi_5_dot*w115
    w177 = (1/100)*m_link_8*phi_6_dot*w115
    w178 = (1/10)*a_root*length*m_link_8*theta_tug_dot
    w179 = phi_1 + w52
    w180 = -(1/10)*length_dot*m_link_9*y_tug
    w181 = (1/10)*length*m_link_9*y_tug_dot
    w182 = (1/100)*m_link_7*phi_1_dot*w115
    w183 = (1/100)*m_link_7*phi_6_dot*w115
    w184 = (1/10)*c_link_6*length*m_link_6*phi_6_dot
    w185 = (1/100)*m_link_7*phi_2_dot*w115
    w186 = (1/100)*m_link_7*phi_3_dot*w115
    w187 = (1/100)*m_link_7*phi_4_dot*w115
    w188 = (1/100)*m_link_7*phi_5_dot*w115
    w189 = (1/10)*a_root*length*m_link_7*theta_tug_dot
    w190 = (1/100)*m_link_6*phi_1_dot*w115
    w191 = (1/100)*m_link_6*phi_5_dot*w115
    w192 = (1/10)*c_link_5*length*m_link_5*phi_5_dot
    w193 = (1/100)*m_link_6*phi_2_dot*w115
    w194 = (1/100)*m_link_6*phi_3_dot*w115
    w195 = (1/100)*m_link_6*phi_4_dot*w115
    w196 = (1/10)*a_root*length*m_link_6*theta_tug_dot
    w197 = -(1/10)*length_dot*m_link_8*y_tug
    w198 = (1/10)*length*m_link_8*y_tug_dot
    w199 = (1/100)*m_link_5*phi_1_dot*w115
    w200 = (1/100)*m_link_5*phi_4_dot*w115
    w201 = (1/10)*c_link_4*length*m_link_4*phi_4_dot
    w202 = (1/100)*m_link_5*phi_2_dot*w115
    w203 = (1/100)*m_link_5*phi_3_dot*w115
    w204 = (1/10)*a_root*length*m_link_5*theta_tug_dot
    w205 = -(1/10)*length_dot*m_link_7*y_tug
    w206 = (1/10)*length*m_link_7*y_tug_dot
    w207 = (1/100)*m_link_4*phi_1_dot*w115
    w208 = (1/100)*m_link_4*phi_3_dot*w115
    w209 = (1/10)*c_link_3*length*m_link_3*phi_3_dot
    w210 = (1/100)*m_link_4*phi_2_dot*w115
    w211 = (1/10)*a_root*length*m_link_4*theta_tug_dot
    w212 = (1/100)*m_link_3*phi_1_dot*w115
    w213 = (1/100)*m_link_3*phi_2_dot*w115
    w214 = (1/10)*a_root*length*m_link_3*theta_tug_dot
    w215 = -(1/10)*length_dot*m_link_6*y_tug
    w216 = (1/10)*length*m_link_6*y_tug_dot
    w217 = -(1/10)*length_dot*m_link_5*y_tug
    w218 = (1/10)*length*m_link_5*y_tug_dot
    w219 = -(1/10)*length_dot*m_link_4*y_tug
    w220 = (1/10)*length*m_link_4*y_tug_dot
    w221 = -(1/10)*length_dot*m_link_3*y_tug
    w222 = (1/10)*length*m_link_3*y_tug_dot
    w223 = -(1/10)*length_dot*m_debris*x_tug
    w224 = (1/10)*length*m_debris*x_tug_dot
    w225 = -(1/10)*length_dot*m_link_10*x_tug
    w226 = (1/10)*length*m_link_10*x_tug_dot
    w227 = -(1/10)*length_dot*m_link_9*x_tug
    w228 = (1/10)*length*m_link_9*x_tug_dot
    w229 = -(1/10)*length_dot*m_link_8*x_tug
    w230 = (1/10)*length*m_link_8*x_tug_dot
    w231 = -(1/10)*length_dot*m_link_7*x_tug
    w232 = (1/10)*length*m_link_7*x_tug_dot
    w233 = -(1/10)*length_dot*m_link_6*x_tug
    w234 = (1/10)*length*m_link_6*x_tug_dot
    w235 = -(1/10)*length_dot*m_link_5*x_tug
    w236 = (1/10)*length*m_link_5*x_tug_dot
    w237 = -(1/10)*length_dot*m_link_4*x_tug
    w238 = (1/10)*length*m_link_4*x_tug_dot
    w239 = -(1/10)*length_dot*m_link_3*x_tug
    w240 = (1/10)*length*m_link_3*x_tug_dot
    w241 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_link_1*x_tug_dot + m_link_10*x_tug_dot + m_link_2*x_tug_dot + m_link_3*x_tug_dot + m_link_4*x_tug_dot + m_link_5*x_tug_dot + m_link_6*x_tug_dot + m_link_7*x_tug_dot + m_link_8*x_tug_dot + m_link_9*x_tug_dot + m_stowed*x_tug_dot + m_tug*x_tug_dot + (w0 + dc_link_10*length_dot*m_link_10)*w1 + (w0 + w2 + dc_link_9*length_dot*m_link_9)*w3 + (w0 + w2 + w4 + dc_link_8*length_dot*m_link_8)*w5 + (w0 + w2 + w6 + w4 + dc_link_7*length_dot*m_link_7)*w7 + (w0 + w2 + w8 + w6 + w4 + dc_link_6*length_dot*m_link_6)*w9 + (w0 + w2 + w10 + w8 + w6 + w4 + dc_link_5*length_dot*m_link_5)*w11 + (w0 + w2 + w12 + w10 + w8 + w6 + w4 + dc_link_4*length_dot*m_link_4)*w13 + (w0 + w2 + w14 + w12 + w10 + w8 + w6 + w4 + dc_link_3*length_dot*m_link_3)*w15 + (w0 + w2 + w16 + w14 + w12 + w10 + w8 + w6 + w4 + dc_link_2*length_dot*m_link_2)*w17 + (w0 + w2 + (1/10)*length_dot*m_link_2 + w16 + w14 + w12 + w10 + w8 + w6 + w4 + dc_link_1*length_dot*m_link_1)*w18 - w19*w20 - w21*w22 - w23*w24 - w25*w26 - w27*w28 - w29*w30 - w31*w32 - w33*w34 - w35*w36 - w37*w38 - w39*w40,
        m_debris*y_tug_dot + m_link_1*y_tug_dot + m_link_10*y_tug_dot + m_link_2*y_tug_dot + m_link_3*y_tug_dot + m_link_4*y_tug_dot + m_link_5*y_tug_dot + m_link_6*y_tug_dot + m_link_7*y_tug_dot + m_link_8*y_tug_dot + m_link_9*y_tug_dot + m_stowed*y_tug_dot + m_tug*y_tug_dot + w19*w1 + w21*w3 + w23*w5 + w25*w7 + w27*w9 + w29*w11 + w31*w13 + w33*w15 + w35*w17 + w37*w18 + w39*w41 - (w42 - dc_link_10*length_dot*m_link_10)*w20 - (w42 + w43 - dc_link_9*length_dot*m_link_9)*w22 - (w42 + w43 + w44 - dc_link_8*length_dot*m_link_8)*w24 - (w42 + w43 + w45 + w44 - dc_link_7*length_dot*m_link_7)*w26 - (w42 + w43 + w46 + w45 + w44 - dc_link_6*length_dot*m_link_6)*w28 - (w42 + w43 + w47 + w46 + w45 + w44 - dc_link_5*length_dot*m_link_5)*w30 - (w42 + w43 + w48 + w47 + w46 + w45 + w44 - dc_link_4*length_dot*m_link_4)*w32 - (w42 + w43 + w49 + w48 + w47 + w46 + w45 + w44 - dc_link_3*length_dot*m_link_3)*w34 - (w42 + w43 + w50 + w49 + w48 + w47 + w46 + w45 + w44 - dc_link_2*length_dot*m_link_2)*w36 - (w42 + w43 - (1/10)*length_dot*m_link_2 + w50 + w49 + w48 + w47 + w46 + w45 + w44 - dc_link_1*length_dot*m_link_1)*w38,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_10_dot + J_link_1*phi_1_dot + J_link_10*phi_10_dot + J_link_2*phi_2_dot + J_link_3*phi_3_dot + J_link_4*phi_4_dot + J_link_5*phi_5_dot + J_link_6*phi_6_dot + J_link_7*phi_7_dot + J_link_8*phi_8_dot + J_link_9*phi_9_dot + J_tug*theta_tug_dot + (w51 + a_root*dc_link_10*length_dot*m_link_10)*ca.sin(w53) + ((1/10)*c_link_2*length_dot*m_link_2 - (1/10)*dc_link_2*length*length_dot*m_link_2)*ca.sin(w55) + w56*ca.sin(w58) + w56*ca.sin(w59) + w60*ca.sin(w62) + w60*ca.sin(w63) + w60*ca.sin(w64) + w65*ca.sin(w67) + w65*ca.sin(w68) + w65*ca.sin(w69) + w65*ca.sin(w70) + w71*ca.sin(w73) + w71*ca.sin(w74) + w71*ca.sin(w75) + w71*ca.sin(w76) + w71*ca.sin(w77) + w78*ca.sin(w80) + w78*ca.sin(w81) + w78*ca.sin(w82) + w78*ca.sin(w83) + w78*ca.sin(w84) + w78*ca.sin(w85) + w86*ca.sin(w88) + w86*ca.sin(w89) + w86*ca.sin(w90) + w86*ca.sin(w91) + w86*ca.sin(w92) + w86*ca.sin(w93) + w86*ca.sin(w94) + w95*ca.sin(w97) + w95*ca.sin(w98) + w95*ca.sin(w99) + w95*ca.sin(w100) + w95*ca.sin(w101) + w95*ca.sin(w102) + w95*ca.sin(w103) + w95*ca.sin(w104) + (w51 + w105 + a_root*dc_link_9*length_dot*m_link_9)*ca.sin(w106) + w107*ca.sin(w108) + (w51 + w105 + w109 + a_root*dc_link_8*length_dot*m_link_8)*ca.sin(w110) + (w51 + w105 + w111 + w109 + a_root*dc_link_7*length_dot*m_link_7)*ca.sin(w112) + (w51 + w105 + w113 + w111 + w109 + a_root*dc_link_6*length_dot*m_link_6)*ca.sin(w114) + (w116 + w117 + w118 + (1/10)*c_link_10*length*m_link_10*phi_1_dot + w119 + (1/10)*d_throat*length*m_debris*phi_1_dot)*ca.cos(w108) + (w116 + w120 + w118 + (1/10)*c_link_10*length*m_link_10*phi_2_dot + w119 + (1/10)*d_throat*length*m_debris*phi_2_dot)*ca.cos(w121) + (w116 + w122 + w118 + (1/10)*c_link_10*length*m_link_10*phi_3_dot + w119 + (1/10)*d_throat*length*m_debris*phi_3_dot)*ca.cos(w123) + (w116 + w124 + w118 + (1/10)*c_link_10*length*m_link_10*phi_4_dot + w119 + (1/10)*d_throat*length*m_debris*phi_4_dot)*ca.cos(w125) + (w116 + w126 + w118 + (1/10)*c_link_10*length*m_link_10*phi_5_dot + w119 + (1/10)*d_throat*length*m_debris*phi_5_dot)*ca.cos(w127) + (w116 + w128 + w118 + (1/10)*c_link_10*length*m_link_10*phi_6_dot + w119 + (1/10)*d_throat*length*m_debris*phi_6_dot)*ca.cos(w129) + (w116 + w130 + w118 + (1/10)*c_link_10*length*m_link_10*phi_7_dot + w119 + (1/10)*d_throat*length*m_debris*phi_7_dot)*ca.cos(w131) + (w116 + w132 + w118 + (1/10)*c_link_10*length*m_link_10*phi_8_dot + w119 + (1/10)*d_throat*length*m_debris*phi_8_dot)*ca.cos(w133) + (w116 + w134 + w118 + (1/10)*c_link_10*length*m_link_10*phi_9_dot + w119 + (1/10)*d_throat*length*m_debris*phi_9_dot)*ca.cos(w135) + (w117 + w134 + w136 + w137 + (1/10)*c_link_9*length*m_link_9*phi_1_dot + w138)*ca.cos(w97) + (w120 + w134 + w139 + w137 + (1/10)*c_link_9*length*m_link_9*phi_2_dot + w138)*ca.cos(w98) + (w122 + w134 + w140 + w137 + (1/10)*c_link_9*length*m_link_9*phi_3_dot + w138)*ca.cos(w99) + (w124 + w134 + w141 + w137 + (1/10)*c_link_9*length*m_link_9*phi_4_dot + w138)*ca.cos(w100) + (w126 + w134 + w142 + w137 + (1/10)*c_link_9*length*m_link_9*phi_5_dot + w138)*ca.cos(w101) + (w128 + w134 + w143 + w137 + (1/10)*c_link_9*length*m_link_9*phi_6_dot + w138)*ca.cos(w102) + (w130 + w134 + w144 + w137 + (1/10)*c_link_9*length*m_link_9*phi_7_dot + w138)*ca.cos(w103) + (w132 + w134 + w145 + w137 + (1/10)*c_link_9*length*m_link_9*phi_8_dot + w138)*ca.cos(w104) + (a_root*c_link_10*m_link_10*phi_10_dot + a_root*c_link_10*m_link_10*theta_tug_dot + a_root*d_throat*m_debris*phi_10_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_10_dot + w146)*ca.cos(w53) + (a_root*c_link_9*m_link_9*phi_9_dot + a_root*c_link_9*m_link_9*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_9_dot + w146 + (1/10)*a_root*length*m_link_10*phi_9_dot + w147)*ca.cos(w106) + (w51 + w105 + w148 + w113 + w111 + w109 + a_root*dc_link_5*length_dot*m_link_5)*ca.sin(w149) + (c_link_10*m_link_10*y_tug_dot + d_throat*m_debris*y_tug_dot + w150 + w151 + c_link_10*m_link_10*phi_10_dot*x_tug + d_throat*m_debris*phi_10_dot*x_tug - dc_link_10*length_dot*m_link_10*y_tug + (1/10)*length*m_debris*phi_10_dot*x_tug)*w1 + (w51 + w105 + w152 + w148 + w113 + w111 + w109 + a_root*dc_link_4*length_dot*m_link_4)*ca.sin(w153) + (w117 + w132 + w136 + w145 + w154 + w155 + (1/10)*c_link_8*length*m_link_8*phi_1_dot + w156)*ca.cos(w88) + (w120 + w132 + w139 + w145 + w157 + w155 + (1/10)*c_link_8*length*m_link_8*phi_2_dot + w156)*ca.cos(w89) + (w122 + w132 + w140 + w145 + w158 + w155 + (1/10)*c_link_8*length*m_link_8*phi_3_dot + w156)*ca.cos(w90) + (w124 + w132 + w141 + w145 + w159 + w155 + (1/10)*c_link_8*length*m_link_8*phi_4_dot + w156)*ca.cos(w91) + (w126 + w132 + w142 + w145 + w160 + w155 + (1/10)*c_link_8*length*m_link_8*phi_5_dot + w156)*ca.cos(w92) + (w128 + w132 + w143 + w145 + w161 + w155 + (1/10)*c_link_8*length*m_link_8*phi_6_dot + w156)*ca.cos(w93) + (w130 + w132 + w144 + w145 + w162 + w155 + (1/10)*c_link_8*length*m_link_8*phi_7_dot + w156)*ca.cos(w94) + (a_root*c_link_8*m_link_8*phi_8_dot + a_root*c_link_8*m_link_8*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_8_dot + w146 + (1/10)*a_root*length*m_link_10*phi_8_dot + w147 + (1/10)*a_root*length*m_link_9*phi_8_dot + w163)*ca.cos(w110) + (c_link_9*m_link_9*y_tug_dot + w150 + w164 + w151 + w165 + c_link_9*m_link_9*phi_9_dot*x_tug - dc_link_9*length_dot*m_link_9*y_tug + (1/10)*length*m_debris*phi_9_dot*x_tug + (1/10)*length*m_link_10*phi_9_dot*x_tug)*w3 + (w51 + w105 + w166 + w152 + w148 + w113 + w111 + w109 + a_root*dc_link_3*length_dot*m_link_3)*ca.sin(w167) + (w51 + w105 + w168 + w166 + w152 + w148 + w113 + w111 + w109 + a_root*dc_link_2*length_dot*m_link_2)*ca.sin(w169) + (w117 + w130 + w136 + w144 + w170 + w171 + w154 + w162 + (1/10)*c_link_7*length*m_link_7*phi_1_dot + w172)*ca.cos(w80) + (w120 + w130 + w139 + w144 + w173 + w171 + w157 + w162 + (1/10)*c_link_7*length*m_link_7*phi_2_dot + w172)*ca.cos(w81) + (w122 + w130 + w140 + w144 + w174 + w171 + w158 + w162 + (1/10)*c_link_7*length*m_link_7*phi_3_dot + w172)*ca.cos(w82) + (w124 + w130 + w141 + w144 + w175 + w171 + w159 + w162 + (1/10)*c_link_7*length*m_link_7*phi_4_dot + w172)*ca.cos(w83) + (w126 + w130 + w142 + w144 + w176 + w171 + w160 + w162 + (1/10)*c_link_7*length*m_link_7*phi_5_dot + w172)*ca.cos(w84) + (w128 + w130 + w143 + w144 + w177 + w171 + w161 + w162 + (1/10)*c_link_7*length*m_link_7*phi_6_dot + w172)*ca.cos(w85) + (a_root*c_link_7*m_link_7*phi_7_dot + a_root*c_link_7*m_link_7*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_7_dot + w146 + (1/10)*a_root*length*m_link_10*phi_7_dot + w147 + (1/10)*a_root*length*m_link_8*phi_7_dot + w178 + (1/10)*a_root*length*m_link_9*phi_7_dot + w163)*ca.cos(w112) + (w51 + w105 + (1/10)*a_root*length_dot*m_link_2 + w168 + w166 + w152 + w148 + w113 + w111 + w109 + a_root*dc_link_1*length_dot*m_link_1)*ca.sin(w179) + (c_link_8*m_link_8*y_tug_dot + w150 + w164 + w180 + w151 + w165 + w181 + c_link_8*m_link_8*phi_8_dot*x_tug - dc_link_8*length_dot*m_link_8*y_tug + (1/10)*length*m_debris*phi_8_dot*x_tug + (1/10)*length*m_link_10*phi_8_dot*x_tug + (1/10)*length*m_link_9*phi_8_dot*x_tug)*w5 + (w117 + w128 + w136 + w143 + w182 + w183 + w170 + w177 + w154 + w161 + (1/10)*c_link_6*length*m_link_6*phi_1_dot + w184)*ca.cos(w73) + (w120 + w128 + w139 + w143 + w185 + w183 + w173 + w177 + w157 + w161 + (1/10)*c_link_6*length*m_link_6*phi_2_dot + w184)*ca.cos(w74) + (w122 + w128 + w140 + w143 + w186 + w183 + w174 + w177 + w158 + w161 + (1/10)*c_link_6*length*m_link_6*phi_3_dot + w184)*ca.cos(w75) + (w124 + w128 + w141 + w143 + w187 + w183 + w175 + w177 + w159 + w161 + (1/10)*c_link_6*length*m_link_6*phi_4_dot + w184)*ca.cos(w76) + (w126 + w128 + w142 + w143 + w188 + w183 + w176 + w177 + w160 + w161 + (1/10)*c_link_6*length*m_link_6*phi_5_dot + w184)*ca.cos(w77) + (a_root*c_link_6*m_link_6*phi_6_dot + a_root*c_link_6*m_link_6*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_6_dot + w146 + (1/10)*a_root*length*m_link_10*phi_6_dot + w147 + (1/10)*a_root*length*m_link_7*phi_6_dot + w189 + (1/10)*a_root*length*m_link_8*phi_6_dot + w178 + (1/10)*a_root*length*m_link_9*phi_6_dot + w163)*ca.cos(w114) + (w117 + w126 + w136 + w142 + w190 + w191 + w182 + w188 + w170 + w176 + w154 + w160 + (1/10)*c_link_5*length*m_link_5*phi_1_dot + w192)*ca.cos(w67) + (w120 + w126 + w139 + w142 + w193 + w191 + w185 + w188 + w173 + w176 + w157 + w160 + (1/10)*c_link_5*length*m_link_5*phi_2_dot + w192)*ca.cos(w68) + (w122 + w126 + w140 + w142 + w194 + w191 + w186 + w188 + w174 + w176 + w158 + w160 + (1/10)*c_link_5*length*m_link_5*phi_3_dot + w192)*ca.cos(w69) + (w124 + w126 + w141 + w142 + w195 + w191 + w187 + w188 + w175 + w176 + w159 + w160 + (1/10)*c_link_5*length*m_link_5*phi_4_dot + w192)*ca.cos(w70) + (a_root*c_link_5*m_link_5*phi_5_dot + a_root*c_link_5*m_link_5*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_5_dot + w146 + (1/10)*a_root*length*m_link_10*phi_5_dot + w147 + (1/10)*a_root*length*m_link_6*phi_5_dot + w196 + (1/10)*a_root*length*m_link_7*phi_5_dot + w189 + (1/10)*a_root*length*m_link_8*phi_5_dot + w178 + (1/10)*a_root*length*m_link_9*phi_5_dot + w163)*ca.cos(w149) + (c_link_7*m_link_7*y_tug_dot + w150 + w164 + w197 + w180 + w151 + w165 + w198 + w181 + c_link_7*m_link_7*phi_7_dot*x_tug - dc_link_7*length_dot*m_link_7*y_tug + (1/10)*length*m_debris*phi_7_dot*x_tug + (1/10)*length*m_link_10*phi_7_dot*x_tug + (1/10)*length*m_link_8*phi_7_dot*x_tug + (1/10)*length*m_link_9*phi_7_dot*x_tug)*w7 + (w117 + w124 + w136 + w141 + w199 + w200 + w190 + w195 + w182 + w187 + w170 + w175 + w154 + w159 + (1/10)*c_link_4*length*m_link_4*phi_1_dot + w201)*ca.cos(w62) + (w120 + w124 + w139 + w141 + w202 + w200 + w193 + w195 + w185 + w187 + w173 + w175 + w157 + w159 + (1/10)*c_link_4*length*m_link_4*phi_2_dot + w201)*ca.cos(w63) + (w122 + w124 + w140 + w141 + w203 + w200 + w194 + w195 + w186 + w187 + w174 + w175 + w158 + w159 + (1/10)*c_link_4*length*m_link_4*phi_3_dot + w201)*ca.cos(w64) + (a_root*c_link_4*m_link_4*phi_4_dot + a_root*c_link_4*m_link_4*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_4_dot + w146 + (1/10)*a_root*length*m_link_10*phi_4_dot + w147 + (1/10)*a_root*length*m_link_5*phi_4_dot + w204 + (1/10)*a_root*length*m_link_6*phi_4_dot + w196 + (1/10)*a_root*length*m_link_7*phi_4_dot + w189 + (1/10)*a_root*length*m_link_8*phi_4_dot + w178 + (1/10)*a_root*length*m_link_9*phi_4_dot + w163)*ca.cos(w153) + (c_link_6*m_link_6*y_tug_dot + w150 + w164 + w205 + w197 + w180 + w151 + w165 + w206 + w198 + w181 + c_link_6*m_link_6*phi_6_dot*x_tug - dc_link_6*length_dot*m_link_6*y_tug + (1/10)*length*m_debris*phi_6_dot*x_tug + (1/10)*length*m_link_10*phi_6_dot*x_tug + (1/10)*length*m_link_7*phi_6_dot*x_tug + (1/10)*length*m_link_8*phi_6_dot*x_tug + (1/10)*length*m_link_9*phi_6_dot*x_tug)*w9 + (w117 + w122 + w136 + w140 + w207 + w208 + w199 + w203 + w190 + w194 + w182 + w186 + w170 + w174 + w154 + w158 + (1/10)*c_link_3*length*m_link_3*phi_1_dot + w209)*ca.cos(w58) + (w120 + w122 + w139 + w140 + w210 + w208 + w202 + w203 + w193 + w194 + w185 + w186 + w173 + w174 + w157 + w158 + (1/10)*c_link_3*length*m_link_3*phi_2_dot + w209)*ca.cos(w59) + (a_root*c_link_3*m_link_3*phi_3_dot + a_root*c_link_3*m_link_3*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_3_dot + w146 + (1/10)*a_root*length*m_link_10*phi_3_dot + w147 + (1/10)*a_root*length*m_link_4*phi_3_dot + w211 + (1/10)*a_root*length*m_link_5*phi_3_dot + w204 + (1/10)*a_root*length*m_link_6*phi_3_dot + w196 + (1/10)*a_root*length*m_link_7*phi_3_dot + w189 + (1/10)*a_root*length*m_link_8*phi_3_dot + w178 + (1/10)*a_root*length*m_link_9*phi_3_dot + w163)*ca.cos(w167) + (w117 + w120 + w136 + w139 + w212 + w213 + w207 + w210 + w199 + w202 + w190 + w193 + w182 + w185 + w170 + w173 + w154 + w157 + (1/10)*c_link_2*length*m_link_2*phi_1_dot + (1/10)*c_link_2*length*m_link_2*phi_2_dot)*ca.cos(w55) + (a_root*c_link_2*m_link_2*phi_2_dot + a_root*c_link_2*m_link_2*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_2_dot + w146 + (1/10)*a_root*length*m_link_10*phi_2_dot + w147 + (1/10)*a_root*length*m_link_3*phi_2_dot + w214 + (1/10)*a_root*length*m_link_4*phi_2_dot + w211 + (1/10)*a_root*length*m_link_5*phi_2_dot + w204 + (1/10)*a_root*length*m_link_6*phi_2_dot + w196 + (1/10)*a_root*length*m_link_7*phi_2_dot + w189 + (1/10)*a_root*length*m_link_8*phi_2_dot + w178 + (1/10)*a_root*length*m_link_9*phi_2_dot + w163)*ca.cos(w169) + (c_link_5*m_link_5*y_tug_dot + w150 + w164 + w215 + w205 + w197 + w180 + w151 + w165 + w216 + w206 + w198 + w181 + c_link_5*m_link_5*phi_5_dot*x_tug - dc_link_5*length_dot*m_link_5*y_tug + (1/10)*length*m_debris*phi_5_dot*x_tug + (1/10)*length*m_link_10*phi_5_dot*x_tug + (1/10)*length*m_link_6*phi_5_dot*x_tug + (1/10)*length*m_link_7*phi_5_dot*x_tug + (1/10)*length*m_link_8*phi_5_dot*x_tug + (1/10)*length*m_link_9*phi_5_dot*x_tug)*w11 + (a_root*c_link_1*m_link_1*phi_1_dot + a_root*c_link_1*m_link_1*theta_tug_dot + (1/10)*a_root*length*m_debris*phi_1_dot + w146 + (1/10)*a_root*length*m_link_10*phi_1_dot + w147 + (1/10)*a_root*length*m_link_2*phi_1_dot + (1/10)*a_root*length*m_link_2*theta_tug_dot + (1/10)*a_root*length*m_link_3*phi_1_dot + w214 + (1/10)*a_root*length*m_link_4*phi_1_dot + w211 + (1/10)*a_root*length*m_link_5*phi_1_dot + w204 + (1/10)*a_root*length*m_link_6*phi_1_dot + w196 + (1/10)*a_root*length*m_link_7*phi_1_dot + w189 + (1/10)*a_root*length*m_link_8*phi_1_dot + w178 + (1/10)*a_root*length*m_link_9*phi_1_dot + w163)*ca.cos(w179) + (a_root*m_debris*y_tug_dot + a_root*m_link_1*y_tug_dot + a_root*m_link_10*y_tug_dot + a_root*m_link_2*y_tug_dot + a_root*m_link_3*y_tug_dot + a_root*m_link_4*y_tug_dot + a_root*m_link_5*y_tug_dot + a_root*m_link_6*y_tug_dot + a_root*m_link_7*y_tug_dot + a_root*m_link_8*y_tug_dot + a_root*m_link_9*y_tug_dot + a_root*m_stowed*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*m_link_1*theta_tug_dot*x_tug + a_root*m_link_10*theta_tug_dot*x_tug + a_root*m_link_2*theta_tug_dot*x_tug + a_root*m_link_3*theta_tug_dot*x_tug + a_root*m_link_4*theta_tug_dot*x_tug + a_root*m_link_5*theta_tug_dot*x_tug + a_root*m_link_6*theta_tug_dot*x_tug + a_root*m_link_7*theta_tug_dot*x_tug + a_root*m_link_8*theta_tug_dot*x_tug + a_root*m_link_9*theta_tug_dot*x_tug + a_root*m_stowed*theta_tug_dot*x_tug)*w41 + (c_link_4*m_link_4*y_tug_dot + w150 + w164 + w217 + w215 + w205 + w197 + w180 + w151 + w165 + w218 + w216 + w206 + w198 + w181 + c_link_4*m_link_4*phi_4_dot*x_tug - dc_link_4*length_dot*m_link_4*y_tug + (1/10)*length*m_debris*phi_4_dot*x_tug + (1/10)*length*m_link_10*phi_4_dot*x_tug + (1/10)*length*m_link_5*phi_4_dot*x_tug + (1/10)*length*m_link_6*phi_4_dot*x_tug + (1/10)*length*m_link_7*phi_4_dot*x_tug + (1/10)*length*m_link_8*phi_4_dot*x_tug + (1/10)*length*m_link_9*phi_4_dot*x_tug)*w13 + (c_link_3*m_link_3*y_tug_dot + w150 + w164 + w219 + w217 + w215 + w205 + w197 + w180 + w151 + w165 + w220 + w218 + w216 + w206 + w198 + w181 + c_link_3*m_link_3*phi_3_dot*x_tug - dc_link_3*length_dot*m_link_3*y_tug + (1/10)*length*m_debris*phi_3_dot*x_tug + (1/10)*length*m_link_10*phi_3_dot*x_tug + (1/10)*length*m_link_4*phi_3_dot*x_tug + (1/10)*length*m_link_5*phi_3_dot*x_tug + (1/10)*length*m_link_6*phi_3_dot*x_tug + (1/10)*length*m_link_7*phi_3_dot*x_tug + (1/10)*length*m_link_8*phi_3_dot*x_tug + (1/10)*length*m_link_9*phi_3_dot*x_tug)*w15 + (c_link_2*m_link_2*y_tug_dot + w150 + w164 + w221 + w219 + w217 + w215 + w205 + w197 + w180 + w151 + w165 + w222 + w220 + w218 + w216 + w206 + w198 + w181 + c_link_2*m_link_2*phi_2_dot*x_tug - dc_link_2*length_dot*m_link_2*y_tug + (1/10)*length*m_debris*phi_2_dot*x_tug + (1/10)*length*m_link_10*phi_2_dot*x_tug + (1/10)*length*m_link_3*phi_2_dot*x_tug + (1/10)*length*m_link_4*phi_2_dot*x_tug + (1/10)*length*m_link_5*phi_2_dot*x_tug + (1/10)*length*m_link_6*phi_2_dot*x_tug + (1/10)*length*m_link_7*phi_2_dot*x_tug + (1/10)*length*m_link_8*phi_2_dot*x_tug + (1/10)*length*m_link_9*phi_2_dot*x_tug)*w17 + (c_link_1*m_link_1*y_tug_dot + w150 + w164 - (1/10)*length_dot*m_link_2*y_tug + w221 + w219 + w217 + w215 + w205 + w197 + w180 + w151 + w165 + (1/10)*length*m_link_2*y_tug_dot + w222 + w220 + w218 + w216 + w206 + w198 + w181 + c_link_1*m_link_1*phi_1_dot*x_tug - dc_link_1*length_dot*m_link_1*y_tug + (1/10)*length*m_debris*phi_1_dot*x_tug + (1/10)*length*m_link_10*phi_1_dot*x_tug + (1/10)*length*m_link_2*phi_1_dot*x_tug + (1/10)*length*m_link_3*phi_1_dot*x_tug + (1/10)*length*m_link_4*phi_1_dot*x_tug + (1/10)*length*m_link_5*phi_1_dot*x_tug + (1/10)*length*m_link_6*phi_1_dot*x_tug + (1/10)*length*m_link_7*phi_1_dot*x_tug + (1/10)*length*m_link_8*phi_1_dot*x_tug + (1/10)*length*m_link_9*phi_1_dot*x_tug)*w18 - w107*ca.sin(w121) - w107*ca.sin(w123) - w107*ca.sin(w125) - w107*ca.sin(w127) - w107*ca.sin(w129) - w107*ca.sin(w131) - w107*ca.sin(w133) - w107*ca.sin(w135) - (c_link_10*m_link_10*x_tug_dot + d_throat*m_debris*x_tug_dot + w223 + w224 - c_link_10*m_link_10*phi_10_dot*y_tug - d_throat*m_debris*phi_10_dot*y_tug - dc_link_10*length_dot*m_link_10*x_tug - (1/10)*length*m_debris*phi_10_dot*y_tug)*w20 - (c_link_9*m_link_9*x_tug_dot + w223 + w225 + w224 + w226 - c_link_9*m_link_9*phi_9_dot*y_tug - dc_link_9*length_dot*m_link_9*x_tug - (1/10)*length*m_debris*phi_9_dot*y_tug - (1/10)*length*m_link_10*phi_9_dot*y_tug)*w22 - (c_link_8*m_link_8*x_tug_dot + w223 + w225 + w227 + w224 + w226 + w228 - c_link_8*m_link_8*phi_8_dot*y_tug - dc_link_8*length_dot*m_link_8*x_tug - (1/10)*length*m_debris*phi_8_dot*y_tug - (1/10)*length*m_link_10*phi_8_dot*y_tug - (1/10)*length*m_link_9*phi_8_dot*y_tug)*w24 - (c_link_7*m_link_7*x_tug_dot + w223 + w225 + w229 + w227 + w224 + w226 + w230 + w228 - c_link_7*m_link_7*phi_7_dot*y_tug - dc_link_7*length_dot*m_link_7*x_tug - (1/10)*length*m_debris*phi_7_dot*y_tug - (1/10)*length*m_link_10*phi_7_dot*y_tug - (1/10)*length*m_link_8*phi_7_dot*y_tug - (1/10)*length*m_link_9*phi_7_dot*y_tug)*w26 - (c_link_6*m_link_6*x_tug_dot + w223 + w225 + w231 + w229 + w227 + w224 + w226 + w232 + w230 + w228 - c_link_6*m_link_6*phi_6_dot*y_tug - dc_link_6*length_dot*m_link_6*x_tug - (1/10)*length*m_debris*phi_6_dot*y_tug - (1/10)*length*m_link_10*phi_6_dot*y_tug - (1/10)*length*m_link_7*phi_6_dot*y_tug - (1/10)*length*m_link_8*phi_6_dot*y_tug - (1/10)*length*m_link_9*phi_6_dot*y_tug)*w28 - (c_link_5*m_link_5*x_tug_dot + w223 + w225 + w233 + w231 + w229 + w227 + w224 + w226 + w234 + w232 + w230 + w228 - c_link_5*m_link_5*phi_5_dot*y_tug - dc_link_5*length_dot*m_link_5*x_tug - (1/10)*length*m_debris*phi_5_dot*y_tug - (1/10)*length*m_link_10*phi_5_dot*y_tug - (1/10)*length*m_link_6*phi_5_dot*y_tug - (1/10)*length*m_link_7*phi_5_dot*y_tug - (1/10)*length*m_link_8*phi_5_dot*y_tug - (1/10)*length*m_link_9*phi_5_dot*y_tug)*w30 - (a_root*m_debris*x_tug_dot + a_root*m_link_1*x_tug_dot + a_root*m_link_10*x_tug_dot + a_root*m_link_2*x_tug_dot + a_root*m_link_3*x_tug_dot + a_root*m_link_4*x_tug_dot + a_root*m_link_5*x_tug_dot + a_root*m_link_6*x_tug_dot + a_root*m_link_7*x_tug_dot + a_root*m_link_8*x_tug_dot + a_root*m_link_9*x_tug_dot + a_root*m_stowed*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*m_link_1*theta_tug_dot*y_tug - a_root*m_link_10*theta_tug_dot*y_tug - a_root*m_link_2*theta_tug_dot*y_tug - a_root*m_link_3*theta_tug_dot*y_tug - a_root*m_link_4*theta_tug_dot*y_tug - a_root*m_link_5*theta_tug_dot*y_tug - a_root*m_link_6*theta_tug_dot*y_tug - a_root*m_link_7*theta_tug_dot*y_tug - a_root*m_link_8*theta_tug_dot*y_tug - a_root*m_link_9*theta_tug_dot*y_tug - a_root*m_stowed*theta_tug_dot*y_tug)*w40 - (c_link_4*m_link_4*x_tug_dot + w223 + w225 + w235 + w233 + w231 + w229 + w227 + w224 + w226 + w236 + w234 + w232 + w230 + w228 - c_link_4*m_link_4*phi_4_dot*y_tug - dc_link_4*length_dot*m_link_4*x_tug - (1/10)*length*m_debris*phi_4_dot*y_tug - (1/10)*length*m_link_10*phi_4_dot*y_tug - (1/10)*length*m_link_5*phi_4_dot*y_tug - (1/10)*length*m_link_6*phi_4_dot*y_tug - (1/10)*length*m_link_7*phi_4_dot*y_tug - (1/10)*length*m_link_8*phi_4_dot*y_tug - (1/10)*length*m_link_9*phi_4_dot*y_tug)*w32 - (c_link_3*m_link_3*x_tug_dot + w223 + w225 + w237 + w235 + w233 + w231 + w229 + w227 + w224 + w226 + w238 + w236 + w234 + w232 + w230 + w228 - c_link_3*m_link_3*phi_3_dot*y_tug - dc_link_3*length_dot*m_link_3*x_tug - (1/10)*length*m_debris*phi_3_dot*y_tug - (1/10)*length*m_link_10*phi_3_dot*y_tug - (1/10)*length*m_link_4*phi_3_dot*y_tug - (1/10)*length*m_link_5*phi_3_dot*y_tug - (1/10)*length*m_link_6*phi_3_dot*y_tug - (1/10)*length*m_link_7*phi_3_dot*y_tug - (1/10)*length*m_link_8*phi_3_dot*y_tug - (1/10)*length*m_link_9*phi_3_dot*y_tug)*w34 - (c_link_2*m_link_2*x_tug_dot + w223 + w225 + w239 + w237 + w235 + w233 + w231 + w229 + w227 + w224 + w226 + w240 + w238 + w236 + w234 + w232 + w230 + w228 - c_link_2*m_link_2*phi_2_dot*y_tug - dc_link_2*length_dot*m_link_2*x_tug - (1/10)*length*m_debris*phi_2_dot*y_tug - (1/10)*length*m_link_10*phi_2_dot*y_tug - (1/10)*length*m_link_3*phi_2_dot*y_tug - (1/10)*length*m_link_4*phi_2_dot*y_tug - (1/10)*length*m_link_5*phi_2_dot*y_tug - (1/10)*length*m_link_6*phi_2_dot*y_tug - (1/10)*length*m_link_7*phi_2_dot*y_tug - (1/10)*length*m_link_8*phi_2_dot*y_tug - (1/10)*length*m_link_9*phi_2_dot*y_tug)*w36 - (c_link_1*m_link_1*x_tug_dot + w223 + w225 - (1/10)*length_dot*m_link_2*x_tug + w239 + w237 + w235 + w233 + w231 + w229 + w227 + w224 + w226 + (1/10)*length*m_link_2*x_tug_dot + w240 + w238 + w236 + w234 + w232 + w230 + w228 - c_link_1*m_link_1*phi_1_dot*y_tug - dc_link_1*length_dot*m_link_1*x_tug - (1/10)*length*m_debris*phi_1_dot*y_tug - (1/10)*length*m_link_10*phi_1_dot*y_tug - (1/10)*length*m_link_2*phi_1_dot*y_tug - (1/10)*length*m_link_3*phi_1_dot*y_tug - (1/10)*length*m_link_4*phi_1_dot*y_tug - (1/10)*length*m_link_5*phi_1_dot*y_tug - (1/10)*length*m_link_6*phi_1_dot*y_tug - (1/10)*length*m_link_7*phi_1_dot*y_tug - (1/10)*length*m_link_8*phi_1_dot*y_tug - (1/10)*length*m_link_9*phi_1_dot*y_tug)*w38 + m_debris*phi_10_dot*(d_throat**2) + m_debris*theta_tug_dot*w241 + m_debris*x_tug*y_tug_dot + m_link_1*phi_1_dot*(c_link_1**2) + m_link_1*theta_tug_dot*w241 + m_link_1*x_tug*y_tug_dot + m_link_10*phi_10_dot*(c_link_10**2) + m_link_10*theta_tug_dot*w241 + m_link_10*x_tug*y_tug_dot + m_link_2*phi_2_dot*(c_link_2**2) + m_link_2*theta_tug_dot*w241 + m_link_2*x_tug*y_tug_dot + m_link_3*phi_3_dot*(c_link_3**2) + m_link_3*theta_tug_dot*w241 + m_link_3*x_tug*y_tug_dot + m_link_4*phi_4_dot*(c_link_4**2) + m_link_4*theta_tug_dot*w241 + m_link_4*x_tug*y_tug_dot + m_link_5*phi_5_dot*(c_link_5**2) + m_link_5*theta_tug_dot*w241 + m_link_5*x_tug*y_tug_dot + m_link_6*phi_6_dot*(c_link_6**2) + m_link_6*theta_tug_dot*w241 + m_link_6*x_tug*y_tug_dot + m_link_7*phi_7_dot*(c_link_7**2) + m_link_7*theta_tug_dot*w241 + m_link_7*x_tug*y_tug_dot + m_link_8*phi_8_dot*(c_link_8**2) + m_link_8*theta_tug_dot*w241 + m_link_8*x_tug*y_tug_dot + m_link_9*phi_9_dot*(c_link_9**2) + m_link_9*theta_tug_dot*w241 + m_link_9*x_tug*y_tug_dot + m_stowed*theta_tug_dot*w241 + m_stowed*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_link_1*x_tug_dot*y_tug - m_link_10*x_tug_dot*y_tug - m_link_2*x_tug_dot*y_tug - m_link_3*x_tug_dot*y_tug - m_link_4*x_tug_dot*y_tug - m_link_5*x_tug_dot*y_tug - m_link_6*x_tug_dot*y_tug - m_link_7*x_tug_dot*y_tug - m_link_8*x_tug_dot*y_tug - m_link_9*x_tug_dot*y_tug - m_stowed*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w116 + w117 + w120 + w122 + w124 + w126 + w128 + w130 + w132 + w134 + w136 + w139 + w140 + w141 + w142 + w143 + w144 + w145 + w137 + (1/100)*m_link_2*phi_1_dot*w115 + w212 + w213 + w207 + w210 + w208 + w199 + w202 + w203 + w200 + w190 + w193 + w194 + w195 + w191 + w182 + w185 + w186 + w187 + w188 + w183 + w170 + w173 + w174 + w175 + w176 + w177 + w171 + w154 + w157 + w158 + w159 + w160 + w161 + w162 + w155 + (1/5)*d_throat*length*m_debris*phi_10_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_stowed + m_tug
    w1 = 1/w0
    w2 = (1/10)*length*m_debris
    w3 = ca.cos(phi_10)
    w4 = (1/10)*length*m_link_10
    w5 = ca.cos(phi_9)
    w6 = (1/10)*length*m_link_9
    w7 = ca.cos(phi_8)
    w8 = (1/10)*length*m_link_8
    w9 = ca.cos(phi_7)
    w10 = (1/10)*length*m_link_7
    w11 = ca.cos(phi_6)
    w12 = (1/10)*length*m_link_6
    w13 = ca.cos(phi_5)
    w14 = (1/10)*length*m_link_5
    w15 = ca.cos(phi_4)
    w16 = (1/10)*length*m_link_4
    w17 = ca.cos(phi_3)
    w18 = (1/10)*length*m_link_3
    w19 = ca.cos(phi_2)
    w20 = ca.cos(phi_1)
    w21 = ca.cos(theta_tug)
    w22 = -(1/10)*length*m_debris
    w23 = ca.sin(phi_10)
    w24 = -(1/10)*length*m_link_10
    w25 = ca.sin(phi_9)
    w26 = -(1/10)*length*m_link_9
    w27 = ca.sin(phi_8)
    w28 = -(1/10)*length*m_link_8
    w29 = ca.sin(phi_7)
    w30 = -(1/10)*length*m_link_7
    w31 = ca.sin(phi_6)
    w32 = -(1/10)*length*m_link_6
    w33 = ca.sin(phi_5)
    w34 = -(1/10)*length*m_link_5
    w35 = ca.sin(phi_4)
    w36 = -(1/10)*length*m_link_4
    w37 = ca.sin(phi_3)
    w38 = -(1/10)*length*m_link_3
    w39 = ca.sin(phi_2)
    w40 = ca.sin(phi_1)
    w41 = ca.sin(theta_tug)
    w42 = a_root**2
    w43 = x_tug**2
    w44 = y_tug**2
    w45 = length**2
    w46 = (1/50)*m_debris*w45
    w47 = (1/50)*m_link_10*w45
    w48 = w46 + w47 + (1/5)*c_link_9*length*m_link_9
    w49 = -phi_9
    w50 = (1/5)*d_throat*length*m_debris
    w51 = w46 + (1/5)*c_link_10*length*m_link_10 + w50
    w52 = -phi_2
    w53 = -phi_3
    w54 = -phi_4
    w55 = -phi_5
    w56 = -phi_6
    w57 = -phi_7
    w58 = -phi_8
    w59 = (1/5)*a_root*length*m_debris
    w60 = -theta_tug
    w61 = (1/5)*a_root*length*m_link_10
    w62 = (1/5)*length*m_debris*x_tug
    w63 = (1/5)*length*m_link_10*x_tug
    w64 = (1/50)*m_link_9*w45
    w65 = w46 + w47 + w64 + (1/5)*c_link_8*length*m_link_8
    w66 = (1/5)*a_root*length*m_link_9
    w67 = (1/5)*length*m_link_9*x_tug
    w68 = (1/50)*m_link_8*w45
    w69 = w46 + w47 + w68 + w64 + (1/5)*c_link_7*length*m_link_7
    w70 = (1/5)*a_root*length*m_link_8
    w71 = (1/5)*length*m_link_8*x_tug
    w72 = (1/50)*m_link_7*w45
    w73 = w46 + w47 + w72 + w68 + w64 + (1/5)*c_link_6*length*m_link_6
    w74 = (1/5)*a_root*length*m_link_7
    w75 = (1/5)*length*m_link_7*x_tug
    w76 = (1/50)*m_link_6*w45
    w77 = w46 + w47 + w76 + w72 + w68 + w64 + (1/5)*c_link_5*length*m_link_5
    w78 = (1/5)*a_root*length*m_link_6
    w79 = (1/5)*length*m_link_6*x_tug
    w80 = (1/50)*m_link_5*w45
    w81 = w46 + w47 + w80 + w76 + w72 + w68 + w64 + (1/5)*c_link_4*length*m_link_4
    w82 = (1/5)*a_root*length*m_link_5
    w83 = (1/5)*length*m_link_5*x_tug
    w84 = (1/50)*m_link_4*w45
    w85 = w46 + w47 + w84 + w80 + w76 + w72 + w68 + w64 + (1/5)*c_link_3*length*m_link_3
    w86 = (1/5)*a_root*length*m_link_4
    w87 = (1/5)*length*m_link_4*x_tug
    w88 = (1/50)*m_link_3*w45
    w89 = (1/5)*a_root*length*m_link_3
    w90 = (1/5)*length*m_link_3*x_tug
    w91 = -(1/5)*length*m_debris*y_tug
    w92 = -(1/5)*length*m_link_10*y_tug
    w93 = -(1/5)*length*m_link_9*y_tug
    w94 = -(1/5)*length*m_link_8*y_tug
    w95 = -(1/5)*length*m_link_7*y_tug
    w96 = -(1/5)*length*m_link_6*y_tug
    w97 = -(1/5)*length*m_link_5*y_tug
    w98 = -(1/5)*length*m_link_4*y_tug
    w99 = -(1/5)*length*m_link_3*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_link_1*x_tug + m_link_10*x_tug + m_link_2*x_tug + m_link_3*x_tug + m_link_4*x_tug + m_link_5*x_tug + m_link_6*x_tug + m_link_7*x_tug + m_link_8*x_tug + m_link_9*x_tug + m_stowed*x_tug + m_tug*x_tug + (c_link_10*m_link_10 + d_throat*m_debris + w2)*w3 + (c_link_9*m_link_9 + w2 + w4)*w5 + (c_link_8*m_link_8 + w2 + w4 + w6)*w7 + (c_link_7*m_link_7 + w2 + w4 + w8 + w6)*w9 + (c_link_6*m_link_6 + w2 + w4 + w10 + w8 + w6)*w11 + (c_link_5*m_link_5 + w2 + w4 + w12 + w10 + w8 + w6)*w13 + (c_link_4*m_link_4 + w2 + w4 + w14 + w12 + w10 + w8 + w6)*w15 + (c_link_3*m_link_3 + w2 + w4 + w16 + w14 + w12 + w10 + w8 + w6)*w17 + (c_link_2*m_link_2 + w2 + w4 + w18 + w16 + w14 + w12 + w10 + w8 + w6)*w19 + (c_link_1*m_link_1 + w2 + w4 + (1/10)*length*m_link_2 + w18 + w16 + w14 + w12 + w10 + w8 + w6)*w20 + (a_root*m_debris + a_root*m_link_1 + a_root*m_link_10 + a_root*m_link_2 + a_root*m_link_3 + a_root*m_link_4 + a_root*m_link_5 + a_root*m_link_6 + a_root*m_link_7 + a_root*m_link_8 + a_root*m_link_9 + a_root*m_stowed)*w21),
        w1*(m_debris*y_tug + m_link_1*y_tug + m_link_10*y_tug + m_link_2*y_tug + m_link_3*y_tug + m_link_4*y_tug + m_link_5*y_tug + m_link_6*y_tug + m_link_7*y_tug + m_link_8*y_tug + m_link_9*y_tug + m_stowed*y_tug + m_tug*y_tug - (-c_link_10*m_link_10 - d_throat*m_debris + w22)*w23 - (-c_link_9*m_link_9 + w22 + w24)*w25 - (-c_link_8*m_link_8 + w22 + w24 + w26)*w27 - (-c_link_7*m_link_7 + w22 + w24 + w28 + w26)*w29 - (-c_link_6*m_link_6 + w22 + w24 + w30 + w28 + w26)*w31 - (-c_link_5*m_link_5 + w22 + w24 + w32 + w30 + w28 + w26)*w33 - (-c_link_4*m_link_4 + w22 + w24 + w34 + w32 + w30 + w28 + w26)*w35 - (-c_link_3*m_link_3 + w22 + w24 + w36 + w34 + w32 + w30 + w28 + w26)*w37 - (-c_link_2*m_link_2 + w22 + w24 + w38 + w36 + w34 + w32 + w30 + w28 + w26)*w39 - (-c_link_1*m_link_1 + w22 + w24 - (1/10)*length*m_link_2 + w38 + w36 + w34 + w32 + w30 + w28 + w26)*w40 - (-a_root*m_debris - a_root*m_link_1 - a_root*m_link_10 - a_root*m_link_2 - a_root*m_link_3 - a_root*m_link_4 - a_root*m_link_5 - a_root*m_link_6 - a_root*m_link_7 - a_root*m_link_8 - a_root*m_link_9 - a_root*m_stowed)*w41),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_link_1 + J_link_10 + J_link_2 + J_link_3 + J_link_4 + J_link_5 + J_link_6 + J_link_7 + J_link_8 + J_link_9 + J_tug + m_debris*w42 + m_debris*(d_throat**2) + m_debris*w43 + m_debris*w44 + m_link_1*w42 + m_link_1*(c_link_1**2) + m_link_1*w43 + m_link_1*w44 + m_link_10*w42 + m_link_10*(c_link_10**2) + m_link_10*w43 + m_link_10*w44 + m_link_2*w42 + m_link_2*(c_link_2**2) + m_link_2*w43 + m_link_2*w44 + m_link_3*w42 + m_link_3*(c_link_3**2) + m_link_3*w43 + m_link_3*w44 + m_link_4*w42 + m_link_4*(c_link_4**2) + m_link_4*w43 + m_link_4*w44 + m_link_5*w42 + m_link_5*(c_link_5**2) + m_link_5*w43 + m_link_5*w44 + m_link_6*w42 + m_link_6*(c_link_6**2) + m_link_6*w43 + m_link_6*w44 + m_link_7*w42 + m_link_7*(c_link_7**2) + m_link_7*w43 + m_link_7*w44 + m_link_8*w42 + m_link_8*(c_link_8**2) + m_link_8*w43 + m_link_8*w44 + m_link_9*w42 + m_link_9*(c_link_9**2) + m_link_9*w43 + m_link_9*w44 + m_stowed*w42 + m_stowed*w43 + m_stowed*w44 + m_tug*w43 + m_tug*w44 + w48*ca.cos(phi_1 + w49) + w48*ca.cos(phi_2 + w49) + w48*ca.cos(phi_3 + w49) + w48*ca.cos(phi_4 + w49) + w48*ca.cos(phi_5 + w49) + w48*ca.cos(phi_6 + w49) + w48*ca.cos(phi_7 + w49) + w48*ca.cos(phi_8 + w49) + w51*ca.cos(phi_1 - phi_10) + w51*ca.cos(phi_10 + w52) + w51*ca.cos(phi_10 + w53) + w51*ca.cos(phi_10 + w54) + w51*ca.cos(phi_10 + w55) + w51*ca.cos(phi_10 + w56) + w51*ca.cos(phi_10 + w57) + w51*ca.cos(phi_10 + w58) + w51*ca.cos(phi_10 + w49) + (2*a_root*c_link_10*m_link_10 + 2*a_root*d_throat*m_debris + w59)*ca.cos(phi_10 + w60) + (2*a_root*c_link_9*m_link_9 + w59 + w61)*ca.cos(phi_9 + w60) + (2*c_link_10*m_link_10*x_tug + 2*d_throat*m_debris*x_tug + w62)*w3 + (2*c_link_9*m_link_9*x_tug + w62 + w63)*w5 + w65*ca.cos(phi_1 + w58) + w65*ca.cos(phi_2 + w58) + w65*ca.cos(phi_3 + w58) + w65*ca.cos(phi_4 + w58) + w65*ca.cos(phi_5 + w58) + w65*ca.cos(phi_6 + w58) + w65*ca.cos(phi_7 + w58) + (2*a_root*c_link_8*m_link_8 + w59 + w61 + w66)*ca.cos(phi_8 + w60) + (2*c_link_8*m_link_8*x_tug + w62 + w63 + w67)*w7 + w69*ca.cos(phi_1 + w57) + w69*ca.cos(phi_2 + w57) + w69*ca.cos(phi_3 + w57) + w69*ca.cos(phi_4 + w57) + w69*ca.cos(phi_5 + w57) + w69*ca.cos(phi_6 + w57) + (2*a_root*c_link_7*m_link_7 + w59 + w61 + w70 + w66)*ca.cos(phi_7 + w60) + (2*c_link_7*m_link_7*x_tug + w62 + w63 + w71 + w67)*w9 + w73*ca.cos(phi_1 + w56) + w73*ca.cos(phi_2 + w56) + w73*ca.cos(phi_3 + w56) + w73*ca.cos(phi_4 + w56) + w73*ca.cos(phi_5 + w56) + (2*a_root*c_link_6*m_link_6 + w59 + w61 + w74 + w70 + w66)*ca.cos(phi_6 + w60) + (2*c_link_6*m_link_6*x_tug + w62 + w63 + w75 + w71 + w67)*w11 + w77*ca.cos(phi_1 + w55) + w77*ca.cos(phi_2 + w55) + w77*ca.cos(phi_3 + w55) + w77*ca.cos(phi_4 + w55) + (2*a_root*c_link_5*m_link_5 + w59 + w61 + w78 + w74 + w70 + w66)*ca.cos(phi_5 + w60) + (2*c_link_5*m_link_5*x_tug + w62 + w63 + w79 + w75 + w71 + w67)*w13 + w81*ca.cos(phi_1 + w54) + w81*ca.cos(phi_2 + w54) + w81*ca.cos(phi_3 + w54) + (2*a_root*c_link_4*m_link_4 + w59 + w61 + w82 + w78 + w74 + w70 + w66)*ca.cos(phi_4 + w60) + (2*c_link_4*m_link_4*x_tug + w62 + w63 + w83 + w79 + w75 + w71 + w67)*w15 + w85*ca.cos(phi_1 + w53) + w85*ca.cos(phi_2 + w53) + (2*a_root*c_link_3*m_link_3 + w59 + w61 + w86 + w82 + w78 + w74 + w70 + w66)*ca.cos(phi_3 + w60) + (2*c_link_3*m_link_3*x_tug + w62 + w63 + w87 + w83 + w79 + w75 + w71 + w67)*w17 + (w46 + w47 + w88 + w84 + w80 + w76 + w72 + w68 + w64 + (1/5)*c_link_2*length*m_link_2)*ca.cos(phi_1 + w52) + (2*a_root*c_link_2*m_link_2 + w59 + w61 + w89 + w86 + w82 + w78 + w74 + w70 + w66)*ca.cos(phi_2 + w60) + (2*c_link_2*m_link_2*x_tug + w62 + w63 + w90 + w87 + w83 + w79 + w75 + w71 + w67)*w19 + (2*a_root*c_link_1*m_link_1 + w59 + w61 + (1/5)*a_root*length*m_link_2 + w89 + w86 + w82 + w78 + w74 + w70 + w66)*ca.cos(phi_1 + w60) + (2*c_link_1*m_link_1*x_tug + w62 + w63 + (1/5)*length*m_link_2*x_tug + w90 + w87 + w83 + w79 + w75 + w71 + w67)*w20 + (2*a_root*m_debris*x_tug + 2*a_root*m_link_1*x_tug + 2*a_root*m_link_10*x_tug + 2*a_root*m_link_2*x_tug + 2*a_root*m_link_3*x_tug + 2*a_root*m_link_4*x_tug + 2*a_root*m_link_5*x_tug + 2*a_root*m_link_6*x_tug + 2*a_root*m_link_7*x_tug + 2*a_root*m_link_8*x_tug + 2*a_root*m_link_9*x_tug + 2*a_root*m_stowed*x_tug)*w21 - (-2*c_link_10*m_link_10*y_tug - 2*d_throat*m_debris*y_tug + w91)*w23 - (-2*c_link_9*m_link_9*y_tug + w91 + w92)*w25 - (-2*c_link_8*m_link_8*y_tug + w91 + w92 + w93)*w27 - (-2*c_link_7*m_link_7*y_tug + w91 + w92 + w94 + w93)*w29 - (-2*c_link_6*m_link_6*y_tug + w91 + w92 + w95 + w94 + w93)*w31 - (-2*c_link_5*m_link_5*y_tug + w91 + w92 + w96 + w95 + w94 + w93)*w33 - (-2*c_link_4*m_link_4*y_tug + w91 + w92 + w97 + w96 + w95 + w94 + w93)*w35 - (-2*c_link_3*m_link_3*y_tug + w91 + w92 + w98 + w97 + w96 + w95 + w94 + w93)*w37 - (-2*c_link_2*m_link_2*y_tug + w91 + w92 + w99 + w98 + w97 + w96 + w95 + w94 + w93)*w39 - (-2*c_link_1*m_link_1*y_tug + w91 + w92 - (1/5)*length*m_link_2*y_tug + w99 + w98 + w97 + w96 + w95 + w94 + w93)*w40 - (-2*a_root*m_debris*y_tug - 2*a_root*m_link_1*y_tug - 2*a_root*m_link_10*y_tug - 2*a_root*m_link_2*y_tug - 2*a_root*m_link_3*y_tug - 2*a_root*m_link_4*y_tug - 2*a_root*m_link_5*y_tug - 2*a_root*m_link_6*y_tug - 2*a_root*m_link_7*y_tug - 2*a_root*m_link_8*y_tug - 2*a_root*m_link_9*y_tug - 2*a_root*m_stowed*y_tug)*w41 + (1/10)*m_debris*w45 + (1/20)*m_link_6*w45 + (1/25)*m_link_5*w45 + w88 + (1/100)*m_link_2*w45 + (2/25)*m_link_9*w45 + (3/50)*m_link_7*w45 + (3/100)*m_link_4*w45 + (7/100)*m_link_8*w45 + (9/100)*m_link_10*w45 + w50,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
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
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
    out_moments = ca.SX(ca.Sparsity.triplet(10, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        -d_joint_1*(phi_1_dot - theta_tug_dot) - k_joint_1*(phi_1 - theta_tug),
        -d_joint_2*(phi_2_dot - phi_1_dot) - k_joint_2*(phi_2 - phi_1),
        -d_joint_3*(phi_3_dot - phi_2_dot) - k_joint_3*(phi_3 - phi_2),
        -d_joint_4*(phi_4_dot - phi_3_dot) - k_joint_4*(phi_4 - phi_3),
        -d_joint_5*(phi_5_dot - phi_4_dot) - k_joint_5*(phi_5 - phi_4),
        -d_joint_6*(phi_6_dot - phi_5_dot) - k_joint_6*(phi_6 - phi_5),
        -d_joint_7*(phi_7_dot - phi_6_dot) - k_joint_7*(phi_7 - phi_6),
        -d_joint_8*(phi_8_dot - phi_7_dot) - k_joint_8*(phi_8 - phi_7),
        -d_joint_9*(phi_9_dot - phi_8_dot) - k_joint_9*(phi_9 - phi_8),
        -d_joint_10*(phi_10_dot - phi_9_dot) - k_joint_10*(phi_10 - phi_9),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 14)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 14)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 117)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, dm_link_1, dm_link_2, dm_link_3, dm_link_4, dm_link_5, dm_link_6, dm_link_7, dm_link_8, dm_link_9, dm_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, dc_link_1, dc_link_2, dc_link_3, dc_link_4, dc_link_5, dc_link_6, dc_link_7, dc_link_8, dc_link_9, dc_link_10, ddc_link_1, ddc_link_2, ddc_link_3, ddc_link_4, ddc_link_5, ddc_link_6, ddc_link_7, ddc_link_8, ddc_link_9, ddc_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, dJ_link_1, dJ_link_2, dJ_link_3, dJ_link_4, dJ_link_5, dJ_link_6, dJ_link_7, dJ_link_8, dJ_link_9, dJ_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, dk_joint_1, dk_joint_2, dk_joint_3, dk_joint_4, dk_joint_5, dk_joint_6, dk_joint_7, dk_joint_8, dk_joint_9, dk_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10, m_stowed, dm_stowed = ca.vertsplit(p)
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
        x_tug + a_root*w0 + (1/10)*length*w1 + (1/10)*length*w2 + (1/10)*length*w3 + (1/10)*length*w4 + (1/10)*length*w5,
        y_tug + a_root*w6 + (1/10)*length*w7 + (1/10)*length*w8 + (1/10)*length*w9 + (1/10)*length*w10 + (1/10)*length*w11,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot + (1/10)*length_dot*w1 + (1/10)*length_dot*w2 + (1/10)*length_dot*w3 + (1/10)*length_dot*w4 + (1/10)*length_dot*w5 - a_root*theta_tug_dot*w6 - (1/10)*length*phi_1_dot*w7 - (1/10)*length*phi_2_dot*w8 - (1/10)*length*phi_3_dot*w9 - (1/10)*length*phi_4_dot*w10 - (1/10)*length*phi_5_dot*w11,
        y_tug_dot + (1/10)*length_dot*w7 + (1/10)*length_dot*w8 + (1/10)*length_dot*w9 + (1/10)*length_dot*w10 + (1/10)*length_dot*w11 + a_root*theta_tug_dot*w0 + (1/10)*length*phi_1_dot*w1 + (1/10)*length*phi_2_dot*w2 + (1/10)*length*phi_3_dot*w3 + (1/10)*length*phi_4_dot*w4 + (1/10)*length*phi_5_dot*w5,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
