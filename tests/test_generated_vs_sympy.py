"""Every function of the committed generated modules equals a direct ``sympy.lambdify`` of the
same expressions from ``derivation.chain.derive``, at random states and parameters.

The expressions are lambdified as they come out of the derivation (no CSE, no CasADi printer),
so this checks the code generator (printer, CSE, sparsity, output and argument order), not the
physics. The reference is evaluated with mpmath at 50 digits, i.e. exactly as far as double
precision can tell, so the tolerance only covers the generated code's own rounding: 1e-12
relative plus 1e-13 of the output's largest entry.

One exception, by the nature of the model, not of the code: the gap g is a difference of
O(10 m) lengths that comes out at 1e-6..1e-2 m, so any double-precision evaluation of it
(numpy-lambdified SymPy as well as the generated code; measured: both err by the same ~eps L)
carries an absolute error ~eps L, which the contact stiffness (up to 1e8 N/m) turns into
~1e-8 N. The gap and its rate always get that forward-error bound (16 eps L, 16 eps L |qd|)
as absolute tolerance; in contact states so do the normal force, the generalised forces
(16 eps L c_N, times the lever arm L) and the penalty energy; nothing else does.

The states include tips in contact with either nozzle wall between the throat and exit planes
(gap < 0), tips with gap < 0 beyond the throat or the exit plane, free tips, and separating
contacts whose damping clips the normal force to zero, with and without friction and contact
damping: every Piecewise and Max branch is exercised, and the test asserts that it is.
"""

from __future__ import annotations

import importlib

import mpmath
import numpy as np
import pytest
import sympy as sp

from casadock.derivation import chain
from casadock.derivation.symbols import PARAMETERS, parameter_vector

CASES = [("docking", 1), ("docking", 2), ("docking", 3), ("retraction", 2), ("retraction", 3)]
IDS = [f"{c}_n{n}" for c, n in CASES]
SAMPLES = 32
RTOL = 1e-12
ATOL_REL = 1e-13  # absolute tolerance, relative to the largest entry of the same output

NAMES = [par.name for par in PARAMETERS]


def expressions(m: chain.ChainModel) -> dict[str, dict[str, sp.Matrix]]:
    """Generated function -> output name -> the derivation's expression it must equal."""
    out = {
        "mass_matrix": {"M": m.mass_matrix},
        "forces": {"F": m.forces},
        "energy": {"kinetic": sp.Matrix([m.kinetic_energy]), "elastic": sp.Matrix([m.elastic_energy]),
                   "contact": sp.Matrix([m.contact_energy])},
        "momentum": {"linear": m.momentum[0:2, 0], "angular": m.momentum[2:3, 0]},
        "mass_properties": {"mass": m.mass_properties[0:1, 0], "centre": m.mass_properties[1:3, 0],
                            "polar_inertia": m.mass_properties[3:4, 0]},
        "tip": {"position": m.tip_local[0:2, 0], "velocity": m.tip_local[2:4, 0]},
        "joint_moments": {"moments": m.joint_moments},
        "mid_point": {"position": m.mid_point[0:2, 0], "velocity": m.mid_point[2:4, 0]},
    }
    if m.configuration == "docking":
        out["contact"] = {"gap": m.gap, "gap_rate": m.gap_rate, "normal_force": m.normal_force}
    return out


def _loguniform(rng, lo, hi):
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


def random_parameters(rng, k: int) -> dict[str, float]:
    """Physically valid parameters; damping, friction, tip radius and joint damping are zero in
    some draws and non-zero in others."""
    R_t = rng.uniform(0.05, 0.5)
    d_t = rng.uniform(0.0, 1.5)
    p = {
        "tug.mass": _loguniform(rng, 50, 500),
        "tug.inertia": _loguniform(rng, 20, 300),
        "tug.probe_offset": rng.uniform(0.0, 1.0),
        "probe.length": rng.uniform(2.0, 12.0),
        "probe.bending_stiffness": _loguniform(rng, 1e3, 5e4),
        "probe.mass_per_length": rng.uniform(0.3, 3.0),
        "probe.joint_damping": 0.0 if k % 3 == 0 else _loguniform(rng, 1.0, 1e3),
        "debris.mass": _loguniform(rng, 500, 3000),
        "debris.inertia": _loguniform(rng, 1e3, 5e3),
        "nozzle.exit_radius": R_t + rng.uniform(0.2, 1.5),
        "nozzle.throat_radius": R_t,
        "nozzle.exit_distance": d_t + rng.uniform(0.5, 2.5),
        "nozzle.throat_distance": d_t,
        "contact.stiffness": _loguniform(rng, 1e4, 1e8),
        "contact.damping": 0.0 if k % 2 == 0 else _loguniform(rng, 1e2, 1e6),
        "contact.friction": 0.0 if k % 4 == 0 else rng.uniform(0.05, 0.8),
        "contact.friction_velocity": _loguniform(rng, 1e-3, 0.1),
        "contact.tip_radius": 0.0 if k % 5 == 0 else rng.uniform(0.0, 0.05),
    }
    assert list(p) == NAMES
    return p


def _e(angle):
    return np.array([np.cos(angle), np.sin(angle)])


def random_state(rng, configuration: str, links: int, p: dict[str, float], k: int):
    """A random (q, qd); for docking, the debris is placed so that the tip is where the draw
    wants it relative to the nozzle (written here from the geometry of derivation/chain.py's docstring)."""
    nq = 3 + links + (3 if configuration == "docking" else 1)
    q = np.concatenate([rng.uniform(-3, 3, 2), rng.uniform(-np.pi, np.pi, 1),
                        rng.uniform(-np.pi, np.pi, 1) + rng.uniform(-0.4, 0.4, links)])
    qd = rng.uniform(-1.0, 1.0, nq)
    if configuration != "docking":  # the deployed length, a tenth to all of the probe
        return np.append(q, rng.uniform(0.1, 1.0) * p["probe.length"]), qd
    h = p["probe.length"] / links
    tip = q[0:2] + p["tug.probe_offset"] * _e(q[2]) + sum(h * _e(ph) for ph in q[3:3 + links])
    d_t, d_e = p["nozzle.throat_distance"], p["nozzle.exit_distance"]
    R_t, R_e = p["nozzle.throat_radius"], p["nozzle.exit_radius"]
    cos_a = (d_e - d_t) / np.hypot(d_e - d_t, R_e - R_t)
    r_tip = p["contact.tip_radius"]
    mode = k % 6
    if mode in (0, 1, 2, 3):  # contact between the planes, upper/lower wall
        s = rng.uniform(d_t, d_e)
        side = 1 if mode % 2 == 0 else -1
        g = -_loguniform(rng, 1e-6, 1e-2)
    elif mode == 4:  # gap < 0 but beyond the throat plane (even) or the exit plane (odd)
        s = rng.uniform(d_t - 0.5, d_t - 1e-3) if (k // 6) % 2 == 0 else rng.uniform(d_e + 1e-3, d_e + 0.5)
        side = 1 if (k // 12) % 2 == 0 else -1
        g = -_loguniform(rng, 1e-6, 1e-2)
    else:  # free: inside the nozzle, clear of the walls
        s = rng.uniform(d_t, d_e)
        side = 1
        g = rng.uniform(0.01, 0.04)
    radius = R_t + (s - d_t) * (R_e - R_t) / (d_e - d_t)
    zeta = side * (radius - (g + r_tip) / cos_a)
    th2 = rng.uniform(-np.pi, np.pi)
    centre = tip - s * _e(th2) - zeta * _e(th2 + np.pi / 2)
    q = np.concatenate([q, centre, [th2]])
    return q, qd


@pytest.fixture(scope="module", params=CASES, ids=IDS)
def case(request):
    configuration, links = request.param
    m = chain.derive(configuration, links)
    module = importlib.import_module(f"casadock.generated.{configuration}_n{links}")
    return configuration, links, m, module


def test_coordinates_and_parameters_match(case):
    configuration, links, m, module = case
    assert module.CONFIGURATION == configuration and module.LINKS == links
    assert [c for c, _ in module.COORDINATES] == [s.name for s in m.q]
    assert [u for _, u in module.COORDINATES] == list(m.coordinate_units)
    assert [n for n, _ in module.PARAMETERS] == NAMES
    wall = {"nozzle_wall"} if configuration == "docking" else set()  # of s, not of the state
    assert set(module.FUNCTIONS) == set(expressions(m)) | wall


EPS = np.finfo(float).eps


def _exact(fn, q, qd, pv) -> np.ndarray:
    """The mpmath-lambdified expression at 50 digits, rounded to double at the end."""
    mp = [[mpmath.mpf(float(v)) for v in a] for a in (q, qd, pv)]
    val = fn(*mp)
    if isinstance(val, mpmath.matrix):
        val = val.tolist()
    return np.array(val, dtype=object).astype(float)


def contact_noise(q, qd, p: dict[str, float], links: int) -> dict[str, float]:
    """Forward-error bounds of a double-precision evaluation of the contact outputs, set by
    the cancellation in the gap (see the module docstring)."""
    L = (1 + np.abs(q[0:2]).sum() + np.abs(q[-3:-1]).sum() + p["probe.length"]
         + p["tug.probe_offset"] + p["nozzle.exit_distance"] + p["nozzle.exit_radius"])
    V = (1 + np.abs(qd).sum()) * L
    force = 16 * EPS * (p["contact.stiffness"] * L + p["contact.damping"] * V)
    return {"gap": 16 * EPS * L, "gap_rate": 16 * EPS * V, "normal_force": force,
            "F": force * (1 + p["contact.friction"]) * L}


# the docking modules' lambdified functions take most of this file's time: the quick tier
# compares the retraction ones here (test_one_link_by_hand.py checks docking_n1 by hand)
@pytest.mark.parametrize("case", [pytest.param(c, marks=pytest.mark.slow) if c[0] == "docking" else c
                                  for c in CASES], ids=IDS, indirect=True)
def test_every_function_equals_lambdified_derivation(case):
    configuration, links, m, module = case
    q_sym, qd_sym, p_sym = list(m.q), list(m.qd), parameter_vector()
    rng = np.random.default_rng(1000 * links + len(configuration))
    draws = []
    for k in range(SAMPLES):
        p = random_parameters(rng, k)
        q, qd = random_state(rng, configuration, links, p, k)
        draws.append((q, qd, p, np.array([p[nm] for nm in NAMES])))
    mpmath.mp.dps = 50
    gap_fn = sp.lambdify([q_sym, qd_sym, p_sym], m.gap, modules="mpmath")
    s_fn = sp.lambdify([q_sym, qd_sym, p_sym], m.tip_local[0, 0], modules="mpmath")

    rate_fn = sp.lambdify([q_sym, qd_sym, p_sym], m.gap_rate, modules="mpmath")
    seen = set()  # the branches of the contact law that the draws reach

    def in_contact(q, qd, p, pv) -> bool:
        if configuration != "docking":
            return False
        s = float(s_fn(*[[mpmath.mpf(float(v)) for v in a] for a in (q, qd, pv)]))
        g, gd = _exact(gap_fn, q, qd, pv).ravel(), _exact(rate_fn, q, qd, pv).ravel()
        inside = p["nozzle.throat_distance"] <= s <= p["nozzle.exit_distance"]
        for side, wall in enumerate(("upper", "lower")):
            if g[side] >= 0:
                seen.add("free")
            elif not inside:
                seen.add("beyond throat" if s < p["nozzle.throat_distance"] else "beyond exit")
            elif -p["contact.stiffness"] * g[side] - p["contact.damping"] * gd[side] > 0:
                seen.add(f"pushing {wall}")
                seen.update({"with friction"} if p["contact.friction"] > 0 else set())
                seen.update({"with damping"} if p["contact.damping"] > 0 else set())
            else:
                seen.add("clipped by damping")
        return inside and bool(np.min(g) < 0)

    contact = [in_contact(q, qd, p, pv) for q, qd, p, pv in draws]
    if configuration == "docking":
        assert seen == {"free", "beyond throat", "beyond exit", "pushing upper", "pushing lower",
                        "with friction", "with damping", "clipped by damping"}, seen
    else:
        assert not any(contact)

    for fname, outputs in expressions(m).items():
        f = getattr(module, fname)()
        uses_qd = "qd" in f.name_in()
        assert f.name_in() == (["q", "qd", "p"] if uses_qd else ["q", "p"]), fname
        assert f.name_out() == list(outputs), fname
        for oname, expr in outputs.items():
            free = expr.free_symbols
            assert free <= set(q_sym) | set(qd_sym) | set(p_sym), (fname, oname, free)
            if not uses_qd:
                assert not (free & set(qd_sym)), (fname, oname)
            ref_fn = sp.lambdify([q_sym, qd_sym, p_sym], expr, modules="mpmath")
            for (q, qd, p, pv), touching in zip(draws, contact):
                args = {"q": q, "qd": qd, "p": pv} if uses_qd else {"q": q, "p": pv}
                got = np.array(f.call(args)[oname].full(), dtype=float)
                ref = _exact(ref_fn, q, qd, pv).reshape(expr.shape)
                assert got.shape == ref.shape, (fname, oname)
                assert np.all(np.isfinite(ref)), (fname, oname)
                tol = RTOL * np.abs(ref) + ATOL_REL * np.max(np.abs(ref))
                if fname == "contact" and oname in ("gap", "gap_rate"):  # always a cancellation
                    tol = tol + contact_noise(q, qd, p, links)[oname]
                if touching:
                    noise = contact_noise(q, qd, p, links)
                    if oname in ("F", "normal_force"):
                        tol = tol + noise[oname]
                    elif oname == "contact":  # 1/2 c_N g^2
                        tol = tol + p["contact.stiffness"] * np.max(np.abs(_exact(gap_fn, q, qd, pv))) * noise["gap"]
                err = np.abs(got - ref)
                assert np.all(err <= tol), (
                    f"{configuration}_n{links}.{fname}.{oname} at q={q.tolist()}, qd={qd.tolist()}, "
                    f"p={pv.tolist()}:\n generated {got.ravel().tolist()}\n sympy     {ref.ravel().tolist()}"
                    f"\n err/tol {(err / tol).ravel().tolist()}")


def test_the_nozzle_wall_equals_the_derivation():
    """``nozzle_wall(s, p)`` of a docking module against the derivation's cone
    (chain.nozzle_wall), inside the nozzle and on the cone extended beyond its planes."""
    m = chain.derive("docking", 1)
    module = importlib.import_module("casadock.generated.docking_n1")
    f = module.nozzle_wall()
    assert f.name_in() == ["s", "p"] and f.name_out() == ["radius", "tip_bound"]
    ref_fn = sp.lambdify([[chain.S_AXIAL], parameter_vector()], m.nozzle_wall, modules="mpmath")
    rng = np.random.default_rng(7)
    mpmath.mp.dps = 50
    for k in range(SAMPLES):
        p = random_parameters(rng, k)
        pv = np.array([p[nm] for nm in NAMES])
        s = rng.uniform(p["nozzle.throat_distance"] - 0.5, p["nozzle.exit_distance"] + 0.5)
        got = np.array([float(f(s, pv)[i]) for i in range(2)])
        ref = np.array(ref_fn([mpmath.mpf(s)], [mpmath.mpf(float(v)) for v in pv]).tolist(), dtype=float).ravel()
        np.testing.assert_allclose(got, ref, rtol=RTOL, atol=ATOL_REL * np.max(np.abs(ref)))
