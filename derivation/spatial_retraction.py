"""The spatial retraction model's own pieces (docs/spatial_retraction.md), derived
in SymPy; the joints, attitudes and springs are the spatial docking model's (derivation/spatial.py).

The retraction stage is the docking stage's tree with the tip welded in the throat: the debris
rides on link n, its centre ``nozzle.throat_distance`` beyond the tip along the link's axis.
The deployed length l is driven (casadock.drive) and, as in the planar model, every link is
h = l/n long and the stowed part of the probe rides at the root. Three things are new against
the docking stage, one builder each:

* **a sliding joint**: a link's outer joint sits h along its axis, so that joint's origin
  slides along the inner frame's x at o' = h' = l'/n. The outer frame's velocity relative to
  the inner one gains u = (0; o' R^T e_x) and its acceleration u's componentwise rate;
* **a growing body**: a link's mass, centre, inertia and polar inertia are functions of l, and
  so is where the welded debris sits on link n and how much probe is stowed on the tug. For a
  body whose centre sits at (c, 0, 0) in its frame and drifts along x at c', SymPy writes the
  kinetic energy

      T = m/2 |v_o + omega x c e_x + c' e_x|^2 + 1/2 omega^T diag(J_p, J, J) omega,

  and reads off its spatial inertia I = d^2T/dv^2 about the frame's origin, its momentum
  h = dT/dv = I v + (0; m c' e_x), and the bias of the Euler-Poincare equation
  f = I a + (v x* h + dh/dt at fixed v), dh/dt from the values' rates (m', c', J', J_p', c'');
* **the welded debris as a function of l**: its centre at h + d_throat on link n. The links'
  own values (mass, centre, inertia, polar inertia, springs) and the stowed probe's mass, with
  their d/dl, are the profile's integrals over each link as CasADi functions of l
  (casadock.model.profile_links: the uniform probe is a profile of one piece), so that one model
  serves the uniform probe and a profiled one, whose deployed part is always its tip part.

Why this is Lagrange's equations: T of every body is a function of its spatial velocity v and
of (l, l') alone, so the Euler-Poincare equations of a body with a time-dependent Lagrangian,
projected on the joints' motion subspaces by the articulated-body algorithm, are the r-rows of
Lagrange's equations with l(t) prescribed (the planar model's ṁ v w_k terms are the m' and c'
parts of dh/dt). The actuator's force is the l-row, d/dt(dT/dl') - dT/dl + dV/dl, which the
runtime differentiates from the same T; d(T + V)/dt = F l' + tau . omega - P_d then holds
identically (tested).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .spatial import PS, JointKinematics, vector


def _cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    return a.cross(b)


def force_cross(v: sp.Matrix, f: sp.Matrix) -> sp.Matrix:
    """v x* f: a motion vector acting on a force vector (moment; force)."""
    return sp.Matrix([*(_cross(v[:3, 0], f[:3, 0]) + _cross(v[3:, 0], f[3:, 0])), *_cross(v[:3, 0], f[3:, 0])])


# ---------------------------------------------------------------------------------------------
# Kinematics: the sliding joint
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SlidingJoint:
    """A probe joint whose origin slides along the inner frame's x at ``offset_rate`` o' [m/s]
    (``offset_acceleration`` o'' [m/s^2]): the outer frame's relative velocity gains
    ``velocity`` u = (0; o' R^T e_x) (outer frame), and ``bias`` is u's componentwise rate."""

    offset_rate: sp.Symbol
    offset_acceleration: sp.Symbol
    velocity: sp.Matrix
    bias: sp.Matrix


def sliding_joint(joint: JointKinematics) -> SlidingJoint:
    """u and du/dt = sum_k du/d(alpha_k) alpha_k' + du/do' o''; checked against the closed
    form (0; o'' R^T e_x - (S alpha') x o' R^T e_x) (R^T turns at -S alpha' in the outer frame)."""
    od, odd = sp.symbols("o_dot o_ddot", real=True)
    axis = joint.rotation.T[:, 0]  # the inner frame's x in the outer frame
    linear = od * axis
    rate = sum((linear.diff(a) * ad for a, ad in zip(joint.alpha, joint.alpha_dot)), sp.zeros(3, 1)) + axis * odd
    closed = odd * axis - _cross(joint.rate_map * joint.alpha_dot, od * axis)
    assert sp.simplify(rate - closed) == sp.zeros(3, 1)
    return SlidingJoint(od, odd, sp.Matrix([0, 0, 0, *linear]), sp.Matrix([0, 0, 0, *sp.simplify(rate)]))


# ---------------------------------------------------------------------------------------------
# Inertia: the growing body
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class GrowingBody:
    """A body on a frame, centre at (c, 0, 0), inertia diag(J_p, J, J) about it, every value a
    function of time: its spatial inertia about the frame's origin [kg, kg m, kg m^2], momentum
    [kg m^2/s; kg m/s] and Euler-Poincare bias [N m; N] at the frame's spatial velocity v
    (frame coordinates), and its kinetic energy [J]."""

    velocity: sp.Matrix
    values: sp.Matrix  # (m, c, J, J_p)
    rates: sp.Matrix  # (m', c', J', J_p')
    centre_acceleration: sp.Symbol  # c''
    inertia: sp.Matrix
    momentum: sp.Matrix
    bias: sp.Matrix
    kinetic: sp.Expr


def growing_body() -> GrowingBody:
    """T as in the module docstring; I = d^2T/dv^2, h = dT/dv (so h - I v = (0; m c' e_x)
    follows), bias = v x* h + sum_s dh/ds s' over s = (m, c, J, J_p, c')."""
    w, vo = vector("omega"), vector("v")
    v = sp.Matrix([*w, *vo])
    m, c, J, Jp = sp.symbols("m c J J_p", real=True)
    md, cd, Jd, Jpd = sp.symbols("m_dot c_dot J_dot J_p_dot", real=True)
    cdd = sp.Symbol("c_ddot", real=True)
    ex = sp.Matrix([1, 0, 0])
    centre_velocity = vo + _cross(w, c * ex) + cd * ex
    T = sp.expand(m / 2 * centre_velocity.dot(centre_velocity) + (w.T * sp.diag(Jp, J, J) * w)[0] / 2)
    h = sp.Matrix([sp.diff(T, s) for s in v])
    I = sp.Matrix(6, 6, lambda i, j: sp.diff(h[i], v[j]))
    assert sp.expand(h - I * v - sp.Matrix([0, 0, 0, m * cd, 0, 0])) == sp.zeros(6, 1)
    dh = sum((h.diff(s) * r for s, r in zip((m, c, J, Jp, cd), (md, cd, Jd, Jpd, cdd))), sp.zeros(6, 1))
    bias = force_cross(v, h) + dh
    return GrowingBody(v, sp.Matrix([m, c, J, Jp]), sp.Matrix([md, cd, Jd, Jpd]), cdd, I, sp.expand(h),
                       bias.applyfunc(sp.expand), T)


# ---------------------------------------------------------------------------------------------
# The welded debris as a function of the links' length
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class LengthDependent:
    """A body's (or a joint's) values at a length, their slopes d/d(length) and the centre's
    curvature d^2c/d(length)^2, for the growing body's rates: s' = slope * length'."""

    length: sp.Symbol
    values: sp.Matrix
    slopes: sp.Matrix
    curvature: sp.Expr


def _of(length: sp.Symbol, values: list) -> LengthDependent:
    vals = sp.Matrix(values)
    return LengthDependent(length, vals, vals.diff(length), sp.diff(vals[1], length, 2))


def welded_debris() -> LengthDependent:
    """The debris welded on link n, its centre d_throat beyond the tip, as a function of the
    link's length h: (m_d, h + d_throat, J_d, J_d_axial) in link n's frame (its axis along
    the link: the tip at the throat, x = -d_throat in the debris' frame)."""
    h = sp.Symbol("h", positive=True)
    return _of(h, [PS["debris.mass"], h + PS["nozzle.throat_distance"], PS["debris.inertia"],
                   PS["debris.axial_inertia"]])


@dataclass(frozen=True)
class SpatialRetractionPieces:
    """Every expression the spatial retraction module emits (the runtime assembles them with
    the spatial docking module's joints, attitudes and springs)."""

    sliding: SlidingJoint
    body: GrowingBody
    debris: LengthDependent


def spatial_retraction(joint: JointKinematics) -> SpatialRetractionPieces:
    """The retraction configuration in three dimensions: the docking stage's joints (``joint``)
    sliding, every body growing, the debris welded on link n."""
    return SpatialRetractionPieces(sliding_joint(joint), growing_body(), welded_debris())

