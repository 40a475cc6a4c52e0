"""Planar multibody kinematics in phasor form, and the equations of motion they give.

A planar vector is kept as a sum of terms ``c * e(alpha)`` with ``e(alpha) = (cos alpha,
sin alpha)``; a translation coordinate ``x`` is the term ``x * e(0)``. Dot and cross products
of such sums are ``c d cos(alpha - beta)`` and ``c d sin(beta - alpha)``, so the mass matrix
of a chain in absolute link angles comes out directly as a sum of ``cos(phi_i - phi_j)``
terms, with no trigonometric simplification needed. This keeps derivation cost O(n^2) in
expression size (the size of the mass matrix itself) and fast in wall time.

Equations of motion (Kane's form of Lagrange's equations, holonomic, scleronomic here):

    M(q) q'' = Q(q, q') - b(q, q'),
    M_kl = sum_bodies  m w_k . w_l + J  (d theta/d q_k)(d theta/d q_l),
    b_k  = sum_bodies  m w_k . (sum_ij  d w_i/d q_j  q'_i q'_j),

where ``w_k = d r/d q_k`` is the velocity Jacobian column of a body's centre of mass and
``theta`` its attitude angle (linear in q, so it adds no velocity-product term).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

Term = tuple[sp.Expr, sp.Expr]  # (coefficient, angle)

HALF_PI = sp.pi / 2


@dataclass(frozen=True)
class Vec:
    """A planar vector ``sum c_i e(alpha_i)``."""

    terms: tuple[Term, ...] = ()

    def __add__(self, other: "Vec") -> "Vec":
        return Vec(self.terms + other.terms)

    def __sub__(self, other: "Vec") -> "Vec":
        return self + other.scale(-1)

    def scale(self, k) -> "Vec":
        return Vec(tuple((k * c, a) for c, a in self.terms))

    def rotate(self, angle) -> "Vec":
        return Vec(tuple((c, a + angle) for c, a in self.terms))

    def diff(self, q: sp.Symbol) -> "Vec":
        """Partial derivative with respect to a coordinate: d(c e(a)) = dc e(a) + c da e(a+pi/2)."""
        out: list[Term] = []
        for c, a in self.terms:
            dc = sp.diff(c, q)
            da = sp.diff(a, q)
            if dc != 0:
                out.append((dc, a))
            if da != 0:
                out.append((c * da, a + HALF_PI))
        return Vec(tuple(out))

    def components(self) -> tuple[sp.Expr, sp.Expr]:
        return (
            sp.Add(*[c * sp.cos(a) for c, a in self.terms]),
            sp.Add(*[c * sp.sin(a) for c, a in self.terms]),
        )


def along(length, angle) -> Vec:
    """``length * e(angle)``."""
    return Vec(((sp.sympify(length), sp.sympify(angle)),))


def cartesian(x, y) -> Vec:
    return Vec(((sp.sympify(x), sp.S.Zero), (sp.sympify(y), HALF_PI)))


def dot(u: Vec, v: Vec) -> sp.Expr:
    return sp.Add(*[c * d * sp.cos(a - b) for c, a in u.terms for d, b in v.terms])


def cross(u: Vec, v: Vec) -> sp.Expr:
    """z-component of u x v."""
    return sp.Add(*[c * d * sp.sin(b - a) for c, a in u.terms for d, b in v.terms])


def project(u: Vec, angle) -> sp.Expr:
    """Component of u along e(angle)."""
    return dot(u, along(1, angle))


@dataclass(frozen=True)
class Body:
    """A rigid body of the plane: mass, inertia about its centre, centre position, attitude."""

    name: str
    mass: sp.Expr
    inertia: sp.Expr
    centre: Vec
    attitude: sp.Expr


@dataclass
class System:
    """Bodies over generalised coordinates ``q`` with speeds ``qd``."""

    q: list[sp.Symbol]
    qd: list[sp.Symbol]
    bodies: list[Body] = field(default_factory=list)

    def jacobian(self, r: Vec) -> list[Vec]:
        return [r.diff(qk) for qk in self.q]

    def velocity(self, r: Vec) -> Vec:
        v = Vec()
        for w, qdk in zip(self.jacobian(r), self.qd):
            v = v + w.scale(qdk)
        return v

    def mass_matrix(self) -> sp.Matrix:
        n = len(self.q)
        M = sp.zeros(n, n)
        for body in self.bodies:
            w = self.jacobian(body.centre)
            om = [sp.diff(body.attitude, qk) for qk in self.q]
            for k in range(n):
                for l in range(k, n):
                    term = body.mass * dot(w[k], w[l]) + body.inertia * om[k] * om[l]
                    if term != 0:
                        M[k, l] += term
        for k in range(n):
            for l in range(k):
                M[k, l] = M[l, k]
        return M

    def velocity_product_forces(self) -> sp.Matrix:
        """b(q, qd): the generalised inertia forces that do not multiply q''."""
        n = len(self.q)
        b = sp.zeros(n, 1)
        for body in self.bodies:
            w = self.jacobian(body.centre)
            bias = Vec()
            for i in range(n):
                for j in range(n):
                    dwij = w[i].diff(self.q[j])
                    if dwij.terms:
                        bias = bias + dwij.scale(self.qd[i] * self.qd[j])
            if not bias.terms:
                continue
            for k in range(n):
                if w[k].terms:
                    b[k] += body.mass * dot(w[k], bias)
        return b

    def kinetic_energy(self) -> sp.Expr:
        T = sp.S.Zero
        for body in self.bodies:
            v = self.velocity(body.centre)
            om = sum(sp.diff(body.attitude, qk) * qdk for qk, qdk in zip(self.q, self.qd))
            T += body.mass * dot(v, v) / 2 + body.inertia * om**2 / 2
        return T

    def momentum(self) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """Linear momentum (px, py) and angular momentum about the origin."""
        p = Vec()
        H = sp.S.Zero
        for body in self.bodies:
            v = self.velocity(body.centre)
            om = sum(sp.diff(body.attitude, qk) * qdk for qk, qdk in zip(self.q, self.qd))
            p = p + v.scale(body.mass)
            H += body.mass * cross(body.centre, v) + body.inertia * om
        px, py = p.components()
        return px, py, H

    def mass_properties(self) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
        """Total mass, centre of mass (x, y) and polar moment of inertia about the origin."""
        total = sp.Add(*[b.mass for b in self.bodies])
        first = Vec()
        polar = sp.S.Zero
        for body in self.bodies:
            first = first + body.centre.scale(body.mass)
            polar += body.mass * dot(body.centre, body.centre) + body.inertia
        gx, gy = first.components()
        return total, gx / total, gy / total, polar

    def generalised_force(self, potential: sp.Expr) -> sp.Matrix:
        return sp.Matrix([-sp.diff(potential, qk) for qk in self.q])
