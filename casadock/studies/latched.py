"""The compositions the retraction studies share: the latched start (the docking stage run to
the docking instant and latched: docking -> latch -> retraction), or a pure elastic mode of
the frozen chain; what the optimisation sees of a state; and the open-loop optimal plan."""

from __future__ import annotations


import numpy as np

from ..model import (RetractionModel, chain_model, latched_state, mode_state, retraction_parameters,
                     scenario_retraction_model, slow_part)
from ..model.chain import PROFILED
from ..ocp import ControlProblem, Solution, SolverOptions, optimise
from ..params import ParameterError, Scenario, field_label, require
from ..drive import Manoeuvre, Profile, constant_rate_profile
from ..simulate import (SUBSTEPS, RetractionResult, SimulationOptions, check_retraction, simulate_docking,
                        simulate_retraction)

STARTS = ("latched", "mode")
#: CVODES' tolerance for the study's simulations. With the structure's damping the latched
#: start is regular (tests/test_damping.py) and its E_vib(T) agrees with 1e-12's to about 1e-6
#: (docs/retraction.md); the undamped idealisation (probe.damping_ratio = 0) needs 1e-12, where
#: the top link modes' amplitude at 1e-8 is integration noise.
TOLERANCE = 1e-8


def initial_state(scenario: Scenario, model: RetractionModel, manoeuvre: Manoeuvre, start: str = "latched",
                  mode_energy: float = 1.0) -> np.ndarray:
    """x0 of the retraction. ``latched``: the long-probe docking simulation of ``scenario`` run
    to the docking instant and mapped by :func:`latched_state` (the probe all deployed, so
    ``initial_length`` must be ``probe.length``). ``mode``: the frozen first elastic mode at
    ``initial_length`` with vibration energy ``mode_energy`` [J], at rest otherwise."""
    check_start(scenario, manoeuvre, start, mode_energy)
    p = model.chain.parameter_vector(scenario)
    if start == "mode":
        return mode_state(model, p, manoeuvre.initial_length, mode_energy)
    docking = simulate_docking(scenario, SimulationOptions(compiled=True))
    if not docking.docked:
        raise ParameterError(f"the docking simulation of this scenario ended {docking.outcome!r}, not docked: "
                             "there is no latched state to retract from (use start = mode)")
    dock = None
    if scenario.probe.profile is not None:  # the profiled docking chain's links (casadock.model.links)
        chain = chain_model(PROFILED, scenario.probe.links)
        dock = chain, chain.parameter_vector(scenario)
    return latched_state(model, p, docking.x[-1], dock)


def constant_rate_retraction(scenario: Scenario, manoeuvre: Manoeuvre, start: str = "latched",
                             mode_energy: float = 1.0, fractions=None, tolerance: float = TOLERANCE, log=None,
                             runs: int = 1):
    """The constant-rate retraction of ``manoeuvre`` from the ``start`` state on the scenario's
    model (the profiled chain for a profiled probe): (model, its parameter vector p, x0, the
    constant-rate profile, its simulation), output at ``fractions`` of each interval, CVODES at
    ``tolerance``; ``log(message)`` hears of the stages. Before the start's docking, the run's
    memory and integrator steps are checked for ``runs`` such runs at once (casadock.simulate.check_retraction)."""
    say = log or (lambda msg: None)
    model = scenario_retraction_model(scenario)
    p = retraction_parameters(model, scenario, damped_from(scenario, manoeuvre))
    check_retraction(model, p, manoeuvre, SUBSTEPS if fractions is None else len(fractions), runs)
    base = constant_rate_profile(manoeuvre)
    say(f"initial state: {start}")
    x0 = initial_state(scenario, model, manoeuvre, start, mode_energy)
    say("simulating the constant-rate retraction")
    baseline = simulate_retraction(model, p, x0, base, fractions=fractions, reltol=tolerance, abstol=tolerance)
    return model, p, x0, base, baseline


def check_uniform(scenario: Scenario, what: str = "the receding-horizon controller (--strategy mpc)") -> None:
    """ParameterError for a probe with a profile: ``what`` runs the uniform chain only."""
    if scenario.probe.profile is not None:
        raise ParameterError(f"probe.profile: {what} does not take a probe profile yet (the constant rate and the "
                             "optimal retraction do); leave [probe.profile] out of its scenario")


def check_start(scenario: Scenario, manoeuvre: Manoeuvre, start: str, mode_energy: float = 1.0) -> None:
    """ParameterError unless ``start`` can begin ``manoeuvre`` on the scenario's probe."""
    require("start", start, choices=STARTS)
    if start == "mode":
        require("mode_energy", mode_energy, "J", 0, low_open=True, cli="--mode-energy")
    if start == "latched" and abs(manoeuvre.initial_length - scenario.probe.length) > 1e-9:
        raise ParameterError(f"{field_label(Manoeuvre, 'initial_length')} = {manoeuvre.initial_length:g} m: the latched "
                             "start begins with the "
                             f"whole probe deployed, probe.length = {scenario.probe.length:g} m (or use start = mode)")



def optimisation_start(model: RetractionModel, p: np.ndarray, x: np.ndarray, problem: ControlProblem,
                       start: str) -> tuple[np.ndarray, np.ndarray]:
    """(x, p) the optimisation sees of the state ``x`` and the model ``p``. From the latched
    start its first ``problem.resolved_modes`` elastic modes (casadock.model.slow_part: the
    link modes above carry the docking impact's energy at 10-1100 rad/s, beyond any grid's
    reach) and a Kelvin-Voigt damping D/EJ = ``problem.model_damping`` [s] on top of the
    model's, so that the link modes the grid cannot follow decay there instead of ringing.
    From a pure mode, the state and the model as they are."""
    if start != "latched":
        return x, p
    return slow_part(model, p, x, problem.resolved_modes), model.with_joint_damping(p, problem.model_damping)


def damped_from(scenario: Scenario, manoeuvre: Manoeuvre) -> float:
    """The shortest deployed length [m] the damping series must cover: a quarter of the probe,
    or less if the manoeuvre goes shorter."""
    return min(scenario.probe.length / 4, manoeuvre.final_length, manoeuvre.initial_length)


def optimal_plan(model: RetractionModel, p: np.ndarray, x0: np.ndarray, manoeuvre: Manoeuvre, base: Profile,
                 baseline: RetractionResult, problem: ControlProblem, solver: SolverOptions, start: str, fractions,
                 tolerance: float, log=None) -> Solution:
    """The open-loop optimum from ``x0`` (:func:`optimisation_start` of it), warm-started from
    the constant-rate profile ``base`` and its simulation ``baseline`` (re-simulated on the
    optimisation's model and start from the latched start)."""
    say = log or (lambda msg: None)
    x0_ocp, p_ocp = optimisation_start(model, p, x0, problem, start)
    run = baseline
    if start == "latched":
        say(f"simulating the constant-rate retraction of the latched state's first {problem.resolved_modes} "
            f"modes with D/EJ = {problem.model_damping:g} s (the optimisation's model and start)")
        run = simulate_retraction(model, p_ocp, x0_ocp, base, fractions=fractions, reltol=tolerance, abstol=tolerance)
    say(f"solving the optimal control problem ({manoeuvre.intervals} intervals, {solver.hessian} Hessian)")

    def simulate(profile: Profile, output: np.ndarray) -> RetractionResult:
        """A continuation stage's start: ``profile`` on the optimisation's model and start."""
        return simulate_retraction(model, p_ocp, x0_ocp, profile, fractions=output)

    return optimise(model, p_ocp, x0_ocp, manoeuvre, base, simulate, problem, solver, log=say, baseline_run=run)
