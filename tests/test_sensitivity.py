"""Nearby starts, the separation of trajectories, and ensembles of retractions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from casadock.analyse import Ensemble, growth_rate, nearby_states, separation
from casadock.analyse.sensitivity import SPEED_FLOOR
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.ocp import output_fractions
from casadock.drive import Manoeuvre, Profile
from casadock.simulate import simulate_retraction
from casadock.studies import retract
from casadock.studies.retraction import simulate_ensemble
from casadock import presets
from casadock.cli import main
from casadock.params import ParameterError


def _model_and_start(links=3, length=10.0):
    # undamped: the regular motion's separation is then conserved (tested below)
    sc = presets.paper_long().with_values({"probe.links": links, "probe.damping_ratio": 0.0})
    m = retraction_model(links)
    p = retraction_parameters(m, sc)
    return sc, m, p, mode_state(m, p, length, 1.0)


def test_nearby_states_perturb_the_speeds_only_and_depend_on_seed_and_index():
    _, m, _, x0 = _model_and_start()
    nq = m.nq
    a = nearby_states(m, x0, 5, 1e-6, seed=3)
    b = nearby_states(m, x0, 2, 1e-6, seed=3)
    np.testing.assert_array_equal(a[:2], b)  # start i is the same whatever the count
    assert not np.array_equal(a[0], nearby_states(m, x0, 1, 1e-6, seed=4)[0])
    np.testing.assert_array_equal(a[:, :nq], np.tile(x0[:nq], (5, 1)))  # positions
    np.testing.assert_array_equal(a[:, 2 * nq:], np.tile(x0[2 * nq:], (5, 1)))  # l''
    assert np.all(a[:, nq + m.length_index] == x0[nq + m.length_index])  # l'
    scale = np.maximum(np.abs(x0[nq:2 * nq]), SPEED_FLOOR)
    z = (a[:, nq:2 * nq] - x0[nq:2 * nq]) / (1e-6 * scale)
    z = np.delete(z, m.length_index, axis=1)
    assert np.all(np.abs(z) < 6) and 0.4 < z.std() < 1.6  # standard normal draws


def test_growth_rate_recovers_a_known_exponent():
    """Independent of the dynamics: ln d = ln 1e-9 + 5 t with noise, saturating at 1."""
    rng = np.random.default_rng(0)
    t = np.linspace(0, 8, 400)
    d = np.minimum(1e-9 * np.exp(5 * t) * np.exp(0.3 * rng.standard_normal(t.size)), 1.0)
    lam, t_c = growth_rate(t, d, ceiling=0.1)
    assert lam == pytest.approx(5.0, rel=0.03)
    assert t_c == pytest.approx(math.log(1e8) / 5, abs=0.3)


def test_a_first_mode_start_is_regular_its_neighbours_do_not_separate_exponentially():
    """At 1 J in the first mode the probe is nearly linear: neighbours 1e-6 apart stay within
    that over 20 s at fixed length (no exponential growth), unlike the
    latched state's (lambda ~ 7 /s, docs/retraction.md)."""
    _, m, p, x0 = _model_and_start()
    hold = Profile(20.0, np.zeros(50), np.zeros(50))
    a, b = (simulate_retraction(m, p, x, hold, reltol=1e-11, abstol=1e-11) for x in nearby_states(m, x0, 2, 1e-6))
    d = separation(m, p, a, b)
    assert d[0] > 0
    lam, _ = growth_rate(a.t, d, ceiling=1.0)
    assert abs(lam) < 0.05, lam
    # the difference of two solutions of the (nearly) linear motion keeps its energy, all of it
    # kinetic at the start: its kinetic part can only fall
    assert d.max() < 1.05 * d[0]


def test_separation_is_the_kinetic_energy_of_the_speed_difference():
    """A pure speed difference dq' at rest: d^2 / 2 is the kinetic energy T(q, dq') from the
    chain's own energy function."""
    _, m, p, x0 = _model_and_start()
    nq = m.nq
    a = simulate_retraction(m, p, x0, Profile(1.0, np.zeros(10), np.zeros(10)))
    dv = np.random.default_rng(1).standard_normal(nq)
    dv[m.length_index] = 0
    b_x = a.x.copy()
    b_x[:, nq:2 * nq] += dv
    from dataclasses import replace
    d = separation(m, p, a, replace(a, x=b_x))
    T, _, _ = m.chain["energy"](a.x[0, :nq], dv, m.generated(p))
    assert d[0] ** 2 / 2 == pytest.approx(float(T), rel=1e-10)


def test_paired_ratio_standard_error_matches_the_spread_of_repeated_ensembles():
    """The delta-method standard error of mean(O)/mean(C) from paired samples predicts the
    scatter of that ratio over repeated synthetic ensembles (correlated pairs, known ratio)."""
    rng = np.random.default_rng(2)
    K, reps = 16, 4000
    ratios, ses = [], []
    for _ in range(reps):
        c = 400 + 25 * rng.standard_normal(K)
        o = 0.9 * c + 15 * rng.standard_normal(K)
        e = Ensemble(1e-9, 0, np.vstack([c, o]), np.zeros((2, K)))
        r, se = e.ratio()
        ratios.append(r)
        ses.append(se)
    assert np.mean(ratios) == pytest.approx(0.9, abs=0.002)
    assert np.std(ratios) == pytest.approx(np.sqrt(np.mean(np.square(ses))), rel=0.08)


@pytest.mark.slow
def test_ensemble_in_a_regular_motion_reproduces_the_single_run_in_one_or_two_processes():
    """From the first-mode start (regular) the ensemble's spread is of the size of the
    perturbation and its ratio of means is the single run's; the process pool computes the
    same numbers as the in-process loop."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=40)
    st = retract(sc, man, "optimal", "mode", ensemble=3, spread=1e-7, tolerance=1e-10)
    s = st.summary()
    e = s.ensemble
    assert e.count == 3
    assert e.constant_rate_final_vibration_energy_J_mean == pytest.approx(
        s.constant_rate_final_vibration_energy_J, rel=1e-5)
    assert e.optimal_final_vibration_energy_J_mean == pytest.approx(s.final_vibration_energy_J, rel=1e-5)
    assert e.ratio_of_means == pytest.approx(s.optimisation.ratio_to_constant_rate, rel=1e-5)
    assert e.constant_rate_final_vibration_energy_J_std < 1e-5 * e.constant_rate_final_vibration_energy_J_mean
    x0 = st.baseline.x[0]
    profiles = [st.baseline_profile, st.solution.profile]
    one = simulate_ensemble(sc, x0, profiles, 2, 1e-7, tolerance=1e-10, workers=1,
                              fractions=output_fractions(1, "legendre", 10))
    two = simulate_ensemble(sc, x0, profiles, 2, 1e-7, tolerance=1e-10, workers=2,
                              fractions=output_fractions(1, "legendre", 10))
    np.testing.assert_array_equal(one.final_vibration_energy, two.final_vibration_energy)
    np.testing.assert_array_equal(one.final_vibration_energy, st.ensemble.final_vibration_energy[:, :2])


@pytest.mark.parametrize("kwargs,word", [
    ({"ensemble": 1}, "ensemble = 1 is out of range"),
    ({"ensemble": 4, "spread": 0.5}, "spread = 0.5 is out of range"),
    ({"ensemble": 4, "workers": 0}, "workers = 0 is out of range"),
])
def test_bad_ensemble_requests_are_parameter_errors(kwargs, word):
    sc = presets.paper_long().with_values({"probe.links": 2})
    with pytest.raises(ParameterError, match=word):
        retract(sc, Manoeuvre(duration=40.0, intervals=40), "constant", "mode", **kwargs)


@pytest.mark.slow
def test_cli_ensemble(capsys):
    argv = ["retract", "--strategy", "constant", "--start", "mode", "--links", "2", "--duration", "40",
            "--intervals", "40", "--ensemble", "2", "--spread", "1e-6"]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "ensemble of 2 starts within a relative 1e-06" in out and "constant rate:" in out
    assert main(["retract", "--links", "2", "--start", "mode", "--ensemble", "1"]) == 2
    assert "ensemble = 1 is out of range" in capsys.readouterr().err
