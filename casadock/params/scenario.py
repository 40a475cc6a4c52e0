"""Parameters of the tug, probe, debris, nozzle, contact and initial state.

Frozen dataclasses, SI units (the one exception says so in its name: ``_deg_s``). Every
field carries its unit, valid range and source; :func:`validate` checks a whole scenario and
raises :class:`ParameterError` naming the parameter, its unit and the valid range.
The same dotted names (``probe.length``) serve the Python API, TOML scenario files and the
command line's ``--set section.key=value``.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from .fields import ParameterError, check, param, range_text, unit_bracket
from .profile import ProbeProfile, profile_from_tables


@dataclass(frozen=True)
class Tug:
    """The space tug: a rigid body carrying the probe root on its axis."""

    mass: float = param(150.0, "kg", 0, low_open=True, source="Table 1", doc="tug mass m1")
    inertia: float = param(100.0, "kg m^2", 0, low_open=True, source="Table 1", doc="tug moment of inertia J1")
    probe_offset: float = param(0.0, "m", 0, source="chosen (tip-mass model: probe retracts into the tug)",
                                doc="probe root ahead of the tug's centre of mass, a")
    axial_inertia: float = param(60.0, "kg m^2", 0, low_open=True,
                                 source="chosen (spatial model: a tug longer along the probe's axis than across)",
                                 doc="tug moment of inertia about the probe's axis (spatial model)")


@dataclass(frozen=True)
class Probe:
    """The deployable elastic probe, modelled as ``links`` rigid links with joint springs EJ/h."""

    length: float = param(10.0, "m", 0, low_open=True, source="Section 4.1", doc="deployed length l")
    bending_stiffness: float = param(1900.0, "N m^2", 0, low_open=True, source="Section 4.1", doc="EJ")
    mass_per_length: float = param(1.0, "kg/m", 0, low_open=True,
                                   source="chosen (consistent with Table 2's first row)", doc="mu")
    # at most 60 (benchmarks/bench_links.py): a first run at n links derives the model (~ n^1.7:
    # 26 s at 60) and compiles it to C (~ n^2.9: 467 s at 60, about 35 min at 100 by that fit, under
    # a load of 4.5), and interpreted it runs 10-14 times as slow (5.7 s a simulated 10 ms at 60)
    links: int = param(10, "1", 1, 60, integer=True, source="chosen (study 5-40)", doc="number of rigid links n",
                       why="beyond 60 links the model's C compilation takes over 8 min and its interpreted run "
                       "10 min a simulated second")
    joint_damping: float = param(0.0, "N m^2 s", 0, source="paper neglects losses",
                                 doc="Kelvin-Voigt bending damping D; each joint gets D/h")
    damping_ratio: float | None = param(None, "1", 0, 1, high_open=True,
                                        source="unset: docking 0 (the paper), retraction 0.01 (booms: 0.5-2 %)",
                                        doc="structural damping, the ratio of critical of every elastic mode")
    torsional_damping_ratio: float | None = param(
        None, "1", 0, 1, high_open=True, source="unset: probe.damping_ratio's (retraction 0.01)",
        doc="structural damping of the torsional modes, the ratio of critical (spatial retraction)")
    torsional_stiffness: float | None = param(None, "N m^2", 0, low_open=True,
                                              source="unset: EJ/(1 + nu), a thin-walled round tube, nu = 0.33",
                                              doc="GJ (spatial model); each joint's twist spring is GJ/h")
    polar_inertia_per_length: float | None = param(
        None, "kg m", 0, low_open=True, source="unset: 2 EJ rho/E, the same tube in aluminium (E/rho = 2.6e7 m^2/s^2)",
        doc="rho J_p, the probe's polar moment of inertia per length (spatial model)")
    #: a probe of varying cross-section ([probe.profile], casadock.params.profile); None: the
    #: uniform probe of the fields above. Not a declared number: it is read and checked whole.
    profile: ProbeProfile | None = None


@dataclass(frozen=True)
class Debris:
    """The spent upper stage: a rigid body with a conical nozzle on its axis."""

    mass: float = param(1500.0, "kg", 0, low_open=True, source="Table 1", doc="debris mass m2")
    inertia: float = param(3000.0, "kg m^2", 0, low_open=True, source="Table 1", doc="debris moment of inertia J2")
    angular_velocity_deg_s: float = param(10.0, "deg/s", -360, 360, source="Table 1",
                                          doc="initial tumbling rate omega0 (counter-clockwise positive)")
    axial_inertia: float = param(1000.0, "kg m^2", 0, low_open=True,
                                 source="chosen (spatial model: a slender stage, axial < transverse)",
                                 doc="debris moment of inertia about its axis (spatial model)")
    spin_deg_s: float = param(0.0, "deg/s", -360, 360, source="paper: 0 (a planar tumble)",
                              doc="initial spin about the debris' own axis (spatial model; with omega0: a nutating tumble)")
    tumble_axis_deg: float = param(0.0, "deg", -180, 180, source="paper: 0 (omega0 about z)",
                                   doc="the axis of omega0 turned about the debris' axis from +z (spatial model)")


@dataclass(frozen=True)
class Nozzle:
    """The cone between the throat plane and the exit plane, distances from the debris centre."""

    exit_radius: float = param(1.25, "m", 0, low_open=True, source="chosen (R_e > y0)", doc="R_e")
    throat_radius: float = param(0.2, "m", 0, low_open=True, source="chosen", doc="R_t")
    exit_distance: float = param(2.5, "m", 0, low_open=True, source="chosen", doc="exit plane from debris centre")
    throat_distance: float = param(1.0, "m", 0, source="chosen", doc="throat plane from debris centre")


@dataclass(frozen=True)
class Contact:
    """Penalty contact of the probe tip on the nozzle wall (paper eqs. 2-3)."""

    stiffness: float = param(1e8, "N/m", 0, low_open=True, source="Table 1", doc="c_N")
    damping: float = param(0.0, "N s/m", 0, source="paper neglects losses", doc="k_N")
    friction: float = param(0.0, "1", 0, 2, source="paper: frictionless", doc="Coulomb coefficient (0: off)")
    friction_velocity: float = param(0.01, "m/s", 0, low_open=True, source="chosen",
                                     doc="slip speed of the tanh regularisation of friction")
    tip_radius: float = param(0.0, "m", 0, source="paper: point tip", doc="radius of the spherical tip")


@dataclass(frozen=True)
class Initial:
    """Initial relative state (Section 4.2, Fig. 6)."""

    offset: float = param(1.0, "m", source="Section 4.2",
                          doc="lateral offset y0 of the probe tip from the nozzle axis, on the exit plane")
    offset_z: float = param(0.0, "m", source="paper: 0 (in the plane)",
                            doc="offset of the probe tip from the nozzle axis out of the plane, on the exit plane (spatial model)")
    tug_pitch_deg: float = param(0.0, "deg", -60, 60, source="paper: 0 (axes parallel)",
                                 doc="the tug (and straight probe) axis pitched about y, after tug_attitude_deg about z "
                                 "(spatial model)")
    speed: float = param(2.0, "m/s", 0, low_open=True, source="Section 4.2",
                         doc="approach speed V0 of tug and probe along the line of approach (+x)")
    lateral_speed: float = param(0.0, "m/s", -10, 10, source="paper: 0",
                                 doc="tug and probe velocity across the line of approach (+y)")
    tug_attitude_deg: float = param(0.0, "deg", -60, 60, source="paper: 0 (axes parallel)",
                                    doc="misalignment of the tug (and straight probe) axis from the line of approach")
    debris_attitude_deg: float = param(0.0, "deg", -60, 60, source="paper: 0 (nozzle facing the tug)",
                                       doc="initial rotation of the nozzle axis from the line of approach")


@dataclass(frozen=True)
class Scenario:
    """Everything a simulation needs, by section."""

    tug: Tug = field(default_factory=Tug)
    probe: Probe = field(default_factory=Probe)
    debris: Debris = field(default_factory=Debris)
    nozzle: Nozzle = field(default_factory=Nozzle)
    contact: Contact = field(default_factory=Contact)
    initial: Initial = field(default_factory=Initial)

    def value(self, name: str) -> float:
        """The value of a dotted parameter name, e.g. ``"probe.length"``."""
        section, key = _split(name)
        return getattr(getattr(self, section), key)

    def with_values(self, values: dict[str, Any]) -> "Scenario":
        """A copy with some dotted parameters replaced, validated. ``probe.profile`` takes a
        :class:`ProbeProfile`, or the ``[probe.profile]`` table as a dict (with ``probe.material``
        beside it for the tube form)."""
        values = _with_profile(values)
        sections: dict[str, dict[str, Any]] = {}
        for name, val in values.items():
            if name == "probe.profile":
                sections.setdefault("probe", {})["profile"] = val
                continue
            section, key = _split(name)
            sections.setdefault(section, {})[key] = _coerce(name, val)
        new = replace(self, **{s: replace(getattr(self, s), **kv) for s, kv in sections.items()})
        validate(new)
        return new


SECTIONS = tuple(f.name for f in fields(Scenario))
#: The parameters only the spatial model reads (the planar model would ignore them).
SPATIAL_ONLY = ("tug.axial_inertia", "probe.torsional_stiffness", "probe.polar_inertia_per_length",
                "probe.torsional_damping_ratio",
                "debris.axial_inertia", "debris.spin_deg_s", "debris.tumble_axis_deg", "initial.offset_z",
                "initial.tug_pitch_deg")
#: each section's keys, in order (read once: a Scenario() per lookup cost most of value())
_KEYS = {section: tuple(f.name for f in fields(getattr(Scenario(), section))) for section in SECTIONS}


#: The uniform probe's properties that a profile replaces (given with one: an error).
PROFILED = ("probe.bending_stiffness", "probe.mass_per_length", "probe.torsional_stiffness",
            "probe.polar_inertia_per_length")


def _with_profile(values: dict[str, Any]) -> dict[str, Any]:
    """``values`` with a ``probe.profile`` table (and ``probe.material``) made a ProbeProfile;
    a uniform property beside the profile is an error, not silently superseded."""
    if "probe.material" in values and "probe.profile" not in values:
        raise ParameterError("probe.material is given without probe.profile: the material is read by the "
                             "profile's tube form (outer_diameter, wall_thickness) only")
    if "probe.profile" not in values:
        return values
    values = dict(values)
    table, material = values.pop("probe.profile"), values.pop("probe.material", None)
    clash = [name for name in PROFILED if name in values]
    if clash and table is not None:
        raise ParameterError(f"{clash[0]} and probe.profile both give the probe's {clash[0].split('.')[1]}: "
                             "with a profile, give it at the profile's stations")
    if table is not None and not isinstance(table, ProbeProfile):
        table = profile_from_tables(table, material, source="Scenario.with_values")
    values["probe.profile"] = table
    return values


def _split(name: str) -> tuple[str, str]:
    section, _, key = name.partition(".")
    if section not in SECTIONS or not key:
        raise ParameterError(f"unknown parameter {name!r}: names are section.key with section one of "
                             f"{', '.join(SECTIONS)} (see `casadock params`)")
    known = _KEYS[section]
    if key not in known:
        raise ParameterError(f"unknown parameter {name!r}: {section} has {', '.join(known)}")
    return section, key


def spec(name: str) -> dict:
    section, key = _split(name)
    cls = type(getattr(Scenario(), section))
    return next(f for f in fields(cls) if f.name == key).metadata


def _coerce(name: str, value: Any):
    meta = spec(name)
    kind = "an integer" if meta["integer"] else "a number"
    if isinstance(value, bool):  # a TOML boolean is not a number (True would be 1)
        raise ParameterError(f"{name} must be {kind}{unit_bracket(meta['unit'])}, not the boolean {str(value).lower()}")
    try:
        if meta["integer"]:
            if isinstance(value, float) and not value.is_integer():
                raise ValueError
            return int(value)
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name} must be {kind}{unit_bracket(meta['unit'])} ({range_text(meta)}), "
                             f"not {value!r}") from None


def iter_parameters(scenario: Scenario):
    """(name, value, metadata) for every declared number, in vocabulary order (the profile,
    a table, is ``scenario.probe.profile``)."""
    for section in SECTIONS:
        obj = getattr(scenario, section)
        for f in fields(obj):
            if "kind" in f.metadata:
                yield f"{section}.{f.name}", getattr(obj, f.name), f.metadata


def validate(scenario: Scenario) -> Scenario:
    """Check every range and the cross-parameter conditions; return the scenario."""
    if not isinstance(scenario, Scenario):
        raise ParameterError(f"scenario must be a casadock Scenario (casadock.presets.paper_long(), or "
                             f"Scenario().with_values({{...}})), not {type(scenario).__name__}")
    for section in SECTIONS:
        check(getattr(scenario, section), f"{section}.")
    _check_profile(scenario.probe)
    nz, c = scenario.nozzle, scenario.contact
    if nz.exit_radius <= nz.throat_radius:
        raise ParameterError(
            f"nozzle.exit_radius = {nz.exit_radius:g} m must be > nozzle.throat_radius = {nz.throat_radius:g} m")
    if nz.exit_distance <= nz.throat_distance:
        raise ParameterError(
            f"nozzle.exit_distance = {nz.exit_distance:g} m must be > nozzle.throat_distance = {nz.throat_distance:g} m")
    if c.tip_radius >= nz.throat_radius:
        raise ParameterError(
            f"contact.tip_radius = {c.tip_radius:g} m must be < nozzle.throat_radius = {nz.throat_radius:g} m "
            "(the tip must fit through the throat)")
    return scenario


def _check_profile(probe: Probe) -> None:
    """The profile is a ProbeProfile reaching the root, and no uniform torsion is set beside it."""
    profile = probe.profile
    if profile is None:
        return
    if not isinstance(profile, ProbeProfile):
        raise ParameterError(f"probe.profile must be a casadock ProbeProfile or a [probe.profile] table, "
                             f"not {type(profile).__name__}")
    if profile.reach < probe.length:
        raise ParameterError(f"probe.profile.distance_from_tip ends at {profile.reach:g} m: must reach the root, "
                             f">= probe.length = {probe.length:g} m")
    for name in ("torsional_stiffness", "polar_inertia_per_length"):
        if getattr(probe, name) is not None:
            raise ParameterError(f"probe.{name} and probe.profile both give the probe's {name}: "
                                 "with a profile, give it at the profile's stations")


def read_scenario_file(path: str | Path) -> dict[str, Any]:
    """The values of a TOML scenario file (``[section]`` tables of ``key = value``) as dotted
    names, unvalidated: sections other than the scenario's (``[montecarlo]``) pass through."""
    if str(path) == "":
        raise ParameterError("scenario file '': the path is empty (give a FILE.toml)")
    path = Path(path)
    where = f"scenario file {str(path)!r}"
    try:
        text = path.read_bytes().decode("utf-8-sig")  # a byte-order mark, as some editors write, is not TOML
        data = tomllib.loads(text)
    except FileNotFoundError:
        raise ParameterError(f"{where} does not exist") from None
    except IsADirectoryError:
        raise ParameterError(f"{where} is a directory, not a TOML file") from None
    except OSError as exc:
        raise ParameterError(f"{where} cannot be read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise ParameterError(f"{where} is not UTF-8 text (byte {exc.start}): TOML files are UTF-8") from None
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"{where} is not valid TOML: {str(exc).splitlines()[0]}") from None
    except RecursionError:
        raise ParameterError(f"{where} is nested too deeply to read as TOML") from None
    values = {}
    for section, table in data.items():
        if not isinstance(table, dict):
            raise ParameterError(f"scenario file {str(path)!r}: top-level key {section!r} must be a "
                                 f"[section] table, one of {', '.join(SECTIONS)}")
        for key, val in table.items():
            values[f"{section}.{key}"] = val
    if "probe.profile" in values:  # [probe.profile] and [probe.material]: one profile, from this file
        values["probe.profile"] = profile_from_tables(values["probe.profile"], values.pop("probe.material", None),
                                                      source=str(path))
    return values


def load_scenario(path: str | Path, base: Scenario | None = None) -> Scenario:
    """Read a TOML scenario file (sections as in the vocabulary) over ``base``."""
    return (base or Scenario()).with_values(read_scenario_file(path))


def parse_assignment(text: str) -> tuple[str, str]:
    """``"probe.length=5"`` -> ``("probe.length", "5")``."""
    name, eq, val = text.partition("=")
    if not eq or not val.strip():
        raise ParameterError(f"--set expects section.key=value, not {text!r}")
    return name.strip(), val.strip()
