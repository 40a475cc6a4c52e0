"""The planar docking chain with a profile (derivation/profiled.py): the uniform links reproduce
the uniform chain's docking, a tapered probe conserves what the equations conserve, and the
links' masses, centres, inertias and springs enter where a hand derivation puts them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from casadock import presets
from casadock.model import chain_model
from casadock.model.chain import PROFILED
from casadock.model.links import link_properties
from casadock.params import load_scenario
from casadock.simulate import SimulationOptions, simulate_docking
from casadock.simulate.contact_log import CONTACT_RESOLUTION
from casadock.simulate.docking import planar_docking

#: EJ and mu linear from the tip (950 N m^2, 0.7 kg/m) to the root (2850 N m^2, 1.3 kg/m): the
#: uniform long probe's mass, three times stiffer at the root than at the tip.
TAPER = {"distance_from_tip": [0.0, 10.0], "bending_stiffness": [950.0, 2850.0], "mass_per_length": [0.7, 1.3]}
WINDOW = SimulationOptions(time_limit=0.3)  # the approach and the first contacts (from 0.13 s)


def _tapered(links=3, **values):
    return presets.paper_long().with_values({"probe.links": links, "probe.profile": TAPER, **values})


@pytest.mark.slow
def test_uniform_links_reproduce_the_uniform_docking():
    """The profiled chain fed the uniform probe's links (mu h, h/2, mu h^3/12, EJ/h, D/h) is the
    uniform chain's equations summed in another order: a whole docking (two contacts, the tip
    offset 0.5 m) agrees to 1e-9 at the integration's tolerance 1e-12, and the contacts to the
    contact log's resolution. (Where the tip rattles, the default offset's five contacts, the
    bounces amplify a difference in the last bits, and the runs agree less closely.)"""
    sc = presets.paper_long().with_values({"probe.links": 3, "initial.offset": 0.5})
    options = SimulationOptions(reltol=1e-12, abstol=1e-12)
    uniform = planar_docking(sc, options, None, profiled=False)
    profiled = planar_docking(sc, options, None, profiled=True, links=link_properties(sc, sc.probe.length, 3))
    a, b = uniform.summary, profiled.summary
    assert a.outcome == b.outcome == "docked" and a.contacts == b.contacts >= 2
    for name in ("t_dock_s", "peak_tug_angular_acceleration_deg_s2", "peak_root_bending_moment_N_m",
                 "peak_contact_force_N"):
        assert getattr(b, name) == pytest.approx(getattr(a, name), rel=1e-9, abs=0), name
    np.testing.assert_allclose(np.array(profiled.contact_episodes)[:, :2], np.array(uniform.contact_episodes)[:, :2],
                               rtol=0, atol=1.01 * CONTACT_RESOLUTION)


@pytest.mark.parametrize("profile,configuration", [(None, "docking"), (TAPER, PROFILED)])
def test_the_scenario_picks_the_chain(profile, configuration, monkeypatch):
    """Without a profile, simulate_docking runs today's generated module and parameter vector;
    with one, the profiled chain."""
    import casadock.simulate.docking as docking

    asked = []
    monkeypatch.setattr(docking, "chain_model", lambda c, n: asked.append(c) or chain_model(c, n))
    sc = presets.paper_long().with_values({"probe.links": 3, "probe.profile": profile})
    docking.simulate_docking(sc, SimulationOptions(time_limit=0.01))
    assert asked == [configuration]
    assert ("probe.bending_stiffness" in chain_model(configuration, 3).parameter_names) == (profile is None)


@pytest.fixture(scope="module")
def tapered_run():
    return simulate_docking(_tapered(), WINDOW)


@pytest.fixture(scope="module")
def tapered_lossy_run():
    """Joint dampers, contact damping and friction: internal forces, so momenta are conserved."""
    return simulate_docking(_tapered(**{"contact.damping": 2e3, "contact.friction": 0.3,
                                        "probe.joint_damping": 5.0}), WINDOW)


@pytest.mark.parametrize("run", ["tapered_run", "tapered_lossy_run"])
def test_a_tapered_probe_conserves_momentum_and_angular_momentum_through_contact(run, request):
    s = request.getfixturevalue(run).summary
    assert s.contacts >= 1 and s.peak_contact_force_N > 100
    assert s.momentum_drift_rel < 1e-9
    assert s.angular_momentum_drift_rel < 1e-9


def test_a_tapered_probe_conserves_energy_without_damping(tapered_run):
    assert tapered_run.summary.energy_drift_rel < 1e-8


def test_a_tapered_probe_only_loses_energy_with_damping(tapered_lossy_run):
    e = tapered_lossy_run.energy
    assert e[-1] < e[0] * (1 - 1e-4)
    assert np.all(np.diff(e) <= 1e-9 * e[0])


def test_the_links_enter_where_a_hand_derivation_puts_them():
    """Against sums written here: the straight probe along x from a tug at the origin (a = 0),
    turning rigidly at w about the tug's centre, has T = w^2/2 (J_tug + sum_i J_i + m_i x_i^2),
    x_i = i h + c_i its link centres; its total mass and centre of mass are sum m_i, sum m_i x_i;
    a bend of joint j alone by psi stores k_j psi^2 / 2."""
    sc = _tapered(links=3)
    model = chain_model(PROFILED, 3)
    links = link_properties(sc, sc.probe.length, 3)
    assert len(set(np.round(links.mass, 9))) == 3  # a profile: the links differ
    p = model.parameter_vector(sc)
    q = np.zeros(model.nq)
    q[model.index("x_debris")] = 30.0  # out of the nozzle's way
    w = 0.7
    qd = np.zeros(model.nq)
    for name in ("theta_tug", "phi_1", "phi_2", "phi_3"):
        qd[model.index(name)] = w
    x = np.arange(3) * links.length + links.centre
    kinetic, elastic, _ = (float(v) for v in model["energy"](q, qd, p))
    assert kinetic == pytest.approx(w**2 / 2 * (sc.tug.inertia + np.sum(links.inertia + links.mass * x**2)), rel=1e-13)
    assert elastic == 0
    mass, centre, _ = model["mass_properties"](q, p)
    m_total = sc.tug.mass + links.mass.sum() + sc.debris.mass
    assert float(mass) == pytest.approx(m_total, rel=1e-14)
    assert float(centre[0]) == pytest.approx((links.mass @ x + sc.debris.mass * 30.0) / m_total, rel=1e-13)
    for j in range(3):
        bent = q.copy()
        for name in [f"phi_{i}" for i in range(j + 1, 4)]:
            bent[model.index(name)] = 0.01  # joint j + 1 bent by 0.01 rad, the others straight
        assert float(model["energy"](bent, np.zeros(model.nq), p)[1]) == pytest.approx(
            links.joint_stiffness[j] * 0.01**2 / 2, rel=1e-12)


# ---- every docking stage takes the profile; the receding-horizon retraction refuses it ----------------------

TAPERED_TOML = Path(__file__).resolve().parents[1] / "examples" / "tapered.toml"


@pytest.mark.parametrize("model", ["planar", "spatial"])
def test_dock_reads_the_profile_from_the_scenario_file(model, capsys):
    """``casadock dock --scenario tapered.toml`` runs the file's profile (the figures of the same
    run through the API, and not the uniform probe's: the first contact differs)."""
    from casadock.cli import main
    from casadock.simulate.spatial_docking import simulate_spatial_docking

    options = SimulationOptions(time_limit=0.2)
    argv = ["dock", "--scenario", str(TAPERED_TOML), "--links", "3", "--time-limit", "0.2", "--json", "--model", model]
    assert main(argv) == 0
    got = json.loads(capsys.readouterr().out)
    simulate = simulate_spatial_docking if model == "spatial" else simulate_docking
    tapered = load_scenario(TAPERED_TOML).with_values({"probe.links": 3})
    assert tapered.probe.profile is not None
    want = simulate(tapered, options).summary
    uniform = simulate(presets.paper_long().with_values({"probe.links": 3}), options).summary
    assert got["contacts"] == want.contacts >= 1
    assert got["peak_contact_force_N"] == want.peak_contact_force_N != uniform.peak_contact_force_N
    assert got["peak_tug_angular_acceleration_deg_s2"] == want.peak_tug_angular_acceleration_deg_s2


def test_retract_mpc_refuses_a_profile_in_one_line(capsys):
    """The receding-horizon controller runs the uniform chain only (the constant rate and the
    optimal retraction take the profile: tests/test_profiled_retraction.py)."""
    from casadock.cli import main

    assert main(["retract", "--scenario", str(TAPERED_TOML), "--strategy", "mpc"]) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "probe.profile" in lines[0] and "does not take" in lines[0], captured.err
    assert captured.out == ""


@pytest.mark.slow
def test_the_monte_carlo_samples_dock_the_profiled_probe():
    """A Monte Carlo batch of a profiled scenario runs each sample's docking with the profile
    (a sample is simulate_docking of its scenario), and its summary gives no single EJ."""
    from casadock.params.uncertainty import sample_scenario
    from casadock.studies.montecarlo import MC_OPTIONS, run_montecarlo

    sc = _tapered()
    batch = run_montecarlo(sc, 2, 3, workers=1)
    assert batch.summary().probe_bending_stiffness_N_m2 is None
    run = next(r for r in batch.runs if r.simulated_outcome is not None)
    alone = simulate_docking(sample_scenario(sc, run.values), MC_OPTIONS).summary
    assert alone.peak_tug_angular_acceleration_deg_s2 == run.peak_tug_angular_acceleration_deg_s2
    assert alone.contacts == run.contacts


def test_another_link_count_is_generated_on_demand_with_its_own_hash():
    """An uncommitted n comes from the user cache, rendered by the profiled derivation under
    the profiled inputs hash (so that the cache finds it current next time)."""
    from casadock.derivation import fingerprint
    from casadock.model.cache import generated_module

    module = generated_module(PROFILED, 2)
    assert module.CONFIGURATION == PROFILED and module.LINKS == 2
    assert module.INPUTS_SHA256 == fingerprint.profiled_hash(2) != fingerprint.chain_hash("docking", 2)
    assert [name for name, _ in module.PARAMETERS][-10:] == [
        "link_1.mass", "link_2.mass", "link_1.centre", "link_2.centre", "link_1.inertia", "link_2.inertia",
        "joint_1.stiffness", "joint_2.stiffness", "joint_1.damping", "joint_2.damping"]
