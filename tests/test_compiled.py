"""casadock.model.compiled: the OCP's interval functions compiled to C agree with CasADi's
interpreted ones, are compiled once and reused from the cache, and without a compiler the OCP
falls back to the interpreted functions."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import casadi as ca
import numpy as np
import pytest
from casadock.model import retraction_model
from casadock.model import compiled
from casadock.model.compiled import compile_functions, compiler
from casadock.ocp.objective import OBJECTIVE, Term
from casadock.ocp.transcription import interval_functions



def _constants(model, rng, size):
    """Random interval constants (parameters, damping series, h, weights, row scales) whose
    damping series spans the lengths [0.5, 2] m, so that its polynomials stay moderate."""
    c = rng.uniform(0.5, 2.0, size)
    n_gen = len(model.chain.parameter_names)
    c[n_gen:n_gen + 2] = (0.5, 2.0)
    return c


@pytest.fixture(scope="module")
def functions():
    model = retraction_model(2)
    return (interval_functions(model, 1, "legendre", True, False, None),
            interval_functions(model, 1, "legendre", True, True, None), model)


@pytest.mark.skipif(compiler() is None, reason="no C compiler on this machine")
def test_compiled_functions_agree_with_interpreted(functions):
    interpreted, compiled, model = functions
    assert all(getattr(compiled, k).class_name() == "External" for k in ("fg", "grad", "jac", "hess"))
    nv, ng = interpreted.nv, interpreted.ng
    rng = np.random.default_rng(1)
    c = _constants(model, rng, interpreted.hess.size1_in(4))
    for _ in range(3):
        v, lam = rng.normal(size=nv), rng.normal(size=ng)
        pairs = [("fg", (v, 1.0, c)), ("grad", (v, 1.0, c)), ("jac", (v, c)), ("hess", (v, 1.0, 0.7, lam, c))]
        for name, args in pairs:
            ref, comp = getattr(interpreted, name), getattr(compiled, name)
            for k in range(ref.n_out()):
                a, b = (np.asarray(f.call(list(args))[k]) for f in (ref, comp))
                assert ref.sparsity_out(k) == comp.sparsity_out(k)
                np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12 * max(1.0, np.abs(a).max()))


@pytest.mark.parametrize("links,degree,scheme,torque", [(2, 1, "legendre", True), (3, 2, "radau", False)])
def test_structured_hessian_is_casadis_hessian_of_the_lagrangian(links, degree, scheme, torque):
    """The interval Hessian assembled from the points', the controls' and the end's curvature
    equals CasADi's own Hessian of sigma f + lambda' g, taken on the composed expressions."""
    model = retraction_model(links)
    _assert_hessian_is_casadis(model, interval_functions(model, degree, scheme, torque, False, None), seed=2)


def _assert_hessian_is_casadis(model, fn, seed: int) -> None:
    """fn.hess against CasADi's Hessian of sigma f + lambda' g of fn.fg, at random points."""
    nv, ng = fn.nv, fn.ng
    v, last, sigma = ca.SX.sym("v", nv), ca.SX.sym("last"), ca.SX.sym("sigma")
    lam, c = ca.SX.sym("lam", ng), ca.SX.sym("c", fn.hess.size1_in(4))
    f, g = fn.fg(v, last, c)
    reference = ca.Function("reference", [v, last, sigma, lam, c], [ca.triu(ca.hessian(sigma * f + ca.dot(lam, g), v)[0])])
    rng = np.random.default_rng(seed)
    for _ in range(3):
        args = [rng.normal(size=nv), 1.0, 0.7, rng.normal(size=ng), _constants(model, rng, c.numel())]
        a, b = np.asarray(reference(*args)), np.asarray(fn.hess(*args))
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-10 * np.abs(a).max())


@pytest.mark.skipif(compiler() is None, reason="no C compiler on this machine")
def test_compiled_once_then_from_the_cache(functions):
    interpreted = functions[0]
    blocks = [interpreted.grad, interpreted.jac]
    messages = []
    compile_functions(blocks, "-O1", messages.append)  # compiled here or by an earlier test
    messages.clear()
    again = compile_functions(blocks, "-O1", messages.append)
    assert messages == [] and [f.class_name() for f in again] == ["External", "External"]


def test_without_a_compiler_the_ocp_interprets(monkeypatch):
    monkeypatch.setattr(compiled, "compiler", lambda: None)
    with pytest.raises(RuntimeError, match="no C compiler"):
        compile_functions([], "-O1")
    messages = []
    fn = interval_functions(retraction_model(2), 1, "legendre", False, True, messages.append)
    assert fn.hess.class_name() == "SXFunction" and "interpreted" in messages[0]


@dataclass(frozen=True)
class _TorqueEffort(Term):
    """A term the objective does not have: the mean squared torque, to show that a new term is
    one class (its value and its Hessian come from the same expression)."""

    kind: ClassVar[str] = "control"

    def expression(self, model, p, u):
        return u[1] ** 2

    def weight(self, options, duration, energy, bounds):
        return 1e-3 / duration / bounds.torque**2


@dataclass(frozen=True)
class _MidAcceleration(Term):
    """Another: the integral of the squared mid-probe acceleration, a point term."""

    kind: ClassVar[str] = "point"

    def expression(self, model, p, q, qd, qdd):
        return model.mid_acceleration(q, qd, qdd, p) ** 2

    def weight(self, options, duration, energy, bounds):
        return 1e-4 / duration


def test_a_new_objective_term_is_one_class():
    """Terms added to the objective enter f_k as their weighted expressions, and the structured
    Hessian still equals CasADi's Hessian of sigma f + lambda' g."""
    model = retraction_model(2)
    terms = OBJECTIVE + (_TorqueEffort(), _MidAcceleration())
    fn = interval_functions(model, 2, "legendre", True, False, None, terms)
    base = interval_functions(model, 2, "legendre", True, False, None)
    _assert_hessian_is_casadis(model, fn, seed=3)
    nv = fn.nv
    rng = np.random.default_rng(4)
    nc_base = base.hess.size1_in(4)
    for _ in range(3):
        vv = rng.normal(size=nv)
        cc = _constants(model, rng, fn.hess.size1_in(4))
        # with the two new weights zero, f_k is the default objective's
        n_p = model.n_parameters
        zeroed = np.r_[cc[:n_p + 4], 0.0, 0.0, cc[n_p + 6:]]
        shared = np.r_[cc[:n_p + 4], cc[n_p + 6:]]
        assert len(shared) == nc_base
        f_new = float(fn.fg(vv, 1.0, zeroed)[0])
        f_old = float(base.fg(vv, 1.0, shared)[0])
        assert f_new == pytest.approx(f_old, rel=1e-12)
        # and the torque term adds weight * h * u_torque^2 (u = v[-nx - 2:-nx])
        with_torque = np.r_[cc[:n_p + 4], 2.0, 0.0, cc[n_p + 6:]]
        h, u_torque = cc[n_p], vv[nv - model.nx - 1]
        assert float(fn.fg(vv, 1.0, with_torque)[0]) - f_new == pytest.approx(2.0 * h * u_torque**2, rel=1e-9)
