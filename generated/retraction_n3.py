# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 3 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: b1783977d606095f0042a6f39588fd707386f86c9bbd788d6d3308c972ec2c62
"""
Tug + 3-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 3
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'), ('phi_3', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'b1783977d606095f0042a6f39588fd707386f86c9bbd788d6d3308c972ec2c62'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad], phi_3 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = ca.sin(theta_tug)
    w3 = a_root*m_debris
    w4 = a_root*w0
    w5 = -w2*w3 - w2*w4
    w6 = ca.sin(phi_1)
    w7 = l_probe/3
    w8 = m_debris*w7
    w9 = (l_probe)**2
    w10 = mu*w9
    w11 = 5*w10/18
    w12 = -w11*w6 - w6*w8
    w13 = ca.sin(phi_2)
    w14 = w10/6
    w15 = -w13*w14 - w13*w8
    w16 = ca.sin(phi_3)
    w17 = w10/18
    w18 = m_debris*(-d_throat*w16 - w16*w7) - w16*w17
    w19 = ca.cos(theta_tug)
    w20 = w19*w3 + w19*w4
    w21 = ca.cos(phi_1)
    w22 = w11*w21 + w21*w8
    w23 = ca.cos(phi_2)
    w24 = w14*w23 + w23*w8
    w25 = ca.cos(phi_3)
    w26 = m_debris*(d_throat*w25 + w25*w7) + w17*w25
    w27 = (a_root)**2
    w28 = -theta_tug
    w29 = ca.cos(phi_1 + w28)
    w30 = w3*w7
    w31 = a_root*w11*w29 + w29*w30
    w32 = ca.cos(phi_2 + w28)
    w33 = a_root*w14*w32 + w30*w32
    w34 = a_root*ca.cos(phi_3 + w28)
    w35 = m_debris*(d_throat*w34 + w34*w7) + w17*w34
    w36 = w9/9
    w37 = m_debris*w36
    w38 = (l_probe)**3*mu
    w39 = ca.cos(phi_1 - phi_2)
    w40 = w37*w39 + w38*w39/18
    w41 = -phi_3
    w42 = ca.cos(phi_1 + w41)
    w43 = w38/54
    w44 = d_throat*w7
    w45 = m_debris*(w36*w42 + w42*w44) + w42*w43
    w46 = ca.cos(phi_2 + w41)
    w47 = m_debris*(w36*w46 + w44*w46) + w43*w46
    out_M = ca.SX(ca.Sparsity.triplet(6, 6, [0, 2, 3, 4, 5, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5, 0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5, 5]), ca.vertcat(
        w1,
        w5,
        w12,
        w15,
        w18,
        w1,
        w20,
        w22,
        w24,
        w26,
        w5,
        w20,
        J_tug + m_debris*w27 + w0*w27,
        w31,
        w33,
        w35,
        w12,
        w22,
        w31,
        w37 + 7*w38/81,
        w40,
        w45,
        w15,
        w24,
        w33,
        w40,
        w37 + 4*w38/81,
        w47,
        w18,
        w26,
        w35,
        w45,
        w47,
        J_debris + m_debris*((d_throat)**2 + 2*d_throat*l_probe/3 + w36) + w38/81,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (theta_tug_dot)**2
    w1 = a_root*w0
    w2 = w1*ca.cos(theta_tug)
    w3 = (phi_1_dot)**2
    w4 = w3*ca.cos(phi_1)
    w5 = l_probe/6
    w6 = l_probe/3
    w7 = mu*w6
    w8 = (phi_2_dot)**2
    w9 = w8*ca.cos(phi_2)
    w10 = w2 + w4*w6
    w11 = (phi_3_dot)**2
    w12 = ca.cos(phi_3)
    w13 = w11*w12
    w14 = w10 + w6*w9
    w15 = d_throat*w11
    w16 = w1*ca.sin(theta_tug)
    w17 = w3*ca.sin(phi_1)
    w18 = w8*ca.sin(phi_2)
    w19 = w16 + w17*w6
    w20 = ca.sin(phi_3)
    w21 = w11*w20
    w22 = w18*w6 + w19
    w23 = 2*phi_1_dot
    w24 = -2*theta_tug_dot + w23
    w25 = 3/(2*l_probe)
    w26 = D_bend*w25
    w27 = 2*phi_1
    w28 = -2*theta_tug + w27
    w29 = EJ*w25
    w30 = (l_probe)**2
    w31 = -theta_tug
    w32 = ca.sin(phi_1 + w31)
    w33 = a_root*w6
    w34 = w3*w32*w33
    w35 = ca.sin(phi_2 + w31)
    w36 = w35*w8
    w37 = ca.sin(phi_3 + w31)
    w38 = a_root*w37
    w39 = w11*w38
    w40 = w33*w36 + w34
    w41 = 2*phi_2_dot
    w42 = w23 - w41
    w43 = 2*phi_2
    w44 = w27 - w43
    w45 = w30/18
    w46 = w1*w6
    w47 = w32*w46
    w48 = ca.sin(phi_1 - phi_2)
    w49 = w48*w8
    w50 = -phi_3
    w51 = ca.sin(phi_1 + w50)
    w52 = w11*w51
    w53 = w30/9
    w54 = w47 + w49*w53
    w55 = w15*w6
    w56 = -2*phi_3_dot + w41
    w57 = -2*phi_3 + w43
    w58 = w3*w48
    w59 = ca.sin(phi_2 + w50)
    w60 = w11*w59
    w61 = w35*w46 - w53*w58
    w62 = w3*w51
    w63 = w59*w8
    w64 = d_throat*w6
    out_F = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        -m_debris*(-w12*w15 - w13*w6 - w14) - w7*(-w10 - w5*w9) - w7*(-w2 - w4*w5) - w7*(-w13*w5 - w14),
        -m_debris*(-w15*w20 - w21*w6 - w22) - w7*(-w16 - w17*w5) - w7*(-w18*w5 - w19) - w7*(-w21*w5 - w22),
        a_root*mu*w3*w30*w32/18 - m_debris*(-w15*w38 - w39*w6 - w40) + w24*w26 + w28*w29 - w7*(-w39*w5 - w40) - w7*(-a_root*w36*w5 - w34),
        -m_debris*(w51*w55 + w52*w53 + w54) - mu*w1*w32*w45 - w24*w26 - w26*w42 - w28*w29 - w29*w44 - w7*(w45*w49 + w47) - w7*(w45*w52 + w54),
        -m_debris*(w53*w60 + w55*w59 + w61) + w26*w42 - w26*w56 + w29*w44 - w29*w57 - w7*(w45*w60 + w61) - w7*(w1*w35*w5 - w45*w58),
        -m_debris*(a_root*d_throat*w0*w37 + a_root*l_probe*w0*w37/3 - w53*w62 - w53*w63 - w62*w64 - w63*w64) + w26*w56 + w29*w57 - w7*(a_root*l_probe*w0*w37/6 - w45*w62 - w45*w63),
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (phi_3_dot)**2
    w1 = (theta_tug_dot)**2
    w2 = (phi_1_dot)**2
    w3 = (l_probe)**3*mu/648
    w4 = (phi_2_dot)**2
    w5 = (x_tug_dot)**2 + (y_tug_dot)**2
    w6 = (l_probe)**2
    w7 = w6/36
    w8 = phi_1_dot*ca.sin(phi_1)
    w9 = l_probe/3
    w10 = w9*x_tug_dot
    w11 = phi_1_dot*ca.cos(phi_1)
    w12 = w9*y_tug_dot
    w13 = -theta_tug
    w14 = phi_1 + w13
    w15 = phi_1_dot*ca.cos(w14)
    w16 = a_root*theta_tug_dot
    w17 = w16*w9
    w18 = 2*x_tug_dot
    w19 = 2*y_tug_dot
    w20 = (a_root)**2*w1 - w16*w18*ca.sin(theta_tug) + w16*w19*ca.cos(theta_tug) + w5
    w21 = l_probe*mu/6
    w22 = phi_2_dot*ca.sin(phi_2)
    w23 = phi_2_dot*ca.cos(phi_2)
    w24 = phi_1 - phi_2
    w25 = phi_2_dot*ca.cos(w24)
    w26 = w6/9
    w27 = phi_1_dot*w26
    w28 = phi_2_dot*ca.cos(phi_2 + w13)
    w29 = 2*l_probe/3
    w30 = w29*x_tug_dot
    w31 = w29*y_tug_dot
    w32 = w16*w29
    w33 = w11*w31 + w15*w32 + w2*w26 + w20 - w30*w8
    w34 = ca.sin(phi_3)
    w35 = phi_3_dot*w34
    w36 = ca.cos(phi_3)
    w37 = phi_3_dot*w36
    w38 = -phi_3
    w39 = phi_3_dot*ca.cos(phi_1 + w38)
    w40 = phi_2 + w38
    w41 = phi_2_dot*phi_3_dot*ca.cos(w40)
    w42 = w16*ca.cos(phi_3 + w13)
    w43 = phi_3_dot*w42
    w44 = 2*phi_1_dot*w6/9
    w45 = -w22*w30 + w23*w31 + w25*w44 + w26*w4 + w28*w32 + w33
    w46 = d_throat*w29
    w47 = d_throat*phi_3_dot
    w48 = 3*EJ/(2*l_probe)
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*w0/2 + J_tug*w1/2 + m_debris*((d_throat)**2*w0 + phi_1_dot*w39*w46 + w0*w26 + w0*w46 - w18*w34*w47 + w19*w36*w47 + w29*w43 - w30*w35 + w31*w37 + w39*w44 + w41*w46 + 2*w41*w6/9 + 2*w42*w47 + w45)/2 + m_tug*w5/2 + w0*w3 + w2*w3 + w21*(-w10*w8 + w11*w12 + w15*w17 + w2*w7 + w20) + w21*(-w10*w22 + w12*w23 + w17*w28 + w25*w27 + w33 + w4*w7) + w21*(w0*w7 - w10*w35 + w12*w37 + w26*w41 + w27*w39 + w43*w9 + w45) + w3*w4,
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w14)**2*w48 + (w24)**2*w48 + (w40)**2*w48,
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.sin(theta_tug)
    w1 = m_debris*theta_tug_dot
    w2 = ca.sin(phi_3)
    w3 = d_throat*w2
    w4 = m_debris*phi_3_dot
    w5 = l_probe/3
    w6 = m_debris*w5
    w7 = ca.sin(phi_1)
    w8 = phi_1_dot*w7
    w9 = ca.sin(phi_2)
    w10 = phi_2_dot*w9
    w11 = w4*w5
    w12 = l_probe*mu
    w13 = theta_tug_dot*w0
    w14 = (l_probe)**2
    w15 = mu*phi_1_dot
    w16 = 5*w14*w15/18
    w17 = mu*w14/6
    w18 = w14/18
    w19 = mu*phi_3_dot*w18
    w20 = a_root*ca.cos(theta_tug)
    w21 = ca.cos(phi_3)
    w22 = d_throat*w21
    w23 = ca.cos(phi_1)
    w24 = phi_1_dot*w23
    w25 = ca.cos(phi_2)
    w26 = phi_2_dot*w25
    w27 = theta_tug_dot*w20
    w28 = (l_probe)**3/324
    w29 = mu*w28
    w30 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w31 = w14/36
    w32 = l_probe/6
    w33 = w32*x_tug_dot
    w34 = w32*y_tug_dot
    w35 = -theta_tug
    w36 = ca.cos(phi_1 + w35)
    w37 = a_root*w32
    w38 = w36*w37
    w39 = w32*x_tug
    w40 = w32*y_tug
    w41 = (a_root)**2*theta_tug_dot - w0*x_tug_dot + w13*y_tug + w20*y_tug_dot + w27*x_tug + w30
    w42 = w12/3
    w43 = ca.cos(phi_1 - phi_2)
    w44 = w18*w43
    w45 = ca.cos(phi_2 + w35)
    w46 = w37*w45
    w47 = w14/9
    w48 = phi_1_dot*w47
    w49 = w5*x_tug_dot
    w50 = w5*y_tug_dot
    w51 = a_root*w5
    w52 = w36*w51
    w53 = w5*x_tug
    w54 = w5*y_tug
    w55 = phi_1_dot*w52 + theta_tug_dot*w52 + w23*w50 + w24*w53 + w41 + w48 - w49*w7 + w54*w8
    w56 = -phi_3
    w57 = ca.cos(phi_1 + w56)
    w58 = w18*w57
    w59 = ca.cos(phi_2 + w56)
    w60 = w18*w59
    w61 = a_root*ca.cos(phi_3 + w35)
    w62 = phi_3_dot*w61
    w63 = theta_tug_dot*w61
    w64 = phi_3_dot*x_tug
    w65 = w21*w64
    w66 = phi_3_dot*y_tug
    w67 = w2*w66
    w68 = phi_2_dot*w47
    w69 = w45*w51
    w70 = phi_2_dot*w69 + theta_tug_dot*w69 + w10*w54 + w25*w50 + w26*w53 + w43*w48 + w43*w68 - w49*w9 + w55 + w68
    w71 = phi_3_dot*w47
    w72 = d_throat*phi_3_dot
    w73 = d_throat*w5
    w74 = w5*w72
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w10*w17 - w10*w6 - w11*w2 - w12*w13 - w16*w7 - w19*w2 - w3*w4 - w6*w8,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w1*w20 + w11*w21 + w12*w27 + w12*y_tug_dot + w16*w23 + w17*w26 + w19*w21 + w22*w4 + w24*w6 + w26*w6,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_3_dot + J_tug*theta_tug_dot + m_debris*((d_throat)**2*phi_3_dot + d_throat*w63 + 2*l_probe*w72/3 + phi_1_dot*w57*w73 + phi_2_dot*w59*w73 - w2*w49 + w21*w50 + w22*w64 + w22*y_tug_dot + w3*w66 - w3*x_tug_dot + w48*w57 + w5*w62 + w5*w63 + w5*w65 + w5*w67 + w57*w71 + w57*w74 + w59*w68 + w59*w71 + w59*w74 + w61*w72 + w70 + w71) + m_tug*w30 + phi_2_dot*w29 + phi_3_dot*w29 + w15*w28 + w42*(phi_1_dot*w31 + phi_1_dot*w38 + theta_tug_dot*w38 + w23*w34 + w24*w39 - w33*w7 + w40*w8 + w41) + w42*(phi_1_dot*w44 + phi_2_dot*w31 + phi_2_dot*w44 + phi_2_dot*w46 + theta_tug_dot*w46 + w10*w40 + w25*w34 + w26*w39 - w33*w9 + w55) + w42*(phi_1_dot*w58 + phi_2_dot*w60 + phi_3_dot*w31 + phi_3_dot*w58 + phi_3_dot*w60 - w2*w33 + w21*w34 + w32*w62 + w32*w63 + w32*w65 + w32*w67 + w70),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*m_debris
    w5 = ca.cos(phi_3)
    w6 = d_throat*m_debris
    w7 = ca.cos(phi_1)
    w8 = l_probe/3
    w9 = m_debris*w8
    w10 = ca.cos(phi_2)
    w11 = a_root*w0
    w12 = (l_probe)**2
    w13 = mu*w12
    w14 = 5*w13/18
    w15 = w13/6
    w16 = w13/18
    w17 = ca.sin(theta_tug)
    w18 = ca.sin(phi_3)
    w19 = ca.sin(phi_1)
    w20 = ca.sin(phi_2)
    w21 = (x_tug)**2 + (y_tug)**2
    w22 = -theta_tug
    w23 = ca.cos(phi_1 + w22)
    w24 = a_root*w8
    w25 = w8*x_tug
    w26 = w8*y_tug
    w27 = 2*a_root
    w28 = (a_root)**2 + w17*w27*y_tug + w21 + w27*w3*x_tug
    w29 = w0/3
    w30 = ca.cos(phi_1 - phi_2)
    w31 = w12/9
    w32 = ca.cos(phi_2 + w22)
    w33 = 2*l_probe/3
    w34 = a_root*w33
    w35 = w33*x_tug
    w36 = w33*y_tug
    w37 = w19*w36 + w23*w34 + w28 + w35*w7
    w38 = -phi_3
    w39 = ca.cos(phi_1 + w38)
    w40 = ca.cos(phi_2 + w38)
    w41 = ca.cos(phi_3 + w22)
    w42 = w5*x_tug
    w43 = w18*y_tug
    w44 = 2*w12/9
    w45 = w10*w35 + w20*w36 + w30*w44 + w32*w34 + w37
    w46 = d_throat*w33
    w47 = 2*d_throat
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + w0*x_tug + w10*w15 + w10*w9 + w11*w3 + w14*w7 + w16*w5 + w3*w4 + w5*w6 + w5*w9 + w7*w9),
        w2*(m_debris*y_tug + m_tug*y_tug + w0*y_tug + w11*w17 + w14*w19 + w15*w20 + w16*w18 + w17*w4 + w18*w6 + w18*w9 + w19*w9 + w20*w9),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/108 + m_debris*((d_throat)**2 + d_throat*w27*w41 + w12/3 + w33*w42 + w33*w43 + w34*w41 + w39*w44 + w39*w46 + w40*w44 + w40*w46 + w42*w47 + w43*w47 + w45 + w46) + m_tug*w21 + w29*(w12/36 + w19*w26 + w23*w24 + w25*w7 + w28) + w29*(w10*w25 + 5*w12/36 + w20*w26 + w24*w32 + w30*w31 + w37) + w29*(w12/4 + w24*w41 + w31*w39 + w31*w40 + w42*w8 + w43*w8 + w45),
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 3/l_probe
    w1 = D_bend*w0
    w2 = EJ*w0
    out_moments = ca.SX(ca.Sparsity.triplet(3, 1, [0, 1, 2], [0, 0, 0]), ca.vertcat(
        -w1*(phi_1_dot - theta_tug_dot) - w2*(phi_1 - theta_tug),
        -w1*(-phi_1_dot + phi_2_dot) - w2*(-phi_1 + phi_2),
        -w1*(-phi_2_dot + phi_3_dot) - w2*(-phi_2 + phi_3),
    ))
    return ca.Function("joint_moments", [q, qd, p], [out_moments], ["q", "qd", "p"], ["moments"])


def mid_point():
    """
    Position [m] and velocity [m/s] of the probe's middle.
    """
    q = ca.SX.sym("q", 6)
    x_tug, y_tug, theta_tug, phi_1, phi_2, phi_3 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 6)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot, phi_3_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.cos(theta_tug)
    w1 = l_probe/3
    w2 = w1*ca.cos(phi_1)
    w3 = l_probe/6
    w4 = w3*ca.cos(phi_2)
    w5 = a_root*ca.sin(theta_tug)
    w6 = w1*ca.sin(phi_1)
    w7 = w3*ca.sin(phi_2)
    out_position = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w0 + w2 + w4 + x_tug,
        w5 + w6 + w7 + y_tug,
    ))
    out_velocity = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        -phi_1_dot*w6 - phi_2_dot*w7 - theta_tug_dot*w5 + x_tug_dot,
        phi_1_dot*w2 + phi_2_dot*w4 + theta_tug_dot*w0 + y_tug_dot,
    ))
    return ca.Function("mid_point", [q, qd, p], [out_position, out_velocity], ["q", "qd", "p"], ["position", "velocity"])
