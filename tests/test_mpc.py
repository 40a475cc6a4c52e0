"""The receding-horizon controller (casadock.ocp.replan, casadock.studies.mpc).

Independent references: Bellman's principle (the tail of an optimal plan is the optimum of
the tail problem from the state the plan reaches, so a re-plan from that state must return
the tail), and a plant drawn with no uncertainty, which is the nominal model itself.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from casadock import ControlProblem, Manoeuvre, SolverOptions, presets
from casadock.cli import main
from casadock.model import mode_state, retraction_model, retraction_parameters
from casadock.ocp import WARM_START, output_fractions, predict, replan
from casadock.ocp.solve import _within_steps
from casadock.params import ParameterError
from casadock.drive import constant_rate_profile
from casadock.simulate import simulate_retraction
from casadock.studies.latched import optimal_plan
from casadock.studies.mpc import Estimation, PlantUncertainty, draw_plants, study_mpc


def test_a_replan_from_the_planned_state_returns_the_plans_tail():
    sc = presets.paper_long().with_values({"probe.links": 2})
    m = retraction_model(2)
    p = retraction_parameters(m, sc)
    man = Manoeuvre(duration=30.0, intervals=60)
    problem, solver = ControlProblem(torque=True), SolverOptions(tol=1e-10)
    x0 = mode_state(m, p, 10.0, 1.0)
    base = constant_rate_profile(man)
    fr = output_fractions(problem.degree, problem.scheme)
    run = simulate_retraction(m, p, x0, base, fractions=fr)
    plan = optimal_plan(m, p, x0, man, base, run, problem, solver, "mode", fr, 1e-8)
    assert plan.success
    shift = 10
    s = m.nx + 2  # x_k and (jerk, torque) per interval at degree 1
    x_shift = plan.w[2 + shift * s: 2 + shift * s + m.nx]  # the plan's node state at interval 10
    tail = Manoeuvre(float(x_shift[m.length_index]), man.final_length, (60 - shift) * man.dt, intervals=60 - shift)
    again = replan(m, p, x_shift, tail, plan, shift, problem, solver)
    assert again.success, again.stages
    # started from the shifted multipliers too, IPOPT needs far fewer iterations (measured 3 against 13)
    warm = replan(m, p, x_shift, tail, plan, shift, problem, replace(solver, ipopt=WARM_START))
    assert warm.success and warm.iterations < again.iterations / 2, (warm.iterations, again.iterations)
    np.testing.assert_allclose(warm.profile.jerk, again.profile.jerk, atol=1e-6 * man.bounds.jerk)
    np.testing.assert_allclose(again.profile.jerk, plan.profile.jerk[shift:], atol=1e-6 * man.bounds.jerk)
    # the objective is flat in the torque to about this: measured 2.7e-3 N m of 50 at IPOPT's tol 1e-10
    np.testing.assert_allclose(again.profile.torque, plan.profile.torque[shift:], atol=1e-4 * man.bounds.torque)
    assert again.predicted_final_vibration_energy_J == pytest.approx(plan.predicted_final_vibration_energy_J,
                                                                     rel=1e-6, abs=1e-9)
    # a window that reaches the reference's end is the same tail problem
    same = replan(m, p, x_shift, tail, plan, shift, problem, solver, reference=plan, at=shift)
    np.testing.assert_allclose(same.profile.jerk, again.profile.jerk, atol=1e-6 * man.bounds.jerk)


def test_a_window_ends_on_the_reference_drive_state_and_is_filled_from_it():
    """A window shorter than what remains ends where the reference plan's drive is then; a
    re-plan whose previous plan ends before its window does starts from the reference's blocks
    there. The drive is checked from the profiles' jerk, integrated by the implicit midpoint
    rule as the transcription does (a cubic per interval, which it integrates to O(h^3)),
    not read from the NLP's states."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    m = retraction_model(2)
    p = retraction_parameters(m, sc)
    man = Manoeuvre(duration=30.0, intervals=60)
    problem, solver = ControlProblem(torque=True), SolverOptions()
    x0 = mode_state(m, p, 10.0, 1.0)
    base = constant_rate_profile(man)
    fr = output_fractions(problem.degree, problem.scheme)
    reference = optimal_plan(m, p, x0, man, base, simulate_retraction(m, p, x0, base, fractions=fr), problem,
                             solver, "mode", fr, 1e-8)
    il, nq, W = m.length_index, m.nq, 20
    s = m.nx + 2

    def drive(plan, node):  # (l, l', l'') at a node of a plan's solution vector
        x = plan.w[2 + node * s:2 + node * s + m.nx]
        return np.array([x[il], x[nq + il], x[2 * nq]])

    def window(x):
        return Manoeuvre(float(x[il]), man.final_length, W * man.dt, intervals=W)

    first = replan(m, p, x0, window(x0), reference, 0, problem, solver, reference=reference)
    assert first.success and first.profile.intervals == W
    def midpoint(jerk, start=(10.0, 0.0, 0.0)):  # (l, l', l''): l''_m = l'' + h j / 2, l'_m = l' + h l''_m / 2
        h, (l, v, a) = man.dt, start
        for j in jerk:
            a_m = a + h * j / 2
            l, v, a = l + h * (v + h * a_m / 2), v + h * a_m, a + h * j
        return np.array([l, v, a])

    np.testing.assert_allclose(midpoint(first.profile.jerk), drive(reference, W), atol=1e-9)
    # 12 intervals on: the previous window covers 8 of the next 20, the reference the other 12
    x12 = simulate_retraction(m, p, x0, replace(first.profile, duration=12 * man.dt, jerk=first.profile.jerk[:12],
                                                torque=first.profile.torque[:12])).x[-1]
    second = replan(m, p, x12, window(x12), first, 12, problem, solver, reference=reference, at=12)
    assert second.success, second.stages
    np.testing.assert_allclose(midpoint(second.profile.jerk, (x12[il], x12[nq + il], x12[2 * nq])),
                               drive(reference, 12 + W), atol=1e-9)
    with pytest.raises(ValueError, match="reference"):
        replan(m, p, x12, window(x12), first, 12, problem, solver, reference=reference, at=50)


def test_plants_depend_on_seed_and_index_and_stay_within_the_uncertainty():
    sc = presets.paper_long()
    u = PlantUncertainty()
    a, b = draw_plants(sc, u, 5, 3), draw_plants(sc, u, 2, 3)
    assert a[:2] == b and a != draw_plants(sc, u, 5, 4)
    EJ = np.array([r[1] for r in a]) / sc.probe.bending_stiffness
    J2 = np.array([r[2] for r in a]) / sc.debris.inertia
    assert np.all(np.abs(EJ - 1) <= 0.1) and np.all(np.abs(J2 - 1) <= 0.2)
    exact = draw_plants(sc, PlantUncertainty(0.0, 0.0, 0.0), 2, 3)
    assert all(r[1:] == (sc.probe.bending_stiffness, sc.debris.inertia, sc.initial.offset) for r in exact)


def _small_study(plants: int = 2, **kwargs):
    sc = presets.paper_long().with_values({"probe.links": 2})
    return study_mpc(sc, Manoeuvre(duration=30.0, intervals=60), replan_every=2.0, plants=plants,
                     uncertainty=PlantUncertainty(0.0, 0.0, 0.0), **kwargs)


#: what the small study reported through the API: its log lines and its progress calls
LOG, DONE = [], []


@pytest.fixture(scope="module")
def small_study():
    return _small_study(log=LOG.append, progress=lambda done, total: DONE.append((done, total)))


def _iterations(line: str) -> int:
    return int(line.split(" after ")[1].split()[0])


@pytest.mark.slow
def test_the_api_reports_the_plants_and_every_plan(small_study):
    """progress(done, total) as plants complete, and a log line per plan of every plant: the
    first, then one per re-plan, their iteration counts those the summary adds up."""
    assert DONE == [(1, 2), (2, 2)]
    assert LOG[0].startswith("the nominal open-loop optimum")
    for plant in small_study.plants:
        lines = [ln for ln in LOG if ln.startswith(f"plant {plant.index}: ")]
        assert lines[0].startswith(f"plant {plant.index}: first plan: ") and len(lines) == 1 + plant.replans
        assert [_iterations(ln) for ln in lines[1:]] == list(plant.iterations)
        assert lines[1].startswith(f"plant {plant.index}: re-plan at 2 s: ")


@pytest.mark.slow
def test_every_plan_the_first_included_runs_within_the_iteration_budget(small_study):
    """A perturbed plant's first plan (about 20 iterations from the nominal plan) is held to
    the budget like every re-plan: no plan of the controller's runs unbounded."""
    lines = []
    sc = presets.paper_long().with_values({"probe.links": 2})
    study = study_mpc(sc, Manoeuvre(duration=30.0, intervals=60), replan_every=2.0, plants=1, seed=3, iterations=3,
                      nominal=small_study.nominal, log=lines.append)
    first = next(ln for ln in lines if "first plan" in ln)
    assert "Maximum_Iterations_Exceeded after 3 iterations" in first, first
    assert max(study.plants[0].iterations) <= 3


@pytest.mark.slow
def test_the_nominal_plant_flown_blind_is_the_open_loop_optimum(small_study):
    s = small_study.summary()
    # every 4 of the 60 intervals, while at least 10 remain: after 4, 8, ..., 48
    assert s.plants == 2 and s.replans == 2 * len(range(4, 60 - 10 + 1, 4))
    # both plants are the nominal scenario: the same numbers, and blind = the open-loop optimum
    a, b = small_study.plants
    assert a.blind_final_vibration_energy_J == b.blind_final_vibration_energy_J
    assert a.mpc_final_vibration_energy_J == pytest.approx(b.mpc_final_vibration_energy_J, rel=1e-9)
    assert s.blind_ratio_mean < 1 and s.mpc_ratio_mean < 1
    assert 0 < s.solve_s_median <= s.solve_s_max and s.real_time_factor > 0


@pytest.mark.slow
def test_cli_mpc_json(capsys):
    argv = ["retract", "--strategy", "mpc", "--links", "2", "--plants", "2", "--duration", "30", "--intervals", "60",
            "--replan-every", "2", "--json"]
    assert main(argv) == 0
    obj = json.loads(capsys.readouterr().out)
    for key in ("solve_s_median", "solve_s_max", "delay_s", "replan_iterations", "real_time_factor", "plants", "blind_ratio_mean", "blind_ratio_std",
                "mpc_ratio_mean", "mpc_ratio_std", "dissipated_energy_J", "final_vibration_energy_J", "estimator",
                "estimation_error"):
        assert key in obj, key
    assert obj["plants"] == 2 and obj["delay_s"] == 0.5  # one interval of 30 s / 60
    assert obj["estimator"] == "none" and obj["estimation_error"] is None  # the plant's own state
    assert obj["estimator_guard"] is None and "estimator_guard" not in obj["per_plant"][0]


def test_replan_period_and_horizon_must_be_whole_intervals():
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=30.0, intervals=60)
    with pytest.raises(ParameterError, match="replan_every"):
        study_mpc(sc, man, replan_every=0.7, plants=1)
    for horizon in (10.25, 1.5, 4.0):  # not whole intervals; shorter than 10 intervals; than replan_every
        with pytest.raises(ParameterError, match="horizon"):
            study_mpc(sc, man, replan_every=4.5, plants=1, horizon=horizon)


def test_replan_delay_must_be_whole_intervals_within_the_period():
    sc = presets.paper_long().with_values({"probe.links": 2})
    man = Manoeuvre(duration=30.0, intervals=60)
    for delay in (0.25, 2.5, -0.5):  # not whole intervals; beyond replan_every; negative
        with pytest.raises(ParameterError, match="delay"):
            study_mpc(sc, man, replan_every=2.0, plants=1, delay=delay)
    with pytest.raises(ParameterError, match="iterations"):
        study_mpc(sc, man, replan_every=2.0, plants=1, iterations=0)


def test_shifted_controls_are_brought_within_their_slew_bounds():
    """Where a shifted plan meets the reference's blocks the torque jumps; the warm start's
    controls keep every step within its bound and the torque can still end within one step of
    zero. Checked on the constraints themselves."""
    U = np.array([[0.0, 0.05, 0.1, -0.1, 0.0, 0.0], [1.0, 2.0, 18.0, 18.0, -5.0, 0.0]])
    steps, bounds = np.array([0.08, 3.0]), np.array([0.1, 50.0])
    V = _within_steps(U, np.array([0.0, 0.0]), steps, bounds, True)
    jumps = np.abs(np.diff(np.c_[np.zeros(2), V], axis=1))
    assert np.all(jumps <= steps[:, None] + 1e-12)
    assert np.all(np.abs(V) <= bounds[:, None] + 1e-12) and abs(V[1, -1]) <= steps[1]
    assert np.array_equal(V[:, :2], U[:, :2])  # the steps already within their bounds are kept
    assert V[1, 2] == 5.0 and V[0, 3] == pytest.approx(0.02)  # clipped to the predecessor's reach


#: the summary's keys that are wall times of this host, not results
WALL_TIMES = {"solve_s_median", "solve_s_max", "real_time_factor", "nominal_solve_s", "wall_s"}


def _results(summary) -> dict:
    obj = summary.to_json()
    for p in obj["per_plant"]:
        p.pop("solve_s_max")
    return {k: v for k, v in obj.items() if k not in WALL_TIMES}


@pytest.mark.slow
def test_the_closed_loop_gives_the_same_answer_under_load(small_study):
    """The controller's work per re-plan is an iteration count, not a clock: the study's first
    plant run as the suite runs it and again beside busy processes (one per core) gives
    identical results, bit for bit."""
    idle = _results(small_study.summary())
    busy = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(2)]
    try:
        loaded = _results(_small_study(plants=1).summary())
    finally:
        for proc in busy:
            proc.kill()
            proc.wait()
    assert idle["replans"] > 0 and idle["delay_s"] == 0.5
    assert json.dumps(loaded["per_plant"][0], sort_keys=True) == json.dumps(idle["per_plant"][0], sort_keys=True)
    assert loaded["delay_s"] == idle["delay_s"] and loaded["replans"] == idle["replans"] / 2


def test_the_prediction_over_the_delay_is_the_transcriptions_motion():
    """casadock.ocp.predict steps the OCP's discretised model: from a planned node state under
    the plan's controls it reaches the plan's next node states (the plan satisfies the same
    equations), and it agrees with a CVODES simulation to the grid's accuracy."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    m = retraction_model(2)
    p = retraction_parameters(m, sc)
    man = Manoeuvre(duration=30.0, intervals=60)
    problem, solver = ControlProblem(torque=True), SolverOptions()
    x0 = mode_state(m, p, 10.0, 1.0)
    base = constant_rate_profile(man)
    fr = output_fractions(problem.degree, problem.scheme)
    plan = optimal_plan(m, p, x0, man, base, simulate_retraction(m, p, x0, base, fractions=fr), problem, solver,
                        "mode", fr, 1e-8)
    s, k = m.nx + 2, 10
    node = lambda i: plan.w[2 + i * s:2 + i * s + m.nx]  # noqa: E731
    two = replace(plan.profile, duration=2 * man.dt, jerk=plan.profile.jerk[k:k + 2],
                  torque=plan.profile.torque[k:k + 2])
    np.testing.assert_allclose(predict(m, p, node(k), two, problem, solver), node(k + 2), atol=1e-8)
    cvodes = simulate_retraction(m, p, node(k), two).x[-1]
    assert np.max(np.abs(predict(m, p, node(k), two, problem, solver) - cvodes)) < 1e-2 * np.max(np.abs(cvodes))


@pytest.mark.slow
def test_the_estimated_closed_loop_is_the_same_for_one_and_two_workers():
    """With the EKF on noisy sensors, every plant's noise and biases are drawn from (seed,
    plant): the plants' results do not depend on the processes that fly them."""
    sc = presets.paper_long().with_values({"probe.links": 2})
    runs = [study_mpc(sc, Manoeuvre(duration=30.0, intervals=60), replan_every=2.0, plants=2, seed=5, workers=w,
                      estimation=Estimation("ekf")).summary() for w in (1, 2)]
    one, two = (_results(s) for s in runs)
    assert one["estimator"] == "ekf" and one["estimation_error"]["rms_J_mean"] > 0
    # the divergence guard's counts are reported, per plant and summed
    guard = one["estimator_guard"]
    assert set(guard) == {"newton_roots_rejected", "gated_samples", "estimator_resets"}
    assert all(sum(p["estimator_guard"][k] for p in one["per_plant"]) == v for k, v in guard.items())
    assert json.dumps(one, sort_keys=True) == json.dumps(two, sort_keys=True)
    # the estimate is of the plant: its E_vib error is a fraction of the E_vib it estimates
    assert one["estimation_error"]["relative_rms_max"] < 0.5
