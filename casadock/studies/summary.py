"""The figures a retraction study reports, planar (casadock.studies.retraction) or spatial
(casadock.studies.spatial_retraction): the records both studies' summaries are made of."""

from __future__ import annotations

from dataclasses import dataclass, fields

from ..analyse import Ensemble
from ..records import Record, merged, omitted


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

    @classmethod
    def of(cls, solution, final: float | None, constant_rate: float) -> OptimisationSummary:
        """From IPOPT's ``solution`` (casadock.ocp.Solution), the optimum's simulated E_vib(T)
        ``final`` [J] (None without a profile) and the constant rate's [J]."""
        ok = solution.success
        return cls(final / constant_rate if final is not None else None,
                   solution.predicted_final_vibration_energy_J if ok else None,
                   solution.predicted_peak_mid_acceleration_m_s2 if ok else None,
                   solution.reference_final_vibration_energy_J, tuple(tuple(stage) for stage in solution.stages))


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
