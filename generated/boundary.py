# Generated code: do not edit by hand.
# Derivation: derivation/boundary.py
# Regenerate: casadock regenerate
# SymPy 1.14.0; for CasADi 3.8
# Derivation inputs sha256: 68f5ca16797598eb0d82a81405350e3ff45d85398b5bb38dd7a9d881bbeda03a
"""
Tip-mass boundary problem of the probe (paper Section 3.2, eqs. 4-24); see
derivation/boundary.py. Each builder returns a casadi.Function with named inputs and outputs.
p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
"""

import casadi as ca

CONVENTIONS = ('physical', 'paper')
KRYLOV_LAMBDA_MAX = 6.0
PARAMETERS = (('tug.mass', 'kg'), ('tug.inertia', 'kg m^2'), ('tug.probe_offset', 'm'), ('probe.length', 'm'), ('probe.bending_stiffness', 'N m^2'), ('probe.mass_per_length', 'kg/m'), ('probe.joint_damping', 'N m^2 s'), ('debris.mass', 'kg'), ('debris.inertia', 'kg m^2'), ('nozzle.exit_radius', 'm'), ('nozzle.throat_radius', 'm'), ('nozzle.exit_distance', 'm'), ('nozzle.throat_distance', 'm'), ('contact.stiffness', 'N/m'), ('contact.damping', 'N s/m'), ('contact.friction', '1'), ('contact.friction_velocity', 'm/s'), ('contact.tip_radius', 'm'))
INPUTS_SHA256 = '68f5ca16797598eb0d82a81405350e3ff45d85398b5bb38dd7a9d881bbeda03a'
FUNCTIONS = ('boundary_matrix_physical', 'reduction_physical', 'krylov_physical', 'exp_matrix_physical', 'boundary_matrix_paper', 'reduction_paper', 'krylov_paper', 'exp_matrix_paper', 'tip_mass_matrix', 'tip_mass_matrix_paper', 'end_matrices_exp', 'end_matrices_krylov', 'basis_paper', 'basis_exp', 'basis_krylov', 'scales')


def boundary_matrix_physical():
    """
    4x4 boundary matrix B(lambda) of the physical convention (from Hamilton's principle) in the paper's
    basis (eq. 10): B (C1, C2, C3, C4) = 0 for a mode. Rows: shear at the tug's end (xi = 0), moment at 0, shear at the debris' end (xi = l),
    moment at l, scaled by l^3/EJ and l^2/EJ (dimensionless).

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = lam**4
    w3 = -m_tug*w0*w1*w2
    w4 = lam**2
    w5 = 1/l_probe**2
    w6 = a_root*m_tug*w5*w1*w2
    w7 = lam**3
    w8 = ca.sin(lam)
    w9 = ca.cos(lam)
    w10 = lam**5
    w11 = 1/l_probe**3
    w12 = J_debris*w11*w1 + m_debris*(d_throat**2)*w11*w1
    w13 = ca.sinh(lam)
    w14 = ca.cosh(lam)
    w15 = a_root*m_tug*w5*w1*w10
    w16 = -w10*(J_tug*w11*w1 + m_tug*(a_root**2)*w11*w1)
    out_B = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w3,
        w4 + w6,
        -w7*w8 - m_debris*w0*w1*w2*w9 + d_throat*m_debris*w5*w1*w10*w8,
        -w4*w9 + w10*w12*w8 - d_throat*m_debris*w5*w1*w2*w9,
        w3,
        -w4 + w6,
        -w7*w13 - m_debris*w0*w1*w2*w14 - d_throat*m_debris*w5*w1*w10*w13,
        w4*w14 - w10*w12*w13 - d_throat*m_debris*w5*w1*w2*w14,
        -w7 + w15,
        w16,
        w7*w9 - m_debris*w0*w1*w2*w8 - d_throat*m_debris*w5*w1*w10*w9,
        -w4*w8 - w10*w12*w9 - d_throat*m_debris*w5*w1*w2*w8,
        w7 + w15,
        w16,
        -w7*w14 - m_debris*w0*w1*w2*w13 - d_throat*m_debris*w5*w1*w10*w14,
        w4*w13 - w10*w12*w14 - d_throat*m_debris*w5*w1*w2*w13,
    ))
    return ca.Function("boundary_matrix_physical", [lam, p], [out_B], ["lam", "p"], ["B"])


def reduction_physical():
    """
    The paper's reduction, physical convention: (C1, C2) = G (C3, C4) (eqs. 13-14),
    a (C3, C4) = 0 (eqs. 15-19), det a (eq. 20), and the mode-shape coefficients
    (C1, C2, C3, C4) with C3 = 1, C4 = -a11/a12 (eqs. 23-24). Singular at a zero tug
    mass (eq. 13 divides by m1) and at lambda = 0.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/m_tug
    w1 = 1/lam
    w2 = 1/l_probe**2
    w3 = 1/mu
    w4 = lam**2
    w5 = 1 - a_root*m_tug*w2*w3*w4
    w6 = a_root*m_tug*w2*w3*w4
    w7 = -1 + w6
    w8 = 1/l_probe
    w9 = lam**4
    w10 = 1/l_probe**3
    w11 = J_tug*w10*w3 + m_tug*(a_root**2)*w10*w3
    w12 = m_tug*w8*w3*w9*w11
    w13 = w5*w7 + w12
    w14 = (1/2)*l_probe*mu*w0*w1*w13
    w15 = 1 + w6
    w16 = -m_tug*w8*w3*w9*w11
    w17 = w15*w7 + w16
    w18 = (1/2)*l_probe*mu*w0*w1*w17
    w19 = w15*w5 + w12
    w20 = w15**2 + w16
    w21 = ca.cos(lam)
    w22 = ca.sin(lam)
    w23 = -w22 - m_debris*lam*w8*w3*w21 + d_throat*m_debris*w2*w3*w4*w22
    w24 = ca.cosh(lam)
    w25 = ca.sinh(lam)
    w26 = m_debris*lam*w8*w3*w24 + d_throat*m_debris*w2*w3*w4*w25 + w25
    w27 = lam**3
    w28 = lam*w21 + (1/2)*l_probe*mu*w0*w13*w23 - m_debris*w8*w3*w4*w22 - (1/2)*l_probe*mu*w0*w17*w26 - d_throat*m_debris*w2*w3*w27*w21
    w29 = J_debris*w10*w3 + m_debris*(d_throat**2)*w10*w3
    w30 = -w27*w29*w25 - d_throat*m_debris*w2*w3*w4*w24 + w24
    w31 = -w21 + w27*w29*w22 - d_throat*m_debris*w2*w3*w4*w21
    w32 = -lam*w22 - w9*w29*w21 + (1/2)*l_probe*mu*w0*w17*w30 + (1/2)*l_probe*mu*w0*w13*w31 - d_throat*m_debris*w2*w3*w27*w22
    w33 = -lam*w24 + (1/2)*l_probe*mu*w0*w19*w23 - m_debris*w8*w3*w4*w25 - (1/2)*l_probe*mu*w0*w20*w26 - d_throat*m_debris*w2*w3*w27*w24
    w34 = lam*w25 - w9*w29*w24 + (1/2)*l_probe*mu*w0*w20*w30 + (1/2)*l_probe*mu*w0*w19*w31 - d_throat*m_debris*w2*w3*w27*w25
    w35 = 1/w33
    out_G = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w14,
        w18,
        (1/2)*l_probe*mu*w0*w1*w19,
        (1/2)*l_probe*mu*w0*w1*w20,
    ))
    out_a = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w4*w28,
        lam*w32,
        w4*w33,
        lam*w34,
    ))
    out_det = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w27*w28*w34 - w27*w33*w32,
    ))
    out_coefficients = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        w14 - (1/2)*l_probe*mu*w0*w1*w35*w19*w28,
        w18 - (1/2)*l_probe*mu*w0*w1*w35*w20*w28,
        1,
        -w35*w28,
    ))
    return ca.Function("reduction_physical", [lam, p], [out_G, out_a, out_det, out_coefficients], ["lam", "p"], ["G", "a", "det", "coefficients"])


def krylov_physical():
    """
    Deflated frequency determinant, physical convention, in the scaled Krylov-Duncan
    basis psi_i (valid for lambda <= KRYLOV_LAMBDA_MAX): (A3, A4) = Omega E (A1, A2), R (A1, A2) = 0 with
    the two rigid-body roots divided out, det R; Omega = lambda^4.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe**2
    w1 = 1/mu
    w2 = 1/l_probe
    w3 = 1/l_probe**3
    w4 = a_root**2
    w5 = lam**4
    w6 = 1/120 + w5*(1/362880 + w5*(1/6227020800 + w5*(1/355687428096000 + w5*(1/51090942171709440000 + w5*(1/15511210043330985984000000 + w5*(1/8841761993739701954543616000000 + w5*(1/8683317618811886495518194401280000000 + w5*(1/13763753091226345046315979581580902400000000 + w5*(1/33452526613163807108170062053440751665152000000000 + (1/119622220865480194561963161495657715064383733760000000000)*w5)))))))))
    w7 = 1 + w5*(1/24 + w5*(1/40320 + w5*(1/479001600 + w5*(1/20922789888000 + w5*(1/2432902008176640000 + w5*(1/620448401733239439360000 + w5*(1/304888344611713860501504000000 + w5*(1/263130836933693530167218012160000000 + w5*(1/371993326789901217467999448150835200000000 + w5*(1/815915283247897734345611269596115894272000000000 + (1/2658271574788448768043625811014615890319638528000000000)*w5))))))))))
    w8 = w5*(1/5040 + w5*(1/39916800 + w5*(1/1307674368000 + w5*(1/121645100408832000 + w5*(1/25852016738884976640000 + w5*(1/10888869450418352160768000000 + w5*(1/8222838654177922817725562880000000 + w5*(1/10333147966386144929666651337523200000000 + w5*(1/20397882081197443358640281739902897356800000000 + w5*(1/60415263063373835637355132068513997507264512000000000 + (1/258623241511168180642964355153611979969197632389120000000000)*w5))))))))))
    w9 = 1/6 + w8
    w10 = 1/mu**2
    w11 = 1/720 + w5*(1/3628800 + w5*(1/87178291200 + w5*(1/6402373705728000 + w5*(1/1124000727777607680000 + w5*(1/403291461126605635584000000 + w5*(1/265252859812191058636308480000000 + w5*(1/295232799039604140847618609643520000000 + w5*(1/523022617466601111760007224100074291200000000 + w5*(1/1405006117752879898543142606244511569936384000000000 + (1/5502622159812088949850305428800254892961651752960000000000)*w5)))))))))
    w12 = w5*w11
    w13 = 1/2 + w12
    w14 = 1/l_probe**4
    w15 = 1 + w5*w6
    w16 = -1 - w5*w6 - m_debris*w2*w1*w7 - m_tug*w2*w1*w7 - a_root*m_tug*w0*w1*w5*w9 - d_throat*m_debris*w0*w1*w5*w9 - m_debris*m_tug*w0*w10*w5*w9 - a_root*m_debris*m_tug*w3*w10*w5*w13 - d_throat*m_debris*m_tug*w3*w10*w5*w13 - a_root*d_throat*m_debris*m_tug*w14*w10*w5*w15
    w17 = a_root*m_tug*w0*w1*w7
    w18 = -d_throat*m_debris*w0*w1*w7
    w19 = d_throat**2
    w20 = 1/l_probe**5
    w21 = 1/2 + w12 + m_tug*w2*w1*w15 + w17 - J_debris*w3*w1*w5*w9 + w18 - J_debris*m_tug*w14*w10*w5*w13 - m_debris*w19*w3*w1*w5*w9 - J_debris*a_root*m_tug*w20*w10*w5*w15 - d_throat*m_debris*m_tug*w3*w10*w5*w9 - m_debris*m_tug*w19*w14*w10*w5*w13 - a_root*d_throat*m_debris*m_tug*w14*w10*w5*w13 - a_root*m_debris*m_tug*w19*w20*w10*w5*w15
    w22 = -1/2 - w5*w11 - m_debris*w2*w1*w15 + J_tug*w3*w1*w5*w9 + w17 + w18 + J_tug*m_debris*w14*w10*w5*w13 + m_tug*w4*w3*w1*w5*w9 + J_tug*d_throat*m_debris*w20*w10*w5*w15 + a_root*m_debris*m_tug*w3*w10*w5*w9 + m_debris*m_tug*w4*w14*w10*w5*w13 + a_root*d_throat*m_debris*m_tug*w14*w10*w5*w13 + d_throat*m_debris*m_tug*w4*w20*w10*w5*w15
    w23 = 1/l_probe**6
    w24 = 1/6 + w8 - J_debris*w3*w1*w7 - J_tug*w3*w1*w7 - a_root*m_tug*w0*w1*w15 - d_throat*m_debris*w0*w1*w15 - m_debris*w19*w3*w1*w7 - m_tug*w4*w3*w1*w7 + J_debris*J_tug*w23*w10*w5*w15 + J_debris*a_root*m_tug*w20*w10*w5*w13 + J_debris*m_tug*w4*w23*w10*w5*w15 + J_tug*d_throat*m_debris*w20*w10*w5*w13 + J_tug*m_debris*w19*w23*w10*w5*w15 + a_root*d_throat*m_debris*m_tug*w14*w10*w5*w9 + a_root*m_debris*m_tug*w19*w20*w10*w5*w13 + d_throat*m_debris*m_tug*w4*w20*w10*w5*w13 + m_debris*m_tug*w4*w19*w23*w10*w5*w15
    out_E = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        a_root*m_tug*w0*w1,
        m_tug*w2*w1,
        -J_tug*w3*w1 - m_tug*w4*w3*w1,
        -a_root*m_tug*w0*w1,
    ))
    out_R = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w16,
        w21,
        w22,
        w24,
    ))
    out_det = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w16*w24 - w21*w22,
    ))
    return ca.Function("krylov_physical", [lam, p], [out_E, out_R, out_det], ["lam", "p"], ["E", "R", "det"])


def exp_matrix_physical():
    """
    4x4 boundary matrix of the physical convention in the bounded basis (cos, sin,
    exp(-lambda x), exp(-lambda (1 - x))), for lambda >~ 1. Rows: shear at the tug's end (xi = 0), moment at 0, shear at the debris' end (xi = l),
    moment at l, scaled by l^3/EJ and l^2/EJ (dimensionless).

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = lam**4
    w3 = -m_tug*w0*w1*w2
    w4 = lam**2
    w5 = 1/l_probe**2
    w6 = a_root*m_tug*w5*w1*w2
    w7 = lam**3
    w8 = ca.sin(lam)
    w9 = ca.cos(lam)
    w10 = lam**5
    w11 = 1/l_probe**3
    w12 = J_debris*w11*w1 + m_debris*(d_throat**2)*w11*w1
    w13 = -w7
    w14 = J_tug*w11*w1 + m_tug*(a_root**2)*w11*w1
    w15 = ca.exp(-lam)
    w16 = w7*w15
    out_B = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w3,
        w4 + w6,
        -w7*w8 - m_debris*w0*w1*w2*w9 + d_throat*m_debris*w5*w1*w10*w8,
        -w4*w9 + w10*w12*w8 - d_throat*m_debris*w5*w1*w2*w9,
        w13 + a_root*m_tug*w5*w1*w10,
        -w10*w14,
        w7*w9 - m_debris*w0*w1*w2*w8 - d_throat*m_debris*w5*w1*w10*w9,
        -w4*w8 - w10*w12*w9 - d_throat*m_debris*w5*w1*w2*w8,
        w13 + w3 - a_root*m_tug*w5*w1*w10,
        -w4 + w10*w14 + w6,
        w16 - m_debris*w0*w1*w2*w15 + d_throat*m_debris*w5*w1*w10*w15,
        w4*w15 + w10*w12*w15 - d_throat*m_debris*w5*w1*w2*w15,
        w16 - m_tug*w0*w1*w2*w15 + a_root*m_tug*w5*w1*w10*w15,
        -w4*w15 - w10*w14*w15 + a_root*m_tug*w5*w1*w2*w15,
        w13 - m_debris*w0*w1*w2 - d_throat*m_debris*w5*w1*w10,
        w4 - w10*w12 - d_throat*m_debris*w5*w1*w2,
    ))
    return ca.Function("exp_matrix_physical", [lam, p], [out_B], ["lam", "p"], ["B"])


def boundary_matrix_paper():
    """
    4x4 boundary matrix B(lambda) of the paper convention (eqs. 5-6 as printed (tip centres at the beam ends)) in the paper's
    basis (eq. 10): B (C1, C2, C3, C4) = 0 for a mode. Rows: shear at the tug's end (xi = 0), moment at 0, shear at the debris' end (xi = l),
    moment at l, scaled by l^3/EJ and l^2/EJ (dimensionless).

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = lam**4
    w3 = m_tug*w0*w1*w2
    w4 = lam**2
    w5 = lam**3
    w6 = ca.sin(lam)
    w7 = ca.cos(lam)
    w8 = 1/l_probe**3
    w9 = lam**5
    w10 = ca.sinh(lam)
    w11 = ca.cosh(lam)
    w12 = -J_tug*w8*w1*w9
    out_B = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w3,
        -w4,
        w5*w6 + m_debris*w0*w1*w2*w7,
        -w4*w7 + J_debris*w8*w1*w9*w6,
        w3,
        w4,
        w5*w10 + m_debris*w0*w1*w2*w11,
        w4*w11 - J_debris*w8*w1*w9*w10,
        -w5,
        w12,
        -w5*w7 + m_debris*w0*w1*w2*w6,
        -w4*w6 - J_debris*w8*w1*w9*w7,
        w5,
        w12,
        w5*w11 + m_debris*w0*w1*w2*w10,
        w4*w10 - J_debris*w8*w1*w9*w11,
    ))
    return ca.Function("boundary_matrix_paper", [lam, p], [out_B], ["lam", "p"], ["B"])


def reduction_paper():
    """
    The paper's reduction, paper convention: (C1, C2) = G (C3, C4) (eqs. 13-14),
    a (C3, C4) = 0 (eqs. 15-19), det a (eq. 20), and the mode-shape coefficients
    (C1, C2, C3, C4) with C3 = 1, C4 = -a11/a12 (eqs. 23-24). Singular at a zero tug
    mass (eq. 13 divides by m1) and at lambda = 0.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/m_tug
    w1 = 1/lam
    w2 = 1/l_probe**4
    w3 = 1/mu**2
    w4 = lam**4
    w5 = 1 - J_tug*m_tug*w2*w3*w4
    w6 = (1/2)*l_probe*mu*w0*w1*w5
    w7 = J_tug*m_tug*w2*w3*w4
    w8 = 1 + w7
    w9 = (1/2)*l_probe*mu*w0*w1*w8
    w10 = -1 + w7
    w11 = lam**2
    w12 = ca.cos(lam)
    w13 = 1/l_probe
    w14 = 1/mu
    w15 = ca.sin(lam)
    w16 = ca.cosh(lam)
    w17 = ca.sinh(lam)
    w18 = m_debris*lam*w13*w14*w16 + w17
    w19 = m_debris*lam*w13*w14*w12 + w15
    w20 = -lam*w12 + m_debris*w13*w14*w11*w15 + (1/2)*l_probe*mu*w0*w8*w18 + (1/2)*l_probe*mu*w0*w5*w19
    w21 = 1/l_probe**3
    w22 = lam**3
    w23 = -J_debris*w21*w14*w22*w17 + w16
    w24 = -w12 + J_debris*w21*w14*w22*w15
    w25 = -lam*w15 + (1/2)*l_probe*mu*w0*w8*w23 + (1/2)*l_probe*mu*w0*w5*w24 - J_debris*w21*w14*w4*w12
    w26 = lam*w16 + m_debris*w13*w14*w11*w17 + (1/2)*l_probe*mu*w0*w10*w18 - (1/2)*l_probe*mu*w0*w8*w19
    w27 = lam*w17 + (1/2)*l_probe*mu*w0*w10*w23 - J_debris*w21*w14*w4*w16 - (1/2)*l_probe*mu*w0*w8*w24
    w28 = 1/w26
    out_G = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w6,
        w9,
        -(1/2)*l_probe*mu*w0*w1*w8,
        (1/2)*l_probe*mu*w0*w1*w10,
    ))
    out_a = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w11*w20,
        lam*w25,
        w11*w26,
        lam*w27,
    ))
    out_det = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w22*w27*w20 - w22*w26*w25,
    ))
    out_coefficients = ca.SX(ca.Sparsity.triplet(4, 1, [0, 1, 2, 3], [0, 0, 0, 0]), ca.vertcat(
        w6 + (1/2)*l_probe*mu*w0*w1*w28*w8*w20,
        w9 - (1/2)*l_probe*mu*w0*w1*w28*w10*w20,
        1,
        -w28*w20,
    ))
    return ca.Function("reduction_paper", [lam, p], [out_G, out_a, out_det, out_coefficients], ["lam", "p"], ["G", "a", "det", "coefficients"])


def krylov_paper():
    """
    Deflated frequency determinant, paper convention, in the scaled Krylov-Duncan
    basis psi_i (valid for lambda <= KRYLOV_LAMBDA_MAX): (A3, A4) = Omega E (A1, A2), R (A1, A2) = 0 with
    the two rigid-body roots divided out, det R; Omega = lambda^4.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = 1/l_probe**3
    w3 = lam**4
    w4 = w3*(1/120 + w3*(1/362880 + w3*(1/6227020800 + w3*(1/355687428096000 + w3*(1/51090942171709440000 + w3*(1/15511210043330985984000000 + w3*(1/8841761993739701954543616000000 + w3*(1/8683317618811886495518194401280000000 + w3*(1/13763753091226345046315979581580902400000000 + w3*(1/33452526613163807108170062053440751665152000000000 + (1/119622220865480194561963161495657715064383733760000000000)*w3))))))))))
    w5 = 1 + w3*(1/24 + w3*(1/40320 + w3*(1/479001600 + w3*(1/20922789888000 + w3*(1/2432902008176640000 + w3*(1/620448401733239439360000 + w3*(1/304888344611713860501504000000 + w3*(1/263130836933693530167218012160000000 + w3*(1/371993326789901217467999448150835200000000 + w3*(1/815915283247897734345611269596115894272000000000 + (1/2658271574788448768043625811014615890319638528000000000)*w3))))))))))
    w6 = 1/mu**2
    w7 = w3*(1/5040 + w3*(1/39916800 + w3*(1/1307674368000 + w3*(1/121645100408832000 + w3*(1/25852016738884976640000 + w3*(1/10888869450418352160768000000 + w3*(1/8222838654177922817725562880000000 + w3*(1/10333147966386144929666651337523200000000 + w3*(1/20397882081197443358640281739902897356800000000 + w3*(1/60415263063373835637355132068513997507264512000000000 + (1/258623241511168180642964355153611979969197632389120000000000)*w3))))))))))
    w8 = 1/6 + w7
    w9 = 1 + w4 + m_debris*w0*w1*w5 - m_tug*w0*w1*w5 - m_debris*m_tug*w6*w3*w8/l_probe**2
    w10 = w3*(1/720 + w3*(1/3628800 + w3*(1/87178291200 + w3*(1/6402373705728000 + w3*(1/1124000727777607680000 + w3*(1/403291461126605635584000000 + w3*(1/265252859812191058636308480000000 + w3*(1/295232799039604140847618609643520000000 + w3*(1/523022617466601111760007224100074291200000000 + w3*(1/1405006117752879898543142606244511569936384000000000 + (1/5502622159812088949850305428800254892961651752960000000000)*w3))))))))))
    w11 = 1 + w4
    w12 = 1/l_probe**4
    w13 = 1/2 + w10
    w14 = 1/2 + w10 - m_tug*w0*w1*w11 - J_debris*w2*w1*w3*w8 + J_debris*m_tug*w12*w6*w3*w13
    w15 = 1/2 + w10 + m_debris*w0*w1*w11 + J_tug*w2*w1*w3*w8 + J_tug*m_debris*w12*w6*w3*w13
    w16 = 1/6 + w7 + J_tug*w2*w1*w5 - J_debris*w2*w1*w5 - J_debris*J_tug*w6*w3*w11/l_probe**6
    out_E = ca.SX(ca.Sparsity.triplet(2, 2, [1, 0], [0, 1]), ca.vertcat(
        -m_tug*w0*w1,
        J_tug*w2*w1,
    ))
    out_R = ca.SX(ca.Sparsity.triplet(2, 2, [0, 1, 0, 1], [0, 0, 1, 1]), ca.vertcat(
        w9,
        w14,
        w15,
        w16,
    ))
    out_det = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        w9*w16 - w15*w14,
    ))
    return ca.Function("krylov_paper", [lam, p], [out_E, out_R, out_det], ["lam", "p"], ["E", "R", "det"])


def exp_matrix_paper():
    """
    4x4 boundary matrix of the paper convention in the bounded basis (cos, sin,
    exp(-lambda x), exp(-lambda (1 - x))), for lambda >~ 1. Rows: shear at the tug's end (xi = 0), moment at 0, shear at the debris' end (xi = l),
    moment at l, scaled by l^3/EJ and l^2/EJ (dimensionless).

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = lam**4
    w3 = m_tug*w0*w1*w2
    w4 = lam**2
    w5 = lam**3
    w6 = ca.sin(lam)
    w7 = ca.cos(lam)
    w8 = 1/l_probe**3
    w9 = lam**5
    w10 = -w5
    w11 = ca.exp(-lam)
    w12 = w4*w11
    out_B = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w3,
        -w4,
        w5*w6 + m_debris*w0*w1*w2*w7,
        -w4*w7 + J_debris*w8*w1*w9*w6,
        w10,
        -J_tug*w8*w1*w9,
        -w5*w7 + m_debris*w0*w1*w2*w6,
        -w4*w6 - J_debris*w8*w1*w9*w7,
        w10 + w3,
        w4 + J_tug*w8*w1*w9,
        -w5*w11 + m_debris*w0*w1*w2*w11,
        w12 + J_debris*w8*w1*w9*w11,
        w5*w11 + m_tug*w0*w1*w2*w11,
        w12 - J_tug*w8*w1*w9*w11,
        w5 + m_debris*w0*w1*w2,
        w4 - J_debris*w8*w1*w9,
    ))
    return ca.Function("exp_matrix_paper", [lam, p], [out_B], ["lam", "p"], ["B"])


def tip_mass_matrix():
    """
    Scaled tip-body mass matrix Mhat in U (symmetric): the physical
    boundary matrix is F - lambda^4 Mhat U.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = 1/l_probe**2
    w3 = -a_root*m_tug*w2*w1
    w4 = 1/l_probe**3
    w5 = d_throat*m_debris*w2*w1
    out_Mhat = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 0, 1, 2, 3, 2, 3], [0, 0, 1, 1, 2, 2, 3, 3]), ca.vertcat(
        m_tug*w0*w1,
        w3,
        w3,
        J_tug*w4*w1 + m_tug*(a_root**2)*w4*w1,
        m_debris*w0*w1,
        w5,
        w5,
        J_debris*w4*w1 + m_debris*(d_throat**2)*w4*w1,
    ))
    return ca.Function("tip_mass_matrix", [p], [out_Mhat], ["p"], ["Mhat"])


def tip_mass_matrix_paper():
    """
    The tip matrix implied by eqs. 5-6 as printed, in the same form:
    the paper's boundary matrix (rows signed as F) is F - lambda^4 Mhat_paper U.

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = 1/l_probe**3
    out_Mhat = ca.SX(ca.Sparsity.triplet(4, 4, [0, 1, 2, 3], [0, 1, 2, 3]), ca.vertcat(
        -m_tug*w0*w1,
        -J_tug*w2*w1,
        m_debris*w0*w1,
        J_debris*w2*w1,
    ))
    return ca.Function("tip_mass_matrix_paper", [p], [out_Mhat], ["p"], ["Mhat"])


def end_matrices_exp():
    """
    End values U = (Phi(0), Phi_x(0), Phi(1), Phi_x(1)) and scaled end forces
    F = (Phi_xxx(0), -Phi_xx(0), -Phi_xxx(1), Phi_xx(1)) of each basis function (columns);
    the dynamic stiffness of the bare probe is F U^-1 (Wittrick-Williams count).
    Basis (cos, sin, exp(-lambda x), exp(-lambda (1 - x))).
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    w0 = ca.cos(lam)
    w1 = ca.sin(lam)
    w2 = -lam
    w3 = ca.exp(w2)
    w4 = lam**2
    w5 = lam**3
    w6 = -w5
    w7 = w5*w3
    out_U = ca.SX(ca.Sparsity.triplet(4, 4, [0, 2, 3, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        1,
        w0,
        -lam*w1,
        lam,
        w1,
        lam*w0,
        1,
        w2,
        w3,
        -lam*w3,
        w3,
        lam*w3,
        1,
        lam,
    ))
    out_F = ca.SX(ca.Sparsity.triplet(4, 4, [1, 2, 3, 0, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3], [0, 0, 0, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3]), ca.vertcat(
        w4,
        -w5*w1,
        -w4*w0,
        w6,
        w5*w0,
        -w4*w1,
        w6,
        -w4,
        w7,
        w4*w3,
        w7,
        -w4*w3,
        w6,
        w4,
    ))
    return ca.Function("end_matrices_exp", [lam], [out_U, out_F], ["lam"], ["U", "F"])


def end_matrices_krylov():
    """
    End values U = (Phi(0), Phi_x(0), Phi(1), Phi_x(1)) and scaled end forces
    F = (Phi_xxx(0), -Phi_xx(0), -Phi_xxx(1), Phi_xx(1)) of each basis function (columns);
    the dynamic stiffness of the bare probe is F U^-1 (Wittrick-Williams count).
    Scaled Krylov-Duncan basis (lambda <= KRYLOV_LAMBDA_MAX).
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    w0 = lam**4
    w1 = 1/24 + w0*(1/40320 + w0*(1/479001600 + w0*(1/20922789888000 + w0*(1/2432902008176640000 + w0*(1/620448401733239439360000 + w0*(1/304888344611713860501504000000 + w0*(1/263130836933693530167218012160000000 + w0*(1/371993326789901217467999448150835200000000 + w0*(1/815915283247897734345611269596115894272000000000 + (1/2658271574788448768043625811014615890319638528000000000)*w0)))))))))
    w2 = 1 + w0*w1
    w3 = 1/6 + w0*(1/5040 + w0*(1/39916800 + w0*(1/1307674368000 + w0*(1/121645100408832000 + w0*(1/25852016738884976640000 + w0*(1/10888869450418352160768000000 + w0*(1/8222838654177922817725562880000000 + w0*(1/10333147966386144929666651337523200000000 + w0*(1/20397882081197443358640281739902897356800000000 + (1/60415263063373835637355132068513997507264512000000000)*w0)))))))))
    w4 = w0*w3
    w5 = 1 + w0*(1/120 + w0*(1/362880 + w0*(1/6227020800 + w0*(1/355687428096000 + w0*(1/51090942171709440000 + w0*(1/15511210043330985984000000 + w0*(1/8841761993739701954543616000000 + w0*(1/8683317618811886495518194401280000000 + w0*(1/13763753091226345046315979581580902400000000 + w0*(1/33452526613163807108170062053440751665152000000000 + (1/119622220865480194561963161495657715064383733760000000000)*w0))))))))))
    w6 = 1/2 + w0*(1/720 + w0*(1/3628800 + w0*(1/87178291200 + w0*(1/6402373705728000 + w0*(1/1124000727777607680000 + w0*(1/403291461126605635584000000 + w0*(1/265252859812191058636308480000000 + w0*(1/295232799039604140847618609643520000000 + w0*(1/523022617466601111760007224100074291200000000 + w0*(1/1405006117752879898543142606244511569936384000000000 + (1/5502622159812088949850305428800254892961651752960000000000)*w0))))))))))
    w7 = 1/2 + w0*(1/720 + w0*(1/3628800 + w0*(1/87178291200 + w0*(1/6402373705728000 + w0*(1/1124000727777607680000 + w0*(1/403291461126605635584000000 + w0*(1/265252859812191058636308480000000 + w0*(1/295232799039604140847618609643520000000 + w0*(1/523022617466601111760007224100074291200000000 + (1/1405006117752879898543142606244511569936384000000000)*w0)))))))))
    out_U = ca.SX(ca.Sparsity.triplet(4, 4, [0, 2, 3, 1, 2, 3, 2, 3, 2, 3], [0, 0, 0, 1, 1, 1, 2, 2, 3, 3]), ca.vertcat(
        1,
        w2,
        w4,
        1,
        w5,
        w2,
        w6,
        w5,
        1/6 + w0*(1/5040 + w0*(1/39916800 + w0*(1/1307674368000 + w0*(1/121645100408832000 + w0*(1/25852016738884976640000 + w0*(1/10888869450418352160768000000 + w0*(1/8222838654177922817725562880000000 + w0*(1/10333147966386144929666651337523200000000 + w0*(1/20397882081197443358640281739902897356800000000 + w0*(1/60415263063373835637355132068513997507264512000000000 + (1/258623241511168180642964355153611979969197632389120000000000)*w0)))))))))),
        w6,
    ))
    out_F = ca.SX(ca.Sparsity.triplet(4, 4, [2, 3, 2, 3, 1, 2, 3, 0, 2, 3], [0, 0, 1, 1, 2, 2, 2, 3, 3, 3]), ca.vertcat(
        -w0*(1 + w0*(1/120 + w0*(1/362880 + w0*(1/6227020800 + w0*(1/355687428096000 + w0*(1/51090942171709440000 + w0*(1/15511210043330985984000000 + w0*(1/8841761993739701954543616000000 + w0*(1/8683317618811886495518194401280000000 + w0*(1/13763753091226345046315979581580902400000000 + (1/33452526613163807108170062053440751665152000000000)*w0)))))))))),
        w0*w7,
        -w0*w7,
        w4,
        -1,
        -w0*w3,
        w2,
        1,
        -1 - w0*w1,
        w5,
    ))
    return ca.Function("end_matrices_krylov", [lam], [out_U, out_F], ["lam"], ["U", "F"])


def basis_paper():
    """
    Paper basis (cos, cosh, sin, sinh)(lambda x) and its first two
    x-derivatives (rows), at x = xi/l.
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    x = ca.SX.sym("x", 1)
    x = x[0]
    w0 = x*lam
    w1 = ca.cos(w0)
    w2 = ca.sin(w0)
    w3 = lam**2
    w4 = ca.cosh(w0)
    w5 = ca.sinh(w0)
    out_values = ca.SX(ca.Sparsity.triplet(3, 4, [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]), ca.vertcat(
        w1,
        -lam*w2,
        -w3*w1,
        w4,
        lam*w5,
        w3*w4,
        w2,
        lam*w1,
        -w3*w2,
        w5,
        lam*w4,
        w3*w5,
    ))
    return ca.Function("basis_paper", [lam, x], [out_values], ["lam", "x"], ["values"])


def basis_exp():
    """
    Bounded basis (cos, sin, exp(-lambda x), exp(-lambda (1 - x))) and its
    first two x-derivatives (rows), at x = xi/l.
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    x = ca.SX.sym("x", 1)
    x = x[0]
    w0 = x*lam
    w1 = ca.cos(w0)
    w2 = ca.sin(w0)
    w3 = lam**2
    w4 = ca.exp(-x*lam)
    w5 = ca.exp(-lam*(1 - x))
    out_values = ca.SX(ca.Sparsity.triplet(3, 4, [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]), ca.vertcat(
        w1,
        -lam*w2,
        -w3*w1,
        w2,
        lam*w1,
        -w3*w2,
        w4,
        -lam*w4,
        w3*w4,
        w5,
        lam*w5,
        w3*ca.exp(lam*(-1 + x)),
    ))
    return ca.Function("basis_exp", [lam, x], [out_values], ["lam", "x"], ["values"])


def basis_krylov():
    """
    Scaled Krylov-Duncan basis psi_1..psi_4 and its first two
    x-derivatives (rows), at x = xi/l (lambda x <= KRYLOV_LAMBDA_MAX).
    """
    lam = ca.SX.sym("lam", 1)
    lam = lam[0]
    x = ca.SX.sym("x", 1)
    x = x[0]
    w0 = x**4
    w1 = lam**4
    w2 = 1 + w0*w1*(1/24 + w0*w1*(1/40320 + w0*w1*(1/479001600 + w0*w1*(1/20922789888000 + w0*w1*(1/2432902008176640000 + w0*w1*(1/620448401733239439360000 + w0*w1*(1/304888344611713860501504000000 + w0*w1*(1/263130836933693530167218012160000000 + w0*w1*(1/371993326789901217467999448150835200000000 + w0*w1*(1/815915283247897734345611269596115894272000000000 + (1/2658271574788448768043625811014615890319638528000000000)*w0*w1))))))))))
    w3 = x**3
    w4 = w3*w1*(1/6 + w0*w1*(1/5040 + w0*w1*(1/39916800 + w0*w1*(1/1307674368000 + w0*w1*(1/121645100408832000 + w0*w1*(1/25852016738884976640000 + w0*w1*(1/10888869450418352160768000000 + w0*w1*(1/8222838654177922817725562880000000 + w0*w1*(1/10333147966386144929666651337523200000000 + w0*w1*(1/20397882081197443358640281739902897356800000000 + (1/60415263063373835637355132068513997507264512000000000)*w0*w1))))))))))
    w5 = x**2
    w6 = x*(1 + w0*w1*(1/120 + w0*w1*(1/362880 + w0*w1*(1/6227020800 + w0*w1*(1/355687428096000 + w0*w1*(1/51090942171709440000 + w0*w1*(1/15511210043330985984000000 + w0*w1*(1/8841761993739701954543616000000 + w0*w1*(1/8683317618811886495518194401280000000 + w0*w1*(1/13763753091226345046315979581580902400000000 + w0*w1*(1/33452526613163807108170062053440751665152000000000 + (1/119622220865480194561963161495657715064383733760000000000)*w0*w1)))))))))))
    w7 = w5*(1/2 + w0*w1*(1/720 + w0*w1*(1/3628800 + w0*w1*(1/87178291200 + w0*w1*(1/6402373705728000 + w0*w1*(1/1124000727777607680000 + w0*w1*(1/403291461126605635584000000 + w0*w1*(1/265252859812191058636308480000000 + w0*w1*(1/295232799039604140847618609643520000000 + w0*w1*(1/523022617466601111760007224100074291200000000 + w0*w1*(1/1405006117752879898543142606244511569936384000000000 + (1/5502622159812088949850305428800254892961651752960000000000)*w0*w1)))))))))))
    out_values = ca.SX(ca.Sparsity.triplet(3, 4, [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2], [0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]), ca.vertcat(
        w2,
        w4,
        w5*w1*(1/2 + w0*w1*(1/720 + w0*w1*(1/3628800 + w0*w1*(1/87178291200 + w0*w1*(1/6402373705728000 + w0*w1*(1/1124000727777607680000 + w0*w1*(1/403291461126605635584000000 + w0*w1*(1/265252859812191058636308480000000 + w0*w1*(1/295232799039604140847618609643520000000 + w0*w1*(1/523022617466601111760007224100074291200000000 + (1/1405006117752879898543142606244511569936384000000000)*w0*w1)))))))))),
        w6,
        w2,
        w4,
        w7,
        w6,
        w2,
        w3*(1/6 + w0*w1*(1/5040 + w0*w1*(1/39916800 + w0*w1*(1/1307674368000 + w0*w1*(1/121645100408832000 + w0*w1*(1/25852016738884976640000 + w0*w1*(1/10888869450418352160768000000 + w0*w1*(1/8222838654177922817725562880000000 + w0*w1*(1/10333147966386144929666651337523200000000 + w0*w1*(1/20397882081197443358640281739902897356800000000 + w0*w1*(1/60415263063373835637355132068513997507264512000000000 + (1/258623241511168180642964355153611979969197632389120000000000)*w0*w1))))))))))),
        w7,
        w6,
    ))
    return ca.Function("basis_krylov", [lam, x], [out_values], ["lam", "x"], ["values"])


def scales():
    """
    Dimensionless groups (alpha1, j1, alpha2, j2, a/l, d/l) and the frequency
    scale sqrt(EJ/(mu l^4)) [rad/s]: omega = lambda^2 sqrt(EJ/(mu l^4)) (eq. 22 corrected).

    p = (tug.mass [kg], tug.inertia [kg m^2], tug.probe_offset [m], probe.length [m], probe.bending_stiffness [N m^2], probe.mass_per_length [kg/m], probe.joint_damping [N m^2 s], debris.mass [kg], debris.inertia [kg m^2], nozzle.exit_radius [m], nozzle.throat_radius [m], nozzle.exit_distance [m], nozzle.throat_distance [m], contact.stiffness [N/m], contact.damping [N s/m], contact.friction [1], contact.friction_velocity [m/s], contact.tip_radius [m])
    """
    p = ca.SX.sym("p", 18)
    m_tug, J_tug, a_root, l_probe, EJ, mu, D_bend, m_debris, J_debris, R_exit, R_throat, d_exit, d_throat, c_N, k_N, mu_f, v_slip, r_tip = ca.vertsplit(p)
    w0 = 1/l_probe
    w1 = 1/mu
    w2 = 1/l_probe**3
    out_groups = ca.SX(ca.Sparsity.triplet(6, 1, [0, 1, 2, 3, 4, 5], [0, 0, 0, 0, 0, 0]), ca.vertcat(
        m_tug*w0*w1,
        J_tug*w2*w1,
        m_debris*w0*w1,
        J_debris*w2*w1,
        a_root*w0,
        d_throat*w0,
    ))
    out_omega_scale = ca.SX(ca.Sparsity.triplet(1, 1, [0], [0]), ca.vertcat(
        ca.sqrt(EJ*w1/l_probe**4),
    ))
    return ca.Function("scales", [p], [out_groups, out_omega_scale], ["p"], ["groups", "omega_scale"])
