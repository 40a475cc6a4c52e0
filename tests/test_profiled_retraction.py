"""The planar retraction with a profiled probe (derivation/profiled_retraction.py,
casadock/model/profile_links.py): the derivation fed the uniform links is the uniform chain, a
one-link chain by Lagrange's equations by hand, the links' functions of l against
casadock.model.links at fixed lengths and their derivatives against differences, and the
simulated retraction's energy balance, momentum and uniform reproduction."""

from __future__ import annotations

import json

import numpy as np
import pytest
import sympy as sp

from casadock import presets
from casadock.drive import Manoeuvre
from casadock.model import retraction_parameters, scenario_retraction_model
from casadock.model.links import link_properties, stowed_mass
from casadock.model.profile_links import OUTPUTS, link_properties_of_length, profile_table

TAPER = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [950.0, 2850.0], "mass_per_length": [0.7, 1.3]}
#: two sections and a taper between, a step at 6.3 m from the tip
STEP = {"distance_from_tip": [0.0, 3.0, 6.3, 6.3, 10.0], "bending_stiffness": [950.0, 1100.0, 1300.0, 2850.0, 2500.0],
        "mass_per_length": [0.8, 0.85, 0.9, 1.33, 1.2]}
#: the uniform long probe given as a profile
UNIFORM = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [1900.0, 1900.0], "mass_per_length": [1.0, 1.0]}


def _scenario(profile, links=3, **values):
    return presets.paper_long().with_values({"probe.links": links, "probe.profile": profile, **values})


# ---- the derivation --------------------------------------------------------------------------

def _uniform_values(n, l):
    """The uniform chain's per-link values (derivation/profiled_retraction.py's docstring)."""
    from casadock.derivation.symbols import P

    mu, EJ, D, L = (P[k] for k in ("probe.mass_per_length", "probe.bending_stiffness", "probe.joint_damping",
                                   "probe.length"))
    h = l / n
    out = {sp.Symbol("m_stowed"): mu * (L - l), sp.Symbol("dm_stowed"): -mu}
    for i in range(1, n + 1):
        out.update({sp.Symbol(f"m_link_{i}"): mu * h, sp.Symbol(f"dm_link_{i}"): mu / n, sp.Symbol(f"c_link_{i}"): h / 2,
                    sp.Symbol(f"dc_link_{i}"): sp.Rational(1, 2 * n), sp.Symbol(f"ddc_link_{i}"): 0,
                    sp.Symbol(f"J_link_{i}"): mu * h**3 / 12, sp.Symbol(f"dJ_link_{i}"): mu * l**2 / (4 * n**3),
                    sp.Symbol(f"k_joint_{i}"): EJ / h, sp.Symbol(f"dk_joint_{i}"): -EJ * n / l**2,
                    sp.Symbol(f"d_joint_{i}"): D / h})
    return out


@pytest.mark.parametrize("links", [1, 2])
def test_the_uniform_links_give_the_uniform_retraction_chain(links):
    """Every expression of the profiled chain with the uniform links' values substituted is the
    uniform chain's (derivation/chain.py, configuration retraction), exactly."""
    from casadock.derivation import chain, profiled_retraction

    uniform, profiled = chain.derive("retraction", links), profiled_retraction.derive(links)
    values = _uniform_values(links, uniform.q[-1])
    for name in ("mass_matrix", "forces", "kinetic_energy", "elastic_energy", "momentum", "mass_properties",
                 "joint_moments", "mid_point", "tip_local"):
        a, b = (getattr(m, name) for m in (uniform, profiled))
        a, b = (e if isinstance(e, sp.MatrixBase) else sp.Matrix([e]) for e in (a, b))
        assert (a - b.xreplace(values)).applyfunc(sp.expand) == sp.zeros(*a.shape), name


@pytest.mark.slow
def test_one_link_by_lagrange():
    """The one-link profiled chain against Lagrange's equations written here with plain SymPy:
    m(l), c(l), J(l), k(l), m_s(l) undefined functions of l, T and V by hand, the equations
    M q'' = F read off d/dt dT/dqd - dT/dq + dV/dq = Q_damper."""
    from casadock.derivation import profiled_retraction
    from casadock.derivation.symbols import P

    model = profiled_retraction.derive(1)
    x, y, th, ph, l = model.q
    qd = model.qd
    t = sp.Symbol("t")
    m, c, J, k, ms = (sp.Function(nm)(l) for nm in ("m", "c", "J", "k", "ms"))
    d = sp.Symbol("d_joint_1")
    a, d_t = P["tug.probe_offset"], P["nozzle.throat_distance"]
    e = lambda ang: sp.Matrix([sp.cos(ang), sp.sin(ang)])  # noqa: E731
    root = sp.Matrix([x, y]) + a * e(th)
    bodies = [(P["tug.mass"], P["tug.inertia"], sp.Matrix([x, y]), th), (ms, 0, root, th),
              (m, J, root + c * e(ph), ph), (P["debris.mass"], P["debris.inertia"], root + (l + d_t) * e(ph), ph)]
    path = {s: sp.Function(s.name)(t) for s in model.q}
    speed = {sp.Derivative(path[s], t): v for s, v in zip(model.q, qd)}

    def rate(expr):
        return sp.diff(expr.subs(path), t).subs(speed).subs({path[s]: s for s in model.q})

    T = sum(mass * (rate(r).T * rate(r))[0] / 2 + inertia * rate(ang) ** 2 / 2 for mass, inertia, r, ang in bodies)
    V = k * (ph - th) ** 2 / 2
    Q = sp.Matrix([0, 0, d * (qd[3] - qd[2]), -d * (qd[3] - qd[2]), 0])
    dT = sp.Matrix([sp.diff(T, v) for v in qd])
    M = dT.jacobian(qd)
    F = -dT.jacobian(model.q) * sp.Matrix(qd) + sp.Matrix([sp.diff(T - V, s) for s in model.q]) + Q
    names = {m: "m_link_1", c: "c_link_1", J: "J_link_1", k: "k_joint_1", ms: "m_stowed"}
    stems = {"m_link_1": "dm_link_1", "c_link_1": "dc_link_1", "J_link_1": "dJ_link_1", "k_joint_1": "dk_joint_1",
             "m_stowed": "dm_stowed"}
    subs = {sp.Derivative(c, (l, 2)): sp.Symbol("ddc_link_1")}
    subs.update({sp.Derivative(f, l): sp.Symbol(stems[nm]) for f, nm in names.items()})
    subs.update({f: sp.Symbol(nm) for f, nm in names.items()})
    hand_M, hand_F = (A.subs(subs) for A in (M, F))
    diff = sp.Matrix.hstack(hand_M - model.mass_matrix, hand_F - model.forces)
    rng = np.random.default_rng(1)
    symbols = sorted(diff.free_symbols | set(model.mass_matrix.free_symbols) | set(model.forces.free_symbols), key=str)
    for _ in range(3):  # at random points, to 40 digits
        point = {s: sp.Rational(int(rng.integers(1, 10**6)), 10**6) * 3 for s in symbols}
        assert max(abs(sp.N(e.xreplace(point), 40)) for e in diff) < 1e-30


# ---- the links as functions of l ---------------------------------------------------------------

@pytest.mark.parametrize("profile", [None, TAPER, STEP], ids=["uniform", "taper", "step"])
def test_the_link_functions_are_the_links_at_every_length(profile):
    """link_properties_of_length(l) (the step kept, ramp 0) is casadock.model.links at each l to
    1e-12, and its d/dl (and the centre's d2/dl2) are its central differences', away from a
    station's crossing."""
    sc = _scenario(profile)
    for n in (1, 3):
        f = link_properties_of_length(sc, n, ramp=0.0)
        for l in (10.0, 9.37, 7.13, 5.07, 3.31):
            got = dict(zip(OUTPUTS, (np.asarray(v).ravel() for v in f(l))))
            ref = link_properties(sc, l, n)
            for name in ("mass", "centre", "inertia", "polar_inertia", "joint_stiffness", "torsional_stiffness"):
                np.testing.assert_allclose(got[name], getattr(ref, name), rtol=1e-12, err_msg=name)
            assert got["stowed_mass"][0] == pytest.approx(stowed_mass(sc, l), abs=1e-12)
            if l == 10.0:
                continue
            eps = 1e-6
            plus, minus = (dict(zip(OUTPUTS, (np.asarray(v).ravel() for v in f(l + s)))) for s in (eps, -eps))
            for name in ("mass", "centre", "inertia", "joint_stiffness", "torsional_stiffness", "stowed_mass", "centre_dl"):
                want = (plus[name] - minus[name]) / (2 * eps)
                deriv = "centre_dl2" if name == "centre_dl" else f"{name}_dl"
                np.testing.assert_allclose(got[deriv], want, rtol=1e-6, atol=1e-7 * np.abs(got[name]).max(), err_msg=name)


def test_a_step_is_ramped_over_ten_centimetres_and_keeps_the_mass():
    """The table's step is a linear ramp of 10 cm about the station, and the probe's mass is the
    profile's to the ramp's second order (the neighbouring pieces' slopes)."""
    sc = _scenario(STEP)
    exact, ramped = (link_properties_of_length(sc, 1, ramp=r) for r in (0.0, 0.1))
    m_exact, m_ramped = (float(f(10.0)[OUTPUTS.index("mass")]) for f in (exact, ramped))
    assert m_ramped == pytest.approx(m_exact, rel=1e-4) and m_ramped != m_exact
    table = profile_table(sc).reshape(-1, 10)
    assert any(abs(row[0] - 6.25) < 1e-12 and abs(row[1] - 6.35) < 1e-12 for row in table)
    # two steps 5 cm apart: each ramp takes half the piece between them, and they meet
    close = _scenario({"distance_from_tip": [0.0, 3.0, 3.0, 3.05, 3.05, 10.0], "bending_stiffness": [1e3] * 2 + [2e3] * 2
                       + [3e3] * 2, "mass_per_length": [0.5, 0.5, 1.0, 1.0, 1.2, 1.2]})
    table = profile_table(close).reshape(-1, 10)
    assert np.all(np.isfinite(table))
    ramps = [row[:2] for row in table if row[1] - row[0] > 1e-9][1:3]
    np.testing.assert_allclose(ramps, [[2.975, 3.025], [3.025, 3.075]], rtol=1e-14)
    masses = [float(link_properties_of_length(close, 1, ramp=r)(10.0)[OUTPUTS.index("mass")]) for r in (0.0, 0.1)]
    assert masses[1] == pytest.approx(masses[0], rel=1e-12)  # no slopes beside the ramps: the mass is kept exactly


# ---- the simulated retraction ---------------------------------------------------------------

def _mode_run(profile, links=2, tolerance=1e-10, **values):
    from casadock.studies import retract

    sc = _scenario(profile, links, **values)
    return retract(sc, Manoeuvre(9.0, 5.0, 30.0, 60), strategy="constant", start="mode", tolerance=tolerance)


@pytest.mark.slow
@pytest.mark.parametrize("profile", [TAPER, STEP], ids=["taper", "step"])
def test_the_profiled_retraction_balances_energy_and_conserves_momentum(profile):
    """Undamped, from a pure first mode at 9 m reeled in to 5 m: T + V_el changes by the
    actuator's work to the integrator's error, and the linear and angular momentum stay (no
    external force; the actuator is internal) through every station's crossing, the step's
    included (the ramp)."""
    run = _mode_run(profile, 3, **{"probe.damping_ratio": 0.0})
    r = run.baseline
    assert r.summary.dissipated_energy_J == 0.0
    assert r.summary.energy_balance_error_J < 1e-5 * abs(r.summary.actuator_work_J)
    drift = np.abs(r.momentum - r.momentum[0]).max(axis=0)
    scale = np.abs(r.momentum).max(axis=0) + 1.0
    assert np.all(drift < 1e-5 * scale), drift


@pytest.mark.slow
def test_a_uniform_profile_reproduces_the_uniform_retraction():
    """The uniform probe given as a profile (the profiled chain, its links from the table) gives
    the uniform chain's E_vib(T) from the same first-mode start to 1e-9 at a tight tolerance (the
    two differ in rounding only; at 1e-8 the integrator's own error is 1e-4 of E_vib)."""
    a, b = (_mode_run(p, 3, 1e-11).summary().constant_rate_final_vibration_energy_J for p in (None, UNIFORM))
    assert b == pytest.approx(a, rel=1e-9)


def test_the_damping_series_damps_the_profiled_chains_modes():
    """The structural damping fitted to the profiled chain gives its own elastic modes, at a
    length between the fit's nodes, the damping ratio of the scenario (1 %)."""
    from casadock.model import chain_modes
    from casadock.model.damping import series_upper, symmetric

    sc = _scenario(TAPER)
    model = scenario_retraction_model(sc)
    p = retraction_parameters(model, sc)
    n_gen = len(model.chain.parameter_names)
    for l in (9.1234, 6.789, 3.21):
        omega, S = chain_modes(model, p, l)
        c = np.asarray(series_upper(p[n_gen:], l, model.chain.links), float).ravel()
        B = model.chain.joints[:, model.free]
        C = B.T @ symmetric(c, model.chain.links, np.zeros((model.chain.links,) * 2)) @ B
        ratios = np.diag(S.T @ C @ S) / (2 * omega)
        np.testing.assert_allclose(ratios, 0.01, rtol=1e-4)
    uniform = presets.paper_long().with_values({"probe.links": 3})
    um = scenario_retraction_model(uniform)
    assert not np.allclose(chain_modes(model, p, 6.789)[0], chain_modes(um, retraction_parameters(um, uniform), 6.789)[0])


@pytest.mark.slow
def test_retract_runs_a_profile_and_mpc_refuses_it(capsys, tmp_path):
    """``casadock retract`` with a profile: the constant rate from the mode start runs the profiled
    chain (its generated module in the provenance); mpc refuses the profile in one line, exit 2."""
    from casadock.cli import main

    toml = tmp_path / "tapered.toml"
    toml.write_text("[probe]\nlinks = 2\n[probe.profile]\ndistance_from_tip = [0.0, 10.0]\n"
                    "bending_stiffness = [950.0, 2850.0]\nmass_per_length = [0.7, 1.3]\n")
    argv = ["retract", "--scenario", str(toml), "--strategy", "constant", "--start", "mode", "--from", "9",
            "--to", "7", "--duration", "20", "--intervals", "20", "--json"]
    assert main(argv) == 0
    got = json.loads(capsys.readouterr().out)
    assert "retraction_profiled_n2" in json.dumps(got["provenance"])
    assert got["constant_rate_final_vibration_energy_J"] > 0
    assert main(["retract", "--scenario", str(toml), "--strategy", "mpc"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "probe.profile" in err[0] and "mpc" in err[0]


@pytest.mark.slow  # its first run compiles the OCP's functions of the profiled chain (a minute)
def test_the_optimum_of_a_profiled_probe_beats_its_constant_rate_in_simulation():
    """The OCP on the profiled chain (its residual evaluates the links at each collocation
    point's length, a step's crossing among them): IPOPT converges, and the optimal profile,
    simulated with CVODES, leaves less vibration than the constant rate and the energy the
    collocation predicted (undamped, a first mode at 10 m, as tests/test_control.py does for the
    uniform probe)."""
    from casadock.studies import retract

    sc = _scenario(STEP, 2, **{"probe.damping_ratio": 0.0})
    s = retract(sc, Manoeuvre(duration=40.0, intervals=100), "optimal", "mode").summary()
    assert s.status == "Solve_Succeeded"
    assert s.optimisation.ratio_to_constant_rate < 0.8, s
    assert abs(s.optimisation.predicted_final_vibration_energy_J / s.final_vibration_energy_J - 1) < 0.02, s
