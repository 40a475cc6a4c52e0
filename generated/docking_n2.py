# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 2 --configuration docking
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 218653629515ed30f274117f6997880e93f5dd34a58fc7a174dc6958477ba730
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
INPUTS_SHA256 = '218653629515ed30f274117f6997880e93f5dd34a58fc7a174dc6958477ba730'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point', 'contact')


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
    w0 = l_probe*mu
    w1 = m_tug + w0
    w2 = a_root*w0
    w3 = -w2*ca.sin(theta_tug)
    w4 = (l_probe)**2*mu
    w5 = 3*w4/8
    w6 = -w5*ca.sin(phi_1)
    w7 = w4/8
    w8 = -w7*ca.sin(phi_2)
    w9 = w2*ca.cos(theta_tug)
    w10 = w5*ca.cos(phi_1)
    w11 = w7*ca.cos(phi_2)
    w12 = -theta_tug
    w13 = a_root*w5*ca.cos(phi_1 + w12)
    w14 = a_root*w7*ca.cos(phi_2 + w12)
    w15 = (l_probe)**3*mu
    w16 = w15*ca.cos(phi_1 - phi_2)/16
    out_M = ca.SX(ca.Sparsity.triplet(8, 8, [0, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 5, 6, 7], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 5, 6, 7]), ca.vertcat(
        w1,
        w3,
        w6,
        w8,
        w1,
        w9,
        w10,
        w11,
        w3,
        w9,
        J_tug + (a_root)**2*w0,
        w13,
        w14,
        w6,
        w10,
        w13,
        w15/6,
        w16,
        w8,
        w11,
        w14,
        w16,
        w15/24,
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
    w0 = a_root*(theta_tug_dot)**2
    w1 = w0*ca.cos(theta_tug)
    w2 = (phi_1_dot)**2
    w3 = w2*ca.cos(phi_1)
    w4 = l_probe/4
    w5 = l_probe/2
    w6 = mu*w5
    w7 = (phi_2_dot)**2
    w8 = w4*w7
    w9 = -d_throat
    w10 = d_exit + w9
    w11 = R_exit - R_throat
    w12 = (1/ca.sqrt((w10)**2 + (w11)**2))
    w13 = ca.sin(theta_debris)
    w14 = ca.cos(theta_debris)
    w15 = (1/(w10)**1)
    w16 = w11*w15
    w17 = w14*w16
    w18 = w13 + w17
    w19 = -theta_tug
    w20 = theta_debris + w19
    w21 = a_root*ca.cos(w20)
    w22 = -theta_debris
    w23 = phi_1 + w22
    w24 = w5*ca.cos(w23)
    w25 = phi_2 + w22
    w26 = w5*ca.cos(w25)
    w27 = -w13*y_debris + w13*y_tug - w14*x_debris + w14*x_tug + w21 + w24 + w26
    w28 = ca.if_else(ca.logic_and((d_exit >= w27), (d_throat <= w27)), 1, 0)
    w29 = ca.sin(w20)
    w30 = a_root*w29
    w31 = w13*x_tug
    w32 = w14*y_debris
    w33 = w13*x_debris
    w34 = w14*y_tug
    w35 = w5*ca.sin(w23)
    w36 = w5*ca.sin(w25)
    w37 = R_throat + w16*(w27 + w9)
    w38 = r_tip - w10*w12*(w30 + w31 + w32 - w33 - w34 - w35 - w36 + w37)
    w39 = w10*w12
    w40 = w13*w16
    w41 = -w14 + w40
    w42 = -w41
    w43 = w39*y_debris_dot
    w44 = w39*y_tug_dot
    w45 = -w18
    w46 = w39*x_debris_dot
    w47 = w16*w30
    w48 = -w21 + w47
    w49 = theta_tug_dot*w39
    w50 = w16*w35
    w51 = -w24 - w50
    w52 = phi_1_dot*w39
    w53 = w16*w36
    w54 = -w26 - w53
    w55 = phi_2_dot*w39
    w56 = -w30 - w31 - w32 + w33 + w34 + w35 + w36
    w57 = w16*w56 + w27
    w58 = theta_debris_dot*w39
    w59 = ca.if_else((w38 > 0), w28*ca.fmax(0, c_N*w38 - k_N*(w18*w39*x_tug_dot + w41*w44 + w42*w43 + w45*w46 + w48*w49 + w51*w52 + w54*w55 + w57*w58)), 0)
    w60 = -w13 + w17
    w61 = r_tip - w10*w12*(w37 + w56)
    w62 = w14 + w40
    w63 = -w60
    w64 = -w62
    w65 = w21 + w47
    w66 = w24 - w50
    w67 = w26 - w53
    w68 = w11*w15*w56 - w27
    w69 = ca.if_else((w61 > 0), w28*ca.fmax(0, c_N*w61 - k_N*(w39*w60*x_tug_dot + w43*w64 + w44*w62 + w46*w63 + w49*w65 + w52*w66 + w55*w67 + w58*w68)), 0)
    w70 = w11*w12
    w71 = w13*w70
    w72 = w14*w39
    w73 = w71 - w72
    w74 = (1/(v_slip)**1)
    w75 = -w27
    w76 = w70*(phi_1_dot*w24 + phi_2_dot*w26 + theta_debris_dot*w75 + theta_tug_dot*w21 + w13*x_debris_dot - w13*x_tug_dot - w14*y_debris_dot + w14*y_tug_dot)
    w77 = -phi_1_dot*w35 - phi_2_dot*w36 + theta_debris_dot*w56 + theta_tug_dot*w30 - w13*y_debris_dot + w13*y_tug_dot - w14*x_debris_dot + w14*x_tug_dot
    w78 = mu_f*w59*ca.tanh(w74*(w39*w77 + w76))
    w79 = w71 + w72
    w80 = mu_f*w69*ca.tanh(w74*(w10*w12*w77 - w76))
    w81 = w0*ca.sin(theta_tug)
    w82 = w2*ca.sin(phi_1)
    w83 = w14*w70
    w84 = w13*w39
    w85 = w83 + w84
    w86 = w83 - w84
    w87 = 2*phi_1_dot
    w88 = -2*theta_tug_dot + w87
    w89 = (1/(l_probe)**1)
    w90 = D_bend*w89
    w91 = 2*phi_1
    w92 = -2*theta_tug + w91
    w93 = EJ*w89
    w94 = (l_probe)**2
    w95 = ca.sin(phi_1 + w19)
    w96 = w5*w95
    w97 = ca.sin(phi_2 + w19)
    w98 = w21*w70
    w99 = -2*phi_2_dot + w87
    w100 = -2*phi_2 + w91
    w101 = w94/8
    w102 = w101*ca.sin(phi_1 - phi_2)
    w103 = w24*w70
    w104 = w35*w39
    w105 = w26*w70
    w106 = w36*w39
    w107 = w70*w75
    out_F = ca.SX(ca.Sparsity.triplet(8, 1, [0, 1, 2, 3, 4, 5, 6, 7], [0, 0, 0, 0, 0, 0, 0, 0]), ca.vertcat(
        w10*w12*w18*w59 + w10*w12*w60*w69 - w6*(-w1 - w3*w4) - w6*(-w1 - w3*w5 - w8*ca.cos(phi_2)) + w73*w78 - w79*w80,
        w10*w12*w41*w59 + w10*w12*w62*w69 - w6*(-w4*w82 - w81) - w6*(-w5*w82 - w8*ca.sin(phi_2) - w81) - w78*w85 + w80*w86,
        a_root*mu*w2*w94*w95/8 + w10*w12*w48*w59 + w10*w12*w65*w69 - w6*(-a_root*w2*w96 - a_root*w8*w97) - w78*(w30*w39 + w98) - w80*(a_root*w10*w12*w29 - w98) + w88*w90 + w92*w93,
        -mu*w0*w101*w95 + w10*w12*w51*w59 + w10*w12*w66*w69 - w100*w93 - w6*(w0*w96 + w102*w7) - w78*(w103 - w104) - w80*(-w103 - w104) - w88*w90 - w90*w99 - w92*w93,
        w10*w12*w54*w59 + w10*w12*w67*w69 + w100*w93 - w6*(w0*w4*w97 - w102*w2) - w78*(w105 - w106) - w80*(-w105 - w106) + w90*w99,
        w10*w12*w45*w59 + w10*w12*w63*w69 - w73*w78 + w79*w80,
        w10*w12*w42*w59 + w10*w12*w64*w69 + w78*w85 - w80*w86,
        w10*w12*w57*w59 + w10*w12*w68*w69 - w78*(w107 + w39*w56) - w80*(w10*w12*w56 - w107),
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
    w0 = (theta_tug_dot)**2
    w1 = (phi_1_dot)**2
    w2 = (l_probe)**3*mu/192
    w3 = (phi_2_dot)**2
    w4 = (x_tug_dot)**2 + (y_tug_dot)**2
    w5 = (l_probe)**2
    w6 = w1*w5
    w7 = y_tug_dot*ca.cos(phi_1)
    w8 = l_probe/2
    w9 = phi_1_dot*w8
    w10 = x_tug_dot*ca.sin(phi_1)
    w11 = -theta_tug
    w12 = phi_1 + w11
    w13 = a_root*theta_tug_dot
    w14 = w13*ca.cos(w12)
    w15 = 2*w13
    w16 = (a_root)**2*w0 - w15*x_tug_dot*ca.sin(theta_tug) + w15*y_tug_dot*ca.cos(theta_tug) + w4
    w17 = l_probe*mu/4
    w18 = l_probe*phi_1_dot
    w19 = phi_2_dot*w8
    w20 = phi_1 - phi_2
    w21 = EJ/l_probe
    w22 = -d_throat
    w23 = d_exit + w22
    w24 = R_exit - R_throat
    w25 = (1/ca.sqrt((w23)**2 + (w24)**2))
    w26 = theta_debris + w11
    w27 = a_root*ca.sin(w26)
    w28 = ca.sin(theta_debris)
    w29 = w28*x_tug
    w30 = ca.cos(theta_debris)
    w31 = w30*y_debris
    w32 = w28*x_debris
    w33 = w30*y_tug
    w34 = -theta_debris
    w35 = phi_1 + w34
    w36 = w8*ca.sin(w35)
    w37 = phi_2 + w34
    w38 = w8*ca.sin(w37)
    w39 = a_root*ca.cos(w26) - w28*y_debris + w28*y_tug - w30*x_debris + w30*x_tug + w8*ca.cos(w35) + w8*ca.cos(w37)
    w40 = R_throat + w24*(w22 + w39)/w23
    w41 = r_tip - w23*w25*(w27 + w29 + w31 - w32 - w33 - w36 - w38 + w40)
    w42 = c_N*ca.if_else(ca.logic_and((d_exit >= w39), (d_throat <= w39)), 1, 0)/2
    w43 = r_tip - w23*w25*(-w27 - w29 - w31 + w32 + w33 + w36 + w38 + w40)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*(theta_debris_dot)**2/2 + J_tug*w0/2 + m_debris*((x_debris_dot)**2 + (y_debris_dot)**2)/2 + m_tug*w4/2 + w1*w2 + w17*(-w10*w9 + w14*w9 + w16 + w6/16 + w7*w9) + w17*(phi_1_dot*phi_2_dot*w5*ca.cos(w20)/4 - w10*w18 + w13*w19*ca.cos(phi_2 + w11) + w14*w18 + w16 + w18*w7 - w19*x_tug_dot*ca.sin(phi_2) + w19*y_tug_dot*ca.cos(phi_2) + w3*w5/16 + w6/4) + w2*w3,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w12)**2*w21 + (w20)**2*w21,
    ))
    out_contact = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.if_else((w41 > 0), (w41)**2*w42, 0) + ca.if_else((w43 > 0), w42*(w43)**2, 0),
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
    w0 = l_probe*mu
    w1 = a_root*ca.sin(theta_tug)
    w2 = theta_tug_dot*w1
    w3 = ca.sin(phi_1)
    w4 = (l_probe)**2
    w5 = phi_1_dot*w4
    w6 = 3*mu*w5/8
    w7 = ca.sin(phi_2)
    w8 = phi_2_dot*w4
    w9 = mu*w8/8
    w10 = a_root*ca.cos(theta_tug)
    w11 = theta_tug_dot*w10
    w12 = ca.cos(phi_1)
    w13 = ca.cos(phi_2)
    w14 = (l_probe)**3*mu/96
    w15 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w16 = l_probe/4
    w17 = w3*x_tug_dot
    w18 = w12*y_tug_dot
    w19 = phi_1_dot*w16
    w20 = -theta_tug
    w21 = a_root*ca.cos(phi_1 + w20)
    w22 = theta_tug_dot*w21
    w23 = w12*x_tug
    w24 = w3*y_tug
    w25 = (a_root)**2*theta_tug_dot - w1*x_tug_dot + w10*y_tug_dot + w11*x_tug + w15 + w2*y_tug
    w26 = w0/2
    w27 = l_probe/2
    w28 = w16*w7
    w29 = w13*w16
    w30 = ca.cos(phi_1 - phi_2)/8
    w31 = phi_1_dot*w27
    w32 = a_root*w16*ca.cos(phi_2 + w20)
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_debris_dot + m_tug*x_tug_dot - w0*w2 - w3*w6 - w7*w9,
        m_debris*y_debris_dot + m_tug*y_tug_dot + w0*w11 + w0*y_tug_dot + w12*w6 + w13*w9,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*theta_debris_dot + J_tug*theta_tug_dot + m_debris*(x_debris*y_debris_dot - x_debris_dot*y_debris) + m_tug*w15 + phi_1_dot*w14 + phi_2_dot*w14 + w26*(-w16*w17 + w16*w18 + w16*w22 + w19*w21 + w19*w23 + w19*w24 + w25 + w5/16) + w26*(phi_2_dot*w28*y_tug + phi_2_dot*w29*x_tug + phi_2_dot*w32 + theta_tug_dot*w32 - w17*w27 + w18*w27 + w21*w31 + w22*w27 + w23*w31 + w24*w31 + w25 - w28*x_tug_dot + w29*y_tug_dot + w30*w5 + w30*w8 + w5/4 + w8/16),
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
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*w0
    w5 = ca.cos(phi_1)
    w6 = (l_probe)**2
    w7 = mu*w6
    w8 = 3*w7/8
    w9 = ca.cos(phi_2)
    w10 = w7/8
    w11 = ca.sin(theta_tug)
    w12 = ca.sin(phi_1)
    w13 = ca.sin(phi_2)
    w14 = (x_tug)**2 + (y_tug)**2
    w15 = -theta_tug
    w16 = a_root*l_probe
    w17 = w16*ca.cos(phi_1 + w15)
    w18 = l_probe*x_tug
    w19 = w18*w5
    w20 = l_probe*y_tug
    w21 = w12*w20
    w22 = 2*a_root
    w23 = (a_root)**2 + w11*w22*y_tug + w14 + w22*w3*x_tug
    w24 = w0/2
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_debris + m_tug*x_tug + w0*x_tug + w10*w9 + w3*w4 + w5*w8),
        w2*(m_debris*y_debris + m_tug*y_tug + w0*y_tug + w10*w13 + w11*w4 + w12*w8),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/48 + m_debris*((x_debris)**2 + (y_debris)**2) + m_tug*w14 + w24*(w17/2 + w19/2 + w21/2 + w23 + w6/16) + w24*(w13*w20/2 + w16*ca.cos(phi_2 + w15)/2 + w17 + w18*w9/2 + w19 + w21 + w23 + w6*ca.cos(phi_1 - phi_2)/4 + 5*w6/16),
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
    w0 = ca.cos(theta_debris)
    w1 = ca.sin(theta_debris)
    w2 = theta_debris - theta_tug
    w3 = a_root*ca.cos(w2)
    w4 = -theta_debris
    w5 = phi_1 + w4
    w6 = l_probe/2
    w7 = w6*ca.cos(w5)
    w8 = phi_2 + w4
    w9 = w6*ca.cos(w8)
    w10 = -w0*x_debris + w0*x_tug - w1*y_debris + w1*y_tug + w3 + w7 + w9
    w11 = a_root*ca.sin(w2)
    w12 = w6*ca.sin(w5)
    w13 = w6*ca.sin(w8)
    w14 = -w0*y_debris + w0*y_tug + w1*x_debris - w1*x_tug - w11 + w12 + w13
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w10,
        w14,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w12 - phi_2_dot*w13 + theta_debris_dot*w14 + theta_tug_dot*w11 - w0*x_debris_dot + w0*x_tug_dot - w1*y_debris_dot + w1*y_tug_dot,
        phi_1_dot*w7 + phi_2_dot*w9 - theta_debris_dot*w10 + theta_tug_dot*w3 - w0*y_debris_dot + w0*y_tug_dot + w1*x_debris_dot - w1*x_tug_dot,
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
    w0 = 2/l_probe
    w1 = D_bend*w0
    w2 = EJ*w0
    out_moments = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -w1*(phi_1_dot - theta_tug_dot) - w2*(phi_1 - theta_tug),
        -w1*(-phi_1_dot + phi_2_dot) - w2*(-phi_1 + phi_2),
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
    q = ca.SX.sym("q", 8)
    x_tug, y_tug, theta_tug, phi_1, phi_2, x_debris, y_debris, theta_debris = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 8)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, x_debris_dot, y_debris_dot, theta_debris_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = -d_throat
    w1 = d_exit + w0
    w2 = R_exit - R_throat
    w3 = (1/ca.sqrt((w1)**2 + (w2)**2))
    w4 = theta_debris - theta_tug
    w5 = a_root*ca.sin(w4)
    w6 = ca.sin(theta_debris)
    w7 = w6*x_tug
    w8 = ca.cos(theta_debris)
    w9 = w8*y_debris
    w10 = w6*x_debris
    w11 = w8*y_tug
    w12 = -theta_debris
    w13 = phi_1 + w12
    w14 = l_probe/2
    w15 = w14*ca.sin(w13)
    w16 = phi_2 + w12
    w17 = w14*ca.sin(w16)
    w18 = a_root*ca.cos(w4)
    w19 = w14*ca.cos(w13)
    w20 = w14*ca.cos(w16)
    w21 = w18 + w19 + w20 - w6*y_debris + w6*y_tug - w8*x_debris + w8*x_tug
    w22 = (1/(w1)**1)
    w23 = w2*w22
    w24 = R_throat + w23*(w0 + w21)
    w25 = r_tip - w1*w3*(-w10 - w11 - w15 - w17 + w24 + w5 + w7 + w9)
    w26 = -w25
    w27 = w10 + w11 + w15 + w17 - w5 - w7 - w9
    w28 = r_tip - w1*w3*(w24 + w27)
    w29 = -w28
    w30 = w23*w8
    w31 = w30 + w6
    w32 = w1*w3
    w33 = w32*x_tug_dot
    w34 = w23*w6
    w35 = w34 - w8
    w36 = w32*y_debris_dot
    w37 = w32*y_tug_dot
    w38 = w32*x_debris_dot
    w39 = w23*w5
    w40 = theta_tug_dot*w32
    w41 = w15*w23
    w42 = phi_1_dot*w32
    w43 = w17*w23
    w44 = phi_2_dot*w32
    w45 = theta_debris_dot*w32
    w46 = w31*w33 - w31*w38 - w35*w36 + w35*w37 + w40*(-w18 + w39) + w42*(-w19 - w41) + w44*(-w20 - w43) + w45*(w21 + w23*w27)
    w47 = w34 + w8
    w48 = w30 - w6
    w49 = w33*w48 - w36*w47 + w37*w47 - w38*w48 + w40*(w18 + w39) + w42*(w19 - w41) + w44*(w20 - w43) + w45*(w2*w22*w27 - w21)
    w50 = ca.if_else(ca.logic_and((d_exit >= w21), (d_throat <= w21)), 1, 0)
    out_gap = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w26,
        w29,
    ))
    out_gap_rate = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w46,
        w49,
    ))
    out_normal_force = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        ca.if_else((w25 > 0), w50*ca.fmax(0, -c_N*w26 - k_N*w46), 0),
        ca.if_else((w28 > 0), w50*ca.fmax(0, -c_N*w29 - k_N*w49), 0),
    ))
    return ca.Function("contact", [q, qd, p], [out_gap, out_gap_rate, out_normal_force], ["q", "qd", "p"], ["gap", "gap_rate", "normal_force"])
