"""The retraction study in three dimensions: the spatial docking run to the docking instant,
latched (casadock.model.latch.spatial_latched_state) and reeled in (casadock.simulate.spatial_retraction)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.latch import spatial_latched_state
from ..model.spatial import spatial_model
from ..model.spatial_retraction import SpatialRetractionModel, scenario_model, spatial_slow_part
from ..model.tug_frame import TugFrameModel, tug_frame_model
from ..ocp import ControlProblem, Solution, SolverOptions, optimise, output_fractions
from ..params import ParameterError, Scenario, require, validate
from ..drive import Manoeuvre, Profile, check_manoeuvre, constant_rate_profile
from ..simulate import SimulationOptions
from ..simulate.spatial_docking import SpatialDockingResult, simulate_spatial_docking
from ..simulate.spatial_retraction import FamilyEnergies, SpatialRetractionResult, simulate_spatial_retraction
from .latched import TOLERANCE, check_start, damped_from
from .summary import OptimisationSummary, RetractionStudySummary

#: The strategies the spatial retraction flies so far.
SPATIAL_STRATEGIES = ("constant", "optimal")
#: The most links the spatial OCP takes so far: its interval functions compile in 2-2.5 min at
#: n = 3, while at n = 10 gcc had not finished after 27 min at 14.6 GB (docs/spatial_retraction.md)
OCP_LINKS = 5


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
    """A spatial retraction by one strategy beside the constant-rate baseline; for the optimal
    strategy, IPOPT's ``solution`` and the simulated ``optimal`` run (None if IPOPT failed)."""

    strategy: str
    manoeuvre: Manoeuvre
    model: SpatialRetractionModel
    parameters: np.ndarray
    baseline: SpatialRetractionResult
    baseline_profile: Profile
    solution: Solution | None = None
    optimal: SpatialRetractionResult | None = None

    @property
    def result(self) -> SpatialRetractionResult | None:
        return self.baseline if self.strategy == "constant" else self.optimal

    def summary(self) -> SpatialRetractionStudySummary:
        base = self.baseline.summary
        s = self.result.summary if self.result is not None else None
        sol = self.solution
        optimisation = None
        if sol is not None:
            optimisation = OptimisationSummary.of(sol, s.final_vibration_energy_J if s else None,
                                                  base.final_vibration_energy_J)
        get = lambda name: getattr(s, name) if s else None  # noqa: E731
        return SpatialRetractionStudySummary(
            strategy=self.strategy, start="latched", status=sol.status if sol else "simulated",
            duration_s=self.manoeuvre.duration,
            from_m=self.manoeuvre.initial_length, to_m=self.manoeuvre.final_length,
            initial_vibration_energy_J=base.initial_vibration_energy_J,
            final_vibration_energy_J=get("final_vibration_energy_J"),
            peak_mid_acceleration_m_s2=get("peak_mid_acceleration_m_s2"),
            peak_mid_acceleration_time_s=get("peak_mid_acceleration_time_s"),
            peak_actuator_force_N=get("peak_actuator_force_N"), peak_torque_N_m=get("peak_torque_N_m"),
            solve_s=sol.solve_s if sol else 0.0, ipopt_iterations=sol.iterations if sol else 0,
            constant_rate_final_vibration_energy_J=base.final_vibration_energy_J,
            constant_rate_peak_mid_acceleration_m_s2=base.peak_mid_acceleration_m_s2,
            energy_balance_error_J=get("energy_balance_error_J"),
            constant_rate_energy_balance_error_J=base.energy_balance_error_J,
            dissipated_energy_J=get("dissipated_energy_J"), constant_rate_dissipated_energy_J=base.dissipated_energy_J,
            output_points_per_interval=(len(self.baseline.t) - 1) // self.manoeuvre.intervals,
            optimisation=optimisation,
            initial_vibration_energy_by_family_J=base.initial_vibration_energy_by_family_J,
            final_vibration_energy_by_family_J=get("final_vibration_energy_by_family_J"),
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
                    problem: ControlProblem = ControlProblem(), solver: SolverOptions = SolverOptions(),
                    samples: int = 10, tolerance: float = TOLERANCE, log=None,
                    docking: SpatialDockingResult | None = None) -> SpatialRetractionStudy:
    """Retract in three dimensions from the latched start by ``strategy`` (constant or optimal:
    the rate, with ``problem.torque`` the tug's torque about its three axes too), for
    ``scenario.probe.links`` links; ``log(message)`` reports progress. ``docking``: the
    scenario's spatial docking if it was run already (else it is run here). The optimum is
    planned on the tug-frame model (casadock.model.tug_frame) from the latched state's slow
    part, as the planar study's (casadock.studies.latched.optimal_plan), and simulated on the
    spatial model from the latched state itself."""
    require("strategy", strategy, choices=SPATIAL_STRATEGIES)
    require("samples", samples, "1", 1, 1000, integer=True, cli="--samples")
    require("tolerance", tolerance, "1", 1e-14, 1e-4, cli="--tolerance")
    validate(scenario)
    check_manoeuvre(scenario, manoeuvre)
    check_start(scenario, manoeuvre, "latched")
    if strategy == "optimal" and scenario.probe.links > OCP_LINKS:
        raise ParameterError(f"probe.links (--links) = {scenario.probe.links} with the spatial optimal strategy: the "
                             f"spatial OCP takes 1 to {OCP_LINKS} links so far (at 10 its functions take over 25 min "
                             "and about 15 GB to compile: docs/spatial_retraction.md)")
    say = log or (lambda msg: None)
    model = scenario_model(scenario)
    p = model.parameter_vector(scenario, damped_from(scenario, manoeuvre))
    say("initial state: latched (the spatial docking)")
    x0 = spatial_latched_start(scenario, model, p, docking)
    base = constant_rate_profile(manoeuvre)
    say("simulating the constant-rate retraction (spatial)")
    fractions = output_fractions(problem.degree, problem.scheme, samples)  # the planar study's grid
    tol = {"reltol": tolerance, "abstol": tolerance}
    baseline = simulate_spatial_retraction(model, p, x0, base.in_space(), fractions=fractions, **tol)
    solution = optimal = None
    if strategy == "optimal":
        solution = _optimal_plan(model, p, x0, manoeuvre, base, problem, solver, fractions, tolerance, say)
        if solution.success:
            say("simulating the optimal retraction (spatial)")
            optimal = simulate_spatial_retraction(model, p, x0, solution.profile, fractions=fractions, **tol)
    return SpatialRetractionStudy(strategy, manoeuvre, model, p, baseline, base, solution, optimal)


@dataclass(frozen=True)
class _Run:
    """A spatial run as the OCP's warm start reads it: the tug-frame model's states."""

    t: np.ndarray
    x: np.ndarray
    mid_acceleration: np.ndarray


def _optimal_plan(model: SpatialRetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, base: Profile,
                  problem: ControlProblem, solver: SolverOptions, fractions, tolerance: float, say) -> Solution:
    """The open-loop optimum from the latched ``x0``: the OCP on the tug-frame model from the
    state's slow part (the first ``problem.resolved_modes`` modes of each bending family and the
    torsion modes in their band: casadock.model.spatial_retraction.spatial_slow_part) with a
    Kelvin-Voigt damping D/EJ = ``problem.model_damping`` on top, warm-started from the
    constant rate simulated on that model and start."""
    ocp: TugFrameModel = tug_frame_model(model.links, model.pieces)
    x_slow = spatial_slow_part(model, p, x0, problem.resolved_modes)
    p_ocp = model.with_joint_damping(p, problem.model_damping)

    def simulate(profile: Profile, output: np.ndarray) -> _Run:
        run = simulate_spatial_retraction(model, p_ocp, x_slow, profile.in_space(), fractions=output,
                                          reltol=tolerance, abstol=tolerance)
        return _Run(run.t, ocp.reduced(run.x), run.mid_acceleration)

    say(f"simulating the constant-rate retraction of the latched state's slow part with D/EJ = "
        f"{problem.model_damping:g} s (the optimisation's model and start)")
    run = simulate(base, fractions)
    say(f"solving the optimal control problem ({manoeuvre.intervals} intervals, {solver.hessian} Hessian, "
        f"{'rate and torque about three axes' if problem.torque else 'rate only'})")
    return optimise(ocp, p_ocp, ocp.reduced(x_slow)[0], manoeuvre, base.in_space(), simulate, problem, solver, log=say,
                    baseline_run=run)
