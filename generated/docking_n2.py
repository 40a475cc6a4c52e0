# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 2 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 9ef780fa3a163351fd972c4bc77a3d34fa31faab6539c01983352a6dbffefcb5
"""
Tug + 2-link probe + debris, docking configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'docking'
LINKS = 2
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '9ef780fa3a163351fd972c4bc77a3d34fa31faab6539c01983352a6dbffefcb5'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = -a_root*l_probe*mu*ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = -(3/8)*mu*w2*ca.sin(phi_1)
    w4 = -(1/8)*mu*w2*ca.sin(phi_2)
    w5 = a_root*l_probe*mu*ca.cos(theta_tug)
    w6 = (3/8)*mu*w2*ca.cos(phi_1)
    w7 = (1/8)*mu*w2*ca.cos(phi_2)
    w8 = -theta_tug
    w9 = (3/8)*a_root*mu*w2*ca.cos(phi_1 + w8)
    w10 = (1/8)*a_root*mu*w2*ca.cos(phi_2 + w8)
    w11 = l_probe**3
    w12 = (1/16)*mu*w11*ca.cos(phi_1 - phi_2)
    out_M = ca.SX(ca.Sparsity.triplet(8, 8, [0, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 5, 6, 7], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 5, 6, 7]), ca.vertcat(
        w0,
        w1,
        w3,
        w4,
        w0,
        w5,
        w6,
        w7,
        w1,
        w5,
        J_tug + l_probe*mu*(a_root**2),
        w9,
        w10,
        w3,
        w6,
        w9,
        (1/6)*mu*w11,
        w12,
        w4,
        w7,
        w10,
        w12,
        (1/24)*mu*w11,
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
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    w17 = phi_2 + w14
    w18 = ca.sin(w17)
    w19 = ca.cos(w10)
    w20 = a_root*w19
    w21 = w12*w4
    w22 = ca.cos(w15)
    w23 = (1/2)*l_probe*w22
    w24 = ca.cos(w17)
    w25 = (1/2)*l_probe*w24
    w26 = -(y_debris - y_tug)*w6
    w27 = w0*(w1 + w20 + w21 + w23 + w25 + w26)/w2
    w28 = R_throat + a_root*w11 + w12*w6 - w13*w4 - (1/2)*l_probe*w16 - (1/2)*l_probe*w18 + w27
    w29 = -r_tip
    w30 = -(1/2)*l_probe*w3*w0*w16
    w31 = w30 - (1/2)*l_probe*w3*w2*w22
    w32 = -(1/2)*l_probe*w3*w0*w18
    w33 = w32 - (1/2)*l_probe*w3*w2*w24
    w34 = w13*w4
    w35 = (1/2)*l_probe*w16
    w36 = (1/2)*l_probe*w18
    w37 = -a_root*w11
    w38 = -w12*w6
    w39 = w34 + w35 + w36 + w37 + w38
    w40 = w3*w0*w39
    w41 = (x_debris - x_tug)*w4 - a_root*w19 - w13*w6 - (1/2)*l_probe*w22 - (1/2)*l_probe*w24
    w42 = w40 - w3*w2*w41
    w43 = a_root*w3*w0*w11
    w44 = w43 - a_root*w3*w2*w19
    w45 = -w3*w0*w4
    w46 = -w3*w2*w6
    w47 = w45 + w46
    w48 = w3*w2*w4
    w49 = -w3*w0*w6
    w50 = w48 + w49
    w51 = w3*w0*w6
    w52 = -w3*w2*w4
    w53 = w51 + w52
    w54 = w20 + w21 + w23 + w25 + w26
    w55 = ca.if_else(ca.logic_and((d_exit >= w54), (d_throat <= w54)), 1, 0)
    w56 = ca.if_else((r_tip - w3*w2*w28 > 0), ca.fmax(0, -c_N*(w29 + w3*w2*w28) - k_N*(phi_1_dot*w31 + phi_2_dot*w33 + theta_debris_dot*w42 + theta_tug_dot*w44 + x_debris_dot*w47 + x_tug_dot*w8 + y_debris_dot*w50 + y_tug_dot*w53))*w55, 0)
    w57 = w5 + w46
    w58 = R_throat + w34 + w35 + w36 + w37 + w38 + w27
    w59 = (1/2)*l_probe*w3*w2*w22 + w30
    w60 = (1/2)*l_probe*w3*w2*w24 + w32
    w61 = w40 + w3*w2*w41
    w62 = w43 + a_root*w3*w2*w19
    w63 = w7 + w45
    w64 = w49 + w52
    w65 = w51 + w48
    w66 = ca.if_else((r_tip - w3*w2*w58 > 0), ca.fmax(0, -c_N*(w29 + w3*w2*w58) - k_N*(phi_1_dot*w59 + phi_2_dot*w60 + theta_debris_dot*w61 + theta_tug_dot*w62 + x_debris_dot*w63 + x_tug_dot*w57 + y_debris_dot*w64 + y_tug_dot*w65))*w55, 0)
    w67 = 1/v_slip
    w68 = -(1/2)*l_probe*w3*w2*w16
    w69 = -(1/2)*l_probe*w3*w0*w22 + w68
    w70 = -(1/2)*l_probe*w3*w2*w18
    w71 = -(1/2)*l_probe*w3*w0*w24 + w70
    w72 = w3*w2*w39
    w73 = w72 - w3*w0*w41
    w74 = a_root*w3*w2*w11
    w75 = w74 - a_root*w3*w0*w19
    w76 = ca.tanh(w67*(phi_1_dot*w69 + phi_2_dot*w71 + theta_debris_dot*w73 + theta_tug_dot*w75 + x_debris_dot*w64 + x_tug_dot*w65 + y_debris_dot*w57 + y_tug_dot*w63))
    w77 = (1/2)*l_probe*w3*w0*w22 + w68
    w78 = (1/2)*l_probe*w3*w0*w24 + w70
    w79 = w3*w0*w41 + w72
    w80 = a_root*w3*w0*w19 + w74
    w81 = ca.tanh(w67*(phi_1_dot*w77 + phi_2_dot*w78 + theta_debris_dot*w79 + theta_tug_dot*w80 + x_debris_dot*w53 + x_tug_dot*w50 + y_debris_dot*w47 + y_tug_dot*w8))
    w82 = l_probe**2
    w83 = phi_2_dot**2
    w84 = phi_1_dot**2
    w85 = theta_tug_dot**2
    w86 = 1/l_probe
    w87 = phi_1_dot - theta_tug_dot
    w88 = phi_1 + w9
    w89 = ca.sin(phi_2 + w9)
    w90 = ca.sin(w88)
    w91 = phi_2_dot - phi_1_dot
    w92 = phi_2 - phi_1
    w93 = l_probe**3
    w94 = ca.sin(phi_1 - phi_2)
    out_F = ca.SX(ca.Sparsity.triplet(8, 1, [0, 1, 2, 3, 4, 5, 6, 7], [0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w56 + w57*w66 - mu_f*w65*w66*w76 - mu_f*w50*w56*w81 + (1/8)*mu*w82*w83*ca.cos(phi_2) + (3/8)*mu*w82*w84*ca.cos(phi_1) + a_root*l_probe*mu*w85*ca.cos(theta_tug),
        w65*w66 + w53*w56 - mu_f*w8*w56*w81 - mu_f*w63*w66*w76 + (1/8)*mu*w82*w83*ca.sin(phi_2) + (3/8)*mu*w82*w84*ca.sin(phi_1) + a_root*l_probe*mu*w85*ca.sin(theta_tug),
        w62*w66 + w44*w56 + 2*D_bend*w86*w87 + 2*EJ*w86*w88 - mu_f*w80*w56*w81 - mu_f*w75*w66*w76 + (1/8)*a_root*mu*w82*w83*w89 + (3/8)*a_root*mu*w82*w84*w90,
        w59*w66 + w31*w56 - 2*D_bend*w86*w87 - 2*EJ*w86*w88 + 2*D_bend*w86*w91 + 2*EJ*w86*w92 - mu_f*w77*w56*w81 - mu_f*w69*w66*w76 - (1/16)*mu*w93*w83*w94 - (3/8)*a_root*mu*w82*w85*w90,
        w60*w66 + w33*w56 - 2*D_bend*w86*w91 - 2*EJ*w86*w92 - mu_f*w78*w56*w81 - mu_f*w71*w66*w76 + (1/16)*mu*w93*w84*w94 - (1/8)*a_root*mu*w82*w85*w89,
        w63*w66 + w47*w56 - mu_f*w53*w56*w81 - mu_f*w64*w66*w76,
        w50*w56 + w64*w66 - mu_f*w57*w66*w76 - mu_f*w47*w56*w81,
        w61*w66 + w42*w56 - mu_f*w79*w56*w81 - mu_f*w73*w66*w76,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = l_probe**3
    w2 = l_probe**2
    w3 = -theta_tug
    w4 = phi_1 + w3
    w5 = 1/l_probe
    w6 = R_exit - R_throat
    w7 = -d_throat
    w8 = d_exit + w7
    w9 = 1/ca.sqrt(w6**2 + w8**2)
    w10 = theta_debris + w3
    w11 = ca.sin(w10)
    w12 = x_tug - x_debris
    w13 = ca.sin(theta_debris)
    w14 = y_tug - y_debris
    w15 = ca.cos(theta_debris)
    w16 = -theta_debris
    w17 = phi_1 + w16
    w18 = ca.sin(w17)
    w19 = phi_2 + w16
    w20 = ca.sin(w19)
    w21 = a_root*ca.cos(w10)
    w22 = w12*w15
    w23 = (1/2)*l_probe*ca.cos(w17)
    w24 = (1/2)*l_probe*ca.cos(w19)
    w25 = -(y_debris - y_tug)*w13
    w26 = w6*(w7 + w21 + w22 + w23 + w24 + w25)/w8
    w27 = R_throat + a_root*w11 + w12*w13 - w14*w15 - (1/2)*l_probe*w18 - (1/2)*l_probe*w20 + w26
    w28 = -r_tip
    w29 = w21 + w22 + w23 + w24 + w25
    w30 = ca.if_else(ca.logic_and((d_exit >= w29), (d_throat <= w29)), 1, 0)
    w31 = R_throat + w14*w15 + (1/2)*l_probe*w18 + (1/2)*l_probe*w20 - a_root*w11 - w12*w13 + w26
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(theta_tug_dot**2)*(J_tug + l_probe*mu*(a_root**2)) + (1/2)*(x_tug_dot**2)*w0 + (1/2)*(y_tug_dot**2)*w0 + (1/12)*mu*w1*(phi_1_dot**2) + (1/48)*mu*w1*(phi_2_dot**2) - (3/8)*mu*phi_1_dot*x_tug_dot*w2*ca.sin(phi_1) - (1/8)*mu*phi_2_dot*x_tug_dot*w2*ca.sin(phi_2) + (1/8)*mu*phi_2_dot*y_tug_dot*w2*ca.cos(phi_2) + (1/16)*mu*phi_1_dot*phi_2_dot*w1*ca.cos(phi_1 - phi_2) + (3/8)*mu*phi_1_dot*y_tug_dot*w2*ca.cos(phi_1) + a_root*l_probe*mu*theta_tug_dot*y_tug_dot*ca.cos(theta_tug) - a_root*l_probe*mu*theta_tug_dot*x_tug_dot*ca.sin(theta_tug) + (1/8)*a_root*mu*phi_2_dot*theta_tug_dot*w2*ca.cos(phi_2 + w3) + (3/8)*a_root*mu*phi_1_dot*theta_tug_dot*w2*ca.cos(w4),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        EJ*w5*(w4**2) + EJ*w5*((phi_2 - phi_1)**2),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w9*w8*w27 > 0), (1/2)*c_N*((w28 + w9*w8*w27)**2)*w30, 0) + ca.if_else((r_tip - w9*w8*w31 > 0), (1/2)*c_N*((w28 + w9*w8*w31)**2)*w30, 0),
    ))
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = ca.sin(phi_1)
    w2 = ca.sin(phi_2)
    w3 = ca.sin(theta_tug)
    w4 = ca.cos(phi_2)
    w5 = ca.cos(phi_1)
    w6 = ca.cos(theta_tug)
    w7 = l_probe**3
    w8 = -theta_tug
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_tug*x_tug_dot + l_probe*mu*x_tug_dot - (3/8)*mu*phi_1_dot*w0*w1 - (1/8)*mu*phi_2_dot*w0*w2 - a_root*l_probe*mu*theta_tug_dot*w3,
        m_debris*y_debris_dot + m_tug*y_tug_dot + l_probe*mu*y_tug_dot + (1/8)*mu*phi_2_dot*w0*w4 + (3/8)*mu*phi_1_dot*w0*w5 + a_root*l_probe*mu*theta_tug_dot*w6,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + ((1/8)*mu*y_tug_dot*w0 + (1/8)*mu*phi_2_dot*x_tug*w0)*w4 + ((1/16)*mu*phi_1_dot*w7 + (1/16)*mu*phi_2_dot*w7)*ca.cos(phi_1 - phi_2) + ((3/8)*mu*y_tug_dot*w0 + (3/8)*mu*phi_1_dot*x_tug*w0)*w5 + (a_root*l_probe*mu*y_tug_dot + a_root*l_probe*mu*theta_tug_dot*x_tug)*w6 + ((1/8)*a_root*mu*phi_2_dot*w0 + (1/8)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_2 + w8) + ((3/8)*a_root*mu*phi_1_dot*w0 + (3/8)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_1 + w8) - ((1/8)*mu*x_tug_dot*w0 - (1/8)*mu*phi_2_dot*y_tug*w0)*w2 - ((3/8)*mu*x_tug_dot*w0 - (3/8)*mu*phi_1_dot*y_tug*w0)*w1 - (a_root*l_probe*mu*x_tug_dot - a_root*l_probe*mu*theta_tug_dot*y_tug)*w3 + m_debris*x_debris*y_debris_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_tug*x_tug_dot*y_tug + (1/6)*mu*phi_1_dot*w7 + (1/24)*mu*phi_2_dot*w7 + l_probe*mu*theta_tug_dot*(a_root**2) + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = l_probe**2
    w3 = ca.cos(phi_2)
    w4 = ca.cos(phi_1)
    w5 = ca.cos(theta_tug)
    w6 = ca.sin(phi_2)
    w7 = ca.sin(phi_1)
    w8 = ca.sin(theta_tug)
    w9 = x_tug**2
    w10 = y_tug**2
    w11 = l_probe**3
    w12 = -theta_tug
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_tug*x_tug + l_probe*mu*x_tug + (1/8)*mu*w2*w3 + (3/8)*mu*w2*w4 + a_root*l_probe*mu*w5),
        w1*(m_debris*y_debris + m_tug*y_tug + l_probe*mu*y_tug + (1/8)*mu*w2*w6 + (3/8)*mu*w2*w7 + a_root*l_probe*mu*w8),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_tug*w9 + m_tug*w10 + (5/24)*mu*w11 + l_probe*mu*(a_root**2) + l_probe*mu*w9 + l_probe*mu*w10 + (1/8)*mu*w11*ca.cos(phi_1 - phi_2) + (1/4)*a_root*mu*w2*ca.cos(phi_2 + w12) + (1/4)*mu*x_tug*w2*w3 + (1/4)*mu*y_tug*w2*w6 + (3/4)*a_root*mu*w2*ca.cos(phi_1 + w12) + (3/4)*mu*x_tug*w2*w4 + (3/4)*mu*y_tug*w2*w7 + 2*a_root*l_probe*mu*x_tug*w5 + 2*a_root*l_probe*mu*y_tug*w8,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = theta_debris - theta_tug
    w1 = ca.cos(w0)
    w2 = x_tug - x_debris
    w3 = ca.cos(theta_debris)
    w4 = -theta_debris
    w5 = phi_1 + w4
    w6 = ca.cos(w5)
    w7 = phi_2 + w4
    w8 = ca.cos(w7)
    w9 = ca.sin(theta_debris)
    w10 = y_tug - y_debris
    w11 = ca.sin(w5)
    w12 = ca.sin(w7)
    w13 = ca.sin(w0)
    w14 = w10*w3 + (1/2)*l_probe*w11 + (1/2)*l_probe*w12 - a_root*w13 - w2*w9
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*w1 + w2*w3 + (1/2)*l_probe*w6 + (1/2)*l_probe*w8 - (y_debris - y_tug)*w9,
        w14,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        theta_debris_dot*w14 + x_tug_dot*w3 + y_tug_dot*w9 - x_debris_dot*w3 - y_debris_dot*w9 + a_root*theta_tug_dot*w13 - (1/2)*l_probe*phi_1_dot*w11 - (1/2)*l_probe*phi_2_dot*w12,
        theta_debris_dot*((x_debris - x_tug)*w3 - a_root*w1 - w10*w9 - (1/2)*l_probe*w6 - (1/2)*l_probe*w8) + x_debris_dot*w9 + y_tug_dot*w3 - x_tug_dot*w9 - y_debris_dot*w3 + a_root*theta_tug_dot*w1 + (1/2)*l_probe*phi_1_dot*w6 + (1/2)*l_probe*phi_2_dot*w8,
    ))
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    out_moments = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -2*D_bend*w0*(phi_1_dot - theta_tug_dot) - 2*EJ*w0*(phi_1 - theta_tug),
        -2*D_bend*w0*(phi_2_dot - phi_1_dot) - 2*EJ*w0*(phi_2 - phi_1),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = ca.cos(theta_tug)
    w1 = ca.cos(phi_1)
    w2 = ca.sin(theta_tug)
    w3 = ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug + a_root*w0 + (1/2)*l_probe*w1,
        y_tug + a_root*w2 + (1/2)*l_probe*w3,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        x_tug_dot - a_root*theta_tug_dot*w2 - (1/2)*l_probe*phi_1_dot*w3,
        y_tug_dot + a_root*theta_tug_dot*w0 + (1/2)*l_probe*phi_1_dot*w1,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def contact():
    """
    Nozzle contact, upper and lower wall: gap along the wall normal [m]
    (negative when penetrating), its rate [m/s], normal force on the tip [N].
    """
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    w14 = phi_2 + w11
    w15 = ca.sin(w14)
    w16 = ca.cos(w5)
    w17 = a_root*w16
    w18 = w7*w10
    w19 = ca.cos(w12)
    w20 = (1/2)*l_probe*w19
    w21 = ca.cos(w14)
    w22 = (1/2)*l_probe*w21
    w23 = -(y_debris - y_tug)*w8
    w24 = w1*(w2 + w17 + w18 + w20 + w22 + w23)/w3
    w25 = R_throat + a_root*w6 + w7*w8 - w9*w10 - (1/2)*l_probe*w13 - (1/2)*l_probe*w15 + w24
    w26 = w0 + w4*w3*w25
    w27 = w9*w10
    w28 = (1/2)*l_probe*w13
    w29 = (1/2)*l_probe*w15
    w30 = -a_root*w6
    w31 = -w7*w8
    w32 = R_throat + w27 + w28 + w29 + w30 + w31 + w24
    w33 = w0 + w4*w3*w32
    w34 = -(1/2)*l_probe*w4*w1*w13
    w35 = -(1/2)*l_probe*w4*w1*w15
    w36 = w4*w1*(w27 + w28 + w29 + w30 + w31)
    w37 = (x_debris - x_tug)*w10 - a_root*w16 - w9*w8 - (1/2)*l_probe*w19 - (1/2)*l_probe*w21
    w38 = a_root*w4*w1*w6
    w39 = -w4*w1*w10
    w40 = -w4*w3*w8
    w41 = w4*w1*w10
    w42 = w4*w3*w8
    w43 = w4*w3*w10
    w44 = -w4*w1*w8
    w45 = w4*w1*w8
    w46 = -w4*w3*w10
    w47 = phi_1_dot*(w34 - (1/2)*l_probe*w4*w3*w19) + phi_2_dot*(w35 - (1/2)*l_probe*w4*w3*w21) + theta_debris_dot*(w36 - w4*w3*w37) + theta_tug_dot*(w38 - a_root*w4*w3*w16) + x_debris_dot*(w39 + w40) + x_tug_dot*(w41 + w42) + y_debris_dot*(w43 + w44) + y_tug_dot*(w45 + w46)
    w48 = phi_1_dot*((1/2)*l_probe*w4*w3*w19 + w34) + phi_2_dot*((1/2)*l_probe*w4*w3*w21 + w35) + theta_debris_dot*(w36 + w4*w3*w37) + theta_tug_dot*(w38 + a_root*w4*w3*w16) + x_debris_dot*(w42 + w39) + x_tug_dot*(w41 + w40) + y_debris_dot*(w44 + w46) + y_tug_dot*(w45 + w43)
    w49 = w17 + w18 + w20 + w22 + w23
    w50 = ca.if_else(ca.logic_and((d_exit >= w49), (d_throat <= w49)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w26,
        w33,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w47,
        w48,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((r_tip - w4*w3*w25 > 0), ca.fmax(0, -c_N*w26 - k_N*w47)*w50, 0),
        ca.if_else((r_tip - w4*w3*w32 > 0), ca.fmax(0, -c_N*w33 - k_N*w48)*w50, 0),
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
