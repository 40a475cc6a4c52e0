"""What the closed loop's controller measures of the tug and the probe: the ``[sensors]`` table
of a scenario file and ``--set sensors.KEY=VALUE`` (casadock retract --strategy mpc --estimator).

Five channels, sampled at every control interval (0.3 s at the defaults), each reading
``y = h(x) + b + v``: a constant bias b drawn once per plant, b ~ N(0, bias^2), and white noise
v ~ N(0, noise^2) per sample, both from the plant's seed (casadock.studies.mpc):

* the star tracker: the tug's attitude theta_tug [rad];
* the gyro: its rate theta_tug' [rad/s];
* the reel's encoder: the deployed length l [m] and its rate l' [m/s];
* the strain gauges at the root: the root joint's elastic bending moment [N m], the gauges'
  strain converted with the nominal EJ (a plant's own EJ is unknown to its calibration).

The defaults (1-sigma, ``source`` of each field) are those of flight hardware of the class a
service tug carries; docs/retraction.md "State estimation" gives the arithmetic.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Any

from .fields import ParameterError, check, param


@dataclass(frozen=True)
class Sensors:
    """The channels' 1-sigma white noise per sample and 1-sigma constant bias (module docstring)."""

    # 10 arcsec: a star tracker's cross-boresight accuracy (5-30 arcsec, 1 sigma)
    star_tracker_noise: float = param(5e-5, "rad", 0, 0.1, source="chosen: 10 arcsec (star trackers: 5-30 arcsec)",
                                      doc="attitude noise per sample")
    # 20 arcsec: the tracker's mounting misalignment after calibration
    star_tracker_bias: float = param(1e-4, "rad", 0, 0.1, source="chosen: 20 arcsec (mounting misalignment)",
                                     doc="attitude bias")
    # a fibre-optic gyro's angle random walk 0.01 deg/sqrt(h) over a 0.3 s sample: 5e-6 rad/s, doubled
    gyro_noise: float = param(1e-5, "rad/s", 0, 0.1, source="chosen: angle random walk 0.01 deg/sqrt(h) over 0.3 s, x2",
                              doc="rate noise per sample")
    gyro_bias: float = param(5e-6, "rad/s", 0, 0.1, source="chosen: 1 deg/h (a navigation-grade gyro's residual bias)",
                             doc="rate bias")
    # 0.1 mm: an encoder's quantisation (0.03 mm) with the cable's stretch
    encoder_noise: float = param(1e-4, "m", 0, 0.1, source="chosen: 0.1 mm (quantisation and cable stretch)",
                                 doc="length noise per sample")
    encoder_bias: float = param(1e-3, "m", 0, 0.1, source="chosen: 1 mm (the reel's zero)", doc="length bias")
    # the length differenced over a sample: sqrt(2) 0.1 mm / 0.3 s
    encoder_rate_noise: float = param(5e-4, "m/s", 0, 1, source="chosen: sqrt(2) x the length noise / 0.3 s",
                                      doc="length-rate noise per sample")
    encoder_rate_bias: float = param(0.0, "m/s", 0, 1, source="chosen: 0 (a difference of the biased length has none)",
                                     doc="length-rate bias")
    # 2 microstrain on the section of EJ = 1900 N m^2 (aluminium, outer radius 25 mm):
    # M = eps E J / c = 2e-6 x 1900 / 0.025 = 0.15 N m
    strain_gauge_noise: float = param(0.2, "N m", 0, 1e4, source="chosen: 2 microstrain on the paper's section",
                                      doc="root bending moment noise per sample")
    strain_gauge_bias: float = param(1.0, "N m", 0, 1e4, source="chosen: 13 microstrain (the gauges' thermal drift)",
                                     doc="root bending moment bias")

    def __post_init__(self):
        check(self, "sensors.")

    def noise(self) -> tuple[float, ...]:
        """The channels' noise, in :data:`CHANNELS` order."""
        return tuple(getattr(self, f"{c}_noise") for c in CHANNELS)

    def bias(self) -> tuple[float, ...]:
        """The channels' bias, in :data:`CHANNELS` order."""
        return tuple(getattr(self, f"{c}_bias") for c in CHANNELS)


#: the channels in the order of the measurement vector y
CHANNELS = ("star_tracker", "gyro", "encoder", "encoder_rate", "strain_gauge")
#: the ``[sensors]`` table's keys
KEYS = tuple(f.name for f in fields(Sensors))


def sensors_from(values: dict[str, Any], base: Sensors | None = None) -> Sensors:
    """``base`` (default: :class:`Sensors`) with ``values`` ({key: number or its text}, a
    ``sensors.`` prefix allowed) replaced, checked."""
    changes = {}
    for key, val in values.items():
        key = key.removeprefix("sensors.")
        if key not in KEYS:
            raise ParameterError(f"unknown parameter sensors.{key}: sensors has {', '.join(KEYS)}")
        try:
            if isinstance(val, bool):
                raise TypeError
            changes[key] = float(val)
        except (TypeError, ValueError):
            raise ParameterError(f"sensors.{key} must be a number, not {val!r}") from None
    return replace(base or Sensors(), **changes)
