"""The generated module of the tip-mass boundary problem (derivation/boundary.py)."""

from __future__ import annotations

import sympy as sp

from . import boundary as bd
from .chain_module import header, parameter_argument
from .emit import Argument, FunctionSpec, Output, render_module
from .fingerprint import boundary_hash
from .symbols import PARAMETERS

MODULE = "boundary"
COMMAND = "casadock regenerate"


def _to_parameters(expr):
    """Dimensionless groups -> parameters of p; P_i -> their series in Omega."""
    m = sp.Matrix(expr) if not isinstance(expr, sp.MatrixBase) else expr
    return m.subs(bd.krylov_values()).subs(bd.dimensionless_values())


def render() -> str:
    bd.field_equation_check()
    EJ, mu, l = bd.P["probe.bending_stiffness"], bd.P["probe.mass_per_length"], bd.P["probe.length"]
    lam = Argument("lam", (bd.lam,), "frequency parameter lambda = (omega^2 mu l^4/EJ)^(1/4) [1]")
    xa = Argument("x", (bd.x,), "position along the probe, xi/l [1]")
    p = parameter_argument()
    order = "p = (" + ", ".join(f"{par.name} [{par.unit}]" for par in PARAMETERS) + ")"
    rows = ("Rows: shear at the tug's end (xi = 0), moment at 0, shear at the debris' end (xi = l),\n"
            "moment at l, scaled by l^3/EJ and l^2/EJ (dimensionless).")
    fns: list[FunctionSpec] = []
    for conv in bd.CONVENTIONS:
        what = ("from Hamilton's principle" if conv == "physical"
                else "eqs. 5-6 as printed (tip centres at the beam ends)")
        red = bd.paper_reduction(conv)
        kr = bd.krylov_reduction(conv)
        fns += [
            FunctionSpec(
                f"boundary_matrix_{conv}",
                f"4x4 boundary matrix B(lambda) of the {conv} convention ({what}) in the paper's\n"
                f"basis (eq. 10): B (C1, C2, C3, C4) = 0 for a mode. {rows}\n\n{order}",
                (lam, p), (Output("B", _to_parameters(bd.boundary_rows(conv, bd.paper_basis)), "1"),)),
            FunctionSpec(
                f"reduction_{conv}",
                f"The paper's reduction, {conv} convention: (C1, C2) = G (C3, C4) (eqs. 13-14),\n"
                "a (C3, C4) = 0 (eqs. 15-19), det a (eq. 20), and the mode-shape coefficients\n"
                "(C1, C2, C3, C4) with C3 = 1, C4 = -a11/a12 (eqs. 23-24). Singular at a zero tug\n"
                f"mass (eq. 13 divides by m1) and at lambda = 0.\n\n{order}",
                (lam, p), (Output("G", _to_parameters(red.G), "1"), Output("a", _to_parameters(red.a), "1"),
                           Output("det", _to_parameters(sp.Matrix([red.det])), "1"),
                           Output("coefficients", _to_parameters(red.shape_coefficients), "1"))),
            FunctionSpec(
                f"krylov_{conv}",
                f"Deflated frequency determinant, {conv} convention, in the scaled Krylov-Duncan\n"
                "basis psi_i (valid for lambda <= KRYLOV_LAMBDA_MAX): (A3, A4) = Omega E (A1, A2), R (A1, A2) = 0 with\n"
                "the two rigid-body roots divided out, det R; Omega = lambda^4.\n\n" + order,
                (lam, p), (Output("E", _to_parameters(kr.E), "1"), Output("R", _to_parameters(kr.R), "1"),
                           Output("det", _to_parameters(sp.Matrix([kr.det])), "1"))),
            FunctionSpec(
                f"exp_matrix_{conv}",
                f"4x4 boundary matrix of the {conv} convention in the bounded basis (cos, sin,\n"
                f"exp(-lambda x), exp(-lambda (1 - x))), for lambda >~ 1. {rows}\n\n{order}",
                (lam, p), (Output("B", _to_parameters(bd.boundary_rows(conv, bd.exp_basis)), "1"),)),
        ]
    signs, orders = bd.end_force_rows()
    U_exp, F_exp = bd.end_matrices(bd.exp_basis)
    kb = bd.krylov_basis_derivatives(3, sp.S.One)
    U_kr = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], list(kb.row(0)), list(kb.row(1))])
    at0 = sp.eye(4)
    F_kr = sp.Matrix([[signs[k] * (at0[orders[k], i] if k < 2 else kb[orders[k], i]) for i in range(4)]
                      for k in range(4)])
    ends = ("End values U = (Phi(0), Phi_x(0), Phi(1), Phi_x(1)) and scaled end forces\n"
            "F = (Phi_xxx(0), -Phi_xx(0), -Phi_xxx(1), Phi_xx(1)) of each basis function (columns);\n"
            "the dynamic stiffness of the bare probe is F U^-1 (Wittrick-Williams count).")
    fns += [
        FunctionSpec("tip_mass_matrix", "Scaled tip-body mass matrix Mhat in U (symmetric): the physical\n"
                     f"boundary matrix is F - lambda^4 Mhat U.\n\n{order}",
                     (p,), (Output("Mhat", _to_parameters(bd.tip_mass_matrix()), "1"),)),
        FunctionSpec("tip_mass_matrix_paper", "The tip matrix implied by eqs. 5-6 as printed, in the same form:\n"
                     "the paper's boundary matrix (rows signed as F) is F - lambda^4 Mhat_paper U.\n\n" + order,
                     (p,), (Output("Mhat", _to_parameters(sp.diag(*signs) * bd.paper_conditions()), "1"),)),
        FunctionSpec("end_matrices_exp", f"{ends}\nBasis (cos, sin, exp(-lambda x), exp(-lambda (1 - x))).",
                     (lam,), (Output("U", U_exp, "1"), Output("F", F_exp, "1"))),
        FunctionSpec("end_matrices_krylov", f"{ends}\nScaled Krylov-Duncan basis (lambda <= KRYLOV_LAMBDA_MAX).",
                     (lam,), (Output("U", _to_parameters(U_kr), "1"), Output("F", _to_parameters(F_kr), "1"))),
        FunctionSpec("basis_paper", "Paper basis (cos, cosh, sin, sinh)(lambda x) and its first two\n"
                     "x-derivatives (rows), at x = xi/l.",
                     (lam, xa), (Output("values", bd.basis_derivatives(bd.paper_basis(bd.x), 2), "1"),)),
        FunctionSpec("basis_exp", "Bounded basis (cos, sin, exp(-lambda x), exp(-lambda (1 - x))) and its\n"
                     "first two x-derivatives (rows), at x = xi/l.",
                     (lam, xa), (Output("values", bd.basis_derivatives(bd.exp_basis(bd.x), 2), "1"),)),
        FunctionSpec("basis_krylov", "Scaled Krylov-Duncan basis psi_1..psi_4 and its first two\n"
                     "x-derivatives (rows), at x = xi/l (lambda x <= KRYLOV_LAMBDA_MAX).",
                     (lam, xa), (Output("values", bd.krylov_basis_derivatives(2, bd.x), "1"),)),
        FunctionSpec("scales", "Dimensionless groups (alpha1, j1, alpha2, j2, a/l, d/l) and the frequency\n"
                     "scale sqrt(EJ/(mu l^4)) [rad/s]: omega = lambda^2 sqrt(EJ/(mu l^4)) (eq. 22 corrected).\n\n"
                     + order,
                     (p,), (Output("groups", _to_parameters(sp.Matrix(bd.DIMENSIONLESS)), "1"),
                            Output("omega_scale", sp.Matrix([sp.sqrt(EJ / (mu * l**4))]), "rad/s"))),
    ]
    digest = boundary_hash()
    doc = ("Tip-mass boundary problem of the probe (paper Section 3.2, eqs. 4-24); see\n"
           "derivation/boundary.py. Each builder returns a casadi.Function with named inputs and outputs.\n"
           + order)
    constants = {
        "CONVENTIONS": bd.CONVENTIONS,
        "KRYLOV_LAMBDA_MAX": bd.KRYLOV_LAMBDA_MAX,
        "PARAMETERS": tuple((par.name, par.unit) for par in PARAMETERS),
        "INPUTS_SHA256": digest,
    }
    return render_module(header=header("boundary.py", COMMAND, digest), doc=doc,
                         constants=constants, functions=fns)

