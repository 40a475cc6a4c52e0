# Generated code: do not edit by hand.
# Derivation: derivation/profiled_retraction.py
# Regenerate: casadock regenerate --links 2 --configuration retraction_profiled
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: b1ce1e8afebf35ef02cf90be74c19b37c017e6cca53905dba8f63bf529bfb11e
"""
Tug + 2-link profiled probe + debris, welded retraction configuration (see
derivation/profiled_retraction.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], length [m])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
"""

import casadi as ca

CONFIGURATION = 'retraction_profiled'
LINKS = 2
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('length', 'm'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('link_1.mass', 'kg'), ('link_2.mass', 'kg'), ('link_1.mass_dl', 'kg/m'), ('link_2.mass_dl', 'kg/m'), ('link_1.centre', 'm'), ('link_2.centre', 'm'), ('link_1.centre_dl', '1'), ('link_2.centre_dl', '1'), ('link_1.centre_dl2', '1/m'), ('link_2.centre_dl2', '1/m'), ('link_1.inertia', 'kg m^2'), ('link_2.inertia', 'kg m^2'), ('link_1.inertia_dl', 'kg m'), ('link_2.inertia_dl', 'kg m'), ('joint_1.stiffness', 'N m/rad'), ('joint_2.stiffness', 'N m/rad'), ('joint_1.stiffness_dl', 'N/rad'), ('joint_2.stiffness_dl', 'N/rad'), ('joint_1.damping', 'N m s/rad'), ('joint_2.damping', 'N m s/rad'), ('stowed.mass', 'kg'), ('stowed.mass_dl', 'kg/m'))
INPUTS_SHA256 = 'b1ce1e8afebf35ef02cf90be74c19b37c017e6cca53905dba8f63bf529bfb11e'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], length [m])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], link_1.mass [kg], link_2.mass [kg], link_1.mass_dl [kg/m], link_2.mass_dl [kg/m], link_1.centre [m], link_2.centre [m], link_1.centre_dl [1], link_2.centre_dl [1], link_1.centre_dl2 [1/m], link_2.centre_dl2 [1/m], link_1.inertia [kg m^2], link_2.inertia [kg m^2], link_1.inertia_dl [kg m], link_2.inertia_dl [kg m], joint_1.stiffness [N m/rad], joint_2.stiffness [N m/rad], joint_1.stiffness_dl [N/rad], joint_2.stiffness_dl [N/rad], joint_1.damping [N m s/rad], joint_2.damping [N m s/rad], stowed.mass [kg], stowed.mass_dl [kg/m])
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_2 + m_stowed + m_tug
    w1 = m_debris + m_link_1 + m_link_2 + m_stowed
    w2 = -a_root*w1*ca.sin(theta_tug)
    w3 = (1/2)*length*m_debris
    w4 = c_link_1*m_link_1 + w3 + (1/2)*length*m_link_2
    w5 = ca.sin(phi_1)
    w6 = -w4*w5
    w7 = c_link_2*m_link_2 + d_throat*m_debris + w3
    w8 = ca.sin(phi_2)
    w9 = -w7*w8
    w10 = (1/2)*m_debris
    w11 = w10 + dc_link_2*m_link_2
    w12 = ca.cos(phi_2)
    w13 = w10 + (1/2)*m_link_2 + dc_link_1*m_link_1
    w14 = ca.cos(phi_1)
    w15 = w11*w12 + w13*w14
    w16 = a_root*w1*ca.cos(theta_tug)
    w17 = w4*w14
    w18 = w7*w12
    w19 = w11*w8 + w13*w5
    w20 = a_root**2
    w21 = -theta_tug
    w22 = phi_1 + w21
    w23 = a_root*w4*ca.cos(w22)
    w24 = phi_2 + w21
    w25 = a_root*w7*ca.cos(w24)
    w26 = a_root*w11*ca.sin(w24) + a_root*w13*ca.sin(w22)
    w27 = length**2
    w28 = (1/4)*m_debris*w27
    w29 = (1/2)*c_link_2*m_link_2 + (1/2)*d_throat*m_debris + (1/4)*length*m_debris
    w30 = phi_1 - phi_2
    w31 = ca.cos(w30)
    w32 = length*w29*w31
    w33 = ca.sin(w30)
    w34 = -length*((1/4)*m_debris + (1/2)*dc_link_2*m_link_2)*w33
    w35 = w29*w33
    out_M = ca.SX(ca.Sparsity.triplet(6, 6, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5]), ca.vertcat(
        w0,
        w2,
        w6,
        w9,
        w15,
        w0,
        w16,
        w17,
        w18,
        w19,
        w2,
        w16,
        J_tug + m_debris*w20 + m_link_1*w20 + m_link_2*w20 + m_stowed*w20,
        w23,
        w25,
        w26,
        w6,
        w17,
        w23,
        J_link_1 + m_link_1*(c_link_1**2) + w28 + (1/4)*m_link_2*w27,
        w32,
        w34,
        w9,
        w18,
        w25,
        w32,
        J_debris + J_link_2 + m_debris*(d_throat**2) + m_link_2*(c_link_2**2) + w28 + d_throat*length*m_debris,
        w35,
        w15,
        w19,
        w26,
        w34,
        w35,
        w10 + (1/4)*m_link_2 + m_link_1*(dc_link_1**2) + m_link_2*(dc_link_2**2) + w11*w31,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers minus the velocity-product and variable-mass inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = phi_2_dot**2
    w1 = length_dot**2
    w2 = -dc_link_2*dm_link_2*w1
    w3 = c_link_2*m_link_2*w0 + d_throat*m_debris*w0 + (1/2)*length*m_debris*w0 + w2 - ddc_link_2*m_link_2*w1
    w4 = ca.cos(phi_2)
    w5 = phi_1_dot**2
    w6 = -(1/2)*dm_link_2*w1 + c_link_1*m_link_1*w5 + (1/2)*length*m_debris*w5 + (1/2)*length*m_link_2*w5 - dc_link_1*dm_link_1*w1 - ddc_link_1*m_link_1*w1
    w7 = ca.cos(phi_1)
    w8 = theta_tug_dot**2
    w9 = m_debris + m_link_1 + m_link_2 + m_stowed
    w10 = ca.cos(theta_tug)
    w11 = c_link_1*dm_link_1
    w12 = (1/2)*dm_link_2*length
    w13 = m_debris + m_link_2 + w11 + w12 + 2*dc_link_1*m_link_1
    w14 = ca.sin(phi_1)
    w15 = m_debris + c_link_2*dm_link_2 + 2*dc_link_2*m_link_2
    w16 = ca.sin(phi_2)
    w17 = dm_link_1 + dm_link_2 + dm_stowed
    w18 = ca.sin(theta_tug)
    w19 = phi_1_dot - theta_tug_dot
    w20 = -theta_tug
    w21 = phi_1 + w20
    w22 = phi_2 + w20
    w23 = ca.sin(w22)
    w24 = ca.sin(w21)
    w25 = a_root**2
    w26 = ca.cos(w21)
    w27 = ca.cos(w22)
    w28 = phi_2_dot - phi_1_dot
    w29 = phi_2 - phi_1
    w30 = (1/2)*c_link_2*m_link_2*w0
    w31 = (1/2)*d_throat*m_debris*w0
    w32 = -(1/2)*ddc_link_2*m_link_2*w1
    w33 = (1/4)*length*m_debris*w0
    w34 = phi_1 - phi_2
    w35 = ca.sin(w34)
    w36 = w11 + w12
    w37 = (1/2)*length*m_debris
    w38 = c_link_1**2
    w39 = length**2
    w40 = (1/2)*m_debris
    w41 = dc_link_2*m_link_2
    w42 = ca.cos(w34)
    w43 = c_link_2*m_link_2
    w44 = d_throat*m_debris
    w45 = c_link_2**2
    w46 = (1/4)*length*m_debris*w5
    w47 = x_tug_dot**2
    w48 = y_tug_dot**2
    w49 = w25*w8
    w50 = dc_link_1**2
    w51 = -2*a_root*theta_tug_dot*x_tug_dot*w18
    w52 = 2*a_root*theta_tug_dot*y_tug_dot*w10
    w53 = dc_link_2**2
    w54 = (1/2)*dm_link_2 + dc_link_1*dm_link_1
    out_F = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        w3*w4 + w6*w7 - dm_link_1*length_dot*x_tug_dot - dm_link_2*length_dot*x_tug_dot - dm_stowed*length_dot*x_tug_dot + a_root*w8*w9*w10 + length_dot*phi_1_dot*w13*w14 + length_dot*phi_2_dot*w15*w16 + a_root*length_dot*theta_tug_dot*w17*w18,
        w3*w16 + w6*w14 - dm_link_1*length_dot*y_tug_dot - dm_link_2*length_dot*y_tug_dot - dm_stowed*length_dot*y_tug_dot + a_root*w8*w9*w18 - length_dot*phi_1_dot*w13*w7 - length_dot*phi_2_dot*w15*w4 - a_root*length_dot*theta_tug_dot*w17*w10,
        d_joint_1*w19 + k_joint_1*w21 + a_root*w3*w23 + a_root*w6*w24 - dm_link_1*length_dot*theta_tug_dot*w25 - dm_link_2*length_dot*theta_tug_dot*w25 - dm_stowed*length_dot*theta_tug_dot*w25 + a_root*length_dot*x_tug_dot*w17*w18 - a_root*length_dot*phi_1_dot*w13*w26 - a_root*length_dot*phi_2_dot*w15*w27 - a_root*length_dot*y_tug_dot*w17*w10,
        d_joint_2*w28 + k_joint_2*w29 - d_joint_1*w19 - k_joint_1*w21 - dJ_link_1*length_dot*phi_1_dot - length*(w30 + w31 - (1/2)*dc_link_2*dm_link_2*w1 + w32 + w33)*w35 + length_dot*x_tug_dot*w36*w14 - a_root*w8*(c_link_1*m_link_1 + w37 + (1/2)*length*m_link_2)*w24 - dm_link_1*length_dot*phi_1_dot*w38 - length_dot*y_tug_dot*w36*w7 - (1/2)*length*length_dot*m_debris*phi_1_dot - (1/2)*length*length_dot*m_link_2*phi_1_dot - (1/4)*dm_link_2*length_dot*phi_1_dot*w39 - a_root*length_dot*theta_tug_dot*w36*w26 - length*length_dot*phi_2_dot*(w40 + w41 + (1/2)*c_link_2*dm_link_2)*w42 - 2*c_link_1*dc_link_1*length_dot*m_link_1*phi_1_dot,
        (-(1/2)*c_link_2*dm_link_2*w1 + (1/4)*m_debris*w39*w5 + (1/2)*c_link_2*length*m_link_2*w5 + (1/2)*d_throat*length*m_debris*w5)*w35 - d_joint_2*w28 - k_joint_2*w29 - dJ_link_2*length_dot*phi_2_dot - a_root*w8*(w43 + w44 + w37)*w23 - d_throat*length_dot*m_debris*phi_2_dot - dm_link_2*length_dot*phi_2_dot*w45 - length_dot*phi_1_dot*(w43 + w44 + w37 + (1/2)*c_link_2*dm_link_2*length)*w42 - (1/2)*length*length_dot*m_debris*phi_2_dot + c_link_2*dm_link_2*length_dot*x_tug_dot*w16 - c_link_2*dm_link_2*length_dot*y_tug_dot*w4 - 2*c_link_2*dc_link_2*length_dot*m_link_2*phi_2_dot - a_root*c_link_2*dm_link_2*length_dot*theta_tug_dot*w27,
        (w30 + w31 + w2 + w32 + w46 + w33 + (1/2)*dc_link_2*length*m_link_2*w5)*w42 + (1/2)*dJ_link_1*w5 + (1/2)*dJ_link_2*w0 + (1/2)*dm_link_1*(w47 + w48 + w49 + w38*w5 + w50*w1 + (2*c_link_1*phi_1_dot*y_tug_dot + 2*dc_link_1*length_dot*x_tug_dot)*w7 - (-2*dc_link_1*length_dot*y_tug_dot + 2*c_link_1*phi_1_dot*x_tug_dot)*w14 + w51 + w52 + 2*a_root*c_link_1*phi_1_dot*theta_tug_dot*w26 + 2*a_root*dc_link_1*length_dot*theta_tug_dot*w24) + (1/2)*dm_link_2*(w47 + w48 + (1/4)*w1 + w49 + w45*w0 + w53*w1 + (dc_link_2*w1 + c_link_2*length*phi_1_dot*phi_2_dot)*w42 + (length_dot*x_tug_dot + length*phi_1_dot*y_tug_dot)*w7 + (c_link_2*length_dot*phi_2_dot - dc_link_2*length*length_dot*phi_1_dot)*w35 + (2*c_link_2*phi_2_dot*y_tug_dot + 2*dc_link_2*length_dot*x_tug_dot)*w4 - (-length_dot*y_tug_dot + length*phi_1_dot*x_tug_dot)*w14 - (-2*dc_link_2*length_dot*y_tug_dot + 2*c_link_2*phi_2_dot*x_tug_dot)*w16 + (1/4)*w39*w5 + a_root*length_dot*theta_tug_dot*w24 + w51 + w52 + a_root*length*phi_1_dot*theta_tug_dot*w26 + 2*a_root*c_link_2*phi_2_dot*theta_tug_dot*w27 + 2*a_root*dc_link_2*length_dot*theta_tug_dot*w23) + (1/2)*dm_stowed*(w47 + w48 + w49 + w51 + w52) - (1/2)*dk_joint_1*(w21**2) - (1/2)*dk_joint_2*(w29**2) - (1/4)*dm_link_2*w1 + w31 - dm_link_1*w50*w1 - dm_link_2*w53*w1 - length_dot*((1/2)*m_debris*phi_2_dot - (1/2)*m_debris*phi_1_dot + dc_link_2*m_link_2*phi_2_dot + (1/2)*c_link_2*dm_link_2*phi_2_dot - dc_link_2*m_link_2*phi_1_dot - (1/2)*dc_link_2*dm_link_2*length*phi_1_dot)*w35 + w46 + w33 + (1/4)*length*m_link_2*w5 + a_root*w8*(w40 + w41)*w27 + a_root*w8*(w40 + (1/2)*m_link_2 + dc_link_1*m_link_1)*w26 + c_link_1*dc_link_1*m_link_1*w5 + c_link_2*dc_link_2*m_link_2*w0 - dc_link_1*ddc_link_1*m_link_1*w1 - dc_link_2*ddc_link_2*m_link_2*w1 - length_dot*x_tug_dot*w54*w7 - length_dot*y_tug_dot*w54*w14 - a_root*length_dot*theta_tug_dot*w54*w24 - dc_link_2*dm_link_2*length_dot*x_tug_dot*w4 - dc_link_2*dm_link_2*length_dot*y_tug_dot*w16 - a_root*dc_link_2*dm_link_2*length_dot*theta_tug_dot*w23,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/2)*m_debris
    w1 = w0 + dc_link_2*m_link_2
    w2 = phi_1 - phi_2
    w3 = ca.cos(w2)
    w4 = length**2
    w5 = (1/4)*m_debris*w4
    w6 = a_root**2
    w7 = m_debris + m_link_1 + m_link_2 + m_stowed + m_tug
    w8 = -theta_tug
    w9 = phi_2 + w8
    w10 = w0 + (1/2)*m_link_2 + dc_link_1*m_link_1
    w11 = phi_1 + w8
    w12 = ca.cos(phi_2)
    w13 = ca.cos(phi_1)
    w14 = ca.sin(phi_2)
    w15 = ca.sin(phi_1)
    w16 = (1/2)*c_link_2*m_link_2 + (1/2)*d_throat*m_debris + (1/4)*length*m_debris
    w17 = ca.sin(w2)
    w18 = (1/2)*length*m_debris
    w19 = c_link_1*m_link_1 + w18 + (1/2)*length*m_link_2
    w20 = c_link_2*m_link_2 + d_throat*m_debris + w18
    w21 = m_debris + m_link_1 + m_link_2 + m_stowed
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*(length_dot**2)*(w0 + (1/4)*m_link_2 + m_link_1*(dc_link_1**2) + m_link_2*(dc_link_2**2) + w1*w3) + (1/2)*(phi_1_dot**2)*(J_link_1 + m_link_1*(c_link_1**2) + w5 + (1/4)*m_link_2*w4) + (1/2)*(phi_2_dot**2)*(J_debris + J_link_2 + m_debris*(d_throat**2) + m_link_2*(c_link_2**2) + w5 + d_throat*length*m_debris) + (1/2)*(theta_tug_dot**2)*(J_tug + m_debris*w6 + m_link_1*w6 + m_link_2*w6 + m_stowed*w6) + (1/2)*(x_tug_dot**2)*w7 + (1/2)*(y_tug_dot**2)*w7 + length_dot*theta_tug_dot*(a_root*w1*ca.sin(w9) + a_root*w10*ca.sin(w11)) + length_dot*x_tug_dot*(w1*w12 + w10*w13) + length_dot*y_tug_dot*(w1*w14 + w10*w15) + length_dot*phi_2_dot*w16*w17 + phi_1_dot*y_tug_dot*w19*w13 + phi_2_dot*y_tug_dot*w20*w12 - phi_1_dot*x_tug_dot*w19*w15 - phi_2_dot*x_tug_dot*w20*w14 + a_root*phi_1_dot*theta_tug_dot*w19*ca.cos(w11) + a_root*phi_2_dot*theta_tug_dot*w20*ca.cos(w9) + a_root*theta_tug_dot*y_tug_dot*w21*ca.cos(theta_tug) + length*phi_1_dot*phi_2_dot*w16*w3 - a_root*theta_tug_dot*x_tug_dot*w21*ca.sin(theta_tug) - length*length_dot*phi_1_dot*((1/4)*m_debris + (1/2)*dc_link_2*m_link_2)*w17,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*k_joint_1*(w11**2) + (1/2)*k_joint_2*((phi_2 - phi_1)**2),
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = (1/2)*length_dot*m_debris
    w1 = ca.cos(phi_2)
    w2 = ca.cos(phi_1)
    w3 = c_link_1*m_link_1*phi_1_dot + (1/2)*length*m_debris*phi_1_dot + (1/2)*length*m_link_2*phi_1_dot
    w4 = ca.sin(phi_1)
    w5 = c_link_2*m_link_2*phi_2_dot + d_throat*m_debris*phi_2_dot + (1/2)*length*m_debris*phi_2_dot
    w6 = ca.sin(phi_2)
    w7 = a_root*m_debris*theta_tug_dot + a_root*m_link_1*theta_tug_dot + a_root*m_link_2*theta_tug_dot + a_root*m_stowed*theta_tug_dot
    w8 = ca.sin(theta_tug)
    w9 = ca.cos(theta_tug)
    w10 = -(1/2)*length_dot*m_debris
    w11 = (1/2)*a_root*length_dot*m_debris
    w12 = -theta_tug
    w13 = phi_2 + w12
    w14 = phi_1 + w12
    w15 = phi_1 - phi_2
    w16 = length**2
    w17 = (1/4)*m_debris*phi_1_dot*w16
    w18 = (1/4)*m_debris*phi_2_dot*w16
    w19 = (1/2)*a_root*length*m_debris*theta_tug_dot
    w20 = (1/2)*length*m_debris*y_tug_dot
    w21 = -(1/2)*length_dot*m_debris*y_tug
    w22 = (1/2)*length*m_debris*x_tug_dot
    w23 = -(1/2)*length_dot*m_debris*x_tug
    w24 = a_root**2
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_tug_dot + m_link_1*x_tug_dot + m_link_2*x_tug_dot + m_stowed*x_tug_dot + m_tug*x_tug_dot + (w0 + dc_link_2*length_dot*m_link_2)*w1 + (w0 + (1/2)*length_dot*m_link_2 + dc_link_1*length_dot*m_link_1)*w2 - w3*w4 - w5*w6 - w7*w8,
        m_debris*y_tug_dot + m_link_1*y_tug_dot + m_link_2*y_tug_dot + m_stowed*y_tug_dot + m_tug*y_tug_dot + w3*w2 + w5*w1 + w7*w9 - (w10 - dc_link_2*length_dot*m_link_2)*w6 - (w10 - (1/2)*length_dot*m_link_2 - dc_link_1*length_dot*m_link_1)*w4,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_2_dot + J_link_1*phi_1_dot + J_link_2*phi_2_dot + J_tug*theta_tug_dot + (w11 + a_root*dc_link_2*length_dot*m_link_2)*ca.sin(w13) + (w11 + (1/2)*a_root*length_dot*m_link_2 + a_root*dc_link_1*length_dot*m_link_1)*ca.sin(w14) + ((1/2)*c_link_2*length_dot*m_link_2 + (1/2)*d_throat*length_dot*m_debris - (1/2)*dc_link_2*length*length_dot*m_link_2)*ca.sin(w15) + (w17 + w18 + (1/2)*c_link_2*length*m_link_2*phi_1_dot + (1/2)*c_link_2*length*m_link_2*phi_2_dot + (1/2)*d_throat*length*m_debris*phi_1_dot + (1/2)*d_throat*length*m_debris*phi_2_dot)*ca.cos(w15) + (a_root*c_link_1*m_link_1*phi_1_dot + a_root*c_link_1*m_link_1*theta_tug_dot + (1/2)*a_root*length*m_debris*phi_1_dot + w19 + (1/2)*a_root*length*m_link_2*phi_1_dot + (1/2)*a_root*length*m_link_2*theta_tug_dot)*ca.cos(w14) + (a_root*c_link_2*m_link_2*phi_2_dot + a_root*c_link_2*m_link_2*theta_tug_dot + a_root*d_throat*m_debris*phi_2_dot + a_root*d_throat*m_debris*theta_tug_dot + (1/2)*a_root*length*m_debris*phi_2_dot + w19)*ca.cos(w13) + (a_root*m_debris*y_tug_dot + a_root*m_link_1*y_tug_dot + a_root*m_link_2*y_tug_dot + a_root*m_stowed*y_tug_dot + a_root*m_debris*theta_tug_dot*x_tug + a_root*m_link_1*theta_tug_dot*x_tug + a_root*m_link_2*theta_tug_dot*x_tug + a_root*m_stowed*theta_tug_dot*x_tug)*w9 + (c_link_2*m_link_2*y_tug_dot + d_throat*m_debris*y_tug_dot + w20 + w21 + c_link_2*m_link_2*phi_2_dot*x_tug + d_throat*m_debris*phi_2_dot*x_tug + (1/2)*length*m_debris*phi_2_dot*x_tug - dc_link_2*length_dot*m_link_2*y_tug)*w1 + (c_link_1*m_link_1*y_tug_dot + w20 + (1/2)*length*m_link_2*y_tug_dot + w21 - (1/2)*length_dot*m_link_2*y_tug + c_link_1*m_link_1*phi_1_dot*x_tug + (1/2)*length*m_debris*phi_1_dot*x_tug + (1/2)*length*m_link_2*phi_1_dot*x_tug - dc_link_1*length_dot*m_link_1*y_tug)*w2 - (a_root*m_debris*x_tug_dot + a_root*m_link_1*x_tug_dot + a_root*m_link_2*x_tug_dot + a_root*m_stowed*x_tug_dot - a_root*m_debris*theta_tug_dot*y_tug - a_root*m_link_1*theta_tug_dot*y_tug - a_root*m_link_2*theta_tug_dot*y_tug - a_root*m_stowed*theta_tug_dot*y_tug)*w8 - (c_link_2*m_link_2*x_tug_dot + d_throat*m_debris*x_tug_dot + w22 + w23 - c_link_2*m_link_2*phi_2_dot*y_tug - d_throat*m_debris*phi_2_dot*y_tug - dc_link_2*length_dot*m_link_2*x_tug - (1/2)*length*m_debris*phi_2_dot*y_tug)*w6 - (c_link_1*m_link_1*x_tug_dot + w22 + (1/2)*length*m_link_2*x_tug_dot + w23 - (1/2)*length_dot*m_link_2*x_tug - c_link_1*m_link_1*phi_1_dot*y_tug - dc_link_1*length_dot*m_link_1*x_tug - (1/2)*length*m_debris*phi_1_dot*y_tug - (1/2)*length*m_link_2*phi_1_dot*y_tug)*w4 + m_debris*phi_2_dot*(d_throat**2) + m_debris*theta_tug_dot*w24 + m_debris*x_tug*y_tug_dot + m_link_1*phi_1_dot*(c_link_1**2) + m_link_1*theta_tug_dot*w24 + m_link_1*x_tug*y_tug_dot + m_link_2*phi_2_dot*(c_link_2**2) + m_link_2*theta_tug_dot*w24 + m_link_2*x_tug*y_tug_dot + m_stowed*theta_tug_dot*w24 + m_stowed*x_tug*y_tug_dot + m_tug*x_tug*y_tug_dot - m_debris*x_tug_dot*y_tug - m_link_1*x_tug_dot*y_tug - m_link_2*x_tug_dot*y_tug - m_stowed*x_tug_dot*y_tug - m_tug*x_tug_dot*y_tug + w17 + w18 + (1/4)*m_link_2*phi_1_dot*w16 + d_throat*length*m_debris*phi_2_dot,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = m_debris + m_link_1 + m_link_2 + m_stowed + m_tug
    w1 = 1/w0
    w2 = (1/2)*length*m_debris
    w3 = ca.cos(phi_1)
    w4 = ca.cos(phi_2)
    w5 = ca.cos(theta_tug)
    w6 = -(1/2)*length*m_debris
    w7 = ca.sin(phi_1)
    w8 = ca.sin(phi_2)
    w9 = ca.sin(theta_tug)
    w10 = a_root**2
    w11 = x_tug**2
    w12 = y_tug**2
    w13 = length**2
    w14 = (1/2)*m_debris*w13
    w15 = d_throat*length*m_debris
    w16 = a_root*length*m_debris
    w17 = -theta_tug
    w18 = length*m_debris*x_tug
    w19 = -length*m_debris*y_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_tug + m_link_1*x_tug + m_link_2*x_tug + m_stowed*x_tug + m_tug*x_tug + (c_link_1*m_link_1 + w2 + (1/2)*length*m_link_2)*w3 + (c_link_2*m_link_2 + d_throat*m_debris + w2)*w4 + (a_root*m_debris + a_root*m_link_1 + a_root*m_link_2 + a_root*m_stowed)*w5),
        w1*(m_debris*y_tug + m_link_1*y_tug + m_link_2*y_tug + m_stowed*y_tug + m_tug*y_tug - (-c_link_1*m_link_1 + w6 - (1/2)*length*m_link_2)*w7 - (-c_link_2*m_link_2 - d_throat*m_debris + w6)*w8 - (-a_root*m_debris - a_root*m_link_1 - a_root*m_link_2 - a_root*m_stowed)*w9),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_link_1 + J_link_2 + J_tug + m_debris*w10 + m_debris*(d_throat**2) + m_debris*w11 + m_debris*w12 + m_link_1*w10 + m_link_1*(c_link_1**2) + m_link_1*w11 + m_link_1*w12 + m_link_2*w10 + m_link_2*(c_link_2**2) + m_link_2*w11 + m_link_2*w12 + m_stowed*w10 + m_stowed*w11 + m_stowed*w12 + m_tug*w11 + m_tug*w12 + (w14 + c_link_2*length*m_link_2 + w15)*ca.cos(phi_1 - phi_2) + (w16 + a_root*length*m_link_2 + 2*a_root*c_link_1*m_link_1)*ca.cos(phi_1 + w17) + (w16 + 2*a_root*c_link_2*m_link_2 + 2*a_root*d_throat*m_debris)*ca.cos(phi_2 + w17) + (w18 + length*m_link_2*x_tug + 2*c_link_1*m_link_1*x_tug)*w3 + (w18 + 2*c_link_2*m_link_2*x_tug + 2*d_throat*m_debris*x_tug)*w4 + (2*a_root*m_debris*x_tug + 2*a_root*m_link_1*x_tug + 2*a_root*m_link_2*x_tug + 2*a_root*m_stowed*x_tug)*w5 + w14 - (w19 - length*m_link_2*y_tug - 2*c_link_1*m_link_1*y_tug)*w7 - (w19 - 2*c_link_2*m_link_2*y_tug - 2*d_throat*m_debris*y_tug)*w8 - (-2*a_root*m_debris*y_tug - 2*a_root*m_link_1*y_tug - 2*a_root*m_link_2*y_tug - 2*a_root*m_stowed*y_tug)*w9 + (1/4)*m_link_2*w13 + w15,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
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
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    out_moments = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -d_joint_1*(phi_1_dot - theta_tug_dot) - k_joint_1*(phi_1 - theta_tug),
        -d_joint_2*(phi_2_dot - phi_1_dot) - k_joint_2*(phi_2 - phi_1),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, length = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, length_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 37)
    m_tug, J_tug, a_root, l_probe, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, m_link_1, m_link_2, dm_link_1, dm_link_2, c_link_1, c_link_2, dc_link_1, dc_link_2, ddc_link_1, ddc_link_2, J_link_1, J_link_2, dJ_link_1, dJ_link_2, k_joint_1, k_joint_2, dk_joint_1, dk_joint_2, d_joint_1, d_joint_2, m_stowed, dm_stowed = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.sin(theta_tug)
    w3 = ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/2)*length*w1,
        y_tug + a_root*w2 + (1/2)*length*w3,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot + (1/2)*length_dot*w1 - a_root*theta_tug_dot*w2 - (1/2)*length*phi_1_dot*w3,
        y_tug_dot + (1/2)*length_dot*w3 + a_root*theta_tug_dot*w0 + (1/2)*length*phi_1_dot*w1,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
