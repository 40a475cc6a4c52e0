"""The retraction OCP: its collocation, its optimum measured by simulation, failures reported as
failures, and the command line."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from casadock.ocp import SCHEMES, ControlProblem, SolverOptions, collocation
from casadock.drive import Bounds, Manoeuvre
from casadock.studies import TOLERANCE, retract
from casadock import presets
from casadock.cli import main
from casadock.params import ParameterError
from casadock.progress import PREFIX


@pytest.mark.parametrize("scheme", SCHEMES)
def test_collocation_is_exact_on_polynomials(scheme):
    """Independent of the OCP: the Runge-Kutta matrix integrates polynomials of degree <= d - 1
    exactly from 0 to each collocation point, and the weights integrate degree 2d - 1
    (Gauss-Legendre) or 2d - 2 (Radau) exactly on [0, 1]; Radau's last point is the end."""
    for d in (1, 2, 3, 4):
        tau, A, B = collocation(d, scheme)
        for k in range(d):
            np.testing.assert_allclose(A @ tau**k, tau ** (k + 1) / (k + 1), rtol=1e-12, atol=1e-14)
        exact = 2 * d - 1 if scheme == "legendre" else 2 * d - 2
        for k in range(exact + 1):
            assert math.isclose(B @ tau**k, 1 / (k + 1), rel_tol=1e-12)
        if scheme == "radau":
            assert tau[-1] == pytest.approx(1.0) and np.allclose(A[-1], B, atol=1e-13)


@pytest.fixture(scope="module")
def study():
    # undamped: the adiabatic growth of the first mode is the effect the optimum undoes
    sc = presets.paper_long().with_values({"probe.links": 3, "probe.damping_ratio": 0.0})
    man = Manoeuvre(duration=40.0, intervals=100)  # h = 0.4 s: the first mode well resolved
    return retract(sc, man, "optimal", "mode")


def test_optimum_beats_constant_rate_in_simulation(study):
    s = study.summary()
    assert s.status == "Solve_Succeeded" and study.optimal is not None
    # constant rate grows the first mode's energy like its frequency; the optimum does less
    assert s.constant_rate_final_vibration_energy_J > 1.6 * s.initial_vibration_energy_J
    assert s.optimisation.ratio_to_constant_rate < 0.8, s
    # the collocation grid's prediction agrees with the CVODES simulation of the same profile
    assert abs(s.optimisation.predicted_final_vibration_energy_J / s.final_vibration_energy_J - 1) < 0.02, s


def test_optimal_profile_meets_bounds_and_end_conditions(study):
    b = study.manoeuvre.bounds
    l, v, a = study.solution.profile.kinematics(study.manoeuvre.initial_length)
    tol = 1e-6
    assert np.abs(study.solution.profile.jerk).max() <= b.jerk + tol
    assert np.abs(a).max() <= b.acceleration + tol and np.abs(v).max() <= b.rate + tol
    assert np.all(v <= tol)  # retraction only
    assert abs(l[-1] - 5.0) < 1e-6 and abs(v[-1]) < 1e-6 and abs(a[-1]) < 1e-6
    # the mid-probe bound at the collocation points: within the constant-rate profile's peak
    assert study.solution.predicted_peak_mid_acceleration_m_s2 <= \
        study.baseline.summary.peak_mid_acceleration_m_s2 * (1 + 1e-6)
    steps = np.abs(np.diff(np.r_[0.0, study.solution.profile.jerk]))
    assert steps.max() <= np.abs(np.diff(np.r_[0.0, study.baseline_profile.jerk, 0.0])).max() + tol
    r = study.optimal
    assert abs(r.length[-1] - 5.0) < 1e-6
    # the study simulates at control.TOLERANCE; tests/test_retraction.py checks the balance itself
    assert r.summary.energy_balance_error_J < 1e-5 * (r.energy[0] + abs(r.work).max())


@pytest.mark.slow
def test_tug_torque_damps_the_first_mode_within_its_slew_rate():
    """The attitude torque acts on the first mode directly (the rate only parametrically): the
    optimum, re-simulated, keeps under a tenth of the constant rate's energy, and its torque
    starts from zero, slews at most torque_rate h per interval and ends within a step of zero."""
    sc = presets.paper_long().with_values({"probe.links": 3, "probe.damping_ratio": 0.0})
    # the default bounds but a slew of 1 N m/s, h = 0.4 s
    man = Manoeuvre(duration=60.0, intervals=150, bounds=Bounds(torque_rate=1.0))
    st = retract(sc, man, "optimal", "mode", ControlProblem(torque=True))
    s = st.summary()
    assert s.status == "Solve_Succeeded", s
    assert s.optimisation.ratio_to_constant_rate < 0.1, s
    tau = st.solution.profile.torque
    step = man.bounds.torque_rate * man.dt * (1 + 1e-6)
    assert np.abs(np.diff(np.r_[0.0, tau, 0.0])).max() <= step
    assert np.abs(tau).max() <= man.bounds.torque * (1 + 1e-6)
    assert np.abs(tau).max() > 10 * step  # the torque is used, not left at zero


@pytest.mark.slow
def test_two_points_per_interval_predict_their_simulation():
    """Two Gauss-Legendre points per interval (order 4): the optimum on a coarse grid
    (h = 0.8 s) is confirmed by its simulation to 2 %."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=50)
    st = retract(sc, man, "optimal", "mode", ControlProblem(degree=2))
    s = st.summary()
    assert s.status == "Solve_Succeeded", s
    assert s.optimisation.ratio_to_constant_rate < 0.9, s
    assert abs(s.optimisation.predicted_final_vibration_energy_J / s.final_vibration_energy_J - 1) < 0.02, s


@pytest.mark.slow
def test_study_tolerance_resolves_the_peak_mid_probe_acceleration():
    """From the first-mode start the peak mid-probe acceleration is the top link modes', of
    tiny amplitude: at the study's CVODES tolerance it has converged (to 1 % against a ten
    times tighter one)."""
    sc = presets.paper_long().with_values({"probe.links": 3})
    man = Manoeuvre(duration=40.0, intervals=100)
    peak = {tol: retract(sc, man, "constant", "mode", tolerance=tol).summary().peak_mid_acceleration_m_s2
            for tol in (TOLERANCE, TOLERANCE / 10)}
    assert abs(peak[TOLERANCE] / peak[TOLERANCE / 10] - 1) < 0.01, peak


def test_unknown_ipopt_option_is_a_parameter_error():
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=20)
    with pytest.raises(ParameterError, match="ipopt = .*no_such_option.*No such IPOPT option"):
        retract(sc, man, "optimal", "mode", solver=SolverOptions(ipopt={"no_such_option": 1}))
    with pytest.raises(ParameterError, match="ipopt must be a dict"):
        SolverOptions(ipopt=[("tol", 1e-6)])


def test_failed_solve_is_reported_not_returned():
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=20)
    st = retract(sc, man, "optimal", "mode", solver=SolverOptions(max_iter=2, continuation=False))
    assert st.solution.success is False and st.solution.profile is None and st.optimal is None
    s = st.summary()
    assert s.status == "Maximum_Iterations_Exceeded" and s.final_vibration_energy_J is None


def test_continuation_runs_the_coarse_grid_first_when_the_solve_fails():
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=40)
    st = retract(sc, man, "optimal", "mode", solver=SolverOptions(max_iter=2))
    # the fine solve fails, then the coarse one (10 intervals) fails too: no third stage
    assert [s[0] for s in st.solution.stages] == [10, 40]
    assert st.solution.success is False and st.solution.iterations == 4


def test_cli_json(capsys, tmp_path):
    argv = ["retract", "--strategy", "constant", "--start", "mode", "--links", "2", "--duration", "40",
            "--intervals", "40", "--samples", "4", "--tolerance", "1e-12", "--json", "--out", str(tmp_path)]
    assert main(argv) == 0
    obj = json.loads(capsys.readouterr().out)
    for key in ("strategy", "status", "final_vibration_energy_J", "initial_vibration_energy_J",
                "peak_mid_acceleration_m_s2", "solve_s", "ipopt_iterations"):
        assert key in obj
    assert obj["strategy"] == "constant" and obj["ipopt_iterations"] == 0
    # the simulation's energy balance closes (its error reported, 1.6e-8 J on 1 J of vibration)
    assert obj["energy_balance_error_J"] == obj["constant_rate_energy_balance_error_J"] < 1e-6
    assert sorted(p.name for p in tmp_path.iterdir()) == ["metadata.json", "retraction.png", "retraction_constant.csv"]
    lines = (tmp_path / "retraction_constant.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert header[:2] == ["t_s", "length_m"] and "omega1_rad_s" in header
    # 4 points per interval (the midpoint, the collocation point, among them) and t = 0
    assert obj["output_points_per_interval"] == 4 and len(lines) == 1 + 1 + 40 * 4


@pytest.mark.parametrize("argv,word", [  # each message names the flag the user typed
    (["--duration", "20"], "--duration = 20 s is too short"),
    (["--from", "5", "--to", "7"], "--to = 7 m must be <= --from"),
    (["--from", "12"], "--from = 12 m is out of range"),
    (["--strategy", "fast"], "--strategy"),
    (["--max-rate", "0"], "--max-rate"),
    (["--torque", "-5"], "--torque"),
    (["--torque", "50", "--torque-rate", "0"], "--torque-rate = 0.0 N m/s is out of range"),
    (["--samples", "0"], "--samples = 0 is out of range"),
    (["--jerk-weight", "-1"], "--jerk-weight = -1 is out of range"),
    (["--start", "latched", "--from", "9"], "latched start"),
])
def test_cli_rejects_bad_requests_before_any_solve(capsys, argv, word):
    assert main(["retract", "--links", "2", *argv]) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if not ln.startswith(PREFIX)]  # less progress
    assert len(err) == 1 and word in err[0], err


def _declared_flags() -> dict[str, tuple]:
    """{flag: (field name, metadata)} of every field of the retraction's settings that
    declares a command-line flag."""
    from dataclasses import fields

    return {f.metadata["cli"]: (f.name, f.metadata) for cls in (Manoeuvre, Bounds, ControlProblem, SolverOptions)
            for f in fields(cls) if f.metadata.get("cli")}


def _out_of_range(meta: dict) -> str:
    """A value of the declared field that its range rejects, as the user types it."""
    if meta["kind"] == "choice":
        return "bogus"
    return f"{meta['low'] if meta['low_open'] else meta['low'] - 1:g}"


#: the options the study checks as function arguments (casadock.params.require), each with a
#: value out of its range and what it needs beside it to be checked
ARGUMENTS = {"--samples": ["0"], "--tolerance": ["1"], "--ensemble": ["1"], "--spread": ["1", "--ensemble", "2"],
             "--mode-energy": ["0", "--start", "mode"], "--plants": ["0", "--strategy", "mpc"],
             "--replan-every": ["0.1", "--strategy", "mpc"], "--horizon": ["1", "--strategy", "mpc"],
             "--delay": ["0.1", "--strategy", "mpc"], "--replan-iterations": ["0", "--strategy", "mpc"],
             "--estimator": ["kf", "--strategy", "mpc"], "--sensor-noise": ["-1", "--strategy", "mpc", "--estimator", "ekf"],
             "--workers": ["300", "--ensemble", "2"]}


@pytest.mark.parametrize("flag", sorted(_declared_flags()) + sorted(ARGUMENTS))
def test_every_declared_flag_is_named_by_its_error(capsys, monkeypatch, flag):
    """Each setting that declares its flag is named by that flag when its value is out of
    range (the field's own check, raised within the command's run), never by its field name;
    the check comes before any computation."""
    def computed(*a, **k):
        raise AssertionError("the study ran")

    for study in ("latched", "mpc"):  # the retraction study's start: latched.constant_rate_retraction's
        monkeypatch.setattr(f"casadock.studies.{study}.initial_state", computed)
    declared = _declared_flags()
    if flag in declared:
        name, meta = declared[flag]
        argv = [flag, _out_of_range(meta)] + (["--torque", "50"] if flag == "--torque-rate" else [])
    else:
        name, argv = flag.lstrip("-").replace("-", "_"), [flag, *ARGUMENTS[flag]]
    assert main(["retract", "--links", "2", *argv]) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if not ln.startswith(PREFIX)]
    assert len(err) == 1 and flag in err[0] and f" {name} =" not in err[0], err


@pytest.mark.slow
def test_latched_optimum_is_measured_on_the_true_model():
    """The latched start's optimisation runs on its slow part with added damping; what is
    reported is the true (undamped) model from the true latched state: the baseline equals
    the constant strategy's, and the optimum is simulated with the same parameters."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=40.0, intervals=60)
    opt = retract(sc, man, "optimal", "latched")
    const = retract(sc, man, "constant", "latched")
    assert opt.solution.success
    assert opt.baseline.summary == const.baseline.summary
    assert opt.optimal.x[0].tolist() == const.baseline.x[0].tolist()  # the true latched state
    # undamped: the simulated optimum balances its energy with the actuator's work alone
    r = opt.optimal
    assert r.summary.energy_balance_error_J < 1e-5 * (r.energy[0] + np.abs(r.work).max())


def test_cli_exits_3_with_one_line_when_ipopt_fails(capsys, monkeypatch):
    """The exit-status table's 3, not an unlisted 1: the JSON still says how far IPOPT came."""
    import functools

    from casadock.cli import retract as retract_cli

    monkeypatch.setattr(retract_cli, "SolverOptions", functools.partial(SolverOptions, max_iter=2, continuation=False))
    argv = ["retract", "--start", "mode", "--links", "2", "--duration", "40", "--intervals", "20", "--json"]
    assert main(argv) == 3
    captured = capsys.readouterr()
    assert json.loads(captured.out)["status"] == "Maximum_Iterations_Exceeded"
    failure = [ln for ln in captured.err.splitlines() if "numerical failure" in ln]
    assert len(failure) == 1 and "IPOPT" in failure[0] and "Maximum_Iterations_Exceeded" in failure[0], captured.err
