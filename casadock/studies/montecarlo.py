"""Docking success probability: Monte Carlo over the uncertainty of the initial conditions.

This module holds the runs: each sample is one :func:`casadock.simulate.simulate_docking` run
(there is no second simulation path), classified (:func:`classify`), and a batch's results and
statistics (:func:`run_montecarlo`, :class:`MonteCarloResult`). The samples' initial conditions
are drawn from the distributions of an :class:`~casadock.params.uncertainty.Uncertainty`
(casadock.params.uncertainty, the uncertainty model); the batch's CSV and the paired comparison
of two batches are its output (casadock.report.montecarlo):

======================================  ===============================  ==================
quantity (name in ``[montecarlo]``)     scenario parameter               default
======================================  ===============================  ==================
``offset`` [m]                          ``initial.offset``               normal(0, 0.6)
``speed`` [m/s]                         ``initial.speed``                normal(2, 0.2)
``lateral_speed`` [m/s]                 ``initial.lateral_speed``        normal(0, 0.05)
``tug_attitude_deg`` [deg]              ``initial.tug_attitude_deg``     normal(0, 2)
``debris_attitude_deg`` [deg]           ``initial.debris_attitude_deg``  uniform(-20, 20)
``debris_angular_velocity_deg_s``       ``debris.angular_velocity_deg_s`` uniform(-20, 20)
spatial model only:
``offset_z`` [m]                        ``initial.offset_z``             normal(0, 0.6)
``spin_deg_s`` [deg/s]                  ``debris.spin_deg_s``            uniform(-20, 20)
``tumble_axis_deg`` [deg]               ``debris.tumble_axis_deg``       uniform(-180, 180)
``tug_pitch_deg`` [deg]                 ``initial.tug_pitch_deg``        normal(0, 2)
======================================  ===============================  ==================

(docs/success.md justifies the defaults.) Reproducibility: the uniform variates of all
samples are drawn up front, ``numpy.random.default_rng(seed).random((samples, 6))``, row by
row in the order above, and mapped through each distribution's quantile function. Sample i
therefore depends only on (seed, i) -- not on the number of samples, the backend or the
worker count -- and changing one quantity's distribution leaves the others' draws alone. The
spatial quantities come from a second stream (``default_rng([seed, 1])``), so a spatial batch's
samples are the planar batch's with the four added: the two models can be compared pair by pair.
The long and the short probe see the same samples (common random numbers), so their
outcomes can be compared pair by pair.

Outcome of a sample (:func:`classify`):

* ``missed``: the tip starts outside the nozzle (|offset|, spatial sqrt(offset^2 + offset_z^2),
  >= :func:`casadock.model.max_offset`; not simulated), or it left a plane of the nozzle outside the wall (it went through the
  penalty wall, by more than :data:`WALL_TOLERANCE`), or it left through the exit plane
  without ever touching the wall;
* ``docked``: the tip crossed the throat plane inside the throat;
* ``exited``: the tip bounced back out through the exit plane after touching the wall;
* ``timeout``: none of these within the simulation's time limit;
* ``failed``: the integrator failed (kept, counted and reported; never seen so far).

Backends: ``local`` (in process for one worker, else a process pool) and ``dask``
(``dask.distributed``, an optional extra: ``pip install casadock[dask]``), imported only
when that backend is used.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, fields
from typing import Callable

import numpy as np

from .. import budget
from ..model import max_offset, wall_radius
from ..parallel import run_tasks
from ..params import ParameterError, Scenario, label
from ..params.uncertainty import Uncertainty, check_count, draw_samples, sample_scenario
from ..records import Record
from ..simulate import WALL_TOLERANCE, SimulationOptions, simulate_docking
from ..simulate.options import check_history
from ..simulate.functions import CHOICES, MODELS, docking_functions, model_name
from ..simulate.spatial_docking import simulate_spatial_docking

OUTCOMES = ("docked", "exited", "missed", "timeout", "failed")


#: Lean numerical settings for batch runs (output_step 0.2 ms: the filtered peaks come from
#: the tug's angular velocity and do not alias): a batch wants outcomes, which these give as
#: the defaults (output_step 1e-5 s, tolerances 1e-10) do, for a fraction of their work
#: (docs/performance.md); the costs in peak accuracy are measured in docs/success.md.
#: max_step = 1 ms: without a bound, erk (at 1e-8 and at the default 1e-10 alike) can take
#: one step over a whole grazing contact at the throat's lip, whose stages all miss it, and
#: the tip passes through the wall (docs/success.md; seed 1, sample 915 of the long probe).
MC_OPTIONS = SimulationOptions(output_step=2e-4, reltol=1e-8, abstol=1e-8, max_step=1e-3, compiled=True,
                               diagnostics=False)  # a run records none of the drift figures


@dataclass(frozen=True)
class SampleResult:
    """Outcome and peak loads of one sample (degrees where the name says so, else SI).
    Peaks are None for samples that were not simulated."""

    index: int
    values: tuple[float, ...]  # the sample, in QUANTITIES order and units
    outcome: str  # one of OUTCOMES
    simulated_outcome: str | None  # docked / exited / timeout from simulate_docking; None if not run
    t_event_s: float | None  # s, time of docking / exit
    contacts: int
    peak_tug_angular_acceleration_deg_s2: float | None
    peak_tug_angular_acceleration_filtered_deg_s2: float | None
    peak_first_phase_filtered_deg_s2: float | None
    peak_contact_force_N: float | None
    tip_s_m: float | None  # tip position in the debris frame at the last output point
    tip_zeta_m: float | None
    wall_s: float = field(default=0.0, compare=False)  # s, not part of the (reproducible) result


def classify(scenario: Scenario, simulated_outcome: str, contacts: int, tip_s: float, tip_zeta: float) -> str:
    """The outcome of a simulated sample (module docstring): the simulation's outcome, the
    number of wall contacts, and the tip (s, zeta) [m] at the first output point past the
    throat or exit plane (or at the time limit); in the spatial model zeta is the tip's
    distance from the nozzle's axis."""
    if simulated_outcome in ("timeout", "missed"):
        return simulated_outcome
    outside = abs(tip_zeta) > wall_radius(scenario, tip_s) + WALL_TOLERANCE
    if simulated_outcome == "docked":
        return "missed" if outside else "docked"
    if simulated_outcome == "exited":
        return "missed" if outside or contacts == 0 else "exited"
    raise ValueError(f"unknown simulated outcome {simulated_outcome!r}")


def run_sample(scenario: Scenario, options: SimulationOptions, index: int, row: tuple[float, ...],
               model: str = "planar") -> SampleResult:
    """Simulate (or, if the tip starts outside the nozzle, classify as missed) one sample, in
    the planar or the spatial model (a spatial row holds the spatial quantities too)."""
    wall0 = time.perf_counter()
    row = tuple(float(v) for v in row)
    sc = sample_scenario(scenario, row)
    spatial = model == "spatial"
    offset = math.hypot(sc.initial.offset, sc.initial.offset_z) if spatial else abs(row[0])
    if offset >= max_offset(sc):
        return SampleResult(index, row, "missed", None, None, 0, None, None, None, None, None, None,
                            time.perf_counter() - wall0)
    try:
        r = (simulate_spatial_docking if spatial else simulate_docking)(sc, options)
    except RuntimeError:
        return SampleResult(index, row, "failed", None, None, 0, None, None, None, None, None, None,
                            time.perf_counter() - wall0)
    s = r.summary
    tip = r.tip[-1]
    tip_s, tip_zeta = float(tip[0]), math.hypot(*tip[1:]) if spatial else float(tip[1])
    return SampleResult(
        index, row, classify(sc, r.outcome, s.contacts, tip_s, tip_zeta), r.outcome,
        None if r.outcome == "timeout" else float(r.t_event), int(s.contacts),
        s.peak_tug_angular_acceleration_deg_s2, s.peak_tug_angular_acceleration_filtered_deg_s2,
        s.peak_first_phase_filtered_deg_s2, s.peak_contact_force_N, tip_s, tip_zeta,
        time.perf_counter() - wall0)


def _sample(scenario: Scenario, options: SimulationOptions, model: str,
            task: tuple[int, tuple[float, ...]]) -> SampleResult:
    return run_sample(scenario, options, *task, model=model)


@dataclass(frozen=True)
class PeakStats(Record):
    """Median, 95th percentile and largest of one peak load over a set of runs."""

    median: float
    p95: float
    max: float


@dataclass(frozen=True)
class Peaks(Record):
    """:class:`PeakStats` of each peak load (None over no runs)."""

    peak_tug_angular_acceleration_deg_s2: PeakStats | None
    peak_tug_angular_acceleration_filtered_deg_s2: PeakStats | None
    peak_first_phase_filtered_deg_s2: PeakStats | None
    peak_contact_force_N: PeakStats | None


@dataclass(frozen=True)
class BatchSettings(Record):
    """The numerical settings of a batch's simulations."""

    integrator: str
    output_step_s: float
    reltol: float
    abstol: float
    max_step_s: float
    time_limit_s: float


@dataclass(frozen=True)
class MonteCarloSummary(Record):
    """A batch's figures (:meth:`MonteCarloResult.summary`)."""

    probe_length_m: float
    probe_bending_stiffness_N_m2: float | None  # None: the probe has a profile ([probe.profile])
    links: int
    samples: int
    seed: int
    success_probability: float
    ci95: tuple[float, float]  # Wilson 95 % interval of the success probability
    outcomes: dict[str, int]  # samples by outcome, in OUTCOMES order
    peaks_docked: Peaks
    peaks_simulated: Peaks
    simulated_runs: int
    runs_per_second: float | None  # None when no wall time was measured
    simulated_runs_per_second: float | None
    wall_s: float
    backend: str
    workers: int
    distributions: dict[str, str]  # Uncertainty.describe()
    options: BatchSettings


@dataclass(frozen=True)
class MonteCarloResult:
    """All samples of one scenario, with the settings that produced them."""

    scenario: Scenario
    uncertainty: Uncertainty
    options: SimulationOptions
    seed: int
    backend: str
    workers: int
    runs: tuple[SampleResult, ...]  # by sample index
    wall_s: float
    model: str = "planar"

    @property
    def samples(self) -> int:
        return len(self.runs)

    def counts(self) -> dict[str, int]:
        return {o: sum(r.outcome == o for r in self.runs) for o in OUTCOMES}

    def summary(self) -> MonteCarloSummary:
        """Success probability with its Wilson 95 % interval, outcome counts, peak loads
        (docked runs and all simulated runs), speed, settings."""
        counts = self.counts()
        n, k = self.samples, counts["docked"]
        simulated = [r for r in self.runs if r.simulated_outcome is not None]
        docked = [r for r in self.runs if r.outcome == "docked"]
        o = self.options
        return MonteCarloSummary(
            probe_length_m=self.scenario.probe.length,
            probe_bending_stiffness_N_m2=(None if self.scenario.probe.profile is not None
                                          else self.scenario.probe.bending_stiffness),
            links=self.scenario.probe.links,
            samples=n,
            seed=self.seed,
            success_probability=k / n,
            ci95=wilson_interval(k, n),
            outcomes=counts,
            peaks_docked=_peak_stats(docked),
            peaks_simulated=_peak_stats(simulated),
            simulated_runs=len(simulated),
            runs_per_second=n / self.wall_s if self.wall_s > 0 else None,
            simulated_runs_per_second=len(simulated) / self.wall_s if self.wall_s > 0 else None,
            wall_s=self.wall_s,
            backend=self.backend,
            workers=self.workers,
            distributions=self.uncertainty.describe(self.model == "spatial"),
            options=BatchSettings(o.integrator, o.output_step, o.reltol, o.abstol, o.max_step, o.time_limit),
        )


#: The peak loads a run records and a batch gives statistics of (Peaks).
PEAK_FIELDS = tuple(f.name for f in fields(Peaks))


def _peak_stats(runs) -> Peaks:
    out = {}
    for key in PEAK_FIELDS:
        v = np.array([getattr(r, key) for r in runs], dtype=float)
        out[key] = (None if not v.size else
                    PeakStats(float(np.median(v)), float(np.percentile(v, 95)), float(v.max())))
    return Peaks(**out)


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval of a binomial proportion (95 % for the default z)."""
    if n < 1 or not 0 <= successes <= n:
        raise ValueError(f"need 0 <= successes <= n and n >= 1, not {successes}, {n}")
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


#: Bytes a batch keeps per sample: its drawn row, its task and its result record (a Record of
#: a dozen fields, about 1.5 kB traced), with room for the CSV's and the summary's copies.
SAMPLE_BYTES = 4096


def check_size(scenario: Scenario, samples: int, options: SimulationOptions, workers: int, model: str) -> None:
    """ParameterError (exit 2) unless the batch's records and its ``workers`` runs' histories
    at once fit in this machine's memory (casadock.budget)."""
    check_count("samples", samples, "--samples")
    name = label("samples", "--samples")
    budget.check(samples * SAMPLE_BYTES, f"{name} = {samples} keeps {samples} records",
                 lambda limit: f"{name} must be <= {limit // SAMPLE_BYTES} here")
    m = MODELS[model_name(scenario, model)](scenario.probe.links)
    check_history(options, m.nx + m.outputs.size1_out(0), scenario.probe.links, runs=workers)


def run_montecarlo(
    scenario: Scenario,
    samples: int,
    seed: int,
    uncertainty: Uncertainty | None = None,
    options: SimulationOptions = MC_OPTIONS,
    workers: int = 1,
    backend: str = "local",
    scheduler: str | None = None,
    progress: Callable[[float, float], None] | None = None,
    model: str = "planar",
) -> MonteCarloResult:
    """Run ``samples`` docking simulations of ``scenario`` in the planar or the spatial
    ``model`` with initial conditions drawn from ``uncertainty`` (default :class:`Uncertainty`;
    the spatial model samples its quantities too) by ``seed``.

    ``backend="local"``: in this process for ``workers=1``, else a pool of ``workers``
    processes. ``backend="dask"``: a ``dask.distributed`` cluster at ``scheduler`` (an
    address), or a new LocalCluster of ``workers`` single-threaded processes. The runs, and
    so every result but the timing, are the same whatever the backend and worker count.
    ``progress(done, samples)`` is called as runs complete.
    """
    check_count("workers", workers, "--workers")
    uncertainty = uncertainty or Uncertainty()
    if model not in CHOICES:
        raise ParameterError(f"model must be one of {', '.join(CHOICES)}, not {model!r}")
    check_size(scenario, samples, options, workers, model)
    rows = draw_samples(uncertainty, samples, seed, spatial=model == "spatial")
    tasks = [(i, tuple(float(v) for v in row)) for i, row in enumerate(rows)]
    wall0 = time.perf_counter()
    if workers > 1 and backend == "local":
        # built (compiled) once, before the fork
        docking_functions(scenario.probe.links, options, model_name(scenario, model))
    results = run_tasks(_sample, tasks, workers, backend, scheduler, progress, shared=(scenario, options, model))
    return MonteCarloResult(scenario, uncertainty, options, seed, backend, workers, tuple(results),
                            time.perf_counter() - wall0, model)
