# Generated code: do not edit by hand.
# Derivation: derivation/torsion.py
# Regenerate: casadock regenerate
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 2592507b76f47577ce180fbbfc2fe73a17bef7a66a4b31a53f62f1add68acd7c
"""
The probe's torsion between the tug and the debris (see derivation/torsion.py): the reduced
determinant of the continuum boundary problem.

Each builder returns a casadi.Function with named inputs and outputs.
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
"""

import casadi as ca

PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'), ('tug.axial_inertia', 'kg m^2'), ('probe.torsional_stiffness', 'N m^2'), ('probe.polar_inertia_per_length', 'kg m'), ('debris.axial_inertia', 'kg m^2'))
INPUTS_SHA256 = '2592507b76f47577ce180fbbfc2fe73a17bef7a66a4b31a53f62f1add68acd7c'
FUNCTIONS = ('torsion_determinant', 'torsion_frequency_scale', 'torsion_end_inertias')


def torsion_determinant():
    """
    The reduced determinant D(lambda) of the shaft between the tug and the
    debris (its zeros on lambda > 0 are the elastic torsional frequencies) [1].

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m], tug.axial_inertia [kg m^2], probe.torsional_stiffness [N m^2], probe.polar_inertia_per_length [kg m], debris.axial_inertia [kg m^2])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    w0 = lam**2
    w1 = 1/iota
    w2 = 1/l_probe
    out_D = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (1 - J_debris_axial*J_tug_axial*w0/(iota**2*l_probe**2))*ca.if_else((lam < 1/1000), 1 - (1/6)*w0 + (1/120)*(lam**4), ca.sin(lam)/lam) + (J_debris_axial*w1*w2 + J_tug_axial*w1*w2)*ca.cos(lam),
    ))
    return ca.Function("torsion_determinant", [lam, p], [out_D], ["lam", "p"], ["D"])


def torsion_frequency_scale():
    """
    omega / lambda = sqrt(GJ / iota) / l [rad/s].
    """
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    out_scale = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        (ca.sqrt(GJ/iota))/l_probe,
    ))
    return ca.Function("torsion_frequency_scale", [p], [out_scale], ["p"], ["scale"])


def torsion_end_inertias():
    """
    beta1 = I_tug / (iota l), beta2 = I_debris / (iota l) [1].
    """
    p = ca.SX.sym("p", 22)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip, J_tug_axial, GJ, iota, J_debris_axial = ca.vertsplit(p)
    w0 = 1/iota
    w1 = 1/l_probe
    out_beta = ca.SX(ca.Sparsity.triplet(2, 1, [0, 1], [0, 0]), ca.vertcat(
        J_tug_axial*w0*w1,
        J_debris_axial*w0*w1,
    ))
    return ca.Function("torsion_end_inertias", [p], [out_beta], ["p"], ["beta"])
