# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 1 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 88930fc64a82f631728636517ac8060dc1ed4a5d1102e0b76d5a1ccf8b39c408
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
INPUTS_SHA256 = '88930fc64a82f631728636517ac8060dc1ed4a5d1102e0b76d5a1ccf8b39c408'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact')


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
    w0 = l_probe*mu
    w1 = m_tug + w0
    w2 = a_root*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (l_probe)**2*mu/2
    w5 = -w4*ca.sin(phi_1)
    w6 = w2*ca.cos(theta_tug)
    w7 = w4*ca.cos(phi_1)
    w8 = a_root*w4*ca.cos(phi_1 - theta_tug)
    out_M = ca.SX(ca.Sparsity.triplet(7, 7, [0, 2, 3, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 5, 6]), ca.vertcat(
        w1,
        w3,
        w5,
        w1,
        w6,
        w7,
        w3,
        w6,
        J_tug + (a_root)**2*w0,
        w8,
        w5,
        w7,
        w8,
        (l_probe)**3*mu/3,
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
    w0 = a_root*(theta_tug_dot)**2
    w1 = (phi_1_dot)**2
    w2 = l_probe*w1/2
    w3 = l_probe*mu
    w4 = -d_throat
    w5 = d_exit + w4
    w6 = R_exit - R_throat
    w7 = (1/ca.sqrt((w5)**2 + (w6)**2))
    w8 = ca.sin(theta_debris)
    w9 = ca.cos(theta_debris)
    w10 = (1/(w5)**1)
    w11 = w10*w6
    w12 = w11*w9
    w13 = w12 + w8
    w14 = -theta_tug
    w15 = theta_debris + w14
    w16 = a_root*ca.cos(w15)
    w17 = phi_1 - theta_debris
    w18 = l_probe*ca.cos(w17)
    w19 = w16 + w18 - w8*y_debris + w8*y_tug - w9*x_debris + w9*x_tug
    w20 = ca.if_else(ca.logic_and((d_exit >= w19), (d_throat <= w19)), 1, 0)
    w21 = w8*x_tug
    w22 = w9*y_debris
    w23 = w8*x_debris
    w24 = w9*y_tug
    w25 = ca.sin(w15)
    w26 = a_root*w25
    w27 = l_probe*ca.sin(w17)
    w28 = w21 + w22 - w23 - w24 + w26 - w27
    w29 = R_throat + w11*(w19 + w4)
    w30 = r_tip - w5*w7*(w28 + w29)
    w31 = w5*w7
    w32 = w11*w8
    w33 = w32 - w9
    w34 = -w33
    w35 = w31*y_debris_dot
    w36 = w31*y_tug_dot
    w37 = -w13
    w38 = w31*x_debris_dot
    w39 = w11*w26
    w40 = -w16 + w39
    w41 = theta_tug_dot*w31
    w42 = w11*w27
    w43 = -w18 - w42
    w44 = phi_1_dot*w31
    w45 = -w28
    w46 = w11*w45 + w19
    w47 = theta_debris_dot*w31
    w48 = ca.if_else((w30 > 0), w20*ca.fmax(0, c_N*w30 - k_N*(w13*w31*x_tug_dot + w33*w36 + w34*w35 + w37*w38 + w40*w41 + w43*w44 + w46*w47)), 0)
    w49 = w12 - w8
    w50 = r_tip - w5*w7*(-w21 - w22 + w23 + w24 - w26 + w27 + w29)
    w51 = w32 + w9
    w52 = -w49
    w53 = -w51
    w54 = w16 + w39
    w55 = w18 - w42
    w56 = w10*w45*w6 - w19
    w57 = ca.if_else((w50 > 0), w20*ca.fmax(0, c_N*w50 - k_N*(w31*w49*x_tug_dot + w35*w53 + w36*w51 + w38*w52 + w41*w54 + w44*w55 + w47*w56)), 0)
    w58 = w6*w7
    w59 = w58*w8
    w60 = w31*w9
    w61 = w59 - w60
    w62 = (1/(v_slip)**1)
    w63 = -w19
    w64 = w58*(phi_1_dot*w18 + theta_debris_dot*w63 + theta_tug_dot*w16 + w8*x_debris_dot - w8*x_tug_dot - w9*y_debris_dot + w9*y_tug_dot)
    w65 = -phi_1_dot*w27 + theta_debris_dot*w45 + theta_tug_dot*w26 - w8*y_debris_dot + w8*y_tug_dot - w9*x_debris_dot + w9*x_tug_dot
    w66 = mu_f*w48*ca.tanh(w62*(w31*w65 + w64))
    w67 = w59 + w60
    w68 = mu_f*w57*ca.tanh(w62*(w5*w65*w7 - w64))
    w69 = w58*w9
    w70 = w31*w8
    w71 = w69 + w70
    w72 = w69 - w70
    w73 = 2*phi_1_dot - 2*theta_tug_dot
    w74 = 1/(2*l_probe)
    w75 = D_bend*w74
    w76 = 2*phi_1 - 2*theta_tug
    w77 = EJ*w74
    w78 = (l_probe)**2
    w79 = ca.sin(phi_1 + w14)
    w80 = w16*w58
    w81 = w18*w58
    w82 = w27*w31
    w83 = w58*w63
    out_F = ca.SX(ca.Sparsity.triplet(7, 1, [0, 1, 2, 3, 4, 5, 6], [0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w13*w48*w5*w7 - w3*(-w0*ca.cos(theta_tug) - w2*ca.cos(phi_1)) + w49*w5*w57*w7 + w61*w66 - w67*w68,
        -w3*(-w0*ca.sin(theta_tug) - w2*ca.sin(phi_1)) + w33*w48*w5*w7 + w5*w51*w57*w7 - w66*w71 + w68*w72,
        a_root*mu*w1*w78*w79/2 + w40*w48*w5*w7 + w5*w54*w57*w7 - w66*(w26*w31 + w80) - w68*(a_root*w25*w5*w7 - w80) + w73*w75 + w76*w77,
        -mu*w0*w78*w79/2 + w43*w48*w5*w7 + w5*w55*w57*w7 - w66*(w81 - w82) - w68*(-w81 - w82) - w73*w75 - w76*w77,
        w37*w48*w5*w7 + w5*w52*w57*w7 - w61*w66 + w67*w68,
        w34*w48*w5*w7 + w5*w53*w57*w7 + w66*w71 - w68*w72,
        w46*w48*w5*w7 + w5*w56*w57*w7 - w66*(w31*w45 + w83) - w68*(w45*w5*w7 - w83),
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
    w0 = (theta_tug_dot)**2
    w1 = (phi_1_dot)**2
    w2 = (x_tug_dot)**2 + (y_tug_dot)**2
    w3 = l_probe*phi_1_dot
    w4 = a_root*theta_tug_dot
    w5 = 2*w4
    w6 = -theta_tug
    w7 = phi_1 + w6
    w8 = -d_throat
    w9 = d_exit + w8
    w10 = R_exit - R_throat
    w11 = (1/ca.sqrt((w10)**2 + (w9)**2))
    w12 = phi_1 - theta_debris
    w13 = l_probe*ca.sin(w12)
    w14 = ca.sin(theta_debris)
    w15 = w14*x_debris
    w16 = ca.cos(theta_debris)
    w17 = w16*y_tug
    w18 = theta_debris + w6
    w19 = a_root*ca.sin(w18)
    w20 = w14*x_tug
    w21 = w16*y_debris
    w22 = a_root*ca.cos(w18) + l_probe*ca.cos(w12) - w14*y_debris + w14*y_tug - w16*x_debris + w16*x_tug
    w23 = R_throat + w10*(w22 + w8)/w9
    w24 = r_tip - w11*w9*(w13 + w15 + w17 - w19 - w20 - w21 + w23)
    w25 = c_N*ca.if_else(ca.logic_and((d_exit >= w22), (d_throat <= w22)), 1, 0)/2
    w26 = r_tip - w11*w9*(-w13 - w15 - w17 + w19 + w20 + w21 + w23)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*(theta_debris_dot)**2/2 + J_tug*w0/2 + (l_probe)**3*mu*w1/24 + l_probe*mu*((a_root)**2*w0 + (l_probe)**2*w1/4 + w2 + w3*w4*ca.cos(w7) - w3*x_tug_dot*ca.sin(phi_1) + w3*y_tug_dot*ca.cos(phi_1) - w5*x_tug_dot*ca.sin(theta_tug) + w5*y_tug_dot*ca.cos(theta_tug))/2 + m_debris*((x_debris_dot)**2 + (y_debris_dot)**2)/2 + m_tug*w2/2,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        EJ*(w7)**2/(2*l_probe),
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((w24 > 0), (w24)**2*w25, 0) + ca.if_else((w26 > 0), w25*(w26)**2, 0),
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
    w0 = l_probe*mu
    w1 = a_root*ca.sin(theta_tug)
    w2 = theta_tug_dot*w1
    w3 = ca.sin(phi_1)
    w4 = (l_probe)**2*phi_1_dot
    w5 = mu*w4/2
    w6 = a_root*ca.cos(theta_tug)
    w7 = theta_tug_dot*w6
    w8 = ca.cos(phi_1)
    w9 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w10 = l_probe/2
    w11 = w10*w8
    w12 = w10*w3
    w13 = a_root*w10*ca.cos(phi_1 - theta_tug)
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        m_debris*x_debris_dot + m_tug*x_tug_dot - w0*w2 + w0*x_tug_dot - w3*w5,
        m_debris*y_debris_dot + m_tug*y_tug_dot + w0*w7 + w0*y_tug_dot + w5*w8,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + (l_probe)**3*mu*phi_1_dot/12 + m_debris*(x_debris*y_debris_dot - x_debris_dot*y_debris) + m_tug*w9 + w0*((a_root)**2*theta_tug_dot + phi_1_dot*w11*x_tug + phi_1_dot*w12*y_tug + phi_1_dot*w13 + theta_tug_dot*w13 - w1*x_tug_dot + w11*y_tug_dot - w12*x_tug_dot + w2*y_tug + w4/4 + w6*y_tug_dot + w7*x_tug + w9),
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
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*w0
    w5 = ca.cos(phi_1)
    w6 = (l_probe)**2
    w7 = mu*w6/2
    w8 = ca.sin(theta_tug)
    w9 = ca.sin(phi_1)
    w10 = (x_tug)**2 + (y_tug)**2
    w11 = 2*a_root
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_debris + m_tug*x_tug + w0*x_tug + w3*w4 + w5*w7),
        w2*(m_debris*y_debris + m_tug*y_tug + w0*y_tug + w4*w8 + w7*w9),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/12 + m_debris*((x_debris)**2 + (y_debris)**2) + m_tug*w10 + w0*((a_root)**2 + a_root*l_probe*ca.cos(phi_1 - theta_tug) + l_probe*w5*x_tug + l_probe*w9*y_tug + w10 + w11*w3*x_tug + w11*w8*y_tug + w6/4),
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
    w0 = ca.cos(theta_debris)
    w1 = ca.sin(theta_debris)
    w2 = theta_debris - theta_tug
    w3 = a_root*ca.cos(w2)
    w4 = phi_1 - theta_debris
    w5 = l_probe*ca.cos(w4)
    w6 = -w0*x_debris + w0*x_tug - w1*y_debris + w1*y_tug + w3 + w5
    w7 = a_root*ca.sin(w2)
    w8 = ca.sin(w4)
    w9 = l_probe*w8 - w0*y_debris + w0*y_tug + w1*x_debris - w1*x_tug - w7
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w6,
        w9,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -l_probe*phi_1_dot*w8 + theta_debris_dot*w9 + theta_tug_dot*w7 - w0*x_debris_dot + w0*x_tug_dot - w1*y_debris_dot + w1*y_tug_dot,
        phi_1_dot*w5 - theta_debris_dot*w6 + theta_tug_dot*w3 - w0*y_debris_dot + w0*y_tug_dot + w1*x_debris_dot - w1*x_tug_dot,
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
    w0 = (1/(l_probe)**1)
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
    w0 = a_root*ca.cos(theta_tug)
    w1 = l_probe/2
    w2 = w1*ca.cos(phi_1)
    w3 = a_root*ca.sin(theta_tug)
    w4 = w1*ca.sin(phi_1)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w0 + w2 + x_tug,
        w3 + w4 + y_tug,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w4 - theta_tug_dot*w3 + x_tug_dot,
        phi_1_dot*w2 + theta_tug_dot*w0 + y_tug_dot,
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
    w0 = -d_throat
    w1 = d_exit + w0
    w2 = R_exit - R_throat
    w3 = (1/ca.sqrt((w1)**2 + (w2)**2))
    w4 = ca.sin(theta_debris)
    w5 = w4*x_tug
    w6 = ca.cos(theta_debris)
    w7 = w6*y_debris
    w8 = w4*x_debris
    w9 = w6*y_tug
    w10 = theta_debris - theta_tug
    w11 = a_root*ca.sin(w10)
    w12 = phi_1 - theta_debris
    w13 = l_probe*ca.sin(w12)
    w14 = w11 - w13 + w5 + w7 - w8 - w9
    w15 = a_root*ca.cos(w10)
    w16 = l_probe*ca.cos(w12)
    w17 = w15 + w16 - w4*y_debris + w4*y_tug - w6*x_debris + w6*x_tug
    w18 = (1/(w1)**1)
    w19 = w18*w2
    w20 = R_throat + w19*(w0 + w17)
    w21 = r_tip - w1*w3*(w14 + w20)
    w22 = -w21
    w23 = r_tip - w1*w3*(-w11 + w13 + w20 - w5 - w7 + w8 + w9)
    w24 = -w23
    w25 = w19*w6
    w26 = w25 + w4
    w27 = w1*w3
    w28 = w27*x_tug_dot
    w29 = w19*w4
    w30 = w29 - w6
    w31 = w27*y_debris_dot
    w32 = w27*y_tug_dot
    w33 = w27*x_debris_dot
    w34 = w11*w19
    w35 = theta_tug_dot*w27
    w36 = w13*w19
    w37 = phi_1_dot*w27
    w38 = -w14
    w39 = theta_debris_dot*w27
    w40 = w26*w28 - w26*w33 - w30*w31 + w30*w32 + w35*(-w15 + w34) + w37*(-w16 - w36) + w39*(w17 + w19*w38)
    w41 = w29 + w6
    w42 = w25 - w4
    w43 = w28*w42 - w31*w41 + w32*w41 - w33*w42 + w35*(w15 + w34) + w37*(w16 - w36) + w39*(-w17 + w18*w2*w38)
    w44 = ca.if_else(ca.logic_and((d_exit >= w17), (d_throat <= w17)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w22,
        w24,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w40,
        w43,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((w21 > 0), w44*ca.fmax(0, -c_N*w22 - k_N*w40), 0),
        ca.if_else((w23 > 0), w44*ca.fmax(0, -c_N*w24 - k_N*w43), 0),
    ))
    return ca.Function("contact", [q, qd, p], [out_gap, out_gap_rate, out_normal_force], ["q", "qd", "p"], ["gap", "gap_rate", "normal_force"])
