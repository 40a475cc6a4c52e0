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
from casadock.model import mode_state, retraction_model, retraction_parameters, slow_part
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


def _run(model, problem, p, man, c, x0, U, steps, seed, noise, bias_sd, truth_noise: bool, prior: float = 1.0,
         outliers: dict | None = None, gate: float | None = ekf.GATE):
    """The truth (the filter's own model, with process noise drawn from Q if ``truth_noise``)
    from x0 + a draw of P0 (its standard deviations times ``prior``), and the filter from x0
    (its innovation gate ``gate``); per step the truth and the estimate. ``outliers``: {step:
    an error added to that step's readings}."""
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
        est = ekf.update_step(fns, est, y + (outliers or {}).get(k, 0.0), p, R, gate)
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


def test_an_outlier_sample_is_gated_and_the_filter_recovers():
    """A strain-gauge reading 1000 times its noise off at one sample (a glitch) is scaled down
    to the innovation gate: that sample alone is counted, the estimate's jump is a small part
    of what the ungated filter takes (which never recovers from it), and 20 samples on it is
    back with the clean run's."""
    model, problem, p, man, c, x0, U = _setup()
    s = Sensors()
    args = (model, problem, p, man, c, x0, U, 30, 7, np.array(s.noise()), np.array(s.bias()))
    glitch = {9: np.array([0, 0, 0, 0, 1000 * s.strain_gauge_noise])}
    clean, gated, ungated = (_run(*args, truth_noise=False, outliers=o, gate=g)
                             for o, g in ((None, ekf.GATE), (glitch, ekf.GATE), (glitch, None)))
    nq = model.nq
    seen = [k for k in range(model.nx) if k not in (0, 1, nq, nq + 1)]  # not the unobservable translation
    err = lambda run, k: np.linalg.norm((run[k][1].x - run[k][0])[seen])  # noqa: E731
    assert clean[-1][1].gated_samples == 0
    assert gated[8][1].gated_samples == 0 and gated[9][1].gated_samples == gated[-1][1].gated_samples == 1
    jump, blind = err(gated, 9) - err(clean, 9), err(ungated, 9) - err(clean, 9)
    assert blind > 0 and jump < 0.2 * blind, (jump, blind)
    assert err(gated, 29) < 2 * err(clean, 29) + 1e-6, (err(gated, 29), err(clean, 29))
    assert err(ungated, 29) > 100 * err(clean, 29)
    # docs/retraction.md "State estimation" quotes this line (pytest -s)
    print(f"the glitch moves the gated estimate by {jump / blind:.1%} of the ungated filter's move; 20 samples on, "
          f"the ungated one is {err(ungated, 29) / err(clean, 29):.0f} times the clean run's error, the gated one "
          f"{err(gated, 29) / err(clean, 29):.3f} times")


#: the estimate of plant 3 of seed 4 (`casadock retract --strategy mpc --torque 50 --plants 4
#: --seed 4 --estimator ekf`, 10 links) at t = 11.7 s, where the step without the guard
#: stopped the run: the state, the previous interval's accelerations, the controls (jerk,
#: torque); it carries 9 J in modes 3-5 (11-61 rad/s), beyond the 0.3 s grid
SPURIOUS_X = [-15.712509180640135, 1.8929251647700933, -0.15390180777229637, -0.1075597784166247, -0.06990960947214864,
              -0.04247825204556776, -0.019142086385732855, -0.004852163700091634, 0.0015611326760237116,
              0.010276857184992142, 0.00931482890639148, -0.02992541480423961, -0.10383532364516465,
              9.479215609997876, -0.9058972522384848, 0.33792128754604794, -0.1356054184487991, 0.14249790797279302,
              0.2556383720602049, 0.07201198427071939, -0.9982817228819496, -1.6395495104255904,
              -1.2334536798025018, 0.5215894896972207, 1.4138603613542755, 1.081094879554271, 0.09350732755270304,
              -5.676075521108154e-05, 0.009613668015109978]
SPURIOUS_Z = [-0.6147534288191188, 0.10674284919762439, 1.0206227440235163, 2.4367794500203703, 3.1823088108138466,
              2.258745463218192, -4.599952510226561, -9.03964587177857, -7.479436532631451, 2.062338784985069,
              6.423721286257983, 4.611256395313344, 0.015533747705483388]
SPURIOUS_U = [-0.06661549213393304, 16.500000107591394]


@pytest.mark.slow
def test_a_newton_root_off_the_motions_branch_is_replaced_by_the_finer_steps():
    """From that estimate Newton fails from the previous accelerations, and from the start's
    it finds a root with E_vib 9e5 J; the guard takes the interval cut in two instead, whose
    E_vib is within 20 % of CVODES's on the same model over the same interval (an independent
    reference), and counts it."""
    from casadock.drive import Profile
    from casadock.simulate import simulate_retraction
    from casadock.studies.latched import damped_from

    sc, man, problem = presets.paper_long(), Manoeuvre(), ControlProblem(torque=True)
    model = retraction_model(10)
    p = model.with_joint_damping(retraction_parameters(model, sc, damped_from(sc, man)), problem.model_damping)
    c = np.asarray(interval_constants(p, man.dt, np.zeros(len(OBJECTIVE)), np.ones(len(model.free)))).ravel()
    x, Z, u = np.array(SPURIOUS_X), np.array(SPURIOUS_Z), np.array(SPURIOUS_U)
    fns = ekf.filter_functions(model, problem, compiled=False)
    E = lambda v: float(fns.energy(v, p))  # noqa: E731
    with pytest.raises(RuntimeError):
        fns.propagate(Z, x, u, c)
    spurious = np.asarray(fns.propagate(fns.guess(x, u, c), x, u, c)[0]).ravel()
    exact = simulate_retraction(model, p, x, Profile(man.dt, u[:1], u[1:])).summary.final_vibration_energy_J
    assert E(spurious) > 1e3 * exact
    est = ekf.Estimate(x, np.zeros(5), np.eye(model.nx + 5) * 1e-6, Z)
    out = ekf.predict_step(fns, est, u, c, np.zeros((model.nx, model.nx)))
    assert out.newton_roots_rejected == 1 and out.estimator_resets == 0
    assert abs(E(out.x) - exact) < 0.2 * exact, (E(out.x), exact)
    # docs/retraction.md "State estimation" quotes this line (pytest -s)
    above = E(x) - E(slow_part(model, p, x, problem.resolved_modes))
    print(f"E_vib {E(x):.1f} J ({above:.1f} J above the resolved modes); after one interval: the restarted "
          f"root {E(spurious):.3g} J, the guard's {E(out.x):.1f} J, CVODES {exact:.1f} J")


def test_a_prediction_that_fails_resets_to_the_slow_part_with_the_start_spread():
    """From a state no Newton step leaves (joint rates of 1e4 rad/s), the prediction without a
    reset stops (RuntimeError); with one it propagates the reset's state, adds its P0 and
    counts the reset."""
    model, problem, p, man, c, x0, U = _setup()
    fns = ekf.filter_functions(model, problem)
    G, spec = ekf.directions(model, p, x0, problem.resolved_modes)
    P0 = G @ np.diag(spec[:, 0] ** 2) @ G.T
    Q = ekf.process_noise(G, spec, man.dt)
    wild = x0.copy()
    wild[model.nq + 3:model.nq + 5] = 1e4
    est = ekf.initial_estimate(fns, wild, U[0], c, P0, np.array(Sensors().bias()))
    with pytest.raises(RuntimeError, match="the estimator's prediction failed"):
        ekf.predict_step(fns, est, U[0], c, Q)
    out = ekf.predict_step(fns, est, U[0], c, Q, ekf.Reset(lambda x: x0, P0))
    xn, F, _ = fns.propagate(fns.guess(x0, U[0], c), x0, U[0], c)
    np.testing.assert_allclose(out.x, np.asarray(xn).ravel(), rtol=1e-9, atol=1e-12)
    F, nx = np.asarray(F), model.nx
    np.testing.assert_allclose(out.P[:nx, :nx], F @ est.P[:nx, :nx] @ F.T + Q + P0, rtol=1e-9, atol=1e-15)
    assert out.estimator_resets == 1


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
