"""Parameters: presets, validation messages, overrides, TOML files."""

import math
from dataclasses import dataclass

import pytest

from casadock import presets
from casadock.ocp import ControlProblem
from casadock.params import ParameterError, Scenario, iter_parameters, load_scenario
from casadock.records import Record, merged, omitted
from casadock.drive import Bounds, Manoeuvre
from casadock.simulate import SimulationOptions
from casadock.studies.mpc import PlantUncertainty


def test_presets_are_the_paper_values_and_fresh():
    long_, short = presets.paper_long(), presets.paper_short()
    assert (long_.probe.length, long_.probe.bending_stiffness) == (10.0, 1900.0)
    assert (short.probe.length, short.probe.bending_stiffness) == (5.0, 30680.0)
    assert (long_.tug.mass, long_.tug.inertia, long_.debris.mass, long_.debris.inertia) == (150, 100, 1500, 3000)
    assert long_.contact.stiffness == 1e8 and long_.debris.angular_velocity_deg_s == 10.0
    assert presets.paper_long() is not presets.paper_long()


def test_every_parameter_has_unit_and_source():
    for name, value, meta in iter_parameters(Scenario()):
        assert meta["unit"], name
        assert meta["source"], name


@pytest.mark.parametrize("name, value, fragment", [
    ("tug.mass", 0.0, "tug.mass = 0.0 kg is out of range: must be > 0 kg"),
    ("probe.links", 0, "probe.links = 0 is out of range: must be >= 1 and <= 60"),
    ("contact.friction", -0.1, "contact.friction"),
    ("nozzle.throat_radius", 2.0, "must be > nozzle.throat_radius"),
    ("contact.tip_radius", 0.3, "must fit through the throat"),
    ("nozzle.throat_distance", 3.0, "nozzle.exit_distance"),
])
def test_out_of_range_names_parameter_unit_and_range(name, value, fragment):
    with pytest.raises(ParameterError) as exc:
        Scenario().with_values({name: value})
    assert fragment in str(exc.value)


def test_non_integer_links_rejected():
    with pytest.raises(ParameterError, match="probe.links must be an integer"):
        Scenario().with_values({"probe.links": 2.5})


def test_nan_rejected():
    with pytest.raises(ParameterError, match="probe.length"):
        Scenario().with_values({"probe.length": float("nan")})


def test_toml_roundtrip(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text("[debris]\nangular_velocity_deg_s = 5.0\n[initial]\nspeed = 1.5\n")
    sc = load_scenario(f)
    assert sc.debris.angular_velocity_deg_s == 5.0 and sc.initial.speed == 1.5
    assert sc.probe.length == 10.0


def test_toml_top_level_key_must_be_a_section(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text("length = 5\n")
    with pytest.raises(ParameterError, match="section"):
        load_scenario(f)


def test_the_derivation_and_the_vocabulary_agree_on_names_and_units():
    """Two registries, kept in step by this test: the derivation's (derivation/symbols.py,
    the planar functions' parameter vector, and derivation/spatial.py, the spatial ones') and
    casadock.params (the user's vocabulary). Every derived parameter is a vocabulary entry with
    the same SI unit; the vocabulary's other entries are runtime-only (initial conditions, the
    debris' rates, the modal damping ratio)."""
    from casadock.derivation.spatial import SPATIAL_PARAMETERS
    from casadock.params import spec

    for par in SPATIAL_PARAMETERS:
        assert spec(par.name)["unit"] == par.unit, par.name
    runtime_only = {name for name, _, _ in iter_parameters(Scenario())} - {par.name for par in SPATIAL_PARAMETERS}
    assert all(name.startswith("initial.") or name in ("debris.angular_velocity_deg_s", "debris.spin_deg_s", "debris.tumble_axis_deg",
                                                       "probe.links", "probe.damping_ratio",
                                                       "probe.torsional_damping_ratio")
               for name in runtime_only), runtime_only


@pytest.mark.parametrize("make,message", [
    (lambda: SimulationOptions(time_limit=0.0), "time_limit = 0.0 s is out of range: must be > 0 and <= 10000 s"),
    (lambda: SimulationOptions(integrator="rk4"), "integrator must be one of"),
    (lambda: SimulationOptions(compiled="yes"), "compiled must be True or False, None (the default), not 'yes'"),
    (lambda: Manoeuvre(intervals=50.0), "intervals must be an integer, not 50.0"),
    (lambda: Bounds(rate=float("nan")), "bounds.rate = nan m/s is out of range: must be finite and > 0 m/s"),
    (lambda: ControlProblem(jerk_weight=math.inf), "jerk_weight = inf is out of range: must be finite and >= 0"),
    (lambda: PlantUncertainty(offset_sd=1.0), "uncertainty.offset_sd = 1.0 m is out of range: must be >= 0 and <= 0.5 m"),
])
def test_settings_dataclasses_declare_their_ranges(make, message):
    """Every settings dataclass is checked by the one validator of its declared fields."""
    with pytest.raises(ParameterError) as exc:
        make()
    assert str(exc.value).startswith(message), exc.value


def test_summaries_are_typed_and_json_at_the_edge():
    @dataclass(frozen=True)
    class Inner(Record):
        a: float

    @dataclass(frozen=True)
    class Outer(Record):
        pair: tuple
        inner: Inner | None = merged()
        extra: dict | None = omitted()

    assert Outer((1, 2)).to_json() == {"pair": [1, 2]}
    assert Outer((1, 2), Inner(None), {"k": 1}).to_json() == {"pair": [1, 2], "a": None, "extra": {"k": 1}}
