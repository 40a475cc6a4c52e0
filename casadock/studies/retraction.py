"""The retraction study: a strategy's retraction beside the constant-rate baseline, from the
latched or the first-mode start, optionally as an ensemble of nearby starts."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from ..analyse import Ensemble, check_ensemble, frequencies_along, nearby_states
from ..model import retraction_model, retraction_parameters, scenario_retraction_model
from ..ocp import ControlProblem, Solution, SolverOptions, output_fractions
from ..params import Scenario, require, validate
from ..parallel import run_tasks
from ..progress import Progress
from ..records import Record, merged, omitted
from ..drive import Manoeuvre, Profile, check_manoeuvre
from ..simulate import RetractionResult, simulate_retraction
from .latched import TOLERANCE, check_start, constant_rate_retraction, optimal_plan


STRATEGIES = ("constant", "optimal")


@dataclass(frozen=True)
class OptimisationSummary(Record):
    """The figures only the optimal strategy has; the predictions None when IPOPT failed (an
    unconverged iterate predicts nothing), the ratio None when there is no profile."""

    ratio_to_constant_rate: float | None
    predicted_final_vibration_energy_J: float | None
    predicted_peak_mid_acceleration_m_s2: float | None
    # the optimisation's own model and start (for the latched start: its first modes, damped),
    # at constant rate: the reference of the prediction
    model_constant_rate_final_vibration_energy_J: float
    ipopt_stages: tuple[tuple[int, str, int], ...]  # (intervals, status, iterations) per solve


@dataclass(frozen=True)
class EnsembleSummary(Record):
    """E_vib(T) from nearby starts (:class:`casadock.analyse.Ensemble`): per profile its mean,
    std and standard error of the mean, the peak's mean and std; with the optimal profile, the
    ratio of its mean to the constant rate's and that ratio's standard error."""

    count: int
    spread: float
    seed: int
    constant_rate_final_vibration_energy_J_mean: float
    constant_rate_final_vibration_energy_J_std: float
    constant_rate_final_vibration_energy_J_sem: float
    constant_rate_peak_mid_acceleration_m_s2_mean: float
    constant_rate_peak_mid_acceleration_m_s2_std: float
    optimal_final_vibration_energy_J_mean: float | None = omitted()
    optimal_final_vibration_energy_J_std: float | None = omitted()
    optimal_final_vibration_energy_J_sem: float | None = omitted()
    optimal_peak_mid_acceleration_m_s2_mean: float | None = omitted()
    optimal_peak_mid_acceleration_m_s2_std: float | None = omitted()
    ratio_of_means: float | None = omitted()
    ratio_of_means_se: float | None = omitted()

    @classmethod
    def of(cls, ensemble: Ensemble) -> EnsembleSummary:
        """The summary of an ensemble of the constant-rate profile (row 0) and, if simulated,
        the optimal one (row 1)."""
        profiles = {name: ensemble.statistics(k) for k, name in
                    enumerate(("constant_rate", "optimal")[:ensemble.final_vibration_energy.shape[0]])}
        figures = {f"{name}_{f.name}": getattr(s, f.name) for name, s in profiles.items() for f in fields(s)}
        if "optimal" in profiles:
            figures["ratio_of_means"], figures["ratio_of_means_se"] = ensemble.ratio(1, 0)
        return cls(ensemble.count, ensemble.spread, ensemble.seed, **figures)


@dataclass(frozen=True)
class RetractionStudySummary(Record):
    """A retraction study's figures: the strategy's retraction (None where it has no profile)
    beside the constant-rate baseline (SI)."""

    strategy: str
    start: str
    status: str  # "simulated" (constant) or IPOPT's return status
    duration_s: float
    from_m: float
    to_m: float
    initial_vibration_energy_J: float
    final_vibration_energy_J: float | None
    peak_mid_acceleration_m_s2: float | None  # the peaks from the dense output (casadock.simulate.peaks)
    peak_mid_acceleration_time_s: float | None
    peak_actuator_force_N: float | None
    peak_torque_N_m: float | None
    solve_s: float
    ipopt_iterations: int
    constant_rate_final_vibration_energy_J: float
    constant_rate_peak_mid_acceleration_m_s2: float
    # |T + V - (T + V)(0) - actuator work + dissipated| at the end: the simulation's energy balance
    energy_balance_error_J: float | None
    constant_rate_energy_balance_error_J: float
    # what the structural damping took out of the vibration over the retraction
    dissipated_energy_J: float | None
    constant_rate_dissipated_energy_J: float
    # the histories' points per control interval (retract's samples, with the collocation
    # points); the peaks are not read on them
    output_points_per_interval: int
    optimisation: OptimisationSummary | None = merged()  # the optimal strategy only
    ensemble: EnsembleSummary | None = omitted()  # E_vib(T) from nearby starts


@dataclass(frozen=True)
class RetractionStudy:
    """A retraction by one strategy, with the constant-rate baseline over the same duration.

    ``optimal`` is None for the constant strategy and when IPOPT failed (``solution`` then
    says how); every energy and acceleration is measured by simulating the profile (CVODES),
    not taken from the collocation grid."""

    strategy: str
    start: str
    manoeuvre: Manoeuvre
    baseline: RetractionResult
    baseline_profile: Profile
    solution: Solution | None
    optimal: RetractionResult | None
    frequencies: tuple[np.ndarray, np.ndarray]  # lengths [m], first elastic omegas [rad/s] (modes API)
    # E_vib(T) of the constant-rate (row 0) and the optimal (row 1) profile from nearby starts
    ensemble: Ensemble | None = None

    @property
    def result(self) -> RetractionResult | None:
        return self.baseline if self.strategy == "constant" else self.optimal

    def summary(self) -> RetractionStudySummary:
        res, base = self.result, self.baseline.summary
        s = res.summary if res else None
        optimisation = None
        if self.strategy == "optimal":
            sol = self.solution
            ok = sol.success
            optimisation = OptimisationSummary(
                s.final_vibration_energy_J / base.final_vibration_energy_J if s else None,
                sol.predicted_final_vibration_energy_J if ok else None,
                sol.predicted_peak_mid_acceleration_m_s2 if ok else None,
                sol.reference_final_vibration_energy_J, tuple(tuple(stage) for stage in sol.stages))
        ensemble = EnsembleSummary.of(self.ensemble) if self.ensemble is not None else None
        return RetractionStudySummary(
            strategy=self.strategy,
            start=self.start,
            status="simulated" if self.strategy == "constant" else self.solution.status,
            duration_s=self.manoeuvre.duration,
            from_m=self.manoeuvre.initial_length,
            to_m=self.manoeuvre.final_length,
            initial_vibration_energy_J=base.initial_vibration_energy_J,
            final_vibration_energy_J=s.final_vibration_energy_J if s else None,
            peak_mid_acceleration_m_s2=s.peak_mid_acceleration_m_s2 if s else None,
            peak_mid_acceleration_time_s=s.peak_mid_acceleration_time_s if s else None,
            peak_actuator_force_N=s.peak_actuator_force_N if s else None,
            peak_torque_N_m=s.peak_torque_N_m if s else None,
            solve_s=self.solution.solve_s if self.solution else 0.0,
            ipopt_iterations=self.solution.iterations if self.solution else 0,
            constant_rate_final_vibration_energy_J=base.final_vibration_energy_J,
            constant_rate_peak_mid_acceleration_m_s2=base.peak_mid_acceleration_m_s2,
            energy_balance_error_J=s.energy_balance_error_J if s else None,
            constant_rate_energy_balance_error_J=base.energy_balance_error_J,
            dissipated_energy_J=s.dissipated_energy_J if s else None,
            constant_rate_dissipated_energy_J=base.dissipated_energy_J,
            output_points_per_interval=(len(self.baseline.t) - 1) // self.manoeuvre.intervals,
            optimisation=optimisation,
            ensemble=ensemble,
        )


def retract(scenario, manoeuvre: Manoeuvre = Manoeuvre(), strategy: str = "optimal", start: str = "latched",
            problem: ControlProblem = ControlProblem(), solver: SolverOptions = SolverOptions(),
            mode_energy: float = 1.0, log=None,
            samples: int = 10, tolerance: float = TOLERANCE, ensemble: int = 0, spread: float = 1e-9,
            workers: int = 1) -> RetractionStudy:
    """Retract by ``strategy`` (constant or optimal) from the ``start`` state (latched or mode),
    for ``scenario.probe.links`` links; ``log(message)`` reports progress. A failed IPOPT solve
    gives a study whose ``optimal`` is None and whose status is IPOPT's. The simulations output
    ``samples`` equal points per control interval (and the collocation points); the peaks are
    not read on those but on the integrator's dense output (casadock.simulate.peaks), since the
    link modes that set them are far above the grid's reach. ``tolerance`` is
    CVODES' relative and absolute one: the mid-probe acceleration of the top link modes is
    at the noise level of 1e-8 from the first-mode start (docs/retraction.md).

    ``ensemble`` >= 2 also simulates the profiles from that many starts near x0 (speeds
    perturbed by the relative ``spread``, :func:`casadock.analyse.nearby_states`) in
    ``workers`` processes: from the latched start, whose motion is chaotic, E_vib(T) is a
    distribution, and the ensemble's means and their ratio are the figures that converge."""
    require("strategy", strategy, choices=STRATEGIES)
    require("samples", samples, "1", 1, 1000, integer=True, cli="--samples")
    require("tolerance", tolerance, "1", 1e-14, 1e-4, cli="--tolerance")
    if ensemble:
        check_ensemble(ensemble, spread, workers)
    tol = {"reltol": tolerance, "abstol": tolerance}
    validate(scenario)
    check_manoeuvre(scenario, manoeuvre, allow_extension=problem.extension)
    check_start(scenario, manoeuvre, start, mode_energy)
    say = log or (lambda msg: None)
    fractions = output_fractions(problem.degree, problem.scheme, samples)
    model, p, x0, base, baseline = constant_rate_retraction(scenario, manoeuvre, start, mode_energy, fractions,
                                                            tolerance, say)
    solution = optimal = None
    if strategy == "optimal":
        solution = optimal_plan(model, p, x0, manoeuvre, base, baseline, problem, solver, start, fractions, tolerance,
                                say)
        if solution.success:
            say("simulating the optimal retraction")
            optimal = simulate_retraction(model, p, x0, solution.profile, fractions=fractions, **tol)
    nearby = None
    if ensemble:
        profiles = [base] + ([solution.profile] if optimal is not None else [])
        say(f"simulating {len(profiles)} profile(s) from {ensemble} nearby starts (spread {spread:g}, "
            f"{workers} worker(s))")
        bar = Progress("ensemble")
        nearby = simulate_ensemble(scenario, x0, profiles, ensemble, spread, fractions=fractions,
                                   tolerance=tolerance, workers=workers, progress=bar, parameters=p)
        bar.close()
    freqs = frequencies_along(scenario, *sorted((manoeuvre.final_length, manoeuvre.initial_length)))
    return RetractionStudy(strategy, start, manoeuvre, baseline, base, solution, optimal, freqs, nearby)


def _final_energy_and_peak(key: tuple, p: np.ndarray, fractions, tolerance: float, task) -> tuple[float, float]:
    x, profile = task
    res = simulate_retraction(retraction_model(*key), p, x, profile, fractions=fractions, reltol=tolerance,
                              abstol=tolerance)
    return res.summary.final_vibration_energy_J, res.summary.peak_mid_acceleration_m_s2


def simulate_ensemble(scenario: Scenario, x0: np.ndarray, profiles: list[Profile], count: int,
                      spread: float = 1e-9, seed: int = 0, fractions=None, tolerance: float = 1e-8,
                      workers: int = 1, progress=None, parameters: np.ndarray | None = None) -> Ensemble:
    """Simulate every profile from each of ``count`` :func:`nearby_states` of ``x0``, in
    ``workers`` processes (casadock.parallel); ``progress(done, total)`` after each run.
    ``parameters``: the model's parameter vector (default: the scenario's,
    casadock.model.retraction_parameters)."""
    check_ensemble(count, spread, workers)
    model = scenario_retraction_model(scenario)
    key = (model.chain.links, model.chain.configuration, model.chain.pieces)
    p = retraction_parameters(model, scenario) if parameters is None else parameters
    starts = nearby_states(model, x0, count, spread, seed)
    pairs = [(k, i) for i in range(count) for k in range(len(profiles))]
    out = run_tasks(_final_energy_and_peak, [(starts[i], profiles[k]) for k, i in pairs], workers,
                    progress=progress, shared=(key, p, fractions, tolerance))
    E = np.zeros((len(profiles), count))
    peak = np.zeros_like(E)
    for (k, i), (e, a) in zip(pairs, out):
        E[k, i], peak[k, i] = e, a
    return Ensemble(spread, seed, E, peak)
