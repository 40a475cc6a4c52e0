"""The retraction study: a strategy's retraction beside the constant-rate baseline, from the
latched or the first-mode start, optionally as an ensemble of nearby starts."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..analyse import Ensemble, check_ensemble, frequencies_along, nearby_states
from ..model import retraction_model, retraction_parameters, scenario_retraction_model
from ..ocp import ControlProblem, Solution, SolverOptions, output_fractions
from ..params import Scenario, require, validate
from ..parallel import run_tasks
from ..progress import Progress
from ..drive import Manoeuvre, Profile, check_manoeuvre
from ..simulate import SUBSTEPS, RetractionResult, check_grid, simulate_retraction
from .latched import TOLERANCE, check_start, constant_rate_retraction, optimal_plan
from .summary import EnsembleSummary, OptimisationSummary, RetractionStudySummary


STRATEGIES = ("constant", "optimal")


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
            optimisation = OptimisationSummary.of(self.solution, s.final_vibration_energy_J if s else None,
                                                  base.final_vibration_energy_J)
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
    # the runs' memory and steps checked before the start's docking, the ensemble's at once on its workers
    model, p, x0, base, baseline = constant_rate_retraction(scenario, manoeuvre, start, mode_energy, fractions,
                                                            tolerance, say,
                                                            runs=min(workers, 2 * ensemble) if ensemble else 1)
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
    pairs = [(k, i) for i in range(count) for k in range(len(profiles))]
    check_grid(model, profiles[0].intervals, SUBSTEPS if fractions is None else len(fractions),
               min(workers, len(pairs)))  # the runs at once on the workers
    starts = nearby_states(model, x0, count, spread, seed)
    out = run_tasks(_final_energy_and_peak, [(starts[i], profiles[k]) for k, i in pairs], workers,
                    progress=progress, shared=(key, p, fractions, tolerance))
    E = np.zeros((len(profiles), count))
    peak = np.zeros_like(E)
    for (k, i), (e, a) in zip(pairs, out):
        E[k, i], peak[k, i] = e, a
    return Ensemble(spread, seed, E, peak)
