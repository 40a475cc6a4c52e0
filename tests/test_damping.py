"""Structural damping as a modal damping ratio (casadock.model.damping).

The references are independent of the construction: the decay of a mode's energy measured
in a nonlinear free-vibration simulation against the prescribed ratio, the exact conservation
of momentum (the damping moments are internal), a rigid spin that nothing dissipates, and the
energy balance closed by the dissipated energy, integrated on its own.
"""

from __future__ import annotations

import numpy as np
import pytest

from casadock import SimulationOptions, presets, simulate_docking
from casadock.model import chain_modes, mode_state, retraction_model, retraction_parameters, straight_state
from casadock.model.damping import RETRACTION_DAMPING_RATIO, damping_ratio
from casadock.drive import Manoeuvre, Profile, constant_rate_profile
from casadock.simulate import simulate_retraction


def _hold(duration: float, intervals: int = 60) -> Profile:
    return Profile(duration, np.zeros(intervals), np.zeros(intervals))


@pytest.fixture(scope="module")
def default_chain():
    sc = presets.paper_long()
    m = retraction_model(sc.probe.links)
    return sc, m, retraction_parameters(m, sc)


def test_the_stages_default_ratios():
    sc = presets.paper_long()
    assert sc.probe.damping_ratio is None
    assert damping_ratio(sc, "docking") == 0.0  # the paper's undamped docking
    assert damping_ratio(sc, "retraction") == RETRACTION_DAMPING_RATIO == 0.01
    assert damping_ratio(sc.with_values({"probe.damping_ratio": 0.02}), "docking") == 0.02


@pytest.mark.slow
@pytest.mark.parametrize("length", [10.0, 7.5, 5.0])
def test_modes_decay_at_the_prescribed_ratio(default_chain, length):
    """A small pure mode k held at fixed length: E_vib(t) ~ exp(-2 zeta omega_k t); the slope
    of log E_vib over three periods gives zeta within 5 % of 0.01 for modes 1-3, n = 10."""
    sc, m, p = default_chain
    omega, _ = chain_modes(m, p, length)
    for k in (1, 2, 3):
        x0 = mode_state(m, p, length, 1e-3, mode=k)
        run = simulate_retraction(m, p, x0, _hold(3 * 2 * np.pi / omega[k - 1]), substeps=4, reltol=1e-10,
                                  abstol=1e-12)
        slope = np.polyfit(run.t, np.log(run.vibration_energy), 1)[0]
        measured = -slope / (2 * omega[k - 1])
        assert measured == pytest.approx(RETRACTION_DAMPING_RATIO, rel=0.05), (length, k, measured)
        assert run.summary.energy_balance_error_J < 1e-6 * run.summary.dissipated_energy_J


@pytest.mark.slow
def test_rigid_spin_is_not_damped(default_chain):
    sc, m, p = default_chain
    x0 = straight_state(m, 8.0, spin=0.3)
    run = simulate_retraction(m, p, x0, _hold(10.0, 20), substeps=2, reltol=1e-10, abstol=1e-10)
    assert run.summary.dissipated_energy_J < 1e-12 * run.energy[0]  # measured 1e-20 of it
    # what T + V still moves by is CVODES' error at 1e-10 (measured 5e-8 of it over 10 s)
    assert np.abs(run.energy / run.energy[0] - 1).max() < 1e-6
    assert np.abs(run.vibration_energy).max() < 1e-6 * run.energy[0]


@pytest.mark.parametrize("configuration", ["retraction", "retraction_pinned"])
def test_damped_retraction_keeps_momenta_and_balances_energy(configuration):
    """Reeling in a spinning, vibrating, 5 % damped probe: p and H constant to the integrator's
    error, and T + V_el changes by the work less the dissipated energy."""
    sc = presets.paper_long().with_values({"probe.damping_ratio": 0.05})
    m = retraction_model(3, configuration)
    p = retraction_parameters(m, sc)
    x0 = mode_state(m, p, 10.0, 5.0)
    x0[m.nq:2 * m.nq] += straight_state(m, 10.0, 0.1)[m.nq:2 * m.nq]
    man = Manoeuvre(10.0, 8.0, 20.0, intervals=80, ramp=5.0)
    run = simulate_retraction(m, p, x0, constant_rate_profile(man), substeps=2, reltol=1e-12, abstol=1e-12)
    P = run.momentum
    assert np.abs(P[:, :2] - P[0, :2]).max() < 1e-9 * (1650 + np.abs(P[0, :2]).max())
    assert np.abs(P[:, 2] - P[0, 2]).max() < 1e-9 * abs(P[0, 2])
    dissipated = run.summary.dissipated_energy_J
    assert dissipated > 0.1 * 5.0  # most of the vibration is gone after several periods
    balance = np.abs(run.energy - run.energy[0] - run.work + run.dissipated).max()
    assert balance < 1e-7 * (run.energy[0] + np.abs(run.work).max())


def test_damped_docking_conserves_momenta_and_reports_what_it_dissipated():
    sc = presets.paper_long().with_values({"probe.links": 3, "probe.damping_ratio": 0.05})
    run = simulate_docking(sc, SimulationOptions(time_limit=0.6))
    s = run.summary
    assert s.contacts >= 1 and s.dissipated_energy_J > 0
    assert s.momentum_drift_rel < 1e-8 and s.angular_momentum_drift_rel < 1e-8
    assert s.energy_drift_rel < 1e-6  # with the dissipated energy added back
    undamped = simulate_docking(sc.with_values({"probe.damping_ratio": 0.0}), SimulationOptions(time_limit=0.6))
    assert undamped.summary.dissipated_energy_J == 0.0


@pytest.mark.slow
def test_the_damped_latched_start_is_regular_and_the_undamped_one_chaotic():
    """Two latched starts 1e-9 apart (n = 10), held at full length for 6 s: undamped they
    separate like e^(lambda t) with lambda of several per second (measured 5.9 /s); with the
    structure's 1 % damping the separation does not grow (measured -0.09 /s)."""
    from casadock.analyse import growth_rate, nearby_states, separation
    from casadock.studies import initial_state

    sc = presets.paper_long()
    m = retraction_model(sc.probe.links)
    x0 = initial_state(sc, m, Manoeuvre(), "latched")
    rates = {}
    for ratio in (0.0, RETRACTION_DAMPING_RATIO):
        p = retraction_parameters(m, sc, ratio=ratio)
        a, b = (simulate_retraction(m, p, x, _hold(6.0, 30), substeps=2, reltol=1e-10, abstol=1e-10)
                for x in nearby_states(m, x0, 2, 1e-9, seed=1))
        d = separation(m, p, a, b)
        rates[ratio] = growth_rate(a.t, d, ceiling=1e-2)[0]
    assert rates[0.0] > 3.0, rates
    assert rates[RETRACTION_DAMPING_RATIO] < 0.5, rates
