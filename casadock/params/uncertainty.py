"""The uncertainty of a docking's initial conditions: the distributions of the sampled
quantities (:class:`Fixed`, :class:`Normal`, :class:`Uniform`), their parsing from the
``[montecarlo]`` table of a scenario file and from ``--set montecarlo.QUANTITY=SPEC``
(:func:`parse_distribution`, :func:`uncertainty_from`), the :class:`Uncertainty` that holds one
per quantity (:data:`QUANTITIES`), and the reproducible draw of samples and the scenario of
each (:func:`draw_samples`, :func:`sample_scenario`). The Monte Carlo study
(casadock.studies.montecarlo) runs them; docs/success.md justifies the defaults.
"""

from __future__ import annotations

import math
import re
import statistics
from dataclasses import dataclass, fields, replace
from typing import Any

import numpy as np

from .fields import ParameterError, in_range, label, range_text, require
from .scenario import Scenario, spec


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
#: The quantities only the spatial model samples (casadock.simulate.spatial_docking), drawn from
#: a stream of their own so that a planar and a spatial batch of one seed share the planar six.
SPATIAL_QUANTITIES = (
    ("offset_z", "initial.offset_z", "m"),
    ("spin_deg_s", "debris.spin_deg_s", "deg/s"),
    ("tumble_axis_deg", "debris.tumble_axis_deg", "deg"),
    ("tug_pitch_deg", "initial.tug_pitch_deg", "deg"),
)
_NAMES = tuple(q for q, _, _ in QUANTITIES + SPATIAL_QUANTITIES)
#: Quantities whose draws may fall outside the nozzle (a "missed" sample, not an error).
_OFFSETS = ("offset", "offset_z")


def quantities(spatial: bool = False) -> tuple[tuple[str, str, str], ...]:
    """The sampled quantities (name, scenario parameter, unit) of a planar or a spatial batch."""
    return QUANTITIES + SPATIAL_QUANTITIES if spatial else QUANTITIES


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
    # the spatial model's (SPATIAL_QUANTITIES)
    offset_z: Distribution = Normal(0.0, 0.6)  # m: the same guidance error out of the plane
    spin_deg_s: Distribution = Uniform(-20.0, 20.0)  # deg/s: a spin as large as the tumble, either sense
    tumble_axis_deg: Distribution = Uniform(-180.0, 180.0)  # deg: the tumble's axis, any direction about the debris' axis
    tug_pitch_deg: Distribution = Normal(0.0, 2.0)  # deg: attitude control error, as the yaw's

    def __post_init__(self):
        for name, param, unit in QUANTITIES + SPATIAL_QUANTITIES:
            dist = getattr(self, name)
            if not isinstance(dist, (Fixed, Normal, Uniform)):
                raise ParameterError(f"montecarlo.{name} must be a distribution, not {dist!r}")
            if name in _OFFSETS:  # an offset outside the nozzle is a "missed" sample, not an error
                continue
            meta = spec(param)
            if not all(in_range(meta, end) for end in dist.support()):
                if isinstance(dist, Normal) and dist.sd > 0:
                    continue  # unbounded: checked draw by draw in draw_samples
                raise ParameterError(f"montecarlo.{name} = {dist} {unit} reaches outside {param}'s valid range "
                                     f"({range_text(meta)} {unit})")

    def describe(self, spatial: bool = False) -> dict[str, str]:
        """{quantity: "normal(0, 0.6) m", ...} of a planar or a spatial batch"""
        return {name: f"{getattr(self, name)} {unit}" for name, _, unit in quantities(spatial)}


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


def draw_samples(uncertainty: Uncertainty, samples: int, seed: int, spatial: bool = False) -> np.ndarray:
    """(samples, 6) initial conditions, columns in :data:`QUANTITIES` order and units; spatial,
    (samples, 10), :data:`SPATIAL_QUANTITIES` after them, drawn from a second stream
    (``default_rng([seed, 1])``) so that the first six are the planar batch's.

    Row i depends only on (seed, i). A normal draw outside its parameter's valid range
    (other than the offsets) raises ParameterError: shrink that distribution."""
    check_count("samples", samples, "--samples")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ParameterError(f"{label('seed', '--seed')} must be an integer >= 0, not {seed!r}")
    u = np.random.default_rng(seed).random((samples, len(QUANTITIES)))
    if spatial:
        u = np.hstack([u, np.random.default_rng([seed, 1]).random((samples, len(SPATIAL_QUANTITIES)))])
    u = np.clip(u, 2.0**-54, 1 - 2.0**-53)  # inv_cdf needs 0 < u < 1
    drawn = quantities(spatial)
    out = np.column_stack([getattr(uncertainty, q).ppf(u[:, j]) for j, (q, _, _) in enumerate(drawn)])
    for j, (name, param, unit) in enumerate(drawn):
        if name in _OFFSETS:
            continue
        meta = spec(param)
        col = out[:, j]
        bad = ~in_range(meta, col)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise ParameterError(f"sample {i}: montecarlo.{name} = {getattr(uncertainty, name)} drew {col[i]:g} {unit}, "
                                 f"outside {param}'s valid range ({range_text(meta)} {unit}): narrow the distribution")
    return out


def check_count(name: str, value, cli: str = "") -> None:
    """A count (of samples, of workers) must be an integer >= 1: ParameterError otherwise,
    naming the command-line flag ``cli`` on the command line."""
    require(name, value, "1", 1, None, integer=True, cli=cli)


def sample_scenario(scenario: Scenario, row) -> Scenario:
    """``scenario`` with one row of :func:`draw_samples` applied (planar or spatial, by its
    length). Whether the tip starts inside the nozzle is the caller's question
    (:func:`casadock.model.max_offset`)."""
    return scenario.with_values({param: float(v) for (_, param, _), v in zip(QUANTITIES + SPATIAL_QUANTITIES, row)})
