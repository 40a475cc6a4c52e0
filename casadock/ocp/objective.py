"""The retraction OCP's objective as a list of terms.

Each term is one share of the objective, of one of three kinds, and says how large its weight
is; the transcription (casadock.ocp.transcription) builds from the same list both the
interval's objective share f_k and its exact Hessian block, so a new term is one new class:

* ``point``: an integrand g(q, q', q'') integrated over each interval by the collocation
  quadrature, h sum_j B_j g(q_j, q'_j, q''_j). Its curvature joins the equations of motion's
  at the points (one Hessian per point in (q, q', q''), mapped to the interval's variables).
* ``control``: a function g(u) of the interval's controls u = (jerk[, torque]), times h.
* ``end``: a function g(q, q') of the state at the end of the last interval, once.

A term's weight is a number of the interval constants c, so changing it re-solves the same
NLP; :meth:`Term.weight` gives it from the problem (casadock.ocp.ControlProblem), the
objective's time scale T [s] and energy scale E_ref [J] (the constant-rate profile's E_vib(T))
and the drive's bounds.

The default objective (:data:`OBJECTIVE`), dimensionless:

    E_vib(T) / E_ref + w_int / T int_0^T E_vib dt / E_ref + w_jerk / T int_0^T (j / J)^2 dt
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import casadi as ca

KINDS = ("point", "control", "end")


@dataclass(frozen=True)
class Term:
    """One share of the objective (module docstring)."""

    kind: ClassVar[str]

    def expression(self, model, p, *state):
        """g of the kind's arguments: (q, q', q'') for ``point``, u for ``control``, (q, q')
        for ``end``; ``p`` the model's parameters (SX)."""
        raise NotImplementedError

    def weight(self, problem, duration: float, energy: float, bounds) -> float:
        """The term's weight: its coefficient over the objective's scales (module docstring)."""
        raise NotImplementedError


@dataclass(frozen=True)
class FinalVibration(Term):
    """E_vib(T) / E_ref: the ratio to the constant-rate profile the study reports."""

    kind: ClassVar[str] = "end"

    def expression(self, model, p, q, qd):
        return model.vibration_energy(q, qd, p)

    def weight(self, problem, duration, energy, bounds):
        return 1.0 / energy


@dataclass(frozen=True)
class VibrationIntegral(Term):
    """w_int / T int_0^T E_vib dt / E_ref: the time-averaged vibration, so that the optimum
    damps early rather than only at T (``problem.integral_weight``)."""

    kind: ClassVar[str] = "point"

    def expression(self, model, p, q, qd, qdd):
        return model.vibration_energy(q, qd, p)

    def weight(self, problem, duration, energy, bounds):
        return problem.integral_weight / duration / energy


@dataclass(frozen=True)
class JerkEffort(Term):
    """w_jerk / T int_0^T (j / J)^2 dt: the mean squared jerk over its bound J, which keeps
    the profile smooth (``problem.jerk_weight``)."""

    kind: ClassVar[str] = "control"

    def expression(self, model, p, u):
        return u[0] ** 2

    def weight(self, problem, duration, energy, bounds):
        return problem.jerk_weight / duration / bounds.jerk**2


#: the objective of casadock's retraction OCP; the interval constants hold the weights in this order
OBJECTIVE: tuple[Term, ...] = (VibrationIntegral(), JerkEffort(), FinalVibration())


def weights(terms, problem, duration: float, energy: float, bounds) -> tuple[float, ...]:
    """The ``terms``' weights, in their order (:meth:`Term.weight`)."""
    return tuple(float(t.weight(problem, duration, energy, bounds)) for t in terms)


def check_terms(terms) -> None:
    """TypeError unless ``terms`` is a non-empty sequence of :class:`Term` of known kinds."""
    if not terms or not all(isinstance(t, Term) and t.kind in KINDS for t in terms):
        raise TypeError(f"the objective must be Term instances of the kinds {', '.join(KINDS)}, not {terms!r}")


def share(terms, model, p, w: ca.SX, h, B, points, u, end, last) -> ca.SX:
    """One interval's objective share: sum over ``terms`` of weight_t times the term's
    quadrature over the ``points`` (q_j, q'_j, q''_j), h g(u), or ``last`` g(q_e, q'_e)."""
    f = 0
    for t, w_t in zip(terms, ca.vertsplit(w)):
        if t.kind == "point":
            f += w_t * sum(h * B[j] * t.expression(model, p, *pt) for j, pt in enumerate(points))
        elif t.kind == "control":
            f += w_t * h * t.expression(model, p, u)
        else:
            f += last * w_t * t.expression(model, p, *end)
    return f
