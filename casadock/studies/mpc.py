"""Closed-loop retraction: a receding-horizon controller on plants that are not its model.

Every ``replan_every`` seconds the controller measures the plant's state. Its plan takes over
``delay`` seconds later (the computation's latency, a whole number of control intervals; by
default one: the controls are held over an interval, so a plan computed during one is flown
from the next); meanwhile the plant flies the plan in force. The controller takes the
measured state's slow part (casadock.studies.latched.optimisation_start), predicts it at the
take-over on its own model (the OCP's discretised nominal model, casadock.ocp.predict) under
that plan, and from there solves the OCP of casadock.ocp over a window of ``horizon`` seconds
(the open-loop plan's grid) on the nominal model, warm-started from its previous plan shifted by
the intervals since (casadock.ocp.replan). A window that ends before the manoeuvre does ends
on the nominal open-loop plan's drive state there (l, l', l''), with E_vib at its end as the
terminal term, so the nominal plan's rest is always a feasible continuation; once the window
reaches the end time T it shrinks with it. It commands both the retraction jerk and the tug's
attitude torque.

Each re-plan runs at most ``iterations`` IPOPT iterations (:data:`ITERATIONS`): its work is a
count, not a clock, so the same command gives the same answer on any host at any load (the
wall times are reported beside it). A re-plan stopped by that budget on a feasible iterate is
flown as it is; one that fails, or stops infeasible, leaves the previous plan in force (and
beyond its window, the nominal plan). Once fewer than 10 intervals remain after the delay the
last plan is flown to the end.

Why a window: over the whole remaining manoeuvre (a shrinking horizon of up to 200 intervals)
a re-plan from a plant whose first modes hold more than the model predicted needed hundreds of
IPOPT iterations, and with the 3 s wall-time limit it then had most stopped infeasible, leaving stale plans in
force (docs/retraction.md "Closed loop").

Each plant is the nominal scenario with the probe's bending stiffness and the debris'
inertia drawn uniformly within the relative ``uncertainty``, and its own latched state: its
own docking from an initial offset drawn about the nominal (so the state the controller
starts from is perturbed as the docking would perturb it). Per plant the study simulates
(CVODES) the constant-rate profile, the nominal open-loop optimum applied blind, and the
controller; E_vib(T) of the last two are reported as ratios to the first.
"""

from __future__ import annotations

import math
import pickle
import statistics
import time
from contextlib import nullcontext
from dataclasses import dataclass, fields, replace

import numpy as np

from ..model import retraction_model, retraction_parameters, slow_part
from ..ocp import OBJECTIVE, WARM_START, ControlProblem, Solution, SolverOptions, output_fractions, predict, replan
from ..ocp import ekf
from ..ocp.transcription import interval_constants
from ..parallel import run_tasks
from ..progress import note, stage
from ..records import Record, omitted
from ..params import ParameterError, Scenario, check, field_label, label, param, require
from ..params.sensors import Sensors
from ..drive import Manoeuvre, Profile, constant_rate_profile
from ..simulate import SUBSTEPS, check_retraction, simulate_retraction
from .latched import check_uniform, damped_from, initial_state, optimal_plan, optimisation_start

#: the fewest intervals a re-plan solves (a Manoeuvre's minimum)
SHORTEST_REPLAN = 10
#: s, the re-plans' window: about a period of the first elastic mode at the full 10 m (0.476
#: rad/s, `casadock modes --lengths 5:10:5`), two at 5 m; the choice is measured in
#: docs/retraction.md "Closed loop"
HORIZON = 15.0
#: IPOPT iterations per re-plan: the controller's work is bounded by a count, not a clock
ITERATIONS = 50
#: what the controller knows of the plant's state: the plant's own (full-state feedback), or
#: an extended Kalman filter's estimate from the sensors (casadock.ocp.ekf)
ESTIMATORS = ("none", "ekf")


@dataclass(frozen=True)
class Estimation:
    """How the controller knows the state: ``estimator`` (:data:`ESTIMATORS`), the ``sensors``
    and the scale of their noise and bias (0: perfect sensors)."""

    estimator: str = param("none", choices=ESTIMATORS, cli="--estimator")
    sensors: Sensors = Sensors()
    noise_scale: float = param(1.0, "1", 0, 1000, cli="--sensor-noise")

    def __post_init__(self):
        check(self)


@dataclass(frozen=True)
class EstimatorGuard(Record):
    """What the estimator's divergence guard did (casadock.ocp.ekf, module docstring): Newton
    roots found off the motion's branch and replaced by the finer step's, samples whose
    innovation was scaled down to the gate, and predictions that failed and reset the
    estimate to its slow part."""

    newton_roots_rejected: int
    gated_samples: int
    estimator_resets: int


@dataclass(frozen=True)
class Track:
    """The estimator's record at every sample (every control interval): the time [s], the
    plant's E_vib [J] (its whole state, on its own parameters), that of the state's first
    resolved modes (casadock.model.slow_part, what the controller plans from) and the
    estimate's (its slow part, on the controller's model), the sample's normalised innovation
    squared (casadock.ocp.ekf.Estimate.nis); and the guard's counts."""

    t: tuple[float, ...]
    true_J: tuple[float, ...]
    true_slow_J: tuple[float, ...]
    estimated_J: tuple[float, ...]
    nis: tuple[float, ...]
    guard: EstimatorGuard

    def error(self) -> "EstimationError":
        """The estimate's E_vib error against the plant's resolved modes: its RMS (over the
        manoeuvre, and from ``ekf.UNRESOLVED_DECAY`` on, once the link modes that the latch
        leaves ringing have decayed), largest and final; its RMS against the whole state; and
        the normalised innovation squared's mean and largest over the samples."""
        t, true = np.asarray(self.t), np.asarray(self.true_slow_J)
        e = np.asarray(self.estimated_J) - true
        rms = lambda v: float(np.sqrt(np.mean(np.square(v))))  # noqa: E731
        settled = t >= ekf.UNRESOLVED_DECAY
        return EstimationError(rms(e), float(np.abs(e).max()), float(e[-1]), rms(e) / rms(true),
                               rms(e[settled]), rms(e[settled]) / rms(true[settled]),
                               rms(np.asarray(self.estimated_J) - np.asarray(self.true_J)),
                               float(np.mean(self.nis)), float(np.max(self.nis)))


@dataclass(frozen=True)
class EstimationError(Record):
    """One plant's E_vib estimation error over the manoeuvre (:meth:`Track.error`)."""

    rms_J: float  # against the plant's resolved modes
    max_J: float
    final_J: float  # at the end, estimated - true
    relative_rms: float  # rms_J over the RMS of the true E_vib (resolved modes)
    settled_rms_J: float  # the same from t = ekf.UNRESOLVED_DECAY on
    settled_relative_rms: float
    rms_against_whole_state_J: float  # against the plant's whole E_vib, its link modes too
    nis_mean: float  # the innovations' r' S^-1 r over the samples: 5 (the channels) if the filter is consistent
    nis_max: float


@dataclass(frozen=True)
class PlantUncertainty:
    """How the plants differ from the controller's model (relative half-widths, uniform; the
    docking's initial offset normal)."""

    bending_stiffness: float = param(0.10, "1", 0, 0.5)  # EJ within +-10 %
    debris_inertia: float = param(0.20, "1", 0, 0.9)  # J2 within +-20 %
    offset_sd: float = param(0.05, "m", 0, 0.5)  # standard deviation of initial.offset about the nominal

    def __post_init__(self):
        check(self, "uncertainty.")


@dataclass(frozen=True)
class Flight:
    """What the controller left in one plant (:func:`fly`)."""

    final_vibration_energy_J: float
    peak_mid_acceleration_m_s2: float
    dissipated_energy_J: float
    solve_s: tuple[float, ...]  # each re-plan's wall time, from the measurement to the plan
    iterations: tuple[int, ...]  # each re-plan's IPOPT iterations
    kept_plans: int  # re-plans that failed or stopped infeasible: the previous plan was kept
    track: Track | None = None  # the estimator's, if any


@dataclass(frozen=True)
class Plant:
    """One drawn plant: its numbers and what each strategy left in it."""

    index: int
    bending_stiffness: float  # N m^2
    debris_inertia: float  # kg m^2
    offset: float  # m
    constant_rate_final_vibration_energy_J: float
    blind_final_vibration_energy_J: float
    mpc_final_vibration_energy_J: float
    mpc_peak_mid_acceleration_m_s2: float
    constant_rate_peak_mid_acceleration_m_s2: float
    mpc_dissipated_energy_J: float
    solve_s: tuple[float, ...]  # each re-plan's wall time, from the measurement to the plan
    iterations: tuple[int, ...]  # each re-plan's IPOPT iterations
    kept_plans: int  # re-plans that failed or stopped infeasible: the previous plan was kept
    track: Track | None = None  # the estimator's, if any

    @property
    def replans(self) -> int:
        return len(self.iterations)

    @property
    def blind_ratio(self) -> float:
        return self.blind_final_vibration_energy_J / self.constant_rate_final_vibration_energy_J

    @property
    def mpc_ratio(self) -> float:
        return self.mpc_final_vibration_energy_J / self.constant_rate_final_vibration_energy_J


@dataclass(frozen=True)
class UncertaintySummary(Record):
    """The plants' :class:`PlantUncertainty`, units in the names."""

    bending_stiffness_rel: float
    debris_inertia_rel: float
    offset_sd_m: float


@dataclass(frozen=True)
class PlantSummary(Record):
    """One plant's numbers and E_vib(T) ratios to its constant rate."""

    index: int
    bending_stiffness_N_m2: float
    debris_inertia_kg_m2: float
    offset_m: float
    constant_rate_final_vibration_energy_J: float
    blind_ratio: float
    mpc_ratio: float
    solve_s_max: float
    ipopt_iterations: int  # over its re-plans
    kept_plans: int
    estimation_error: EstimationError | None = omitted()
    estimator_guard: EstimatorGuard | None = omitted()


@dataclass(frozen=True)
class EstimationSummary(Record):
    """The plants' E_vib estimation errors (:class:`EstimationError`): means and the worst."""

    rms_J_mean: float
    rms_J_max: float
    relative_rms_mean: float
    relative_rms_max: float
    settled_rms_J_mean: float  # from t = ekf.UNRESOLVED_DECAY on
    settled_relative_rms_mean: float
    settled_relative_rms_max: float
    final_J_mean: float  # of |estimated - true| at the end
    rms_against_whole_state_J_mean: float
    nis_mean: float  # of the plants' means
    nis_max: float


@dataclass(frozen=True)
class MPCSummary(Record):
    """The ensemble's figures (:meth:`MPCStudy.summary`); energies the plants' means, peaks
    their largest."""

    strategy: str
    start: str
    status: str  # IPOPT's, of the nominal open-loop plan
    duration_s: float
    from_m: float
    to_m: float
    replan_every_s: float
    horizon_s: float  # the re-plans' window (the manoeuvre's duration: to its end)
    delay_s: float  # from a measurement to the moment its plan takes over
    replan_iterations: int  # IPOPT's iteration budget per re-plan
    estimator: str  # what the controller knows of the state: none (the plant's own) or ekf
    sensor_noise: float  # the scale of the sensors' noise and bias (0: perfect sensors)
    plants: int
    seed: int
    uncertainty: UncertaintySummary
    blind_ratio_mean: float
    blind_ratio_std: float
    mpc_ratio_mean: float
    mpc_ratio_std: float
    final_vibration_energy_J: float
    constant_rate_final_vibration_energy_J: float
    peak_mid_acceleration_m_s2: float
    constant_rate_peak_mid_acceleration_m_s2: float
    dissipated_energy_J: float
    solve_s_median: float
    solve_s_max: float
    real_time_factor: float
    replans: int
    replan_ipopt_iterations: int  # over all re-plans: a count of the work that no load changes
    kept_plans: int
    nominal_solve_s: float
    nominal_ipopt_iterations: int
    estimation_error: EstimationSummary | None  # the estimator's (None without one)
    estimator_guard: EstimatorGuard | None  # its guard's counts over the plants (None without one)
    wall_s: float
    per_plant: tuple[PlantSummary, ...]


@dataclass(frozen=True)
class MPCStudy:
    """The nominal open-loop plan and the plants' closed-loop runs."""

    manoeuvre: Manoeuvre
    replan_every: float  # s
    horizon: float | None  # s, the re-plans' window (None: to the manoeuvre's end)
    delay: float  # s
    iterations: int  # IPOPT's budget per re-plan
    estimation: Estimation
    uncertainty: PlantUncertainty
    seed: int
    nominal: Solution
    nominal_constant_rate_final_vibration_energy_J: float
    plants: tuple[Plant, ...]
    wall_s: float

    def summary(self) -> MPCSummary:
        """The ensemble's mean and std of E_vib(T) / constant rate, blind and closed loop, the
        re-plans' solve times against ``replan_every``, and the real-time factor (all re-plans'
        solve time over the time they covered)."""
        blind = [p.blind_ratio for p in self.plants]
        mpc = [p.mpc_ratio for p in self.plants]
        solves = [s for p in self.plants for s in p.solve_s]
        covered = sum(p.replans for p in self.plants) * self.replan_every
        sd = (lambda v: statistics.stdev(v) if len(v) > 1 else 0.0)  # noqa: E731
        errors = [p.track.error() for p in self.plants if p.track is not None]
        return MPCSummary(
            strategy="mpc",
            start="latched",
            status=self.nominal.status,
            duration_s=self.manoeuvre.duration,
            from_m=self.manoeuvre.initial_length,
            to_m=self.manoeuvre.final_length,
            replan_every_s=self.replan_every,
            horizon_s=self.manoeuvre.duration if self.horizon is None else self.horizon,
            delay_s=self.delay,
            replan_iterations=self.iterations,
            estimator=self.estimation.estimator,
            sensor_noise=self.estimation.noise_scale,
            plants=len(self.plants),
            seed=self.seed,
            uncertainty=UncertaintySummary(self.uncertainty.bending_stiffness, self.uncertainty.debris_inertia,
                                           self.uncertainty.offset_sd),
            blind_ratio_mean=statistics.fmean(blind),
            blind_ratio_std=sd(blind),
            mpc_ratio_mean=statistics.fmean(mpc),
            mpc_ratio_std=sd(mpc),
            final_vibration_energy_J=statistics.fmean(p.mpc_final_vibration_energy_J for p in self.plants),
            constant_rate_final_vibration_energy_J=statistics.fmean(
                p.constant_rate_final_vibration_energy_J for p in self.plants),
            peak_mid_acceleration_m_s2=max(p.mpc_peak_mid_acceleration_m_s2 for p in self.plants),
            constant_rate_peak_mid_acceleration_m_s2=max(p.constant_rate_peak_mid_acceleration_m_s2
                                                         for p in self.plants),
            dissipated_energy_J=statistics.fmean(p.mpc_dissipated_energy_J for p in self.plants),
            solve_s_median=statistics.median(solves) if solves else 0.0,
            solve_s_max=max(solves) if solves else 0.0,
            real_time_factor=sum(solves) / covered if covered else 0.0,
            replans=sum(p.replans for p in self.plants),
            replan_ipopt_iterations=sum(sum(p.iterations) for p in self.plants),
            kept_plans=sum(p.kept_plans for p in self.plants),
            nominal_solve_s=self.nominal.solve_s,
            nominal_ipopt_iterations=self.nominal.iterations,
            estimation_error=estimation_summary(errors) if errors else None,
            estimator_guard=EstimatorGuard(*(sum(getattr(p.track.guard, f.name) for p in self.plants)
                                             for f in fields(EstimatorGuard))) if errors else None,
            wall_s=self.wall_s,
            per_plant=tuple(PlantSummary(p.index, p.bending_stiffness, p.debris_inertia, p.offset,
                                         p.constant_rate_final_vibration_energy_J, p.blind_ratio, p.mpc_ratio,
                                         max(p.solve_s) if p.solve_s else 0.0, sum(p.iterations), p.kept_plans,
                                         e, None if p.track is None else p.track.guard)
                                for p, e in zip(self.plants, errors or [None] * len(self.plants))),
        )


def estimation_summary(errors: list[EstimationError]) -> EstimationSummary:
    """The plants' estimation errors' means and largest."""
    return EstimationSummary(statistics.fmean(e.rms_J for e in errors), max(e.rms_J for e in errors),
                             statistics.fmean(e.relative_rms for e in errors), max(e.relative_rms for e in errors),
                             statistics.fmean(e.settled_rms_J for e in errors),
                             statistics.fmean(e.settled_relative_rms for e in errors),
                             max(e.settled_relative_rms for e in errors),
                             statistics.fmean(abs(e.final_J) for e in errors),
                             statistics.fmean(e.rms_against_whole_state_J for e in errors),
                             statistics.fmean(e.nis_mean for e in errors), max(e.nis_max for e in errors))


def draw_plants(scenario: Scenario, uncertainty: PlantUncertainty, count: int, seed: int) -> list[tuple]:
    """(index, EJ [N m^2], J2 [kg m^2], offset [m]) of ``count`` plants; plant i depends only
    on (seed, i)."""
    out = []
    for i in range(count):
        rng = np.random.default_rng([seed, i])
        u = rng.uniform(-1.0, 1.0, 2)
        out.append((i, scenario.probe.bending_stiffness * (1 + uncertainty.bending_stiffness * u[0]),
                    scenario.debris.inertia * (1 + uncertainty.debris_inertia * u[1]),
                    scenario.initial.offset + uncertainty.offset_sd * float(rng.standard_normal())))
    return out


def _flown(plan: Solution, used: int, nominal: Solution, done: int, count: int, h: float) -> Profile:
    """The next ``count`` intervals' controls: ``plan``'s from its interval ``used``, then,
    where a window's plan ends (it ends on the nominal plan's drive state), the nominal's."""
    own = min(count, plan.profile.intervals - used)
    rest = slice(done + own, done + count)
    return Profile(count * h, np.r_[plan.profile.jerk[used:used + own], nominal.profile.jerk[rest]],
                   np.r_[plan.profile.torque[used:used + own], nominal.profile.torque[rest]])


def fly(scenario: Scenario, plant_scenario: Scenario, x: np.ndarray, manoeuvre: Manoeuvre, problem: ControlProblem,
        solver: SolverOptions, nominal: Solution, replan_every: float, tolerance: float = 1e-8,
        horizon: float | None = None, delay: float = 0.0, iterations: int = ITERATIONS, log=None,
        estimation: Estimation = Estimation(), known: np.ndarray | None = None, seed: tuple = (0,)) -> Flight:
    """The controller on one plant (module docstring) from its state ``x``: E_vib(T), the peak
    mid-probe acceleration, the dissipated energy, and each re-plan's solve time.
    ``horizon`` [s]: the re-plans' window (None: to the manoeuvre's end); ``delay`` [s]: from
    a measurement to the moment its plan takes over; ``iterations``: IPOPT's budget per plan,
    the first (from the plant's latched state, before the retraction starts) included;
    ``log(message)``: a line per plan (the first, then each re-plan: when, IPOPT's status, its
    iterations and wall time). ``estimation``: what the controller knows of the state
    (:class:`Estimation`); with the ``ekf`` it starts from the state ``known`` (the nominal
    latched state), and the sensors' biases and noise are drawn from ``seed``."""
    links = scenario.probe.links
    model = retraction_model(links)
    h, N = manoeuvre.dt, manoeuvre.intervals
    m, lag = round(replan_every / h), round(delay / h)
    H = N if horizon is None else max(SHORTEST_REPLAN, min(N, round(horizon / h)))
    tol = {"reltol": tolerance, "abstol": tolerance}
    p_model = retraction_parameters(model, scenario, damped_from(scenario, manoeuvre))
    p_plant = retraction_parameters(model, plant_scenario, damped_from(plant_scenario, manoeuvre))
    say = log or (lambda msg: None)
    sensing = None if estimation.estimator == "none" else _Sensing(model, problem, p_model, known, h, estimation,
                                                                    seed, x, p_plant)
    seen = (lambda: x) if sensing is None else (lambda: sensing.estimate.x)  # the state the controller knows
    # the first plan, from what the controller knows of the plant's latched state, before the
    # retraction starts: within the same iteration budget as every re-plan (not warm-started:
    # the nominal plan was made for another state), so that no plan's work is unbounded
    x_ocp, p_ocp = optimisation_start(model, p_model, seen(), problem, "latched")
    t0 = time.perf_counter()
    plan = replan(model, p_ocp, x_ocp, replace(manoeuvre, duration=H * h, intervals=H), nominal, 0, problem,
                  replace(solver, max_iter=iterations), reference=nominal)
    say(f"first plan: {plan.status} after {plan.iterations} iterations ({time.perf_counter() - t0:.1f} s)"
        + ("" if plan.profile is not None else "; flying the nominal plan"))
    if plan.profile is None:
        plan = nominal
    budget = replace(solver, max_iter=iterations, ipopt={**solver.ipopt, **WARM_START})
    used, done = 0, 0  # intervals of `plan` already flown; intervals of the manoeuvre flown
    solves, spent, kept, peak, dissipated = [], [], 0, 0.0, 0.0

    def advance(count: int) -> None:
        """The plant flies the plan in force for ``count`` intervals (the estimator samples it
        at every interval's end)."""
        nonlocal x, used, done, peak, dissipated
        if count:
            flown = _flown(plan, used, nominal, done, count, h)
            seg = simulate_retraction(model, p_plant, x, flown, substeps=PLANT_SUBSTEPS, **tol)
            if sensing is not None:
                for k in range(count):
                    sensing.sample(np.array([flown.jerk[k], flown.torque[k]]), seg.x[(k + 1) * PLANT_SUBSTEPS],
                                   (done + k + 1) * h, p_plant)
            x = seg.x[-1]
            peak = max(peak, seg.summary.peak_mid_acceleration_m_s2)
            dissipated += seg.summary.dissipated_energy_J
            used, done = used + count, done + count

    measured = m  # the next measurement, in intervals
    while done < N:
        advance(min(measured, N) - done)
        start = done + lag  # where the plan made from this measurement takes over
        if N - start >= SHORTEST_REPLAN:
            t0 = time.perf_counter()
            x_ocp, p_ocp = optimisation_start(model, p_model, seen(), problem, "latched")
            if lag:
                # the state at `start` as the controller's own model (the OCP's) predicts it under
                # the plan in force, which the plant keeps flying while the controller computes
                x_ocp = predict(model, p_ocp, x_ocp, _flown(plan, used, nominal, done, lag, h), problem, solver,
                                plan.row_scale)
            n = min(H, N - start)
            window = Manoeuvre(float(x_ocp[model.length_index]), manoeuvre.final_length, n * h,
                               intervals=n, ramp=manoeuvre.ramp, bounds=manoeuvre.bounds)
            prev, shift = (plan, used + lag) if used + lag < plan.profile.intervals else (nominal, start)
            new = replan(model, p_ocp, x_ocp, window, prev, shift, problem, budget, reference=nominal, at=start)
            solves.append(time.perf_counter() - t0)
            spent.append(new.iterations)
            say(f"re-plan at {done * h:g} s: {new.status} after {new.iterations} iterations ({solves[-1]:.1f} s)"
                + ("" if new.profile is not None else "; the previous plan kept"))
            advance(lag)
            if new.profile is not None:
                plan, used = new, 0
            else:
                kept += 1
        measured += m
    final = float(model.vibration_energy(x[:model.nq], x[model.nq:2 * model.nq], p_plant))
    return Flight(final, peak, dissipated, tuple(solves), tuple(spent), kept,
                  None if sensing is None else sensing.track())


#: the plant's output points per control interval in the closed loop (the estimator samples
#: the last)
PLANT_SUBSTEPS = 4


class _Sensing:
    """The sensors on the plant and the EKF on the controller's model (casadock.ocp.ekf): one
    sample per control interval, its noise and the sensors' biases drawn from ``seed``."""

    def __init__(self, model, problem: ControlProblem, p_model: np.ndarray, known: np.ndarray, h: float,
                 estimation: Estimation, seed: tuple, x_plant: np.ndarray, p_plant: np.ndarray):
        self.model, self.h, self.p_model = model, h, p_model
        self.start, self.p = optimisation_start(model, p_model, known, problem, "latched")
        self.keep = problem.resolved_modes
        self.fns = ekf.filter_functions(model, problem)
        self.c = interval_constants(self.p, h, np.zeros(len(OBJECTIVE)), np.ones(len(model.free)))
        sensors, scale = estimation.sensors, estimation.noise_scale
        self.noise = scale * np.array(sensors.noise())
        # the filter's R: the sensors' noise (a perfect sensor's floor, ekf.PERFECT), and the
        # link modes' part of the readings, which decays at their damping (ekf.UNRESOLVED)
        self.assumed = np.maximum(self.noise, ekf.PERFECT * np.array(sensors.noise()))
        bias_sd = scale * np.array(sensors.bias())
        self.rng = np.random.default_rng([*seed, 1])
        self.bias = bias_sd * self.rng.standard_normal(len(bias_sd))
        G, spec = ekf.directions(model, self.p, self.start, self.keep)
        self.estimate = ekf.initial_estimate(self.fns, self.start, np.zeros(2 if problem.torque else 1), self.c,
                                             G @ np.diag(spec[:, 0] ** 2) @ G.T, bias_sd)
        self.count = 0
        self.t, self.true, self.true_slow, self.estimated, self.nis = [], [], [], [], []
        self.update(x_plant, 0.0, p_plant)

    def update(self, x_plant: np.ndarray, t: float, p_plant: np.ndarray) -> None:
        """The sample of the plant's state ``x_plant`` at ``t`` [s] corrects the estimate; the
        track records both energies."""
        y = (np.asarray(self.fns.measure(x_plant, self.p_model)[0]).ravel() + self.bias
             + self.noise * self.rng.standard_normal(len(self.noise)))
        R = np.diag(self.assumed**2 + (ekf.unresolved() * np.exp(-t / ekf.UNRESOLVED_DECAY)) ** 2)
        self.estimate = ekf.update_step(self.fns, self.estimate, y, self.p, R)  # gated at ekf.GATE
        E, nq = self.model.vibration_energy, self.model.nq
        slow = slow_part(self.model, p_plant, x_plant, self.keep)
        mine = slow_part(self.model, self.p, self.estimate.x, self.keep)
        self.t.append(t)
        self.true.append(float(E(x_plant[:nq], x_plant[nq:2 * nq], p_plant)))
        self.true_slow.append(float(E(slow[:nq], slow[nq:2 * nq], p_plant)))
        self.estimated.append(float(E(mine[:nq], mine[nq:2 * nq], self.p)))
        self.nis.append(self.estimate.nis)

    def sample(self, u: np.ndarray, x_plant: np.ndarray, t: float, p_plant: np.ndarray) -> None:
        """One interval under the controls ``u`` flown, then the sample of the plant's state
        ``x_plant`` at its end, time ``t`` [s]."""
        if self.count % 10 == 0:  # the modes' directions follow the length every 10 intervals
            G, spec = ekf.directions(self.model, self.p, self.estimate.x, self.keep)
            self.Q = ekf.process_noise(G, spec, self.h)
            # the guard's reset (casadock.ocp.ekf): the slow part, P re-inflated by the start's spread
            self.reset = ekf.Reset(lambda x: slow_part(self.model, self.p, x, self.keep),
                                   G @ np.diag(spec[:, 0] ** 2) @ G.T)
        self.count += 1
        self.estimate = ekf.predict_step(self.fns, self.estimate, u, self.c, self.Q, self.reset)
        self.update(x_plant, t, p_plant)

    def track(self) -> Track:
        e = self.estimate
        return Track(tuple(self.t), tuple(self.true), tuple(self.true_slow), tuple(self.estimated),
                     tuple(self.nis), EstimatorGuard(e.newton_roots_rejected, e.gated_samples, e.estimator_resets))


def _plant(scenario: Scenario, manoeuvre: Manoeuvre, problem: ControlProblem, solver: SolverOptions, nominal: Solution,
           replan_every: float, tolerance: float, horizon: float | None, delay: float, iterations: int, log,
           estimation: Estimation, known: np.ndarray, seed: int, task: tuple) -> Plant:
    index, EJ, J2, offset = task
    say = (lambda msg: log(f"plant {index}: {msg}")) if log else None
    plant = scenario.with_values({"probe.bending_stiffness": EJ, "debris.inertia": J2, "initial.offset": offset})
    model = retraction_model(scenario.probe.links)
    p = retraction_parameters(model, plant, damped_from(plant, manoeuvre))
    x0 = initial_state(plant, model, manoeuvre, "latched")
    tol = {"reltol": tolerance, "abstol": tolerance}
    constant = simulate_retraction(model, p, x0, constant_rate_profile(manoeuvre), **tol)
    blind = simulate_retraction(model, p, x0, nominal.profile, **tol)
    run = fly(scenario, plant, x0, manoeuvre, problem, solver, nominal, replan_every, tolerance, horizon, delay,
              iterations, say, estimation, known, (seed, index))
    return Plant(index, EJ, J2, offset, constant.summary.final_vibration_energy_J,
                 blind.summary.final_vibration_energy_J, run.final_vibration_energy_J, run.peak_mid_acceleration_m_s2,
                 constant.summary.peak_mid_acceleration_m_s2, run.dissipated_energy_J, run.solve_s, run.iterations,
                 run.kept_plans, run.track)


def _pickles(fn) -> bool:
    """Whether ``fn`` can be sent to a worker process."""
    try:
        pickle.dumps(fn)
    except (pickle.PicklingError, AttributeError, TypeError):
        return False
    return True


def study_mpc(scenario: Scenario, manoeuvre: Manoeuvre = Manoeuvre(), problem: ControlProblem | None = None,
              solver: SolverOptions = SolverOptions(),
              replan_every: float = 3.0, plants: int = 20, seed: int = 0,
              uncertainty: PlantUncertainty = PlantUncertainty(), workers: int = 1, tolerance: float = 1e-8,
              log=None, progress=None, nominal: Solution | None = None,
              horizon: float | None = HORIZON, delay: float | None = None,
              iterations: int = ITERATIONS, estimation: Estimation = Estimation()) -> MPCStudy:
    """The nominal open-loop optimum (rate and torque, from the nominal latched start), then
    ``plants`` drawn plants each flown blind and by the controller (module docstring), in
    ``workers`` processes. ``replan_every``, ``horizon`` (None: to the manoeuvre's end) and
    ``delay`` [s] must be whole numbers of the manoeuvre's intervals, the horizon at least
    ``replan_every`` and :data:`SHORTEST_REPLAN` intervals, the delay at most ``replan_every``
    (None: one control interval, module docstring); ``iterations``: IPOPT's budget per plan of
    the controller (the first included); the nominal open-loop optimum runs at most
    ``solver.max_iter`` per stage of its continuation. ``estimation``: what the controller
    knows of the state (:class:`Estimation`). ``nominal``: that open-loop optimum if already
    solved (a successful casadock.retract's ``solution`` for the same scenario, manoeuvre,
    problem and solver options). ``problem`` defaults to rate and torque.

    Progress: ``progress(done, plants)`` as plants complete (default: a stage of
    casadock.progress, shown where it is enabled or on a terminal); ``log(message)`` the
    study's stages and a line per plan of every plant (default: casadock.progress.note). With
    ``workers`` > 1 the plants' lines are logged in the worker processes, through ``log`` where
    it pickles (a module-level function), else through casadock.progress.note: what writes to
    a stream reaches this process's (a worker shares its stderr), what keeps lines in memory
    keeps them in the worker's copy."""
    problem = problem or ControlProblem(torque=True)
    check_uniform(scenario)
    require("plants", plants, "1", 1, 10000, integer=True, cli="--plants")
    require("seed", seed, "1", 0, None, integer=True, cli="--seed")
    require("iterations", iterations, "1", 1, None, integer=True, cli="--replan-iterations")
    every, window = label("replan_every", "--replan-every"), label("horizon", "--horizon")
    per_interval = f"({field_label(Manoeuvre, 'duration')} / {field_label(Manoeuvre, 'intervals')})"
    m = replan_every / manoeuvre.dt
    if not (math.isfinite(m) and m >= 1 and abs(m - round(m)) < 1e-9):
        raise ParameterError(f"{every} = {replan_every!r} s must be a whole number (>= 1) of the control "
                             f"interval {manoeuvre.dt:g} s {per_interval}")
    if horizon is not None:
        k = horizon / manoeuvre.dt if isinstance(horizon, (int, float)) else math.nan
        shortest = max(SHORTEST_REPLAN * manoeuvre.dt, replan_every)
        if not (math.isfinite(k) and abs(k - round(k)) < 1e-9 and horizon >= shortest - 1e-9):
            raise ParameterError(f"{window} = {horizon!r} s is out of range: must be a whole number of the control "
                                 f"interval {manoeuvre.dt:g} s and >= {shortest:g} s ({every}, and "
                                 f"{SHORTEST_REPLAN} intervals)")
        if horizon >= manoeuvre.duration:
            horizon = None
    delay = manoeuvre.dt if delay is None else delay
    lag = delay / manoeuvre.dt if isinstance(delay, (int, float)) else math.nan
    if not (math.isfinite(lag) and abs(lag - round(lag)) < 1e-9 and 0 <= delay <= replan_every + 1e-9):
        raise ParameterError(f"{label('delay', '--delay')} = {delay!r} s is out of range: must be a whole number of "
                             f"the control interval {manoeuvre.dt:g} s in 0..{replan_every:g} s ({every})")
    log = log or note
    plant_log = log if workers == 1 or _pickles(log) else note
    t0 = time.perf_counter()
    model = retraction_model(scenario.probe.links)
    p = retraction_parameters(model, scenario, damped_from(scenario, manoeuvre))
    # before the start's docking: the plants' runs at once on the workers (SUBSTEPS a control
    # interval, the most of the study's simulations)
    check_retraction(model, p, manoeuvre, SUBSTEPS, min(workers, plants))
    log("the nominal open-loop optimum (rate and torque) from the nominal latched state")
    x0 = initial_state(scenario, model, manoeuvre, "latched")
    base = constant_rate_profile(manoeuvre)
    fractions = output_fractions(problem.degree, problem.scheme)
    baseline = simulate_retraction(model, p, x0, base, fractions=fractions, reltol=tolerance, abstol=tolerance)
    if nominal is None:
        nominal = optimal_plan(model, p, x0, manoeuvre, base, baseline, problem, solver, "latched", fractions,
                               tolerance, log)
    if not nominal.success:
        raise RuntimeError(f"IPOPT found no nominal plan ({nominal.status}): the controller has no first plan "
                           "to start from")
    log(f"flying {plants} plant(s), re-planning every {replan_every:g} s ({workers} worker(s))")
    with stage("closed loop: plants") if progress is None else nullcontext(progress) as bar:
        runs = run_tasks(_plant, draw_plants(scenario, uncertainty, plants, seed), workers, progress=bar,
                         shared=(scenario, manoeuvre, problem, solver, nominal, replan_every, tolerance, horizon,
                                 delay, iterations, plant_log, estimation, x0, seed))
    return MPCStudy(manoeuvre, replan_every, horizon, delay, iterations, estimation, uncertainty, seed, nominal,
                    baseline.summary.final_vibration_energy_J, tuple(runs), time.perf_counter() - t0)
