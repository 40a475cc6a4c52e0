"""The retraction stage: invariants of the driven variable-length model, the frozen-length
limit against the modes API, the adiabatic invariant, the drive profiles and their errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from casadock.analyse import frozen_scenario
from casadock.model import (chain_modes, latched_state, mode_state, retraction_model, retraction_parameters, slow_part,
                            straight_state)
from casadock.drive import Bounds, Manoeuvre, Profile, check_manoeuvre, constant_rate_profile, minimum_duration
from casadock.simulate import simulate_retraction
from casadock import presets
from casadock.analyse import modes
from casadock.params import ParameterError


@pytest.fixture(scope="module")
def small():
    """n = 3, undamped: every invariant is exact for any n; small n keeps the integrations short."""
    sc = presets.paper_long().with_values({"probe.damping_ratio": 0.0})
    m = retraction_model(3)
    return sc, m, retraction_parameters(m, sc)


def _spinning_mode(m, p, length, energy, spin):
    x = mode_state(m, p, length, energy)
    x[m.nq:2 * m.nq] += straight_state(m, length, spin)[m.nq:2 * m.nq]
    return x


def test_energy_conserved_at_fixed_length(small):
    sc, m, p = small
    x0 = _spinning_mode(m, p, 10.0, 5.0, 0.1)
    hold = Profile(8.0, np.zeros(40), np.zeros(40))
    res = simulate_retraction(m, p, x0, hold, substeps=2, reltol=1e-10, abstol=1e-10)
    assert np.allclose(res.length, 10.0, rtol=0, atol=1e-12) and np.all(res.work == 0)
    drift = np.abs(res.energy - res.energy[0]).max() / res.energy[0]
    assert drift < 1e-8, drift
    # without spin a pure mode keeps its vibration energy (up to the small nonlinearity; with
    # spin, centrifugal stiffening trades energy between the rigid rotation and the mode)
    still = simulate_retraction(m, p, mode_state(m, p, 10.0, 5.0), hold, substeps=2, reltol=1e-10, abstol=1e-10)
    assert np.abs(still.vibration_energy / 5.0 - 1).max() < 1e-3


def test_momenta_conserved_and_energy_balanced_during_retraction(small):
    """No external force or torque: p and H constant while the probe is reeled in; the total
    energy changes by exactly the actuator's work (CVODES quadrature of F_act l')."""
    sc, m, p = small
    x0 = _spinning_mode(m, p, 10.0, 5.0, 0.1)
    man = Manoeuvre(10.0, 8.0, 20.0, intervals=80, ramp=5.0)
    # the invariants are exact in the model; what is left is integration error (1e-12 tolerances)
    res = simulate_retraction(m, p, x0, constant_rate_profile(man), substeps=2, reltol=1e-12, abstol=1e-12)
    assert abs(res.length[-1] - 8.0) < 1e-9 and abs(res.rate[-1]) < 1e-9
    P = res.momentum
    scale_p = 1650 * 1.0 + np.abs(P[0, :2]).max()
    assert np.abs(P[:, :2] - P[0, :2]).max() < 1e-9 * scale_p
    assert np.abs(P[:, 2] - P[0, 2]).max() < 1e-9 * abs(P[0, 2])
    work = np.abs(res.work).max()
    assert work > 1.0  # the drive does real work against the spin and the springs
    err = np.abs(res.energy - res.energy[0] - res.work).max()
    assert err < 1e-7 * (res.energy[0] + work), err


def test_torque_changes_angular_momentum_by_its_impulse(small):
    sc, m, p = small
    x0 = _spinning_mode(m, p, 9.0, 2.0, 0.0)
    N = 40
    torque = 20.0 * np.sin(np.linspace(0, 3, N))
    prof = Profile(8.0, np.zeros(N), torque)
    res = simulate_retraction(m, p, x0, prof, substeps=1, reltol=1e-12, abstol=1e-12)
    impulse = np.concatenate([[0.0], np.cumsum(torque * 8.0 / N)])
    assert np.abs(res.momentum[:, 2] - res.momentum[0, 2] - impulse).max() < 1e-8 * np.abs(impulse).max()
    assert np.abs(res.energy - res.energy[0] - res.work).max() < 1e-7 * np.abs(res.work).max()


def test_vibration_energy_is_zero_for_rigid_motion_and_positive_otherwise(small):
    sc, m, p = small
    rigid = straight_state(m, 7.0, spin=0.2)  # a rigid rotation about the tug's centre
    nq = m.nq
    assert abs(float(m.vibration_energy(rigid[:nq], rigid[nq:2 * nq], p))) < 1e-9
    bent = mode_state(m, p, 7.0, 3.0)
    assert math.isclose(float(m.vibration_energy(bent[:nq], bent[nq:2 * nq], p)), 3.0, rel_tol=1e-3)


@pytest.mark.slow
def test_frozen_linearisation_agrees_with_the_modes_api():
    """The variable-length chain, linearised with its length held at 10, 7.5 and 5 m (the rest
    of the probe stowed on the tug), against the boundary problem of a probe of that length on
    a tug carrying the stowed mass (frozen_scenario): first-order convergence in 1/n, and
    Richardson extrapolation removes the leading error."""
    sc = presets.paper_long()
    for length in (10.0, 7.5, 5.0):
        ref = modes.natural_frequencies(frozen_scenario(sc, length), length, 2)
        err = []
        for n in (10, 20):
            m = retraction_model(n)
            w, _ = chain_modes(m, m.chain.parameter_vector(sc), length)
            err.append(w[:2] / ref - 1)
        err = np.array(err)
        order = np.log2(np.abs(err[0] / err[1]))
        assert np.all((order > 0.85) & (order < 1.2)), (length, order)
        assert np.all(np.abs(2 * err[1] - err[0]) < 0.15 * np.abs(err[1])), (length, err)


@pytest.mark.slow
def test_slow_retraction_keeps_vibration_energy_over_frequency():
    """Adiabatic invariant: reeling in 10 -> 5 m over many periods of a pure first mode,
    E_vib grows like the mode's frequency (x 1.74 here). Tolerance 1%: measured 0.03% at n = 4,
    120 s (about 14 periods of the first mode)."""
    sc = presets.paper_long().with_values({"probe.damping_ratio": 0.0})
    m = retraction_model(4)
    p = retraction_parameters(m, sc)
    x0 = mode_state(m, p, 10.0, 1.0)
    man = Manoeuvre(10.0, 5.0, 120.0, intervals=120, ramp=10.0)
    res = simulate_retraction(m, p, x0, constant_rate_profile(man), substeps=1, reltol=1e-8, abstol=1e-8)
    w10, w5 = chain_modes(m, p, 10.0)[0][0], chain_modes(m, p, 5.0)[0][0]
    invariant = (res.vibration_energy[-1] / w5) / (res.vibration_energy[0] / w10)
    assert w5 / w10 > 1.5  # the frequency does change a lot
    assert abs(invariant - 1) < 0.01, invariant


def test_constant_rate_profile_meets_the_bounds():
    for T in (30.0, 60.0, 120.0):
        man = Manoeuvre(duration=T)
        prof = constant_rate_profile(man)
        l, v, a = prof.kinematics(10.0)
        b = man.bounds
        assert abs(l[-1] - 5.0) < 1e-12 and abs(v[-1]) < 1e-12 and abs(a[-1]) < 1e-12
        assert np.all(v <= 1e-15) and np.abs(v).max() <= b.rate * (1 + 1e-9)
        assert np.abs(a).max() <= b.acceleration * (1 + 1e-9)
        assert np.abs(prof.jerk).max() <= b.jerk * (1 + 1e-9)
        # constant rate in the middle
        mid = v[len(v) // 3: 2 * len(v) // 3]
        assert np.ptp(mid) < 1e-12


def test_minimum_duration_by_hand():
    # v/a + a/j to reach 0.2 m/s at 0.05 m/s^2 with 0.1 m/s^3, then 5 m at 0.2 m/s
    assert math.isclose(minimum_duration(5.0, Bounds()), 4.5 + 25.0, rel_tol=1e-12)


def test_infeasible_requests_are_parameter_errors():
    sc = presets.paper_long()
    with pytest.raises(ParameterError, match="duration = 20 s is too short"):
        check_manoeuvre(sc, Manoeuvre(duration=20.0))
    with pytest.raises(ParameterError, match="final_length = 7 m must be <= initial_length"):
        check_manoeuvre(sc, Manoeuvre(initial_length=5.0, final_length=7.0))
    with pytest.raises(ParameterError, match="initial_length = 12 m is out of range"):
        check_manoeuvre(sc, Manoeuvre(initial_length=12.0))
    with pytest.raises(ParameterError, match="bounds.rate"):
        Bounds(rate=-1.0)
    with pytest.raises(ParameterError, match="duration"):
        Manoeuvre(duration=float("nan"))


def test_latched_state_conserves_momentum_of_the_docking_state():
    """The plastic latch keeps the docking state's linear momentum exactly; E_vib > 0."""
    from casadock.simulate import initial_state
    from casadock.model import chain_model

    sc = presets.paper_long()
    m = retraction_model(3)
    P = retraction_parameters(m, sc)
    p = m.generated(P)  # the generated functions' parameters, the same in both configurations
    dock = chain_model("docking", 3)
    xd = initial_state(dock, sc)
    # a docking-like state: tip put at the throat by moving the debris, everything moving
    rng = np.random.default_rng(3)
    xd[dock.nq:] += rng.normal(0, 0.05, dock.nq)
    x = latched_state(m, P, xd)
    lin_d, _ = dock["momentum"](xd[:dock.nq], xd[dock.nq:], p)
    lin_r, _ = m.chain["momentum"](x[:m.nq], x[m.nq:2 * m.nq], p)
    assert np.allclose(np.asarray(lin_r).ravel(), np.asarray(lin_d).ravel(), rtol=1e-12, atol=1e-10)
    assert float(m.vibration_energy(x[:m.nq], x[m.nq:2 * m.nq], P)) > 0


def test_slow_part_keeps_the_first_modes_and_the_momenta(small):
    sc, m, p = small
    rng = np.random.default_rng(5)
    x = _spinning_mode(m, p, 9.0, 2.0, 0.1)
    x[m.nq:2 * m.nq] += rng.normal(0, 0.3, m.nq) * (np.arange(m.nq) != m.length_index)
    nq = m.nq
    full = slow_part(m, p, x, keep=m.chain.links)  # every elastic mode kept: nothing changes
    np.testing.assert_allclose(full, x, rtol=0, atol=1e-12)
    slow = slow_part(m, p, x, keep=1)
    for a, b in zip(m.chain["momentum"](x[:nq], x[nq:2 * nq], m.generated(p)),
                    m.chain["momentum"](slow[:nq], slow[nq:2 * nq], m.generated(p))):
        np.testing.assert_allclose(np.asarray(b), np.asarray(a), rtol=1e-12, atol=1e-9)
    E = lambda y: float(m.vibration_energy(y[:nq], y[nq:2 * nq], p))  # noqa: E731
    assert 0 < E(slow) < E(x)
    pure = mode_state(m, p, 9.0, 2.0)  # a pure first mode is its own slow part
    assert math.isclose(E(slow_part(m, p, pure, keep=1)), E(pure), rel_tol=1e-9)


@pytest.mark.slow
def test_the_three_integrators_agree_on_a_retraction(small):
    """One factory for both stages: erk and rosenbrock give CVODES' retraction (controls,
    quadratures and all) to their tolerance."""
    sc, m, p = small
    x0 = _spinning_mode(m, p, 10.0, 2.0, 0.1)
    prof = constant_rate_profile(Manoeuvre(10.0, 9.0, 12.0, intervals=24, ramp=3.0))
    runs = {method: simulate_retraction(m, p, x0, prof, substeps=2, reltol=1e-10, abstol=1e-10, method=method)
            for method in ("cvodes", "erk", "rosenbrock")}
    for method in ("erk", "rosenbrock"):
        np.testing.assert_allclose(runs[method].x, runs["cvodes"].x, rtol=0, atol=1e-6)
        np.testing.assert_allclose(runs[method].work, runs["cvodes"].work, rtol=0, atol=1e-6)


@pytest.mark.slow
def test_peaks_come_from_the_dense_output_and_converge():
    """The summary's peaks are the signals' own, not the output grid's: a brute-force sampling
    at 25 us (the histories' MX functions, not the sweep's) finds the same peaks to its own
    resolution, the default grid of 10 points per interval misses the mid-probe one by more
    than 1 %, and a sweep four times finer changes no peak by more than 1e-6."""
    from casadock.simulate.peaks import PEAK_STEP
    from casadock.studies.latched import damped_from, initial_state

    sc = presets.paper_long().with_values({"probe.links": 3})
    man = Manoeuvre(10.0, 9.95, 1.0, intervals=10, ramp=0.2, bounds=Bounds(rate=0.2, acceleration=2.0, jerk=40.0))
    m = retraction_model(3)
    p = retraction_parameters(m, sc, damped_from(sc, man))
    x0 = initial_state(sc, m, man, "latched", 1.0)
    prof = constant_rate_profile(man)
    run = simulate_retraction(m, p, x0, prof)
    brute = simulate_retraction(m, p, x0, prof, substeps=4000)
    finer = simulate_retraction(m, p, x0, prof, peak_step=PEAK_STEP / 4).summary
    s = run.summary
    for peak, samples in ((s.peak_mid_acceleration_m_s2, brute.mid_acceleration),
                          (s.peak_actuator_force_N, brute.actuator_force),
                          (s.peak_vibration_energy_J, brute.vibration_energy)):
        assert abs(np.abs(samples).max() / peak - 1) < 1e-5, (peak, np.abs(samples).max())
    assert np.abs(run.mid_acceleration).max() < 0.99 * s.peak_mid_acceleration_m_s2
    t_brute = brute.t[np.abs(brute.mid_acceleration).argmax()]
    assert abs(s.peak_mid_acceleration_time_s - t_brute) < 25e-6
    for name in ("peak_mid_acceleration_m_s2", "peak_actuator_force_N", "peak_vibration_energy_J"):
        assert math.isclose(getattr(finer, name), getattr(s, name), rel_tol=1e-6), name
