"""The boundary problems of a probe of varying cross-section (bending and torsion), in SymPy.

Bending. A beam 0 <= xi <= l from the tug (xi = 0) to the debris (xi = l), bending stiffness
EJ(xi) and mass per length mu(xi), with the tip bodies of derivation/boundary.py welded to its
ends (the tug's centre ``a`` behind the root, the debris centre ``d`` beyond the tip, the
physical convention). Hamilton's principle with T = 1/2 int mu eta_t^2 + T_tip(u_t),
V = 1/2 int EJ eta''^2 and u = (eta(0), eta'(0), eta(l), eta'(l)): by the identity

    EJ eta'' v'' = (EJ eta'')'' v + d/dxi [EJ eta'' v' - (EJ eta'')' v]

(checked below) the field equation and the four end conditions are

    (EJ eta'')'' + mu eta_tt = 0,      Q + M_tip u_tt = 0,
    Q = ((EJ eta'')'(0), -EJ eta''(0), -(EJ eta'')'(l), EJ eta''(l)),

which for a constant EJ are derivation/boundary.py's (checked). For harmonic motion
eta = Phi(xi) cos(omega t), (EJ Phi'')'' = mu omega^2 Phi, with these end conditions.

Torsion. A shaft with GJ(xi), rho J_p(xi) = iota(xi), the tug's axial inertia I1 at xi = 0 and
the debris' I2 at xi = l (derivation/torsion.py): GJ theta' v' = (GJ theta' v)' - (GJ theta')' v
gives (GJ theta')' = iota theta_tt, I1 theta_tt(0) = GJ theta'(0), I2 theta_tt(l) = -GJ theta'(l).

There is no closed form. The same principle, for harmonic motion, is the weak form

    int EJ Phi'' v'' dxi = omega^2 [int mu Phi v dxi + u_v^T M_tip u_Phi]   for every v,

whose end conditions are natural (the tip bodies are mass terms, no row carries omega^2), and
the generalised eigenproblem K c = omega^2 M c it gives in a finite basis is symmetric with
M > 0 and K >= 0: a real spectrum, no spurious root, every root found by one eigen-solve. The
basis is spectral (p-version): on each element [xi0, xi0 + h], t = (xi - xi0)/h, the cubic
Hermite functions of the end values (w0, w0', w1, w1') and BUBBLES functions h^2 b_j(t),
b_j'' = P_j(2t - 1) (Legendre), j = 2 .. BUBBLES + 1, which vanish with their slope at both
ends and are K-orthogonal to each other and to the Hermite functions where EJ is constant. The
elements are the profile's pieces (EJ, mu linear in xi on each), so the element matrices are
exact polynomial integrals, linear in the end values of EJ and mu:

    K_e = (EJ0 K_a + EJ1 K_b) / h^3,   M_e = h (mu0 M_a + mu1 M_b)

(the slopes scaled by h, the bubbles by h^2), and the error falls faster than any power of
the degree on each piece. Torsion the same with the linear functions of (theta0, theta1) and
h b_j(t), b_j' = P_j(2t - 1), j = 1 .. BUBBLES.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import boundary as bd
from .spatial import PS

#: Bubble functions per element (polynomial degree BUBBLES + 3 in bending, BUBBLES in torsion).
BUBBLES = 12

t = sp.Symbol("t", real=True)
h, EJ0, EJ1, mu0, mu1 = sp.symbols("h EJ0 EJ1 mu0 mu1", positive=True)
GJ0, GJ1, iota0, iota1 = sp.symbols("GJ0 GJ1 iota0 iota1", positive=True)


@dataclass(frozen=True)
class ProfiledEnds:
    """The end terms of the profiled beam: ``Q`` the generalised end forces in u (in terms of
    ``bending`` = (EJ eta'')' and ``moment`` = EJ eta'' at each end), ``M_tip`` the tip bodies'
    mass matrix in u (derivation/boundary.py's), ``field`` the field equation's left side."""

    Q: sp.Matrix
    M_tip: sp.Matrix
    field: sp.Expr


@lru_cache(maxsize=None)
def bending_ends() -> ProfiledEnds:
    """Derive the field equation and end forces of the profiled beam from Hamilton's principle,
    checking the integration by parts and that a constant EJ gives derivation/boundary.py's."""
    xi, time = sp.symbols("xi time", real=True)
    EJ = sp.Function("EJ")(xi)
    mu = sp.Function("mu")(xi)
    eta = sp.Function("eta")(xi, time)
    v = sp.Function("v")(xi)
    moment = EJ * eta.diff(xi, 2)
    bracket = moment * v.diff(xi) - moment.diff(xi) * v
    identity = EJ * eta.diff(xi, 2) * v.diff(xi, 2) - moment.diff(xi, 2) * v - bracket.diff(xi)
    assert sp.expand(identity) == 0
    field = moment.diff(xi, 2) + mu * eta.diff(time, 2)
    # the end values of the bracket as a linear form in the virtual end values
    b0, m0, b1, m1 = sp.symbols("bend0 moment0 bend1 moment1", real=True)
    du = sp.symbols("dw0 dth0 dw1 dth1", real=True)

    def at_end(bend, mom, dw, dth):
        return bracket.subs(moment.diff(xi), bend).subs(moment, mom).subs(v.diff(xi), dth).subs(v, dw)

    ends = at_end(b1, m1, du[2], du[3]) - at_end(b0, m0, du[0], du[1])
    Q = sp.Matrix([sp.diff(ends, d) for d in du])
    # constant EJ: (EJ eta'')' = EJ eta''', EJ eta'' -> derivation/boundary.py's Q
    uniform = bd.hamilton_end_terms()
    EJc = bd.P["probe.bending_stiffness"]
    (s0, s1), (k0, k1) = uniform.shear, uniform.curvature
    constant = Q.subs({b0: EJc * s0, b1: EJc * s1, m0: EJc * k0, m1: EJc * k1})
    assert sp.expand(constant - uniform.Q) == sp.zeros(4, 1)
    return ProfiledEnds(Q=Q, M_tip=uniform.M_tip, field=field)


@lru_cache(maxsize=None)
def torsion_ends() -> tuple[sp.Expr, sp.Matrix]:
    """The profiled shaft's field equation and its end bodies' inertia matrix in
    (theta(0), theta(l)), from Hamilton's principle (checked integration by parts)."""
    xi, time = sp.symbols("xi time", real=True)
    GJ = sp.Function("GJ")(xi)
    iota = sp.Function("iota")(xi)
    theta = sp.Function("theta")(xi, time)
    v = sp.Function("v")(xi)
    torque = GJ * theta.diff(xi)
    assert sp.expand(torque * v.diff(xi) - (torque * v).diff(xi) + torque.diff(xi) * v) == 0
    field = torque.diff(xi) - iota * theta.diff(time, 2)
    rates = sp.symbols("th0_t th1_t", real=True)
    T_ends = (PS["tug.axial_inertia"] * rates[0] ** 2 + PS["debris.axial_inertia"] * rates[1] ** 2) / 2
    return field, sp.hessian(T_ends, rates)


def _legendre(j: int) -> sp.Poly:
    """P_j(2t - 1), the Legendre polynomial on [0, 1]."""
    return sp.Poly(sp.legendre(j, 2 * t - 1), t)


def _integral(p: sp.Poly) -> sp.Poly:
    """int_0^t p."""
    return p.integrate()


def _at(p: sp.Poly, value) -> sp.Rational:
    return p.eval(value)


@lru_cache(maxsize=None)
def bending_shapes() -> tuple[sp.Poly, ...]:
    """The element's shape functions in t (unscaled): H1..H4 (value, slope at 0; value, slope
    at 1) and the bubbles b_j, b_j'' = P_j(2t - 1), b_j(0) = b_j'(0) = 0, j = 2..BUBBLES + 1."""
    hermite = [sp.Poly(e, t) for e in (2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2,
                                       t**3 - t**2)]
    bubbles = [_integral(_integral(_legendre(j))) for j in range(2, BUBBLES + 2)]
    for k, H in enumerate(hermite):
        ends = (_at(H, 0), _at(H.diff(t), 0), _at(H, 1), _at(H.diff(t), 1))
        assert ends == tuple(int(i == k) for i in range(4)), (k, ends)
    for b in bubbles:
        assert (_at(b, 0), _at(b.diff(t), 0), _at(b, 1), _at(b.diff(t), 1)) == (0, 0, 0, 0)
    return tuple(hermite + bubbles)


@lru_cache(maxsize=None)
def torsion_shapes() -> tuple[sp.Poly, ...]:
    """1 - t, t and the bubbles b_j, b_j' = P_j(2t - 1), b_j(0) = 0, j = 1..BUBBLES."""
    linear = [sp.Poly(1 - t, t), sp.Poly(t, t)]
    bubbles = [_integral(_legendre(j)) for j in range(1, BUBBLES + 1)]
    for b in bubbles:
        assert (_at(b, 0), _at(b, 1)) == (0, 0)
    return tuple(linear + bubbles)


def _gram(shapes, weight: sp.Poly) -> sp.Matrix:
    """int_0^1 weight f_i f_k dt, exactly."""
    n = len(shapes)
    out = sp.zeros(n, n)
    for i in range(n):
        for k in range(i, n):
            value = (weight * shapes[i] * shapes[k]).integrate()
            out[i, k] = out[k, i] = _at(value, 1) - _at(value, 0)
    return out


@lru_cache(maxsize=None)
def bending_element() -> tuple[sp.Matrix, sp.Matrix]:
    """K_e and M_e of one element (module docstring) in h, EJ0, EJ1, mu0, mu1, its degrees of
    freedom (w0, w0', w1, w1', c_2 .. c_{BUBBLES+1}) with w'' = sum c_j P_j inside."""
    shapes = bending_shapes()
    scale = sp.diag(1, h, 1, h, *([h**2] * BUBBLES))  # physical shape functions N = scale * shape
    second = [s.diff((t, 2)) for s in shapes]
    lo, hi = sp.Poly(1 - t, t), sp.Poly(t, t)
    K = scale * (EJ0 * _gram(second, lo) + EJ1 * _gram(second, hi)) * scale / h**4 * h
    M = scale * (mu0 * _gram(shapes, lo) + mu1 * _gram(shapes, hi)) * scale * h
    K, M = K.applyfunc(sp.expand), M.applyfunc(sp.expand)
    # rigid motions w = 1, w = xi store no energy; the bubbles are K-orthogonal at constant EJ
    uniform = K.subs(EJ1, EJ0)
    assert all(uniform[i, k] == 0 for i in range(4, K.rows) for k in range(K.cols) if k != i)
    for rigid in (sp.Matrix([1, 0, 1, 0] + [0] * BUBBLES), sp.Matrix([0, 1, h, 1] + [0] * BUBBLES)):
        assert (K * rigid).applyfunc(sp.expand) == sp.zeros(K.rows, 1)
    return K, M


@lru_cache(maxsize=None)
def torsion_element() -> tuple[sp.Matrix, sp.Matrix]:
    """K_e and M_e of one shaft element in h, GJ0, GJ1, iota0, iota1, its degrees of freedom
    (theta0, theta1, c_1 .. c_BUBBLES) with theta' = (theta1 - theta0)/h + sum c_j P_j."""
    shapes = torsion_shapes()
    scale = sp.diag(1, 1, *([h] * BUBBLES))
    first = [s.diff(t) for s in shapes]
    lo, hi = sp.Poly(1 - t, t), sp.Poly(t, t)
    K = scale * (GJ0 * _gram(first, lo) + GJ1 * _gram(first, hi)) * scale / h
    M = scale * (iota0 * _gram(shapes, lo) + iota1 * _gram(shapes, hi)) * scale * h
    K, M = K.applyfunc(sp.expand), M.applyfunc(sp.expand)
    rigid = sp.Matrix([1, 1] + [0] * BUBBLES)
    assert (K * rigid).applyfunc(sp.expand) == sp.zeros(K.rows, 1)
    return K, M
