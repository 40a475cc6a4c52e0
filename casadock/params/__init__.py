"""The ground floor: the scenario's vocabulary (frozen dataclasses with units and ranges), its
validation, TOML scenario files, the paper's presets, the declared fields (casadock.params.fields)
with which every settings dataclass states its ranges, and the uncertainty of the initial
conditions that the Monte Carlo study samples (casadock.params.uncertainty)."""

from . import presets
from .fields import (ParameterError, check, check_value, field_label, flag_names, in_range, label, param, range_text,
                     require)
from .profile import Material, ProbeProfile
from .scenario import (SECTIONS, SPATIAL_ONLY, Contact, Debris, Initial, Nozzle, Probe, Scenario, Tug, iter_parameters,
                       load_scenario, parse_assignment, read_scenario_file, spec, validate)

__all__ = ["presets", "SECTIONS", "SPATIAL_ONLY", "Contact", "Debris", "Initial", "Material", "Nozzle", "ParameterError", "Probe",
           "ProbeProfile", "Scenario",
           "Tug", "check", "check_value", "field_label", "flag_names", "in_range", "label", "iter_parameters", "load_scenario", "param",
           "parse_assignment", "range_text", "read_scenario_file", "require", "spec", "validate"]
