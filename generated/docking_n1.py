# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 1 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 0268aff65138e68155693269176b18eb9e3f7daf82b6742f6249e1d21210b7fc
"""
Tug + 1-link probe + debris, docking configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], x_debris [m], y_debris [m], theta_debris [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'docking'
LINKS = 1
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('x_debris', 'm'), ('y_debris', 'm'), ('theta_debris', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '0268aff65138e68155693269176b18eb9e3f7daf82b6742f6249e1d21210b7fc'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact', 'nozzle_wall')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], x_debris [m], y_debris [m], theta_debris [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = -a_root*l_probe*mu*ca.sin(theta_tug)
    w2 = l_probe**2
    w3 = -(1/2)*mu*w2*ca.sin(phi_1)
    w4 = a_root*l_probe*mu*ca.cos(theta_tug)
    w5 = (1/2)*mu*w2*ca.cos(phi_1)
    w6 = (1/2)*a_root*mu*w2*ca.cos(phi_1 - theta_tug)
    out_M = ca.SX(ca.Sparsity.triplet(7, 7, [0, 2, 3, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 5, 6]), ca.vertcat(
        w0,
        w1,
        w3,
        w0,
        w4,
        w5,
        w1,
        w4,
        J_tug + l_probe*mu*(a_root**2),
        w6,
        w3,
        w5,
        w6,
        (1/3)*mu*(l_probe**3),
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
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    w13 = phi_1 - theta_debris
    w14 = ca.sin(w13)
    w15 = y_tug - y_debris
    w16 = ca.cos(w10)
    w17 = a_root*w16
    w18 = ca.cos(w13)
    w19 = l_probe*w18
    w20 = w12*w4
    w21 = -(y_debris - y_tug)*w6
    w22 = w0*(w1 + w17 + w19 + w20 + w21)/w2
    w23 = R_throat + a_root*w11 + w12*w6 - l_probe*w14 - w15*w4 + w22
    w24 = -r_tip
    w25 = -l_probe*w3*w0*w14
    w26 = w25 - l_probe*w3*w2*w18
    w27 = l_probe*w14
    w28 = w15*w4
    w29 = -a_root*w11
    w30 = -w12*w6
    w31 = w27 + w28 + w29 + w30
    w32 = w3*w0*w31
    w33 = (x_debris - x_tug)*w4 - a_root*w16 - l_probe*w18 - w15*w6
    w34 = w32 - w3*w2*w33
    w35 = a_root*w3*w0*w11
    w36 = w35 - a_root*w3*w2*w16
    w37 = -w3*w0*w4
    w38 = -w3*w2*w6
    w39 = w37 + w38
    w40 = w3*w2*w4
    w41 = -w3*w0*w6
    w42 = w40 + w41
    w43 = w3*w0*w6
    w44 = -w3*w2*w4
    w45 = w43 + w44
    w46 = w17 + w19 + w20 + w21
    w47 = ca.if_else(ca.logic_and((d_exit >= w46), (d_throat <= w46)), 1, 0)
    w48 = ca.if_else((r_tip - w3*w2*w23 > 0), ca.fmax(0, -c_N*(w24 + w3*w2*w23) - k_N*(phi_1_dot*w26 + theta_debris_dot*w34 + theta_tug_dot*w36 + x_debris_dot*w39 + x_tug_dot*w8 + y_debris_dot*w42 + y_tug_dot*w45))*w47, 0)
    w49 = w5 + w38
    w50 = R_throat + w27 + w28 + w29 + w30 + w22
    w51 = l_probe*w3*w2*w18 + w25
    w52 = w32 + w3*w2*w33
    w53 = w35 + a_root*w3*w2*w16
    w54 = w7 + w37
    w55 = w41 + w44
    w56 = w43 + w40
    w57 = ca.if_else((r_tip - w3*w2*w50 > 0), ca.fmax(0, -c_N*(w24 + w3*w2*w50) - k_N*(phi_1_dot*w51 + theta_debris_dot*w52 + theta_tug_dot*w53 + x_debris_dot*w54 + x_tug_dot*w49 + y_debris_dot*w55 + y_tug_dot*w56))*w47, 0)
    w58 = l_probe**2
    w59 = phi_1_dot**2
    w60 = 1/v_slip
    w61 = -l_probe*w3*w2*w14
    w62 = -l_probe*w3*w0*w18 + w61
    w63 = w3*w2*w31
    w64 = w63 - w3*w0*w33
    w65 = a_root*w3*w2*w11
    w66 = w65 - a_root*w3*w0*w16
    w67 = ca.tanh(w60*(phi_1_dot*w62 + theta_debris_dot*w64 + theta_tug_dot*w66 + x_debris_dot*w55 + x_tug_dot*w56 + y_debris_dot*w49 + y_tug_dot*w54))
    w68 = l_probe*w3*w0*w18 + w61
    w69 = w3*w0*w33 + w63
    w70 = a_root*w3*w0*w16 + w65
    w71 = ca.tanh(w60*(phi_1_dot*w68 + theta_debris_dot*w69 + theta_tug_dot*w70 + x_debris_dot*w45 + x_tug_dot*w42 + y_debris_dot*w39 + y_tug_dot*w8))
    w72 = theta_tug_dot**2
    w73 = 1/l_probe
    w74 = phi_1_dot - theta_tug_dot
    w75 = phi_1 + w9
    w76 = ca.sin(w75)
    out_F = ca.SX(ca.Sparsity.triplet(7, 1, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w8*w48 + w49*w57 + (1/2)*mu*w58*w59*ca.cos(phi_1) - mu_f*w56*w57*w67 - mu_f*w42*w48*w71 + a_root*l_probe*mu*w72*ca.cos(theta_tug),
        w56*w57 + w45*w48 + (1/2)*mu*w58*w59*ca.sin(phi_1) - mu_f*w8*w48*w71 - mu_f*w54*w57*w67 + a_root*l_probe*mu*w72*ca.sin(theta_tug),
        w53*w57 + w36*w48 + D_bend*w73*w74 + EJ*w73*w75 - mu_f*w70*w48*w71 - mu_f*w66*w57*w67 + (1/2)*a_root*mu*w58*w59*w76,
        w51*w57 + w26*w48 - D_bend*w73*w74 - EJ*w73*w75 - mu_f*w68*w48*w71 - mu_f*w62*w57*w67 - (1/2)*a_root*mu*w58*w72*w76,
        w54*w57 + w39*w48 - mu_f*w45*w48*w71 - mu_f*w55*w57*w67,
        w42*w48 + w55*w57 - mu_f*w49*w57*w67 - mu_f*w39*w48*w71,
        w52*w57 + w34*w48 - mu_f*w69*w48*w71 - mu_f*w64*w57*w67,
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_tug + l_probe*mu
    w1 = l_probe**2
    w2 = -theta_tug
    w3 = phi_1 + w2
    w4 = R_exit - R_throat
    w5 = -d_throat
    w6 = d_exit + w5
    w7 = 1/ca.sqrt(w4**2 + w6**2)
    w8 = theta_debris + w2
    w9 = ca.sin(w8)
    w10 = x_tug - x_debris
    w11 = ca.sin(theta_debris)
    w12 = phi_1 - theta_debris
    w13 = ca.sin(w12)
    w14 = y_tug - y_debris
    w15 = ca.cos(theta_debris)
    w16 = a_root*ca.cos(w8)
    w17 = l_probe*ca.cos(w12)
    w18 = w10*w15
    w19 = -(y_debris - y_tug)*w11
    w20 = w4*(w5 + w16 + w17 + w18 + w19)/w6
    w21 = R_throat + a_root*w9 + w10*w11 - l_probe*w13 - w14*w15 + w20
    w22 = -r_tip
    w23 = w16 + w17 + w18 + w19
    w24 = ca.if_else(ca.logic_and((d_exit >= w23), (d_throat <= w23)), 1, 0)
    w25 = R_throat + l_probe*w13 + w14*w15 - a_root*w9 - w10*w11 + w20
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J_debris*(theta_debris_dot**2) + (1/2)*m_debris*(x_debris_dot**2) + (1/2)*m_debris*(y_debris_dot**2) + (1/2)*(theta_tug_dot**2)*(J_tug + l_probe*mu*(a_root**2)) + (1/2)*(x_tug_dot**2)*w0 + (1/2)*(y_tug_dot**2)*w0 + (1/6)*mu*(l_probe**3)*(phi_1_dot**2) + (1/2)*mu*phi_1_dot*y_tug_dot*w1*ca.cos(phi_1) - (1/2)*mu*phi_1_dot*x_tug_dot*w1*ca.sin(phi_1) + a_root*l_probe*mu*theta_tug_dot*y_tug_dot*ca.cos(theta_tug) + (1/2)*a_root*mu*phi_1_dot*theta_tug_dot*w1*ca.cos(w3) - a_root*l_probe*mu*theta_tug_dot*x_tug_dot*ca.sin(theta_tug),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*EJ*(w3**2)/l_probe,
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((r_tip - w7*w6*w21 > 0), (1/2)*c_N*((w22 + w7*w6*w21)**2)*w24, 0) + ca.if_else((r_tip - w7*w6*w25 > 0), (1/2)*c_N*((w22 + w7*w6*w25)**2)*w24, 0),
    ))
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe**2
    w1 = ca.sin(phi_1)
    w2 = ca.sin(theta_tug)
    w3 = ca.cos(phi_1)
    w4 = ca.cos(theta_tug)
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_tug*x_tug_dot + l_probe*mu*x_tug_dot - (1/2)*mu*phi_1_dot*w0*w1 - a_root*l_probe*mu*theta_tug_dot*w2,
        m_debris*y_debris_dot + m_tug*y_tug_dot + l_probe*mu*y_tug_dot + (1/2)*mu*phi_1_dot*w0*w3 + a_root*l_probe*mu*theta_tug_dot*w4,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + ((1/2)*mu*y_tug_dot*w0 + (1/2)*mu*phi_1_dot*x_tug*w0)*w3 + (a_root*l_probe*mu*y_tug_dot + a_root*l_probe*mu*theta_tug_dot*x_tug)*w4 + ((1/2)*a_root*mu*phi_1_dot*w0 + (1/2)*a_root*mu*theta_tug_dot*w0)*ca.cos(phi_1 - theta_tug) - ((1/2)*mu*x_tug_dot*w0 - (1/2)*mu*phi_1_dot*y_tug*w0)*w1 - (a_root*l_probe*mu*x_tug_dot - a_root*l_probe*mu*theta_tug_dot*y_tug)*w2 + m_debris*x_debris*y_debris_dot + m_tug*x_tug*y_tug_dot - m_debris*x_debris_dot*y_debris - m_tug*x_tug_dot*y_tug + (1/3)*mu*phi_1_dot*(l_probe**3) + l_probe*mu*theta_tug_dot*(a_root**2) + l_probe*mu*x_tug*y_tug_dot - l_probe*mu*x_tug_dot*y_tug,
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = m_debris + m_tug + l_probe*mu
    w1 = 1/w0
    w2 = l_probe**2
    w3 = ca.cos(phi_1)
    w4 = ca.cos(theta_tug)
    w5 = ca.sin(phi_1)
    w6 = ca.sin(theta_tug)
    w7 = x_tug**2
    w8 = y_tug**2
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w0,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w1*(m_debris*x_debris + m_tug*x_tug + l_probe*mu*x_tug + (1/2)*mu*w2*w3 + a_root*l_probe*mu*w4),
        w1*(m_debris*y_debris + m_tug*y_tug + l_probe*mu*y_tug + (1/2)*mu*w2*w5 + a_root*l_probe*mu*w6),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + m_debris*(x_debris**2) + m_debris*(y_debris**2) + m_tug*w7 + m_tug*w8 + (1/3)*mu*(l_probe**3) + l_probe*mu*(a_root**2) + l_probe*mu*w7 + l_probe*mu*w8 + a_root*mu*w2*ca.cos(phi_1 - theta_tug) + mu*x_tug*w2*w3 + mu*y_tug*w2*w5 + 2*a_root*l_probe*mu*x_tug*w4 + 2*a_root*l_probe*mu*y_tug*w6,
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = theta_debris - theta_tug
    w1 = ca.cos(w0)
    w2 = phi_1 - theta_debris
    w3 = ca.cos(w2)
    w4 = x_tug - x_debris
    w5 = ca.cos(theta_debris)
    w6 = ca.sin(theta_debris)
    w7 = ca.sin(w2)
    w8 = y_tug - y_debris
    w9 = ca.sin(w0)
    w10 = l_probe*w7 + w8*w5 - a_root*w9 - w4*w6
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        a_root*w1 + l_probe*w3 + w4*w5 - (y_debris - y_tug)*w6,
        w10,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        theta_debris_dot*w10 + x_tug_dot*w5 + y_tug_dot*w6 - x_debris_dot*w5 - y_debris_dot*w6 + a_root*theta_tug_dot*w9 - l_probe*phi_1_dot*w7,
        theta_debris_dot*((x_debris - x_tug)*w5 - a_root*w1 - l_probe*w3 - w8*w6) + x_debris_dot*w6 + y_tug_dot*w5 - x_tug_dot*w6 - y_debris_dot*w5 + a_root*theta_tug_dot*w1 + l_probe*phi_1_dot*w3,
    ))
    return ca.Function("tip", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])


def joint_moments():
    """
    Moment of each joint's spring and damper on its outer link
    [N m]; joint 1 is the root (tug to link 1).
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    out_moments = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        -D_bend*w0*(phi_1_dot - theta_tug_dot) - EJ*w0*(phi_1 - theta_tug),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 7)
    x_tug, y_tug, theta_tug, phi_1, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 7)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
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
    w9 = phi_1 - theta_debris
    w10 = ca.sin(w9)
    w11 = y_tug - y_debris
    w12 = ca.cos(theta_debris)
    w13 = ca.cos(w5)
    w14 = a_root*w13
    w15 = ca.cos(w9)
    w16 = l_probe*w15
    w17 = w7*w12
    w18 = -(y_debris - y_tug)*w8
    w19 = w1*(w2 + w14 + w16 + w17 + w18)/w3
    w20 = R_throat + a_root*w6 + w7*w8 - l_probe*w10 - w11*w12 + w19
    w21 = w0 + w4*w3*w20
    w22 = l_probe*w10
    w23 = w11*w12
    w24 = -a_root*w6
    w25 = -w7*w8
    w26 = R_throat + w22 + w23 + w24 + w25 + w19
    w27 = w0 + w4*w3*w26
    w28 = -l_probe*w4*w1*w10
    w29 = w4*w1*(w22 + w23 + w24 + w25)
    w30 = (x_debris - x_tug)*w12 - a_root*w13 - l_probe*w15 - w11*w8
    w31 = a_root*w4*w1*w6
    w32 = -w4*w1*w12
    w33 = -w4*w3*w8
    w34 = w4*w1*w12
    w35 = w4*w3*w8
    w36 = w4*w3*w12
    w37 = -w4*w1*w8
    w38 = w4*w1*w8
    w39 = -w4*w3*w12
    w40 = phi_1_dot*(w28 - l_probe*w4*w3*w15) + theta_debris_dot*(w29 - w4*w3*w30) + theta_tug_dot*(w31 - a_root*w4*w3*w13) + x_debris_dot*(w32 + w33) + x_tug_dot*(w34 + w35) + y_debris_dot*(w36 + w37) + y_tug_dot*(w38 + w39)
    w41 = phi_1_dot*(l_probe*w4*w3*w15 + w28) + theta_debris_dot*(w29 + w4*w3*w30) + theta_tug_dot*(w31 + a_root*w4*w3*w13) + x_debris_dot*(w35 + w32) + x_tug_dot*(w34 + w33) + y_debris_dot*(w37 + w39) + y_tug_dot*(w38 + w36)
    w42 = w14 + w16 + w17 + w18
    w43 = ca.if_else(ca.logic_and((d_exit >= w42), (d_throat <= w42)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w21,
        w27,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w40,
        w41,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((r_tip - w4*w3*w20 > 0), ca.fmax(0, -c_N*w21 - k_N*w40)*w43, 0),
        ca.if_else((r_tip - w4*w3*w26 > 0), ca.fmax(0, -c_N*w27 - k_N*w41)*w43, 0),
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
