"""The closed loop's state estimator (casadock.ocp.ekf) and its sensors (casadock.params.sensors).

Independent references: the filter's own discretised model as the truth, where an EKF must
(i) converge to the true state from a wrong start when its sensors are perfect, and (ii) with
process and measurement noise drawn from its Q and R, have errors consistent with its
covariance: the normalised estimation error squared (NEES), e' P^-1 e, averaged over runs, is
chi-square distributed with n degrees of freedom (Bar-Shalom, Li and Kirubarajan, Estimation
with Applications to Tracking and Navigation, 2001, ch. 5.4).
"""

from __future__ import annotations

import numpy as np
import pytest
from statistics import NormalDist

from casadock import ControlProblem, Manoeuvre, presets
from casadock.drive import constant_rate_profile
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.ocp import OBJECTIVE, ekf
from casadock.ocp.transcription import interval_constants
from casadock.params import ParameterError
from casadock.params.sensors import CHANNELS, Sensors, sensors_from


def test_the_sensors_defaults_are_valid_and_bad_values_name_the_parameter():
    s = Sensors()
    assert len(s.noise()) == len(s.bias()) == len(CHANNELS)
    assert sensors_from({"sensors.gyro_noise": "2e-5"}).gyro_noise == 2e-5
    with pytest.raises(ParameterError, match=r"sensors.gyro_noise = -1(.0)? rad/s is out of range: must be >= 0"):
        sensors_from({"gyro_noise": -1})
    with pytest.raises(ParameterError, match="unknown parameter sensors.gyro"):
        sensors_from({"gyro": 1})
    with pytest.raises(ParameterError, match="sensors.encoder_bias must be a number"):
        sensors_from({"encoder_bias": "one"})


def _setup(links: int = 2):
    """The filter on a ``links``-link probe: model, problem, parameters (the controller's, with
    its model damping), the interval constants, a first-mode start (1 J at 10 m) and the
    constant-rate profile's controls."""
    sc = presets.paper_long().with_values({"probe.links": links})
    model = retraction_model(links)
    problem = ControlProblem(torque=True)
    p = model.with_joint_damping(retraction_parameters(model, sc), problem.model_damping)
    man = Manoeuvre(duration=30.0, intervals=100)
    c = interval_constants(p, man.dt, np.zeros(len(OBJECTIVE)), np.ones(len(model.free)))
    x0 = mode_state(model, p, 10.0, 1.0)
    profile = constant_rate_profile(man)
    U = np.vstack([profile.jerk, profile.torque]).T
    return model, problem, p, man, c, x0, U


def _run(model, problem, p, man, c, x0, U, steps, seed, noise, bias_sd, truth_noise: bool, prior: float = 1.0):
    """The truth (the filter's own model, with process noise drawn from Q if ``truth_noise``)
    from x0 + a draw of P0 (its standard deviations times ``prior``), and the filter from x0;
    per step the truth and the estimate."""
    fns = ekf.filter_functions(model, problem)
    rng = np.random.default_rng(seed)
    G, spec = ekf.directions(model, p, x0, problem.resolved_modes)
    P0 = G @ np.diag((prior * spec[:, 0]) ** 2) @ G.T
    truth = x0 + G @ (prior * spec[:, 0] * rng.standard_normal(G.shape[1]))
    bias = bias_sd * rng.standard_normal(len(bias_sd))
    est = ekf.initial_estimate(fns, x0, U[0], c, P0, bias_sd)
    Z = np.asarray(fns.guess(truth, U[0], c)).ravel()
    R = np.diag(np.maximum(noise, ekf.PERFECT * np.array(Sensors().noise())) ** 2)
    out = []
    for k in range(steps):
        G, spec = ekf.directions(model, p, est.x, problem.resolved_modes)
        Q = ekf.process_noise(G, spec, man.dt)
        xn, _, Z = fns.propagate(Z, truth, U[k], c)
        truth, Z = np.asarray(xn).ravel(), np.asarray(Z).ravel()
        if truth_noise:
            w, V = np.linalg.eigh(Q)
            truth = truth + V @ (np.sqrt(np.maximum(w, 0)) * rng.standard_normal(len(w)))
        est = ekf.predict_step(fns, est, U[k], c, Q)
        y = np.asarray(fns.measure(truth, p)[0]).ravel() + bias + noise * rng.standard_normal(len(noise))
        est = ekf.update_step(fns, est, y, p, R)
        out.append((truth, est))
    return out


@pytest.mark.slow
def test_with_perfect_sensors_the_filter_converges_to_the_true_state():
    model, problem, p, man, c, x0, U = _setup()
    run = _run(model, problem, p, man, c, x0, U, 60, 4, np.zeros(5), np.zeros(5), truth_noise=False)
    nq = model.nq
    # the tug's translation and its rate are unobservable (the motion is invariant under them):
    # the error in everything else, and in E_vib, must vanish
    seen = [k for k in range(model.nx) if k not in (0, 1, nq, nq + 1)]
    E = lambda x: float(model.vibration_energy(x[:nq], x[nq:2 * nq], p))  # noqa: E731
    first = np.abs(run[0][1].x - run[0][0])[seen].max()
    last_truth, last = run[-1]
    assert first > 1e-3
    assert np.abs(last.x - last_truth)[seen].max() < 1e-3 * first
    assert abs(E(last.x) - E(last_truth)) < 1e-4 * E(last_truth)


@pytest.mark.slow
def test_with_noise_the_filters_errors_are_consistent_with_its_covariance():
    model, problem, p, man, c, x0, U = _setup()
    s = Sensors()
    runs, steps = 6, 25
    nees = np.zeros((runs, steps))
    for r in range(runs):
        # a prior a tenth of the filter's: the test is of its linear range (with the whole
        # prior, the second-order terms of the modes' amplitude exceed the gyro's noise)
        run = _run(model, problem, p, man, c, x0, U, steps, 100 + r, np.array(s.noise()), np.array(s.bias()),
                   truth_noise=True, prior=0.1)
        for k, (truth, est) in enumerate(run):
            e = np.r_[est.x - truth]
            nees[r, k] = e @ np.linalg.solve(est.P[:model.nx, :model.nx], e)
    n = model.nx  # 13: with two links every direction of the state is one of the filter's
    mean = nees.mean(axis=0)
    low, high = _chi2_quantile(0.005, runs * n) / runs, _chi2_quantile(0.995, runs * n) / runs
    inside = np.mean((mean >= low) & (mean <= high))
    # docs/retraction.md "State estimation" quotes this line (pytest -s)
    print(f"NEES mean {nees.mean():.1f} (n = {n}); {inside:.0%} of the samples within {low:.1f}-{high:.1f}")
    assert inside >= 0.9, (mean, low, high)


def test_the_sensors_come_from_the_scenario_files_table_and_set(tmp_path, capsys):
    from casadock.cli import main

    path = tmp_path / "s.toml"
    path.write_text("[probe]\nlinks = 2\n\n[sensors]\ngyro_noise = -1\n")
    base = ["retract", "--strategy", "mpc", "--scenario", str(path)]
    assert main([*base, "--estimator", "ekf"]) == 2
    assert "sensors.gyro_noise = -1" in capsys.readouterr().err
    assert main([*base, "--estimator", "ekf", "--set", "sensors.strain_gauge_bias=x"]) == 2
    assert "sensors.strain_gauge_bias must be a number" in capsys.readouterr().err
    assert main(base) == 2  # sensors without an estimator
    assert "need --estimator ekf" in capsys.readouterr().err
    assert main(["retract", "--set", "sensors.gyro_noise=1e-5"]) == 2  # nor without the controller
    assert "need --strategy mpc" in capsys.readouterr().err


def _chi2_quantile(q: float, k: int) -> float:
    """The q-quantile of the chi-square distribution with k degrees of freedom by the
    Wilson-Hilferty cube-root approximation, k (1 - 2/(9k) + z sqrt(2/(9k)))^3 with z the normal
    q-quantile: at q = 0.005 and 0.995, within 1.6 % of scipy.stats.chi2's for k = 13 and 0.4 %
    for k >= 26 (SciPy is a benchmark dependency only)."""
    z = NormalDist().inv_cdf(q)
    return k * (1 - 2 / (9 * k) + z * (2 / (9 * k)) ** 0.5) ** 3
