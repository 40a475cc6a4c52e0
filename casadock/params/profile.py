"""A probe of varying cross-section: the ``[probe.profile]`` table (and ``[probe.material]``).

Stations are given in the material coordinate s = ``distance_from_tip`` [m]: the tip is s = 0,
and the deployed part of length l is 0 <= s <= l, so that retraction reels in the root end
(s > l rides stowed with the tug). Between stations every property is linear in s; a step is
two stations at the same distance (the left value belongs to the tip side). Two forms:

- properties: ``bending_stiffness`` EJ [N m^2] and ``mass_per_length`` mu [kg/m] at each
  station, and for the spatial model ``torsional_stiffness`` GJ [N m^2] and
  ``polar_inertia_per_length`` rho J_p [kg m]; where these two are left out, each station
  takes a thin-walled round aluminium tube's with its EJ, as the uniform probe does
  (casadock.params.tube: GJ = EJ/(1 + nu), rho J_p = 2 EJ rho/E);
- tube: ``outer_diameter`` D [m] and ``wall_thickness`` t [m] at each station, with
  ``[probe.material]`` ``youngs_modulus`` E [Pa], ``shear_modulus`` G [Pa] and ``density`` rho
  [kg/m^3]. Each station's section is the exact annulus (outer radius R = D/2, inner
  r = R - t, thick walls and a solid rod t = D/2 included):

      A = pi (R^2 - r^2),  I = pi (R^4 - r^4)/4,  J_p = 2 I,
      EJ = E I,  mu = rho A,  GJ = G J_p,  rho J_p.

  Between stations the four properties are linear, as in the first form (a tube whose
  diameter tapers linearly has EJ quartic in s: give more stations to follow it).

The profile must reach the root of the whole probe (its last station at s >= ``probe.length``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from numbers import Real

from .fields import ParameterError, check, param

#: Poisson's ratio of the probe's material where the scenario gives no torsion [1]
POISSON = 0.33
#: its specific stiffness E/rho [m^2/s^2] (aluminium: 70 GPa / 2700 kg/m^3)
SPECIFIC_STIFFNESS = 2.6e7


def thin_tube_torsion(EJ: float) -> tuple[float, float]:
    """GJ [N m^2] and rho J_p [kg m] of a thin-walled round aluminium tube of bending stiffness
    ``EJ`` [N m^2]: I = pi r^3 t, J_p = 2 I, G = E/(2 (1 + nu)), so GJ = EJ/(1 + nu) and
    rho J_p = 2 EJ rho/E, whatever its mass per length (casadock.params.tube)."""
    return EJ / (1 + POISSON), 2 * EJ / SPECIFIC_STIFFNESS

#: The properties a profile carries at each station: (key, unit, description), in order.
PROPERTIES = (("bending_stiffness", "N m^2", "EJ"), ("mass_per_length", "kg/m", "mu"),
              ("torsional_stiffness", "N m^2", "GJ (spatial model)"),
              ("polar_inertia_per_length", "kg m", "rho J_p (spatial model)"))
#: The tube form's keys per station: (key, unit, description).
TUBE = (("outer_diameter", "m", "D"), ("wall_thickness", "m", "t"))
#: Optional keys of the properties form (unset: the thin-walled tube's, station by station).
TORSION = ("torsional_stiffness", "polar_inertia_per_length")

PREFIX = "probe.profile."


@dataclass(frozen=True)
class Material:
    """The probe's material, for the tube form of the profile."""

    youngs_modulus: float = param(7.0e10, "Pa", 0, low_open=True, source="[probe.material]", doc="E")
    shear_modulus: float = param(2.6e10, "Pa", 0, low_open=True, source="[probe.material]", doc="G")
    density: float = param(2700.0, "kg/m^3", 0, low_open=True, source="[probe.material]", doc="rho")


@dataclass(frozen=True)
class ProbeProfile:
    """The probe's properties at stations s = ``distance_from_tip`` [m], linear between them.

    ``source`` is where the profile came from (a scenario file's path); ``form`` "properties"
    or "tube"; for the tube form ``outer_diameter``, ``wall_thickness`` and ``material`` are
    what was given, and the four properties were computed from them. ``torsion_source`` says
    where the torsion came from.
    """

    distance_from_tip: tuple[float, ...]
    bending_stiffness: tuple[float, ...]
    mass_per_length: tuple[float, ...]
    torsional_stiffness: tuple[float, ...]
    polar_inertia_per_length: tuple[float, ...]
    form: str = "properties"
    outer_diameter: tuple[float, ...] | None = None
    wall_thickness: tuple[float, ...] | None = None
    material: Material | None = None
    source: str = field(default="", compare=False)
    torsion_source: str = field(default="given", compare=False)

    @property
    def reach(self) -> float:
        """The last station's distance from the tip [m]."""
        return self.distance_from_tip[-1]

    def pieces(self, name: str, lo: float, hi: float):
        """(s0, s1, v0, v1) of property ``name`` on each linear piece of [lo, hi] (0 <= lo < hi
        <= reach), clipped to it: v is linear from v0 at s0 to v1 at s1; steps (pieces of no
        length) are skipped."""
        s, v = self.distance_from_tip, getattr(self, name)
        out = []
        for k in range(len(s) - 1):
            a, b = max(s[k], lo), min(s[k + 1], hi)
            if b <= a:
                continue
            slope = (v[k + 1] - v[k]) / (s[k + 1] - s[k])
            out.append((a, b, v[k] + slope * (a - s[k]), v[k] + slope * (b - s[k])))
        return out

    def at(self, name: str, s: float, side: str = "tip") -> float:
        """Property ``name`` at distance ``s`` from the tip; at a step, the value on ``side``
        ("tip" or "root") of it."""
        d, v = self.distance_from_tip, getattr(self, name)
        if side == "tip":
            k = next(k for k in range(len(d) - 1) if s <= d[k + 1])
        else:
            k = next(k for k in range(len(d) - 2, -1, -1) if s >= d[k])
        return v[k] + (v[k + 1] - v[k]) * (s - d[k]) / (d[k + 1] - d[k]) if d[k + 1] > d[k] else v[k + 1]

    def breaks(self, lo: float, hi: float) -> list[float]:
        """lo, the distinct stations strictly inside (lo, hi), hi: where the profile's pieces
        meet (its properties are polynomials between)."""
        inner = sorted({s for s in self.distance_from_tip if lo < s < hi})
        return [lo, *inner, hi]


def _numbers(key: str, value, count: int | None) -> tuple[float, ...]:
    name = PREFIX + key
    if not isinstance(value, (list, tuple)):
        raise ParameterError(f"{name} must be a list of numbers, one per station, not {value!r}")
    if count is not None and len(value) != count:
        raise ParameterError(f"{name} has {len(value)} values: must have one per station of "
                             f"{PREFIX}distance_from_tip ({count})")
    out = []
    for k, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, Real) or not math.isfinite(float(v)):
            raise ParameterError(f"{name}[{k}] must be a finite number, not {v!r}")
        out.append(float(v))
    return tuple(out)


def _positive(key: str, unit: str, values: tuple[float, ...]) -> None:
    for k, v in enumerate(values):
        if not v > 0:
            raise ParameterError(f"{PREFIX}{key}[{k}] = {v:g} {unit} is out of range: must be > 0 {unit}")


def _stations(values: tuple[float, ...]) -> None:
    name = PREFIX + "distance_from_tip"
    if len(values) < 2:
        raise ParameterError(f"{name} has {len(values)} station(s): must have >= 2 (the tip at 0 m and the root)")
    if values[0] != 0:
        raise ParameterError(f"{name}[0] = {values[0]:g} m is out of range: must be 0 m (the tip)")
    for k in range(1, len(values)):
        if values[k] < values[k - 1]:
            raise ParameterError(f"{name} must be sorted (non-decreasing): [{k}] = {values[k]:g} m < "
                                 f"[{k - 1}] = {values[k - 1]:g} m")
        if k >= 2 and values[k] == values[k - 2]:
            raise ParameterError(f"{name}[{k}] = {values[k]:g} m: at most two stations at one distance (a step)")
    if values[-1] == values[-2]:
        raise ParameterError(f"{name}: the last two stations are both at {values[-1]:g} m: a step must have "
                             "a station beyond it")


def tube_section(D: float, t: float, material: Material) -> dict[str, float]:
    """EJ [N m^2], mu [kg/m], GJ [N m^2], rho J_p [kg m] of the annulus of outer diameter ``D``
    and wall ``t`` [m] (module docstring)."""
    R = D / 2
    r = R - t
    area = math.pi * (R * R - r * r)
    second = math.pi * (R**4 - r**4) / 4
    return dict(bending_stiffness=material.youngs_modulus * second, mass_per_length=material.density * area,
                torsional_stiffness=material.shear_modulus * 2 * second,
                polar_inertia_per_length=material.density * 2 * second)


def profile_from_tables(profile: dict, material: dict | None = None, source: str = "") -> ProbeProfile:
    """The validated profile of a ``[probe.profile]`` table (and ``[probe.material]``), from
    ``source``; ParameterError naming the key and its valid range otherwise."""
    if not isinstance(profile, dict):
        raise ParameterError(f"probe.profile must be a table of lists (distance_from_tip = [...], ...), not {profile!r}")
    known = ("distance_from_tip",) + tuple(k for k, _, _ in PROPERTIES) + tuple(k for k, _, _ in TUBE)
    for key in profile:
        if key not in known:
            raise ParameterError(f"unknown parameter {PREFIX + key!r}: probe.profile has {', '.join(known)}")
    if "distance_from_tip" not in profile:
        raise ParameterError(f"{PREFIX}distance_from_tip is missing: the stations [m] from the tip (0) to the root")
    s = _numbers("distance_from_tip", profile["distance_from_tip"], None)
    _stations(s)
    given_props = [k for k, _, _ in PROPERTIES if k in profile]
    given_tube = [k for k, _, _ in TUBE if k in profile]
    if given_props and given_tube:
        raise ParameterError(f"{PREFIX}{given_props[0]} and {PREFIX}{given_tube[0]}: mixed forms; give the "
                             "properties (bending_stiffness, mass_per_length, ...) or the tube (outer_diameter, "
                             "wall_thickness with [probe.material]), not both")
    if given_tube:
        return _tube_profile(profile, material, s, source)
    if material is not None:
        raise ParameterError("probe.material is given but probe.profile has no tube (outer_diameter, "
                             "wall_thickness): the material is read by the tube form only")
    values = {}
    for key, unit, _ in PROPERTIES:
        if key not in profile:
            if key in TORSION:
                continue
            raise ParameterError(f"{PREFIX}{key} [{unit}] is missing: give it at every station "
                                 "(or give the tube form: outer_diameter, wall_thickness, [probe.material])")
        values[key] = _numbers(key, profile[key], len(s))
        _positive(key, unit, values[key])
    torsion_source = "given"
    EJ = values["bending_stiffness"]
    for k, key in enumerate(TORSION):  # unset: the thin-walled tube's, as the uniform probe's
        if key not in values:
            values[key] = tuple(thin_tube_torsion(e)[k] for e in EJ)
            torsion_source = "unset: a thin-walled aluminium tube's at each station (GJ = EJ/(1 + nu), rho J_p = 2 EJ rho/E)"
    return ProbeProfile(distance_from_tip=s, **values, form="properties", source=source, torsion_source=torsion_source)


def _tube_profile(profile: dict, material: dict | None, s, source: str) -> ProbeProfile:
    missing = [k for k, _, _ in TUBE if k not in profile]
    if missing:
        raise ParameterError(f"{PREFIX}{missing[0]} [m] is missing: the tube form needs outer_diameter and "
                             "wall_thickness at every station")
    if material is None:
        raise ParameterError("probe.material is missing: the tube form of probe.profile needs its youngs_modulus, "
                             "shear_modulus and density")
    if not isinstance(material, dict):
        raise ParameterError(f"probe.material must be a table (youngs_modulus = ..., ...), not {material!r}")
    names = ("youngs_modulus", "shear_modulus", "density")
    for key in material:
        if key not in names:
            raise ParameterError(f"unknown parameter {'probe.material.' + key!r}: probe.material has {', '.join(names)}")
    for key in names:
        if key not in material:
            raise ParameterError(f"probe.material.{key} is missing: the tube form needs youngs_modulus [Pa], "
                                 "shear_modulus [Pa] and density [kg/m^3]")
        v = material[key]
        if isinstance(v, bool) or not isinstance(v, Real):
            raise ParameterError(f"probe.material.{key} must be a number, not {v!r}")
    mat = check(Material(**{k: float(material[k]) for k in names}), "probe.material.")
    D = _numbers("outer_diameter", profile["outer_diameter"], len(s))
    t = _numbers("wall_thickness", profile["wall_thickness"], len(s))
    _positive("outer_diameter", "m", D)
    _positive("wall_thickness", "m", t)
    for k, (d, w) in enumerate(zip(D, t)):
        if w > d / 2:
            raise ParameterError(f"{PREFIX}wall_thickness[{k}] = {w:g} m is out of range: must be <= "
                                 f"outer_diameter[{k}]/2 = {d / 2:g} m (a solid rod)")
    sections = [tube_section(d, w, mat) for d, w in zip(D, t)]
    values = {key: tuple(sec[key] for sec in sections) for key, _, _ in PROPERTIES}
    return ProbeProfile(distance_from_tip=s, **values, form="tube", outer_diameter=D, wall_thickness=t,
                        material=mat, source=source, torsion_source="the tube's section and material")
