"""The tip-mass boundary problem of the probe (paper Section 3.2, eqs. 4-24), derived in SymPy.

A uniform Euler-Bernoulli beam 0 <= xi <= l (bending stiffness EJ, mass per length mu) carries
the tug (mass m1, inertia J1) at xi = 0 and the debris (m2, J2) at xi = l. Both are rigid and
welded to the beam's ends; their centres may sit off the ends along the beam's axis: the tug's
centre ``a`` behind the root (``tug.probe_offset``), the debris centre ``d`` beyond the tip
(``nozzle.throat_distance``), so that, for small deflection eta(xi, t),

    y_tug = eta(0) - a eta'(0),  theta_tug = eta'(0),  y_debris = eta(l) + d eta'(l),  theta_debris = eta'(l).

a = d = 0 is the paper's problem.

Hamilton's principle. With T = 1/2 int mu eta_t^2 + T_tip(u_t), V = 1/2 int EJ eta''^2 and the end
values u = (eta(0), eta'(0), eta(l), eta'(l)), integrating by parts in xi and t gives

    0 = int dt { -int (mu eta_tt + EJ eta'''') d_eta dxi - (Q + M_tip u_tt) . d_u },
    Q = (EJ eta'''(0), -EJ eta''(0), -EJ eta'''(l), EJ eta''(l)),

so eq. 4 holds inside and the four boundary conditions are Q + M_tip u_tt = 0, M_tip the Hessian
of T_tip in u_t. For harmonic motion eta = Phi(xi) cos(omega t), in x = xi/l, with
Omega = lambda^4 = omega^2 mu l^4 / EJ (eq. 12) and the rows scaled by l^3/EJ (forces) and
l^2/EJ (moments), they read

    F c - Omega Mhat U c = 0,

c the coefficients of Phi in a basis of solutions of Phi_xxxx = Omega Phi, U the end values
(Phi(0), Phi_x(0), Phi(1), Phi_x(1)) and F the scaled end forces (Phi_xxx(0), -Phi_xx(0),
-Phi_xxx(1), Phi_xx(1)) of each basis function, and Mhat = T^T diag(alpha1, j1, alpha2, j2) T
with alpha_i = m_i/(mu l), j_i = J_i/(mu l^3) and T the offset map above. At x = 0 this is
Phi_xx = -j1 Omega Phi_x and Phi_xxx = +alpha1 Omega Phi (a = 0): the signs of eq. 5 as
printed are the opposite of these at the tug's end, and agree with eq. 6 at the debris' end.

Conventions. ``physical`` is the above; ``paper`` takes eqs. 5-6 literally (no offsets),
which is the physical problem with the tug's mass and inertia negated.

Bases. ``paper`` basis (cos, cosh, sin, sinh)(lambda x) of eq. 10, coefficients C1..C4 as in
the paper; ``exp`` basis (cos, sin, exp(-lambda x), exp(-lambda (1 - x))), bounded, well
conditioned for lambda >~ 1; ``krylov`` basis psi_i(x) = x^(i-1) P_i(Omega x^4),
P_i(z) = sum_k z^k / (4k + i - 1)!, the Krylov-Duncan functions scaled so that they are entire
in Omega and tend to 1, x, x^2/2, x^3/6 as Omega -> 0 (psi_1' = Omega psi_4, psi_2' = psi_1,
psi_3' = psi_2, psi_4' = psi_3). In the Krylov basis the two tug-end conditions give
(A3, A4) = Omega E (A1, A2) exactly, and each debris-end row is then a multiple of Omega: dividing
it out removes the two rigid-body roots (translation, rotation: omega = 0, a double root in
Omega) from the determinant analytically, leaving a 2x2 matrix R(Omega) whose zeros on
lambda > 0 are exactly the elastic frequencies, with R(0) != 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from math import factorial

import sympy as sp

from .symbols import P

CONVENTIONS = ("physical", "paper")

#: Terms kept in the series P_i: for lambda <= KRYLOV_LAMBDA_MAX the first neglected term,
#: lambda^(4K)/(4K)! = 6^48/48! ~ 2e-24, is below 1e-26 of the sum (P_1 ~ cosh 6 / 2).
KRYLOV_TERMS = 12
KRYLOV_LAMBDA_MAX = 6.0

lam = sp.Symbol("lam", positive=True)
x = sp.Symbol("x", nonnegative=True)
Omega = lam**4

# Dimensionless tip parameters (see module docstring).
alpha1, j1, alpha2, j2, a_rel, d_rel = sp.symbols("alpha1 j1 alpha2 j2 a_rel d_rel", real=True)
DIMENSIONLESS = (alpha1, j1, alpha2, j2, a_rel, d_rel)


def dimensionless_values() -> dict[sp.Symbol, sp.Expr]:
    """alpha_i = m_i/(mu l), j_i = J_i/(mu l^3), a/l, d/l in the parameters of ``p``."""
    l, mu = P["probe.length"], P["probe.mass_per_length"]
    return {
        alpha1: P["tug.mass"] / (mu * l),
        j1: P["tug.inertia"] / (mu * l**3),
        alpha2: P["debris.mass"] / (mu * l),
        j2: P["debris.inertia"] / (mu * l**3),
        a_rel: P["tug.probe_offset"] / l,
        d_rel: P["nozzle.throat_distance"] / l,
    }


# ---------------------------------------------------------------------------------------------
# Hamilton's principle: end forces and tip mass matrix
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class EndTerms:
    """Boundary terms of Hamilton's principle, in dimensional end values.

    ``Q[k]`` is the generalised end force conjugate to u_k = (eta(0), eta'(0), eta(l), eta'(l))
    in terms of the symbols ``shear0 = eta'''(0)``, ``moment0 = eta''(0)`` (and at l);
    ``M_tip`` the tip bodies' mass matrix in u.
    """

    Q: sp.Matrix
    M_tip: sp.Matrix
    shear: tuple[sp.Symbol, sp.Symbol]
    curvature: tuple[sp.Symbol, sp.Symbol]


@lru_cache(maxsize=None)
def hamilton_end_terms() -> EndTerms:
    """Derive Q and M_tip, checking the integration by parts behind them."""
    xi, t = sp.symbols("xi t", real=True)
    EJ = P["probe.bending_stiffness"]
    eta = sp.Function("eta")(xi, t)
    v = sp.Function("v")(xi)  # virtual displacement d_eta
    # EJ eta'' v'' = EJ eta'''' v + d/dxi [EJ (eta'' v' - eta''' v)]: the variation of V is
    # int EJ eta'''' d_eta + [bracket]_0^l.
    bracket = EJ * (eta.diff(xi, 2) * v.diff(xi) - eta.diff(xi, 3) * v)
    identity = EJ * eta.diff(xi, 2) * v.diff(xi, 2) - EJ * eta.diff(xi, 4) * v - bracket.diff(xi)
    assert sp.expand(identity) == 0

    # End values: bracket(l) - bracket(0) as a linear form in the virtual end values.
    k0, k1, s0, s1 = sp.symbols("curv0 curv1 shear0 shear1", real=True)
    du = sp.symbols("dw0 dth0 dw1 dth1", real=True)

    def at_end(curv, shear, dw, dth):
        return (bracket.subs(eta.diff(xi, 3), shear).subs(eta.diff(xi, 2), curv)
                .subs(v.diff(xi), dth).subs(v, dw))

    boundary = at_end(k1, s1, du[2], du[3]) - at_end(k0, s0, du[0], du[1])
    Q = sp.Matrix([sp.diff(boundary, d) for d in du])

    # Tip bodies: kinetic energy in the end velocities; M_tip is its Hessian.
    u_t = sp.symbols("w0_t th0_t w1_t th1_t", real=True)
    m1, J1, a = P["tug.mass"], P["tug.inertia"], P["tug.probe_offset"]
    m2, J2, d = P["debris.mass"], P["debris.inertia"], P["nozzle.throat_distance"]
    T_tip = (m1 * (u_t[0] - a * u_t[1]) ** 2 + J1 * u_t[1] ** 2
             + m2 * (u_t[2] + d * u_t[3]) ** 2 + J2 * u_t[3] ** 2) / 2
    M_tip = sp.hessian(T_tip, u_t)
    return EndTerms(Q=Q, M_tip=M_tip, shear=(s0, s1), curvature=(k0, k1))


@lru_cache(maxsize=None)
def tip_mass_matrix() -> sp.Matrix:
    """Mhat: M_tip scaled as the rows (forces l^3/EJ, moments l^2/EJ, rotations Phi_x = l eta').

    Derived from ``hamilton_end_terms`` and checked to depend on the dimensionless groups only.
    """
    ends = hamilton_end_terms()
    l, EJ, mu = P["probe.length"], P["probe.bending_stiffness"], P["probe.mass_per_length"]
    omega2 = Omega * EJ / (mu * l**4)
    # u = S u_x with u_x = (Phi(0), Phi_x(0), Phi(1), Phi_x(1)); rows scaled by R.
    S = sp.diag(1, 1 / l, 1, 1 / l)
    R = sp.diag(l**3 / EJ, l**2 / EJ, l**3 / EJ, l**2 / EJ)
    Mhat = sp.simplify(R * omega2 * ends.M_tip * S / Omega)
    m1, J1, a = P["tug.mass"], P["tug.inertia"], P["tug.probe_offset"]
    m2, J2, d = P["debris.mass"], P["debris.inertia"], P["nozzle.throat_distance"]
    l, mu = P["probe.length"], P["probe.mass_per_length"]
    Mhat = Mhat.subs({m1: alpha1 * mu * l, J1: j1 * mu * l**3, a: a_rel * l,
                      m2: alpha2 * mu * l, J2: j2 * mu * l**3, d: d_rel * l})
    Mhat = sp.simplify(Mhat)
    assert Mhat.free_symbols <= set(DIMENSIONLESS), Mhat.free_symbols
    assert Mhat == Mhat.T
    return Mhat


def end_force_rows() -> tuple[sp.Matrix, list[int]]:
    """Scaled Q as (coefficients, derivative orders): Q_k = sign_k Phi_x^(order_k)(end_k).

    Read off ``hamilton_end_terms``: (Phi_xxx(0), -Phi_xx(0), -Phi_xxx(1), Phi_xx(1)).
    """
    ends = hamilton_end_terms()
    s0, s1 = ends.shear
    k0, k1 = ends.curvature
    EJ = P["probe.bending_stiffness"]
    signs, orders = [], []
    for row, (shear, curv) in zip(ends.Q, [(s0, k0), (s0, k0), (s1, k1), (s1, k1)]):
        cs, ck = sp.simplify(row.coeff(shear) / EJ), sp.simplify(row.coeff(curv) / EJ)
        assert (cs == 0) != (ck == 0), row
        signs.append(cs if cs != 0 else ck)
        orders.append(3 if cs != 0 else 2)
    return sp.Matrix(signs), orders


# ---------------------------------------------------------------------------------------------
# Bases of solutions of Phi_xxxx = Omega Phi
# ---------------------------------------------------------------------------------------------

def paper_basis(at) -> list[sp.Expr]:
    """Eq. 10: cos, cosh, sin, sinh of lambda x (coefficients C1, C2, C3, C4)."""
    z = lam * at
    return [sp.cos(z), sp.cosh(z), sp.sin(z), sp.sinh(z)]


def exp_basis(at) -> list[sp.Expr]:
    """cos, sin, exp(-lambda x), exp(-lambda (1 - x)): every value is O(1) on [0, 1]."""
    return [sp.cos(lam * at), sp.sin(lam * at), sp.exp(-lam * at), sp.exp(-lam * (1 - at))]


def krylov_derivative(i: int, order: int, at, horner: bool = True) -> sp.Expr:
    """d^order/dx^order psi_i(x), term by term: sum_k Omega^k x^e / e!, e = 4k + i - 1 - order >= 0.

    Built directly (not with sp.diff, which is slow on the nested form), in Horner form in
    z = Omega x^4 for emission or as a plain sum for checks.
    """
    s = i - 1 - order
    k0 = 0 if s >= 0 else 1  # terms with a negative power of x vanish
    ks = range(k0, KRYLOV_TERMS)
    if not horner:
        return sp.Add(*[Omega**k * at ** (4 * k + s) / factorial(4 * k + s) for k in ks])
    z = Omega * at**4
    out = sp.S.Zero
    for k in reversed(ks):
        out = sp.Rational(1, factorial(4 * k + s)) + z * out
    return Omega**k0 * at ** (4 * k0 + s) * out


def krylov_series(i: int, z) -> sp.Expr:
    """P_i(z) = psi_i(1) = sum_{k < KRYLOV_TERMS} z^k / (4k + i - 1)!, in Horner form."""
    out = sp.S.Zero
    for k in range(KRYLOV_TERMS - 1, -1, -1):
        out = sp.Rational(1, factorial(4 * k + i - 1)) + z * out
    return out


def krylov_basis_derivatives(order: int, at=x) -> sp.Matrix:
    """(order+1) x 4: d^k psi_i/dx^k at ``at`` (valid for lambda x <= KRYLOV_LAMBDA_MAX)."""
    return sp.Matrix([[krylov_derivative(i, k, at) for i in range(1, 5)] for k in range(order + 1)])


def basis_derivatives(basis, order: int) -> sp.Matrix:
    """(order+1) x 4 matrix: d^k/dx^k of each basis function, k = 0..order."""
    return sp.Matrix([[sp.diff(f, x, k) for f in basis] for k in range(order + 1)])


def end_matrices(basis_fn) -> tuple[sp.Matrix, sp.Matrix]:
    """U (end values) and F (scaled end forces) of each basis function, 4 x 4 each."""
    signs, orders = end_force_rows()
    funcs = basis_fn(x)
    U_rows, F_rows = [], []
    for k, end in enumerate((0, 0, 1, 1)):
        der = 0 if k % 2 == 0 else 1
        U_rows.append([sp.diff(f, x, der).subs(x, end) for f in funcs])
        F_rows.append([signs[k] * sp.diff(f, x, orders[k]).subs(x, end) for f in funcs])
    return sp.Matrix(U_rows), sp.Matrix(F_rows)


# ---------------------------------------------------------------------------------------------
# The eqs. 5-6 (paper) convention
# ---------------------------------------------------------------------------------------------

def paper_conditions() -> sp.Matrix:
    """Eqs. 5-6 as printed, as rows (lhs - rhs) in the order (shear 0, moment 0, shear l, moment l).

    (d2eta/dxi2 = -beta_i1 d3eta/dxi dt2,  d3eta/dxi3 = beta_i2 d2eta/dt2) at both ends, with
    beta_i1 = J_i/EJ, beta_i2 = m_i/EJ (eqs. 7-8), for eta = Phi(xi) cos(omega t), scaled like
    the physical rows and expressed in the dimensionless groups.
    Returned as the 4 x 4 "tip matrix" Mp such that the rows are  G c - Omega Mp U c  with G the
    plain (unsigned) derivatives (Phi_xxx(0), Phi_xx(0), Phi_xxx(1), Phi_xx(1)).
    """
    l, EJ, mu = P["probe.length"], P["probe.bending_stiffness"], P["probe.mass_per_length"]
    omega2 = Omega * EJ / (mu * l**4)
    rows = []
    for end, (m, J) in enumerate([(P["tug.mass"], P["tug.inertia"]), (P["debris.mass"], P["debris.inertia"])]):
        beta1, beta2 = J / EJ, m / EJ
        # eta''' = beta2 eta_tt -> Phi'''/1 = -beta2 omega^2 Phi; scaled by l^3 (Phi_xxx = l^3 Phi''').
        w, th = sp.symbols(f"U{2 * end} U{2 * end + 1}")  # Phi(end), Phi_x(end)
        shear_rhs = sp.simplify(l**3 * (-beta2 * omega2) * w / Omega)
        # eta'' = -beta1 eta'_xtt -> Phi'' = +beta1 omega^2 Phi'; Phi_xx = l^2 Phi'', Phi' = Phi_x/l.
        moment_rhs = sp.simplify(l**2 * (beta1 * omega2) * th / l / Omega)
        rows.append([shear_rhs, moment_rhs])
    subs = {P["tug.mass"]: alpha1 * mu * l, P["tug.inertia"]: j1 * mu * l**3,
            P["debris.mass"]: alpha2 * mu * l, P["debris.inertia"]: j2 * mu * l**3}
    Us = sp.symbols("U0 U1 U2 U3")
    Mp = sp.zeros(4, 4)
    for end in (0, 1):
        shear_rhs, moment_rhs = (sp.simplify(e.subs(subs)) for e in rows[end])
        for col, U in enumerate(Us):
            Mp[2 * end, col] = shear_rhs.coeff(U)
            Mp[2 * end + 1, col] = moment_rhs.coeff(U)
    assert Mp.free_symbols <= set(DIMENSIONLESS)
    return Mp


def boundary_rows(convention: str, basis_fn) -> sp.Matrix:
    """The 4 x 4 boundary matrix B(lambda) in a basis: B c = 0 for a mode.

    physical: F - Omega Mhat U (rows: shear 0, moment 0, shear l, moment l, with the signs of Q);
    paper:    G - Omega Mp U, eqs. 5-6 rearranged (G the unsigned derivatives).
    """
    U, F = end_matrices(basis_fn)
    if convention == "physical":
        return F - Omega * tip_mass_matrix() * U
    if convention == "paper":
        signs, _ = end_force_rows()
        G = sp.diag(*[1 / s for s in signs]) * F  # undo the signs of Q: plain derivatives
        return G - Omega * paper_conditions() * U
    raise ValueError(f"convention must be one of {CONVENTIONS}, not {convention!r}")


# ---------------------------------------------------------------------------------------------
# The paper's reduction (eqs. 13-20, 23-24) and the deflated Krylov reduction
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Reduction:
    """Solve the tug-end rows for the first two coefficients, substitute into the debris-end rows.

    (c1, c2) = G (c3, c4)       [eqs. 13-14 in the paper basis]
    a (c3, c4) = 0              [eqs. 15-19], det a = 0 [eq. 20]
    c4 = -c3 a11/a12            [eq. 24]
    """

    G: sp.Matrix
    a: sp.Matrix
    det: sp.Expr
    shape_coefficients: sp.Matrix  # (C1, C2, C3, C4) with C3 = 1, via eq. 24


def paper_reduction(convention: str) -> Reduction:
    B = boundary_rows(convention, paper_basis)
    # Tug-end rows: B[0:2, 0:2] (c1, c2) + B[0:2, 2:4] (c3, c4) = 0.
    # A 2x2 solve in closed form (no simplification: the common denominator is det B[0:2, 0:2]).
    G = -B[0:2, 0:2].adjugate() * B[0:2, 2:4] / B[0:2, 0:2].det()
    G = G.applyfunc(sp.factor_terms)
    a = (B[2:4, 0:2] * G + B[2:4, 2:4]).applyfunc(sp.factor_terms)
    det = a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
    c34 = sp.Matrix([1, -a[0, 0] / a[0, 1]])
    coeffs = sp.Matrix([*(G * c34), *c34])
    return Reduction(G=G, a=a, det=det, shape_coefficients=coeffs)


@dataclass(frozen=True)
class KrylovReduction:
    """(A3, A4) = Omega E (A1, A2); R (A1, A2) = 0 with R = (debris-end rows)/Omega."""

    E: sp.Matrix
    R: sp.Matrix
    det: sp.Expr
    P: tuple[sp.Symbol, ...]  # P_i(Omega) = psi_i(1), kept symbolic here


def krylov_reduction(convention: str) -> KrylovReduction:
    """Deflate the rigid-body roots: see the module docstring."""
    Ps = sp.symbols("P1:5", real=True)

    # psi_i and derivatives at x = 0 (exactly e_{i}) and x = 1 via psi_1' = Omega psi_4, psi_k' = psi_{k-1}.
    def deriv_at_one(order):
        vals = list(Ps)
        for _ in range(order):
            vals = [Omega * vals[3], vals[0], vals[1], vals[2]]
        return vals

    # U, F of the Krylov basis with the end values exact (symbolic P_i at x = 1).
    signs, orders = end_force_rows()
    at0 = [[1 if i == k else 0 for i in range(4)] for k in range(4)]  # d^k psi_i(0) = delta_{i,k}
    U = sp.Matrix([at0[0], at0[1], deriv_at_one(0), deriv_at_one(1)])
    F = sp.Matrix([[signs[k] * v for v in (at0[orders[k]] if k < 2 else deriv_at_one(orders[k]))]
                   for k in range(4)])
    if convention == "physical":
        B = F - Omega * tip_mass_matrix() * U
    elif convention == "paper":
        G = sp.diag(*[1 / s for s in signs]) * F
        B = G - Omega * paper_conditions() * U
    else:
        raise ValueError(f"convention must be one of {CONVENTIONS}, not {convention!r}")
    # Tug-end rows: B[0:2, 2:4] is a signed permutation (psi_3, psi_4 give the curvature and
    # shear at 0), B[0:2, 0:2] = O(Omega).
    Bc = B[0:2, 2:4]
    assert all(e.is_number for e in Bc) and Bc.det() != 0
    E = sp.expand(-Bc.inv() * B[0:2, 0:2] / Omega)
    assert all(_min_power(e) >= 0 for e in E)
    rows = B[2:4, 0:2] + B[2:4, 2:4] * E * Omega
    R = sp.Matrix(2, 2, lambda i, j: sp.expand(sp.expand(rows[i, j]) / Omega))
    # Every term carried a factor Omega: no negative power of lambda is left.
    assert all(_min_power(e) >= 0 for e in R)
    det = R[0, 0] * R[1, 1] - R[0, 1] * R[1, 0]  # not expanded: R's entries are shared by CSE
    return KrylovReduction(E=E, R=R, det=det, P=Ps)


def _min_power(expr: sp.Expr) -> int:
    """Lowest power of lambda among the terms of an expanded expression."""
    return min((t.as_coeff_exponent(lam)[1] for t in sp.Add.make_args(sp.expand(expr))), default=0)


def krylov_values() -> dict[sp.Symbol, sp.Expr]:
    """P_i = psi_i(1) as the truncated series in Omega."""
    return {sp.Symbol(f"P{i}", real=True): krylov_series(i, Omega) for i in range(1, 5)}


def field_equation_check() -> None:
    """Every basis function solves Phi_xxxx = Omega Phi (eq. 4 with eq. 12); Krylov to truncation."""
    for basis in (paper_basis(x), exp_basis(x)):
        for f in basis:
            assert sp.expand(sp.diff(f, x, 4) - Omega * f) == 0
    for i in range(1, 5):
        psi = krylov_derivative(i, 0, x, horner=False)
        residual = sp.expand(krylov_derivative(i, 4, x, horner=False) - Omega * psi)
        # the term-by-term derivatives are consistent, and only the truncation term survives
        assert sp.expand(sp.diff(psi, x, 4) - krylov_derivative(i, 4, x, horner=False)) == 0
        last = 4 * (KRYLOV_TERMS - 1) + i - 1
        assert residual == -Omega**KRYLOV_TERMS * x**last / factorial(last), (i, residual)
        for order in range(4):  # the Horner form is the same polynomial
            assert sp.expand(krylov_derivative(i, order, x) - krylov_derivative(i, order, x, horner=False)) == 0
