# Generated code: do not edit by hand.
# Derivation: derivation/chain.py
# Regenerate: casadock regenerate --links 2 --configuration retraction
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: ac107cda8ab69554e8c4237cb906957399edfd1d7ced7946e1e5f98fc3bb688b
"""
Tug + 2-link probe + debris, retraction configuration (see derivation/chain.py).

Each builder returns a casadi.Function with named inputs and outputs.
q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad])
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONFIGURATION = 'retraction'
LINKS = 2
COORDINATES = (('x_tug', 'm'), ('y_tug', 'm'), ('theta_tug', 'rad'), ('phi_1', 'rad'), ('phi_2', 'rad'))
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = 'ac107cda8ab69554e8c4237cb906957399edfd1d7ced7946e1e5f98fc3bb688b'
FUNCTIONS = ('mass_matrix', 'forces', 'energy', 'momentum', 'mass_properties', 'tip', 'joint_moments', 'mid_point')


def mass_matrix():
    """
    Mass matrix M(q, p) of M q'' = F [kg, kg m, kg m^2].

    q = (x_tug [m], y_tug [m], theta_tug [rad], phi_1 [rad], phi_2 [rad])
    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = ca.sin(theta_tug)
    w3 = a_root*m_debris
    w4 = a_root*w0
    w5 = -w2*w3 - w2*w4
    w6 = ca.sin(phi_1)
    w7 = l_probe/2
    w8 = m_debris*w7
    w9 = (l_probe)**2
    w10 = mu*w9
    w11 = 3*w10/8
    w12 = -w11*w6 - w6*w8
    w13 = ca.sin(phi_2)
    w14 = w10/8
    w15 = m_debris*(-d_throat*w13 - w13*w7) - w13*w14
    w16 = ca.cos(theta_tug)
    w17 = w16*w3 + w16*w4
    w18 = ca.cos(phi_1)
    w19 = w11*w18 + w18*w8
    w20 = ca.cos(phi_2)
    w21 = m_debris*(d_throat*w20 + w20*w7) + w14*w20
    w22 = (a_root)**2
    w23 = -theta_tug
    w24 = ca.cos(phi_1 + w23)
    w25 = a_root*w11*w24 + w24*w3*w7
    w26 = a_root*ca.cos(phi_2 + w23)
    w27 = m_debris*(d_throat*w26 + w26*w7) + w14*w26
    w28 = w9/4
    w29 = (l_probe)**3*mu
    w30 = ca.cos(phi_1 - phi_2)
    w31 = d_throat*l_probe
    w32 = m_debris*(w28*w30 + w30*w31/2) + w29*w30/16
    out_M = ca.SX(ca.Sparsity.triplet(5, 5, [0, 2, 3, 4, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4, 0, 1, 2, 3, 4], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4]), ca.vertcat(
        w1,
        w5,
        w12,
        w15,
        w1,
        w17,
        w19,
        w21,
        w5,
        w17,
        J_tug + m_debris*w22 + w0*w22,
        w25,
        w27,
        w12,
        w19,
        w25,
        m_debris*w28 + w29/6,
        w32,
        w15,
        w21,
        w27,
        w32,
        J_debris + m_debris*((d_throat)**2 + w28 + w31) + w29/24,
    ))
    return ca.Function("mass_matrix", [q, p], [out_M], ["q", "p"], ["M"])


def forces():
    """
    Generalised forces F(q, qd, p) of M q'' = F: joint springs and
    dampers, nozzle contact, minus the velocity-product inertia terms [N, N m].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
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
    w8 = ca.cos(phi_2)
    w9 = w7*w8
    w10 = w1 + w3*w5
    w11 = d_throat*w7
    w12 = w0*ca.sin(theta_tug)
    w13 = w2*ca.sin(phi_1)
    w14 = ca.sin(phi_2)
    w15 = w14*w7
    w16 = w12 + w13*w5
    w17 = 2*phi_1_dot
    w18 = -2*theta_tug_dot + w17
    w19 = (1/(l_probe)**1)
    w20 = D_bend*w19
    w21 = 2*phi_1
    w22 = -2*theta_tug + w21
    w23 = EJ*w19
    w24 = (l_probe)**2
    w25 = -theta_tug
    w26 = ca.sin(phi_1 + w25)
    w27 = w26*w5
    w28 = a_root*w2*w27
    w29 = ca.sin(phi_2 + w25)
    w30 = a_root*w29
    w31 = w30*w7
    w32 = -2*phi_2_dot + w17
    w33 = -2*phi_2 + w21
    w34 = w0*w27
    w35 = ca.sin(phi_1 - phi_2)
    w36 = w24*w35
    w37 = w36*w7
    w38 = w35*w5
    w39 = w0*w29
    w40 = w2*w36
    out_F = ca.SX(ca.Sparsity.triplet(5, 1, [0, 1, 2, 3, 4], [0, 0, 0, 0, 0]), ca.vertcat(
        -m_debris*(-w10 - w11*w8 - w5*w9) - w6*(-w1 - w3*w4) - w6*(-w10 - w4*w9),
        -m_debris*(-w11*w14 - w15*w5 - w16) - w6*(-w12 - w13*w4) - w6*(-w15*w4 - w16),
        a_root*mu*w2*w24*w26/8 - m_debris*(-w11*w30 - w28 - w31*w5) + w18*w20 + w22*w23 - w6*(-w28 - w31*w4),
        -m_debris*(w11*w38 + w34 + w37/4) - mu*w0*w24*w26/8 - w18*w20 - w20*w32 - w22*w23 - w23*w33 - w6*(w34 + w37/8),
        -m_debris*(-d_throat*w2*w38 + d_throat*w39 + w39*w5 - w40/4) + w20*w32 + w23*w33 - w6*(w39*w4 - w40/8),
    ))
    return ca.Function("forces", [q, qd, p], [out_F], ["q", "qd", "p"], ["F"])


def energy():
    """
    Kinetic, elastic (joint springs) and contact penalty energy [J].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = (phi_2_dot)**2
    w1 = (theta_tug_dot)**2
    w2 = (phi_1_dot)**2
    w3 = (l_probe)**3*mu/192
    w4 = (x_tug_dot)**2 + (y_tug_dot)**2
    w5 = (l_probe)**2
    w6 = w5/16
    w7 = l_probe*y_tug_dot
    w8 = phi_1_dot*w7*ca.cos(phi_1)
    w9 = l_probe*x_tug_dot
    w10 = phi_1_dot*w9*ca.sin(phi_1)
    w11 = phi_1_dot/2
    w12 = -theta_tug
    w13 = phi_1 + w12
    w14 = a_root*theta_tug_dot
    w15 = l_probe*w14
    w16 = w15*ca.cos(w13)
    w17 = 2*x_tug_dot
    w18 = 2*y_tug_dot
    w19 = (a_root)**2*w1 - w14*w17*ca.sin(theta_tug) + w14*w18*ca.cos(theta_tug) + w4
    w20 = l_probe*mu/4
    w21 = phi_2_dot*ca.cos(phi_2)
    w22 = w21*w7
    w23 = phi_2_dot*ca.sin(phi_2)
    w24 = w23*w9
    w25 = w5/4
    w26 = phi_1 - phi_2
    w27 = phi_2_dot*ca.cos(w26)
    w28 = phi_1_dot*w27
    w29 = phi_2_dot*ca.cos(phi_2 + w12)
    w30 = w15*w29
    w31 = phi_1_dot*w16 - w10 + w19 + w2*w25 + w8
    w32 = d_throat*l_probe
    w33 = EJ/l_probe
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*w0/2 + J_tug*w1/2 + m_debris*((d_throat)**2*w0 + 2*d_throat*w14*w29 - d_throat*w17*w23 + d_throat*w18*w21 + w0*w25 + w0*w32 + w11*w27*w5 + w22 - w24 + w28*w32 + w30 + w31)/2 + m_tug*w4/2 + w0*w3 + w2*w3 + w20*(-w10/2 + w11*w16 + w19 + w2*w6 + w8/2) + w20*(w0*w6 + w22/2 - w24/2 + w25*w28 + w30/2 + w31),
    ))
    out_elastic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (w13)**2*w33 + (w26)**2*w33,
    ))
    out_contact = ca.SX(1, 1)
    return ca.Function("energy", [q, qd, p], [out_kinetic, out_elastic, out_contact], ["q", "qd", "p"], ["kinetic", "elastic", "contact"])


def momentum():
    """
    Linear momentum (px, py) [kg m/s] and angular momentum about
    the origin [kg m^2/s] of the whole system.
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = a_root*ca.sin(theta_tug)
    w1 = m_debris*theta_tug_dot
    w2 = ca.sin(phi_2)
    w3 = d_throat*phi_2_dot
    w4 = m_debris*w3
    w5 = l_probe/2
    w6 = m_debris*w5
    w7 = ca.sin(phi_1)
    w8 = phi_1_dot*w7
    w9 = phi_2_dot*w6
    w10 = l_probe*mu
    w11 = theta_tug_dot*w0
    w12 = (l_probe)**2
    w13 = phi_1_dot*w12
    w14 = 3*mu*w13/8
    w15 = phi_2_dot*w12
    w16 = mu*w15/8
    w17 = a_root*ca.cos(theta_tug)
    w18 = ca.cos(phi_2)
    w19 = ca.cos(phi_1)
    w20 = phi_1_dot*w19
    w21 = theta_tug_dot*w17
    w22 = (l_probe)**3*mu/96
    w23 = x_tug*y_tug_dot - x_tug_dot*y_tug
    w24 = w12/16
    w25 = w7*x_tug_dot
    w26 = l_probe/4
    w27 = w19*y_tug_dot
    w28 = -theta_tug
    w29 = a_root*ca.cos(phi_1 + w28)
    w30 = theta_tug_dot*w29
    w31 = w20*x_tug
    w32 = w8*y_tug
    w33 = (a_root)**2*theta_tug_dot - w0*x_tug_dot + w11*y_tug + w17*y_tug_dot + w21*x_tug + w23
    w34 = w10/2
    w35 = w2*x_tug_dot
    w36 = w18*y_tug_dot
    w37 = ca.cos(phi_1 - phi_2)
    w38 = w37/8
    w39 = a_root*ca.cos(phi_2 + w28)
    w40 = phi_2_dot*w26
    w41 = theta_tug_dot*w39
    w42 = w18*x_tug
    w43 = w2*y_tug
    w44 = w12/4
    w45 = phi_1_dot*w44
    w46 = phi_1_dot*w5
    w47 = -w25*w5 + w27*w5 + w29*w46 + w30*w5 + w31*w5 + w32*w5 + w33 + w45
    w48 = phi_2_dot*w44
    w49 = l_probe*w3
    w50 = phi_2_dot*w5
    out_linear = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        l_probe*mu*x_tug_dot + m_debris*x_tug_dot + m_tug*x_tug_dot - w0*w1 - w10*w11 - w14*w7 - w16*w2 - w2*w4 - w2*w9 - w6*w8,
        m_debris*y_tug_dot + m_tug*y_tug_dot + w1*w17 + w10*w21 + w10*y_tug_dot + w14*w19 + w16*w18 + w18*w4 + w18*w9 + w20*w6,
    ))
    out_angular = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris*phi_2_dot + J_tug*theta_tug_dot + m_debris*((d_throat)**2*phi_2_dot - d_throat*w35 + d_throat*w36 + d_throat*w37*w46 + d_throat*w41 + w3*w39 + w3*w42 + w3*w43 - w35*w5 + w36*w5 + w37*w45 + w37*w48 + w37*w49/2 + w39*w50 + w41*w5 + w42*w50 + w43*w50 + w47 + w48 + w49) + m_tug*w23 + phi_1_dot*w22 + phi_2_dot*w22 + w34*(phi_1_dot*w24 + phi_1_dot*w26*w29 - w25*w26 + w26*w27 + w26*w30 + w26*w31 + w26*w32 + w33) + w34*(phi_2_dot*w24 + w13*w38 + w15*w38 - w26*w35 + w26*w36 + w26*w41 + w39*w40 + w40*w42 + w40*w43 + w47),
    ))
    return ca.Function("momentum", [q, qd, p], [out_linear, out_angular], ["q", "qd", "p"], ["linear", "angular"])


def mass_properties():
    """
    Total mass [kg], centre of mass (x, y) [m] and polar moment
    of inertia about the origin [kg m^2].
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = l_probe*mu
    w1 = m_debris + m_tug + w0
    w2 = (1/(w1)**1)
    w3 = ca.cos(theta_tug)
    w4 = a_root*m_debris
    w5 = ca.cos(phi_2)
    w6 = d_throat*m_debris
    w7 = ca.cos(phi_1)
    w8 = l_probe*m_debris/2
    w9 = a_root*w0
    w10 = (l_probe)**2
    w11 = mu*w10
    w12 = 3*w11/8
    w13 = w11/8
    w14 = ca.sin(theta_tug)
    w15 = ca.sin(phi_2)
    w16 = ca.sin(phi_1)
    w17 = (x_tug)**2 + (y_tug)**2
    w18 = -theta_tug
    w19 = a_root*l_probe
    w20 = w19*ca.cos(phi_1 + w18)
    w21 = l_probe*x_tug
    w22 = w21*w7
    w23 = l_probe*y_tug
    w24 = w16*w23
    w25 = 2*a_root
    w26 = (a_root)**2 + w14*w25*y_tug + w17 + w25*w3*x_tug
    w27 = w0/2
    w28 = ca.cos(phi_1 - phi_2)
    w29 = ca.cos(phi_2 + w18)
    w30 = w19*w29
    w31 = w21*w5
    w32 = w15*w23
    w33 = w20 + w22 + w24 + w26
    w34 = w10/2
    w35 = d_throat*l_probe
    w36 = 2*d_throat
    out_mass = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w1,
    ))
    out_centre = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        w2*(m_debris*x_tug + m_tug*x_tug + w0*x_tug + w12*w7 + w13*w5 + w3*w4 + w3*w9 + w5*w6 + w5*w8 + w7*w8),
        w2*(m_debris*y_tug + m_tug*y_tug + w0*y_tug + w12*w16 + w13*w15 + w14*w4 + w14*w9 + w15*w6 + w15*w8 + w16*w8),
    ))
    out_polar_inertia = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        J_debris + J_tug + (l_probe)**3*mu/48 + m_debris*((d_throat)**2 + d_throat*w25*w29 + w15*w36*y_tug + w28*w34 + w28*w35 + w30 + w31 + w32 + w33 + w34 + w35 + w36*w5*x_tug) + m_tug*w17 + w27*(w10/16 + w20/2 + w22/2 + w24/2 + w26) + w27*(w10*w28/4 + 5*w10/16 + w30/2 + w31/2 + w32/2 + w33),
    ))
    return ca.Function("mass_properties", [q, p], [out_mass, out_centre, out_polar_inertia], ["q", "p"], ["mass", "centre", "polar_inertia"])


def tip():
    """
    Probe tip in the debris frame: axial s and lateral zeta [m] and their
    rates [m/s] (velocity relative to the debris).
    """
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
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
    q = ca.SX.sym("q", 5)
    x_tug, y_tug, theta_tug, phi_1, phi_2 = ca.vertsplit(q)
    qd = ca.SX.sym("qd", 5)
    x_tug_dot, y_tug_dot, theta_tug_dot, phi_1_dot, phi_2_dot = ca.vertsplit(qd)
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
