# Generated code: do not edit by hand.
# Derivation: derivation/spatial_retraction.py
# Regenerate: casadock regenerate
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 4e57e32e682650b916f71d4f0e18a47436005a7e705d2b48da48468f52447dd8
"""
The spatial retraction model's own pieces (see derivation/spatial_retraction.py), independent of
the number of links: casadock.model.spatial_retraction assembles them, with the spatial
docking module's joints, attitudes and springs, into the articulated-body algorithm.

Each builder returns a casadi.Function with named inputs and outputs.
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
"""

import casadi as ca

CONFIGURATION = 'spatial_retraction'
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('tug.axial_inertia', 'kg m^2'), ('probe.torsional_stiffness', 'N m^2'), ('probe.polar_inertia_per_length', 'kg m'), ('debris.axial_inertia', 'kg m^2'))
INPUTS_SHA256 = '4e57e32e682650b916f71d4f0e18a47436005a7e705d2b48da48468f52447dd8'
FUNCTIONS = ('sliding_joint', 'growing_body', 'welded_debris')


def sliding_joint():
    """
    A probe joint whose origin slides along the inner frame's x: the outer frame's
    relative velocity u = (0; o' R^T e_x) [rad/s; m/s] and its componentwise rate
    [rad/s^2; m/s^2].
    """
    alpha = ca.SX.sym("alpha", 3)
    alpha_x, alpha_y, alpha_z = ca.vertsplit(alpha)
    alpha_dot = ca.SX.sym("alpha_dot", 3)
    alpha_dot_x, alpha_dot_y, alpha_dot_z = ca.vertsplit(alpha_dot)
    slide = ca.SX.sym("slide", 2)
    o_dot, o_ddot = ca.vertsplit(slide)
    w0 = ca.cos(alpha_y)
    w1 = ca.cos(alpha_z)
    w2 = ca.cos(alpha_x)
    w3 = ca.sin(alpha_z)
    w4 = ca.sin(alpha_x)
    w5 = ca.sin(alpha_y)
    w6 = -w2*w3 + w1*w4*w5
    w7 = w4*w3 + w2*w1*w5
    out_velocity = ca.SX(ca.Sparsity.triplet(6, 1, [3, 4, 5], [0, 0, 0]), ca.vertcat(
        o_dot*w0*w1,
        o_dot*w6,
        o_dot*w7,
    ))
    out_bias = ca.SX(ca.Sparsity.triplet(6, 1, [3, 4, 5], [0, 0, 0]), ca.vertcat(
        o_ddot*w0*w1 - alpha_dot_y*o_dot*w1*w5 - alpha_dot_z*o_dot*w0*w3,
        o_ddot*w6 + alpha_dot_x*o_dot*w7 - alpha_dot_z*o_dot*(w2*w1 + w4*w5*w3) + alpha_dot_y*o_dot*w0*w1*w4,
        o_ddot*w7 + alpha_dot_z*o_dot*(w1*w4 - w2*w5*w3) - alpha_dot_x*o_dot*w6 + alpha_dot_y*o_dot*w2*w0*w1,
    ))
    return ca.Function("sliding_joint", [alpha, alpha_dot, slide], [out_velocity, out_bias], ["alpha", "alpha_dot", "slide"], ["velocity", "bias"])


def growing_body():
    """
    A body whose mass, centre (c, 0, 0) and inertia diag(J_p, J, J) change: its
    spatial inertia about the frame's origin, momentum h = dT/dv [kg m^2/s; kg m/s],
    Euler-Poincare bias v x* h + dh/dt at fixed v [N m; N] and kinetic energy [J].
    """
    v = ca.SX.sym("v", 6)
    omega_x, omega_y, omega_z, v_x, v_y, v_z = ca.vertsplit(v)
    values = ca.SX.sym("values", 4)
    m, c, J, J_p = ca.vertsplit(values)
    rates = ca.SX.sym("rates", 4)
    m_dot, c_dot, J_dot, J_p_dot = ca.vertsplit(rates)
    c_ddot = ca.SX.sym("c_ddot", 1)
    c_ddot = c_ddot[0]
    w0 = c**2
    w1 = J + m*w0
    w2 = -c*m
    w3 = c*m
    w4 = omega_y**2
    w5 = omega_z**2
    out_inertia = ca.SX(ca.Sparsity.triplet(6, 6, [0, 1, 5, 2, 4, 3, 2, 4, 1, 5], [0, 1, 1, 2, 2, 3, 4, 4, 5, 5]), ca.vertcat(
        J_p,
        w1,
        w2,
        w1,
        w3,
        m,
        w3,
        m,
        w2,
        m,
    ))
    out_momentum = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        J_p*omega_x,
        J*omega_y + m*omega_y*w0 - c*m*v_z,
        J*omega_z + c*m*v_y + m*omega_z*w0,
        c_dot*m + m*v_x,
        m*v_y + c*m*omega_z,
        m*v_z - c*m*omega_y,
    ))
    out_bias = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        J_p_dot*omega_x,
        J_dot*omega_y + J_p*omega_x*omega_z + m_dot*omega_y*w0 - J*omega_x*omega_z - c*m_dot*v_z + c*m*omega_y*v_x - c*m*omega_x*v_y - m*omega_x*omega_z*w0 + 2*c*c_dot*m*omega_y,
        J_dot*omega_z + J*omega_x*omega_y + c*m_dot*v_y + m_dot*omega_z*w0 - J_p*omega_x*omega_y + c*m*omega_z*v_x + m*omega_x*omega_y*w0 - c*m*omega_x*v_z + 2*c*c_dot*m*omega_z,
        c_ddot*m + c_dot*m_dot + m_dot*v_x + m*omega_y*v_z - c*m*w4 - c*m*w5 - m*omega_z*v_y,
        m_dot*v_y + c*m_dot*omega_z + m*omega_z*v_x - m*omega_x*v_z + 2*c_dot*m*omega_z + c*m*omega_x*omega_y,
        m_dot*v_z + m*omega_x*v_y - c*m_dot*omega_y - m*omega_y*v_x - 2*c_dot*m*omega_y + c*m*omega_x*omega_z,
    ))
    out_kinetic = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1/2)*J*w4 + (1/2)*J*w5 + (1/2)*J_p*(omega_x**2) + (1/2)*m*(c_dot**2) + (1/2)*m*(v_x**2) + (1/2)*m*(v_y**2) + (1/2)*m*(v_z**2) + c_dot*m*v_x + (1/2)*m*w0*w4 + (1/2)*m*w0*w5 + c*m*omega_z*v_y - c*m*omega_y*v_z,
    ))
    return ca.Function("growing_body", [v, values, rates, c_ddot], [out_inertia, out_momentum, out_bias, out_kinetic], ["v", "values", "rates", "c_ddot"], ["inertia", "momentum", "bias", "kinetic"])


def welded_debris():
    """
    The debris welded on link n: (mass [kg], centre on the link's x [m],
    transverse and axial inertia [kg m^2]) and slopes d/dh at the link's length h.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
    """
    h = ca.SX.sym("h", 1)
    h = h[0]
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    out_values = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        m_debris,
        d_throat + h,
        J_debris,
        J_debris_axial,
    ))
    out_slopes = ca.SX(ca.Sparsity.triplet(4, 1, [1], [0]), ca.vertcat(
        1,
    ))
    return ca.Function("welded_debris", [h, p], [out_values, out_slopes], ["h", "p"], ["values", "slopes"])
