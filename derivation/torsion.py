"""The probe's torsion between the tug and the debris: the continuum boundary problem, in SymPy.

A uniform shaft 0 <= xi <= l (torsional stiffness GJ, polar inertia per length iota = rho J_p)
carries the tug at xi = 0 (axial inertia I1 = ``tug.axial_inertia``) and the debris at xi = l
(its axial inertia I2 = ``debris.axial_inertia``: latched, the debris' axis lies along the
probe's). For the twist theta(xi, t), Hamilton's principle with

    T = 1/2 int iota theta_t^2 + 1/2 I1 theta_t(0)^2 + 1/2 I2 theta_t(l)^2,   V = 1/2 int GJ theta'^2

gives, integrating by parts in xi and t,

    iota theta_tt = GJ theta''  inside,   I1 theta_tt(0) = GJ theta'(0),   I2 theta_tt(l) = -GJ theta'(l).

For harmonic motion theta = Theta(x) cos(omega t), x = xi/l, lambda^2 = omega^2 iota l^2 / GJ and
beta_i = I_i / (iota l), Theta = A cos(lambda x) + B sin(lambda x), and the two end conditions,
scaled by l/GJ, are a 2x2 system in (A, B) whose determinant is -lambda^3 D(lambda),

    D(lambda) = (beta1 + beta2) cos(lambda) + (1 - beta1 beta2 lambda^2) sinc(lambda).

Each row carries a factor lambda of the scaling; the third is the rigid rotation of the whole
system about the probe's axis (lambda = 0). D(0) = 1 + beta1 + beta2 > 0, and the zeros of D on
lambda > 0 are exactly the elastic torsional frequencies, omega = lambda sqrt(GJ / iota) / l.
Checks: beta1 = beta2 = 0 gives the free-free shaft, sin(lambda) = 0; beta1, beta2 -> oo the
fixed-fixed one, sin(lambda) = 0; beta2 = 0 the shaft on the tug alone, tan(lambda) = -beta1 lambda.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from .spatial import PS

lam = sp.Symbol("lam", positive=True)
beta1, beta2 = sp.symbols("beta1 beta2", nonnegative=True)


@dataclass(frozen=True)
class TorsionProblem:
    """The end conditions' matrix in (A, B) (rows: the tug's end, the debris' end), its
    determinant divided by lambda^2, and the dimensionless end inertias in the parameters."""

    matrix: sp.Matrix
    reduced: sp.Expr
    inertias: dict


@lru_cache(maxsize=None)
def torsion_problem() -> TorsionProblem:
    """Derive the end conditions from Hamilton's principle and the reduced determinant,
    checking the integration by parts and the three limits of the module docstring."""
    xi, t = sp.symbols("xi t", real=True)
    GJ = PS["probe.torsional_stiffness"]
    theta = sp.Function("theta")(xi, t)
    v = sp.Function("v")(xi)  # the virtual twist
    # GJ theta' v' = d/dxi [GJ theta' v] - GJ theta'' v: the variation of V is
    # -int GJ theta'' v + [GJ theta' v]_0^l.
    bracket = GJ * theta.diff(xi) * v
    assert sp.expand(GJ * theta.diff(xi) * v.diff(xi) - bracket.diff(xi) + GJ * theta.diff(xi, 2) * v) == 0

    # End conditions for harmonic motion, scaled by l/GJ, in x = xi/l: at x = 0,
    # beta1 lambda^2 Theta(0) + Theta_x(0) = 0; at x = 1, beta2 lambda^2 Theta(1) - Theta_x(1) = 0.
    x = sp.Symbol("x", real=True)
    basis = (sp.cos(lam * x), sp.sin(lam * x))

    def row(end, beta, sign):
        return [(beta * lam**2 * f + sign * sp.diff(f, x)).subs(x, end) for f in basis]

    matrix = sp.Matrix([row(0, beta1, 1), row(1, beta2, -1)])
    det = sp.expand(matrix.det())
    reduced = (beta1 + beta2) * sp.cos(lam) + (1 - beta1 * beta2 * lam**2) * sp.sinc(lam)
    plain = reduced.subs(sp.sinc(lam), sp.sin(lam) / lam)  # lambda > 0
    assert sp.simplify(det + lam**3 * plain) == 0
    assert sp.simplify(reduced.subs({beta1: 0, beta2: 0}) - sp.sinc(lam)) == 0  # free-free
    eps = sp.Symbol("eps", positive=True)  # beta1 = beta2 = 1/eps -> oo: fixed-fixed, sin(lambda) = 0
    assert sp.simplify(sp.limit(eps**2 * plain.subs({beta1: 1 / eps, beta2: 1 / eps}), eps, 0)
                       + lam * sp.sin(lam)) == 0
    assert sp.simplify(plain.subs(beta2, 0) * lam - (beta1 * lam * sp.cos(lam) + sp.sin(lam))) == 0  # tan = -beta1 lambda

    l, iota = PS["probe.length"], PS["probe.polar_inertia_per_length"]
    inertias = {beta1: PS["tug.axial_inertia"] / (iota * l), beta2: PS["debris.axial_inertia"] / (iota * l)}
    return TorsionProblem(matrix, reduced, inertias)
