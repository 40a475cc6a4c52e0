"""The retraction study in three dimensions: the spatial docking run to the docking instant,
latched (casadock.model.latch.spatial_latched_state) and reeled in (casadock.simulate.spatial_retraction)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.latch import spatial_latched_state
from ..model.spatial import spatial_model
from ..model.spatial_retraction import SpatialRetractionModel, scenario_model
from ..ocp import ControlProblem, output_fractions
from ..params import ParameterError, Scenario, require, validate
from ..drive import Manoeuvre, Profile, check_manoeuvre, constant_rate_profile
from ..simulate import SimulationOptions
from ..simulate.spatial_docking import SpatialDockingResult, simulate_spatial_docking
from ..simulate.spatial_retraction import FamilyEnergies, SpatialRetractionResult, simulate_spatial_retraction
from .latched import TOLERANCE, check_start, damped_from
from .summary import RetractionStudySummary

#: The strategies the spatial retraction flies so far.
SPATIAL_STRATEGIES = ("constant",)


@dataclass(frozen=True)
class SpatialRetractionStudySummary(RetractionStudySummary):
    """The planar study's figures (casadock.studies.retraction) and the vibration energy by
    family: at the start, and at the end for the strategy and the constant rate."""

    model: str = "spatial"
    initial_vibration_energy_by_family_J: FamilyEnergies | None = None
    final_vibration_energy_by_family_J: FamilyEnergies | None = None
    constant_rate_final_vibration_energy_by_family_J: FamilyEnergies | None = None


@dataclass(frozen=True)
class SpatialRetractionStudy:
    """A spatial retraction by one strategy beside the constant-rate baseline."""

    strategy: str
    manoeuvre: Manoeuvre
    model: SpatialRetractionModel
    parameters: np.ndarray
    baseline: SpatialRetractionResult
    baseline_profile: Profile

    @property
    def result(self) -> SpatialRetractionResult:
        return self.baseline

    def summary(self) -> SpatialRetractionStudySummary:
        s, base = self.result.summary, self.baseline.summary
        return SpatialRetractionStudySummary(
            strategy=self.strategy, start="latched", status="simulated", duration_s=self.manoeuvre.duration,
            from_m=self.manoeuvre.initial_length, to_m=self.manoeuvre.final_length,
            initial_vibration_energy_J=base.initial_vibration_energy_J,
            final_vibration_energy_J=s.final_vibration_energy_J,
            peak_mid_acceleration_m_s2=s.peak_mid_acceleration_m_s2,
            peak_mid_acceleration_time_s=s.peak_mid_acceleration_time_s,
            peak_actuator_force_N=s.peak_actuator_force_N, peak_torque_N_m=s.peak_torque_N_m,
            solve_s=0.0, ipopt_iterations=0,
            constant_rate_final_vibration_energy_J=base.final_vibration_energy_J,
            constant_rate_peak_mid_acceleration_m_s2=base.peak_mid_acceleration_m_s2,
            energy_balance_error_J=s.energy_balance_error_J,
            constant_rate_energy_balance_error_J=base.energy_balance_error_J,
            dissipated_energy_J=s.dissipated_energy_J, constant_rate_dissipated_energy_J=base.dissipated_energy_J,
            output_points_per_interval=(len(self.baseline.t) - 1) // self.manoeuvre.intervals,
            initial_vibration_energy_by_family_J=base.initial_vibration_energy_by_family_J,
            final_vibration_energy_by_family_J=s.final_vibration_energy_by_family_J,
            constant_rate_final_vibration_energy_by_family_J=base.final_vibration_energy_by_family_J,
        )


def spatial_latched_start(scenario: Scenario, model: SpatialRetractionModel, p: np.ndarray,
                          docking: SpatialDockingResult | None = None) -> np.ndarray:
    """x0: the spatial docking of ``scenario`` (``docking``, or run here) to the docking
    instant, latched."""
    docking = docking or simulate_spatial_docking(scenario, SimulationOptions(compiled=True))
    if not docking.docked:
        raise ParameterError(f"the spatial docking of this scenario ended {docking.outcome!r}, not docked: there is "
                             "no latched state to retract from")
    dock = spatial_model(scenario.probe.links)
    return spatial_latched_state(model, p, dock, dock.parameter_vector(scenario), docking.x[-1])


def retract_spatial(scenario: Scenario, manoeuvre: Manoeuvre = Manoeuvre(), strategy: str = "constant",
                    samples: int = 10, tolerance: float = TOLERANCE, log=None,
                    docking: SpatialDockingResult | None = None) -> SpatialRetractionStudy:
    """Retract in three dimensions from the latched start by ``strategy`` (the constant rate so
    far), for ``scenario.probe.links`` links; ``log(message)`` reports progress. ``docking``:
    the scenario's spatial docking if it was run already (else it is run here)."""
    require("strategy", strategy, choices=SPATIAL_STRATEGIES)
    require("samples", samples, "1", 1, 1000, integer=True, cli="--samples")
    require("tolerance", tolerance, "1", 1e-14, 1e-4, cli="--tolerance")
    validate(scenario)
    check_manoeuvre(scenario, manoeuvre)
    check_start(scenario, manoeuvre, "latched")
    say = log or (lambda msg: None)
    model = scenario_model(scenario)
    p = model.parameter_vector(scenario, damped_from(scenario, manoeuvre))
    say("initial state: latched (the spatial docking)")
    x0 = spatial_latched_start(scenario, model, p, docking)
    base = constant_rate_profile(manoeuvre)
    say("simulating the constant-rate retraction (spatial)")
    problem = ControlProblem()
    fractions = output_fractions(problem.degree, problem.scheme, samples)  # the planar study's grid
    baseline = simulate_spatial_retraction(model, p, x0, base.in_space(), fractions=fractions, reltol=tolerance,
                                           abstol=tolerance)
    return SpatialRetractionStudy(strategy, manoeuvre, model, p, baseline, base)
