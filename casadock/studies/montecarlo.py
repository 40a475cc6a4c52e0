"""Docking success probability: Monte Carlo over the uncertainty of the initial conditions.

Each sample is one :func:`casadock.simulate.simulate_docking` run (there is no second
simulation path) of a scenario whose initial conditions are drawn from the distributions of
an :class:`Uncertainty`:

======================================  ===============================  ==================
quantity (name in ``[montecarlo]``)     scenario parameter               default
======================================  ===============================  ==================
``offset`` [m]                          ``initial.offset``               normal(0, 0.6)
``speed`` [m/s]                         ``initial.speed``                normal(2, 0.2)
``lateral_speed`` [m/s]                 ``initial.lateral_speed``        normal(0, 0.05)
``tug_attitude_deg`` [deg]              ``initial.tug_attitude_deg``     normal(0, 2)
``debris_attitude_deg`` [deg]           ``initial.debris_attitude_deg``  uniform(-20, 20)
``debris_angular_velocity_deg_s``       ``debris.angular_velocity_deg_s`` uniform(-20, 20)
======================================  ===============================  ==================

(docs/success.md justifies the defaults.) Reproducibility: the uniform variates of all
samples are drawn up front, ``numpy.random.default_rng(seed).random((samples, 6))``, row by
row in the order above, and mapped through each distribution's quantile function. Sample i
therefore depends only on (seed, i) -- not on the number of samples, the backend or the
worker count -- and changing one quantity's distribution leaves the others' draws alone.
The long and the short probe see the same samples (common random numbers), so their
outcomes can be compared pair by pair.

Outcome of a sample (:func:`classify`):

* ``missed``: the tip starts outside the nozzle (|offset| >= :func:`casadock.model.max_offset`; not
  simulated), or it left a plane of the nozzle outside the wall (it went through the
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

import csv
import io
import math
import re
import statistics
import time
from dataclasses import dataclass, field, fields, replace
from typing import Any, Callable

import numpy as np

from ..parallel import run_tasks
from ..model import max_offset, wall_radius
from ..records import Record
from ..params import ParameterError, Scenario, in_range, range_text, spec
from ..simulate import WALL_TOLERANCE, SimulationOptions, simulate_docking
from ..simulate.functions import docking_functions

OUTCOMES = ("docked", "exited", "missed", "timeout", "failed")


#: Lean numerical settings for batch runs (output_step 0.2 ms: the filtered peaks come from
#: the tug's angular velocity and do not alias). Against the defaults (output_step 1e-5 s,
#: tolerances 1e-10) they are ~7x faster (long probe) for the same outcome; the costs in
#: peak accuracy are measured in docs/success.md. max_step = 1 ms: without a bound, erk (at
#: 1e-8 and at the default 1e-10 alike) can take one step over a whole grazing contact at
#: the throat's lip, whose stages all miss it, and the tip passes through the wall
#: (docs/success.md; seed 1, sample 915 of the long probe).
MC_OPTIONS = SimulationOptions(output_step=2e-4, reltol=1e-8, abstol=1e-8, max_step=1e-3, compiled=True,
                               diagnostics=False)  # a run records none of the drift figures


# ----------------------------------------------------------------------------------------
# Distributions


@dataclass(frozen=True)
class Fixed:
    """A constant, in the unit of its quantity."""

    value: float

    def __post_init__(self):
        if not math.isfinite(self.value):
            raise ParameterError(f"fixed(value) needs a finite value, not {self.value!r}")

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return np.full(np.shape(u), float(self.value))

    def support(self) -> tuple[float, float]:
        return (self.value, self.value)

    def __str__(self) -> str:
        return f"fixed({self.value:g})"


@dataclass(frozen=True)
class Normal:
    """Normal distribution: mean and standard deviation (sd >= 0), in the unit of its quantity."""

    mean: float
    sd: float

    def __post_init__(self):
        if not (math.isfinite(self.mean) and math.isfinite(self.sd)):
            raise ParameterError(f"normal(mean, sd) needs a finite mean and sd, not ({self.mean!r}, {self.sd!r})")
        if self.sd < 0:
            raise ParameterError(f"normal(mean, sd) needs sd >= 0 (a standard deviation), not sd = {self.sd:g}")

    def ppf(self, u: np.ndarray) -> np.ndarray:
        if self.sd == 0:
            return np.full(np.shape(u), float(self.mean))
        inv = statistics.NormalDist(self.mean, self.sd).inv_cdf
        return np.array([inv(float(v)) for v in np.ravel(u)]).reshape(np.shape(u))

    def support(self) -> tuple[float, float]:
        return (-math.inf, math.inf) if self.sd else (self.mean, self.mean)

    def __str__(self) -> str:
        return f"normal({self.mean:g}, {self.sd:g})"


@dataclass(frozen=True)
class Uniform:
    """Uniform distribution on [low, high], in the unit of its quantity."""

    low: float
    high: float

    def __post_init__(self):
        if not (math.isfinite(self.low) and math.isfinite(self.high)):
            raise ParameterError(f"uniform(low, high) needs a finite low and high, not ({self.low!r}, {self.high!r})")
        if self.low > self.high:
            raise ParameterError(f"uniform(low, high) needs low <= high, not low = {self.low:g} > high = {self.high:g}")

    def ppf(self, u: np.ndarray) -> np.ndarray:
        return self.low + (self.high - self.low) * np.asarray(u, dtype=float)

    def support(self) -> tuple[float, float]:
        return (self.low, self.high)

    def __str__(self) -> str:
        return f"uniform({self.low:g}, {self.high:g})"


Distribution = Fixed | Normal | Uniform
_KINDS = {"fixed": Fixed, "normal": Normal, "uniform": Uniform}

#: (quantity, scenario parameter, unit), in the order the variates are drawn.
QUANTITIES = (
    ("offset", "initial.offset", "m"),
    ("speed", "initial.speed", "m/s"),
    ("lateral_speed", "initial.lateral_speed", "m/s"),
    ("tug_attitude_deg", "initial.tug_attitude_deg", "deg"),
    ("debris_attitude_deg", "initial.debris_attitude_deg", "deg"),
    ("debris_angular_velocity_deg_s", "debris.angular_velocity_deg_s", "deg/s"),
)
_NAMES = tuple(q for q, _, _ in QUANTITIES)


@dataclass(frozen=True)
class Uncertainty:
    """The distribution of each sampled initial condition (units as the field names say:
    offset m, speeds m/s, attitudes deg, angular velocity deg/s). See docs/success.md."""

    offset: Distribution = Normal(0.0, 0.6)  # m: guidance error; 1 sd = 48 % of R_e (1.25 m)
    speed: Distribution = Normal(2.0, 0.2)  # m/s: the paper's V0 +- 10 %
    lateral_speed: Distribution = Normal(0.0, 0.05)  # m/s: relative-velocity control error
    tug_attitude_deg: Distribution = Normal(0.0, 2.0)  # deg: attitude control error
    debris_attitude_deg: Distribution = Uniform(-20.0, 20.0)  # deg: nozzle phase at arrival
    debris_angular_velocity_deg_s: Distribution = Uniform(-20.0, 20.0)  # deg/s: 2x Table 1, either sense

    def __post_init__(self):
        for name, param, unit in QUANTITIES:
            dist = getattr(self, name)
            if not isinstance(dist, (Fixed, Normal, Uniform)):
                raise ParameterError(f"montecarlo.{name} must be a distribution, not {dist!r}")
            if name == "offset":  # an offset outside the nozzle is a "missed" sample, not an error
                continue
            meta = spec(param)
            if not all(in_range(meta, end) for end in dist.support()):
                if isinstance(dist, Normal) and dist.sd > 0:
                    continue  # unbounded: checked draw by draw in draw_samples
                raise ParameterError(f"montecarlo.{name} = {dist} {unit} reaches outside {param}'s valid range "
                                     f"({range_text(meta)} {unit})")

    def describe(self) -> dict[str, str]:
        """{quantity: "normal(0, 0.6) m", ...}"""
        return {name: f"{getattr(self, name)} {unit}" for name, _, unit in QUANTITIES}


_SPEC = re.compile(r"^\s*(fixed|normal|uniform)\s*\(\s*([^,()]+?)\s*(?:,\s*([^,()]+?)\s*)?\)\s*$", re.I)


def parse_distribution(name: str, value: Any) -> Distribution:
    """A distribution from ``"normal(0, 0.6)"``, ``"uniform(-20, 20)"``, ``"fixed(2)"``, a bare
    number (fixed), or a TOML table ``{normal = [0, 0.6]}`` / ``{kind = "normal", mean = 0, sd = 0.6}``."""
    where = f"montecarlo.{name}"
    if isinstance(value, bool):
        raise ParameterError(f"{where} must be a distribution, not {value!r}")
    if isinstance(value, (int, float)):
        return _build(where, Fixed, [value])
    if isinstance(value, dict):
        value = dict(value)
        if "kind" in value:
            kind = str(value.pop("kind")).lower()
            cls = _KINDS.get(kind)
            if cls is None:
                raise ParameterError(f"{where}: unknown distribution {kind!r}: one of {', '.join(_KINDS)}")
            want = [f.name for f in fields(cls)]
            if sorted(value) != sorted(want) or any(isinstance(v, bool) for v in value.values()):
                raise ParameterError(f"{where}: {kind} needs {', '.join(want)}, not {value!r}")
            try:
                numbers = {k: float(v) for k, v in value.items()}
            except (TypeError, ValueError, OverflowError):
                raise ParameterError(f"{where}: {kind} needs {', '.join(want)} as numbers, not {value!r}") from None
            return _build(where, cls, [numbers[k] for k in want])
        if len(value) == 1:
            kind, args = next(iter(value.items()))
            args = args if isinstance(args, list) else [args]
            value = f"{kind}({', '.join(str(a) for a in args)})"
        else:
            raise ParameterError(f"{where} must be a distribution, not {value!r}")
    text = str(value)
    try:
        number = float(text)
    except ValueError:
        pass
    else:
        return _build(where, Fixed, [number])
    m = _SPEC.match(text)
    if not m:
        raise ParameterError(f"{where} = {text!r}: expected normal(mean, sd), uniform(low, high), fixed(value) "
                             "or a number")
    kind = m.group(1).lower()
    args = [a for a in m.group(2, 3) if a is not None]
    cls = _KINDS[kind]
    if len(args) != len(fields(cls)):
        raise ParameterError(f"{where} = {text!r}: {kind} takes {len(fields(cls))} argument(s)")
    try:
        numbers = [float(a) for a in args]
    except ValueError:
        raise ParameterError(f"{where} = {text!r}: the arguments must be numbers") from None
    return _build(where, cls, numbers)


def _build(where: str, cls, numbers) -> Distribution:
    """``cls(*numbers)``, its complaint (sd < 0, low > high, not finite) prefixed by ``where``."""
    try:
        return cls(*(float(v) for v in numbers))
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None


def uncertainty_from(values: dict[str, Any], base: Uncertainty | None = None) -> Uncertainty:
    """An :class:`Uncertainty` from ``{quantity: distribution}`` (see :func:`parse_distribution`)
    over ``base``. A key ``quantity_field`` (``offset_sd``, ``debris_attitude_deg_high``)
    changes one field of the current distribution. A ``montecarlo.`` prefix is allowed."""
    current = base or Uncertainty()
    changes: dict[str, Distribution] = {}
    partial: list[tuple[str, str, Any]] = []
    for key, val in values.items():
        key = key.removeprefix("montecarlo.")
        if key in _NAMES:
            changes[key] = parse_distribution(key, val)
            continue
        quantity, _, fld = key.rpartition("_")
        if quantity not in _NAMES:
            raise ParameterError(f"unknown Monte Carlo quantity montecarlo.{key}: one of {', '.join(_NAMES)} "
                                 "(or quantity_field, e.g. offset_sd)")
        partial.append((quantity, fld, val))
    current = replace(current, **changes) if changes else current
    for quantity, fld, val in partial:
        dist = getattr(current, quantity)
        names = [f.name for f in fields(dist)]
        if fld not in names:
            raise ParameterError(f"montecarlo.{quantity}_{fld}: montecarlo.{quantity} is {dist}, "
                                 f"whose fields are {', '.join(names)}")
        try:
            if isinstance(val, bool):
                raise TypeError
            number = float(val)
        except (TypeError, ValueError):
            raise ParameterError(f"montecarlo.{quantity}_{fld} must be a number, not {val!r}") from None
        try:
            current = replace(current, **{quantity: replace(dist, **{fld: number})})
        except ParameterError as exc:
            raise ParameterError(f"montecarlo.{quantity}_{fld} = {number:g}: {exc}") from None
    return current


# ----------------------------------------------------------------------------------------
# Samples


def draw_samples(uncertainty: Uncertainty, samples: int, seed: int) -> np.ndarray:
    """(samples, 6) initial conditions, columns in :data:`QUANTITIES` order and units.

    Row i depends only on (seed, i). A normal draw outside its parameter's valid range
    (other than the offset) raises ParameterError: shrink that distribution."""
    _check_count("samples", samples)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"seed must be an integer >= 0, not {seed!r}")
    u = np.random.default_rng(seed).random((samples, len(QUANTITIES)))
    u = np.clip(u, 2.0**-54, 1 - 2.0**-53)  # inv_cdf needs 0 < u < 1
    out = np.column_stack([getattr(uncertainty, q).ppf(u[:, j]) for j, q in enumerate(_NAMES)])
    for j, (name, param, unit) in enumerate(QUANTITIES[1:], start=1):
        meta = spec(param)
        col = out[:, j]
        bad = ~in_range(meta, col)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ParameterError(f"sample {i}: montecarlo.{name} = {getattr(uncertainty, name)} drew {col[i]:g} {unit}, "
                                 f"outside {param}'s valid range ({range_text(meta)} {unit}): narrow the distribution")
    return out


def _check_count(name: str, value) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise ParameterError(f"{name} must be an integer >= 1, not {value!r}")


def sample_scenario(scenario: Scenario, row) -> Scenario:
    """``scenario`` with one row of :func:`draw_samples` applied. Whether the tip starts inside
    the nozzle is the caller's question (:func:`casadock.model.max_offset`)."""
    return scenario.with_values({param: float(v) for (_, param, _), v in zip(QUANTITIES, row)})


# ----------------------------------------------------------------------------------------
# One run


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
    """The outcome of a simulated sample (module docstring): ``simulate_docking``'s outcome,
    the number of wall contacts, and the tip (s, zeta) [m] at the first output point past the
    throat or exit plane (or at the time limit)."""
    if simulated_outcome in ("timeout", "missed"):
        return simulated_outcome
    outside = abs(tip_zeta) > wall_radius(scenario, tip_s) + WALL_TOLERANCE
    if simulated_outcome == "docked":
        return "missed" if outside else "docked"
    if simulated_outcome == "exited":
        return "missed" if outside or contacts == 0 else "exited"
    raise ValueError(f"unknown simulated outcome {simulated_outcome!r}")


def run_sample(scenario: Scenario, options: SimulationOptions, index: int, row: tuple[float, ...]) -> SampleResult:
    """Simulate (or, if the tip starts outside the nozzle, classify as missed) one sample."""
    wall0 = time.perf_counter()
    row = tuple(float(v) for v in row)
    sc = sample_scenario(scenario, row)
    if abs(row[0]) >= max_offset(sc):
        return SampleResult(index, row, "missed", None, None, 0, None, None, None, None, None, None,
                            time.perf_counter() - wall0)
    try:
        r = simulate_docking(sc, options)
    except RuntimeError:
        return SampleResult(index, row, "failed", None, None, 0, None, None, None, None, None, None,
                            time.perf_counter() - wall0)
    s = r.summary
    tip_s, tip_zeta = (float(v) for v in r.tip[-1])
    return SampleResult(
        index, row, classify(sc, r.outcome, s.contacts, tip_s, tip_zeta), r.outcome,
        None if r.outcome == "timeout" else float(r.t_event), int(s.contacts),
        s.peak_tug_angular_acceleration_deg_s2, s.peak_tug_angular_acceleration_filtered_deg_s2,
        s.peak_first_phase_filtered_deg_s2, s.peak_contact_force_N, tip_s, tip_zeta,
        time.perf_counter() - wall0)


def _sample(scenario: Scenario, options: SimulationOptions, task: tuple[int, tuple[float, ...]]) -> SampleResult:
    return run_sample(scenario, options, *task)


# ----------------------------------------------------------------------------------------
# The batch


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
    probe_bending_stiffness_N_m2: float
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
            probe_bending_stiffness_N_m2=self.scenario.probe.bending_stiffness,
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
            distributions=self.uncertainty.describe(),
            options=BatchSettings(o.integrator, o.output_step, o.reltol, o.abstol, o.max_step, o.time_limit),
        )


_PEAKS = tuple(f.name for f in fields(Peaks))


def _peak_stats(runs) -> Peaks:
    out = {}
    for key in _PEAKS:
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
) -> MonteCarloResult:
    """Run ``samples`` docking simulations of ``scenario`` with initial conditions drawn from
    ``uncertainty`` (default :class:`Uncertainty`) by ``seed``.

    ``backend="local"``: in this process for ``workers=1``, else a pool of ``workers``
    processes. ``backend="dask"``: a ``dask.distributed`` cluster at ``scheduler`` (an
    address), or a new LocalCluster of ``workers`` single-threaded processes. The runs, and
    so every result but the timing, are the same whatever the backend and worker count.
    ``progress(done, samples)`` is called as runs complete.
    """
    _check_count("workers", workers)
    uncertainty = uncertainty or Uncertainty()
    rows = draw_samples(uncertainty, samples, seed)
    tasks = [(i, tuple(float(v) for v in row)) for i, row in enumerate(rows)]
    wall0 = time.perf_counter()
    if workers > 1 and backend == "local":
        docking_functions(scenario.probe.links, options)  # built (compiled) once, before the fork
    results = run_tasks(_sample, tasks, workers, backend, scheduler, progress, shared=(scenario, options))
    return MonteCarloResult(scenario, uncertainty, options, seed, backend, workers, tuple(results),
                            time.perf_counter() - wall0)


# ----------------------------------------------------------------------------------------
# Output


def csv_text(result: MonteCarloResult) -> str:
    """One row per sample: the sample, its outcome and peak loads; no timing, so the text is
    identical whatever the backend and worker count. Floats in repr (round-trip) form."""
    cols = (["index"] + [f"{name}_{_unit_tag(unit)}" if not name.endswith(("_deg", "_deg_s")) else name
                         for name, _, unit in QUANTITIES]
            + ["outcome", "simulated_outcome", "t_event_s", "contacts", *_PEAKS, "tip_s_m", "tip_zeta_m"])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for r in result.runs:
        cells = [r.index, *r.values, r.outcome, r.simulated_outcome, r.t_event_s, r.contacts,
                 *(getattr(r, k) for k in _PEAKS), r.tip_s_m, r.tip_zeta_m]
        w.writerow(["" if c is None else (repr(c) if isinstance(c, float) else c) for c in cells])
    return buf.getvalue()


def _unit_tag(unit: str) -> str:
    return unit.replace("/", "_")


def paired(a: MonteCarloResult, b: MonteCarloResult) -> dict:
    """Sample-by-sample comparison of two batches over the same samples (same seed and
    uncertainty): how often only one of them docked, and the exact two-sided McNemar p-value."""
    if [r.values for r in a.runs] != [r.values for r in b.runs]:
        raise ValueError("paired comparison needs the same samples (seed and uncertainty)")
    da = np.array([r.outcome == "docked" for r in a.runs])
    db = np.array([r.outcome == "docked" for r in b.runs])
    only_a, only_b = int((da & ~db).sum()), int((~da & db).sum())
    m = only_a + only_b
    tail = sum(math.comb(m, i) for i in range(min(only_a, only_b) + 1)) / 2**m if m else 1.0
    return {"both": int((da & db).sum()), "neither": int((~da & ~db).sum()), "first_only": only_a,
            "second_only": only_b, "mcnemar_p": min(1.0, 2 * tail)}
