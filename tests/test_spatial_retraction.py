"""The spatial retraction model (casadock.model.spatial_retraction): Lagrange's identities of the
driven chain, its planar restriction against the planar retraction model, the torsion family
against the continuum, the damping per family by its measured decay, and the latch."""

from __future__ import annotations

import dataclasses

import casadi as ca
import numpy as np
import pytest

from casadock.analyse.torsion import torsional_frequencies
from casadock.drive import Manoeuvre, Profile, constant_rate_profile
from casadock.model import retraction_model, retraction_parameters
from casadock.model.damping import eigenproblem
from casadock.model.spatial_retraction import FAMILIES, family_energies, planar_state_in_space, spatial_retraction_model
from casadock.params import ParameterError, presets
from casadock.simulate import simulate_retraction
from casadock.simulate.spatial_retraction import simulate_spatial_retraction
from casadock.studies.latched import initial_state


def _scenario(links: int, **probe):
    sc = presets.paper_long()
    return dataclasses.replace(sc, probe=dataclasses.replace(sc.probe, links=links, **probe))


def _random_state(model, rng, length=8.0):
    L = model.layout
    x = model.straight_state(length)
    x[L.alpha] = 0.1 * rng.standard_normal(3 * model.links)
    q = rng.standard_normal(4)
    x[L.q_tug] = q / np.linalg.norm(q)
    x[L.r_tug] = rng.standard_normal(3)
    x[L.omega_tug] = 0.1 * rng.standard_normal(3)
    x[L.v_tug] = rng.standard_normal(3)
    x[L.alpha_dot] = 0.3 * rng.standard_normal(3 * model.links)
    x[L.rate], x[L.acceleration] = -0.2, 0.05
    return x


def _rates(model, p):
    """d/dt of T + V, of the linear and of the angular momentum along the ODE, and the power
    balance's other side F l' + tau . omega - P_d, as functions of (x, u)."""
    x, u = ca.SX.sym("x", model.nx), ca.SX.sym("u", 4)
    xdot, power, dissipation = model.ode(x, u, p)
    T, V = model.energy(x, p)
    linear, angular = model.momentum(x, p)
    return ca.Function("rates", [x, u], [ca.jtimes(T + V, x, xdot), power - dissipation, ca.jtimes(linear, x, xdot),
                                         ca.jtimes(angular, x, xdot)])


def _tug_rotation(q):
    w, v = q[0], q[1:]
    V = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + 2 * (w * V + V @ V) / (q @ q)


@pytest.mark.parametrize("links", [2, 3])
def test_energy_balance_and_momenta_hold_identically(links):
    """At random states and controls, d(T + V)/dt = F l' + tau . omega - P_d with F the l-row of
    Lagrange's equations (differentiated from T apart from the articulated-body algorithm),
    dp/dt = 0 and dH/dt = R_tug tau: a wrong term in the sliding joints or the growing bodies'
    Euler-Poincare bias breaks them by O(1)."""
    model = spatial_retraction_model(links)
    p = model.parameter_vector(_scenario(links))
    rates = _rates(model, p)
    rng = np.random.default_rng(links)
    for _ in range(3):
        x = _random_state(model, rng)
        u = np.r_[0.3, 20 * rng.standard_normal(3)]
        dE, balance, dp, dH = (np.asarray(v).ravel() for v in rates(x, u))
        assert abs(dE[0] - balance[0]) < 1e-8 * (abs(dE[0]) + 1e3), (dE, balance)
        assert np.abs(dp).max() < 1e-7
        torque_world = _tug_rotation(x[model.layout.q_tug]) @ u[1:]
        np.testing.assert_allclose(dH, torque_world, atol=1e-6)


def test_rigid_motion_has_no_vibration_energy():
    """A rigid spin of the straight probe about the system's centre of mass: E_vib = 0, and
    each family's modal energy is 0."""
    model = spatial_retraction_model(2)
    p = model.parameter_vector(_scenario(2))
    L = model.layout
    x = model.straight_state(7.0)
    omega = np.array([0.05, -0.1, 0.2])
    # the centre of mass on the probe's axis: the tug's centre moves at omega x (r_tug - G)
    names = model.parameter_names
    m1, md, mu, Ltot = (p[names.index(k)] for k in ("tug.mass", "debris.mass", "probe.mass_per_length", "probe.length"))
    a, dt = p[names.index("tug.probe_offset")], p[names.index("nozzle.throat_distance")]
    l = 7.0
    parts = [(m1, 0.0), (mu * (Ltot - l), a), (mu * l, a + l / 2), (md, a + l + dt)]
    mass = sum(m for m, _ in parts)
    centre = sum(m * s for m, s in parts) / mass
    x[L.omega_tug] = omega
    x[L.v_tug] = np.cross(omega, -np.array([centre, 0, 0]))
    assert abs(float(model.vibration_energy(x, p))) < 1e-9
    assert np.abs(family_energies(model, p, x[None])).max() < 1e-9


def _restriction(links: int, manoeuvre: Manoeuvre, profile: Profile, tolerance: float = 1e-8):
    sc = _scenario(links)
    planar = retraction_model(links)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, manoeuvre, "latched")
    model = spatial_retraction_model(links)
    ps = model.parameter_vector(sc)
    xs = planar_state_in_space(model, planar, xp)
    assert abs(float(model.vibration_energy(xs, ps)) / float(planar.vibration_energy(xp[:planar.nq], xp[planar.nq:2 * planar.nq], pp)) - 1) < 1e-12
    tol = dict(reltol=tolerance, abstol=tolerance)
    return simulate_retraction(planar, pp, xp, profile, **tol), simulate_spatial_retraction(model, ps, xs, profile.in_space(), **tol)


def test_planar_restriction_short():
    """From the planar latched start, a short reel-in with a torque about z: the spatial model's
    run is the planar model's (E_vib, work, dissipation, force), and nothing leaves the plane."""
    man = Manoeuvre(10.0, 9.5, 8.0, 40, ramp=2.0)
    base = constant_rate_profile(man)
    torque = 20 * np.sin(np.linspace(0, np.pi, man.intervals))
    planar, spatial = _restriction(3, man, Profile(man.duration, base.jerk, torque), tolerance=1e-10)
    for name in ("final_vibration_energy_J", "actuator_work_J", "dissipated_energy_J", "peak_actuator_force_N"):
        a, b = getattr(planar.summary, name), getattr(spatial.summary, name)
        assert abs(b / a - 1) < 1e-6, (name, a, b)
    np.testing.assert_allclose(spatial.vibration_energy, planar.vibration_energy, rtol=1e-6)
    L = spatial_retraction_model(3).layout
    assert np.abs(spatial.x[:, L.alpha][:, 0::3]).max() < 1e-12 and np.abs(spatial.x[:, L.alpha][:, 1::3]).max() < 1e-12
    assert spatial.family_energy[:, :1].max() < 1e-12 and spatial.family_energy[:, 2].max() < 1e-12


@pytest.mark.slow
def test_planar_restriction_of_the_default_retraction():
    """The default constant-rate retraction (10 -> 5 m in 60 s) from the planar latched start, n = 3:
    E_vib(T) and the energy balance agree with the planar model's to 1e-6 (both runs at 1e-10)."""
    man = Manoeuvre()
    planar, spatial = _restriction(3, man, constant_rate_profile(man), tolerance=1e-10)
    assert abs(spatial.summary.final_vibration_energy_J / planar.summary.final_vibration_energy_J - 1) < 1e-6
    for res in (planar, spatial):
        assert res.summary.energy_balance_error_J < 1e-6 * res.summary.dissipated_energy_J


def test_torsion_family_converges_to_the_continuum():
    """The chain's first torsional frequencies (its torsion family's linearisation) against the
    continuum shaft between the tug and the welded debris (casadock.analyse.torsion), on a
    shaft heavy enough in torsion (rho J_p = 0.5 kg m) for its own inertia to count: the first
    mode's error falls as 1/n (each link's polar inertia turns with its root-side joint, a
    lumping shifted h/2 towards the debris), the next two as 1/n^2."""
    errors = []
    for n in (4, 8):
        sc = _scenario(n, polar_inertia_per_length=0.5)
        exact = torsional_frequencies(sc, 8.0, 3)
        model = spatial_retraction_model(n)
        M, K = model.family_blocks(model.parameter_vector(sc), 8.0)["torsion"]
        errors.append(np.abs(np.sqrt(eigenproblem(M, K)[0][1:4]) / exact - 1))
    rate = errors[0] / errors[1]
    assert 1.8 < rate[0] < 2.2 and np.all((3.5 < rate[1:]) & (rate[1:] < 4.5)), rate
    assert errors[1][0] < 2e-3


@pytest.mark.parametrize("family, ratio", [("torsion", 0.03), ("bending_y", 0.02)])
def test_each_family_decays_at_its_damping_ratio(family, ratio):
    """A pure first mode of one family at a held length: its modal energy decays as
    exp(-2 zeta omega t) with zeta the family's ratio (probe.torsional_damping_ratio for
    torsion, probe.damping_ratio for bending), and the other families stay at rest."""
    links = 3
    sc = _scenario(links, damping_ratio=0.02, torsional_damping_ratio=0.03)
    model = spatial_retraction_model(links)
    p = model.parameter_vector(sc)
    length = 8.0
    M, K = model.family_blocks(p, length)[family]
    w2, V, Lc = eigenproblem(M, K)
    rigid = M.shape[0] - links
    shape, omega = np.linalg.solve(Lc.T, V)[:, rigid], np.sqrt(w2[rigid])
    x0 = model.straight_state(length)
    velocities = np.zeros(len(model.layout.velocities))
    velocities[model.layout.family(family)] = 0.1 * shape  # E = 0.005 J in the mode
    x0[model.layout.velocities] = velocities
    hold = Profile(2 * 2 * np.pi / omega, np.zeros(20), np.zeros((20, 3)))  # two periods
    run = simulate_spatial_retraction(model, p, x0, hold, substeps=1, reltol=1e-10, abstol=1e-10, peak_step=0.05)
    k = FAMILIES.index(family)
    E = run.family_energy[:, k]
    measured = -np.log(E[-1] / E[0]) / (2 * omega * run.family_t[-1])
    assert abs(measured / ratio - 1) < 0.02, measured
    others = np.delete(run.family_energy, k, axis=1)
    assert others.max() < 1e-9 * E[0]


def test_the_torque_must_be_about_three_axes():
    model = spatial_retraction_model(2)
    p = model.parameter_vector(_scenario(2))
    planar_profile = Profile(1.0, np.zeros(10), np.zeros(10))
    with pytest.raises(ParameterError, match=r"three axes.*\(10, 3\).*in_space"):
        simulate_spatial_retraction(model, p, model.straight_state(8.0), planar_profile)
    assert planar_profile.in_space().torque.shape == (10, 3)


@pytest.mark.parametrize("flags, message", [
    (["--strategy", "mpc"], "--strategy mpc with --model spatial"),
    (["--strategy", "optimal", "--links", "10"], "probe.links (--links) = 10 with the spatial optimal strategy"),
    (["--strategy", "constant", "--start", "mode"], "--start mode with --model spatial"),
    (["--strategy", "constant", "--ensemble", "4"], "--ensemble with --model spatial"),
])
def test_cli_names_what_the_spatial_retraction_does_not_fly(flags, message, capsys):
    from casadock.cli import main

    assert main(["retract", "--model", "spatial", *flags]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_the_planar_retraction_refuses_the_torsional_ratio(capsys):
    from casadock.cli import main

    assert main(["retract", "--strategy", "constant", "--set", "probe.torsional_damping_ratio=0.02"]) == 2
    assert "spatial model only" in capsys.readouterr().err


@pytest.mark.slow
def test_cli_spatial_retraction_json_and_out(tmp_path, capsys):
    """``retract --model spatial --json``: the planar keys and E_vib by family, which sum to
    about E_vib (the split is linear); --out writes both histories, the figure and metadata."""
    from casadock.cli import main

    assert main(["retract", "--model", "spatial", "--strategy", "constant", "--links", "2", "--duration", "20",
                 "--to", "8", "--set", "initial.offset_z=0.5", "--json", "--out", str(tmp_path)]) == 0
    import json

    out = json.loads(capsys.readouterr().out)
    for key in ("final_vibration_energy_J", "constant_rate_final_vibration_energy_J", "peak_mid_acceleration_m_s2",
                "energy_balance_error_J", "initial_vibration_energy_J", "provenance"):
        assert key in out
    families = out["final_vibration_energy_by_family_J"]
    assert set(families) == {"bending_y", "bending_z", "torsion"}
    assert families["bending_y"] > 0 and families["torsion"] > 0
    assert abs(sum(families.values()) / out["final_vibration_energy_J"] - 1) < 0.05
    assert set(out["provenance"]["generated_models"]) == {"spatial_retraction", "spatial_docking"}
    assert sorted(p.name for p in tmp_path.iterdir()) == ["metadata.json", "retraction_spatial.png",
                                                        "retraction_spatial_constant.csv",
                                                        "retraction_spatial_families.csv"]


@pytest.mark.slow
def test_planar_restriction_of_the_optimal_rate_and_torque_plan():
    """The planar model's optimal rate + torque plan (n = 3), flown on both models from the planar
    latched start: E_vib(T) and the energy balance agree to 1e-6."""
    from casadock.ocp import ControlProblem
    from casadock.studies import retract

    sc = _scenario(3)
    study = retract(sc, Manoeuvre(), strategy="optimal", problem=ControlProblem(torque=True))
    assert study.solution.success
    profile = study.solution.profile
    assert np.abs(profile.torque).max() > 1.0  # the plan does use the torque
    planar, spatial = _restriction(3, Manoeuvre(), profile, tolerance=1e-10)
    assert abs(spatial.summary.final_vibration_energy_J / planar.summary.final_vibration_energy_J - 1) < 1e-6
    assert abs(spatial.summary.actuator_work_J / planar.summary.actuator_work_J - 1) < 1e-6
    for res in (planar, spatial):
        assert res.summary.energy_balance_error_J < 1e-6 * res.summary.dissipated_energy_J


@pytest.mark.slow
def test_the_latch_keeps_the_linear_momentum_and_the_plane():
    """The spatial latch of the spatial docking (n = 3): linear momentum kept exactly, a planar
    docking latched into a planar state, its E_vib(0) the planar latch's to the docking
    stages' agreement; out of the plane (offset_z = 0.5 m) every family carries energy."""
    from casadock.model.latch import spatial_latched_state
    from casadock.model.spatial import spatial_model
    from casadock.simulate import SimulationOptions
    from casadock.simulate.spatial_docking import simulate_spatial_docking

    model = spatial_retraction_model(3)
    dock = spatial_model(3)
    for offset_z in (0.0, 0.5):
        sc = _scenario(3)
        sc = dataclasses.replace(sc, initial=dataclasses.replace(sc.initial, offset_z=offset_z))
        docking = simulate_spatial_docking(sc, SimulationOptions(compiled=True))
        assert docking.docked
        pd, p = dock.parameter_vector(sc), model.parameter_vector(sc)
        x = spatial_latched_state(model, p, dock, pd, docking.x[-1])
        before = np.asarray(dock.momentum(docking.x[-1], pd)[0]).ravel()
        after = np.asarray(model.momentum(x, p)[0]).ravel()
        np.testing.assert_allclose(after, before, rtol=0, atol=1e-10 * np.abs(before).max())
        families = family_energies(model, p, x[None])[0]
        if offset_z == 0:
            L = model.layout
            assert np.abs(x[L.alpha][0::3]).max() < 1e-12 and np.abs(x[L.alpha][1::3]).max() < 1e-12
            assert families[0] < 1e-12 and families[2] < 1e-12
            planar = retraction_model(3)
            xp = initial_state(sc, planar, Manoeuvre(), "latched")
            e_planar = float(planar.vibration_energy(xp[:planar.nq], xp[planar.nq:2 * planar.nq],
                                                     retraction_parameters(planar, sc)))
            assert abs(float(model.vibration_energy(x, p)) / e_planar - 1) < 1e-4
        else:
            assert np.all(families > 1e-4)


@pytest.mark.slow
def test_retraction_animation_draws_the_run(tmp_path):
    from PIL import Image

    from casadock.report.scene3d import retraction_animation
    from casadock.studies.spatial_retraction import retract_spatial

    sc = _scenario(2)
    study = retract_spatial(sc, Manoeuvre(10.0, 9.0, 10.0, 50))
    path = retraction_animation(study.baseline, sc, tmp_path / "r.gif", frames=3)
    assert Image.open(path).n_frames == 3


def test_the_family_split_is_the_planar_chains_modal_projection():
    """At the planar latched state (n = 3), bending about z carries the planar chain's linear
    modal energy about the straight probe along the tug's axis, computed from the planar model's
    own modes (casadock.model.chain_modes, as docs/retraction_latched.py does), and the other
    families nothing."""
    import math

    from casadock.model import chain_modes, linearised

    links = 3
    sc = _scenario(links)
    planar = retraction_model(links)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, Manoeuvre(), "latched")
    nq = planar.nq
    M, _, free = linearised(planar, pp, 10.0)
    omega, S = chain_modes(planar, pp, 10.0)
    q, qd = xp[:nq], xp[nq:2 * nq]
    th = q[planar.chain.index("theta_tug")]
    c, s = math.cos(th), math.sin(th)
    angles = [k for k in free if planar.chain.coordinates[k].startswith(("theta", "phi"))]
    delta = np.zeros(nq)
    delta[angles] = q[angles] - th
    rate = qd.copy()
    rate[0:2] = np.array([[c, s], [-s, c]]) @ qd[0:2]
    eta, eta_dot = S.T @ M @ delta[free], S.T @ M @ rate[free]
    expected = 0.5 * float(eta_dot @ eta_dot + (omega * eta) @ (omega * eta))
    model = spatial_retraction_model(links)
    families = family_energies(model, model.parameter_vector(sc), planar_state_in_space(model, planar, xp)[None])[0]
    assert abs(families[1] / expected - 1) < 1e-9 and families[0] == 0 and families[2] == 0


def _stepped(links: int):
    from pathlib import Path

    from casadock.params import load_scenario

    sc = load_scenario(Path(__file__).resolve().parents[1] / "examples" / "stepped.toml")
    return dataclasses.replace(sc, probe=dataclasses.replace(sc.probe, links=links))


def test_a_profiled_probe_keeps_the_identities():
    """The stepped probe of examples/stepped.toml (its links' values and their d/dl from
    casadock.model.profile_links): the energy balance and both momenta hold identically at
    random states whose lengths put the links' ends across its steps."""
    from casadock.model.spatial_retraction import scenario_model

    sc = _stepped(3)
    model = scenario_model(sc)
    p = model.parameter_vector(sc)
    rates = _rates(model, p)
    rng = np.random.default_rng(7)
    for length in (9.2, 6.95, 4.4):
        x = _random_state(model, rng, length)
        u = np.r_[0.3, 20 * rng.standard_normal(3)]
        dE, balance, dp, dH = (np.asarray(v).ravel() for v in rates(x, u))
        assert abs(dE[0] - balance[0]) < 1e-8 * (abs(dE[0]) + 1e3), (length, dE, balance)
        assert np.abs(dp).max() < 1e-7
        np.testing.assert_allclose(dH, _tug_rotation(x[model.layout.q_tug]) @ u[1:], atol=1e-6)


@pytest.mark.slow
def test_planar_restriction_of_a_profiled_probe():
    """The stepped probe reeled in at the constant rate, 10 -> 7 m in 30 s, from the planar profiled
    model's latched state (n = 3): the spatial model, its links from casadock.model.profile_links, against the
    planar profiled retraction chain (derivation/profiled_retraction.py), two derivations of the
    same probe: E_vib(T) and the work to 1e-6."""
    from casadock.model import scenario_retraction_model
    from casadock.model.spatial_retraction import scenario_model

    sc = _stepped(3)
    man = Manoeuvre(10.0, 7.0, 30.0, 100)  # link 3's root end crosses the step at 3 m, the root the one at 7 m
    planar = scenario_retraction_model(sc)
    pp = retraction_parameters(planar, sc)
    xp = initial_state(sc, planar, man, "latched")
    model = scenario_model(sc)
    ps = model.parameter_vector(sc)
    xs = planar_state_in_space(model, planar, xp)
    profile = constant_rate_profile(man)
    tol = dict(reltol=1e-10, abstol=1e-10)
    a = simulate_retraction(planar, pp, xp, profile, **tol)
    b = simulate_spatial_retraction(model, ps, xs, profile.in_space(), **tol)
    for name in ("final_vibration_energy_J", "actuator_work_J", "dissipated_energy_J"):
        x, y = getattr(a.summary, name), getattr(b.summary, name)
        assert abs(y / x - 1) < 1e-6, (name, x, y)
