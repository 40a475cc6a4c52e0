# Generated code: do not edit by hand.
# Derivation: derivation/profiled.py
# Regenerate: casadock regenerate --links 10 --configuration docking_profiled
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 53f8017bc654b4caf57cd6fe6fc2f4ca9b2b5e338bd7d6316b7f99842020dba8
"""
Tug + 10-link profiled probe + debris, docking configuration (see derivation/profiled.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_4.mass [kg], link_5.mass [kg], link_6.mass [kg], link_7.mass [kg], link_8.mass [kg], link_9.mass [kg], link_10.mass [kg], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_4.centre [m], link_5.centre [m], link_6.centre [m], link_7.centre [m], link_8.centre [m], link_9.centre [m], link_10.centre [m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_4.inertia [kg m^2], link_5.inertia [kg m^2], link_6.inertia [kg m^2], link_7.inertia [kg m^2], link_8.inertia [kg m^2], link_9.inertia [kg m^2], link_10.inertia [kg m^2], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_4.stiffness [N m/rad], joint_5.stiffness [N m/rad], joint_6.stiffness [N m/rad], joint_7.stiffness [N m/rad], joint_8.stiffness [N m/rad], joint_9.stiffness [N m/rad], joint_10.stiffness [N m/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], joint_4.damping [N m s/rad], joint_5.damping [N m s/rad], joint_6.damping [N m s/rad], joint_7.damping [N m s/rad], joint_8.damping [N m s/rad], joint_9.damping [N m s/rad], joint_10.damping [N m s/rad])
"""

import casadi as ca

CONFIGURATION = 'docking_profiled'
LINKS = 10
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'), ('phi_4', 'rad'), ('phi_5', 'rad'), ('phi_6', 'rad'), ('phi_7', 'rad'), ('phi_8', 'rad'), ('phi_9', 'rad'), ('phi_10', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('link_1.mass', 'kg'), ('link_2.mass', 'kg'), ('link_3.mass', 'kg'), ('link_4.mass', 'kg'), ('link_5.mass', 'kg'), ('link_6.mass', 'kg'), ('link_7.mass', 'kg'), ('link_8.mass', 'kg'), ('link_9.mass', 'kg'), ('link_10.mass', 'kg'), ('link_1.centre', 'm'), ('link_2.centre', 'm'), ('link_3.centre', 'm'), ('link_4.centre', 'm'), ('link_5.centre', 'm'), ('link_6.centre', 'm'), ('link_7.centre', 'm'), ('link_8.centre', 'm'), ('link_9.centre', 'm'), ('link_10.centre', 'm'), ('link_1.inertia', 'kg m^2'), ('link_2.inertia', 'kg m^2'), ('link_3.inertia', 'kg m^2'), ('link_4.inertia', 'kg m^2'), ('link_5.inertia', 'kg m^2'), ('link_6.inertia', 'kg m^2'), ('link_7.inertia', 'kg m^2'), ('link_8.inertia', 'kg m^2'), ('link_9.inertia', 'kg m^2'), ('link_10.inertia', 'kg m^2'), ('joint_1.stiffness', 'N m/rad'), ('joint_2.stiffness', 'N m/rad'), ('joint_3.stiffness', 'N m/rad'), ('joint_4.stiffness', 'N m/rad'), ('joint_5.stiffness', 'N m/rad'), ('joint_6.stiffness', 'N m/rad'), ('joint_7.stiffness', 'N m/rad'), ('joint_8.stiffness', 'N m/rad'), ('joint_9.stiffness', 'N m/rad'), ('joint_10.stiffness', 'N m/rad'), ('joint_1.damping', 'N m s/rad'), ('joint_2.damping', 'N m s/rad'), ('joint_3.damping', 'N m s/rad'), ('joint_4.damping', 'N m s/rad'), ('joint_5.damping', 'N m s/rad'), ('joint_6.damping', 'N m s/rad'), ('joint_7.damping', 'N m s/rad'), ('joint_8.damping', 'N m s/rad'), ('joint_9.damping', 'N m s/rad'), ('joint_10.damping', 'N m s/rad'))
INPUTS_SHA256 = '53f8017bc654b4caf57cd6fe6fc2f4ca9b2b5e338bd7d6316b7f99842020dba8'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad], phi_4 [rad], phi_5 [rad], phi_6 [rad], phi_7 [rad], phi_8 [rad], phi_9 [rad], phi_10 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_3.mass [kg], link_4.mass [kg], link_5.mass [kg], link_6.mass [kg], link_7.mass [kg], link_8.mass [kg], link_9.mass [kg], link_10.mass [kg], link_1.centre [m], link_2.centre [m], link_3.centre [m], link_4.centre [m], link_5.centre [m], link_6.centre [m], link_7.centre [m], link_8.centre [m], link_9.centre [m], link_10.centre [m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_3.inertia [kg m^2], link_4.inertia [kg m^2], link_5.inertia [kg m^2], link_6.inertia [kg m^2], link_7.inertia [kg m^2], link_8.inertia [kg m^2], link_9.inertia [kg m^2], link_10.inertia [kg m^2], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_3.stiffness [N m/rad], joint_4.stiffness [N m/rad], joint_5.stiffness [N m/rad], joint_6.stiffness [N m/rad], joint_7.stiffness [N m/rad], joint_8.stiffness [N m/rad], joint_9.stiffness [N m/rad], joint_10.stiffness [N m/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], joint_3.damping [N m s/rad], joint_4.damping [N m s/rad], joint_5.damping [N m s/rad], joint_6.damping [N m s/rad], joint_7.damping [N m s/rad], joint_8.damping [N m s/rad], joint_9.damping [N m s/rad], joint_10.damping [N m s/rad])
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
    w0 = m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_tug
    w1 = m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9
    w2 = -a_root*w1*ca.sin(theta_tug)
    w3 = (1/10)*l_probe*m_link_10
    w4 = (1/10)*l_probe*m_link_3
    w5 = (1/10)*l_probe*m_link_4
    w6 = (1/10)*l_probe*m_link_5
    w7 = (1/10)*l_probe*m_link_6
    w8 = (1/10)*l_probe*m_link_7
    w9 = (1/10)*l_probe*m_link_8
    w10 = (1/10)*l_probe*m_link_9
    w11 = c_link_1*m_link_1 + w3 + (1/10)*l_probe*m_link_2 + w4 + w5 + w6 + w7 + w8 + w9 + w10
    w12 = -w11*ca.sin(phi_1)
    w13 = c_link_2*m_link_2 + w3 + w4 + w5 + w6 + w7 + w8 + w9 + w10
    w14 = -w13*ca.sin(phi_2)
    w15 = c_link_3*m_link_3 + w3 + w5 + w6 + w7 + w8 + w9 + w10
    w16 = -w15*ca.sin(phi_3)
    w17 = c_link_4*m_link_4 + w3 + w6 + w7 + w8 + w9 + w10
    w18 = -w17*ca.sin(phi_4)
    w19 = c_link_5*m_link_5 + w3 + w7 + w8 + w9 + w10
    w20 = -w19*ca.sin(phi_5)
    w21 = c_link_6*m_link_6 + w3 + w8 + w9 + w10
    w22 = -w21*ca.sin(phi_6)
    w23 = c_link_7*m_link_7 + w3 + w9 + w10
    w24 = -w23*ca.sin(phi_7)
    w25 = c_link_8*m_link_8 + w3 + w10
    w26 = -w25*ca.sin(phi_8)
    w27 = c_link_9*m_link_9 + w3
    w28 = -w27*ca.sin(phi_9)
    w29 = -c_link_10*m_link_10*ca.sin(phi_10)
    w30 = a_root*w1*ca.cos(theta_tug)
    w31 = w11*ca.cos(phi_1)
    w32 = w13*ca.cos(phi_2)
    w33 = w15*ca.cos(phi_3)
    w34 = w17*ca.cos(phi_4)
    w35 = w19*ca.cos(phi_5)
    w36 = w21*ca.cos(phi_6)
    w37 = w23*ca.cos(phi_7)
    w38 = w25*ca.cos(phi_8)
    w39 = w27*ca.cos(phi_9)
    w40 = c_link_10*m_link_10*ca.cos(phi_10)
    w41 = a_root**2
    w42 = -theta_tug
    w43 = a_root*w11*ca.cos(phi_1 + w42)
    w44 = a_root*w13*ca.cos(phi_2 + w42)
    w45 = a_root*w15*ca.cos(phi_3 + w42)
    w46 = a_root*w17*ca.cos(phi_4 + w42)
    w47 = a_root*w19*ca.cos(phi_5 + w42)
    w48 = a_root*w21*ca.cos(phi_6 + w42)
    w49 = a_root*w23*ca.cos(phi_7 + w42)
    w50 = a_root*w25*ca.cos(phi_8 + w42)
    w51 = a_root*w27*ca.cos(phi_9 + w42)
    w52 = a_root*c_link_10*m_link_10*ca.cos(phi_10 + w42)
    w53 = l_probe**2
    w54 = (1/100)*m_link_10*w53
    w55 = (1/100)*m_link_3*w53
    w56 = (1/100)*m_link_4*w53
    w57 = (1/100)*m_link_5*w53
    w58 = (1/100)*m_link_6*w53
    w59 = (1/100)*m_link_7*w53
    w60 = (1/100)*m_link_8*w53
    w61 = (1/100)*m_link_9*w53
    w62 = (1/100)*l_probe*m_link_10
    w63 = (1/100)*l_probe*m_link_4
    w64 = (1/100)*l_probe*m_link_5
    w65 = (1/100)*l_probe*m_link_6
    w66 = (1/100)*l_probe*m_link_7
    w67 = (1/100)*l_probe*m_link_8
    w68 = (1/100)*l_probe*m_link_9
    w69 = -phi_2
    w70 = l_probe*((1/10)*c_link_2*m_link_2 + w62 + (1/100)*l_probe*m_link_3 + w63 + w64 + w65 + w66 + w67 + w68)*ca.cos(phi_1 + w69)
    w71 = (1/10)*c_link_3*m_link_3 + w62 + w63 + w64 + w65 + w66 + w67 + w68
    w72 = -phi_3
    w73 = l_probe*w71*ca.cos(phi_1 + w72)
    w74 = (1/10)*c_link_4*m_link_4 + w62 + w64 + w65 + w66 + w67 + w68
    w75 = -phi_4
    w76 = l_probe*w74*ca.cos(phi_1 + w75)
    w77 = (1/10)*c_link_5*m_link_5 + w62 + w65 + w66 + w67 + w68
    w78 = -phi_5
    w79 = l_probe*w77*ca.cos(phi_1 + w78)
    w80 = (1/10)*c_link_6*m_link_6 + w62 + w66 + w67 + w68
    w81 = -phi_6
    w82 = l_probe*w80*ca.cos(phi_1 + w81)
    w83 = (1/10)*c_link_7*m_link_7 + w62 + w67 + w68
    w84 = -phi_7
    w85 = l_probe*w83*ca.cos(phi_1 + w84)
    w86 = (1/10)*c_link_8*m_link_8 + w62 + w68
    w87 = -phi_8
    w88 = l_probe*w86*ca.cos(phi_1 + w87)
    w89 = (1/10)*c_link_9*m_link_9 + w62
    w90 = -phi_9
    w91 = l_probe*w89*ca.cos(phi_1 + w90)
    w92 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_1 - phi_10)
    w93 = l_probe*w71*ca.cos(phi_2 + w72)
    w94 = l_probe*w74*ca.cos(phi_2 + w75)
    w95 = l_probe*w77*ca.cos(phi_2 + w78)
    w96 = l_probe*w80*ca.cos(phi_2 + w81)
    w97 = l_probe*w83*ca.cos(phi_2 + w84)
    w98 = l_probe*w86*ca.cos(phi_2 + w87)
    w99 = l_probe*w89*ca.cos(phi_2 + w90)
    w100 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w69)
    w101 = l_probe*w74*ca.cos(phi_3 + w75)
    w102 = l_probe*w77*ca.cos(phi_3 + w78)
    w103 = l_probe*w80*ca.cos(phi_3 + w81)
    w104 = l_probe*w83*ca.cos(phi_3 + w84)
    w105 = l_probe*w86*ca.cos(phi_3 + w87)
    w106 = l_probe*w89*ca.cos(phi_3 + w90)
    w107 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w72)
    w108 = l_probe*w77*ca.cos(phi_4 + w78)
    w109 = l_probe*w80*ca.cos(phi_4 + w81)
    w110 = l_probe*w83*ca.cos(phi_4 + w84)
    w111 = l_probe*w86*ca.cos(phi_4 + w87)
    w112 = l_probe*w89*ca.cos(phi_4 + w90)
    w113 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w75)
    w114 = l_probe*w80*ca.cos(phi_5 + w81)
    w115 = l_probe*w83*ca.cos(phi_5 + w84)
    w116 = l_probe*w86*ca.cos(phi_5 + w87)
    w117 = l_probe*w89*ca.cos(phi_5 + w90)
    w118 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w78)
    w119 = l_probe*w83*ca.cos(phi_6 + w84)
    w120 = l_probe*w86*ca.cos(phi_6 + w87)
    w121 = l_probe*w89*ca.cos(phi_6 + w90)
    w122 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w81)
    w123 = l_probe*w86*ca.cos(phi_7 + w87)
    w124 = l_probe*w89*ca.cos(phi_7 + w90)
    w125 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w84)
    w126 = l_probe*w89*ca.cos(phi_8 + w90)
    w127 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w87)
    w128 = (1/10)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w90)
    out_M = ca.SX(ca.Sparsity.triplet(16, 16, [0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 5, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 6, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 11, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 12, 13, 14, 15]), ca.vertcat(
        w0,
        w2,
        w12,
        w14,
        w16,
        w18,
        w20,
        w22,
        w24,
        w26,
        w28,
        w29,
        w0,
        w30,
        w31,
        w32,
        w33,
        w34,
        w35,
        w36,
        w37,
        w38,
        w39,
        w40,
        w2,
        w30,
        J_tug + m_link_1*w41 + m_link_10*w41 + m_link_2*w41 + m_link_3*w41 + m_link_4*w41 + m_link_5*w41 + m_link_6*w41 + m_link_7*w41 + m_link_8*w41 + m_link_9*w41,
        w43,
        w44,
        w45,
        w46,
        w47,
        w48,
        w49,
        w50,
        w51,
        w52,
        w12,
        w31,
        w43,
        J_link_1 + m_link_1*(c_link_1**2) + w54 + (1/100)*m_link_2*w53 + w55 + w56 + w57 + w58 + w59 + w60 + w61,
        w70,
        w73,
        w76,
        w79,
        w82,
        w85,
        w88,
        w91,
        w92,
        w14,
        w32,
        w44,
        w70,
        J_link_2 + m_link_2*(c_link_2**2) + w54 + w55 + w56 + w57 + w58 + w59 + w60 + w61,
        w93,
        w94,
        w95,
        w96,
        w97,
        w98,
        w99,
        w100,
        w16,
        w33,
        w45,
        w73,
        w93,
        J_link_3 + m_link_3*(c_link_3**2) + w54 + w56 + w57 + w58 + w59 + w60 + w61,
        w101,
        w102,
        w103,
        w104,
        w105,
        w106,
        w107,
        w18,
        w34,
        w46,
        w76,
        w94,
        w101,
        J_link_4 + m_link_4*(c_link_4**2) + w54 + w57 + w58 + w59 + w60 + w61,
        w108,
        w109,
        w110,
        w111,
        w112,
        w113,
        w20,
        w35,
        w47,
        w79,
        w95,
        w102,
        w108,
        J_link_5 + m_link_5*(c_link_5**2) + w54 + w58 + w59 + w60 + w61,
        w114,
        w115,
        w116,
        w117,
        w118,
        w22,
        w36,
        w48,
        w82,
        w96,
        w103,
        w109,
        w114,
        J_link_6 + m_link_6*(c_link_6**2) + w54 + w59 + w60 + w61,
        w119,
        w120,
        w121,
        w122,
        w24,
        w37,
        w49,
        w85,
        w97,
        w104,
        w110,
        w115,
        w119,
        J_link_7 + m_link_7*(c_link_7**2) + w54 + w60 + w61,
        w123,
        w124,
        w125,
        w26,
        w38,
        w50,
        w88,
        w98,
        w105,
        w111,
        w116,
        w120,
        w123,
        J_link_8 + m_link_8*(c_link_8**2) + w54 + w61,
        w126,
        w127,
        w28,
        w39,
        w51,
        w91,
        w99,
        w106,
        w112,
        w117,
        w121,
        w124,
        w126,
        J_link_9 + m_link_9*(c_link_9**2) + w54,
        w128,
        w29,
        w40,
        w52,
        w92,
        w100,
        w107,
        w113,
        w118,
        w122,
        w125,
        w127,
        w128,
        J_link_10 + m_link_10*(c_link_10**2),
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
    w131 = phi_1_dot**2
    w132 = (1/10)*l_probe*m_link_10
    w133 = (1/10)*l_probe*m_link_3
    w134 = (1/10)*l_probe*m_link_4
    w135 = (1/10)*l_probe*m_link_5
    w136 = (1/10)*l_probe*m_link_6
    w137 = (1/10)*l_probe*m_link_7
    w138 = (1/10)*l_probe*m_link_8
    w139 = (1/10)*l_probe*m_link_9
    w140 = c_link_1*m_link_1 + w132 + (1/10)*l_probe*m_link_2 + w133 + w134 + w135 + w136 + w137 + w138 + w139
    w141 = phi_2_dot**2
    w142 = c_link_2*m_link_2 + w132 + w133 + w134 + w135 + w136 + w137 + w138 + w139
    w143 = phi_3_dot**2
    w144 = c_link_3*m_link_3 + w132 + w134 + w135 + w136 + w137 + w138 + w139
    w145 = phi_4_dot**2
    w146 = c_link_4*m_link_4 + w132 + w135 + w136 + w137 + w138 + w139
    w147 = phi_5_dot**2
    w148 = c_link_5*m_link_5 + w132 + w136 + w137 + w138 + w139
    w149 = phi_6_dot**2
    w150 = c_link_6*m_link_6 + w132 + w137 + w138 + w139
    w151 = phi_7_dot**2
    w152 = c_link_7*m_link_7 + w132 + w138 + w139
    w153 = phi_8_dot**2
    w154 = c_link_8*m_link_8 + w132 + w139
    w155 = phi_9_dot**2
    w156 = c_link_9*m_link_9 + w132
    w157 = theta_tug_dot**2
    w158 = m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9
    w159 = phi_10_dot**2
    w160 = 1/v_slip
    w161 = -(1/10)*l_probe*w3*w2*w18
    w162 = -(1/10)*l_probe*w3*w0*w41 + w161
    w163 = -(1/10)*l_probe*w3*w2*w16
    w164 = -(1/10)*l_probe*w3*w0*w39 + w163
    w165 = -(1/10)*l_probe*w3*w2*w20
    w166 = -(1/10)*l_probe*w3*w0*w43 + w165
    w167 = -(1/10)*l_probe*w3*w2*w22
    w168 = -(1/10)*l_probe*w3*w0*w45 + w167
    w169 = -(1/10)*l_probe*w3*w2*w24
    w170 = -(1/10)*l_probe*w3*w0*w47 + w169
    w171 = -(1/10)*l_probe*w3*w2*w26
    w172 = -(1/10)*l_probe*w3*w0*w49 + w171
    w173 = -(1/10)*l_probe*w3*w2*w28
    w174 = -(1/10)*l_probe*w3*w0*w51 + w173
    w175 = -(1/10)*l_probe*w3*w2*w30
    w176 = -(1/10)*l_probe*w3*w0*w53 + w175
    w177 = -(1/10)*l_probe*w3*w2*w32
    w178 = -(1/10)*l_probe*w3*w0*w55 + w177
    w179 = -(1/10)*l_probe*w3*w2*w34
    w180 = -(1/10)*l_probe*w3*w0*w57 + w179
    w181 = w3*w2*w95
    w182 = w181 - w3*w0*w97
    w183 = a_root*w3*w2*w11
    w184 = w183 - a_root*w3*w0*w35
    w185 = ca.tanh(w160*(phi_10_dot*w162 + phi_1_dot*w164 + phi_2_dot*w166 + phi_3_dot*w168 + phi_4_dot*w170 + phi_5_dot*w172 + phi_6_dot*w174 + phi_7_dot*w176 + phi_8_dot*w178 + phi_9_dot*w180 + theta_debris_dot*w182 + theta_tug_dot*w184 + x_debris_dot*w128 + x_tug_dot*w129 + y_debris_dot*w113 + y_tug_dot*w127))
    w186 = w161 + (1/10)*l_probe*w3*w0*w41
    w187 = w163 + (1/10)*l_probe*w3*w0*w39
    w188 = w165 + (1/10)*l_probe*w3*w0*w43
    w189 = w167 + (1/10)*l_probe*w3*w0*w45
    w190 = w169 + (1/10)*l_probe*w3*w0*w47
    w191 = w171 + (1/10)*l_probe*w3*w0*w49
    w192 = w173 + (1/10)*l_probe*w3*w0*w51
    w193 = w175 + (1/10)*l_probe*w3*w0*w53
    w194 = w177 + (1/10)*l_probe*w3*w0*w55
    w195 = w179 + (1/10)*l_probe*w3*w0*w57
    w196 = w3*w0*w97 + w181
    w197 = a_root*w3*w0*w35 + w183
    w198 = ca.tanh(w160*(phi_10_dot*w186 + phi_1_dot*w187 + phi_2_dot*w188 + phi_3_dot*w189 + phi_4_dot*w190 + phi_5_dot*w191 + phi_6_dot*w192 + phi_7_dot*w193 + phi_8_dot*w194 + phi_9_dot*w195 + theta_debris_dot*w196 + theta_tug_dot*w197 + x_debris_dot*w109 + x_tug_dot*w106 + y_debris_dot*w103 + y_tug_dot*w8))
    w199 = phi_1_dot - theta_tug_dot
    w200 = phi_1 + w9
    w201 = ca.sin(w200)
    w202 = ca.sin(phi_2 + w9)
    w203 = ca.sin(phi_3 + w9)
    w204 = ca.sin(phi_4 + w9)
    w205 = ca.sin(phi_5 + w9)
    w206 = ca.sin(phi_6 + w9)
    w207 = ca.sin(phi_7 + w9)
    w208 = ca.sin(phi_8 + w9)
    w209 = ca.sin(phi_9 + w9)
    w210 = ca.sin(phi_10 + w9)
    w211 = phi_2_dot - phi_1_dot
    w212 = phi_2 - phi_1
    w213 = (1/100)*l_probe*m_link_10
    w214 = (1/100)*l_probe*m_link_4
    w215 = (1/100)*l_probe*m_link_5
    w216 = (1/100)*l_probe*m_link_6
    w217 = (1/100)*l_probe*m_link_7
    w218 = (1/100)*l_probe*m_link_8
    w219 = (1/100)*l_probe*m_link_9
    w220 = (1/10)*c_link_2*m_link_2 + w213 + (1/100)*l_probe*m_link_3 + w214 + w215 + w216 + w217 + w218 + w219
    w221 = -phi_2
    w222 = ca.sin(phi_1 + w221)
    w223 = (1/10)*c_link_3*m_link_3 + w213 + w214 + w215 + w216 + w217 + w218 + w219
    w224 = -phi_3
    w225 = ca.sin(phi_1 + w224)
    w226 = (1/10)*c_link_4*m_link_4 + w213 + w215 + w216 + w217 + w218 + w219
    w227 = -phi_4
    w228 = ca.sin(phi_1 + w227)
    w229 = (1/10)*c_link_5*m_link_5 + w213 + w216 + w217 + w218 + w219
    w230 = -phi_5
    w231 = ca.sin(phi_1 + w230)
    w232 = (1/10)*c_link_6*m_link_6 + w213 + w217 + w218 + w219
    w233 = -phi_6
    w234 = ca.sin(phi_1 + w233)
    w235 = (1/10)*c_link_7*m_link_7 + w213 + w218 + w219
    w236 = -phi_7
    w237 = ca.sin(phi_1 + w236)
    w238 = (1/10)*c_link_8*m_link_8 + w213 + w219
    w239 = -phi_8
    w240 = ca.sin(phi_1 + w239)
    w241 = (1/10)*c_link_9*m_link_9 + w213
    w242 = -phi_9
    w243 = ca.sin(phi_1 + w242)
    w244 = ca.sin(phi_1 - phi_10)
    w245 = phi_3_dot - phi_2_dot
    w246 = phi_3 + w221
    w247 = ca.sin(phi_2 + w224)
    w248 = ca.sin(phi_2 + w227)
    w249 = ca.sin(phi_2 + w230)
    w250 = ca.sin(phi_2 + w233)
    w251 = ca.sin(phi_2 + w236)
    w252 = ca.sin(phi_2 + w239)
    w253 = ca.sin(phi_2 + w242)
    w254 = ca.sin(phi_10 + w221)
    w255 = phi_4_dot - phi_3_dot
    w256 = phi_4 + w224
    w257 = ca.sin(phi_3 + w227)
    w258 = ca.sin(phi_3 + w230)
    w259 = ca.sin(phi_3 + w233)
    w260 = ca.sin(phi_3 + w236)
    w261 = ca.sin(phi_3 + w239)
    w262 = ca.sin(phi_3 + w242)
    w263 = ca.sin(phi_10 + w224)
    w264 = phi_5_dot - phi_4_dot
    w265 = phi_5 + w227
    w266 = ca.sin(phi_4 + w230)
    w267 = ca.sin(phi_4 + w233)
    w268 = ca.sin(phi_4 + w236)
    w269 = ca.sin(phi_4 + w239)
    w270 = ca.sin(phi_4 + w242)
    w271 = ca.sin(phi_10 + w227)
    w272 = phi_6_dot - phi_5_dot
    w273 = phi_6 + w230
    w274 = ca.sin(phi_5 + w233)
    w275 = ca.sin(phi_5 + w236)
    w276 = ca.sin(phi_5 + w239)
    w277 = ca.sin(phi_5 + w242)
    w278 = ca.sin(phi_10 + w230)
    w279 = phi_7_dot - phi_6_dot
    w280 = phi_7 + w233
    w281 = ca.sin(phi_6 + w236)
    w282 = ca.sin(phi_6 + w239)
    w283 = ca.sin(phi_6 + w242)
    w284 = ca.sin(phi_10 + w233)
    w285 = phi_8_dot - phi_7_dot
    w286 = phi_8 + w236
    w287 = ca.sin(phi_7 + w239)
    w288 = ca.sin(phi_7 + w242)
    w289 = ca.sin(phi_10 + w236)
    w290 = phi_9_dot - phi_8_dot
    w291 = phi_9 + w239
    w292 = ca.sin(phi_8 + w242)
    w293 = ca.sin(phi_10 + w239)
    w294 = phi_10_dot - phi_9_dot
    w295 = phi_10 + w242
    w296 = ca.sin(w295)
    out_F = ca.SX(ca.Sparsity.triplet(16, 1, [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15], [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w112 + w113*w130 + w131*w140*ca.cos(phi_1) + w141*w142*ca.cos(phi_2) + w143*w144*ca.cos(phi_3) + w145*w146*ca.cos(phi_4) + w147*w148*ca.cos(phi_5) + w149*w150*ca.cos(phi_6) + w151*w152*ca.cos(phi_7) + w153*w154*ca.cos(phi_8) + w155*w156*ca.cos(phi_9) + a_root*w157*w158*ca.cos(theta_tug) + c_link_10*m_link_10*w159*ca.cos(phi_10) - mu_f*w129*w130*w185 - mu_f*w106*w112*w198,
        w129*w130 + w109*w112 + w131*w140*ca.sin(phi_1) + w141*w142*ca.sin(phi_2) + w143*w144*ca.sin(phi_3) + w145*w146*ca.sin(phi_4) + w147*w148*ca.sin(phi_5) + w149*w150*ca.sin(phi_6) + w151*w152*ca.sin(phi_7) + w153*w154*ca.sin(phi_8) + w155*w156*ca.sin(phi_9) + a_root*w157*w158*ca.sin(theta_tug) + c_link_10*m_link_10*w159*ca.sin(phi_10) - mu_f*w8*w112*w198 - mu_f*w127*w130*w185,
        d_joint_1*w199 + k_joint_1*w200 + w126*w130 + w100*w112 + a_root*w131*w140*w201 + a_root*w141*w142*w202 + a_root*w143*w144*w203 + a_root*w145*w146*w204 + a_root*w147*w148*w205 + a_root*w149*w150*w206 + a_root*w151*w152*w207 + a_root*w153*w154*w208 + a_root*w155*w156*w209 - mu_f*w197*w112*w198 - mu_f*w184*w130*w185 + a_root*c_link_10*m_link_10*w159*w210,
        d_joint_2*w211 + k_joint_2*w212 + w65*w112 + w116*w130 - d_joint_1*w199 - k_joint_1*w200 - a_root*w157*w140*w201 - l_probe*w141*w220*w222 - l_probe*w143*w223*w225 - l_probe*w145*w226*w228 - l_probe*w147*w229*w231 - l_probe*w149*w232*w234 - l_probe*w151*w235*w237 - l_probe*w153*w238*w240 - l_probe*w155*w241*w243 - mu_f*w164*w130*w185 - mu_f*w187*w112*w198 - (1/10)*c_link_10*l_probe*m_link_10*w159*w244,
        d_joint_3*w245 + k_joint_3*w246 + w67*w112 + w117*w130 - d_joint_2*w211 - k_joint_2*w212 + l_probe*w131*w220*w222 - a_root*w157*w142*w202 - l_probe*w143*w223*w247 - l_probe*w145*w226*w248 - l_probe*w147*w229*w249 - l_probe*w149*w232*w250 - l_probe*w151*w235*w251 - l_probe*w153*w238*w252 - l_probe*w155*w241*w253 - mu_f*w166*w130*w185 - mu_f*w188*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w254,
        d_joint_4*w255 + k_joint_4*w256 + w69*w112 + w118*w130 - d_joint_3*w245 - k_joint_3*w246 + l_probe*w131*w223*w225 + l_probe*w141*w223*w247 - a_root*w157*w144*w203 - l_probe*w145*w226*w257 - l_probe*w147*w229*w258 - l_probe*w149*w232*w259 - l_probe*w151*w235*w260 - l_probe*w153*w238*w261 - l_probe*w155*w241*w262 - mu_f*w168*w130*w185 - mu_f*w189*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w263,
        d_joint_5*w264 + k_joint_5*w265 + w71*w112 + w119*w130 - d_joint_4*w255 - k_joint_4*w256 + l_probe*w131*w226*w228 + l_probe*w141*w226*w248 + l_probe*w143*w226*w257 - a_root*w157*w146*w204 - l_probe*w147*w229*w266 - l_probe*w149*w232*w267 - l_probe*w151*w235*w268 - l_probe*w153*w238*w269 - l_probe*w155*w241*w270 - mu_f*w170*w130*w185 - mu_f*w190*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w271,
        d_joint_6*w272 + k_joint_6*w273 + w73*w112 + w120*w130 - d_joint_5*w264 - k_joint_5*w265 + l_probe*w131*w229*w231 + l_probe*w141*w229*w249 + l_probe*w143*w229*w258 + l_probe*w145*w229*w266 - a_root*w157*w148*w205 - l_probe*w149*w232*w274 - l_probe*w151*w235*w275 - l_probe*w153*w238*w276 - l_probe*w155*w241*w277 - mu_f*w172*w130*w185 - mu_f*w191*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w278,
        d_joint_7*w279 + k_joint_7*w280 + w75*w112 + w121*w130 - d_joint_6*w272 - k_joint_6*w273 + l_probe*w131*w232*w234 + l_probe*w141*w232*w250 + l_probe*w143*w232*w259 + l_probe*w145*w232*w267 + l_probe*w147*w232*w274 - a_root*w157*w150*w206 - l_probe*w151*w235*w281 - l_probe*w153*w238*w282 - l_probe*w155*w241*w283 - mu_f*w174*w130*w185 - mu_f*w192*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w284,
        d_joint_8*w285 + k_joint_8*w286 + w77*w112 + w122*w130 - d_joint_7*w279 - k_joint_7*w280 + l_probe*w131*w235*w237 + l_probe*w141*w235*w251 + l_probe*w143*w235*w260 + l_probe*w145*w235*w268 + l_probe*w147*w235*w275 + l_probe*w149*w235*w281 - a_root*w157*w152*w207 - l_probe*w153*w238*w287 - l_probe*w155*w241*w288 - mu_f*w176*w130*w185 - mu_f*w193*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w289,
        d_joint_9*w290 + k_joint_9*w291 + w79*w112 + w123*w130 - d_joint_8*w285 - k_joint_8*w286 + l_probe*w131*w238*w240 + l_probe*w141*w238*w252 + l_probe*w143*w238*w261 + l_probe*w145*w238*w269 + l_probe*w147*w238*w276 + l_probe*w149*w238*w282 + l_probe*w151*w238*w287 - a_root*w157*w154*w208 - l_probe*w155*w241*w292 - mu_f*w178*w130*w185 - mu_f*w194*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w293,
        d_joint_10*w294 + k_joint_10*w295 + w81*w112 + w124*w130 - d_joint_9*w290 - k_joint_9*w291 + l_probe*w131*w241*w243 + l_probe*w141*w241*w253 + l_probe*w143*w241*w262 + l_probe*w145*w241*w270 + l_probe*w147*w241*w277 + l_probe*w149*w241*w283 + l_probe*w151*w241*w288 + l_probe*w153*w241*w292 - a_root*w157*w156*w209 - mu_f*w180*w130*w185 - mu_f*w195*w112*w198 + (1/10)*c_link_10*l_probe*m_link_10*w159*w296,
        w63*w112 + w115*w130 - d_joint_10*w294 - k_joint_10*w295 - mu_f*w162*w130*w185 - mu_f*w186*w112*w198 - a_root*c_link_10*m_link_10*w157*w210 - (1/10)*c_link_10*l_probe*m_link_10*w141*w254 - (1/10)*c_link_10*l_probe*m_link_10*w143*w263 - (1/10)*c_link_10*l_probe*m_link_10*w145*w271 - (1/10)*c_link_10*l_probe*m_link_10*w147*w278 - (1/10)*c_link_10*l_probe*m_link_10*w149*w284 - (1/10)*c_link_10*l_probe*m_link_10*w151*w289 - (1/10)*c_link_10*l_probe*m_link_10*w153*w293 - (1/10)*c_link_10*l_probe*m_link_10*w155*w296 + (1/10)*c_link_10*l_probe*m_link_10*w131*w244,
        w127*w130 + w103*w112 - mu_f*w109*w112*w198 - mu_f*w128*w130*w185,
        w106*w112 + w128*w130 - mu_f*w113*w130*w185 - mu_f*w103*w112*w198,
        w125*w130 + w98*w112 - mu_f*w196*w112*w198 - mu_f*w182*w130*w185,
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = (1/100)*m_link_10*w0
    w2 = (1/100)*m_link_3*w0
    w3 = (1/100)*m_link_4*w0
    w4 = (1/100)*m_link_5*w0
    w5 = (1/100)*m_link_6*w0
    w6 = (1/100)*m_link_7*w0
    w7 = (1/100)*m_link_8*w0
    w8 = (1/100)*m_link_9*w0
    w9 = a_root**2
    w10 = m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_tug
    w11 = (1/10)*l_probe*m_link_10
    w12 = (1/10)*l_probe*m_link_3
    w13 = (1/10)*l_probe*m_link_4
    w14 = (1/10)*l_probe*m_link_5
    w15 = (1/10)*l_probe*m_link_6
    w16 = (1/10)*l_probe*m_link_7
    w17 = (1/10)*l_probe*m_link_8
    w18 = (1/10)*l_probe*m_link_9
    w19 = c_link_1*m_link_1 + w11 + (1/10)*l_probe*m_link_2 + w12 + w13 + w14 + w15 + w16 + w17 + w18
    w20 = c_link_2*m_link_2 + w11 + w12 + w13 + w14 + w15 + w16 + w17 + w18
    w21 = c_link_3*m_link_3 + w11 + w13 + w14 + w15 + w16 + w17 + w18
    w22 = c_link_4*m_link_4 + w11 + w14 + w15 + w16 + w17 + w18
    w23 = c_link_5*m_link_5 + w11 + w15 + w16 + w17 + w18
    w24 = c_link_6*m_link_6 + w11 + w16 + w17 + w18
    w25 = c_link_7*m_link_7 + w11 + w17 + w18
    w26 = c_link_8*m_link_8 + w11 + w18
    w27 = c_link_9*m_link_9 + w11
    w28 = -theta_tug
    w29 = phi_1 + w28
    w30 = m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9
    w31 = (1/100)*l_probe*m_link_10
    w32 = (1/100)*l_probe*m_link_4
    w33 = (1/100)*l_probe*m_link_5
    w34 = (1/100)*l_probe*m_link_6
    w35 = (1/100)*l_probe*m_link_7
    w36 = (1/100)*l_probe*m_link_8
    w37 = (1/100)*l_probe*m_link_9
    w38 = -phi_2
    w39 = (1/10)*c_link_3*m_link_3 + w31 + w32 + w33 + w34 + w35 + w36 + w37
    w40 = -phi_3
    w41 = (1/10)*c_link_4*m_link_4 + w31 + w33 + w34 + w35 + w36 + w37
    w42 = -phi_4
    w43 = (1/10)*c_link_5*m_link_5 + w31 + w34 + w35 + w36 + w37
    w44 = -phi_5
    w45 = (1/10)*c_link_6*m_link_6 + w31 + w35 + w36 + w37
    w46 = -phi_6
    w47 = (1/10)*c_link_7*m_link_7 + w31 + w36 + w37
    w48 = -phi_7
    w49 = (1/10)*c_link_8*m_link_8 + w31 + w37
    w50 = -phi_8
    w51 = (1/10)*c_link_9*m_link_9 + w31
    w52 = -phi_9
    w53 = phi_10 + w52
    w54 = R_exit - R_throat
    w55 = -d_throat
    w56 = d_exit + w55
    w57 = 1/ca.sqrt(w54**2 + w56**2)
    w58 = theta_debris + w28
    w59 = ca.sin(w58)
    w60 = x_tug - x_debris
    w61 = ca.sin(theta_debris)
    w62 = y_tug - y_debris
    w63 = ca.cos(theta_debris)
    w64 = -theta_debris
    w65 = phi_1 + w64
    w66 = ca.sin(w65)
    w67 = phi_10 + w64
    w68 = ca.sin(w67)
    w69 = phi_2 + w64
    w70 = ca.sin(w69)
    w71 = phi_3 + w64
    w72 = ca.sin(w71)
    w73 = phi_4 + w64
    w74 = ca.sin(w73)
    w75 = phi_5 + w64
    w76 = ca.sin(w75)
    w77 = phi_6 + w64
    w78 = ca.sin(w77)
    w79 = phi_7 + w64
    w80 = ca.sin(w79)
    w81 = phi_8 + w64
    w82 = ca.sin(w81)
    w83 = phi_9 + w64
    w84 = ca.sin(w83)
    w85 = a_root*ca.cos(w58)
    w86 = w60*w63
    w87 = -(y_debris - y_tug)*w61
    w88 = (1/10)*l_probe*ca.cos(w65)
    w89 = (1/10)*l_probe*ca.cos(w67)
    w90 = (1/10)*l_probe*ca.cos(w69)
    w91 = (1/10)*l_probe*ca.cos(w71)
    w92 = (1/10)*l_probe*ca.cos(w73)
    w93 = (1/10)*l_probe*ca.cos(w75)
    w94 = (1/10)*l_probe*ca.cos(w77)
    w95 = (1/10)*l_probe*ca.cos(w79)
    w96 = (1/10)*l_probe*ca.cos(w81)
    w97 = (1/10)*l_probe*ca.cos(w83)
    w98 = w54*(w55 + w85 + w86 + w87 + w88 + w89 + w90 + w91 + w92 + w93 + w94 + w95 + w96 + w97)/w56
    w99 = R_throat + a_root*w59 + w60*w61 - w62*w63 - (1/10)*l_probe*w66 - (1/10)*l_probe*w68 - (1/10)*l_probe*w70 - (1/10)*l_probe*w72 - (1/10)*l_probe*w74 - (1/10)*l_probe*w76 - (1/10)*l_probe*w78 - (1/10)*l_probe*w80 - (1/10)*l_probe*w82 - (1/10)*l_probe*w84 + w98
    w100 = -r_tip
    w101 = w85 + w86 + w87 + w88 + w89 + w90 + w91 + w92 + w93 + w94 + w95 + w96 + w97
    w102 = ca.if_else(ca.logic_and((d_exit >= w101), (d_throat <= w101)), 1, 0)
    w103 = R_throat + w62*w63 - a_root*w59 - w60*w61 + (1/10)*l_probe*w66 + (1/10)*l_probe*w68 + (1/10)*l_probe*w70 + (1/10)*l_probe*w72 + (1/10)*l_probe*w74 + (1/10)*l_probe*w76 + (1/10)*l_probe*w78 + (1/10)*l_probe*w80 + (1/10)*l_probe*w82 + (1/10)*l_probe*w84 + w98
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(phi_10_dot**2)*(J_link_10 + m_link_10*(c_link_10**2)) + (1/2)*(phi_1_dot**2)*(J_link_1 + m_link_1*(c_link_1**2) + w1 + (1/100)*m_link_2*w0 + w2 + w3 + w4 + w5 + w6 + w7 + w8) + (1/2)*(phi_2_dot**2)*(J_link_2 + m_link_2*(c_link_2**2) + w1 + w2 + w3 + w4 + w5 + w6 + w7 + w8) + (1/2)*(phi_3_dot**2)*(J_link_3 + m_link_3*(c_link_3**2) + w1 + w3 + w4 + w5 + w6 + w7 + w8) + (1/2)*(phi_4_dot**2)*(J_link_4 + m_link_4*(c_link_4**2) + w1 + w4 + w5 + w6 + w7 + w8) + (1/2)*(phi_5_dot**2)*(J_link_5 + m_link_5*(c_link_5**2) + w1 + w5 + w6 + w7 + w8) + (1/2)*(phi_6_dot**2)*(J_link_6 + m_link_6*(c_link_6**2) + w1 + w6 + w7 + w8) + (1/2)*(phi_7_dot**2)*(J_link_7 + m_link_7*(c_link_7**2) + w1 + w7 + w8) + (1/2)*(phi_8_dot**2)*(J_link_8 + m_link_8*(c_link_8**2) + w1 + w8) + (1/2)*(phi_9_dot**2)*(J_link_9 + m_link_9*(c_link_9**2) + w1) + (1/2)*(theta_tug_dot**2)*(J_tug + m_link_1*w9 + m_link_10*w9 + m_link_2*w9 + m_link_3*w9 + m_link_4*w9 + m_link_5*w9 + m_link_6*w9 + m_link_7*w9 + m_link_8*w9 + m_link_9*w9) + (1/2)*(x_tug_dot**2)*w10 + (1/2)*(y_tug_dot**2)*w10 + phi_1_dot*y_tug_dot*w19*ca.cos(phi_1) + phi_2_dot*y_tug_dot*w20*ca.cos(phi_2) + phi_3_dot*y_tug_dot*w21*ca.cos(phi_3) + phi_4_dot*y_tug_dot*w22*ca.cos(phi_4) + phi_5_dot*y_tug_dot*w23*ca.cos(phi_5) + phi_6_dot*y_tug_dot*w24*ca.cos(phi_6) + phi_7_dot*y_tug_dot*w25*ca.cos(phi_7) + phi_8_dot*y_tug_dot*w26*ca.cos(phi_8) + phi_9_dot*y_tug_dot*w27*ca.cos(phi_9) - phi_1_dot*x_tug_dot*w19*ca.sin(phi_1) - phi_2_dot*x_tug_dot*w20*ca.sin(phi_2) - phi_3_dot*x_tug_dot*w21*ca.sin(phi_3) - phi_4_dot*x_tug_dot*w22*ca.sin(phi_4) - phi_5_dot*x_tug_dot*w23*ca.sin(phi_5) - phi_6_dot*x_tug_dot*w24*ca.sin(phi_6) - phi_7_dot*x_tug_dot*w25*ca.sin(phi_7) - phi_8_dot*x_tug_dot*w26*ca.sin(phi_8) - phi_9_dot*x_tug_dot*w27*ca.sin(phi_9) + a_root*phi_1_dot*theta_tug_dot*w19*ca.cos(w29) + a_root*phi_2_dot*theta_tug_dot*w20*ca.cos(phi_2 + w28) + a_root*phi_3_dot*theta_tug_dot*w21*ca.cos(phi_3 + w28) + a_root*phi_4_dot*theta_tug_dot*w22*ca.cos(phi_4 + w28) + a_root*phi_5_dot*theta_tug_dot*w23*ca.cos(phi_5 + w28) + a_root*phi_6_dot*theta_tug_dot*w24*ca.cos(phi_6 + w28) + a_root*phi_7_dot*theta_tug_dot*w25*ca.cos(phi_7 + w28) + a_root*phi_8_dot*theta_tug_dot*w26*ca.cos(phi_8 + w28) + a_root*phi_9_dot*theta_tug_dot*w27*ca.cos(phi_9 + w28) + a_root*theta_tug_dot*y_tug_dot*w30*ca.cos(theta_tug) + c_link_10*m_link_10*phi_10_dot*y_tug_dot*ca.cos(phi_10) + l_probe*phi_1_dot*phi_2_dot*((1/10)*c_link_2*m_link_2 + w31 + (1/100)*l_probe*m_link_3 + w32 + w33 + w34 + w35 + w36 + w37)*ca.cos(phi_1 + w38) + l_probe*phi_1_dot*phi_3_dot*w39*ca.cos(phi_1 + w40) + l_probe*phi_1_dot*phi_4_dot*w41*ca.cos(phi_1 + w42) + l_probe*phi_1_dot*phi_5_dot*w43*ca.cos(phi_1 + w44) + l_probe*phi_1_dot*phi_6_dot*w45*ca.cos(phi_1 + w46) + l_probe*phi_1_dot*phi_7_dot*w47*ca.cos(phi_1 + w48) + l_probe*phi_1_dot*phi_8_dot*w49*ca.cos(phi_1 + w50) + l_probe*phi_1_dot*phi_9_dot*w51*ca.cos(phi_1 + w52) + l_probe*phi_2_dot*phi_3_dot*w39*ca.cos(phi_2 + w40) + l_probe*phi_2_dot*phi_4_dot*w41*ca.cos(phi_2 + w42) + l_probe*phi_2_dot*phi_5_dot*w43*ca.cos(phi_2 + w44) + l_probe*phi_2_dot*phi_6_dot*w45*ca.cos(phi_2 + w46) + l_probe*phi_2_dot*phi_7_dot*w47*ca.cos(phi_2 + w48) + l_probe*phi_2_dot*phi_8_dot*w49*ca.cos(phi_2 + w50) + l_probe*phi_2_dot*phi_9_dot*w51*ca.cos(phi_2 + w52) + l_probe*phi_3_dot*phi_4_dot*w41*ca.cos(phi_3 + w42) + l_probe*phi_3_dot*phi_5_dot*w43*ca.cos(phi_3 + w44) + l_probe*phi_3_dot*phi_6_dot*w45*ca.cos(phi_3 + w46) + l_probe*phi_3_dot*phi_7_dot*w47*ca.cos(phi_3 + w48) + l_probe*phi_3_dot*phi_8_dot*w49*ca.cos(phi_3 + w50) + l_probe*phi_3_dot*phi_9_dot*w51*ca.cos(phi_3 + w52) + l_probe*phi_4_dot*phi_5_dot*w43*ca.cos(phi_4 + w44) + l_probe*phi_4_dot*phi_6_dot*w45*ca.cos(phi_4 + w46) + l_probe*phi_4_dot*phi_7_dot*w47*ca.cos(phi_4 + w48) + l_probe*phi_4_dot*phi_8_dot*w49*ca.cos(phi_4 + w50) + l_probe*phi_4_dot*phi_9_dot*w51*ca.cos(phi_4 + w52) + l_probe*phi_5_dot*phi_6_dot*w45*ca.cos(phi_5 + w46) + l_probe*phi_5_dot*phi_7_dot*w47*ca.cos(phi_5 + w48) + l_probe*phi_5_dot*phi_8_dot*w49*ca.cos(phi_5 + w50) + l_probe*phi_5_dot*phi_9_dot*w51*ca.cos(phi_5 + w52) + l_probe*phi_6_dot*phi_7_dot*w47*ca.cos(phi_6 + w48) + l_probe*phi_6_dot*phi_8_dot*w49*ca.cos(phi_6 + w50) + l_probe*phi_6_dot*phi_9_dot*w51*ca.cos(phi_6 + w52) + l_probe*phi_7_dot*phi_8_dot*w49*ca.cos(phi_7 + w50) + l_probe*phi_7_dot*phi_9_dot*w51*ca.cos(phi_7 + w52) + l_probe*phi_8_dot*phi_9_dot*w51*ca.cos(phi_8 + w52) - a_root*theta_tug_dot*x_tug_dot*w30*ca.sin(theta_tug) - c_link_10*m_link_10*phi_10_dot*x_tug_dot*ca.sin(phi_10) + a_root*c_link_10*m_link_10*phi_10_dot*theta_tug_dot*ca.cos(phi_10 + w28) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_1_dot*ca.cos(phi_1 - phi_10) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_2_dot*ca.cos(phi_10 + w38) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_3_dot*ca.cos(phi_10 + w40) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_4_dot*ca.cos(phi_10 + w42) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_5_dot*ca.cos(phi_10 + w44) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_6_dot*ca.cos(phi_10 + w46) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_7_dot*ca.cos(phi_10 + w48) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_8_dot*ca.cos(phi_10 + w50) + (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot*phi_9_dot*ca.cos(w53),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_joint_1*(w29**2) + (1/2)*k_joint_10*(w53**2) + (1/2)*k_joint_2*((phi_2 - phi_1)**2) + (1/2)*k_joint_3*((phi_3 + w38)**2) + (1/2)*k_joint_4*((phi_4 + w40)**2) + (1/2)*k_joint_5*((phi_5 + w42)**2) + (1/2)*k_joint_6*((phi_6 + w44)**2) + (1/2)*k_joint_7*((phi_7 + w46)**2) + (1/2)*k_joint_8*((phi_8 + w48)**2) + (1/2)*k_joint_9*((phi_9 + w50)**2),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w57*w56*w99 > 0), (1/2)*c_N*((w100 + w57*w56*w99)**2)*w102, 0) + ca.if_else((r_tip - w57*w56*w103 > 0), (1/2)*c_N*((w100 + w57*w56*w103)**2)*w102, 0),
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
    w0 = c_link_9*m_link_9*phi_9_dot + (1/10)*l_probe*m_link_10*phi_9_dot
    w1 = ca.sin(phi_9)
    w2 = c_link_8*m_link_8*phi_8_dot + (1/10)*l_probe*m_link_10*phi_8_dot + (1/10)*l_probe*m_link_9*phi_8_dot
    w3 = ca.sin(phi_8)
    w4 = c_link_7*m_link_7*phi_7_dot + (1/10)*l_probe*m_link_10*phi_7_dot + (1/10)*l_probe*m_link_8*phi_7_dot + (1/10)*l_probe*m_link_9*phi_7_dot
    w5 = ca.sin(phi_7)
    w6 = c_link_6*m_link_6*phi_6_dot + (1/10)*l_probe*m_link_10*phi_6_dot + (1/10)*l_probe*m_link_7*phi_6_dot + (1/10)*l_probe*m_link_8*phi_6_dot + (1/10)*l_probe*m_link_9*phi_6_dot
    w7 = ca.sin(phi_6)
    w8 = c_link_5*m_link_5*phi_5_dot + (1/10)*l_probe*m_link_10*phi_5_dot + (1/10)*l_probe*m_link_6*phi_5_dot + (1/10)*l_probe*m_link_7*phi_5_dot + (1/10)*l_probe*m_link_8*phi_5_dot + (1/10)*l_probe*m_link_9*phi_5_dot
    w9 = ca.sin(phi_5)
    w10 = c_link_4*m_link_4*phi_4_dot + (1/10)*l_probe*m_link_10*phi_4_dot + (1/10)*l_probe*m_link_5*phi_4_dot + (1/10)*l_probe*m_link_6*phi_4_dot + (1/10)*l_probe*m_link_7*phi_4_dot + (1/10)*l_probe*m_link_8*phi_4_dot + (1/10)*l_probe*m_link_9*phi_4_dot
    w11 = ca.sin(phi_4)
    w12 = c_link_3*m_link_3*phi_3_dot + (1/10)*l_probe*m_link_10*phi_3_dot + (1/10)*l_probe*m_link_4*phi_3_dot + (1/10)*l_probe*m_link_5*phi_3_dot + (1/10)*l_probe*m_link_6*phi_3_dot + (1/10)*l_probe*m_link_7*phi_3_dot + (1/10)*l_probe*m_link_8*phi_3_dot + (1/10)*l_probe*m_link_9*phi_3_dot
    w13 = ca.sin(phi_3)
    w14 = c_link_2*m_link_2*phi_2_dot + (1/10)*l_probe*m_link_10*phi_2_dot + (1/10)*l_probe*m_link_3*phi_2_dot + (1/10)*l_probe*m_link_4*phi_2_dot + (1/10)*l_probe*m_link_5*phi_2_dot + (1/10)*l_probe*m_link_6*phi_2_dot + (1/10)*l_probe*m_link_7*phi_2_dot + (1/10)*l_probe*m_link_8*phi_2_dot + (1/10)*l_probe*m_link_9*phi_2_dot
    w15 = ca.sin(phi_2)
    w16 = a_root*m_link_1*theta_tug_dot + a_root*m_link_10*theta_tug_dot + a_root*m_link_2*theta_tug_dot + a_root*m_link_3*theta_tug_dot + a_root*m_link_4*theta_tug_dot + a_root*m_link_5*theta_tug_dot + a_root*m_link_6*theta_tug_dot + a_root*m_link_7*theta_tug_dot + a_root*m_link_8*theta_tug_dot + a_root*m_link_9*theta_tug_dot
    w17 = ca.sin(theta_tug)
    w18 = c_link_1*m_link_1*phi_1_dot + (1/10)*l_probe*m_link_10*phi_1_dot + (1/10)*l_probe*m_link_2*phi_1_dot + (1/10)*l_probe*m_link_3*phi_1_dot + (1/10)*l_probe*m_link_4*phi_1_dot + (1/10)*l_probe*m_link_5*phi_1_dot + (1/10)*l_probe*m_link_6*phi_1_dot + (1/10)*l_probe*m_link_7*phi_1_dot + (1/10)*l_probe*m_link_8*phi_1_dot + (1/10)*l_probe*m_link_9*phi_1_dot
    w19 = ca.sin(phi_1)
    w20 = ca.sin(phi_10)
    w21 = ca.cos(phi_9)
    w22 = ca.cos(phi_8)
    w23 = ca.cos(phi_7)
    w24 = ca.cos(phi_6)
    w25 = ca.cos(phi_5)
    w26 = ca.cos(phi_4)
    w27 = ca.cos(phi_3)
    w28 = ca.cos(phi_2)
    w29 = ca.cos(theta_tug)
    w30 = ca.cos(phi_1)
    w31 = ca.cos(phi_10)
    w32 = -theta_tug
    w33 = (1/10)*c_link_10*l_probe*m_link_10*phi_10_dot
    w34 = -phi_2
    w35 = -phi_3
    w36 = -phi_4
    w37 = -phi_5
    w38 = -phi_6
    w39 = -phi_7
    w40 = -phi_8
    w41 = -phi_9
    w42 = (1/10)*l_probe*m_link_10*y_tug_dot
    w43 = l_probe**2
    w44 = (1/100)*m_link_10*phi_1_dot*w43
    w45 = (1/100)*m_link_10*phi_9_dot*w43
    w46 = (1/10)*c_link_9*l_probe*m_link_9*phi_9_dot
    w47 = (1/100)*m_link_10*phi_2_dot*w43
    w48 = (1/100)*m_link_10*phi_3_dot*w43
    w49 = (1/100)*m_link_10*phi_4_dot*w43
    w50 = (1/100)*m_link_10*phi_5_dot*w43
    w51 = (1/100)*m_link_10*phi_6_dot*w43
    w52 = (1/100)*m_link_10*phi_7_dot*w43
    w53 = (1/100)*m_link_10*phi_8_dot*w43
    w54 = (1/10)*a_root*l_probe*m_link_10*theta_tug_dot
    w55 = (1/10)*l_probe*m_link_9*y_tug_dot
    w56 = (1/100)*m_link_9*phi_1_dot*w43
    w57 = (1/100)*m_link_9*phi_8_dot*w43
    w58 = (1/10)*c_link_8*l_probe*m_link_8*phi_8_dot
    w59 = (1/100)*m_link_9*phi_2_dot*w43
    w60 = (1/100)*m_link_9*phi_3_dot*w43
    w61 = (1/100)*m_link_9*phi_4_dot*w43
    w62 = (1/100)*m_link_9*phi_5_dot*w43
    w63 = (1/100)*m_link_9*phi_6_dot*w43
    w64 = (1/100)*m_link_9*phi_7_dot*w43
    w65 = (1/10)*a_root*l_probe*m_link_9*theta_tug_dot
    w66 = (1/10)*l_probe*m_link_8*y_tug_dot
    w67 = (1/100)*m_link_8*phi_1_dot*w43
    w68 = (1/100)*m_link_8*phi_7_dot*w43
    w69 = (1/10)*c_link_7*l_probe*m_link_7*phi_7_dot
    w70 = (1/100)*m_link_8*phi_2_dot*w43
    w71 = (1/100)*m_link_8*phi_3_dot*w43
    w72 = (1/100)*m_link_8*phi_4_dot*w43
    w73 = (1/100)*m_link_8*phi_5_dot*w43
    w74 = (1/100)*m_link_8*phi_6_dot*w43
    w75 = (1/10)*a_root*l_probe*m_link_8*theta_tug_dot
    w76 = (1/10)*l_probe*m_link_7*y_tug_dot
    w77 = (1/100)*m_link_7*phi_1_dot*w43
    w78 = (1/100)*m_link_7*phi_6_dot*w43
    w79 = (1/10)*c_link_6*l_probe*m_link_6*phi_6_dot
    w80 = (1/100)*m_link_7*phi_2_dot*w43
    w81 = (1/100)*m_link_7*phi_3_dot*w43
    w82 = (1/100)*m_link_7*phi_4_dot*w43
    w83 = (1/100)*m_link_7*phi_5_dot*w43
    w84 = (1/10)*a_root*l_probe*m_link_7*theta_tug_dot
    w85 = (1/10)*l_probe*m_link_6*y_tug_dot
    w86 = (1/100)*m_link_6*phi_1_dot*w43
    w87 = (1/100)*m_link_6*phi_5_dot*w43
    w88 = (1/10)*c_link_5*l_probe*m_link_5*phi_5_dot
    w89 = (1/100)*m_link_6*phi_2_dot*w43
    w90 = (1/100)*m_link_6*phi_3_dot*w43
    w91 = (1/100)*m_link_6*phi_4_dot*w43
    w92 = (1/10)*a_root*l_probe*m_link_6*theta_tug_dot
    w93 = (1/10)*l_probe*m_link_5*y_tug_dot
    w94 = (1/100)*m_link_5*phi_1_dot*w43
    w95 = (1/100)*m_link_5*phi_4_dot*w43
    w96 = (1/10)*c_link_4*l_probe*m_link_4*phi_4_dot
    w97 = (1/100)*m_link_5*phi_2_dot*w43
    w98 = (1/100)*m_link_5*phi_3_dot*w43
    w99 = (1/10)*a_root*l_probe*m_link_5*theta_tug_dot
    w100 = (1/10)*l_probe*m_link_4*y_tug_dot
    w101 = (1/100)*m_link_4*phi_1_dot*w43
    w102 = (1/100)*m_link_4*phi_3_dot*w43
    w103 = (1/10)*c_link_3*l_probe*m_link_3*phi_3_dot
    w104 = (1/100)*m_link_4*phi_2_dot*w43
    w105 = (1/10)*a_root*l_probe*m_link_4*theta_tug_dot
    w106 = (1/10)*l_probe*m_link_3*y_tug_dot
    w107 = (1/100)*m_link_3*phi_1_dot*w43
    w108 = (1/100)*m_link_3*phi_2_dot*w43
    w109 = (1/10)*a_root*l_probe*m_link_3*theta_tug_dot
    w110 = (1/10)*l_probe*m_link_10*x_tug_dot
    w111 = (1/10)*l_probe*m_link_9*x_tug_dot
    w112 = (1/10)*l_probe*m_link_8*x_tug_dot
    w113 = (1/10)*l_probe*m_link_7*x_tug_dot
    w114 = (1/10)*l_probe*m_link_6*x_tug_dot
    w115 = (1/10)*l_probe*m_link_5*x_tug_dot
    w116 = (1/10)*l_probe*m_link_4*x_tug_dot
    w117 = (1/10)*l_probe*m_link_3*x_tug_dot
    w118 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_link_1*x_tug_dot + m_link_10*x_tug_dot + m_link_2*x_tug_dot + m_link_3*x_tug_dot + m_link_4*x_tug_dot + m_link_5*x_tug_dot + m_link_6*x_tug_dot + m_link_7*x_tug_dot + m_link_8*x_tug_dot + m_link_9*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w2*w3 - w4*w5 - w6*w7 - w8*w9 - w10*w11 - w12*w13 - w14*w15 - w16*w17 - w18*w19 - c_link_10*m_link_10*phi_10_dot*w20,
        m_debris*y_debris_dot + m_link_1*y_tug_dot + m_link_10*y_tug_dot + m_link_2*y_tug_dot + m_link_3*y_tug_dot + m_link_4*y_tug_dot + m_link_5*y_tug_dot + m_link_6*y_tug_dot + m_link_7*y_tug_dot + m_link_8*y_tug_dot + m_link_9*y_tug_dot + m_tug*y_tug_dot + w0*w21 + w2*w22 + w4*w23 + w6*w24 + w8*w25 + w10*w26 + w12*w27 + w14*w28 + w16*w29 + w18*w30 + c_link_10*m_link_10*phi_10_dot*w31,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_link_1*phi_1_dot + J_link_10*phi_10_dot + J_link_2*phi_2_dot + J_link_3*phi_3_dot + J_link_4*phi_4_dot + J_link_5*phi_5_dot + J_link_6*phi_6_dot + J_link_7*phi_7_dot + J_link_8*phi_8_dot + J_link_9*phi_9_dot + J_tug*theta_tug_dot + (c_link_10*m_link_10*y_tug_dot + c_link_10*m_link_10*phi_10_dot*x_tug)*w31 + (a_root*c_link_10*m_link_10*phi_10_dot + a_root*c_link_10*m_link_10*theta_tug_dot)*ca.cos(phi_10 + w32) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_1_dot)*ca.cos(phi_1 - phi_10) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_2_dot)*ca.cos(phi_10 + w34) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_3_dot)*ca.cos(phi_10 + w35) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_4_dot)*ca.cos(phi_10 + w36) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_5_dot)*ca.cos(phi_10 + w37) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_6_dot)*ca.cos(phi_10 + w38) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_7_dot)*ca.cos(phi_10 + w39) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_8_dot)*ca.cos(phi_10 + w40) + (w33 + (1/10)*c_link_10*l_probe*m_link_10*phi_9_dot)*ca.cos(phi_10 + w41) + (c_link_9*m_link_9*y_tug_dot + w42 + c_link_9*m_link_9*phi_9_dot*x_tug + (1/10)*l_probe*m_link_10*phi_9_dot*x_tug)*w21 + (w44 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_1_dot + w46)*ca.cos(phi_1 + w41) + (w47 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_2_dot + w46)*ca.cos(phi_2 + w41) + (w48 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_3_dot + w46)*ca.cos(phi_3 + w41) + (w49 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_4_dot + w46)*ca.cos(phi_4 + w41) + (w50 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_5_dot + w46)*ca.cos(phi_5 + w41) + (w51 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_6_dot + w46)*ca.cos(phi_6 + w41) + (w52 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_7_dot + w46)*ca.cos(phi_7 + w41) + (w53 + w45 + (1/10)*c_link_9*l_probe*m_link_9*phi_8_dot + w46)*ca.cos(phi_8 + w41) + (a_root*c_link_9*m_link_9*phi_9_dot + a_root*c_link_9*m_link_9*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_9_dot + w54)*ca.cos(phi_9 + w32) + (c_link_8*m_link_8*y_tug_dot + w42 + w55 + c_link_8*m_link_8*phi_8_dot*x_tug + (1/10)*l_probe*m_link_10*phi_8_dot*x_tug + (1/10)*l_probe*m_link_9*phi_8_dot*x_tug)*w22 + (w44 + w53 + w56 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_1_dot + w58)*ca.cos(phi_1 + w40) + (w47 + w53 + w59 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_2_dot + w58)*ca.cos(phi_2 + w40) + (w48 + w53 + w60 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_3_dot + w58)*ca.cos(phi_3 + w40) + (w49 + w53 + w61 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_4_dot + w58)*ca.cos(phi_4 + w40) + (w50 + w53 + w62 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_5_dot + w58)*ca.cos(phi_5 + w40) + (w51 + w53 + w63 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_6_dot + w58)*ca.cos(phi_6 + w40) + (w52 + w53 + w64 + w57 + (1/10)*c_link_8*l_probe*m_link_8*phi_7_dot + w58)*ca.cos(phi_7 + w40) + (a_root*c_link_8*m_link_8*phi_8_dot + a_root*c_link_8*m_link_8*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_8_dot + w54 + (1/10)*a_root*l_probe*m_link_9*phi_8_dot + w65)*ca.cos(phi_8 + w32) + (c_link_7*m_link_7*y_tug_dot + w42 + w66 + w55 + c_link_7*m_link_7*phi_7_dot*x_tug + (1/10)*l_probe*m_link_10*phi_7_dot*x_tug + (1/10)*l_probe*m_link_8*phi_7_dot*x_tug + (1/10)*l_probe*m_link_9*phi_7_dot*x_tug)*w23 + (w44 + w52 + w67 + w68 + w56 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_1_dot + w69)*ca.cos(phi_1 + w39) + (w47 + w52 + w70 + w68 + w59 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_2_dot + w69)*ca.cos(phi_2 + w39) + (w48 + w52 + w71 + w68 + w60 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_3_dot + w69)*ca.cos(phi_3 + w39) + (w49 + w52 + w72 + w68 + w61 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_4_dot + w69)*ca.cos(phi_4 + w39) + (w50 + w52 + w73 + w68 + w62 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_5_dot + w69)*ca.cos(phi_5 + w39) + (w51 + w52 + w74 + w68 + w63 + w64 + (1/10)*c_link_7*l_probe*m_link_7*phi_6_dot + w69)*ca.cos(phi_6 + w39) + (a_root*c_link_7*m_link_7*phi_7_dot + a_root*c_link_7*m_link_7*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_7_dot + w54 + (1/10)*a_root*l_probe*m_link_8*phi_7_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_7_dot + w65)*ca.cos(phi_7 + w32) + (c_link_6*m_link_6*y_tug_dot + w42 + w76 + w66 + w55 + c_link_6*m_link_6*phi_6_dot*x_tug + (1/10)*l_probe*m_link_10*phi_6_dot*x_tug + (1/10)*l_probe*m_link_7*phi_6_dot*x_tug + (1/10)*l_probe*m_link_8*phi_6_dot*x_tug + (1/10)*l_probe*m_link_9*phi_6_dot*x_tug)*w24 + (w44 + w51 + w77 + w78 + w67 + w74 + w56 + w63 + (1/10)*c_link_6*l_probe*m_link_6*phi_1_dot + w79)*ca.cos(phi_1 + w38) + (w47 + w51 + w80 + w78 + w70 + w74 + w59 + w63 + (1/10)*c_link_6*l_probe*m_link_6*phi_2_dot + w79)*ca.cos(phi_2 + w38) + (w48 + w51 + w81 + w78 + w71 + w74 + w60 + w63 + (1/10)*c_link_6*l_probe*m_link_6*phi_3_dot + w79)*ca.cos(phi_3 + w38) + (w49 + w51 + w82 + w78 + w72 + w74 + w61 + w63 + (1/10)*c_link_6*l_probe*m_link_6*phi_4_dot + w79)*ca.cos(phi_4 + w38) + (w50 + w51 + w83 + w78 + w73 + w74 + w62 + w63 + (1/10)*c_link_6*l_probe*m_link_6*phi_5_dot + w79)*ca.cos(phi_5 + w38) + (a_root*c_link_6*m_link_6*phi_6_dot + a_root*c_link_6*m_link_6*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_6_dot + w54 + (1/10)*a_root*l_probe*m_link_7*phi_6_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_6_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_6_dot + w65)*ca.cos(phi_6 + w32) + (c_link_5*m_link_5*y_tug_dot + w42 + w85 + w76 + w66 + w55 + c_link_5*m_link_5*phi_5_dot*x_tug + (1/10)*l_probe*m_link_10*phi_5_dot*x_tug + (1/10)*l_probe*m_link_6*phi_5_dot*x_tug + (1/10)*l_probe*m_link_7*phi_5_dot*x_tug + (1/10)*l_probe*m_link_8*phi_5_dot*x_tug + (1/10)*l_probe*m_link_9*phi_5_dot*x_tug)*w25 + (w44 + w50 + w86 + w87 + w77 + w83 + w67 + w73 + w56 + w62 + (1/10)*c_link_5*l_probe*m_link_5*phi_1_dot + w88)*ca.cos(phi_1 + w37) + (w47 + w50 + w89 + w87 + w80 + w83 + w70 + w73 + w59 + w62 + (1/10)*c_link_5*l_probe*m_link_5*phi_2_dot + w88)*ca.cos(phi_2 + w37) + (w48 + w50 + w90 + w87 + w81 + w83 + w71 + w73 + w60 + w62 + (1/10)*c_link_5*l_probe*m_link_5*phi_3_dot + w88)*ca.cos(phi_3 + w37) + (w49 + w50 + w91 + w87 + w82 + w83 + w72 + w73 + w61 + w62 + (1/10)*c_link_5*l_probe*m_link_5*phi_4_dot + w88)*ca.cos(phi_4 + w37) + (a_root*c_link_5*m_link_5*phi_5_dot + a_root*c_link_5*m_link_5*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_5_dot + w54 + (1/10)*a_root*l_probe*m_link_6*phi_5_dot + w92 + (1/10)*a_root*l_probe*m_link_7*phi_5_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_5_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_5_dot + w65)*ca.cos(phi_5 + w32) + (c_link_4*m_link_4*y_tug_dot + w42 + w93 + w85 + w76 + w66 + w55 + c_link_4*m_link_4*phi_4_dot*x_tug + (1/10)*l_probe*m_link_10*phi_4_dot*x_tug + (1/10)*l_probe*m_link_5*phi_4_dot*x_tug + (1/10)*l_probe*m_link_6*phi_4_dot*x_tug + (1/10)*l_probe*m_link_7*phi_4_dot*x_tug + (1/10)*l_probe*m_link_8*phi_4_dot*x_tug + (1/10)*l_probe*m_link_9*phi_4_dot*x_tug)*w26 + (w44 + w49 + w94 + w95 + w86 + w91 + w77 + w82 + w67 + w72 + w56 + w61 + (1/10)*c_link_4*l_probe*m_link_4*phi_1_dot + w96)*ca.cos(phi_1 + w36) + (w47 + w49 + w97 + w95 + w89 + w91 + w80 + w82 + w70 + w72 + w59 + w61 + (1/10)*c_link_4*l_probe*m_link_4*phi_2_dot + w96)*ca.cos(phi_2 + w36) + (w48 + w49 + w98 + w95 + w90 + w91 + w81 + w82 + w71 + w72 + w60 + w61 + (1/10)*c_link_4*l_probe*m_link_4*phi_3_dot + w96)*ca.cos(phi_3 + w36) + (a_root*c_link_4*m_link_4*phi_4_dot + a_root*c_link_4*m_link_4*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_4_dot + w54 + (1/10)*a_root*l_probe*m_link_5*phi_4_dot + w99 + (1/10)*a_root*l_probe*m_link_6*phi_4_dot + w92 + (1/10)*a_root*l_probe*m_link_7*phi_4_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_4_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_4_dot + w65)*ca.cos(phi_4 + w32) + (c_link_3*m_link_3*y_tug_dot + w42 + w100 + w93 + w85 + w76 + w66 + w55 + c_link_3*m_link_3*phi_3_dot*x_tug + (1/10)*l_probe*m_link_10*phi_3_dot*x_tug + (1/10)*l_probe*m_link_4*phi_3_dot*x_tug + (1/10)*l_probe*m_link_5*phi_3_dot*x_tug + (1/10)*l_probe*m_link_6*phi_3_dot*x_tug + (1/10)*l_probe*m_link_7*phi_3_dot*x_tug + (1/10)*l_probe*m_link_8*phi_3_dot*x_tug + (1/10)*l_probe*m_link_9*phi_3_dot*x_tug)*w27 + (w44 + w48 + w101 + w102 + w94 + w98 + w86 + w90 + w77 + w81 + w67 + w71 + w56 + w60 + (1/10)*c_link_3*l_probe*m_link_3*phi_1_dot + w103)*ca.cos(phi_1 + w35) + (w47 + w48 + w104 + w102 + w97 + w98 + w89 + w90 + w80 + w81 + w70 + w71 + w59 + w60 + (1/10)*c_link_3*l_probe*m_link_3*phi_2_dot + w103)*ca.cos(phi_2 + w35) + (a_root*c_link_3*m_link_3*phi_3_dot + a_root*c_link_3*m_link_3*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_3_dot + w54 + (1/10)*a_root*l_probe*m_link_4*phi_3_dot + w105 + (1/10)*a_root*l_probe*m_link_5*phi_3_dot + w99 + (1/10)*a_root*l_probe*m_link_6*phi_3_dot + w92 + (1/10)*a_root*l_probe*m_link_7*phi_3_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_3_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_3_dot + w65)*ca.cos(phi_3 + w32) + (c_link_2*m_link_2*y_tug_dot + w42 + w106 + w100 + w93 + w85 + w76 + w66 + w55 + c_link_2*m_link_2*phi_2_dot*x_tug + (1/10)*l_probe*m_link_10*phi_2_dot*x_tug + (1/10)*l_probe*m_link_3*phi_2_dot*x_tug + (1/10)*l_probe*m_link_4*phi_2_dot*x_tug + (1/10)*l_probe*m_link_5*phi_2_dot*x_tug + (1/10)*l_probe*m_link_6*phi_2_dot*x_tug + (1/10)*l_probe*m_link_7*phi_2_dot*x_tug + (1/10)*l_probe*m_link_8*phi_2_dot*x_tug + (1/10)*l_probe*m_link_9*phi_2_dot*x_tug)*w28 + (w44 + w47 + w107 + w108 + w101 + w104 + w94 + w97 + w86 + w89 + w77 + w80 + w67 + w70 + w56 + w59 + (1/10)*c_link_2*l_probe*m_link_2*phi_1_dot + (1/10)*c_link_2*l_probe*m_link_2*phi_2_dot)*ca.cos(phi_1 + w34) + (a_root*c_link_2*m_link_2*phi_2_dot + a_root*c_link_2*m_link_2*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_2_dot + w54 + (1/10)*a_root*l_probe*m_link_3*phi_2_dot + w109 + (1/10)*a_root*l_probe*m_link_4*phi_2_dot + w105 + (1/10)*a_root*l_probe*m_link_5*phi_2_dot + w99 + (1/10)*a_root*l_probe*m_link_6*phi_2_dot + w92 + (1/10)*a_root*l_probe*m_link_7*phi_2_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_2_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_2_dot + w65)*ca.cos(phi_2 + w32) + (a_root*m_link_1*y_tug_dot + a_root*m_link_10*y_tug_dot + a_root*m_link_2*y_tug_dot + a_root*m_link_3*y_tug_dot + a_root*m_link_4*y_tug_dot + a_root*m_link_5*y_tug_dot + a_root*m_link_6*y_tug_dot + a_root*m_link_7*y_tug_dot + a_root*m_link_8*y_tug_dot + a_root*m_link_9*y_tug_dot + a_root*m_link_1*theta_tug_dot*x_tug + a_root*m_link_10*theta_tug_dot*x_tug + a_root*m_link_2*theta_tug_dot*x_tug + a_root*m_link_3*theta_tug_dot*x_tug + a_root*m_link_4*theta_tug_dot*x_tug + a_root*m_link_5*theta_tug_dot*x_tug + a_root*m_link_6*theta_tug_dot*x_tug + a_root*m_link_7*theta_tug_dot*x_tug + a_root*m_link_8*theta_tug_dot*x_tug + a_root*m_link_9*theta_tug_dot*x_tug)*w29 + (c_link_1*m_link_1*y_tug_dot + w42 + (1/10)*l_probe*m_link_2*y_tug_dot + w106 + w100 + w93 + w85 + w76 + w66 + w55 + c_link_1*m_link_1*phi_1_dot*x_tug + (1/10)*l_probe*m_link_10*phi_1_dot*x_tug + (1/10)*l_probe*m_link_2*phi_1_dot*x_tug + (1/10)*l_probe*m_link_3*phi_1_dot*x_tug + (1/10)*l_probe*m_link_4*phi_1_dot*x_tug + (1/10)*l_probe*m_link_5*phi_1_dot*x_tug + (1/10)*l_probe*m_link_6*phi_1_dot*x_tug + (1/10)*l_probe*m_link_7*phi_1_dot*x_tug + (1/10)*l_probe*m_link_8*phi_1_dot*x_tug + (1/10)*l_probe*m_link_9*phi_1_dot*x_tug)*w30 + (a_root*c_link_1*m_link_1*phi_1_dot + a_root*c_link_1*m_link_1*theta_tug_dot + (1/10)*a_root*l_probe*m_link_10*phi_1_dot + w54 + (1/10)*a_root*l_probe*m_link_2*phi_1_dot + (1/10)*a_root*l_probe*m_link_2*theta_tug_dot + (1/10)*a_root*l_probe*m_link_3*phi_1_dot + w109 + (1/10)*a_root*l_probe*m_link_4*phi_1_dot + w105 + (1/10)*a_root*l_probe*m_link_5*phi_1_dot + w99 + (1/10)*a_root*l_probe*m_link_6*phi_1_dot + w92 + (1/10)*a_root*l_probe*m_link_7*phi_1_dot + w84 + (1/10)*a_root*l_probe*m_link_8*phi_1_dot + w75 + (1/10)*a_root*l_probe*m_link_9*phi_1_dot + w65)*ca.cos(phi_1 + w32) - (c_link_10*m_link_10*x_tug_dot - c_link_10*m_link_10*phi_10_dot*y_tug)*w20 - (c_link_9*m_link_9*x_tug_dot + w110 - c_link_9*m_link_9*phi_9_dot*y_tug - (1/10)*l_probe*m_link_10*phi_9_dot*y_tug)*w1 - (c_link_8*m_link_8*x_tug_dot + w110 + w111 - c_link_8*m_link_8*phi_8_dot*y_tug - (1/10)*l_probe*m_link_10*phi_8_dot*y_tug - (1/10)*l_probe*m_link_9*phi_8_dot*y_tug)*w3 - (c_link_7*m_link_7*x_tug_dot + w110 + w112 + w111 - c_link_7*m_link_7*phi_7_dot*y_tug - (1/10)*l_probe*m_link_10*phi_7_dot*y_tug - (1/10)*l_probe*m_link_8*phi_7_dot*y_tug - (1/10)*l_probe*m_link_9*phi_7_dot*y_tug)*w5 - (c_link_6*m_link_6*x_tug_dot + w110 + w113 + w112 + w111 - c_link_6*m_link_6*phi_6_dot*y_tug - (1/10)*l_probe*m_link_10*phi_6_dot*y_tug - (1/10)*l_probe*m_link_7*phi_6_dot*y_tug - (1/10)*l_probe*m_link_8*phi_6_dot*y_tug - (1/10)*l_probe*m_link_9*phi_6_dot*y_tug)*w7 - (c_link_5*m_link_5*x_tug_dot + w110 + w114 + w113 + w112 + w111 - c_link_5*m_link_5*phi_5_dot*y_tug - (1/10)*l_probe*m_link_10*phi_5_dot*y_tug - (1/10)*l_probe*m_link_6*phi_5_dot*y_tug - (1/10)*l_probe*m_link_7*phi_5_dot*y_tug - (1/10)*l_probe*m_link_8*phi_5_dot*y_tug - (1/10)*l_probe*m_link_9*phi_5_dot*y_tug)*w9 - (c_link_4*m_link_4*x_tug_dot + w110 + w115 + w114 + w113 + w112 + w111 - c_link_4*m_link_4*phi_4_dot*y_tug - (1/10)*l_probe*m_link_10*phi_4_dot*y_tug - (1/10)*l_probe*m_link_5*phi_4_dot*y_tug - (1/10)*l_probe*m_link_6*phi_4_dot*y_tug - (1/10)*l_probe*m_link_7*phi_4_dot*y_tug - (1/10)*l_probe*m_link_8*phi_4_dot*y_tug - (1/10)*l_probe*m_link_9*phi_4_dot*y_tug)*w11 - (c_link_3*m_link_3*x_tug_dot + w110 + w116 + w115 + w114 + w113 + w112 + w111 - c_link_3*m_link_3*phi_3_dot*y_tug - (1/10)*l_probe*m_link_10*phi_3_dot*y_tug - (1/10)*l_probe*m_link_4*phi_3_dot*y_tug - (1/10)*l_probe*m_link_5*phi_3_dot*y_tug - (1/10)*l_probe*m_link_6*phi_3_dot*y_tug - (1/10)*l_probe*m_link_7*phi_3_dot*y_tug - (1/10)*l_probe*m_link_8*phi_3_dot*y_tug - (1/10)*l_probe*m_link_9*phi_3_dot*y_tug)*w13 - (c_link_2*m_link_2*x_tug_dot + w110 + w117 + w116 + w115 + w114 + w113 + w112 + w111 - c_link_2*m_link_2*phi_2_dot*y_tug - (1/10)*l_probe*m_link_10*phi_2_dot*y_tug - (1/10)*l_probe*m_link_3*phi_2_dot*y_tug - (1/10)*l_probe*m_link_4*phi_2_dot*y_tug - (1/10)*l_probe*m_link_5*phi_2_dot*y_tug - (1/10)*l_probe*m_link_6*phi_2_dot*y_tug - (1/10)*l_probe*m_link_7*phi_2_dot*y_tug - (1/10)*l_probe*m_link_8*phi_2_dot*y_tug - (1/10)*l_probe*m_link_9*phi_2_dot*y_tug)*w15 - (a_root*m_link_1*x_tug_dot + a_root*m_link_10*x_tug_dot + a_root*m_link_2*x_tug_dot + a_root*m_link_3*x_tug_dot + a_root*m_link_4*x_tug_dot + a_root*m_link_5*x_tug_dot + a_root*m_link_6*x_tug_dot + a_root*m_link_7*x_tug_dot + a_root*m_link_8*x_tug_dot + a_root*m_link_9*x_tug_dot - a_root*m_link_1*theta_tug_dot*y_tug - a_root*m_link_10*theta_tug_dot*y_tug - a_root*m_link_2*theta_tug_dot*y_tug - a_root*m_link_3*theta_tug_dot*y_tug - a_root*m_link_4*theta_tug_dot*y_tug - a_root*m_link_5*theta_tug_dot*y_tug - a_root*m_link_6*theta_tug_dot*y_tug - a_root*m_link_7*theta_tug_dot*y_tug - a_root*m_link_8*theta_tug_dot*y_tug - a_root*m_link_9*theta_tug_dot*y_tug)*w17 - (c_link_1*m_link_1*x_tug_dot + w110 + (1/10)*l_probe*m_link_2*x_tug_dot + w117 + w116 + w115 + w114 + w113 + w112 + w111 - c_link_1*m_link_1*phi_1_dot*y_tug - (1/10)*l_probe*m_link_10*phi_1_dot*y_tug - (1/10)*l_probe*m_link_2*phi_1_dot*y_tug - (1/10)*l_probe*m_link_3*phi_1_dot*y_tug - (1/10)*l_probe*m_link_4*phi_1_dot*y_tug - (1/10)*l_probe*m_link_5*phi_1_dot*y_tug - (1/10)*l_probe*m_link_6*phi_1_dot*y_tug - (1/10)*l_probe*m_link_7*phi_1_dot*y_tug - (1/10)*l_probe*m_link_8*phi_1_dot*y_tug - (1/10)*l_probe*m_link_9*phi_1_dot*y_tug)*w19 + m_debris*x_debris*y_debris_dot + m_link_1*phi_1_dot*(c_link_1**2) + m_link_1*theta_tug_dot*w118 + m_link_1*x_tug*y_tug_dot + m_link_10*phi_10_dot*(c_link_10**2) + m_link_10*theta_tug_dot*w118 + m_link_10*x_tug*y_tug_dot + m_link_2*phi_2_dot*(c_link_2**2) + m_link_2*theta_tug_dot*w118 + m_link_2*x_tug*y_tug_dot + m_link_3*phi_3_dot*(c_link_3**2) + m_link_3*theta_tug_dot*w118 + m_link_3*x_tug*y_tug_dot + m_link_4*phi_4_dot*(c_link_4**2) + m_link_4*theta_tug_dot*w118 + m_link_4*x_tug*y_tug_dot + m_link_5*phi_5_dot*(c_link_5**2) + m_link_5*theta_tug_dot*w118 + m_link_5*x_tug*y_tug_dot + m_link_6*phi_6_dot*(c_link_6**2) + m_link_6*theta_tug_dot*w118 + m_link_6*x_tug*y_tug_dot + m_link_7*phi_7_dot*(c_link_7**2) + m_link_7*theta_tug_dot*w118 + m_link_7*x_tug*y_tug_dot + m_link_8*phi_8_dot*(c_link_8**2) + m_link_8*theta_tug_dot*w118 + m_link_8*x_tug*y_tug_dot + m_link_9*phi_9_dot*(c_link_9**2) + m_link_9*theta_tug_dot*w118 + m_link_9*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_link_1*x_tug_dot*y_tug - m_link_10*x_tug_dot*y_tug - m_link_2*x_tug_dot*y_tug - m_link_3*x_tug_dot*y_tug - m_link_4*x_tug_dot*y_tug - m_link_5*x_tug_dot*y_tug - m_link_6*x_tug_dot*y_tug - m_link_7*x_tug_dot*y_tug - m_link_8*x_tug_dot*y_tug - m_link_9*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w44 + w47 + w48 + w49 + w50 + w51 + w52 + w53 + w45 + (1/100)*m_link_2*phi_1_dot*w43 + w107 + w108 + w101 + w104 + w102 + w94 + w97 + w98 + w95 + w86 + w89 + w90 + w91 + w87 + w77 + w80 + w81 + w82 + w83 + w78 + w67 + w70 + w71 + w72 + w73 + w74 + w68 + w56 + w59 + w60 + w61 + w62 + w63 + w64 + w57,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_10 + m_link_2 + m_link_3 + m_link_4 + m_link_5 + m_link_6 + m_link_7 + m_link_8 + m_link_9 + m_tug
    w1 = 1/w0
    w2 = (1/10)*l_probe*m_link_10
    w3 = ca.cos(phi_9)
    w4 = (1/10)*l_probe*m_link_9
    w5 = ca.cos(phi_8)
    w6 = (1/10)*l_probe*m_link_8
    w7 = ca.cos(phi_7)
    w8 = (1/10)*l_probe*m_link_7
    w9 = ca.cos(phi_6)
    w10 = (1/10)*l_probe*m_link_6
    w11 = ca.cos(phi_5)
    w12 = (1/10)*l_probe*m_link_5
    w13 = ca.cos(phi_4)
    w14 = (1/10)*l_probe*m_link_4
    w15 = ca.cos(phi_3)
    w16 = (1/10)*l_probe*m_link_3
    w17 = ca.cos(phi_2)
    w18 = ca.cos(theta_tug)
    w19 = ca.cos(phi_1)
    w20 = ca.cos(phi_10)
    w21 = -(1/10)*l_probe*m_link_10
    w22 = ca.sin(phi_9)
    w23 = -(1/10)*l_probe*m_link_9
    w24 = ca.sin(phi_8)
    w25 = -(1/10)*l_probe*m_link_8
    w26 = ca.sin(phi_7)
    w27 = -(1/10)*l_probe*m_link_7
    w28 = ca.sin(phi_6)
    w29 = -(1/10)*l_probe*m_link_6
    w30 = ca.sin(phi_5)
    w31 = -(1/10)*l_probe*m_link_5
    w32 = ca.sin(phi_4)
    w33 = -(1/10)*l_probe*m_link_4
    w34 = ca.sin(phi_3)
    w35 = -(1/10)*l_probe*m_link_3
    w36 = ca.sin(phi_2)
    w37 = ca.sin(theta_tug)
    w38 = ca.sin(phi_1)
    w39 = ca.sin(phi_10)
    w40 = a_root**2
    w41 = x_tug**2
    w42 = y_tug**2
    w43 = l_probe**2
    w44 = (1/50)*m_link_10*w43
    w45 = w44 + (1/5)*c_link_9*l_probe*m_link_9
    w46 = -phi_9
    w47 = (1/5)*a_root*l_probe*m_link_10
    w48 = -theta_tug
    w49 = (1/5)*l_probe*m_link_10*x_tug
    w50 = (1/50)*m_link_9*w43
    w51 = w44 + w50 + (1/5)*c_link_8*l_probe*m_link_8
    w52 = -phi_8
    w53 = (1/5)*a_root*l_probe*m_link_9
    w54 = (1/5)*l_probe*m_link_9*x_tug
    w55 = (1/50)*m_link_8*w43
    w56 = w44 + w55 + w50 + (1/5)*c_link_7*l_probe*m_link_7
    w57 = -phi_7
    w58 = (1/5)*a_root*l_probe*m_link_8
    w59 = (1/5)*l_probe*m_link_8*x_tug
    w60 = (1/50)*m_link_7*w43
    w61 = w44 + w60 + w55 + w50 + (1/5)*c_link_6*l_probe*m_link_6
    w62 = -phi_6
    w63 = (1/5)*a_root*l_probe*m_link_7
    w64 = (1/5)*l_probe*m_link_7*x_tug
    w65 = (1/50)*m_link_6*w43
    w66 = w44 + w65 + w60 + w55 + w50 + (1/5)*c_link_5*l_probe*m_link_5
    w67 = -phi_5
    w68 = (1/5)*a_root*l_probe*m_link_6
    w69 = (1/5)*l_probe*m_link_6*x_tug
    w70 = (1/50)*m_link_5*w43
    w71 = w44 + w70 + w65 + w60 + w55 + w50 + (1/5)*c_link_4*l_probe*m_link_4
    w72 = -phi_4
    w73 = (1/5)*a_root*l_probe*m_link_5
    w74 = (1/5)*l_probe*m_link_5*x_tug
    w75 = (1/50)*m_link_4*w43
    w76 = w44 + w75 + w70 + w65 + w60 + w55 + w50 + (1/5)*c_link_3*l_probe*m_link_3
    w77 = -phi_3
    w78 = (1/5)*a_root*l_probe*m_link_4
    w79 = (1/5)*l_probe*m_link_4*x_tug
    w80 = (1/50)*m_link_3*w43
    w81 = -phi_2
    w82 = (1/5)*a_root*l_probe*m_link_3
    w83 = (1/5)*l_probe*m_link_3*x_tug
    w84 = -(1/5)*l_probe*m_link_10*y_tug
    w85 = -(1/5)*l_probe*m_link_9*y_tug
    w86 = -(1/5)*l_probe*m_link_8*y_tug
    w87 = -(1/5)*l_probe*m_link_7*y_tug
    w88 = -(1/5)*l_probe*m_link_6*y_tug
    w89 = -(1/5)*l_probe*m_link_5*y_tug
    w90 = -(1/5)*l_probe*m_link_4*y_tug
    w91 = -(1/5)*l_probe*m_link_3*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_link_1*x_tug + m_link_10*x_tug + m_link_2*x_tug + m_link_3*x_tug + m_link_4*x_tug + m_link_5*x_tug + m_link_6*x_tug + m_link_7*x_tug + m_link_8*x_tug + m_link_9*x_tug + m_tug*x_tug + (c_link_9*m_link_9 + w2)*w3 + (c_link_8*m_link_8 + w2 + w4)*w5 + (c_link_7*m_link_7 + w2 + w6 + w4)*w7 + (c_link_6*m_link_6 + w2 + w8 + w6 + w4)*w9 + (c_link_5*m_link_5 + w2 + w10 + w8 + w6 + w4)*w11 + (c_link_4*m_link_4 + w2 + w12 + w10 + w8 + w6 + w4)*w13 + (c_link_3*m_link_3 + w2 + w14 + w12 + w10 + w8 + w6 + w4)*w15 + (c_link_2*m_link_2 + w2 + w16 + w14 + w12 + w10 + w8 + w6 + w4)*w17 + (a_root*m_link_1 + a_root*m_link_10 + a_root*m_link_2 + a_root*m_link_3 + a_root*m_link_4 + a_root*m_link_5 + a_root*m_link_6 + a_root*m_link_7 + a_root*m_link_8 + a_root*m_link_9)*w18 + (c_link_1*m_link_1 + w2 + (1/10)*l_probe*m_link_2 + w16 + w14 + w12 + w10 + w8 + w6 + w4)*w19 + c_link_10*m_link_10*w20),
        w1*(m_debris*y_debris + m_link_1*y_tug + m_link_10*y_tug + m_link_2*y_tug + m_link_3*y_tug + m_link_4*y_tug + m_link_5*y_tug + m_link_6*y_tug + m_link_7*y_tug + m_link_8*y_tug + m_link_9*y_tug + m_tug*y_tug - (-c_link_9*m_link_9 + w21)*w22 - (-c_link_8*m_link_8 + w21 + w23)*w24 - (-c_link_7*m_link_7 + w21 + w25 + w23)*w26 - (-c_link_6*m_link_6 + w21 + w27 + w25 + w23)*w28 - (-c_link_5*m_link_5 + w21 + w29 + w27 + w25 + w23)*w30 - (-c_link_4*m_link_4 + w21 + w31 + w29 + w27 + w25 + w23)*w32 - (-c_link_3*m_link_3 + w21 + w33 + w31 + w29 + w27 + w25 + w23)*w34 - (-c_link_2*m_link_2 + w21 + w35 + w33 + w31 + w29 + w27 + w25 + w23)*w36 - (-a_root*m_link_1 - a_root*m_link_10 - a_root*m_link_2 - a_root*m_link_3 - a_root*m_link_4 - a_root*m_link_5 - a_root*m_link_6 - a_root*m_link_7 - a_root*m_link_8 - a_root*m_link_9)*w37 - (-c_link_1*m_link_1 + w21 - (1/10)*l_probe*m_link_2 + w35 + w33 + w31 + w29 + w27 + w25 + w23)*w38 + c_link_10*m_link_10*w39),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_link_1 + J_link_10 + J_link_2 + J_link_3 + J_link_4 + J_link_5 + J_link_6 + J_link_7 + J_link_8 + J_link_9 + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_link_1*w40 + m_link_1*(c_link_1**2) + m_link_1*w41 + m_link_1*w42 + m_link_10*w40 + m_link_10*(c_link_10**2) + m_link_10*w41 + m_link_10*w42 + m_link_2*w40 + m_link_2*(c_link_2**2) + m_link_2*w41 + m_link_2*w42 + m_link_3*w40 + m_link_3*(c_link_3**2) + m_link_3*w41 + m_link_3*w42 + m_link_4*w40 + m_link_4*(c_link_4**2) + m_link_4*w41 + m_link_4*w42 + m_link_5*w40 + m_link_5*(c_link_5**2) + m_link_5*w41 + m_link_5*w42 + m_link_6*w40 + m_link_6*(c_link_6**2) + m_link_6*w41 + m_link_6*w42 + m_link_7*w40 + m_link_7*(c_link_7**2) + m_link_7*w41 + m_link_7*w42 + m_link_8*w40 + m_link_8*(c_link_8**2) + m_link_8*w41 + m_link_8*w42 + m_link_9*w40 + m_link_9*(c_link_9**2) + m_link_9*w41 + m_link_9*w42 + m_tug*w41 + m_tug*w42 + w45*ca.cos(phi_1 + w46) + w45*ca.cos(phi_2 + w46) + w45*ca.cos(phi_3 + w46) + w45*ca.cos(phi_4 + w46) + w45*ca.cos(phi_5 + w46) + w45*ca.cos(phi_6 + w46) + w45*ca.cos(phi_7 + w46) + w45*ca.cos(phi_8 + w46) + (2*a_root*c_link_9*m_link_9 + w47)*ca.cos(phi_9 + w48) + (2*c_link_9*m_link_9*x_tug + w49)*w3 + w51*ca.cos(phi_1 + w52) + w51*ca.cos(phi_2 + w52) + w51*ca.cos(phi_3 + w52) + w51*ca.cos(phi_4 + w52) + w51*ca.cos(phi_5 + w52) + w51*ca.cos(phi_6 + w52) + w51*ca.cos(phi_7 + w52) + (2*a_root*c_link_8*m_link_8 + w47 + w53)*ca.cos(phi_8 + w48) + (2*c_link_8*m_link_8*x_tug + w49 + w54)*w5 + w56*ca.cos(phi_1 + w57) + w56*ca.cos(phi_2 + w57) + w56*ca.cos(phi_3 + w57) + w56*ca.cos(phi_4 + w57) + w56*ca.cos(phi_5 + w57) + w56*ca.cos(phi_6 + w57) + (2*a_root*c_link_7*m_link_7 + w47 + w58 + w53)*ca.cos(phi_7 + w48) + (2*c_link_7*m_link_7*x_tug + w49 + w59 + w54)*w7 + w61*ca.cos(phi_1 + w62) + w61*ca.cos(phi_2 + w62) + w61*ca.cos(phi_3 + w62) + w61*ca.cos(phi_4 + w62) + w61*ca.cos(phi_5 + w62) + (2*a_root*c_link_6*m_link_6 + w47 + w63 + w58 + w53)*ca.cos(phi_6 + w48) + (2*c_link_6*m_link_6*x_tug + w49 + w64 + w59 + w54)*w9 + w66*ca.cos(phi_1 + w67) + w66*ca.cos(phi_2 + w67) + w66*ca.cos(phi_3 + w67) + w66*ca.cos(phi_4 + w67) + (2*a_root*c_link_5*m_link_5 + w47 + w68 + w63 + w58 + w53)*ca.cos(phi_5 + w48) + (2*c_link_5*m_link_5*x_tug + w49 + w69 + w64 + w59 + w54)*w11 + w71*ca.cos(phi_1 + w72) + w71*ca.cos(phi_2 + w72) + w71*ca.cos(phi_3 + w72) + (2*a_root*c_link_4*m_link_4 + w47 + w73 + w68 + w63 + w58 + w53)*ca.cos(phi_4 + w48) + (2*c_link_4*m_link_4*x_tug + w49 + w74 + w69 + w64 + w59 + w54)*w13 + w76*ca.cos(phi_1 + w77) + w76*ca.cos(phi_2 + w77) + (2*a_root*c_link_3*m_link_3 + w47 + w78 + w73 + w68 + w63 + w58 + w53)*ca.cos(phi_3 + w48) + (2*c_link_3*m_link_3*x_tug + w49 + w79 + w74 + w69 + w64 + w59 + w54)*w15 + (w44 + w80 + w75 + w70 + w65 + w60 + w55 + w50 + (1/5)*c_link_2*l_probe*m_link_2)*ca.cos(phi_1 + w81) + (2*a_root*c_link_2*m_link_2 + w47 + w82 + w78 + w73 + w68 + w63 + w58 + w53)*ca.cos(phi_2 + w48) + (2*c_link_2*m_link_2*x_tug + w49 + w83 + w79 + w74 + w69 + w64 + w59 + w54)*w17 + (2*a_root*c_link_1*m_link_1 + w47 + (1/5)*a_root*l_probe*m_link_2 + w82 + w78 + w73 + w68 + w63 + w58 + w53)*ca.cos(phi_1 + w48) + (2*a_root*m_link_1*x_tug + 2*a_root*m_link_10*x_tug + 2*a_root*m_link_2*x_tug + 2*a_root*m_link_3*x_tug + 2*a_root*m_link_4*x_tug + 2*a_root*m_link_5*x_tug + 2*a_root*m_link_6*x_tug + 2*a_root*m_link_7*x_tug + 2*a_root*m_link_8*x_tug + 2*a_root*m_link_9*x_tug)*w18 + (2*c_link_1*m_link_1*x_tug + w49 + (1/5)*l_probe*m_link_2*x_tug + w83 + w79 + w74 + w69 + w64 + w59 + w54)*w19 - (-2*c_link_9*m_link_9*y_tug + w84)*w22 - (-2*c_link_8*m_link_8*y_tug + w84 + w85)*w24 - (-2*c_link_7*m_link_7*y_tug + w84 + w86 + w85)*w26 - (-2*c_link_6*m_link_6*y_tug + w84 + w87 + w86 + w85)*w28 - (-2*c_link_5*m_link_5*y_tug + w84 + w88 + w87 + w86 + w85)*w30 - (-2*c_link_4*m_link_4*y_tug + w84 + w89 + w88 + w87 + w86 + w85)*w32 - (-2*c_link_3*m_link_3*y_tug + w84 + w90 + w89 + w88 + w87 + w86 + w85)*w34 - (-2*c_link_2*m_link_2*y_tug + w84 + w91 + w90 + w89 + w88 + w87 + w86 + w85)*w36 - (-2*a_root*m_link_1*y_tug - 2*a_root*m_link_10*y_tug - 2*a_root*m_link_2*y_tug - 2*a_root*m_link_3*y_tug - 2*a_root*m_link_4*y_tug - 2*a_root*m_link_5*y_tug - 2*a_root*m_link_6*y_tug - 2*a_root*m_link_7*y_tug - 2*a_root*m_link_8*y_tug - 2*a_root*m_link_9*y_tug)*w37 - (-2*c_link_1*m_link_1*y_tug + w84 - (1/5)*l_probe*m_link_2*y_tug + w91 + w90 + w89 + w88 + w87 + w86 + w85)*w38 + (1/20)*m_link_6*w43 + (1/25)*m_link_5*w43 + w80 + (1/100)*m_link_2*w43 + (2/25)*m_link_9*w43 + (3/50)*m_link_7*w43 + (3/100)*m_link_4*w43 + (7/100)*m_link_8*w43 + (9/100)*m_link_10*w43 + 2*a_root*c_link_10*m_link_10*ca.cos(phi_10 + w48) + 2*c_link_10*m_link_10*x_tug*w20 + 2*c_link_10*m_link_10*y_tug*w39 + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_1 - phi_10) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w81) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w77) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w72) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w67) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w62) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w57) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w52) + (1/5)*c_link_10*l_probe*m_link_10*ca.cos(phi_10 + w46),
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
    q = ca.SX.sym("q", 16)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3, phi_4, phi_5, phi_6, phi_7, phi_8, phi_9, phi_10, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 16)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot, phi_4_dot, phi_5_dot, phi_6_dot, phi_7_dot, phi_8_dot, phi_9_dot, phi_10_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
    The nozzle's wall at axial position s in the debris frame [m]: its radius
    R(s) [m] and the largest |zeta| of the tip's centre clear of it, R(s) - r_tip / cos(alpha) [m].
    """
    s = ca.SX.sym("s", 1)
    s_axial = s[0]
    p = ca.SX.sym("p", 65)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, m_link_3, m_link_4, m_link_5, m_link_6, m_link_7, m_link_8, m_link_9, m_link_10, c_link_1, c_link_2, c_link_3, c_link_4, c_link_5, c_link_6, c_link_7, c_link_8, c_link_9, c_link_10, J_link_1, J_link_2, J_link_3, J_link_4, J_link_5, J_link_6, J_link_7, J_link_8, J_link_9, J_link_10, k_joint_1, k_joint_2, k_joint_3, k_joint_4, k_joint_5, k_joint_6, k_joint_7, k_joint_8, k_joint_9, k_joint_10, d_joint_1, d_joint_2, d_joint_3, d_joint_4, d_joint_5, d_joint_6, d_joint_7, d_joint_8, d_joint_9, d_joint_10 = ca.vertsplit(p)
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
